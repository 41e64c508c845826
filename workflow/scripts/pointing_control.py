"""Pointing stage adapter, Chapter 4 (rule `pointing_control`): the sources of control moment.

The analysis is `studies.pointing_control`, the macros and scored rows are
`presentation.pointing_control`, the words are under `paper/`. Its reproduced values, ledger
entries and macros join the chapter's.
"""

from pipeline import latex, ledger_text
from pipeline.record import Recorder
from pipeline.scoring import read_published_rows
from presentation import pointing_control as presentation
from studies import pointing_control as study


def main(smk) -> None:
    out = smk.output
    rows = read_published_rows(smk.input.published)
    printed = {row["id"]: row["published"] for row in rows}
    results = study.run(study.build_inputs(smk.params.cfg, printed))
    recorder = Recorder(rows, elsewhere=presentation.LEDGER_ELSEWHERE)
    presentation.record(
        recorder,
        results,
        ledger_text.notes(smk.input.notes_text, results.facts),
        ledger_text.ledger_entries(smk.input.ledger_text, results.facts),
    )
    recorder.write(out.reproduced, out.ledger)
    latex.write_macros(out.macros, "Pointing", presentation.macros(results))


main(snakemake)  # noqa: F821  (injected by Snakemake)
