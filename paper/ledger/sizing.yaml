# Ledger entries of the sizing stage (seed 000 ch. 2, sec. 4.2): for each ledger id, its topic,
# what the source says, what we found and the evidence, as Jinja2 templates filled from the
# facts that workflow/studies/sizing.py computes (`printed` holds the published values as
# printed, workflow/resources/published/sizing.csv; `variants` the rows of the variant study by
# name, `found` its row of the configured inputs). Plain text: the ledger is escaped for LaTeX.
sizing-specific-stiffness:
  topic: E0/rho_s of graphite-epoxy (sec. 2.2)
  # a quotation of the source: its inputs as printed, its result from the published values
  source_says: >-
    E0/rho_s = {{ printed["s22_specific_stiffness"] }} m2/s2 for E0 = 110.2 GPa and
    rho_s = 1522 kg/m3.
  finding: >-
    The printed ratio is a misprint of {{ "%.3e"|format(specific_stiffness) }}:
    {{ "%g"|format(youngs_modulus_gpa) }} GPa / {{ "%g"|format(density_kg_per_m3) }} kg/m3 =
    {{ "%.5e"|format(unrounded_ratio) }} m2/s2, and the tables were computed with this ratio
    rounded to {{ specific_stiffness_digits }} digits
    ({{ "%.4e"|format(specific_stiffness) }}).
  evidence: >-
    Cells of Tables 2-1/2-2 reproduced to the printed digits:
    {{ found.matched }}/{{ found.cells }} with {{ "%.4e"|format(specific_stiffness) }};
    {{ variants["specific-stiffness-unrounded"].matched }}/{{ variants["specific-stiffness-unrounded"].cells }}
    with the unrounded {{ "%.5e"|format(unrounded_ratio) }};
    {{ variants["specific-stiffness-as-printed"].matched }}/{{ variants["specific-stiffness-as-printed"].cells }}
    with the printed value. The printed ratio would need
    rho_s = {{ "%.1f"|format(density_for_printed) }} kg/m3 at the stated E0, or
    E0 = {{ "%.2f"|format(modulus_for_printed_gpa) }} GPa at the stated rho_s; neither is stated
    in the source, and the tables follow the stated pair. The unrounded ratio changes the bay
    count of the truss cells
    {% for flip in bay_flips %}{% if not loop.first %}, {% endif %}2L = {{ "%g"|format(flip.segment_length_m) }} m,
    {{ "%g"|format(flip.spin_rate_rev_per_hr) }} rev/hr (b = {{ flip.bays }} -> {{ flip.bays_unrounded }},
    H_s = {{ "%.2f"|format(flip.H_m) }} -> {{ "%.2f"|format(flip.H_unrounded_m) }} m){% else %}(none){% endfor %}.
sizing-mass-ratio:
  topic: antenna-element mass ratio m_r (sec. 2.4)
  source_says: >-
    A preliminary m_r is found by first sizing with m_r = 0; that mass gives a more realistic
    m_r.
  finding: >-
    The tables use exactly one update: size with m_r = 0, set m_r = (element mass per length x
    2s)/m_s, size again. The converged fixed point m_r = M_e/m_s(m_r) gives lighter sticks, the
    truss much lighter, because its m_r = 0 mass is far below its final mass.
  evidence: >-
    Cells reproduced: single update
    {{ cells_by_mode.single_update.matched }}/{{ cells_by_mode.single_update.cells }}, fixed
    point {{ cells_by_mode.fixed_point.matched }}/{{ cells_by_mode.fixed_point.cells }},
    m_r = 0 {{ cells_by_mode.none.matched }}/{{ cells_by_mode.none.cells }}. Fixed point
    against the configured option, over the grid: tube
    {{ "%+.2f"|format(tube_change|min) }} % to {{ "%+.2f"|format(tube_change|max) }} %, truss
    {{ "%+.1f"|format(truss_change|min) }} % to {{ "%+.1f"|format(truss_change|max) }} %. At
    the Section 4.2 point: tube {{ "%.0f"|format(section.tube.mass_kg) }} ->
    {{ "%.0f"|format(section.tube_fixed_point.mass_kg) }} kg, truss
    {{ "%.0f"|format(section.truss.mass_kg) }} ->
    {{ "%.0f"|format(section.truss_fixed_point.mass_kg) }} kg
    (m_r {{ "%.3f"|format(section.truss.mass_ratio) }} ->
    {{ "%.3f"|format(section.truss_fixed_point.mass_ratio) }}; b {{ section.truss.bays }} ->
    {{ section.truss_fixed_point.bays }}).
sizing-bay-count-eq-2-15:
  topic: integer bay count and truss width (Eqs 2.14, 2.15)
  source_says: >-
    H_s = (2L/tan phi) INT[(tan phi/2L) sqrt(22.5 ...)] (Eq 2.15), from b = INT(2L/(H tan phi))
    (Eq 2.14).
  finding: >-
    Eq 2.15 as printed takes INT of 1/b (< 1) and gives H_s = 0; the tables use
    H_s = 2L/(b tan phi) with b = INT(2L/(H tan phi)) of Eq 2.14, truncated (never narrower
    than H).
  evidence: >-
    Eq 2.15 as printed at the Section 4.2 point: H_s = {{ "%g"|format(printed_eq_2_15) }} m
    (H = {{ "%.3f"|format(section.truss.H_required_m) }} m, b = {{ section.truss.bays }},
    H_s = {{ "%.3f"|format(section.truss.H_m) }} m from Eq 2.14). Truss cells reproduced: INT
    (floor) {{ found.truss_cells }}/{{ cells_per_table }}, nearest
    {{ variants["bays-nearest"].truss_cells }}/{{ cells_per_table }}, ceiling
    {{ variants["bays-ceil"].truss_cells }}/{{ cells_per_table }}.
sizing-rounding-boundary:
  topic: truss masses on a rounding boundary (Table 2-2)
  source_says: Table 2-2 prints masses to the kilogram.
  finding: >-
    The cells listed lie within
    {{ "%.2g"|format(largest_boundary_gap) if boundary_cells else "--" }} kg of the
    half-kilogram boundary, so the last printed digit depends on arithmetic detail that the
    thesis does not give; all other cells agree to the printed digit with the same inputs.
    Rounding one intermediate value as a hand computation might (Omega or m_r to 3-5 digits)
    moves each of these cells by more than its distance from the boundary, but no such rounding
    reproduces the whole table: the best reproduces {{ rounding_best_cells }} of the
    {{ rounding_cells }} mass cells of Table 2-2, against {{ truss_mass_cells_unrounded }}
    unrounded.
  evidence: >-
    {% if boundary_cells %}{% for cell in boundary_cells %}{% if not loop.first %}; {% endif %}{{ cell.id }}:
    computed {{ "%.3f"|format(cell.value) }}, printed {{ cell.printed }},
    {{ "%.3f"|format(cell.gap) }} from the boundary (relative
    {{ "%.1e"|format(cell.relative_gap) }}){% endfor %}. Intermediate roundings (Table 2-2 mass
    cells reproduced; the cells above):
    {% for rounding in roundings %}{% if not loop.first %}; {% endif %}{{ "Omega (rad/s)" if rounding.quantity == "spin" else "m_r" }}
    to {{ rounding.digits }} {{ "decimals" if rounding.decimals else "significant digits" }}:
    {{ rounding.matched }}/{{ rounding.cells }},
    {% for cell in boundary_cells %}{% if not loop.first %}, {% endif %}{{ cell.id }} {{ "%.3f"|format(rounding.boundary_masses[loop.index0]) }}{% endfor %}{% endfor %}{% else %}no
    cell of this run lies on a rounding boundary{% endif %}
sizing-nominal-deflection:
  topic: tube sized on the whole deflection (ch. 2 introduction)
  source_says: >-
    Setting the maximum deflection of Eq 2.2 to 0.5 cm, a 250-m-long tube segment would need a
    diameter of {{ printed["ch2_nominal_H"] }} m.
  finding: >-
    No spin rate is given. With the Chapter-2 procedure (margin, m_r single update) and
    g(delta) replaced by 1, the {{ "%g"|format(design_length_m) }} m tube needs far less than
    {{ printed["ch2_nominal_H"] }} m at {{ "%g"|format(spin_rate_rev_per_hr) }} rev/hr;
    {{ printed["ch2_nominal_H"] }} m follows for the same stick only at
    {{ "%.1f"|format(nominal.rate_for_printed_rev_per_hr) }} rev/hr, beyond the tables' spin
    rates. Searched over the readings the example leaves open (2L or L = 250 m, with or without
    the load margin, m_r updated or not, every spin rate of the tables),
    {% if nominal_hits %}{{ nominal_hits|length }} give the printed number{% else %}none gives
    the printed number; the nearest is {{ "%.1f"|format(nominal.nearest.H_m) }} m{% endif %}.
    The statement is qualitative: the deflection-based size is unreasonably large.
  evidence: >-
    Nominal-deflection tube, 2L = {{ "%g"|format(design_length_m) }} m:
    {{ "%.2f"|format(nominal.at_minimum.H_m) }} m at
    {{ "%g"|format(minimum_rate_rev_per_hr) }} rev/hr,
    {{ "%.2f"|format(nominal.at_selected.H_m) }} m at {{ "%g"|format(spin_rate_rev_per_hr) }}
    rev/hr; {{ "%g"|format(nominal_printed_width_m) }} m needs
    {{ "%.1f"|format(nominal.rate_for_printed_rev_per_hr) }} rev/hr. For
    2L = {{ "%g"|format(double_length_m) }} m at {{ "%g"|format(spin_rate_rev_per_hr) }}
    rev/hr: {{ "%.1f"|format(nominal.at_double_length.H_m) }} m. Readings searched:
    {{ nominal.readings|length }} (2L = {{ "%g"|format(design_length_m) }} or
    {{ "%g"|format(double_length_m) }} m, margin {{ "%g"|format(basis.load_margin) }} or 1,
    m_r {{ mode }} or none, the tables' {{ spin_rates_count }} spin rates);
    {{ nominal_hits|length }} give the printed {{ printed["ch2_nominal_H"] }}
    m{% if nominal_hits %} ({% for hit in nominal_hits %}{% if not loop.first %}; {% endif %}2L = {{ "%g"|format(hit.segment_length_m) }}
    m, margin {{ "%g"|format(hit.load_margin) }}, m_r {{ hit.mode }},
    {{ "%.3g"|format(hit.spin_rev_per_hr) }} rev/hr{% endfor %}){% endif %}; nearest
    {{ "%.2f"|format(nominal.nearest.H_m) }} m at
    2L = {{ "%g"|format(nominal.nearest.segment_length_m) }} m, margin
    {{ "%g"|format(nominal.nearest.load_margin) }}, m_r {{ nominal.nearest.mode }},
    {{ "%.3g"|format(nominal_nearest_rev_per_hr) }} rev/hr.
sizing-s42-bays:
  topic: Section 4.2 design lists (seed OCR)
  source_says: >-
    The truss parameters list 'number of segments = n =' and 'number of bays = b =' with the
    values lost in the OCR.
  finding: >-
    The computation fixes them: n = 2s/2L and b from Eq 2.14 at the selected spin rate.
  evidence: >-
    n = {{ "%g"|format(segments_n) }}, b = {{ section.truss.bays }} (bay length
    {{ "%.3f"|format(section.truss.bay_length_m) }} m); with b = {{ section.truss.bays }} the
    printed H_s, D_l, D_d and m_s are all reproduced
    (H_s = {{ "%.3f"|format(section.truss.H_m) }} m,
    D_l = {{ "%.4f"|format(100 * section.truss.D_longeron_m) }} cm,
    D_d = {{ "%.4f"|format(100 * section.truss.D_diagonal_m) }} cm,
    m_s = {{ "%.2f"|format(section.truss.mass_kg) }} kg).
sizing-downstream-mass:
  topic: the stick mass carried into sec. 4.4.4 and ch. 5
  source_says: >-
    Sec. 4.2 masses exclude joints and antenna elements; sec. 4.4.4 and ch. 5 use
    m_s = 12,573 kg, 'the thin-walled round tube antenna stick mass (with antenna elements)'.
  finding: >-
    That mass is the Sec. 4.2 tube plus the antenna elements
    ({{ "%g"|format(basis.element_mass_per_length_kg_per_m) }} kg/m over
    {{ "%g"|format(basis.stick_length_m) }} m); stick_design.json hands it on as
    stick_mass_kg, with both parts separately.
  evidence: >-
    tube {{ "%.2f"|format(section.tube.mass_kg) }} kg + elements
    {{ "%.2f"|format(element_mass_kg) }} kg =
    {{ "%.2f"|format(section.tube.mass_kg + element_mass_kg) }} kg.
sizing-truss-area:
  topic: truss area assumption A_s = 9 A_l (Eq 2.10)
  source_says: >-
    The diagonal area is about the longeron area, so A_s = 3A_l + 6A_d ~ 9A_l.
  finding: >-
    The designed diagonals are thinner than the longerons and inclined, so the stick's actual
    mass per length differs from 9 rho A_l (1 + m_r); the truss ends up with more margin than
    the {{ "%g"|format(basis.load_margin) }} asked for (most with the single update), the tube
    with that margin or slightly more.
  evidence: >-
    Section 4.2 truss:
    D_d/D_l = {{ "%.3f"|format(section.truss.D_diagonal_m / section.truss.D_longeron_m) }};
    actual rod area {{ "%.3f"|format(rod_area_cm2) }} cm2 per unit length against
    9 A_l = {{ "%.3f"|format(nine_longeron_area_cm2) }} cm2; margin achieved with the actual
    mass and EI: truss {{ "%.3f"|format(margins.truss) }}, tube
    {{ "%.4f"|format(margins.tube) }} (fixed point: truss
    {{ "%.3f"|format(margins.truss_fixed_point) }}, tube
    {{ "%.4f"|format(margins.tube_fixed_point) }}).
sizing-tube-inertia:
  topic: second moment of a thin-walled tube (sec. 2.4)
  source_says: >-
    A 0.025 mm tolerance on t gives a {{ printed["s24_thickness_I_error"] }} % error in I,
    'since I = pi D^3 t for a thin-walled tube'.
  finding: >-
    A thin-walled tube has I = pi D^3 t / 8 (the I/A = H^2/8 of Eq 2.7b, with which Table 2-1
    is reproduced); the missing 1/8 does not affect the {{ printed["s24_thickness_I_error"] }}
    %, which only needs I proportional to t.
  evidence: >-
    Section 4.2 tube: pi H^3 t / 8 = {{ "%.5g"|format(tube_inertia_closed_form_m4) }} m^4 =
    A H^2 / 8 = {{ "%.5g"|format(section.tube.I_m4) }} m^4; tolerance /
    t = {{ "%.3f"|format(thickness_error_percent) }} %.
sizing-diagonal-load:
  topic: load on the truss diagonals (Eqs 2.25, 2.26)
  source_says: >-
    The Euler load of a diagonal is set to 1.5 P_d with Q0 = rho_s (9 A_d) (1 + m_r) Omega^2 R,
    giving D_d independent of D_l (Eq 2.26).
  finding: >-
    The shear that the diagonals carry comes from the whole stick's load,
    rho_s A_s (1 + m_r) Omega^2 R with A_s of the longerons and diagonals together; writing it
    with the diagonal's own area under-loads the diagonals because they come out thinner than
    the longerons. Checked with its actual mass, the thesis's truss has a diagonal safety factor
    below the intended one; a consistent design (actual A_s, whole-stick load on both rod types,
    converged m_r) meets every factor and weighs less than the printed design.
  evidence: >-
    Section 4.2 truss checked with its actual mass per length: longeron factor
    {{ "%.3f"|format(factors.truss[0]) }}, diagonal factor
    {{ "%.3f"|format(factors.truss[1]) }} (asked
    {{ "%g"|format(basis.buckling_safety_factor) }}); with converged m_r the thesis model gives
    {{ "%.3f"|format(factors.truss_fixed_point[1]) }}. Over the grid the configured designs'
    diagonal factors run {{ "%.3f"|format(diagonal_factors|min) }} to
    {{ "%.3f"|format(diagonal_factors|max) }}. Consistent design at the Section 4.2 point:
    b = {{ section.truss_consistent.bays }},
    H_s = {{ "%.3f"|format(section.truss_consistent.H_m) }} m,
    D_l = {{ "%.3f"|format(100 * section.truss_consistent.D_longeron_m) }} cm,
    D_d = {{ "%.3f"|format(100 * section.truss_consistent.D_diagonal_m) }} cm,
    m_s = {{ "%.1f"|format(section.truss_consistent.mass_kg) }} kg, margin
    {{ "%.3f"|format(margins.truss_consistent) }}, factors
    {{ "%.3f"|format(factors.truss_consistent[0]) }} and
    {{ "%.3f"|format(factors.truss_consistent[1]) }}; over the grid its mass differs from the
    configured designs' by {{ "%+.1f"|format(consistent_change|min) }} % to
    {{ "%+.1f"|format(consistent_change|max) }} %.
# The inputs the tables pin: each moved by the variant study's relative step loses cells.
sizing-input-element-mass:
  topic: "input pinned by the tables: antenna element mass"
  source_says: 0.82 kg/m (ch. 1, ch. 2)
  finding: >-
    The tables are reproduced with antenna element
    mass = {{ "%g"|format(inputs.element_mass_per_length_kg_per_m) }} and lose cells when it
    moves by {{ "%g"|format(variant_step_percent) }} %: the value is the one the tables were
    computed with.
  evidence: >-
    cells reproduced: {{ found.matched }}/{{ found.cells }} as configured,
    {{ variants["element_mass_per_length_kg_per_m-"].matched }}/{{ variants["element_mass_per_length_kg_per_m-"].cells }}
    at -{{ "%g"|format(variant_step_percent) }} %,
    {{ variants["element_mass_per_length_kg_per_m+"].matched }}/{{ variants["element_mass_per_length_kg_per_m+"].cells }}
    at +{{ "%g"|format(variant_step_percent) }} %
sizing-input-radius:
  topic: "input pinned by the tables: radius R"
  source_says: R = 577.35 m (sec. 2.2)
  finding: >-
    The tables are reproduced with radius R = {{ "%g"|format(inputs.radius_m) }} and lose
    cells when it moves by {{ "%g"|format(variant_step_percent) }} %: the value is the one the
    tables were computed with.
  evidence: >-
    cells reproduced: {{ found.matched }}/{{ found.cells }} as configured,
    {{ variants["radius_m-"].matched }}/{{ variants["radius_m-"].cells }}
    at -{{ "%g"|format(variant_step_percent) }} %,
    {{ variants["radius_m+"].matched }}/{{ variants["radius_m+"].cells }}
    at +{{ "%g"|format(variant_step_percent) }} %
sizing-input-imperfection:
  topic: "input pinned by the tables: imperfection delta"
  source_says: delta = 10 % (sec. 2.4)
  finding: >-
    The tables are reproduced with imperfection
    delta = {{ "%g"|format(inputs.imperfection_1) }} and lose cells when it moves by
    {{ "%g"|format(variant_step_percent) }} %: the value is the one the tables were computed
    with.
  evidence: >-
    cells reproduced: {{ found.matched }}/{{ found.cells }} as configured,
    {{ variants["imperfection_1-"].matched }}/{{ variants["imperfection_1-"].cells }}
    at -{{ "%g"|format(variant_step_percent) }} %,
    {{ variants["imperfection_1+"].matched }}/{{ variants["imperfection_1+"].cells }}
    at +{{ "%g"|format(variant_step_percent) }} %
sizing-input-thickness:
  topic: "input pinned by the tables: wall thickness t"
  source_says: t_m = 0.381 mm (sec. 2.4)
  finding: >-
    The tables are reproduced with wall thickness
    t = {{ "%g"|format(inputs.wall_thickness_m) }} and lose cells when it moves by
    {{ "%g"|format(variant_step_percent) }} %: the value is the one the tables were computed
    with.
  evidence: >-
    cells reproduced: {{ found.matched }}/{{ found.cells }} as configured,
    {{ variants["wall_thickness_m-"].matched }}/{{ variants["wall_thickness_m-"].cells }}
    at -{{ "%g"|format(variant_step_percent) }} %,
    {{ variants["wall_thickness_m+"].matched }}/{{ variants["wall_thickness_m+"].cells }}
    at +{{ "%g"|format(variant_step_percent) }} %
sizing-input-frequency:
  topic: "input pinned by the tables: wave frequency f"
  source_says: 15 GHz antennas (ch. 1); Eq 2.5 leaves f symbolic
  finding: >-
    The tables are reproduced with wave frequency
    f = {{ "%g"|format(inputs.wave_frequency_hz) }} and lose cells when it moves by
    {{ "%g"|format(variant_step_percent) }} %: the value is the one the tables were computed
    with.
  evidence: >-
    cells reproduced: {{ found.matched }}/{{ found.cells }} as configured,
    {{ variants["wave_frequency_hz-"].matched }}/{{ variants["wave_frequency_hz-"].cells }}
    at -{{ "%g"|format(variant_step_percent) }} %,
    {{ variants["wave_frequency_hz+"].matched }}/{{ variants["wave_frequency_hz+"].cells }}
    at +{{ "%g"|format(variant_step_percent) }} %
sizing-input-diagonal-angle:
  topic: "input pinned by the tables: diagonal angle phi"
  source_says: phi = 30 deg (sec. 4.2 only)
  finding: >-
    The tables are reproduced with diagonal angle
    phi = {{ "%g"|format(inputs.diagonal_angle_deg) }} and lose cells when it moves by
    {{ "%g"|format(variant_step_percent) }} %: the value is the one the tables were computed
    with.
  evidence: >-
    cells reproduced: {{ found.matched }}/{{ found.cells }} as configured,
    {{ variants["diagonal_angle_deg-"].matched }}/{{ variants["diagonal_angle_deg-"].cells }}
    at -{{ "%g"|format(variant_step_percent) }} %,
    {{ variants["diagonal_angle_deg+"].matched }}/{{ variants["diagonal_angle_deg+"].cells }}
    at +{{ "%g"|format(variant_step_percent) }} %; integer angles searched: best
    {{ "%g"|format(angle_found_deg) }} deg with {{ angle_cells }}/{{ cells_per_table }} truss
    cells
