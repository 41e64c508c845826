"""How the pointing stage's stability appendices are shown: the participation and damping
tables declared as data, the figures (D-1 with the stability map, the Mathieu chart, Figures
E-2 to E-4) as functions of the results, the macros, the headline and the scored rows.

The words are the paper's: the captions in ``paper/sections/pointing.tex``, the ledger's in
``paper/ledger/pointing_stability.yaml``, the scored rows' notes in
``paper/notes/pointing_stability.yaml``.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from pipeline import figures, latex
from pipeline.record import Recorder
from studies.pointing_stability import SECOND_HARMONIC, StabilityResults

LEDGER_IDS = (
    "pointing-mathieu",
    "pointing-debra-delp",
    "pointing-participation",
    "pointing-random-response",
    "pointing-damping",
    "pointing-amp2",
)
PARTICIPATION_SHOWN = (
    "harness_ratio",
    "p1_printed_formula",
    "p2_printed_formula",
    "p1_direct",
    "p2_direct",
    "static_sum",
    "static_exact",
)
TABLES = {
    "participation": latex.Table(
        columns=PARTICIPATION_SHOWN,
        headers={
            "harness_ratio": "$l/l_a$",
            "p1_printed_formula": "$P_1$ (E-11)",
            "p2_printed_formula": "$P_2$ (E-11)",
            "p1_direct": "$P_1$ (direct)",
            "p2_direct": "$P_2$ (direct)",
            "static_sum": r"$\sum P_i/x_i$",
            "static_exact": r"$1/(3\alpha\beta)$",
        },
        formats={c: "{:.4f}" for c in PARTICIPATION_SHOWN} | {"harness_ratio": "{:g}"},
    ),
    "damping": latex.Table(
        columns=(
            "alpha",
            "harness_ratio",
            "ad1",
            "ad1_printed",
            "ad2",
            "ad2_printed",
            "score1",
            "score2",
            "rss_printed_formula",
        ),
        headers={
            "alpha": r"$\alpha$",
            "harness_ratio": "$l/l_a$",
            "ad1": "$A_{d,1}$",
            "ad1_printed": "printed",
            "ad2": "$A_{d,2}$",
            "ad2_printed": "printed",
            "score1": r"$P_1/\sqrt{A_{d,1}}$",
            "score2": r"$P_2/\sqrt{A_{d,2}}$",
            "rss_printed_formula": "RSS, Eq E-11",
        },
        formats={
            "alpha": "{:g}",
            "harness_ratio": "{:g}",
            "ad1": "{:.5f}",
            "ad1_printed": "{:g}",
            "ad2": "{:.4f}",
            "ad2_printed": "{:g}",
            "score1": "{:.3f}",
            "score2": "{:.3f}",
            "rss_printed_formula": "{:.3f}",
        },
    ),
}


def frames(results: StabilityResults) -> dict[str, pd.DataFrame]:
    return {
        "participation": pd.DataFrame(list(results.participation)),
        "damping": pd.DataFrame(list(results.damping)),
    }


def rigid_figure(results: StabilityResults):
    """Figure D-1 (frequencies) beside the stability map of the full Eq D-2."""
    curves, rigid_map = results.rigid_curves, results.stability_map
    ratios = curves["ratios"]
    fig, (ax, ax_map) = figures.new(1, 2, figsize=(10.0, 3.8))
    ax.plot(ratios, curves["pitch"], "k", label="pitch")
    for j, (ixx_iyy, modes) in enumerate(curves["roll_yaw"].items()):
        for k, style in ((0, ":"), (1, "-")):
            ax.plot(
                ratios,
                modes[k],
                style,
                color=f"C{j}",
                label=f"{'yaw' if k == 0 else 'roll'}, $I_{{xx}}/I_{{yy}}$ = {ixx_iyy:g}",
            )
    ax.axhline(2.0, color="grey", lw=0.6)
    ax.set_xlabel(r"$I_{zz}/I_{xx}$")
    ax.set_ylabel(r"$\omega/\Omega$")
    ax.set_title("Fig. D-1", fontsize=9)
    ax.legend(fontsize=7, ncol=2)
    izz_grid, iyy_grid = rigid_map["izz_grid"], rigid_map["iyy_grid"]
    ax_map.contourf(
        izz_grid, iyy_grid, rigid_map["stable"].astype(float), levels=[0.5, 1.5], colors=["C0"]
    )
    ax_map.plot([1.0, izz_grid[-1]], [1.0, 1.0], "k--", lw=0.8)
    ax_map.plot([1.0, 1.0], [iyy_grid[0], 1.0], "k--", lw=0.8)
    ax_map.plot(izz_grid, izz_grid, ":", color="grey", lw=0.8)
    ax_map.set_xlabel(r"$I_{zz}/I_{xx}$")
    ax_map.set_ylabel(r"$I_{yy}/I_{xx}$")
    ax_map.set_title("stable (shaded): roots of Eq D-2; dashed: Eq D-10", fontsize=9)
    return fig


def mathieu_figure(results: StabilityResults):
    """Unstable tongues of theta'' + w^2 (1 + eps cos t) theta = 0, with the chapter's ranges."""
    chart = results.mathieu_chart
    fig, ax = figures.new()
    ax.contourf(
        chart["frequencies"],
        chart["epsilons"],
        chart["unstable"].astype(float),
        levels=[0.5, 1.5],
        colors=["C3"],
        alpha=0.6,
    )
    epsilon = results.inputs.block["mathieu_epsilon_1"]
    for band, label in zip(results.bands, ("computed", None), strict=True):
        ax.plot(band, [epsilon, epsilon], "k-", lw=2, label=label)
    # the printed ranges just above the computed ones, so that both show
    for k, band in enumerate(results.printed_bands):
        offset = epsilon + 0.02
        ax.plot(band, [offset, offset], "b-", lw=2, label="printed" if k == 0 else None)
    ax.set_xlabel(r"$\omega_y/\Omega$")
    ax.set_ylabel(r"$\epsilon_1$")
    ax.set_title("unstable (shaded): Floquet multipliers of Eq 54 with Eq 61", fontsize=9)
    ax.legend(fontsize=8)
    return fig


def cable_figure(results: StabilityResults):
    """Figures E-2, E-3 and E-4: frequencies, mode shapes and amplification of the anchor."""
    fig, (ax_f, ax_s, ax_a) = figures.new(1, 3, figsize=(12.0, 3.6))
    for j, curve in enumerate(results.cable_curves):
        ratio = curve["harness_ratio"]
        for k, style in ((0, "--"), (1, "-")):
            label = f"{'1st' if k == 0 else '2nd'}, l/l_a = {ratio:g}"
            ax_f.loglog(
                curve["alphas"],
                np.sqrt(curve["frequency_squared"][:, k]),
                style,
                color=f"C{j}",
                label=label,
            )
            ax_s.semilogx(curve["alphas"], curve["shapes"][k], style, color=f"C{j}", label=label)
        ax_a.semilogy(
            curve["frequencies"], curve["amplification"], color=f"C{j}", label=f"l/l_a = {ratio:g}"
        )
    ax_f.set(xlabel=r"$\alpha$", ylabel=r"$\omega/\Omega$", title="Fig. E-2")
    ax_s.set(xlabel=r"$\alpha$", ylabel=r"$\theta_a/\theta$", title="Fig. E-3")
    ax_a.axvline(SECOND_HARMONIC, color="grey", lw=0.6)
    ax_a.set(
        xlabel=r"$\omega/\Omega$",
        ylabel=r"$|\theta/\theta_0|$",
        title=rf"Fig. E-4, $\alpha$ = {results.inputs.block['figure_e4_alpha_1']:g}",
    )
    ax_f.legend(fontsize=6)
    ax_a.legend(fontsize=7)
    return fig


FIGURES = {"fig_d1": rigid_figure, "fig_mathieu": mathieu_figure, "fig_e": cable_figure}


def headline(results: StabilityResults) -> dict:
    return {
        "mathieu_band2": list(results.bands[1]),
        "participation_direct": {
            f"{row['harness_ratio']:g}": [row["p1_direct"], row["p2_direct"]]
            for row in results.participation
        },
    }


def macros(results: StabilityResults) -> dict[str, str]:
    """The values the section quotes (macros ``\\Pointing...``)."""
    config, (band1, band2) = results.inputs.block, results.bands
    first = results.participation[0]
    return {
        "BandOneLow": f"{band1[0]:.4f}",
        "BandOneHigh": f"{band1[1]:.4f}",
        "BandTwoLow": f"{band2[0]:.4f}",
        "BandTwoHigh": f"{band2[1]:.4f}",
        "Epsilon": f"{config['mathieu_epsilon_1']:g}",
        "AlphaFigure": f"{config['figure_e4_alpha_1']:g}",
        "DampingAgreement": f"{results.values['damping_agreement_percent']:.1f}",
        "ParticipationAlpha": f"{config['participation_alpha_1']:g}",
        "ParticipationColumn": f"{config['participation_harness_ratios_1'][0]:g}",
        "ParticipationReading": f"{config['participation_first_mode_ratios_1'][0]:g}",
        "ParticipationImpliedRatio": f"{first['mode_ratio_2_implied']:.4f}",
        "ParticipationModeRatio": f"{first['mode_ratio_2']:.4f}",
        "BandTwoWidthRatio": f"{results.values['band2_width_ratio']:.2f}",
    }


def record(
    recorder: Recorder,
    results: StabilityResults,
    notes: Mapping[str, str],
    ledger: Mapping[str, Mapping[str, str]],
) -> None:
    """The scored rows (with their notes) and the ledger entries, in the order computed."""
    recorder.scored_rows(results.scored, notes)
    recorder.findings(ledger, LEDGER_IDS)
