# Notes of the loads stage's scored rows (results/loads/reproduced.csv), by the kind of row
# (studies.loads_findings.NOTE_KINDS): which computation gave the value, as Jinja2 templates
# filled from the facts of workflow/studies/loads_findings.py and, as `row`, the row's own
# (`printed` holds the published values as printed). A row of no kind has no note.
figure_angles: from s and R of the config
node: node {{ row.node }}
spin_preload: P1 per m_s Omega^2 R
exact_coefficient: >-
  {{ row.exact }}
one_way: >-
  P{{ row.member }} is{{ "" if row.worst else " not" }} the worst one-way case of its type
point6_nodal: >-
  thrust signs ({{ signs.point6|join(", ") }}) at point 6
point3_nodal: >-
  thrust signs ({{ signs.point3_nodal|join(", ") }}) at point 3
equilibrium: equilibrium solve
fe: >-
  {{ ("FE reading: " ~ fe.best) if fe.reproduces_all else "stiffness-method solve" }}
fe_point3: >-
  {{ ("FE reading: " ~ fe.best) if fe.reproduces_all else "stiffness-method solve" }},
  thrust signs ({{ signs.point3|join(", ") }}) at point 3
hand_reading: >-
  hand reading: {{ hand.best }}
c11: >-
  P{{ row.member }},
  {% for part in row.parts %}point {{ part.node }}: {{ part.terms|join(" ") }}{{ "; " if not loop.last else "" }}{% endfor %}
  {{- ("; reading: " ~ c11.best) if c11.reproduces_all else "" }}
c11_row: as Table C-11 row {{ row.row }}
