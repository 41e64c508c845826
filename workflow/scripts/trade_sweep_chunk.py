"""Stage `trade`, one sweep chunk: size every point of chunk {chunk} of the grid around the
design.

Thin adapter: the grid and settings from the `trade` block and the design's sections,
`studies.trade.sweep_chunk` on this job's slice, one JSON list of rows (two per point: tube and
truss). JSON, not CSV: the job then never imports pandas (0.4 CPU-s, most of a small chunk's
cost).
"""

from pipeline import unit_factors
from pipeline.io import write_json
from studies import trade as study


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    index = int(smk.wildcards.chunk)
    inputs = study.build_inputs(smk.params.cfg | smk.params.constants, smk.params.design)
    write_json({"chunk": index, "rows": study.sweep_chunk(inputs, index)}, smk.output.rows)


main(snakemake)  # noqa: F821  (injected by Snakemake)
