"""Meteoroid stage adapter: read the inputs, run the study, write what the presentation shows.

The analysis is `studies.meteoroids`, the tables, figures, macros and scored rows are
`presentation.meteoroids`, the words are under `paper/`.
"""

from pipeline import figures, latex, ledger_text, unit_factors
from pipeline.io import read_json, write_frames, write_json
from pipeline.record import printed_values, recording
from pipeline.scoring import read_published_rows
from presentation import meteoroids as presentation
from studies import meteoroids as study


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    out = smk.output
    rows = read_published_rows(smk.input.published)
    # the source's printed values: quoted in the ledger, and its printed rate law is data
    printed = printed_values(rows)
    inputs = study.build_inputs(
        smk.params.cfg,
        read_json(smk.input.members)["members"],
        float(printed["ch4-rate-per-second"]),
        float(printed["ch4-rate-exponent"]),
    )
    results = study.run(inputs)

    with figures.batch():
        write_frames(presentation.frames(results), presentation.TABLES, out)
        for name, draw in presentation.FIGURES.items():
            figures.save(draw(results), out[name])

        facts = {**results.facts, "printed": printed}
        with recording(rows, out) as recorder:
            presentation.record(recorder, results, *ledger_text.stage_words(smk.input, facts))
        write_json(presentation.headline(results), out.headline)
        macros = {**presentation.macros(results), **presentation.input_macros(inputs)}
        latex.write_macros(out.macros, "Met", macros)


main(snakemake)  # noqa: F821  (injected by Snakemake)
