"""How the phase stage's results are shown: its tables declared as data, its figures as
functions of the results, its macros, its headline and its scored rows.

The words are the paper's: table and figure captions in ``paper/sections/phase.tex``, the
ledger's in ``paper/ledger/phase.yaml``, the scored rows' notes in ``paper/notes/phase.yaml``.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from lss.phase_study import RequirementLimits
from pipeline import figures, latex
from pipeline.record import Recorder
from pipeline.scoring import printed_decimal
from studies.phase import PhaseResults

# LaTeX names of the phase-error cases in tables and legends
CASE_TEXT = {
    "random": "random (local for side lobes)",
    "linear_uniform": r"linear $\cos 2\phi'$, uniform",
    "linear_quadratic": r"linear $\cos 2\phi'$, quadratic",
    "quadratic_quadratic": r"quadratic $\cos 2\phi'$, quadratic",
    "spherical": "spherical, quadratic",
    "scallop": "scallop, uniform",
}


def case_text(name: str) -> str:
    """The case's name in tables and legends (unknown names escaped as they are)."""
    return CASE_TEXT.get(name, latex.escape(name))


F4 = "{:.4f}"
F2 = "{:.2f}"

TABLES = {
    "table_one": latex.Table(
        columns=(
            "p",
            "gain_factor",
            "half_power_width_lambda_over_d",
            "first_zero_lambda_over_d",
            "first_sidelobe_db",
        ),
        headers={
            "p": "$p$",
            "gain_factor": "gain factor $G$",
            "half_power_width_lambda_over_d": r"half-power width ($\lambda/D$)",
            "first_zero_lambda_over_d": r"first zero, $\sin\theta$ ($\lambda/D$)",
            "first_sidelobe_db": "first side lobe (dB below peak)",
        },
        formats={
            "gain_factor": F4,
            "half_power_width_lambda_over_d": F4,
            "first_zero_lambda_over_d": F4,
            "first_sidelobe_db": F2,
        },
    ),
    "accuracy": latex.Table(
        columns=(
            "case",
            "rms_rad",
            "axis_gain_direct",
            "axis_error_pct",
            "sidelobe_direct_db",
            "sidelobe_expansion_db",
        ),
        headers={
            "case": "error type",
            "rms_rad": r"rms (rad)",
            "axis_gain_direct": r"$g(0)$",
            "axis_error_pct": r"exp.\ error (\%)",
            "sidelobe_direct_db": "SL (dB)",
            "sidelobe_expansion_db": r"SL exp.\ (dB)",
        },
        formats={
            "case": case_text,
            "rms_rad": "{:.3f}",
            "axis_gain_direct": F4,
            "axis_error_pct": F2,
            "sidelobe_direct_db": F2,
            "sidelobe_expansion_db": F2,
        },
    ),
    "losses": latex.Table(
        columns=(
            "surface_rms_over_lambda",
            "case",
            "loss_exact_pct",
            "ruze_error_pct",
            "spencer_error_pct",
            "beam_broadening_pct",
        ),
        headers={
            "surface_rms_over_lambda": r"surface ($\lambda$)",
            "case": "error type",
            "loss_exact_pct": r"loss (\%)",
            "ruze_error_pct": r"$e^{-\overline{\delta^2}}$ (\%)",
            "spencer_error_pct": r"$1-\overline{\delta^2}$ (\%)",
            "beam_broadening_pct": r"HPBW (\%)",
        },
        formats={
            "case": case_text,
            "surface_rms_over_lambda": F4,
            "loss_exact_pct": F2,
            "ruze_error_pct": F2,
            "spencer_error_pct": F2,
            "beam_broadening_pct": F2,
        },
    ),
    "spherical": latex.Table(
        columns=(
            "f_over_d",
            "rms_eq37_rad",
            "rms_exact_rad",
            "rms_ratio",
            "gain_eq36_eq37",
            "gain_exact_path",
        ),
        headers={
            "f_over_d": "$F/D$",
            "rms_eq37_rad": "rms Eq.~37 (rad)",
            "rms_exact_rad": "rms exact (rad)",
            "rms_ratio": "exact/Eq.~37",
            "gain_eq36_eq37": "$g(0)$, Eqs.~36--37",
            "gain_exact_path": "$g(0)$, exact path",
        },
        formats={
            "f_over_d": F2,
            "rms_eq37_rad": F4,
            "rms_exact_rad": F4,
            "rms_ratio": F4,
            "gain_eq36_eq37": F4,
            "gain_exact_path": F4,
        },
    ),
    "ruze_summary": latex.Table(
        headers={
            "c_over_d": "$c/D$",
            "rms_rad": r"$\sigma$ (rad)",
            "axis_monte_carlo": "$g(0)$ MC",
            "axis_standard_error": "s.e.",
            "axis_exact": "$g(0)$ exact",
            "axis_ruze": "$g(0)$ Ruze",
            "wide_scattered_ratio_min": "ratio min",
            "wide_scattered_ratio_max": "ratio max",
            "monte_carlo_rms_z": "MC $z$",
        },
        formats={
            "c_over_d": "{:.3f}",
            "rms_rad": "{:.3f}",
            "axis_monte_carlo": F4,
            "axis_standard_error": F4,
            "axis_exact": F4,
            "axis_ruze": F4,
            "wide_scattered_ratio_min": "{:.3f}",
            "wide_scattered_ratio_max": "{:.3f}",
            "monte_carlo_rms_z": F2,
        },
    ),
}
# the frames written as CSV (the Ruze summary is printed only)
CSV_FRAMES = (
    "table_one",
    "patterns",
    "accuracy",
    "mainlobe",
    "losses",
    "sidelobes",
    "array",
    "ruze",
    "spherical",
)


def frames(results: PhaseResults) -> dict[str, pd.DataFrame]:
    """The stage's tables, by name (the CSV of those in CSV_FRAMES, the LaTeX body of those
    in TABLES)."""
    return {
        "table_one": pd.DataFrame(results.table_one),
        "patterns": pd.DataFrame(results.patterns),
        "accuracy": pd.DataFrame(results.accuracy),
        "mainlobe": pd.DataFrame(results.mainlobe),
        "losses": pd.DataFrame(results.losses),
        "sidelobes": pd.DataFrame(results.sidelobes),
        "array": pd.DataFrame(results.array),
        "ruze": pd.DataFrame(results.ruze),
        "ruze_summary": pd.DataFrame(results.ruze_summary),
        "spherical": pd.DataFrame(results.spherical),
    }


def requirements_table(limits: RequirementLimits, columns: list[str]) -> latex.Table:
    """The requirement table: the limits name its columns, the entries are n of lambda/n."""
    return latex.Table(
        columns=("case", *columns),
        headers={
            "case": "error type",
            **{f"loss_{d:g}_db": rf"{d:g}~dB loss" for d in limits.gain_loss_db},
            "sidelobe": rf"side lobe $\le -{limits.sidelobe_db:g}$~dB",
        },
        formats={"case": case_text, **{c: "{:.1f}" for c in columns}},
    )


def requirement_columns(frame: pd.DataFrame) -> list[str]:
    return [c for c in frame.columns if c != "case"]


def requirements_view(frame: pd.DataFrame) -> pd.DataFrame:
    """The requirement rows as n of lambda/n (the table prints n)."""
    view = frame.copy()
    for column in requirement_columns(frame):
        view[column] = 1.0 / view[column]
    return view


def requirements_macros(frame: pd.DataFrame, limits: RequirementLimits) -> dict:
    """The numbers the design-requirement paragraph quotes (prefix ``Phase``)."""
    by_case = frame.set_index("case")
    first = requirement_columns(frame)[0]
    return {
        "RequireSideLinear": 1.0 / by_case.loc["linear_uniform", "sidelobe"],
        "RequireSideSpherical": 1.0 / by_case.loc["spherical", "sidelobe"],
        "RequireSideRandom": 1.0 / by_case.loc["random", "sidelobe"],
        "RequireSideDb": float(limits.sidelobe_db),
        "RequireLossMax": 1.0 / frame[first].min(),
        "RequireLossMin": 1.0 / frame[first].max(),
        "RequireLossDb": float(limits.gain_loss_db[0]),
    }


# ------------------------------------------------------------------------------------------
# Figures
# ------------------------------------------------------------------------------------------
COLOURS = ["black", "tab:blue", "tab:red", "tab:green", "tab:purple"]
MAINLOBE_LABELS = {
    "ruze_random": r"random, $e^{-\overline{\delta^2}}$ (Ruze)",
    "spencer_one_minus": r"$1-\overline{\delta^2}$ (Spencer)",
    "scallop_eq52": "scallop, Eq. 52",
    "checkerboard_eq75": "checkerboard, Eq. 75",
}


def db(x):
    return 10.0 * np.log10(np.maximum(np.asarray(x, dtype=float), 1e-300))


def surface_labels(results: PhaseResults) -> list[str]:
    """The two surfaces as lambda/N, from the configured fractions (sec. 6: N = 50, 16)."""
    return [rf"$\lambda/{1 / f:.3g}$" for f in results.settings.surface_rms_over_wavelength]


def pattern_panel(ax, patterns: pd.DataFrame, figure: str, title: str) -> None:
    data = patterns[patterns["figure"] == figure]
    for colour, (rms, group) in zip(COLOURS, data.groupby("rms_rad"), strict=False):
        direct = group[group["method"] == "direct"]
        ax.plot(direct["u"], db(direct["gain"]), color=colour, label=f"rms {rms:g} rad, exact")
        if rms > 0:
            exp = group[group["method"] == "expansion"]
            ax.plot(exp["u"], db(exp["gain"]), color=colour, ls="--", lw=1, label="expansion")
            limit = group[group["method"] == "large_n_limit"]
            if len(limit):
                ax.plot(
                    limit["u"],
                    db(limit["gain"]),
                    color=colour,
                    ls=":",
                    lw=1.5,
                    label="Eq. 50 (large n)",
                )
    ax.set_ylim(-60, 2)
    ax.set_xlabel(r"$u = (2\pi a/\lambda)\sin\theta$")
    ax.set_ylabel("gain / ideal gain (dB)")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=6, ncol=2, loc="upper right")


def overall_figure(results: PhaseResults):
    """Figures 2-5: the overall errors' patterns, exact and by the expansion."""
    patterns = pd.DataFrame(results.patterns)
    fig, axes = figures.new(2, 2, figsize=(11.0, 8.0))
    fig.subplots_adjust(hspace=0.3)
    panels = {
        (0, 0): ("fig2", r"Fig. 2: linear $\cos 2\phi'$ error, uniform taper"),
        (0, 1): ("fig3", r"Fig. 3: linear $\cos 2\phi'$ error, quadratic taper"),
        (1, 0): ("fig4", r"Fig. 4: quadratic $\cos 2\phi'$ error, quadratic taper"),
        (1, 1): ("fig5", "Fig. 5: spherical reflector, quadratic taper"),
    }
    for place, (figure, title) in panels.items():
        pattern_panel(axes[place], patterns, figure, title)
    return fig


def scallop_figure(results: PhaseResults):
    """Figure 6: the small-scale error at finite n against the large-n limit."""
    fig, ax = figures.new()
    title = f"Fig. 6: small-scale error, n = {results.settings.scallop_order}, uniform taper"
    pattern_panel(ax, pd.DataFrame(results.patterns), "fig6", title)
    return fig


def _array_markers(ax, rows: pd.DataFrame, colour: str, step: int = 6) -> None:
    ax.plot(
        rows["u"][::step],
        db(rows["power"][::step]),
        "o",
        ms=3,
        mfc="none",
        color=colour,
        label="array sum",
    )


def array_figure(results: PhaseResults):
    """Figures 7-8 and the random-element check of Eq. 64."""
    array = pd.DataFrame(results.array)
    settings = results.settings
    n = settings.array_elements_per_side
    fig, (ax, ax8, ax_random) = figures.new(1, 3, figsize=(15.0, 4.0))
    fig7 = array[array["figure"] == "fig7"]
    for colour, (cut, group) in zip(COLOURS, fig7.groupby("cut"), strict=False):
        eq = group[group["method"] == "eq61"]
        name = r"$\phi = 0$" if cut == "phi0" else r"$\phi = \pi/4$"
        ax.plot(eq["u"], db(eq["power"]), color=colour, label=f"{name}, Eq. 61-62")
        _array_markers(ax, group[group["method"] == "array_sum"], colour)
    ax.set_ylim(-80, 2)
    ax.set_xlabel(r"$U = (\pi L/\lambda)\sin\theta$")
    ax.set_ylabel("relative power (dB)")
    ax.set_title(f"Fig. 7: square array without errors, N = {n}", fontsize=9)
    ax.legend(fontsize=7, loc="lower left")

    fig8 = array[array["figure"] == "fig8"]
    for colour, (delta, group) in zip(COLOURS, fig8.groupby("delta_rad"), strict=False):
        eq = group[group["method"] == "eq74"]
        ax8.plot(
            eq["u"],
            db(eq["power"]),
            color=colour,
            lw=1,
            label=rf"$\delta$ = {delta:g} rad, Eq. 74/86",
        )
        _array_markers(ax8, group[group["method"] == "array_sum"], colour)
    ax8.set_ylim(-100, 2)
    ax8.set_xlabel(r"$U = (\pi L/\lambda)\sin\theta$, $\phi = \pi/4$")
    ax8.set_ylabel("relative power (dB)")
    ax8.set_title(f"Fig. 8: checkerboard phase errors, N = {n}", fontsize=9)
    ax8.legend(fontsize=7, loc="lower left")

    random_rows = array[array["figure"] == "random"]
    p0_cut = fig7[(fig7["cut"] == "phi0") & (fig7["method"] == "eq61")]
    ax_random.plot(p0_cut["u"], db(p0_cut["power"]), color="black", lw=0.8, label="no errors")
    eq64 = random_rows[random_rows["method"] == "eq64"]
    ax_random.plot(eq64["u"], db(eq64["power"]), color="tab:red", label="Eq. 64 expectation")
    mc_rows = random_rows[random_rows["method"] == "monte_carlo"]
    ax_random.plot(
        mc_rows["u"][::3],
        db(mc_rows["power"][::3]),
        "o",
        ms=3,
        mfc="none",
        color="tab:red",
        label=f"Monte Carlo mean, {settings.random_trials} trials",
    )
    ax_random.set_ylim(-80, 2)
    ax_random.set_xlabel(r"$U = (\pi L/\lambda)\sin\theta$, $\phi = 0$")
    ax_random.set_ylabel("relative power (dB)")
    ax_random.set_title(
        rf"random element phases, $\sigma$ = {settings.random_phase_rms_rad:g} rad, N = {n}",
        fontsize=9,
    )
    ax_random.legend(fontsize=7, loc="lower left")
    return fig


def _surface_lines(ax, results: PhaseResults, y: float) -> None:
    for rms, text in zip((results.phase50, results.phase16), surface_labels(results), strict=True):
        ax.axvline(rms, color="grey", lw=0.8)
        ax.text(rms, y, text, fontsize=8, rotation=90, va="top", ha="right")


def _sidelobe_panel(ax, sidelobes: pd.DataFrame) -> None:
    for name, group in sidelobes.groupby("curve", sort=False):
        positive = group["increment"] > 0
        if name == "exact_scallop":
            down = ~positive
            ax.plot(
                group["rms_rad"][down],
                db(-group["increment"][down]),
                "x:",
                ms=4,
                label="scallop (decrease)",
            )
            ax.plot(
                group["rms_rad"][positive],
                db(group["increment"][positive]),
                "+:",
                ms=5,
                label="scallop (increase)",
            )
            continue
        ax.plot(
            group["rms_rad"][positive],
            db(group["increment"][positive]),
            "o-" if name.startswith("exact_") else "-",
            ms=3,
            lw=1.2,
            label=name.replace("_", " "),
        )


def gain_figure(results: PhaseResults):
    """Figures 9-10: main-lobe gain and first side-lobe increment against rms phase error."""
    labels = {
        **MAINLOBE_LABELS,
        "square_array_random": "random square array, "
        f"N = {results.settings.array_elements_per_side} (Eq. 65)",
    }
    fig, (ax, ax10) = figures.new(1, 2, figsize=(11.0, 4.2))
    for name, group in pd.DataFrame(results.mainlobe).groupby("curve", sort=False):
        style = "-" if not name.startswith("exact_") else "--"
        label = labels.get(name, "exact: " + name.removeprefix("exact_").replace("_", " "))
        ax.plot(group["rms_rad"], group["gain"], ls=style, lw=1.2, label=label)
    _surface_lines(ax, results, 1.0)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("rms phase error (rad)")
    ax.set_ylabel("main-lobe gain / error-free gain")
    ax.set_title("Fig. 9: effect of errors on main-lobe gain", fontsize=9)
    ax.legend(fontsize=6.5, loc="lower left")

    _sidelobe_panel(ax10, pd.DataFrame(results.sidelobes))
    _surface_lines(ax10, results, -1.0)
    ax10.set_ylim(-80, 0)
    ax10.set_xlabel("rms phase error (rad)")
    ax10.set_ylabel("side-lobe increment / degraded main lobe (dB)")
    ax10.set_title("Fig. 10: effect of errors on the first side lobe", fontsize=9)
    ax10.legend(fontsize=6.5, ncol=2, loc="lower right")
    return fig


def ruze_figure(results: PhaseResults):
    """Correlated random errors: Ruze's formula, the exact expectation and the Monte Carlo."""
    fig, ax = figures.new(figsize=(7.0, 4.5))
    groups = pd.DataFrame(results.ruze).groupby(["c_over_d", "rms_rad"])
    for colour, ((c, s), group) in zip(COLOURS[1:], groups, strict=False):
        ax.plot(
            group["u"], db(group["ruze"]), color=colour, lw=1, label=f"Ruze, c/D = {c:g}, rms {s:g}"
        )
        ax.plot(group["u"], db(group["exact"]), color=colour, ls="--", lw=1, label="exact, sampled")
        ax.plot(
            group["u"],
            db(group["monte_carlo"]),
            "o",
            ms=3,
            mfc="none",
            color=colour,
            label="Monte Carlo",
        )
    ax.set_ylim(-60, 2)
    ax.set_xlabel(r"$u = (\pi D/\lambda)\sin\theta$")
    ax.set_ylabel("mean gain / ideal gain (dB)")
    ax.set_title("Correlated random errors: Ruze, exact expectation, Monte Carlo", fontsize=9)
    ax.legend(fontsize=6.5, ncol=2, loc="upper right")
    return fig


FIGURES = {
    "fig_overall": overall_figure,
    "fig6": scallop_figure,
    "fig_array": array_figure,
    "fig_gain": gain_figure,
    "fig_ruze": ruze_figure,
}


# ------------------------------------------------------------------------------------------
# Macros, headline, scored rows
# ------------------------------------------------------------------------------------------
def headline(results: PhaseResults) -> dict:
    return {
        "table_one": pd.DataFrame(results.table_one).to_dict("records"),
        "surface_rms_phase_rad": {"lambda_50": results.phase50, "lambda_16": results.phase16},
        "loss_lambda_50_pct_ruze": 100 * (1 - results.ruze50),
        "sidelobe_increment_lambda_50": results.overall50,
        "local_sidelobe_lambda_16": results.local16,
    }


def macros(results: PhaseResults) -> dict:
    """The numbers the section quotes, by macro name (prefix ``Phase``)."""
    settings, eqs, checks = results.settings, results.equation_checks, results.array_checks
    accuracy, losses, table = (
        pd.DataFrame(results.accuracy),
        pd.DataFrame(results.losses),
        pd.DataFrame(results.table_one),
    )
    spherical = pd.DataFrame(results.spherical)
    phase50, phase16 = results.phase50, results.phase16
    overall50, local16 = results.overall50, results.local16
    e35, e51 = eqs["eq35"], eqs["eq51"]
    acc = accuracy.set_index(["case", "rms_rad"])
    at50, at16 = losses[losses.rms_rad == phase50], losses[losses.rms_rad == phase16]

    def side_lobe_db(p: int) -> float:
        rows = table[table.p == p]
        return float(rows.first_sidelobe_db.iloc[0]) if len(rows) else float("nan")

    return {
        # the error levels the prose names (config), as LaTeX text
        "EqCheckRms": f"{eqs['rms_rad']:g}",
        # largest side-lobe gap between expansion and direct integration at the source's levels
        "ExpansionSourceMaxDb": float(
            (accuracy.sidelobe_direct_db - accuracy.sidelobe_expansion_db)[
                accuracy.rms_rad < max(settings.expansion_rms_rad)
            ]
            .abs()
            .max()
        ),
        "ExpansionLevels": " and ".join(f"{r:g}" for r in sorted(settings.expansion_rms_rad)[:-1]),
        "ExpansionLargest": f"{max(settings.expansion_rms_rad):g}",
        "PrintedHpwPzero": results.width_search.printed[0],
        "HpwSearchStep": settings.hpw_search_table_step_u,
        "HpwSearchLevelDb": settings.hpw_search_level_db,
        "PhaseFiftyRad": phase50,
        "PhaseSixteenRad": phase16,
        "LossFiftyPct": 100 * (1 - results.ruze50),
        "LossFiftyMinPct": at50.loss_exact_pct.min(),
        "LossFiftyMaxPct": at50.loss_exact_pct.max(),
        "LossSixteenMinPct": at16.loss_exact_pct.min(),
        "LossSixteenMaxPct": at16.loss_exact_pct.max(),
        "LossSixteenRuzePct": 100 * (1 - np.exp(-(phase16**2))),
        "LossSixteenRuzeDb": 10 * np.log10(np.e) * phase16**2,
        "LossSixteenSpencerPct": 100 * phase16**2,
        "SideOverallFiftyDb": -10 * np.log10(overall50[results.worst_overall]),
        "SideGratingFiftyDb": -10 * np.log10(overall50["grating_eq85"]),
        "SideSphericalFiftyDb": -10 * np.log10(overall50["spherical"]),
        "SideLocalSixteenDb": -10 * np.log10(local16["eq67"]),
        "SideLocalSixteenApproxDb": -10 * np.log10(local16["eq68"]),
        "LocalN": local16["n_equivalent"],
        "HpwPzero": float(results.uniform["half_power_width_lambda_over_d"]),
        "SlPthreeDb": side_lobe_db(3),
        "SlPfourDb": side_lobe_db(4),
        "ExpansionErrSixteenPct": -float(acc.loc[("linear_uniform", phase16), "axis_error_pct"]),
        "ExpansionErrFiftyPct": -float(acc.loc[("linear_uniform", phase50), "axis_error_pct"]),
        "BroadenSixteenMaxPct": at16.beam_broadening_pct.max(),
        "BroadenFiftyMaxPct": at50.beam_broadening_pct.max(),
        "CheckerMaxDiff": latex.agreement(checks["checkerboard_max_abs_difference"], 1.0),
        "McMaxZ": results.facts["max_z"],
        "McTrials": int(checks["monte_carlo_trials"]),
        "ArrayN": int(settings.array_elements_per_side),
        "ScallopN": int(settings.scallop_order),
        "EqThirtyFiveDirect": e35["direct"]["gain"],
        "EqThirtyFiveCorrected": e35["corrected"]["gain"],
        "EqThirtyFivePrinted": e35["printed"]["gain"],
        "EqFiftyOneAxisRatio": e51["printed"][0] / e51["corrected"][0],
        "SeriesMaxDiff": eqs["bessel_series_max_difference"],
        "RuzeTrials": int(settings.ruze_trials),
        "RuzeGrid": int(settings.ruze_grid),
        "SphericalRatioMin": float(spherical.rms_ratio.min()),
        "SphericalRatioMax": float(spherical.rms_ratio.max()),
        # the captions' settings, as LaTeX text: the surfaces as lambda/N, D/lambda, u
        "SurfaceFineN": f"{1 / settings.surface_rms_over_wavelength[0]:.3g}",
        "SurfaceCoarseN": f"{1 / settings.surface_rms_over_wavelength[1]:.3g}",
        "SphericalDiameterWavelengths": f"{settings.spherical_diameter_over_wavelength:g}",
        "RuzeWideAngleU": f"{settings.ruze_wide_angle_u:g}",
    }


# The source's printed values the prose quotes: macro name -> published id.
PRINTED_MACROS = {
    "PrintedLossFiftyPct": "s6-loss-lambda50",
    "PrintedSideOverallFiftyDb": "s6-sl-overall-lambda50",
    "PrintedSideLocalSixteenDb": "s6-sl-local-lambda16",
}


def printed_macros(printed: Mapping[str, str]) -> dict[str, str]:
    """The printed values the section quotes (of a bound, its limit), with the source's digits."""
    return {
        name: latex.number_tex(str(printed_decimal(printed[key])))
        for name, key in PRINTED_MACROS.items()
    }


def scored_values(results: PhaseResults) -> list[tuple[str, float, str, str]]:
    """(published id, reproduced value, ledger id or "", prediction) of every scored row."""
    explained = results.width_search.uniform_explained
    rows = []
    for r in results.table_one:
        p = int(r["p"])
        rows.append((f"t1-gain-p{p}", r["gain_factor"], "", ""))
        hpw_ledger = "phase-table1-hpw-p0" if p == 0 and explained else ""
        # what the entry predicts: the width cut (not rounded) to the printed digits
        rows.append(
            (
                f"t1-hpw-p{p}",
                r["half_power_width_lambda_over_d"],
                hpw_ledger,
                "truncated" if hpw_ledger else "",
            )
        )
        rows.append((f"t1-zero-p{p}", r["first_zero_lambda_over_d"], "", ""))
        if p <= 2:
            rows.append((f"t1-sl-p{p}", r["first_sidelobe_db"], "", ""))
    overall, local = results.overall50, results.local16
    # the source's Ruze reading gives the printed digits
    rows.append(
        ("s6-loss-lambda50", 100 * (1 - results.ruze50), "phase-surface-to-phase", "digits:0.5")
    )
    rows.append(("s6-sl-overall-lambda50", -10 * np.log10(overall[results.worst_overall]), "", ""))
    rows.append(("s6-sl-local-lambda16", -10 * np.log10(local["eq67"]), "", ""))
    return rows


def record(
    recorder: Recorder,
    results: PhaseResults,
    notes: Mapping[str, str],
    entries: Mapping[str, Mapping[str, str]],
) -> None:
    """Hand the scored rows (with their notes) and the ledger entries to ``recorder``."""
    for key, value, ledger, prediction in scored_values(results):
        recorder.value(key, value, note=notes.get(key, ""), ledger=ledger, prediction=prediction)
    for key, fields in entries.items():
        recorder.finding(key, **fields)
