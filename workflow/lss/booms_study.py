"""The Radio Astronomy Explorer study of the note: the Figure 23 cases, sweeps and limits (SI)."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import brentq

from lss import booms
from lss.booms_stability import chain_equilibrium
from lss.errors import SolverError


@dataclass(frozen=True)
class SunCase:
    """One sun condition: angle from +x and the temperature difference across the tube."""

    name: str
    solar_effects: bool
    sun_angle_rad: float
    delta_t_max_k: float


@dataclass(frozen=True)
class Design:
    """The array and its orbit (SI)."""

    boom: booms.Boom
    half_angle_rad: float
    altitude_m: float
    earth_radius_m: float
    surface_gravity_m_s2: float
    solar_pressure_pa: float
    field: str = "linear"

    @property
    def orbit_rate_rad_s(self) -> float:
        return math.sqrt(
            booms.orbit_rate_squared(
                self.surface_gravity_m_s2, self.earth_radius_m, self.altitude_m
            )
        )


@dataclass(frozen=True)
class SolverSettings:
    tolerance: float = 1.0e-8
    nodes: int = 41
    max_nodes: int = 20000
    continuation_steps: int = 4
    shooting_steps: int = 2
    shooting_rtol: float = 1.0e-10
    chain_links: tuple[int, int] = (40, 80)

    def bvp_kwargs(self) -> dict:
        return {
            "tolerance": self.tolerance,
            "nodes": self.nodes,
            "max_nodes": self.max_nodes,
            "continuation_steps": self.continuation_steps,
        }


def environment(design: Design, case: SunCase) -> booms.Environment:
    return booms.Environment(
        orbit_rate_rad_s=design.orbit_rate_rad_s,
        orbit_radius_m=design.earth_radius_m + design.altitude_m,
        solar_pressure_pa=design.solar_pressure_pa if case.solar_effects else 0.0,
        delta_t_max_k=case.delta_t_max_k if case.solar_effects else 0.0,
        sun_angle_rad=case.sun_angle_rad,
        field=design.field,
    )


@dataclass(frozen=True)
class CaseResult:
    case: SunCase
    solutions: dict  # boom number -> booms.Solution
    geometry: booms.VGeometry


def solve_case(design: Design, case: SunCase, settings: SolverSettings, guesses=None) -> CaseResult:
    """All four booms of one sun case, each solved directly at its own root angle."""
    env = environment(design, case)
    roots = booms.root_angles_rad(design.half_angle_rad)
    solutions = {}
    for k in booms.BOOMS:
        guess = None if guesses is None else guesses.get(k)
        solutions[k] = booms.solve_boom(
            design.boom, env, roots[k], guess=guess, **settings.bvp_kwargs()
        )
    return CaseResult(case, solutions, booms.v_geometry(solutions))


def table1_discrepancy_m(design: Design, case: SunCase, result: CaseResult, settings) -> float:
    """Largest distance between the direct shapes and the note's Table 1 constructions."""
    env = environment(design, case)
    mapped = booms.solve_array_table1(
        design.boom, env, design.half_angle_rad, **settings.bvp_kwargs()
    )
    worst = 0.0
    for k, (s_map, x_map, y_map) in mapped.items():
        direct = result.solutions[k]
        xi = np.interp(direct.s_m, s_map, x_map)
        yi = np.interp(direct.s_m, s_map, y_map)
        worst = max(worst, float(np.max(np.hypot(xi - direct.x_m, yi - direct.y_m))))
    return worst


def mirror_asymmetry_m(result: CaseResult, axis: str) -> float:
    """How far the array is from mirror symmetry about the x or the y axis (tip distance)."""
    tips = {k: result.solutions[k].tip for k in booms.BOOMS}
    pairs = ((1, 2), (4, 3)) if axis == "x" else ((1, 4), (2, 3))
    sx, sy = (1.0, -1.0) if axis == "x" else (-1.0, 1.0)
    return max(
        math.hypot(tips[a][0] - sx * tips[b][0], tips[a][1] - sy * tips[b][1]) for a, b in pairs
    )


# --- sweeps ---------------------------------------------------------------------------------

SWEEP_PARAMETERS = ("length_m", "half_angle_rad", "altitude_m", "delta_t_max_k")


def with_parameter(design: Design, case: SunCase, parameter: str, value: float):
    if parameter == "length_m":
        return replace(design, boom=replace(design.boom, length_m=value)), case
    if parameter == "half_angle_rad":
        return replace(design, half_angle_rad=value), case
    if parameter == "altitude_m":
        return replace(design, altitude_m=value), case
    if parameter == "delta_t_max_k":
        return design, replace(case, delta_t_max_k=value)
    raise ValueError(f"unknown sweep parameter {parameter!r}; expected one of {SWEEP_PARAMETERS}")


def sweep(design: Design, case: SunCase, parameter: str, values, settings: SolverSettings):
    """Solve the array at each value of one parameter, warm-starting from the previous point.

    Returns a list of (value, CaseResult).
    """
    out = []
    guesses = None
    for value in values:
        d, c = with_parameter(design, case, parameter, float(value))
        try:
            result = solve_case(d, c, settings, guesses)
        except SolverError:
            if guesses is None:
                raise
            result = solve_case(d, c, settings, None)  # cold start with continuation
        guesses = result.solutions
        out.append((float(value), result))
    return out


# --- limits of the linear analysis and stability of the branch --------------------------------


@dataclass(frozen=True)
class LoadPoint:
    factor: float
    gravity_parameter: float
    nonlinear_normal_m: float
    linear_normal_m: float
    lowest_frequency_ratio: float
    stable: bool


def load_branch(design: Design, case: SunCase, boom_number: int, factors, settings):
    """Follow one boom's equilibrium as every load is scaled by ``factors`` (ascending).

    At each point: the exact normal tip deflection, Appendix A's linear one, and the chain
    model's lowest small-oscillation frequency about the equilibrium.
    """
    base = environment(design, case)
    theta0 = booms.root_angles_rad(design.half_angle_rad)[boom_number]
    points, guess = [], None
    for factor in factors:
        env = booms.scaled_loads(base, float(factor))
        sol = booms.solve_boom(design.boom, env, theta0, guess=guess, **settings.bvp_kwargs())
        chain = chain_equilibrium(design.boom, env, theta0, settings.chain_links[0], guess=sol)
        lin = booms.linear_tip(design.boom, env, theta0)
        points.append(
            LoadPoint(
                factor=float(factor),
                gravity_parameter=booms.gravity_parameter(design.boom, env),
                nonlinear_normal_m=sol.tip_deflection_m()[0],
                linear_normal_m=lin.total_m,
                lowest_frequency_ratio=chain.lowest_frequency_ratio,
                stable=chain.stable,
            )
        )
        guess = sol
    return points


class _WarmStart:
    """Solves a sequence of nearby problems, each from the last solution (cold if that fails)."""

    def __init__(self, boom, theta0_rad, settings):
        self.boom, self.theta0, self.settings, self.last = boom, theta0_rad, settings, None

    def solve(self, env):
        kwargs = self.settings.bvp_kwargs()
        try:
            sol = booms.solve_boom(self.boom, env, self.theta0, guess=self.last, **kwargs)
        except SolverError:
            if self.last is None:
                raise
            sol = booms.solve_boom(self.boom, env, self.theta0, **kwargs)
        self.last = sol
        return sol


def linear_error_factor(design, case, boom_number, error, bracket, settings) -> float:
    """Load factor at which the linear tip deflection overstates the exact one by ``error``."""
    base = environment(design, case)
    theta0 = booms.root_angles_rad(design.half_angle_rad)[boom_number]

    warm = _WarmStart(design.boom, theta0, settings)

    def excess(log_factor):
        env = booms.scaled_loads(base, math.exp(log_factor))
        sol = warm.solve(env)
        lin = booms.linear_tip(design.boom, env, theta0)
        return lin.total_m / sol.tip_deflection_m()[0] - 1.0 - error

    lo, hi = (math.log(b) for b in bracket)
    if excess(lo) * excess(hi) > 0:
        raise SolverError(
            f"linear-error bracket {bracket} does not straddle a {error:.3g} overstatement "
            f"for boom {boom_number}, case {case.name}"
        )
    return math.exp(brentq(excess, lo, hi, xtol=1.0e-6))


def altitude_for_deflection(design, case, boom_number, target_m, bracket_m, settings) -> float:
    """Altitude at which the boom's |normal tip deflection| equals ``target_m``."""
    theta0 = booms.root_angles_rad(design.half_angle_rad)[boom_number]

    warm = _WarmStart(design.boom, theta0, settings)

    def gap(altitude):
        sol = warm.solve(environment(replace(design, altitude_m=altitude), case))
        return abs(sol.tip_deflection_m()[0]) - target_m

    lo, hi = bracket_m
    if gap(lo) * gap(hi) > 0:
        raise SolverError(
            f"altitude bracket {bracket_m} m does not contain a tip deflection of {target_m:.6g} m "
            f"for boom {boom_number}, case {case.name}"
        )
    return brentq(gap, lo, hi, xtol=1.0)


def tip_readings_m(
    design: Design, case: SunCase, boom_number: int, settings: SolverSettings
) -> dict[str, float]:
    """Plausible readings of a quoted "tip deflection" of one boom: magnitudes in metres.

    The elastica's normal deflection (the note's eta), its whole tip displacement, the arc the
    root-to-tip chord sweeps (length times the chord's rotation), the elastica under the
    unexpanded field of Eq 16, and Appendix A's linear answer in the same case: the
    formulations a quoted figure is searched over.
    """
    theta0 = booms.root_angles_rad(design.half_angle_rad)[boom_number]
    env = environment(design, case)
    sol = booms.solve_boom(design.boom, env, theta0, **settings.bvp_kwargs())
    normal, axial = sol.tip_deflection_m()
    other = "exact" if design.field == "linear" else "linear"
    sol_other = booms.solve_boom(
        design.boom, replace(env, field=other), theta0, **settings.bvp_kwargs()
    )
    linear = booms.linear_tip(design.boom, env, theta0)
    return {
        "elastica, normal": abs(normal),
        "elastica, whole displacement": math.hypot(normal, axial),
        "elastica, chord arc": design.boom.length_m * abs(sol.chord_angle_rad() - theta0),
        f"elastica, {other} field": abs(sol_other.tip_deflection_m()[0]),
        "linear analysis (App. A)": abs(linear.total_m),
    }
