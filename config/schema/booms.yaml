# JSON Schema of the `booms` block of config/config.yaml (seed 001, Flatley).
$schema: "https://json-schema.org/draft/2020-12/schema"
type: object
additionalProperties: false
required: [length_ft, v_half_angle_deg, altitude_km, bending_stiffness_lbf_ft2,
  weight_per_length_lbf_per_ft, tube_diameter_in, thermal_expansion_per_degf,
  solar_pressure_lbf_per_ft2, earth_surface_gravity_km_per_s2, earth_radius_km,
  standard_gravity_m_per_s2, gravity_field, cases, linear_example_case,
  opposite_sun_angle_deg, solver, sweeps, equilibrium_search, statement_search_altitude_km,
  note_gravity_ft_per_s2, low_altitude_statement, linear_error_threshold_1,
  statement_round_step_ft, note_constant_digits, v_angle_retained_1]
# Shared shapes (YAML anchors, so the file stays self-contained after $ref inlining).
x-shapes:
  range: &range
    type: array
    minItems: 2
    maxItems: 2
    items: {type: number}
  case: &case
    type: object
    additionalProperties: false
    required: [solar_effects, sun_angle_deg, delta_t_max_degf]
    properties:
      solar_effects: {type: boolean}
      sun_angle_deg: {type: number, minimum: -360, maximum: 360}
      delta_t_max_degf: {type: number, minimum: 0, maximum: 100}
properties:
  length_ft: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5}
  v_half_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
  altitude_km: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6}
  bending_stiffness_lbf_ft2: {type: number, exclusiveMinimum: 0}
  weight_per_length_lbf_per_ft: {type: number, exclusiveMinimum: 0}
  tube_diameter_in: {type: number, exclusiveMinimum: 0}
  thermal_expansion_per_degf: {type: number, minimum: 0, maximum: 1.0e-3}
  solar_pressure_lbf_per_ft2: {type: number, minimum: 0, maximum: 1.0e-4}
  earth_surface_gravity_km_per_s2: {type: number, exclusiveMinimum: 0, maximum: 1.0}
  earth_radius_km: {type: number, exclusiveMinimum: 0}
  standard_gravity_m_per_s2: {type: number, exclusiveMinimum: 0}
  gravity_field: {type: string, enum: [linear, exact]}
  cases:
    type: object
    additionalProperties: false
    required: [a, b, c, d, e]
    properties:
      a: *case
      b: *case
      c: *case
      d: *case
      e: *case
  linear_example_case: {type: string, enum: [a, b, c, d, e]}
  opposite_sun_angle_deg: {type: number, minimum: -360, maximum: 360}
  solver:
    type: object
    additionalProperties: false
    required: [collocation_tolerance, initial_nodes, max_nodes, continuation_steps,
      shooting_steps, shooting_rtol, chain_links]
    properties:
      collocation_tolerance: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
      initial_nodes: {type: integer, minimum: 5, maximum: 10000}
      max_nodes: {type: integer, minimum: 100, maximum: 1000000}
      continuation_steps: {type: integer, minimum: 1, maximum: 1000}
      shooting_steps: {type: integer, minimum: 1, maximum: 1000}
      shooting_rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4}
      chain_links:
        type: array
        minItems: 2
        maxItems: 2
        items: {type: integer, minimum: 4, maximum: 2000}
  sweeps:
    type: object
    additionalProperties: false
    required: [points, cases, sweep_tolerance, length_ft, v_half_angle_deg, altitude_km,
      delta_t_max_degf, load_factor, load_points]
    properties:
      points: {type: integer, minimum: 2, maximum: 200}
      cases:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string, enum: [a, b, c, d, e]}
      sweep_tolerance: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
      length_ft: *range
      v_half_angle_deg: *range
      altitude_km: *range
      delta_t_max_degf: *range
      load_factor: *range
      load_points: {type: integer, minimum: 2, maximum: 200}
  equilibrium_search:
    type: object
    additionalProperties: false
    required: [links, curl_range_rad, curl_points, bends_rad, distinct_ft]
    properties:
      links: {type: integer, minimum: 4, maximum: 2000}
      curl_range_rad: *range
      curl_points: {type: integer, minimum: 1, maximum: 1000}
      bends_rad:
        type: array
        minItems: 1
        items: {type: number}
      distinct_ft: {type: number, exclusiveMinimum: 0}
  statement_search_altitude_km: *range
  note_gravity_ft_per_s2: {type: number, exclusiveMinimum: 0}
  statement_round_step_ft: {type: number, exclusiveMinimum: 0}
  note_constant_digits: {type: integer, minimum: 1, maximum: 17}
  low_altitude_statement: {type: number, exclusiveMinimum: 0}
  linear_error_threshold_1: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  v_angle_retained_1: {type: number, exclusiveMinimum: 0, maximum: 1}
