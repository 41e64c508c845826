"""The recorder of a stage's reproduced values and ledger entries.

Every stage hands its scored values and its findings to one :class:`Recorder`, which holds
the stage contract (CONTRIBUTING.md, "Published values, scorecard, ledger") as it goes:

- a value is recorded only for an id of the stage's published rows, and once;
- a ledger entry is recorded once per id, with exactly the fields of
  :data:`pipeline.scoring.LEDGER_KEYS`;
- a value that names a ledger entry needs that entry by the time the files are written, and
  states what the entry's explanation predicts of it (``prediction``, checked by the scorecard:
  :func:`pipeline.scoring.check_prediction`); a prediction without a ledger entry is refused.

A published id with no value is not an error here: a stage whose sub-studies have rules of
their own records its ids in several parts, and the scorecard reports an id no part computed
as a mismatch ("not computed").
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterable, Iterator, Mapping

from pipeline.scoring import (
    LEDGER_KEYS,
    parse_prediction,
    read_published_rows,
    write_ledger,
    write_reproduced,
)

FINDING_FIELDS = tuple(key for key in LEDGER_KEYS if key != "id")


class RecordError(ValueError):
    """A value or ledger entry that breaks the stage contract; the message names the id."""


class Recorder:
    """Reproduced values and ledger entries of one stage (or one part of a stage)."""

    def __init__(self, published_rows: Iterable[Mapping], elsewhere: Iterable[str] = ()):
        """``elsewhere``: ledger ids that another part of the stage records, which a value of
        this part may name (the scorecard joins the parts' ledgers)."""
        self._published = frozenset(str(row["id"]) for row in published_rows)
        self._elsewhere = frozenset(elsewhere)
        self._values: dict[str, dict] = {}
        self._findings: dict[str, dict] = {}

    @classmethod
    def from_published(cls, path: str | os.PathLike) -> Recorder:
        """A recorder for the ids of a published-values file."""
        return cls(read_published_rows(path))

    def value(
        self, id: str, reproduced, note: str = "", ledger: str = "", prediction: str = ""
    ) -> None:
        """Record the value reproduced for published row ``id``; ``prediction`` (a spec of
        :func:`pipeline.scoring.parse_prediction`) is what ``ledger``'s explanation predicts."""
        if id not in self._published:
            raise RecordError(f"reproduced id {id!r} is not a published id of this stage")
        if id in self._values:
            raise RecordError(f"reproduced id {id!r} recorded twice")
        if prediction and not ledger:
            raise RecordError(f"reproduced id {id!r}: a prediction without a ledger entry")
        if prediction:
            parse_prediction(prediction)
        self._values[id] = {
            "id": id,
            "reproduced": reproduced,
            "ledger": ledger,
            "prediction": prediction,
            "note": note,
        }

    def finding(self, id: str, **fields: str) -> None:
        """Record ledger entry ``id`` with the fields of :data:`FINDING_FIELDS`."""
        if id in self._findings:
            raise RecordError(f"ledger id {id!r} recorded twice")
        given = set(fields)
        if given != set(FINDING_FIELDS):
            raise RecordError(
                f"ledger entry {id!r}: fields {sorted(given)} are not {sorted(FINDING_FIELDS)}"
            )
        self._findings[id] = {"id": id, **fields}

    def scored_rows(
        self,
        rows: Iterable[Mapping],
        notes: Mapping[str, str],
        prediction_spec=None,
    ) -> None:
        """Record a study's scored rows (dicts with ``id``, ``reproduced``, ``ledger`` and
        ``prediction``), each with its note (none if ``notes`` has no entry for it); a
        prediction the study states as data is turned into the scorer's spec by
        ``prediction_spec``."""
        for row in rows:
            prediction = row["prediction"]
            self.value(
                row["id"],
                row["reproduced"],
                note=notes.get(row["id"], ""),
                ledger=row["ledger"],
                prediction=prediction if prediction_spec is None else prediction_spec(prediction),
            )

    def findings(
        self, entries: Mapping[str, Mapping[str, str]], ids: Iterable[str] | None = None
    ) -> None:
        """Record the ledger ``entries`` (ledger id -> fields), those of ``ids`` in that order,
        or all of them."""
        for ledger_id in entries if ids is None else ids:
            self.finding(ledger_id, **entries[ledger_id])

    def write(self, reproduced_path: str | os.PathLike, ledger_path: str | os.PathLike) -> None:
        """Write ``reproduced.csv`` and ``ledger.json`` once every named ledger entry exists."""
        dangling = sorted(
            (row["id"], row["ledger"])
            for row in self._values.values()
            if row["ledger"]
            and row["ledger"] not in self._findings
            and row["ledger"] not in self._elsewhere
        )
        if dangling:
            raise RecordError(f"rows name ledger entries that were not recorded: {dangling}")
        write_reproduced(self._values.values(), reproduced_path)
        write_ledger(self._findings.values(), ledger_path)

    def write_findings(self, ledger_path: str | os.PathLike) -> None:
        """Write ``ledger.json`` of a part that scores no published value."""
        if self._values:
            raise RecordError("a part with reproduced values writes them with write()")
        write_ledger(self._findings.values(), ledger_path)


def printed_values(published_rows: Iterable[Mapping]) -> dict[str, str]:
    """Published id -> the value as the source prints it (the ledger's and notes' ``printed``)."""
    return {row["id"]: row["published"] for row in published_rows}


@contextlib.contextmanager
def recording(published_rows: Iterable[Mapping], outputs) -> Iterator[Recorder]:
    """A :class:`Recorder` of a stage's published rows for the block, whose values and ledger
    entries are written to ``outputs.reproduced`` and ``outputs.ledger`` when the block ends;
    a block that raises writes neither."""
    recorder = Recorder(published_rows)
    yield recorder
    recorder.write(outputs.reproduced, outputs.ledger)
