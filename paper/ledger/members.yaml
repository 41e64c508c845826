# Ledger entries of the members stage (seed 000 sec. 4.4): for each ledger id, its topic, what
# the source says, what we found and the evidence, as Jinja2 templates filled from the facts
# that workflow/studies/members.py computes (`printed` holds the published values as printed,
# workflow/resources/published/members.csv; `printed_value` the same as numbers). Plain text:
# the ledger is escaped for LaTeX.
members-eq42:
  topic: Eq 4.2, the longeron cubic in r_l^2
  source_says: >-
    Eq 4.2 as printed (OCR-garbled): bracket [l/b + 2 b a sqrt3 tan(phi)] and constant term
    (2/3)[P l tan(phi)/(pi^3 E)]^2.
  finding: >-
    Equilibrium of the most loaded longeron (P/3 plus the amplified bow moment over the
    longeron's distance H/sqrt3, buckling over one bay) gives the bracket
    [l/b + 2 sqrt3 a tan(phi)] and the constant (8/3)[P l tan(phi)/(pi^3 E)]^2. At the thesis's
    inputs this reading reproduces {{ derived_matches }} of the 4 printed cross-member values,
    the printed reading {{ printed_reading_matches }}.
  evidence: >-
    at b = {{ printed.s442_bays_cross }}, phi = {{ printed.s442_phi_cross }} deg,
    P = {{ "%.4g"|format(thesis_specs.cross.load_n) }} N: derived reading
    r_l = {{ "%.4f"|format(thesis_values.cross.rl) }} mm,
    m = {{ "%.2f"|format(thesis_values.cross.mass) }} kg (thesis {{ printed.s442_rl_cross }} mm,
    {{ printed.s442_mass_cross }} kg); printed reading
    r_l = {{ "%.3f"|format(printed_reading_values.rl) }} mm,
    m = {{ "%.1f"|format(printed_reading_values.mass) }} kg.
members-bays:
  topic: number of bays b of the truss columns
  source_says: >-
    mass is minimum at 'approximately' {{ printed.s442_bays_cross }} (cross) and
    {{ printed.s443_bays_diagonal }} (diagonal) bays
  finding: >-
    The published b are the integer optima rounded to a round number (here to a multiple of
    {{ bay_count_step }}); the mass curve is so flat there that the rounding costs a negligible
    mass.
  evidence: >-
    integer optima at phi = {{ "%g"|format(cross.selected_phi_deg) }} deg:
    b = {{ "%.0f"|format(cross.optimum.bays) }}
    (cross, {{ "%.4f"|format(cross.optimum.mass_kg) }} kg;
    at b = {{ "%.0f"|format(cross.chosen.bays) }}: {{ "%.4f"|format(cross.chosen.mass_kg) }} kg)
    and b = {{ "%.0f"|format(diagonal.optimum.bays) }}
    (diagonal, {{ "%.4f"|format(diagonal.optimum.mass_kg) }} kg;
    at b = {{ "%.0f"|format(diagonal.chosen.bays) }}:
    {{ "%.4f"|format(diagonal.chosen.mass_kg) }} kg).
members-diagonal-inputs:
  topic: published diagonal member design (sec. 4.4.3)
  source_says: >-
    P = {{ printed.s443_load_diagonal }} N, l = {{ printed.s443_length_diagonal }} m,
    a/l = {{ "%g"|format(thesis_specs.diagonal.imperfection_ratio) }},
    b = {{ printed.s443_bays_diagonal }}, phi = {{ printed.s443_phi_diagonal }} deg give
    H = {{ printed.s443_H_diagonal }} m, r_l = {{ printed.s443_rl_diagonal }} mm,
    r_d = {{ printed.s443_rd_diagonal }} mm, m = {{ printed.s443_mass_diagonal }} kg.
  finding: >-
    {% if diagonal_explained %}The published diagonal member does not follow from its stated
    inputs: it is lighter than the lightest column over all b at those inputs.
    {% else %}At the configured inputs the published diagonal mass is attainable.
    {% endif %}Holding b and phi and solving for one input at a time to give the published mass:
    {% for field, label, pattern, unit in [("imperfection_ratio", "a/l", "%.6f", ""),
    ("load_n", "P", "%.4f", " N"), ("length_m", "l", "%.2f", " m")] %}{% set inference = inferred[field] %}
    {%- if inference.trial is none %}no {{ label }} in
    [{{ "%.4g"|format(inference.bracket[0]) }}, {{ "%.4g"|format(inference.bracket[1]) }}]
    gives it{% else %}{{ label }} = {{ pattern|format(inference.value) }}{{ unit }} gives
    r_l = {{ "%.4f"|format(inference.trial.longeron_radius_m * 1e3) }} mm,
    r_d = {{ "%.4f"|format(inference.trial.diagonal_radius_m * 1e3) }} mm,
    H = {{ "%.4f"|format(inference.trial.longeron_spacing_m) }} m ({{ inference.matches }} of
    these 3 printed values match){% endif %}{% if not loop.last %}; {% endif %}{% endfor %}.
  evidence: >-
    at the stated inputs (P = {{ "%.4g"|format(thesis_specs.diagonal.load_n) }} N,
    l = {{ "%.5g"|format(thesis_specs.diagonal.length_m) }} m,
    a/l = {{ "%g"|format(thesis_specs.diagonal.imperfection_ratio) }},
    b = {{ "%.0f"|format(printed_value.s443_bays_diagonal) }},
    phi = {{ "%g"|format(printed_value.s443_phi_diagonal) }} deg):
    r_l = {{ "%.4f"|format(thesis_values.diagonal.rl) }} mm,
    r_d = {{ "%.4f"|format(thesis_values.diagonal.rd) }} mm,
    m = {{ "%.2f"|format(thesis_values.diagonal.mass) }} kg; least mass over all
    b = {{ "%.2f"|format(least_stated_mass_kg) }} kg against the published
    {{ "%g"|format(printed_value.s443_mass_diagonal) }} kg.
members-continuous-optimum:
  topic: optimum over b and phi (sec. 4.4.2, Figures 4-3, 4-4)
  source_says: >-
    phi = {{ printed.s442_phi_cross }} deg is chosen as lighter than the other angles tried; b
    is found by iteration.
  finding: >-
    Mass keeps falling below {{ "%g"|format(cross.selected_phi_deg) }} deg: with b and phi
    continuous the optimum lies at phi = {{ "%.1f"|format(cross.continuous.phi_deg) }} deg,
    {{ "%.1f"|format(cross_saving_percent) }} % lighter for the cross member and
    {{ "%.1f"|format(diagonal_saving_percent) }} % for the diagonal member than the discrete
    choice.
  evidence: >-
    cross member: phi = {{ "%.2f"|format(cross.continuous.phi_deg) }} deg,
    b = {{ "%.1f"|format(cross.continuous.bays) }},
    m = {{ "%.2f"|format(cross.continuous.mass_kg) }} kg vs
    {{ "%.2f"|format(cross.chosen.mass_kg) }} kg at
    phi = {{ "%g"|format(cross.selected_phi_deg) }} deg,
    b = {{ "%.0f"|format(cross.chosen.bays) }}; diagonal member:
    phi = {{ "%.2f"|format(diagonal.continuous.phi_deg) }} deg,
    b = {{ "%.1f"|format(diagonal.continuous.bays) }},
    m = {{ "%.2f"|format(diagonal.continuous.mass_kg) }} kg vs
    {{ "%.2f"|format(diagonal.chosen.mass_kg) }} kg.
members-level-shares:
  topic: spin tension shared among the levels (sec. 4.4.4)
  source_says: >-
    adding the two tension-only levels reduces the cross-member spin load by two-fifths: each
    of the five levels carries an equal share of m_s
  finding: >-
    Equal shares is a lumping assumption. Sharing by tributary stick length loads the interior
    levels, the tension-only ones among them, {{ "%.0f"|format(tributary_excess_percent) }} %
    more; the chosen cord {{ "carries" if tributary_cord_carries else "does not carry" }} that
    load.
  evidence: >-
    cord design load {{ "%.1f"|format(cords.design_load_n) }} N (equal shares) vs
    {{ "%.1f"|format(cords.tributary_cord.design_load_n) }} N (tributary); required diameter
    {{ "%.3f"|format(cords.cord.required_diameter_m * 1e3) }} mm vs
    {{ "%.3f"|format(cords.tributary_cord.required_diameter_m * 1e3) }} mm; the chosen
    {{ "%.2f"|format(cords.cord.diameter_m * 1e3) }} mm cord carries
    {{ "%.0f"|format(cords.cord.capacity_n) }} N.
members-design-loads:
  topic: design loads of the truss columns (sec. 4.4.2, 4.4.3)
  source_says: >-
    P = {{ printed.s442_load_cross }} N for the cross member and
    {{ printed.s443_load_diagonal }} N for the diagonal member (3 times the printed worst-case
    compression, {{ compression.cross }} N and {{ compression.diagonal }} N, sec. 4.3.2)
  finding: >-
    The thesis's procedure, {{ "%g"|format(factor) }} x its printed compression, gives
    {% for k in member_types %}{{ "%g"|format(factor) }} x {{ compression[k] }}
    N = {{ "%.4f"|format(procedure_load[k]) }} N for the {{ k }} member
    ({{ "the printed load" if procedure_ok[k] else "not the printed load" }})
    {%- if not loop.last %}; {% endif %}{% endfor %}.
    {% for k in member_types if not procedure_ok[k] %}{% if not loop.first %} {% endif %}The
    printed {{ k }} load {{ printed[section[k] ~ "_load_" ~ k] }} N is
    {{ "%g"|format(factor) }} x a compression between {{ "%.4f"|format(load_band[k][0]) }} and
    {{ "%.4f"|format(load_band[k][1]) }} N, which the thesis prints as {{ compression[k] }} N;
    the loads stage's {{ in_force }}-convention compression is
    {{ "%.4f"|format(in_force_compression[k]) }} N (why it differs from the thesis's FE value
    is the loads stage's finding).{% endfor %} The loads in force (convention
    {{ in_force }}) are {% for k in member_types %}{{ "%.4f"|format(specs[k].load_n) }}
    N ({{ "%+.2f"|format(load_change_percent[k]) }} % on the printed {{ k }} load)
    {%- if not loop.last %} and {% endif %}{% endfor %}; the structure's members follow them,
    and the rows of the printed designs are computed at the printed loads.
  evidence: >-
    {% for k in member_types %}{{ k }}: P = {{ "%.4f"|format(specs[k].load_n) }} N gives
    r_l = {{ "%.4f"|format(run_values[k].rl) }} mm,
    r_d = {{ "%.4f"|format(run_values[k].rd) }} mm,
    m = {{ "%.3f"|format(run_values[k].mass) }} kg;
    P = {{ "%.4g"|format(thesis_specs[k].load_n) }} N gives
    r_l = {{ "%.4f"|format(thesis_values[k].rl) }} mm,
    r_d = {{ "%.4f"|format(thesis_values[k].rd) }} mm,
    m = {{ "%.3f"|format(thesis_values[k].mass) }} kg; {{ "%g"|format(factor) }} x the printed
    compression gives {{ "%.4f"|format(procedure_load[k]) }} N
    {%- if not loop.last %}; {% endif %}{% endfor %}. Printed cross-member design values
    reproduced at the printed load: {{ derived_cross_matches }} of 4, at the loads in force:
    {{ run_cross_matches }} of 4.
members-diagonal-mass-from-radii:
  topic: diagonal member mass from its printed rod radii (sec. 4.4.3)
  source_says: >-
    r_l = {{ printed.s443_rl_diagonal }} mm, r_d = {{ printed.s443_rd_diagonal }} mm,
    b = {{ printed.s443_bays_diagonal }}, l = {{ printed.s443_length_diagonal }} m:
    m_dm = {{ printed.s443_mass_diagonal }} kg.
  finding: >-
    The printed mass is the mass of the printed rods: Eqs 4.3, 4.7 and 4.8 rolled up from the
    printed radii give {{ "%.2f"|format(radii_mass) }} kg, and the radii's last printed digits
    leave it between {{ "%.2f"|format(radii_mass_low) }} and
    {{ "%.2f"|format(radii_mass_high) }} kg, which holds the printed
    {{ printed.s443_mass_diagonal }} kg. The unrounded chain at the stated inputs (the same
    equations from P, l, a/l, b, phi) gives {{ "%.2f"|format(stated_mass) }} kg,
    {{ "%+.2f"|format(stated_over_printed_percent) }} % on the printed mass and
    {{ "%+.2f"|format(stated_over_radii_percent) }} % on the rolled-up one (see
    members-diagonal-inputs for the radii).
  evidence: >-
    rolled-up mass {{ "%.4f"|format(radii_mass) }} kg (radii at the low ends of their
    rounding: {{ "%.4f"|format(radii_mass_low) }} kg, high ends:
    {{ "%.4f"|format(radii_mass_high) }} kg; relative half-width
    {{ "%.2e"|format(radii_half_width) }}); stated inputs:
    r_l = {{ "%.4f"|format(thesis_values.diagonal.rl) }} mm,
    r_d = {{ "%.4f"|format(thesis_values.diagonal.rd) }} mm,
    m = {{ "%.4f"|format(stated_mass) }} kg.
