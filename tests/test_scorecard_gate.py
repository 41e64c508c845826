"""The CI gate on the reproduction's scorecard: its committed expectation, and what fails it."""

import csv
import subprocess
import sys
from pathlib import Path

from pipeline import scorecard_gate as gate
from pipeline.scoring import read_published_rows

ROOT = Path(__file__).resolve().parents[1]
EXPECTED = ROOT / "tests" / "expected" / "scorecard_status.csv"
PUBLISHED = ROOT / "workflow" / "resources" / "published"


def card():
    return [
        {"id": "a", "stage": "sizing", "status": "match", "reproduced": "1.0"},
        {"id": "b", "stage": "sizing", "status": "explained", "reproduced": "2.0"},
        {"id": "c", "stage": "vibration", "status": "match", "reproduced": "3.0"},
    ]


def test_a_scorecard_as_expected_passes():
    assert gate.problems(card(), gate.expectation(card())) == []


def test_a_changed_verdict_fails_and_is_named():
    expected = gate.expectation(card())
    changed = card()
    changed[0]["status"] = "explained"  # a match that an edit turned into an explanation
    assert gate.problems(changed, expected) == ["1 rows changed status: a (match -> explained)"]


def test_a_mismatch_fails_even_when_expected():
    broken = card()
    broken[2]["status"] = "mismatch"
    found = gate.problems(broken, gate.expectation(broken))
    assert found == ["1 mismatch rows: c"]


def test_missing_and_added_rows_fail():
    expected = gate.expectation(card())
    fewer = [*card()[:2], {"id": "d", "stage": "foil", "status": "match"}]
    assert gate.problems(fewer, expected) == [
        "1 expected rows not in the scorecard: c",
        "1 scorecard rows not in the expectation: d",
    ]


def test_many_rows_are_named_up_to_a_bound():
    rows = [{"id": f"r{i:03d}", "stage": "s", "status": "mismatch"} for i in range(25)]
    (line,) = gate.problems(rows, gate.expectation(rows))
    assert line.startswith("25 mismatch rows: r000, r001") and line.endswith("and 5 more")


def test_the_command_line_exit_codes(tmp_path):
    built = tmp_path / "scorecard.csv"
    with built.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=["id", "stage", "status", "reproduced"])
        writer.writeheader()
        writer.writerows(card())
    expected = tmp_path / "expected.csv"
    script = ROOT / "workflow" / "pipeline" / "scorecard_gate.py"
    run = [sys.executable, str(script)]
    assert subprocess.run([*run, "write", str(built), str(expected)]).returncode == 0
    assert subprocess.run([*run, "check", str(built), str(expected)]).returncode == 0
    rows = gate.read_rows(expected)
    rows[1]["status"] = "match"
    gate.write_expectation(rows, expected)
    failed = subprocess.run(
        [*run, "check", str(built), str(expected)], capture_output=True, text=True
    )
    assert failed.returncode == 1
    assert "b (match -> explained)" in failed.stderr


def test_the_committed_expectation_covers_every_published_value_without_a_mismatch():
    rows = gate.read_rows(EXPECTED)
    assert [r["id"] for r in rows] == sorted(r["id"] for r in rows)
    expected = {r["id"]: r for r in rows}
    published = {
        row["id"]: path.stem
        for path in PUBLISHED.glob("*.csv")
        for row in read_published_rows(path)
    }
    assert expected.keys() == published.keys()
    assert all(expected[i]["stage"] == stage for i, stage in published.items())
    assert {r["status"] for r in rows} <= {"match", "explained"}
