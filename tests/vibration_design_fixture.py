"""The fixture of tests/test_vibration_design.py, ``tests/expected/vibration_design.json``.

It holds the two interfaces that a build of the shipped configuration hands the vibration stage
(``results/sizing/stick_design.json`` and ``results/members/members.json``, as written) and what
that stage reported of the structure as designed (the headline's designed fields and the rows of
``designed_modes.csv``, ``designed_member_modes.csv`` and ``spin_members.csv``). Building the two
interfaces in the fast test would take the spin, sizing, loads and members stages (about half a
minute); the fixture is some 8 kB. The slow test ``test_fixture_interfaces_are_the_chains``
runs those stages in-process and checks the fixture's interfaces against theirs, so that a
change upstream the fixture misses fails there.

After ``make report``, rewrite it with ``.venv/bin/python -m tests.vibration_design_fixture``.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FIXTURE = ROOT / "tests" / "expected" / "vibration_design.json"
HEADLINE_FIELDS = (
    "designed_first_structural_hz_at_rest",
    "designed_first_structural_hz_spinning",
    "spin_rate_rad_s",
    "stick_f1_hz",
    "cross_f1_hz",
    "diagonal_f1_hz",
)
TABLES = {
    "designed_modes": "designed_modes.csv",
    "designed_member_modes": "designed_member_modes.csv",
    "spin_members": "spin_members.csv",
}


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as handle:
        return list(csv.DictReader(handle))


def fixture_from_build(results: Path) -> dict:
    """The fixture's content from a build's ``results`` directory."""
    headline = json.loads((results / "vibration" / "headline.json").read_text())
    return {
        "stick_design": json.loads((results / "sizing" / "stick_design.json").read_text()),
        "members": json.loads((results / "members" / "members.json").read_text()),
        "reported": {
            "headline": {k: headline[k] for k in HEADLINE_FIELDS},
            **{name: _rows(results / "vibration" / file) for name, file in TABLES.items()},
        },
    }


def load() -> dict:
    return json.loads(FIXTURE.read_text())


if __name__ == "__main__":
    FIXTURE.write_text(json.dumps(fixture_from_build(ROOT / "results"), indent=1) + "\n")
