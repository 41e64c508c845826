"""Mutation testing of the library with mutmut, one module at a time, recorded in the repository.

mutmut derives a module's import name from its path below the project root, while our code is
imported as ``lss.*`` and ``pipeline.*`` from ``workflow/``. So each run works in a staging copy
laid out the way mutmut expects (``lss/``, ``pipeline/``, ``tests/``, with the data files the
tests read), mutates the chosen modules and runs the chosen fast tests against every mutant.
Each mutated module's result is written to ``docs/mutation/<module>.json`` (to be committed) and
``docs/mutation.md`` is generated again (``tests/mutation_record.py`` holds the format and the
rules: timeouts are not kills; a module changed since its run is stale).

    python tests/mutation.py units            # one target (see TARGETS)
    python tests/mutation.py --all            # every target, one after the other
    python tests/mutation.py --table          # regenerate docs/mutation.md from the records
    python tests/mutation.py --check          # the committed records and table hold
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import time
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from tests import mutation_record  # noqa: E402

# name -> (modules to mutate, test files that exercise them). Only fast, in-process tests: a
# mutant is judged by the tests that call the mutated function (mutmut tracks which ones).
TARGETS = {
    "units": (["lss/units.py"], ["tests/test_units.py"]),
    "unit_factors": (["pipeline/unit_factors.py"], ["tests/test_pipeline_unit_factors.py"]),
    "io": (["pipeline/io.py"], ["tests/test_pipeline_io.py", "tests/test_pipeline_writers.py"]),
    "scoring": (
        ["pipeline/scoring.py"],
        ["tests/test_pipeline_scoring.py", "tests/test_pipeline_scorecard_files.py"],
    ),
    "configcheck": (
        ["pipeline/configcheck.py"],
        ["tests/test_config.py", "tests/test_bad_input.py"],
    ),
    "figures": (
        ["pipeline/figures.py"],
        ["tests/test_pipeline_io.py", "tests/test_pipeline_writers.py"],
    ),
    "latex": (
        ["pipeline/latex.py"],
        ["tests/test_pipeline_io.py", "tests/test_pipeline_writers.py"],
    ),
    "parallel": (
        ["pipeline/parallel.py"],
        ["tests/test_pipeline_parallel.py", "tests/test_pipeline_writers.py"],
    ),
    "loads": (["lss/loads.py"], ["tests/test_loads.py", "tests/test_solver_failures.py"]),
    "members": (
        ["lss/members.py", "lss/members_truss.py"],
        ["tests/test_members.py", "tests/test_solver_failures.py"],
    ),
    "meteoroids": (["lss/meteoroids.py"], ["tests/test_meteoroids.py"]),
    "foil_fit": (["lss/foil_fit.py"], ["tests/test_foil.py"]),
    "trade_montecarlo": (["lss/trade_montecarlo.py"], ["tests/test_trade.py"]),
    "imperfection_symbolic": (["lss/imperfection_symbolic.py"], ["tests/test_imperfection.py"]),
    "foil_fold": (["lss/foil_fold.py"], ["tests/test_foil.py", "tests/test_foil_fold_contract.py"]),
    "booms": (
        ["lss/booms.py"],
        ["tests/test_booms.py", "tests/test_booms_contract.py", "tests/test_solver_failures.py"],
    ),
    "booms_stability": (
        ["lss/booms_stability.py"],
        ["tests/test_booms.py", "tests/test_booms_stability_contract.py"],
    ),
    "phase_aperture": (
        ["lss/phase_aperture.py"],
        ["tests/test_phase.py", "tests/test_phase_contract.py"],
    ),
    "phase_array": (
        ["lss/phase_array.py"],
        ["tests/test_phase.py", "tests/test_phase_contract.py"],
    ),
    "phase_random": (
        ["lss/phase_random.py"],
        ["tests/test_phase.py", "tests/test_phase_contract.py"],
    ),
    "pointing": (
        ["lss/pointing.py"],
        ["tests/test_pointing.py", "tests/test_pointing_contract.py"],
    ),
    "pointing_dynamics": (
        ["lss/pointing_dynamics.py"],
        ["tests/test_pointing.py", "tests/test_pointing_contract.py"],
    ),
    "sizing": (["lss/sizing.py"], ["tests/test_sizing.py", "tests/test_sizing_contract.py"]),
    "imperfection": (
        ["lss/imperfection.py"],
        ["tests/test_imperfection.py", "tests/test_imperfection_contract.py"],
    ),
    "femodal": (
        ["lss/femodal.py"],
        [
            "tests/test_vibration.py",
            "tests/test_solver_failures.py",
            "tests/test_femodal_contract.py",
        ],
    ),
    "vibration": (
        ["lss/vibration.py"],
        [
            "tests/test_vibration.py",
            "tests/test_solver_failures.py",
            "tests/test_vibration_contract.py",
        ],
    ),
    "spin": (["lss/spin.py"], ["tests/test_spin.py", "tests/test_spin_contract.py"]),
    "spin_precession": (
        ["lss/spin_precession.py"],
        ["tests/test_spin.py", "tests/test_spin_precession_contract.py"],
    ),
}

# How mutmut runs the tests against each mutant (recorded with every result).
PYTEST_ARGS = ["-q", "-x", "-m", "not slow and not workflow", "-p", "no:randomly"]
STAGED_PACKAGES = ("lss", "pipeline", "studies", "presentation")
# Test files that take part in every run besides the target's own.
SHARED_TEST_FILES = ["tests/conftest.py"]

PYPROJECT = """\
[tool.pytest.ini_options]
markers = ["slow: end-to-end builds", "workflow: runs Snakemake in a copy of the project"]
addopts = "-p no:cacheprovider"

[tool.mutmut]
source_paths = ["lss", "pipeline"]
only_mutate = {sources}
pytest_add_cli_args_test_selection = {tests}
pytest_add_cli_args = {pytest_args}
also_copy = ["workflow", "config", "Snakefile", "studies", "presentation"]
"""


def module_name(path: str) -> str:
    """``lss/units.py`` -> ``lss.units``."""
    return path.removesuffix(".py").replace("/", ".")


def targeted_modules() -> list[str]:
    return sorted({module_name(path) for modules, _ in TARGETS.values() for path in modules})


def stage(name: str, workdir: Path) -> Path:
    modules, tests = TARGETS[name]
    where = workdir / name
    if where.exists():
        shutil.rmtree(where)
    where.mkdir(parents=True)
    # The library and the packages the tests import beside it (only the library is mutated).
    for package in STAGED_PACKAGES:
        shutil.copytree(ROOT / "workflow" / package, where / package)
    shutil.copytree(ROOT / "tests", where / "tests", ignore=shutil.ignore_patterns("__pycache__"))
    # Data the tests read through ROOT-relative paths; the library itself lives at the top.
    (where / "workflow").mkdir()
    shutil.copytree(ROOT / "workflow" / "resources", where / "workflow" / "resources")
    shutil.copytree(ROOT / "config", where / "config")
    shutil.copy2(ROOT / "Snakefile", where / "Snakefile")  # the stage list the tests read
    (where / "pyproject.toml").write_text(
        PYPROJECT.format(
            sources=json.dumps(modules),
            tests=json.dumps(tests),
            pytest_args=json.dumps(PYTEST_ARGS),
        )
    )
    return where


def _verdicts(where: Path) -> dict[str, str]:
    """mutmut's verdicts, mutant id -> status (``mutmut results`` prints ``id: status``)."""
    proc = subprocess.run(
        [sys.executable, "-m", "mutmut", "results", "--all", "true"],
        cwd=where,
        capture_output=True,
        text=True,
        check=True,
    )
    verdicts = {}
    for line in proc.stdout.splitlines():
        if ":" in line:
            mutant, status = (part.strip() for part in line.rsplit(":", 1))
            verdicts[mutant] = status
    return verdicts


_DIFFS = """
import json, sys
from mutmut.mutation.diff_apply import get_diff_for_mutant
print(json.dumps({name: get_diff_for_mutant(name) for name in sys.argv[1:]}))
"""


def _diffs(where: Path, mutant_ids: list[str]) -> dict[str, str]:
    """mutmut's diff of each named mutant against its function (``mutmut show``, in one process)."""
    if not mutant_ids:
        return {}
    proc = subprocess.run(
        [sys.executable, "-c", _DIFFS, *mutant_ids],
        cwd=where,
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(proc.stdout)


def record(name: str, where: Path, seconds: float, max_children: int) -> list[dict]:
    """Write docs/mutation/<module>.json for every module of the target from its staged run."""
    modules, tests = TARGETS[name]
    verdicts = _verdicts(where)
    unfinished = sorted(
        m
        for m, status in verdicts.items()
        if status in ("not checked", "check was interrupted by user")
    )
    if unfinished:
        raise SystemExit(f"{name}: {len(unfinished)} mutants were not checked; nothing recorded")
    not_killed = [m for m, status in verdicts.items() if status not in ("killed", "timeout")]
    diffs = _diffs(where, sorted(not_killed))
    # The test files as staged: the ones that judged the mutants.
    test_files = {path: (where / path).read_bytes() for path in [*tests, *SHARED_TEST_FILES]}
    date = datetime.now(UTC).strftime("%Y-%m-%d %H:%M")
    written = []
    for path in modules:
        module = module_name(path)
        source = (ROOT / "workflow" / path).read_bytes()
        if source != (where / path).read_bytes():
            raise SystemExit(f"{path} changed while its mutants ran; nothing recorded")
        mine = {m: status for m, status in verdicts.items() if m.startswith(module + ".")}
        text = source.decode("utf-8")
        located = {
            m: mutation_record.locate(m, mine[m], module, text, diffs.get(m, ""))
            for m in mine
            if m in diffs
        }
        result = mutation_record.build_record(
            module=module,
            target=name,
            source=source,
            tests=test_files,
            verdicts=mine,
            located=located,
            tool_version=metadata.version("mutmut"),
            test_command=["pytest", *PYTEST_ARGS, *tests],
            run_command=["python", "tests/mutation.py", name, "--max-children", str(max_children)],
            date=date,
            seconds=seconds,
        )
        out = ROOT / mutation_record.record_path(module)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(mutation_record.dumps(result), encoding="utf-8")
        written.append(result)
    return written


def run(name: str, workdir: Path, max_children: int) -> list[dict]:
    where = stage(name, workdir)
    started = time.monotonic()
    proc = subprocess.run(
        [sys.executable, "-m", "mutmut", "run", "--max-children", str(max_children)],
        cwd=where,
        capture_output=True,
        text=True,
        check=False,
    )
    (where / "mutmut-run.log").write_text(proc.stdout + proc.stderr)
    seconds = time.monotonic() - started
    if proc.returncode != 0:
        raise SystemExit(f"{name}: mutmut exited {proc.returncode}; see {where / 'mutmut-run.log'}")
    results = record(name, where, seconds, max_children)
    for result in results:
        rate = "n/a" if result["score"] is None else f"{100 * result['score']:.1f} %"
        print(
            f"{result['module']}: {result['killed']} killed of {result['total']} "
            f"({result['timeout']} timeouts) = {rate}; {result['seconds']} s; {where}"
        )
    return results


def write_table() -> None:
    text, _, _ = mutation_record.generate(ROOT, targeted_modules())
    (ROOT / mutation_record.TABLE).write_text(text, encoding="utf-8")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("targets", nargs="*", help=f"any of {', '.join(TARGETS)}")
    parser.add_argument("--all", action="store_true", help="run every target")
    parser.add_argument("--table", action="store_true", help="regenerate docs/mutation.md")
    parser.add_argument("--check", action="store_true", help="check the records and the table")
    parser.add_argument("--workdir", type=Path, default=ROOT / "results" / "mutation" / "staging")
    parser.add_argument("--max-children", type=int, default=1)
    args = parser.parse_args()
    if args.check:
        problems = mutation_record.check(ROOT, targeted_modules())
        for problem in problems:
            print(problem, file=sys.stderr)
        print("mutation record: " + ("FAILED" if problems else "ok"))
        return 1 if problems else 0
    if args.table:
        write_table()
        return 0
    names = list(TARGETS) if args.all else args.targets
    if not names:
        parser.error("name a target, pass --all, --table or --check")
    unknown = sorted(set(names) - set(TARGETS))
    if unknown:
        parser.error(f"unknown target(s) {unknown}; choose from {sorted(TARGETS)}")
    for name in names:
        run(name, args.workdir, args.max_children)
        write_table()
    return 0


if __name__ == "__main__":
    sys.exit(main())
