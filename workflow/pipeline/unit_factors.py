"""Conversion factors that lss.units found, kept between jobs beside pint's own cache.

A job calls :func:`install` before converting: it hands the factors earlier jobs found to
``lss.units`` and, when the job ends, adds the ones it found itself to the file. The folder is
LSS_PINT_CACHE (the Snakefile sets it); without it nothing is kept. The file's name changes
with the installed pint and with ``lss.units.DEFINITIONS``.
"""

from __future__ import annotations

import atexit
import hashlib
import json
import os
import tempfile
from importlib.util import find_spec
from pathlib import Path

from lss import units


def factor_file() -> Path | None:
    """Where the factors are kept (None without LSS_PINT_CACHE). pint is identified by where it
    is installed and when its files were written: reading its version costs 30 ms."""
    folder = os.environ.get("LSS_PINT_CACHE")
    if not folder:
        return None
    origin = find_spec("pint").origin
    key = "\n".join([origin, str(os.stat(origin).st_mtime_ns), *units.DEFINITIONS])
    return Path(folder) / f"factors-{hashlib.sha256(key.encode()).hexdigest()[:16]}.json"


def read(path: Path | None) -> dict:
    """The factors in ``path``; none when it is absent or not a valid factor file."""
    if path is None:
        return {}
    try:
        stored = json.loads(path.read_text(encoding="utf-8"))
        if not isinstance(stored, dict):
            return {}
        units.check_factors(stored)
    except (OSError, ValueError):  # absent, cut short or not a factor file: start afresh
        return {}
    return stored


def load() -> dict:
    """Hand the stored factors to lss.units (a damaged file is ignored); return them."""
    stored = read(factor_file())
    units.remember_factors(stored)
    return stored


def save() -> None:
    """Add the factors this process found to the file (merged with what other jobs wrote)."""
    path = factor_file()
    found = units.remembered_factors()
    stored = read(path)
    if path is None or all(key in stored for key in found):
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            json.dump(stored | found, handle, sort_keys=True)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def install() -> None:
    """:func:`load` now and :func:`save` when the process exits."""
    load()
    atexit.register(save)
