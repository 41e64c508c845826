"""Flatley's booms (seed 001): the Figure 23 cases, Appendix A, sweeps, checks and searches.

:func:`build_inputs` reads the ``booms`` block (the source's boom, orbit, sun cases and the
numerical settings, through the design part's own conversion, ``studies.design_booms``) and
the printed figure of case a; :func:`run` solves every case and study of the stage and returns
:class:`BoomsResults`: the table rows (in the units their columns name), the solutions the
figures draw, the numbers the macros and the headline quote, and ``facts``, the computed
numbers the ledger's and notes' words (``paper/ledger/booms.yaml``, ``paper/notes/booms.yaml``)
are filled from.

The solves are independent of one another: :func:`tasks` lists them, and :func:`run` hands
them to a ``runner`` (in turn by default; the adapter passes one that runs them side by side).
One case's rows and cross-checks, and the sweeps of one case, are ``studies.booms_cases``.
No file I/O, no LaTeX, no plotting; the physics is ``lss.booms`` and ``lss.booms_study``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from functools import partial
from typing import Any

import numpy as np

from lss import booms
from lss import booms_study as case_study
from lss.booms_stability import (
    EXPONENT_PRECISION,
    search_equilibria,
)
from lss.errors import SolverError
from lss.units import to_si
from pipeline.io import resolve
from pipeline.scoring import rounds_to_printed
from studies import design_booms
from studies.booms_cases import (
    LEAD_BOOM,
    SWEPT,
    analyse_case,
    deg,
    ft,
    sweep_rows,
    to_design_unit,
)


@dataclass(frozen=True)
class SweepSettings:
    """The figure sweeps and the load branch of boom 1."""

    cases: tuple[str, ...]
    grids: Mapping[str, tuple[float, ...]]  # design field -> values (SI)
    tolerance: float  # solve_bvp tolerance inside the sweeps
    load_factors: tuple[float, ...]  # every load times these, ascending
    load_factor_bracket: tuple[float, float]
    load_factor_range: list  # the configured range, as quoted in the ledger
    altitude_range_km: list  # the swept altitudes' configured range, as quoted in the ledger


@dataclass(frozen=True)
class EquilibriumSearch:
    """Newton on the rigid-link model from curled shapes theta0 + c s/l + b (s/l)^2."""

    links: int
    curls_rad: tuple[float, ...]
    curl_range_rad: tuple[float, float]
    bends_rad: tuple[float, ...]
    distinct_m: float  # tips closer than this are one equilibrium


@dataclass(frozen=True)
class BoomsInputs:
    design: case_study.Design
    solver: case_study.SolverSettings
    cases: tuple[case_study.SunCase, ...]  # Figure 23, in the configuration's order
    example_case: str  # Appendix A's case
    opposite_sun_angle_deg: float  # the sun across the y-axis from cases d, e
    sweeps: SweepSettings
    search: EquilibriumSearch
    linear_error_threshold: float  # the overstatement that ends the linear analysis
    printed_case_a_tip: str  # the note's "about 150 feet", as printed
    statement_search_altitude_km: list  # bracket of the altitude giving the printed figure
    statement_round_step_ft: float  # the step of the note's round figures
    note_constant_digits: int  # digits the note rounds A, B, C to
    note_gravity_ft_per_s2: float  # the note's weight-to-mass g
    standard_gravity_m_per_s2: float
    low_altitude_statement: float  # the number of the "2000-foot altitude"

    @property
    def case_map(self) -> dict[str, case_study.SunCase]:
        return {case.name: case for case in self.cases}

    @property
    def statement_ft(self) -> float:
        return float(self.printed_case_a_tip)

    @property
    def lead_root_angle_rad(self) -> float:
        return booms.root_angles_rad(self.design.half_angle_rad)[LEAD_BOOM]


def build_inputs(block: Mapping[str, Any], printed_case_a_tip: str) -> BoomsInputs:
    """:class:`BoomsInputs` of the ``booms`` block and the printed figure of case a."""
    settings = design_booms.settings_from_block(block)
    design = design_booms.study_design(design_booms.source_booms(block), settings)
    sweeps = block["sweeps"]
    points = sweeps["points"]
    grids = {
        field: tuple(
            to_design_unit(float(value), unit, si_unit)
            for value in np.linspace(*sweeps[key], points)
        )
        for field, (key, unit, si_unit) in SWEPT.items()
    }
    search = block["equilibrium_search"]
    return BoomsInputs(
        design=design,
        solver=settings.solver,
        cases=settings.cases,
        example_case=block["linear_example_case"],
        opposite_sun_angle_deg=block["opposite_sun_angle_deg"],
        sweeps=SweepSettings(
            cases=tuple(sweeps["cases"]),
            grids=grids,
            tolerance=sweeps["sweep_tolerance"],
            load_factors=tuple(
                float(v) for v in np.geomspace(*sweeps["load_factor"], sweeps["load_points"])
            ),
            load_factor_bracket=tuple(sweeps["load_factor"]),
            load_factor_range=list(sweeps["load_factor"]),
            altitude_range_km=list(sweeps["altitude_km"]),
        ),
        search=EquilibriumSearch(
            links=search["links"],
            curls_rad=tuple(
                float(v) for v in np.linspace(*search["curl_range_rad"], search["curl_points"])
            ),
            curl_range_rad=tuple(search["curl_range_rad"]),
            bends_rad=tuple(search["bends_rad"]),
            distinct_m=to_si(search["distinct_ft"], "ft", "m"),
        ),
        linear_error_threshold=block["linear_error_threshold_1"],
        printed_case_a_tip=printed_case_a_tip,
        statement_search_altitude_km=list(block["statement_search_altitude_km"]),
        statement_round_step_ft=block["statement_round_step_ft"],
        note_constant_digits=block["note_constant_digits"],
        note_gravity_ft_per_s2=block["note_gravity_ft_per_s2"],
        standard_gravity_m_per_s2=block["standard_gravity_m_per_s2"],
        low_altitude_statement=block["low_altitude_statement"],
    )


def _optional(search: Callable, *args):
    """A bracketed root search, or None when the bracket holds no root (reported as such)."""
    try:
        return search(*args)
    except SolverError:
        return None


# --- the solves ----------------------------------------------------------------------------


def opposite_case(inputs: BoomsInputs) -> case_study.SunCase:
    """Case d with the sun across the y-axis (alpha = 180 deg): which side opens the upper V."""
    return replace(
        inputs.case_map["d"],
        name="d180",
        sun_angle_rad=math.radians(inputs.opposite_sun_angle_deg),
    )


def low_altitude_m(inputs: BoomsInputs, unit: str) -> float:
    """The "2000-foot altitude" read with ``unit`` (km or ft)."""
    return to_si(inputs.low_altitude_statement, unit, "m")


LOW_ALTITUDE_UNITS = ("km", "ft")


def tasks(inputs: BoomsInputs) -> dict[str, Callable[[], object]]:
    """Every solve of the stage by name; each is independent of the others."""
    design, settings, cases = inputs.design, inputs.solver, inputs.case_map
    example = cases[inputs.example_case]
    root_angle = inputs.lead_root_angle_rad
    sweeps = inputs.sweeps
    jobs: dict[str, Callable[[], object]] = {
        f"case {name}": partial(analyse_case, design, name, case, settings)
        for name, case in cases.items()
    }
    jobs["opposite sun case"] = partial(
        case_study.solve_case, design, opposite_case(inputs), settings
    )
    # Limits of the linear analysis and stability along the load branch of boom 1.
    jobs["load branch"] = partial(
        case_study.load_branch,
        design,
        example,
        LEAD_BOOM,
        np.asarray(sweeps.load_factors),
        settings,
    )
    jobs["linear-error load factor"] = partial(
        _optional,
        case_study.linear_error_factor,
        design,
        example,
        LEAD_BOOM,
        inputs.linear_error_threshold,
        sweeps.load_factor_bracket,
        settings,
    )
    # Sweeps of the figures (coarser tolerance, warm-started).
    sweep_settings = replace(settings, tolerance=sweeps.tolerance)
    for name in sweeps.cases:
        jobs[f"sweeps of case {name}"] = partial(
            sweep_rows, design, cases[name], sweeps.grids, sweep_settings
        )
    # Case a against the note's "about 150 feet".
    jobs["altitude of the 150 ft statement"] = partial(
        _optional,
        case_study.altitude_for_deflection,
        design,
        cases["a"],
        LEAD_BOOM,
        to_si(inputs.statement_ft, "ft", "m"),
        [to_si(v, "km", "m") for v in inputs.statement_search_altitude_km],
        settings,
    )
    jobs["readings of case a"] = partial(
        case_study.tip_readings_m, design, cases["a"], LEAD_BOOM, settings
    )
    # The "2000-foot altitude" of the RESULTS text, read literally and as 2000 km.
    for unit in LOW_ALTITUDE_UNITS:
        low_environment = case_study.environment(
            replace(design, altitude_m=low_altitude_m(inputs, unit)), cases["a"]
        )
        jobs[f"case a at {inputs.low_altitude_statement:g} {unit}"] = partial(
            booms.solve_boom, design.boom, low_environment, root_angle, **settings.bvp_kwargs()
        )
    # Other equilibria: Newton on the rigid-link model from a family of curled shapes.
    search = inputs.search
    for name, case in cases.items():
        jobs[f"equilibria of case {name}"] = partial(
            search_equilibria,
            design.boom,
            case_study.environment(design, case),
            root_angle,
            search.links,
            np.asarray(search.curls_rad),
            list(search.bends_rad),
            search.distinct_m,
        )
    return jobs


def run_in_turn(jobs: Sequence[tuple[str, Callable[[], object]]]) -> list:
    """Call each ``(name, function)`` in turn; the results in order."""
    return [function() for _, function in jobs]


# --- the results ---------------------------------------------------------------------------


@dataclass(frozen=True)
class BoomsResults:
    inputs: BoomsInputs
    case_results: dict[str, case_study.CaseResult]
    opposite_result: case_study.CaseResult
    boom_rows: list[dict]
    case_rows: list[dict]
    check_rows: list[dict]
    appendix_rows: list[dict]
    sweep_rows: list[dict]
    branch: list[case_study.LoadPoint]
    branch_rows: list[dict]
    search_rows: list[dict]
    omega_sq_per_s2: float
    gravity_parameter: float  # 3 rho omega^2 l^4 / EI of the example case
    linear: booms.LinearTip  # Appendix A, unrounded constants
    linear_note: booms.LinearTip  # Appendix A, constants rounded as the note prints them
    constants_source_units: tuple[float, float, float]  # A (lbf/ft), B (lbf/ft^2), C (1/ft)
    elastica_tip_m: float  # boom 1 normal tip deflection of the example case
    linear_error_factor: float | None  # load factor of the threshold overstatement
    case_a_normal_m: float
    case_a_axial_m: float
    statement_altitude_m: float | None  # where case a deflects as the note prints
    nearest_reading_gap_ft: float
    low_altitude_tip_m: dict[str, float]  # "km" / "ft" reading -> boom 1 normal tip
    low_altitude_omega_sq: dict[str, float]
    facts: dict


def appendix_rows(
    omega_sq: float,
    constants: tuple[float, float, float],
    linear: booms.LinearTip,
    linear_note: booms.LinearTip,
    elastica_tip_m: float,
) -> list[dict]:
    """Appendix A's linear analysis of boom 1, recomputed, against the elastica."""
    solar, gravity, thermal = constants
    return [
        {"quantity": "omega^2 (Eq A9)", "unit": "1/s^2", "value": omega_sq},
        {"quantity": "A (solar pressure)", "unit": "lb/ft", "value": solar},
        {"quantity": "B (gravity gradient)", "unit": "lb/ft^2", "value": gravity},
        {"quantity": "C (thermal)", "unit": "1/ft", "value": thermal},
        {"quantity": "solar term", "unit": "ft", "value": ft(linear.solar_term_m)},
        {"quantity": "gravity-gradient term", "unit": "ft", "value": ft(linear.gravity_term_m)},
        {"quantity": "thermal term", "unit": "ft", "value": ft(linear.thermal_term_m)},
        {"quantity": "linear tip deflection eta(l)", "unit": "ft", "value": ft(linear.total_m)},
        {
            "quantity": "eta(l) with A, B, C as the note rounds them",
            "unit": "ft",
            "value": ft(linear_note.total_m),
        },
        {
            "quantity": "elastica tip deflection (same case)",
            "unit": "ft",
            "value": ft(elastica_tip_m),
        },
        {"quantity": "linear / elastica", "unit": "1", "value": linear.total_m / elastica_tip_m},
    ]


def note_constants(
    constants: tuple[float, float, float], digits: int
) -> tuple[float, float, float]:
    """A, B and C rounded to ``digits`` significant digits, as the note prints them."""
    solar, gravity, thermal = (float(f"{v:.{digits - 1}e}") for v in constants)
    return solar, gravity, thermal


@dataclass(frozen=True)
class AppendixA:
    """Appendix A's linear analysis of boom 1 in the example case, and its elastica tip."""

    omega_sq_per_s2: float  # Eq A9
    gravity_parameter: float  # 3 rho omega^2 l^4 / EI
    constants_source_units: tuple[float, float, float]  # A (lbf/ft), B (lbf/ft^2), C (1/ft)
    note_constants: tuple[float, float, float]  # the same, rounded as the note prints them
    linear: booms.LinearTip  # Eq A8 from the unrounded constants
    linear_note: booms.LinearTip  # Eq A8 from the rounded constants: the note's arithmetic
    elastica_tip_m: float  # boom 1 normal tip deflection of the same case, elastica


def appendix_a(inputs: BoomsInputs, elastica_tip_m: float) -> AppendixA:
    """The linear analysis of boom 1 in the configured example case (no solve: the elastica's
    tip of the same boom is given)."""
    design = inputs.design
    environment = case_study.environment(design, inputs.case_map[inputs.example_case])
    linear = booms.linear_tip(design.boom, environment, inputs.lead_root_angle_rad)
    constants = (
        to_si(linear.solar_load_n_per_m, "N/m", "lbf/ft"),
        to_si(linear.gravity_load_gradient_n_per_m2, "N/m**2", "lbf/ft**2"),
        to_si(linear.thermal_curvature_per_m, "1/m", "1/ft"),
    )
    # The note's arithmetic: Eq A8 from A, B and C rounded as it prints them (source units).
    rounded = note_constants(constants, inputs.note_constant_digits)
    linear_note = booms.linear_tip_from_constants(
        design.boom,
        to_si(rounded[0], "lbf/ft", "N/m"),
        to_si(rounded[1], "lbf/ft**2", "N/m**2"),
        to_si(rounded[2], "1/ft", "1/m"),
    )
    return AppendixA(
        omega_sq_per_s2=design.orbit_rate_rad_s**2,
        gravity_parameter=booms.gravity_parameter(design.boom, environment),
        constants_source_units=constants,
        note_constants=rounded,
        linear=linear,
        linear_note=linear_note,
        elastica_tip_m=elastica_tip_m,
    )


def search_row(name: str, found, lead_tip) -> dict:
    return {
        "case": name,
        "starts": found.starts,
        "converged": found.converged,
        "distinct": len(found.equilibria),
        "stable": sum(eq.stable for eq in found.equilibria),
        "branch_tip_gap_ft": min(ft(math.dist(eq.tip, lead_tip)) for eq in found.equilibria)
        if found.equilibria
        else float("nan"),
    }


def run(inputs: BoomsInputs, runner: Callable = run_in_turn) -> BoomsResults:
    """Every solve of :func:`tasks` (through ``runner``) and the stage's results from them."""
    jobs = tasks(inputs)
    done = dict(zip(jobs, runner(list(jobs.items())), strict=True))
    design, cases = inputs.design, inputs.case_map
    example = cases[inputs.example_case]
    analysed = {name: done[f"case {name}"] for name in cases}
    results = {name: case.result for name, case in analysed.items()}

    elastica_tip_m = results[example.name].solutions[LEAD_BOOM].tip_deflection_m()[0]
    appendix = appendix_a(inputs, elastica_tip_m)
    linear, linear_note = appendix.linear, appendix.linear_note
    constants, rounded = appendix.constants_source_units, appendix.note_constants
    omega_sq, gravity_parameter = appendix.omega_sq_per_s2, appendix.gravity_parameter

    branch = done["load branch"]
    branch_rows = [
        {
            **point.__dict__,
            "lowest_frequency_ratio": resolve(point.lowest_frequency_ratio, EXPONENT_PRECISION),
        }
        for point in branch
    ]

    case_a_normal, case_a_axial = results["a"].solutions[LEAD_BOOM].tip_deflection_m()
    # The quoted figure against every plausible reading of "tip deflection"; the entry explains
    # the row only while the nearest reading lies within the round figure's half step.
    readings_ft = {k: ft(v) for k, v in done["readings of case a"].items()}
    low_tip, low_omega_sq = {}, {}
    for unit in LOW_ALTITUDE_UNITS:
        solution = done[f"case a at {inputs.low_altitude_statement:g} {unit}"]
        low_tip[unit] = solution.tip_deflection_m()[0]
        low_omega_sq[unit] = booms.orbit_rate_squared(
            design.surface_gravity_m_s2, design.earth_radius_m, low_altitude_m(inputs, unit)
        )
    search_rows = [
        search_row(name, done[f"equilibria of case {name}"], results[name].solutions[LEAD_BOOM].tip)
        for name in cases
    ]
    check_rows = [case.check_row for case in analysed.values()]
    linear_factor = done["linear-error load factor"]
    statement_altitude = done["altitude of the 150 ft statement"]
    opposite_result = done["opposite sun case"]
    stage_facts = facts(
        inputs,
        results,
        opposite_result,
        check_rows,
        linear,
        linear_note,
        constants,
        rounded,
        elastica_tip_m,
        gravity_parameter,
        linear_factor,
        (case_a_normal, case_a_axial),
        statement_altitude,
        readings_ft,
        low_tip,
        low_omega_sq,
    )
    return BoomsResults(
        inputs=inputs,
        case_results=results,
        opposite_result=opposite_result,
        boom_rows=[row for case in analysed.values() for row in case.boom_rows],
        case_rows=[case.case_row for case in analysed.values()],
        check_rows=check_rows,
        appendix_rows=appendix_rows(omega_sq, constants, linear, linear_note, elastica_tip_m),
        sweep_rows=[row for name in inputs.sweeps.cases for row in done[f"sweeps of case {name}"]],
        branch=branch,
        branch_rows=branch_rows,
        search_rows=search_rows,
        omega_sq_per_s2=omega_sq,
        gravity_parameter=gravity_parameter,
        linear=linear,
        linear_note=linear_note,
        constants_source_units=constants,
        elastica_tip_m=elastica_tip_m,
        linear_error_factor=linear_factor,
        case_a_normal_m=case_a_normal,
        case_a_axial_m=case_a_axial,
        statement_altitude_m=statement_altitude,
        nearest_reading_gap_ft=stage_facts["nearest_reading_gap_ft"],
        low_altitude_tip_m=low_tip,
        low_altitude_omega_sq=low_omega_sq,
        facts=stage_facts,
    )


def facts(
    inputs: BoomsInputs,
    results: Mapping[str, case_study.CaseResult],
    opposite_result: case_study.CaseResult,
    check_rows: Sequence[Mapping],
    linear: booms.LinearTip,
    linear_note: booms.LinearTip,
    constants: tuple[float, float, float],
    rounded: tuple[float, float, float],
    elastica_tip_m: float,
    gravity_parameter: float,
    linear_factor: float | None,
    case_a_tip_m: tuple[float, float],
    statement_altitude_m: float | None,
    readings_ft: Mapping[str, float],
    low_tip_m: Mapping[str, float],
    low_omega_sq: Mapping[str, float],
) -> dict:
    """The computed numbers the ledger's and notes' words quote (feet, degrees, percent)."""
    statement_ft = inputs.statement_ft
    case_a_normal, case_a_axial = case_a_tip_m
    nearest = min(readings_ft, key=lambda k: abs(readings_ft[k] - statement_ft))
    nearest_gap_ft = readings_ft[nearest] - statement_ft
    geometry = {name: result.geometry for name, result in results.items()}
    upper_a, lower_a = geometry["a"].upper_half_angle_rad, geometry["a"].lower_half_angle_rad
    opposite = opposite_result.geometry
    gravity_ft_s2 = inputs.note_gravity_ft_per_s2
    gravity_note = to_si(gravity_ft_s2, "ft/s**2", "m/s**2")
    gravity_constant_note_g = constants[1] * inputs.standard_gravity_m_per_s2 / gravity_note
    return {
        "example_case": inputs.example_case,
        "note_constant_digits": inputs.note_constant_digits,
        "note_constants": rounded,
        "constants": constants,
        "linear_ft": _terms_ft(linear),
        "linear_note_ft": _terms_ft(linear_note),
        "linear_note_total_change_percent": 100 * (linear.total_m / linear_note.total_m - 1),
        "linear_note_gravity_change_percent": 100
        * (linear.gravity_term_m / linear_note.gravity_term_m - 1),
        "linear_note_thermal_change_percent": 100
        * (linear.thermal_term_m / linear_note.thermal_term_m - 1),
        "elastica_tip_ft": ft(elastica_tip_m),
        "linear_over_elastica": linear.total_m / elastica_tip_m,
        "statement_ft": statement_ft,
        "case_a_below_statement": abs(ft(case_a_normal)) < statement_ft,
        "case_a_normal_ft": ft(case_a_normal),
        "case_a_axial_ft": ft(case_a_axial),
        "case_a_upper_half_angle_deg": deg(upper_a),
        "nominal_half_angle_deg": deg(inputs.design.half_angle_rad),
        "readings_ft": list(readings_ft.items()),
        "reproducing_readings": [
            k for k, v in readings_ft.items() if rounds_to_printed(v, inputs.printed_case_a_tip)
        ],
        "nearest_reading": nearest,
        "nearest_reading_gap_ft": nearest_gap_ft,
        "nearest_reading_gap_percent": 100 * nearest_gap_ft / statement_ft,
        "round_step_ft": inputs.statement_round_step_ft,
        "within_round_figure": abs(nearest_gap_ft) <= inputs.statement_round_step_ft / 2,
        "statement_altitude_km": None
        if statement_altitude_m is None
        else to_si(statement_altitude_m, "m", "km"),
        "statement_search_altitude_km": inputs.statement_search_altitude_km,
        "low_altitude_statement": inputs.low_altitude_statement,
        "swept_altitude_km": inputs.sweeps.altitude_range_km,
        "low_altitude_tip_ft": {unit: ft(tip) for unit, tip in low_tip_m.items()},
        "low_altitude_omega_sq": dict(low_omega_sq),
        "opposite_sun_angle_deg": inputs.opposite_sun_angle_deg,
        "upper_change_from_a_deg": {
            "d": deg(geometry["d"].upper_half_angle_rad - upper_a),
            "opposite": deg(opposite.upper_half_angle_rad - upper_a),
        },
        "lower_change_from_a_deg": {
            "d": deg(geometry["d"].lower_half_angle_rad - lower_a),
            "opposite": deg(opposite.lower_half_angle_rad - lower_a),
        },
        "note_gravity_ft_per_s2": gravity_ft_s2,
        "gravity_constant_note_g": gravity_constant_note_g,
        "gravity_constant_note_g_change_percent": 100
        * (gravity_constant_note_g / constants[1] - 1),
        "other_field": check_rows[0]["other_field"],
        "other_field_tip_gap_ft": [
            (row["case"], row["other_field_tip_gap_ft"]) for row in check_rows
        ],
        "linear_threshold_percent": 100 * inputs.linear_error_threshold,
        "linear_error_factor": linear_factor,
        "linear_error_gravity_parameter": None
        if linear_factor is None
        else linear_factor * gravity_parameter,
        "gravity_parameter": gravity_parameter,
        "load_factor_range": inputs.sweeps.load_factor_range,
    }


def _terms_ft(linear: booms.LinearTip) -> dict[str, float]:
    return {
        "solar": ft(linear.solar_term_m),
        "gravity": ft(linear.gravity_term_m),
        "thermal": ft(linear.thermal_term_m),
        "total": ft(linear.total_m),
    }
