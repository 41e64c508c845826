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

.PHONY: report build test test-slow coverage mutation mutation-table mutation-check lint format bench bench-scale bench-record \
	clean venv tex browser poppler dry-run check-scorecard check-explanations scorecard-expect \
	check-manifest \
	manifest-expect

# An override of config/config.yaml: make report CONFIG=my-case.yaml. It reaches Snakemake as
# --config override=PATH and is read by the project's loader (never --configfile: Snakemake's own
# loader runs YAML templates as code).
# A design of your own (a copy of config/design.yaml, edited): make report DESIGN=my-design.yaml.
CONFIG ?=
DESIGN ?=
OVERRIDE := $(if $(CONFIG)$(DESIGN),--config $(if $(CONFIG),override=$(CONFIG)) \
	$(if $(DESIGN),design=$(DESIGN)))

# A build killed outright (kill -9, power loss, CI timeout) leaves Snakemake's directory lock and
# incomplete-job markers behind. Builds started here hold an flock for their whole run (the kernel
# drops it when they die); holding it, a Snakemake lock is stale unless a Snakemake process still
# works in this directory (a bare `snakemake` beside make: workflow/pipeline/buildlock.py stops
# the build then, lock untouched). A stale lock is removed and the jobs that were cut off re-run.
RESUMING_BUILD := mkdir -p .snakemake && exec 9>.snakemake/make-build.lock && flock 9 && \
	$(BIN)/python workflow/pipeline/buildlock.py && \
	{ [ -z "$$(ls -A .snakemake/locks 2>/dev/null)" ] || $(BIN)/snakemake --unlock >/dev/null 2>&1; } && \
	$(SNAKEMAKE) --rerun-incomplete $(OVERRIDE)

report: venv tex
	$(RESUMING_BUILD)
	@cat results/report/scorecard_summary.txt

test: venv tex
	$(BIN)/pytest -q -m "not slow"

# The slow suite opens the scorecard page in headless Chromium: installed here (as root) if missing,
# and required, so that the browser test cannot pass by skipping.
test-slow: venv tex browser poppler
	LSS_REQUIRE_BROWSER=1 $(BIN)/pytest -q -m slow

# The report build alone, without the set-up steps (the interruption test drives this).
build:
	$(RESUMING_BUILD)

# Line coverage of the library and the pipeline helpers by the fast suite.
coverage: venv tex
	$(BIN)/pytest -q -m "not slow" --cov=workflow/lss --cov=workflow/pipeline --cov-report=term

# Mutation testing with mutmut, module by module (minutes each; see tests/mutation.py). Each
# mutated module's result is written to docs/mutation/<module>.json (to be committed) and the
# table docs/mutation.md is generated again. One target: make mutation TARGETS=units
# mutation-table regenerates the table from the records (after any change to them);
# mutation-check fails when a record is inconsistent, when a module changed since its run and
# the table does not list it stale, or when the table is not what the records generate.
TARGETS ?= --all
mutation: venv
	$(BIN)/python tests/mutation.py $(TARGETS)

mutation-table: venv
	$(BIN)/python tests/mutation.py --table

mutation-check: venv
	$(BIN)/python tests/mutation.py --check

dry-run: venv
	$(SNAKEMAKE) -n $(OVERRIDE)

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
# the root of the longest chain (sizing). docs/speed.md's tables come from this.
BENCH_PARAMS := booms.length_ft sizing.wave_frequency_hz members.cord_safety_factor_1 \
	meteoroids.mission_life_years foil.yield_stress_pa phase.requirement_sidelobe_db \
	pointing.mission_years pointing.feedback_mode_damping_1 pointing.earth_radius_m \
	pointing.mathieu_epsilon_1 phase.harmonic_tol vibration.poissons_ratio_1
# keys of the design (config/design.yaml): a user's one-key change of their design
BENCH_DESIGN_PARAMS := meteoroids.mission_life_years spin.attitude_adjustment_interval_days \
	booms.length_ft antenna.wave_frequency_hz
# The floor pipeline (a toy of this project's shape) runs beside ours when it is there: the
# bench then reports our builds as ratios to its cold, no-op and one-job builds.
FLOOR ?= ../shared/floor
bench: venv tex
	$(BIN)/python bench/bench.py --runs 3 $(addprefix --param ,$(BENCH_PARAMS)) \
	  $(addprefix --design-param ,$(BENCH_DESIGN_PARAMS)) \
	  $(if $(wildcard $(FLOOR)/Snakefile),--floor $(FLOOR))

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

# The reproduction's scorecard against its committed expectation (tests/expected): a mismatch or
# a changed verdict fails, naming the rows. scorecard-expect rewrites the expectation on purpose.
EXPECTED_SCORECARD := tests/expected/scorecard_status.csv
check-scorecard: venv
	$(BIN)/python workflow/pipeline/scorecard_gate.py check results/scorecard.csv $(EXPECTED_SCORECARD)

# The negative controls over the built scorecard (every explained row becomes a mismatch when
# its value moves); the fast suite skips them in a tree that has no build.
check-explanations: venv
	LSS_REQUIRE_BUILD=1 $(BIN)/pytest -q -p no:cacheprovider tests/test_predictions.py

scorecard-expect: venv
	$(BIN)/python workflow/pipeline/scorecard_gate.py write results/scorecard.csv $(EXPECTED_SCORECARD)

# The build's artefacts against their committed manifest (sha256 of every CSV, JSON, LaTeX
# table and macro file, figure and the report's text; workflow/pipeline/manifest.py): a changed,
# added or missing artefact fails, naming it. manifest-expect rewrites the manifest on purpose.
EXPECTED_MANIFEST := tests/expected/artefacts.sha256
check-manifest: venv poppler
	$(BIN)/python workflow/pipeline/manifest.py check results $(EXPECTED_MANIFEST)

manifest-expect: venv poppler
	$(BIN)/python workflow/pipeline/manifest.py write results $(EXPECTED_MANIFEST)

# Debian's poppler-utils (pdftotext: the report's text for the manifest), only when missing;
# root installs it.
poppler:
	@if ! command -v pdftotext >/dev/null; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing poppler-utils from Debian"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	      --no-install-recommends poppler-utils >/dev/null; \
	  else \
	    echo "pdftotext not found. As root, run:"; \
	    echo "  apt-get install --no-install-recommends poppler-utils"; \
	    exit 1; \
	  fi; \
	fi

# Debian's Chromium for the scorecard page's browser test, only when missing; root installs it.
browser:
	@if ! command -v chromium >/dev/null; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing Chromium from Debian"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	      --no-install-recommends chromium >/dev/null; \
	  else \
	    echo "chromium not found. As root, run:"; \
	    echo "  apt-get install --no-install-recommends chromium"; \
	    exit 1; \
	  fi; \
	fi

clean:
	rm -rf results .snakemake/metadata .snakemake/incomplete
