"""The Snakefile's fixes to Snakemake's overheads (workflow/pipeline/scheduling.py)."""

import subprocess
import sys
import threading

import pytest
from snakemake.scheduling.job_scheduler import JobScheduler

from pipeline import scheduling
from tests.workflow_util import ROOT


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


def test_params_are_serialised_alike_with_or_without_the_pandas_hook(monkeypatch):
    import sys

    from snakemake.persistence import PersistenceBase

    original = PersistenceBase.__dict__["_serialize_param"]
    try:
        assert scheduling.params_check_without_pandas() is True

        class Probe:  # PersistenceBase is abstract; its serialisers use no state
            _serialize_param = PersistenceBase._serialize_param
            _serialize_param_builtin = PersistenceBase._serialize_param_builtin
            _serialize_param_pandas = PersistenceBase._serialize_param_pandas

        persistence = Probe()
        value = {"a": [1.0, 2.5], "b": "text", "c": (1, None)}
        monkeypatch.delitem(sys.modules, "pandas", raising=False)
        serialise = persistence._serialize_param
        assert serialise == persistence._serialize_param_builtin
        assert serialise(value) == persistence._serialize_param_pandas(value) == repr(value)
        monkeypatch.undo()
        import pandas as pd

        frame = pd.DataFrame({"x": [1, 2]})
        # With pandas loaded, a DataFrame parameter is hashed as Snakemake does itself.
        assert persistence._serialize_param == persistence._serialize_param_pandas
        assert persistence._serialize_param(frame) != repr(frame)
    finally:
        PersistenceBase._serialize_param = original


def test_the_snakefile_does_not_load_pandas(tmp_path):
    """Else the hook above saves nothing: a dry run's import log must not name pandas."""
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    proc = subprocess.run(
        [sys.executable, "-X", "importtime", "-m", "snakemake", "-n", "--cores", "1", "-q"],
        cwd=root,
        capture_output=True,
        text=True,
        env={**__import__("os").environ, "LSS_PINT_CACHE": str(tmp_path / "pint")},
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    imported = {line.rsplit("|", 1)[-1].strip() for line in proc.stderr.splitlines()}
    assert "snakemake.api" in imported
    assert not {name for name in imported if name.split(".")[0] == "pandas"}


def _stored(store, params):
    from snakemake.iocontainers import Snakemake

    holder = Snakemake.__new__(Snakemake)
    store(holder, params)
    return list(holder._params_store), holder._params_types, list(holder._params_store._get_names())


def test_script_params_are_stored_alike_without_importing_pandas(monkeypatch):
    import sys

    import numpy as np
    from snakemake.iocontainers import Params, Snakemake

    original = Snakemake.__dict__["_safely_store_params"]
    try:
        assert scheduling.script_params_without_imports() is True
        patched = Snakemake.__dict__["_safely_store_params"]
        assert patched is not original and patched.original is original
        assert scheduling.script_params_without_imports() is True  # applied once only
        assert Snakemake.__dict__["_safely_store_params"] is patched

        params = Params(fromdict={"cfg": {"a": 1.5, "b": [1, 2]}, "grid": np.arange(3.0)})
        expected = _stored(original, params)  # pandas is loaded in this process
        assert expected[1] == {1: "np.ndarray"}
        monkeypatch.delitem(sys.modules, "pandas", raising=False)
        monkeypatch.delitem(sys.modules, "polars", raising=False)
        assert _stored(patched, params) == expected
        assert "pandas" not in sys.modules, "the patched store imported pandas"
        monkeypatch.undo()
        # With pandas loaded, Snakemake's own conversion runs (a DataFrame becomes a dict).
        import pandas as pd

        frame = Params(fromdict={"table": pd.DataFrame({"x": [1, 2]})})
        assert _stored(patched, frame)[1] == {0: "pd.DataFrame"}
    finally:
        Snakemake._safely_store_params = original


def test_a_process_that_imported_pipeline_ends_with_its_objects_frozen(tmp_path):
    """The final garbage collection of a job skips what the imports made: the freeze runs at
    exit, after exit handlers registered later, and everything the process wrote is intact."""
    script = tmp_path / "job.py"
    out = tmp_path / "out.txt"
    script.write_text(
        "import atexit, gc, sys\n"
        # registered before pipeline's handler, so it runs after it (handlers run last first)
        f"atexit.register(lambda: open({str(out)!r}, 'w').write(str(gc.get_freeze_count())))\n"
        f"sys.path.insert(0, {str(ROOT / 'workflow')!r})\n"
        "import pipeline\n"
        "frozen_while_running = gc.get_freeze_count()\n"
        "assert frozen_while_running == 0, frozen_while_running\n"
    )
    subprocess.run([sys.executable, str(script)], check=True)
    assert int(out.read_text()) > 1000


@pytest.mark.parametrize(
    ("choice", "expected"),
    [
        (None, set(scheduling.PATCHES)),
        ("all", set(scheduling.PATCHES)),
        ("none", set()),
        ("daemon-timer", {"daemon-timer"}),
        (" params-without-pandas , daemon-timer ", {"params-without-pandas", "daemon-timer"}),
    ],
)
def test_the_environment_chooses_the_fixes(monkeypatch, choice, expected):
    if choice is None:
        monkeypatch.delenv("LSS_SNAKEMAKE_PATCHES", raising=False)
    else:
        monkeypatch.setenv("LSS_SNAKEMAKE_PATCHES", choice)
    assert {name for name in scheduling.PATCHES if scheduling.wanted(name)} == expected


def test_an_unknown_fix_is_refused(monkeypatch):
    monkeypatch.setenv("LSS_SNAKEMAKE_PATCHES", "daemon-timer,dameon-timer")
    with pytest.raises(ValueError, match=r"unknown fixes \['dameon-timer'\]"):
        scheduling.wanted("daemon-timer")
    with pytest.raises(ValueError, match="unknown Snakemake fix"):
        scheduling.wanted("no-such-fix")


def test_a_fix_turned_off_leaves_snakemake_as_it_is(monkeypatch):
    from snakemake.iocontainers import Snakemake
    from snakemake.persistence import PersistenceBase

    monkeypatch.setenv("LSS_SNAKEMAKE_PATCHES", "none")
    before = (
        JobScheduler.__dict__["_schedule_reevalutation"],
        PersistenceBase.__dict__["_serialize_param"],
        Snakemake.__dict__["_safely_store_params"],
    )
    assert scheduling.quiet_rate_limiter_timer() is False
    assert scheduling.params_check_without_pandas() is False
    assert scheduling.script_params_without_imports() is False
    after = (
        JobScheduler.__dict__["_schedule_reevalutation"],
        PersistenceBase.__dict__["_serialize_param"],
        Snakemake.__dict__["_safely_store_params"],
    )
    assert after == before
