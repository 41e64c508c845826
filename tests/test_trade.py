"""Design-space study (lss.trade): the chunking covers the grid once, and each budget bites.

The points are sized with the shipped design's basis (studies.trade.build_inputs), as the
sweep jobs size them."""

import math
from dataclasses import replace

import numpy as np
import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st

from lss import sizing, trade
from lss import trade_montecarlo as mc
from lss.units import rev_per_hr_to_rad_s
from studies import trade as study
from tests.workflow_util import ROOT

_CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
# the trade rules pass the trade block and the shared constants (workflow/rules/trade.smk)
CFG = _CONFIG["trade"] | _CONFIG["constants"]
DESIGN = yaml.safe_load((ROOT / "config" / "design.yaml").read_text())["design"]
INPUTS = study.build_inputs(CFG, DESIGN)
BASIS, SETTINGS = INPUTS.basis, INPUTS.settings
DELTA = DESIGN["stick"]["imperfection_1"]
FREQUENCY = DESIGN["antenna"]["wave_frequency_hz"]


def by_shape(rows):
    return {row["shape"]: row for row in rows}


@given(st.integers(0, 60), st.integers(1, 20))
def test_chunks_cover_the_grid_once_in_order(points, chunks):
    items = list(range(points))
    pieces = [trade.chunk(items, chunks, i) for i in range(chunks)]
    assert [x for piece in pieces for x in piece] == items
    sizes = [len(piece) for piece in pieces]
    assert max(sizes) - min(sizes) <= 1


def test_chunk_index_outside_range_is_refused():
    with pytest.raises(ValueError):
        trade.chunk([1, 2], 2, 2)


def test_grid_is_the_full_product_in_fixed_order():
    grid = study.grid(INPUTS)
    axes = INPUTS.axes
    sizes = [len(axes.spin_rates_rev_per_hr), len(axes.segment_lengths_m)]
    sizes += [len(axes.imperfections), len(axes.frequencies_hz)]
    assert len(grid) == math.prod(sizes) == len(set(grid))
    assert grid == sorted(grid, key=lambda p: tuple(vars(p).values()))


def test_row_is_the_sizing_library_design():
    point = trade.SweepPoint(12.0, 250.0, DELTA, FREQUENCY)
    rows = by_shape(trade.evaluate(BASIS, point, SETTINGS))
    spin = rev_per_hr_to_rad_s(12.0)
    tube = sizing.design_tube(BASIS, spin, 250.0, CFG["mass_ratio_mode"])
    assert rows["tube"]["mass_kg"] == pytest.approx(tube.mass_kg, rel=1e-12)
    assert rows["tube"]["allowed_error_m"] == pytest.approx(BASIS.allowed_error_m, rel=1e-12)


def test_self_consistent_tube_meets_the_margin_exactly():
    point = trade.SweepPoint(6.0, 500.0, DELTA, FREQUENCY)
    row = by_shape(trade.evaluate(BASIS, point, SETTINGS))["tube"]
    assert row["margin"] == pytest.approx(CFG["required_margin_1"], rel=1e-9)
    assert row["feasible"], row["reason"]


def test_spin_below_the_pointing_floor_is_infeasible():
    point = trade.SweepPoint(0.5 * CFG["minimum_spin_rate_rev_per_hr"], 500.0, DELTA, FREQUENCY)
    for row in trade.evaluate(BASIS, point, SETTINGS):
        assert not row["feasible"]
        assert "pointing floor" in row["reason"]


def test_thin_wall_bound_removes_slender_trusses():
    """At 1 rev/hr and 2L = 100 m the minimum-mass truss's diagonals are about as thick as the
    wall: the bound rejects it, and the tube, far thicker than its wall, survives."""
    point = trade.SweepPoint(1.0, 100.0, DELTA, FREQUENCY)
    rows = by_shape(trade.evaluate(BASIS, point, SETTINGS))
    assert rows["truss"]["smallest_diameter_m"] < 10 * DESIGN["material"]["wall_thickness_m"]
    assert rows["truss"]["sized"] and not rows["truss"]["thin_walled"]
    assert not rows["truss"]["feasible"] and "thin-walled" in rows["truss"]["reason"]
    assert rows["tube"]["feasible"]
    loose = replace(SETTINGS, minimum_diameter_to_wall=0.0)
    assert by_shape(trade.evaluate(BASIS, point, loose))["truss"]["feasible"]


def test_thesis_truss_shortcut_can_miss_the_accuracy_budget():
    """With A_s = 9 A_l (Eq 2.10) some trusses commit more error than sized for: the budget,
    judged at the actual mass and EI, must catch them."""
    thesis = replace(SETTINGS, truss_load_model="thesis", minimum_diameter_to_wall=0.0)
    misses = [
        row
        for point in study.grid(INPUTS)
        if point.imperfection == DELTA and point.frequency_hz == FREQUENCY
        for row in trade.evaluate(BASIS, point, thesis)
        if row["shape"] == "truss" and "accuracy margin" in row["reason"]
    ]
    assert misses
    assert all(row["margin"] < CFG["required_margin_1"] for row in misses)
    assert not any(row["meets_margin"] for row in misses)


def test_higher_frequency_needs_a_heavier_stick():
    rows = [
        by_shape(trade.evaluate(BASIS, trade.SweepPoint(12.0, 250.0, DELTA, f), SETTINGS))["tube"]
        for f in (0.5 * FREQUENCY, FREQUENCY, 2.0 * FREQUENCY)
    ]
    masses = [row["mass_kg"] for row in rows]
    assert masses == sorted(masses) and masses[0] < masses[-1]


def test_lightest_ignores_infeasible_rows():
    rows = [
        {"feasible": False, "mass_kg": 1.0},
        {"feasible": True, "mass_kg": 3.0},
        {"feasible": True, "mass_kg": 2.0},
    ]
    assert trade.lightest(rows)["mass_kg"] == 2.0
    assert trade.lightest(rows[:1]) is None


# ------------------------------------------------------------------ phase-error Monte Carlo
def test_pooled_chunks_equal_the_statistics_of_all_realisations():
    rng = np.random.default_rng(3)
    values = rng.normal(0.8, 0.1, 37)
    parts = [values[:5], values[5:21], values[21:]]
    samples = [
        mc.GainSample(0.3, len(p), float(np.mean(p)), float(np.var(p, ddof=1))) for p in parts
    ]
    pooled = mc.pool(samples)
    assert pooled.trials == len(values)
    assert pooled.mean == pytest.approx(np.mean(values), rel=1e-13)
    assert pooled.variance == pytest.approx(np.var(values, ddof=1), rel=1e-12)


def test_chunk_streams_are_reproducible_and_distinct():
    first = mc.chunk_generator(CFG["monte_carlo_seed"], 0).standard_normal(4)
    again = mc.chunk_generator(CFG["monte_carlo_seed"], 0).standard_normal(4)
    other = mc.chunk_generator(CFG["monte_carlo_seed"], 1).standard_normal(4)
    assert np.array_equal(first, again)
    assert not np.allclose(first, other)


def test_monte_carlo_agrees_with_eq_65():
    n = CFG["monte_carlo_elements_per_side"]
    sigmas = [0.2, 0.7]
    samples = mc.mainlobe_chunk(n, sigmas, 400, mc.chunk_generator(7, 0))
    for sample in samples:
        error = math.sqrt(sample.variance / sample.trials)
        expected = mc.expected_mainlobe_gain(n, sample.rms_phase_rad)
        assert abs(sample.mean - expected) < 4.0 * error


def test_largest_rms_phase_inverts_eq_65():
    n = CFG["monte_carlo_elements_per_side"]
    for loss_db in (0.5, 1.0, 3.0):
        sigma = mc.largest_rms_phase(n, loss_db)
        assert -10 * math.log10(mc.expected_mainlobe_gain(n, sigma)) == pytest.approx(loss_db)
    with pytest.raises(ValueError):
        mc.largest_rms_phase(n, 10 * math.log10(n**2) + 1.0)  # below the incoherent floor


def test_displacement_of_a_quarter_wave_phase():
    """A displacement of lambda/4 along the beam is a phase of pi/2."""
    c, f = CFG["speed_of_light_m_per_s"], FREQUENCY
    assert mc.displacement_for_phase(math.pi / 2, c, f) == pytest.approx(c / f / 4)
