"""Phase stage, surface-accuracy requirements (seed 003 ch. 2, sec. 6): the largest surface rms
error that keeps each gain-loss and side-lobe limit.

A rule of its own: the requirement limits are read by nothing else in the stage, so changing
one re-runs this study alone, not the whole chapter. The table's caption is the section's.
"""

import pandas as pd

from pipeline import latex
from pipeline.io import write_csv
from presentation import phase as presentation
from studies import phase as study


def main(smk) -> None:
    out = smk.output
    block = smk.params.cfg
    limits = study.limits_from_block(block)
    frame = pd.DataFrame(study.requirements(study.settings_from_block(block), limits))
    write_csv(frame, out.requirements_csv)
    table = presentation.requirements_table(limits, presentation.requirement_columns(frame))
    table.write(presentation.requirements_view(frame), out.requirements_tex)
    latex.write_macros(out.macros, "Phase", presentation.requirements_macros(frame, limits))


main(snakemake)  # noqa: F821  (injected by Snakemake)
