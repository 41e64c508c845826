"""What the pointing stage's studies share: the orbit and drag-table environment of the config
block, and the score sheet of published rows a study reproduces and explains.

Pure: the published values come in as printed strings (id -> text), the sheet's rows go out as
records for :class:`pipeline.record.Recorder`. No file I/O.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from decimal import ROUND_DOWN, Decimal

from lss import pointing as pt
from pipeline.scoring import printed_decimal, rounds_to_printed

KM = 1000.0  # metres per kilometre: the block gives altitudes in km


# The published ids' tags of the chapter's focal ratios (f/D = 0.5 is "05").
FOCAL_RATIO_TAGS = {0.5: "05", 1.0: "10", 2.0: "20"}


def focal_ratio_tag(focal_ratio: float) -> str:
    return FOCAL_RATIO_TAGS.get(focal_ratio, f"{focal_ratio:g}".replace(".", ""))


@dataclass(frozen=True)
class Environment:
    """The block's Earth constants and drag table (seed 003 Sec. 3.2), with the functions of
    altitude that need them."""

    gravitational_parameter_m3_per_s2: float
    earth_radius_m: float
    table_altitudes_m: tuple[float, ...]
    table_pressures_pa: tuple[float, ...]

    @classmethod
    def from_block(cls, block: Mapping) -> Environment:
        return cls(
            gravitational_parameter_m3_per_s2=block["earth_gravitational_parameter_m3_per_s2"],
            earth_radius_m=block["earth_radius_m"],
            table_altitudes_m=tuple(h * KM for h in block["drag_table_altitudes_km"]),
            table_pressures_pa=tuple(block["drag_table_pressures_pa"]),
        )

    def orbital_rate_squared(self, altitude_km: float) -> float:
        return pt.orbital_rate_squared(
            self.gravitational_parameter_m3_per_s2, self.earth_radius_m, altitude_km * KM
        )

    def drag_pressure(self, altitude_km: float, law: str = "log") -> float:
        return pt.drag_pressure(
            altitude_km * KM, list(self.table_altitudes_m), list(self.table_pressures_pa), law
        )

    def altitude_km(self, pressure_pa: float, law: str = "log") -> float:
        altitude_m = pt.altitude_for_drag_pressure(
            pressure_pa, list(self.table_altitudes_m), list(self.table_pressures_pa), law
        )
        return altitude_m / KM


def truncates_to(value: float, printed: str) -> bool:
    """True when ``value`` cut (not rounded) to the printed digits is the printed value: a tie
    or a truncation in the source's arithmetic."""
    target = printed_decimal(printed)
    quantum = Decimal(1).scaleb(target.as_tuple().exponent)
    return Decimal(repr(float(value))).quantize(quantum, rounding=ROUND_DOWN) == target


def one_digit_from(value: float, printed: str) -> bool:
    """True when ``value``, rounded to the printed digits, differs from the printed value in
    exactly one digit: a misprinted digit."""
    target = printed_decimal(printed)
    quantum = Decimal(1).scaleb(target.as_tuple().exponent)
    rounded = Decimal(repr(float(value))).quantize(quantum)
    ours, theirs = rounded.as_tuple().digits, target.as_tuple().digits
    return len(ours) == len(theirs) and sum(a != b for a, b in zip(ours, theirs, strict=True)) == 1


def slip_in_last_digits(value: float, printed: str) -> float:
    """The distance of ``value`` from the printed value, in units of its last printed digit."""
    target = printed_decimal(printed)
    unit = 10.0 ** target.as_tuple().exponent
    return abs(value - float(target)) / unit


class ScoreSheet:
    """The published rows a study reproduces, in the order it computes them.

    ``printed`` maps each published id of the stage to its value as printed. A value for an id
    the configured inputs reach beyond (another f/D, say) is not scored; an explanation names
    its ledger entry only for a row that disagrees with the print and whose gap is ``accounted``
    for by the entry, with ``prediction``, what the entry predicts of the value.
    """

    def __init__(self, printed: Mapping[str, str]):
        self.printed = dict(printed)
        self.rows: dict[str, dict] = {}

    def number(self, key: str) -> float:
        """The printed value as a number; NaN for a row the inputs do not produce."""
        return float(printed_decimal(self.printed[key])) if key in self.printed else math.nan

    def text(self, key: str) -> str:
        """The value as printed, for the ledger's 'source says'."""
        return self.printed.get(key, "--")

    def matches(self, key: str, value: float) -> bool:
        return key in self.printed and rounds_to_printed(value, self.printed[key])

    def put(self, key: str, value: float) -> None:
        if key in self.printed:
            self.rows[key] = {"id": key, "reproduced": float(value), "ledger": "", "prediction": ""}

    def reproduced(self, key: str) -> float:
        return self.rows[key]["reproduced"] if key in self.rows else math.nan

    def explain(self, key: str, ledger: str, accounted: bool, prediction: str) -> None:
        row = self.rows.get(key)
        if row is not None and accounted and not self.matches(key, row["reproduced"]):
            row["ledger"] = ledger
            row["prediction"] = prediction

    def truncates(self, key: str) -> bool:
        return key in self.rows and truncates_to(self.rows[key]["reproduced"], self.printed[key])

    def one_digit_apart(self, key: str) -> bool:
        return key in self.rows and one_digit_from(self.rows[key]["reproduced"], self.printed[key])

    def slip_units(self, key: str) -> float:
        if key not in self.rows:
            return math.nan
        return slip_in_last_digits(self.rows[key]["reproduced"], self.printed[key])

    def records(self) -> tuple[dict, ...]:
        return tuple(dict(row) for row in self.rows.values())
