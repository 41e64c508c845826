# Notes of the phase stage's scored rows (results/phase/reproduced.csv): for each published id,
# which computation gave its value, as Jinja2 templates filled from the facts of
# workflow/studies/phase.py. Ids without a note are computed as the row's quantity says.
t1-gain-p0: &quadrature quadrature
t1-gain-p1: *quadrature
t1-gain-p2: *quadrature
t1-gain-p3: *quadrature
t1-gain-p4: *quadrature
t1-hpw-p0: &half_power 2 u_1/2 / pi, D >> lambda
t1-hpw-p1: *half_power
t1-hpw-p2: *half_power
t1-hpw-p3: *half_power
t1-hpw-p4: *half_power
t1-zero-p0: &first_zero u_0 / pi
t1-zero-p1: *first_zero
t1-zero-p2: *first_zero
t1-zero-p3: *first_zero
t1-zero-p4: *first_zero
s6-loss-lambda50: >-
  e^(-rms^2), rms = {{ "%.4f"|format(phase50) }} rad; exact range over error types
  {{ "%.2f"|format(loss50_exact_pct[0]) }}-{{ "%.2f"|format(loss50_exact_pct[1]) }} %
s6-sl-overall-lambda50: >-
  largest overall increment ({{ worst_overall }});
  {% for o in overall50 %}{{ o.name }} {{ "%.1f"|format(o.db_down) }} dB{% if o.decrease %} (decrease){% endif %}{% if not loop.last %}, {% endif %}{% endfor %}
s6-sl-local-lambda16: >-
  Eq. 67 exact at the first side lobe with N^2 = 1/area ratio; Eq. 68 gives
  {{ "%.1f"|format(local16_eq68_db) }} dB
