"""The design part in the build: a design change re-runs only the design's dependants, and the
reproduction is the same, byte for byte, whatever design is configured."""

from __future__ import annotations

import pytest
import yaml

from tests.workflow_util import ROOT, artefact_hashes, copy_project, planned_rules, snakemake

EXAMPLE = "config/designs/compact-8ghz.yaml"
# The part of results/ that belongs to the design: the design rules and the trade study around it.
DESIGN_DIRS = ("design/", "trade/")
# What follows every design change: the provenance (it records the design), the report and the
# copy of the last good build.
REPORT_RULES = {"provenance", "report", "last_good"}


def _design_with(tmp_path, section, key, value):
    block = yaml.safe_load((ROOT / "config" / "design.yaml").read_text())
    block["design"][section][key] = value
    path = tmp_path / "design.yaml"
    path.write_text(yaml.safe_dump(block, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    work = copy_project(tmp_path_factory.mktemp("design-build") / "project")
    snakemake(work)
    return work


@pytest.mark.slow
@pytest.mark.parametrize(
    ("section", "key", "value", "parts"),
    [
        # the environment part alone reads the mission life; the structure stays the source's
        ("meteoroids", "mission_life_years", 15.0, {"design_environment"}),
        ("booms", "length_ft", 900.0, {"design_booms"}),
        # the spin section is read whole by the structure (its spin loads) and the trade
        (
            "spin",
            "attitude_adjustment_interval_days",
            3.5,
            {"design_structure", "design_environment"} | {"trade_sweep_chunk", "trade"},
        ),
    ],
)
def test_a_design_input_reruns_the_parts_that_read_it(built, tmp_path, section, key, value, parts):
    path = _design_with(tmp_path, section, key, value)
    planned = planned_rules(built, "--config", f"design={path}")
    assert planned == parts | {"design"} | REPORT_RULES


@pytest.mark.slow
def test_a_design_geometry_input_reruns_the_design_and_its_trade(built, tmp_path):
    path = _design_with(tmp_path, "geometry", "stick_length_m", 2000.0)  # eight segments
    planned = planned_rules(built, "--config", f"design={path}")
    assert {"design", "trade"} <= planned
    assert not planned & {"scorecard", "scorecard_page", "sizing", "members"}


@pytest.mark.slow
def test_the_reproduction_is_byte_identical_whatever_the_design(built, tmp_path):
    """The example design, built cold in a copy: every artefact outside the design part (the
    scorecard, the ledger, every stage's tables) equals the shipped design's build."""
    other = copy_project(tmp_path / "example")
    snakemake(other, "--config", f"design={EXAMPLE}")
    shipped, example = artefact_hashes(built), artefact_hashes(other)
    reproduction = [k for k in shipped if not k.startswith(DESIGN_DIRS) and "report/" not in k]
    assert reproduction == [
        k for k in example if not k.startswith(DESIGN_DIRS) and "report/" not in k
    ]
    assert "scorecard.csv" in reproduction and "ledger.csv" in reproduction
    differing = sorted(k for k in reproduction if shipped[k] != example[k])
    assert not differing, f"the design changed the reproduction: {differing}"
    scorecard = [k for k in shipped if k.startswith("report/scorecard")]
    assert scorecard and all(shipped[k] == example[k] for k in scorecard)
    # and the design part did follow the design
    for artefact in ("design/macros.tex", "design/headline.csv", "design/inputs.csv"):
        assert shipped[artefact] != example[artefact], artefact
    # every part of the example differs from the source's, so each ran for it
    assert {k for k in example if k.startswith("design/yours/")} == {
        f"design/yours/{part}.json" for part in ("structure", "vibration", "environment", "booms")
    }
