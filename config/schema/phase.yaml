# Schema of the `phase` block (seed 003 ch. 2: phase errors and antenna performance).
# YAML anchors stand in for $defs, which the $ref inliner does not carry along.
type: object
additionalProperties: false
required: [surface_path_factor, surface_rms_over_wavelength, table_illumination_p, radial_nodes,
  azimuth_nodes, scallop_azimuth_nodes, harmonic_tol, zero_search_u_max, zero_search_step,
  hpw_search_level_db, hpw_search_table_step_u,
  pattern_u_max, pattern_points, expansion_rms_rad, spherical_rms_rad, spherical_focal_ratio,
  spherical_diameter_over_wavelength, scallop_rms_rad,
  scallop_order, cases, gain_curve_rms_max_rad, gain_curve_points, sidelobe_curve_points,
  sidelobe_window_points, array_elements_per_side, array_pattern_u_max, checkerboard_phase_rad,
  random_phase_rms_rad, random_trials, random_seed, requirement_gain_loss_db,
  requirement_sidelobe_db, local_error_area_ratio, ruze_c_over_d,
  ruze_rms_rad, ruze_grid, ruze_trials, ruze_seed, ruze_u_max, ruze_wide_angle_u, ruze_points]
properties:
  surface_path_factor: {type: number, exclusiveMinimum: 0, maximum: 2.0}
  surface_rms_over_wavelength:
    type: array
    minItems: 2
    maxItems: 2
    items: {type: number, exclusiveMinimum: 0, maximum: 0.2}
  table_illumination_p:
    type: array
    minItems: 1
    items: {type: integer, minimum: 0, maximum: 8}
  radial_nodes: {type: integer, minimum: 16, maximum: 512}
  azimuth_nodes: {type: integer, minimum: 32, maximum: 4096}
  scallop_azimuth_nodes: {type: integer, minimum: 64, maximum: 8192}
  harmonic_tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-6}
  zero_search_u_max: {type: number, minimum: 15.0, maximum: 100.0}
  zero_search_step: {type: number, exclusiveMinimum: 0, maximum: 0.5}
  hpw_search_level_db: {type: number, exclusiveMinimum: 0, maximum: 10}
  hpw_search_table_step_u: {type: number, exclusiveMinimum: 0, maximum: 0.5}
  pattern_u_max: {type: number, minimum: 5.0, maximum: 60.0}
  pattern_points: {type: integer, minimum: 11, maximum: 5001}
  expansion_rms_rad: &rms_list
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0, maximum: 3.0}
  spherical_rms_rad: *rms_list
  spherical_focal_ratio:
    type: array
    minItems: 1
    items: {type: number, minimum: 0.3, maximum: 10.0}
  spherical_diameter_over_wavelength: {type: number, exclusiveMinimum: 0, maximum: 100000.0}
  scallop_rms_rad: *rms_list
  scallop_order: {type: integer, minimum: 3, maximum: 40}
  cases:
    type: object
    additionalProperties: false
    required: [linear_uniform, linear_quadratic, quadratic_quadratic, spherical]
    properties:
      linear_uniform: &case
        type: object
        additionalProperties: false
        required: [illumination_p, radial_power, azimuthal_order]
        properties:
          illumination_p: {type: integer, minimum: 0, maximum: 8}
          radial_power: {type: integer, minimum: 1, maximum: 8}
          azimuthal_order: {type: integer, minimum: 0, maximum: 40}
      linear_quadratic: *case
      quadratic_quadratic: *case
      spherical: *case
  gain_curve_rms_max_rad: {type: number, exclusiveMinimum: 0, maximum: 3.0}
  gain_curve_points: {type: integer, minimum: 3, maximum: 1001}
  sidelobe_curve_points: {type: integer, minimum: 2, maximum: 201}
  sidelobe_window_points: {type: integer, minimum: 11, maximum: 2001}
  array_elements_per_side: {type: integer, minimum: 2, maximum: 200, multipleOf: 2}
  array_pattern_u_max: {type: number, minimum: 5.0, maximum: 200.0}
  checkerboard_phase_rad:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1.5}
  random_phase_rms_rad: {type: number, exclusiveMinimum: 0, maximum: 3.0}
  random_trials: {type: integer, minimum: 10, maximum: 100000}
  random_seed: {type: integer, minimum: 0}
  requirement_gain_loss_db:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0, maximum: 10.0}
  requirement_sidelobe_db: {type: number, exclusiveMinimum: 0, maximum: 80.0}
  local_error_area_ratio: {type: number, exclusiveMinimum: 0, maximum: 0.25}
  ruze_c_over_d:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0, maximum: 0.3}
  ruze_rms_rad: *rms_list
  ruze_grid: {type: integer, minimum: 32, maximum: 1024}
  ruze_trials: {type: integer, minimum: 2, maximum: 10000}
  ruze_seed: {type: integer, minimum: 0}
  ruze_u_max: {type: number, minimum: 5.0, maximum: 200.0}
  ruze_wide_angle_u: {type: number, minimum: 0.0, maximum: 200.0}
  ruze_points: {type: integer, minimum: 5, maximum: 2001}
