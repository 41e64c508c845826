# Ledger entries of the imperfection stage (seed 000 App. A): for each ledger id, its topic,
# what the source says, what we found and the evidence, as Jinja2 templates filled from the
# facts that workflow/studies/imperfection.py computes (`worst[support][continuity]` the worst
# step, `k` in units of delta/(1+delta) Q0 L^4/(E0 I0), `k_of_w0` of delta/(1+delta) w0(L);
# `printed` holds the published values as printed, workflow/resources/published/imperfection.csv).
# Plain text: the ledger is escaped for LaTeX.
imperfection-continuity:
  topic: Continuity conditions at the stiffness step (Eqs 2.3a-d, A.6e-f, A.12e-f)
  source_says: >-
    Both beam parts must have the same displacement and first three derivatives (w, w', w'',
    w''') at x = L(1 - alpha).
  finding: >-
    Beam theory makes w, w', the moment EI w'' and the shear (EI w'')' continuous; with EI
    jumping by delta the thesis's conditions apply a couple and a point force at the step that
    no load provides. They change the error of a partial step, but not the worst case
    (alpha = {{ "%g"|format(worst.simply_supported.beam.alpha) }} and
    {{ "%g"|format(worst.clamped.beam.alpha) }}: no interface), so Eqs 2.4/A.9 and the sizing
    built on them stand.
  evidence: >-
    At delta = {{ "%g"|format(delta) }}, alpha = {{ "%g"|format(shown_alpha) }} the thesis's
    conditions leave a moment jump of {{ "%.5g"|format(shown_jumps.simply_supported.moment) }}
    Q0 L^2 and a shear jump of {{ "%.5g"|format(shown_jumps.simply_supported.shear) }} Q0 L
    (simply supported), {{ "%.5g"|format(shown_jumps.clamped.moment) }} Q0 L^2 and
    {{ "%.5g"|format(shown_jumps.clamped.shear) }} Q0 L (clamped); beam-theory jumps vanish
    {{ beam_jumps_agreement }}.
    Largest error in units of w0(L) delta/(1+delta) at alpha = {{ "%g"|format(shown_alpha) }}:
    simply supported {{ "%.4f"|format(shown.simply_supported_beam) }} (beam) vs
    {{ "%.4f"|format(shown.simply_supported_thesis) }} (Eqs 2.3), clamped
    {{ "%.4f"|format(shown.clamped_beam) }} vs {{ "%.4f"|format(shown.clamped_thesis) }};
    largest difference over alpha {{ "%.4f"|format(continuity_difference.simply_supported) }}
    (s.s., alpha = {{ "%g"|format(continuity_difference_alpha.simply_supported) }}) and
    {{ "%.4f"|format(continuity_difference.clamped) }} (clamped,
    alpha = {{ "%g"|format(continuity_difference_alpha.clamped) }}).
    Worst case over alpha (coefficient of Q0 L^4 delta/(E0 I0 (1+delta))), beam vs Eqs 2.3:
    s.s. {{ "%.9f"|format(worst.simply_supported.beam.k) }} vs
    {{ "%.9f"|format(worst.simply_supported.thesis.k) }} at alpha
    {{ "%g"|format(worst.simply_supported.beam.alpha) }}/{{ "%g"|format(worst.simply_supported.thesis.alpha) }};
    clamped {{ "%.9f"|format(worst.clamped.beam.k) }} vs
    {{ "%.9f"|format(worst.clamped.thesis.k) }} at alpha
    {{ "%g"|format(worst.clamped.beam.alpha) }}/{{ "%g"|format(worst.clamped.thesis.alpha) }}.
    The printed Eqs A.8a-b equal the symbolic solve under Eqs 2.3 identically:
    {{ simply_supported_print_matches }}.
imperfection-a15-clamped-step:
  topic: >-
    Clamped beam with a step: Eq A.15 ({{ printed.imperfection_a15_factor }} at
    alpha = {{ printed.imperfection_a15_alpha }})
  source_says: >-
    The error of the clamped step beam is largest for
    alpha = {{ printed.imperfection_a15_alpha }}, max eps = {{ printed.imperfection_a15_factor }}
    (152/125) delta/(1+delta) w0(L).
  finding: >-
    Eq A.15 is the worst step of the clamped beam solved with the printed Eq A.12f, B1 = B2, in
    place of w'' continuity: so solved (numerically, worst over alpha and x) the largest error
    is at alpha = {{ "%.6g"|format(worst.clamped.a12f.alpha) }},
    x/L = {{ "%.6g"|format(worst.clamped.a12f.x_over_l) }} and equals
    {{ "%.6g"|format(worst.clamped.a12f.k_of_w0) }} delta/(1+delta) w0(L), the printed numbers.
    B1 = B2 drops the jump of the x^2/(2 EI) + A x terms of w'' at the step, and
    {% for constant in clamped_constants_that_differ %}{{ constant.name }}{% if not loop.last %}, {% endif %}{% endfor %}
    follow from it wrong (w'' then jumps at the step). Solved exactly (beam theory, or the
    thesis's Eqs 2.3), the largest error of the clamped beam is at
    alpha = {{ "%g"|format(worst.clamped.beam.alpha) }} and equals
    {{ "%.6g"|format(worst.clamped.beam.k_of_w0) }} delta/(1+delta) w0(L): Eq A.15 overstates
    the clamped sensitivity by {{ "%.3g"|format(a12f_overstates_percent) }} % (conservative for
    sizing).
  evidence: >-
    Constants of Eqs A.12 that differ from the solve under Eqs 2.3 (units Q0 L^k/(E0 I0)):
    {% for constant in clamped_constants_that_differ %}{{ constant.name }}: solved {{ constant.solved }}, printed {{ constant.printed }}{% if not loop.last %}; {% endif %}{% endfor %}.
    Solving with B1 = B2 (Eq A.12f) in place of w'' continuity reproduces all eight printed
    constants of Eqs A.12: {{ a12f_reproduces_print }}. With that condition the normalised
    centre error is {{ a12f_centre }}, largest at alpha = {{ a12f_alpha }} with
    {{ a12f_peak }} (symbolic); the numerical worst-step search gives
    alpha = {{ "%.10g"|format(worst.clamped.a12f.alpha) }} and
    {{ "%.10g"|format(worst.clamped.a12f.k_of_w0) }} at
    x/L = {{ "%.6g"|format(worst.clamped.a12f.x_over_l) }}; it leaves a moment jump of
    {{ "%.5g"|format(a12f_moment_jump) }} Q0 L^2 at the step.
    Exact worst step, clamped, delta = {{ "%g"|format(delta) }}:
    alpha = {{ "%g"|format(worst.clamped.beam.alpha) }},
    x/L = {{ "%g"|format(worst.clamped.beam.x_over_l) }}, max eps / (w0(L) delta/(1+delta)) =
    {{ "%.9f"|format(worst.clamped.beam.k_of_w0) }} (beam theory) and
    {{ "%.9f"|format(worst.clamped.thesis.k_of_w0) }} at
    alpha = {{ "%g"|format(worst.clamped.thesis.alpha) }} (Eqs 2.3).
    Under Eqs 2.3 the normalised centre error is {{ clamped_thesis_centre }}; the symbolic outer
    error is {{ clamped_thesis_outer }} against the printed A.14a {{ clamped_printed_outer }}.
    Printed A.14 at alpha = {{ "%g"|format(printed_alpha) }}: jump of eps'' at the step
    {{ "%.5g"|format(printed_curvature_jump) }} (normalised; zero required), jumps of eps, eps',
    eps''' vanish {{ printed_other_jumps_agreement }}; the printed s.s. A.8's eps'' jump vanishes
    {{ printed_ss_curvature_agreement }}.
    Printed A.14b at x = L is maximal at alpha = {{ "%.6g"|format(printed_alpha) }} with value
    {{ "%.6g"|format(printed_peak) }}. The beam-theory clamped error has a local maximum
    {{ "%.4f"|format(clamped_local_peak) }} near alpha = {{ "%g"|format(local_peak_alpha) }}
    (the centre deflection grows where the moments of the load and of a unit centre load have
    opposite signs).
imperfection-a06h-constant:
  topic: "Simply supported step: the constant D2 of Eq A.6h"
  source_says: "D2 = -Q0 L^4 (1 - alpha)^4 / (24 E0 I0 (1 + delta))."
  finding: >-
    A factor delta is missing: solved under the thesis's own conditions, D2 carries delta, as
    the printed solution Eq A.7b and the errors Eq A.8b do. A typographical slip with no effect
    on the results.
  evidence: >-
    Constants of Eqs A.6 that differ from the symbolic solve under Eqs 2.3:
    {% for constant in simply_supported_constants_that_differ %}{{ constant.name }}: solved {{ constant.solved }}, printed {{ constant.printed }}{% if not loop.last %}; {% endif %}{% endfor %}.
    Printed A.8a-b equal the solve identically: {{ simply_supported_print_matches }}.
imperfection-imperfection-sign:
  topic: Sign of the stiffness imperfection (Eq 2.4, delta / (1 + delta))
  source_says: >-
    EI 'has a step increase of magnitude delta'; the error law delta/(1+delta) of Eqs 2.4-2.6
    follows; delta = 10% is motivated by a wall-thickness tolerance that changes I by 6.6%
    (sec. 2.4), of either sign.
  finding: >-
    The source leaves the sign open. Over all stiffness distributions with
    0 <= dEI <= delta E0 I0 the worst centre error exceeds that of the full-width step by only
    {{ "%.2g"|format(stiffer_clamped_gain_percent) }} % (clamped; for simply supported ends the
    full-width step is the worst), so the design coefficients stand for any stiffening. A
    tolerance of either sign, |dEI| <= delta E0 I0, is worse: the uniformly softer beam gives
    delta/(1-delta) w0(L), {{ "%.3g"|format(either_sign_percent) }} % more than delta/(1+delta)
    at delta = {{ "%g"|format(delta) }}.
  evidence: >-
    {% for row in distributions %}{{ row.support }}, {{ row.imperfection }}: max |eps(L)|/w0(L) =
    {{ "%.6f"|format(row.error_over_w0) }} ({{ "%.6f"|format(row.over_step) }} x the full-width
    step), bands {{ row.bands }}, first order
    {{ "%.6f"|format(row.first_order_over_w0) }}{% if not loop.last %}; {% endif %}{% endfor %}
imperfection-sine-peak-location:
  topic: "Sinusoidal imperfection: where the error peaks (Figures A-7 to A-10)"
  source_says: >-
    Normalised plots for n = 1, 3, 5, 7 show that the maximum displacement error always occurs
    at x = L; it is greatest for n = 1.
  finding: >-
    The peak is at x = L for n = {{ centre_waves }}, but inside the half-span for
    n = {{ inner_waves }}; the centre error has the opposite sign for n = {{ opposite_waves }}.
    The largest error is for n = {{ largest_n }}, so Eq A.22 stands.
    {% if any_reading_at_centre %}One of the readings searched puts every peak at x = L{% else %}None
    of the readings searched (below) puts the peak at x = L for every n{% endif %}; the printed
    Eq A.20 is the first-order solution itself (equal to it symbolically), so it peaks where the
    first-order solve does.
  evidence: >-
    {% for row in sine_rows %}n = {{ row.n }}: max |eps|/delta =
    {{ "%.5f"|format(row.first_order_max) }} at x/L = {{ "%.4f"|format(row.first_order_x) }},
    eps(L)/delta = {{ "%.5f"|format(row.first_order_centre) }} (symbolic
    {{ "%.5f"|format(row.symbolic_centre) }}, printed Eq A.20
    {{ "%.5f"|format(row.printed_A20_centre) }}){% if not loop.last %}; {% endif %}{% endfor %}.
    Peak x/L by reading (exact at delta = {{ "%g"|format(delta) }}):
    {% set readings = {
      "first_order_abs": "largest |eps|, first order (the thesis's method)",
      "first_order_min": "largest signed delta w1 = w - w0 (Eq A.21's sign), first order",
      "first_order_max": "largest signed w0 - w, first order",
      "exact_abs": "largest |eps| of the exact solution"
    } %}{% for reading, label in readings.items() %}{{ label }}:
    {% for row in sine_rows %}n = {{ row.n }} {{ "%.4f"|format(row["x_" ~ reading]) }}{% if not loop.last %}, {% endif %}{% endfor %}
    (at x = L for n = {{ centre_waves_by_reading[reading] }}){% if not loop.last %}; {% endif %}{% endfor %}.
imperfection-sine-first-order:
  topic: >-
    Sinusoidal imperfection: first-order perturbation (Eqs A.17-A.22) against the exact
    solution
  source_says: >-
    The first perturbation term is taken as satisfactory;
    max eps = {{ printed.imperfection_a22_coefficient }} Q0 L^4 delta/(E0 I0), linear in delta
    ('this solution assumes that the value of delta is small').
  finding: >-
    Solved exactly (the beam equation with the full EI(x)), the error grows less than linearly;
    the first-order coefficient overstates it by {{ "%.3g"|format(first_over_exact_percent) }} %
    at delta = {{ "%g"|format(delta) }} (n = {{ largest_n }}).
  evidence: >-
    {% for row in delta_sweep %}delta = {{ "%g"|format(row.delta) }}: exact
    {{ "%.5f"|format(row.exact_max_per_delta) }}, first order
    {{ "%.5f"|format(row.first_order_max_per_delta) }}
    (+{{ "%.2f"|format(100 * row.first_order_rel_error) }} %){% if not loop.last %}; {% endif %}{% endfor %}
