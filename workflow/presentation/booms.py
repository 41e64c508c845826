"""How the booms stage's results are shown: its tables declared as data, its figures as
functions of the results, its macros, its headline and its scored rows.

The words are the paper's: table and figure captions in ``paper/sections/booms.tex``, the
ledger's in ``paper/ledger/booms.yaml``, the scored rows' notes in ``paper/notes/booms.yaml``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pandas as pd

from lss import booms
from lss.booms_stability import EXPONENT_PRECISION, GROWTH_PRECISION
from lss.units import to_si
from pipeline import figures, latex
from pipeline.io import resolve
from pipeline.record import Recorder
from pipeline.scoring import format_prediction
from studies.booms import LEAD_BOOM, BoomsResults, deg, ft

# The CSV of each frame (results/booms/<file>.csv), by the frame's name.
CSV_FILES = {
    "booms": "booms_csv",
    "cases": "cases_csv",
    "checks": "checks_csv",
    "appendix": "appendix_csv",
    "sweeps": "sweeps_csv",
    "branch": "branch_csv",
    "search": "search_csv",
}


def frames(results: BoomsResults) -> dict[str, pd.DataFrame]:
    """The stage's tables, by name (the CSV of each, and the LaTeX of those in TABLES)."""
    return {
        "booms": pd.DataFrame(results.boom_rows),
        "cases": pd.DataFrame(results.case_rows),
        "checks": pd.DataFrame(results.check_rows),
        "appendix": pd.DataFrame(results.appendix_rows),
        "sweeps": pd.DataFrame(results.sweep_rows),
        "branch": pd.DataFrame(results.branch_rows),
        "search": pd.DataFrame(results.search_rows),
    }


def resolved_cell(value: float) -> str:
    """A table cell of a value that ``resolve`` set: two digits, or 0 when it is zero."""
    return "0" if value == 0.0 else latex.number_tex(f"{value:.1e}")


CASE_COLUMNS = (
    "case",
    "sun_angle_deg",
    "delta_t_max_degf",
    "upper_half_angle_deg",
    "lower_half_angle_deg",
    "upper_axis_deg",
    "lower_axis_rotation_deg",
    "misalignment_deg",
    "boom1_tip_normal_ft",
)

# The frame and the tabular body of each LaTeX table, by output (captions: the section's)
TABLES = {
    "cases_tex": (
        "cases",
        latex.Table(
            columns=CASE_COLUMNS,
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
            formats={c: "{:.2f}" for c in CASE_COLUMNS if c != "case"},
        ),
    ),
    "booms_tex": (
        "booms",
        latex.Table(
            columns=(
                "case",
                "boom",
                "tip_x_ft",
                "tip_y_ft",
                "tip_normal_ft",
                "tip_axial_ft",
                "root_moment_lbf_ft",
                "root_shear_lbf",
                "root_tension_lbf",
            ),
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
        ),
    ),
    "appendix_tex": (
        "appendix",
        latex.Table(formats={"value": "{:.4g}", "unit": latex.unit_tex}),
    ),
    "checks_tex": (
        "checks",
        latex.Table(
            columns=(
                "case",
                "shooting_tip_gap_ft",
                "table1_gap_ft",
                "asymmetry_x_ft",
                "asymmetry_y_ft",
                "chain_extrapolated_gap_ft",
                "other_field_tip_gap_ft",
            ),
            headers={
                "case": "case",
                "shooting_tip_gap_ft": "shooting (ft)",
                "table1_gap_ft": "Table 1 (ft)",
                "asymmetry_x_ft": "mirror $x$ (ft)",
                "asymmetry_y_ft": "mirror $y$ (ft)",
                "chain_extrapolated_gap_ft": "chain model (ft)",
                "other_field_tip_gap_ft": "Eq 16 field (ft)",
            },
            formats={
                c: resolved_cell
                for c in (
                    "shooting_tip_gap_ft",
                    "table1_gap_ft",
                    "asymmetry_x_ft",
                    "asymmetry_y_ft",
                    "chain_extrapolated_gap_ft",
                    "other_field_tip_gap_ft",
                )
            },
        ),
    ),
    "stability_tex": (
        "checks",
        latex.Table(
            columns=(
                "case",
                "lowest_frequency_ratio",
                "coriolis_lowest_frequency_ratio",
                "coriolis_growth_ratio",
                "coriolis_growing_frequency_ratio",
                "coriolis_damping_needed",
            ),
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
        ),
    ),
}


# --- figures ---------------------------------------------------------------------------------


def _sun_label(sun_angle_deg: float, delta_t_max_degf: float) -> str:
    return rf"$\alpha$={sun_angle_deg:.0f}$^\circ$, $\Delta T$={delta_t_max_degf:.0f} F"


def panel_labels(results: BoomsResults) -> dict[str, str]:
    """The title of each panel of the shapes figure: the Figure 23 cases and the opposite sun."""
    labels = {}
    for case in results.inputs.cases:
        sun = (
            _sun_label(deg(case.sun_angle_rad), to_si(case.delta_t_max_k, "K", "delta_degF"))
            if case.solar_effects
            else "no solar effects"
        )
        labels[case.name] = f"({case.name}) {sun}"
    opposite = results.opposite_result.case
    labels[opposite.name] = _sun_label(
        results.inputs.opposite_sun_angle_deg,
        to_si(opposite.delta_t_max_k, "K", "delta_degF"),
    )
    return labels


def shapes_figure(results: BoomsResults):
    """The shapes of the four booms of each case, the undeflected booms dashed."""
    fig, axes = figures.new(2, 3, figsize=(9.0, 6.4))
    design = results.inputs.design
    panels = [*results.case_results.values(), results.opposite_result]
    labels = panel_labels(results)
    roots = booms.root_angles_rad(design.half_angle_rad)
    length_ft = ft(design.boom.length_m)
    for ax, result in zip(axes.flat, panels, strict=True):
        for number, solution in result.solutions.items():
            ax.plot(
                [0, length_ft * math.cos(roots[number])],
                [0, length_ft * math.sin(roots[number])],
                color="0.6",
                ls="--",
                lw=0.8,
            )
            ax.plot(ft(solution.y_m), ft(solution.x_m), lw=1.5)
            ax.annotate(str(number), (ft(solution.y_m[-1]), ft(solution.x_m[-1])), fontsize=8)
        case = result.case
        if case.solar_effects:
            arrow = 0.8 * length_ft
            ax.annotate(
                "",
                xy=(
                    0.55 * arrow * math.sin(case.sun_angle_rad),
                    0.55 * arrow * math.cos(case.sun_angle_rad),
                ),
                xytext=(
                    arrow * math.sin(case.sun_angle_rad),
                    arrow * math.cos(case.sun_angle_rad),
                ),
                arrowprops={"arrowstyle": "->", "color": "orange"},
            )
        ax.set_title(labels[case.name], fontsize=9)
        ax.set_aspect("equal")
        ax.set_xlim(-1.05 * length_ft, 1.05 * length_ft)
        ax.set_ylim(-1.05 * length_ft, 1.05 * length_ft)
        ax.tick_params(labelsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("y (along velocity), ft", fontsize=8)
    for ax in axes[:, 0]:
        ax.set_ylabel("x (local vertical), ft", fontsize=8)
    return fig


SWEEP_LABELS = {
    "length_m": "boom length, ft",
    "half_angle_rad": "V half-angle, deg",
    "altitude_m": "altitude, km",
    "delta_t_max_k": r"$\Delta T_{max}$, $^\circ$F",
}


def sweeps_figure(results: BoomsResults):
    """Boom 1's tip deflection and the V half-angles' changes across each swept parameter."""
    frame = pd.DataFrame(results.sweep_rows)
    names = sorted(case.name for case in results.inputs.cases)
    fig, axes = figures.new(2, 4, figsize=(11.0, 5.6))
    colours = {name: f"C{i}" for i, name in enumerate(names)}
    for column, parameter in enumerate(SWEEP_LABELS):
        top, bottom = axes[0, column], axes[1, column]
        for name, group in frame[frame.parameter == parameter].groupby("case", sort=True):
            colour = colours[name]
            top.plot(
                group.value,
                group.boom1_tip_normal_ft,
                marker="o",
                ms=3,
                color=colour,
                label=f"case {name}",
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
    return fig


def branch_figure(results: BoomsResults):
    """Boom 1 with every load scaled: elastica and linear tips, their ratio, the lowest mode."""
    branch = results.branch
    fig, (top, bottom) = figures.new(2, 1, figsize=(6.0, 6.0), sharex=True)
    load = [p.gravity_parameter for p in branch]
    top.plot(
        load, [-ft(p.nonlinear_normal_m) for p in branch], marker="o", label="elastica (exact)"
    )
    top.plot(load, [-ft(p.linear_normal_m) for p in branch], marker="s", label="linear (App. A)")
    top.set_ylabel("boom 1 tip deflection, ft")
    top.legend(fontsize=8)
    bottom.plot(
        load,
        [p.linear_normal_m / p.nonlinear_normal_m for p in branch],
        marker="o",
        label="linear / exact",
    )
    bottom.plot(
        load,
        [resolve(p.lowest_frequency_ratio, EXPONENT_PRECISION) for p in branch],
        marker="^",
        label=r"lowest $\Omega/\omega$ (stable branch)",
    )
    bottom.set_xlabel(r"gravity-gradient parameter $3\rho\omega^2\ell^4/EI$")
    bottom.legend(fontsize=8)
    return fig


FIGURES = {
    "fig_shapes": shapes_figure,
    "fig_sweeps": sweeps_figure,
    "fig_branch": branch_figure,
}


# --- macros, headline, scored rows -----------------------------------------------------------


def two_digits(value) -> float:
    """Two significant digits, for check residuals quoted in the prose."""
    return float(f"{float(value):.2g}")


def source_figure(value: float) -> str:
    """A configured value back in the source's unit, as the note writes it: six significant
    digits take off the round trip through SI, ``g`` drops the trailing zeros."""
    return f"{value:.6g}"


def macros(results: BoomsResults) -> dict:
    """The numbers the section quotes, by macro name (prefix ``Booms``)."""
    inputs = results.inputs
    design = inputs.design
    all_frames = frames(results)
    boom_frame, checks = all_frames["booms"], all_frames["checks"].set_index("case")
    branch_frame, search_frame = all_frames["branch"], all_frames["search"]
    row = boom_frame.set_index(["case", "boom"])
    linear, linear_note = results.linear, results.linear_note
    factor = results.linear_error_factor
    lam = results.gravity_parameter
    case_a_tip_ft = abs(ft(results.case_a_normal_m))
    nominal = deg(design.half_angle_rad)
    growth_max = checks.coriolis_growth_ratio.max()
    values = {
        "OmegaSq": results.omega_sq_per_s2,
        "GravityParameter": lam,
        "LinearTotal": ft(linear.total_m),
        "NoteTotal": abs(ft(linear_note.total_m)),
        "CaseANearestGap": abs(results.nearest_reading_gap_ft),
        "LinearSolar": ft(linear.solar_term_m),
        "LinearGravity": ft(linear.gravity_term_m),
        "LinearThermal": ft(linear.thermal_term_m),
        "LinearExactTip": ft(results.elastica_tip_m),
        "LinearRatio": linear.total_m / results.elastica_tip_m,
        "LinearTenFactor": "--" if factor is None else factor,
        "LinearTenLambda": "--" if factor is None else factor * lam,
        "CaseATip": case_a_tip_ft,
        "CaseAAxial": abs(ft(results.case_a_axial_m)),
        "CaseATotal": ft(math.hypot(results.case_a_normal_m, results.case_a_axial_m)),
        "AltitudeForStatement": "--"
        if results.statement_altitude_m is None
        else to_si(results.statement_altitude_m, "m", "km"),
        "LowAltitudeTip": abs(ft(results.low_altitude_tip_m["km"])),
        "LowAltitude": f"{inputs.low_altitude_statement:.0f}",
        "LinearThresholdPct": f"{100 * inputs.linear_error_threshold:.0f}",
        "LowestFrequency": float(checks.lowest_frequency_ratio.min()),
        "CoriolisGrowthMax": two_digits(growth_max),
        # the largest growth rate without the sun, as the exponents' precision prints it
        "CoriolisGrowthConservative": latex.number_tex(
            f"{checks.loc['a', 'coriolis_growth_ratio']:.2g}"
        ),
        "GrowthPrecision": latex.number_tex(f"{GROWTH_PRECISION:.0e}"),
        "CoriolisDampingNeeded": two_digits(checks.coriolis_damping_needed.max()),
        "CoriolisEfoldOrbits": two_digits(1.0 / (2.0 * math.pi * growth_max))
        if growth_max > 0
        else "--",
        "BranchLowestFrequency": float(np.nanmin(branch_frame.lowest_frequency_ratio)),
        "BranchMaxFactor": float(inputs.sweeps.load_factors[-1]),
        "MaxShootingGap": two_digits(checks.shooting_tip_gap_ft.max()),
        "MaxTableGap": two_digits(checks.table1_gap_ft.max()),
        "MaxChainGap": two_digits(checks.chain_extrapolated_gap_ft.max()),
        "MaxFieldGap": two_digits(checks.other_field_tip_gap_ft.max()),
        "SmallStrain": two_digits(
            max(c.delta_t_max_k for c in inputs.cases) * design.boom.thermal_expansion_per_k / 2
        ),
        "RootTensionA": float(row.loc[("a", LEAD_BOOM), "root_tension_lbf"]),
        "RootTensionMax": float(boom_frame.root_tension_lbf.max()),
        # The note's "upper limit for the tension at the fixed end": the whole boom along x.
        "RootTensionBound": to_si(
            1.5
            * design.boom.mass_per_length_kg_per_m
            * design.orbit_rate_rad_s**2
            * design.boom.length_m**2,
            "N",
            "lbf",
        ),
        "RootMomentA": float(row.loc[("a", LEAD_BOOM), "root_moment_lbf_ft"]),
        "NominalHalfAngle": nominal,
        # the design as the note gives it (its units), and the printed figure of case a
        "Length": source_figure(ft(design.boom.length_m)),
        "Stiffness": source_figure(
            to_si(design.boom.bending_stiffness_n_m2, "N*m**2", "lbf*ft**2")
        ),
        "Altitude": source_figure(to_si(design.altitude_m, "m", "km")),
        "StatementTip": inputs.printed_case_a_tip,
        "ChainLinks": " and ".join(str(links) for links in inputs.solver.chain_links),
        "ExampleCase": inputs.example_case,
        "StabilityLinks": inputs.solver.chain_links[1],
        "SearchStarts": int(search_frame.starts.sum()),
        "SearchConverged": int(search_frame.converged.sum()),
        "SearchDistinctMax": int(search_frame.distinct.max()),
        "SearchCurlMax": float(max(abs(v) for v in inputs.search.curl_range_rad)),
        "OppositeUpperChange": deg(results.opposite_result.geometry.upper_half_angle_rad) - nominal,
    }
    for name, result in results.case_results.items():
        geometry = result.geometry
        key = name.upper()
        values[f"Upper{key}"] = deg(geometry.upper_half_angle_rad)
        values[f"Lower{key}"] = deg(geometry.lower_half_angle_rad)
        values[f"Axis{key}"] = deg(geometry.upper_axis_rad)
        values[f"Misalign{key}"] = deg(geometry.misalignment_rad)
        values[f"TipOne{key}"] = float(row.loc[(name, LEAD_BOOM), "tip_normal_ft"])
    for case in inputs.cases:
        values[f"DeltaT{case.name.upper()}"] = source_figure(
            to_si(case.delta_t_max_k, "K", "delta_degF")
        )
    for name in results.case_results:
        values[f"Sym{name.upper()}"] = float(
            min(checks.loc[name, "asymmetry_x_ft"], checks.loc[name, "asymmetry_y_ft"])
        )
    return values


def switches(results: BoomsResults) -> dict[str, bool]:
    """The computed conclusions the section words (``\\ifBooms...``)."""
    checks = frames(results)["checks"].set_index("case")
    return {
        "CaseABelowStatement": abs(ft(results.case_a_normal_m)) < results.inputs.statement_ft,
        "BranchAllStable": all(point.stable for point in results.branch),
        "ConservativeGrowthZero": bool(checks.loc["a", "coriolis_growth_ratio"] == 0.0),
    }


def headline(results: BoomsResults) -> dict:
    checks = frames(results)["checks"]
    return {
        "omega_sq_per_s2": results.omega_sq_per_s2,
        "gravity_parameter": results.gravity_parameter,
        "case_a_boom1_tip_normal_ft": ft(results.case_a_normal_m),
        "linear_tip_ft": ft(results.linear.total_m),
        "elastica_tip_ft": ft(results.elastica_tip_m),
        "linear_over_elastica": results.linear.total_m / results.elastica_tip_m,
        "v_half_angles_deg": {
            name: {
                "upper": deg(result.geometry.upper_half_angle_rad),
                "lower": deg(result.geometry.lower_half_angle_rad),
                "upper_axis": deg(result.geometry.upper_axis_rad),
                "misalignment": deg(result.geometry.misalignment_rad),
            }
            for name, result in results.case_results.items()
        },
        "lowest_frequency_over_orbit_rate": float(checks.lowest_frequency_ratio.min()),
        "coriolis_max_growth_over_orbit_rate": float(checks.coriolis_growth_ratio.max()),
        "damping_ratio_needed": float(checks.coriolis_damping_needed.max()),
    }


# a ledger entry that names the note's own arithmetic predicts the printed digits
SOURCE_ARITHMETIC = "digits:0.5"


def scored_values(results: BoomsResults) -> list[tuple[str, float, str, str]]:
    """(published id, reproduced value, ledger id or "", prediction or "") of every row."""
    linear, linear_note = results.linear, results.linear_note
    solar, gravity, thermal = results.constants_source_units
    within = results.facts["within_round_figure"]
    step = results.inputs.statement_round_step_ft
    return [
        ("booms_omega_sq", results.omega_sq_per_s2, "", ""),
        ("booms_A", solar, "", ""),
        ("booms_B", gravity, "", ""),
        ("booms_C", thermal, "", ""),
        ("booms_lin_sp", ft(linear_note.solar_term_m), "", ""),
        ("booms_lin_gg", ft(linear_note.gravity_term_m), "booms-appA-rounding", SOURCE_ARITHMETIC),
        ("booms_lin_th", ft(linear_note.thermal_term_m), "booms-appA-rounding", SOURCE_ARITHMETIC),
        # the magnitude of the sum gives the printed digits
        ("booms_lin_total", abs(ft(linear_note.total_m)), "booms-appA-sign", SOURCE_ARITHMETIC),
        ("booms_lin_ratio", linear.total_m / results.elastica_tip_m, "", ""),
        # the entry explains the row while the deflection lies within the round figure's half
        # step
        (
            "booms_a_tip",
            abs(ft(results.case_a_normal_m)),
            "booms-case-a-150ft" if within else "",
            format_prediction("within_abs", step / 2) if within else "",
        ),
    ]


def record(
    recorder: Recorder,
    results: BoomsResults,
    notes: Mapping[str, str],
    entries: Mapping[str, Mapping[str, str]],
) -> None:
    """Hand the scored rows (with their notes) and the ledger entries to ``recorder``."""
    rows = scored_values(results)
    stale = sorted(set(notes) - {key for key, _, _, _ in rows})
    if stale:
        raise ValueError(f"notes for ids that are not scored: {stale}")
    for key, value, ledger, prediction in rows:
        recorder.value(key, value, note=notes.get(key, ""), ledger=ledger, prediction=prediction)
    for key, fields in entries.items():
        recorder.finding(key, **fields)
