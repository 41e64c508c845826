"""Reading Appendix B's printed columns: step rounding, digit transpositions, scaling families."""

import itertools

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from lss import spin as sp
from lss.units import to_si
from tests.published import published

RATES = np.arange(1.0, 16.0)
SPIN = np.array([to_si(r, "revolution / hour", "radian / second") for r in RATES])


def spin_for_period(period_s):
    return 2.0 * np.pi / np.asarray(period_s, dtype=float)


def test_step_rounding_rules_on_hand_cases():
    # period / 40 = 22.5 s (a tie), 6.923 s, exactly 10 s
    spins = spin_for_period([900.0, 3600.0 / 13.0, 400.0])
    assert sp.rounded_step_s(spins, 40, "floor").tolist() == [22.0, 6.0, 10.0]
    assert sp.rounded_step_s(spins, 40, "ceil").tolist() == [23.0, 7.0, 10.0]
    assert sp.rounded_step_s(spins, 40, "half_up").tolist() == [23.0, 7.0, 10.0]
    assert sp.rounded_step_s(spins, 40, "half_even").tolist() == [22.0, 7.0, 10.0]
    # floor is the stage's own step rule
    np.testing.assert_array_equal(
        sp.rounded_step_s(SPIN, 40, "floor"), sp.integration_step_s(SPIN, 40)
    )
    with pytest.raises(ValueError, match="unknown step rounding rule 'nearest'"):
        sp.rounded_step_s(spins, 40, "nearest")


def test_no_rounding_rule_gives_the_whole_printed_step_column():
    rows = published("spin")
    printed = [rows[f"b-dt-{r:g}"]["value"] for r in RATES]
    misses = sp.step_rounding_search(SPIN, 40, printed)
    assert set(misses) == set(sp.STEP_ROUNDING_RULES)
    # floor misses 13 rev/hr alone; every other rule misses more rows
    assert misses["floor"] == [12]
    assert all(len(rows_missed) > 1 for rule, rows_missed in misses.items() if rule != "floor")
    # the printed 7 s at 13 rev/hr is the other whole-second neighbour of period / 40
    assert sp.rounded_step_s(SPIN[12], 40, "ceil") == printed[12]


def test_adjacent_digit_swaps():
    assert sp.adjacent_digit_swaps("4.169") == [1.469, 4.619, 4.196]
    assert sp.adjacent_digit_swaps("1.1") == []  # equal neighbours give nothing new
    assert sp.adjacent_digit_swaps("-12") == [-21.0]


def test_printed_ixx_at_11_is_the_three_quarter_rule_with_two_digits_swapped():
    rows = published("spin")
    rule = 0.75 * rows["b-izz-11"]["value"]
    assert f"{rule:.3f}" != rows["b-ixx-11"]["published"]
    assert float(f"{rule:.3f}") in sp.adjacent_digit_swaps(rows["b-ixx-11"]["published"])
    # every other row follows the rule to the printed digits
    for r in RATES:
        if r != 11:
            assert abs(0.75 * rows[f"b-izz-{r:g}"]["value"] - rows[f"b-ixx-{r:g}"]["value"]) <= (
                0.0005 + 0.75 * 0.0005
            )


def brute_force_most_rows(basis, printed, half):
    """Every candidate coefficient that can be optimal is an interval end: try them all."""
    ends = np.concatenate([(printed - half) / basis, (printed + half) / basis])
    # an interval end lies on the boundary: allow the round-off of c * basis there
    slack = half + 1e-12 * np.abs(printed)
    return max(int(np.sum(np.abs(c * basis - printed) <= slack)) for c in ends)


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.floats(0.1, 10.0), min_size=1, max_size=8),
    st.lists(st.floats(0.5, 2.0), min_size=8, max_size=8),
    st.floats(1e-3, 0.2),
)
def test_most_rows_within_rounding_equals_brute_force(basis, factors, half):
    basis = np.array(basis)
    printed = basis * np.array(factors[: len(basis)])
    assume(np.all(printed - half > 0))  # the search's domain: positive interval ends
    count, at = sp.most_rows_within_rounding(basis, printed, half)
    assert count == brute_force_most_rows(basis, printed, half)
    # the coefficient returned reaches the count
    assert np.sum(np.abs(at * basis - printed) <= half + 1e-12 * np.abs(printed)) == count


def test_scaling_search_exact_family_and_a_wrong_one():
    basis = np.array([1.0, 2.0, 4.0, 8.0])
    printed = 0.25 * basis
    exact, wrong = sp.scaling_search({"exact": basis, "square": basis**2}, printed, 1e-4)
    assert exact.coefficient == pytest.approx(0.25, rel=1e-12)
    assert exact.rms_rel_err == pytest.approx(0.0, abs=1e-12)
    assert exact.rows_within_rounding == 4
    assert wrong.rows_within_rounding == 1
    # the least-squares fit of log(printed / basis) for basis^2: geometric mean of 0.25 / basis
    assert wrong.coefficient == pytest.approx(0.25 / np.exp(np.mean(np.log(basis))), rel=1e-12)
    with pytest.raises(ValueError, match="must be positive"):
        sp.most_rows_within_rounding([1.0, -1.0], [1.0, 1.0], 0.1)


def test_no_constant_lever_reproduces_appendix_b_precession():
    """Appendix B's torque (printed I_zz, Omega and precession) against a torque proportional
    to the stick diameter (a solar force with a constant lever) with the printed radius: no
    lever brings more than 6 of the 15 printed values to their three digits."""
    rows = published("spin")
    precess = np.array([rows[f"b-precess-{r:g}"]["value"] for r in RATES])
    radius = np.array([rows[f"b-radius-{r:g}"]["value"] for r in RATES])
    izz = np.array([rows[f"b-izz-{r:g}"]["value"] for r in RATES])
    basis = radius / (izz * RATES)  # precession per unit lever, up to a constant factor
    count, _ = sp.most_rows_within_rounding(basis, precess, 0.0005)
    assert count == 6
    # a shadow-like torque (radius squared) is worse
    assert sp.most_rows_within_rounding(radius * basis, precess, 0.0005)[0] < count
    # the scatter is no smooth trend: between neighbouring rows the lever-normalised printed
    # precession jumps by more than 10 % (9 -> 10 rev/hr), far beyond three printed digits
    normalised = precess / basis
    assert max(abs(a / b - 1) for a, b in itertools.pairwise(normalised)) > 0.1
