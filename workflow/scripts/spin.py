"""Stage `spin`: Appendix B's inputs, the first-principles precession, the spin-rate selection."""

from dataclasses import replace
from datetime import UTC, datetime

import numpy as np
import pandas as pd

from lss import imperfection
from lss import spin as sp
from lss import spin_precession as pm
from lss.sizing import basis_from_config
from lss.units import to_si
from pipeline import figures, unit_factors
from pipeline.io import INTERFACE_DIGITS, write_csv, write_json
from pipeline.latex import fmt, write_macros, write_table
from pipeline.scoring import (
    equals_prediction,
    format_prediction,
    printed_decimal,
    read_published,
    rounds_to_printed,
    write_ledger,
    write_reproduced,
)

# figures are recorded as they are made and written side by side at the end
figures.defer()

# factors that earlier jobs found: pint is imported only for a unit pair none has met
unit_factors.install()

sm = snakemake  # noqa: F821  (injected by Snakemake)
cfg = sm.params.cfg
sizing_cfg = sm.params.sizing
out = sm.output

INCH = to_si(1.0, "inch", "m")
SLUG = to_si(1.0, "slug", "kg")
SLUG_FT2 = to_si(1.0, "slug * foot ** 2", "kg * m ** 2")
DAY_S = to_si(1.0, "day", "s")

# --- published values (Appendix B ledger and Chapter 3) -----------------------------------------
published = read_published(sm.input.published).set_index("id")


def pub(key: str) -> float:
    return float(published.loc[key, "published"].replace(",", ""))


rates = np.array(cfg["spin_rates_rev_per_hr"], dtype=float)
spin = np.array([to_si(r, "revolution / hour", "radian / second") for r in rates])
rate_keys = [f"{r:g}" for r in rates]
appendix_b_rows = [k for k in rate_keys if f"b-precess-{k}" in published.index]

# --- Appendix B inputs: the identified sizing variant ------------------------------------------
joint = sizing_cfg["joint_mass_fraction_1"]
segment = cfg["appendix_b_segment_length_m"]
basis = replace(
    basis_from_config(sizing_cfg),
    error_coefficient=cfg["appendix_b_error_coefficient_1"],
    imperfection_law=cfg["appendix_b_imperfection_law"],
)
model = sp.rigid_model_inputs(spin, basis, segment, cfg["appendix_b_mass_ratio_mode"], joint)
steps = sp.integration_step_s(spin, cfg["steps_per_spin_period"])

# Which sizing variant reproduces Appendix B (radius and mass columns): the evidence table.
published_radius = np.array([pub(f"b-radius-{k}") for k in appendix_b_rows]) * INCH
published_mass = np.array([pub(f"b-mass-{k}") for k in appendix_b_rows]) * SLUG
in_b = np.array([k in appendix_b_rows for k in rate_keys])
variant_specs = [
    ("simply supported, Eq 2.4", sizing_cfg["error_coefficient_1"], "step", "single_update"),
    (
        "clamped A.15, delta/(1+delta)",
        cfg["appendix_b_error_coefficient_1"],
        "step",
        "single_update",
    ),
    ("clamped A.15, delta", cfg["appendix_b_error_coefficient_1"], "linear", "single_update"),
    ("clamped A.15, delta, m_r = 0", cfg["appendix_b_error_coefficient_1"], "linear", "none"),
    (
        "clamped A.15, delta, m_r converged",
        cfg["appendix_b_error_coefficient_1"],
        "linear",
        "fixed_point",
    ),
]
# exact clamped-end coefficients of the imperfection stage (Appendix A solved exactly), each
# already including its dependence on delta: c = k g(delta), so they enter with g = 1 (linear)
delta = sizing_cfg["imperfection_1"]
exact_step = imperfection.worst_step("clamped", delta).error
exact_sine = imperfection.max_error_coefficient("clamped", delta, shape="sine")
variant_specs += [
    ("clamped, exact worst step", exact_step / delta, "linear", "single_update"),
    ("clamped, exact sinusoid n = 1", exact_sine / delta, "linear", "single_update"),
]
variant_rows = []
for name, coefficient, form, mode in variant_specs:
    trial = replace(basis, error_coefficient=coefficient, imperfection_law=form)
    got = sp.rigid_model_inputs(spin[in_b], trial, segment, mode, joint)
    radius_err = sp.relative_residuals(got.cylinder_radius_m, published_radius)
    mass_err = sp.relative_residuals(got.total_mass_kg, published_mass)
    variant_rows.append(
        {
            "variant": name,
            "coefficient": coefficient,
            "radius_max_abs_rel_err": float(np.max(np.abs(radius_err))),
            "mass_max_abs_rel_err": float(np.max(np.abs(mass_err))),
            "radius_rel_err_1_rev_hr": float(radius_err[0]),
            "radius_rel_err_15_rev_hr": float(radius_err[-1]),
        }
    )
variants = pd.DataFrame(variant_rows)
mass_only_tube = sp.rigid_model_inputs(
    spin[in_b], basis, segment, cfg["appendix_b_mass_ratio_mode"], joint
)
# mass without the antenna elements (tube only, with joints) as a further check
mass_no_elements_err = float(
    np.max(np.abs(3 * (1 + joint) * mass_only_tube.tube_mass_kg / published_mass - 1.0))
)
mass_no_joints_err = float(np.max(np.abs(3 * mass_only_tube.stick_mass_kg / published_mass - 1.0)))

# --- first-principles precession ----------------------------------------------------------------
optics = pm.Optics(
    cfg["solar_momentum_flux_pa"],
    cfg["opacity_1"],
    cfg["specular_reflection_1"],
    cfg["diffuse_reflection_1"],
)
epoch = datetime.fromisoformat(cfg["epoch_utc"]).replace(tzinfo=UTC)
epoch_days = pm.days_since_j2000(epoch)
duration = cfg["duration_hr"] * 3600.0
sun_days = epoch_days + np.linspace(0.0, duration / DAY_S, 25)
sun_dirs, _ = pm.sun_direction_eci(sun_days)
sun_dec = np.arcsin(sun_dirs[:, 2])
margin = np.radians(cfg["declination_table_margin_deg"])
table_dec = np.array([sun_dec.min() - margin, sun_dec.max() + margin])
orbit = pm.Orbit(
    cfg["gravitational_constant_m3_per_kg_s2"] * cfg["earth_mass_kg"],
    cfg["orbit_period_s"],
    np.radians(cfg["initial_right_ascension_deg"]),
    cfg["astronomical_unit_m"],
)


def geometry(radius: float, closed: bool) -> pm.ThreeCylinders:
    return pm.ThreeCylinders(
        radius,
        0.5 * sizing_cfg["stick_length_m"],
        sizing_cfg["radius_m"],
        np.radians(cfg["first_cylinder_azimuth_deg"]),
        closed,
    )


def run_model(closed: bool):
    geoms = [geometry(r, closed) for r in model.cylinder_radius_m]
    table = pm.load_table(
        geoms, optics, table_dec, cfg["shadow_window_nodes"], cfg["shadow_circumference_nodes"]
    )
    cases = [
        pm.PrecessionCase(w, ixx, izz, m, g)
        for w, ixx, izz, m, g in zip(
            spin,
            model.inertia_xx_kg_m2,
            model.inertia_zz_kg_m2,
            model.total_mass_kg,
            geoms,
            strict=True,
        )
    ]
    history = pm.precession_history(
        cases,
        table,
        orbit,
        epoch_days,
        duration,
        cfg["history_samples"],
        cfg["integration_method"],
        float(steps.min()),
        cfg["integration_rtol_1"],
        cfg["integration_max_evaluations"],
    )
    return table, history


table, history = run_model(cfg["closed_ends"])
other_table, other_history = run_model(not cfg["closed_ends"])
# gravity gradient alone: the same run with the solar torque removed (force kept: it moves the
# centre of mass out of the equatorial plane, which is what gives gravity gradient a lever)
gg_table = pm.LoadTable(table.declination_rad, table.force_n, 0.0 * table.torque_n_m)
gg_history = pm.precession_history(
    [
        pm.PrecessionCase(w, ixx, izz, m, geometry(r, cfg["closed_ends"]))
        for w, ixx, izz, m, r in zip(
            spin,
            model.inertia_xx_kg_m2,
            model.inertia_zz_kg_m2,
            model.total_mass_kg,
            model.cylinder_radius_m,
            strict=True,
        )
    ],
    gg_table,
    orbit,
    epoch_days,
    duration,
    cfg["history_samples"],
    cfg["integration_method"],
    float(steps.min()),
    cfg["integration_rtol_1"],
    cfg["integration_max_evaluations"],
)
model_daily = history.precession_deg[-1] * DAY_S / duration  # per 24 h if the run is not a day
angular_momentum = model.inertia_zz_kg_m2 * spin
solar_torque_avg = np.linalg.norm(table.torque_n_m[:, 0, :], axis=-1)
analytic_daily = pm.precession_from_constant_torque_deg(solar_torque_avg, angular_momentum, DAY_S)

# the fixed 40-steps-per-revolution sampling of the torque at the chosen rate (aliasing study)
published_daily = np.array(
    [pub(f"b-precess-{k}") if k in appendix_b_rows else np.nan for k in rate_keys]
)
implied = sp.implied_torque_n_m(published_daily, angular_momentum, DAY_S)
solar_force = np.linalg.norm(table.force_n[:, 0, :], axis=-1)

# --- which procedure could Appendix B's precession column follow? -------------------------------
# One-parameter families, each the column at coefficient 1 (small-angle: angle = torque x day / H):
# the first-principles model scaled; the solar force times a constant lever (a torque that grows
# with the projected area, as D); a shadow-like torque (D^2); gravity gradient on the inertia
# difference at a constant tilt; the solar force times the centre-of-mass excursion it drives
# (F / (M n^2)). For each, the best coefficient and the most rows any coefficient brings to the
# printed digits.
mean_motion = 2.0 * np.pi / cfg["orbit_period_s"]
to_deg_per_day = np.degrees(DAY_S / angular_momentum)
diameter = 2.0 * model.cylinder_radius_m
families = {
    "first-principles model, scaled": model_daily,
    "solar force x constant lever": solar_force * to_deg_per_day,
    "shadow-like, D^2": diameter**2 * to_deg_per_day,
    "gravity gradient, (I_zz - I_xx) n^2 at a constant tilt": (
        (model.inertia_zz_kg_m2 - model.inertia_xx_kg_m2) * mean_motion**2 * to_deg_per_day
    ),
    "solar force x centre-of-mass excursion F/(M n^2)": (
        solar_force**2 / (model.total_mass_kg * mean_motion**2) * to_deg_per_day
    ),
}
precess_half_unit = np.array(
    [
        0.5
        * 10.0 ** printed_decimal(published.loc[f"b-precess-{k}", "published"]).as_tuple().exponent
        for k in appendix_b_rows
    ]
)
scaling = sp.scaling_search(
    {name: basis[in_b] for name, basis in families.items()},
    published_daily[in_b],
    precess_half_unit,
)
scaling_frame = pd.DataFrame([vars(f) for f in scaling])
best_family = max(scaling, key=lambda f: (f.rows_within_rounding, -f.rms_rel_err))
lever_fit = next(f for f in scaling if f.family == "solar force x constant lever")
gap_factor = published_daily / model_daily
# each row against the line of the median lever (robust to the outlying rows): the scatter
lever_per_row = published_daily[in_b] / families["solar force x constant lever"][in_b]
median_lever = float(np.median(lever_per_row))
lever_scatter = lever_per_row / median_lever - 1.0

# --- selection ------------------------------------------------------------------------------------
budget = sp.precession_budget_deg(
    cfg["pointing_requirement_deg"], cfg["other_sources_allowance_1"], cfg["budget_rule"]
)
daily = published_daily if cfg["precession_source"] == "published" else model_daily
weekly = sp.weekly_precession_deg(
    daily, cfg["attitude_adjustment_interval_days"], cfg["extrapolation_rule"]
)
selection = sp.select_spin_rate(rates, weekly, budget, cfg["pointing_requirement_deg"])
chosen = selection.index
weekly_published = sp.weekly_precession_deg(
    published_daily, cfg["attitude_adjustment_interval_days"], cfg["extrapolation_rule"]
)
weekly_model = sp.weekly_precession_deg(
    model_daily, cfg["attitude_adjustment_interval_days"], cfg["extrapolation_rule"]
)
try:
    model_selection = sp.select_spin_rate(
        rates, weekly_model, budget, cfg["pointing_requirement_deg"]
    )
    model_rate = model_selection.spin_rate_rev_per_hr
except sp.SolverError:
    model_rate = float("nan")
budget_subtract = sp.precession_budget_deg(
    cfg["pointing_requirement_deg"], cfg["other_sources_allowance_1"], "subtract"
)
try:
    subtract_rate = sp.select_spin_rate(
        rates, weekly, budget_subtract, cfg["pointing_requirement_deg"]
    ).spin_rate_rev_per_hr
except sp.SolverError:
    subtract_rate = float("nan")

study = sp.selection_map(
    rates, weekly, cfg["study_budgets_deg_per_week"], cfg["study_uncertainties_1"]
)
study_frame = pd.DataFrame(
    study,
    columns=[f"u = {u:g}" for u in cfg["study_uncertainties_1"]],
)
study_frame.insert(0, "budget_deg_per_week", cfg["study_budgets_deg_per_week"])
# the relative uncertainty the chosen rate tolerates before the choice moves up
tolerated = budget / weekly[chosen] - 1.0

chosen_geometry = geometry(model.cylinder_radius_m[chosen], cfg["closed_ends"])
phases = (
    2.0
    * np.pi
    * np.arange(cfg["aliasing_phases"])
    / cfg["aliasing_phases"]
    / cfg["steps_per_spin_period"]
)
sampled = pm.sampled_average_torque(
    chosen_geometry,
    optics,
    float(table_dec.mean()),
    cfg["steps_per_spin_period"],
    phases,
    cfg["shadow_circumference_nodes"],
)
sampled_norm = np.linalg.norm(sampled, axis=-1)
exact_chosen = float(solar_torque_avg[chosen])
instant_peak = pm.body_force_torque(
    chosen_geometry,
    optics,
    float(table_dec.mean()),
    pm.shadow_windows(chosen_geometry)[0].centre_rad,
    cfg["shadow_circumference_nodes"],
)[1]
window_fraction = sum(2 * w.half_width_rad for w in pm.shadow_windows(chosen_geometry)) / (
    2 * np.pi
)

# worst day of the year: the shadow torque against the sun's declination at the chosen rate
study_dec = np.radians(np.array(cfg["study_declinations_deg"], dtype=float))
dec_torque = np.array(
    [
        np.linalg.norm(
            pm.spin_averaged_load(
                chosen_geometry,
                optics,
                d,
                cfg["shadow_window_nodes"],
                cfg["shadow_circumference_nodes"],
            )[1]
        )
        for d in study_dec
    ]
)
epoch_dec = float(np.mean(sun_dec))
in_year = study_dec <= np.max(np.abs(sun_dec)) + 1e-9
dec_frame = pd.DataFrame(
    {
        "declination_deg": np.degrees(study_dec),
        "solar_torque_n_m": dec_torque,
        "within_year": in_year,
    }
)
write_csv(dec_frame, out.declination)
fig, ax = figures.new(figsize=(6.0, 3.2))
ax.plot(np.degrees(study_dec), dec_torque * 1e3, "o-")
ax.axvline(np.degrees(epoch_dec), color="k", lw=0.8, label="21 June 1980")
ax.set_xlabel("sun declination from the spin plane (deg)")
ax.set_ylabel("mean solar torque (mN m)")
ax.set_title(f"{rates[chosen]:g} rev/hr")
ax.legend(fontsize=8)
figures.save(fig, out.fig_declination)

# --- tables ---------------------------------------------------------------------------------------
frame = pd.DataFrame(
    {
        "spin_rev_per_hr": rates,
        "step_s": steps,
        "radius_in": model.cylinder_radius_m / INCH,
        "mass_slug": model.total_mass_kg / SLUG,
        "ixx_1e9_slug_ft2": model.inertia_xx_kg_m2 / SLUG_FT2 / 1e9,
        "izz_1e9_slug_ft2": model.inertia_zz_kg_m2 / SLUG_FT2 / 1e9,
        "precession_published_deg": published_daily,
        "precession_model_deg": model_daily,
        "precession_other_surfaces_deg": other_history.precession_deg[-1] * DAY_S / duration,
        "precession_gravity_only_deg": gg_history.precession_deg[-1] * DAY_S / duration,
        "precession_analytic_deg": analytic_daily,
        "solar_torque_model_n_m": solar_torque_avg,
        "solar_torque_other_surfaces_n_m": np.linalg.norm(other_table.torque_n_m[:, 0, :], axis=-1),
        "gravity_torque_max_n_m": gg_history.gravity_torque_n_m.max(axis=0),
        "torque_implied_by_appendix_b_n_m": implied,
        "solar_force_n": solar_force,
        "implied_lever_m": implied / solar_force,
        "cm_offset_max_m": np.abs(history.cm_offset_m).max(axis=0),
        "weekly_selection_deg": weekly,
        "meets_budget": weekly <= budget,
    }
)
write_csv(frame, out.precession)
write_table(
    frame,
    out.appendix_b_tex,
    columns=[
        "spin_rev_per_hr",
        "step_s",
        "radius_in",
        "mass_slug",
        "ixx_1e9_slug_ft2",
        "izz_1e9_slug_ft2",
        "precession_published_deg",
        "precession_model_deg",
    ],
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
    caption=(
        "Appendix B re-derived: inputs from the clamped-segment tube sizing identified here, and "
        "the 24-hour precession, as published and from this stage's first-principles model."
    ),
    label="tab:spin-appendix-b",
)
write_csv(variants, out.variants)
write_csv(scaling_frame, out.precession_search)
write_table(
    variants,
    out.variants_tex,
    columns=["variant", "radius_max_abs_rel_err", "mass_max_abs_rel_err"],
    headers={
        "variant": "sizing variant",
        "radius_max_abs_rel_err": "max $|$rel.\\ error$|$, radius",
        "mass_max_abs_rel_err": "max $|$rel.\\ error$|$, mass",
    },
    formats={"radius_max_abs_rel_err": "{:.2e}", "mass_max_abs_rel_err": "{:.2e}"},
    caption="Which stick sizing reproduces Appendix B's radius and mass columns (15 spin rates).",
    label="tab:spin-variants",
)
write_csv(study_frame, out.study)
write_table(
    study_frame,
    out.study_tex,
    headers={
        "budget_deg_per_week": "budget (deg/week)",
        **{c: f"$u={c.split('= ')[1]}$" for c in study_frame.columns[1:]},
    },
    formats={"budget_deg_per_week": "{:.3f}", **{c: "{:.0f}" for c in study_frame.columns[1:]}},
    caption=(
        "Least spin rate (rev/hr) that meets a weekly budget when the precession may be larger "
        "by the relative uncertainty $u$ (precession source as configured; -- : none up to "
        f"{rates.max():g} rev/hr)."
    ),
    label="tab:spin-study",
)
hist = pd.DataFrame({"time_hr": history.time_s / 3600.0})
hist["model_deg"] = history.precession_deg[:, chosen]
hist["model_other_surfaces_deg"] = other_history.precession_deg[:, chosen]
hist["gravity_only_deg"] = gg_history.precession_deg[:, chosen]
hist["cm_offset_m"] = history.cm_offset_m[:, chosen]
hist["published_linear_deg"] = published_daily[chosen] * history.time_s / DAY_S
write_csv(hist, out.history)

# --- figures --------------------------------------------------------------------------------------
fig, ax = figures.new()
ax.semilogy(rates, published_daily, "o-", label="Appendix B (published)")
ax.semilogy(
    rates,
    model_daily,
    "s-",
    label="model, " + ("closed cylinders" if cfg["closed_ends"] else "lateral surfaces only"),
)
ax.semilogy(
    rates,
    frame["precession_other_surfaces_deg"],
    "^--",
    label="model, " + ("lateral surfaces only" if cfg["closed_ends"] else "closed cylinders"),
)
ax.semilogy(rates, frame["precession_gravity_only_deg"], "v:", label="model, gravity gradient only")
ax.axhline(
    budget / cfg["attitude_adjustment_interval_days"], color="k", lw=0.8, label="budget / 7 days"
)
ax.axvline(rates[chosen], color="gray", ls=":", lw=0.8, label=f"selected, {rates[chosen]:g} rev/hr")
ax.set_xlabel("spin rate (rev/hr)")
ax.set_ylabel("precession after 24 h (deg)")
ax.legend(fontsize=8)
figures.save(fig, out.fig_3_1)

fig, ax = figures.new(2, 1, sharex=True, figsize=(6.0, 5.5))
ax[0].plot(hist["time_hr"], hist["published_linear_deg"], label="Appendix B, linear in time")
ax[0].set_ylabel("precession (deg)")
ax[0].legend(fontsize=8)
ax[0].set_title(f"{rates[chosen]:g} rev/hr")
ax[1].plot(hist["time_hr"], hist["model_deg"] * 1e6, label="model")
ax[1].plot(
    hist["time_hr"], hist["gravity_only_deg"] * 1e6, "--", label="model, gravity gradient only"
)
ax[1].set_ylabel(r"precession ($10^{-6}$ deg)")
ax[1].set_xlabel("time from 1980-06-21 00:00 UT (hr)")
ax[1].legend(fontsize=8)
figures.save(fig, out.fig_3_2)

fig, ax = figures.new()
for j, u in enumerate(cfg["study_uncertainties_1"]):
    ax.step(cfg["study_budgets_deg_per_week"], study[:, j], where="post", label=f"u = {u:g}")
ax.axvline(budget, color="k", lw=0.8)
ax.set_xlabel("weekly precession budget (deg)")
ax.set_ylabel("least acceptable spin rate (rev/hr)")
ax.legend(fontsize=8)
figures.save(fig, out.fig_study)

# --- selection, scorecard, ledger, macros --------------------------------------------------------
write_json(
    {
        "spin_rate_rev_per_hr": selection.spin_rate_rev_per_hr,
        "spin_rate_rad_s": float(spin[chosen]),
        "source": cfg["precession_source"],
        "weekly_precession_deg": selection.weekly_precession_deg,
        "budget_deg_per_week": selection.budget_deg_per_week,
        "margin_vs_budget_1": selection.margin_vs_budget_1,
        "margin_vs_requirement_1": selection.margin_vs_requirement_1,
        "extrapolation_rule": cfg["extrapolation_rule"],
    },
    out.selection,
    digits=INTERFACE_DIGITS,
)

LEDGER_MODEL = "spin-precession-model"
# Steps: which whole-second rounding of the spin period / 40 gives the printed column.
step_exact = 2.0 * np.pi / spin / cfg["steps_per_spin_period"]
printed_steps = np.array([pub(f"b-dt-{k}") for k in appendix_b_rows])
step_search = sp.step_rounding_search(spin[in_b], cfg["steps_per_spin_period"], printed_steps)
# I_xx: each printed row against the table's own rule I_xx = (I_xx / I_zz of the rigid model)
# x printed I_zz; where a row breaks it, is the printed value that rule with two digits swapped?
ixx_ratio = model.inertia_xx_kg_m2 / model.inertia_zz_kg_m2
ixx_rule = {k: float(ixx_ratio[rate_keys.index(k)]) * pub(f"b-izz-{k}") for k in appendix_b_rows}
ixx_broken = [
    k
    for k in appendix_b_rows
    if not rounds_to_printed(ixx_rule[k], published.loc[f"b-ixx-{k}", "published"])
]
ixx_transposed = {}
for k in ixx_broken:
    text = published.loc[f"b-ixx-{k}", "published"]
    for swapped in sp.adjacent_digit_swaps(text):
        exponent = printed_decimal(text).as_tuple().exponent
        if rounds_to_printed(ixx_rule[k], f"{swapped:.{-exponent}f}"):
            ixx_transposed[k] = swapped
LEDGER_STEP = "spin-appendix-b-step"
LEDGER_IXX = "spin-appendix-b-ixx-11"
# what the model entry predicts: the printed column lies above the model by the factors its
# finding states (the least to the most over Appendix B's rows)
model_gap = format_prediction(
    "ratio_between",
    float(np.min(gap_factor[in_b])) * (1 - 1e-6),
    float(np.max(gap_factor[in_b])) * (1 + 1e-6),
)
reproduced = []
for i, k in enumerate(rate_keys):
    if k not in appendix_b_rows:
        continue
    # explained only where the printed step is the other whole-second rounding of period / 40
    step_ledger = (
        LEDGER_STEP
        if float(pub(f"b-dt-{k}")) != steps[i] and abs(pub(f"b-dt-{k}") - step_exact[i]) < 1.0
        else ""
    )
    reproduced += [
        {
            "id": f"b-dt-{k}",
            "reproduced": steps[i],
            "ledger": step_ledger,
            # what it predicts: the printed step is period / 40 rounded up, one whole second
            # from the floor reproduced here
            "prediction": equals_prediction(float(np.ceil(step_exact[i])), steps[i])
            if step_ledger
            else "",
            "note": "floor(spin period / 40)",
        },
        {
            "id": f"b-radius-{k}",
            "reproduced": model.cylinder_radius_m[i] / INCH,
            "note": "clamped A.15 coefficient, delta, one m_r update",
        },
        {
            "id": f"b-mass-{k}",
            "reproduced": model.total_mass_kg[i] / SLUG,
            "note": "3 x 1.15 x (tube + elements)",
        },
        {
            "id": f"b-ixx-{k}",
            "reproduced": model.inertia_xx_kg_m2[i] / SLUG_FT2 / 1e9,
            "ledger": LEDGER_IXX if k in ixx_transposed else "",
            # what it predicts: the table's own rule, printed with two digits swapped, and the
            # model's value close to that rule
            "prediction": equals_prediction(
                ixx_rule[k], model.inertia_xx_kg_m2[i] / SLUG_FT2 / 1e9, "transposed"
            )
            if k in ixx_transposed
            else "",
            "note": "M (s^2/3 + R^2/2) = M s^2",
        },
        {
            "id": f"b-izz-{k}",
            "reproduced": model.inertia_zz_kg_m2[i] / SLUG_FT2 / 1e9,
            "note": "M R^2",
        },
        {
            "id": f"b-precess-{k}",
            "reproduced": model_daily[i],
            "ledger": LEDGER_MODEL
            if gap_factor[i] >= cfg["precession_model_gap_factor_min_1"]
            else "",
            "prediction": model_gap
            if gap_factor[i] >= cfg["precession_model_gap_factor_min_1"]
            else "",
            "note": "first-principles model, closed cylinders"
            if cfg["closed_ends"]
            else "model, lateral surfaces",
        },
    ]
reproduced += [
    {"id": "budget-deg-week", "reproduced": budget, "note": f"budget rule {cfg['budget_rule']}"},
    {
        "id": "selected-rate",
        "reproduced": selection.spin_rate_rev_per_hr,
        "note": f"precession source {cfg['precession_source']}",
    },
    {
        "id": "weekly-precession",
        "reproduced": selection.weekly_precession_deg,
        "note": f"{cfg['extrapolation_rule']} extrapolation of the {cfg['precession_source']} 24-h precession",
    },
    {
        "id": "margin-pct",
        "reproduced": 100.0 * selection.margin_vs_requirement_1,
        "note": "requirement / weekly precession - 1 (against 1 deg, not the 0.83 budget)",
    },
    {
        "id": "inertia-ratio",
        "reproduced": float(model.inertia_zz_kg_m2[chosen] / model.inertia_xx_kg_m2[chosen]),
        "note": "three-stick rigid model at the chosen rate",
    },
]
write_reproduced(reproduced, out.reproduced)

step_mismatch = [
    k
    for i, k in enumerate(rate_keys)
    if k in appendix_b_rows and float(pub(f"b-dt-{k}")) != steps[i]
]
step_rules_text = "; ".join(
    f"{rule}: {', '.join(appendix_b_rows[i] for i in rows) or 'none'}"
    for rule, rows in step_search.items()
)
ixx_rows_text = ", ".join(
    f"{k} rev/hr: rule {fmt(ixx_rule[k], 4)}, printed {published.loc[f'b-ixx-{k}', 'published']}"
    + (f" (with two digits swapped: {ixx_transposed[k]:g})" if k in ixx_transposed else "")
    for k in ixx_broken
)
scaling_text = "; ".join(
    f"{f.family}: least-squares rms {fmt(100 * f.rms_rel_err, 2)} % (max {fmt(100 * f.max_abs_rel_err, 2)} %), "
    f"at most {f.rows_within_rounding} of {len(appendix_b_rows)} rows to the printed digits"
    for f in scaling
)
ledger = [
    {
        "id": LEDGER_MODEL,
        "topic": "Appendix B precession against a first-principles model",
        "source_says": "24-hour precession from 0.806 deg (1 rev/hr) to 0.102 deg (15 rev/hr), from an unpublished FORTRAN program; solar pressure moves the centre of mass out of the equatorial plane and gravity gradient then increases precession (sec. 3.2)",
        "finding": (
            "Confirmed: first-principles torques are far smaller. Three identical unshaded cylinders carry equal forces whose moments cancel about the centre, so only shadows (a fraction of a degree of spin phase, six times a revolution) and gravity gradient remain; mirror-image shadow events cancel all but a small reflected-light torque. "
            "The printed column's own consistency says what kind of torque the unpublished program applied: one proportional to the solar force (as D) with a nearly constant lever, not a shadow torque (as D^2) nor gravity gradient; "
            f"but no member of any family tried reproduces the printed digits on more than {best_family.rows_within_rounding} of the {len(appendix_b_rows)} rows "
            f"(best: {best_family.family}), so the procedure cannot be recovered from what Appendix B prints. The rows stay explained; the design uses the first-principles model only as this comparison, and the published column for the selection."
        ),
        "evidence": (
            f"At {rates[chosen]:g} rev/hr the model's spin-averaged solar torque is {fmt(exact_chosen, 3)} N m and its 24-h "
            f"precession {fmt(model_daily[chosen], 3)} deg (analytic constant-torque check {fmt(analytic_daily[chosen], 3)} deg); "
            f"Appendix B's {fmt(published_daily[chosen], 3)} deg needs {fmt(implied[chosen], 3)} N m, "
            f"{fmt(implied[chosen] / exact_chosen, 3)} times more. Over 1-15 rev/hr the ratio of published to modelled precession is "
            f"{fmt(np.nanmin(published_daily / model_daily), 3)}-{fmt(np.nanmax(published_daily / model_daily), 3)}. "
            f"Gravity gradient alone (centre of mass driven up to {fmt(np.abs(history.cm_offset_m[:, chosen]).max(), 3)} m out of plane) gives "
            f"{fmt(frame['precession_gravity_only_deg'][chosen], 3)} deg. Lateral surfaces without the end discs (the absorbed light off-axis) "
            f"would give {fmt(frame['precession_other_surfaces_deg'][chosen], 3)} deg, also not Appendix B's trend. "
            f"Appendix B's torque equals the solar force ({fmt(solar_force[chosen], 3)} N at the chosen rate) times a lever of "
            f"{fmt(np.nanmin(implied / solar_force), 3)}-{fmt(np.nanmax(implied / solar_force), 3)} m at every rate: it grows with the "
            f"projected area (as D), whereas a shadow torque grows as D^2 (shadow width times window length). "
            f"Sampling the torque 40 times a revolution (a fixed step of the spin period / 40) gives, over {cfg['aliasing_phases']} start phases, "
            f"{fmt(sampled_norm.min(), 2)}-{fmt(sampled_norm.max(), 3)} N m instead of {fmt(exact_chosen, 3)} N m: aliasing distorts but cannot reach Appendix B. "
            f"With the model's precession the least acceptable rate would be {fmt(model_rate, 3)} rev/hr. "
            f"Search over one-parameter families fitted to the printed column (half a unit of the last digit {fmt(float(precess_half_unit.max()), 2)} deg): {scaling_text}. "
            f"The constant lever fits best at {fmt(lever_fit.coefficient, 3)} m; its best count is reached at {fmt(lever_fit.coefficient_for_most_rows, 4)} m. "
            f"Each printed value against the line of the median lever ({fmt(median_lever, 4)} m): "
            + ", ".join(
                f"{k} rev/hr {100 * r:+.2f} %"
                for k, r in zip(appendix_b_rows, lever_scatter, strict=True)
            )
            + ": a scatter of several per cent on some rows between rows within a fraction of a "
            "per cent, which no smooth function of the printed inputs (radius, mass and inertias "
            "all vary smoothly with the spin rate) can follow."
        ),
    },
    {
        "id": LEDGER_STEP,
        "topic": "Appendix B integration step",
        "source_says": "step = spin period / 40 (approximately), printed in whole seconds",
        "finding": "The printed steps are the spin period / 40 cut to whole seconds except where listed, which is rounded up; no single whole-second rounding gives the whole column (search below), so the table mixes two rounding rules.",
        "evidence": (
            f"Rows each rounding rule of period / 40 misses (rev/hr): {step_rules_text}. "
            f"floor(period / 40) differs from the printed step at {', '.join(step_mismatch) or 'no'} rev/hr; "
            + "; ".join(
                f"{k} rev/hr: period/40 = {fmt(2 * np.pi / spin[rate_keys.index(k)] / cfg['steps_per_spin_period'], 4)} s, printed {published.loc[f'b-dt-{k}', 'published']} s"
                for k in step_mismatch
            )
        ),
    },
    {
        "id": LEDGER_IXX,
        "topic": "Appendix B I_xx at 11 rev/hr",
        "source_says": "I_xx = 4.169e9 slug ft^2 at 11 rev/hr",
        "finding": "A digit transposition in the printed value: every other row follows I_xx = 3 I_zz / 4 (= M s^2) to the printed digits, and where a row breaks that rule the rule gives the printed value with two neighbouring digits swapped; no computation from the printed inputs gives the printed digits.",
        "evidence": (
            f"Rows whose printed I_xx is not (I_xx / I_zz = {fmt(float(ixx_ratio[0]), 4)}) x printed I_zz: {ixx_rows_text or 'none'}. "
            f"Derived from the sizing at 11 rev/hr: {fmt(model.inertia_xx_kg_m2[rate_keys.index('11')] / SLUG_FT2 / 1e9, 4)}e9 slug ft^2; "
            f"printed I_zz / I_xx there = {fmt(pub('b-izz-11') / pub('b-ixx-11'), 4)} against {fmt(1.0 / float(ixx_ratio[0]), 4)} on every row of the derivation"
        )
        if "11" in appendix_b_rows
        else "11 rev/hr not in the configured rates",
    },
    {
        "id": "spin-appendix-b-sizing",
        "topic": "Which stick sizing Appendix B used",
        "source_says": "segments sized as clamped at both ends (sec. 3.2); mass = 3 (1.15) m_s; I_xx = I_yy = 3 m_s s^2; I_zz = 4 m_s s^2 (App. B, OCR)",
        "finding": "Appendix B is reproduced by a round tube with 2L = 250 m, the clamped-step coefficient of Eq A.15 (152/125 x 1/24) multiplied by delta rather than delta/(1+delta), m_r from one update, and a mass that includes the antenna elements and the 15 % joints; I_xx = M s^2 and I_zz = M R^2 with M the total mass (so the garbled legend reads 3(1.15) m_s s^2 and 4(1.15) m_s s^2).",
        "evidence": "; ".join(
            f"{r['variant']}: max |rel. error| radius {fmt(r['radius_max_abs_rel_err'], 2)}, mass {fmt(r['mass_max_abs_rel_err'], 2)}"
            for r in variant_rows
        )
        + f"; tube without elements {fmt(mass_no_elements_err, 2)}, without joints {fmt(mass_no_joints_err, 2)} (mass)",
    },
    {
        "id": "spin-budget-margin",
        "topic": "Budget and the 22 % margin",
        "source_says": (
            f"precession must be less than {published.loc['budget-deg-week', 'published']} deg per week "
            f"(1 deg, 20 % allowed for other sources); {published.loc['weekly-precession', 'published']} deg "
            f"meets it with a {published.loc['margin-pct', 'published']} % margin"
        ),
        "finding": (
            "The printed budget is 1/1.2 (the other sources add 20 % to this share), not 1 x 0.8; the printed "
            "margin is measured against the 1-degree requirement (1/weekly - 1); against the budget itself the "
            "margin is a few per cent, and the 0.80 reading of the same sentence moves the choice up (evidence)."
        ),
        "evidence": (
            f"budget ({cfg['budget_rule']}) = {fmt(budget, 4)} deg/week; weekly at the chosen rate {fmt(selection.weekly_precession_deg, 4)} deg; "
            f"margin against the requirement {fmt(100 * selection.margin_vs_requirement_1, 3)} %, against the budget {fmt(100 * selection.margin_vs_budget_1, 3)} %; "
            f"with budget 1 x (1 - 0.2) = {fmt(budget_subtract, 3)} the least rate is {fmt(subtract_rate, 3)} rev/hr"
        ),
    },
]
nonmono = [
    rate_keys[i + 1] for i in range(len(rates) - 1) if published_daily[i + 1] > published_daily[i]
]
if nonmono:
    ledger.append(
        {
            "id": "spin-appendix-b-nonmonotone",
            "topic": "Appendix B precession is not monotone in spin rate",
            "source_says": "precession falls with spin rate (Figure 3-1)",
            "finding": "The published column rises where a smooth fall is expected, a sign of numerical noise in the unpublished program (for example the aliasing of brief shadows by a fixed step).",
            "evidence": f"published 24-h precession rises at {', '.join(nonmono)} rev/hr: "
            + "; ".join(
                f"{rate_keys[rate_keys.index(k) - 1]} -> {k}: {published_daily[rate_keys.index(k) - 1]:g} -> {published_daily[rate_keys.index(k)]:g} deg"
                for k in nonmono
            ),
        }
    )
write_ledger(ledger, out.ledger)

headline = {
    "spin_rate_rev_per_hr": selection.spin_rate_rev_per_hr,
    "source": cfg["precession_source"],
    "budget_deg_per_week": budget,
    "weekly_precession_deg": selection.weekly_precession_deg,
    "margin_vs_budget_1": selection.margin_vs_budget_1,
    "margin_vs_requirement_1": selection.margin_vs_requirement_1,
    "model_daily_precession_at_choice_deg": float(model_daily[chosen]),
    "model_solar_torque_at_choice_n_m": exact_chosen,
    "implied_torque_at_choice_n_m": float(implied[chosen]),
    "model_selected_rate_rev_per_hr": model_rate,
    "inertia_ratio_zz_xx": float(model.inertia_zz_kg_m2[chosen] / model.inertia_xx_kg_m2[chosen]),
    "tolerated_relative_uncertainty_1": float(tolerated),
}
write_json(headline, out.headline)

macros = {
    "Rate": selection.spin_rate_rev_per_hr,
    "RateRadS": float(spin[chosen]),
    "Source": cfg["precession_source"],
    "Budget": budget,
    "BudgetSubtract": budget_subtract,
    "SubtractRate": subtract_rate if np.isfinite(subtract_rate) else "none",
    "Weekly": selection.weekly_precession_deg,
    "MarginBudgetPct": 100 * selection.margin_vs_budget_1,
    "MarginRequirementPct": 100 * selection.margin_vs_requirement_1,
    "Tolerated": 100 * tolerated,
    "ModelDaily": float(model_daily[chosen]),
    "ModelAnalytic": float(analytic_daily[chosen]),
    "ModelTorque": exact_chosen,
    "ImpliedTorque": float(implied[chosen]),
    "TorqueRatio": float(implied[chosen] / exact_chosen),
    "RatioMin": float(np.nanmin(published_daily / model_daily)),
    "RatioMax": float(np.nanmax(published_daily / model_daily)),
    "LeverMin": float(np.nanmin(implied / solar_force)),
    "LeverMax": float(np.nanmax(implied / solar_force)),
    "SolarForce": float(solar_force[chosen]),
    "GravityDaily": float(frame["precession_gravity_only_deg"][chosen]),
    "GravityTorqueMax": float(frame["gravity_torque_max_n_m"][chosen]),
    "CmOffset": float(np.abs(history.cm_offset_m[:, chosen]).max()),
    "OtherDaily": float(frame["precession_other_surfaces_deg"][chosen]),
    "OtherTorque": float(frame["solar_torque_other_surfaces_n_m"][chosen]),
    "OtherWeekly": float(7 * frame["precession_other_surfaces_deg"][chosen]),
    "PeakShadowTorque": float(np.linalg.norm(instant_peak)),
    "WindowFractionPct": 100 * window_fraction,
    "SampledMax": float(sampled_norm.max()),
    # below a millionth of the exact mean the sampled torque is zero but for rounding
    "SampledMin": float(sampled_norm.min()) if sampled_norm.min() > 1e-6 * exact_chosen else 0.0,
    "PublishedDaily": float(published_daily[chosen]),
    "ModelRate": model_rate if np.isfinite(model_rate) else "none",
    "InertiaRatio": float(model.inertia_zz_kg_m2[chosen] / model.inertia_xx_kg_m2[chosen]),
    "Step": float(steps[chosen]),
    "SunDec": float(np.degrees(sun_dec.mean())),
    "ChosenRadius": float(model.cylinder_radius_m[chosen]),
    "ChosenMass": float(model.total_mass_kg[chosen]),
    "DecPeak": float(np.degrees(study_dec[np.argmax(dec_torque)])),
    "DecLowTorque": float(dec_torque[0]),
    "DecLow": float(np.degrees(study_dec[0])),
    "DecYearMaxAt": float(np.degrees(study_dec[in_year][np.argmax(dec_torque[in_year])])),
    "Families": len(scaling),
    "BestFamilyRows": best_family.rows_within_rounding,
    "PrecessRows": len(appendix_b_rows),
    "LeverFit": lever_fit.coefficient,
    "LeverFitRmsPct": 100 * lever_fit.rms_rel_err,
    "ShadowRows": next(f for f in scaling if f.family == "shadow-like, D^2").rows_within_rounding,
}
write_macros(out.macros, "Spin", macros)
figures.write_deferred()
