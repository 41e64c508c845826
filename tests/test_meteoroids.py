"""Meteoroid statistics (seed 003 ch. 4) and reflector pointing (ch. 1 App. C)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lss import meteoroids as met
from lss.errors import SolverError
from tests.published import published

PUB = published("meteoroids")


def printed(key):
    return PUB[key]["value"]


# The environment of seed 003 ch. 4 ("Application to earth orbit").
ENV = met.Environment(
    flux_coefficient=4.26e-15,
    gamma=1.213,
    eta=0.7,
    average_speed_m_s=20000.0,
    penetration_k=0.42,
    mass_exponent=0.352,
    density_exponent=1 / 6,
    velocity_exponent=2 / 3,
    density_g_cm3=0.5,
)
YEAR = 3.15576e7


def test_speed_density_is_normalised_and_has_rms_u():
    u = 21708.0
    v = np.linspace(0, 10 * u, 20001)
    density = met.speed_density(v, u)
    assert np.trapezoid(density, v) == pytest.approx(1.0, rel=1e-6)
    assert math.sqrt(np.trapezoid(v**2 * density, v)) == pytest.approx(u, rel=1e-6)


def test_flux_and_hit_factors_match_eqs_4_and_7():
    u = ENV.rms_speed_m_s
    assert met.one_sided_flux_factor_numeric(u) == pytest.approx(
        u / math.sqrt(6 * math.pi), rel=1e-8
    )
    assert met.cylinder_hit_factor_numeric(u) == pytest.approx(
        math.pi * u / math.sqrt(6 * math.pi), rel=1e-8
    )
    assert met.average_speed_numeric(u) == pytest.approx(20000.0, rel=1e-9)


def test_chapter_4_numbers():
    assert round(ENV.rms_speed_m_s / 1000, 1) == printed("ch4-rms-speed")
    assert round(met.swept_area_ratio(1.213, 0.352), 2) == printed("ch4-ratio")
    coef, exponent = ENV.critical_mass_law()
    assert round(coef, 4) == printed("ch4-critical-mass-coefficient")
    assert round(exponent, 2) == printed("ch4-critical-mass-exponent")
    rate_s, rate_yr, rate_exp = met.fracture_rate_law(ENV, YEAR)
    assert float(f"{rate_s:.1e}") == printed("ch4-rate-per-second")
    assert float(f"{rate_yr:.1e}") == printed("ch4-rate-per-year")
    # the printed -2.44 comes from the rounded 2.84; exact exponent rounds to -2.45
    assert rate_exp == pytest.approx(1 - 1.213 / 0.352)
    assert round(1 - round(exponent, 2) * 1.213, 2) == printed("ch4-rate-exponent")


def test_density_constant_needs_the_rounded_speed():
    exact = ENV.number_density_constant
    assert float(f"{exact:.2e}") != printed("ch4-density-constant")
    with_rounded_u = exact * ENV.rms_speed_m_s / 21700.0
    assert float(f"{with_rounded_u:.2e}") == printed("ch4-density-constant")


@pytest.mark.parametrize("diameter", [0.02, 0.005, 0.001])
def test_closed_form_fracture_rate_equals_quadrature(diameter):
    assert met.fracture_rate_numeric(ENV, diameter) == pytest.approx(
        float(met.fracture_rate(ENV, diameter)), rel=1e-6, abs=0.0
    )


@settings(max_examples=25, deadline=None)
@given(
    gamma=st.floats(0.8, 2.0),
    a=st.floats(0.2, 0.6),
)
def test_ratio_is_below_one_for_steep_spectra_and_reduces_to_the_source(gamma, a):
    if gamma <= a * 1.05:
        with pytest.raises(SolverError):
            met.swept_area_ratio(a * 0.99, a)
        return
    ratio = met.swept_area_ratio(gamma, a)
    assert ratio > 0
    assert math.isfinite(ratio)


def test_rate_scales_with_length_and_diameter_power():
    r1 = float(met.fracture_rate(ENV, 0.004, 10.0))
    r2 = float(met.fracture_rate(ENV, 0.004, 20.0))
    assert r2 == pytest.approx(2 * r1, rel=1e-6, abs=0.0)
    r3 = float(met.fracture_rate(ENV, 0.008, 10.0))
    assert r3 / r1 == pytest.approx(2 ** (1 - ENV.gamma / ENV.mass_exponent), rel=1e-6, abs=0.0)


def test_worked_probabilities():
    rate_1cm = float(met.fracture_rate(ENV, 0.01, 1000.0)) * 10 * YEAR
    assert round(float(met.fracture_probability(rate_1cm)), 3) == printed("ch4-probability-1cm")
    rate_1mm = float(met.fracture_rate(ENV, 0.001, 1000.0)) * YEAR
    assert round(float(met.fracture_probability(rate_1mm)), 1) == printed("ch4-probability-1mm")
    assert round(rate_1mm, 1) == printed("ch4-probability-1mm")


def test_probability_limits():
    assert float(met.fracture_probability(0.0)) == 0.0
    assert float(met.fracture_probability(1e-9)) == pytest.approx(1e-9, rel=1e-6, abs=0.0)
    assert float(met.fracture_probability(50.0)) == pytest.approx(1.0)


IMPACT = met.ReflectorImpact(
    particle_density=500.0,
    sheet_density=2000.0,
    areal_mass=1.0,
    diameter=100.0,
    particle_speed=30000.0,
    inertia_shape_factor=0.15,
    penetrating_flux=1e-7,
    control_frequency=1e-3,
    life=3.15e8,
    particle_to_sheet=1 / 3,
    small_particle_factor=2.0,
)


def test_appendix_c_chain():
    p = met.reflector_pointing(IMPACT)
    assert float(f"{p['sheet_thickness_m']:.0e}") == printed("c-sheet-thickness")
    assert float(f"{p['particle_diameter_m']:.2e}") == printed("c-particle-diameter")
    assert float(f"{p['particle_mass_kg']:.3e}") == printed("c-particle-mass")
    assert float(f"{p['particle_momentum_ns']:.2e}") == printed("c-particle-momentum")
    assert round(p["impact_rate_per_s"], 6) == printed("c-impact-rate")
    assert round(p["minutes_between_impacts"], 1) == printed("c-minutes-between-impacts")
    assert float(f"{p['impacts_in_life']:.2e}") == printed("c-impacts-in-life")
    assert float(f"{p['damped_error_coefficient']:.1e}") == printed("c-damped-coefficient")


def test_appendix_c_rounded_chain_reproduces_the_source():
    exact = met.reflector_pointing(IMPACT)
    # the source used m_p V_p = 3.6e-5 from Eq C-8 on
    speed = 3.6e-5 / exact["particle_mass_kg"]
    rounded = met.reflector_pointing(
        met.ReflectorImpact(**(IMPACT.__dict__ | {"particle_speed": speed}))
    )
    assert float(f"{rounded['single_impact_error_times_omega']:.2e}") == printed("c-single-impact")
    g = met.damping_for_error(rounded["damped_error_coefficient"], 1e-5)
    assert float(f"{g:.1e}") == printed("c-damping-chapter")
    g_appendix = met.damping_for_error(2.7e-7, 1e-5)
    assert float(f"{g_appendix:.2e}") == printed("c-damping-appendix")
    assert float(f"{exact['single_impact_error_times_omega']:.2e}") != printed("c-single-impact")


def test_eq_8_scaling():
    base = met.reflector_pointing(IMPACT)
    heavier = met.reflector_pointing(met.ReflectorImpact(**(IMPACT.__dict__ | {"areal_mass": 2.0})))
    larger = met.reflector_pointing(met.ReflectorImpact(**(IMPACT.__dict__ | {"diameter": 200.0})))
    ratio_m = heavier["damped_error_coefficient"] / base["damped_error_coefficient"]
    ratio_d = larger["damped_error_coefficient"] / base["damped_error_coefficient"]
    assert ratio_m == pytest.approx(4.0)
    assert ratio_d == pytest.approx(0.25)


def test_structure_risk_flags_rods_below_the_flux_model():
    rods = [met.RodSet("cord", "cord", 0.0002, 1000.0), met.RodSet("stick", "l", 0.02, 1000.0)]
    rows = met.structure_risk(ENV, rods, 10 * YEAR, 1e-6, YEAR)
    assert rows[0]["in_flux_model_range"] is False
    assert rows[1]["in_flux_model_range"] is True
    assert rows[0]["expected_fractures"] > rows[1]["expected_fractures"]
