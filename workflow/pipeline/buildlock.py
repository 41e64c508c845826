"""Is a Snakemake build running in this directory? Decides whether its lock may be removed.

Snakemake's directory lock (``.snakemake/locks``) names the files a build writes, not the
process that holds it: a lock left by a build that was killed looks the same as the lock of a
build still running. ``make report`` removed it whenever it held its own flock, which broke a
bare ``snakemake`` started beside it. This script looks for a live Snakemake process whose
working directory is this one (on Linux, through ``/proc``):

    python workflow/pipeline/buildlock.py [DIR]

exits 0 when none runs (a lock found is stale, and the Makefile removes it), and 3, naming the
process, when one does (the Makefile then stops without touching the lock). The processes of
this script's own ancestors are not counted. Run as a script: it imports nothing of the
pipeline package.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

LIVE_BUILD_EXIT = 3


def _is_snakemake(argv: list[str]) -> bool:
    """``snakemake ...``, ``python .../bin/snakemake ...`` or ``python -m snakemake ...``."""
    for index, arg in enumerate(argv[:3]):
        if os.path.basename(arg) == "snakemake":
            return True
        if arg == "-m" and argv[index + 1 : index + 2] == ["snakemake"]:
            return True
    return False


def _ancestors() -> set[int]:
    pids, pid = set(), os.getpid()
    while pid > 1:
        pids.add(pid)
        try:
            stat = Path(f"/proc/{pid}/stat").read_text()
        except OSError:
            break
        pid = int(stat.rsplit(")", 1)[1].split()[1])
    return pids


def live_snakemake(directory: str | Path = ".") -> list[tuple[int, str]]:
    """(pid, command line) of every Snakemake process working in ``directory``."""
    here = Path(directory).resolve()
    own = _ancestors()
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit() or int(entry.name) in own:
            continue
        try:
            argv = (entry / "cmdline").read_bytes().decode(errors="replace").split("\0")
            if not _is_snakemake([a for a in argv if a]):
                continue
            if Path(os.readlink(entry / "cwd")).resolve() != here:
                continue
        except OSError:  # gone meanwhile, or another user's
            continue
        found.append((int(entry.name), " ".join(a for a in argv if a)))
    return sorted(found)


def main(directory: str = ".") -> int:
    live = live_snakemake(directory)
    if not live:
        return 0
    pid, command = live[0]
    print(
        f"another Snakemake build runs in {Path(directory).resolve()} (pid {pid}: {command}); "
        "its lock is left alone. Wait for it to finish, or stop it, then run make again.",
        file=sys.stderr,
    )
    return LIVE_BUILD_EXIT


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:2]))
