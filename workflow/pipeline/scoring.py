"""Scorecard of published against reproduced values, and the errata/assumptions ledger."""

from __future__ import annotations

import csv
import math
import os
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from decimal import ROUND_HALF_UP, Decimal, InvalidOperation
from typing import TYPE_CHECKING

from pipeline.io import SCORED_FORMAT, read_json, write_csv, write_json, write_records_csv

if TYPE_CHECKING:  # the scorecard job works on rows: pandas (0.4 s) only for the stages' frames
    import pandas as pd

PUBLISHED_COLUMNS = [
    "id",
    "seed",
    "location",
    "quantity",
    "unit",
    "published",
    "tolerance",
    "tolerance_reason",
]
REPRODUCED_COLUMNS = ["id", "reproduced", "ledger", "note"]
LEDGER_KEYS = ("id", "topic", "source_says", "finding", "evidence")
SCORECARD_COLUMNS = [
    "id",
    "stage",
    "seed",
    "location",
    "quantity",
    "unit",
    "published",
    "reproduced",
    "rel_error",
    "status",
    "ledger",
    "note",
]
STATUSES = ("match", "explained", "mismatch")


def write_reproduced(rows: Iterable[Mapping], path: str | os.PathLike) -> None:
    """Write a stage's reproduced values (dicts with id, reproduced, optional ledger and note)."""
    records = []
    seen = set()
    for row in rows:
        rid = str(row["id"])
        if rid in seen:
            raise ValueError(f"reproduced id {rid!r} written twice")
        seen.add(rid)
        value = row["reproduced"]
        value = float("nan") if value is None else float(value)
        records.append(
            {
                "id": rid,
                "reproduced": value,
                "ledger": row.get("ledger", "") or "",
                "note": row.get("note", "") or "",
            }
        )
    import pandas as pd

    frame = pd.DataFrame.from_records(records, columns=REPRODUCED_COLUMNS)
    write_csv(frame.sort_values("id", kind="stable"), path, float_format=SCORED_FORMAT)


def ledger_entry(key: str, topic: str, source_says: str, finding: str, evidence: str) -> dict:
    """One ledger entry, in the fields of :data:`LEDGER_KEYS`."""
    return dict(zip(LEDGER_KEYS, (key, topic, source_says, finding, evidence), strict=True))


def write_ledger(entries: Iterable[Mapping], path: str | os.PathLike) -> None:
    """Write a stage's ledger entries; each must carry every key of :data:`LEDGER_KEYS`."""
    cleaned = []
    seen = set()
    for entry in entries:
        missing = [k for k in LEDGER_KEYS if not str(entry.get(k, "")).strip()]
        if missing:
            raise ValueError(f"ledger entry {entry.get('id')!r} lacks {missing}")
        if entry["id"] in seen:
            raise ValueError(f"ledger id {entry['id']!r} written twice")
        seen.add(entry["id"])
        cleaned.append({k: str(entry[k]) for k in LEDGER_KEYS})
    write_json(sorted(cleaned, key=lambda e: e["id"]), path)


def _csv_rows(path: str | os.PathLike) -> tuple[list[str], list[dict[str, str]]]:
    with open(path, encoding="utf-8", newline="") as handle:
        reader = csv.DictReader(handle)
        return list(reader.fieldnames or []), list(reader)


def read_seed_names(path: str | os.PathLike) -> frozenset[str]:
    """The source files a published row may name as its ``seed`` (``resources/seeds.csv``)."""
    _, rows = _csv_rows(path)
    return frozenset(row["seed"] for row in rows)


def read_published_rows(
    path: str | os.PathLike, seeds: frozenset[str] | None = None
) -> list[dict[str, str]]:
    """Read a published-values file as rows of strings (``published`` as printed), checked.

    With ``seeds`` (:func:`read_seed_names`), every row's ``seed`` must name one of them: the
    scorecard names each source by its file, in one form for every stage.
    """
    columns, rows = _csv_rows(path)
    missing = [c for c in PUBLISHED_COLUMNS if c not in columns]
    if missing:
        raise ValueError(f"{path}: missing columns {missing}")
    if seeds is not None:
        unknown = [(row["id"], row["seed"]) for row in rows if row["seed"] not in seeds]
        if unknown:
            raise ValueError(
                f"{path}: seed not one of {sorted(seeds)} in rows {unknown[:5]}"
                + (f" and {len(unknown) - 5} more" if len(unknown) > 5 else "")
            )
    seen, dupes = set(), set()
    for row in rows:
        (dupes if row["id"] in seen else seen).add(row["id"])
    if dupes:
        raise ValueError(f"{path}: duplicated ids {sorted(dupes)}")
    for row in rows:
        printed_decimal(row["published"])  # fail early on an unreadable printed value
        if row["tolerance"] and not row["tolerance_reason"].strip():
            raise ValueError(f"{path}: row {row['id']} has a tolerance without a reason")
        if row["tolerance"] and printed_bound(row["published"]) is not None:
            raise ValueError(f"{path}: row {row['id']} is a bound; a bound takes no tolerance")
    return rows


def read_published(path: str | os.PathLike) -> pd.DataFrame:
    """:func:`read_published_rows` as a frame of strings."""
    import pandas as pd

    columns, _ = _csv_rows(path)
    return pd.DataFrame(read_published_rows(path), columns=columns, dtype=str)


def read_reproduced_rows(path: str | os.PathLike) -> list[dict]:
    """A stage's reproduced values as :func:`write_reproduced` wrote them (NaN for none)."""
    _, rows = _csv_rows(path)
    return [
        {
            "id": row["id"],
            "reproduced": float(row["reproduced"]) if row["reproduced"] else math.nan,
            "ledger": row["ledger"],
            "note": row["note"],
        }
        for row in rows
    ]


def printed_bound(printed: str) -> str | None:
    """``">"`` or ``"<"`` when the source states a bound ("more than 30 dB" is written >30)."""
    head = str(printed).strip()[:1]
    return head if head in ("<", ">") else None


def printed_decimal(printed: str) -> Decimal:
    """The published value (of a bound: its limit) as a Decimal, keeping the printed digits."""
    text = str(printed).replace(",", "").strip()
    if printed_bound(text) is not None:
        text = text[1:].strip()
    try:
        return Decimal(text)
    except InvalidOperation as exc:
        raise ValueError(f"published value {printed!r} is not a number") from exc


def satisfies_bound(reproduced: float, printed: str) -> bool:
    """True when ``reproduced`` lies strictly on the stated side of a printed bound."""
    reproduced = float(reproduced)
    if not math.isfinite(reproduced):
        return False
    limit = float(printed_decimal(printed))
    return reproduced > limit if printed_bound(printed) == ">" else reproduced < limit


def rounds_to_printed(reproduced: float, printed: str) -> bool:
    """True when ``reproduced`` rounded to the printed number's last digit equals it."""
    reproduced = float(reproduced)  # numpy scalars' repr is not a bare number
    if not math.isfinite(reproduced):
        return False
    target = printed_decimal(printed)
    quantum = Decimal(1).scaleb(target.as_tuple().exponent)
    return Decimal(repr(reproduced)).quantize(quantum, rounding=ROUND_HALF_UP) == target


def relative_error(reproduced: float, published: float) -> float:
    if not math.isfinite(reproduced):
        return float("nan")
    if published == 0:
        return abs(reproduced)
    return (reproduced - published) / abs(published)


def _text(value) -> str:
    """A cell as text: missing (None, NaN) as the empty string."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return ""
    return str(value)


def score_rows(
    published: Sequence[Mapping], reproduced: Sequence[Mapping], ledger_ids, stage: str
) -> list[dict]:
    """Score one stage's published values (rows) against what it reproduced (rows)."""
    known_ledger = set(ledger_ids)
    extra = sorted({r["id"] for r in reproduced} - {p["id"] for p in published})
    if extra:
        raise ValueError(f"stage {stage}: reproduced ids with no published row: {extra}")
    by_id = {rep["id"]: rep for rep in reproduced}
    rows = []
    for pub in published:
        printed = pub["published"]
        value = printed_decimal(printed)
        row = {c: pub[c] for c in ("id", "seed", "location", "quantity", "unit", "published")}
        row["stage"] = stage
        if pub["id"] not in by_id:
            rows.append(row | _verdict(float("nan"), float("nan"), "mismatch", "", "not computed"))
            continue
        rep = by_id[pub["id"]]
        got = float(rep["reproduced"])
        rel = relative_error(got, float(value))
        tolerance = float(pub["tolerance"]) if pub["tolerance"] else None
        ledger, note = _text(rep["ledger"]), _text(rep["note"])
        matched = _match(got, printed, rel, tolerance, pub["tolerance_reason"])
        if matched:
            status, why = "match", matched
        elif ledger and ledger in known_ledger:
            status, why = "explained", f"see ledger {ledger}"
        elif ledger:
            status, why = "mismatch", f"ledger entry {ledger} does not exist"
        else:
            status, why = "mismatch", "no explanation"
        rows.append(row | _verdict(got, rel, status, ledger, "; ".join(filter(None, [note, why]))))
    return [{c: r[c] for c in SCORECARD_COLUMNS} for r in rows]


def score(
    published: pd.DataFrame, reproduced: pd.DataFrame, ledger_ids: Sequence[str], stage: str
) -> pd.DataFrame:
    """:func:`score_rows` of frames, as a frame."""
    import pandas as pd

    rows = score_rows(
        published.to_dict("records"), reproduced.to_dict("records"), ledger_ids, stage
    )
    return pd.DataFrame.from_records(rows, columns=SCORECARD_COLUMNS)


def _match(got: float, printed: str, rel: float, tolerance, reason: str) -> str:
    """Why ``got`` reproduces the printed value, or "" when it does not."""
    if printed_bound(printed) is not None:
        return f"meets the printed bound {printed}" if satisfies_bound(got, printed) else ""
    if rounds_to_printed(got, printed):
        return "rounds to the printed digits"
    if tolerance is not None and math.isfinite(rel) and abs(rel) <= tolerance:
        return f"within {tolerance:g}: {reason}"
    return ""


def _verdict(got, rel, status, ledger, note):
    return {"reproduced": got, "rel_error": rel, "status": status, "ledger": ledger, "note": note}


def collect_rows(
    stages: Sequence[str], published_paths, reproduced_paths, ledger_paths, seeds=None
):
    """Score every stage; return (scorecard rows, ledger rows), without pandas.

    A stage's reproduced values and its ledger are each one file or a list of files (its own
    and those of its sub-studies' rules); the parts are read together, the ledger by id.
    ``seeds`` (:func:`read_seed_names`) are the source files a published row may name.
    """
    ledger = []
    for stage, paths in zip(stages, ledger_paths, strict=True):
        entries = [entry for path in _parts(paths) for entry in read_json(path)]
        for entry in sorted(entries, key=lambda e: e["id"]):
            ledger.append({"stage": stage, **{k: entry[k] for k in LEDGER_KEYS}})
    seen, twice = set(), set()
    for entry in ledger:
        (twice if entry["id"] in seen else seen).add(entry["id"])
    if twice:
        raise ValueError(f"ledger ids used twice: {sorted(twice)}")
    card = []
    for stage, pub_path, rep_paths in zip(stages, published_paths, reproduced_paths, strict=True):
        stage_ledger = [e["id"] for e in ledger if e["stage"] == stage]
        reproduced = [row for path in _parts(rep_paths) for row in read_reproduced_rows(path)]
        twice = sorted(i for i, n in Counter(row["id"] for row in reproduced).items() if n > 1)
        if twice:
            raise ValueError(f"stage {stage}: ids reproduced twice: {twice}")
        card += score_rows(read_published_rows(pub_path, seeds), reproduced, stage_ledger, stage)
    return card, ledger


def _parts(paths) -> list:
    """One path, or a list of them, as a list."""
    return [paths] if isinstance(paths, (str, os.PathLike)) else list(paths)


def collect(stages: Sequence[str], published_paths, reproduced_paths, ledger_paths):
    """:func:`collect_rows` as (scorecard frame, ledger frame)."""
    import pandas as pd

    card, ledger = collect_rows(stages, published_paths, reproduced_paths, ledger_paths)
    return (
        pd.DataFrame.from_records(card, columns=SCORECARD_COLUMNS),
        pd.DataFrame.from_records(ledger, columns=["stage", *LEDGER_KEYS]),
    )


def _records(table) -> list[dict]:
    """Rows of a frame or of a list of mappings."""
    return table.to_dict("records") if hasattr(table, "to_dict") else [dict(r) for r in table]


def status_counts(card) -> dict[str, int]:
    """How many rows of the scorecard (frame or rows) have each status."""
    statuses = [r["status"] for r in _records(card)]
    return {s: statuses.count(s) for s in STATUSES}


def summary_line(card) -> str:
    counts = status_counts(card)
    return "scorecard: " + ", ".join(f"{counts[s]} {s}" for s in STATUSES)


def stage_counts(card) -> list[dict]:
    """Per stage, in the order the stages first appear: the count of each status."""
    rows = _records(card)
    return [
        {"stage": stage}
        | {s: sum(r["stage"] == stage and r["status"] == s for r in rows) for s in STATUSES}
        for stage in dict.fromkeys(r["stage"] for r in rows)
    ]


def summary_by_stage(card: pd.DataFrame) -> pd.DataFrame:
    """:func:`stage_counts` as a frame."""
    import pandas as pd

    return pd.DataFrame(stage_counts(card), columns=["stage", *STATUSES])


def write_outputs(card, ledger, csv_path, ledger_csv_path, json_path) -> None:
    """The scorecard and the ledger (frames or rows) as CSV, and the counts as JSON."""
    write_records_csv(_records(card), SCORECARD_COLUMNS, csv_path, float_format=SCORED_FORMAT)
    write_records_csv(_records(ledger), ["stage", *LEDGER_KEYS], ledger_csv_path)
    write_json(status_counts(card) | {"total": len(_records(card))}, json_path)
