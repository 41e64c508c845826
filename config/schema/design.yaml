# JSON Schema of a design file's `design` block (config/design.yaml; docs/design.md).
# What a single key cannot say (a segment no longer than its stick, a whole number of
# segments) is checked next, by pipeline.configcheck.DESIGN_PRECONDITIONS.
type: object
additionalProperties: false
required: [name, antenna, geometry, material, stick, spin, support_truss, meteoroids, booms]
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  factor: {type: number, minimum: 1, maximum: 100}
properties:
  name: {type: string, minLength: 1, maxLength: 80}
  antenna:
    type: object
    additionalProperties: false
    required: [wave_frequency_hz, accuracy_wavelength_fraction_1, element_mass_per_length_kg_per_m]
    properties:
      wave_frequency_hz: {type: number, minimum: 1.0e+8, maximum: 1.0e+12}
      accuracy_wavelength_fraction_1: {type: number, exclusiveMinimum: 0, maximum: 1}
      element_mass_per_length_kg_per_m: {type: number, minimum: 0, maximum: 1000}
  geometry:
    type: object
    additionalProperties: false
    required: [stick_length_m, stick_spacing_m, segment_length_m]
    properties:
      stick_length_m: {type: number, minimum: 10, maximum: 100000}
      stick_spacing_m: {type: number, minimum: 10, maximum: 100000}
      segment_length_m: {type: number, minimum: 1, maximum: 100000}
  material:
    type: object
    additionalProperties: false
    required: [youngs_modulus_pa, density_kg_per_m3, wall_thickness_m]
    properties:
      youngs_modulus_pa: {type: number, minimum: 1.0e+8, maximum: 1.0e+12}
      density_kg_per_m3: {type: number, minimum: 10, maximum: 25000}
      wall_thickness_m: {type: number, minimum: 1.0e-6, maximum: 0.1}
  stick:
    type: object
    additionalProperties: false
    required: [construction, imperfection_1, imperfection_law, error_coefficient_1, load_margin_1,
      buckling_safety_factor_1, diagonal_angle_deg, joint_mass_fraction_1, mass_ratio_mode,
      truss_load_model]
    properties:
      construction: {enum: [tube, truss]}
      imperfection_1: {$ref: "#/$defs/fraction"}
      imperfection_law: {enum: [step, linear]}
      error_coefficient_1: {type: number, exclusiveMinimum: 0, maximum: 1}
      load_margin_1: {$ref: "#/$defs/factor"}
      buckling_safety_factor_1: {$ref: "#/$defs/factor"}
      diagonal_angle_deg: {type: number, minimum: 5, maximum: 85}
      joint_mass_fraction_1: {type: number, minimum: 0, maximum: 1}
      mass_ratio_mode: {enum: [none, single_update, fixed_point]}
      truss_load_model: {enum: [thesis, consistent]}
  spin:
    type: object
    additionalProperties: false
    required: [spin_rate_rev_per_hr, pointing_requirement_deg, other_sources_allowance_1,
      attitude_adjustment_interval_days]
    properties:
      spin_rate_rev_per_hr: {type: number, minimum: 0.01, maximum: 100}
      pointing_requirement_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
      other_sources_allowance_1: {type: number, minimum: 0, maximum: 10}
      attitude_adjustment_interval_days: {type: number, exclusiveMinimum: 0, maximum: 3650}
  support_truss:
    type: object
    additionalProperties: false
    required: [thrust_n, load_convention, thruster_load_factor_1, member_imperfection_ratio_1,
      member_joint_mass_fraction_1, cord_safety_factor_1, cord_tensile_strength_pa,
      cord_density_kg_per_m3, cord_youngs_modulus_pa, cord_diameter_step_m]
    properties:
      thrust_n: {type: number, exclusiveMinimum: 0, maximum: 10000}
      load_convention: {enum: [thesis, exact]}
      thruster_load_factor_1: {$ref: "#/$defs/factor"}
      member_imperfection_ratio_1: {type: number, exclusiveMinimum: 0, maximum: 0.1}
      member_joint_mass_fraction_1: {type: number, minimum: 0, maximum: 1}
      cord_safety_factor_1: {$ref: "#/$defs/factor"}
      cord_tensile_strength_pa: {type: number, minimum: 1.0e+6, maximum: 1.0e+11}
      cord_density_kg_per_m3: {type: number, minimum: 10, maximum: 25000}
      cord_youngs_modulus_pa: {type: number, minimum: 1.0e+8, maximum: 1.0e+12}
      cord_diameter_step_m: {type: number, minimum: 1.0e-6, maximum: 0.1}
  meteoroids:
    type: object
    additionalProperties: false
    required: [mission_life_years]
    properties:
      mission_life_years: {type: number, exclusiveMinimum: 0, maximum: 100}
  booms:
    type: object
    additionalProperties: false
    required: [length_ft, v_half_angle_deg, altitude_km]
    properties:
      length_ft: {type: number, minimum: 10, maximum: 10000}
      v_half_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
      altitude_km: {type: number, minimum: 200, maximum: 100000}
