"""Foil stage library: Section 2's fold model against analytic limits, the derived-table
arithmetic against the published tables, and the deployment-law fit."""

import csv
import itertools
import math
from decimal import Decimal

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from lss import foil_fit, foil_fold, foil_tables
from lss.errors import SolverError
from lss.units import to_si
from pipeline.scoring import rounds_to_printed
from tests.published import published
from tests.workflow_util import ROOT

with open(ROOT / "config" / "config.yaml", encoding="utf-8") as handle:
    CFG = yaml.safe_load(handle)["foil"]
PUB = published("foil")
G_TO_KG = to_si(1.0, "gram", "kg")
IN_TO_M = to_si(1.0, "inch", "m")

angles = st.floats(min_value=0.0, max_value=85.0).map(math.radians)


@given(theta0=angles, tau=st.floats(min_value=1e-6, max_value=0.1))
@settings(max_examples=25, deadline=None)
def test_eq10_is_the_closed_form_of_eq9(theta0, tau):
    closed = float(foil_fold.rms_ratio_eq10(tau, theta0))
    assert foil_fold.rms_ratio_eq9_quadrature(tau, theta0) == pytest.approx(closed, rel=1e-9)


@given(theta0=angles)
@settings(max_examples=10, deadline=None)
def test_eqs_1_to_3_give_eq6_and_half_the_mean_square_of_eq9(theta0):
    tail = foil_fold.tail_from_far_field(theta0)
    exact = foil_fold.tail_closed_form(theta0)
    assert tail.fold_height_nd == pytest.approx(exact.fold_height_nd, rel=1e-7)
    assert tail.w2_dz_nd == pytest.approx(exact.w2_dz_nd, rel=1e-7)
    assert tail.shortening_nd == pytest.approx(exact.shortening_nd, rel=1e-7)
    ratio = float(foil_fold.rms_ratio_eq10(1e-3, theta0) / foil_fold.rms_ratio_direct(1e-3, theta0))
    assert ratio == pytest.approx(math.sqrt(2.0), rel=1e-7)


def test_flat_fold_has_no_height_and_closed_fold_the_largest():
    assert foil_fold.tail_closed_form(math.pi / 2).fold_height_nd == pytest.approx(0.0, abs=1e-12)
    # theta0 = 0: 1 - sin = 1, so w0 = sqrt(2) lambda (Eq 6).
    assert foil_fold.tail_closed_form(0.0).fold_height_nd == pytest.approx(math.sqrt(2.0))
    assert float(foil_fold.rms_ratio_eq10(0.01, math.pi / 2)) == pytest.approx(0.0, abs=1e-12)


def test_periodic_cell_tends_to_the_isolated_tail():
    theta0 = math.radians(60.0)
    tail = foil_fold.tail_closed_form(theta0)
    long_cell = foil_fold.periodic_arc(theta0, 25.0)
    assert long_cell.shortening_nd == pytest.approx(tail.shortening_nd, rel=1e-6)
    assert long_cell.fold_height_nd == pytest.approx(tail.fold_height_nd, rel=1e-6)
    short_cell = foil_fold.periodic_arc(theta0, 1.0)
    assert short_cell.arc_length_nd == pytest.approx(1.0, rel=1e-8)
    assert 0.0 < short_cell.fold_height_nd < tail.fold_height_nd


def test_periodic_cell_rejects_an_open_fold():
    with pytest.raises(SolverError, match="theta0"):
        foil_fold.periodic_arc(math.pi / 2, 3.0)


@given(tension=st.floats(min_value=0.2, max_value=1e4))
@settings(max_examples=25, deadline=None)
def test_eq13_solves_the_moment_balance_of_eqs_6_and_11(tension):
    sigma, t, e = CFG["yield_stress_pa"], CFG["foil_thickness_m"], CFG["youngs_modulus_pa"]
    eq13 = float(foil_fold.hinge_angle_eq13(sigma, t, e, tension))
    balance = foil_fold.hinge_angle_from_moment_balance(sigma, t, e, tension)
    assert balance == pytest.approx(eq13, abs=1e-9)
    implied = float(foil_fold.implied_yield_stress(eq13, t, e, tension))
    assert implied == pytest.approx(sigma, rel=1e-9)


def test_eq13_hinge_stays_shut_below_its_opening_tension():
    sigma, t, e = 3.5e7, 2.54e-5, 6.9e10
    opening = 3.0 * sigma**2 * t / (8.0 * e)  # theta0 = 0
    assert float(foil_fold.hinge_angle_eq13(sigma, t, e, opening)) == pytest.approx(0.0, abs=1e-12)
    assert math.isnan(float(foil_fold.hinge_angle_eq13(sigma, t, e, opening / 3.0)))
    with pytest.raises(SolverError, match="shut"):
        foil_fold.hinge_angle_from_moment_balance(sigma, t, e, opening / 3.0)


def test_catenary_radius_removes_the_fraction_and_meets_the_parabola_limit():
    side = 0.5
    for fraction in (0.001, 0.1, 0.3):
        radius = foil_tables.catenary_radius(side, fraction)
        half = math.asin(side / 2 / radius)
        removed = 4 * radius**2 * (half - math.sin(half) * math.cos(half)) / side**2
        assert removed == pytest.approx(fraction, rel=1e-10)
    # Shallow arc: segment area (2/3) c h, radius c^2 / (8 h).
    fraction = 1e-4
    h = 3 * fraction * side**2 / 4 / (2 * side)
    assert foil_tables.catenary_radius(side, fraction) == pytest.approx(side**2 / (8 * h), rel=1e-3)


def test_consistent_scale_finds_the_common_factor():
    scan = foil_tables.consistent_scale([1.0, 2.0, 3.0], ["9.81", "19.61", "29.42"])
    assert scan["covered"] == 3
    assert scan["low"] <= 9.807 <= scan["high"]
    assert scan["high"] - scan["low"] < 0.005


def test_first_strip_test_reproduces_table_a2():
    # Load case 3: 3.83 g, loaded 0.1980 m, relieved 0.0525 m (Table A-1).
    got = foil_tables.strip_first_test(
        np.array([3.83 * G_TO_KG]),
        np.array([0.1980]),
        np.array([0.0525]),
        CFG["gravity_m_per_s2"],
        CFG["strip_width_m"],
        CFG["strip_folded_length_m"],
    )
    for key, pid in [
        ("load_n", "a2-03-load"),
        ("extension_loaded_pct", "a2-03-ext"),
        ("relative_contraction_pct", "a2-03-rc"),
        ("effective_load_n_per_m", "a2-03-eff"),
        ("extension_loaded_squared_pct", "a2-03-extsq"),
    ]:
        assert rounds_to_printed(float(got[key][0]), PUB[pid]["published"]), pid


def test_third_strip_test_needs_the_source_g_not_standard_gravity():
    mass = np.array([4978.6 * G_TO_KG])  # Table A-8, load case 25
    printed = PUB["a9-25-eff"]["published"]
    ours = foil_tables.strip_effective_load(mass, CFG["gravity_m_per_s2"], CFG["strip_width_m"])
    standard = foil_tables.strip_effective_load(mass, 9.80665, CFG["strip_width_m"])
    assert rounds_to_printed(float(ours[0]), printed)
    assert not rounds_to_printed(float(standard[0]), printed)


def test_square_tables_reproduce_b2_and_b3():
    side = CFG["square_side_in"] * IN_TO_M
    corner = side / math.sqrt(2)
    assert rounds_to_printed(corner / IN_TO_M, PUB["b2-orig-lavg"]["published"])
    lengths = np.array([[10.0, 9.9, 10.05, 10.25]]) * IN_TO_M  # Table B-1, load case 7
    mean, pct = foil_tables.square_length_deployment(lengths, corner)
    assert rounds_to_printed(float(mean[0] / IN_TO_M), PUB["b2-07-lavg"]["published"])
    assert abs(float(pct[0]) / PUB["b2-07-pct"]["value"] - 1) <= PUB["b2-07-pct"]["tol"]
    flat = (1 - CFG["square_removed_area_fraction"]) * side**2
    assert rounds_to_printed(flat / IN_TO_M**2, PUB["b3-orig-area"]["published"])
    tension = foil_tables.weight_force(np.array([472.4 * G_TO_KG]), CFG["gravity_m_per_s2"])
    eff, area = foil_tables.square_area_table(
        tension, np.array([142.3 * IN_TO_M**2]), np.array([14.17 * IN_TO_M]), flat
    )
    assert rounds_to_printed(float(eff[0]), PUB["b3-09-eff"]["published"])
    assert rounds_to_printed(float(area[0]), PUB["b3-09-pct"]["published"])


def test_interpolation_refuses_to_extrapolate():
    with pytest.raises(SolverError, match="outside"):
        foil_tables.interpolate_in_load([5.0], [1.0, 2.0], [10.0, 20.0])
    assert foil_tables.interpolate_in_load([1.5], [1.0, 2.0], [10.0, 20.0])[0] == 15.0


def test_fold_means_need_every_fold():
    values = np.array([[1.0, 3.0], [1.0, np.nan], [np.nan, np.nan]])
    censored = np.array([[False, False], [False, False], [True, True]])
    means, all_small = foil_tables.fold_means(values, censored)
    assert means[0] == 2.0 and math.isnan(means[1]) and math.isnan(means[2])
    assert list(all_small) == [False, False, True]


@given(log_a=st.floats(min_value=-3.0, max_value=1.0), p=st.floats(min_value=0.3, max_value=1.5))
@settings(max_examples=20, deadline=None)
def test_power_law_fit_recovers_an_exact_law(log_a, p):
    load = np.geomspace(1.0, 500.0, 12)
    law = foil_fit.fit_power_law(load, np.exp(log_a) * load**-p)
    assert law.p == pytest.approx(p, rel=1e-9)
    assert law.log_a == pytest.approx(log_a, abs=1e-9)
    assert law.load_for(float(law.undeployed(50.0))) == pytest.approx(50.0, rel=1e-9)


def test_power_law_interval_contains_the_estimate_and_needs_points():
    rng = np.random.default_rng(0)
    load = np.geomspace(1.0, 500.0, 30)
    u = 0.3 * load**-0.85 * np.exp(rng.normal(0.0, 0.1, load.size))
    law = foil_fit.fit_power_law(load, u)
    lo, hi = law.load_interval(0.001, 0.95)
    assert lo < law.load_for(0.001) < hi
    assert law.p_interval(0.95)[0] < 0.85 < law.p_interval(0.95)[1]
    with pytest.raises(SolverError, match="at least 3"):
        foil_fit.fit_power_law([1.0, 2.0], [0.1, 0.05])


def test_relative_contraction_over_either_length():
    loaded, relieved = np.array([0.9660]), np.array([0.9585])  # Table A-1, load case 19
    over_loaded = foil_tables.relative_contraction_pct(loaded, relieved, loaded)
    table = foil_tables.strip_first_test(
        np.array([0.15240]), loaded, relieved, 9.807, 0.1, CFG["strip_folded_length_m"]
    )
    assert over_loaded[0] == table["relative_contraction_pct"][0]
    assert over_loaded[0] == pytest.approx(100 * 0.0075 / 0.9660, rel=1e-12)
    # Over a 1 m reference the contraction is the shortening in centimetres.
    assert foil_tables.relative_contraction_pct(loaded, relieved, 1.0)[0] == pytest.approx(
        0.75, rel=1e-12
    )


def test_round_significant_rounds_half_up_in_decimal():
    got = foil_tables.round_significant([0.93755, 1.1258, 0.125, 151.25, 0.0, -2.345], 3)
    assert list(got) == [0.938, 1.13, 0.125, 151.0, 0.0, -2.35]
    assert float(foil_tables.round_significant(0.125, 2)) == 0.13  # binary 0.125 is exact
    assert float(foil_tables.round_significant(2.675, 3)) == 2.68  # binary 2.675 is 2.67499...
    with pytest.raises(ValueError, match="at least 1"):
        foil_tables.round_significant(1.0, 0)


def test_run_shortenings_drop_only_repeats():
    got = foil_tables.run_shortenings([1, 1, 2, 2, 2, 3], 4)
    assert got == [(1, 1, 2, 3), (1, 2, 2, 3)]
    assert foil_tables.run_shortenings([1, 2, 3], 3) == [(1, 2, 3)]
    assert foil_tables.run_shortenings([1, 2, 3, 4], 3) == []  # no repeat to lose
    assert foil_tables.run_shortenings([1, 1], 3) == []  # shorter than the table


@given(
    runs=st.lists(st.tuples(st.integers(0, 4), st.integers(1, 4)), min_size=1, max_size=6).map(
        lambda rs: [(v, n) for k, (v, n) in enumerate(rs) if k == 0 or v != rs[k - 1][0]]
    ),
    drop=st.integers(0, 6),
)
@settings(max_examples=50, deadline=None)
def test_run_shortenings_keep_every_run_and_the_count(runs, drop):
    tokens = [v for v, n in runs for _ in range(n)]
    count = len(tokens) - drop
    got = foil_tables.run_shortenings(tokens, count)
    # Every run can lose all but one value: the number of ways is the number of vectors of
    # drops, one per run, each at most its length less one, summing to the excess.
    ways = [1] + [0] * drop
    for _, n in runs:
        ways = [sum(ways[j - d] for d in range(min(n - 1, j) + 1)) for j in range(drop + 1)]
    assert len(got) == ways[drop]
    for seq in got:
        assert len(seq) == count
        assert [v for v, _ in itertools.groupby(seq)] == [v for v, _ in runs]


def test_segment_area_rules_against_quadrature_and_limits():
    chord = 18.0
    for radius in (9.0, 12.0, 60.0):
        sag = radius - math.sqrt(radius**2 - chord**2 / 4)
        by_quadrature, _ = quad(
            lambda x, r=radius, s=sag: math.sqrt(r**2 - x**2) - (r - s), -chord / 2, chord / 2
        )
        exact = foil_tables.segment_area(radius, chord, "exact")
        assert exact == pytest.approx(by_quadrature, rel=1e-10)
    assert foil_tables.segment_area(9.0, chord) == pytest.approx(math.pi * 81 / 2, rel=1e-12)
    # Both approximations tend to the exact area as the arc flattens, the parabola faster.
    for radius in (1e3, 1e4):
        exact = foil_tables.segment_area(radius, chord, "exact")
        assert foil_tables.segment_area(radius, chord, "parabolic") == pytest.approx(
            exact, rel=(chord / radius) ** 2
        )
        assert foil_tables.segment_area(radius, chord, "small_angle") == pytest.approx(
            exact, rel=(chord / radius) ** 2
        )
    with pytest.raises(ValueError, match="cannot span"):
        foil_tables.segment_area(8.0, chord)
    with pytest.raises(ValueError, match="unknown"):
        foil_tables.segment_area(60.0, chord, "cubic")


def test_catenary_radius_under_each_rule_has_its_closed_form():
    side, fraction = 18.0, 0.1
    cut = fraction * side**2 / 4
    # Parabolic rule: 2/3 c h = cut, then the circle through the chord ends and the sagitta.
    h = 3 * cut / (2 * side)
    assert foil_tables.catenary_radius(side, fraction, "parabolic") == pytest.approx(
        (side**2 / 4 + h**2) / (2 * h), rel=1e-12
    )
    assert foil_tables.catenary_radius(side, fraction, "small_angle") == pytest.approx(
        side**3 / (12 * cut), rel=1e-12
    )
    exact = foil_tables.catenary_radius(side, fraction, "exact")
    assert 4 * foil_tables.segment_area(exact, side) / side**2 == pytest.approx(fraction, rel=1e-12)


def _b4_readings() -> dict[int, list[str]]:
    """Table B-4's centre-to-corner readings by load case, as printed."""
    path = ROOT / "workflow" / "resources" / "foil" / "table_b4_wrinkle_test_lengths.csv"
    rows: dict[int, list[str]] = {}
    with open(path, encoding="utf-8") as handle:
        for row in csv.DictReader(handle):
            rows.setdefault(int(row["load_case"]), []).append(row["center_to_corner_length_in"])
    return rows


INCH = Decimal("0.0254")  # m per inch, by definition


def test_averaging_slips_of_b4_case5_are_the_only_ones_printing_as_b6():
    rows, pub = _b4_readings(), published("foil")
    printed_in, printed_m = (pub[p]["published"] for p in ("b6-05-lavg-in", "b6-05-lavg-m"))
    slips = foil_tables.averaging_slips(rows[5], [rows[4]])
    found = foil_tables.slips_reproducing(slips, printed_in, printed_m, INCH)
    assert {(s.kind, s.reading, s.used) for s in found} == {
        ("one digit misread", 1, "12.15"),
        ("one digit misread", 2, "12.55"),
        ("one digit misread", 3, "12.30"),
        ("one digit misread", 4, "12.55"),
        ("adjacent digits transposed", 2, "12.57"),
        ("adjacent digits transposed", 4, "12.57"),
        ("reading counted twice", 1, ""),
    }
    total = sum(Decimal(r) for r in rows[5])
    # By hand: 0.20 in short, 0.18 in short (12.75 -> 12.57), and 12.35 as a fifth value.
    assert {s.mean for s in found} == {
        (total - Decimal("0.20")) / 4,
        (total - Decimal("0.18")) / 4,
        (total + Decimal("12.35")) / 5,
    }
    # The readings as printed do not print as the source's average.
    assert not foil_tables.prints_as(total / 4, printed_in)
    # Converting the exact mean (not the mean written to 0.01 in) rules the transpositions out.
    exact = foil_tables.slips_reproducing(
        slips, printed_in, printed_m, INCH, foil_tables.CONVERSIONS[:1]
    )
    assert {s.kind for s in exact} == {"one digit misread", "reading counted twice"}


def test_a_perturbed_reading_leaves_no_averaging_slip():
    rows, pub = _b4_readings(), published("foil")
    printed_in, printed_m = (pub[p]["published"] for p in ("b6-05-lavg-in", "b6-05-lavg-m"))
    perturbed = list(rows[5])
    perturbed[2] = "12.58"  # L3: the sum is then 0.25-0.29 in too large, which no slip removes
    slips = foil_tables.averaging_slips(perturbed, [rows[4]])
    assert foil_tables.slips_reproducing(slips, printed_in, printed_m, INCH) == []
    # an average copied from elsewhere does not depend on the readings
    copied = foil_tables.averaging_slips(perturbed, [rows[4]], {"elsewhere": printed_in})
    assert [s.kind for s in foil_tables.slips_reproducing(copied, printed_in, printed_m, INCH)] == [
        "average copied from elsewhere"
    ]


def test_averaging_slips_enumerate_each_kind_once():
    slips = foil_tables.averaging_slips(["1.5", "2.0"], [["1.0", "2.5"]], {"other": "3.0"})
    by_kind = {k: [s for s in slips if s.kind == k] for k in foil_tables.AVERAGING_SLIP_KINDS}
    # two readings of two digits: 2 x 2 x 9 misreads, one transposition each ("5.1", "0.2"), two
    # digits left out each
    assert len(by_kind["one digit misread"]) == 36
    assert [(s.reading, s.used) for s in by_kind["adjacent digits transposed"]] == [
        (1, "5.1"),
        (2, "0.2"),
    ]
    assert [s.used for s in by_kind["digit left out"]] == [".5", "1", ".0", "2"]
    assert [s.mean for s in by_kind["reading left out"]] == [Decimal("2.0"), Decimal("1.5")]
    assert [s.mean for s in by_kind["reading counted twice"]] == [
        Decimal("5.0") / 3,
        Decimal("5.5") / 3,
    ]
    assert [s.mean for s in by_kind["reading of a neighbouring row"]] == [
        Decimal("1.5"),
        Decimal("2.0"),
    ]
    assert [s.mean for s in by_kind["reading of another column"]] == [
        Decimal("2.0"),
        Decimal("1.5"),
    ]
    assert [s.mean for s in by_kind["sum over another count"]] == [
        Decimal("3.5"),
        Decimal("3.5") / 3,
    ]
    assert [s.mean for s in by_kind["average copied from elsewhere"]] == [Decimal("3.0")]
    with pytest.raises(ValueError, match="neighbouring row"):
        foil_tables.averaging_slips(["1.5", "2.0"], [["1.0"]])
    with pytest.raises(ValueError, match="unknown conversion"):
        foil_tables.converted_average(Decimal(1), "1.0", INCH, "rounded twice")


def test_prints_as_rounds_half_up_at_the_printed_decimals():
    assert foil_tables.prints_as(Decimal("12.525"), "12.53")
    assert not foil_tables.prints_as(Decimal("12.5249"), "12.53")
    assert foil_tables.prints_as(Decimal("0.31845"), "0.3185")
