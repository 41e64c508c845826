"""Stage `spin`: Appendix B's inputs, the selection rule, and the precession model's physics."""

import time
from dataclasses import replace
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from lss import spin as sp
from lss import spin_precession as pm
from lss.errors import SolverError
from lss.sizing import basis_from_config
from lss.units import to_si
from tests.published import published

RATES = np.arange(1.0, 16.0)
SPIN = np.array([to_si(r, "revolution / hour", "radian / second") for r in RATES])
INCH = to_si(1.0, "inch", "m")
SLUG = to_si(1.0, "slug", "kg")
SLUG_FT2 = to_si(1.0, "slug * foot ** 2", "kg * m ** 2")

# Appendix B's sizing variant as this stage identified it (config/config.yaml, block spin):
# the clamped-step coefficient of Eq A.15 times delta, one m_r update
CONFIG = yaml.safe_load(
    (Path(__file__).resolve().parents[1] / "config" / "config.yaml").read_text()
)
BASIS = replace(
    basis_from_config(CONFIG["sizing"]),
    error_coefficient=152.0 / 125.0 / 24.0,
    imperfection_law="linear",
)
SEGMENT_M = 250.0
MODE = "single_update"
JOINT = 0.15
OPTICS = pm.Optics(4.4e-6, 1.0, 0.01, 0.09)
DEC = np.radians(23.44)


def column(name):
    rows = published("spin")
    return np.array([rows[f"b-{name}-{r:g}"]["value"] for r in RATES])


@pytest.fixture(scope="module")
def model():
    return sp.rigid_model_inputs(SPIN, BASIS, SEGMENT_M, MODE, JOINT)


def test_appendix_b_radius_and_mass_reproduced(model):
    tol = published("spin")["b-radius-1"]["tol"]
    np.testing.assert_allclose(model.cylinder_radius_m / INCH, column("radius"), rtol=tol)
    np.testing.assert_allclose(model.total_mass_kg / SLUG, column("mass"), rtol=tol)


def test_appendix_b_inertias_reproduced_except_the_transposed_row(model):
    ixx = model.inertia_xx_kg_m2 / SLUG_FT2 / 1e9
    izz = model.inertia_zz_kg_m2 / SLUG_FT2 / 1e9
    np.testing.assert_allclose(izz, column("izz"), rtol=1e-3)
    published_ixx = column("ixx")
    ok = RATES != 11
    np.testing.assert_allclose(ixx[ok], published_ixx[ok], rtol=1e-3)
    # 11 rev/hr: 4.169 printed, the rule gives 4.196 (digits transposed)
    assert abs(ixx[~ok][0] - published_ixx[~ok][0]) > 0.02
    assert ixx[~ok][0] == pytest.approx(4.196, rel=1e-3)


def test_other_sizing_variants_do_not_reproduce_appendix_b():
    radius = column("radius") * INCH
    for change, mode in (
        ({"imperfection_law": "step"}, MODE),
        ({"error_coefficient": 5.0 / 24.0}, MODE),
        ({}, "none"),
        ({}, "fixed_point"),
    ):
        got = sp.rigid_model_inputs(SPIN, replace(BASIS, **change), SEGMENT_M, mode, JOINT)
        assert np.max(np.abs(got.cylinder_radius_m / radius - 1)) > 0.02, (change, mode)


def test_inertia_formulas_equal_a_sum_of_thin_rods(model):
    s, radius = 500.0, 577.35
    angles = np.radians([90.0, 210.0, 330.0])
    mass = model.total_mass_kg[11] / 3.0
    total = sum(
        sp.rod_inertia_kg_m2(
            mass,
            [radius * np.cos(a), radius * np.sin(a), -s],
            [radius * np.cos(a), radius * np.sin(a), s],
        )
        for a in angles
    )
    assert total[0, 0] == pytest.approx(model.inertia_xx_kg_m2[11], rel=1e-12)
    assert total[1, 1] == pytest.approx(model.inertia_xx_kg_m2[11], rel=1e-12)
    assert total[2, 2] == pytest.approx(model.inertia_zz_kg_m2[11], rel=1e-12)
    assert total[2, 2] / total[0, 0] == pytest.approx(4.0 / 3.0)
    point = sp.point_inertia_kg_m2(2.0, [3.0, 0.0, 0.0])
    np.testing.assert_allclose(np.diag(point), [0.0, 18.0, 18.0])


def test_integration_step_is_the_period_over_40_cut_to_seconds():
    steps = sp.integration_step_s(SPIN, 40)
    printed = column("dt")
    differs = RATES[steps != printed]
    assert list(differs) == [13.0]  # 6.92 s printed as 7
    assert np.all(steps <= 3600.0 / RATES / 40.0)


def test_selection_on_the_published_ledger_gives_12_rev_per_hr():
    rows = published("spin")
    budget = sp.precession_budget_deg(1.0, 0.2, "divide")
    assert f"{budget:.2f}" == rows["budget-deg-week"]["published"]
    weekly = sp.weekly_precession_deg(column("precess"), 7.0, "linear")
    choice = sp.select_spin_rate(RATES, weekly, budget, 1.0)
    assert choice.spin_rate_rev_per_hr == rows["selected-rate"]["value"]
    assert choice.weekly_precession_deg == pytest.approx(rows["weekly-precession"]["value"])
    assert round(100 * choice.margin_vs_requirement_1) == rows["margin-pct"]["value"]
    assert 0.0 < choice.margin_vs_budget_1 < 0.05
    # the other reading of "less 20 %" moves the choice
    strict = sp.precession_budget_deg(1.0, 0.2, "subtract")
    assert sp.select_spin_rate(RATES, weekly, strict, 1.0).spin_rate_rev_per_hr == 13.0


def test_selection_without_a_qualifying_rate_raises():
    with pytest.raises(SolverError, match="no spin rate"):
        sp.select_spin_rate([1.0, 2.0], [2.0, 1.5], 0.83, 1.0)


def test_extrapolation_rules():
    assert sp.weekly_precession_deg(0.117, 7.0, "linear") == pytest.approx(0.819)
    assert sp.weekly_precession_deg(0.1, 4.0, "random_walk") == pytest.approx(0.2)


@settings(max_examples=40, deadline=None)
@given(
    st.lists(st.floats(0.01, 2.0), min_size=3, max_size=10),
    st.floats(0.1, 3.0),
    st.floats(0.0, 1.0),
)
def test_a_looser_budget_never_needs_a_faster_spin(weekly, budget, uncertainty):
    rates = np.arange(1.0, len(weekly) + 1.0)
    grid = sp.selection_map(rates, weekly, [budget, budget * 1.5], [uncertainty, uncertainty + 0.5])
    tight, loose = grid[0], grid[1]
    for a, b in ((loose[0], tight[0]), (tight[0], tight[1]), (loose[0], loose[1])):
        if not np.isnan(b):
            assert not np.isnan(a) and a <= b


def test_implied_torque_inverts_the_constant_torque_precession():
    h = 1.7e8
    deg = pm.precession_from_constant_torque_deg(4.0, h, 86400.0)
    assert sp.implied_torque_n_m(deg, h, 86400.0) == pytest.approx(4.0)


# --- solar radiation on the cylinders ------------------------------------------------------------


def _sun(dec, az):
    return np.array([np.cos(dec) * np.cos(az), np.cos(dec) * np.sin(az), np.sin(dec)])


@pytest.mark.parametrize("closed", [True, False])
def test_closed_form_unshaded_loads_match_panel_integration(closed):
    geometry = pm.ThreeCylinders(1.72, 500.0, 577.35, np.pi / 2, closed)
    az = 0.3  # no shadow at this azimuth
    force_panel, torque_panel = pm.panel_force_torque(geometry, OPTICS, _sun(DEC, az), 720, 20, 20)
    force, torque = pm.body_force_torque(geometry, OPTICS, DEC, az, 32)
    np.testing.assert_allclose(force[0], force_panel, rtol=1e-4)
    scale = np.linalg.norm(force_panel) * 577.35
    np.testing.assert_allclose(torque[0], torque_panel, atol=1e-9 * scale)
    if closed:
        # an unshaded closed cylinder has no torque about its centre: the whole body none
        assert np.linalg.norm(torque[0]) < 1e-12 * scale


def test_lateral_surface_alone_carries_the_off_axis_absorption_torque():
    geometry = pm.ThreeCylinders(1.72, 500.0, 577.35, np.pi / 2, False)
    sun = _sun(DEC, 0.3)
    own = pm.cylinder_own_torque_unshaded(geometry, OPTICS, sun)
    expected = 4.4e-6 * 0.99 * 1.72**2 * 1000.0 * (np.pi / 2) * np.cos(DEC) * np.sin(DEC)
    assert np.linalg.norm(own) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize(
    "fraction",
    [pytest.param(0.0, marks=pytest.mark.slow), 0.5, pytest.param(0.9, marks=pytest.mark.slow)],
)
def test_shadow_deficit_matches_panel_ray_tracing(fraction):
    geometry = pm.ThreeCylinders(1.72, 500.0, 577.35, np.pi / 2, True)
    window = pm.shadow_windows(geometry)[0]
    az = window.centre_rad + fraction * window.half_width_rad
    force_panel, torque_panel = pm.panel_force_torque(geometry, OPTICS, _sun(DEC, az), 1800, 25, 4)
    force, torque = pm.body_force_torque(geometry, OPTICS, DEC, az, 256)
    np.testing.assert_allclose(force[0], force_panel, rtol=5e-3)  # 25 m panels
    np.testing.assert_allclose(
        torque[0], torque_panel, rtol=0.03, atol=0.01 * abs(torque_panel).max()
    )


def test_no_shadow_outside_the_windows_and_six_windows():
    geometry = pm.ThreeCylinders(1.72, 500.0, 577.35, np.pi / 2, True)
    windows = pm.shadow_windows(geometry)
    assert len(windows) == 6
    w = windows[0]
    force, _ = pm.shadow_deficit(
        geometry, OPTICS, DEC, w.centre_rad + 1.01 * w.half_width_rad, w.shading, w.shaded, 32
    )
    assert np.all(force == 0.0)


def test_absorption_torque_averages_out_over_a_revolution():
    """With no reflection, mirror-image shadow events cancel exactly: no mean torque."""
    geometry = pm.ThreeCylinders(1.72, 500.0, 577.35, np.pi / 2, True)
    black = pm.Optics(4.4e-6, 1.0, 0.0, 0.0)
    _, torque = pm.spin_averaged_load(geometry, black, DEC, 96, 96)
    _, reflecting = pm.spin_averaged_load(geometry, OPTICS, DEC, 96, 96)
    assert np.linalg.norm(torque) < 1e-6 * np.linalg.norm(reflecting)
    # the reflected-light torque is horizontal and perpendicular to the sun
    assert abs(reflecting[1]) > 1e3 * max(abs(reflecting[0]), abs(reflecting[2]))


def test_spin_average_has_converged_in_the_quadrature():
    geometry = pm.ThreeCylinders(1.72, 500.0, 577.35, np.pi / 2, True)
    _, coarse = pm.spin_averaged_load(geometry, OPTICS, DEC, 96, 96)
    _, fine = pm.spin_averaged_load(geometry, OPTICS, DEC, 192, 192)
    assert coarse[1] == pytest.approx(fine[1], rel=1e-3)


@pytest.mark.slow
def test_spin_average_equals_a_dense_sampling_of_the_spin_phase():
    geometry = pm.ThreeCylinders(1.72, 500.0, 577.35, np.pi / 2, True)
    _, exact = pm.spin_averaged_load(geometry, OPTICS, DEC, 96, 64)
    # 40 samples per revolution at 400 start phases = a uniform sampling 16 000 per revolution
    # (0.0225 deg apart, about 1/20 of a shadow window)
    starts = 2 * np.pi * np.arange(400) / 400 / 40
    sampled = pm.sampled_average_torque(geometry, OPTICS, DEC, 40, starts, 32).mean(axis=0)
    assert sampled[1] == pytest.approx(exact[1], rel=0.05)


def test_shadow_torque_grows_as_the_square_of_the_radius():
    loads = [
        pm.spin_averaged_load(
            pm.ThreeCylinders(r, 500.0, 577.35, np.pi / 2, True), OPTICS, DEC, 96, 96
        )[1][1]
        for r in (0.5, 1.0)
    ]
    assert loads[1] / loads[0] == pytest.approx(4.0, rel=0.01)


def test_sun_at_the_june_1980_solstice():
    days = pm.days_since_j2000(datetime(1980, 6, 21, tzinfo=UTC))
    direction, distance = pm.sun_direction_eci(days)
    assert np.degrees(np.arcsin(direction[2])) == pytest.approx(23.44, abs=0.01)
    assert distance == pytest.approx(1.016, abs=0.001)  # near aphelion in early July
    assert np.linalg.norm(direction) == pytest.approx(1.0)


def _single_case(torque_sun_frame, closed=True):
    geometry = pm.ThreeCylinders(1.72, 500.0, 577.35, np.pi / 2, closed)
    case = pm.PrecessionCase(SPIN[11], 6.1e9, 8.15e9, 24446.0, geometry)
    table = pm.LoadTable(
        np.radians([20.0, 25.0]),
        np.zeros((1, 2, 3)),
        np.tile(np.asarray(torque_sun_frame, dtype=float), (1, 2, 1)),
    )
    return case, table


ORBIT = pm.Orbit(6.672e-11 * 5.979e24, 86400.0, 0.0, 1.495978707e11)
EPOCH = pm.days_since_j2000(datetime(1980, 6, 21, tzinfo=UTC))


def test_precession_under_a_torque_fixed_toward_the_sun_is_the_analytic_tilt():
    """No force, so the centre of mass stays in the plane and gravity gradient stays zero; the
    sun moves about a degree a day, so the torque's direction is almost fixed."""
    case, table = _single_case([0.0, 1e-3, 0.0])
    history = pm.precession_history([case], table, ORBIT, EPOCH, 86400.0, 5, "dop853", 7.0, 1e-10)
    expected = pm.precession_from_constant_torque_deg(
        1e-3, case.inertia_zz_kg_m2 * case.spin_rad_s, 86400.0
    )
    assert history.precession_deg[-1, 0] == pytest.approx(expected, rel=1e-3)
    # only the tilt itself gives gravity gradient a lever: small against the applied torque
    assert np.all(history.gravity_torque_n_m < 0.05 * 1e-3)


def test_fixed_step_rk4_agrees_with_the_adaptive_integrator():
    case, table = _single_case([2e-4, 1e-3, 0.0])
    common = ([case], table, ORBIT, EPOCH, 3600.0, 3)
    adaptive = pm.precession_history(*common, "dop853", 7.0, 1e-10)
    fixed = pm.precession_history(*common, "rk4", 900.0, 0.0)
    np.testing.assert_allclose(fixed.precession_deg, adaptive.precession_deg, rtol=1e-8)


def test_unknown_integration_method_raises():
    case, table = _single_case([0.0, 1e-3, 0.0])
    with pytest.raises(SolverError, match="unknown integration method"):
        pm.precession_history([case], table, ORBIT, EPOCH, 3600.0, 3, "euler", 7.0, 1e-10)


def test_overlapping_cylinders_raise():
    with pytest.raises(SolverError, match="overlap"):
        pm.shadow_windows(pm.ThreeCylinders(600.0, 500.0, 577.35, 0.0, True))


def test_structure_layout_and_inertia_of_sticks_alone_is_four_thirds():
    sticks, members, hinges = sp.triangular_truss_layout(577.35, 500.0, np.pi / 2)
    assert members["cross"].shape == (9, 2, 3) and members["tension"].shape == (6, 2, 3)
    lengths = np.linalg.norm(members["diagonal"][:, 1] - members["diagonal"][:, 0], axis=1)
    np.testing.assert_allclose(lengths, np.hypot(1000.0, 500.0), rtol=1e-4)  # 1118 m (sec. 4.4.3)
    cross = np.linalg.norm(members["cross"][:, 1] - members["cross"][:, 0], axis=1)
    np.testing.assert_allclose(cross, 1000.0, rtol=1e-4)
    inertia = sp.structure_inertia_kg_m2([sp.MemberGroup("stick", 1000.0, sticks)], 0.0, hinges)
    ratio_x, ratio_y = sp.spin_stability_ratios(inertia)
    assert ratio_x == pytest.approx(577.35**2 / (500.0**2 / 3 + 577.35**2 / 2), rel=1e-12)
    assert ratio_x == pytest.approx(ratio_y, rel=1e-12)
    # members in the levels add more to I_xx than to I_zz: the ratio falls
    heavy = [
        sp.MemberGroup("stick", 1000.0, sticks),
        sp.MemberGroup("cross", 500.0, members["cross"]),
    ]
    assert sp.spin_stability_ratios(sp.structure_inertia_kg_m2(heavy, 0.0, hinges))[0] < ratio_x


def test_designed_structure_inertia_counts_and_joints():
    members = {
        "stick": {"length_m": 1000.0, "count": 3, "mass_per_length_kg_per_m": 12.6},
        "cross": {"length_m": 1000.0, "count": 9, "mass_per_length_kg_per_m": 0.05},
        "diagonal": {"length_m": 1118.0, "count": 6, "mass_per_length_kg_per_m": 0.05},
        "tension": {"length_m": 1000.0, "count": 6, "mass_per_length_kg_per_m": 0.001},
    }
    total, parts = sp.designed_structure_inertia(members, 577.35, 500.0, 0.15)
    assert set(parts) == {"stick", "cross", "diagonal", "tension", "joints"}
    sticks_only = parts["stick"]
    assert sticks_only[2, 2] / sticks_only[0, 0] == pytest.approx(4.0 / 3.0, rel=1e-4)
    # joints sit at the hinges, 2 of 5 at the ends: more I_xx per kg than the uniform stick
    joints = parts["joints"]
    assert joints[2, 2] / joints[0, 0] < sticks_only[2, 2] / sticks_only[0, 0]
    np.testing.assert_allclose(total, sum(parts.values()))
    bad = dict(members, cross=dict(members["cross"], count=8))
    with pytest.raises(Exception, match="layout has 9"):
        sp.designed_structure_inertia(bad, 577.35, 500.0, 0.15)


@pytest.mark.slow
def test_time_domain_rigid_body_agrees_with_the_spin_average():
    """Euler's equations with the instantaneous torque, shadows resolved (100 steps across each
    window), against the spin-averaged torque times the time."""
    geometry = pm.ThreeCylinders(1.72, 500.0, 577.35, np.pi / 2, True)
    sun = _sun(DEC, 0.0)
    revolutions = 1
    change = pm.rigid_body_momentum_change(
        geometry, OPTICS, 6.1e9, 8.15e9, SPIN[11], sun, revolutions, 100, 8, 32
    )
    _, mean = pm.spin_averaged_load(geometry, OPTICS, DEC, 48, 48)
    elapsed = revolutions * 2 * np.pi / SPIN[11]
    # sun frame at azimuth 0 is the inertial frame: compare the horizontal perpendicular component
    assert change[1] == pytest.approx(mean[1] * elapsed, rel=1e-4)


def test_a_spin_too_slow_for_the_integrator_stops_with_its_inputs_named():
    """A spin of 1e-9 rev/hr leaves almost no angular momentum against the same torque: the
    adaptive steps shrink without end. The evaluation bound stops it, naming the rate."""
    case, table = _single_case([0.0, 1e-3, 0.0])
    slow = replace(case, spin_rad_s=1e-9 * 2 * np.pi / 3600.0)
    started = time.perf_counter()
    with pytest.raises(SolverError) as caught:
        pm.precession_history([slow], table, ORBIT, EPOCH, 86400.0, 5, "dop853", 7.0, 1e-10, 2000)
    assert time.perf_counter() - started < 5.0
    text = str(caught.value)
    assert "stopped after 2000 evaluations" in text and "1e-09 rev/hr" in text, text
    assert "rtol 1e-10" in text and "of 86400 s" in text, text
    # the same bound leaves the thesis's spin untouched
    history = pm.precession_history(
        [case], table, ORBIT, EPOCH, 86400.0, 5, "dop853", 7.0, 1e-10, 2000
    )
    assert np.all(np.isfinite(history.precession_deg))
