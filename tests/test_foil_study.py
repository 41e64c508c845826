"""The foil study (studies.foil) in-process at the shipped inputs: the scored values against hand
computations from the config and against the printed digits, the findings the ledger reports
against the data, the negative controls (a wrong constant, a dropped source procedure, a
perturbed reading leave rows unexplained), and the ledger and notes as the scorecard reads them
(results/foil/reproduced.csv and ledger.json, written through pipeline.record.Recorder)."""

import dataclasses
import json
import math
from decimal import Decimal

import numpy as np
import pandas as pd
import pytest

from pipeline import ledger_text
from pipeline.configcheck import load_config_file
from pipeline.record import Recorder
from pipeline.scoring import (
    check_prediction,
    parse_prediction,
    printed_decimal,
    read_published_rows,
    rounds_to_printed,
)
from presentation import foil as presentation
from studies import foil as study
from studies.foil_derived import ocr_alignment_search
from studies.foil_inputs import TABLE_NAMES
from tests.workflow_util import ROOT

DATA = ROOT / "workflow" / "resources" / "foil"
TABLE_FILES = {
    "a1": "table_a1_first_test_recorded.csv",
    "a3_loads": "table_a3_second_test_loads.csv",
    "a3_heights": "table_a3_second_test_fold_height_loaded.csv",
    "a4_angles": "table_a4_second_test_fold_angle_loaded.csv",
    "a3_ocr": "table_a3_ocr_fold_height_columns.csv",
    "a4_ocr": "table_a4_ocr_fold_angle_columns.csv",
    "a8": "table_a8_third_test_recorded.csv",
    "b1": "table_b1_square_recorded.csv",
    "b2": "table_b2_square_derived.csv",
    "b3": "table_b3_square_area.csv",
    "b4": "table_b4_wrinkle_test_lengths.csv",
    "b5": "table_b5_wrinkle_heights.csv",
}
PUBLISHED = read_published_rows(ROOT / "workflow" / "resources" / "published" / "foil.csv")
PRINTED = {row["id"]: row["published"] for row in PUBLISHED}
BLOCK = load_config_file(ROOT / "config" / "config.yaml")["foil"]
LEDGER_TEMPLATES = ledger_text.read_templates(ROOT / "paper" / "ledger" / "foil.yaml")
NOTE_TEMPLATES = ledger_text.read_templates(ROOT / "paper" / "notes" / "foil.yaml")
INCH_M = 0.0254  # exact by definition
GRAM_KG = 1e-3
STANDARD_G = 9.80665  # m/s^2, exact by definition


def read_tables(**replaced) -> dict[str, pd.DataFrame]:
    tables = {
        name: pd.read_csv(DATA / file, dtype=str, keep_default_na=False)
        for name, file in TABLE_FILES.items()
    }
    return tables | replaced


def run(block=BLOCK, **replaced_tables):
    return study.run(study.build_inputs(block, read_tables(**replaced_tables), PUBLISHED))


@pytest.fixture(scope="module")
def results():
    return run()


@pytest.fixture(scope="module")
def ledger(results):
    return {e["id"]: e for e in presentation.ledger_entries(LEDGER_TEMPLATES, results)}


def value(results, pid):
    return results.rows.value(pid)


def printed(pid):
    return float(printed_decimal(PRINTED[pid]))


def test_the_rule_reads_every_table_the_study_needs():
    rule = (ROOT / "workflow" / "rules" / "foil.smk").read_text()
    for name, file in TABLE_FILES.items():
        assert f'{name}=f"{{FOIL_DATA}}/{file}"' in rule, name
    assert set(TABLE_FILES) == set(TABLE_NAMES)
    with pytest.raises(ValueError, match="missing"):
        study.build_inputs(BLOCK, {"a1": read_tables()["a1"]}, PUBLISHED)


def test_every_published_row_is_reproduced_or_explained(results, ledger):
    rows = results.rows
    assert set(rows.rows) == set(PRINTED)
    for pid, row in rows.rows.items():
        if not results.agrees(pid):
            assert row["ledger"] in ledger, f"{pid} disagrees without a ledger entry"


def test_strip_loads_are_the_recorded_weights_times_the_configured_g(results):
    """By hand from Tables A-1, A-3, A-8 and the config: load = grams x 1e-3 x g, effective
    load = load / width, extension = loaded length / reference length in percent."""
    g, width = BLOCK["gravity_m_per_s2"], BLOCK["strip_width_m"]
    reference = BLOCK["strip_folded_length_m"]
    tables = read_tables()
    checked = 0
    for key, table in (("a2", "a1"), ("a7", "a3_loads"), ("a9", "a8")):
        frame = tables[table]
        for case, (grams, loaded) in enumerate(
            zip(frame["weight_g"], frame["loaded_extension_m"], strict=True), start=1
        ):
            load = float(grams) * GRAM_KG * g
            extension = 100.0 * float(loaded) / reference
            load_id = f"a2-{case:02d}-load"
            if key == "a2" and load_id in PRINTED:
                assert value(results, load_id) == pytest.approx(load, rel=1e-12)
                assert rounds_to_printed(load, PRINTED[load_id]), load_id
            eff_id = f"{key}-{case:02d}-eff"
            if eff_id in PRINTED and eff_id != "a7-05-eff" and key != "a2":
                assert value(results, eff_id) == pytest.approx(load / width, rel=1e-12)
            ext_id = f"{key}-{case:02d}-ext"
            if ext_id not in PRINTED:
                continue
            assert value(results, ext_id) == pytest.approx(extension, rel=1e-12)
            assert rounds_to_printed(extension, PRINTED[ext_id]), ext_id
            checked += 1
    assert checked > 50


def test_square_sheet_geometry_and_chapter_text_by_hand(results):
    side_in = BLOCK["square_side_in"]
    removed = BLOCK["square_removed_area_fraction"]
    hand = {
        "b2-orig-lavg": side_in / math.sqrt(2.0),  # half diagonal, in
        "b3-orig-area": (1.0 - removed) * side_in**2,  # in^2
        "s3-square-side": side_in * INCH_M,
        "s3-folded-length": BLOCK["strip_fold_count"] * BLOCK["fold_spacing_m"],
        "a-flat-shortening": BLOCK["strip_folded_length_m"] - BLOCK["strip_rolled_flat_length_m"],
    }
    for pid, expected in hand.items():
        assert value(results, pid) == pytest.approx(expected, rel=1e-9), pid
        assert rounds_to_printed(expected, PRINTED[pid]), pid
    # circular arcs that cut the configured fraction: 4 segments of radius R on chords = side
    radius = value(results, "b3-orig-radius")
    half_angle = math.asin(side_in / (2.0 * radius))
    segment = radius**2 * (half_angle - math.sin(half_angle) * math.cos(half_angle))
    assert 4.0 * segment / side_in**2 == pytest.approx(removed, rel=1e-6)


def test_the_printed_loads_admit_one_g_that_is_not_standard_gravity(results):
    """By hand: each printed A-2 load admits g within half its last digit over the weight; the
    scan over every load column lies inside their intersection, holds the configured g and
    excludes standard gravity."""
    low, high = 0.0, math.inf
    for case, grams in enumerate(read_tables()["a1"]["weight_g"], start=1):
        mass = float(grams) * GRAM_KG
        text = PRINTED.get(f"a2-{case:02d}-load")
        if text is None or mass <= 0:
            continue
        half = 0.5 * 10.0 ** printed_decimal(text).as_tuple().exponent
        low = max(low, (float(text) - half) / mass)
        high = min(high, (float(text) + half) / mass)
    scan = results.scan
    assert low - 1e-12 <= scan.low <= scan.high <= high + 1e-12
    assert scan.low <= BLOCK["gravity_m_per_s2"] <= scan.high
    assert not scan.low <= STANDARD_G <= scan.high
    assert scan.standard_rows < scan.configured_rows <= scan.rows


def test_eq10_overstates_the_rms_by_root_two_and_eq13_has_its_closed_form(results):
    model = results.model
    assert model.eq10 / model.direct == pytest.approx(math.sqrt(2.0), rel=1e-8)
    assert model.eq9 == pytest.approx(model.eq10, rel=1e-6)  # Eq 10 integrates Eq 9
    # Eq 13 at 60 deg: N = 3 sigma^2 t / (8 E) / (1 - sin 60 deg)
    sigma, t, modulus = (
        BLOCK["yield_stress_pa"],
        BLOCK["foil_thickness_m"],
        BLOCK["youngs_modulus_pa"],
    )
    opening = 3.0 * sigma**2 * t / (8.0 * modulus)
    assert model.hinge_open_load == pytest.approx(opening, rel=1e-12)
    at_60 = opening / (1.0 - math.sin(math.radians(BLOCK["figure5_theta0_deg"])))
    assert model.hinge_60_load == pytest.approx(at_60, rel=1e-12)
    assert model.hinge_60_balance_deg == pytest.approx(BLOCK["figure5_theta0_deg"], abs=1e-6)


def test_deployment_law_is_the_least_squares_line_through_the_tests(results):
    """Second method: the points selected by hand from the three tests, fitted by numpy."""
    reference, umax = BLOCK["strip_folded_length_m"], BLOCK["fit_max_undeployed_fraction"]
    loads, undeployed = [], []
    for test in ("first", "second", "third"):
        data = results.data[test]
        u = 1.0 - data["loaded_m"] / reference
        keep = (u > 0.0) & (u < umax) & (data["effective_load"] > 0.0)
        loads += list(data["effective_load"][keep])
        undeployed += list(u[keep])
    slope, intercept = np.polyfit(np.log(loads), np.log(undeployed), 1)
    pooled = results.law.pooled
    assert pooled.points == len(loads)
    assert pooled.p == pytest.approx(-slope, rel=1e-9)
    assert pooled.a == pytest.approx(math.exp(intercept), rel=1e-9)
    target = BLOCK["fit_target_deployed_fractions"][0]
    assert pooled.load_for(1.0 - target) == pytest.approx(
        ((1.0 - target) / pooled.a) ** (-1.0 / pooled.p), rel=1e-12
    )


def test_ledger_names_the_known_slips(results, ledger):
    slips = {
        "b3-14-eff": "foil-b3-row14",
        "a7-05-eff": "foil-a7-case5-load",
        "b2-14-grams": "foil-b2-grams",
    }
    for pid, eid in slips.items():
        # a slip: the computed value disagrees with the print, and the entry names the row
        assert not results.agrees(pid), pid
        assert results.rows.rows[pid]["ledger"] == eid and pid in ledger[eid]["evidence"], pid
    assert results.rows.rows["a2-19-rc"]["ledger"] == "foil-a2-contraction"
    assert {"foil-gravity", "foil-eq8-factor", "foil-eq13-yield"} <= set(ledger)
    # the garbled B-3 value, written to the printed digits, is the chain's: 14.2 against 44.2
    assert "(written " in ledger["foil-b3-row14"]["evidence"]


def test_source_procedures_turn_rows_into_matches(results, ledger):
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
        assert results.agrees(pid), pid
        assert results.rows.rows[pid]["ledger"] == eid, pid
        assert pid in ledger[eid]["evidence"], pid
    # The exact computations that the findings compare with do not print as the source did.
    assert "over the loaded extension 0.7764" in ledger["foil-a2-contraction"]["evidence"]
    assert "load / width 1.1258" in ledger["foil-a2-effective-load"]["evidence"]


def test_rows_that_stay_explained_carry_their_search(results, ledger):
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
            assert not results.agrees(pid), pid
            assert results.rows.rows[pid]["ledger"] == eid, pid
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


def test_ocr_alignment_search_reproduces_only_what_every_survivor_gives(results):
    tables, tolerance = read_tables(), results.inputs.tolerance
    heights = ocr_alignment_search(
        tables["a3_ocr"], "A-3", "ocr_tokens_m", "height", results.rows, tolerance
    )
    angles = ocr_alignment_search(
        tables["a4_ocr"], "A-4", "ocr_tokens_deg", "angle", results.rows, tolerance
    )
    assert heights["a7-10-height"]["agree"] and heights["a7-11-height"]["agree"]
    assert set(heights["a7-10-height"]["values"].round(6)) == {0.0034, 0.0036}
    # Case 13: three of the four surviving alignments print 31, one 30: undetermined.
    assert angles["a7-13-angle"]["agreeing"] == 3 and not angles["a7-13-angle"]["agree"]
    assert math.isnan(value(results, "a7-13-angle"))
    # Case 14's printed 53 deg is beyond every alignment of the OCR's columns.
    assert max(angles["a7-14-angle"]["values"]) < 53 - BLOCK["fold_angle_accuracy_deg"]


def test_b6_case5_lengths_are_explained_by_the_slips_that_print_as_the_source(results, ledger):
    shown = {pid: PRINTED[pid] for pid in ("b6-05-lavg-in", "b6-05-lavg-m")}
    readings = [Decimal(r) for r in ("12.35", "12.75", "12.50", "12.75")]  # Table B-4, case 5
    # By hand: one reading 0.20 in short gives the mean the prediction names, and it prints as
    # the source's inch and metre values; the readings as printed do not.
    slipped = (sum(readings) - Decimal("0.20")) / 4
    assert not rounds_to_printed(float(sum(readings) / 4), shown["b6-05-lavg-in"])
    assert rounds_to_printed(float(slipped), shown["b6-05-lavg-in"])
    assert rounds_to_printed(float(slipped) * INCH_M, shown["b6-05-lavg-m"])
    for pid, expected in (
        ("b6-05-lavg-in", slipped),
        ("b6-05-lavg-m", slipped * Decimal("0.0254")),
    ):
        row = results.rows.rows[pid]
        spec = presentation.prediction_spec(row["prediction"])
        assert row["ledger"] == "foil-b4-row5"
        kind, (predicted, rel) = parse_prediction(spec)
        assert kind == "equals" and predicted == pytest.approx(float(expected), rel=1e-12)
        # the bound is the gap between the stage's value and the slipped one, rounded up
        gap = abs(row["reproduced"] - predicted) / predicted
        assert gap <= rel < gap * 1.01
        assert check_prediction(spec, row["reproduced"], shown[pid])[0]
        # negative control: a reproduced value moved by a tenth of the gap no longer meets it
        moved = row["reproduced"] + 0.1 * (row["reproduced"] - predicted)
        assert not check_prediction(spec, moved, shown[pid])[0]
    evidence = ledger["foil-b4-row5"]["evidence"]
    assert "L3 12.50 read 12.30: 12.5375" in evidence
    assert "rules out adjacent digits transposed, L2 12.75 read 12.57" in evidence
    assert "Table B-2 rolled-flat average prints the same digits" in evidence


def test_the_files_the_scorecard_reads(results, tmp_path):
    """reproduced.csv and ledger.json through the one recorder: every value as computed, every
    cited entry written, every prediction met by its row (the scorecard's check), every note
    rendered from paper/notes/foil.yaml."""
    recorder = Recorder(PUBLISHED)
    presentation.record(recorder, results, NOTE_TEMPLATES, LEDGER_TEMPLATES)
    recorder.write(tmp_path / "reproduced.csv", tmp_path / "ledger.json")
    written = pd.read_csv(tmp_path / "reproduced.csv", dtype=str, keep_default_na=False)
    entries = {e["id"]: e for e in json.loads((tmp_path / "ledger.json").read_text())}
    assert set(written["id"]) == set(PRINTED)
    predicted = 0
    for row in written.to_dict("records"):
        ours = value(results, row["id"])
        if math.isfinite(ours):
            assert float(row["reproduced"]) == pytest.approx(ours, rel=1e-9), row["id"]
        if row["ledger"]:
            assert row["ledger"] in entries, row["id"]
        if row["ledger"] and not results.agrees(row["id"]):
            # a disagreeing row is explained only while its entry's prediction holds
            predicted += 1
            assert check_prediction(row["prediction"], ours, PRINTED[row["id"]])[0], row["id"]
    assert predicted > 20
    notes = dict(zip(written["id"], written["note"], strict=True))
    assert notes["b2-orig-lavg"] == "half diagonal of the square"
    assert notes["a7-13-angle"].startswith("the 4 OCR alignments")
    for entry in entries.values():
        assert all(entry[field].strip() for field in entry), entry["id"]
        assert "{{" not in json.dumps(entry) and "{%" not in json.dumps(entry)


def test_a_template_naming_a_fact_the_study_did_not_compute_fails(results):
    broken = {**LEDGER_TEMPLATES}
    broken["foil-gravity"] = {**broken["foil-gravity"], "finding": "g = {{ scan.nowhere }}"}
    with pytest.raises(ledger_text.TemplateError, match=r"foil-gravity\.finding"):
        presentation.ledger_entries(broken, results)


def test_standard_gravity_leaves_rows_unexplained():
    """The scoring can fail: with g = 9.80665 load rows disagree that no ledger entry covers."""
    changed = run({**BLOCK, "gravity_m_per_s2": STANDARD_G})
    open_rows = [
        pid
        for pid, row in changed.rows.rows.items()
        if not changed.agrees(pid) and not row["ledger"]
    ]
    assert any(pid.startswith("a9-") for pid in open_rows)


@pytest.mark.parametrize(
    ("key", "pid"),
    [("a2_contraction_over_reference_cases", "a2-19-rc"), ("b3_garbled_cases", "b6-04-eff")],
)
def test_without_the_source_procedure_the_row_is_left_unexplained(key, pid):
    """The scoring can fail: drop a source procedure and its row disagrees with no entry."""
    changed = run({**BLOCK, key: []})
    assert not changed.agrees(pid)
    assert not changed.rows.rows[pid]["ledger"]


def test_a_perturbed_b4_reading_leaves_case5_unexplained():
    # Case 5's L3 read 12.58 instead of 12.50: no single slip of the averaging prints as B-6.
    b4 = read_tables()["b4"].copy()
    where = (b4["load_case"] == "5") & (b4["center_to_corner_length_in"] == "12.50")
    assert where.sum() == 1
    b4.loc[where, "center_to_corner_length_in"] = "12.58"
    changed = run(b4=b4)
    for pid in ("b6-05-lavg-in", "b6-05-lavg-m"):
        assert not changed.agrees(pid), pid
        assert changed.rows.rows[pid]["ledger"] == "", pid
    assert "foil-b4-row5" not in {found.id for found in changed.findings}


def test_settings_refuse_a_block_with_a_missing_or_unknown_key():
    with pytest.raises(ValueError, match="gravity_m_per_s2"):
        study.build_inputs(
            {k: v for k, v in BLOCK.items() if k != "gravity_m_per_s2"}, read_tables(), PUBLISHED
        )
    assert dataclasses.asdict(study.build_inputs(BLOCK, read_tables(), PUBLISHED).settings)


def test_macros_and_headline_from_the_results(results):
    """The counts the section quotes, recounted from the rows with the scorer's digit rule, and
    the headline's target loads from the fitted law's closed form N = (u / a)^(-1/p)."""
    tolerance = results.inputs.tolerance
    agree = 0
    for pid, row in results.rows.rows.items():
        ours = row["reproduced"]
        if math.isfinite(ours) and (
            rounds_to_printed(ours, PRINTED[pid])
            or (pid in tolerance and abs(ours / printed(pid) - 1.0) <= tolerance[pid])
        ):
            agree += 1
    macros = presentation.macros(results)
    assert macros["Rows"] == len(PRINTED)
    assert macros["RowsAgree"] == agree
    assert macros["RowsOpen"] == 0  # every disagreement is explained
    assert macros["RowsAgree"] + macros["RowsExplained"] == len(PRINTED)
    headline = presentation.headline(results)
    headline_law = headline["law"]
    for fraction in BLOCK["fit_target_deployed_fractions"]:
        target = headline["targets"][f"{100 * fraction:g}"]
        expected = ((1.0 - fraction) / headline_law["a"]) ** (-1.0 / headline_law["p"])
        assert target["load_n_per_m"] == pytest.approx(expected, rel=1e-12)
        low, high = target["interval"]
        assert low < target["load_n_per_m"] < high
    assert headline["eq10_over_direct_rms"] == pytest.approx(math.sqrt(2.0), rel=1e-8)
    # Eq 8's dw is twice the derivative of Eq 6: the factor the prose quotes
    assert macros["EqEightFactor"] == "2"
    assert float(macros["TailClosePct"]) == pytest.approx(100 * BLOCK["tail_close_relative_1"])
    low, high = headline["gravity_interval_m_per_s2"]
    assert low <= BLOCK["gravity_m_per_s2"] <= high
