"""Deterministic figure output: Agg backend, no dates or tool versions in the file metadata."""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt

plt.rcParams.update(
    {
        "figure.figsize": (6.0, 4.0),
        "figure.dpi": 100,
        "savefig.bbox": "tight",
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


def save(fig, path: str | os.PathLike) -> None:
    """Save ``fig`` to ``path`` (format from the suffix) through a temporary file, then close it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{path.suffix}")
    try:
        fig.savefig(tmp, metadata=_METADATA.get(path.suffix.lower()))
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
        plt.close(fig)
