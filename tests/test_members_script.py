"""The members script end to end on fixtures of its two upstream files (no Snakemake run)."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path
from types import SimpleNamespace

import pandas as pd
import pytest
import yaml

from pipeline.io import SIGNIFICANT_DIGITS
from tests.members_fixture import stick_fixture
from tests.published import published
from tests.snakemake_rules import rule_table

ROOT = Path(__file__).resolve().parents[1]
# the rule's outputs, as Snakemake parses the rule: file names under results/members/
OUTPUTS = {
    k: v.removeprefix("results/members/") for k, v in rule_table()["members"]["output"].items()
}


def loads_fixture(with_alternative):
    """design_loads.json: 3 x the printed worst cases (4.50, 4.44, 5.75 N; sec. 4.3.2) as the
    thesis rounds them in sec. 4.4 (13.32 N, 17.26 N)."""
    loads = {
        "convention": "thesis",
        "factor": 3.0,
        "stick_n": 13.5,
        "cross_n": 13.32,
        "diagonal_n": 17.26,
    }
    if with_alternative:  # the loads stage's layout; the "exact" numbers are made up here
        exact = {
            "convention": "exact",
            "factor": 1.0,
            "stick_n": 13.6,
            "cross_n": 13.5,
            "diagonal_n": 17.4,
        }
        loads["variants"] = {"thesis": dict(loads), "exact": exact}
    return loads


class Namespace(SimpleNamespace):
    """Snakemake's input and output: attributes and items."""

    def __getitem__(self, name):
        return getattr(self, name)


def load_script():
    spec = importlib.util.spec_from_file_location(
        "members_script", ROOT / "workflow/scripts/members.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def run(tmp_path, cfg=None, with_alternative=False, stick=None, loads=None, draw=False):
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    (tmp_path / "loads.json").write_text(json.dumps(loads or loads_fixture(with_alternative)))
    (tmp_path / "stick.json").write_text(json.dumps(stick or stick_fixture()))
    sm = SimpleNamespace(
        input=Namespace(
            loads=tmp_path / "loads.json",
            stick=tmp_path / "stick.json",
            published=ROOT / "workflow/resources/published/members.csv",
            published_loads=ROOT / "workflow/resources/published/loads.csv",
            ledger_text=ROOT / "paper/ledger/members.yaml",
            notes_text=ROOT / "paper/notes/members.yaml",
            macros_text=ROOT / "paper/macros/members.yaml",
        ),
        output=Namespace(**{k: tmp_path / "out" / v for k, v in OUTPUTS.items()}),
        params=SimpleNamespace(cfg=cfg or config["members"]),
    )
    (tmp_path / "out").mkdir()
    script = load_script()
    figures = script.presentation.FIGURES
    if not draw:  # the numbers do not need the PDFs: skip rendering, which dominates the time
        script.presentation.FIGURES = {}
    try:
        script.main(sm)
    finally:
        script.presentation.FIGURES = figures
    return tmp_path / "out"


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    return run(tmp_path_factory.mktemp("members"), with_alternative=True, draw=True)


def test_every_published_value_is_reproduced_or_explained(outputs):
    rep = pd.read_csv(outputs / "reproduced.csv", dtype=str, keep_default_na=False)
    ledger_ids = {e["id"] for e in json.loads((outputs / "ledger.json").read_text())}
    assert set(rep.id) == set(published("members"))
    assert set(rep.ledger) - {""} <= ledger_ids
    from pipeline.scoring import read_published, score

    card = score(
        read_published(ROOT / "workflow/resources/published/members.csv"),
        pd.read_csv(outputs / "reproduced.csv", dtype={"ledger": str, "note": str}),
        sorted(ledger_ids),
        "members",
    )
    assert (card.status != "mismatch").all(), card[card.status == "mismatch"]
    # Only the diagonal member's radii and load are explained rather than matched: its mass is
    # the roll-up of the printed radii, the cross member follows its printed load.
    explained = set(card.loc[card.status == "explained", "id"])
    assert explained <= {"s443_rl_diagonal", "s443_rd_diagonal", "s443_load_diagonal"}
    status = card.set_index("id").status
    assert status["s443_mass_diagonal"] == "match"
    for rid in ("s442_load_cross", "s442_rl_cross", "s442_rd_cross", "s442_mass_cross"):
        assert status[rid] == "match"


def test_diagonal_mass_is_the_roll_up_of_the_printed_radii(outputs):
    rep = pd.read_csv(outputs / "reproduced.csv").set_index("id")
    pub = published("members")
    got = rep.loc["s443_mass_diagonal", "reproduced"]
    from lss import members_truss as truss

    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())["members"]
    args = (
        pub["s443_length_diagonal"]["value"],
        pub["s443_bays_diagonal"]["value"],
        pub["s443_phi_diagonal"]["value"],
    )
    rods = (config["truss_density_kg_per_m3"], config["joint_mass_fraction_1"])
    radii = (pub["s443_rl_diagonal"]["value"] * 1e-3, pub["s443_rd_diagonal"]["value"] * 1e-3)
    # reproduced.csv carries ten significant digits
    assert got == pytest.approx(truss.rolled_up_mass(*args, *radii, *rods), rel=1e-9)
    # The tolerance is what the radii's printed digits (half a unit of 0.001 mm) leave the mass.
    lo = truss.rolled_up_mass(*args, *(r - 0.5e-6 for r in radii), *rods)
    hi = truss.rolled_up_mass(*args, *(r + 0.5e-6 for r in radii), *rods)
    half_width = max(hi - got, got - lo) / got
    tol = pub["s443_mass_diagonal"]["tol"]
    assert half_width <= tol < 1.01 * half_width
    assert lo <= pub["s443_mass_diagonal"]["value"] <= hi
    ledger = {e["id"]: e for e in json.loads((outputs / "ledger.json").read_text())}
    assert rep.loc["s443_mass_diagonal", "ledger"] == "members-diagonal-mass-from-radii"
    assert "209.49 kg" in ledger["members-diagonal-mass-from-radii"]["finding"]


def test_members_json_follows_the_contract(outputs):
    members = json.loads((outputs / "members.json").read_text())["members"]
    assert set(members) == {"stick", "cross", "diagonal", "tension"}
    keys = {
        "length_m",
        "count",
        "A_m2",
        "I_m4",
        "mass_per_length_kg_per_m",
        "mass_kg",
        "E_pa",
        "rods",
    }
    for kind, rec in members.items():
        assert keys <= set(rec), kind
        assert rec["rods"] and all(
            {"role", "diameter_m", "count", "length_m"} <= set(r) for r in rec["rods"]
        )
    assert members["cross"]["count"] == 9 and members["diagonal"]["count"] == 6
    assert members["tension"]["count"] == 6
    # Table 5-1 uses the vibrating mass per length: stick structure plus antenna elements.
    assert members["stick"]["mass_per_length_kg_per_m"] == pytest.approx(12.573)
    cross = members["cross"]
    assert cross["mass_per_length_kg_per_m"] * cross["length_m"] == pytest.approx(cross["mass_kg"])
    assert cross["spin_tension_n"] == pytest.approx(367.7, rel=5e-4)  # seed 000 sec. 5.1


# the writers' CSV digits: half a unit of the last, twice where two rounded numbers combine
HALF_UNIT = 0.5 * 10.0 ** (1 - SIGNIFICANT_DIGITS)


def test_alternative_loads_are_costed(outputs):
    """The convention in force is the design of members.json; each convention's support truss is
    its 9 cross and 6 diagonal members, and the larger exact loads cost the difference."""
    members = json.loads((outputs / "members.json").read_text())["members"]
    alt = pd.read_csv(outputs / "load_conventions.csv").set_index("convention")
    assert set(alt.index) == {"thesis", "exact"} and alt.in_force["thesis"]
    thesis, exact = alt.loc["thesis"], alt.loc["exact"]
    for kind, column in (("cross", "cross"), ("diagonal", "diagonal")):
        assert thesis[f"{column}_load_n"] == pytest.approx(members[kind]["design_load_n"])
        assert thesis[f"{column}_mass_kg"] == pytest.approx(
            members[kind]["mass_kg"], rel=HALF_UNIT, abs=0.0
        )
        assert exact[f"{column}_load_n"] > thesis[f"{column}_load_n"]
        assert exact[f"{column}_mass_kg"] > thesis[f"{column}_mass_kg"]  # heavier members
    for row in (thesis, exact):
        truss = members["cross"]["count"] * row.cross_mass_kg
        truss += members["diagonal"]["count"] * row.diagonal_mass_kg
        assert row.support_truss_mass_kg == pytest.approx(truss, rel=2 * HALF_UNIT, abs=0.0)
    change = exact.support_truss_mass_kg - thesis.support_truss_mass_kg
    # a difference of two rounded masses: half a unit of each
    rounding = HALF_UNIT * (exact.support_truss_mass_kg + thesis.support_truss_mass_kg)
    assert exact.change_vs_in_force_kg == pytest.approx(change, rel=0.0, abs=rounding)
    assert thesis.change_vs_in_force_kg == 0.0


def test_budget_rows_are_the_designed_members_and_sum_to_the_total(outputs):
    members = json.loads((outputs / "members.json").read_text())["members"]
    budget = pd.read_csv(outputs / "mass_budget.csv").set_index("item")
    rows = {
        "antenna sticks (structure)": "stick",
        "tension-compression cross members": "cross",
        "diagonal members": "diagonal",
        "tension-only cross members": "tension",
    }
    for item, kind in rows.items():
        row = budget.loc[item]
        assert row["count"] == members[kind]["count"], item
        assert row.unit_mass_kg == pytest.approx(members[kind]["mass_kg"], rel=HALF_UNIT, abs=0.0)
        assert row.mass_kg == pytest.approx(row["count"] * row.unit_mass_kg, rel=2 * HALF_UNIT)
    stick = members["stick"]
    elements = budget.loc["antenna elements"]
    assert elements.unit_mass_kg == pytest.approx(
        stick["element_mass_per_length_kg_per_m"] * stick["length_m"], rel=HALF_UNIT, abs=0.0
    )
    parts = budget.drop("total")
    total = budget.mass_kg["total"]
    assert total == pytest.approx(parts.mass_kg.sum(), rel=2 * HALF_UNIT, abs=0.0)
    shares = (100 * parts.mass_kg / total).to_numpy()
    assert parts.share_percent.to_numpy() == pytest.approx(shares, rel=2 * HALF_UNIT, abs=0.0)
    for fig in ("cross_mass_vs_bays.pdf", "diagonal_mass_vs_bays.pdf"):
        assert (outputs / fig).read_bytes().startswith(b"%PDF"), fig


def test_changed_parameter_changes_the_design(tmp_path):
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())["members"]
    cfg = {**config, "imperfection_ratio_1": 2 * config["imperfection_ratio_1"]}
    out = run(tmp_path, cfg=cfg)
    base = pd.read_csv(out / "compare.csv")
    assert (base.loc[base.quantity == "m (kg)", "difference (%)"] > 10).all()


def test_inconsistent_sizing_geometry_is_refused(tmp_path):
    from lss.errors import DesignError

    stick = {**stick_fixture(), "radius_m": 600.0}
    with pytest.raises(DesignError, match="radius"):
        run(tmp_path, stick=stick)


def test_loads_other_than_the_printed_ones_are_explained(tmp_path):
    """Loads a little above the printed ones (3 x 4.45 N and 3 x 5.7575 N, the unrounded worst
    cases of the loads stage's thesis convention) move the cross member off the printed digits;
    the ledger names the loads, and the design at the printed loads matches."""
    from pipeline.scoring import read_published, score

    loads = {
        "convention": "thesis",
        "factor": 3.0,
        "stick_n": 13.5,
        "cross_n": 13.35,
        "diagonal_n": 17.2725,
    }
    (tmp_path / "in").mkdir()
    out = run(tmp_path / "in", loads=loads)
    ledger = json.loads((out / "ledger.json").read_text())
    assert "members-design-loads" in {e["id"] for e in ledger}
    card = score(
        read_published(ROOT / "workflow/resources/published/members.csv"),
        pd.read_csv(out / "reproduced.csv", dtype={"ledger": str, "note": str}),
        [e["id"] for e in ledger],
        "members",
    )
    assert (card.status != "mismatch").all(), card[card.status == "mismatch"]
    cmp = pd.read_csv(out / "compare.csv")
    cross = cmp[cmp.member == "cross"].set_index("quantity")
    assert cross.loc["m (kg)", "at thesis's inputs"] == pytest.approx(146.6, abs=0.05)


def test_ledger_is_named_only_where_its_evidence_holds(tmp_path):
    """With a much smaller bow the published diagonal mass becomes attainable, so the finding
    'does not follow from its stated inputs' no longer explains the diagonal rows."""
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())["members"]
    out = run(tmp_path, cfg={**config, "imperfection_ratio_1": 0.001})
    rep = pd.read_csv(out / "reproduced.csv", dtype=str, keep_default_na=False).set_index("id")
    assert "members-diagonal-inputs" not in set(rep.ledger)
    finding = next(
        e["finding"]
        for e in json.loads((out / "ledger.json").read_text())
        if e["id"] == "members-diagonal-inputs"
    )
    assert "attainable" in finding


def test_design_loads_follow_the_thesis_procedure_where_its_printed_numbers_allow(outputs):
    """3 x the printed sec. 4.3.2 compression (loads.csv) gives the printed cross load; for the
    diagonal it gives 17.25 N, not the printed 17.26 N, which is 3 x an unprinted compression
    that rounds to the printed 5.75 N: explained, with the band in the ledger."""
    rep = pd.read_csv(outputs / "reproduced.csv", dtype={"ledger": str}, keep_default_na=False)
    rep = rep.set_index("id")
    loads_pub = published("loads")
    assert rep.loc["s442_load_cross", "reproduced"] == pytest.approx(
        3 * loads_pub["S432_cross"]["value"], rel=1e-12
    )
    assert rep.loc["s443_load_diagonal", "reproduced"] == pytest.approx(
        3 * loads_pub["S432_diag"]["value"], rel=1e-12
    )
    assert rep.loc["s443_load_diagonal", "ledger"] == "members-design-loads"
    finding = next(
        e["finding"]
        for e in json.loads((outputs / "ledger.json").read_text())
        if e["id"] == "members-design-loads"
    )
    assert "between 5.7517 and 5.7550 N" in finding
