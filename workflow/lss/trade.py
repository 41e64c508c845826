"""Design-space study of the antenna sticks: mass and feasibility over a grid of design drivers.

The grid is spin rate x segment length x imperfection x antenna frequency. Each point is sized
with :mod:`lss.sizing` (tube and truss), and judged against two budgets and the domain of the
sizing model:

- accuracy: the displacement error that the design commits with its *actual* mass per length
  (stick plus elements) and actual EI stays below the allowed error, i.e. the achieved margin
  ``lss.sizing.achieved_margin`` is at least ``required_margin``;
- pointing: the spin rate is at least the floor that keeps the spin axis stiff enough for the
  pointing requirement (seed 000 ch. 1 gives 1 rev/hr).

- buildability: every tube (the stick, or each truss rod) is thin-walled, D/t at least
  ``minimum_diameter_to_wall``, since the sizing's I/A = D^2/8 assumes it; a truss rod thinner
  than that does not have the stiffness the sizing gave it.

A design the sizing equations cannot produce (a truss with no whole bay in the segment) is
infeasible with that reason. The grid is split into contiguous chunks so that each chunk is one
job; the rows of a point do not depend on which chunk evaluates it.

SI inside; spin rates enter in rev/hr only as the grid's labels.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

from lss import sizing
from lss.errors import DesignError
from lss.units import rev_per_hr_to_rad_s

SHAPES = ("tube", "truss")
ROW_COLUMNS = (
    "spin_rate_rev_per_hr",
    "segment_length_m",
    "imperfection",
    "frequency_hz",
    "shape",
    "segments",
    "allowed_error_m",
    "mass_kg",
    "width_m",
    "mass_ratio",
    "margin",
    "bays",
    "smallest_diameter_m",
    "sized",
    "meets_margin",
    "thin_walled",
    "above_pointing_floor",
    "feasible",
    "reason",
)


@dataclass(frozen=True)
class SweepPoint:
    spin_rate_rev_per_hr: float
    segment_length_m: float
    imperfection: float
    frequency_hz: float


@dataclass(frozen=True)
class StudySettings:
    """How each point is sized and judged: the study's variants and budgets, with the diagonal
    angle, the wavelength fraction and c of the basis the points are sized on (SI)."""

    mass_ratio_mode: str
    truss_load_model: str
    diagonal_angle_deg: float
    required_margin: float
    margin_tolerance: float  # relative slack on the margin (the bisection's last digit)
    minimum_diameter_to_wall: float  # thin-walled formulas (I/A = D^2/8) hold only for D >> t
    minimum_spin_rate_rev_per_hr: float
    speed_of_light_m_per_s: float
    accuracy_wavelength_fraction: float


def sweep_grid(
    spin_rates_rev_per_hr: Sequence[float],
    segment_lengths_m: Sequence[float],
    imperfections: Sequence[float],
    frequencies_hz: Sequence[float],
) -> list[SweepPoint]:
    """Every combination, in a fixed order (spin rate slowest, frequency fastest)."""
    return [
        SweepPoint(float(w), float(length), float(d), float(f))
        for w, length, d, f in itertools.product(
            sorted(spin_rates_rev_per_hr),
            sorted(segment_lengths_m),
            sorted(imperfections),
            sorted(frequencies_hz),
        )
    ]


def chunk(points: Sequence, chunks: int, index: int) -> list:
    """The ``index``-th of ``chunks`` contiguous, near-equal slices (sizes differ by at most 1)."""
    if chunks < 1 or not 0 <= index < chunks:
        raise ValueError(f"chunk index {index} outside 0..{chunks - 1}")
    size, extra = divmod(len(points), chunks)
    start = index * size + min(index, extra)
    stop = start + size + (1 if index < extra else 0)
    return list(points[start:stop])


def _design(basis, point: SweepPoint, shape: str, settings: StudySettings):
    spin = rev_per_hr_to_rad_s(point.spin_rate_rev_per_hr)
    if shape == "tube":
        return sizing.design_tube(basis, spin, point.segment_length_m, settings.mass_ratio_mode)
    return sizing.design_truss(
        basis,
        spin,
        point.segment_length_m,
        settings.diagonal_angle_deg,
        settings.mass_ratio_mode,
        load_model=settings.truss_load_model,
    )


def evaluate(base: sizing.StickBasis, point: SweepPoint, settings: StudySettings) -> list[dict]:
    """One row per shape: the design's mass, size and margins, and whether it is feasible."""
    basis = replace(
        base,
        imperfection=point.imperfection,
        allowed_error_m=sizing.allowed_displacement_error(
            settings.speed_of_light_m_per_s,
            point.frequency_hz,
            settings.accuracy_wavelength_fraction,
        ),
    )
    above_floor = point.spin_rate_rev_per_hr >= settings.minimum_spin_rate_rev_per_hr
    rows = []
    for shape in SHAPES:
        row = {
            "spin_rate_rev_per_hr": point.spin_rate_rev_per_hr,
            "segment_length_m": point.segment_length_m,
            "imperfection": point.imperfection,
            "frequency_hz": point.frequency_hz,
            "shape": shape,
            "segments": basis.stick_length_m / point.segment_length_m,
            "allowed_error_m": basis.allowed_error_m,
        }
        try:
            design = _design(basis, point, shape, settings)
        except DesignError as error:
            rows.append(
                row
                | _empty()
                | {
                    "sized": False,
                    "meets_margin": False,
                    "thin_walled": False,
                    "above_pointing_floor": above_floor,
                    "feasible": False,
                    "reason": f"no design: {error}",
                }
            )
            continue
        margin = sizing.achieved_margin(basis, design)
        smallest = smallest_diameter_m(design)
        meets_margin = margin >= settings.required_margin * (1.0 - settings.margin_tolerance)
        thin_walled = smallest >= settings.minimum_diameter_to_wall * design.t_m
        reasons = []
        if not meets_margin:
            reasons.append(f"accuracy margin {margin:.4g} < {settings.required_margin:.4g}")
        if not thin_walled:
            reasons.append(
                f"thinnest tube D/t = {smallest / design.t_m:.3g} < "
                f"{settings.minimum_diameter_to_wall:.3g} (not thin-walled)"
            )
        if not above_floor:
            reasons.append(
                f"spin {point.spin_rate_rev_per_hr:.4g} rev/hr below the pointing floor "
                f"{settings.minimum_spin_rate_rev_per_hr:.4g}"
            )
        row |= {
            "mass_kg": design.mass_kg,
            "width_m": design.H_m,
            "mass_ratio": design.mass_ratio,
            "margin": margin,
            "bays": getattr(design, "bays", math.nan),
            "smallest_diameter_m": smallest,
            "sized": True,
            "meets_margin": meets_margin,
            "thin_walled": thin_walled,
            "above_pointing_floor": above_floor,
            "feasible": not reasons,
            "reason": "; ".join(reasons),
        }
        rows.append(row)
    return rows


def _empty() -> dict:
    return {
        "mass_kg": math.nan,
        "width_m": math.nan,
        "mass_ratio": math.nan,
        "margin": math.nan,
        "bays": math.nan,
        "smallest_diameter_m": math.nan,
    }


def smallest_diameter_m(design: sizing.Design) -> float:
    """The thinnest tube of the design: the stick itself, or the truss's thinner rod."""
    if isinstance(design, sizing.TrussDesign):
        return min(design.D_longeron_m, design.D_diagonal_m)
    return design.H_m


def lightest(rows: Sequence[dict]) -> dict | None:
    """The feasible row of least mass (ties: the earlier row), or None if none is feasible."""
    best = None
    for row in rows:
        if row["feasible"] and (best is None or row["mass_kg"] < best["mass_kg"]):
            best = row
    return best
