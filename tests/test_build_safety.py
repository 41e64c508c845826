"""A failed build leaves the last good one readable; a second build never breaks the lock of a
live one."""

from __future__ import annotations

import os
import subprocess
import sys
import time

import pytest

from pipeline import buildlock, lastgood
from tests.workflow_util import ROOT, copy_project, make_build, snakemake

# --- the last good build ------------------------------------------------------------------------


def _files(root, texts: dict[str, str]):
    for rel, text in texts.items():
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_text(text)
    return [root / rel for rel in texts]


def test_publish_copies_the_readable_files_and_switches_the_link(tmp_path):
    results = tmp_path / "results"
    first = _files(
        results,
        {
            "report/report.pdf": "pdf 1",
            "scorecard.csv": "score 1",
            "sizing/table.csv": "table 1",
            "report/scorecard.html": "html 1",
            "sizing/macros.tex": "not kept",
        },
    )
    link = results / "last-good"
    made = lastgood.publish(link, first)
    lastgood.write_manifest(made, results / "manifest.txt")
    manifest = (results / "manifest.txt").read_text().splitlines()
    assert [row.split("  ")[1] for row in manifest] == [
        "report/report.pdf",
        "report/scorecard.html",
        "scorecard.csv",
        "sizing/table.csv",
    ]
    assert link.is_symlink() and link.resolve() == made.resolve()
    assert (link / "report/report.pdf").read_text() == "pdf 1"
    assert (link / "sizing/table.csv").read_text() == "table 1"
    assert (link / "report/scorecard.html").read_text() == "html 1"
    assert not (link / "sizing/macros.tex").exists()

    # the next good build: a new directory, the link moved, the old copy gone
    second = _files(results, {"report/report.pdf": "pdf 2", "scorecard.csv": "score 2"})
    again = lastgood.publish(link, second)
    assert again != made and not made.exists()
    assert (link / "report/report.pdf").read_text() == "pdf 2"
    assert not (link / "sizing/table.csv").exists()  # the copy is the new build's, whole
    # deleting the build's own outputs (what Snakemake does to a failed job) leaves the copy
    for path in second:
        path.unlink()
    assert (link / "scorecard.csv").read_text() == "score 2"


def test_publish_replaces_a_plain_directory_left_in_the_way(tmp_path):
    results = tmp_path / "results"
    (results / "last-good").mkdir(parents=True)
    (results / "last-good" / "stale.csv").write_text("x")
    files = _files(results, {"scorecard.csv": "score"})
    lastgood.publish(results / "last-good", files)
    assert (results / "last-good").is_symlink()
    assert (results / "last-good" / "scorecard.csv").read_text() == "score"


@pytest.mark.slow
@pytest.mark.workflow
def test_a_failed_report_build_leaves_the_last_good_report_readable(tmp_path):
    """A full build, then a report that cannot compile: Snakemake deletes report.pdf, the copy
    under results/last-good/ stays, byte for byte."""
    work = copy_project(tmp_path / "project")
    snakemake(work, cores=2)
    good = work / "results" / "last-good"
    kept = {
        rel: (good / rel).read_bytes()
        for rel in ("report/report.pdf", "scorecard.csv", "ledger.csv", "sizing/reproduced.csv")
    }
    assert kept["report/report.pdf"] == (work / "results/report/report.pdf").read_bytes()
    section = work / "paper" / "sections" / "sizing.tex"
    section.write_text(section.read_text() + "\n\\undefinedcommandthatstopslatex\n")
    proc = snakemake(work, check=False)
    assert proc.returncode != 0, "the broken report built"
    assert not (work / "results/report/report.pdf").exists()
    for rel, data in kept.items():
        assert (good / rel).read_bytes() == data, f"{rel} of the last good build changed"


# --- the lock of a live build -------------------------------------------------------------------


@pytest.fixture
def fake_snakemake(tmp_path):
    """A process that looks like a Snakemake build (``python .../snakemake``) in ``tmp_path``."""
    script = tmp_path / "snakemake"
    script.write_text("import time\ntime.sleep(60)\n")
    proc = subprocess.Popen([sys.executable, str(script)], cwd=tmp_path)
    time.sleep(0.2)
    yield proc
    proc.kill()
    proc.wait()


def test_a_live_snakemake_is_found_by_its_working_directory(tmp_path, fake_snakemake):
    found = buildlock.live_snakemake(tmp_path)
    assert [pid for pid, _ in found] == [fake_snakemake.pid]
    assert buildlock.live_snakemake(tmp_path / "..") == []
    fake_snakemake.kill()
    fake_snakemake.wait()
    assert buildlock.live_snakemake(tmp_path) == []


@pytest.mark.parametrize(
    ("argv", "expected"),
    [
        (["/x/.venv/bin/python", "/x/.venv/bin/snakemake", "--cores", "2"], True),
        (["snakemake", "-n"], True),
        (["python3", "-m", "snakemake", "--cores", "1"], True),
        (["/bin/bash", "-c", "snakemake --unlock && snakemake"], False),
        (["python", "/x/.snakemake/scripts/tmpab.sizing.py"], False),
        (["make", "report"], False),
    ],
)
def test_what_counts_as_a_snakemake_process(argv, expected):
    assert buildlock._is_snakemake(argv) is expected


@pytest.mark.workflow
def test_make_leaves_the_lock_of_a_live_build_alone(tmp_path):
    """A bare snakemake runs (stood in for by a process of that name): make build stops at once,
    naming it, and the Snakemake lock is still there."""
    work = copy_project(tmp_path / "project")
    locks = work / ".snakemake" / "locks"
    locks.mkdir(parents=True)
    (locks / "0.input.lock").write_text("the live build's files\n")
    script = work / "snakemake"
    script.write_text("import time\ntime.sleep(60)\n")
    live = subprocess.Popen([sys.executable, str(script)], cwd=work)
    try:
        time.sleep(0.2)
        build = make_build(work)
        out, _ = build.communicate(timeout=60)
    finally:
        live.kill()
        live.wait()
    assert build.returncode != 0, out
    assert f"another Snakemake build runs in {work}" in out and f"pid {live.pid}" in out, out
    assert (locks / "0.input.lock").exists(), "the live build's lock was removed"
    assert not (work / "results").exists(), "a build started beside the live one"


def test_the_makefile_checks_for_a_live_build_before_unlocking():
    text = (ROOT / "Makefile").read_text()
    recipe = text[text.index("RESUMING_BUILD :=") :]
    assert recipe.index("buildlock.py") < recipe.index("--unlock")
    assert os.path.exists(ROOT / "workflow" / "pipeline" / "buildlock.py")
