"""pipeline.parallel: independent pieces of one job, side by side on the free CPUs."""

import os

import pytest

from pipeline import parallel


@pytest.mark.parametrize(
    ("line", "cpus", "idle"),
    [
        ("0.10 0.20 0.30 1/120 999", 2, 2),  # this process alone: both CPUs
        ("1.90 1.20 1.00 2/120 999", 2, 1),  # one other job running
        ("0.50 0.20 0.30 2/120 999", 4, 3),
        ("3.00 2.00 1.00 5/120 999", 2, 1),  # busier than the machine: never below one
        ("0.10 0.20 0.30 1/120 999", 1, 1),  # a one-CPU allocation
        ("garbled", 2, 1),
    ],
)
def test_workers_idle_counts_the_free_cpus(tmp_path, monkeypatch, line, cpus, idle):
    monkeypatch.setattr(parallel, "workers_available", lambda: cpus)
    path = tmp_path / "loadavg"
    path.write_text(line)
    assert parallel.workers_idle(str(path)) == idle
    assert parallel.workers_idle(str(tmp_path / "missing")) == 1


def test_workers_idle_reads_this_machine_by_default(monkeypatch):
    # with many CPUs, a handful of running tasks leaves several free
    monkeypatch.setattr(parallel, "workers_available", lambda: 64)
    assert 1 < parallel.workers_idle() <= 64


def test_workers_available_is_this_process_affinity():
    assert parallel.workers_available() == len(os.sched_getaffinity(0))


def test_worker_count_takes_the_argument_then_the_environment_then_the_idle_cpus(monkeypatch):
    monkeypatch.setattr(parallel, "workers_idle", lambda: 3)
    monkeypatch.delenv("LSS_WORKERS", raising=False)
    assert parallel.worker_count(10) == 3
    assert parallel.worker_count(2) == 2  # never more than the tasks
    assert parallel.worker_count(0) == 1
    monkeypatch.setenv("LSS_WORKERS", "5")
    assert parallel.worker_count(10) == 5
    assert parallel.worker_count(10, workers=2) == 2


def _square(n):
    return n * n


@pytest.mark.parametrize("workers", [1, 2])
def test_results_come_back_in_order(workers, monkeypatch):
    monkeypatch.setenv("LSS_WORKERS", "1")  # the argument wins over the environment
    offset = 7  # closures work: the workers are forked, not spawned
    tasks = [(f"task {n}", lambda n=n: (_square(n) + offset, os.getpid())) for n in range(5)]
    results = parallel.run_side_by_side(tasks, workers=workers)
    assert [value for value, _ in results] == [n * n + 7 for n in range(5)]
    pids = {pid for _, pid in results}
    if workers == 1:
        assert pids == {os.getpid()}
    else:
        assert os.getpid() not in pids and len(pids) <= workers
    assert parallel._tasks == ()


@pytest.mark.parametrize("workers", [1, 2])
def test_a_failing_task_is_named(workers):
    def broken():
        raise ValueError("no convergence at x = 3")

    tasks = [("fine", lambda: 1), ("the equilibrium search", broken)]
    with pytest.raises(RuntimeError, match=r"the equilibrium search failed: no convergence"):
        parallel.run_side_by_side(tasks, workers=workers)
    assert parallel._tasks == ()


def test_the_environment_can_keep_everything_in_this_process(monkeypatch):
    monkeypatch.setenv("LSS_WORKERS", "1")
    monkeypatch.setattr(parallel, "ProcessPoolExecutor", None)  # a pool would fail
    assert parallel.run_side_by_side([("a", lambda: os.getpid())]) == [os.getpid()]
    assert parallel.run_side_by_side([]) == []
