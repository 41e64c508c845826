# Notes of the spin stage's scored rows (results/spin/reproduced.csv): for each published id,
# which computation gave its value, as Jinja2 templates filled from the facts of
# workflow/studies/spin.py (`printed` holds the published values as printed). The rows of
# Appendix B's table take their column's note: the key is the id without its rate (b-dt for
# b-dt-12).
b-dt: floor(spin period / {{ steps_per_period }})
b-radius: clamped A.15 coefficient, delta, one m_r update
b-mass: 3 x {{ "%g"|format(joint_factor) }} x (tube + elements)
b-ixx: M (s^2/3 + R^2/2) = M s^2
b-izz: M R^2
b-precess: >-
  {{ "first-principles model, closed cylinders" if closed_ends else "model, lateral surfaces" }}
budget-deg-week: budget rule {{ budget_rule }}
selected-rate: precession source {{ precession_source }}
weekly-precession: >-
  {{ extrapolation_rule }} extrapolation of the {{ precession_source }} 24-h precession
margin-pct: >-
  requirement / weekly precession - 1 (against {{ "%g"|format(requirement_deg) }} deg, not the
  {{ printed["budget-deg-week"] }} budget)
inertia-ratio: three-stick rigid model at the chosen rate
