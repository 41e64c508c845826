"""The words of a stage's ledger entries and scored-row notes, kept under ``paper/``.

A template file maps an id to its text, as Jinja2 templates filled from the facts a stage's
study computed (numbers formatted in the template, e.g. ``{{ "%.4e"|format(k) }}``). A ledger
file (``paper/ledger/<stage>.yaml``) maps each ledger id to its fields
(:data:`pipeline.record.FINDING_FIELDS`); a notes file (``paper/notes/<stage>.yaml``) maps a
published id to the note of its scored row. The files are read by the project's one
configuration loader (tags, templating keys, duplicate keys refused) and rendered with
``StrictUndefined``: a fact a template names and the stage did not compute is an error.
"""

from __future__ import annotations

import os
from collections.abc import Mapping

import jinja2

from pipeline.configcheck import read_config_file
from pipeline.record import FINDING_FIELDS

_ENVIRONMENT = jinja2.Environment(undefined=jinja2.StrictUndefined, autoescape=False)


class TemplateError(ValueError):
    """A template file of the wrong shape, or a template its facts cannot fill."""


def read_templates(path: str | os.PathLike) -> dict:
    """The id -> template(s) mapping of a template file."""
    return read_config_file(path)[0]


def render(template: str, facts: Mapping, where: str = "template") -> str:
    """``template`` filled from ``facts``; a name the facts lack is a :class:`TemplateError`."""
    try:
        return _ENVIRONMENT.from_string(template).render(facts)
    except jinja2.TemplateError as exc:
        raise TemplateError(f"{where}: {exc}") from exc


def ledger_entries(path: str | os.PathLike, facts: Mapping) -> dict[str, dict[str, str]]:
    """Ledger id -> its fields, rendered from the ledger file at ``path``."""
    entries = {}
    for key, fields in read_templates(path).items():
        if not isinstance(fields, dict) or set(fields) != set(FINDING_FIELDS):
            raise TemplateError(f"{path}: entry {key!r} must have exactly {list(FINDING_FIELDS)}")
        entries[key] = {
            name: render(str(fields[name]), facts, f"{path}: {key}.{name}")
            for name in FINDING_FIELDS
        }
    return entries


def notes(path: str | os.PathLike, facts: Mapping) -> dict[str, str]:
    """Published id -> the note of its scored row, rendered from the notes file at ``path``."""
    return {
        key: render(str(text), facts, f"{path}: {key}")
        for key, text in read_templates(path).items()
    }


def stage_words(
    inputs, facts: Mapping, *, rendered_notes: bool = True
) -> tuple[dict, dict[str, dict[str, str]]]:
    """(notes, ledger entries) of a stage from its rule's ``notes_text`` and ``ledger_text``
    inputs, filled from ``facts``; with ``rendered_notes=False`` the notes stay templates, for a
    presentation that fills one per row from the row's own values."""
    notes_of = (
        notes(inputs.notes_text, facts) if rendered_notes else read_templates(inputs.notes_text)
    )
    return notes_of, ledger_entries(inputs.ledger_text, facts)
