"""The sweep through a cluster executor: each job a separate process, artefacts identical.

Runs the `trade` stage on two throw-away copies: locally, and through
snakemake-executor-plugin-cluster-generic with profiles/cluster-generic (its submit script starts
every job as its own detached process, as sbatch would). A third local run with a different
chunk count checks that the merged tables and figures do not depend on how the grid was cut.
"""

import pytest

from tests.workflow_util import (
    artefact_hashes,
    copy_project,
    load_config,
    override_args,
    snakemake,
    write_config,
)

pytestmark = pytest.mark.slow
TARGET = "results/trade/headline.json"


def build(workdir, chunks, *args):
    copy_project(workdir)
    config = load_config(workdir)
    config["trade"]["sweep_chunks"] = chunks
    override = write_config(workdir, config)
    snakemake(workdir, TARGET, *override_args(override), *args)
    return {k: v for k, v in artefact_hashes(workdir).items() if k.startswith("trade/")}


def test_cluster_generic_run_matches_the_local_run(tmp_path):
    local = build(tmp_path / "local", 3)
    cluster = build(tmp_path / "cluster", 3, "--profile", "profiles/cluster-generic")
    assert len([k for k in local if k.startswith("trade/chunks/sweep_")]) == 3
    assert cluster == local
    submitted = sorted(
        p.name for p in (tmp_path / "cluster" / ".snakemake" / "cluster-generic").iterdir()
    )
    # three sweep chunks, the Monte Carlo chunks and the two gathers, each its own process
    montecarlo = load_config(tmp_path / "cluster")["trade"]["monte_carlo_chunks"]
    assert len(submitted) == 3 + montecarlo + 2, submitted
    assert sum("trade_sweep_chunk" in name for name in submitted) == 3

    one_job = build(tmp_path / "one", 1)
    # the job count is reported in the headline and the macros; nothing else may differ (the
    # Monte Carlo keeps its chunk count, hence its random streams)
    per_run = {"trade/headline.json", "trade/macros.tex"}
    merged = {
        k: v for k, v in local.items() if not k.startswith("trade/chunks/") and k not in per_run
    }
    assert merged == {k: v for k, v in one_job.items() if k in merged}
    assert set(merged) <= set(one_job)
