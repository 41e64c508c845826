# JSON Schema of the `foil` block of config/config.yaml (seed 003 ch. 3).
type: object
additionalProperties: false
required: [gravity_m_per_s2, foil_thickness_m, youngs_modulus_pa, yield_stress_pa, strip_width_m,
  strip_folded_length_m, strip_rolled_flat_length_m, strip_fold_count, fold_spacing_m,
  reading_resolution_m, figure5_theta0_deg, figure2_theta0_deg, figure2_tension_parameter_min,
  figure2_tension_parameter_max, eq10_check_divisor_1, tail_close_relative_1, square_side_in, square_removed_area_fraction,
  fit_max_undeployed_fraction, fit_target_deployed_fractions, fit_confidence,
  slip_last_digit_units_1, fold_angle_accuracy_deg, a2_effective_load_significant_figures,
  a2_contraction_over_reference_cases, b3_garbled_cases]
properties:
  gravity_m_per_s2: {type: number, minimum: 9.7, maximum: 9.9}
  foil_thickness_m: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
  youngs_modulus_pa: {type: number, exclusiveMinimum: 0}
  yield_stress_pa: {type: number, exclusiveMinimum: 0}
  strip_width_m: {type: number, exclusiveMinimum: 0}
  strip_folded_length_m: {type: number, exclusiveMinimum: 0}
  strip_rolled_flat_length_m: {type: number, exclusiveMinimum: 0}
  strip_fold_count: {type: integer, minimum: 1}
  fold_spacing_m: {type: number, exclusiveMinimum: 0}
  reading_resolution_m: {type: number, exclusiveMinimum: 0}
  figure5_theta0_deg: {type: number, minimum: 0, exclusiveMaximum: 90}
  figure2_theta0_deg:
    type: array
    minItems: 1
    items: {type: number, minimum: 0, exclusiveMaximum: 90}
  figure2_tension_parameter_min: {type: number, exclusiveMinimum: 0}
  figure2_tension_parameter_max: {type: number, exclusiveMinimum: 0}
  eq10_check_divisor_1: {type: number, minimum: 1}
  tail_close_relative_1: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  square_side_in: {type: number, exclusiveMinimum: 0}
  square_removed_area_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5}
  fit_max_undeployed_fraction: {type: number, exclusiveMinimum: 0, maximum: 1}
  fit_target_deployed_fractions:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  fit_confidence: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  slip_last_digit_units_1: {type: number, exclusiveMinimum: 0, maximum: 100}
  fold_angle_accuracy_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
  a2_effective_load_significant_figures: {type: integer, minimum: 1, maximum: 6}
  a2_contraction_over_reference_cases:
    type: array
    uniqueItems: true
    items: {type: integer, minimum: 1}
  b3_garbled_cases:
    type: array
    uniqueItems: true
    items: {type: integer, minimum: 1}
