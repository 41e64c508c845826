"""Loads stage adapter: read the inputs, run the study, write what the presentation shows.

The analysis is `studies.loads` (with `studies.loads_readings` and `studies.loads_findings`),
the tables, figures, macros and scored rows are `presentation.loads`, the words are under
`paper/`.
"""

import pandas as pd

from pipeline import figures, latex, ledger_text, unit_factors
from pipeline.io import INTERFACE_DIGITS, read_json, write_csv, write_json
from pipeline.record import printed_values, recording
from pipeline.scoring import read_published_rows
from presentation import loads as presentation
from studies import loads as study


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    out = smk.output
    rows = read_published_rows(smk.input.published)
    c11_printed = pd.read_csv(smk.input.c11_printed, dtype=str, keep_default_na=False)
    inputs = study.build_inputs(
        smk.params.cfg,
        read_json(smk.input.stick_design),
        read_json(smk.input.spin),
        rows,
        c11_printed.to_dict("records"),
    )
    results = study.run(inputs)

    with figures.batch():
        frames = presentation.frames(results)
        for name, frame in frames.items():
            write_csv(frame, getattr(out, name))
        write_json(results.design, out.design, digits=INTERFACE_DIGITS)
        members = presentation.member_labels(results, frames["members"])
        presentation.TABLES["members"].write(members, out.members_tex)
        presentation.TABLES["summary"].write(frames["summary"], out.summary_tex)
        for name, draw in presentation.FIGURES.items():
            figures.save(draw(results), getattr(out, name))

        printed = printed_values(rows)
        facts = presentation.ledger_facts(results, printed)
        with recording(rows, out) as recorder:
            presentation.record(
                recorder,
                results,
                *ledger_text.stage_words(smk.input, facts, rendered_notes=False),
                facts,
            )
        latex.write_macros(out.macros, "Loads", presentation.macros(results))
        write_json(presentation.headline(results), out.headline)


if __name__ == "__main__":
    main(snakemake)  # noqa: F821  (injected by Snakemake)
