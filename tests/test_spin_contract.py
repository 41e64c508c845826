"""Closed forms, rules and messages of lss.spin pinned by hand (what mutation testing found)."""

import math

import numpy as np
import pytest

from lss import spin as sp
from lss.errors import DesignError, SolverError
from tests.designs import hand_basis

basis = hand_basis


def test_rigid_model_inputs_by_hand():
    b = basis()
    spins = [1e-3, 3e-3]
    got = sp.rigid_model_inputs(spins, b, 250.0, "none", 0.2)
    for k, w in enumerate(spins):
        # m_r = 0: H = sqrt(8 margin/eps k g (w^2 R) L^4 / (E/rho)), L = 125 m
        core = 1.5 / 5.0e-3 * (5.0 / 24.0) * (0.1 / 1.1) * w**2 * 600.0 * 125.0**4 / 7.0e7
        diameter = math.sqrt(8.0 * core)
        tube = 1500.0 * math.pi * diameter * 4.0e-4 * 1000.0
        stick = tube + 800.0
        total = 3.0 * 1.2 * stick
        assert got.spin_rad_s[k] == w
        assert got.cylinder_radius_m[k] == pytest.approx(diameter / 2.0, rel=1e-12)
        assert got.tube_mass_kg[k] == pytest.approx(tube, rel=1e-12)
        assert got.stick_mass_kg[k] == pytest.approx(stick, rel=1e-12)
        assert got.total_mass_kg[k] == pytest.approx(total, rel=1e-12)
        # thin rods of length 2s = 1000 m at R = 600 m
        assert got.inertia_xx_kg_m2[k] == pytest.approx(
            total * (500.0**2 / 3.0 + 600.0**2 / 2.0), rel=1e-12
        )
        assert got.inertia_zz_kg_m2[k] == pytest.approx(total * 600.0**2, rel=1e-12)
    single = sp.rigid_model_inputs(spins, b, 250.0, "single_update", 0.2)
    assert np.all(single.tube_mass_kg > got.tube_mass_kg)  # the elements' load is passed on


def test_integration_step_keeps_whole_quotients_whole():
    # 1 rev/hr: 3600 s / 40 = 90 s; 9 rev/hr: 400 s / 40 = 10 s exactly (a float hair below)
    spins = 2.0 * np.pi / np.array([3600.0, 400.0, 277.0])
    assert sp.integration_step_s(spins, 40).tolist() == [90.0, 10.0, 6.0]
    assert sp.integration_step_s(2.0 * np.pi / 100.0, 3).tolist() == 33.0


def test_budget_rules_and_messages():
    assert sp.precession_budget_deg(1.2, 0.2, "divide") == pytest.approx(1.0, rel=1e-15)
    assert sp.precession_budget_deg(1.0, 0.25, "subtract") == 0.75
    with pytest.raises(DesignError, match=r"unknown budget rule 'halve' \(divide or subtract\)"):
        sp.precession_budget_deg(1.0, 0.2, "halve")
    assert sp.weekly_precession_deg(0.5, 9.0, "random_walk") == 1.5
    with pytest.raises(DesignError, match="unknown extrapolation rule 'cubic'"):
        sp.weekly_precession_deg(0.1, 7.0, "cubic")


def test_selection_takes_the_least_qualifying_rate_in_any_order():
    rates = [5.0, 1.0, 3.0, 2.0]
    weekly = [0.2, 1.5, 0.5, 0.9]  # 3 rev/hr is the least rate at or below 0.8
    got = sp.select_spin_rate(rates, weekly, 0.8, 1.0)
    assert got.spin_rate_rev_per_hr == 3.0
    assert got.index == 2
    assert got.weekly_precession_deg == 0.5
    assert got.budget_deg_per_week == 0.8
    assert got.margin_vs_budget_1 == pytest.approx(0.375, rel=1e-14)  # (0.8 - 0.5) / 0.8
    assert got.margin_vs_requirement_1 == pytest.approx(1.0, rel=1e-14)  # 1 / 0.5 - 1
    # exactly on the budget qualifies
    assert sp.select_spin_rate([1.0, 2.0], [0.9, 0.8], 0.8, 1.0).spin_rate_rev_per_hr == 2.0
    with pytest.raises(
        SolverError,
        match=r"no spin rate in 1\.\.2 rev/hr meets the precession budget 0\.5 deg/week; "
        r"least weekly precession is 0\.8 deg",
    ):
        sp.select_spin_rate([2.0, 1.0], [0.8, 0.9], 0.5, 1.0)


def test_selection_map_by_hand():
    rates = [1.0, 2.0, 3.0]
    weekly = [1.0, 0.6, 0.4]
    grid = sp.selection_map(rates, weekly, [0.5, 0.61, 2.0, 0.1], [0.0, 0.5])
    # weekly (1 + u) <= budget: u = 0 -> 3, 2, 1, none; u = 0.5 -> none, 3, 1, none
    expected = [[3.0, np.nan], [2.0, 3.0], [1.0, 1.0], [np.nan, np.nan]]
    np.testing.assert_array_equal(grid, np.array(expected))
    # exactly on the budget qualifies
    np.testing.assert_array_equal(sp.selection_map([1.0, 2.0], [1.0, 0.5], [0.5], [0.0]), [[2.0]])


def test_rod_and_point_inertia_by_hand():
    # rod of mass 6 from (0,0,-1) to (0,0,1): about x and y m l^2/12 = 6 * 4 / 12 = 2
    np.testing.assert_allclose(
        sp.rod_inertia_kg_m2(6.0, [0, 0, -1], [0, 0, 1]), np.diag([2.0, 2.0, 0.0]), atol=1e-15
    )
    # rod of mass 3 from (1,0,0) to (3,0,0): second moments int x^2 = m (a^2 + ab + b^2)/3 = 13
    np.testing.assert_allclose(
        sp.rod_inertia_kg_m2(3.0, [1, 0, 0], [3, 0, 0]), np.diag([0.0, 13.0, 13.0]), atol=1e-14
    )
    # an oblique rod has products of inertia: -m int x y over the rod from (0,0,0) to (1,2,0)
    oblique = sp.rod_inertia_kg_m2(3.0, [0, 0, 0], [1, 2, 0])
    assert oblique[0, 1] == pytest.approx(-2.0, rel=1e-14)  # -3 * (1*2)/3
    assert oblique[2, 2] == pytest.approx(5.0, rel=1e-14)  # 3 * (1 + 4)/3
    point = sp.point_inertia_kg_m2(2.0, [1.0, 2.0, 0.0])
    np.testing.assert_allclose(point, [[8.0, -4.0, 0.0], [-4.0, 2.0, 0.0], [0.0, 0.0, 10.0]])


def test_implied_torque_and_residuals_by_hand():
    # tan(45 deg) H / day
    assert sp.implied_torque_n_m(45.0, 86400.0, 86400.0) == pytest.approx(1.0, rel=1e-14)
    assert sp.implied_torque_n_m(0.0, 5.0, 1.0) == 0.0
    np.testing.assert_allclose(sp.relative_residuals([1.1, 2.0], [1.0, 4.0]), [0.1, -0.5])


def test_layout_by_hand():
    sticks, members, hinges = sp.triangular_truss_layout(2.0, 3.0, 0.0)
    corners = 2.0 * np.array([[1.0, 0.0], [-0.5, math.sqrt(3) / 2], [-0.5, -math.sqrt(3) / 2]])
    np.testing.assert_allclose(sticks[0], [[2.0, 0.0, -3.0], [2.0, 0.0, 3.0]], atol=1e-15)
    np.testing.assert_allclose(sticks[:, 0, :2], corners, atol=1e-15)
    assert sorted(set(members["cross"][:, 0, 2].round(12))) == [-3.0, 0.0, 3.0]
    assert sorted(set(members["tension"][:, 0, 2].round(12))) == [-1.5, 1.5]
    # cross members join corner i to corner i + 1 in one level
    np.testing.assert_allclose(members["cross"][0, 1, :2], corners[1], atol=1e-15)
    np.testing.assert_allclose(members["cross"][2, 1, :2], corners[0], atol=1e-15)
    # diagonals from a stick's centre hinge to the next stick's end hinges
    np.testing.assert_allclose(members["diagonal"][0], [[2.0, 0.0, 0.0], [*corners[1], -3.0]])
    np.testing.assert_allclose(members["diagonal"][3], [[2.0, 0.0, 0.0], [*corners[1], 3.0]])
    assert hinges.shape == (15, 3)
    np.testing.assert_allclose(hinges[:5, 2], [-3.0, -1.5, 0.0, 1.5, 3.0])
    rotated, _, _ = sp.triangular_truss_layout(2.0, 3.0, math.pi / 2)
    np.testing.assert_allclose(rotated[0, 0], [0.0, 2.0, -3.0], atol=1e-15)


def test_structure_inertia_sums_rods_and_points():
    sticks, _, hinges = sp.triangular_truss_layout(2.0, 3.0, 0.0)
    rods = sp.structure_inertia_kg_m2([sp.MemberGroup("stick", 6.0, sticks)], 0.0, np.zeros((0, 3)))
    # three rods of 6 kg, length 6 m, at radius 2: I_zz = 18 * 4; I_xx = 18 (36/12) + 6 * sum y^2
    assert rods[2, 2] == pytest.approx(72.0, rel=1e-14)
    assert rods[0, 0] == pytest.approx(54.0 + 6.0 * 4.0 * 1.5, rel=1e-14)
    points = sp.structure_inertia_kg_m2([], 0.5, hinges)
    expected = sum(sp.point_inertia_kg_m2(0.5, h) for h in hinges)
    np.testing.assert_allclose(points, expected, rtol=1e-14)
    masses = np.arange(15.0)
    weighted = sp.structure_inertia_kg_m2([], masses, hinges)
    assert weighted[2, 2] == pytest.approx(4.0 * masses.sum(), rel=1e-14)
    assert sp.spin_stability_ratios(np.diag([1.0, 2.0, 4.0])) == (4.0, 2.0)


def test_designed_structure_inertia_by_hand():
    members = {"stick": {"length_m": 6.0, "count": 3, "mass_per_length_kg_per_m": 2.0}}
    total, parts = sp.designed_structure_inertia(members, 2.0, 3.0, 0.5)
    assert set(parts) == {"stick", "joints"}
    assert parts["stick"][2, 2] == pytest.approx(144.0, rel=1e-14)  # 3 rods of 12 kg at R = 2
    # joints: 0.5 * 36 kg = 18 kg over 15 hinges at radius 2
    assert parts["joints"][2, 2] == pytest.approx(18.0 * 4.0, rel=1e-14)
    np.testing.assert_allclose(total, parts["stick"] + parts["joints"])
    with pytest.raises(DesignError, match="member type 'strut' has no place"):
        sp.designed_structure_inertia(
            {**members, "strut": {"length_m": 1.0, "count": 1, "mass_per_length_kg_per_m": 1.0}},
            2.0,
            3.0,
            0.5,
        )
    with pytest.raises(DesignError, match="2 stick members given, the Figure 4-1 layout has 3"):
        sp.designed_structure_inertia({"stick": {**members["stick"], "count": 2}}, 2.0, 3.0, 0.5)
    with pytest.raises(DesignError, match=r"^the structure needs its sticks$"):
        sp.designed_structure_inertia(
            {"cross": {"length_m": 1.0, "count": 9, "mass_per_length_kg_per_m": 1.0}},
            2.0,
            3.0,
            0.5,
        )
