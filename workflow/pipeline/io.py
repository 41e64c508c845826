"""Deterministic CSV and JSON writers, and atomic file replacement.

Precision policy: every artefact carries the digits its computation guarantees on any machine,
so that another CPU, BLAS kernel or thread count writes the same bytes. Measured across
OpenBLAS kernels (Haswell, Sandybridge, Prescott), the finite-element eigenvalues move by up
to 2e-9 relative (condition number times machine precision), the root finders' and
continuation solutions by up to 4e-8; closed forms and direct solves by 1e-15. So, once:

- tables (CSV) and JSON (headlines, checks): :data:`SIGNIFICANT_DIGITS` significant digits,
  two orders above the largest of those differences;
- scored values (``reproduced.csv``, the scorecard): :data:`SCORED_DIGITS`, one guard digit
  beyond the longest printed value (9 digits) that the scorecard rounds them to;
- the numbers handed downstream (``selection.json``, ``stick_design.json``,
  ``design_loads.json``, ``members.json``): :data:`INTERFACE_DIGITS`. They come from closed
  forms and direct solves, which hold 13 digits on any machine, and the stages that read them
  then compute with their values to 1e-10, not to the 5e-7 of six digits;
- the report's prose and tables: 4 significant digits unless a column says fewer
  (``pipeline.latex``); figures: their data on a grid of 1e-6 of the axes' span
  (``pipeline.figures``);
- zero is written unsigned (``0``, never ``-0``). A quantity that is round-off of a larger
  one (a residual, a rigid-body frequency, an antisymmetric part) is snapped to zero by
  :func:`snap_round_off` against the scale of its problem before it is written, or reported as
  a bound, never printed as a value.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from decimal import ROUND_CEILING, Decimal
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pandas only for the annotation: JSON-only jobs skip its 0.4 s import
    import pandas as pd

SIGNIFICANT_DIGITS = 6
SCORED_DIGITS = 10
INTERFACE_DIGITS = 10
FLOAT_FORMAT = f"%.{SIGNIFICANT_DIGITS}g"
SCORED_FORMAT = f"%.{SCORED_DIGITS}g"
# Relative size below which a result is round-off of its problem's scale: a few hundred times
# machine precision (2.2e-16) covers the sums of a few hundred terms that the solvers form.
ROUND_OFF_RELATIVE = 1e-12


def rounded(value: float, digits: int = SIGNIFICANT_DIGITS) -> float:
    """``value`` at ``digits`` significant digits (correctly rounded, as the writers print it),
    without a sign on zero."""
    return float(f"{value:.{digits}g}") + 0.0


def snap_round_off(value, scale: float, relative: float = ROUND_OFF_RELATIVE):
    """``value`` (a number or an array), with entries of size below ``relative`` times ``scale``
    (the size of the quantities it was computed from) set to exactly zero: they are round-off,
    whose size and sign depend on the machine."""
    import numpy as np

    array = np.asarray(value, dtype=float)
    snapped = np.where(np.abs(array) <= relative * abs(float(scale)), 0.0, array) + 0.0
    return float(snapped) if snapped.ndim == 0 else snapped


def resolve(value: float, resolution: float) -> float:
    """``value`` on the grid of the power of ten at most ``resolution`` (the absolute precision
    its computation guarantees): the digits below it, which round-off sets, are dropped; a value
    below half of it is zero."""
    if not (math.isfinite(value) and resolution > 0):  # NaN resolution too
        return value
    step = Decimal(1).scaleb(math.floor(math.log10(resolution)))
    return float(Decimal(value).quantize(step)) + 0.0


def round_off_bound(scale: float) -> float:
    """The largest difference that is round-off of quantities of size ``scale``
    (:data:`ROUND_OFF_RELATIVE` of it), rounded up to the two digits the report prints."""
    bound = Decimal(ROUND_OFF_RELATIVE * abs(float(scale)))
    if bound == 0:
        return 0.0
    return float(bound.quantize(Decimal(1).scaleb(bound.adjusted() - 1), rounding=ROUND_CEILING))


def agreement(gap: float, scale: float) -> str:
    """How closely two computations of one quantity of size ``scale`` agree, as plain text:
    "to round-off (below 2.5e-11)" when ``gap`` is round-off, else "to" the gap itself."""
    bound = round_off_bound(scale)
    return f"to round-off (below {bound:.2g})" if abs(gap) <= bound else f"to {abs(gap):.2g}"


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write_text(path: str | os.PathLike, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file, so a crash never leaves half a file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as handle:
            handle.write(text)
            # mkstemp makes the file private (0600); give it the mode open() would have.
            os.chmod(handle.fileno(), 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_csv(
    frame: pd.DataFrame, path: str | os.PathLike, float_format: str = FLOAT_FORMAT
) -> None:
    """Write a table with a fixed float format and Unix line ends (byte-identical reruns)."""
    frame = frame.copy()
    for column in frame.columns:
        if frame[column].dtype.kind == "f":
            frame[column] = frame[column] + 0.0  # -0.0 + 0.0 is +0.0: no signed zeros
        elif frame[column].dtype == object:  # floats among other values: formatted as well
            frame[column] = [
                float_format % (v + 0.0) if isinstance(v, float) and math.isfinite(v) else v
                for v in frame[column]
            ]
    text = frame.to_csv(index=False, float_format=float_format, lineterminator="\n")
    atomic_write_text(path, text)


def write_frames(frames: Mapping[str, pd.DataFrame], tables: Mapping, outputs) -> None:
    """A stage's tables: each frame to ``outputs[<name>_csv]``, and the tabular body of each
    that has a table (:class:`pipeline.latex.Table`) to ``outputs[<name>_tex]``."""
    for name, frame in frames.items():
        write_csv(frame, outputs[f"{name}_csv"])
        if name in tables:
            tables[name].write(frame, outputs[f"{name}_tex"])


def _csv_cell(value, float_format: str = FLOAT_FORMAT):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return ""
    if isinstance(value, float):  # numpy's float64 too
        return float_format % (value + 0.0)
    return value if isinstance(value, str) else str(value)


def write_records_csv(
    records: Iterable[Mapping],
    columns: Sequence[str],
    path: str | os.PathLike,
    float_format: str = FLOAT_FORMAT,
) -> None:
    """:func:`write_csv` of rows given as mappings, without pandas: the same bytes as pandas
    writes for columns of strings, integers and floats (NaN and None as empty cells)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(columns)
    for record in records:
        writer.writerow([_csv_cell(record[c], float_format) for c in columns])
    atomic_write_text(path, buffer.getvalue())


def _clean(value, digits: int = SIGNIFICANT_DIGITS):
    """Turn numpy scalars and non-finite floats into plain JSON-safe values, and floats into
    their ``digits`` significant digits."""
    if isinstance(value, Mapping):
        return {str(k): _clean(v, digits) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v, digits) for v in value]
    if hasattr(value, "item") and not isinstance(value, (str, bytes)):
        value = value.item()
    if isinstance(value, float):
        return rounded(value, digits) if math.isfinite(value) else None
    return value


def write_json(obj, path: str | os.PathLike, digits: int = SIGNIFICANT_DIGITS) -> None:
    """Write JSON with sorted keys and a trailing newline, floats at ``digits`` significant
    digits (:data:`INTERFACE_DIGITS` for the numbers handed downstream)."""
    text = json.dumps(_clean(obj, digits), indent=2, sort_keys=True, allow_nan=False) + "\n"
    atomic_write_text(path, text)


def read_json(path: str | os.PathLike):
    with open(path, encoding="utf-8") as handle:
        return json.load(handle)
