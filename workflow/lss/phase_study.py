"""The phase-error study of seed 003 ch. 2 assembled from the aperture, array and random models.

Each function takes the study's settings (:class:`PhaseSettings`, typed; units in the field
names) and returns plain rows (lists of dicts) or dicts of numbers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import optimize, special

from lss import phase_aperture, phase_array, phase_random
from lss.errors import SolverError


@dataclass(frozen=True)
class CaseShape:
    """An error delta = c (rho^k cos(n phi') - mean) on a (1 - rho^2)^p taper (sec. 3)."""

    illumination_p: int
    radial_power: int
    azimuthal_order: int


@dataclass(frozen=True)
class PhaseSettings:
    """The inputs of the phase-error study: the source's levels and the numerics."""

    surface_rms_over_wavelength: tuple[float, ...]
    table_illumination_p: tuple[int, ...]
    radial_nodes: int
    azimuth_nodes: int
    scallop_azimuth_nodes: int
    harmonic_tol: float
    zero_search_u_max: float
    zero_search_step: float
    hpw_search_level_db: float
    hpw_search_table_step_u: float
    pattern_u_max: float
    pattern_points: int
    expansion_rms_rad: tuple[float, ...]
    spherical_rms_rad: tuple[float, ...]
    spherical_focal_ratio: tuple[float, ...]
    spherical_diameter_over_wavelength: float
    scallop_rms_rad: tuple[float, ...]
    scallop_order: int
    cases: dict[str, CaseShape]
    gain_curve_rms_max_rad: float
    gain_curve_points: int
    sidelobe_curve_points: int
    sidelobe_window_points: int
    array_elements_per_side: int
    array_pattern_u_max: float
    checkerboard_phase_rad: tuple[float, ...]
    random_phase_rms_rad: float
    random_trials: int
    random_seed: int
    surface_path_factor: float
    local_error_area_ratio: float
    ruze_c_over_d: tuple[float, ...]
    ruze_rms_rad: tuple[float, ...]
    ruze_grid: int
    ruze_trials: int
    ruze_seed: int
    ruze_u_max: float
    ruze_wide_angle_u: float
    ruze_points: int


@dataclass(frozen=True)
class RequirementLimits:
    """The limits of the surface-accuracy requirement table (sec. 6)."""

    gain_loss_db: tuple[float, ...]
    sidelobe_db: float


def cases(settings: PhaseSettings) -> dict[str, phase_aperture.ErrorCase]:
    """The configured study cases (sec. 3) plus the scallop error of sec. 4."""
    found = {
        name: phase_aperture.ErrorCase(name, c.illumination_p, c.radial_power, c.azimuthal_order)
        for name, c in settings.cases.items()
    }
    found["scallop"] = phase_aperture.scallop_case(settings.scallop_order)
    return found


def grid_for(settings: PhaseSettings, case: phase_aperture.ErrorCase) -> phase_aperture.Grid:
    n_phi = settings.scallop_azimuth_nodes if case.azimuthal_order > 4 else settings.azimuth_nodes
    return phase_aperture.Grid(settings.radial_nodes, n_phi, settings.harmonic_tol)


def surface_phases(settings: PhaseSettings) -> list[float]:
    """rms phase (rad) of the lambda/50 and lambda/16 surfaces of sec. 6."""
    return [
        phase_aperture.surface_to_phase_rms(r, settings.surface_path_factor)
        for r in settings.surface_rms_over_wavelength
    ]


# --------------------------------------------------------------------------------------------
# Table I
# --------------------------------------------------------------------------------------------


def table_one(settings: PhaseSettings) -> list[dict]:
    rows = []
    for p in settings.table_illumination_p:
        r = phase_aperture.table_one_row(
            p, settings.radial_nodes, settings.zero_search_u_max, settings.zero_search_step
        )
        rows.append(
            {
                "p": p,
                "gain_factor": r.gain_factor,
                "half_power_width_lambda_over_d": r.half_power_width_lambda_over_d,
                "first_zero_lambda_over_d": r.first_zero_lambda_over_d,
                "first_sidelobe_db": r.first_sidelobe_db,
                "half_power_u": r.half_power_u,
                "first_zero_u": r.first_zero_u,
                "second_zero_u": r.second_zero_u,
                "first_sidelobe_u": r.first_sidelobe_u,
            }
        )
    return rows


def half_power_width_search(settings: PhaseSettings) -> list[dict]:
    """Table I's half-power widths (lambda/D) under each plausible way of working them out.

    The exact half-power point; the width read 3 dB down (``hpw_search_level_db``); the
    half-power point read from a table of the pattern at steps of ``hpw_search_table_step_u``
    in u, at its nearest entry and by linear interpolation. Rows: formulation (``exact``,
    ``level``, ``table_nearest``, ``table_interpolated``), p, width.
    """
    level = 10.0 ** (-settings.hpw_search_level_db / 10.0)
    step = settings.hpw_search_table_step_u
    n_rho = settings.radial_nodes
    args = (n_rho, settings.zero_search_u_max, settings.zero_search_step)
    rows = []
    for p in settings.table_illumination_p:
        u = {
            "exact": phase_aperture.table_one_row(p, *args).half_power_u,
            "level": phase_aperture.table_one_row(p, *args, half_power_level=level).half_power_u,
            "table_nearest": phase_aperture.tabulated_half_power_u(p, step, n_rho),
            "table_interpolated": phase_aperture.tabulated_half_power_u(
                p, step, n_rho, interpolate=True
            ),
        }
        rows.extend(
            {"formulation": name, "p": p, "width_lambda_over_d": 2.0 * value / np.pi}
            for name, value in u.items()
        )
    return rows


def sidelobe_position(settings: PhaseSettings, p: int) -> float:
    """u of the error-free first side-lobe peak of the (1-rho^2)^p taper."""
    r = phase_aperture.table_one_row(
        p, settings.radial_nodes, settings.zero_search_u_max, settings.zero_search_step
    )
    return r.first_sidelobe_u


def sidelobe_window(settings: PhaseSettings, p: int) -> tuple[float, float]:
    r = phase_aperture.table_one_row(
        p, settings.radial_nodes, settings.zero_search_u_max, settings.zero_search_step
    )
    return r.first_zero_u, r.second_zero_u


# --------------------------------------------------------------------------------------------
# Figures 2-6: patterns by the expansion and by direct integration
# --------------------------------------------------------------------------------------------


def pattern_curves(settings: PhaseSettings) -> list[dict]:
    """Rows (figure, case, rms_rad, method, u, gain) for the Figure 2-6 patterns at phi = 0."""
    u = np.linspace(0.0, settings.pattern_u_max, settings.pattern_points)
    study = cases(settings)
    n_rho = settings.radial_nodes
    plan = [
        ("fig2", "linear_uniform", settings.expansion_rms_rad),
        ("fig3", "linear_quadratic", settings.expansion_rms_rad),
        ("fig4", "quadratic_quadratic", settings.expansion_rms_rad),
        ("fig5", "spherical", settings.spherical_rms_rad),
        ("fig6", "scallop", settings.scallop_rms_rad),
    ]
    rows = []
    for figure, name, levels in plan:
        case = study[name]
        grid = grid_for(settings, case)
        for rms in [0.0, *levels]:
            curves = {
                "direct": case.gain(rms, u, 0.0, grid),
                "expansion": phase_aperture.expansion_gain(case, rms, u, 0.0, n_rho),
            }
            if name == "scallop":
                curves["large_n_limit"] = np.abs(phase_aperture.scallop_field(rms, u)) ** 2
            for method, gain in curves.items():
                rows += [
                    {
                        "figure": figure,
                        "case": name,
                        "rms_rad": rms,
                        "method": method,
                        "u": x,
                        "gain": g,
                    }
                    for x, g in zip(u, gain, strict=False)
                ]
    return rows


def expansion_accuracy(settings: PhaseSettings) -> list[dict]:
    """How far the small-error expansion is from direct integration, per case and rms: on-axis
    gain, and the level at the error-free first side-lobe peak relative to the main lobe."""
    study = cases(settings)
    rows = []
    levels = sorted(set(settings.expansion_rms_rad) | set(surface_phases(settings)))
    for name, case in study.items():
        grid = grid_for(settings, case)
        u = np.array([0.0, sidelobe_position(settings, case.illumination_p)])
        for rms in levels:
            direct = case.gain(rms, u, 0.0, grid)
            expansion = phase_aperture.expansion_gain(case, rms, u, 0.0, settings.radial_nodes)
            rows.append(
                {
                    "case": name,
                    "rms_rad": rms,
                    "axis_gain_direct": direct[0],
                    "axis_gain_expansion": expansion[0],
                    "axis_error_pct": 100.0 * (expansion[0] / direct[0] - 1.0),
                    "sidelobe_u": u[1],
                    "sidelobe_direct_db": _db_ratio(direct[1], direct[0]),
                    "sidelobe_expansion_db": _db_ratio(expansion[1], expansion[0]),
                }
            )
    return rows


def _db_ratio(value: float, reference: float) -> float:
    """10 log10(value/reference), NaN where the expansion has gone non-physical (<= 0)."""
    if value <= 0 or reference <= 0:
        return float("nan")
    return float(10 * np.log10(value / reference))


def mainlobe_curves(settings: PhaseSettings) -> list[dict]:
    """Main-lobe gain relative to the error-free taper, against rms phase error."""
    rms = np.linspace(0.0, settings.gain_curve_rms_max_rad, settings.gain_curve_points)
    n = settings.array_elements_per_side
    curves = {
        "ruze_random": np.exp(-(rms**2)),
        "spencer_one_minus": 1.0 - rms**2,
        "square_array_random": phase_array.random_mainlobe_gain(n, rms),
        "scallop_eq52": phase_aperture.eq52_gain(rms),
        "checkerboard_eq75": phase_array.checkerboard_mainlobe_gain(rms),
    }
    for name, case in cases(settings).items():
        grid = grid_for(settings, case)
        ideal = phase_aperture.gain_factor(case.illumination_p, settings.radial_nodes)
        curves[f"exact_{name}"] = np.array(
            [case.gain(r, np.array([0.0]), 0.0, grid)[0] / ideal for r in rms]
        )
    return [
        {"curve": name, "rms_rad": r, "gain": g}
        for name, values in curves.items()
        for r, g in zip(rms, values, strict=False)
    ]


def relative_half_power_u(
    case: phase_aperture.ErrorCase, rms: float, grid: phase_aperture.Grid, u_hi: float
) -> float:
    axis = case.gain(rms, np.array([0.0]), 0.0, grid)[0]
    fn = lambda x: case.gain(rms, np.array([x]), 0.0, grid)[0] / axis - 0.5  # noqa: E731
    try:
        return float(optimize.brentq(fn, 1e-6, u_hi, xtol=1e-10))
    except ValueError as exc:
        raise SolverError(
            f"relative_half_power_u: no half-power point below u={u_hi} for {case.name}, rms={rms}"
        ) from exc


def surface_losses(settings: PhaseSettings) -> list[dict]:
    """Main-lobe gain, loss and beam broadening at the lambda/50 and lambda/16 surfaces."""
    rows = []
    study = cases(settings)
    for ratio, rms in zip(
        settings.surface_rms_over_wavelength, surface_phases(settings), strict=False
    ):
        ruze = float(np.exp(-(rms**2)))
        for name, case in study.items():
            grid = grid_for(settings, case)
            ideal = phase_aperture.gain_factor(case.illumination_p, settings.radial_nodes)
            exact = case.gain(rms, np.array([0.0]), 0.0, grid)[0] / ideal
            zero = sidelobe_window(settings, case.illumination_p)[0]
            hp0 = relative_half_power_u(case, 0.0, grid, zero)
            hp = relative_half_power_u(case, rms, grid, zero)
            rows.append(
                {
                    "surface_rms_over_lambda": ratio,
                    "rms_rad": rms,
                    "case": name,
                    "gain_exact": exact,
                    "loss_exact_pct": 100 * (1 - exact),
                    "gain_ruze": ruze,
                    "gain_spencer": 1 - rms**2,
                    "ruze_error_pct": 100 * (ruze / exact - 1),
                    "spencer_error_pct": 100 * ((1 - rms**2) / exact - 1),
                    "beam_broadening_pct": 100 * (hp / hp0 - 1),
                }
            )
    return rows


def sidelobe_curves(settings: PhaseSettings) -> list[dict]:
    """Relative side-lobe increment (Eq. 66 sense) against rms phase error, per error type."""
    rms = np.linspace(0.0, settings.gain_curve_rms_max_rad, settings.sidelobe_curve_points + 1)[1:]
    rows = []
    for name, case in cases(settings).items():
        grid = grid_for(settings, case)
        u_sl = sidelobe_position(settings, case.illumination_p)
        for r in rms:
            rows.append(
                {
                    "curve": f"exact_{name}",
                    "kind": "overall" if name != "scallop" else "scallop",
                    "rms_rad": r,
                    "increment": phase_aperture.sidelobe_increment(case, r, 0.0, u_sl, grid),
                }
            )
    n = settings.array_elements_per_side
    n_local = 1.0 / np.sqrt(settings.local_error_area_ratio)
    x_lobe = first_sidelobe_x()
    dense = np.linspace(0.0, settings.gain_curve_rms_max_rad, settings.gain_curve_points)[1:]
    analytic = {
        ("grating_eq85", "overall"): phase_array.checkerboard_grating_increment_limit(dense),
        ("checkerboard_first_eq79", "local"): phase_array.checkerboard_first_sidelobe_approx(
            n, dense
        ),
        ("random_local_eq68", "local"): phase_array.random_sidelobe_increment_approx(
            n_local, dense
        ),
        ("random_local_eq67", "local"): np.array(
            [
                phase_array.random_sidelobe_increment(
                    np.array([x_lobe]), np.array([0.0]), n_local, r
                )[0]
                for r in dense
            ]
        ),
    }
    for (name, kind), values in analytic.items():
        rows += [
            {"curve": name, "kind": kind, "rms_rad": r, "increment": v}
            for r, v in zip(dense, values, strict=False)
        ]
    return rows


def surface_requirements(settings: PhaseSettings, limits: RequirementLimits) -> list[dict]:
    """Largest surface rms (in wavelengths) meeting each gain-loss and side-lobe requirement.

    Exact main-lobe gain and side-lobe increment (direct integration) inverted by Brent's method
    on rms phase in (0, gain_curve_rms_max_rad]; NaN where the requirement is not reached there.
    """
    per_phase = 1.0 / (2.0 * np.pi * settings.surface_path_factor)
    top = settings.gain_curve_rms_max_rad
    rows = []

    def invert(fn, target):
        lo, hi = 1e-4, top
        if (fn(lo) - target) * (fn(hi) - target) > 0:
            return float("nan")
        return float(optimize.brentq(lambda r: fn(r) - target, lo, hi, xtol=1e-4))

    for name, case in cases(settings).items():
        grid = grid_for(settings, case)
        ideal = phase_aperture.gain_factor(case.illumination_p, settings.radial_nodes)
        row = {"case": name}
        for loss_db in limits.gain_loss_db:
            rms = invert(
                lambda r, case=case, grid=grid, ideal=ideal: (
                    -10 * np.log10(case.gain(r, np.array([0.0]), 0.0, grid)[0] / ideal)
                ),
                loss_db,
            )
            row[f"loss_{loss_db:g}_db"] = rms * per_phase
        u_sl = sidelobe_position(settings, case.illumination_p)
        target = 10 ** (-limits.sidelobe_db / 10)
        rms = invert(
            lambda r, case=case, grid=grid, u_sl=u_sl: phase_aperture.sidelobe_increment(
                case, r, 0.0, u_sl, grid
            ),
            target,
        )
        row["sidelobe"] = rms * per_phase
        rows.append(row)
    # random errors: Ruze's e^{-rms^2}, and Eq. 67 for local errors of the configured area
    n_local = 1.0 / np.sqrt(settings.local_error_area_ratio)
    x = np.array([first_sidelobe_x()])
    row = {"case": "random"}
    for loss_db in limits.gain_loss_db:
        row[f"loss_{loss_db:g}_db"] = np.sqrt(loss_db * np.log(10) / 10) * per_phase
    rms = invert(
        lambda r: phase_array.random_sidelobe_increment(x, 0 * x, n_local, r)[0],
        10 ** (-limits.sidelobe_db / 10),
    )
    row["sidelobe"] = rms * per_phase
    rows.append(row)
    return rows


def first_sidelobe_x(order: int = 1) -> float:
    """Side-lobe peak `order` of (sin X / X)^2: the positive roots of tan X = X."""
    lo = order * np.pi + 0.1
    return float(optimize.brentq(lambda x: np.tan(x) - x, lo, (order + 0.5) * np.pi - 1e-9))


def overall_sidelobe_at(settings: PhaseSettings, rms: float) -> dict[str, float]:
    """Side-lobe increment (linear) of every overall error type at one rms phase."""
    out = {}
    for name, case in cases(settings).items():
        u_sl = sidelobe_position(settings, case.illumination_p)
        out[name] = phase_aperture.sidelobe_increment(
            case, rms, 0.0, u_sl, grid_for(settings, case)
        )
    out["grating_eq85"] = float(phase_array.checkerboard_grating_increment_limit(rms))
    return out


def local_sidelobe_at(settings: PhaseSettings, rms: float) -> dict[str, float]:
    n_local = 1.0 / np.sqrt(settings.local_error_area_ratio)
    x = first_sidelobe_x()
    return {
        "eq67": float(
            phase_array.random_sidelobe_increment(np.array([x]), np.array([0.0]), n_local, rms)[0]
        ),
        "eq68": float(phase_array.random_sidelobe_increment_approx(n_local, rms)),
        "n_equivalent": float(n_local),
        "x_sidelobe": x,
    }


def spherical_eq37_check(settings: PhaseSettings) -> list[dict]:
    """Eq. (37)'s rms phase and the Eq. (36) rho^4 model against the exact path error."""
    grid = phase_aperture.Grid(settings.radial_nodes, 16, settings.harmonic_tol)
    case = cases(settings)["spherical"]
    taper = case.taper()
    ideal = phase_aperture.gain_factor(case.illumination_p, settings.radial_nodes)
    d_over_lambda = settings.spherical_diameter_over_wavelength
    rows = []
    for f_over_d in settings.spherical_focal_ratio:
        approx = phase_aperture.eq37_rms(f_over_d, d_over_lambda)

        def exact_phase(rho, phi, f_over_d=f_over_d):
            return phase_aperture.spherical_path_phase(rho, f_over_d, d_over_lambda) + 0.0 * phi

        exact = phase_aperture.weighted_rms(taper, exact_phase, grid)
        axis = np.array([0.0])
        rows.append(
            {
                "f_over_d": f_over_d,
                "d_over_lambda": d_over_lambda,
                "rms_eq37_rad": approx,
                "rms_exact_rad": exact,
                "rms_ratio": exact / approx,
                "gain_eq36_eq37": case.gain(approx, axis, 0.0, grid)[0] / ideal,
                "gain_exact_path": phase_aperture.direct_gain(taper, exact_phase, axis, 0.0, grid)[
                    0
                ]
                / ideal,
            }
        )
    return rows


# --------------------------------------------------------------------------------------------
# Square array, Figures 7-8 and the checks of Eqs. 64 and 74
# --------------------------------------------------------------------------------------------


def array_curves(settings: PhaseSettings) -> list[dict]:
    n = settings.array_elements_per_side
    u = np.linspace(0.0, settings.array_pattern_u_max, settings.pattern_points * 2 + 1)
    rows = []
    for label, phi in (("phi0", 0.0), ("phi45", np.pi / 4)):
        x, y = phase_array.direction(u, phi)
        p0 = phase_array.uniform_pattern(x, y)
        direct = phase_array.array_pattern(np.ones((n, n)), np.zeros((n, n)), x, y)
        rows += [
            {"figure": "fig7", "cut": label, "delta_rad": 0.0, "method": "eq61", "u": a, "power": b}
            for a, b in zip(u, p0, strict=False)
        ]
        rows += [
            {
                "figure": "fig7",
                "cut": label,
                "delta_rad": 0.0,
                "method": "array_sum",
                "u": a,
                "power": b,
            }
            for a, b in zip(u, direct, strict=False)
        ]
    x, y = phase_array.direction(u, np.pi / 4)
    for delta in settings.checkerboard_phase_rad:
        closed = phase_array.checkerboard_pattern(x, y, n, delta)
        direct = phase_array.array_pattern(
            np.ones((n, n)), phase_array.checkerboard_phases(n, delta), x, y
        )
        rows += [
            {
                "figure": "fig8",
                "cut": "phi45",
                "delta_rad": delta,
                "method": "eq74",
                "u": a,
                "power": b,
            }
            for a, b in zip(u, closed, strict=False)
        ]
        rows += [
            {
                "figure": "fig8",
                "cut": "phi45",
                "delta_rad": delta,
                "method": "array_sum",
                "u": a,
                "power": b,
            }
            for a, b in zip(u, direct, strict=False)
        ]
    # random element phases: Eq. 64 against the Monte Carlo mean of the array sum (phi = 0)
    sigma = settings.random_phase_rms_rad
    x, y = phase_array.direction(u, 0.0)
    mc = phase_array.monte_carlo_random_array(
        x, y, n, sigma, settings.random_trials, np.random.default_rng(settings.random_seed)
    )
    curves = {
        "eq64": phase_array.random_expected_pattern(x, y, n, sigma),
        "monte_carlo": mc.mean,
        "monte_carlo_standard_error": mc.standard_error,
    }
    for method, values in curves.items():
        rows += [
            {
                "figure": "random",
                "cut": "phi0",
                "delta_rad": sigma,
                "method": method,
                "u": a,
                "power": b,
            }
            for a, b in zip(u, values, strict=True)
        ]
    return rows


def array_checks(settings: PhaseSettings) -> dict:
    """Closed forms of sec. 5 against the direct array sum and a Monte Carlo expectation."""
    n = settings.array_elements_per_side
    u = np.linspace(0.0, settings.array_pattern_u_max, settings.pattern_points * 2 + 1)
    worst = 0.0
    for phi in (0.0, np.pi / 8, np.pi / 4):
        x, y = phase_array.direction(u, phi)
        for delta in settings.checkerboard_phase_rad:
            closed = phase_array.checkerboard_pattern(x, y, n, delta)
            direct = phase_array.array_pattern(
                np.ones((n, n)), phase_array.checkerboard_phases(n, delta), x, y
            )
            worst = max(worst, float(np.max(np.abs(closed - direct))))
    xg = n * np.pi / 2
    grating = []
    for delta in settings.checkerboard_phase_rad:
        direct = phase_array.array_pattern(
            np.ones((n, n)),
            phase_array.checkerboard_phases(n, delta),
            np.array([xg]),
            np.array([xg]),
        )[0]
        grating.append(
            {
                "delta_rad": delta,
                "direct": float(direct / np.cos(delta) ** 2 - phase_array.uniform_pattern(xg, xg)),
                "limit": float(phase_array.checkerboard_grating_increment_limit(delta)),
            }
        )
    # Eq. (84) along tan(phi) = 1/2, where printed and corrected forms part company
    t = 0.5
    eq84 = []
    for delta in settings.checkerboard_phase_rad:
        direct = phase_array.array_pattern(
            np.ones((n, n)),
            phase_array.checkerboard_phases(n, delta),
            np.array([xg]),
            np.array([xg * t]),
        )[0]
        common = (
            16
            * np.sin(n * np.pi / 2 * t) ** 2
            * np.tan(np.pi / 2 * t) ** 2
            * np.tan(delta) ** 2
            / (n**2 * np.pi**4)
        )
        eq84.append(
            {
                "delta_rad": delta,
                "direct": float(
                    direct / np.cos(delta) ** 2 - phase_array.uniform_pattern(xg, xg * t)
                ),
                "corrected": float(common / t**2),
                "printed": float(common / np.tan(delta) ** 2),
            }
        )
    rng = np.random.default_rng(settings.random_seed)
    sigma = settings.random_phase_rms_rad
    x_lobe = first_sidelobe_x()
    u_mc = np.array([0.0, np.pi / 2, np.pi, x_lobe, 2 * np.pi, first_sidelobe_x(2), 3 * np.pi])
    x, y = phase_array.direction(u_mc, 0.0)
    mc = phase_array.monte_carlo_random_array(x, y, n, sigma, settings.random_trials, rng)
    expected = phase_array.random_expected_pattern(x, y, n, sigma)
    monte_carlo = [
        {
            "u": float(a),
            "monte_carlo": float(m),
            "standard_error": float(s),
            "eq64": float(e),
            "z_score": float((m - e) / s),
        }
        for a, m, s, e in zip(u_mc, mc.mean, mc.standard_error, expected, strict=False)
    ]
    return {
        "checkerboard_max_abs_difference": worst,
        "grating": grating,
        "eq84": eq84,
        "eq84_tan_phi": t,
        "monte_carlo": monte_carlo,
        "monte_carlo_trials": mc.trials,
        "sigma_rad": sigma,
        "elements_per_side": n,
        "eq68_printed_sign": float((np.exp(-(sigma**2)) - 1.0) / n**2),
        "eq68_corrected": float(phase_array.random_sidelobe_increment_approx(n, sigma)),
        "eq67_exact": float(
            phase_array.random_sidelobe_increment(np.array([x_lobe]), np.array([0.0]), n, sigma)[0]
        ),
        "x_sidelobe": x_lobe,
    }


def distribution_check(sigma: float) -> dict[str, float]:
    """|<e^{i delta}>|^2 for a Gaussian and for a uniform distribution of the same rms."""
    half_width = np.sqrt(3.0) * sigma
    return {
        "gaussian": float(np.exp(-(sigma**2))),
        "uniform": float(np.sinc(half_width / np.pi) ** 2),
    }


# --------------------------------------------------------------------------------------------
# Ruze's correlated random errors (beyond the source)
# --------------------------------------------------------------------------------------------


def ruze_study(settings: PhaseSettings) -> list[dict]:
    """Per (c/D, rms) and u: Ruze's formula, the exact expectation for the sampled aperture,
    and the Monte Carlo mean that checks the latter."""
    u = np.linspace(0.0, settings.ruze_u_max, settings.ruze_points)
    rng = np.random.default_rng(settings.ruze_seed)
    rows = []
    for c in settings.ruze_c_over_d:
        for sigma in settings.ruze_rms_rad:
            mc = phase_random.monte_carlo_correlated(
                u, sigma, c, settings.ruze_grid, settings.ruze_trials, rng
            )
            ruze = phase_random.ruze_expected_gain(u, sigma, c)
            exact = phase_random.exact_expected_gain(u, sigma, c, settings.ruze_grid)
            loss = np.exp(-(sigma**2))
            for i in range(u.size):
                rows.append(
                    {
                        "c_over_d": c,
                        "rms_rad": sigma,
                        "u": u[i],
                        "monte_carlo": mc.mean_gain[i],
                        "standard_error": mc.standard_error[i],
                        "ruze": ruze[i],
                        "exact": exact[i],
                        # scattered parts: the total less e^{-sigma^2} x its own error-free pattern
                        "ruze_scattered": ruze[i]
                        - loss * (2.0 * phase_aperture.j1_over_u(u[i])) ** 2,
                        "exact_scattered": exact[i] - loss * mc.error_free_gain[i],
                        "error_free_sampled": mc.error_free_gain[i],
                        "sampled_rms_rad": mc.sampled_rms,
                    }
                )
    return rows


def ruze_summary(rows: list[dict], wide_angle_u: float) -> list[dict]:
    """On-axis values and wide-angle agreement for each (c/D, rms) of `ruze_study`."""
    out = []
    keys = sorted({(r["c_over_d"], r["rms_rad"]) for r in rows})
    for c, sigma in keys:
        group = [r for r in rows if r["c_over_d"] == c and r["rms_rad"] == sigma]
        axis = next(r for r in group if r["u"] == 0.0)
        wide = [r for r in group if r["u"] >= wide_angle_u]
        z = np.array([(r["monte_carlo"] - r["exact"]) / r["standard_error"] for r in group])
        ratio = np.array([r["exact_scattered"] / r["ruze_scattered"] for r in wide])
        out.append(
            {
                "c_over_d": c,
                "rms_rad": sigma,
                "axis_monte_carlo": axis["monte_carlo"],
                "axis_standard_error": axis["standard_error"],
                "axis_exact": axis["exact"],
                "axis_ruze": axis["ruze"],
                "wide_scattered_ratio_min": float(ratio.min()),
                "wide_scattered_ratio_max": float(ratio.max()),
                "monte_carlo_rms_z": float(np.sqrt(np.mean(z**2))),
            }
        )
    return out


# --------------------------------------------------------------------------------------------
# Evidence for the printed-equation findings
# --------------------------------------------------------------------------------------------


def equation_checks(settings: PhaseSettings) -> dict:
    """Printed against corrected closed forms, each against direct integration."""
    n_rho = settings.radial_nodes
    grid = phase_aperture.Grid(n_rho, settings.azimuth_nodes, settings.harmonic_tol)
    rms = min(settings.expansion_rms_rad)
    out: dict = {"rms_rad": rms}

    # Eq. 35: side-lobe peak of the quadratic error (first side-lobe window of the p = 1 taper)
    window = sidelobe_window(settings, 1)
    peak = {
        "direct": phase_aperture.sidelobe_peak(
            lambda x: phase_aperture.EQ35_CASE.gain(rms, x, 0.0, grid),
            window,
            settings.sidelobe_window_points,
        ),
        "corrected": phase_aperture.sidelobe_peak(
            lambda x: phase_aperture.eq35_gain(rms, x, 2.0, n_rho),
            window,
            settings.sidelobe_window_points,
        ),
        "printed": phase_aperture.sidelobe_peak(
            lambda x: phase_aperture.eq35_gain(rms, x, 1.0, n_rho),
            window,
            settings.sidelobe_window_points,
        ),
    }
    out["eq35"] = {k: {"u": v[0], "gain": v[1]} for k, v in peak.items()}
    out["eq35"]["error_free"] = float(
        phase_aperture.eq35_gain(0.0, np.array([peak["direct"][0]]), 2.0, n_rho)[0]
    )

    # Eq. 35's error shape: text says cos(phi'), Eq. 32 needs cos(2 phi')
    cos1 = phase_aperture.ErrorCase("eq35_cos1", 1, 2, 1)
    u_probe = np.array([peak["direct"][0]])
    out["eq35_azimuth"] = {
        "u": float(u_probe[0]),
        "cos2_direct": float(phase_aperture.EQ35_CASE.gain(rms, u_probe, 0.0, grid)[0]),
        "cos1_direct": float(cos1.gain(rms, u_probe, 0.0, grid)[0]),
        "eq35_corrected": float(phase_aperture.eq35_gain(rms, u_probe, 2.0, n_rho)[0]),
    }

    # Eq. 29's last harmonic (cos n phi printed, cos 2n phi needed), seen at phi = pi/8
    phi = np.pi / 8
    u_probe = np.array([3.0])
    out["eq29"] = {
        "phi_rad": phi,
        "u": 3.0,
        "direct": float(phase_aperture.EQ31_CASE.gain(rms, u_probe, phi, grid)[0]),
        "eq31": float(phase_aperture.eq31_gain(rms, u_probe, phi, n_rho)[0]),
        "printed_harmonic": float(
            phase_aperture.expansion_gain(
                phase_aperture.EQ31_CASE, rms, u_probe, phi, n_rho, second_harmonic=2
            )[0]
        ),
    }

    # Eqs. 51-53: the large-n scallop limit
    s = max(settings.scallop_rms_rad)
    scallop = phase_aperture.scallop_case(settings.scallop_order)
    sgrid = phase_aperture.Grid(n_rho, settings.scallop_azimuth_nodes, settings.harmonic_tol)
    u_probe = np.array([0.0, 3.0, 7.0])
    out["eq51"] = {
        "rms_rad": s,
        "u": u_probe.tolist(),
        "direct_n": float(settings.scallop_order),
        "direct": scallop.gain(s, u_probe, 0.0, sgrid).tolist(),
        "corrected": phase_aperture.eq51_gain(s, u_probe, 4.0).tolist(),
        "printed": phase_aperture.eq51_gain(s, u_probe, 2.0).tolist(),
        "eq52": float(phase_aperture.eq52_gain(s)),
    }
    out["eq53"] = {
        "rms_rad": s,
        "u": u_probe.tolist(),
        "printed": phase_aperture.eq53_ratio_as_printed(s, u_probe + 1e-9).tolist(),
        "corrected": phase_aperture.eq53_ratio_corrected(s, u_probe + 1e-9).tolist(),
        "direct": (
            scallop.gain(s, u_probe, 0.0, sgrid) / scallop.gain(s, np.array([0.0]), 0.0, sgrid)[0]
        ).tolist(),
    }
    # On-axis gain of the linear cos(2 phi') error equals Eq. 52 for every rms (n-independent)
    levels = np.array(settings.scallop_rms_rad)
    lin = phase_aperture.EQ26_CASE
    out["axis_equivalence"] = {
        "rms_rad": levels.tolist(),
        "linear_cos2_direct": [float(lin.gain(r, np.array([0.0]), 0.0, grid)[0]) for r in levels],
        "eq52": phase_aperture.eq52_gain(levels).tolist(),
    }
    # Table I formula of the gain factor, (2p+1)/(p+1)^2, against the quadrature
    out["gain_formula"] = [
        {
            "p": p,
            "quadrature": phase_aperture.gain_factor(p, n_rho),
            "formula": (2 * p + 1) / (p + 1) ** 2,
        }
        for p in settings.table_illumination_p
    ]
    # Error-shape normalisations of Eqs. 26-36, from the weighted rms
    out["amplitudes"] = {name: c.amplitude(1.0, n_rho) for name, c in cases(settings).items()}
    out["bessel_series_max_difference"] = float(
        max(
            np.max(
                np.abs(
                    phase_aperture.bessel_moment(k, n, np.linspace(0, 20, 41), n_rho)
                    - phase_aperture.bessel_moment_series(k, n, np.linspace(0, 20, 41))
                )
            )
            for k in (2, 3, 4, 5, 7)
            for n in (0, 1, 2, 4)
        )
    )
    out["limits_eq21"] = {
        "F0": float(phase_aperture.bessel_moment(2, 0, np.array([0.0]), n_rho)[0]),
        "G0": float(phase_aperture.bessel_moment(3, 0, np.array([0.0]), n_rho)[0]),
    }
    # Eqs. 82-83: the limit of sin X / cos(X/N) at X/N -> pi/2 (printed with cos^2 and
    # N(-1)^(N/2)); evaluated just below the grating lobe
    n = settings.array_elements_per_side
    x = n * (np.pi / 2 - 1e-7)
    out["eq82"] = {
        "elements_per_side": n,
        "ratio_cos": float(np.sin(x) / np.cos(x / n)),
        "ratio_cos_squared": float(np.sin(x) / np.cos(x / n) ** 2),
        "printed_limit": float(n * (-1.0) ** (n // 2)),
    }
    out["eta_quadratic_eq30"] = phase_aperture.taper_efficiency(
        phase_aperture.illumination(1), n_rho
    )
    out["bessel_j1_zero"] = float(special.jn_zeros(1, 1)[0])
    return out
