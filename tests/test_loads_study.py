"""The loads stage's study run in-process at its shipped inputs (config block ``loads``, the
published rows of ``workflow/resources/published/loads.csv``, Table C-11 as printed), with the
upstream interfaces as a small fixture: the sizing block's stick geometry, the source's stick
mass m_s = 12,573 kg (seed 000 Sec. 4.4.4, published row members/s444_stick_mass) and the
sizing block's selected spin rate.

The results are checked against hand computations from the config (inertias, the spin preload,
the Table C-11 cross load), against a second method (the stiffness-method truss solve instead of
the equilibrium solve behind the influence matrix; brute-force enumeration instead of the
closed-form worst case) and against the printed digits; the design loads the members stage
reads are recomputed independently.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import time

import numpy as np
import pytest

from lss import loads as loads_lib
from pipeline import configcheck, ledger_text
from pipeline.scoring import (
    check_prediction,
    format_prediction,
    read_published_rows,
    rounds_to_printed,
)
from presentation import loads as presentation
from studies import loads as study
from studies import loads_findings
from tests.published import published
from tests.workflow_util import ROOT

PUBLISHED = ROOT / "workflow" / "resources" / "published" / "loads.csv"
C11_PRINTED = ROOT / "workflow" / "resources" / "loads" / "table_c11_printed.csv"
LEDGER = ROOT / "paper" / "ledger" / "loads.yaml"
NOTES = ROOT / "paper" / "notes" / "loads.yaml"
# the entries the shipped inputs record (results/loads/ledger.json of the shipped build)
SHIPPED_LEDGER = {
    "loads-c4-coefficients",
    "loads-c8-coefficients",
    "loads-point3-directions",
    "loads-c5-last-digit",
    "loads-c6-p5",
    "loads-fe-listing",
    "loads-c11-stick-columns",
    "loads-c11-cross",
    "loads-c11-diagonal",
    "loads-thesis-search",
    "loads-factor-three",
}
# a value in N computed two ways agrees to this share of the largest force (solver precision)
SECOND_METHOD_REL = 1e-9


@pytest.fixture(scope="module")
def config():
    settings, _ = configcheck.build_config(
        ROOT / "config" / "config.yaml", {}, ROOT / "config" / "schema.yaml"
    )
    return settings


@pytest.fixture(scope="module")
def rows():
    return read_published_rows(PUBLISHED)


@pytest.fixture(scope="module")
def c11_printed():
    import pandas as pd

    frame = pd.read_csv(C11_PRINTED, dtype=str, keep_default_na=False)
    return frame.to_dict("records")


@pytest.fixture(scope="module")
def upstream(config):
    sizing = config["sizing"]
    rev_per_hr = float(sizing["selected_spin_rate_rev_per_hr"])
    stick = {
        "stick_mass_kg": published("members")["s444_stick_mass"]["value"],
        "radius_m": float(sizing["radius_m"]),
        "stick_length_m": float(sizing["stick_length_m"]),
    }
    spin = {"spin_rate_rev_per_hr": rev_per_hr, "spin_rate_rad_s": rev_per_hr * 2 * math.pi / 3600}
    return stick, spin


@pytest.fixture(scope="module")
def inputs(config, upstream, rows, c11_printed):
    stick, spin = upstream
    return study.build_inputs(config["loads"], stick, spin, rows, c11_printed)


@pytest.fixture(scope="module")
def timed(inputs):
    start = time.perf_counter()
    results = study.run(inputs)
    return results, time.perf_counter() - start


@pytest.fixture(scope="module")
def results(timed):
    return timed[0]


@pytest.fixture(scope="module")
def scored(results):
    return {row.id: row for row in results.scored}


@pytest.fixture(scope="module")
def model(inputs):
    return loads_lib.NineMassModel(
        inputs.half_stick_length_m, inputs.circumradius_m, inputs.stick_mass_kg
    )


def _stiffness_forces(model, inputs, combination):
    """Member forces of a thruster combination by the stiffness method (the second method)."""
    thrust = loads_lib.thrust_array(combination)
    loads = loads_lib.external_loads(model, thrust, inputs.table_spin_rate_rad_s)
    return loads_lib.stiffness_member_forces(model, loads, inputs.restraints)[0]


def test_the_study_runs_in_a_few_seconds(timed):
    assert timed[1] < 30.0, f"the study took {timed[1]:.1f} s"


def test_a_stick_of_another_geometry_is_refused(config, upstream, rows, c11_printed):
    """The stick mass comes from sizing, the geometry from this block: a sizing stick of
    another radius would mix two designs, and the stage stops."""
    stick, spin = upstream
    tolerance = config["loads"]["geometry_rel_tolerance_1"]
    moved = {**stick, "radius_m": stick["radius_m"] * (1 + 2 * tolerance)}
    with pytest.raises(ValueError, match="disagrees with the sizing stick"):
        study.build_inputs(config["loads"], moved, spin, rows, c11_printed)
    within = {**stick, "radius_m": stick["radius_m"] * (1 + tolerance / 2)}
    assert study.build_inputs(config["loads"], within, spin, rows, c11_printed)


def test_every_published_row_is_scored_once(results, rows):
    ids = [row.id for row in results.scored]
    assert len(ids) == len(set(ids))
    assert set(ids) == {row["id"] for row in rows}


def test_every_row_matches_its_print_or_meets_its_explanation(results, rows, scored):
    """What the scorecard will find: a row that misses its printed digits names a recorded
    entry whose prediction it meets; the shipped inputs leave no mismatch."""
    recorded = set(results.recorded_ledger)
    unexplained = []
    for row in rows:
        got = scored[row["id"]]
        if rounds_to_printed(got.reproduced, row["published"]):
            continue
        assert got.ledger in recorded, f"{row['id']}: no recorded entry explains it"
        spec = format_prediction(*got.prediction)
        holds, how = check_prediction(spec, got.reproduced, row["published"])
        if not holds:
            unexplained.append((row["id"], how))
    assert not unexplained
    assert set(results.recorded_ledger) == SHIPPED_LEDGER


def test_principal_inertias_by_hand(scored, inputs):
    """Nine masses m_s/3 at distance R from z, at heights -s, 0, +s: I_zz = 3 m_s R^2 and, with
    R = 2s/sqrt(3), I_xx = I_yy = m_s/3 (4.5 R^2 + 6 s^2) = 4 m_s s^2 (Table C-1, C-7)."""
    half, radius = inputs.half_stick_length_m, inputs.circumradius_m
    assert scored["C_IzB"].reproduced == pytest.approx(3.0, rel=1e-12)
    by_hand = (4.5 * radius**2 + 6 * half**2) / 3 / half**2
    assert by_hand == pytest.approx(4.0, rel=1e-9)  # the config's R is 2s/sqrt(3)
    for rid in ("C_IxB", "C_IyB"):
        assert scored[rid].reproduced == pytest.approx(by_hand, rel=1e-12)


def test_spin_preload_by_hand(scored, results, inputs):
    """Each corner of a level's triangle carries m_s/3 Omega^2 R outward; its two sides at 30
    degrees to the radius take T with 2 T cos 30 = m_s/3 Omega^2 R, so P1 = m_s Omega^2 R /
    (3 sqrt 3) (Sec. 4.3.2 prints the coefficient)."""
    coefficient = 1 / (3 * math.sqrt(3))
    assert scored["S432_spin"].reproduced == pytest.approx(coefficient, rel=1e-12)
    assert rounds_to_printed(coefficient, inputs.printed["S432_spin"])
    omega, mass = inputs.spin_rate_rad_s, inputs.stick_mass_kg
    expected = coefficient * mass * omega**2 * inputs.circumradius_m
    assert results.preload_spin[0] == pytest.approx(expected, rel=1e-12)
    assert results.members["spin_preload_n"][0] == pytest.approx(expected, rel=1e-12)
    # the stick members carry none of it: the spin load is horizontal
    sticks = study.members_of("stick")
    assert np.all(np.abs(results.preload_spin[sticks]) <= 1e-9 * expected)


def test_member_loads_by_the_stiffness_method(results, model, inputs):
    """Tables C-6 and C-10 by the second method, and against their printed digits within the
    explanation's stated size (a last-digit slip, or the FE listing's error)."""
    point6 = _stiffness_forces(
        model, inputs, loads_lib.combination({6: inputs.point6_signs}, inputs.thrust_n)
    )
    scale = np.max(np.abs(point6))
    assert np.allclose(results.members["point6_n"], point6, rtol=0, atol=SECOND_METHOD_REL * scale)
    for j in range(loads_lib.N_MEMBERS):
        gap = abs(point6[j] - float(inputs.printed[f"C6_fe_P{j + 1}"]))
        assert gap <= inputs.fe_listing_gap_n, f"P{j + 1}: {gap:.4f} N from Table C-6"


def test_the_cross_row_of_table_c11_by_hand(results, model, inputs, scored):
    """+Tx at point 6 with -Tx at point 3 loads P12 with exactly -T (the two thrusts' moment
    about z cancels; the printed -4.45 N is T): a hand result the stiffness method confirms."""
    combination = loads_lib.combination({3: (-1, 0, 0), 6: (1, 0, 0)}, inputs.thrust_n)
    p12 = _stiffness_forces(model, inputs, combination)[11]
    assert p12 == pytest.approx(-inputs.thrust_n, rel=SECOND_METHOD_REL)
    assert scored["C11_cross_min"].reproduced == pytest.approx(p12, rel=SECOND_METHOD_REL)
    # the printed -4.44 N is off by the FE listing's error (ledger loads-c11-cross)
    printed = inputs.printed["C11_cross_min"]
    assert not rounds_to_printed(p12, printed)
    assert abs(p12 - float(printed)) <= inputs.fe_listing_gap_n


def test_thesis_search_by_brute_force(results, model, inputs):
    """The worst compression over the 3^6 states of the thrusters at points 3 and 6, by
    enumerating them over unit-thrust stiffness solves (not the closed form)."""
    thrusters = loads_lib.all_thrusters(inputs.thesis_search_nodes)
    unit = np.array(
        [
            _stiffness_forces(model, inputs, {node: tuple(float(a == axis) for a in range(3))})
            for node, axis in thrusters
        ]
    )
    states = np.array(list(itertools.product((-1.0, 0.0, 1.0), repeat=len(thrusters))))
    forces = inputs.thrust_n * states @ unit
    for kind, worst in results.by_type.items():
        brute = forces[:, study.members_of(kind)].min()
        assert worst["search"] == pytest.approx(brute, rel=SECOND_METHOD_REL), kind
        # Table C-11 lies within the search and misses its worst case (ledger
        # loads-thesis-search)
        assert worst["thesis"] >= brute - 1e-9


def test_exact_worst_case_is_attained_and_not_exceeded(results, model, inputs):
    """The exact envelope's governing state, applied and solved by the stiffness method, gives
    the worst force; random states at all nine points never go below it."""
    rng = np.random.default_rng(1)
    every = loads_lib.all_thrusters()
    for case in results.governing:
        combination = {}
        worst = results.by_type[case.kind]["all"]
        for node in range(1, loads_lib.N_NODES + 1):
            combination[node] = tuple(case.thrust[node - 1])
        solved = _stiffness_forces(model, inputs, combination)
        assert solved[case.member - 1] == pytest.approx(worst, rel=SECOND_METHOD_REL)
        members = study.members_of(case.kind)
        for _ in range(200):
            signs = rng.integers(-1, 2, size=len(every))
            thrust = np.zeros((loads_lib.N_NODES, 3))
            for (node, axis), sign in zip(every, signs, strict=True):
                thrust[node - 1, axis] = sign * inputs.thrust_n
            forces = loads_lib.member_forces(model, loads_lib.external_loads(model, thrust, 0.0))
            assert forces[members].min() >= worst - 1e-9 * abs(worst)


def test_factor_coverage_from_the_envelope(results, inputs):
    """'Covers k <=': the envelope counted independently of the summary's own column."""
    for row in results.worst_by_type:
        kind = row["type"]
        bound = inputs.thesis_factor * row["thesis_n"]
        envelope = np.asarray(results.envelope[kind])
        assert np.all(np.diff(envelope) <= 1e-12)  # more thrusters never relieve a member
        covered = [
            k
            for k, force in zip(results.envelope["thrusters_firing"], envelope, strict=True)
            if force >= bound - 1e-9
        ]
        assert row["factor_covers_up_to"] == len(covered) == max(covered)


def test_design_loads_interface_recomputed(results, model, inputs, config):
    """design_loads.json (read by the members stage): the convention and factor of the config,
    each member type's load factor x the most compressive force of the thesis's Table C-11 case
    (solved by the stiffness method) or of the exact envelope, and the thesis's printed design
    loads (3 x 4.44 and 3 x 5.75, seed 000 Sec. 4.4) to their digits where the source's own
    arithmetic holds."""
    block = config["loads"]
    design = results.design
    assert design["convention"] == block["design_convention"]
    assert design["factor"] == block["thesis_factor"]
    cases = {case["row"]: case for case in block["table_c11_cases"]}
    thesis_rows = {"stick": "stick_min", "cross": "cross_min", "diagonal": "diag_min"}
    for kind, row in thesis_rows.items():
        case = cases[row]
        combination = loads_lib.combination(
            {3: case["point3_signs"], 6: case["point6_signs"]}, block["thrust_n"]
        )
        force = _stiffness_forces(model, inputs, combination)[case["member"] - 1]
        expected = block["thesis_factor"] * -force
        assert design["variants"]["thesis"][f"{kind}_n"] == pytest.approx(expected, rel=1e-9)
        assert design[f"{kind}_n"] == pytest.approx(expected, rel=1e-9)
        exact = block["exact_factor"] * -results.by_type[kind]["all"]
        assert design["variants"]["exact"][f"{kind}_n"] == pytest.approx(exact, rel=1e-12)
    assert design["thrust_n"] == block["thrust_n"]
    assert design["spin_rate_rad_s"] == block["table_spin_rate_rad_s"]
    # the stick's design load is 3 x the printed 4.50 N to its digits; the cross and diagonal
    # ones are 3 x loads within the FE listing's error of the printed 4.44 N and 5.75 N
    factor = block["thesis_factor"]
    assert rounds_to_printed(design["stick_n"] / factor, inputs.printed["S432_stick"])
    for kind, rid in (("cross", "S432_cross"), ("diagonal", "S432_diag")):
        gap = abs(design[f"{kind}_n"] / factor - float(inputs.printed[rid]))
        assert 0 < gap <= inputs.fe_listing_gap_n, kind


class _NoteCollector:
    """Takes what the presentation hands a recorder, keeping the notes."""

    def __init__(self):
        self.notes, self.findings = {}, {}

    def value(self, rid, reproduced, note="", ledger="", prediction=""):
        self.notes[rid] = note

    def finding(self, rid, **fields):
        self.findings[rid] = fields


def test_the_ledger_and_notes_render_with_the_computed_numbers(results, inputs):
    facts = presentation.ledger_facts(results, inputs.printed)
    entries = ledger_text.ledger_entries(LEDGER, facts)
    assert set(results.recorded_ledger) <= set(entries)
    c4 = entries["loads-c4-coefficients"]["evidence"]
    # Table C-4 prints -sqrt(5)/27 for P16's T_z coefficient; the exact one is -sqrt(5)/12
    assert "P16, Tz: printed -sqrt(5)/27, exact -sqrt(5)/12" in c4
    # and the printed form evaluated at T: -sqrt(5)/27 x 4.45 N against -sqrt(5)/12 x 4.45 N
    rest = results.members["point6_n"][15] + math.sqrt(5) / 12 * inputs.thrust_n
    assert f"{rest - math.sqrt(5) / 27 * inputs.thrust_n:+.4f} N" in c4
    factor = entries["loads-factor-three"]
    assert factor["topic"] == "Is the factor of 3 on the Table C-11 loads enough?"
    recorder = _NoteCollector()
    presentation.record(recorder, results, ledger_text.read_templates(NOTES), entries, facts)
    notes = recorder.notes
    assert notes["C5_n1_Fx"] == "thrust signs (-1, 1, -1) at point 6"
    assert notes["C9_n1_Fx"] == "thrust signs (1, 1, -1) at point 3"
    assert notes["C10_P1"] == "stiffness-method solve, thrust signs (-1, 1, -1) at point 3"
    assert notes["C11_cross_min"] == "P12, point 3: -Tx; point 6: +Tx"
    assert notes["C4_P16_Tz"] == "-sqrt(5)/12"


def test_a_note_template_naming_an_uncomputed_fact_fails(results, inputs):
    facts = presentation.ledger_facts(results, inputs.printed)
    with pytest.raises(ledger_text.TemplateError):
        ledger_text.render("{{ no_such_fact }}", facts)


def test_misprinted_coefficients_are_small_fractions_of_the_exact_ones():
    assert loads_findings.coefficient_prediction("-0.5", 0.5, 36) == ("negated",)
    assert loads_findings.coefficient_prediction(str(1 / 6), 1 / 9, 36) == ("scaled", "3/2")


@pytest.mark.slow
def test_an_explanation_lapses_when_the_gap_outgrows_it(inputs):
    """Negative control: with an FE listing bound below the listing's own gaps and a C-5 entry
    printed ten units off, the rows stay unexplained."""
    printed = dict(inputs.printed)
    printed["C5_n2_Fy"] = "-1.3519"
    narrowed = dataclasses.replace(inputs, fe_listing_gap_n=1e-4, printed=printed)
    rows = {row.id: row for row in study.run(narrowed).scored}
    assert rows["C5_n2_Fy"].ledger == ""
    assert rows["C6_fe_P16"].ledger == "" and rows["C10_P1"].ledger == ""
    assert rows["C5_n4_Fy"].ledger == "loads-c5-last-digit"


def test_the_counts_the_prose_quotes_follow_the_model(results):
    """The section's counts are the model's: the members by type, one equation and one thruster
    per node and axis, the node numbers of each level, and Table C-4's coefficients (each
    member's load is a linear form in T_x, T_y, T_z and m_s Omega^2 R: four per member)."""
    macros = presentation.macros(results)
    kinds = [kind for _, _, kind in loads_lib.MEMBERS]
    assert macros["Members"] == len(loads_lib.MEMBERS)
    assert [macros["StickMembers"], macros["CrossMembers"], macros["DiagMembers"]] == [
        kinds.count(kind) for kind in loads_lib.MEMBER_TYPES
    ]
    assert sum(kinds.count(kind) for kind in loads_lib.MEMBER_TYPES) == macros["Members"]
    per_node_and_axis = loads_lib.N_NODES * len(loads_lib.AXES)
    assert macros["Equations"] == macros["Thrusters"] == per_node_and_axis
    levels = [macros["TopNodes"], macros["CentreNodes"], macros["BottomNodes"]]
    assert levels == ["1--3", "4--6", "7--9"]  # the thesis's numbering, Table C-3
    assert macros["CFourCoefficients"] == 4 * len(loads_lib.MEMBERS)


def test_the_exact_thrust_reading_is_one_pound_force(inputs):
    """The Table C-11 reading with its own thrust takes 1 lbf (0.45359237 kg x 9.80665 m/s^2,
    by definition); with no such reading the macro has no value to print."""
    assert presentation.exact_thrust_lbf(inputs) == pytest.approx(1.0, rel=1e-12)
    own_thrusts = {float(reading["thrust_n"]) for reading in inputs.c11_readings}
    assert sorted(own_thrusts - {inputs.thrust_n}) == [
        pytest.approx(0.45359237 * 9.80665, rel=1e-12)
    ]
    same_thrust = tuple({**reading, "thrust_n": inputs.thrust_n} for reading in inputs.c11_readings)
    with pytest.raises(ValueError, match="its own thrust"):
        presentation.exact_thrust_lbf(dataclasses.replace(inputs, c11_readings=same_thrust))


def test_a_level_whose_nodes_are_no_range_is_refused(results):
    shuffled = {
        **results.nodes,
        "level": ["top", "centre", "top"] + ["centre"] * 3 + ["bottom"] * 3,
    }
    with pytest.raises(ValueError, match="not a range"):
        presentation.level_nodes(dataclasses.replace(results, nodes=shuffled), "top")
