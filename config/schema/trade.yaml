# Schema of the `trade` block (design-space study around the design).
$schema: "https://json-schema.org/draft/2020-12/schema"
type: object
additionalProperties: false
required: [spin_rates_rev_per_hr, segment_counts, imperfection_factors_1, frequency_factors_1,
  mass_ratio_mode, truss_load_model,
  required_margin_1, margin_tolerance_1, minimum_diameter_to_wall_1, minimum_spin_rate_rev_per_hr, sweep_chunks,
  monte_carlo_elements_per_side, monte_carlo_rms_phase_rad, monte_carlo_chunks,
  monte_carlo_trials_per_chunk, monte_carlo_seed, gain_loss_budgets_db]
properties:
  spin_rates_rev_per_hr:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: number, exclusiveMinimum: 0, maximum: 1000}
  segment_counts:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: integer, minimum: 1, maximum: 1000}
  imperfection_factors_1:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: number, exclusiveMinimum: 0, maximum: 100}
  frequency_factors_1:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: number, minimum: 0.01, maximum: 100}
  mass_ratio_mode: {enum: [none, single_update, fixed_point]}
  truss_load_model: {enum: [thesis, consistent]}
  required_margin_1: {type: number, exclusiveMinimum: 0, maximum: 100}
  margin_tolerance_1: {type: number, minimum: 0, maximum: 0.1}
  minimum_diameter_to_wall_1: {type: number, minimum: 0, maximum: 1000}
  minimum_spin_rate_rev_per_hr: {type: number, minimum: 0, maximum: 1000}
  sweep_chunks: {type: integer, minimum: 1, maximum: 100000}
  monte_carlo_elements_per_side: {type: integer, minimum: 2, maximum: 1000}
  monte_carlo_rms_phase_rad:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: number, exclusiveMinimum: 0, maximum: 10}
  monte_carlo_chunks: {type: integer, minimum: 1, maximum: 100000}
  monte_carlo_trials_per_chunk: {type: integer, minimum: 2, maximum: 10000000}
  monte_carlo_seed: {type: integer, minimum: 0}
  gain_loss_budgets_db:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: number, exclusiveMinimum: 0, maximum: 19}
