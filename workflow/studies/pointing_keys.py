"""Which keys of the config block ``pointing`` each of the stage's rules passes its study.

One declaration, read when the Snakefile is parsed (so no numpy here): each rule's ``cfg``
param holds exactly its keys, so that changing a key re-runs only the rules that read it.
``tests/test_pointing_keys.py`` proves that each set is exactly what its study reads.
"""

from __future__ import annotations

# Keys of the Earth and the orbit that Chapter 4 reads with the chapter.
ORBIT_KEYS = (
    "earth_gravitational_parameter_m3_per_s2",
    "earth_radius_m",
    "drag_table_altitudes_km",
    "drag_table_pressures_pa",
)
# The chapter's keys of the sun and the control examples that Chapter 4 reads too.
CHAPTER_SHARED_CONTROL_KEYS = (
    "sun_angle_deg",
    "control_focal_ratio_1",
    "solar_pressure_design_pa",
    "example_moment_coefficient_1",
)
# The chapter's key that the attitude-stability appendices read too (the figures' l/l_a).
CHAPTER_SHARED_STABILITY_KEYS = ("figure_harness_ratios_1",)

# Rule `pointing`: the chapter (orbit, disturbing torques, feeds, anchor, thermal error).
CHAPTER_KEYS = (
    *ORBIT_KEYS,
    "sidereal_day_s",
    "solar_constant_w_per_m2",
    "sun_radius_m",
    "astronomical_unit_m",
    "normal_force_coefficient_1",
    "solar_pressure_pa",
    *CHAPTER_SHARED_CONTROL_KEYS,
    "focal_ratios_1",
    "diameters_m",
    "moment_table_altitude_km",
    "moment_series_focal_ratios_1",
    "moment_series_terms",
    "moment_search_digits",
    "moment_table_printed_cm_focal_ratios_1",
    "moment_table_relative_slip_1",
    "penumbra_altitude_km",
    "sun_distance_range_m",
    "unbalances_kg_per_m",
    "diameter_range_m",
    "mass_per_area_range_kg_per_m2",
    "reflector_shape",
    "reflector_mass_distribution",
    "feed_table_reflector_shape",
    "feed_table_mass_distribution",
    "example_feed_ratio_1",
    "omega_table_gravity_m_per_s2",
    "omega_table_earth_radius_m",
    "example_altitude_km",
    "example_omega_squared_rad2_per_s2",
    "pointing_tolerance_rad",
    "harmonic_order_1",
    "anchor_altitude_km",
    "anchor_margin_1",
    "anchor_mass_per_area_kg_per_m2",
    "anchor_mass_ratio_1",
    "inertia_coefficient_range_1",
    "figure_altitudes_km",
    "figure_harmonic_altitudes_km",
    "second_harmonic_amplification_1",
    *CHAPTER_SHARED_STABILITY_KEYS,
    "feed_support_shape",
    "allowable_pointing_error_rad",
)

# Rule `pointing_control`: Chapter 4's sources of control moment (Secs. 4.1-4.6).
CONTROL_KEYS = (
    *ORBIT_KEYS,
    *CHAPTER_SHARED_CONTROL_KEYS,
    "mission_years",
    "year_s",
    "standard_gravity_m_per_s2",
    "standard_gravity_exact_m_per_s2",
    "specific_impulse_s",
    "average_to_maximum_moment_1",
    "expellant_per_area_kg_per_m2",
    "expellant_factor_1",
    "example_drag_coefficient_1",
    "wheel_stress_pa",
    "wheel_density_kg_per_m3",
    "wheel_radius_m",
    "wheel_mass_fraction_1",
    "favourable_diameter_m",
    "favourable_mass_per_area_kg_per_m2",
    "unfavourable_diameter_m",
    "unfavourable_mass_per_area_kg_per_m2",
    "yaw_diameter_m",
    "yaw_wheel_mass_per_area_kg_per_m2",
    "control_arm_over_diameter_1",
    "dipole_surface_field_t",
    "magnetic_field_t",
    "magnetic_altitude_km",
    "magnetic_latitude_deg",
    "power_mass_kg_per_w",
    "conductor_resistivity_ohm_m",
    "conductor_density_kg_per_m3",
    "panel_area_per_mass_m2_per_kg",
)

# Rule `pointing_stability`: the rigid-body map of App. D, the Mathieu chart of Sec. 5.1 and
# the anchor-cable dynamics of App. E (nothing of the orbit).
STABILITY_KEYS = (
    *CHAPTER_SHARED_STABILITY_KEYS,
    "mathieu_epsilon_1",
    "mathieu_band_brackets_1",
    "mathieu_map_frequency_range_1",
    "mathieu_map_epsilon_max_1",
    "stability_map_range_1",
    "stability_map_points",
    "participation_alpha_1",
    "participation_harness_ratios_1",
    "participation_first_mode_ratios_1",
    "damping_cases_1",
    "damping_search_digits",
    "damping_table_slip_1",
    "figure_e4_alpha_1",
    "alpha_range_1",
)

# Rule `pointing_feedback`: Appendix F's integral feedback (a unit case of its own).
FEEDBACK_KEYS = (
    "feedback_inertia_kg_m2",
    "feedback_corner_rad_per_s",
    "feedback_damping_1",
    "feedback_rolloffs_rad_per_s",
    "feedback_mode_mass_kg_m2",
    "feedback_mode_frequency_rad_per_s",
    "feedback_mode_damping_1",
)

# Keys of the block that no study reads (the chapter's rule passes them, as it always has):
# C_i's range of Sec. 5.3, which the figures do not use (they span C_i m'D). A candidate for
# removal from config/config.yaml and its schema.
UNREAD_KEYS = ("inertia_coefficient_range_1",)

RULE_KEYS = {
    "pointing": CHAPTER_KEYS,
    "pointing_control": CONTROL_KEYS,
    "pointing_stability": STABILITY_KEYS,
    "pointing_feedback": FEEDBACK_KEYS,
}


def rule_block(block: dict, rule: str) -> dict:
    """The keys of ``block`` (the config's ``pointing`` block) that ``rule`` passes its study,
    in the block's order."""
    keys = set(RULE_KEYS[rule])
    return {key: value for key, value in block.items() if key in keys}
