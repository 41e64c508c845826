"""The phase-error study of seed 003 ch. 2 (stage `phase`): inputs, the study and its facts.

``build_inputs`` types the configuration block (and the printed Table I widths that the search
over its formulations is held against); ``run`` computes every table, curve and check of the
stage from :mod:`lss.phase_study` and the facts the ledger's and notes' words are filled from.
``requirements`` is the surface-accuracy study of sec. 6, a rule of its own. No file I/O, no
LaTeX, no plotting.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, fields, replace
from decimal import ROUND_DOWN, Decimal

import numpy as np

from lss import phase_study
from pipeline.io import snap_round_off
from pipeline.scoring import printed_decimal, rounds_to_printed
from studies.phase_keys import REQUIREMENT_KEYS

# The exact half-power point among the searched formulations (lss.phase_study's key of it).
EXACT_HALF_POWER = "exact"


@dataclass(frozen=True)
class PhaseInputs:
    settings: phase_study.PhaseSettings
    # Table I's half-power widths as printed, by taper p (the search is held against them)
    printed_widths: Mapping[int, str]


@dataclass(frozen=True)
class WidthSearch:
    """Table I's half-power widths under each formulation and reading rule, against print."""

    rows: list[dict]  # formulation, p, width_lambda_over_d
    printed: dict[int, str]  # the printed widths, by taper p
    printed_p: list[int]  # the tapers whose width is printed
    outcomes: list[dict]  # formulation, rule ("rounded" or "truncated"), hits (p reproduced)
    whole_column: list[dict]  # the outcomes that give every printed width
    exact_cut_misses: list[int]  # p whose exact width cut off misses the print
    uniform_truncated: bool  # the exact uniform width cut off gives its print
    uniform_explained: bool  # ... and no formulation gives the whole column


@dataclass(frozen=True)
class PhaseResults:
    settings: phase_study.PhaseSettings
    table_one: list[dict]
    uniform: dict  # the Table I row of the uniform aperture (p = 0)
    width_search: WidthSearch
    patterns: list[dict]
    accuracy: list[dict]
    mainlobe: list[dict]
    losses: list[dict]
    sidelobes: list[dict]
    array: list[dict]
    array_checks: dict
    ruze: list[dict]
    ruze_summary: list[dict]
    equation_checks: dict
    spherical: list[dict]
    phase50: float  # rms phase (rad) of the lambda/50 surface
    phase16: float  # rms phase (rad) of the lambda/16 surface
    ruze50: float  # e^(-rms^2) at lambda/50
    overall50: dict[str, float]  # side-lobe increments (linear) of the overall errors at lambda/50
    local16: dict[str, float]  # local random-error side-lobe increment at lambda/16
    distribution16: dict[str, float]
    worst_overall: str  # the overall error type with the largest increment (scallop aside)
    facts: dict


def settings_from_block(block: Mapping) -> phase_study.PhaseSettings:
    """The study's settings from the `phase` configuration block (lists as tuples)."""
    values = {}
    for field in fields(phase_study.PhaseSettings):
        value = block[field.name]
        if field.name == "cases":
            value = {name: phase_study.CaseShape(**shape) for name, shape in value.items()}
        elif isinstance(value, list):
            value = tuple(value)
        values[field.name] = value
    return phase_study.PhaseSettings(**values)


def limits_from_block(block: Mapping) -> phase_study.RequirementLimits:
    limits = {name: block[key] for key, name in REQUIREMENT_KEYS.items()}
    limits["gain_loss_db"] = tuple(limits["gain_loss_db"])
    return phase_study.RequirementLimits(**limits)


def build_inputs(block: Mapping, printed: Mapping[str, str]) -> PhaseInputs:
    """Inputs from the configuration block and the published values as printed (by id)."""
    settings = settings_from_block(block)
    widths = {
        p: printed[f"t1-hpw-p{p}"]
        for p in settings.table_illumination_p
        if f"t1-hpw-p{p}" in printed
    }
    return PhaseInputs(settings, widths)


def truncates_to_printed(value: float, text: str) -> bool:
    """True when ``value`` cut off (not rounded) at the printed number's last digit equals it."""
    target = printed_decimal(text)
    quantum = Decimal(1).scaleb(target.as_tuple().exponent)
    return Decimal(repr(float(value))).quantize(quantum, rounding=ROUND_DOWN) == target


READING_RULES: dict[str, Callable[[float, str], bool]] = {
    "rounded": rounds_to_printed,
    "truncated": truncates_to_printed,
}


def width_search(rows: list[dict], printed: Mapping[int, str], uniform_width: float) -> WidthSearch:
    """Which formulation and reading rule give which printed half-power widths of Table I.

    The uniform row is explained as a cut-off last digit while no formulation gives the whole
    column and its exact width cut off at the printed digits is the print.
    """
    outcomes = []
    for name in dict.fromkeys(r["formulation"] for r in rows):
        group = [r for r in rows if r["formulation"] == name]
        for rule, agrees in READING_RULES.items():
            hits = [
                int(r["p"])
                for r in group
                if r["p"] in printed and agrees(r["width_lambda_over_d"], printed[r["p"]])
            ]
            outcomes.append({"formulation": name, "rule": rule, "hits": hits})
    whole = [o for o in outcomes if len(o["hits"]) == len(printed)]
    exact_cut = next(
        o["hits"]
        for o in outcomes
        if o["formulation"] == EXACT_HALF_POWER and o["rule"] == "truncated"
    )
    truncated = 0 in printed and truncates_to_printed(uniform_width, printed[0])
    return WidthSearch(
        rows=rows,
        printed=dict(printed),
        printed_p=list(printed),
        outcomes=outcomes,
        whole_column=whole,
        exact_cut_misses=[p for p in printed if p not in exact_cut],
        uniform_truncated=truncated,
        uniform_explained=not whole and truncated,
    )


def db_down(value: float) -> float:
    """dB below the reference of a linear ratio (of its size: a decrease counts as its size)."""
    return -10.0 * math.log10(abs(value))


def _losses_at(losses: list[dict], rms: float, column: str) -> tuple[float, float]:
    values = [r[column] for r in losses if r["rms_rad"] == rms]
    return min(values), max(values)


def run(inputs: PhaseInputs) -> PhaseResults:
    """Every table, curve and check of the stage, and the facts its words are filled from."""
    settings = inputs.settings
    table = phase_study.table_one(settings)
    uniform = phase_study.table_one(replace(settings, table_illumination_p=(0,)))[0]
    search = width_search(
        phase_study.half_power_width_search(settings),
        inputs.printed_widths,
        uniform["half_power_width_lambda_over_d"],
    )
    patterns = phase_study.pattern_curves(settings)
    # gains relative to the ideal on-axis gain (1): an exact zero comes out as round-off
    gains = snap_round_off(np.array([r["gain"] for r in patterns], dtype=float), 1.0)
    patterns = [{**r, "gain": float(g)} for r, g in zip(patterns, gains, strict=True)]
    checks = phase_study.array_checks(settings)
    # relative powers (of size 1) of the element sum against the closed form: round-off is zero
    checks["checkerboard_max_abs_difference"] = snap_round_off(
        checks["checkerboard_max_abs_difference"], 1.0
    )
    ruze = phase_study.ruze_study(settings)
    summary = phase_study.ruze_summary(ruze, settings.ruze_wide_angle_u)
    phase50, phase16 = phase_study.surface_phases(settings)
    overall50 = phase_study.overall_sidelobe_at(settings, phase50)
    local16 = phase_study.local_sidelobe_at(settings, phase16)
    losses = phase_study.surface_losses(settings)
    results = dict(
        settings=settings,
        table_one=table,
        uniform=uniform,
        width_search=search,
        patterns=patterns,
        accuracy=phase_study.expansion_accuracy(settings),
        mainlobe=phase_study.mainlobe_curves(settings),
        losses=losses,
        sidelobes=phase_study.sidelobe_curves(settings),
        array=phase_study.array_curves(settings),
        array_checks=checks,
        ruze=ruze,
        ruze_summary=summary,
        equation_checks=phase_study.equation_checks(settings),
        spherical=phase_study.spherical_eq37_check(settings),
        phase50=phase50,
        phase16=phase16,
        ruze50=float(np.exp(-(phase50**2))),
        overall50=overall50,
        local16=local16,
        distribution16=phase_study.distribution_check(phase16),
        worst_overall=max((k for k in overall50 if k != "scallop"), key=lambda k: overall50[k]),
    )
    return PhaseResults(**results, facts=facts(results))


def facts(results: Mapping) -> dict:
    """The computed numbers the ledger's and notes' templates are filled from."""
    checks, eqs = results["array_checks"], results["equation_checks"]
    losses, phase50, phase16 = results["losses"], results["phase50"], results["phase16"]
    search = results["width_search"]
    monte_carlo = checks["monte_carlo"]
    return {
        "settings": results["settings"],
        "uniform": results["uniform"],
        "width_search": search,
        "eqs": eqs,
        "eq51_axis_ratio": eqs["eq51"]["printed"][0] / eqs["eq51"]["corrected"][0],
        "checks": checks,
        "max_z": max(abs(m["z_score"]) for m in monte_carlo),
        "monte_carlo_angles": len(monte_carlo),
        "phase50": phase50,
        "phase16": phase16,
        "loss50_ruze_pct": 100 * (1 - results["ruze50"]),
        "loss50_exact_pct": _losses_at(losses, phase50, "loss_exact_pct"),
        "loss16_exact_pct": _losses_at(losses, phase16, "loss_exact_pct"),
        "loss16_spencer_pct": 100 * phase16**2,
        "spherical": results["spherical"],
        "overall50": [
            {"name": name, "db_down": db_down(value), "decrease": value < 0}
            for name, value in sorted(results["overall50"].items())
        ],
        "worst_overall": results["worst_overall"],
        "local16_eq68_db": db_down(results["local16"]["eq68"]),
        "distribution16": results["distribution16"],
        "ruze_wide": sorted(results["ruze_summary"], key=lambda r: (r["c_over_d"], r["rms_rad"])),
    }


def requirements(
    settings: phase_study.PhaseSettings, limits: phase_study.RequirementLimits
) -> list[dict]:
    """The largest surface rms (in wavelengths) that keeps each loss and side-lobe limit."""
    return phase_study.surface_requirements(settings, limits)
