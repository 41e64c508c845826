# Schema of the `vibration` block (free vibration of members and structure, seed 000 ch. 5).
type: object
additionalProperties: false
required:
  - harmonics_1
  - thesis_cord_mass_kg
  - youngs_modulus_pa
  - density_kg_per_m3
  - poissons_ratio_1
  - shear_area_ratio_1
  - tube_test_area_m2
  - tube_test_inertia_m4
  - tube_test_length_m
  - tube_test_elements_1
  - tube_test_quoted_decimals_1
  - table_5_2_stick_area_m2
  - table_5_2_stick_inertia_m4
  - table_5_2_cross_area_m2
  - table_5_2_cross_inertia_m4
  - table_5_2_diagonal_area_m2
  - table_5_2_diagonal_inertia_m4
  - table_5_4_stick_area_m2
  - table_5_4_stick_inertia_m4
  - table_5_4_cross_area_m2
  - table_5_4_cross_inertia_m4
  - table_5_4_diagonal_area_m2
  - table_5_4_diagonal_inertia_m4
  - thesis_half_stick_length_m
  - thesis_circumradius_m
  - thesis_stick_span_m
  - model_joints
  - model_mass
  - thesis_single_element_mass
  - model_theory
  - refined_divisions_1
  - stated_divisions_1
  - table_5_5_modes_1
  - table_5_5_harmonic_factors_1
  - table_5_5_harmonic_members
  - table_5_5_predicted_27dof_mode_1
  - table_5_5_predicted_decimal_shift_1
  - convergence_divisions_1
  - structural_share_1
  - harmonic_gap_1
  - solved_modes_1
  - mode_shapes_1
  - designed_divisions_1
  - cord_level_fractions_1
  - crowding_band_1
  - designed_modes_1
  - spin_member_divisions_1
  - spin_member_modes_1
properties:
  harmonics_1: {type: integer, minimum: 1, maximum: 50}
  thesis_cord_mass_kg: {type: number, exclusiveMinimum: 0}
  youngs_modulus_pa: {type: number, exclusiveMinimum: 0}
  density_kg_per_m3: {type: number, exclusiveMinimum: 0}
  poissons_ratio_1: {type: number, exclusiveMinimum: -1, maximum: 0.5}
  shear_area_ratio_1: {type: number, minimum: 1}
  tube_test_area_m2: {type: number, exclusiveMinimum: 0}
  tube_test_inertia_m4: {type: number, exclusiveMinimum: 0}
  tube_test_length_m: {type: number, exclusiveMinimum: 0}
  tube_test_elements_1: {type: integer, minimum: 1, maximum: 400}
  tube_test_quoted_decimals_1: {type: integer, minimum: 0, maximum: 12}
  table_5_2_stick_area_m2: {type: number, exclusiveMinimum: 0}
  table_5_2_stick_inertia_m4: {type: number, exclusiveMinimum: 0}
  table_5_2_cross_area_m2: {type: number, exclusiveMinimum: 0}
  table_5_2_cross_inertia_m4: {type: number, exclusiveMinimum: 0}
  table_5_2_diagonal_area_m2: {type: number, exclusiveMinimum: 0}
  table_5_2_diagonal_inertia_m4: {type: number, exclusiveMinimum: 0}
  table_5_4_stick_area_m2: {type: number, exclusiveMinimum: 0}
  table_5_4_stick_inertia_m4: {type: number, exclusiveMinimum: 0}
  table_5_4_cross_area_m2: {type: number, exclusiveMinimum: 0}
  table_5_4_cross_inertia_m4: {type: number, exclusiveMinimum: 0}
  table_5_4_diagonal_area_m2: {type: number, exclusiveMinimum: 0}
  table_5_4_diagonal_inertia_m4: {type: number, exclusiveMinimum: 0}
  thesis_half_stick_length_m: {type: number, exclusiveMinimum: 0}
  thesis_circumradius_m: {type: number, exclusiveMinimum: 0}
  thesis_stick_span_m: {type: number, exclusiveMinimum: 0}
  model_joints: {enum: [pinned, rigid]}
  model_mass: {enum: [consistent, consistent_no_rotary, lumped, consistent_rotations_deleted]}
  thesis_single_element_mass:
    enum: [consistent, consistent_no_rotary, lumped, consistent_rotations_deleted]
  model_theory: {enum: [euler_bernoulli, timoshenko]}
  refined_divisions_1: {type: integer, minimum: 2, maximum: 24}
  stated_divisions_1: {type: integer, minimum: 2, maximum: 24}
  convergence_divisions_1:
    type: array
    minItems: 2
    items: {type: integer, minimum: 1, maximum: 24}
  structural_share_1: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  harmonic_gap_1: {type: number, exclusiveMinimum: 0, maximum: 1}
  solved_modes_1: {type: integer, minimum: 20, maximum: 2000}
  mode_shapes_1: {type: integer, minimum: 1, maximum: 6}
  designed_divisions_1: {type: integer, minimum: 2, maximum: 16}
  cord_level_fractions_1:
    type: array
    items: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 1}
  crowding_band_1: {type: number, exclusiveMinimum: 0, maximum: 1}
  designed_modes_1: {type: integer, minimum: 1, maximum: 60}
  spin_member_divisions_1: {type: integer, minimum: 2, maximum: 48}
  spin_member_modes_1: {type: integer, minimum: 2, maximum: 12}
  table_5_5_modes_1:
    type: array
    minItems: 1
    items: {type: integer, minimum: 7}
  table_5_5_harmonic_factors_1:
    type: array
    minItems: 1
    items: {type: integer, minimum: 1}
  table_5_5_harmonic_members:
    type: array
    minItems: 1
    items: {enum: [cross, diagonal]}
  table_5_5_predicted_27dof_mode_1:
    type: array
    minItems: 1
    items: {type: integer, minimum: 0, maximum: 27}
  table_5_5_predicted_decimal_shift_1:
    type: array
    minItems: 1
    items: {type: integer, minimum: -6, maximum: 6}
