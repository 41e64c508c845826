"""How the spin stage's results are shown: its tables declared as data, its figures as
functions of the results, its interface, macros, headline and scored rows; and the same for
the spin-stability inertia of the structure as designed.

The words are the paper's: table and figure captions in ``paper/sections/spin.tex``, the
ledger's in ``paper/ledger/spin.yaml``, the scored rows' notes in ``paper/notes/spin.yaml``.
"""

from __future__ import annotations

from collections.abc import Mapping
from datetime import datetime

import numpy as np
import pandas as pd

from lss.units import to_si
from pipeline import figures, latex
from pipeline.record import Recorder
from pipeline.scoring import equals_prediction, format_prediction
from studies.spin import APPENDIX_B_COLUMNS, SpinResults, StabilityResults

TABLES = {
    "precession": latex.Table(
        columns=(
            "spin_rev_per_hr",
            "step_s",
            "radius_in",
            "mass_slug",
            "ixx_1e9_slug_ft2",
            "izz_1e9_slug_ft2",
            "precession_published_deg",
            "precession_model_deg",
        ),
        headers={
            "spin_rev_per_hr": r"$\Omega$ (rev/hr)",
            "step_s": r"$\Delta t$ (s)",
            "radius_in": "radius (in)",
            "mass_slug": "mass (slug)",
            "ixx_1e9_slug_ft2": r"$I_{xx}$ ($10^9$ slug ft$^2$)",
            "izz_1e9_slug_ft2": r"$I_{zz}$ ($10^9$ slug ft$^2$)",
            "precession_published_deg": "App.~B (deg)",
            "precession_model_deg": "model (deg)",
        },
        formats={
            "spin_rev_per_hr": "{:.0f}",
            "step_s": "{:.0f}",
            "radius_in": "{:.2f}",
            "mass_slug": "{:.1f}",
            "ixx_1e9_slug_ft2": "{:.3f}",
            "izz_1e9_slug_ft2": "{:.3f}",
            "precession_published_deg": "{:.3f}",
            "precession_model_deg": "{:.2e}",
        },
    ),
    "variants": latex.Table(
        columns=("variant", "radius_max_abs_rel_err", "mass_max_abs_rel_err"),
        headers={
            "variant": "sizing variant",
            "radius_max_abs_rel_err": "max $|$rel.\\ error$|$, radius",
            "mass_max_abs_rel_err": "max $|$rel.\\ error$|$, mass",
        },
        formats={"radius_max_abs_rel_err": "{:.2e}", "mass_max_abs_rel_err": "{:.2e}"},
    ),
}
# The LaTeX file each table of TABLES is written to (rule output names).
TABLE_OUTPUTS = {"precession": "appendix_b_tex", "variants": "variants_tex", "study": "study_tex"}
# The CSV file of each frame (rule output names).
CSV_OUTPUTS = {
    "precession": "precession",
    "variants": "variants",
    "precession_search": "precession_search",
    "study": "study",
    "history": "history",
    "declination": "declination",
}
STABILITY_TABLE = latex.Table(
    headers={
        "part": "part",
        "count": "count",
        "mass_kg": "mass (kg)",
        "ixx_kg_m2": r"$I_{xx}$ (kg\,m$^2$)",
        "izz_kg_m2": r"$I_{zz}$ (kg\,m$^2$)",
    },
    formats={"mass_kg": "{:.4g}", "ixx_kg_m2": "{:.4g}", "izz_kg_m2": "{:.4g}", "count": "{:d}"},
)


def _inch() -> float:
    return to_si(1.0, "inch", "m")


def _slug() -> float:
    return to_si(1.0, "slug", "kg")


def _slug_ft2() -> float:
    return to_si(1.0, "slug * foot ** 2", "kg * m ** 2")


def study_table(results: SpinResults) -> latex.Table:
    """The selection study's table: one column per uncertainty."""
    columns = study_columns(results)
    return latex.Table(
        headers={
            "budget_deg_per_week": "budget (deg/week)",
            **{c: f"$u={c.split('= ')[1]}$" for c in columns},
        },
        formats={"budget_deg_per_week": "{:.3f}", **{c: "{:.0f}" for c in columns}},
    )


def study_columns(results: SpinResults) -> list[str]:
    return [f"u = {u:g}" for u in results.study_uncertainties_1]


def frames(results: SpinResults) -> dict[str, pd.DataFrame]:
    """The stage's tables, by name (the CSV of each, and the LaTeX body of those printed)."""
    model = results.model
    precession = pd.DataFrame(
        {
            "spin_rev_per_hr": results.rates_rev_per_hr,
            "step_s": results.steps_s,
            "radius_in": model.cylinder_radius_m / _inch(),
            "mass_slug": model.total_mass_kg / _slug(),
            "ixx_1e9_slug_ft2": model.inertia_xx_kg_m2 / _slug_ft2() / 1e9,
            "izz_1e9_slug_ft2": model.inertia_zz_kg_m2 / _slug_ft2() / 1e9,
            "precession_published_deg": results.published_daily_deg,
            "precession_model_deg": results.model_daily_deg,
            "precession_other_surfaces_deg": results.other_daily_deg,
            "precession_gravity_only_deg": results.gravity_daily_deg,
            "precession_analytic_deg": results.analytic_daily_deg,
            "solar_torque_model_n_m": results.solar_torque_n_m,
            "solar_torque_other_surfaces_n_m": results.other_solar_torque_n_m,
            "gravity_torque_max_n_m": results.gravity_torque_max_n_m,
            "torque_implied_by_appendix_b_n_m": results.implied_torque_n_m,
            "solar_force_n": results.solar_force_n,
            "implied_lever_m": results.implied_torque_n_m / results.solar_force_n,
            "cm_offset_max_m": results.cm_offset_max_m,
            "weekly_selection_deg": results.weekly_deg,
            "meets_budget": results.weekly_deg <= results.budget_deg_per_week,
        }
    )
    study = pd.DataFrame(results.study_rates, columns=study_columns(results))
    study.insert(0, "budget_deg_per_week", list(results.study_budgets_deg_per_week))
    history = pd.DataFrame({"time_hr": results.history_time_s / 3600.0})
    for name, column in results.history.items():
        history[name] = column
    return {
        "precession": precession,
        "variants": pd.DataFrame(results.variants),
        "precession_search": pd.DataFrame([vars(f) for f in results.scaling]),
        "study": study,
        "history": history,
        "declination": pd.DataFrame(
            {
                "declination_deg": np.degrees(results.study_declination_rad),
                "solar_torque_n_m": results.declination_torque_n_m,
                "within_year": results.declination_within_year,
            }
        ),
    }


def tables(results: SpinResults) -> dict[str, latex.Table]:
    return {**TABLES, "study": study_table(results)}


def precession_figure(results: SpinResults, labels: Mapping[str, str]):
    """The thesis's Figure 3-1: 24-h precession against spin rate, published and modelled."""
    rates, chosen = results.rates_rev_per_hr, results.chosen
    fig, ax = figures.new()
    ax.semilogy(rates, results.published_daily_deg, "o-", label=labels["published"])
    ax.semilogy(rates, results.model_daily_deg, "s-", label=labels["model"])
    ax.semilogy(rates, results.other_daily_deg, "^--", label=labels["other"])
    ax.semilogy(rates, results.gravity_daily_deg, "v:", label=labels["gravity"])
    ax.axhline(
        results.budget_deg_per_week / results.adjustment_interval_days,
        color="k",
        lw=0.8,
        label=labels["budget"],
    )
    ax.axvline(rates[chosen], color="gray", ls=":", lw=0.8, label=labels["selected"])
    ax.set_xlabel("spin rate (rev/hr)")
    ax.set_ylabel("precession after 24 h (deg)")
    ax.legend(fontsize=8)
    return fig


def history_figure(results: SpinResults, labels: Mapping[str, str]):
    """The thesis's Figure 3-2: precession over the day at the chosen rate."""
    hours = results.history_time_s / 3600.0
    history = results.history
    fig, ax = figures.new(2, 1, sharex=True, figsize=(6.0, 5.5))
    ax[0].plot(hours, history["published_linear_deg"], label="Appendix B, linear in time")
    ax[0].set_ylabel("precession (deg)")
    ax[0].legend(fontsize=8)
    ax[0].set_title(labels["rate"])
    ax[1].plot(hours, history["model_deg"] * 1e6, label="model")
    ax[1].plot(hours, history["gravity_only_deg"] * 1e6, "--", label="model, gravity gradient only")
    ax[1].set_ylabel(r"precession ($10^{-6}$ deg)")
    ax[1].set_xlabel("time from 1980-06-21 00:00 UT (hr)")
    ax[1].legend(fontsize=8)
    return fig


def study_figure(results: SpinResults, labels: Mapping[str, str]):
    """The least acceptable rate against the weekly budget, one line per uncertainty."""
    fig, ax = figures.new()
    budgets = list(results.study_budgets_deg_per_week)
    for j, u in enumerate(results.study_uncertainties_1):
        ax.step(budgets, results.study_rates[:, j], where="post", label=f"u = {u:g}")
    ax.axvline(results.budget_deg_per_week, color="k", lw=0.8)
    ax.set_xlabel("weekly precession budget (deg)")
    ax.set_ylabel("least acceptable spin rate (rev/hr)")
    ax.legend(fontsize=8)
    return fig


def declination_figure(results: SpinResults, labels: Mapping[str, str]):
    """The spin-averaged solar torque at the chosen rate against the sun's declination."""
    fig, ax = figures.new(figsize=(6.0, 3.2))
    ax.plot(np.degrees(results.study_declination_rad), results.declination_torque_n_m * 1e3, "o-")
    epoch = float(np.mean(results.sun_declination_rad))
    ax.axvline(np.degrees(epoch), color="k", lw=0.8, label="21 June 1980")
    ax.set_xlabel("sun declination from the spin plane (deg)")
    ax.set_ylabel("mean solar torque (mN m)")
    ax.set_title(labels["rate"])
    ax.legend(fontsize=8)
    return fig


FIGURES = {
    "fig_3_1": precession_figure,
    "fig_3_2": history_figure,
    "fig_study": study_figure,
    "fig_declination": declination_figure,
}


def figure_labels(results: SpinResults) -> dict[str, str]:
    """The legends and titles that name a configured choice."""
    rate = f"{results.rates_rev_per_hr[results.chosen]:g} rev/hr"
    configured, other = "closed cylinders", "lateral surfaces only"
    if not results.closed_ends:
        configured, other = other, configured
    return {
        "rate": rate,
        "published": "Appendix B (published)",
        "model": f"model, {configured}",
        "other": f"model, {other}",
        "gravity": "model, gravity gradient only",
        "budget": "budget / 7 days",
        "selected": f"selected, {rate}",
    }


def selection_interface(results: SpinResults) -> dict:
    """``selection.json``: the chosen rate and its margins, for the downstream stages."""
    selection = results.selection
    return {
        "spin_rate_rev_per_hr": selection.spin_rate_rev_per_hr,
        "spin_rate_rad_s": float(results.spin_rad_s[results.chosen]),
        "source": results.precession_source,
        "weekly_precession_deg": selection.weekly_precession_deg,
        "budget_deg_per_week": selection.budget_deg_per_week,
        "margin_vs_budget_1": selection.margin_vs_budget_1,
        "margin_vs_requirement_1": selection.margin_vs_requirement_1,
        "extrapolation_rule": results.extrapolation_rule,
    }


def _inertia_ratio(results: SpinResults) -> float:
    model, chosen = results.model, results.chosen
    return float(model.inertia_zz_kg_m2[chosen] / model.inertia_xx_kg_m2[chosen])


def headline(results: SpinResults) -> dict:
    selection, chosen = results.selection, results.chosen
    return {
        "spin_rate_rev_per_hr": selection.spin_rate_rev_per_hr,
        "source": results.precession_source,
        "budget_deg_per_week": results.budget_deg_per_week,
        "weekly_precession_deg": selection.weekly_precession_deg,
        "margin_vs_budget_1": selection.margin_vs_budget_1,
        "margin_vs_requirement_1": selection.margin_vs_requirement_1,
        "model_daily_precession_at_choice_deg": float(results.model_daily_deg[chosen]),
        "model_solar_torque_at_choice_n_m": float(results.solar_torque_n_m[chosen]),
        "implied_torque_at_choice_n_m": float(results.implied_torque_n_m[chosen]),
        "model_selected_rate_rev_per_hr": results.model_rate_rev_per_hr,
        "inertia_ratio_zz_xx": _inertia_ratio(results),
        "tolerated_relative_uncertainty_1": results.tolerated_1,
    }


def _rate_or_none(rate: float):
    return rate if np.isfinite(rate) else "none"


def macros(results: SpinResults) -> dict:
    """The numbers the section quotes, by macro name (prefix ``Spin``)."""
    selection, chosen, model = results.selection, results.chosen, results.model
    published, modelled = results.published_daily_deg, results.model_daily_deg
    implied, force = results.implied_torque_n_m, results.solar_force_n
    exact = float(results.solar_torque_n_m[chosen])
    declination_deg = np.degrees(results.study_declination_rad)
    torque, within_year = results.declination_torque_n_m, results.declination_within_year
    facts = results.facts
    return {
        "Rate": selection.spin_rate_rev_per_hr,
        "RateRadS": float(results.spin_rad_s[chosen]),
        "Source": results.precession_source,
        "Budget": results.budget_deg_per_week,
        "BudgetSubtract": results.budget_subtract_deg_per_week,
        "SubtractRate": _rate_or_none(results.subtract_rate_rev_per_hr),
        "Weekly": selection.weekly_precession_deg,
        "MarginBudgetPct": 100 * selection.margin_vs_budget_1,
        "MarginRequirementPct": 100 * selection.margin_vs_requirement_1,
        "Tolerated": 100 * results.tolerated_1,
        "ModelDaily": float(modelled[chosen]),
        "ModelAnalytic": float(results.analytic_daily_deg[chosen]),
        "ModelTorque": exact,
        "ImpliedTorque": float(implied[chosen]),
        "TorqueRatio": float(implied[chosen] / exact),
        "RatioMin": float(np.nanmin(published / modelled)),
        "RatioMax": float(np.nanmax(published / modelled)),
        "LeverMin": float(np.nanmin(implied / force)),
        "LeverMax": float(np.nanmax(implied / force)),
        "SolarForce": float(force[chosen]),
        "GravityDaily": float(results.gravity_daily_deg[chosen]),
        "GravityTorqueMax": float(results.gravity_torque_max_n_m[chosen]),
        "CmOffset": facts["cm_offset"],
        "OtherDaily": float(results.other_daily_deg[chosen]),
        "OtherTorque": float(results.other_solar_torque_n_m[chosen]),
        "OtherWeekly": float(7 * results.other_daily_deg[chosen]),
        "PeakShadowTorque": results.aliasing.peak_shadow_torque_n_m,
        "WindowFractionPct": 100 * results.aliasing.window_fraction_1,
        "SampledMax": float(results.aliasing.sampled_norm_n_m.max()),
        "SampledMin": results.sampled_min_n_m,
        "PublishedDaily": float(published[chosen]),
        "ModelRate": _rate_or_none(results.model_rate_rev_per_hr),
        "InertiaRatio": _inertia_ratio(results),
        "Step": float(results.steps_s[chosen]),
        "SunDec": float(np.degrees(results.sun_declination_rad.mean())),
        "ChosenRadius": float(model.cylinder_radius_m[chosen]),
        "ChosenMass": float(model.total_mass_kg[chosen]),
        "DecPeak": float(declination_deg[np.argmax(torque)]),
        "DecLowTorque": float(torque[0]),
        "DecLow": float(declination_deg[0]),
        "DecYearMaxAt": float(declination_deg[within_year][np.argmax(torque[within_year])]),
        "Families": len(results.scaling),
        "BestFamilyRows": facts["best_family"]["rows"],
        "PrecessRows": len(results.appendix_b_keys),
        "LeverFit": facts["lever_fit"],
        "LeverFitRmsPct": facts["lever_fit_rms_pct"],
        "ShadowRows": facts["shadow_rows"],
        "RateMax": float(results.rates_rev_per_hr.max()),
        **input_macros(results),
    }


def input_macros(results: SpinResults) -> dict:
    """The configured inputs and the printed statements as the section quotes them."""
    facts = results.facts
    epoch = datetime.fromisoformat(facts["epoch"])
    return {
        "SegmentLength": facts["segment_length_m"],
        "JointPct": facts["joint_pct"],
        "AllowancePct": facts["allowance_pct"],
        "DurationHr": facts["duration_hr"],
        "StepsPerPeriod": facts["steps_per_period"],
        "RateCount": facts["rates_count"],
        "EpochTime": f"{epoch:%H:%M}",
        "EpochDay": f"{epoch.day}~{epoch:%B}",
        "EpochDate": f"{epoch.day}~{epoch:%B}~{epoch.year}",
        "IxxRate": facts["ixx_key"],
        "StepMismatchRates": latex.number_series(row["key"] for row in facts["step_mismatch"]),
        "PrintedBudget": latex.number_tex(facts["printed_budget"]),
        "PrintedMarginPct": latex.number_tex(facts["printed_margin_pct"]),
        "PrintedInertiaRatio": latex.number_tex(facts["printed_inertia_ratio"]),
        "DesiredInertiaRatio": f"{facts['desired_inertia_ratio']:g}",
    }


def note_key(published_id: str) -> str:
    """The notes file's key of a scored row: Appendix B's rows take their column's note."""
    column = published_id.rsplit("-", 1)[0]
    return column if column in APPENDIX_B_COLUMNS else published_id


def prediction_spec(prediction: tuple | None, reproduced: float) -> str:
    """The scorecard's spec of a prediction the study states as data (``studies.spin``)."""
    if prediction is None:
        return ""
    kind, *args = prediction
    if kind == "equals":
        value, how = args
        return equals_prediction(value, reproduced, how)
    return format_prediction(kind, *args)


def record(
    recorder: Recorder,
    results: SpinResults,
    notes: Mapping[str, str],
    entries: Mapping[str, Mapping[str, str]],
) -> None:
    """Hand the scored rows (with their notes) and the ledger entries the run found to
    ``recorder``."""
    scored_keys = {note_key(row["id"]) for row in results.scored}
    stale = sorted(set(notes) - scored_keys)
    if stale:
        raise ValueError(f"notes for ids that are not scored: {stale}")
    for row in results.scored:
        recorder.value(
            row["id"],
            row["reproduced"],
            note=notes.get(note_key(row["id"]), ""),
            ledger=row["ledger"],
            prediction=prediction_spec(row["prediction"], row["reproduced"]),
        )
    unknown = sorted(set(results.recorded_ledger) - set(entries))
    if unknown:
        raise ValueError(f"ledger entries without words: {unknown}")
    for key in results.recorded_ledger:
        recorder.finding(key, **entries[key])


# --- the spin-stability inertia of the structure as designed ------------------------------------


def stability_frame(results: StabilityResults) -> pd.DataFrame:
    frame = pd.DataFrame(results.parts)
    frame.loc[len(frame)] = {
        "part": "total",
        "count": int(frame["count"].sum()),
        "mass_kg": float(frame["mass_kg"].sum()),
        "ixx_kg_m2": results.total_ixx_kg_m2,
        "izz_kg_m2": results.total_izz_kg_m2,
    }
    return frame


def stability_interface(results: StabilityResults) -> dict:
    return {
        "izz_over_ixx": results.ratio_x,
        "izz_over_iyy": results.ratio_y,
        "sticks_and_joints_izz_over_ixx": results.sticks_ratio_x,
        "spin_rate_rev_per_hr": results.spin_rate_rev_per_hr,
    }


def stability_macros(results: StabilityResults, frame: pd.DataFrame) -> dict:
    """The numbers the section quotes (prefix ``SpinStability``)."""
    return {
        "RatioX": results.ratio_x,
        "RatioY": results.ratio_y,
        "SticksRatio": results.sticks_ratio_x,
        "MassTotal": float(frame["mass_kg"].iloc[-1]),
    }
