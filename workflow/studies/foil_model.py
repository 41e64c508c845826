"""The foil study's models (seed 003 ch. 3): Section 2's fold model (Eqs 1-3, 6, 9, 10, 13)
against the third strip test, and the empirical deployment law u = a N^-p of the three strip
tests and of the square sheet."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from lss import foil_fit, foil_fold
from studies.foil_inputs import TESTS, FoilSettings


@dataclass(frozen=True)
class FoldModel:
    """Section 2's model: Eq 10 against Eq 9 and Eqs 1-3 at ``tau_check`` (EI/(b^2 N l)), the
    isolated tail by ODE and closed form, Eq 13's hinge (loads in N/m, angles in deg), and the
    elastica against the third test (``compare``, one row per load case; ``comparison``, its
    ratios and the loads where they are taken)."""

    comparison: dict
    eq10_over_direct: float
    stiffness: float  # EI per width, N m
    tail_ode: foil_fold.FoldArc
    tail_exact: foil_fold.FoldArc
    tau_check: float
    eq10: float
    eq9: float
    direct: float
    compare: pd.DataFrame
    hinge_open_load: float
    hinge_60_load: float
    hinge_60_balance_deg: float
    third_reaches_60_load: float
    third_over_hinge_60: float
    implied_yield_median_pa: float
    implied_yield_min_pa: float
    implied_yield_max_pa: float


@dataclass(frozen=True)
class DeploymentLaw:
    """The fitted laws u = a N^-p (N in N/m): pooled over the three strip tests, per test, and
    pooled with the rolled-flat length L_F as reference; the pooled law's loads for the target
    deployments; the square sheet's undeployed area over twice the law's undeployed length."""

    targets: list
    per_test_final_loads: list
    flat_final_load: float
    square_ratio: np.ndarray
    square_loads: np.ndarray
    pooled: foil_fit.PowerLaw
    per_test: dict
    pooled_flat: foil_fit.PowerLaw
    table: pd.DataFrame
    points: tuple
    max_load: float


def fold_model(settings: FoilSettings, data: dict) -> FoldModel:
    """Section 2: Eq 10 against Eq 9 and Eqs 1-3, Eq 6, Eq 13, and the model against test 3."""
    stiffness = foil_fold.bending_stiffness_per_width(
        settings.youngs_modulus_pa, settings.foil_thickness_m
    )
    theta_figure5 = math.radians(settings.figure5_theta0_deg)
    tail_ode = foil_fold.tail_from_far_field(theta_figure5)
    tail_exact = foil_fold.tail_closed_form(theta_figure5)
    tau_check = settings.figure2_tension_parameter_max / settings.eq10_check_divisor_1
    eq10 = float(foil_fold.rms_ratio_eq10(tau_check, theta_figure5))
    eq9 = foil_fold.rms_ratio_eq9_quadrature(tau_check, theta_figure5)
    direct = float(foil_fold.rms_ratio_direct(tau_check, theta_figure5))

    half_cell = settings.fold_spacing_m / 2.0  # the source's b: folds are 2b apart
    third = data["third"]
    rows = []
    for load, angle, height, extension in zip(
        third["effective_load"],
        third["angle_deg"],
        third["height_m"],
        third["extension_pct"],
        strict=True,
    ):
        boundary_layer = foil_fold.boundary_layer_length(stiffness, load)
        theta0 = math.radians(angle)
        if angle >= 90.0:
            periodic_undeployed, tail_undeployed, fold_height = 0.0, 0.0, 0.0
        else:
            tail = foil_fold.tail_closed_form(theta0)
            tail_undeployed = tail.shortening_nd * boundary_layer / half_cell
            periodic = foil_fold.periodic_arc(theta0, half_cell / boundary_layer)
            periodic_undeployed, fold_height = (
                periodic.undeployed_fraction,
                periodic.fold_height_nd * boundary_layer,
            )
        rows.append(
            {
                "effective_load_n_per_m": load,
                "fold_angle_deg": angle,
                "measured_undeployed_pct": 100.0 - extension,
                "tail_model_undeployed_pct": 100.0 * tail_undeployed,
                "periodic_model_undeployed_pct": 100.0 * periodic_undeployed,
                "boundary_layer_over_b": boundary_layer / half_cell,
                "measured_fold_height_m": height,
                "model_fold_height_m": fold_height,
                "eq6_60deg_fold_height_m": float(
                    foil_fold.fold_height_eq6(stiffness, load, theta_figure5)
                ),
                "eq13_angle_deg": math.degrees(
                    float(
                        foil_fold.hinge_angle_eq13(
                            settings.yield_stress_pa,
                            settings.foil_thickness_m,
                            settings.youngs_modulus_pa,
                            load,
                        )
                    )
                ),
                "implied_yield_stress_pa": float(
                    foil_fold.implied_yield_stress(
                        theta0, settings.foil_thickness_m, settings.youngs_modulus_pa, load
                    )
                ),
            }
        )
    compare = pd.DataFrame(rows)
    # Eq 13 against the moment balance it comes from, at the tension where theta0 = 60 deg.
    hinge_open_load = (
        3.0
        * settings.yield_stress_pa**2
        * settings.foil_thickness_m
        / (8.0 * settings.youngs_modulus_pa)
    )
    hinge_60_load = hinge_open_load / (1.0 - math.sin(theta_figure5))
    balance = foil_fold.hinge_angle_from_moment_balance(
        settings.yield_stress_pa,
        settings.foil_thickness_m,
        settings.youngs_modulus_pa,
        hinge_60_load,
    )
    opened = compare["fold_angle_deg"] < 90.0
    third_reaches_60_load = float(
        compare.loc[
            compare["fold_angle_deg"] >= settings.figure5_theta0_deg, "effective_load_n_per_m"
        ].min()
    )
    return FoldModel(
        comparison=model_comparison(compare, settings.tail_close_relative_1),
        eq10_over_direct=eq10 / direct,
        stiffness=stiffness,
        tail_ode=tail_ode,
        tail_exact=tail_exact,
        tau_check=tau_check,
        eq10=eq10,
        eq9=eq9,
        direct=direct,
        compare=compare,
        hinge_open_load=hinge_open_load,  # N/m at which Eq 13 gives theta0 = 0
        hinge_60_load=hinge_60_load,
        hinge_60_balance_deg=math.degrees(balance),
        third_reaches_60_load=third_reaches_60_load,
        # how many times the tension Eq 13 needs the third test needs to reach the angle
        third_over_hinge_60=third_reaches_60_load / hinge_60_load,
        implied_yield_median_pa=float(compare.loc[opened, "implied_yield_stress_pa"].median()),
        implied_yield_min_pa=float(compare.loc[opened, "implied_yield_stress_pa"].min()),
        implied_yield_max_pa=float(compare.loc[opened, "implied_yield_stress_pa"].max()),
    )


def deployment_law(settings: FoilSettings, data: dict) -> DeploymentLaw:
    """Fit u = a N^-p to the three strip tests: pooled, per test, and with L_F as reference."""
    max_undeployed = settings.fit_max_undeployed_fraction
    reference_length, flat_length = (
        settings.strip_folded_length_m,
        settings.strip_rolled_flat_length_m,
    )

    def points(reference):
        loads, undeployed, tags = [], [], []
        for test in TESTS:
            measured = data[test]
            fraction = 1.0 - measured["loaded_m"] / reference
            keep = (
                (fraction < max_undeployed) & (fraction > 0.0) & (measured["effective_load"] > 0.0)
            )
            loads += list(measured["effective_load"][keep])
            undeployed += list(fraction[keep])
            tags += [test] * int(keep.sum())
        return np.array(loads), np.array(undeployed), np.array(tags)

    loads, undeployed, tags = points(reference_length)
    pooled = foil_fit.fit_power_law(loads, undeployed)
    per_test = {t: foil_fit.fit_power_law(loads[tags == t], undeployed[tags == t]) for t in TESTS}
    loads_flat, undeployed_flat, _ = points(flat_length)
    pooled_flat = foil_fit.fit_power_law(loads_flat, undeployed_flat)
    confidence = settings.fit_confidence
    rows = []
    for label, law in [
        ("pooled", pooled),
        *per_test.items(),
        ("pooled, L_F reference", pooled_flat),
    ]:
        row = {
            "data": label,
            "points": law.points,
            "a": law.a,
            "p": law.p,
            "p_se": law.p_se,
            "residual_sd_ln": law.residual_sd,
        }
        for target in settings.fit_target_deployed_fractions:
            u_target = 1.0 - target
            tag = f"{100 * target:g}"
            row[f"load_{tag}_n_per_m"] = law.load_for(u_target)
            low, high = law.load_interval(u_target, confidence)
            row[f"load_{tag}_low"], row[f"load_{tag}_high"] = low, high
        rows.append(row)
    # The square sheet against the strip law: undeployed area over twice the strips' undeployed
    # length (a sheet shortened by u in both directions loses about 2u of its area).
    square = data["square"]
    undeployed_area = 1.0 - square["area_pct"] / 100.0
    in_range = (undeployed_area < max_undeployed) & np.isfinite(square["effective_load"])
    square_ratio = undeployed_area[in_range] / (
        2.0 * pooled.undeployed(square["effective_load"][in_range])
    )
    final = 1.0 - settings.fit_target_deployed_fractions[-1]
    targets = []
    for target in settings.fit_target_deployed_fractions:
        low, high = pooled.load_interval(1.0 - target, confidence)
        targets.append(
            {"fraction": target, "load": pooled.load_for(1.0 - target), "low": low, "high": high}
        )
    return DeploymentLaw(
        # the pooled law's loads (N/m) for the target deployments, with their intervals
        targets=targets,
        # each test's and the L_F law's load for the last target deployment
        per_test_final_loads=[per_test[t].load_for(final) for t in TESTS],
        flat_final_load=pooled_flat.load_for(final),
        square_ratio=square_ratio,
        square_loads=square["effective_load"][in_range],
        pooled=pooled,
        per_test=per_test,
        pooled_flat=pooled_flat,
        table=pd.DataFrame(rows),
        points=(loads, undeployed, tags),
        max_load=float(max(data[t]["effective_load"].max() for t in TESTS)),
    )


def model_comparison(compare: pd.DataFrame, tail_close_relative: float) -> dict:
    """The elastica's undeployed fraction over the third test's, where both are positive, and
    how far the isolated tail is from the periodic cell (relative, at the lowest such load), and
    the lowest load where it is within ``tail_close_relative`` of it."""
    both = compare[
        (compare["measured_undeployed_pct"] > 0) & (compare["periodic_model_undeployed_pct"] > 0)
    ]
    ratio = both["periodic_model_undeployed_pct"] / both["measured_undeployed_pct"]
    under = both.loc[ratio < 1.0, "effective_load_n_per_m"]
    tail_error = (
        both["tail_model_undeployed_pct"] / both["periodic_model_undeployed_pct"] - 1.0
    ).abs()
    close = both.loc[tail_error < tail_close_relative, "effective_load_n_per_m"]
    return {
        "ratio_max": float(ratio.max()),
        "ratio_min": float(ratio.min()),
        "ratio_lowest_load": float(ratio.iloc[0]),
        "lowest_load_n_per_m": float(both["effective_load_n_per_m"].min()),
        "first_load_n_per_m": float(both["effective_load_n_per_m"].iloc[0]),
        "tail_error_lowest_load": float(tail_error.iloc[0]),
        "tail_close_load_n_per_m": float(close.min()) if len(close) else None,
        "under_load_n_per_m": float(under.min()) if len(under) else math.nan,
    }
