"""Closed forms and edge cases of lss.sizing pinned exactly (what mutation testing found untested).

Every library call sits inside a test body: a value computed at import time (like
``test_sizing.BASIS``) is computed once, before mutmut switches a mutant on.
"""

import math
from dataclasses import dataclass, replace

import pytest
import yaml

from lss import sizing
from lss.errors import DesignError, SolverError
from tests.designs import hand_basis
from tests.workflow_util import ROOT

CFG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["sizing"]
SPIN = 12.0 * 2.0 * math.pi / 3600.0  # 12 rev/hr, by hand


basis = hand_basis  # round numbers, independent of the config


# ------------------------------------------------------------------ small functions
def test_unknown_imperfection_law_is_rejected_with_its_name():
    with pytest.raises(ValueError, match=r"imperfection_law must be one of \('step', 'linear'\)"):
        basis(imperfection_law="cubic")
    with pytest.raises(ValueError, match="unknown imperfection law 'cubic'"):
        sizing.imperfection_sensitivity(0.1, "cubic")


def test_imperfection_sensitivity_defaults_to_the_step_law():
    assert sizing.imperfection_sensitivity(0.25) == 0.2  # 0.25 / 1.25
    assert sizing.imperfection_sensitivity(0.25, "linear") == 0.25


def test_allowed_error_is_a_fraction_of_the_wavelength():
    # lambda/4 at 15 GHz: 0.25 * 3e8 / 1.5e10 = 5 mm
    assert sizing.allowed_displacement_error(3.0e8, 1.5e10, 0.25) == pytest.approx(5.0e-3, 1e-15)
    assert sizing.allowed_displacement_error(2.0, 4.0, 0.5) == 0.25


def test_specific_stiffness_rounds_to_the_asked_significant_digits():
    exact = 1.23456e11 / 1000.0
    assert sizing.specific_stiffness(1.23456e11, 1000.0) == exact
    assert sizing.specific_stiffness(1.23456e11, 1000.0, 0) == exact
    assert sizing.specific_stiffness(1.23456e11, 1000.0, 1) == 1.0e8
    assert sizing.specific_stiffness(1.23456e11, 1000.0, 2) == 1.2e8
    assert sizing.specific_stiffness(1.23456e11, 1000.0, 3) == 1.23e8
    assert sizing.specific_stiffness(9.87654e-2, 1.0, 3) == pytest.approx(0.0988, rel=1e-15)


def test_basis_from_config_maps_every_key():
    got = sizing.basis_from_config(CFG)
    expected = sizing.StickBasis(
        specific_stiffness_m2_per_s2=7.240e7,  # 1.102e11 / 1522 = 7.2405e7, to 4 digits
        density_kg_per_m3=1522.0,
        wall_thickness_m=3.81e-4,
        stick_length_m=1000.0,
        element_mass_per_length_kg_per_m=0.82,
        radius_m=577.35,
        allowed_error_m=0.25 * 3.0e8 / 1.5e10,
        load_margin=1.5,
        buckling_safety_factor=1.5,
        error_coefficient=5.0 / 24.0,
        imperfection=0.1,
        imperfection_law="step",
    )
    assert got == expected
    other = dict(CFG, imperfection_law="linear", specific_stiffness_significant_digits=0)
    assert sizing.basis_from_config(other).imperfection_law == "linear"
    assert sizing.basis_from_config(other).specific_stiffness_m2_per_s2 == 1.102e11 / 1522.0


def test_nominal_deflection_basis_sizes_on_the_whole_deflection():
    b = basis(imperfection=0.3)
    nominal = sizing.nominal_deflection_basis(b)
    assert nominal.imperfection == 1.0
    assert nominal.imperfection_law == "linear"
    assert nominal.error_factor == 5.0 / 24.0
    assert replace(nominal, imperfection=0.3, imperfection_law="step") == b


def test_segments_and_joints():
    b = basis()
    assert sizing.segment_length_for_count(b, 4) == 250.0
    assert sizing.mass_with_joints(100.0, 4, 3.0) == 115.0  # five hinge points


# ------------------------------------------------------------------ tube
def test_tube_closed_form_and_default_mass_ratio():
    b = basis()
    tube = sizing.tube_design(b, SPIN, 250.0)
    core = 1.5 / 5.0e-3 * (5.0 / 24.0) * (0.1 / 1.1) * SPIN**2 * 600.0 * 125.0**4 / 7.0e7
    assert tube.mass_ratio == 0.0
    assert tube.H_m == pytest.approx(math.sqrt(8.0 * core), rel=1e-12)
    assert tube.t_m == 4.0e-4
    assert tube.A_m2 == pytest.approx(math.pi * tube.H_m * 4.0e-4, rel=1e-15)
    assert tube.I_m4 == pytest.approx(tube.A_m2 * tube.H_m**2 / 8.0, rel=1e-15)
    assert tube.mass_kg == pytest.approx(1500.0 * tube.A_m2 * 1000.0, rel=1e-15)


# ------------------------------------------------------------------ bays
def test_bay_count_is_truncated_by_default_and_one_bay_is_allowed():
    phi = math.atan(0.5)
    # 2L / (H tan phi) = 10 / (4 * 0.5) = 5 (floor 5), and 10 / (3 * 0.5) = 6.67
    assert sizing.integer_bay_count(10.0, 3.0, phi) == 6
    assert sizing.integer_bay_count(10.0, 3.0, phi, "nearest") == 7
    assert sizing.integer_bay_count(10.0, 3.0, phi, "ceil") == 7
    assert sizing.integer_bay_count(10.0, 12.0, phi) == 1  # 1.67 bays: one bay fits
    with pytest.raises(DesignError, match="does not fit one bay into a 10 m segment"):
        sizing.integer_bay_count(10.0, 30.0, phi)


def test_eq_2_15_as_printed():
    phi = math.atan(0.5)
    # (2L / tan phi) INT[(tan phi / 2L) H] = 20 * INT(2.5) = 40
    assert sizing.truss_width_eq_2_15_as_printed(10.0, 50.0, phi) == pytest.approx(40.0, 1e-12)


def _largest_consistent_bay_count(length, gyration, phi):
    """By scan: b fits while (2L / (b tan phi))^2 >= 2 (3 + 6 / (sin^2 phi b^(1/3))) I/A."""
    bays = 0
    while True:
        b = bays + 1
        width = length / (b * math.tan(phi))
        kappa = 3.0 + 6.0 / (math.sin(phi) ** 2 * b ** (1.0 / 3.0))
        if width**2 < 2.0 * kappa * gyration:
            return bays
        bays = b


@pytest.mark.parametrize("phi_deg", [30.0, 55.0, 70.0])
@pytest.mark.parametrize("gyration", [1e4, 30.0, 3.0, 0.3, 1e-2, 1e-4, 1e-6])
def test_consistent_bay_count_is_the_largest_that_fits(phi_deg, gyration):
    phi = math.radians(phi_deg)
    expected = _largest_consistent_bay_count(100.0, gyration, phi)
    if expected == 0:
        with pytest.raises(DesignError, match="no consistent truss fits one bay"):
            sizing._consistent_bay_count(100.0, gyration, phi)
        return
    got = sizing._consistent_bay_count(100.0, gyration, phi)
    assert type(got) is int
    assert got == expected


@pytest.mark.parametrize("phi_deg", [60.0, 80.0])
def test_consistent_bay_count_for_a_few_wide_bays(phi_deg):
    """Steep diagonals and a few bays: the bisection's upper bound is at its tightest."""
    phi = math.radians(phi_deg)
    for gyration in [0.5 * 1.1**k for k in range(40)]:
        expected = _largest_consistent_bay_count(100.0, gyration, phi)
        if expected:
            assert sizing._consistent_bay_count(100.0, gyration, phi) == expected, gyration


def test_consistent_bay_count_of_exactly_one_bay():
    phi = math.radians(40.0)
    width = 100.0 / math.tan(phi)
    # one bay fits with room to spare, two do not
    gyration = 0.9 * width**2 / (2.0 * sizing.consistent_area_ratio(1, phi))
    assert _largest_consistent_bay_count(100.0, gyration, phi) == 1
    assert sizing._consistent_bay_count(100.0, gyration, phi) == 1


# ------------------------------------------------------------------ truss
def test_truss_defaults_and_closed_forms():
    b = basis()
    phi = math.radians(30.0)
    truss = sizing.truss_design(b, SPIN, 250.0, 30.0)
    assert truss == sizing.truss_design(b, SPIN, 250.0, 30.0, 0.0, "floor", "thesis")
    gyration = 1.5 / 5.0e-3 * (5.0 / 24.0) * (0.1 / 1.1) * SPIN**2 * 600.0 * 125.0**4 / 7.0e7
    assert truss.H_required_m == pytest.approx(math.sqrt(18.0 * gyration), rel=1e-12)
    assert truss.bays == math.floor(250.0 / (truss.H_required_m * math.tan(phi)))
    assert truss.H_m == pytest.approx(250.0 / (truss.bays * math.tan(phi)), rel=1e-14)
    assert truss.t_m == 4.0e-4
    assert truss.A_longeron_m2 == pytest.approx(math.pi * truss.D_longeron_m * 4.0e-4, rel=1e-15)
    assert truss.A_diagonal_m2 == pytest.approx(math.pi * truss.D_diagonal_m * 4.0e-4, rel=1e-15)
    assert truss.A_m2 == pytest.approx(
        3.0 * truss.A_longeron_m2 + 6.0 * truss.A_diagonal_m2 / math.sin(phi), rel=1e-14
    )
    assert truss.I_m4 == pytest.approx(truss.A_longeron_m2 * truss.H_m**2 / 2.0, rel=1e-14)
    assert truss.bay_length_m == pytest.approx(250.0 / truss.bays, rel=1e-15)
    with pytest.raises(ValueError, match=r"load_model must be one of \('thesis', 'consistent'\)"):
        sizing.truss_design(b, SPIN, 250.0, 30.0, load_model="exact")


def test_truss_bay_rounding_is_passed_on():
    b = basis()
    floor = sizing.truss_design(b, SPIN, 250.0, 30.0, bay_rounding="floor")
    ceil = sizing.truss_design(b, SPIN, 250.0, 30.0, bay_rounding="ceil")
    assert ceil.bays == floor.bays + 1
    assert ceil.H_m < ceil.H_required_m < floor.H_m


def test_consistent_truss_width_uses_its_own_area_ratio():
    b = basis()
    phi = math.radians(30.0)
    truss = sizing.truss_design(b, SPIN, 250.0, 30.0, load_model="consistent")
    gyration = sizing.required_gyration_ratio(b, SPIN, 250.0, 0.0)
    kappa = 3.0 + 6.0 / (math.sin(phi) ** 2 * truss.bays ** (1.0 / 3.0))
    assert truss.H_required_m == pytest.approx(math.sqrt(2.0 * kappa * gyration), rel=1e-12)
    assert truss.H_m >= truss.H_required_m
    assert truss.A_m2 / truss.A_longeron_m2 == pytest.approx(kappa, rel=1e-12)


@pytest.mark.parametrize("phi_deg", [30.0, 50.0])
def test_consistent_truss_without_elements_meets_every_factor_exactly(phi_deg):
    """No antenna elements and m_r = 0: the load is the rods' own weight, A_s = kappa A_l holds,
    so each rod's Euler load is exactly the safety factor times its force (Eqs 2.16-2.25)."""
    b = basis(element_mass_per_length_kg_per_m=0.0)
    truss = sizing.truss_design(b, SPIN, 250.0, phi_deg, load_model="consistent")
    longeron, diagonal = sizing.achieved_buckling_factors(b, truss)
    assert longeron == pytest.approx(1.5, rel=1e-12)
    assert diagonal == pytest.approx(1.5, rel=1e-12)


def test_achieved_buckling_factors_by_hand():
    """Euler load pi^2 E (pi D^3 t / 8) / l^2 over the force of Eqs 2.16-2.17 and 2.23-2.24."""
    b = basis()
    truss = sizing.truss_design(b, SPIN, 250.0, 30.0, 0.2)
    phi = math.radians(30.0)
    q = (truss.mass_kg / 1000.0 + 0.8) * SPIN**2 * 600.0
    e = 7.0e7 * 1500.0
    bay = 250.0 / truss.bays
    f_l = q * 125.0**2 / (math.sqrt(3.0) * truss.H_m)
    f_d = q * 125.0 / (2.0 * math.sqrt(3.0) * math.cos(phi))
    euler_l = math.pi**3 * e * truss.D_longeron_m**3 * 4.0e-4 / (8.0 * bay**2)
    euler_d = math.pi**3 * e * truss.D_diagonal_m**3 * 4.0e-4 / (8.0 * (bay / math.sin(phi)) ** 2)
    longeron, diagonal = sizing.achieved_buckling_factors(b, truss)
    assert longeron == pytest.approx(euler_l / f_l, rel=1e-12)
    assert diagonal == pytest.approx(euler_d / f_d, rel=1e-12)


# ------------------------------------------------------------------ mass ratio iteration
@dataclass(frozen=True)
class _Fake:
    mass_kg: float
    spin_rad_s: float = 1.0


def test_fixed_point_needs_a_mass_that_grows_with_the_ratio():
    b = basis()
    with pytest.raises(SolverError, match="mass-ratio fixed point not bracketed on"):
        sizing.size_with_mass_ratio(lambda r: _Fake(100.0 / (1.0 + r)), b, "fixed_point")


def test_fixed_point_reports_a_bisection_that_runs_out_of_steps():
    b = basis()
    with pytest.raises(SolverError, match="mass-ratio bisection did not converge in 3 steps"):
        sizing.size_with_mass_ratio(
            lambda r: _Fake(100.0 * (1.0 + r)), b, "fixed_point", max_iterations=3
        )


def test_fixed_point_of_a_linear_mass_law_by_hand():
    """m_s = 100 (1 + r), M_e = 800 kg: r = 8 / (1 + r), r = (-1 + sqrt(33)) / 2."""
    b = basis()
    got = sizing.size_with_mass_ratio(lambda r: _Fake(100.0 * (1.0 + r)), b, "fixed_point")
    assert got.mass_kg == pytest.approx(100.0 * (1.0 + (math.sqrt(33.0) - 1.0) / 2.0), rel=1e-10)


def test_fixed_point_with_one_kilogram_of_elements():
    b = basis(element_mass_per_length_kg_per_m=0.001)
    assert b.element_mass_kg == 1.0
    got = sizing.size_with_mass_ratio(lambda r: _Fake(10.0 * (1.0 + r)), b, "fixed_point")
    # r = 0.1 / (1 + r): r = (-1 + sqrt(1.4)) / 2
    assert got.mass_kg == pytest.approx(10.0 * (1.0 + (math.sqrt(1.4) - 1.0) / 2.0), rel=1e-10)


def test_unknown_mass_ratio_mode_is_named():
    with pytest.raises(ValueError, match=r"must be one of .* not 'exact'"):
        sizing.size_with_mass_ratio(lambda r: _Fake(1.0), basis(), "exact")


# ------------------------------------------------------------------ spin rate for a diameter
def test_spin_rate_for_diameter_passes_the_mode_on():
    b = basis()
    rate = sizing.tube_spin_rate_for_diameter(b, 3.0, 250.0, "fixed_point")
    assert sizing.design_tube(b, rate, 250.0, "fixed_point").H_m == pytest.approx(3.0, rel=1e-9)
    other = sizing.tube_spin_rate_for_diameter(b, 3.0, 250.0, "none")
    assert other > rate  # without the elements' load a faster spin gives the same tube


def test_spin_rate_for_diameter_accepts_the_bracket_ends():
    b = basis()
    low, high = 1e-4, 1e-2
    at_low = sizing.design_tube(b, low, 250.0).H_m
    at_high = sizing.design_tube(b, high, 250.0).H_m
    assert sizing.tube_spin_rate_for_diameter(b, at_low, 250.0, bracket_rad_s=(low, high)) == (
        pytest.approx(low, rel=1e-9)
    )
    assert sizing.tube_spin_rate_for_diameter(b, at_high, 250.0, bracket_rad_s=(low, high)) == (
        pytest.approx(high, rel=1e-9)
    )
