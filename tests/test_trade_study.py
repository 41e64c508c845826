"""The trade study follows the design (studies.trade): its basis is the design's, its grid lies
around the design and holds the design's point, its tables are drawn at the design's frequency
and imperfection, and the macros the section words its conclusions from follow."""

import copy
import math
import re

import pytest
import yaml

from lss import sizing, trade
from lss import trade_montecarlo as mc
from pipeline import configcheck
from pipeline.io import read_json, write_json
from presentation import trade as presentation
from studies import trade as study
from studies import trade_phase
from tests.workflow_util import ROOT

CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
# the trade rules pass the trade block and the shared constants (workflow/rules/trade.smk)
CFG = CONFIG["trade"] | CONFIG["constants"]
SHIPPED = yaml.safe_load((ROOT / "config" / "design.yaml").read_text())["design"]
SECTION = (ROOT / "paper" / "sections" / "trade.tex").read_text()


def modified_design(stick_m=800.0, frequency_hz=8.0e9, segment_m=200.0, spin=None):
    design = copy.deepcopy(SHIPPED)
    design["geometry"].update(stick_length_m=stick_m, segment_length_m=segment_m)
    design["antenna"]["wave_frequency_hz"] = frequency_hz
    if spin is not None:
        design["spin"]["spin_rate_rev_per_hr"] = spin
    return design


MODIFIED = modified_design()


@pytest.fixture(scope="module")
def montecarlo():
    """A small pooled Monte Carlo (the macros quote its realisations and largest z)."""
    samples = mc.mainlobe_chunk(
        CFG["monte_carlo_elements_per_side"],
        CFG["monte_carlo_rms_phase_rad"],
        20,
        mc.chunk_generator(CFG["monte_carlo_seed"], 0),
    )
    chunks = [{"chunk": 0, "samples": [vars(s) for s in samples]}]
    cfg = CFG | {"monte_carlo_chunks": 1}
    return presentation.montecarlo_frame(trade_phase.montecarlo_summary(cfg, chunks))


@pytest.fixture(scope="module")
def shipped():
    inputs = study.build_inputs(CFG, SHIPPED)
    return study.run(inputs, study.sweep(inputs))


@pytest.fixture(scope="module")
def modified():
    inputs = study.build_inputs(CFG, MODIFIED)
    return study.run(inputs, study.sweep(inputs))


def follows_design(segment_lengths_m, frequencies_hz, design) -> bool:
    """The grid's segments cut the design's stick into whole numbers of equal segments and its
    frequencies are the configured factors of the design's (the design's own among them)."""
    stick = design["geometry"]["stick_length_m"]
    frequency = design["antenna"]["wave_frequency_hz"]
    cut = all(
        length <= stick and math.isclose(stick / length, round(stick / length), rel_tol=1e-12)
        for length in segment_lengths_m
    )
    wanted = {f * frequency for f in CFG["frequency_factors_1"]} | {frequency}
    return cut and set(frequencies_hz) == wanted


# ------------------------------------------------------------------------- basis and grid
def test_the_basis_is_the_design_s_own():
    """Against the sizing stage's own reader of the same facts (the reproduction's sizing
    block, which states the shipped design): equal but for c (SI here, the thesis's 3e8 there),
    the unrounded E/rho and R (1000/sqrt(3), printed 577.35)."""
    basis = study.build_inputs(CFG, SHIPPED).basis
    reproduction = sizing.basis_from_config(
        CONFIG["sizing"]
        | {
            "speed_of_light_m_per_s": CFG["speed_of_light_m_per_s"],
            "specific_stiffness_significant_digits": 0,
        }
    )
    assert basis.radius_m == pytest.approx(reproduction.radius_m, rel=1e-5)
    assert basis.radius_m == pytest.approx(SHIPPED["geometry"]["stick_spacing_m"] / math.sqrt(3))
    for field in ("specific_stiffness_m2_per_s2", "allowed_error_m", "density_kg_per_m3"):
        assert getattr(basis, field) == pytest.approx(getattr(reproduction, field), rel=1e-12)
    assert basis.allowed_error_m == pytest.approx(
        0.25 * CFG["speed_of_light_m_per_s"] / 1.5e10, rel=1e-12
    )


def test_the_shipped_design_gives_the_grid_around_the_source_stick():
    axes = study.build_inputs(CFG, SHIPPED).axes
    assert axes.segment_lengths_m == (100.0, 125.0, 200.0, 250.0, 500.0, 1000.0)
    assert axes.frequencies_hz == (7.5e9, 1.5e10, 3.0e10)
    assert axes.imperfections == pytest.approx((0.05, 0.10, 0.20), rel=1e-12)
    assert 12.0 in axes.spin_rates_rev_per_hr


def test_a_modified_design_moves_the_grid_and_the_old_absolute_grid_would_not_follow():
    inputs = study.build_inputs(CFG, MODIFIED)
    axes, point = inputs.axes, inputs.design_point
    assert axes.segment_lengths_m == tuple(
        800.0 / n for n in sorted(set(CFG["segment_counts"]), reverse=True)
    )
    assert follows_design(axes.segment_lengths_m, axes.frequencies_hz, MODIFIED)
    assert point == trade.SweepPoint(12.0, 200.0, 0.1, 8.0e9)
    assert point in study.grid(inputs)
    assert inputs.basis.stick_length_m == 800.0
    assert inputs.basis.allowed_error_m == pytest.approx(
        0.25 * CFG["speed_of_light_m_per_s"] / 8.0e9, rel=1e-12
    )
    # negative control: the absolute grid the study had before (a 1000 m stick at 15 GHz)
    old_lengths, old_frequencies = (
        [100.0, 125.0, 200.0, 250.0, 500.0, 1000.0],
        [7.5e9, 1.5e10, 3e10],
    )
    assert not follows_design(old_lengths, old_frequencies, MODIFIED)
    assert follows_design(old_lengths, old_frequencies, SHIPPED)


def test_the_design_s_own_values_join_the_axes():
    """A spin rate and a segment count off the configured lists are added, once."""
    design = modified_design(stick_m=900.0, segment_m=300.0, spin=7.0)  # 3 segments
    axes = study.build_inputs(CFG, design).axes
    assert 7.0 in axes.spin_rates_rev_per_hr and 3 in axes.segment_counts
    assert len(axes.spin_rates_rev_per_hr) == len(set(CFG["spin_rates_rev_per_hr"])) + 1
    assert len(axes.segment_counts) == len(set(CFG["segment_counts"])) + 1
    assert study.design_point(study.design_from_sections(design)) in study.grid(
        study.build_inputs(CFG, design)
    )


@pytest.mark.parametrize(
    "design",
    [SHIPPED, MODIFIED, modified_design(stick_m=900.0, segment_m=300.0, spin=7.0)],
    ids=["shipped", "modified", "off-list"],
)
def test_the_configuration_check_counts_the_grid_the_study_builds(design):
    axes = configcheck.trade_grid_axes(CFG, design)
    assert math.prod(axes.values()) == len(study.grid(study.build_inputs(CFG, design)))


# ------------------------------------------------------------------------- tables and macros
def test_the_tables_are_drawn_at_the_design_s_frequency(modified):
    point = modified.inputs.design_point
    # the mass table's design cell is the lighter feasible stick at the design's point,
    # recomputed here from the library
    here = trade.evaluate(modified.inputs.basis, point, modified.inputs.settings)
    best = trade.lightest(here)
    row = next(r for r in modified.mass_table if r["spin_rate_rev_per_hr"] == 12.0)
    assert row["design_spin_rate"]
    assert row["mass_kg_200"] == pytest.approx(best["mass_kg"], rel=1e-12)
    assert row["shape_200"] == best["shape"]
    assert set(modified.inputs.axes.segment_lengths_m) == {
        float(key.removeprefix("mass_kg_")) for key in row if key.startswith("mass_kg_")
    }
    marked = [r for r in modified.feasible if r["at_design"]]
    assert len(marked) == 1 and marked[0]["frequency_hz"] == 8.0e9
    assert modified.facts["design_row"]["frequency_hz"] == 8.0e9
    assert modified.facts["lightest"]["frequency_hz"] == 8.0e9


def test_the_conclusions_are_the_design_point_s_rows(shipped, modified):
    for results in (shipped, modified):
        point, design = results.inputs.design_point, results.inputs.design
        rows = {
            r["shape"]: r
            for r in trade.evaluate(results.inputs.basis, point, results.inputs.settings)
        }
        own = rows[design.stick.construction]
        assert results.facts["design_row"]["mass_kg"] == pytest.approx(own["mass_kg"], rel=1e-12)
        assert results.facts["design_row"]["feasible"] == own["feasible"]
        plane = [
            r
            for r in results.rows
            if r["frequency_hz"] == point.frequency_hz and r["imperfection"] == point.imperfection
        ]
        lightest = min((r for r in plane if r["feasible"]), key=lambda r: r["mass_kg"])
        assert results.facts["lightest"]["mass_kg"] == lightest["mass_kg"]


def test_the_macros_follow_the_design(shipped, modified, montecarlo):
    old = presentation.macros(shipped, CFG, montecarlo)
    new = presentation.macros(modified, CFG, montecarlo)
    assert (old["DesignFrequencyGHz"], old["StickLength"], old["DesignLength"]) == (15, 1000, 250)
    assert (new["DesignFrequencyGHz"], new["StickLength"], new["DesignLength"]) == (8, 800, 200)
    assert new["LightestMass"] == modified.facts["lightest"]["mass_kg"]
    assert new["DesignMass"] == modified.facts["design_row"]["mass_kg"]
    margin_met = modified.facts["design_row"]["margin"] >= CFG["required_margin_1"] * (
        1 - CFG["margin_tolerance_1"]
    )
    assert new["DesignMeetsMargin"] == int(margin_met)
    assert new["Points"] == len(study.grid(modified.inputs))
    # negative control: the shipped design's macros do not describe the modified one
    assert old["DesignFrequencyGHz"] != new["DesignFrequencyGHz"]
    assert old["LightestMass"] != new["LightestMass"]


def test_every_conditional_of_the_section_is_a_flag_macro(shipped, montecarlo):
    values = presentation.macros(shipped, CFG, montecarlo)
    conditionals = set(re.findall(r"\\newif\\ifTrade(\w+)", SECTION))
    assert conditionals, "the section chooses no sentence"
    for name in conditionals:
        assert values[name] in (0, 1), name
        assert rf"\ifnum\Trade{name}=1 \Trade{name}true" in SECTION
    quoted = set(re.findall(r"\\Trade([A-Z][A-Za-z]*)", SECTION))
    quoted = {q for q in quoted if not q.endswith("true")}
    assert quoted <= set(values), sorted(quoted - set(values))


def test_the_section_types_no_number_of_the_design():
    """A number with a unit typed in the prose would be false for another design."""
    prose = re.sub(r"\\(label|ref|input|includegraphics)(\[[^]]*\])?\{[^}]*\}", "", SECTION)
    typed = re.findall(r"\d[\d.]*\s*(?:~|\\,|\s)?(?:GHz|mm|kg|rev/hr|m\b)", prose)
    assert not typed, typed
    assert re.findall(r"\d[\d.]*~(?:GHz|m)\b", "at 15~GHz on a 1000~m stick")  # the check bites


# ------------------------------------------------------------------------- chunks
def test_written_chunks_merge_into_the_sweep(tmp_path):
    """Rows through the chunk files (6 significant digits) come back labelled with the grid's
    exact points; a missing chunk is refused."""
    inputs = study.build_inputs(CFG | {"sweep_chunks": 3}, MODIFIED)
    paths = []
    for index in range(3):
        path = tmp_path / f"sweep_{index}.json"
        write_json({"chunk": index, "rows": study.sweep_chunk(inputs, index)}, path)
        paths.append(path)
    rows = study.merge_chunks(inputs, [read_json(p) for p in paths])
    direct = study.sweep(inputs)
    assert [[r[k] for k in study.POINT_KEYS] for r in rows] == [
        [r[k] for k in study.POINT_KEYS] for r in direct
    ]
    assert [r["feasible"] for r in rows] == [r["feasible"] for r in direct]
    with pytest.raises(ValueError, match="do not cover"):
        study.merge_chunks(inputs, [read_json(p) for p in paths[:2]])


def test_the_rules_pass_the_design_sections_the_study_reads():
    from tests.snakemake_rules import rule_table

    table = rule_table()
    for name in ("trade_sweep_chunk", "trade"):
        assert table[name]["params"]["design"] == sorted(study.SECTION_TYPES), name
    # the study builds its inputs from exactly those sections
    study.build_inputs(CFG, {name: SHIPPED[name] for name in study.SECTION_TYPES})
