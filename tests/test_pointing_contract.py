"""lss.pointing and lss.pointing_dynamics: small exact checks of the chapter's formulas.

Fast by design (the mutation run executes them for every mutant). Each expected value is a hand
calculation written here with its equation, a closed form (Kepler, Archimedes' hat box, the
Routh-Hurwitz conditions), or a second method (a high-order ODE solver, the polynomial itself).
"""

import math

import numpy as np
import pytest
from scipy import integrate, optimize

from lss import pointing as pt
from lss import pointing_dynamics as dyn
from lss.errors import SolverError

# --- orbit, environment, tables -------------------------------------------------------------------


def test_orbital_period_is_keplers():
    mu, re, h = 3.986e14, 6.378e6, 5.0e5
    assert pt.orbital_period(mu, re, h) == pytest.approx(
        2 * math.pi * math.sqrt((re + h) ** 3 / mu), rel=1e-14
    )


def test_dipole_field_by_hand():
    # B0 (R/r)^3 sqrt(1 + 3 sin^2 lat): r = 2R, lat = 30 deg -> B0/8 sqrt(7/4)
    assert pt.dipole_field(3.0e-5, 6.4e6, 6.4e6, math.radians(30)) == pytest.approx(
        3.0e-5 / 8 * math.sqrt(1.75), rel=1e-14
    )
    assert pt.dipole_field(3.0e-5, 6.4e6, 0.0, math.pi / 2) == pytest.approx(
        6.0e-5, rel=1e-14, abs=0
    )


H_TABLE = [200e3, 300e3, 400e3, 500e3]
P_TABLE = [8.0e-3, 2.0e-3, 4.0e-4, 1.0e-4]


def test_drag_pressure_interpolates_and_extrapolates_as_documented():
    # log law (the default): the geometric mean halfway between rows
    assert pt.drag_pressure(250e3, H_TABLE, P_TABLE) == pytest.approx(
        math.sqrt(16e-6), rel=1e-12, abs=0
    )
    # linear law inside the table, in the first and the last interval
    assert pt.drag_pressure(250e3, H_TABLE, P_TABLE, "linear") == pytest.approx(
        5.0e-3, rel=1e-12, abs=0
    )
    assert pt.drag_pressure(475e3, H_TABLE, P_TABLE, "linear") == pytest.approx(
        1.75e-4, rel=1e-12, abs=0
    )
    # outside the table both laws extrapolate the end rows exponentially
    for law in ("log", "linear"):
        above = pt.drag_pressure(550e3, H_TABLE, P_TABLE, law)
        assert above == pytest.approx(1.0e-4 * math.sqrt(0.25), rel=1e-12, abs=0)
        below = pt.drag_pressure(150e3, H_TABLE, P_TABLE, law)
        assert below == pytest.approx(8.0e-3 * 2.0, rel=1e-12, abs=0)
    with pytest.raises(ValueError, match="law must be 'log' or 'linear'"):
        pt.drag_pressure(250e3, H_TABLE, P_TABLE, "cubic")


def test_drag_table_checks():
    pt.drag_pressure(250e3, H_TABLE[:2], P_TABLE[:2])  # two rows are enough
    cases = [
        (
            H_TABLE[:1],
            P_TABLE[:1],
            r"^pressure table needs matching altitude and value lists \(>= 2 rows\)$",
        ),
        (H_TABLE, P_TABLE[:3], r"^pressure table needs matching altitude and value lists"),
        ([200e3, 200e3, 400e3, 500e3], P_TABLE, r"^pressure table altitudes must increase$"),
        (H_TABLE, [8.0e-3, 0.0, 4.0e-4, 1.0e-4], r"^pressure table values must be positive$"),
    ]
    for altitudes, pressures, message in cases:
        with pytest.raises(ValueError, match=message):
            pt.drag_pressure(250e3, altitudes, pressures)


def test_altitude_for_drag_pressure_inverts_beyond_the_table_ends():
    for law in ("log", "linear"):
        # 150 km above the top row and 150 km below the bottom row (the search reaches 200 km out)
        assert pt.altitude_for_drag_pressure(1.25e-5, H_TABLE, P_TABLE, law) == pytest.approx(
            650e3, abs=1e-2
        )
        assert pt.altitude_for_drag_pressure(6.4e-2, H_TABLE, P_TABLE, law) == pytest.approx(
            50e3, abs=1e-2
        )
    # default law is log: between rows the exponential atmosphere is inverted exactly
    assert pt.altitude_for_drag_pressure(4.0e-3, H_TABLE, P_TABLE) == pytest.approx(250e3, abs=1e-2)
    with pytest.raises(
        ValueError, match=r"^pressure table must decrease with altitude to be inverted$"
    ):
        pt.altitude_for_drag_pressure(1e-3, H_TABLE, [8.0e-3, 8.0e-3, 4.0e-4, 1.0e-4])
    with pytest.raises(SolverError, match=r"no altitude in \[0, 700000\] m gives drag pressure"):
        pt.altitude_for_drag_pressure(1e-9, H_TABLE, P_TABLE)


# --- moments and their coefficients ---------------------------------------------------------------


def test_cap_half_angle_limit():
    with pytest.raises(ValueError, match="too small for a spherical cap"):
        pt.cap_half_angle(0.25)
    assert pt.cap_half_angle(0.5) == pytest.approx(math.pi / 6, rel=1e-15, abs=0)


def test_moment_formulas_by_hand():
    # Eq 2 and Eq 6: M = k (pi/4) p D^3
    assert pt.drag_moment(0.02, 3.0e-5, 20.0) == pytest.approx(
        0.02 * math.pi / 4 * 3.0e-5 * 8000.0, rel=1e-14
    )
    assert pt.solar_moment(0.03, 4.5e-6, 30.0) == pytest.approx(
        0.03 * math.pi / 4 * 4.5e-6 * 27000.0, rel=1e-14
    )
    # Eq 5 with gamma = 0.3 and R_c = 2: p C^3 sin 2 gamma / (12 R_c)
    assert pt.strip_moment_per_length(2.0, 3.0, 2.0, 0.3) == pytest.approx(
        2.0 * 27.0 * math.sin(0.6) / 24.0, rel=1e-14
    )
    assert pt.gravity_gradient_equivalent_pressure(2.0e-6, 0.4) == pytest.approx(
        1.2e-6, rel=1e-14, abs=0
    )
    assert pt.solar_panel_area_ratio(0.03) == pytest.approx(0.12, rel=1e-14, abs=0)
    assert pt.solar_panel_torque_per_mass(4.0e-6, 3.0) == pytest.approx(3.0e-6, rel=1e-14, abs=0)


def test_exact_strip_moment_is_eq_5_times_cos_beta():
    # int p cos^2(gamma + psi) sin psi R d psi = -(2/3) p R sin 2 gamma sin^3 beta, so
    # m = (2/3) p R^2 sin 2 gamma sin^3 beta cos beta = Eq 5 times cos beta, sin beta = C/(2R)
    for chord, radius, gamma in ((1.0, 2.0, 0.3), (3.0, 2.0, 0.9)):
        beta = math.asin(chord / (2 * radius))
        eq5 = pt.strip_moment_per_length(1.5, chord, radius, gamma)
        exact = pt.strip_moment_per_length_exact(1.5, chord, radius, gamma)
        assert exact == pytest.approx(eq5 * math.cos(beta), rel=1e-10, abs=0)


# --- control systems ------------------------------------------------------------------------------


def test_expellant_formulas_and_their_inverse():
    g0, isp, t = 9.81, 300.0, 3.0e7
    # Eq 12: 4 k p t / (G I_sp)
    assert pt.expelled_mass_per_area_solar(0.02, 4.5e-6, t, g0, isp) == pytest.approx(
        4 * 0.02 * 4.5e-6 * t / (g0 * isp), rel=1e-14
    )
    # Eq 15 and its inverse
    m = pt.expelled_mass_per_area_drag(0.7, 2.0e-5, t, g0, isp)
    assert m == pytest.approx(0.7 * 2.0e-5 * t / (g0 * isp), rel=1e-14, abs=0)
    assert pt.drag_pressure_for_expellant(m, 0.7, t, g0, isp) == pytest.approx(
        2.0e-5, rel=1e-14, abs=0
    )
    # Eq 19: c = 4 sqrt(sigma/rho) / (G I_sp)
    assert pt.wheel_to_jet_coefficient(700.0, g0, isp) == pytest.approx(
        2800.0 / (g0 * isp), rel=1e-14
    )


def test_gyrostabilizer_coefficients_by_hand():
    k, p, r, v, f = 0.02, 4.5e-6, 2.0, 700.0, 0.1
    gyro = pt.gyrostabilizer(k, p, r, v, f)
    c_m = k * math.pi / 4 * p  # M_x / D^3
    h = r * v  # H / m_w
    assert gyro.moment_per_d3 == pytest.approx(c_m, rel=1e-14, abs=0)
    assert gyro.momentum_per_wheel_mass == pytest.approx(h, rel=1e-14, abs=0)
    # phi = I_z M / H^2 with I_z = m_r D^2/8 and m_r = (pi/4) m' D^2, m_w = (pi/4) m'_w D^2
    assert gyro.roll_per_mass == pytest.approx(c_m / (8 * h * h), rel=1e-14, abs=0)
    assert gyro.roll_per_area == pytest.approx(c_m / (8 * h * h) / (math.pi / 4), rel=1e-14, abs=0)
    assert gyro.roll_with_fraction == pytest.approx(gyro.roll_per_area / f**2, rel=1e-14, abs=0)
    # psi = M t / H: per D t / m'_w
    assert gyro.yaw_rate_per_area == pytest.approx(c_m / (h * math.pi / 4), rel=1e-14, abs=0)


# --- inertia of reflector and feed ----------------------------------------------------------------


def test_aperture_mass_paraboloid_moments_in_closed_form():
    # z = r^2/(4f), mass uniform over the aperture disc of radius 1/2 (D = 1)
    f = 0.5
    z, z2, x2 = pt.reflector_moments(f, "paraboloid", "aperture")
    assert (z, z2, x2) == pytest.approx((1 / (32 * f), 1 / (768 * f * f), 1 / 16), rel=1e-12, abs=0)
    # with a point feed at the focus (Eq 51): I_zz about the centre of mass
    mu = 0.5
    inertia = pt.reflector_feed_inertia(f, mu, "paraboloid", "aperture")
    cg = (z + mu * f) / (1 + mu)
    assert inertia.cg_from_vertex == pytest.approx(cg, rel=1e-12, abs=0)
    assert inertia.izz == pytest.approx(z2 + mu * f * f - (1 + mu) * cg * cg, rel=1e-12, abs=0)
    # the least feed mass that makes I_zz = I_xx, from the closed forms
    target = optimize.brentq(
        lambda m: z2 + m * f * f - (z + m * f) ** 2 / (1 + m) - 1 / 16, 0.0, 10.0, xtol=1e-14
    )
    assert pt.minimum_feed_ratio(f, "paraboloid", "aperture") == pytest.approx(
        target, rel=1e-9, abs=0
    )


def test_shell_moments_in_closed_form():
    # a spherical shell of uniform thickness: its mass is uniform in height (Archimedes), so
    # <z> = z_rim/2, <z^2> = z_rim^2/3 and <r^2> = 2 R <z> - <z^2>
    f = 1.0
    radius = 2 * f
    z_rim = radius - math.sqrt(radius**2 - 0.25)
    z, z2, x2 = pt.reflector_moments(f, "sphere", "surface")
    assert z == pytest.approx(z_rim / 2, rel=1e-12, abs=0)
    assert z2 == pytest.approx(z_rim**2 / 3, rel=1e-12, abs=0)
    assert x2 == pytest.approx((2 * radius * z_rim / 2 - z_rim**2 / 3) / 2, rel=1e-12, abs=0)
    # a paraboloidal shell: with u = 1 + r^2/(4 f^2), r dr = 2 f^2 du, z = f (u - 1)
    f = 0.4
    u = 1 + 1 / (16 * f * f)
    mass = 4 / 3 * f * f * (u**1.5 - 1)
    mean_z = 2 * f**3 * (0.4 * (u**2.5 - 1) - 2 / 3 * (u**1.5 - 1)) / mass
    assert pt.reflector_moments(f, "paraboloid", "surface")[0] == pytest.approx(
        mean_z, rel=1e-12, abs=0
    )
    with pytest.raises(ValueError, match="distribution must be one of"):
        pt.reflector_moments(f, "sphere", "volume")
    with pytest.raises(ValueError, match="shape must be one of"):
        pt.reflector_moments(f, "cone")


def test_feed_ratio_limits():
    # a deep dish is stable without a feed; a shallow one with f/D < 1/4 never
    assert pt.reflector_feed_inertia(0.05, 0.0).coefficient > 0
    assert pt.minimum_feed_ratio(0.05) == 0.0
    with pytest.raises(SolverError, match=r"no feed mass up to 1000 m_r stabilises f/D = 0\.2 "):
        pt.minimum_feed_ratio(0.2)


def test_thermal_support_defaults_to_the_spherical_rim():
    assert pt.feed_support_length(0.5) == pt.feed_support_length(0.5, "sphere")
    assert pt.strain_per_pointing_error(0.5) == pt.strain_per_pointing_error(0.5, "sphere")
    assert pt.thermal_pointing_error_exact(0.5, 1e-6) == pt.thermal_pointing_error_exact(
        0.5, 1e-6, "sphere"
    )
    assert pt.feed_support_length(0.5) != pt.feed_support_length(0.5, "paraboloid")


# --- rigid-body pointing errors and frequencies ---------------------------------------------------


def test_steady_errors_by_hand():
    # Eqs 48-50: roll M_x/(4 W^2 (I_zz - I_yy)), pitch M_y/(3 W^2 (I_zz - I_xx)),
    # yaw M_z/(W^2 (I_xx - I_yy))
    roll, pitch, yaw = pt.steady_errors(2.0, 3.0, 1.0, 5.0, (8.0, 12.0, 6.0))
    assert roll == pytest.approx(8.0 / (4 * 2.0 * 4.0), rel=1e-15, abs=0)
    assert pitch == pytest.approx(12.0 / (3 * 2.0 * 2.0), rel=1e-15, abs=0)
    assert yaw == pytest.approx(6.0 / (2.0 * 2.0), rel=1e-15, abs=0)
    # Eq 52: C_m p / (3 C_i W^2 m' D)
    assert pt.steady_pitch_error(0.02, 3.0e-5, 0.25, 1.3e-6, 2.0) == pytest.approx(
        0.02 * 3.0e-5 / (3 * 0.25 * 1.3e-6 * 2.0), rel=1e-14
    )


def test_roll_yaw_roots_real_when_stable_and_complex_when_not():
    real = pt.roll_yaw_frequency_ratios(1.5, 1.2)
    assert all(isinstance(v, float) for v in real)
    assert real[0] < real[1]
    unstable = pt.roll_yaw_frequency_ratios(0.1, 0.1)
    assert all(isinstance(v, complex) for v in unstable)
    assert abs(unstable[0].imag) > 0.1


def test_anchor_formulas_by_hand():
    # Eq 62: T = 3 W^2 m_a z_a ; Eq 66: C_i = (m_a/m_r)(z_a l / D^2) ; Eq 68: 2 C_m p / (3 W^2)
    assert pt.cable_tension(2.0e-6, 50.0, 1000.0) == pytest.approx(0.3, rel=1e-14, abs=0)
    assert pt.anchor_inertia_coefficient(0.02, 1000.0, 10.0, 20.0) == pytest.approx(
        0.02 * 1000.0 * 10.0 / 400.0, rel=1e-14
    )
    assert pt.minimum_anchor_parameter(0.02, 3.0e-5, 1.3e-6) == pytest.approx(
        2 * 0.02 * 3.0e-5 / (3 * 1.3e-6), rel=1e-14
    )
    assert pt.roll_restoring_factor(10.0, 1000.0, 1010.0) == pytest.approx(
        1 + 10.0 / (3 * 1010.0 + 1000.0), rel=1e-14
    )


# --- Mathieu-Hill ---------------------------------------------------------------------------------


def test_floquet_trace_matches_a_high_order_integration():
    def trace(w, eps):
        def rhs(t, y):
            k = w * w * (1 + eps * math.cos(t))
            return [y[1], -k * y[0], y[3], -k * y[2]]

        end = integrate.solve_ivp(
            rhs, (0.0, 2 * math.pi), [1.0, 0.0, 0.0, 1.0], method="DOP853", rtol=1e-12, atol=1e-13
        ).y[:, -1]
        return end[0] + end[3]

    w = np.array([0.3, 0.52, 0.9])
    got = pt.floquet_traces(w, 0.4)
    expected = [trace(v, 0.4) for v in w]
    assert got == pytest.approx(expected, abs=1e-9)
    # without the pumping the trace is 2 cos(2 pi w)
    assert pt.floquet_traces(w, 0.0) == pytest.approx(2 * np.cos(2 * np.pi * w), abs=1e-9)


def test_instability_band_refuses_bands_at_the_scan_edges():
    with pytest.raises(SolverError, match=r"Mathieu band for eps = 0\.2 is not inside"):
        pt.instability_band(0.2, 0.5, 0.7)  # the band starts below 0.5
    with pytest.raises(SolverError, match=r"Mathieu band for eps = 0\.2 is not inside"):
        pt.instability_band(0.2, 0.3, 0.5)  # and ends above it
    with pytest.raises(
        SolverError, match=r"no Mathieu instability in omega_y/Omega \[0\.6, 0\.9\]"
    ):
        pt.instability_band(0.2, 0.6, 0.9)


def test_second_band_edges_solve_the_perturbation_equations():
    # a = 4 w^2 and a = 4 + c (eps a / 2)^2 with c = -1/12 (lower edge) and 5/12 (upper edge)
    eps = 0.3
    low, high = pt.mathieu_band_perturbation(eps, 2)
    for w, c in ((low, -1 / 12), (high, 5 / 12)):
        a = 4 * w * w
        assert a - 4 - c * (eps * a / 2) ** 2 == pytest.approx(0.0, abs=1e-12)
    assert pt.mathieu_band_perturbation(eps, 1) == pytest.approx(
        (0.5 / math.sqrt(1 + eps / 2), 0.5 / math.sqrt(1 - eps / 2)), rel=1e-14
    )
    with pytest.raises(ValueError, match=r"^order must be 1 or 2$"):
        pt.mathieu_band_perturbation(eps, 3)


# --- Appendix E -----------------------------------------------------------------------------------


def test_cable_system_parameters_are_checked():
    for alpha, beta in ((0.0, 2.0), (-1.0, 2.0), (1.0, 1.0), (1.0, 0.5)):
        with pytest.raises(ValueError, match="need alpha > 0 and beta > 1"):
            dyn.CableSystem(alpha, beta)


def test_pitch_modes_at_a_double_root_and_a_negative_discriminant():
    # (1 + alpha beta)^2 = 4 alpha at alpha = beta = 1: both modes at 1.5 beta (s) = 3
    assert dyn.pitch_mode_frequencies(1.0, 1.0) == pytest.approx((3.0, 3.0), abs=1e-12)
    with pytest.raises(SolverError, match=r"Eq E-6 discriminant negative for alpha = 1\.0"):
        dyn.pitch_mode_frequencies(1.0, 0.1)


# --- Appendix F -----------------------------------------------------------------------------------


def test_characteristic_polynomial_clears_the_loop_equation():
    inertia, gain, corner, damping = 2.0, 3.0, 0.7, 0.4
    rolloff, mode = (5.0, 9.0), (0.5, 4.0, 0.05)
    coefficients = dyn.characteristic_polynomial(inertia, gain, corner, damping, rolloff, mode)
    for p in (0.7 + 1.3j, -0.2 + 0.4j, 2.0):
        feedback = gain * (p * p + corner * damping * p + corner**2) / p
        feedback /= (1 + p / rolloff[0]) * (1 + p / rolloff[1])
        modal = mode[0] * (p * p + mode[2] * mode[1] * p + mode[1] ** 2)
        impedance = 1 / (inertia * p * p) + 1 / modal
        cleared = p * (1 + p / rolloff[0]) * (1 + p / rolloff[1]) * inertia * p * p * modal
        assert np.polyval(coefficients, p) == pytest.approx(
            cleared * (1 + feedback * impedance), rel=1e-12
        )


@pytest.mark.parametrize(
    "rolloff, mode",
    [(None, None), ((5.0, 9.0), None), (None, (0.5, 4.0, 0.05)), ((5.0, 9.0), (0.5, 4.0, 0.05))],
)
def test_the_loop_is_affine_in_the_gain(rolloff, mode):
    fixed, per_gain = dyn.closed_loop_parts(2.0, 0.7, 0.4, rolloff, mode)
    for gain in (0.0, 1.0, 3.7):
        direct = dyn.characteristic_polynomial(2.0, gain, 0.7, 0.4, rolloff, mode)
        assert direct == pytest.approx(fixed + gain * per_gain, rel=1e-14, abs=0.0)
    assert per_gain[-1] == pytest.approx(
        0.7**2 * (1.0 if mode is None else mode[0] * mode[1] ** 2), rel=1e-14, abs=0.0
    )


def test_batched_stability_agrees_with_the_roots_one_by_one():
    rng = np.random.default_rng(7)
    rows = rng.normal(size=(400, 6))
    rows[:, 0] = np.abs(rows[:, 0]) + 0.1
    rows[:50, 1:] = np.abs(rows[:50, 1:])  # positive coefficients: some of these are stable
    rows[50:60] = [1.0, 5.0, 10.0, 10.0, 5.0, 1.0]  # (p + 1)^5, stable
    expected = [dyn.is_stable(r) for r in rows]
    assert 10 <= sum(expected) < len(rows)
    assert dyn.all_roots_stable(rows).tolist() == expected
    assert dyn.all_roots_stable(np.array([1.0, 1.0, 0.0])).tolist() == [False]
    with pytest.raises(ValueError, match=r"^all_roots_stable needs nonzero leading coefficients$"):
        dyn.all_roots_stable(np.array([[0.0, 1.0, 1.0]]))


def test_marginal_roots_are_not_stable():
    assert not dyn.is_stable(np.array([1.0, 0.0]))
    assert not dyn.is_stable(np.array([1.0, 1.0, 0.0]))
    assert dyn.is_stable(np.array([1.0, 1.0, 1.0]))


def test_loop_gain_and_peak_error_from_the_polynomial():
    inertia, gain, corner, damping = 1.0, 5.0, 1.5, 0.5
    mode = (1.0, 3.0, 0.05)
    exact, approx = dyn.loop_gain_peak(inertia, gain, corner, damping, mode)
    p = 1j * mode[1]
    # F Z = (closed loop polynomial) / (p . I p^2 . I_i q(p)) - 1
    modal = mode[0] * (p * p + mode[2] * mode[1] * p + mode[1] ** 2)
    poly = np.polyval(dyn.characteristic_polynomial(inertia, gain, corner, damping, mode=mode), p)
    assert exact == pytest.approx(abs(poly / (p * inertia * p * p * modal) - 1), rel=1e-12, abs=0)
    assert approx == pytest.approx(gain / (mode[0] * mode[2] * mode[1]), rel=1e-14, abs=0)
    # Eq F-6 at p = i w0: |p / (I p^3 + A (p^2 + w0 g p + w0^2))| = 1 / (w0 |A g - I w0|)
    exact, approx = dyn.peak_error(inertia, gain, corner, damping)
    assert exact == pytest.approx(
        1 / (corner * abs(gain * damping - inertia * corner)), rel=1e-12, abs=0
    )
    assert approx == pytest.approx(1 / (gain * corner * damping), rel=1e-14, abs=0)


def test_stable_gain_range_edges_from_routh_hurwitz():
    # without roll-off the cubic I p^3 + A p^2 + A w0 g p + A w0^2 needs A > I w0 / g (Eq F-7)
    low, high = dyn.stable_gain_range(2.0, 1.0e3, 0.5)
    assert low == pytest.approx(4.0e3, rel=1e-9, abs=0) and math.isinf(high)
    # lower edge in the first scan interval, and below the scan (then reported as zero)
    g = 1 / (1e-6 * 10**0.025)
    assert dyn.stable_gain_range(1.0, 1.0, g)[0] == pytest.approx(1 / g, rel=1e-9, abs=0)
    assert dyn.stable_gain_range(1.0, 1.0, 1e7)[0] == 0.0
    # with roll-off the loop is a quintic: its upper gain edge by the Routh array
    inertia, corner, damping, (w1, w2) = 1.0, 1.0, 0.5, (30.0, 50.0)

    def routh_stable(a):
        coefficients = [inertia / (w1 * w2), inertia * (1 / w1 + 1 / w2), inertia]
        coefficients += [a, a * corner * damping, a * corner**2]
        rows = [coefficients[0::2], coefficients[1::2]]
        while len(rows) < len(coefficients):
            top, below = rows[-2], rows[-1] + [0.0] * (len(rows[-2]) - len(rows[-1]))
            rows.append(
                [
                    (below[0] * top[j + 1] - top[0] * below[j + 1]) / below[0]
                    for j in range(len(top) - 1)
                ]
                or [0.0]
            )
        return all(row[0] > 0 for row in rows)

    lo, hi = 10.0, 1.0e4
    assert routh_stable(lo) and not routh_stable(hi)
    for _ in range(80):
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if routh_stable(mid) else (lo, mid)
    assert dyn.stable_gain_range(inertia, corner, damping, (w1, w2))[1] == pytest.approx(
        lo, rel=1e-9
    )
    assert dyn.upper_gain_bound(2.0, (3.0, 5.0)) == 16.0
    with pytest.raises(SolverError, match=r"no stabilising gain for I = 1.0, w0 = 3.0, g = -0.5"):
        dyn.stable_gain_range(1.0, 3.0, -0.5)
