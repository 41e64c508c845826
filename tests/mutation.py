"""Mutation testing of the library with mutmut, one module at a time.

mutmut derives a module's import name from its path below the project root, while our code is
imported as ``lss.*`` and ``pipeline.*`` from ``workflow/``. So each run works in a staging copy
laid out the way mutmut expects (``lss/``, ``pipeline/``, ``tests/``, with the data files the
tests read), mutates the chosen modules, runs the chosen fast tests against every mutant and
writes the counts to ``results/mutation/<name>.json``.

    python tests/mutation.py units            # one target (see TARGETS)
    python tests/mutation.py --all            # every target, one after the other

Survivors are listed with ``mutmut results`` inside the staging directory (printed at the end).
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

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

PYPROJECT = """\
[tool.pytest.ini_options]
markers = ["slow: end-to-end builds", "workflow: runs Snakemake in a copy of the project"]
addopts = "-p no:cacheprovider"

[tool.mutmut]
source_paths = ["lss", "pipeline"]
only_mutate = {sources}
pytest_add_cli_args_test_selection = {tests}
pytest_add_cli_args = ["-q", "-x", "-m", "not slow and not workflow", "-p", "no:randomly"]
also_copy = ["workflow", "config", "Snakefile"]
"""


def stage(name: str, workdir: Path) -> Path:
    modules, tests = TARGETS[name]
    where = workdir / name
    if where.exists():
        shutil.rmtree(where)
    where.mkdir(parents=True)
    for package in ("lss", "pipeline"):
        shutil.copytree(ROOT / "workflow" / package, where / package)
    shutil.copytree(ROOT / "tests", where / "tests", ignore=shutil.ignore_patterns("__pycache__"))
    # Data the tests read through ROOT-relative paths; the library itself lives at the top.
    (where / "workflow").mkdir()
    shutil.copytree(ROOT / "workflow" / "resources", where / "workflow" / "resources")
    shutil.copytree(ROOT / "config", where / "config")
    shutil.copy2(ROOT / "Snakefile", where / "Snakefile")  # the stage list the tests read
    (where / "pyproject.toml").write_text(
        PYPROJECT.format(sources=json.dumps(modules), tests=json.dumps(tests))
    )
    return where


def _counts(where: Path) -> dict:
    """Read mutmut's verdicts (one line per mutant: `name: status`)."""
    out = subprocess.run(
        [sys.executable, "-m", "mutmut", "results", "--all", "true"],
        cwd=where,
        capture_output=True,
        text=True,
        check=False,
    ).stdout
    counts: dict[str, int] = {}
    survivors = []
    for line in out.splitlines():
        if ":" not in line:
            continue
        mutant, status = (part.strip() for part in line.rsplit(":", 1))
        counts[status] = counts.get(status, 0) + 1
        if status in ("survived", "no tests", "suspicious"):
            survivors.append(mutant)
    return {"counts": counts, "survivors": sorted(survivors)}


def run(name: str, workdir: Path, max_children: int) -> dict:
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
    found = _counts(where)
    counts = found["counts"]
    # mutmut's verdicts: a mutant is killed when a test failed (or hung, or crashed); survivors
    # and mutants that no test reaches both count against the score.
    killed = sum(
        counts.get(k, 0) for k in ("killed", "timeout", "segfault", "caught by type check")
    )
    judged = killed + sum(counts.get(k, 0) for k in ("survived", "no tests", "suspicious"))
    report = {
        "target": name,
        "modules": TARGETS[name][0],
        "tests": TARGETS[name][1],
        "counts": counts,
        "killed": killed,
        "judged": judged,
        "kill_rate": round(killed / judged, 4) if judged else None,
        "survivors": found["survivors"],
        "seconds": round(time.monotonic() - started, 1),
        "mutmut_exit": proc.returncode,
        "staging": str(where),
    }
    out = ROOT / "results" / "mutation" / f"{name}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(report, indent=2, sort_keys=True) + "\n")
    rate = "n/a" if report["kill_rate"] is None else f"{100 * report['kill_rate']:.1f} %"
    print(f"{name}: {killed}/{judged} killed ({rate}), {counts}; {report['seconds']} s; {where}")
    return report


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("targets", nargs="*", help=f"any of {', '.join(TARGETS)}")
    parser.add_argument("--all", action="store_true", help="run every target")
    parser.add_argument("--workdir", type=Path, default=ROOT / "results" / "mutation" / "staging")
    parser.add_argument("--max-children", type=int, default=2)
    args = parser.parse_args()
    names = list(TARGETS) if args.all else args.targets
    if not names:
        parser.error("name a target or pass --all")
    unknown = sorted(set(names) - set(TARGETS))
    if unknown:
        parser.error(f"unknown target(s) {unknown}; choose from {sorted(TARGETS)}")
    for name in names:
        run(name, args.workdir, args.max_children)
    return 0


if __name__ == "__main__":
    sys.exit(main())
