"""The suite's own guards (tests/conftest.py) catch the comparisons they are meant to catch."""

import pytest


def test_a_small_value_compared_with_the_default_abs_is_refused():
    with pytest.raises(AssertionError, match="without abs="):
        pytest.approx(4.0e-15, rel=1e-6)


def test_the_trap_it_closes_is_real():
    # What the default abs would have let through: a value 200 times too large.
    assert 8.0e-13 == pytest.approx(4.0e-15, rel=1e-6, abs=1e-12)
    assert 8.0e-13 != pytest.approx(4.0e-15, rel=1e-6, abs=0.0)


@pytest.mark.parametrize("expected", [0.0, 1.0, 3.0e-4, [1.0, 2.0]])
def test_ordinary_comparisons_are_untouched(expected):
    assert expected == pytest.approx(expected)
