"""The phase study (studies.phase) at the shipped inputs, its search over Table I's half-power
formulations, and its presentation's scored rows, macros, ledger and notes."""

import dataclasses
import math
from pathlib import Path

import pytest

from lss import phase_study as ps
from pipeline import ledger_text
from pipeline.configcheck import load_config_file
from pipeline.record import Recorder
from pipeline.scoring import rounds_to_printed, satisfies_bound
from presentation import phase as presentation
from studies import phase as study
from tests.published import published

ROOT = Path(__file__).resolve().parents[1]
PUB = published("phase")
PRINTED = {key: row["published"] for key, row in PUB.items()}
BLOCK = load_config_file(ROOT / "config" / "config.yaml")["phase"]


@pytest.fixture(scope="module")
def results():
    return study.run(study.build_inputs(BLOCK, PRINTED))


# ------------------------------------------------------------------------------------------
# Inputs
# ------------------------------------------------------------------------------------------
def test_settings_are_typed_from_the_block():
    settings = study.settings_from_block(BLOCK)
    assert settings.expansion_rms_rad == tuple(BLOCK["expansion_rms_rad"])
    assert isinstance(settings.table_illumination_p, tuple)
    shape = settings.cases["quadratic_quadratic"]
    assert isinstance(shape, ps.CaseShape)
    assert (shape.illumination_p, shape.radial_power, shape.azimuthal_order) == (1, 2, 2)
    # the requirement limits are the requirement study's alone
    assert not hasattr(settings, "requirement_sidelobe_db")
    limits = study.limits_from_block(BLOCK)
    assert limits.gain_loss_db == tuple(BLOCK["requirement_gain_loss_db"])
    assert limits.sidelobe_db == BLOCK["requirement_sidelobe_db"]


def test_a_missing_key_is_refused():
    block = {key: value for key, value in BLOCK.items() if key != "radial_nodes"}
    with pytest.raises(KeyError, match="radial_nodes"):
        study.settings_from_block(block)


def test_the_printed_widths_are_those_of_the_configured_tapers():
    inputs = study.build_inputs({**BLOCK, "table_illumination_p": [0, 2]}, PRINTED)
    assert inputs.printed_widths == {0: PRINTED["t1-hpw-p0"], 2: PRINTED["t1-hpw-p2"]}


# ------------------------------------------------------------------------------------------
# The search over Table I's half-power formulations
# ------------------------------------------------------------------------------------------
def test_truncation_against_rounding():
    assert study.truncates_to_printed(1.02899, "1.02")
    assert not rounds_to_printed(1.02899, "1.02")
    assert not study.truncates_to_printed(1.01999, "1.02")
    assert study.truncates_to_printed(1.3, "1.30")


def _rows(widths_by_formulation):
    return [
        {"formulation": name, "p": p, "width_lambda_over_d": width}
        for name, widths in widths_by_formulation.items()
        for p, width in widths.items()
    ]


def test_a_formulation_that_gives_the_whole_column_leaves_nothing_to_explain():
    """Negative control: with a formulation that reproduces every printed width, the uniform
    row is not explained as a cut-off digit, however its exact width cuts off."""
    printed = {0: "1.02", 1: "1.27"}
    rows = _rows(
        {
            study.EXACT_HALF_POWER: {0: 1.02899, 1: 1.2697},
            "other": {0: 1.0201, 1: 1.2702},
        }
    )
    search = study.width_search(rows, printed, 1.02899)
    whole = [(o["formulation"], o["rule"]) for o in search.whole_column]
    assert whole == [("other", "rounded"), ("other", "truncated")]
    assert search.uniform_truncated and not search.uniform_explained


def test_the_uniform_row_is_explained_only_by_a_cut_off_digit():
    printed = {0: "1.02", 1: "1.27"}
    rows = _rows({study.EXACT_HALF_POWER: {0: 1.02899, 1: 1.2697}})
    search = study.width_search(rows, printed, 1.02899)
    hits = {(o["formulation"], o["rule"]): o["hits"] for o in search.outcomes}
    assert hits[(study.EXACT_HALF_POWER, "rounded")] == [1]
    assert hits[(study.EXACT_HALF_POWER, "truncated")] == [0]
    assert search.exact_cut_misses == [1]
    assert search.uniform_explained
    # a width that rounds to the print and cuts off below it is no cut-off digit
    assert not study.width_search(rows, printed, 1.0199).uniform_explained


def test_the_shipped_search_explains_the_uniform_width(results):
    search = results.width_search
    assert search.printed_p == [0, 1, 2, 3, 4]
    assert len({o["formulation"] for o in search.outcomes}) == 4
    assert search.whole_column == []
    width = results.uniform["half_power_width_lambda_over_d"]
    assert study.truncates_to_printed(width, PRINTED["t1-hpw-p0"])
    assert not rounds_to_printed(width, PRINTED["t1-hpw-p0"])
    assert search.uniform_explained


# ------------------------------------------------------------------------------------------
# The results at the shipped inputs
# ------------------------------------------------------------------------------------------
def test_surface_phases_follow_the_path_factor(results):
    factor = BLOCK["surface_path_factor"]
    fine, coarse = BLOCK["surface_rms_over_wavelength"]
    assert results.phase50 == pytest.approx(2 * math.pi * factor * fine, rel=1e-12)
    assert results.phase16 == pytest.approx(2 * math.pi * factor * coarse, rel=1e-12)
    assert results.ruze50 == pytest.approx(math.exp(-(results.phase50**2)), rel=1e-12)


def test_the_worst_overall_error_is_the_largest_increment_but_the_scallop(results):
    overall = results.overall50
    others = {k: v for k, v in overall.items() if k not in ("scallop", results.worst_overall)}
    assert all(overall[results.worst_overall] >= v for v in others.values())
    assert overall["scallop"] < 0  # the scallop error lowers the first side lobe


def test_round_off_is_snapped_to_zero(results):
    # the element sum and the closed form of the checkerboard agree to round-off
    assert results.array_checks["checkerboard_max_abs_difference"] == 0.0
    # exact integration gives a power: never below zero once round-off is snapped
    assert min(r["gain"] for r in results.patterns if r["method"] == "direct") >= 0.0


def test_every_scored_row_meets_its_printed_value(results):
    rows = presentation.scored_values(results)
    assert {key for key, *_ in rows} == set(PUB)
    for key, value, ledger, _ in rows:
        printed, tolerance = PUB[key]["published"], PUB[key]["tol"]
        if ledger:
            continue
        if printed.startswith((">", "<")):
            assert satisfies_bound(value, printed), key
        elif tolerance is not None:
            assert abs(value / PUB[key]["value"] - 1) <= tolerance, key
        else:
            assert rounds_to_printed(value, printed), (key, value)
    explained = {key: (ledger, prediction) for key, _, ledger, prediction in rows if ledger}
    assert explained == {
        "t1-hpw-p0": ("phase-table1-hpw-p0", "truncated"),
        "s6-loss-lambda50": ("phase-surface-to-phase", "digits:0.5"),
    }


def test_the_uniform_row_names_no_entry_when_a_formulation_gives_the_column(results):
    whole = [{"formulation": "level", "rule": "rounded", "hits": [0, 1, 2, 3, 4]}]
    search = dataclasses.replace(results.width_search, whole_column=whole, uniform_explained=False)
    rows = presentation.scored_values(dataclasses.replace(results, width_search=search))
    assert next(r for r in rows if r[0] == "t1-hpw-p0")[2:] == ("", "")


def test_caption_macros_follow_the_configuration(results):
    macros = presentation.macros(results)
    fine, coarse = BLOCK["surface_rms_over_wavelength"]
    assert float(macros["SurfaceFineN"]) == pytest.approx(1 / fine)
    assert float(macros["SurfaceCoarseN"]) == pytest.approx(1 / coarse)
    assert (
        float(macros["SphericalDiameterWavelengths"])
        == (BLOCK["spherical_diameter_over_wavelength"])
    )
    assert float(macros["RuzeWideAngleU"]) == BLOCK["ruze_wide_angle_u"]
    assert macros["PrintedHpwPzero"] == PRINTED["t1-hpw-p0"]


def test_requirement_macros_invert_the_table():
    import pandas as pd

    frame = pd.DataFrame(
        [
            {"case": "linear_uniform", "loss_0.5_db": 0.02, "sidelobe": 0.004},
            {"case": "spherical", "loss_0.5_db": 0.025, "sidelobe": 0.008},
            {"case": "random", "loss_0.5_db": 0.0125, "sidelobe": 0.01},
        ]
    )
    limits = ps.RequirementLimits(gain_loss_db=(0.5,), sidelobe_db=30.0)
    macros = presentation.requirements_macros(frame, limits)
    assert macros["RequireSideLinear"] == pytest.approx(250.0)
    assert macros["RequireLossMax"] == pytest.approx(80.0)
    assert macros["RequireLossMin"] == pytest.approx(40.0)
    assert presentation.requirements_view(frame)["sidelobe"].tolist() == pytest.approx(
        [250.0, 125.0, 100.0]
    )


# ------------------------------------------------------------------------------------------
# Words from the facts
# ------------------------------------------------------------------------------------------
def test_ledger_and_notes_render_from_the_facts_and_record(results, tmp_path):
    facts = {**results.facts, "printed": PRINTED}
    entries = ledger_text.ledger_entries(ROOT / "paper/ledger/phase.yaml", facts)
    notes = ledger_text.notes(ROOT / "paper/notes/phase.yaml", facts)
    assert (
        f"lambda/50 -> {results.phase50:.4f} rad" in entries["phase-surface-to-phase"]["evidence"]
    )
    assert "miss p = 1)" in entries["phase-table1-hpw-p0"]["finding"]
    assert entries["phase-table1-hpw-p0"]["evidence"].count("; ") == 7  # 4 formulations x 2
    assert f"({results.worst_overall});" in notes["s6-sl-overall-lambda50"]
    assert "(decrease)" in notes["s6-sl-overall-lambda50"]  # the scallop error's
    assert set(notes) <= set(PUB)
    recorder = Recorder(PUB.values())
    presentation.record(recorder, results, notes, entries)
    recorder.write(tmp_path / "reproduced.csv", tmp_path / "ledger.json")


def test_the_entry_names_a_formulation_that_gives_the_whole_column(results):
    whole = [{"formulation": "level", "rule": "rounded", "hits": [0, 1, 2, 3, 4]}]
    search = dataclasses.replace(results.width_search, whole_column=whole)
    facts = {**results.facts, "width_search": search, "printed": PRINTED}
    finding = ledger_text.ledger_entries(ROOT / "paper/ledger/phase.yaml", facts)[
        "phase-table1-hpw-p0"
    ]["finding"]
    level = BLOCK["hpw_search_level_db"]
    assert f"; {level:g} dB below the peak (rounded) would give the whole printed column" in (
        finding
    )
    assert "cut-off last digit" not in finding


def test_a_missing_fact_stops_the_ledger(results):
    facts = {key: value for key, value in results.facts.items() if key != "max_z"}
    facts["printed"] = PRINTED
    with pytest.raises(ledger_text.TemplateError, match="max_z"):
        ledger_text.ledger_entries(ROOT / "paper/ledger/phase.yaml", facts)
