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
