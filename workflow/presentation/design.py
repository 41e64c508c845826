"""What the design part shows: its tables, declared as data, and its macros and switches.

Both tables set the design beside the source's design, from the two analysis records
(:func:`studies.design.as_record`): the inputs, marking those that differ, and the headline
results with their ratio. The macros carry every number of paper/sections/design.tex; the
switches are the computed conclusions the section words (``\\ifDesign...``).
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from pipeline import latex

# A key's unit, from its name's suffix (config/README.md: the unit is in the key name).
UNIT_SUFFIXES = (
    ("_kg_per_m3", "kg/m^3"),
    ("_kg_per_m", "kg/m"),
    ("_rev_per_hr", "rev/hr"),
    ("_hz", "Hz"),
    ("_pa", "Pa"),
    ("_deg", "deg"),
    ("_days", "day"),
    ("_years", "yr"),
    ("_ft", "ft"),
    ("_km", "km"),
    ("_n", "N"),
    ("_m", "m"),
    ("_1", "1"),
)
# Significant digits of the numbers the tables and macros print.
TABLE_DIGITS = 4


def unit_of(key: str) -> str:
    """The unit a key's name states ("" for a choice such as ``construction``)."""
    for suffix, unit in UNIT_SUFFIXES:
        if key.endswith(suffix):
            return unit
    return ""


@dataclass(frozen=True)
class Headline:
    """One headline result: its label in the table, unit, where it sits in an analysis
    record (dotted), and the macro that carries the design's value into the prose."""

    label: str
    unit: str
    path: str
    macro: str


HEADLINE: tuple[Headline, ...] = (
    Headline("stick mass, with its elements", "kg", "structure.stick_mass_kg", "StickMass"),
    Headline(
        "stick diameter (tube) or width (truss)", "m", "structure.stick_width_m", "StickWidth"
    ),
    Headline(
        "accuracy margin at the stick's own mass",
        "1",
        "structure.accuracy_margin_1",
        "AchievedMargin",
    ),
    Headline("design load, stick", "N", "structure.design_stick_load_n", "StickLoad"),
    Headline("design load, cross member", "N", "structure.design_cross_load_n", "CrossLoad"),
    Headline("design load, diagonal", "N", "structure.design_diagonal_load_n", "DiagonalLoad"),
    Headline(
        "load factor the exact envelope needs",
        "1",
        "structure.required_load_factor_1",
        "RequiredLoadFactor",
    ),
    Headline("cross member mass", "kg", "structure.cross_member_mass_kg", "CrossMemberMass"),
    Headline(
        "diagonal member mass", "kg", "structure.diagonal_member_mass_kg", "DiagonalMemberMass"
    ),
    Headline("cord diameter", "mm", "structure.cord_diameter_m", "CordDiameter"),
    Headline("support truss mass", "kg", "structure.support_truss_mass_kg", "SupportTrussMass"),
    Headline("structure mass", "kg", "structure.total_structure_mass_kg", "StructureMass"),
    Headline(
        "first structural frequency, at rest",
        "Hz",
        "vibration.first_structural_hz_at_rest",
        "FirstStructuralHz",
    ),
    Headline(
        "first structural frequency, spinning",
        "Hz",
        "vibration.first_structural_hz_spinning",
        "FirstStructuralSpinningHz",
    ),
    Headline("stick segment fundamental", "Hz", "vibration.stick_f1_hz", "StickFundamentalHz"),
    Headline("cross member fundamental", "Hz", "vibration.cross_f1_hz", "CrossFundamentalHz"),
    Headline("diagonal fundamental", "Hz", "vibration.diagonal_f1_hz", "DiagonalFundamentalHz"),
    Headline("cord fundamental, spinning", "Hz", "vibration.cord_f1_hz", "CordFundamentalHz"),
    Headline(
        "meteoroid fractures expected over the life",
        "1",
        "meteoroids.expected_fractures_1",
        "ExpectedFractures",
    ),
    Headline(
        "probability of at least one fracture",
        "1",
        "meteoroids.fracture_probability_1",
        "FractureProbability",
    ),
    Headline(
        "spin-axis drift between adjustments", "deg", "pointing.drift_per_interval_deg", "Drift"
    ),
    Headline("pointing budget between adjustments", "deg", "pointing.budget_deg", "PointingBudget"),
    Headline(
        "boom tip deflection, worst case", "ft", "booms.worst_tip_normal_ft", "BoomTipDeflection"
    ),
    Headline(
        "smallest V half-angle, Sun on",
        "deg",
        "booms.smallest_half_angle_deg",
        "BoomSmallestHalfAngle",
    ),
    Headline("share of the V half-angle kept", "1", "booms.half_angle_kept_1", "BoomRetained"),
)
# Units a headline shows in other than the record's SI (the record's unit, the factor to it).
SHOWN_IN = {"mm": 1e3}


def value_at(record: Mapping[str, Any], path: str):
    node: Any = record
    for part in path.split("."):
        node = node[part]
    return node


def shown(record: Mapping, row: Headline):
    """A headline's value in the unit it is shown in."""
    value = value_at(record, row.path)
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return value * SHOWN_IN.get(row.unit, 1.0)
    return value


def _number(value) -> str:
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, (int, float)):
        return latex.number_tex(f"{value:.{TABLE_DIGITS}g}")
    return rf"\texttt{{{latex.escape(str(value))}}}"


INPUT_COLUMNS = ("input", "unit", "source", "design", "differs")
HEADLINE_COLUMNS = ("result", "unit", "source", "design", "ratio")


def inputs_rows(record: Mapping, source: Mapping) -> list[dict]:
    rows = []
    for key, value in record["inputs"].items():
        theirs = source["inputs"][key]
        rows.append(
            {
                "input": key,
                "unit": unit_of(key),
                "source": theirs,
                "design": value,
                "differs": value != theirs,
            }
        )
    return rows


def headline_rows(record: Mapping, source: Mapping) -> list[dict]:
    rows = []
    for row in HEADLINE:
        ours, theirs = shown(record, row), shown(source, row)
        ratio = (
            ours / theirs
            if isinstance(ours, (int, float))
            and not isinstance(ours, bool)
            and isinstance(theirs, (int, float))
            and theirs != 0
            else math.nan
        )
        rows.append(
            {
                "result": row.label,
                "unit": row.unit,
                "source": theirs,
                "design": ours,
                "ratio": ratio,
            }
        )
    return rows


def tables(record: Mapping, source: Mapping) -> dict[str, list[dict]]:
    """Each table's rows (the CSV and the LaTeX body are written from them)."""
    return {"inputs": inputs_rows(record, source), "headline": headline_rows(record, source)}


def _unit_cell(unit: str) -> str:
    return latex.unit_tex(unit) if unit else ""


TABLES = {
    "inputs": latex.Table(
        columns=INPUT_COLUMNS,
        align="llllc",
        headers={
            "input": "input",
            "unit": "unit",
            "source": "source's design",
            "design": "this design",
            "differs": "",
        },
        formats={
            "input": lambda key: rf"\texttt{{{latex.escape(key)}}}",
            "unit": _unit_cell,
            "source": _number,
            "design": _number,
            "differs": lambda differs: r"\(\ast\)" if differs else "",
        },
    ),
    "headline": latex.Table(
        columns=HEADLINE_COLUMNS,
        align="llrrr",
        headers={
            "result": "result",
            "unit": "unit",
            "source": "source's design",
            "design": "this design",
            "ratio": "ratio",
        },
        formats={
            "result": latex.escape,
            "unit": _unit_cell,
            "source": _number,
            "design": _number,
            "ratio": lambda r: "--" if not math.isfinite(r) else _number(r),
        },
    ),
}


def camel(key: str) -> str:
    """``stick_length_m`` -> ``StickLength``: a key's words, without its unit suffix, as a
    macro name (letters only)."""
    for suffix, _ in UNIT_SUFFIXES:
        if key.endswith(suffix):
            key = key[: -len(suffix)]
            break
    return "".join(part.capitalize() for part in re.split(r"[_\d]+", key) if part)


def input_macros(record: Mapping) -> dict[str, object]:
    """``In<Section><Key>`` for every input: the design's value, a number or a name."""
    values: dict[str, object] = {}
    for key, value in record["inputs"].items():
        section, name = key.split(".")
        values["In" + camel(section) + camel(name)] = (
            value if isinstance(value, (int, float)) else rf"\texttt{{{latex.escape(value)}}}"
        )
    return values


def differing_inputs(record: Mapping, source: Mapping) -> list[str]:
    return [k for k, v in record["inputs"].items() if source["inputs"][k] != v]


# The probability above which the section calls a meteoroid fracture more likely than not.
LIKELY_1 = 0.5


def macros(record: Mapping, source: Mapping) -> tuple[dict[str, object], dict[str, bool]]:
    """The section's numbers (``\\Design<Name>``) and conclusions (``\\ifDesign<Name>``)."""
    differing = differing_inputs(record, source)
    structure, vibration = record["structure"], record["vibration"]
    inputs = record["inputs"]
    spin_hz = inputs["spin.spin_rate_rev_per_hr"] / 3600.0
    values: dict[str, object] = {
        "Name": latex.escape(record["name"]),
        "InputCount": len(inputs),
        "DifferingInputs": len(differing),
        "Radius": vibration["radius_m"],
        "SegmentCount": structure["stick_segments"],
        "FrequencyGHz": inputs["antenna.wave_frequency_hz"] / 1e9,
        "FrequencyOverSpin": vibration["first_structural_hz_spinning"] / spin_hz,
        "BoomRetainedRequired": record["booms"]["required_half_angle_kept_1"],
        "UnstableMembers": latex.escape(", ".join(vibration["members_unstable_spinning"])),
        **input_macros(record),
        **{row.macro: shown(record, row) for row in HEADLINE},
    }
    switches = {
        "IsSource": not differing,
        "MeetsAccuracy": structure["accuracy_margin_1"] >= inputs["stick.load_margin_1"],
        "LoadFactorEnough": bool(structure["load_factor_sufficient"]),
        "MeetsPointing": bool(record["pointing"]["meets_pointing_budget"]),
        "FractureLikely": record["meteoroids"]["fracture_probability_1"] > LIKELY_1,
        "BoomsKeepV": bool(record["booms"]["v_angle_retained"]),
        "MembersStableSpinning": bool(vibration["members_stable_spinning"]),
    }
    return values, switches
