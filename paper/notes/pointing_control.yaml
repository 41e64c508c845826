# Notes of the scored rows of the pointing stage's Chapter 4 (results/pointing/
# control_reproduced.csv): for each published id, which computation gave its value, as Jinja2
# templates filled from the facts of workflow/studies/pointing_control.py. Ids without a note
# are computed as the row's quantity says.
eq10_coefficient: half of k_s, f/D = {{ "%g"|format(config.control_focal_ratio_1) }}
eq12_coefficient: 4 x the printed Eq 10 coefficient
eq12_example: printed Eq 12 coefficient and t_m
eq15_cd: Eq B-10 with App. B's printed C_m
eq15_example_pd: with the stated C_d
eq15_example_altitude: linear in the Sec. 3.2 table
eq15_tenfold_altitude: linear interpolation
eq19_gravity: G of Eqs 12 and 15
eq22_coefficient: Eq 10 (average moment)
eq31_coefficient: printed Eq 22 and 23 coefficients
eq32_yaw: printed Eq 31 coefficient and t_m, decimal arithmetic
eq33_cm: Eq B-8
eq35_coefficient: with the stated C_m
eq36_area_ratio: stated C_m
s46_field: dipole at latitude {{ "%g"|format(config.magnetic_latitude_deg) }} deg
