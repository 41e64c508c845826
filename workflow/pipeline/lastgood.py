"""Keep the last good build readable: a copy of the report, its scorecard and the stages' tables.

Snakemake deletes a job's outputs when the job starts and again when it fails, so a failed
rebuild of a stage, of the scorecard or of the report leaves none of that stage's previous files
under ``results/``. Rule ``last_good`` runs once the report and the scorecard page are written
(every stage, the scorecard and the report then agree): the files go into a fresh directory
beside the previous copy, and the symbolic link ``results/last-good`` is switched to it in one
rename, so a reader sees either the whole previous set or the whole new one, never a mixture.

    python workflow/pipeline/lastgood.py results/last-good MANIFEST FILE...

Only what a reader of the results needs is copied (PDF, CSV, HTML, JSON and text files); paths
keep their place under ``results/``. MANIFEST lists the copy (sha256 and path, one a line). Run
as a script by the rule: it imports nothing of the pipeline package.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import sys
from pathlib import Path

KEPT_SUFFIXES = (".pdf", ".csv", ".html", ".json", ".txt")


def publish(link: str | Path, files: list[str | Path]) -> Path:
    """Copy ``files`` (paths under the link's parent directory) into a new directory and point
    ``link`` at it atomically; remove the copies it pointed to before. Returns the new copy."""
    link = Path(link)
    root = link.parent
    # two directories in turn: the one the link names is never written
    previous = os.readlink(link) if link.is_symlink() else ""
    target = root / f".{link.name}-{1 if previous.endswith('-0') else 0}"
    shutil.rmtree(target, ignore_errors=True)
    for name in sorted({str(f) for f in files}):
        source = Path(name)
        if source.suffix not in KEPT_SUFFIXES:
            continue
        destination = target / source.relative_to(root)
        destination.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, destination)
    target.mkdir(parents=True, exist_ok=True)
    temporary = root / f".{link.name}.link"
    temporary.unlink(missing_ok=True)
    temporary.symlink_to(target.name)
    if link.exists() and not link.is_symlink():
        shutil.rmtree(link)
    os.replace(temporary, link)
    for old in root.glob(f".{link.name}-*"):
        if old.name != target.name:
            shutil.rmtree(old, ignore_errors=True)
    return target


def write_manifest(copy: Path, path: str | Path) -> None:
    """sha256 and path of every file of ``copy``, sorted, written through a temporary file."""
    rows = [
        f"{hashlib.sha256(p.read_bytes()).hexdigest()}  {p.relative_to(copy).as_posix()}\n"
        for p in sorted(copy.rglob("*"))
        if p.is_file()
    ]
    path = Path(path)
    temporary = path.with_name(f".{path.name}.tmp")
    temporary.write_text("".join(rows))
    os.replace(temporary, path)


if __name__ == "__main__":
    write_manifest(publish(sys.argv[1], sys.argv[3:]), sys.argv[2])
