"""How the trade study's results are shown: its tables (tabular bodies; the captions are in
``paper/sections/trade.tex``), its figures, its macros and its headline. The design's own point
is marked in each table and map.

The conclusions the section words are macros: numbers, and 1/0 flags that the section turns
into ``\\if...`` conditionals to choose between its alternative sentences.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pandas as pd

from lss import trade, trade_montecarlo
from pipeline import figures, latex
from pipeline.latex import number_tex
from studies.trade import TradeResults, lightest_per_point

# How the design's own point is marked in the tables (the section's captions say so).
DESIGN_MARK = r"$^{\ast}$"
SHAPE_ABBREVIATIONS = {"tube": "tu", "truss": "tr"}
GIGA = 1e9
MILLI = 1e-3


def sweep_frame(results: TradeResults) -> pd.DataFrame:
    return pd.DataFrame.from_records(results.rows, columns=list(trade.ROW_COLUMNS))


def mass_table_frame(results: TradeResults) -> pd.DataFrame:
    return pd.DataFrame.from_records(results.mass_table)


def write_mass_table(results: TradeResults, path) -> None:
    """Lighter feasible mass and its shape per spin rate (rows) and segment length (columns);
    the design's cell marked."""
    table = mass_table_frame(results)
    point = results.inputs.design_point
    lengths = results.inputs.axes.segment_lengths_m
    shown = pd.DataFrame({"spin_rate_rev_per_hr": table["spin_rate_rev_per_hr"]})
    for length in lengths:
        cells = []
        for rate, mass, shape in zip(
            table["spin_rate_rev_per_hr"],
            table[f"mass_kg_{length:g}"],
            table[f"shape_{length:g}"],
            strict=True,
        ):
            cell = "--" if math.isnan(mass) else rf"{number_tex(f'{mass:.3g}')}\,"
            cell += SHAPE_ABBREVIATIONS.get(shape, "")
            if rate == point.spin_rate_rev_per_hr and length == point.segment_length_m:
                cell += DESIGN_MARK
            cells.append(cell)
        shown[f"mass_kg_{length:g}"] = cells
    columns = ["spin_rate_rev_per_hr", *[f"mass_kg_{length:g}" for length in lengths]]
    headers = {"spin_rate_rev_per_hr": r"$\Omega$ (rev/hr)"}
    headers |= {
        f"mass_kg_{length:g}": rf"$2L = {number_tex(f'{length:.4g}')}$ m" for length in lengths
    }
    latex.write_table(
        shown,
        path,
        columns=columns,
        headers=headers,
        formats={c: (lambda v: v) for c in columns[1:]} | {"spin_rate_rev_per_hr": "{:g}"},
        align="r" * len(columns),
        body_only=True,
    )


def feasible_frame(results: TradeResults) -> pd.DataFrame:
    return pd.DataFrame.from_records(results.feasible)


FEASIBLE_TABLE = latex.Table(
    columns=(
        "imperfection",
        "frequency_ghz",
        "feasible_points",
        "points",
        "tube_feasible",
        "truss_feasible",
        "lightest_shape",
        "lightest_spin_rate_rev_per_hr",
        "lightest_segment_length_m",
        "lightest_mass_kg",
    ),
    headers={
        "imperfection": r"$\delta$",
        "frequency_ghz": r"$f$ (GHz)",
        "feasible_points": "feasible",
        "points": "points",
        "tube_feasible": "tubes",
        "truss_feasible": "trusses",
        "lightest_shape": "lightest",
        "lightest_spin_rate_rev_per_hr": r"$\Omega$ (rev/hr)",
        "lightest_segment_length_m": r"$2L$ (m)",
        "lightest_mass_kg": r"$m_s$ (kg)",
    },
    formats={
        "imperfection": "{:.4g}",
        "feasible_points": "{:d}",
        "points": "{:d}",
        "tube_feasible": "{:d}",
        "truss_feasible": "{:d}",
        "lightest_spin_rate_rev_per_hr": "{:g}",
        "lightest_segment_length_m": "{:.4g}",
        "lightest_mass_kg": "{:.3g}",
    },
)


def write_feasible_table(results: TradeResults, path) -> None:
    """The feasibility summary, the design's imperfection and frequency marked."""
    frame = feasible_frame(results)
    shown = frame.copy()
    shown["frequency_ghz"] = [
        number_tex(f"{f / GIGA:.4g}") + (DESIGN_MARK if mark else "")
        for f, mark in zip(frame["frequency_hz"], frame["at_design"], strict=True)
    ]
    latex.Table(
        columns=FEASIBLE_TABLE.columns,
        headers=FEASIBLE_TABLE.headers,
        formats=dict(FEASIBLE_TABLE.formats) | {"frequency_ghz": lambda v: v},
    ).write(shown, path)


def montecarlo_frame(rows: list[dict]) -> pd.DataFrame:
    return pd.DataFrame.from_records(rows)


MONTECARLO_TABLE = latex.Table(
    columns=(
        "rms_phase_rad",
        "trials",
        "mean_gain",
        "standard_error",
        "eq65_gain",
        "z",
        "eq65_loss_db",
    ),
    headers={
        "rms_phase_rad": r"$\sigma$ (rad)",
        "trials": "realisations",
        "mean_gain": "sampled $G_0$",
        "standard_error": "std.\\ error",
        "eq65_gain": "Eq.~(65) $G_0$",
        "z": "$z$",
        "eq65_loss_db": "loss (dB)",
    },
    formats={
        "rms_phase_rad": "{:g}",
        "trials": "{:.0f}",
        "mean_gain": "{:.5f}",
        "standard_error": "{:.1e}",
        "eq65_gain": "{:.5f}",
        "z": "{:.2f}",
        "eq65_loss_db": "{:.3f}",
    },
)


def tolerance_frame(rows: list[dict]) -> pd.DataFrame:
    frame = pd.DataFrame.from_records(rows)
    frame["frequency_ghz"] = frame["frequency_hz"] / GIGA
    frame["rms_displacement_mm"] = frame["rms_displacement_m"] / MILLI
    return frame


def write_tolerance_table(frame: pd.DataFrame, path) -> None:
    shown = frame.copy()
    shown["frequency_ghz"] = [
        number_tex(f"{f:.4g}") + (DESIGN_MARK if mark else "")
        for f, mark in zip(frame["frequency_ghz"], frame["at_design"], strict=True)
    ]
    latex.Table(
        columns=("loss_budget_db", "rms_phase_rad", "frequency_ghz", "rms_displacement_mm"),
        headers={
            "loss_budget_db": "loss budget (dB)",
            "rms_phase_rad": r"rms phase (rad)",
            "frequency_ghz": r"$f$ (GHz)",
            "rms_displacement_mm": "rms displacement (mm)",
        },
        formats={
            "loss_budget_db": "{:g}",
            "rms_phase_rad": "{:.4f}",
            "frequency_ghz": lambda v: v,
            "rms_displacement_mm": "{:.3g}",
        },
    ).write(shown, path)


# ------------------------------------------------------------------------------------ figures
def plot_mass(results: TradeResults, minimum_spin_rate_rev_per_hr: float):
    """Mass against spin rate at the design's imperfection and frequency, per segment length;
    the design's point marked."""
    fig, ax = figures.new()
    point = results.inputs.design_point
    data = sweep_frame(results)
    data = data[
        (data["imperfection"] == point.imperfection) & (data["frequency_hz"] == point.frequency_hz)
    ]
    colours = {}
    for length, group in data.groupby("segment_length_m", sort=True):
        for shape, style in (("tube", "-"), ("truss", "--")):
            part = group[group["shape"] == shape].sort_values("spin_rate_rev_per_hr")
            (line,) = ax.plot(
                part["spin_rate_rev_per_hr"],
                part["mass_kg"],
                style,
                marker="o",
                markersize=3,
                color=colours.get(length),
                label=f"{shape}, 2L = {length:.4g} m",
            )
            colours[length] = line.get_color()
    own = results.facts["design_row"]
    if not math.isnan(own["mass_kg"]):
        ax.plot(
            [own["spin_rate_rev_per_hr"]],
            [own["mass_kg"]],
            marker="*",
            markersize=12,
            color="k",
            linestyle="none",
            label=f"the design ({own['shape']})",
        )
    low = data["spin_rate_rev_per_hr"].min()
    if low < minimum_spin_rate_rev_per_hr:
        ax.axvspan(low, minimum_spin_rate_rev_per_hr, color="0.85", label="below pointing floor")
    ax.set_yscale("log")
    ax.set_xlabel("spin rate (rev/hr)")
    ax.set_ylabel("stick mass (kg)")
    ax.legend(fontsize=6, ncol=2)
    return fig


def plot_region(results: TradeResults):
    """Per frequency, at the design's imperfection: the lightest feasible stick at each point;
    the design's point marked."""
    from matplotlib.colors import LogNorm

    point = results.inputs.design_point
    sweep = sweep_frame(results)
    plane = sweep[sweep["imperfection"] == point.imperfection]
    best = pd.DataFrame.from_records(
        lightest_per_point(results.rows), columns=list(trade.ROW_COLUMNS)
    )
    best = best[best["imperfection"] == point.imperfection]
    frequencies = results.inputs.axes.frequencies_hz
    fig, axes = figures.new(1, len(frequencies), sharey=True, squeeze=False)
    fig.set_size_inches(3.0 * len(frequencies), 3.2)
    low = best["mass_kg"].min() if len(best) else 1.0
    high = best["mass_kg"].max() if len(best) else 10.0
    norm = LogNorm(vmin=low, vmax=max(high, low * 1.01))
    points = plane.drop_duplicates(["spin_rate_rev_per_hr", "segment_length_m", "frequency_hz"])
    scatter = None
    for ax, frequency in zip(axes[0], frequencies, strict=True):
        here = points[points["frequency_hz"] == frequency]
        good = best[best["frequency_hz"] == frequency]
        ax.scatter(
            here["spin_rate_rev_per_hr"], here["segment_length_m"], marker="x", color="0.6", s=12
        )
        for shape, marker in (("tube", "s"), ("truss", "o")):
            part = good[good["shape"] == shape]
            scatter = ax.scatter(
                part["spin_rate_rev_per_hr"],
                part["segment_length_m"],
                c=part["mass_kg"],
                norm=norm,
                s=30,
                marker=marker,
                label=f"lightest is a {shape}",
            )
        if frequency == point.frequency_hz:
            ax.scatter(
                [point.spin_rate_rev_per_hr],
                [point.segment_length_m],
                marker="o",
                s=140,
                facecolors="none",
                edgecolors="k",
                linewidths=1.2,
                label="the design",
            )
        ax.set_title(f"{frequency / GIGA:.4g} GHz", fontsize=9)
        ax.set_xlabel("spin rate (rev/hr)")
        ax.set_yscale("log")
    axes[0][0].set_ylabel("segment length 2L (m)")
    axes[0][0].legend(fontsize=6, loc="lower right")
    if scatter is not None:
        fig.colorbar(scatter, ax=axes[0].tolist(), label="lightest feasible stick (kg)")
    return fig


def plot_montecarlo(frame: pd.DataFrame, cfg: Mapping):
    fig, ax = figures.new()
    elements = cfg["monte_carlo_elements_per_side"]
    dense = np.linspace(0.0, max(frame["rms_phase_rad"]) * 1.05, 200)
    ax.plot(
        dense,
        [trade_montecarlo.expected_mainlobe_gain(elements, s) for s in dense],
        "-",
        label="Eq. (65)",
    )
    ax.errorbar(
        frame["rms_phase_rad"],
        frame["mean_gain"],
        yerr=2.0 * frame["standard_error"],
        fmt="o",
        markersize=4,
        capsize=3,
        label=f"Monte Carlo, {int(frame['trials'].iloc[0])} realisations (2 std. errors)",
    )
    for budget in cfg["gain_loss_budgets_db"]:
        ax.axhline(10.0 ** (-budget / 10.0), color="0.6", linestyle=":", linewidth=1)
        ax.annotate(
            f"{budget:g} dB",
            (dense[-1], 10.0 ** (-budget / 10.0)),
            fontsize=7,
            ha="right",
            va="bottom",
        )
    ax.set_xlabel("rms element phase error (rad)")
    ax.set_ylabel("main-lobe gain / error-free gain")
    ax.legend(fontsize=8)
    return fig


# ----------------------------------------------------------------------- macros and headline
def _flag(value: bool) -> int:
    """A conditional's macro: 1 true, 0 false (the section's ``\\ifnum ...=1``)."""
    return 1 if value else 0


def _point_macros(prefix: str, row: Mapping | None) -> dict:
    if row is None:
        return {f"{prefix}{name}": "--" for name in ("Mass", "Shape", "Spin", "Length")}
    return {
        f"{prefix}Mass": row["mass_kg"],
        f"{prefix}Shape": row["shape"],
        f"{prefix}Spin": row["spin_rate_rev_per_hr"],
        f"{prefix}Length": row["segment_length_m"],
    }


def macros(results: TradeResults, cfg: Mapping, montecarlo: pd.DataFrame) -> dict:
    """Every number and conclusion the section quotes (prefix ``Trade``)."""
    inputs, facts = results.inputs, results.facts
    design, point, axes = inputs.design, inputs.design_point, inputs.axes
    own, other = facts["design_row"], facts["design_other_shape_row"]
    wall = design.material.wall_thickness_m
    values = {
        "Points": facts["points"],
        "Jobs": inputs.sweep_chunks,
        "FeasiblePoints": facts["feasible_points"],
        "SpinRates": len(axes.spin_rates_rev_per_hr),
        "SegmentLengths": len(axes.segment_lengths_m),
        "Imperfections": len(axes.imperfections),
        "Frequencies": len(axes.frequencies_hz),
        "FewestSegments": min(axes.segment_counts),
        "MostSegments": max(axes.segment_counts),
        "DesignFrequencyGHz": point.frequency_hz / GIGA,
        "DesignImperfection": point.imperfection,
        "DesignSpin": point.spin_rate_rev_per_hr,
        "DesignLength": point.segment_length_m,
        "DesignSegments": design.geometry.segment_count,
        "StickLength": design.geometry.stick_length_m,
        "WallThicknessMm": wall / MILLI,
        "AccuracyFraction": design.antenna.accuracy_wavelength_fraction_1,
        "DesignConstruction": design.stick.construction,
        "MinimumSpin": cfg["minimum_spin_rate_rev_per_hr"],
        "RequiredMargin": cfg["required_margin_1"],
        "MinimumDiameterToWall": cfg["minimum_diameter_to_wall_1"],
        "MassRatioMode": cfg["mass_ratio_mode"].replace("_", " "),
        "TrussLoadModel": cfg["truss_load_model"],
        "AnyFeasible": _flag(facts["lightest"] is not None),
        "BoundMovesOptimum": _flag(facts["bound_moves_optimum"]),
        "DesignSized": _flag(own["sized"]),
        "DesignMeetsMargin": _flag(own["meets_margin"]),
        "DesignThinWalled": _flag(own["thin_walled"]),
        "DesignAboveFloor": _flag(own["above_pointing_floor"]),
        "DesignFeasible": _flag(own["feasible"]),
        "DesignIsLightest": _flag(facts["design_is_lightest"]),
        "DesignOtherShapeLighter": _flag(facts["design_other_shape_lighter"]),
        "DesignMass": own["mass_kg"],
        "DesignMargin": own["margin"],
        "DesignDiameterToWall": own["smallest_diameter_m"] / wall,
        "OtherShape": other["shape"],
        "OtherShapeMass": other["mass_kg"],
        "TubeWins": facts["tube_wins"],
        "TrussWins": facts["truss_wins"],
        "ThinWallRejects": facts["thin_wall_truss_rejects"],
        "ThinWallBites": _flag(facts["thin_wall_truss_rejects"] > 0),
        "GridBelowFloor": _flag(
            min(axes.spin_rates_rev_per_hr) < cfg["minimum_spin_rate_rev_per_hr"]
        ),
        "MonteCarloJobs": int(cfg["monte_carlo_chunks"]),
        "MonteCarloRealisations": int(montecarlo["trials"].iloc[0]),
        "MonteCarloMaxZ": float(montecarlo["z"].abs().max()),
        "MonteCarloElements": cfg["monte_carlo_elements_per_side"],
    }
    values |= _point_macros("Lightest", facts["lightest"])
    values |= _point_macros("Unbounded", facts["unbounded_lightest"])
    return values


def headline(results: TradeResults, cfg: Mapping, montecarlo: pd.DataFrame) -> dict:
    facts = results.facts
    return {
        "points": facts["points"],
        "rows": len(results.rows),
        "jobs": results.inputs.sweep_chunks,
        "feasible_points": facts["feasible_points"],
        "design_point": {
            "spin_rate_rev_per_hr": results.inputs.design_point.spin_rate_rev_per_hr,
            "segment_length_m": results.inputs.design_point.segment_length_m,
            "imperfection": results.inputs.design_point.imperfection,
            "frequency_hz": results.inputs.design_point.frequency_hz,
        },
        "design_row": facts["design_row"],
        "lightest_at_design_plane": facts["lightest"],
        "monte_carlo_jobs": int(cfg["monte_carlo_chunks"]),
        "monte_carlo_realisations": int(montecarlo["trials"].iloc[0]),
        "monte_carlo_max_abs_z": float(montecarlo["z"].abs().max()),
    }
