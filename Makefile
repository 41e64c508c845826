# One-command set-up, build and test of the report pipeline (see README.md).
SHELL := /bin/bash
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
CORES ?= 2
# Snakemake's default job-rate limit (100/1s); the Snakefile stops its timer from busy-looping
# or holding the process at the end (workflow/pipeline/scheduling.py).
SNAKEMAKE := $(BIN)/snakemake --cores $(CORES)
TEX_PACKAGES := latexmk texlive-latex-recommended texlive-latex-extra texlive-science \
	texlive-fonts-recommended lmodern

.PHONY: report build test test-slow coverage mutation lint format bench bench-scale bench-record \
	clean venv tex dry-run

# A build killed outright (kill -9, power loss, CI timeout) leaves Snakemake's directory lock and
# incomplete-job markers behind. Builds started here hold an flock for their whole run (the kernel
# drops it when they die), so a Snakemake lock found while holding it is stale: remove it, and
# re-run the jobs that were cut off. (Do not run a bare snakemake build beside `make report`.)
RESUMING_BUILD := mkdir -p .snakemake && exec 9>.snakemake/make-build.lock && flock 9 && \
	{ [ -z "$$(ls -A .snakemake/locks 2>/dev/null)" ] || $(BIN)/snakemake --unlock >/dev/null 2>&1; } && \
	$(SNAKEMAKE) --rerun-incomplete

report: venv tex
	$(RESUMING_BUILD)
	@cat results/report/scorecard_summary.txt

test: venv tex
	$(BIN)/pytest -q -m "not slow"

test-slow: venv tex
	$(BIN)/pytest -q -m slow

# The report build alone, without the set-up steps (the interruption test drives this).
build:
	$(RESUMING_BUILD)

# Line coverage of the library and the pipeline helpers by the fast suite.
coverage: venv tex
	$(BIN)/pytest -q -m "not slow" --cov=workflow/lss --cov=workflow/pipeline --cov-report=term

# Mutation testing with mutmut, module by module (minutes each; see tests/mutation.py). Scores
# land in results/mutation/<target>.json. One target: make mutation TARGETS=units
TARGETS ?= --all
mutation: venv
	$(BIN)/python tests/mutation.py $(TARGETS)

dry-run: venv
	$(SNAKEMAKE) -n

lint: venv
	$(BIN)/ruff check workflow tests bench
	$(BIN)/ruff format --check workflow tests bench
	$(BIN)/snakefmt --check Snakefile workflow/rules
	$(BIN)/snakemake --lint

format: venv
	$(BIN)/ruff format workflow tests bench
	$(BIN)/ruff check --fix workflow tests bench
	$(BIN)/snakefmt Snakefile workflow/rules

# Cold, no-op and one-parameter builds (medians of 3); the parameters span a leaf of each kind and
# the root of the longest chain (sizing). The README's Speed tables come from this.
BENCH_PARAMS := booms.length_ft sizing.wave_frequency_hz members.cord_safety_factor_1 \
	meteoroids.mission_life_years foil.yield_stress_pa phase.requirement_sidelobe_db \
	pointing.mission_years pointing.feedback_mode_damping_1 pointing.earth_radius_m \
	pointing.mathieu_epsilon_1 phase.harmonic_tol vibration.poissons_ratio_1
bench: venv tex
	$(BIN)/python bench/bench.py --runs 3 $(addprefix --param ,$(BENCH_PARAMS))

# The design sweep alone, cut into 1..16 jobs: per-job overhead and jobs per second.
bench-scale: venv
	$(BIN)/python bench/bench.py --scale

# Both write under results/bench/ (not tracked: a bench leaves the work tree clean). Recording a
# measurement is a decision: this copies the last ones to docs/bench/, to be committed.
bench-record:
	@test -n "$$(ls results/bench/*.json 2>/dev/null)" || { echo "no results/bench/*.json: run make bench first"; exit 1; }
	mkdir -p docs/bench
	cp results/bench/*.json docs/bench/

venv: $(VENV)/.installed

$(VENV)/.installed: requirements.lock
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.lock
	@touch $@

# TeX Live from Debian, only when pdflatex is missing; root installs it, others get told how.
tex:
	@if ! command -v pdflatex >/dev/null || ! command -v latexmk >/dev/null; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing TeX Live from Debian: $(TEX_PACKAGES)"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	      --no-install-recommends $(TEX_PACKAGES) >/dev/null; \
	  else \
	    echo "pdflatex/latexmk not found. As root, run:"; \
	    echo "  apt-get install --no-install-recommends $(TEX_PACKAGES)"; \
	    exit 1; \
	  fi; \
	fi

clean:
	rm -rf results .snakemake/metadata .snakemake/incomplete
