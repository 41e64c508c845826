"""Minimum-mass three-longeron double-laced truss column (Mikulas, NASA TM 78687; seed 000 4.4).

The column of length ``l`` has ``b`` bays, three solid-rod longerons at the corners of an
equilateral triangle of side ``H`` and six solid-rod diagonals per bay at the angle ``phi`` from the
normal to the longerons (no battens). An initial bow of amplitude ``a`` under the axial load ``P``
gives the amplified moment ``M = P a / (1 - P/P_E)``; the longerons and diagonals are sized so that
each buckles (Euler, pinned at the joints) exactly under the load it then carries.

SI units throughout. ``x = r_l**2`` is the unknown of the longeron cubic (Eq 4.2).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from lss.errors import DesignError, SolverError

LONGERONS = 3  # three-longeron truss: triangle cross-section
DIAGONALS_PER_BAY = 6  # double-laced: two diagonals in each of the three faces per bay


@dataclass(frozen=True)
class TrussColumnSpec:
    """What the designer chooses (seed 000 sec. 4.4.1), except b and phi."""

    load_n: float  # P, axial compressive design load
    length_m: float  # l, column length
    imperfection_ratio: float  # a/l, initial bow over length
    youngs_modulus_pa: float  # E of the rod material
    density_kg_per_m3: float  # rho of the rod material
    joint_mass_fraction: float  # extra mass for joints (Eq 4.8: 0.15)

    def __post_init__(self):
        for name in ("load_n", "length_m", "youngs_modulus_pa", "density_kg_per_m3"):
            if not getattr(self, name) > 0:
                raise DesignError(
                    f"truss column: {name} must be positive, got {getattr(self, name)}"
                )
        # A straight column (a = 0) sizes no diagonals and meets P = P_E exactly: not a design.
        if not self.imperfection_ratio > 0 or self.joint_mass_fraction < 0:
            raise DesignError("truss column: need a/l > 0 and a joint mass fraction >= 0")

    @property
    def imperfection_m(self) -> float:
        return self.imperfection_ratio * self.length_m


@dataclass(frozen=True)
class TrussColumnDesign:
    spec: TrussColumnSpec
    bays: float
    phi_deg: float
    longeron_spacing_m: float  # H = l / (b tan phi)
    bay_length_m: float  # l / b
    diagonal_length_m: float  # l_d = l / (b sin phi)
    longeron_radius_m: float  # r_l
    diagonal_radius_m: float  # r_d
    column_euler_load_n: float  # P_E (Eq 4.4)
    longeron_load_n: float  # largest compressive longeron load
    diagonal_load_n: float  # P_d (Eq 4.5)
    longeron_mass_kg: float  # m_l, one longeron (Eq 4.3)
    diagonal_mass_kg: float  # m_d, one diagonal (Eq 4.6)
    mass_kg: float  # whole column with joints (Eq 4.8)

    @property
    def diagonal_count(self) -> float:
        return DIAGONALS_PER_BAY * self.bays

    @property
    def longeron_area_m2(self) -> float:
        return math.pi * self.longeron_radius_m**2

    @property
    def axial_area_m2(self) -> float:
        """Area that carries the column's axial load: the three longerons."""
        return LONGERONS * self.longeron_area_m2

    @property
    def bending_inertia_m4(self) -> float:
        """I_c = A_l H^2 / 2 (the same about every axis for the equilateral triangle)."""
        return self.longeron_area_m2 * self.longeron_spacing_m**2 / 2.0

    @property
    def load_ratio(self) -> float:
        """P / P_E: how close the column is to overall buckling."""
        return self.spec.load_n / self.column_euler_load_n

    @property
    def mass_per_length_kg_per_m(self) -> float:
        return self.mass_kg / self.spec.length_m


def longeron_cubic(spec: TrussColumnSpec, bays, phi_rad, reading: str = "derived"):
    """Coefficients (c2, c1, c0) of x^3 + c2 x^2 + c1 x + c0 = 0 in x = r_l^2 (Eq 4.2).

    ``derived``: from the longeron's equilibrium, pi^3 E r^4 b^2 / (4 l^2) = P/3 + 2 M/(sqrt3 H),
    M = P a / (1 - P/P_E). ``printed``: Eq 4.2 as the thesis prints it (an extra b in the bracket
    and 2/3 for 8/3 in the constant term), kept to show what the printed reading gives.
    """
    b = np.asarray(bays, dtype=float)
    tan_phi = np.tan(phi_rad)
    p, length, e = spec.load_n, spec.length_m, spec.youngs_modulus_pa
    a = spec.imperfection_m
    # x at which P = P_E: below it the whole column has already buckled.
    c_global = 2.0 * b**2 * p * tan_phi**2 / (math.pi**3 * e)
    scale = 4.0 * length * p / (3.0 * math.pi**3 * e * b)
    if reading == "derived":
        c1 = scale * (length / b + 2.0 * math.sqrt(3.0) * a * tan_phi)
        c0 = (8.0 / 3.0) * (p * length * tan_phi / (math.pi**3 * e)) ** 2
    elif reading == "printed":
        c1 = scale * (length / b + 2.0 * b * a * math.sqrt(3.0) * tan_phi)
        c0 = (2.0 / 3.0) * (p * length * tan_phi / (math.pi**3 * e)) ** 2
    else:
        raise ValueError(f"unknown reading of Eq 4.2: {reading!r}")
    return -c_global, -c1, np.broadcast_to(c0, np.shape(c_global)).astype(float)


def _largest_real_root(c2, c1, c0):
    """Largest real root of monic cubics (arrays), from the companion matrices' eigenvalues."""
    c2, c1, c0 = np.broadcast_arrays(*(np.atleast_1d(np.asarray(c, float)) for c in (c2, c1, c0)))
    companion = np.zeros((*c2.shape, 3, 3))
    companion[..., 0, :] = np.stack([-c2, -c1, -c0], axis=-1)
    companion[..., 1, 0] = 1.0
    companion[..., 2, 1] = 1.0
    roots = np.linalg.eigvals(companion)
    scale = np.max(np.abs(roots), axis=-1, keepdims=True)
    real = np.where(np.abs(roots.imag) <= 1e-9 * scale, roots.real, -np.inf)
    best = real.max(axis=-1)
    # One Newton polish: the eigenvalue route loses a few digits on badly scaled cubics.
    f = ((best + c2) * best + c1) * best + c0
    df = (3.0 * best + 2.0 * c2) * best + c1
    return np.where(np.isfinite(best) & (df != 0), best - f / np.where(df == 0, 1, df), best)


def design(spec: TrussColumnSpec, bays, phi_deg, reading: str = "derived"):
    """Design the column for ``bays`` (scalar or array; non-integers allowed) at ``phi_deg``.

    Returns a :class:`TrussColumnDesign` for a scalar ``bays`` and a dict of arrays otherwise.
    """
    scalar = np.ndim(bays) == 0
    b = np.atleast_1d(np.asarray(bays, dtype=float))
    if np.any(b <= 0):
        raise DesignError(f"truss column: number of bays must be positive, got {bays}")
    if not 0.0 < phi_deg < 90.0:
        raise DesignError(f"truss column: diagonal angle must lie in (0, 90) deg, got {phi_deg}")
    phi = math.radians(phi_deg)
    c2, c1, c0 = longeron_cubic(spec, b, phi, reading)
    x = _largest_real_root(c2, c1, c0)
    c_global = -c2
    if np.any(~np.isfinite(x)) or np.any(x <= c_global * (1.0 + 1e-12)):
        bad = b[~(np.isfinite(x) & (x > c_global))]
        raise SolverError(
            "truss column longeron cubic (Eq 4.2) has no root above the overall-buckling bound "
            f"for P={spec.load_n} N, l={spec.length_m} m, a/l={spec.imperfection_ratio}, "
            f"phi={phi_deg} deg, b={bad[:5].tolist()} (reading {reading!r})"
        )
    p, length, e, rho = spec.load_n, spec.length_m, spec.youngs_modulus_pa, spec.density_kg_per_m3
    r_l = np.sqrt(x)
    bay = length / b
    spacing = bay / math.tan(phi)
    l_d = bay / math.sin(phi)
    p_e = math.pi**3 * e * x / (2.0 * b**2 * math.tan(phi) ** 2)  # Eq 4.4
    amplification = 1.0 / (1.0 - p / p_e)
    moment = p * spec.imperfection_m * amplification
    p_longeron = p / LONGERONS + 2.0 * moment / (math.sqrt(3.0) * spacing)
    # Eq 4.5: peak shear pi P a / l (amplified) shared by the diagonals of the faces.
    p_d = (
        p
        * math.pi
        * spec.imperfection_ratio
        * amplification
        / (2.0 * math.sqrt(3.0) * math.cos(phi))
    )
    m_d = 2.0 * rho * l_d**2 * np.sqrt(p_d / (math.pi * e))  # Eq 4.6
    r_d = np.sqrt(m_d / (math.pi * rho * l_d))  # Eq 4.7
    m_l = rho * math.pi * x * length  # Eq 4.3
    mass = (1.0 + spec.joint_mass_fraction) * (LONGERONS * m_l + DIAGONALS_PER_BAY * b * m_d)
    fields = {
        "bays": b,
        "longeron_spacing_m": spacing,
        "bay_length_m": bay,
        "diagonal_length_m": l_d,
        "longeron_radius_m": r_l,
        "diagonal_radius_m": r_d,
        "column_euler_load_n": p_e,
        "longeron_load_n": p_longeron,
        "diagonal_load_n": p_d,
        "longeron_mass_kg": m_l,
        "diagonal_mass_kg": m_d,
        "mass_kg": mass,
    }
    if not scalar:
        return fields
    return TrussColumnDesign(
        spec=spec, phi_deg=float(phi_deg), **{k: float(v[0]) for k, v in fields.items()}
    )


def rolled_up_mass(
    length_m: float,
    bays: float,
    phi_deg: float,
    longeron_radius_m,
    diagonal_radius_m,
    density_kg_per_m3: float,
    joint_mass_fraction: float,
):
    """Column mass (Eq 4.8) rolled up from given rod radii: the mass a design's radii stand for.

    Three longerons of length ``l`` (Eq 4.3, m_l = rho pi r_l^2 l) and 6 b diagonals of length
    l_d = l / (b sin phi) (Eq 4.7 inverted, m_d = rho pi r_d^2 l_d), plus the joint fraction.
    The radii may be arrays (e.g. the ends of their rounding intervals); the mass grows with
    both, so the ends of the radii's intervals bound the mass.
    """
    if not (length_m > 0 and bays > 0 and density_kg_per_m3 > 0 and joint_mass_fraction >= 0):
        raise DesignError(
            "rolled-up column mass: need l > 0, b > 0, rho > 0 and a joint fraction >= 0, got "
            f"l={length_m}, b={bays}, rho={density_kg_per_m3}, fraction={joint_mass_fraction}"
        )
    if not 0.0 < phi_deg < 90.0:
        raise DesignError(f"rolled-up column mass: phi must lie in (0, 90) deg, got {phi_deg}")
    r_l = np.asarray(longeron_radius_m, dtype=float)
    r_d = np.asarray(diagonal_radius_m, dtype=float)
    if np.any(r_l <= 0) or np.any(r_d <= 0):
        raise DesignError("rolled-up column mass: rod radii must be positive")
    l_d = length_m / (bays * math.sin(math.radians(phi_deg)))
    m_l = density_kg_per_m3 * math.pi * r_l**2 * length_m
    m_d = density_kg_per_m3 * math.pi * r_d**2 * l_d
    mass = (1.0 + joint_mass_fraction) * (LONGERONS * m_l + DIAGONALS_PER_BAY * bays * m_d)
    return float(mass) if np.ndim(mass) == 0 else mass


def best_integer_bays(spec: TrussColumnSpec, phi_deg: float, bays_max: int) -> int:
    """The integer b in [1, bays_max] of least column mass (exhaustive: the curve is cheap)."""
    bays = np.arange(1, int(bays_max) + 1)
    mass = design(spec, bays, phi_deg)["mass_kg"]
    best = int(bays[int(np.argmin(mass))])
    if best == bays_max:
        raise SolverError(
            f"truss column mass still falls at the search limit b={bays_max} "
            f"(P={spec.load_n} N, l={spec.length_m} m, phi={phi_deg} deg): raise bays_search_max"
        )
    return best


def rounded_bays(best: int, step: int) -> int:
    """The thesis reports b 'approximately': the optimum rounded to a multiple of ``step``."""
    if step < 1:
        raise DesignError(f"bay count step must be >= 1, got {step}")
    return max(step, int(step * math.floor(best / step + 0.5)))


def least_mass_over_bays(spec: TrussColumnSpec, phi_deg: float, bays_guess: float):
    """The lightest column at ``phi_deg`` with b continuous; returns its design."""
    res = optimize.minimize_scalar(
        lambda log_b: float(design(spec, math.exp(log_b), phi_deg).mass_kg),
        bracket=(math.log(bays_guess) - 1.0, math.log(bays_guess) + 1.0),
    )
    if not res.success:
        raise SolverError(
            f"truss column: no optimum over b at phi={phi_deg} deg, P={spec.load_n} N, "
            f"l={spec.length_m} m ({res.message})"
        )
    return design(spec, math.exp(res.x), phi_deg)


def continuous_optimum(spec: TrussColumnSpec, phi_bounds_deg, bays_guess: float):
    """Least-mass column with b and phi both continuous; returns the design at the optimum."""
    lo, hi = phi_bounds_deg
    res = optimize.minimize_scalar(
        lambda p: least_mass_over_bays(spec, p, bays_guess).mass_kg,
        bounds=(lo, hi),
        method="bounded",
        options={"xatol": 1e-6},
    )
    if not res.success or not lo + 1e-3 < res.x < hi - 1e-3:
        raise SolverError(
            f"truss column: continuous optimum over phi in [{lo}, {hi}] deg not interior "
            f"(phi={res.x}, P={spec.load_n} N, l={spec.length_m} m)"
        )
    return least_mass_over_bays(spec, res.x, bays_guess)


def solve_for_input(
    spec: TrussColumnSpec, bays: float, phi_deg: float, field: str, target_mass_kg: float, bracket
):
    """The value of one spec field (e.g. ``load_n``) that gives ``target_mass_kg`` at (b, phi)."""

    def residual(value):
        trial = TrussColumnSpec(**{**spec.__dict__, field: value})
        return design(trial, bays, phi_deg).mass_kg - target_mass_kg

    lo, hi = bracket
    try:
        value = optimize.brentq(residual, lo, hi, xtol=1e-12 * max(abs(lo), abs(hi)))
    except ValueError as exc:
        raise SolverError(
            f"truss column: no {field} in [{lo}, {hi}] gives mass {target_mass_kg} kg "
            f"at b={bays}, phi={phi_deg} deg"
        ) from exc
    return value


@dataclass(frozen=True)
class MemberStudy:
    """Discrete search of the thesis (integer b, a grid of phi) and the continuous optimum."""

    spec: TrussColumnSpec
    best_bays_by_phi: dict  # phi_deg -> integer b of least mass
    best_mass_by_phi: dict  # phi_deg -> that least mass (kg)
    selected_phi_deg: float  # lightest phi of the grid
    optimum: TrussColumnDesign  # integer optimum at the selected phi
    chosen: TrussColumnDesign  # the optimum's b rounded as the thesis reports it
    continuous: TrussColumnDesign  # b and phi continuous


def study_member(
    spec: TrussColumnSpec, phi_grid_deg, bays_max: int, bay_step: int, phi_bounds_deg
) -> MemberStudy:
    """Design one member type the thesis's way, and without its discrete restrictions."""
    best_b, best_m, phi = _grid_optimum(spec, phi_grid_deg, bays_max)
    optimum = design(spec, best_b[phi], phi)
    chosen = design(spec, rounded_bays(best_b[phi], bay_step), phi)
    continuous = continuous_optimum(spec, phi_bounds_deg, best_b[phi])
    return MemberStudy(spec, best_b, best_m, phi, optimum, chosen, continuous)


def _grid_optimum(spec: TrussColumnSpec, phi_grid_deg, bays_max: int):
    """The integer optimum over b at each angle of the grid, its mass, and the lightest angle."""
    if not phi_grid_deg:
        raise DesignError("truss column: the grid of diagonal angles is empty")
    best_b = {float(p): best_integer_bays(spec, float(p), bays_max) for p in phi_grid_deg}
    best_m = {p: design(spec, b, p).mass_kg for p, b in best_b.items()}
    return best_b, best_m, min(best_m, key=best_m.get)


def chosen_design(
    spec: TrussColumnSpec, phi_grid_deg, bays_max: int, bay_step: int
) -> TrussColumnDesign:
    """The design :func:`study_member` chooses (the lightest angle of the grid, its integer
    optimum b rounded as the thesis reports it), without the continuous optimum's search."""
    best_b, _, phi = _grid_optimum(spec, phi_grid_deg, bays_max)
    return design(spec, rounded_bays(best_b[phi], bay_step), phi)
