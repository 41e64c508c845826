"""Stage `phase`, surface-accuracy requirements (seed 003 ch. 2, sec. 6): the largest surface rms
error that keeps each gain-loss and side-lobe limit.

A rule of its own: the requirement limits are read by nothing else in the stage, so changing
one re-runs this study alone, not the whole chapter.
"""

import pandas as pd

from lss import phase_study as ps
from pipeline import latex
from pipeline.io import write_csv
from pipeline.phase_labels import case_text

sm = snakemake  # noqa: F821  (injected by Snakemake)
cfg = sm.params.cfg
out = sm.output

requirements = pd.DataFrame(ps.surface_requirements(cfg))
write_csv(requirements, out.requirements_csv)
requirement_columns = [c for c in requirements.columns if c != "case"]
requirement_view = requirements.copy()
for column in requirement_columns:
    requirement_view[column] = 1.0 / requirement_view[column]  # as lambda / n
latex.write_table(
    requirement_view,
    out.requirements_tex,
    columns=["case", *requirement_columns],
    headers={
        "case": "error type",
        **{f"loss_{d:g}_db": rf"{d:g}~dB loss" for d in cfg["requirement_gain_loss_db"]},
        "sidelobe": rf"side lobe $\le -{cfg['requirement_sidelobe_db']:g}$~dB",
    },
    formats={"case": case_text, **{c: "{:.1f}" for c in requirement_columns}},
    caption=r"Surface-accuracy requirement: the largest surface rms error, written as "
    r"$\lambda/n$ (the table gives $n$), that keeps the main-lobe loss or the first side-lobe "
    r"increment within the stated limit, by exact integration (random: Ruze's "
    r"$e^{-\overline{\delta^2}}$ and Eq.~67 with the error-area ratio of Section~6). A dash: the "
    r"limit is not reached below the largest phase error studied.",
    label="tab:phase-requirements",
)
by_case = requirements.set_index("case")
latex.write_macros(
    out.macros,
    "Phase",
    {
        "RequireSideLinear": 1.0 / by_case.loc["linear_uniform", "sidelobe"],
        "RequireSideSpherical": 1.0 / by_case.loc["spherical", "sidelobe"],
        "RequireSideRandom": 1.0 / by_case.loc["random", "sidelobe"],
        "RequireSideDb": float(cfg["requirement_sidelobe_db"]),
        "RequireLossMax": 1.0 / requirements[requirement_columns[0]].min(),
        "RequireLossMin": 1.0 / requirements[requirement_columns[0]].max(),
        "RequireLossDb": float(cfg["requirement_gain_loss_db"][0]),
    },
)
