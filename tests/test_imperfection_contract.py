"""Edges, messages and second-method checks of lss.imperfection (what mutation testing found).

The worst-distribution checks recompute the moments of the piecewise-stiff clamped half-beam
with scipy's adaptive quadrature (not the module's Gauss panels): with EI = 1 + delta s(x),
the clamp moments follow from w'(0) = w'(L) = 0, and by the unit-load theorem the centre
deflection is w(L) = 2 int_0^L M_Q m / EI dx (M_Q the load moment, m the unit-centre-load one).
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from lss import imperfection as imp
from lss.errors import SolverError

SS, CL = "simply_supported", "clamped"


# ------------------------------------------------------------------ messages and limits
def test_bad_arguments_are_named():
    with pytest.raises(ValueError, match=r"support must be one of .*got 'pinned'"):
        imp.solve_step("pinned", 0.1, 0.5)
    with pytest.raises(ValueError, match=r"delta must be finite and > -1 .*got -1\.5"):
        imp.solve_step(SS, -1.5, 0.5)
    with pytest.raises(ValueError, match=r"alpha must lie in \[0, 1\], got 1\.5"):
        imp.solve_step(SS, 0.1, 1.5)
    with pytest.raises(ValueError, match=r"continuity must be one of .*got 'exact'"):
        imp.solve_step(SS, 0.1, 0.5, "exact")
    with pytest.raises(ValueError, match="half_waves must be a positive odd integer, got 2"):
        imp.sine_stiffness(1.0, 0.1, 2, 1.0)
    with pytest.raises(ValueError, match=r"shape must be one of .*got 'cosine'"):
        imp.max_error_coefficient(SS, 0.1, shape="cosine")
    with pytest.raises(ValueError, match=r"^alpha_grid_points must be at least 3$"):
        imp.worst_step(SS, 0.1, alpha_grid_points=2)
    with pytest.raises(ValueError, match=r"values must be \(0, 1\) or \(-1, 1\), got \(0, 2\)"):
        imp.worst_distribution(CL, 0.1, (0, 2))


@pytest.mark.parametrize("delta", [1.0, 1.5, -0.99999])
def test_sine_amplitude_of_one_or_more_is_refused(delta):
    if abs(delta) < 1.0:
        assert np.all(np.isfinite(imp.sine_error(SS, delta, 1, [0.5, 1.0])))
        return
    with pytest.raises(ValueError, match=r"a sinusoid of amplitude \|delta\| >= 1 makes EI vanish"):
        imp.sine_error(SS, delta, 1, [0.5])


@pytest.mark.parametrize("delta", [0.0, 1.0, 1.5, -0.1])
def test_worst_distribution_needs_delta_strictly_between_0_and_1(delta):
    with pytest.raises(ValueError, match=r"delta must lie in \(0, 1\)"):
        imp.worst_distribution(CL, delta)


@pytest.mark.parametrize("half_length", [0.0, -1.0, math.inf])
def test_flexibility_needs_a_positive_finite_length(half_length):
    with pytest.raises(ValueError, match="half_length_m must be positive"):
        imp.solve_flexibility(lambda x: np.ones_like(x), SS, half_length, 1.0)


@pytest.mark.parametrize(
    "stiffness",
    [lambda x: np.where(x > 0.5, 0.0, 1.0), lambda x: np.where(x > 0.5, np.nan, 1.0)],
    ids=["zero", "nan"],
)
def test_flexibility_refuses_zero_and_nan_stiffness(stiffness):
    with pytest.raises(SolverError, match=r"bending stiffness not positive on the beam \(support="):
        imp.solve_flexibility(stiffness, SS, 1.0, 1.0)


def test_worst_step_of_a_perfect_beam():
    got = imp.worst_step(CL, 0.0)
    assert (got.alpha, got.x_over_l, got.error) == (1.0, 1.0, 0.0)


def test_worst_step_defaults_to_beam_continuity_and_accepts_three_grid_points():
    # alpha = 1: the whole beam (1 + delta) stiffer, eps(L) = delta/(1+delta) * L^4/24 (clamped)
    for grid in (3, 4, 401):
        got = imp.worst_step(CL, 0.5, alpha_grid_points=grid)
        assert got.alpha == 1.0
        assert got.error == pytest.approx(0.5 / 1.5 / 24.0, rel=1e-12)


# ------------------------------------------------------------------ step solution
def test_step_solution_keeps_its_continuity_and_the_step_belongs_to_the_inner_part():
    sol = imp.solve_step(CL, 1.0, 0.5, "thesis")
    assert sol.continuity == "thesis"
    assert sol.step_x_over_l == 0.5
    # deflection at the step is the inner polynomial's (the two agree there: w is continuous)
    assert float(sol.deflection(0.5)) == float(sol.inner(0.5))


def test_step_stiffness_is_stiff_from_the_step_on():
    ei = imp.step_stiffness(2.0, 0.5, 0.25, 4.0)  # step at x = 3 m
    assert ei(np.array([0.0, 2.999, 3.0, 4.0])).tolist() == [2.0, 2.0, 3.0, 3.0]


def test_sine_stiffness_uses_the_dimensional_half_length():
    ei = imp.sine_stiffness(2.0, 0.5, 3, 4.0)  # 2 (1 + 0.5 sin(3 pi x / 8))
    x = np.array([0.0, 4.0 / 3.0, 4.0])
    assert np.allclose(ei(x), 2.0 * (1.0 + 0.5 * np.sin(3 * np.pi * x / 8.0)), rtol=1e-15)
    assert float(ei(np.array(4.0 / 3.0))) == pytest.approx(3.0, rel=1e-15)


def _dense_max(profile, x):
    values = np.abs(profile(x))
    return float(values.max()), float(x[np.argmax(values)])


@pytest.mark.parametrize(
    "support,delta,alpha,continuity",
    [(CL, 3.0, 0.3, "beam"), (CL, -0.6, 0.7, "thesis"), (SS, 0.5, 0.4, "thesis")],
)
def test_step_error_maximum_is_the_dense_grid_maximum(support, delta, alpha, continuity):
    sol = imp.solve_step(support, delta, alpha, continuity)
    peak = imp.step_error_maximum(sol)
    x = np.linspace(0.0, 1.0, 20001)
    dense, where = _dense_max(sol.error, x)
    assert peak.magnitude >= dense * (1 - 1e-12)
    assert peak.magnitude <= dense * (1 + 1e-8)
    assert peak.x_over_l == pytest.approx(where, abs=1e-4)
    assert peak.error == pytest.approx(float(sol.error(peak.x_over_l)), rel=1e-14)


@pytest.mark.parametrize("support", [SS, CL])
def test_step_error_on_the_outer_part_has_its_stationary_points(support):
    """The outer-part quartic's stationary points, checked with the error's own profile: the
    largest |eps| on the outer part alone is found by the same rule on a beam whose step is
    short (the maximum of the whole beam lies inside, but the outer part's is tested here)."""
    sol = imp.solve_step(support, -0.8, 0.05)
    outer = np.linspace(0.0, sol.step_x_over_l, 20001)
    eps = imp.uniform_deflection(support, outer) - sol.outer(outer)
    stationary = [
        r.real
        for r in (imp._uniform_polynomial(support) - sol.outer).deriv(1).roots()
        if abs(r.imag) < 1e-12 and 0.0 <= r.real <= sol.step_x_over_l
    ]
    peak = imp.step_error_maximum(sol)
    assert peak.magnitude >= np.max(np.abs(eps)) * (1 - 1e-12)
    assert all(abs(float(sol.error(x))) <= peak.magnitude * (1 + 1e-12) for x in stationary), (
        stationary
    )


# ------------------------------------------------------------------ flexibility solution
def test_flexibility_deflection_of_integer_positions_and_scalars():
    """Uniform clamped half-beam, L = 2 m, Q0 = 3 N/m, EI = 5 N m^2: w(L) = Q0 L^4/(24 EI)."""
    sol = imp.solve_flexibility(lambda x: 5.0 * np.ones_like(x), CL, 2.0, 3.0)
    got = sol.deflection_m([1, 2])
    assert got.dtype == float
    assert got[1] == pytest.approx(3.0 * 16.0 / (24.0 * 5.0), rel=1e-12)
    assert np.shape(sol.deflection_m(2.0)) == ()
    assert sol.support == CL
    assert sol.moment_n_m(2.0) == pytest.approx(3.0 * (2.0 - 4.0) + 3.0 * 4.0 / 3.0, rel=1e-12)


def test_first_order_sine_of_a_scalar_is_a_scalar():
    got = imp.sine_first_order_error(SS, 1, 0.5)
    assert np.shape(got) == ()
    assert float(got) == float(imp.sine_first_order_error(SS, 1, [0.5])[0])


@pytest.mark.parametrize(
    "support,delta,n,grid",
    [
        (CL, None, 3, 11),
        (CL, None, 7, 11),
        (CL, 0.3, 7, 11),
        (SS, 0.3, 3, 11),
        (SS, None, 5, 3),  # the middle of three points is the largest: refined from there
        (CL, None, 3, 3),
    ],
)
def test_sine_error_maximum_refines_a_coarse_grid(support, delta, n, grid):
    """With a coarse grid the refinement must find the peak that a fine grid finds."""
    peak = imp.sine_error_maximum(support, delta, n, grid_points=grid)

    def profile(x):
        if delta is None:
            return imp.sine_first_order_error(support, n, x)
        return imp.sine_error(support, delta, n, x)

    x = np.linspace(max(0.0, peak.x_over_l - 0.05), min(1.0, peak.x_over_l + 0.05), 1001)
    dense, where = _dense_max(profile, x)
    assert peak.magnitude >= dense * (1 - 1e-12)
    assert peak.x_over_l == pytest.approx(where, abs=2e-4)
    assert peak.error == pytest.approx(float(profile(np.array([peak.x_over_l]))[0]), rel=1e-14)


# ------------------------------------------------------------------ interface
def test_max_error_coefficient_passes_the_continuity_on():
    beam = imp.max_error_coefficient(CL, 1.0, 0.5, continuity="beam")
    thesis = imp.max_error_coefficient(CL, 1.0, 0.5, continuity="thesis")
    assert beam != pytest.approx(thesis, rel=1e-3)
    assert thesis == imp.step_error_maximum(imp.solve_step(CL, 1.0, 0.5, "thesis")).magnitude


def test_max_error_m_scales_the_coefficient_and_passes_the_sine_on():
    for n in (1, 3):
        c = imp.max_error_coefficient(SS, 0.2, shape="sine", half_waves=n)
        got = imp.max_error_m(SS, 0.2, 2.0, 3.0, 5.0, shape="sine", half_waves=n)
        assert got == pytest.approx(c * 3.0 * 16.0 / 5.0, rel=1e-14)
    default = imp.max_error_m(SS, 0.2, 2.0, 3.0, 5.0, shape="sine")
    one = imp.max_error_coefficient(SS, 0.2, shape="sine", half_waves=1)
    assert default == pytest.approx(one * 3.0 * 16.0 / 5.0, rel=1e-14)


# ------------------------------------------------------------------ worst distribution
def _clamped_moments(stiffness, edges):
    points = [e for e in edges if 0.0 < e < 1.0]

    def integral(f):
        return quad(f, 0.0, 1.0, points=points or None, epsabs=1e-14, epsrel=1e-13, limit=200)[0]

    flex = integral(lambda x: 1.0 / stiffness(x))
    load_clamp = -integral(lambda x: (x**2 / 2 - x) / stiffness(x)) / flex
    unit_clamp = integral(lambda x: (x / 2) / stiffness(x)) / flex

    def product(x):
        return (x**2 / 2 - x + load_clamp) * (-x / 2 + unit_clamp)

    centre = 2.0 * integral(lambda x: product(x) / stiffness(x))
    return load_clamp, unit_clamp, centre


@pytest.mark.parametrize("values", [(0, 1), (-1, 1)])
@pytest.mark.parametrize("delta", [0.1, 0.3])
def test_clamped_worst_distribution_by_a_second_method(values, delta):
    got = imp.worst_distribution(CL, delta, values)
    assert got.support == CL and got.delta == delta and got.values == values
    low, high = values
    edges = sorted({0.0, 1.0, *[e for band in got.bands for e in band]})

    def s_of(x):
        return high if any(a <= x < b for a, b in got.bands) else low

    def stiffness(x):
        return 1.0 + delta * s_of(x)

    load_clamp, unit_clamp, centre = _clamped_moments(stiffness, edges)
    # the centre error by the second method
    assert got.error == pytest.approx(1.0 / 24.0 - centre, rel=1e-9)
    # a fixed point: the bands end where M_Q and m change sign with this very stiffness
    changes = sorted([1.0 - math.sqrt(1.0 - 2.0 * load_clamp), 2.0 * unit_clamp])
    inner_edges = [e for e in edges if 0.0 < e < 1.0]
    assert inner_edges == pytest.approx(changes, abs=1e-10)
    # first order: 2 delta int M_Q m s dx with the uniform beam's moments and the first signs
    z1, z2 = 1.0 - 1.0 / math.sqrt(3.0), 0.5

    def product0(x):
        return (x**2 / 2 - x + 1.0 / 3.0) * (-x / 2 + 0.25)

    direction = 1.0 if got.error > 0 else -1.0

    def s0(x):
        return high if direction * product0(x) > 0 else low

    first = 2.0 * delta * quad(lambda x: product0(x) * s0(x), 0.0, 1.0, points=[z1, z2])[0]
    assert got.first_order == pytest.approx(first, rel=1e-9)


def test_simply_supported_worst_distribution_is_found_at_once():
    """No clamp moment: the sign changes of M_Q m do not depend on EI, so the first iteration
    already confirms the fixed point; the clamped beam needs more than one."""
    assert imp.worst_distribution(SS, 0.3).iterations == 1
    assert imp.worst_distribution(SS, 0.3, max_iterations=1).iterations == 1
    assert imp.worst_distribution(CL, 0.3).iterations > 1
    with pytest.raises(SolverError, match="worst-distribution iteration did not converge for"):
        imp.worst_distribution(CL, 0.3, max_iterations=1)


def test_worst_distribution_iteration_budget_is_exact():
    """The search converges within max_iterations = the count it reports, not within one less."""
    needed = imp.worst_distribution(CL, 0.3).iterations
    assert imp.worst_distribution(CL, 0.3, max_iterations=needed).iterations == needed
    with pytest.raises(SolverError, match=r"support=clamped, delta=0\.3, values=\(0, 1\)"):
        imp.worst_distribution(CL, 0.3, max_iterations=needed - 1)


def test_piecewise_stiffness_takes_the_sign_of_its_interval():
    ei = imp._PiecewiseStiffness(0.5, (0.3, 0.7), (1, 0, -1))
    assert ei(np.array([0.1, 0.5, 0.9])).tolist() == [1.5, 1.0, 0.5]
    assert ei([0, 1]).dtype == float
