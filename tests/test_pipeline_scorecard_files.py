"""The scorecard's files: what each writer puts on disk, how stages are collected and counted.

Complements test_pipeline_scoring.py (the verdicts) with the exact file contract, found
untested by mutation testing of pipeline.scoring.
"""

from __future__ import annotations

import json
import math

import pandas as pd
import pytest

from pipeline import scoring
from tests.workflow_util import ROOT

HEADER = ",".join(scoring.PUBLISHED_COLUMNS)


def test_write_reproduced_sorts_fills_and_keeps_nan(tmp_path):
    path = tmp_path / "r.csv"
    scoring.write_reproduced(
        [
            {
                "id": "b",
                "reproduced": 2.5,
                "ledger": "L1",
                "prediction": "within:1",
                "note": "variant",
            },
            {"id": "a", "reproduced": None},
            {"id": 7, "reproduced": "3", "ledger": None, "note": None},
        ],
        path,
    )
    assert (
        path.read_text()
        == "id,reproduced,ledger,prediction,note\n7,3,,,\na,,,,\nb,2.5,L1,within:1,variant\n"
    )


def test_write_reproduced_refuses_a_repeated_id(tmp_path):
    rows = [{"id": "a", "reproduced": 1.0}, {"id": "a", "reproduced": 1.0}]
    with pytest.raises(ValueError, match=r"reproduced id 'a' written twice"):
        scoring.write_reproduced(rows, tmp_path / "r.csv")
    assert not (tmp_path / "r.csv").exists()


def _entry(eid, **over):
    entry = {"id": eid, "topic": "t", "source_says": "s", "finding": "f", "evidence": "e"}
    return entry | over


def test_write_ledger_sorts_and_stringifies(tmp_path):
    path = tmp_path / "l.json"
    scoring.write_ledger([_entry("z", evidence=3.5), _entry("a", extra="dropped")], path)
    assert json.loads(path.read_text()) == [
        {"id": "a", "topic": "t", "source_says": "s", "finding": "f", "evidence": "e"},
        {"id": "z", "topic": "t", "source_says": "s", "finding": "f", "evidence": "3.5"},
    ]


@pytest.mark.parametrize("blank", ["topic", "source_says", "finding", "evidence"])
def test_write_ledger_names_a_blank_field(tmp_path, blank):
    with pytest.raises(ValueError, match=rf"ledger entry 'x' lacks \['{blank}'\]"):
        scoring.write_ledger([_entry("x", **{blank: "  "})], tmp_path / "l.json")


def test_write_ledger_refuses_a_repeated_id(tmp_path):
    with pytest.raises(ValueError, match=r"ledger id 'x' written twice"):
        scoring.write_ledger([_entry("x"), _entry("x")], tmp_path / "l.json")


def test_read_published_keeps_the_printed_text(tmp_path):
    path = tmp_path / "p.csv"
    path.write_text(HEADER + '\na,000,T,x,m,"1,200.50",,\nb,001,F,y,s,0.0300,0.1,read off\n')
    frame = scoring.read_published(path)
    assert frame["published"].tolist() == ["1,200.50", "0.0300"]
    assert frame["tolerance"].tolist() == ["", "0.1"]
    assert scoring.printed_decimal("1,200.50") == scoring.Decimal("1200.50")


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ("id,seed\na,000\n", r"missing columns \['location'"),
        (HEADER + "\na,0,T,x,m,1,,\na,0,T,x,m,2,,\n", r"duplicated ids \['a'\]"),
        (HEADER + "\na,0,T,x,m,about 3,,\n", r"published value 'about 3' is not a number"),
        (HEADER + "\na,0,T,x,m,3,0.1, \n", r"row a has a tolerance without a reason"),
    ],
)
def test_read_published_names_what_is_wrong(tmp_path, body, message):
    path = tmp_path / "p.csv"
    path.write_text(body)
    with pytest.raises(ValueError, match=message):
        scoring.read_published(path)


@pytest.mark.parametrize(
    ("got", "published", "rel"),
    [(1.1, 1.0, 0.1), (0.9, -1.0, 1.9), (0.25, 0.0, 0.25), (-0.25, 0.0, 0.25)],
)
def test_relative_error(got, published, rel):
    assert scoring.relative_error(got, published) == pytest.approx(rel)


def test_relative_error_of_a_missing_value_is_nan():
    assert math.isnan(scoring.relative_error(math.nan, 1.0))
    assert math.isnan(scoring.relative_error(math.inf, 1.0))


def test_rounding_uses_half_up_at_the_printed_digit():
    assert scoring.rounds_to_printed(0.125, "0.13")
    assert scoring.rounds_to_printed(2.5, "3")
    assert not scoring.rounds_to_printed(2.5, "2")
    assert not scoring.rounds_to_printed(math.inf, "1")


def _published(rows):
    return pd.DataFrame(rows, columns=scoring.PUBLISHED_COLUMNS).fillna("").astype(str)


def test_score_rows_carry_the_published_fields_and_say_why():
    published = _published(
        [
            ["a", "000", "Tab 1", "mass", "kg", "10.0", "", ""],
            ["b", "001", "Fig 2", "tip", "ft", "2.00", "0.05", "read off a plot"],
            ["c", "003", "Eq 7", "gain", "dB", "3.0", "", ""],
        ]
    )
    reproduced = pd.DataFrame(
        [
            ["a", 10.04, "", "", "exact solve"],
            ["b", 2.09, "", "", None],
            ["c", 4.0, "L9", "ratio_between:0.7:0.8", ""],
        ],
        columns=scoring.REPRODUCED_COLUMNS,
    )
    card = scoring.score(published, reproduced, ["L9"], "demo")
    assert list(card.columns) == scoring.SCORECARD_COLUMNS
    a, b, c = (card.iloc[i] for i in range(3))
    assert (a["stage"], a["seed"], a["location"], a["quantity"], a["unit"]) == (
        "demo",
        "000",
        "Tab 1",
        "mass",
        "kg",
    )
    assert a["status"] == "match" and a["note"] == "exact solve; rounds to the printed digits"
    assert a["reproduced"] == 10.04 and a["rel_error"] == pytest.approx(0.004)
    assert b["status"] == "match" and b["note"] == "within 0.05: read off a plot"
    assert c["status"] == "explained" and c["ledger"] == "L9" and c["note"] == "see ledger L9"
    assert c["rel_error"] == pytest.approx(1.0 / 3.0)


def test_score_outside_tolerance_without_ledger_is_a_mismatch():
    published = _published([["b", "0", "F", "x", "m", "2.00", "0.05", "plot"]])
    reproduced = pd.DataFrame([["b", 2.2, "", "", ""]], columns=scoring.REPRODUCED_COLUMNS)
    row = scoring.score(published, reproduced, [], "demo").iloc[0]
    assert (row["status"], row["note"], row["ledger"]) == ("mismatch", "no explanation", "")


def test_a_nan_reproduced_value_is_never_a_match():
    published = _published([["b", "0", "F", "x", "m", "2.00", "1.0", "anything"]])
    reproduced = pd.DataFrame([["b", math.nan, "", "", ""]], columns=scoring.REPRODUCED_COLUMNS)
    assert scoring.score(published, reproduced, [], "demo").iloc[0]["status"] == "mismatch"


def _stage_files(tmp_path, stage, published, reproduced, ledger):
    pub = tmp_path / f"{stage}_published.csv"
    pub.write_text(HEADER + "\n" + "".join(",".join(r) + "\n" for r in published))
    rep = tmp_path / f"{stage}_reproduced.csv"
    scoring.write_reproduced(reproduced, rep)
    led = tmp_path / f"{stage}_ledger.json"
    scoring.write_ledger(ledger, led)
    return pub, rep, led


def test_collect_scores_every_stage_and_joins_the_ledgers(tmp_path):
    one = _stage_files(
        tmp_path,
        "one",
        [["a", "000", "T", "x", "m", "1.0", "", ""], ["b", "000", "T", "y", "m", "5", "", ""]],
        [
            {"id": "a", "reproduced": 1.02},
            {"id": "b", "reproduced": 7.0, "ledger": "L1", "prediction": "ratio_between:0:1e9"},
        ],
        [_entry("L1")],
    )
    two = _stage_files(
        tmp_path,
        "two",
        [["c", "001", "F", "z", "s", "3.00", "", ""]],
        [{"id": "c", "reproduced": 3.1}],
        [],
    )
    card, ledger = scoring.collect(["one", "two"], *zip(one, two, strict=True))
    assert card["id"].tolist() == ["a", "b", "c"]
    assert card["stage"].tolist() == ["one", "one", "two"]
    assert card["status"].tolist() == ["match", "explained", "mismatch"]
    assert ledger.to_dict("records") == [{"stage": "one", **_entry("L1")}]
    assert scoring.summary_line(card) == "scorecard: 1 match, 1 explained, 1 mismatch"

    by_stage = scoring.summary_by_stage(card)
    assert by_stage.to_dict("records") == [
        {"stage": "one", "match": 1, "explained": 1, "mismatch": 0},
        {"stage": "two", "match": 0, "explained": 0, "mismatch": 1},
    ]

    paths = [tmp_path / n for n in ("card.csv", "ledger.csv", "counts.json")]
    scoring.write_outputs(card, ledger, *paths)
    assert pd.read_csv(paths[0])["status"].tolist() == ["match", "explained", "mismatch"]
    assert pd.read_csv(paths[1])["id"].tolist() == ["L1"]
    assert json.loads(paths[2].read_text()) == {
        "explained": 1,
        "match": 1,
        "mismatch": 1,
        "total": 3,
    }


def test_a_stage_ledger_may_come_in_parts_listed_together_by_id(tmp_path):
    """A sub-study with a rule of its own writes its own ledger file beside the stage's."""
    pub, rep, led = _stage_files(
        tmp_path,
        "one",
        [["a", "0", "T", "x", "m", "5", "", ""], ["b", "0", "T", "y", "m", "5", "", ""]],
        [
            {"id": "a", "reproduced": 7.0, "ledger": "L3", "prediction": "ratio_between:0:1e9"},
            {"id": "b", "reproduced": 7.0},
        ],
        [_entry("L1"), _entry("L4")],
    )
    part = tmp_path / "one_part_ledger.json"
    scoring.write_ledger([_entry("L3"), _entry("L2")], part)
    card, ledger = scoring.collect(["one"], [pub], [rep], [[led, part]])
    assert ledger["id"].tolist() == ["L1", "L2", "L3", "L4"]
    assert set(ledger["stage"]) == {"one"}
    # an entry of the part explains a value of the stage; an id in no part explains nothing
    assert card.set_index("id")["status"].to_dict() == {"a": "explained", "b": "mismatch"}
    scoring.write_ledger([_entry("L1")], part)
    with pytest.raises(ValueError, match=r"ledger ids used twice: \['L1'\]"):
        scoring.collect(["one"], [pub], [rep], [[led, part]])


def test_a_stage_reproduced_values_may_come_in_parts(tmp_path):
    """A sub-study with a rule of its own writes its reproduced values beside the stage's."""
    pub, rep, led = _stage_files(
        tmp_path,
        "one",
        [["a", "0", "T", "x", "m", "5", "", ""], ["b", "0", "T", "y", "m", "5", "", ""]],
        [{"id": "a", "reproduced": 5.0}],
        [_entry("L1")],
    )
    part = tmp_path / "one_part_reproduced.csv"
    scoring.write_reproduced(
        [{"id": "b", "reproduced": 7.0, "ledger": "L1", "prediction": "ratio_between:0:1e9"}], part
    )
    card, _ = scoring.collect_rows(["one"], [pub], [[rep, part]], [led])
    assert {r["id"]: r["status"] for r in card} == {"a": "match", "b": "explained"}
    assert [r["reproduced"] for r in card] == [5.0, 7.0]  # in the published order
    # without the part, its value is not computed
    card, _ = scoring.collect_rows(["one"], [pub], [[rep]], [led])
    assert {r["id"]: r["status"] for r in card} == {"a": "match", "b": "mismatch"}
    scoring.write_reproduced([{"id": "a", "reproduced": 5.0}], part)
    with pytest.raises(ValueError, match=r"stage one: ids reproduced twice: \['a'\]"):
        scoring.collect_rows(["one"], [pub], [[rep, part]], [led])


def test_collect_keeps_the_stage_order_not_the_alphabet(tmp_path):
    zed = _stage_files(
        tmp_path,
        "zed",
        [["q", "0", "T", "x", "m", "1", "", ""]],
        [{"id": "q", "reproduced": 1}],
        [],
    )
    abc = _stage_files(
        tmp_path,
        "abc",
        [["p", "0", "T", "x", "m", "1", "", ""]],
        [{"id": "p", "reproduced": 2}],
        [],
    )
    card, _ = scoring.collect(["zed", "abc"], *zip(zed, abc, strict=True))
    assert scoring.summary_by_stage(card)["stage"].tolist() == ["zed", "abc"]


def test_collect_refuses_a_ledger_id_used_by_two_stages(tmp_path):
    rows = [["a", "0", "T", "x", "m", "1", "", ""]]
    one = _stage_files(tmp_path, "one", rows, [{"id": "a", "reproduced": 1}], [_entry("L1")])
    rows = [["b", "0", "T", "x", "m", "1", "", ""]]
    two = _stage_files(tmp_path, "two", rows, [{"id": "b", "reproduced": 1}], [_entry("L1")])
    with pytest.raises(ValueError, match=r"ledger ids used twice: \['L1'\]"):
        scoring.collect(["one", "two"], *zip(one, two, strict=True))


def test_a_stage_cannot_explain_with_another_stages_ledger(tmp_path):
    one = _stage_files(
        tmp_path,
        "one",
        [["a", "0", "T", "x", "m", "1", "", ""]],
        [{"id": "a", "reproduced": 2, "ledger": "L2", "prediction": "ratio_between:0:1e9"}],
        [],
    )
    two = _stage_files(
        tmp_path,
        "two",
        [["b", "0", "T", "x", "m", "1", "", ""]],
        [{"id": "b", "reproduced": 1}],
        [_entry("L2")],
    )
    card, _ = scoring.collect(["one", "two"], *zip(one, two, strict=True))
    assert card.set_index("id").loc["a", "status"] == "mismatch"


def test_a_missing_row_anywhere_is_not_computed_and_the_rest_still_scored():
    published = _published(
        [
            ["a", "0", "T", "x", "m", "1", "", ""],
            ["b", "0", "T", "x", "m", "2", "", ""],
            ["c", "0", "T", "x", "m", "3", "", ""],
        ]
    )
    reproduced = pd.DataFrame(
        [["a", 1.0, "", "", ""], ["c", 3.0, "", "", ""]], columns=scoring.REPRODUCED_COLUMNS
    )
    card = scoring.score(published, reproduced, [], "demo")
    assert card["status"].tolist() == ["match", "mismatch", "match"]
    missing = card.iloc[1]
    assert missing["note"] == "not computed" and missing["ledger"] == ""
    assert math.isnan(missing["reproduced"]) and math.isnan(missing["rel_error"])


def test_a_relative_error_equal_to_the_tolerance_is_a_match():
    published = _published([["a", "0", "T", "x", "m", "4", "0.25", "coarse plot"]])
    reproduced = pd.DataFrame([["a", 5.0, "", "", ""]], columns=scoring.REPRODUCED_COLUMNS)
    row = scoring.score(published, reproduced, [], "demo").iloc[0]
    assert row["rel_error"] == 0.25 and row["status"] == "match"


def test_counts_report_absent_statuses_as_zero(tmp_path):
    published = _published([["a", "0", "T", "x", "m", "1", "", ""]])
    reproduced = pd.DataFrame([["a", 1.0, "", "", ""]], columns=scoring.REPRODUCED_COLUMNS)
    card = scoring.score(published, reproduced, [], "demo")
    assert scoring.summary_line(card) == "scorecard: 1 match, 0 explained, 0 mismatch"
    by_stage = scoring.summary_by_stage(card)
    assert by_stage.to_dict("records") == [
        {"stage": "demo", "match": 1, "explained": 0, "mismatch": 0}
    ]
    assert all(str(by_stage[s].dtype) == "int64" for s in scoring.STATUSES)
    empty_ledger = pd.DataFrame(columns=["stage", *scoring.LEDGER_KEYS])
    paths = [tmp_path / n for n in ("card.csv", "ledger.csv", "counts.json")]
    scoring.write_outputs(card, empty_ledger, *paths)
    assert json.loads(paths[2].read_text()) == {
        "explained": 0,
        "match": 1,
        "mismatch": 0,
        "total": 1,
    }


def test_read_published_keeps_digits_of_an_all_numeric_column(tmp_path):
    path = tmp_path / "p.csv"
    path.write_text(HEADER + "\na,000,T,x,m,0.0300,,\nb,001,F,y,s,12.50,0.10,read off\n")
    frame = scoring.read_published(path)
    assert frame["published"].tolist() == ["0.0300", "12.50"]
    assert frame["seed"].tolist() == ["000", "001"]
    assert frame["tolerance"].tolist() == ["", "0.10"]


def test_collect_reads_ids_ledgers_and_notes_as_text(tmp_path):
    stage = _stage_files(
        tmp_path,
        "one",
        [["010", "000", "T", "x", "m", "1", "", ""], ["1.50", "000", "T", "x", "m", "9", "", ""]],
        [
            {"id": "010", "reproduced": 1.0, "note": "007"},
            {"id": "1.50", "reproduced": 2.0, "ledger": "020", "prediction": "ratio_between:0:1e9"},
        ],
        [_entry("020")],
    )
    card, _ = scoring.collect(["one"], *([p] for p in stage))
    assert card["id"].tolist() == ["010", "1.50"]
    assert card["note"].tolist() == ["007; rounds to the printed digits", "see ledger 020"]
    assert card["status"].tolist() == ["match", "explained"]
    assert list(card.index) == [0, 1]


def test_collect_pairs_stages_and_files_strictly(tmp_path):
    stage = _stage_files(
        tmp_path,
        "one",
        [["a", "0", "T", "x", "m", "1", "", ""]],
        [{"id": "a", "reproduced": 1}],
        [],
    )
    with pytest.raises(ValueError):
        scoring.collect(["one", "two"], [stage[0]], [stage[1]], [stage[2]])
    with pytest.raises(ValueError):
        scoring.collect(["one"], [stage[0]] * 2, [stage[1]] * 2, [stage[2]])


def test_collect_of_no_stage_is_an_empty_scorecard():
    card, ledger = scoring.collect([], [], [], [])
    assert list(card.columns) == scoring.SCORECARD_COLUMNS and card.empty
    assert ledger.empty


def test_collect_gives_a_row_without_ledger_no_explanation(tmp_path):
    stage = _stage_files(
        tmp_path,
        "one",
        [["a", "0", "T", "x", "m", "1", "", ""]],
        [{"id": "a", "reproduced": 2}],
        [],
    )
    card, _ = scoring.collect(["one"], *([p] for p in stage))
    row = card.iloc[0]
    assert (row["status"], row["ledger"], row["note"]) == ("mismatch", "", "no explanation")


def test_collect_refuses_a_missing_ledger_file_and_numbers_rows_across_stages(tmp_path):
    one = _stage_files(
        tmp_path,
        "one",
        [["a", "0", "T", "x", "m", "1", "", ""]],
        [{"id": "a", "reproduced": 1}],
        [],
    )
    two = _stage_files(
        tmp_path,
        "two",
        [["b", "0", "T", "x", "m", "1", "", ""], ["c", "0", "T", "x", "m", "2", "", ""]],
        [{"id": "b", "reproduced": 1}, {"id": "c", "reproduced": 2}],
        [],
    )
    pubs, reps, leds = zip(one, two, strict=True)
    with pytest.raises(ValueError):
        scoring.collect(["one", "two"], pubs, reps, leds[:1])
    card, _ = scoring.collect(["one", "two"], pubs, reps, leds)
    assert list(card.index) == [0, 1, 2]


def _two_stages(tmp_path):
    one = _stage_files(
        tmp_path,
        "one",
        [
            ["a", "000", "T", "x", "m", "1.0", "", ""],
            ["b", "000", "T", "y", "m", "5", "0.5", "a loose check"],
            ["n", "000", "T", "z", "m", ">3", "", ""],
            ["m", "000", "T", "w", "m", "2", "", ""],
        ],
        [
            {"id": "a", "reproduced": 1.0200000001234},
            {
                "id": "b",
                "reproduced": 7.0,
                "ledger": "L1",
                "note": 'a note, "quoted"',
                "prediction": "ratio_between:0:1e9",
            },
            {"id": "n", "reproduced": None},
        ],
        [_entry("L1")],
    )
    two = _stage_files(
        tmp_path,
        "two",
        [["c", "001", "F", "z", "s", "3.00", "", ""]],
        [{"id": "c", "reproduced": 3.1}],
        [],
    )
    return ["one", "two"], [list(paths) for paths in zip(one, two, strict=True)]


def test_rows_and_frames_give_the_same_scorecard_and_files(tmp_path):
    stages, (published, reproduced, ledgers) = _two_stages(tmp_path)
    card_rows, ledger_rows = scoring.collect_rows(stages, published, reproduced, ledgers)
    card, ledger = scoring.collect(stages, published, reproduced, ledgers)

    def plain(rows):  # NaN is not equal to itself: compare it as None
        return [{k: None if v != v else v for k, v in row.items()} for row in rows]

    assert plain(card.to_dict("records")) == plain(card_rows)
    assert ledger.to_dict("records") == ledger_rows
    assert scoring.stage_counts(card_rows) == scoring.summary_by_stage(card).to_dict("records")
    assert scoring.summary_line(card_rows) == scoring.summary_line(card)
    # the files: the rows' writer gives pandas' bytes (float format, quoting, empty NaN)
    rows_paths = [tmp_path / n for n in ("r.csv", "rl.csv", "r.json")]
    scoring.write_outputs(card_rows, ledger_rows, *rows_paths)
    from pipeline.io import SCORED_FORMAT, write_csv

    scored = card.astype({"reproduced": float, "rel_error": float})
    write_csv(scored, tmp_path / "f.csv", float_format=SCORED_FORMAT)
    write_csv(ledger, tmp_path / "fl.csv")
    assert rows_paths[0].read_bytes() == (tmp_path / "f.csv").read_bytes()
    assert rows_paths[1].read_bytes() == (tmp_path / "fl.csv").read_bytes()
    assert b'"a note, ""quoted""; within 0.5: a loose check"' in rows_paths[0].read_bytes()
    assert json.loads(rows_paths[2].read_text()) == scoring.status_counts(card) | {"total": 5}


def test_the_scorecard_path_needs_no_pandas(tmp_path):
    import subprocess
    import sys

    stages, (published, reproduced, ledgers) = _two_stages(tmp_path)
    job = f"""
import sys
from pipeline import latex, scoring
card, ledger = scoring.collect_rows({stages!r}, {[str(p) for p in published]!r},
                                    {[str(p) for p in reproduced]!r}, {[str(p) for p in ledgers]!r})
scoring.write_outputs(card, ledger, *{[str(tmp_path / n) for n in ("a.csv", "b.csv", "c.json")]!r})
latex.records_table_tex(scoring.stage_counts(card), columns=["stage", *scoring.STATUSES],
                        align="lrrr", caption="c", label="l",
                        formats={{s: "{{:d}}" for s in scoring.STATUSES}})
print("pandas" in sys.modules)
"""
    workflow = ROOT / "workflow"
    out = subprocess.run(
        [sys.executable, "-c", job],
        env={**__import__("os").environ, "PYTHONPATH": str(workflow)},
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "False"


def test_empty_tables_keep_their_columns(tmp_path):
    stage = _stage_files(tmp_path, "none", [], [], [])
    published = scoring.read_published(stage[0])
    assert list(published.columns) == scoring.PUBLISHED_COLUMNS and published.empty
    card, ledger = scoring.collect(["none"], *([p] for p in stage))
    assert list(card.columns) == scoring.SCORECARD_COLUMNS and card.empty
    assert list(ledger.columns) == ["stage", *scoring.LEDGER_KEYS] and ledger.empty
    assert list(scoring.summary_by_stage(card).columns) == ["stage", *scoring.STATUSES]
    empty = scoring.score(published, pd.DataFrame(columns=scoring.REPRODUCED_COLUMNS), [], "x")
    assert list(empty.columns) == scoring.SCORECARD_COLUMNS


def test_a_value_not_computed_is_nan_not_none(tmp_path):
    stage = _stage_files(tmp_path, "one", [["a", "0", "T", "x", "m", "1", "", ""]], [], [])
    card, _ = scoring.collect_rows(["one"], *([p] for p in stage))
    (row,) = card
    assert row["note"] == "not computed"
    assert isinstance(row["reproduced"], float) and math.isnan(row["reproduced"])
    assert isinstance(row["rel_error"], float) and math.isnan(row["rel_error"])


def test_a_ledger_entry_has_the_ledger_fields_in_order():
    entry = scoring.ledger_entry("id-1", "topic", "the source says", "we found", "numbers")
    assert list(entry) == list(scoring.LEDGER_KEYS)
    assert list(entry.values()) == ["id-1", "topic", "the source says", "we found", "numbers"]
