"""Read and validate the configuration before any job runs.

Every configuration file (config/config.yaml and any override) is read here as data, by one
loader with bounded work (:func:`read_config_file`); Snakemake's own loader is never used on
them.

The schema is split: ``config/schema.yaml`` lists the blocks and ``$ref``s one file per stage
(``config/schema/<stage>.yaml``). References are resolved here, then the whole configuration is
checked with jsonschema, and every problem is reported with the dotted key and the constraint.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import jsonschema
import yaml

# libyaml's safe loader when PyYAML has it: ten times faster than the pure-Python one, which
# costs every Snakemake start 0.1 s on the config and its schema files.
SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class ConfigError(ValueError):
    """The configuration cannot be built; the message names every key (or file and line) at
    fault and the constraint it breaks."""


# Bounds on what reading a configuration may cost. The shipped config/config.yaml is 46 kB of
# about 1300 YAML nodes nested 4 deep; a file 20 times that size, an expansion of aliases to 40
# times its node count or a nesting 8 times as deep is not a configuration of this project but
# a mistake or an attack (a "billion laughs" document of nine nested aliases expands to 10^9
# nodes, which every later walk of the tree would visit one by one).
MAX_FILE_BYTES = 1_000_000
MAX_EXPANDED_NODES = 50_000
MAX_DEPTH = 32
# YTE's switch: Snakemake's own loader runs any file that sets it as a Python template.
TEMPLATE_KEY = "__use_yte__"


class _DataLoader(SAFE_LOADER):
    """The safe loader, refusing a mapping that repeats a key, a key that is not a string and
    YAML's merge key ``<<`` (which overrides keys silently)."""

    def construct_mapping(self, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            line = key_node.start_mark.line + 1
            if key_node.tag == "tag:yaml.org,2002:merge":
                raise _Refusal(line, "merge key '<<' is not read: write the keys out")
            key = self.construct_object(key_node, deep=True)
            if not isinstance(key, str):
                raise _Refusal(
                    line, f"key {key!r} is a {type(key).__name__}, not a string (quote it)"
                )
            if key in seen:
                raise _Refusal(line, f"duplicate key '{key}' (first given at line {seen[key]})")
            seen[key] = line
        return super().construct_mapping(node, deep=deep)


class _Refusal(Exception):
    def __init__(self, line: int, message: str):
        super().__init__(message)
        self.line = line


def _scan(text: str) -> None:
    """Refuse, from the parser's events alone (before any object is built): explicit tags,
    templating, nesting deeper than MAX_DEPTH, recursive aliases and aliases that would expand
    the document beyond MAX_EXPANDED_NODES."""
    sizes: dict[str, int] = {}  # anchor -> nodes of its fully expanded value
    open_: list[list] = []  # [anchor, nodes so far] of each collection being read
    expanded = 0
    for event in yaml.parse(text, Loader=SAFE_LOADER):
        line = event.start_mark.line + 1
        if isinstance(event, yaml.AliasEvent):
            if event.anchor not in sizes:
                raise _Refusal(line, f"alias *{event.anchor} refers to itself (recursive)")
            count = sizes[event.anchor]
        elif isinstance(event, (yaml.ScalarEvent, yaml.CollectionStartEvent)):
            if event.tag is not None:
                raise _Refusal(
                    line, f"YAML tag {event.tag!r} is not read: a configuration is plain data"
                )
            if isinstance(event, yaml.CollectionStartEvent):
                if len(open_) >= MAX_DEPTH:
                    raise _Refusal(line, f"nested deeper than {MAX_DEPTH} levels")
                open_.append([event.anchor, 1])
                expanded += 1
                continue
            if event.value == TEMPLATE_KEY:
                raise _Refusal(
                    line,
                    f"templating ({TEMPLATE_KEY}) is not read: a configuration is data, never code",
                )
            count = 1
            if event.anchor is not None:
                sizes[event.anchor] = 1
        elif isinstance(event, yaml.CollectionEndEvent):
            anchor, count = open_.pop()
            if anchor is not None:
                sizes[anchor] = count
            if open_:
                open_[-1][1] += count
            continue
        else:
            continue
        if open_:
            open_[-1][1] += count
        expanded += count
        if expanded > MAX_EXPANDED_NODES:
            raise _Refusal(
                line,
                f"aliases expand the document beyond {MAX_EXPANDED_NODES} nodes "
                "(write the values out)",
            )


def _key_lines(node, where: str, path=(), lines=None) -> dict[str, str]:
    """Dotted key -> "file:line" of each mapping key and list item of a composed document."""
    lines = {} if lines is None else lines
    if isinstance(node, yaml.MappingNode):
        for key_node, value in node.value:
            dotted = (*path, str(key_node.value))
            lines[_dotted(dotted)] = f"{where}:{key_node.start_mark.line + 1}"
            _key_lines(value, where, dotted, lines)
    elif isinstance(node, yaml.SequenceNode):
        for index, value in enumerate(node.value):
            dotted = (*path, index)
            lines[_dotted(dotted)] = f"{where}:{value.start_mark.line + 1}"
            _key_lines(value, where, dotted, lines)
    return lines


def read_config_file(path: str | Path) -> tuple[dict, dict[str, str]]:
    """Read a configuration file as data: the mapping, and "file:line" of each dotted key.

    Refused, with the file and (where there is one) the line: an unreadable, oversized, broken,
    empty or non-mapping file; YAML tags; templating (``__use_yte__``); a key given twice in one
    mapping (a block given twice too); non-string and merge keys; nesting and alias expansion
    beyond the bounds above."""
    path = Path(path)
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise ConfigError(
                f"configuration file {path} is {size} bytes, more than {MAX_FILE_BYTES}"
            )
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"cannot read configuration file {path}: {exc}") from exc
    loader = None
    try:
        _scan(text)
        loader = _DataLoader(text)
        node = loader.get_single_node()
        data = None if node is None else loader.construct_document(node)
    except _Refusal as exc:
        raise ConfigError(f"{path}:{exc.line}: {exc}") from exc
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise ConfigError(f"configuration file {path} is not valid YAML{where}: {problem}") from exc
    finally:
        if loader is not None:
            loader.dispose()
    if data is None:
        raise ConfigError(f"configuration file {path} is empty: it must map each block to its keys")
    if not isinstance(data, dict):
        raise ConfigError(
            f"configuration file {path} must be a mapping of blocks, got a {type(data).__name__}"
        )
    return data, _key_lines(node, str(path))


def load_config_file(path: str | Path) -> dict:
    """The mapping of a configuration file read by :func:`read_config_file`."""
    return read_config_file(path)[0]


def load_schema(path: str | Path) -> dict:
    """Load a schema file and inline every ``$ref``: to sibling YAML files and, within each file,
    to its own ``#/...`` definitions (which would dangle once the file is embedded)."""
    path = Path(path)
    with open(path, encoding="utf-8") as handle:
        schema = yaml.load(handle, Loader=SAFE_LOADER)
    return _inline(schema, path.parent, schema)


def _pointer(document: dict, ref: str):
    node = document
    for part in ref.lstrip("#/").split("/"):
        node = node[part.replace("~1", "/").replace("~0", "~")]
    return node


def _inline(node, base: Path, document: dict):
    if isinstance(node, dict):
        ref = node.get("$ref")
        if isinstance(ref, str):
            if ref.startswith("#"):
                return _inline(_pointer(document, ref), base, document)
            return load_schema(base / ref)
        # an embedded file's $schema would make jsonschema check that part with the stock
        # validator, whose "integer" admits 64.0 (see _strict_integer)
        return {
            k: _inline(v, base, document) for k, v in node.items() if k not in ("$defs", "$schema")
        }
    if isinstance(node, list):
        return [_inline(v, base, document) for v in node]
    return node


def load_config_schema(path: str | Path) -> dict:
    """The top-level schema, with every block that it lists required."""
    schema = load_schema(path)
    schema["required"] = sorted(set(schema.get("required", [])) | set(schema.get("properties", {})))
    return schema


def _dotted(path) -> str:
    return ".".join(str(p) for p in path) or "<top level>"


def _non_finite(node, path=()):
    """Yield dotted keys whose value is NaN or infinite (JSON Schema ranges let them through)."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _non_finite(value, (*path, key))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            yield from _non_finite(value, (*path, index))
    elif isinstance(node, float) and not math.isfinite(node):
        yield _dotted(path)


def _describe(error: jsonschema.ValidationError, lines: dict[str, str] | None = None) -> str:
    where = _dotted(error.absolute_path)
    at = f" ({lines[where]})" if lines and where in lines else ""
    if error.validator == "required":
        return f"key '{where}': {error.message} (missing key){at}"
    if error.validator == "additionalProperties":
        return f"key '{where}': {error.message} (unknown key; check the spelling){at}"
    constraint = f"{error.validator} {error.validator_value!r}"
    if error.validator == "type":
        constraint = f"must be of type {error.validator_value!r}"
    return f"key '{where}' = {error.instance!r}: {error.message} (constraint: {constraint}){at}"


def _strict_integer(checker, instance) -> bool:
    """An integer is an int: JSON Schema's "integer" also admits 64.0, which a job that counts,
    indexes or cuts a range with it cannot use."""
    return isinstance(instance, int) and not isinstance(instance, bool)


_Validator = jsonschema.validators.extend(
    jsonschema.Draft202012Validator,
    type_checker=jsonschema.Draft202012Validator.TYPE_CHECKER.redefine("integer", _strict_integer),
)


def problems(config: dict, schema: dict, lines: dict[str, str] | None = None) -> list[str]:
    """Every violation of ``schema`` by ``config``, as readable sentences (empty when valid);
    with ``lines`` (dotted key -> "file:line"), each names where its key was given."""
    if not isinstance(config, dict):
        return [f"configuration must be a mapping of blocks, got {type(config).__name__}"]
    validator = _Validator(schema)
    errors = sorted(
        validator.iter_errors(config), key=lambda e: (list(map(str, e.absolute_path)), e.message)
    )
    found = [_describe(e, lines) for e in errors]
    found += [
        f"key '{k}': NaN or infinity is not allowed (constraint: finite number)"
        + (f" ({lines[k]})" if lines and k in lines else "")
        for k in _non_finite(config)
    ]
    return found


def _raise(found: list[str]) -> None:
    if found:
        lines = "\n  - ".join(found)
        raise ConfigError(f"invalid configuration ({len(found)} problem(s)):\n  - {lines}")


def validate(config: dict, schema_path: str | Path, lines: dict[str, str] | None = None) -> None:
    """Raise :class:`ConfigError` naming every bad key and its constraint: the schema first,
    then (on a configuration that the schema accepts) every precondition of the jobs."""
    found = problems(config, load_config_schema(schema_path), lines)
    if not found:
        found = precondition_problems(config, lines)
    _raise(found)


def design_study_problems(config: dict, lines: dict[str, str] | None = None) -> list[str]:
    """Every precondition of :data:`DESIGN_STUDY_PRECONDITIONS` that ``config`` breaks."""
    return [problem for check in DESIGN_STUDY_PRECONDITIONS for problem in check(config, lines)]


# --- preconditions of the jobs ------------------------------------------------------------------
# What the schema cannot say, one key at a time: the ranges that each stage's solvers handle
# (found by trying them), keys of different blocks that describe one object, the work and memory
# that a configuration asks of the rules that it sizes. Checked on a configuration the schema
# accepts, before any job runs.

# Resources that the rules sized by the configuration declare (workflow/rules/trade.smk reads
# them from here, so that the limits below are the ones the scheduler is told).
DECLARED_RESOURCES = {
    "trade_sweep_chunk": {"mem_mb": 500, "runtime": 10},
    "trade_montecarlo_chunk": {"mem_mb": 500, "runtime": 10},
    "trade": {"mem_mb": 1000, "runtime": 10},
}
# Measured costs (CPython 3.11, numpy 2, the shared 2-core build machine):
# a job's interpreter with numpy and the library: 61 MB resident; taken as 100 MB.
JOB_BASE_MB = 100
# lss.phase_array.monte_carlo_random_array holds trials x N^2 phases (float64) and two complex128
# arrays of that shape at its peak: 8 + 16 + 16 bytes (tracemalloc: 40.3 bytes per trial-element).
MONTE_CARLO_BYTES_PER_TRIAL_ELEMENT = 40
# One trade grid point held by a sweep chunk or by the gather (its two rows and the sizing's
# intermediates): tracemalloc peak 19.5 kB a point; sizing it: 5 ms a point on this machine,
# taken four times slower for a busy or slower node.
TRADE_BYTES_PER_POINT = 20_000
TRADE_SECONDS_PER_POINT = 0.02
# The DAG: Snakemake plans every chunk job before the first runs, and planning grows faster than
# the chunks (100000: minutes). A dry run of the whole build took 1.6 CPU-s with 100 sweep
# chunks and 3.6 CPU-s with 1000; that is the bound, for the sweep and the Monte Carlo each.
MAX_CHUNKS = 1000

# (dotted key (a list: each item), low, high, why): an open interval each value must lie in.
SOLVER_RANGES = [
    (
        "sizing.wave_frequency_hz",
        1.0e9,
        None,
        "below about 1e8 Hz the sizing stage's spin rate for the printed Chapter 2 tube width "
        "leaves lss.sizing.tube_spin_rate_for_diameter's bracket (bisection with the shipped "
        "sticks: 8.2e7 Hz fails, 1.03e8 Hz builds); 1 GHz keeps a factor 10 (the whole build "
        "at 1 GHz tried)",
    ),
    (
        "sizing.imperfection_1",
        0.0,
        1.0,
        "the spin stage solves the sinusoidal EI imperfection of this amplitude exactly, and "
        "delta >= 1 makes EI vanish (lss.imperfection.sine_error); delta = 0 leaves a stick "
        "that needs no material, whose mass ratio m_r is undefined (lss.sizing); sizing and "
        "spin tried at 1e-6 and 0.99",
    ),
]

# Keys whose value is a [low, high] pair besides those named *_range*: low < high.
RANGE_KEYS = [
    "sizing.diagonal_angle_search_deg",
    "booms.statement_search_altitude_km",
    "booms.sweeps.length_ft",
    "booms.sweeps.v_half_angle_deg",
    "booms.sweeps.altitude_km",
    "booms.sweeps.delta_t_max_degf",
    "booms.sweeps.load_factor",
]
RANGE_LIST_KEYS = ["pointing.mathieu_band_brackets_1"]  # lists of [low, high] pairs
DATE_TIME_FORMAT = "%Y-%m-%dT%H:%M:%S"  # keys named *_utc


def _lookup(config: dict, dotted: str):
    node = config
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def changed_keys(base, given, path=()) -> list[str]:
    """The dotted keys whose value in ``given`` differs from ``base`` (or that only one has)."""
    if isinstance(base, dict) and isinstance(given, dict):
        return [
            key
            for name in sorted(set(base) | set(given), key=str)
            for key in changed_keys(base.get(name), given.get(name), (*path, name))
        ]
    return [] if base == given else [_dotted(path)]


def lookup(config: dict, dotted: str):
    """The value of a dotted key (``sizing.wave_frequency_hz``); KeyError names a missing one."""
    value = _lookup(config, dotted)
    if value is None:
        raise KeyError(f"configuration key '{dotted}' is missing")
    return value


def _at(lines, key: str) -> str:
    return f" ({lines[key]})" if lines and key in lines else ""


def _number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _walk(node, path=()):
    """(dotted key, key name, value) of every mapping entry."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield _dotted((*path, key)), str(key), value
            yield from _walk(value, (*path, key))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            yield from _walk(value, (*path, index))


def _solver_ranges(config, lines):
    for dotted, low, high, why in SOLVER_RANGES:
        value = _lookup(config, dotted)
        items = value if isinstance(value, list) else [value]
        for index, item in enumerate(items):
            key = f"{dotted}.{index}" if isinstance(value, list) else dotted
            if not _number(item):
                continue
            if (low is not None and not item > low) or (high is not None and not item < high):
                lo = "-inf" if low is None else f"{low:g}"
                hi = "inf" if high is None else f"{high:g}"
                bounds = f"({lo}, {hi})"
                yield (
                    f"key '{key}' = {item!r}: outside {bounds}, the range its jobs can "
                    f"solve: {why}{_at(lines, key)}"
                )


def _ranges(config, lines):
    pairs = [(k, v) for k, name, v in _walk(config) if "_range" in name]
    pairs += [(k, _lookup(config, k)) for k in RANGE_KEYS]
    for k in RANGE_LIST_KEYS:
        for index, pair in enumerate(_lookup(config, k) or []):
            pairs.append((f"{k}.{index}", pair))
    for key, pair in pairs:
        if isinstance(pair, list) and len(pair) == 2 and all(map(_number, pair)):
            if not pair[0] < pair[1]:
                yield (
                    f"key '{key}' = {pair!r}: a [low, high] range must have low < high "
                    f"(reversed or empty){_at(lines, key)}"
                )
    mappings = [("", config)] + [(k, v) for k, _, v in _walk(config) if isinstance(v, dict)]
    for prefix, block in mappings:
        for key, low in block.items():
            other = str(key).replace("_min", "_max", 1)
            if "_min" in str(key) and other in block and _number(low) and _number(block[other]):
                if not low < block[other]:
                    where = f"{prefix}.{key}" if prefix else str(key)
                    yield (
                        f"key '{where}' = {low!r}: must be below '{other}' = {block[other]!r} "
                        f"(a reversed or empty range){_at(lines, where)}"
                    )


def _dates(config, lines):
    from datetime import datetime

    for key, name, value in _walk(config):
        if name.endswith("_utc") and isinstance(value, str):
            try:
                datetime.strptime(value, DATE_TIME_FORMAT)
            except ValueError as exc:
                yield (
                    f"key '{key}' = {value!r}: not a date and time of the calendar written "
                    f"YYYY-MM-DDTHH:MM:SS ({exc}){_at(lines, key)}"
                )


def _stick_geometry(config, lines):
    """The stick that sizing designs is repeated in the loads and members blocks (each stage
    checks it again with its tolerance); refused here before the three stages run."""
    sizing = config.get("sizing", {})
    radius, length = sizing.get("radius_m"), sizing.get("stick_length_m")
    loads, members = config.get("loads", {}), config.get("members", {})
    pairs = []
    if "half_stick_length_m" in loads:
        tol = loads.get("geometry_rel_tolerance_1")
        pairs += [
            (
                "loads.half_stick_length_m",
                2 * loads["half_stick_length_m"],
                length,
                "2 x",
                "sizing.stick_length_m",
                tol,
                "loads.geometry_rel_tolerance_1",
            ),
            (
                "loads.circumradius_m",
                loads.get("circumradius_m"),
                radius,
                "",
                "sizing.radius_m",
                tol,
                "loads.geometry_rel_tolerance_1",
            ),
        ]
    if "stick_spacing_m" in members:
        tol = members.get("geometry_rel_tolerance_1")
        # the sticks stand at the corners of an equilateral triangle: R = spacing / sqrt(3)
        pairs += [
            (
                "members.stick_length_m",
                members.get("stick_length_m"),
                length,
                "",
                "sizing.stick_length_m",
                tol,
                "members.geometry_rel_tolerance_1",
            ),
            (
                "members.stick_spacing_m",
                members["stick_spacing_m"] / math.sqrt(3),
                radius,
                "1/sqrt(3) x",
                "sizing.radius_m",
                tol,
                "members.geometry_rel_tolerance_1",
            ),
        ]
    for key, ours, theirs, how, other, tol, tol_key in pairs:
        if not all(map(_number, (ours, theirs, tol))):
            continue
        if not math.isclose(ours, theirs, rel_tol=tol):
            yield (
                f"key '{key}': {how + ' ' if how else ''}{key.split('.')[-1]} = {ours:.10g} m "
                f"disagrees with '{other}' = {theirs:.10g} m beyond {tol_key} = {tol:g}: "
                f"the blocks describe one stick, change them together{_at(lines, key)}"
            )


def trade_grid_axes(trade: dict, design: dict | None) -> dict[str, int]:
    """How many values each axis of the trade grid holds, as studies.trade.grid_axes builds it:
    the configured spin rates, segment counts, imperfection and frequency factors, each with the
    design's own value added (a factor of 1 is the design's value). Without a design (a
    reproduction checked alone), each axis may gain one value."""
    counts = {
        "spin_rates_rev_per_hr": set(trade.get("spin_rates_rev_per_hr") or []),
        "segment_counts": set(trade.get("segment_counts") or []),
        "imperfection_factors_1": set(trade.get("imperfection_factors_1") or []),
        "frequency_factors_1": set(trade.get("frequency_factors_1") or []),
    }
    if design is None:
        return {key: len(values) + 1 for key, values in counts.items()}
    geometry = design.get("geometry", {})
    stick, segment = geometry.get("stick_length_m"), geometry.get("segment_length_m")
    own = {
        "spin_rates_rev_per_hr": design.get("spin", {}).get("spin_rate_rev_per_hr"),
        "segment_counts": round(stick / segment) if _number(stick) and _number(segment) else None,
        "imperfection_factors_1": 1.0,
        "frequency_factors_1": 1.0,
    }
    return {
        key: len({float(v) for v in values} | {float(own[key])})
        if _number(own[key])
        else len(values) + 1
        for key, values in counts.items()
    }


def _trade_work(config, lines):
    """The work and memory the trade grid around the design asks of its rules."""
    trade = config.get("trade")
    if not isinstance(trade, dict):
        return
    axes = trade_grid_axes(trade, config.get(DESIGN_KEY))
    grid_keys = list(axes)
    points = math.prod(axes.values())
    chunks = trade.get("sweep_chunks")
    at = _at(lines, "trade.sweep_chunks")
    for key in ("sweep_chunks", "monte_carlo_chunks"):
        count = trade.get(key)
        if isinstance(count, int) and count > MAX_CHUNKS:
            yield (
                f"key 'trade.{key}' = {count}: more than {MAX_CHUNKS} chunk jobs (planning the "
                f"DAG grows faster than the chunks){_at(lines, f'trade.{key}')}"
            )
    if isinstance(chunks, int):
        if points < chunks <= MAX_CHUNKS:
            yield (
                f"key 'trade.sweep_chunks' = {chunks}: more chunks than the {points} grid "
                f"points (an empty chunk job){at}"
            )
        per_chunk = -(-points // max(chunks, 1))
        chunk = DECLARED_RESOURCES["trade_sweep_chunk"]
        memory = JOB_BASE_MB + per_chunk * TRADE_BYTES_PER_POINT / 2**20
        seconds = per_chunk * TRADE_SECONDS_PER_POINT
        if memory > chunk["mem_mb"] or seconds > 60 * chunk["runtime"]:
            yield (
                f"key 'trade.sweep_chunks' = {chunks}: {per_chunk} grid points a chunk ask "
                f"about {memory:.0f} MB and {seconds:.0f} s, beyond rule trade_sweep_chunk's "
                f"mem_mb={chunk['mem_mb']} and runtime={chunk['runtime']} min: raise "
                f"sweep_chunks or shrink the grid ({' x '.join(grid_keys)}){at}"
            )
    gather = DECLARED_RESOURCES["trade"]
    memory = JOB_BASE_MB + points * TRADE_BYTES_PER_POINT / 2**20
    if memory > gather["mem_mb"]:
        yield (
            f"key 'trade.spin_rates_rev_per_hr': the design grid of {points} points "
            f"({' x '.join(grid_keys)}) asks about {memory:.0f} MB of rule trade, beyond its "
            f"mem_mb={gather['mem_mb']}{_at(lines, 'trade.spin_rates_rev_per_hr')}"
        )
    trials = trade.get("monte_carlo_trials_per_chunk")
    side = trade.get("monte_carlo_elements_per_side")
    if isinstance(trials, int) and isinstance(side, int):
        chunk = DECLARED_RESOURCES["trade_montecarlo_chunk"]
        memory = JOB_BASE_MB + trials * side**2 * MONTE_CARLO_BYTES_PER_TRIAL_ELEMENT / 2**20
        if memory > chunk["mem_mb"]:
            yield (
                f"key 'trade.monte_carlo_trials_per_chunk' = {trials}: {trials} realisations "
                f"of {side} x {side} element phases ask about {memory:.0f} MB, beyond rule "
                f"trade_montecarlo_chunk's mem_mb={chunk['mem_mb']}: raise monte_carlo_chunks "
                f"and lower the trials per chunk{_at(lines, 'trade.monte_carlo_trials_per_chunk')}"
            )


def _spin_revolutions(config, lines):
    """The spin stage's precession model averages the torques over the spin (seed 000 sec.
    3.2): every rate must turn the craft at least once in the run. Its integration also slows
    as the spin does (7e-6 rev/hr: 9281 evaluations against 389, 1e-9 rev/hr: no end in
    minutes); spin.integration_max_evaluations bounds what is left."""
    spin = config.get("spin", {})
    hours = spin.get("duration_hr")
    for index, rate in enumerate(spin.get("spin_rates_rev_per_hr") or []):
        if _number(rate) and _number(hours) and rate * hours < 1.0:
            key = f"spin.spin_rates_rev_per_hr.{index}"
            yield (
                f"key '{key}' = {rate!r}: turns {rate * hours:.3g} times in spin.duration_hr = "
                f"{hours:g} h; the precession model averages over the spin and needs at least "
                f"one revolution (rate >= {1.0 / hours:.6g} rev/hr){_at(lines, key)}"
            )


PRECONDITIONS = [
    _solver_ranges,
    _ranges,
    _dates,
    _stick_geometry,
    _spin_revolutions,
]
# Preconditions of the reproduction's configuration with the design (block ``design``): checked
# once the design is read, or on the reproduction alone when no design is.
DESIGN_STUDY_PRECONDITIONS = [_trade_work]


def precondition_problems(config: dict, lines: dict[str, str] | None = None) -> list[str]:
    """Every precondition of the jobs that ``config`` (valid against the schema) breaks."""
    return [problem for check in PRECONDITIONS for problem in check(config, lines)]


# --- the configuration of a build ------------------------------------------------------------

# The names this project reads from Snakemake's own configuration (``--config``): the override
# file(s) of the reproduction's configuration, and the design file that replaces the shipped
# design; both read by this module's loader like config/config.yaml.
OVERRIDE_KEY = "override"
DESIGN_KEY = "design"
DESIGN_FILE = "config/design.yaml"


def _merge(base: dict, override: dict) -> None:
    """Merge ``override`` into ``base`` as Snakemake merges config files: mappings key by key,
    anything else replaced."""
    for key, value in override.items():
        if isinstance(value, dict) and isinstance(base.get(key), dict):
            _merge(base[key], value)
        else:
            base[key] = value


def override_paths(given: dict) -> list[str]:
    """The override files named by Snakemake's configuration ``given`` (from ``--config``);
    refuse any other entry: a ``--configfile`` (whose file Snakemake's own loader has read,
    templates and all) or a ``--config KEY=VALUE`` that is not the override."""
    given = dict(given or {})
    paths = given.pop(OVERRIDE_KEY, [])
    given.pop(DESIGN_KEY, None)
    if given:
        raise ConfigError(
            f"Snakemake was given configuration directly (top-level keys {sorted(given)}, from "
            "--configfile or --config KEY=VALUE); it is not read. Snakemake's own loader runs "
            "YAML templates (__use_yte__) as code, so this project reads configuration only "
            f"through its own loader: give a design as --config {DESIGN_KEY}=PATH (make report "
            f"DESIGN=PATH) or an override file as --config {OVERRIDE_KEY}=PATH (make report "
            "CONFIG=PATH), never with --configfile"
        )
    if isinstance(paths, str):
        paths = [paths]
    if not isinstance(paths, list) or not all(isinstance(p, str) and p for p in paths):
        raise ConfigError(
            f"--config {OVERRIDE_KEY}= takes the path of a YAML file (or a list "
            f"[a.yaml,b.yaml]), got {paths!r}"
        )
    return paths


def design_path(given: dict, default: str | Path) -> Path:
    """The design file of a build: ``--config design=PATH`` when given, else ``default``."""
    path = dict(given or {}).get(DESIGN_KEY, default)
    if not isinstance(path, (str, Path)) or not str(path):
        raise ConfigError(f"--config {DESIGN_KEY}= takes the path of a design file, got {path!r}")
    return Path(path)


def read_design_file(path: str | Path) -> tuple[dict, dict[str, str]]:
    """A design file: one top-level block ``design`` (config/design.yaml is the example)."""
    data, lines = read_config_file(path)
    if list(data) != [DESIGN_KEY]:
        raise ConfigError(
            f"design file {path} must hold exactly one top-level block '{DESIGN_KEY}:' "
            f"(found {sorted(data)}); copy {DESIGN_FILE} and edit it"
        )
    return data[DESIGN_KEY], lines


def build_config(
    base_path: str | Path,
    given: dict,
    schema_path: str | Path,
    design_default=None,
    design_checks: Callable[[dict], list[str]] | None = None,
) -> tuple[dict, dict[str, str]]:
    """The configuration of a build, and where each key was given: ``base_path`` read as data,
    each override file named in ``given`` merged over it in turn, the design file (``--config
    design=PATH``, else ``design_default``, else none) as block ``design``, then validated
    (schema, job preconditions, and ``design_checks`` of the design block: what a design must be
    to be built, each problem a sentence that starts with its dotted key). Raises
    :class:`ConfigError` before any job can start."""
    config, lines = read_config_file(base_path)
    for path in override_paths(given):
        data, more = read_config_file(path)
        _merge(config, data)
        lines.update(more)
    if DESIGN_KEY in config:
        raise ConfigError(
            f"block '{DESIGN_KEY}' belongs in a design file ({DESIGN_FILE}; make report "
            f"DESIGN=PATH), not in {base_path} or its overrides"
        )
    validate(config, schema_path, lines)
    if design_default is not None or DESIGN_KEY in dict(given or {}):
        design, more = read_design_file(design_path(given, design_default))
        lines.update(more)
        validate_design(
            design, Path(schema_path).parent / "schema" / "design.yaml", lines, design_checks
        )
        config[DESIGN_KEY] = design
    _raise(design_study_problems(config, lines))
    return config, lines


def validate_design(
    design: dict,
    schema_path: str | Path,
    lines: dict[str, str] | None = None,
    design_checks: Callable[[dict], list[str]] | None = None,
):
    """Raise :class:`ConfigError` naming every bad key of a ``design`` block: its schema, then
    ``design_checks`` (the Snakefile passes studies.design_checks's)."""
    found = problems(
        {DESIGN_KEY: design},
        {
            "type": "object",
            "properties": {DESIGN_KEY: load_schema(schema_path)},
        },
        lines,
    )
    if not found and design_checks is not None:
        for problem in design_checks(design):
            key = problem.split(" ", 1)[0]
            found.append(f"key '{key}': {problem}{_at(lines, key)}")
    _raise(found)
