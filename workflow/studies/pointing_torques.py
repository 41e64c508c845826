"""Pointing study, the chapter's environment and disturbing torques (seed 003 Secs. 3.1-3.3, 4.5,
5.1, 5.4 and App. B): the penumbra crossing (:func:`penumbra_study`), the Omega^2 table
(:func:`omega_table_study`), the drag-pressure table against the 1976 atmosphere
(:func:`atmosphere_study`), the drag and solar moment coefficients (:func:`coefficients_study`),
the drag moment table (:func:`moment_table_study`) and the solar-drag crossover
(:func:`crossover_study`).

Each function scores its rows on the chapter's :class:`studies.pointing_common.ScoreSheet`, in
the order the chapter computes them, with the searches behind its explanations, and returns its
values, table records and the facts its ledger entries are filled from. Pure: no file I/O, no
LaTeX.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from lss import pointing as pt
from pipeline.io import round_off_bound
from pipeline.scoring import format_prediction, span_prediction
from studies.pointing_common import KM, Environment, ScoreSheet, focal_ratio_tag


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
                sheet.number(f"s32_md_{focal_ratio_tag(coefficient['f_over_d'])}_{diameter:g}")
                / (math.pi / 4 * pressure * diameter**3)
                for diameter in block["diameters_m"]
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
