"""Stage `trade`, gather: merge the sweep chunks into the design-space tables and figures.

Thin adapter: reads the chunk CSVs, checks that together they cover the configured grid once,
and writes the sweep table, the mass table and feasibility summary (CSV and LaTeX), two figures,
the macros and headline numbers. The study publishes no source values, so the reproduced table
and the ledger are empty.
"""

import math

import numpy as np
import pandas as pd

from lss import trade
from lss import trade_montecarlo as mc
from pipeline import figures, unit_factors
from pipeline.io import read_json, write_csv, write_json
from pipeline.latex import fmt, number_tex, write_macros, write_table
from pipeline.scoring import write_ledger, write_reproduced

# figures are recorded as they are made and written side by side at the end
figures.defer()

# factors that earlier jobs found: pint is imported only for a unit pair none has met
unit_factors.install()

smk = snakemake  # noqa: F821 (injected by Snakemake's script directive)
cfg = smk.params.cfg
out = smk.output
KEYS = ["spin_rate_rev_per_hr", "segment_length_m", "imperfection", "frequency_hz"]


def merged_sweep():
    chunks = [read_json(path) for path in smk.input.chunks]
    if sorted(c["chunk"] for c in chunks) != list(range(cfg["sweep_chunks"])):
        raise ValueError("the sweep chunks do not cover 0..sweep_chunks-1 once")
    rows = [row for c in chunks for row in c["rows"]]
    sweep = pd.DataFrame.from_records(rows, columns=list(trade.ROW_COLUMNS))
    for column in ("mass_kg", "width_m", "mass_ratio", "margin", "bays", "smallest_diameter_m"):
        sweep[column] = sweep[column].astype(float)  # JSON null (no design) -> NaN
    sweep["reason"] = sweep["reason"].fillna("")
    sweep["feasible"] = sweep["feasible"].astype(bool)
    expected = len(trade.grid_from_config(cfg)) * len(trade.SHAPES)
    if len(sweep) != expected or sweep.duplicated([*KEYS, "shape"]).any():
        raise ValueError(
            f"the chunks hold {len(sweep)} rows, the grid needs {expected} distinct ones"
        )
    return sweep.sort_values([*KEYS, "shape"], kind="stable").reset_index(drop=True)


def lightest_per_point(frame):
    """The lighter feasible shape at each grid point (points with none are dropped)."""
    feasible = frame[frame["feasible"]]
    index = feasible.groupby(KEYS, sort=True)["mass_kg"].idxmin()
    return feasible.loc[index].reset_index(drop=True)


def nominal(frame):
    return frame[
        np.isclose(frame["imperfection"], cfg["nominal_imperfection_1"])
        & np.isclose(frame["frequency_hz"], cfg["nominal_frequency_hz"])
    ]


def mass_table(sweep):
    """Rows: spin rate; columns: segment length; cell: lighter feasible mass and its shape."""
    best = lightest_per_point(nominal(sweep))
    lengths = sorted(sweep["segment_length_m"].unique())
    rows = []
    for rate in sorted(sweep["spin_rate_rev_per_hr"].unique()):
        row = {"spin_rate_rev_per_hr": rate}
        for length in lengths:
            hit = best[
                (best["spin_rate_rev_per_hr"] == rate) & (best["segment_length_m"] == length)
            ]
            row[f"mass_kg_{length:g}"] = hit["mass_kg"].iloc[0] if len(hit) else math.nan
            row[f"shape_{length:g}"] = hit["shape"].iloc[0] if len(hit) else ""
        rows.append(row)
    return pd.DataFrame(rows), lengths


def write_mass_table(table, lengths):
    write_csv(table, out.mass_table)
    shown = table.copy()
    for length in lengths:
        key = f"mass_kg_{length:g}"
        shown[key] = [
            "--" if math.isnan(m) else rf"{number_tex(f'{m:.3g}')}\,{s[:2]}"
            for m, s in zip(table[key], table[f"shape_{length:g}"], strict=True)
        ]
    columns = ["spin_rate_rev_per_hr", *[f"mass_kg_{length:g}" for length in lengths]]
    headers = {"spin_rate_rev_per_hr": r"$\Omega$ (rev/hr)"}
    headers |= {
        f"mass_kg_{length:g}": rf"$2L = {number_tex(f'{length:g}')}$ m" for length in lengths
    }
    write_table(
        shown,
        out.mass_table_tex,
        columns=columns,
        headers=headers,
        formats={c: (lambda v: v) for c in columns[1:]} | {"spin_rate_rev_per_hr": "{:g}"},
        align="r" * len(columns),
        caption=(
            rf"Lighter feasible stick (kg; tu = tube, tr = truss) at $\delta = "
            rf"{fmt(cfg['nominal_imperfection_1'])}$ and "
            rf"\SI{{{fmt(cfg['nominal_frequency_hz'] / 1e9)}}}{{GHz}}; -- = no feasible design."
        ),
        label="tab:trade-mass",
    )


def feasibility_summary(sweep):
    rows = []
    for (delta, freq), group in sweep.groupby(["imperfection", "frequency_hz"], sort=True):
        best = trade.lightest(group.to_dict("records"))
        points = group.drop_duplicates(KEYS)
        feasible_points = lightest_per_point(group)
        rows.append(
            {
                "imperfection": delta,
                "frequency_ghz": freq / 1e9,
                "points": len(points),
                "feasible_points": len(feasible_points),
                "tube_feasible": int(group[(group["shape"] == "tube")]["feasible"].sum()),
                "truss_feasible": int(group[(group["shape"] == "truss")]["feasible"].sum()),
                "lightest_shape": best["shape"] if best else "",
                "lightest_spin_rate_rev_per_hr": best["spin_rate_rev_per_hr"] if best else math.nan,
                "lightest_segment_length_m": best["segment_length_m"] if best else math.nan,
                "lightest_mass_kg": best["mass_kg"] if best else math.nan,
            }
        )
    return pd.DataFrame(rows)


def write_feasible(summary):
    write_csv(summary, out.feasible)
    write_table(
        summary,
        out.feasible_tex,
        columns=[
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
        ],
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
            "imperfection": "{:g}",
            "frequency_ghz": "{:g}",
            "feasible_points": "{:d}",
            "points": "{:d}",
            "tube_feasible": "{:d}",
            "truss_feasible": "{:d}",
            "lightest_spin_rate_rev_per_hr": "{:g}",
            "lightest_segment_length_m": "{:g}",
            "lightest_mass_kg": "{:.3g}",
        },
        caption=(
            "Feasible grid points (a tube or a truss meets both budgets) for each imperfection "
            "and antenna frequency, and the lightest feasible stick."
        ),
        label="tab:trade-feasible",
    )


def plot_mass(sweep):
    fig, ax = figures.new()
    data = nominal(sweep)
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
                label=f"{shape}, 2L = {length:g} m",
            )
            colours[length] = line.get_color()
    floor = cfg["minimum_spin_rate_rev_per_hr"]
    ax.axvspan(
        data["spin_rate_rev_per_hr"].min(), floor, color="0.85", label="below pointing floor"
    )
    ax.set_yscale("log")
    ax.set_xlabel("spin rate (rev/hr)")
    ax.set_ylabel("stick mass (kg)")
    ax.legend(fontsize=6, ncol=2)
    figures.save(fig, out.fig_mass)


def plot_region(sweep):
    best = lightest_per_point(sweep)
    frequencies = sorted(sweep["frequency_hz"].unique())
    fig, axes = figures.new(1, len(frequencies), sharey=True, squeeze=False)
    fig.set_size_inches(3.0 * len(frequencies), 3.2)
    mine = best["mass_kg"].min() if len(best) else 1.0
    maxe = best["mass_kg"].max() if len(best) else 10.0
    from matplotlib.colors import LogNorm

    norm = LogNorm(vmin=mine, vmax=max(maxe, mine * 1.01))
    points = sweep.drop_duplicates(KEYS)
    scatter = None
    for ax, freq in zip(axes[0], frequencies, strict=True):
        here = points[
            np.isclose(points["frequency_hz"], freq)
            & np.isclose(points["imperfection"], cfg["nominal_imperfection_1"])
        ]
        good = best[
            np.isclose(best["frequency_hz"], freq)
            & np.isclose(best["imperfection"], cfg["nominal_imperfection_1"])
        ]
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
        ax.set_title(f"{freq / 1e9:g} GHz", fontsize=9)
        ax.set_xlabel("spin rate (rev/hr)")
        ax.set_yscale("log")
    axes[0][0].set_ylabel("segment length 2L (m)")
    axes[0][0].legend(fontsize=6, loc="lower right")
    if scatter is not None:
        fig.colorbar(scatter, ax=axes[0].tolist(), label="lightest feasible stick (kg)")
    figures.save(fig, out.fig_region)


def merged_montecarlo():
    """Pool every chunk's realisations at each rms phase; compare with Eq. (65)."""
    chunks = [read_json(path) for path in smk.input.montecarlo]
    if sorted(c["chunk"] for c in chunks) != list(range(cfg["monte_carlo_chunks"])):
        raise ValueError("the Monte Carlo chunks do not cover 0..monte_carlo_chunks-1 once")
    n = cfg["monte_carlo_elements_per_side"]
    rows = []
    for sigma in cfg["monte_carlo_rms_phase_rad"]:
        parts = [
            mc.GainSample(**s) for c in chunks for s in c["samples"] if s["rms_phase_rad"] == sigma
        ]
        pooled = mc.pool(parts)
        expected = mc.expected_mainlobe_gain(n, sigma)
        error = math.sqrt(pooled.variance / pooled.trials)
        rows.append(
            {
                "rms_phase_rad": sigma,
                "trials": pooled.trials,
                "mean_gain": pooled.mean,
                "standard_error": error,
                "eq65_gain": expected,
                "z": (pooled.mean - expected) / error if error > 0 else math.nan,
                "mean_loss_db": -10.0 * math.log10(pooled.mean),
                "eq65_loss_db": -10.0 * math.log10(expected),
            }
        )
    return pd.DataFrame(rows)


def write_montecarlo(frame):
    write_csv(frame, out.montecarlo)
    write_table(
        frame,
        out.montecarlo_tex,
        columns=[
            "rms_phase_rad",
            "trials",
            "mean_gain",
            "standard_error",
            "eq65_gain",
            "z",
            "eq65_loss_db",
        ],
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
        caption=(
            rf"Main-lobe gain of the $N = {cfg['monte_carlo_elements_per_side']}$ element array with "
            r"independent Gaussian element phase errors: the pooled Monte Carlo chunks against "
            r"Eq.~(65); $z$ = difference over its standard error."
        ),
        label="tab:trade-montecarlo",
    )


def phase_tolerance():
    """The rms phase, and rms element displacement, each loss budget allows at each frequency."""
    n = cfg["monte_carlo_elements_per_side"]
    rows = []
    for budget in cfg["gain_loss_budgets_db"]:
        sigma = mc.largest_rms_phase(n, budget)
        for freq in sorted(cfg["wave_frequencies_hz"]):
            rows.append(
                {
                    "loss_budget_db": budget,
                    "rms_phase_rad": sigma,
                    "frequency_ghz": freq / 1e9,
                    "rms_displacement_mm": 1e3
                    * mc.displacement_for_phase(sigma, smk.params.speed_of_light_m_per_s, freq),
                }
            )
    return pd.DataFrame(rows)


def write_tolerance(frame):
    write_csv(frame, out.tolerance)
    write_table(
        frame,
        out.tolerance_tex,
        columns=["loss_budget_db", "rms_phase_rad", "frequency_ghz", "rms_displacement_mm"],
        headers={
            "loss_budget_db": "loss budget (dB)",
            "rms_phase_rad": r"rms phase (rad)",
            "frequency_ghz": r"$f$ (GHz)",
            "rms_displacement_mm": "rms displacement (mm)",
        },
        formats={
            "loss_budget_db": "{:g}",
            "rms_phase_rad": "{:.4f}",
            "frequency_ghz": "{:g}",
            "rms_displacement_mm": "{:.3g}",
        },
        caption=(
            "Largest rms element phase error (Eq.~(65)), and the rms element displacement along "
            "the beam that gives it, for each main-lobe loss budget and antenna frequency."
        ),
        label="tab:trade-tolerance",
    )


def plot_montecarlo(frame):
    fig, ax = figures.new()
    n = cfg["monte_carlo_elements_per_side"]
    dense = np.linspace(0.0, max(frame["rms_phase_rad"]) * 1.05, 200)
    ax.plot(dense, [mc.expected_mainlobe_gain(n, s) for s in dense], "-", label="Eq. (65)")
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
    figures.save(fig, out.fig_montecarlo)


sweep = merged_sweep()
write_csv(sweep, out.sweep)
table, lengths = mass_table(sweep)
write_mass_table(table, lengths)
summary = feasibility_summary(sweep)
write_feasible(summary)
plot_mass(sweep)
plot_region(sweep)
montecarlo = merged_montecarlo()
write_montecarlo(montecarlo)
tolerance = phase_tolerance()
write_tolerance(tolerance)
plot_montecarlo(montecarlo)

best_nominal = trade.lightest(nominal(sweep).to_dict("records"))
feasible_all = lightest_per_point(sweep)
headline = {
    "points": len(sweep.drop_duplicates(KEYS)),
    "rows": len(sweep),
    "jobs": int(cfg["sweep_chunks"]),
    "feasible_points": len(feasible_all),
    "nominal_lightest": best_nominal,
    "monte_carlo_jobs": int(cfg["monte_carlo_chunks"]),
    "monte_carlo_realisations": int(montecarlo["trials"].iloc[0]),
    "monte_carlo_max_abs_z": float(montecarlo["z"].abs().max()),
}
write_json(headline, out.headline)
write_reproduced([], out.reproduced)
write_ledger([], out.ledger)
macros = {
    "Points": headline["points"],
    "Jobs": headline["jobs"],
    "FeasiblePoints": headline["feasible_points"],
    "SpinRates": len(cfg["spin_rates_rev_per_hr"]),
    "SegmentLengths": len(cfg["segment_lengths_m"]),
    "Imperfections": len(cfg["imperfections_1"]),
    "Frequencies": len(cfg["wave_frequencies_hz"]),
    "NominalImperfection": cfg["nominal_imperfection_1"],
    "NominalFrequencyGHz": cfg["nominal_frequency_hz"] / 1e9,
    "MinimumSpin": cfg["minimum_spin_rate_rev_per_hr"],
    "RequiredMargin": cfg["required_margin_1"],
    "MinimumDiameterToWall": cfg["minimum_diameter_to_wall_1"],
    "MassRatioMode": cfg["mass_ratio_mode"].replace("_", " "),
    "TrussLoadModel": cfg["truss_load_model"],
    "MonteCarloJobs": headline["monte_carlo_jobs"],
    "MonteCarloRealisations": headline["monte_carlo_realisations"],
    "MonteCarloMaxZ": headline["monte_carlo_max_abs_z"],
    "MonteCarloElements": cfg["monte_carlo_elements_per_side"],
}
if best_nominal:
    macros |= {
        "LightestMass": best_nominal["mass_kg"],
        "LightestShape": best_nominal["shape"],
        "LightestSpin": best_nominal["spin_rate_rev_per_hr"],
        "LightestLength": best_nominal["segment_length_m"],
    }
else:
    macros |= {
        name: "--" for name in ("LightestMass", "LightestShape", "LightestSpin", "LightestLength")
    }
write_macros(out.macros, "Trade", macros)
figures.write_deferred()
