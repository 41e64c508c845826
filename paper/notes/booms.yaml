# Notes of the booms stage's scored rows (results/booms/reproduced.csv): for each published
# id, which computation gave its value, as Jinja2 templates filled from the facts of
# workflow/studies/booms.py. Ids without a note are computed as the row's quantity says.
booms_omega_sq: Eq A9 at the design altitude
booms_B: standard gravity for weight to mass
booms_lin_sp: &note_constants >-
  A, B, C rounded to {{ note_constant_digits }} digits as the note prints them
booms_lin_gg: *note_constants
booms_lin_th: *note_constants
booms_lin_total: >-
  magnitude of the sum of Eq A8, A, B, C rounded to {{ note_constant_digits }} digits as the
  note prints them (the printed total drops the minus sign)
booms_lin_ratio: linear / elastica, boom 1, case {{ example_case }}
booms_a_tip: boom 1 normal tip deflection, elastica
