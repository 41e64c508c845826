"""The meteoroid study (studies.meteoroids) at the shipped inputs, and its presentation's
scored rows, ledger and notes."""

import math
from pathlib import Path

import pytest

from pipeline import ledger_text
from pipeline.configcheck import load_config_file
from pipeline.record import Recorder
from pipeline.scoring import rounds_to_printed
from presentation import meteoroids as presentation
from studies import meteoroids as study
from tests.published import published

ROOT = Path(__file__).resolve().parents[1]
PUB = published("meteoroids")
BLOCK = load_config_file(ROOT / "config" / "config.yaml")["meteoroids"]
# Two member types in the shape of members.json: a stick of 3 longerons, 4 diagonal cords.
MEMBERS = {
    "stick": {
        "count": 2,
        "rods": [{"role": "longeron", "diameter_m": 0.02, "count": 3, "length_m": 500.0}],
    },
    "diagonal": {
        "count": 10,
        "rods": [{"role": "cord", "diameter_m": 0.001, "count": 4, "length_m": 25.0}],
    },
}


@pytest.fixture(scope="module")
def results():
    inputs = study.build_inputs(
        BLOCK,
        MEMBERS,
        PUB["ch4-rate-per-second"]["value"],
        PUB["ch4-rate-exponent"]["value"],
    )
    return study.run(inputs)


def test_every_scored_row_rounds_to_its_printed_value(results):
    rows = presentation.scored_values(results)
    assert {key for key, _, _ in rows} == set(PUB)
    for key, value, _ in rows:
        assert rounds_to_printed(value, PUB[key]["published"]), (key, value)


def test_swept_area_ratio_is_the_closed_form_of_the_section(results):
    gamma, a = BLOCK["flux_mass_exponent"], BLOCK["penetration_mass_exponent"]
    # (2/3)^(gamma/3a) / (gamma/a - 1) * Gamma(gamma/3a + 2), with velocity exponent 2/3
    expected = (2 / 3) ** (gamma / (3 * a)) / (gamma / a - 1) * math.gamma(gamma / (3 * a) + 2)
    assert results.swept_area_ratio == pytest.approx(expected, rel=1e-12)
    assert results.rate_exponent == pytest.approx(1 - gamma / a, rel=1e-12)


def test_rms_speed_from_the_mean_speed(results):
    # Maxwell distribution: V_ave = sqrt(8 / (3 pi)) U (Eq 9)
    u = BLOCK["average_speed_m_per_s"] / math.sqrt(8 / (3 * math.pi))
    assert results.rms_speed_m_s == pytest.approx(u, rel=1e-12)


def test_structure_risk_follows_the_power_law_of_each_rod_set(results):
    life = BLOCK["mission_life_years"] * BLOCK["seconds_per_year_s"]
    lengths = {("stick", "longeron"): 2 * 3 * 500.0, ("diagonal", "cord"): 10 * 4 * 25.0}
    diameters = {("stick", "longeron"): 0.02, ("diagonal", "cord"): 0.001}
    total = 0.0
    for row in results.risk:
        key = (row["member_type"], row["role"])
        assert row["total_length_m"] == lengths[key]
        # N_f = c d^e per metre per second, d in cm
        expected = results.rate_per_m_s * (diameters[key] * 100) ** results.rate_exponent
        expected *= lengths[key] * life
        assert row["expected_fractures"] == pytest.approx(expected, rel=1e-12)
        total += expected
    assert len(results.risk) == 2
    assert results.structure_expected == pytest.approx(total, rel=1e-12)
    assert results.structure_probability == pytest.approx(1 - math.exp(-total), rel=1e-12)
    assert study.worst_rod_set(results.risk)["role"] == "cord"  # the thin rods carry the risk


def test_closed_forms_agree_with_quadrature(results):
    # the quadratures run at a relative accuracy of 1e-12 (lss.meteoroids._QUAD_EPSREL)
    for row in results.checks:
        assert abs(row["relative_difference"]) < 1e-8, row["check"]


def test_damping_holds_the_error_to_the_allowance(results):
    allowed = BLOCK["reflector"]["allowed_error_rad"]
    # Eq C-21: theta = C / sqrt(g)
    assert results.pointing["damped_error_coefficient"] / math.sqrt(results.damping) == (
        pytest.approx(allowed, rel=1e-12)
    )
    assert results.pointing["undamped_error_rad"] > allowed


def test_ledger_and_notes_render_from_the_facts_and_record(results, tmp_path):
    facts = {**results.facts, "printed": {key: row["published"] for key, row in PUB.items()}}
    entries = ledger_text.ledger_entries(ROOT / "paper/ledger/meteoroids.yaml", facts)
    notes = ledger_text.notes(ROOT / "paper/notes/meteoroids.yaml", facts)
    assert f"g = {results.damping:.4e}" in entries["met-c8-rounded-momentum"]["evidence"]
    assert entries["met-tubes"]["evidence"].startswith("0 of 2 rod sets")
    assert "U = 21.7 km/s" in notes["ch4-density-constant"]
    recorder = Recorder(PUB.values())
    presentation.record(recorder, results, notes, entries)
    recorder.write(tmp_path / "reproduced.csv", tmp_path / "ledger.json")


def test_a_missing_fact_stops_the_ledger(results):
    facts = {key: value for key, value in results.facts.items() if key != "damping"}
    facts["printed"] = {key: row["published"] for key, row in PUB.items()}
    with pytest.raises(ledger_text.TemplateError, match="damping"):
        ledger_text.ledger_entries(ROOT / "paper/ledger/meteoroids.yaml", facts)


def test_the_reflector_figure_labels_the_configured_life():
    """The undamped line's label follows the configured reflector life, not a typed figure."""
    block = {
        **BLOCK,
        "reflector": {**BLOCK["reflector"], "life_s": 2 * BLOCK["reflector"]["life_s"]},
    }
    inputs = study.build_inputs(
        block, MEMBERS, PUB["ch4-rate-per-second"]["value"], PUB["ch4-rate-exponent"]["value"]
    )
    longer = study.run(inputs)
    assert longer.reflector_life_years == pytest.approx(
        2 * BLOCK["reflector"]["life_s"] / BLOCK["seconds_per_year_s"], rel=1e-15
    )
    figure = presentation.reflector_figure(longer)
    labels = [line.get_label() for line in figure.axes[0].get_lines()]
    assert f"undamped, {longer.reflector_life_years:.2g} years" in labels
    assert "undamped, 20 years" in labels
