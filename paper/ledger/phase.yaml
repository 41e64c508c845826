# Ledger entries of the phase stage (seed 003 ch. 2): for each ledger id, its topic, what the
# source says, what we found and the evidence, as Jinja2 templates filled from the facts that
# workflow/studies/phase.py computes (`printed` holds the published values as printed,
# workflow/resources/published/phase.csv). Plain text: the ledger is escaped for LaTeX. The
# words of the searched Table I formulations (lss.phase_study.half_power_width_search's keys)
# are set at the head of each field that names them.
phase-table1-hpw-p0:
  topic: Table I, half-power width of the uniform aperture
  source_says: '{{ printed["t1-hpw-p0"] }} lambda/D for p = 0'
  finding: >-
    {% set formulations = {"exact": "exact half-power point", "level": "%g dB below the peak"|format(settings.hpw_search_level_db), "table_nearest": "table at step %g in u, nearest entry"|format(settings.hpw_search_table_step_u), "table_interpolated": "table at step %g in u, interpolated"|format(settings.hpw_search_table_step_u)} -%}
    the half-power width of (2 J1(u)/u)^2 is
    {{ "%.3f"|format(uniform.half_power_width_lambda_over_d) }} lambda/D, which
    {{ "cut off at" if width_search.uniform_truncated else "neither rounds nor cuts off to" }}
    the printed digits gives the printed value;
    {% if width_search.whole_column %}{% for o in width_search.whole_column %}{{ formulations[o.formulation] }} ({{ o.rule }}){% if not loop.last %}, {% endif %}{% endfor %}
    would give the whole printed column{% else %}no formulation searched gives the whole printed column (cut
    off, the exact widths miss p = {{ width_search.exact_cut_misses|join(", ") }}), so this
    entry alone has a cut-off last digit{% endif %}
  evidence: >-
    {% set formulations = {"exact": "exact half-power point", "level": "%g dB below the peak"|format(settings.hpw_search_level_db), "table_nearest": "table at step %g in u, nearest entry"|format(settings.hpw_search_table_step_u), "table_interpolated": "table at step %g in u, interpolated"|format(settings.hpw_search_table_step_u)} -%}
    half-power point u = {{ "%.5f"|format(uniform.half_power_u) }}, width 2u/pi =
    {{ "%.5f"|format(uniform.half_power_width_lambda_over_d) }} lambda/D. Printed widths of
    p = {{ width_search.printed_p|join(", ") }} reproduced by:
    {% for o in width_search.outcomes %}{{ formulations[o.formulation] }}, {{ o.rule }}: {% if o.hits %}{% for p in o.hits %}p = {{ p }}{% if not loop.last %}, {% endif %}{% endfor %}{% else %}none{% endif %}{% if not loop.last %}; {% endif %}{% endfor %}
phase-eq35:
  topic: Eq. 35, gain of quadratic errors with quadratic illumination
  source_says: >-
    G = (3piA/lambda^2){16X^2 - 96 d2 [X(I0-K0+I4-K4) - (G2-I2)^2]} (bracket as printed, X =
    J1/u - G0)
  finding: >-
    squaring Eq. 34 gives 2(G2-I2)^2 inside the bracket (as Eq. 31 has 2(F2-H2)^2); the
    printed factor 1 halves the error's contribution to the side lobes
  evidence: >-
    at rms {{ "%g"|format(eqs.rms_rad) }} rad the first side-lobe peak is
    {{ "%.6f"|format(eqs.eq35.direct.gain) }} by direct integration,
    {{ "%.6f"|format(eqs.eq35.corrected.gain) }} with the factor 2 and
    {{ "%.6f"|format(eqs.eq35.printed.gain) }} as printed (error-free
    {{ "%.6f"|format(eqs.eq35.error_free) }})
phase-eq32-azimuth:
  topic: Sec. 3.3, form of the quadratic error
  source_says: delta = 2 sqrt(3) rms rho^2 cos(phi')
  finding: >-
    Eqs. 32-35 use J2 cos 2phi and J4 cos 4phi, i.e. delta = 2 sqrt(3) rms rho^2 cos(2 phi');
    both forms have the same rms, only the cos 2phi' form matches Eq. 35
  evidence: >-
    gain at u = {{ "%.3f"|format(eqs.eq35_azimuth.u) }}, rms {{ "%g"|format(eqs.rms_rad) }}:
    cos 2phi' direct {{ "%.6f"|format(eqs.eq35_azimuth.cos2_direct) }}, cos phi' direct
    {{ "%.6f"|format(eqs.eq35_azimuth.cos1_direct) }}, Eq. 35 corrected
    {{ "%.6f"|format(eqs.eq35_azimuth.eq35_corrected) }}
phase-eq29-harmonic:
  topic: Eqs. 18, 27, 29, harmonic of the second-order term
  source_says: >-
    the g^2 term carries J_n and cos(n phi) (Eq. 18) or J_2n cos(n phi) (Eqs. 27, 29)
  finding: >-
    Eq. 17 gives J_2n cos(2n phi); Eqs. 22, 26 and 31 use the right harmonic, so only the
    intermediate equations are misprinted
  evidence: >-
    quadratic taper, linear error, phi = pi/8, u = 3, rms {{ "%g"|format(eqs.rms_rad) }}:
    direct {{ "%.6f"|format(eqs.eq29.direct) }}, Eq. 31 {{ "%.6f"|format(eqs.eq29.eq31) }},
    with cos(n phi) {{ "%.6f"|format(eqs.eq29.printed_harmonic) }}
phase-eq51:
  topic: Eq. 51, gain pattern of small-scale (scallop) errors
  source_says: G(u) = 4[u J0(2s) J1(u) - 2s J0(u) J1(2s)]^2 / (u^2 - 2 d2)^2
  finding: >-
    Eq. 50 (Lommel's integral) has (u^2 - 4 d2); with the printed 2 the on-axis value is
    {{ "%.4g"|format(eq51_axis_ratio) }} times Eq. 52
  evidence: >-
    rms {{ "%g"|format(eqs.eq51.rms_rad) }} rad, u = {{ eqs.eq51.u }}: direct integration
    (n = {{ eqs.eq51.direct_n|int }}) {{ eqs.eq51.direct|map("round", 6)|list }}, corrected
    {{ eqs.eq51.corrected|map("round", 6)|list }}, printed
    {{ eqs.eq51.printed|map("round", 6)|list }}; Eq. 52 {{ "%.6f"|format(eqs.eq51.eq52) }}
phase-eq53:
  topic: Eq. 53, scallop pattern relative to its on-axis gain
  source_says: G/G(0) = 4J^2/(u^2-4d2)^2 [2 J0(2s)/J1(2s) - 2s J0(u)]^2
  finding: >-
    dividing Eq. 51 by Eq. 52 gives 4 d2/(u^2-4d2)^2 [u J1(u) J0(2s)/J1(2s) - 2s J0(u)]^2;
    the printed form lacks u J1(u) and is not 1 on axis
  evidence: >-
    rms {{ "%g"|format(eqs.eq53.rms_rad) }} rad, u = {{ eqs.eq53.u }}: printed
    {{ eqs.eq53.printed|map("round", 6)|list }}, corrected
    {{ eqs.eq53.corrected|map("round", 6)|list }}, direct
    {{ eqs.eq53.direct|map("round", 6)|list }}
phase-eq68:
  topic: Eq. 68, side-lobe increment of random element errors
  source_says: Delta = (e^{-sigma^2} - 1)/N^2
  finding: >-
    Eq. 67 gives a positive increment (1 - e^{-sigma^2})(EF - P0)/(N^2 G0); the printed sign
    is reversed. Dropping EF - P0 and G0 (the 'C << L' step) changes it by the factor
    (EF - P0)/G0, which exceeds 1 once G0 < EF - P0
  evidence: >-
    N = {{ checks.elements_per_side }}, sigma = {{ "%g"|format(checks.sigma_rad) }} rad, first
    side lobe X = {{ "%.4f"|format(checks.x_sidelobe) }}: printed
    {{ "%.6f"|format(checks.eq68_printed_sign) }}, sign corrected
    {{ "%.6f"|format(checks.eq68_corrected) }}, Eq. 67 exact
    {{ "%.6f"|format(checks.eq67_exact) }}; Monte Carlo ({{ checks.monte_carlo_trials }}
    trials) agrees with Eq. 64 within {{ "%.2f"|format(max_z) }} standard errors at
    {{ monte_carlo_angles }} angles
phase-eq84:
  topic: Eq. 84, grating side-lobe increment of the checkerboard
  source_says: 16 sin^2(N pi/2 tan phi) tan^2(pi/2 tan phi) tan^2 d / (N^2 pi^4 tan^2 d)
  finding: >-
    the denominator is N^2 pi^4 tan^2(phi): with tan^2 d there the increment would not depend
    on the error; Eq. 85 (16/pi^4 tan^2 d at phi = pi/4) follows from the corrected form
  evidence: >-
    N = {{ checks.elements_per_side }}, tan phi = {{ "%g"|format(checks.eq84_tan_phi) }}:
    {% for g in checks.eq84 %}d = {{ "%g"|format(g.delta_rad) }}: array sum {{ "%.6g"|format(g.direct) }}, corrected {{ "%.6g"|format(g.corrected) }}, printed {{ "%.6g"|format(g.printed) }}{% if not loop.last %}; {% endif %}{% endfor %};
    at phi = pi/4 array sum / Eq. 85:
    {% for g in checks.grating %}{{ "%.6g"|format(g.direct) }}/{{ "%.6g"|format(g.limit) }}{% if not loop.last %}, {% endif %}{% endfor %}
phase-eq82:
  topic: Eqs. 82-83, limit at the checkerboard grating lobe
  source_says: >-
    lim sin(pi L/lambda sin th cos ph) / cos^2(pi C/lambda sin th cos ph) = N (-1)^(N/2)
  finding: >-
    the finite limit is that of sin X / cos(X/N) (first power, argument 2 pi C/lambda sin th
    cos ph), and it is -(-1)^(N/2) N; the sign drops out of Eq. 84 because the limit is
    squared
  evidence: >-
    N = {{ eqs.eq82.elements_per_side }}, X/N = pi/2 - 1e-7: sin X / cos(X/N) =
    {{ "%.6f"|format(eqs.eq82.ratio_cos) }}, sin X / cos^2(X/N) =
    {{ "%.6g"|format(eqs.eq82.ratio_cos_squared) }}, printed limit
    {{ "%g"|format(eqs.eq82.printed_limit) }}
phase-surface-to-phase:
  topic: Sec. 6, rms phase of a lambda/50 and lambda/16 surface
  source_says: >-
    'Even at lambda/50 ... the power loss due to errors is {{ printed["s6-loss-lambda50"] }}
    percent'
  finding: >-
    the source does not state the surface-to-phase conversion; we assume
    {{ "%g"|format(settings.surface_path_factor) }} x (2 pi/lambda) x surface rms (normal
    incidence), and the {{ printed["s6-loss-lambda50"] }} % then holds for every error type,
    not only the random one
  evidence: >-
    lambda/50 -> {{ "%.4f"|format(phase50) }} rad: e^(-rms^2) loss
    {{ "%.2f"|format(loss50_ruze_pct) }} %, exact losses
    {{ "%.2f"|format(loss50_exact_pct[0]) }}-{{ "%.2f"|format(loss50_exact_pct[1]) }} %;
    lambda/16 -> {{ "%.4f"|format(phase16) }} rad: exact losses
    {{ "%.1f"|format(loss16_exact_pct[0]) }}-{{ "%.1f"|format(loss16_exact_pct[1]) }} %
    (1 - rms^2 predicts {{ "%.1f"|format(loss16_spencer_pct) }} %)
phase-eq37:
  topic: Eq. 37, rms phase error of a spherical reflector
  source_says: rms = (1/6) sqrt(7/5) (pi/256) (D/lambda) / (F/D)^3
  finding: >-
    Eq. 37 keeps the leading rho^4 term of the path error (twice the sag difference at normal
    incidence); the exact ray path is smaller, by a margin that grows as the dish deepens
  evidence: >-
    D/lambda = {{ "%g"|format(settings.spherical_diameter_over_wavelength) }}:
    {% for r in spherical %}F/D {{ "%g"|format(r.f_over_d) }}: Eq. 37 {{ "%.4f"|format(r.rms_eq37_rad) }} rad, exact {{ "%.4f"|format(r.rms_exact_rad) }} rad (ratio {{ "%.4f"|format(r.rms_ratio) }}); gain {{ "%.4f"|format(r.gain_eq36_eq37) }} vs {{ "%.4f"|format(r.gain_exact_path) }}{% if not loop.last %}; {% endif %}{% endfor %}
phase-spherical-sidelobes:
  topic: Sec. 6, side lobes of the spherical reflector
  source_says: >-
    overall errors (spherical aberration, cos 2phi, grating side lobes) give a large side-lobe
    increment, about {{ printed["s6-sl-overall-lambda50"] }} dB down at lambda/50
  finding: >-
    the cos 2phi and grating increments are about {{ printed["s6-sl-overall-lambda50"] }} dB
    down, but the radially symmetric spherical error, on its quadratic taper, raises the first
    side lobe much less
  evidence: >-
    increments at lambda/50 (dB below the degraded main lobe):
    {% for o in overall50 %}{{ o.name }} {{ "%.1f"|format(o.db_down) }}{% if o.decrease %} (a decrease){% endif %}{% if not loop.last %}, {% endif %}{% endfor %}
phase-eq52-not-small-scale:
  topic: Eq. 52 and Figure 9, 'scallop error' main-lobe curve
  source_says: the scallop curve of Figure 9 comes from the large-n analysis (Eq. 52)
  finding: >-
    for delta = 2 rms rho cos(n phi') on a uniform aperture the exact on-axis gain is
    J1^2(2 rms)/rms^2 for every n >= 1, so Eq. 52 also is the exact main-lobe gain of the
    overall cos 2phi' error
  evidence: >-
    rms {% for r in eqs.axis_equivalence.rms_rad %}{{ "%g"|format(r) }}{% if not loop.last %}, {% endif %}{% endfor %}:
    cos 2phi' direct {% for v in eqs.axis_equivalence.linear_cos2_direct %}{{ "%.8f"|format(v) }}{% if not loop.last %}, {% endif %}{% endfor %};
    Eq. 52 {% for v in eqs.axis_equivalence.eq52 %}{{ "%.8f"|format(v) }}{% if not loop.last %}, {% endif %}{% endfor %}
phase-gaussian-errors:
  topic: Eq. 63, expectation of exp(i(d_mn - d_pq))
  source_says: e^{-sigma^2} for distinct elements, 'sigma_d ... assumed to be uniform'
  finding: >-
    e^{-sigma^2} = |<e^{i d}>|^2 holds for Gaussian phase errors; the Monte Carlo uses
    Gaussian errors. A uniform distribution of the same rms gives a different factor
  evidence: >-
    at rms {{ "%.4f"|format(phase16) }} rad: Gaussian
    {{ "%.4f"|format(distribution16.gaussian) }}, uniform
    {{ "%.4f"|format(distribution16.uniform) }}
phase-ruze-correlation:
  topic: Ruze's correlated random errors (beyond the source)
  source_says: >-
    the random-error band of Figure 9 'applies to both the analysis of Ruze ... and the
    square aperture results'
  finding: >-
    the exact expectation for a finite aperture (checked by Monte Carlo) agrees with Ruze's
    formula on axis; the wide-angle scattered power departs from Ruze's as c/D grows, because
    the formula takes every correlated pair to lie wholly inside the aperture
  evidence: >-
    {% for r in ruze_wide %}c/D {{ "%g"|format(r.c_over_d) }}, rms {{ "%g"|format(r.rms_rad) }}: g(0) MC {{ "%.4f"|format(r.axis_monte_carlo) }} +- {{ "%.4f"|format(r.axis_standard_error) }}, exact {{ "%.4f"|format(r.axis_exact) }}, Ruze {{ "%.4f"|format(r.axis_ruze) }}; scattered exact/Ruze {{ "%.3f"|format(r.wide_scattered_ratio_min) }}-{{ "%.3f"|format(r.wide_scattered_ratio_max) }} for u >= {{ "%g"|format(settings.ruze_wide_angle_u) }}; MC vs exact rms z {{ "%.2f"|format(r.monte_carlo_rms_z) }}{% if not loop.last %}; {% endif %}{% endfor %}
