"""Spin study: Appendix B's inputs, the first-principles precession and the spin-rate selection
(seed 000 ch. 3, App. B), and the spin-stability inertia of the structure as designed.

Pure functions from the stage's inputs (:func:`build_inputs` of the ``spin`` block, the
``sizing`` keys Appendix B's stick sizing reads and the source's printed values) to a
:class:`SpinResults`: values, columns for the tables, curves for the figures and the facts the
ledger's and notes' words are filled from. The searches that identify Appendix B's procedure
(the sizing variant, the integration step's rounding, the transposed I_xx, the one-parameter
families of the precession column) run here. No file I/O, no LaTeX, no plotting.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace
from datetime import UTC, datetime

import numpy as np

from lss import imperfection, spin_precession
from lss import spin as spin_rules
from lss.sizing import StickBasis, basis_from_config
from lss.units import to_si
from pipeline.scoring import printed_decimal, rounds_to_printed

# Sun directions sampled over the run to bound the declinations of the load table.
SUN_SAMPLES = 25
# A study declination counts as within the year up to this excess over the sun's largest
# declination of the run (rad): the grid's own solstice value, not round-off, is the bound.
YEAR_DECLINATION_TOLERANCE_RAD = 1e-9
# Below this share of the exact mean torque a sampled mean torque is zero but for rounding.
SAMPLED_ZERO_SHARE = 1e-6
# The explained precession rows predict a ratio printed / model within the searched span,
# widened by this share at each end (the span's own ends are among the rows).
GAP_SPAN_WIDENING = 1e-6

# The published-row columns of Appendix B's table, one row per spin rate (id "<column>-<rate>").
APPENDIX_B_COLUMNS = ("b-dt", "b-radius", "b-mass", "b-ixx", "b-izz", "b-precess")
LEDGER_MODEL = "spin-precession-model"
LEDGER_STEP = "spin-appendix-b-step"
LEDGER_IXX = "spin-appendix-b-ixx-11"
LEDGER_SIZING = "spin-appendix-b-sizing"
LEDGER_BUDGET = "spin-budget-margin"
LEDGER_NONMONOTONE = "spin-appendix-b-nonmonotone"
# The one-parameter families the precession search tries (names as the evidence states them).
FAMILY_MODEL = "first-principles model, scaled"
FAMILY_LEVER = "solar force x constant lever"
FAMILY_SHADOW = "shadow-like, D^2"
FAMILY_GRAVITY = "gravity gradient, (I_zz - I_xx) n^2 at a constant tilt"
FAMILY_EXCURSION = "solar force x centre-of-mass excursion F/(M n^2)"
# The rate whose printed I_xx the ledger discusses.
IXX_RATE_KEY = "11"


@dataclass(frozen=True)
class SizingVariant:
    """One stick sizing Appendix B might have used: coefficient k, g(delta) law, m_r mode."""

    name: str
    error_coefficient: float
    imperfection_law: str
    mass_ratio_mode: str


@dataclass(frozen=True)
class SpinInputs:
    rates_rev_per_hr: tuple[float, ...]
    # Appendix B's stick sizing: the sizing basis with its coefficient and g(delta) law
    basis: StickBasis
    segment_length_m: float
    mass_ratio_mode: str
    joint_mass_fraction_1: float
    # the coefficients of the sizing variants the search compares
    simply_supported_coefficient_1: float
    imperfection_1: float
    steps_per_spin_period: int
    # the first-principles model
    optics: spin_precession.Optics
    orbit: spin_precession.Orbit
    epoch: datetime
    duration_s: float
    declination_table_margin_rad: float
    half_length_m: float
    ring_radius_m: float
    first_azimuth_rad: float
    closed_ends: bool
    shadow_window_nodes: int
    shadow_circumference_nodes: int
    history_samples: int
    integration_method: str
    integration_rtol_1: float
    integration_max_evaluations: int
    # the selection
    requirement_deg: float
    # the ratios I_zz/I_xx, I_zz/I_yy the conclusions desire of a large flexible spinner
    desired_inertia_ratio_1: float
    other_sources_allowance_1: float
    budget_rule: str
    precession_source: str
    adjustment_interval_days: float
    extrapolation_rule: str
    study_budgets_deg_per_week: tuple[float, ...]
    study_uncertainties_1: tuple[float, ...]
    aliasing_phases: int
    study_declinations_deg: tuple[float, ...]
    model_gap_factor_min_1: float
    # the source's printed values, by published id, as printed
    printed: Mapping[str, str]


def build_inputs(block: Mapping, sizing: Mapping, printed: Mapping[str, str]) -> SpinInputs:
    """The study's inputs: the ``spin`` block, the ``sizing`` keys of Appendix B's stick sizing
    and the printed values (published id -> text as printed)."""
    basis = replace(
        basis_from_config(sizing),
        error_coefficient=block["appendix_b_error_coefficient_1"],
        imperfection_law=block["appendix_b_imperfection_law"],
    )
    return SpinInputs(
        rates_rev_per_hr=tuple(float(r) for r in block["spin_rates_rev_per_hr"]),
        basis=basis,
        segment_length_m=block["appendix_b_segment_length_m"],
        mass_ratio_mode=block["appendix_b_mass_ratio_mode"],
        joint_mass_fraction_1=sizing["joint_mass_fraction_1"],
        simply_supported_coefficient_1=sizing["error_coefficient_1"],
        imperfection_1=sizing["imperfection_1"],
        steps_per_spin_period=block["steps_per_spin_period"],
        optics=spin_precession.Optics(
            block["solar_momentum_flux_pa"],
            block["opacity_1"],
            block["specular_reflection_1"],
            block["diffuse_reflection_1"],
        ),
        orbit=spin_precession.Orbit(
            block["gravitational_constant_m3_per_kg_s2"] * block["earth_mass_kg"],
            block["orbit_period_s"],
            np.radians(block["initial_right_ascension_deg"]),
            block["astronomical_unit_m"],
        ),
        epoch=datetime.fromisoformat(block["epoch_utc"]).replace(tzinfo=UTC),
        duration_s=block["duration_hr"] * 3600.0,
        declination_table_margin_rad=np.radians(block["declination_table_margin_deg"]),
        half_length_m=0.5 * sizing["stick_length_m"],
        ring_radius_m=sizing["radius_m"],
        first_azimuth_rad=np.radians(block["first_cylinder_azimuth_deg"]),
        closed_ends=block["closed_ends"],
        shadow_window_nodes=block["shadow_window_nodes"],
        shadow_circumference_nodes=block["shadow_circumference_nodes"],
        history_samples=block["history_samples"],
        integration_method=block["integration_method"],
        integration_rtol_1=block["integration_rtol_1"],
        integration_max_evaluations=block["integration_max_evaluations"],
        requirement_deg=block["pointing_requirement_deg"],
        desired_inertia_ratio_1=block["desired_inertia_ratio_1"],
        other_sources_allowance_1=block["other_sources_allowance_1"],
        budget_rule=block["budget_rule"],
        precession_source=block["precession_source"],
        adjustment_interval_days=block["attitude_adjustment_interval_days"],
        extrapolation_rule=block["extrapolation_rule"],
        study_budgets_deg_per_week=tuple(block["study_budgets_deg_per_week"]),
        study_uncertainties_1=tuple(block["study_uncertainties_1"]),
        aliasing_phases=block["aliasing_phases"],
        study_declinations_deg=tuple(block["study_declinations_deg"]),
        model_gap_factor_min_1=block["precession_model_gap_factor_min_1"],
        printed=dict(printed),
    )


def printed_value(inputs: SpinInputs, key: str) -> float:
    """The printed value of published row ``key`` as a number."""
    return float(inputs.printed[key].replace(",", ""))


def rate_keys(inputs: SpinInputs) -> list[str]:
    """Each configured rate as the published ids name it (``b-precess-12``: ``12``)."""
    return [f"{r:g}" for r in inputs.rates_rev_per_hr]


def appendix_b_keys(inputs: SpinInputs) -> list[str]:
    """The configured rates that Appendix B prints a row for."""
    return [k for k in rate_keys(inputs) if f"b-precess-{k}" in inputs.printed]


def spin_rad_s(inputs: SpinInputs) -> np.ndarray:
    return np.array(
        [to_si(r, "revolution / hour", "radian / second") for r in inputs.rates_rev_per_hr]
    )


def sizing_variants(inputs: SpinInputs) -> list[SizingVariant]:
    """The stick sizings the text admits for Appendix B, and the exact clamped-end coefficients
    of the imperfection stage (Appendix A solved exactly; each already includes its dependence
    on delta, c = k g(delta), so it enters with the linear law g = delta)."""
    appendix = inputs.basis.error_coefficient
    delta = inputs.imperfection_1
    exact_step = imperfection.worst_step("clamped", delta).error
    exact_sine = imperfection.max_error_coefficient("clamped", delta, shape="sine")
    return [
        SizingVariant(
            "simply supported, Eq 2.4",
            inputs.simply_supported_coefficient_1,
            "step",
            "single_update",
        ),
        SizingVariant("clamped A.15, delta/(1+delta)", appendix, "step", "single_update"),
        SizingVariant("clamped A.15, delta", appendix, "linear", "single_update"),
        SizingVariant("clamped A.15, delta, m_r = 0", appendix, "linear", "none"),
        SizingVariant("clamped A.15, delta, m_r converged", appendix, "linear", "fixed_point"),
        SizingVariant("clamped, exact worst step", exact_step / delta, "linear", "single_update"),
        SizingVariant(
            "clamped, exact sinusoid n = 1", exact_sine / delta, "linear", "single_update"
        ),
    ]


def sizing_search(inputs: SpinInputs, spin_b: np.ndarray) -> tuple[list[dict], float, float]:
    """Each sizing variant against Appendix B's radius and mass columns (``spin_b``: the rates
    Appendix B prints), and the mass without the antenna elements and without the joints."""
    keys = appendix_b_keys(inputs)
    inch = to_si(1.0, "inch", "m")
    slug = to_si(1.0, "slug", "kg")
    published_radius = np.array([printed_value(inputs, f"b-radius-{k}") for k in keys]) * inch
    published_mass = np.array([printed_value(inputs, f"b-mass-{k}") for k in keys]) * slug
    rows = []
    for variant in sizing_variants(inputs):
        trial = replace(
            inputs.basis,
            error_coefficient=variant.error_coefficient,
            imperfection_law=variant.imperfection_law,
        )
        got = spin_rules.rigid_model_inputs(
            spin_b,
            trial,
            inputs.segment_length_m,
            variant.mass_ratio_mode,
            inputs.joint_mass_fraction_1,
        )
        radius_err = spin_rules.relative_residuals(got.cylinder_radius_m, published_radius)
        mass_err = spin_rules.relative_residuals(got.total_mass_kg, published_mass)
        rows.append(
            {
                "variant": variant.name,
                "coefficient": variant.error_coefficient,
                "radius_max_abs_rel_err": float(np.max(np.abs(radius_err))),
                "mass_max_abs_rel_err": float(np.max(np.abs(mass_err))),
                "radius_rel_err_1_rev_hr": float(radius_err[0]),
                "radius_rel_err_15_rev_hr": float(radius_err[-1]),
            }
        )
    joint = inputs.joint_mass_fraction_1
    tube = spin_rules.rigid_model_inputs(
        spin_b, inputs.basis, inputs.segment_length_m, inputs.mass_ratio_mode, joint
    )
    no_elements = float(np.max(np.abs(3 * (1 + joint) * tube.tube_mass_kg / published_mass - 1.0)))
    no_joints = float(np.max(np.abs(3 * tube.stick_mass_kg / published_mass - 1.0)))
    return rows, no_elements, no_joints


def geometry(inputs: SpinInputs, radius_m: float, closed: bool) -> spin_precession.ThreeCylinders:
    """The three cylinders of radius ``radius_m`` (closed by end discs or not)."""
    return spin_precession.ThreeCylinders(
        radius_m, inputs.half_length_m, inputs.ring_radius_m, inputs.first_azimuth_rad, closed
    )


@dataclass(frozen=True)
class Sun:
    epoch_days: float
    declination_rad: np.ndarray  # over the run
    table_declination_rad: np.ndarray  # the load table's two declinations


def sun_over_the_run(inputs: SpinInputs) -> Sun:
    """The sun's declination over the run and the load table's span (with its margin)."""
    epoch_days = spin_precession.days_since_j2000(inputs.epoch)
    day_s = to_si(1.0, "day", "s")
    sun_days = epoch_days + np.linspace(0.0, inputs.duration_s / day_s, SUN_SAMPLES)
    sun_dirs, _ = spin_precession.sun_direction_eci(sun_days)
    declination = np.arcsin(sun_dirs[:, 2])
    margin = inputs.declination_table_margin_rad
    table = np.array([declination.min() - margin, declination.max() + margin])
    return Sun(epoch_days, declination, table)


def integrate(inputs: SpinInputs, model, spin, steps, sun: Sun, table, closed: bool):
    """The precession history of every rate under the loads of ``table``."""
    cases = [
        spin_precession.PrecessionCase(w, ixx, izz, m, geometry(inputs, r, closed))
        for w, ixx, izz, m, r in zip(
            spin,
            model.inertia_xx_kg_m2,
            model.inertia_zz_kg_m2,
            model.total_mass_kg,
            model.cylinder_radius_m,
            strict=True,
        )
    ]
    return spin_precession.precession_history(
        cases,
        table,
        inputs.orbit,
        sun.epoch_days,
        inputs.duration_s,
        inputs.history_samples,
        inputs.integration_method,
        float(steps.min()),
        inputs.integration_rtol_1,
        inputs.integration_max_evaluations,
    )


def load_table(inputs: SpinInputs, model, sun: Sun, closed: bool) -> spin_precession.LoadTable:
    geoms = [geometry(inputs, r, closed) for r in model.cylinder_radius_m]
    return spin_precession.load_table(
        geoms,
        inputs.optics,
        sun.table_declination_rad,
        inputs.shadow_window_nodes,
        inputs.shadow_circumference_nodes,
    )


def precession_families(inputs: SpinInputs, model, model_daily, solar_force) -> dict:
    """One-parameter families of the 24-h precession column, each the column at coefficient 1
    (small-angle: angle = torque x day / H): the first-principles model scaled; the solar force
    times a constant lever (a torque that grows with the projected area, as D); a shadow-like
    torque (D^2); gravity gradient on the inertia difference at a constant tilt; the solar force
    times the centre-of-mass excursion it drives (F / (M n^2))."""
    day_s = to_si(1.0, "day", "s")
    mean_motion = 2.0 * np.pi / inputs.orbit.period_s
    angular_momentum = model.inertia_zz_kg_m2 * model.spin_rad_s
    to_deg_per_day = np.degrees(day_s / angular_momentum)
    diameter = 2.0 * model.cylinder_radius_m
    return {
        FAMILY_MODEL: model_daily,
        FAMILY_LEVER: solar_force * to_deg_per_day,
        FAMILY_SHADOW: diameter**2 * to_deg_per_day,
        FAMILY_GRAVITY: (
            (model.inertia_zz_kg_m2 - model.inertia_xx_kg_m2) * mean_motion**2 * to_deg_per_day
        ),
        FAMILY_EXCURSION: (
            solar_force**2 / (model.total_mass_kg * mean_motion**2) * to_deg_per_day
        ),
    }


def half_units(inputs: SpinInputs, column: str) -> np.ndarray:
    """Half a unit of the last printed digit of each Appendix B row of ``column``."""
    return np.array(
        [
            0.5 * 10.0 ** _printed_exponent(inputs.printed[f"{column}-{k}"])
            for k in appendix_b_keys(inputs)
        ]
    )


def least_rate_or_nan(inputs: SpinInputs, weekly, budget: float) -> float:
    """The least rate meeting ``budget``, NaN when none does."""
    try:
        return spin_rules.select_spin_rate(
            inputs.rates_rev_per_hr, weekly, budget, inputs.requirement_deg
        ).spin_rate_rev_per_hr
    except spin_rules.SolverError:
        return float("nan")


@dataclass(frozen=True)
class StepSearch:
    exact_s: np.ndarray  # spin period / steps per period, every rate
    by_rule: dict  # rounding rule -> indices of Appendix B rows it misses
    mismatch: list[str]  # rate keys whose printed step is not the floor reproduced


def step_search(inputs: SpinInputs, spin, steps, in_b) -> StepSearch:
    """Which whole-second rounding of the spin period / 40 gives the printed step column."""
    keys = appendix_b_keys(inputs)
    printed_steps = np.array([printed_value(inputs, f"b-dt-{k}") for k in keys])
    exact = 2.0 * np.pi / spin / inputs.steps_per_spin_period
    by_rule = spin_rules.step_rounding_search(
        spin[in_b], inputs.steps_per_spin_period, printed_steps
    )
    mismatch = [
        k
        for i, k in enumerate(rate_keys(inputs))
        if k in keys and float(printed_value(inputs, f"b-dt-{k}")) != steps[i]
    ]
    return StepSearch(exact, by_rule, mismatch)


@dataclass(frozen=True)
class InertiaSearch:
    ratio: np.ndarray  # I_xx / I_zz of the rigid model, every rate
    rule: dict  # rate key -> the table's own rule (ratio x printed I_zz), 1e9 slug ft^2
    broken: list[str]  # rate keys whose printed I_xx does not follow the rule
    transposed: dict  # rate key -> the rule's value printed with two digits swapped


def inertia_search(inputs: SpinInputs, model) -> InertiaSearch:
    """Each printed I_xx against the table's own rule I_xx = (I_xx / I_zz of the rigid model)
    x printed I_zz; where a row breaks it, is the printed value that rule with two digits
    swapped?"""
    keys, all_keys = appendix_b_keys(inputs), rate_keys(inputs)
    ratio = model.inertia_xx_kg_m2 / model.inertia_zz_kg_m2
    rule = {k: float(ratio[all_keys.index(k)]) * printed_value(inputs, f"b-izz-{k}") for k in keys}
    broken = [k for k in keys if not rounds_to_printed(rule[k], inputs.printed[f"b-ixx-{k}"])]
    transposed = {}
    for k in broken:
        text = inputs.printed[f"b-ixx-{k}"]
        for swapped in spin_rules.adjacent_digit_swaps(text):
            exponent = _printed_exponent(text)
            if rounds_to_printed(rule[k], f"{swapped:.{-exponent}f}"):
                transposed[k] = swapped
    return InertiaSearch(ratio, rule, broken, transposed)


@dataclass(frozen=True)
class Aliasing:
    sampled_norm_n_m: np.ndarray  # mean torque sampled at each start phase
    peak_shadow_torque_n_m: float
    window_fraction_1: float


def aliasing_study(inputs: SpinInputs, chosen_geometry, declination: float) -> Aliasing:
    """The fixed steps-per-revolution sampling of the torque at the chosen rate, the torque at
    a shadow window's centre and the share of a revolution the windows cover."""
    per = inputs.steps_per_spin_period
    phases = 2.0 * np.pi * np.arange(inputs.aliasing_phases) / inputs.aliasing_phases / per
    sampled = spin_precession.sampled_average_torque(
        chosen_geometry,
        inputs.optics,
        declination,
        per,
        phases,
        inputs.shadow_circumference_nodes,
    )
    windows = spin_precession.shadow_windows(chosen_geometry)
    peak = spin_precession.body_force_torque(
        chosen_geometry,
        inputs.optics,
        declination,
        windows[0].centre_rad,
        inputs.shadow_circumference_nodes,
    )[1]
    fraction = sum(2 * w.half_width_rad for w in windows) / (2 * np.pi)
    return Aliasing(np.linalg.norm(sampled, axis=-1), float(np.linalg.norm(peak)), fraction)


def declination_study(inputs: SpinInputs, chosen_geometry) -> np.ndarray:
    """The spin-averaged solar torque at the chosen rate at each study declination (N m)."""
    study = np.radians(np.array(inputs.study_declinations_deg, dtype=float))
    return np.array(
        [
            np.linalg.norm(
                spin_precession.spin_averaged_load(
                    chosen_geometry,
                    inputs.optics,
                    d,
                    inputs.shadow_window_nodes,
                    inputs.shadow_circumference_nodes,
                )[1]
            )
            for d in study
        ]
    )


@dataclass(frozen=True)
class SpinResults:
    rates_rev_per_hr: np.ndarray
    spin_rad_s: np.ndarray
    rate_keys: list[str]
    appendix_b_keys: list[str]
    in_appendix_b: np.ndarray  # bool, every rate
    steps_s: np.ndarray
    model: spin_rules.RigidModelInputs
    variants: list[dict]
    scaling: list[spin_rules.ScalingFit]
    published_daily_deg: np.ndarray  # NaN where Appendix B prints no row
    model_daily_deg: np.ndarray
    other_daily_deg: np.ndarray  # the other surfaces' choice (closed ends or not)
    gravity_daily_deg: np.ndarray
    analytic_daily_deg: np.ndarray
    solar_torque_n_m: np.ndarray
    other_solar_torque_n_m: np.ndarray
    gravity_torque_max_n_m: np.ndarray
    implied_torque_n_m: np.ndarray
    solar_force_n: np.ndarray
    cm_offset_max_m: np.ndarray
    weekly_deg: np.ndarray  # the selection's precession source
    budget_deg_per_week: float
    budget_subtract_deg_per_week: float
    selection: spin_rules.Selection
    model_rate_rev_per_hr: float  # NaN: none
    subtract_rate_rev_per_hr: float  # NaN: none
    study_rates: np.ndarray  # budgets x uncertainties
    tolerated_1: float
    history_time_s: np.ndarray
    history: Mapping[str, np.ndarray]  # at the chosen rate
    sun_declination_rad: np.ndarray
    study_declination_rad: np.ndarray
    declination_torque_n_m: np.ndarray
    declination_within_year: np.ndarray
    aliasing: Aliasing
    sampled_min_n_m: float  # zero when below SAMPLED_ZERO_SHARE of the exact mean
    # the configured choices the figures, the interface and the headline name
    closed_ends: bool
    precession_source: str
    extrapolation_rule: str
    adjustment_interval_days: float
    study_budgets_deg_per_week: tuple[float, ...]
    study_uncertainties_1: tuple[float, ...]
    scored: list[dict]
    recorded_ledger: list[str]
    facts: Mapping[str, object]

    @property
    def chosen(self) -> int:
        return self.selection.index


def precession_gap(published_daily, model_daily, in_b) -> tuple:
    """What the model entry predicts: the printed column lies above the model by the factors
    its finding states (the least to the most over Appendix B's rows)."""
    gap = published_daily / model_daily
    return (
        "ratio_between",
        float(np.min(gap[in_b])) * (1 - GAP_SPAN_WIDENING),
        float(np.max(gap[in_b])) * (1 + GAP_SPAN_WIDENING),
    )


def scored_rows(inputs: SpinInputs, parts: Mapping) -> list[dict]:
    """Every scored row, in order: its id, its value in the row's unit, the ledger entry that
    explains it (or "") and what that entry predicts, as data: ``("equals", value, how)``
    (the source's procedure recomputed gives ``value``, which meets the print as ``how`` says)
    or ``("ratio_between", low, high)`` (printed / value), or None."""
    inch = to_si(1.0, "inch", "m")
    slug = to_si(1.0, "slug", "kg")
    slug_ft2 = to_si(1.0, "slug * foot ** 2", "kg * m ** 2")
    model, steps, steps_found = parts["model"], parts["steps"], parts["step_search"]
    inertia, gap_factor = parts["inertia"], parts["gap_factor"]
    model_gap = precession_gap(parts["published_daily"], parts["model_daily"], parts["in_b"])
    keys = appendix_b_keys(inputs)
    rows = []
    for i, k in enumerate(rate_keys(inputs)):
        if k not in keys:
            continue
        printed_step = printed_value(inputs, f"b-dt-{k}")
        # explained only where the printed step is the other whole-second rounding of period / 40
        step_explained = (
            float(printed_step) != steps[i] and abs(printed_step - steps_found.exact_s[i]) < 1.0
        )
        model_explained = gap_factor[i] >= inputs.model_gap_factor_min_1
        ixx = model.inertia_xx_kg_m2[i] / slug_ft2 / 1e9
        rows += [
            {
                "id": f"b-dt-{k}",
                "reproduced": steps[i],
                "ledger": LEDGER_STEP if step_explained else "",
                # the printed step is period / 40 rounded up, one whole second from the floor
                "prediction": ("equals", float(np.ceil(steps_found.exact_s[i])), "")
                if step_explained
                else None,
            },
            {"id": f"b-radius-{k}", "reproduced": model.cylinder_radius_m[i] / inch},
            {"id": f"b-mass-{k}", "reproduced": model.total_mass_kg[i] / slug},
            {
                "id": f"b-ixx-{k}",
                "reproduced": ixx,
                "ledger": LEDGER_IXX if k in inertia.transposed else "",
                # the table's own rule, printed with two digits swapped, and the model's value
                # close to that rule
                "prediction": ("equals", inertia.rule[k], "transposed")
                if k in inertia.transposed
                else None,
            },
            {"id": f"b-izz-{k}", "reproduced": model.inertia_zz_kg_m2[i] / slug_ft2 / 1e9},
            {
                "id": f"b-precess-{k}",
                "reproduced": parts["model_daily"][i],
                "ledger": LEDGER_MODEL if model_explained else "",
                "prediction": model_gap if model_explained else None,
            },
        ]
    selection, chosen = parts["selection"], parts["selection"].index
    rows += [
        {"id": "budget-deg-week", "reproduced": parts["budget"]},
        {"id": "selected-rate", "reproduced": selection.spin_rate_rev_per_hr},
        {"id": "weekly-precession", "reproduced": selection.weekly_precession_deg},
        {"id": "margin-pct", "reproduced": 100.0 * selection.margin_vs_requirement_1},
        {
            "id": "inertia-ratio",
            "reproduced": float(model.inertia_zz_kg_m2[chosen] / model.inertia_xx_kg_m2[chosen]),
        },
    ]
    for row in rows:
        row.setdefault("ledger", "")
        row.setdefault("prediction", None)
    return rows


def nonmonotone_rises(keys: list[str], published_daily) -> list[dict]:
    """Where the published 24-h precession rises from one rate to the next."""
    return [
        {
            "from_key": keys[i],
            "to_key": keys[i + 1],
            "from_deg": float(published_daily[i]),
            "to_deg": float(published_daily[i + 1]),
        }
        for i in range(len(keys) - 1)
        if published_daily[i + 1] > published_daily[i]
    ]


def _none_if_nan(value: float) -> float | None:
    return None if not np.isfinite(value) else float(value)


def ledger_facts(inputs: SpinInputs, parts: Mapping) -> dict:
    """The computed facts the ledger's and the notes' words are filled from."""
    keys, all_keys = appendix_b_keys(inputs), rate_keys(inputs)
    chosen = parts["selection"].index
    model, published_daily, model_daily = (
        parts["model"],
        parts["published_daily"],
        parts["model_daily"],
    )
    implied, solar_force = parts["implied"], parts["solar_force"]
    steps_found, inertia, aliasing = parts["step_search"], parts["inertia"], parts["aliasing"]
    scaling = parts["scaling"]
    best = max(scaling, key=lambda f: (f.rows_within_rounding, -f.rms_rel_err))
    lever = next(f for f in scaling if f.family == FAMILY_LEVER)
    lever_per_row = published_daily[parts["in_b"]] / parts["families"][FAMILY_LEVER][parts["in_b"]]
    median_lever = float(np.median(lever_per_row))
    slug_ft2 = to_si(1.0, "slug * foot ** 2", "kg * m ** 2")
    facts = {
        "rate": float(inputs.rates_rev_per_hr[chosen]),
        "rows": len(keys),
        "first_key": keys[0],
        "last_key": keys[-1],
        "steps_per_period": inputs.steps_per_spin_period,
        "requirement_deg": inputs.requirement_deg,
        "allowance": inputs.other_sources_allowance_1,
        "allowance_pct": 100 * inputs.other_sources_allowance_1,
        "joint_pct": 100 * inputs.joint_mass_fraction_1,
        "segment_length_m": inputs.segment_length_m,
        "duration_hr": inputs.duration_s / to_si(1.0, "hour", "s"),
        "rates_count": len(all_keys),
        "epoch": inputs.epoch.isoformat(),
        # the statements the section quotes, as printed
        "printed_budget": inputs.printed["budget-deg-week"],
        "printed_margin_pct": inputs.printed["margin-pct"],
        "printed_inertia_ratio": inputs.printed["inertia-ratio"],
        "desired_inertia_ratio": inputs.desired_inertia_ratio_1,
        "joint_factor": 1 + inputs.joint_mass_fraction_1,
        "closed_ends": inputs.closed_ends,
        "budget_rule": inputs.budget_rule,
        "precession_source": inputs.precession_source,
        "extrapolation_rule": inputs.extrapolation_rule,
        "aliasing_phases": inputs.aliasing_phases,
        "best_family": {"family": best.family, "rows": best.rows_within_rounding},
        "solar_torque": float(parts["solar_torque"][chosen]),
        "model_daily": float(model_daily[chosen]),
        "analytic_daily": float(parts["analytic_daily"][chosen]),
        "published_daily": float(published_daily[chosen]),
        "implied_torque": float(implied[chosen]),
        "torque_ratio": float(implied[chosen] / parts["solar_torque"][chosen]),
        "ratio_min": float(np.nanmin(published_daily / model_daily)),
        "ratio_max": float(np.nanmax(published_daily / model_daily)),
        "cm_offset": float(np.abs(parts["history"].cm_offset_m[:, chosen]).max()),
        "gravity_daily": float(parts["gravity_daily"][chosen]),
        "other_daily": float(parts["other_daily"][chosen]),
        "solar_force": float(solar_force[chosen]),
        "lever_min": float(np.nanmin(implied / solar_force)),
        "lever_max": float(np.nanmax(implied / solar_force)),
        "sampled_min": float(aliasing.sampled_norm_n_m.min()),
        "sampled_max": float(aliasing.sampled_norm_n_m.max()),
        "model_rate": _none_if_nan(parts["model_rate"]),
        "half_unit_max": float(parts["precess_half_unit"].max()),
        "families": [
            {
                "family": f.family,
                "rms_pct": 100 * f.rms_rel_err,
                "max_pct": 100 * f.max_abs_rel_err,
                "rows": f.rows_within_rounding,
            }
            for f in scaling
        ],
        "lever_fit": lever.coefficient,
        "lever_fit_rms_pct": 100 * lever.rms_rel_err,
        "shadow_rows": next(f for f in scaling if f.family == FAMILY_SHADOW).rows_within_rounding,
        "lever_most_rows": lever.coefficient_for_most_rows,
        "median_lever": median_lever,
        "lever_scatter": [
            {"key": k, "share": float(r)}
            for k, r in zip(keys, lever_per_row / median_lever - 1.0, strict=True)
        ],
        "step_rules": [
            {"rule": rule, "rates": [keys[i] for i in rows]}
            for rule, rows in steps_found.by_rule.items()
        ],
        "step_mismatch": [
            {
                "key": k,
                "exact": float(steps_found.exact_s[all_keys.index(k)]),
                "printed": inputs.printed[f"b-dt-{k}"],
            }
            for k in steps_found.mismatch
        ],
        "ixx_key": IXX_RATE_KEY,
        "ixx_in_rows": IXX_RATE_KEY in keys,
        "ixx_ratio": float(inertia.ratio[0]),
        "ixx_inverse_ratio": 1.0 / float(inertia.ratio[0]),
        "ixx_broken": [
            {
                "key": k,
                "rule": inertia.rule[k],
                "printed": inputs.printed[f"b-ixx-{k}"],
                "swapped": inertia.transposed.get(k),
            }
            for k in inertia.broken
        ],
        "variants": parts["variants"],
        "mass_no_elements": parts["mass_no_elements"],
        "mass_no_joints": parts["mass_no_joints"],
        "budget": parts["budget"],
        "budget_subtract": parts["budget_subtract"],
        "subtract_rate": _none_if_nan(parts["subtract_rate"]),
        "weekly": parts["selection"].weekly_precession_deg,
        "margin_requirement_pct": 100 * parts["selection"].margin_vs_requirement_1,
        "margin_budget_pct": 100 * parts["selection"].margin_vs_budget_1,
        "rises": parts["rises"],
    }
    if IXX_RATE_KEY in keys:
        index = all_keys.index(IXX_RATE_KEY)
        facts["ixx_derived"] = float(model.inertia_xx_kg_m2[index] / slug_ft2 / 1e9)
        facts["ixx_printed_ratio"] = printed_value(inputs, f"b-izz-{IXX_RATE_KEY}") / printed_value(
            inputs, f"b-ixx-{IXX_RATE_KEY}"
        )
    return facts


def run(inputs: SpinInputs) -> SpinResults:
    """The whole stage: Appendix B's inputs and searches, the model, the selection and its
    studies."""
    day_s = to_si(1.0, "day", "s")
    rates = np.array(inputs.rates_rev_per_hr, dtype=float)
    spin = spin_rad_s(inputs)
    all_keys, keys = rate_keys(inputs), appendix_b_keys(inputs)
    in_b = np.array([k in keys for k in all_keys])
    model = spin_rules.rigid_model_inputs(
        spin,
        inputs.basis,
        inputs.segment_length_m,
        inputs.mass_ratio_mode,
        inputs.joint_mass_fraction_1,
    )
    steps = spin_rules.integration_step_s(spin, inputs.steps_per_spin_period)
    variants, mass_no_elements, mass_no_joints = sizing_search(inputs, spin[in_b])

    # first-principles precession: the configured surfaces, the other choice, gravity alone
    sun = sun_over_the_run(inputs)
    table = load_table(inputs, model, sun, inputs.closed_ends)
    history = integrate(inputs, model, spin, steps, sun, table, inputs.closed_ends)
    other_table = load_table(inputs, model, sun, not inputs.closed_ends)
    other_history = integrate(inputs, model, spin, steps, sun, other_table, not inputs.closed_ends)
    # gravity gradient alone: the same run with the solar torque removed (force kept: it moves
    # the centre of mass out of the equatorial plane, which is what gives gravity gradient a lever)
    gravity_table = spin_precession.LoadTable(
        table.declination_rad, table.force_n, 0.0 * table.torque_n_m
    )
    gravity_history = integrate(inputs, model, spin, steps, sun, gravity_table, inputs.closed_ends)
    # per 24 h if the run is not a day
    model_daily = history.precession_deg[-1] * day_s / inputs.duration_s
    angular_momentum = model.inertia_zz_kg_m2 * spin
    solar_torque = np.linalg.norm(table.torque_n_m[:, 0, :], axis=-1)
    analytic_daily = spin_precession.precession_from_constant_torque_deg(
        solar_torque, angular_momentum, day_s
    )
    published_daily = np.array(
        [printed_value(inputs, f"b-precess-{k}") if k in keys else np.nan for k in all_keys]
    )
    implied = spin_rules.implied_torque_n_m(published_daily, angular_momentum, day_s)
    solar_force = np.linalg.norm(table.force_n[:, 0, :], axis=-1)

    # which procedure could Appendix B's precession column follow?
    families = precession_families(inputs, model, model_daily, solar_force)
    precess_half_unit = half_units(inputs, "b-precess")
    scaling = spin_rules.scaling_search(
        {name: basis[in_b] for name, basis in families.items()},
        published_daily[in_b],
        precess_half_unit,
    )

    # selection
    budget = spin_rules.precession_budget_deg(
        inputs.requirement_deg, inputs.other_sources_allowance_1, inputs.budget_rule
    )
    daily = published_daily if inputs.precession_source == "published" else model_daily
    interval, rule = inputs.adjustment_interval_days, inputs.extrapolation_rule
    weekly = spin_rules.weekly_precession_deg(daily, interval, rule)
    selection = spin_rules.select_spin_rate(rates, weekly, budget, inputs.requirement_deg)
    chosen = selection.index
    weekly_model = spin_rules.weekly_precession_deg(model_daily, interval, rule)
    model_rate = least_rate_or_nan(inputs, weekly_model, budget)
    budget_subtract = spin_rules.precession_budget_deg(
        inputs.requirement_deg, inputs.other_sources_allowance_1, "subtract"
    )
    subtract_rate = least_rate_or_nan(inputs, weekly, budget_subtract)
    study_rates = spin_rules.selection_map(
        rates, weekly, inputs.study_budgets_deg_per_week, inputs.study_uncertainties_1
    )
    # the relative uncertainty the chosen rate tolerates before the choice moves up
    tolerated = budget / weekly[chosen] - 1.0

    chosen_geometry = geometry(inputs, model.cylinder_radius_m[chosen], inputs.closed_ends)
    aliasing = aliasing_study(inputs, chosen_geometry, float(sun.table_declination_rad.mean()))
    exact_chosen = float(solar_torque[chosen])
    sampled_min = float(aliasing.sampled_norm_n_m.min())
    # worst day of the year: the shadow torque against the sun's declination at the chosen rate
    study_declination = np.radians(np.array(inputs.study_declinations_deg, dtype=float))
    declination_torque = declination_study(inputs, chosen_geometry)
    within_year = (
        study_declination <= np.max(np.abs(sun.declination_rad)) + YEAR_DECLINATION_TOLERANCE_RAD
    )

    parts = {
        "spin": spin,
        "in_b": in_b,
        "model": model,
        "steps": steps,
        "step_search": step_search(inputs, spin, steps, in_b),
        "inertia": inertia_search(inputs, model),
        "gap_factor": published_daily / model_daily,
        "published_daily": published_daily,
        "model_daily": model_daily,
        "selection": selection,
        "budget": budget,
        "budget_subtract": budget_subtract,
        "model_rate": model_rate,
        "subtract_rate": subtract_rate,
        "implied": implied,
        "solar_force": solar_force,
        "solar_torque": solar_torque,
        "analytic_daily": analytic_daily,
        "history": history,
        "gravity_daily": gravity_history.precession_deg[-1] * day_s / inputs.duration_s,
        "other_daily": other_history.precession_deg[-1] * day_s / inputs.duration_s,
        "aliasing": aliasing,
        "families": families,
        "precess_half_unit": precess_half_unit,
        "scaling": scaling,
        "variants": variants,
        "mass_no_elements": mass_no_elements,
        "mass_no_joints": mass_no_joints,
        "rises": nonmonotone_rises(all_keys, published_daily),
    }
    recorded = [LEDGER_MODEL, LEDGER_STEP, LEDGER_IXX, LEDGER_SIZING, LEDGER_BUDGET]
    if parts["rises"]:
        recorded.append(LEDGER_NONMONOTONE)
    return SpinResults(
        rates_rev_per_hr=rates,
        spin_rad_s=spin,
        rate_keys=all_keys,
        appendix_b_keys=keys,
        in_appendix_b=in_b,
        steps_s=steps,
        model=model,
        variants=variants,
        scaling=scaling,
        published_daily_deg=published_daily,
        model_daily_deg=model_daily,
        other_daily_deg=parts["other_daily"],
        gravity_daily_deg=parts["gravity_daily"],
        analytic_daily_deg=analytic_daily,
        solar_torque_n_m=solar_torque,
        other_solar_torque_n_m=np.linalg.norm(other_table.torque_n_m[:, 0, :], axis=-1),
        gravity_torque_max_n_m=gravity_history.gravity_torque_n_m.max(axis=0),
        implied_torque_n_m=implied,
        solar_force_n=solar_force,
        cm_offset_max_m=np.abs(history.cm_offset_m).max(axis=0),
        weekly_deg=weekly,
        budget_deg_per_week=budget,
        budget_subtract_deg_per_week=budget_subtract,
        selection=selection,
        model_rate_rev_per_hr=model_rate,
        subtract_rate_rev_per_hr=subtract_rate,
        study_rates=study_rates,
        tolerated_1=float(tolerated),
        history_time_s=history.time_s,
        history={
            "model_deg": history.precession_deg[:, chosen],
            "model_other_surfaces_deg": other_history.precession_deg[:, chosen],
            "gravity_only_deg": gravity_history.precession_deg[:, chosen],
            "cm_offset_m": history.cm_offset_m[:, chosen],
            "published_linear_deg": published_daily[chosen] * history.time_s / day_s,
        },
        sun_declination_rad=sun.declination_rad,
        study_declination_rad=study_declination,
        declination_torque_n_m=declination_torque,
        declination_within_year=within_year,
        aliasing=aliasing,
        sampled_min_n_m=sampled_min if sampled_min > SAMPLED_ZERO_SHARE * exact_chosen else 0.0,
        closed_ends=inputs.closed_ends,
        precession_source=inputs.precession_source,
        extrapolation_rule=inputs.extrapolation_rule,
        adjustment_interval_days=inputs.adjustment_interval_days,
        study_budgets_deg_per_week=inputs.study_budgets_deg_per_week,
        study_uncertainties_1=inputs.study_uncertainties_1,
        scored=scored_rows(inputs, parts),
        recorded_ledger=recorded,
        facts=ledger_facts(inputs, parts),
    )


# --- the spin-stability inertia of the structure as designed ------------------------------------


@dataclass(frozen=True)
class StabilityInputs:
    members: Mapping  # members.json's "members"
    ring_radius_m: float
    half_length_m: float
    joint_mass_fraction_1: float
    spin_rate_rev_per_hr: float  # the selection's


@dataclass(frozen=True)
class StabilityResults:
    parts: list[dict]  # part, count, mass_kg, ixx_kg_m2, izz_kg_m2 (about the centre of mass)
    total_ixx_kg_m2: float
    total_izz_kg_m2: float
    ratio_x: float  # I_zz / I_xx
    ratio_y: float  # I_zz / I_yy
    sticks_ratio_x: float  # I_zz / I_xx of the sticks and joints alone
    spin_rate_rev_per_hr: float


def build_stability_inputs(
    sizing: Mapping, members: Mapping, selection: Mapping
) -> StabilityInputs:
    """The inputs of the stability study: the ``sizing`` keys of the layout, the designed
    members and the selection (``selection.json``)."""
    return StabilityInputs(
        members=members,
        ring_radius_m=sizing["radius_m"],
        half_length_m=0.5 * sizing["stick_length_m"],
        joint_mass_fraction_1=sizing["joint_mass_fraction_1"],
        spin_rate_rev_per_hr=selection["spin_rate_rev_per_hr"],
    )


def part_mass_kg(inputs: StabilityInputs, kind: str) -> float:
    """The mass of one part of the structure: a member type's, or the joints' (the joint
    allowance of the three sticks)."""
    members = inputs.members
    data = members.get(kind, {})
    if data:
        return float(data["mass_per_length_kg_per_m"] * data["length_m"] * data["count"])
    stick = members["stick"]
    return float(
        inputs.joint_mass_fraction_1 * 3 * stick["mass_per_length_kg_per_m"] * stick["length_m"]
    )


def stability(inputs: StabilityInputs) -> StabilityResults:
    """The inertia of the structure as designed, by part, and its spin-stability ratios."""
    total, parts = spin_rules.designed_structure_inertia(
        inputs.members, inputs.ring_radius_m, inputs.half_length_m, inputs.joint_mass_fraction_1
    )
    ratio_x, ratio_y = spin_rules.spin_stability_ratios(total)
    # the joints are point masses at the hinges of the layout
    hinges = spin_rules.triangular_truss_layout(inputs.ring_radius_m, inputs.half_length_m, 0.0)[2]
    sticks_x, _ = spin_rules.spin_stability_ratios(parts["stick"] + parts["joints"])
    rows = []
    for kind, tensor in parts.items():
        data = inputs.members.get(kind, {})
        rows.append(
            {
                "part": kind,
                "count": int(data["count"]) if data else len(hinges),
                "mass_kg": part_mass_kg(inputs, kind),
                "ixx_kg_m2": float(tensor[0, 0]),
                "izz_kg_m2": float(tensor[2, 2]),
            }
        )
    return StabilityResults(
        parts=rows,
        total_ixx_kg_m2=float(total[0, 0]),
        total_izz_kg_m2=float(total[2, 2]),
        ratio_x=ratio_x,
        ratio_y=ratio_y,
        sticks_ratio_x=sticks_x,
        spin_rate_rev_per_hr=inputs.spin_rate_rev_per_hr,
    )


def _printed_exponent(printed: str) -> int:
    """The power of ten of the last printed digit ("0.117": -3), as the scorer reads it."""
    return printed_decimal(printed).as_tuple().exponent
