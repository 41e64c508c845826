"""The pointing script's outputs: every published row scored, ledger complete, re-runs exact."""

import copy
import json
import math
import re
import runpy
import types

import pandas as pd
import pytest
import yaml

from pipeline.io import SIGNIFICANT_DIGITS, read_json
from pipeline.scoring import read_published, score
from tests.snakemake_rules import rule_table
from tests.workflow_util import ROOT

# The stage's rules as Snakemake parses them: the chapter's, Chapter 4's, the stability
# appendices' and Appendix F's, each with its outputs (file names under results/pointing/) and
# the configuration keys its `cfg` param passes to its script.
RULE_NAMES = ("pointing", "pointing_control", "pointing_stability", "pointing_feedback")
RULES = {name: rule_table()[name] for name in RULE_NAMES}
OUTPUTS, CONTROL_OUTPUTS, STABILITY_OUTPUTS, FEEDBACK_OUTPUTS = (
    {k: v.removeprefix("results/pointing/") for k, v in RULES[name]["output"].items()}
    for name in RULE_NAMES
)
KEYS = {name: set(RULES[name]["params"]["cfg"]) for name in RULE_NAMES}
# the parts of the chapter that the scorecard joins: (reproduced, ledger) file names
SCORED_PARTS = [
    (part["reproduced"], part["ledger"]) for part in (OUTPUTS, CONTROL_OUTPUTS, STABILITY_OUTPUTS)
]
_CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
CFG = _CONFIG["pointing"]
# the chapter's rule also passes the shared physical constants
CONSTANTS = _CONFIG["constants"]
PUBLISHED = ROOT / "workflow" / "resources" / "published" / "pointing.csv"


class Namespace(dict):
    __getattr__ = dict.__getitem__


def templates(rule):
    """The ledger and notes templates a rule reads (paper/ledger/, paper/notes/)."""
    paths = {
        "ledger_text": ROOT / "paper" / "ledger" / f"{rule}.yaml",
        "notes_text": ROOT / "paper" / "notes" / f"{rule}.yaml",
    }
    return {name: str(path) for name, path in paths.items() if path.exists()}


def run(cfg, out):
    """The chapter's rule, Chapter 4's and the stability appendices', each script given only the
    keys its rule passes it (a key read elsewhere fails here)."""
    fake = types.SimpleNamespace(
        params=Namespace(
            cfg={k: v for k, v in cfg.items() if k in KEYS["pointing"]}, constants=CONSTANTS
        ),
        input=Namespace(
            published=str(PUBLISHED),
            atmosphere=str(ROOT / "workflow" / "resources" / "pointing" / "ussa1976_density.csv"),
            atmosphere_fit=str(
                ROOT / "workflow" / "resources" / "pointing" / "ussa1976_density_fit.csv"
            ),
            **templates("pointing"),
        ),
        output=Namespace({k: str(out / v) for k, v in OUTPUTS.items()}),
    )
    runpy.run_path(
        str(ROOT / "workflow" / "scripts" / "pointing.py"),
        init_globals={"snakemake": fake},
        run_name="__main__",
    )
    for name, outputs in (
        ("pointing_control", CONTROL_OUTPUTS),
        ("pointing_stability", STABILITY_OUTPUTS),
    ):
        fake = types.SimpleNamespace(
            params=Namespace(cfg={k: v for k, v in cfg.items() if k in KEYS[name]}),
            input=Namespace(published=str(PUBLISHED), **templates(name)),
            output=Namespace({k: str(out / v) for k, v in outputs.items()}),
        )
        script = ROOT / "workflow" / "scripts" / f"{name}.py"
        runpy.run_path(str(script), init_globals={"snakemake": fake}, run_name="__main__")
    return out


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    return run(CFG, tmp_path_factory.mktemp("pointing"))


@pytest.fixture(scope="module")
def feedback_outputs(tmp_path_factory):
    out = tmp_path_factory.mktemp("pointing_feedback")
    cfg = {k: v for k, v in CFG.items() if k in KEYS["pointing_feedback"]}
    fake = types.SimpleNamespace(
        params=Namespace(cfg=cfg),
        input=Namespace(templates("pointing_feedback")),
        output=Namespace({k: str(out / v) for k, v in FEEDBACK_OUTPUTS.items()}),
    )
    script = ROOT / "workflow" / "scripts" / "pointing_feedback.py"
    runpy.run_path(str(script), init_globals={"snakemake": fake}, run_name="pointing_feedback")
    return out


def test_the_feedback_study_writes_its_table_and_ledger_entries(feedback_outputs, outputs):
    assert set(FEEDBACK_OUTPUTS) == {"feedback", "feedback_tex", "macros", "ledger"}
    for name in FEEDBACK_OUTPUTS.values():
        assert (feedback_outputs / name).stat().st_size > 0, name
    ledger = read_json(feedback_outputs / FEEDBACK_OUTPUTS["ledger"])
    assert [e["id"] for e in ledger] == ["pointing-feedback", "pointing-feedback-mode"]
    for entry in ledger:
        assert all(entry[k].strip() for k in ("topic", "source_says", "finding", "evidence"))
    table = pd.read_csv(feedback_outputs / "feedback.csv")
    # one row per damping, plus one per damping and roll-off; Eq F-7 exact where no roll-off
    damping, rolloffs = CFG["feedback_damping_1"], CFG["feedback_rolloffs_rad_per_s"]
    assert len(table) == len(damping) * (1 + len(rolloffs))
    bare = table[~table.w1.map(math.isfinite)]
    assert bare.a_min.to_numpy() == pytest.approx(bare.f7.to_numpy(), rel=1e-9, abs=0.0)
    # the chapter's ledger no longer holds the feedback entries: ids stay unique in the stage
    chapter = {e["id"] for e in read_json(outputs / "ledger.json")}
    assert chapter and not {e["id"] for e in ledger} & chapter


def test_each_rule_passes_its_own_keys_and_every_key_reaches_a_rule():
    """The keys each rule's `cfg` param carries, as Snakemake evaluates them: Appendix F's
    feedback_* keys go to its rule alone, every other rule gets none of them, and every key of
    the block reaches some rule (a key nobody reads could change without effect)."""
    feedback = {k for k in CFG if k.startswith("feedback_")}
    assert feedback and KEYS["pointing_feedback"] == feedback
    for name in ("pointing", "pointing_control", "pointing_stability"):
        assert not KEYS[name] & feedback, name
    assert set().union(*KEYS.values()) == set(CFG)


def card(out):
    """The stage's scorecard rows: the chapter's values and ledger with its parts'."""
    reproduced = pd.concat(
        pd.read_csv(out / rep, dtype={"id": str, "ledger": str, "note": str})
        for rep, _ in SCORED_PARTS
    )
    ledger = [e["id"] for _, led in SCORED_PARTS for e in read_json(out / led)]
    return score(read_published(PUBLISHED), reproduced, ledger, "pointing")


ALL_OUTPUTS = [*OUTPUTS.values(), *CONTROL_OUTPUTS.values(), *STABILITY_OUTPUTS.values()]


HALF_UNIT = 0.5 * 10.0 ** (1 - SIGNIFICANT_DIGITS)  # the tables' digits: half a unit of the last


def test_the_tables_carry_the_scored_values(outputs):
    """Each table repeats, at the writers' digits, the values the scorecard scores, beside the
    printed ones; the pitch-frequency table says which altitudes the exact orbit misses."""
    for name in ALL_OUTPUTS:
        assert (outputs / name).stat().st_size > 0, name
    scored = pd.concat(pd.read_csv(outputs / rep) for rep, _ in SCORED_PARTS).set_index("id")
    pub = read_published(PUBLISHED).set_index("id").published.map(float)

    def same(table_value, key):
        assert table_value == pytest.approx(scored.reproduced[key], rel=HALF_UNIT, abs=0.0), key

    damping = pd.read_csv(outputs / STABILITY_OUTPUTS["damping"])
    assert len(damping) == len(CFG["damping_cases_1"])
    for row in damping.itertuples():
        tag = f"a{row.alpha:g}_l{f'{row.harness_ratio:.2f}'.replace('0.', '')}"
        for i in (1, 2):
            same(getattr(row, f"ad{i}"), f"appE_ad{i}_{tag}")
            assert getattr(row, f"ad{i}_printed") == pub[f"appE_ad{i}_{tag}"]
            # the energy form of Eq E-13 to E-17 gives Eq E-18's value
            energy = getattr(row, f"ad{i}_energy")
            assert energy == pytest.approx(getattr(row, f"ad{i}"), rel=2 * HALF_UNIT, abs=0.0)
    omega = pd.read_csv(outputs / OUTPUTS["omega"])
    for row in omega.itertuples():
        key = "s51_omega2_geo" if row.synchronous else f"s51_omega2_{row.altitude_km:g}"
        same(row.omega2_e6, key)
        assert row.printed == pub[key]
    assert omega.rounds.all()
    assert set(omega.altitude_km[~omega.exact_rounds]) == {500, 2000}
    thermal = pd.read_csv(outputs / OUTPUTS["thermal"])
    for row in thermal.itertuples():
        same(row.sphere, f"appA_ratio_{f'{row.f_over_d:.1f}'.replace('.', '')}")


@pytest.mark.parametrize(
    ("rule", "own_key", "not_read_by"),
    [
        # Chapter 4's mission length and wheels: its rule alone
        ("pointing_control", "mission_years", ("pointing", "pointing_stability")),
        ("pointing_control", "wheel_stress_pa", ("pointing", "pointing_stability")),
        # the appendices' Mathieu parameter: theirs alone
        ("pointing_stability", "mathieu_epsilon_1", ("pointing", "pointing_control")),
        # the orbit is the chapter's and Chapter 4's, not the stability appendices'
        ("pointing", "earth_radius_m", ("pointing_stability",)),
    ],
)
def test_a_studys_keys_reach_its_rule_and_not_the_others(rule, own_key, not_read_by):
    """What lets a changed key re-run one study and not the chapter (the dry runs of
    tests/test_workflow.py check the re-runs themselves)."""
    assert own_key in KEYS[rule]
    for other in not_read_by:
        assert own_key not in KEYS[other], other


def test_each_study_writes_its_own_files_and_the_section_inputs_its_tables():
    names = [set(o.values()) for o in (OUTPUTS, CONTROL_OUTPUTS, STABILITY_OUTPUTS)]
    names.append(set(FEEDBACK_OUTPUTS.values()))
    assert sum(map(len, names)) == len(set.union(*names))
    assert set(CONTROL_OUTPUTS) == {"reproduced", "ledger", "macros"}
    assert set(FEEDBACK_OUTPUTS) == {"feedback", "feedback_tex", "macros", "ledger"}
    section = (ROOT / "paper" / "sections" / "pointing.tex").read_text()
    # every table a rule writes is typeset, and the sub-studies' macros are read, by the section
    wanted = [CONTROL_OUTPUTS["macros"], STABILITY_OUTPUTS["macros"]]
    for outputs in (OUTPUTS, CONTROL_OUTPUTS, STABILITY_OUTPUTS, FEEDBACK_OUTPUTS):
        wanted += [path for name, path in outputs.items() if name.endswith("_tex")]
    for path in wanted:
        assert "\\input{results/pointing/" + path + "}" in section, path


def test_the_stability_appendices_score_their_own_rows(outputs):
    stability = pd.read_csv(outputs / STABILITY_OUTPUTS["reproduced"])
    others = pd.concat(
        pd.read_csv(outputs / part["reproduced"]) for part in (OUTPUTS, CONTROL_OUTPUTS)
    )
    assert {"s51_mathieu_band2_low", "appE_p1_05", "appE_ad2_a10_l50", "s54_amp_2omega"} <= set(
        stability.id
    )
    assert not set(stability.id) & set(others.id)
    ledger = {e["id"] for e in read_json(outputs / STABILITY_OUTPUTS["ledger"])}
    assert ledger == {
        "pointing-mathieu",
        "pointing-debra-delp",
        "pointing-participation",
        "pointing-random-response",
        "pointing-damping",
        "pointing-amp2",
    }
    headline = read_json(outputs / STABILITY_OUTPUTS["headline"])
    band = stability.set_index("id").reproduced
    expected = [band["s51_mathieu_band2_low"], band["s51_mathieu_band2_high"]]
    # the headline carries the policy's digits: half a unit of the last one
    half_unit = 0.5 * 10.0 ** (1 - SIGNIFICANT_DIGITS)
    assert headline["mathieu_band2"] == pytest.approx(expected, rel=half_unit)


def test_chapter_4_scores_its_own_rows(outputs):
    """Its values and ledger entries are in its files, and not in the chapter's."""
    control = pd.read_csv(outputs / CONTROL_OUTPUTS["reproduced"])
    chapter = pd.read_csv(outputs / OUTPUTS["reproduced"])
    assert {"s41_mission_s", "eq12_example", "eq32_yaw", "eq43_coefficient"} <= set(control.id)
    assert not set(control.id) & set(chapter.id)
    ledger = {e["id"] for e in read_json(outputs / CONTROL_OUTPUTS["ledger"])}
    assert ledger == {"pointing-eq12", "pointing-eq19", "pointing-eq32"}
    mission = CFG["mission_years"] * CFG["year_s"]
    assert control.set_index("id").reproduced["s41_mission_s"] == pytest.approx(mission, rel=1e-12)


def test_every_published_row_is_computed_and_none_is_unexplained(outputs):
    scored = card(outputs)
    assert scored["reproduced"].map(math.isfinite).all()
    assert (scored["status"] != "mismatch").all(), scored.loc[scored.status == "mismatch", "id"]
    # a ledger entry is named only where the value does not already round to the print
    explained = scored[scored.status == "explained"]
    assert (explained["ledger"] != "").all()


def test_ledger_entries_are_complete_and_referenced(outputs):
    # a value of one part may cite an entry of another (Chapter 4 cites "pointing-cm")
    parts = [OUTPUTS, CONTROL_OUTPUTS, STABILITY_OUTPUTS]
    ledger = [e for part in parts for e in json.loads((outputs / part["ledger"]).read_text())]
    reproduced = pd.concat(
        pd.read_csv(outputs / part["reproduced"], keep_default_na=False) for part in parts
    )
    used = {x for x in reproduced["ledger"] if x}
    ids = {e["id"] for e in ledger}
    assert used <= ids
    for entry in ledger:
        assert all(entry[k].strip() for k in ("topic", "source_says", "finding", "evidence"))
        assert any(ch.isdigit() for ch in entry["evidence"]), entry["id"]


def test_macros_have_no_nan(outputs):
    text = (outputs / "macros.tex").read_text()
    control = (outputs / CONTROL_OUTPUTS["macros"]).read_text()
    stability = (outputs / STABILITY_OUTPUTS["macros"]).read_text()
    assert not re.search(r"\bnan\b", text + control + stability, re.I)
    assert r"\newcommand{\PointingCmOne}" in text
    assert r"\newcommand{\PointingYaw}" in control
    assert r"\newcommand{\PointingBandTwoLow}" in stability
    names = [set(re.findall(r"newcommand\{(\\\w+)\}", t)) for t in (text, control, stability)]
    assert all(names) and sum(map(len, names)) == len(set.union(*names))


@pytest.mark.slow
def test_rerun_is_byte_identical_and_follows_a_changed_parameter(outputs, tmp_path):
    again = run(CFG, tmp_path / "same")
    for name in ALL_OUTPUTS:
        if name.endswith((".csv", ".json", ".tex")):
            assert (again / name).read_bytes() == (outputs / name).read_bytes(), name
    changed = copy.deepcopy(CFG)
    changed["earth_radius_m"] = 6.378137e6
    other = run(changed, tmp_path / "changed")
    before = pd.read_csv(outputs / "omega.csv")
    after = pd.read_csv(other / "omega.csv")
    mu = CFG["earth_gravitational_parameter_m3_per_s2"]
    assert after.omega2_exact_e6.iloc[0] == pytest.approx(mu / 6.378137e6**3 * 1e6)
    assert (after.omega2_exact_e6.iloc[:-1] < before.omega2_exact_e6.iloc[:-1]).all()
    # the source's table formula has a radius of its own: the Earth's radius leaves it alone
    assert (after.omega2_e6 == before.omega2_e6).all()


@pytest.mark.slow
def test_other_inputs_run_and_leave_unreachable_rows_uncomputed(tmp_path):
    changed = copy.deepcopy(CFG)
    changed.update(
        focal_ratios_1=[0.5, 1.5],
        diameters_m=[200.0],
        participation_harness_ratios_1=[0.2],
        participation_first_mode_ratios_1=[0.2],
        damping_cases_1=[[5.0, 0.05]],
    )
    out = run(changed, tmp_path)
    scored = card(out)
    missing = scored[scored.note == "not computed"]
    assert {"appB_cm_20", "s32_md_05_100", "appE_p1_01", "appE_ad1_a3_l01"} <= set(missing.id)
    assert "appB_cm_05" not in set(missing.id)
    coefficients = pd.read_csv(out / "coefficients.csv")
    assert list(coefficients.f_over_d) == [0.5, 1.5]


# rows that the source's own procedure (its printed tables, coefficients and roundings)
# reproduces
SOURCE_PROCEDURE_ROWS = (
    "s32_cm_20",
    "appB_cm_20",
    "appB_cd_20",
    "s32_md_10_300",
    "s32_md_20_300",
    "s35_feed_05",
    "s51_feed_05",
    "s51_omega2_500",
    "s51_omega2_2000",
    "eq69_length",
    "eq12_coefficient",
    "eq12_example",
    "eq31_coefficient",
    "eq32_yaw",
    "appE_p1_01",
)


def test_rows_that_the_sources_procedure_reproduces_match_and_carry_a_note(outputs):
    """Each such row matches, and its note (the procedure, from paper/notes/) is written; a
    row the exact computation would not reproduce is among them (the procedure matters)."""
    scored = card(outputs).set_index("id")
    for key in SOURCE_PROCEDURE_ROWS:
        assert scored.status[key] == "match", key
        assert scored.note[key].strip(), key
    omega = pd.read_csv(outputs / OUTPUTS["omega"])
    assert not omega.exact_rounds.all()  # mu/(R + h)^3 misses printed entries the table hits


@pytest.mark.slow
def test_an_explanation_lapses_when_the_gap_outgrows_it(tmp_path):
    """The ledger names a row only while the gap has the size its entry accounts for: with no
    room for the hand tables' slips, the rows that need it become mismatches, the rest stay."""
    changed = copy.deepcopy(CFG)
    changed.update(moment_table_relative_slip_1=0.0, damping_table_slip_1=0.0)
    scored = card(run(changed, tmp_path)).set_index("id")
    assert scored.status["s32_md_10_1000"] == "mismatch"  # 0.14 % off, 6 units of its last digit
    assert scored.status["s32_md_10_100"] == "explained"  # within one unit of its last digit
    assert scored.status["appE_ad2_a10_l01"] == "mismatch"
    assert scored.status["s32_cm_10"] == "explained"
