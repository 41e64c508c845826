# Notes of the members stage's scored rows (results/members/reproduced.csv): for each published
# id, which computation gave its value, as Jinja2 templates filled from the facts of
# workflow/studies/members.py. Ids without a note are computed as the row's quantity says.
s442_load_cross: >-
  the thesis's procedure: {{ "%g"|format(factor) }} x the printed sec. 4.3.2 compression
  {{ compression.cross }} N (loads.csv {{ compression_id.cross }}); loads in force
  ({{ in_force }}): {{ "%.6g"|format(specs.cross.load_n) }} N
s443_load_diagonal: >-
  the thesis's procedure: {{ "%g"|format(factor) }} x the printed sec. 4.3.2 compression
  {{ compression.diagonal }} N (loads.csv {{ compression_id.diagonal }}); loads in force
  ({{ in_force }}): {{ "%.6g"|format(specs.diagonal.load_n) }} N
s442_length_cross: &geometry from the geometry
s443_length_diagonal: *geometry
s442_phi_cross: &grid lightest angle of the grid
s443_phi_diagonal: *grid
s442_bays_cross: integer optimum {{ "%.0f"|format(cross.optimum.bays) }} rounded
s443_bays_diagonal: integer optimum {{ "%.0f"|format(diagonal.optimum.bays) }} rounded
s442_H_cross: >-
  at the printed inputs (P = {{ "%.4g"|format(thesis_specs.cross.load_n) }} N); at the loads in
  force {{ "%.6g"|format(run_values.cross.H) }}
s442_rl_cross: >-
  at the printed inputs (P = {{ "%.4g"|format(thesis_specs.cross.load_n) }} N); Eq 4.2 as
  derived (members-eq42); at the loads in force {{ "%.6g"|format(run_values.cross.rl) }}
s442_rd_cross: >-
  at the printed inputs (P = {{ "%.4g"|format(thesis_specs.cross.load_n) }} N); at the loads in
  force {{ "%.6g"|format(run_values.cross.rd) }}
s442_mass_cross: >-
  at the printed inputs (P = {{ "%.4g"|format(thesis_specs.cross.load_n) }} N); at the loads in
  force {{ "%.6g"|format(run_values.cross.mass) }}
s443_H_diagonal: >-
  at the printed inputs (P = {{ "%.4g"|format(thesis_specs.diagonal.load_n) }} N); at the loads
  in force {{ "%.6g"|format(run_values.diagonal.H) }}
s443_rl_diagonal: >-
  at the printed inputs (P = {{ "%.4g"|format(thesis_specs.diagonal.load_n) }} N); Eq 4.2 as
  derived (members-eq42); at the loads in force {{ "%.6g"|format(run_values.diagonal.rl) }}
s443_rd_diagonal: >-
  at the printed inputs (P = {{ "%.4g"|format(thesis_specs.diagonal.load_n) }} N); at the loads
  in force {{ "%.6g"|format(run_values.diagonal.rd) }}
s443_mass_diagonal: >-
  Eqs 4.3, 4.7, 4.8 rolled up from the printed radii (members.csv s443_rl_diagonal,
  s443_rd_diagonal); at the printed inputs {{ "%.6g"|format(thesis_values.diagonal.mass) }}
s444_stick_mass: stick_mass_kg from the sizing stage
s444_tension_load: equal shares over the levels
s444_cord_diameter: >-
  required {{ "%.3f"|format(cords.cord.required_diameter_m * 1e3) }} mm, rounded up
s444_cord_mass: assumed Kevlar density
