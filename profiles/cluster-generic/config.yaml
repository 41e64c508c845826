# A stand-in cluster on this machine, for tests: snakemake-executor-plugin-cluster-generic with
# a submit script that starts each job as its own detached process, as sbatch would on a cluster.
#   .venv/bin/snakemake --profile profiles/cluster-generic
executor: cluster-generic
cluster-generic-submit-cmd: "profiles/cluster-generic/submit.sh"
jobs: 2
latency-wait: 5
default-resources:
  mem_mb: 1000
  runtime: 10
