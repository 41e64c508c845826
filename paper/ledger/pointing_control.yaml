# Ledger entries of the pointing stage's Chapter 4 (sources of control moment, rule
# pointing_control): for each ledger id, its topic, what the source says, what we found and the
# evidence, as Jinja2 templates filled from the facts that workflow/studies/pointing_control.py
# computes (`printed` holds the published values as printed, `config` the rule's keys). Plain
# text: the ledger is escaped for LaTeX.
pointing-eq12:
  topic: Sec. 4.1, Eq 12 and its example
  source_says: >-
    m'_e = {{ printed.eq12_coefficient }} p_s t_m/(G I_sp) = {{ printed.eq12_example }} kg/m2.
  finding: >-
    The coefficient is 4 x {{ "%.5f"|format(average_coefficient) }} = {{ "%.4f"|format(eq12_coefficient) }};
    {{ printed.eq12_coefficient }} is four times the rounded {{ printed.eq10_coefficient }}, and
    the example follows that coefficient and t_m = {{ printed.s41_mission_s }} s. Unrounded,
    m'_e is {{ "%+.2f"|format(expelled_excess_percent) }} % from the example.
  evidence: >-
    Coefficient {{ "%.5f"|format(eq12_coefficient) }};
    m'_e = {{ "%.5f"|format(expelled_mass_kg_per_m2) }} kg/m2 exact
    (t_m = {{ "%.5g"|format(mission_s) }} s), {{ "%.5f"|format(expelled_printed_kg_per_m2) }}
    with the printed coefficient and t_m = {{ printed.s41_mission_s }} s.
pointing-eq19:
  topic: Sec. 4.2, Eq 19
  source_says: >-
    Using G = {{ printed.eq19_gravity }} m/s2 and I_sp = {{ "%g"|format(config.specific_impulse_s) }} s,
    M_w/M_e = {{ printed.eq19_coefficient }} (m_w/m_e)(r/D).
  finding: >-
    4 sqrt(sigma/rho)/(G I_sp) is {{ "%.4f"|format(wheel_ratio) }} with
    G = {{ "%g"|format(gravities.chapter) }}, truncated rather than rounded in print;
    G = {{ printed.eq19_gravity }} is a misprint of {{ "%g"|format(gravities.chapter) }} (it
    would give {{ "%.3f"|format(misprint_ratio) }}).
  evidence: >-
    Coefficient {{ "%.4f"|format(wheel_ratio) }} with G = {{ "%g"|format(gravities.chapter) }};
    {{ "%.4f"|format(misprint_ratio) }} with G = {{ printed.eq19_gravity }}; {{ eq19_readings }}
    readings (tip speed exact or printed, G = {{ "%g"|format(gravities.chapter) }},
    {{ printed.eq19_gravity }} or {{ "%g"|format(gravities.standard) }}) give
    {{ "%.4f"|format(eq19_least) }} to {{ "%.4f"|format(eq19_greatest) }}, {{ eq19_hits }} of
    them the printed digits; the printed coefficient would need
    G = {{ "%.2f"|format(gravity_needed_m_per_s2) }} m/s2.
pointing-eq32:
  topic: "Sec. 4.2, Eqs 22 and 31-32: the gyrostabilizer example"
  source_says: >-
    M_x is 'the maximum moment' from Eq 10; psi = {{ printed.eq31_coefficient }} Dt, and
    {{ printed.eq32_yaw }} rad for D = {{ "%g"|format(config.yaw_diameter_m) }} m,
    t = {{ "%g"|format(config.mission_years) }} years,
    m' = {{ "%g"|format(config.yaw_wheel_mass_per_area_kg_per_m2) }} kg/m2.
  finding: >-
    Eq 31 lacks its divisor m'_w (the wheel's mass per unit area; the text's m' is m'_w).
    {{ printed.eq31_coefficient }} follows from the rounded Eq 22 and 23 coefficients
    (M_x = {{ printed.eq22_coefficient }} D^3, H = {{ printed.eq23_coefficient }} m_w), and
    {{ printed.eq32_yaw }} from the rounded Eq 31 coefficient and
    t_m = {{ printed.s41_mission_s }} s; unrounded the yaw is
    {{ "%+.2f"|format(yaw_excess_percent) }} % from it. Eq 10 is the average moment (half the
    maximum), so the roll and yaw errors of the maximum moment are twice Eqs 25-32.
  evidence: >-
    psi = {{ "%.5g"|format(yaw_rate_per_area) }} D t / m'_w = {{ "%.2f"|format(yaw_rad) }} rad
    exact; {{ "%.5g"|format(yaw_coefficient_printed) }} from the printed Eq 22 and 23
    coefficients, {{ "%.4f"|format(yaw_printed_rad) }} rad with the printed Eq 31 coefficient;
    maximum-moment roll for D = {{ "%g"|format(config.unfavourable_diameter_m) }} m,
    m' = {{ "%g"|format(config.unfavourable_mass_per_area_kg_per_m2) }}:
    {{ "%.3f"|format(roll_unfavourable_maximum_moment_rad) }} rad.
