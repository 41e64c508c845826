# Helpers shared by every stage's rules.
import functools
import os
import re
import subprocess
from importlib import metadata

# The project's packages under workflow/: a job's code is its script and what the script
# imports of these, followed through them (an edit to any re-runs the job).
PACKAGES = ("lss", "pipeline", "studies", "presentation")
_IMPORT = re.compile(
    r"^[ \t]*(?:from[ \t]+([\w.]+)[ \t]+import[ \t]+(\([^)]*\)|[^\n#]+)|import[ \t]+([^\n#]+))",
    re.MULTILINE,
)


def _module_path(dotted):
    """workflow/<pkg>/<mod>.py or the package's __init__.py of a dotted name, or None."""
    path = LIBRARY_DIR.joinpath(*dotted.split("."))
    if path.with_suffix(".py").is_file():
        return path.with_suffix(".py")
    if (path / "__init__.py").is_file():
        return path / "__init__.py"
    return None


@functools.cache
def _imported_modules(path):
    """The project modules a file imports anywhere in it (functions too), with each
    package's __init__.py on the way."""
    found = set()
    for module, names, plain in _IMPORT.findall(Path(path).read_text(encoding="utf-8")):
        if module:
            candidates = [module] + [
                f"{module}.{name.split()[0]}"
                for name in names.strip("()").replace("\n", " ").split(",")
                if name.strip()
            ]
        else:
            candidates = [name.split()[0] for name in plain.split(",") if name.strip()]
        for dotted in candidates:
            parts = dotted.split(".")
            if parts[0] not in PACKAGES:
                continue
            for depth in range(1, len(parts) + 1):
                module_file = _module_path(".".join(parts[:depth]))
                if module_file is not None:
                    found.add(module_file)
    return frozenset(found)


def script_sources(script):
    """The library files ``workflow/scripts/<script>`` loads when it runs: its imports of
    :data:`PACKAGES`, followed through them; a rule's ``lib`` input, so that a change of any
    re-runs the rule and nothing else."""
    seen, todo = set(), [LIBRARY_DIR / "scripts" / script]
    while todo:
        for module_file in _imported_modules(todo.pop()):
            if module_file not in seen:
                seen.add(module_file)
                todo.append(module_file)
    return sorted(str(path.relative_to(ROOT)) for path in seen)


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
