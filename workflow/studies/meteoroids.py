"""Meteoroid study: fracture statistics of rods (seed 003 ch. 4), reflector pointing (ch. 1
App. C) and the risk of the structure designed in this run.

Pure functions from the stage's inputs (:func:`build_inputs` of the config block, the members
of ``members.json`` and the source's printed rate law) to a :class:`MeteoroidResults`: values,
tables as plain records, curves for the figures and the facts the ledger's words are filled
from. No file I/O, no LaTeX, no plotting.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from lss import meteoroids
from lss.units import to_si

# Resolution of the figures' curves (points along each axis) and the grids they span: the
# total lengths of the right panel (m), the damping coefficients of the reflector figure.
DIAMETER_POINTS = 120
LENGTH_GRID_M = (10.0, 1e5, 80)
SENSITIVITY_POINTS = 41
DAMPING_GRID_1 = (1e-5, 1e-1, 100)
# The two rods the length curves and the sensitivity study follow: 1 mm and 1 cm.
CURVE_DIAMETERS_M = (0.001, 0.01)
# Relative step of the logarithmic derivatives that check Eq 8's exponents.
LOG_SLOPE_STEP = 1.01


@dataclass(frozen=True)
class Example:
    """One worked case of the chapter: rods of ``diameter_m``, ``length_m`` in total."""

    diameter_m: float
    length_m: float
    years: float


@dataclass(frozen=True)
class PrintedLaw:
    """The fracture-rate law as the chapter prints it: c d^e per m per s, d in ``unit_m``."""

    coefficient_per_m_s: float
    exponent: float
    diameter_unit_m: float


@dataclass(frozen=True)
class MeteoroidInputs:
    environment: meteoroids.Environment
    seconds_per_year_s: float
    mission_life_years: float
    flux_model_min_mass_g: float
    rate_law_digits: Mapping[str, int]
    printed_law: PrintedLaw
    examples: tuple[Example, ...]
    impact: meteoroids.ReflectorImpact
    allowed_error_rad: float
    carried_digits: Mapping[str, int]
    rods: tuple[meteoroids.RodSet, ...]
    figure_diameter_range_m: tuple[float, float]
    figure_lengths_m: tuple[float, ...]
    figure_lives_years: tuple[float, ...]
    # (environment field, low, high) of each sensitivity panel, in the field's units
    sensitivity_ranges: tuple[tuple[str, float, float], ...]


@dataclass(frozen=True)
class Curve:
    """One line of a figure: ``x`` against ``y`` and what it is drawn for."""

    x: np.ndarray
    y: np.ndarray
    params: Mapping[str, float]


@dataclass(frozen=True)
class MeteoroidResults:
    rms_speed_m_s: float
    swept_area_ratio: float
    ratio_exponent: float
    critical_mass_coefficient_g: float
    critical_mass_exponent: float
    rate_per_m_s: float
    rate_per_m_year: float
    rate_exponent: float
    source_law: Mapping[str, float]
    exact_law: Mapping[str, float]
    checks: list[dict]
    examples: list[dict]
    pointing: Mapping[str, float]
    damping: float
    source_chain: Mapping[str, float]
    source_damping: float
    risk: list[dict]
    structure_expected: float
    structure_probability: float
    probability_by_diameter: list[Curve]
    probability_by_length: list[Curve]
    sensitivity: list[dict]
    sensitivity_curves: list[Curve]
    damping_curve: Curve
    allowed_error_rad: float
    mission_life_years: float
    seconds_per_year_s: float
    reflector_life_years: float
    ratio_denominator: float
    ratio_gamma_argument: float
    source_rate_per_m_year: float
    # the coefficients of Eqs 4, 7 and 9 (flux, cylinder hits, mean speed per U), by quadrature
    quadrature_factors: Mapping[str, float]
    largest_check_difference: float
    momentum_as_used_ns: float
    one_mm_ten_years: float
    facts: Mapping[str, object]


def environment_from(block: Mapping) -> meteoroids.Environment:
    """The meteoroid environment and penetration law of the config block."""
    return meteoroids.Environment(
        flux_coefficient=block["flux_coefficient_per_m2_s"],
        gamma=block["flux_mass_exponent"],
        eta=block["shadowing_factor"],
        average_speed_m_s=block["average_speed_m_per_s"],
        penetration_k=block["penetration_k_cgs"],
        mass_exponent=block["penetration_mass_exponent"],
        density_exponent=block["penetration_density_exponent"],
        velocity_exponent=block["penetration_velocity_exponent"],
        density_g_cm3=to_si(block["meteoroid_density_kg_per_m3"], "kg/m^3", "g/cm^3"),
    )


def rod_sets(members: Mapping) -> tuple[meteoroids.RodSet, ...]:
    """Every set of rods of the designed members (``members.json``'s ``members``), by type."""
    rods = []
    for member_type, member in sorted(members.items()):
        for rod in member.get("rods", []):
            total = member.get("count", 1) * rod["count"] * rod["length_m"]
            rods.append(meteoroids.RodSet(member_type, rod["role"], rod["diameter_m"], total))
    return tuple(rods)


def build_inputs(
    block: Mapping, members: Mapping, printed_coefficient: float, printed_exponent: float
) -> MeteoroidInputs:
    """The study's inputs: the config block, the designed members and the printed rate law."""
    reflector = block["reflector"]
    density_range = [
        to_si(v, "kg/m^3", "g/cm^3") for v in block["sensitivity_density_range_kg_per_m3"]
    ]
    return MeteoroidInputs(
        environment=environment_from(block),
        seconds_per_year_s=block["seconds_per_year_s"],
        mission_life_years=block["mission_life_years"],
        flux_model_min_mass_g=block["flux_model_min_mass_g"],
        rate_law_digits=dict(block["source_rate_law_digits"]),
        printed_law=PrintedLaw(
            printed_coefficient, printed_exponent, block["printed_law_diameter_unit_m"]
        ),
        examples=tuple(
            Example(case["diameter_m"], case["length_m"], case["years"])
            for case in block["examples"]
        ),
        impact=meteoroids.ReflectorImpact(
            particle_density=reflector["particle_density_kg_per_m3"],
            sheet_density=reflector["sheet_density_kg_per_m3"],
            areal_mass=reflector["areal_mass_kg_per_m2"],
            diameter=reflector["diameter_m"],
            particle_speed=reflector["particle_speed_m_per_s"],
            inertia_shape_factor=reflector["inertia_shape_factor"],
            penetrating_flux=reflector["penetrating_flux_per_m2_s"],
            control_frequency=reflector["control_frequency_rad_per_s"],
            life=reflector["life_s"],
            particle_to_sheet=reflector["particle_to_sheet_ratio"],
            small_particle_factor=reflector["small_particle_factor"],
        ),
        allowed_error_rad=reflector["allowed_error_rad"],
        carried_digits=dict(reflector["source_carried_digits"]),
        rods=rod_sets(members),
        figure_diameter_range_m=tuple(block["figure_diameter_range_m"]),
        figure_lengths_m=tuple(block["figure_lengths_m"]),
        figure_lives_years=tuple(block["figure_lives_years"]),
        sensitivity_ranges=(
            ("gamma", *block["sensitivity_gamma_range"]),
            ("penetration_k", *block["sensitivity_k_range_cgs"]),
            ("density_g_cm3", *density_range),
        ),
    )


def derivation_checks(env: meteoroids.Environment, rate_1cm_per_m_s: float) -> list[dict]:
    """Each closed form of the chapter against direct quadrature (Eqs 4, 7, 9, 17)."""
    u = env.rms_speed_m_s
    rows = [
        (
            "Eq 4: flux per unit density",
            meteoroids.one_sided_flux_factor_numeric(u),
            u / math.sqrt(6 * math.pi),
        ),
        (
            "Eq 7: cylinder hits per unit density",
            meteoroids.cylinder_hit_factor_numeric(u),
            math.pi * u / math.sqrt(6 * math.pi),
        ),
        ("Eq 9: average speed", meteoroids.average_speed_numeric(u), env.average_speed_m_s),
        (
            "Eq 17: fractures per m per s, d = 1 cm",
            meteoroids.fracture_rate_numeric(env, 0.01),
            rate_1cm_per_m_s,
        ),
        (
            "Eq 17: fractures per m per s, d = 1 mm",
            meteoroids.fracture_rate_numeric(env, 0.001),
            float(meteoroids.fracture_rate(env, 0.001)),
        ),
    ]
    return [
        {
            "check": name,
            "quadrature": quadrature,
            "closed_form": closed,
            "relative_difference": quadrature / closed - 1.0,
        }
        for name, quadrature, closed in rows
    ]


def worked_examples(inputs: MeteoroidInputs) -> list[dict]:
    """Linear and Poisson estimates of each worked case, and the printed law's expectation."""
    env, year, law = inputs.environment, inputs.seconds_per_year_s, inputs.printed_law
    rows = []
    for case in inputs.examples:
        expected = (
            float(meteoroids.fracture_rate(env, case.diameter_m, case.length_m)) * case.years * year
        )
        printed_law = float(
            meteoroids.power_law_fractures(
                law.coefficient_per_m_s,
                law.exponent,
                case.diameter_m,
                case.length_m,
                case.years * year,
                law.diameter_unit_m,
            )
        )
        rows.append(
            {
                "diameter_m": case.diameter_m,
                "length_m": case.length_m,
                "years": case.years,
                "expected_fractures": expected,
                "poisson_probability": float(meteoroids.fracture_probability(expected)),
                "poisson_probability_10x_period": float(
                    meteoroids.fracture_probability(10 * expected)
                ),
                "printed_law_expected": printed_law,
            }
        )
    return rows


def log_slope(impact: meteoroids.ReflectorImpact, field: str, parameter: str) -> float:
    """d ln(field) / d ln(parameter) of the reflector chain, by a relative step."""
    base = meteoroids.reflector_pointing(impact)[field]
    value = getattr(impact, parameter)
    shifted = meteoroids.reflector_pointing(
        dataclasses.replace(impact, **{parameter: value * LOG_SLOPE_STEP})
    )
    return math.log(shifted[field] / base) / math.log(LOG_SLOPE_STEP)


def eq8_exponents(impact: meteoroids.ReflectorImpact) -> dict[str, float]:
    """The exponents of Eq 8's scaling, from the recomputed Appendix C chain."""
    return {
        "areal_mass": log_slope(impact, "undamped_error_times_omega", "areal_mass"),
        "diameter": log_slope(impact, "undamped_error_times_omega", "diameter"),
        "control_frequency": log_slope(impact, "damped_error_coefficient", "control_frequency"),
    }


def probability_by_diameter(inputs: MeteoroidInputs) -> list[Curve]:
    """P(at least one fracture) against rod diameter, for each figure life and total length."""
    env, year = inputs.environment, inputs.seconds_per_year_s
    diam = np.geomspace(*inputs.figure_diameter_range_m, DIAMETER_POINTS)
    curves = []
    for i, years in enumerate(inputs.figure_lives_years):
        for j, length in enumerate(inputs.figure_lengths_m):
            n = meteoroids.fracture_rate(env, diam, length) * years * year
            params = {"life_index": i, "years": years, "length_index": j, "length_m": length}
            curves.append(Curve(diam, meteoroids.fracture_probability(n), params))
    return curves


def probability_by_length(inputs: MeteoroidInputs) -> list[Curve]:
    """P(at least one fracture) against total rod length, for the 1 mm and 1 cm rods."""
    env, year = inputs.environment, inputs.seconds_per_year_s
    curves = []
    for i, years in enumerate(inputs.figure_lives_years):
        for j, d in enumerate(CURVE_DIAMETERS_M):
            lengths = np.geomspace(*LENGTH_GRID_M)
            n = meteoroids.fracture_rate(env, d, lengths) * years * year
            params = {"life_index": i, "years": years, "diameter_index": j, "diameter_m": d}
            curves.append(Curve(lengths, meteoroids.fracture_probability(n), params))
    return curves


def sensitivity_study(inputs: MeteoroidInputs) -> tuple[list[dict], list[Curve]]:
    """The fracture rate relative to the baseline across each environment parameter's range."""
    env = inputs.environment
    rows, curves = [], []
    for field, lo, hi in inputs.sensitivity_ranges:
        values = np.linspace(lo, hi, SENSITIVITY_POINTS)
        for j, d in enumerate(CURVE_DIAMETERS_M):
            base_rate = float(meteoroids.fracture_rate(env, d))
            rel = [
                float(meteoroids.fracture_rate(dataclasses.replace(env, **{field: v}), d))
                / base_rate
                for v in values
            ]
            params = {"field": field, "baseline": getattr(env, field), "diameter_index": j}
            curves.append(Curve(values, np.asarray(rel), params | {"diameter_m": d}))
            rows.append(
                {
                    "parameter": field,
                    "diameter_m": d,
                    "low": lo,
                    "high": hi,
                    "rate_ratio_low": rel[0],
                    "rate_ratio_high": rel[-1],
                }
            )
    return rows, curves


def percent_excess(exact: float, source: float) -> float:
    """How far, in per cent, the exact value lies above the source's."""
    return 100 * (exact / source - 1)


def rod_sets_risk(
    environment: meteoroids.Environment,
    rods: tuple[meteoroids.RodSet, ...],
    mission_life_years: float,
    flux_model_min_mass_g: float,
    seconds_per_year_s: float,
) -> tuple[list[dict], float, float]:
    """Risk of every rod set over ``mission_life_years``; the sets' summed expectation and the
    probability of at least one fracture among them."""
    risk = meteoroids.structure_risk(
        environment,
        list(rods),
        mission_life_years * seconds_per_year_s,
        flux_model_min_mass_g,
        seconds_per_year_s,
    )
    expected = float(np.sum([row["expected_fractures"] for row in risk])) if risk else 0.0
    return risk, expected, float(meteoroids.fracture_probability(expected))


def structure_study(inputs: MeteoroidInputs) -> tuple[list[dict], float, float]:
    """Risk of every rod set over the mission life; the structure's expectation and P."""
    return rod_sets_risk(
        inputs.environment,
        inputs.rods,
        inputs.mission_life_years,
        inputs.flux_model_min_mass_g,
        inputs.seconds_per_year_s,
    )


def worst_rod_set(risk: list[dict]) -> dict | None:
    """The rod set with the most expected fractures (the first of equals), or None."""
    if not risk:
        return None
    return max(risk, key=lambda row: row["expected_fractures"])


def ledger_facts(inputs: MeteoroidInputs, results_so_far: Mapping) -> dict:
    """The computed facts the ledger's and the notes' words are filled from."""
    r = results_so_far
    env, impact, carried = inputs.environment, inputs.impact, inputs.carried_digits
    pointing, source_chain = r["pointing"], r["source_chain"]
    exact_law, source_law = r["exact_law"], r["source_law"]
    momentum_only = {"particle_momentum_ns": carried["particle_momentum_ns"]}
    momentum_chain = meteoroids.reflector_pointing(impact, momentum_only)
    c7_printed = pointing["particle_momentum_ns"] / (
        impact.inertia_shape_factor * math.sqrt(2) * impact.areal_mass * impact.diameter**3
    )
    examples, risk = r["examples"], r["risk"]
    return {
        "law_digits": dict(inputs.rate_law_digits),
        "carried_u_km_s": meteoroids.significant(r["u"], inputs.rate_law_digits["rms_speed_m_s"])
        / 1000,
        "carried_mstar_exponent": meteoroids.significant(
            r["mstar_exp"], inputs.rate_law_digits["critical_mass_exponent"]
        ),
        "u_km_s": r["u"] / 1000,
        "average_speed_km_s": env.average_speed_m_s / 1000,
        "mass_exponent": env.mass_exponent,
        "source_law": dict(source_law),
        "exact_law": dict(exact_law),
        "source_rate_per_m_year": source_law["rate_coefficient_per_m_s"]
        * inputs.seconds_per_year_s,
        "k_exact_lower": exact_law["number_density_constant"]
        < source_law["number_density_constant"],
        "k_excess_percent": percent_excess(
            exact_law["number_density_constant"], source_law["number_density_constant"]
        ),
        "rate_excess_percent": percent_excess(
            exact_law["rate_coefficient_per_m_s"], source_law["rate_coefficient_per_m_s"]
        ),
        "rate_per_m_s": r["rate_s"],
        "pointing": dict(pointing),
        "source_chain": dict(source_chain),
        "source_damping": r["source_damping"],
        "damping": r["damping"],
        "chain_excess_percent": {
            key: percent_excess(pointing[key], source_chain[key])
            for key in (
                "single_impact_error_times_omega",
                "undamped_error_rad",
                "damped_error_coefficient",
                "life_amplification",
            )
        },
        "damping_excess_percent": percent_excess(r["damping"], r["source_damping"]),
        "momentum_chain": dict(momentum_chain),
        "momentum_damping": meteoroids.reflector_damping(
            impact, inputs.allowed_error_rad, momentum_only
        ),
        "impacts_carried": meteoroids.significant(
            source_chain["impacts_in_life"], carried["impacts_in_life"]
        ),
        "c7_printed": c7_printed,
        "c7_ratio": c7_printed / pointing["single_impact_error_times_omega"],
        "examples": examples,
        "one_mm_ten_years": float(
            meteoroids.fracture_probability(10 * examples[1]["expected_fractures"])
        ),
        "eq8": eq8_exponents(impact),
        "rods_below_model": sum(1 for row in risk if not row["in_flux_model_range"]),
        "rod_sets": len(risk),
        "flux_model_min_mass_g": inputs.flux_model_min_mass_g,
    }


def run(inputs: MeteoroidInputs) -> MeteoroidResults:
    """The whole stage: chapter 4's law and checks, the worked cases, Appendix C, the structure."""
    env, impact, year = inputs.environment, inputs.impact, inputs.seconds_per_year_s
    u = env.rms_speed_m_s
    mstar_coef, mstar_exp = env.critical_mass_law()
    rate_s, rate_yr, rate_exp = meteoroids.fracture_rate_law(env, year)
    pointing = meteoroids.reflector_pointing(impact)
    damping = meteoroids.damping_for_error(
        pointing["damped_error_coefficient"], inputs.allowed_error_rad
    )
    risk, structure_expected, structure_probability = structure_study(inputs)
    sensitivity, sensitivity_curves = sensitivity_study(inputs)
    g = np.geomspace(*DAMPING_GRID_1)
    checks = derivation_checks(env, rate_s)
    ratio_exponent = env.gamma * env.velocity_exponent / (2 * env.mass_exponent)
    parts = {
        "u": u,
        "mstar_exp": mstar_exp,
        "rate_s": rate_s,
        # the chapter's and the appendix's own arithmetic: each step carried at its printed digits
        "source_law": meteoroids.rate_law_chain(env, inputs.rate_law_digits),
        "exact_law": meteoroids.rate_law_chain(env),
        "examples": worked_examples(inputs),
        "pointing": pointing,
        "damping": damping,
        "source_chain": meteoroids.reflector_pointing(impact, inputs.carried_digits),
        "source_damping": meteoroids.reflector_damping(
            impact, inputs.allowed_error_rad, inputs.carried_digits
        ),
        "risk": risk,
    }
    return MeteoroidResults(
        rms_speed_m_s=u,
        swept_area_ratio=meteoroids.swept_area_ratio(
            env.gamma, env.mass_exponent, env.velocity_exponent
        ),
        ratio_exponent=ratio_exponent,
        critical_mass_coefficient_g=mstar_coef,
        critical_mass_exponent=mstar_exp,
        rate_per_m_s=rate_s,
        rate_per_m_year=rate_yr,
        rate_exponent=rate_exp,
        source_law=parts["source_law"],
        exact_law=parts["exact_law"],
        checks=checks,
        examples=parts["examples"],
        pointing=pointing,
        damping=damping,
        source_chain=parts["source_chain"],
        source_damping=parts["source_damping"],
        risk=risk,
        structure_expected=structure_expected,
        structure_probability=structure_probability,
        probability_by_diameter=probability_by_diameter(inputs),
        probability_by_length=probability_by_length(inputs),
        sensitivity=sensitivity,
        sensitivity_curves=sensitivity_curves,
        damping_curve=Curve(g, pointing["damped_error_coefficient"] / np.sqrt(g), {}),
        allowed_error_rad=inputs.allowed_error_rad,
        mission_life_years=inputs.mission_life_years,
        seconds_per_year_s=year,
        reflector_life_years=impact.life / year,
        ratio_denominator=env.gamma / env.mass_exponent - 1,
        ratio_gamma_argument=2 + ratio_exponent,
        source_rate_per_m_year=parts["source_law"]["rate_coefficient_per_m_s"] * year,
        quadrature_factors={
            "flux": checks[0]["quadrature"] / u,
            "cylinder": checks[1]["quadrature"] / u,
            "average_speed": checks[2]["quadrature"] / u,
        },
        largest_check_difference=max(abs(row["relative_difference"]) for row in checks),
        momentum_as_used_ns=meteoroids.significant(
            parts["source_chain"]["particle_momentum_ns"],
            inputs.carried_digits["particle_momentum_ns"],
        ),
        one_mm_ten_years=float(
            meteoroids.fracture_probability(10 * parts["examples"][1]["expected_fractures"])
        ),
        facts=ledger_facts(inputs, parts),
    )
