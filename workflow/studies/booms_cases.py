"""One Figure 23 case of Flatley's booms (seed 001) and the figure sweeps of one case: the rows
of its booms, its own row, its cross-checks, in the units the tables print (feet, degrees,
pounds).

Part of the booms study (``studies.booms``); no file I/O. The physics is ``lss.booms``,
``lss.booms_study`` and ``lss.booms_stability``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from functools import partial

from lss import booms
from lss import booms_study as case_study
from lss.booms_stability import (
    EXPONENT_PRECISION,
    GROWTH_PRECISION,
    chain_equilibrium,
    gyroscopic_stability,
)
from lss.units import to_si
from pipeline.io import ROUND_OFF_RELATIVE, resolve

# Metres to feet, from pint once (scalars and arrays alike).
FT_PER_M = to_si(1.0, "m", "ft")

# The boom of Appendix A, the stability study and the searches (boom 1, the upper V's
# velocity side).
LEAD_BOOM = 1

# Swept parameters of the figures: the design field, the configuration key of its range and
# the configuration unit of that range.
SWEPT = {
    "length_m": ("length_ft", "ft", "m"),
    "half_angle_rad": ("v_half_angle_deg", "deg", "rad"),
    "altitude_m": ("altitude_km", "km", "m"),
    "delta_t_max_k": ("delta_t_max_degf", "delta_degF", "K"),
}


def ft(value_m):
    return value_m * FT_PER_M


def deg(value_rad: float) -> float:
    return math.degrees(value_rad)


def to_design_unit(value: float, unit: str, si_unit: str) -> float:
    return math.radians(value) if unit == "deg" else to_si(value, unit, si_unit)


def to_shown_unit(value: float, unit: str, si_unit: str) -> float:
    return deg(value) if unit == "deg" else to_si(value, si_unit, unit)


# --- one case --------------------------------------------------------------------


def symmetry_axis(case: case_study.SunCase) -> str:
    """The axis about which the note says the array stays symmetric ('both' without sun)."""
    if not case.solar_effects:
        return "both"
    if abs(math.sin(case.sun_angle_rad)) < 1.0e-12:
        return "x"
    if abs(math.cos(case.sun_angle_rad)) < 1.0e-12:
        return "y"
    return "none"


@dataclass(frozen=True)
class AnalysedCase:
    """One Figure 23 case: its solution, the rows of its booms, its own row, its checks."""

    result: case_study.CaseResult
    boom_rows: list[dict]
    case_row: dict
    check_row: dict


def boom_rows(name: str, result: case_study.CaseResult) -> list[dict]:
    """Tip positions, deflections and root loads of every boom of one case (report units)."""
    rows = []
    for number, solution in result.solutions.items():
        normal, axial = solution.tip_deflection_m()
        moment, shear, tension = solution.root_loads
        rows.append(
            {
                "case": name,
                "boom": number,
                "root_angle_deg": deg(solution.theta0_rad),
                "tip_x_ft": ft(solution.tip[0]),
                "tip_y_ft": ft(solution.tip[1]),
                "tip_normal_ft": ft(normal),
                "tip_axial_ft": ft(axial),
                "tip_total_ft": ft(math.hypot(normal, axial)),
                "chord_angle_deg": deg(solution.chord_angle_rad()),
                "tip_slope_deg": deg(solution.theta_rad[-1]),
                "root_moment_lbf_ft": to_si(moment, "N*m", "lbf*ft"),
                "root_shear_lbf": to_si(shear, "N", "lbf"),
                "root_tension_lbf": to_si(tension, "N", "lbf"),
                "nodes": solution.nodes,
                "max_rms_residual": solution.max_residual,
            }
        )
    return rows


def case_row(
    design: case_study.Design, name: str, case: case_study.SunCase, result: case_study.CaseResult
) -> dict:
    """The V half-angles and axes of one case (degrees) and boom 1's normal tip deflection."""
    nominal = deg(design.half_angle_rad)
    geometry = result.geometry
    return {
        "case": name,
        "sun_angle_deg": deg(case.sun_angle_rad),
        "delta_t_max_degf": to_si(case.delta_t_max_k, "K", "delta_degF"),
        "solar_effects": case.solar_effects,
        "upper_half_angle_deg": deg(geometry.upper_half_angle_rad),
        "lower_half_angle_deg": deg(geometry.lower_half_angle_rad),
        "upper_change_deg": deg(geometry.upper_half_angle_rad) - nominal,
        "lower_change_deg": deg(geometry.lower_half_angle_rad) - nominal,
        "upper_axis_deg": deg(geometry.upper_axis_rad),
        "lower_axis_rotation_deg": deg(geometry.lower_axis_rad) - 180.0,
        "misalignment_deg": deg(geometry.misalignment_rad),
        "boom1_tip_normal_ft": ft(result.solutions[LEAD_BOOM].tip_deflection_m()[0]),
    }


def check_row(
    design: case_study.Design,
    case: case_study.SunCase,
    result: case_study.CaseResult,
    settings: case_study.SolverSettings,
) -> dict:
    """Cross-checks of one case: shooting, Table 1, symmetry, the chain model, the exact field."""
    environment = case_study.environment(design, case)
    root_angle = booms.root_angles_rad(design.half_angle_rad)[LEAD_BOOM]
    direct = result.solutions[LEAD_BOOM]
    shot = booms.shoot_boom(
        design.boom,
        environment,
        root_angle,
        continuation_steps=settings.shooting_steps,
        rtol=settings.shooting_rtol,
    )
    coarse_links, fine_links = settings.chain_links
    coarse = chain_equilibrium(design.boom, environment, root_angle, coarse_links)
    fine = chain_equilibrium(design.boom, environment, root_angle, fine_links, guess=direct)
    gyroscopic = gyroscopic_stability(design.boom, environment, root_angle, fine)
    # The chain converges at first order in 1/N: extrapolate the tip from the two meshes.
    ratio = fine_links / coarse_links
    extrapolated = [
        (ratio * f - c) / (ratio - 1.0) for f, c in zip(fine.tip, coarse.tip, strict=True)
    ]
    other_field = "exact" if design.field == "linear" else "linear"
    other_environment = case_study.environment(replace(design, field=other_field), case)
    other = booms.solve_boom(design.boom, other_environment, root_angle, **settings.bvp_kwargs())
    # Gaps between two solutions and residuals at the precision round-off leaves them: of the
    # boom's length (tips) or of 1 (residuals of the normalised equations); the exponents on
    # the grids of their measured precision (lss.booms_stability).
    tip = partial(resolve, resolution=ROUND_OFF_RELATIVE * ft(design.boom.length_m))
    unit = partial(resolve, resolution=ROUND_OFF_RELATIVE)
    exponent = partial(resolve, resolution=EXPONENT_PRECISION)
    # Re s / Im s: the growth rates' precision over the smallest Im s
    damping = partial(resolve, resolution=GROWTH_PRECISION / gyroscopic.lowest_frequency_ratio)
    growth = resolve(gyroscopic.max_growth_ratio, GROWTH_PRECISION)
    table1_gap_m = case_study.table1_discrepancy_m(design, case, result, settings)
    return {
        "case": case.name,
        "shooting_tip_gap_ft": tip(ft(math.dist(shot.tip, direct.tip))),
        "shooting_boundary_residual": unit(shot.boundary_residual),
        "bvp_boundary_residual": unit(direct.boundary_residual),
        "table1_gap_ft": tip(ft(table1_gap_m)),
        "symmetry_axis": symmetry_axis(case),
        "asymmetry_x_ft": tip(ft(case_study.mirror_asymmetry_m(result, "x"))),
        "asymmetry_y_ft": tip(ft(case_study.mirror_asymmetry_m(result, "y"))),
        "chain_coarse_gap_ft": tip(ft(math.dist(coarse.tip, direct.tip))),
        "chain_fine_gap_ft": tip(ft(math.dist(fine.tip, direct.tip))),
        "chain_extrapolated_gap_ft": tip(ft(math.dist(extrapolated, direct.tip))),
        "lowest_frequency_ratio": exponent(fine.lowest_frequency_ratio),
        "stable": fine.stable,
        "coriolis_growth_ratio": growth,
        # with no growth (zero to the precision) no mode is the growing one
        "coriolis_growing_frequency_ratio": exponent(gyroscopic.growing_frequency_ratio)
        if growth != 0.0
        else math.nan,
        "coriolis_damping_needed": damping(gyroscopic.damping_ratio_needed),
        "coriolis_lowest_frequency_ratio": exponent(gyroscopic.lowest_frequency_ratio),
        "other_field": other_field,
        "other_field_tip_gap_ft": tip(ft(math.dist(other.tip, direct.tip))),
    }


def analyse_case(
    design: case_study.Design,
    name: str,
    case: case_study.SunCase,
    settings: case_study.SolverSettings,
) -> AnalysedCase:
    result = case_study.solve_case(design, case, settings)
    return AnalysedCase(
        result=result,
        boom_rows=boom_rows(name, result),
        case_row=case_row(design, name, case, result),
        check_row=check_row(design, case, result, settings),
    )


def sweep_rows(
    design: case_study.Design,
    case: case_study.SunCase,
    grids: Mapping[str, Sequence[float]],
    settings: case_study.SolverSettings,
) -> list[dict]:
    """The rows of the figure sweeps of one case (each parameter's value in its range's unit)."""
    rows = []
    for parameter, values in grids.items():
        if parameter == "delta_t_max_k" and not case.solar_effects:
            continue
        _, unit, si_unit = SWEPT[parameter]
        for value, result in case_study.sweep(design, case, parameter, values, settings):
            swept_design, _ = case_study.with_parameter(design, case, parameter, value)
            geometry = result.geometry
            nominal = deg(swept_design.half_angle_rad)
            rows.append(
                {
                    "case": case.name,
                    "parameter": parameter,
                    "value": to_shown_unit(value, unit, si_unit),
                    "boom1_tip_normal_ft": ft(result.solutions[LEAD_BOOM].tip_deflection_m()[0]),
                    "max_tip_normal_ft": max(
                        abs(ft(s.tip_deflection_m()[0])) for s in result.solutions.values()
                    ),
                    "upper_change_deg": deg(geometry.upper_half_angle_rad) - nominal,
                    "lower_change_deg": deg(geometry.lower_half_angle_rad) - nominal,
                    "upper_axis_deg": deg(geometry.upper_axis_rad),
                    "misalignment_deg": deg(geometry.misalignment_rad),
                }
            )
    return rows
