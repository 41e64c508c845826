# Ledger entries of the pointing stage's Appendix F (integral feedback, rule pointing_feedback):
# for each ledger id, its topic, what the source says, what we found and the evidence, as Jinja2
# templates filled from the facts that workflow/studies/pointing_feedback.py computes. Plain
# text: the ledger is escaped for LaTeX.
pointing-feedback-mode:
  topic: "App. F, Eqs F-8 to F-13: integral feedback with a structural mode"
  source_says: >-
    Gain stability against every structural mode needs A < I_i g_i w_i (Eq F-11), hence
    I w0/g < A < I_i g_i w_i (Eq F-12), which can only be met if Eq F-13 holds.
  finding: >-
    Eq F-10 gives the loop-gain peak correctly, but keeping it below one is sufficient, not
    necessary: with the impedance of Eq F-8 (sensor and actuator collocated, positive
    modal residue) the feedback, rate-like near w_i, damps the mode. Without roll-off the
    roots stay stable for every gain above Eq F-7; the mode limits the gain only through
    the phase lag of the roll-off, and then far above I_i g_i w_i.
  evidence: >-
    Mode I_i = {{ "%g"|format(mode.mass_kg_m2) }}, w_i = {{ "%g"|format(mode.frequency_rad_per_s) }},
    g_i = {{ "%g"|format(mode.damping_1) }}: F-11 bound {{ "%.4g"|format(modal_gain_bound) }};
    |F Z| at w_i for that gain {{ "%.4f"|format(loop_gain_exact) }}
    (Eq F-10: {{ "%.4f"|format(loop_gain_approximate) }}); largest stable gain without roll-off
    {% for row in without_rolloff %}{{ "%.4g"|format(row.a_max_mode) }} (g = {{ "%g"|format(row.g) }}){{ ", " if not loop.last }}{% endfor %};
    with roll-off:
    {% for row in with_rolloff %}g {{ "%g"|format(row.g) }}, w1 {{ "%g"|format(row.w1) }}, w2 {{ "%g"|format(row.w2) }}: {{ "%.4g"|format(row.a_max_mode) }} (rigid only {{ "%.4g"|format(row.a_max) }}){{ "; " if not loop.last }}{% endfor %}.
pointing-feedback:
  topic: "App. F, Eqs F-7 and F-15: gains that keep integral feedback stable"
  source_says: I w0/g < A < I (w1 + w2) when w0^2 << w1 w2.
  finding: >-
    The roots of the characteristic polynomial confirm F-7 exactly (Hurwitz condition of
    the cubic) and F-3's forms are unstable; F-15's bounds are approximate: the true
    lower bound rises and the upper bound falls as the roll-off approaches w0.
  evidence: >-
    Exact / approximate bounds:
    {% for row in with_rolloff %}g {{ "%g"|format(row.g) }}, w1 {{ "%g"|format(row.w1) }}, w2 {{ "%g"|format(row.w2) }}: A_min {{ "%.4g"|format(row.a_min) }} ({{ "%.4g"|format(row.f7) }}), A_max {{ "%.4g"|format(row.a_max) }} ({{ "%.4g"|format(row.f15) }}){{ "; " if not loop.last }}{% endfor %};
    A/p stable: {{ integral_form_stable }}, A(p + p0)/p stable: {{ lead_form_stable }}.
