"""The reproduction's scorecard against its committed expectation: a gate for CI.

``tests/expected/scorecard_status.csv`` holds, for every published value, the status the
shipped configuration gives it. A build whose scorecard has a mismatch, a row whose status
differs from the expectation, or a row missing or added fails the gate, and the message names
the rows. The expectation changes only on purpose (``make scorecard-expect``), so that every
change of a verdict shows in the commit's diff.

    python workflow/pipeline/scorecard_gate.py check SCORECARD EXPECTED     (make check-scorecard)
    python workflow/pipeline/scorecard_gate.py write SCORECARD EXPECTED     (make scorecard-expect)
"""

from __future__ import annotations

import csv
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path

EXPECTED_COLUMNS = ("id", "stage", "status")
SHOWN = 20  # rows named per kind of problem; the count says how many more


def read_rows(path: str | Path) -> list[dict[str, str]]:
    with open(path, encoding="utf-8", newline="") as handle:
        return list(csv.DictReader(handle))


def expectation(card: Sequence[Mapping]) -> list[dict[str, str]]:
    """The rows of the expectation file for a scorecard: id, stage, status, sorted by id."""
    rows = [{c: str(row[c]) for c in EXPECTED_COLUMNS} for row in card]
    return sorted(rows, key=lambda row: row["id"])


def _named(ids: Sequence[str]) -> str:
    shown = ", ".join(ids[:SHOWN])
    return shown + (f" and {len(ids) - SHOWN} more" if len(ids) > SHOWN else "")


def problems(card: Sequence[Mapping], expected: Sequence[Mapping]) -> list[str]:
    """What keeps ``card`` from passing the gate, one line per kind of problem (empty: passes)."""
    found = {row["id"]: row for row in card}
    wanted = {row["id"]: row for row in expected}
    out = []
    mismatches = sorted(i for i, row in found.items() if row["status"] == "mismatch")
    if mismatches:
        out.append(f"{len(mismatches)} mismatch rows: {_named(mismatches)}")
    changed = sorted(
        i for i in found.keys() & wanted.keys() if found[i]["status"] != wanted[i]["status"]
    )
    if changed:
        moves = [f"{i} ({wanted[i]['status']} -> {found[i]['status']})" for i in changed]
        out.append(f"{len(changed)} rows changed status: {_named(moves)}")
    missing = sorted(wanted.keys() - found.keys())
    if missing:
        out.append(f"{len(missing)} expected rows not in the scorecard: {_named(missing)}")
    added = sorted(found.keys() - wanted.keys())
    if added:
        out.append(f"{len(added)} scorecard rows not in the expectation: {_named(added)}")
    return out


def write_expectation(card: Sequence[Mapping], path: str | Path) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", encoding="utf-8", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=EXPECTED_COLUMNS, lineterminator="\n")
        writer.writeheader()
        writer.writerows(expectation(card))


def main(argv: Sequence[str]) -> int:
    if len(argv) != 3 or argv[0] not in ("check", "write"):
        print(__doc__, file=sys.stderr)
        return 2
    command, card_path, expected_path = argv
    card = read_rows(card_path)
    if command == "write":
        write_expectation(card, expected_path)
        print(f"wrote the expectation of {len(card)} rows to {expected_path}")
        return 0
    found = problems(card, read_rows(expected_path))
    if found:
        print(f"scorecard gate: {card_path} disagrees with {expected_path}:", file=sys.stderr)
        for line in found:
            print(f"  {line}", file=sys.stderr)
        print(
            "  (a verdict changed on purpose? run `make scorecard-expect` and commit the file)",
            file=sys.stderr,
        )
        return 1
    print(f"scorecard gate: {len(card)} rows as expected in {expected_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
