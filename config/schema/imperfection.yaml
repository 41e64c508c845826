# Schema of the `imperfection` block (Appendix A of seed 000).
type: object
additionalProperties: false
required:
  - delta_1
  - figure_alphas_1
  - sine_half_waves
  - delta_sweep_1
  - alpha_grid_points
  - profile_points
  - alpha_sweep_points
  - stiffness_profile_points
  - ledger_local_peak_alpha_1
properties:
  delta_1:
    type: number
    exclusiveMinimum: 0
    exclusiveMaximum: 1
  figure_alphas_1:
    type: array
    minItems: 4
    maxItems: 4
    items: {type: number, exclusiveMinimum: 0, maximum: 1}
  sine_half_waves:
    type: array
    minItems: 4
    maxItems: 4
    items: {type: integer, minimum: 1, maximum: 99, not: {multipleOf: 2}}
  delta_sweep_1:
    type: array
    minItems: 2
    items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  alpha_grid_points:
    type: integer
    minimum: 11
    maximum: 100001
  profile_points:
    type: integer
    minimum: 11
    maximum: 100001
  alpha_sweep_points:
    type: integer
    minimum: 3
    maximum: 100001
  stiffness_profile_points:
    type: integer
    minimum: 11
    maximum: 100001
  ledger_local_peak_alpha_1:
    type: number
    exclusiveMinimum: 0
    maximum: 1
