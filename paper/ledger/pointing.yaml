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
