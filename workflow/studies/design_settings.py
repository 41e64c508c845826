"""The reproduction's configuration keys the design analysis reads: physical constants and
numerical settings that are not facts of a design (a design states its structure only).

Declared here, apart from the analysis modules, so that the design rules can pass exactly these
keys as params (a change re-runs the design, nothing else does) without importing the library
at every Snakemake start. Each analysis module checks that it reads no key outside its tuple.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

STRUCTURE_KEYS: tuple[str, ...] = ()
VIBRATION_KEYS: tuple[str, ...] = ()
METEOROID_KEYS: tuple[str, ...] = ()
POINTING_KEYS: tuple[str, ...] = ()
BOOM_KEYS: tuple[str, ...] = ()

DESIGN_SETTINGS_KEYS: tuple[str, ...] = tuple(
    dict.fromkeys(STRUCTURE_KEYS + VIBRATION_KEYS + METEOROID_KEYS + POINTING_KEYS + BOOM_KEYS)
)


def nested(flat: Mapping[str, Any], keys: Iterable[str] | None = None) -> dict[str, Any]:
    """The dotted ``flat`` mapping (``{"sizing.wave_frequency_hz": ...}``), or only its
    ``keys``, as the nested configuration the analysis modules read."""
    tree: dict[str, Any] = {}
    for dotted in flat if keys is None else keys:
        node = tree
        *parents, leaf = dotted.split(".")
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = flat[dotted]
    return tree
