"""Spin stage adapter: read the inputs, run the study, write what the presentation shows.

The analysis is `studies.spin` (Appendix B's inputs and searches, the first-principles
precession, the selection), the tables, figures, macros and scored rows are
`presentation.spin`, the words are under `paper/`.
"""

from pipeline import figures, latex, ledger_text, unit_factors
from pipeline.io import INTERFACE_DIGITS, write_csv, write_json
from pipeline.record import printed_values, recording
from pipeline.scoring import read_published_rows
from presentation import spin as presentation
from studies import spin as study


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    out = smk.output
    rows = read_published_rows(smk.input.published)
    # the source's printed values: Appendix B's columns are searched, the ledger quotes them
    printed = printed_values(rows)
    results = study.run(study.build_inputs(smk.params.cfg, smk.params.sizing, printed))

    with figures.batch():
        tables = presentation.tables(results)
        for name, frame in presentation.frames(results).items():
            write_csv(frame, getattr(out, presentation.CSV_OUTPUTS[name]))
            if name in tables:
                tables[name].write(frame, getattr(out, presentation.TABLE_OUTPUTS[name]))
        labels = presentation.figure_labels(results)
        for name, draw in presentation.FIGURES.items():
            figures.save(draw(results, labels), getattr(out, name))

        write_json(
            presentation.selection_interface(results), out.selection, digits=INTERFACE_DIGITS
        )
        facts = {**results.facts, "printed": printed}
        with recording(rows, out) as recorder:
            presentation.record(recorder, results, *ledger_text.stage_words(smk.input, facts))
        write_json(presentation.headline(results), out.headline)
        latex.write_macros(out.macros, "Spin", presentation.macros(results))


if __name__ == "__main__":
    main(snakemake)  # noqa: F821  (injected by Snakemake)
