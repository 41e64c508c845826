"""Pointing stage adapter, the chapter (rule `pointing`): disturbing torques and pointing errors
of large Earth-oriented reflectors (seed 003, Chapter 1 without Appendix C).

The analysis is `studies.pointing`, the tables, figures, macros and scored rows are
`presentation.pointing`, the words are under `paper/`. Chapter 4 (the sources of control
moment), the attitude-stability appendices and Appendix F are rules of their own
(`pointing_control.py`, `pointing_stability.py`, `pointing_feedback.py`).
"""

import pandas as pd

from pipeline import figures, latex, ledger_text
from pipeline.io import write_csv, write_json
from pipeline.record import Recorder
from pipeline.scoring import read_published_rows
from presentation import pointing as presentation
from studies import pointing as study

# the fit's columns: the band's start (km), then its coefficients from z^4 down to z^0
FIT_COLUMNS = ["band_start_km", "z4_per_km4", "z3_per_km3", "z2_per_km2", "z1_per_km", "z0"]


def main(smk) -> None:
    out = smk.output
    rows = read_published_rows(smk.input.published)
    printed = {row["id"]: row["published"] for row in rows}
    atmosphere = pd.read_csv(smk.input.atmosphere)
    fit = pd.read_csv(smk.input.atmosphere_fit)
    results = study.run(
        study.build_inputs(
            smk.params.cfg,
            printed,
            smk.params.constants["speed_of_light_m_per_s"],
            atmosphere["altitude_km"].tolist(),
            atmosphere["density_kg_per_m3"].tolist(),
            [(row[0], row[1:]) for row in fit[FIT_COLUMNS].itertuples(index=False)],
        )
    )

    with figures.batch():  # the figures are written side by side at the end
        recorder = Recorder(rows)
        presentation.record(
            recorder,
            results,
            ledger_text.notes(smk.input.notes_text, results.facts),
            ledger_text.ledger_entries(smk.input.ledger_text, results.facts),
        )
        recorder.write(out.reproduced, out.ledger)
        tables = presentation.tables(results)
        for name, frame in presentation.frames(results).items():
            write_csv(frame, out[name])
            if name in tables:
                tables[name].write(frame, out[f"{name}_tex"])
        for name, draw in presentation.FIGURES.items():
            figures.save(draw(results), out[name])
        write_json(presentation.headline(results), out.headline)
        latex.write_macros(out.macros, "Pointing", presentation.macros(results))


main(snakemake)  # noqa: F821  (injected by Snakemake)
