"""Searches over the inputs and readings of seed 000 ch. 2: which of them reproduce the printed
cells of Tables 2-1 and 2-2.

Pure functions of the sizing block (a mapping of its keys, as config/config.yaml holds them)
and the printed values: the tables' grid of designs, its cells under the scorer's printed-digit
rule, the variant study (one input moved, or another reading of an equation), the
intermediate roundings a hand computation might have made, and the integer diagonal angle.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace

from lss import sizing
from lss.errors import DesignError
from lss.units import rev_per_hr_to_rad_s, to_si
from pipeline.scoring import printed_decimal, rounds_to_printed

# the published ids of the tables: t21 (tube) and t22 (truss), and the width each prints
TABLE_OF_SHAPE = {"tube": "t21", "truss": "t22"}
WIDTH_KEY = {"tube": "H", "truss": "Hs"}

Design = sizing.TubeDesign | sizing.TrussDesign
# (shape, segment length 2L in m, spin rate in rev/hr) -> the design, None where no truss fits
Grid = dict[tuple[str, float, float], Design | None]

# the scalar inputs the variant study moves by its relative step (config keys)
PERTURBED_INPUTS = (
    "element_mass_per_length_kg_per_m",
    "radius_m",
    "imperfection_1",
    "wall_thickness_m",
    "wave_frequency_hz",
    "diagonal_angle_deg",
    "load_margin_1",
    "buckling_safety_factor_1",
)
BAY_ROUNDING_VARIANTS = ("nearest", "ceil")


@dataclass(frozen=True)
class GridSettings:
    """The grid of Tables 2-1 and 2-2 and the options every design of it is sized with."""

    spin_rates_rev_per_hr: tuple[float, ...]
    segment_lengths_m: tuple[float, ...]
    mass_ratio_mode: str
    diagonal_angle_deg: float
    truss_load_model: str


def grid_settings(block: Mapping) -> GridSettings:
    """The grid settings of a sizing block."""
    return GridSettings(
        spin_rates_rev_per_hr=tuple(block["spin_rates_rev_per_hr"]),
        segment_lengths_m=tuple(block["segment_lengths_m"]),
        mass_ratio_mode=block["mass_ratio_mode"],
        diagonal_angle_deg=block["diagonal_angle_deg"],
        truss_load_model=block["truss_load_model"],
    )


def grid(
    settings: GridSettings,
    basis: sizing.StickBasis,
    *,
    mode: str | None = None,
    phi_deg: float | None = None,
    bay_rounding: str = "floor",
    load_model: str | None = None,
) -> Grid:
    """Tube and truss designs on the tables' grid; ``mode``, ``phi_deg`` and ``load_model``
    replace the settings' options when given."""
    mode = mode or settings.mass_ratio_mode
    load_model = load_model or settings.truss_load_model
    phi_deg = settings.diagonal_angle_deg if phi_deg is None else phi_deg
    designs: Grid = {}
    for rate in settings.spin_rates_rev_per_hr:
        spin = rev_per_hr_to_rad_s(rate)
        for length in settings.segment_lengths_m:
            designs["tube", length, rate] = sizing.design_tube(basis, spin, length, mode)
            try:
                designs["truss", length, rate] = sizing.design_truss(
                    basis, spin, length, phi_deg, mode, bay_rounding, load_model
                )
            except DesignError:
                designs["truss", length, rate] = None
    return designs


def cell_id(shape: str, quantity: str, length: float, rate: float) -> str:
    """The published id of a table cell: ``t22_ms_250_08`` is the truss mass at 2L = 250 m and
    8 rev/hr."""
    return f"{TABLE_OF_SHAPE[shape]}_{quantity}_{length:g}_{rate:02g}"


def cell_values(designs: Grid) -> dict[str, float]:
    """{published id: value in the published unit} for every grid cell (NaN where no truss
    fits)."""
    values = {}
    for (shape, length, rate), design in designs.items():
        mass = design.mass_kg if design else math.nan
        width = design.H_m if design else math.nan
        values[cell_id(shape, "ms", length, rate)] = mass
        values[cell_id(shape, WIDTH_KEY[shape], length, rate)] = width
    return values


def count_matches(
    values: Mapping[str, float], printed: Mapping[str, str], prefix: str = ""
) -> tuple[int, int]:
    """(cells that round to their printed digits, cells printed) among the ids starting with
    ``prefix``."""
    ids = [i for i in values if i in printed and i.startswith(prefix)]
    return sum(rounds_to_printed(values[i], printed[i]) for i in ids), len(ids)


def matched_cells(name: str, designs: Grid, printed: Mapping[str, str]) -> dict:
    """One row of the variant study: the cells of each table that a grid reproduces."""
    values = cell_values(designs)
    tube, n_tube = count_matches(values, printed, TABLE_OF_SHAPE["tube"])
    truss, n_truss = count_matches(values, printed, TABLE_OF_SHAPE["truss"])
    return {
        "variant": name,
        "tube_cells": tube,
        "truss_cells": truss,
        "matched": tube + truss,
        "cells": n_tube + n_truss,
    }


def variant_study(
    block: Mapping, basis: sizing.StickBasis, printed: Mapping[str, str]
) -> list[dict]:
    """Which inputs reproduce the tables: the cells matched under the configured inputs
    (``found``, first) and under each alternative, one input moved by the relative step
    (``<key>-``, ``<key>+``) or another reading of an equation, in the order of the table."""
    settings = grid_settings(block)
    step = block["variant_relative_step_1"]
    rows = [matched_cells("found", grid(settings, basis), printed)]
    for key in PERTURBED_INPUTS:
        for sign in (-1, 1):
            varied = {**block, key: block[key] * (1 + sign * step)}
            designs = grid(grid_settings(varied), sizing.basis_from_config(varied))
            rows.append(matched_cells(f"{key}{'-' if sign < 0 else '+'}", designs, printed))
    unrounded = sizing.basis_from_config({**block, "specific_stiffness_significant_digits": 0})
    rows.append(matched_cells("specific-stiffness-unrounded", grid(settings, unrounded), printed))
    printed_ratio = float(printed_decimal(printed["s22_specific_stiffness"]))
    as_printed = replace(basis, specific_stiffness_m2_per_s2=printed_ratio)
    rows.append(matched_cells("specific-stiffness-as-printed", grid(settings, as_printed), printed))
    exact_c = sizing.basis_from_config(
        {**block, "speed_of_light_m_per_s": to_si(1.0, "speed_of_light", "m/s")}
    )
    rows.append(matched_cells("speed-of-light-exact", grid(settings, exact_c), printed))
    for mode in sizing.MASS_RATIO_MODES:
        if mode != settings.mass_ratio_mode:
            designs = grid(settings, basis, mode=mode)
            rows.append(matched_cells(f"mass-ratio-{mode}", designs, printed))
    for model in sizing.LOAD_MODELS:
        if model != settings.truss_load_model:
            designs = grid(settings, basis, load_model=model)
            rows.append(matched_cells(f"truss-load-{model}", designs, printed))
    for rounding in BAY_ROUNDING_VARIANTS:
        designs = grid(settings, basis, bay_rounding=rounding)
        rows.append(matched_cells(f"bays-{rounding}", designs, printed))
    return rows


def significant(value: float, digits: int) -> float:
    """``value`` rounded to ``digits`` significant digits."""
    return float(f"{value:.{digits}g}")


@dataclass(frozen=True)
class IntermediateRounding:
    """One intermediate value a hand or calculator computation of the tables might have
    rounded: the spin rate (rad/s) or the mass ratio m_r, to significant digits or decimals."""

    quantity: str  # "spin" or "mass_ratio"
    digits: int
    decimals: bool = False  # round to ``digits`` decimals instead of significant digits

    def apply(self, value: float) -> float:
        return round(value, self.digits) if self.decimals else significant(value, self.digits)


def unchanged(value: float) -> float:
    return value


# each applied alone to the tables' procedure (m_r by a single update)
INTERMEDIATE_ROUNDINGS = {
    "spin-4-digits": IntermediateRounding("spin", 4),
    "spin-5-digits": IntermediateRounding("spin", 5),
    "mass-ratio-3-digits": IntermediateRounding("mass_ratio", 3),
    "mass-ratio-4-digits": IntermediateRounding("mass_ratio", 4),
    "mass-ratio-3-decimals": IntermediateRounding("mass_ratio", 3, decimals=True),
}


def rounded_truss_masses(
    settings: GridSettings, basis: sizing.StickBasis, rounding: IntermediateRounding
) -> dict[str, float]:
    """Table 2-2's masses, m_r by a single update, with one intermediate value rounded."""
    spin_rounding = rounding.apply if rounding.quantity == "spin" else unchanged
    ratio_rounding = rounding.apply if rounding.quantity == "mass_ratio" else unchanged
    phi = settings.diagonal_angle_deg
    cells = {}
    for rate in settings.spin_rates_rev_per_hr:
        spin = spin_rounding(rev_per_hr_to_rad_s(rate))
        for length in settings.segment_lengths_m:
            try:
                first = sizing.truss_design(basis, spin, length, phi, 0.0)
                ratio = ratio_rounding(basis.element_mass_kg / first.mass_kg)
                mass = sizing.truss_design(basis, spin, length, phi, ratio).mass_kg
            except DesignError:
                mass = math.nan
            cells[cell_id("truss", "ms", length, rate)] = mass
    return cells


def intermediate_rounding_study(
    settings: GridSettings, basis: sizing.StickBasis, printed: Mapping[str, str]
) -> tuple[dict[str, dict[str, float]], dict[str, tuple[int, int]]]:
    """Table 2-2 masses under each of :data:`INTERMEDIATE_ROUNDINGS`: {name: {cell id: mass}},
    and {name: (mass cells of the table reproduced, mass cells printed)}."""
    masses, matched = {}, {}
    for name, rounding in INTERMEDIATE_ROUNDINGS.items():
        masses[name] = rounded_truss_masses(settings, basis, rounding)
        matched[name] = count_matches(masses[name], printed, TABLE_OF_SHAPE["truss"])
    return masses, matched


def identify_angle(
    settings: GridSettings,
    basis: sizing.StickBasis,
    printed: Mapping[str, str],
    search_deg: tuple[float, float],
) -> tuple[float, int, list[tuple[int, float]]]:
    """The integer diagonal angle in ``search_deg`` that reproduces the most Table 2-2 cells
    (the largest of equals), their number, and (cells, angle) of every angle searched."""
    low, high = search_deg
    scores = []
    for angle in range(math.ceil(low), math.floor(high) + 1):
        values = cell_values(grid(settings, basis, phi_deg=float(angle)))
        scores.append((count_matches(values, printed, TABLE_OF_SHAPE["truss"])[0], float(angle)))
    best = max(scores)
    return best[1], best[0], scores
