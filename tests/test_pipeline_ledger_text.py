"""Ledger and note wording as templates under paper/ (pipeline.ledger_text)."""

import pytest

from pipeline.configcheck import ConfigError
from pipeline.ledger_text import TemplateError, ledger_entries, notes, render

FIELDS = """\
led-x:
  topic: Rounded speed
  source_says: U = {{ printed["u"] }} km/s.
  finding: >-
    The source rounds U to {{ digits }} digits; the exact K is
    {{ "lower" if lower else "higher" }}.
  evidence: K = {{ "%.4e"|format(k) }} ({{ "%+.2f"|format(excess) }} %).
"""


def test_templates_are_filled_from_the_facts(tmp_path):
    path = tmp_path / "ledger.yaml"
    path.write_text(FIELDS)
    facts = {"printed": {"u": "21.7"}, "digits": 3, "lower": True, "k": 5.97e-19, "excess": -0.04}
    entry = ledger_entries(path, facts)["led-x"]
    assert entry == {
        "topic": "Rounded speed",
        "source_says": "U = 21.7 km/s.",
        "finding": "The source rounds U to 3 digits; the exact K is lower.",
        "evidence": "K = 5.9700e-19 (-0.04 %).",
    }


def test_a_missing_fact_is_an_error(tmp_path):
    path = tmp_path / "ledger.yaml"
    path.write_text(FIELDS)
    with pytest.raises(TemplateError, match=r"led-x\.finding"):
        ledger_entries(path, {"printed": {"u": "21.7"}, "k": 1.0, "excess": 0.0, "lower": 1})
    with pytest.raises(TemplateError, match="undefined"):
        render("{{ missing }}", {})


def test_an_entry_needs_exactly_the_ledger_fields(tmp_path):
    path = tmp_path / "ledger.yaml"
    path.write_text("led-x:\n  topic: t\n  source_says: s\n  finding: f\n")
    with pytest.raises(TemplateError, match="exactly"):
        ledger_entries(path, {})


def test_the_file_is_read_by_the_configuration_loader(tmp_path):
    path = tmp_path / "notes.yaml"
    path.write_text("a-one: first\na-one: again\n")
    with pytest.raises(ConfigError, match="duplicate key"):
        notes(path, {})
    path.write_text("a-one: !!python/name:os.system x\n")
    with pytest.raises(ConfigError, match="tag"):
        notes(path, {})
    path.write_text('a-one: in {{ "%g"|format(years) }} years\n')
    assert notes(path, {"years": 10.0}) == {"a-one": "in 10 years"}


def test_stage_words_are_the_rule_inputs_notes_and_ledger(tmp_path):
    from types import SimpleNamespace

    from pipeline.ledger_text import stage_words

    inputs = SimpleNamespace(
        ledger_text=tmp_path / "ledger.yaml", notes_text=tmp_path / "notes.yaml"
    )
    inputs.ledger_text.write_text(FIELDS)
    inputs.notes_text.write_text("a-one: \"U as printed, {{ printed['u'] }} km/s\"\n")
    facts = {"printed": {"u": "21.7"}, "digits": 3, "lower": False, "k": 1.0, "excess": 0.0}
    notes_of, entries = stage_words(inputs, facts)
    assert notes_of == {"a-one": "U as printed, 21.7 km/s"}
    assert entries["led-x"]["finding"].endswith("the exact K is higher.")
    templates, _ = stage_words(inputs, facts, rendered_notes=False)
    assert templates == {"a-one": "U as printed, {{ printed['u'] }} km/s"}
