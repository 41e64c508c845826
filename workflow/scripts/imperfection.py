"""Imperfection stage adapter (seed 000 App. A): read the inputs, run the study, write what the
presentation shows.

The analysis is `studies.imperfection` (with the printed forms' symbolic checks in
`studies.imperfection_printed`), the tables, figures, macros, interface and scored rows are
`presentation.imperfection`, the words are under `paper/`.
"""

from pipeline import figures, latex, ledger_text
from pipeline.io import write_csv, write_json
from pipeline.record import printed_values, recording
from pipeline.scoring import read_published_rows
from presentation import imperfection as presentation
from studies import imperfection as study

# the table files of the frames the section prints (the others are CSV only)
TABLE_OUTPUTS = {
    "alpha_sweep": ("alpha_sweep", None),
    "step_table": ("step_table_csv", "step_table_tex"),
    "sine_table": ("sine_table_csv", "sine_table_tex"),
    "delta_sweep": ("delta_sweep", None),
    "distribution": ("distribution_csv", "distribution_tex"),
}


def main(smk) -> None:
    out = smk.output
    rows = read_published_rows(smk.input.published)
    # the source's printed values: quoted in the ledger (never used to compute)
    printed = printed_values(rows)
    results = study.run(study.build_inputs(smk.params.cfg))

    # the figures are written side by side at the end
    with figures.batch():
        for name, frame in presentation.frames(results).items():
            csv_name, tex_name = TABLE_OUTPUTS[name]
            write_csv(frame, out[csv_name])
            if tex_name:
                presentation.TABLES[name].write(frame, out[tex_name])
        for name, draw in presentation.figure_drawers(results).items():
            figures.save(draw(results), out[name])

        facts = presentation.facts(results, printed)
        with recording(rows, out) as recorder:
            presentation.record(
                recorder, results, printed, *ledger_text.stage_words(smk.input, facts)
            )
        write_json(presentation.coefficients(results), out.coefficients)
        write_json(presentation.headline(results), out.headline)
        latex.write_macros(
            out.macros,
            "Imperfection",
            {**presentation.macros(results), **presentation.printed_macros(printed)},
            presentation.switches(results),
        )


main(snakemake)  # noqa: F821  (injected by Snakemake)
