"""Validate the configuration against config/schema.yaml before any job runs.

The schema is split: ``config/schema.yaml`` lists the blocks and ``$ref``s one file per stage
(``config/schema/<stage>.yaml``). References are resolved here, then the whole configuration is
checked with jsonschema, and every problem is reported with the dotted key and the constraint.
"""

from __future__ import annotations

import math
from pathlib import Path

import jsonschema
import yaml

# libyaml's safe loader when PyYAML has it: ten times faster than the pure-Python one, which
# costs every Snakemake start 0.1 s on the config and its schema files.
SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class ConfigError(ValueError):
    """The configuration breaks the schema; the message lists every violation."""


def load_config_file(path: str | Path) -> dict:
    """Read a configuration file; refuse an unreadable, broken, empty or non-mapping one with its
    name and, for broken YAML, the line and column of the fault (Snakemake's own message names
    neither)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"cannot read configuration file {path}: {exc}") from exc
    try:
        data = yaml.load(text, Loader=SAFE_LOADER)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise ConfigError(f"configuration file {path} is not valid YAML{where}: {problem}") from exc
    if data is None:
        raise ConfigError(f"configuration file {path} is empty: it must map each block to its keys")
    if not isinstance(data, dict):
        raise ConfigError(
            f"configuration file {path} must be a mapping of blocks, got a {type(data).__name__}"
        )
    return data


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
        return {k: _inline(v, base, document) for k, v in node.items() if k != "$defs"}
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


def _describe(error: jsonschema.ValidationError) -> str:
    where = _dotted(error.absolute_path)
    if error.validator == "required":
        return f"key '{where}': {error.message} (missing key)"
    if error.validator == "additionalProperties":
        return f"key '{where}': {error.message} (unknown key; check the spelling)"
    constraint = f"{error.validator} {error.validator_value!r}"
    if error.validator == "type":
        constraint = f"must be of type {error.validator_value!r}"
    return f"key '{where}' = {error.instance!r}: {error.message} (constraint: {constraint})"


def problems(config: dict, schema: dict) -> list[str]:
    """Every violation of ``schema`` by ``config``, as readable sentences (empty when valid)."""
    if not isinstance(config, dict):
        return [f"configuration must be a mapping of blocks, got {type(config).__name__}"]
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(
        validator.iter_errors(config), key=lambda e: (list(map(str, e.absolute_path)), e.message)
    )
    found = [_describe(e) for e in errors]
    found += [
        f"key '{k}': NaN or infinity is not allowed (constraint: finite number)"
        for k in _non_finite(config)
    ]
    return found


def validate(config: dict, schema_path: str | Path) -> None:
    """Raise :class:`ConfigError` naming every bad key and its constraint."""
    found = problems(config, load_config_schema(schema_path))
    if found:
        lines = "\n  - ".join(found)
        raise ConfigError(f"invalid configuration ({len(found)} problem(s)):\n  - {lines}")
