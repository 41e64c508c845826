"""The whole scorecard as one self-contained HTML page: sortable, filterable, no network.

The PDF prints only the rows that are not matches; this page carries every row and the ledger
entry each row names. The page's words, layout and script are the template
``paper/web/scorecard.html.j2``; this module turns the scorecard's rows into the cells it shows
(display text, and the full value a numeric column sorts by).
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path

from pipeline.scoring import STATUSES, printed_decimal, status_counts

# Shown columns: scorecard key, heading, whether the column sorts as numbers.
PAGE_COLUMNS = (
    ("id", "id", False),
    ("stage", "stage", False),
    ("location", "where", False),
    ("quantity", "quantity", False),
    ("unit", "unit", False),
    ("published", "published", True),
    ("reproduced", "reproduced", True),
    ("rel_error", "error (%)", True),
    ("status", "status", False),
    ("ledger", "ledger", False),
    ("prediction", "prediction", False),
    ("note", "note", False),
)
DISPLAY_DIGITS = 6  # significant digits shown, as in the PDF; a column sorts by the full value


def _number(value) -> float | None:
    """A finite float, or None for a missing or non-finite cell."""
    if value is None or value == "":
        return None
    number = float(value)
    return number if math.isfinite(number) else None


def _numeric_cell(key: str, number: float | None, text: str | None = None) -> dict:
    if number is None:
        return {"key": key, "text": "--", "sort": "", "link": None}
    shown = text if text is not None else f"{number:.{DISPLAY_DIGITS}g}"
    return {"key": key, "text": shown, "sort": repr(number), "link": None}


def page_cells(row: Mapping) -> list[dict]:
    """The cells of one scorecard row, in :data:`PAGE_COLUMNS` order."""
    cells = []
    for key, _heading, _numeric in PAGE_COLUMNS:
        value = row[key]
        if key == "published":
            cells.append(_numeric_cell(key, float(printed_decimal(str(value))), str(value)))
        elif key == "reproduced":
            cells.append(_numeric_cell(key, _number(value)))
        elif key == "rel_error":
            number = _number(value)
            cells.append(_numeric_cell(key, None if number is None else 100.0 * number))
        else:
            text = "" if value is None else str(value)
            link = text if key == "ledger" and text else None
            cells.append({"key": key, "text": text, "sort": None, "link": link})
    return cells


def scorecard_page(card: Sequence[Mapping], ledger: Sequence[Mapping], template: str) -> str:
    """The page: every scorecard row and every ledger entry, rendered through ``template``."""
    import jinja2  # only this job renders HTML

    environment = jinja2.Environment(
        autoescape=True, undefined=jinja2.StrictUndefined, keep_trailing_newline=True
    )
    counts = status_counts(card) | {"total": len(card)}
    rows = [
        {"status": row["status"], "stage": row["stage"], "cells": page_cells(row)} for row in card
    ]
    return environment.from_string(template).render(
        columns=[{"key": k, "heading": h, "numeric": n} for k, h, n in PAGE_COLUMNS],
        rows=rows,
        ledger=list(ledger),
        stages=list(dict.fromkeys(row["stage"] for row in card)),
        statuses=STATUSES,
        counts=counts,
    )


def write_scorecard_page(
    card: Sequence[Mapping],
    ledger: Sequence[Mapping],
    template_path: str | os.PathLike,
    path: str | os.PathLike,
) -> None:
    """Render :func:`scorecard_page` from the template file and write it atomically."""
    from pipeline.io import atomic_write_text

    template = Path(template_path).read_text(encoding="utf-8")
    atomic_write_text(path, scorecard_page(card, ledger, template))
