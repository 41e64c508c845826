"""Phase stage adapter: read the inputs, run the study, write what the presentation shows.

The analysis is `studies.phase`, the tables, figures, macros and scored rows are
`presentation.phase`, the words are under `paper/`.
"""

from pipeline import figures, latex, ledger_text
from pipeline.io import write_csv, write_json
from pipeline.record import printed_values, recording
from pipeline.scoring import read_published_rows
from presentation import phase as presentation
from studies import phase as study


def main(smk) -> None:
    out = smk.output
    rows = read_published_rows(smk.input.published)
    # the source's printed values: quoted in the ledger, and the printed Table I widths are
    # what the search over its formulations is held against
    printed = printed_values(rows)
    results = study.run(study.build_inputs(smk.params.cfg, printed))

    with figures.batch():
        frames = presentation.frames(results)
        for name in presentation.CSV_FRAMES:
            write_csv(frames[name], out[f"{name}_csv"])
        for name, table in presentation.TABLES.items():
            table.write(frames[name], out[f"{name}_tex"])
        write_json(results.array_checks, out.array_checks)
        write_json(results.equation_checks, out.equation_checks)
        for name, draw in presentation.FIGURES.items():
            figures.save(draw(results), out[name])

        facts = {**results.facts, "printed": printed}
        with recording(rows, out) as recorder:
            presentation.record(recorder, results, *ledger_text.stage_words(smk.input, facts))
        macros = {**presentation.macros(results), **presentation.printed_macros(printed)}
        latex.write_macros(out.macros, "Phase", macros)
        write_json(presentation.headline(results), out.headline)


main(snakemake)  # noqa: F821  (injected by Snakemake)
