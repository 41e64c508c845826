"""The design the report's second part analyses, as typed inputs (``config/design.yaml``).

A design states each fact once; :class:`Geometry` derives the rest (radius, segment count,
the support truss's member lengths). :func:`design_from_mapping` reads the ``design`` block,
:func:`source_design` builds the source's own design from the reproduction's configuration
(:data:`SOURCE_KEYS` says where each design input sits there), so the side-by-side of the two
never moves when a user edits their design.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any


@dataclass(frozen=True)
class Antenna:
    wave_frequency_hz: float
    accuracy_wavelength_fraction_1: float
    element_mass_per_length_kg_per_m: float


@dataclass(frozen=True)
class Geometry:
    """Three parallel sticks at the corners of an equilateral triangle, each cut into equal
    segments between joints."""

    stick_length_m: float
    stick_spacing_m: float
    segment_length_m: float

    @property
    def radius_m(self) -> float:
        """R, spin axis to each stick: the triangle's circumradius."""
        return self.stick_spacing_m / math.sqrt(3.0)

    @property
    def half_stick_length_m(self) -> float:
        """s, the level spacing of the support truss (the stick is 2s long)."""
        return self.stick_length_m / 2.0

    @property
    def segment_count(self) -> int:
        """Segments per stick (the design check refuses a stick that is not a whole number)."""
        return round(self.stick_length_m / self.segment_length_m)

    @property
    def diagonal_length_m(self) -> float:
        """A support-truss diagonal: from a stick's end to the next stick's middle."""
        return math.hypot(self.stick_spacing_m, self.half_stick_length_m)


@dataclass(frozen=True)
class Material:
    youngs_modulus_pa: float
    density_kg_per_m3: float
    wall_thickness_m: float


@dataclass(frozen=True)
class Stick:
    construction: str
    imperfection_1: float
    imperfection_law: str
    error_coefficient_1: float
    load_margin_1: float
    buckling_safety_factor_1: float
    diagonal_angle_deg: float
    joint_mass_fraction_1: float
    mass_ratio_mode: str
    truss_load_model: str


@dataclass(frozen=True)
class Spin:
    spin_rate_rev_per_hr: float
    pointing_requirement_deg: float
    other_sources_allowance_1: float
    attitude_adjustment_interval_days: float

    @property
    def spin_rate_rad_s(self) -> float:
        return self.spin_rate_rev_per_hr * 2.0 * math.pi / 3600.0


@dataclass(frozen=True)
class SupportTruss:
    thrust_n: float
    load_convention: str
    thruster_load_factor_1: float
    member_imperfection_ratio_1: float
    member_joint_mass_fraction_1: float
    cord_safety_factor_1: float
    cord_tensile_strength_pa: float
    cord_density_kg_per_m3: float
    cord_youngs_modulus_pa: float
    cord_diameter_step_m: float


@dataclass(frozen=True)
class Meteoroids:
    mission_life_years: float


@dataclass(frozen=True)
class Booms:
    length_ft: float
    v_half_angle_deg: float
    altitude_km: float


SECTIONS: dict[str, type] = {
    "antenna": Antenna,
    "geometry": Geometry,
    "material": Material,
    "stick": Stick,
    "spin": Spin,
    "support_truss": SupportTruss,
    "meteoroids": Meteoroids,
    "booms": Booms,
}


@dataclass(frozen=True)
class Design:
    name: str
    antenna: Antenna
    geometry: Geometry
    material: Material
    stick: Stick
    spin: Spin
    support_truss: SupportTruss
    meteoroids: Meteoroids
    booms: Booms

    def inputs(self) -> dict[str, Any]:
        """Every input as ``section.key -> value``, in the file's order (of a partial design:
        of its sections)."""
        return {
            f"{section}.{field.name}": getattr(getattr(self, section), field.name)
            for section in SECTIONS
            if getattr(self, section) is not None
            for field in fields(SECTIONS[section])
        }


def design_from_mapping(block: Mapping[str, Any], partial: bool = False) -> Design:
    """The :class:`Design` of a ``design`` block (checked against config/schema/design.yaml).

    ``partial``: the block may hold only some sections (what one analysis reads, as a design
    rule passes it); the others are None, so that reading one fails at once."""
    parts = {
        section: kind(**{f.name: block[section][f.name] for f in fields(kind)})
        if section in block or not partial
        else None
        for section, kind in SECTIONS.items()
    }
    return Design(name=str(block["name"]), **parts)


def design_sections(block: Mapping[str, Any], sections) -> dict[str, Any]:
    """The name and the given ``sections`` of a design block: what one analysis reads."""
    return {"name": block["name"], **{section: block[section] for section in sections}}


# Where the source's design states each input in the reproduction's configuration: the
# source's design is read from there, never from a copy.
SOURCE_KEYS: dict[str, str] = {
    "antenna.wave_frequency_hz": "sizing.wave_frequency_hz",
    "antenna.accuracy_wavelength_fraction_1": "sizing.accuracy_wavelength_fraction_1",
    "antenna.element_mass_per_length_kg_per_m": "sizing.element_mass_per_length_kg_per_m",
    "geometry.stick_length_m": "sizing.stick_length_m",
    "geometry.stick_spacing_m": "members.stick_spacing_m",
    "geometry.segment_length_m": "sizing.design_segment_length_m",
    "material.youngs_modulus_pa": "sizing.youngs_modulus_pa",
    "material.density_kg_per_m3": "sizing.density_kg_per_m3",
    "material.wall_thickness_m": "sizing.wall_thickness_m",
    "stick.construction": "sizing.downstream_design",
    "stick.imperfection_1": "sizing.imperfection_1",
    "stick.imperfection_law": "sizing.imperfection_law",
    "stick.error_coefficient_1": "sizing.error_coefficient_1",
    "stick.load_margin_1": "sizing.load_margin_1",
    "stick.buckling_safety_factor_1": "sizing.buckling_safety_factor_1",
    "stick.diagonal_angle_deg": "sizing.diagonal_angle_deg",
    "stick.joint_mass_fraction_1": "sizing.joint_mass_fraction_1",
    "stick.mass_ratio_mode": "sizing.mass_ratio_mode",
    "stick.truss_load_model": "sizing.truss_load_model",
    "spin.spin_rate_rev_per_hr": "sizing.selected_spin_rate_rev_per_hr",
    "spin.pointing_requirement_deg": "spin.pointing_requirement_deg",
    "spin.other_sources_allowance_1": "spin.other_sources_allowance_1",
    "spin.attitude_adjustment_interval_days": "spin.attitude_adjustment_interval_days",
    "support_truss.thrust_n": "loads.thrust_n",
    "support_truss.load_convention": "loads.design_convention",
    "support_truss.thruster_load_factor_1": "loads.thesis_factor",
    "support_truss.member_imperfection_ratio_1": "members.imperfection_ratio_1",
    "support_truss.member_joint_mass_fraction_1": "members.joint_mass_fraction_1",
    "support_truss.cord_safety_factor_1": "members.cord_safety_factor_1",
    "support_truss.cord_tensile_strength_pa": "members.cord_tensile_strength_pa",
    "support_truss.cord_density_kg_per_m3": "members.cord_density_kg_per_m3",
    "support_truss.cord_youngs_modulus_pa": "members.cord_youngs_modulus_pa",
    "support_truss.cord_diameter_step_m": "members.cord_diameter_step_m",
    "meteoroids.mission_life_years": "meteoroids.mission_life_years",
    "booms.length_ft": "booms.length_ft",
    "booms.v_half_angle_deg": "booms.v_half_angle_deg",
    "booms.altitude_km": "booms.altitude_km",
}
# The name the source's design carries (the report's words for it are in paper/).
SOURCE_NAME = "source"


def source_block(reproduction: Mapping[str, Any], name: str) -> dict[str, Any]:
    """The source's design as a ``design`` block, read from the reproduction's configuration."""
    block: dict[str, Any] = {"name": name}
    for design_key, source_key in SOURCE_KEYS.items():
        section, key = design_key.split(".")
        stage, source_name = source_key.split(".")
        block.setdefault(section, {})[key] = reproduction[stage][source_name]
    return block


def source_design(reproduction: Mapping[str, Any], name: str) -> Design:
    """:func:`design_from_mapping` of :func:`source_block`."""
    return design_from_mapping(source_block(reproduction, name))


def as_plain(value):
    """A result (dataclasses, mappings, sequences, numpy scalars) as plain JSON-able data."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: as_plain(getattr(value, f.name)) for f in fields(value)}
    if isinstance(value, Mapping):
        return {str(k): as_plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [as_plain(v) for v in value]
    if hasattr(value, "item"):  # numpy scalars
        return value.item()
    return value


# The analysis parts of a design, each one rule (workflow/rules/design.smk).
PARTS = ("structure", "vibration", "environment", "booms")


def analysis_record(design: Design, structure, vibration, environment, booms) -> dict:
    """One design's analysis as the presentation reads it: its inputs and each part's record
    (as the design rules write them)."""
    return {
        "name": design.name,
        "inputs": design.inputs(),
        "structure": structure,
        "vibration": vibration,
        "meteoroids": environment["meteoroids"],
        "pointing": environment["pointing"],
        "booms": booms,
    }
