"""Closed forms of the Appendix A displacement errors, derived with sympy.

The same half-beam problems as :mod:`lss.imperfection`, solved symbolically: for the step, the
eight constants of the two quartics in terms of alpha and delta; for the sinusoid, the
first-order perturbation w1(x) for general odd n. Lengths are in units of L, deflections in
Q0 L^4/(E0 I0); eps = w0 - w.

The module also holds the thesis's printed expressions (Eqs A.8b, A.14a-b, A.20), transcribed
as equations so that they can be checked against the conditions they claim to satisfy.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

X, ALPHA, DELTA = sp.symbols("x alpha delta", real=True)
N = sp.symbols("n", positive=True, integer=True)


CONSTANT_NAMES = ("A1", "B1", "C1", "D1", "A2", "B2", "C2", "D2")


@cache
def step_constants(support: str, continuity: str) -> dict[str, sp.Expr]:
    """The eight constants of w_i = x^4/(24 e_i) + A_i x^3/6 + B_i x^2/2 + C_i x + D_i.

    Index 1 is the outer part (EI = E0 I0), 2 the inner one (EI = E0 I0 (1 + delta)), as in
    Eqs A.6 and A.12; units Q0 L^(4-k)/(E0 I0) for the coefficient of x^k. ``continuity`` is
    "beam", "thesis" (Eqs 2.3a-d) or "a12f" (Eq A.12f's B1 = B2 instead of w'' continuity).
    """
    symbols = sp.symbols(" ".join(CONSTANT_NAMES))
    a1, b1, c1, d1, a2, b2, c2, d2 = symbols
    e_out, e_in = sp.Integer(1), 1 + DELTA
    w_out = X**4 / (24 * e_out) + a1 * X**3 / 6 + b1 * X**2 / 2 + c1 * X + d1
    w_in = X**4 / (24 * e_in) + a2 * X**3 / 6 + b2 * X**2 / 2 + c2 * X + d2
    xs = 1 - ALPHA

    def d(f, k):
        return sp.diff(f, X, k)

    end_order = 2 if support == "simply_supported" else 1
    conditions = [
        w_out.subs(X, 0),
        d(w_out, end_order).subs(X, 0),
        d(w_in, 1).subs(X, 1),
        d(w_in, 3).subs(X, 1),
        (w_out - w_in).subs(X, xs),
        (d(w_out, 1) - d(w_in, 1)).subs(X, xs),
    ]
    if continuity == "beam":
        conditions += [
            (e_out * d(w_out, 2) - e_in * d(w_in, 2)).subs(X, xs),
            (e_out * d(w_out, 3) - e_in * d(w_in, 3)).subs(X, xs),
        ]
    elif continuity == "a12f":
        # Eq A.12f as printed: B1 = B2 in place of w'' continuity (w''' continuity kept).
        conditions += [b1 - b2, (d(w_out, 3) - d(w_in, 3)).subs(X, xs)]
    else:
        conditions += [
            (d(w_out, 2) - d(w_in, 2)).subs(X, xs),
            (d(w_out, 3) - d(w_in, 3)).subs(X, xs),
        ]
    # The conditions are linear in the constants: a matrix solve, much faster than sp.solve.
    matrix, rhs = sp.linear_eq_to_matrix(conditions, list(symbols))
    solution = matrix.LUsolve(rhs)
    return {name: sp.factor(solution[i]) for i, name in enumerate(CONSTANT_NAMES)}


def _deflections(support: str, constants: dict[str, sp.Expr]) -> tuple[sp.Expr, sp.Expr]:
    c = constants
    w_out = X**4 / 24 + c["A1"] * X**3 / 6 + c["B1"] * X**2 / 2 + c["C1"] * X + c["D1"]
    w_in = (
        X**4 / (24 * (1 + DELTA)) + c["A2"] * X**3 / 6 + c["B2"] * X**2 / 2 + c["C2"] * X + c["D2"]
    )
    return w_out, w_in


@cache
def step_errors(support: str, continuity: str) -> tuple[sp.Expr, sp.Expr]:
    """(eps_outer(x), eps_inner(x)) for the central step, exact rational functions."""
    w_out, w_in = _deflections(support, step_constants(support, continuity))
    w0 = uniform_deflection(support)
    # Rational functions: factor() brings them to lowest terms; simplify() only cost time.
    return sp.factor(w0 - w_out), sp.factor(w0 - w_in)


def uniform_deflection(support: str) -> sp.Expr:
    """w0(x) of the uniform beam (Eqs A.4, A.10)."""
    if support == "simply_supported":
        return (X**4 - 4 * X**3 + 8 * X) / 24
    return (X**4 - 4 * X**3 + 4 * X**2) / 24


def normalized_centre_error(support: str, continuity: str) -> sp.Expr:
    """eps(L) * 24 (1 + delta)/delta, the normalisation of the thesis's figures."""
    inner = step_errors(support, continuity)[1]
    return sp.factor(inner.subs(X, 1) * 24 * (1 + DELTA) / DELTA)


@cache
def sine_first_order_deflection() -> sp.Expr:
    """w1(x) of w = w0 + delta w1 for the clamped beam with EI = E0 I0 (1 + delta sin(n pi x/2L)).

    First order in delta: w1'' = m1 - s (M0), with s = sin(n pi x / 2), M0 = x^2/2 - x + 1/3 the
    uniform clamped moment, and m1 the change of the clamp moment fixed by w1'(1) = w1'(0) = 0.
    """
    xi = sp.symbols("xi", real=True)
    s = sp.sin(N * sp.pi * X / 2)
    moment = X**2 / 2 - X + sp.Rational(1, 3)
    m1 = sp.integrate(s * moment, (X, 0, 1))
    curvature = m1 - s * moment
    slope = sp.integrate(curvature.subs(X, xi), (xi, 0, X))
    # Left unsimplified: it is only evaluated, and simplify() took 0.6 s of the stage.
    return sp.integrate(slope.subs(X, xi), (xi, 0, X))


# ---------------------------------------------------------------------------------------------
# The thesis's printed expressions (normalised by Q0 L^4 delta / (24 E0 I0 (1 + delta)) for
# the step; w1 in units of Q0 L^4/(E0 I0) for the sinusoid), as transcribed from seed 000.


def printed_simply_supported_step() -> tuple[sp.Expr, sp.Expr]:
    """Eqs A.8a and A.8b, normalised."""
    outer = ALPHA * (-4 * X**3 + 4 * X * (3 - ALPHA**2))
    inner = (
        X**4
        - 4 * X**3
        + 6 * X**2 * (1 - ALPHA) ** 2
        + 4 * X * (-1 + 6 * ALPHA - 3 * ALPHA**2)
        + (1 - ALPHA) ** 4
    )
    return outer, inner


def printed_clamped_step() -> tuple[sp.Expr, sp.Expr]:
    """Eqs A.14a and A.14b, normalised."""
    outer = ALPHA * (-4 * X**3 + 4 * X**2 * (3 - 3 * ALPHA + ALPHA**2))
    inner = (
        X**4
        - 4 * X**3
        + 4 * X**2 * (3 * ALPHA - 3 * ALPHA**2 + ALPHA**3)
        + 8 * X * (1 - ALPHA) ** 3
        - 5 * (1 - ALPHA) ** 4
    )
    return outer, inner


def printed_step_constants(support: str) -> dict[str, sp.Expr]:
    """The constants as printed in Eqs A.6a-h (simply supported) and A.12a-h (clamped)."""
    a, d = ALPHA, DELTA
    k = 1 + d
    a1 = -(1 + (1 - a) * d) / k
    a2 = -1 / k
    if support == "simply_supported":
        b2 = -((1 - a) ** 2) * d / (2 * k)
        return {
            "A1": a1,
            "B1": sp.Integer(0),
            "C1": ((2 + a) * (1 - a) ** 2 * d + 2) / (6 * k),
            "D1": sp.Integer(0),
            "A2": a2,
            "B2": b2,
            "C2": 1 / (3 * k) - b2,
            "D2": -((1 - a) ** 4) / (24 * k),
        }
    b1 = ((1 - a) ** 3 * d + 1) / (3 * k)
    return {
        "A1": a1,
        "B1": b1,
        "C1": sp.Integer(0),
        "D1": sp.Integer(0),
        "A2": a2,
        "B2": b1,
        "C2": 1 / (3 * k) - b1,
        "D2": 5 * d * (1 - a) ** 4 / (24 * k),
    }


def printed_constants_that_differ(support: str) -> dict[str, tuple[sp.Expr, sp.Expr]]:
    """Constants whose printed form differs from the solve under the thesis's own conditions:
    name -> (solved, printed)."""
    solved = step_constants(support, "thesis")
    printed = printed_step_constants(support)
    return {
        name: (solved[name], sp.factor(printed[name]))
        for name in CONSTANT_NAMES
        if sp.cancel(solved[name] - printed[name]) != 0
    }


def printed_sine_first_order() -> sp.Expr:
    """Eq A.20."""
    m = N * sp.pi
    s, c = sp.sin(m * X / 2), sp.cos(m * X / 2)
    return (
        4 / m**2 * (X**2 / 2 - X + sp.Rational(1, 3) - 12 / m**2) * s
        + 16 / m**3 * (1 + (X - 1) * c)
        + 1 / m * (X**2 - 2 * X) * (sp.Rational(1, 3) - 4 / m**2)
    )


def printed_step_residuals(support: str, alpha: float) -> dict[str, float]:
    """How far the printed step errors miss the step and centre conditions at one alpha.

    Returned jumps (inner minus outer at x = 1 - alpha) of eps, eps', eps'', eps''' and the
    centre slope eps'(1), all normalised as the printed forms are. A solution of the thesis's
    own conditions (w, w', w'', w''' continuous, w'(L) = 0) has every one equal to zero.
    """
    outer, inner = (
        printed_simply_supported_step() if support == "simply_supported" else printed_clamped_step()
    )
    xs = 1 - sp.Float(alpha)
    out = {}
    for k, name in enumerate(("w", "slope", "curvature", "third")):
        jump = (sp.diff(inner, X, k) - sp.diff(outer, X, k)).subs({ALPHA: alpha, X: xs})
        out[name] = float(jump)
    out["centre_slope"] = float(sp.diff(inner, X).subs({ALPHA: alpha, X: 1}))
    return out
