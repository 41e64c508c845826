# Stage `pointing`: disturbing torques and pointing errors of large Earth-oriented reflectors
# (seed 003 ch. 1; Appendix C belongs to the `meteoroids` stage).

# The keys of the Appendix F feedback study (rule pointing_feedback, below).
FEEDBACK_PREFIX = "feedback_"
# The keys that only Chapter 4's sources of control moment read (rule pointing_control, below),
# and the chapter's keys that it reads too.
CONTROL_KEYS = [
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
]
# The keys that only the attitude-stability appendices read (rule pointing_stability, below), and
# the chapter's key that they read too.
STABILITY_KEYS = [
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
]
STABILITY_SHARED_KEYS = ["figure_harness_ratios_1"]
CONTROL_SHARED_KEYS = [
    "earth_gravitational_parameter_m3_per_s2",
    "earth_radius_m",
    "drag_table_altitudes_km",
    "drag_table_pressures_pa",
    "sun_angle_deg",
    "control_focal_ratio_1",
    "solar_pressure_design_pa",
    "example_moment_coefficient_1",
]


rule pointing:
    input:
        published="workflow/resources/published/pointing.csv",
        atmosphere="workflow/resources/pointing/ussa1976_density.csv",
        lib=lib_sources("lss/pointing.py"),
    output:
        reproduced="results/pointing/reproduced.csv",
        ledger="results/pointing/ledger.json",
        macros="results/pointing/macros.tex",
        headline="results/pointing/headline.json",
        coefficients="results/pointing/coefficients.csv",
        coefficients_tex="results/pointing/coefficients.tex",
        moments="results/pointing/moments.csv",
        moments_tex="results/pointing/moments.tex",
        atmosphere="results/pointing/atmosphere.csv",
        atmosphere_tex="results/pointing/atmosphere.tex",
        omega="results/pointing/omega.csv",
        feeds="results/pointing/feeds.csv",
        feeds_tex="results/pointing/feeds.tex",
        thermal="results/pointing/thermal.csv",
        thermal_tex="results/pointing/thermal.tex",
        fig_1="results/pointing/fig_1_pressures.pdf",
        fig_3_5="results/pointing/fig_3_5_pitch.pdf",
        fig_4="results/pointing/fig_4_anchor.pdf",
    log:
        "results/logs/pointing.log",
    benchmark:
        "results/benchmarks/pointing.tsv"
    # a long job with no upstream: start it early so that it does not end the build
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg={
            key: value
            for key, value in config["pointing"].items()
            if not key.startswith(FEEDBACK_PREFIX)
            and key not in CONTROL_KEYS
            and key not in STABILITY_KEYS
        },
        constants=config["constants"],
    script:
        "../scripts/pointing.py"


# Chapter 4 (expelled mass, stored momentum, control surfaces, solar panels, magnetic loops) is
# the only reader of CONTROL_KEYS: a rule of its own, so that changing one (the mission length,
# say) re-runs this study, not the chapter. Its reproduced values, ledger entries and macros join
# the chapter's.
REPORT_EXTRA_RULES["pointing"] = [
    "pointing_control",
    "pointing_stability",
    "pointing_feedback",
]


rule pointing_control:
    input:
        published="workflow/resources/published/pointing.csv",
        lib=stage_sources("pointing_control", "lss/pointing.py", "studies/pointing_common.py"),
        ledger_text="paper/ledger/pointing_control.yaml",
        notes_text="paper/notes/pointing_control.yaml",
    output:
        reproduced="results/pointing/control_reproduced.csv",
        ledger="results/pointing/control_ledger.json",
        macros="results/pointing/control_macros.tex",
    log:
        "results/logs/pointing_control.log",
    benchmark:
        "results/benchmarks/pointing_control.tsv"
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg={
            key: value
            for key, value in config["pointing"].items()
            if key in CONTROL_KEYS or key in CONTROL_SHARED_KEYS
        },
    script:
        "../scripts/pointing_control.py"


# The attitude-stability appendices (the rigid-body map of App. D, the Mathieu chart of Sec. 5.1,
# the anchor-cable dynamics of App. E) are the only readers of STABILITY_KEYS and need nothing of
# the orbit: a rule of their own, which also lets the chapter and them run side by side.


rule pointing_stability:
    input:
        published="workflow/resources/published/pointing.csv",
        lib=lib_sources("lss/pointing.py", "lss/pointing_dynamics.py"),
    output:
        reproduced="results/pointing/stability_reproduced.csv",
        ledger="results/pointing/stability_ledger.json",
        macros="results/pointing/stability_macros.tex",
        headline="results/pointing/stability_headline.json",
        participation="results/pointing/participation.csv",
        participation_tex="results/pointing/participation.tex",
        damping="results/pointing/damping.csv",
        damping_tex="results/pointing/damping.tex",
        fig_d1="results/pointing/fig_d1_rigid_modes.pdf",
        fig_e="results/pointing/fig_e_cable.pdf",
        fig_mathieu="results/pointing/fig_mathieu.pdf",
    log:
        "results/logs/pointing_stability.log",
    benchmark:
        "results/benchmarks/pointing_stability.tsv"
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg={
            key: value
            for key, value in config["pointing"].items()
            if key in STABILITY_KEYS or key in STABILITY_SHARED_KEYS
        },
    script:
        "../scripts/pointing_stability.py"


# Appendix F (integral feedback) reads only the feedback_* keys and adds no published value: a
# rule of its own, so that changing one re-runs this study, not the chapter. Its two ledger
# entries (output `ledger`) join the stage's in the scorecard.


rule pointing_feedback:
    input:
        lib=stage_sources("pointing_feedback", "lss/pointing_dynamics.py"),
        ledger_text="paper/ledger/pointing_feedback.yaml",
    output:
        feedback="results/pointing/feedback.csv",
        feedback_tex="results/pointing/feedback.tex",
        macros="results/pointing/feedback_macros.tex",
        ledger="results/pointing/feedback_ledger.json",
    log:
        "results/logs/pointing_feedback.log",
    benchmark:
        "results/benchmarks/pointing_feedback.tsv"
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg={
            key: value
            for key, value in config["pointing"].items()
            if key.startswith(FEEDBACK_PREFIX)
        },
    script:
        "../scripts/pointing_feedback.py"
