"""The design file: read as data, checked before any job, and kept apart from the reproduction."""

from __future__ import annotations

import copy
import math

import pytest
import yaml

from pipeline import configcheck
from studies import design_inputs
from studies.design_checks import block_problems
from tests.workflow_util import ROOT

SCHEMA = ROOT / "config" / "schema.yaml"
CONFIG = ROOT / "config" / "config.yaml"
SHIPPED = ROOT / "config" / "design.yaml"
EXAMPLE = ROOT / "config" / "designs" / "compact-8ghz.yaml"


def _reproduction():
    return configcheck.read_config_file(CONFIG)[0]


def _shipped_block():
    return configcheck.read_design_file(SHIPPED)[0]


def _build(tmp_path, block, name="design.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump({"design": block}, sort_keys=False))
    return configcheck.build_config(
        CONFIG, {"design": str(path)}, SCHEMA, design_checks=block_problems
    )


def test_the_shipped_design_is_the_sources_design():
    """By default the design part analyses the source's own design: every input of
    config/design.yaml equals the reproduction's value that SOURCE_KEYS names."""
    shipped = design_inputs.design_from_mapping(_shipped_block())
    source = design_inputs.source_design(_reproduction(), design_inputs.SOURCE_NAME)
    assert shipped.inputs() == source.inputs()


def test_every_design_input_has_its_source_key_and_no_more():
    shipped = design_inputs.design_from_mapping(_shipped_block())
    assert set(shipped.inputs()) == set(design_inputs.SOURCE_KEYS)
    for source_key in design_inputs.SOURCE_KEYS.values():
        configcheck.lookup(_reproduction(), source_key)  # raises on a key that is not there


def test_the_example_design_differs_where_its_comments_say():
    example = design_inputs.design_from_mapping(configcheck.read_design_file(EXAMPLE)[0])
    shipped = design_inputs.design_from_mapping(_shipped_block())
    differing = {k for k, v in example.inputs().items() if shipped.inputs()[k] != v}
    assert differing == {
        "antenna.wave_frequency_hz",
        "geometry.stick_length_m",
        "geometry.stick_spacing_m",
        "geometry.segment_length_m",
        "meteoroids.mission_life_years",
        "booms.length_ft",
    }


def test_geometry_is_derived_from_one_statement_of_each_fact():
    geometry = design_inputs.Geometry(
        stick_length_m=800.0, stick_spacing_m=800.0, segment_length_m=200.0
    )
    assert geometry.radius_m == pytest.approx(800.0 / math.sqrt(3.0), rel=1e-15)
    assert geometry.segment_count == 4
    assert geometry.half_stick_length_m == 400.0
    assert geometry.diagonal_length_m == pytest.approx(math.hypot(800.0, 400.0), rel=1e-15)


def test_a_build_reads_the_design_given_on_the_command_line(tmp_path):
    block = _shipped_block()
    block["geometry"]["stick_length_m"] = 800.0
    block["geometry"]["segment_length_m"] = 200.0
    config, lines = _build(tmp_path, block)
    assert config["design"]["geometry"]["stick_length_m"] == 800.0
    assert lines["design.geometry.stick_length_m"].startswith(str(tmp_path / "design.yaml"))
    # the reproduction's inputs do not move with the design
    assert config["sizing"]["stick_length_m"] == _reproduction()["sizing"]["stick_length_m"]


def test_a_build_without_a_design_argument_reads_the_shipped_design():
    config, _ = configcheck.build_config(CONFIG, {}, SCHEMA, design_default=SHIPPED)
    assert config["design"] == _shipped_block()


@pytest.mark.parametrize(
    ("section", "key", "value", "says"),
    [
        ("geometry", "segment_length_m", 5000.0, "must not be longer than the stick"),
        ("geometry", "segment_length_m", 300.0, "must be a whole number of segments"),
        ("geometry", "segment_length_m", 1000.0 / 3, "even number of segments"),
        ("geometry", "stick_length_m", -1.0, "minimum"),
        ("antenna", "wave_frequency_hz", "15 GHz", "type"),
        ("stick", "construction", "cable", "enum"),
        ("stick", "imperfection_1", 1.5, "exclusiveMaximum"),
        ("spin", "spin_rate_rev_per_hr", 0.0, "minimum"),
        ("meteoroids", "mission_life_years", float("nan"), "NaN"),
        ("booms", "v_half_angle_deg", 90.0, "exclusiveMaximum"),
    ],
)
def test_a_bad_design_is_refused_naming_the_key(tmp_path, section, key, value, says):
    block = _shipped_block()
    block[section][key] = value
    with pytest.raises(configcheck.ConfigError) as error:
        _build(tmp_path, block)
    message = str(error.value)
    assert f"design.{section}.{key}" in message
    assert says in message


def test_a_misspelt_or_missing_design_key_is_refused(tmp_path):
    block = _shipped_block()
    block["geometry"]["segment_lenght_m"] = block["geometry"].pop("segment_length_m")
    with pytest.raises(configcheck.ConfigError) as error:
        _build(tmp_path, block)
    assert "segment_lenght_m" in str(error.value) and "unknown key" in str(error.value)
    assert "'segment_length_m' is a required property" in str(error.value)


def test_a_design_file_holds_the_design_block_only(tmp_path):
    path = tmp_path / "design.yaml"
    path.write_text(yaml.safe_dump({"design": _shipped_block(), "sizing": {"radius_m": 1.0}}))
    with pytest.raises(configcheck.ConfigError, match="exactly one top-level block 'design:'"):
        configcheck.build_config(CONFIG, {"design": str(path)}, SCHEMA)


def test_the_design_cannot_come_in_through_the_reproductions_override(tmp_path):
    path = tmp_path / "override.yaml"
    path.write_text(yaml.safe_dump({"design": _shipped_block()}))
    with pytest.raises(configcheck.ConfigError, match="belongs in a design file"):
        configcheck.build_config(CONFIG, {"override": str(path)}, SCHEMA, design_default=SHIPPED)


def test_a_missing_design_file_is_refused_naming_it(tmp_path):
    missing = tmp_path / "nowhere.yaml"
    with pytest.raises(configcheck.ConfigError, match="cannot read configuration file"):
        configcheck.build_config(CONFIG, {"design": str(missing)}, SCHEMA)


def test_the_design_is_data_like_the_configuration(tmp_path):
    """The design file goes through the same loader: templates and tags are refused."""
    path = tmp_path / "design.yaml"
    text = SHIPPED.read_text().replace("design:\n", "__use_yte__: true\ndesign:\n", 1)
    path.write_text(text)
    with pytest.raises(configcheck.ConfigError, match="__use_yte__"):
        configcheck.build_config(CONFIG, {"design": str(path)}, SCHEMA)


def test_the_source_design_ignores_the_users_design():
    """The source's column is read from the reproduction's keys: a copy of the configuration
    whose design block differs gives the same source design."""
    reproduction = _reproduction()
    edited = copy.deepcopy(reproduction) | {"design": {"geometry": {"stick_length_m": 1.0}}}
    assert design_inputs.source_block(edited, "x") == design_inputs.source_block(reproduction, "x")


def test_the_reproductions_overridden_keys_are_found():
    """The report says when an override changed the reproduction's inputs (the Snakefile's
    REPRODUCTION_OVERRIDES): every changed, added or removed key is named, nothing else."""
    shipped = _reproduction()
    assert configcheck.changed_keys(shipped, copy.deepcopy(shipped)) == []
    edited = copy.deepcopy(shipped)
    edited["sizing"]["imperfection_1"] = 0.2
    edited["booms"]["cases"]["a"]["sun_angle_deg"] = 1.0
    del edited["members"]["cord_safety_factor_1"]
    assert configcheck.changed_keys(shipped, edited) == [
        "booms.cases.a.sun_angle_deg",
        "members.cord_safety_factor_1",
        "sizing.imperfection_1",
    ]
