"""The design part's tables, macros and conclusions follow the design: each input changed on its
own shows in the inputs table and its macro, and each conclusion is the computed result's."""

from __future__ import annotations

import copy
import re

import pytest

from pipeline import configcheck
from presentation import design as presentation
from studies import design
from studies.design_inputs import SOURCE_NAME, design_from_mapping, source_block
from studies.design_settings import DESIGN_SETTINGS_KEYS
from tests.workflow_util import ROOT

SECTION = ROOT / "paper" / "sections" / "design.tex"


@pytest.fixture(scope="module")
def reproduction():
    return configcheck.read_config_file(ROOT / "config" / "config.yaml")[0]


@pytest.fixture(scope="module")
def settings(reproduction):
    return {key: configcheck.lookup(reproduction, key) for key in DESIGN_SETTINGS_KEYS}


@pytest.fixture(scope="module")
def source_block_(reproduction):
    return source_block(reproduction, SOURCE_NAME)


@pytest.fixture(scope="module")
def source(source_block_, settings):
    return design.analyse(design_from_mapping(source_block_), settings)


def _analyse(block, settings):
    return design.analyse(design_from_mapping(block), settings)


def _changed(block, key, factor=1.1):
    section, name = key.split(".")
    new = copy.deepcopy(block)
    value = new[section][name]
    alternatives = {
        "stick.construction": "truss",
        "stick.imperfection_law": "linear",
        "stick.mass_ratio_mode": "fixed_point",
        "stick.truss_load_model": "consistent",
        "support_truss.load_convention": "exact",
    }
    if key in alternatives:
        new[section][name] = alternatives[key]
    elif key == "geometry.segment_length_m":
        new[section][name] = value / 2  # eight segments: still a whole, even number
    elif key == "geometry.stick_length_m":
        new[section][name] = value * 2  # eight segments of the same length
    elif key == "stick.imperfection_1":
        new[section][name] = value * 1.5
    else:
        new[section][name] = value * factor
    return new


def test_the_source_design_agrees_with_itself(source):
    values, switches = presentation.macros(source, source)
    assert switches["IsSource"] and values["DifferingInputs"] == 0
    rows = presentation.headline_rows(source, source)
    assert len(rows) == len(presentation.HEADLINE)
    assert all(row["source"] == row["design"] for row in rows)
    assert not any(row["differs"] for row in presentation.inputs_rows(source, source))


def test_each_input_changed_alone_is_marked_and_its_macro_follows(source, source_block_):
    """The inputs table and the In-macros of a record whose inputs differ in one key."""
    for key in source["inputs"]:
        record = copy.deepcopy(source)
        record["inputs"] = design_from_mapping(_changed(source_block_, key)).inputs()
        rows = presentation.inputs_rows(record, source)
        assert [row["input"] for row in rows if row["differs"]] == [key]
        values, switches = presentation.macros(record, source)
        assert values["DifferingInputs"] == 1 and not switches["IsSource"]
        section, name = key.split(".")
        macro = "In" + presentation.camel(section) + presentation.camel(name)
        new = record["inputs"][key]
        escaped = str(new).replace("_", "\\_")
        expected = new if isinstance(new, float) else rf"\texttt{{{escaped}}}"
        assert values[macro] == expected, key


def test_the_example_designs_headline_follows_its_inputs(source, source_block_, settings):
    """An 800 m stick at 8 GHz: every headline of the table is the new design's own."""
    block = copy.deepcopy(source_block_)
    block["antenna"]["wave_frequency_hz"] = 8.0e9
    block["geometry"].update(stick_length_m=800.0, stick_spacing_m=800.0, segment_length_m=200.0)
    block["meteoroids"]["mission_life_years"] = 15.0
    block["booms"]["length_ft"] = 900.0
    record = _analyse(block, settings)
    ratio = {row["result"]: row["ratio"] for row in presentation.headline_rows(record, source)}
    assert ratio["stick mass, with its elements"] < 0.5  # lighter stick
    assert ratio["boom tip deflection, worst case"] > 1  # longer boom
    values, _ = presentation.macros(record, source)
    assert values["Radius"] == pytest.approx(800.0 / 3**0.5, rel=1e-12)
    assert values["FrequencyGHz"] == pytest.approx(8.0)
    for row in presentation.HEADLINE:
        assert values[row.macro] == presentation.shown(record, row)
    # the meteoroid exposure grows with the life (the rods are thinner, too)
    assert (
        record["meteoroids"]["expected_fractures_1"]
        > source["meteoroids"]["expected_fractures_1"] * (15.0 / 10.0) * 0.5
    )


@pytest.mark.parametrize(
    ("switch", "key", "value", "expected"),
    [
        # the thesis's factor of 3 does not cover the exact envelope; a factor of 5 does
        ("LoadFactorEnough", "support_truss.thruster_load_factor_1", 5.0, True),
        # a pointing requirement a million times stricter is missed
        ("MeetsPointing", "spin.pointing_requirement_deg", 1e-6, False),
        # a short life: a fracture becomes unlikely
        ("FractureLikely", "meteoroids.mission_life_years", 0.001, False),
        # m_r not updated: the stick ends up heavier than it was sized for and misses its budget
        ("MeetsAccuracy", "stick.mass_ratio_mode", "none", False),
    ],
)
def test_each_conclusion_is_the_computed_result(
    source, source_block_, settings, switch, key, value, expected
):
    _, switches = presentation.macros(source, source)
    assert switches[switch] is not expected, "the source's design must show the other verdict"
    block = copy.deepcopy(source_block_)
    section, name = key.split(".")
    block[section][name] = value
    record = _analyse(block, settings)
    _, switches = presentation.macros(record, source)
    assert switches[switch] is expected


def test_a_spin_faster_than_the_diagonals_vibrate_is_said_to_make_them_diverge(
    source, source_block_, settings
):
    """At 30 rev/hr the untensioned diagonal's fundamental lies below the spin rate: the
    analysis records the member as unstable (it does not stop) and the section says so."""
    assert presentation.macros(source, source)[1]["MembersStableSpinning"]
    block = copy.deepcopy(source_block_)
    block["spin"]["spin_rate_rev_per_hr"] = 30.0
    record = _analyse(block, settings)
    values, switches = presentation.macros(record, source)
    assert not switches["MembersStableSpinning"]
    assert values["UnstableMembers"] == "diagonal"
    # the diagonal's fundamental (untensioned, pinned ends) is below the spin rate there
    spin_hz = 30.0 / 3600.0
    assert record["vibration"]["diagonal_f1_hz"] < spin_hz < source["vibration"]["stick_f1_hz"]


def test_booms_that_lose_their_v_are_said_to(source, source_block_, settings):
    block = copy.deepcopy(source_block_)
    block["booms"].update(length_ft=1000.0, altitude_km=2000.0)
    record = _analyse(block, settings)
    assert not presentation.macros(record, source)[1]["BoomsKeepV"]
    assert presentation.macros(source, source)[1]["BoomsKeepV"]


def _prose(text: str) -> str:
    """The section's words: comments, tables, labels, references and macros taken out."""
    text = re.sub(r"(?<!\\)%.*", "", text)
    text = re.sub(r"\\begin\{longtable\}.*?\\end\{longtable\}", "", text, flags=re.DOTALL)
    text = re.sub(r"\\(label|ref|input|texttt|section|subsection)\{[^}]*\}", "", text)
    return re.sub(r"\\[A-Za-z]+", "", text)


def test_the_section_types_no_number():
    """Every number of the design's prose is a macro: none is typed into the section."""
    digits = re.findall(r"[^\n]*\d[^\n]*", _prose(SECTION.read_text()))
    assert not digits, digits


def test_the_prose_check_finds_a_typed_number():
    assert re.search(r"\d", _prose(r"The stick is 1000~m long, \DesignInGeometryStickLength{}."))


def test_every_macro_the_section_uses_is_written(source):
    values, switches = presentation.macros(source, source)
    text = SECTION.read_text()
    used = set(re.findall(r"\\Design([A-Za-z]+)", text))
    conditionals = set(re.findall(r"\\ifDesign([A-Za-z]+)", text))
    assert conditionals <= set(switches)
    assert used - {f"{name}" for name in values} - {f"if{n}" for n in switches} == set()
