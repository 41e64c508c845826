# Notes of the pointing chapter's scored rows (results/pointing/reproduced.csv) whose words are
# templates so far: for each published id, which computation gave its value, as Jinja2
# templates filled from the facts of workflow/studies/pointing.py.
appA_ratio_05: &supports supports to the focus, {{ feed_support_shape }}
appA_ratio_10: *supports
appA_ratio_20: *supports
