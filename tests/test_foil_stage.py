"""The foil stage end to end, without figures: every derived value agrees or is explained, the
findings the ledger reports are the ones the data show, and a wrong constant is caught."""

import copy
import importlib.util
import math
import types
from decimal import Decimal

import pytest
import yaml

from pipeline.scoring import check_prediction, parse_prediction, read_published, rounds_to_printed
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


def run(stage, cfg, inputs=INPUTS):
    published = read_published(inputs.published)
    tolerance = {r["id"]: float(r["tolerance"]) for _, r in published.iterrows() if r["tolerance"]}
    rec = stage.Recorder(published)
    data = stage.derived_tables(inputs, cfg, rec)
    data["ocr_search"], data["ocr_search_all"] = stage.fill_from_ocr_alignments(
        inputs, rec, tolerance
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
    assert "Slips of the averaging left: 7 in 3 classes" in ledger["foil-b4-row5"]["evidence"]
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


def test_b6_case5_lengths_are_explained_by_the_slips_that_print_as_the_source(stage, baseline):
    rec, _, _, _, ledger = baseline
    printed = {pid: rec.printed[pid] for pid in ("b6-05-lavg-in", "b6-05-lavg-m")}
    readings = [Decimal(r) for r in ("12.35", "12.75", "12.50", "12.75")]  # Table B-4, case 5
    # By hand: one reading 0.20 in short gives the mean the prediction names, and it prints as
    # the source's inch and metre values; the readings as printed do not.
    slipped = (sum(readings) - Decimal("0.20")) / 4
    assert not rounds_to_printed(float(sum(readings) / 4), printed["b6-05-lavg-in"])
    assert rounds_to_printed(float(slipped), printed["b6-05-lavg-in"])
    assert rounds_to_printed(float(slipped) * 0.0254, printed["b6-05-lavg-m"])
    for pid, value in (("b6-05-lavg-in", slipped), ("b6-05-lavg-m", slipped * Decimal("0.0254"))):
        row = rec.rows[pid]
        assert row["ledger"] == "foil-b4-row5"
        kind, (predicted, rel) = parse_prediction(row["prediction"])
        assert kind == "equals" and predicted == pytest.approx(float(value), rel=1e-12)
        # the bound is the gap between the stage's value and the slipped one, rounded up
        gap = abs(row["reproduced"] - predicted) / predicted
        assert gap <= rel < gap * 1.01
        assert check_prediction(row["prediction"], row["reproduced"], printed[pid])[0]
        # negative control: a reproduced value moved by a tenth of the gap no longer meets it
        moved = row["reproduced"] + 0.1 * (row["reproduced"] - predicted)
        assert not check_prediction(row["prediction"], moved, printed[pid])[0]
    evidence = ledger["foil-b4-row5"]["evidence"]
    assert "L3 12.50 read 12.30: 12.5375" in evidence
    assert "rules out adjacent digits transposed, L2 12.75 read 12.57" in evidence
    assert "Table B-2 rolled-flat average prints the same digits" in evidence


def test_a_perturbed_b4_reading_leaves_case5_unexplained(stage, cfg, tmp_path):
    # Case 5's L3 read 12.58 instead of 12.50: no single slip of the averaging prints as B-6.
    lines = INPUTS.b4.read_text(encoding="utf-8").splitlines()
    perturbed = [line.replace("5,6804,3,12.50", "5,6804,3,12.58") for line in lines]
    assert perturbed != lines
    b4 = tmp_path / "b4.csv"
    b4.write_text("\n".join(perturbed) + "\n", encoding="utf-8")
    inputs = types.SimpleNamespace(**{**vars(INPUTS), "b4": b4})
    rec, tolerance, _, _, ledger = run(stage, cfg, inputs)
    for pid in ("b6-05-lavg-in", "b6-05-lavg-m"):
        assert not stage.status_of(rec, pid, tolerance), pid
        assert rec.rows[pid]["ledger"] == "", pid
    assert "foil-b4-row5" not in ledger
