"""The Snakefile's fix to Snakemake's rate-limiter timer (workflow/pipeline/scheduling.py)."""

import threading

from snakemake.scheduling.job_scheduler import JobScheduler

from pipeline import scheduling


class _Scheduler:
    def __init__(self):
        self._open_jobs = threading.Semaphore(0)


def test_the_reevaluation_timer_is_a_daemon_that_wakes_the_scheduler():
    before = set(threading.enumerate())
    scheduler = _Scheduler()
    scheduling._daemon_reevaluation(scheduler, 0.01)
    timers = [t for t in set(threading.enumerate()) - before if isinstance(t, threading.Timer)]
    assert timers and all(t.daemon for t in timers)
    assert scheduler._open_jobs.acquire(timeout=5.0), "the timer never released the scheduler"


def test_snakemake_scheduler_is_patched():
    original = JobScheduler._schedule_reevalutation
    try:
        assert scheduling.quiet_rate_limiter_timer() is True
        assert JobScheduler._schedule_reevalutation is scheduling._daemon_reevaluation
    finally:
        JobScheduler._schedule_reevalutation = original
