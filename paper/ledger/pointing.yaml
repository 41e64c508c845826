# Ledger entries of the pointing chapter (rule pointing) whose words are templates so far: for
# each ledger id, its topic, what the source says, what we found and the evidence, as Jinja2
# templates filled from the facts that workflow/studies/pointing.py computes (`printed` holds
# the published values as printed). Plain text: the ledger is escaped for LaTeX.
pointing-feed-supports:
  topic: "App. A: the feed-support geometry behind the Delta eps/theta table"
  source_says: >-
    l/D is 'an easily computed function of f/D'; table {{ printed.appA_ratio_05 }},
    {{ printed.appA_ratio_10 }}, {{ printed.appA_ratio_20 }}.
  finding: >-
    Straight supports from the rim to the focus of a sphere of radius 2f (the reflector of
    App. B) reproduce all three entries; a paraboloid rim does not. Eq A-2 is the small-strain
    limit: intersecting the lengthened and shortened supports exactly changes nothing at these
    strains.
  evidence: >-
    Delta eps/theta (f/D = {% for row in thermal %}{{ "%g"|format(row.f_over_d) }}{{ ", " if not loop.last }}{% endfor %}):
    sphere {% for row in thermal %}{{ "%.4f"|format(row.sphere) }}{{ ", " if not loop.last }}{% endfor %};
    paraboloid {% for row in thermal %}{{ "%.4f"|format(row.paraboloid) }}{{ ", " if not loop.last }}{% endfor %};
    exact geometry at Delta eps = 1e-3 {% for row in thermal %}{{ "%.4f"|format(row.exact_1e3) }}{{ ", " if not loop.last }}{% endfor %}.
pointing-feed-mass:
  topic: "Secs. 3.5 and 5.1: minimum feed mass for gravity-gradient stability"
  source_says: >-
    m_feed/m_refl of about {{ printed.s51_feed_05 }}, {{ printed.s51_feed_10 }} and
    {{ printed.s51_feed_20 }} for f/D = 0.5, 1 and 2 (reflector mass uniform, supports
    massless).
  finding: >-
    The table follows App. B's reflector: a {{ feed_table_shape }} of radius 2f, mass uniform
    per unit {{ feed_table_distribution }} area, point feed at the focus, gives its f/D = 0.5
    and 1 entries; Eq 53's C_i follows the {{ reflector_shape }} (mass per unit
    {{ reflector_mass_distribution }} area). No reflector model gives
    {{ printed.s51_feed_20 }} at f/D = 2: every one needs more feed (evidence), so the entry is
    rounded loosely ('approximate'), on the unsafe side.
  evidence: >-
    Minimum feed ratio by model (f/D = 0.5, 1, 2):
    {% for model in feed_models %}{{ model.model }}: {% for ratio in model.ratios %}{{ "%.4f"|format(ratio) }}{{ ", " if not loop.last }}{% endfor %}{{ "; " if not loop.last }}{% endfor %};
    C_i and I_zz/I_xx at feed 1/2, f/D = 1:
    {% for variant in feed_variants %}{{ variant.model }} {{ "%.5f"|format(variant.inertia.coefficient) }}, {{ "%.4f"|format(variant.inertia.ratio) }}{{ "; " if not loop.last }}{% endfor %}.
pointing-eq53-omega:
  topic: "Sec. 5.1, Eqs 53 and 60: Omega^2 at {{ \"%g\"|format(example_altitude_km) }} km"
  source_says: >-
    Omega^2 = {{ printed.eq53_omega2 }} (rad/s)^2; theta_0 = {{ printed.eq53_pitch }}/(m'D),
    theta_2 = {{ printed.eq60_pitch }}/(m'D).
  finding: >-
    The chapter's own table ({{ printed.s51_omega2_500 }}e-6) and mu/R^3 disagree with the
    example's {{ printed.eq53_omega2 }}: one misprinted digit, carried into Eqs 53 and 60. With
    the consistent inputs both errors are larger.
  evidence: >-
    Omega^2({{ "%g"|format(example_altitude_km) }} km) = {{ "%.4e"|format(rate_squared) }}
    exact, {{ "%.4e"|format(table_rate_squared) }} by the Sec. 5.1 table's formula;
    theta_0 m'D = {{ "%.4f"|format(theta0) }} (stated inputs) and
    {{ "%.4f"|format(theta0_consistent) }} (exact C_m, table Omega^2);
    theta_2 m'D = {{ "%.4f"|format(theta2) }} and {{ "%.4f"|format(theta2_consistent) }}.
pointing-eq59-ps:
  topic: Sec. 5.1, after Eq 59
  source_says: The assumed value of p_s is {{ printed.eq59_ps }} N/m2.
  finding: >-
    A misprint for {{ "%g"|format(design_pressure) }} N/m2 (Sec. 3.3): only that value gives
    Eq 60.
  evidence: >-
    theta_2 m'D = {{ "%.4f"|format(theta2) }} with {{ "%g"|format(design_pressure) }} N/m2,
    {{ "%.2f"|format(theta2_printed_pressure) }} with {{ printed.eq59_ps }}.
pointing-anchor:
  topic: >-
    Sec. 5.3, Eqs 68-69: the anchor example at {{ "%.0f"|format(anchor_altitude_km) }} km
  source_says: >-
    (m' z_a m_a/m_r)_min = {{ printed.eq68_example }} (from Figure 4), so
    z_a = {{ printed.eq69_length }} m.
  finding: >-
    Eq 68 with the chapter's own P_d and Omega^2 at {{ "%.0f"|format(anchor_altitude_km) }} km
    gives {{ "%.2f"|format(anchor_minimum) }}, and no reading of it more than
    {{ "%.2f"|format(anchor_highest_reading) }} (evidence); {{ printed.eq68_example }} would
    need P_d {{ "%.0f"|format(anchor_needed_excess_percent) }} % above the Sec. 3.2 table at
    {{ "%.0f"|format(anchor_altitude_km) }} km; a curve through the
    {{ "%.0f"|format(anchor_lower_km) }} and {{ "%.0f"|format(anchor_upper_km) }} km rows alone
    gives {{ "%.2f"|format(anchor_skipping) }} there, so Figure 4 was perhaps drawn without the
    {{ "%.0f"|format(anchor_altitude_km) }} km row. Eq 69 is the source's arithmetic on that
    reading, {{ "%g"|format(anchor_margin) }} x {{ printed.eq68_example }} /
    ({{ "%g"|format(anchor_mass_per_area) }} x {{ "%g"|format(anchor_mass_ratio) }}) =
    {{ "%.0f"|format(anchor_length_printed_m) }} m; with Eq 68 evaluated the cable is
    {{ "%.1f"|format(anchor_length_km) }} km
    ({{ "%+.0f"|format(anchor_length_excess_percent) }} %).
  evidence: >-
    P_d({{ "%.0f"|format(anchor_altitude_km) }} km) = {{ "%.3g"|format(anchor_pressure) }} N/m2,
    Omega^2 = {{ "%.4e"|format(anchor_rate_squared) }}: minimum
    {{ "%.4f"|format(anchor_minimum) }} (stated C_m), {{ "%.4f"|format(anchor_minimum_exact) }}
    (exact C_m); z_a = {{ "%.0f"|format(anchor_length_m) }} m; {{ printed.eq68_example }} needs
    P_d = {{ "%.3g"|format(anchor_needed_pressure) }} N/m2; the {{ anchor_readings }} readings
    give {{ "%.4f"|format(anchor_least_reading) }} to {{ "%.4f"|format(anchor_highest_reading) }}
    (highest: {{ anchor_highest_reading_name|join(", ") }}); a curve through the
    {{ "%.0f"|format(anchor_lower_km) }} and {{ "%.0f"|format(anchor_upper_km) }} km rows alone
    (log-linear, printed C_m) gives {{ "%.4f"|format(anchor_skipping) }} at
    {{ "%.0f"|format(anchor_altitude_km) }} km,
    {{ "the printed digits" if anchor_skipping_matches else "not the print" }}, but nothing in
    the text says that Figure 4 was drawn so.
pointing-roll-factor:
  topic: "Sec. 5.3: restoring moment of the anchor cable in roll"
  source_says: >-
    The roll restoring moment is the pitch moment T l theta times approximately
    (1 + l/(4 l_a)).
  finding: >-
    Anchor equilibrium under the lateral gravity gradient tilts the cable back by
    l phi/(3 z_a + l_a), so the factor is 1 + l/(3 z_a + l_a); with z_a close to l + l_a this
    is the chapter's 1 + l/(4 l_a) when l << l_a, and slightly less otherwise.
  evidence: >-
    Factor exact / approximate (m_a/m = {{ "%.4f"|format(anchor_over_system) }}):
    {% for row in roll_factors %}l/l_a {{ "%g"|format(row.harness_ratio) }}: {{ "%.5f"|format(row.exact) }} / {{ "%.5f"|format(row.approximate) }}{{ ", " if not loop.last }}{% endfor %}.
pointing-penumbra-fraction:
  topic: "Sec. 3.3: penumbra crossing against the orbital period"
  source_says: >-
    Eight seconds is less than 1/{{ printed.s33_period_over_penumbra }} of the orbital period
    ({{ "%.0f"|format(penumbra_altitude_km) }} km).
  finding: >-
    The crossing is about 1/{{ "%.0f"|format(period_over_penumbra) }} of the period, not below
    1/{{ printed.s33_period_over_penumbra }}; the conclusion (a short transient against the
    pitch period) is unchanged.
  evidence: >-
    Crossing {{ "%.2f"|format(penumbra_time_s) }} s (Sun {{ "%.3f"|format(sun_diameter_deg) }}
    deg across, Omega {{ "%.4e"|format(orbital_rate_rad_per_s) }} rad/s); period
    {{ "%.0f"|format(period_s) }} s; ratio {{ "%.2e"|format(penumbra_over_period) }}
    = 1/{{ "%.0f"|format(period_over_penumbra) }}; from perihelion to aphelion
    1/{{ "%.0f"|format(least_period_ratio) }} to 1/{{ "%.0f"|format(greatest_period_ratio) }},
    at any altitude.
pointing-omega-table:
  topic: Sec. 5.1 table of Omega^2 against altitude
  source_says: >-
    Omega^2 x 1e6 = {{ omega_printed|join(", ") }} (rad/s)^2 for h = 0 to GEO.
  finding: >-
    The table is G R^2/(R + h)^3 with the chapter's G = {{ "%g"|format(omega_table_gravity) }}
    m/s2 (Eqs 12 and 15) and R = {{ "%.1f"|format(omega_table_radius_km) }} km (2e7/pi m, the
    metre's quarter meridian): it reproduces {{ omega_table_rounds }} of the
    {{ omega_table_entries }} entries, against {{ omega_exact_rounds }} for mu/(R + h)^3 with
    mu = {{ "%.6e"|format(gravitational_parameter) }} m3/s2 and the mean radius
    {{ "%g"|format(earth_radius_km) }} km. The table's h = 0 entry fixes G/R, and so R. The
    source's Omega^2 differs from the exact one by the amounts in the evidence; the design
    analysis keeps the exact orbit.
  evidence: >-
    R implied by the h = 0 entry, G/Omega^2: {{ "%.1f"|format(omega_implied_radius_km) }} km.
    Source formula / exact - 1:
    {% for row in omega_offsets %}{{ "%.0f"|format(row.altitude_km) }} km {{ "%+.3f"|format(row.percent) }} %{{ ", " if not loop.last }}{% endfor %};
    exact at
    {% for row in omega_exact_misses %}{{ "%.0f"|format(row.altitude_km) }} km {{ "%.5f"|format(row.omega2_exact_e6) }} (printed {{ "%g"|format(row.printed) }}){{ ", " if not loop.last }}{% endfor %}.
pointing-atmosphere:
  topic: Sec. 3.2 table of the drag pressure P_d
  source_says: >-
    P_d = rho V^2 C_N / 2 from {{ printed.s32_pd_300 }} N/m2 at 300 km to
    {{ printed.s32_pd_1000 }} at 1000 km.
  finding: >-
    The table is not the 1976 Standard Atmosphere (moderate solar activity): it is
    {{ "%.1f"|format(density_ratio_least) }} to {{ "%.1f"|format(density_ratio_greatest) }}
    times denser, by a factor that mostly grows with altitude, the signature of a hotter (high
    solar activity) thermosphere. The chapter's own table is used for every other result.
  evidence: >-
    Printed / 1976 standard:
    {% for row in atmosphere %}{{ "%.0f"|format(row.altitude_km) }} km {{ "%.2f"|format(row.ratio) }}{{ ", " if not loop.last }}{% endfor %};
    a constant factor (C_N, a speed convention, a unit) scales every ratio alike, and the
    ratios spread by a factor {{ "%.2f"|format(density_ratio_spread) }}.
pointing-cm:
  topic: "App. B: drag moment coefficient C_m and drag coefficient C_d"
  source_says: >-
    C_m = {{ printed.appB_cm_05 }}, {{ printed.appB_cm_10 }}, {{ printed.appB_cm_20 }}
    (f/D = 0.5, 1, 2); C_d = {{ printed.appB_cd_05 }}, {{ printed.appB_cd_10 }},
    {{ printed.appB_cd_20 }}.
  finding: >-
    Eq B-8 evaluated exactly, and an independent surface integration of the Newtonian pressure
    with the moment taken about the vertex, agree
    {% if integration_gap <= integration_round_off %}to round-off (below {{ "%.2g"|format(integration_round_off) }}){% else %}to {{ "%.2g"|format(integration_gap) }}{% endif %}.
    12 theta - 8 sin 2theta + sin 4theta cancels to 6.4 theta^5 - 3.05 theta^7 + ...: the
    printed entries at
    f/D = {% for ratio in leading_ratios %}{{ "%g"|format(ratio) }}{{ ", " if not loop.last }}{% else %}none{% endfor %}
    are that leading term, at
    f/D = {% for ratio in exact_ratios %}{{ "%g"|format(ratio) }}{{ ", " if not loop.last }}{% else %}none{% endfor %}
    the exact value; at
    f/D = {% for ratio in between_ratios %}{{ "%g"|format(ratio) }}{{ ", " if not loop.last }}{% else %}none{% endfor %}
    they lie between the two, reached by none of the searched ways of losing digits
    (evidence). The C_d column is Eq B-10 of the printed C_m; at
    f/D = {% for ratio in tie_ratios %}{{ "%g"|format(ratio) }}{{ ", " if not loop.last }}{% else %}none{% endfor %}
    that is a tie, printed rounded down. The Sec. 3.2 moment table is built on the printed
    C_m; the design analysis keeps the exact one.
  evidence: >-
    {% for row in coefficients %}f/D = {{ "%g"|format(row.f_over_d) }}: exact {{ "%.5g"|format(row.cm) }} (surface integral {{ "%.5g"|format(row.cm_numerical) }}),
    leading term {{ "%.5g"|format(row.cm_leading) }} ({{ "%+.2f"|format(row.leading_percent) }} % from exact),
    printed {{ "%g"|format(row.cm_printed) }} ({{ "%+.2f"|format(row.printed_percent) }} %);
    {{ row.ways }} ways searched, {{ row.hits }} give the printed digits, nearest
    {{ row.nearest }} {{ "%.5g"|format(row.nearest_value) }}; C_d of the printed C_m
    {{ "%.6g"|format(row.cd_from_printed_cm) }} (printed {{ "%g"|format(row.cd_printed) }}),
    exact {{ "%.4g"|format(row.cd) }}{{ "; " if not loop.last }}{% endfor %}.
pointing-solar-cap:
  topic: "Sec. 3.3, Eqs 5-7: the solar moment coefficient k_s"
  source_says: >-
    k_s = (1/24)(D/f) sin 2gamma, Eq 5 for a strip of chord D applied to the whole disc.
  finding: >-
    Integrating the reflected-light pressure over the spherical cap (no shading) gives exactly
    (1/32)(D/f) sin 2gamma: the chords away from the centre line are shorter than D, so Eq 7
    overstates the moment by 4/3. The chapter's k_s values follow Eq 7; results that use k_s
    (Eqs 10-12, 22-32, 37-40, 58-60) are conservative by that factor.
  evidence: >-
    Cap integration at gamma = {{ "%g"|format(sun_angle_deg) }} deg:
    {% for row in coefficients %}f/D = {{ "%g"|format(row.f_over_d) }}: {{ "%.5f"|format(row.ks_cap) }}{{ ", " if not loop.last }}{% endfor %};
    ratio to Eq 7 = {{ "%.4f"|format(cap_ratio) }}.
pointing-moment-table:
  topic: Sec. 3.2 table of M_d against D and f/D at 500 km
  source_says: >-
    M_d = C_m (pi/4) P_d D^3 with P_d = {{ printed.s32_pd_500 }} N/m2:
    {{ printed.s32_md_05_100 }}, {{ printed.s32_md_05_300 }}, {{ printed.s32_md_05_1000 }} N m
    (f/D = 0.5) ...
  finding: >-
    Eq 2 with App. B's printed C_m gives the
    f/D = {% for ratio in printed_cm_ratios %}{{ "%g"|format(ratio) }}{{ ", " if not loop.last }}{% endfor %}
    rows, with Eq B-8's unrounded C_m the others; the entries listed in the evidence miss by a
    unit of their last digit (the 100 m column, rounded up) or by less than
    {{ "%g"|format(moment_slip_percent) }} % (C_m close to, but not equal to, the printed one),
    whichever C_m is used. The design table uses the exact C_m: the printed one is
    {% for percent in printed_cm_percent %}{{ "%+.1f"|format(percent) }} %{{ ", " if not loop.last }}{% endfor %}
    (f/D = {% for row in coefficients %}{{ "%g"|format(row.f_over_d) }}{{ ", " if not loop.last }}{% else %}none{% endfor %})
    from it.
  evidence: >-
    Nearest of the exact, printed and leading-term C_m:
    {% for miss in moment_misses %}f/D = {{ "%g"|format(miss.f_over_d) }}, D = {{ "%g"|format(miss.diameter_m) }} m: {{ miss.nearest }} {{ "%.4g"|format(miss.value) }} (printed {{ miss.printed }}, {{ "%+.2f"|format(miss.percent) }} %){{ "; " if not loop.last }}{% endfor %};
    C_m implied by each printed moment:
    {% for row in implied_cm %}f/D = {{ "%g"|format(row.f_over_d) }}: {% for value in row["values"] %}{{ "%.4g"|format(value) }}{{ ", " if not loop.last }}{% endfor %}{{ "; " if not loop.last }}{% endfor %};
    exact C_m {% for row in coefficients %}{{ "%.4g"|format(row.cm) }}{{ ", " if not loop.last }}{% endfor %}.
pointing-crossover:
  topic: "Secs. 4.5 and 5.4: where solar pressure overtakes drag"
  source_says: >-
    Above {{ printed.s45_solar_over_drag_km }} km the maximum solar moment exceeds the steady
    drag moment (Sec. 4.5); the second-harmonic solar response exceeds the steady drag response
    above {{ printed.s54_harmonic_over_steady_km }} km (Sec. 5.4).
  finding: >-
    Both statements compare k_s p_s with C_m P_d (Eq 59 with amplification 1 against Eq 52),
    so they share one crossover, and it is lower than either: both statements hold, but the
    thresholds are not where the text puts them. No reading of the comparison reaches them
    (evidence: p_s of Eq 3 or the design value, printed or exact C_m, the table read
    log-linearly or linearly).
  evidence: >-
    k_s p_s = {{ "%.3e"|format(solar_moment_pressure) }} N/m2 equals C_m P_d at
    {{ "%.0f"|format(crossover_km) }} km (C_m = {{ "%g"|format(stated_moment_coefficient) }}) or
    {{ "%.0f"|format(crossover_exact_km) }} km (exact C_m), log-linear in the Sec. 3.2 table;
    the {{ crossover_readings }} readings give {{ "%.0f"|format(crossover_least_km) }} to
    {{ "%.0f"|format(crossover_highest_km) }} km
    (highest: {{ crossover_highest_name|join(", ") }}).
