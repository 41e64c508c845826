"""Scorecard of published against reproduced values, and the errata/assumptions ledger."""

from __future__ import annotations

import csv
import math
import os
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from decimal import (
    ROUND_CEILING,
    ROUND_DOWN,
    ROUND_FLOOR,
    ROUND_HALF_UP,
    Decimal,
    InvalidOperation,
)
from fractions import Fraction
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
REPRODUCED_COLUMNS = ["id", "reproduced", "ledger", "prediction", "note"]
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
    "prediction",
    "note",
]
STATUSES = ("match", "explained", "mismatch")


def write_reproduced(rows: Iterable[Mapping], path: str | os.PathLike) -> None:
    """Write a stage's reproduced values (dicts with id, reproduced, optional ledger, prediction
    and note). A prediction is checked here (:func:`parse_prediction`): a malformed one fails the
    stage that states it, not the scorecard."""
    records = []
    seen = set()
    for row in rows:
        rid = str(row["id"])
        if rid in seen:
            raise ValueError(f"reproduced id {rid!r} written twice")
        seen.add(rid)
        value = row["reproduced"]
        value = float("nan") if value is None else float(value)
        prediction = row.get("prediction", "") or ""
        if prediction:
            parse_prediction(prediction)
        records.append(
            {
                "id": rid,
                "reproduced": value,
                "ledger": row.get("ledger", "") or "",
                "prediction": prediction,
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
            "prediction": row["prediction"],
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


# --- predictions: what an explanation says the reproduced value meets
#
# A row that names a ledger entry states, in its ``prediction`` column, what that entry's
# explanation predicts of the reproduced value, as ``kind`` or ``kind:arg[:arg]``; the row is
# explained only when the prediction holds. The kinds (arguments are decimal numbers; a factor
# may also be a fraction p/q):
PREDICTION_KINDS = {
    "negated": 0,  # -reproduced rounds to the printed digits (a dropped minus sign)
    "scaled": 1,  # factor x reproduced rounds to the printed digits (a slip by that factor)
    "transposed": 0,  # reproduced at the printed precision, two adjacent digits swapped, is printed
    "one_digit": 0,  # reproduced at the printed precision differs from printed in one digit
    "truncated": 0,  # reproduced cut (not rounded) to the printed digits is printed
    "digits": 1,  # |printed - reproduced| <= units x one unit of the printed last digit
    "within": 1,  # |printed - reproduced| / |printed| <= rel
    "within_abs": 1,  # |printed - reproduced| <= amount, in the row's unit
    "equals": (2, 3),  # equals:<value>:<rel>[:<how>]: value (the source's procedure,
    # recomputed) meets the printed digits (rounds to them, or as the argumentless kind <how>
    # says: negated, transposed, one_digit, truncated), and |reproduced - value| <= rel |value|
    "ratio_between": 2,  # lo <= printed / reproduced <= hi
    "undetermined": 2,  # undetermined:<lo>:<hi>: the inputs leave the value open (nothing is
    # reproduced), and the candidates they admit, lo to hi, differ at the printed precision
}


class PredictionError(ValueError):
    """A prediction of unknown kind, or with missing or unreadable arguments."""


def _argument(text: str, spec: str, fraction: bool = False) -> float:
    try:
        number = float(Fraction(text)) if fraction else float(Decimal(text))
    except (ValueError, ZeroDivisionError, InvalidOperation) as exc:
        raise PredictionError(f"prediction {spec!r}: argument {text!r} is not a number") from exc
    if not math.isfinite(number):
        raise PredictionError(f"prediction {spec!r}: argument {text!r} is not finite")
    return number


VALUE_CHECKS = ("negated", "transposed", "one_digit", "truncated")  # how=<kind> of equals


def parse_prediction(spec: str) -> tuple[str, tuple]:
    """``spec`` as (kind, arguments); :class:`PredictionError` when it is not well formed."""
    kind, *args = str(spec).strip().split(":")
    if kind not in PREDICTION_KINDS:
        raise PredictionError(
            f"prediction {spec!r}: unknown kind {kind!r} (one of {sorted(PREDICTION_KINDS)})"
        )
    counts = PREDICTION_KINDS[kind]
    counts = counts if isinstance(counts, tuple) else (counts,)
    if len(args) not in counts:
        raise PredictionError(
            f"prediction {spec!r}: {kind} takes {' or '.join(map(str, counts))} argument(s)"
        )
    how = ()
    if kind == "equals" and len(args) == 3:
        if args[2] not in VALUE_CHECKS:
            raise PredictionError(
                f"prediction {spec!r}: how the value meets the printed digits, {args[2]!r}, is "
                f"not one of {sorted(VALUE_CHECKS)}"
            )
        args, how = args[:2], (args[2],)
    values = tuple(_argument(a, spec, fraction=kind == "scaled") for a in args) + how
    if kind in ("digits", "within", "within_abs") and values[0] < 0:
        raise PredictionError(f"prediction {spec!r}: a negative bound")
    if kind == "equals" and values[1] < 0:
        raise PredictionError(f"prediction {spec!r}: a negative bound")
    if kind == "ratio_between" and not values[0] <= values[1]:
        raise PredictionError(f"prediction {spec!r}: the low end exceeds the high end")
    return kind, values


def format_prediction(kind: str, *args: float | str) -> str:
    """A prediction spec from a kind and its arguments (numbers to 10 significant digits, as the
    scored values; a ``scaled`` factor may be given as a string fraction such as "4/9")."""
    spec = ":".join([kind, *(a if isinstance(a, str) else f"{a:.10g}" for a in args)])
    parse_prediction(spec)
    return spec


def _rounded(value: float, digits: int, rounding) -> float:
    """``value`` rounded to ``digits`` significant digits in the direction ``rounding``."""
    if value == 0 or not math.isfinite(value):
        return value
    exponent = math.floor(math.log10(abs(value))) - digits + 1
    quantum = Decimal(1).scaleb(exponent)
    return float(Decimal(repr(float(value))).quantize(quantum, rounding=rounding))


def bound_up(value: float, digits: int = 2) -> float:
    """``value`` rounded up to ``digits`` significant digits: a stated bound that the quantity
    it was measured from meets, written short."""
    return _rounded(value, digits, ROUND_CEILING)


def _scored(value: float) -> float:
    """``value`` as the scorecard reads it back (:data:`pipeline.io.SCORED_FORMAT`)."""
    return float(SCORED_FORMAT % float(value))


def equals_prediction(value: float, reproduced: float, how: str = "") -> str:
    """``equals:<value>:<rel>``: the source's procedure, recomputed, gives ``value``; ``rel`` is
    how far the stage's own value lies from it (rounded up to three digits): a reproduced value
    that moves away from what the explanation accounts for no longer meets it."""
    value, reproduced = _scored(value), _scored(reproduced)
    apart = abs(reproduced - value) / abs(value) if value else abs(reproduced)
    return format_prediction("equals", value, bound_up(apart, 3), *([how] if how else []))


def span_prediction(printed: float, readings) -> str:
    """``ratio_between`` printed over the largest and the smallest of ``readings`` (the values
    every reading the explanation searched gives, the reproduced one among them), widened
    outward to 6 digits: the row meets it while its value stays among the readings' values."""
    ratios = sorted(printed / _scored(v) for v in readings)
    low = _rounded(ratios[0], 6, ROUND_FLOOR)
    high = _rounded(ratios[-1], 6, ROUND_CEILING)
    return format_prediction("ratio_between", low, high)


def _at_printed_precision(reproduced: float, printed: str, rounding) -> Decimal:
    target = printed_decimal(printed)
    quantum = Decimal(1).scaleb(target.as_tuple().exponent)
    return Decimal(repr(float(reproduced))).quantize(quantum, rounding=rounding)


def _digits(number: Decimal) -> tuple[int, tuple[int, ...]]:
    sign, digits, _ = number.as_tuple()
    return sign, tuple(digits)


def check_prediction(spec: str, reproduced: float, printed: str) -> tuple[bool, str]:
    """Whether ``reproduced`` meets prediction ``spec`` against the printed value, and why
    (for a failure: which prediction and by how much). A malformed spec raises."""
    kind, args = parse_prediction(spec)
    got = float(reproduced)
    if kind == "undetermined":
        low, high = (_at_printed_precision(v, printed, ROUND_HALF_UP) for v in args)
        if math.isfinite(got):
            return False, f"{spec}: a value was reproduced ({got:.10g})"
        return low != high, f"{spec}: candidates {low} to {high} at the printed precision"
    if not math.isfinite(got):
        return False, f"{spec}: nothing reproduced"
    target = float(printed_decimal(printed))
    unit = float(Decimal(1).scaleb(printed_decimal(printed).as_tuple().exponent))
    gap = abs(got - target)
    if kind in ("negated", "scaled"):
        factor = -1.0 if kind == "negated" else args[0]
        ok = rounds_to_printed(factor * got, printed)
        return ok, f"{spec}: {factor * got:.10g} against printed {printed}"
    if kind in ("transposed", "one_digit"):
        sign_got, got_digits = _digits(_at_printed_precision(got, printed, ROUND_HALF_UP))
        sign_pub, pub_digits = _digits(printed_decimal(printed))
        ok = sign_got == sign_pub and len(got_digits) == len(pub_digits)
        pairs = zip(got_digits, pub_digits, strict=False) if ok else ()
        differ = [i for i, (a, b) in enumerate(pairs) if a != b]
        if kind == "one_digit":
            ok = ok and len(differ) == 1
        else:
            ok = (
                ok
                and len(differ) == 2
                and differ[1] == differ[0] + 1
                and got_digits[differ[0]] == pub_digits[differ[1]]
                and got_digits[differ[1]] == pub_digits[differ[0]]
            )
        shown = "".join(map(str, got_digits))
        return ok, f"{spec}: digits {shown} against printed {''.join(map(str, pub_digits))}"
    if kind == "truncated":
        cut = _at_printed_precision(got, printed, ROUND_DOWN)
        return cut == printed_decimal(printed), f"{spec}: cut to {cut} against printed {printed}"
    if kind == "digits":
        units = gap / unit
        return units <= args[0], f"{spec}: {units:.3g} units of the last printed digit"
    if kind == "within":
        rel = gap / abs(target) if target else gap
        return rel <= args[0], f"{spec}: {rel:.3g} relative"
    if kind == "within_abs":
        return gap <= args[0], f"{spec}: {gap:.3g} apart"
    if kind == "equals":
        value, rel, *how = args
        if how:
            meets, _ = check_prediction(how[0], value, printed)
        else:
            meets = rounds_to_printed(value, printed)
        if not meets:
            shown = f"{value:.10g} {how[0] if how else 'rounded'}"
            return False, f"{spec}: {shown} is not the printed {printed}"
        apart = abs(got - value) / abs(value) if value else abs(got)
        return apart <= rel, f"{spec}: reproduced {apart:.3g} relative from {value:.10g}"
    # ratio_between
    ratio = target / got if got else math.inf
    low, high = args
    return low <= ratio <= high, f"{spec}: printed / reproduced = {ratio:.4g}"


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
            verdict = _verdict(float("nan"), float("nan"), "mismatch", "", "not computed")
            rows.append(row | verdict | {"prediction": ""})
            continue
        rep = by_id[pub["id"]]
        got = float(rep["reproduced"])
        rel = relative_error(got, float(value))
        tolerance = float(pub["tolerance"]) if pub["tolerance"] else None
        ledger, note = _text(rep["ledger"]), _text(rep["note"])
        prediction = _text(rep.get("prediction", "")).strip()
        matched = _match(got, printed, rel, tolerance, pub["tolerance_reason"])
        if matched:
            status, why = "match", matched
        elif ledger and ledger not in known_ledger:
            status, why = "mismatch", f"ledger entry {ledger} does not exist"
        elif ledger and not prediction:
            status, why = "mismatch", f"ledger {ledger}: explanation states no prediction"
        elif ledger:
            holds, how = check_prediction(prediction, got, printed)  # the spec is its column
            if holds:
                status, why = "explained", f"see ledger {ledger}"
            else:
                status, why = "mismatch", f"ledger {ledger}: prediction fails, {how}"
        else:
            status, why = "mismatch", "no explanation"
        verdict = _verdict(got, rel, status, ledger, "; ".join(filter(None, [note, why])))
        rows.append(row | verdict | {"prediction": prediction})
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
