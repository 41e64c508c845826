"""Disturbing torques and pointing errors of large Earth-oriented reflectors (Hedgepeth et al.
1981, NASA CR-165744, Chapter 1 by R. H. MacNeal): environment, candidate control systems,
gravity-gradient stability and the thermal feed-support error.

The reflector is a shallow cap of aperture D and focal length f; its surface is a paraboloid
z = r^2/(4f) or a sphere of radius 2f (the chapter's Appendix B uses the sphere). Axes as the
chapter's Appendix D: x forward along the flight path, y to the right, z down toward the Earth
(the pointing axis). Inertia integrals I_ab = int rho a b dv (not the usual moments of inertia).

SI units throughout; altitudes in m unless a name says km. Dynamics of the anchor-cable system,
the Mathieu stability bands and the integral-feedback loop are in :mod:`lss.pointing_dynamics`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from itertools import pairwise

import numpy as np
from scipy import integrate, optimize

from lss.errors import SolverError

SHAPES = ("paraboloid", "sphere")
MASS_DISTRIBUTIONS = ("surface", "aperture")


# ------------------------------------------------------------------------------ orbit
def orbital_radius(earth_radius_m: float, altitude_m: float) -> float:
    return earth_radius_m + altitude_m


def orbital_rate_squared(mu_m3_s2: float, earth_radius_m: float, altitude_m: float) -> float:
    """Omega^2 = mu / R^3 of a circular orbit at ``altitude_m``."""
    return mu_m3_s2 / orbital_radius(earth_radius_m, altitude_m) ** 3


def orbital_rate_squared_from_gravity(
    surface_gravity_m_s2: float, earth_radius_m: float, altitude_m: float
) -> float:
    """Omega^2 = g R^2 / (R + h)^3: the circular orbit with mu written as g R^2, as a table
    computed from the surface gravity and a radius is."""
    return (
        surface_gravity_m_s2 * earth_radius_m**2 / orbital_radius(earth_radius_m, altitude_m) ** 3
    )


def synchronous_rate_squared(sidereal_day_s: float) -> float:
    """Omega^2 of the geosynchronous orbit: one revolution per sidereal day."""
    return (2.0 * math.pi / sidereal_day_s) ** 2


def orbital_period(mu_m3_s2: float, earth_radius_m: float, altitude_m: float) -> float:
    return 2.0 * math.pi / math.sqrt(orbital_rate_squared(mu_m3_s2, earth_radius_m, altitude_m))


def circular_speed(mu_m3_s2: float, earth_radius_m: float, altitude_m: float) -> float:
    return math.sqrt(mu_m3_s2 / orbital_radius(earth_radius_m, altitude_m))


def sun_angular_diameter(sun_radius_m: float, sun_distance_m: float) -> float:
    return 2.0 * math.asin(sun_radius_m / sun_distance_m)


def penumbra_crossing(
    mu_m3_s2: float, earth_radius_m: float, altitude_m: float, sun_diameter_rad: float
) -> tuple[float, float]:
    """(time s, path length m) to cross the penumbra, Sun in the orbit plane.

    The Earth's limb keeps a fixed depression below the local horizontal while the local frame
    turns at Omega, so the Sun's disc sets behind the limb at the rate Omega: the crossing takes
    the Sun's angular diameter divided by Omega.
    """
    rate = math.sqrt(orbital_rate_squared(mu_m3_s2, earth_radius_m, altitude_m))
    time = sun_diameter_rad / rate
    return time, time * circular_speed(mu_m3_s2, earth_radius_m, altitude_m)


# --------------------------------------------------------------- atmosphere (tabulated)
def _check_table(altitudes: Sequence[float], values: Sequence[float]) -> None:
    if len(altitudes) != len(values) or len(altitudes) < 2:
        raise ValueError("pressure table needs matching altitude and value lists (>= 2 rows)")
    if any(b <= a for a, b in pairwise(altitudes)):
        raise ValueError("pressure table altitudes must increase")
    if any(v <= 0 for v in values):
        raise ValueError("pressure table values must be positive")


def drag_pressure(
    altitude: float, altitudes: Sequence[float], pressures: Sequence[float], law: str = "log"
) -> float:
    """Stagnation pressure P_d at ``altitude`` from a table: interpolated linearly in log P
    (``law="log"``: an exponential atmosphere between rows) or in P (``law="linear"``: how a
    reader interpolates a short printed table). Extrapolates in log P beyond the table."""
    _check_table(altitudes, pressures)
    h = np.asarray(altitudes, float)
    p = np.asarray(pressures, float)
    inside = h[0] <= altitude <= h[-1]
    if law == "linear" and inside:
        return float(np.interp(altitude, h, p))
    if law not in ("log", "linear"):
        raise ValueError(f"law must be 'log' or 'linear', not {law!r}")
    i = int(np.clip(np.searchsorted(h, altitude) - 1, 0, len(h) - 2))
    slope = math.log(p[i + 1] / p[i]) / (h[i + 1] - h[i])
    return float(p[i] * math.exp(slope * (altitude - h[i])))


def altitude_for_drag_pressure(
    target: float, altitudes: Sequence[float], pressures: Sequence[float], law: str = "log"
) -> float:
    """Inverse of :func:`drag_pressure`: the altitude where the table gives ``target``."""
    _check_table(altitudes, pressures)
    if any(b >= a for a, b in pairwise(pressures)):
        raise ValueError("pressure table must decrease with altitude to be inverted")
    low, high = altitudes[0] - 2e5, altitudes[-1] + 2e5

    def gap(h):
        return math.log(drag_pressure(h, altitudes, pressures, law) / target)

    try:
        return optimize.brentq(gap, low, high, xtol=1e-3)
    except ValueError as exc:
        raise SolverError(
            f"no altitude in [{low:g}, {high:g}] m gives drag pressure {target:g} Pa"
        ) from exc


# ------------------------------------------------------------ aerodynamic moment (App. B)
def cap_half_angle(focal_ratio: float) -> float:
    """theta_D of a spherical cap of radius 2f and aperture D: sin theta_D = D / (4 f) (Eq B-9)."""
    if focal_ratio <= 0.25:
        raise ValueError(f"f/D = {focal_ratio:g} is too small for a spherical cap of radius 2f")
    return math.asin(1.0 / (4.0 * focal_ratio))


def _cap_integral(theta: float) -> float:
    """12 theta - 8 sin 2theta + sin 4theta (Eq B-7), by its series for small theta, where the
    closed form loses most of its digits to cancellation (leading term 6.4 theta^5)."""
    if theta > 0.3:
        return 12.0 * theta - 8.0 * math.sin(2.0 * theta) + math.sin(4.0 * theta)
    # sum over odd n >= 5 of (-1)^((n-1)/2) (4^n - 8 2^n) theta^n / n!
    total, n = 0.0, 5
    while True:
        term = _cap_series_term(theta, n)
        total += term
        if abs(term) < 1e-18 * abs(total):
            return total
        n += 2


def drag_moment_coefficient(focal_ratio: float) -> float:
    """C_m = 4 M_d / (pi p_d D^3) of a smooth spherical cap, arm 2f (Eq B-8)."""
    return 4.0 / (3.0 * math.pi) * focal_ratio**3 * _cap_integral(cap_half_angle(focal_ratio))


def _cap_series_term(theta: float, n: int) -> float:
    """The theta^n term (n odd, >= 5) of 12 theta - 8 sin 2theta + sin 4theta."""
    return (-1) ** ((n - 1) // 2) * (4.0**n - 8.0 * 2.0**n) * theta**n / math.factorial(n)


def drag_moment_coefficient_series(focal_ratio: float, terms: int) -> float:
    """C_m of Eq B-8 with the cap integral cut after ``terms`` terms of its series in theta_D
    (6.4 theta^5 - 3.048 theta^7 + ...): the leading-order value that a hand computation reaches
    when it expands the cancelling closed form instead of evaluating it."""
    if terms < 1:
        raise ValueError(f"terms must be at least 1, not {terms}")
    theta = cap_half_angle(focal_ratio)
    integral = sum(_cap_series_term(theta, 5 + 2 * k) for k in range(terms))
    return 4.0 / (3.0 * math.pi) * focal_ratio**3 * integral


def drag_moment_coefficient_rounded(focal_ratio: float, digits: int, what: str) -> float:
    """C_m of Eq B-8 in its closed form with ``digits`` significant digits kept: in theta_D
    (``what="angle"``), in the sines (``"sines"``) or in each of the three cancelling terms
    (``"terms"``); the ways a table computed by hand can lose the digits the cancellation needs."""

    def keep(x):
        return float(f"{x:.{digits}g}")

    theta = cap_half_angle(focal_ratio)
    if what == "angle":
        t = keep(theta)
        integral = 12.0 * t - 8.0 * math.sin(2.0 * t) + math.sin(4.0 * t)
    elif what == "sines":
        integral = 12.0 * theta - 8.0 * keep(math.sin(2.0 * theta)) + keep(math.sin(4.0 * theta))
    elif what == "terms":
        integral = (
            keep(12.0 * theta) - keep(8.0 * math.sin(2.0 * theta)) + keep(math.sin(4.0 * theta))
        )
    else:
        raise ValueError(f"what must be 'angle', 'sines' or 'terms', not {what!r}")
    return 4.0 / (3.0 * math.pi) * focal_ratio**3 * integral


def drag_coefficient_from_moment(focal_ratio: float, moment_coefficient: float) -> float:
    """C_d = (1/2)(D/f) C_m (Eq B-10)."""
    return 0.5 * moment_coefficient / focal_ratio


def _cap_point(theta, phi, radius):
    """Point of the sphere of ``radius`` about the origin, vertex at (0, 0, -radius)."""
    s = np.sin(theta)
    return np.array([s * np.cos(phi), s * np.sin(phi), -np.cos(theta)]) * radius


def newtonian_cap_loads(focal_ratio: float) -> tuple[float, float]:
    """(drag, pitching moment about the vertex) on a smooth spherical cap (D = 1, p_d = 1) in
    Newtonian flow along +x, normal to the pointing axis, by direct surface integration.

    The convex face of the upstream half meets the flow; the downstream half lies in its shade
    (its projection on the y-z plane is the same). Each element carries p_d cos^2(gamma) along
    its inward normal. The moment is taken about the vertex, so that the integration also checks
    the 2f arm of Eq B-3, and the integrand is built from the geometry, not from Eq B-7.
    """
    radius = 2.0 * focal_ratio
    theta_d = cap_half_angle(focal_ratio)
    flow = np.array([1.0, 0.0, 0.0])
    vertex = np.array([0.0, 0.0, -radius])

    def force(theta, phi):
        outward = _cap_point(theta, phi, 1.0)
        cos_gamma = -outward @ flow
        return -outward * cos_gamma**2 * radius**2 * math.sin(theta)

    def drag(phi, theta):
        return force(theta, phi) @ flow

    def moment(phi, theta):
        arm = _cap_point(theta, phi, radius) - vertex
        return np.cross(arm, force(theta, phi))[1]

    upstream = (math.pi / 2, 3 * math.pi / 2)
    drag_force = integrate.dblquad(drag, 0.0, theta_d, *upstream, epsabs=1e-14)[0]
    pitch = integrate.dblquad(moment, 0.0, theta_d, *upstream, epsabs=1e-14)[0]
    return drag_force, pitch


def drag_coefficients_numerical(focal_ratio: float) -> tuple[float, float]:
    """(C_m, C_d) from :func:`newtonian_cap_loads`, flow along x (normal to the axis)."""
    drag, moment = newtonian_cap_loads(focal_ratio)
    area = math.pi / 4.0
    return abs(moment) / area, drag / area


def drag_moment(moment_coefficient: float, drag_pressure_pa: float, diameter_m: float) -> float:
    """M_d = C_m (pi/4) P_d D^3 (Eq 2)."""
    return moment_coefficient * math.pi / 4.0 * drag_pressure_pa * diameter_m**3


# -------------------------------------------------------------- solar moment (Eqs 5-7)
def strip_moment_per_length(
    pressure_pa: float, chord_m: float, radius_m: float, sun_angle_rad: float
) -> float:
    """m_theta = p_s C^3 sin(2 gamma) / (12 R_c) on a shallow cylindrical strip (Eq 5)."""
    return pressure_pa * chord_m**3 * math.sin(2 * sun_angle_rad) / (12.0 * radius_m)


def strip_moment_per_length_exact(
    pressure_pa: float, chord_m: float, radius_m: float, sun_angle_rad: float
) -> float:
    """Eq 5 without its small-angle expansion: p cos^2(gamma + psi) on a circular-arc strip
    (arc angle psi from the mid-normal), shading ignored. Normal forces pass through the centre
    of curvature, so the moment about mid-chord is the tangential resultant times the distance
    R_c cos(beta) from the centre to the chord."""
    beta = math.asin(chord_m / (2 * radius_m))
    tangential = integrate.quad(
        lambda psi: pressure_pa * math.cos(sun_angle_rad + psi) ** 2 * math.sin(psi) * radius_m,
        -beta,
        beta,
        epsabs=1e-15,
    )[0]
    return abs(tangential) * radius_m * math.cos(beta)


def solar_moment_coefficient(focal_ratio: float, sun_angle_rad: float) -> float:
    """k_s = (1/24)(D/f) sin 2gamma (Eq 7): Eq 5 with chord D applied to the whole disc."""
    return math.sin(2 * sun_angle_rad) / (24.0 * focal_ratio)


def solar_moment_coefficient_cap(focal_ratio: float, sun_angle_rad: float) -> float:
    """k_s of a perfectly reflecting spherical cap (radius 2f), by surface integration about
    the vertex, Sun on the concave side at ``sun_angle_rad`` from the axis, no shading.

    Every element carries p_s cos^2(gamma') along its normal, so the resultant passes through
    the centre; integrating chord by chord gives exactly (1/32)(D/f) sin 2gamma, 3/4 of Eq 7,
    because chords away from the centre line are shorter than D.
    """
    radius = 2.0 * focal_ratio
    theta_d = cap_half_angle(focal_ratio)
    sun = np.array([math.sin(sun_angle_rad), 0.0, math.cos(sun_angle_rad)])
    vertex = np.array([0.0, 0.0, -radius])

    def moment(phi, theta):
        outward = _cap_point(theta, phi, 1.0)
        inward = -outward  # the concave face, which looks toward +z
        cos_g = inward @ sun
        if cos_g <= 0:
            return 0.0
        force = -inward * cos_g**2 * radius**2 * math.sin(theta)
        arm = _cap_point(theta, phi, radius) - vertex
        return np.cross(arm, force)[1]

    value = integrate.dblquad(moment, 0.0, theta_d, 0.0, 2 * math.pi, epsabs=1e-13)[0]
    return abs(value) / (math.pi / 4.0)


def solar_moment(coefficient: float, pressure_pa: float, diameter_m: float) -> float:
    """M = k_s (pi/4) p_s D^3 (Eq 6)."""
    return coefficient * math.pi / 4.0 * pressure_pa * diameter_m**3


def gravity_gradient_equivalent_pressure(rate_squared: float, unbalance_kg_per_m: float) -> float:
    """Pressure equivalent to the gravity gradient on a mass unbalance (mass per unit area times
    offset, kg/m) set 45 deg from the pointing axis: 3 Omega^2 sin45 cos45 m'd (Figure 1)."""
    return 1.5 * rate_squared * unbalance_kg_per_m


# ------------------------------------------------------------ control systems (Sec. 4)
def expelled_mass_per_area_solar(
    moment_coefficient: float, pressure_pa: float, mission_s: float, g0: float, isp_s: float
) -> float:
    """m'_e = 4 k p_s t_m / (G I_sp): jets on the rim (arm D/4 on average, Eq 9) balancing
    M_o = k (pi/4) p_s D^3 (Eqs 10-12)."""
    return 4.0 * moment_coefficient * pressure_pa * mission_s / (g0 * isp_s)


def expelled_mass_per_area_drag(
    drag_coefficient: float, pressure_pa: float, mission_s: float, g0: float, isp_s: float
) -> float:
    """m'_e = C_d p_d t_m / (G I_sp): thrust G m_e I_sp / t_m balancing the drag (Eqs 13-15)."""
    return drag_coefficient * pressure_pa * mission_s / (g0 * isp_s)


def drag_pressure_for_expellant(
    mass_per_area: float, drag_coefficient: float, mission_s: float, g0: float, isp_s: float
) -> float:
    """The p_d that an expellant load m'_e can balance for t_m (Eq 15 inverted)."""
    return mass_per_area * g0 * isp_s / (drag_coefficient * mission_s)


def wheel_tip_speed(stress_pa: float, density_kg_m3: float) -> float:
    """sqrt(sigma/rho): angular momentum per unit wheel mass and radius (Eq 16)."""
    return math.sqrt(stress_pa / density_kg_m3)


def wheel_to_jet_coefficient(tip_speed: float, g0: float, isp_s: float) -> float:
    """M_w/M_e = c (m_w/m_e)(r/D) with c = 4 sqrt(sigma/rho) / (G I_sp) (Eqs 18-19)."""
    return 4.0 * tip_speed / (g0 * isp_s)


@dataclass(frozen=True)
class Gyrostabilizer:
    """Coefficients of Eqs 22-31 (D in m, masses in kg, m' in kg/m^2, t in s)."""

    moment_per_d3: float  # M_x = c D^3 (Eq 22)
    momentum_per_wheel_mass: float  # H = h m_w (Eq 23)
    roll_per_mass: float  # phi = c m_r D^5 / m_w^2 (Eq 25)
    roll_per_area: float  # phi = c m' D^3 / m'_w^2 (Eq 27)
    roll_with_fraction: float  # phi = c D^3 / m' with m'_w = fraction m' (Eq 28)
    yaw_rate_per_area: float  # psi = c D t / m'_w (Eq 31)


def gyrostabilizer(
    moment_coefficient: float,
    pressure_pa: float,
    wheel_radius_m: float,
    tip_speed: float,
    wheel_fraction: float,
) -> Gyrostabilizer:
    """Steady roll moment M_x against a pitch wheel: phi = I_z M_x / H^2, psi = M_x t / H (Eq
    21), with I_z = m_r D^2 / 8 (Eq 24), m_r = (pi/4) m' D^2 and m_w = (pi/4) m'_w D^2."""
    c_m = moment_coefficient * math.pi / 4.0 * pressure_pa
    h = wheel_radius_m * tip_speed
    roll_mass = c_m / (8.0 * h**2)
    roll_area = roll_mass / (math.pi / 4.0)
    return Gyrostabilizer(
        moment_per_d3=c_m,
        momentum_per_wheel_mass=h,
        roll_per_mass=roll_mass,
        roll_per_area=roll_area,
        roll_with_fraction=roll_area / wheel_fraction**2,
        yaw_rate_per_area=yaw_rate_coefficient(c_m, h),
    )


def yaw_rate_coefficient(moment_per_d3: float, momentum_per_wheel_mass: float) -> float:
    """psi / (D t / m'_w) = c / (h pi/4) for M_x = c D^3 and H = h m_w, m_w = (pi/4) m'_w D^2
    (Eqs 21-23, 31)."""
    return moment_per_d3 / (momentum_per_wheel_mass * math.pi / 4.0)


def yaw_drift(coefficient, diameter_m, time_s, wheel_mass_per_area_kg_m2):
    """psi = c D t / m'_w (Eq 31). Plain products and a quotient, so that decimal inputs (the
    printed coefficients, say) give the exact decimal result of the source's arithmetic."""
    return coefficient * diameter_m * time_s / wheel_mass_per_area_kg_m2


def best_control_surface_angle() -> tuple[float, float]:
    """(alpha, max sin^2(alpha) cos(alpha)) of a flat plate in Newtonian flow (Eq 35)."""
    alpha = math.atan(math.sqrt(2.0))
    return alpha, math.sin(alpha) ** 2 * math.cos(alpha)


def aerodynamic_surface_area_ratio(moment_coefficient: float, arm_over_d: float = 0.5) -> float:
    """Minimum A_c/A_r: C_m P_d A_r D = max(sin^2 a cos a) P_d A_c arm (Eqs 33-36)."""
    return moment_coefficient / (arm_over_d * best_control_surface_angle()[1])


def solar_panel_area_ratio(moment_coefficient: float) -> float:
    """A_c/A_r from k_s p_s A_r D = (1/4) p_s A_c D: one panel at 45 deg, arm D/2 (Eqs 37-40)."""
    return 4.0 * moment_coefficient


def magnetic_torque_per_mass(
    field_t: float, power_mass_kg_per_w: float, resistivity_ohm_m: float, density_kg_m3: float
) -> float:
    """M/(D m_c) = B / (8 sqrt(C R' rho)) of a loop whose conductor area minimises the mass of
    wire plus power supply for a given current (Eqs 41-43)."""
    return field_t / (8.0 * math.sqrt(power_mass_kg_per_w * resistivity_ohm_m * density_kg_m3))


def magnetic_optimal_current(
    loop_diameter_m: float,
    control_mass_kg: float,
    power_mass_kg_per_w: float,
    resistivity_ohm_m: float,
    density_kg_m3: float,
) -> float:
    """I = m_c / (2 pi D sqrt(C R' rho)): wire mass rho pi D a equals the supply mass C I^2 R."""
    root = math.sqrt(power_mass_kg_per_w * resistivity_ohm_m * density_kg_m3)
    return control_mass_kg / (2.0 * math.pi * loop_diameter_m * root)


def solar_panel_torque_per_mass(pressure_pa: float, area_per_mass_m2_kg: float) -> float:
    """M/(D m_c) = (1/4) p_s (A_c/m_c) (Eq 45)."""
    return 0.25 * pressure_pa * area_per_mass_m2_kg


def dipole_field(surface_equator_t: float, earth_radius_m: float, altitude_m: float, lat: float):
    """|B| of a centred dipole: B0 (R/r)^3 sqrt(1 + 3 sin^2 latitude)."""
    ratio = earth_radius_m / (earth_radius_m + altitude_m)
    return surface_equator_t * ratio**3 * math.sqrt(1.0 + 3.0 * math.sin(lat) ** 2)


# -------------------------------------------------- reflector and feed inertia (Sec. 5.1)
@dataclass(frozen=True)
class Inertia:
    """Inertia integrals about the centre of mass, per m_r D^2 (reflector mass m_r)."""

    izz: float  # int rho z^2 dv / (m_r D^2), z along the pointing axis
    ixx: float  # int rho x^2 dv / (m_r D^2) (= iyy, axisymmetric)
    cg_from_vertex: float  # / D, toward the feed

    @property
    def coefficient(self) -> float:
        """C_i = (I_zz - I_xx)/((pi/4) m' D^4) = (I_zz - I_xx)/(m_r D^2) (Eq 51)."""
        return self.izz - self.ixx

    @property
    def ratio(self) -> float:
        return self.izz / self.ixx


def _surface(shape: str, focal_ratio: float):
    if shape == "paraboloid":
        return (lambda r: r * r / (4 * focal_ratio)), (lambda r: r / (2 * focal_ratio))
    if shape == "sphere":
        rad = 2.0 * focal_ratio
        return (lambda r: rad - math.sqrt(rad * rad - r * r)), (
            lambda r: r / math.sqrt(rad * rad - r * r)
        )
    raise ValueError(f"shape must be one of {SHAPES}, not {shape!r}")


def reflector_moments(
    focal_ratio: float, shape: str = "paraboloid", distribution: str = "surface"
) -> tuple[float, float, float]:
    """(<z>, <z^2>, <x^2>) of the reflector about its vertex, per D, D^2, D^2: mass uniform per
    unit surface area (a shell of constant thickness) or per unit aperture area."""
    if distribution not in MASS_DISTRIBUTIONS:
        raise ValueError(f"distribution must be one of {MASS_DISTRIBUTIONS}")
    height, slope = _surface(shape, focal_ratio)

    def weight(r):
        return r * (math.sqrt(1.0 + slope(r) ** 2) if distribution == "surface" else 1.0)

    mass = integrate.quad(weight, 0.0, 0.5, epsabs=1e-15)[0]

    def mean(fn):
        return integrate.quad(lambda r: weight(r) * fn(r), 0.0, 0.5, epsabs=1e-15)[0] / mass

    return mean(height), mean(lambda r: height(r) ** 2), mean(lambda r: r * r / 2.0)


def reflector_feed_inertia(
    focal_ratio: float,
    feed_ratio: float,
    shape: str = "paraboloid",
    distribution: str = "surface",
) -> Inertia:
    """Reflector plus a point feed of mass feed_ratio m_r at the focus; supports massless."""
    z_mean, z2_mean, x2_mean = reflector_moments(focal_ratio, shape, distribution)
    total = 1.0 + feed_ratio
    cg = (z_mean + feed_ratio * focal_ratio) / total
    izz = z2_mean + feed_ratio * focal_ratio**2 - total * cg**2
    return Inertia(izz=izz, ixx=x2_mean, cg_from_vertex=cg)


def minimum_feed_ratio(
    focal_ratio: float, shape: str = "paraboloid", distribution: str = "surface"
) -> float:
    """The least m_feed/m_refl for which I_zz > I_xx (the pointing axis has the least moment)."""

    def margin(mu):
        inertia = reflector_feed_inertia(focal_ratio, mu, shape, distribution)
        return inertia.izz - inertia.ixx

    if margin(0.0) > 0:
        return 0.0
    try:
        return optimize.brentq(margin, 0.0, 1e3, xtol=1e-12)
    except ValueError as exc:
        raise SolverError(
            f"no feed mass up to 1000 m_r stabilises f/D = {focal_ratio:g} "
            f"({shape}, {distribution})"
        ) from exc


# ------------------------------------------------------- rigid-body errors (Eqs 48-60)
def steady_errors(
    rate_squared: float, ixx: float, iyy: float, izz: float, moments: Sequence[float]
) -> tuple[float, float, float]:
    """(roll, pitch, yaw) under steady moments (M_x, M_y, M_z), principal axes (Eqs 48-50)."""
    mx, my, mz = moments
    return (
        mx / (4 * rate_squared * (izz - iyy)),
        my / (3 * rate_squared * (izz - ixx)),
        mz / (rate_squared * (ixx - iyy)),
    )


def steady_pitch_error(
    moment_coefficient: float,
    pressure_pa: float,
    inertia_coefficient: float,
    rate_squared: float,
    mass_per_area_times_d: float,
) -> float:
    """theta_0 = C_m p / (3 C_i Omega^2 m' D) (Eq 52; Eq 59 without the amplification)."""
    return (
        moment_coefficient
        * pressure_pa
        / (3 * inertia_coefficient * rate_squared * mass_per_area_times_d)
    )


def pitch_frequency_ratio(izz_over_ixx: float) -> float:
    """omega_y/Omega = sqrt(3 (I_zz - I_xx)/(I_zz + I_xx)) (Eqs 56, D-8)."""
    return math.sqrt(3 * (izz_over_ixx - 1) / (izz_over_ixx + 1))


def amplification(frequency_ratio: float) -> float:
    """1 / (1 - (omega/omega_y)^2) of an undamped oscillator (Eq 55)."""
    return 1.0 / (1.0 - frequency_ratio**2)


def roll_yaw_frequency_ratios(izz_over_ixx: float, ixx_over_iyy: float) -> tuple[float, float]:
    """(omega/Omega)^2 of the two coupled roll-yaw modes, roots of Eq D-9 (I_yy = 1)."""
    iyy = 1.0
    ixx = ixx_over_iyy
    izz = izz_over_ixx * ixx
    a = (ixx + iyy) * (izz + iyy)
    b = -(4 * (ixx + iyy) * (izz - iyy) + (izz + iyy) * (ixx - iyy) + 4 * iyy**2)
    c = 4 * (izz - iyy) * (ixx - iyy)
    roots = np.roots([a, b, c])
    return tuple(sorted(roots.real if np.all(np.isreal(roots)) else roots))


def rigid_body_eigenvalues(ixx, iyy, izz) -> np.ndarray:
    """Eigenvalues (units of Omega) of the full Eq D-2, principal axes: [I p^2 + B p + K] = 0
    with the Coriolis coupling 2 Omega I_yy between roll and yaw (Eqs D-3 to D-5).

    The inertias may be arrays (broadcast together): the result then has their shape plus a
    last axis of the six eigenvalues, from one batched call (each matrix is solved by the same
    LAPACK routine as alone, so the values are the same)."""
    ixx, iyy, izz = np.broadcast_arrays(*(np.asarray(v, float) for v in (ixx, iyy, izz)))
    inertia = np.stack([iyy + izz, ixx + izz, ixx + iyy], axis=-1)  # diagonal
    # state matrix [[0, 1], [-I^-1 K, -I^-1 B]]; I is diagonal, so I^-1 scales the rows
    state = np.zeros((*ixx.shape, 6, 6))
    state[..., [0, 1, 2], [3, 4, 5]] = 1.0
    minus_inv = -(1.0 / inertia)
    stiffness = np.stack([4 * (izz - iyy), 3 * (izz - ixx), ixx - iyy], axis=-1)
    state[..., [3, 4, 5], [0, 1, 2]] = minus_inv * stiffness
    # the Coriolis terms B[0, 2] = -2 I_yy and B[2, 0] = 2 I_yy
    state[..., 3, 5] = minus_inv[..., 0] * (2.0 * -iyy)
    state[..., 5, 3] = minus_inv[..., 2] * (2.0 * iyy)
    return np.linalg.eigvals(state)


# --------------------------------------------------------- anchor and cable (Eqs 62-69)
def cable_tension(rate_squared: float, anchor_mass: float, anchor_distance: float) -> float:
    """T = 3 Omega^2 m_a z_a (Eq 62)."""
    return 3 * rate_squared * anchor_mass * anchor_distance


def anchor_distance(mass: float, anchor_mass: float, cable_m: float, harness_m: float) -> float:
    """z_a = m/(m + m_a) (l + l_a): anchor to the system's centre of mass (Eq 63)."""
    return mass / (mass + anchor_mass) * (harness_m + cable_m)


def anchor_inertia_coefficient(
    anchor_to_reflector_mass: float, anchor_distance_m: float, harness_m: float, diameter_m: float
) -> float:
    """C_i = (m_a/m_r)(z_a l / D^2) (Eq 66)."""
    return anchor_to_reflector_mass * anchor_distance_m * harness_m / diameter_m**2


def minimum_anchor_parameter(
    moment_coefficient: float, pressure_pa: float, rate_squared: float
) -> float:
    """(m' z_a m_a/m_r)_min = 2 C_m p_d / (3 Omega^2): trim to the slack limit D/(2l) (Eq 68)."""
    return 2 * moment_coefficient * pressure_pa / (3 * rate_squared)


def anchor_cable_length(
    parameter: float, margin: float, mass_per_area: float, anchor_to_reflector_mass: float
) -> float:
    """z_a = margin (m' z_a m_a/m_r)_min / (m' m_a/m_r) (Eq 69)."""
    return margin * parameter / (mass_per_area * anchor_to_reflector_mass)


# ------------------------------------------------ thermal feed-support error (App. A)
def feed_support_length(focal_ratio: float, shape: str = "sphere") -> float:
    """l/D of a straight support from the rim to the focus."""
    height, _ = _surface(shape, focal_ratio)
    return math.hypot(0.5, focal_ratio - height(0.5))


def strain_per_pointing_error(focal_ratio: float, shape: str = "sphere") -> float:
    """Delta eps / theta = (D/l)^2 (f/D), from theta = Delta eps (l/D)^2 (D/f) (Eq A-2)."""
    return focal_ratio / feed_support_length(focal_ratio, shape) ** 2


def thermal_pointing_error_exact(
    focal_ratio: float, strain_difference: float, shape: str = "sphere"
) -> float:
    """Pointing error x/f when the two supports become l(1 +- Delta eps/2), by intersecting the
    two circles exactly (no small-strain expansion)."""
    height, _ = _surface(shape, focal_ratio)
    rise = focal_ratio - height(0.5)
    length = math.hypot(0.5, rise)
    left, right = length * (1 + strain_difference / 2), length * (1 - strain_difference / 2)
    # rims at x = -1/2 and +1/2; feed at (x, z): x = (left^2 - right^2) / (2 * 1)
    x = (left**2 - right**2) / 2.0
    return x / focal_ratio


# ------------------------------------------------------------------ Mathieu-Hill bands
def floquet_traces(frequency_ratios: np.ndarray, epsilon: float, steps: int = 2000) -> np.ndarray:
    """Trace of the monodromy matrix of theta'' + w^2 (1 + eps cos t) theta = 0 over one orbit
    (time in 1/Omega, w = omega_y/Omega), for arrays of w and eps (broadcast together):
    |trace| > 2 is unstable (Eq 61)."""
    w2, eps = np.broadcast_arrays(
        np.asarray(frequency_ratios, float) ** 2, np.asarray(epsilon, float)
    )
    h = 2 * math.pi / steps
    # two solutions at once: (theta, theta') starting from (1, 0) and (0, 1)
    y = np.zeros((4, *w2.shape))
    y[0] = 1.0
    y[3] = 1.0

    def rhs(t, y):
        k = w2 * (1 + eps * math.cos(t))
        return np.stack([y[1], -k * y[0], y[3], -k * y[2]])

    t = 0.0
    for _ in range(steps):
        k1 = rhs(t, y)
        k2 = rhs(t + h / 2, y + h / 2 * k1)
        k3 = rhs(t + h / 2, y + h / 2 * k2)
        k4 = rhs(t + h, y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t += h
    return y[0] + y[3]


def instability_band(
    epsilon: float, low: float, high: float, points: int = 400, steps: int = 800
) -> tuple[float, float]:
    """(start, end) of the unstable range of omega_y/Omega inside [low, high]: a scan of the
    Floquet trace, then each edge refined by three finer scans of its bracketing interval."""
    return instability_bands(epsilon, [(low, high)], points, steps)[0]


def instability_bands(
    epsilon: float, ranges, points: int = 400, steps: int = 800
) -> list[tuple[float, float]]:
    """:func:`instability_band` for each (low, high) of ``ranges``, all scanned in the same
    Floquet integrations: the time stepping's cost is per step, not per point, and each
    point's arithmetic is the same as when its range is scanned alone."""
    ranges = [(float(low), float(high)) for low, high in ranges]
    grid = np.array([np.linspace(low, high, points) for low, high in ranges])  # (bands, points)
    unstable = np.abs(floquet_traces(grid, epsilon, steps)) > 2
    brackets = np.empty((len(ranges), 2, 2))  # band, (start edge, end edge), bracket
    for band, (low, high) in enumerate(ranges):
        idx = np.flatnonzero(unstable[band])
        if idx.size == 0:
            raise SolverError(
                f"no Mathieu instability in omega_y/Omega [{low:g}, {high:g}] for eps = {epsilon:g}"
            )
        first, last = idx[0], idx[-1]
        if first == 0 or last == points - 1:
            raise SolverError(
                f"Mathieu band for eps = {epsilon:g} is not inside [{low:g}, {high:g}]: widen it"
            )
        g = grid[band]
        brackets[band] = [[g[first - 1], g[first]], [g[last], g[last + 1]]]
    edges = brackets.reshape(-1, 2)  # every edge of every band
    fine = 101
    for _ in range(3):
        samples = np.linspace(edges[:, 0], edges[:, 1], fine).T  # (edges, fine)
        beyond = np.abs(floquet_traces(samples, epsilon, steps)) > 2
        for row in range(len(edges)):
            flips = np.flatnonzero(beyond[row] != beyond[row][0])
            if flips.size == 0:
                raise SolverError(f"Mathieu band edge lost while refining (eps = {epsilon:g})")
            edges[row] = samples[row, flips[0] - 1], samples[row, flips[0]]
    bands = edges.reshape(-1, 2, 2).mean(axis=-1)
    return [(float(start), float(end)) for start, end in bands]


def mathieu_band_perturbation(epsilon: float, order: int) -> tuple[float, float]:
    """Classical small-q boundaries of the first two Mathieu tongues for
    theta'' + w^2 (1 + eps cos t) theta = 0 (a = 4 w^2, q = eps a / 2): order 1 gives
    a = 1 +- q, order 2 gives a = 4 - q^2/12 and a = 4 + 5 q^2/12."""
    if order == 1:
        bounds = [1.0 / (1.0 + epsilon / 2), 1.0 / (1.0 - epsilon / 2)]
    elif order == 2:
        bounds = []
        for coefficient in (-1.0 / 12.0, 5.0 / 12.0):
            # a = 4 + c (eps a/2)^2, solved for a near 4
            a = optimize.brentq(lambda a, c=coefficient: a - 4 - c * (epsilon * a / 2) ** 2, 2, 8)
            bounds.append(a)
    else:
        raise ValueError("order must be 1 or 2")
    return tuple(math.sqrt(a) / 2 for a in sorted(bounds))


def rigid_body_is_stable(ixx, iyy, izz, tolerance: float = 1e-9):
    """True when every root of the full Eq D-2 (principal axes) is on the imaginary axis and
    no frequency is zero or repeated at zero (bounded undamped motion). For arrays of
    inertias, a boolean array of their broadcast shape."""
    eig = rigid_body_eigenvalues(ixx, iyy, izz)
    size = np.abs(eig)
    scale = np.maximum(1.0, np.max(size, axis=-1, keepdims=True))
    stable = np.all(np.abs(eig.real) <= tolerance * scale, axis=-1) & (np.min(size, axis=-1) > 1e-6)
    return bool(stable) if stable.ndim == 0 else stable


def roll_restoring_factor(harness_m: float, cable_m: float, anchor_distance_m: float) -> float:
    """Roll stiffness of the anchor cable over its pitch stiffness T l.

    In pitch the cable translates without turning (no fore-aft gravity gradient); in roll the
    anchor meets the lateral gradient -Omega^2 y_a, so the cable leans back by
    phi_a = -l phi / (3 z_a + l_a) (anchor equilibrium with T = 3 Omega^2 m_a z_a, reflector
    centre of mass fixed), and the moment T l (phi - phi_a) grows by 1 + l / (3 z_a + l_a),
    which is 1 + l/(4 l_a) when z_a = l + l_a and l << l_a (Sec. 5.3).
    """
    return 1.0 + harness_m / (3.0 * anchor_distance_m + cable_m)
