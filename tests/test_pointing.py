"""The pointing library (seed 003 ch. 1) against the chapter's printed values and exact limits."""

import math

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from lss import pointing as pt
from lss import pointing_dynamics as dyn
from lss.errors import SolverError
from pipeline.scoring import rounds_to_printed
from tests.published import published, value
from tests.workflow_util import ROOT

CFG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["pointing"]
PUB = published("pointing")
MU = CFG["earth_gravitational_parameter_m3_per_s2"]
RE = CFG["earth_radius_m"]


def printed(key):
    return PUB[key]["published"]


# ------------------------------------------------------------------- orbit and environment
def test_omega_squared_table_is_g_r2_over_r3_with_the_chapters_g_and_a_round_radius():
    g, r = CFG["omega_table_gravity_m_per_s2"], CFG["omega_table_earth_radius_m"]
    missed_by_the_exact_orbit = set()
    for key in [k for k in PUB if k.startswith("s51_omega2_") and not k.endswith("geo")]:
        h = float(key.rsplit("_", 1)[1]) * 1e3
        assert rounds_to_printed(pt.orbital_rate_squared_from_gravity(g, r, h) * 1e6, printed(key))
        if not rounds_to_printed(pt.orbital_rate_squared(MU, RE, h) * 1e6, printed(key)):
            missed_by_the_exact_orbit.add(key)
    # mu/(R + h)^3 with the mean radius misses two entries by one unit of the last digit
    assert missed_by_the_exact_orbit == {"s51_omega2_500", "s51_omega2_2000"}
    # the h = 0 entry is G/R: it puts the radius within a few km of 2e7/pi m
    assert g / (value("pointing", "s51_omega2_0") * 1e-6) == pytest.approx(2e7 / math.pi, rel=1e-3)
    geo = pt.synchronous_rate_squared(CFG["sidereal_day_s"]) * 1e6
    assert rounds_to_printed(geo, printed("s51_omega2_geo"))


@given(st.floats(3.0, 30.0), st.floats(1e6, 1e7), st.floats(0.0, 4e7))
def test_the_gravity_form_of_the_orbit_is_mu_over_r3_with_mu_g_r2(g, radius, altitude):
    assert pt.orbital_rate_squared_from_gravity(g, radius, altitude) == pytest.approx(
        pt.orbital_rate_squared(g * radius**2, radius, altitude), rel=1e-13, abs=0.0
    )


def test_penumbra_crossing_is_about_eight_seconds_at_500_km():
    sun = pt.sun_angular_diameter(CFG["sun_radius_m"], CFG["astronomical_unit_m"])
    time, length = pt.penumbra_crossing(MU, RE, 500e3, sun)
    assert round(time) == value("pointing", "s31_penumbra_time")
    assert length == pytest.approx(value("pointing", "s33_penumbra_length") * 1e3, rel=0.1)
    # the text's "less than one-thousandth of the period" does not hold
    assert pt.orbital_period(MU, RE, 500e3) / time < value("pointing", "s33_period_over_penumbra")


def test_drag_table_interpolation_passes_through_rows_and_inverts():
    h = [a * 1e3 for a in CFG["drag_table_altitudes_km"]]
    p = CFG["drag_table_pressures_pa"]
    for law in ("log", "linear"):
        for hi, pi in zip(h, p, strict=True):
            assert pt.drag_pressure(hi, h, p, law) == pytest.approx(pi)
        target = 4.51e-5
        alt = pt.altitude_for_drag_pressure(target, h, p, law)
        assert pt.drag_pressure(alt, h, p, law) == pytest.approx(target, rel=1e-6)
    with pytest.raises(SolverError):
        pt.altitude_for_drag_pressure(1e-30, h, p)


# ------------------------------------------------------------------ moment coefficients
@pytest.mark.parametrize("fd", [0.5, 1.0, 2.0])
def test_cm_closed_form_equals_surface_integration(fd):
    cm_num, cd_num = pt.drag_coefficients_numerical(fd)
    cm = pt.drag_moment_coefficient(fd)
    assert cm_num == pytest.approx(cm, rel=1e-9)
    assert cd_num == pytest.approx(pt.drag_coefficient_from_moment(fd, cm), rel=1e-9)


def test_cm_for_f_over_d_half_matches_print_and_larger_ratios_are_lower():
    assert rounds_to_printed(pt.drag_moment_coefficient(0.5), printed("appB_cm_05"))
    assert rounds_to_printed(
        pt.drag_coefficient_from_moment(0.5, pt.drag_moment_coefficient(0.5)),
        printed("appB_cd_05"),
    )
    # the finding: the printed f/D = 1 and 2 values are high
    assert pt.drag_moment_coefficient(1.0) < 0.99 * value("pointing", "appB_cm_10")
    assert pt.drag_moment_coefficient(2.0) < value("pointing", "appB_cm_20")


@pytest.mark.parametrize("fd", [0.3, 0.5, 1.0, 2.0, 10.0])
def test_eq_b8_series_cut_short_tends_to_the_exact_value(fd):
    theta = pt.cap_half_angle(fd)
    leading = 4 / (3 * math.pi) * fd**3 * 6.4 * theta**5
    assert pt.drag_moment_coefficient_series(fd, 1) == pytest.approx(leading, rel=1e-14)
    errors = [
        abs(pt.drag_moment_coefficient_series(fd, n) / pt.drag_moment_coefficient(fd) - 1)
        for n in (1, 2, 3, 4)
    ]
    # an alternating series of decreasing terms: each cut is nearer, and the 4th-order cut is
    # within the first omitted term (theta^13 relative to theta^5, times its coefficient)
    assert errors == sorted(errors, reverse=True)
    assert errors[-1] < 0.02 * theta**8
    with pytest.raises(ValueError):
        pt.drag_moment_coefficient_series(fd, 0)


def test_app_b_f_over_d_2_entry_is_the_leading_term_and_f_over_d_1_is_no_cut_of_eq_b8():
    assert rounds_to_printed(pt.drag_moment_coefficient_series(2.0, 1), printed("appB_cm_20"))
    assert not rounds_to_printed(pt.drag_moment_coefficient(2.0), printed("appB_cm_20"))
    # f/D = 1 lies between the exact value and the leading term, and no way of keeping too few
    # digits in the closed form reaches it
    lead, exact = pt.drag_moment_coefficient_series(1.0, 1), pt.drag_moment_coefficient(1.0)
    assert exact < value("pointing", "appB_cm_10") < lead
    for what in ("angle", "sines", "terms"):
        for digits in range(2, 9):
            got = pt.drag_moment_coefficient_rounded(1.0, digits, what)
            assert not rounds_to_printed(got, printed("appB_cm_10")), (what, digits)
    # App. B's C_d column is Eq B-10 of its printed C_m: at f/D = 1 a tie, printed rounded down
    for tag, fd in (("05", 0.5), ("20", 2.0)):
        cd = pt.drag_coefficient_from_moment(fd, value("pointing", f"appB_cm_{tag}"))
        assert rounds_to_printed(cd, printed(f"appB_cd_{tag}"))
    tie = pt.drag_coefficient_from_moment(1.0, value("pointing", "appB_cm_10"))
    assert tie - value("pointing", "appB_cd_10") == pytest.approx(0.5e-5, rel=1e-9)


@pytest.mark.parametrize("fd", [0.5, 1.0, 2.0])
def test_eq_b8_with_every_digit_kept_is_the_exact_value(fd):
    for what in ("angle", "sines", "terms"):
        got = pt.drag_moment_coefficient_rounded(fd, 17, what)
        assert got == pytest.approx(pt.drag_moment_coefficient(fd), rel=1e-9)
    with pytest.raises(ValueError):
        pt.drag_moment_coefficient_rounded(fd, 5, "cosines")


def test_sec_3_2_moments_with_the_printed_c_m():
    p500 = CFG["drag_table_pressures_pa"][CFG["drag_table_altitudes_km"].index(500.0)]
    for key, fd_tag, d in (("s32_md_10_300", "10", 300.0), ("s32_md_20_300", "20", 300.0)):
        got = pt.drag_moment(value("pointing", f"appB_cm_{fd_tag}"), p500, d)
        assert rounds_to_printed(got, printed(key))
        exact = pt.drag_moment(pt.drag_moment_coefficient(float(fd_tag) / 10), p500, d)
        assert not rounds_to_printed(exact, printed(key))


@given(st.floats(min_value=0.26, max_value=50.0))
def test_cap_integral_series_and_leading_term(fd):
    theta = pt.cap_half_angle(fd)
    series = pt._cap_integral(theta)
    closed = 12 * theta - 8 * math.sin(2 * theta) + math.sin(4 * theta)
    assert series == pytest.approx(closed, rel=1e-6, abs=1e-12)
    assert series / (6.4 * theta**5) == pytest.approx(1.0, abs=0.5 * theta**2 + 1e-12)


@pytest.mark.parametrize("fd, gamma_deg", [(0.5, 45.0), (1.0, 45.0), (2.0, 30.0), (1.0, 70.0)])
def test_solar_cap_coefficient_is_three_quarters_of_eq_7(fd, gamma_deg):
    gamma = math.radians(gamma_deg)
    exact = pt.solar_moment_coefficient_cap(fd, gamma)
    assert exact == pytest.approx(math.sin(2 * gamma) / (32 * fd), rel=1e-9)
    assert exact / pt.solar_moment_coefficient(fd, gamma) == pytest.approx(0.75, rel=1e-9)


@pytest.mark.parametrize("fd", [0.5, 1.0, 2.0])
def test_ks_table(fd):
    tag = {0.5: "05", 1.0: "10", 2.0: "20"}[fd]
    assert rounds_to_printed(pt.solar_moment_coefficient(fd, math.pi / 4), printed(f"s33_ks_{tag}"))


def test_strip_moment_tends_to_eq_5_for_a_shallow_strip():
    for ratio in (0.5, 0.1, 0.01):
        exact = pt.strip_moment_per_length_exact(1.0, ratio, 1.0, math.pi / 4)
        approx = pt.strip_moment_per_length(1.0, ratio, 1.0, math.pi / 4)
        assert exact / approx == pytest.approx(1.0, abs=0.2 * ratio**2)


# ---------------------------------------------------------------------- control systems
def test_gyrostabilizer_chain():
    tip = pt.wheel_tip_speed(CFG["wheel_stress_pa"], CFG["wheel_density_kg_per_m3"])
    assert rounds_to_printed(tip, printed("s42_tip_speed"))
    gyro = pt.gyrostabilizer(1 / 48, 0.75e-5, 2.0, tip, 0.1)
    assert rounds_to_printed(gyro.momentum_per_wheel_mass, printed("eq23_coefficient"))
    assert rounds_to_printed(gyro.roll_per_mass, printed("eq25_coefficient"))
    assert rounds_to_printed(gyro.roll_with_fraction * 100**3 / 1.0, printed("eq29_roll"))
    assert rounds_to_printed(gyro.roll_with_fraction * 1000**3 / 0.01, printed("eq30_roll"))


def test_eqs_31_32_from_the_printed_coefficients_in_decimal_arithmetic():
    from decimal import Decimal

    from pipeline.scoring import printed_decimal

    coefficient = pt.yaw_rate_coefficient(
        value("pointing", "eq22_coefficient"), value("pointing", "eq23_coefficient")
    )
    assert rounds_to_printed(coefficient, printed("eq31_coefficient"))
    args = (
        printed_decimal(printed("eq31_coefficient")),
        Decimal("100"),
        printed_decimal(printed("s41_mission_s")),
        Decimal("0.1"),
    )
    exact = pt.yaw_drift(*args)
    # the printed numbers multiply to a tie, exactly, that the print rounds up; binary floats
    # land just below it
    assert exact == Decimal("43.155")
    assert rounds_to_printed(float(exact), printed("eq32_yaw"))
    assert float(exact) == pytest.approx(pt.yaw_drift(*map(float, args)), rel=1e-15)
    # the gyrostabilizer's own coefficient is yaw_rate_coefficient of its own M_x and H
    gyro = pt.gyrostabilizer(1 / 48, 0.75e-5, 2.0, 573.0, 0.1)
    assert gyro.yaw_rate_per_area == pytest.approx(
        pt.yaw_rate_coefficient(gyro.moment_per_d3, gyro.momentum_per_wheel_mass),
        rel=1e-15,
        abs=0.0,
    )


def test_eq_12_from_the_printed_eq_10_coefficient_and_mission_time():
    got = pt.expelled_mass_per_area_solar(
        value("pointing", "eq10_coefficient"),
        CFG["solar_pressure_design_pa"],
        value("pointing", "s41_mission_s"),
        CFG["standard_gravity_m_per_s2"],
        CFG["specific_impulse_s"],
    )
    assert rounds_to_printed(got, printed("eq12_example"))
    assert rounds_to_printed(4 * value("pointing", "eq10_coefficient"), printed("eq12_coefficient"))


def test_control_surface_optimum():
    alpha, best = pt.best_control_surface_angle()
    assert best == pytest.approx(2 / (3 * math.sqrt(3)))
    grid = np.linspace(0.01, 1.5, 2001)
    assert best >= np.max(np.sin(grid) ** 2 * np.cos(grid)) - 1e-12
    assert rounds_to_printed(math.degrees(alpha), printed("s44_best_angle"))
    assert rounds_to_printed(pt.aerodynamic_surface_area_ratio(0.00277), printed("eq36_area_ratio"))


def test_magnetic_current_minimises_system_mass():
    c, r, rho, d, i = 0.05, 2.83e-8, 2700.0, 100.0, 50.0

    def mass(area):
        return rho * math.pi * d * area + c * i**2 * r * math.pi * d / area

    best = i * math.sqrt(c * r / rho)
    assert mass(best) < min(mass(best * 1.01), mass(best * 0.99))
    assert pt.magnetic_optimal_current(d, mass(best), c, r, rho) == pytest.approx(i)
    assert rounds_to_printed(
        pt.magnetic_torque_per_mass(1e-5, c, r, rho), printed("eq43_coefficient")
    )


# ---------------------------------------------------------------------- gravity gradient
def test_feed_mass_model_reproduces_the_worked_example():
    inertia = pt.reflector_feed_inertia(1.0, 0.5, "paraboloid", "surface")
    assert rounds_to_printed(inertia.coefficient, printed("eq53_ci"))
    assert rounds_to_printed(inertia.ratio, printed("eq53_ratio"))
    assert rounds_to_printed(pt.minimum_feed_ratio(1.0), printed("s51_feed_10"))
    at_min = pt.reflector_feed_inertia(1.0, pt.minimum_feed_ratio(1.0))
    assert at_min.izz == pytest.approx(at_min.ixx, rel=1e-9)


@pytest.mark.parametrize("fd", [0.4, 0.5, 1.0, 2.0, 5.0])
def test_feed_ratio_of_a_spherical_shell_cap_has_a_closed_form(fd):
    # a sphere's area is uniform in depth (Archimedes): z uniform on [0, h] below the vertex,
    # x^2 + y^2 = 2 a z - z^2; I_zz = I_xx is linear in the feed mass
    a = 2 * fd
    h = a - math.sqrt(a * a - 0.25)
    z2, x2 = h * h / 3, (a * h - h * h / 3) / 2
    closed = (x2 + h * h / 4 - z2) / (z2 - x2 + fd * fd - h * fd)
    assert pt.minimum_feed_ratio(fd, "sphere", "surface") == pytest.approx(closed, rel=1e-9)


def test_feed_table_follows_app_b_sphere():
    # at f/D = 0.5 the spherical cap needs exactly half its mass at the focus
    assert pt.minimum_feed_ratio(0.5, "sphere", "surface") == pytest.approx(0.5, rel=1e-10)
    for tag, fd in (("05", 0.5), ("10", 1.0)):
        for sec in ("s35", "s51"):
            got = pt.minimum_feed_ratio(fd, "sphere", "surface")
            assert rounds_to_printed(got, printed(f"{sec}_feed_{tag}"))
    # no model gives the f/D = 2 entry: each needs more feed
    for shape in pt.SHAPES:
        for dist in pt.MASS_DISTRIBUTIONS:
            assert pt.minimum_feed_ratio(2.0, shape, dist) > value("pointing", "s51_feed_20")


def test_flat_disc_limit_of_the_reflector_moments():
    z, z2, x2 = pt.reflector_moments(1e4, "paraboloid", "aperture")
    assert x2 == pytest.approx(1 / 16)
    assert z == pytest.approx(0.0, abs=1e-5) and z2 == pytest.approx(0.0, abs=1e-9)


@given(st.floats(0.3, 5.0), st.floats(0.0, 2.0))
@settings(max_examples=30, deadline=None)
def test_inertia_about_the_centre_of_mass_is_least(fd, mu):
    inertia = pt.reflector_feed_inertia(fd, mu)
    _, z2, _ = pt.reflector_moments(fd)
    about_vertex = z2 + mu * fd**2
    assert inertia.izz <= about_vertex / 1.0 + 1e-15
    assert inertia.izz >= -1e-15


def test_steady_pitch_example_and_second_harmonic():
    theta0 = pt.steady_pitch_error(0.00277, 20e-5, 0.2502, 1.288e-6, 1.0)
    assert rounds_to_printed(theta0, printed("eq53_pitch"))
    wy = pt.pitch_frequency_ratio(4.98)
    assert rounds_to_printed(wy, printed("eq56_frequency"))
    amp = pt.amplification(2.0 / wy)
    assert rounds_to_printed(amp, printed("eq57_amplification"))
    theta2 = pt.steady_pitch_error(1 / 24, 0.75e-5, 0.2502, 1.288e-6, 1.0) * amp
    assert rounds_to_printed(theta2, printed("eq60_pitch"))


@given(st.floats(1.01, 10.0), st.floats(1.0, 3.0))
@settings(max_examples=40, deadline=None)
def test_eq_d9_roots_are_the_eigenvalues_of_eq_d2(izz_ixx, ixx_iyy):
    iyy = 1.0
    ixx = ixx_iyy
    izz = izz_ixx * ixx
    eig = pt.rigid_body_eigenvalues(ixx, iyy, izz)
    squared = sorted((-(eig**2)).real)[::2]  # each frequency appears as +- i omega
    expected = sorted(
        [pt.pitch_frequency_ratio(izz_ixx) ** 2, *pt.roll_yaw_frequency_ratios(izz_ixx, ixx_iyy)]
    )
    assert np.allclose(squared, np.real(expected), atol=1e-8)


@given(st.floats(0.2, 3.0), st.floats(0.2, 3.0), st.floats(0.2, 3.0), st.floats(0.1, 10.0))
@settings(max_examples=30, deadline=None)
def test_eq_d2_roots_do_not_change_when_every_inertia_is_scaled(ixx, iyy, izz, factor):
    """Eq D-2 is homogeneous in the inertias (inertia, Coriolis and stiffness terms alike), so
    its roots, in units of Omega, depend only on their ratios."""

    def ordered(eig):  # by imaginary, then real part, rounded: the real parts may be noise
        return eig[np.lexsort((np.round(eig.real, 6), np.round(eig.imag, 6)))]

    base = ordered(pt.rigid_body_eigenvalues(ixx, iyy, izz))
    scaled = ordered(pt.rigid_body_eigenvalues(factor * ixx, factor * iyy, factor * izz))
    # where I_zz = I_yy the yaw root at zero is double and defective: round-off of size eps
    # moves it by about sqrt(eps) = 1.5e-8, in either matrix
    assert scaled == pytest.approx(base, rel=1e-6, abs=10 * math.sqrt(np.finfo(float).eps))


def test_the_stability_map_in_one_call_is_the_map_point_by_point():
    """A grid of inertias in one batched eigenvalue call: the same eigenvalues, bit for bit,
    and the same verdicts as one matrix at a time, including the DeBra-Delp region."""
    grid = np.linspace(0.05, 3.0, 25)
    batched = pt.rigid_body_is_stable(1.0, grid[:, None], grid[None, :])
    one_by_one = np.array([[pt.rigid_body_is_stable(1.0, y, z) for z in grid] for y in grid])
    assert batched.shape == (25, 25) and batched.dtype == bool
    assert (batched == one_by_one).all()
    assert batched.any() and not batched.all()
    lagrange = (grid[None, :] > 1.0) & (grid[:, None] < 1.0)
    assert (batched & ~lagrange).any()  # stable points outside Eq D-10
    eig = pt.rigid_body_eigenvalues(1.0, grid[:, None], grid[None, :])
    assert eig.shape == (25, 25, 6)
    assert np.array_equal(eig[3, 17], pt.rigid_body_eigenvalues(1.0, grid[3], grid[17]))
    assert isinstance(pt.rigid_body_is_stable(1.0, 0.5, 2.0), bool)


def test_bands_scanned_together_are_the_bands_scanned_alone():
    together = pt.instability_bands(0.2, [(0.4, 0.6), (0.95, 1.06)])
    assert together == [pt.instability_band(0.2, 0.4, 0.6), pt.instability_band(0.2, 0.95, 1.06)]
    with pytest.raises(SolverError, match=r"\[0.6, 0.9\]"):
        pt.instability_bands(0.2, [(0.4, 0.6), (0.6, 0.9)])


@pytest.mark.parametrize("steps", [24, 800])
def test_band_edges_are_where_the_floquet_trace_of_the_given_steps_crosses_two(steps):
    """Each edge, of each band, brackets |trace| = 2 of the integration with the step count
    given (a coarse one moves the edges far enough to tell them apart)."""
    eps = 0.2
    bands = pt.instability_bands(eps, [(0.4, 0.6), (0.95, 1.06)], steps=steps)
    for start, end in bands:
        assert start < end
        inside = pt.floquet_traces(np.array([start + 1e-7, end - 1e-7]), eps, steps)
        outside = pt.floquet_traces(np.array([start - 1e-7, end + 1e-7]), eps, steps)
        assert (np.abs(inside) > 2).all() and (np.abs(outside) < 2).all()
    accurate = pt.instability_bands(eps, [(0.4, 0.6), (0.95, 1.06)])
    assert (steps == 800) == (bands == accurate)


def test_mathieu_first_band_and_perturbation_limit():
    low, high = pt.instability_band(0.2, 0.4, 0.6)
    assert rounds_to_printed(low, printed("s51_mathieu_band1_low"))
    assert rounds_to_printed(high, printed("s51_mathieu_band1_high"))
    small = pt.instability_band(0.02, 0.45, 0.55)
    assert small == pytest.approx(pt.mathieu_band_perturbation(0.02, 1), abs=2e-5)
    second = pt.instability_band(0.2, 0.95, 1.06)
    assert second == pytest.approx(pt.mathieu_band_perturbation(0.2, 2), abs=5e-4)
    with pytest.raises(SolverError):
        pt.instability_band(0.2, 0.6, 0.9)


def test_anchor_example_arithmetic():
    assert pt.anchor_cable_length(1.1, 2.0, 0.01, 0.02) == pytest.approx(
        value("pointing", "eq69_length")
    )
    z = pt.anchor_distance(1.0, 0.02, 1000.0, 10.0)
    assert z == pytest.approx(1010.0 / 1.02)


# ---------------------------------------------------------------------------- Appendix E
@given(st.floats(0.1, 500.0), st.floats(1.001, 3.0))
@settings(max_examples=40, deadline=None)
def test_eq_e6_e7_equal_the_direct_modes(alpha, beta):
    system = dyn.CableSystem(alpha, beta)
    values, shapes = dyn.modes_direct(system)
    closed = dyn.pitch_mode_frequencies(alpha, beta)
    assert np.allclose(values, closed, rtol=1e-9)
    for i in range(2):
        assert shapes[1, i] == pytest.approx(dyn.mode_ratio(closed[i], beta), rel=1e-7, abs=1e-10)
    # the correct participation factors reproduce the static response
    assert np.sum(dyn.participation_factors(system) / values) == pytest.approx(
        1 / (3 * alpha * beta), rel=1e-9
    )
    for w in (0.3, 2.0, 5.0):
        if min(abs(w**2 - v) for v in values) > 1e-3:
            assert dyn.amplification_direct(system, w) == pytest.approx(
                dyn.amplification_as_printed(alpha, beta, w), rel=1e-8
            )
    assert np.allclose(
        dyn.damping_amplification_energy(system), dyn.damping_amplification(alpha, beta), rtol=1e-7
    )


def test_printed_participation_formula_reproduces_the_half_column_only():
    p1, p2 = dyn.participation_factors_as_printed(10.0, 1.5)
    assert rounds_to_printed(p1, printed("appE_p1_05"))
    assert rounds_to_printed(p2, printed("appE_p2_05"))
    direct = dyn.participation_factors(dyn.CableSystem(10.0, 1.5))
    assert direct[0] < p1 and direct[1] > 10 * p2


def test_the_participation_column_headed_0_1_holds_p1_at_0_01():
    at_01 = dyn.participation_factors_as_printed(10.0, 1.1)
    at_001 = dyn.participation_factors_as_printed(10.0, 1.01)
    assert rounds_to_printed(at_001[0], printed("appE_p1_01"))
    assert not rounds_to_printed(at_01[0], printed("appE_p1_01"))
    # P_2 follows neither reading; it is Eq E-11 at 0.1 with theta_a/theta of two digits
    assert not any(rounds_to_printed(p[1], printed("appE_p2_01")) for p in (at_01, at_001))
    implied = dyn.mode_ratio_for_participation(10.0, 1.1, value("pointing", "appE_p2_01"))
    assert implied == pytest.approx(0.12, abs=5e-5)
    exact = dyn.mode_ratio(dyn.pitch_mode_frequencies(10.0, 1.1)[1], 1.1)
    assert abs(exact) == pytest.approx(0.11, abs=0.005)


@given(st.floats(0.1, 500.0), st.floats(1.001, 3.0), st.floats(-5.0, 5.0))
def test_mode_ratio_for_participation_inverts_eq_e11(alpha, beta, ratio):
    p = dyn.participation_factor_as_printed(alpha, beta, ratio)
    assert dyn.mode_ratio_for_participation(alpha, beta, p) == pytest.approx(
        abs(ratio), rel=1e-6, abs=1e-6
    )


def test_mode_ratio_for_participation_refuses_factors_out_of_reach():
    with pytest.raises(ValueError):
        dyn.mode_ratio_for_participation(10.0, 1.1, 0.0)
    with pytest.raises(ValueError):
        dyn.mode_ratio_for_participation(10.0, 1.1, 0.999)  # above 1/(1 + alpha l/l_a)


@pytest.mark.parametrize("alpha, beta", [(3.0, 1.01), (10.0, 1.1), (10.0, 1.5)])
def test_damping_amplification_with_rounded_roots(alpha, beta):
    exact = dyn.damping_amplification(alpha, beta)
    assert dyn.damping_amplification(alpha, beta, 17) == pytest.approx(exact, rel=1e-12)
    coarse = dyn.damping_amplification(alpha, beta, 2)
    assert coarse != pytest.approx(exact, rel=1e-4)


def damping_readings(alpha, ratio, mode):
    """A_d of one mode by Eq E-18 with the exact roots of Eq E-6 and with the roots cut to each
    number of digits the stage searches."""
    exact = dyn.damping_amplification(alpha, 1 + ratio)[mode]
    cut = [
        dyn.damping_amplification(alpha, 1 + ratio, n)[mode] for n in CFG["damping_search_digits"]
    ]
    return [exact, *cut]


# The entries of the App. E.4 table that no reading of Eq E-18 gives at the printed digits.
DAMPING_SLIPS = {"appE_ad1_a3_l10", "appE_ad2_a10_l01", "appE_ad2_a10_l50"}


def test_damping_table_is_eq_e18_with_exact_or_rounded_roots():
    """Every entry is Eq E-18 at its printed digits, with the exact roots or with the roots cut to
    a few digits (1.0072 is the 2nd mode at alpha = 3, l/l_a = 0.01 from four-digit roots; the
    exact roots give 1.0077), except three entries, which the nearest reading misses by no more
    than the slip the stage's ledger entry allows."""
    missed = set()
    for alpha, ratio in CFG["damping_cases_1"]:
        tag = f"a{alpha:g}_l{f'{ratio:.2f}'.replace('0.', '')}"
        for mode in (0, 1):
            key = f"appE_ad{mode + 1}_{tag}"
            readings = damping_readings(alpha, ratio, mode)
            if not any(rounds_to_printed(v, printed(key)) for v in readings):
                missed.add(key)
                nearest = min(readings, key=lambda v: abs(v - value("pointing", key)))
                assert abs(value("pointing", key) / nearest - 1) <= CFG["damping_table_slip_1"]
    assert missed == DAMPING_SLIPS
    exact, *cut = damping_readings(3.0, 0.01, 1)
    assert not rounds_to_printed(exact, printed("appE_ad2_a3_l01"))
    assert rounds_to_printed(cut[CFG["damping_search_digits"].index(4)], printed("appE_ad2_a3_l01"))


# ---------------------------------------------------------------------------- Appendix F
def test_integral_feedback_bounds():
    low, high = dyn.stable_gain_range(2.0, 3.0, 0.5)
    assert low == pytest.approx(dyn.lower_gain_bound(2.0, 3.0, 0.5), rel=1e-9)
    assert math.isinf(high)
    low, high = dyn.stable_gain_range(1.0, 1.0, 0.5, (1e3, 1e3))
    assert high == pytest.approx(dyn.upper_gain_bound(1.0, (1e3, 1e3)), rel=0.01)
    assert dyn.simple_forms_unstable(1.0, 1.0, 1.0) == (False, False)
    exact, approx = dyn.peak_error(1.0, 1e4, 1.0, 0.5)
    assert exact == pytest.approx(approx, rel=1e-3)


# ---------------------------------------------------------------------------- Appendix A
@pytest.mark.parametrize("fd, tag", [(0.5, "05"), (1.0, "10"), (2.0, "20")])
def test_thermal_table_with_spherical_rim(fd, tag):
    assert rounds_to_printed(
        pt.strain_per_pointing_error(fd, "sphere"), printed(f"appA_ratio_{tag}")
    )
    exact = pt.thermal_pointing_error_exact(fd, 1e-6, "sphere")
    assert exact == pytest.approx(
        1e-6 / pt.strain_per_pointing_error(fd, "sphere"), rel=1e-9, abs=0.0
    )


def test_paraboloid_rim_misses_the_first_thermal_entry():
    assert not rounds_to_printed(
        pt.strain_per_pointing_error(0.5, "paraboloid"), printed("appA_ratio_05")
    )


def test_stability_scan_contains_eq_d10_and_the_debra_delp_strip():
    assert pt.rigid_body_is_stable(1.0, 0.5, 2.0)  # I_zz > I_xx > I_yy
    assert not pt.rigid_body_is_stable(1.0, 0.5, 0.8)  # pitch unstable
    assert not pt.rigid_body_is_stable(1.0, 1.5, 2.0)  # I_yy between: roll-yaw unstable
    assert pt.rigid_body_is_stable(1.0, 1.1, 1.05)  # gyroscopic (DeBra-Delp) region


def test_roll_factor_tends_to_the_chapter_approximation():
    for ratio in (1e-3, 1e-2):
        exact = pt.roll_restoring_factor(ratio, 1.0, 1.0 + ratio)
        assert exact - 1 == pytest.approx(ratio / 4, rel=2 * ratio)


def test_lower_anchor_mode_tends_to_root_three():
    for alpha in (2.0, 10.0, 100.0):
        low, _ = dyn.pitch_mode_frequencies(alpha, 1.0 + 1e-9)
        assert math.sqrt(low) == pytest.approx(math.sqrt(3.0), rel=1e-6)


@given(st.floats(0.1, 500.0), st.floats(1.001, 3.0))
@settings(max_examples=30, deadline=None)
def test_random_response_shares_sum_to_one(alpha, beta):
    direct = dyn.participation_factors(dyn.CableSystem(alpha, beta))
    ad = dyn.damping_amplification(alpha, beta)
    assert direct[0] ** 2 / ad[0] + direct[1] ** 2 / ad[1] == pytest.approx(1.0, rel=1e-7)


def test_structural_mode_is_phase_stabilised_and_eq_f10_is_accurate():
    mode = (1.0, 100.0, 0.05)
    low, high = dyn.stable_gain_range(1.0, 1.0, 0.5, mode=mode)
    assert low == pytest.approx(2.0, rel=1e-3) and math.isinf(high)
    exact, approx = dyn.loop_gain_peak(1.0, 5.0, 1.0, 0.5, mode)
    assert exact == pytest.approx(approx, rel=0.01)
    # with roll-off the mode does bound the gain, below the rigid-body bound
    _, rigid = dyn.stable_gain_range(1.0, 1.0, 0.5, (100.0, 100.0))
    _, with_mode = dyn.stable_gain_range(1.0, 1.0, 0.5, (100.0, 100.0), mode=mode)
    assert dyn.modal_gain_bound(mode) < with_mode < rigid
