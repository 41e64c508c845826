# Notes of the imperfection stage's scored rows (results/imperfection/reproduced.csv): for each
# published id, which computation gave its value, as Jinja2 templates filled from the facts of
# workflow/studies/imperfection.py (`worst[support][continuity]` the worst step).
imperfection_a03c_A: "exact solve, uniform EI: A = 6 x (coefficient of x^3)"
imperfection_a03d_C: "exact solve, uniform EI: C = coefficient of x"
imperfection_a04_x4: "exact solve, uniform EI: 24 x coefficient of (x/L)^4"
imperfection_a04_x3: "exact solve, uniform EI: 24 x coefficient of (x/L)^3"
imperfection_a04_x1: "exact solve, uniform EI: 24 x coefficient of x/L"
imperfection_a10_x4: "exact solve, uniform EI: 24 x coefficient of (x/L)^4"
imperfection_a10_x3: "exact solve, uniform EI: 24 x coefficient of (x/L)^3"
imperfection_a10_x2: "exact solve, uniform EI: 24 x coefficient of (x/L)^2"
imperfection_a05_w0_ss_centre: &uniform exact solve, uniform EI
imperfection_a11_w0_clamped_centre: *uniform
imperfection_eq24_factor: &worst_step >-
  worst step over alpha, beam theory, delta={{ "%g"|format(delta) }}
imperfection_eq24_alpha: &same_under_both beam theory; Eqs 2.3 give the same
imperfection_eq24_x: beam theory
imperfection_a09_factor: *worst_step
imperfection_a09_alpha: *same_under_both
imperfection_a15_factor: >-
  worst step over alpha solved with Eq A.12f's B1 = B2 (the thesis's procedure); beam theory
  gives {{ "%.6g"|format(worst.clamped.beam.k_of_w0) }}
imperfection_a15_alpha: >-
  worst step over alpha with Eq A.12f's B1 = B2; beam theory gives
  {{ "%.6g"|format(worst.clamped.beam.alpha) }}
imperfection_a15_x: >-
  with Eq A.12f's B1 = B2; beam theory gives {{ "%.6g"|format(worst.clamped.beam.x_over_l) }}
imperfection_a22_coefficient: >-
  first order as in the thesis; exact at delta={{ "%g"|format(delta) }}:
  {{ "%.5g"|format(largest_exact) }}
imperfection_a22_ratio: first order as in the thesis
imperfection_a22_n: "largest first-order max |eps| among n = {{ waves }}"
imperfection_a22_x_n1: &first_order_peak first order, largest |eps| over the half-beam
imperfection_a22_x_n3: *first_order_peak
imperfection_a22_x_n5: *first_order_peak
imperfection_a22_x_n7: *first_order_peak
