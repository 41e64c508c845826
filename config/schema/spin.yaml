# Schema of the `spin` block (spin-rate selection, seed 000 ch. 3 and App. B).
type: object
additionalProperties: false
required:
  - precession_source
  - spin_rates_rev_per_hr
  - pointing_requirement_deg
  - desired_inertia_ratio_1
  - other_sources_allowance_1
  - budget_rule
  - attitude_adjustment_interval_days
  - extrapolation_rule
  - appendix_b_segment_length_m
  - appendix_b_error_coefficient_1
  - appendix_b_imperfection_law
  - appendix_b_mass_ratio_mode
  - steps_per_spin_period
  - solar_momentum_flux_pa
  - opacity_1
  - specular_reflection_1
  - diffuse_reflection_1
  - closed_ends
  - gravitational_constant_m3_per_kg_s2
  - earth_mass_kg
  - orbit_period_s
  - initial_right_ascension_deg
  - epoch_utc
  - duration_hr
  - astronomical_unit_m
  - first_cylinder_azimuth_deg
  - shadow_window_nodes
  - shadow_circumference_nodes
  - declination_table_margin_deg
  - integration_method
  - integration_rtol_1
  - integration_max_evaluations
  - history_samples
  - aliasing_phases
  - precession_model_gap_factor_min_1
  - study_budgets_deg_per_week
  - study_uncertainties_1
  - study_declinations_deg
properties:
  precession_source: {enum: [published, model]}
  spin_rates_rev_per_hr:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0, maximum: 600}
  pointing_requirement_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
  desired_inertia_ratio_1: {type: number, minimum: 1}
  other_sources_allowance_1: {type: number, minimum: 0, exclusiveMaximum: 1}
  budget_rule: {enum: [divide, subtract]}
  attitude_adjustment_interval_days: {type: number, exclusiveMinimum: 0, maximum: 365}
  extrapolation_rule: {enum: [linear, random_walk]}
  appendix_b_segment_length_m: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4}
  appendix_b_error_coefficient_1: {type: number, exclusiveMinimum: 0, maximum: 10}
  appendix_b_imperfection_law: {enum: [step, linear]}
  appendix_b_mass_ratio_mode: {enum: [none, single_update, fixed_point]}
  steps_per_spin_period: {type: integer, minimum: 1, maximum: 100000}
  solar_momentum_flux_pa: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
  opacity_1: {type: number, minimum: 0, maximum: 1}
  specular_reflection_1: {type: number, minimum: 0, maximum: 1}
  diffuse_reflection_1: {type: number, minimum: 0, maximum: 1}
  closed_ends: {type: boolean}
  gravitational_constant_m3_per_kg_s2: {type: number, exclusiveMinimum: 0, maximum: 1.0e-9}
  earth_mass_kg: {type: number, exclusiveMinimum: 0, maximum: 1.0e+26}
  orbit_period_s: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7}
  initial_right_ascension_deg: {type: number, minimum: -360, maximum: 360}
  epoch_utc: {type: string, pattern: "^[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}$"}
  duration_hr: {type: number, exclusiveMinimum: 0, maximum: 8784}
  astronomical_unit_m: {type: number, exclusiveMinimum: 1.0e+10, maximum: 1.0e+12}
  first_cylinder_azimuth_deg: {type: number, minimum: -360, maximum: 360}
  shadow_window_nodes: {type: integer, minimum: 4, maximum: 4096}
  shadow_circumference_nodes: {type: integer, minimum: 4, maximum: 4096}
  declination_table_margin_deg: {type: number, exclusiveMinimum: 0, maximum: 10}
  integration_method: {enum: [dop853, rk4]}
  integration_rtol_1: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
  integration_max_evaluations: {type: integer, minimum: 100, maximum: 10000000}
  history_samples: {type: integer, minimum: 3, maximum: 100000}
  aliasing_phases: {type: integer, minimum: 1, maximum: 10000}
  precession_model_gap_factor_min_1: {type: number, minimum: 1, maximum: 1.0e+12}
  study_budgets_deg_per_week:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0, maximum: 90}
  study_uncertainties_1:
    type: array
    minItems: 1
    items: {type: number, minimum: 0, maximum: 100}
  study_declinations_deg:
    type: array
    minItems: 2
    items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
