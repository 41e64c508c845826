"""Booms stage adapter: read the inputs, run the study, write what the presentation shows.

The analysis is `studies.booms`, the tables, figures, macros and scored rows are
`presentation.booms`, the words are under `paper/`.
"""

from pipeline import figures, latex, ledger_text, parallel, unit_factors
from pipeline.io import write_csv, write_json
from pipeline.record import printed_values, recording
from pipeline.scoring import read_published_rows
from presentation import booms as presentation
from studies import booms as study


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    out = smk.output
    rows = read_published_rows(smk.input.published)
    # the source's printed values: quoted in the ledger; case a's round figure is searched for
    printed = printed_values(rows)
    inputs = study.build_inputs(smk.params.cfg, printed["booms_a_tip"])
    # the solves are independent of one another: side by side where CPUs are free
    results = study.run(inputs, runner=parallel.run_side_by_side)

    with figures.batch():  # the figures are written side by side at the end
        frames = presentation.frames(results)
        for name, output in presentation.CSV_FILES.items():
            write_csv(frames[name], out[output])
        for output, (name, table) in presentation.TABLES.items():
            table.write(frames[name], out[output])
        for name, draw in presentation.FIGURES.items():
            figures.save(draw(results), out[name])

        facts = {**results.facts, "printed": printed}
        with recording(rows, out) as recorder:
            presentation.record(recorder, results, *ledger_text.stage_words(smk.input, facts))
        write_json(presentation.headline(results), out.headline)
        latex.write_macros(
            out.macros, "Booms", presentation.macros(results), presentation.switches(results)
        )


main(snakemake)  # noqa: F821  (injected by Snakemake)
