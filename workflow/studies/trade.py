"""The design-space study around the design: its grid, its sweep, its tables and conclusions.

Each grid point is sized with the design's basis (its material, antenna, geometry and stick
settings: :func:`stick_basis`), by :func:`lss.trade.evaluate`. The grid is built around the
design (:func:`grid_axes`): the configured spin rates, the design's stick cut into the
configured numbers of equal segments, and factors of the design's imperfection and frequency,
each axis holding the design's own value, so that the design's point (:func:`design_point`) is a
point of the grid. The tables and maps are drawn at the design's imperfection and frequency.

Standard library only (no numpy, no pandas): a sweep chunk job imports this module.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields
from typing import Any

from lss import sizing, trade
from studies.design_inputs import SECTIONS, Antenna, Geometry, Material, Spin, Stick
from studies.design_settings import TRADE_SECTIONS
from studies.stick_interface import design_stick_basis

# The sections of the design that the study reads, and the type of each.
SECTION_TYPES: dict[str, type] = {name: SECTIONS[name] for name in TRADE_SECTIONS}
# Columns that identify a grid point.
POINT_KEYS = ("spin_rate_rev_per_hr", "segment_length_m", "imperfection", "frequency_hz")


@dataclass(frozen=True)
class TradeDesign:
    """The parts of the design that the study reads."""

    antenna: Antenna
    geometry: Geometry
    material: Material
    stick: Stick
    spin: Spin


@dataclass(frozen=True)
class GridAxes:
    """The grid's axes, each sorted and holding the design's own value."""

    spin_rates_rev_per_hr: tuple[float, ...]
    segment_counts: tuple[int, ...]  # most segments first, so that lengths ascend
    segment_lengths_m: tuple[float, ...]
    imperfections: tuple[float, ...]
    frequencies_hz: tuple[float, ...]

    @property
    def points(self) -> int:
        return (
            len(self.spin_rates_rev_per_hr)
            * len(self.segment_lengths_m)
            * len(self.imperfections)
            * len(self.frequencies_hz)
        )


@dataclass(frozen=True)
class TradeInputs:
    design: TradeDesign
    basis: sizing.StickBasis  # at the design's frequency and imperfection
    settings: trade.StudySettings
    axes: GridAxes
    design_point: trade.SweepPoint
    sweep_chunks: int


@dataclass(frozen=True)
class TradeResults:
    inputs: TradeInputs
    rows: list[dict]  # the sweep: two rows a point (tube, truss), in grid order
    mass_table: list[dict]  # at the design's imperfection and frequency
    feasible: list[dict]  # per imperfection and frequency
    facts: dict[str, Any]  # the computed numbers and conclusions the report's words need


def design_from_sections(sections: Mapping[str, Mapping[str, Any]]) -> TradeDesign:
    """The :class:`TradeDesign` of the design block's :data:`SECTION_TYPES` sections (the other
    sections may be absent)."""
    return TradeDesign(
        **{
            name: kind(**{f.name: sections[name][f.name] for f in fields(kind)})
            for name, kind in SECTION_TYPES.items()
        }
    )


def stick_basis(
    design: TradeDesign, frequency_hz: float, imperfection: float, speed_of_light_m_per_s: float
) -> sizing.StickBasis:
    """The design's stick basis at a grid point's frequency and imperfection
    (:func:`studies.stick_interface.design_stick_basis`)."""
    return design_stick_basis(design, frequency_hz, imperfection, speed_of_light_m_per_s)


def study_settings(cfg: Mapping[str, Any], design: TradeDesign) -> trade.StudySettings:
    """The variants and budgets of the `trade` block, with the design's diagonal angle and
    wavelength fraction and the block's c."""
    return trade.StudySettings(
        mass_ratio_mode=cfg["mass_ratio_mode"],
        truss_load_model=cfg["truss_load_model"],
        diagonal_angle_deg=design.stick.diagonal_angle_deg,
        required_margin=cfg["required_margin_1"],
        margin_tolerance=cfg["margin_tolerance_1"],
        minimum_diameter_to_wall=cfg["minimum_diameter_to_wall_1"],
        minimum_spin_rate_rev_per_hr=cfg["minimum_spin_rate_rev_per_hr"],
        speed_of_light_m_per_s=cfg["speed_of_light_m_per_s"],
        accuracy_wavelength_fraction=design.antenna.accuracy_wavelength_fraction_1,
    )


def grid_axes(cfg: Mapping[str, Any], design: TradeDesign) -> GridAxes:
    """The configured axes around the design, each with the design's own value added (a factor
    of 1 and the design's value are one point)."""
    stick = design.geometry.stick_length_m
    counts = sorted({int(n) for n in cfg["segment_counts"]} | {design.geometry.segment_count})
    counts.reverse()
    delta, frequency = design.stick.imperfection_1, design.antenna.wave_frequency_hz
    return GridAxes(
        spin_rates_rev_per_hr=tuple(
            sorted({float(w) for w in cfg["spin_rates_rev_per_hr"]} | {design_spin_rate(design)})
        ),
        segment_counts=tuple(counts),
        segment_lengths_m=tuple(stick / n for n in counts),
        imperfections=tuple(sorted({f * delta for f in cfg["imperfection_factors_1"]} | {delta})),
        frequencies_hz=tuple(
            sorted({f * frequency for f in cfg["frequency_factors_1"]} | {frequency})
        ),
    )


def design_spin_rate(design: TradeDesign) -> float:
    return float(design.spin.spin_rate_rev_per_hr)


def design_point(design: TradeDesign) -> trade.SweepPoint:
    """The design's own point: its spin rate, its segment (the stick over the segment count, as
    the grid cuts it), its imperfection and frequency."""
    geometry = design.geometry
    return trade.SweepPoint(
        design_spin_rate(design),
        geometry.stick_length_m / geometry.segment_count,
        float(design.stick.imperfection_1),
        float(design.antenna.wave_frequency_hz),
    )


def build_inputs(cfg: Mapping[str, Any], sections: Mapping[str, Mapping[str, Any]]) -> TradeInputs:
    """The study's inputs from the `trade` block and the design's :data:`SECTION_TYPES`."""
    design = design_from_sections(sections)
    point = design_point(design)
    return TradeInputs(
        design=design,
        basis=stick_basis(
            design, point.frequency_hz, point.imperfection, cfg["speed_of_light_m_per_s"]
        ),
        settings=study_settings(cfg, design),
        axes=grid_axes(cfg, design),
        design_point=point,
        sweep_chunks=int(cfg["sweep_chunks"]),
    )


def grid(inputs: TradeInputs) -> list[trade.SweepPoint]:
    axes = inputs.axes
    return trade.sweep_grid(
        axes.spin_rates_rev_per_hr,
        axes.segment_lengths_m,
        axes.imperfections,
        axes.frequencies_hz,
    )


def sweep_chunk(inputs: TradeInputs, index: int) -> list[dict]:
    """The rows of the ``index``-th of the grid's :attr:`TradeInputs.sweep_chunks` chunks."""
    points = trade.chunk(grid(inputs), inputs.sweep_chunks, index)
    return [row for point in points for row in trade.evaluate(inputs.basis, point, inputs.settings)]


def sweep(inputs: TradeInputs) -> list[dict]:
    """Every chunk's rows, in grid order (what the chunk jobs give together)."""
    return [row for index in range(inputs.sweep_chunks) for row in sweep_chunk(inputs, index)]


# The chunk files carry a point's labels at the precision of the writers (6 significant
# digits): a row belongs to the grid point its labels round to.
LABEL_RELATIVE_TOLERANCE = 1e-5
# Row fields that a point without a design leaves empty (JSON null).
NUMERIC_FIELDS = ("mass_kg", "width_m", "mass_ratio", "margin", "bays", "smallest_diameter_m")


def merge_chunks(inputs: TradeInputs, chunks: Sequence[Mapping[str, Any]]) -> list[dict]:
    """The chunk jobs' rows in grid order, once each check that they cover the grid exactly;
    each row labelled with its grid point's exact values, empty numbers as NaN."""
    if sorted(c["chunk"] for c in chunks) != list(range(inputs.sweep_chunks)):
        raise ValueError("the sweep chunks do not cover 0..sweep_chunks-1 once")
    rows = [dict(row) for c in sorted(chunks, key=lambda c: c["chunk"]) for row in c["rows"]]
    expected = [(p, shape) for p in grid(inputs) for shape in trade.SHAPES]
    if len(rows) != len(expected):
        raise ValueError(f"the chunks hold {len(rows)} rows, the grid needs {len(expected)}")
    for row, (point, shape) in zip(rows, expected, strict=True):
        exact = {k: getattr(point, k) for k in POINT_KEYS}
        if row["shape"] != shape or not all(
            math.isclose(row[k], v, rel_tol=LABEL_RELATIVE_TOLERANCE) for k, v in exact.items()
        ):
            raise ValueError(f"a chunk row {row} is not the grid's point {exact}, {shape}")
        row.update(exact)
        row.update({k: math.nan for k in NUMERIC_FIELDS if row[k] is None})
        row["reason"] = row["reason"] or ""
    return rows


def _at(rows: Sequence[dict], **values) -> list[dict]:
    return [row for row in rows if all(row[k] == v for k, v in values.items())]


def at_design_plane(inputs: TradeInputs, rows: Sequence[dict]) -> list[dict]:
    """The rows at the design's imperfection and frequency (the plane the tables draw)."""
    point = inputs.design_point
    return _at(rows, imperfection=point.imperfection, frequency_hz=point.frequency_hz)


def lightest_per_point(rows: Sequence[dict]) -> list[dict]:
    """The lighter feasible shape at each grid point, in grid order (points with none dropped)."""
    best: dict[tuple, dict] = {}
    for row in rows:
        key = tuple(row[k] for k in POINT_KEYS)
        if row["feasible"] and (key not in best or row["mass_kg"] < best[key]["mass_kg"]):
            best[key] = row
    return list(best.values())


def mass_table(inputs: TradeInputs, rows: Sequence[dict]) -> list[dict]:
    """Rows: spin rate; per segment length: the lighter feasible mass and its shape, at the
    design's imperfection and frequency; ``design_*`` mark the design's row and column."""
    best = {
        (row["spin_rate_rev_per_hr"], row["segment_length_m"]): row
        for row in lightest_per_point(at_design_plane(inputs, rows))
    }
    point = inputs.design_point
    table = []
    for rate in inputs.axes.spin_rates_rev_per_hr:
        entry: dict[str, Any] = {
            "spin_rate_rev_per_hr": rate,
            "design_spin_rate": rate == point.spin_rate_rev_per_hr,
        }
        for length in inputs.axes.segment_lengths_m:
            hit = best.get((rate, length))
            entry[f"mass_kg_{length:g}"] = hit["mass_kg"] if hit else math.nan
            entry[f"shape_{length:g}"] = hit["shape"] if hit else ""
        table.append(entry)
    return table


def feasibility_summary(inputs: TradeInputs, rows: Sequence[dict]) -> list[dict]:
    """Per imperfection and frequency: feasible points and shapes, and the lightest stick."""
    point = inputs.design_point
    summary = []
    for delta in inputs.axes.imperfections:
        for frequency in inputs.axes.frequencies_hz:
            group = _at(rows, imperfection=delta, frequency_hz=frequency)
            best = trade.lightest(group)
            summary.append(
                {
                    "imperfection": delta,
                    "frequency_hz": frequency,
                    "at_design": delta == point.imperfection and frequency == point.frequency_hz,
                    "points": len(group) // len(trade.SHAPES),
                    "feasible_points": len(lightest_per_point(group)),
                    "tube_feasible": sum(r["feasible"] for r in group if r["shape"] == "tube"),
                    "truss_feasible": sum(r["feasible"] for r in group if r["shape"] == "truss"),
                    "lightest_shape": best["shape"] if best else "",
                    "lightest_spin_rate_rev_per_hr": (
                        best["spin_rate_rev_per_hr"] if best else math.nan
                    ),
                    "lightest_segment_length_m": best["segment_length_m"] if best else math.nan,
                    "lightest_mass_kg": best["mass_kg"] if best else math.nan,
                }
            )
    return summary


def _same_point(row: Mapping, other: Mapping | None) -> bool:
    return other is not None and all(row[k] == other[k] for k in (*POINT_KEYS, "shape"))


def conclusions(inputs: TradeInputs, rows: Sequence[dict]) -> dict[str, Any]:
    """What the report concludes, computed: the lightest feasible stick at the design's
    imperfection and frequency, how the design's own point (in its own construction) fares
    against each budget, where each shape wins, and whether the thin-wall bound moves the
    optimum."""
    point = inputs.design_point
    plane = at_design_plane(inputs, rows)
    lightest = trade.lightest(plane)
    # the optimum the two budgets alone would give (the sizing's minimum, buildable or not)
    candidates = [
        row for row in plane if row["sized"] and row["meets_margin"] and row["above_pointing_floor"]
    ]
    unbounded = min(candidates, key=lambda row: row["mass_kg"]) if candidates else None
    here = {row["shape"]: row for row in _at(rows, **{k: getattr(point, k) for k in POINT_KEYS})}
    own = here[inputs.design.stick.construction]
    other = here[next(s for s in trade.SHAPES if s != own["shape"])]
    winners = [row["shape"] for row in lightest_per_point(plane)]
    thin_wall_rejects = [
        row for row in plane if row["sized"] and not row["thin_walled"] and row["shape"] == "truss"
    ]
    return {
        "points": len(rows) // len(trade.SHAPES),
        "feasible_points": len(lightest_per_point(rows)),
        "lightest": lightest,
        "unbounded_lightest": unbounded,
        "bound_moves_optimum": lightest is not None
        and unbounded is not None
        and not _same_point(lightest, unbounded),
        "design_row": own,
        "design_other_shape_row": other,
        "design_is_lightest": _same_point(own, lightest),
        "design_other_shape_lighter": bool(
            other["feasible"] and (not own["feasible"] or other["mass_kg"] < own["mass_kg"])
        ),
        "tube_wins": winners.count("tube"),
        "truss_wins": winners.count("truss"),
        "thin_wall_truss_rejects": len(thin_wall_rejects),
    }


def run(inputs: TradeInputs, rows: Sequence[dict]) -> TradeResults:
    """The tables and conclusions of a sweep (:func:`sweep`, or the merged chunk jobs)."""
    rows = list(rows)
    return TradeResults(
        inputs=inputs,
        rows=rows,
        mass_table=mass_table(inputs, rows),
        feasible=feasibility_summary(inputs, rows),
        facts=conclusions(inputs, rows),
    )
