"""Exact symbolic derivation of the nine-mass model's loads (seed 000, Tables C-2, C-4, C-8).

The same rigid-body mechanics as :mod:`lss.loads`, carried out in exact arithmetic with sympy:
external nodal loads and member forces as linear forms in the thrusts T_x, T_y, T_z and the spin
load W = m_s Omega^2 R. The geometry enters only through the exact ratio R/s.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from lss.errors import SolverError
from lss.loads import MEMBERS, N_MEMBERS, N_NODES, round_value

TX, TY, TZ, W = sp.symbols("T_x T_y T_z W", real=True)
LOAD_SYMBOLS = (TX, TY, TZ, W)
LOAD_NAMES = ("Tx", "Ty", "Tz", "W")

# Equations left out of the square solve (node, axis): the other 21 are those the thesis solved
# (nodes 1-3 and 7-9 in full, x and y at node 4, y at node 5); the six left out check the result.
CHECK_EQUATIONS = ((4, 2), (5, 0), (5, 2), (6, 0), (6, 1), (6, 2))


def exact_ratio(radius_m: float, half_stick_length_m: float) -> sp.Expr:
    """R/s as an exact number: a rational or a rational multiple of sqrt(3) when one fits."""
    value = radius_m / half_stick_length_m
    exact = sp.nsimplify(value, [sp.sqrt(3)], tolerance=1e-12, rational=False)
    if abs(float(exact) - value) > 1e-12 * value:
        exact = sp.Rational(value).limit_denominator(10**6)
    return sp.radsimp(exact)


def positions(ratio: sp.Expr) -> sp.Matrix:
    """Node coordinates in units of s (9 x 3), same layout as :func:`lss.loads.node_positions`."""
    half_side = ratio * sp.sqrt(3) / 2
    plan = [(-half_side, -ratio / 2), (half_side, -ratio / 2), (sp.Integer(0), ratio)]
    rows = []
    for z in (1, 0, -1):
        for x, y in plan:
            rows.append([x, y, sp.Integer(z)])
    return sp.Matrix(rows)


def equilibrium_matrix(ratio: sp.Expr) -> sp.Matrix:
    """Exact 27 x 21 nodal equilibrium matrix (tension positive), as in lss.loads."""
    r = positions(ratio)
    a = sp.zeros(3 * N_NODES, N_MEMBERS)
    for j, (na, nb, _) in enumerate(MEMBERS):
        d = r.row(nb - 1) - r.row(na - 1)
        unit = d / sp.sqrt(sp.expand((d * d.T)[0]))
        for k in range(3):
            a[3 * (na - 1) + k, j] = sp.radsimp(unit[k])
            a[3 * (nb - 1) + k, j] = -sp.radsimp(unit[k])
    return a


def thrust_vector(signs: tuple[int, int, int]) -> sp.Matrix:
    """Thrust of magnitudes T_x, T_y, T_z along the signed axes (the thesis's sign choices)."""
    return sp.Matrix([signs[0] * TX, signs[1] * TY, signs[2] * TZ])


def external_loads(ratio: sp.Expr, node: int, signs: tuple[int, int, int]) -> sp.Matrix:
    """Exact external load on every node (9 x 3) for thrusters at ``node`` (1-based).

    Each node carries m_s/3; the inertial reaction is -(m_s/3)(a + alpha x r) with
    a = T/(3 m_s) and alpha = I^-1 (r_T x T); the centrifugal load is (m_s/3) Omega^2 r_perp,
    i.e. W/3 * r_perp/R. Lengths are in units of s, so m_s and s cancel from the thrust terms.
    """
    r = positions(ratio)
    thrust = thrust_vector(signs)
    node_mass = sp.Rational(1, 3)  # in units of m_s
    inertia = node_mass * (sum(r.row(i).dot(r.row(i)) for i in range(N_NODES)) * sp.eye(3))
    inertia -= node_mass * (r.T * r)
    moment = r.row(node - 1).T.cross(thrust)
    alpha = inertia.LUsolve(moment)
    accel = thrust / 3  # total mass 3 m_s
    loads = sp.zeros(N_NODES, 3)
    for i in range(N_NODES):
        ri = r.row(i).T
        reaction = -node_mass * (accel + alpha.cross(ri))
        spin = sp.Matrix([ri[0], ri[1], 0]) * W / (3 * ratio)
        total = reaction + spin
        if i == node - 1:
            total += thrust
        for k in range(3):
            loads[i, k] = sp.expand(sp.radsimp(total[k]))
    return loads


def member_forces(ratio: sp.Expr, loads: sp.Matrix) -> sp.Matrix:
    """Exact member forces (21 x 1) from A P = -F, with the six spare equations as a check."""
    a = equilibrium_matrix(ratio)
    rhs = -loads.reshape(3 * N_NODES, 1)
    skip = {3 * (n - 1) + k for n, k in CHECK_EQUATIONS}
    keep = [i for i in range(3 * N_NODES) if i not in skip]
    square = a.extract(keep, list(range(N_MEMBERS)))
    if square.rank() < N_MEMBERS:
        raise SolverError(f"symbolic nine-mass equilibrium is singular for R/s = {ratio}")
    p = square.LUsolve(rhs.extract(keep, [0]))
    p = p.applyfunc(lambda e: sp.expand(sp.radsimp(sp.expand(e))))
    residual = (a * p - rhs).applyfunc(lambda e: sp.simplify(sp.radsimp(sp.expand(e))))
    if any(e != 0 for e in residual):
        raise SolverError(
            f"symbolic nodal loads are not self-equilibrated for R/s = {ratio}: {list(residual)}"
        )
    return p


def coefficients(expr: sp.Expr) -> dict[str, sp.Expr]:
    """Coefficients of T_x, T_y, T_z and W in a linear form."""
    poly = sp.Poly(sp.expand(expr), *LOAD_SYMBOLS)
    out = {}
    for name, sym in zip(LOAD_NAMES, LOAD_SYMBOLS, strict=True):
        out[name] = sp.radsimp(poly.coeff_monomial(sym))
    if (
        sp.simplify(expr - sum(out[n] * s for n, s in zip(LOAD_NAMES, LOAD_SYMBOLS, strict=True)))
        != 0
    ):
        raise SolverError(f"expression {expr} is not linear in the thrusts and spin load")
    return out


@dataclass(frozen=True)
class SymbolicCase:
    """Exact loads for one thruster set: nodal loads (9 x 3) and member forces (21)."""

    node: int
    signs: tuple[int, int, int]
    loads: sp.Matrix
    forces: sp.Matrix


def derive(ratio: sp.Expr, node: int, signs: tuple[int, int, int]) -> SymbolicCase:
    loads = external_loads(ratio, node, signs)
    return SymbolicCase(node, tuple(signs), loads, member_forces(ratio, loads))


def moment_arms_and_inertias(ratio: sp.Expr, axis: int) -> list[tuple[sp.Expr, sp.Expr]]:
    """Per node: exact moment arm (units of s) about a principal axis through the centre of
    mass and the node's moment of inertia (units of s^2 m_s)."""
    r = positions(ratio)
    others = [k for k in range(3) if k != axis]
    out = []
    for i in range(N_NODES):
        arm2 = sum(r[i, k] ** 2 for k in others)
        out.append((sp.radsimp(sp.sqrt(sp.expand(arm2))), sp.expand(arm2 / 3)))
    return out


def latex_linear_form(expr: sp.Expr) -> str:
    """A linear form in T_x, T_y, T_z, W as LaTeX, W written as m_s Omega^2 R."""
    parts = []
    for name, sym in zip(LOAD_NAMES, LOAD_SYMBOLS, strict=True):
        c = sp.radsimp(sp.expand(expr).coeff(sym))
        if c == 0:
            continue
        label = {"Tx": "T_x", "Ty": "T_y", "Tz": "T_z", "W": r"m_s\Omega^2R"}[name]
        text = sp.latex(sp.Abs(c) if c.is_number else c)
        sign = "-" if (c.is_number and c < 0) else "+"
        if text == "1":
            parts.append(f"{sign} {label}")
        else:
            parts.append(f"{sign} {text}\\,{label}")
    if not parts:
        return "0"
    out = " ".join(parts)
    return out[2:] if out.startswith("+ ") else out


def one_way_compression(forces: sp.Matrix) -> dict[int, dict[str, sp.Expr]]:
    """Eq. C.10: with thrusters that fire one way only (T >= 0 along their defined directions),
    a member's worst compression keeps its negative thrust terms and sets the others to zero.
    Returns, per 1-based member, the retained coefficients of T_x, T_y, T_z."""
    out = {}
    for j in range(forces.rows):
        c = coefficients(forces[j])
        out[j + 1] = {n: (v if v < 0 else sp.Integer(0)) for n, v in c.items() if n != "W"}
    return out


@dataclass(frozen=True)
class HandReading:
    """One way a hand computation may have evaluated a linear form at given thrusts: each term
    (coefficient times thrust) rounded by ``term_rule`` to ``digits`` (see
    :func:`lss.loads.round_value`) before the sum, and sqrt(3) taken as ``sqrt3`` when given."""

    name: str
    term_rule: str = "none"
    digits: int = 0
    sqrt3: float | None = None


def evaluate_reading(
    form: dict[str, sp.Expr],
    thrusts_n: tuple[float, float, float],
    reading: HandReading,
    spin_load_n: float = 0.0,
) -> float:
    """A linear form, given by its :func:`coefficients` (T_x, T_y, T_z, W), evaluated at the
    thrusts and spin load as ``reading`` says. Only sqrt(3) itself is replaced by the short
    decimal (a coefficient in sqrt(15) keeps its exact value)."""
    values = dict(zip(LOAD_NAMES, (*thrusts_n, spin_load_n), strict=True))
    total = 0.0
    for name, coefficient in form.items():
        if coefficient == 0:
            continue
        if reading.sqrt3 is not None:
            coefficient = coefficient.subs(sp.sqrt(3), sp.Float(reading.sqrt3, 30))
        term = float(coefficient) * float(values[name])
        total += round_value(term, reading.term_rule, reading.digits)
    return total
