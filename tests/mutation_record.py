"""The committed record of mutation testing: one JSON file per module and the table built from them.

A run of ``tests/mutation.py`` writes ``docs/mutation/<module>.json`` for every module it
mutated: mutmut's verdict counts, the surviving mutants with their source lines, mutmut's
version, the test command, and the sha256 of the module's source and of the test files that
judged the mutants. ``docs/mutation.md`` is generated from those files and the sources as they
are now: a record whose module has changed since its run is marked stale, its old score shown as
such and left out of the pooled total. The functions here read and write nothing themselves,
except the few at the end that take the repository root.

Score of a module: killed / (total - timeouts). A timed-out mutant is neither a kill nor a
survivor (a slower mutant is not a detected one, and an infinite loop is not a wrong answer a
test saw); every other verdict that is not a kill (survived, no tests, suspicious, skipped,
segfault, not checked) counts against the score.
"""

from __future__ import annotations

import ast
import hashlib
import json
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

RECORD_DIR = Path("docs") / "mutation"
TABLE = Path("docs") / "mutation.md"
LIBRARY = Path("workflow") / "lss"

# mutmut's verdict names (mutmut.stats.status_by_exit_code). Only "killed" is a kill.
KILLED = "killed"
TIMEOUT = "timeout"
NOT_KILLED = ("survived", "no tests", "suspicious", "skipped", "segfault", "not checked")
STATUSES = (KILLED, TIMEOUT, *NOT_KILLED, "caught by type check", "check was interrupted by user")

RECORD_KEYS = (
    "module",
    "target",
    "source",
    "source_sha256",
    "tests",
    "tool",
    "tool_version",
    "test_command",
    "run_command",
    "date",
    "seconds",
    "counts",
    "killed",
    "survived",
    "timeout",
    "suspicious_or_skipped",
    "total",
    "score",
    "survivors",
    "timeouts",
)


# Library modules whose caches hold shared objects rather than results: the pint registry
# (quantities made from it before would not combine with a new registry's).
SHARED_CACHES = ("lss.units",)


def clear_result_caches(modules: Mapping[str, ModuleType], package: str = "lss") -> list[str]:
    """Empty the ``functools`` caches of the functions each module of ``package`` defines (not
    those it imports), except the modules in SHARED_CACHES; the names of those cleared."""
    cleared = []
    for name, module in sorted(modules.items()):
        if not (name == package or name.startswith(package + ".")) or name in SHARED_CACHES:
            continue
        for attribute, value in sorted(vars(module).items()):
            clear = getattr(value, "cache_clear", None)
            if callable(clear) and getattr(value, "__module__", None) == name:
                clear()
                cleared.append(f"{name}.{attribute}")
    return cleared


def sha256_of(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def source_path(module: str) -> Path:
    """``lss.units`` -> ``workflow/lss/units.py`` (relative to the repository root)."""
    return Path("workflow", *module.split(".")).with_suffix(".py")


def record_path(module: str) -> Path:
    return RECORD_DIR / f"{module}.json"


def score(killed: int, total: int, timeout: int) -> float | None:
    """killed / (total - timeouts); None when no mutant was judged."""
    judged = total - timeout
    return killed / judged if judged > 0 else None


@dataclass(frozen=True)
class Mutant:
    """One mutant that was not killed: mutmut's id, its verdict and where it changed the source."""

    id: str
    status: str
    line: int | None
    original: str
    mutated: str


def function_of(mutant_id: str, module: str) -> tuple[str | None, str]:
    """The (class, function) a mutmut id names: ``lss.m.x_f__mutmut_3`` -> (None, "f"),
    ``lss.m.xǁCǁmeth__mutmut_2`` -> ("C", "meth")."""
    local = mutant_id.removeprefix(module + ".")
    mangled = local.rsplit("__mutmut_", 1)[0]
    if mangled.startswith("xǁ"):
        _, class_name, function_name = mangled.split("ǁ", 2)
        return class_name, function_name
    return None, mangled.removeprefix("x_")


def function_line(source: str, class_name: str | None, function_name: str) -> int | None:
    """The line of the ``def`` of a module-level function or a method, 1-based."""
    body = ast.parse(source).body
    if class_name is not None:
        classes = [n for n in body if isinstance(n, ast.ClassDef) and n.name == class_name]
        if not classes:
            return None
        body = classes[0].body
    for node in body:
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef) and node.name == function_name:
            return node.lineno
    return None


_HUNK = re.compile(r"^@@ -(\d+)(?:,\d+)? \+\d+(?:,\d+)? @@")


def first_change(diff: str) -> tuple[int | None, str, str]:
    """From a unified diff of a function against its mutant, the line of the first change
    (1-based, counted in the function's text) and the first removed and added lines."""
    line_no = None
    position = None
    removed = added = ""
    for text in diff.splitlines():
        if text.startswith(("---", "+++")):
            continue
        hunk = _HUNK.match(text)
        if hunk:
            line_no = int(hunk.group(1))
            continue
        if line_no is None:
            continue
        if text.startswith("-"):
            if position is None:
                position = line_no
            if not removed:
                removed = text[1:].strip()
            line_no += 1
        elif text.startswith("+"):
            if position is None:
                position = line_no
            if not added:
                added = text[1:].strip()
        else:
            if removed or added:
                break
            line_no += 1
    return position, removed, added


def locate(mutant_id: str, status: str, module: str, source: str, diff: str) -> Mutant:
    """Place a mutant in the module's source: the ``def`` line of its function plus the offset
    of the first changed line in mutmut's diff of the function (mutmut keeps the function's
    text line for line)."""
    class_name, function_name = function_of(mutant_id, module)
    start = function_line(source, class_name, function_name)
    offset, removed, added = first_change(diff)
    line = start + offset - 1 if start is not None and offset is not None else None
    if line is not None and removed:
        # Confirmed against the source; else the first line from the def on that reads the same.
        source_lines = [text.strip() for text in source.splitlines()]
        if line > len(source_lines) or source_lines[line - 1] != removed:
            matches = [
                n for n in range(start, len(source_lines) + 1) if source_lines[n - 1] == removed
            ]
            line = matches[0] if matches else None
    return Mutant(mutant_id, status, line, removed, added)


def build_record(
    *,
    module: str,
    target: str,
    source: bytes,
    tests: Mapping[str, bytes],
    verdicts: Mapping[str, str],
    located: Mapping[str, Mutant],
    tool_version: str,
    test_command: list[str],
    run_command: list[str],
    date: str,
    seconds: float,
) -> dict:
    """The record of one module's run from mutmut's verdicts (mutant id -> status); ``seconds``
    is the wall time of the whole target's run (a target may mutate several modules)."""
    unknown = sorted(set(verdicts.values()) - set(STATUSES))
    if unknown:
        raise ValueError(f"{module}: unknown mutmut verdicts {unknown}")
    counts = {status: 0 for status in STATUSES}
    for status in verdicts.values():
        counts[status] += 1
    counts = {status: n for status, n in counts.items() if n}
    total = len(verdicts)
    killed = counts.get(KILLED, 0)
    timeout = counts.get(TIMEOUT, 0)
    survivors = []
    for mutant_id in sorted(verdicts):
        if verdicts[mutant_id] in (KILLED, TIMEOUT):
            continue
        mutant = located.get(mutant_id) or Mutant(mutant_id, verdicts[mutant_id], None, "", "")
        survivors.append(
            {
                "id": mutant.id,
                "status": verdicts[mutant_id],
                "line": mutant.line,
                "original": mutant.original,
                "mutated": mutant.mutated,
            }
        )
    survivors.sort(key=lambda entry: (entry["line"] is None, entry["line"] or 0, entry["id"]))
    value = score(killed, total, timeout)
    return {
        "module": module,
        "target": target,
        "source": source_path(module).as_posix(),
        "source_sha256": sha256_of(source),
        "tests": [{"path": path, "sha256": sha256_of(tests[path])} for path in sorted(tests)],
        "tool": "mutmut",
        "tool_version": tool_version,
        "test_command": test_command,
        "run_command": run_command,
        "date": date,
        "seconds": round(seconds, 1),
        "counts": counts,
        "killed": killed,
        "survived": counts.get("survived", 0),
        "timeout": timeout,
        "suspicious_or_skipped": total - killed - timeout - counts.get("survived", 0),
        "total": total,
        "score": None if value is None else round(value, 6),
        "survivors": survivors,
        "timeouts": sorted(m for m, status in verdicts.items() if status == TIMEOUT),
    }


def dumps(record: Mapping) -> str:
    return json.dumps(record, indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def validate(record: Mapping) -> list[str]:
    """What is inconsistent in a record (empty when nothing): missing keys, counts that do not add
    up, a score that is not killed / (total - timeouts)."""
    name = record.get("module", "?")
    missing = [key for key in RECORD_KEYS if key not in record]
    if missing:
        return [f"{name}: missing {missing}"]
    problems = []
    counts = record["counts"]
    if sum(counts.values()) != record["total"]:
        problems.append(f"{name}: counts add up to {sum(counts.values())}, total {record['total']}")
    for key in (KILLED, TIMEOUT, "survived"):
        if counts.get(key, 0) != record[key]:
            problems.append(f"{name}: {key} {record[key]} but counts say {counts.get(key, 0)}")
    rest = record["total"] - record["killed"] - record["timeout"] - record["survived"]
    if rest != record["suspicious_or_skipped"]:
        problems.append(
            f"{name}: suspicious_or_skipped {record['suspicious_or_skipped']}, not {rest}"
        )
    expected = score(record["killed"], record["total"], record["timeout"])
    if (expected is None) != (record["score"] is None) or (
        expected is not None and abs(expected - record["score"]) > 5e-7
    ):
        problems.append(f"{name}: score {record['score']} is not killed / (total - timeouts)")
    not_killed = record["total"] - record["killed"] - record["timeout"]
    if len(record["survivors"]) != not_killed:
        problems.append(
            f"{name}: {len(record['survivors'])} survivors listed, {not_killed} counted"
        )
    if len(record["timeouts"]) != record["timeout"]:
        problems.append(f"{name}: {len(record['timeouts'])} timeouts listed, {record['timeout']}")
    if record["source"] != source_path(record["module"]).as_posix():
        problems.append(f"{name}: source {record['source']} is not the module's file")
    return problems


@dataclass(frozen=True)
class Row:
    module: str
    state: str  # "current", "stale", "not run for this code", "no mutation target"
    record: Mapping | None


def rows(
    modules: Mapping[str, bool], records: Mapping[str, Mapping], current_sha256: Mapping[str, str]
) -> list[Row]:
    """One row per module: its record is current when the module's sha256 is the one it was
    run on, stale otherwise; a module without a record is "not run for this code" when it has a
    mutation target, else "no mutation target" (``modules`` maps to whether it has one)."""
    out = []
    for module in sorted(set(modules) | set(records)):
        record = records.get(module)
        if record is None:
            state = "not run for this code" if modules.get(module) else "no mutation target"
        elif current_sha256.get(module) == record["source_sha256"]:
            state = "current"
        else:
            state = "stale"
        out.append(Row(module, state, record))
    return out


def _percent(value: float | None) -> str:
    return "n/a" if value is None else f"{100 * value:.1f} %"


def render_table(table_rows: list[Row]) -> str:
    """docs/mutation.md: the table and the pooled total of the current rows only."""
    lines = [
        "# Mutation testing: the recorded runs",
        "",
        "Generated by `make mutation-table` (`python tests/mutation.py --table`) from",
        "`docs/mutation/<module>.json` and the modules' current sources; do not edit by hand.",
        "`make mutation-check` (and `tests/test_mutation_record.py`) fails when this file is not",
        "what those generate. Score = killed / (mutants - timeouts); timeouts are not kills.",
        "A row is *stale* when the module's sha256 is no longer the one its run recorded: its old",
        "score is shown as stale and left out of the total until the module is run again",
        "(`make mutation TARGETS=<target>`). See docs/reliability.md.",
        "",
        "| module | state | mutants | killed | not killed | timeouts | score | run (UTC) "
        "| module sha256 | run time (s) |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    pooled_killed = pooled_judged = 0
    current = 0
    for row in table_rows:
        record = row.record
        if record is None:
            lines.append(f"| `{row.module}` | {row.state} | | | | | | | | |")
            continue
        judged = record["total"] - record["timeout"]
        not_killed = judged - record["killed"]
        value = _percent(record["score"])
        if row.state == "current":
            pooled_killed += record["killed"]
            pooled_judged += judged
            current += 1
        else:
            value = f"{value} (stale)"
        lines.append(
            f"| `{row.module}` | {row.state} | {record['total']} | {record['killed']} "
            f"| {not_killed} | {record['timeout']} | {value} | {record['date']} "
            f"| `{record['source_sha256'][:12]}` | {record['seconds']:.0f} |"
        )
    lines += [
        "",
        f"Current rows pooled ({current} modules): {pooled_killed} of {pooled_judged} judged "
        f"mutants killed ({_percent(pooled_killed / pooled_judged if pooled_judged else None)}). "
        "Stale rows and modules not run for this code are in no total.",
        "",
        "The surviving mutants of each module (mutmut's id, verdict, source line, the original "
        "and the mutated text) are listed in its JSON file, with mutmut's version, the test "
        "command and the sha256 of every test file that judged the mutants.",
        "",
    ]
    return "\n".join(lines)


# The functions below take the repository root and read files.


def load_records(root: Path) -> dict[str, dict]:
    records = {}
    for path in sorted((root / RECORD_DIR).glob("*.json")):
        record = json.loads(path.read_text(encoding="utf-8"))
        if path.name != f"{record.get('module')}.json":
            raise ValueError(f"{path}: names module {record.get('module')!r}")
        records[record["module"]] = record
    return records


def library_modules(root: Path) -> list[str]:
    return sorted(
        f"lss.{path.stem}" for path in (root / LIBRARY).glob("*.py") if path.stem != "__init__"
    )


def current_hashes(root: Path, modules: Iterable[str]) -> dict[str, str]:
    out = {}
    for module in modules:
        path = root / source_path(module)
        if path.exists():
            out[module] = sha256_of(path.read_bytes())
    return out


def generate(root: Path, targeted: Iterable[str]) -> tuple[str, list[Row], dict[str, dict]]:
    """The table text, its rows and the records, from the files under ``root``; ``targeted`` are
    the modules some mutation target mutates."""
    records = load_records(root)
    targeted = set(targeted)
    modules = {m: m in targeted for m in set(library_modules(root)) | targeted}
    table_rows = rows(modules, records, current_hashes(root, set(modules) | set(records)))
    return render_table(table_rows), table_rows, records


def check(root: Path, targeted: Iterable[str]) -> list[str]:
    """Every problem with the committed record: inconsistent records, a record whose module
    changed and that the table does not mark stale, a table that differs from what the records
    generate. Empty when the record holds."""
    text, table_rows, records = generate(root, targeted)
    problems = [problem for record in records.values() for problem in validate(record)]
    committed_path = root / TABLE
    committed = committed_path.read_text(encoding="utf-8") if committed_path.exists() else ""
    for row in table_rows:
        if row.state == "stale" and f"| `{row.module}` | stale |" not in committed:
            problems.append(
                f"{row.module}: its source changed since the recorded run and {TABLE} does not "
                "list it stale"
            )
    if committed != text:
        problems.append(
            f"{TABLE} is not what the records and sources generate: run `make mutation-table`"
        )
    return problems
