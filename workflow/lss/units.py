"""One unit registry for the whole library: source units are converted here, at the edges.

pint does every conversion, but importing it and loading its registry costs about 0.2 s, a
tenth of a small stage's job. So each conversion factor pint finds is remembered, and can be
handed to later jobs (:mod:`pipeline.unit_factors` keeps them in a file): pint is imported only
for a unit pair that no job has converted before. For a multiplicative conversion pint itself
returns ``value * factor``, so a remembered factor gives the same bits.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Mapping
from functools import cache

# Units the sources use that pint does not name the way the sources do.
DEFINITIONS = ("rev_per_hr = revolution / hour",)


def _registry():
    """pint's registry; with LSS_PINT_CACHE set (the Snakefile does), its parsed definitions are
    kept in that folder, which cuts building it from ~0.14 s to ~0.01 s in every job."""
    import pint

    cache_folder = os.environ.get("LSS_PINT_CACHE")
    if cache_folder:
        try:
            return pint.UnitRegistry(cache_folder=cache_folder)
        except Exception:  # a cache file cut short by a killed job: parse afresh
            shutil.rmtree(cache_folder, ignore_errors=True)
    return pint.UnitRegistry()


@cache
def registry():
    """The library's registry (built on first use), with :data:`DEFINITIONS` added."""
    ureg = _registry()
    for definition in DEFINITIONS:
        ureg.define(definition)
    return ureg


def __getattr__(name: str):
    # ``units.ureg`` and ``units.Q_`` build the registry only when somebody asks for them.
    if name == "ureg":
        return registry()
    if name == "Q_":
        return registry().Quantity
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


_known: dict[str, float | None] = {}


def remembered_factors() -> dict[str, float | None]:
    """The conversion factors found so far, by ``"unit -> target"`` (None: has an offset)."""
    return dict(_known)


def check_factors(factors: Mapping[str, float | None]) -> None:
    """Raise ValueError unless every entry is ``"unit -> target": float or None``."""
    for key, factor in factors.items():
        if not isinstance(key, str) or " -> " not in key:
            raise ValueError(f"not a conversion key: {key!r}")
        if factor is not None and (isinstance(factor, bool) or not isinstance(factor, float)):
            raise ValueError(f"conversion factor for {key!r} is not a float: {factor!r}")


def remember_factors(factors: Mapping[str, float | None]) -> None:
    """Take factors found earlier (by another job: :mod:`pipeline.unit_factors` keeps them)."""
    check_factors(factors)  # all checked before any is taken
    _known.update(factors)


def conversion_factor(unit: str, target: str) -> float | None:
    """``f`` with (x ``unit``) = (x f ``target``), found by pint once and then remembered; None
    for a conversion with an offset (degC to K), which pint must do value by value."""
    key = f"{unit} -> {target}"
    if key not in _known:
        quantity = registry().Quantity
        factor = float(quantity(1.0, unit).to(target).magnitude)  # raises for wrong dimensions
        multiplicative = quantity(0.0, unit).to(target).magnitude == 0.0
        _known[key] = factor if multiplicative else None
    return _known[key]


def to_si(value: float, unit: str, target: str) -> float:
    """Convert ``value`` given in ``unit`` to ``target`` and return a bare float."""
    factor = conversion_factor(unit, target)
    if factor is None:
        return float(registry().Quantity(value, unit).to(target).magnitude)
    return float(value) * factor


def rev_per_hr_to_rad_s(rate_rev_per_hr: float) -> float:
    """Spin rate in rev/hr (the thesis's unit) as rad/s."""
    return to_si(rate_rev_per_hr, "revolution / hour", "radian / second")
