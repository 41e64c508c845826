"""members.json, every member type's section, mass and rods (CONTRIBUTING.md, "Interfaces"),
as plain records of SI floats.

The reproduction's members stage and the design's structure analysis
(:mod:`studies.design_structure`) build them with the same functions, so the vibration and
meteoroid studies read either without knowing which produced it. No file I/O.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from lss import members as members_lib
from lss import members_truss as truss_lib


def stick_member_record(stick: Mapping[str, Any], youngs_modulus_pa: float) -> dict[str, Any]:
    """The antenna stick of stick_design.json (tube or truss) in the members' common form."""
    kind = stick["design"]
    part = stick[kind]
    length = stick["stick_length_m"]
    segments = round(length / stick["segment_length_m"])
    seg = stick["segment_length_m"]
    element_mpl = stick["element_mass_per_length_kg_per_m"]
    if kind == "tube":
        rods = [
            {
                "role": "tube",
                "diameter_m": part["H_m"],
                "count": segments,
                "length_m": seg,
                "wall_thickness_m": part["t_m"],
            }
        ]
    else:
        bays = int(part["bays"])
        phi = math.radians(part["phi_deg"])
        rods = [
            {
                "role": "longeron",
                "diameter_m": part["D_longeron_m"],
                "count": 3 * segments,
                "length_m": seg,
                "wall_thickness_m": part["t_m"],
            },
            {
                "role": "diagonal",
                "diameter_m": part["D_diagonal_m"],
                "count": truss_lib.DIAGONALS_PER_BAY * bays * segments,
                "length_m": seg / (bays * math.sin(phi)),
                "wall_thickness_m": part["t_m"],
            },
        ]
    return {
        "length_m": length,
        "count": members_lib.STICKS,
        "A_m2": part["A_m2"],
        "I_m4": part["I_m4"],
        # What vibrates: the stick's structure plus the antenna elements it carries.
        "mass_per_length_kg_per_m": part["mass_kg"] / length + element_mpl,
        "structural_mass_per_length_kg_per_m": part["mass_kg"] / length,
        "element_mass_per_length_kg_per_m": element_mpl,
        "mass_kg": part["mass_kg"],
        "E_pa": youngs_modulus_pa,
        "construction": kind,
        "segment_length_m": seg,
        "segments": segments,
        "rods": rods,
    }


def truss_member_record(
    column: truss_lib.TrussColumnDesign, count: int, spin_tension_n: float | None = None
) -> dict[str, Any]:
    """A truss-column member type (cross or diagonal) in the members' common form."""
    record = {
        "length_m": column.spec.length_m,
        "count": count,
        "A_m2": column.axial_area_m2,
        "I_m4": column.bending_inertia_m4,
        "mass_per_length_kg_per_m": column.mass_per_length_kg_per_m,
        "mass_kg": column.mass_kg,
        "E_pa": column.spec.youngs_modulus_pa,
        "construction": "three-longeron double-laced truss of solid rods",
        "bays": column.bays,
        "phi_deg": column.phi_deg,
        "H_m": column.longeron_spacing_m,
        "design_load_n": column.spec.load_n,
        "rods": [
            {
                "role": "longeron",
                "diameter_m": 2 * column.longeron_radius_m,
                "count": truss_lib.LONGERONS,
                "length_m": column.spec.length_m,
            },
            {
                "role": "diagonal",
                "diameter_m": 2 * column.diagonal_radius_m,
                "count": round(column.diagonal_count),
                "length_m": column.diagonal_length_m,
            },
        ],
    }
    if spin_tension_n is not None:
        record["spin_tension_n"] = spin_tension_n
    return record


def cord_member_record(
    cord: members_lib.CordDesign, count: int, youngs_modulus_pa: float, spin_tension_n: float
) -> dict[str, Any]:
    """The tension-only Kevlar cords in the members' common form."""
    return {
        "length_m": cord.length_m,
        "count": count,
        "A_m2": cord.area_m2,
        "I_m4": math.pi * cord.diameter_m**4 / 64.0,
        "mass_per_length_kg_per_m": cord.mass_kg / cord.length_m,
        "mass_kg": cord.mass_kg,
        "E_pa": youngs_modulus_pa,
        "construction": "Kevlar cord",
        "design_load_n": cord.design_load_n,
        "spin_tension_n": spin_tension_n,
        "rods": [
            {
                "role": "cord",
                "diameter_m": cord.diameter_m,
                "count": 1,
                "length_m": cord.length_m,
            }
        ],
    }


def members_record(
    members: Mapping[str, Any], load_convention: str, spin_rate_rad_s: float, stick_mass_kg: float
) -> dict[str, Any]:
    """members.json: the member types, with the loads' convention and the spin they carry."""
    return {
        "members": dict(members),
        "load_convention": load_convention,
        "spin_rate_rad_s": spin_rate_rad_s,
        "stick_mass_kg": stick_mass_kg,
    }
