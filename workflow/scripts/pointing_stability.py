"""Pointing stage adapter, attitude stability (rule `pointing_stability`): the rigid-body map of
Appendix D, the Mathieu instability of Sec. 5.1 and the anchor-cable dynamics of Appendix E.

The analysis is `studies.pointing_stability`, the tables, figures, macros and scored rows are
`presentation.pointing_stability`, the words are under `paper/`. Its reproduced values, ledger
entries and macros join the chapter's.
"""

from pipeline import figures, latex, ledger_text
from pipeline.io import write_csv, write_json
from pipeline.record import Recorder
from pipeline.scoring import read_published_rows
from presentation import pointing_stability as presentation
from studies import pointing_stability as study


def main(smk) -> None:
    out = smk.output
    rows = read_published_rows(smk.input.published)
    printed = {row["id"]: row["published"] for row in rows}
    results = study.run(study.build_inputs(smk.params.cfg, printed))

    with figures.batch():  # the figures are written side by side at the end
        recorder = Recorder(rows)
        presentation.record(
            recorder,
            results,
            ledger_text.notes(smk.input.notes_text, results.facts),
            ledger_text.ledger_entries(smk.input.ledger_text, results.facts),
        )
        recorder.write(out.reproduced, out.ledger)
        for name, frame in presentation.frames(results).items():
            write_csv(frame, out[name])
            presentation.TABLES[name].write(frame, out[f"{name}_tex"])
        for name, draw in presentation.FIGURES.items():
            figures.save(draw(results), out[name])
        write_json(presentation.headline(results), out.headline)
        latex.write_macros(out.macros, "Pointing", presentation.macros(results))


main(snakemake)  # noqa: F821  (injected by Snakemake)
