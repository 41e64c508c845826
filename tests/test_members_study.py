"""The members study (studies.members, studies.members_thesis) in-process at the shipped inputs
(config/config.yaml's members block, the published rows of members.csv and loads.csv, the
upstream interfaces as small fixtures: tests/members_fixture.py), checked against hand
computations from the configuration, closed forms and the thesis's printed digits; and its
presentation's scored rows, ledger, notes and text macros."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import optimize

from lss.errors import DesignError
from pipeline import ledger_text
from pipeline.configcheck import load_config_file
from pipeline.record import Recorder
from pipeline.scoring import read_published, read_published_rows, rounds_to_printed, score
from presentation import members as presentation
from studies import members as study
from tests.members_fixture import EXACT_WORST_N, loads_fixture, stick_fixture
from tests.published import published

ROOT = Path(__file__).resolve().parents[1]
BLOCK = load_config_file(ROOT / "config" / "config.yaml")["members"]
PUBLISHED = ROOT / "workflow" / "resources" / "published"
PRINTED = {row["id"]: row["published"] for row in read_published_rows(PUBLISHED / "members.csv")}
PRINTED_LOADS = {
    row["id"]: row["published"] for row in read_published_rows(PUBLISHED / "loads.csv")
}
PUB = published("members")
TEMPLATES = {
    "ledger": ROOT / "paper" / "ledger" / "members.yaml",
    "notes": ROOT / "paper" / "notes" / "members.yaml",
    "macros": ROOT / "paper" / "macros" / "members.yaml",
}


def run_study(block=BLOCK, stick=None, loads=None):
    inputs = study.build_inputs(
        block, stick or stick_fixture(), loads or loads_fixture(), PRINTED, PRINTED_LOADS
    )
    return study.run(inputs)


@pytest.fixture(scope="module")
def results():
    return run_study()


def recorded(results, tmp_path):
    """reproduced.csv and ledger.json as the adapter writes them, read back."""
    facts = {**results.facts, "printed": PRINTED}
    recorder = Recorder(read_published_rows(PUBLISHED / "members.csv"))
    presentation.record(
        recorder,
        results,
        ledger_text.notes(TEMPLATES["notes"], facts),
        ledger_text.ledger_entries(TEMPLATES["ledger"], facts),
    )
    recorder.write(tmp_path / "reproduced.csv", tmp_path / "ledger.json")
    reproduced = pd.read_csv(tmp_path / "reproduced.csv", dtype={"ledger": str, "note": str})
    ledger = pd.read_json(tmp_path / "ledger.json")
    return reproduced, ledger


def column_mass_by_hand(length, bays, phi_deg, radius_l, radius_d):
    """Eq 4.8: three longerons of length l and 6 b diagonals of length l / (b sin phi), solid
    rods of the configured density, plus the joint allowance."""
    diagonal_length = length / (bays * math.sin(math.radians(phi_deg)))
    rods = 3 * radius_l**2 * length + 6 * bays * radius_d**2 * diagonal_length
    density = BLOCK["truss_density_kg_per_m3"]
    return density * math.pi * rods * (1 + BLOCK["joint_mass_fraction_1"])


def test_every_published_value_is_matched_or_explained(results, tmp_path):
    reproduced, ledger = recorded(results, tmp_path)
    assert set(reproduced.id) == set(PUB)
    card = score(read_published(PUBLISHED / "members.csv"), reproduced, list(ledger.id), "members")
    assert (card.status != "mismatch").all(), card[card.status == "mismatch"]
    status = card.set_index("id").status
    # at the printed load the cross member reproduces every printed digit
    for rid in ("s442_load_cross", "s442_H_cross", "s442_rl_cross", "s442_rd_cross"):
        assert status[rid] == "match", rid
    assert status["s442_mass_cross"] == "match"
    assert status["s443_mass_diagonal"] == "match"
    explained = set(card.loc[card.status == "explained", "id"])
    assert explained <= {"s443_rl_diagonal", "s443_rd_diagonal", "s443_load_diagonal"}


def test_cross_member_at_the_printed_inputs_reproduces_the_printed_design(results):
    column = results.thesis.at_printed_inputs["cross"]
    assert column.bays == PUB["s442_bays_cross"]["value"]
    # H = l / (b tan phi), the rods' radii and the mass to the printed digits (sec. 4.4.2)
    h_by_hand = 1000.0 / (column.bays * math.tan(math.radians(column.phi_deg)))
    assert column.longeron_spacing_m == pytest.approx(h_by_hand, rel=1e-12, abs=0.0)
    for quantity, reproduced in results.thesis.thesis_values["cross"].items():
        assert rounds_to_printed(reproduced, PRINTED[f"s442_{quantity}_cross"]), quantity
    mass = column_mass_by_hand(
        column.spec.length_m,
        column.bays,
        column.phi_deg,
        column.longeron_radius_m,
        column.diagonal_radius_m,
    )
    assert column.mass_kg == pytest.approx(mass, rel=1e-12, abs=0.0)


def test_rods_of_the_chosen_designs_buckle_under_the_loads_they_carry(results):
    """Euler over one bay for a longeron, over its own length for a diagonal; the longeron
    carries P/3 plus the bow moment P a / (1 - P/P_E) over its distance H/sqrt3 from the
    column's axis (I = A_l H^2 / 2); checked by hand, not by the library's cubic."""
    young = BLOCK["truss_youngs_modulus_pa"]
    for k in study.MEMBER_TYPES:
        column = results.chosen[k]
        spec = column.spec
        r_l, r_d, h = column.longeron_radius_m, column.diagonal_radius_m, column.longeron_spacing_m
        area_l = math.pi * r_l**2
        euler_column = math.pi**2 * young * area_l * h**2 / 2 / spec.length_m**2
        bow = BLOCK["imperfection_ratio_1"] * spec.length_m
        moment = spec.load_n * bow / (1 - spec.load_n / euler_column)
        longeron_load = spec.load_n / 3 + moment * 2 / (math.sqrt(3) * h)
        bay = spec.length_m / column.bays
        euler_longeron = math.pi**2 * young * math.pi * r_l**4 / 4 / bay**2
        assert euler_longeron == pytest.approx(longeron_load, rel=1e-9, abs=0.0), k
        diagonal_length = spec.length_m / (column.bays * math.sin(math.radians(column.phi_deg)))
        euler_diagonal = math.pi**2 * young * math.pi * r_d**4 / 4 / diagonal_length**2
        assert euler_diagonal == pytest.approx(column.diagonal_load_n, rel=1e-9, abs=0.0), k


def test_chosen_bays_are_the_integer_optimum_rounded(results):
    """A second search: b continuous by scipy's bounded minimiser at the selected angle; the
    integer optimum lies within one bay of it, and the chosen b is it rounded to the step."""
    step = BLOCK["bay_count_step_1"]
    for k in study.MEMBER_TYPES:
        member_study = results.studies[k]
        phi = member_study.selected_phi_deg
        assert phi == min(BLOCK["phi_grid_deg"])  # mass grows with phi (Figures 4-3, 4-4)
        best = optimize.minimize_scalar(
            lambda b: float(study.truss_lib.design(member_study.spec, b, phi).mass_kg),  # noqa: B023
            bounds=(10.0, BLOCK["bays_search_max_1"]),
            method="bounded",
            options={"xatol": 1e-3},
        )
        assert abs(member_study.optimum.bays - best.x) <= 1.0, k
        assert member_study.chosen.bays == step * round(member_study.optimum.bays / step), k
        assert member_study.chosen.bays == PUB[f"{study.SECTION[k]}_bays_{k}"]["value"], k
    # the continuous optimum over b and phi is lighter than the discrete choice
    for k in study.MEMBER_TYPES:
        member_study = results.studies[k]
        assert member_study.continuous.mass_kg < member_study.chosen.mass_kg
        assert member_study.continuous.phi_deg < member_study.selected_phi_deg


def test_members_interface_by_hand(results):
    """members.json (read by vibration, meteoroids, spin_stability and the design part),
    value by value from the fixtures, the configuration and closed forms."""
    record = results.members_interface
    stick = stick_fixture()
    members = record["members"]
    assert set(members) == {"stick", "cross", "diagonal", "tension"}
    assert record["load_convention"] == "thesis"
    assert record["spin_rate_rad_s"] == stick["spin_rate_rad_s"]
    assert record["stick_mass_kg"] == stick["stick_mass_kg"]
    # counts: 3 faces x 3 tension-compression levels, 3 x 2 diagonals, 3 x 2 cord levels
    levels_tc = len(BLOCK["tension_compression_levels_z_m"])
    levels_to = len(BLOCK["tension_only_levels_z_m"])
    assert members["cross"]["count"] == 3 * levels_tc == 9
    assert members["diagonal"]["count"] == 3 * (levels_tc - 1) == 6
    assert members["tension"]["count"] == 3 * levels_to == 6
    assert members["stick"]["count"] == 3
    # the stick: its structure's and its antenna elements' mass per length (Table 5-1)
    assert members["stick"]["mass_per_length_kg_per_m"] == pytest.approx(
        11.753 + 0.82, rel=1e-12, abs=0.0
    )
    assert members["stick"]["A_m2"] == stick["tube"]["A_m2"]
    # truss columns: A = 3 A_l, I = A_l H^2 / 2, lengths from the geometry, loads in force
    spacing = BLOCK["stick_spacing_m"]
    rise = (
        max(BLOCK["tension_compression_levels_z_m"])
        - sorted(BLOCK["tension_compression_levels_z_m"])[1]
    )
    lengths = {"cross": spacing, "diagonal": math.hypot(spacing, rise)}
    loads = {"cross": 3 * 4.44, "diagonal": 3 * 5.75}
    for k in study.MEMBER_TYPES:
        column, member = results.chosen[k], members[k]
        area_l = math.pi * column.longeron_radius_m**2
        assert member["length_m"] == pytest.approx(lengths[k], rel=1e-12, abs=0.0)
        assert member["design_load_n"] == pytest.approx(loads[k], rel=1e-12, abs=0.0)
        assert member["A_m2"] == pytest.approx(3 * area_l, rel=1e-12, abs=0.0)
        assert member["I_m4"] == pytest.approx(
            area_l * column.longeron_spacing_m**2 / 2, rel=1e-12, abs=0.0
        )
        assert member["E_pa"] == BLOCK["truss_youngs_modulus_pa"]
        mass = column_mass_by_hand(
            lengths[k],
            column.bays,
            column.phi_deg,
            column.longeron_radius_m,
            column.diagonal_radius_m,
        )
        assert member["mass_kg"] == pytest.approx(mass, rel=1e-12, abs=0.0)
        assert member["mass_per_length_kg_per_m"] == pytest.approx(
            mass / lengths[k], rel=1e-12, abs=0.0
        )
        longerons, diagonals = member["rods"]
        assert longerons["count"] == 3 and diagonals["count"] == 6 * column.bays
        assert longerons["diameter_m"] == pytest.approx(
            2 * column.longeron_radius_m, rel=1e-15, abs=0.0
        )
        assert diagonals["length_m"] == pytest.approx(
            lengths[k] / (column.bays * math.sin(math.radians(column.phi_deg))), rel=1e-12
        )
    # spin tension, equal shares over the 5 levels: (m_s / 5) Omega^2 R / (2 cos 30 deg)
    omega, radius = stick["spin_rate_rad_s"], spacing / math.sqrt(3)
    tension = stick["stick_mass_kg"] / (levels_tc + levels_to) * omega**2 * radius / math.sqrt(3)
    assert members["cross"]["spin_tension_n"] == pytest.approx(tension, rel=1e-12, abs=0.0)
    assert tension == pytest.approx(367.7, rel=5e-4)  # seed 000 sec. 5.1 uses 367.7 N
    assert "spin_tension_n" not in members["diagonal"]
    # cords (Eq 4.10): P_TO = 1.5 T, the least multiple of the step carrying it
    cord = members["tension"]
    design_load = BLOCK["cord_safety_factor_1"] * tension
    required = math.sqrt(4 * design_load / (math.pi * BLOCK["cord_tensile_strength_pa"]))
    step = BLOCK["cord_diameter_step_m"]
    diameter = step * math.ceil(required / step)
    assert cord["rods"][0]["diameter_m"] == pytest.approx(diameter, rel=1e-12, abs=0.0)
    assert cord["design_load_n"] == pytest.approx(design_load, rel=1e-12, abs=0.0)
    assert cord["spin_tension_n"] == pytest.approx(tension, rel=1e-12, abs=0.0)
    area = math.pi * diameter**2 / 4
    assert cord["A_m2"] == pytest.approx(area, rel=1e-12, abs=0.0)
    assert cord["I_m4"] == pytest.approx(math.pi * diameter**4 / 64, rel=1e-12, abs=0.0)
    assert cord["mass_kg"] == pytest.approx(
        BLOCK["cord_density_kg_per_m3"] * area * spacing, rel=1e-12
    )
    assert cord["E_pa"] == BLOCK["cord_youngs_modulus_pa"]


def test_cord_and_spin_rows_at_the_printed_digits(results):
    """Eq 4.10's load, the cord diameter and mass and m_s round to the thesis's print."""
    rows = {row["id"]: row["reproduced"] for row in results.scored}
    for rid in ("s444_stick_mass", "s444_tension_load", "s444_cord_diameter", "s444_cord_mass"):
        assert rounds_to_printed(rows[rid], PRINTED[rid]), rid
    # Eq 4.9 for the nine-mass model: sqrt3 m_s Omega^2 R / 9
    stick = stick_fixture()
    nine = (
        math.sqrt(3)
        * stick["stick_mass_kg"]
        * stick["spin_rate_rad_s"] ** 2
        * (BLOCK["stick_spacing_m"] / math.sqrt(3))
        / 9
    )
    assert results.cords.nine_mass_tension_n == pytest.approx(nine, rel=1e-12, abs=0.0)


def test_mass_budget_by_hand(results):
    stick = stick_fixture()
    structure = stick["tube"]["mass_kg"]
    members = results.members_interface["members"]
    expected = {
        "antenna sticks (structure)": 3 * structure,
        "antenna stick joints": 3 * BLOCK["stick_joint_mass_fraction_1"] * structure,
        "antenna elements": 3 * 0.82 * 1000.0,
        "tension-compression cross members": 9 * members["cross"]["mass_kg"],
        "diagonal members": 6 * members["diagonal"]["mass_kg"],
        "tension-only cross members": 6 * members["tension"]["mass_kg"],
    }
    budget = {line.item: line.mass_kg for line in results.budget}
    assert budget == pytest.approx(expected, rel=1e-12, abs=0.0)
    assert results.total_mass_kg == pytest.approx(sum(expected.values()), rel=1e-12, abs=0.0)
    support = sum(list(expected.values())[3:])
    assert results.support_mass_kg == pytest.approx(support, rel=1e-12, abs=0.0)


def test_diagonal_mass_is_the_roll_up_of_the_printed_radii(results):
    """Eq 4.8 by hand from the printed r_l, r_d, b, l, phi gives the scored mass; the radii's
    half units of their last digit (0.0005 mm) bound it, and the bound holds the print."""
    args = [PUB[f"s443_{q}_diagonal"]["value"] for q in ("length", "bays", "phi")]
    radii = [PUB[f"s443_{q}_diagonal"]["value"] * 1e-3 for q in ("rl", "rd")]
    low, middle, high = (
        column_mass_by_hand(*args, *(r + sign * 0.5e-6 for r in radii)) for sign in (-1, 0, 1)
    )
    assert results.thesis.radii_masses_kg == pytest.approx((low, middle, high), rel=1e-12, abs=0.0)
    assert low <= PUB["s443_mass_diagonal"]["value"] <= high
    row = next(row for row in results.scored if row["id"] == "s443_mass_diagonal")
    assert row["reproduced"] == pytest.approx(middle, rel=1e-12, abs=0.0)
    assert row["ledger"] == "members-diagonal-mass-from-radii"
    # the published tolerance is that band's half-width
    half_width = max(high - middle, middle - low) / middle
    assert half_width <= PUB["s443_mass_diagonal"]["tol"] < 1.01 * half_width
    assert abs(middle / PUB["s443_mass_diagonal"]["value"] - 1) <= half_width


def test_design_loads_redone_by_the_thesis_procedure(results):
    """3 x 4.44 N = 13.32 N is the printed cross load; 3 x 5.75 N = 17.25 N is not the printed
    17.26 N, which is 3 x a compression in [17.255, 17.265] / 3 that prints as 5.75 N."""
    thesis = results.thesis
    assert thesis.procedure_load_n["cross"] == pytest.approx(13.32, abs=1e-12)
    assert thesis.procedure_matches == {"cross": True, "diagonal": False}
    assert thesis.load_band_n["diagonal"] == pytest.approx(
        (17.255 / 3, 17.265 / 3), rel=1e-12, abs=0.0
    )
    assert thesis.load_explained == {"cross": False, "diagonal": True}
    rows = {row["id"]: row for row in results.scored}
    assert rows["s443_load_diagonal"]["prediction"] == ("within_abs", pytest.approx(0.015))
    assert rows["s442_load_cross"]["prediction"] == ()


def test_published_diagonal_follows_from_a_smaller_bow(results):
    """No b gives the printed diagonal mass at the stated inputs (a brute-force search over b);
    the a/l solved for reproduces the printed mass and r_l, r_d, H."""
    thesis = results.thesis
    spec = thesis.specs["diagonal"]
    phi, target = PUB["s443_phi_diagonal"]["value"], PUB["s443_mass_diagonal"]["value"]
    masses = study.truss_lib.design(spec, np.arange(1.0, 5001.0), phi)["mass_kg"]
    assert masses.min() > target
    assert thesis.least_stated_mass_kg == pytest.approx(masses.min(), rel=1e-12, abs=0.0)
    assert thesis.diagonal_explained
    bow = thesis.inferred["imperfection_ratio"]
    assert bow.value < BLOCK["imperfection_ratio_1"] and bow.matches == 3
    trial_spec = dataclasses.replace(spec, imperfection_ratio=bow.value)
    trial = study.truss_lib.design(trial_spec, PUB["s443_bays_diagonal"]["value"], phi)
    assert trial.mass_kg == pytest.approx(target, rel=1e-9, abs=0.0)
    assert rounds_to_printed(trial.longeron_radius_m * 1e3, PRINTED["s443_rl_diagonal"])


def test_every_load_set_is_costed(results):
    """The exact envelope's set is designed like the set in force; its support truss is its
    9 cross and 6 diagonal members, and the change is the difference of the two."""
    by_set = {row["convention"]: row for row in results.alternatives}
    assert set(by_set) == {"thesis", "exact"}
    exact = by_set["exact"]
    assert exact["cross_load_n"] == pytest.approx(-EXACT_WORST_N["cross"], rel=1e-12, abs=0.0)
    own = study.study_column(
        results.inputs.settings,
        study.column_spec(
            results.inputs.settings, exact["diagonal_load_n"], 1000 * math.sqrt(1.25)
        ),
    )
    assert exact["diagonal_mass_kg"] == pytest.approx(own.chosen.mass_kg, rel=1e-12, abs=0.0)
    support = 9 * exact["cross_mass_kg"] + 6 * exact["diagonal_mass_kg"]
    assert exact["support_truss_mass_kg"] == pytest.approx(support, rel=1e-12, abs=0.0)
    in_force = by_set["thesis"]["support_truss_mass_kg"]
    changes = dict(zip(by_set, results.alternative_changes_kg, strict=True))
    assert changes["thesis"] == 0.0
    assert (
        changes["exact"] == pytest.approx(support - in_force, rel=1e-12, abs=0.0)
        and changes["exact"] > 0
    )


def test_words_render_from_the_facts(results, tmp_path):
    """The ledger's numbers are this run's: the design-load band, the roll-up; the text macro
    costs the other load set, or says there is none."""
    _, ledger = recorded(results, tmp_path)
    entries = ledger.set_index("id")
    assert "between 5.7517 and 5.7550 N" in entries.loc["members-design-loads", "finding"]
    roll_up = f"{results.thesis.radii_mass_kg:.2f} kg"
    assert roll_up in entries.loc["members-diagonal-mass-from-radii", "finding"]
    facts = {**results.facts, "printed": PRINTED, **presentation.text_facts(results)}
    text = ledger_text.notes(TEMPLATES["macros"], facts)["AlternativeText"]
    exact = next(row for row in results.alternatives if row["convention"] == "exact")
    assert text.startswith(r"Designed to the loads of the \texttt{exact} convention")
    assert f"{exact['support_truss_mass_kg']:.4g} kg in all" in text and "more than" in text
    alone = run_study(loads={k: v for k, v in loads_fixture().items() if k != "variants"})
    facts = {**alone.facts, "printed": PRINTED, **presentation.text_facts(alone)}
    text = ledger_text.notes(TEMPLATES["macros"], facts)["AlternativeText"]
    assert text.startswith("The loads file of this run carries only the convention in force")


def test_a_smaller_bow_withdraws_the_diagonal_explanation():
    """Negative control: at a/l = 0.001 the published diagonal mass is attainable, so no row
    names members-diagonal-inputs and its finding says so."""
    results = run_study(block={**BLOCK, "imperfection_ratio_1": 0.001})
    assert not results.thesis.diagonal_explained
    assert "members-diagonal-inputs" not in {row["ledger"] for row in results.scored}
    facts = {**results.facts, "printed": PRINTED}
    entries = ledger_text.ledger_entries(TEMPLATES["ledger"], facts)
    assert "attainable" in entries["members-diagonal-inputs"]["finding"]


def test_inconsistent_inputs_are_refused():
    with pytest.raises(DesignError, match="radius"):
        study.build_inputs(
            BLOCK, {**stick_fixture(), "radius_m": 600.0}, loads_fixture(), PRINTED, PRINTED_LOADS
        )
    exact_only = {k: v for k, v in loads_fixture("exact").items() if k != "variants"}
    with pytest.raises(DesignError, match="thesis"):
        study.build_inputs(BLOCK, stick_fixture(), exact_only, PRINTED, PRINTED_LOADS)


def test_a_search_range_without_a_solution_is_said_so():
    """Negative control of the inverse solve: loads of 1.5 to 2 times the stated one all give
    a heavier diagonal, so no load is inferred; the ledger says so and the macros show a dash."""
    results = run_study(block={**BLOCK, "diagonal_search_load_range_1": [1.5, 2.0]})
    load = results.thesis.inferred["load_n"]
    assert load.trial is None and math.isnan(load.value)
    stated = results.thesis.specs["diagonal"].load_n
    assert load.bracket == pytest.approx((1.5 * stated, 2.0 * stated), rel=1e-15, abs=0.0)
    facts = {**results.facts, "printed": PRINTED}
    finding = ledger_text.ledger_entries(TEMPLATES["ledger"], facts)["members-diagonal-inputs"]
    assert f"no P in [{1.5 * stated:.4g}, {2.0 * stated:.4g}] gives it" in finding["finding"]
    macros = presentation.macros(results, {"AlternativeText": ""})
    assert macros["DiagonalInferredLoad"] == "--" and macros["LoadRd"] == "--"
    # the bow is still inferred, and reproduces the printed digits
    assert results.thesis.inferred["imperfection_ratio"].matches == 3
