"""Conversion factors kept between jobs (workflow/pipeline/unit_factors.py)."""

import json
import os
import re
import subprocess
import sys
import types
from pathlib import Path

import pytest

from lss import units
from pipeline import unit_factors


@pytest.fixture
def cache(tmp_path, monkeypatch):
    """A fresh cache folder, and lss.units with nothing remembered (a new job)."""
    monkeypatch.setenv("LSS_PINT_CACHE", str(tmp_path / "pint-cache"))
    monkeypatch.setattr(units, "_known", {})
    return tmp_path / "pint-cache"


def test_a_later_job_gets_the_factors_an_earlier_one_found(cache, monkeypatch):
    first = units.to_si(2.5, "lbf/ft", "N/m")
    unit_factors.save()
    path = unit_factors.factor_file()
    assert path.parent == cache and json.loads(path.read_text()) == {"lbf/ft -> N/m": first / 2.5}
    monkeypatch.setattr(units, "_known", {})  # the next job
    assert unit_factors.load() == {"lbf/ft -> N/m": first / 2.5}

    def no_pint():
        raise AssertionError("pint was needed for a remembered factor")

    monkeypatch.setattr(units, "registry", no_pint)
    assert units.to_si(2.5, "lbf/ft", "N/m") == first


def test_saving_merges_with_what_other_jobs_wrote(cache, monkeypatch):
    units.to_si(1.0, "ft", "m")
    unit_factors.save()
    monkeypatch.setattr(units, "_known", {})  # another job, which never loaded the file
    units.to_si(1.0, "inch", "m")
    unit_factors.save()
    assert set(json.loads(unit_factors.factor_file().read_text())) == {"ft -> m", "inch -> m"}
    assert [p.name for p in cache.iterdir()] == [unit_factors.factor_file().name]


@pytest.mark.parametrize("text", ['{"ft -> m": 0.30', '["ft -> m"]', '{"ft -> m": "x"}'])
def test_a_damaged_file_is_ignored_and_replaced(cache, text):
    path = unit_factors.factor_file()
    path.parent.mkdir(parents=True)
    path.write_text(text)
    assert unit_factors.load() == {}
    assert units.remembered_factors() == {}
    units.to_si(1.0, "ft", "m")
    unit_factors.save()
    assert json.loads(path.read_text()) == units.remembered_factors()


def test_without_a_cache_folder_nothing_is_kept(tmp_path, monkeypatch):
    monkeypatch.delenv("LSS_PINT_CACHE", raising=False)
    monkeypatch.setattr(units, "_known", {})
    assert unit_factors.factor_file() is None
    units.to_si(1.0, "ft", "m")
    unit_factors.save()  # nothing to write to, and no error
    assert unit_factors.load() == {}


def test_the_file_is_named_for_the_installed_pint_and_the_definitions(cache, monkeypatch):
    name = unit_factors.factor_file().name
    assert name.startswith("factors-") and name.endswith(".json")
    monkeypatch.setattr(units, "DEFINITIONS", (*units.DEFINITIONS, "furlong_per_fortnight = 1"))
    assert unit_factors.factor_file().name != name


def test_a_job_with_a_warm_file_does_not_import_pint(cache):
    workflow = Path(units.__file__).resolve().parents[1]
    env = {**os.environ, "PYTHONPATH": str(workflow)}
    job = (
        "import sys; from pipeline import unit_factors; unit_factors.install(); "
        "from lss.units import to_si; to_si(2.0, 'ft', 'm'); print('pint' in sys.modules)"
    )
    runs = [subprocess.run([sys.executable, "-c", job], env=env, capture_output=True, text=True)]
    runs.append(
        subprocess.run([sys.executable, "-c", job], env=env, capture_output=True, text=True)
    )
    assert all(run.returncode == 0 for run in runs), [run.stderr for run in runs]
    assert [run.stdout.strip() for run in runs] == ["True", "False"]


def test_install_loads_now_and_saves_at_exit(cache, monkeypatch):
    units.to_si(1.0, "ft", "m")
    unit_factors.save()
    monkeypatch.setattr(units, "_known", {})
    registered = []
    monkeypatch.setattr(unit_factors.atexit, "register", registered.append)
    unit_factors.install()
    assert registered == [unit_factors.save]
    assert set(units.remembered_factors()) == {"ft -> m"}


def test_the_file_name_changes_when_pint_is_reinstalled(cache, tmp_path, monkeypatch):
    fake = tmp_path / "pint" / "__init__.py"
    fake.parent.mkdir()
    fake.write_text("")
    monkeypatch.setattr(
        unit_factors, "find_spec", lambda name: types.SimpleNamespace(origin=str(fake))
    )
    os.utime(fake, ns=(1_000_000_000, 1_000_000_000))
    first = unit_factors.factor_file().name
    os.utime(fake, ns=(2_000_000_000, 2_000_000_000))
    assert unit_factors.factor_file().name != first
    assert re.fullmatch(r"factors-[0-9a-f]{16}\.json", first)


def test_the_file_is_sorted_json_and_its_folder_is_made(tmp_path, monkeypatch):
    monkeypatch.setenv("LSS_PINT_CACHE", str(tmp_path / "a" / "b" / "pint-cache"))
    monkeypatch.setattr(units, "_known", {})
    units.to_si(1.0, "inch", "m")
    units.to_si(1.0, "ft", "m")
    unit_factors.save()
    text = unit_factors.factor_file().read_text(encoding="utf-8")
    assert list(json.loads(text)) == ["ft -> m", "inch -> m"]
    assert text == json.dumps(json.loads(text), sort_keys=True)


def test_a_failed_save_leaves_no_temporary_file(cache, monkeypatch):
    units.to_si(1.0, "ft", "m")

    def broken(*args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(unit_factors.json, "dump", broken)
    with pytest.raises(OSError, match="disk full"):
        unit_factors.save()
    assert list(cache.iterdir()) == []
