# Notes of the vibration stage's scored rows (results/vibration/reproduced.csv): which
# computation gave each value, as Jinja2 templates filled from the facts of
# workflow/studies/vibration.py (`block` is the configuration block, `printed` the published
# values as printed) and `row`, the row of the table the value belongs to. A table's column
# shares one note: the key is the published id's table (t51, t53), or its table and column
# (t55_fea, t55_predicted; w1 and property for Tables 5-2 and 5-4).
t51: Eq 5.1 / 5.3
s51_spin_tension: members.json
s51_cross_string_f1: Eq 5.3 with the truss mass per length
s52_tube_conventional: >-
  Eq 5.1, Table 5-2 stick over {{ "%g"|format(block.thesis_stick_span_m) }} m, cut to
  {{ tube.decimals }} decimals
s52_tube_fe: "{{ tube.elements }} elements, {{ block.model_theory }}, {{ block.model_mass }} mass"
w1: Eq 5.1, rho A
property: "the thesis's printed chapter 4 design: {{ row.taken }}"
t53: >-
  {{ block.model_joints }} joints, {{ block.thesis_single_element_mass|replace("_", " ") }} mass
  (the thesis's single-element members), {{ block.model_theory }}
s521_dof: 3 translations x 9 joints
s522_dof: >-
  {{ block.refined_divisions_1 }} elements per cross and diagonal member, 3 DOF per node
t55_fea: >-
  {{ block.refined_divisions_1 }} elements per member, {{ model162.dof }} DOF, single-element
  sticks with {{ block.thesis_single_element_mass|replace("_", " ") }} mass; our mode
  {{ row.mode }}: {{ row.ours_is }}
t55_predicted: >-
  {% if row.rule.from_27dof_mode %}27-DOF mode {{ row.rule.from_27dof_mode }} (Table 5-3
  procedure){% else %}{{ "%g"|format(row.rule.factor) }} x Table 5-4 omega_1{% if
  row.rule.decimal_shift %}, decimal point shifted {{ row.rule.decimal_shift }} place(s) as
  printed{% endif %}{% endif %}
