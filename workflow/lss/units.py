"""One unit registry for the whole library: source units are converted here, at the edges."""

from __future__ import annotations

import os
import shutil

import pint


def _registry() -> pint.UnitRegistry:
    """pint's registry; with LSS_PINT_CACHE set (the Snakefile does), its parsed definitions are
    kept in that folder, which cuts building it from ~0.14 s to ~0.01 s in every job."""
    cache = os.environ.get("LSS_PINT_CACHE")
    if cache:
        try:
            return pint.UnitRegistry(cache_folder=cache)
        except Exception:  # a cache file cut short by a killed job: parse afresh
            shutil.rmtree(cache, ignore_errors=True)
    return pint.UnitRegistry()


ureg = _registry()
Q_ = ureg.Quantity

# Units the sources use that pint does not name the way the sources do.
ureg.define("rev_per_hr = revolution / hour")


def to_si(value: float, unit: str, target: str) -> float:
    """Convert ``value`` given in ``unit`` to ``target`` and return a bare float."""
    return float(Q_(value, unit).to(target).magnitude)


def rev_per_hr_to_rad_s(rate_rev_per_hr: float) -> float:
    """Spin rate in rev/hr (the thesis's unit) as rad/s."""
    return to_si(rate_rev_per_hr, "revolution / hour", "radian / second")
