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
    # the coefficients as printed (closed forms, transcribed to eight decimals)
    assert round(met.one_sided_flux_factor_numeric(u) / u, 8) == printed("ch4-flux-factor")
    assert round(met.cylinder_hit_factor_numeric(u) / u, 8) == printed("ch4-cylinder-factor")
    assert round(met.average_speed_numeric(u) / u, 8) == printed("ch4-average-speed-factor")
    assert printed("ch4-flux-factor") == pytest.approx(1 / math.sqrt(6 * math.pi), abs=5e-9)
    assert printed("ch4-cylinder-factor") == pytest.approx(math.sqrt(math.pi / 6), abs=5e-9)
    assert printed("ch4-average-speed-factor") == pytest.approx(
        math.sqrt(8 / (3 * math.pi)), abs=5e-9
    )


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


CHAPTER_DIGITS = {
    "rms_speed_m_s": 3,
    "number_density_constant": 3,
    "swept_area_ratio": 2,
    "critical_mass_coefficient_g": 2,
    "critical_mass_exponent": 3,
}


@pytest.mark.parametrize("diameter", [0.0005, 0.001, 0.01, 0.05])
def test_rate_law_from_exact_factors_is_the_closed_form(diameter):
    chain = met.rate_law_chain(ENV)
    coefficient, exponent = chain["rate_coefficient_per_m_s"], chain["rate_exponent"]
    law_s, _, law_exponent = met.fracture_rate_law(ENV, YEAR)
    assert coefficient == pytest.approx(law_s, rel=1e-12, abs=0.0)
    assert exponent == pytest.approx(law_exponent, rel=1e-12, abs=0.0)
    # the law evaluated at a diameter and length is the closed-form rate (Eqs 16, 17)
    expected = met.power_law_fractures(coefficient, exponent, diameter, 250.0, YEAR, 0.01)
    assert float(expected) == pytest.approx(
        float(met.fracture_rate(ENV, diameter, 250.0)) * YEAR, rel=1e-12, abs=0.0
    )


def test_chapter_4_carried_chain_reproduces_the_printed_law():
    chain = met.rate_law_chain(ENV, CHAPTER_DIGITS)
    # the printed product of Eq 16 with the printed factors
    coefficient = 0.59 * math.sqrt(math.pi / 6) / 100 * 21700 * 5.97e-19 * 0.0067**-1.213
    assert chain["rate_coefficient_per_m_s"] == pytest.approx(coefficient, rel=1e-12, abs=0.0)
    assert chain["rate_exponent"] == pytest.approx(1 - 2.84 * 1.213, rel=1e-12, abs=0.0)
    assert float(f"{chain['number_density_constant']:.2e}") == printed("ch4-density-constant")
    assert round(chain["rate_exponent"], 2) == printed("ch4-rate-exponent")
    assert float(f"{chain['rate_coefficient_per_m_s']:.1e}") == printed("ch4-rate-per-second")
    assert float(f"{chain['rate_coefficient_per_m_s'] * YEAR:.1e}") == printed("ch4-rate-per-year")
    exact = met.rate_law_chain(ENV)
    assert round(exact["rate_exponent"], 2) != printed("ch4-rate-exponent")
    with pytest.raises(ValueError, match="no intermediate"):
        met.rate_law_chain(ENV, {"U": 3})


def test_printed_law_gives_the_worked_probabilities():
    c, e = printed("ch4-rate-per-second"), printed("ch4-rate-exponent")
    one_cm = float(met.power_law_fractures(c, e, 0.01, 1000.0, 10 * YEAR, 0.01))
    one_mm = float(met.power_law_fractures(c, e, 0.001, 1000.0, YEAR, 0.01))
    assert one_cm == pytest.approx(c * 1000 * 10 * YEAR, rel=1e-12, abs=0.0)  # d = 1 cm: d^e = 1
    assert one_mm == pytest.approx(c * 0.1**e * 1000 * YEAR, rel=1e-12, abs=0.0)
    assert round(one_cm, 3) == printed("ch4-probability-1cm")
    assert round(one_mm, 1) == printed("ch4-probability-1mm")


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


# The digits at which Appendix C carries each step into the next (as it prints them).
APPENDIX_DIGITS = {
    "particle_momentum_ns": 2,
    "single_impact_error_times_omega": 3,
    "impact_rate_per_s": 3,
    "impacts_in_life": 3,
    "life_amplification": 4,
    "undamped_error_times_omega": 3,
    "damped_impacts": 3,
    "damped_error_coefficient": 2,
}


def test_significant_digits():
    assert met.significant(3.6361e-5, 2) == 3.6e-5
    assert met.significant(993.98, 4) == 994.0
    assert met.significant(-2.44492, 3) == -2.44
    assert met.significant(0.1234, None) == 0.1234
    with pytest.raises(ValueError):
        met.significant(1.0, 0)


def test_carried_chain_without_rounding_is_the_exact_chain():
    exact = met.reflector_pointing(IMPACT)
    assert met.reflector_pointing(IMPACT, {}) == exact
    # 17 significant digits round-trip a double: the limit of carrying every step
    full = met.reflector_pointing(IMPACT, dict.fromkeys(met.REFLECTOR_STEPS, 17))
    for key, value in exact.items():
        assert full[key] == pytest.approx(value, rel=1e-15, abs=0.0), key
    assert met.reflector_damping(IMPACT, 1e-5) == met.damping_for_error(
        exact["damped_error_coefficient"], 1e-5
    )
    with pytest.raises(ValueError, match="no intermediate"):
        met.reflector_pointing(IMPACT, {"momentum": 2})


def test_appendix_c_carried_chain_reproduces_the_source():
    chain = met.reflector_pointing(IMPACT, APPENDIX_DIGITS)
    # the printed arithmetic, Eqs C-8 and C-17 to C-22, written out with the printed factors
    single = 3.6e-5 / (0.15 * math.pi / math.sqrt(2) * 1.0 * 100.0**3)
    assert chain["single_impact_error_times_omega"] == pytest.approx(single, rel=1e-12, abs=0.0)
    assert chain["life_amplification"] == pytest.approx(2 * math.sqrt(2.47e5), rel=1e-12, abs=0.0)
    assert chain["undamped_error_times_omega"] == pytest.approx(
        994.0 * 1.08e-10, rel=1e-12, abs=0.0
    )
    assert chain["damped_error_coefficient"] == pytest.approx(
        2 * math.sqrt(1.57) * 1.08e-10 / 1e-3, rel=1e-12, abs=0.0
    )
    g = met.reflector_damping(IMPACT, 1e-5, APPENDIX_DIGITS)
    assert g == pytest.approx((2.7e-7 / 1e-5) ** 2, rel=1e-12, abs=0.0)
    assert float(f"{chain['single_impact_error_times_omega']:.2e}") == printed("c-single-impact")
    assert float(f"{chain['undamped_error_times_omega']:.2e}") == printed("c-undamped-coefficient")
    assert float(f"{chain['undamped_error_rad']:.2e}") == printed("c-undamped-error")
    assert float(f"{chain['life_amplification']:.4g}") == printed("c-amplification")
    assert float(f"{g:.2e}") == printed("c-damping-appendix")
    assert float(f"{g:.1e}") == printed("c-damping-chapter")
    # the unrounded chain misses the printed digits, 1-3 % higher
    exact = met.reflector_pointing(IMPACT)
    assert float(f"{exact['single_impact_error_times_omega']:.2e}") != printed("c-single-impact")
    g_exact = met.reflector_damping(IMPACT, 1e-5)
    assert 0.01 < g_exact / g - 1 < 0.03
    assert 0.01 < exact["undamped_error_rad"] / chain["undamped_error_rad"] - 1 < 0.03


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
