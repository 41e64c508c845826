"""Deterministic figure output: Agg backend, no dates or tool versions in the file metadata."""

from __future__ import annotations

import contextlib
import os
from functools import partial
from pathlib import Path

import matplotlib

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


def _write(fig, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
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
