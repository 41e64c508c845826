"""Sizing stage adapter: read the inputs, run the study, write what the presentation shows.

The analysis is `studies.sizing` (with the searches of `studies.sizing_variants`), the tables,
figures, macros and scored rows are `presentation.sizing`, the words are under `paper/`.
"""

from pipeline import figures, latex, ledger_text, unit_factors
from pipeline.io import INTERFACE_DIGITS, read_json, write_csv, write_json
from pipeline.record import printed_values, recording
from pipeline.scoring import read_published_rows
from presentation import sizing as presentation
from studies import sizing as study


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    out = smk.output
    rows = read_published_rows(smk.input.published)
    printed = printed_values(rows)
    inputs = study.build_inputs(smk.params.cfg, read_json(smk.input.selection), printed)
    results = study.run(inputs)

    with figures.batch():  # the figures are written side by side at the end
        with recording(rows, out) as recorder:
            presentation.record(
                recorder, results, *ledger_text.stage_words(smk.input, results.facts)
            )
        write_json(results.stick_design, out.stick_design, digits=INTERFACE_DIGITS)
        frames = presentation.frames(results)
        for name, frame in frames.items():
            write_csv(frame, getattr(out, name))
        presentation.write_tables(results, frames, out)
        for name, draw in presentation.FIGURES.items():
            figures.save(draw(results), getattr(out, name))
        write_json(presentation.headline(results), out.headline)
        latex.write_macros(out.macros, "Sizing", presentation.macros(results))


if __name__ == "__main__":
    main(snakemake)  # noqa: F821  (injected by Snakemake)
