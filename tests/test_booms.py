"""Flatley's booms (seed 001): the elastica library against the note and against analytic limits."""

import math
from dataclasses import replace
from functools import cache
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from lss import booms, booms_study
from lss.booms_stability import chain_equilibrium, gyroscopic_exponents, gyroscopic_stability
from lss.errors import SolverError
from lss.units import to_si
from tests.published import published

ROOT = Path(__file__).resolve().parents[1]
PUB = published("booms")
FT_PER_M = to_si(1.0, "m", "ft")


@cache
def cfg():
    with open(ROOT / "config" / "config.yaml", encoding="utf-8") as handle:
        return yaml.safe_load(handle)["booms"]


@cache
def design() -> booms_study.Design:
    c = cfg()
    boom = booms.Boom(
        length_m=to_si(c["length_ft"], "ft", "m"),
        bending_stiffness_n_m2=to_si(c["bending_stiffness_lbf_ft2"], "lbf*ft**2", "N*m**2"),
        mass_per_length_kg_per_m=to_si(c["weight_per_length_lbf_per_ft"], "lbf/ft", "N/m")
        / c["standard_gravity_m_per_s2"],
        diameter_m=to_si(c["tube_diameter_in"], "inch", "m"),
        thermal_expansion_per_k=to_si(c["thermal_expansion_per_degf"], "1/delta_degF", "1/K"),
    )
    return booms_study.Design(
        boom=boom,
        half_angle_rad=math.radians(c["v_half_angle_deg"]),
        altitude_m=to_si(c["altitude_km"], "km", "m"),
        earth_radius_m=to_si(c["earth_radius_km"], "km", "m"),
        surface_gravity_m_s2=to_si(c["earth_surface_gravity_km_per_s2"], "km/s**2", "m/s**2"),
        solar_pressure_pa=to_si(c["solar_pressure_lbf_per_ft2"], "lbf/ft**2", "Pa"),
    )


def case(name: str) -> booms_study.SunCase:
    spec = cfg()["cases"][name]
    return booms_study.SunCase(
        name,
        spec["solar_effects"],
        math.radians(spec["sun_angle_deg"]),
        to_si(spec["delta_t_max_degf"], "delta_degF", "K"),
    )


def env(name: str) -> booms.Environment:
    return booms_study.environment(design(), case(name))


SETTINGS = booms_study.SolverSettings()


@cache
def solved(name: str) -> booms_study.CaseResult:
    return booms_study.solve_case(design(), case(name), SETTINGS)


@pytest.fixture(autouse=True, scope="module")
def _solve_afresh_in_each_session():
    """Drop the cached solutions when this module starts.

    A process that runs the tests more than once (mutmut forks every mutant from the process
    that ran the suite first) would otherwise keep solutions from an earlier run, and a change
    to the library would go unseen.
    """
    solved.cache_clear()
    yield


def theta1():
    return design().half_angle_rad


def close_to_printed(value, key, rel=None):
    row = PUB[key]
    tol = rel if rel is not None else (row["tol"] or 0.0)
    digits = row["published"].lower().split("e")[0]
    decimals = len(digits.split(".")[1]) if "." in digits else 0
    exponent = int(row["published"].lower().split("e")[1]) if "e" in row["published"].lower() else 0
    half_unit = 0.5 * 10.0 ** (exponent - decimals)
    assert abs(value - row["value"]) <= max(half_unit, tol * abs(row["value"])), (key, value)


# --- Appendix A ------------------------------------------------------------------------------


def test_orbit_rate_of_eq_a9_matches_the_note():
    close_to_printed(design().orbit_rate_rad_s ** 2, "booms_omega_sq")


def test_linear_constants_and_terms_match_appendix_a():
    lin = booms.linear_tip(design().boom, env("b"), theta1())
    close_to_printed(to_si(lin.solar_load_n_per_m, "N/m", "lbf/ft"), "booms_A")
    close_to_printed(to_si(lin.gravity_load_gradient_n_per_m2, "N/m**2", "lbf/ft**2"), "booms_B")
    close_to_printed(to_si(lin.thermal_curvature_per_m, "1/m", "1/ft"), "booms_C")
    close_to_printed(lin.solar_term_m * FT_PER_M, "booms_lin_sp")
    # unrounded constants: within the note's three-digit rounding of B and C (0.5 %)
    close_to_printed(lin.gravity_term_m * FT_PER_M, "booms_lin_gg", rel=0.005)
    close_to_printed(lin.thermal_term_m * FT_PER_M, "booms_lin_th", rel=0.005)


def test_eq_a8_from_the_constants_is_linear_tip():
    lin = booms.linear_tip(design().boom, env("b"), theta1())
    again = booms.linear_tip_from_constants(
        design().boom,
        lin.solar_load_n_per_m,
        lin.gravity_load_gradient_n_per_m2,
        lin.thermal_curvature_per_m,
    )
    assert again == lin


def test_the_notes_rounded_constants_give_its_printed_terms():
    c = cfg()
    boom = design().boom
    a, b, cc = (PUB[k]["value"] for k in ("booms_A", "booms_B", "booms_C"))
    note = booms.linear_tip_from_constants(
        boom, to_si(a, "lbf/ft", "N/m"), to_si(b, "lbf/ft**2", "N/m**2"), to_si(cc, "1/ft", "1/m")
    )
    # Eq A8 written out in the note's units with its printed constants
    length, ei = c["length_ft"], c["bending_stiffness_lbf_ft2"]
    assert note.solar_term_m * FT_PER_M == pytest.approx(-a * length**4 / (8 * ei), rel=1e-12)
    assert note.gravity_term_m * FT_PER_M == pytest.approx(
        -11 * b * length**5 / (120 * ei), rel=1e-12
    )
    assert note.thermal_term_m * FT_PER_M == pytest.approx(-cc * length**2 / 2, rel=1e-12)
    close_to_printed(note.solar_term_m * FT_PER_M, "booms_lin_sp", rel=0.0)
    close_to_printed(note.gravity_term_m * FT_PER_M, "booms_lin_gg", rel=0.0)
    close_to_printed(note.thermal_term_m * FT_PER_M, "booms_lin_th", rel=0.0)
    # the printed total is the magnitude of the negative sum
    assert note.total_m < 0.0
    close_to_printed(-note.total_m * FT_PER_M, "booms_lin_total", rel=0.0)


def test_printed_linear_total_has_lost_its_sign():
    lin = booms.linear_tip(design().boom, env("b"), theta1())
    total_ft = lin.total_m * FT_PER_M
    assert total_ft < 0.0
    assert (
        abs(-total_ft - PUB["booms_lin_total"]["value"]) < 1.0e-3 * PUB["booms_lin_total"]["value"]
    )


def test_linear_profile_ends_at_eq_a8():
    lin = booms.linear_tip(design().boom, env("b"), theta1())
    eta = booms.linear_profile_m(design().boom, lin, np.array([0.0, design().boom.length_m]))
    assert eta[0] == 0.0
    assert eta[1] == pytest.approx(lin.total_m, rel=1.0e-12)


def test_linear_answer_is_about_twice_the_elastica():
    lin = booms.linear_tip(design().boom, env("b"), theta1())
    exact = solved("b").solutions[1].tip_deflection_m()[0]
    assert round(lin.total_m / exact) == PUB["booms_lin_ratio"]["value"]


def test_elastica_tends_to_the_linear_answer_as_loads_vanish():
    for factor, bound in ((1.0e-3, 2.0e-3), (1.0e-2, 2.0e-2)):
        e = booms.scaled_loads(env("b"), factor)
        exact = booms.solve_boom(design().boom, e, theta1()).tip_deflection_m()[0]
        lin = booms.linear_tip(design().boom, e, theta1()).total_m
        assert abs(lin / exact - 1.0) < bound


# --- analytic limits of the elastica ---------------------------------------------------------


def test_radial_boom_stays_straight_with_the_tension_of_the_gradient():
    e = env("a")
    sol = booms.solve_boom(design().boom, e, 0.0)
    rho, w2, length = (
        design().boom.mass_per_length_kg_per_m,
        e.orbit_rate_rad_s**2,
        design().boom.length_m,
    )
    assert np.max(np.abs(sol.theta_rad)) < 1.0e-12
    assert sol.tension_n[0] == pytest.approx(1.5 * rho * w2 * length**2, rel=1.0e-9)
    assert sol.tip[0] == pytest.approx(length, rel=1.0e-12)


def test_root_tension_stays_below_the_notes_upper_limit():
    e = env("a")
    bound = 1.5 * design().boom.mass_per_length_kg_per_m * e.orbit_rate_rad_s**2
    bound *= design().boom.length_m ** 2
    for name in ("a", "c", "e"):
        for sol in solved(name).solutions.values():
            assert 0.0 < sol.tension_n[0] < bound


def test_thermal_bending_alone_follows_the_closed_form():
    # Without loads M = 0 and d(alpha - theta)/ds = k sin(alpha - theta): tan(phi/2) ~ e^{ks}.
    e = replace(env("b"), orbit_rate_rad_s=0.0, solar_pressure_pa=0.0)
    sol = booms.solve_boom(design().boom, e, theta1())
    b = design().boom
    k = b.thermal_expansion_per_k * e.delta_t_max_k / b.diameter_m
    phi0 = e.sun_angle_rad - theta1()
    phi_tip = 2.0 * math.atan(math.tan(phi0 / 2.0) * math.exp(k * b.length_m))
    assert sol.theta_rad[-1] == pytest.approx(e.sun_angle_rad - phi_tip, abs=1.0e-8)
    assert np.max(np.abs(sol.moment_n_m)) < 1.0e-12


def test_shooting_agrees_with_collocation():
    for name in ("b", "e"):
        sol = solved(name).solutions[1]
        shot = booms.shoot_boom(design().boom, env(name), theta1(), continuation_steps=2)
        assert math.dist(sol.tip, shot.tip) < 1.0e-6
        assert shot.root_loads == pytest.approx(sol.root_loads, rel=1.0e-6)


def test_exact_field_is_within_a_hundredth_of_a_foot_of_eq_20():
    e = replace(env("a"), field="exact")
    exact = booms.solve_boom(design().boom, e, theta1())
    assert math.dist(exact.tip, solved("a").solutions[1].tip) * FT_PER_M < 1.0e-2


def test_solver_failure_raises_solver_error_naming_the_inputs():
    with pytest.raises(SolverError, match=r"theta0=22\.5 deg"):
        booms.solve_boom(design().boom, env("b"), theta1(), max_nodes=50, tolerance=1.0e-12)


# --- the array: Table 1, symmetry and the note's statements ----------------------------------


def test_table1_substitutions_give_the_directly_solved_booms():
    for name in ("b", "d"):
        res = solved(name)
        gap = booms_study.table1_discrepancy_m(design(), case(name), res, SETTINGS)
        assert gap < 1.0e-6


@settings(max_examples=8, deadline=None)
@given(
    theta0=st.floats(min_value=0.1, max_value=0.7),
    alpha=st.floats(min_value=-math.pi, max_value=math.pi),
)
def test_mirror_image_in_the_x_axis_solves_the_mirrored_problem(theta0, alpha):
    e = replace(env("c"), sun_angle_rad=alpha)
    sol = booms.solve_boom(design().boom, e, theta0)
    mirror = booms.solve_boom(design().boom, replace(e, sun_angle_rad=-alpha), -theta0)
    assert mirror.tip[0] == pytest.approx(sol.tip[0], abs=1.0e-6)
    assert mirror.tip[1] == pytest.approx(-sol.tip[1], abs=1.0e-6)


def test_gravity_gradient_closes_both_vs_symmetrically():
    geo = solved("a").geometry
    assert geo.upper_half_angle_rad < design().half_angle_rad
    assert geo.upper_half_angle_rad == pytest.approx(geo.lower_half_angle_rad, abs=1.0e-9)
    assert abs(geo.misalignment_rad) < 1.0e-9


def test_sun_on_the_outward_vertical_opens_the_upper_and_closes_the_lower_v():
    a, d = solved("a").geometry, solved("d").geometry
    assert d.upper_half_angle_rad > a.upper_half_angle_rad
    assert d.lower_half_angle_rad < a.lower_half_angle_rad
    assert booms_study.mirror_asymmetry_m(solved("d"), "x") < 1.0e-6
    assert abs(d.misalignment_rad) < 1.0e-9


def test_sun_on_the_y_axis_rotates_the_vs_by_a_few_degrees_and_keeps_their_shape():
    a, b = solved("a").geometry, solved("b").geometry
    assert 1.0 < abs(math.degrees(b.upper_axis_rad)) < 10.0
    assert b.upper_half_angle_rad == pytest.approx(a.upper_half_angle_rad, abs=math.radians(0.1))
    assert booms_study.mirror_asymmetry_m(solved("b"), "y") < 1.0e-6


def test_about_150_feet_is_an_overstatement_reached_only_at_a_lower_orbit():
    """'About 150 feet' is the tip deflection rounded to the statement's step (50 ft) from above:
    the elastica lies in the lower half of that step. The orbit where it reaches 150 ft is
    lower than the linear r^-3 scaling of the gravity-gradient load predicts, because the
    elastica stiffens as it bends. The root search stops within 1 m of altitude, which moves the
    tip by about 3/r (3e-7) of itself."""
    tip = abs(solved("a").solutions[1].tip_deflection_m()[0]) * FT_PER_M
    stated = PUB["booms_a_tip"]["value"]
    assert stated - cfg()["statement_round_step_ft"] / 2 <= tip < stated
    altitude = booms_study.altitude_for_deflection(
        design(), case("a"), 1, stated / FT_PER_M, (3.0e6, 6.0e6), SETTINGS
    )
    radius = design().earth_radius_m
    load_ratio = ((radius + design().altitude_m) / (radius + altitude)) ** 3
    assert stated / tip < load_ratio
    linear = booms_study.tip_readings_m(design(), case("a"), 1, SETTINGS)[
        "linear analysis (App. A)"
    ]
    assert linear * FT_PER_M > stated  # the linear analysis overshoots even the round figure
    lower = replace(design(), altitude_m=altitude)
    reached = abs(
        booms_study.solve_case(lower, case("a"), SETTINGS).solutions[1].tip_deflection_m()[0]
    )
    assert reached * FT_PER_M == pytest.approx(stated, rel=1e-6, abs=0.0)  # the root is one


# --- the discrete model and stability --------------------------------------------------------


def test_chain_model_converges_to_the_elastica_at_first_order():
    sol = solved("c").solutions[1]
    coarse = chain_equilibrium(design().boom, env("c"), theta1(), 40)
    fine = chain_equilibrium(design().boom, env("c"), theta1(), 80, guess=sol)
    gap_coarse, gap_fine = math.dist(coarse.tip, sol.tip), math.dist(fine.tip, sol.tip)
    assert 1.7 < gap_coarse / gap_fine < 2.3
    extrap = [2.0 * f - c for f, c in zip(fine.tip, coarse.tip, strict=True)]
    assert math.dist(extrap, sol.tip) < 0.05 * gap_fine


def test_unloaded_chain_vibrates_at_the_cantilever_frequency():
    b = design().boom
    e = replace(env("a"), orbit_rate_rad_s=1.0e-6 * env("a").orbit_rate_rad_s)
    chain = chain_equilibrium(b, e, theta1(), 80)
    omega1 = chain.lowest_frequency_ratio * e.orbit_rate_rad_s
    cantilever = 1.8751040687**2 * math.sqrt(
        b.bending_stiffness_n_m2 / (b.mass_per_length_kg_per_m * b.length_m**4)
    )
    assert omega1 == pytest.approx(cantilever, rel=2.0e-2)


def test_design_equilibria_are_stable():
    for name in ("a", "c", "e"):
        chain = chain_equilibrium(
            design().boom, env(name), theta1(), 40, guess=solved(name).solutions[1]
        )
        assert chain.stable
        assert chain.lowest_frequency_ratio > 1.0


def test_coriolis_leaves_conservative_motions_purely_oscillatory():
    chain = chain_equilibrium(design().boom, env("a"), theta1(), 40, guess=solved("a").solutions[1])
    exponents = gyroscopic_exponents(design().boom, env("a"), theta1(), chain)
    assert np.max(np.abs(exponents.real)) < 1.0e-6 * np.max(np.abs(exponents.imag))
    lowest = np.min(exponents.imag[exponents.imag > 0])
    assert lowest == pytest.approx(chain.lowest_frequency_ratio, rel=1.0e-2)


def test_sun_loads_with_coriolis_grow_only_slowly():
    chain = chain_equilibrium(design().boom, env("e"), theta1(), 40, guess=solved("e").solutions[1])
    gyro = gyroscopic_stability(design().boom, env("e"), theta1(), chain)
    assert 0.0 < gyro.max_growth_ratio < 1.0e-2
    assert gyro.damping_ratio_needed < 1.0e-3


@pytest.mark.parametrize("exact", [False, True])
def test_the_collocation_jacobians_are_the_derivatives_of_the_equations(exact):
    """solve_bvp is given d(rhs)/d(state) and the boundary conditions' Jacobians instead of
    estimating them: both agree with central differences, in the linear and the exact field,
    on either side of the Sun's zero (where |sin| turns)."""
    from lss.booms import _bc_jacobian, _rhs, _rhs_jacobian, _Scaled

    p = _Scaled(gravity=2.3, solar=0.7, thermal=0.4, orbit_radius=50.0, alpha=0.6, exact=exact)
    rng = np.random.default_rng(7)
    state = rng.normal(scale=0.5, size=(6, 9))
    state[0, :2] = [0.6 - 0.05, 0.6 + 0.05]  # sun = sin(alpha - theta) of either sign
    jac = _rhs_jacobian(p, state)
    assert jac.shape == (6, 6, 9)
    h = 1e-6
    for k in range(6):
        step = np.zeros_like(state)
        step[k] = h
        numeric = (_rhs(p, state + step) - _rhs(p, state - step)) / (2 * h)
        assert jac[:, k] == pytest.approx(numeric, abs=1e-8), f"column {k}"
    start, end = rng.normal(size=6), rng.normal(size=6)
    theta0 = 0.3

    def bc(a, b):
        return np.array([a[0] - theta0, a[4], a[5], b[1], b[2], b[3]])

    d_start, d_end = _bc_jacobian(start, end)
    for k in range(6):
        unit = np.eye(6)[k]
        assert d_start[:, k] == pytest.approx(bc(start + unit, end) - bc(start, end))
        assert d_end[:, k] == pytest.approx(bc(start, end + unit) - bc(start, end))


def test_the_collocation_solver_is_given_the_exact_jacobians(monkeypatch):
    """solve_boom hands solve_bvp the Jacobians (without them it still converges, by finite
    differences, only slower: so only a look at the call can tell)."""
    from lss.booms import _bc_jacobian, _rhs_jacobian

    calls = []
    real = booms.solve_bvp

    def recording(fun, bc, x, y, **kwargs):
        calls.append(kwargs)
        return real(fun, bc, x, y, **kwargs)

    monkeypatch.setattr(booms, "solve_bvp", recording)
    e = env("b")
    booms.solve_boom(design().boom, e, theta1(), continuation_steps=1)
    assert len(calls) == 1
    sigma = np.linspace(0.0, 1.0, 5)
    state = booms._straight(theta1(), sigma) + 0.01
    params = booms._scaled(design().boom, e, 1.0)
    assert np.array_equal(calls[0]["fun_jac"](sigma, state), _rhs_jacobian(params, state))
    assert calls[0]["bc_jac"] is _bc_jacobian


def test_tip_readings_of_case_a():
    readings = booms_study.tip_readings_m(design(), case("a"), 1, SETTINGS)
    normal = abs(solved("a").solutions[1].tip_deflection_m()[0])
    assert readings["elastica, normal"] == pytest.approx(normal, rel=1e-6, abs=0.0)
    assert readings["elastica, whole displacement"] > readings["elastica, normal"]
    # the linear analysis drops the tension stiffening: it overstates the deflection
    assert readings["linear analysis (App. A)"] > 1.5 * readings["elastica, normal"]


def test_tip_readings_agree_in_the_small_load_limit():
    # altitude 100 times the design's: gravity-gradient loads ~1e-5 of it, so the linear
    # analysis is exact to that order and every reading tends to it
    far = replace(design(), altitude_m=100 * design().altitude_m)
    readings = booms_study.tip_readings_m(far, case("a"), 1, SETTINGS)
    linear = readings["linear analysis (App. A)"]
    assert linear > 0.0
    for key, value in readings.items():
        assert value == pytest.approx(linear, rel=1e-3, abs=0.0), key


def test_no_reading_of_case_a_gives_the_quoted_figure():
    readings = booms_study.tip_readings_m(design(), case("a"), 1, SETTINGS)
    quoted = PUB["booms_a_tip"]["value"]
    gaps = [value * FT_PER_M - quoted for value in readings.values()]
    # none rounds to "150" ...
    assert all(abs(gap) > 0.5 for gap in gaps)
    # ... but the nearest lies within half the round figure's step, which the entry explains
    assert min(abs(gap) for gap in gaps) <= cfg()["statement_round_step_ft"] / 2
