"""First-principles precession of the rigid three-cylinder spacecraft (seed 000, Section 3.2).

The spacecraft is three parallel cylinders (radius r, length 2s) at radius R from the spin axis,
120 degrees apart. Disturbances:

* solar radiation force of Eq 3.1 on every lit surface (lateral surface and, for closed
  cylinders, the lit end disc), with the shadow that each cylinder casts on the others;
* Earth gravity gradient on the axisymmetric inertia (I_xx = I_yy), including the
  out-of-plane excursion of the centre of mass that the solar force drives (the mechanism
  Section 3.2 names).

Method. The unshaded force on one cylinder is integrated in closed form; the shadow deficit is
integrated over the shaded surface exactly in the axial direction and by Gauss-Legendre
quadrature around the circumference. A shadow falls only while the sun's azimuth lies within
``asin((r_A + r_B)/d)`` of a line through two cylinders (a fraction of a degree of spin phase),
so the spin average is taken by quadrature over those windows, not by sampling the spin phase
(a fixed step of the spin period / 40 turns the body 9 degrees per step and would step over
every shadow). The averaged torque drives dH/dt in the inertial frame; H is integrated with a
fixed-step RK4 whose step is no coarser than Appendix B's, or adaptively. In the inertial frame
dH/dt = tau holds exactly; the spin average drops only the ripple within one revolution.

Conventions: SI units; body z is the spin axis; angles in radians.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, replace
from datetime import UTC, datetime
from functools import lru_cache

import numpy as np

from lss.errors import SolverError

# Low-precision solar coordinates of the Astronomical Almanac (section C, "Sun"; good to
# 0.01 degree for 1950-2050): an algorithm, its coefficients belong with the formula.
_J2000 = datetime(2000, 1, 1, 12, 0, 0, tzinfo=UTC)
_ALMANAC = {
    "mean_longitude_deg": (280.460, 0.9856474),
    "mean_anomaly_deg": (357.528, 0.9856003),
    "equation_of_centre_deg": (1.915, 0.020),
    "obliquity_deg": (23.439, -0.0000004),
    "distance_au": (1.00014, -0.01671, -0.00014),
}


def days_since_j2000(moment: datetime) -> float:
    if moment.tzinfo is None:
        moment = moment.replace(tzinfo=UTC)
    return (moment - _J2000).total_seconds() / 86400.0


def sun_direction_eci(days_j2000):
    """Unit vector from the Earth to the Sun (equatorial frame of date) and distance in AU."""
    n = np.asarray(days_j2000, dtype=float)
    lon0, lon1 = _ALMANAC["mean_longitude_deg"]
    anom0, anom1 = _ALMANAC["mean_anomaly_deg"]
    c1, c2 = _ALMANAC["equation_of_centre_deg"]
    eps0, eps1 = _ALMANAC["obliquity_deg"]
    r0, r1, r2 = _ALMANAC["distance_au"]
    g = np.radians(anom0 + anom1 * n)
    ecliptic_lon = np.radians(lon0 + lon1 * n) + np.radians(c1 * np.sin(g) + c2 * np.sin(2 * g))
    eps = np.radians(eps0 + eps1 * n)
    direction = np.stack(
        [
            np.cos(ecliptic_lon),
            np.cos(eps) * np.sin(ecliptic_lon),
            np.sin(eps) * np.sin(ecliptic_lon),
        ],
        axis=-1,
    )
    distance = r0 + r1 * np.cos(g) + r2 * np.cos(2 * g)
    return direction, distance


@dataclass(frozen=True)
class Optics:
    """Eq 3.1: momentum flux P and the surface's opacity, specular and diffuse coefficients."""

    pressure_pa: float
    opacity_1: float
    specular_1: float
    diffuse_1: float


@dataclass(frozen=True)
class ThreeCylinders:
    """Three equal parallel cylinders, axes along body z, centres in the plane z = 0."""

    cylinder_radius_m: float
    half_length_m: float  # s
    ring_radius_m: float  # R
    first_azimuth_rad: float
    closed_ends: bool  # True: the lit end disc is a surface; False: lateral surfaces only

    def centres(self) -> np.ndarray:
        angles = self.first_azimuth_rad + 2.0 * np.pi * np.arange(3) / 3.0
        return self.ring_radius_m * np.stack([np.cos(angles), np.sin(angles), 0 * angles], axis=1)


def pressure_per_area(sun, normal, optics: Optics):
    """Eq 3.1 per unit area (N/m^2) for unit sun vectors and unit outward normals (..., 3);
    zero where the surface faces away from the sun."""
    sun = np.asarray(sun, dtype=float)
    normal = np.asarray(normal, dtype=float)
    cos_beta = np.sum(sun * normal, axis=-1)
    lit = np.clip(cos_beta, 0.0, None)
    coeff_normal = 2.0 * (optics.specular_1 * lit + optics.diffuse_1 / 3.0)
    vector = (1.0 - optics.specular_1) * sun + coeff_normal[..., None] * normal
    return -optics.opacity_1 * optics.pressure_pa * vector * lit[..., None]


def _sun_vector(declination, azimuth):
    declination = np.asarray(declination, dtype=float)
    azimuth = np.asarray(azimuth, dtype=float)
    cd = np.cos(declination)
    return np.stack(
        np.broadcast_arrays(cd * np.cos(azimuth), cd * np.sin(azimuth), np.sin(declination)),
        axis=-1,
    )


def cylinder_force_unshaded(geometry: ThreeCylinders, optics: Optics, sun) -> np.ndarray:
    """Closed-form force on one unshaded cylinder for unit sun vectors ``sun`` (..., 3).

    Lateral surface, lit half |phi - azimuth| < 90 deg, cos(beta) = cos(dec) cos(phi - az):
    integral of cos(beta) = 2 cos(dec), of N cos(beta) = (pi/2) cos(dec) s_h, of N cos^2(beta)
    = (4/3) cos^2(dec) s_h, each per unit length times r.
    """
    sun = np.asarray(sun, dtype=float)
    r, s = geometry.cylinder_radius_m, geometry.half_length_m
    horizontal = np.hypot(sun[..., 0], sun[..., 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        s_h = np.where(
            horizontal[..., None] > 0, sun * [1.0, 1.0, 0.0] / horizontal[..., None], 0.0
        )
    kp = optics.opacity_1 * optics.pressure_pa
    lateral = (
        -kp
        * r
        * 2.0
        * s
        * (
            (1.0 - optics.specular_1) * 2.0 * horizontal[..., None] * sun
            + 2.0 * optics.specular_1 * (4.0 / 3.0) * horizontal[..., None] ** 2 * s_h
            + 2.0 * optics.diffuse_1 / 3.0 * (np.pi / 2.0) * horizontal[..., None] * s_h
        )
    )
    if not geometry.closed_ends:
        return lateral
    up = np.zeros_like(sun)
    up[..., 2] = np.where(sun[..., 2] >= 0.0, 1.0, -1.0)
    end = pressure_per_area(sun, up, optics) * np.pi * r**2
    return lateral + end


def cylinder_own_torque_unshaded(geometry: ThreeCylinders, optics: Optics, sun) -> np.ndarray:
    """Torque of the unshaded force on one cylinder about its own centre.

    Reflected components act along the surface normal and cancel by symmetry; the absorbed
    component acts at the centroid of the lit area. For a closed cylinder that centroid lies on
    the sun line through the centre (central symmetry) and the torque vanishes; without the end
    disc the lit lateral half is off-axis toward the sun and leaves
    ``-C_o P (1 - C_s) r^2 2s (pi/2) cos(dec) (s_h x S)``.
    """
    sun = np.asarray(sun, dtype=float)
    if geometry.closed_ends:
        return np.zeros_like(sun)
    r, s = geometry.cylinder_radius_m, geometry.half_length_m
    horizontal = np.hypot(sun[..., 0], sun[..., 1])
    s_h = sun * [1.0, 1.0, 0.0]  # = cos(dec) * unit horizontal
    kp = optics.opacity_1 * optics.pressure_pa * (1.0 - optics.specular_1)
    del horizontal
    return -kp * r**2 * 2.0 * s * (np.pi / 2.0) * np.cross(s_h, sun)


@dataclass(frozen=True)
class ShadowWindow:
    shading: int  # index of the cylinder that casts the shadow (A)
    shaded: int  # index of the cylinder in the shadow (B)
    centre_rad: float  # sun azimuth (body frame) at which B is centred behind A
    half_width_rad: float


def shadow_windows(geometry: ThreeCylinders) -> list[ShadowWindow]:
    """Sun azimuths (body frame) at which one cylinder's shadow can fall on another."""
    centres = geometry.centres()
    r = geometry.cylinder_radius_m
    windows = []
    for a in range(3):
        for b in range(3):
            if a == b:
                continue
            towards_a = centres[a] - centres[b]
            separation = float(np.hypot(towards_a[0], towards_a[1]))
            if 2.0 * r >= separation:
                raise SolverError(f"cylinders overlap: radius {r} m at separation {separation} m")
            windows.append(
                ShadowWindow(
                    a,
                    b,
                    float(np.arctan2(towards_a[1], towards_a[0])),
                    float(np.arcsin(2.0 * r / separation)),
                )
            )
    return windows


def shadow_deficit(
    geometry: ThreeCylinders,
    optics: Optics,
    declination,
    azimuth,
    shading: int,
    shaded: int,
    nodes: int,
):
    """Force and torque (about the body origin) that cylinder ``shading`` removes from cylinder
    ``shaded`` by its shadow, for sun directions (declination, body azimuth) (arrays, same shape).

    Around B's circumference (angle theta from the sun's horizontal direction) the ray toward
    the sun passes A's axis at the perpendicular offset u = d_perp + r sin(theta); it is blocked
    where |u| < r and the ray meets A below A's top (for a sun above the xy-plane), which shades
    B from its bottom end up to ``2s - a tan(dec)``, a the horizontal run to A's near wall.
    """
    dec = np.atleast_1d(np.asarray(declination, dtype=float))
    az = np.atleast_1d(np.asarray(azimuth, dtype=float))
    dec, az = np.broadcast_arrays(dec, az)
    centres = geometry.centres()
    r, s = geometry.cylinder_radius_m, geometry.half_length_m
    sun = _sun_vector(dec, az)
    s_h = np.stack([np.cos(az), np.sin(az), 0 * az], axis=-1)
    e_perp = np.stack([-np.sin(az), np.cos(az), 0 * az], axis=-1)
    delta = centres[shaded] - centres[shading]
    d_perp = e_perp @ delta
    d_par = s_h @ delta
    lo = np.clip((-r - d_perp) / r, -1.0, 1.0)
    hi = np.clip((r - d_perp) / r, -1.0, 1.0)
    theta_lo, theta_hi = np.arcsin(lo), np.arcsin(hi)
    x, w = np.polynomial.legendre.leggauss(nodes)
    half = 0.5 * (theta_hi - theta_lo)
    theta = 0.5 * (theta_hi + theta_lo)[..., None] + half[..., None] * x
    weight = half[..., None] * w
    u = d_perp[..., None] + r * np.sin(theta)
    chord = np.sqrt(np.clip(r**2 - u**2, 0.0, None))
    run = -d_par[..., None] - r * np.cos(theta) - chord
    tan_dec = np.abs(np.tan(dec))[..., None]
    length = np.clip(2.0 * s - run * tan_dec, 0.0, 2.0 * s)
    length = np.where((run > 0.0) & (np.abs(u) < r), length, 0.0)
    # shaded band [-s, -s + l] for a sun above the plane, [s - l, s] below
    z_mid = -np.sign(dec)[..., None] * (s - 0.5 * length)
    normal = (
        np.cos(theta)[..., None] * s_h[..., None, :]
        + np.sin(theta)[..., None] * e_perp[..., None, :]
    )
    density = pressure_per_area(sun[..., None, :], normal, optics)
    area_weight = (r * length * weight)[..., None]
    force = np.sum(density * area_weight, axis=-2)
    arm = centres[shaded] + r * normal
    arm = arm + np.stack([0 * z_mid, 0 * z_mid, z_mid], axis=-1)
    torque = np.sum(np.cross(arm, density) * area_weight, axis=-2)
    return force, torque


def body_force_torque(geometry: ThreeCylinders, optics: Optics, declination, azimuth, nodes: int):
    """Instantaneous solar force and torque on the body (body frame) for sun directions given by
    declination and body-frame azimuth (arrays of one shape), shadows included."""
    dec = np.atleast_1d(np.asarray(declination, dtype=float))
    az = np.atleast_1d(np.asarray(azimuth, dtype=float))
    dec, az = np.broadcast_arrays(dec, az)
    sun = _sun_vector(dec, az)
    centres = geometry.centres()
    one = cylinder_force_unshaded(geometry, optics, sun)
    own = cylinder_own_torque_unshaded(geometry, optics, sun)
    force = 3.0 * one
    torque = np.cross(centres.sum(axis=0), one) + 3.0 * own
    for window in shadow_windows(geometry):
        df, dt = shadow_deficit(geometry, optics, dec, az, window.shading, window.shaded, nodes)
        force = force - df
        torque = torque - dt
    return force, torque


def _to_sun_frame(vectors, azimuth):
    """Components along (sun horizontal direction, its perpendicular, spin axis)."""
    c, s = np.cos(azimuth), np.sin(azimuth)
    return np.stack(
        [
            c * vectors[..., 0] + s * vectors[..., 1],
            -s * vectors[..., 0] + c * vectors[..., 1],
            vectors[..., 2],
        ],
        axis=-1,
    )


def spin_averaged_load(
    geometry: ThreeCylinders, optics: Optics, declination: float, window_nodes: int, nodes: int
):
    """Force and torque averaged over one spin revolution, in the sun frame (components along
    the sun's horizontal direction, the horizontal perpendicular, the spin axis).

    Between shadow windows the body-frame load is the unshaded load, constant in the sun frame;
    inside each window the deficit is integrated by Gauss-Legendre quadrature over azimuth.
    """
    sun0 = _sun_vector(declination, 0.0)
    one = cylinder_force_unshaded(geometry, optics, sun0)
    own = cylinder_own_torque_unshaded(geometry, optics, sun0)
    force = 3.0 * one
    torque = np.cross(geometry.centres().sum(axis=0), one) + 3.0 * own
    # shadows fall on lateral surfaces only: the deficit does not depend on the end discs
    lateral = replace(geometry, closed_ends=True)
    deficit_force, deficit_torque = _spin_averaged_deficit(
        lateral, optics, float(declination), window_nodes, nodes
    )
    return force - deficit_force, torque - deficit_torque


@lru_cache(maxsize=256)
def _spin_averaged_deficit(geometry, optics, declination, window_nodes, nodes):
    x, w = np.polynomial.legendre.leggauss(window_nodes)
    force = np.zeros(3)
    torque = np.zeros(3)
    for window in shadow_windows(geometry):
        az = window.centre_rad + window.half_width_rad * x
        df, dt = shadow_deficit(
            geometry,
            optics,
            np.full_like(az, declination),
            az,
            window.shading,
            window.shaded,
            nodes,
        )
        scale = window.half_width_rad * w[:, None] / (2.0 * np.pi)
        force = force + np.sum(_to_sun_frame(df, az) * scale, axis=0)
        torque = torque + np.sum(_to_sun_frame(dt, az) * scale, axis=0)
    force.flags.writeable = False
    torque.flags.writeable = False
    return force, torque


def panel_force_torque(
    geometry: ThreeCylinders, optics: Optics, sun, n_phi: int, n_z: int, n_r: int
):
    """Brute-force reference: Eq 3.1 summed over surface panels with a ray test for shadows.

    Slow and approximate (midpoint panels); used to check the closed forms and the deficit
    quadrature. ``sun`` is one unit vector in the body frame.
    """
    sun = np.asarray(sun, dtype=float)
    centres = geometry.centres()
    r, s = geometry.cylinder_radius_m, geometry.half_length_m
    phi = (np.arange(n_phi) + 0.5) * 2.0 * np.pi / n_phi
    z = -s + (np.arange(n_z) + 0.5) * 2.0 * s / n_z
    pp, zz = np.meshgrid(phi, z, indexing="ij")
    lat_normal = np.stack([np.cos(pp), np.sin(pp), 0 * pp], axis=-1).reshape(-1, 3)
    lat_offset = r * lat_normal + np.stack([0 * zz, 0 * zz, zz], axis=-1).reshape(-1, 3)
    lat_area = np.full(len(lat_normal), r * (2.0 * np.pi / n_phi) * (2.0 * s / n_z))
    offsets, normals, areas = [lat_offset], [lat_normal], [lat_area]
    if geometry.closed_ends:
        edges = np.linspace(0.0, r, n_r + 1)
        rho = 0.5 * (edges[1:] + edges[:-1])
        ring = np.pi * (edges[1:] ** 2 - edges[:-1] ** 2) / n_phi
        rr, pp2 = np.meshgrid(rho, phi, indexing="ij")
        ar = np.repeat(ring, n_phi)
        for side in (1.0, -1.0):
            pos = np.stack([rr * np.cos(pp2), rr * np.sin(pp2), side * s + 0 * rr], axis=-1)
            offsets.append(pos.reshape(-1, 3))
            normals.append(np.tile([0.0, 0.0, side], (rr.size, 1)))
            areas.append(ar)
    offset = np.concatenate(offsets)
    normal = np.concatenate(normals)
    area = np.concatenate(areas)
    force = np.zeros(3)
    torque = np.zeros(3)
    for i, centre in enumerate(centres):
        points = centre + offset
        density = pressure_per_area(sun, normal, optics)
        lit = np.sum(normal * sun, axis=-1) > 0.0
        blocked = np.zeros(len(points), dtype=bool)
        for j, other in enumerate(centres):
            if j != i:
                blocked |= _ray_hits_cylinder(points, sun, other, r, s)
        keep = (lit & ~blocked)[:, None]
        f = density * area[:, None] * keep
        force += f.sum(axis=0)
        torque += np.cross(points, f).sum(axis=0)
    return force, torque


def _ray_hits_cylinder(points, direction, centre, radius, half_length):
    """Whether rays ``points + t direction`` (t > 0) meet the finite cylinder."""
    rel = points - centre
    dx, dy, dz = direction
    a = dx * dx + dy * dy
    if a == 0.0:
        return np.zeros(len(points), dtype=bool)
    b = 2.0 * (rel[:, 0] * dx + rel[:, 1] * dy)
    c = rel[:, 0] ** 2 + rel[:, 1] ** 2 - radius**2
    disc = b * b - 4 * a * c
    ok = disc > 0.0
    root = np.sqrt(np.where(ok, disc, 0.0))
    t1, t2 = (-b - root) / (2 * a), (-b + root) / (2 * a)
    if dz != 0.0:
        z1, z2 = (-half_length - rel[:, 2]) / dz, (half_length - rel[:, 2]) / dz
        zlo, zhi = np.minimum(z1, z2), np.maximum(z1, z2)
    else:
        inside = np.abs(rel[:, 2]) <= half_length
        zlo = np.where(inside, -np.inf, np.inf)
        zhi = np.where(inside, np.inf, -np.inf)
    lo = np.maximum(np.maximum(t1, zlo), 0.0)
    hi = np.minimum(t2, zhi)
    return ok & (hi > lo)


# --- attitude and orbit -----------------------------------------------------------------------


@dataclass(frozen=True)
class Orbit:
    """Circular equatorial orbit, right ascension lambda0 + n t at the epoch."""

    mu_m3_s2: float
    period_s: float
    initial_right_ascension_rad: float
    au_m: float

    @property
    def radius_m(self) -> float:
        return (self.mu_m3_s2 * (self.period_s / (2.0 * np.pi)) ** 2) ** (1.0 / 3.0)

    @property
    def mean_motion_rad_s(self) -> float:
        return 2.0 * np.pi / self.period_s


@dataclass(frozen=True)
class PrecessionCase:
    """One spin rate: body, inertia and the torque table over sun declination."""

    spin_rad_s: float
    inertia_xx_kg_m2: float
    inertia_zz_kg_m2: float
    total_mass_kg: float
    geometry: ThreeCylinders


@dataclass(frozen=True)
class LoadTable:
    """Spin-averaged solar force and torque (sun frame) of several cases, tabulated over one
    grid of declinations and interpolated linearly."""

    declination_rad: np.ndarray  # (k,)
    force_n: np.ndarray  # (cases, k, 3)
    torque_n_m: np.ndarray  # (cases, k, 3)

    def at(self, declination):
        """Loads of every case at its own declination (cases,) -> (cases, 3) twice."""
        grid = self.declination_rad
        dec = np.clip(np.asarray(declination, dtype=float), grid[0], grid[-1])
        upper = np.clip(np.searchsorted(grid, dec), 1, len(grid) - 1)
        frac = ((dec - grid[upper - 1]) / (grid[upper] - grid[upper - 1]))[:, None]
        rows = np.arange(len(dec))
        force = (1 - frac) * self.force_n[rows, upper - 1] + frac * self.force_n[rows, upper]
        torque = (1 - frac) * self.torque_n_m[rows, upper - 1] + frac * self.torque_n_m[rows, upper]
        return force, torque


def load_table(geometries, optics, declinations, window_nodes, nodes) -> LoadTable:
    """Tabulate ``spin_averaged_load`` for each geometry over ``declinations`` (>= 2 values)."""
    dec = np.sort(np.asarray(declinations, dtype=float))
    if len(dec) < 2 or np.any(np.diff(dec) <= 0):
        raise SolverError(f"load table needs >= 2 distinct declinations, got {dec}")
    force = np.empty((len(geometries), len(dec), 3))
    torque = np.empty_like(force)
    for i, geometry in enumerate(geometries):
        for j, d in enumerate(dec):
            force[i, j], torque[i, j] = spin_averaged_load(geometry, optics, d, window_nodes, nodes)
    return LoadTable(dec, force, torque)


def _sun_frame_to_inertial(components, sun, axis):
    """Vectors given by sun-frame components (..., 3) for the spin axis ``axis``."""
    along = np.sum(sun * axis, axis=-1, keepdims=True)
    horizontal = sun - along * axis
    horizontal = horizontal / np.linalg.norm(horizontal, axis=-1, keepdims=True)
    perp = np.cross(axis, horizontal)
    return (
        components[..., 0:1] * horizontal
        + components[..., 1:2] * perp
        + components[..., 2:3] * axis
    )


@dataclass(frozen=True)
class History:
    time_s: np.ndarray  # (n,)
    precession_deg: np.ndarray  # (n, cases) angle between H and the pole
    cm_offset_m: np.ndarray  # (n, cases) out-of-plane excursion of the centre of mass
    solar_torque_n_m: np.ndarray  # (n, cases) magnitude of the averaged solar torque
    gravity_torque_n_m: np.ndarray  # (n, cases) magnitude of the gravity-gradient torque


def precession_history(
    cases: list[PrecessionCase],
    table: LoadTable,
    orbit: Orbit,
    epoch_days_j2000: float,
    duration_s: float,
    samples: int,
    method: str,
    step_s: float,
    rtol: float,
    max_evaluations: int | None = None,
) -> History:
    """Integrate dH/dt = <tau_solar> + tau_gg and the out-of-plane centre-of-mass motion
    z'' = -n^2 z + F_z / M for every case at once.

    ``method="rk4"``: fixed-step RK4 with a step no longer than ``step_s`` (Appendix B's step is
    the spin period / 40); ``method="dop853"``: adaptive Dormand-Prince 8(5,3) with relative
    tolerance ``rtol``. The initial state is the thesis's: H along the pole (spin axis
    perpendicular to the equator), centre of mass in the equatorial plane, at rest out of plane.

    ``max_evaluations`` bounds the adaptive integrator's right-hand-side evaluations: a slow spin
    (little angular momentum against the same torques) asks ever shorter steps, and the run
    stops with :class:`SolverError` naming its inputs instead of going on for hours.
    """
    count = len(cases)
    spin = np.array([c.spin_rad_s for c in cases])
    izz = np.array([c.inertia_zz_kg_m2 for c in cases])
    ixx = np.array([c.inertia_xx_kg_m2 for c in cases])
    mass = np.array([c.total_mass_kg for c in cases])
    n = orbit.mean_motion_rad_s
    r0 = orbit.radius_m
    mu = orbit.mu_m3_s2

    def loads(t, state):
        h = state[:, 0:3]
        z = state[:, 3]
        direction, distance_au = sun_direction_eci(epoch_days_j2000 + t / 86400.0)
        angle = orbit.initial_right_ascension_rad + n * t
        position = np.stack(
            [np.full(count, r0 * np.cos(angle)), np.full(count, r0 * np.sin(angle)), z], -1
        )
        towards_sun = direction * distance_au * orbit.au_m - position
        sun = towards_sun / np.linalg.norm(towards_sun, axis=-1, keepdims=True)
        axis = h / np.linalg.norm(h, axis=-1, keepdims=True)
        dec = np.arcsin(np.clip(np.sum(sun * axis, axis=-1), -1.0, 1.0))
        force_c, torque_c = table.at(dec)
        solar_torque = _sun_frame_to_inertial(torque_c, sun, axis)
        solar_force = _sun_frame_to_inertial(force_c, sun, axis)
        distance = np.linalg.norm(position, axis=-1, keepdims=True)
        nadir = position / distance
        cos_t = np.sum(nadir * axis, axis=-1, keepdims=True)
        gg = 3.0 * mu / distance**3 * (izz - ixx)[:, None] * cos_t * np.cross(nadir, axis)
        return solar_torque, gg, solar_force

    def rates(t, state):
        solar_torque, gg, solar_force = loads(t, state)
        derivative = np.empty_like(state)
        derivative[:, 0:3] = solar_torque + gg
        derivative[:, 3] = state[:, 4]
        derivative[:, 4] = -(n**2) * state[:, 3] + solar_force[:, 2] / mass
        return derivative

    state0 = np.zeros((count, 5))
    state0[:, 2] = izz * spin
    times = np.linspace(0.0, duration_s, samples)
    if method == "rk4":
        states = _rk4(rates, state0, times, step_s)
    elif method == "dop853":
        from scipy.integrate import solve_ivp

        scale = np.zeros((count, 5))
        scale[:, 0:3] = (izz * spin)[:, None]
        scale[:, 3] = 1.0
        scale[:, 4] = n
        evaluations = [0]

        def bounded_rates(t, y):
            evaluations[0] += 1
            if max_evaluations is not None and evaluations[0] > max_evaluations:
                raise _EvaluationBudget(t)
            return rates(t, y.reshape(count, 5)).ravel()

        try:
            solution = solve_ivp(
                bounded_rates,
                (0.0, duration_s),
                state0.ravel(),
                method="DOP853",
                t_eval=times,
                rtol=rtol,
                atol=(rtol * 1e-3 * scale).ravel(),
            )
        except _EvaluationBudget as stop:
            rates_rev_hr = ", ".join(f"{w * 3600.0 / (2.0 * np.pi):.6g}" for w in spin)
            raise SolverError(
                f"precession integration (dop853, rtol {rtol:g}) stopped after "
                f"{max_evaluations} evaluations at t = {stop.t:.6g} s of {duration_s:.6g} s; "
                f"spin rates {rates_rev_hr} rev/hr, angular momenta "
                f"{', '.join(f'{h:.4g}' for h in izz * spin)} kg m^2/s"
            ) from None
        if not solution.success:
            raise SolverError(f"precession integration failed: {solution.message}")
        states = solution.y.T.reshape(samples, count, 5)
    else:
        raise SolverError(f"unknown integration method {method!r} (rk4 or dop853)")
    if not np.all(np.isfinite(states)):
        raise SolverError(f"precession integration diverged ({method}, step {step_s} s)")
    h = states[:, :, 0:3]
    tilt = np.arctan2(np.hypot(h[..., 0], h[..., 1]), h[..., 2])  # accurate for tiny angles
    solar, gravity = [], []
    for t, st in zip(times, states, strict=True):
        ts, tg, _ = loads(t, st)
        solar.append(np.linalg.norm(ts, axis=-1))
        gravity.append(np.linalg.norm(tg, axis=-1))
    return History(
        times,
        np.degrees(tilt),
        states[:, :, 3],
        np.array(solar),
        np.array(gravity),
    )


class _EvaluationBudget(Exception):
    def __init__(self, t: float):
        super().__init__(t)
        self.t = t


def _rk4(rates, state0, times, max_step):
    """Fixed-step RK4 from times[0] through every sample time, steps no longer than max_step."""
    out = [state0]
    state = state0
    for t0, t1 in itertools.pairwise(times):
        steps = max(1, int(np.ceil((t1 - t0) / max_step - 1e-12)))
        dt = (t1 - t0) / steps
        for k in range(steps):
            t = t0 + k * dt
            k1 = rates(t, state)
            k2 = rates(t + dt / 2, state + dt / 2 * k1)
            k3 = rates(t + dt / 2, state + dt / 2 * k2)
            k4 = rates(t + dt, state + dt * k3)
            state = state + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(state)
    return np.array(out)


def precession_from_constant_torque_deg(torque_n_m, angular_momentum, duration_s):
    """Analytic check: a torque of fixed inertial direction perpendicular to H tilts H by
    ``atan(tau t / H)``."""
    return np.degrees(np.arctan(np.asarray(torque_n_m) * duration_s / np.asarray(angular_momentum)))


def sampled_average_torque(
    geometry: ThreeCylinders,
    optics: Optics,
    declination: float,
    samples_per_revolution: int,
    start_phases,
    nodes: int,
):
    """Spin-averaged torque (sun frame) as a fixed-step integrator sees it: the instantaneous
    torque sampled at ``samples_per_revolution`` equally spaced spin phases, for each start
    phase. Shows how a step of the spin period / 40 (9 degrees of spin) aliases shadows that
    last a fraction of a degree. Returns (len(start_phases), 3)."""
    start = np.atleast_1d(np.asarray(start_phases, dtype=float))
    phases = (
        start[:, None] + 2.0 * np.pi * np.arange(samples_per_revolution) / samples_per_revolution
    )
    azimuth = -phases  # sun fixed at inertial azimuth 0, body turned by the spin phase
    _, torque = body_force_torque(
        geometry, optics, np.full(azimuth.size, declination), azimuth.ravel(), nodes
    )
    in_sun_frame = _to_sun_frame(torque, azimuth.ravel()).reshape(*azimuth.shape, 3)
    return in_sun_frame.mean(axis=1)


def _quaternion_rotate(q, v):
    """Rotate vector v by unit quaternion q = (w, x, y, z) (body -> inertial)."""
    w, x, y, z = q
    u = np.array([x, y, z])
    return v + 2.0 * np.cross(u, np.cross(u, v) + w * v)


def rigid_body_momentum_change(
    geometry: ThreeCylinders,
    optics: Optics,
    inertia_xx_kg_m2: float,
    inertia_zz_kg_m2: float,
    spin_rad_s: float,
    sun_inertial,
    revolutions: int,
    steps_per_window: int,
    steps_between_windows: int,
    nodes: int,
):
    """Time-domain check of the spin average: Euler's equations of the rigid body with the
    instantaneous radiation torque, sun fixed in inertial space. RK4 with a step schedule from
    the nominal spin phase: ``steps_per_window`` across each shadow window (widened by half),
    ``steps_between_windows`` across each gap, so that every shadow is resolved in time.

    Returns the inertial change of angular momentum over ``revolutions`` spin periods (N m s),
    to be compared with the spin-averaged torque times the elapsed time.
    """
    inertia = np.array([inertia_xx_kg_m2, inertia_xx_kg_m2, inertia_zz_kg_m2])
    sun = np.asarray(sun_inertial, dtype=float)

    def torque_body(q):
        w, x, y, z = q
        conj = np.array([w, -x, -y, -z])
        s_b = _quaternion_rotate(conj, sun)
        dec = np.arcsin(np.clip(s_b[2], -1.0, 1.0))
        az = np.arctan2(s_b[1], s_b[0])
        return body_force_torque(geometry, optics, dec, az, nodes)[1][0]

    def rates(state):
        q, omega = state[:4], state[4:]
        w, x, y, z = q
        ox, oy, oz = omega
        q_dot = 0.5 * np.array(
            [
                -x * ox - y * oy - z * oz,
                w * ox + y * oz - z * oy,
                w * oy + z * ox - x * oz,
                w * oz + x * oy - y * ox,
            ]
        )
        omega_dot = (torque_body(q) - np.cross(omega, inertia * omega)) / inertia
        return np.concatenate([q_dot, omega_dot])

    # body azimuth of the sun falls as the body turns: a window centred at body azimuth c is
    # crossed at spin phase (sun azimuth - c); sun azimuth here is that of the inertial sun
    sun_azimuth = np.arctan2(sun[1], sun[0])
    edges = []
    for window in shadow_windows(geometry):
        centre = (sun_azimuth - window.centre_rad) % (2.0 * np.pi)
        half = 1.5 * window.half_width_rad
        edges += [(centre - half) % (2.0 * np.pi), (centre + half) % (2.0 * np.pi)]
    edges = np.unique(np.concatenate([[0.0, 2.0 * np.pi], edges]))
    phase_steps = []
    for lo, hi in itertools.pairwise(edges):
        mid = 0.5 * (lo + hi)
        inside = any(
            abs(((sun_azimuth - w.centre_rad - mid) + np.pi) % (2.0 * np.pi) - np.pi)
            < 1.5 * w.half_width_rad
            for w in shadow_windows(geometry)
        )
        count = steps_per_window if inside else steps_between_windows
        phase_steps += [(hi - lo) / count] * count
    dts = np.tile(np.array(phase_steps) / spin_rad_s, revolutions)

    state = np.array([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, spin_rad_s])
    h0 = inertia * state[4:]
    for dt in dts:
        k1 = rates(state)
        k2 = rates(state + dt / 2 * k1)
        k3 = rates(state + dt / 2 * k2)
        k4 = rates(state + dt * k3)
        state = state + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        state[:4] /= np.linalg.norm(state[:4])
    h1 = _quaternion_rotate(state[:4], inertia * state[4:])
    return h1 - h0
