type: object
additionalProperties: false
required:
  - thrust_n
  - half_stick_length_m
  - circumradius_m
  - table_spin_rate_rad_s
  - point6_thrust_signs
  - point3_thrust_signs
  - point3_nodal_table_signs
  - thesis_search_nodes
  - table_c11_cases
  - design_convention
  - thesis_factor
  - exact_factor
  - max_simultaneous_thrusters
  - fe_restraints
  - slip_last_digit_units_1
  - fe_listing_gap_n
  - coefficient_misprint_denominator_max
  - geometry_rel_tolerance_1
  - fe_frame_sections
  - hand_readings
  - c11_readings
$defs:
  beam_section:
    type: object
    additionalProperties: false
    required: [youngs_modulus_pa, density_kg_per_m3, poissons_ratio_1, area_m2, inertia_m4, shear_area_ratio_1]
    properties:
      youngs_modulus_pa: {type: number, exclusiveMinimum: 0, maximum: 1.0e+13}
      density_kg_per_m3: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5}
      poissons_ratio_1: {type: number, minimum: 0, exclusiveMaximum: 0.5}
      area_m2: {type: number, exclusiveMinimum: 0, maximum: 100}
      inertia_m4: {type: number, exclusiveMinimum: 0, maximum: 100}
      shear_area_ratio_1: {type: number, exclusiveMinimum: 0, maximum: 100}
  signs:
    type: array
    minItems: 3
    maxItems: 3
    items: {type: integer, enum: [-1, 0, 1]}
  node:
    type: integer
    minimum: 1
    maximum: 9
properties:
  thrust_n:
    description: thrust of one thruster (N)
    type: number
    exclusiveMinimum: 0
    maximum: 1.0e+6
  half_stick_length_m:
    description: s, half the length of an antenna stick (m)
    type: number
    exclusiveMinimum: 0
    maximum: 1.0e+5
  circumradius_m:
    description: R, distance of each stick from the spin axis (m)
    type: number
    exclusiveMinimum: 0
    maximum: 1.0e+5
  table_spin_rate_rad_s:
    description: spin rate for the Appendix C tables and the design loads (rad/s)
    type: number
    minimum: 0
    maximum: 10.0
  point6_thrust_signs:
    description: thrust direction signs (x, y, z) at point 6 for Tables C-2, C-4 to C-6
    $ref: "#/$defs/signs"
  point3_thrust_signs:
    description: thrust direction signs (x, y, z) at point 3 for Table C-10
    $ref: "#/$defs/signs"
  point3_nodal_table_signs:
    description: thrust direction signs (x, y, z) at point 3 for Tables C-8 and C-9
    $ref: "#/$defs/signs"
  thesis_search_nodes:
    description: hinge points whose thrusters the thesis combined
    type: array
    minItems: 1
    maxItems: 9
    uniqueItems: true
    items: {$ref: "#/$defs/node"}
  table_c11_cases:
    description: thruster combinations behind the rows of Table C-11
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [row, member, point3_signs, point6_signs]
      properties:
        row: {type: string, enum: [stick_min, stick_max, cross_min, cross_max, diag_min]}
        member: {type: integer, minimum: 1, maximum: 21}
        point3_signs: {$ref: "#/$defs/signs"}
        point6_signs: {$ref: "#/$defs/signs"}
  design_convention:
    description: design loads handed to the members stage
    type: string
    enum: [thesis, exact]
  thesis_factor:
    description: factor on the Table C-11 worst cases
    type: number
    exclusiveMinimum: 0
    maximum: 100
  exact_factor:
    description: factor on the exact envelope
    type: number
    exclusiveMinimum: 0
    maximum: 100
  max_simultaneous_thrusters:
    description: largest number of thrusters firing together in the exact envelope
    type: integer
    minimum: 1
    maximum: 27
  fe_restraints:
    description: restrained axes (0=x, 1=y, 2=z) of the finite-element cross-check
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [node, axes]
      properties:
        node: {$ref: "#/$defs/node"}
        axes:
          type: array
          minItems: 1
          maxItems: 3
          uniqueItems: true
          items: {type: integer, enum: [0, 1, 2]}
  slip_last_digit_units_1:
    description: largest last-digit slip (units of the last printed digit) that a ledger entry explains
    type: number
    exclusiveMinimum: 0
    maximum: 100
  fe_listing_gap_n:
    description: largest gap (N) between the thesis's FE listing and the exact load that a ledger entry explains
    type: number
    exclusiveMinimum: 0
  coefficient_misprint_denominator_max:
    description: largest denominator of the fraction by which a misprinted symbolic coefficient differs from the exact one
    type: integer
    minimum: 1
  geometry_rel_tolerance_1:
    description: relative tolerance between this geometry and the sizing stage's stick
    type: number
    exclusiveMinimum: 0
    maximum: 0.1
  hand_readings:
    description: readings of the hand arithmetic tried against Tables C-5, C-6 and C-9
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [name, term_rule, digits, sqrt3]
      properties:
        name: {type: string, minLength: 1}
        term_rule: {enum: [none, decimals, truncate, significant]}
        digits: {type: integer, minimum: 0, maximum: 15}
        sqrt3: {type: [number, "null"], minimum: 1.5, maximum: 2.0}
  c11_readings:
    description: readings of the Table C-11 superposition tried
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [name, part_rule, part_digits, total_rule, thrust_n]
      properties:
        name: {type: string, minLength: 1}
        part_rule: {enum: [none, decimals, truncate, significant]}
        part_digits: {type: integer, minimum: 0, maximum: 15}
        total_rule: {enum: [none, truncate]}
        thrust_n: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6}
  fe_frame_sections:
    description: beam sections (seed 000 Table 5-2) of the rigid-jointed frame reading of the FE model
    type: object
    additionalProperties: false
    required: [stick, cross, diagonal]
    properties:
      stick: {$ref: "#/$defs/beam_section"}
      cross: {$ref: "#/$defs/beam_section"}
      diagonal: {$ref: "#/$defs/beam_section"}
