"""Bad configuration is rejected before any job runs, naming the key and the constraint."""

import copy
import math

import pytest
import yaml

from pipeline import configcheck
from tests.config_util import assert_rejected_naming
from tests.workflow_util import ROOT, copy_project, override_args, snakemake, stages, write_config

SCHEMA = configcheck.load_config_schema(ROOT / "config" / "schema.yaml")


def _config():
    with open(ROOT / "config" / "config.yaml", encoding="utf-8") as handle:
        return yaml.safe_load(handle)


def test_shipped_config_is_valid():
    assert configcheck.problems(_config(), SCHEMA) == []


def test_every_block_has_a_schema_and_every_stage_a_block():
    config = _config()
    assert set(SCHEMA["properties"]) == set(config)
    for stage in stages():
        assert stage in config, f"stage {stage} has no config block"
        block = SCHEMA["properties"][stage]
        assert block.get("additionalProperties") is False, f"schema of {stage} admits unknown keys"
        assert set(block.get("required", [])) == set(block["properties"]), (
            f"schema of {stage}: every key must be required"
        )


def _first_number(block):
    for key, value in block.items():
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return key
    return None


def _mutations():
    config = _config()
    yield "unknown top-level block", ["bogus"], lambda c: c.update(bogus={})
    yield "missing block", ["report"], lambda c: c.pop("report")
    yield (
        "negative epoch",
        ["report.source_date_epoch"],
        lambda c: c["report"].update(source_date_epoch=-1),
    )
    for stage, block in config.items():
        key = _first_number(block) if isinstance(block, dict) else None
        yield (
            f"{stage}: unknown key",
            [stage, "not_a_key"],
            lambda c, s=stage: c[s].update(not_a_key=1),
        )
        if key is None:
            continue
        dotted = f"{stage}.{key}"
        yield f"{dotted}: string", [dotted], lambda c, s=stage, k=key: c[s].update({k: "ten"})
        yield f"{dotted}: NaN", [dotted], lambda c, s=stage, k=key: c[s].update({k: math.nan})
        yield f"{dotted}: missing", [stage, key], lambda c, s=stage, k=key: c[s].pop(k)


@pytest.mark.parametrize(("case", "named", "mutate"), list(_mutations()), ids=lambda v: str(v))
def test_bad_values_are_named(case, named, mutate):
    config = copy.deepcopy(_config())
    mutate(config)
    assert_rejected_naming(config, SCHEMA, named, case)


@pytest.mark.workflow
def test_snakemake_refuses_bad_config_and_writes_nothing(tmp_path):
    work = copy_project(tmp_path / "project")
    config = _config()
    config["report"]["source_date_epoch"] = "yesterday"
    override = write_config(work, config)
    proc = snakemake(work, *override_args(override), check=False)
    assert proc.returncode != 0
    assert "report.source_date_epoch" in proc.stderr + proc.stdout
    assert "integer" in proc.stderr + proc.stdout
    assert not (work / "results").exists()


@pytest.mark.workflow
def test_broken_yaml_is_refused(tmp_path):
    work = copy_project(tmp_path / "project")
    bad = work / "broken.yaml"
    bad.write_text("report: [unclosed\n")
    proc = snakemake(work, "-n", *override_args(bad), check=False)
    assert proc.returncode != 0
    assert not (work / "results").exists()


def test_schema_files_may_use_their_own_definitions(tmp_path):
    (tmp_path / "schema").mkdir()
    (tmp_path / "schema.yaml").write_text("type: object\nproperties:\n  a: {$ref: schema/a.yaml}\n")
    (tmp_path / "schema" / "a.yaml").write_text(
        "type: object\n$defs:\n  pos: {type: number, exclusiveMinimum: 0}\n"
        "properties:\n  x: {$ref: '#/$defs/pos'}\n"
    )
    schema = configcheck.load_config_schema(tmp_path / "schema.yaml")
    assert configcheck.problems({"a": {"x": 1.0}}, schema) == []
    found = configcheck.problems({"a": {"x": -1.0}}, schema)
    assert found and "a.x" in found[0]
