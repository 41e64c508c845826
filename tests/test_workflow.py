"""The DAG, its exact re-run sets, and the separation of rules, scripts and library."""

import ast
import copy
import json
import os
import platform
import re
import subprocess
from pathlib import Path

import pytest
import yaml

from pipeline import configcheck, manifest
from studies.design_inputs import SOURCE_KEYS
from studies.design_settings import DESIGN_SETTINGS_KEYS
from tests.snakemake_rules import rule_table
from tests.workflow_util import (
    ROOT,
    artefact_hashes,
    clean_clone,
    copy_project,
    load_config,
    override_args,
    planned_rules,
    snakemake,
    stage_rules,
    stages,
    write_config,
)

# The scorecard (its CSV, the PDF's tables) and the browsable page made from it; the copy of the
# last good build, made after them.
SCORECARD_RULES = {"scorecard", "scorecard_page", "last_good"}
# What a study may import of the pipeline: pure functions of numbers.
PURE_SCORING = {
    "equals_prediction",
    "format_prediction",
    "printed_decimal",
    "printed_bound",
    "rounds_to_printed",
    "satisfies_bound",
    "span_prediction",
}
PURE_IO = {"snap_round_off", "resolve", "ROUND_OFF_RELATIVE", "round_off_bound"}
# The reproduction's keys the design part reads: the source's design, constants and numerics.
DESIGN_READS = set(SOURCE_KEYS.values()) | set(DESIGN_SETTINGS_KEYS)
REPORT_RULES = SCORECARD_RULES | {"provenance", "report"}


def test_dry_run_plans_every_stage(tmp_path):
    work = copy_project(tmp_path / "project")
    planned = planned_rules(work)
    assert REPORT_RULES <= planned
    for stage in stages():
        assert stage in planned, f"the report does not depend on stage {stage}"


def test_scripts_read_no_config_and_library_has_no_io():
    for script in (ROOT / "workflow" / "scripts").glob("*.py"):
        assert "snakemake.config" not in script.read_text(), f"{script.name} reads the config"
    forbidden = re.compile(r"^\s*(import|from)\s+(snakemake|matplotlib|pipeline)\b", re.MULTILINE)
    for module in (ROOT / "workflow" / "lss").rglob("*.py"):
        text = module.read_text()
        assert not forbidden.search(text), f"{module.name} imports I/O or Snakemake"
        assert "open(" not in text, f"{module.name} opens files"
    # a study may use the pure rules it shares with the scorer and the precision policy (the
    # printed digits, pipeline.scoring; the round-off snap, pipeline.io), nothing else of them
    pure = {"pipeline.scoring": PURE_SCORING, "pipeline.io": PURE_IO}
    for module in (ROOT / "workflow" / "studies").rglob("*.py"):
        text = module.read_text()
        assert not re.search(r"^\s*(import|from)\s+(snakemake|matplotlib)\b", text, re.M)
        assert "open(" not in text, f"{module.name} opens files"
        for source, names in re.findall(r"^from (pipeline\.\w+) import ([\w, ]+)$", text, re.M):
            used = {name.strip() for name in names.split(",")}
            assert used <= pure.get(source, set()), f"{module.name} imports {source}: {used}"
        assert not re.search(r"^import pipeline", text, re.M), module.name


def _stage_dependencies():
    """Stage -> the stages whose results its rules read (from the rule files' input paths)."""
    deps = {}
    for stage in stages():
        text = (ROOT / "workflow" / "rules" / f"{stage}.smk").read_text()
        # a stage depends on the stages whose results it reads and whose config blocks it takes
        reads = set(re.findall(r"results/(\w+)/", text))
        takes = set(re.findall(r"config\[\"(\w+)\"\]", text))
        deps[stage] = (reads | takes) - {stage}
    return deps


def _dependants(stage, deps):
    found, frontier = set(), {stage}
    while frontier:
        nxt = {s for s, d in deps.items() if d & frontier} - found - {stage}
        found |= nxt
        frontier = nxt
    return found


def _perturb(config, stage):
    """A valid small change of the first float (or else integer) parameter of a block: one that
    the schema and the jobs' preconditions accept (pipeline.configcheck)."""
    schema = configcheck.load_config_schema(ROOT / "config" / "schema.yaml")
    for kind in (float, int):
        for key, value in config[stage].items():
            if isinstance(value, kind) and not isinstance(value, bool) and value != 0:
                changed = value * 1.0001 if kind is float else value + 1
                trial = copy.deepcopy(config)
                trial[stage][key] = changed
                if not configcheck.problems(trial, schema) and not (
                    configcheck.precondition_problems(trial)
                ):
                    return key, changed
    return None, None


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    work = copy_project(tmp_path_factory.mktemp("build") / "project")
    snakemake(work)
    return work


@pytest.mark.slow
def test_builds_are_byte_identical_on_one_and_two_cores(built, tmp_path):
    other = copy_project(tmp_path / "again")
    snakemake(other, cores=1)
    first, second = artefact_hashes(built), artefact_hashes(other)
    assert "report/report.pdf" in first
    assert first.keys() == second.keys()
    differing = sorted(k for k in first if first[k] != second[k])
    assert not differing, f"artefacts differ between builds: {differing}"


@pytest.mark.slow
def test_the_fixes_to_snakemake_change_no_artefact(built, tmp_path):
    """Each fix to Snakemake's overheads (pipeline.scheduling) replaces a private method: a build
    with every one of them off must give the same bytes."""
    other = copy_project(tmp_path / "unpatched")
    snakemake(other, env={"LSS_SNAKEMAKE_PATCHES": "none"})
    first, second = artefact_hashes(built), artefact_hashes(other)
    assert first.keys() == second.keys()
    differing = sorted(k for k in first if first[k] != second[k])
    assert not differing, f"artefacts differ without the Snakemake fixes: {differing}"


@pytest.mark.slow
@pytest.mark.skipif(
    platform.machine().lower() not in ("x86_64", "amd64"), reason="OpenBLAS's x86 kernels"
)
def test_another_blas_kernel_and_worker_count_build_the_same_bytes(built, tmp_path):
    """The same bytes on any machine: another CPU runs other OpenBLAS kernels (Prescott's SSE3
    one runs on every x86-64 CPU), whose round-off differs in the last bits, and another number
    of workers. Every artefact, the PDF included, carries only the digits the computation
    guarantees (the precision policy of pipeline.io), so none may differ."""
    other = copy_project(tmp_path / "prescott")
    snakemake(other, cores=1, env={"OPENBLAS_CORETYPE": "Prescott", "LSS_WORKERS": "3"})
    first, second = artefact_hashes(built), artefact_hashes(other)
    assert "report/report.pdf" in first
    assert first.keys() == second.keys()
    differing = sorted(k for k in first if first[k] != second[k])
    assert not differing, f"artefacts differ with another BLAS kernel: {differing}"


@pytest.mark.slow
def test_the_committed_manifest_matches_a_fresh_build(built):
    """The artefacts of this commit are those that tests/expected/artefacts.sha256 lists (the
    check of `make check-manifest`). The build is a copy, not a git checkout: its commit and
    date are not those of the build the manifest was written from, so this also holds the
    normalisation to removing them from the provenance and the report's text."""
    expected = manifest.parse_manifest(
        (ROOT / "tests" / "expected" / "artefacts.sha256").read_text(encoding="utf-8")
    )
    differences = manifest.compare(expected, manifest.artefact_hashes(built / "results"))
    lines = [
        "the build differs from the committed manifest:",
        *manifest.report_lines(differences),
        "(changed on purpose? run `make manifest-expect` and commit the manifest)",
    ]
    assert not differences, "\n".join(lines)


@pytest.mark.slow
def test_two_clean_clones_build_byte_identical_artefacts(tmp_path):
    """As CI builds: fresh clones of the committed tree, one built on two cores, one on one. The
    commit is stamped into the report, so both must come from git (copies would say 'unknown')."""
    first = clean_clone(tmp_path / "clone-1")
    if first is None:
        pytest.skip("not a git checkout")
    second = clean_clone(tmp_path / "clone-2")
    snakemake(first, cores=2)
    snakemake(second, cores=1)
    a, b = artefact_hashes(first), artefact_hashes(second)
    assert {"report/report.pdf", "scorecard.csv", "report/provenance.json"} <= a.keys()
    assert a.keys() == b.keys()
    differing = sorted(k for k in a if a[k] != b[k])
    assert not differing, f"artefacts differ between clean clones: {differing}"
    provenance = json.loads((first / "results" / "report" / "provenance.json").read_text())
    assert not provenance["commit"].startswith("unknown"), provenance["commit"]
    # the report is dated by its commit (SOURCE_DATE_EPOCH of the build), not by the clock
    committed = subprocess.run(
        ["git", "-C", str(first), "log", "-1", "--format=%cd", "--date=format-local:%Y%m%d%H%M%S"],
        capture_output=True,
        text=True,
        check=True,
        env={**os.environ, "TZ": "UTC"},
    ).stdout.strip()
    pdf = (first / "results" / "report" / "report.pdf").read_bytes()
    assert f"/CreationDate (D:{committed}".encode() in pdf


@pytest.mark.slow
def test_second_build_has_nothing_to_do(built):
    assert planned_rules(built) == set()


@pytest.mark.slow
@pytest.mark.parametrize("stage", stages())
def test_one_parameter_reruns_exactly_the_dependants(built, stage, tmp_path):
    config = load_config(built)
    key, changed = _perturb(config, stage)
    if key is None:
        pytest.skip(f"stage {stage} has no numeric parameter")
    new = copy.deepcopy(config)
    new[stage][key] = changed
    override = write_config(built, new, name=f"override-{stage}.yaml")
    planned = planned_rules(built, *override_args(override))
    deps = _stage_dependencies()
    allowed = set(REPORT_RULES)
    for name in {stage} | _dependants(stage, deps):
        allowed |= stage_rules(name)
    # the design part reads the source's design and some constants from the reproduction
    if f"{stage}.{key}" in DESIGN_READS:
        allowed |= stage_rules("design")
    assert planned, f"changing {stage}.{key} re-runs nothing"
    assert planned & stage_rules(stage), f"changing {stage}.{key} does not re-run {stage}"
    assert planned <= allowed, f"changing {stage}.{key} also re-runs {sorted(planned - allowed)}"
    for other in set(stages()) - {stage} - _dependants(stage, deps):
        assert not planned & stage_rules(other), f"changing {stage}.{key} re-runs {other}"


def _planned_after_scaling(built, stage, key):
    """The rules a build would run after ``stage.key`` (a number or a list) grows by 1 %."""
    config = load_config(built)
    new = copy.deepcopy(config)
    value = config[stage][key]
    new[stage][key] = [v * 1.01 for v in value] if isinstance(value, list) else value * 1.01
    override = write_config(built, new, name=f"override-{key}.yaml")
    return planned_rules(built, *override_args(override))


@pytest.mark.slow
@pytest.mark.parametrize("key", ["requirement_sidelobe_db", "requirement_gain_loss_db"])
def test_a_requirement_limit_reruns_only_the_requirements_study(built, key, tmp_path):
    """The phase chapter's sub-study with a rule of its own: its limits re-run it alone."""
    planned = _planned_after_scaling(built, "phase", key)
    # its table and macros feed the report only: no stage, and no scorecard, runs again (the
    # copy of the last good build follows the report)
    assert planned == {"phase_requirements", "provenance", "report", "last_good"}


@pytest.mark.slow
def test_a_feedback_parameter_reruns_only_the_feedback_study(built, tmp_path):
    """Appendix F has a rule of its own: its keys re-run it, the scorecard (its ledger entries)
    and the report, not the pointing chapter."""
    planned = _planned_after_scaling(built, "pointing", "feedback_mode_damping_1")
    assert planned == {"pointing_feedback", "provenance", "report"} | SCORECARD_RULES


@pytest.mark.slow
@pytest.mark.parametrize("key", ["mission_years", "wheel_stress_pa", "magnetic_field_t"])
def test_a_control_parameter_reruns_only_the_control_study(built, key, tmp_path):
    """Chapter 4 of the pointing stage has a rule of its own: its keys re-run it, the scorecard
    (its scored values) and the report, not the chapter."""
    planned = _planned_after_scaling(built, "pointing", key)
    assert planned == {"pointing_control", "provenance", "report"} | SCORECARD_RULES


@pytest.mark.slow
@pytest.mark.parametrize(
    ("key", "expected"),
    [
        ("mathieu_epsilon_1", {"pointing_stability"}),
        ("figure_e4_alpha_1", {"pointing_stability"}),
        # shared with the chapter's roll-factor check
        ("figure_harness_ratios_1", {"pointing", "pointing_stability"}),
        # the orbit: the chapter and Chapter 4, not the stability appendices
        ("earth_radius_m", {"pointing", "pointing_control"}),
    ],
)
def test_the_stability_appendices_rerun_for_their_keys_alone(built, key, expected, tmp_path):
    """The attitude-stability appendices have a rule of their own: their keys re-run it (and the
    scorecard, for its scored values), an orbit key does not."""
    planned = _planned_after_scaling(built, "pointing", key)
    assert planned == expected | {"provenance", "report"} | SCORECARD_RULES


@pytest.mark.slow
def test_a_changed_caption_value_needs_one_pdflatex_pass(built, tmp_path):
    """The Appendix F table's caption prints a configured damping ratio (a macro of
    feedback_macros.tex). Caption text kept out of the .aux (paper/report.tex), changing it
    re-typesets the report once, not twice."""
    import shutil

    work = tmp_path / "project"
    shutil.copytree(built, work, symlinks=True)
    table = work / "results" / "pointing" / "feedback_macros.tex"
    before = table.read_text()
    config = load_config(work)
    config["pointing"]["feedback_mode_damping_1"] *= 1.01
    snakemake(work, *override_args(write_config(work, config)))
    assert table.read_text() != before, "the caption's value did not change"
    log = (work / "results" / "logs" / "report.log").read_text()
    assert log.count("Running 'pdflatex") == 1, "the report needed more than one pass"


# the project's own code under workflow/, tracked as inputs (a stage in the shape of
# CONTRIBUTING.md reaches the library through its study and presentation modules)
PACKAGES = ("lss", "pipeline", "studies", "presentation")


def _module_file(name):
    """workflow/<pkg>/<mod>.py (or the package's __init__.py) for a dotted name, or None."""
    path = ROOT / "workflow" / Path(*name.split("."))
    if path.with_suffix(".py").is_file():
        return path.with_suffix(".py")
    if (path / "__init__.py").is_file():
        return path / "__init__.py"
    return None


def library_closure(path):
    """The files of the project's packages (:data:`PACKAGES`) that a Python file loads when it
    runs: every import statement (inside functions too), followed through those packages, with
    the package's __init__.py of each module."""
    seen, todo = set(), [Path(path)]
    while todo:
        tree = ast.parse(todo.pop().read_text())
        names = []
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                names += [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names.append(node.module)
                names += [f"{node.module}.{alias.name}" for alias in node.names]
        for name in names:
            parts = name.split(".")
            if parts[0] not in PACKAGES:
                continue
            for depth in range(1, len(parts) + 1):  # the package, then each submodule
                found = _module_file(".".join(parts[:depth]))
                if found is not None and found not in seen:
                    seen.add(found)
                    todo.append(found)
    return {f.relative_to(ROOT).as_posix() for f in seen}


def test_library_closure_follows_imports_through_both_packages():
    """The trade rule's script reaches lss/sizing.py only through lss/trade.py, and every
    script loads pipeline/__init__.py (which installs the writers' exit behaviour)."""
    closure = library_closure(ROOT / "workflow" / "scripts" / "trade.py")
    assert {
        "workflow/lss/trade.py",
        "workflow/lss/sizing.py",
        "workflow/lss/__init__.py",
    } <= closure
    assert "workflow/pipeline/__init__.py" in closure
    assert not any(f.startswith("workflow/scripts/") for f in closure)


def test_every_rule_lists_exactly_the_library_files_its_script_loads_among_its_inputs():
    """Per rule, as Snakemake parses the workflow (common.smk follows the imports with a regular
    expression; this test with Python's parser): a library file missing from a rule's inputs
    would let a change of it leave the rule's outputs stale, one too many would re-run the rule
    for a module it never loads."""
    wrong = {}
    table = rule_table()
    scripted = {name: rule for name, rule in table.items() if rule["script"]}
    assert len(scripted) > len(stages())  # the stages' rules and their sub-studies
    packages = tuple(f"workflow/{package}/" for package in PACKAGES)
    for name, rule in scripted.items():
        assert rule["input"] is not None, f"rule {name}: inputs only its jobs know"
        listed = {path for path in rule["input"] if path.startswith(packages)}
        loaded = library_closure(rule["script"])
        if listed != loaded:
            wrong[name] = {"missing": sorted(loaded - listed), "extra": sorted(listed - loaded)}
    assert not wrong, f"rules whose library inputs are not their scripts' imports: {wrong}"


@pytest.fixture(scope="module")
def stamped(tmp_path_factory):
    """A copy of the project whose every output exists, empty, and is up to date (Snakemake's
    --touch in DAG order): dry runs then plan exactly what a change makes stale, in seconds
    rather than a build."""
    work = copy_project(tmp_path_factory.mktemp("stamped") / "project")
    summary = snakemake(work, "--summary", cores=1).stdout.splitlines()
    for line in summary[1:]:
        path = work / line.split("\t", 1)[0]
        path.parent.mkdir(parents=True, exist_ok=True)
        path.touch()
    snakemake(work, "--touch", cores=1)
    assert planned_rules(work) == set()
    return work


def _design_file(work: Path, section: str, key: str, factor: float) -> Path:
    """A copy of the shipped design with one key scaled, beside the project."""
    design = configcheck.read_design_file(work / configcheck.DESIGN_FILE)[0]
    changed = copy.deepcopy(design)
    changed[section][key] *= factor
    path = work.parent / f"design-{section}-{key}.yaml"
    path.write_text(yaml.safe_dump({"design": changed}, sort_keys=False))
    return path


@pytest.mark.slow
def test_the_trade_reruns_for_the_design_keys_it_reads_alone(built):
    """The trade sweeps around the design: a design key it reads re-runs the sweep and the
    gather (not the Monte Carlo, which reads none); a design key of a section it does not read,
    and a key of the reproduction's sizing block that it no longer reads, re-run none of it.
    On a build (the built copy holds no record of the chunk jobs' params)."""
    trade = stage_rules("trade")
    frequency = _design_file(built, "antenna", "wave_frequency_hz", 1.01)
    planned = planned_rules(built, "--config", f"design={frequency}")
    assert planned & trade == {"trade_sweep_chunk", "trade"}
    booms = _design_file(built, "booms", "length_ft", 1.01)
    assert not planned_rules(built, "--config", f"design={booms}") & trade
    config = load_config(built)
    config["sizing"]["wave_frequency_hz"] *= 1.01
    override = write_config(built, config, name="override-sizing-frequency.yaml")
    planned = planned_rules(built, *override_args(override))
    assert "sizing" in planned and not planned & trade


@pytest.mark.slow
@pytest.mark.parametrize("module", ["lss/sizing.py", "lss/pointing_dynamics.py"])
def test_a_changed_library_module_reruns_every_rule_whose_script_loads_it(stamped, module):
    """Editing a library module re-runs each rule whose script loads it, however indirectly
    (lss/sizing.py reaches the trade rule only through lss/trade.py), and no rule outside its
    reach: behaviour, not the text of the rule files. A rule downstream of one that re-runs
    re-runs anyway, so only the per-rule input check above sees an input missing there."""
    path = stamped / "workflow" / module
    before, stat = path.read_bytes(), path.stat()
    try:
        path.write_bytes(before + b"\n# edited\n")
        planned = planned_rules(stamped)
    finally:
        path.write_bytes(before)
        os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns))
    table = rule_table()
    loading = {
        name
        for name, rule in table.items()
        if rule["script"] and f"workflow/{module}" in library_closure(rule["script"])
    }
    assert loading and loading <= planned, sorted(loading - planned)
    # the rules that neither load it nor read an output of one that does stay as they are
    untouched = {
        name
        for name, rule in table.items()
        if rule["script"] and name not in loading and not _reads_output_of(table, name, loading)
    }
    assert not planned & untouched, sorted(planned & untouched)


def _reads_output_of(table, name, rules, seen=None):
    """Whether rule ``name`` reads, directly or through other rules, an output of ``rules``."""
    seen = set() if seen is None else seen
    patterns = [  # an output with wildcards stands for every path that fits it
        # a wildcard may carry its constraint: {case,source|yours}
        (re.compile(re.sub(r"\\\{\w+(?:,[^{}]*?)?\\\}", ".+", re.escape(path)) + "$"), rule)
        for rule, r in table.items()
        for path in r["output"].values()
    ]
    for path in table[name]["input"] or []:
        source = next((rule for pattern, rule in patterns if pattern.match(path)), None)
        if source is None or source in seen:
            continue
        seen.add(source)
        if source in rules or _reads_output_of(table, source, rules, seen):
            return True
    return False
