"""Suite-wide guards for the tests themselves."""

import os
import sys

import numpy as np
import pytest

from tests import mutation_record

_approx = pytest.approx
_DEFAULT_ABS = 1e-12  # pytest.approx's absolute tolerance when none is given
_DEFAULT_REL = 1e-6


def _guarded_approx(expected, rel=None, abs=None, nan_ok=False):
    """pytest.approx, refusing a default ``abs`` that would swamp the relative tolerance.

    Left to its default of 1e-12, the absolute tolerance decides every comparison of a small
    quantity: a fracture rate of 4e-15 per metre per second "matches" anything between -1e-12
    and 1e-12. Such a comparison must say what it means (``abs=0.0`` with its ``rel``: pytest
    drops the default relative tolerance once ``abs`` is given, or a real floor).
    """
    if abs is None:
        try:
            magnitudes = np.abs(np.asarray(expected, dtype=float)).ravel()
        except (TypeError, ValueError):
            magnitudes = np.array([])
        requested = _DEFAULT_REL if rel is None else rel
        # Looser than asked by 10x and looser than one part per million: a comparison that the
        # default abs decides, not the relative tolerance.
        loosest = max(10.0 * requested, 1e-6)
        swamped = magnitudes[(magnitudes > 0) & (_DEFAULT_ABS > loosest * magnitudes)]
        if swamped.size:
            raise AssertionError(
                f"pytest.approx({swamped.min():.3g}, rel={requested:g}) without abs=: the default "
                f"abs={_DEFAULT_ABS:g} would make the relative tolerance meaningless; pass abs="
            )
    return _approx(expected, rel=rel, abs=abs, nan_ok=nan_ok)


pytest.approx = _guarded_approx


@pytest.fixture(scope="session", autouse=True)
def _library_caches_cleared_for_each_mutant():
    """Under mutmut, each mutant's tests run in a process forked from one that has already run
    them: a result the library cached there (``functools.cache``) is the original code's and
    would hide the mutant from every test that reads it. mutmut names the mutant under test in
    ``MUTANT_UNDER_TEST``; its test session then starts with the library's result caches empty."""
    if "__mutmut_" in os.environ.get("MUTANT_UNDER_TEST", ""):
        mutation_record.clear_result_caches(sys.modules)
    yield
