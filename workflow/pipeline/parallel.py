"""Independent pieces of one job, run side by side on the CPUs that are free.

A rebuild after one changed parameter often runs a single stage job while the machine's other
CPUs wait; a cold build keeps them all busy with other jobs. :func:`run_side_by_side` forks
workers only for CPUs that are idle when it is called, so the first gets faster and the second
does not queue more processes than there are CPUs. The work is the same either way, in the same
process image, so the results are too (the tests check byte-identical files).
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

# The tasks of the current call, which forked workers inherit (closures do not pickle).
_tasks: Sequence[Callable[[], object]] = ()


def workers_available() -> int:
    """The CPUs this process may run on (a cluster job's allocation, not the node's)."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else 1


def workers_idle(loadavg: str = "/proc/loadavg") -> int:
    """Of those CPUs, how many are free now: more workers than that only queue behind the
    other jobs of a build (measured: the cold build 1 s slower), and forking costs CPU."""
    try:
        running = int(Path(loadavg).read_text().split()[3].split("/")[0])
    except (OSError, ValueError, IndexError):
        return 1
    # the count includes this process, which is running as it reads it
    return max(1, min(workers_available(), workers_available() - (running - 1)))


def worker_count(tasks: int, workers: int | None = None) -> int:
    """``workers`` if given, else ``LSS_WORKERS`` if set, else :func:`workers_idle`; never
    more than there are tasks."""
    workers = workers or int(os.environ.get("LSS_WORKERS", "0")) or workers_idle()
    return max(1, min(tasks, workers))


def _run(index: int):
    return _tasks[index]()


def run_side_by_side(
    tasks: Sequence[tuple[str, Callable[[], object]]], workers: int | None = None
) -> list:
    """Call each ``(name, function)``'s function; return the results in order.

    Up to :func:`worker_count` forked processes share the calls (results come back pickled);
    with one they run here, in turn. A failure raises RuntimeError naming the task.
    """
    global _tasks
    count = worker_count(len(tasks), workers)
    if count <= 1:
        results = []
        for name, function in tasks:
            try:
                results.append(function())
            except Exception as error:
                raise RuntimeError(f"{name} failed: {error}") from error
        return results
    _tasks = [function for _, function in tasks]
    try:
        with ProcessPoolExecutor(count, mp_context=multiprocessing.get_context("fork")) as pool:
            futures = [pool.submit(_run, i) for i in range(len(tasks))]
            results = []
            for (name, _), future in zip(tasks, futures, strict=True):
                if (error := future.exception()) is not None:
                    raise RuntimeError(f"{name} failed: {error}") from error
                results.append(future.result())
            return results
    finally:
        _tasks = ()
