"""What the pointing stage's tests share: the shipped block, the published values as printed,
and a mapping that records which of its keys a study reads."""

from __future__ import annotations

import csv
from collections.abc import Iterator, Mapping

from pipeline.configcheck import load_config_file
from pipeline.scoring import read_published_rows
from tests.workflow_util import ROOT

CONFIG = load_config_file(ROOT / "config" / "config.yaml")
BLOCK = CONFIG["pointing"]
LIGHT_SPEED = CONFIG["constants"]["speed_of_light_m_per_s"]
PUBLISHED = ROOT / "workflow" / "resources" / "published" / "pointing.csv"
PRINTED = {row["id"]: row["published"] for row in read_published_rows(PUBLISHED)}
LEDGER_DIR = ROOT / "paper" / "ledger"
# the 1976 Standard Atmosphere's densities the chapter's table is set against (altitudes in km)
with (ROOT / "workflow" / "resources" / "pointing" / "ussa1976_density.csv").open() as handle:
    _ATMOSPHERE = list(csv.DictReader(handle))
STANDARD_ATMOSPHERE = (
    [float(row["altitude_km"]) for row in _ATMOSPHERE],
    [float(row["density_kg_per_m3"]) for row in _ATMOSPHERE],
)
NOTES_DIR = ROOT / "paper" / "notes"


class ReadKeys(Mapping):
    """A read-only mapping that records the keys read from it; iterating it reads them all."""

    def __init__(self, data: Mapping):
        self._data = dict(data)
        self.read: set[str] = set()

    def __getitem__(self, key: str):
        self.read.add(key)
        return self._data[key]

    def __iter__(self) -> Iterator[str]:
        self.read.update(self._data)
        return iter(self._data)

    def __len__(self) -> int:
        return len(self._data)
