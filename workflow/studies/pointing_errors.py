"""Pointing study, the chapter's pointing errors (seed 003 Secs. 3.5, 5.1, 5.3 and App. A): the
least feed mass for gravity-gradient stability (:func:`feed_study`), the example's pitch errors
(:func:`example_study`), the anchor example and roll factor (:func:`anchor_study`) and the
thermal error of the feed supports (:func:`thermal_study`).

Each function scores its rows on the chapter's :class:`studies.pointing_common.ScoreSheet`, in
the order the chapter computes them, and returns its values, table records and the facts its
ledger entries are filled from. Pure: no file I/O, no LaTeX.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from lss import pointing as pt
from pipeline.scoring import format_prediction, span_prediction
from studies.pointing_common import KM, Environment, ScoreSheet, focal_ratio_tag

# The differential strain at which the exact two-support geometry is compared with Eq A-2's
# small-strain limit: a strain well above any thermal one.
THERMAL_CHECK_STRAIN = 1e-3


def thermal_study(block: Mapping, sheet: ScoreSheet) -> tuple[list[dict], dict]:
    """Appendix A: Delta eps/theta of supports from the rim to the focus of a sphere of radius
    2f and of a paraboloid (Eq A-2), the exact two-support geometry, and the allowable strain
    of the example; scores the table's entries (the configured support shape) and the
    allowable strain. Returns the table's rows and the facts of its ledger entry."""
    shape = block["feed_support_shape"]
    rows = []
    for focal_ratio in block["focal_ratios_1"]:
        exact = THERMAL_CHECK_STRAIN / pt.thermal_pointing_error_exact(
            focal_ratio, THERMAL_CHECK_STRAIN, shape
        )
        rows.append(
            {
                "f_over_d": focal_ratio,
                "sphere": pt.strain_per_pointing_error(focal_ratio, "sphere"),
                "paraboloid": pt.strain_per_pointing_error(focal_ratio, "paraboloid"),
                "exact_1e3": exact,
                "printed": sheet.number(f"appA_ratio_{focal_ratio_tag(focal_ratio)}"),
                "support_over_d": pt.feed_support_length(focal_ratio, shape),
            }
        )
        sheet.put(
            f"appA_ratio_{focal_ratio_tag(focal_ratio)}",
            pt.strain_per_pointing_error(focal_ratio, shape),
        )
    sheet.put(
        "appA_allowable",
        block["allowable_pointing_error_rad"]
        * pt.strain_per_pointing_error(block["control_focal_ratio_1"], shape),
    )
    return rows, {"thermal": rows, "feed_support_shape": shape}


def feed_study(block: Mapping, sheet: ScoreSheet) -> tuple[list[dict], pt.Inertia, dict]:
    """Secs. 3.5, 5.1 and Eq 53: the least feed-to-reflector mass ratio for I_zz > I_xx by
    reflector model (paraboloid or sphere of radius 2f, mass per unit surface or aperture
    area), the table's model scored with the explanation of its loose f/D = 2 entry, and the
    example's C_i and I_zz/I_xx. Returns the table's rows, the example and the facts."""
    shape, distribution = block["reflector_shape"], block["reflector_mass_distribution"]
    # the feed table follows App. B's reflector (a sphere of radius 2f), Eq 53 the paraboloid
    feed_shape = block["feed_table_reflector_shape"]
    feed_distribution = block["feed_table_mass_distribution"]
    models = [(shape, mass) for shape in pt.SHAPES for mass in pt.MASS_DISTRIBUTIONS]
    rows = []
    for focal_ratio in block["focal_ratios_1"]:
        tag = focal_ratio_tag(focal_ratio)
        row = {"f_over_d": focal_ratio, "printed": sheet.number(f"s51_feed_{tag}")}
        for model_shape, model_mass in models:
            row[f"{model_shape}_{model_mass}"] = pt.minimum_feed_ratio(
                focal_ratio, model_shape, model_mass
            )
        chosen = row[f"{feed_shape}_{feed_distribution}"]
        ratios = [row[f"{model_shape}_{model_mass}"] for model_shape, model_mass in models]
        rows.append(row)
        for section in ("s35", "s51"):
            key = f"{section}_feed_{tag}"
            sheet.put(key, chosen)
            # the explanation: a loose rounding below every reflector model
            sheet.explain(
                key,
                "pointing-feed-mass",
                sheet.number(key) < min(ratios),
                span_prediction(sheet.number(key), ratios) if key in sheet.printed else "",
            )
    focal_ratio, feed_ratio = block["control_focal_ratio_1"], block["example_feed_ratio_1"]
    example = pt.reflector_feed_inertia(focal_ratio, feed_ratio, shape, distribution)
    variants = [
        {
            "model": f"{model_shape}/{model_mass}",
            "inertia": pt.reflector_feed_inertia(focal_ratio, feed_ratio, model_shape, model_mass),
        }
        for model_shape, model_mass in models
    ]
    sheet.put("eq53_ci", example.coefficient)
    sheet.put("s53_ci", example.coefficient)
    sheet.put("eq53_ratio", example.ratio)
    facts = {
        "reflector_shape": shape,
        "reflector_mass_distribution": distribution,
        "feed_table_shape": feed_shape,
        "feed_table_distribution": feed_distribution,
        "feed_models": [
            {
                "model": f"{model_shape}/{model_mass}",
                "ratios": [row[f"{model_shape}_{model_mass}"] for row in rows],
            }
            for model_shape, model_mass in models
        ],
        "feed_variants": variants,
    }
    return rows, example, facts


def table_rate_squared(block: Mapping, altitude_km: float) -> float:
    """Omega^2 by the Sec. 5.1 table's formula G R^2/(R + h)^3, with the chapter's G and its
    round radius."""
    return pt.orbital_rate_squared_from_gravity(
        block["omega_table_gravity_m_per_s2"],
        block["omega_table_earth_radius_m"],
        altitude_km * KM,
    )


def example_study(
    block: Mapping,
    env: Environment,
    sheet: ScoreSheet,
    example: pt.Inertia,
    solar_coefficient: float,
    exact_moment_coefficient: float,
) -> dict:
    """Sec. 5.1, Eqs 53-60: the steady drag pitch and the second-harmonic solar pitch of the
    example at its altitude, with the stated inputs (C_m, Omega^2) and the consistent ones,
    scored, with the explanations of the misprinted Omega^2 and p_s. Returns the values, which
    are also the facts of the two ledger entries."""
    stated_moment = block["example_moment_coefficient_1"]
    design_pressure = block["solar_pressure_design_pa"]
    stated_rate = block["example_omega_squared_rad2_per_s2"]
    altitude_km = block["example_altitude_km"]
    rate = env.orbital_rate_squared(altitude_km)
    rate_table = table_rate_squared(block, altitude_km)
    sheet.put("eq53_omega2", rate_table)
    # the explanation: one misprinted digit of the table's value
    sheet.explain(
        "eq53_omega2", "pointing-eq53-omega", sheet.one_digit_apart("eq53_omega2"), "one_digit"
    )
    pressure = env.drag_pressure(altitude_km)
    coefficient = example.coefficient
    theta0 = pt.steady_pitch_error(stated_moment, pressure, coefficient, stated_rate, 1.0)
    theta0_consistent = pt.steady_pitch_error(
        exact_moment_coefficient, pressure, coefficient, rate, 1.0
    )
    sheet.put("eq53_pitch", theta0)
    sheet.put("s51_md_limit", theta0 / block["pointing_tolerance_rad"])
    pitch_frequency = pt.pitch_frequency_ratio(example.ratio)
    sheet.put("eq56_frequency", pitch_frequency)
    amplification = pt.amplification(block["harmonic_order_1"] / pitch_frequency)
    sheet.put("eq57_amplification", amplification)
    sheet.put("eq59_kp", solar_coefficient)
    sheet.put("eq59_ps", design_pressure)
    theta2 = (
        pt.steady_pitch_error(solar_coefficient, design_pressure, coefficient, stated_rate, 1.0)
        * amplification
    )
    theta2_consistent = (
        pt.steady_pitch_error(solar_coefficient, design_pressure, coefficient, rate, 1.0)
        * amplification
    )
    sheet.put("eq60_pitch", theta2)
    printed_pressure = sheet.number("eq59_ps")
    theta2_printed_pressure = theta2 * printed_pressure / design_pressure
    # the explanation: Eq 60 follows from the design p_s and not from the printed one
    sheet.explain(
        "eq59_ps",
        "pointing-eq59-ps",
        sheet.matches("eq60_pitch", theta2)
        and not sheet.matches("eq60_pitch", theta2_printed_pressure),
        # the printed p_s is the design value with its decimal point moved
        format_prediction("scaled", 10.0 ** round(math.log10(printed_pressure / design_pressure))),
    )
    return {
        "example_altitude_km": altitude_km,
        "rate_squared": rate,
        "table_rate_squared": rate_table,
        "theta0": theta0,
        "theta0_consistent": theta0_consistent,
        "pitch_frequency": pitch_frequency,
        "amplification": amplification,
        "theta2": theta2,
        "theta2_consistent": theta2_consistent,
        "theta2_printed_pressure": theta2_printed_pressure,
        "design_pressure": design_pressure,
    }


def anchor_study(
    block: Mapping, env: Environment, sheet: ScoreSheet, exact_moment_coefficient: float
) -> dict:
    """Sec. 5.3, Eqs 68-69: the least anchor parameter (m' z_a m_a/m_r) at the anchor's
    altitude and the cable length, scored, with every reading of Eq 68 behind the explanation
    of Figure 4's value; the roll restoring factor of the cable; the range of m'D. Returns the
    values, which are also the facts of the two ledger entries."""
    stated_moment = block["example_moment_coefficient_1"]
    altitude_km = block["anchor_altitude_km"]
    margin = block["anchor_margin_1"]
    mass_per_area = block["anchor_mass_per_area_kg_per_m2"]
    mass_ratio = block["anchor_mass_ratio_1"]
    rate = env.orbital_rate_squared(altitude_km)
    pressure = env.drag_pressure(altitude_km)
    minimum = pt.minimum_anchor_parameter(stated_moment, pressure, rate)
    minimum_exact = pt.minimum_anchor_parameter(exact_moment_coefficient, pressure, rate)
    sheet.put("eq68_example", minimum)
    length = pt.anchor_cable_length(minimum, margin, mass_per_area, mass_ratio)
    # Eq 69 as the source evaluates it: with the minimum read from Figure 4, as printed
    printed_minimum = sheet.number("eq68_example")
    length_printed = pt.anchor_cable_length(printed_minimum, margin, mass_per_area, mass_ratio)
    sheet.put("eq69_length", length_printed)
    needed_pressure = printed_minimum * 3 * rate / (2 * stated_moment)
    # Eq 68 at the anchor's altitude by every reading: either C_m, the table read log-linearly
    # or linearly, Omega^2 exact or by the Sec. 5.1 table's formula
    readings = {}
    for moment_name, moment in (
        ("printed C_m", stated_moment),
        ("exact C_m", exact_moment_coefficient),
    ):
        for law in ("log", "linear"):
            for rate_name, rate_value in (
                ("exact Omega^2", rate),
                ("table Omega^2", table_rate_squared(block, altitude_km)),
            ):
                readings[(moment_name, law, rate_name)] = pt.minimum_anchor_parameter(
                    moment, env.drag_pressure(altitude_km, law), rate_value
                )
    highest = max(readings.values())
    # the explanation: Figure 4 lies above every reading of Eq 68 with the chapter's atmosphere
    sheet.explain(
        "eq68_example",
        "pointing-anchor",
        printed_minimum > highest,
        span_prediction(printed_minimum, readings.values()),
    )
    # a figure drawn through the table's rows on either side of the altitude alone (log-linear,
    # its own row left out): a reading that the text does not state, reported beside the others
    altitude_m = altitude_km * KM
    lower = max(h for h in env.table_altitudes_m if h < altitude_m)
    upper = min(h for h in env.table_altitudes_m if h > altitude_m)
    kept = [i for i, h in enumerate(env.table_altitudes_m) if h in (lower, upper)]
    skipping = pt.minimum_anchor_parameter(
        stated_moment,
        pt.drag_pressure(
            altitude_m,
            [env.table_altitudes_m[i] for i in kept],
            [env.table_pressures_pa[i] for i in kept],
            "log",
        ),
        rate,
    )
    anchor_over_system = mass_ratio / (1 + block["example_feed_ratio_1"])
    roll_factors = []
    for ratio in block["figure_harness_ratios_1"]:
        distance = pt.anchor_distance(1.0, anchor_over_system, 1.0, ratio)
        roll_factors.append(
            {
                "harness_ratio": ratio,
                "exact": pt.roll_restoring_factor(ratio, 1.0, distance),
                "approximate": 1 + ratio / 4,
            }
        )
    sheet.put(
        "s53_md_min", block["mass_per_area_range_kg_per_m2"][0] * block["diameter_range_m"][0]
    )
    sheet.put(
        "s53_md_max", block["mass_per_area_range_kg_per_m2"][1] * block["diameter_range_m"][1]
    )
    return {
        "anchor_altitude_km": altitude_m / KM,
        "anchor_pressure": pressure,
        "anchor_rate_squared": rate,
        "anchor_minimum": minimum,
        "anchor_minimum_exact": minimum_exact,
        "anchor_length_m": length,
        "anchor_length_km": length / KM,
        "anchor_length_printed_m": length_printed,
        "anchor_length_excess_percent": 100 * (length / length_printed - 1),
        "anchor_needed_pressure": needed_pressure,
        "anchor_needed_excess_percent": 100 * (needed_pressure / pressure - 1),
        "anchor_readings": len(readings),
        "anchor_least_reading": min(readings.values()),
        "anchor_highest_reading": highest,
        "anchor_highest_reading_name": max(readings, key=readings.get),
        "anchor_lower_km": lower / KM,
        "anchor_upper_km": upper / KM,
        "anchor_skipping": skipping,
        "anchor_skipping_matches": sheet.matches("eq68_example", skipping),
        "anchor_margin": margin,
        "anchor_mass_per_area": mass_per_area,
        "anchor_mass_ratio": mass_ratio,
        "anchor_over_system": anchor_over_system,
        "roll_factors": roll_factors,
    }
