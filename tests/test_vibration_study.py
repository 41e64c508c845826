"""The vibration stage's study (studies.vibration and its parts) run in-process at the shipped
inputs: config/config.yaml, the published rows (workflow/resources/published/), and the members
and stick interfaces that a build of the shipped configuration hands the stage, as the fixture
tests/expected/vibration_design.json holds them (tests/vibration_design_fixture.py).

Checked against independent computations: the closed forms of Eqs 5.1 and 5.3 and the
tensioned beam (f^2 = f_beam^2 + f_string^2) written out again, to 1e-12 relative; the thin-tube
formulas from the printed diameter; the rms error of the variant the thesis's procedure takes,
from Table 5-3's rows; the rocking inertia of a bare hinged element (204/420 against 1/3 of
m a^2); the refined model's DOF and the number of its first structural mode counted from its
members and their harmonic clusters. Against the printed digits: every value the study scores
is within half a unit of the last printed digit (or the row's stated tolerance), Table 5-3's
21 elastic modes included; a value moved by two half-units fails (negative control).
The refined models (Table 5-5, some 10 s) and the whole run are the slow part.
"""

from __future__ import annotations

import math
from dataclasses import replace
from decimal import Decimal
from pathlib import Path

import pytest

from lss import femodal
from lss.loads import CROSS, DIAGONAL, STICK
from pipeline import configcheck, ledger_text
from pipeline.record import Recorder
from pipeline.scoring import read_published_rows, read_reproduced_rows
from presentation import vibration as presentation
from studies import vibration as study
from studies import vibration_members as members_study
from studies import vibration_models as models_study
from tests import vibration_design_fixture

ROOT = Path(__file__).resolve().parents[1]
PUBLISHED = ROOT / "workflow" / "resources" / "published"
CLOSED_FORM = 1e-12  # the same closed form evaluated two ways: a few ulps
TENSION = members_study.TENSION


@pytest.fixture(scope="module")
def config():
    settings, _ = configcheck.build_config(
        ROOT / "config" / "config.yaml", {}, ROOT / "config" / "schema.yaml"
    )
    return settings


@pytest.fixture(scope="module")
def rows():
    return read_published_rows(PUBLISHED / "vibration.csv")


@pytest.fixture(scope="module")
def inputs(config, rows):
    interfaces = vibration_design_fixture.load()
    chapter4 = study.printed_chapter4(
        read_published_rows(PUBLISHED / "members.csv"),
        read_published_rows(PUBLISHED / "sizing.csv"),
        config["sizing"]["wall_thickness_m"],
        config["members"]["joint_mass_fraction_1"],
    )
    return study.build_inputs(
        config["vibration"],
        interfaces["members"],
        interfaces["stick_design"],
        rows,
        chapter4,
    )


@pytest.fixture(scope="module")
def block(inputs):
    return inputs.block


@pytest.fixture(scope="module")
def conventional(inputs):
    return members_study.conventional_members(
        inputs.settings,
        inputs.members,
        float(inputs.stick_design["segment_length_m"]),
        inputs.printed,
    )


@pytest.fixture(scope="module")
def model27(inputs):
    return models_study.model_27(inputs.settings, inputs.printed)


def within_printed(value: float, printed: str, tolerance: str = "") -> bool:
    """Whether ``value`` is within half a unit of the last digit of ``printed`` (or within
    the stated relative ``tolerance``): written out here, not the scorer's code."""
    digits = Decimal(printed)
    half_unit = 0.5 * 10.0 ** digits.as_tuple().exponent
    if abs(value - float(digits)) <= half_unit * (1 + 1e-9):
        return True
    return bool(tolerance) and abs(value / float(digits) - 1) <= float(tolerance)


def test_the_printed_digits_check_can_fail():
    """Negative control of :func:`within_printed`."""
    assert within_printed(0.122994, "0.12299")
    assert not within_printed(0.12299 + 2 * 0.5e-5, "0.12299")
    assert not within_printed(0.5, "0.487", "3e-4")
    assert within_printed(0.4871, "0.487", "3e-4")


def beam_hz(harmonic, stiffness, mass_per_length, length):
    return harmonic**2 * math.pi / (2 * length**2) * math.sqrt(stiffness / mass_per_length)


def string_hz(harmonic, tension, mass_per_length, length):
    return harmonic / (2 * length) * math.sqrt(tension / mass_per_length)


def test_table_5_1_is_the_closed_forms(inputs, conventional):
    """Eqs 5.1 and 5.3 by hand for every harmonic and member type; the tensioned cross member
    as f^2 = f_beam^2 + f_string^2 (pinned ends: the two stiffnesses add)."""
    members, block = inputs.members, inputs.block
    span = float(inputs.stick_design["segment_length_m"])
    tension = members[CROSS]["spin_tension_n"]
    assert len(conventional.rows) == block["harmonics_1"]
    for row in conventional.rows:
        r = row["harmonic"]
        for kind in (STICK, CROSS, DIAGONAL):
            record = members[kind]
            length = span if kind == STICK else record["length_m"]
            expected = beam_hz(
                r, record["E_pa"] * record["I_m4"], record["mass_per_length_kg_per_m"], length
            )
            assert row[f"{kind}_hz"] == pytest.approx(expected, rel=CLOSED_FORM)
        cord = members[TENSION]
        thesis_cord = string_hz(
            r, tension, block["thesis_cord_mass_kg"] / cord["length_m"], cord["length_m"]
        )
        assert row[f"{TENSION}_hz"] == pytest.approx(thesis_cord, rel=CLOSED_FORM)
        designed_cord = string_hz(
            r, cord["spin_tension_n"], cord["mass_per_length_kg_per_m"], cord["length_m"]
        )
        assert row["cord_designed_hz"] == pytest.approx(designed_cord, rel=CLOSED_FORM)
        cross = members[CROSS]
        as_string = string_hz(r, tension, cross["mass_per_length_kg_per_m"], cross["length_m"])
        assert row["cross_string_hz"] == pytest.approx(as_string, rel=CLOSED_FORM)
        assert row["cross_tensioned_hz"] == pytest.approx(
            math.hypot(row[f"{CROSS}_hz"], as_string), rel=1e-9
        )


def test_table_5_1_and_the_spin_tension_at_the_printed_digits(inputs, conventional):
    """Every printed entry of Table 5-1 (its stated tolerance: the inputs' printed digits) and
    the text's spin tension and cross-member string frequency."""
    printed, tolerance = inputs.printed, inputs.tolerance
    checked = 0
    for row in conventional.rows:
        for kind in members_study.MEMBER_TYPES:
            key = f"t51_{kind}_f{row['harmonic']}"
            assert row[f"{kind}_thesis_hz"] == float(printed[key])
            assert within_printed(row[f"{kind}_hz"], printed[key], tolerance[key]), key
            checked += 1
    assert checked == 20
    assert within_printed(conventional.tension_n, printed["s51_spin_tension"])
    assert within_printed(float(conventional.cross_string_hz[0]), printed["s51_cross_string_f1"])


def test_mass_assumptions_scale_as_eq_5_1(inputs, conventional):
    """f1 ~ 1 / sqrt(m): the tube alone against the tube with its antenna elements; the
    longerons alone against the whole truss; the designed cord against the thesis's."""
    members, block = inputs.members, inputs.block
    rows = members_study.mass_assumptions(
        inputs.settings, members, conventional, inputs.printed, inputs.tolerance
    )
    by = {(row["member"], row["assumption"]): row for row in rows}
    stick = members[STICK]
    assert by[("stick", "tube only")]["f1_hz"] / by[("stick", "tube + antenna elements")][
        "f1_hz"
    ] == pytest.approx(
        math.sqrt(stick["mass_per_length_kg_per_m"] / stick["structural_mass_per_length_kg_per_m"]),
        rel=1e-12,
    )
    for kind in (CROSS, DIAGONAL):
        longerons = block["density_kg_per_m3"] * members[kind]["A_m2"]
        ratio = by[(kind, "longerons only")]["f1_hz"] / by[(kind, "whole truss")]["f1_hz"]
        expected = math.sqrt(members[kind]["mass_per_length_kg_per_m"] / longerons)
        assert ratio == pytest.approx(expected, rel=1e-12)
    # the whole-member masses are Table 5-1's columns: they reproduce it
    for key in ((STICK, "tube + antenna elements"), (CROSS, "whole truss")):
        member = members_study.SHORT[key[0]]
        assert by[(member, key[1])]["reproduces"]
    assert not by[("stick", "tube only")]["reproduces"]
    for row in rows:
        assert row["error_percent"] == pytest.approx(
            100 * (row["f1_hz"] / row["thesis_f1_hz"] - 1), rel=1e-9
        )


def test_the_tube_test(inputs):
    """Sec. 5.2's tube: Eq 5.1 from the config's area and inertia by hand; the quoted 0.487 Hz
    is Table 5-2's stick by Eq 5.1 cut (not rounded) to three decimals; the Timoshenko FE
    model of 25 elements is within 1e-4 of the exact Timoshenko beam and gives the printed FE
    value."""
    block, printed = inputs.block, inputs.printed
    tube = members_study.tube_test(inputs.settings)
    rho, modulus = block["density_kg_per_m3"], block["youngs_modulus_pa"]
    by_hand = beam_hz(
        1,
        modulus * block["tube_test_inertia_m4"],
        rho * block["tube_test_area_m2"],
        block["tube_test_length_m"],
    )
    assert tube.euler_bernoulli_hz == pytest.approx(by_hand, rel=CLOSED_FORM)
    stick = beam_hz(
        1,
        modulus * block["table_5_2_stick_inertia_m4"],
        rho * block["table_5_2_stick_area_m2"],
        block["thesis_stick_span_m"],
    )
    assert tube.table_5_2_stick_hz == pytest.approx(stick, rel=CLOSED_FORM)
    scale = 10 ** block["tube_test_quoted_decimals_1"]
    assert tube.conventional_hz == pytest.approx(math.floor(stick * scale) / scale, abs=1e-15)
    assert Decimal(repr(tube.conventional_hz)) == Decimal(printed["s52_tube_conventional"])
    assert round(stick, 3) != tube.conventional_hz  # rounding would not give it
    assert tube.timoshenko_hz < tube.euler_bernoulli_hz  # shear and rotary inertia soften
    fe = tube.fe_hz[("timoshenko", "consistent")]
    assert fe == pytest.approx(tube.timoshenko_hz, rel=1e-4)
    assert len(tube.fe_hz) == len(femodal.THEORIES) * len(femodal.MASS_KINDS)
    assert within_printed(tube.fe_used_hz, printed["s52_tube_fe"])


def test_element_properties_from_the_printed_chapter_4_design(inputs, config):
    """The sticks' entries are sec. 4.2's printed tube by A = pi H t, I = A H^2 / 8 and give the
    printed digits; the cross and diagonal entries follow from no rollup but lie between the
    candidates (the rows the scorecard explains); the calculated omega_1 rows by Eq 5.1 from
    the tables' own properties with m = rho A."""
    block, printed = inputs.block, inputs.printed
    found = members_study.element_properties(
        inputs.settings, inputs.members, inputs.chapter4, printed
    )
    diameter = float(
        next(r for r in read_published_rows(PUBLISHED / "sizing.csv") if r["id"] == "s42_tube_H")[
            "published"
        ]
    )
    area = math.pi * diameter * config["sizing"]["wall_thickness_m"]
    matches = {match["id"]: match for match in found.matches}
    for table in ("t52", "t54"):
        assert matches[f"{table}_stick_area"]["reproduced"] == pytest.approx(area, rel=1e-12)
        assert matches[f"{table}_stick_inertia"]["reproduced"] == pytest.approx(
            area * diameter**2 / 8, rel=1e-12
        )
        for quantity in ("area", "inertia"):
            assert within_printed(
                matches[f"{table}_stick_{quantity}"]["reproduced"],
                printed[f"{table}_stick_{quantity}"],
            )
    expected_unexplained = {
        f"{table}_{kind}_{quantity}"
        for table in ("t52", "t54")
        for kind in (CROSS, DIAGONAL)
        for quantity in ("area", "inertia")
    }
    assert set(found.unexplained) == expected_unexplained
    for key in expected_unexplained:
        values = matches[key]["values"]
        assert min(values) <= float(printed[key]) <= max(values)
        assert not any(within_printed(v, printed[key]) for v in values)
    lengths = {STICK: block["thesis_stick_span_m"], CROSS: 1000.0, DIAGONAL: math.hypot(1000, 500)}
    for fundamental in found.fundamentals:
        table, kind, _ = fundamental["id"].split("_")
        suffix = f"table_{table[1]}_{table[2]}_{kind}"
        by_hand = beam_hz(
            1,
            block["youngs_modulus_pa"] * block[f"{suffix}_inertia_m4"],
            block["density_kg_per_m3"] * block[f"{suffix}_area_m2"],
            lengths[kind],
        )
        assert fundamental["reproduced"] == pytest.approx(by_hand, rel=1e-4)
        assert within_printed(fundamental["reproduced"], printed[fundamental["id"]])


def test_the_thesis_geometry_the_by_hand_lengths_assume(block):
    """The lengths of the previous test: cross members 1000 m (R sqrt 3), diagonals over a
    500 m stick half (seed 000 Fig. 4-2)."""
    assert block["thesis_circumradius_m"] * math.sqrt(3) == pytest.approx(1000.0, rel=1e-5)
    assert block["thesis_half_stick_length_m"] == 500.0


def test_table_5_3_every_elastic_mode_at_the_printed_digits(inputs, model27):
    """Modes 7 to 27 of the 27-DOF model with the thesis's single-element mass, each within half
    a unit of its fifth printed digit; six rigid-body modes; the condensed consistent mass
    raises the structural modes 7-21."""
    printed = inputs.printed
    assert model27.model.dof == 27
    assert model27.rigid_body_modes == 6
    assert [row["mode"] for row in model27.rows] == list(range(7, 28))
    for row in model27.rows:
        key = f"t53_mode{row['mode']:02d}"
        assert row["thesis_hz"] == float(printed[key])
        assert within_printed(row["ours_hz"], printed[key]), key
        assert row["ours_hz"] == model27.frequencies_hz[row["mode"] - 1]
        if row["mode"] < models_study.LOW_MODES_END:
            assert row["consistent_hz"] > row["ours_hz"]
        # the scored value is the frequency at the significant digits of its precision
        scored = presentation.fe_scored(row["ours_hz"])
        half_unit = 0.5 * 10.0 ** (
            math.floor(math.log10(row["ours_hz"])) - (presentation.FE_SCORED_DIGITS - 1)
        )
        assert abs(scored - row["ours_hz"]) <= half_unit * (1 + 1e-9)
        assert within_printed(scored, printed[key]), key


def test_the_condensed_mass_does_not_give_table_5_3(inputs):
    """Negative control of the previous test: with the configured (condensed consistent) mass
    on the single-element members instead of the thesis's, the structural modes miss their
    printed digits."""
    settings = replace(inputs.settings, thesis_single_element_mass=inputs.settings.model_mass)
    condensed = models_study.model_27(settings, inputs.printed)
    structural = [row for row in condensed.rows if row["mode"] < models_study.LOW_MODES_END]
    missed = [
        row["mode"]
        for row in structural
        if not within_printed(row["ours_hz"], inputs.printed[f"t53_mode{row['mode']:02d}"])
    ]
    assert missed == [row["mode"] for row in structural]


def test_the_variants_of_the_27_dof_model(block, model27):
    """Every joint, mass matrix and beam theory, once; the variant the thesis's procedure takes
    has the rms error of Table 5-3's rows (recomputed here), and no variant does better."""
    expected = 2 * len(femodal.MASS_KINDS) * len(femodal.THEORIES)
    keys = {(row["joints"], row["mass"], row["theory"]) for row in model27.variants}
    assert len(model27.variants) == len(keys) == expected
    used = [row for row in model27.variants if row["used"]]
    assert len(used) == 1 and used[0] is model27.used
    low = [row for row in model27.rows if row["mode"] < models_study.LOW_MODES_END]
    rms = 100 * math.sqrt(
        sum(math.log(row["ours_hz"] / row["thesis_hz"]) ** 2 for row in low) / len(low)
    )
    assert used[0]["rms_low_percent"] == pytest.approx(rms, rel=1e-9)
    assert model27.best["rms_low_percent"] <= used[0]["rms_low_percent"]
    assert model27.best["rms_low_percent"] == min(r["rms_low_percent"] for r in model27.variants)


def test_rocking_inertia_of_a_hinged_element(block, inputs):
    """A bare hinged element turning about its centre: the condensed consistent mass gives the
    rigid bar's m a^2 / 3, the deleted rotations 204/420 m a^2, overstated by 612/420 - 1; the
    translation inertia is the same for both."""
    rocking = models_study.rocking_inertia(inputs.settings)
    assert rocking.bare_excess_percent == pytest.approx(100 * (612 / 420 - 1), rel=1e-9)
    thesis, model = rocking.stick.values()
    assert thesis[0] == pytest.approx(model[0], rel=1e-12)
    assert rocking.excess_percent > 0
    section = members_study.table_sections(inputs.settings, "5_2")[STICK]
    assert rocking.element_mass_kg == pytest.approx(
        block["density_kg_per_m3"] * block["table_5_2_stick_area_m2"] * 500.0, rel=1e-12
    )
    assert section.mass_per_length_kg_per_m * rocking.element_length_m == rocking.element_mass_kg


# ---------------------------------------------------------------- the refined models (slow)


@pytest.fixture(scope="module")
def model162(inputs, model27):
    return models_study.model_162(inputs.settings, inputs.printed, model27.frequencies_hz)


def refined_dof(divisions: int) -> int:
    """Nine joints and the interior nodes of the 9 cross members and 6 diagonals, three
    translations each."""
    return 3 * (9 + (9 + 6) * (divisions - 1))


@pytest.mark.slow
def test_the_refined_model_and_the_printed_mode_numbering(inputs, model162):
    """162 DOF with 4 elements per member (522 with the stated 12); the first structural mode
    after six rigid-body modes and three harmonic clusters of 12 diagonal and 18 cross modes:
    mode 97, the first structural mode Table 5-5 prints; the stated 12 elements reduced to every
    third node have the 4-element model's DOF and frequencies."""
    block, printed = inputs.block, inputs.printed
    assert model162.model.dof == refined_dof(block["refined_divisions_1"])
    assert within_printed(model162.model.dof, printed["s522_dof"])
    assert model162.stated_model.dof == refined_dof(block["stated_divisions_1"])
    assert model162.first_structural == 6 + 3 * (12 + 18) + 1
    sizes = {(c["group"], c["harmonic"]): c["size"] for c in model162.clusters}
    assert all(sizes[(DIAGONAL, h)] == 12 and sizes[(CROSS, h)] == 18 for h in (1, 2, 3))
    assert model162.reduced_model.dof == model162.model.dof
    for rule in model162.rules:
        n = rule.mode
        assert model162.reduced_hz[n - 1] == pytest.approx(
            model162.modes.frequencies_hz[n - 1], rel=1e-6
        )


@pytest.mark.slow
def test_table_5_5_rows(inputs, model162, model27):
    """The prediction column as the thesis filled it at the printed digits (the rule r^2 omega_1
    by hand, the decimal slip, the 27-DOF modes); every printed FEA value inside the range of
    the formulations searched, none at its printed digits but the structural ones near."""
    block, printed = inputs.block, inputs.printed
    lengths = {CROSS: 1000.0, DIAGONAL: math.hypot(1000, 500)}
    for row, rule, explained in zip(
        model162.rows, model162.rules, model162.explanations, strict=True
    ):
        n = row["mode"]
        suffix = f"table_5_4_{rule.group}"
        omega = beam_hz(
            1,
            block["youngs_modulus_pa"] * block[f"{suffix}_inertia_m4"],
            block["density_kg_per_m3"] * block[f"{suffix}_area_m2"],
            lengths[rule.group],
        )
        assert row["rule_hz"] == pytest.approx(rule.factor * omega, rel=1e-4)
        if rule.from_27dof_mode:
            expected = model27.frequencies_hz[rule.from_27dof_mode - 1]
        else:
            expected = row["rule_hz"] * 10**rule.decimal_shift
        assert row["as_printed_hz"] == pytest.approx(expected, rel=1e-12)
        assert within_printed(row["as_printed_hz"], printed[f"t55_predicted_mode{n:02d}"]), n
        assert row["search_low_hz"] <= row["thesis_hz"] <= row["search_high_hz"]
        assert explained["explained_by"]
        assert abs(row["error_percent"]) < 0.5
    assert [row["ours_is"] for row in model162.rows[-3:]] == ["structure"] * 3


@pytest.fixture(scope="module")
def results(inputs):
    return study.run(inputs)


@pytest.mark.slow
def test_the_headline_against_independent_computations(inputs, results):
    """The stage's headline.json, field by field: the closed forms, the counts by hand, the
    designed structure as the fixture recorded it."""
    members = inputs.members
    headline = presentation.headline(results)
    span = float(inputs.stick_design["segment_length_m"])
    for field, kind, length in (
        ("stick_f1_hz", STICK, span),
        ("cross_f1_hz", CROSS, members[CROSS]["length_m"]),
        ("diagonal_f1_hz", DIAGONAL, members[DIAGONAL]["length_m"]),
    ):
        record = members[kind]
        expected = beam_hz(
            1, record["E_pa"] * record["I_m4"], record["mass_per_length_kg_per_m"], length
        )
        assert headline[field] == pytest.approx(expected, rel=CLOSED_FORM)
    cord = members[TENSION]
    assert headline["cord_f1_hz"] == pytest.approx(
        string_hz(
            1,
            members[CROSS]["spin_tension_n"],
            inputs.block["thesis_cord_mass_kg"] / cord["length_m"],
            cord["length_m"],
        ),
        rel=CLOSED_FORM,
    )
    cross = members[CROSS]
    assert headline["cross_string_f1_hz"] == pytest.approx(
        string_hz(1, cross["spin_tension_n"], cross["mass_per_length_kg_per_m"], cross["length_m"]),
        rel=CLOSED_FORM,
    )
    assert within_printed(headline["tube_test_fe_hz"], inputs.printed["s52_tube_fe"])
    assert within_printed(headline["model27_first_elastic_hz"], inputs.printed["t53_mode07"])
    assert headline["model27_rigid_body_modes"] == 6
    assert headline["model162_dof"] == refined_dof(inputs.block["refined_divisions_1"])
    assert headline["model162_first_structural_mode"] == 6 + 3 * (12 + 18) + 1
    # the designed structure's fields: studies.vibration_design, checked against closed forms
    # in tests/test_vibration_design.py; here as the fixture's build reported them
    reported = vibration_design_fixture.load()["reported"]["headline"]
    for field in (
        "designed_first_structural_hz_at_rest",
        "designed_first_structural_hz_spinning",
        "spin_rate_rad_s",
    ):
        # the fixture holds them at six significant digits
        assert headline[field] == pytest.approx(reported[field], rel=5e-6)


@pytest.mark.slow
def test_every_published_row_is_recorded_with_its_words(inputs, results, rows, tmp_path):
    """The recorder takes a value for every published id, each named ledger entry exists, and
    the templates under paper/ render from the study's facts alone; every row that names no
    ledger entry is at its printed digits (or its stated tolerance)."""
    facts = {**study.facts(results), "printed": inputs.printed}
    recorder = Recorder(rows)
    presentation.record(
        recorder,
        results,
        facts,
        ledger_text.read_templates(ROOT / "paper" / "notes" / "vibration.yaml"),
        ledger_text.ledger_entries(ROOT / "paper" / "ledger" / "vibration.yaml", facts),
    )
    recorder.write(tmp_path / "reproduced.csv", tmp_path / "ledger.json")
    written = {row["id"]: row for row in read_reproduced_rows(tmp_path / "reproduced.csv")}
    assert set(written) == {row["id"] for row in rows}
    assert all(row["note"] for row in written.values())
    for published in rows:
        row = written[published["id"]]
        if not row["ledger"]:
            assert within_printed(
                row["reproduced"], published["published"], published["tolerance"]
            ), published["id"]


@pytest.mark.slow
def test_the_counts_the_prose_quotes_follow_the_model(inputs, results):
    """The section's counts and quoted figures are the model's and the configuration's: the
    elastic modes are the degrees of freedom less the six rigid-body modes of a free body, the
    members are the loads stage's, and the tube's conventional figure rounded (not cut) to the
    quoted decimals."""
    facts = {**study.facts(results), "printed": inputs.printed}
    macros = presentation.macros(results, facts)
    assert macros["ElasticCount"] == macros["ModelDof"] - 6 == 21
    assert macros["ModelDof"] == 3 * 9  # three translations at each of nine joints
    assert macros["NodeTranslations"] == 3
    assert macros["ModelMembers"] == 21
    assert macros["ShearAreaRatio"] == inputs.settings.shear_area_ratio
    tube = facts["tube"]
    decimals = inputs.settings.tube_test_quoted_decimals
    assert Decimal(macros["TubeRounded"]) == round(Decimal(tube["table_stick_hz"]), decimals)
    assert Decimal(macros["TubeRounded"]) != Decimal(str(tube["conventional_hz"]))  # cut
