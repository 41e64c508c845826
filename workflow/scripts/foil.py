"""Foil stage (seed 003 ch. 3): derived experiment tables, Section 2 fold model, deployment law."""

import pandas as pd

from pipeline import figures, ledger_text, unit_factors
from pipeline.io import write_csv, write_json
from pipeline.latex import write_macros
from pipeline.record import Recorder
from pipeline.scoring import read_published_rows
from presentation import foil as presentation
from studies import foil as study
from studies.foil_inputs import TABLE_NAMES


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    out = smk.output
    published = read_published_rows(smk.input.published)
    tables = {
        name: pd.read_csv(smk.input[name], dtype=str, keep_default_na=False) for name in TABLE_NAMES
    }
    inputs = study.build_inputs(smk.params.cfg, tables, published)
    results = study.run(inputs)
    with figures.batch():  # the figures are written side by side at the end
        recorder = Recorder(published)
        presentation.record(
            recorder,
            results,
            ledger_text.read_templates(smk.input.notes_text),
            ledger_text.read_templates(smk.input.ledger_text),
        )
        recorder.write(out.reproduced, out.ledger)
        written = presentation.frames(results)
        paths = {"derived": out.derived, "summary": out.summary_csv, "fit": out.fit_csv}
        paths["model"] = out.model_csv
        for name, frame in written.items():
            write_csv(frame, paths[name])
        tex = {"summary": out.summary_tex, "fit": out.fit_tex, "model": out.model_tex}
        for name, frame in presentation.tables(results, written).items():
            presentation.TABLES[name].write(frame, tex[name])
        write_macros(out.macros, "Foil", presentation.macros(results))
        write_json(presentation.headline(results), out.headline)
        for name, draw in presentation.FIGURES.items():
            figures.save(draw(results), out[name])


main(snakemake)  # noqa: F821  (injected by Snakemake)
