"""Fixes to Snakemake's own overheads, applied from the Snakefile (Snakemake 9.27).

Each replaces a private Snakemake method, so each must leave the build's artefacts as they are
without it (a slow test builds with every fix off and compares the bytes) and must still save
what its docstring says (``bench/patches.py`` measures each one off; ``docs/speed.md``).
``LSS_SNAKEMAKE_PATCHES`` chooses them: unset or ``all`` applies every one, ``none`` none, or a
comma-separated list of the names in :data:`PATCHES`.
"""

from __future__ import annotations

import os
import sys
import threading

PATCHES = ("daemon-timer", "params-without-pandas", "script-params-without-imports")


def wanted(name: str) -> bool:
    """Whether ``LSS_SNAKEMAKE_PATCHES`` asks for the fix ``name`` (one of :data:`PATCHES`)."""
    if name not in PATCHES:
        raise ValueError(f"unknown Snakemake fix {name!r}; known: {', '.join(PATCHES)}")
    choice = os.environ.get("LSS_SNAKEMAKE_PATCHES", "all").strip()
    if choice == "all":
        return True
    if choice == "none":
        return False
    names = {part.strip() for part in choice.split(",") if part.strip()}
    unknown = sorted(names - set(PATCHES))
    if unknown:
        raise ValueError(
            f"LSS_SNAKEMAKE_PATCHES names unknown fixes {unknown}; "
            f"use all, none or a list of {', '.join(PATCHES)}"
        )
    return name in names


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
    if not wanted("daemon-timer"):
        return False
    try:
        from snakemake.scheduling.job_scheduler import JobScheduler
    except ImportError:
        return False
    if not hasattr(JobScheduler, "_schedule_reevalutation"):
        return False
    JobScheduler._schedule_reevalutation = _daemon_reevaluation
    return True


def _params_serializer(persistence):
    # A parameter can only be a pandas object if pandas is loaded in this process.
    if "pandas" in sys.modules:
        return persistence._serialize_param_pandas
    return persistence._serialize_param_builtin


def params_check_without_pandas() -> bool:
    """Let Snakemake compare rule params without importing pandas; False if it has no such hook.

    To record and compare ``params:`` Snakemake serialises each value, and picks a serialiser
    that imports pandas (0.23 s of every start, no-op builds included) whenever pandas is
    installed, so as to hash DataFrames. The Snakefile never loads pandas: when it is not loaded
    no parameter can be a DataFrame, and the built-in serialiser gives the same records.
    """
    if not wanted("params-without-pandas"):
        return False
    try:
        from snakemake.persistence import PersistenceBase
    except ImportError:
        return False
    if not all(
        hasattr(PersistenceBase, name)
        for name in ("_serialize_param", "_serialize_param_builtin", "_serialize_param_pandas")
    ):
        return False
    PersistenceBase._serialize_param = property(_params_serializer)
    return True


def _store_params_without_imports(original, params_class):
    def store(self, params):
        # A parameter can only be a DataFrame if pandas or polars is loaded here.
        if "pandas" in sys.modules or "polars" in sys.modules:
            return original(self, params)
        numpy = sys.modules.get("numpy")
        self._params_store = params_class(toclone=list(params))
        self._params_types = {}
        for i, value in enumerate(params):
            if numpy is not None and isinstance(value, numpy.ndarray):
                self._params_store[i] = value.tolist()
                self._params_types[i] = "np.ndarray"
        self._params_store._take_names(params._get_names())
        return None

    store.original = original
    return store


def script_params_without_imports() -> bool:
    """Let Snakemake pickle a script job's params without importing pandas; False if it cannot.

    Before it starts a ``script:`` job, Snakemake imports pandas and polars (0.25 s in the
    scheduler's process, on the way to the first script job of every build) to convert any
    DataFrame among the params. When neither is loaded no parameter can be one; arrays are
    converted as Snakemake does (numpy is loaded: Snakemake's config reader imports it).
    """
    if not wanted("script-params-without-imports"):
        return False
    try:
        from snakemake.iocontainers import Params, Snakemake
    except ImportError:
        return False
    current = Snakemake.__dict__.get("_safely_store_params")
    if current is None:
        return False
    if not hasattr(current, "original"):
        Snakemake._safely_store_params = _store_params_without_imports(current, Params)
    return True
