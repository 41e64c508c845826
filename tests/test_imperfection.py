"""Appendix A of seed 000: displacement error of a beam with an imperfect EI."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_bvp

from lss import imperfection as imp
from lss import imperfection_symbolic as sym
from lss.errors import SolverError
from pipeline.io import ROUND_OFF_RELATIVE
from tests.published import published

PUB = published("imperfection")
SS, CL = "simply_supported", "clamped"
X = np.linspace(0.0, 1.0, 41)

deltas = st.floats(min_value=0.005, max_value=2.0)
alphas = st.floats(min_value=0.0, max_value=1.0)
supports = st.sampled_from(imp.SUPPORTS)
continuities = st.sampled_from(imp.CONTINUITIES)


def rounds_to(value, row_id):
    """The printed digits of a published row, as the scorecard rounds them."""
    from pipeline.scoring import rounds_to_printed

    return rounds_to_printed(float(value), PUB[row_id]["published"])


def round_off(support):
    """Round-off of a deflection error that is zero in exact arithmetic: ROUND_OFF_RELATIVE of
    the uniform beam's largest deflection (the size of the quantities the solve combines)."""
    return ROUND_OFF_RELATIVE * float(np.max(np.abs(imp.uniform_deflection(support, X))))


# --- uniform beam and the limits ---------------------------------------------------------


def test_uniform_beam_constants_match_eqs_a3_a4_a10():
    ss, cl = imp.uniform_coefficients(SS), imp.uniform_coefficients(CL)
    assert rounds_to(6 * ss[3], "imperfection_a03c_A")
    assert rounds_to(ss[1], "imperfection_a03d_C")
    for key, value in (("x4", ss[4]), ("x3", ss[3]), ("x1", ss[1])):
        assert rounds_to(24 * value, f"imperfection_a04_{key}")
    for key, value in (("x4", cl[4]), ("x3", cl[3]), ("x2", cl[2])):
        assert rounds_to(24 * value, f"imperfection_a10_{key}")
    # zero in exact arithmetic: round-off of the solve, against the size of the constants
    assert abs(ss[0]) <= ROUND_OFF_RELATIVE * np.max(np.abs(ss))
    assert abs(ss[2]) <= ROUND_OFF_RELATIVE * np.max(np.abs(ss))
    assert abs(cl[1]) <= ROUND_OFF_RELATIVE * np.max(np.abs(cl))


def test_uniform_centre_deflections_match_eqs_a5_a11():
    assert rounds_to(imp.uniform_deflection(SS, 1.0), "imperfection_a05_w0_ss_centre")
    assert rounds_to(imp.uniform_deflection(CL, 1.0), "imperfection_a11_w0_clamped_centre")


@settings(max_examples=25, deadline=None)
@given(support=supports, alpha=alphas, continuity=continuities)
def test_zero_imperfection_gives_zero_error(support, alpha, continuity):
    solution = imp.solve_step(support, 0.0, alpha, continuity)
    assert np.max(np.abs(solution.error(X))) <= round_off(support)
    assert imp.max_error_coefficient(support, 0.0, alpha, continuity=continuity) == 0.0


@pytest.mark.parametrize("support", imp.SUPPORTS)
def test_zero_sine_amplitude_gives_zero_error(support):
    assert np.max(np.abs(imp.sine_error(support, 0.0, 1, X))) <= round_off(support)
    assert imp.max_error_coefficient(support, 0.0, shape="sine") == 0.0


@settings(max_examples=25, deadline=None)
@given(support=supports, delta=deltas, continuity=continuities)
def test_full_width_step_is_a_uniformly_stiffer_beam(support, delta, continuity):
    # alpha = 1: EI = E0 I0 (1 + delta) everywhere, so w = w0/(1 + delta) exactly.
    err = imp.solve_step(support, delta, 1.0, continuity).error(X)
    expected = imp.uniform_deflection(support, X) * delta / (1 + delta)
    assert np.allclose(err, expected, rtol=0, atol=round_off(support))


@settings(max_examples=25, deadline=None)
@given(support=supports, delta=deltas)
def test_zero_width_step_gives_zero_error(support, delta):
    assert np.max(np.abs(imp.solve_step(support, delta, 0.0).error(X))) <= round_off(support)


# --- the two independent solvers agree, and beam theory holds at the step ------------------


@settings(max_examples=25, deadline=None)
@given(support=supports, delta=deltas, alpha=st.floats(min_value=0.05, max_value=0.95))
def test_exact_step_agrees_with_flexibility_quadrature(support, delta, alpha):
    length, load, ei0 = 125.0, 3.2, 4.0e7
    numeric = imp.solve_flexibility(
        imp.step_stiffness(ei0, delta, alpha, length),
        support,
        length,
        load,
        breakpoints_m=[length * (1 - alpha)],
    )
    exact = imp.solve_step(support, delta, alpha)
    scale = load * length**4 / ei0
    got = numeric.deflection_m(X * length) / scale
    assert np.allclose(got, exact.deflection(X), rtol=1e-10, atol=1e-13)


@settings(max_examples=25, deadline=None)
@given(support=supports, delta=deltas, alpha=st.floats(min_value=0.05, max_value=0.95))
def test_beam_continuity_leaves_no_load_at_the_step_and_thesis_conditions_do(support, delta, alpha):
    beam = imp.solve_step(support, delta, alpha, "beam").interface_jumps()
    thesis = imp.solve_step(support, delta, alpha, "thesis").interface_jumps()
    # jumps in units of Q0 L^k (size 1): zero to round-off
    assert max(abs(v) for v in beam.values()) <= ROUND_OFF_RELATIVE
    assert abs(thesis["w"]) <= ROUND_OFF_RELATIVE and abs(thesis["slope"]) <= ROUND_OFF_RELATIVE
    # w''' continuous: the inner shear is -Q0 L alpha, the outer one that over (1 + delta).
    assert thesis["shear"] == pytest.approx(-delta * alpha / (1 + delta), rel=1e-9)
    assert abs(thesis["moment"]) > 1e-6


@pytest.mark.parametrize("support", imp.SUPPORTS)
@pytest.mark.parametrize("continuity", imp.CONTINUITIES)
def test_symbolic_closed_form_matches_numeric_solve(support, continuity):
    closed = sym.normalized_centre_error(support, continuity)
    for delta in (0.1, 0.7):
        for alpha in (0.15, 0.4, 0.8):
            numeric = imp.solve_step(support, delta, alpha, continuity).error(1.0)
            value = float(closed.subs({sym.ALPHA: alpha, sym.DELTA: delta}))
            assert numeric * 24 * (1 + delta) / delta == pytest.approx(value, rel=1e-12)


def test_printed_simply_supported_errors_are_the_thesis_conditions_solution():
    outer, inner = sym.step_errors(SS, "thesis")
    norm = 24 * (1 + sym.DELTA) / sym.DELTA
    printed_outer, printed_inner = sym.printed_simply_supported_step()
    assert sp.simplify(outer * norm - printed_outer) == 0
    assert sp.simplify(inner * norm - printed_inner) == 0


def test_printed_constants_that_differ_from_the_thesis_conditions_solve():
    # Eq A.6h lacks the factor delta in D2; Eq A.12f's B1 = B2 is not what w'' continuity gives.
    assert set(sym.printed_constants_that_differ(SS)) == {"D2"}
    solved, printed = sym.printed_constants_that_differ(SS)["D2"]
    assert sp.simplify(solved - sym.DELTA * printed) == 0
    assert {"B1", "B2", "D2"} <= set(sym.printed_constants_that_differ(CL))
    consts = sym.step_constants(CL, "thesis")
    assert sp.simplify(consts["B1"] - consts["B2"]) != 0
    # ... and B1 = B2 in place of w'' continuity yields every printed constant of Eqs A.12
    misapplied = sym.step_constants(CL, "a12f")
    printed = sym.printed_step_constants(CL)
    assert all(sp.simplify(misapplied[k] - printed[k]) == 0 for k in sym.CONSTANT_NAMES)


# --- worst cases against Eqs 2.4, A.9, A.15 -----------------------------------------------


@pytest.mark.parametrize("continuity", imp.CONTINUITIES)
def test_simply_supported_worst_step_is_eq_2_4(continuity):
    delta = 0.1
    worst = imp.worst_step(SS, delta, continuity, alpha_grid_points=101)
    factor = worst.error * (1 + delta) / delta
    for key in ("imperfection_eq24_factor", "imperfection_a09_factor"):
        assert rounds_to(factor, key)
    assert rounds_to(worst.alpha, "imperfection_eq24_alpha")
    assert rounds_to(worst.x_over_l, "imperfection_eq24_x")


@pytest.mark.parametrize("delta", [-0.5, -0.1, 0.01, 0.1, 1.0, 10.0])
def test_clamped_worst_step_is_the_full_width_not_eq_a15(delta):
    worst = imp.worst_step(CL, delta, "beam", alpha_grid_points=201)
    factor = worst.error * (1 + delta) / delta / imp.uniform_deflection(CL, 1.0)
    assert worst.alpha == pytest.approx(1.0)
    assert factor == pytest.approx(1.0, rel=1e-12)
    assert not rounds_to(factor, "imperfection_a15_factor")  # the ledger keeps the gap


@pytest.mark.parametrize("delta", [0.01, 0.1, 0.5, 3.0])
def test_a12f_condition_numeric_solve_equals_its_symbolic_closed_form(delta):
    # The numeric step solver with Eq A.12f's B1 = B2 gives the symbolic solve's quartics.
    consts = sym.step_constants(CL, "a12f")
    for alpha in (0.2, 0.4, 0.9):
        sol = imp.solve_step(CL, delta, alpha, "a12f")
        at = {sym.ALPHA: alpha, sym.DELTA: delta}
        for poly, idx, e in ((sol.outer, "1", 1.0), (sol.inner, "2", 1.0 + delta)):
            want = [
                float(consts["D" + idx].subs(at)),
                float(consts["C" + idx].subs(at)),
                float(consts["B" + idx].subs(at)) / 2,
                float(consts["A" + idx].subs(at)) / 6,
                1 / (24 * e),
            ]
            assert np.allclose(poly.coef, want, rtol=1e-12, atol=1e-15)
        # B1 = B2 holds, and w'' (hence the moment) jumps at the step: the slip of Eq A.12f
        assert sol.outer.deriv(2)(0.0) == pytest.approx(sol.inner.deriv(2)(0.0), abs=1e-14)
        assert abs(sol.interface_jumps()["moment"]) > 1e-6


@pytest.mark.parametrize("delta", [0.01, 0.1, 1.0])
def test_a12f_worst_step_reproduces_eq_a15_and_its_exact_optimum(delta):
    # Symbolically the normalised centre error under B1 = B2 is alpha (8 - 18 alpha + 16 alpha^2
    # - 5 alpha^3), stationary at alpha = 2/5 with 152/125: the numeric search must find it.
    centre = sym.normalized_centre_error(CL, "a12f")
    assert (
        sp.expand(centre - sym.ALPHA * (8 - 18 * sym.ALPHA + 16 * sym.ALPHA**2 - 5 * sym.ALPHA**3))
        == 0
    )
    assert centre.subs(sym.ALPHA, sp.Rational(2, 5)) == sp.Rational(152, 125)
    worst = imp.worst_step(CL, delta, "a12f", alpha_grid_points=101)
    factor = worst.error * (1 + delta) / delta / imp.uniform_deflection(CL, 1.0)
    # At a smooth maximum f(alpha) - f* ~ -c (alpha - 0.4)^2 is lost in round-off once
    # |alpha - 0.4| < sqrt(machine eps) ~ 1.5e-8: the location is fixed only to about that.
    assert worst.alpha == pytest.approx(0.4, abs=1e-7)
    assert factor == pytest.approx(152 / 125, rel=1e-12)
    assert worst.x_over_l == pytest.approx(1.0)
    assert rounds_to(factor, "imperfection_a15_factor")
    assert rounds_to(worst.alpha, "imperfection_a15_alpha")
    assert rounds_to(worst.x_over_l, "imperfection_a15_x")


def test_printed_eq_a14b_is_where_152_over_125_comes_from():
    centre = sym.printed_clamped_step()[1].subs(sym.X, 1)
    alpha = PUB["imperfection_a15_alpha"]["value"]
    assert float(centre.subs(sym.ALPHA, alpha)) == pytest.approx(
        PUB["imperfection_a15_factor"]["value"], rel=1e-12
    )
    assert float(sp.diff(centre, sym.ALPHA).subs(sym.ALPHA, alpha)) == pytest.approx(0, abs=1e-12)
    # ... and it breaks the thesis's own condition that w'' be continuous at the step
    assert abs(sym.printed_step_residuals(CL, alpha)["curvature"]) > 1.0
    # while the thesis's conditions, solved, peak at alpha = 1 with factor 1
    assert imp.worst_step(CL, 0.1, "thesis", 101).alpha == pytest.approx(1.0)


# --- sinusoid, Eqs A.16-A.22 --------------------------------------------------------------


def test_first_order_sine_matches_eq_a22():
    peak = imp.sine_error_maximum(CL, None, 1)
    assert rounds_to(peak.magnitude, "imperfection_a22_coefficient")
    assert rounds_to(peak.magnitude / imp.uniform_deflection(CL, 1.0), "imperfection_a22_ratio")
    assert rounds_to(peak.x_over_l, "imperfection_a22_x_n1")
    largest = max((1, 3, 5, 7), key=lambda n: imp.sine_error_maximum(CL, None, n).magnitude)
    assert rounds_to(largest, "imperfection_a22_n")


@pytest.mark.parametrize("n", [1, 3, 5, 7])
def test_first_order_sine_equals_symbolic_and_printed_eq_a20(n):
    w1 = sym.sine_first_order_deflection().subs(sym.N, n)
    printed = sym.printed_sine_first_order().subs(sym.N, n)
    x = np.linspace(0, 1, 9)
    numeric = imp.sine_first_order_error(CL, n, x)
    exact = -np.array([float(w1.subs(sym.X, xi)) for xi in x])
    assert np.allclose(numeric, exact, rtol=1e-10, atol=1e-14)
    assert np.allclose(exact, -np.array([float(printed.subs(sym.X, xi)) for xi in x]), atol=1e-14)


def test_sine_peaks_inside_the_span_for_n_3_and_7():
    # The thesis says the peak is always at x = L; the first-order profiles say otherwise.
    for n in (3, 7):
        peak = imp.sine_error_maximum(CL, None, n)
        assert peak.x_over_l < 0.9
        assert not rounds_to(peak.x_over_l, f"imperfection_a22_x_n{n}")


@pytest.mark.parametrize("support", imp.SUPPORTS)
def test_exact_sine_tends_to_first_order_as_delta_vanishes(support):
    first = imp.sine_first_order_error(support, 1, X)
    for delta, tol in ((1e-3, 2e-3), (1e-4, 2e-4)):
        exact = imp.sine_error(support, delta, 1, X) / delta
        assert np.max(np.abs(exact - first)) < tol * np.max(np.abs(first))


def _bvp_centre_deflection(support, delta, n):
    # State (w, w', M, V) with w'' = M/EI, M' = V, V' = Q: a third, independent method.
    def ei(x):
        return 1 + delta * np.sin(n * np.pi * x / 2)

    def rhs(x, y):
        return np.vstack([y[1], y[2] / ei(x), y[3], np.ones_like(x)])

    def bc(a, b):
        end = a[1] if support == CL else a[2]
        return np.array([a[0], end, b[1], b[3]])

    x = np.linspace(0, 1, 101)
    sol = solve_bvp(rhs, bc, x, np.zeros((4, x.size)), tol=1e-10, max_nodes=100000)
    assert sol.success
    return float(sol.sol(1.0)[0])


@pytest.mark.parametrize("support", imp.SUPPORTS)
@pytest.mark.parametrize("n", [1, 7])
def test_exact_sine_agrees_with_solve_bvp(support, n):
    delta = 0.3
    w_bvp = _bvp_centre_deflection(support, delta, n)
    eps = imp.uniform_deflection(support, 1.0) - w_bvp
    assert float(imp.sine_error(support, delta, n, np.array([1.0]))[0]) == pytest.approx(
        eps, rel=1e-7
    )


def test_thesis_ordering_of_the_three_cases():
    delta = 0.1
    ss = imp.max_error_coefficient(SS, delta)
    cl = imp.max_error_coefficient(CL, delta)
    sine = imp.max_error_coefficient(CL, delta, shape="sine")
    assert ss > cl > sine > 0


# --- scaling and API ----------------------------------------------------------------------


@settings(max_examples=20, deadline=None)
@given(
    support=supports,
    delta=st.floats(min_value=0.01, max_value=0.9),
    length=st.floats(min_value=10.0, max_value=500.0),
)
def test_error_scales_with_fourth_power_of_length(support, delta, length):
    load, ei0 = 2.5, 1.3e8
    one = imp.max_error_m(support, delta, length, load, ei0)
    two = imp.max_error_m(support, delta, 2 * length, load, ei0)
    assert two / one == pytest.approx(16.0, rel=1e-12)
    # the dimensional quadrature solve agrees with the coefficient
    numeric = imp.solve_flexibility(
        imp.step_stiffness(ei0, delta, 1.0, length), support, length, load
    )
    w0 = imp.uniform_deflection(support, 1.0) * load * length**4 / ei0
    assert w0 - float(numeric.deflection_m(np.array([length]))[0]) == pytest.approx(
        one, rel=1e-10, abs=0.0
    )


def test_softer_section_gives_larger_error_than_stiffer():
    assert imp.max_error_coefficient(SS, -0.1) > imp.max_error_coefficient(SS, 0.1)


def test_bad_inputs_raise():
    with pytest.raises(ValueError):
        imp.max_error_coefficient("pinned", 0.1)
    with pytest.raises(ValueError):
        imp.max_error_coefficient(SS, -1.0)
    with pytest.raises(ValueError):
        imp.solve_step(SS, 0.1, 1.5)
    with pytest.raises(ValueError):
        imp.sine_stiffness(1.0, 0.1, 2, 1.0)
    with pytest.raises(SolverError):
        imp.solve_flexibility(lambda x: 1.0 - 2.0 * x, CL, 1.0, 1.0)


@settings(max_examples=30, deadline=None)
@given(support=supports, delta=deltas, alpha=st.floats(min_value=0.01, max_value=1.0))
def test_step_error_peaks_at_the_centre(support, delta, alpha):
    # Sec 2.1 / App A: the largest error lies in the inner part, at x = L, for every alpha.
    peak = imp.step_error_maximum(imp.solve_step(support, delta, alpha))
    assert peak.x_over_l == pytest.approx(1.0)
    assert peak.error > 0


# --- beyond the source: worst distribution of a given amplitude ---------------------------


@pytest.mark.parametrize("delta", [0.05, 0.1, 0.4])
def test_worst_distribution_simply_supported_is_uniform(delta):
    w0 = imp.uniform_deflection(SS, 1.0)
    stiffer = imp.worst_distribution(SS, delta, (0, 1))
    assert stiffer.bands == ((0.0, 1.0),)
    assert stiffer.error == pytest.approx(w0 * delta / (1 + delta), rel=1e-12)
    either = imp.worst_distribution(SS, delta, (-1, 1))
    assert either.bands == ()
    assert abs(either.error) == pytest.approx(w0 * delta / (1 - delta), rel=1e-12)
    assert stiffer.first_order == pytest.approx(w0 * delta, rel=1e-12)


def test_worst_distribution_clamped_beats_the_step_and_random_shapes():
    delta = 0.1
    worst = imp.worst_distribution(CL, delta, (0, 1))
    step = imp.worst_step(CL, delta, "beam", 101)
    assert step.error < worst.error < 1.01 * step.error
    # the band left nominal lies between the zeros of M_Q and m of the uniform beam
    (a0, b0), (a1, b1) = worst.bands
    assert a0 == 0.0 and b1 == 1.0
    assert b0 == pytest.approx(1 - 1 / np.sqrt(3), abs=2e-3) and a1 == pytest.approx(0.5, abs=2e-3)
    rng = np.random.default_rng(1)
    w0 = imp.uniform_deflection(CL, 1.0)
    for _ in range(100):
        cuts = np.sort(rng.uniform(0, 1, rng.integers(1, 5)))
        levels = rng.integers(0, 2, cuts.size + 1)

        def stiffness(x, cuts=cuts, levels=levels):
            return 1 + delta * levels[np.searchsorted(cuts, x, side="right")]

        beam = imp.solve_flexibility(stiffness, CL, 1.0, 1.0, breakpoints_m=list(cuts))
        error = w0 - float(beam.deflection_m(np.array([1.0]))[0])
        assert abs(error) <= worst.error * (1 + 1e-12)


@pytest.mark.parametrize("sense", ["max", "min"])
def test_signed_sine_extremes_agree_with_a_dense_grid(sense):
    x = np.linspace(0.0, 1.0, 4001)
    eps = imp.sine_first_order_error(CL, 3, x)
    peak = imp.sine_error_maximum(CL, None, 3, sense=sense)
    i = np.argmax(eps) if sense == "max" else np.argmin(eps)
    assert peak.x_over_l == pytest.approx(x[i], abs=5e-4)
    assert peak.error == pytest.approx(eps[i], rel=1e-6)
    with pytest.raises(ValueError):
        imp.sine_error_maximum(CL, None, 3, sense="median")


def test_no_reading_of_the_sine_error_peaks_at_x_equal_l_for_every_n():
    # Figures: "the maximum displacement error always occurs at x = L". Each reading
    # of the maximum puts some n's peak elsewhere (the ledger's claim); n = 1 is at x = L for
    # |eps| of either solution, and the exact solution at delta = 0.1 moves n = 3's peak to L.
    at_l = {}
    for n in (1, 3, 5, 7):
        for reading, peak in imp.sine_peak_search(CL, 0.1, n).items():
            at_l.setdefault(reading, set())
            if abs(peak.x_over_l - 1.0) < 5e-3:
                at_l[reading].add(n)
    assert set(at_l) == {"first_order_abs", "first_order_max", "first_order_min", "exact_abs"}
    assert all(ns != {1, 3, 5, 7} for ns in at_l.values())
    assert at_l["first_order_abs"] == {1, 5} and at_l["exact_abs"] == {1, 3, 5}
