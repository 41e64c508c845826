"""How the foil stage's results are shown: its tables, its figures as functions of the results,
its macros, its headline and its scored rows.

The words are the paper's: the ledger's in ``paper/ledger/foil.yaml``, the scored rows' notes in
``paper/notes/foil.yaml``, the table and figure captions in ``paper/sections/foil.tex``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pandas as pd

from lss import foil_fold
from pipeline import figures, latex, ledger_text
from pipeline.latex import number_tex
from pipeline.record import FINDING_FIELDS, Recorder
from pipeline.scoring import equals_prediction, format_prediction, span_prediction
from studies.foil import FoilResults
from studies.foil_inputs import STANDARD_GRAVITY, TESTS

# Effective loads (N/m) of the Eq 6 and Eq 13 curves: from, to, points (log-spaced).
EQ6_LOAD_GRID_N_PER_M = (0.1, 1000.0, 100)
# Points of the Figure 2 curves along the tension parameter.
FIGURE2_POINTS = 60
# Extension under load (%) from which Figure A-12 shows the third test.
NEAR_DEPLOYMENT_EXTENSION_PCT = 90.0
# Rows of the model table: about this many, evenly spread over the third test.
MODEL_TABLE_ROWS = 8
ORDINALS = ("First", "Second", "Third", "Fourth", "Fifth")
MARKERS = {"first": "o", "second": "s", "third": "^"}
LABELS = {
    "first": "strip test 1 (A-1)",
    "second": "strip test 2 (A-3)",
    "third": "strip test 3 (A-8)",
}


def _source_table(pid: str) -> str:
    """The printed table a published id belongs to; text values of the chapter go together."""
    prefix = pid.split("-")[0]
    return "chapter text" if prefix in ("a", "s3") else f"Table {prefix[0].upper()}-{prefix[1:]}"


def _sig(value: float, digits: int = 3) -> str:
    """``digits`` significant figures, never in exponent notation for large values."""
    if abs(value) >= 10 ** (digits - 1):
        return f"{value:.0f}"
    return f"{value:.{digits}g}"


def _num(value: float, digits: int) -> str:
    """A siunitx number with ``digits`` significant figures, for the prose."""
    return number_tex(f"{_sig(value, digits)}")


def derived_frame(results: FoilResults) -> pd.DataFrame:
    """Every scored row: its table, the printed and the reproduced value, agreement, ledger."""
    rows = results.rows
    return pd.DataFrame(
        [
            {
                "id": pid,
                "table": _source_table(pid),
                "printed": rows.printed[pid],
                "reproduced": rows.value(pid),
                "agrees": bool(results.agrees(pid)),
                "ledger": rows.rows[pid]["ledger"],
            }
            for pid in sorted(rows.rows)
        ]
    )


def summary_frame(derived: pd.DataFrame) -> pd.DataFrame:
    """Per source table: rows, rows that agree, rows explained by the ledger, rows left open."""
    return (
        derived.assign(
            explained=lambda f: (~f["agrees"]) & (f["ledger"] != ""),
            open_=lambda f: (~f["agrees"]) & (f["ledger"] == ""),
        )
        .groupby("table", sort=True)
        .agg(
            rows=("id", "size"),
            agree=("agrees", "sum"),
            explained=("explained", "sum"),
            unexplained=("open_", "sum"),
        )
        .reset_index()
    )


def law_table(results: FoilResults) -> pd.DataFrame:
    """The fitted laws as printed: a, p, its standard error, the target loads with intervals."""
    fit = results.law.table
    shown = fit[["data", "points", "a", "p", "p_se"]].copy()
    for target in results.inputs.settings.fit_target_deployed_fractions:
        tag = f"{100 * target:g}"
        shown[f"N {tag} %"] = [
            f"{_sig(n)} [{_sig(lo)}, {_sig(hi)}]"
            for n, lo, hi in zip(
                fit[f"load_{tag}_n_per_m"],
                fit[f"load_{tag}_low"],
                fit[f"load_{tag}_high"],
                strict=True,
            )
        ]
    return shown


MODEL_COLUMNS = [
    "effective_load_n_per_m",
    "fold_angle_deg",
    "measured_undeployed_pct",
    "periodic_model_undeployed_pct",
    "tail_model_undeployed_pct",
    "measured_fold_height_m",
    "model_fold_height_m",
]


def model_table(results: FoilResults) -> pd.DataFrame:
    """About :data:`MODEL_TABLE_ROWS` rows of the model against the third test."""
    compare = results.model.compare
    return compare.iloc[:: max(1, len(compare) // MODEL_TABLE_ROWS)][MODEL_COLUMNS]


TABLES = {
    "summary": latex.Table(),
    "fit": latex.Table(
        headers={
            "data": "Data",
            "points": "Points",
            "p": "$p$",
            "p_se": "s.e. $p$",
            "a": "$a$",
        },
        formats={"a": "{:.3g}", "p": "{:.3f}", "p_se": "{:.3f}"},
    ),
    "model": latex.Table(
        headers={
            "effective_load_n_per_m": "$N$ (N/m)",
            "fold_angle_deg": r"$\theta_0$ (deg)",
            "measured_undeployed_pct": r"$u$ test (\%)",
            "periodic_model_undeployed_pct": r"$u$ elastica (\%)",
            "tail_model_undeployed_pct": r"$u$ tail (\%)",
            "measured_fold_height_m": "height test (m)",
            "model_fold_height_m": "$w_0$ elastica (m)",
        },
        formats={
            "effective_load_n_per_m": "{:.3g}",
            "fold_angle_deg": "{:.0f}",
            "measured_undeployed_pct": "{:.3g}",
            "periodic_model_undeployed_pct": "{:.3g}",
            "tail_model_undeployed_pct": "{:.3g}",
            "measured_fold_height_m": "{:.4f}",
            "model_fold_height_m": "{:.4f}",
        },
    ),
}


def frames(results: FoilResults) -> dict[str, pd.DataFrame]:
    """The CSV files (and, for those in :func:`table_specs`, the tables) by output name."""
    derived = derived_frame(results)
    return {
        "derived": derived,
        "summary": summary_frame(derived),
        "fit": results.law.table,
        "model": results.model.compare,
    }


def tables(results: FoilResults, written: dict[str, pd.DataFrame]) -> dict[str, pd.DataFrame]:
    """The frames the printed tables (:data:`TABLES`) show, by output name."""
    return {
        "summary": written["summary"].rename(columns={"table": "Source table"}),
        "fit": law_table(results),
        "model": model_table(results),
    }


def macros(results: FoilResults) -> dict:
    """The numbers the section's prose quotes (``\\Foil...``)."""
    settings, model, law, scan = (
        results.inputs.settings,
        results.model,
        results.law,
        results.scan,
    )
    rows = results.rows
    comparison = model.comparison
    pooled = law.pooled
    counts = results.row_counts()
    macros = {
        "Rows": counts["rows"],
        "RowsAgree": counts["agree"],
        "RowsExplained": counts["explained"],
        "RowsOpen": counts["open"],
        "GravityLow": number_tex(f"{scan.low:.5f}"),
        "GravityHigh": number_tex(f"{scan.high:.5f}"),
        "GravityStandard": number_tex(f"{STANDARD_GRAVITY:.5f}"),
        "GravityRows": int(scan.rows),
        "GravityCovered": int(scan.covered),
        "GravityStandardRows": int(scan.standard_rows),
        "Gravity": float(settings.gravity_m_per_s2),
        "EqTenRatio": model.eq10_over_direct,
        # the factor of Eq 8's dw over the derivative of Eq 6: it multiplies the mean square,
        # so it is the square of Eq 10's rms over that of Eqs 1-3 integrated directly
        "EqEightFactor": _num(model.eq10_over_direct**2, 1),
        "EqTenTau": model.tau_check,
        "ThetaFive": float(settings.figure5_theta0_deg),
        "TailShortening": model.tail_exact.shortening_nd,
        "TailHeight": model.tail_exact.fold_height_nd,
        "Stiffness": model.stiffness,
        "YieldAssumedMPa": settings.yield_stress_pa / 1e6,
        "HingeSixtyLoad": _num(model.hinge_60_load, 3),
        "HingeOpenLoad": _num(model.hinge_open_load, 3),
        "ThirdSixtyLoad": _num(model.third_reaches_60_load, 3),
        "YieldMedianMPa": _num(model.implied_yield_median_pa / 1e6, 2),
        "YieldMinMPa": _num(model.implied_yield_min_pa / 1e6, 2),
        "YieldMaxMPa": _num(model.implied_yield_max_pa / 1e6, 2),
        "LawA": _num(pooled.a, 3),
        "LawP": _num(pooled.p, 3),
        "LawPse": _num(pooled.p_se, 2),
        "LawPoints": pooled.points,
        "LawSd": _num(pooled.residual_sd, 2),
        "LawMaxLoad": law.max_load,
        "LawFlatP": _num(law.pooled_flat.p, 3),
        "LawUmax": settings.fit_max_undeployed_fraction,
        "Confidence": 100.0 * settings.fit_confidence,
        "PerTestHighMin": _num(min(law.per_test_final_loads), 3),
        "PerTestHighMax": _num(max(law.per_test_final_loads), 3),
        "FlatHigh": law.flat_final_load,
        "YoungsGPa": settings.youngs_modulus_pa / 1e9,
        "Thickness": settings.foil_thickness_m,
        "FoldSpacing": settings.fold_spacing_m,
        "RefLength": number_tex(f"{settings.strip_folded_length_m:.3f}"),
        "RemovedPct": 100.0 * settings.square_removed_area_fraction,
        "HingeRatio": _num(model.third_over_hinge_60, 2),
        "BThreeRowFourteenPrinted": number_tex(f"{rows.printed['b3-14-eff']}"),
        "BThreeRowFourteenOurs": _num(rows.value("b3-14-eff"), 4),
        "SquareRatioMin": _num(float(law.square_ratio.min()), 2),
        "SquareRatioMax": _num(float(law.square_ratio.max()), 2),
        "SquareLoadMin": _num(float(law.square_loads.min()), 2),
        "SquareLoadMax": _num(float(law.square_loads.max()), 2),
        "SquarePoints": len(law.square_ratio),
        "TailErrLow": _num(100.0 * comparison["tail_error_lowest_load"], 2),
        "TailErrLowLoad": _num(comparison["first_load_n_per_m"], 3),
        "TailCloseLoad": (
            _num(comparison["tail_close_load_n_per_m"], 2)
            if comparison["tail_close_load_n_per_m"] is not None
            else "--"
        ),
        # the relative gap under which the isolated tail counts as close, in percent
        "TailClosePct": f"{100.0 * settings.tail_close_relative_1:g}",
        "ModelRatioMax": _num(comparison["ratio_max"], 2),
        "ModelRatioMin": _num(comparison["ratio_min"], 2),
        "ModelUnderLoad": comparison["under_load_n_per_m"],
        "ModelLowLoad": comparison["lowest_load_n_per_m"],
        "TestOneLowRatio": comparison["ratio_lowest_load"],
    }
    for k, target in enumerate(law.targets):
        name = ORDINALS[k] if k < len(ORDINALS) else "Later"
        macros[f"Target{name}Pct"] = 100.0 * target["fraction"]
        macros[f"Target{name}Load"] = _num(target["load"], 3)
        macros[f"Target{name}Low"] = _num(target["low"], 3)
        macros[f"Target{name}High"] = _num(target["high"], 3)
    return macros


def headline(results: FoilResults) -> dict:
    """The stage's headline numbers (results/foil/headline.json)."""
    model, pooled = results.model, results.law.pooled
    return {
        "gravity_interval_m_per_s2": [results.scan.low, results.scan.high],
        "eq10_over_direct_rms": model.eq10_over_direct,
        "implied_hinge_yield_stress_median_pa": model.implied_yield_median_pa,
        "law": {"a": pooled.a, "p": pooled.p, "p_se": pooled.p_se, "points": pooled.points},
        "targets": {
            f"{100 * target['fraction']:g}": {
                "load_n_per_m": target["load"],
                "interval": [target["low"], target["high"]],
            }
            for target in results.law.targets
        },
    }


def figure_fig2(results: FoilResults):
    """Figure 2: rms fold displacement against the tension parameter."""
    settings = results.inputs.settings
    tau = np.geomspace(
        settings.figure2_tension_parameter_min,
        settings.figure2_tension_parameter_max,
        FIGURE2_POINTS,
    )
    fig, ax = figures.new()
    for k, theta_deg in enumerate(settings.figure2_theta0_deg):
        theta = math.radians(theta_deg)
        color = f"C{k}"
        ax.loglog(
            tau,
            foil_fold.rms_ratio_eq10(tau, theta),
            color=color,
            label=f"Eq 10, θ0 = {theta_deg:g}°",
        )
        ax.loglog(tau, foil_fold.rms_ratio_direct(tau, theta), color=color, ls="--")
    ax.plot([], [], "k--", label="Eqs 1-3 integrated (corrected)")
    ax.set_xlabel(r"tension parameter $EI/(b^2 N \ell)$")
    ax.set_ylabel(r"$\sqrt{\overline{w^2}}/b$")
    ax.legend(fontsize=8)
    return fig


def figure_fig4(results: FoilResults):
    """Figure 4: extension against load."""
    data = results.data
    fig, ax = figures.new()
    for test in TESTS:
        measured = data[test]
        ax.semilogx(
            measured["effective_load"],
            measured["extension_pct"],
            MARKERS[test],
            ms=4,
            label=LABELS[test],
            mfc="none",
        )
    ax.set_xlabel("effective load N (N/m)")
    ax.set_ylabel("extension under load (% of folded length)")
    ax.legend()
    return fig


def figure_fig5(results: FoilResults):
    """Figure 5: fold height against load, with Eq 6 for the configured theta0."""
    settings = results.inputs.settings
    data = results.data
    model = results.model
    theta_figure5 = math.radians(settings.figure5_theta0_deg)
    load = np.geomspace(*EQ6_LOAD_GRID_N_PER_M)
    eq6_height = foil_fold.fold_height_eq6(model.stiffness, load, theta_figure5)
    fig, ax = figures.new()
    ax.loglog(
        load,
        eq6_height,
        "k-",
        label=f"Eq 6, w0, θ0 = {settings.figure5_theta0_deg:g}°",
    )
    ax.loglog(load, 2.0 * eq6_height, "k:", label="Eq 6, 2 w0")
    second, third = data["second"], data["third"]
    ax.loglog(
        second["effective_load"],
        second["mean_height_m"],
        "s",
        mfc="none",
        ms=4,
        label="test 2, five-fold mean (A-3)",
    )
    shown = ~third["height_bound"]
    ax.loglog(
        third["effective_load"][shown],
        third["height_m"][shown],
        "^",
        mfc="none",
        ms=4,
        label="test 3, mean of all folds (A-8)",
    )
    ax.loglog(
        third["effective_load"][~shown],
        third["height_m"][~shown],
        "v",
        color="C1",
        ms=4,
        label="test 3, below reading resolution",
    )
    ax.set_xlabel("effective load N (N/m)")
    ax.set_ylabel("fold height (m)")
    ax.legend(fontsize=8)
    return fig


def figure_fig6_7(results: FoilResults):
    """Figures 6 and 7: the square sheet folded in two directions."""
    data = results.data
    third = data["third"]
    shown = ~third["height_bound"]
    square, wrinkle = data["square"], data["wrinkle"]
    fig, axes = figures.new(1, 3, figsize=(11.0, 3.6))
    axes[0].semilogx(square["tension_2t_n"], square["area_pct"], "o-", ms=4, label="area (B-3)")
    axes[0].semilogx(
        square["tension_2t_n"],
        square["length_pct"],
        "s-",
        ms=4,
        label="centre-to-corner length (B-2)",
    )
    axes[0].set_xlabel("tension load 2T (N)")
    axes[0].set_ylabel("deployment (% of flat sheet)")
    axes[0].legend(fontsize=8)
    axes[1].semilogx(square["effective_load"], square["area_pct"], "o", ms=4, label="test 1 (B-3)")
    axes[1].semilogx(
        wrinkle["effective_load"], wrinkle["area_pct"], "x", ms=5, label="test 2 (B-6, from load)"
    )
    for test in TESTS:
        measured = data[test]
        axes[1].semilogx(
            measured["effective_load"],
            measured["extension_pct"],
            MARKERS[test],
            ms=3,
            color="0.6",
            mfc="none",
        )
    axes[1].plot([], [], "o", color="0.6", mfc="none", label="strips (A-2, A-7, A-9)")
    axes[1].set_xlabel("effective load N = T/R (N/m)")
    axes[1].set_ylabel("deployment (%)")
    axes[1].legend(fontsize=8)
    axes[2].loglog(
        wrinkle["effective_load"], wrinkle["height_m"], "x-", ms=5, label="square, wrinkles (B-6)"
    )
    axes[2].loglog(
        third["effective_load"][shown],
        third["height_m"][shown],
        "^",
        mfc="none",
        ms=4,
        color="0.6",
        label="strip test 3 (A-8)",
    )
    axes[2].set_xlabel("effective load N (N/m)")
    axes[2].set_ylabel("fold/wrinkle height (m)")
    axes[2].legend(fontsize=8)
    return fig


def figure_fig_a6_a7(results: FoilResults):
    """Figures A-6 and A-7: relative contraction of the first strip test."""
    data = results.data
    first = data["first"]
    fig, axes = figures.new(1, 2, figsize=(9.0, 3.6))
    axes[0].plot(first["extension_pct"], first["relative_contraction_pct"], "o-", ms=4)
    axes[0].set_xlabel("extension under load (%)")
    axes[0].set_ylabel("relative contraction (%)")
    axes[1].plot(first["extension_squared_pct"], first["relative_contraction_pct"], "o-", ms=4)
    axes[1].set_xlabel("extension under load, squared (%)")
    axes[1].set_ylabel("relative contraction (%)")
    return fig


def figure_fig_a12(results: FoilResults):
    """Figure A-12: fold height near full deployment (third test)."""
    data = results.data
    third = data["third"]
    shown = ~third["height_bound"]
    near = third["extension_pct"] >= NEAR_DEPLOYMENT_EXTENSION_PCT
    fig, ax = figures.new()
    ax.plot(
        third["extension_pct"][near & shown],
        third["height_m"][near & shown],
        "^-",
        ms=4,
        label="measured",
    )
    ax.plot(
        third["extension_pct"][near & ~shown],
        third["height_m"][near & ~shown],
        "v",
        ms=4,
        label="below reading resolution (upper bound)",
    )
    ax.set_xlabel("extension under load (%)")
    ax.set_ylabel("fold height (m)")
    ax.legend()
    return fig


def figure_fig_law(results: FoilResults):
    """The deployment law, with Section 2's elastica for comparison."""
    settings = results.inputs.settings
    data = results.data
    model = results.model
    law = results.law
    loads = law.points[0]
    pooled = law.pooled
    fig, ax = figures.new()
    for test in TESTS:
        measured = data[test]
        undeployed = 1.0 - measured["loaded_m"] / settings.strip_folded_length_m
        ax.loglog(
            measured["effective_load"],
            undeployed,
            MARKERS[test],
            ms=4,
            mfc="none",
            label=LABELS[test],
        )
    grid = np.geomspace(
        min(loads) / 2.0,
        2.0 * pooled.load_for(1.0 - settings.fit_target_deployed_fractions[-1]),
        50,
    )
    ax.loglog(
        grid,
        pooled.undeployed(grid),
        "k-",
        label=f"fit u = {pooled.a:.3g} N^-{pooled.p:.3f}",
    )
    compare = model.compare
    opened = compare["periodic_model_undeployed_pct"] > 0.0
    ax.loglog(
        compare.loc[opened, "effective_load_n_per_m"],
        compare.loc[opened, "periodic_model_undeployed_pct"] / 100.0,
        "k:",
        label="elastica with measured θ0 (test 3)",
    )
    for target in settings.fit_target_deployed_fractions:
        ax.axhline(1.0 - target, color="0.7", lw=0.8)
    ax.set_xlabel("effective load N (N/m)")
    ax.set_ylabel("undeployed fraction u")
    ax.legend(fontsize=8)
    return fig


def figure_fig_hinge(results: FoilResults):
    """The plastic hinge: Eq 13 against the fold angles of the third test."""
    settings = results.inputs.settings
    data = results.data
    model = results.model
    third = data["third"]
    load = np.geomspace(*EQ6_LOAD_GRID_N_PER_M)
    fig, ax = figures.new()
    theta_assumed = foil_fold.hinge_angle_eq13(
        settings.yield_stress_pa, settings.foil_thickness_m, settings.youngs_modulus_pa, load
    )
    theta_implied = foil_fold.hinge_angle_eq13(
        model.implied_yield_median_pa,
        settings.foil_thickness_m,
        settings.youngs_modulus_pa,
        load,
    )
    ax.semilogx(
        load,
        np.degrees(theta_assumed),
        "k-",
        label=f"Eq 13, σy = {settings.yield_stress_pa / 1e6:.0f} MPa (assumed)",
    )
    ax.semilogx(
        load,
        np.degrees(theta_implied),
        "k--",
        label=f"Eq 13, σy = {model.implied_yield_median_pa / 1e6:.0f} MPa (median implied)",
    )
    ax.semilogx(
        third["effective_load"],
        third["angle_deg"],
        "^",
        mfc="none",
        label="test 3 (A-8)",
    )
    ax.set_xlabel("effective load N (N/m)")
    ax.set_ylabel("fold half angle θ0 (deg)")
    ax.set_ylim(-5, 95)
    ax.legend(fontsize=8)
    return fig


FIGURES = {
    "fig2": figure_fig2,
    "fig4": figure_fig4,
    "fig5": figure_fig5,
    "fig6_7": figure_fig6_7,
    "fig_a6_a7": figure_fig_a6_a7,
    "fig_a12": figure_fig_a12,
    "fig_law": figure_fig_law,
    "fig_hinge": figure_fig_hinge,
}


def prediction_spec(prediction) -> str:
    """The scorecard's spec of a study's prediction (``studies.foil_findings.Prediction``)."""
    if not prediction:
        return ""
    kind, *args = prediction
    if kind == "span":
        return span_prediction(*args)
    if kind == "equals":
        return equals_prediction(*args)
    return format_prediction(kind, *args)


def ledger_entries(templates: Mapping[str, Mapping], results: FoilResults) -> list[dict]:
    """The study's findings in the words of ``templates`` (paper/ledger/foil.yaml)."""
    facts_common = {"printed": results.rows.printed}
    entries = []
    for found in results.findings:
        fields = templates[found.template]
        if set(fields) != set(FINDING_FIELDS):
            raise ValueError(f"ledger template {found.template!r}: fields {sorted(fields)}")
        facts = facts_common | dict(found.facts)
        entries.append(
            {"id": found.id}
            | {
                name: ledger_text.render(str(fields[name]), facts, f"{found.template}.{name}")
                for name in FINDING_FIELDS
            }
        )
    return entries


def record(
    recorder: Recorder,
    results: FoilResults,
    note_templates: Mapping[str, str],
    ledger_templates: Mapping[str, Mapping],
) -> None:
    """Hand the scored rows (their notes rendered from ``note_templates``, paper/notes/foil.yaml)
    and the ledger entries (from ``ledger_templates``, paper/ledger/foil.yaml) to ``recorder``."""
    for pid, row in sorted(results.rows.rows.items()):
        note = row["note"]
        recorder.value(
            pid,
            row["reproduced"],
            note=ledger_text.render(note_templates[note], row["note_facts"], note) if note else "",
            ledger=row["ledger"],
            prediction=prediction_spec(row["prediction"]),
        )
    for entry in ledger_entries(ledger_templates, results):
        recorder.finding(entry["id"], **{k: v for k, v in entry.items() if k != "id"})
