"""What the `pointing` chapter's scripts share: the orbit and drag-table environment of the
config block, and the book of published rows that a script scores against and explains."""

from __future__ import annotations

import math
from decimal import ROUND_DOWN, Decimal

from lss import pointing as pt
from pipeline.scoring import (
    ledger_entry,
    printed_decimal,
    read_published_rows,
    rounds_to_printed,
    write_ledger,
    write_reproduced,
)

KM = 1000.0


class Environment:
    """The config block's constants and tables, with the functions that need them."""

    def __init__(self, cfg):
        self.cfg = cfg
        self.mu = cfg["earth_gravitational_parameter_m3_per_s2"]
        self.radius = cfg["earth_radius_m"]
        self.table_h = [h * KM for h in cfg["drag_table_altitudes_km"]]
        self.table_p = cfg["drag_table_pressures_pa"]

    def rate2(self, altitude_km):
        return pt.orbital_rate_squared(self.mu, self.radius, altitude_km * KM)

    def pd(self, altitude_km, law="log"):
        return pt.drag_pressure(altitude_km * KM, self.table_h, self.table_p, law)

    def altitude_km(self, pressure, law="log"):
        return pt.altitude_for_drag_pressure(pressure, self.table_h, self.table_p, law) / KM


class Book:
    """The stage's published rows, and what one script reproduces and explains of them."""

    def __init__(self, published_path):
        self.printed = {row["id"]: row["published"] for row in read_published_rows(published_path)}
        self.rows = {}
        self.ledger = []

    def pub(self, key):
        """The printed value as a number; NaN for a row that the configured inputs do not
        produce (another f/D, say)."""
        return float(printed_decimal(self.printed[key])) if key in self.printed else math.nan

    def say(self, key):
        """The value as printed, for the ledger's 'source says'."""
        return self.printed.get(key, "--")

    def matches(self, key, value):
        return key in self.printed and rounds_to_printed(value, self.printed[key])

    def put(self, key, value, ledger="", note=""):
        if key not in self.printed:
            return  # the configured inputs reach beyond the printed rows: nothing to score
        self.rows[key] = {"id": key, "reproduced": float(value), "ledger": ledger, "note": note}

    def explain(self, key, ledger, accounted, prediction):
        """Name ``ledger`` for the row ``key`` when the row disagrees and ``accounted`` (the gap
        has the size that the entry's explanation accounts for), with ``prediction``, what the
        explanation predicts of the reproduced value (checked by the scorecard); otherwise the
        row stays as it is."""
        row = self.rows.get(key)
        if row is not None and accounted and not self.matches(key, row["reproduced"]):
            row["ledger"] = ledger
            row["prediction"] = prediction

    def slip_units(self, key):
        """The reproduced row's distance from the printed value, in units of its last digit."""
        if key not in self.rows:
            return math.nan
        target = printed_decimal(self.printed[key])
        unit = 10.0 ** target.as_tuple().exponent
        return abs(self.rows[key]["reproduced"] - float(target)) / unit

    def truncates(self, key):
        """True when the reproduced row cut (not rounded) to the printed digits is the printed
        value: a tie or a truncation in the source's arithmetic."""
        if key not in self.rows:
            return False
        target = printed_decimal(self.printed[key])
        quantum = Decimal(1).scaleb(target.as_tuple().exponent)
        value = Decimal(repr(float(self.rows[key]["reproduced"])))
        return value.quantize(quantum, rounding=ROUND_DOWN) == target

    def one_digit_apart(self, key):
        """True when the reproduced row, rounded to the printed digits, differs from the printed
        value in exactly one digit: a misprinted digit."""
        if key not in self.rows:
            return False
        target = printed_decimal(self.printed[key])
        quantum = Decimal(1).scaleb(target.as_tuple().exponent)
        value = Decimal(repr(float(self.rows[key]["reproduced"]))).quantize(quantum)
        a, b = value.as_tuple().digits, target.as_tuple().digits
        return len(a) == len(b) and sum(x != y for x, y in zip(a, b, strict=True)) == 1

    def finding(self, key, topic, source_says, text, evidence):
        self.ledger.append(ledger_entry(key, topic, source_says, text, evidence))

    def write(self, reproduced_path, ledger_path):
        # rows whose inputs the config no longer contains (another f/D, say) stay uncomputed:
        # the scorecard lists them as "not computed"
        write_reproduced(self.rows.values(), reproduced_path)
        write_ledger(self.ledger, ledger_path)
