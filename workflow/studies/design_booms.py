"""The design's booms (seed 001, Flatley 1965): the V antennas' equilibrium shapes in orbit.

The design states the boom length, the V half-angle and the altitude (``design.booms``); every
other input (the tube's stiffness, weight and thermal properties, solar pressure, the Earth's
constants, the sun cases of Figure 23, the solver settings) is a fact of the source or a
numerical choice, read from the reproduction's ``booms`` block by :func:`boom_settings`.
:func:`analyse_booms` solves the elastica (``lss.booms``) only where the report's numbers come
from:

- the worst sun cases: for each sun direction of the solar cases, the one with the largest
  temperature difference (thermal bending and solar pressure grow with it, so the others deflect
  less), all four booms (the V half-angles, axes and the misalignment need every chord);
- boom 1 of the linear example case (Appendix A), for the linear theory against the elastica,
  when that case is not one of the above;
- the rigid-link chain about boom 1 of each worst case: the lowest small-oscillation frequency
  and, with Coriolis coupling, the damping that would cancel a growing oscillation.

No file I/O; units at the edge through ``lss.units.to_si``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any

from lss import booms
from lss import booms_study as study
from lss.booms_stability import chain_equilibrium, gyroscopic_stability
from lss.units import to_si
from studies import design_settings
from studies.design_inputs import SOURCE_KEYS, Booms

BLOCK = "booms"

# Keys of the booms block read by :func:`settings_from_block` (declared with the design
# rules' other settings keys).
_BLOCK_KEYS = design_settings.BOOM_BLOCK_KEYS
BOOM_CONFIG_KEYS = design_settings.BOOM_CONFIG_KEYS

# The boom analysed for the tip deflections, the linear theory and the stability (the note's
# Appendix A boom: the upper V, on the velocity side).
LEAD_BOOM = 1


@dataclass(frozen=True)
class BoomSettings:
    """Everything of the analysis that is not a design fact (SI)."""

    bending_stiffness_n_m2: float
    mass_per_length_kg_per_m: float
    diameter_m: float
    thermal_expansion_per_k: float
    solar_pressure_pa: float
    earth_radius_m: float
    surface_gravity_m_s2: float
    gravity_field: str
    cases: tuple[study.SunCase, ...]  # Figure 23, in the configuration's order
    linear_example_case: str
    solver: study.SolverSettings
    v_angle_retained_1: float  # smallest fraction of the design half-angle a V must keep


def _sun_case(name: str, spec: Mapping[str, Any]) -> study.SunCase:
    return study.SunCase(
        name=name,
        solar_effects=bool(spec["solar_effects"]),
        sun_angle_rad=math.radians(spec["sun_angle_deg"]),
        delta_t_max_k=to_si(spec["delta_t_max_degf"], "delta_degF", "K"),
    )


def _solver_settings(spec: Mapping[str, Any]) -> study.SolverSettings:
    return study.SolverSettings(
        tolerance=spec["collocation_tolerance"],
        nodes=spec["initial_nodes"],
        max_nodes=spec["max_nodes"],
        continuation_steps=spec["continuation_steps"],
        shooting_steps=spec["shooting_steps"],
        shooting_rtol=spec["shooting_rtol"],
        chain_links=tuple(spec["chain_links"]),
    )


def settings_from_block(block: Mapping[str, Any]) -> BoomSettings:
    """:class:`BoomSettings` of a ``booms`` block (source units converted to SI)."""
    return BoomSettings(
        bending_stiffness_n_m2=to_si(block["bending_stiffness_lbf_ft2"], "lbf*ft**2", "N*m**2"),
        # weight to mass with standard gravity
        mass_per_length_kg_per_m=to_si(block["weight_per_length_lbf_per_ft"], "lbf/ft", "N/m")
        / block["standard_gravity_m_per_s2"],
        diameter_m=to_si(block["tube_diameter_in"], "inch", "m"),
        thermal_expansion_per_k=to_si(block["thermal_expansion_per_degf"], "1/delta_degF", "1/K"),
        solar_pressure_pa=to_si(block["solar_pressure_lbf_per_ft2"], "lbf/ft**2", "Pa"),
        earth_radius_m=to_si(block["earth_radius_km"], "km", "m"),
        surface_gravity_m_s2=to_si(block["earth_surface_gravity_km_per_s2"], "km/s**2", "m/s**2"),
        gravity_field=block["gravity_field"],
        cases=tuple(_sun_case(name, spec) for name, spec in block["cases"].items()),
        linear_example_case=block["linear_example_case"],
        solver=_solver_settings(block["solver"]),
        v_angle_retained_1=block["v_angle_retained_1"],
    )


def boom_settings(config: Mapping[str, Any]) -> BoomSettings:
    """:class:`BoomSettings` from the reproduction's configuration (its ``booms`` block)."""
    return settings_from_block(config[BLOCK])


def source_booms(block: Mapping[str, Any]) -> Booms:
    """The source's :class:`~studies.design_inputs.Booms`, read from a ``booms`` block where
    :data:`~studies.design_inputs.SOURCE_KEYS` places each input."""
    values = {}
    for field in fields(Booms):
        stage, key = SOURCE_KEYS[f"{BLOCK}.{field.name}"].split(".")
        if stage != BLOCK:
            raise ValueError(f"design input booms.{field.name} is not read from the booms block")
        values[field.name] = block[key]
    return Booms(**values)


def study_design(design_booms: Booms, settings: BoomSettings) -> study.Design:
    """The array and its orbit in the library's terms (SI)."""
    boom = booms.Boom(
        length_m=to_si(design_booms.length_ft, "ft", "m"),
        bending_stiffness_n_m2=settings.bending_stiffness_n_m2,
        mass_per_length_kg_per_m=settings.mass_per_length_kg_per_m,
        diameter_m=settings.diameter_m,
        thermal_expansion_per_k=settings.thermal_expansion_per_k,
    )
    return study.Design(
        boom=boom,
        half_angle_rad=math.radians(design_booms.v_half_angle_deg),
        altitude_m=to_si(design_booms.altitude_km, "km", "m"),
        earth_radius_m=settings.earth_radius_m,
        surface_gravity_m_s2=settings.surface_gravity_m_s2,
        solar_pressure_pa=settings.solar_pressure_pa,
        field=settings.gravity_field,
    )


def worst_cases(cases: tuple[study.SunCase, ...]) -> tuple[study.SunCase, ...]:
    """For each sun direction of the solar cases, the case with the largest temperature
    difference (the first such case where two tie), in the order the directions first occur.

    Thermal curvature is proportional to dT_max and the solar pressure is on in every solar
    case, so at one sun direction the largest dT_max bends every boom furthest."""
    worst: dict[float, study.SunCase] = {}
    for case in cases:
        if not case.solar_effects:
            continue
        held = worst.get(case.sun_angle_rad)
        if held is None or case.delta_t_max_k > held.delta_t_max_k:
            worst[case.sun_angle_rad] = case
    return tuple(worst.values())


@dataclass(frozen=True)
class CaseOutcome:
    """One worst sun case of the design: tips, V geometry and boom 1's small motions."""

    case: str
    sun_angle_deg: float
    delta_t_max_degf: float
    boom1_tip_normal_ft: float  # the note's eta(l) of boom 1 (negative: toward the x-axis)
    max_tip_normal_ft: float  # largest |eta(l)| of the four booms
    upper_half_angle_deg: float  # from the root-to-tip chords
    lower_half_angle_deg: float
    upper_axis_deg: float  # bisector of the upper V (nominal 0)
    misalignment_deg: float  # angle by which the two V axes are out of line
    lowest_frequency_over_orbit_rate_1: float  # rigid-link chain, no Coriolis coupling
    stable: bool  # every chain mode oscillates (no Coriolis coupling)
    coriolis_growth_over_orbit_rate_1: float  # largest Re s / omega with Coriolis coupling
    damping_ratio_needed_1: float  # structural damping ratio that cancels that growth


@dataclass(frozen=True)
class BoomResults:
    """The design's booms at the worst sun cases of Figure 23 (solar effects on)."""

    length_ft: float
    v_half_angle_deg: float
    altitude_km: float
    orbit_rate_squared_per_s2: float  # Eq A9
    gravity_parameter_1: float  # 3 rho omega^2 l^4 / EI
    cases: tuple[CaseOutcome, ...]  # the worst cases, one per sun direction
    worst_tip_case: str  # the case of the largest |eta(l)| of any boom
    worst_tip_normal_ft: float  # that largest |eta(l)|
    linear_example_case: str  # Appendix A's case, boom 1
    linear_solar_term_ft: float  # Eq A8's three terms and their sum
    linear_gravity_term_ft: float
    linear_thermal_term_ft: float
    linear_tip_ft: float
    elastica_tip_ft: float  # boom 1's eta(l) in the same case
    linear_over_elastica_1: float
    smallest_half_angle_deg: float  # smallest upper or lower V half-angle of the worst cases
    smallest_half_angle_case: str
    half_angle_kept_1: float  # smallest half-angle over the design's
    required_half_angle_kept_1: float  # the configured threshold (booms.v_angle_retained_1)
    v_angle_retained: bool  # half_angle_kept_1 >= required_half_angle_kept_1
    lowest_frequency_over_orbit_rate_1: float  # smallest over the worst cases
    all_stable: bool
    coriolis_growth_over_orbit_rate_1: float  # largest over the worst cases
    damping_ratio_needed_1: float  # largest over the worst cases

    def case(self, name: str) -> CaseOutcome:
        """The outcome of the named worst case."""
        for outcome in self.cases:
            if outcome.case == name:
                return outcome
        raise KeyError(f"{name!r} is not one of the worst cases {[c.case for c in self.cases]}")


def _m_to_ft(value_m: float) -> float:
    return to_si(value_m, "m", "ft")


def _outcome(
    design: study.Design, result: study.CaseResult, solver: study.SolverSettings
) -> CaseOutcome:
    case = result.case
    geometry = result.geometry
    lead = result.solutions[LEAD_BOOM]
    env = study.environment(design, case)
    chain = chain_equilibrium(design.boom, env, lead.theta0_rad, solver.chain_links[1], guess=lead)
    coriolis = gyroscopic_stability(design.boom, env, lead.theta0_rad, chain)
    return CaseOutcome(
        case=case.name,
        sun_angle_deg=math.degrees(case.sun_angle_rad),
        delta_t_max_degf=to_si(case.delta_t_max_k, "K", "delta_degF"),
        boom1_tip_normal_ft=_m_to_ft(lead.tip_deflection_m()[0]),
        max_tip_normal_ft=max(
            abs(_m_to_ft(sol.tip_deflection_m()[0])) for sol in result.solutions.values()
        ),
        upper_half_angle_deg=math.degrees(geometry.upper_half_angle_rad),
        lower_half_angle_deg=math.degrees(geometry.lower_half_angle_rad),
        upper_axis_deg=math.degrees(geometry.upper_axis_rad),
        misalignment_deg=math.degrees(geometry.misalignment_rad),
        lowest_frequency_over_orbit_rate_1=chain.lowest_frequency_ratio,
        stable=chain.stable,
        coriolis_growth_over_orbit_rate_1=coriolis.max_growth_ratio,
        damping_ratio_needed_1=coriolis.damping_ratio_needed,
    )


def analyse_booms(design_booms: Booms, settings: BoomSettings) -> BoomResults:
    """The design's booms: the worst sun cases, the linear theory and the V's conclusion."""
    design = study_design(design_booms, settings)
    solver = settings.solver
    by_name = {case.name: case for case in settings.cases}
    worst = worst_cases(settings.cases)
    if not worst:
        raise ValueError("booms.cases holds no case with solar effects on")
    solved = {case.name: study.solve_case(design, case, solver) for case in worst}
    outcomes = tuple(_outcome(design, solved[case.name], solver) for case in worst)

    example = by_name[settings.linear_example_case]
    theta_lead = booms.root_angles_rad(design.half_angle_rad)[LEAD_BOOM]
    example_env = study.environment(design, example)
    if example.name in solved:
        example_solution = solved[example.name].solutions[LEAD_BOOM]
    else:
        example_solution = booms.solve_boom(
            design.boom, example_env, theta_lead, **solver.bvp_kwargs()
        )
    linear = booms.linear_tip(design.boom, example_env, theta_lead)
    elastica_m = example_solution.tip_deflection_m()[0]

    worst_tip = max(outcomes, key=lambda outcome: outcome.max_tip_normal_ft)
    half_angles = [
        (min(outcome.upper_half_angle_deg, outcome.lower_half_angle_deg), outcome.case)
        for outcome in outcomes
    ]
    smallest_deg, smallest_case = min(half_angles)
    kept = smallest_deg / design_booms.v_half_angle_deg
    return BoomResults(
        length_ft=design_booms.length_ft,
        v_half_angle_deg=design_booms.v_half_angle_deg,
        altitude_km=design_booms.altitude_km,
        orbit_rate_squared_per_s2=design.orbit_rate_rad_s**2,
        gravity_parameter_1=booms.gravity_parameter(design.boom, example_env),
        cases=outcomes,
        worst_tip_case=worst_tip.case,
        worst_tip_normal_ft=worst_tip.max_tip_normal_ft,
        linear_example_case=example.name,
        linear_solar_term_ft=_m_to_ft(linear.solar_term_m),
        linear_gravity_term_ft=_m_to_ft(linear.gravity_term_m),
        linear_thermal_term_ft=_m_to_ft(linear.thermal_term_m),
        linear_tip_ft=_m_to_ft(linear.total_m),
        elastica_tip_ft=_m_to_ft(elastica_m),
        linear_over_elastica_1=linear.total_m / elastica_m,
        smallest_half_angle_deg=smallest_deg,
        smallest_half_angle_case=smallest_case,
        half_angle_kept_1=kept,
        required_half_angle_kept_1=settings.v_angle_retained_1,
        v_angle_retained=kept >= settings.v_angle_retained_1,
        lowest_frequency_over_orbit_rate_1=min(
            outcome.lowest_frequency_over_orbit_rate_1 for outcome in outcomes
        ),
        all_stable=all(outcome.stable for outcome in outcomes),
        coriolis_growth_over_orbit_rate_1=max(
            outcome.coriolis_growth_over_orbit_rate_1 for outcome in outcomes
        ),
        damping_ratio_needed_1=max(outcome.damping_ratio_needed_1 for outcome in outcomes),
    )
