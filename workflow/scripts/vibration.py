"""Vibration stage adapter: read the inputs, run the study, write what the presentation shows.

The analysis is `studies.vibration` (with `studies.vibration_members`, `studies.vibration_models`
and `studies.vibration_design`), the tables, figures, macros and scored rows are
`presentation.vibration`, the words are under `paper/`.
"""

from pipeline import figures, latex, ledger_text, parallel, unit_factors
from pipeline.io import read_json, write_frames, write_json
from pipeline.record import recording
from pipeline.scoring import read_published_rows
from presentation import vibration as presentation
from studies import vibration as study


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    out = smk.output
    rows = read_published_rows(smk.input.published)
    inputs = study.build_inputs(
        smk.params.cfg,
        read_json(smk.input.members),
        read_json(smk.input.stick),
        rows,
        study.printed_chapter4(
            read_published_rows(smk.input.published_members),
            read_published_rows(smk.input.published_sizing),
            smk.params.wall_m,
            smk.params.joint_mass_fraction,
        ),
    )
    # the convergence models are independent: solved side by side where CPUs are free
    results = study.run(inputs, parallel.run_side_by_side)

    with figures.batch():  # the figures are written side by side at the end
        write_frames(presentation.frames(results), presentation.TABLES, out)
        for name, draw in presentation.FIGURES.items():
            figures.save(draw(results), out[name])

        facts = {**study.facts(results), "printed": inputs.printed}
        with recording(rows, out) as recorder:
            presentation.record(
                recorder,
                results,
                facts,
                *ledger_text.stage_words(smk.input, facts, rendered_notes=False),
            )
        write_json(presentation.headline(results), out.headline)
        latex.write_macros(out.macros, "Vibration", presentation.macros(results, facts))


main(snakemake)  # noqa: F821  (injected by Snakemake)
