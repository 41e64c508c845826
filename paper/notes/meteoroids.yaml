# Notes of the meteoroid stage's scored rows (results/meteoroids/reproduced.csv): for each
# published id, which computation gave its value, as Jinja2 templates filled from the facts of
# workflow/studies/meteoroids.py. Ids without a note are computed as the row's quantity says.
ch4-density-constant: &source_chain_u >-
  the chapter's arithmetic, each step carried at its printed digits
  (U = {{ "%g"|format(carried_u_km_s) }} km/s)
ch4-critical-mass-coefficient: *source_chain_u
ch4-rate-per-second: &source_chain the chapter's arithmetic, each step carried at its printed digits
ch4-rate-per-year: *source_chain
ch4-rate-exponent: >-
  the chapter's arithmetic, each step carried at its printed digits
  (1 - {{ "%g"|format(carried_mstar_exponent) }} gamma)
ch4-probability-1cm: >-
  the printed law, expected fractures in {{ "%g"|format(examples[0].years) }} years
ch4-probability-1mm: >-
  the printed law, expected fractures in {{ "%g"|format(examples[1].years) }} year
ch4-flux-factor: quadrature of Eq 3 over the Gaussian velocity distribution
ch4-cylinder-factor: quadrature of the hit integral over the Gaussian velocity distribution
ch4-average-speed-factor: quadrature of the mean speed over the Gaussian velocity distribution
c-momentum-as-used: the momentum carried at two digits from Eq C-8 on
c-single-impact: &appendix_chain the appendix's arithmetic, each step carried at its printed digits
c-minutes-between-impacts: *appendix_chain
c-amplification: *appendix_chain
c-undamped-coefficient: *appendix_chain
c-undamped-error: *appendix_chain
c-damped-coefficient: *appendix_chain
c-damping-appendix: *appendix_chain
c-damping-chapter: *appendix_chain
