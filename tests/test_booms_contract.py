"""lss.booms: small, exact checks of the elastica solvers, the array helpers and Appendix A.

Fast by design (the mutation run executes them for every mutant). The inputs are a boom in SI
close to the RAE boom of seed 001, written here, not read from the configuration; every expected
value is a closed form, an equilibrium of the whole boom, or a hand calculation.
"""

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy import integrate

from lss import booms
from lss.errors import SolverError
from tests.designs import RAE_BOOM, RAE_ORBIT, RAE_THETA0

BOOM, ORBIT, THETA0 = RAE_BOOM, RAE_ORBIT, RAE_THETA0

# A stiffer boom in a field whose centre is only three boom lengths away: the tidal load of
# Eq 16 then differs from its expansion (Eq 20) at first order, not at the 1e-5 level.
STIFF = replace(BOOM, bending_stiffness_n_m2=400.0, mass_per_length_kg_per_m=0.05)
NEAR = booms.Environment(
    orbit_rate_rad_s=7.5e-4,
    orbit_radius_m=3.0 * 228.6,
    solar_pressure_pa=0.0,
    delta_t_max_k=0.0,
    sun_angle_rad=0.0,
    field="exact",
)


def _tidal_load(env, x, y, rho):
    """rho omega^2 (1 - R0^3/R^3) R, with R measured from the Earth's centre (Eq 16)."""
    rx, ry = env.orbit_radius_m + x, y
    factor = 1.0 - (env.orbit_radius_m / np.hypot(rx, ry)) ** 3
    return rho * env.orbit_rate_rad_s**2 * factor * rx, rho * env.orbit_rate_rad_s**2 * factor * ry


def _root_force(sol):
    """The force that the hub exerts on the boom, from the root tension and shear."""
    _, shear, tension = sol.root_loads
    c, s = math.cos(sol.theta0_rad), math.sin(sol.theta0_rad)
    # internal force tau t + V n with t = (cos, sin), n = (sin, -cos)
    return tension * c + shear * s, tension * s - shear * c


# --- closed forms and equilibrium of the whole boom -------------------------------------------


def test_radial_boom_in_the_exact_field_carries_the_integrated_tidal_tension():
    # T(0) = int_R0^{R0+l} rho w^2 (R - R0^3/R^2) dR = rho w^2 l^2 (1/2 + R0/(R0 + l))
    sol = booms.solve_boom(STIFF, NEAR, 0.0)
    r0, length = NEAR.orbit_radius_m, STIFF.length_m
    expected = (
        STIFF.mass_per_length_kg_per_m
        * NEAR.orbit_rate_rad_s**2
        * length**2
        * (0.5 + r0 / (r0 + length))
    )
    assert sol.tension_n[0] == pytest.approx(expected, rel=1.0e-9, abs=0)
    assert np.max(np.abs(sol.theta_rad)) < 1.0e-12
    # the expanded field (Eq 20) gives 3/2 rho w^2 l^2, a quarter more here
    linear = booms.solve_boom(STIFF, replace(NEAR, field="linear"), 0.0)
    assert linear.tension_n[0] / sol.tension_n[0] == pytest.approx(
        1.5 / (0.5 + 0.75), rel=1e-9, abs=0
    )


@pytest.mark.parametrize("theta0", [0.4, math.pi / 2, 2.5])
def test_root_reaction_balances_the_tidal_load_on_the_deflected_boom(theta0):
    # Sum of forces on the free boom: the root force equals the load integrated along the
    # solved shape, with the load evaluated here from Eq 16 at the solved points.
    sol = booms.solve_boom(STIFF, NEAR, theta0)
    fx, fy = _tidal_load(NEAR, sol.x_m, sol.y_m, STIFF.mass_per_length_kg_per_m)
    applied = integrate.simpson(fx, x=sol.s_m), integrate.simpson(fy, x=sol.s_m)
    root = _root_force(sol)
    scale = math.hypot(*applied)
    assert abs(root[0] - applied[0]) < 1.0e-7 * scale
    assert abs(root[1] - applied[1]) < 1.0e-7 * scale
    # and the sum of moments about the root: with M' = -V and F' = -f, M(0) = -int r x f ds
    moment = -integrate.simpson(sol.x_m * fy - sol.y_m * fx, x=sol.s_m)
    assert sol.moment_n_m[0] == pytest.approx(moment, rel=1.0e-7, abs=0)
    # and the exact field really bends this boom differently from the expanded one
    linear = booms.solve_boom(STIFF, replace(NEAR, field="linear"), theta0)
    assert math.dist(sol.tip, linear.tip) > 0.5


def test_root_reaction_balances_gravity_gradient_and_solar_pressure():
    # Linear field 3 rho w^2 x along x plus the specular solar load (4/3) p d sin|sin| along n
    env = replace(ORBIT, sun_angle_rad=1.2)
    sol = booms.solve_boom(BOOM, env, THETA0)
    sun = np.sin(env.sun_angle_rad - sol.theta_rad)
    solar = 4.0 / 3.0 * env.solar_pressure_pa * BOOM.diameter_m * sun * np.abs(sun)
    gradient = 3.0 * BOOM.mass_per_length_kg_per_m * env.orbit_rate_rad_s**2 * sol.x_m
    fx = gradient + solar * np.sin(sol.theta_rad)
    fy = -solar * np.cos(sol.theta_rad)
    applied = integrate.simpson(fx, x=sol.s_m), integrate.simpson(fy, x=sol.s_m)
    root = _root_force(sol)
    scale = math.hypot(*applied)
    assert math.dist(root, applied) < 1.0e-6 * scale


def test_linear_answer_holds_for_an_oblique_sun_at_small_loads():
    # Appendix A for the sun at 30 deg (not only the note's 90 deg case): the elastica at a
    # thousandth of the loads tends to the linear answer, term by term in sin(alpha - theta0).
    env = booms.scaled_loads(replace(ORBIT, sun_angle_rad=math.radians(30.0)), 1.0e-3)
    exact = booms.solve_boom(BOOM, env, THETA0).tip_deflection_m()[0]
    lin = booms.linear_tip(BOOM, env, THETA0)
    assert lin.total_m / exact == pytest.approx(1.0, abs=3.0e-3)
    sun = math.sin(math.radians(30.0) - THETA0)
    assert lin.solar_load_n_per_m == pytest.approx(
        4.0 / 3.0 * env.solar_pressure_pa * BOOM.diameter_m * sun * abs(sun), rel=1e-12, abs=0.0
    )


def test_gravity_parameter_by_hand_and_against_the_linear_gravity_term():
    boom = replace(BOOM, length_m=2.0, bending_stiffness_n_m2=4.0, mass_per_length_kg_per_m=5.0)
    env = replace(ORBIT, orbit_rate_rad_s=3.0)
    assert booms.gravity_parameter(boom, env) == pytest.approx(3 * 5 * 9 * 16 / 4, rel=1e-15, abs=0)
    # Eq A8's gravity term -11 B l^5 / (120 EI) with B = 1.5 rho w^2 sin 2 theta0 is
    # -(11/240) lambda l sin 2 theta0 in terms of lambda = 3 rho w^2 l^4 / EI
    lam = booms.gravity_parameter(BOOM, ORBIT)
    lin = booms.linear_tip(BOOM, ORBIT, THETA0)
    expected = -11.0 / 240.0 * lam * BOOM.length_m * math.sin(2 * THETA0)
    assert lin.gravity_term_m == pytest.approx(expected, rel=1e-12, abs=0)


def test_linear_profile_takes_integer_stations_as_lengths():
    boom = replace(BOOM, length_m=7000.0)
    lin = booms.linear_tip(boom, ORBIT, THETA0)
    ints = booms.linear_profile_m(boom, lin, np.array([0, 3500, 7000]))
    floats = booms.linear_profile_m(boom, lin, np.array([0.0, 3500.0, 7000.0]))
    assert ints == pytest.approx(floats, rel=1e-14, abs=0)
    assert ints[-1] == pytest.approx(lin.total_m, rel=1e-12, abs=0)


# --- what a solution reports ------------------------------------------------------------------


def test_collocation_solution_reports_its_method_mesh_and_residuals():
    sol = booms.solve_boom(BOOM, ORBIT, THETA0)
    assert sol.method == "collocation (solve_bvp)"
    assert sol.continuation_steps == 4
    assert sol.nodes == sol.s_m.size > 41
    assert isinstance(sol.nodes, int)
    assert 0.0 < sol.max_residual < 1.0e-8
    assert isinstance(sol.max_residual, float) and isinstance(sol.boundary_residual, float)
    # the boundary residual is that of the six conditions on the returned arrays (scaled)
    length, stiffness = BOOM.length_m, BOOM.bending_stiffness_n_m2
    conditions = [
        sol.theta_rad[0] - THETA0,
        sol.x_m[0] / length,
        sol.y_m[0] / length,
        sol.moment_n_m[-1] * length / stiffness,
        sol.shear_n[-1] * length**2 / stiffness,
        sol.tension_n[-1] * length**2 / stiffness,
    ]
    assert sol.boundary_residual == pytest.approx(np.max(np.abs(conditions)), rel=1e-12, abs=0)
    assert sol.boundary_residual < 1.0e-10
    assert sol.s_m[0] == 0.0 and sol.s_m[-1] == pytest.approx(length, rel=1e-15, abs=0)


def test_one_continuation_step_is_allowed_and_none_is_refused():
    one = booms.solve_boom(BOOM, ORBIT, THETA0, continuation_steps=1)
    assert one.continuation_steps == 1
    assert math.dist(one.tip, booms.solve_boom(BOOM, ORBIT, THETA0).tip) < 1.0e-6
    with pytest.raises(ValueError, match=r"^continuation_steps must be at least 1$"):
        booms.solve_boom(BOOM, ORBIT, THETA0, continuation_steps=0)


def test_the_initial_mesh_has_the_requested_nodes():
    # a loose tolerance is met on the initial mesh itself, which then comes back unchanged
    for nodes in (11, 21):
        sol = booms.solve_boom(BOOM, ORBIT, THETA0, nodes=nodes, tolerance=1.0e-3)
        assert sol.nodes == nodes


def test_a_tight_tolerance_is_met_with_a_mesh_finer_than_scipys_default_limit():
    # solve_bvp stops at 1000 nodes unless told otherwise; 1e-10 needs about 1700 here
    sol = booms.solve_boom(BOOM, ORBIT, THETA0, tolerance=1.0e-10)
    assert sol.nodes > 1000
    assert sol.max_residual < 1.0e-10


def test_a_solution_as_its_own_guess_is_returned_unchanged():
    sol = booms.solve_boom(BOOM, ORBIT, THETA0)
    again = booms.solve_boom(BOOM, ORBIT, THETA0, guess=sol)
    assert again.continuation_steps == 0
    assert again.nodes == sol.nodes
    assert again.s_m == pytest.approx(sol.s_m, abs=1e-12)
    for name in ("theta_rad", "x_m", "y_m"):
        assert getattr(again, name) == pytest.approx(getattr(sol, name), abs=1e-10), name
    for name in ("moment_n_m", "shear_n", "tension_n"):
        scale = np.max(np.abs(getattr(sol, name)))
        assert getattr(again, name) == pytest.approx(getattr(sol, name), abs=1e-8 * scale), name


def test_a_neighbouring_guess_gives_the_cold_solution_of_the_new_root_angle():
    sol = booms.solve_boom(BOOM, ORBIT, THETA0)
    warm = booms.solve_boom(BOOM, ORBIT, THETA0 + 0.01, guess=sol)
    cold = booms.solve_boom(BOOM, ORBIT, THETA0 + 0.01)
    assert warm.theta0_rad == THETA0 + 0.01
    assert warm.theta_rad[0] == pytest.approx(THETA0 + 0.01, abs=1e-12)
    assert math.dist(warm.tip, cold.tip) < 1.0e-8
    assert warm.root_loads == pytest.approx(cold.root_loads, rel=1e-6, abs=0)


def test_shooting_solution_reports_its_method_samples_and_residual():
    shot = booms.shoot_boom(BOOM, ORBIT, THETA0, continuation_steps=2)
    assert shot.method == "shooting (solve_ivp + root)"
    assert shot.theta0_rad == THETA0
    assert shot.continuation_steps == 2
    assert shot.nodes == 201
    assert shot.s_m == pytest.approx(np.linspace(0.0, BOOM.length_m, 201), rel=1e-15, abs=0)
    length, stiffness = BOOM.length_m, BOOM.bending_stiffness_n_m2
    tip = [
        shot.moment_n_m[-1] * length / stiffness,
        shot.shear_n[-1] * length**2 / stiffness,
        shot.tension_n[-1] * length**2 / stiffness,
    ]
    assert shot.boundary_residual == pytest.approx(np.max(np.abs(tip)), rel=1e-12, abs=0)
    assert shot.boundary_residual < 1.0e-9
    assert shot.max_residual == shot.boundary_residual
    assert shot.tip_deflection_m()[0] == pytest.approx(
        booms.solve_boom(BOOM, ORBIT, THETA0).tip_deflection_m()[0], rel=1e-7
    )
    fewer = booms.shoot_boom(BOOM, ORBIT, THETA0, continuation_steps=2, samples=11)
    assert fewer.s_m.size == 11 and fewer.tip == pytest.approx(shot.tip, abs=1e-9)


def test_shooting_failure_names_the_load_factor_it_reached():
    soft = replace(BOOM, bending_stiffness_n_m2=4.13253e-3)
    with pytest.raises(SolverError, match=r"load factor 0\.5 "):
        booms.shoot_boom(soft, ORBIT, THETA0, continuation_steps=2, samples=21)


# --- the array ----------------------------------------------------------------------------------


def test_root_angles_are_the_two_vs_of_figure_19():
    h = 0.3
    roots = booms.root_angles_rad(h)
    assert sorted(roots) == [1, 2, 3, 4]
    directions = {k: (math.cos(a), math.sin(a)) for k, a in roots.items()}
    c, s = math.cos(h), math.sin(h)
    expected = {1: (c, s), 2: (c, -s), 3: (-c, -s), 4: (-c, s)}
    for k in booms.BOOMS:
        assert directions[k] == pytest.approx(expected[k], abs=1e-15), k


def test_direct_array_solves_each_boom_at_its_root_with_the_given_settings():
    env = replace(ORBIT, sun_angle_rad=0.7)
    sols = booms.solve_array(BOOM, env, THETA0, continuation_steps=2)
    roots = booms.root_angles_rad(THETA0)
    assert sorted(sols) == [1, 2, 3, 4]
    for k, sol in sols.items():
        assert sol.theta0_rad == roots[k]
        assert sol.continuation_steps == 2
        single = booms.solve_boom(BOOM, env, roots[k], continuation_steps=2)
        assert sol.tip == single.tip


def test_table1_array_passes_the_solver_settings_on():
    # boom 1 of Table 1 is boom 1 itself: the same solve, with the same settings
    env = replace(ORBIT, sun_angle_rad=0.7)
    shapes = booms.solve_array_table1(BOOM, env, THETA0, tolerance=1.0e-4, nodes=11)
    direct = booms.solve_boom(BOOM, env, THETA0, tolerance=1.0e-4, nodes=11)
    s, x, y = shapes[1]
    assert np.array_equal(s, direct.s_m)
    assert np.array_equal(x, direct.x_m) and np.array_equal(y, direct.y_m)


def _straight(theta0, tip_offset=(0.0, 0.0), length=10.0, n=5):
    """A hand-made Solution: straight to the last point, whose position is then offset."""
    s = np.linspace(0.0, length, n)
    x, y = s * math.cos(theta0), s * math.sin(theta0)
    x[-1] += tip_offset[0]
    y[-1] += tip_offset[1]
    zeros = np.zeros(n)
    return booms.Solution(
        s, zeros + theta0, zeros, zeros, zeros, x, y, theta0, "hand", 0.0, 0.0, n, 0
    )


def test_tip_deflection_resolves_the_tip_offset_along_eta_and_the_boom():
    theta0, eta, axial = 0.3, 0.7, -0.2
    c, s = math.cos(theta0), math.sin(theta0)
    offset = (-s * eta + c * axial, c * eta + s * axial)
    sol = _straight(theta0, offset)
    assert sol.tip_deflection_m() == pytest.approx((eta, axial), abs=1e-13)
    assert sol.chord_angle_rad() == pytest.approx(
        math.atan2(10.0 * s + offset[1], 10.0 * c + offset[0]), abs=1e-15
    )
    assert _straight(-2.0).chord_angle_rad() == pytest.approx(-2.0, abs=1e-15)


def test_v_geometry_of_straight_booms():
    # upper V: bisector 0.2, half angle 0.3; lower V: bisector pi - 0.1, half angle 0.5
    chords = {1: 0.5, 2: -0.1, 3: math.pi - 0.1 + 0.5, 4: math.pi - 0.6}
    geo = booms.v_geometry({k: _straight(a) for k, a in chords.items()})
    assert geo.upper_half_angle_rad == pytest.approx(0.3, abs=1e-14)
    assert geo.upper_axis_rad == pytest.approx(0.2, abs=1e-14)
    assert geo.lower_half_angle_rad == pytest.approx(0.5, abs=1e-14)
    assert geo.lower_axis_rad == pytest.approx(math.pi - 0.1, abs=1e-14)
    assert geo.misalignment_rad == pytest.approx(-0.3, abs=1e-14)
    # lower V turned past the -x axis: its bisector is still reported in [0, 2 pi)
    chords = {1: 0.3, 2: -0.3, 3: math.pi + 0.5, 4: math.pi + 0.1}
    geo = booms.v_geometry({k: _straight(a) for k, a in chords.items()})
    assert geo.lower_half_angle_rad == pytest.approx(0.2, abs=1e-14)
    assert geo.lower_axis_rad == pytest.approx(math.pi + 0.3, abs=1e-14)
    assert geo.misalignment_rad == pytest.approx(0.3, abs=1e-14)
    # the upper V turned past the -x axis too
    chords = {1: math.pi - 0.1, 2: math.pi - 0.5, 3: 0.3, 4: -0.1}
    geo = booms.v_geometry({k: _straight(a) for k, a in chords.items()})
    assert geo.upper_half_angle_rad == pytest.approx(0.2, abs=1e-14)
    assert geo.upper_axis_rad == pytest.approx(math.pi - 0.3, abs=1e-14)
    assert geo.misalignment_rad == pytest.approx(0.4, abs=1e-14)  # 0.1 - (pi - 0.3) - pi + 2 pi


def test_misalignment_is_wrapped_into_a_half_turn_either_way():
    for upper, lower, expected in ((0.0, math.pi, 0.0), (0.0, 2.5 * math.pi, -0.5 * math.pi)):
        geo = booms.VGeometry(0.3, 0.3, upper, lower)
        assert geo.misalignment_rad == pytest.approx(expected, abs=1e-14)
    geo = booms.VGeometry(0.3, 0.3, -0.2, 1.5 * math.pi + 0.1)
    assert geo.misalignment_rad == pytest.approx(0.5 * math.pi + 0.3, abs=1e-14)
