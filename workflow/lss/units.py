"""One unit registry for the whole library: source units are converted here, at the edges.

pint does every conversion, but importing it and loading its registry costs about 0.2 s, which
was a tenth of a small stage's job. So each conversion factor pint finds is kept (with
LSS_PINT_CACHE set, as the Snakefile does, in a file beside pint's own cache) and pint is
imported only in a job that meets a unit pair no job has converted before. For a multiplicative
conversion pint itself returns ``value * factor``, so the stored factor gives the same bits.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
from functools import cache
from importlib.util import find_spec
from pathlib import Path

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


def factor_file() -> Path | None:
    """Where conversion factors are kept between jobs (None without LSS_PINT_CACHE); the name
    changes with the installed pint (its location and modification time: reading its version
    from the package metadata costs 30 ms) and with :data:`DEFINITIONS`."""
    folder = os.environ.get("LSS_PINT_CACHE")
    if not folder:
        return None
    origin = find_spec("pint").origin
    key = "\n".join([origin, str(os.stat(origin).st_mtime_ns), *DEFINITIONS])
    return Path(folder) / f"factors-{hashlib.sha256(key.encode()).hexdigest()[:16]}.json"


def _read_factors(path: Path | None) -> dict:
    if path is None:
        return {}
    try:
        stored = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):  # absent, or not ours to trust: start afresh
        return {}
    return stored if isinstance(stored, dict) else {}


def _store_factor(path: Path | None, key: str, factor: float | None) -> None:
    if path is None:
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    merged = _read_factors(path) | {key: factor}  # another job may have added its own
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            json.dump(merged, handle, sort_keys=True)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


_known: dict[str, float | None] | None = None


def conversion_factor(unit: str, target: str) -> float | None:
    """``f`` with (x ``unit``) = (x f ``target``), found by pint once and then remembered; None
    for a conversion with an offset (degC to K), which pint must do value by value."""
    global _known
    path = factor_file()
    if _known is None:
        _known = _read_factors(path)
    key = f"{unit} -> {target}"
    if key not in _known:
        quantity = registry().Quantity
        factor = float(quantity(1.0, unit).to(target).magnitude)  # raises for wrong dimensions
        multiplicative = quantity(0.0, unit).to(target).magnitude == 0.0
        _known[key] = factor if multiplicative else None
        _store_factor(path, key, _known[key])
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
