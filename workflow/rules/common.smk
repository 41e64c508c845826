# Helpers shared by every stage's rules.
import os
import subprocess
from importlib import metadata

# Pipeline modules that no job imports: scheduling.py and configcheck.py serve the Snakefile
# itself, lastgood.py the report rule's shell, buildlock.py the Makefile, scorecard_html.py only
# the scorecard page's rule, scorecard_gate.py the check of a built scorecard and manifest.py
# that of the built artefacts (make, CI).
NOT_JOB_SOURCES = {
    "scheduling.py",
    "configcheck.py",
    "lastgood.py",
    "buildlock.py",
    "scorecard_html.py",
    "scorecard_gate.py",
    "manifest.py",
}
# The I/O helpers every script imports: an edit to them re-runs every stage.
PIPELINE_SOURCES = sorted(
    str(p.relative_to(ROOT))
    for p in (LIBRARY_DIR / "pipeline").glob("*.py")
    if p.name not in NOT_JOB_SOURCES
)
LSS_BASE_SOURCES = [
    "workflow/lss/__init__.py",
    "workflow/lss/errors.py",
    "workflow/lss/units.py",
]


def lib_sources(*modules):
    """Library files a script imports (paths relative to workflow/), plus the shared helpers."""
    own = [f"workflow/{m}" for m in modules]
    return sorted(set(own + LSS_BASE_SOURCES + PIPELINE_SOURCES))


def stage_sources(stage, *modules):
    """:func:`lib_sources` of a stage in the shape of CONTRIBUTING.md ("The shape of a stage"):
    its study and presentation modules (and their packages), the configuration loader that
    reads its templates, and the library modules its study imports."""
    shaped = [
        "studies/__init__.py",
        f"studies/{stage}.py",
        "presentation/__init__.py",
        f"presentation/{stage}.py",
        "pipeline/configcheck.py",
    ]
    return lib_sources(*modules, *shaped)


def stage_script(stage):
    return f"workflow/scripts/{stage}.py"


def git_describe():
    """The commit this build is made from, for the provenance appendix."""
    try:
        return subprocess.run(
            ["git", "-C", str(ROOT), "describe", "--always", "--dirty", "--abbrev=12"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"


def report_epoch():
    """The report's date, in seconds since 1970 UTC: SOURCE_DATE_EPOCH if the caller sets it,
    else the date of the commit the build is made from, else (a copy or an export, not a git
    checkout) the configured `report.source_date_epoch`."""
    given = os.environ.get("SOURCE_DATE_EPOCH", "").strip()
    if given.isdigit():
        return int(given)
    try:
        stamp = subprocess.run(
            ["git", "-C", str(ROOT), "log", "-1", "--format=%ct"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        stamp = ""
    return int(stamp) if stamp.isdigit() else config["report"]["source_date_epoch"]


def package_versions():
    names = ["snakemake", "numpy", "scipy", "pandas", "matplotlib", "pint", "sympy"]
    versions = {}
    for name in names:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    versions["python"] = sys.version.split()[0]
    return versions


# Further rules of a stage whose outputs the report needs (for results that must wait for a
# later stage, e.g. spin stability once the members are designed): stage -> rule names.
REPORT_EXTRA_RULES = {}


def stage_score_parts(kind):
    """Stage -> its `kind` files ("reproduced" or "ledger"): the stage rule's, then those of
    its extra rules that write one (a sub-study's scored values join its stage's)."""
    parts = {}
    for stage in STAGES:
        outputs = [
            getattr(rules, name).output
            for name in [stage, *REPORT_EXTRA_RULES.get(stage, [])]
        ]
        parts[stage] = [
            str(getattr(out, kind)) for out in outputs if kind in out.keys()
        ]
    return parts


def stage_outputs(wildcards=None, stages=None):
    """Every file the stages write (the reproduction's, or those of ``stages``): the report
    depends on all of them."""
    files = []
    for stage in STAGES if stages is None else stages:
        files.extend(getattr(rules, stage).output)
        for name in REPORT_EXTRA_RULES.get(stage, []):
            files.extend(getattr(rules, name).output)
    return files


def design_outputs(wildcards=None):
    """Every file the design part writes: each case's analysis parts (design.smk), the design
    rule's tables and the trade study's."""
    return DESIGN_PART_FILES + stage_outputs(stages=DESIGN_STAGES)


# --- the design part (workflow/rules/design.smk) ---
from pipeline.configcheck import lookup
from studies.design_inputs import PARTS, SOURCE_NAME, design_sections, source_block
from studies.design_settings import (
    BOOM_CONFIG_KEYS,
    DESIGNED_CONFIG_KEYS,
    METEOROID_CONFIG_KEYS,
    PART_SECTIONS,
    POINTING_CONFIG_KEYS,
    STRUCTURE_CONFIG_KEYS,
    sections_read,
)

DESIGN_CASES = {"source": source_block(config, SOURCE_NAME), "yours": config["design"]}


def part_case(part):
    """Where the given design's result of ``part`` comes from: the source's case when every
    section it depends on is the source's (the same function of the same inputs: computed
    once), else its own."""
    same = all(
        DESIGN_CASES["yours"][section] == DESIGN_CASES["source"][section]
        for section in sections_read(part)
    )
    return "source" if same else "yours"


DESIGN_PART_FILES = [f"results/design/source/{part}.json" for part in PARTS] + [
    f"results/design/yours/{part}.json" for part in PARTS if part_case(part) == "yours"
]


def design_part(part):
    """The params function of a part's rule: the sections of the case's design it reads."""
    return lambda wildcards: design_sections(
        DESIGN_CASES[wildcards.case], PART_SECTIONS[part]
    )


def settings_of(*keys):
    return {key: lookup(config, key) for key in keys}


# The structure both cases' downstream parts read: each case's own, or the source's for both
# when the given design's structure is the source's (a pattern fixed when the workflow is read).
STRUCTURE_OF_CASE = (
    "results/design/{case}/structure.json"
    if part_case("structure") == "yours"
    else "results/design/source/structure.json"
)
