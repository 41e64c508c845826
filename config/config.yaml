# Every input of the report pipeline, one block per stage (see config/README.md).
# Key names carry the unit; the comment beside each key gives its source.

report:
  # Date stamped into the PDF (seconds since 1970-01-01 UTC) of a tree that is not a git
  # checkout; a checkout stamps its commit's date (workflow/rules/common.smk, report_epoch).
  # 1986-06-01, the month of the Freeman thesis (seed 000).
  source_date_epoch: 517968000

constants:
  # Physical constants that more than one analysis uses where the sources give none (a source's
  # own rounded value stays in its stage's block: seed 000 takes c = 3e8 m/s, sizing block).
  speed_of_light_m_per_s: 2.99792458e+8  # SI definition (exact)

sizing:
  # --- requirement and material (seed 000 = Freeman 1986) ---
  wave_frequency_hz: 1.5e+10  # seed 000 ch. 1: 15 GHz phased-array antennas
  speed_of_light_m_per_s: 3.0e+8  # seed 000 sec. 2.2, below Eq 2.5: c = 3 x 10^8 m/s
  accuracy_wavelength_fraction_1: 0.25  # seed 000 sec. 1.1: element position known to lambda/4
  youngs_modulus_pa: 1.102e+11  # seed 000 sec. 2.2: graphite-epoxy E0 = 110.2 GPa
  density_kg_per_m3: 1522.0  # seed 000 sec. 2.2: rho_s = 1522 kg/m3
  # finding (ledger sizing-specific-stiffness): Tables 2-1/2-2 use E0/rho_s rounded to 4
  # significant digits, 7.240e7 m2/s2 (printed "7.724e7" is a transposition); 0 = no rounding
  specific_stiffness_significant_digits: 4
  radius_m: 577.35  # seed 000 sec. 2.2: spin axis to stick, 1000 m / sqrt(3)
  stick_length_m: 1000.0  # seed 000 sec. 2.3.1: 2s = 1000 m
  element_mass_per_length_kg_per_m: 0.82  # seed 000 ch. 1 and ch. 2: antenna elements
  wall_thickness_m: 3.81e-4  # seed 000 sec. 2.4: t_m = 0.381 mm (0.015 in), all tubes and rods
  wall_thickness_tolerance_m: 2.5e-5  # seed 000 sec. 2.4: manufacturing tolerance 0.025 mm
  imperfection_1: 0.10  # seed 000 sec. 2.4: delta = 10 %
  # displacement error eps = k g(delta) Q0 L^4 / (E0 I0); k = 5/24 and g = delta/(1+delta) for
  # simply supported ends with a full-length step (seed 000 Eq 2.4 / A.9)
  error_coefficient_1: 0.20833333333333334  # 5/24, seed 000 Eq 2.4
  imperfection_law: step  # step: delta/(1+delta) (Eqs 2.4, A.15); linear: delta (Eq A.22)
  load_margin_1: 1.5  # seed 000 Eq 2.6: load margin on the displacement error
  buckling_safety_factor_1: 1.5  # seed 000 Eqs 2.19 and 2.25
  diagonal_angle_deg: 30.0  # seed 000 sec. 4.2: phi = 30 deg (also identified from Table 2-2)
  # m_r = element mass / stick mass: none (0), single_update (seed 000 sec. 2.4: size with
  # m_r = 0, update m_r once; reproduces the tables), fixed_point (converged; beyond the source)
  mass_ratio_mode: single_update
  # truss loads: thesis (A_s = 9 A_l, Eq 2.10; diagonal load rho_s 9 A_d, Eq 2.25; reproduces
  # Table 2-2) or consistent (actual A_s, whole-stick load on both rod types; beyond the source)
  truss_load_model: thesis
  # --- the grid of Tables 2-1 and 2-2 ---
  spin_rates_rev_per_hr: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0]  # seed 000 Tables 2-1, 2-2
  segment_lengths_m: [200.0, 250.0, 500.0]  # seed 000 Tables 2-1, 2-2
  # --- the design handed downstream (Section 4.2) ---
  design_segment_length_m: 250.0  # seed 000 sec. 4.1: 2L = 250 m, four segments
  downstream_design: tube  # seed 000 sec. 4.4.4 and ch. 5 carry the tube stick forward
  downstream_mass_includes_elements: true  # seed 000 sec. 4.4.4: m_s = 12,573 kg "with antenna elements"
  joint_mass_fraction_1: 0.15  # seed 000 App. B: 15 % of stick mass for joints (calibrates the segment study)
  # spin rate for the sizing tests (the pipeline reads results/spin/selection.json); seed 000 ch. 3: 12 rev/hr
  selected_spin_rate_rev_per_hr: 12.0
  # --- studies beyond the source ---
  segment_counts: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 14, 16, 18, 20]  # assumption: stick cut into n equal segments
  # Figure 2-2 (I0/A_s against 2L and delta): spin rate and imperfections drawn (assumption:
  # the figure's own values are not legible in the seed); m_r = 0 there, as Eq 2.6 reads
  minimum_spin_rate_rev_per_hr: 1.0  # seed 000 ch. 1: minimum spin rate 1 rev/hr (also sec. 1.2 claim)
  figure_imperfections_1: [0.01, 0.05, 0.10, 0.20]  # assumption: a spread around delta = 10 %
  figure_segment_length_range_m: [50.0, 500.0]  # assumption: spans the tables' 200-500 m
  # variant study: each input moved up and down by this relative step, to show that the tables pin it
  variant_relative_step_1: 0.01  # assumption: 1 % step for each perturbed input
  diagonal_angle_search_deg: [20.0, 45.0]  # assumption: integer angles searched to identify phi

spin:
  # --- Stage `spin`: spin-rate selection from disturbance torques (seed 000 ch. 3, App. B).
  # Material, wavelength, stick geometry and the 15 % joint allowance come from the `sizing`
  # block; this block holds what Chapter 3 and Appendix B add.
  # --- the selection ---
  precession_source: published  # published: Appendix B's 24-h precession (seed 000 App. B) | model: this stage's first-principles model
  spin_rates_rev_per_hr: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0]  # seed 000 App. B rows
  pointing_requirement_deg: 1.0  # seed 000 sec. 1.1: spin axis within one degree
  # I_zz/I_xx and I_zz/I_yy desired of a large flexible spinner (seed 000 ch. 6: "values of 2
  # or greater are desirable"); the report quotes it beside the designed structure's ratios.
  desired_inertia_ratio_1: 2.0
  other_sources_allowance_1: 0.2  # seed 000 sec. 3.1: 20 % for sources other than solar pressure and gravity gradient
  budget_rule: divide  # divide: share * (1 + 0.2) <= 1 deg (gives the printed 0.83); subtract: 1 deg * (1 - 0.2) = 0.80 (assumption, the other reading)
  attitude_adjustment_interval_days: 7.0  # seed 000 sec. 3.1: attitude adjusted once per week
  extrapolation_rule: linear  # seed 000 sec. 3.2: 24-h precession x 7 (linear); random_walk: x sqrt(7) (assumption, a study)
  # --- Appendix B inputs: the stick sizing variant that reproduces its columns (this stage's finding) ---
  appendix_b_segment_length_m: 250.0  # seed 000 sec. 4.1: 2L = 250 m (identified: reproduces App. B)
  appendix_b_error_coefficient_1: 0.050666666666666667  # seed 000 Eq. A.15: clamped beam, step imperfection, 152/125 x 1/24
  appendix_b_imperfection_law: linear  # identified: App. B uses delta, not the delta/(1+delta) of Eq. A.15 (step: delta/(1+delta))
  appendix_b_mass_ratio_mode: single_update  # seed 000 sec. 2.4: size with m_r = 0, update m_r once (none | single_update | fixed_point)
  steps_per_spin_period: 40  # seed 000 sec. 3.2: integration step = spin period / 40
  # --- the first-principles precession model (seed 000 sec. 3.1-3.2) ---
  solar_momentum_flux_pa: 4.4e-6  # seed 000 Eq. 3.1: P = 4.4e-6 kg/m/s2, radiation at 1 AU
  opacity_1: 1.0  # seed 000 sec. 3.2: C_o = 1.00
  specular_reflection_1: 0.01  # seed 000 sec. 3.2: C_s = 0.01
  diffuse_reflection_1: 0.09  # seed 000 sec. 3.2: C_d = 0.09
  closed_ends: true  # assumption: each cylinder's lit end disc is a surface (an open tube absorbs the same light inside); false: lateral surfaces only
  gravitational_constant_m3_per_kg_s2: 6.672e-11  # seed 000 Eq. 3.3
  earth_mass_kg: 5.979e+24  # seed 000 Eq. 3.3
  orbit_period_s: 86400.0  # seed 000 sec. 3.2: one revolution per standard solar day
  initial_right_ascension_deg: 0.0  # assumption: the spacecraft's right ascension at the epoch (the source does not give its longitude)
  epoch_utc: "1980-06-21T00:00:00"  # seed 000 sec. 3.2: 00:00 on 21 June 1980
  duration_hr: 24.0  # seed 000 sec. 3.2: 24-hour run
  astronomical_unit_m: 1.495978707e+11  # IAU 2012 Resolution B2
  first_cylinder_azimuth_deg: 90.0  # assumption: body azimuth of stick 1 (the spin average does not depend on it)
  shadow_window_nodes: 48  # numerical: Gauss-Legendre nodes across each shadow window (spin phase)
  shadow_circumference_nodes: 48  # numerical: Gauss-Legendre nodes around the shaded arc
  declination_table_margin_deg: 0.05  # numerical: the torque table spans the day's sun declination +- this
  integration_method: dop853  # dop853: adaptive, rtol below; rk4: fixed step = spin period / steps_per_spin_period
  integration_rtol_1: 1.0e-10  # numerical: relative tolerance of the adaptive integrator
  integration_max_evaluations: 50000  # numerical: bound on the adaptive integrator's work (the shipped rates take 389; 7e-6 rev/hr takes 9281)
  history_samples: 97  # numerical: output samples over the run (every 15 min for 24 h)
  aliasing_phases: 64  # study: spin phases at which a 40-step-per-revolution sampling of the torque starts
  precession_model_gap_factor_min_1: 100.0  # assumption: ledger spin-precession-model explains a printed precession only while it exceeds the first-principles model's by at least this factor (the entry accounts for a model orders of magnitude smaller, not for a near miss)
  # --- studies beyond the source ---
  study_budgets_deg_per_week: [0.5, 0.6, 0.7, 0.75, 0.8, 0.8333333333333334, 0.9, 1.0, 1.2]  # assumption: budgets to test
  study_uncertainties_1: [0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0]  # assumption: relative uncertainty of the precession
  study_declinations_deg: [0.5, 2.0, 5.0, 10.0, 15.0, 20.0, 23.44, 26.0, 30.0, 35.0, 40.0, 45.0]  # assumption: sun declinations for the worst-day check (the year spans +-23.44)

booms:
  # Radio Astronomy Explorer boom (seed 001, "APPLICATION", items 1-8).
  length_ft: 750.0  # seed 001 RESULTS: 750 ft selected (range 750-1000 ft)
  v_half_angle_deg: 22.5  # seed 001 RESULTS: 22.5 deg selected (range 15-30 deg)
  altitude_km: 6000.0  # seed 001 RESULTS: 6000 km selected (range 2000-10000 km)
  bending_stiffness_lbf_ft2: 10.0  # seed 001 item 3: effective stiffness EI = 10 lb-ft^2
  weight_per_length_lbf_per_ft: 0.017  # seed 001 item 2: weight 0.017 lb per foot
  tube_diameter_in: 0.5  # seed 001 item 1: tube diameter 0.5 inch
  thermal_expansion_per_degf: 1.0e-5  # seed 001 item 8: 1e-5 per deg F
  solar_pressure_lbf_per_ft2: 9.5e-8  # seed 001 App. A: p_o = 9.5e-8 lb/ft^2
  # Orbit model of the note's Eq A9 (omega^2 from the surface gravity and radius).
  earth_surface_gravity_km_per_s2: 9.8e-3  # seed 001 Eq A9: 9.8e-3 km/sec^2
  earth_radius_km: 6378.0  # seed 001 App. A: R_E = 6378 km
  # Weight to mass: standard gravity (CGPM 1901, exact); the note divides by 32.16 ft/s^2.
  standard_gravity_m_per_s2: 9.80665  # CGPM 1901 standard acceleration of gravity
  gravity_field: linear  # seed 001 Eq 20 ("linear"); "exact" keeps Eq 16 unexpanded
  # The five cases of Figure 23: sun angle alpha from +x (outward vertical) and dT_max.
  # Sun "on the x-axis" is alpha = 0 and "on the y-axis" alpha = 90 deg (App. A uses 90 deg);
  # solar_effects false drops both solar pressure and thermal bending (case a).
  cases:
    a: {solar_effects: false, sun_angle_deg: 0.0, delta_t_max_degf: 0.0}  # Fig 23a
    b: {solar_effects: true, sun_angle_deg: 90.0, delta_t_max_degf: 2.0}  # Fig 23b
    c: {solar_effects: true, sun_angle_deg: 90.0, delta_t_max_degf: 4.0}  # Fig 23c
    d: {solar_effects: true, sun_angle_deg: 0.0, delta_t_max_degf: 2.0}  # Fig 23d
    e: {solar_effects: true, sun_angle_deg: 0.0, delta_t_max_degf: 4.0}  # Fig 23e
  # Appendix A's worked linear example: boom 1 of case b (alpha = 90 deg, dT_max = 2 F).
  linear_example_case: b  # seed 001 App. A
  # The sun on the opposite side of the x-axis, to settle which side opens the upper V.
  opposite_sun_angle_deg: 180.0  # assumption: mirror of cases d/e across the y-axis
  # Solver settings (assumptions: chosen for 1e-8 collocation accuracy at small cost).
  solver:
    collocation_tolerance: 1.0e-8  # solve_bvp tol (relative residual)
    initial_nodes: 41  # starting mesh of solve_bvp
    max_nodes: 20000  # solve_bvp mesh limit
    continuation_steps: 2  # load raised from zero in this many equal steps (collocation)
    shooting_steps: 2  # the same for the shooting cross-check
    shooting_rtol: 1.0e-9  # solve_ivp (DOP853) relative tolerance for the shooting check
    chain_links: [40, 80]  # rigid-link stability model, two meshes for Richardson extrapolation
  # Parameter sweeps of the figures (ranges from seed 001 APPLICATION; points are coarse
  # by default to keep the run short; raise them for smooth curves).
  sweeps:
    points: 5  # grid points per swept parameter
    cases: [a, b, d]  # Figure 23 cases swept (sun off, sun on y, sun on x; dT_max as in the case)
    sweep_tolerance: 1.0e-5  # solve_bvp tol inside sweeps (warm-started; tips agree to 1e-3 ft)
    length_ft: [750.0, 1000.0]  # seed 001 item 4
    v_half_angle_deg: [15.0, 30.0]  # seed 001 item 5
    altitude_km: [2000.0, 10000.0]  # seed 001 item 6
    delta_t_max_degf: [0.0, 4.0]  # seed 001 Fig 23 (2 and 4 F)
    load_factor: [0.05, 4.0]  # assumption: all loads times this, for linear-vs-exact limits
    load_points: 9  # grid points of the load-factor sweep
  # Search for other equilibria of boom 1 (rigid-link model, Newton from curled shapes
  # theta0 + c s/l + b (s/l)^2); assumption: a family wide enough to reach looped shapes.
  equilibrium_search:
    links: 40  # rigid links
    curl_range_rad: [-12.0, 12.0]  # c, total extra rotation along the boom
    curl_points: 13  # values of c
    bends_rad: [-6.0, 0.0, 6.0]  # b
    distinct_ft: 1.0  # tips closer than this count as the same equilibrium
  # Round figure the note quotes for case a, used to find the altitude that would give it.
  statement_search_altitude_km: [3000.0, 6000.0]  # assumption: bracket for that search
  # assumption: "about 150 feet" is a round figure to the nearest 50 ft (the note's round
  # figures; the nearest reading of the computed deflection must lie within half this step)
  statement_round_step_ft: 50.0
  # The note's weight-to-mass conversion in Appendix A (compared with standard gravity above).
  note_gravity_ft_per_s2: 32.16  # seed 001 App. A: B = (3/2)(0.017/32.16)(omega^2)(0.707)
  # seed 001 App. A: A = 4.50e-9 lb/ft, B = 1.18e-10 lb/ft^2, C = 4.43e-4 per foot, multiplied out
  # in Eq A8 as printed (three significant digits)
  note_constant_digits: 3
  # The number of the RESULTS text's "2000-foot altitude", solved both as km and as ft.
  low_altitude_statement: 2000.0  # seed 001 RESULTS: "e.g., a 2000-foot altitude"
  # Overstatement of the elastica tip deflection at which the linear analysis stops being
  # adequate (for the load-factor limit of Appendix A's linear analysis).
  linear_error_threshold_1: 0.10  # assumption: 10 %, a usual preliminary-design margin
  # The design part's conclusion on the V antennas: a V is kept while its deflected half-angle
  # (root-to-tip chords, worst sun case of Figure 23) is at least this fraction of the design's.
  v_angle_retained_1: 0.25  # assumption: seed 001 states no criterion; a quarter of the angle

phase:
  # Phase errors and antenna performance: seed 003 (Hedgepeth & Knapp, NASA CR-165744) ch. 2.
  # Phase angles in radians; u = (2 pi a / lambda) sin(theta) is dimensionless.
  surface_rms_over_wavelength: [0.02, 0.0625]  # seed 003 ch. 2 sec. 6: lambda/50 and lambda/16 surfaces
  table_illumination_p: [0, 1, 2, 3, 4]  # seed 003 ch. 2 Table I: (1 - r^2)^p tapers
  radial_nodes: 48  # numerics: Gauss-Legendre nodes in rho for every aperture integral
  azimuth_nodes: 128  # numerics: trapezoid nodes in phi' for the cos(2 phi') errors (harmonics to order 62)
  scallop_azimuth_nodes: 512  # numerics: trapezoid nodes in phi' for the large-n (scallop) error
  harmonic_tol: 1.0e-10  # numerics: angular harmonics of exp(i delta) below this fraction are dropped
  zero_search_u_max: 30.0  # numerics: Table I zero search range in u (covers two zeros for p <= 4)
  zero_search_step: 0.05  # numerics: bracketing step of the zero search in u
  # Ways the source could have worked out Table I's half-power widths, searched against it:
  hpw_search_level_db: 3.0  # assumption: "half power" read as 3 dB below the peak
  hpw_search_table_step_u: 0.1  # assumption: a hand table of the pattern at steps of 0.1 in u
  pattern_u_max: 20.0  # seed 003 ch. 2 Appendix A: patterns computed for u = 1 ... 20
  pattern_points: 101  # numerics: points per pattern curve (Figures 2-6)
  expansion_rms_rad: [0.125, 0.25, 0.5]  # seed 003 ch. 2 Figs. 2-4: 0.125, 0.25; 0.5 added to show the breakdown
  spherical_rms_rad: [0.25, 0.5, 1.0]  # seed 003 ch. 2 Fig. 5 "several values" (assumption: these three)
  spherical_focal_ratio: [0.5, 1.0, 2.0]  # assumption: F/D values of the Eq. 37 check (seed 003 ch. 2 sec. 3.4)
  spherical_diameter_over_wavelength: 200.0  # assumption: D/lambda of the Eq. 37 check (rms 0.48 rad at F/D = 1)
  scallop_rms_rad: [0.25, 0.5, 1.0]  # seed 003 ch. 2 Fig. 6 (assumption: these three)
  scallop_order: 16  # assumption: azimuthal order n of the finite-n check of the large-n limit (Eq. 49)
  cases:  # seed 003 ch. 2 sec. 3-4: delta = c (rho^k cos(n phi') - mean) on a (1-rho^2)^p taper
    linear_uniform: {illumination_p: 0, radial_power: 1, azimuthal_order: 2}  # sec. 3.1, Eq. 26
    linear_quadratic: {illumination_p: 1, radial_power: 1, azimuthal_order: 2}  # sec. 3.2, Eq. 31
    quadratic_quadratic: {illumination_p: 1, radial_power: 2, azimuthal_order: 2}  # sec. 3.3, Eq. 35
    spherical: {illumination_p: 1, radial_power: 4, azimuthal_order: 0}  # sec. 3.4, Eq. 36
  gain_curve_rms_max_rad: 1.5  # seed 003 ch. 2 Fig. 9 abscissa (assumption: 0 to 1.5 rad)
  gain_curve_points: 25  # numerics: points on each Figure 9 curve
  sidelobe_curve_points: 8  # numerics: points on each exact Figure 10 curve
  sidelobe_window_points: 41  # numerics: scan points across the first side-lobe window
  array_elements_per_side: 10  # seed 003 ch. 2 sec. 5.3 "N >= 10" (assumption: N = 10 for Figs. 7-8)
  array_pattern_u_max: 24.0  # assumption: U = pi L sin(theta)/lambda range of Figs. 7-8 (past the N = 10 diagonal grating lobe, U = 22.2)
  checkerboard_phase_rad: [0.25, 0.5, 1.0]  # seed 003 ch. 2 Fig. 8 (assumption: these three)
  random_phase_rms_rad: 0.5  # assumption: rms of the Monte Carlo check of Eq. 64
  random_trials: 400  # numerics: Monte Carlo trials of the random-array check
  random_seed: 20261213  # numerics: fixed seed of the random-array Monte Carlo
  surface_path_factor: 2.0  # assumption: reflection at normal incidence, path = 2 x surface error (sec. 6 lambda/50, lambda/16)
  requirement_gain_loss_db: [0.5, 1.0]  # assumption: main-lobe losses for the surface-accuracy design table
  requirement_sidelobe_db: 30.0  # assumption: allowed first side-lobe increment, dB below the main lobe
  local_error_area_ratio: 1.0e-3  # seed 003 ch. 2 sec. 6: "error-area"-to-aperture-area ratio 10^-3
  ruze_c_over_d: [0.05, 0.1]  # assumption: correlation length / aperture diameter (Ruze 1966 model)
  ruze_rms_rad: [0.25, 0.785]  # assumption: about lambda/50 and lambda/16 surfaces
  ruze_grid: 64  # numerics: aperture samples per diameter in the correlated Monte Carlo
  ruze_trials: 30  # numerics: Monte Carlo trials per (rms, c/D)
  ruze_seed: 19660401  # numerics: fixed seed of the correlated Monte Carlo (Ruze, Proc. IEEE, April 1966)
  ruze_u_max: 30.0  # numerics: far-field range of the correlated Monte Carlo
  ruze_wide_angle_u: 10.0  # assumption: start of the wide-angle region compared with Ruze's scattered lobe
  ruze_points: 41  # numerics: far-field points of the correlated Monte Carlo

imperfection:
  # Relative amplitude of the EI imperfection used for the figures and the design coefficients.
  # Source: seed 000 sec. 2.4 ("A value of delta = 10% is therefore used").
  delta_1: 0.10
  # Step half-widths alpha (units of L) plotted in Figures A-2 to A-5 (seed 000 figure titles);
  # Figure A-1 shows "four values of alpha" that the text does not list: assumption, the same four.
  figure_alphas_1: [0.2, 0.4, 0.6, 1.0]
  # Half-wave counts n of the sinusoidal imperfection, Figures A-7 to A-10 (seed 000 titles).
  sine_half_waves: [1, 3, 5, 7]
  # Amplitudes at which the exact sinusoid solution is compared with the thesis's first-order
  # perturbation (Eq A.18). Assumption: a range around the thesis's delta = 0.1.
  delta_sweep_1: [0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5]
  # Numerical settings (not physical). Grid of alpha values searched for the worst step before
  # a bounded refinement; points per plotted curve.
  alpha_grid_points: 401
  profile_points: 201
  # Numerical settings (not physical): step widths of the alpha sweep (Figure A-6's curves), and
  # points of the stiffness profiles over the whole beam 0 <= x <= 2L.
  alpha_sweep_points: 41
  stiffness_profile_points: 801
  # Step half-width (units of L) at which the ledger quotes the beam-theory clamped error's local
  # maximum, read off the computed alpha sweep (Figure A-6); not a source value.
  ledger_local_peak_alpha_1: 0.5

foil:
  # Seed 003 ch. 3 (Knapp & MacGillivray): deployment of folded foil surfaces.
  # Assumption: the acceleration that turns the dead weights (g) into newtons in every derived
  # table; 9.807 reproduces the printed load columns, standard gravity 9.80665 does not (ledger).
  gravity_m_per_s2: 9.807
  foil_thickness_m: 2.54e-5 # sec. 3.1 specimen table (Reynolds Wrap broiling foil)
  # Assumption: aluminium, handbook Young's modulus; the chapter gives none.
  youngs_modulus_pa: 6.9e+10
  # Assumption: annealed (O-temper) 1xxx-series foil yield stress for Eq 13; the chapter gives none.
  yield_stress_pa: 3.5e+7
  strip_width_m: 0.10 # sec. 3.1 specimen table
  # Sec. 3.1 "Length of folded section"; the reference of every percent extension (Tables A-2, A-7, A-9).
  strip_folded_length_m: 1.00
  strip_rolled_flat_length_m: 0.9995 # Table A-2 footnote L_F (foil rolled flat after the test)
  strip_fold_count: 50 # App. A: "a series of 50 2-cm-wide folds"
  fold_spacing_m: 0.020 # sec. 3.1 "Fold spacing": the source's 2b
  reading_resolution_m: 0.0005 # Tables A-3, A-7, A-8: heights read to 0.5 mm ("<0.0005")
  figure5_theta0_deg: 60.0 # sec. 3.1: Eq 6 plotted in Figure 5 for theta0 = 60 deg
  # Assumption: the fold angles for the Figure 2 curves (the figure's values are not in the OCR).
  figure2_theta0_deg: [0.0, 30.0, 60.0, 80.0]
  figure2_tension_parameter_min: 1.0e-6 # assumption: abscissa range of Figure 2, EI/(b^2 N l)
  figure2_tension_parameter_max: 1.0e-1 # assumption
  # Numerical settings (not physical). Eq 10 is checked against Eq 9 and Eqs 1-3 at Figure 2's
  # largest tension parameter divided by this: inside the figure's range, where the three
  # differ by their factors alone. Relative gap under which the isolated-tail approximation
  # counts as close to the periodic cell.
  eq10_check_divisor_1: 10.0
  tail_close_relative_1: 0.01
  square_side_in: 18.0 # App. B: "square sheet of aluminum foil with 18.0-inch-long sides"
  square_removed_area_fraction: 0.10 # App. B: catenaries cut 10 % of the square's area
  # Assumption: the empirical law is fitted where the strip is past its initial unrolling
  # (undeployed fraction below this), the regime a reflector designer needs.
  fit_max_undeployed_fraction: 0.15
  fit_target_deployed_fractions: [0.99, 0.999] # tensions for 99 % and 99.9 % deployment
  fit_confidence: 0.95 # assumption: two-sided confidence level of the quoted intervals
  # Assumption: a last-digit slip of the source's arithmetic is at most this many units of the
  # last printed digit; a larger disagreement is not explained by the slip entries (ledger).
  slip_last_digit_units_1: 3.0
  fold_angle_accuracy_deg: 5.0 # Tables A-4, A-6: "Estimated accuracy +-5 deg" of the fold angles
  # Table A-2 writes its effective loads to three significant figures (0.187 ... 1.50 ... 151);
  # 1.130 and 1.310 are 1.13 and 1.31 with a zero appended to align the decimals.
  a2_effective_load_significant_figures: 3
  # Table A-2, load cases 19 and 20: the relative contraction printed there is the shortening
  # over the 1.000 m reference length, not over the loaded extension (the source's slip, found
  # by redoing the chain; ledger foil-a2-contraction).
  a2_contraction_over_reference_cases: [19, 20]
  # Table B-3, load case 14: the OCR's effective load 10.23 is a garble of the first digit
  # (ledger foil-b3-row14); Table B-6's interpolation uses the chain's value there.
  b3_garbled_cases: [14]

loads:
  # Thrust of one thruster: "a one-pound thruster load", taken as 4.45 N in seed 000
  # Sec. 4.3.2 and Tables C-5 to C-11 (1 lbf is 4.448 N; the thesis rounds).
  thrust_n: 4.45
  # s, half the length of an antenna stick (the level spacing): seed 000 Fig. 4-2, App. C
  # ("s = 500 m").
  half_stick_length_m: 500.0
  # R, distance of each stick from the spin axis: R = 2s/sqrt(3) (equilateral triangle of side
  # 2s), seed 000 App. C before Eq. C.8.
  circumradius_m: 577.350269189626
  # Spin rate for the Appendix C tables and for the design loads: the thrusters spin the craft
  # up from rest, so Omega = 0 (seed 000 Sec. 4.3.2, captions of Tables C-5 to C-11).
  table_spin_rate_rad_s: 0.0
  # Thrust directions (sign along x, y, z) at point 6 for Tables C-2, C-4, C-5 and C-6:
  # -x, +y, -z (seed 000 App. C before Eq. C.5).
  point6_thrust_signs: [-1, 1, -1]
  # Thrust directions at point 3 for Table C-10: -x, +y, -z as the text states (App. C,
  # Eq. C.12 and "the same Omega_z as in the previous analysis").
  point3_thrust_signs: [-1, 1, -1]
  # Thrust directions at point 3 that Tables C-8 and C-9 (nodal loads) actually use: +x, +y, -z
  # (assumption read from the tables; see ledger entry loads-point3-directions).
  point3_nodal_table_signs: [1, 1, -1]
  # Hinge points whose thrusters the thesis combined (seed 000 App. C, "Thrusters firing at
  # both point 6 and point 3").
  thesis_search_nodes: [3, 6]
  # The thruster combinations behind each row of Table C-11 as this stage reads them (sign per
  # axis at point 3 and point 6; 0 = off). Stick rows: the printed point-3 and point-6 columns
  # are swapped (ledger loads-c11-stick-columns); diagonal row: the printed thrusters, on the
  # member (illegible in the scan) that they load most, P18 (ledger loads-c11-diagonal); cross
  # row: point-3 entry illegible in the scan, -x comes closest (ledger loads-c11-cross).
  table_c11_cases:
    - {row: stick_min, member: 4, point3_signs: [-1, 1, -1], point6_signs: [0, 0, 0]}
    - {row: stick_max, member: 4, point3_signs: [1, 0, 1], point6_signs: [0, 0, 0]}
    - {row: cross_min, member: 12, point3_signs: [-1, 0, 0], point6_signs: [1, 0, 0]}
    - {row: cross_max, member: 12, point3_signs: [0, 0, 0], point6_signs: [-1, 1, 1]}
    - {row: diag_min, member: 18, point3_signs: [-1, 1, 1], point6_signs: [-1, 1, 1]}
  # Design-load convention handed to the members stage: "thesis" (factor x the Table C-11
  # worst cases, seed 000 Sec. 4.3.2) or "exact" (factor x the exact envelope over every
  # combination of thrusters at all nine hinge points).
  design_convention: thesis
  # "A factor of 3 will be used" on the Table C-11 loads: seed 000 Sec. 4.3.2.
  thesis_factor: 3.0
  # Factor on the exact envelope: assumption, 1 (no combination is left out, so no allowance
  # for missed cases is needed; the member design applies its own safety factor).
  exact_factor: 1.0
  # Thrusters that may fire together in the exact envelope, at most (27 = all three axes at
  # all nine hinge points): assumption, no operational limit is stated in seed 000.
  max_simultaneous_thrusters: 27
  # Supports of the finite-element cross-check: nodes 7 and 8 move along x only, node 9 along
  # y only (seed 000 App. C, "Verification of Loads by Finite Element Analysis"); axes 0=x,
  # 1=y, 2=z.
  fe_restraints:
    - {node: 7, axes: [1, 2]}
    - {node: 8, axes: [1, 2]}
    - {node: 9, axes: [0, 2]}
  # When a ledger entry may explain a printed value (beyond that size the row stays a mismatch):
  # a last-digit slip of a hand-computed table is at most this many units of the last printed
  # digit (assumption: "a few"), and a value from the thesis's FE listing is at most this far
  # from the exact load (assumption: the FE column's own gaps in Tables C-6 and C-10 reach
  # 0.012 N at 4.45 N thrust; the bound is an absolute force, so scale it with thrust_n).
  slip_last_digit_units_1: 3.0
  fe_listing_gap_n: 0.015
  # A misprinted coefficient of the symbolic Tables C-2, C-4 and C-8 is explained as the exact
  # one times a fraction with at most this denominator (assumption: the tables' own forms are
  # over 36 at most, seed 000 App. C).
  coefficient_misprint_denominator_max: 36
  # The geometry above must agree with the sizing stage's stick (results/sizing/stick_design.json)
  # to this relative tolerance, or the stage stops (assumption: sizing's R = 577.35 m is rounded
  # to 0.01 m; a user who changes the stick in one block must change it in the other).
  geometry_rel_tolerance_1: 1.0e-3
  # Beam sections for the rigid-jointed frame reading of the thesis's FE model (Tables C-6 and
  # C-10 come from SDRC SUPERB beam elements): the properties the thesis gives its beam elements
  # in seed 000 Table 5-2 (27-DOF model; E, density, Poisson's ratio, A, I, shear area ratio).
  fe_frame_sections:
    stick: {youngs_modulus_pa: 1.102e+11, density_kg_per_m3: 1522.0, poissons_ratio_1: 0.36, area_m2: 7.72e-3, inertia_m4: 4.019e-2, shear_area_ratio_1: 2.0}
    cross: {youngs_modulus_pa: 1.102e+11, density_kg_per_m3: 1522.0, poissons_ratio_1: 0.36, area_m2: 6.649e-5, inertia_m4: 2.959e-5, shear_area_ratio_1: 2.0}
    diagonal: {youngs_modulus_pa: 1.102e+11, density_kg_per_m3: 1522.0, poissons_ratio_1: 0.36, area_m2: 8.710e-5, inertia_m4: 5.120e-5, shear_area_ratio_1: 2.0}
  # Readings of the thesis's hand arithmetic tried against Tables C-5, C-6 (conventional column)
  # and C-9, to see whether one reproduces the entries that the exact loads miss (assumption: the
  # habits of a calculator computation): each term of a linear form rounded half up
  # ("decimals"), cut ("truncate") or kept to "significant" digits before the sum, or sqrt(3)
  # taken as a short decimal (null: exact); term_rule none with sqrt3 null is the exact value.
  hand_readings:
    - {name: exact, term_rule: none, digits: 0, sqrt3: null}
    - {name: terms to 5 decimals, term_rule: decimals, digits: 5, sqrt3: null}
    - {name: terms to 6 decimals, term_rule: decimals, digits: 6, sqrt3: null}
    - {name: terms cut to 5 decimals, term_rule: truncate, digits: 5, sqrt3: null}
    - {name: terms cut to 6 decimals, term_rule: truncate, digits: 6, sqrt3: null}
    - {name: terms to 5 significant digits, term_rule: significant, digits: 5, sqrt3: null}
    - {name: terms to 6 significant digits, term_rule: significant, digits: 6, sqrt3: null}
    - {name: sqrt(3) = 1.732, term_rule: none, digits: 0, sqrt3: 1.732}
    - {name: sqrt(3) = 1.7321, term_rule: none, digits: 0, sqrt3: 1.7321}
    - {name: sqrt(3) = 1.73205, term_rule: none, digits: 0, sqrt3: 1.73205}
  # Readings of Table C-11 tried (assumption): App. C sums single-thruster FE runs, so each
  # single-thruster member load may have been rounded half up ("decimals"), cut ("truncate") or
  # kept to "significant" digits (part_rule, part_digits) before the sum, and the sum cut
  # rather than rounded to the printed digits (total_rule truncate); thrust_n is the thrust
  # (4.45 N as the thesis takes it, or exactly 1 lbf = 4.4482216152605 N).
  c11_readings:
    - {name: exact superposition, part_rule: none, part_digits: 0, total_rule: none, thrust_n: 4.45}
    - {name: parts to 2 decimals, part_rule: decimals, part_digits: 2, total_rule: none, thrust_n: 4.45}
    - {name: parts cut to 2 decimals, part_rule: truncate, part_digits: 2, total_rule: none, thrust_n: 4.45}
    - {name: parts to 3 decimals, part_rule: decimals, part_digits: 3, total_rule: none, thrust_n: 4.45}
    - {name: parts to 3 significant digits, part_rule: significant, part_digits: 3, total_rule: none, thrust_n: 4.45}
    - {name: sum cut to the printed digits, part_rule: none, part_digits: 0, total_rule: truncate, thrust_n: 4.45}
    - {name: thrust exactly 1 lbf, part_rule: none, part_digits: 0, total_rule: none, thrust_n: 4.4482216152605}

members:
  # seed 000 sec. 4.4.2: straightness imperfection a/l, "a recommended value in civil engineering"
  imperfection_ratio_1: 0.0025
  # seed 000 sec. 4.4.2: graphite-epoxy solid rods of the truss columns (also the sticks, sec. 2.2)
  truss_youngs_modulus_pa: 1.102e+11
  # seed 000 sec. 4.4.2
  truss_density_kg_per_m3: 1522.0
  # seed 000 Eq 4.8: 15 % of column mass added for the joints
  joint_mass_fraction_1: 0.15
  # seed 000 sec. 4.4.2, Figures 4-3 and 4-4: the diagonal angles compared
  phi_grid_deg: [30.0, 45.0, 60.0]
  # assumption: exhaustive search over b = 1 .. this (the optimum must lie inside)
  bays_search_max_1: 5000
  # assumption: the thesis reports b "approximately", i.e. the optimum rounded to a multiple of 10
  bay_count_step_1: 10
  # assumption: range of phi searched for the continuous optimum over b and phi
  continuous_phi_min_deg: 2.0
  continuous_phi_max_deg: 85.0
  # seed 000 Figures 4-3 and 4-4: the b axis runs from 100 to 1500 bays
  figure_bays_min_1: 100
  figure_bays_max_1: 1500
  # assumption: points of the least-mass-against-phi curve over the continuous range (a plotting
  # resolution)
  phi_curve_points_1: 84
  # assumption: the published diagonal member's inputs, solved for one at a time to give its
  # printed mass, are searched over these ranges as factors of the stated input: a load from
  # another iteration of the loads analysis, a bow five times off, a length 20 % off
  diagonal_search_load_range_1: [0.5, 2.0]
  diagonal_search_imperfection_range_1: [0.2, 5.0]
  diagonal_search_length_range_1: [0.8, 1.2]
  # seed 000 ch. 1: the three sticks are parallel and 1 km apart (corners of a triangle)
  stick_spacing_m: 1000.0
  # seed 000 sec. 2.3.1: each antenna stick is 2s = 1000 m long
  stick_length_m: 1000.0
  # seed 000 sec. 4.1: levels whose cross members carry tension and compression (truss columns)
  tension_compression_levels_z_m: [-500.0, 0.0, 500.0]
  # seed 000 sec. 4.1: levels whose cross members are tension-only Kevlar cords
  tension_only_levels_z_m: [-250.0, 250.0]
  # assumption: the sizing stage's radius and stick length must agree with this geometry to this
  geometry_rel_tolerance_1: 1.0e-4
  # seed 000 Eq 4.10: safety factor on the spin tension of the tension-only members
  cord_safety_factor_1: 1.5
  # seed 000 sec. 4.4.4: tensile strength of Kevlar fibre "approximately 1000 MPa"
  cord_tensile_strength_pa: 1.0e+9
  # assumption: Kevlar 49 fibre density 1.44 g/cm3 (DuPont data sheet)
  cord_density_kg_per_m3: 1440.0
  # assumption: Kevlar 49 fibre tensile modulus 112 GPa (DuPont data sheet)
  cord_youngs_modulus_pa: 1.12e+11
  # assumption: cords come in 0.5 mm steps of diameter (this gives the thesis's 1 mm)
  cord_diameter_step_m: 5.0e-4
  # seed 000 App. B: spacecraft mass 3(1.15) m_s, i.e. 15 % of stick mass for the stick joints
  stick_joint_mass_fraction_1: 0.15

vibration:
  # --- Section 5.1: members by conventional analysis (Eqs 5.1-5.4) ---
  harmonics_1: 5  # seed 000 Table 5-1: five frequencies per member type
  # Table 5-1's tension-only column: seed 000 sec. 4.4.4, the 1 mm Kevlar cord has "a mass of
  # about 1 kg" (over its 1000 m); the as-designed column uses the members stage's cord instead
  thesis_cord_mass_kg: 1.0
  # --- material of the finite-element runs (seed 000 Tables 5-2 and 5-4, sec. 5.2) ---
  youngs_modulus_pa: 1.102e+11  # seed 000 Tables 5-2, 5-4: 1.102 E+11 N/m2
  density_kg_per_m3: 1522.0  # seed 000 Tables 5-2, 5-4: 1522 kg/m3
  poissons_ratio_1: 0.36  # seed 000 Tables 5-2, 5-4 and sec. 5.2: 0.360; G = E / 2(1 + nu)
  shear_area_ratio_1: 2.0  # seed 000 Tables 5-2, 5-4 and sec. 5.2: shear area ratio 2.0
  # --- sec. 5.2 test case: simply supported tube, 25 beam elements ---
  tube_test_area_m2: 0.0077  # seed 000 sec. 5.2: cross-sectional area 0.0077 m2
  # assumption: the OCR lost the test's I value; the same tube (H = 6.452 m, t = 0.381 mm) has
  # Table 5-2's I = 4.019 E-02 m4
  tube_test_inertia_m4: 4.019e-2
  tube_test_length_m: 250.0  # seed 000 sec. 5.2: length 250 m
  tube_test_elements_1: 25  # seed 000 sec. 5.2: 25 beam elements
  # seed 000 sec. 5.2 quotes the conventional fundamental to three decimals; finding (ledger
  # vibration-tube-conventional): it is Table 5-2's Eq 5.1 value for this tube, cut, not rounded
  tube_test_quoted_decimals_1: 3
  # --- the thesis's element properties (published inputs of its FE runs) ---
  table_5_2_stick_area_m2: 7.72e-3  # seed 000 Table 5-2
  table_5_2_stick_inertia_m4: 4.019e-2  # seed 000 Table 5-2
  table_5_2_cross_area_m2: 6.649e-5  # seed 000 Table 5-2
  table_5_2_cross_inertia_m4: 2.959e-5  # seed 000 Table 5-2
  table_5_2_diagonal_area_m2: 8.710e-5  # seed 000 Table 5-2
  table_5_2_diagonal_inertia_m4: 5.120e-5  # seed 000 Table 5-2
  table_5_4_stick_area_m2: 7.723e-3  # seed 000 Table 5-4
  table_5_4_stick_inertia_m4: 4.019e-2  # seed 000 Table 5-4
  table_5_4_cross_area_m2: 7.732e-5  # seed 000 Table 5-4
  table_5_4_cross_inertia_m4: 2.958e-5  # seed 000 Table 5-4
  table_5_4_diagonal_area_m2: 1.013e-4  # seed 000 Table 5-4
  table_5_4_diagonal_inertia_m4: 5.120e-5  # seed 000 Table 5-4
  # geometry of the thesis's models: seed 000 Fig. 4-2 (s = 500 m) and sec. 4.4.2 (cross
  # members 1000 m long, so R = 1000 m / sqrt(3)); the stick span of the "calculated omega_1"
  # rows is the 250 m segment (Table 5-1 note)
  thesis_half_stick_length_m: 500.0
  thesis_circumradius_m: 577.35
  thesis_stick_span_m: 250.0
  # --- the 27-DOF model (sec. 5.2.1): one element per member, 3 DOF per joint ---
  # joints: pinned (hinges: the thesis's hinge points; its member modes show pinned ends) or
  # rigid (rotations shared, then condensed); mass: consistent, consistent_no_rotary, lumped or
  # consistent_rotations_deleted; the configured mass is the mechanically consistent model the
  # design analysis uses
  model_joints: pinned
  model_mass: consistent
  # the mass of the thesis's single-element members (the 27-DOF model's, the 162-DOF model's
  # sticks): finding (ledger vibration-structural-modes), seed 000 Tables 5-3 and 5-5 follow
  # from the cubic beam's consistent mass with the rotations deleted, not condensed
  thesis_single_element_mass: consistent_rotations_deleted
  model_theory: timoshenko  # seed 000 sec. 5.2: SUPERB's beam includes shear deformation
  # --- the 162-DOF model (sec. 5.2.2) ---
  # finding (ledger vibration-162-dof): 162 DOF and the printed mode numbers need 4 elements per
  # cross and diagonal member with 3 DOF per node; the text says 12, computed for comparison
  refined_divisions_1: 4
  stated_divisions_1: 12  # seed 000 sec. 5.2.2: "12 beam elements" per member
  # the rows of Table 5-5 and its "near harmonics" column (r^2 times the fundamental of the
  # member type): the inputs of its prediction column, seed 000 Table 5-5
  table_5_5_modes_1: [7, 19, 39, 49, 67, 97, 98, 99]
  table_5_5_harmonic_factors_1: [1, 1, 4, 4, 9, 16, 25, 25]
  table_5_5_harmonic_members: [diagonal, cross, diagonal, cross, diagonal, cross, diagonal, cross]
  # how the thesis filled its prediction column (finding, ledger vibration-predicted): the rows
  # of modes 97, 98, 99 print the 27-DOF modes 7, 8, 9 of Table 5-3 (0: the harmonic rule), and
  # mode 67's entry has its decimal point one place to the right of the rule's
  table_5_5_predicted_27dof_mode_1: [0, 0, 0, 0, 0, 7, 8, 9]
  table_5_5_predicted_decimal_shift_1: [0, 0, 0, 0, 1, 0, 0, 0]
  # convergence study beyond the source: elements per cross/diagonal member (full 6-DOF
  # interior nodes); keep the grid small, each step costs more
  convergence_divisions_1: [1, 2, 4, 8]
  # mode classification (assumption): a mode is structural when the joints carry at least this
  # share of its kinetic energy; a member mode cluster (harmonic) starts at a relative jump
  structural_share_1: 0.5
  harmonic_gap_1: 0.05
  # modes computed for the refined, convergence and designed models (assumption: enough to
  # pass the member harmonics and reach the structural modes; all modes when the model is smaller)
  solved_modes_1: 200
  mode_shapes_1: 3  # seed 000 Figs 5-2 to 5-7: first three structural modes of each model
  # --- the structure as designed in this run (beyond the source) ---
  designed_divisions_1: 4  # assumption: elements per cross member, diagonal and cord
  # tension-only cord levels as fractions of s: seed 000 sec. 4.1, z = +-250 m with s = 500 m
  cord_level_fractions_1: [0.5, -0.5]
  # members within this relative distance of a structural frequency are said to crowd it
  crowding_band_1: 0.10  # assumption
  designed_modes_1: 12  # structural modes tabulated for the designed structure
  spin_member_divisions_1: 12  # assumption: elements of a single member in the spinning frame
  spin_member_modes_1: 4  # assumption: lowest modes solved of a single member (2 tabulated)

meteoroids:
  # Earth-orbit flux, seed 003 ch. 4 "Application to Earth orbit" (from NASA SP-8013):
  # Phi = coefficient * eta * m^-gamma particles per m^2 per s from one side, m in grams.
  flux_coefficient_per_m2_s: 4.26e-15
  flux_mass_exponent: 1.213            # gamma, seed 003 ch. 4
  flux_model_min_mass_g: 1.0e-6        # lower validity limit of the flux formula, seed 003 ch. 4
  shadowing_factor: 0.7                # eta, "with only slight conservatism", seed 003 ch. 4
  average_speed_m_per_s: 20000.0       # average meteoroid velocity 20 km/s, seed 003 ch. 4
  # Penetration law, Eq 10: P = k m^a rho^(1/6) V^(2/3) (P cm, m g, rho g/cc, V km/s)
  penetration_k_cgs: 0.42              # k_inf for aluminum "for want of a better value", ch. 4
  penetration_mass_exponent: 0.352     # a, Eq 10
  penetration_density_exponent: 0.16666666666666666   # 1/6, Eq 10
  penetration_velocity_exponent: 0.6666666666666666   # 2/3, Eq 10
  meteoroid_density_kg_per_m3: 500.0   # rho = 0.5 g/cc, seed 003 ch. 4
  seconds_per_year_s: 31557600.0       # assumption: Julian year (the source does not say)
  mission_life_years: 10.0             # assumption: the 10-year useful life of ch. 1 App. C
  # The worked probabilities at the end of ch. 4
  examples:
    - {diameter_m: 0.01, length_m: 1000.0, years: 10.0}
    - {diameter_m: 0.001, length_m: 1000.0, years: 1.0}
  # Figures (assumption: ranges chosen to bracket the structure's rods)
  figure_diameter_range_m: [0.0003, 0.05]
  figure_lengths_m: [100.0, 1000.0, 10000.0]
  figure_lives_years: [1.0, 10.0, 30.0]
  sensitivity_gamma_range: [1.0, 1.5]
  sensitivity_k_range_cgs: [0.2, 0.8]
  sensitivity_density_range_kg_per_m3: [250.0, 3000.0]
  # The chapter's own arithmetic, redone as printed: the significant digits at which each step
  # of the rate law is carried into the later ones (seed 003 ch. 4, "Application to earth orbit")
  source_rate_law_digits:
    rms_speed_m_s: 3                 # "U = 21.7 km/s", into Eqs 5, 13 and 16
    number_density_constant: 3       # "K = 5.97 x 10^-19", into Eq 16
    swept_area_ratio: 2              # "= 0.59", into Eq 16
    critical_mass_coefficient_g: 2   # "m*(U) = 0.0067 d^2.84", into Eq 16
    critical_mass_exponent: 3        # the 2.84 of "d^(-2.84 x 1.213)", into the exponent
  # The printed law N_f = c d^e (coefficient and exponent: published rows ch4-rate-per-second and
  # ch4-rate-exponent) is written with d "in centimeters", seed 003 ch. 4
  printed_law_diameter_unit_m: 0.01
  # Pointing error of a reflector, seed 003 ch. 1 App. C (Eqs C-1 to C-22) and ch. 1 sec. 3.4
  reflector:
    particle_density_kg_per_m3: 500.0      # "a standard assumption", App. C
    sheet_density_kg_per_m3: 2000.0        # App. C
    areal_mass_kg_per_m2: 1.0              # m', the maximum of the range, App. C
    diameter_m: 100.0                      # D, the smallest considered, App. C
    particle_speed_m_per_s: 30000.0        # "standard velocity" 30 km/s, App. C
    inertia_shape_factor: 0.15             # C_i, Eq C-6
    penetrating_flux_per_m2_s: 1.0e-7      # f_p for masses above 1e-9 kg, App. C
    control_frequency_rad_per_s: 1.0e-3    # omega_c, about the orbital frequency, App. C
    life_s: 3.15e+8                        # 10 years as Eq C-17 writes it
    particle_to_sheet_ratio: 0.3333333333333333   # d_p = t_s / 3, Eq C-1
    small_particle_factor: 2.0             # smaller particles double H, Eq C-16
    allowed_error_rad: 1.0e-5              # smallest allowable pointing error, ch. 1 Table 1
    # App. C goes on with its printed numbers: the significant digits of each carried step
    source_carried_digits:
      particle_momentum_ns: 2              # Eq C-8 divides 3.6e-5 (printed 3.64e-5 just before)
      single_impact_error_times_omega: 3   # 1.08e-10, into Eqs C-18 and C-21
      impact_rate_per_s: 3                 # .785e-3, into Eqs C-17 and C-20
      impacts_in_life: 3                   # N_p = 2.47e5, Eq C-17
      life_amplification: 4                # 2 sqrt(N_p) = 994.0, Eq C-17 (994 in Eq C-18)
      undamped_error_times_omega: 3        # 1.07e-7 / omega_c, Eq C-18
      damped_impacts: 3                    # N_p g = 1.57, Eq C-20
      damped_error_coefficient: 2          # 2.7e-7 / sqrt(g), into Eq C-22

pointing:
  # --- physical constants ---
  earth_gravitational_parameter_m3_per_s2: 3.986004418e+14  # IERS Conventions 2010, GM of the Earth
  # mean radius (IUGG); the Omega^2 table of seed 003 Sec. 5.1 is mu/(R + h)^3 with this R (h = 0: 1.541e-6)
  earth_radius_m: 6.371e+6
  sidereal_day_s: 86164.0905  # IERS: the geosynchronous orbit turns once per sidereal day
  standard_gravity_m_per_s2: 9.81  # seed 003 Eqs 12 and 15: G = 9.81 m/s2
  # 3rd CGPM (1901): standard acceleration of gravity, a reading searched for ledger pointing-eq19
  standard_gravity_exact_m_per_s2: 9.80665
  year_s: 3.1536e+7  # 365 days; seed 003 Sec. 4.1 writes 10 years = 3.15e8 s
  solar_constant_w_per_m2: 1361.0  # Kopp and Lean 2011 (total solar irradiance at 1 au)
  sun_radius_m: 6.957e+8  # IAU 2015 Resolution B3, nominal solar radius
  astronomical_unit_m: 1.495978707e+11  # IAU 2012 Resolution B2
  # centred-dipole field at the surface equator, |g10| of DGRF 1980 (29992 nT)
  dipole_surface_field_t: 2.9992e-5
  # --- environment (seed 003 = Hedgepeth et al. 1981, Chapter 1) ---
  normal_force_coefficient_1: 2.5  # seed 003 Eq 1: C_N = 2.5
  # seed 003 Sec. 3.2 table: P_d = rho V^2 C_N / 2 at normal incidence, the chapter's atmosphere
  drag_table_altitudes_km: [300.0, 400.0, 500.0, 600.0, 700.0, 800.0, 900.0, 1000.0]
  drag_table_pressures_pa: [3.0e-3, 6.0e-4, 2.0e-4, 6.0e-5, 2.0e-5, 8.0e-6, 4.0e-6, 1.5e-6]
  solar_pressure_pa: 9.0e-6  # seed 003 Eq 3: p_s = .9e-5 N/m2, perfect reflector, normal incidence
  solar_pressure_design_pa: 7.5e-6  # seed 003 Sec. 3.3: p_s reduced to .75e-5 for absorptivity
  sun_angle_deg: 45.0  # seed 003 Sec. 3.3: k_s tabulated at gamma = 45 deg (largest moment)
  focal_ratios_1: [0.5, 1.0, 2.0]  # seed 003 tables of Secs. 3.2, 3.3, 3.5, App. A, App. B
  diameters_m: [100.0, 300.0, 1000.0]  # seed 003 Sec. 3.2 moment table
  moment_table_altitude_km: 500.0  # seed 003 Sec. 3.2 moment table
  # seed 003 App. B table: the f/D whose printed C_m is the leading term(s) of Eq B-8's series
  # in theta_D (finding, ledger pointing-cm: 0.000672 at f/D = 2 is 6.4 theta^5)
  moment_series_focal_ratios_1: [2.0]
  moment_series_terms: 1  # seed 003 App. B: the leading term 6.4 theta^5 (ledger pointing-cm)
  # numerical: significant digits tried when Eq B-8's closed form is evaluated with too few
  # (the search behind ledger pointing-cm)
  moment_search_digits: [3, 4, 5, 6]
  # seed 003 Sec. 3.2 moment table: the f/D rows computed with App. B's printed C_m (the
  # f/D = 0.5 row carries Eq B-8's unrounded value; ledger pointing-moment-table)
  moment_table_printed_cm_focal_ratios_1: [1.0, 2.0]
  # assumption: the hand table's arithmetic slips that ledger pointing-moment-table accounts for
  # (besides one unit of the last digit): within 1 % of Eq 2 with a C_m of the chapter
  moment_table_relative_slip_1: 0.01
  penumbra_altitude_km: 500.0  # seed 003 Secs. 3.1 and 3.3
  # perihelion and aphelion distances of the Earth (IAU: a (1 -/+ e), e = 0.0167): the range of
  # the Sun's angular diameter searched for ledger pointing-penumbra-fraction
  sun_distance_range_m: [1.47098e+11, 1.52098e+11]
  # Figure 1: gravity gradient on a mass unbalance (mass per area times offset) at 45 deg;
  # assumption: the figure's unbalances are not legible; these span Table 1's m' range x 1 m
  unbalances_kg_per_m: [0.01, 0.1, 1.0]
  # --- Table 1 mission ranges ---
  diameter_range_m: [100.0, 1000.0]  # seed 003 Table 1
  mass_per_area_range_kg_per_m2: [0.01, 1.0]  # seed 003 Table 1
  mission_years: 10.0  # seed 003 Table 1
  # --- expelled mass (Sec. 4.1) ---
  specific_impulse_s: 200.0  # seed 003 Sec. 4.1: chemical propulsion
  average_to_maximum_moment_1: 0.5  # seed 003 Sec. 4.1: average moment = half the maximum
  control_focal_ratio_1: 1.0  # seed 003 Secs. 4.1-4.5 examples: f/D = 1
  expellant_per_area_kg_per_m2: 0.01  # seed 003 Sec. 4.1, after Eq 15
  expellant_factor_1: 10.0  # seed 003 Sec. 4.1: expellant increased tenfold
  # --- stored angular momentum (Sec. 4.2) ---
  wheel_stress_pa: 5.0e+8  # seed 003 Sec. 4.2: graphite composite sigma
  wheel_density_kg_per_m3: 1522.0  # seed 003 Sec. 4.2
  wheel_radius_m: 2.0  # seed 003 Sec. 4.2, Eq 23
  wheel_mass_fraction_1: 0.1  # seed 003 Sec. 4.2, Eq 28: wheel 10 % of the reflector mass
  favourable_diameter_m: 100.0  # seed 003 Eq 29
  favourable_mass_per_area_kg_per_m2: 1.0  # seed 003 Eq 29
  unfavourable_diameter_m: 1000.0  # seed 003 Eq 30
  unfavourable_mass_per_area_kg_per_m2: 0.01  # seed 003 Eq 30
  yaw_diameter_m: 100.0  # seed 003 Eq 32
  yaw_wheel_mass_per_area_kg_per_m2: 0.1  # seed 003 Eq 32: m'_w (printed "m' = 0.1")
  # --- control surfaces (Secs. 4.4-4.5) ---
  control_arm_over_diameter_1: 0.5  # seed 003 Secs. 4.4 and 4.5: surfaces at D/2 from the c.g.
  # --- magnetic (Sec. 4.6) ---
  magnetic_field_t: 1.0e-5  # seed 003 Sec. 4.6: typical at 6000 km
  magnetic_altitude_km: 6000.0  # seed 003 Sec. 4.6
  magnetic_latitude_deg: 90.0  # assumption: the dipole field checked where it is largest (pole)
  power_mass_kg_per_w: 0.05  # seed 003 Sec. 4.6: C
  conductor_resistivity_ohm_m: 2.83e-8  # seed 003 Sec. 4.6: commercial aluminium wire
  conductor_density_kg_per_m3: 2700.0  # seed 003 Sec. 4.6
  panel_area_per_mass_m2_per_kg: 100.0  # seed 003 Sec. 4.6: A_c/m_c
  # --- gravity gradient, rigid vehicle (Sec. 5.1) ---
  # reflector mass model (seed 003 Sec. 3.5: "uniformly distributed", supports massless):
  # assumption: paraboloid shell of uniform areal density, point feed at the focus; it gives
  # Eq 53's C_i = .2502 and I_zz/I_xx = 4.98 (see ledger pointing-feed-mass)
  reflector_shape: paraboloid
  reflector_mass_distribution: surface
  # seed 003 Secs. 3.5 and 5.1 feed table: the reflector of App. B, a sphere of radius 2f with
  # its mass uniform per unit surface area (it gives the table's 0.50 and 0.07)
  feed_table_reflector_shape: sphere
  feed_table_mass_distribution: surface
  example_feed_ratio_1: 0.5  # seed 003 Sec. 5.1 example: feed mass = 1/2 reflector mass
  # the Sec. 5.1 Omega^2 table's formula, G R^2/(R + h)^3 (ledger pointing-omega-table):
  omega_table_gravity_m_per_s2: 9.81  # seed 003 Eqs 12 and 15: G = 9.81 m/s2
  # assumption: R = 2e7/pi m (the metre's quarter meridian of 1e7 m); the table's h = 0 entry
  # (G/R) puts R at 6366 km, and this R reproduces every entry of the table
  omega_table_earth_radius_m: 6.3662e+6
  example_altitude_km: 500.0  # seed 003 Sec. 5.1 example
  # the example's own stated inputs (seed 003 Eq 53), kept so that its arithmetic is checked;
  # the consistent chain (App. B C_m, Omega^2 from mu) is computed beside them
  example_moment_coefficient_1: 0.00277  # seed 003 Eqs 33 and 53, as stated
  example_omega_squared_rad2_per_s2: 1.288e-6  # seed 003 Eq 53, as stated (finding: typo)
  example_drag_coefficient_1: 0.00138  # seed 003 Eq 15, as stated
  pointing_tolerance_rad: 0.01  # seed 003 Table 1: the largest tolerance
  harmonic_order_1: 2.0  # seed 003 Eq 57: second harmonic of the orbital frequency
  mathieu_epsilon_1: 0.2  # seed 003 Sec. 5.1: eps_1 = 0.2
  mathieu_band_brackets_1: [[0.4, 0.6], [0.95, 1.06]]  # numerical: omega_y/Omega intervals searched for the first two unstable ranges (around 1/2 and 1)
  mathieu_map_frequency_range_1: [0.2, 1.6]  # assumption: omega_y/Omega range of the stability chart
  mathieu_map_epsilon_max_1: 0.5  # assumption: largest eps_1 of the stability chart
  stability_map_range_1: [0.05, 3.0]  # assumption: I_zz/I_xx and I_yy/I_xx range of the App. D scan
  stability_map_points: 60  # numerical: grid points per axis of the App. D scan
  # --- anchor and cable (Secs. 5.2-5.3) ---
  anchor_altitude_km: 400.0  # seed 003 Sec. 5.3 example
  anchor_margin_1: 2.0  # seed 003 Sec. 5.3: value doubled for a margin of safety
  anchor_mass_per_area_kg_per_m2: 0.01  # seed 003 Sec. 5.3: m' = 0.01
  anchor_mass_ratio_1: 0.02  # seed 003 Sec. 5.3: m_a/m_r = 0.02
  inertia_coefficient_range_1: [0.1, 100.0]  # seed 003 Sec. 5.3: C_i up to about 100 (Figures 3, 5)
  figure_altitudes_km: [300.0, 500.0, 700.0, 1000.0]  # assumption: curves drawn in Figures 3 and 4 (drag table range)
  figure_harmonic_altitudes_km: [500.0, 2000.0, 5000.0, 20000.0]  # assumption: curves drawn in Figure 5
  second_harmonic_amplification_1: 1.0  # seed 003 Sec. 5.4: typical value from Figure E-4
  # --- Appendix E ---
  participation_alpha_1: 10.0  # seed 003 App. E.3 table
  participation_harness_ratios_1: [0.1, 0.5]  # seed 003 App. E.3 table: l/l_a
  # the l/l_a at which each column's P_1 entry follows Eq E-11 as printed (finding, ledger
  # pointing-participation: the column headed 0.1 carries the l/l_a = 0.01 value of P_1)
  participation_first_mode_ratios_1: [0.01, 0.5]
  damping_cases_1: [[3.0, 0.01], [3.0, 0.1], [10.0, 0.01], [10.0, 0.1], [10.0, 0.5]]  # seed 003 App. E.4: (alpha, l/l_a)
  # numerical: significant digits of omega/Omega tried for the App. E.4 table (ledger pointing-damping)
  damping_search_digits: [2, 3, 4, 5]
  # assumption: the App. E.4 hand table's slips that ledger pointing-damping accounts for: within
  # 1.5 % of the nearest reading of Eq E-18
  damping_table_slip_1: 0.015
  figure_e4_alpha_1: 10.0  # seed 003 Figure E-4
  figure_harness_ratios_1: [0.01, 0.1, 0.5]  # seed 003 Figures E-2 to E-4 (extremes of l/l_a)
  alpha_range_1: [0.1, 1000.0]  # seed 003 Sec. 5.4: practical alpha from 2 to 200 (figure spans it)
  # --- Appendix A: feed supports from the rim to the focus of a sphere of radius 2f ---
  # finding (ledger pointing-feed-supports): the sphere reproduces the App. A table
  feed_support_shape: sphere
  allowable_pointing_error_rad: 1.0e-5  # seed 003 App. A
  # --- Appendix F: integral feedback (no numbers in the source; a unit case) ---
  feedback_inertia_kg_m2: 1.0  # assumption: unit inertia (results scale with I)
  feedback_corner_rad_per_s: 1.0  # assumption: omega_0 = 1 (results scale with omega_0)
  feedback_damping_1: [0.1, 0.5, 1.0]  # assumption: g values checked
  feedback_rolloffs_rad_per_s: [[10.0, 10.0], [20.0, 30.0], [100.0, 100.0]]  # assumption: (w1, w2)
  feedback_mode_mass_kg_m2: 1.0  # assumption: generalised mass I_i of one structural mode (Eq F-8)
  feedback_mode_frequency_rad_per_s: 100.0  # assumption: w_i, well above w0
  feedback_mode_damping_1: 0.05  # assumption: g_i, a lightly damped structure

trade:
  # Design-space study (beyond the sources) around the design of config/design.yaml: each point
  # is sized with the design's basis (material, antenna, geometry, stick settings); this block
  # gives the grid around the design, the sizing variant, the budgets and how the sweep is cut
  # into jobs. The design's own spin rate, segment count, imperfection and frequency are always
  # points of the grid.
  spin_rates_rev_per_hr: [0.5, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 15.0]  # assumption: Tables 2-1/2-2 span 1-15 rev/hr; 0.5 lies below the pointing floor
  segment_counts: [1, 2, 4, 5, 8, 10]  # assumption: the design's stick cut into 1 to 10 equal segments
  imperfection_factors_1: [0.5, 1.0, 2.0]  # assumption: half, once and twice the design's delta
  frequency_factors_1: [0.5, 1.0, 2.0]  # assumption: half, once and twice the design's frequency
  # fixed_point: m_r consistent with the mass it produces, so that the design meets the margin
  # with its own mass (lss.sizing.MASS_RATIO_MODES; single_update is the thesis's shortcut)
  mass_ratio_mode: fixed_point
  truss_load_model: consistent  # lss.sizing.LOAD_MODELS; thesis = A_s = 9 A_l (Eq 2.10)
  # accuracy budget: achieved margin (allowed error over the error at the design's actual mass
  # and EI) at least this; seed 000 Eq 2.6 asks 1.5 of the sizing
  required_margin_1: 1.5
  margin_tolerance_1: 1.0e-9  # assumption: relative slack for the bisection's last digit
  # buildability: thinnest tube's diameter over the wall (seed 000 sec. 2.4, t = 0.381 mm for all
  # tubes and rods); assumption: 10, where the thin-walled I/A = D^2/8 of Eqs 2.7b and 2.22 is
  # within 20 % of the exact annulus
  minimum_diameter_to_wall_1: 10.0
  # pointing budget: seed 000 ch. 1, minimum spin rate for gyroscopic stiffness (1 rev/hr)
  minimum_spin_rate_rev_per_hr: 1.0
  # jobs: the grid (spin rate x segment length, every imperfection and frequency with each)
  # is cut into this many contiguous chunks, one job each (assumption: 1 here, where the
  # default grid takes 0.3 s and a job's start-up ~1 s; raise it on a cluster with the grid;
  # the merged tables do not depend on it)
  sweep_chunks: 1
  # --- phase-error Monte Carlo: element phase errors on the stick's N x N array (seed 003
  # ch. 2 sec. 5, Eq. 65, through lss.phase_array), realisations cut into chunk jobs ---
  monte_carlo_elements_per_side: 10  # seed 003 ch. 2 sec. 5.3 "N >= 10" (assumption: N = 10, as the phase stage)
  monte_carlo_rms_phase_rad: [0.1, 0.2, 0.3, 0.5, 0.7, 1.0]  # assumption: spans the 0.5-1 dB budgets and beyond
  monte_carlo_chunks: 2  # jobs (assumption: 2 for 2 cores; raise on a cluster)
  monte_carlo_trials_per_chunk: 500  # numerics: realisations per chunk and rms phase
  monte_carlo_seed: 1986  # numerics: root seed; chunk k draws from SeedSequence(seed, spawn_key=(k,))
  # main-lobe loss budgets (assumption: as the phase stage's requirement_gain_loss_db)
  gain_loss_budgets_db: [0.5, 1.0]
