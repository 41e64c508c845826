"""Equilibrium shape of long elastic booms in circular orbit (Flatley, NASA TN D-3173).

The boom is an inextensible elastica clamped at the hub (s = 0) and free at the tip (s = l),
loaded by the gravity-gradient field of the orbiting frame, by specularly reflected solar
pressure and bent by a sun-dependent temperature gradient (the note's Eqs 8, 12, 20, 31):

    theta' = -M/EI - (e dT_max/d) sin(alpha - theta)
    M'     = -V
    V'     = -w_n + tau theta'
    tau'   = -w_t - V theta'
    x'     = cos(theta),  y' = sin(theta)

with theta(0) = theta_0, x(0) = y(0) = 0 and M = V = tau = 0 at the free end. The normal load
w_n acts along n = (sin theta, -cos theta), the tangential load w_t along the tangent.

The frame is the note's: x outward along the local vertical, y along the orbital velocity, the
sun at angle alpha from x. Everything here is SI; the equations are solved in the dimensionless
arc coordinate sigma = s/l with moments scaled by EI/l and forces by EI/l**2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.integrate import solve_bvp, solve_ivp
from scipy.optimize import root

from lss.errors import SolverError

FIELDS = ("linear", "exact")


@dataclass(frozen=True)
class Boom:
    """Mechanical and thermal properties of one boom (SI)."""

    length_m: float
    bending_stiffness_n_m2: float
    mass_per_length_kg_per_m: float
    diameter_m: float
    thermal_expansion_per_k: float


@dataclass(frozen=True)
class Environment:
    """Orbit and sun seen by the array (SI, angles in radians).

    ``field`` is ``"linear"`` for the note's gravity-gradient load 3 rho omega^2 x along x
    (Eq 20) or ``"exact"`` for the unexpanded tidal-plus-centrifugal load of Eq 16.
    """

    orbit_rate_rad_s: float
    orbit_radius_m: float
    solar_pressure_pa: float
    delta_t_max_k: float
    sun_angle_rad: float
    field: str = "linear"


@dataclass(frozen=True)
class Solution:
    """One solved boom: the shape and the stress resultants along the arc (SI)."""

    s_m: np.ndarray
    theta_rad: np.ndarray
    moment_n_m: np.ndarray
    shear_n: np.ndarray
    tension_n: np.ndarray
    x_m: np.ndarray
    y_m: np.ndarray
    theta0_rad: float
    method: str
    max_residual: float
    boundary_residual: float
    nodes: int
    continuation_steps: int

    @property
    def tip(self) -> tuple[float, float]:
        return float(self.x_m[-1]), float(self.y_m[-1])

    @property
    def root_loads(self) -> tuple[float, float, float]:
        """Moment, shear and tension at the clamped root."""
        return (
            float(self.moment_n_m[0]),
            float(self.shear_n[0]),
            float(self.tension_n[0]),
        )

    def tip_deflection_m(self) -> tuple[float, float]:
        """Tip displacement from the undeflected tip: (normal, axial) components.

        Normal is along (-sin theta_0, cos theta_0) (the note's eta of Appendix A, positive for
        a counter-clockwise swing); axial is along the undeflected boom (negative: shortening).
        """
        length = float(self.s_m[-1])
        x_tip, y_tip = self.tip
        c, s = math.cos(self.theta0_rad), math.sin(self.theta0_rad)
        dx, dy = x_tip - length * c, y_tip - length * s
        return -s * dx + c * dy, c * dx + s * dy

    def chord_angle_rad(self) -> float:
        """Direction of the root-to-tip chord, measured from +x."""
        x_tip, y_tip = self.tip
        return math.atan2(y_tip, x_tip)


def orbit_rate_squared(surface_gravity_m_s2: float, earth_radius_m: float, altitude_m: float):
    """omega^2 of a circular orbit from the surface gravity (the note's Eq A9)."""
    radius = earth_radius_m + altitude_m
    return surface_gravity_m_s2 * (earth_radius_m / radius) ** 2 / radius


@dataclass(frozen=True)
class _Scaled:
    """Dimensionless load parameters (loads times l**3/EI, thermal curvature times l)."""

    gravity: float  # rho omega^2 l^4 / EI
    solar: float  # (4/3) p_o d l^3 / EI
    thermal: float  # e dT_max l / d
    orbit_radius: float  # R_0 / l
    alpha: float
    exact: bool


def _scaled(boom: Boom, env: Environment, load_factor: float) -> _Scaled:
    if env.field not in FIELDS:
        raise ValueError(f"field must be one of {FIELDS}, got {env.field!r}")
    length, stiffness = boom.length_m, boom.bending_stiffness_n_m2
    return _Scaled(
        gravity=load_factor
        * boom.mass_per_length_kg_per_m
        * env.orbit_rate_rad_s**2
        * length**4
        / stiffness,
        solar=load_factor
        * 4.0
        / 3.0
        * env.solar_pressure_pa
        * boom.diameter_m
        * length**3
        / stiffness,
        thermal=load_factor
        * boom.thermal_expansion_per_k
        * env.delta_t_max_k
        * length
        / boom.diameter_m,
        orbit_radius=env.orbit_radius_m / length,
        alpha=env.sun_angle_rad,
        exact=env.field == "exact",
    )


def _exact_field_terms(p: _Scaled, x, y):
    """(rx, ry, r2_rel, factor) of Eq 16 without the expansion of Eq 18: the load is
    rho omega^2 (1 - R0^3/R^3) R, with R = (rx, ry) from the Earth's centre."""
    rx, ry = p.orbit_radius + x, y
    # 1 - (R0/R)^3 with R^2/R0^2 = 1 + r2_rel; expm1/log1p keep the digits for x << R0.
    r2_rel = (2.0 * x + (x * x + y * y) / p.orbit_radius) / p.orbit_radius
    return rx, ry, r2_rel, -np.expm1(-1.5 * np.log1p(r2_rel))


def _rhs(p: _Scaled, state: np.ndarray) -> np.ndarray:
    theta, moment, shear, tension, x, y = state
    sin_t, cos_t = np.sin(theta), np.cos(theta)
    sun = np.sin(p.alpha - theta)
    if p.exact:
        rx, ry, _, factor = _exact_field_terms(p, x, y)
        load_x, load_y = p.gravity * factor * rx, p.gravity * factor * ry
    else:
        load_x, load_y = 3.0 * p.gravity * x, 0.0 * x
    normal = p.solar * sun * np.abs(sun) + load_x * sin_t - load_y * cos_t
    tangential = load_x * cos_t + load_y * sin_t
    dtheta = -moment - p.thermal * sun
    # np.array stacks the six rows for a mesh (collocation) and for one point (shooting) alike.
    return np.array(
        [
            dtheta,
            -shear,
            -normal + tension * dtheta,
            -tangential - shear * dtheta,
            cos_t,
            sin_t,
        ]
    )


def _field_and_gradient(p: _Scaled, x, y):
    """The gravity-gradient load (load_x, load_y) and its derivatives by x and y."""
    zero = 0.0 * x
    if not p.exact:
        return 3.0 * p.gravity * x, zero, 3.0 * p.gravity + zero, zero, zero, zero
    rx, ry, r2_rel, factor = _exact_field_terms(p, x, y)
    # d(1 - R0^3/R^3)/d(x, y) = 3 R0^3 R^-5 (rx, ry), with R0^3 R^-5 = (1 + r2_rel)^-2.5 / R0^2
    scale = 3.0 * np.exp(-2.5 * np.log1p(r2_rel)) / p.orbit_radius**2
    dfx, dfy = scale * rx, scale * ry
    g = p.gravity
    return (
        g * factor * rx,
        g * factor * ry,
        g * (dfx * rx + factor),
        g * dfy * rx,
        g * dfx * ry,
        g * (dfy * ry + factor),
    )


def _rhs_jacobian(p: _Scaled, state: np.ndarray) -> np.ndarray:
    """d(_rhs)/d(state), shape (6, 6, m): solve_bvp otherwise estimates it by finite
    differences, six more evaluations of the right-hand side at every Newton step."""
    theta, moment, shear, tension, x, y = state
    sin_t, cos_t = np.sin(theta), np.cos(theta)
    sun = np.sin(p.alpha - theta)
    dsun = -np.cos(p.alpha - theta)  # d sun / d theta
    load_x, load_y, dlx_dx, dlx_dy, dly_dx, dly_dy = _field_and_gradient(p, x, y)
    dtheta = -moment - p.thermal * sun
    ddtheta = -p.thermal * dsun  # d dtheta / d theta (and -1 by the moment)
    dnormal_dt = (
        2.0 * p.solar * np.abs(sun) * dsun + load_x * cos_t + load_y * sin_t
    )  # d normal / d theta
    dnormal_dx = dlx_dx * sin_t - dly_dx * cos_t
    dnormal_dy = dlx_dy * sin_t - dly_dy * cos_t
    dtang_dt = -load_x * sin_t + load_y * cos_t
    dtang_dx = dlx_dx * cos_t + dly_dx * sin_t
    dtang_dy = dlx_dy * cos_t + dly_dy * sin_t
    jac = np.zeros((6, 6, *np.shape(theta)))
    jac[0, 0], jac[0, 1] = ddtheta, -1.0
    jac[1, 2] = -1.0
    jac[2, 0] = -dnormal_dt + tension * ddtheta
    jac[2, 1] = -tension
    jac[2, 3] = dtheta
    jac[2, 4], jac[2, 5] = -dnormal_dx, -dnormal_dy
    jac[3, 0] = -dtang_dt - shear * ddtheta
    jac[3, 1] = shear
    jac[3, 2] = -dtheta
    jac[3, 4], jac[3, 5] = -dtang_dx, -dtang_dy
    jac[4, 0] = -sin_t
    jac[5, 0] = cos_t
    return jac


# Boundary conditions theta(0) = theta0, x(0) = y(0) = 0, M(l) = V(l) = T(l) = 0: linear, so
# their Jacobians are constant.
_BC_JAC_START = np.zeros((6, 6))
_BC_JAC_START[[0, 1, 2], [0, 4, 5]] = 1.0
_BC_JAC_END = np.zeros((6, 6))
_BC_JAC_END[[3, 4, 5], [1, 2, 3]] = 1.0


def _bc_jacobian(start, end):
    return _BC_JAC_START, _BC_JAC_END


def _straight(theta0: float, sigma: np.ndarray) -> np.ndarray:
    zeros = np.zeros_like(sigma)
    return np.vstack(
        [
            zeros + theta0,
            zeros,
            zeros,
            zeros,
            sigma * math.cos(theta0),
            sigma * math.sin(theta0),
        ]
    )


def _describe(boom: Boom, env: Environment, theta0: float) -> str:
    return (
        f"l={boom.length_m:.6g} m, EI={boom.bending_stiffness_n_m2:.6g} N m^2, "
        f"theta0={math.degrees(theta0):.6g} deg, alpha={math.degrees(env.sun_angle_rad):.6g} deg, "
        f"omega={env.orbit_rate_rad_s:.6g} rad/s, p_o={env.solar_pressure_pa:.6g} Pa, "
        f"dT_max={env.delta_t_max_k:.6g} K, field={env.field}"
    )


def _to_solution(boom, sigma, state, theta0, method, max_res, bc_res, steps) -> Solution:
    length, stiffness = boom.length_m, boom.bending_stiffness_n_m2
    return Solution(
        s_m=sigma * length,
        theta_rad=state[0].copy(),
        moment_n_m=state[1] * stiffness / length,
        shear_n=state[2] * stiffness / length**2,
        tension_n=state[3] * stiffness / length**2,
        x_m=state[4] * length,
        y_m=state[5] * length,
        theta0_rad=theta0,
        method=method,
        max_residual=float(max_res),
        boundary_residual=float(bc_res),
        nodes=int(sigma.size),
        continuation_steps=int(steps),
    )


def solve_boom(
    boom: Boom,
    env: Environment,
    theta0_rad: float,
    *,
    continuation_steps: int = 4,
    tolerance: float = 1.0e-8,
    nodes: int = 41,
    max_nodes: int = 20000,
    guess: Solution | None = None,
) -> Solution:
    """Solve the elastica BVP with scipy's collocation solver.

    Without ``guess`` the loads are raised from zero in ``continuation_steps`` equal steps, each
    solve starting from the previous shape (the first from the straight, unloaded boom). With a
    ``guess`` (a neighbouring solution, e.g. the previous point of a sweep) one full-load solve
    starts from it.
    """
    if guess is not None:
        sigma = guess.s_m / guess.s_m[-1]
        length, stiffness = boom.length_m, boom.bending_stiffness_n_m2
        state = np.vstack(
            [
                guess.theta_rad + (theta0_rad - guess.theta0_rad),
                guess.moment_n_m * length / stiffness,
                guess.shear_n * length**2 / stiffness,
                guess.tension_n * length**2 / stiffness,
                guess.x_m / guess.s_m[-1],
                guess.y_m / guess.s_m[-1],
            ]
        )
        factors = [1.0]
    else:
        if continuation_steps < 1:
            raise ValueError("continuation_steps must be at least 1")
        sigma = np.linspace(0.0, 1.0, nodes)
        state = _straight(theta0_rad, sigma)
        factors = [k / continuation_steps for k in range(1, continuation_steps + 1)]

    def bc(start, end):
        return np.array([start[0] - theta0_rad, start[4], start[5], end[1], end[2], end[3]])

    for factor in factors:
        params = _scaled(boom, env, factor)
        result = solve_bvp(
            lambda t, z, p=params: _rhs(p, z),
            bc,
            sigma,
            state,
            tol=tolerance,
            max_nodes=max_nodes,
            fun_jac=lambda t, z, p=params: _rhs_jacobian(p, z),
            bc_jac=_bc_jacobian,
        )
        if not result.success:
            raise SolverError(
                f"solve_bvp did not converge for the boom elastica at load factor {factor:.3g} "
                f"({result.message}); inputs: {_describe(boom, env, theta0_rad)}"
            )
        sigma, state = result.x, result.y
    bc_res = float(np.max(np.abs(bc(state[:, 0], state[:, -1]))))
    return _to_solution(
        boom,
        sigma,
        state,
        theta0_rad,
        "collocation (solve_bvp)",
        np.max(result.rms_residuals),
        bc_res,
        len(factors) if guess is None else 0,
    )


def shoot_boom(
    boom: Boom,
    env: Environment,
    theta0_rad: float,
    *,
    continuation_steps: int = 4,
    rtol: float = 1.0e-10,
    root_tolerance: float = 1.0e-10,
    samples: int = 201,
) -> Solution:
    """Solve the same BVP by shooting: guess M, V, tau at the root, integrate, zero the tip.

    An independent cross-check of :func:`solve_boom` (it shares only the right-hand side): the
    root values start from zero (unloaded boom) and follow the same continuation in the loads.
    """
    unknowns = np.zeros(3)
    sigma_out = np.linspace(0.0, 1.0, samples)

    def integrate(params, start):
        z0 = np.array([theta0_rad, start[0], start[1], start[2], 0.0, 0.0])
        return solve_ivp(
            lambda t, z: _rhs(params, z),
            (0.0, 1.0),
            z0,
            method="DOP853",
            rtol=rtol,
            atol=rtol * 1.0e-2,
            t_eval=sigma_out,
        )

    for k in range(1, continuation_steps + 1):
        params = _scaled(boom, env, k / continuation_steps)

        def tip_residual(start, params=params):
            run = integrate(params, start)
            return run.y[1:4, -1]

        found = root(tip_residual, unknowns, method="hybr", options={"xtol": root_tolerance})
        if not found.success:
            raise SolverError(
                f"shooting on the root moment, shear and tension did not converge at load factor "
                f"{k / continuation_steps:.3g} ({found.message}); inputs: "
                f"{_describe(boom, env, theta0_rad)}"
            )
        unknowns = found.x
    run = integrate(params, unknowns)
    bc_res = float(np.max(np.abs(run.y[1:4, -1])))
    return _to_solution(
        boom,
        run.t,
        run.y,
        theta0_rad,
        "shooting (solve_ivp + root)",
        bc_res,
        bc_res,
        continuation_steps,
    )


# --- the four-boom array --------------------------------------------------------------------

# Booms 1, 2 form the upper (outward-looking) V, booms 3, 4 the lower (Earth-looking) one.
BOOMS = (1, 2, 3, 4)


def root_angles_rad(half_angle_rad: float) -> dict[int, float]:
    """Root slope of each boom (the note's Figure 19): 1 and 2 up, 3 and 4 down."""
    return {
        1: half_angle_rad,
        2: -half_angle_rad,
        3: half_angle_rad - math.pi,
        4: math.pi - half_angle_rad,
    }


# Table 1 of the note: boom k is boom 1 solved with the sun at a mapped angle, then its
# coordinates mapped. (sun angle map, x sign, y sign)
TABLE1 = {
    1: (lambda a: a, 1.0, 1.0),
    2: (lambda a: -a, 1.0, -1.0),
    3: (lambda a: a - math.pi, -1.0, -1.0),
    4: (lambda a: math.pi - a, -1.0, 1.0),
}


def solve_array(boom: Boom, env: Environment, half_angle_rad: float, **kwargs):
    """Solve all four booms directly, each at its own root angle."""
    return {
        k: solve_boom(boom, env, t0, **kwargs) for k, t0 in root_angles_rad(half_angle_rad).items()
    }


def solve_array_table1(boom: Boom, env: Environment, half_angle_rad: float, **kwargs):
    """Solve all four booms the note's way: boom 1 with a substituted sun angle, then mapped.

    Returns ``{k: (s_m, x_m, y_m)}`` of each boom's mapped shape.
    """
    shapes = {}
    for k, (sun_map, sx, sy) in TABLE1.items():
        mapped_env = replace(env, sun_angle_rad=sun_map(env.sun_angle_rad))
        sol = solve_boom(boom, mapped_env, half_angle_rad, **kwargs)
        shapes[k] = (sol.s_m, sx * sol.x_m, sy * sol.y_m)
    return shapes


@dataclass(frozen=True)
class VGeometry:
    """How the two V antennas open, close and rotate (angles of root-to-tip chords, rad)."""

    upper_half_angle_rad: float
    lower_half_angle_rad: float
    upper_axis_rad: float  # bisector of the upper V (nominal 0)
    lower_axis_rad: float  # bisector of the lower V (nominal pi)

    @property
    def misalignment_rad(self) -> float:
        """Angle by which the two V axes are out of line (0 when collinear)."""
        return _wrap(self.lower_axis_rad - self.upper_axis_rad - math.pi)


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def v_geometry(solutions) -> VGeometry:
    """V half-angles and axes from the four booms' tip chords."""
    phi = {k: solutions[k].chord_angle_rad() for k in BOOMS}
    upper_half = 0.5 * _wrap(phi[1] - phi[2])
    upper_axis = phi[2] + upper_half
    lower_half = 0.5 * _wrap(phi[3] - phi[4])
    lower_axis = phi[4] + lower_half
    return VGeometry(upper_half, lower_half, _wrap(upper_axis), lower_axis % (2.0 * math.pi))


# --- Appendix A: the linear beam analysis ---------------------------------------------------


@dataclass(frozen=True)
class LinearTip:
    """Appendix A's small-deflection answer: loads on the undeflected boom, no tension stiffening.

    ``solar_load_n_per_m`` is A, ``gravity_load_gradient_n_per_m2`` is B,
    ``thermal_curvature_per_m`` is C; the three tip terms add to ``total_m`` (Eq A8), all
    along the note's eta.
    """

    solar_load_n_per_m: float
    gravity_load_gradient_n_per_m2: float
    thermal_curvature_per_m: float
    solar_term_m: float
    gravity_term_m: float
    thermal_term_m: float

    @property
    def total_m(self) -> float:
        return self.solar_term_m + self.gravity_term_m + self.thermal_term_m


def linear_tip(boom: Boom, env: Environment, theta0_rad: float) -> LinearTip:
    """Eqs A3-A8: constant solar load A, gravity-gradient load B*sigma, thermal curvature C."""
    sun = math.sin(env.sun_angle_rad - theta0_rad)
    a = 4.0 / 3.0 * env.solar_pressure_pa * boom.diameter_m * sun * abs(sun)
    b = 1.5 * boom.mass_per_length_kg_per_m * env.orbit_rate_rad_s**2 * math.sin(2.0 * theta0_rad)
    c = boom.thermal_expansion_per_k * env.delta_t_max_k / boom.diameter_m * sun
    return linear_tip_from_constants(boom, a, b, c)


def linear_tip_from_constants(boom: Boom, a: float, b: float, c: float) -> LinearTip:
    """Eq A8 from given load constants: A (N/m), B (N/m^2) and C (1/m).

    :func:`linear_tip` computes the constants from the boom and its environment; given the
    constants as a hand calculation rounds them, this is that calculation's tip deflection.
    """
    length, stiffness = boom.length_m, boom.bending_stiffness_n_m2
    return LinearTip(
        solar_load_n_per_m=a,
        gravity_load_gradient_n_per_m2=b,
        thermal_curvature_per_m=c,
        solar_term_m=-a * length**4 / (8.0 * stiffness),
        gravity_term_m=-11.0 * b * length**5 / (120.0 * stiffness),
        thermal_term_m=-c * length**2 / 2.0,
    )


def linear_profile_m(boom: Boom, lin: LinearTip, xi_m: np.ndarray) -> np.ndarray:
    """eta(xi) of Eq A7 along the undeflected boom."""
    length, stiffness = boom.length_m, boom.bending_stiffness_n_m2
    a, b, c = (
        lin.solar_load_n_per_m,
        lin.gravity_load_gradient_n_per_m2,
        lin.thermal_curvature_per_m,
    )
    xi = np.asarray(xi_m, dtype=float)
    return (
        -a / stiffness * (length**2 * xi**2 / 4.0 - length * xi**3 / 6.0 + xi**4 / 24.0)
        - b / stiffness * (length**3 * xi**2 / 6.0 - length**2 * xi**3 / 12.0 + xi**5 / 120.0)
        - c * xi**2 / 2.0
    )


def gravity_parameter(boom: Boom, env: Environment) -> float:
    """3 rho omega^2 l^4 / EI: the gravity-gradient load relative to the boom's stiffness."""
    return (
        3.0
        * boom.mass_per_length_kg_per_m
        * env.orbit_rate_rad_s**2
        * boom.length_m**4
        / boom.bending_stiffness_n_m2
    )


def scaled_loads(env: Environment, factor: float) -> Environment:
    """The environment with every load (gravity gradient, solar pressure, thermal) times factor.

    The gravity gradient scales with omega^2, so omega is scaled by sqrt(factor).
    """
    return replace(
        env,
        orbit_rate_rad_s=env.orbit_rate_rad_s * math.sqrt(factor),
        solar_pressure_pa=env.solar_pressure_pa * factor,
        delta_t_max_k=env.delta_t_max_k * factor,
    )
