"""Members stage library (seed 000 sec. 4.4): truss columns, cords, geometry, budget."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lss import members as mem
from lss import members_truss as truss
from lss.errors import DesignError, SolverError
from lss.units import rev_per_hr_to_rad_s
from pipeline.scoring import rounds_to_printed
from tests.published import published, value

PUB = published("members")

# Inputs the thesis states (seed 000 sec. 4.4.2, 4.4.3): E, rho, a/l, 15 % joints.
E_PA, RHO, AOL, JOINTS = 110.2e9, 1522.0, 0.0025, 0.15


def spec(load_n, length_m, aol=AOL):
    return truss.TrussColumnSpec(load_n, length_m, aol, E_PA, RHO, JOINTS)


CROSS = spec(value("members", "s442_load_cross"), value("members", "s442_length_cross"))
DIAGONAL = spec(value("members", "s443_load_diagonal"), value("members", "s443_length_diagonal"))


def printed(key, got):
    return rounds_to_printed(got, PUB[key]["published"])


def test_cross_member_reproduces_the_published_design():
    d = truss.design(CROSS, value("members", "s442_bays_cross"), value("members", "s442_phi_cross"))
    assert printed("s442_H_cross", d.longeron_spacing_m)
    assert printed("s442_rl_cross", d.longeron_radius_m * 1e3)
    assert printed("s442_rd_cross", d.diagonal_radius_m * 1e3)
    assert printed("s442_mass_cross", d.mass_kg)


def test_printed_eq_4_2_does_not_reproduce_the_cross_member():
    b, phi = value("members", "s442_bays_cross"), value("members", "s442_phi_cross")
    d = truss.design(CROSS, b, phi, reading="printed")
    assert d.longeron_radius_m * 1e3 > 3 * value("members", "s442_rl_cross")


def test_published_b_are_rounded_integer_optima():
    for sp, sec, kind in ((CROSS, "s442", "cross"), (DIAGONAL, "s443", "diagonal")):
        s = truss.study_member(sp, [30.0, 45.0, 60.0], 5000, 10, (2.0, 85.0))
        assert s.selected_phi_deg == value("members", f"{sec}_phi_{kind}")
        assert s.chosen.bays == value("members", f"{sec}_bays_{kind}")
        assert s.optimum.bays != s.chosen.bays  # the thesis rounded
        assert abs(s.optimum.bays - s.chosen.bays) < 5
        assert s.optimum.mass_kg <= s.chosen.mass_kg < s.optimum.mass_kg * (1 + 1e-4)


def test_minimum_mass_grows_with_phi_as_figures_4_3_and_4_4_show():
    for sp in (CROSS, DIAGONAL):
        s = truss.study_member(sp, [30.0, 45.0, 60.0], 5000, 10, (2.0, 85.0))
        masses = [s.best_mass_by_phi[p] for p in (30.0, 45.0, 60.0)]
        assert masses == sorted(masses) and masses[0] < masses[-1]


def test_published_diagonal_member_does_not_follow_from_its_stated_inputs():
    b, phi = value("members", "s443_bays_diagonal"), value("members", "s443_phi_diagonal")
    least = truss.design(DIAGONAL, np.arange(1, 5000), phi)["mass_kg"].min()
    assert least > value("members", "s443_mass_diagonal") * 1.005
    # A smaller bow reproduces every printed digit of the published design.
    aol = truss.solve_for_input(
        DIAGONAL, b, phi, "imperfection_ratio", value("members", "s443_mass_diagonal"), (1e-4, 1e-2)
    )
    d = truss.design(spec(DIAGONAL.load_n, DIAGONAL.length_m, aol), b, phi)
    assert printed("s443_rl_diagonal", d.longeron_radius_m * 1e3)
    assert printed("s443_rd_diagonal", d.diagonal_radius_m * 1e3)
    assert printed("s443_H_diagonal", d.longeron_spacing_m)
    assert 0.0024 < aol < 0.0025


def test_continuous_optimum_is_lighter_and_stationary():
    s = truss.study_member(CROSS, [30.0, 45.0, 60.0], 5000, 10, (2.0, 85.0))
    c = s.continuous
    assert c.mass_kg < s.optimum.mass_kg
    for db, dphi in ((1.02, 0.0), (0.98, 0.0), (1.0, 0.5), (1.0, -0.5)):
        assert truss.design(CROSS, c.bays * db, c.phi_deg + dphi).mass_kg >= c.mass_kg


@settings(max_examples=40, deadline=None)
@given(
    load=st.floats(1.0, 1e3),
    length=st.floats(50.0, 3000.0),
    aol=st.floats(1e-4, 1e-2),
    bays=st.floats(5.0, 3000.0),
    phi=st.floats(10.0, 70.0),
)
def test_each_rod_buckles_exactly_under_the_load_it_carries(load, length, aol, bays, phi):
    d = truss.design(spec(load, length, aol), bays, phi)
    i_l = math.pi * d.longeron_radius_m**4 / 4
    i_d = math.pi * d.diagonal_radius_m**4 / 4
    euler_longeron = math.pi**2 * E_PA * i_l / d.bay_length_m**2
    euler_diagonal = math.pi**2 * E_PA * i_d / d.diagonal_length_m**2
    # 1e-6: near overall buckling (P/P_E -> 1) the amplified longeron load is ill-conditioned
    # and the cubic's root carries round-off of that order (hypothesis found such a case).
    assert euler_longeron == pytest.approx(d.longeron_load_n, rel=1e-6)
    assert euler_diagonal == pytest.approx(d.diagonal_load_n, rel=1e-6)
    assert 0 < d.load_ratio < 1  # the column as a whole has not buckled
    # Eq 4.4: the column's Euler load from its bending stiffness A_l H^2 / 2.
    assert d.column_euler_load_n == pytest.approx(
        math.pi**2 * E_PA * d.bending_inertia_m4 / length**2, rel=1e-10
    )


def test_straight_column_limit():
    """a -> 0: longerons take P/3 each, or the column buckles as a whole, whichever is larger."""
    load, length, bays = 10.0, 500.0, 200.0
    for phi in (10.0, 30.0, 60.0):
        d = truss.design(spec(load, length, 1e-12), bays, phi)
        tan = math.tan(math.radians(phi))
        local = math.sqrt(4 * length**2 * load / (3 * math.pi**3 * E_PA * bays**2))
        overall = 2 * bays**2 * load * tan**2 / (math.pi**3 * E_PA)
        assert d.longeron_radius_m**2 == pytest.approx(max(local, overall), rel=1e-5)


def test_bad_inputs_raise():
    with pytest.raises(DesignError):
        truss.design(CROSS, 0.0, 30.0)
    with pytest.raises(DesignError):
        truss.design(CROSS, 100.0, 90.0)
    with pytest.raises(DesignError):
        spec(-1.0, 100.0)
    with pytest.raises(SolverError):
        truss.best_integer_bays(CROSS, 30.0, 50)  # optimum lies far beyond b = 50
    with pytest.raises(SolverError):
        truss.solve_for_input(CROSS, 1060, 30.0, "load_n", 146.6, (100.0, 200.0))


def test_geometry_gives_the_member_lengths_and_counts():
    g = mem.Geometry(1000.0, 1000.0, (-500.0, 0.0, 500.0), (-250.0, 250.0))
    assert printed("s442_length_cross", g.cross_member_length_m)
    assert printed("s443_length_diagonal", g.diagonal_length_m)
    assert (g.cross_member_count, g.diagonal_count, g.tension_only_count) == (9, 6, 6)
    # 9 cross + 6 diagonal + 6 stick halves: the thesis's 21-member rigid-body model.
    assert g.cross_member_count + g.diagonal_count + 2 * mem.STICKS == 21
    assert g.radius_m == pytest.approx(1000.0 / math.sqrt(3))
    with pytest.raises(DesignError):
        mem.Geometry(1000.0, 1000.0, (-500.0, 0.0, 400.0), ()).diagonal_rise_m  # noqa: B018
    with pytest.raises(DesignError):
        mem.Geometry(1000.0, 1000.0, (-500.0, 0.0, 600.0), ())


def test_tension_only_member_reproduces_eq_4_10():
    # Seed 000 sec. 4.4.4: m_s = 12,573 kg, 12 rev/hr, R = 577.35 m, factor 1.5, five levels.
    m_s = value("members", "s444_stick_mass")
    omega = rev_per_hr_to_rad_s(12.0)
    g = mem.Geometry(1000.0, 1000.0, (-500.0, 0.0, 500.0), (-250.0, 250.0))
    shares = mem.equal_level_shares(g.levels_z_m)
    t = mem.cross_member_spin_tension_n(m_s, omega, g.radius_m, max(shares.values()))
    nine_mass = mem.cross_member_spin_tension_n(m_s, omega, g.radius_m, 1 / 3)
    assert nine_mass == pytest.approx(math.sqrt(3) * m_s * omega**2 * g.radius_m / 9)  # Eq 4.9
    assert t == pytest.approx(3 / 5 * nine_mass)
    assert printed("s444_tension_load", 1.5 * t)
    cord = mem.design_cord(1.5 * t, 1000.0, 1.0e9, 1440.0, 5e-4)
    assert printed("s444_cord_diameter", cord.diameter_m * 1e3)
    assert printed("s444_cord_mass", cord.mass_kg)
    assert cord.utilisation < 1 and cord.required_diameter_m < cord.diameter_m


def test_level_shares_sum_to_one_and_tributary_favours_the_interior():
    levels = (-500.0, -250.0, 0.0, 250.0, 500.0)
    trib = mem.tributary_level_shares(levels, 1000.0)
    assert sum(trib.values()) == pytest.approx(1.0)
    assert trib[0.0] == pytest.approx(0.25) and trib[500.0] == pytest.approx(0.125)
    assert sum(mem.equal_level_shares(levels).values()) == pytest.approx(1.0)


def test_cord_diameter_is_the_least_step_that_carries_the_load():
    step = 5e-4
    cord = mem.design_cord(785.0, 1.0, 1.0e9, 1440.0, step)
    assert cord.capacity_n >= cord.design_load_n
    smaller = mem.design_cord(785.0, 1.0, 1.0e9, 1440.0, step).diameter_m - step
    assert 1.0e9 * math.pi * smaller**2 / 4 < 785.0


def test_mass_budget_adds_up():
    lines = mem.mass_budget(100.0, 0.15, 820.0, 146.6, 9, 207.8, 6, 1.0, 6)
    assert sum(ln.mass_kg for ln in lines) == pytest.approx(
        3 * 100 * 1.15 + 3 * 820 + 9 * 146.6 + 6 * 207.8 + 6
    )


@settings(max_examples=25, deadline=None)
@given(
    bays=st.floats(min_value=50.0, max_value=3000.0),
    phi=st.floats(min_value=10.0, max_value=70.0),
)
def test_mass_rolled_up_from_a_designs_radii_is_the_designs_mass(bays, phi):
    # Eq 4.6 gives m_d from the diagonal load, Eq 4.7 r_d from m_d: rolling the mass up again
    # from the radii (m = rho pi r^2 l for each rod) must return Eq 4.8's mass.
    d = truss.design(DIAGONAL, bays, phi)
    m = truss.rolled_up_mass(
        DIAGONAL.length_m,
        bays,
        phi,
        d.longeron_radius_m,
        d.diagonal_radius_m,
        DIAGONAL.density_kg_per_m3,
        DIAGONAL.joint_mass_fraction,
    )
    assert m == pytest.approx(d.mass_kg, rel=1e-12)


def test_rolled_up_mass_grows_with_the_radii_and_refuses_bad_inputs():
    args = (1118.0, 1050, 30.0)
    masses = truss.rolled_up_mass(*args, np.array([2.9e-3, 3.0e-3]), 0.8e-3, RHO, JOINTS)
    assert masses[1] > masses[0]
    # uniform rods: three longerons of length l plus 6 b diagonals of l/(b sin phi)
    one = truss.rolled_up_mass(*args, 1e-3, 1e-3, RHO, 0.0)
    assert one == pytest.approx(RHO * math.pi * 1e-6 * (3 * 1118.0 + 6 * 1118.0 / 0.5))
    with pytest.raises(DesignError):
        truss.rolled_up_mass(*args, -1e-3, 1e-3, RHO, JOINTS)
    with pytest.raises(DesignError):
        truss.rolled_up_mass(1118.0, 1050, 90.0, 1e-3, 1e-3, RHO, JOINTS)
