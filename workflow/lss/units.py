"""One unit registry for the whole library: source units are converted here, at the edges."""

from __future__ import annotations

import pint

# pint keeps the parsed definitions in the user's cache folder (keyed by their content hash):
# building the registry then takes ~0.01 s instead of ~0.14 s in every job.
ureg = pint.UnitRegistry(cache_folder=":auto:")
Q_ = ureg.Quantity

# Units the sources use that pint does not name the way the sources do.
ureg.define("rev_per_hr = revolution / hour")


def to_si(value: float, unit: str, target: str) -> float:
    """Convert ``value`` given in ``unit`` to ``target`` and return a bare float."""
    return float(Q_(value, unit).to(target).magnitude)


def rev_per_hr_to_rad_s(rate_rev_per_hr: float) -> float:
    """Spin rate in rev/hr (the thesis's unit) as rad/s."""
    return to_si(rate_rev_per_hr, "revolution / hour", "radian / second")
