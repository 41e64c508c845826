# Ledger entries of the pointing stage's attitude-stability appendices (rule
# pointing_stability): for each ledger id, its topic, what the source says, what we found and
# the evidence, as Jinja2 templates filled from the facts that
# workflow/studies/pointing_stability.py computes (`printed` holds the published values as
# printed, `config` the rule's keys). Plain text: the ledger is escaped for LaTeX.
pointing-mathieu:
  topic: "Sec. 5.1, after Eq 61: Mathieu instability near omega_y = Omega"
  source_says: >-
    For eps_1 = {{ "%g"|format(mathieu.epsilon) }} the unstable ranges of omega_y/Omega are
    {{ printed.s51_mathieu_band1_low }} to {{ printed.s51_mathieu_band1_high }},
    {{ printed.s51_mathieu_band2_low }} to {{ printed.s51_mathieu_band2_high }}, etc.; the
    width of each range is about proportional to eps_1.
  finding: >-
    Floquet multipliers of theta'' + omega_y^2 (1 + eps cos Omega t) theta = 0 confirm the
    first range and give a second one {{ "%.2f"|format(mathieu.band2_width_ratio) }} times as
    wide as printed. Only the first range grows like eps; the second grows like eps^2.
  evidence: >-
    First range {{ "%.4f"|format(mathieu.band1[0]) }}-{{ "%.4f"|format(mathieu.band1[1]) }}
    (perturbation theory {{ "%.4f"|format(mathieu.perturbation1[0]) }}-{{ "%.4f"|format(mathieu.perturbation1[1]) }});
    second {{ "%.4f"|format(mathieu.band2[0]) }}-{{ "%.4f"|format(mathieu.band2[1]) }}
    (perturbation {{ "%.4f"|format(mathieu.perturbation2[0]) }}-{{ "%.4f"|format(mathieu.perturbation2[1]) }}).
pointing-debra-delp:
  topic: "App. D, Eq D-10: stability of the Earth-pointing attitude"
  source_says: >-
    It is seen from Figure D-1 that the conditions for stability are I_zz > I_xx > I_yy.
  finding: >-
    Those are the conditions of static (Lagrange) stability. The roots of the full Eq D-2 show
    a second, gyroscopically stabilised region with I_yy > I_zz > I_xx (the DeBra-Delp
    region), outside the range that Figure D-1 draws; it is lost as soon as the structure
    dissipates energy, so the chapter's conditions are the right design rule.
  evidence: >-
    On a {{ map_points }} x {{ map_points }} grid of I_zz/I_xx and I_yy/I_xx in
    [{{ "%g"|format(stability_map.range[0]) }}, {{ "%g"|format(stability_map.range[1]) }}]:
    {{ stability_map.stable_points }} stable points, {{ stability_map.extra_points }} of them
    outside Eq D-10{% if stability_map.example_point %}, e.g.
    I_zz/I_xx = {{ "%.3f"|format(stability_map.example_point[0]) }},
    I_yy/I_xx = {{ "%.3f"|format(stability_map.example_point[1]) }}{% endif %}.
pointing-participation:
  topic: "App. E.3, Eq E-11: modal participation factors"
  source_says: >-
    P_i = 1/(1 + alpha [l/l_a + (l_a/l)(theta_a/theta)^2]); for
    alpha = {{ "%g"|format(config.participation_alpha_1) }}: P = {{ printed.appE_p1_01 }},
    {{ printed.appE_p2_01 }} (l/l_a = 0.1) and {{ printed.appE_p1_05 }},
    {{ printed.appE_p2_05 }} (l/l_a = 0.5).
  finding: >-
    Eq E-11 drops the cross term 2 theta_a/theta of the generalised mass
    I + m_bar (l theta + l_a theta_a)^2. The correct factors, from the modes of Eq E-5 solved
    directly, sum to the static response exactly; with them the 2nd mode carries nearly all of
    the reflector's response. The printed l/l_a = 0.5 values follow the printed formula. Of
    the column headed 0.1, P_1 is the printed formula at
    l/l_a = {{ "%g"|format(first_mode_ratios[0]) }} (that reading holds, the heading's does
    not), and P_2 the printed formula at l/l_a = 0.1 with a two-digit mode ratio theta_a/theta
    (perhaps read from Figure E-3) instead of the root of Eq E-7; at
    l/l_a = {{ "%g"|format(first_mode_ratios[0]) }} P_2 would be far larger.
  evidence: >-
    {% for row, first in participation_readings %}l/l_a = {{ "%g"|format(row.harness_ratio) }}: printed formula {{ "%.4f"|format(row.p1_printed_formula) }}, {{ "%.4f"|format(row.p2_printed_formula) }};
    at l/l_a = {{ "%g"|format(first) }} {{ "%.5f"|format(row.p1_first_ratio) }}, {{ "%.4f"|format(row.p2_first_ratio) }}
    (direct P_1 {{ "%.5f"|format(row.p1_first_direct) }}); direct {{ "%.4f"|format(row.p1_direct) }}, {{ "%.4f"|format(row.p2_direct) }}
    (sum P_i/x_i = {{ "%.5f"|format(row.static_sum) }}, static 1/(3 alpha beta) = {{ "%.5f"|format(row.static_exact) }});
    2nd-mode theta_a/theta {{ "%.4f"|format(row.mode_ratio_2) }} by Eq E-7,
    {{ "%.4f"|format(row.mode_ratio_2_implied) }} implied by the printed P_2{{ "; " if not loop.last }}{% endfor %}.
pointing-random-response:
  topic: "App. E.4: the harness length that minimises the random response"
  source_says: >-
    The ratio P_i/sqrt(A_d) measures each mode's share of the random response; it appears
    that l/l_a between 0.1 and 0.5 would minimise the reflector's random response.
  finding: >-
    With the correct participation factors the measure obeys sum P_i^2/A_d,i = 1 for every
    alpha and l/l_a: A_d,i = (omega_i/Omega)^2/(T l m_i) and sum P_i/(omega_i/Omega)^2 is the
    static compliance 1/(T l), with I = Omega = 1. The harness length only moves the response
    between the two modes; the apparent optimum comes from the printed participation formula
    (Eq E-11), which lacks the cross term.
  evidence: >-
    RSS of P_i/sqrt(A_d,i), direct / printed formula:
    {% for row in damping %}alpha {{ "%g"|format(row.alpha) }}, l/l_a {{ "%g"|format(row.harness_ratio) }}: {{ "%.6f"|format(row.rss) }} / {{ "%.3f"|format(row.rss_printed_formula) }}{{ "; " if not loop.last }}{% endfor %}.
pointing-damping:
  topic: App. E.4 table of the damping amplification factor A_d
  source_says: A_d from Eq E-18 for alpha = 3, 10 and l/l_a = .01 to .5.
  finding: >-
    Eq E-18 (with I^2 in Eq E-17, which the print shows as I) evaluated with the exact roots of
    Eq E-6 agrees with the table to within {{ "%.1f"|format(damping_agreement_percent) }} %.
    Roots of Eq E-6 cut to {{ config.damping_search_digits|join(", ") }} significant digits
    give some entries' printed digits but not all, and no one cut gives them all: the rest are
    slips of the hand table (up to {{ "%.1f"|format(nearest_reading_percent) }} % from the
    nearest reading). The energy form, evaluated on the directly solved modes, gives the same
    A_d.
  evidence: >-
    Printed / computed - 1 (%), 1st and 2nd mode, exact roots, then nearest reading (exact or
    cut to {{ config.damping_search_digits|join(", ") }} digits) and how many readings give the
    printed digits:
    {% for row in damping_offsets %}alpha {{ "%g"|format(row.alpha) }}, l/l_a {{ "%g"|format(row.harness_ratio) }}: {{ "%+.2f"|format(row.e1) }}, {{ "%+.2f"|format(row.e2) }}; {{ "%+.2f"|format(row.n1) }} ({{ row.hits1 }}), {{ "%+.2f"|format(row.n2) }} ({{ row.hits2 }}){{ "; " if not loop.last }}{% endfor %}.
pointing-amp2:
  topic: "Sec. 5.4: amplification of the 2nd harmonic (Figure E-4)"
  source_says: >-
    A typical value of the amplification factor at omega/Omega = 2 is
    {{ printed.s54_amp_2omega }}.
  finding: >-
    Eq E-5 solved at omega = 2 Omega (Eq E-8 agrees to rounding) gives a value that depends
    strongly on l/l_a: near 1 only for short harnesses. The first (rigid-body) resonance lies
    just below 2 Omega, and its participation, which grows with l/l_a, pulls the response at
    2 Omega down and through zero. Figure 5 with the factor {{ printed.s54_amp_2omega }} is
    therefore a short-harness estimate.
  evidence: >-
    Amplification at 2 Omega, alpha = {{ "%g"|format(config.figure_e4_alpha_1) }}:
    {% for row in amplification %}l/l_a {{ "%g"|format(row.harness_ratio) }}: {{ "%.3f"|format(row.amp_2omega) }} (omega_1 = {{ "%.3f"|format(row.omega1) }} Omega){{ ", " if not loop.last }}{% endfor %}.
