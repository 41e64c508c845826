"""The scorecard's verdicts: printed-digit rounding, tolerances, ledger references."""

import math

import pandas as pd
import pytest

from pipeline import scoring


@pytest.mark.parametrize(
    ("reproduced", "printed", "expected"),
    [
        (6.4524, "6.452", True),
        (6.4526, "6.452", False),
        (11752.6, "11753", True),
        (11752.4, "11753", False),
        (11753.2, "11,753", True),
        (-4.504, "-4.50", True),
        (-4.506, "-4.50", False),
        (2.44e-14, "2.4e-14", True),
        (2.46e-14, "2.4e-14", False),
        (float("nan"), "1.0", False),
    ],
)
def test_rounds_to_printed(reproduced, printed, expected):
    assert scoring.rounds_to_printed(reproduced, printed) is expected


def _published(rows):
    frame = pd.DataFrame(rows, columns=scoring.PUBLISHED_COLUMNS).fillna("")
    return frame.astype(str)


def test_score_statuses():
    published = _published(
        [
            ["a", "000", "Table", "x", "m", "1.00", "", ""],
            ["b", "000", "Table", "x", "m", "2.00", "0.05", "read off a figure"],
            ["c", "000", "Table", "x", "m", "3.00", "", ""],
            ["d", "000", "Table", "x", "m", "4.00", "", ""],
            ["e", "000", "Table", "x", "m", "5.00", "", ""],
            ["f", "000", "Table", "x", "m", "6.00", "", ""],
        ]
    )
    reproduced = pd.DataFrame(
        [
            ["a", 1.004, "", "", ""],
            ["b", 2.2, "", "", ""],
            ["c", 3.5, "typo", "within:0.2", ""],
            ["d", 4.5, "nonexistent", "", ""],
            ["e", 5.5, "", "", ""],
        ],
        columns=scoring.REPRODUCED_COLUMNS,
    )
    card = scoring.score(published, reproduced, ["typo"], "demo").set_index("id")
    assert card.loc["a", "status"] == "match"
    # 10 % is outside the 5 % tolerance
    assert card.loc["b", "status"] == "mismatch"
    assert card.loc["c", "status"] == "explained"
    assert card.loc["d", "status"] == "mismatch"
    assert "does not exist" in card.loc["d", "note"]
    assert card.loc["e", "status"] == "mismatch"
    assert card.loc["f", "status"] == "mismatch"
    assert card.loc["f", "note"] == "not computed"
    assert math.isclose(card.loc["c", "rel_error"], 0.5 / 3.0)
    assert scoring.summary_line(card.reset_index()) == "scorecard: 1 match, 1 explained, 4 mismatch"


def test_tolerance_gives_match():
    published = _published([["b", "000", "T", "x", "m", "2.00", "0.05", "figure"]])
    reproduced = pd.DataFrame([["b", 2.04, "", "", ""]], columns=scoring.REPRODUCED_COLUMNS)
    assert scoring.score(published, reproduced, [], "demo")["status"].tolist() == ["match"]


def test_reproduced_without_published_row_is_an_error():
    published = _published([["a", "000", "T", "x", "m", "1", "", ""]])
    reproduced = pd.DataFrame([["zz", 1.0, "", "", ""]], columns=scoring.REPRODUCED_COLUMNS)
    with pytest.raises(ValueError, match="zz"):
        scoring.score(published, reproduced, [], "demo")


def test_ledger_entries_need_every_field(tmp_path):
    with pytest.raises(ValueError, match="lacks"):
        scoring.write_ledger([{"id": "x", "topic": "t"}], tmp_path / "l.json")


def test_reproduced_ids_unique(tmp_path):
    rows = [{"id": "a", "reproduced": 1.0}, {"id": "a", "reproduced": 2.0}]
    with pytest.raises(ValueError, match="twice"):
        scoring.write_reproduced(rows, tmp_path / "r.csv")


def test_tolerance_without_reason_is_rejected(tmp_path):
    path = tmp_path / "p.csv"
    path.write_text(",".join(scoring.PUBLISHED_COLUMNS) + "\na,000,T,x,m,1.0,0.1,\n")
    with pytest.raises(ValueError, match="without a reason"):
        scoring.read_published(path)


def test_rounds_to_printed_takes_numpy_scalars():
    import numpy as np

    assert scoring.rounds_to_printed(np.float64(6.4524), "6.452")


def test_bounds_are_scored_by_their_side():
    published = _published(
        [
            ["above", "003", "T", "x", "dB", ">30", "", ""],
            ["below", "003", "T", "x", "dB", "<0.5", "", ""],
            ["short", "003", "T", "x", "dB", ">30", "", ""],
            ["edge", "003", "T", "x", "dB", ">30", "", ""],
            ["noted", "003", "T", "x", "dB", "> 30", "", ""],
            ["nan", "003", "T", "x", "dB", ">30", "", ""],
            ["lt-edge", "003", "T", "x", "dB", "<0.5", "", ""],
        ]
    )
    reproduced = pd.DataFrame(
        [
            ["above", 36.0, "", "", ""],
            ["below", 0.49, "", "", ""],
            ["short", 29.9, "", "", ""],
            ["edge", 30.0, "", "", ""],  # 'more than 30': 30 itself does not meet it
            ["noted", 12.0, "weak", "ratio_between:2:3", ""],
            ["nan", math.nan, "", "", ""],
            ["lt-edge", 0.5, "", ""],  # 'less than 0.5': 0.5 itself does not meet it
        ],
        columns=scoring.REPRODUCED_COLUMNS,
    )
    card = scoring.score(published, reproduced, ["weak"], "demo").set_index("id")
    assert card["status"].to_dict() == {
        "above": "match",
        "below": "match",
        "short": "mismatch",
        "edge": "mismatch",
        "noted": "explained",
        "nan": "mismatch",
        "lt-edge": "mismatch",
    }
    assert "meets the printed bound >30" in card.loc["above", "note"]
    assert math.isclose(card.loc["above", "rel_error"], 6.0 / 30.0)


def test_a_bound_is_read_as_its_limit_and_takes_no_tolerance(tmp_path):
    assert scoring.printed_decimal(">30") == scoring.printed_decimal("30")
    assert scoring.printed_bound(" <2.5") == "<" and scoring.printed_bound("30") is None
    assert not scoring.satisfies_bound(math.inf, ">30")
    path = tmp_path / "p.csv"
    path.write_text(",".join(scoring.PUBLISHED_COLUMNS) + "\na,000,T,x,m,>1.0,0.1,why\n")
    with pytest.raises(ValueError, match="takes no tolerance"):
        scoring.read_published(path)
    with pytest.raises(ValueError, match="not a number"):
        scoring.printed_decimal(">")
