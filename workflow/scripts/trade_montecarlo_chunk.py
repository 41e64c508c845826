"""Stage `trade`, one Monte Carlo chunk: main-lobe gain over this chunk's phase-error realisations.

Thin adapter: settings from the `trade` block, `lss.trade_montecarlo.mainlobe_chunk` with the
chunk's own random stream, one JSON of per-rms-phase statistics.
"""

from dataclasses import asdict

from lss import trade_montecarlo
from pipeline.io import write_json

smk = snakemake  # noqa: F821 (injected by Snakemake's script directive)
cfg = smk.params.cfg
index = int(smk.wildcards.chunk)

samples = trade_montecarlo.mainlobe_chunk(
    cfg["monte_carlo_elements_per_side"],
    cfg["monte_carlo_rms_phase_rad"],
    cfg["monte_carlo_trials_per_chunk"],
    trade_montecarlo.chunk_generator(cfg["monte_carlo_seed"], index),
)
write_json({"chunk": index, "samples": [asdict(s) for s in samples]}, smk.output.samples)
