"""The design part's analysis: one design sized and analysed by the library, stage by stage.

:func:`analyse` chains the structure (stick, thruster loads, support-truss members), its free
vibration, the meteoroid risk, the spin-axis pointing and the booms, each from the design and
the interfaces the one before it produced, in the shapes the reproduction's stages hand on
(``stick_design.json``, ``design_loads.json``, ``members.json``). :func:`conclusions` turns the
results into the yes/no findings the report words; no file I/O, no LaTeX.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from studies import design_booms, design_environment, design_structure, vibration_design
from studies.design_inputs import Design
from studies.design_settings import (
    BOOM_KEYS,
    METEOROID_KEYS,
    POINTING_KEYS,
    STRUCTURE_KEYS,
    VIBRATION_KEYS,
    nested,
)


@dataclass(frozen=True)
class Settings:
    """What the analysis takes from the reproduction's configuration (constants, numerics)."""

    structure: Any
    vibration: Any
    meteoroids: Any
    pointing: Any
    booms: Any


def settings_from(flat: Mapping[str, Any]) -> Settings:
    """The :class:`Settings` of the design rules' dotted params (studies.design_settings)."""
    return Settings(
        structure=design_structure.structure_settings(nested(flat, STRUCTURE_KEYS)),
        vibration=vibration_design.designed_settings(nested(flat, VIBRATION_KEYS)),
        meteoroids=design_environment.meteoroid_settings(nested(flat, METEOROID_KEYS)),
        pointing=design_environment.pointing_settings(nested(flat, POINTING_KEYS)),
        booms=design_booms.boom_settings(nested(flat, BOOM_KEYS)),
    )


@dataclass(frozen=True)
class DesignAnalysis:
    design: Design
    structure: Any
    vibration: Any
    meteoroids: Any
    pointing: Any
    booms: Any


def analyse(design: Design, settings: Settings) -> DesignAnalysis:
    structure = design_structure.analyse_structure(design, settings.structure)
    vibration = vibration_design.analyse_designed_structure(
        structure.stick_design, structure.members, settings.vibration
    )
    meteoroids = design_environment.meteoroid_risk(
        structure.members, design.meteoroids.mission_life_years, settings.meteoroids
    )
    pointing = design_environment.spin_axis_pointing(
        design, structure.stick_design, settings.pointing
    )
    booms = design_booms.analyse_booms(design.booms, settings.booms)
    return DesignAnalysis(design, structure, vibration, meteoroids, pointing, booms)


def as_record(analysis: DesignAnalysis) -> dict[str, Any]:
    """The analysis as plain data (the design's inputs and every result), for its JSON file."""
    record = {"name": analysis.design.name, "inputs": analysis.design.inputs()}
    for part in ("structure", "vibration", "meteoroids", "pointing", "booms"):
        record[part] = _plain(getattr(analysis, part))
    return record


def _plain(value):
    if dataclasses.is_dataclass(value):
        return {f.name: _plain(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if hasattr(value, "item"):  # numpy scalars
        return value.item()
    return value
