# Schema of the `pointing` block (seed 003 ch. 1: disturbing torques and pointing errors).
type: object
additionalProperties: false
required:
  - earth_gravitational_parameter_m3_per_s2
  - earth_radius_m
  - sidereal_day_s
  - standard_gravity_m_per_s2
  - standard_gravity_exact_m_per_s2
  - year_s
  - solar_constant_w_per_m2
  - sun_radius_m
  - astronomical_unit_m
  - dipole_surface_field_t
  - normal_force_coefficient_1
  - drag_table_altitudes_km
  - drag_table_pressures_pa
  - solar_pressure_pa
  - solar_pressure_design_pa
  - sun_angle_deg
  - focal_ratios_1
  - diameters_m
  - moment_table_altitude_km
  - penumbra_altitude_km
  - sun_distance_range_m
  - moment_series_focal_ratios_1
  - moment_series_terms
  - moment_search_digits
  - moment_table_printed_cm_focal_ratios_1
  - moment_table_relative_slip_1
  - unbalances_kg_per_m
  - diameter_range_m
  - mass_per_area_range_kg_per_m2
  - mission_years
  - specific_impulse_s
  - average_to_maximum_moment_1
  - control_focal_ratio_1
  - expellant_per_area_kg_per_m2
  - expellant_factor_1
  - wheel_stress_pa
  - wheel_density_kg_per_m3
  - wheel_radius_m
  - wheel_mass_fraction_1
  - favourable_diameter_m
  - favourable_mass_per_area_kg_per_m2
  - unfavourable_diameter_m
  - unfavourable_mass_per_area_kg_per_m2
  - yaw_diameter_m
  - yaw_wheel_mass_per_area_kg_per_m2
  - control_arm_over_diameter_1
  - magnetic_field_t
  - magnetic_altitude_km
  - magnetic_latitude_deg
  - power_mass_kg_per_w
  - conductor_resistivity_ohm_m
  - conductor_density_kg_per_m3
  - panel_area_per_mass_m2_per_kg
  - reflector_shape
  - reflector_mass_distribution
  - feed_table_reflector_shape
  - feed_table_mass_distribution
  - omega_table_gravity_m_per_s2
  - omega_table_earth_radius_m
  - example_feed_ratio_1
  - example_altitude_km
  - example_moment_coefficient_1
  - example_omega_squared_rad2_per_s2
  - example_drag_coefficient_1
  - pointing_tolerance_rad
  - harmonic_order_1
  - mathieu_epsilon_1
  - mathieu_band_brackets_1
  - mathieu_map_frequency_range_1
  - mathieu_map_epsilon_max_1
  - stability_map_range_1
  - stability_map_points
  - anchor_altitude_km
  - anchor_margin_1
  - anchor_mass_per_area_kg_per_m2
  - anchor_mass_ratio_1
  - inertia_coefficient_range_1
  - figure_altitudes_km
  - figure_harmonic_altitudes_km
  - second_harmonic_amplification_1
  - participation_alpha_1
  - participation_harness_ratios_1
  - participation_first_mode_ratios_1
  - damping_cases_1
  - damping_search_digits
  - damping_table_slip_1
  - figure_e4_alpha_1
  - figure_harness_ratios_1
  - alpha_range_1
  - feed_support_shape
  - allowable_pointing_error_rad
  - feedback_inertia_kg_m2
  - feedback_corner_rad_per_s
  - feedback_damping_1
  - feedback_rolloffs_rad_per_s
  - feedback_mode_mass_kg_m2
  - feedback_mode_frequency_rad_per_s
  - feedback_mode_damping_1
properties:
  feedback_mode_mass_kg_m2: {type: number, exclusiveMinimum: 0}
  feedback_mode_frequency_rad_per_s: {type: number, exclusiveMinimum: 0}
  feedback_mode_damping_1: {type: number, exclusiveMinimum: 0, maximum: 2}
  mathieu_map_frequency_range_1:
    type: array
    minItems: 2
    maxItems: 2
    items: {type: number, exclusiveMinimum: 0}
  mathieu_map_epsilon_max_1: {type: number, exclusiveMinimum: 0, maximum: 0.9}
  stability_map_range_1:
    type: array
    minItems: 2
    maxItems: 2
    items: {type: number, exclusiveMinimum: 0}
  stability_map_points: {type: integer, minimum: 3}
  earth_gravitational_parameter_m3_per_s2: {type: number, exclusiveMinimum: 0}
  earth_radius_m: {type: number, exclusiveMinimum: 0}
  sidereal_day_s: {type: number, exclusiveMinimum: 0}
  standard_gravity_m_per_s2: {type: number, exclusiveMinimum: 0}
  standard_gravity_exact_m_per_s2: {type: number, exclusiveMinimum: 0}
  year_s: {type: number, exclusiveMinimum: 0}
  solar_constant_w_per_m2: {type: number, exclusiveMinimum: 0}
  sun_radius_m: {type: number, exclusiveMinimum: 0}
  astronomical_unit_m: {type: number, exclusiveMinimum: 0}
  dipole_surface_field_t: {type: number, exclusiveMinimum: 0}
  normal_force_coefficient_1: {type: number, exclusiveMinimum: 0}
  drag_table_altitudes_km:
    type: array
    minItems: 2
    items: {type: number, exclusiveMinimum: 0}
  drag_table_pressures_pa:
    type: array
    minItems: 2
    items: {type: number, exclusiveMinimum: 0}
  solar_pressure_pa: {type: number, exclusiveMinimum: 0}
  solar_pressure_design_pa: {type: number, exclusiveMinimum: 0}
  sun_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
  focal_ratios_1:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0.25}
  diameters_m:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0}
  moment_table_altitude_km: {type: number, exclusiveMinimum: 0}
  penumbra_altitude_km: {type: number, exclusiveMinimum: 0}
  sun_distance_range_m:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0}
  moment_series_focal_ratios_1:
    type: array
    items: {type: number, exclusiveMinimum: 0.25}
  moment_series_terms: {type: integer, minimum: 1, maximum: 20}
  moment_search_digits:
    type: array
    minItems: 1
    items: {type: integer, minimum: 1, maximum: 15}
  moment_table_printed_cm_focal_ratios_1:
    type: array
    items: {type: number, exclusiveMinimum: 0.25}
  moment_table_relative_slip_1: {type: number, minimum: 0, maximum: 1}
  unbalances_kg_per_m:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0}
  diameter_range_m:
    type: array
    minItems: 2
    items: {type: number, exclusiveMinimum: 0}
    maxItems: 2
  mass_per_area_range_kg_per_m2:
    type: array
    minItems: 2
    items: {type: number, exclusiveMinimum: 0}
    maxItems: 2
  mission_years: {type: number, exclusiveMinimum: 0}
  specific_impulse_s: {type: number, exclusiveMinimum: 0}
  average_to_maximum_moment_1: {type: number, exclusiveMinimum: 0, maximum: 1}
  control_focal_ratio_1: {type: number, exclusiveMinimum: 0.25}
  expellant_per_area_kg_per_m2: {type: number, exclusiveMinimum: 0}
  expellant_factor_1: {type: number, exclusiveMinimum: 0}
  wheel_stress_pa: {type: number, exclusiveMinimum: 0}
  wheel_density_kg_per_m3: {type: number, exclusiveMinimum: 0}
  wheel_radius_m: {type: number, exclusiveMinimum: 0}
  wheel_mass_fraction_1: {type: number, exclusiveMinimum: 0, maximum: 10}
  favourable_diameter_m: {type: number, exclusiveMinimum: 0}
  favourable_mass_per_area_kg_per_m2: {type: number, exclusiveMinimum: 0}
  unfavourable_diameter_m: {type: number, exclusiveMinimum: 0}
  unfavourable_mass_per_area_kg_per_m2: {type: number, exclusiveMinimum: 0}
  yaw_diameter_m: {type: number, exclusiveMinimum: 0}
  yaw_wheel_mass_per_area_kg_per_m2: {type: number, exclusiveMinimum: 0}
  control_arm_over_diameter_1: {type: number, exclusiveMinimum: 0}
  magnetic_field_t: {type: number, exclusiveMinimum: 0}
  magnetic_altitude_km: {type: number, exclusiveMinimum: 0}
  magnetic_latitude_deg: {type: number, minimum: -90, maximum: 90}
  power_mass_kg_per_w: {type: number, exclusiveMinimum: 0}
  conductor_resistivity_ohm_m: {type: number, exclusiveMinimum: 0}
  conductor_density_kg_per_m3: {type: number, exclusiveMinimum: 0}
  panel_area_per_mass_m2_per_kg: {type: number, exclusiveMinimum: 0}
  reflector_shape: {type: string, enum: [paraboloid, sphere]}
  reflector_mass_distribution: {type: string, enum: [surface, aperture]}
  feed_table_reflector_shape: {type: string, enum: [paraboloid, sphere]}
  feed_table_mass_distribution: {type: string, enum: [surface, aperture]}
  omega_table_gravity_m_per_s2: {type: number, exclusiveMinimum: 0}
  omega_table_earth_radius_m: {type: number, exclusiveMinimum: 0}
  example_feed_ratio_1: {type: number, minimum: 0, maximum: 100}
  example_altitude_km: {type: number, exclusiveMinimum: 0}
  example_moment_coefficient_1: {type: number, exclusiveMinimum: 0}
  example_omega_squared_rad2_per_s2: {type: number, exclusiveMinimum: 0}
  example_drag_coefficient_1: {type: number, exclusiveMinimum: 0}
  pointing_tolerance_rad: {type: number, exclusiveMinimum: 0}
  harmonic_order_1: {type: number, exclusiveMinimum: 0, maximum: 100}
  mathieu_epsilon_1: {type: number, exclusiveMinimum: 0, maximum: 0.9}
  mathieu_band_brackets_1:
    type: array
    minItems: 2
    maxItems: 2
    items:
      type: array
      minItems: 2
      maxItems: 2
      items: {type: number, exclusiveMinimum: 0}
  anchor_altitude_km: {type: number, exclusiveMinimum: 0}
  anchor_margin_1: {type: number, exclusiveMinimum: 0}
  anchor_mass_per_area_kg_per_m2: {type: number, exclusiveMinimum: 0}
  anchor_mass_ratio_1: {type: number, exclusiveMinimum: 0}
  inertia_coefficient_range_1:
    type: array
    minItems: 2
    items: {type: number, exclusiveMinimum: 0}
    maxItems: 2
  figure_harmonic_altitudes_km:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0}
  figure_altitudes_km:
    type: array
    minItems: 2
    items: {type: number, exclusiveMinimum: 0}
  second_harmonic_amplification_1: {type: number, minimum: -100, maximum: 100}
  participation_alpha_1: {type: number, exclusiveMinimum: 0}
  participation_harness_ratios_1:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0}
  participation_first_mode_ratios_1:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0}
  damping_cases_1:
    type: array
    minItems: 1
    items:
      type: array
      minItems: 2
      maxItems: 2
      items: {type: number, exclusiveMinimum: 0}
  damping_search_digits:
    type: array
    minItems: 1
    items: {type: integer, minimum: 1, maximum: 15}
  damping_table_slip_1: {type: number, minimum: 0, maximum: 1}
  figure_e4_alpha_1: {type: number, exclusiveMinimum: 0}
  figure_harness_ratios_1:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0}
  alpha_range_1:
    type: array
    minItems: 2
    items: {type: number, exclusiveMinimum: 0}
    maxItems: 2
  feed_support_shape: {type: string, enum: [paraboloid, sphere]}
  allowable_pointing_error_rad: {type: number, exclusiveMinimum: 0}
  feedback_inertia_kg_m2: {type: number, exclusiveMinimum: 0}
  feedback_corner_rad_per_s: {type: number, exclusiveMinimum: 0}
  feedback_damping_1:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0}
  feedback_rolloffs_rad_per_s:
    type: array
    minItems: 1
    items:
      type: array
      minItems: 2
      maxItems: 2
      items: {type: number, exclusiveMinimum: 0}
