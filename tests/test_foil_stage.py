"""The foil stage end to end, without figures: every derived value agrees or is explained, the
findings the ledger reports are the ones the data show, and a wrong constant is caught."""

import copy
import importlib.util
import math
import types

import pytest
import yaml

from pipeline.scoring import read_published
from tests.workflow_util import ROOT

DATA = ROOT / "workflow" / "resources" / "foil"
INPUTS = types.SimpleNamespace(
    a1=DATA / "table_a1_first_test_recorded.csv",
    a3_loads=DATA / "table_a3_second_test_loads.csv",
    a3_heights=DATA / "table_a3_second_test_fold_height_loaded.csv",
    a4_angles=DATA / "table_a4_second_test_fold_angle_loaded.csv",
    a3_ocr=DATA / "table_a3_ocr_fold_height_columns.csv",
    a4_ocr=DATA / "table_a4_ocr_fold_angle_columns.csv",
    a8=DATA / "table_a8_third_test_recorded.csv",
    b1=DATA / "table_b1_square_recorded.csv",
    b2=DATA / "table_b2_square_derived.csv",
    b3=DATA / "table_b3_square_area.csv",
    b4=DATA / "table_b4_wrinkle_test_lengths.csv",
    b5=DATA / "table_b5_wrinkle_heights.csv",
    published=ROOT / "workflow" / "resources" / "published" / "foil.csv",
)


@pytest.fixture(scope="module")
def stage():
    spec = importlib.util.spec_from_file_location("foil_script", ROOT / "workflow/scripts/foil.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def cfg():
    with open(ROOT / "config" / "config.yaml", encoding="utf-8") as handle:
        return yaml.safe_load(handle)["foil"]


def run(stage, cfg):
    published = read_published(INPUTS.published)
    tolerance = {r["id"]: float(r["tolerance"]) for _, r in published.iterrows() if r["tolerance"]}
    rec = stage.Recorder(published)
    data = stage.derived_tables(INPUTS, cfg, rec)
    data["ocr_search"], data["ocr_search_all"] = stage.fill_from_ocr_alignments(
        INPUTS, rec, tolerance
    )
    scan = stage.gravity_scan(published, data, cfg)
    model = stage.fold_model(cfg, data)
    ledger = stage.build_ledger(rec, tolerance, scan, model, cfg, data)
    return rec, tolerance, scan, model, {e["id"]: e for e in ledger}


@pytest.fixture(scope="module")
def baseline(stage, cfg):
    return run(stage, cfg)


def test_every_published_row_is_reproduced_or_explained(stage, baseline):
    rec, tolerance, _, _, ledger = baseline
    assert set(rec.rows) == set(rec.printed)
    for pid, row in rec.rows.items():
        if not stage.status_of(rec, pid, tolerance):
            assert row["ledger"] in ledger, f"{pid} disagrees without a ledger entry"


def test_ledger_names_the_known_slips(stage, baseline):
    rec, tolerance, scan, model, ledger = baseline
    slips = {
        "b3-14-eff": "foil-b3-row14",
        "a7-05-eff": "foil-a7-case5-load",
        "b2-14-grams": "foil-b2-grams",
    }
    for pid, eid in slips.items():
        # a slip: the computed value disagrees with the print, and the entry names the row
        assert not stage.status_of(rec, pid, tolerance), pid
        assert rec.rows[pid]["ledger"] == eid and pid in ledger[eid]["evidence"], pid
    assert rec.rows["a2-19-rc"]["ledger"] == "foil-a2-contraction"
    assert scan["low"] <= 9.807 <= scan["high"]
    assert not scan["low"] <= 9.80665 <= scan["high"]
    assert model["eq10"] / model["direct"] == pytest.approx(2**0.5, rel=1e-8)
    assert {"foil-gravity", "foil-eq8-factor", "foil-eq13-yield"} <= set(ledger)


def test_standard_gravity_leaves_rows_unexplained(stage, cfg):
    """The scoring can fail: with g = 9.80665 load rows disagree that no ledger entry covers."""
    changed = copy.deepcopy(cfg)
    changed["gravity_m_per_s2"] = 9.80665
    rec, tolerance, _, _, _ = run(stage, changed)
    open_rows = [
        pid
        for pid, row in rec.rows.items()
        if not stage.status_of(rec, pid, tolerance) and not row["ledger"]
    ]
    assert any(pid.startswith("a9-") for pid in open_rows)


def test_source_procedures_turn_rows_into_matches(stage, baseline):
    rec, tolerance, _, _, ledger = baseline
    # Each row below agrees only through the source's own procedure, and its ledger entry keeps
    # the finding (how far that procedure is from the exact computation).
    for pid, eid in [
        ("a2-19-rc", "foil-a2-contraction"),
        ("a2-20-rc", "foil-a2-contraction"),
        ("a2-07-eff", "foil-a2-effective-load"),
        ("a2-08-eff", "foil-a2-effective-load"),
        ("b2-14-newtons", "foil-b2-grams"),
        ("b2-16-newtons", "foil-b2-grams"),
        ("b2-17-newtons", "foil-b2-grams"),
        ("b3-17-eff", "foil-b3-chain"),
        ("b6-02-eff", "foil-b6-chain"),
        ("b6-05-eff", "foil-b6-chain"),
        ("a7-10-height", "foil-a-ocr-alignment"),
        ("a7-11-height", "foil-a-ocr-alignment"),
    ]:
        assert stage.status_of(rec, pid, tolerance), pid
        assert rec.rows[pid]["ledger"] == eid, pid
        assert pid in ledger[eid]["evidence"], pid
    # The exact computations that the findings compare with do not print as the source did.
    assert "over the loaded extension 0.7764" in ledger["foil-a2-contraction"]["evidence"]
    assert "load / width 1.1258" in ledger["foil-a2-effective-load"]["evidence"]


def test_rows_that_stay_explained_carry_their_search(stage, baseline):
    rec, tolerance, _, _, ledger = baseline
    expected = {
        "foil-a2-effective-load": ["a2-04-eff", "a2-06-eff", "a2-16-eff", "a2-17-eff", "a2-18-eff"],
        "foil-a-ocr-alignment": ["a7-13-angle", "a7-14-angle", "a7-15-angle", "a7-16-angle"],
        "foil-a7-angles": ["a7-05-angle", "a7-07-angle"],
        "foil-b2-grams": ["b2-14-grams", "b2-16-grams", "b2-17-grams"],
        "foil-b3-chain": ["b3-16-eff"],
        "foil-b3-radius": ["b3-orig-radius"],
        "foil-b4-row5": ["b6-05-lavg-in", "b6-05-lavg-m"],
    }
    for eid, ids in expected.items():
        for pid in ids:
            assert not stage.status_of(rec, pid, tolerance), pid
            assert rec.rows[pid]["ledger"] == eid, pid
    assert "0 of 12 procedures agree" in ledger["foil-a2-effective-load"]["evidence"]
    assert "(0 of 3 agree)" in ledger["foil-a-ocr-alignment"]["evidence"]
    assert "rows no statistic reproduces: a7-07-angle" in ledger["foil-a7-angles"]["evidence"]
    # Neither the A-7 outliers nor the shifted heights come from any alignment of the OCR.
    assert "a7-05-angle 0 of 24, a7-07-angle 0 of 24" in ledger["foil-a7-angles"]["evidence"]
    assert "a7-06-height 0 of 12, a7-07-height 0 of 12" in ledger["foil-a7-heights"]["evidence"]
    assert "reproduces 13 of 17 B-2 gram values" in ledger["foil-b2-grams"]["evidence"]
    assert "0 of 6 statistics agree" in ledger["foil-b4-row5"]["evidence"]
    assert "(closest parabolic)" in ledger["foil-b3-radius"]["evidence"]


def test_ocr_alignment_search_reproduces_only_what_every_survivor_gives(stage, cfg):
    rec, _, _, _, _ = run(stage, cfg)
    published = read_published(INPUTS.published)
    tolerance = {r["id"]: float(r["tolerance"]) for _, r in published.iterrows() if r["tolerance"]}
    heights = stage.ocr_alignment_search(INPUTS.a3_ocr, "ocr_tokens_m", "height", rec, tolerance)
    angles = stage.ocr_alignment_search(INPUTS.a4_ocr, "ocr_tokens_deg", "angle", rec, tolerance)
    assert heights["a7-10-height"]["agree"] and heights["a7-11-height"]["agree"]
    assert set(heights["a7-10-height"]["values"].round(6)) == {0.0034, 0.0036}
    # Case 13: three of the four surviving alignments print 31, one 30: undetermined.
    assert angles["a7-13-angle"]["agreeing"] == 3 and not angles["a7-13-angle"]["agree"]
    assert math.isnan(rec.value("a7-13-angle"))
    # Case 14's printed 53 deg is beyond every alignment of the OCR's columns.
    assert max(angles["a7-14-angle"]["values"]) < 53 - cfg["fold_angle_accuracy_deg"]


@pytest.mark.parametrize(
    ("key", "value", "pid"),
    [
        ("a2_contraction_over_reference_cases", [], "a2-19-rc"),
        ("b3_garbled_cases", [], "b6-04-eff"),
    ],
)
def test_without_the_source_procedure_the_row_is_left_unexplained(stage, cfg, key, value, pid):
    """The scoring can fail: drop a source procedure and its row disagrees with no entry."""
    changed = copy.deepcopy(cfg)
    changed[key] = value
    rec, tolerance, _, _, _ = run(stage, changed)
    assert not stage.status_of(rec, pid, tolerance)
    assert not rec.rows[pid]["ledger"]
