# Notes of the pointing chapter's scored rows (results/pointing/reproduced.csv) whose words are
# templates so far: for each published id, which computation gave its value, as Jinja2
# templates filled from the facts of workflow/studies/pointing.py.
appA_ratio_05: &supports supports to the focus, {{ feed_support_shape }}
appA_ratio_10: *supports
appA_ratio_20: *supports
s35_feed_05: &feed_model >-
  {{ feed_table_shape }}, mass per unit {{ feed_table_distribution }} area
s35_feed_10: *feed_model
s35_feed_20: *feed_model
s51_feed_05: *feed_model
s51_feed_10: *feed_model
s51_feed_20: *feed_model
eq53_ci: &example_model >-
  {{ reflector_shape }}, per unit {{ reflector_mass_distribution }} area
s53_ci: *example_model
