# Ledger entries of the loads stage (seed 000 Sec. 4.3, App. C): for each ledger id, its topic,
# what the source says, what we found and the evidence, as Jinja2 templates filled from the
# facts that workflow/studies/loads_findings.py computes (`printed` holds the published values
# as printed, workflow/resources/published/loads.csv). The stage records an entry that explains
# row disagreements only while some row names it. Plain text: the ledger is escaped for LaTeX.
loads-c4-coefficients:
  topic: Table C-4 symbolic member loads (thrusters at point 6)
  source_says: >-
    Table C-4 prints the 21 member loads as linear forms in T_x, T_y, T_z and m_s Omega^2 R.
  finding: >-
    {{ c4.count }} of the 84 printed coefficients disagree with the exact sympy derivation;
    every other coefficient agrees. The thesis's own numbers in Table C-6 follow the exact
    coefficients, so these are misprints in Table C-4 (or in its scan).
  evidence: >-
    {% for line in c4.lines %}P{{ line.member }}, {{ line.name }}: printed
    {{ line.printed_form }}, exact {{ line.exact_form }}; at T = {{ thrust_n }} N the printed
    form gives {{ "%+.4f"|format(line.with_printed_n) }} N, the exact one
    {{ "%+.4f"|format(line.exact_n) }} N, Table C-6 prints {{ line.c6_printed }}
    N{{ "; " if not loop.last else "" }}{% endfor %}.
loads-c2-coefficients:
  topic: Table C-2 external loads (point 6)
  source_says: Table C-2 prints the nodal loads as linear forms in the thrusts.
  finding: >-
    {{ symbolic.C2.count }} printed coefficients disagree with the exact derivation. The numeric
    Table C-5 agrees with the exact forms, so these are misprints (or scan errors) in the
    symbolic table only.
  evidence: >-
    {% for line in symbolic.C2.lines %}node {{ line.node }} F_{{ line.axis }}, {{ line.name }}:
    printed {{ line.printed_form }}, exact {{ line.exact_form }} (nodal load at T =
    {{ thrust_n }} N: exact {{ "%+.4f"|format(line.exact_n) }} N, with the printed coefficients
    {{ "%+.4f"|format(line.with_printed_n) }} N, Table C-5 prints {{ line.numeric_printed }}
    N){{ "; " if not loop.last else "" }}{% endfor %}. Largest difference between the exact
    nodal loads and Table C-5: {{ "%.2e"|format(symbolic.C2.numeric_gap_n) }} N.
loads-c8-coefficients:
  topic: Table C-8 external loads (point 3)
  source_says: Table C-8 prints the nodal loads as linear forms in the thrusts.
  finding: >-
    {{ symbolic.C8.count }} printed coefficients disagree with the exact derivation. The numeric
    Table C-9 agrees with the exact forms, so these are misprints (or scan errors) in the
    symbolic table only.
  evidence: >-
    {% for line in symbolic.C8.lines %}node {{ line.node }} F_{{ line.axis }}, {{ line.name }}:
    printed {{ line.printed_form }}, exact {{ line.exact_form }} (nodal load at T =
    {{ thrust_n }} N: exact {{ "%+.4f"|format(line.exact_n) }} N, with the printed coefficients
    {{ "%+.4f"|format(line.with_printed_n) }} N, Table C-9 prints {{ line.numeric_printed }}
    N){{ "; " if not loop.last else "" }}{% endfor %}. Largest difference between the exact
    nodal loads and Table C-9: {{ "%.2e"|format(symbolic.C8.numeric_gap_n) }} N.
loads-point3-directions:
  topic: Thrust directions at point 3 (Tables C-8, C-9, C-10)
  source_says: >-
    App. C: the thrusters at point 3 act like those at point 6 (-x, +y, -z): M_x is negative
    (Eq. C.12) and the reaction to M_z is 'the same as in the previous analysis'; but the same
    paragraph gives M_y = +s T_x, which needs T_x along +x.
  finding: >-
    Table C-10 (member loads) follows these directions, but the nodal loads of Tables C-8 and
    C-9 are those of a thruster along +x (signs ({{ signs.point3_nodal|join(", ") }})). The FE
    run of Table C-10 therefore cannot have used the loads of Table C-9 as printed. Rows C9_*
    are computed with the table's +x.
  evidence: >-
    Largest |computed - printed| over Table C-9:
    {{ "%.2e"|format(directions.c9_gap_table_signs_n) }} N with signs
    ({{ signs.point3_nodal|join(", ") }}), {{ "%.3f"|format(directions.c9_gap_text_signs_n) }}
    N with the text's ({{ signs.point3|join(", ") }}). Over Table C-10:
    {{ "%.3f"|format(directions.c10_gap_text_signs_n) }} N with
    ({{ signs.point3|join(", ") }}), {{ "%.3f"|format(directions.c10_gap_table_signs_n) }} N
    with ({{ signs.point3_nodal|join(", ") }}) (P4 =
    {{ "%+.4f"|format(directions.p4_text_signs_n) }} N against
    {{ "%+.4f"|format(directions.p4_table_signs_n) }} N).
loads-c5-last-digit:
  topic: Table C-5 nodal loads, last digits
  source_says: Table C-5 lists the nodal loads applied to the FE model for thrusters at point 6.
  finding: >-
    {{ c5.count }} entries differ by one in the last printed digit; the same quantity appears
    correctly rounded elsewhere (Table C-9 prints the combination sqrt3 T/18 - T/9 as
    {{ printed["C9_n5_Fy"] }} N), and no reading of the hand arithmetic tried (terms rounded or
    cut before the sum, a short sqrt(3)) gives every entry: slips in the table's last digit.
  evidence: >-
    {% for part in c5.parts %}{{ part.id }}: printed {{ part.printed }}, exact
    {{ "%.6f"|format(part.exact) }} ({{ "%.2f"|format(part.units) }} units of the last printed
    digit){{ "; " if not loop.last else "" }}{% endfor %}
    {%- if c5_n4_fy_wrong %}; C9_n5_Fy exact {{ "%.6f"|format(c9_n5_fy_exact_n) }} N{% endif %}.
    Readings of the hand arithmetic tried (entries of Tables C-5, C-6 conventional and C-9 not
    reproduced, of {{ hand.entries }}):
    {% for name, missed in hand.misses.items() %}{{ name }}: {{ missed|length }}
    {%- if 0 < missed|length <= 6 %} ({{ missed|join(", ") }}){% endif %}
    {{- "; " if not loop.last else "" }}{% endfor %}. Best: {{ hand.best }}.
loads-c6-p5:
  topic: Table C-6, conventional column, P5
  source_says: >-
    Table C-6 prints P5 = {{ printed["C6_conv_P5"] }} N (conventional analysis).
  finding: >-
    The exact value rounds differently, and so does the thesis's own Table C-4 form of P5
    evaluated at T = {{ thrust_n }} N; its FE column ({{ printed["C6_fe_P5"] }} N) agrees with
    both. A last-digit slip in the table.
  evidence: >-
    P5 exact {{ "%.5f"|format(p5.exact_n) }} N; stiffness solve
    {{ "%.5f"|format(p5.stiffness_n) }} N; Table C-4's printed form at T = {{ thrust_n }} N:
    {{ "%.5f"|format(p5.printed_form_n) }} N; P5 under each hand reading:
    {% for name, force in hand.p5_n.items() %}{{ name }} {{ "%.5f"|format(force) }}
    N{{ ", " if not loop.last else "" }}{% endfor %}.
    Readings of the hand arithmetic tried (entries of Tables C-5, C-6 conventional and C-9 not
    reproduced, of {{ hand.entries }}):
    {% for name, missed in hand.misses.items() %}{{ name }}: {{ missed|length }}
    {%- if 0 < missed|length <= 6 %} ({{ missed|join(", ") }}){% endif %}
    {{- "; " if not loop.last else "" }}{% endfor %}. Best: {{ hand.best }}.
loads-fe-listing:
  topic: Finite-element member loads (Table C-6 FE column, Table C-10)
  source_says: >-
    The thesis's SUPERB beam-element model 'confirms the load values of the conventional
    analysis to three significant digits' (Table C-6) and gives Table C-10.
  finding: >-
    {{ fe.count }} FE values differ from the exact member loads in the last printed digit, by
    at most {{ "%.4f"|format(fe.worst_n) }} N: the thesis's FE listing carries small numerical
    errors (its output rounding or its run). Our stiffness-method truss solve agrees with the
    equilibrium solve to round-off, and no other reading of the FE model tried (the printed
    nodal loads, rigid joints with the thesis's beam sections, the T_x directions entry by
    entry) gives the listing: rigid joints move the loads much further away.
  evidence: >-
    {% for row in fe.wrong %}{{ row.id|replace("C6_fe_", "C-6 FE ")|replace("C10_", "C-10 ") }}:
    printed {{ row.printed }}, exact {{ "%.4f"|format(row.exact) }}{{ "; " if not loop.last else "" }}
    {%- endfor %}. Our stiffness and equilibrium solves agree {{ fe_solve_agreement }} N; the
    support reactions and the unapplied nodal loads agree {{ fe_reaction_agreement }} N.
    Readings of the FE model tried (entries of the two FE columns not reproduced, of
    {{ fe.entries }}):
    {% for reading in fe.readings %}{{ reading.name }}: C-6 {{ reading.c6|length }}
    {%- if 0 < reading.c6|length <= 6 %} ({{ reading.c6|join(", ") }}){% endif %}, C-10
    {{ reading.c10|length }}{% if 0 < reading.c10|length <= 6 %} ({{ reading.c10|join(", ") }}){% endif %}
    {{- "; " if not loop.last else "" }}{% endfor %}. Best: {{ fe.best }}; the frame moves P16
    to {% for frame in fe.frame_p16_n %}{{ "%+.4f"|format(frame.force_n) }} N
    ({{ frame.theory }}){{ ", " if not loop.last else "" }}{% endfor %} against the printed
    {{ printed["C6_fe_P16"] }} N.
loads-c11-stick-columns:
  topic: >-
    Table C-11 stick rows and Sec. 4.3.2 ('the antenna stick ... thrusters firing at point 6
    only')
  source_says: >-
    Table C-11 puts the stick's worst loads (P4 = {{ printed["C11_stick_min"] }} N and
    {{ printed["C11_stick_max"] }} N) under point-6 thrusters
    ({{ c11.printed_rows.stick_min.point6_printed }}, and
    {{ c11.printed_rows.stick_max.point6_printed }}) with none at point 3; Sec. 4.3.2 repeats
    'point 6 only'.
  finding: >-
    Those thrusters at point 6 cannot load P4 so: with them P4 is
    {{ "%+.4f"|format(c11.printed_eval.stick_min.force_n) }} N and
    {{ "%+.4f"|format(c11.printed_eval.stick_max.force_n) }} N. The same thrusters at point 3
    give the printed loads: the point-3 and point-6 columns are swapped in the stick rows (and
    Table C-10 indeed lists P4 = {{ printed["C10_P4"] }} N for point 3).
  evidence: >-
    P4 with the printed point-6 thrusters moved to point 3:
    {{ "%+.4f"|format(c11.swapped_n.stick_min) }} N and
    {{ "%+.4f"|format(c11.swapped_n.stick_max) }} N. Largest |P4| from point-6 thrusters alone:
    {{ "%.4f"|format(c11.point6_alone_stick_n) }} N.
loads-c11-cross:
  topic: Table C-11 cross-member worst compression
  source_says: >-
    Table C-11: P12 = {{ c11.cross_printed }} N (point-3 entry
    {{ c11.printed_rows.cross_min.point3_printed }}, point 6:
    {{ c11.printed_rows.cross_min.point6_printed }}).
  finding: >-
    P12 takes {% for term in c11.p12_coefficients %}{{ term.coefficient }} per newton along +x
    at point {{ term.node }}{{ ", " if not loop.last else "" }}{% endfor %}: +Tx at point 6
    with -Tx at point 3 gives {{ "%+.4f"|format(c11.computed.cross_min.force) }} N at T =
    {{ thrust_n }} N, and the state of the thrusters at points 3 and 6 closest to the printed
    value gives {{ "%+.4f"|format(c11.cross_closest_n) }} N. The printed value is the thesis's
    FE value of this superposition (its FE listing is off by up to
    {{ "%.3f"|format(fe_listing_max_n) }} N, ledger loads-fe-listing): of the readings of the
    superposition tried,
    {% for name in c11.cross_readings %}'{{ name }}'{{ ", " if not loop.last else "" }}{% else %}none{% endfor %} gives the printed digits here, and no
    reading gives every row of Table C-11.
  evidence: >-
    P12 for this combination at T = {{ thrust_n }} N:
    {{ "%+.4f"|format(c11.computed.cross_min.force) }} N; at exactly 1 lbf =
    {{ "%.5f"|format(lbf_n) }} N: {{ "%+.4f"|format(c11.at_lbf_n.cross_min) }} N. With +Tx at
    point 6 alone: {{ "%+.4f"|format(c11.printed_eval.cross_min.force_n) }} N.
    {% if c11.reproduces_all %}The reading '{{ c11.best }}' reproduces every row of Table
    C-11.{% else %}Readings of the superposition tried (rows of Table C-11 reproduced, of
    {{ c11.rows }}; cross and diagonal worst compression under each):
    {% for name, rows in c11.matched.items() %}{{ name }}: {{ rows|length }} (cross
    {{ "%+.4f"|format(c11["values"][name].C11_cross_min) }} N, diagonal
    {{ "%+.4f"|format(c11["values"][name].C11_diag_min) }}
    N){{ "; " if not loop.last else "" }}{% endfor %}. No reading gives every row; best:
    {{ c11.best }}.{% endif %}
loads-c11-diagonal:
  topic: Table C-11 diagonal worst compression
  source_says: >-
    Table C-11: a diagonal (member number illegible in the scan) carries
    {{ printed["C11_diag_min"] }} N with {{ c11.printed_rows.diag_min.point3_printed }} at point
    3 and {{ c11.printed_rows.diag_min.point6_printed }} at point 6.
  finding: >-
    The printed thrusters load P{{ c11.printed_eval.diag_min.member }} most, with
    {{ "%+.4f"|format(c11.printed_eval.diag_min.force_n) }} N: the row is
    P{{ c11.printed_eval.diag_min.member }}. The printed last digit differs by
    {{ "%.4f"|format(c11.diag_gap_n) }} N, within the thesis's FE error (its FE value of P18 in
    Table C-6 is {{ "%.4f"|format(c11.fe_p18_gap_n) }} N off, ledger loads-fe-listing).
  evidence: >-
    P{{ c11.computed.diag_min.member }} = {{ "%+.4f"|format(c11.computed.diag_min.force) }} N
    for {% for part in c11.diag_parts %}point {{ part.node }}: {{ part.terms|join(" ") }}{{ "; " if not loop.last else "" }}{% endfor %}
    at T = {{ thrust_n }} N; at exactly 1 lbf = {{ "%.5f"|format(lbf_n) }} N:
    {{ "%+.4f"|format(c11.at_lbf_n.diag_min) }} N.
    {% if c11.reproduces_all %}The reading '{{ c11.best }}' reproduces every row of Table
    C-11.{% else %}Readings of the superposition tried (rows of Table C-11 reproduced, of
    {{ c11.rows }}; cross and diagonal worst compression under each):
    {% for name, rows in c11.matched.items() %}{{ name }}: {{ rows|length }} (cross
    {{ "%+.4f"|format(c11["values"][name].C11_cross_min) }} N, diagonal
    {{ "%+.4f"|format(c11["values"][name].C11_diag_min) }}
    N){{ "; " if not loop.last else "" }}{% endfor %}. No reading gives every row; best:
    {{ c11.best }}.{% endif %}
loads-thesis-search:
  topic: Worst case within the thesis's own search (thrusters at points 3 and 6)
  source_says: >-
    App. C: 'the worst-case loads found by combining the two analyses are used as design
    loads'; calculating all combinations is 'too time-consuming'.
  finding: >-
    Even among the 3^6 = 729 states of the six thrusters at points 3 and 6, Table C-11 misses
    the worst compression of every member type: the exact minima follow.
  evidence: >-
    Exact over points [{{ search_nodes|join(", ") }}]:
    {% for kind, worst in by_type.items() %}{{ kind }} {{ "%+.4f"|format(worst.search) }} N
    (Table C-11 {{ "%+.4f"|format(worst.thesis) }} N){{ ", " if not loop.last else "" }}{% endfor %}.
loads-factor-three:
  topic: Is the factor of {{ "%g"|format(factor) }} on the Table C-11 loads enough?
  source_says: >-
    Sec. 4.3.2: 'A factor of {{ "%g"|format(factor) }} will be used' to allow for more severe
    combinations.
  finding: >-
    Over every combination of thrusters (off, +T, -T) at all nine hinge points the exact worst
    compression exceeds {{ "%g"|format(factor) }} x Table C-11 for
    {{ short_types|join(", ") if short_types else "no member type" }}
    {%- if short_types %}: the factor is not enough if many thrusters may fire at once; it
    covers the cases with few thrusters (below).{% else %}.{% endif %}
  evidence: >-
    Exact envelope at Omega = {{ table_spin_rate_rad_s }} rad/s:
    {% for kind, worst in by_type.items() %}{{ kind }} {{ "%+.4f"|format(worst.all) }} N
    (P{{ worst.governing }}; factor needed {{ "%.2f"|format(worst.needed) }}, factor
    {{ "%g"|format(factor) }} covers up to {{ worst.covers }} simultaneous
    thrusters){{ ", " if not loop.last else "" }}{% endfor %}.
