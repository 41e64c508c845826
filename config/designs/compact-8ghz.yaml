# A worked example of a design of one's own: the source's three-stick antenna re-used at 8 GHz
# with 800 m sticks 800 m apart in four 200 m segments, a 15-year meteoroid exposure and 900 ft
# booms. Build it with
#   make report DESIGN=config/designs/compact-8ghz.yaml
# Every other input is the source's (config/design.yaml); the design part of the report marks
# what differs.
design:
  name: Compact 8 GHz variant (800 m sticks)
  antenna:
    wave_frequency_hz: 8.0e+9  # this example: 8 GHz
    accuracy_wavelength_fraction_1: 0.25  # seed 000 sec. 1.1: element position known to lambda/4
    element_mass_per_length_kg_per_m: 0.82  # seed 000 ch. 2: antenna elements along the stick
  geometry:
    stick_length_m: 800.0  # this example
    # side of the equilateral triangle whose corners hold the sticks (R = side / sqrt(3))
    stick_spacing_m: 800.0  # this example: as long as the sticks, as in the source
    segment_length_m: 200.0  # this example: four segments
  material:
    youngs_modulus_pa: 1.102e+11  # seed 000 sec. 2.2: graphite-epoxy E0 = 110.2 GPa
    density_kg_per_m3: 1522.0  # seed 000 sec. 2.2: rho_s = 1522 kg/m3
    wall_thickness_m: 3.81e-4  # seed 000 sec. 2.4: t = 0.381 mm, all tubes and rods
  stick:
    construction: tube  # tube | truss; seed 000 sec. 4.4.4 carries the tube forward
    imperfection_1: 0.10  # seed 000 sec. 2.4: delta = 10 %
    imperfection_law: step  # step: delta/(1+delta) (Eq 2.4) | linear: delta (Eq A.22)
    error_coefficient_1: 0.20833333333333334  # 5/24, simply supported segment (seed 000 Eq 2.4)
    load_margin_1: 1.5  # seed 000 Eq 2.6
    buckling_safety_factor_1: 1.5  # seed 000 Eqs 2.19 and 2.25
    diagonal_angle_deg: 30.0  # seed 000 sec. 4.2: truss diagonals at 30 deg
    joint_mass_fraction_1: 0.15  # seed 000 App. B: joints add 15 % of the stick mass
    # m_r (element mass over stick mass): single_update (the thesis) | fixed_point | none
    mass_ratio_mode: single_update
    truss_load_model: thesis  # thesis (Eq 2.10, A_s = 9 A_l) | consistent
  spin:
    spin_rate_rev_per_hr: 12.0  # seed 000 ch. 3: 12 rev/hr selected
    pointing_requirement_deg: 1.0  # seed 000 sec. 1.1: spin axis within one degree
    other_sources_allowance_1: 0.2  # seed 000 sec. 3.1: 20 % for other disturbances
    attitude_adjustment_interval_days: 7.0  # seed 000 sec. 3.1: attitude adjusted weekly
  support_truss:
    thrust_n: 4.45  # seed 000 sec. 4.3.2: one-pound thrusters, taken as 4.45 N
    load_convention: thesis  # thesis (factor x Table C-11 cases) | exact (every combination)
    thruster_load_factor_1: 3.0  # seed 000 sec. 4.3.2: "a factor of 3 will be used"
    member_imperfection_ratio_1: 0.0025  # seed 000 sec. 4.4.2: straightness a/l
    member_joint_mass_fraction_1: 0.15  # seed 000 Eq 4.8: joints add 15 % of column mass
    cord_safety_factor_1: 1.5  # seed 000 Eq 4.10: on the spin tension of the Kevlar cords
    cord_tensile_strength_pa: 1.0e+9  # seed 000 sec. 4.4.4: Kevlar about 1000 MPa
    cord_density_kg_per_m3: 1440.0  # assumption: Kevlar 49, 1.44 g/cm3 (DuPont data sheet)
    cord_youngs_modulus_pa: 1.12e+11  # assumption: Kevlar 49, 112 GPa (DuPont data sheet)
    cord_diameter_step_m: 5.0e-4  # assumption: cords come in 0.5 mm steps (gives the 1 mm)
  meteoroids:
    mission_life_years: 15.0  # this example
  booms:
    length_ft: 900.0  # this example (seed 001 RESULTS: range 750-1000 ft)
    v_half_angle_deg: 22.5  # seed 001 RESULTS: 22.5 deg selected
    altitude_km: 6000.0  # seed 001 RESULTS: 6000 km selected
