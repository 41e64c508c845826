"""Pointing study, the chapter (seed 003 ch. 1 without Appendix C; Chapter 4, the stability
appendices and Appendix F are `studies.pointing_control`, `studies.pointing_stability` and
`studies.pointing_feedback`).

Pure functions from the rule's keys (:func:`build_inputs`), the published values as printed and
the 1976 Standard Atmosphere's densities to a :class:`ChapterResults` (:func:`run`): the scored
rows with the ledger entries that explain them, the tables as plain records, the curves the
figures draw and the facts the ledger's and notes' words are filled from. The parts are
`studies.pointing_torques` (environment and disturbing torques) and `studies.pointing_errors`
(pointing errors); each scores its rows on one :class:`studies.pointing_common.ScoreSheet`, in
the order the chapter computes them. No file I/O, no LaTeX, no plotting.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from lss import pointing as pt
from studies.pointing_common import Environment, ScoreSheet
from studies.pointing_errors import anchor_study, example_study, feed_study, thermal_study
from studies.pointing_torques import (
    atmosphere_study,
    coefficients_study,
    crossover_study,
    moment_table_study,
    omega_table_study,
    penumbra_study,
)

PRESSURE_FIGURE_POINTS = 400
PRESSURE_FIGURE_TOP_KM = 36000.0
DRAG_CURVE_REACH_KM = 200
PITCH_FIGURE_AXIS = (-1, 5, 100)
ANCHOR_FIGURE_POINTS = 200


def pressure_curves(block: Mapping, env: Environment) -> dict:
    """Figure 1: the drag pressure of the table, and the equivalent pressures of the gravity
    gradient for each unbalance, against altitude."""
    table_km = block["drag_table_altitudes_km"]
    heights = np.linspace(table_km[0], PRESSURE_FIGURE_TOP_KM, PRESSURE_FIGURE_POINTS)
    drag = [env.drag_pressure(h) for h in heights if h <= table_km[-1] + DRAG_CURVE_REACH_KM]
    gradient = {
        unbalance: [
            pt.gravity_gradient_equivalent_pressure(env.orbital_rate_squared(h), unbalance)
            for h in heights
        ]
        for unbalance in block["unbalances_kg_per_m"]
    }
    return {"heights_km": heights, "drag": drag, "gravity_gradient": gradient}


def pitch_curves(
    block: Mapping, env: Environment, solar_coefficient: float
) -> dict[str, list[tuple[float, np.ndarray]]]:
    """Figures 3 and 5: the steady drag pitch (stated C_m) and the second-harmonic solar pitch
    (design p_s, amplification) against C_i m'D, one curve per altitude."""
    ci_md = np.logspace(*PITCH_FIGURE_AXIS)
    stated_moment = block["example_moment_coefficient_1"]
    amplification = block["second_harmonic_amplification_1"]
    design_pressure = block["solar_pressure_design_pa"]
    steady = [
        (
            h,
            pt.steady_pitch_error(
                stated_moment, env.drag_pressure(h), 1.0, env.orbital_rate_squared(h), ci_md
            ),
        )
        for h in block["figure_altitudes_km"]
    ]
    harmonic = [
        (
            h,
            abs(amplification)
            * pt.steady_pitch_error(
                solar_coefficient, design_pressure, 1.0, env.orbital_rate_squared(h), ci_md
            ),
        )
        for h in block["figure_harmonic_altitudes_km"]
    ]
    return {"ci_md": ci_md, "steady": steady, "harmonic": harmonic}


def anchor_curves(block: Mapping, env: Environment, coefficients: list[dict]) -> dict:
    """Figure 4: the least anchor parameter (Eq 68, exact C_m) against altitude per f/D."""
    table_km = block["drag_table_altitudes_km"]
    heights = np.linspace(table_km[0], table_km[-1], ANCHOR_FIGURE_POINTS)
    curves = {
        row["f_over_d"]: [
            pt.minimum_anchor_parameter(
                row["cm"], env.drag_pressure(h), env.orbital_rate_squared(h)
            )
            for h in heights
        ]
        for row in coefficients
    }
    return {"heights_km": heights, "by_focal_ratio": curves}


@dataclass(frozen=True)
class ChapterInputs:
    """The rule's keys of the ``pointing`` block, its Earth environment, the published values
    as printed, the speed of light and the 1976 Standard Atmosphere's densities."""

    block: Mapping
    environment: Environment
    printed: Mapping[str, str]
    speed_of_light_m_per_s: float
    atmosphere_altitudes_km: tuple[float, ...]
    atmosphere_densities_kg_per_m3: tuple[float, ...]
    # a published fit to the same table, ln rho = sum of c_k z^k per altitude band (z in km):
    # (band start in km, coefficients from z^4 down to z^0); empty: no comparison
    atmosphere_fit_bands: tuple[tuple[float, tuple[float, ...]], ...] = ()


def fitted_density(altitude_km: float, bands: tuple[tuple[float, tuple[float, ...]], ...]) -> float:
    """The density (kg/m^3) of a fit ln rho = sum of c_k z^k at ``altitude_km``, from the band
    that starts highest at or below it (coefficients from the highest power down)."""
    _, coefficients = max((band for band in bands if band[0] <= altitude_km), key=lambda b: b[0])
    highest = len(coefficients) - 1
    return math.exp(sum(c * altitude_km ** (highest - k) for k, c in enumerate(coefficients)))


def fit_deviation_greatest_percent(inputs: ChapterInputs) -> float:
    """The largest relative difference (per cent) between the atmosphere table's densities and
    the published fit to it (NaN without a fit)."""
    if not inputs.atmosphere_fit_bands:
        return math.nan
    return max(
        100 * abs(density / fitted_density(altitude, inputs.atmosphere_fit_bands) - 1)
        for altitude, density in zip(
            inputs.atmosphere_altitudes_km, inputs.atmosphere_densities_kg_per_m3, strict=True
        )
    )


@dataclass(frozen=True)
class ChapterResults:
    inputs: ChapterInputs
    scored: tuple[dict, ...]  # id, reproduced, ledger, prediction: in the order computed
    tables: Mapping[str, list[dict]]  # omega, atmosphere, coefficients, moments, feeds, thermal
    values: Mapping  # what the macros and the headline show, by name
    curves: Mapping  # what the figures draw
    facts: Mapping


def build_inputs(
    block: Mapping,
    printed: Mapping[str, str],
    speed_of_light_m_per_s: float,
    atmosphere_altitudes_km,
    atmosphere_densities_kg_per_m3,
    atmosphere_fit_bands=(),
) -> ChapterInputs:
    return ChapterInputs(
        block=block,
        environment=Environment.from_block(block),
        printed=dict(printed),
        speed_of_light_m_per_s=speed_of_light_m_per_s,
        atmosphere_altitudes_km=tuple(atmosphere_altitudes_km),
        atmosphere_densities_kg_per_m3=tuple(atmosphere_densities_kg_per_m3),
        atmosphere_fit_bands=tuple(
            (float(start), tuple(float(c) for c in coefficients))
            for start, coefficients in atmosphere_fit_bands
        ),
    )


def run(inputs: ChapterInputs) -> ChapterResults:
    """The chapter's parts in the order the source takes them (the scored rows keep it)."""
    block, env = inputs.block, inputs.environment
    sheet = ScoreSheet(inputs.printed)
    focal_ratio = block["control_focal_ratio_1"]
    solar_coefficient = pt.solar_moment_coefficient(
        focal_ratio, math.radians(block["sun_angle_deg"])
    )
    exact_moment = pt.drag_moment_coefficient(focal_ratio)
    penumbra = penumbra_study(block, env, sheet, inputs.speed_of_light_m_per_s)
    omega_rows, omega_facts = omega_table_study(block, env, sheet)
    atmosphere_rows, atmosphere_facts = atmosphere_study(
        block,
        env,
        sheet,
        list(inputs.atmosphere_altitudes_km),
        list(inputs.atmosphere_densities_kg_per_m3),
    )
    coefficient_rows, coefficient_facts = coefficients_study(block, sheet)
    moment_rows, moment_facts = moment_table_study(block, env, sheet, coefficient_rows)
    crossover = crossover_study(block, env, sheet, solar_coefficient, exact_moment)
    feed_rows, example, feed_facts = feed_study(block, sheet)
    example_values = example_study(block, env, sheet, example, solar_coefficient, exact_moment)
    anchor = anchor_study(block, env, sheet, exact_moment)
    thermal_rows, thermal_facts = thermal_study(block, sheet)
    series_terms = block["moment_series_terms"]
    values = {
        **penumbra,
        **crossover,
        **example_values,
        **anchor,
        "exact_moment_coefficient": exact_moment,
        "cap_ratio": coefficient_facts["cap_ratio"],
        "omega_offset_greatest_percent": omega_facts["omega_offset_greatest_percent"],
        "density_ratio_least": atmosphere_facts["density_ratio_least"],
        "density_ratio_greatest": atmosphere_facts["density_ratio_greatest"],
        "atmosphere_fit_greatest_percent": fit_deviation_greatest_percent(inputs),
        "moment_table_pressure": moment_facts["moment_table_pressure"],
        "leading_moment_at_two": pt.drag_moment_coefficient_series(2.0, series_terms),
        "exact_moment_at_two": pt.drag_moment_coefficient(2.0),
        "example_coefficient": example.coefficient,
        "example_inertia_ratio": example.ratio,
        "solar_pressure_crossover_km": env.altitude_km(block["solar_pressure_pa"]),
    }
    facts = {
        **penumbra,
        **omega_facts,
        **atmosphere_facts,
        **coefficient_facts,
        **moment_facts,
        **crossover,
        **feed_facts,
        **example_values,
        **anchor,
        **thermal_facts,
        "sun_angle_deg": block["sun_angle_deg"],
        "printed": {key: sheet.text(key) for key in inputs.printed},
    }
    return ChapterResults(
        inputs=inputs,
        scored=sheet.records(),
        tables={
            "coefficients": coefficient_rows,
            "moments": moment_rows,
            "atmosphere": atmosphere_rows,
            "omega": omega_rows,
            "feeds": feed_rows,
            "thermal": thermal_rows,
        },
        values=values,
        curves={
            "pressures": pressure_curves(block, env),
            "pitch": pitch_curves(block, env, solar_coefficient),
            "anchor": anchor_curves(block, env, coefficient_rows),
        },
        facts=facts,
    )
