"""Flatley's booms (seed 001): the Figure 23 cases, Appendix A, sweeps, checks and figures."""

import math
from dataclasses import replace
from functools import partial

import numpy as np
import pandas as pd

from lss import booms
from lss import booms_study as study
from lss.booms_stability import (
    EXPONENT_PRECISION,
    GROWTH_PRECISION,
    chain_equilibrium,
    gyroscopic_stability,
    search_equilibria,
)
from lss.errors import SolverError
from lss.units import to_si
from pipeline import figures, latex, parallel, scoring, unit_factors
from pipeline.io import ROUND_OFF_RELATIVE, resolve, write_csv, write_json
from studies import design_booms

# factors that earlier jobs found: pint is imported only for a unit pair none has met
unit_factors.install()

# Metres to feet, from pint once (scalars and arrays alike).
FT_PER_M = to_si(1.0, "m", "ft")


def ft(value_m):
    return value_m * FT_PER_M


def deg(value_rad: float) -> float:
    return math.degrees(value_rad)


def symmetry_axis(case: study.SunCase) -> str:
    """The axis about which the note says the array stays symmetric ('both' without sun)."""
    if not case.solar_effects:
        return "both"
    if abs(math.sin(case.sun_angle_rad)) < 1.0e-12:
        return "x"
    if abs(math.cos(case.sun_angle_rad)) < 1.0e-12:
        return "y"
    return "none"


# --- the analysis ----------------------------------------------------------------------------


def analyse_case(design, name, case, settings):
    """One Figure 23 case: its solution, the rows of its booms, its own row, its checks."""
    nominal = deg(design.half_angle_rad)
    res = study.solve_case(design, case, settings)
    geo = res.geometry
    boom_rows = []
    for k, sol in res.solutions.items():
        normal, axial = sol.tip_deflection_m()
        moment, shear, tension = sol.root_loads
        boom_rows.append(
            {
                "case": name,
                "boom": k,
                "root_angle_deg": deg(sol.theta0_rad),
                "tip_x_ft": ft(sol.tip[0]),
                "tip_y_ft": ft(sol.tip[1]),
                "tip_normal_ft": ft(normal),
                "tip_axial_ft": ft(axial),
                "tip_total_ft": ft(math.hypot(normal, axial)),
                "chord_angle_deg": deg(sol.chord_angle_rad()),
                "tip_slope_deg": deg(sol.theta_rad[-1]),
                "root_moment_lbf_ft": to_si(moment, "N*m", "lbf*ft"),
                "root_shear_lbf": to_si(shear, "N", "lbf"),
                "root_tension_lbf": to_si(tension, "N", "lbf"),
                "nodes": sol.nodes,
                "max_rms_residual": sol.max_residual,
            }
        )
    case_row = {
        "case": name,
        "sun_angle_deg": deg(case.sun_angle_rad),
        "delta_t_max_degf": to_si(case.delta_t_max_k, "K", "delta_degF"),
        "solar_effects": case.solar_effects,
        "upper_half_angle_deg": deg(geo.upper_half_angle_rad),
        "lower_half_angle_deg": deg(geo.lower_half_angle_rad),
        "upper_change_deg": deg(geo.upper_half_angle_rad) - nominal,
        "lower_change_deg": deg(geo.lower_half_angle_rad) - nominal,
        "upper_axis_deg": deg(geo.upper_axis_rad),
        "lower_axis_rotation_deg": deg(geo.lower_axis_rad) - 180.0,
        "misalignment_deg": deg(geo.misalignment_rad),
        "boom1_tip_normal_ft": ft(res.solutions[1].tip_deflection_m()[0]),
    }
    return res, boom_rows, case_row, checks_for(design, case, res, settings)


def case_tables(analysed):
    """The results and tables of the analysed cases (name -> :func:`analyse_case`'s return)."""
    results = {name: res for name, (res, _, _, _) in analysed.items()}
    boom_rows = [row for _, rows, _, _ in analysed.values() for row in rows]
    case_rows = [row for _, _, row, _ in analysed.values()]
    check_rows = [row for _, _, _, row in analysed.values()]
    return results, pd.DataFrame(boom_rows), pd.DataFrame(case_rows), pd.DataFrame(check_rows)


def checks_for(design, case, res, settings):
    """Cross-checks of one case: shooting, Table 1, symmetry, the chain model, the exact field."""
    env = study.environment(design, case)
    theta0 = booms.root_angles_rad(design.half_angle_rad)[1]
    direct = res.solutions[1]
    shot = booms.shoot_boom(
        design.boom,
        env,
        theta0,
        continuation_steps=settings.shooting_steps,
        rtol=settings.shooting_rtol,
    )
    coarse_links, fine_links = settings.chain_links
    coarse = chain_equilibrium(design.boom, env, theta0, coarse_links)
    fine = chain_equilibrium(design.boom, env, theta0, fine_links, guess=direct)
    gyro = gyroscopic_stability(design.boom, env, theta0, fine)
    # The chain converges at first order in 1/N: extrapolate the tip from the two meshes.
    ratio = fine_links / coarse_links
    extrap = [(ratio * f - c) / (ratio - 1.0) for f, c in zip(fine.tip, coarse.tip, strict=True)]
    other_field = "exact" if design.field == "linear" else "linear"
    alt_env = study.environment(replace(design, field=other_field), case)
    alt = booms.solve_boom(design.boom, alt_env, theta0, **settings.bvp_kwargs())
    expected = symmetry_axis(case)
    # Gaps between two solutions and residuals at the precision round-off leaves them: of the
    # boom's length (tips) or of 1 (residuals of the normalised equations); the exponents on
    # the grids of their measured precision (lss.booms_stability).
    tip = partial(resolve, resolution=ROUND_OFF_RELATIVE * ft(design.boom.length_m))
    unit = partial(resolve, resolution=ROUND_OFF_RELATIVE)
    exponent = partial(resolve, resolution=EXPONENT_PRECISION)
    # Re s / Im s: the growth rates' precision over the smallest Im s
    damping = partial(resolve, resolution=GROWTH_PRECISION / gyro.lowest_frequency_ratio)
    growth = resolve(gyro.max_growth_ratio, GROWTH_PRECISION)
    return {
        "case": case.name,
        "shooting_tip_gap_ft": tip(ft(math.dist(shot.tip, direct.tip))),
        "shooting_boundary_residual": unit(shot.boundary_residual),
        "bvp_boundary_residual": unit(direct.boundary_residual),
        "table1_gap_ft": tip(ft(study.table1_discrepancy_m(design, case, res, settings))),
        "symmetry_axis": expected,
        "asymmetry_x_ft": tip(ft(study.mirror_asymmetry_m(res, "x"))),
        "asymmetry_y_ft": tip(ft(study.mirror_asymmetry_m(res, "y"))),
        "chain_coarse_gap_ft": tip(ft(math.dist(coarse.tip, direct.tip))),
        "chain_fine_gap_ft": tip(ft(math.dist(fine.tip, direct.tip))),
        "chain_extrapolated_gap_ft": tip(ft(math.dist(extrap, direct.tip))),
        "lowest_frequency_ratio": exponent(fine.lowest_frequency_ratio),
        "stable": fine.stable,
        "coriolis_growth_ratio": growth,
        # with no growth (zero to the precision) no mode is the growing one
        "coriolis_growing_frequency_ratio": exponent(gyro.growing_frequency_ratio)
        if growth != 0.0
        else math.nan,
        "coriolis_damping_needed": damping(gyro.damping_ratio_needed),
        "coriolis_lowest_frequency_ratio": exponent(gyro.lowest_frequency_ratio),
        "other_field": other_field,
        "other_field_tip_gap_ft": tip(ft(math.dist(alt.tip, direct.tip))),
    }


def sweep_rows(design, case, cfg, settings):
    """The rows of the figure sweeps of one case."""
    sw = cfg["sweeps"]
    n = sw["points"]
    grids = {
        "length_m": [to_si(v, "ft", "m") for v in np.linspace(*sw["length_ft"], n)],
        "half_angle_rad": [math.radians(v) for v in np.linspace(*sw["v_half_angle_deg"], n)],
        "altitude_m": [to_si(v, "km", "m") for v in np.linspace(*sw["altitude_km"], n)],
        "delta_t_max_k": [
            to_si(v, "delta_degF", "K") for v in np.linspace(*sw["delta_t_max_degf"], n)
        ],
    }
    shown = {
        "length_m": lambda v: to_si(v, "m", "ft"),
        "half_angle_rad": deg,
        "altitude_m": lambda v: to_si(v, "m", "km"),
        "delta_t_max_k": lambda v: to_si(v, "K", "delta_degF"),
    }
    rows = []
    for parameter, values in grids.items():
        if parameter == "delta_t_max_k" and not case.solar_effects:
            continue
        for value, res in study.sweep(design, case, parameter, values, settings):
            d, _ = study.with_parameter(design, case, parameter, value)
            geo = res.geometry
            nominal = deg(d.half_angle_rad)
            rows.append(
                {
                    "case": case.name,
                    "parameter": parameter,
                    "value": shown[parameter](value),
                    "boom1_tip_normal_ft": ft(res.solutions[1].tip_deflection_m()[0]),
                    "max_tip_normal_ft": max(
                        abs(ft(s.tip_deflection_m()[0])) for s in res.solutions.values()
                    ),
                    "upper_change_deg": deg(geo.upper_half_angle_rad) - nominal,
                    "lower_change_deg": deg(geo.lower_half_angle_rad) - nominal,
                    "upper_axis_deg": deg(geo.upper_axis_rad),
                    "misalignment_deg": deg(geo.misalignment_rad),
                }
            )
    return rows


def two_digits(value) -> float:
    """Two significant digits, for check residuals quoted in the prose."""
    return float(f"{float(value):.2g}")


def resolved_cell(value: float) -> str:
    """A table cell of a value that :func:`resolve` set: two digits, or 0 when it is zero."""
    return "0" if value == 0.0 else latex.number_tex(f"{value:.1e}")


def growth_text(growth: float) -> str:
    """A growth rate Re s/omega for the prose: zero to the exponents' precision, or its value."""
    if growth == 0.0:
        bound = latex.number_tex(f"{GROWTH_PRECISION:.0e}")
        return rf"zero to the exponents' precision ($|\mathrm{{Re}}\,s| < {bound}\,\omega$)"
    return rf"${latex.number_tex(f'{growth:.2g}')}\,\omega$"


def optional(search, *args):
    """A bracketed root search, or None when the bracket holds no root (reported as such)."""
    try:
        return search(*args)
    except SolverError:
        return None


# --- figures ---------------------------------------------------------------------------------


def plot_shapes(design, results, extra, path):
    fig, axes = figures.new(2, 3, figsize=(9.0, 6.4))
    panels = [*results.items(), extra]
    roots = booms.root_angles_rad(design.half_angle_rad)
    length_ft = ft(design.boom.length_m)
    for ax, (label, res) in zip(axes.flat, panels, strict=True):
        for k, sol in res.solutions.items():
            ax.plot(
                [0, length_ft * math.cos(roots[k])],
                [0, length_ft * math.sin(roots[k])],
                color="0.6",
                ls="--",
                lw=0.8,
            )
            ax.plot(ft(sol.y_m), ft(sol.x_m), lw=1.5)
            ax.annotate(str(k), (ft(sol.y_m[-1]), ft(sol.x_m[-1])), fontsize=8)
        case = res.case
        if case.solar_effects:
            r = 0.8 * length_ft
            ax.annotate(
                "",
                xy=(
                    0.55 * r * math.sin(case.sun_angle_rad),
                    0.55 * r * math.cos(case.sun_angle_rad),
                ),
                xytext=(r * math.sin(case.sun_angle_rad), r * math.cos(case.sun_angle_rad)),
                arrowprops={"arrowstyle": "->", "color": "orange"},
            )
        ax.set_title(label, fontsize=9)
        ax.set_aspect("equal")
        ax.set_xlim(-1.05 * length_ft, 1.05 * length_ft)
        ax.set_ylim(-1.05 * length_ft, 1.05 * length_ft)
        ax.tick_params(labelsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("y (along velocity), ft", fontsize=8)
    for ax in axes[:, 0]:
        ax.set_ylabel("x (local vertical), ft", fontsize=8)
    figures.save(fig, path)


SWEEP_LABELS = {
    "length_m": "boom length, ft",
    "half_angle_rad": "V half-angle, deg",
    "altitude_m": "altitude, km",
    "delta_t_max_k": r"$\Delta T_{max}$, $^\circ$F",
}


def plot_sweeps(frame, case_labels, path):
    fig, axes = figures.new(2, 4, figsize=(11.0, 5.6))
    colours = {name: f"C{i}" for i, name in enumerate(sorted(case_labels))}
    for j, parameter in enumerate(SWEEP_LABELS):
        top, bottom = axes[0, j], axes[1, j]
        for name, group in frame[frame.parameter == parameter].groupby("case", sort=True):
            colour = colours[name]
            top.plot(
                group.value,
                group.boom1_tip_normal_ft,
                marker="o",
                ms=3,
                color=colour,
                label=case_labels[name],
            )
            bottom.plot(group.value, group.upper_change_deg, marker="o", ms=3, color=colour)
            bottom.plot(
                group.value, group.lower_change_deg, marker="s", ms=3, ls="--", color=colour
            )
        top.set_title(SWEEP_LABELS[parameter], fontsize=9)
        bottom.set_xlabel(SWEEP_LABELS[parameter], fontsize=8)
    axes[0, 0].set_ylabel("boom 1 normal tip deflection, ft", fontsize=8)
    axes[1, 0].set_ylabel("V half-angle change, deg\n(solid upper, dashed lower)", fontsize=8)
    axes[0, 0].legend(fontsize=7)
    for ax in axes.flat:
        ax.tick_params(labelsize=7)
    figures.save(fig, path)


def plot_branch(branch, path):
    fig, (top, bottom) = figures.new(2, 1, figsize=(6.0, 6.0), sharex=True)
    lam = [p.gravity_parameter for p in branch]
    top.plot(lam, [-ft(p.nonlinear_normal_m) for p in branch], marker="o", label="elastica (exact)")
    top.plot(lam, [-ft(p.linear_normal_m) for p in branch], marker="s", label="linear (App. A)")
    top.set_ylabel("boom 1 tip deflection, ft")
    top.legend(fontsize=8)
    bottom.plot(
        lam,
        [p.linear_normal_m / p.nonlinear_normal_m for p in branch],
        marker="o",
        label="linear / exact",
    )
    bottom.plot(
        lam,
        [resolve(p.lowest_frequency_ratio, EXPONENT_PRECISION) for p in branch],
        marker="^",
        label=r"lowest $\Omega/\omega$ (stable branch)",
    )
    bottom.set_xlabel(r"gravity-gradient parameter $3\rho\omega^2\ell^4/EI$")
    bottom.legend(fontsize=8)
    figures.save(fig, path)


# --- published comparison and ledger ---------------------------------------------------------


def main(snk):
    cfg = snk.params.cfg
    out = snk.output
    published = scoring.read_published(snk.input.published).set_index("id")

    def printed(row_id: str) -> str:
        # The source's number exactly as transcribed, for quoting it in the ledger.
        return str(published.loc[row_id, "published"])

    # the source's booms in the library's terms, through the design part's own conversion
    inputs = design_booms.settings_from_block(cfg)
    design = design_booms.study_design(design_booms.source_booms(cfg), inputs)
    settings = inputs.solver
    cases = {case.name: case for case in inputs.cases}
    example = cases[cfg["linear_example_case"]]
    theta1 = booms.root_angles_rad(design.half_angle_rad)[1]
    sw = cfg["sweeps"]
    linear_threshold = cfg["linear_error_threshold_1"]
    statement_ft = float(published.loc["booms_a_tip", "published"])
    low_number = cfg["low_altitude_statement"]
    es = cfg["equilibrium_search"]

    # The solves, independent of one another: side by side where CPUs are free.
    tasks = {
        f"case {name}": partial(analyse_case, design, name, case, settings)
        for name, case in cases.items()
    }
    # The opposite x-axis sun (alpha = 180 deg) with case d's dT_max: which side opens the upper V.
    opposite = replace(
        cases["d"], name="d180", sun_angle_rad=math.radians(cfg["opposite_sun_angle_deg"])
    )
    tasks["opposite sun case"] = partial(study.solve_case, design, opposite, settings)
    # Limits of the linear analysis and stability along the load branch of boom 1.
    factors = np.geomspace(*sw["load_factor"], sw["load_points"])
    tasks["load branch"] = partial(study.load_branch, design, example, 1, factors, settings)
    tasks["linear-error load factor"] = partial(
        optional,
        study.linear_error_factor,
        design,
        example,
        1,
        linear_threshold,
        tuple(sw["load_factor"]),
        settings,
    )
    # Sweeps of the figures (coarser tolerance, warm-started).
    sweep_settings = replace(settings, tolerance=sw["sweep_tolerance"])
    for name in sw["cases"]:
        tasks[f"sweeps of case {name}"] = partial(
            sweep_rows, design, cases[name], cfg, sweep_settings
        )
    # Case a against the note's "about 150 feet".
    tasks["altitude of the 150 ft statement"] = partial(
        optional,
        study.altitude_for_deflection,
        design,
        cases["a"],
        1,
        to_si(statement_ft, "ft", "m"),
        [to_si(v, "km", "m") for v in cfg["statement_search_altitude_km"]],
        settings,
    )
    tasks["readings of case a"] = partial(study.tip_readings_m, design, cases["a"], 1, settings)
    # The "2000-foot altitude" of the RESULTS text, read literally and as 2000 km.
    for label in ("km", "ft"):
        env_low = study.environment(
            replace(design, altitude_m=to_si(low_number, label, "m")), cases["a"]
        )
        tasks[f"case a at {low_number:g} {label}"] = partial(
            booms.solve_boom, design.boom, env_low, theta1, **settings.bvp_kwargs()
        )
    # Other equilibria: Newton on the rigid-link model from a family of curled shapes.
    for name, c in cases.items():
        tasks[f"equilibria of case {name}"] = partial(
            search_equilibria,
            design.boom,
            study.environment(design, c),
            theta1,
            es["links"],
            np.linspace(*es["curl_range_rad"], es["curl_points"]),
            es["bends_rad"],
            to_si(es["distinct_ft"], "ft", "m"),
        )
    done = dict(zip(tasks, parallel.run_side_by_side(list(tasks.items())), strict=True))

    results, boom_df, case_df, check_df = case_tables({n: done[f"case {n}"] for n in cases})
    opposite_res = done["opposite sun case"]

    # Appendix A: the linear analysis of boom 1 in the configured example case.
    env_ex = study.environment(design, example)
    lin = booms.linear_tip(design.boom, env_ex, theta1)
    exact_ex = results[example.name].solutions[1].tip_deflection_m()[0]
    omega_sq = design.orbit_rate_rad_s**2
    a_src = to_si(lin.solar_load_n_per_m, "N/m", "lbf/ft")
    b_src = to_si(lin.gravity_load_gradient_n_per_m2, "N/m**2", "lbf/ft**2")
    c_src = to_si(lin.thermal_curvature_per_m, "1/m", "1/ft")
    # The note's arithmetic: Eq A8 from A, B and C rounded as it prints them (source units).
    digits = cfg["note_constant_digits"]
    a_note, b_note, c_note = (float(f"{v:.{digits - 1}e}") for v in (a_src, b_src, c_src))
    lin_note = booms.linear_tip_from_constants(
        design.boom,
        to_si(a_note, "lbf/ft", "N/m"),
        to_si(b_note, "lbf/ft**2", "N/m**2"),
        to_si(c_note, "1/ft", "1/m"),
    )
    appendix = pd.DataFrame(
        [
            {"quantity": "omega^2 (Eq A9)", "unit": "1/s^2", "value": omega_sq},
            {"quantity": "A (solar pressure)", "unit": "lb/ft", "value": a_src},
            {"quantity": "B (gravity gradient)", "unit": "lb/ft^2", "value": b_src},
            {"quantity": "C (thermal)", "unit": "1/ft", "value": c_src},
            {"quantity": "solar term", "unit": "ft", "value": ft(lin.solar_term_m)},
            {"quantity": "gravity-gradient term", "unit": "ft", "value": ft(lin.gravity_term_m)},
            {"quantity": "thermal term", "unit": "ft", "value": ft(lin.thermal_term_m)},
            {"quantity": "linear tip deflection eta(l)", "unit": "ft", "value": ft(lin.total_m)},
            {
                "quantity": "eta(l) with A, B, C as the note rounds them",
                "unit": "ft",
                "value": ft(lin_note.total_m),
            },
            {
                "quantity": "elastica tip deflection (same case)",
                "unit": "ft",
                "value": ft(exact_ex),
            },
            {"quantity": "linear / elastica", "unit": "1", "value": lin.total_m / exact_ex},
        ]
    )

    branch = done["load branch"]
    factor10 = done["linear-error load factor"]
    lam_nominal = booms.gravity_parameter(design.boom, study.environment(design, example))
    branch_df = pd.DataFrame([p.__dict__ for p in branch])
    branch_df["lowest_frequency_ratio"] = [
        resolve(v, EXPONENT_PRECISION) for v in branch_df["lowest_frequency_ratio"]
    ]

    sweep_df = pd.DataFrame([row for name in sw["cases"] for row in done[f"sweeps of case {name}"]])

    case_a = results["a"].solutions[1]
    a_normal, a_axial = case_a.tip_deflection_m()
    altitude_150 = done["altitude of the 150 ft statement"]
    # The quoted figure against every plausible reading of "tip deflection"; the entry explains
    # the row only while the nearest reading lies within the round figure's half step.
    readings_ft = {k: ft(v) for k, v in done["readings of case a"].items()}
    nearest = min(readings_ft, key=lambda k: abs(readings_ft[k] - statement_ft))
    nearest_gap_ft = readings_ft[nearest] - statement_ft
    round_step_ft = cfg["statement_round_step_ft"]
    within_round_figure = abs(nearest_gap_ft) <= round_step_ft / 2
    reproducing = [
        k for k, v in readings_ft.items() if scoring.rounds_to_printed(v, printed("booms_a_tip"))
    ]
    low = {}
    for label in ("km", "ft"):
        alt = to_si(low_number, label, "m")
        low[label] = (
            done[f"case a at {low_number:g} {label}"].tip_deflection_m()[0],
            booms.orbit_rate_squared(design.surface_gravity_m_s2, design.earth_radius_m, alt),
        )

    # Weight-to-mass with the note's g instead of standard gravity.
    g_note_ft_s2 = cfg["note_gravity_ft_per_s2"]
    g_note = to_si(g_note_ft_s2, "ft/s**2", "m/s**2")
    b_note_g = b_src * cfg["standard_gravity_m_per_s2"] / g_note

    search_rows = []
    for name in cases:
        found = done[f"equilibria of case {name}"]
        search_rows.append(
            {
                "case": name,
                "starts": found.starts,
                "converged": found.converged,
                "distinct": len(found.equilibria),
                "stable": sum(eq.stable for eq in found.equilibria),
                "branch_tip_gap_ft": min(
                    ft(math.dist(eq.tip, results[name].solutions[1].tip)) for eq in found.equilibria
                )
                if found.equilibria
                else float("nan"),
            }
        )
    search_df = pd.DataFrame(search_rows)

    geo = {n: r.geometry for n, r in results.items()}
    opp_upper = deg(opposite_res.geometry.upper_half_angle_rad - geo["a"].upper_half_angle_rad)
    opp_lower = deg(opposite_res.geometry.lower_half_angle_rad - geo["a"].lower_half_angle_rad)
    nominal = deg(design.half_angle_rad)
    chk = check_df.set_index("case")
    ledger = [
        {
            "id": "booms-appA-sign",
            "topic": "Appendix A: sign of the printed linear tip deflection",
            "source_says": f"eta(l) = {printed('booms_lin_sp')} - {printed('booms_lin_gg')[1:]} "
            f"- {printed('booms_lin_th')[1:]} = {printed('booms_lin_total')} feet",
            "finding": "The three terms of Eq A8 are all negative for boom 1 (the loads swing it "
            "clockwise, toward the x-axis), so the total is negative; the printed total drops "
            "the minus sign. Its magnitude is the sum of the note's terms (constants rounded as "
            "it prints them), which the row is scored with; the unrounded constants move it by "
            "the amount in the evidence.",
            "evidence": f"note's constants: terms {ft(lin_note.solar_term_m):.2f}, "
            f"{ft(lin_note.gravity_term_m):.2f}, {ft(lin_note.thermal_term_m):.2f} ft, total "
            f"{ft(lin_note.total_m):.2f} ft; unrounded: total {ft(lin.total_m):.2f} ft "
            f"({100 * (lin.total_m / lin_note.total_m - 1):+.3f} %); the elastica solution of "
            f"the same boom has eta = {ft(exact_ex):.2f} ft (same sign).",
        },
        {
            "id": "booms-appA-rounding",
            "topic": "Appendix A: terms evaluated with rounded constants",
            "source_says": f"B = {printed('booms_B')} lb/ft^2, C = {printed('booms_C')} per foot; "
            f"terms {printed('booms_lin_gg')} and {printed('booms_lin_th')} ft",
            "finding": f"The note multiplies out the constants after rounding them to {digits} "
            "digits; redone so, its terms follow (the rows are scored so). With unrounded "
            "constants the gravity-gradient and thermal terms move in the fourth digit.",
            "evidence": f"A, B, C rounded to {digits} digits ({a_note:g}, {b_note:g}, "
            f"{c_note:g}): terms {ft(lin_note.gravity_term_m):.2f} and "
            f"{ft(lin_note.thermal_term_m):.2f} ft; unrounded B = {b_src:.5g}, C = {c_src:.5g}: "
            f"{ft(lin.gravity_term_m):.2f} and {ft(lin.thermal_term_m):.2f} ft "
            f"({100 * (lin.gravity_term_m / lin_note.gravity_term_m - 1):+.2f} %, "
            f"{100 * (lin.thermal_term_m / lin_note.thermal_term_m - 1):+.2f} %).",
        },
        {
            "id": "booms-case-a-150ft",
            "topic": "Figure 23a: 'tip deflection of about 150 feet'",
            "source_says": f"significant tip deflection of about {printed('booms_a_tip')} feet "
            "(no solar effects)",
            "finding": ("No reading" if not reproducing else f"Only {', '.join(reproducing)}")
            + " of the tip deflection reproduces the figure (search in the "
            "evidence: the elastica's normal, whole and chord-arc deflections, the other "
            "gravity field, the linear analysis); the exact elastica gives a "
            + ("smaller" if abs(ft(a_normal)) < statement_ft else "larger")
            + " deflection than the note's round figure, read from the analog plotter, and "
            "the figure corresponds to a "
            + ("lower" if abs(ft(a_normal)) < statement_ft else "higher")
            + f" orbit than the design's. The entry explains the row while the nearest reading "
            f"lies within half the round figure's step ({round_step_ft:g} ft, an assumption): "
            + ("it does." if within_round_figure else "it does not, so the row stays open."),
            "evidence": "readings: "
            + "; ".join(f"{k} {v:.1f} ft" for k, v in readings_ft.items())
            + f"; nearest: {nearest}, {nearest_gap_ft:+.1f} ft "
            f"({100 * nearest_gap_ft / statement_ft:+.1f} %); boom 1 axial "
            f"{ft(a_axial):.1f} ft; "
            f"V half-angle {deg(geo['a'].upper_half_angle_rad):.2f} deg (from {nominal:.1f}); "
            + (
                f"{statement_ft:.0f} ft would need an altitude of "
                f"{to_si(altitude_150, 'm', 'km'):.0f} km."
                if altitude_150 is not None
                else f"{statement_ft:.0f} ft is not reached between "
                f"{cfg['statement_search_altitude_km']} km."
            ),
        },
        {
            "id": "booms-2000-foot",
            "topic": f"RESULTS: 'a {low_number:.0f}-foot altitude'",
            "source_says": "The closing becomes more severe for lower altitudes (e.g., a "
            f"{low_number:.0f}-foot altitude).",
            "finding": f"A typographical slip for {low_number:.0f} km, the low end of the studied "
            f"range ({sw['altitude_km'][0]:.0f}-{sw['altitude_km'][1]:.0f} km); "
            f"{low_number:.0f} ft is inside the atmosphere.",
            "evidence": f"boom 1 normal tip deflection (no sun): {ft(low['km'][0]):.1f} ft "
            f"at {low_number:.0f} km (omega^2 = {low['km'][1]:.3g} s^-2) against "
            f"{ft(a_normal):.1f} ft at the design altitude; a literal {low_number:.0f} ft gives "
            f"omega^2 = {low['ft'][1]:.3g} s^-2 and {ft(low['ft'][0]):.1f} ft.",
        },
        {
            "id": "booms-sun-side",
            "topic": "Figures 23d, e: which x-axis sun opens the upper V",
            "source_says": "Sun on the x-axis: an opening of the upper, and a closing of the "
            "lower, V.",
            "finding": (
                "That happens with the sun on the outward vertical (alpha = 0: the sun beyond "
                "the upper V, pushing the booms earthward); with the sun on the other side the "
                "roles swap. The cases use alpha = 0."
                if opp_upper
                < 0.0
                < deg(geo["d"].upper_half_angle_rad - geo["a"].upper_half_angle_rad)
                else "With these inputs the sun on the outward vertical does not open the upper "
                "V; see the evidence."
            ),
            "evidence": f"upper/lower half-angle change from case a: alpha = 0: "
            f"{deg(geo['d'].upper_half_angle_rad - geo['a'].upper_half_angle_rad):+.2f} / "
            f"{deg(geo['d'].lower_half_angle_rad - geo['a'].lower_half_angle_rad):+.2f} deg; "
            f"alpha = {cfg['opposite_sun_angle_deg']:.0f} deg: "
            f"{opp_upper:+.2f} / {opp_lower:+.2f} deg.",
        },
        {
            "id": "booms-weight-g",
            "topic": f"Appendix A: weight to mass with {g_note_ft_s2:g} ft/s^2",
            # A quotation of the source: its inputs as printed, its result from the CSV.
            "source_says": f"B = (3/2)(0.017/32.16)({printed('booms_omega_sq')})(0.707)",
            "finding": f"The note converts weight to mass with g = {g_note_ft_s2:g} ft/s^2; we use "
            "standard gravity. The difference is far below the printed digits.",
            "evidence": f"B = {b_src:.5g} lb/ft^2 (standard gravity) against {b_note_g:.5g} "
            f"({g_note_ft_s2:g} ft/s^2): {100 * (b_note_g / b_src - 1):.3f}%.",
        },
        {
            "id": "booms-field-expansion",
            "topic": "Eq 18: gravity gradient expanded to first order in x/R0",
            "source_says": "R0^3/R^3 ~ 1 - 3x/R0 for x, y << R0 (Eq 18), W_gg = 3 rho omega^2 x",
            "finding": "Solved also with the unexpanded load of Eq 16; the expansion is "
            "immaterial for 750-ft booms.",
            "evidence": "boom 1 tip moves by "
            + ", ".join(f"{r.other_field_tip_gap_ft:.2g} ft (case {c})" for c, r in chk.iterrows())
            + f" when solved with the {chk.other_field.iloc[0]} field.",
        },
        {
            "id": "booms-linear-analysis",
            "topic": "Appendix A: 'clearly twice' the computer solution",
            "source_says": "The linear answer is clearly twice the tip deflection found in the "
            "computer solution.",
            "finding": "The linear analysis loads the undeflected boom and drops the tension "
            "stiffening (tau dtheta/ds); at the design load it overstates the exact answer by "
            "the factor printed in the scorecard, and it is within "
            f"{100 * linear_threshold:.0f}% only below the load factor (all loads scaled "
            "together) given in the evidence.",
            "evidence": f"linear {ft(lin.total_m):.1f} ft against elastica {ft(exact_ex):.1f} ft "
            f"(ratio {lin.total_m / exact_ex:.3f}); "
            + (
                f"{100 * linear_threshold:.0f}% overstatement at load factor {factor10:.3f} "
                f"(gravity parameter "
                f"3 rho omega^2 l^4/EI = {factor10 * lam_nominal:.3g}; design "
                f"{lam_nominal:.3g})."
                if factor10 is not None
                else f"no {100 * linear_threshold:.0f}% overstatement within load factors "
                f"{sw['load_factor']}."
            ),
        },
    ]

    note_constants = f"A, B, C rounded to {digits} digits as the note prints them"
    reproduced = [
        {"id": "booms_omega_sq", "reproduced": omega_sq, "note": "Eq A9 at the design altitude"},
        {"id": "booms_A", "reproduced": a_src},
        {"id": "booms_B", "reproduced": b_src, "note": "standard gravity for weight to mass"},
        {"id": "booms_C", "reproduced": c_src},
        {
            "id": "booms_lin_sp",
            "reproduced": ft(lin_note.solar_term_m),
            "note": note_constants,
        },
        {
            "id": "booms_lin_gg",
            "reproduced": ft(lin_note.gravity_term_m),
            "ledger": "booms-appA-rounding",
            # what it predicts: the note's rounded constants give the printed digits
            "prediction": "digits:0.5",
            "note": note_constants,
        },
        {
            "id": "booms_lin_th",
            "reproduced": ft(lin_note.thermal_term_m),
            "ledger": "booms-appA-rounding",
            # what it predicts: the note's rounded constants give the printed digits
            "prediction": "digits:0.5",
            "note": note_constants,
        },
        {
            "id": "booms_lin_total",
            "reproduced": abs(ft(lin_note.total_m)),
            "ledger": "booms-appA-sign",
            # what it predicts: the magnitude of the sum gives the printed digits
            "prediction": "digits:0.5",
            "note": f"magnitude of the sum of Eq A8, {note_constants} (the printed total drops "
            "the minus sign)",
        },
        {
            "id": "booms_lin_ratio",
            "reproduced": lin.total_m / exact_ex,
            "note": f"linear / elastica, boom 1, case {example.name}",
        },
        {
            "id": "booms_a_tip",
            "reproduced": abs(ft(a_normal)),
            "ledger": "booms-case-a-150ft" if within_round_figure else "",
            # what it predicts: the deflection lies within the round figure's half step
            "prediction": scoring.format_prediction("within_abs", round_step_ft / 2)
            if within_round_figure
            else "",
            "note": "boom 1 normal tip deflection, elastica",
        },
    ]

    scoring.write_reproduced(reproduced, out.reproduced)
    scoring.write_ledger(ledger, out.ledger)
    write_csv(boom_df, out.booms_csv)
    write_csv(case_df, out.cases_csv)
    write_csv(check_df, out.checks_csv)
    write_csv(appendix, out.appendix_csv)
    write_csv(sweep_df, out.sweeps_csv)
    write_csv(branch_df, out.branch_csv)
    write_csv(search_df, out.search_csv)

    latex.write_table(
        case_df,
        out.cases_tex,
        columns=[
            "case",
            "sun_angle_deg",
            "delta_t_max_degf",
            "upper_half_angle_deg",
            "lower_half_angle_deg",
            "upper_axis_deg",
            "lower_axis_rotation_deg",
            "misalignment_deg",
            "boom1_tip_normal_ft",
        ],
        headers={
            "case": "case",
            "sun_angle_deg": r"$\alpha$",
            "delta_t_max_degf": r"$\Delta T_{max}$ (F)",
            "upper_half_angle_deg": "upper V",
            "lower_half_angle_deg": "lower V",
            "upper_axis_deg": "upper axis",
            "lower_axis_rotation_deg": r"lower axis${}-180$",
            "misalignment_deg": "out of line",
            "boom1_tip_normal_ft": r"$\eta_1(\ell)$ (ft)",
        },
        size=r"\footnotesize",
        formats={c: "{:.2f}" for c in case_df.columns if c not in ("case", "solar_effects")},
        caption="The five cases of Figure 23: V half-angles (nominal "
        + latex.fmt(nominal)
        + r"$^\circ$) and axes from the root-to-tip chords, in degrees, and the normal "
        "tip deflection of boom 1.",
        label="tab:booms-cases",
    )
    latex.write_table(
        boom_df,
        out.booms_tex,
        columns=[
            "case",
            "boom",
            "tip_x_ft",
            "tip_y_ft",
            "tip_normal_ft",
            "tip_axial_ft",
            "root_moment_lbf_ft",
            "root_shear_lbf",
            "root_tension_lbf",
        ],
        headers={
            "case": "case",
            "boom": "boom",
            "tip_x_ft": "tip $x$ (ft)",
            "tip_y_ft": "tip $y$ (ft)",
            "tip_normal_ft": r"$\eta(\ell)$ (ft)",
            "tip_axial_ft": "axial (ft)",
            "root_moment_lbf_ft": "$M_0$ (lb ft)",
            "root_shear_lbf": "$V_0$ (lb)",
            "root_tension_lbf": r"$\tau_0$ (lb)",
        },
        formats={
            "boom": "{:d}",
            "tip_x_ft": "{:.1f}",
            "tip_y_ft": "{:.1f}",
            "tip_normal_ft": "{:.1f}",
            "tip_axial_ft": "{:.1f}",
            "root_moment_lbf_ft": "{:.3e}",
            "root_shear_lbf": "{:.3e}",
            "root_tension_lbf": "{:.3e}",
        },
        caption="Tip positions, tip deflections and root loads of every boom (each solved "
        "directly at its own root angle).",
        label="tab:booms-booms",
        size=r"\footnotesize",
    )
    latex.write_table(
        appendix,
        out.appendix_tex,
        formats={"value": "{:.4g}", "unit": latex.unit_tex},
        caption="Appendix A's linear analysis of boom 1 (case "
        + example.name
        + r"), recomputed, against the elastica.",
        label="tab:booms-appendix",
    )
    latex.write_table(
        check_df,
        out.checks_tex,
        columns=[
            "case",
            "shooting_tip_gap_ft",
            "table1_gap_ft",
            "asymmetry_x_ft",
            "asymmetry_y_ft",
            "chain_extrapolated_gap_ft",
            "other_field_tip_gap_ft",
        ],
        headers={
            "case": "case",
            "shooting_tip_gap_ft": "shooting (ft)",
            "table1_gap_ft": "Table 1 (ft)",
            "asymmetry_x_ft": "mirror $x$ (ft)",
            "asymmetry_y_ft": "mirror $y$ (ft)",
            "chain_extrapolated_gap_ft": "chain model (ft)",
            "other_field_tip_gap_ft": "Eq 16 field (ft)",
        },
        formats={c: resolved_cell for c in check_df.columns if c.endswith("_ft")},
        caption="Cross-checks: tip distance of boom 1 between collocation and shooting, between "
        "direct and Table 1 solutions (largest along any boom), mirror asymmetry of the tips "
        "about each axis, the rigid-link model (Richardson-extrapolated), and the unexpanded "
        "gravity field.",
        label="tab:booms-checks",
        size=r"\footnotesize",
    )

    latex.write_table(
        check_df,
        out.stability_tex,
        columns=[
            "case",
            "lowest_frequency_ratio",
            "coriolis_lowest_frequency_ratio",
            "coriolis_growth_ratio",
            "coriolis_growing_frequency_ratio",
            "coriolis_damping_needed",
        ],
        headers={
            "case": "case",
            "lowest_frequency_ratio": r"$\Omega_1/\omega$ (no Coriolis)",
            "coriolis_lowest_frequency_ratio": r"$\Omega_1/\omega$ (Coriolis)",
            "coriolis_growth_ratio": r"max $\mathrm{Re}\,s/\omega$",
            "coriolis_growing_frequency_ratio": r"its $\mathrm{Im}\,s/\omega$",
            "coriolis_damping_needed": r"damping ratio to stabilise",
        },
        formats={
            "lowest_frequency_ratio": "{:.2f}",  # the exponents' grid
            "coriolis_lowest_frequency_ratio": "{:.2f}",
            "coriolis_growth_ratio": resolved_cell,
            "coriolis_growing_frequency_ratio": "{:.2f}",
            "coriolis_damping_needed": resolved_cell,
        },
        caption="Small motions of boom 1 about its equilibrium (rigid-link model, "
        + str(settings.chain_links[1])
        + r" links), in units of the orbit rate: without and with Coriolis coupling, the "
        r"fastest-growing exponent $s$ and the structural damping ratio that would cancel it.",
        label="tab:booms-stability",
        size=r"\footnotesize",
    )

    case_labels = {n: f"case {n}" for n in cases}
    panel_labels = {
        n: f"({n}) "
        + (
            "no solar effects"
            if not c.solar_effects
            else rf"$\alpha$={deg(c.sun_angle_rad):.0f}$^\circ$, "
            rf"$\Delta T$={to_si(c.delta_t_max_k, 'K', 'delta_degF'):.0f} F"
        )
        for n, c in cases.items()
    }
    plot_shapes(
        design,
        {panel_labels[n]: r for n, r in results.items()},
        (
            rf"$\alpha$={cfg['opposite_sun_angle_deg']:.0f}$^\circ$, "
            rf"$\Delta T$={to_si(opposite.delta_t_max_k, 'K', 'delta_degF'):.0f} F",
            opposite_res,
        ),
        out.fig_shapes,
    )
    plot_sweeps(sweep_df, case_labels, out.fig_sweeps)
    plot_branch(branch, out.fig_branch)

    row = boom_df.set_index(["case", "boom"])
    macros = {
        "OmegaSq": omega_sq,
        "GravityParameter": lam_nominal,
        "LinearTotal": ft(lin.total_m),
        "NoteTotal": abs(ft(lin_note.total_m)),
        "CaseANearestGap": abs(nearest_gap_ft),
        "LinearSolar": ft(lin.solar_term_m),
        "LinearGravity": ft(lin.gravity_term_m),
        "LinearThermal": ft(lin.thermal_term_m),
        "LinearExactTip": ft(exact_ex),
        "LinearRatio": lin.total_m / exact_ex,
        "LinearTenFactor": "--" if factor10 is None else factor10,
        "LinearTenLambda": "--" if factor10 is None else factor10 * lam_nominal,
        "CaseATip": abs(ft(a_normal)),
        "CaseAVersusStatement": "lower" if abs(ft(a_normal)) < statement_ft else "higher",
        "CaseAAxial": abs(ft(a_axial)),
        "CaseATotal": ft(math.hypot(a_normal, a_axial)),
        "AltitudeForStatement": "--" if altitude_150 is None else to_si(altitude_150, "m", "km"),
        "LowAltitudeTip": abs(ft(low["km"][0])),
        "LowAltitude": f"{low_number:.0f}",
        "LinearThresholdPct": f"{100 * linear_threshold:.0f}",
        "LowestFrequency": float(chk.lowest_frequency_ratio.min()),
        "CoriolisGrowthMax": two_digits(chk.coriolis_growth_ratio.max()),
        "CoriolisGrowthConservative": growth_text(chk.loc["a", "coriolis_growth_ratio"]),
        "CoriolisDampingNeeded": two_digits(chk.coriolis_damping_needed.max()),
        "CoriolisEfoldOrbits": two_digits(1.0 / (2.0 * math.pi * chk.coriolis_growth_ratio.max()))
        if chk.coriolis_growth_ratio.max() > 0
        else "--",
        "BranchLowestFrequency": float(np.nanmin(branch_df.lowest_frequency_ratio)),
        "BranchMaxFactor": float(factors[-1]),
        "BranchStable": "all" if bool(branch_df.stable.all()) else "not all",
        "MaxShootingGap": two_digits(chk.shooting_tip_gap_ft.max()),
        "MaxTableGap": two_digits(chk.table1_gap_ft.max()),
        "MaxChainGap": two_digits(chk.chain_extrapolated_gap_ft.max()),
        "MaxFieldGap": two_digits(chk.other_field_tip_gap_ft.max()),
        "SmallStrain": two_digits(
            max(c.delta_t_max_k for c in cases.values()) * design.boom.thermal_expansion_per_k / 2
        ),
        "RootTensionA": float(row.loc[("a", 1), "root_tension_lbf"]),
        "RootTensionMax": float(boom_df.root_tension_lbf.max()),
        # The note's "upper limit for the tension at the fixed end": the whole boom along x.
        "RootTensionBound": to_si(
            1.5
            * design.boom.mass_per_length_kg_per_m
            * design.orbit_rate_rad_s**2
            * design.boom.length_m**2,
            "N",
            "lbf",
        ),
        "RootMomentA": float(row.loc[("a", 1), "root_moment_lbf_ft"]),
        "NominalHalfAngle": nominal,
        "SearchStarts": int(search_df.starts.sum()),
        "SearchConverged": int(search_df.converged.sum()),
        "SearchDistinctMax": int(search_df.distinct.max()),
        "SearchCurlMax": float(max(abs(v) for v in es["curl_range_rad"])),
        "OppositeUpperChange": deg(opposite_res.geometry.upper_half_angle_rad) - nominal,
    }
    for name in cases:
        g = geo[name]
        key = name.upper()
        macros[f"Upper{key}"] = deg(g.upper_half_angle_rad)
        macros[f"Lower{key}"] = deg(g.lower_half_angle_rad)
        macros[f"Axis{key}"] = deg(g.upper_axis_rad)
        macros[f"Misalign{key}"] = deg(g.misalignment_rad)
        macros[f"TipOne{key}"] = float(row.loc[(name, 1), "tip_normal_ft"])
    for name in cases:
        macros[f"Sym{name.upper()}"] = float(
            min(chk.loc[name, "asymmetry_x_ft"], chk.loc[name, "asymmetry_y_ft"])
        )
    latex.write_macros(out.macros, "Booms", macros)
    write_json(
        {
            "omega_sq_per_s2": omega_sq,
            "gravity_parameter": lam_nominal,
            "case_a_boom1_tip_normal_ft": ft(a_normal),
            "linear_tip_ft": ft(lin.total_m),
            "elastica_tip_ft": ft(exact_ex),
            "linear_over_elastica": lin.total_m / exact_ex,
            "v_half_angles_deg": {
                n: {
                    "upper": deg(g.upper_half_angle_rad),
                    "lower": deg(g.lower_half_angle_rad),
                    "upper_axis": deg(g.upper_axis_rad),
                    "misalignment": deg(g.misalignment_rad),
                }
                for n, g in geo.items()
            },
            "lowest_frequency_over_orbit_rate": float(chk.lowest_frequency_ratio.min()),
            "coriolis_max_growth_over_orbit_rate": float(chk.coriolis_growth_ratio.max()),
            "damping_ratio_needed": float(chk.coriolis_damping_needed.max()),
        },
        out.headline,
    )


with figures.batch():  # the figures are written side by side at the end
    main(snakemake)  # noqa: F821
