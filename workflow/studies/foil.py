"""Foil study (seed 003 ch. 3): deployment of folded foil surfaces.

Pure functions from the stage's inputs (:func:`build_inputs` of the config block, the recorded
tables of workflow/resources/foil/ and the published values) to a :class:`FoilResults`: the
derived experiment tables recomputed and scored (``studies.foil_derived``), the fold model and
the deployment law (``studies.foil_model``), and the findings on the rows that disagree with
the print (``studies.foil_findings``). No file I/O, no LaTeX, no plotting.
"""

from __future__ import annotations

from dataclasses import dataclass

from studies.foil_derived import (
    GravityScan,
    derived_tables,
    fill_from_ocr_alignments,
    gravity_scan,
)
from studies.foil_findings import Finding, findings
from studies.foil_inputs import FoilInputs, ScoredRows, build_inputs, status_of
from studies.foil_model import DeploymentLaw, FoldModel, deployment_law, fold_model

__all__ = ["FoilInputs", "FoilResults", "build_inputs", "run"]


@dataclass(frozen=True)
class FoilResults:
    """What the study found.

    ``rows``: the scored values by published id (``reproduced``, the ``note`` key and its
    ``note_facts``, the ``ledger`` entry that cites it and its ``prediction``); ``data``: the
    recomputed tables and curves (SI units, percentages where the source prints them);
    ``scan``: the interval of g (m/s^2) the printed load columns admit; ``model``: Section 2's
    model against the third test; ``law``: the fitted deployment laws; ``findings``: the ledger
    entries with the facts their words (paper/ledger/foil.yaml) are filled from.
    """

    inputs: FoilInputs
    rows: ScoredRows
    data: dict
    scan: GravityScan
    model: FoldModel
    law: DeploymentLaw
    findings: tuple[Finding, ...]

    def agrees(self, pid: str) -> bool:
        """Whether row ``pid`` agrees with the print (digits or stated tolerance)."""
        return status_of(self.rows, pid, self.inputs.tolerance)

    def row_counts(self) -> dict[str, int]:
        """Scored rows: all, agreeing, disagreeing with a ledger entry, disagreeing without."""
        agree = sum(self.agrees(pid) for pid in self.rows.rows)
        explained = sum(
            not self.agrees(pid) and row["ledger"] != "" for pid, row in self.rows.rows.items()
        )
        total = len(self.rows.rows)
        return {
            "rows": total,
            "agree": agree,
            "explained": explained,
            "open": total - agree - explained,
        }


def run(inputs: FoilInputs) -> FoilResults:
    """The derived tables, the OCR alignment search, the scan of g, the model, the law and the
    findings on the rows that disagree."""
    rows = ScoredRows(inputs.printed)
    data = derived_tables(inputs, rows)
    data["ocr_search"], data["ocr_search_all"] = fill_from_ocr_alignments(inputs, rows)
    scan = gravity_scan(inputs, data)
    model = fold_model(inputs.settings, data)
    law = deployment_law(inputs.settings, data)
    found = tuple(findings(inputs, rows, data, scan, model))
    return FoilResults(inputs, rows, data, scan, model, law, found)
