"""A fix to how Snakemake's scheduler waits, applied from the Snakefile (Snakemake 9.27)."""

from __future__ import annotations

import threading


def _daemon_reevaluation(scheduler, delay: float) -> None:
    # As JobScheduler._schedule_reevalutation, but the timer does not keep the process alive.
    timer = threading.Timer(delay, scheduler._open_jobs.release)
    timer.daemon = True
    timer.start()


def quiet_rate_limiter_timer() -> bool:
    """Make the scheduler's re-evaluation timer a daemon thread; False if Snakemake has none.

    After each scheduling pass the rate limiter (``--max-jobs-per-timespan``, default 100/1s)
    starts a ``threading.Timer`` that wakes the scheduler once the timespan has passed. The timer
    is not a daemon, so a finished build waits for the last one (up to 1 s) before it exits;
    ``100/0s`` avoids that but turns the timer into a busy loop (some 8000 passes, each a thread
    and a stat of every input, in a 75 s build). A daemon timer keeps the default timespan and
    lets the process exit as soon as the work is done.
    """
    try:
        from snakemake.scheduling.job_scheduler import JobScheduler
    except ImportError:
        return False
    if not hasattr(JobScheduler, "_schedule_reevalutation"):
        return False
    JobScheduler._schedule_reevalutation = _daemon_reevaluation
    return True
