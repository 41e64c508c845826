# Ledger entries of the meteoroid stage (seed 003 ch. 4 and ch. 1 App. C): for each ledger id,
# its topic, what the source says, what we found and the evidence, as Jinja2 templates filled
# from the facts that workflow/studies/meteoroids.py computes (`printed` holds the published
# values as printed, workflow/resources/published/meteoroids.csv). Plain text: the ledger is
# escaped for LaTeX.
met-k-rounded-speed:
  topic: Number-density constant K computed with a rounded U
  source_says: >-
    K = {{ printed["ch4-density-constant"] }} particles/m^3, from Eq 5 with
    U = {{ printed["ch4-rms-speed"] }} km/s.
  finding: >-
    The source divided by U rounded to {{ law_digits.rms_speed_m_s }} digits; that reproduces
    its K (the row is scored so). U unrounded (from
    V_ave = {{ "%g"|format(average_speed_km_s) }} km/s by Eq 9) gives a
    K {{ "lower" if k_exact_lower else "higher" }} by the amount in the evidence.
  evidence: >-
    U = {{ "%g"|format(carried_u_km_s) }} km/s:
    K = {{ "%.4e"|format(source_law.number_density_constant) }};
    U = {{ "%.5f"|format(u_km_s) }} km/s:
    K = {{ "%.4e"|format(exact_law.number_density_constant) }}
    ({{ "%+.2f"|format(k_excess_percent) }} %).
met-rate-exponent:
  topic: Fracture-rate law multiplied out from the chapter's rounded factors
  source_says: >-
    N_f = {{ printed["ch4-rate-per-second"] }} d^{{ printed["ch4-rate-exponent"] }}
    fractures/m/s (d in cm), with the exponent
    1 - {{ printed["ch4-critical-mass-exponent"] }} gamma.
  finding: >-
    The chapter multiplies out U, K, the ratio {{ printed["ch4-ratio"] }} and
    m*(U) = {{ printed["ch4-critical-mass-coefficient"] }} d^{{ printed["ch4-critical-mass-exponent"] }}
    as it prints them; redone so (the rows are scored so) its coefficients and exponent follow.
    The exact exponent is 1 - gamma/{{ "%g"|format(mass_exponent) }}: the rounded
    1/{{ "%g"|format(mass_exponent) }} = {{ printed["ch4-critical-mass-exponent"] }} moves its
    second decimal; the coefficients move far below their printed digits.
  evidence: >-
    Carried digits: coefficient {{ "%.4e"|format(source_law.rate_coefficient_per_m_s) }} /m/s
    ({{ "%.4e"|format(source_rate_per_m_year) }} /m/yr),
    exponent {{ "%.4f"|format(source_law.rate_exponent) }}.
    Exact: coefficient {{ "%.4e"|format(exact_law.rate_coefficient_per_m_s) }} /m/s
    ({{ "%+.2f"|format(rate_excess_percent) }} %),
    exponent {{ "%.4f"|format(exact_law.rate_exponent) }};
    Eq 17 in closed form {{ "%.4e"|format(rate_per_m_s) }} /m/s.
met-c8-rounded-momentum:
  topic: Appendix C carries its intermediate values at their printed digits
  source_says: >-
    m_p V_p = {{ printed["c-particle-momentum"] }} N s, then Eq C-8
    uses {{ printed["c-momentum-as-used"] }}, giving {{ printed["c-single-impact"] }}/omega_c,
    {{ printed["c-undamped-error"] }} rad undamped,
    {{ printed["c-damped-coefficient"] }}/sqrt(g) damped and
    g = {{ printed["c-damping-appendix"] }} ({{ printed["c-damping-chapter"] }} in sec. 3.4).
  finding: >-
    The appendix goes on with each number as it prints it
    ({{ printed["c-momentum-as-used"] }}, {{ printed["c-single-impact"] }},
    {{ printed["c-impact-rate"] }}, {{ printed["c-impacts-in-life"] }},
    {{ printed["c-damped-impacts"] }}, {{ printed["c-damped-coefficient"] }}); redone so, its
    chain reproduces every printed value (the rows are scored so). The unrounded chain gives
    the higher values in the evidence; the design keeps the unrounded chain.
  evidence: >-
    Carried digits:
    theta1 omega = {{ "%.4e"|format(source_chain.single_impact_error_times_omega) }},
    undamped {{ "%.4e"|format(source_chain.undamped_error_rad) }} rad,
    damped {{ "%.4e"|format(source_chain.damped_error_coefficient) }}/sqrt(g),
    g = {{ "%.4e"|format(source_damping) }}.
    Unrounded: theta1 omega = {{ "%.4e"|format(pointing.single_impact_error_times_omega) }}
    ({{ "%+.2f"|format(chain_excess_percent.single_impact_error_times_omega) }} %),
    undamped {{ "%.4e"|format(pointing.undamped_error_rad) }} rad
    ({{ "%+.2f"|format(chain_excess_percent.undamped_error_rad) }} %),
    damped {{ "%.4e"|format(pointing.damped_error_coefficient) }}/sqrt(g)
    ({{ "%+.2f"|format(chain_excess_percent.damped_error_coefficient) }} %),
    g = {{ "%.4e"|format(damping) }} ({{ "%+.2f"|format(damping_excess_percent) }} %).
    Only the momentum rounded:
    theta1 omega = {{ "%.4e"|format(momentum_chain.single_impact_error_times_omega) }},
    g = {{ "%.4e"|format(momentum_damping) }}.
met-c17-rounded-impacts:
  topic: 2 sqrt(N_p) from the rounded impact count
  source_says: >-
    N_p = {{ printed["c-impacts-in-life"] }} impacts in 10 years,
    2 sqrt(N_p) = {{ printed["c-amplification"] }}.
  finding: >-
    The printed amplification is 2 sqrt of the impact count as printed (three digits), which
    the row is scored with; the unrounded count gives a slightly larger value.
  evidence: >-
    N_p = {{ "%.5g"|format(source_chain.impacts_in_life) }} carried
    as {{ "%.3g"|format(impacts_carried) }}:
    2 sqrt(N_p) = {{ "%.2f"|format(source_chain.life_amplification) }};
    unrounded N_p = {{ "%.5g"|format(pointing.impacts_in_life) }}:
    {{ "%.2f"|format(pointing.life_amplification) }}
    ({{ "%+.2f"|format(chain_excess_percent.life_amplification) }} %).
met-c7-misprint:
  topic: Eq C-7 lacks a factor pi
  source_says: >-
    theta1 = m_p V_p k_p / (C_i sqrt(2) m' D^3 omega_c) (Eq C-7); Eq C-8 then divides by
    0.15 x pi/sqrt(2).
  finding: >-
    Substituting Eqs C-4 and C-6 with x_i = D/(2 sqrt 2) gives C_i (pi/sqrt 2) in the
    denominator, as Eq C-8 uses; Eq C-7 as printed is a misprint and would give a different
    number.
  evidence: >-
    Derived: theta1 omega = {{ "%.4e"|format(pointing.single_impact_error_times_omega) }};
    Eq C-7 as printed: {{ "%.4e"|format(c7_printed) }}
    (ratio {{ "%.4f"|format(c7_ratio) }} = pi/2).
met-probability-period:
  topic: Which period and which estimate the 1 mm probability means
  source_says: >-
    For 1 mm rods and 1 km, the probability of a fracture in one year is
    about {{ printed["ch4-probability-1mm"] }}.
  finding: >-
    The chapter evaluates its printed law (the expected number stands for the probability
    while it is small); the rows are scored so. The figure holds for one year, as the text
    says; the exact law and its Poisson probability also round to the printed digits. Over ten
    years a fracture is almost certain.
  evidence: >-
    1 mm, 1 km, one year: printed law {{ "%.3f"|format(examples[1].printed_law_expected) }},
    exact law expected {{ "%.3f"|format(examples[1].expected_fractures) }},
    Poisson {{ "%.3f"|format(examples[1].poisson_probability) }}; ten years:
    Poisson {{ "%.3f"|format(one_mm_ten_years) }}. 1 cm, 1 km, 10 years:
    printed law {{ "%.4f"|format(examples[0].printed_law_expected) }},
    exact law expected {{ "%.4f"|format(examples[0].expected_fractures) }},
    Poisson {{ "%.4f"|format(examples[0].poisson_probability) }}.
met-eq8-scaling:
  topic: Eq 8 scaling checked against Appendix C's chain
  source_says: "theta_max = k m'^2 / (D^2 (omega^3 g)^(1/2))."
  finding: Logarithmic derivatives of the recomputed chain confirm the exponents.
  evidence: >-
    areal mass m': {{ "%.3f"|format(eq8.areal_mass) }};
    diameter D: {{ "%.3f"|format(eq8.diameter) }};
    control frequency omega (damped): {{ "%.3f"|format(eq8.control_frequency) }}
met-tubes:
  topic: Swept-area criterion applied to every rod of the structure
  source_says: The criterion suits solid unidirectional filamentary rods (ch. 4).
  finding: >-
    We apply it to the outer diameter of every rod, tubes included; a thin-walled tube is more
    easily holed, so for tubes the estimate is optimistic. Rods whose critical mass falls below
    the flux model's lower limit are flagged.
  evidence: >-
    {{ rods_below_model }} of {{ rod_sets }} rod sets lie below
    the {{ "%g"|format(flux_model_min_mass_g) }} g limit of the flux model.
