"""The one recorder of reproduced values and ledger entries (pipeline.record)."""

import json

import pytest

from pipeline.record import FINDING_FIELDS, Recorder, RecordError, printed_values, recording
from pipeline.scoring import read_reproduced_rows, write_ledger, write_reproduced

PUBLISHED = [{"id": "a-one"}, {"id": "a-two"}, {"id": "a-three"}]
ENTRY = {field: f"{field} text" for field in FINDING_FIELDS}


def test_an_unknown_published_id_is_refused():
    recorder = Recorder(PUBLISHED)
    with pytest.raises(RecordError, match="'a-four' is not a published id"):
        recorder.value("a-four", 1.0)


def test_a_value_recorded_twice_is_refused():
    recorder = Recorder(PUBLISHED)
    recorder.value("a-one", 1.0)
    with pytest.raises(RecordError, match="'a-one' recorded twice"):
        recorder.value("a-one", 2.0)


def test_a_ledger_entry_recorded_twice_is_refused():
    recorder = Recorder(PUBLISHED)
    recorder.finding("led-x", **ENTRY)
    with pytest.raises(RecordError, match="ledger id 'led-x' recorded twice"):
        recorder.finding("led-x", **ENTRY)


def test_a_ledger_entry_needs_exactly_its_fields():
    recorder = Recorder(PUBLISHED)
    with pytest.raises(RecordError, match="fields"):
        recorder.finding("led-x", topic="t", source_says="s", finding="f")
    with pytest.raises(RecordError, match="fields"):
        recorder.finding("led-x", **ENTRY, remark="r")


def test_a_row_naming_a_missing_ledger_entry_is_refused_at_write(tmp_path):
    recorder = Recorder(PUBLISHED)
    recorder.value("a-one", 1.0, ledger="led-missing")
    recorder.finding("led-x", **ENTRY)
    with pytest.raises(RecordError, match="led-missing"):
        recorder.write(tmp_path / "reproduced.csv", tmp_path / "ledger.json")
    assert not (tmp_path / "reproduced.csv").exists()


def test_written_files_are_those_of_the_scoring_writers(tmp_path):
    recorder = Recorder(PUBLISHED)
    recorder.value("a-two", 2.5, note="second", ledger="led-x", prediction="negated")
    recorder.value("a-one", 0.125)
    recorder.finding("led-x", **ENTRY)
    recorder.write(tmp_path / "reproduced.csv", tmp_path / "ledger.json")

    rows = [
        {"id": "a-one", "reproduced": 0.125},
        {
            "id": "a-two",
            "reproduced": 2.5,
            "note": "second",
            "ledger": "led-x",
            "prediction": "negated",
        },
    ]
    write_reproduced(rows, tmp_path / "direct.csv")
    write_ledger([{"id": "led-x", **ENTRY}], tmp_path / "direct.json")
    assert (tmp_path / "reproduced.csv").read_bytes() == (tmp_path / "direct.csv").read_bytes()
    assert (tmp_path / "ledger.json").read_bytes() == (tmp_path / "direct.json").read_bytes()
    back = {row["id"]: row for row in read_reproduced_rows(tmp_path / "reproduced.csv")}
    assert back["a-two"] == {
        "id": "a-two",
        "reproduced": 2.5,
        "ledger": "led-x",
        "prediction": "negated",
        "note": "second",
    }
    assert set(back) == {"a-one", "a-two"}  # a published id left out is the scorecard's to flag
    assert json.loads((tmp_path / "ledger.json").read_text())[0]["id"] == "led-x"


def test_from_published_reads_the_ids_of_a_published_file():
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "workflow/resources/published/meteoroids.csv"
    recorder = Recorder.from_published(path)
    recorder.value("ch4-rms-speed", 21.7)
    with pytest.raises(RecordError):
        recorder.value("t21-m-250-12", 1.0)  # another stage's id


class Outputs:
    def __init__(self, folder):
        self.reproduced = folder / "reproduced.csv"
        self.ledger = folder / "ledger.json"


def test_recording_writes_both_files_when_the_block_ends(tmp_path):
    outputs = Outputs(tmp_path)
    with recording(PUBLISHED, outputs) as recorder:
        recorder.value("a-one", 1.5, ledger="led-x", prediction="negated")
        recorder.finding("led-x", **ENTRY)
        assert not outputs.reproduced.exists(), "written before the block ended"
    assert [row["id"] for row in read_reproduced_rows(outputs.reproduced)] == ["a-one"]
    assert [entry["id"] for entry in json.loads(outputs.ledger.read_text())] == ["led-x"]


def test_recording_writes_nothing_when_the_block_raises(tmp_path):
    outputs = Outputs(tmp_path)
    with pytest.raises(RuntimeError, match="presentation failed"):
        with recording(PUBLISHED, outputs) as recorder:
            recorder.value("a-one", 1.5)
            raise RuntimeError("presentation failed")
    assert not outputs.reproduced.exists() and not outputs.ledger.exists()


def test_printed_values_are_the_published_texts_by_id():
    rows = [{"id": "a-one", "published": "1,204"}, {"id": "a-two", "published": "-0.5"}]
    assert printed_values(rows) == {"a-one": "1,204", "a-two": "-0.5"}


def test_scored_rows_carry_their_notes_and_predictions(tmp_path):
    recorder = Recorder(PUBLISHED)
    rows = [
        {"id": "a-one", "reproduced": 1.0, "ledger": "", "prediction": None},
        {"id": "a-two", "reproduced": -2.0, "ledger": "led-x", "prediction": ("negated",)},
    ]
    recorder.scored_rows(rows, {"a-two": "sign dropped"}, lambda p: "" if p is None else p[0])
    recorder.findings({"led-x": ENTRY, "led-unused": ENTRY}, ["led-x"])
    outputs = Outputs(tmp_path)
    recorder.write(outputs.reproduced, outputs.ledger)
    written = {row["id"]: row for row in read_reproduced_rows(outputs.reproduced)}
    assert written["a-one"]["note"] == "" and written["a-one"]["prediction"] == ""
    assert written["a-two"]["note"] == "sign dropped"
    assert written["a-two"]["prediction"] == "negated"
    assert [entry["id"] for entry in json.loads(outputs.ledger.read_text())] == ["led-x"]
    with pytest.raises(RecordError, match="recorded twice"):
        recorder.findings({"led-x": ENTRY})
