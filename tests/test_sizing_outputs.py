"""The sizing adapter run end to end (workflow/scripts/sizing.py with the rule's inputs): its
files, the stick-design interface, reproduced rows and ledger as written."""

import json
import math
import runpy
import types

import pandas as pd
import pytest
import yaml

from lss.units import rev_per_hr_to_rad_s
from pipeline.io import INTERFACE_DIGITS
from tests.snakemake_rules import rule_table
from tests.workflow_util import ROOT

# the rule's outputs, as Snakemake parses the rule: file names under results/sizing/
OUTPUTS = {
    k: v.removeprefix("results/sizing/") for k, v in rule_table()["sizing"]["output"].items()
}


class Namespace(dict):
    __getattr__ = dict.__getitem__


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    out = tmp_path_factory.mktemp("sizing")
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["sizing"]
    rate = cfg["selected_spin_rate_rev_per_hr"]
    selection = out / "selection.json"
    selection.write_text(
        json.dumps({"spin_rate_rev_per_hr": rate, "spin_rate_rad_s": rev_per_hr_to_rad_s(rate)})
    )
    fake = types.SimpleNamespace(
        params=Namespace(cfg=cfg),
        input=Namespace(
            published=str(ROOT / "workflow" / "resources" / "published" / "sizing.csv"),
            selection=str(selection),
            ledger_text=str(ROOT / "paper" / "ledger" / "sizing.yaml"),
            notes_text=str(ROOT / "paper" / "notes" / "sizing.yaml"),
        ),
        output=Namespace({k: str(out / v) for k, v in OUTPUTS.items()}),
    )
    script = ROOT / "workflow" / "scripts" / "sizing.py"
    runpy.run_path(str(script), init_globals={"snakemake": fake}, run_name="__main__")
    return out


def test_the_adapter_writes_every_output_of_the_rule(outputs):
    for name in OUTPUTS.values():
        assert (outputs / name).stat().st_size > 0, name


def test_stick_design_has_the_contract_keys_and_consistent_values(outputs):
    design = json.loads((outputs / "stick_design.json").read_text())
    top = {
        "spin_rate_rad_s",
        "segment_length_m",
        "stick_length_m",
        "radius_m",
        "element_mass_per_length_kg_per_m",
        "tube",
        "truss",
        "design",
        "stick_mass_kg",
    }
    assert top <= design.keys()
    assert {"H_m", "t_m", "mass_kg", "A_m2", "I_m4"} <= design["tube"].keys()
    truss_keys = {"H_m", "bays", "phi_deg", "D_longeron_m", "D_diagonal_m", "t_m", "mass_kg"}
    assert truss_keys | {"A_m2", "I_m4"} <= design["truss"].keys()
    assert design["design"] in ("tube", "truss")
    # the thesis's downstream m_s (sec. 4.4.4): tube plus antenna elements, 12,573 kg
    assert round(design["stick_mass_kg"]) == 12573
    tube = design["tube"]
    # each of I, A and H is handed down at INTERFACE_DIGITS: half a unit of the last digit each,
    # four times over in I against A H^2
    half_unit = 0.5 * 10.0 ** (1 - INTERFACE_DIGITS)
    assert tube["I_m4"] == pytest.approx(tube["A_m2"] * tube["H_m"] ** 2 / 8, rel=4 * half_unit)
    # the thin-walled tube: A = pi H t, its mass rho A l; the stick's m_s adds the elements
    assert tube["A_m2"] == pytest.approx(math.pi * tube["H_m"] * tube["t_m"], rel=3 * half_unit)
    mass = design["density_kg_per_m3"] * tube["A_m2"] * design["stick_length_m"]
    assert tube["mass_kg"] == pytest.approx(mass, rel=2 * half_unit, abs=0.0)
    assert design["stick_structure_mass_kg"] == design[design["design"]]["mass_kg"]
    elements = design["element_mass_per_length_kg_per_m"] * design["stick_length_m"]
    assert design["element_mass_kg"] == pytest.approx(elements, rel=half_unit, abs=0.0)
    added = design["element_mass_kg"] if design["stick_mass_includes_elements"] else 0.0
    assert design["stick_mass_kg"] == pytest.approx(
        design["stick_structure_mass_kg"] + added, rel=2 * half_unit, abs=0.0
    )
    rate = design["spin_rate_rev_per_hr"]
    assert design["spin_rate_rad_s"] == pytest.approx(rev_per_hr_to_rad_s(rate), rel=half_unit)
    # the interface carries the values the scorecard scores (sec. 4.2's tube and truss)
    rep = pd.read_csv(outputs / "reproduced.csv").set_index("id").reproduced
    for key, got in (
        ("s42_tube_H", tube["H_m"]),
        ("s42_tube_ms", tube["mass_kg"]),
        ("s42_truss_Hs", design["truss"]["H_m"]),
        ("s42_truss_ms", design["truss"]["mass_kg"]),
    ):
        assert got == pytest.approx(rep[key], rel=2 * half_unit, abs=0.0), key


def test_every_published_row_has_a_reproduced_row_and_known_ledger(outputs):
    published = pd.read_csv(ROOT / "workflow" / "resources" / "published" / "sizing.csv")
    reproduced = pd.read_csv(outputs / "reproduced.csv", keep_default_na=False)
    assert set(published["id"]) == set(reproduced["id"])
    ledger_ids = {e["id"] for e in json.loads((outputs / "ledger.json").read_text())}
    used = {x for x in reproduced["ledger"] if x}
    assert used <= ledger_ids
    assert all(math.isfinite(float(v)) for v in reproduced["reproduced"])


def test_variant_study_singles_out_the_configured_inputs(outputs):
    variants = pd.read_csv(outputs / "variants.csv").set_index("variant")
    best = variants.loc["found", "matched"]
    assert best == variants["matched"].max()
    assert (variants.drop(index="found")["matched"] < best).all()


def test_explained_rows_carry_their_ledger_only_with_the_search_behind_it(outputs):
    """The nominal-deflection example, the printed E0/rho_s and the boundary cells are named in
    the ledger only because the computed searches find no reading that reproduces them."""
    reproduced = pd.read_csv(outputs / "reproduced.csv", keep_default_na=False).set_index("id")
    ledger = {e["id"]: e for e in json.loads((outputs / "ledger.json").read_text())}
    assert reproduced.loc["ch2_nominal_H", "ledger"] == "sizing-nominal-deflection"
    assert "Readings searched: 120" in ledger["sizing-nominal-deflection"]["evidence"]
    assert "0 give the printed 80 m" in ledger["sizing-nominal-deflection"]["evidence"]
    assert reproduced.loc["s22_specific_stiffness", "ledger"] == "sizing-specific-stiffness"
    assert "rho_s = 1426.7 kg/m3" in ledger["sizing-specific-stiffness"]["evidence"]
    boundary = reproduced[reproduced["ledger"] == "sizing-rounding-boundary"].index
    assert set(boundary) == {"t22_ms_200_08", "t22_ms_250_01"}
    assert "the best reproduces 43 of the 45" in ledger["sizing-rounding-boundary"]["finding"]


def test_tables_are_bodies_the_section_captions(outputs):
    """The script writes each LaTeX table's tabular only; the section wraps it in its float
    with the caption and label, beside its text."""
    section = (ROOT / "paper" / "sections" / "sizing.tex").read_text()
    labels = {
        "table_2_1": "t21",
        "table_2_2": "t22",
        "section_4_2_tex": "s42",
        "variants_tex": "variants",
        "segments_tex": "segments",
    }
    for output, label in labels.items():
        text = (outputs / OUTPUTS[output]).read_text()
        assert text.startswith(r"\begin{tabular}") and text.endswith("\\end{tabular}\n"), output
        assert r"\caption" not in text, output
        wrapped = (
            rf"\label{{tab:sizing-{label}}}"
            + "\n"
            + rf"\input{{results/sizing/{OUTPUTS[output]}}}%"
        )
        assert wrapped in section, output
