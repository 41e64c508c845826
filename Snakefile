# Regenerates the engineering report from first principles: every stage of the three sources
# runs as rules writing tables and figures; the report rule assembles them into a PDF.
import os
import sys
from pathlib import Path

ROOT = Path(workflow.basedir)
LIBRARY_DIR = ROOT / "workflow"
sys.path.insert(0, str(LIBRARY_DIR))
# Script jobs run in fresh Python processes: they find the library through PYTHONPATH.
os.environ.update(
    PYTHONPATH=os.pathsep.join(
        filter(None, [str(LIBRARY_DIR), os.environ.get("PYTHONPATH")])
    ),
    # pint's parsed unit definitions, kept between jobs (lss.units; ~0.13 s a job).
    LSS_PINT_CACHE=os.environ.get(
        "LSS_PINT_CACHE", str(ROOT / ".snakemake" / "pint-cache")
    ),
)

from pipeline.configcheck import (
    DESIGN_FILE,
    ConfigError,
    build_config,
    changed_keys,
    read_config_file,
)
from studies.design_checks import block_problems
from pipeline.scheduling import (
    params_check_without_pandas,
    quiet_rate_limiter_timer,
    script_params_without_imports,
)

# Snakemake's job-rate limiter re-checks the queue on a timer after every scheduling pass: with a
# zero timespan that is a busy loop (13 CPU-s of a cold build), with the default 1 s the timer
# holds the finished process for one more second. A daemon timer at the default avoids both.
quiet_rate_limiter_timer()
# Comparing rule params imported pandas at every start (0.23 s); the Snakefile never needs it.
params_check_without_pandas()
# So did pickling a script job's params, before the first job of every build.
script_params_without_imports()

# The configuration is data, read by pipeline.configcheck's loader (never by Snakemake's, which
# runs YAML templates as code): config/config.yaml, then each override file named by
# `--config override=PATH`, checked against the schema and the jobs' preconditions before any
# rule exists; the design (config/design.yaml, or the file of `--config design=PATH`) is read
# the same way into block `design`. Anything else in Snakemake's config (a --configfile) is
# refused.
CONFIG_FILE = "config/config.yaml"
try:
    _settings, CONFIG_LINES = build_config(
        CONFIG_FILE,
        dict(config),
        ROOT / "config" / "schema.yaml",
        design_default=DESIGN_FILE,
        design_checks=block_problems,
    )
except ConfigError as error:
    sys.exit(f"config error: {error}")
config.clear()
config.update(_settings)
# The reproduction's keys an override changed: the report says so (its prose and scorecard are
# written for the sources' own inputs).
REPRODUCTION_OVERRIDES = changed_keys(
    read_config_file(CONFIG_FILE)[0],
    {block: value for block, value in config.items() if block != "design"},
)

# The report's two parts. The reproduction: every stage of the three sources at the sources' own
# inputs (config/config.yaml), scored against their published values; a stage `s` brings
# workflow/rules/s.smk, config block `s`, config/schema/s.yaml, workflow/resources/published/s.csv
# and paper/sections/s.tex (see CONTRIBUTING.md). The design: the user's structure
# (config/design.yaml or make report DESIGN=PATH) analysed by the same library, and the trade
# study around it; nothing of the reproduction reads the design, so a design change re-runs
# only the design's part.
#
#   spin (the selection) -> sizing -> loads -> members -> vibration, meteoroids, spin_stability
#   spin -> loads; sizing -> members, vibration; on their own: imperfection, booms, foil,
#   pointing (+ control, stability, feedback), phase (+ requirements)
#   every stage -> scorecard -> scorecard page, report
#   design_structure -> design_vibration, design_environment; design_booms  (each for the
#   source's design and yours) -> design -> report;  trade chunks -> trade -> report
STAGES = [
    "sizing",
    "imperfection",
    "spin",
    "loads",
    "members",
    "vibration",
    "meteoroids",
    "booms",
    "pointing",
    "phase",
    "foil",
]
DESIGN_STAGES = [
    "design",
    "trade",
]


include: "workflow/rules/common.smk"


for stage in STAGES + DESIGN_STAGES:

    include: f"workflow/rules/{stage}.smk"


include: "workflow/rules/report.smk"


# Every stage output is a target too: Snakemake does not re-make a deleted intermediate file
# whose dependants are up to date, but it always re-makes a missing target.
rule all:
    default_target: True
    input:
        "results/report/report.pdf",
        rules.scorecard.output,
        rules.scorecard_page.output,
        rules.last_good.output,
        rules.provenance.output,
        stage_outputs,
        design_outputs,
