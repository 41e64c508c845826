# Text macros of the members stage (\Members<Name> in results/members/macros.tex): for each
# macro name, its LaTeX text as a Jinja2 template filled from the facts of
# workflow/studies/members.py and the other load sets of presentation.members.text_facts.
AlternativeText: >-
  {% for set in other_load_sets %}{% if not loop.first %} {% endif %}Designed to the loads of
  the {{ "\\texttt{" ~ set.convention_tex ~ "}" }} convention
  (cross {{ "%.4g"|format(set.cross_load_n) }} N,
  diagonal {{ "%.4g"|format(set.diagonal_load_n) }} N), the {{ counts.cross }} cross members
  would weigh {{ "%.4g"|format(set.cross_mass_kg) }} kg each and the {{ counts.diagonal }}
  diagonal members {{ "%.4g"|format(set.diagonal_mass_kg) }} kg each,
  {{ "%.4g"|format(set.support_truss_mass_kg) }} kg in all:
  {{ "%.4g"|format(set.change_kg) }} kg
  ({{ "%.3g"|format(100 * set.change_kg / in_force_support_kg) }}\,\%)
  {{ "more" if set.change_kg > 0 else "less" }} than with the loads in force.
  {%- else %}The loads file of this run carries only the convention in force, so the cost of
  another convention is not computed here; change the loads stage's convention and rebuild to
  obtain it.{% endfor %}
