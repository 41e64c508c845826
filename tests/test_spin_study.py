"""The spin study (studies.spin) at the shipped inputs, its searches over Appendix B's printed
columns, its presentation's scored rows, ledger and notes, and the stability study."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from lss import spin as sp
from lss.units import to_si
from pipeline import ledger_text
from pipeline.configcheck import load_config_file
from pipeline.record import Recorder
from pipeline.scoring import check_prediction, relative_error, rounds_to_printed
from presentation import spin as presentation
from studies import spin as study
from tests.published import published

ROOT = Path(__file__).resolve().parents[1]
PUB = published("spin")
PRINTED = {key: row["published"] for key, row in PUB.items()}
CONFIG = load_config_file(ROOT / "config" / "config.yaml")
BLOCK = CONFIG["spin"]
SIZING = CONFIG["sizing"]
LEDGER = ROOT / "paper/ledger/spin.yaml"
NOTES = ROOT / "paper/notes/spin.yaml"


def inputs_with(printed=PRINTED, **changes):
    return dataclasses.replace(study.build_inputs(BLOCK, SIZING, printed), **changes)


@pytest.fixture(scope="module")
def results():
    return study.run(study.build_inputs(BLOCK, SIZING, PRINTED))


def rendered(results, facts=None):
    facts = {**(results.facts if facts is None else facts), "printed": PRINTED}
    return ledger_text.ledger_entries(LEDGER, facts), ledger_text.notes(NOTES, facts)


def test_every_published_id_is_scored_once(results):
    ids = [row["id"] for row in results.scored]
    assert len(ids) == len(set(ids))
    assert set(ids) == set(PUB)


def test_rows_without_a_ledger_entry_match_their_print(results):
    for row in results.scored:
        if row["ledger"]:
            continue
        printed, tolerance = PUB[row["id"]]["published"], PUB[row["id"]]["tol"]
        within = tolerance is not None and (
            relative_error(row["reproduced"], PUB[row["id"]]["value"]) <= tolerance
        )
        assert rounds_to_printed(row["reproduced"], printed) or within, row


def test_explained_rows_meet_their_prediction_and_a_moved_value_does_not(results):
    explained = [row for row in results.scored if row["ledger"]]
    assert {row["ledger"] for row in explained} <= set(results.recorded_ledger)
    for row in explained:
        spec = presentation.prediction_spec(row["prediction"], row["reproduced"])
        assert check_prediction(spec, row["reproduced"], PUB[row["id"]]["published"])[0], row
        # negative control: a value half again as large leaves the recomputed procedure; one ten
        # times larger leaves the span of ratios the model entry searched (about 1e4 to 7e4)
        factor = 1.5 if row["prediction"][0] == "equals" else 10.0
        moved = factor * row["reproduced"]
        assert not check_prediction(spec, moved, PUB[row["id"]]["published"])[0], row


def test_sizing_search_singles_out_the_clamped_coefficient_times_delta(results):
    by_name = {row["variant"]: row for row in results.variants}
    best = by_name["clamped A.15, delta"]
    # Appendix B prints 4-5 digits: the identified variant is within a few parts in 1e4
    assert best["radius_max_abs_rel_err"] < 1e-3
    assert best["mass_max_abs_rel_err"] < 1e-3
    for name, row in by_name.items():
        if name != "clamped A.15, delta":
            assert max(row["radius_max_abs_rel_err"], row["mass_max_abs_rel_err"]) > 1e-2, name
    assert results.facts["mass_no_elements"] > 0.1
    assert results.facts["mass_no_joints"] > 0.1


def test_step_search_finds_the_one_row_not_cut_to_whole_seconds(results):
    per = BLOCK["steps_per_spin_period"]
    rates = np.array(BLOCK["spin_rates_rev_per_hr"], dtype=float)
    # independent: the period / 40 from the rate in rev/hr, cut to seconds, against each print
    floor = np.floor(3600.0 / rates / per)
    printed = np.array([PUB[f"b-dt-{r:g}"]["value"] for r in rates])
    expected = [f"{r:g}" for r, f, p in zip(rates, floor, printed, strict=True) if f != p]
    assert [m["key"] for m in results.facts["step_mismatch"]] == expected == ["13"]
    rules = {r["rule"]: r["rates"] for r in results.facts["step_rules"]}
    assert rules["floor"] == ["13"]
    assert all(rules[rule] for rule in rules), "no single rounding rule gives the whole column"


def test_inertia_search_finds_the_transposed_row_and_not_a_corrected_one(results):
    (broken,) = results.facts["ixx_broken"]
    assert broken["key"] == "11"
    assert f"{broken['swapped']:.3f}" == f"{broken['rule']:.3f}"
    assert sorted(broken["printed"]) == sorted(f"{broken['swapped']:.3f}")
    ixx_row = next(row for row in results.scored if row["id"] == "b-ixx-11")
    assert ixx_row["ledger"] == study.LEDGER_IXX
    # negative control: the same rule printed without the transposition breaks no row
    corrected = {**PRINTED, "b-ixx-11": f"{broken['rule']:.3f}"}
    model = sp.rigid_model_inputs(
        study.spin_rad_s(inputs_with(corrected)),
        inputs_with(corrected).basis,
        BLOCK["appendix_b_segment_length_m"],
        BLOCK["appendix_b_mass_ratio_mode"],
        SIZING["joint_mass_fraction_1"],
    )
    search = study.inertia_search(inputs_with(corrected), model)
    assert search.broken == [] and search.transposed == {}


def test_precession_rises_are_found_and_a_monotone_column_records_no_entry(results):
    assert results.facts["rises"] == [
        {
            "from_key": "9",
            "to_key": "10",
            "from_deg": PUB["b-precess-9"]["value"],
            "to_deg": PUB["b-precess-10"]["value"],
        }
    ]
    assert study.LEDGER_NONMONOTONE in results.recorded_ledger
    falling = [3.0, 2.0, 1.0]
    assert study.nonmonotone_rises(["1", "2", "3"], falling) == []


def test_selection_on_the_published_column(results):
    weekly = 7 * PUB["b-precess-12"]["value"]
    budget = BLOCK["pointing_requirement_deg"] / (1 + BLOCK["other_sources_allowance_1"])
    assert results.budget_deg_per_week == pytest.approx(budget, rel=1e-15)
    assert results.selection.spin_rate_rev_per_hr == PUB["selected-rate"]["value"]
    assert results.selection.weekly_precession_deg == pytest.approx(weekly, rel=1e-15)
    assert results.tolerated_1 == pytest.approx(budget / weekly - 1, rel=1e-12)
    # the 0.80 reading of the budget moves the choice up one rate
    assert results.subtract_rate_rev_per_hr == 13.0
    interface = presentation.selection_interface(results)
    assert interface["spin_rate_rad_s"] == pytest.approx(
        to_si(12.0, "revolution / hour", "radian / second"), rel=1e-15
    )


def test_model_is_far_below_appendix_b_and_the_aliasing_minimum_is_zero(results):
    chosen = results.chosen
    assert results.facts["ratio_min"] > BLOCK["precession_model_gap_factor_min_1"]
    # the analytic constant-torque tilt agrees with the integration to a few per cent
    assert results.analytic_daily_deg[chosen] == pytest.approx(
        results.model_daily_deg[chosen], rel=0.05
    )
    exact = results.solar_torque_n_m[chosen]
    assert results.aliasing.sampled_norm_n_m.min() < study.SAMPLED_ZERO_SHARE * exact
    assert results.sampled_min_n_m == 0.0
    assert presentation.macros(results)["SampledMin"] == 0.0


def test_ledger_and_notes_render_from_the_facts_and_record(results, tmp_path):
    entries, notes = rendered(results)
    evidence = entries[study.LEDGER_MODEL]["evidence"]
    assert evidence.startswith(f"At {results.selection.spin_rate_rev_per_hr:g} rev/hr ")
    assert "over 64 start phases" in evidence
    assert "  " not in evidence and not evidence.endswith(" ")
    step = entries[study.LEDGER_STEP]["evidence"]
    assert "floor: 13; ceil:" in step and step.endswith("printed 7 s")
    assert "(with two digits swapped: 4.196)" in entries[study.LEDGER_IXX]["evidence"]
    assert entries[study.LEDGER_NONMONOTONE]["evidence"].endswith("9 -> 10: 0.155 -> 0.161 deg")
    assert notes["b-mass"] == "3 x 1.15 x (tube + elements)"
    assert notes["margin-pct"].endswith("(against 1 deg, not the 0.83 budget)")
    recorder = Recorder(PUB.values())
    presentation.record(recorder, results, notes, entries)
    recorder.write(tmp_path / "reproduced.csv", tmp_path / "ledger.json")
    written = (tmp_path / "reproduced.csv").read_text()
    assert "b-dt-13,7,spin-appendix-b-step," not in written  # the floor, 6, is reproduced
    assert "b-dt-13,6,spin-appendix-b-step,equals:7:" in written


def test_a_missing_fact_stops_the_ledger(results):
    facts = {key: value for key, value in results.facts.items() if key != "median_lever"}
    with pytest.raises(ledger_text.TemplateError, match="median_lever"):
        rendered(results, facts)


def test_a_stale_note_is_refused(results):
    entries, notes = rendered(results)
    with pytest.raises(ValueError, match="not scored"):
        presentation.record(Recorder(PUB.values()), results, {**notes, "b-nothing": "x"}, entries)


def test_figure_labels_follow_the_configured_surfaces(results):
    labels = presentation.figure_labels(results)
    assert labels["model"] == "model, closed cylinders"
    other = dataclasses.replace(results, closed_ends=False)
    assert presentation.figure_labels(other)["model"] == "model, lateral surfaces only"


def test_stability_by_hand():
    members = {"stick": {"length_m": 6.0, "count": 3, "mass_per_length_kg_per_m": 2.0}}
    sizing = {"radius_m": 2.0, "stick_length_m": 6.0, "joint_mass_fraction_1": 0.5}
    inputs = study.build_stability_inputs(sizing, members, {"spin_rate_rev_per_hr": 12.0})
    results = study.stability(inputs)
    parts = {row["part"]: row for row in results.parts}
    assert parts["stick"]["mass_kg"] == 36.0
    # the joint allowance: half the three sticks' mass, at the layout's 15 hinges
    assert parts["joints"]["mass_kg"] == 18.0 and parts["joints"]["count"] == 15
    assert parts["stick"]["izz_kg_m2"] == pytest.approx(144.0, rel=1e-14)
    assert parts["joints"]["izz_kg_m2"] == pytest.approx(72.0, rel=1e-14)
    total = results.total_izz_kg_m2
    assert total == pytest.approx(216.0, rel=1e-14)
    assert results.ratio_x == pytest.approx(total / results.total_ixx_kg_m2, rel=1e-14)
    frame = presentation.stability_frame(results)
    assert list(frame["part"]) == ["stick", "joints", "total"]
    assert frame["mass_kg"].iloc[-1] == 54.0
    assert presentation.stability_macros(results, frame)["MassTotal"] == 54.0


class ReadRecorder(dict):
    """A configuration block that notes every key read from it."""

    def __init__(self, block):
        super().__init__(block)
        self.read = set()

    def __getitem__(self, key):
        self.read.add(key)
        return super().__getitem__(key)

    def get(self, key, default=None):
        self.read.add(key)
        return super().get(key, default)


def test_the_rules_pass_exactly_the_sizing_keys_the_study_reads():
    """studies.spin_keys declares the sizing keys the spin rules pass: a key read but not passed
    would fail the job, one passed but not read would re-run the stage for nothing."""
    from studies.spin_keys import SPIN_SIZING_KEYS, STABILITY_SIZING_KEYS

    sizing = ReadRecorder(SIZING)
    study.build_inputs(BLOCK, sizing, PRINTED)
    assert sizing.read == set(SPIN_SIZING_KEYS)
    layout = ReadRecorder(SIZING)
    study.build_stability_inputs(layout, {"members": {}}, {"spin_rate_rev_per_hr": 12.0})
    assert layout.read == set(STABILITY_SIZING_KEYS)


def test_the_quoted_inputs_and_statements_follow_the_config_and_the_printed_rows(results):
    """The section's configured and printed numbers are the block's and the published rows'."""
    quoted = presentation.input_macros(results)
    assert quoted["SegmentLength"] == BLOCK["appendix_b_segment_length_m"]
    assert quoted["DurationHr"] == pytest.approx(BLOCK["duration_hr"])
    assert quoted["StepsPerPeriod"] == BLOCK["steps_per_spin_period"]
    assert quoted["RateCount"] == len(BLOCK["spin_rates_rev_per_hr"])
    assert quoted["JointPct"] == pytest.approx(100 * SIZING["joint_mass_fraction_1"])
    assert quoted["AllowancePct"] == pytest.approx(100 * BLOCK["other_sources_allowance_1"])
    assert quoted["EpochTime"] == BLOCK["epoch_utc"][11:16]
    assert quoted["EpochDate"].endswith(BLOCK["epoch_utc"][:4])
    assert quoted["PrintedBudget"] == PRINTED["budget-deg-week"]
    assert quoted["PrintedMarginPct"] == PRINTED["margin-pct"]
    assert quoted["PrintedInertiaRatio"] == PRINTED["inertia-ratio"]
    # the rows the section names are those whose printed entries the search finds broken
    assert f"b-ixx-{quoted['IxxRate']}" in PRINTED
    assert [row["key"] for row in results.facts["step_mismatch"]] == [quoted["StepMismatchRates"]]
