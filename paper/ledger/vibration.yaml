# Ledger entries of the vibration stage (seed 000 ch. 5): for each ledger id, its topic, what
# the source says, what we found and the evidence, as Jinja2 templates filled from the facts
# that workflow/studies/vibration.py computes (`block` is the configuration block, `printed`
# the published values as printed, workflow/resources/published/vibration.csv). Plain text:
# the ledger is escaped for LaTeX.
vibration-tube-conventional:
  topic: >-
    conventional fundamental of the {{ "%g"|format(tube.length_m) }} m test tube (sec. 5.2)
  source_says: >-
    conventional analysis predicts {{ printed["s52_tube_conventional"] }} Hz and the
    finite-element model an identical value
  finding: >-
    The quoted figure is the thesis's own conventional value of this tube, Eq 5.1 with its
    Table 5-2 stick over {{ "%g"|format(block.thesis_stick_span_m) }} m
    ({{ "%.5f"|format(tube.table_stick_hz) }} Hz, Table 5-2's calculated omega_1), cut to
    {{ tube.decimals }} decimals ({{ ("%." ~ tube.decimals ~ "f")|format(tube.conventional_hz) }}
    Hz) where rounding gives {{ ("%." ~ tube.decimals ~ "f")|format(tube.rounded_hz) }} Hz:
    cutting moves it by {{ "%+.3f"|format(tube.cut_percent) }} %. Eq 5.1 with the text's
    rounded area gives {{ "%.5f"|format(tube.euler_bernoulli_hz) }} Hz
    ({{ "%+.3f"|format(tube.euler_bernoulli_percent) }} % from the quoted value). The exact
    Timoshenko beam {{ "rounds to the quoted value too" if tube.timoshenko_rounds else
    "does not round to the quoted value" }} ({{ "%.5f"|format(tube.timoshenko_hz) }} Hz), as
    the Timoshenko finite-element model does
    ({{ "%.5f"|format(tube.fe_timoshenko_consistent_hz) }} Hz): the 'identical value' of the
    finite-element run.
  evidence: >-
    Eq 5.1 (text's area): {{ "%.5f"|format(tube.euler_bernoulli_hz) }} Hz; exact Timoshenko:
    {{ "%.5f"|format(tube.timoshenko_hz) }} Hz; Table 5-2 stick by Eq 5.1:
    {{ "%.5f"|format(tube.table_stick_hz) }} Hz, cut
    {{ ("%." ~ tube.decimals ~ "f")|format(tube.conventional_hz) }} Hz;
    {% for fe in tube.fe %}FE {{ fe.theory }}/{{ fe.mass }}: {{ "%.5f"|format(fe.hz) }} Hz{{ "" if loop.last else "; " }}{% endfor %}
vibration-element-properties:
  topic: element properties of the FE runs (Tables 5-2, 5-4) against chapter 4
  source_says: >-
    the properties of the elements differ slightly from those calculated in Chapter 4 (sec.
    5.2.1); the two tables also differ from each other
  finding: >-
    The sticks' properties follow from the thesis's printed tube (sec. 4.2's diameter, the
    0.381 mm wall) by the thin-wall formulas, and are scored so. {% if properties.unexplained
    %}The {{ properties.unexplained|length }} cross and diagonal entries
    ({{ properties.unexplained|join(", ") }}) follow from no rollup of the printed truss
    columns of secs 4.4.2 and 4.4.3 (longerons alone as Eq 4.4 takes them, with the diagonals
    smeared along the column, the area of the printed mass with or without joints; the
    inertias likewise), though each lies between those candidates: they are inputs the thesis
    chose among the ways of counting the truss's material, as it says. The rows carry Eq 4.4's
    longeron values, and are explained only while the printed value lies inside the
    candidates' range. {% endif %}The FE models here take the tables' values (to reproduce
    Tables 5-3 and 5-5); the designed structure is analysed separately, with this run's
    designed members, which differ from the tables by the percentages below. The tables also
    take m = rho A, which leaves out the truss diagonals, the joints and the antenna elements.
  evidence: >-
    Candidates: {% for match in properties.matches %}{{ match.id }} printed {{ match.printed
    }}: {% for candidate in match.candidates %}{{ candidate.name }} {{ "%.4g"|format(candidate.value) }} ({{ "%+.2f"|format(candidate.percent) }} %){{ "" if loop.last else ", " }}{% endfor %}; closest: {{ match.closest }}{{ "" if loop.last else "; " }}{% endfor %}.
    This run's design against the tables: {% for row in properties.differences %}{{ row.table }} {{ row.member }}: A {{ "%.4g"|format(row.area_m2) }} vs designed {{ "%.4g"|format(row.designed_area_m2) }} ({{ "%+.2f"|format(row.area_percent) }} %), I {{ "%.4g"|format(row.inertia_m4) }} vs {{ "%.4g"|format(row.designed_inertia_m4) }} ({{ "%+.2f"|format(row.inertia_percent) }} %){{ "" if loop.last else "; " }}{% endfor %}
vibration-162-dof:
  topic: subdivision of the 162-DOF model (sec. 5.2.2)
  source_says: >-
    each cross and diagonal member is made of {{ block.stated_divisions_1 }} beam elements; the
    model has {{ printed["s522_dof"] }} degrees of freedom; it lists modes
    {{ model162.listed_modes|join(", ") }} as member modes and the first structural modes
  finding: >-
    {{ block.stated_divisions_1 }} elements per member with three translations at every node
    give {{ model162.stated_dof }} DOF, not {{ printed["s522_dof"] }}.
    {{ block.refined_divisions_1 }} elements per member with three translations per node give
    {{ model162.dof }} DOF and reproduce the printed mode numbering: the member modes come in
    clusters of 12 (six diagonals, two planes) and 18 (nine cross members), three harmonics
    each, so the first structural mode is mode {{ model162.first_structural }}. With
    {{ block.stated_divisions_1 }} elements it would be mode
    {{ model162.stated_first_structural }}. The printed third diagonal harmonic also carries
    the discretisation error of a coarse mesh, which the finer mesh does not.{% if
    model162.reduced_dof is not none and model162.reduced_dof == model162.dof %} The two
    statements do fit if the {{ block.stated_divisions_1 }}-element members were reduced to
    the translations of one node in {{ model162.reduced_every }} (Guyan master DOFs): that
    model has {{ model162.reduced_dof }} DOF and the frequencies of the
    {{ block.refined_divisions_1 }}-element model (listed modes {% if
    model162.reduced_within_precision %}agree to the frequencies' precision,
    {{ "%.0e"|format(precision) }} relative{% else %}agree within
    {{ "%.1e"|format(100 * model162.reduced_max_relative|abs) }} %{% endif %}), since the
    static shapes between master nodes are one element's cubics, so the reduced stiffness and
    mass are the coarser mesh's.{% endif %}
  evidence: >-
    {{ block.refined_divisions_1 }} elements: {% for c in model162.clusters %}{{ c.group }} harmonic {{ c.harmonic }} starts at mode {{ c.mode }} ({{ "%.6f"|format(c.frequency_hz) }} Hz, cluster of {{ c.size }}){{ "" if loop.last else "; " }}{% endfor %};
    first structural mode {{ model162.first_structural }}. {{ block.stated_divisions_1 }}
    elements: first structural mode {{ model162.stated_first_structural }}, third diagonal
    harmonic {{ "not found" if model162.stated_third_diagonal_hz is none else
    "%.6f Hz"|format(model162.stated_third_diagonal_hz) }}. Printed mode 67:
    {{ printed["t55_fea_mode67"] }} Hz; 9 omega_d = {{ "%.6f"|format(model162.nine_omega_d_hz) }}
    Hz; {% if model162.third_diagonal_hz is not none %}ours ({{ block.refined_divisions_1 }}
    elements) {{ "%.6f"|format(model162.third_diagonal_hz) }} Hz{% endif %}
vibration-member-modes:
  topic: member modes of the 162-DOF model (Table 5-5)
  source_says: FEA frequencies to five digits (modes 7 to 67)
  finding: >-
    Our refined model (same subdivision, Table 5-4 properties, hinged member ends, the sticks
    with the thesis's single-element mass) reproduces the member modes to a few tenths of a per
    cent, including the coarse mesh's overestimate of the third harmonic, but not to the
    printed five digits. A search over the formulation of the subdivided members
    ({{ model162.search_variants }} variants: every mass matrix of lss.femodal, both beam
    theories) finds none that does; each printed value lies between the variants' extremes
    (lumped mass below, the mass with deleted rotations above), so the gap is of the size that
    the undocumented beam element of SUPERB accounts for. A row is explained only while its
    printed value lies inside that range.
  evidence: >-
    {% for r in model162.member_rows %}mode {{ r.mode }}: thesis {{ "%.5g"|format(r.thesis_hz) }} Hz, ours {{ "%.5g"|format(r.ours_hz) }} Hz ({{ "%+.3f"|format(r.error_percent) }} %), variants {{ "%.5g"|format(r.search_low_hz) }} to {{ "%.5g"|format(r.search_high_hz) }} Hz{{ "" if loop.last else "; " }}{% endfor %}.
    Variants (error per listed mode): {% for v in model162.search_rows %}{{ v.members_mass }}/{{ v.theory }}: {% for n in model162.listed_modes %}{{ n }} {{ "%+.3f"|format(v["mode" ~ n ~ "_percent"]) }} %{{ "" if loop.last else ", " }}{% endfor %}{{ "" if loop.last else "; " }}{% endfor %}
vibration-structural-modes:
  topic: structural modes of the 27-DOF and 162-DOF models (Tables 5-3, 5-5)
  source_says: >-
    Table 5-3 lists 21 elastic modes of the 27-DOF model; Table 5-5 the first three structural
    modes of the 162-DOF model
  finding: >-
    The thesis's single-element, pin-ended members carry the cubic beam's consistent mass with
    the rotational degrees of freedom deleted, not condensed (lss.femodal mass
    '{{ block.thesis_single_element_mass }}'), and the linear axial mass. With it the 27-DOF
    model reproduces Table 5-3: {{ model27.rounded }} of {{ model27.modes }} modes round to the
    printed digits, the largest difference {{ "%.4f"|format(model27.max_percent) }} %. The
    same mass on the single-element sticks of the refined model gives the structural modes 97
    to 99 of Table 5-5 to within {{ "%.3f"|format(model162.struct_abs_max_percent) }} %
    ({{ model162.struct_rounded }} of {{ model162.struct_rows|length }} round to the printed
    digits); what remains is of the size of the subdivided members' formulation (ledger
    vibration-member-modes). That mass is not mechanically consistent: a hinged member turning
    about its centre moves as a rigid bar, whose inertia m a^2/3 (end displacements +a and -a)
    the condensed consistent mass gives, while the deleted rotations leave 204/420 m a^2: the
    rocking inertia is overstated by {{ "%.1f"|format(rocking.bare_excess_percent) }} %
    (Euler-Bernoulli, no rotary inertia; {{ "%.1f"|format(rocking.excess_percent) }} % for the
    Table 5-2 stick with {{ block.model_theory }} terms), the translation inertia m a^2 is the
    same. The low structural modes, in which the sticks rock, come out lower than with the
    condensed consistent mass, which the design analysis keeps: modes 7 to 21 by
    {{ "%.1f"|format(model27.lowering_min_percent) }} to
    {{ "%.1f"|format(model27.lowering_max_percent) }} % (the consistent mass gives them
    {{ "%.1f"|format(model27.raising_min_percent) }} to
    {{ "%.1f"|format(model27.raising_max_percent) }} % higher), the stick axial modes 22 to 27
    by at most {{ "%.3f"|format(model27.lowering_high_max_percent) }} %, the 162-DOF modes 97
    to 99 by {{ "%.1f"|format(model162.struct_lowering_min_percent) }} to
    {{ "%.1f"|format(model162.struct_lowering_max_percent) }} %.
  evidence: >-
    Table 5-2 stick element ({{ "%g"|format(rocking.element_length_m) }} m,
    {{ "%.6g"|format(rocking.element_mass_kg) }} kg): translation inertia
    {{ "%.6g"|format(rocking.thesis[0]) }} kg ({{ block.thesis_single_element_mass }}) vs
    {{ "%.6g"|format(rocking.model[0]) }} kg ({{ block.model_mass }}); rocking
    {{ "%.6g"|format(rocking.thesis[1]) }} kg vs {{ "%.6g"|format(rocking.model[1]) }} kg; bare
    Euler-Bernoulli element: rocking / (m L) = {{ "%.6f"|format(rocking.bare_thesis_ratio) }}
    vs {{ "%.6f"|format(rocking.bare_consistent_ratio) }}. 27-DOF:
    {% for r in model27.rows %}mode {{ r.mode }}: {{ "%.5g"|format(r.thesis_hz) }} vs {{ "%.6g"|format(r.ours_hz) }} Hz ({{ "%+.4f"|format(r.error_percent) }} %; condensed consistent {{ "%.5g"|format(r.consistent_hz) }} Hz){{ "" if loop.last else "; " }}{% endfor %};
    162-DOF: {% for r in model162.struct_rows %}mode {{ r.mode }}: thesis {{ "%.5g"|format(r.thesis_hz) }} Hz, ours {{ "%.5g"|format(r.ours_hz) }} Hz ({{ "%+.3f"|format(r.error_percent) }} %), variants {{ "%.5g"|format(r.search_low_hz) }} to {{ "%.5g"|format(r.search_high_hz) }} Hz{{ "" if loop.last else "; " }}{% endfor %}
vibration-predicted:
  topic: "'predicted' frequencies of Table 5-5"
  source_says: >-
    a predicted frequency from the near harmonic of a member (r^2 times the member's
    fundamental) for each listed mode
  finding: >-
    {% filter trim %}{% if model162.predicted_good %}The rule reproduces the entries for modes
    {{ model162.predicted_good|join(", ") }}. {% endif %}{% for s in model162.predicted_shifted
    %}Mode {{ s.mode }}: the printed value is the rule with its decimal point shifted
    {{ s.places }} place(s), i.e. {{ "%g"|format(s.factor) }} times the rule (a slip); the row
    is scored as printed. {% endfor %}{% if model162.predicted_copied %}The entries for modes
    {{ model162.predicted_copied|map(attribute="mode")|join(", ") }} are not the harmonic
    rule: they are the 27-DOF model's modes
    {{ model162.predicted_copied|map(attribute="model27_mode")|join(", ") }} (Table 5-3),
    printed in the prediction column; our 27-DOF model with the thesis's mass reproduces them,
    and the rows are scored so.{% endif %}{% endfilter %}
  evidence: >-
    {% for r in model162.rows %}mode {{ r.mode }}: printed {{ "%.5g"|format(r.thesis_predicted_hz) }} Hz, rule {{ r.rule }} = {{ "%.5g"|format(r.rule_hz) }} Hz, as the thesis filled the column {{ "%.5g"|format(r.as_printed_hz) }} Hz{{ "" if loop.last else "; " }}{% endfor %}
