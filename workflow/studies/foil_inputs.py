"""Inputs of the foil study (seed 003 ch. 3): the config block as typed settings, the recorded
tables as the source prints them, and the published values with their stated tolerances.

The scored-row collector :class:`ScoredRows` and the agreement rules every part of the study
shares live here too, so that the parts (``studies.foil_derived``, ``studies.foil_model``,
``studies.foil_findings``) import them from one place.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal

import numpy as np
import pandas as pd

from lss.units import to_si
from pipeline.scoring import printed_decimal, rounds_to_printed

IN_TO_M = to_si(1.0, "inch", "m")
G_TO_KG = to_si(1.0, "gram", "kg")
STANDARD_GRAVITY = to_si(1.0, "standard_gravity", "m/s^2")
TESTS = ("first", "second", "third")
# The recorded tables the study reads (workflow/resources/foil/), by the rule's input names.
TABLE_NAMES = (
    "a1",
    "a3_loads",
    "a3_heights",
    "a4_angles",
    "a3_ocr",
    "a4_ocr",
    "a8",
    "b1",
    "b2",
    "b3",
    "b4",
    "b5",
)


@dataclass(frozen=True)
class FoilSettings:
    """The ``foil`` block of config/config.yaml (its keys, with their units in the names)."""

    gravity_m_per_s2: float
    foil_thickness_m: float
    youngs_modulus_pa: float
    yield_stress_pa: float
    strip_width_m: float
    strip_folded_length_m: float
    strip_rolled_flat_length_m: float
    strip_fold_count: int
    fold_spacing_m: float
    reading_resolution_m: float
    figure5_theta0_deg: float
    figure2_theta0_deg: tuple[float, ...]
    figure2_tension_parameter_min: float
    figure2_tension_parameter_max: float
    eq10_check_divisor_1: float
    tail_close_relative_1: float
    square_side_in: float
    square_removed_area_fraction: float
    fit_max_undeployed_fraction: float
    fit_target_deployed_fractions: tuple[float, ...]
    fit_confidence: float
    slip_last_digit_units_1: float
    fold_angle_accuracy_deg: float
    a2_effective_load_significant_figures: int
    a2_contraction_over_reference_cases: tuple[int, ...]
    b3_garbled_cases: tuple[int, ...]

    @classmethod
    def from_block(cls, block: Mapping) -> FoilSettings:
        names = {field.name for field in dataclasses.fields(cls)}
        if set(block) != names:
            raise ValueError(f"foil block: keys {sorted(set(block) ^ names)} do not match")
        return cls(**{key: tuple(v) if isinstance(v, list) else v for key, v in block.items()})


@dataclass(frozen=True)
class FoilInputs:
    """Everything the study reads: settings, the recorded tables (strings as printed, an empty
    cell empty), and the published values as printed with their stated tolerances."""

    settings: FoilSettings
    tables: Mapping[str, pd.DataFrame]
    printed: Mapping[str, str]
    tolerance: Mapping[str, float]


def build_inputs(block: Mapping, tables: Mapping[str, pd.DataFrame], published_rows) -> FoilInputs:
    """The study's inputs from the config block, the recorded tables and the published rows."""
    missing = [name for name in TABLE_NAMES if name not in tables]
    if missing:
        raise ValueError(f"foil study: recorded tables missing: {missing}")
    rows = list(published_rows)
    return FoilInputs(
        settings=FoilSettings.from_block(block),
        tables=dict(tables),
        printed={row["id"]: row["published"] for row in rows},
        tolerance={row["id"]: float(row["tolerance"]) for row in rows if row["tolerance"]},
    )


class ScoredRows:
    """The values reproduced for the published ids, with the ledger entries that cite them.

    An id the source printed nothing for is skipped (the table has n/a or no value there)."""

    def __init__(self, printed: Mapping[str, str]):
        self.printed = dict(printed)
        self.rows: dict[str, dict] = {}

    def put(
        self, pid: str, value: float, note: str = "", note_facts: Mapping | None = None
    ) -> None:
        """Record ``value`` for ``pid``; ``note`` names the procedure (a key of the stage's notes
        templates, paper/notes/foil.yaml) and ``note_facts`` fill its template."""
        if pid not in self.printed:
            return  # the table printed nothing there (n/a or missing)
        self.rows[pid] = {
            "id": pid,
            "reproduced": float(value),
            "note": note,
            "note_facts": dict(note_facts or {}),
            "ledger": "",
            "prediction": None,
        }

    def cite(self, pid: str, ledger: str, prediction=None) -> None:
        self.rows[pid]["ledger"] = ledger
        self.rows[pid]["prediction"] = prediction

    def value(self, pid: str) -> float:
        return self.rows[pid]["reproduced"]

    def printed_value(self, pid: str) -> float:
        return float(printed_decimal(self.printed[pid]))

    def rel(self, pid: str) -> float:
        return self.value(pid) / self.printed_value(pid) - 1.0


def agrees_value(rows: ScoredRows, pid: str, value: float, tolerance: Mapping) -> bool:
    """Whether ``value`` would score as ``pid``'s printed number (digits or stated tolerance)."""
    if not math.isfinite(value):
        return False
    if rounds_to_printed(value, rows.printed[pid]):
        return True
    tol = tolerance.get(pid)
    return tol is not None and abs(value / rows.printed_value(pid) - 1.0) <= tol


def status_of(rows: ScoredRows, pid: str, tolerance: Mapping) -> bool:
    """Whether a reproduced row agrees (printed digits or stated tolerance), as scored."""
    value = rows.value(pid)
    if not math.isfinite(value):
        return False
    if rounds_to_printed(value, rows.printed[pid]):
        return True
    tol = tolerance.get(pid)
    return tol is not None and abs(rows.rel(pid)) <= tol


def last_digit_units(rows: ScoredRows, pid: str, value: float | None = None) -> float:
    """How many units of the printed last digit ``value`` (default: the row's) is off."""
    printed = printed_decimal(rows.printed[pid])
    value = rows.value(pid) if value is None else value
    return abs(value - float(printed)) / 10.0 ** printed.as_tuple().exponent


def written_like(value: float, printed: str) -> float:
    """``value`` rounded half up to the decimals of ``printed``."""
    quantum = Decimal(1).scaleb(printed_decimal(printed).as_tuple().exponent)
    return float(Decimal(repr(float(value))).quantize(quantum, rounding=ROUND_HALF_UP))


def numbers(column: pd.Series) -> np.ndarray:
    """Printed strings as floats; an empty cell is NaN."""
    return np.array([float(v) if v.strip() else math.nan for v in column])


def wide_by_fold(frame: pd.DataFrame, value: str, cases: int):
    """cases x folds arrays of readings and of 'not measurable' flags from a long table."""
    folds = sorted({int(f) for f in frame["fold"]})
    values = np.full((cases, len(folds)), np.nan)
    censored = np.zeros((cases, len(folds)), dtype=bool)
    for _, row in frame.iterrows():
        case, fold = int(row["load_case"]) - 1, folds.index(int(row["fold"]))
        if case >= cases:
            continue
        values[case, fold] = float(row[value]) if row[value] else math.nan
        censored[case, fold] = row["qualifier"] == "not_measurable"
    return values, censored
