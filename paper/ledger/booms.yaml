# Ledger entries of the booms stage (seed 001, Flatley 1965): for each ledger id, its topic,
# what the source says, what we found and the evidence, as Jinja2 templates filled from the
# facts that workflow/studies/booms.py computes (`printed` holds the published values as
# printed, workflow/resources/published/booms.csv). Plain text: the ledger is escaped for LaTeX.
booms-appA-sign:
  topic: "Appendix A: sign of the printed linear tip deflection"
  source_says: >-
    eta(l) = {{ printed["booms_lin_sp"] }} - {{ printed["booms_lin_gg"][1:] }} -
    {{ printed["booms_lin_th"][1:] }} = {{ printed["booms_lin_total"] }} feet
  finding: >-
    The three terms of Eq A8 are all negative for boom 1 (the loads swing it clockwise, toward
    the x-axis), so the total is negative; the printed total drops the minus sign. Its
    magnitude is the sum of the note's terms (constants rounded as it prints them), which the
    row is scored with; the unrounded constants move it by the amount in the evidence.
  evidence: >-
    note's constants: terms {{ "%.2f"|format(linear_note_ft.solar) }},
    {{ "%.2f"|format(linear_note_ft.gravity) }}, {{ "%.2f"|format(linear_note_ft.thermal) }} ft,
    total {{ "%.2f"|format(linear_note_ft.total) }} ft; unrounded: total
    {{ "%.2f"|format(linear_ft.total) }} ft
    ({{ "%+.3f"|format(linear_note_total_change_percent) }} %); the elastica solution of the
    same boom has eta = {{ "%.2f"|format(elastica_tip_ft) }} ft (same sign).
booms-appA-rounding:
  topic: "Appendix A: terms evaluated with rounded constants"
  source_says: >-
    B = {{ printed["booms_B"] }} lb/ft^2, C = {{ printed["booms_C"] }} per foot; terms
    {{ printed["booms_lin_gg"] }} and {{ printed["booms_lin_th"] }} ft
  finding: >-
    The note multiplies out the constants after rounding them to
    {{ note_constant_digits }} digits; redone so, its terms follow (the rows are scored so).
    With unrounded constants the gravity-gradient and thermal terms move in the fourth digit.
  evidence: >-
    A, B, C rounded to {{ note_constant_digits }} digits ({{ "%g"|format(note_constants[0]) }},
    {{ "%g"|format(note_constants[1]) }}, {{ "%g"|format(note_constants[2]) }}): terms
    {{ "%.2f"|format(linear_note_ft.gravity) }} and {{ "%.2f"|format(linear_note_ft.thermal) }}
    ft; unrounded B = {{ "%.5g"|format(constants[1]) }}, C = {{ "%.5g"|format(constants[2]) }}:
    {{ "%.2f"|format(linear_ft.gravity) }} and {{ "%.2f"|format(linear_ft.thermal) }} ft
    ({{ "%+.2f"|format(linear_note_gravity_change_percent) }} %,
    {{ "%+.2f"|format(linear_note_thermal_change_percent) }} %).
booms-case-a-150ft:
  topic: "Figure 23a: 'tip deflection of about 150 feet'"
  source_says: >-
    significant tip deflection of about {{ printed["booms_a_tip"] }} feet (no solar effects)
  finding: >-
    {{ "Only " ~ reproducing_readings|join(", ") if reproducing_readings else "No reading" }}
    of the tip deflection reproduces the figure (search in the evidence: the elastica's normal,
    whole and chord-arc deflections, the other gravity field, the linear analysis); the exact
    elastica gives a {{ "smaller" if case_a_below_statement else "larger" }} deflection than
    the note's round figure, read from the analog plotter, and the figure corresponds to a
    {{ "lower" if case_a_below_statement else "higher" }} orbit than the design's. The entry
    explains the row while the nearest reading lies within half the round figure's step
    ({{ "%g"|format(round_step_ft) }} ft, an assumption):
    {{ "it does." if within_round_figure else "it does not, so the row stays open." }}
  evidence: >-
    readings:
    {% for name, value in readings_ft %}{{ name }} {{ "%.1f"|format(value) }} ft{% if not loop.last %}; {% endif %}{% endfor %};
    nearest: {{ nearest_reading }}, {{ "%+.1f"|format(nearest_reading_gap_ft) }} ft
    ({{ "%+.1f"|format(nearest_reading_gap_percent) }} %); boom 1 axial
    {{ "%.1f"|format(case_a_axial_ft) }} ft; V half-angle
    {{ "%.2f"|format(case_a_upper_half_angle_deg) }} deg
    (from {{ "%.1f"|format(nominal_half_angle_deg) }});
    {% if statement_altitude_km is not none %}{{ "%.0f"|format(statement_ft) }} ft would need
    an altitude of {{ "%.0f"|format(statement_altitude_km) }} km.{% else %}{{ "%.0f"|format(statement_ft) }}
    ft is not reached between {{ statement_search_altitude_km }} km.{% endif %}
booms-2000-foot:
  topic: >-
    RESULTS: 'a {{ "%.0f"|format(low_altitude_statement) }}-foot altitude'
  source_says: >-
    The closing becomes more severe for lower altitudes (e.g., a
    {{ "%.0f"|format(low_altitude_statement) }}-foot altitude).
  finding: >-
    A typographical slip for {{ "%.0f"|format(low_altitude_statement) }} km, the low end of the
    studied range
    ({{ "%.0f"|format(swept_altitude_km[0]) }}-{{ "%.0f"|format(swept_altitude_km[1]) }} km);
    {{ "%.0f"|format(low_altitude_statement) }} ft is inside the atmosphere.
  evidence: >-
    boom 1 normal tip deflection (no sun): {{ "%.1f"|format(low_altitude_tip_ft.km) }} ft at
    {{ "%.0f"|format(low_altitude_statement) }} km
    (omega^2 = {{ "%.3g"|format(low_altitude_omega_sq.km) }} s^-2) against
    {{ "%.1f"|format(case_a_normal_ft) }} ft at the design altitude; a literal
    {{ "%.0f"|format(low_altitude_statement) }} ft gives
    omega^2 = {{ "%.3g"|format(low_altitude_omega_sq.ft) }} s^-2 and
    {{ "%.1f"|format(low_altitude_tip_ft.ft) }} ft.
booms-sun-side:
  topic: "Figures 23d, e: which x-axis sun opens the upper V"
  source_says: "Sun on the x-axis: an opening of the upper, and a closing of the lower, V."
  finding: >-
    {% if upper_change_from_a_deg.opposite < 0.0 and 0.0 < upper_change_from_a_deg.d %}That
    happens with the sun on the outward vertical (alpha = 0: the sun beyond the upper V, pushing
    the booms earthward); with the sun on the other side the roles swap. The cases use
    alpha = 0.{% else %}With these inputs the sun on the outward vertical does not open the
    upper V; see the evidence.{% endif %}
  evidence: >-
    upper/lower half-angle change from case a: alpha = 0:
    {{ "%+.2f"|format(upper_change_from_a_deg.d) }} /
    {{ "%+.2f"|format(lower_change_from_a_deg.d) }} deg;
    alpha = {{ "%.0f"|format(opposite_sun_angle_deg) }} deg:
    {{ "%+.2f"|format(upper_change_from_a_deg.opposite) }} /
    {{ "%+.2f"|format(lower_change_from_a_deg.opposite) }} deg.
booms-weight-g:
  topic: >-
    Appendix A: weight to mass with {{ "%g"|format(note_gravity_ft_per_s2) }} ft/s^2
  # a quotation of the source: its inputs as printed, its result from the published values
  source_says: >-
    B = (3/2)(0.017/32.16)({{ printed["booms_omega_sq"] }})(0.707)
  finding: >-
    The note converts weight to mass with g = {{ "%g"|format(note_gravity_ft_per_s2) }} ft/s^2;
    we use standard gravity. The difference is far below the printed digits.
  evidence: >-
    B = {{ "%.5g"|format(constants[1]) }} lb/ft^2 (standard gravity) against
    {{ "%.5g"|format(gravity_constant_note_g) }}
    ({{ "%g"|format(note_gravity_ft_per_s2) }} ft/s^2):
    {{ "%.3f"|format(gravity_constant_note_g_change_percent) }}%.
booms-field-expansion:
  topic: "Eq 18: gravity gradient expanded to first order in x/R0"
  source_says: "R0^3/R^3 ~ 1 - 3x/R0 for x, y << R0 (Eq 18), W_gg = 3 rho omega^2 x"
  finding: >-
    Solved also with the unexpanded load of Eq 16; the expansion is immaterial for 750-ft
    booms.
  evidence: >-
    boom 1 tip moves by
    {% for case, gap in other_field_tip_gap_ft %}{{ "%.2g"|format(gap) }} ft (case {{ case }}){% if not loop.last %}, {% endif %}{% endfor %}
    when solved with the {{ other_field }} field.
booms-linear-analysis:
  topic: "Appendix A: 'clearly twice' the computer solution"
  source_says: >-
    The linear answer is clearly twice the tip deflection found in the computer solution.
  finding: >-
    The linear analysis loads the undeflected boom and drops the tension stiffening
    (tau dtheta/ds); at the design load it overstates the exact answer by the factor printed in
    the scorecard, and it is within {{ "%.0f"|format(linear_threshold_percent) }}% only below
    the load factor (all loads scaled together) given in the evidence.
  evidence: >-
    linear {{ "%.1f"|format(linear_ft.total) }} ft against elastica
    {{ "%.1f"|format(elastica_tip_ft) }} ft
    (ratio {{ "%.3f"|format(linear_over_elastica) }});
    {% if linear_error_factor is not none %}{{ "%.0f"|format(linear_threshold_percent) }}%
    overstatement at load factor {{ "%.3f"|format(linear_error_factor) }} (gravity parameter
    3 rho omega^2 l^4/EI = {{ "%.3g"|format(linear_error_gravity_parameter) }}; design
    {{ "%.3g"|format(gravity_parameter) }}).{% else %}no
    {{ "%.0f"|format(linear_threshold_percent) }}% overstatement within load factors
    {{ load_factor_range }}.{% endif %}
