"""Derived foil experiment tables (Appendices A and B), recomputed from the recorded ones.

Inputs are SI arrays (masses in kg, lengths in m, areas in m^2); outputs are SI except the
percentages, which are percent as the tables print them. A row whose inputs are unknown (NaN)
gives NaN.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal

import numpy as np
from scipy.optimize import brentq

from lss.errors import SolverError


def weight_force(mass_kg, gravity_m_per_s2: float) -> np.ndarray:
    """Dead-weight load in newtons."""
    return np.asarray(mass_kg, dtype=float) * gravity_m_per_s2


def percent_of(length_m, reference_m: float) -> np.ndarray:
    return 100.0 * np.asarray(length_m, dtype=float) / reference_m


def strip_first_test(
    mass_kg,
    loaded_m,
    relieved_m,
    gravity_m_per_s2: float,
    width_m: float,
    reference_m: float,
) -> dict[str, np.ndarray]:
    """Table A-2 from Table A-1."""
    load = weight_force(mass_kg, gravity_m_per_s2)
    loaded = np.asarray(loaded_m, dtype=float)
    relieved = np.asarray(relieved_m, dtype=float)
    extension = percent_of(loaded, reference_m)
    return {
        "load_n": load,
        "extension_loaded_pct": extension,
        # Relative contraction: the share of the loaded extension given back when unloaded.
        "relative_contraction_pct": relative_contraction_pct(loaded, relieved, loaded),
        "effective_load_n_per_m": load / width_m,
        "extension_loaded_squared_pct": extension**2 / 100.0,
    }


def relative_contraction_pct(loaded_m, relieved_m, denominator_m) -> np.ndarray:
    """Length given back on unloading, in percent of ``denominator_m``.

    Table A-2 defines it over the loaded extension (``denominator_m = loaded_m``); passing the
    reference length of the folded section gives the shortening in percent of that length.
    """
    loaded = np.asarray(loaded_m, dtype=float)
    return 100.0 * (loaded - np.asarray(relieved_m, dtype=float)) / np.asarray(denominator_m)


def round_significant(value, digits: int) -> np.ndarray:
    """``value`` rounded half up to ``digits`` significant figures (decimal, as a hand would)."""
    if digits < 1:
        raise ValueError(f"digits must be at least 1, got {digits}")

    def one(x: float) -> float:
        if not math.isfinite(x) or x == 0.0:
            return x
        d = Decimal(repr(float(x)))
        return float(d.quantize(Decimal(1).scaleb(d.adjusted() - digits + 1), ROUND_HALF_UP))

    return np.vectorize(one, otypes=[float])(np.asarray(value, dtype=float))


def run_shortenings(tokens, count: int) -> list[tuple]:
    """Every sequence of ``count`` values left by dropping repeats inside runs of ``tokens``.

    An OCR that repeats a value inside a run of equal readings (``25 25 25`` for ``25 25``)
    leaves a column longer than its table; each run keeps at least one value, and the order is
    kept. Returns the distinct sequences, sorted; none when the column is shorter than ``count``
    or has too few repeats to lose.
    """
    runs = [(value, len(list(group))) for value, group in itertools.groupby(tokens)]
    excess = len(tokens) - count
    if excess < 0:
        return []
    found = set()

    def walk(i: int, left: int, kept: tuple) -> None:
        if i == len(runs):
            if left == 0:
                found.add(kept)
            return
        value, length = runs[i]
        for dropped in range(min(length - 1, left) + 1):
            walk(i + 1, left - dropped, kept + (value,) * (length - dropped))

    walk(0, excess, ())
    return sorted(found)


SEGMENT_AREA_RULES = ("exact", "parabolic", "small_angle")


def segment_area(radius_m: float, chord_m: float, rule: str = "exact") -> float:
    """Area between a circular arc of ``radius_m`` and its chord.

    ``exact``: R^2 (a - sin a cos a) with sin a = c / 2R. ``parabolic``: 2/3 c h with the exact
    sagitta h = R - sqrt(R^2 - c^2/4). ``small_angle``: c^3 / (12 R), the leading term of both
    for R >> c.
    """
    half = chord_m / 2.0
    if not radius_m >= half:
        raise ValueError(f"an arc of radius {radius_m:g} m cannot span a chord of {chord_m:g} m")
    if rule == "exact":
        a = math.asin(half / radius_m)
        return radius_m**2 * (a - math.sin(a) * math.cos(a))
    if rule == "parabolic":
        return 2.0 / 3.0 * chord_m * (radius_m - math.sqrt(radius_m**2 - half**2))
    if rule == "small_angle":
        return chord_m**3 / (12.0 * radius_m)
    raise ValueError(f"unknown segment-area rule {rule!r}; expected one of {SEGMENT_AREA_RULES}")


def strip_effective_load(mass_kg, gravity_m_per_s2: float, width_m: float) -> np.ndarray:
    """Tension per unit width of the strip (N/m): Tables A-7 and A-9."""
    return weight_force(mass_kg, gravity_m_per_s2) / width_m


def fold_means(values, not_measurable) -> tuple[np.ndarray, np.ndarray]:
    """Mean over the folds of each load case (rows), and whether every fold was unmeasurable.

    ``values`` is cases x folds with NaN where a reading is unknown; a row with any unknown
    reading has no mean, unless all its readings were too small to measure.
    """
    values = np.asarray(values, dtype=float)
    censored = np.asarray(not_measurable, dtype=bool)
    known = ~np.isnan(values)
    means = np.full(values.shape[0], np.nan)
    complete = known.all(axis=1)
    means[complete] = values[complete].mean(axis=1)
    return means, censored.all(axis=1)


def catenary_radius(side_m: float, removed_fraction: float, rule: str = "exact") -> float:
    """Radius of the four circular edge arcs that cut ``removed_fraction`` of a square's area.

    ``rule`` is the segment-area formula (``segment_area``) the cut is computed with.
    """
    cut = removed_fraction * side_m**2 / 4.0
    half_chord = side_m / 2.0

    def excess(radius):
        return segment_area(radius, side_m, rule) - cut

    # A semicircle (radius = half chord) removes the most; large radii remove almost nothing.
    low, high = half_chord * (1.0 + 1e-12), 1e6 * side_m
    if not excess(low) > 0.0 > excess(high):
        raise SolverError(
            f"no circular edge arc removes {removed_fraction:g} of a square of side {side_m:g} m"
        )
    return brentq(excess, low, high, xtol=1e-14, rtol=1e-14)


def square_length_deployment(
    corner_lengths_m, center_to_corner_m: float
) -> tuple[np.ndarray, np.ndarray]:
    """Table B-2: mean centre-to-corner length and its percent of the flat sheet's."""
    mean = np.asarray(corner_lengths_m, dtype=float).mean(axis=1)
    return mean, percent_of(mean, center_to_corner_m)


def square_area_table(
    tension_2t_n, area_m2, radius_m, flat_area_m2: float
) -> tuple[np.ndarray, np.ndarray]:
    """Table B-3: catenary line load N = T/R (T is half the applied 2T) and area deployed (%)."""
    tension = np.asarray(tension_2t_n, dtype=float) / 2.0
    effective = tension / np.asarray(radius_m, dtype=float)
    return effective, 100.0 * np.asarray(area_m2, dtype=float) / flat_area_m2


def interpolate_in_load(load_n, reference_load_n, reference_values) -> np.ndarray:
    """Table B-6's 'based on load': linear interpolation in the first test's load column."""
    ref_load = np.asarray(reference_load_n, dtype=float)
    ref_values = np.asarray(reference_values, dtype=float)
    keep = ~(np.isnan(ref_load) | np.isnan(ref_values))
    ref_load, ref_values = ref_load[keep], ref_values[keep]
    if np.any(np.diff(ref_load) <= 0.0):
        raise SolverError("reference loads for the interpolation are not increasing")
    load = np.asarray(load_n, dtype=float)
    if np.any((load < ref_load[0]) | (load > ref_load[-1])):
        raise SolverError(
            f"loads {load.tolist()} N fall outside the reference range "
            f"[{ref_load[0]:g}, {ref_load[-1]:g}] N: interpolation would extrapolate"
        )
    return np.interp(load, ref_load, ref_values)


def consistent_scale(inputs, printed: list[str]) -> dict:
    """The factors k for which round(k * input) prints as ``printed`` for the most rows.

    Each printed value p with last-digit quantum q admits k in [(p - q/2)/x, (p + q/2)/x].
    Returns the widest interval covered by the largest number of rows (a sweep over the
    interval ends), and that number.
    """
    events = []
    for x, text in zip(np.asarray(inputs, dtype=float), printed, strict=True):
        value = Decimal(text)
        quantum = float(Decimal(1).scaleb(value.as_tuple().exponent))
        if not x > 0.0:
            continue
        events.append(((float(value) - quantum / 2.0) / x, 0))  # opens before closes at ties
        events.append(((float(value) + quantum / 2.0) / x, 1))
    events.sort()
    best, depth, best_lo, best_hi = 0, 0, math.nan, math.nan
    for i, (k, kind) in enumerate(events):
        depth += 1 if kind == 0 else -1
        if kind == 0 and depth > best:
            best, best_lo = depth, k
            best_hi = events[i + 1][0]
    return {"rows": len(events) // 2, "covered": best, "low": best_lo, "high": best_hi}


# Slips a hand computation of an average can make, in the order `averaging_slips` lists them.
AVERAGING_SLIP_KINDS = (
    "one digit misread",
    "adjacent digits transposed",
    "digit left out",
    "reading left out",
    "reading counted twice",
    "reading of a neighbouring row",
    "reading of another column",
    "sum over another count",
    "average copied from elsewhere",
)
# How an average is turned into another unit: the mean itself, or the mean already written to
# its printed digits.
CONVERSIONS = ("exact mean", "rounded mean")


@dataclass(frozen=True)
class AveragingSlip:
    """One slip in averaging printed readings, and the average it gives.

    ``reading`` is the 1-based position of the reading the slip touches (0 when none);
    ``used`` what stood in its place (the misread or borrowed reading, the count divided by, or
    the label of the copied average; empty when the reading was left out or counted twice).
    """

    kind: str
    reading: int
    used: str
    mean: Decimal


def prints_as(value: Decimal, printed: str) -> bool:
    """``value`` rounded half up to the decimals of ``printed`` is ``printed``."""
    target = Decimal(printed)
    return value.quantize(Decimal(1).scaleb(target.as_tuple().exponent), ROUND_HALF_UP) == target


def _mean(values) -> Decimal:
    values = [Decimal(v) for v in values]
    return sum(values, Decimal(0)) / len(values)


def _digit_variants(reading: str):
    """(kind, text) of every reading one misread digit, one adjacent transposition or one left-out
    digit away from ``reading`` (the decimal point stays where it is)."""
    places = [i for i, ch in enumerate(reading) if ch.isdigit()]
    for i in places:
        for digit in "0123456789":
            if digit != reading[i]:
                yield AVERAGING_SLIP_KINDS[0], reading[:i] + digit + reading[i + 1 :]
    for a, b in itertools.pairwise(places):
        if reading[a] != reading[b]:
            swapped = list(reading)
            swapped[a], swapped[b] = swapped[b], swapped[a]
            yield AVERAGING_SLIP_KINDS[1], "".join(swapped)
    for i in places:
        shortened = (reading[:i] + reading[i + 1 :]).rstrip(".")
        if shortened.strip("."):
            yield AVERAGING_SLIP_KINDS[2], shortened


def averaging_slips(
    readings: Sequence[str],
    neighbour_rows: Sequence[Sequence[str]] = (),
    other_averages: Mapping[str, str] | None = None,
) -> list[AveragingSlip]:
    """Every average that one slip in averaging ``readings`` (printed strings) gives.

    The slips (``AVERAGING_SLIP_KINDS``): one reading with one digit misread (each digit place,
    each other value), two adjacent digits swapped or one digit left out; one reading left out
    of the average or counted twice; one reading replaced by the same column's reading of a
    neighbouring row (``neighbour_rows``, each as long as ``readings``) or by another reading of
    the row; the sum divided by one count too few or too many; and an average printed elsewhere
    (``other_averages``, label -> printed string) copied instead. Exact decimal arithmetic.
    """
    count = len(readings)
    if count < 2:
        raise ValueError(f"an average of {count} reading(s) has no slips to search")
    for row in neighbour_rows:
        if len(row) != count:
            raise ValueError(f"a neighbouring row of {len(row)} readings for a row of {count}")
    found = []

    def replaced(j: int, text: str) -> Decimal:
        return _mean([*readings[:j], text, *readings[j + 1 :]])

    for j, reading in enumerate(readings):
        for kind, text in _digit_variants(reading):
            found.append(AveragingSlip(kind, j + 1, text, replaced(j, text)))
    for j in range(count):
        found.append(
            AveragingSlip(
                AVERAGING_SLIP_KINDS[3], j + 1, "", _mean(readings[:j] + readings[j + 1 :])
            )
        )
    for j, reading in enumerate(readings):
        found.append(AveragingSlip(AVERAGING_SLIP_KINDS[4], j + 1, "", _mean([*readings, reading])))
    for row in neighbour_rows:
        for j, text in enumerate(row):
            if Decimal(text) != Decimal(readings[j]):
                found.append(AveragingSlip(AVERAGING_SLIP_KINDS[5], j + 1, text, replaced(j, text)))
    for j in range(count):
        for k, text in enumerate(readings):
            if k != j and Decimal(text) != Decimal(readings[j]):
                found.append(AveragingSlip(AVERAGING_SLIP_KINDS[6], j + 1, text, replaced(j, text)))
    total = sum((Decimal(v) for v in readings), Decimal(0))
    for divisor in (count - 1, count + 1):
        found.append(AveragingSlip(AVERAGING_SLIP_KINDS[7], 0, str(divisor), total / divisor))
    for label, text in (other_averages or {}).items():
        found.append(AveragingSlip(AVERAGING_SLIP_KINDS[8], 0, label, Decimal(text)))
    return found


def converted_average(
    mean: Decimal, printed_mean: str, factor: Decimal, conversion: str
) -> Decimal:
    """``mean`` in another unit: ``factor`` times the mean (``exact mean``) or times the mean
    written to the decimals of ``printed_mean`` (``rounded mean``)."""
    if conversion == CONVERSIONS[0]:
        return mean * factor
    if conversion == CONVERSIONS[1]:
        quantum = Decimal(1).scaleb(Decimal(printed_mean).as_tuple().exponent)
        return mean.quantize(quantum, ROUND_HALF_UP) * factor
    raise ValueError(f"unknown conversion {conversion!r}; expected one of {CONVERSIONS}")


def conversions_printing_as(
    mean: Decimal, printed_mean: str, printed_converted: str, factor: Decimal
) -> tuple[str, ...]:
    """The conversions (``CONVERSIONS``) of ``mean`` that print as ``printed_converted``."""
    return tuple(
        conversion
        for conversion in CONVERSIONS
        if prints_as(converted_average(mean, printed_mean, factor, conversion), printed_converted)
    )


def slips_reproducing(
    slips: Sequence[AveragingSlip],
    printed_mean: str,
    printed_converted: str,
    factor: Decimal,
    conversions: Sequence[str] = CONVERSIONS,
) -> list[AveragingSlip]:
    """The ``slips`` whose average prints as ``printed_mean`` and, converted by ``factor`` in one
    of ``conversions``, as ``printed_converted``: those that reproduce both printed values."""
    return [
        slip
        for slip in slips
        if prints_as(slip.mean, printed_mean)
        and set(conversions_printing_as(slip.mean, printed_mean, printed_converted, factor))
        & set(conversions)
    ]
