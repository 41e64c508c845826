"""Run Snakemake on a throw-away copy of the project, and read what a dry-run would re-run."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
IGNORED = shutil.ignore_patterns(
    ".git",
    ".venv",
    "results",
    ".snakemake",
    "ci-artifacts",
    "__pycache__",
    ".pytest_cache",
    ".ruff_cache",
    ".hypothesis",
    "bench",
)


def copy_project(dest: Path) -> Path:
    shutil.copytree(ROOT, dest, ignore=IGNORED, symlinks=True)
    return dest


def clean_clone(dest: Path) -> Path | None:
    """A fresh git clone of the commit checked out here (what CI builds), or None without git."""
    head = subprocess.run(
        ["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True, check=False
    )
    if head.returncode != 0:
        return None
    sha = head.stdout.strip()
    subprocess.run(["git", "clone", "--quiet", "--no-checkout", str(ROOT), str(dest)], check=True)
    subprocess.run(["git", "-C", str(dest), "checkout", "--quiet", sha], check=True)
    return dest


def override_args(path) -> list[str]:
    """Snakemake's arguments for an override file: named through ``--config override=PATH`` and
    read by the project's loader (a ``--configfile`` is refused: Snakemake's loader runs YAML
    templates)."""
    return ["--config", f"override={path}"]


def snakemake(
    workdir: Path, *args: str, check: bool = True, cores: int = 2, env: dict | None = None
) -> subprocess.CompletedProcess:
    """Run Snakemake in ``workdir``; ``env`` adds to (or overrides) this process's environment."""
    cmd = [sys.executable, "-m", "snakemake", "--cores", str(cores)]
    environment = None if env is None else {**os.environ, **env}
    proc = subprocess.run(
        [*cmd, *args], cwd=workdir, capture_output=True, text=True, env=environment
    )
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


_JOB = re.compile(r"^\s*(?:local)?rule (\w+):", re.MULTILINE)


def planned_rules(workdir: Path, *args: str) -> set[str]:
    """Rules that a dry-run would execute (from its job listing), excluding the target `all`."""
    proc = snakemake(workdir, "-n", *args)
    text = proc.stdout + proc.stderr
    return set(_JOB.findall(text)) - {"all"}


def load_config(workdir: Path) -> dict:
    with open(workdir / "config" / "config.yaml", encoding="utf-8") as handle:
        return yaml.safe_load(handle)


def write_config(workdir: Path, config: dict, name: str = "override.yaml") -> Path:
    path = workdir / name
    path.write_text(yaml.safe_dump(config, sort_keys=False))
    return path


def stages() -> list[str]:
    """The STAGES list of the Snakefile, read without running it."""
    text = (ROOT / "Snakefile").read_text()
    block = re.search(r"^STAGES = \[(.*?)\]", text, re.DOTALL | re.MULTILINE).group(1)
    return re.findall(r'"(\w+)"', block)


def stage_rules(stage: str) -> set[str]:
    text = (ROOT / "workflow" / "rules" / f"{stage}.smk").read_text()
    return set(re.findall(r"^rule (\w+):", text, re.MULTILINE))


# Files that legitimately differ between builds: logs, timings, LaTeX's working files; and the
# copy of the last good build (pipeline/lastgood.py), whose directory alternates between builds.
VOLATILE_DIRS = ("logs", "benchmarks", "report/build", "report/format", "last-good", ".last-good")


def make_build(workdir: Path, cores: int = 1, **popen) -> subprocess.Popen:
    """Start `make build` (the report build with stale-lock and incomplete-job recovery) in its
    own process group, with this interpreter's virtual environment."""
    cmd = ["make", "--no-print-directory", "-C", str(workdir), "build"]
    cmd += [f"BIN={Path(sys.executable).parent}", f"CORES={cores}"]
    return subprocess.Popen(
        cmd,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,
        **popen,
    )


def is_temporary(rel: str) -> bool:
    """A writer's temporary file, left by a killed job: ``.name.XXXX.tmp`` (text writers),
    ``.name.tmp.pdf`` (figures) or ``report.pdf.tmp`` (the report rule)."""
    name = rel.rsplit("/", 1)[-1]
    return name.endswith(".tmp") or (name.startswith(".") and ".tmp" in name)


def artefact_hashes(workdir: Path) -> dict[str, str]:
    """sha256 of every artefact under results/, by relative path."""
    import hashlib

    results = workdir / "results"
    hashes = {}
    for path in sorted(results.rglob("*")):
        rel = path.relative_to(results).as_posix()
        if path.is_file() and not rel.startswith(VOLATILE_DIRS) and not is_temporary(rel):
            hashes[rel] = hashlib.sha256(path.read_bytes()).hexdigest()
    return hashes
