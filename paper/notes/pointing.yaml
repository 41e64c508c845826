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
eq53_omega2: the Sec. 5.1 table's formula at {{ "%g"|format(example_altitude_km) }} km
eq53_pitch: stated C_m and Omega^2, C_i from the mass model
eq59_kp: "k_s({{ \"%g\"|format(sun_angle_deg) }} deg): sin 2gamma turns at 2 Omega"
eq59_ps: Sec. 3.3's design p_s
eq60_pitch: stated Omega^2
eq68_example: stated C_m, table P_d and Omega^2
eq69_length: Eq 69 with the printed (m' z_a m_a/m_r)_min
s31_penumbra_time: Sun's angular diameter / Omega
s33_penumbra_length: circular speed x crossing time
s33_ps: 2 S / c, perfect reflection at 1 au
s51_omega2_0: &omega_formula >-
  G R^2/(R + h)^3, G = {{ "%g"|format(omega_table_gravity) }},
  R = {{ "%.1f"|format(omega_table_radius_km) }} km
s51_omega2_500: *omega_formula
s51_omega2_1000: *omega_formula
s51_omega2_2000: *omega_formula
s51_omega2_5000: *omega_formula
s51_omega2_10000: *omega_formula
s51_omega2_20000: *omega_formula
s51_omega2_geo: (2 pi / sidereal day)^2
s32_pd_300: &standard_atmosphere 1976 Standard Atmosphere, circular speed
s32_pd_400: *standard_atmosphere
s32_pd_500: *standard_atmosphere
s32_pd_600: *standard_atmosphere
s32_pd_700: *standard_atmosphere
s32_pd_800: *standard_atmosphere
s32_pd_900: *standard_atmosphere
s32_pd_1000: *standard_atmosphere
s32_ps_crossover: log-linear in the Sec. 3.2 table
appB_cm_05: &series_05 Eq B-8{% if "05" in series_tags %}, series cut after {{ series_terms }} term(s){% endif %}
s32_cm_05: *series_05
appB_cm_10: &series_10 Eq B-8{% if "10" in series_tags %}, series cut after {{ series_terms }} term(s){% endif %}
s32_cm_10: *series_10
appB_cm_20: &series_20 Eq B-8{% if "20" in series_tags %}, series cut after {{ series_terms }} term(s){% endif %}
s32_cm_20: *series_20
appB_cd_05: &cd_of_printed Eq B-10 with App. B's printed C_m
appB_cd_10: *cd_of_printed
appB_cd_20: *cd_of_printed
s33_ks_05: &eq7 Eq 7
s33_ks_10: *eq7
s33_ks_20: *eq7
s32_md_05_100: &moment_05 Eq 2, {{ "App. B's printed C_m" if "05" in printed_cm_tags else "Eq B-8's C_m" }}
s32_md_05_300: *moment_05
s32_md_05_1000: *moment_05
s32_md_10_100: &moment_10 Eq 2, {{ "App. B's printed C_m" if "10" in printed_cm_tags else "Eq B-8's C_m" }}
s32_md_10_300: *moment_10
s32_md_10_1000: *moment_10
s32_md_20_100: &moment_20 Eq 2, {{ "App. B's printed C_m" if "20" in printed_cm_tags else "Eq B-8's C_m" }}
s32_md_20_300: *moment_20
s32_md_20_1000: *moment_20
s45_solar_over_drag_km: k_s p_s = C_m P_d
s54_harmonic_over_steady_km: Eq 59 = Eq 52
