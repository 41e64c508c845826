"""lss.phase_aperture, lss.phase_array, lss.phase_random: small exact checks.

Fast by design (the mutation run executes them for every mutant). Expected values are closed
forms (Bessel zeros, the exponential integral, the array factor of a phase ramp), a second
method (brute-force quadrature, a direct double sum), or hand calculations.
"""

import math
import warnings

import numpy as np
import pytest
from scipy import optimize, special

from lss import phase_aperture as pa
from lss import phase_array as ar
from lss import phase_random as pr
from lss.errors import SolverError

GRID = pa.Grid(48, 128, 1e-10)


def _brute_force_field(f, delta, u, phi, n_rho=60, n_phi=240):
    """(1/A) int f e^{i(delta + u rho cos(phi - phi'))} dA by a plain 2-D quadrature."""
    rho, w = pa.radial_nodes(n_rho)
    t = 2 * np.pi * np.arange(n_phi) / n_phi
    phase = delta(rho[:, None], t[None, :]) + u * rho[:, None] * np.cos(phi - t[None, :])
    integrand = f(rho)[:, None] * np.exp(1j * phase)
    return np.sum(integrand * (w * rho)[:, None]) * (2 * np.pi / n_phi) / np.pi


# --- phase_aperture ------------------------------------------------------------------------------


@pytest.mark.parametrize("u,phi", [(3.1, 0.4), (7.3, 2.2)])
def test_far_field_of_odd_and_skewed_errors_equals_brute_force(u, phi):
    # odd azimuthal orders and a sine term (harmonics -m and m not alike) exercise every
    # branch of the harmonic sum
    def delta(r, t):
        return 0.7 * r**2 * np.sin(t) + 0.4 * r * np.cos(3 * t + 0.5)

    f = pa.illumination(1)
    fast = pa.far_field(f, delta, np.array([u]), phi, GRID)[0]
    assert fast == pytest.approx(_brute_force_field(f, delta, u, phi), abs=1e-12)


def test_nyquist_guard_sits_two_orders_below_half_the_azimuthal_samples():
    tiny = 1e-8  # second harmonics of exp(i delta) ~ 1e-17: only order n itself is kept

    def gain(order, n_phi):
        case = pa.ErrorCase("probe", 0, 1, order)
        return case.gain(tiny, np.array([1.0]), 0.0, pa.Grid(16, n_phi, 1e-13))

    with pytest.raises(SolverError, match="reach the Nyquist order"):
        gain(14, 32)
    assert gain(13, 32)[0] == pytest.approx((2 * special.j1(1.0)) ** 2, rel=1e-9, abs=0)
    with pytest.raises(SolverError, match="Nyquist"):
        gain(14, 33)


def test_tilt_error_expansion_and_weighted_rms():
    # delta = c rho cos(phi'): odd order, so the linear term 2 Re(e0 e1*) does not vanish
    tilt = pa.ErrorCase("tilt", 1, 1, 1)
    assert pa.weighted_rms(tilt.taper(), tilt.phase(0.37), GRID) == pytest.approx(
        0.37, rel=1e-10, abs=0
    )
    u = np.array([0.0, 2.0, 4.5])
    for phi in (0.0, 0.7):
        errs = [
            np.max(np.abs(pa.expansion_gain(tilt, s, u, phi) - tilt.gain(s, u, phi, GRID)))
            for s in (0.1, 0.05)
        ]
        # odd order: the dropped rms^3 terms no longer cancel, so halving rms cuts the error
        # about eightfold (a wrong rms or rms^2 term would leave a ratio of two or four)
        assert 6 < errs[0] / errs[1] < 10


def test_second_harmonic_override_changes_only_the_cos_2n_term():
    case, u = pa.EQ26_CASE, np.array([0.5, 3.0, 6.0])
    default = pa.expansion_gain(case, 0.2, u, 0.3)
    assert pa.expansion_gain(case, 0.2, u, 0.3, second_harmonic=4) == pytest.approx(default)
    misprint = pa.expansion_gain(case, 0.2, u, 0.3, second_harmonic=2)
    assert np.max(np.abs(misprint - default)) > 1e-4
    # on phi = 0 every cos(order phi) is one: the order cannot matter there
    assert pa.expansion_gain(case, 0.2, u, 0.0, second_harmonic=2) == pytest.approx(
        pa.expansion_gain(case, 0.2, u, 0.0), rel=1e-13
    )


def test_error_shapes_have_zero_weighted_mean():
    for case in (pa.SPHERICAL, pa.EQ35_CASE):
        rho, w = pa.radial_nodes(64)
        f = case.taper()(rho)
        t = 2 * np.pi * np.arange(64) / 64
        d = case.phase(0.4)(rho[:, None], t[None, :])
        mean = np.sum((w * rho * f)[:, None] * d) / np.sum((w * rho * f)[:, None] * np.ones_like(d))
        assert abs(mean) < 1e-13


def test_illumination_and_its_normalisation():
    assert pa.illumination(2, normalised=False)(0.5) == pytest.approx(0.5625, rel=1e-15, abs=0)
    assert pa.illumination(2)(0.5) == pytest.approx(3 * 0.5625, rel=1e-15, abs=0)
    for p in (0, 1, 3):
        taper = pa.ErrorCase("any", p, 1, 2).taper()
        assert taper(0.0) == pytest.approx(1.0 + p)
        rho, w = pa.radial_nodes(32)
        assert pa.aperture_mean(taper(rho), rho, w) == pytest.approx(
            1.0, rel=1e-13, abs=0
        )  # Eq. 10


def test_pattern_zeros_on_hand_made_fields():
    # an exact zero on a grid point is reported once
    assert pa.pattern_zeros(lambda u: u - 1.0, 3.0, 0.25) == [1.0]
    # two zeros between consecutive grid points of a coarser scan, both refined
    roots = pa.pattern_zeros(lambda u: (u - 1.1) * (u - 1.3), 3.0, 0.25)
    assert roots == pytest.approx([1.1, 1.3], abs=1e-12)
    # a zero in the last interval of the scan (the scan reaches u_max)
    assert pa.pattern_zeros(lambda u: u - 2.9, 3.0, 0.25) == pytest.approx([2.9], abs=1e-12)
    j1_zeros = pa.pattern_zeros(lambda u: special.j1(u), 12.0, 0.05)
    assert j1_zeros == pytest.approx(list(special.jn_zeros(1, 3)), abs=2e-13)


@pytest.mark.parametrize("p", [0, 1, 2])
def test_table_one_row_locates_half_power_and_side_lobe_precisely(p):
    # e(u) ~ J_{p+1}(u)/u^{p+1}: its extrema are the zeros of J_{p+2} (d/du of J_n/u^n)
    row = pa.table_one_row(p, 48)
    assert row.p == p
    assert row.first_sidelobe_u == pytest.approx(special.jn_zeros(p + 2, 1)[0], abs=1e-7)

    def pattern(u):
        return (2 ** (p + 1) * math.factorial(p + 1) * special.jv(p + 1, u) / u ** (p + 1)) ** 2

    half = optimize.brentq(lambda u: pattern(u) - 0.5, 0.5, row.first_zero_u, xtol=1e-15)
    assert row.half_power_u == pytest.approx(half, abs=1e-12)


def test_table_one_row_needs_two_zeros_and_no_more():
    row = pa.table_one_row(0, 48, u_max=8.0)  # zeros of J1 at 3.83 and 7.02 only
    assert row.second_zero_u == pytest.approx(special.jn_zeros(1, 2)[1], rel=1e-12, abs=0)
    with pytest.raises(SolverError, match="fewer than two pattern zeros below u=5"):
        pa.table_one_row(0, 48, u_max=5.0)


def test_sidelobe_peak_refines_a_parabola_exactly_and_keeps_window_edges():
    u, level = pa.sidelobe_peak(lambda x: 3.0 - (x - 1.234) ** 2, (0.0, 3.0), 31)
    assert u == pytest.approx(1.234, abs=1e-12)
    assert level == pytest.approx(3.0, abs=1e-12)
    # peaks next to either end of the scan, on a window that does not start at zero
    for peak in (1.1234, 1.9321):
        u, level = pa.sidelobe_peak(lambda x, c=peak: 3.0 - (x - c) ** 2, (1.0, 2.0), 11)
        assert (u, level) == pytest.approx((peak, 3.0), abs=1e-12)
    u, level = pa.sidelobe_peak(lambda x: 2.0 + 0.5 * (x - 4.0), (2.0, 4.0), 21)
    assert (u, level) == pytest.approx((4.0, 2.0), abs=1e-15)
    u, level = pa.sidelobe_peak(lambda x: -x, (1.0, 2.0), 11)
    assert (u, level) == pytest.approx((1.0, -1.0), abs=1e-15)
    assert isinstance(u, float) and isinstance(level, float)


def test_eq53_as_printed_meets_the_corrected_form_where_u_j1_is_two():
    # the printed bracket has 2 where the corrected one has u J1(u): they agree there only
    rms = 0.6
    for lo, hi in ((7.0, 8.5), (8.5, 10.0)):
        u0 = optimize.brentq(lambda u: u * special.j1(u) - 2.0, lo, hi, xtol=1e-15)
        assert pa.eq53_ratio_as_printed(rms, np.array([u0]))[0] == pytest.approx(
            pa.eq53_ratio_corrected(rms, np.array([u0]))[0], rel=1e-9
        )
    # on axis, u J1(u) -> 0: printed (1/(4 s^2)) (2 J0(2s)/J1(2s) - 2s)^2, corrected 1
    b = 2 * rms
    expected = (2 * special.j0(b) / special.j1(b) - b) ** 2 / (4 * rms**2)
    assert pa.eq53_ratio_as_printed(rms, np.array([1e-9]))[0] == pytest.approx(
        expected, rel=1e-9, abs=0
    )


def test_scallop_field_and_eq52_at_the_edges():
    # integer u arrays are read as numbers, not truncated
    assert pa.scallop_field(1.0, np.array([0, 1, 3])) == pytest.approx(
        pa.scallop_field(1.0, np.array([0.0, 1.0, 3.0])), rel=1e-15
    )
    assert pa.scallop_case(32).name == "scallop_n32"
    assert pa.eq52_gain(0.0) == 1.0
    assert pa.eq52_gain(np.array([0.0, 0.5]))[1] == pytest.approx(
        (special.j1(1.0) / 0.5) ** 2, rel=1e-14
    )


def test_j1_over_u_series_and_no_warning_at_zero():
    u = np.array([9.0e-7, -5.0e-7])
    assert pa.j1_over_u(u) == pytest.approx(0.5 - u**2 / 16.0 + u**4 / 384.0, rel=2e-16, abs=0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert pa.j1_over_u(np.array([0.0, 2.0]))[0] == 0.5
        assert ar.checkerboard_pattern(np.array([0.0]), np.array([0.0]), 4, 0.3)[0] > 0


def test_spherical_path_phase_refuses_an_aperture_as_wide_as_the_sphere():
    with pytest.raises(SolverError, match="aperture exceeds the sphere"):
        pa.spherical_path_phase(np.array([0.0, 1.0]), 0.25, 100.0)
    assert np.isfinite(pa.spherical_path_phase(np.array([0.0, 1.0]), 0.26, 100.0)).all()


# --- phase_array -----------------------------------------------------------------------------


def test_direction_resolves_u_on_the_cut():
    x, y = ar.direction(np.array([2.0]), 0.4)
    assert (x[0], y[0]) == pytest.approx(
        (2.0 * math.cos(0.4), 2.0 * math.sin(0.4)), rel=1e-15, abs=0
    )


def test_phase_ramp_steers_the_array_beam():
    # delta_mn = a m: the column sum is sum_m e^{i m (2X/N + a)}, peaked at X = -a N/2
    n, a = 6, 0.5
    phases = a * np.arange(1, n + 1)[:, None] * np.ones((1, n))
    x = np.array([-a * n / 2, a * n / 2, 0.7])
    y = np.array([0.0, 0.0, 0.3])
    got = ar.array_pattern(np.ones((n, n)), phases, x, y)
    theta_x, theta_y = 2 * x / n + a, 2 * y / n

    def factor(theta):
        small = np.abs(np.sin(theta / 2)) < 1e-12
        ratio = np.sin(n * theta / 2) / np.where(small, 1.0, np.sin(theta / 2))
        return np.where(small, n, ratio) ** 2

    expected = ar.element_factor(x, y, n) * factor(theta_x) * factor(theta_y) / n**4
    assert got == pytest.approx(expected, rel=1e-12, abs=1e-15)
    assert got[0] == pytest.approx(ar.element_factor(x[:1], y[:1], n)[0], rel=1e-12, abs=0)


def test_checkerboard_phases_and_main_lobe():
    phases = ar.checkerboard_phases(4, 0.3)
    assert phases[0, 0] == 0.3 and phases[0, 1] == -0.3 and phases[1, 1] == 0.3
    for delta in (0.2, 0.9):
        axis = ar.array_pattern(
            np.ones((4, 4)), ar.checkerboard_phases(4, delta), np.array([0.0]), np.array([0.0])
        )[0]
        assert ar.checkerboard_mainlobe_gain(delta) == pytest.approx(axis, rel=1e-13, abs=0)
        assert ar.checkerboard_mainlobe_gain(delta) == pytest.approx(math.cos(delta) ** 2)


def test_checkerboard_pattern_off_the_cuts_equals_the_array_sum():
    x, y = np.array([1.0, 0.0, 2.5]), np.array([2.0, 1.0, 1.0])
    direct = ar.array_pattern(np.ones((6, 6)), ar.checkerboard_phases(6, 0.7), x, y)
    assert ar.checkerboard_pattern(x, y, 6, 0.7) == pytest.approx(direct, rel=1e-12, abs=0)


@pytest.mark.parametrize("n", [6, 10, 14])
def test_checkerboard_pattern_on_higher_grating_lobes(n):
    # X = Y = 3 N pi / 2 (and 5 N pi / 2): cos(X/N) = 0, where the L'Hopital limit is needed
    for j in (3, 5):
        xg = np.array([j * n * math.pi / 2])
        direct = ar.array_pattern(np.ones((n, n)), ar.checkerboard_phases(n, 0.4), xg, xg)
        assert ar.checkerboard_pattern(xg, xg, n, 0.4) == pytest.approx(direct, rel=1e-9, abs=0)


def test_random_array_monte_carlo_reports_its_sampling_error():
    x, y = ar.direction(np.array([0.0, 2.0]), 0.0)
    mc = ar.monte_carlo_random_array(x, y, 4, 0.5, 30, np.random.default_rng(9))
    phases = np.random.default_rng(9).normal(0.0, 0.5, size=(30, 4, 4))
    samples = ar.array_pattern(np.ones((4, 4)), phases, x, y)
    assert mc.trials == 30
    assert mc.mean == pytest.approx(samples.mean(axis=0), rel=1e-13, abs=0)
    spread = np.sqrt(np.sum((samples - samples.mean(axis=0)) ** 2, axis=0) / 29)
    assert mc.standard_error == pytest.approx(spread / math.sqrt(30), rel=1e-12, abs=0)


# --- phase_random ------------------------------------------------------------------------------


@pytest.mark.parametrize("sigma", [0.5, 1.0, 2.0])
def test_ruze_on_axis_is_the_exponential_integral(sigma):
    # sum_{n>=1} x^n / (n n!) = Ei(x) - gamma - ln x
    x = sigma**2
    series = special.expi(x) - np.euler_gamma - math.log(x)
    c = 0.05
    assert pr.ruze_scattered(np.array([0.0]), sigma, c)[0] == pytest.approx(
        (2 * c) ** 2 * series, rel=1e-13
    )
    assert pr.ruze_expected_gain(np.array([0.0]), sigma, c)[0] == pytest.approx(
        math.exp(-x) * (1.0 + (2 * c) ** 2 * series), rel=1e-13
    )


def test_ruze_off_axis_terms_narrow_as_one_over_n():
    u, sigma, c = np.array([6.0, 15.0]), 1.2, 0.08
    expected = np.zeros(2)
    for n in range(1, 80):
        expected += (
            sigma ** (2 * n) / (n * math.factorial(n)) * np.exp(-((u * 2 * c) ** 2) / (4 * n))
        )
    assert pr.ruze_scattered(u, sigma, c) == pytest.approx(
        (2 * c) ** 2 * expected, rel=1e-12, abs=0
    )


def test_ruze_series_that_cannot_converge_is_reported():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # n n! overflows on the way
        with pytest.raises(SolverError, match=r"series did not converge for sigma=nan, c/D=0\.05"):
            pr.ruze_scattered(np.array([0.0]), math.nan, 0.05)


@pytest.mark.parametrize("sigma", [1e200, np.float64(1e200)])
def test_ruze_series_for_an_absurd_phase_error_is_a_solver_error(sigma):
    # a Python float's power overflows with an exception, numpy's with inf: both are reported
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        with pytest.raises(
            SolverError,
            match=r"overflows for sigma=1e\+200, c/D=0\.05; the series is summed for phase errors "
            r"of a few radians at most$",
        ):
            pr.ruze_scattered(np.array([0.0, 1.0]), sigma, 0.05)


def test_correlated_field_statistics_and_no_wrap_around():
    fields = pr.correlated_field(60, 4.0, 100, np.random.default_rng(2))
    assert fields.shape == (100, 60, 60)
    assert np.mean(fields**2) == pytest.approx(1.0, abs=0.03)

    def corr(a, b):
        return float(np.mean(a * b))

    assert corr(fields[:, :, 5:50], fields[:, :, 9:54]) == pytest.approx(math.exp(-1), abs=0.05)
    assert corr(fields[:, 5:50, :], fields[:, 9:54, :]) == pytest.approx(math.exp(-1), abs=0.05)
    assert corr(fields[:, 5:50, 5:50], fields[:, 9:54, 9:54]) == pytest.approx(
        math.exp(-2), abs=0.05
    )
    # Gaussian in the lag (exp(-r^2/c^2)), not exponential: at half and at twice c too
    for lag, expected in ((2, math.exp(-0.25)), (8, math.exp(-4.0))):
        along_x = corr(fields[:, :, 5 : 50 - lag], fields[:, :, 5 + lag : 50])
        along_y = corr(fields[:, 5 : 50 - lag, :], fields[:, 5 + lag : 50, :])
        assert along_x == pytest.approx(expected, abs=0.05)
        assert along_y == pytest.approx(expected, abs=0.05)
    # the first and last columns are 59 cells apart, not neighbours across a periodic seam
    assert abs(corr(fields[:, :, 0], fields[:, :, -1])) < 0.05


def test_correlated_monte_carlo_equals_the_direct_double_sum():
    u, sigma, c, n = np.array([3.0, -3.0, 0.0]), 0.8, 0.05, 40
    mc = pr.monte_carlo_correlated(u, sigma, c, n, 3, np.random.default_rng(5))
    phases = sigma * pr.correlated_field(n, c * n, 3, np.random.default_rng(5))
    coord = (np.arange(n) + 0.5) / n * 2.0 - 1.0
    inside = coord[:, None] ** 2 + coord[None, :] ** 2 <= 1.0
    xs = np.broadcast_to(coord[:, None], (n, n))[inside]  # first index is x (phi = 0 cut)
    gains = np.array(
        [
            [abs(np.sum(np.exp(1j * (p[inside] + uu * xs)))) ** 2 / inside.sum() ** 2 for uu in u]
            for p in phases
        ]
    )
    assert mc.trials == 3
    assert mc.u == pytest.approx(u)
    assert mc.mean_gain == pytest.approx(gains.mean(axis=0), rel=1e-10, abs=0)
    spread = np.sqrt(np.sum((gains - gains.mean(axis=0)) ** 2, axis=0) / 2)
    assert mc.standard_error == pytest.approx(spread / math.sqrt(3), rel=1e-10, abs=0)
    assert mc.sampled_rms == pytest.approx(
        math.sqrt(np.mean(phases[:, inside] ** 2)), rel=1e-12, abs=0
    )


def test_correlation_length_of_two_cells_is_accepted():
    for c_over_d in (2.0 / 64, 2.5 / 64):
        mc = pr.monte_carlo_correlated(
            np.array([0.0]), 0.1, c_over_d, 64, 2, np.random.default_rng(1)
        )
        assert mc.trials == 2
