# Ledger entries of the spin stage (seed 000 ch. 3, App. B): for each ledger id, its topic, what
# the source says, what we found and the evidence, as Jinja2 templates filled from the facts
# that workflow/studies/spin.py computes (`printed` holds the published values as printed,
# workflow/resources/published/spin.csv). Plain text: the ledger is escaped for LaTeX. An entry
# is recorded when the study finds its condition (spin-appendix-b-nonmonotone: a rise of the
# printed column).
spin-precession-model:
  topic: Appendix B precession against a first-principles model
  source_says: >-
    24-hour precession from {{ printed["b-precess-" ~ first_key] }} deg ({{ first_key }} rev/hr)
    to {{ printed["b-precess-" ~ last_key] }} deg ({{ last_key }} rev/hr), from an unpublished
    FORTRAN program; solar pressure moves the centre of mass out of the equatorial plane and
    gravity gradient then increases precession (sec. 3.2)
  finding: >-
    Confirmed: first-principles torques are far smaller. Three identical unshaded cylinders
    carry equal forces whose moments cancel about the centre, so only shadows (a fraction of a
    degree of spin phase, six times a revolution) and gravity gradient remain; mirror-image
    shadow events cancel all but a small reflected-light torque. The printed column's own
    consistency says what kind of torque the unpublished program applied: one proportional to
    the solar force (as D) with a nearly constant lever, not a shadow torque (as D^2) nor
    gravity gradient; but no member of any family tried reproduces the printed digits on more
    than {{ best_family.rows }} of the {{ rows }} rows (best: {{ best_family.family }}), so the
    procedure cannot be recovered from what Appendix B prints. The rows stay explained; the
    design uses the first-principles model only as this comparison, and the published column
    for the selection.
  evidence: >-
    At {{ "%g"|format(rate) }} rev/hr the model's spin-averaged solar torque is
    {{ "%.3g"|format(solar_torque) }} N m and its 24-h precession
    {{ "%.3g"|format(model_daily) }} deg (analytic constant-torque check
    {{ "%.3g"|format(analytic_daily) }} deg); Appendix B's {{ "%.3g"|format(published_daily) }}
    deg needs {{ "%.3g"|format(implied_torque) }} N m, {{ "%.3g"|format(torque_ratio) }} times
    more. Over {{ first_key }}-{{ last_key }} rev/hr the ratio of published to modelled
    precession is {{ "%.3g"|format(ratio_min) }}-{{ "%.3g"|format(ratio_max) }}. Gravity
    gradient alone (centre of mass driven up to {{ "%.3g"|format(cm_offset) }} m out of plane)
    gives {{ "%.3g"|format(gravity_daily) }} deg. Lateral surfaces without the end discs (the
    absorbed light off-axis) would give {{ "%.3g"|format(other_daily) }} deg, also not
    Appendix B's trend. Appendix B's torque equals the solar force
    ({{ "%.3g"|format(solar_force) }} N at the chosen rate) times a lever of
    {{ "%.3g"|format(lever_min) }}-{{ "%.3g"|format(lever_max) }} m at every rate: it grows
    with the projected area (as D), whereas a shadow torque grows as D^2 (shadow width times
    window length). Sampling the torque {{ steps_per_period }} times a revolution (a fixed step
    of the spin period / {{ steps_per_period }}) gives, over {{ aliasing_phases }} start phases,
    {{ "%.2g"|format(sampled_min) }}-{{ "%.3g"|format(sampled_max) }} N m instead of
    {{ "%.3g"|format(solar_torque) }} N m: aliasing distorts but cannot reach Appendix B. With
    the model's precession the least acceptable rate would be
    {{ "%.3g"|format(model_rate) if model_rate is not none else "--" }} rev/hr. Search over
    one-parameter families fitted to the printed column (half a unit of the last digit
    {{ "%.2g"|format(half_unit_max) }} deg):
    {% for f in families -%}
    {{ f.family }}: least-squares rms {{ "%.2g"|format(f.rms_pct) }} % (max
    {{ "%.2g"|format(f.max_pct) }} %), at most {{ f.rows }} of {{ rows }} rows to the printed
    digits{{ "; " if not loop.last else "" }}
    {%- endfor %}. The constant lever fits best at {{ "%.3g"|format(lever_fit) }} m; its best
    count is reached at {{ "%.4g"|format(lever_most_rows) }} m. Each printed value against the
    line of the median lever ({{ "%.4g"|format(median_lever) }} m):
    {% for row in lever_scatter -%}
    {{ row.key }} rev/hr {{ "%+.2f"|format(100 * row.share) }} %{{ ", " if not loop.last else "" }}
    {%- endfor %}: a scatter of several per cent on some rows between rows within a fraction of
    a per cent, which no smooth function of the printed inputs (radius, mass and inertias all
    vary smoothly with the spin rate) can follow.
spin-appendix-b-step:
  topic: Appendix B integration step
  source_says: >-
    step = spin period / {{ steps_per_period }} (approximately), printed in whole seconds
  finding: >-
    The printed steps are the spin period / {{ steps_per_period }} cut to whole seconds except
    where listed, which is rounded up; no single whole-second rounding gives the whole column
    (search below), so the table mixes two rounding rules.
  evidence: >-
    Rows each rounding rule of period / {{ steps_per_period }} misses (rev/hr):
    {% for r in step_rules -%}
    {{ r.rule }}: {{ r.rates|join(", ") or "none" }}{{ "; " if not loop.last else "" }}
    {%- endfor %}. floor(period / {{ steps_per_period }}) differs from the printed step at
    {{ step_mismatch|map(attribute="key")|join(", ") or "no" }} rev/hr;
    {% for m in step_mismatch -%}
    {{ m.key }} rev/hr: period/{{ steps_per_period }} = {{ "%.4g"|format(m.exact) }} s, printed
    {{ m.printed }} s{{ "; " if not loop.last else "" }}
    {%- endfor %}
spin-appendix-b-ixx-11:
  topic: Appendix B I_xx at {{ ixx_key }} rev/hr
  source_says: >-
    I_xx = {{ printed["b-ixx-" ~ ixx_key] }}e9 slug ft^2 at {{ ixx_key }} rev/hr
  finding: >-
    A digit transposition in the printed value: every other row follows I_xx = 3 I_zz / 4
    (= M s^2) to the printed digits, and where a row breaks that rule the rule gives the
    printed value with two neighbouring digits swapped; no computation from the printed inputs
    gives the printed digits.
  evidence: >-
    {% if ixx_in_rows -%}
    Rows whose printed I_xx is not (I_xx / I_zz = {{ "%.4g"|format(ixx_ratio) }}) x printed
    I_zz:
    {% for row in ixx_broken -%}
    {{ row.key }} rev/hr: rule {{ "%.4g"|format(row.rule) }}, printed {{ row.printed }}
    {%- if row.swapped is not none %} (with two digits swapped:
    {{ "%g"|format(row.swapped) }}){% endif %}{{ ", " if not loop.last else "" }}
    {%- else %}none{% endfor %}. Derived from the sizing at {{ ixx_key }} rev/hr:
    {{ "%.4g"|format(ixx_derived) }}e9 slug ft^2; printed I_zz / I_xx there =
    {{ "%.4g"|format(ixx_printed_ratio) }} against {{ "%.4g"|format(ixx_inverse_ratio) }} on
    every row of the derivation
    {%- else -%}
    {{ ixx_key }} rev/hr not in the configured rates
    {%- endif %}
spin-appendix-b-sizing:
  topic: Which stick sizing Appendix B used
  source_says: >-
    segments sized as clamped at both ends (sec. 3.2); mass = 3 (1.15) m_s; I_xx = I_yy = 3 m_s
    s^2; I_zz = 4 m_s s^2 (App. B, OCR)
  finding: >-
    Appendix B is reproduced by a round tube with 2L = 250 m, the clamped-step coefficient of
    Eq A.15 (152/125 x 1/24) multiplied by delta rather than delta/(1+delta), m_r from one
    update, and a mass that includes the antenna elements and the 15 % joints; I_xx = M s^2
    and I_zz = M R^2 with M the total mass (so the garbled legend reads 3(1.15) m_s s^2 and
    4(1.15) m_s s^2).
  evidence: >-
    {% for v in variants -%}
    {{ v.variant }}: max |rel. error| radius {{ "%.2g"|format(v.radius_max_abs_rel_err) }},
    mass {{ "%.2g"|format(v.mass_max_abs_rel_err) }}{{ "; " if not loop.last else "" }}
    {%- endfor %}; tube without elements {{ "%.2g"|format(mass_no_elements) }}, without joints
    {{ "%.2g"|format(mass_no_joints) }} (mass)
spin-budget-margin:
  topic: Budget and the 22 % margin
  source_says: >-
    precession must be less than {{ printed["budget-deg-week"] }} deg per week (1 deg, 20 %
    allowed for other sources); {{ printed["weekly-precession"] }} deg meets it with a
    {{ printed["margin-pct"] }} % margin
  finding: >-
    The printed budget is 1/1.2 (the other sources add 20 % to this share), not 1 x 0.8; the
    printed margin is measured against the 1-degree requirement (1/weekly - 1); against the
    budget itself the margin is a few per cent, and the 0.80 reading of the same sentence moves
    the choice up (evidence).
  evidence: >-
    budget ({{ budget_rule }}) = {{ "%.4g"|format(budget) }} deg/week; weekly at the chosen rate
    {{ "%.4g"|format(weekly) }} deg; margin against the requirement
    {{ "%.3g"|format(margin_requirement_pct) }} %, against the budget
    {{ "%.3g"|format(margin_budget_pct) }} %; with budget {{ "%g"|format(requirement_deg) }} x
    (1 - {{ "%g"|format(allowance) }}) = {{ "%.3g"|format(budget_subtract) }} the least rate is
    {{ "%.3g"|format(subtract_rate) if subtract_rate is not none else "--" }} rev/hr
spin-appendix-b-nonmonotone:
  topic: Appendix B precession is not monotone in spin rate
  source_says: precession falls with spin rate (Figure 3-1)
  finding: >-
    The published column rises where a smooth fall is expected, a sign of numerical noise in
    the unpublished program (for example the aliasing of brief shadows by a fixed step).
  evidence: >-
    published 24-h precession rises at {{ rises|map(attribute="to_key")|join(", ") }} rev/hr:
    {% for rise in rises -%}
    {{ rise.from_key }} -> {{ rise.to_key }}: {{ "%g"|format(rise.from_deg) }} ->
    {{ "%g"|format(rise.to_deg) }} deg{{ "; " if not loop.last else "" }}
    {%- endfor %}
