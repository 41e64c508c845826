"""The loads script end to end on fixture upstream files: the downstream contract and the
scorecard coverage (slow: runs the whole stage once, about 4 s)."""

import json
import runpy
import types
from pathlib import Path

import pandas as pd
import pytest
import yaml

from pipeline.scoring import rounds_to_printed
from tests.published import published
from tests.snakemake_rules import rule_table
from tests.workflow_util import ROOT

# Fixture upstream outputs: m_s = 1191 kg is the thesis's truss stick (seed 000 Sec. 4.2) and
# 12 rev/hr its selected spin rate (seed 000 ch. 3); geometry as in config block `loads`.
STICK = {"stick_mass_kg": 1191.0, "radius_m": 577.35, "stick_length_m": 1000.0}
SPIN = {"spin_rate_rev_per_hr": 12.0, "spin_rate_rad_s": 0.020943951023931952}


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    work = tmp_path_factory.mktemp("loads")
    (work / "stick.json").write_text(json.dumps(STICK))
    (work / "spin.json").write_text(json.dumps(SPIN))
    names = rule_table()["loads"]["output"]
    out = {k: str(work / v.removeprefix("results/loads/")) for k, v in names.items()}
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["loads"]
    sm = types.SimpleNamespace(
        input=types.SimpleNamespace(
            stick_design=str(work / "stick.json"),
            spin=str(work / "spin.json"),
            published=str(ROOT / "workflow/resources/published/loads.csv"),
            c11_printed=str(ROOT / "workflow/resources/loads/table_c11_printed.csv"),
            ledger_text=str(ROOT / "paper/ledger/loads.yaml"),
            notes_text=str(ROOT / "paper/notes/loads.yaml"),
        ),
        output=types.SimpleNamespace(**out),
        params=types.SimpleNamespace(cfg=cfg),
    )
    script = ROOT / "workflow" / "scripts" / "loads.py"
    runpy.run_path(str(script), run_name="loads_stage")["main"](sm)
    return {k: Path(v) for k, v in out.items()}


@pytest.mark.slow
def test_design_loads_contract(outputs):
    design = json.loads(outputs["design"].read_text())
    for key in ("convention", "factor", "stick_n", "cross_n", "diagonal_n"):
        assert key in design
    assert design["convention"] == "thesis" and design["factor"] == 3.0
    # The thesis's design loads are 3 x the worst compressions of Sec. 4.3.2 (13.32 N = 3 x
    # 4.44; 17.26 N printed for 3 x 5.75, Sec. 4.4); ours are 3 x the same combinations
    # computed exactly (-T and -5.7575 N), as the reproduced rows carry them (ten digits).
    rep = pd.read_csv(outputs["reproduced"]).set_index("id").reproduced
    for member, row in (
        ("stick_n", "S432_stick"),
        ("cross_n", "S432_cross"),
        ("diagonal_n", "S432_diag"),
    ):
        assert design[member] == pytest.approx(3.0 * abs(rep[row]), rel=5e-10, abs=0.0), member
    loads, members = published("loads"), published("members")
    cross, diagonal = (3.0 * loads[row]["value"] for row in ("S432_cross", "S432_diag"))
    assert rounds_to_printed(cross, members["s442_load_cross"]["published"])
    # 3 x 5.75 is 17.25: the printed 17.26 is a slip of the source's (ledger members-design-loads)
    assert not rounds_to_printed(diagonal, members["s443_load_diagonal"]["published"])
    exact = design["variants"]["exact"]
    assert exact["diagonal_n"] > design["diagonal_n"] and exact["stick_n"] > design["stick_n"]


@pytest.mark.slow
def test_every_published_value_is_reproduced_and_explained(outputs):
    published = pd.read_csv(ROOT / "workflow/resources/published/loads.csv", dtype=str)
    reproduced = pd.read_csv(outputs["reproduced"], dtype={"id": str, "ledger": str})
    assert set(published["id"]) == set(reproduced["id"])
    ledger_ids = {e["id"] for e in json.loads(outputs["ledger"].read_text())}
    used = set(reproduced["ledger"].dropna())
    assert used <= ledger_ids
