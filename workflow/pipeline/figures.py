"""Deterministic figure output: Agg backend, no dates or tool versions in the file metadata, and
data at the precision the computation guarantees (:func:`_put_on_grid`)."""

from __future__ import annotations

import contextlib
import math
import os
from functools import partial
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")

import matplotlib.pyplot as plt
from matplotlib import font_manager
from matplotlib.backends.backend_agg import FigureCanvasAgg

from pipeline import parallel


def use_bundled_fonts() -> None:
    """Draw only with the fonts matplotlib ships, whatever the user's font cache lists.

    The cache (``~/.cache/matplotlib``) is shared by every matplotlib on the machine; one built
    by another installation lacks this one's bundled fonts, and "DejaVu Sans" then resolves to
    the system's copy, which changes the figure files' bytes. Keeping only the bundled fonts
    (added from matplotlib's data directory when the cache lacks them) makes the choice the
    same on every machine with this matplotlib.
    """
    bundled = Path(matplotlib.get_data_path(), "fonts", "ttf")
    manager = font_manager.fontManager
    manager.ttflist = [f for f in manager.ttflist if Path(f.fname).parent == bundled]
    listed = {Path(f.fname).name for f in manager.ttflist}
    for path in sorted(bundled.glob("*.ttf")):
        if path.name not in listed:
            manager.addfont(str(path))
    # forget any lookup made with the old list
    font_manager.FontManager._findfont_cached.cache_clear()


use_bundled_fonts()

plt.rcParams.update(
    {
        "figure.figsize": (6.0, 4.0),
        "figure.dpi": 100,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "font.size": 10,
        "svg.hashsalt": "lss",
        # Type 3: matplotlib writes the glyphs itself; Type 42 subsets fonts with fontTools,
        # which took ~0.4 s of every figure's save.
        "pdf.fonttype": 3,
    }
)

_METADATA = {
    ".pdf": {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None},
    ".png": {"Software": None},
    ".svg": {"Date": None, "Creator": None},
}


def new(*args, **kwargs):
    """``plt.subplots`` with the project's defaults."""
    return plt.subplots(*args, **kwargs)


def _tight_bbox(fig):
    """The figure's tight bounding box (inches, padded), measured with the Agg renderer.

    savefig's own ``bbox_inches="tight"`` finds it by drawing the whole figure once more through
    the PDF backend, about a fifth of the cost of saving a figure; text extents from Agg differ
    from the PDF's by far less than the padding.
    """
    canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
    renderer = canvas.get_renderer()
    return fig.get_tightbbox(renderer).padded(plt.rcParams["savefig.pad_inches"])


# Figures saved inside a `batch()` block or after `defer()`, written at its end; else None.
_pending: list | None = None


def save(fig, path: str | os.PathLike) -> None:
    """Save ``fig`` to ``path`` (format from the suffix) through a temporary file, then close it.

    Inside :func:`batch` the figure is written when the block ends instead.
    """
    if _pending is not None:
        _pending.append((fig, Path(path)))
        return
    try:
        _write(fig, Path(path))
    finally:
        plt.close(fig)


# The figures' precision (the policy of pipeline.io): data and limits on a grid of this share of
# each axis's span (log axes: this many significant digits), 0.003 pt of a 300 pt wide axis,
# far below a printed dot; 3D drawings (the mode shapes, whose projection adds its own
# arithmetic) on a coarser one, 0.03 pt. Round-off that moves with the machine's BLAS kernel
# stays off the page.
GRID_SHARE = 1e-5
GRID_SHARE_3D = 1e-4
LOG_DIGITS = 5


def _grid_step(low: float, high: float, share: float = GRID_SHARE) -> float:
    """The power of ten at most ``share`` of the span ``high - low``."""
    span = abs(high - low)
    if not math.isfinite(span) or span == 0.0:
        return 0.0
    return float(f"1e{math.floor(math.log10(span)) + round(math.log10(share))}")


def _on_axis_grid(values, step: float, log: bool):
    values = np.asarray(values, dtype=float)
    if log:
        flat = [float(f"{v:.{LOG_DIGITS}g}") for v in values.ravel()]
        return np.asarray(flat).reshape(values.shape) + 0.0
    if step == 0.0:
        return values
    if step < 1.0:  # divide by the exact integer 1/step: the nearest double to each grid value
        inverse = float(round(1.0 / step))
        return np.round(values * inverse) / inverse + 0.0
    return np.round(values / step) * step + 0.0


def _put_on_grid(fig) -> None:
    """Round every axes' limits, and its lines', markers' and filled areas' data, to the grid
    of :data:`GRID_SHARE`, so that round-off does not change the file's bytes."""
    for ax in fig.axes:
        if hasattr(ax, "get_zlim"):
            _put_3d_on_grid(ax)
            continue
        steps, logs = [], []
        for get, set_, scale in (
            (ax.get_xlim, ax.set_xlim, ax.get_xscale()),
            (ax.get_ylim, ax.set_ylim, ax.get_yscale()),
        ):
            low, high = get()
            log = scale == "log"
            step = 0.0 if log else _grid_step(low, high)
            if all(math.isfinite(v) for v in (low, high)):
                set_(*(_on_axis_grid([low, high], step, log).tolist()))
            steps.append(step)
            logs.append(log)
        for line in ax.get_lines():
            x, y = line.get_xdata(orig=False), line.get_ydata(orig=False)
            if _numeric(x) and _numeric(y):
                line.set_data(
                    _on_axis_grid(x, steps[0], logs[0]), _on_axis_grid(y, steps[1], logs[1])
                )
        for collection in ax.collections:
            offsets = collection.get_offsets()
            if len(offsets) and _numeric(offsets):
                collection.set_offsets(_xy_on_grid(offsets, steps, logs))
            if collection.get_transform() != ax.transData:
                continue  # paths in points (a scatter's markers), not data
            for path in collection.get_paths():
                if len(path.vertices):
                    with contextlib.suppress(AttributeError):  # a read-only shared path
                        path.vertices = _xy_on_grid(path.vertices, steps, logs)


def _put_3d_on_grid(ax) -> None:
    """:func:`_put_on_grid` of 3D axes (linear): limits and lines in x, y and z."""
    steps = []
    for get, set_ in (
        (ax.get_xlim3d, ax.set_xlim3d),
        (ax.get_ylim3d, ax.set_ylim3d),
        (ax.get_zlim3d, ax.set_zlim3d),
    ):
        low, high = get()
        step = _grid_step(low, high, GRID_SHARE_3D)
        set_(*(_on_axis_grid([low, high], step, False).tolist()))
        steps.append(step)
    for line in ax.get_lines():
        if hasattr(line, "get_data_3d"):
            data = line.get_data_3d()
            line.set_data_3d(
                *(_on_axis_grid(v, st, False) for v, st in zip(data, steps, strict=True))
            )


def _numeric(values) -> bool:
    return np.asarray(values).dtype.kind in "fiu"


def _xy_on_grid(xy, steps, logs):
    xy = np.array(xy, dtype=float)
    xy[:, 0] = _on_axis_grid(xy[:, 0], steps[0], logs[0])
    xy[:, 1] = _on_axis_grid(xy[:, 1], steps[1], logs[1])
    return xy


def _write(fig, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    _put_on_grid(fig)
    tmp = path.with_name(f".{path.name}.tmp{path.suffix}")
    try:
        fig.savefig(tmp, bbox_inches=_tight_bbox(fig), metadata=_METADATA.get(path.suffix.lower()))
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def defer() -> None:
    """From now on :func:`save` only records a figure; :func:`write_deferred` writes them.

    For scripts without a ``main()`` to wrap in :func:`batch`. A script that fails before
    :func:`write_deferred` writes none of its figures.
    """
    global _pending
    if _pending is None:
        _pending = []


def write_deferred(workers: int | None = None) -> None:
    """Write the figures recorded since :func:`defer`, several at a time, and close them.

    Drawing and writing a figure (0.1-0.6 s each) is most of a plotting script's time; they are
    written side by side on the CPUs that are free (:func:`pipeline.parallel.run_side_by_side`),
    each file exactly as :func:`save` would write it.
    """
    global _pending
    pending, _pending = _pending or [], None
    try:
        parallel.run_side_by_side(
            [(f"writing figure {path}", partial(_write, fig, path)) for fig, path in pending],
            workers,
        )
    finally:
        for fig, _ in pending:
            plt.close(fig)


@contextlib.contextmanager
def batch(workers: int | None = None):
    """:func:`defer` for the block, then :func:`write_deferred`; if the block raises, no figure
    of it is written. Inside an outer batch, the outer one writes them."""
    global _pending
    if _pending is not None:
        yield
        return
    defer()
    try:
        yield
    except BaseException:
        for fig, _ in _pending:
            plt.close(fig)
        _pending = None
        raise
    write_deferred(workers)
