"""Pointing study, the chapter (seed 003 ch. 1 without Appendix C; Chapter 4, the stability
appendices and Appendix F are `studies.pointing_control`, `studies.pointing_stability` and
`studies.pointing_feedback`).

Pure functions from the rule's keys (:func:`build_inputs`), the published values as printed and
the 1976 Standard Atmosphere's densities to a :class:`ChapterResults` (:func:`run`): the scored
rows with the ledger entries that explain them, the tables as plain records, the curves the
figures draw and the facts the ledger's and notes' words are filled from. Each part
(:func:`penumbra_study`, :func:`omega_table_study`, :func:`atmosphere_study`,
:func:`coefficients_study`, :func:`moment_table_study`, :func:`crossover_study`,
:func:`feed_study`, :func:`example_study`, :func:`anchor_study`, :func:`thermal_study`) scores
its rows on the chapter's :class:`studies.pointing_common.ScoreSheet`, in the order the chapter
computes them, with the searches behind its explanations. No file I/O, no LaTeX, no plotting.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from lss import pointing as pt
from pipeline.io import round_off_bound
from pipeline.scoring import format_prediction, span_prediction
from studies.pointing_common import KM, Environment, ScoreSheet

# The published ids' tags of the chapter's focal ratios (f/D = 0.5 is "05").
FOCAL_RATIO_TAGS = {0.5: "05", 1.0: "10", 2.0: "20"}
# The differential strain at which the exact two-support geometry is compared with Eq A-2's
# small-strain limit: a strain well above any thermal one.
THERMAL_CHECK_STRAIN = 1e-3


def focal_ratio_tag(focal_ratio: float) -> str:
    return FOCAL_RATIO_TAGS.get(focal_ratio, f"{focal_ratio:g}".replace(".", ""))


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
    models = [(s, m) for s in pt.SHAPES for m in pt.MASS_DISTRIBUTIONS]
    rows = []
    for focal_ratio in block["focal_ratios_1"]:
        tag = focal_ratio_tag(focal_ratio)
        row = {"f_over_d": focal_ratio, "printed": sheet.number(f"s51_feed_{tag}")}
        for s, m in models:
            row[f"{s}_{m}"] = pt.minimum_feed_ratio(focal_ratio, s, m)
        chosen = row[f"{feed_shape}_{feed_distribution}"]
        ratios = [row[f"{s}_{m}"] for s, m in models]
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
        {"model": f"{s}/{m}", "inertia": pt.reflector_feed_inertia(focal_ratio, feed_ratio, s, m)}
        for s, m in models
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
            {"model": f"{s}/{m}", "ratios": [row[f"{s}_{m}"] for row in rows]} for s, m in models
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


def penumbra_study(
    block: Mapping, env: Environment, sheet: ScoreSheet, speed_of_light_m_per_s: float
) -> dict:
    """Secs. 3.1 and 3.3: the penumbra crossing time and length against the orbital period at
    the penumbra's altitude, scored, with the Sun's angular diameter over the year behind the
    explanation of the printed period ratio; the solar pressure 2 S/c of a perfect reflector.
    Returns the values, which are also the facts of the ledger entry."""
    altitude_m = block["penumbra_altitude_km"] * KM
    mu, radius = env.gravitational_parameter_m3_per_s2, env.earth_radius_m
    sun_diameter = pt.sun_angular_diameter(block["sun_radius_m"], block["astronomical_unit_m"])
    crossing_s, crossing_length_m = pt.penumbra_crossing(mu, radius, altitude_m, sun_diameter)
    period = pt.orbital_period(mu, radius, altitude_m)
    sheet.put("s31_penumbra_time", crossing_s)
    sheet.put("s33_penumbra_length", crossing_length_m / KM)
    sheet.put("s33_period_over_penumbra", period / crossing_s)
    # the ratio is 2 pi over the Sun's angular diameter at any altitude: its range over the year
    ratios = [
        2 * math.pi / pt.sun_angular_diameter(block["sun_radius_m"], distance)
        for distance in block["sun_distance_range_m"]
    ]
    printed_ratio = sheet.number("s33_period_over_penumbra")
    # the explanation: the stated ratio lies beyond every distance of the Sun
    sheet.explain(
        "s33_period_over_penumbra",
        "pointing-penumbra-fraction",
        printed_ratio > max(ratios),
        span_prediction(printed_ratio, ratios),
    )
    solar_pressure = 2 * block["solar_constant_w_per_m2"] / speed_of_light_m_per_s
    sheet.put("s33_ps", solar_pressure)
    return {
        "penumbra_altitude_km": altitude_m / KM,
        "penumbra_time_s": crossing_s,
        "penumbra_length_km": crossing_length_m / KM,
        "period_s": period,
        "period_over_penumbra": period / crossing_s,
        "penumbra_over_period": crossing_s / period,
        "orbital_rate_rad_per_s": 2 * math.pi / period,
        "sun_diameter_deg": math.degrees(sun_diameter),
        "least_period_ratio": min(ratios),
        "greatest_period_ratio": max(ratios),
        "reflected_solar_pressure_pa": solar_pressure,
    }


def omega_table_study(block: Mapping, env: Environment, sheet: ScoreSheet) -> tuple[list, dict]:
    """Sec. 5.1's table of Omega^2 against altitude: the table's own formula G R^2/(R + h)^3
    (the chapter's G and a round radius) against mu/(R + h)^3, scored (an entry the formula
    misses names the entry), and the synchronous orbit from the sidereal day. Returns the
    table's rows and the facts of its ledger entry."""
    gravity = block["omega_table_gravity_m_per_s2"]
    radius = block["omega_table_earth_radius_m"]
    mu = env.gravitational_parameter_m3_per_s2
    keys = [key for key in sheet.printed if key.startswith("s51_omega2_")]
    rows = []
    for key in keys:
        tail = key.rsplit("_", 1)[1]
        if tail == "geo":
            exact = pt.synchronous_rate_squared(block["sidereal_day_s"])
            altitude_km = (mu / exact) ** (1 / 3) / KM - env.earth_radius_m / KM
            table = exact  # a rate, not a radius: the sidereal day fixes it
        else:
            altitude_km = float(tail)
            exact = env.orbital_rate_squared(altitude_km)
            table = pt.orbital_rate_squared_from_gravity(gravity, radius, altitude_km * KM)
        rows.append(
            {
                "altitude_km": altitude_km,
                "synchronous": tail == "geo",
                "omega2_e6": table * 1e6,
                "omega2_exact_e6": exact * 1e6,
                "printed": sheet.number(key),
                "rounds": sheet.matches(key, table * 1e6),
                "exact_rounds": sheet.matches(key, exact * 1e6),
            }
        )
        sheet.put(key, table * 1e6)
        if not sheet.matches(key, table * 1e6):
            sheet.rows[key]["ledger"] = "pointing-omega-table"
    finite = [row for row in rows if not row["synchronous"]]
    offsets = [
        {
            "altitude_km": row["altitude_km"],
            "percent": 100 * (row["omega2_e6"] / row["omega2_exact_e6"] - 1),
        }
        for row in finite
    ]
    facts = {
        "omega_printed": [sheet.text(key) for key in keys],
        "omega_table_gravity": gravity,
        "omega_table_radius_km": radius / KM,
        "omega_table_rounds": sum(bool(row["rounds"]) for row in rows),
        "omega_table_entries": len(rows),
        "omega_exact_rounds": sum(bool(row["exact_rounds"]) for row in rows),
        "gravitational_parameter": mu,
        "earth_radius_km": env.earth_radius_m / KM,
        "omega_implied_radius_km": gravity / (sheet.number("s51_omega2_0") * 1e-6) / KM,
        "omega_offsets": offsets,
        "omega_offset_greatest_percent": max(abs(row["percent"]) for row in offsets),
        "omega_exact_misses": [row for row in rows if not row["exact_rounds"]],
    }
    return rows, facts


def atmosphere_study(
    block: Mapping,
    env: Environment,
    sheet: ScoreSheet,
    altitudes_km: list[float],
    densities_kg_per_m3: list[float],
) -> tuple[list[dict], dict]:
    """Sec. 3.2's drag-pressure table against the 1976 Standard Atmosphere (densities at
    ``altitudes_km``, circular speed, the block's C_N): each printed entry scored with the
    model's value, and explained as a denser thermosphere by the factors found; the altitude
    where the table's drag pressure equals the Eq 3 solar pressure. Returns the table's rows
    and the facts of its ledger entry."""
    normal_force = block["normal_force_coefficient_1"]
    rows, models = [], {}
    for altitude_km, density in zip(altitudes_km, densities_kg_per_m3, strict=True):
        key = f"s32_pd_{int(altitude_km)}"
        speed = pt.circular_speed(
            env.gravitational_parameter_m3_per_s2, env.earth_radius_m, altitude_km * KM
        )
        model = 0.5 * density * speed**2 * normal_force
        if key in sheet.printed:
            sheet.put(key, model)
            models[key] = model
            printed = sheet.number(key)
            rows.append(
                {
                    "altitude_km": altitude_km,
                    "printed": printed,
                    "ussa1976": model,
                    "ratio": printed / model,
                    "implied_density": 2 * printed / (normal_force * speed**2),
                }
            )
    ratios = [row["ratio"] for row in rows]
    # the explanation: a denser (hotter) thermosphere than the 1976 standard, by the factors
    # the finding states (from the least to the most over the table's altitudes)
    density_factors = format_prediction(
        "ratio_between", min(ratios) * (1 - 1e-6), max(ratios) * (1 + 1e-6)
    )
    for key, model in models.items():
        sheet.explain(key, "pointing-atmosphere", sheet.number(key) > model, density_factors)
    sheet.put("s32_ps_crossover", env.altitude_km(block["solar_pressure_pa"]))
    facts = {
        "atmosphere": rows,
        "density_ratio_least": min(ratios),
        "density_ratio_greatest": max(ratios),
        "density_ratio_spread": max(ratios) / min(ratios),
        "normal_force_coefficient": normal_force,
    }
    return rows, facts


def coefficients_study(block: Mapping, sheet: ScoreSheet) -> tuple[list[dict], dict]:
    """App. B and Sec. 3.3: the drag moment coefficient C_m (Eq B-8 exactly, by surface
    integration, the series' leading term), the drag coefficient C_d (Eq B-10) and the solar
    coefficient k_s (Eq 7, and integrated over the cap) at each f/D, scored by the procedure
    each printed entry follows, with the search over ways of losing digits behind the
    explanation of the entries no procedure reaches. Returns the table's rows and the values
    and facts the later parts and the ledger entries read."""
    sun_angle = math.radians(block["sun_angle_deg"])
    series_ratios = block["moment_series_focal_ratios_1"]
    series_terms = block["moment_series_terms"]
    rows = []
    for focal_ratio in block["focal_ratios_1"]:
        tag = focal_ratio_tag(focal_ratio)
        exact = pt.drag_moment_coefficient(focal_ratio)
        numerical, drag_numerical = pt.drag_coefficients_numerical(focal_ratio)
        leading = pt.drag_moment_coefficient_series(focal_ratio, series_terms)
        printed_moment = sheet.number(f"appB_cm_{tag}")
        drag_of_printed = pt.drag_coefficient_from_moment(focal_ratio, printed_moment)
        rows.append(
            {
                "f_over_d": focal_ratio,
                "cm": exact,
                "cm_numerical": numerical,
                "cm_leading": leading,
                "cd": pt.drag_coefficient_from_moment(focal_ratio, exact),
                "cd_numerical": drag_numerical,
                "cd_from_printed_cm": drag_of_printed,
                "ks": pt.solar_moment_coefficient(focal_ratio, sun_angle),
                "ks_cap": pt.solar_moment_coefficient_cap(focal_ratio, sun_angle),
                "cm_printed": printed_moment,
                "cd_printed": sheet.number(f"appB_cd_{tag}"),
                "ks_printed": sheet.number(f"s33_ks_{tag}"),
            }
        )
        source = leading if focal_ratio in series_ratios else exact
        for key in (f"appB_cm_{tag}", f"s32_cm_{tag}"):
            sheet.put(key, source)
            # the explanation: a cancellation done with too few digits, between the exact value
            # and the leading-order one
            sheet.explain(
                key,
                "pointing-cm",
                min(exact, leading) <= sheet.number(key) <= max(exact, leading),
                span_prediction(sheet.number(key), [exact, leading])
                if key in sheet.printed
                else "",
            )
        sheet.put(f"appB_cd_{tag}", drag_of_printed)
        sheet.explain(
            f"appB_cd_{tag}", "pointing-cm", sheet.truncates(f"appB_cd_{tag}"), "truncated"
        )
        sheet.put(f"s33_ks_{tag}", rows[-1]["ks"])
    # the closed form of Eq B-8 evaluated with too few digits, and the series cut short: every
    # way searched for each printed entry, and the nearest it comes
    searches = []
    for row in rows:
        focal_ratio, key = row["f_over_d"], f"appB_cm_{focal_ratio_tag(row['f_over_d'])}"
        variants = {
            f"series {n}": pt.drag_moment_coefficient_series(focal_ratio, n) for n in (1, 2, 3)
        }
        for what in ("angle", "sines", "terms"):
            for digits in block["moment_search_digits"]:
                variants[f"{what} to {digits} digits"] = pt.drag_moment_coefficient_rounded(
                    focal_ratio, digits, what
                )
        nearest = min(variants, key=lambda k: abs(variants[k] / row["cm_printed"] - 1))
        searches.append(
            {
                **row,
                "ways": len(variants),
                "hits": sum(sheet.matches(key, value) for value in variants.values()),
                "nearest": nearest,
                "nearest_value": variants[nearest],
                "leading_percent": 100 * (row["cm_leading"] / row["cm"] - 1),
                "printed_percent": 100 * (row["cm_printed"] / row["cm"] - 1),
            }
        )

    def tag_of(row):
        return focal_ratio_tag(row["f_over_d"])

    leading_ratios = [
        row["f_over_d"]
        for row in rows
        if sheet.matches(f"appB_cm_{tag_of(row)}", row["cm_leading"])
    ]
    exact_ratios = [
        row["f_over_d"] for row in rows if sheet.matches(f"appB_cm_{tag_of(row)}", row["cm"])
    ]
    between_ratios = [
        row["f_over_d"]
        for row in rows
        if row["f_over_d"] not in leading_ratios + exact_ratios
        and min(row["cm"], row["cm_leading"])
        <= row["cm_printed"]
        <= max(row["cm"], row["cm_leading"])
    ]
    tie_ratios = [
        row["f_over_d"]
        for row in rows
        if sheet.truncates(f"appB_cd_{tag_of(row)}")
        and not sheet.matches(f"appB_cd_{tag_of(row)}", row["cd_from_printed_cm"])
    ]
    integration_gap = max(abs(row["cm_numerical"] / row["cm"] - 1) for row in rows)
    focal_ratio = block["control_focal_ratio_1"]
    cap_ratio = pt.solar_moment_coefficient_cap(
        focal_ratio, sun_angle
    ) / pt.solar_moment_coefficient(focal_ratio, sun_angle)
    facts = {
        "coefficients": searches,
        "integration_gap": integration_gap,
        "integration_round_off": round_off_bound(1.0),
        "leading_ratios": leading_ratios,
        "exact_ratios": exact_ratios,
        "between_ratios": between_ratios,
        "tie_ratios": tie_ratios,
        "series_tags": [focal_ratio_tag(ratio) for ratio in series_ratios],
        "series_terms": series_terms,
        "cap_ratio": cap_ratio,
    }
    return rows, facts


def moment_table_study(
    block: Mapping, env: Environment, sheet: ScoreSheet, coefficients: list[dict]
) -> tuple[list[dict], dict]:
    """Sec. 3.2's table of the drag moment M_d = C_m (pi/4) P_d D^3 at the table's altitude:
    the design table with the exact C_m, each printed entry scored with the C_m the table used
    (App. B's printed one for the configured f/D, Eq B-8's otherwise), with the nearest of the
    exact, printed and leading-term C_m behind the explanation of the entries that miss.
    ``coefficients`` are the rows of :func:`coefficients_study`. Returns the table's rows and
    the facts of its ledger entry."""
    pressure = env.drag_pressure(block["moment_table_altitude_km"])
    printed_ratios = block["moment_table_printed_cm_focal_ratios_1"]
    slip = block["moment_table_relative_slip_1"]
    rows, searched = [], []
    for coefficient in coefficients:
        focal_ratio = coefficient["f_over_d"]
        exact, printed_moment = coefficient["cm"], coefficient["cm_printed"]
        row = {"f_over_d": focal_ratio}
        source = printed_moment if focal_ratio in printed_ratios else exact
        for diameter in block["diameters_m"]:
            key = f"s32_md_{focal_ratio_tag(focal_ratio)}_{diameter:g}"
            row[f"m{diameter:g}"] = pt.drag_moment(exact, pressure, diameter)
            row[f"p{diameter:g}"] = sheet.number(key) if key in sheet.printed else math.nan
            if key not in sheet.printed:
                continue
            sheet.put(key, pt.drag_moment(source, pressure, diameter))
            variants = {
                "exact C_m": pt.drag_moment(exact, pressure, diameter),
                "printed C_m": pt.drag_moment(printed_moment, pressure, diameter),
                "leading-term C_m": pt.drag_moment(coefficient["cm_leading"], pressure, diameter),
            }
            nearest = min(variants, key=lambda k: abs(variants[k] - sheet.number(key)))
            gap = variants[nearest] / sheet.number(key) - 1
            searched.append(
                {
                    "key": key,
                    "f_over_d": focal_ratio,
                    "diameter_m": diameter,
                    "nearest": nearest,
                    "value": variants[nearest],
                    "printed": sheet.text(key),
                    "percent": 100 * gap,
                }
            )
            # the explanation: a last-digit slip of the hand table, or the arithmetic of a C_m
            # close to the printed one
            last_digit = sheet.slip_units(key) <= 1.0
            sheet.explain(
                key,
                "pointing-moment-table",
                last_digit or abs(gap) <= slip,
                "digits:1" if last_digit else format_prediction("within", slip),
            )
        rows.append(row)
    implied = [
        {
            "f_over_d": coefficient["f_over_d"],
            "values": [
                sheet.number(f"s32_md_{focal_ratio_tag(coefficient['f_over_d'])}_{d:g}")
                / (math.pi / 4 * pressure * d**3)
                for d in block["diameters_m"]
            ],
        }
        for coefficient in coefficients
    ]
    facts = {
        "moment_table_pressure": pressure,
        "printed_cm_ratios": printed_ratios,
        "printed_cm_tags": [focal_ratio_tag(ratio) for ratio in printed_ratios],
        "moment_slip_percent": 100 * slip,
        "printed_cm_percent": [100 * (c["cm_printed"] / c["cm"] - 1) for c in coefficients],
        "moment_misses": [
            item
            for item in searched
            if not sheet.matches(item["key"], sheet.reproduced(item["key"]))
        ],
        "implied_cm": implied,
    }
    return rows, facts


def crossover_study(
    block: Mapping,
    env: Environment,
    sheet: ScoreSheet,
    solar_coefficient: float,
    exact_moment_coefficient: float,
) -> dict:
    """Secs. 4.5 and 5.4: the altitude where the solar moment k_s p_s overtakes the drag moment
    C_m P_d (maximum, Sec. 4.5; second harmonic with its amplification, Eq 59 against Eq 52),
    scored, with every reading of the comparison behind the explanation of the printed
    thresholds. Returns the values, which are also the facts of the ledger entry."""
    stated_moment = block["example_moment_coefficient_1"]
    design_pressure = block["solar_pressure_design_pa"]
    amplification = block["second_harmonic_amplification_1"]
    solar = solar_coefficient * design_pressure
    crossover = env.altitude_km(solar / stated_moment)
    crossover_exact = env.altitude_km(solar / exact_moment_coefficient)
    sheet.put("s45_solar_over_drag_km", crossover)
    sheet.put("s54_harmonic_over_steady_km", env.altitude_km(solar * amplification / stated_moment))
    # every reading of the comparison of the maximum (Sec. 4.5) or second-harmonic (Eq 59,
    # K_p = k_s) solar moment with the drag moment: either solar pressure, either C_m, the table
    # read log-linearly or linearly
    crossings = {}
    for pressure_name, pressure in (
        ("Eq 3 p_s", block["solar_pressure_pa"]),
        ("design p_s", design_pressure),
    ):
        for moment_name, moment in (
            ("printed C_m", stated_moment),
            ("exact C_m", exact_moment_coefficient),
        ):
            for law in ("log", "linear"):
                crossings[(pressure_name, moment_name, law)] = env.altitude_km(
                    solar_coefficient * pressure * amplification / moment, law
                )
    highest = max(crossings.values())
    for key in ("s45_solar_over_drag_km", "s54_harmonic_over_steady_km"):
        # the explanation: the threshold lies above every reading of the comparison
        sheet.explain(
            key,
            "pointing-crossover",
            sheet.number(key) > highest,
            span_prediction(sheet.number(key), crossings.values()),
        )
    return {
        "solar_moment_pressure": solar,
        "crossover_km": crossover,
        "crossover_exact_km": crossover_exact,
        "stated_moment_coefficient": stated_moment,
        "crossover_readings": len(crossings),
        "crossover_least_km": min(crossings.values()),
        "crossover_highest_km": highest,
        "crossover_highest_name": max(crossings, key=crossings.get),
    }


# Resolution of the figures' curves: Figure 1's altitude axis (points, to the synchronous
# orbit), the drag curve's reach above the table's last altitude, Figures 3 and 5's C_i m'D
# axis (log10 from, to, points), Figure 4's altitude points.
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
) -> ChapterInputs:
    return ChapterInputs(
        block=block,
        environment=Environment.from_block(block),
        printed=dict(printed),
        speed_of_light_m_per_s=speed_of_light_m_per_s,
        atmosphere_altitudes_km=tuple(atmosphere_altitudes_km),
        atmosphere_densities_kg_per_m3=tuple(atmosphere_densities_kg_per_m3),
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
