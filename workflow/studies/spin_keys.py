"""The keys of the `sizing` block that the spin stage's rules read, declared once.

The rules (workflow/rules/spin.smk) pass these alone, so that another sizing key does not re-run
the stage; tests/test_spin_study.py proves each set is exactly what the study reads. Plain data:
the Snakefile imports it when it is parsed.
"""

# Appendix B's stick sizing (lss.sizing.basis_from_config), the joint allowance, the layout.
SPIN_SIZING_KEYS = (
    "wave_frequency_hz",
    "speed_of_light_m_per_s",
    "accuracy_wavelength_fraction_1",
    "youngs_modulus_pa",
    "density_kg_per_m3",
    "specific_stiffness_significant_digits",
    "radius_m",
    "stick_length_m",
    "element_mass_per_length_kg_per_m",
    "wall_thickness_m",
    "imperfection_1",
    "error_coefficient_1",
    "imperfection_law",
    "load_margin_1",
    "buckling_safety_factor_1",
    "joint_mass_fraction_1",
)
# The layout of the structure as designed, for the spin-stability inertia ratios.
STABILITY_SIZING_KEYS = ("radius_m", "stick_length_m", "joint_mass_fraction_1")
