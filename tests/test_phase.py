"""Stage `phase` (seed 003 ch. 2): library against published values and analytic limits."""

import itertools
import math

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import optimize, special

from lss import phase_aperture as pa
from lss import phase_array as ar
from lss import phase_random as pr
from lss import phase_study as ps
from lss.errors import SolverError
from pipeline.scoring import rounds_to_printed
from studies import phase as study
from tests.published import published
from tests.workflow_util import ROOT

PUB = published("phase")
GRID = pa.Grid(48, 128, 1e-10)


@pytest.fixture(scope="module")
def block():
    with open(ROOT / "config" / "config.yaml", encoding="utf-8") as handle:
        return yaml.safe_load(handle)["phase"]


@pytest.fixture(scope="module")
def cfg(block):
    """The study's typed settings at the shipped configuration."""
    return study.settings_from_block(block)


# ---------------------------------------------------------------------------------------------
# Table I
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("p", [0, 1, 2, 3, 4])
def test_table_one_against_published(p):
    row = pa.table_one_row(p, 48)
    assert isinstance(row.gain_factor, float)
    assert rounds_to_printed(row.gain_factor, PUB[f"t1-gain-p{p}"]["published"])
    assert rounds_to_printed(row.first_zero_lambda_over_d, PUB[f"t1-zero-p{p}"]["published"])
    if p <= 2:
        assert rounds_to_printed(row.first_sidelobe_db, PUB[f"t1-sl-p{p}"]["published"])
    hpw = row.half_power_width_lambda_over_d
    if p == 0:
        # the source truncates 1.029 to 1.02 (ledger phase-table1-hpw-p0)
        assert not rounds_to_printed(hpw, PUB["t1-hpw-p0"]["published"])
        assert math.floor(100 * hpw) / 100 == PUB["t1-hpw-p0"]["value"]
    else:
        assert rounds_to_printed(hpw, PUB[f"t1-hpw-p{p}"]["published"])


@pytest.mark.parametrize("level", [0.5, 10**-0.3, 0.25])
def test_beam_width_at_a_power_level_is_the_airy_crossing(level):
    # uniform aperture: the power pattern is (2 J1(u)/u)^2
    u = optimize.brentq(lambda x: (2 * special.j1(x) / x) ** 2 - level, 0.1, 3.8, xtol=1e-14)
    row = pa.table_one_row(0, 48, half_power_level=level)
    assert row.half_power_u == pytest.approx(u, rel=1e-10)


@pytest.mark.parametrize("p", [0, 2, 4])
def test_tabulated_half_power_point(p):
    exact = pa.table_one_row(p, 48).half_power_u
    for step in (0.1, 0.05):
        nearest = pa.tabulated_half_power_u(p, step, 48)
        assert abs(nearest - exact) <= step / 2 + 1e-12
        assert nearest / step == pytest.approx(round(nearest / step), abs=1e-9)
    # linear interpolation: the crossing moves by at most step^2/8 |g''|/|g'|, and near the
    # half-power point (close to the pattern's inflection) |g''| < |g'|
    for step in (0.1, 0.05):
        interpolated = pa.tabulated_half_power_u(p, step, 48, interpolate=True)
        assert abs(interpolated - exact) < step**2 / 8


def test_no_searched_formulation_gives_the_whole_printed_width_column(cfg):
    rows = ps.half_power_width_search(cfg)
    names = {r["formulation"] for r in rows}
    assert len(names) == 4
    for name in names:
        widths = {r["p"]: r["width_lambda_over_d"] for r in rows if r["formulation"] == name}
        rounded = all(
            rounds_to_printed(w, PUB[f"t1-hpw-p{p}"]["published"]) for p, w in widths.items()
        )
        cut = all(
            math.floor(100 * w) / 100 == PUB[f"t1-hpw-p{p}"]["value"] for p, w in widths.items()
        )
        assert not rounded and not cut, name


@pytest.mark.parametrize("p", [0, 1, 2, 3, 4])
def test_table_one_zeros_are_bessel_zeros(p):
    # Eq. 9: the pattern is J_{p+1}(u)/u^{p+1}, so its zeros are those of J_{p+1}
    row = pa.table_one_row(p, 48)
    z1, z2 = special.jn_zeros(p + 1, 2)
    assert row.first_zero_u == pytest.approx(z1, rel=1e-10)
    assert row.second_zero_u == pytest.approx(z2, rel=1e-10)


def test_blank_table_entries_continue_the_trend():
    levels = [pa.table_one_row(p, 48).first_sidelobe_db for p in range(5)]
    assert all(b > a + 4 for a, b in itertools.pairwise(levels))


@given(st.integers(min_value=0, max_value=8))
def test_gain_factor_formula(p):
    assert pa.gain_factor(p, 48) == pytest.approx((2 * p + 1) / (p + 1) ** 2, rel=1e-12)


@settings(max_examples=25, deadline=None)
@given(st.integers(min_value=0, max_value=4), st.floats(min_value=0.01, max_value=25.0))
def test_error_free_field_is_the_lambda_function(p, u):
    # Eq. 9 with the Eq. 10 normalisation: e(u) = 2^(p+1) (p+1)! J_{p+1}(u) / u^(p+1)
    f = pa.illumination(p)
    e = pa.far_field(f, lambda r, t: 0 * r * t, np.array([u]), 0.0, pa.Grid(48, 32))[0]
    expected = 2 ** (p + 1) * math.factorial(p + 1) * special.jv(p + 1, u) / u ** (p + 1)
    assert e.real == pytest.approx(expected, abs=1e-12)
    assert abs(e.imag) < 1e-13


# ---------------------------------------------------------------------------------------------
# Direct integration, error normalisations, expansions (Eqs. 10-43)
# ---------------------------------------------------------------------------------------------


def brute_force_field(f, delta, u, phi, n_rho=60, n_phi=240):
    rho, w = pa.radial_nodes(n_rho)
    t = 2 * np.pi * np.arange(n_phi) / n_phi
    integrand = f(rho)[:, None] * np.exp(
        1j * (delta(rho[:, None], t[None, :]) + u * rho[:, None] * np.cos(phi - t[None, :]))
    )
    return np.sum(integrand * (w * rho)[:, None]) * (2 * np.pi / n_phi) / np.pi


@pytest.mark.parametrize("u,phi", [(0.0, 0.0), (2.7, 0.3), (6.1, 1.1)])
def test_harmonic_far_field_equals_brute_force_quadrature(u, phi):
    case = pa.EQ31_CASE
    f, delta = case.taper(), case.phase(0.6)
    fast = pa.far_field(f, delta, np.array([u]), phi, GRID)[0]
    assert fast == pytest.approx(brute_force_field(f, delta, u, phi), abs=1e-12)


def test_error_amplitudes_are_the_printed_coefficients():
    # Eqs. 18/22, 27, 32 and 36: the coefficients that give the weighted rms of Eq. 13
    assert pa.EQ26_CASE.amplitude(1.0) == pytest.approx(2.0, rel=1e-12)
    assert pa.EQ31_CASE.amplitude(1.0) == pytest.approx(math.sqrt(6), rel=1e-12)
    assert pa.EQ35_CASE.amplitude(1.0) == pytest.approx(2 * math.sqrt(3), rel=1e-12)
    assert pa.SPHERICAL.amplitude(1.0) == pytest.approx(6 * math.sqrt(5 / 7), rel=1e-12)
    assert pa.SPHERICAL.shape_moments()[0] == pytest.approx(1 / 6, rel=1e-12)  # Eq. 36's 1/6


@pytest.mark.parametrize("case", [pa.EQ26_CASE, pa.EQ35_CASE, pa.SPHERICAL])
def test_weighted_rms_of_each_error_is_the_requested_rms(case):
    assert pa.weighted_rms(case.taper(), case.phase(0.37), GRID) == pytest.approx(0.37, rel=1e-10)


def test_eq21_limits_and_eq30_efficiency():
    assert pa.bessel_moment(2, 0, np.array([0.0]))[0] == pytest.approx(1 / 3, rel=1e-12)
    assert pa.bessel_moment(3, 0, np.array([0.0]))[0] == pytest.approx(1 / 4, rel=1e-12)
    assert pa.taper_efficiency(pa.illumination(1)) == pytest.approx(4 / 3, rel=1e-12)


def test_eq20_closed_forms_and_series():
    u = np.linspace(0.5, 20, 12)
    assert pa.bessel_moment(2, 1, u) == pytest.approx(special.jv(2, u) / u, abs=1e-13)
    assert pa.bessel_moment(3, 2, u) == pytest.approx(special.jv(3, u) / u, abs=1e-13)
    for k, n in [(2, 0), (3, 4), (5, 2), (7, 0)]:
        assert pa.bessel_moment_series(k, n, u) == pytest.approx(
            pa.bessel_moment(k, n, u), abs=1e-9
        )


@settings(max_examples=20, deadline=None)
@given(st.floats(0.0, 0.6), st.floats(0.0, 18.0), st.floats(0.0, 1.5))
def test_general_expansion_reproduces_eqs_26_and_31(rms, u, phi):
    u = np.array([u])
    assert pa.expansion_gain(pa.EQ26_CASE, rms, u, phi)[0] == pytest.approx(
        pa.eq26_gain(rms, u, phi)[0], abs=1e-13
    )
    assert pa.expansion_gain(pa.EQ31_CASE, rms, u, phi)[0] == pytest.approx(
        pa.eq31_gain(rms, u, phi)[0], abs=1e-13
    )


def test_eq35_needs_the_factor_two():
    u = np.linspace(0.0, 15.0, 31)
    general = pa.expansion_gain(pa.EQ35_CASE, 0.2, u, 0.0)
    assert pa.eq35_gain(0.2, u, 2.0) == pytest.approx(general, abs=1e-13)
    assert np.max(np.abs(pa.eq35_gain(0.2, u, 1.0) - general)) > 1e-4


@pytest.mark.parametrize("case", [pa.EQ26_CASE, pa.EQ31_CASE, pa.EQ35_CASE, pa.SPHERICAL])
def test_expansion_error_is_fourth_order(case):
    # the truncated |e|^2 drops O(rms^4): halving rms cuts the error about 16-fold
    u = np.array([0.0, 2.0, 6.3])
    errs = [
        np.max(np.abs(pa.expansion_gain(case, s, u, 0.0) - case.gain(s, u, 0.0, GRID)))
        for s in (0.1, 0.05)
    ]
    assert 10 < errs[0] / errs[1] < 20


def test_eq43_equals_direct_integration():
    u = np.linspace(0.0, 15.0, 16)
    for rms in (0.25, 1.0):
        assert pa.eq43_gain(rms, u) == pytest.approx(
            pa.SPHERICAL.gain(rms, u, 0.0, GRID), abs=1e-12
        )


def test_on_axis_gain_of_linear_errors_is_eq52_for_any_order():
    for n in (1, 2, 5, 16):
        case = pa.ErrorCase("lin", 0, 1, n)
        grid = pa.Grid(48, 512, 1e-10)
        for rms in (0.3, 0.9):
            assert case.gain(rms, np.array([0.0]), 0.0, grid)[0] == pytest.approx(
                pa.eq52_gain(rms), rel=1e-11
            )


def test_scallop_large_n_limit_eq50():
    case = pa.scallop_case(32)
    grid = pa.Grid(48, 1024, 1e-10)
    u = np.array([0.0, 1.0, 2.0, 4.0, 8.0])  # includes u = 2 rms (removable singularity)
    direct = case.gain(1.0, u, 0.0, grid)
    assert np.abs(pa.scallop_field(1.0, u)) ** 2 == pytest.approx(direct, rel=1e-9, abs=1e-14)
    away = [1, 3, 4]  # Eq. 51 itself is 0/0 at u = 2 rms
    assert pa.eq51_gain(1.0, u[away], 4.0) == pytest.approx(direct[away], rel=1e-9)
    # the printed Eq. 51 is four times Eq. 52 on axis
    assert pa.eq51_gain(0.5, np.array([1e-6]), 2.0)[0] == pytest.approx(
        4 * pa.eq52_gain(0.5), rel=1e-6
    )


def test_eq53_corrected_and_printed():
    u = np.array([1e-7, 3.0, 7.0])
    corrected = pa.eq53_ratio_corrected(0.6, u)
    ratio = (np.abs(pa.scallop_field(0.6, u)) ** 2) / pa.eq52_gain(0.6)
    assert corrected == pytest.approx(ratio, rel=1e-9)
    assert corrected[0] == pytest.approx(1.0, rel=1e-9)
    assert abs(pa.eq53_ratio_as_printed(0.6, u)[0] - 1.0) > 0.1


def test_coarse_azimuth_grid_raises():
    with pytest.raises(SolverError, match="azimuthal grid too coarse"):
        pa.scallop_case(16).gain(1.0, np.array([1.0]), 0.0, pa.Grid(32, 32))


def test_spherical_path_error_tends_to_eq37():
    # shallow dishes: the exact ray path tends to Eq. 36's shape and Eq. 37's rms
    grid = pa.Grid(48, 16)
    taper = pa.illumination(1)
    ratios = []
    for f_over_d in (0.5, 2.0, 10.0):
        exact = pa.weighted_rms(
            taper, lambda r, t, fd=f_over_d: pa.spherical_path_phase(r, fd, 300.0) + 0 * t, grid
        )
        ratios.append(exact / pa.eq37_rms(f_over_d, 300.0))
    assert ratios[0] < ratios[1] < ratios[2] < 1.0
    assert ratios[2] == pytest.approx(1.0, abs=1e-3)
    rho = np.linspace(0, 1, 5)
    leading = pa.spherical_path_phase(rho, 10.0, 300.0)
    assert leading / leading[-1] == pytest.approx(rho**4, abs=2e-3)


def test_surface_to_phase():
    assert pa.surface_to_phase_rms(1 / 50, 2.0) == pytest.approx(4 * math.pi / 50)


# ---------------------------------------------------------------------------------------------
# Square array (Eqs. 54-86)
# ---------------------------------------------------------------------------------------------


@settings(max_examples=20, deadline=None)
@given(
    st.integers(1, 8).map(lambda k: 2 * k),
    st.floats(0.0, 1.4),
    st.floats(0.0, 30.0),
    st.floats(0.0, 1.57),
)
def test_checkerboard_closed_form_equals_array_sum(n, delta, u, phi):
    x, y = ar.direction(np.array([u]), phi)
    direct = ar.array_pattern(np.ones((n, n)), ar.checkerboard_phases(n, delta), x, y)
    assert ar.checkerboard_pattern(x, y, n, delta) == pytest.approx(direct, abs=1e-12)


@pytest.mark.parametrize("n", [3, 10])
def test_uniform_array_is_eq61(n):
    x, y = ar.direction(np.linspace(0, 20, 41), 0.4)
    direct = ar.array_pattern(np.ones((n, n)), np.zeros((n, n)), x, y)
    assert direct == pytest.approx(ar.uniform_pattern(x, y), abs=1e-13)


def test_grating_lobe_limit_is_eq85():
    for delta in (0.1, 0.5, 1.0):
        limit = ar.checkerboard_grating_increment_limit(delta)
        assert limit == pytest.approx(16 / math.pi**4 * math.tan(delta) ** 2, rel=1e-12)  # Eq. 85
        for n in (4, 10):
            xg = n * math.pi / 2
            assert ar.checkerboard_sidelobe_increment(np.array([xg]), np.array([xg]), n, delta)[
                0
            ] == pytest.approx(limit, rel=1e-9)


def test_first_sidelobe_eq79_is_the_large_n_limit():
    n, delta = 100, 0.4
    x = np.array([1.5 * math.pi])
    exact = ar.checkerboard_sidelobe_increment(x, x, n, delta)[0]
    assert exact == pytest.approx(ar.checkerboard_first_sidelobe_approx(n, delta), rel=0.01)


def test_random_array_monte_carlo_matches_eq64():
    rng = np.random.default_rng(7)
    x, y = ar.direction(np.array([0.0, 2.0, 4.4934, 7.7]), 0.0)
    mc = ar.monte_carlo_random_array(x, y, 8, 0.7, 600, rng)
    z = (mc.mean - ar.random_expected_pattern(x, y, 8, 0.7)) / mc.standard_error
    assert np.all(np.abs(z) < 4.5)
    assert ar.random_expected_pattern(0.0, 0.0, 8, 0.7) == pytest.approx(
        ar.random_mainlobe_gain(8, 0.7)
    )


def test_random_sidelobe_increment_is_positive():
    x = np.array([ps.first_sidelobe_x()])
    for sigma in (0.2, 0.8):
        exact = ar.random_sidelobe_increment(x, 0 * x, 30, sigma)[0]
        approx = ar.random_sidelobe_increment_approx(30, sigma)
        assert approx > 0  # Eq. 68 as printed would be negative
        factor = (
            ar.element_factor(x, 0 * x, 30) - ar.uniform_pattern(x, 0 * x)
        ) / ar.random_mainlobe_gain(30, sigma)
        assert exact == pytest.approx(approx * factor[0], rel=1e-12)


# ---------------------------------------------------------------------------------------------
# Ruze correlated errors
# ---------------------------------------------------------------------------------------------


def test_ruze_formula_limits():
    u = np.linspace(0, 20, 11)
    safe = np.where(u == 0, 1.0, u)
    g0 = np.where(u == 0, 1.0, (2 * special.j1(safe) / safe) ** 2)
    assert pr.ruze_expected_gain(u, 1e-8, 0.05) == pytest.approx(g0, abs=1e-14)
    # small sigma: the scattered term is (2c/D)^2 sigma^2 exp(-(u c/D)^2)
    assert pr.ruze_scattered(u, 1e-3, 0.05) == pytest.approx(
        0.01 * 1e-6 * np.exp(-((u * 0.05) ** 2)), rel=1e-3
    )


def test_correlated_monte_carlo_on_axis():
    rng = np.random.default_rng(11)
    mc = pr.monte_carlo_correlated(np.array([0.0, 12.0]), 0.5, 0.05, 80, 40, rng)
    ruze = pr.ruze_expected_gain(np.array([0.0, 12.0]), 0.5, 0.05)
    assert abs(mc.mean_gain[0] - ruze[0]) < 4 * mc.standard_error[0]
    assert mc.sampled_rms == pytest.approx(0.5, rel=0.05)
    assert mc.error_free_gain[0] == pytest.approx(1.0)


def test_exact_sampled_expectation():
    u = np.array([0.0, 4.0, 12.0, 25.0])
    mc = pr.monte_carlo_correlated(u, 0.6, 0.08, 64, 120, np.random.default_rng(3))
    # sigma = 0: the sampled aperture's own error-free pattern
    assert pr.exact_expected_gain(u, 0.0, 0.08, 64) == pytest.approx(mc.error_free_gain, rel=1e-9)
    exact = pr.exact_expected_gain(u, 0.6, 0.08, 64)
    assert np.all(np.abs(mc.mean_gain - exact) < 4.5 * mc.standard_error)
    # on axis it is close to Ruze's formula for short correlation lengths
    assert exact[0] == pytest.approx(pr.ruze_expected_gain(u, 0.6, 0.08)[0], rel=5e-3)


def test_under_resolved_correlation_raises():
    with pytest.raises(SolverError, match="under-resolved"):
        pr.monte_carlo_correlated(np.array([0.0]), 0.5, 0.01, 64, 2, np.random.default_rng(0))


# ---------------------------------------------------------------------------------------------
# Section 6 claims
# ---------------------------------------------------------------------------------------------


def test_lambda_over_50_costs_six_percent(cfg):
    rms50 = ps.surface_phases(cfg)[0]
    assert rounds_to_printed(
        float(100 * (1 - math.exp(-(rms50**2)))), PUB["s6-loss-lambda50"]["published"]
    )
    for case in ps.cases(cfg).values():
        exact = case.gain(rms50, np.array([0.0]), 0.0, ps.grid_for(cfg, case))[0] / pa.gain_factor(
            case.illumination_p
        )
        assert rounds_to_printed(float(100 * (1 - exact)), PUB["s6-loss-lambda50"]["published"])


def test_overall_sidelobes_about_20_db_and_local_more_than_30(cfg):
    rms50, rms16 = ps.surface_phases(cfg)
    overall = ps.overall_sidelobe_at(cfg, rms50)
    worst = -10 * math.log10(max(v for k, v in overall.items() if k != "scallop"))
    row = PUB["s6-sl-overall-lambda50"]
    assert abs(worst / row["value"] - 1) < row["tol"]
    assert overall["scallop"] < 0  # the scallop error lowers the side lobe (sec. 6)
    local = ps.local_sidelobe_at(cfg, rms16)
    assert -10 * math.log10(local["eq67"]) > PUB["s6-sl-local-lambda16"]["value"]
    assert -10 * math.log10(local["eq68"]) > PUB["s6-sl-local-lambda16"]["value"]


def test_surface_requirements_invert_the_gain_curves(cfg, block):
    limits = study.limits_from_block(block)
    rows = {r["case"]: r for r in ps.surface_requirements(cfg, limits)}
    per_phase = 1 / (2 * math.pi * cfg.surface_path_factor)
    for loss_db in limits.gain_loss_db:
        key = f"loss_{loss_db:g}_db"
        target = 10 ** (-loss_db / 10)
        # the exact on-axis gain of the linear cos 2phi' error is Eq. 52
        rms = optimize.brentq(lambda s, t=target: float(pa.eq52_gain(s)) - t, 1e-3, 1.4)
        assert rows["linear_uniform"][key] == pytest.approx(rms * per_phase, rel=1e-3)
        assert rows["random"][key] == pytest.approx(
            math.sqrt(-math.log(target)) * per_phase, rel=1e-12
        )
    # overall distortions need a finer surface than random local errors for the side lobes
    assert (
        rows["linear_uniform"]["sidelobe"]
        < rows["spherical"]["sidelobe"]
        < rows["random"]["sidelobe"]
    )


def test_sidelobe_increment_small_error_limit():
    u_sl = pa.table_one_row(0, 48).first_sidelobe_u
    assert pa.sidelobe_increment(pa.EQ26_CASE, 0.0, 0.0, u_sl, GRID) == pytest.approx(
        0.0, abs=1e-15
    )
    rms = 0.03
    u = np.array([0.0, u_sl])
    g = pa.eq26_gain(rms, u, 0.0)
    g0 = pa.eq26_gain(0.0, u, 0.0)
    first_order = g[1] / g[0] - g0[1] / g0[0]
    exact = pa.sidelobe_increment(pa.EQ26_CASE, rms, 0.0, u_sl, GRID)
    assert exact == pytest.approx(first_order, rel=0.01)
