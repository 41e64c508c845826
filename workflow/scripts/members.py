"""Members stage adapter: read the inputs, run the study, write what the presentation shows.

The analysis is `studies.members` (the truss columns, cords and mass budget at the loads in
force, every load set costed) and `studies.members_thesis` (the thesis's printed designs checked
against its own inputs and procedure); the tables, figures, macros and scored rows are
`presentation.members`; the words are under `paper/`.
"""

from pipeline import figures, latex, ledger_text
from pipeline.io import INTERFACE_DIGITS, read_json, write_csv, write_json
from pipeline.record import Recorder
from pipeline.scoring import read_published_rows
from presentation import members as presentation
from studies import members as study


def main(smk) -> None:
    out = smk.output
    rows = read_published_rows(smk.input.published)
    # the thesis's printed values: its designs are checked, the ledger quotes them
    printed = {row["id"]: row["published"] for row in rows}
    # the printed sec. 4.3.2 compressions that sec. 4.4 multiplies by its load factor
    printed_loads = {
        row["id"]: row["published"] for row in read_published_rows(smk.input.published_loads)
    }
    inputs = study.build_inputs(
        smk.params.cfg,
        read_json(smk.input.stick),
        read_json(smk.input.loads),
        printed,
        printed_loads,
    )
    results = study.run(inputs)

    with figures.batch():
        frames = presentation.frames(results)
        for name, frame in frames.items():
            write_csv(frame, out[f"{name}_csv"])
        for name, frame in presentation.table_frames(results, frames).items():
            presentation.TABLES[name].write(frame, out[f"{name}_tex"])
        for name, draw in presentation.FIGURES.items():
            figures.save(draw(results), out[name])

        facts = {**results.facts, "printed": printed}
        recorder = Recorder(rows)
        presentation.record(
            recorder,
            results,
            ledger_text.notes(smk.input.notes_text, facts),
            ledger_text.ledger_entries(smk.input.ledger_text, facts),
        )
        recorder.write(out.reproduced, out.ledger)
        write_json(results.members_interface, out.members, digits=INTERFACE_DIGITS)
        write_json(presentation.headline(results), out.headline)
        text = ledger_text.notes(
            smk.input.macros_text, {**facts, **presentation.text_facts(results)}
        )
        latex.write_macros(out.macros, "Members", presentation.macros(results, text))


if __name__ == "__main__":
    main(snakemake)  # noqa: F821  (injected by Snakemake)
