"""A build killed at random moments (one of them inside LaTeX) is completed by the next build,
and the artefacts then equal those of a clean, uninterrupted build."""

from __future__ import annotations

import os
import random
import re
import signal
import threading
import time
from pathlib import Path

import psutil
import pytest

from tests.workflow_util import (
    artefact_hashes,
    copy_project,
    is_temporary,
    make_build,
    snakemake,
)

RANDOM_KILLS = 5
SEED = 13
# Each kill lands a random time after the build has started its n-th job (n drawn from 1..3),
# so that it hits work in progress whatever the machine's load (start-up alone can take 10 s).
JOB_START = re.compile(r"^\s*(?:local)?rule (\w+):", re.MULTILINE)
AFTER_JOB_START_S = (0.0, 4.0)


class Build:
    """`make build` with its output drained by a thread, so that job starts can be watched."""

    def __init__(self, workdir: Path):
        self.proc = make_build(workdir)
        self.lines: list[str] = []
        self._reader = threading.Thread(target=self._drain, daemon=True)
        self._reader.start()

    def _drain(self):
        for line in self.proc.stdout:
            self.lines.append(line)

    def output(self) -> str:
        return "".join(self.lines)

    def jobs_started(self) -> list[str]:
        return JOB_START.findall(self.output())

    def wait(self, timeout: float) -> int:
        code = self.proc.wait(timeout=timeout)
        self._reader.join(timeout=30)
        return code


def _family(proc) -> list[psutil.Process]:
    try:
        root = psutil.Process(proc.pid)
        return [root, *root.children(recursive=True)]
    except psutil.NoSuchProcess:
        return []


def _kill(build: Build, sig) -> None:
    """Kill the build and everything it started (jobs included, wherever their session is)."""
    proc = build.proc
    family = _family(proc)
    try:
        os.killpg(proc.pid, sig)
    except ProcessLookupError:
        pass
    if sig != signal.SIGKILL:
        time.sleep(3.0)  # a polite signal: give Snakemake its chance to clean up
    for member in family:
        try:
            member.send_signal(signal.SIGKILL)
        except psutil.NoSuchProcess:
            pass
    build.wait(timeout=60)


def _latex_running(proc, workdir: Path) -> bool:
    """pdflatex typesetting the report (not dumping its preamble: `report_format`, `-ini`)."""
    for member in _family(proc):
        try:
            if (
                member.name().startswith("pdflatex")
                and "-ini" not in member.cmdline()
                and Path(member.cwd()) == workdir
            ):
                return True
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            continue
    return False


def _stage_files(workdir: Path) -> set[str]:
    results = workdir / "results"
    if not results.exists():
        return set()
    return {p.relative_to(results).as_posix() for p in results.rglob("*") if p.is_file()}


@pytest.mark.slow
def test_killed_builds_complete_to_the_clean_artefacts(tmp_path):
    clean = copy_project(tmp_path / "clean")
    work = copy_project(tmp_path / "interrupted").resolve()
    snakemake(clean, cores=1)
    expected = artefact_hashes(clean)

    rng = random.Random(SEED)
    kills = []
    for round_ in range(RANDOM_KILLS):
        build = Build(work)
        nth, delay = rng.randint(1, 3), rng.uniform(*AFTER_JOB_START_S)
        deadline = time.monotonic() + 600
        while len(build.jobs_started()) < nth and build.proc.poll() is None:
            assert time.monotonic() < deadline, "no job started"
            time.sleep(0.05)
        time.sleep(delay)
        if build.proc.poll() is not None:
            build.wait(timeout=60)
            pytest.fail(f"build {round_} ended before its kill:\n{build.output()[-3000:]}")
        # Hard kills mostly (power loss, OOM, CI timeout); one polite interrupt (Ctrl-C).
        sig = signal.SIGINT if round_ == 2 else signal.SIGKILL
        running = build.jobs_started()[-1]
        _kill(build, sig)
        kills.append(f"{signal.Signals(sig).name} {delay:.1f} s into job {nth} ({running})")

    # One more kill while pdflatex is writing the report.
    build = Build(work)
    deadline = time.monotonic() + 900
    while not _latex_running(build.proc, work):
        assert build.proc.poll() is None, (
            f"the build ended without LaTeX:\n{build.output()[-3000:]}"
        )
        assert time.monotonic() < deadline, "LaTeX never started"
        time.sleep(0.05)
    # a pass over the report takes about a second, and a design change needs one pass: kill
    # well inside it
    time.sleep(rng.uniform(0.05, 0.4))
    assert _latex_running(build.proc, work), "LaTeX finished before its kill"
    _kill(build, signal.SIGKILL)
    kills.append("SIGKILL during pdflatex")
    assert not (work / "results" / "report" / "report.pdf").exists()

    build = Build(work)
    code = build.wait(timeout=1800)
    assert code == 0, f"the resumed build failed after {kills}:\n{build.output()[-4000:]}"

    got = artefact_hashes(work)
    assert got.keys() == expected.keys(), (
        f"after {kills}: missing {sorted(expected.keys() - got.keys())}, "
        f"extra {sorted(got.keys() - expected.keys())}"
    )
    differing = sorted(k for k in expected if expected[k] != got[k])
    assert not differing, f"after {kills} these artefacts differ: {differing}"
    # Killed writers may leave their hidden temporary files; none may pose as an artefact.
    leftovers = sorted(f for f in _stage_files(work) if is_temporary(f))
    assert all(Path(f).name.startswith(".") or f.endswith(".pdf.tmp") for f in leftovers)
    # And the next build has nothing left to do.
    build = Build(work)
    assert build.wait(timeout=600) == 0
    assert "Nothing to be done" in build.output(), build.output()[-2000:]
