"""A catalogue of bad inputs. Each is refused before any job runs, by a message that names the
key and the constraint it breaks, and nothing under results/ changes.

The first part checks the validator on each case (fast); the second drives Snakemake itself on
the cases that only the command line can show (an empty or broken file, an override file).
"""

from __future__ import annotations

import copy
import hashlib
import math

import pytest
import yaml

from pipeline import configcheck
from tests.config_util import assert_rejected_naming
from tests.workflow_util import ROOT, copy_project, snakemake, write_config

SCHEMA = configcheck.load_config_schema(ROOT / "config" / "schema.yaml")


def shipped() -> dict:
    with open(ROOT / "config" / "config.yaml", encoding="utf-8") as handle:
        return yaml.safe_load(handle)


def _set(dotted: str, value):
    """A mutation that sets ``dotted`` (a.b.c; list items by index) to ``value``."""

    def mutate(config):
        *parents, last = dotted.split(".")
        node = config
        for part in parents:
            node = node[int(part)] if isinstance(node, list) else node[part]
        assert (int(last) if isinstance(node, list) else last) in (
            range(len(node)) if isinstance(node, list) else node
        ), f"catalogue key {dotted} is not in the shipped config"
        node[int(last) if isinstance(node, list) else last] = value

    return mutate


def _drop(dotted: str):
    def mutate(config):
        *parents, last = dotted.split(".")
        node = config
        for part in parents:
            node = node[part]
        assert last in node, f"catalogue key {dotted} is not in the shipped config"
        del node[last]

    return mutate


def _add(dotted: str, value):
    def mutate(config):
        *parents, last = dotted.split(".")
        node = config
        for part in parents:
            node = node[part]
        node[last] = value

    return mutate


# (case id, mutation, fragments the message must contain: the key, then the constraint)
CATALOGUE = [
    # wrong types
    (
        "length as a list",
        _set("sizing.stick_length_m", [1000.0]),
        ["sizing.stick_length_m", "type"],
    ),
    ("length as a boolean", _set("sizing.stick_length_m", True), ["sizing.stick_length_m", "type"]),
    ("length as null", _set("booms.length_ft", None), ["booms.length_ft", "type"]),
    (
        "integer given a fraction",
        _set("loads.max_simultaneous_thrusters", 2.5),
        ["loads.max_simultaneous_thrusters", "integer"],
    ),
    (
        "epoch given a float",
        _set("report.source_date_epoch", 517968000.5),
        ["report.source_date_epoch", "integer"],
    ),
    ("block given a string", _set("foil", "defaults"), ["foil", "object"]),
    (
        "flag given a string",
        _set("sizing.downstream_mass_includes_elements", "yes"),
        ["sizing.downstream_mass_includes_elements", "boolean"],
    ),
    # strings for numbers
    (
        "number as a string",
        _set("sizing.density_kg_per_m3", "1522"),
        ["sizing.density_kg_per_m3", "type"],
    ),
    ("number with its unit", _set("loads.thrust_n", "10 N"), ["loads.thrust_n", "type"]),
    ("number in words", _set("booms.altitude_km", "six thousand"), ["booms.altitude_km", "type"]),
    # zero and negative lengths and masses
    (
        "zero length",
        _set("sizing.stick_length_m", 0.0),
        ["sizing.stick_length_m", "exclusiveMinimum"],
    ),
    ("negative length", _set("booms.length_ft", -750.0), ["booms.length_ft", "exclusiveMinimum"]),
    (
        "negative thickness",
        _set("foil.foil_thickness_m", -2.54e-5),
        ["foil.foil_thickness_m", "exclusiveMinimum"],
    ),
    (
        "zero density",
        _set("sizing.density_kg_per_m3", 0),
        ["sizing.density_kg_per_m3", "exclusiveMinimum"],
    ),
    (
        "negative mass per length",
        _set("sizing.element_mass_per_length_kg_per_m", -0.82),
        ["sizing.element_mass_per_length_kg_per_m", "minimum"],
    ),
    ("zero thrust", _set("loads.thrust_n", 0.0), ["loads.thrust_n", "exclusiveMinimum"]),
    (
        "negative spin rate",
        _set("loads.table_spin_rate_rad_s", -0.01),
        ["loads.table_spin_rate_rad_s", "minimum"],
    ),
    # angles out of range
    (
        "diagonal angle at 90 deg",
        _set("sizing.diagonal_angle_deg", 90.0),
        ["sizing.diagonal_angle_deg", "exclusiveMaximum"],
    ),
    (
        "negative half angle",
        _set("booms.v_half_angle_deg", -22.5),
        ["booms.v_half_angle_deg", "exclusiveMinimum"],
    ),
    (
        "fold angle past 90 deg",
        _set("foil.figure5_theta0_deg", 120.0),
        ["foil.figure5_theta0_deg", "exclusiveMaximum"],
    ),
    (
        "angle in a list out of range",
        _set("foil.figure2_theta0_deg.1", 95.0),
        ["foil.figure2_theta0_deg.1", "exclusiveMaximum"],
    ),
    (
        "sun angle past a turn",
        _set("booms.cases.b.sun_angle_deg", 400.0),
        ["booms.cases.b.sun_angle_deg", "maximum"],
    ),
    # NaN and infinities (YAML .nan, .inf, -.inf)
    ("NaN", _set("sizing.radius_m", math.nan), ["sizing.radius_m", "finite"]),
    ("+infinity", _set("booms.altitude_km", math.inf), ["booms.altitude_km", "finite"]),
    ("-infinity", _set("loads.circumradius_m", -math.inf), ["loads.circumradius_m", "finite"]),
    (
        "NaN in a list",
        _set("sizing.diagonal_angle_search_deg.0", math.nan),
        ["sizing.diagonal_angle_search_deg.0", "finite"],
    ),
    # unknown and missing keys, enums, list shapes
    (
        "misspelt key",
        _add("sizing.stick_lenght_m", 1000.0),
        ["sizing", "stick_lenght_m", "unknown key"],
    ),
    ("unknown block", _add("sizng", {}), ["sizng", "unknown key"]),
    ("missing key", _drop("sizing.radius_m"), ["sizing", "radius_m", "missing key"]),
    (
        "missing nested key",
        _drop("booms.solver.max_nodes"),
        ["booms.solver", "max_nodes", "missing key"],
    ),
    ("missing block", _drop("loads"), ["loads", "missing key"]),
    (
        "value outside an enum",
        _set("sizing.mass_ratio_mode", "sometimes"),
        ["sizing.mass_ratio_mode", "enum"],
    ),
    (
        "list too short",
        _set("sizing.diagonal_angle_search_deg", [20.0]),
        ["sizing.diagonal_angle_search_deg", "minItems"],
    ),
    (
        "thrust sign not -1, 0, 1",
        _set("loads.point6_thrust_signs", [1, 2, 0]),
        ["loads.point6_thrust_signs.1", "enum"],
    ),
    (
        "node outside the truss",
        _set("loads.thesis_search_nodes", [3, 6, 10]),
        ["loads.thesis_search_nodes.2", "maximum"],
    ),
]


def test_the_catalogue_is_large_and_distinct():
    ids = [case[0] for case in CATALOGUE]
    assert len(ids) >= 20 and len(set(ids)) == len(ids)


@pytest.mark.parametrize(("case", "mutate", "named"), CATALOGUE, ids=[c[0] for c in CATALOGUE])
def test_each_bad_value_is_named_with_its_constraint(case, mutate, named):
    config = copy.deepcopy(shipped())
    mutate(config)
    found, text = assert_rejected_naming(config, SCHEMA, named, case)
    # One problem, one message: the bad key is not buried under unrelated complaints.
    assert all(named[0].split(".")[0] in line for line in found), text


def test_a_config_that_is_not_a_mapping_is_refused():
    for bad in (None, [], "config", 3):
        found = configcheck.problems(bad, SCHEMA)
        assert found and "mapping" in found[0]


def test_validate_raises_with_every_problem_listed(tmp_path):
    config = copy.deepcopy(shipped())
    config["sizing"]["stick_length_m"] = -1.0
    config["booms"]["length_ft"] = "long"
    with pytest.raises(configcheck.ConfigError) as caught:
        configcheck.validate(config, ROOT / "config" / "schema.yaml")
    text = str(caught.value)
    assert "2 problem(s)" in text
    assert "sizing.stick_length_m" in text and "booms.length_ft" in text


# --- through Snakemake ----------------------------------------------------------------------


def _tree(results) -> dict[str, str]:
    return {
        p.relative_to(results).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(results.rglob("*"))
        if p.is_file()
    }


@pytest.fixture(scope="module")
def project(tmp_path_factory):
    """A copy of the project with a results/ tree that stands for a finished build."""
    work = copy_project(tmp_path_factory.mktemp("bad-input") / "project")
    for rel in ("sizing/reproduced.csv", "report/report.pdf", "scorecard.csv"):
        path = work / "results" / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(f"stands for {rel}\n")
    return work


def _override(text: str):
    def write(work):
        path = work / "override.yaml"
        path.write_text(text)
        return ["--configfile", str(path)]

    return write


def _override_value(dotted: str, value):
    def write(work):
        config = copy.deepcopy(shipped())
        _set(dotted, value)(config)
        return ["--configfile", str(write_config(work, config))]

    return write


def _main_config(text: str):
    def write(work):
        (work / "config" / "config.yaml").write_text(text)
        return []

    return write


# (case id, how the bad input is given, fragments the output must contain)
COMMAND_LINE = [
    (
        "override contradicts the schema",
        _override("report:\n  source_date_epoch: yesterday\n"),
        ["report.source_date_epoch", "integer"],
    ),
    (
        "override with a negative length",
        _override("booms:\n  length_ft: -750.0\n"),
        ["booms.length_ft", "exclusiveMinimum"],
    ),
    (
        "override with YAML NaN",
        _override("sizing:\n  radius_m: .nan\n"),
        ["sizing.radius_m", "finite"],
    ),
    (
        "override with an unknown key",
        _override("loads:\n  thrust_lbf: 2.2\n"),
        ["loads", "thrust_lbf", "unknown key"],
    ),
    # Snakemake reads --configfile files before the Snakefile runs: its own words are all we get.
    (
        "override file is broken YAML",
        _override("report: [unclosed\n"),
        ["Config file is not valid JSON or YAML"],
    ),
    ("override file is a list", _override("- sizing\n"), ["keys at top level"]),
    (
        "override file with a full bad config",
        _override_value("sizing.stick_length_m", 0.0),
        ["sizing.stick_length_m", "exclusiveMinimum"],
    ),
    ("empty config file", _main_config(""), ["config/config.yaml is empty"]),
    ("config file of comments only", _main_config("# nothing here\n"), ["config.yaml is empty"]),
    (
        "config file is broken YAML",
        _main_config("sizing:\n  radius_m: [1, 2\n"),
        ["config/config.yaml is not valid YAML at line 3, column 1"],
    ),
    (
        "config file is a list",
        _main_config("- sizing\n- booms\n"),
        ["config/config.yaml must be a mapping of blocks, got a list"],
    ),
    (
        "config file with a tab indent",
        _main_config("report:\n\tsource_date_epoch: 1\n"),
        ["config/config.yaml is not valid YAML at line 2"],
    ),
]


@pytest.mark.slow  # a Snakemake start per case; test_config.py keeps two in the fast suite
@pytest.mark.workflow
@pytest.mark.parametrize(("case", "give", "named"), COMMAND_LINE, ids=[c[0] for c in COMMAND_LINE])
def test_snakemake_refuses_before_any_job_and_results_stay(project, case, give, named):
    config_file = project / "config" / "config.yaml"
    original = config_file.read_text()
    before = _tree(project / "results")
    try:
        args = give(project)
        proc = snakemake(project, *args, check=False)
    finally:
        config_file.write_text(original)
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0, f"{case}: the build started:\n{text[-2000:]}"
    for fragment in named:
        assert fragment in text, f"{case}: output does not name {fragment!r}:\n{text[-3000:]}"
    assert "rule " not in text and "Select jobs to execute" not in text, f"{case}: a job ran"
    assert _tree(project / "results") == before, f"{case}: results/ changed"


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("", "is empty"),
        ("# only a comment\n", "is empty"),
        ("a: [1, 2\n", "is not valid YAML at line 2, column 1"),
        ("a:\n\tb: 1\n", "is not valid YAML at line 2, column 1"),
        ("- a\n- b\n", "must be a mapping of blocks, got a list"),
        ("just words\n", "must be a mapping of blocks, got a str"),
    ],
)
def test_a_bad_config_file_is_named_with_the_place_of_the_fault(tmp_path, text, fragment):
    path = tmp_path / "cfg.yaml"
    path.write_text(text)
    with pytest.raises(configcheck.ConfigError) as caught:
        configcheck.load_config_file(path)
    assert str(path) in str(caught.value) and fragment in str(caught.value), str(caught.value)


def test_a_missing_or_undecodable_config_file_is_named(tmp_path):
    with pytest.raises(
        configcheck.ConfigError, match=r"cannot read configuration file .*nope\.yaml"
    ):
        configcheck.load_config_file(tmp_path / "nope.yaml")
    latin = tmp_path / "latin.yaml"
    latin.write_bytes("a: caf\xe9\n".encode("latin-1"))
    with pytest.raises(configcheck.ConfigError, match="cannot read configuration file"):
        configcheck.load_config_file(latin)


def test_a_good_config_file_is_read_as_its_mapping():
    assert configcheck.load_config_file(ROOT / "config" / "config.yaml") == shipped()


# --- the validator's own contract (what mutation testing of pipeline.configcheck asked for) ---


def test_broken_yaml_message_carries_the_parsers_reason(tmp_path):
    path = tmp_path / "cfg.yaml"
    path.write_text("a: [1, 2\n")
    with pytest.raises(configcheck.ConfigError) as caught:
        configcheck.load_config_file(path)
    # libyaml's wording ("did not find expected ...") or PyYAML's ("expected ..., but got ...").
    message = str(caught.value)
    assert "is not valid YAML at line 2, column 1: " in message
    assert (
        message.split("column 1: ", 1)[1]
        .rstrip()
        .startswith(("did not find expected ',' or ']'", "expected ',' or ']'"))
    )


def test_messages_name_the_top_level_the_type_and_the_kind_of_input():
    found = configcheck.problems({**shipped(), "sizng": {}}, SCHEMA)
    assert any(line.startswith("key '<top level>': Additional properties") for line in found)
    config = copy.deepcopy(shipped())
    config["booms"]["length_ft"] = "long"
    (line,) = configcheck.problems(config, SCHEMA)
    assert line == (
        "key 'booms.length_ft' = 'long': 'long' is not of type 'number' "
        "(constraint: must be of type 'number')"
    )
    assert configcheck.problems(None, SCHEMA) == [
        "configuration must be a mapping of blocks, got NoneType"
    ]
    assert configcheck.problems([1], SCHEMA)[0].endswith("got list")


def test_validate_lists_each_problem_on_its_own_line():
    config = copy.deepcopy(shipped())
    config["sizing"]["stick_length_m"] = -1.0
    config["booms"]["length_ft"] = "long"
    with pytest.raises(configcheck.ConfigError) as caught:
        configcheck.validate(config, ROOT / "config" / "schema.yaml")
    lines = str(caught.value).split("\n")
    assert lines[0] == "invalid configuration (2 problem(s)):"
    assert lines[1].startswith("  - key 'booms.length_ft'")
    assert lines[2].startswith("  - key 'sizing.stick_length_m' = -1.0")


def _schema_tree(tmp_path, top: str, files: dict[str, str]):
    (tmp_path / "schema.yaml").write_text(top)
    for name, text in files.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text)
    return configcheck.load_config_schema(tmp_path / "schema.yaml")


def test_references_resolve_through_definitions_lists_and_escaped_names(tmp_path):
    schema = _schema_tree(
        tmp_path,
        "type: object\nrequired: [extra]\nproperties:\n  a: {$ref: schema/a.yaml}\n",
        {
            "schema/a.yaml": (
                "type: object\n"
                "$defs:\n"
                "  pos: {$ref: '#/$defs/base'}\n"  # a definition that points to another
                "  base: {type: number, exclusiveMinimum: 0}\n"
                "  'odd/na~me': {type: string}\n"
                "  shared: {$ref: common.yaml}\n"  # a definition that points to a file
                "properties:\n"
                "  x: {$ref: '#/$defs/pos'}\n"
                "  s: {$ref: '#/$defs/odd~1na~0me'}\n"
                "  c: {$ref: '#/$defs/shared'}\n"
                "  l: {anyOf: [{$ref: common.yaml}, {$ref: '#/$defs/base'}]}\n"
            ),
            "schema/common.yaml": "type: integer\nmaximum: 3\n",
        },
    )
    assert schema["required"] == ["a", "extra"]
    block = schema["properties"]["a"]
    assert "$defs" not in block
    assert block["properties"]["x"] == {"type": "number", "exclusiveMinimum": 0}
    assert block["properties"]["s"] == {"type": "string"}
    assert block["properties"]["c"] == {"type": "integer", "maximum": 3}
    assert block["properties"]["l"]["anyOf"][0] == {"type": "integer", "maximum": 3}
    good = {"a": {"x": 1.0, "s": "t", "c": 2, "l": 1}, "extra": 1}
    assert configcheck.problems(good, schema) == []
    bad = {"a": {"x": 0.0, "s": 1, "c": 9, "l": "q"}, "extra": 1}
    found = "\n".join(configcheck.problems(bad, schema))
    for key in ("a.x", "a.s", "a.c", "a.l"):
        assert f"key '{key}'" in found, found


def test_a_file_with_a_control_character_is_named_without_a_position(tmp_path):
    path = tmp_path / "cfg.yaml"
    path.write_text("a: 1\nb: \x07\n")
    with pytest.raises(configcheck.ConfigError) as caught:
        configcheck.load_config_file(path)
    text = str(caught.value)
    assert text.startswith(f"configuration file {path} is not valid YAML: ")
    assert "unacceptable character" in text


def test_a_schema_without_properties_requires_only_what_it_lists(tmp_path):
    (tmp_path / "schema.yaml").write_text("type: object\nrequired: [a]\n")
    schema = configcheck.load_config_schema(tmp_path / "schema.yaml")
    assert schema["required"] == ["a"]
    assert configcheck.problems({}, schema) == [
        "key '<top level>': 'a' is a required property (missing key)"
    ]
