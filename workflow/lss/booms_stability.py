"""Stability of a boom equilibrium: a discrete (rigid-link) model of the same elastica.

The boom becomes N rigid links of length h = l/N joined by rotational springs EI/h, the first
link clamped to the hub at theta_0, each link's load and mass lumped at its midpoint. Its
equilibrium is a third, independent solution of the note's problem (converging to the continuum
one as N grows); its tangent stiffness K = -dQ/dphi and mass matrix give the small oscillations
about the equilibrium in the orbiting frame (Coriolis coupling left out), whose squared
frequencies Omega^2 are the eigenvalues of M^-1 K. All of them real and positive: the
equilibrium is stable (no divergence, no flutter) in this model; the smallest one falling to
zero along a branch would mark a fold or a bifurcation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import root

from lss.booms import Boom, Environment, Solution
from lss.errors import SolverError


@dataclass(frozen=True)
class ChainEquilibrium:
    link_angles_rad: np.ndarray
    x_m: np.ndarray  # joints, root first
    y_m: np.ndarray
    omega_sq_ratio: np.ndarray  # eigenvalues of M^-1 K over the orbit rate squared, ascending
    residual: float

    @property
    def tip(self) -> tuple[float, float]:
        return float(self.x_m[-1]), float(self.y_m[-1])

    @property
    def stable(self) -> bool:
        """No divergence or flutter of M q'' + K q = 0 (Coriolis coupling left out)."""
        vals = self.omega_sq_ratio
        return bool(
            np.all(np.abs(vals.imag) <= 1.0e-9 * np.abs(vals.real)) and np.all(vals.real > 0)
        )

    @property
    def lowest_frequency_ratio(self) -> float:
        """Lowest small-oscillation frequency over the orbit rate (nan if not stable)."""
        low = float(np.min(self.omega_sq_ratio.real))
        return math.sqrt(low) if low > 0 else float("nan")


def _geometry(phi: np.ndarray, h: float):
    tx, ty = np.cos(phi), np.sin(phi)
    jx = np.concatenate([[0.0], np.cumsum(h * tx)])
    jy = np.concatenate([[0.0], np.cumsum(h * ty)])
    return tx, ty, jx, jy, jx[:-1] + 0.5 * h * tx, jy[:-1] + 0.5 * h * ty


def _link_loads(boom: Boom, env: Environment, phi, cx, cy, h):
    """Load on each link (force, N), lumped at its midpoint."""
    rho, w2 = boom.mass_per_length_kg_per_m, env.orbit_rate_rad_s**2
    if env.field == "exact":
        r0 = env.orbit_radius_m
        r2_rel = (2.0 * cx + (cx * cx + cy * cy) / r0) / r0
        factor = -np.expm1(-1.5 * np.log1p(r2_rel))
        fx, fy = rho * w2 * factor * (r0 + cx), rho * w2 * factor * cy
    else:
        fx, fy = 3.0 * rho * w2 * cx, 0.0 * cx
    sun = np.sin(env.sun_angle_rad - phi)
    solar = 4.0 / 3.0 * env.solar_pressure_pa * boom.diameter_m * sun * np.abs(sun)
    return h * (fx + solar * np.sin(phi)), h * (fy - solar * np.cos(phi))


def generalized_forces(boom: Boom, env: Environment, theta0_rad: float, phi: np.ndarray):
    """Q_k: virtual work per unit rotation of link k (zero at equilibrium)."""
    n = phi.size
    h = boom.length_m / n
    _, _, _, _, cx, cy = _geometry(phi, h)
    fx, fy = _link_loads(boom, env, phi, cx, cy, h)
    # Loads outboard of link k's inner joint: its own half lever plus everything beyond.
    beyond_x = np.concatenate([np.cumsum(fx[::-1])[::-1][1:], [0.0]])
    beyond_y = np.concatenate([np.cumsum(fy[::-1])[::-1][1:], [0.0]])
    external = h * (-np.sin(phi) * (0.5 * fx + beyond_x) + np.cos(phi) * (0.5 * fy + beyond_y))
    # Elastic moment at each joint: EI times (curvature minus the thermal natural curvature).
    previous = np.concatenate([[theta0_rad], phi[:-1]])
    joint_angle = 0.5 * (phi + previous)
    thermal = (
        boom.thermal_expansion_per_k
        * env.delta_t_max_k
        / boom.diameter_m
        * np.sin(env.sun_angle_rad - joint_angle)
    )
    elastic = boom.bending_stiffness_n_m2 * ((phi - previous) / h + thermal)
    internal = -elastic + np.concatenate([elastic[1:], [0.0]])
    return external + internal


def _lever_weights(n: int) -> np.ndarray:
    """sum_i a_ik a_il, where d c_i / d phi_k = h a_ik perp_k (a = 1 for k < i, 1/2 for k = i)."""
    idx = np.arange(n)
    k, l_ = np.meshgrid(idx, idx, indexing="ij")
    full_links = n - 1 - np.maximum(k, l_)  # links beyond both k and l
    return full_links + np.where(k == l_, 0.25, 0.5)


def _mass_matrix(boom: Boom, phi: np.ndarray) -> np.ndarray:
    n = phi.size
    h = boom.length_m / n
    m = boom.mass_per_length_kg_per_m * h
    perp = np.stack([-np.sin(phi), np.cos(phi)], axis=1)  # (n, 2)
    return m * h * h * (perp @ perp.T) * _lever_weights(n)


def _coriolis_matrix(boom: Boom, phi: np.ndarray, orbit_rate: float) -> np.ndarray:
    """G of M q'' + G q' + K q = 0: the Coriolis force -2 m w z x v in the orbiting frame."""
    n = phi.size
    h = boom.length_m / n
    m = boom.mass_per_length_kg_per_m * h
    # perp_k . (z x perp_l) = sin(phi_k - phi_l): skew-symmetric, so G does no work.
    skew = np.sin(phi[:, None] - phi[None, :])
    return 2.0 * orbit_rate * m * h * h * skew * _lever_weights(n)


# Absolute precision of the exponents s/omega on any machine. Measured across OpenBLAS kernels
# (Haswell, Sandybridge, Prescott) on the five cases: Re s moves by up to 3e-7, Im s of the
# lowest Coriolis-coupled mode by up to 1.5e-5 (the equilibrium solve and the eigenvalues of the
# nearly defective gyroscopic pairs amplify round-off). Frequencies Im s/omega and growth rates
# Re s/omega are written on these grids, 500 and 300 times those spreads; a growth rate below
# its grid is zero.
EXPONENT_PRECISION = 1e-2
GROWTH_PRECISION = 1e-4


def gyroscopic_exponents(
    boom: Boom, env: Environment, theta0_rad: float, equilibrium: ChainEquilibrium
) -> np.ndarray:
    """Exponents s/omega of small motions about the equilibrium with Coriolis coupling.

    Stable motions have Re(s) <= 0; with the (weak) non-conservative solar and thermal terms
    present, Re(s) > 0 would signal flutter.
    """
    phi = equilibrium.link_angles_rad
    n = phi.size
    stiffness = -_jacobian(lambda p: generalized_forces(boom, env, theta0_rad, p), phi, 1.0e-8)
    mass = _mass_matrix(boom, phi)
    coriolis = _coriolis_matrix(boom, phi, env.orbit_rate_rad_s)
    inv_m = np.linalg.inv(mass)
    system = np.block([[np.zeros((n, n)), np.eye(n)], [-inv_m @ stiffness, -inv_m @ coriolis]])
    return np.linalg.eigvals(system) / env.orbit_rate_rad_s


@dataclass(frozen=True)
class GyroscopicStability:
    """Small motions with Coriolis coupling, in units of the orbit rate."""

    max_growth_ratio: float  # largest Re(s)/omega (> 0: slowly growing oscillation)
    growing_frequency_ratio: float  # Im(s)/omega of that mode
    damping_ratio_needed: float  # largest Re(s)/|Im(s)| over growing modes (0 if none)
    lowest_frequency_ratio: float


def gyroscopic_stability(boom, env, theta0_rad, equilibrium) -> GyroscopicStability:
    exponents = gyroscopic_exponents(boom, env, theta0_rad, equilibrium)
    worst = exponents[np.argmax(exponents.real)]
    oscillating = exponents[exponents.imag > 0]
    growing = oscillating[oscillating.real > 0]
    needed = float(np.max(growing.real / growing.imag)) if growing.size else 0.0
    return GyroscopicStability(
        max_growth_ratio=float(worst.real),
        growing_frequency_ratio=float(abs(worst.imag)),
        damping_ratio_needed=needed,
        lowest_frequency_ratio=float(np.min(oscillating.imag)) if oscillating.size else math.nan,
    )


def _jacobian(func, phi, step=1.0e-7):
    base = func(phi)
    jac = np.empty((phi.size, phi.size))
    for k in range(phi.size):
        bumped = phi.copy()
        bumped[k] += step
        jac[:, k] = (func(bumped) - base) / step
    return jac


def chain_equilibrium(
    boom: Boom,
    env: Environment,
    theta0_rad: float,
    links: int,
    guess: Solution | None = None,
    tolerance: float = 1.0e-12,
) -> ChainEquilibrium:
    """Equilibrium of the N-link chain near ``guess`` (default: straight), and its stability."""
    h = boom.length_m / links
    mid_s = (np.arange(links) + 0.5) * h
    if guess is None:
        phi0 = np.full(links, theta0_rad)
    else:
        phi0 = np.interp(mid_s, guess.s_m, guess.theta_rad)
    scale = boom.bending_stiffness_n_m2 / h

    def residual(phi):
        return generalized_forces(boom, env, theta0_rad, phi) / scale

    found = root(
        residual,
        phi0,
        jac=lambda p: _jacobian(residual, p),
        method="hybr",
        options={"xtol": tolerance},
    )
    res = float(np.max(np.abs(residual(found.x))))
    if not found.success and res > 1.0e-9:
        raise SolverError(
            f"rigid-link chain equilibrium ({links} links) did not converge ({found.message}); "
            f"theta0={math.degrees(theta0_rad):.6g} deg, alpha="
            f"{math.degrees(env.sun_angle_rad):.6g} deg, residual={res:.3g}"
        )
    return _assess(boom, env, theta0_rad, found.x, res)


@dataclass(frozen=True)
class SearchResult:
    """Distinct chain equilibria reached from a family of curled starting shapes."""

    equilibria: list  # ChainEquilibrium, in order of discovery
    starts: int
    converged: int


def search_equilibria(
    boom: Boom,
    env: Environment,
    theta0_rad: float,
    links: int,
    curls_rad,
    bends_rad,
    distinct_m: float,
) -> SearchResult:
    """Newton from the shapes theta0 + c s/l + b (s/l)^2 for every curl c and bend b.

    Equilibria whose tips lie within ``distinct_m`` of one already found count as the same.
    """
    h = boom.length_m / links
    mid = (np.arange(links) + 0.5) / links
    scale = boom.bending_stiffness_n_m2 / h

    def residual(phi):
        return generalized_forces(boom, env, theta0_rad, phi) / scale

    found, starts, converged = [], 0, 0
    for curl in curls_rad:
        for bend in bends_rad:
            starts += 1
            phi0 = theta0_rad + curl * mid + bend * mid**2
            attempt = root(residual, phi0, method="hybr")
            size = float(np.max(np.abs(residual(attempt.x))))
            if not attempt.success or size > 1.0e-9:
                continue
            converged += 1
            _, _, jx, jy, _, _ = _geometry(attempt.x, h)
            tip = (jx[-1], jy[-1])
            if any(math.dist(tip, eq.tip) < distinct_m for eq in found):
                continue
            found.append(_assess(boom, env, theta0_rad, attempt.x, size))
    return SearchResult(found, starts, converged)


def _assess(boom, env, theta0_rad, phi, residual) -> ChainEquilibrium:
    h = boom.length_m / phi.size
    stiffness = -_jacobian(lambda p: generalized_forces(boom, env, theta0_rad, p), phi, 1.0e-8)
    mass = _mass_matrix(boom, phi)
    eig = np.linalg.eigvals(np.linalg.solve(mass, stiffness)) / env.orbit_rate_rad_s**2
    eig = eig[np.argsort(eig.real)]
    _, _, jx, jy, _, _ = _geometry(phi, h)
    return ChainEquilibrium(phi, jx, jy, eig, residual)
