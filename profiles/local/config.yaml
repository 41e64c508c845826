# Local runs: `.venv/bin/snakemake --profile profiles/local` (what `make report` does by hand).
# Both cores; Snakemake's default job-rate limit (see workflow/pipeline/scheduling.py).
cores: 2
default-resources:
  mem_mb: 1000
  runtime: 10
