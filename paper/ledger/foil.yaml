# Ledger entries of the foil stage (seed 003 ch. 3): for each ledger id, its topic, what the
# source says, what we found and the evidence, as Jinja2 templates filled from the facts that
# workflow/studies/foil_findings.py computes for the entry (`settings` holds the config block,
# `standard_gravity` g0 in m/s^2). Plain text: the ledger is escaped for LaTeX. An entry is
# written only when the study records it; `foil-b3-row` is the template of each garbled Table
# B-3 row (`foil-b3-row<case>`).
foil-gravity:
  topic: acceleration used to turn dead weights into newtons (Tables A-2, A-7, A-9, B-2, B-6)
  source_says: loads are given in grams and converted to newtons without stating g
  finding: >-
    a single g reproduces the printed load columns; it is not standard gravity; the run uses
    g = {{ "%.6g"|format(settings.gravity_m_per_s2) }} m/s^2
  evidence: >-
    of {{ scan.rows }} printed load values, {{ scan.covered }} admit one common g, in
    [{{ "%.6f"|format(scan.low) }}, {{ "%.6f"|format(scan.high) }}] m/s^2; standard gravity
    {{ "%.5f"|format(standard_gravity) }} m/s^2 reproduces {{ scan.standard_rows }}, the
    configured g {{ scan.configured_rows }}
foil-a2-contraction:
  topic: >-
    Table A-2 relative contraction, load cases
    {{ settings.a2_contraction_over_reference_cases|join(", ") }}
  source_says: relative contraction = (loaded - relieved extension) / loaded extension
  finding: >-
    for these rows the source divided by the reference length of the folded section instead of
    the loaded extension; the rows are reproduced that way, and the printed values understate
    the defined contraction by the amounts below
  evidence: >-
    {% for c in cases %}{{ c.id }}: printed {{ c.printed }}, over the reference length
    {{ "%.4g"|format(c.over_reference) }}, over the loaded extension
    {{ "%.4g"|format(c.definition) }}
    ({{ "%.2f"|format(c.understated_pct) }} %){% if not loop.last %}; {% endif %}{% endfor %}.
    Of the other {{ others }} cases, {{ follow_definition }} agree with the definition and
    {{ follow_reference }} with the reference-length division
foil-a2-effective-load:
  topic: Table A-2 effective load
  source_says: effective load = load / strip width
  finding: >-
    the column is written to {{ settings.a2_effective_load_significant_figures }} significant
    figures; {{ by_rounding|length }} rows agree only that way (a zero appended to align the
    decimals), and {{ slips }} printed values do not follow the column's rounding
    ({{ slips_following_other_rounding }} of them follow a rounding the column uses nowhere
    else): arithmetic or rounding slips in the source of at most
    {{ "%g"|format(settings.slip_last_digit_units_1) }} units of the last printed digit
  evidence: >-
    {%- macro procedure(p) -%}
    {{ {"configured_g": "configured g", "standard_gravity": "standard gravity", "printed_load": "printed load / width"}[p.source] }}{% if p.digits %}, {{ p.digits }} s.f.{% endif %}
    {%- endmacro -%}
    written to the column's figures:
    {% for r in by_rounding %}{{ r.id }}: printed {{ r.printed }}, written
    {{ "%.4g"|format(r.written) }}, load / width {{ "%.5g"|format(r.exact) }}
    ({{ "%.2f"|format(r.printed_over_exact_pct) }} % printed over exact){% if not loop.last %}; {% endif %}{% endfor %}.
    Search (configured g, standard gravity, the printed load column; unrounded and at
    {{ search_figures|join(", ") }} significant figures):
    {% for s in search %}{{ s.id }}: printed {{ s.printed }}, {{ s.hits|length }} of
    {{ s.procedures }} procedures agree{% if s.hits %} ({% for h in s.hits %}{{ procedure(h) }}{% if not loop.last %}, {% endif %}{% endfor %}){% endif %},
    closest {{ procedure(s.best) }} = {{ "%.4g"|format(s.best_value) }}
    ({{ "%.2f"|format(s.best_units_off) }} last-digit units off){% if not loop.last %}; {% endif %}{% endfor %}
foil-a7-case5-load:
  topic: Table A-7 effective load, load case 5
  source_says: '{{ printed["a7-05-eff"] }} N/m for load case 5'
  finding: >-
    an OCR artefact, not a source slip: the printed value repeats case 4 (the OCR repeats a
    value of the extension column on the same lines), and the recorded load gives a value that
    continues the monotone column, whose other rows all follow weight x g / width
  evidence: >-
    {% for p in pairs %}{{ p.id }}: printed {{ p.printed }}, ours {{ "%.5g"|format(p.ours) }}{% if not loop.last %}; {% endif %}{% endfor %};
    printed cases 4, 5, 6: {{ printed["a7-04-eff"] }}, {{ printed["a7-05-eff"] }},
    {{ printed["a7-06-eff"] }}; ours {{ "%.4g"|format(ours["a7-04-eff"]) }},
    {{ "%.4g"|format(ours["a7-05-eff"]) }}, {{ "%.4g"|format(ours["a7-06-eff"]) }}; the other
    A-7 effective loads agree in {{ others_agree }} of {{ others }}
foil-a7-heights:
  topic: Table A-7 average fold height
  source_says: average of the five folds of Table A-3
  finding: >-
    an OCR artefact of Table A-7's column, not a source slip: printed values that are the mean
    of no load case where they stand (nor under any alignment of the per-fold columns); the
    column breaks its monotone decrease there, and a printed value that is the rounded mean of
    a neighbouring case shows it shifted by a row; the five-fold means are those of the
    transcribed folds
  evidence: >-
    {% for p in pairs %}{{ p.id }}: printed {{ p.printed }}, ours {{ "%.5g"|format(p.ours) }}{% if not loop.last %}; {% endif %}{% endfor %};
    the printed value is the rounded five-fold mean of:
    {% for s in shifted %}{{ s.id }} -> {% for c in s.cases %}case {{ c }}{% if not loop.last %}, {% endif %}{% else %}no case{% endfor %}{% if not loop.last %}; {% endif %}{% endfor %}
    {%- if ocr %}; alignments of the OCR's per-fold columns that give the printed value:
    {% for o in ocr %}{{ o.id }} {{ o.agreeing_anywhere }} of {{ o.alignments }}{% if not loop.last %}, {% endif %}{% endfor %}{% endif %}
foil-a7-angles:
  topic: Table A-7 average fold angle
  source_says: average of the five folds of Table A-4 (estimated accuracy +-5 deg)
  finding: >-
    {{ cited }} printed means differ from the mean of the printed folds by
    {{ "%g"|format(gap_min) }}-{{ "%g"|format(gap_max) }} deg, inside the stated reading
    accuracy; no single statistic of the five folds reproduces the whole column
  evidence: >-
    {% set names = {"mean": "mean", "median": "median", "midrange": "midrange", "trimmed_mean": "mean without the highest and lowest"} -%}
    {% for p in pairs %}{{ p.id }}: printed {{ p.printed }}, ours {{ "%.5g"|format(p.ours) }}{% if not loop.last %}; {% endif %}{% endfor %}.
    Of the {{ full }} cases with five readings:
    {% for s in statistics %}{{ names[s.statistic] }} reproduces {{ s.count }}{% if s.cited %} (of these rows {{ s.cited|join(", ") }}){% endif %}{% if not loop.last %}; {% endif %}{% endfor %};
    rows no statistic reproduces: {{ unreached|join(", ") or "none" }}
    {%- if ocr %}; alignments of the OCR's per-fold columns that give the printed value:
    {% for o in ocr %}{{ o.id }} {{ o.agreeing_anywhere }} of {{ o.alignments }}{% if not loop.last %}, {% endif %}{% endfor %}{% endif %}
foil-a-ocr-alignment:
  topic: Tables A-3 and A-4 per-fold readings, later load cases
  source_says: five columns of readings, one value per load case
  finding: >-
    the OCR gives some columns more values than load cases. Every way of dropping repeats
    inside runs of equal readings was tried; where the alignments that reproduce the most other
    A-7 rows all agree with a row it is reproduced, otherwise the OCR leaves the mean
    undetermined (the columns of folds #29 and #3 hold long runs that no printed value breaks)
  evidence: >-
    {% for s in searched %}{{ s.id }}: {{ s.alignments }} alignments, {{ s.survivors }}
    reproduce {{ s.others_reproduced }} of the other {{ s.others }} rows; their means
    {% for m in s.means %}{{ "%.4g"|format(m) }}{% if not loop.last %}, {% endif %}{% endfor %}
    against printed {{ s.printed }} ({{ s.agreeing }} of {{ s.survivors }} agree){% if not loop.last %}; {% endif %}{% endfor %}
foil-b2-grams:
  topic: Table B-2 loads against Table B-1
  source_says: B-2 lists the loads of B-1
  finding: >-
    B-2 lists other grams than B-1 for some cases, and no rounding of the recorded loads gives
    its column: a transcription slip in the source. Its newtons (and Table B-3) follow its own
    grams, which the run uses to reproduce them; the recorded B-1 loads differ by the amounts
    below
  evidence: >-
    {% for p in pairs %}{{ p.id }}: printed {{ p.printed }}, ours {{ "%.5g"|format(p.ours) }}{% if not loop.last %}; {% endif %}{% endfor %}.
    Roundings of the B-1 loads tried ({{ roundings }}): best
    {% if best_rounding.rule == "step" %}nearest {{ "%g"|format(best_rounding.amount) }} g{% else %}{{ best_rounding.amount }} significant figures{% endif %}
    reproduces {{ best_rounding_hits }} of {{ gram_rows }} B-2 gram values. Newtons from B-2's
    grams against B-1's:
    {% for n in newtons %}{{ n.id }}: printed {{ n.printed }}, B-2 grams {{ "%.5g"|format(n.b2) }},
    B-1 grams {{ "%.5g"|format(n.b1) }} ({{ "%+.2f"|format(n.pct) }} %){% if not loop.last %}; {% endif %}{% endfor %}
foil-b3-chain:
  topic: 'Table B-3 effective load N = T/R: which load the source divided'
  source_says: N = T/R with T half the applied 2T of Table B-2
  finding: >-
    the column follows T from Table B-2's own grams, which the run uses; no single chain
    reproduces every case: the cases listed open follow B-2's rounded newtons instead
  evidence: >-
    {% set names = {"b1_grams": "B-1 grams", "b2_grams": "B-2 grams", "b2_printed_newtons": "B-2 printed newtons"} -%}
    {%- macro report(r) -%}
    {{ r.id }} printed {{ r.printed }}: {% for c in r.chains %}{{ names[c.chain] }} {{ "%.4f"|format(c.value) }}{% if not loop.last %}, {% endif %}{% endfor %}
    {%- endmacro -%}
    cases reproduced by each chain (of {{ scored }}):
    {% for c in chain_hits %}{{ names[c.chain] }} {{ c.count }}{% if not loop.last %}; {% endif %}{% endfor %}.
    Open: {% for r in open %}{{ report(r) }}{% if not loop.last %}; {% endif %}{% else %}none{% endfor %}.
    Reproduced through B-2's grams only:
    {% for r in by_b2_grams %}{{ report(r) }}{% if not loop.last %}; {% endif %}{% else %}none{% endfor %}
foil-b3-row:
  topic: Table B-3 effective load, load case {{ case }}
  source_says: '{{ printed[id] }} N/m'
  finding: >-
    an OCR garble of the first digit: T/R of the chain gives the value below, and Table B-6,
    which interpolates across this case, is reproduced with that value and not with the OCR's
  evidence: >-
    {% for p in pairs %}{{ p.id }}: printed {{ p.printed }}, ours {{ "%.5g"|format(p.ours) }}{% if not loop.last %}; {% endif %}{% endfor %}
    (written {{ written }}); Table B-6 rows interpolated across this case:
    {% for a in across %}{{ a.id }} printed {{ a.printed }}: interpolated with the chain's value
    {{ "%.4g"|format(a.chain) }}, with the OCR's {{ "%.4g"|format(a.ocr) }}{% if not loop.last %}; {% endif %}{% endfor %}
foil-b3-radius:
  topic: Table B-3 original catenary radius
  source_says: >-
    {{ printed["b3-orig-radius"] }} in for catenaries that cut about
    {{ "%g"|format(fraction_pct) }} % of the square
  finding: >-
    circular arcs cutting exactly the configured fraction have a larger radius; no segment rule
    tried gives {{ printed["b3-orig-radius"] }} in, which cuts a little more
  evidence: >-
    {% for p in pairs %}{{ p.id }}: printed {{ p.printed }}, ours {{ "%.5g"|format(p.ours) }}{% if not loop.last %}; {% endif %}{% endfor %};
    radius by segment rule:
    {% for r in radii %}{{ r.rule }} {{ "%.4g"|format(r.radius_in) }} in{% if not loop.last %}, {% endif %}{% endfor %}
    (closest {{ closest }}); the printed radius removes
    {% for r in removed %}{{ "%.3f"|format(r.pct) }} % ({{ r.rule }}){% if not loop.last %}, {% endif %}{% endfor %}
    of the square (configured {{ "%g"|format(fraction_pct) }} %)
foil-b4-row5:
  topic: Table B-6 average length against Table B-4
  source_says: average of the four centre-to-corner lengths of B-4
  finding: >-
    the B-4 readings of this case (the OCR prints them as transcribed) sum to more than B-6's
    average implies, and no statistic of the four gives it: the source averaged them with a
    slip. Several single slips reproduce both the inch and the metre value
    ({{ classes|join(", ") }}), and every one gives the printed digits: the printed average is
    accounted for, but which slip the source made cannot be told (an average printed elsewhere
    with the same digits is a rival the readings cannot rule out). The run keeps B-4 as
    printed; its average lies as far from the slipped one as the slips account for
  evidence: >-
    {%- macro average(label) -%}
    {%- set kind, case = label.split(":") -%}
    {%- if kind == "b2-case" -%}Table B-2 case {{ case }} average
    {%- elif kind == "b2-original" -%}Table B-2 original length
    {%- elif kind == "b2-rolled-flat" -%}Table B-2 rolled-flat average
    {%- else -%}Table B-6 case {{ case }} average{%- endif -%}
    {%- endmacro -%}
    {%- macro slip(s) -%}
    {%- if s.form == "twice" -%}L{{ s.reading }} {{ s.reading_text }} counted twice (five values averaged): {{ "{:f}".format(s.mean) }}
    {%- elif s.form == "copied" -%}{{ average(s.used) }} copied: {{ "{:f}".format(s.mean) }}
    {%- else -%}{{ s.kind }}, L{{ s.reading }} {{ s.reading_text }} read {{ s.used }}: {{ "{:f}".format(s.mean) }}{%- endif -%}
    {%- endmacro -%}
    {% for p in pairs %}{{ p.id }}: printed {{ p.printed }}, ours {{ "%.5g"|format(p.ours) }}{% if not loop.last %}; {% endif %}{% endfor %};
    {% for s in length_search %}{{ s.id }}: {{ s.hits }} of {{ s.statistics }} statistics agree;
    the four readings sum {{ "%.3f"|format(s.excess_in) }} in more than {{ s.readings }} times
    the printed mean{% if not loop.last %}; {% endif %}{% endfor %}.
    {% for f in searches %}case {{ f.case }}: {{ f.searched }} single slips searched (each
    digit of each reading misread as each other digit, adjacent digits transposed, a digit left
    out, a reading left out or counted twice, a reading of the neighbouring row or of another
    column, the sum divided by {{ f.readings - 1 }} or {{ f.readings + 1 }}, an average printed
    elsewhere copied); {{ f.inch }} print the inch average as {{ f.printed_in }}, and
    {{ f.both|length }} of these the metre average as {{ f.printed_m }} when the inch average
    written to its printed digits is converted:
    {% for s in f.both %}{{ slip(s) }}{% if not loop.last %}; {% endif %}{% endfor %}
    {%- if f.not_exact %}. Converting the exact mean instead rules out
    {% for s in f.not_exact %}{{ slip(s) }}{% if not loop.last %}; {% endif %}{% endfor %}{% endif %}
    {%- if f.of_readings %}. Slips of the averaging left: {{ f.of_readings }} in
    {{ f.classes|length }} classes ({{ f.classes|join(", ") }}), averages
    {{ "{:f}".format(f.low) }} to {{ "{:f}".format(f.high) }} in, all printing as the source's;
    the prediction takes the average {{ "{:f}".format(f.value) }} in that {{ f.value_count }}
    of them give{% else %}. No slip of the averaging is left{% endif %}
    {%- if f.copies %}; besides,
    {% for c in f.copies %}{{ average(c) }}{% if not loop.last %}, {% endif %}{% endfor %}
    prints the same digits{% endif %}{% if not loop.last %}. {% endif %}{% endfor %}. B-6's
    other metre averages are converted from
    {% for c in conversions %}the {{ c.conversion }} (cases {{ c.cases|join(", ") }}){% if not loop.last %}; {% endif %}{% endfor %}
foil-b6-chain:
  topic: Table B-6 area deployment and effective load 'based on load'
  source_says: percent area deployment and effective load based on load
  finding: >-
    the source interpolates linearly, in Table B-2's loads, the columns that Table B-3 prints
    (its own rounded values and slips included); the run reproduces it that way. Interpolated
    in the exact recomputation from the recorded B-1 loads the values differ by the amounts
    below
  evidence: >-
    {% for r in rows %}{{ r.id }}: printed {{ r.printed }}, source procedure
    {{ "%.4g"|format(r.source) }}, exact {{ "%.4g"|format(r.exact) }}{% if not loop.last %}; {% endif %}{% endfor %}
foil-b-slips:
  topic: last-digit slips in Tables B-2 and B-3
  source_says: values computed from the recorded data
  finding: >-
    isolated rows disagree in the last printed digit with every consistent constant and every
    procedure tried (arithmetic or rounding slips in the source)
  evidence: >-
    {% set chain_names = {"b1_grams": "B-1 grams", "b2_grams": "B-2 grams", "b2_printed_newtons": "B-2 printed newtons"} -%}
    {% set area_names = {"flat": "flat area (square less the cuts)", "rolled_flat": "rolled-flat area", "square": "full square"} -%}
    {% for p in pairs %}{{ p.id }}: printed {{ p.printed }}, ours {{ "%.5g"|format(p.ours) }}{% if not loop.last %}; {% endif %}{% endfor %};
    units of the last printed digit:
    {% for u in units %}{{ u.id }} {{ "%.2f"|format(u.units) }}{% if not loop.last %}, {% endif %}{% endfor %}.
    Tried: {% for t in tried %}{% if t.form == "newtons" %}{{ t.id }}: g admitted by this row
    alone [{{ "%.5f"|format(t.low) }}, {{ "%.5f"|format(t.high) }}] m/s^2, outside the common
    [{{ "%.5f"|format(scan.low) }}, {{ "%.5f"|format(scan.high) }}]{% elif t.form == "area" %}{{ t.id }}:
    printed area over
    {% for a in t.areas %}{{ area_names[a.area] }} {{ "%.4g"|format(a.pct) }}{% if not loop.last %}, {% endif %}{% endfor %}{% else %}{{ t.id }}
    printed {{ t.printed }}: {% for c in t.chains %}{{ chain_names[c.chain] }} {{ "%.4f"|format(c.value) }}{% if not loop.last %}, {% endif %}{% endfor %}{% endif %}{% if not loop.last %}; {% endif %}{% endfor %}
foil-eq8-factor:
  topic: 'Eqs 8-10: rms fold displacement'
  source_says: >-
    dw = -sqrt(2EI/(N l)) d(sin theta)/sqrt(1 - sin theta), leading to Eq 9 and Eq 10
  finding: >-
    differentiating Eq 6 gives half that dw; Eqs 8-10 double the mean square, so Eq 10
    overstates the rms displacement by sqrt(2). The closed form of Eq 10 itself integrates Eq 9
    correctly
  evidence: >-
    at EI/(b^2 N l) = {{ "%g"|format(tau_check) }}, theta0 =
    {{ "%g"|format(settings.figure5_theta0_deg) }} deg: Eq 10 {{ "%.6g"|format(eq10) }}, Eq 9
    by quadrature {{ "%.6g"|format(eq9) }}, Eqs 1-3 integrated as an ODE
    {{ "%.6g"|format(direct) }} (ratio {{ "%.6f"|format(ratio) }}); the ODE tail's fold height
    {{ "%.8f"|format(tail_ode_height) }} lambda against Eq 6
    {{ "%.8f"|format(tail_exact_height) }} lambda
foil-eq13-yield:
  topic: 'Eq 13: fold angle of a plastic hinge'
  source_says: >-
    theta0 = asin(1 - 3 sigma_y^2 t / (8 N E)); the model is not useful for work-hardening
    aluminium; no yield stress is given
  finding: >-
    with the assumed sigma_y = {{ "%g"|format(yield_mpa) }} MPa Eq 13 opens the folds far too
    early; the angles measured in the third test imply a hinge yield stress that rises with the
    tension (work hardening)
  evidence: >-
    Eq 13 gives 60 deg at N = {{ "%.3g"|format(hinge_60_load) }} N/m (moment balance of Eqs 6
    and 11 solved numerically: {{ "%.6f"|format(hinge_60_balance_deg) }} deg); Table A-8 first
    reaches {{ "%g"|format(settings.figure5_theta0_deg) }} deg at
    {{ "%.3g"|format(third_reaches_60_load) }} N/m; implied sigma_y from Table A-8
    {{ "%.0f"|format(implied_min_mpa) }}-{{ "%.0f"|format(implied_max_mpa) }} MPa, median
    {{ "%.0f"|format(implied_median_mpa) }} MPa
