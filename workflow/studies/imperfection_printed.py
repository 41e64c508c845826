"""The thesis's printed closed forms of App. A checked symbolically (seed 000 Eqs A.6-A.20).

What :mod:`lss.imperfection_symbolic` solves, compared with what the thesis prints: the
simply supported errors Eqs A.8a-b, the clamped constants Eqs A.12 and errors Eqs A.14a-b
(and the condition Eq A.12f that reproduces them), the first-order sinusoid Eq A.20. Pure
functions; no file I/O, no LaTeX.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp

from lss import imperfection
from lss import imperfection_symbolic as symbolic

SIMPLY_SUPPORTED, CLAMPED = imperfection.SUPPORTS


@dataclass(frozen=True)
class PrintedForms:
    """The symbolic comparison of the printed forms (expressions in x, alpha, delta, n)."""

    a12f_centre: sp.Expr  # normalised centre error with Eq A.12f's B1 = B2
    a12f_alpha: sp.Expr  # the alpha where it is largest (exact)
    a12f_peak: sp.Expr  # its value there (exact)
    a12f_reproduces_print: bool  # B1 = B2 gives all eight printed constants of Eqs A.12
    printed_centre: sp.Expr  # the printed Eq A.14b at x = L, as a function of alpha
    printed_alpha: float  # where it is largest: the thesis's 152/125
    printed_peak: float
    printed_residuals: Mapping[str, float]  # printed A.14's jumps at the step, at printed_alpha
    printed_ss_residuals: Mapping[str, float]  # printed A.8's, at printed_alpha
    simply_supported_print_matches: bool  # printed A.8a-b equal the solve under Eqs 2.3
    clamped_thesis_outer: sp.Expr  # the clamped outer error under Eqs 2.3, normalised
    clamped_printed_outer: sp.Expr  # the printed A.14a
    clamped_constants_that_differ: Mapping[str, tuple[sp.Expr, sp.Expr]]  # (solved, printed)
    simply_supported_constants_that_differ: Mapping[str, tuple[sp.Expr, sp.Expr]]
    centre_errors: Mapping[tuple[str, str], sp.Expr]  # normalised centre error by (support,
    # continuity), as the section and the ledger show it
    sine_centre_symbolic: Mapping[int, float]  # first-order eps(L)/delta, symbolic w1
    sine_centre_printed: Mapping[int, float]  # the same from the printed Eq A.20
    centre_by_alpha: Callable  # printed Eq A.14b at x = L, numerically, alpha -> value
    clamped_profile: Callable  # printed Eqs A.14a-b, (alpha, x) -> normalised error


def _largest_in_unit_interval(expression: sp.Expr) -> sp.Expr:
    """The stationary point of ``expression`` (in alpha) in 0 < alpha < 1 where it is largest."""
    critical = [
        root
        for root in sp.solve(sp.diff(expression, symbolic.ALPHA), symbolic.ALPHA)
        if root.is_real and 0 < root < 1
    ]
    return max(critical, key=lambda root: expression.subs(symbolic.ALPHA, root))


def printed_clamped_profile(alpha: float, x: np.ndarray) -> np.ndarray:
    """The printed Eqs A.14a (outer part) and A.14b (inner part) at step half-width ``alpha``."""
    outer, inner = symbolic.printed_clamped_step()
    outer_at = sp.lambdify(symbolic.X, outer.subs(symbolic.ALPHA, alpha), "numpy")
    inner_at = sp.lambdify(symbolic.X, inner.subs(symbolic.ALPHA, alpha), "numpy")
    return np.where(x < 1 - alpha, outer_at(x) + 0 * x, inner_at(x) + 0 * x)


def printed_forms(half_waves: Sequence[int]) -> PrintedForms:
    """The symbolic checks of the printed forms, with the sinusoid's at ``half_waves``."""
    a12f_centre = symbolic.normalized_centre_error(CLAMPED, "a12f")
    a12f_alpha = _largest_in_unit_interval(a12f_centre)
    # printed Eq A.14b at x = L, maximised over alpha: where the thesis's 152/125 comes from
    printed_centre = symbolic.printed_clamped_step()[1].subs(symbolic.X, 1)
    printed_alpha = float(_largest_in_unit_interval(printed_centre))
    ss_thesis_outer, ss_thesis_inner = symbolic.step_errors(SIMPLY_SUPPORTED, "thesis")
    ss_printed_outer, ss_printed_inner = symbolic.printed_simply_supported_step()
    norm = 24 * (1 + symbolic.DELTA) / symbolic.DELTA
    # rational functions in x, alpha, delta: cancel() decides identity, simplify() is not needed
    ss_matches = sp.cancel(ss_thesis_inner * norm - ss_printed_inner) == 0 and (
        sp.cancel(ss_thesis_outer * norm - ss_printed_outer) == 0
    )
    a12f_constants = symbolic.step_constants(CLAMPED, "a12f")
    printed_constants = symbolic.printed_step_constants(CLAMPED)
    first_order = symbolic.sine_first_order_deflection()
    printed_sine = symbolic.printed_sine_first_order()
    return PrintedForms(
        a12f_centre=a12f_centre,
        a12f_alpha=a12f_alpha,
        a12f_peak=a12f_centre.subs(symbolic.ALPHA, a12f_alpha),
        a12f_reproduces_print=all(
            sp.cancel(a12f_constants[k] - printed_constants[k]) == 0
            for k in symbolic.CONSTANT_NAMES
        ),
        printed_centre=printed_centre,
        printed_alpha=printed_alpha,
        printed_peak=float(printed_centre.subs(symbolic.ALPHA, printed_alpha)),
        printed_residuals=symbolic.printed_step_residuals(CLAMPED, printed_alpha),
        printed_ss_residuals=symbolic.printed_step_residuals(SIMPLY_SUPPORTED, printed_alpha),
        simply_supported_print_matches=ss_matches,
        clamped_thesis_outer=sp.expand(
            sp.cancel(symbolic.step_errors(CLAMPED, "thesis")[0] * norm)
        ),
        clamped_printed_outer=sp.expand(symbolic.printed_clamped_step()[0]),
        clamped_constants_that_differ=symbolic.printed_constants_that_differ(CLAMPED),
        simply_supported_constants_that_differ=symbolic.printed_constants_that_differ(
            SIMPLY_SUPPORTED
        ),
        centre_errors={
            key: symbolic.normalized_centre_error(*key)
            for key in (
                (SIMPLY_SUPPORTED, "beam"),
                (SIMPLY_SUPPORTED, "thesis"),
                (CLAMPED, "thesis"),
            )
        },
        sine_centre_symbolic={
            n: -float(first_order.subs({symbolic.N: n, symbolic.X: 1})) for n in half_waves
        },
        sine_centre_printed={
            n: -float(printed_sine.subs({symbolic.N: n, symbolic.X: 1})) for n in half_waves
        },
        centre_by_alpha=sp.lambdify(symbolic.ALPHA, printed_centre, "numpy"),
        clamped_profile=printed_clamped_profile,
    )
