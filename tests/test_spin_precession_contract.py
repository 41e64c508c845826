"""Fast contract tests of lss.spin_precession with independently derived expected values:
Eq 3.1 on a flat plate by hand, the cylinder by direct quadrature over its surface, shadows at
the window centre (the whole lit half in shadow), the almanac sun at known dates, the
out-of-plane oscillator's closed form, and symmetry."""

from datetime import UTC, datetime, timedelta

import numpy as np
import pytest

from lss import spin_precession as pm
from lss.errors import SolverError

P = 4.4e-6
OPTICS = pm.Optics(P, 0.9, 0.3, 0.2)  # distinct values so that a swapped factor shows
R_CYL, HALF, RING = 1.72, 50.0, 57.735


def _geometry(closed, first=0.0):
    return pm.ThreeCylinders(R_CYL, HALF, RING, first, closed)


def _sun(dec, az):
    return np.array([np.cos(dec) * np.cos(az), np.cos(dec) * np.sin(az), np.sin(dec)])


def _plate(sun, normal, optics):
    """Eq 3.1 written out for one flat plate of unit area."""
    cos_b = float(np.dot(sun, normal))
    if cos_b <= 0.0:
        return np.zeros(3)
    co, cs, cd = optics.opacity_1, optics.specular_1, optics.diffuse_1
    return (
        -co
        * optics.pressure_pa
        * cos_b
        * ((1.0 - cs) * np.asarray(sun) + 2.0 * (cs * cos_b + cd / 3.0) * np.asarray(normal))
    )


def _lateral_quadrature(sun, optics, r, s, centre=(0.0, 0.0, 0.0), phi_range=(0.0, 2 * np.pi)):
    """Force and torque (about the origin) on a cylinder's lateral surface by midpoint
    quadrature around the circumference (the load does not depend on z)."""
    n = 7200
    lo, hi = phi_range
    phi = lo + (np.arange(n) + 0.5) * (hi - lo) / n
    force = np.zeros(3)
    torque = np.zeros(3)
    for p in phi:
        normal = np.array([np.cos(p), np.sin(p), 0.0])
        f = _plate(sun, normal, optics) * r * (hi - lo) / n * 2.0 * s
        force += f
        torque += np.cross(np.asarray(centre) + r * normal, f)  # the z arm integrates to zero
    return force, torque


# --- sun ----------------------------------------------------------------------------------------


def test_days_since_j2000_counts_days_and_reads_naive_times_as_utc():
    assert pm.days_since_j2000(datetime(2000, 1, 1, 12, tzinfo=UTC)) == 0.0
    assert pm.days_since_j2000(datetime(2000, 1, 2, 18, tzinfo=UTC)) == 1.25
    assert pm.days_since_j2000(datetime(1999, 12, 31, 12)) == -1.0


@pytest.mark.parametrize(
    ("moment", "longitude_deg"),
    [
        (datetime(2020, 3, 20, 3, 50, tzinfo=UTC), 0.0),  # March equinox
        (datetime(2020, 6, 20, 21, 44, tzinfo=UTC), 90.0),  # June solstice
        (datetime(2020, 9, 22, 13, 31, tzinfo=UTC), 180.0),  # September equinox
        (datetime(2020, 12, 21, 10, 2, tzinfo=UTC), 270.0),  # December solstice
    ],
)
def test_sun_direction_at_equinoxes_and_solstices(moment, longitude_deg):
    direction, _ = pm.sun_direction_eci(pm.days_since_j2000(moment))
    lam = np.radians(longitude_deg)
    eps = np.radians(23.4367)
    expected = np.array([np.cos(lam), np.cos(eps) * np.sin(lam), np.sin(eps) * np.sin(lam)])
    assert np.degrees(np.arccos(np.clip(direction @ expected, -1, 1))) < 0.02
    assert np.linalg.norm(direction) == pytest.approx(1.0, rel=1e-12)


def test_sun_distance_at_perihelion_and_aphelion_and_arrays():
    peri = pm.days_since_j2000(datetime(2020, 1, 5, 8, tzinfo=UTC))
    aph = pm.days_since_j2000(datetime(2020, 7, 4, 12, tzinfo=UTC))
    direction, distance = pm.sun_direction_eci(np.array([peri, aph]))
    assert direction.shape == (2, 3)
    assert distance[0] == pytest.approx(0.98324, abs=2e-4)
    assert distance[1] == pytest.approx(1.01669, abs=2e-4)
    # obliquity drifts by -0.47 arcsec a year: 100 years on, the solstice declination is lower
    later = datetime(2120, 6, 20, 12, tzinfo=UTC)
    best = max(
        pm.sun_direction_eci(pm.days_since_j2000(later + timedelta(hours=h)))[0][2]
        for h in range(-48, 49, 2)
    )
    assert np.degrees(np.arcsin(best)) == pytest.approx(23.439 - 0.0000004 * 36525 * 1.2, abs=3e-3)


# --- Eq 3.1 and the unshaded cylinder -----------------------------------------------------------


def test_pressure_on_a_flat_plate_by_hand():
    normal = np.array([0.0, 0.0, 1.0])
    # normal incidence: -C_o P (1 - C_s + 2 C_s + 2 C_d / 3) n
    head_on = pm.pressure_per_area(normal, normal, OPTICS)
    expected = -0.9 * P * (1 - 0.3 + 0.6 + 0.4 / 3) * normal
    np.testing.assert_allclose(head_on, expected, rtol=1e-14)
    # 60 degrees incidence in the xz-plane
    sun = np.array([np.sin(np.pi / 3), 0.0, 0.5])
    got = pm.pressure_per_area(sun, normal, OPTICS)
    expected = -0.9 * P * 0.5 * (0.7 * sun + 2 * (0.3 * 0.5 + 0.2 / 3) * normal)
    np.testing.assert_allclose(got, expected, rtol=1e-14)
    # facing away: nothing
    assert np.all(pm.pressure_per_area(-sun, normal, OPTICS) == 0.0)
    # broadcasting over (..., 3)
    both = pm.pressure_per_area(np.array([normal, sun]), normal, OPTICS)
    assert both.shape == (2, 3)


@pytest.mark.parametrize("dec_deg", [23.44, -40.0, 0.0, 75.0])
@pytest.mark.parametrize("closed", [True, False])
def test_unshaded_cylinder_force_and_own_torque_equal_surface_quadrature(dec_deg, closed):
    geometry = _geometry(closed)
    sun = _sun(np.radians(dec_deg), 0.7)
    force, torque = _lateral_quadrature(sun, OPTICS, R_CYL, HALF)
    if closed:
        up = np.array([0.0, 0.0, 1.0 if dec_deg >= 0 else -1.0])
        end = _plate(sun, up, OPTICS) * np.pi * R_CYL**2
        force = force + end
        torque = torque + np.cross(HALF * up, end)
    got = pm.cylinder_force_unshaded(geometry, OPTICS, sun)
    np.testing.assert_allclose(got, force, rtol=1e-6, atol=1e-9 * np.abs(force).max())
    own = pm.cylinder_own_torque_unshaded(geometry, OPTICS, sun)
    scale = np.abs(force).max() * R_CYL
    np.testing.assert_allclose(own, torque, rtol=1e-5, atol=1e-7 * scale)


def test_sun_along_the_axis_loads_only_the_end_disc():
    for closed in (True, False):
        geometry = _geometry(closed)
        for sign in (1.0, -1.0):
            sun = np.array([0.0, 0.0, sign])
            got = pm.cylinder_force_unshaded(geometry, OPTICS, sun)
            expected = _plate(sun, sun, OPTICS) * np.pi * R_CYL**2 if closed else np.zeros(3)
            np.testing.assert_allclose(got, expected, rtol=1e-12, atol=0.0)
            assert np.all(np.isfinite(got))


def test_unshaded_force_broadcasts_over_sun_vectors():
    geometry = _geometry(True)
    suns = np.array([_sun(0.3, 0.1), _sun(-0.5, 2.0)])
    got = pm.cylinder_force_unshaded(geometry, OPTICS, suns)
    for k in range(2):
        np.testing.assert_allclose(
            got[k], pm.cylinder_force_unshaded(geometry, OPTICS, suns[k]), rtol=1e-14
        )


# --- geometry and shadow windows ----------------------------------------------------------------


def test_centres_and_shadow_windows_of_an_equilateral_ring():
    geometry = _geometry(True, first=0.0)
    centres = geometry.centres()
    np.testing.assert_allclose(
        centres,
        RING * np.array([[1, 0, 0], [-0.5, np.sqrt(3) / 2, 0], [-0.5, -np.sqrt(3) / 2, 0]]),
        atol=1e-12,
    )
    windows = pm.shadow_windows(geometry)
    assert len(windows) == 6
    assert {(w.shading, w.shaded) for w in windows} == {
        (a, b) for a in range(3) for b in range(3) if a != b
    }
    separation = RING * np.sqrt(3)
    for w in windows:
        towards = centres[w.shading] - centres[w.shaded]
        assert w.centre_rad == pytest.approx(np.arctan2(towards[1], towards[0]), abs=1e-12)
        assert w.half_width_rad == pytest.approx(np.arcsin(2 * R_CYL / separation), rel=1e-12)
    # 1 -> 0 lies at -30 deg: the windows sit at 30 deg + multiples of 60 deg
    w10 = next(w for w in windows if (w.shading, w.shaded) == (0, 1))
    assert np.degrees(w10.centre_rad) == pytest.approx(-30.0, abs=1e-9)


def test_touching_cylinders_are_refused():
    separation = RING * np.sqrt(3)
    with pytest.raises(SolverError, match="overlap"):
        pm.shadow_windows(pm.ThreeCylinders(separation / 2, HALF, RING, 0.0, True))
    pm.shadow_windows(pm.ThreeCylinders(separation / 2 * 0.999, HALF, RING, 0.0, True))


def _window(geometry, shading, shaded):
    return next(
        w for w in pm.shadow_windows(geometry) if (w.shading, w.shaded) == (shading, shaded)
    )


def test_sun_in_the_plane_behind_a_cylinder_shades_the_whole_lit_half():
    """Declination 0, sun along the line B -> A: A hides B's whole lit half over the full
    length, so the deficit is the open cylinder's unshaded lateral load, placed at B."""
    geometry = _geometry(True)
    w = _window(geometry, 0, 1)
    sun = _sun(0.0, w.centre_rad)
    lateral, _ = _lateral_quadrature(sun, OPTICS, R_CYL, HALF)
    centre_b = geometry.centres()[1]
    own = pm.cylinder_own_torque_unshaded(_geometry(False), OPTICS, sun)
    force, torque = pm.shadow_deficit(geometry, OPTICS, 0.0, w.centre_rad, 0, 1, 48)
    np.testing.assert_allclose(force[0], lateral, rtol=1e-6, atol=1e-9 * np.abs(lateral).max())
    expected_torque = np.cross(centre_b, lateral) + own
    np.testing.assert_allclose(
        torque[0], expected_torque, rtol=1e-6, atol=1e-9 * np.abs(expected_torque).max()
    )
    # the body loses exactly that: 3 unshaded cylinders minus one lit lateral half
    body_force, body_torque = pm.body_force_torque(geometry, OPTICS, 0.0, w.centre_rad, 48)
    one = pm.cylinder_force_unshaded(geometry, OPTICS, sun)
    np.testing.assert_allclose(body_force[0], 3 * one - lateral, rtol=1e-6)
    np.testing.assert_allclose(
        body_torque[0], -expected_torque, rtol=1e-6, atol=1e-9 * np.abs(expected_torque).max()
    )


def test_shadow_of_a_sun_below_the_plane_is_the_mirror_image():
    geometry = _geometry(True)
    w = _window(geometry, 2, 0)
    az = w.centre_rad + 0.4 * w.half_width_rad
    dec = np.radians(0.02)  # low sun: the shadow covers part of the length
    up_f, up_t = pm.shadow_deficit(geometry, OPTICS, dec, az, 2, 0, 64)
    dn_f, dn_t = pm.shadow_deficit(geometry, OPTICS, -dec, az, 2, 0, 64)
    assert np.abs(up_f).max() > 0
    np.testing.assert_allclose(dn_f[0], up_f[0] * [1, 1, -1], rtol=1e-10, atol=0.0)
    np.testing.assert_allclose(
        dn_t[0], up_t[0] * [-1, -1, 1], rtol=1e-10, atol=1e-12 * np.abs(up_t).max()
    )


def test_partial_shadow_length_at_the_window_centre():
    """d_perp = 0, theta = 0: the ray leaves B's sunward point and meets A's near wall after a
    horizontal run d - 2r, so B is shaded over 2s - (d - 2r) tan(dec) of its length."""
    geometry = _geometry(False)
    w = _window(geometry, 1, 2)
    d = RING * np.sqrt(3)
    dec = np.arctan(0.5 * 2 * HALF / (d - 2 * R_CYL))  # half the length shaded at theta = 0
    sun = _sun(dec, w.centre_rad)
    force, torque = pm.shadow_deficit(geometry, OPTICS, dec, w.centre_rad, 1, 2, 64)
    # independent: midpoint sum over B's lit half, each strip shaded from -s up to its length
    n = 4000
    theta = -np.pi / 2 + (np.arange(n) + 0.5) * np.pi / n
    s_h = np.array([np.cos(w.centre_rad), np.sin(w.centre_rad), 0.0])
    e_perp = np.array([-np.sin(w.centre_rad), np.cos(w.centre_rad), 0.0])
    f_exp = np.zeros(3)
    t_exp = np.zeros(3)
    centre_b = geometry.centres()[2]
    for th in theta:
        u = R_CYL * np.sin(th)
        run = d - R_CYL * np.cos(th) - np.sqrt(R_CYL**2 - u**2)
        length = min(max(2 * HALF - run * np.tan(dec), 0.0), 2 * HALF)
        normal = np.cos(th) * s_h + np.sin(th) * e_perp
        f = _plate(sun, normal, OPTICS) * R_CYL * np.pi / n * length
        f_exp += f
        arm = centre_b + R_CYL * normal + np.array([0, 0, -HALF + length / 2])
        t_exp += np.cross(arm, f)
    np.testing.assert_allclose(force[0], f_exp, rtol=1e-5, atol=1e-8 * np.abs(f_exp).max())
    np.testing.assert_allclose(torque[0], t_exp, rtol=1e-5, atol=1e-8 * np.abs(t_exp).max())


def test_no_deficit_outside_its_window_or_from_the_far_side():
    geometry = _geometry(True)
    w = _window(geometry, 0, 2)
    for az in (w.centre_rad + 1.001 * w.half_width_rad, w.centre_rad - 1.001 * w.half_width_rad):
        force, torque = pm.shadow_deficit(geometry, OPTICS, 0.1, az, 0, 2, 32)
        assert np.all(force == 0.0) and np.all(torque == 0.0)
    # sun on the opposite side: A is behind B, casts nothing on it
    force, _ = pm.shadow_deficit(geometry, OPTICS, 0.1, w.centre_rad + np.pi, 0, 2, 32)
    assert np.all(force == 0.0)
    inside, _ = pm.shadow_deficit(geometry, OPTICS, 0.1, w.centre_rad, 0, 2, 32)
    assert np.abs(inside).max() > 0


def test_body_load_outside_shadows_is_three_unshaded_cylinders():
    for closed in (True, False):
        geometry = _geometry(closed, first=0.4)
        dec, az = np.radians(23.44), 0.4  # windows at 0.4 + 30 deg + k 60 deg
        sun = _sun(dec, az)
        force, torque = pm.body_force_torque(geometry, OPTICS, dec, az, 16)
        _, lateral_t = _lateral_quadrature(sun, OPTICS, R_CYL, HALF)
        own = pm.cylinder_own_torque_unshaded(geometry, OPTICS, sun)
        np.testing.assert_allclose(
            force[0], 3 * pm.cylinder_force_unshaded(geometry, OPTICS, sun), rtol=1e-13
        )
        # centres sum to zero: only the cylinders' own torques remain
        expected = np.zeros(3) if closed else 3 * lateral_t
        np.testing.assert_allclose(torque[0], expected, atol=1e-6 * np.abs(lateral_t).max())
        np.testing.assert_allclose(torque[0], 3 * own, atol=1e-12 * np.abs(lateral_t).max())


# --- spin average and the load table ------------------------------------------------------------


def _sun_frame(v, az):
    c, s = np.cos(az), np.sin(az)
    return np.array([c * v[0] + s * v[1], -s * v[0] + c * v[1], v[2]])


def test_spin_average_equals_a_midpoint_sum_over_the_windows():
    geometry = _geometry(False)
    dec = np.radians(0.05)
    force, torque = pm.spin_averaged_load(geometry, OPTICS, dec, 48, 48)
    sun0 = _sun(dec, 0.0)
    f_exp = 3 * pm.cylinder_force_unshaded(geometry, OPTICS, sun0)
    t_exp = 3 * pm.cylinder_own_torque_unshaded(geometry, OPTICS, sun0)
    lateral = pm.ThreeCylinders(R_CYL, HALF, RING, 0.0, True)
    n = 400
    for w in pm.shadow_windows(lateral):
        az = w.centre_rad + w.half_width_rad * (-1 + (np.arange(n) + 0.5) * 2 / n)
        df, dt = pm.shadow_deficit(lateral, OPTICS, np.full(n, dec), az, w.shading, w.shaded, 48)
        step = 2 * w.half_width_rad / n / (2 * np.pi)
        for k in range(n):
            f_exp = f_exp - _sun_frame(df[k], az[k]) * step
            t_exp = t_exp - _sun_frame(dt[k], az[k]) * step
    np.testing.assert_allclose(force, f_exp, rtol=1e-4, atol=1e-6 * np.abs(f_exp).max())
    np.testing.assert_allclose(torque, t_exp, rtol=1e-4, atol=1e-6 * np.abs(t_exp).max())
    # the shadows matter at this low sun: the mean differs from the unshaded load
    unshaded = 3 * pm.cylinder_force_unshaded(geometry, OPTICS, sun0)
    assert np.abs(force - unshaded).max() > 1e-3 * np.abs(unshaded).max()


def test_load_table_interpolates_and_clips():
    geometries = [_geometry(True), pm.ThreeCylinders(1.0, HALF, RING, 0.0, True)]
    decs = np.radians([10.0, 0.0, 5.0])  # unsorted on purpose
    table = pm.load_table(geometries, OPTICS, decs, 16, 16)
    np.testing.assert_allclose(table.declination_rad, np.radians([0.0, 5.0, 10.0]))
    assert table.force_n.shape == (2, 3, 3) and table.torque_n_m.shape == (2, 3, 3)
    for i, g in enumerate(geometries):
        for j, d in enumerate(np.radians([0.0, 5.0, 10.0])):
            f, t = pm.spin_averaged_load(g, OPTICS, d, 16, 16)
            np.testing.assert_allclose(table.force_n[i, j], f, rtol=1e-14)
            np.testing.assert_allclose(table.torque_n_m[i, j], t, rtol=1e-14)
    at = np.radians([2.0, 7.5])
    force, torque = table.at(at)
    np.testing.assert_allclose(force[0], 0.6 * table.force_n[0, 0] + 0.4 * table.force_n[0, 1])
    np.testing.assert_allclose(force[1], 0.5 * table.force_n[1, 1] + 0.5 * table.force_n[1, 2])
    np.testing.assert_allclose(
        torque[1], 0.5 * table.torque_n_m[1, 1] + 0.5 * table.torque_n_m[1, 2]
    )
    low, _ = table.at(np.radians([-5.0, 20.0]))
    np.testing.assert_allclose(low[0], table.force_n[0, 0])
    np.testing.assert_allclose(low[1], table.force_n[1, 2])
    with pytest.raises(SolverError, match="2 distinct"):
        pm.load_table(geometries, OPTICS, [0.1], 16, 16)
    with pytest.raises(SolverError, match="2 distinct"):
        pm.load_table(geometries, OPTICS, [0.1, 0.1], 16, 16)


def test_load_table_at_uses_the_bracketing_rows():
    grid = np.array([0.0, 1.0, 3.0])
    values = np.array([[[0.0, 0, 0], [1.0, 0, 0], [5.0, 0, 0]]])  # piecewise linear f
    table = pm.LoadTable(grid, values, 2 * values)
    for x, fx in [(0.0, 0.0), (0.5, 0.5), (1.0, 1.0), (2.0, 3.0), (3.0, 5.0), (4.0, 5.0)]:
        force, torque = table.at(np.array([x]))
        assert force[0, 0] == pytest.approx(fx, abs=1e-14)
        assert torque[0, 0] == pytest.approx(2 * fx, abs=1e-14)


# --- orbit, precession history ------------------------------------------------------------------

MU = 3.986004418e14
AU = 1.495978707e11


def test_orbit_radius_and_mean_motion():
    orbit = pm.Orbit(MU, 86164.0905, 0.0, AU)
    assert orbit.radius_m == pytest.approx(42164.17e3, rel=1e-6)
    assert orbit.mean_motion_rad_s == pytest.approx(7.2921159e-5, rel=1e-7)


def test_constant_torque_precession_closed_form():
    assert pm.precession_from_constant_torque_deg(2.0, 10.0, 5.0) == pytest.approx(45.0)
    assert pm.precession_from_constant_torque_deg(1e-3, 1e4, 1.0) == pytest.approx(
        np.degrees(1e-7), rel=1e-9
    )


def _case(izz=8.15e9, ixx=8.15e9):
    return pm.PrecessionCase(0.02, ixx, izz, 2.0e4, _geometry(True))


def _table(force, torque):
    f = np.tile(np.asarray(force, dtype=float), (1, 2, 1))
    t = np.tile(np.asarray(torque, dtype=float), (1, 2, 1))
    return pm.LoadTable(np.radians([-30.0, 30.0]), f, t)


@pytest.mark.parametrize(("method", "step"), [("rk4", 600.0), ("dop853", 1.0)])
def test_out_of_plane_force_drives_the_harmonic_oscillator(method, step):
    """z'' = -n^2 z + F/M from rest: z = F/(M n^2) (1 - cos n t); a torque along the sun-frame
    perpendicular tilts H by tau t / H."""
    period = 86164.0905
    orbit = pm.Orbit(MU, period, 0.3, AU)
    case = _case()
    force = 1e-3
    tau = 1e-2
    table = _table([0.0, 0.0, force], [0.0, tau, 0.0])
    duration = period / 2
    epoch = pm.days_since_j2000(datetime(2020, 3, 20, 4, tzinfo=UTC))
    h = pm.precession_history([case], table, orbit, epoch, duration, 7, method, step, 1e-11)
    n = 2 * np.pi / period
    np.testing.assert_allclose(h.time_s, np.linspace(0, duration, 7))
    expected_z = force / (case.total_mass_kg * n**2) * (1 - np.cos(n * h.time_s))
    np.testing.assert_allclose(h.cm_offset_m[:, 0], expected_z, rtol=1e-5, atol=1e-9)
    momentum = case.inertia_zz_kg_m2 * case.spin_rad_s
    expected_tilt = np.degrees(np.arctan(tau * h.time_s / momentum))
    np.testing.assert_allclose(h.precession_deg[:, 0], expected_tilt, rtol=5e-3, atol=1e-12)
    np.testing.assert_allclose(h.solar_torque_n_m[:, 0], tau, rtol=1e-9)
    assert np.all(h.gravity_torque_n_m == 0.0)  # I_xx = I_zz


def test_gravity_gradient_torque_magnitude():
    """Tilt H by a known torque, then read the gravity-gradient magnitude
    3 mu / r^3 (I_zz - I_xx) |cos t sin t| at the last sample."""
    period = 86164.0905
    orbit = pm.Orbit(MU, period, 0.0, AU)
    case = _case(izz=8.15e9, ixx=6.1e9)
    tau = 1.0
    duration = 3600.0
    table = _table([0.0, 0.0, 0.0], [0.0, tau, 0.0])
    epoch = pm.days_since_j2000(datetime(2020, 3, 20, 4, tzinfo=UTC))  # sun along +x
    h = pm.precession_history([case], table, orbit, epoch, duration, 3, "rk4", 60.0, 0.0)
    tilt = np.radians(h.precession_deg[-1, 0])
    # torque along z x sun = +y: H tips toward +y; the satellite is at angle n t
    axis = np.array([0.0, np.sin(tilt), np.cos(tilt)])
    angle = 2 * np.pi / period * duration
    nadir = np.array([np.cos(angle), np.sin(angle), 0.0])
    cos_t = nadir @ axis
    radius = (MU * (period / 2 / np.pi) ** 2) ** (1 / 3)
    expected = (
        3 * MU / radius**3 * (8.15e9 - 6.1e9) * abs(cos_t) * np.linalg.norm(np.cross(nadir, axis))
    )
    assert h.gravity_torque_n_m[0, 0] == pytest.approx(0.0, abs=1e-20)
    assert h.gravity_torque_n_m[-1, 0] == pytest.approx(expected, rel=2e-2)
    assert h.precession_deg[-1, 0] == pytest.approx(
        np.degrees(tau * duration / (8.15e9 * 0.02)), rel=2e-2
    )


def test_rk4_takes_enough_steps_for_a_fourth_order_result():
    """One sample interval, a step of a quarter of it: RK4 on z'' = -n^2 z + a."""
    period = 1000.0
    orbit = pm.Orbit(MU, period, 0.0, AU)
    case = _case()
    table = _table([0.0, 0.0, 2.0e4], [0.0, 0.0, 0.0])  # a = 1 m/s^2
    duration = 250.0
    epoch = 0.0
    coarse = pm.precession_history([case], table, orbit, epoch, duration, 2, "rk4", 1e9, 0.0)
    fine = pm.precession_history([case], table, orbit, epoch, duration, 2, "rk4", 25.0, 0.0)
    n = 2 * np.pi / period
    exact = 1.0 / n**2 * (1 - np.cos(n * duration))
    err_fine = abs(fine.cm_offset_m[-1, 0] - exact)
    err_coarse = abs(coarse.cm_offset_m[-1, 0] - exact)
    assert err_fine < 1e-5 * exact
    assert err_coarse > 1e3 * err_fine  # a single step of pi/2: visibly coarser
    # one RK4 step of h = n t on the oscillator: z = a/n^2 (1 - T4(h)), T4 = 1 - h^2/2 + h^4/24
    hn = n * duration
    assert coarse.cm_offset_m[-1, 0] == pytest.approx(
        1.0 / n**2 * (hn**2 / 2 - hn**4 / 24), rel=1e-9
    )


def test_diverging_or_unknown_integration_raises():
    case = _case()
    table = _table([0.0, 0.0, np.inf], [0.0, 0.0, 0.0])
    orbit = pm.Orbit(MU, 86164.0, 0.0, AU)
    with pytest.raises(SolverError, match="diverged"):
        pm.precession_history([case], table, orbit, 0.0, 100.0, 2, "rk4", 50.0, 0.0)
    with pytest.raises(SolverError, match="unknown integration method"):
        pm.precession_history([case], table, orbit, 0.0, 100.0, 2, "rk45", 50.0, 0.0)


# --- sampled average and the rigid body ---------------------------------------------------------


def test_sampled_average_between_and_at_the_window_centres():
    geometry = _geometry(False)
    dec = 0.3
    own = 3 * pm.cylinder_own_torque_unshaded(geometry, OPTICS, _sun(dec, 0.0))
    assert np.abs(own).max() > 0
    # samples at body azimuth 0, -60, ... deg miss every window (at 30 deg + k 60 deg)
    between = pm.sampled_average_torque(geometry, OPTICS, dec, 6, [0.0, np.radians(60.0)], 32)
    assert between.shape == (2, 3)
    np.testing.assert_allclose(between, [own, own], rtol=1e-12, atol=1e-15)
    # one sample per revolution at spin phase -c puts the sun at body azimuth c, a window
    # centre; at declination 0 that sample lacks one whole lit half of cylinder B
    centres = geometry.centres()
    for w in pm.shadow_windows(geometry)[:3]:
        got = pm.sampled_average_torque(geometry, OPTICS, 0.0, 1, [-w.centre_rad], 48)
        lat_b, _ = _lateral_quadrature(_sun(0.0, w.centre_rad), OPTICS, R_CYL, HALF)
        expected = -_sun_frame(np.cross(centres[w.shaded], lat_b), w.centre_rad)
        assert np.abs(expected).max() > 0
        np.testing.assert_allclose(got[0], expected, rtol=1e-5, atol=1e-8 * np.abs(expected).max())


def test_quaternion_rotation_of_known_vectors():
    half = np.pi / 4  # 90 deg about z
    q = np.array([np.cos(half), 0.0, 0.0, np.sin(half)])
    np.testing.assert_allclose(
        pm._quaternion_rotate(q, np.array([1.0, 0, 0])), [0, 1, 0], atol=1e-15
    )
    q = np.array([np.cos(np.pi / 6), np.sin(np.pi / 6), 0.0, 0.0])  # 60 deg about x
    np.testing.assert_allclose(
        pm._quaternion_rotate(q, np.array([0.0, 1.0, 2.0])),
        [0.0, 0.5 - 2 * np.sqrt(3) / 2, np.sqrt(3) / 2 + 1.0],
        atol=1e-14,
    )


def test_rigid_body_momentum_change_equals_the_spin_averaged_torque_times_time():
    """Sun above the plane at inertial azimuth 0: the sun frame is the inertial (x, y, z)."""
    geometry = _geometry(False)
    dec = np.radians(20.0)
    sun = _sun(dec, 0.0)
    spin = 0.05
    inertia_xx, inertia_zz = 6.0e6, 8.0e6
    dh = pm.rigid_body_momentum_change(
        geometry, OPTICS, inertia_xx, inertia_zz, spin, sun, 1, 4, 6, 16
    )
    _, torque = pm.spin_averaged_load(geometry, OPTICS, dec, 32, 16)
    expected = torque * 2 * np.pi / spin
    # 4 RK4 steps per (widened) window resolve the shadows to a few parts in 1e3
    np.testing.assert_allclose(dh, expected, rtol=5e-3, atol=5e-3 * np.abs(expected).max())
    assert np.abs(expected).max() > 0


# --- a second integration of the precession model, written from its docstring ----------------


def _reference_history(cases, grid, force_rows, torque_rows, orbit, epoch, duration, samples):
    """dH/dt = <tau_solar> + tau_gg, z'' = -n^2 z + F_z / M for each case, loads interpolated
    with np.interp and mapped from the sun frame (sun horizontal, axis x horizontal, axis)."""
    from scipy.integrate import solve_ivp

    n = 2 * np.pi / orbit.period_s
    r0 = (orbit.mu_m3_s2 / n**2) ** (1 / 3)

    def loads(t, k, state):
        h, z = state[0:3], state[3]
        direction, distance_au = pm.sun_direction_eci(epoch + t / 86400.0)
        angle = orbit.initial_right_ascension_rad + n * t
        position = np.array([r0 * np.cos(angle), r0 * np.sin(angle), z])
        sun = direction * distance_au * orbit.au_m - position
        sun = sun / np.linalg.norm(sun)
        axis = h / np.linalg.norm(h)
        dec = np.arcsin(sun @ axis)
        tau = np.array([np.interp(dec, grid, torque_rows[k][:, i]) for i in range(3)])
        force = np.array([np.interp(dec, grid, force_rows[k][:, i]) for i in range(3)])
        horizontal = sun - (sun @ axis) * axis
        horizontal = horizontal / np.linalg.norm(horizontal)
        perp = np.cross(axis, horizontal)
        to_inertial = np.array([horizontal, perp, axis]).T
        distance = np.linalg.norm(position)
        nadir = position / distance
        c = cases[k]
        gg = (
            3
            * orbit.mu_m3_s2
            / distance**3
            * (c.inertia_zz_kg_m2 - c.inertia_xx_kg_m2)
            * (nadir @ axis)
            * np.cross(nadir, axis)
        )
        return to_inertial @ tau, gg, to_inertial @ force

    out = []
    times = np.linspace(0.0, duration, samples)
    for k, c in enumerate(cases):

        def rhs(t, y, k=k, c=c):
            tau, gg, force = loads(t, k, y)
            return np.concatenate([tau + gg, [y[4], -(n**2) * y[3] + force[2] / c.total_mass_kg]])

        y0 = np.array([0.0, 0.0, c.inertia_zz_kg_m2 * c.spin_rad_s, 0.0, 0.0])
        sol = solve_ivp(rhs, (0, duration), y0, method="LSODA", t_eval=times, rtol=1e-11, atol=1e-9)
        tilt = np.degrees(np.arccos(sol.y[2] / np.linalg.norm(sol.y[0:3], axis=0)))
        solar = [np.linalg.norm(loads(t, k, y)[0]) for t, y in zip(times, sol.y.T, strict=True)]
        grav = [np.linalg.norm(loads(t, k, y)[1]) for t, y in zip(times, sol.y.T, strict=True)]
        out.append((tilt, sol.y[3], np.array(solar), np.array(grav)))
    return times, out


@pytest.mark.parametrize(("method", "step"), [("dop853", 1.0), ("rk4", 5.0)])
def test_two_cases_at_once_agree_with_a_separate_integration_of_each(method, step):
    """A nearby sun (parallax), declination-dependent loads, gravity gradient of both signs of
    I_zz - I_xx and an out-of-plane force: every term of the model matters."""
    period = 6000.0
    orbit = pm.Orbit(MU, period, 0.4, 30 * (MU * (period / 2 / np.pi) ** 2) ** (1 / 3))
    cases = [
        pm.PrecessionCase(0.02, 6.0e6, 8.0e6, 2.0e4, _geometry(True)),
        pm.PrecessionCase(0.03, 7.0e6, 5.0e6, 1.0e4, _geometry(True)),
    ]
    grid = np.array([-1.6, 0.0, 1.6])
    torque_rows = [
        np.array([[0.1, 1.5, 0.2], [0.3, 1.0, 0.0], [0.9, 0.2, -0.2]]),
        np.array([[-0.4, 0.5, 0.1], [-0.2, 0.8, 0.05], [0.6, 1.6, 0.0]]),
    ]
    force_rows = [
        np.array([[0.1, 0.2, 2.0], [0.0, 0.1, 1.0], [0.3, 0.0, 0.2]]),
        np.array([[0.0, 0.0, -1.0], [0.2, 0.1, 0.5], [0.1, 0.3, 3.0]]),
    ]
    table = pm.LoadTable(grid, np.array(force_rows), np.array(torque_rows))
    epoch = pm.days_since_j2000(datetime(2020, 5, 1, tzinfo=UTC))
    duration = 0.75 * period
    h = pm.precession_history(cases, table, orbit, epoch, duration, 6, method, step, 1e-11)
    times, ref = _reference_history(cases, grid, force_rows, torque_rows, orbit, epoch, duration, 6)
    np.testing.assert_allclose(h.time_s, times)
    for k, (tilt, z, solar, grav) in enumerate(ref):
        assert tilt[-1] > 0.5 and np.abs(z).max() > 1.0 and grav.max() > 0.01 * solar.max()
        np.testing.assert_allclose(h.precession_deg[:, k], tilt, rtol=1e-6, atol=1e-9)
        np.testing.assert_allclose(h.cm_offset_m[:, k], z, rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(h.solar_torque_n_m[:, k], solar, rtol=1e-6)
        np.testing.assert_allclose(h.gravity_torque_n_m[:, k], grav, rtol=1e-5, atol=1e-9)


def test_two_declinations_are_enough_for_a_table():
    table = pm.load_table([_geometry(True)], OPTICS, [0.2, 0.1], 8, 8)
    np.testing.assert_allclose(table.declination_rad, [0.1, 0.2])


def _rk4_oscillator(n, a, dt, steps):
    """Reference RK4 on z'' = -n^2 z + a from rest."""
    y = np.zeros(2)

    def f(v):
        return np.array([v[1], -(n**2) * v[0] + a])

    for _ in range(steps):
        k1 = f(y)
        k2 = f(y + dt / 2 * k1)
        k3 = f(y + dt / 2 * k2)
        k4 = f(y + dt * k3)
        y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return y[0]


def test_rk4_step_count_per_sample_interval():
    """Two intervals of 250 s with a 250 s step: one step each (not two, not three)."""
    period = 1000.0
    orbit = pm.Orbit(MU, period, 0.0, AU)
    table = _table([0.0, 0.0, 2.0e4], [0.0, 0.0, 0.0])  # a = 1 m/s^2
    h = pm.precession_history([_case()], table, orbit, 0.0, 500.0, 3, "rk4", 250.0, 0.0)
    n = 2 * np.pi / period
    # the second interval restarts from the first's end: two single steps in a row
    assert h.cm_offset_m[1, 0] == pytest.approx(_rk4_oscillator(n, 1.0, 250.0, 1), rel=1e-12)
    assert h.cm_offset_m[2, 0] == pytest.approx(_rk4_oscillator(n, 1.0, 250.0, 2), rel=1e-12)
    h = pm.precession_history([_case()], table, orbit, 0.0, 500.0, 3, "rk4", 100.0, 0.0)
    assert h.cm_offset_m[2, 0] == pytest.approx(_rk4_oscillator(n, 1.0, 500.0 / 6, 6), rel=1e-12)


def test_sampled_average_over_all_six_window_centres():
    geometry = _geometry(False)
    centres = geometry.centres()
    expected = np.zeros(3)
    for w in pm.shadow_windows(geometry):
        lat_b, _ = _lateral_quadrature(_sun(0.0, w.centre_rad), OPTICS, R_CYL, HALF)
        expected -= _sun_frame(np.cross(centres[w.shaded], lat_b), w.centre_rad) / 6
    single = pm.sampled_average_torque(geometry, OPTICS, 0.0, 1, [np.radians(-30.0)], 48)[0]
    got = pm.sampled_average_torque(geometry, OPTICS, 0.0, 6, [np.radians(-30.0)], 48)[0]
    scale = np.abs(single).max()
    np.testing.assert_allclose(got, expected, atol=1e-6 * scale)
    assert np.abs(got - single).max() > 0.1 * scale  # six different windows, not one six times


def test_panel_reference_with_the_sun_in_the_plane():
    """Sun in the body plane (the ray test's dz = 0 branch): unshaded, three cylinders' lateral
    loads; at a window centre, minus one whole lit half. End discs are edge-on: no load."""
    geometry = _geometry(True)
    w = _window(geometry, 0, 1)
    for az, shaded in ((0.0, False), (w.centre_rad, True)):
        sun = _sun(0.0, az)
        lateral, _ = _lateral_quadrature(sun, OPTICS, R_CYL, HALF)
        force, _ = pm.panel_force_torque(geometry, OPTICS, sun, 360, 1, 1)
        expected = (2.0 if shaded else 3.0) * lateral
        np.testing.assert_allclose(force, expected, rtol=1e-4, atol=1e-4 * np.abs(lateral).max())
