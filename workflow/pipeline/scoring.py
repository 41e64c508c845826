"""Scorecard of published against reproduced values, and the errata/assumptions ledger."""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Mapping, Sequence
from decimal import ROUND_HALF_UP, Decimal, InvalidOperation

import pandas as pd

from pipeline.io import read_json, write_csv, write_json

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
    frame = pd.DataFrame.from_records(records, columns=REPRODUCED_COLUMNS)
    write_csv(frame.sort_values("id", kind="stable"), path)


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


def read_published(path: str | os.PathLike) -> pd.DataFrame:
    """Read a published-values file, keeping ``published`` as the printed string."""
    frame = pd.read_csv(path, dtype=str, keep_default_na=False)
    missing = [c for c in PUBLISHED_COLUMNS if c not in frame.columns]
    if missing:
        raise ValueError(f"{path}: missing columns {missing}")
    if frame["id"].duplicated().any():
        dupes = sorted(set(frame.loc[frame["id"].duplicated(), "id"]))
        raise ValueError(f"{path}: duplicated ids {dupes}")
    for _, row in frame.iterrows():
        printed_decimal(row["published"])  # fail early on an unreadable printed value
        if row["tolerance"] and not row["tolerance_reason"].strip():
            raise ValueError(f"{path}: row {row['id']} has a tolerance without a reason")
        if row["tolerance"] and printed_bound(row["published"]) is not None:
            raise ValueError(f"{path}: row {row['id']} is a bound; a bound takes no tolerance")
    return frame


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


def score(
    published: pd.DataFrame, reproduced: pd.DataFrame, ledger_ids: Sequence[str], stage: str
) -> pd.DataFrame:
    """Score one stage's published values against what it reproduced."""
    known_ledger = set(ledger_ids)
    extra = sorted(set(reproduced["id"]) - set(published["id"]))
    if extra:
        raise ValueError(f"stage {stage}: reproduced ids with no published row: {extra}")
    by_id = reproduced.set_index("id")
    rows = []
    for _, pub in published.iterrows():
        printed = pub["published"]
        value = printed_decimal(printed)
        row = {c: pub[c] for c in ("id", "seed", "location", "quantity", "unit", "published")}
        row["stage"] = stage
        if pub["id"] not in by_id.index:
            rows.append(row | _verdict(float("nan"), float("nan"), "mismatch", "", "not computed"))
            continue
        rep = by_id.loc[pub["id"]]
        got = float(rep["reproduced"])
        rel = relative_error(got, float(value))
        tolerance = float(pub["tolerance"]) if pub["tolerance"] else None
        ledger = "" if pd.isna(rep["ledger"]) else str(rep["ledger"])
        note = "" if pd.isna(rep["note"]) else str(rep["note"])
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


def collect(stages: Sequence[str], published_paths, reproduced_paths, ledger_paths):
    """Score every stage; return (scorecard frame, ledger frame).

    A stage's ledger is one file or a list of files (its own and those of its extra rules);
    their entries are listed together, by id.
    """
    ledgers = []
    for stage, paths in zip(stages, ledger_paths, strict=True):
        parts = [paths] if isinstance(paths, (str, os.PathLike)) else paths
        entries = [entry for path in parts for entry in read_json(path)]
        for entry in sorted(entries, key=lambda e: e["id"]):
            ledgers.append({"stage": stage, **entry})
    ledger = pd.DataFrame.from_records(ledgers, columns=["stage", *LEDGER_KEYS])
    if ledger["id"].duplicated().any():
        raise ValueError(
            f"ledger ids used twice: {sorted(ledger.loc[ledger['id'].duplicated(), 'id'])}"
        )
    cards = []
    for stage, pub_path, rep_path in zip(stages, published_paths, reproduced_paths, strict=True):
        published = read_published(pub_path)
        reproduced = pd.read_csv(rep_path, dtype={"id": str, "ledger": str, "note": str})
        stage_ledger = ledger.loc[ledger["stage"] == stage, "id"].tolist()
        cards.append(score(published, reproduced, stage_ledger, stage))
    card = pd.concat(cards, ignore_index=True) if cards else pd.DataFrame(columns=SCORECARD_COLUMNS)
    return card, ledger


def summary_line(card: pd.DataFrame) -> str:
    counts = card["status"].value_counts()
    parts = [f"{int(counts.get(s, 0))} {s}" for s in STATUSES]
    return "scorecard: " + ", ".join(parts)


def summary_by_stage(card: pd.DataFrame) -> pd.DataFrame:
    table = card.groupby(["stage", "status"]).size().unstack(fill_value=0).reindex(columns=STATUSES)
    table = table.fillna(0).astype(int).reset_index()
    order = list(dict.fromkeys(card["stage"]))
    table["stage"] = pd.Categorical(table["stage"], categories=order, ordered=True)
    return table.sort_values("stage").reset_index(drop=True).astype({"stage": str})


def write_outputs(card, ledger, csv_path, ledger_csv_path, json_path) -> None:
    write_csv(card, csv_path)
    write_csv(ledger, ledger_csv_path)
    counts = card["status"].value_counts()
    write_json({s: int(counts.get(s, 0)) for s in STATUSES} | {"total": len(card)}, json_path)
