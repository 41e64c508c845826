"""The design part's analysis chain, as the design rules run it part by part.

The structure (stick, thruster loads, support-truss members) gives the interfaces in the shapes
the reproduction's stages hand on (``stick_design.json``, ``design_loads.json``,
``members.json``); the free vibration and the environment (meteoroid risk, spin-axis pointing)
take them; the booms stand apart. Each part is one rule (workflow/rules/design.smk) reading only
its sections of the design; :func:`analyse` runs the whole chain in one process for tests.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from studies import design_booms, design_environment, design_structure, vibration_design
from studies.design_inputs import PARTS, Design, analysis_record, as_plain
from studies.design_settings import (
    BOOM_CONFIG_KEYS,
    DESIGNED_CONFIG_KEYS,
    METEOROID_CONFIG_KEYS,
    POINTING_CONFIG_KEYS,
    STRUCTURE_CONFIG_KEYS,
    nested,
)

__all__ = ["PARTS", "analyse", "booms_part", "environment_part", "structure_part", "vibration_part"]


def structure_part(design: Design, settings: Mapping[str, Any]) -> dict:
    config = nested(settings, STRUCTURE_CONFIG_KEYS)
    results = design_structure.analyse_structure(
        design, design_structure.structure_settings(config)
    )
    return as_plain(results)


def vibration_part(structure: Mapping, settings: Mapping[str, Any]) -> dict:
    config = nested(settings, DESIGNED_CONFIG_KEYS)
    results = vibration_design.analyse_designed_structure(
        structure["stick_design"],
        structure["members"],
        vibration_design.designed_settings(config),
        record_instability=True,
    )
    unstable = [member.family for member in results.spin_members if not member.stable]
    return as_plain(results) | {
        "first_structural_hz_at_rest": results.first_structural_hz_at_rest,
        "first_structural_hz_spinning": results.first_structural_hz_spinning,
        "members_stable_spinning": not unstable,
        "members_unstable_spinning": unstable,
    }


def environment_part(design: Design, structure: Mapping, settings: Mapping[str, Any]) -> dict:
    meteoroids = design_environment.meteoroid_risk(
        structure["members"]["members"],
        design.meteoroids.mission_life_years,
        design_environment.meteoroid_settings(nested(settings, METEOROID_CONFIG_KEYS)),
    )
    pointing = design_environment.spin_axis_pointing(
        design,
        structure["stick_design"],
        design_environment.pointing_settings(nested(settings, POINTING_CONFIG_KEYS)),
    )
    return {"meteoroids": as_plain(meteoroids), "pointing": as_plain(pointing)}


def booms_part(design: Design, settings: Mapping[str, Any]) -> dict:
    config = nested(settings, BOOM_CONFIG_KEYS)
    results = design_booms.analyse_booms(design.booms, design_booms.boom_settings(config))
    return as_plain(results)


def analyse(design: Design, settings: Mapping[str, Any]) -> dict:
    """Every part of ``design`` in one process: the record the design rules write, part by
    part (``settings``: the dotted keys of studies.design_settings.DESIGN_SETTINGS_KEYS)."""
    structure = structure_part(design, settings)
    return analysis_record(
        design,
        structure,
        vibration_part(structure, settings),
        environment_part(design, structure, settings),
        booms_part(design, settings),
    )
