"""Pointing stage adapter, Appendix F (rule `pointing_feedback`): read the `feedback_*` keys,
run the feedback study, write its table, its caption's macros and its two ledger entries.

The analysis is `studies.pointing_feedback`, the table, macros and entries are
`presentation.pointing_feedback`, the words are under `paper/`.
"""

from pipeline import latex, ledger_text
from pipeline.io import write_csv
from pipeline.record import Recorder
from presentation import pointing_feedback as presentation
from studies import pointing_feedback as study


def main(smk) -> None:
    out = smk.output
    results = study.run(study.build_inputs(smk.params.cfg))
    frame = presentation.frame(results)
    write_csv(frame, out.feedback)
    presentation.TABLE.write(frame, out.feedback_tex)
    latex.write_macros(out.macros, "Pointing", presentation.macros(results))
    recorder = Recorder([])
    presentation.record(recorder, ledger_text.ledger_entries(smk.input.ledger_text, results.facts))
    recorder.write_findings(out.ledger)


main(snakemake)  # noqa: F821  (injected by Snakemake)
