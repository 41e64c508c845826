"""Stage `trade`, gather: merge the sweep chunks into the design-space tables and figures, and
with the pooled Monte Carlo summary into the macros and headline.

The analysis is `studies.trade` (the grid around the design, the tables, the conclusions) and
`studies.trade_phase` (the phase-error Monte Carlo and tolerances); the tables, figures and
macros are `presentation.trade`; the words are `paper/sections/trade.tex`. The study publishes
no source values, so the reproduced table and the ledger are empty.
"""

from pipeline import figures, latex, unit_factors
from pipeline.io import read_json, write_csv, write_json
from pipeline.scoring import write_ledger, write_reproduced
from presentation import trade as presentation
from studies import trade as study
from studies import trade_phase


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    cfg, out = smk.params.cfg | smk.params.constants, smk.output
    inputs = study.build_inputs(cfg, smk.params.design)
    rows = study.merge_chunks(inputs, [read_json(path) for path in smk.input.chunks])
    results = study.run(inputs, rows)
    # pooled by the Monte Carlo gather (rule trade_montecarlo), which a design change leaves be
    montecarlo = presentation.montecarlo_frame(read_json(smk.input.montecarlo))
    tolerance = presentation.tolerance_frame(
        trade_phase.phase_tolerance(
            cfg, inputs.axes.frequencies_hz, inputs.design_point.frequency_hz
        )
    )

    with figures.batch():
        write_csv(presentation.sweep_frame(results), out.sweep)
        write_csv(presentation.mass_table_frame(results), out.mass_table)
        presentation.write_mass_table(results, out.mass_table_tex)
        write_csv(presentation.feasible_frame(results), out.feasible)
        presentation.write_feasible_table(results, out.feasible_tex)
        write_csv(tolerance, out.tolerance)
        presentation.write_tolerance_table(tolerance, out.tolerance_tex)
        figures.save(
            presentation.plot_mass(results, cfg["minimum_spin_rate_rev_per_hr"]), out.fig_mass
        )
        figures.save(presentation.plot_region(results), out.fig_region)
        write_json(presentation.headline(results, cfg, montecarlo), out.headline)
        write_reproduced([], out.reproduced)
        write_ledger([], out.ledger)
        latex.write_macros(out.macros, "Trade", presentation.macros(results, cfg, montecarlo))


main(snakemake)  # noqa: F821  (injected by Snakemake)
