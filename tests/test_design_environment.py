"""The design's meteoroid risk and spin-axis pointing (studies.design_environment) at the source's
design, against the meteoroid stage's study, closed forms written out here, and the spin stage's
full 24-hour integration.

The stick design is computed in-process by the sizing library at the source's design, in the
shape of ``stick_design.json`` (the keys the analysis reads); the members are a structure in the
shape of ``members.json`` with one family of each kind (stick tube, truss columns of longerons
and lacing, cords). The end-to-end check on the interfaces the stages themselves write is the
slow test at the end.
"""

from __future__ import annotations

import dataclasses
import math
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pytest

from lss import sizing
from lss import spin_precession as precession
from lss.errors import DesignError
from pipeline.configcheck import read_config_file
from studies import design_environment as env
from studies import meteoroids as meteoroid_study
from studies.design_inputs import source_design
from tests.published import published

# the stage scripts chained in-process, as the build chains them (slow)
from tests.test_interfaces import built, config  # noqa: F401

ROOT = Path(__file__).resolve().parents[1]
CONFIG = read_config_file(ROOT / "config" / "config.yaml")[0]
DESIGN = source_design(CONFIG, "source")
# Four families in the shape of members.json: a tube stick, truss-column cross members and
# diagonals (three longerons and their lacing), single cords.
MEMBERS = {
    "stick": {
        "count": 3,
        "rods": [
            {"role": "tube", "diameter_m": 6.0, "count": 4, "length_m": 250.0},
        ],
    },
    "cross": {
        "count": 9,
        "rods": [
            {"role": "longeron", "diameter_m": 0.005, "count": 3, "length_m": 1000.0},
            {"role": "diagonal", "diameter_m": 0.0014, "count": 6000, "length_m": 1.9},
        ],
    },
    "diagonal": {
        "count": 6,
        "rods": [
            {"role": "longeron", "diameter_m": 0.006, "count": 3, "length_m": 1118.0},
            {"role": "diagonal", "diameter_m": 0.0016, "count": 6300, "length_m": 2.1},
        ],
    },
    "tension": {
        "count": 6,
        "rods": [{"role": "cord", "diameter_m": 0.001, "count": 1, "length_m": 1000.0}],
    },
}
# A life short enough that the probability of a fracture is well below one.
SHORT_LIFE_YEARS = 0.01


def stick_design_of(design, spin_rate_rad_s=None) -> dict:
    """The sizing stage's stick design at ``design`` (the keys the pointing reads), its tube and
    truss sized by lss.sizing at the design's spin rate (or ``spin_rate_rad_s``: the same
    structure handed on as if spun at another rate)."""
    cfg = CONFIG["sizing"]
    basis = sizing.basis_from_config(cfg)
    rate = design.spin.spin_rate_rad_s
    segment = design.geometry.segment_length_m
    tube = sizing.design_tube(basis, rate, segment, design.stick.mass_ratio_mode)
    truss = sizing.design_truss(
        basis, rate, segment, design.stick.diagonal_angle_deg, design.stick.mass_ratio_mode
    )
    chosen = tube if design.stick.construction == "tube" else truss
    return {
        "design": design.stick.construction,
        "stick_length_m": basis.stick_length_m,
        "spin_rate_rad_s": rate if spin_rate_rad_s is None else spin_rate_rad_s,
        "tube": {"H_m": tube.H_m, "mass_kg": tube.mass_kg},
        "truss": {"H_m": truss.H_m, "mass_kg": truss.mass_kg},
        "element_mass_kg": basis.element_mass_kg,
        "joint_mass_fraction": cfg["joint_mass_fraction_1"],
        "stick_mass_includes_elements": True,
        "stick_mass_kg": chosen.mass_kg + basis.element_mass_kg,
    }


def spun_at(design, rate_rev_per_hr: float, **spin_changes):
    """``design`` with its spin block changed (rate and any other field)."""
    spin = dataclasses.replace(design.spin, spin_rate_rev_per_hr=rate_rev_per_hr, **spin_changes)
    return dataclasses.replace(design, spin=spin)


@pytest.fixture(scope="module")
def meteoroid_settings():
    return env.meteoroid_settings(CONFIG)


@pytest.fixture(scope="module")
def pointing_settings():
    return env.pointing_settings(CONFIG)


@pytest.fixture(scope="module")
def stick_design():
    return stick_design_of(DESIGN)


@pytest.fixture(scope="module")
def pointing(stick_design, pointing_settings):
    return env.spin_axis_pointing(DESIGN, stick_design, pointing_settings)


# --- settings -----------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("build", "keys"),
    [
        (env.meteoroid_settings, env.METEOROID_CONFIG_KEYS),
        (env.pointing_settings, env.POINTING_CONFIG_KEYS),
    ],
)
def test_the_listed_keys_are_all_the_settings_read_and_each_is_needed(build, keys):
    assert build(env.config_subset(CONFIG, keys)) == build(CONFIG)
    for left_out in keys:
        subset = env.config_subset(CONFIG, tuple(k for k in keys if k != left_out))
        with pytest.raises(KeyError):
            build(subset)


# --- meteoroid risk -----------------------------------------------------------------------------


def stage_structure(members, life_years):
    """The meteoroid stage's study run on ``members`` with the life set to ``life_years``."""
    rows = published("meteoroids")
    block = {**CONFIG["meteoroids"], "mission_life_years": life_years}
    inputs = meteoroid_study.build_inputs(
        block,
        members,
        rows["ch4-rate-per-second"]["value"],
        rows["ch4-rate-exponent"]["value"],
    )
    return meteoroid_study.run(inputs)


@pytest.mark.parametrize("life_years", [DESIGN.meteoroids.mission_life_years, SHORT_LIFE_YEARS])
def test_risk_is_the_meteoroid_stage_structure_risk(meteoroid_settings, life_years):
    risk = env.meteoroid_risk(MEMBERS, life_years, meteoroid_settings)
    stage = stage_structure(MEMBERS, life_years)
    # the same functions on the same rods: the same bits
    assert risk.expected_fractures_1 == stage.structure_expected
    assert risk.fracture_probability_1 == stage.structure_probability
    assert list(risk.rod_sets) == stage.risk


def test_expected_fractures_follow_the_rate_law_written_out(meteoroid_settings):
    """N = c (d / 1 cm)^(1 - gamma/a) x total length x life, c the rate of a 1 cm rod per metre
    (the stage's law coefficient), the exponent from the configured gamma and a."""
    block = CONFIG["meteoroids"]
    exponent = 1.0 - block["flux_mass_exponent"] / block["penetration_mass_exponent"]
    coefficient = stage_structure(MEMBERS, SHORT_LIFE_YEARS).rate_per_m_s
    life_s = SHORT_LIFE_YEARS * block["seconds_per_year_s"]
    by_family = {}
    for family, member in MEMBERS.items():
        by_family[family] = sum(
            coefficient
            * (rod["diameter_m"] / 0.01) ** exponent
            * member["count"]
            * rod["count"]
            * rod["length_m"]
            * life_s
            for rod in member["rods"]
        )
    risk = env.meteoroid_risk(MEMBERS, SHORT_LIFE_YEARS, meteoroid_settings)
    assert risk.expected_fractures_by_family_1 == pytest.approx(by_family, rel=1e-10, abs=0.0)
    assert risk.expected_fractures_1 == pytest.approx(sum(by_family.values()), rel=1e-10, abs=0.0)
    worst = max(by_family, key=by_family.__getitem__)
    assert risk.most_at_risk_family == worst
    assert risk.most_at_risk_family_expected_fractures_1 == pytest.approx(
        by_family[worst], rel=1e-10, abs=0.0
    )
    assert risk.rod_sets_below_flux_model == 0


def test_expected_fractures_grow_linearly_with_life_and_p_is_poisson(meteoroid_settings):
    short = env.meteoroid_risk(MEMBERS, SHORT_LIFE_YEARS, meteoroid_settings)
    longer = env.meteoroid_risk(MEMBERS, 2.5 * SHORT_LIFE_YEARS, meteoroid_settings)
    assert longer.expected_fractures_1 == pytest.approx(
        2.5 * short.expected_fractures_1, rel=1e-12, abs=0.0
    )
    for family, expected in short.expected_fractures_by_family_1.items():
        assert longer.expected_fractures_by_family_1[family] == pytest.approx(
            2.5 * expected, rel=1e-12, abs=0.0
        )
    for risk in (short, longer):
        n = risk.expected_fractures_1
        assert 0.05 < risk.fracture_probability_1 < 0.95, "the life puts P in its curved part"
        assert risk.fracture_probability_1 == pytest.approx(-math.expm1(-n), rel=1e-14, abs=0.0)
        # negative control: the linear estimate overstates it
        assert risk.fracture_probability_1 < n


def test_a_structure_without_rods_has_no_risk(meteoroid_settings):
    risk = env.meteoroid_risk({}, SHORT_LIFE_YEARS, meteoroid_settings)
    assert (risk.expected_fractures_1, risk.fracture_probability_1) == (0.0, 0.0)
    assert risk.most_at_risk_family is None
    assert risk.expected_fractures_by_family_1 == {}


# --- spin-axis pointing -------------------------------------------------------------------------


def test_drift_is_the_torque_over_the_angular_momentum_written_out(pointing, stick_design):
    """H = I_zz Omega with I_zz = M R^2, M = 3 (1 + joints) m_s, R = spacing / sqrt(3); the daily
    tilt tau day / H (small angle), the week seven days of it (linear rule), budget 1/(1 + 0.2)."""
    radius = DESIGN.geometry.stick_spacing_m / math.sqrt(3.0)
    mass = 3.0 * (1.0 + stick_design["joint_mass_fraction"]) * stick_design["stick_mass_kg"]
    omega = DESIGN.spin.spin_rate_rev_per_hr * 2.0 * math.pi / 3600.0
    momentum = mass * radius**2 * omega
    assert pointing.angular_momentum_n_m_s == pytest.approx(momentum, rel=1e-12, abs=0.0)
    daily = math.degrees(pointing.solar_torque_n_m * 86400.0 / momentum)
    assert pointing.daily_drift_deg == pytest.approx(daily, rel=1e-9, abs=0.0)
    assert (CONFIG["spin"]["extrapolation_rule"], CONFIG["spin"]["budget_rule"]) == (
        "linear",
        "divide",
    ), "the configuration changed the rules this check writes out"
    weekly = daily * DESIGN.spin.attitude_adjustment_interval_days
    assert pointing.drift_per_interval_deg == pytest.approx(weekly, rel=1e-9, abs=0.0)
    budget = DESIGN.spin.pointing_requirement_deg / (1.0 + DESIGN.spin.other_sources_allowance_1)
    assert pointing.budget_deg == pytest.approx(budget, rel=1e-15, abs=0.0)
    assert pointing.margin_vs_budget_1 == pytest.approx((budget - weekly) / budget, rel=1e-12)
    assert pointing.meets_pointing_budget is True
    assert pointing.stick_diameter_m == stick_design["tube"]["H_m"]
    # the sun at the June solstice of the stage's epoch stands about 23.4 deg above the equator
    assert 23.0 < pointing.sun_declination_deg < 23.5


def test_drift_falls_as_one_over_the_spin_rate_at_a_fixed_torque(pointing, pointing_settings):
    """Gyroscopic stiffness: the same structure (same torque) spun faster drifts as 1/Omega."""
    for factor in (0.5, 2.0, 3.0):
        faster = spun_at(DESIGN, factor * DESIGN.spin.spin_rate_rev_per_hr)
        other = env.spin_axis_pointing(
            faster,
            stick_design_of(DESIGN, spin_rate_rad_s=faster.spin.spin_rate_rad_s),
            pointing_settings,
        )
        assert other.solar_torque_n_m == pointing.solar_torque_n_m
        assert other.daily_drift_deg == pytest.approx(
            pointing.daily_drift_deg / factor, rel=1e-9, abs=0.0
        )
        # the least rate is a property of the structure and the budget, not of the rate spun
        assert other.least_spin_rate_rev_per_hr == pytest.approx(
            pointing.least_spin_rate_rev_per_hr, rel=1e-12, abs=0.0
        )


def test_a_longer_adjustment_interval_grows_the_drift_linearly(
    pointing, stick_design, pointing_settings
):
    for factor in (2.0, 3.5):
        interval = factor * DESIGN.spin.attitude_adjustment_interval_days
        longer = spun_at(
            DESIGN, DESIGN.spin.spin_rate_rev_per_hr, attitude_adjustment_interval_days=interval
        )
        other = env.spin_axis_pointing(longer, stick_design, pointing_settings)
        assert other.daily_drift_deg == pointing.daily_drift_deg
        assert other.drift_per_interval_deg == pytest.approx(
            factor * pointing.drift_per_interval_deg, rel=1e-12, abs=0.0
        )
    # the random-walk reading grows with the square root of the interval instead
    walk = dataclasses.replace(pointing_settings, extrapolation_rule="random_walk")
    one = env.spin_axis_pointing(DESIGN, stick_design, walk)
    doubled = env.spin_axis_pointing(
        spun_at(
            DESIGN,
            DESIGN.spin.spin_rate_rev_per_hr,
            attitude_adjustment_interval_days=2.0 * DESIGN.spin.attitude_adjustment_interval_days,
        ),
        stick_design,
        walk,
    )
    assert doubled.drift_per_interval_deg == pytest.approx(
        math.sqrt(2.0) * one.drift_per_interval_deg, rel=1e-12, abs=0.0
    )


def test_a_design_that_misses_the_budget_is_reported_as_missing_it(
    pointing, stick_design, pointing_settings
):
    # a requirement a tenth of what the week's drift and the allowance need
    needed = pointing.drift_per_interval_deg * (1.0 + DESIGN.spin.other_sources_allowance_1)
    strict = spun_at(
        DESIGN, DESIGN.spin.spin_rate_rev_per_hr, pointing_requirement_deg=0.1 * needed
    )
    missed = env.spin_axis_pointing(strict, stick_design, pointing_settings)
    assert missed.meets_pointing_budget is False
    assert missed.margin_vs_budget_1 < 0.0
    assert missed.margin_vs_requirement_1 < 0.0
    # the least rate that meets the strict budget lies tenfold above the rate spun
    assert missed.least_spin_rate_rev_per_hr == pytest.approx(
        10.0 * DESIGN.spin.spin_rate_rev_per_hr, rel=1e-9, abs=0.0
    )
    assert missed.least_spin_rate_spin_averaged is True
    # the source's budget is met down to a rate turning less than once a day: the averaged
    # path is flagged as not holding there
    assert pointing.least_spin_rate_rev_per_hr < 1.0 / 24.0
    assert pointing.least_spin_rate_spin_averaged is False
    # just below and just above the least rate, the same structure misses and meets
    least = pointing.least_spin_rate_rev_per_hr
    for factor, meets in ((0.99, False), (1.01, True)):
        spun = spun_at(DESIGN, factor * least)
        case = env.spin_axis_pointing(
            spun,
            stick_design_of(DESIGN, spin_rate_rad_s=spun.spin.spin_rate_rad_s),
            pointing_settings,
        )
        assert case.meets_pointing_budget is meets, factor


def test_a_truss_stick_is_the_cylinder_of_its_envelope(stick_design, pointing_settings):
    truss = {**stick_design, "design": "truss"}
    result = env.spin_axis_pointing(DESIGN, truss, pointing_settings)
    assert result.stick_diameter_m == stick_design["truss"]["H_m"]
    assert result.stick_surface == env.STICK_SURFACES["truss"]


def test_an_interface_of_another_design_is_refused(stick_design, pointing_settings):
    for key, scale in (("stick_length_m", 1.5), ("spin_rate_rad_s", 0.5)):
        other = {**stick_design, key: scale * stick_design[key]}
        with pytest.raises(DesignError, match=key):
            env.spin_axis_pointing(DESIGN, other, pointing_settings)
    with pytest.raises(DesignError, match="construction"):
        env.spin_axis_pointing(DESIGN, {**stick_design, "design": "lattice"}, pointing_settings)


def test_the_spin_averaged_path_agrees_with_the_stage_24_hour_integration(pointing, stick_design):
    """The spin stage's integration (solar torque over the day's sun, gravity gradient on the
    centre-of-mass excursion, dop853) of the same body: the averaged path is within 1 %."""
    cfg = CONFIG["spin"]
    optics = precession.Optics(
        cfg["solar_momentum_flux_pa"],
        cfg["opacity_1"],
        cfg["specular_reflection_1"],
        cfg["diffuse_reflection_1"],
    )
    epoch = precession.days_since_j2000(
        datetime.fromisoformat(cfg["epoch_utc"]).replace(tzinfo=UTC)
    )
    duration = cfg["duration_hr"] * 3600.0
    sun, _ = precession.sun_direction_eci(epoch + np.linspace(0.0, duration / 86400.0, 25))
    declination = np.arcsin(sun[:, 2])
    margin = math.radians(cfg["declination_table_margin_deg"])
    geometry = precession.ThreeCylinders(
        0.5 * pointing.stick_diameter_m,
        0.5 * DESIGN.geometry.stick_length_m,
        DESIGN.geometry.radius_m,
        math.radians(cfg["first_cylinder_azimuth_deg"]),
        cfg["closed_ends"],
    )
    table = precession.load_table(
        [geometry],
        optics,
        [declination.min() - margin, declination.max() + margin],
        cfg["shadow_window_nodes"],
        cfg["shadow_circumference_nodes"],
    )
    orbit = precession.Orbit(
        cfg["gravitational_constant_m3_per_kg_s2"] * cfg["earth_mass_kg"],
        cfg["orbit_period_s"],
        math.radians(cfg["initial_right_ascension_deg"]),
        cfg["astronomical_unit_m"],
    )
    case = precession.PrecessionCase(
        DESIGN.spin.spin_rate_rad_s,
        pointing.inertia_xx_kg_m2,
        pointing.inertia_zz_kg_m2,
        pointing.total_mass_kg,
        geometry,
    )
    step = 2.0 * math.pi / DESIGN.spin.spin_rate_rad_s / cfg["steps_per_spin_period"]
    history = precession.precession_history(
        [case],
        table,
        orbit,
        epoch,
        duration,
        cfg["history_samples"],
        cfg["integration_method"],
        step,
        cfg["integration_rtol_1"],
        cfg["integration_max_evaluations"],
    )
    integrated_daily = float(history.precession_deg[-1, 0]) * 86400.0 / duration
    assert pointing.daily_drift_deg == pytest.approx(integrated_daily, rel=1e-2, abs=0.0)


# --- end to end: the interfaces as the stages write them ----------------------------------------


@pytest.mark.slow
def test_on_the_interfaces_the_stages_write(
    built,  # noqa: F811 (the fixture imported above)
    meteoroid_settings,
    pointing_settings,
    pointing,
):
    """The spin, sizing, loads and members scripts chained in-process (tests/test_interfaces.py):
    the risk of their members.json is the meteoroid stage's structure risk, and their
    stick_design.json gives the pointing of the stick design sized here, to its written digits."""
    members = built.members["members"]
    life = DESIGN.meteoroids.mission_life_years
    risk = env.meteoroid_risk(members, life, meteoroid_settings)
    stage = stage_structure(members, life)
    assert risk.expected_fractures_1 == stage.structure_expected
    assert risk.fracture_probability_1 == stage.structure_probability
    assert set(risk.expected_fractures_by_family_1) == set(members)
    written = env.spin_axis_pointing(DESIGN, built.stick, pointing_settings)
    assert written.stick_diameter_m == pytest.approx(pointing.stick_diameter_m, rel=1e-9)
    assert written.daily_drift_deg == pytest.approx(pointing.daily_drift_deg, rel=1e-8, abs=0.0)
    assert written.meets_pointing_budget is pointing.meets_pointing_budget
