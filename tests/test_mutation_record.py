"""The committed mutation record (docs/mutation/*.json, docs/mutation.md) holds for this code.

The table must be what the records and the current sources generate, every record's module
hash must be the module's current hash or its row marked stale, and a score never counts a
timeout as a kill. The negative controls edit a copy of the record and of the sources.
"""

from __future__ import annotations

import ast
import difflib
import functools
import json
import shutil
import types
from pathlib import Path

import pytest

from tests import mutation, mutation_record

ROOT = Path(__file__).resolve().parents[1]


def _copy_record(tmp_path: Path) -> Path:
    """The record and the sources it is checked against, in a scratch root."""
    shutil.copytree(ROOT / mutation_record.RECORD_DIR, tmp_path / mutation_record.RECORD_DIR)
    shutil.copy2(ROOT / mutation_record.TABLE, tmp_path / mutation_record.TABLE)
    for package in ("lss", "pipeline"):
        (tmp_path / "workflow" / package).mkdir(parents=True)
        for path in (ROOT / "workflow" / package).glob("*.py"):
            shutil.copy2(path, tmp_path / "workflow" / package / path.name)
    return tmp_path


def _a_record(root: Path) -> tuple[Path, dict]:
    paths = sorted((root / mutation_record.RECORD_DIR).glob("*.json"))
    assert paths, "no mutation result is recorded"
    return paths[0], json.loads(paths[0].read_text(encoding="utf-8"))


def test_committed_table_is_what_the_records_generate():
    assert mutation_record.check(ROOT, mutation.targeted_modules()) == []


def test_every_record_is_of_the_current_module_or_listed_stale():
    table = (ROOT / mutation_record.TABLE).read_text(encoding="utf-8")
    records = mutation_record.load_records(ROOT)
    assert records
    for module, record in records.items():
        current = mutation_record.sha256_of(
            (ROOT / mutation_record.source_path(module)).read_bytes()
        )
        if current != record["source_sha256"]:
            assert f"| `{module}` | stale |" in table, module
        assert mutation_record.validate(record) == [], module
        assert record["tool"] == "mutmut" and record["tool_version"]
        assert record["test_command"][0] == "pytest"
        assert all(len(entry["sha256"]) == 64 for entry in record["tests"])


def test_every_library_module_has_a_row():
    text, table_rows, _ = mutation_record.generate(ROOT, mutation.targeted_modules())
    modules = {row.module for row in table_rows}
    for path in (ROOT / "workflow" / "lss").glob("*.py"):
        if path.stem != "__init__":
            assert f"lss.{path.stem}" in modules
            assert f"| `lss.{path.stem}` |" in text


def test_an_edited_result_fails_the_check(tmp_path):
    root = _copy_record(tmp_path)
    targeted = mutation.targeted_modules()
    assert mutation_record.check(root, targeted) == []
    path, record = _a_record(root)
    # One more kill, made consistent inside the record: only the table can tell.
    record["killed"] += 1
    record["counts"]["killed"] = record["killed"]
    record["total"] += 1
    record["score"] = round(
        mutation_record.score(record["killed"], record["total"], record["timeout"]), 6
    )
    path.write_text(mutation_record.dumps(record), encoding="utf-8")
    problems = mutation_record.check(root, targeted)
    assert any("is not what the records and sources generate" in p for p in problems), problems
    # The same edit left inconsistent (counts not updated) is named by the record's check.
    record["counts"]["killed"] -= 1
    path.write_text(mutation_record.dumps(record), encoding="utf-8")
    assert any("counts" in p for p in mutation_record.check(root, targeted))


def test_a_changed_module_is_stale_and_out_of_the_total(tmp_path):
    root = _copy_record(tmp_path)
    targeted = mutation.targeted_modules()
    _, record = _a_record(root)
    module = record["module"]
    source = root / mutation_record.source_path(module)
    source.write_text(source.read_text(encoding="utf-8") + "# edited\n", encoding="utf-8")
    problems = mutation_record.check(root, targeted)
    assert any(p.startswith(f"{module}: its source changed") for p in problems), problems

    text, table_rows, _ = mutation_record.generate(root, targeted)
    (root / mutation_record.TABLE).write_text(text, encoding="utf-8")
    assert mutation_record.check(root, targeted) == []
    row = next(line for line in text.splitlines() if line.startswith(f"| `{module}` |"))
    assert "| stale |" in row and "(stale)" in row
    current = [r.record for r in table_rows if r.state == "current"]
    killed = sum(r["killed"] for r in current)
    judged = sum(r["total"] - r["timeout"] for r in current)
    assert f"({len(current)} modules): {killed} of {judged} judged" in text
    assert module not in {r["module"] for r in current}


def test_score_counts_timeouts_neither_as_kills_nor_as_survivors():
    verdicts = {f"lss.m.x_f__mutmut_{n}": "killed" for n in range(1, 9)}
    verdicts |= {"lss.m.x_f__mutmut_9": "timeout", "lss.m.x_f__mutmut_10": "timeout"}
    verdicts |= {"lss.m.x_f__mutmut_11": "survived", "lss.m.x_f__mutmut_12": "suspicious"}
    record = mutation_record.build_record(
        module="lss.m",
        target="m",
        source=b"def f():\n    return 1\n",
        tests={"tests/test_m.py": b""},
        verdicts=verdicts,
        located={},
        tool_version="0",
        test_command=["pytest"],
        run_command=["python"],
        date="2000-01-01 00:00",
        seconds=1.0,
    )
    assert record["killed"] == 8 and record["timeout"] == 2 and record["total"] == 12
    assert record["suspicious_or_skipped"] == 1 and record["survived"] == 1
    assert record["score"] == pytest.approx(8 / 10, rel=1e-6)
    assert record["score"] != pytest.approx((8 + 2) / 12, rel=1e-3)  # timeouts as kills
    assert [s["id"] for s in record["survivors"]] == [
        "lss.m.x_f__mutmut_11",
        "lss.m.x_f__mutmut_12",
    ]
    assert record["timeouts"] == ["lss.m.x_f__mutmut_10", "lss.m.x_f__mutmut_9"]
    assert mutation_record.validate(record) == []
    with pytest.raises(ValueError, match="unknown mutmut verdicts"):
        mutation_record.build_record(**{**_arguments(), "verdicts": {"lss.m.x_f__mutmut_1": "?"}})


def _arguments() -> dict:
    return dict(
        module="lss.m",
        target="m",
        source=b"",
        tests={},
        verdicts={},
        located={},
        tool_version="0",
        test_command=[],
        run_command=[],
        date="",
        seconds=0.0,
    )


SOURCE = '''\
"""A module."""


def helper(x):
    return x


class Box:
    def area(self, width, height):
        scaled = width * 2.0
        return scaled * height
'''


@pytest.mark.parametrize(
    ("mutant_id", "function", "old", "new", "line"),
    [
        ("lss.m.x_helper__mutmut_1", "helper", "return x", "return None", 5),
        ("lss.m.xǁBoxǁarea__mutmut_3", "area", "scaled = width * 2.0", "scaled = width * 3.0", 10),
    ],
)
def test_a_survivor_is_placed_on_its_source_line(mutant_id, function, old, new, line):
    lines = SOURCE.splitlines()
    node = next(
        n
        for n in ast.walk(ast.parse(SOURCE))
        if isinstance(n, ast.FunctionDef) and n.name == function
    )
    original = lines[node.lineno - 1 : node.end_lineno]
    mutated = [text.replace(old, new) for text in original]
    diff = "\n".join(difflib.unified_diff(original, mutated, "a", "b", lineterm=""))
    mutant = mutation_record.locate(mutant_id, "survived", "lss.m", SOURCE, diff)
    assert mutant.line == line
    assert lines[line - 1].strip() == old  # independent: the line the text is on
    assert mutant.original == old and mutant.mutated == new


def test_mutant_ids_name_their_functions():
    assert mutation_record.function_of("lss.units.x__registry__mutmut_3", "lss.units") == (
        None,
        "_registry",
    )
    assert mutation_record.function_of("lss.a.xǁCǁ__init____mutmut_1", "lss.a") == (
        "C",
        "__init__",
    )


def test_targets_name_existing_modules_and_tests():
    for modules, tests in mutation.TARGETS.values():
        for path in modules:
            assert (ROOT / "workflow" / path).is_file(), path
        for path in tests:
            assert (ROOT / path).is_file(), path


def test_result_caches_are_cleared_but_not_the_shared_or_imported_ones():
    def make(name: str) -> tuple[types.ModuleType, object]:
        module = types.ModuleType(name)

        @functools.cache
        def compute(x):
            return x

        compute.__module__ = name
        module.compute = compute
        compute(1)
        return module, compute

    own, own_compute = make("lss.fake")
    shared, shared_compute = make("lss.units")
    elsewhere, elsewhere_compute = make("studies.fake")
    own.borrowed = elsewhere_compute  # imported into lss.fake: its cache is not lss.fake's
    modules = {"lss.fake": own, "lss.units": shared, "studies.fake": elsewhere}
    assert mutation_record.clear_result_caches(modules) == ["lss.fake.compute"]
    assert own_compute.cache_info().currsize == 0
    assert shared_compute.cache_info().currsize == 1
    assert elsewhere_compute.cache_info().currsize == 1
