# Notes of the scored rows of the pointing stage's stability appendices (results/pointing/
# stability_reproduced.csv): for each published id, which computation gave its value, as Jinja2
# templates filled from the facts of workflow/studies/pointing_stability.py.
s51_mathieu_band1_low: &floquet Floquet multipliers
s51_mathieu_band1_high: *floquet
s51_mathieu_band2_low: *floquet
s51_mathieu_band2_high: *floquet
# (a column the configured l/l_a do not reach is not scored: its note stays empty)
appE_p1_01: >-
  {% if "01" in first_ratio_by_tag %}Eq E-11 as printed,
  l/l_a = {{ "%g"|format(first_ratio_by_tag["01"]) }}{% endif %}
appE_p1_05: >-
  {% if "05" in first_ratio_by_tag %}Eq E-11 as printed,
  l/l_a = {{ "%g"|format(first_ratio_by_tag["05"]) }}{% endif %}
appE_p2_01: &printed_formula Eq E-11 as printed
appE_p2_05: *printed_formula
appE_ad1_a3_l01: &exact_roots Eq E-18, exact Eq E-6 roots
appE_ad2_a3_l01: *exact_roots
appE_ad1_a3_l10: *exact_roots
appE_ad2_a3_l10: *exact_roots
appE_ad1_a10_l01: *exact_roots
appE_ad2_a10_l01: *exact_roots
appE_ad1_a10_l10: *exact_roots
appE_ad2_a10_l10: *exact_roots
appE_ad1_a10_l50: *exact_roots
appE_ad2_a10_l50: *exact_roots
s54_amp_2omega: >-
  alpha {{ "%g"|format(config.figure_e4_alpha_1) }},
  l/l_a {{ "%g"|format(shortest_harness_ratio) }}
