"""Stage `trade`, Monte Carlo gather: the phase-error realisations of every chunk pooled at each
rms phase against Eq. (65), as a table, a figure and the summary the trade's macros quote.

The analysis is `studies.trade_phase`; the table and figure are `presentation.trade`; the words
are `paper/sections/trade.tex`.
"""

from pipeline import figures
from pipeline.io import INTERFACE_DIGITS, read_json, write_csv, write_json
from presentation import trade as presentation
from studies import trade_phase


def main(smk) -> None:
    cfg, out = smk.params.cfg, smk.output
    rows = trade_phase.montecarlo_summary(cfg, [read_json(path) for path in smk.input.montecarlo])
    montecarlo = presentation.montecarlo_frame(rows)
    with figures.batch():
        write_csv(montecarlo, out.montecarlo)
        presentation.MONTECARLO_TABLE.write(montecarlo, out.montecarlo_tex)
        figures.save(presentation.plot_montecarlo(montecarlo, cfg), out.fig_montecarlo)
        write_json(rows, out.summary, digits=INTERFACE_DIGITS)


main(snakemake)  # noqa: F821  (injected by Snakemake)
