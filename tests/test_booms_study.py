"""The booms study (studies.booms, studies.booms_cases) at the shipped inputs, and its
presentation's scored rows, ledger and notes.

The fast tests solve only the booms a check needs (each Figure 23 case solves in a fraction of
a second; the cross-checks of one case in about a second); the whole stage, every solve of
:func:`studies.booms.tasks` in turn, is the module fixture of the tests marked slow.
"""

import itertools
import math
from pathlib import Path

import numpy as np
import pytest

from lss import booms
from lss import booms_study as case_study
from pipeline import ledger_text, parallel
from pipeline.configcheck import load_config_file
from pipeline.record import Recorder
from pipeline.scoring import check_prediction, format_prediction, rounds_to_printed
from presentation import booms as presentation
from studies import booms as study
from studies import booms_cases
from tests.published import published

ROOT = Path(__file__).resolve().parents[1]
PUB = published("booms")
PRINTED = {key: row["published"] for key, row in PUB.items()}
BLOCK = load_config_file(ROOT / "config" / "config.yaml")["booms"]
LEDGER = ROOT / "paper" / "ledger" / "booms.yaml"
NOTES = ROOT / "paper" / "notes" / "booms.yaml"

# Exact unit definitions (NIST SP 811), independent of the library's pint registry.
FOOT_M = 0.3048
POUND_FORCE_N = 4.4482216152605
INCH_FT = 1.0 / 12.0


@pytest.fixture(scope="module")
def inputs():
    return study.build_inputs(BLOCK, PRINTED["booms_a_tip"])


def solved(inputs, name):
    return case_study.solve_case(inputs.design, inputs.case_map[name], inputs.solver)


@pytest.fixture(scope="module")
def case_a(inputs):
    return solved(inputs, "a")


@pytest.fixture(scope="module")
def case_b(inputs):
    """Case b with its cross-checks (shooting, Table 1, chain model, the other field)."""
    return booms_cases.analyse_case(inputs.design, "b", inputs.case_map["b"], inputs.solver)


@pytest.fixture(scope="module")
def appendix(inputs, case_b):
    tip = case_b.result.solutions[study.LEAD_BOOM].tip_deflection_m()[0]
    return study.appendix_a(inputs, tip)


# --- the inputs ------------------------------------------------------------------------------


def test_inputs_are_the_blocks_values_converted_by_hand(inputs):
    boom = inputs.design.boom
    assert boom.length_m == pytest.approx(BLOCK["length_ft"] * FOOT_M, rel=1e-12)
    weight_n_per_m = BLOCK["weight_per_length_lbf_per_ft"] * POUND_FORCE_N / FOOT_M
    assert boom.mass_per_length_kg_per_m == pytest.approx(
        weight_n_per_m / BLOCK["standard_gravity_m_per_s2"], rel=1e-12
    )
    assert boom.bending_stiffness_n_m2 == pytest.approx(
        BLOCK["bending_stiffness_lbf_ft2"] * POUND_FORCE_N * FOOT_M**2, rel=1e-12
    )
    assert inputs.design.altitude_m == pytest.approx(BLOCK["altitude_km"] * 1000.0, rel=1e-12)
    assert inputs.lead_root_angle_rad == pytest.approx(math.radians(BLOCK["v_half_angle_deg"]))
    assert [case.name for case in inputs.cases] == list(BLOCK["cases"])
    assert inputs.example_case == BLOCK["linear_example_case"]
    assert inputs.statement_ft == PUB["booms_a_tip"]["value"]


def test_sweep_grids_span_the_configured_ranges(inputs):
    sweeps = BLOCK["sweeps"]
    grids = inputs.sweeps.grids
    assert all(len(values) == sweeps["points"] for values in grids.values())
    low, high = sweeps["length_ft"]
    assert grids["length_m"][0] == pytest.approx(low * FOOT_M, rel=1e-12)
    assert grids["length_m"][-1] == pytest.approx(high * FOOT_M, rel=1e-12)
    low, high = sweeps["altitude_km"]
    assert grids["altitude_m"][-1] == pytest.approx(high * 1000.0, rel=1e-12)
    low, high = sweeps["delta_t_max_degf"]
    assert grids["delta_t_max_k"][-1] == pytest.approx(high * 5.0 / 9.0, rel=1e-12)
    assert np.diff(grids["half_angle_rad"]) == pytest.approx(
        math.radians(sweeps["v_half_angle_deg"][1] - sweeps["v_half_angle_deg"][0])
        / (sweeps["points"] - 1)
    )
    # the load factors: geometric, from one end of the range to the other
    factors = np.array(inputs.sweeps.load_factors)
    assert factors[[0, -1]] == pytest.approx(sweeps["load_factor"], rel=1e-12)
    assert np.ptp(factors[1:] / factors[:-1]) < 1e-12
    assert len(factors) == sweeps["load_points"]


# --- Appendix A ------------------------------------------------------------------------------


def test_appendix_a_constants_are_the_notes_formulas_in_its_own_units(appendix):
    """Eqs A3-A9 evaluated by hand in feet, pounds and seconds (boom 1 at the V half-angle,
    the sun of the example case at alpha = 90 deg)."""
    theta = math.radians(BLOCK["v_half_angle_deg"])
    sun = math.radians(BLOCK["cases"][BLOCK["linear_example_case"]]["sun_angle_deg"])
    diameter_ft = BLOCK["tube_diameter_in"] * INCH_FT
    # Eq A9: omega^2 = g R^2 / (R + h)^3, in km and km/s^2
    radius_km, altitude_km = BLOCK["earth_radius_km"], BLOCK["altitude_km"]
    omega_sq = (
        BLOCK["earth_surface_gravity_km_per_s2"] * radius_km**2 / (radius_km + altitude_km) ** 3
    )
    assert appendix.omega_sq_per_s2 == pytest.approx(omega_sq, rel=1e-12, abs=0.0)
    normal = math.sin(sun - theta)  # the sun's component across the boom
    solar = 4 / 3 * BLOCK["solar_pressure_lbf_per_ft2"] * diameter_ft * normal * abs(normal)
    slug_per_ft = BLOCK["weight_per_length_lbf_per_ft"] / (
        BLOCK["standard_gravity_m_per_s2"] / FOOT_M
    )
    gravity = 1.5 * slug_per_ft * omega_sq * math.sin(2 * theta)
    delta_t = BLOCK["cases"][BLOCK["linear_example_case"]]["delta_t_max_degf"]
    thermal = BLOCK["thermal_expansion_per_degf"] * delta_t / diameter_ft * normal
    assert appendix.constants_source_units == pytest.approx(
        (solar, gravity, thermal), rel=1e-9, abs=0.0
    )


@pytest.mark.parametrize("key", ["booms_omega_sq", "booms_A", "booms_B", "booms_C"])
def test_appendix_a_constants_round_to_the_printed_digits(appendix, key):
    values = dict(
        zip(
            ["booms_A", "booms_B", "booms_C"],
            appendix.constants_source_units,
            strict=True,
        ),
        booms_omega_sq=appendix.omega_sq_per_s2,
    )
    assert rounds_to_printed(values[key], PRINTED[key]), (key, values[key])


def test_the_notes_rounded_constants_are_its_printed_ones(appendix):
    printed = tuple(PUB[key]["value"] for key in ("booms_A", "booms_B", "booms_C"))
    assert appendix.note_constants == printed


def test_eq_a8_of_the_rounded_constants_in_feet(appendix):
    """Eq A8 written out in the note's units: -A l^4/8EI, -11 B l^5/120EI, -C l^2/2."""
    a, b, c = appendix.note_constants
    length, stiffness = BLOCK["length_ft"], BLOCK["bending_stiffness_lbf_ft2"]
    terms = (
        -a * length**4 / (8 * stiffness),
        -11 * b * length**5 / (120 * stiffness),
        -c * length**2 / 2,
    )
    note = appendix.linear_note
    shown = tuple(
        study.ft(v) for v in (note.solar_term_m, note.gravity_term_m, note.thermal_term_m)
    )
    assert shown == pytest.approx(terms, rel=1e-9)
    assert study.ft(note.total_m) == pytest.approx(sum(terms), rel=1e-9)


def test_only_the_rounded_constants_give_the_printed_terms(appendix):
    """The ledger's explanation (booms-appA-rounding) and its negative control: with the
    unrounded constants the gravity-gradient term misses its printed digits."""
    note, exact = appendix.linear_note, appendix.linear
    assert rounds_to_printed(study.ft(note.solar_term_m), PRINTED["booms_lin_sp"])
    assert rounds_to_printed(study.ft(note.gravity_term_m), PRINTED["booms_lin_gg"])
    assert rounds_to_printed(study.ft(note.thermal_term_m), PRINTED["booms_lin_th"])
    assert not rounds_to_printed(study.ft(exact.gravity_term_m), PRINTED["booms_lin_gg"])
    # the printed total is the magnitude of a negative sum (booms-appA-sign)
    assert note.total_m < 0.0
    assert rounds_to_printed(abs(study.ft(note.total_m)), PRINTED["booms_lin_total"])
    assert not rounds_to_printed(study.ft(note.total_m), PRINTED["booms_lin_total"])


def test_linear_over_elastica_is_the_notes_clearly_twice(appendix):
    ratio = appendix.linear.total_m / appendix.elastica_tip_m
    assert rounds_to_printed(ratio, PRINTED["booms_lin_ratio"])
    # the tension stiffening makes the elastica deflect less: the ratio is above 1.5
    assert 1.5 < ratio < 2.5


# --- the Figure 23 cases -----------------------------------------------------------------------


def test_case_a_without_sun_is_symmetric_about_both_axes(inputs, case_a):
    row = booms_cases.case_row(inputs.design, "a", inputs.case_map["a"], case_a)
    # gravity gradient alone: both Vs close by the same angle, their axes stay on x
    assert row["upper_change_deg"] < 0.0
    assert row["upper_half_angle_deg"] == pytest.approx(row["lower_half_angle_deg"], abs=1e-6)
    assert row["upper_axis_deg"] == pytest.approx(0.0, abs=1e-6)
    assert row["misalignment_deg"] == pytest.approx(0.0, abs=1e-6)
    assert case_study.mirror_asymmetry_m(case_a, "x") < 1e-6
    assert case_study.mirror_asymmetry_m(case_a, "y") < 1e-6


def test_v_half_angles_are_half_the_angle_between_the_chords(inputs, case_b):
    """The upper V from the tips of the boom table: half the angle between the chords of booms
    1 and 2 (x up, angles from +x)."""
    tips = {row["boom"]: (row["tip_x_ft"], row["tip_y_ft"]) for row in case_b.boom_rows}
    chord = {k: math.atan2(y, x) for k, (x, y) in tips.items()}
    upper = math.degrees(chord[1] - chord[2]) / 2
    assert case_b.case_row["upper_half_angle_deg"] == pytest.approx(upper, abs=1e-9)
    assert case_b.case_row["upper_axis_deg"] == pytest.approx(
        math.degrees(chord[1] + chord[2]) / 2, abs=1e-9
    )


def test_case_a_tip_lies_within_the_round_figures_half_step(case_a):
    """The prediction of booms-case-a-150ft: the elastica's normal tip deflection is within
    half the round figure's step of the printed 'about 150 feet', and not equal to it."""
    tip_ft = abs(study.ft(case_a.solutions[study.LEAD_BOOM].tip_deflection_m()[0]))
    step = BLOCK["statement_round_step_ft"]
    holds, why = check_prediction(
        format_prediction("within_abs", step / 2), tip_ft, PRINTED["booms_a_tip"]
    )
    assert holds, why
    # negative control: the deflection is not the printed figure to a foot
    holds, _ = check_prediction(
        format_prediction("within_abs", 1.0), tip_ft, PRINTED["booms_a_tip"]
    )
    assert not holds


def test_cross_checks_of_case_b_agree_at_their_precision(case_b):
    checks = case_b.check_row
    length_ft = BLOCK["length_ft"]
    # collocation against shooting and against the note's Table 1 constructions
    assert checks["shooting_tip_gap_ft"] < 1e-6 * length_ft
    assert checks["table1_gap_ft"] < 1e-6 * length_ft
    # the sun along y keeps the array symmetric about y only
    assert checks["symmetry_axis"] == "y"
    assert checks["asymmetry_y_ft"] < 1e-6 * length_ft
    assert checks["asymmetry_x_ft"] > 1.0
    # the rigid-link chain converges at first order: extrapolation beats the finer mesh
    assert checks["chain_extrapolated_gap_ft"] < checks["chain_fine_gap_ft"]
    assert checks["chain_fine_gap_ft"] < checks["chain_coarse_gap_ft"]
    ratio = BLOCK["solver"]["chain_links"][1] / BLOCK["solver"]["chain_links"][0]
    assert checks["chain_coarse_gap_ft"] / checks["chain_fine_gap_ft"] == pytest.approx(
        ratio, rel=0.2
    )
    # the expansion of Eq 18 is immaterial for these booms
    assert checks["other_field"] == "exact"
    assert checks["other_field_tip_gap_ft"] < 1e-3 * length_ft
    assert checks["stable"] and checks["lowest_frequency_ratio"] > 0.0


@pytest.mark.parametrize(("case", "axis"), [("a", "both"), ("b", "y"), ("d", "x")])
def test_symmetry_axis_of_each_sun(inputs, case, axis):
    assert booms_cases.symmetry_axis(inputs.case_map[case]) == axis


# --- the words: facts of a few solves fill every template --------------------------------------


@pytest.fixture(scope="module")
def cheap_facts(inputs, case_a, case_b):
    """The facts of the stage from the cheap solves: cases a, b, d, the opposite sun, the
    readings of case a and the low altitudes; the two bracketed searches left out (None)."""
    design, cases = inputs.design, inputs.case_map
    results = {"a": case_a, "b": case_b.result, "d": solved(inputs, "d")}
    opposite = case_study.solve_case(design, study.opposite_case(inputs), inputs.solver)
    readings = case_study.tip_readings_m(design, cases["a"], study.LEAD_BOOM, inputs.solver)
    low_tip, low_omega_sq = {}, {}
    jobs = study.tasks(inputs)
    for unit in study.LOW_ALTITUDE_UNITS:
        solution = jobs[f"case a at {inputs.low_altitude_statement:g} {unit}"]()
        low_tip[unit] = solution.tip_deflection_m()[0]
        low_omega_sq[unit] = booms.orbit_rate_squared(
            design.surface_gravity_m_s2, design.earth_radius_m, study.low_altitude_m(inputs, unit)
        )
    tip = case_b.result.solutions[study.LEAD_BOOM].tip_deflection_m()[0]
    appendix = study.appendix_a(inputs, tip)
    facts = study.facts(
        inputs,
        results,
        opposite,
        [case_b.check_row],
        appendix.linear,
        appendix.linear_note,
        appendix.constants_source_units,
        appendix.note_constants,
        tip,
        appendix.gravity_parameter,
        None,
        case_a.solutions[study.LEAD_BOOM].tip_deflection_m(),
        None,
        {k: study.ft(v) for k, v in readings.items()},
        low_tip,
        low_omega_sq,
    )
    return {**facts, "printed": PRINTED}


def test_every_ledger_entry_and_note_renders_from_the_facts(cheap_facts):
    entries = ledger_text.ledger_entries(LEDGER, cheap_facts)
    notes = ledger_text.notes(NOTES, cheap_facts)
    assert set(notes) <= set(PUB)
    assert {"booms-appA-sign", "booms-case-a-150ft", "booms-linear-analysis"} <= set(entries)
    for key, fields in entries.items():
        for name, text in fields.items():
            assert text and "{" not in text and "  " not in text, (key, name, text)
    # the searches that found nothing are said so
    assert "is not reached between" in entries["booms-case-a-150ft"]["evidence"]
    assert "no 10% overstatement" in entries["booms-linear-analysis"]["evidence"]
    # the printed minus signs are quoted once
    assert (
        entries["booms-appA-sign"]["source_says"] == "eta(l) = -17.8 - 256.7 - 124.6 = 399.1 feet"
    )
    assert (
        notes["booms_lin_ratio"]
        == f"linear / elastica, boom 1, case {BLOCK['linear_example_case']}"
    )


def test_the_sun_side_finding_follows_the_computed_changes(cheap_facts):
    finding = ledger_text.ledger_entries(LEDGER, cheap_facts)["booms-sun-side"]["finding"]
    upper = cheap_facts["upper_change_from_a_deg"]
    assert upper["d"] > 0.0 > upper["opposite"]
    assert finding.startswith("That happens with the sun on the outward vertical")
    swapped = {**cheap_facts, "upper_change_from_a_deg": {"d": -1.0, "opposite": 1.0}}
    finding = ledger_text.ledger_entries(LEDGER, swapped)["booms-sun-side"]["finding"]
    assert finding.startswith("With these inputs")


def test_a_fact_the_study_did_not_compute_is_an_error(cheap_facts):
    missing = {k: v for k, v in cheap_facts.items() if k != "readings_ft"}
    with pytest.raises(ledger_text.TemplateError, match="readings_ft"):
        ledger_text.ledger_entries(LEDGER, missing)


# --- the whole stage (every solve in turn) -----------------------------------------------------


@pytest.fixture(scope="module")
def results(inputs):
    """The whole stage at its shipped inputs, its independent solves side by side as the
    stage's job runs them."""
    return study.run(inputs, runner=parallel.run_side_by_side)


def test_every_scored_row_is_printed_or_its_ledger_prediction_holds(results):
    rows = presentation.scored_values(results)
    assert {key for key, *_ in rows} == set(PUB)
    for key, value, ledger, prediction in rows:
        if prediction:
            assert ledger, key
            holds, why = check_prediction(prediction, value, PRINTED[key])
            assert holds, (key, why)
        else:
            assert rounds_to_printed(value, PRINTED[key]), (key, value)


def test_the_recorder_takes_the_stages_rows_and_entries(results, tmp_path):
    facts = {**results.facts, "printed": PRINTED}
    recorder = Recorder([{"id": key} for key in PUB])
    presentation.record(
        recorder,
        results,
        ledger_text.notes(NOTES, facts),
        ledger_text.ledger_entries(LEDGER, facts),
    )
    recorder.write(tmp_path / "reproduced.csv", tmp_path / "ledger.json")
    assert (tmp_path / "reproduced.csv").read_text().count("\n") == len(PUB) + 1


def test_headline_against_independent_computations(results):
    headline = presentation.headline(results)
    radius_km, altitude_km = BLOCK["earth_radius_km"], BLOCK["altitude_km"]
    omega_sq = (
        BLOCK["earth_surface_gravity_km_per_s2"] * radius_km**2 / (radius_km + altitude_km) ** 3
    )
    assert headline["omega_sq_per_s2"] == pytest.approx(omega_sq, rel=1e-12, abs=0.0)
    # 3 rho omega^2 l^4 / EI in the note's units (slug/ft, ft, lb ft^2)
    slug_per_ft = BLOCK["weight_per_length_lbf_per_ft"] / (
        BLOCK["standard_gravity_m_per_s2"] / FOOT_M
    )
    load = 3 * slug_per_ft * omega_sq * BLOCK["length_ft"] ** 4 / BLOCK["bending_stiffness_lbf_ft2"]
    assert headline["gravity_parameter"] == pytest.approx(load, rel=1e-9)
    for row in results.case_rows:
        angles = headline["v_half_angles_deg"][row["case"]]
        assert angles["upper"] == row["upper_half_angle_deg"]
    assert headline["linear_over_elastica"] == pytest.approx(
        headline["linear_tip_ft"] / headline["elastica_tip_ft"], rel=1e-12
    )


def test_sweeps_and_searches_cover_the_configured_grids(results):
    sweeps = BLOCK["sweeps"]
    lengths = sorted({row["value"] for row in results.sweep_rows if row["parameter"] == "length_m"})
    assert lengths == pytest.approx(list(np.linspace(*sweeps["length_ft"], sweeps["points"])))
    # case a has no sun: no temperature sweep
    swept = {(row["case"], row["parameter"]) for row in results.sweep_rows}
    assert ("a", "delta_t_max_k") not in swept and ("b", "delta_t_max_k") in swept
    search = BLOCK["equilibrium_search"]
    starts = search["curl_points"] * len(search["bends_rad"])
    coarse = {row["case"]: row["chain_coarse_gap_ft"] for row in results.check_rows}
    assert search["links"] == BLOCK["solver"]["chain_links"][0]
    for row in results.search_rows:
        assert row["starts"] == starts
        assert 1 <= row["distinct"] <= row["converged"] <= starts
        # the branch the collocation found is among the equilibria: its tip lies off the
        # elastica's by the discretisation error of the same chain in the cross-checks
        assert row["branch_tip_gap_ft"] == pytest.approx(coarse[row["case"]], rel=1e-3)
    # the linear analysis overstates more as the loads grow
    ratios = [p.linear_normal_m / p.nonlinear_normal_m for p in results.branch]
    assert all(b > a for a, b in itertools.pairwise(ratios))


def test_macros_and_switches_quote_the_tables(results):
    values = presentation.macros(results)
    switches = presentation.switches(results)
    cases = {row["case"]: row for row in results.case_rows}
    for name, row in cases.items():
        assert values[f"Upper{name.upper()}"] == row["upper_half_angle_deg"]
        assert values[f"TipOne{name.upper()}"] == row["boom1_tip_normal_ft"]
    assert values["NominalHalfAngle"] == pytest.approx(BLOCK["v_half_angle_deg"], rel=1e-12)
    assert values["ExampleCase"] == BLOCK["linear_example_case"]
    assert values["StabilityLinks"] == BLOCK["solver"]["chain_links"][1]
    # the design in the note's units, read back from SI: the configured digits
    assert float(values["Length"]) == BLOCK["length_ft"]
    assert float(values["Stiffness"]) == BLOCK["bending_stiffness_lbf_ft2"]
    assert float(values["Altitude"]) == BLOCK["altitude_km"]
    for name, case in BLOCK["cases"].items():
        assert float(values[f"DeltaT{name.upper()}"]) == case["delta_t_max_degf"]
    links = BLOCK["solver"]["chain_links"]
    assert values["ChainLinks"] == f"{links[0]} and {links[1]}"
    # the note's round figure is quoted as printed, not as reproduced
    assert values["StatementTip"] == PRINTED["booms_a_tip"]
    assert values["StatementTip"] != f"{values['CaseATip']:.0f}"
    # the case a tip against the note's round figure, as the section words it
    below = values["CaseATip"] < PUB["booms_a_tip"]["value"]
    assert switches["CaseABelowStatement"] is below
    assert switches["BranchAllStable"] is all(row["stable"] for row in results.branch_rows)
    growth = {row["case"]: row["coriolis_growth_ratio"] for row in results.check_rows}
    assert switches["ConservativeGrowthZero"] is (growth["a"] == 0.0)
    # the ledger's evidence quotes the computed numbers
    facts = {**results.facts, "printed": PRINTED}
    sign = ledger_text.ledger_entries(LEDGER, facts)["booms-appA-sign"]["evidence"]
    assert f"total {study.ft(results.linear_note.total_m):.2f} ft" in sign
    assert f"eta = {study.ft(results.elastica_tip_m):.2f} ft" in sign
