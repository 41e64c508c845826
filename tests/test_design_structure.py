"""The design's structure (studies.design_structure): at the source's design against the printed
values, each input's law, and the designs it refuses."""

from __future__ import annotations

import copy
import dataclasses
import itertools
import math
from pathlib import Path

import numpy as np
import pytest

from lss import loads as loads_lib
from lss.errors import DesignError
from pipeline.configcheck import read_config_file
from pipeline.scoring import printed_decimal
from studies import design_inputs
from studies import design_structure as ds
from studies import meteoroids as meteoroid_study
from tests.published import published

ROOT = Path(__file__).resolve().parents[1]
# Laws that hold exactly in the formulas (a power of a ratio of inputs): round-off only.
LAW_RELATIVE = 1e-10


@pytest.fixture(scope="module")
def config():
    return read_config_file(ROOT / "config" / "config.yaml")[0]


@pytest.fixture(scope="module")
def settings(config):
    return ds.structure_settings(config)


@pytest.fixture(scope="module")
def source(config):
    return design_inputs.source_design(config, "source")


@pytest.fixture(scope="module")
def at_source(source, settings):
    return ds.analyse_structure(source, settings)


def vary(design, section, **changes):
    """The design with keys of one section changed."""
    return dataclasses.replace(
        design, **{section: dataclasses.replace(getattr(design, section), **changes)}
    )


def half_unit(stage, key):
    """Half a unit of the printed value's last digit, relative to the value."""
    row = published(stage)[key]
    exponent = printed_decimal(row["published"]).as_tuple().exponent
    return 0.5 * 10.0**exponent / abs(row["value"])


def rounding_gap(config):
    """How far the design's exact arithmetic stands from the thesis's rounded inputs, relative:
    E/rho rounded to its configured digits and R = 577.35 m against spacing / sqrt(3). A stick
    quantity moves by at most the sum (H goes with their square root, the mass with H)."""
    sizing = config["sizing"]
    exact_ratio = sizing["youngs_modulus_pa"] / sizing["density_kg_per_m3"]
    digits = sizing["specific_stiffness_significant_digits"]
    rounded_ratio = float(f"{exact_ratio:.{digits}g}")
    exact_radius = config["members"]["stick_spacing_m"] / math.sqrt(3.0)
    # and the speed of light: exact (constants block) against the thesis's 3e8 m/s
    exact_light = config["constants"]["speed_of_light_m_per_s"]
    return (
        abs(exact_ratio / rounded_ratio - 1)
        + abs(exact_radius / sizing["radius_m"] - 1)
        + abs(exact_light / sizing["speed_of_light_m_per_s"] - 1)
    )


def near_printed(value, stage, key, extra=0.0):
    row = published(stage)[key]
    tolerance = half_unit(stage, key) + extra
    return abs(value / row["value"] - 1) <= tolerance


# ---------------------------------------------------------------- the source's design
def test_settings_come_from_the_listed_keys(config, settings):
    for key in ds.STRUCTURE_CONFIG_KEYS:
        block, name = key.split(".")
        assert name in config[block], key
    assert settings.speed_of_light_m_per_s == config["constants"]["speed_of_light_m_per_s"]
    assert settings.max_simultaneous_thrusters == config["loads"]["max_simultaneous_thrusters"]
    assert len(settings.thesis_cases) == len(config["loads"]["table_c11_cases"])
    changed = copy.deepcopy(config)
    changed["members"]["bay_count_step_1"] = 1
    assert ds.structure_settings(changed).member_bay_count_step == 1


def test_the_source_tube_stick_agrees_with_the_printed_values(config, at_source):
    """Sec. 4.2 and 4.4.4: H = 6.452 m, m_s = 11,753 kg, with elements 12,573 kg; within half
    the printed last digit plus the exact-versus-rounded gap of E/rho, R and c (about 8e-4)."""
    gap = rounding_gap(config)
    assert 1e-5 < gap < 1e-3  # the gap the docstring states: a real, small difference
    assert at_source.construction == "tube"
    # exact arithmetic, not the thesis's rounded R and E/rho
    stick = at_source.stick_design
    assert stick["radius_m"] == 1000.0 / math.sqrt(3.0)
    assert stick["specific_stiffness_m2_per_s2"] == 1.102e11 / 1522.0
    assert near_printed(at_source.stick_width_m, "sizing", "s42_tube_H", gap)
    assert near_printed(at_source.stick_structure_mass_kg, "sizing", "s42_tube_ms", gap)
    assert near_printed(at_source.stick_mass_kg, "members", "s444_stick_mass", gap)
    assert at_source.stick_design["stick_mass_kg"] == at_source.stick_mass_kg
    # negative control: the mass without the elements is not the printed 12,573 kg
    assert not near_printed(at_source.stick_structure_mass_kg, "members", "s444_stick_mass", gap)


def test_the_source_truss_stick_agrees_with_the_printed_values(config, source, settings):
    """Sec. 4.2's truss: H_s = 15.46 m, D_l = 6.943 cm, D_d = 3.711 cm, m_s = 1191 kg."""
    gap = rounding_gap(config)
    result = ds.analyse_structure(vary(source, "stick", construction="truss"), settings)
    truss = result.stick_design["truss"]
    assert near_printed(result.stick_width_m, "sizing", "s42_truss_Hs", gap)
    assert near_printed(100 * truss["D_longeron_m"], "sizing", "s42_truss_Dl", gap)
    assert near_printed(100 * truss["D_diagonal_m"], "sizing", "s42_truss_Dd", gap)
    assert near_printed(result.stick_structure_mass_kg, "sizing", "s42_truss_ms", gap)
    # H_s is the integer-bay spacing of Eq 2.14: 2L / (b tan phi)
    expected = 250.0 / (result.stick_bays * math.tan(math.radians(30.0)))
    assert result.stick_width_m == pytest.approx(expected, rel=LAW_RELATIVE)
    assert result.longeron_buckling_factor_1 > 1.0 and result.diagonal_buckling_factor_1 > 1.0
    assert result.members["members"]["stick"]["construction"] == "truss"


def test_the_accuracy_margin_is_the_allowed_error_over_eq_2_4(source, settings, at_source):
    """Independent Eq 2.4: eps = k g(delta) Q0 L^4 / (E I), Q0 = (m_s / 2s) Omega^2 R."""
    g = source.stick.imperfection_1 / (1 + source.stick.imperfection_1)
    load = at_source.stick_mass_kg / 1000.0 * source.spin.spin_rate_rad_s**2
    load *= source.geometry.radius_m
    stiffness = source.material.youngs_modulus_pa * at_source.stick_design["tube"]["I_m4"]
    error = source.stick.error_coefficient_1 * g * load * 125.0**4 / stiffness
    allowed = (
        source.antenna.accuracy_wavelength_fraction_1
        * settings.speed_of_light_m_per_s
        / source.antenna.wave_frequency_hz
    )
    assert at_source.accuracy_margin_1 == pytest.approx(allowed / error, rel=LAW_RELATIVE)
    # a single m_r update sizes for a slightly heavier stick than it is: above the 1.5 margin
    assert source.stick.load_margin_1 < at_source.accuracy_margin_1 < 1.01 * 1.5


def test_the_source_thruster_loads_agree_with_the_printed_values(config, at_source):
    """Sec. 4.3.2's worst compressions (4.50, 4.44, 5.75 N) from Table C-11's cases: within the
    configured gap of the thesis's FE listing (loads.fe_listing_gap_n, ledger loads-c11-*)."""
    bound = config["loads"]["fe_listing_gap_n"]
    for kind, key in (("stick", "S432_stick"), ("cross", "S432_cross"), ("diagonal", "S432_diag")):
        value = getattr(at_source, f"thesis_case_{kind}_load_n")
        assert abs(value - published("loads")[key]["value"]) <= bound, kind
        assert getattr(at_source, f"design_{kind}_load_n") == pytest.approx(
            3.0 * value, rel=LAW_RELATIVE
        )
    assert at_source.design_loads["convention"] == "thesis"
    assert at_source.design_loads["variants"]["exact"]["factor"] == config["loads"]["exact_factor"]


def test_the_exact_envelope_bounds_every_combination(source, at_source):
    """The exact envelope is at least as compressive as every combination of thrusters at the
    thesis's hinge points 3 and 6 (all 3^6 states, superposed from six single-thruster nodal
    solves), hence as Table C-11's cases."""
    geometry = source.geometry
    model = loads_lib.NineMassModel(
        geometry.half_stick_length_m, geometry.radius_m, at_source.stick_mass_kg
    )
    thrust = source.support_truss.thrust_n
    kinds = loads_lib.member_types()
    singles = []
    for node, axis in loads_lib.all_thrusters([3, 6]):
        force = [0.0, 0.0, 0.0]
        force[axis] = thrust
        singles.append(loads_lib.thruster_member_forces(model, {node: tuple(force)}))
    states = np.array(list(itertools.product((-1, 0, 1), repeat=len(singles))), dtype=float)
    worst = (np.array(singles).T @ states.T).min(axis=1)
    scale = thrust * 1e-9
    for kind in loads_lib.MEMBER_TYPES:
        enumerated = -min(worst[j] for j in range(loads_lib.N_MEMBERS) if kinds[j] == kind)
        exact = getattr(at_source, f"exact_{kind}_load_n")
        thesis = getattr(at_source, f"thesis_case_{kind}_load_n")
        assert exact >= enumerated - scale, kind
        assert enumerated >= thesis - scale, kind
        assert at_source.required_load_factor_by_type[kind] == pytest.approx(exact / thesis)
    assert at_source.required_load_factor_1 == max(at_source.required_load_factor_by_type.values())


def test_the_thesis_factor_is_judged_against_the_exact_envelope(source, settings, at_source):
    """The factor 3 does not cover all 27 thrusters firing; a factor just above the required
    one does, just below does not (negative control)."""
    assert at_source.required_load_factor_1 > 3.0
    assert not at_source.load_factor_sufficient
    needed = at_source.required_load_factor_1
    for factor, sufficient in ((needed * 1.001, True), (needed * 0.999, False)):
        result = ds.analyse_structure(
            vary(source, "support_truss", thruster_load_factor_1=factor), settings
        )
        assert result.load_factor_sufficient is sufficient
        assert result.required_load_factor_1 == pytest.approx(needed, rel=LAW_RELATIVE)
    # with one thruster at a time, the envelope is the largest single influence: covered by 3
    one = dataclasses.replace(settings, max_simultaneous_thrusters=1)
    single = ds.analyse_structure(source, one)
    assert single.load_factor_sufficient
    assert all(k >= 1 for k in at_source.load_factor_covers_firing_by_type.values())
    assert all(k < 27 for k in at_source.load_factor_covers_firing_by_type.values())


def test_the_source_members_agree_with_the_printed_values(config, at_source):
    """Sec. 4.4.2-4.4.4: b = 1060 and 1050, H = 1.634 and 1.844 m, the cross member's 146.6 kg
    (plus the relative gap of our 3 x 4.45 N to the thesis's 3 x 4.44 N: the mass rises more
    slowly than the load), the 551.5 N cord load, the 1 mm cord of about 1 kg."""
    printed = published("members")
    assert at_source.cross_member_bays == printed["s442_bays_cross"]["value"]
    assert at_source.diagonal_member_bays == printed["s443_bays_diagonal"]["value"]
    members = at_source.members["members"]
    assert near_printed(members["cross"]["H_m"], "members", "s442_H_cross")
    assert near_printed(members["diagonal"]["H_m"], "members", "s443_H_diagonal")
    load_gap = at_source.design_cross_load_n / printed["s442_load_cross"]["value"] - 1
    assert 0 < load_gap < 0.01
    assert near_printed(at_source.cross_member_mass_kg, "members", "s442_mass_cross", load_gap)
    gap = rounding_gap(config)
    assert near_printed(at_source.cord_design_load_n, "members", "s444_tension_load", gap)
    assert at_source.cord_diameter_m * 1e3 == printed["s444_cord_diameter"]["value"]
    assert near_printed(at_source.cord_mass_kg, "members", "s444_cord_mass")
    assert members["diagonal"]["length_m"] == pytest.approx(math.hypot(1000.0, 500.0))
    assert (at_source.cross_member_count, at_source.diagonal_member_count) == (9, 6)
    assert at_source.cord_count == 6  # the joints at z = +-250 m


def test_the_mass_budget_adds_up(source, at_source):
    elements = source.antenna.element_mass_per_length_kg_per_m * source.geometry.stick_length_m
    support = (
        9 * at_source.cross_member_mass_kg
        + 6 * at_source.diagonal_member_mass_kg
        + 6 * at_source.cord_mass_kg
    )
    assert at_source.support_truss_mass_kg == pytest.approx(support, rel=LAW_RELATIVE)
    sticks = 3 * (1 + source.stick.joint_mass_fraction_1) * at_source.stick_structure_mass_kg
    total = sticks + 3 * elements + support
    assert at_source.total_structure_mass_kg == pytest.approx(total, rel=LAW_RELATIVE)
    assert at_source.stick_mass_with_joints_kg == pytest.approx(
        at_source.stick_mass_kg + 0.15 * at_source.stick_structure_mass_kg, rel=LAW_RELATIVE
    )


def test_the_interfaces_carry_the_documented_keys(at_source, config):
    """CONTRIBUTING.md's interface keys, and a downstream study takes the members unchanged."""
    stick = at_source.stick_design
    assert {"spin_rate_rad_s", "segment_length_m", "stick_length_m", "radius_m"} <= set(stick)
    assert {"element_mass_per_length_kg_per_m", "tube", "truss", "design"} <= set(stick)
    assert {"H_m", "t_m", "mass_kg", "A_m2", "I_m4"} <= set(stick["tube"])
    assert {"H_m", "bays", "phi_deg", "D_longeron_m", "D_diagonal_m"} <= set(stick["truss"])
    loads = at_source.design_loads
    assert {"convention", "factor", "stick_n", "cross_n", "diagonal_n"} <= set(loads)
    members = at_source.members["members"]
    assert set(members) == {"stick", "cross", "diagonal", "tension"}
    for record in members.values():
        assert {"length_m", "count", "A_m2", "I_m4", "mass_per_length_kg_per_m"} <= set(record)
        assert {"mass_kg", "E_pa", "rods"} <= set(record)
    printed = published("meteoroids")
    inputs = meteoroid_study.build_inputs(
        config["meteoroids"],
        members,
        printed["ch4-rate-per-second"]["value"],
        printed["ch4-rate-exponent"]["value"],
    )
    assert inputs is not None


# ------------------------------------------------------------------------------- the laws
@pytest.fixture(scope="module")
def plain(source):
    """The source's design sized with m_r = 0, so that the stick follows Eq 2.6 alone."""
    return vary(source, "stick", mass_ratio_mode="none")


def tube_gyration(result):
    tube = result.stick_design["tube"]
    return tube["I_m4"] / tube["A_m2"]


@pytest.fixture(scope="module")
def plain_result(plain, settings):
    return ds.analyse_structure(plain, settings)


def test_the_required_gyration_ratio_goes_with_the_fourth_power_of_the_segment(
    plain, plain_result, settings
):
    base = plain_result
    doubled = ds.analyse_structure(vary(plain, "geometry", segment_length_m=500.0), settings)
    assert tube_gyration(doubled) / tube_gyration(base) == pytest.approx(16.0, rel=LAW_RELATIVE)
    assert doubled.stick_segments == 2 and doubled.cord_count == 0


def test_the_stick_mass_goes_with_the_square_root_of_the_frequency(plain, plain_result, settings):
    base = plain_result
    frequency = 4.0 * plain.antenna.wave_frequency_hz
    higher = ds.analyse_structure(vary(plain, "antenna", wave_frequency_hz=frequency), settings)
    ratio = higher.stick_structure_mass_kg / base.stick_structure_mass_kg
    assert ratio == pytest.approx(2.0, rel=LAW_RELATIVE)


def test_the_stick_mass_goes_with_the_spin_rate(plain, plain_result, source, settings, at_source):
    base = plain_result
    rate = 2.0 * plain.spin.spin_rate_rev_per_hr
    faster = ds.analyse_structure(vary(plain, "spin", spin_rate_rev_per_hr=rate), settings)
    ratio = faster.stick_structure_mass_kg / base.stick_structure_mass_kg
    assert ratio == pytest.approx(2.0, rel=LAW_RELATIVE)
    # with the elements' mass fed back (the thesis's single update) it still rises
    at_rate = ds.analyse_structure(vary(source, "spin", spin_rate_rev_per_hr=rate), settings)
    assert at_rate.stick_mass_kg > at_source.stick_mass_kg


def test_the_spacing_moves_the_radius_driven_results(plain, plain_result, settings):
    """R = spacing / sqrt(3): H^2 goes with R, the cross members are the spacing long, the
    diagonals hypot(spacing, s); the thruster loads change with the geometry."""
    base = plain_result
    wide = ds.analyse_structure(vary(plain, "geometry", stick_spacing_m=2000.0), settings)
    assert wide.stick_design["radius_m"] == pytest.approx(2000.0 / math.sqrt(3.0))
    assert tube_gyration(wide) / tube_gyration(base) == pytest.approx(2.0, rel=LAW_RELATIVE)
    members = wide.members["members"]
    assert members["cross"]["length_m"] == pytest.approx(2000.0)
    assert members["diagonal"]["length_m"] == pytest.approx(math.hypot(2000.0, 500.0))
    assert wide.exact_diagonal_load_n != pytest.approx(base.exact_diagonal_load_n, rel=1e-3)
    assert wide.cross_member_mass_kg > base.cross_member_mass_kg  # a longer column


def test_the_spin_tension_goes_with_the_mass_the_spin_squared_and_the_radius(
    source, settings, at_source
):
    """Eq 4.9 with equal shares over the five levels: T = m_s Omega^2 R / (5 x 2 cos 30 deg)."""
    cases = [
        (source, at_source),
        (vary(source, "spin", spin_rate_rev_per_hr=6.0), None),
        (vary(source, "geometry", stick_spacing_m=1500.0), None),
    ]
    for design, known in cases:
        result = known or ds.analyse_structure(design, settings)
        centrifugal = (
            result.stick_mass_kg * design.spin.spin_rate_rad_s**2 * design.geometry.radius_m
        )
        expected = centrifugal / (5 * 2 * math.cos(math.radians(30.0)))
        assert result.cross_spin_tension_n == pytest.approx(expected, rel=LAW_RELATIVE)
        cord_load = design.support_truss.cord_safety_factor_1 * expected
        assert result.cord_design_load_n == pytest.approx(cord_load, rel=LAW_RELATIVE)


def test_the_thruster_loads_scale_with_the_thrust_and_ignore_the_stick_mass(
    source, settings, at_source
):
    base = at_source
    doubled = ds.analyse_structure(vary(source, "support_truss", thrust_n=8.9), settings)
    for kind in ("stick", "cross", "diagonal"):
        for family in ("design", "exact", "thesis_case"):
            name = f"{family}_{kind}_load_n"
            assert getattr(doubled, name) == pytest.approx(2 * getattr(base, name), rel=1e-9)
    assert doubled.cross_member_mass_kg > base.cross_member_mass_kg
    # the spin-up case (Omega = 0): the inertial reactions share the thrust by mass ratios only
    light = ds.analyse_structure(
        vary(source, "antenna", element_mass_per_length_kg_per_m=0.0), settings
    )
    assert light.stick_mass_kg < base.stick_mass_kg
    assert light.exact_diagonal_load_n == pytest.approx(base.exact_diagonal_load_n, rel=1e-9)


def test_the_exact_convention_sizes_the_members_for_the_envelope(source, settings, at_source):
    exact = ds.analyse_structure(vary(source, "support_truss", load_convention="exact"), settings)
    assert exact.design_cross_load_n == pytest.approx(
        settings.exact_load_factor_1 * at_source.exact_cross_load_n, rel=LAW_RELATIVE
    )
    assert exact.members["load_convention"] == "exact"
    assert exact.support_truss_mass_kg > at_source.support_truss_mass_kg


def test_more_segments_put_cords_at_every_other_joint(source, settings):
    """Eight 125 m segments: joints at z = -500 ... 500 m every 125 m; the support truss takes
    three, the six others carry cords (18), and each of the nine levels a ninth of m_s."""
    result = ds.analyse_structure(vary(source, "geometry", segment_length_m=125.0), settings)
    assert result.cord_count == 18 and result.stick_segments == 8
    centrifugal = result.stick_mass_kg * source.spin.spin_rate_rad_s**2 * 1000.0 / math.sqrt(3)
    expected = centrifugal / (9 * 2 * math.cos(math.radians(30.0)))
    assert result.cross_spin_tension_n == pytest.approx(expected, rel=LAW_RELATIVE)
    six = ds.analyse_structure(vary(source, "geometry", segment_length_m=1000.0 / 6), settings)
    assert six.stick_segments == 6  # 1000 / (1000/6) is six to round-off, not refused


# ---------------------------------------------------------------------- refused designs
@pytest.mark.parametrize(
    ("section", "changes", "key", "words"),
    [
        ("geometry", {"segment_length_m": 1500.0}, "design.geometry.segment_length_m", "longer"),
        ("geometry", {"segment_length_m": 300.0}, "design.geometry.segment_length_m", "whole"),
        ("geometry", {"segment_length_m": 249.999}, "design.geometry.segment_length_m", "whole"),
        ("geometry", {"segment_length_m": 1000.0 / 3}, "design.geometry.segment_length_m", "even"),
        ("geometry", {"stick_spacing_m": 0.0}, "design.geometry.stick_spacing_m", "positive"),
        ("spin", {"spin_rate_rev_per_hr": 0.0}, "design.spin.spin_rate_rev_per_hr", "no solution"),
        ("stick", {"imperfection_1": 0.0}, "design.stick.imperfection_1", "positive"),
        ("stick", {"construction": "box"}, "design.stick.construction", "tube, truss"),
        ("stick", {"diagonal_angle_deg": 90.0}, "design.stick.diagonal_angle_deg", "90"),
        ("stick", {"mass_ratio_mode": "twice"}, "design.stick.mass_ratio_mode", "one of"),
        ("support_truss", {"load_convention": "x"}, "design.support_truss.load_convention", "one"),
        ("support_truss", {"thrust_n": -1.0}, "design.support_truss.thrust_n", "positive"),
        ("antenna", {"element_mass_per_length_kg_per_m": -0.1}, "element_mass", "below zero"),
    ],
)
def test_a_design_that_cannot_be_built_is_refused_with_its_key(
    source, settings, section, changes, key, words
):
    bad = vary(source, section, **changes)
    problems = ds.design_problems(bad)
    assert len(problems) == 1 and key in problems[0] and words in problems[0], problems
    with pytest.raises(DesignError, match=key.replace(".", r"\.")):
        ds.analyse_structure(bad, settings)


def test_the_source_design_has_no_problems(source):
    assert ds.design_problems(source) == []


def test_a_truss_too_wide_for_one_bay_is_refused_with_the_spin_rate(source, settings):
    """At 800 rev/hr the truss would be wider than 2L / tan(phi): no bay fits the segment. The
    tube of the same design is still built (the truss entry of the interface is then null)."""
    fast = vary(source, "spin", spin_rate_rev_per_hr=800.0)
    tube = ds.analyse_structure(fast, settings)
    assert tube.stick_design["truss"] is None
    truss = vary(fast, "stick", construction="truss")
    assert ds.design_problems(truss) == []
    with pytest.raises(DesignError, match=r"design\.spin\.spin_rate_rev_per_hr"):
        ds.analyse_structure(truss, settings)


def test_a_wall_thicker_than_the_tube_allows_is_refused(source, settings):
    thick = vary(source, "material", wall_thickness_m=4.0)  # H = 6.45 m: not two 4 m walls
    assert ds.design_problems(thick) == []
    with pytest.raises(DesignError, match=r"design\.material\.wall_thickness_m"):
        ds.analyse_structure(thick, settings)


def test_settings_without_a_thesis_case_are_refused(config):
    changed = copy.deepcopy(config)
    changed["loads"]["table_c11_cases"] = [
        case for case in changed["loads"]["table_c11_cases"] if case["row"] != "diag_min"
    ]
    with pytest.raises(ValueError, match=r"loads\.table_c11_cases.*diag_min"):
        ds.structure_settings(changed)
