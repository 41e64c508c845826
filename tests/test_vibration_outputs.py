"""End-to-end run of the vibration script on fixture inputs: the thesis's own chapter 4 members
in the members.json form of CONTRIBUTING.md (slow: it runs the whole stage)."""

import json
import math
import runpy
from pathlib import Path
from types import SimpleNamespace

import pandas as pd
import pytest
import yaml

from pipeline.scoring import rounds_to_printed
from tests.snakemake_rules import rule_table
from tests.workflow_util import ROOT

E = 1.102e11  # seed 000 sec. 4.4.2
RHO = 1522.0


def truss(length, r_l, h, mass, count, tension=None):
    """A member record from the thesis's printed truss design (sec. 4.4.2, 4.4.3)."""
    a_l = math.pi * r_l**2
    rec = {
        "length_m": length,
        "count": count,
        "A_m2": 3 * a_l,
        "I_m4": a_l * h**2 / 2,
        "mass_per_length_kg_per_m": mass / length,
        "mass_kg": mass,
        "E_pa": E,
        "rods": [],
    }
    if tension is not None:
        rec["spin_tension_n"] = tension
    return rec


class Namespace(SimpleNamespace):
    """Snakemake's namespaces: attributes, and items by name."""

    def __getitem__(self, name):
        return getattr(self, name)


def fixtures(tmp_path):
    d, t = 6.452, 3.81e-4  # seed 000 sec. 4.2
    tube_a, tube_i = math.pi * d * t, math.pi * d**3 * t / 8
    tension = 367.7  # seed 000 sec. 5.1
    members = {
        "stick": {
            "length_m": 1000.0,
            "count": 3,
            "A_m2": tube_a,
            "I_m4": tube_i,
            "mass_per_length_kg_per_m": 12.573,
            "structural_mass_per_length_kg_per_m": 11.753,
            "mass_kg": 11753.0,
            "E_pa": E,
            "rods": [],
        },
        "cross": truss(1000.0, 2.622e-3, 1.634, 146.6, 9, tension),
        "diagonal": truss(math.hypot(1000.0, 500.0), 2.951e-3, 1.844, 207.8, 6),
        "tension": {
            "length_m": 1000.0,
            "count": 6,
            "A_m2": math.pi * 0.25e-6,
            "I_m4": math.pi * 1e-12 / 64,
            "mass_per_length_kg_per_m": 1.0e-3,
            "mass_kg": 1.0,
            "E_pa": 1.12e11,
            "spin_tension_n": tension,
            "rods": [],
        },
    }
    paths = {}
    for name, obj in (
        # the spin rate of the spin tensions: seed 000 ch. 3, 12 rev/hr
        ("members", {"members": members, "spin_rate_rad_s": 12 * 2 * math.pi / 3600}),
        ("stick", {"segment_length_m": 250.0, "stick_length_m": 1000.0, "radius_m": 577.35}),
    ):
        paths[name] = tmp_path / f"{name}.json"
        paths[name].write_text(json.dumps(obj))
    return paths


@pytest.mark.slow
def test_script_writes_every_published_row_and_valid_ledger(tmp_path):
    rule = rule_table()["vibration"]
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    outputs = {k: str(out_dir / v.rsplit("/", 1)[-1]) for k, v in rule["output"].items()}
    assert set(rule["params"]) == {"cfg", "wall_m", "joint_mass_fraction"}
    paths = fixtures(tmp_path)
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["vibration"]
    cfg["convergence_divisions_1"] = [1, 4]  # keep the test short
    full = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    sm = Namespace(
        params=Namespace(
            cfg=cfg,
            wall_m=full["sizing"]["wall_thickness_m"],
            joint_mass_fraction=full["members"]["joint_mass_fraction_1"],
        ),
        output=Namespace(**outputs),
        input=Namespace(
            published=str(ROOT / "workflow" / "resources" / "published" / "vibration.csv"),
            published_members=str(ROOT / "workflow" / "resources" / "published" / "members.csv"),
            published_sizing=str(ROOT / "workflow" / "resources" / "published" / "sizing.csv"),
            members=str(paths["members"]),
            stick=str(paths["stick"]),
            ledger_text=str(ROOT / "paper" / "ledger" / "vibration.yaml"),
            notes_text=str(ROOT / "paper" / "notes" / "vibration.yaml"),
        ),
    )
    # the adapter as Snakemake runs it: the module with ``snakemake`` among its globals
    runpy.run_path(
        str(ROOT / "workflow" / "scripts" / "vibration.py"), init_globals={"snakemake": sm}
    )

    published = pd.read_csv(ROOT / "workflow" / "resources" / "published" / "vibration.csv")
    reproduced = pd.read_csv(outputs["reproduced"]).fillna("")
    assert set(reproduced["id"]) == set(published["id"])
    ledger_ids = {e["id"] for e in json.loads(open(outputs["ledger"]).read())}
    named = set(reproduced["ledger"]) - {""}
    assert named <= ledger_ids
    # The thesis's own chapter 4 members reproduce Table 5-1's first row and the spin tension,
    # and its 27-DOF model every elastic mode of Table 5-3, each to the printed digits.
    rows = reproduced.set_index("id")["reproduced"].astype(float)
    printed = published.set_index("id")["published"].astype(str)
    keys = ["t51_cross_f1", "t51_diagonal_f1", "s51_spin_tension"]
    keys += [f"t53_mode{n:02d}" for n in range(7, 28)]
    for key in keys:
        assert rounds_to_printed(rows[key], printed[key]), key
    for path in outputs.values():
        assert Path(path).stat().st_size > 0, path
