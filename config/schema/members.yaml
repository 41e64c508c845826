# JSON Schema of the `members` block of config/config.yaml (seed 000 sec. 4.1, 4.4).
type: object
additionalProperties: false
required: [imperfection_ratio_1, truss_youngs_modulus_pa, truss_density_kg_per_m3,
           joint_mass_fraction_1, phi_grid_deg, bays_search_max_1, bay_count_step_1,
           continuous_phi_min_deg, continuous_phi_max_deg, figure_bays_min_1, figure_bays_max_1,
           phi_curve_points_1, diagonal_search_load_range_1,
           diagonal_search_imperfection_range_1, diagonal_search_length_range_1,
           stick_spacing_m, stick_length_m, tension_compression_levels_z_m,
           tension_only_levels_z_m, geometry_rel_tolerance_1, cord_safety_factor_1,
           cord_tensile_strength_pa, cord_density_kg_per_m3, cord_youngs_modulus_pa,
           cord_diameter_step_m, stick_joint_mass_fraction_1]
properties:
  imperfection_ratio_1: {type: number, exclusiveMinimum: 0, maximum: 0.1}
  truss_youngs_modulus_pa: {type: number, exclusiveMinimum: 0}
  truss_density_kg_per_m3: {type: number, exclusiveMinimum: 0}
  joint_mass_fraction_1: {type: number, minimum: 0, maximum: 1}
  phi_grid_deg:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
  bays_search_max_1: {type: integer, minimum: 10, maximum: 100000}
  bay_count_step_1: {type: integer, minimum: 1, maximum: 1000}
  continuous_phi_min_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
  continuous_phi_max_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
  figure_bays_min_1: {type: integer, minimum: 1}
  figure_bays_max_1: {type: integer, minimum: 2}
  phi_curve_points_1: {type: integer, minimum: 2, maximum: 10000}
  diagonal_search_load_range_1: &search_range
    type: array
    minItems: 2
    maxItems: 2
    items: {type: number, exclusiveMinimum: 0}
  diagonal_search_imperfection_range_1: *search_range
  diagonal_search_length_range_1: *search_range
  stick_spacing_m: {type: number, exclusiveMinimum: 0}
  stick_length_m: {type: number, exclusiveMinimum: 0}
  tension_compression_levels_z_m:
    type: array
    minItems: 2
    uniqueItems: true
    items: {type: number}
  tension_only_levels_z_m:
    # at least one level: members.json always describes the tension-only cords
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: number}
  geometry_rel_tolerance_1: {type: number, exclusiveMinimum: 0, maximum: 0.1}
  cord_safety_factor_1: {type: number, minimum: 1}
  cord_tensile_strength_pa: {type: number, exclusiveMinimum: 0}
  cord_density_kg_per_m3: {type: number, exclusiveMinimum: 0}
  cord_youngs_modulus_pa: {type: number, exclusiveMinimum: 0}
  cord_diameter_step_m: {type: number, exclusiveMinimum: 0, maximum: 0.01}
  stick_joint_mass_fraction_1: {type: number, minimum: 0, maximum: 1}
