"""Stage `trade`, one sweep chunk: size every point of chunk {chunk} of the design grid.

Thin adapter: the grid and settings from the `trade` and `sizing` blocks, `lss.trade.evaluate`
on this job's slice, one JSON list of rows (two per point: tube and truss). JSON, not CSV: the
job then never imports pandas (0.4 CPU-s, most of a small chunk's cost), and floats travel to the
gather at full precision.
"""

from lss import trade
from pipeline import unit_factors
from pipeline.io import write_json

# factors that earlier jobs found: pint is imported only for a unit pair none has met
unit_factors.install()

smk = snakemake  # noqa: F821 (injected by Snakemake's script directive)
cfg = smk.params.cfg
sizing_cfg = smk.params.sizing
index = int(smk.wildcards.chunk)

points = trade.chunk(trade.grid_from_config(cfg), cfg["sweep_chunks"], index)
settings = trade.settings_from_config(cfg, sizing_cfg)
basis = trade.basis_from_config(cfg, sizing_cfg)
rows = [row for point in points for row in trade.evaluate(basis, point, settings)]
write_json({"chunk": index, "rows": rows}, smk.output.rows)
