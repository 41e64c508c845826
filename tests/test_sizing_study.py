"""The sizing study (studies.sizing) at the shipped inputs, in process: its scored values against
the printed digits, its designs and the stick-design interface against hand computations from
the config, and its presentation's scored rows, ledger and notes.

The spin selection that the stage reads (results/spin/selection.json) is built here from the
config's selected rate (seed 000 ch. 3: 12 rev/hr), by hand: 2 pi / 3600 rad/s per rev/hr.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from pipeline import ledger_text
from pipeline.configcheck import load_config_file
from pipeline.record import Recorder
from pipeline.scoring import check_prediction, printed_decimal, rounds_to_printed
from presentation import sizing as presentation
from studies import sizing as study
from studies import sizing_variants as variants
from tests.published import published

ROOT = Path(__file__).resolve().parents[1]
PUB = published("sizing")
PRINTED = {key: row["published"] for key, row in PUB.items()}
BLOCK = load_config_file(ROOT / "config" / "config.yaml")["sizing"]
RATE_REV_PER_HR = BLOCK["selected_spin_rate_rev_per_hr"]
SPIN = RATE_REV_PER_HR * 2 * math.pi / 3600
SELECTION = {"spin_rate_rev_per_hr": RATE_REV_PER_HR, "spin_rate_rad_s": SPIN}
# the rows whose ledger entries explain a disagreement with the print, behind a search
EXPLAINED = {"t22_ms_200_08", "t22_ms_250_01", "ch2_nominal_H", "s22_specific_stiffness"}


@pytest.fixture(scope="module")
def results():
    return study.run(study.build_inputs(BLOCK, SELECTION, PRINTED))


@pytest.fixture(scope="module")
def recorded(results, tmp_path_factory):
    """The rows and ledger as the stage writes them, through the recorder."""
    recorder = Recorder(PUB.values())
    notes = ledger_text.notes(ROOT / "paper" / "notes" / "sizing.yaml", results.facts)
    entries = ledger_text.ledger_entries(ROOT / "paper" / "ledger" / "sizing.yaml", results.facts)
    presentation.record(recorder, results, notes, entries)
    out = tmp_path_factory.mktemp("sizing")
    recorder.write(out / "reproduced.csv", out / "ledger.json")
    rows = {row.id: row for row in results.scored}
    return rows, notes, entries


# ------------------------------------------------------------------------ hand computations
def allowed_error_m():
    """c / (4 f), the lambda/4 accuracy of sec. 1.1."""
    return (
        BLOCK["accuracy_wavelength_fraction_1"]
        * BLOCK["speed_of_light_m_per_s"]
        / BLOCK["wave_frequency_hz"]
    )


def tables_specific_stiffness():
    """E0/rho_s rounded to the configured significant digits, by string formatting."""
    digits = BLOCK["specific_stiffness_significant_digits"]
    return float(f"{BLOCK['youngs_modulus_pa'] / BLOCK['density_kg_per_m3']:.{digits}g}")


def tube_diameter(spin, segment_length, mass_ratio, imperfection_factor=None):
    """Eqs 2.6-2.8 by hand: H^2/8 = margin k g(delta) (1 + m_r) Omega^2 R L^4 / (eps E0/rho_s)."""
    delta = BLOCK["imperfection_1"]
    if imperfection_factor is None:
        imperfection_factor = delta / (1 + delta)  # the step law of Eq 2.4
    gyration = (
        BLOCK["load_margin_1"]
        * BLOCK["error_coefficient_1"]
        * imperfection_factor
        * (1 + mass_ratio)
        * spin**2
        * BLOCK["radius_m"]
        * (segment_length / 2) ** 4
        / (allowed_error_m() * tables_specific_stiffness())
    )
    return math.sqrt(8 * gyration)


def tube_mass(diameter):
    """rho pi H t 2s (Eq 2.9)."""
    return (
        BLOCK["density_kg_per_m3"]
        * math.pi
        * diameter
        * BLOCK["wall_thickness_m"]
        * BLOCK["stick_length_m"]
    )


ELEMENTS_KG = BLOCK["element_mass_per_length_kg_per_m"] * BLOCK["stick_length_m"]


# ------------------------------------------------------------------------------ scored rows
def test_every_published_row_is_scored_once(results):
    ids = [row.id for row in results.scored]
    assert len(ids) == len(set(ids)) == len(PUB)
    assert set(ids) == set(PUB)


def test_every_row_rounds_to_its_print_but_the_explained_ones(results):
    for row in results.scored:
        matches = rounds_to_printed(row.reproduced, PRINTED[row.id])
        assert matches == (row.id not in EXPLAINED), (row.id, row.reproduced, PRINTED[row.id])


def test_explained_rows_meet_their_prediction_and_a_moved_value_does_not(results, recorded):
    rows, _, entries = recorded
    named = {row.id for row in results.scored if row.ledger}
    assert named == EXPLAINED
    for key in EXPLAINED:
        row = rows[key]
        assert row.ledger in entries
        spec = presentation.prediction(row, PRINTED)
        assert check_prediction(spec, row.reproduced, PRINTED[key])[0], (key, spec)
        # negative controls: a value beyond what the explanation admits
        if row.readings:  # just outside the readings it searched, on either side
            moved = (1.01 * max(row.readings), 0.99 * min(row.readings))
        else:  # a boundary cell moved by 5 %, many units of its last digit
            moved = (1.05 * row.reproduced,)
        for value in moved:
            assert not check_prediction(spec, value, PRINTED[key])[0], (key, spec, value)


def test_boundary_cells_lie_within_a_unit_of_their_print(results):
    """The two Table 2-2 masses that miss their kilogram sit near the half-kilogram boundary;
    their distance from it is recomputed here from the printed digits."""
    assert {cell["id"] for cell in results.boundary_cells} == {"t22_ms_200_08", "t22_ms_250_01"}
    for cell in results.boundary_cells:
        printed = PUB[cell["id"]]["value"]
        assert abs(cell["value"] - printed) <= 1.0
        assert cell["gap"] == pytest.approx(abs(abs(cell["value"] - printed) - 0.5), abs=1e-9)
        assert cell["gap"] < 0.05  # far nearer the boundary than the kilogram it misses


# ---------------------------------------------------------------- designs by hand (Sec. 4.2)
def test_section_tube_is_eq_2_8_with_one_mass_ratio_update(results):
    """m_s grows as H, and H as sqrt(1 + m_r): the single update is closed form."""
    length = BLOCK["design_segment_length_m"]
    first = tube_diameter(SPIN, length, 0.0)
    ratio = ELEMENTS_KG / tube_mass(first)
    diameter = tube_diameter(SPIN, length, ratio)
    assert diameter == pytest.approx(first * math.sqrt(1 + ratio), rel=1e-12)
    tube = results.section.tube
    assert tube.H_m == pytest.approx(diameter, rel=1e-12)
    assert tube.mass_kg == pytest.approx(tube_mass(diameter), rel=1e-12)
    assert tube.mass_ratio == pytest.approx(ratio, rel=1e-12)
    # and the printed digits of sec. 4.2
    assert rounds_to_printed(tube.H_m, PRINTED["s42_tube_H"])
    assert rounds_to_printed(tube.mass_kg, PRINTED["s42_tube_ms"])


def test_converged_tube_solves_the_cubic_of_its_mass_ratio(results):
    """Fixed point m_r = M_e / (m0 sqrt(1 + m_r)): with x = 1 + m_r, x (x - 1)^2 = (M_e/m0)^2,
    solved as a polynomial (a second method beside the library's bisection)."""
    m0 = tube_mass(tube_diameter(SPIN, BLOCK["design_segment_length_m"], 0.0))
    c = ELEMENTS_KG / m0
    roots = np.roots([1.0, -2.0, 1.0, -(c**2)])
    x = max(r.real for r in roots if abs(r.imag) < 1e-12 and r.real > 1)
    fixed = results.section.tube_fixed_point
    assert fixed.mass_ratio == pytest.approx(x - 1, rel=1e-9)
    assert fixed.mass_kg == pytest.approx(m0 * math.sqrt(x), rel=1e-9)
    assert fixed.mass_kg < results.section.tube.mass_kg  # converging lightens the tube
    assert results.achieved_margins["tube_fixed_point"] == pytest.approx(
        BLOCK["load_margin_1"], rel=1e-9
    )


def test_section_truss_follows_eqs_2_12_and_2_14(results):
    """Width H = sqrt(18 I/A) (A_s = 9 A_l), b = INT(2L / (H tan phi)), H_s = 2L / (b tan phi)."""
    truss = results.section.truss
    length, phi = BLOCK["design_segment_length_m"], math.radians(BLOCK["diagonal_angle_deg"])
    first_gyration = tube_diameter(SPIN, length, 0.0) ** 2 / 8  # Eq 2.6's I0/A_s at m_r = 0
    assert truss.H_required_m == pytest.approx(
        math.sqrt(18 * first_gyration * (1 + truss.mass_ratio)), rel=1e-12
    )
    bays = math.floor(length / (truss.H_required_m * math.tan(phi)))
    assert truss.bays == bays
    assert truss.H_m == pytest.approx(length / (bays * math.tan(phi)), rel=1e-12)
    assert truss.H_m >= truss.H_required_m
    for key, got in (
        ("s42_truss_Hs", truss.H_m),
        ("s42_truss_Dl", 100 * truss.D_longeron_m),
        ("s42_truss_Dd", 100 * truss.D_diagonal_m),
        ("s42_truss_ms", truss.mass_kg),
    ):
        assert rounds_to_printed(got, PRINTED[key]), key


def test_the_integer_angle_search_finds_the_printed_thirty_degrees(results):
    assert results.angle_found_deg == PUB["s42_truss_phi"]["value"]
    low, high = BLOCK["diagonal_angle_search_deg"]
    assert low <= results.angle_found_deg <= high
    # the angle alone moved by one degree reproduces fewer cells of Table 2-2
    settings = variants.grid_settings(BLOCK)
    basis = results.facts["basis"]
    for other in (results.angle_found_deg - 1, results.angle_found_deg + 1):
        cells = variants.cell_values(variants.grid(settings, basis, phi_deg=other))
        assert variants.count_matches(cells, PRINTED, "t22")[0] < results.angle_cells


def test_other_statements_by_hand(results):
    rows = {row.id: row.reproduced for row in results.scored}
    assert rows["s11_accuracy"] == pytest.approx(100 * allowed_error_m(), rel=1e-15)
    tolerance, thickness = BLOCK["wall_thickness_tolerance_m"], BLOCK["wall_thickness_m"]
    assert rows["s24_thickness_I_error"] == pytest.approx(100 * tolerance / thickness, rel=1e-15)
    exact = BLOCK["youngs_modulus_pa"] / BLOCK["density_kg_per_m3"]
    assert rows["s22_specific_stiffness"] == pytest.approx(exact, rel=1e-15)
    minimum = BLOCK["minimum_spin_rate_rev_per_hr"] * 2 * math.pi / 3600
    first = tube_diameter(minimum, BLOCK["design_segment_length_m"], 0.0)
    ratio = ELEMENTS_KG / tube_mass(first)
    assert rows["ch1_tube_H_1rev"] == pytest.approx(first * math.sqrt(1 + ratio), rel=1e-12)


# ------------------------------------------------------------------- searches and sub-studies
def test_variant_study_singles_out_the_configured_inputs(results):
    rows = {row["variant"]: row for row in results.variants}
    found = results.variants[0]
    assert found["variant"] == "found"
    assert found["cells"] == sum(1 for key in PUB if key.startswith(("t21_", "t22_")))
    assert found["matched"] == found["cells"] - 2  # the two boundary cells
    assert all(row["matched"] < found["matched"] for key, row in rows.items() if key != "found")
    for key in variants.PERTURBED_INPUTS:
        assert {f"{key}-", f"{key}+"} <= rows.keys()
    assert rows["specific-stiffness-as-printed"]["matched"] < found["matched"]


def test_specific_stiffness_is_the_rounded_ratio_not_the_printed_one(results):
    assert results.facts["specific_stiffness"] == tables_specific_stiffness()
    printed = PUB["s22_specific_stiffness"]["value"]
    # the density that the printed ratio would need at the stated modulus
    assert results.facts["density_for_printed"] == pytest.approx(
        BLOCK["youngs_modulus_pa"] / printed, rel=1e-15
    )


def test_intermediate_roundings_move_the_boundary_cells_but_lose_others(results):
    masses, matched = results.rounding_masses, results.rounding_matched
    assert set(masses) == set(variants.INTERMEDIATE_ROUNDINGS)
    mass_cells = sum(1 for key in PUB if key.startswith("t22_ms_"))
    assert all(n == mass_cells for _, n in matched.values())
    for cell in ("t22_ms_200_08", "t22_ms_250_01"):
        assert any(rounds_to_printed(m[cell], PRINTED[cell]) for m in masses.values())
    assert max(m for m, _ in matched.values()) < mass_cells


def test_nominal_deflection_search_finds_no_reading_of_the_printed_width(results):
    nominal = results.facts["nominal"]
    rates = len(BLOCK["spin_rates_rev_per_hr"])
    assert len(nominal.readings) == rates * 2 * 2 * 2  # 2L or L, margin or not, m_r or not
    assert nominal.hits == []
    printed = PUB["ch2_nominal_H"]["value"]
    assert max(nominal.same_stick_widths_m) < printed
    # the whole deflection (g = 1) at the selected rate, by hand with the single update
    length = BLOCK["design_segment_length_m"]
    first = tube_diameter(SPIN, length, 0.0, imperfection_factor=1.0)
    ratio = ELEMENTS_KG / tube_mass(first)
    assert nominal.at_selected.H_m == pytest.approx(first * math.sqrt(1 + ratio), rel=1e-12)
    # the rate found for the printed width gives it back (H grows with the spin rate)
    rate = nominal.rate_for_printed_rev_per_hr * 2 * math.pi / 3600
    first = tube_diameter(rate, length, 0.0, imperfection_factor=1.0)
    ratio = ELEMENTS_KG / tube_mass(first)
    assert first * math.sqrt(1 + ratio) == pytest.approx(printed, rel=1e-9)


def test_segment_study_calibrates_the_joint_mass_at_the_design(results):
    fraction = BLOCK["joint_mass_fraction_1"]
    length = BLOCK["design_segment_length_m"]
    segments = BLOCK["stick_length_m"] / length
    joint = fraction * results.section.tube.mass_kg / (segments + 1)
    assert results.joint_tube_kg == pytest.approx(joint, rel=1e-12)
    for row in results.segments:
        count = row["segments"]
        assert row["segment_length_m"] == BLOCK["stick_length_m"] / count
        assert row["tube_with_joints_kg"] == pytest.approx(
            row["tube_kg"] + (count + 1) * joint, rel=1e-12
        )
    # one segment of the full length: the tube grows as (2L)^2 from the design
    whole = next(row for row in results.segments if row["segments"] == 1)
    first = tube_diameter(SPIN, BLOCK["stick_length_m"], 0.0)
    ratio = ELEMENTS_KG / tube_mass(first)
    assert whole["tube_kg"] == pytest.approx(tube_mass(first * math.sqrt(1 + ratio)), rel=1e-12)


# ----------------------------------------------------------------- the stick-design interface
def test_stick_design_interface_against_hand_computations(results):
    """Each value of stick_design.json that spin, loads, members and vibration read."""
    record = results.stick_design
    length = BLOCK["design_segment_length_m"]
    assert record["spin_rate_rad_s"] == pytest.approx(SPIN, rel=1e-15)
    assert record["segment_length_m"] == length
    assert record["stick_length_m"] == BLOCK["stick_length_m"]
    assert record["radius_m"] == BLOCK["radius_m"]
    assert record["element_mass_per_length_kg_per_m"] == BLOCK["element_mass_per_length_kg_per_m"]
    first = tube_diameter(SPIN, length, 0.0)
    diameter = first * math.sqrt(1 + ELEMENTS_KG / tube_mass(first))
    thickness = BLOCK["wall_thickness_m"]
    tube = record["tube"]
    assert tube["H_m"] == pytest.approx(diameter, rel=1e-12)
    assert tube["t_m"] == thickness
    assert tube["A_m2"] == pytest.approx(math.pi * diameter * thickness, rel=1e-12)
    assert tube["I_m4"] == pytest.approx(math.pi * diameter**3 * thickness / 8, rel=1e-12)
    assert tube["mass_kg"] == pytest.approx(tube_mass(diameter), rel=1e-12)
    truss = record["truss"]
    phi = math.radians(BLOCK["diagonal_angle_deg"])
    longeron = math.pi * truss["D_longeron_m"] * thickness
    diagonal = math.pi * truss["D_diagonal_m"] * thickness
    assert truss["phi_deg"] == BLOCK["diagonal_angle_deg"]
    assert truss["t_m"] == thickness
    assert truss["A_m2"] == pytest.approx(3 * longeron + 6 * diagonal / math.sin(phi), rel=1e-12)
    assert truss["I_m4"] == pytest.approx(longeron * truss["H_m"] ** 2 / 2, rel=1e-12)  # Eq 2.11
    assert truss["H_m"] == pytest.approx(length / (truss["bays"] * math.tan(phi)), rel=1e-12)
    assert truss["mass_kg"] == pytest.approx(
        BLOCK["density_kg_per_m3"] * truss["A_m2"] * BLOCK["stick_length_m"], rel=1e-12
    )
    assert record["design"] == BLOCK["downstream_design"] == "tube"
    # the thesis's downstream m_s (sec. 4.4.4, "with antenna elements"): 12,573 kg
    assert record["stick_mass_kg"] == pytest.approx(tube_mass(diameter) + ELEMENTS_KG, rel=1e-12)
    assert round(record["stick_mass_kg"]) == 12573


# ------------------------------------------------------------------ words and presentation
def test_ledger_and_notes_render_from_the_facts(results, recorded):
    _, notes, entries = recorded
    assert set(notes) == set(PUB)
    assert notes["t21_ms_250_12"] == f"m_r: {BLOCK['mass_ratio_mode']}"
    assert notes["s42_truss_phi"].endswith(f"({results.angle_cells})")
    evidence = entries["sizing-nominal-deflection"]["evidence"]
    assert "Readings searched: 120" in evidence
    assert f"0 give the printed {PRINTED['ch2_nominal_H']} m" in evidence
    density = BLOCK["youngs_modulus_pa"] / PUB["s22_specific_stiffness"]["value"]
    assert f"rho_s = {density:.1f} kg/m3" in entries["sizing-specific-stiffness"]["evidence"]
    assert "the best reproduces 43 of the 45" in entries["sizing-rounding-boundary"]["finding"]
    for key in ("t22_ms_200_08", "t22_ms_250_01"):
        assert key in entries["sizing-rounding-boundary"]["evidence"]


def test_a_template_naming_an_uncomputed_fact_is_an_error(results, tmp_path):
    broken = tmp_path / "ledger.yaml"
    broken.write_text(
        "sizing-x:\n  topic: t\n  source_says: s\n  finding: '{{ no_such_fact }}'\n  evidence: e\n"
    )
    with pytest.raises(ledger_text.TemplateError, match="no_such_fact"):
        ledger_text.ledger_entries(broken, results.facts)


def test_tables_mark_exactly_the_cells_off_their_print(results):
    marked = 0
    for shape in ("tube", "truss"):
        cells, _ = presentation.grid_table_cells(results, shape)
        marked += sum(str(text).endswith(r"$^\dagger$") for text in cells.to_numpy().ravel())
    assert marked == len(results.boundary_cells)


def test_printed_unit_is_one_in_the_last_printed_digit():
    assert study.printed_unit("80") == 1.0
    assert study.printed_unit("0.545") == pytest.approx(1e-3, rel=1e-15)
    assert float(printed_decimal("7.724e7")) == 7.724e7


def test_the_quoted_inputs_and_statements_follow_the_block_and_the_printed_rows(results):
    """The section's configured and printed numbers are the block's and the published rows'."""
    quoted = presentation.input_macros(results)
    assert quoted["GridSpinRates"] == (
        f"{min(BLOCK['spin_rates_rev_per_hr']):g}--{max(BLOCK['spin_rates_rev_per_hr']):g}"
    )
    lengths = [f"{length:g}" for length in BLOCK["segment_lengths_m"]]
    assert quoted["GridSegmentLengths"] == ", ".join(lengths[:-1]) + " and " + lengths[-1]
    assert quoted["YoungsModulusGPa"] == pytest.approx(BLOCK["youngs_modulus_pa"] * 1e-9)
    assert quoted["Density"] == BLOCK["density_kg_per_m3"]
    assert quoted["ThicknessToleranceMm"] == pytest.approx(
        BLOCK["wall_thickness_tolerance_m"] * 1e3
    )
    # Eqs 2.22 and 2.26 print 72 sqrt(3) at n_b = 1.5
    assert quoted["RodDiameterConstant"] == pytest.approx(
        72 * BLOCK["buckling_safety_factor_1"] / 1.5
    )
    assert quoted["PrintedTubeHMin"] == PRINTED["ch1_tube_H_1rev"]
    assert quoted["PrintedThicknessIError"] == PRINTED["s24_thickness_I_error"]
    assert quoted["PrintedNominalH"] == PRINTED["ch2_nominal_H"]
