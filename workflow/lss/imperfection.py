"""Displacement error of a uniformly loaded beam whose bending stiffness EI is imperfect.

Freeman (seed 000) sec. 2.1 and Appendix A: a beam of length 2L under a uniform load Q0 is
designed with the nominal stiffness E0*I0, but its real stiffness carries an imperfection of
relative amplitude delta, either a central step of width 2*alpha*L (EI = E0*I0*(1 + delta) on
L*(1 - alpha) <= x <= L*(1 + alpha)) or a sinusoid EI = E0*I0*(1 + delta*sin(n*pi*x/(2L))).
The displacement error is eps(x) = w0(x) - w(x): the nominal deflection minus the real one.

Only the half x in [0, L] is solved; symmetry gives w'(L) = 0 and zero shear at x = L. Ends are
simply supported (w = 0, moment = 0) or clamped (w = 0, w' = 0).

Two solvers, independent of each other:

* the step is solved exactly: on each side of the step w is a quartic with four constants, and
  eight conditions (two at the end, two at the centre, four at the step) fix them;
* any EI(x) (the sinusoid, or the step again as a check) is solved by the flexibility method:
  the moment M(x) is known from statics up to the clamp moment, w'' = M/EI, and the clamp moment
  and the end slope follow from w'(0) and w'(L) = 0; the integrals use composite Gauss-Legendre
  quadrature split at the discontinuities of EI.

At the step, beam theory makes w, w', the moment EI*w'' and the shear (EI*w'')' continuous
(``continuity="beam"``). The thesis (Eqs 2.3a-d, A.6e-f, A.12e-f) makes w, w', w'' and w'''
continuous instead (``continuity="thesis"``); both are offered so that the difference can be
measured. The clamped solution that the thesis prints (Eqs A.12-A.14) follows from Eq A.12f's
B1 = B2 (equal coefficients of x^2/2 in the two quartics) in place of w'' continuity, with w'''
continuity kept (``continuity="a12f"``): it reproduces the printed constants and the printed
worst case of Eq A.15, so that the slip can be measured against the exact solution.

Results are in units of Q0*L**4/(E0*I0) (L the half-length) unless a function says otherwise.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cache

import numpy as np
from numpy.polynomial import Polynomial
from scipy.optimize import minimize_scalar

from lss.errors import SolverError

SUPPORTS = ("simply_supported", "clamped")
CONTINUITIES = ("beam", "thesis", "a12f")
SHAPES = ("step", "sine")


def _check_support(support: str) -> None:
    if support not in SUPPORTS:
        raise ValueError(f"support must be one of {SUPPORTS}, got {support!r}")


def _check_delta(delta: float) -> None:
    if not math.isfinite(delta) or delta <= -1.0:
        raise ValueError(f"delta must be finite and > -1 (EI must stay positive), got {delta!r}")


# --------------------------------------------------------------------------------------------
# Uniform beam


def uniform_deflection(support: str, x_over_l) -> np.ndarray:
    """Deflection of the uniform beam, w0/(Q0 L^4/(E0 I0)), at x/L (Eqs A.4 and A.10)."""
    return _uniform_polynomial(support)(np.asarray(x_over_l, dtype=float))


def uniform_coefficients(support: str) -> tuple[float, ...]:
    """Coefficients of (x/L)^0..4 in w0/(Q0 L^4/(E0 I0)), solved like the imperfect beam."""
    return tuple(float(c) for c in _uniform_polynomial(support).coef)


@cache
def _uniform_polynomial(support: str) -> Polynomial:
    _check_support(support)
    return _step_polynomials(support, 0.0, 1.0, "beam")[1]


# --------------------------------------------------------------------------------------------
# Central step: exact piecewise-polynomial solve


@dataclass(frozen=True)
class StepSolution:
    """Exact solution on the half-beam for a central step in EI (all in units of Q0, L, E0I0).

    ``outer`` holds on 0 <= x/L <= 1 - alpha (EI = E0 I0), ``inner`` on 1 - alpha <= x/L <= 1
    (EI = E0 I0 (1 + delta)).
    """

    support: str
    delta: float
    alpha: float
    continuity: str
    outer: Polynomial
    inner: Polynomial

    @property
    def step_x_over_l(self) -> float:
        return 1.0 - self.alpha

    def deflection(self, x_over_l) -> np.ndarray:
        x = np.asarray(x_over_l, dtype=float)
        return np.where(x < self.step_x_over_l, self.outer(x), self.inner(x))

    def error(self, x_over_l) -> np.ndarray:
        """eps = w0 - w, in units of Q0 L^4/(E0 I0)."""
        x = np.asarray(x_over_l, dtype=float)
        return uniform_deflection(self.support, x) - self.deflection(x)

    def interface_jumps(self) -> dict[str, float]:
        """Jumps (inner minus outer) at the step of w, w', moment EI w'' and shear (EI w'')'.

        Units: Q0 L^4/(E0 I0), Q0 L^3/(E0 I0), Q0 L^2 and Q0 L. Beam theory needs all four to
        vanish; a non-zero moment or shear jump is a couple or a point force that the solution
        applies at the step although no such load exists.
        """
        xs = self.step_x_over_l
        ei_in = 1.0 + self.delta
        return {
            "w": float(self.inner(xs) - self.outer(xs)),
            "slope": float(self.inner.deriv(1)(xs) - self.outer.deriv(1)(xs)),
            "moment": float(ei_in * self.inner.deriv(2)(xs) - self.outer.deriv(2)(xs)),
            "shear": float(ei_in * self.inner.deriv(3)(xs) - self.outer.deriv(3)(xs)),
        }


def solve_step(support: str, delta: float, alpha: float, continuity: str = "beam") -> StepSolution:
    """Solve the half-beam with a central step of amplitude ``delta`` and half-width ``alpha``."""
    _check_support(support)
    _check_delta(delta)
    if not 0.0 <= alpha <= 1.0:
        raise ValueError(f"alpha must lie in [0, 1], got {alpha!r}")
    if continuity not in CONTINUITIES:
        raise ValueError(f"continuity must be one of {CONTINUITIES}, got {continuity!r}")
    outer, inner = _step_polynomials(support, delta, alpha, continuity)
    return StepSolution(support, float(delta), float(alpha), continuity, outer, inner)


def _step_polynomials(
    support: str, delta: float, alpha: float, continuity: str
) -> tuple[Polynomial, Polynomial]:
    """Both quartics: w_i = x^4/(24 e_i) + a_i x^3/6 + b_i x^2/2 + c_i x + d_i, e_i = EI_i/E0I0."""
    stiffness = (1.0, 1.0 + delta)
    xs = 1.0 - alpha

    def basis(order: int, x: float) -> list[float]:
        # d^order/dx^order of (x^3/6, x^2/2, x, 1): the terms multiplying (a, b, c, d).
        return [
            [x**3 / 6, x**2 / 2, x, 1.0],
            [x**2 / 2, x, 1.0, 0.0],
            [x, 1.0, 0.0, 0.0],
            [1.0, 0.0, 0.0, 0.0],
        ][order]

    def row(segment: int, order: int, x: float, scale: float = 1.0) -> np.ndarray:
        out = np.zeros(8)
        out[4 * segment : 4 * segment + 4] = np.multiply(scale, basis(order, x))
        return out

    def particular(segment: int, order: int, x: float, scale: float = 1.0) -> float:
        # d^order/dx^order of x^4/(24 e), the load term of the beam equation e w'''' = 1.
        value = [x**4 / 24, x**3 / 6, x**2 / 2, x][order]
        return scale * value / stiffness[segment]

    rows, rhs = [], []

    def condition(terms):
        # terms: list of (segment, order, x, scale); sum of scaled derivatives must vanish.
        rows.append(sum(row(*t) for t in terms))
        rhs.append(-sum(particular(*t) for t in terms))

    end_order = 2 if support == "simply_supported" else 1
    condition([(0, 0, 0.0)])
    condition([(0, end_order, 0.0)])
    condition([(1, 1, 1.0)])
    condition([(1, 3, 1.0)])
    condition([(0, 0, xs), (1, 0, xs, -1.0)])
    condition([(0, 1, xs), (1, 1, xs, -1.0)])
    if continuity == "beam":
        condition([(0, 2, xs, stiffness[0]), (1, 2, xs, -stiffness[1])])
        condition([(0, 3, xs, stiffness[0]), (1, 3, xs, -stiffness[1])])
    elif continuity == "a12f":
        # B1 = B2: at x = 0 the second derivative of (x^3/6, x^2/2, x, 1) is (0, 1, 0, 0), so
        # order 2 at x = 0 picks out b alone; the load term x^2/(2 e) vanishes there.
        condition([(0, 2, 0.0), (1, 2, 0.0, -1.0)])
        condition([(0, 3, xs), (1, 3, xs, -1.0)])
    else:
        condition([(0, 2, xs), (1, 2, xs, -1.0)])
        condition([(0, 3, xs), (1, 3, xs, -1.0)])
    try:
        coef = np.linalg.solve(np.array(rows), np.array(rhs))
    except np.linalg.LinAlgError as exc:
        raise SolverError(
            f"step-imperfection system singular for support={support}, delta={delta}, "
            f"alpha={alpha}, continuity={continuity}"
        ) from exc
    polys = []
    for segment in (0, 1):
        a, b, c, d = coef[4 * segment : 4 * segment + 4]
        polys.append(Polynomial([d, c, b / 2, a / 6, 1 / (24 * stiffness[segment])]))
    return polys[0], polys[1]


@dataclass(frozen=True)
class ErrorMaximum:
    """Largest |eps| over the half-beam: where it lies and its signed value."""

    x_over_l: float
    error: float  # signed eps = w0 - w at x_over_l, units Q0 L^4/(E0 I0)

    @property
    def magnitude(self) -> float:
        return abs(self.error)


def step_error_maximum(solution: StepSolution) -> ErrorMaximum:
    """Exact maximum of |eps| over 0 <= x/L <= 1 from the stationary points of each quartic."""
    w0 = _uniform_polynomial(solution.support)
    xs = solution.step_x_over_l
    candidates = [0.0, xs, 1.0]
    for poly, (lo, hi) in ((w0 - solution.outer, (0.0, xs)), (w0 - solution.inner, (xs, 1.0))):
        for root in poly.deriv(1).roots():
            if abs(root.imag) < 1e-12 and lo <= root.real <= hi:
                candidates.append(float(root.real))
    x = np.array(candidates)
    eps = solution.error(x)
    best = int(np.argmax(np.abs(eps)))
    return ErrorMaximum(float(x[best]), float(eps[best]))


@dataclass(frozen=True)
class WorstStep:
    """The step width that maximises the largest |eps|, for a given support and delta."""

    alpha: float
    x_over_l: float
    error: float


def worst_step(
    support: str, delta: float, continuity: str = "beam", alpha_grid_points: int = 401
) -> WorstStep:
    """Search alpha in [0, 1] for the largest max |eps| (grid, then bounded refinement)."""
    if alpha_grid_points < 3:
        raise ValueError("alpha_grid_points must be at least 3")
    if delta == 0.0:
        return WorstStep(1.0, 1.0, 0.0)

    def magnitude(alpha: float) -> float:
        return step_error_maximum(solve_step(support, delta, alpha, continuity)).magnitude

    grid = np.linspace(0.0, 1.0, alpha_grid_points)
    values = np.array([magnitude(a) for a in grid])
    i = int(np.argmax(values))
    best_alpha = float(grid[i])
    if 0 < i < len(grid) - 1:
        found = minimize_scalar(
            lambda a: -magnitude(a),
            bounds=(grid[i - 1], grid[i + 1]),
            method="bounded",
            options={"xatol": 1e-10},
        )
        if not found.success:
            raise SolverError(
                f"alpha refinement failed for support={support}, delta={delta}, "
                f"continuity={continuity}: {found.message}"
            )
        if -found.fun >= values[i]:
            best_alpha = float(found.x)
    peak = step_error_maximum(solve_step(support, delta, best_alpha, continuity))
    return WorstStep(best_alpha, peak.x_over_l, peak.error)


# --------------------------------------------------------------------------------------------
# Any EI(x): flexibility method with quadrature


_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(20)


def _panels(a: float, b: float, breakpoints: Sequence[float], panels: int) -> np.ndarray:
    edges = np.linspace(a, b, max(1, panels) + 1)
    inside = [p for p in breakpoints if a < p < b]
    return np.unique(np.concatenate([edges, inside]))


def _integrate(f: Callable[[np.ndarray], np.ndarray], edges: np.ndarray) -> float:
    lo, hi = edges[:-1, None], edges[1:, None]
    half = (hi - lo) / 2
    nodes = lo + half * (_GAUSS_X[None, :] + 1)
    return float(np.sum(half * _GAUSS_W[None, :] * f(nodes)))


@dataclass(frozen=True)
class FlexibilitySolution:
    """Half-beam deflection for an arbitrary EI(x), dimensional (SI)."""

    support: str
    half_length_m: float
    load_n_per_m: float
    stiffness_n_m2: Callable[[np.ndarray], np.ndarray]
    breakpoints_m: tuple[float, ...]
    clamp_moment_n_m: float
    end_slope_rad: float
    panels: int

    def moment_n_m(self, x_m) -> np.ndarray:
        x = np.asarray(x_m, dtype=float)
        return self.load_n_per_m * (x**2 / 2 - self.half_length_m * x) + self.clamp_moment_n_m

    def curvature(self, x_m) -> np.ndarray:
        return self.moment_n_m(x_m) / self.stiffness_n_m2(np.asarray(x_m, dtype=float))

    def deflection_m(self, x_m) -> np.ndarray:
        """w(x) = w'(0) x + integral_0^x (x - s) w''(s) ds."""
        xs = np.atleast_1d(np.asarray(x_m, dtype=float))
        out = np.empty_like(xs)
        for k, x in enumerate(xs):
            if x == 0.0:
                out[k] = 0.0
                continue
            edges = _panels(0.0, x, self.breakpoints_m, self.panels)
            out[k] = self.end_slope_rad * x + _integrate(
                lambda s, x=x: (x - s) * self.curvature(s), edges
            )
        return out.reshape(np.shape(x_m))


def solve_flexibility(
    stiffness_n_m2: Callable[[np.ndarray], np.ndarray],
    support: str,
    half_length_m: float,
    load_n_per_m: float,
    breakpoints_m: Sequence[float] = (),
    panels: int = 16,
) -> FlexibilitySolution:
    """Deflection of the half-beam with stiffness EI(x) (vectorised callable, N m^2).

    Moment M(x) = Q0 (x^2/2 - L x) + M_c (zero shear at the centre; M_c the clamp moment,
    zero for simple supports). Clamped: w'(0) = 0 and w'(L) = 0 give M_c from
    integral M/EI = 0. Simply supported: w'(0) = -integral_0^L M/EI.
    """
    _check_support(support)
    if not (half_length_m > 0 and math.isfinite(half_length_m)):
        raise ValueError(f"half_length_m must be positive, got {half_length_m!r}")
    edges = _panels(0.0, half_length_m, breakpoints_m, panels)
    length, load = half_length_m, load_n_per_m

    def static_moment(x):
        return load * (x**2 / 2 - length * x)

    def flexibility(x):
        ei = stiffness_n_m2(x)
        if np.any(~np.isfinite(ei)) or np.any(ei <= 0):
            raise SolverError(
                f"bending stiffness not positive on the beam (support={support}, "
                f"half_length_m={half_length_m})"
            )
        return 1.0 / ei

    if support == "clamped":
        clamp = -_integrate(lambda x: static_moment(x) * flexibility(x), edges) / _integrate(
            flexibility, edges
        )
        slope = 0.0
    else:
        clamp = 0.0
        slope = -_integrate(lambda x: static_moment(x) * flexibility(x), edges)
    return FlexibilitySolution(
        support, length, load, stiffness_n_m2, tuple(breakpoints_m), clamp, slope, panels
    )


def step_stiffness(
    ei0_n_m2: float, delta: float, alpha: float, half_length_m: float
) -> Callable[[np.ndarray], np.ndarray]:
    """EI(x) on the half-beam for the central step (Figure 2-1)."""
    start = half_length_m * (1.0 - alpha)
    return lambda x: np.where(np.asarray(x) >= start, ei0_n_m2 * (1.0 + delta), ei0_n_m2)


def sine_stiffness(
    ei0_n_m2: float, delta: float, half_waves: int, half_length_m: float
) -> Callable[[np.ndarray], np.ndarray]:
    """EI(x) = E0 I0 (1 + delta sin(n pi x / 2L)) (Eq A.16); n odd keeps it symmetric."""
    if half_waves < 1 or half_waves % 2 == 0:
        raise ValueError(f"half_waves must be a positive odd integer, got {half_waves!r}")
    k = half_waves * math.pi / (2.0 * half_length_m)
    return lambda x: ei0_n_m2 * (1.0 + delta * np.sin(k * np.asarray(x)))


def sine_error(support: str, delta: float, half_waves: int, x_over_l) -> np.ndarray:
    """eps = w0 - w for the sinusoidal imperfection, exact in delta, units Q0 L^4/(E0 I0)."""
    _check_delta(delta)
    if abs(delta) >= 1.0:
        raise ValueError(f"a sinusoid of amplitude |delta| >= 1 makes EI vanish: {delta!r}")
    solution = solve_flexibility(sine_stiffness(1.0, delta, half_waves, 1.0), support, 1.0, 1.0)
    x = np.asarray(x_over_l, dtype=float)
    return uniform_deflection(support, x) - solution.deflection_m(x)


def sine_first_order_error(support: str, half_waves: int, x_over_l) -> np.ndarray:
    """d eps/d delta at delta = 0 (the thesis's first perturbation term, Eqs A.17-A.21).

    Linearising w'' = M/(E0 I0 (1 + delta s)) with s = sin(n pi x/2L): the first-order
    curvature is M1 - s M0, where M0 is the uniform moment and M1 the first-order change of
    the clamp moment; it is integrated with the same quadrature as the exact solution.
    """
    _check_support(support)
    shape = sine_stiffness(1.0, 1.0, half_waves, 1.0)

    def s(x):
        return shape(x) - 1.0

    m0 = _uniform_moment(support)
    edges = _panels(0.0, 1.0, (), 16)
    if support == "clamped":
        m1 = _integrate(lambda x: s(x) * m0(x), edges)  # keeps integral of w1'' zero
        slope = 0.0
    else:
        m1 = 0.0
        slope = -_integrate(lambda x: -s(x) * m0(x), edges)

    def curvature(x):
        return m1 - s(x) * m0(x)

    x = np.atleast_1d(np.asarray(x_over_l, dtype=float))
    w1 = np.array(
        [
            0.0
            if xi == 0.0
            else slope * xi
            + _integrate(lambda t, xi=xi: (xi - t) * curvature(t), _panels(0, xi, (), 16))
            for xi in x
        ]
    )
    return (-w1).reshape(np.shape(x_over_l))


def _uniform_moment(support: str) -> Callable[[np.ndarray], np.ndarray]:
    clamp = 1.0 / 3.0 if support == "clamped" else 0.0
    return lambda x: x**2 / 2 - x + clamp


# How an extreme of eps is scored: |eps|, the signed eps, or -eps.
SENSES = {"abs": np.abs, "max": lambda v: np.asarray(v), "min": lambda v: -np.asarray(v)}


def sine_error_maximum(
    support: str,
    delta: float | None,
    half_waves: int,
    grid_points: int = 201,
    sense: str = "abs",
) -> ErrorMaximum:
    """Largest |eps| over the half-beam for the sinusoid; ``delta=None`` gives the first-order
    coefficient (eps per unit delta). Grid search refined by a bounded scalar search.

    ``sense="abs"`` maximises |eps|; ``"max"`` the signed eps and ``"min"`` -eps (the extreme
    of either sign, for reading a plot of the signed error)."""
    if sense not in SENSES:
        raise ValueError(f"sense must be one of {tuple(SENSES)}, got {sense!r}")
    score = SENSES[sense]

    def profile(x):
        if delta is None:
            return sine_first_order_error(support, half_waves, x)
        return sine_error(support, delta, half_waves, x)

    grid = np.linspace(0.0, 1.0, grid_points)
    values = profile(grid)
    i = int(np.argmax(score(values)))
    x_best, eps_best = float(grid[i]), float(values[i])
    if 0 < i < grid_points - 1:
        found = minimize_scalar(
            lambda x: -float(score(profile(np.array([x])))[0]),
            bounds=(grid[i - 1], grid[i + 1]),
            method="bounded",
            options={"xatol": 1e-10},
        )
        if found.success and -found.fun > float(score(np.array([eps_best]))[0]):
            x_best = float(found.x)
            eps_best = float(profile(np.array([x_best]))[0])
    return ErrorMaximum(x_best, eps_best)


def sine_peak_search(
    support: str, delta: float, half_waves: int, grid_points: int = 201
) -> dict[str, ErrorMaximum]:
    """Where the sinusoid's error peaks, under each reading of "the maximum displacement error".

    Keys: ``first_order_abs`` (largest |eps| of the first-order term, the thesis's method),
    ``first_order_max`` and ``first_order_min`` (the extremes of the signed first-order error),
    ``exact_abs`` (largest |eps| of the exact solution at ``delta``).
    """
    out = {
        f"first_order_{sense}": sine_error_maximum(support, None, half_waves, grid_points, sense)
        for sense in SENSES
    }
    out["exact_abs"] = sine_error_maximum(support, delta, half_waves, grid_points)
    return out


# --------------------------------------------------------------------------------------------
# Beyond the source: the worst stiffness distribution of a given amplitude


@dataclass(frozen=True)
class WorstDistribution:
    """Largest centre error over all EI(x) with E0 I0 (1 + delta s(x)), s(x) in a set of values.

    ``values`` is (0, 1) (stiffening only, like the thesis's step) or (-1, 1) (either way).
    ``bands`` are the intervals of x/L (half-beam) where s = +1; s = -1 (or 0) elsewhere.
    ``error`` is the exact signed centre error, ``first_order`` its linearised estimate.
    """

    support: str
    delta: float
    values: tuple[int, int]
    bands: tuple[tuple[float, float], ...]
    error: float
    first_order: float
    iterations: int


def _moments_and_sign_changes(support: str, stiffness) -> tuple[Callable, list[float]]:
    """M_Q(x) m(x) (load moment times unit-centre-load moment) and where it changes sign.

    By the unit-load theorem w(L) = 2 int_0^L M_Q m / EI dx on the half-beam, so the centre
    deflection falls where EI grows in places with M_Q m > 0 and rises where M_Q m < 0.
    """
    edges = _panels(0.0, 1.0, stiffness.breakpoints, 16)
    if support == "clamped":
        flex = _integrate(lambda x: 1.0 / stiffness(x), edges)
        load_clamp = -_integrate(lambda x: (x**2 / 2 - x) / stiffness(x), edges) / flex
        unit_clamp = _integrate(lambda x: (x / 2) / stiffness(x), edges) / flex
    else:
        load_clamp = unit_clamp = 0.0
    # zeros of x^2/2 - x + M_c and of -x/2 + m_c on [0, 1]
    roots = []
    disc = 1.0 - 2.0 * load_clamp
    if disc >= 0:
        roots.append(1.0 - math.sqrt(disc))
    roots.append(2.0 * unit_clamp)
    changes = sorted(r for r in roots if 0.0 < r < 1.0)

    def product(x):
        return (x**2 / 2 - x + load_clamp) * (-x / 2 + unit_clamp)

    return product, changes


class _PiecewiseStiffness:
    """EI/E0I0 = 1 + delta * s with s constant between breakpoints (vectorised)."""

    def __init__(self, delta: float, breakpoints: Sequence[float], signs: Sequence[int]):
        self.delta = delta
        self.breakpoints = tuple(breakpoints)
        self.signs = tuple(signs)

    def __call__(self, x):
        x = np.asarray(x, dtype=float)
        index = np.searchsorted(np.asarray(self.breakpoints), x, side="right")
        return 1.0 + self.delta * np.asarray(self.signs, dtype=float)[index]


def _signs(product, changes, low: int, high: int, direction: int) -> list[int]:
    """The extreme value of s on each interval between sign changes of M_Q m."""
    edges = np.concatenate([[0.0], changes, [1.0]])
    mids = (edges[:-1] + edges[1:]) / 2
    return [high if direction * product(m) > 0 else low for m in mids]


def _bang_bang(support, delta, low, high, direction, max_iterations):
    uniform = _PiecewiseStiffness(0.0, (), (0,))
    product0, changes0 = _moments_and_sign_changes(support, uniform)
    signs0 = _signs(product0, changes0, low, high, direction)
    start = _PiecewiseStiffness(1.0, changes0, signs0)
    # first order: eps(L) = 2 delta int_0^L M_Q m s dx with the uniform beam's moments
    first = (
        2
        * delta
        * _integrate(lambda x: product0(x) * (start(x) - 1.0), _panels(0.0, 1.0, changes0, 16))
    )
    changes, signs = changes0, signs0
    for iteration in range(1, max_iterations + 1):
        product, new_changes = _moments_and_sign_changes(
            support, _PiecewiseStiffness(delta, changes, signs)
        )
        new_signs = _signs(product, new_changes, low, high, direction)
        # rtol=0: np.allclose's default rtol of 1e-5 would stop the iteration 1e-7 short
        converged = len(new_changes) == len(changes) and np.allclose(
            new_changes, changes, rtol=0.0, atol=1e-13
        )
        changes, signs = new_changes, new_signs
        if converged:
            return changes, signs, first, iteration
    raise SolverError(
        f"worst-distribution iteration did not converge for support={support}, "
        f"delta={delta}, values=({low}, {high}), direction={direction}"
    )


def worst_distribution(
    support: str, delta: float, values: tuple[int, int] = (0, 1), max_iterations: int = 50
) -> WorstDistribution:
    """Bang-bang search for the EI(x) that maximises |eps(L)| (symmetric about the centre).

    At an optimum s(x) takes an extreme value fixed by the sign of M_Q m evaluated with that
    same EI (the derivative of w(L) with respect to EI(x) is -2 M_Q m / EI^2); the fixed point
    is found by iteration, once for each direction of the error, and the larger is returned.
    """
    _check_support(support)
    _check_delta(delta)
    if tuple(values) not in ((0, 1), (-1, 1)):
        raise ValueError(f"values must be (0, 1) or (-1, 1), got {values!r}")
    if not 0 < delta < 1:
        raise ValueError(f"delta must lie in (0, 1) for the worst-distribution search: {delta!r}")
    low, high = values
    uniform_centre = float(uniform_deflection(support, 1.0))
    best = None
    for direction in (+1, -1):  # +1: reduce w (eps > 0); -1: increase w (eps < 0)
        changes, signs, first, iterations = _bang_bang(
            support, delta, low, high, direction, max_iterations
        )
        stiffness = _PiecewiseStiffness(delta, changes, signs)
        solution = solve_flexibility(stiffness, support, 1.0, 1.0, breakpoints_m=changes)
        error = uniform_centre - float(solution.deflection_m(np.array([1.0]))[0])
        edges = np.concatenate([[0.0], changes, [1.0]])
        bands = tuple(
            (float(a), float(b))
            for a, b, sign in zip(edges[:-1], edges[1:], signs, strict=True)
            if sign == 1
        )
        candidate = WorstDistribution(
            support, float(delta), (low, high), bands, error, first, iterations
        )
        if best is None or abs(candidate.error) > abs(best.error):
            best = candidate
    return best


# --------------------------------------------------------------------------------------------
# The interface other stages use


def max_error_coefficient(
    support: str,
    delta: float,
    alpha: float = 1.0,
    shape: str = "step",
    half_waves: int = 1,
    continuity: str = "beam",
) -> float:
    """c such that the largest displacement error over the beam is c * Q0 L^4/(E0 I0).

    L is the half-length (the segment is 2L long). ``shape="step"``: central step of amplitude
    ``delta`` and width 2*alpha*L, exact. ``shape="sine"``: EI = E0 I0 (1 + delta sin(n pi x/2L))
    with ``half_waves`` = n, exact in delta (``alpha`` unused). The default (alpha = 1, the
    whole segment off by delta) is the worst step for both supports under beam theory; see
    :func:`worst_step` for the search over alpha.
    """
    _check_delta(delta)
    if shape not in SHAPES:
        raise ValueError(f"shape must be one of {SHAPES}, got {shape!r}")
    if delta == 0.0:
        return 0.0
    if shape == "step":
        return step_error_maximum(solve_step(support, delta, alpha, continuity)).magnitude
    return sine_error_maximum(support, delta, half_waves).magnitude


def max_error_m(
    support: str,
    delta: float,
    half_length_m: float,
    load_n_per_m: float,
    ei0_n_m2: float,
    alpha: float = 1.0,
    shape: str = "step",
    half_waves: int = 1,
) -> float:
    """Largest displacement error in metres: c * Q0 L^4 / (E0 I0)."""
    c = max_error_coefficient(support, delta, alpha, shape, half_waves)
    return c * load_n_per_m * half_length_m**4 / ei0_n_m2
