"""How the pointing chapter is shown: its tables declared as data, its figures (1, 3 with 5, 4)
as functions of the results, its macros, its headline and its scored rows and ledger entries,
handed to the recorder.

The words are the paper's: the captions in ``paper/sections/pointing.tex``, the ledger's in
``paper/ledger/pointing.yaml``, the scored rows' notes in ``paper/notes/pointing.yaml``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import pandas as pd

from lss import pointing as pt
from pipeline import figures, latex
from pipeline.latex import number_tex
from pipeline.record import Recorder
from pipeline.scoring import printed_decimal
from studies.pointing import ChapterResults

FEED_MODELS = [f"{shape}_{mass}" for shape in pt.SHAPES for mass in pt.MASS_DISTRIBUTIONS]
COEFFICIENT_COLUMNS = (
    "f_over_d",
    "cm",
    "cm_numerical",
    "cm_printed",
    "cd",
    "cd_printed",
    "ks",
    "ks_cap",
    "ks_printed",
)
TABLES = {
    "coefficients": latex.Table(
        columns=COEFFICIENT_COLUMNS,
        headers={
            "f_over_d": "$f/D$",
            "cm": "$C_m$",
            "cm_numerical": "$C_m$ (integral)",
            "cm_printed": "printed",
            "cd": "$C_d$",
            "cd_printed": "printed",
            "ks": "$k_s$ (Eq 7)",
            "ks_cap": "$k_s$ (cap)",
            "ks_printed": "printed",
        },
        formats={
            "f_over_d": "{:g}",
            "cm": "{:.4g}",
            "cm_numerical": "{:.4g}",
            "cm_printed": "{:g}",
            "cd": "{:.4g}",
            "cd_printed": "{:g}",
            "ks": "{:.4f}",
            "ks_cap": "{:.4f}",
            "ks_printed": "{:g}",
        },
    ),
    "atmosphere": latex.Table(
        headers={
            "altitude_km": "$h$ (km)",
            "printed": "printed $P_d$ (N/m$^2$)",
            "ussa1976": "1976 std. (N/m$^2$)",
            "ratio": "ratio",
            "implied_density": r"implied $\rho$ (kg/m$^3$)",
        },
        formats={
            "altitude_km": "{:.0f}",
            "printed": "{:.3g}",
            "ussa1976": "{:.3g}",
            "ratio": "{:.2f}",
            "implied_density": "{:.3g}",
        },
    ),
    "feeds": latex.Table(
        headers={
            "f_over_d": "$f/D$",
            "printed": "printed",
            **{
                f"{shape}_{mass}": f"{shape[:5]}., {mass[:4]}."
                for shape in pt.SHAPES
                for mass in pt.MASS_DISTRIBUTIONS
            },
        },
        formats={"f_over_d": "{:g}", "printed": "{:g}", **{c: "{:.4f}" for c in FEED_MODELS}},
    ),
    "thermal": latex.Table(
        columns=("f_over_d", "support_over_d", "sphere", "paraboloid", "exact_1e3", "printed"),
        headers={
            "f_over_d": "$f/D$",
            "support_over_d": r"$\ell/D$",
            "sphere": "sphere",
            "paraboloid": "paraboloid",
            "exact_1e3": "exact geometry",
            "printed": "printed",
        },
        formats={
            "f_over_d": "{:g}",
            "support_over_d": "{:.4f}",
            "sphere": "{:.4f}",
            "paraboloid": "{:.4f}",
            "exact_1e3": "{:.4f}",
            "printed": "{:g}",
        },
    ),
}
# The chapter's ledger entries whose words are templates (paper/ledger/pointing.yaml).
LEDGER_IDS = (
    "pointing-penumbra-fraction",
    "pointing-omega-table",
    "pointing-atmosphere",
    "pointing-cm",
    "pointing-solar-cap",
    "pointing-moment-table",
    "pointing-crossover",
    "pointing-feed-mass",
    "pointing-eq53-omega",
    "pointing-eq59-ps",
    "pointing-anchor",
    "pointing-roll-factor",
    "pointing-feed-supports",
)


def moments_table(diameters_m) -> latex.Table:
    """The Sec. 3.2 moment table: per diameter the design value and the printed one."""
    columns = ["f_over_d"]
    for diameter in diameters_m:
        columns += [f"m{diameter:g}", f"p{diameter:g}"]
    return latex.Table(
        columns=tuple(columns),
        headers={
            "f_over_d": "$f/D$",
            **{f"m{diameter:g}": f"{diameter:g} m" for diameter in diameters_m},
            **{f"p{diameter:g}": "printed" for diameter in diameters_m},
        },
        formats={"f_over_d": "{:g}", **{c: "{:.4g}" for c in columns[1:]}},
    )


def frames(results: ChapterResults) -> dict[str, pd.DataFrame]:
    return {name: pd.DataFrame(rows) for name, rows in results.tables.items()}


def tables(results: ChapterResults) -> dict[str, latex.Table]:
    return {**TABLES, "moments": moments_table(results.inputs.block["diameters_m"])}


def pressures_figure(results: ChapterResults):
    curves, block = results.curves["pressures"], results.inputs.block
    heights = curves["heights_km"]
    fig, ax = figures.new()
    ax.loglog(heights[: len(curves["drag"])], curves["drag"], label=r"drag $P_d$ (Sec. 3.2 table)")
    ax.axhline(block["solar_pressure_pa"], color="C1", label=r"solar $p_s$, normal incidence")
    for unbalance, pressures in curves["gravity_gradient"].items():
        ax.loglog(heights, pressures, "--", label=f"gravity gradient, unbalance {unbalance:g} kg/m")
    ax.set_xlabel("altitude (km)")
    ax.set_ylabel("equivalent pressure (N/m$^2$)")
    ax.legend(fontsize=8)
    return fig


def pitch_figure(results: ChapterResults):
    """Figures 3 and 5 side by side: steady drag pitch and 2nd-harmonic solar pitch."""
    curves = results.curves["pitch"]
    focal_ratio = results.inputs.block["control_focal_ratio_1"]
    fig, axes = figures.new(1, 2, figsize=(9.0, 3.6), sharey=True)
    panels = (("Fig. 3: steady, drag", "steady"), ("Fig. 5: 2nd harmonic, solar", "harmonic"))
    for ax, (label, name) in zip(axes, panels, strict=True):
        for altitude_km, theta in curves[name]:
            ax.loglog(curves["ci_md"], theta, label=f"{altitude_km:g} km")
        ax.set_xlabel(r"$C_i\,m'D$ (kg/m)")
        ax.set_title(f"{label}, f/D = {focal_ratio:g}", fontsize=9)
    axes[0].set_ylabel("pitch angle (rad)")
    for ax in axes:
        ax.legend(fontsize=8)
    return fig


def anchor_figure(results: ChapterResults):
    curves = results.curves["anchor"]
    fig, ax = figures.new()
    for focal_ratio, minimum in curves["by_focal_ratio"].items():
        ax.semilogy(curves["heights_km"], minimum, label=f"f/D = {focal_ratio:g}")
    ax.set_xlabel("altitude (km)")
    ax.set_ylabel(r"minimum $m' z_a m_a/m_r$ (kg/m)")
    ax.legend()
    return fig


FIGURES = {"fig_1": pressures_figure, "fig_3_5": pitch_figure, "fig_4": anchor_figure}


def headline(results: ChapterResults) -> dict:
    values = results.values
    return {
        "cm_f_over_d_1": values["exact_moment_coefficient"],
        "ks_cap_over_eq7": values["cap_ratio"],
        "omega2_500km": values["rate_squared"],
        "theta0_mD_stated": values["theta0"],
        "theta0_mD_consistent": values["theta0_consistent"],
        "anchor_minimum": values["anchor_minimum"],
        "anchor_length_m": values["anchor_length_m"],
        "crossover_km": values["crossover_km"],
    }


def upper_bound_text(value: float) -> str:
    """A positive ``value`` rounded up to one significant figure (a bound it stays within)."""
    if not math.isfinite(value) or value <= 0:
        return "--"
    scale = 10 ** math.floor(math.log10(value))
    return f"{math.ceil(value / scale) * scale:g}"


def macros(results: ChapterResults) -> dict[str, str]:
    """The values the section quotes (macros ``\\Pointing...``), in the units it prints."""
    values, block = results.values, results.inputs.block
    printed = results.facts["printed"]

    def printed_number(key):
        return float(printed_decimal(printed[key]))

    exact_moment = values["exact_moment_coefficient"]
    return {
        "CmOne": f"{exact_moment:.5f}",
        "OmegaTableRadius": f"{block['omega_table_earth_radius_m'] / 1000:.1f}",
        "OmegaTableGravity": f"{block['omega_table_gravity_m_per_s2']:g}",
        "OmegaTableOff": f"{values['omega_offset_greatest_percent']:.1f}",
        "CmLeadTwo": f"{values['leading_moment_at_two']:.6f}",
        "CmTwo": f"{values['exact_moment_at_two']:.6f}",
        "KsRatio": f"{values['cap_ratio']:.3f}",
        "PenumbraTime": f"{values['penumbra_time_s']:.1f}",
        "PenumbraLength": f"{values['penumbra_length_km']:.0f}",
        "PenumbraFraction": f"{values['period_over_penumbra']:.0f}",
        "OmegaFive": f"{values['rate_squared'] * 1e6:.4f}",
        "ThetaZero": f"{values['theta0']:.3f}",
        "ThetaZeroConsistent": f"{values['theta0_consistent']:.3f}",
        "ThetaTwo": f"{values['theta2']:.3f}",
        "ThetaTwoConsistent": f"{values['theta2_consistent']:.3f}",
        "Ci": f"{values['example_coefficient']:.4f}",
        "InertiaRatio": f"{values['example_inertia_ratio']:.3f}",
        "PitchFrequency": f"{values['pitch_frequency']:.3f}",
        "AnchorMin": f"{values['anchor_minimum']:.3f}",
        "AnchorLength": f"{values['anchor_length_m']:.0f}",
        "Crossover": f"{values['crossover_km']:.0f}",
        "CrossoverExact": f"{values['crossover_exact_km']:.0f}",
        "SolarPressure": number_tex(f"{values['reflected_solar_pressure_pa']:.3e}"),
        "AtmosphereMin": f"{values['density_ratio_least']:.1f}",
        "AtmosphereMax": f"{values['density_ratio_greatest']:.1f}",
        "AtmosphereFitPct": upper_bound_text(values["atmosphere_fit_greatest_percent"]),
        "Shape": block["reflector_shape"],
        "Distribution": block["reflector_mass_distribution"],
        "CrossoverPs": f"{values['solar_pressure_crossover_km']:.0f}",
        "CmOneDiff": f"{100 * (1 - exact_moment / printed_number('appB_cm_10')):.0f}",
        "PrintedCrossoverA": printed["s45_solar_over_drag_km"],
        "PrintedCrossoverB": printed["s54_harmonic_over_steady_km"],
        "PrintedAnchor": printed["eq68_example"],
        "PrintedAnchorLength": f"{printed_number('eq69_length') / 1000:g}",
        "PrintedOmegaExample": number_tex(f"{printed['eq53_omega2']}"),
        "ReferenceAltitude": f"{block['example_altitude_km']:g}",
        "AnchorAltitude": f"{block['anchor_altitude_km']:g}",
        "SunAngle": f"{block['sun_angle_deg']:g}",
        "FocalRatio": f"{block['control_focal_ratio_1']:g}",
        "DesignFraction": f"{block['solar_pressure_design_pa'] / block['solar_pressure_pa']:.3g}",
        "DiameterMin": f"{block['diameter_range_m'][0]:g}",
        "DiameterMax": f"{block['diameter_range_m'][1]:g}",
        "FeedRatio": f"{block['example_feed_ratio_1']:g}",
        "NormalForce": f"{block['normal_force_coefficient_1']:g}",
        "MomentAltitude": f"{block['moment_table_altitude_km']:g}",
        "MomentPressure": number_tex(f"{values['moment_table_pressure']:.3g}"),
        # the diameters (m) of the moment table's entries that no C_m brings within the slip
        "MomentMissDiameters": ", ".join(
            f"{diameter:g}"
            for diameter in sorted(
                {
                    miss["diameter_m"]
                    for miss in results.facts["moment_misses"]
                    if abs(miss["percent"]) > results.facts["moment_slip_percent"]
                }
            )
        ),
    }


def record(
    recorder: Recorder,
    results: ChapterResults,
    notes: Mapping[str, str],
    ledger: Mapping[str, Mapping[str, str]],
) -> None:
    """The scored rows (with their notes) and the ledger entries, in the order computed."""
    recorder.scored_rows(results.scored, notes)
    recorder.findings(ledger, LEDGER_IDS)
