type: object
additionalProperties: false
required: [flux_coefficient_per_m2_s, flux_mass_exponent, flux_model_min_mass_g, shadowing_factor,
  average_speed_m_per_s, penetration_k_cgs, penetration_mass_exponent, penetration_density_exponent,
  penetration_velocity_exponent, meteoroid_density_kg_per_m3, seconds_per_year_s,
  mission_life_years, examples, figure_diameter_range_m, figure_lengths_m, figure_lives_years,
  sensitivity_gamma_range, sensitivity_k_range_cgs, sensitivity_density_range_kg_per_m3,
  source_rate_law_digits, printed_law_diameter_unit_m, reflector]
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  digits: {type: integer, minimum: 1, maximum: 17}
  range:
    type: array
    items: {type: number, exclusiveMinimum: 0}
    minItems: 2
    maxItems: 2
  positive_list:
    type: array
    items: {type: number, exclusiveMinimum: 0}
    minItems: 1
properties:
  flux_coefficient_per_m2_s: {$ref: "#/$defs/positive"}
  flux_mass_exponent: {type: number, exclusiveMinimum: 0, maximum: 5}
  flux_model_min_mass_g: {$ref: "#/$defs/positive"}
  shadowing_factor: {type: number, exclusiveMinimum: 0, maximum: 1}
  average_speed_m_per_s: {type: number, exclusiveMinimum: 0, maximum: 100000}
  penetration_k_cgs: {$ref: "#/$defs/positive"}
  penetration_mass_exponent: {type: number, exclusiveMinimum: 0, maximum: 1}
  penetration_density_exponent: {type: number, minimum: 0, maximum: 1}
  penetration_velocity_exponent: {type: number, exclusiveMinimum: 0, maximum: 2}
  meteoroid_density_kg_per_m3: {$ref: "#/$defs/positive"}
  seconds_per_year_s: {type: number, minimum: 31000000, maximum: 32000000}
  mission_life_years: {$ref: "#/$defs/positive"}
  examples:
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [diameter_m, length_m, years]
      properties:
        diameter_m: {$ref: "#/$defs/positive"}
        length_m: {$ref: "#/$defs/positive"}
        years: {$ref: "#/$defs/positive"}
  figure_diameter_range_m: {$ref: "#/$defs/range"}
  figure_lengths_m: {$ref: "#/$defs/positive_list"}
  figure_lives_years: {$ref: "#/$defs/positive_list"}
  sensitivity_gamma_range: {$ref: "#/$defs/range"}
  sensitivity_k_range_cgs: {$ref: "#/$defs/range"}
  sensitivity_density_range_kg_per_m3: {$ref: "#/$defs/range"}
  source_rate_law_digits:
    type: object
    additionalProperties: false
    required: [rms_speed_m_s, number_density_constant, swept_area_ratio,
      critical_mass_coefficient_g, critical_mass_exponent]
    properties:
      rms_speed_m_s: {$ref: "#/$defs/digits"}
      number_density_constant: {$ref: "#/$defs/digits"}
      swept_area_ratio: {$ref: "#/$defs/digits"}
      critical_mass_coefficient_g: {$ref: "#/$defs/digits"}
      critical_mass_exponent: {$ref: "#/$defs/digits"}
  printed_law_diameter_unit_m: {$ref: "#/$defs/positive"}
  reflector:
    type: object
    additionalProperties: false
    required: [particle_density_kg_per_m3, sheet_density_kg_per_m3, areal_mass_kg_per_m2,
      diameter_m, particle_speed_m_per_s, inertia_shape_factor, penetrating_flux_per_m2_s,
      control_frequency_rad_per_s, life_s, particle_to_sheet_ratio, small_particle_factor,
      allowed_error_rad, source_carried_digits]
    properties:
      particle_density_kg_per_m3: {$ref: "#/$defs/positive"}
      sheet_density_kg_per_m3: {$ref: "#/$defs/positive"}
      areal_mass_kg_per_m2: {$ref: "#/$defs/positive"}
      diameter_m: {$ref: "#/$defs/positive"}
      particle_speed_m_per_s: {$ref: "#/$defs/positive"}
      inertia_shape_factor: {type: number, exclusiveMinimum: 0, maximum: 1}
      penetrating_flux_per_m2_s: {$ref: "#/$defs/positive"}
      control_frequency_rad_per_s: {$ref: "#/$defs/positive"}
      life_s: {$ref: "#/$defs/positive"}
      particle_to_sheet_ratio: {type: number, exclusiveMinimum: 0, maximum: 1}
      small_particle_factor: {type: number, minimum: 1}
      allowed_error_rad: {$ref: "#/$defs/positive"}
      source_carried_digits:
        type: object
        additionalProperties: false
        required: [particle_momentum_ns, single_impact_error_times_omega, impact_rate_per_s,
          impacts_in_life, life_amplification, undamped_error_times_omega, damped_impacts,
          damped_error_coefficient]
        properties:
          particle_momentum_ns: {$ref: "#/$defs/digits"}
          single_impact_error_times_omega: {$ref: "#/$defs/digits"}
          impact_rate_per_s: {$ref: "#/$defs/digits"}
          impacts_in_life: {$ref: "#/$defs/digits"}
          life_amplification: {$ref: "#/$defs/digits"}
          undamped_error_times_omega: {$ref: "#/$defs/digits"}
          damped_impacts: {$ref: "#/$defs/digits"}
          damped_error_coefficient: {$ref: "#/$defs/digits"}
