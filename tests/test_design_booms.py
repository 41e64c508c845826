"""The design's booms (studies.design_booms): the source's values at the source's design, the
length and altitude laws, and the V's conclusion flag."""

from __future__ import annotations

import copy
import math
from dataclasses import replace
from functools import cache
from pathlib import Path

import pytest

from lss import booms, booms_study
from lss.booms_stability import chain_equilibrium, gyroscopic_stability
from lss.units import to_si
from pipeline.configcheck import load_config_file
from pipeline.scoring import rounds_to_printed
from studies import design_booms
from studies.design_inputs import Booms, design_from_mapping, source_design
from tests.published import published

ROOT = Path(__file__).resolve().parents[1]
PUB = published("booms")


@cache
def config() -> dict:
    return load_config_file(ROOT / "config" / "config.yaml")


@cache
def settings() -> design_booms.BoomSettings:
    return design_booms.boom_settings(config())


@cache
def source() -> Booms:
    return source_design(config(), "source").booms


@cache
def analysed(design: Booms) -> design_booms.BoomResults:
    return design_booms.analyse_booms(design, settings())


# --- the settings ---------------------------------------------------------------------------


def _altered(value):
    """A different valid value of a configuration entry of any of the block's kinds."""
    if isinstance(value, bool):
        return not value
    if isinstance(value, int | float):
        return value * 2
    if isinstance(value, str):
        return {"linear": "exact", "b": "c"}[value]
    if isinstance(value, list):
        return [_altered(value[0]), *value[1:]]
    if isinstance(value, dict):
        first = next(iter(value))
        return {**value, first: _altered(value[first])}
    raise TypeError(f"no alteration for {value!r}")


def _with(key: str, value) -> dict:
    changed = copy.deepcopy(config())
    block, name = key.split(".")
    changed[block][name] = value
    return changed


@pytest.mark.parametrize("key", design_booms.BOOM_CONFIG_KEYS)
def test_every_listed_key_reaches_the_settings(key):
    block, name = key.split(".")
    changed = _with(key, _altered(config()[block][name]))
    assert design_booms.boom_settings(changed) != settings()


@pytest.mark.parametrize(
    "key", ["booms.length_ft", "booms.v_half_angle_deg", "booms.altitude_km", "booms.sweeps"]
)
def test_design_facts_and_unlisted_keys_leave_the_settings_alone(key):
    """Negative control: the design's own inputs and the figure sweeps are not settings."""
    assert key not in design_booms.BOOM_CONFIG_KEYS
    block, name = key.split(".")
    changed = _with(key, _altered(config()[block][name]))
    assert design_booms.boom_settings(changed) == settings()


def test_listed_keys_are_keys_of_the_booms_block():
    assert all(key.split(".")[1] in config()["booms"] for key in design_booms.BOOM_CONFIG_KEYS)


def test_settings_are_the_source_constants_in_si():
    """By hand: 1 lbf = 4.4482216152605 N, 1 ft = 0.3048 m, 1 in = 0.0254 m (NIST SP 811)."""
    lbf_n, ft_m = 4.4482216152605, 0.3048
    block = config()["booms"]
    got = settings()
    stiffness = block["bending_stiffness_lbf_ft2"] * lbf_n * ft_m**2
    assert got.bending_stiffness_n_m2 == pytest.approx(stiffness, rel=1e-12)
    weight = block["weight_per_length_lbf_per_ft"] * lbf_n / ft_m
    mass = weight / block["standard_gravity_m_per_s2"]
    assert got.mass_per_length_kg_per_m == pytest.approx(mass, rel=1e-12)
    assert got.diameter_m == pytest.approx(block["tube_diameter_in"] * 0.0254, rel=1e-12)
    # a temperature difference of 1 degF is 5/9 K
    assert got.thermal_expansion_per_k == pytest.approx(
        block["thermal_expansion_per_degf"] * 9 / 5, rel=1e-12
    )
    assert got.earth_radius_m == pytest.approx(block["earth_radius_km"] * 1e3, rel=1e-12)
    assert [case.name for case in got.cases] == list(block["cases"])
    assert got.v_angle_retained_1 == block["v_angle_retained_1"]


def test_source_booms_are_the_shipped_designs_booms():
    """The shipped design is the source's; both are read where SOURCE_KEYS says."""
    shipped = design_from_mapping(load_config_file(ROOT / "config" / "design.yaml")["design"])
    assert design_booms.source_booms(config()["booms"]) == source() == shipped.booms


def test_worst_cases_are_the_hottest_case_of_each_sun_direction():
    assert [case.name for case in design_booms.worst_cases(settings().cases)] == ["c", "e"]
    hot = booms_study.SunCase("hot", True, 0.5, 3.0)
    cold = replace(hot, name="cold", delta_t_max_k=1.0)
    tie = replace(hot, name="tie")
    dark = booms_study.SunCase("dark", False, 0.5, 9.0)
    other = replace(cold, name="other", sun_angle_rad=1.0)
    chosen = design_booms.worst_cases((cold, dark, hot, tie, other))
    assert [case.name for case in chosen] == ["hot", "other"]
    assert design_booms.worst_cases((dark,)) == ()


def test_a_configuration_without_a_sun_case_is_refused():
    dark_only = replace(settings(), cases=tuple(c for c in settings().cases if not c.solar_effects))
    with pytest.raises(ValueError, match="solar effects"):
        design_booms.analyse_booms(source(), dark_only)


# --- at the source's design: the stage's values -----------------------------------------------


@cache
def stage_design() -> booms_study.Design:
    """The booms stage's array at the source's inputs, converted here from the block."""
    block = config()["booms"]
    boom = booms.Boom(
        length_m=to_si(block["length_ft"], "ft", "m"),
        bending_stiffness_n_m2=to_si(block["bending_stiffness_lbf_ft2"], "lbf*ft**2", "N*m**2"),
        mass_per_length_kg_per_m=to_si(block["weight_per_length_lbf_per_ft"], "lbf/ft", "N/m")
        / block["standard_gravity_m_per_s2"],
        diameter_m=to_si(block["tube_diameter_in"], "inch", "m"),
        thermal_expansion_per_k=to_si(block["thermal_expansion_per_degf"], "1/delta_degF", "1/K"),
    )
    return booms_study.Design(
        boom=boom,
        half_angle_rad=math.radians(block["v_half_angle_deg"]),
        altitude_m=to_si(block["altitude_km"], "km", "m"),
        earth_radius_m=to_si(block["earth_radius_km"], "km", "m"),
        surface_gravity_m_s2=to_si(block["earth_surface_gravity_km_per_s2"], "km/s**2", "m/s**2"),
        solar_pressure_pa=to_si(block["solar_pressure_lbf_per_ft2"], "lbf/ft**2", "Pa"),
        field=block["gravity_field"],
    )


def _stage_case(name: str) -> booms_study.SunCase:
    spec = config()["booms"]["cases"][name]
    return booms_study.SunCase(
        name=name,
        solar_effects=spec["solar_effects"],
        sun_angle_rad=math.radians(spec["sun_angle_deg"]),
        delta_t_max_k=to_si(spec["delta_t_max_degf"], "delta_degF", "K"),
    )


def _ft(value_m: float) -> float:
    return value_m / 0.3048


# Collocation at the configured tolerance (1e-8 relative residual) leaves the two paths' tips
# equal to round-off when they solve the same problem; 1e-9 relative allows for conversion
# factors taken in a different order.
SAME_SOLVE = 1e-9


@pytest.mark.parametrize("name", ["c", "e"])
def test_worst_cases_at_the_source_design_are_the_stage_cases(name):
    design = stage_design()
    solver = settings().solver
    stage = booms_study.solve_case(design, _stage_case(name), solver)
    got = analysed(source()).case(name)
    lead = stage.solutions[1]
    assert got.boom1_tip_normal_ft == pytest.approx(_ft(lead.tip_deflection_m()[0]), rel=SAME_SOLVE)
    tips = [abs(_ft(sol.tip_deflection_m()[0])) for sol in stage.solutions.values()]
    assert got.max_tip_normal_ft == pytest.approx(max(tips), rel=SAME_SOLVE)
    geometry = stage.geometry
    for field, stage_rad in [
        ("upper_half_angle_deg", geometry.upper_half_angle_rad),
        ("lower_half_angle_deg", geometry.lower_half_angle_rad),
    ]:
        assert getattr(got, field) == pytest.approx(math.degrees(stage_rad), rel=SAME_SOLVE)
    # the misalignment is zero to round-off with the sun on the x-axis
    assert got.misalignment_deg == pytest.approx(
        math.degrees(geometry.misalignment_rad), rel=SAME_SOLVE, abs=1e-9
    )
    env = booms_study.environment(design, _stage_case(name))
    chain = chain_equilibrium(design.boom, env, lead.theta0_rad, solver.chain_links[1], guess=lead)
    coriolis = gyroscopic_stability(design.boom, env, lead.theta0_rad, chain)
    # the chain's Newton solve ends at 1e-12; its eigenvalues agree far inside the exponents'
    # precision (lss.booms_stability.EXPONENT_PRECISION, 1e-2)
    assert got.lowest_frequency_over_orbit_rate_1 == pytest.approx(
        chain.lowest_frequency_ratio, rel=1e-6
    )
    assert got.stable is chain.stable is True
    assert got.damping_ratio_needed_1 == pytest.approx(
        coriolis.damping_ratio_needed, rel=0.0, abs=1e-6
    )


def test_the_worst_tip_is_the_sun_on_y_case_and_the_tightest_v_the_sun_on_x_case():
    """Sun on y adds solar and thermal bending to boom 1's gravity-gradient swing (Figure 23c);
    sun on x closes the lower V (Figure 23e: 'a closing of the lower v')."""
    got = analysed(source())
    assert got.worst_tip_case == "c"
    assert got.worst_tip_normal_ft == got.case("c").max_tip_normal_ft
    assert got.smallest_half_angle_case == "e"
    hot_x = got.case("e")
    assert got.smallest_half_angle_deg == hot_x.lower_half_angle_deg < hot_x.upper_half_angle_deg
    assert got.half_angle_kept_1 == got.smallest_half_angle_deg / source().v_half_angle_deg


def test_orbit_and_linear_theory_at_the_source_design_match_the_note():
    got = analysed(source())
    assert rounds_to_printed(got.orbit_rate_squared_per_s2, PUB["booms_omega_sq"]["published"])
    assert rounds_to_printed(got.linear_solar_term_ft, PUB["booms_lin_sp"]["published"])
    # The note multiplies out B and C rounded to three digits: its gravity-gradient and thermal
    # terms, and the sum (printed without its minus sign), move by under 0.2 %.
    for field, row in [
        ("linear_gravity_term_ft", "booms_lin_gg"),
        ("linear_thermal_term_ft", "booms_lin_th"),
    ]:
        assert getattr(got, field) == pytest.approx(PUB[row]["value"], rel=2e-3)
    assert -got.linear_tip_ft == pytest.approx(PUB["booms_lin_total"]["value"], rel=2e-3)
    assert got.linear_tip_ft == pytest.approx(
        got.linear_solar_term_ft + got.linear_gravity_term_ft + got.linear_thermal_term_ft,
        rel=1e-12,
    )
    # "clearly twice the tip deflection found in the computer solution"
    assert round(got.linear_over_elastica_1) == PUB["booms_lin_ratio"]["value"]
    design = stage_design()
    example = _stage_case(config()["booms"]["linear_example_case"])
    env = booms_study.environment(design, example)
    exact = booms.solve_boom(
        design.boom, env, design.half_angle_rad, **settings().solver.bvp_kwargs()
    )
    assert got.elastica_tip_ft == pytest.approx(_ft(exact.tip_deflection_m()[0]), rel=SAME_SOLVE)
    assert got.linear_over_elastica_1 == pytest.approx(
        got.linear_tip_ft / got.elastica_tip_ft, rel=1e-12
    )
    # 3 rho omega^2 l^4 / EI from the settings by hand
    length_m = source().length_ft * 0.3048
    lam = (
        3
        * settings().mass_per_length_kg_per_m
        * got.orbit_rate_squared_per_s2
        * length_m**4
        / settings().bending_stiffness_n_m2
    )
    assert got.gravity_parameter_1 == pytest.approx(lam, rel=1e-12)


# --- laws of length and altitude --------------------------------------------------------------


def test_a_longer_boom_deflects_more_and_the_linear_terms_follow_their_powers():
    """Eq A8: solar term A l^4/8EI, gravity term 11 B l^5/120EI, thermal term C l^2/2."""
    base = analysed(source())
    scale = 4.0 / 3.0
    longer = analysed(replace(source(), length_ft=source().length_ft * scale))
    for field, power in [
        ("linear_solar_term_ft", 4),
        ("linear_gravity_term_ft", 5),
        ("linear_thermal_term_ft", 2),
    ]:
        assert getattr(longer, field) == pytest.approx(
            getattr(base, field) * scale**power, rel=1e-12
        )
    # faster than linearly: the whole linear tip grows by more than the length does
    assert longer.linear_tip_ft / base.linear_tip_ft > scale**2 > scale
    assert abs(longer.elastica_tip_ft) > abs(base.elastica_tip_ft)
    assert longer.worst_tip_normal_ft > base.worst_tip_normal_ft
    assert longer.gravity_parameter_1 == pytest.approx(
        base.gravity_parameter_1 * scale**4, rel=1e-12
    )
    # the elastica's tension stiffening grows with the load: the linear theory overstates more
    assert longer.linear_over_elastica_1 > base.linear_over_elastica_1


def test_a_higher_orbit_lowers_the_gravity_gradient_as_the_inverse_cube_of_its_radius():
    base = analysed(source())
    higher_booms = replace(source(), altitude_km=10000.0)
    higher = analysed(higher_booms)
    earth_km = config()["booms"]["earth_radius_km"]
    cube = ((earth_km + source().altitude_km) / (earth_km + higher_booms.altitude_km)) ** 3
    assert higher.orbit_rate_squared_per_s2 == pytest.approx(
        base.orbit_rate_squared_per_s2 * cube, rel=1e-12, abs=0.0
    )
    assert higher.gravity_parameter_1 == pytest.approx(base.gravity_parameter_1 * cube, rel=1e-12)
    assert higher.linear_gravity_term_ft == pytest.approx(
        base.linear_gravity_term_ft * cube, rel=1e-12
    )
    # solar pressure and thermal bending do not depend on the orbit
    assert higher.linear_solar_term_ft == pytest.approx(base.linear_solar_term_ft, rel=1e-12)
    assert higher.linear_thermal_term_ft == pytest.approx(base.linear_thermal_term_ft, rel=1e-12)
    assert abs(higher.case("e").boom1_tip_normal_ft) < abs(base.case("e").boom1_tip_normal_ft)
    assert higher.half_angle_kept_1 > base.half_angle_kept_1


# --- the conclusion flag ----------------------------------------------------------------------


def test_the_source_design_keeps_its_v():
    got = analysed(source())
    assert got.required_half_angle_kept_1 == config()["booms"]["v_angle_retained_1"]
    assert got.v_angle_retained
    assert got.half_angle_kept_1 >= got.required_half_angle_kept_1


def test_a_long_boom_in_a_low_orbit_loses_its_v():
    """Negative control: 1000-ft booms at 2000 km (the note's longest boom, lowest orbit) fold
    toward the local vertical, three times the source's gravity gradient."""
    folded = analysed(replace(source(), length_ft=1000.0, altitude_km=2000.0))
    assert not folded.v_angle_retained
    assert folded.half_angle_kept_1 < folded.required_half_angle_kept_1
    assert folded.half_angle_kept_1 < analysed(source()).half_angle_kept_1


def test_the_flag_follows_the_configured_threshold():
    kept = analysed(source()).half_angle_kept_1
    stricter = replace(settings(), v_angle_retained_1=min(1.0, kept * 1.01))
    assert not design_booms.analyse_booms(source(), stricter).v_angle_retained
    looser = replace(settings(), v_angle_retained_1=kept * 0.99)
    assert design_booms.analyse_booms(source(), looser).v_angle_retained
