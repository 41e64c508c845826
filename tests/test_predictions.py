"""The predictions an explained scorecard row must meet (pipeline.scoring).

Each kind accepts a value that meets it and rejects one that does not; malformed specs are
errors; and, over the built scorecard, every explained row turns into a mismatch when its
reproduced value is moved away from what its explanation predicts (negative controls), while the
row as built stays explained.
"""

from __future__ import annotations

import csv
import math
import os
from pathlib import Path

import pytest

from pipeline import scoring

ROOT = Path(__file__).resolve().parents[1]


def published(printed: str, rid: str = "a") -> dict:
    return {
        "id": rid,
        "seed": "s",
        "location": "here",
        "quantity": "q",
        "unit": "1",
        "published": printed,
        "tolerance": "",
        "tolerance_reason": "",
    }


def verdict(printed: str, reproduced: float, prediction: str, ledger: str = "L1") -> dict:
    rows = scoring.score_rows(
        [published(printed)],
        [
            {
                "id": "a",
                "reproduced": reproduced,
                "ledger": ledger,
                "prediction": prediction,
                "note": "",
            }
        ],
        ["L1"],
        "stage",
    )
    return rows[0]


# --- each kind: a value that meets it and one that does not (printed, met, not met) ---------
CASES = [
    ("negated", "-1.3509", 1.35094, 1.3519),
    ("scaled:3", "-0.58333333", -7 / 36, -5 / 36),
    ("scaled:4/9", "-0.08281733", -math.sqrt(5) / 12, -math.sqrt(5) / 11),
    ("transposed", "4.169", 4.1962, 4.1972),
    ("one_digit", "1.288e-6", 1.2282e-6, 1.2172e-6),
    ("truncated", "1.02", 1.02899, 1.031),
    ("digits:3", "0.565", 0.5626, 0.5611),
    ("within:0.015", "1.020", 1.00988, 0.99),
    ("within_abs:0.015", "-1.534", -1.5301, -1.5181),
    ("equals:7:0.15", "7", 6.0, 5.9),
    ("equals:4.196:0.0002:transposed", "4.169", 4.1966, 4.1975),
    ("ratio_between:1.4:1.6", "1000", 675.5, 600.0),
]


@pytest.mark.parametrize(("spec", "printed", "meets", "misses"), CASES)
def test_each_kind_accepts_a_value_that_meets_it_and_rejects_one_that_does_not(
    spec, printed, meets, misses
):
    assert not scoring.rounds_to_printed(meets, printed)  # else the row would simply match
    assert scoring.check_prediction(spec, meets, printed)[0], spec
    assert not scoring.check_prediction(spec, misses, printed)[0], spec
    assert verdict(printed, meets, spec)["status"] == "explained"
    row = verdict(printed, misses, spec)
    assert row["status"] == "mismatch"
    assert f"prediction fails, {spec}" in row["note"]
    assert row["prediction"] == spec


def test_the_failure_says_by_how_much():
    row = verdict("1.020", 0.9, "within:0.015")
    assert row["status"] == "mismatch" and "0.118 relative" in row["note"]
    row = verdict("0.565", 0.5, "digits:3")
    assert "65 units of the last printed digit" in row["note"]


def test_undetermined_needs_no_value_and_candidates_that_differ_in_print():
    assert scoring.check_prediction("undetermined:30:31.2", math.nan, "31")[0]
    assert not scoring.check_prediction("undetermined:30:31.2", 31.2, "31")[0]  # a value
    assert not scoring.check_prediction("undetermined:30.6:31.2", math.nan, "31")[0]  # agree


def test_equals_needs_the_source_procedure_to_give_the_printed_digits():
    ok, why = scoring.check_prediction("equals:6.4:0.15", 6.0, "7")
    assert not ok and "is not the printed 7" in why


def test_a_ledger_entry_without_a_prediction_is_a_mismatch():
    row = verdict("7", 6.0, "")
    assert row["status"] == "mismatch"
    assert "explanation states no prediction" in row["note"]


def test_a_missing_ledger_entry_is_a_mismatch_whatever_the_prediction():
    row = verdict("7", 6.0, "equals:7:0.15", ledger="L2")
    assert row["status"] == "mismatch" and "does not exist" in row["note"]


@pytest.mark.parametrize(
    "spec",
    [
        "rounded",  # unknown kind
        "scaled",  # missing argument
        "scaled:x",  # not a number
        "scaled:1/0",
        "within:-0.1",
        "within:0.1:0.2",
        "negated:1",
        "ratio_between:2:1",
        "ratio_between:1",
        "equals:7",
        "equals:7:0.1:rounded",
        "digits:nan",
    ],
)
def test_unknown_kinds_and_malformed_specs_are_errors(spec):
    with pytest.raises(scoring.PredictionError):
        scoring.parse_prediction(spec)
    with pytest.raises(scoring.PredictionError):
        verdict("7", 6.0, spec)
    with pytest.raises(scoring.PredictionError):
        scoring.write_reproduced(
            [{"id": "a", "reproduced": 1.0, "ledger": "L1", "prediction": spec}], "/dev/null"
        )


def test_the_helpers_write_specs_their_own_values_meet():
    spec = scoring.span_prediction(1000.0, [664.0, 687.0, 675.5])
    assert scoring.check_prediction(spec, 664.0, "1000")[0]
    assert scoring.check_prediction(spec, 687.0, "1000")[0]
    assert not scoring.check_prediction(spec, 700.0, "1000")[0]
    spec = scoring.equals_prediction(7.0, 6.0)
    assert spec == "equals:7:0.143"
    assert scoring.check_prediction(spec, 6.0, "7")[0]
    assert not scoring.check_prediction(spec, 6.0 * 0.99, "7")[0]


def test_the_recorder_refuses_a_prediction_without_a_ledger_entry_and_a_malformed_one():
    from pipeline.record import Recorder, RecordError

    recorder = Recorder([{"id": "a"}, {"id": "b"}])
    with pytest.raises(RecordError, match="without a ledger entry"):
        recorder.value("a", 1.0, prediction="negated")
    with pytest.raises(scoring.PredictionError):
        recorder.value("b", 1.0, ledger="L1", prediction="sideways")


# --- negative controls over the built scorecard ---------------------------------------------
def built_explained_rows() -> list[dict]:
    """The explained rows of the last build in this tree, with their published rows."""
    card = ROOT / "results" / "scorecard.csv"
    if not card.exists():
        # CI runs these after its build (make check-explanations), where a missing build fails
        if os.environ.get("LSS_REQUIRE_BUILD"):
            pytest.fail("LSS_REQUIRE_BUILD is set but results/scorecard.csv is missing")
        pytest.skip("no build in this tree (make report writes results/scorecard.csv)")
    with open(card, encoding="utf-8", newline="") as handle:
        rows = [row for row in csv.DictReader(handle) if row["status"] == "explained"]
    published_rows = {}
    for path in (ROOT / "workflow" / "resources" / "published").glob("*.csv"):
        published_rows |= {row["id"]: row for row in scoring.read_published_rows(path)}
    return [row | {"published_row": published_rows[row["id"]]} for row in rows]


def rescore(row: dict, reproduced: float) -> dict:
    return scoring.score_rows(
        [row["published_row"]],
        [
            {
                "id": row["id"],
                "reproduced": reproduced,
                "ledger": row["ledger"],
                "prediction": row["prediction"],
                "note": "",
            }
        ],
        [row["ledger"]],
        row["stage"],
    )[0]


def perturbed_statuses(row: dict) -> dict[float, str]:
    value = float(row["reproduced"]) if row["reproduced"] else math.nan
    if not math.isfinite(value):  # an undetermined row: any value at all breaks it
        return {factor: rescore(row, float(factor))["status"] for factor in (1.0, 0.5, 2.0)}
    factors = (1.01, 0.99, 1.1, 0.9, 0.5, 2.0, 0.1, 10.0)
    return {f: rescore(row, value * f)["status"] for f in factors}


def test_every_explained_row_of_the_build_states_a_prediction_and_meets_it():
    rows = built_explained_rows()
    assert rows
    for row in rows:
        assert row["prediction"], row["id"]
        assert rescore(row, float(row["reproduced"] or "nan"))["status"] == "explained", row["id"]


def test_negative_controls_an_explained_row_moved_away_becomes_a_mismatch():
    """Every explained row becomes a mismatch (never explained) when its value is scaled by a
    gross factor: x0.5 or x2 for every kind; for the kinds that pin the printed digits also
    x1.01 or x0.99 (x1.1 or x0.9 for a value printed to two digits, where 1 % is below a
    unit of the last digit); for a ratio range wider than a factor 4, a factor 10."""
    rows = built_explained_rows()
    kinds_seen = set()
    digit_kinds = {"negated", "scaled", "transposed", "one_digit", "truncated", "digits"}
    for row in rows:
        kind = scoring.parse_prediction(row["prediction"])[0]
        kinds_seen.add(kind)
        statuses = perturbed_statuses(row)
        assert "mismatch" in statuses.values(), (row["id"], statuses)
        if kind == "undetermined":
            assert set(statuses.values()) == {"mismatch"}, (row["id"], statuses)
            continue
        gross = [statuses[0.5], statuses[2.0]]
        if kind == "ratio_between":
            _, (low, high) = scoring.parse_prediction(row["prediction"])
            if high / low > 4:
                gross = [statuses[0.1], statuses[10.0]]
        assert "mismatch" in gross, (row["id"], row["prediction"], statuses)
        if kind in digit_kinds:
            fine = [statuses[f] for f in (1.01, 0.99, 1.1, 0.9)]
            assert "mismatch" in fine, (row["id"], row["prediction"], statuses)
    # the controls cover every kind the build uses
    assert kinds_seen <= set(scoring.PREDICTION_KINDS)
    assert len(kinds_seen) >= 8, kinds_seen
