"""The reproduction's configuration keys the design analysis reads: physical constants and
numerical settings that are not facts of a design (a design states its structure only).

Declared here, apart from the analysis modules, so that the design rules can pass exactly these
keys as params (a change re-runs the design, nothing else does) without importing the library
at every Snakemake start. Each analysis module checks that it reads no key outside its tuple.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

# The dotted keys of the reproduction's configuration that :func:`structure_settings` reads.
STRUCTURE_CONFIG_KEYS: tuple[str, ...] = (
    "constants.speed_of_light_m_per_s",
    "loads.table_spin_rate_rad_s",
    "loads.table_c11_cases",
    "loads.max_simultaneous_thrusters",
    "loads.exact_factor",
    "members.phi_grid_deg",
    "members.bays_search_max_1",
    "members.bay_count_step_1",
)

# The design sections the trade study reads (studies.trade; rules trade_sweep_chunk and trade):
# a key of another section re-runs none of it.
TRADE_SECTIONS = ("antenna", "geometry", "material", "stick", "spin")

# Each setting's dotted configuration key.
VIBRATION_SETTING_KEYS = {
    "poissons_ratio_1": "vibration.poissons_ratio_1",
    "shear_area_ratio_1": "vibration.shear_area_ratio_1",
    "model_theory": "vibration.model_theory",
    "model_mass": "vibration.model_mass",
    "divisions_1": "vibration.designed_divisions_1",
    "cord_level_fractions_1": "vibration.cord_level_fractions_1",
    "solved_modes_1": "vibration.solved_modes_1",
    "structural_share_1": "vibration.structural_share_1",
    "harmonic_gap_1": "vibration.harmonic_gap_1",
    "tabulated_modes_1": "vibration.designed_modes_1",
    "crowding_band_1": "vibration.crowding_band_1",
    "spin_member_divisions_1": "vibration.spin_member_divisions_1",
    "spin_member_modes_1": "vibration.spin_member_modes_1",
}
DESIGNED_CONFIG_KEYS: tuple[str, ...] = tuple(VIBRATION_SETTING_KEYS.values())

METEOROID_CONFIG_KEYS: tuple[str, ...] = (
    "meteoroids.flux_coefficient_per_m2_s",
    "meteoroids.flux_mass_exponent",
    "meteoroids.shadowing_factor",
    "meteoroids.average_speed_m_per_s",
    "meteoroids.penetration_k_cgs",
    "meteoroids.penetration_mass_exponent",
    "meteoroids.penetration_density_exponent",
    "meteoroids.penetration_velocity_exponent",
    "meteoroids.meteoroid_density_kg_per_m3",
    "meteoroids.seconds_per_year_s",
    "meteoroids.flux_model_min_mass_g",
)
POINTING_CONFIG_KEYS: tuple[str, ...] = (
    "spin.solar_momentum_flux_pa",
    "spin.opacity_1",
    "spin.specular_reflection_1",
    "spin.diffuse_reflection_1",
    "spin.closed_ends",
    "spin.first_cylinder_azimuth_deg",
    "spin.epoch_utc",
    "spin.duration_hr",
    "spin.shadow_window_nodes",
    "spin.shadow_circumference_nodes",
    "spin.budget_rule",
    "spin.extrapolation_rule",
)

BOOM_BLOCK = "booms"
# Keys of the booms block read by :func:`settings_from_block` (the block's own names).
BOOM_BLOCK_KEYS = (
    "bending_stiffness_lbf_ft2",
    "weight_per_length_lbf_per_ft",
    "standard_gravity_m_per_s2",
    "tube_diameter_in",
    "thermal_expansion_per_degf",
    "solar_pressure_lbf_per_ft2",
    "earth_surface_gravity_km_per_s2",
    "earth_radius_km",
    "gravity_field",
    "cases",
    "linear_example_case",
    "solver",
    "v_angle_retained_1",
)
BOOM_CONFIG_KEYS: tuple[str, ...] = tuple(f"{BOOM_BLOCK}.{key}" for key in BOOM_BLOCK_KEYS)

DESIGN_SETTINGS_KEYS: tuple[str, ...] = tuple(
    dict.fromkeys(
        STRUCTURE_CONFIG_KEYS
        + DESIGNED_CONFIG_KEYS
        + METEOROID_CONFIG_KEYS
        + POINTING_CONFIG_KEYS
        + BOOM_CONFIG_KEYS
    )
)


# The sections of a design each analysis reads (its rule's params carry these only, so that a
# change re-runs the analyses that read it); vibration reads the structure's interfaces alone.
PART_SECTIONS: dict[str, tuple[str, ...]] = {
    "structure": ("antenna", "geometry", "material", "stick", "spin", "support_truss"),
    "environment": ("geometry", "spin", "meteoroids"),
    "booms": ("booms",),
}


# The parts whose results each part reads (workflow/rules/design.smk; the vibration is
# written by the structure's rule, which its result alone feeds).
PART_INPUTS: dict[str, tuple[str, ...]] = {
    "structure": (),
    "vibration": ("structure",),
    "environment": ("structure",),
    "booms": (),
}


def sections_read(part: str) -> tuple[str, ...]:
    """Every design section a part's result depends on: its own and its inputs' (vibration
    reads none of its own, only the structure's interfaces)."""
    own = PART_SECTIONS.get(part, ())
    upstream = tuple(s for p in PART_INPUTS[part] for s in sections_read(p))
    return tuple(dict.fromkeys(upstream + own))


def nested(flat: Mapping[str, Any], keys: Iterable[str] | None = None) -> dict[str, Any]:
    """The dotted ``flat`` mapping (``{"sizing.wave_frequency_hz": ...}``), or only its
    ``keys``, as the nested configuration the analysis modules read."""
    tree: dict[str, Any] = {}
    for dotted in flat if keys is None else keys:
        node = tree
        *parents, leaf = dotted.split(".")
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = flat[dotted]
    return tree
