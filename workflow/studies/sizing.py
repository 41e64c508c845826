"""Stage `sizing` as a study: antenna sticks sized for displacement accuracy (seed 000 ch. 2,
sec. 4.2), from the sizing block, the selected spin rate and the printed values to the results.

`build_inputs` reads the config block, the spin selection (``results/spin/selection.json``) and
the printed values; `run` sizes the grid of Tables 2-1 and 2-2 (the m_r and load options), the
Section 4.2 designs at the selected spin rate, the searches of :mod:`studies.sizing_variants`,
the chapter-2 introduction's nominal-deflection example, the segment-count study and the stick
design handed downstream. No file I/O, no LaTeX, no plotting.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from decimal import Decimal

import numpy as np

from lss import sizing
from lss.errors import DesignError
from lss.units import rev_per_hr_to_rad_s
from pipeline.scoring import printed_decimal, rounds_to_printed
from studies import stick_interface
from studies.sizing_variants import (
    INTERMEDIATE_ROUNDINGS,
    PERTURBED_INPUTS,
    Grid,
    GridSettings,
    cell_values,
    count_matches,
    grid,
    grid_settings,
    identify_angle,
    intermediate_rounding_study,
    variant_study,
)

Design = sizing.TubeDesign | sizing.TrussDesign
GyrationCurve = tuple[float, list[float]]  # imperfection delta, I0/A_s at each length


@dataclass(frozen=True)
class SizingInputs:
    """The study's inputs: the sizing block (the variant study moves its keys), the stick basis
    and grid it describes, the selected spin rate and the printed values."""

    block: Mapping
    basis: sizing.StickBasis
    settings: GridSettings
    printed: Mapping[str, str]
    spin_rate_rad_s: float
    spin_rate_rev_per_hr: float

    @property
    def design_segment_length_m(self) -> float:
        return self.block["design_segment_length_m"]

    @property
    def minimum_spin_rate_rev_per_hr(self) -> float:
        return self.block["minimum_spin_rate_rev_per_hr"]


def build_inputs(block: Mapping, selection: Mapping, printed: Mapping[str, str]) -> SizingInputs:
    """The inputs from the sizing block, the spin selection (its ``spin_rate_rad_s`` and
    ``spin_rate_rev_per_hr``) and {published id: value as printed}."""
    return SizingInputs(
        block=dict(block),
        basis=sizing.basis_from_config(block),
        settings=grid_settings(block),
        printed=dict(printed),
        spin_rate_rad_s=float(selection["spin_rate_rad_s"]),
        spin_rate_rev_per_hr=float(selection["spin_rate_rev_per_hr"]),
    )


@dataclass(frozen=True)
class SectionDesigns:
    """The Section 4.2 designs at the selected spin rate and the design 2L, by m_r option."""

    tube: sizing.TubeDesign  # m_r as configured
    truss: sizing.TrussDesign
    tube_fixed_point: sizing.TubeDesign
    truss_fixed_point: sizing.TrussDesign
    tube_no_elements: sizing.TubeDesign  # m_r = 0
    truss_no_elements: sizing.TrussDesign
    truss_consistent: sizing.TrussDesign  # converged m_r, actual A_s, whole-stick loads


@dataclass(frozen=True)
class ScoredValue:
    """A reproduced published value, with the ledger entry that explains a disagreement (empty
    when the value matches) and what the entry's explanation admits of the value: the readings
    it searched (``readings``, the printed value lies beyond them all), or how far, in units of
    the last printed digit, an intermediate rounding moves the value (``shift_units``)."""

    id: str
    reproduced: float
    ledger: str = ""
    readings: tuple[float, ...] = ()
    shift_units: float | None = None


@dataclass(frozen=True)
class NominalDeflection:
    """The chapter-2 introduction's tube sized on the whole deflection, and the search over
    the readings of its example."""

    at_selected: sizing.TubeDesign
    at_minimum: sizing.TubeDesign
    at_double_length: sizing.TubeDesign
    rate_for_printed_rev_per_hr: float
    readings: list[dict]
    hits: list[dict]  # readings that give the printed width
    nearest: dict
    same_stick_widths_m: tuple[float, ...]  # the design 2L, margin and m_r at every rate


@dataclass(frozen=True)
class SizingResults:
    """Everything the stage shows: the grids and their cells, the Section 4.2 designs and their
    checks, the searches, the sub-studies, the interface record, the scored values and
    ``facts`` (the computed numbers the ledger's and notes' words and the macros are filled
    from). Masses in kg, lengths in m, spin rates in rev/hr where the name says so."""

    # the grid of Tables 2-1 and 2-2: (shape, 2L m, rev/hr) -> design, m_r as configured,
    # converged, and converged with the consistent truss loads
    designs: Grid
    converged: Grid
    consistent: Grid
    settings: GridSettings
    printed: Mapping[str, str]
    design_rows: dict[str, list[dict]]  # the three grids as records: designs, converged, ...
    cell_values: dict[str, float]  # published id -> value of the configured grid
    section: SectionDesigns
    achieved_margins: dict[str, float]  # design name of ``section`` -> displacement margin
    buckling_factors: dict[str, tuple[float, float]]  # truss name -> (longeron, diagonal)
    variants: list[dict]  # the variant study's rows, ``found`` first
    rounding_masses: dict[str, dict[str, float]]
    rounding_matched: dict[str, tuple[int, int]]
    angle_found_deg: float
    angle_cells: int
    boundary_cells: list[dict]  # cells within one unit of their print that do not round to it
    segments: list[dict]  # stick mass against the number of segments
    joint_tube_kg: float
    joint_truss_kg: float
    gyration_lengths_m: np.ndarray  # Figure 2-2's abscissa
    gyration_curves: list[GyrationCurve]
    # (shape, 2L) -> mass change (%) of the converged m_r against the configured, by spin rate
    mass_ratio_change: dict[tuple[str, float], list[float]]
    stick_design: dict  # the interface record of results/sizing/stick_design.json
    tube_minimum_spin: sizing.TubeDesign  # the design 2L at the minimum spin rate (ch. 1)
    nominal: NominalDeflection
    unrounded_ratio: float  # E0/rho_s of the stated inputs, unrounded (m2/s2)
    # truss cells whose bay count the unrounded ratio changes
    bay_flips: list[dict]
    thickness_error_percent: float  # error in I from the wall-thickness tolerance (%)
    scored: list[ScoredValue]
    facts: dict = field(default_factory=dict)


# ------------------------------------------------------------------------ sub-studies
def design_rows(designs: Mapping, basis: sizing.StickBasis) -> list[dict]:
    """Every design of a grid, one record each (by shape, 2L, spin rate), with its checks at
    its actual mass: the displacement margin and, for a truss, the Euler factors."""
    rows = []
    for (shape, length, rate), design in sorted(designs.items(), key=lambda kv: kv[0]):
        if design is None:
            continue
        row = {
            "shape": shape,
            "segment_length_m": length,
            "spin_rate_rev_per_hr": rate,
            "mass_ratio": design.mass_ratio,
            "H_m": design.H_m,
            "mass_kg": design.mass_kg,
            "A_m2": design.A_m2,
            "I_m4": design.I_m4,
            "achieved_margin": sizing.achieved_margin(basis, design),
        }
        if shape == "truss":
            longeron_factor, diagonal_factor = sizing.achieved_buckling_factors(basis, design)
            row.update(
                longeron_factor=longeron_factor,
                diagonal_factor=diagonal_factor,
                bays=design.bays,
                H_required_m=design.H_required_m,
                D_longeron_m=design.D_longeron_m,
                D_diagonal_m=design.D_diagonal_m,
            )
        rows.append(row)
    return rows


def section_designs(inputs: SizingInputs) -> SectionDesigns:
    basis, spin = inputs.basis, inputs.spin_rate_rad_s
    length, phi = inputs.design_segment_length_m, inputs.settings.diagonal_angle_deg
    mode, load_model = inputs.settings.mass_ratio_mode, inputs.settings.truss_load_model

    def truss(mass_ratio_mode: str, model: str = load_model) -> sizing.TrussDesign:
        return sizing.design_truss(basis, spin, length, phi, mass_ratio_mode, load_model=model)

    return SectionDesigns(
        tube=sizing.design_tube(basis, spin, length, mode),
        truss=truss(mode),
        tube_fixed_point=sizing.design_tube(basis, spin, length, "fixed_point"),
        truss_fixed_point=truss("fixed_point"),
        tube_no_elements=sizing.design_tube(basis, spin, length, "none"),
        truss_no_elements=truss("none"),
        truss_consistent=truss("fixed_point", "consistent"),
    )


def segment_study(inputs: SizingInputs) -> tuple[list[dict], float, float]:
    """Stick mass against the number of equal segments at the selected spin rate, with and
    without a joint mass calibrated as the thesis's joint allowance at its own design and then
    held per joint: (rows, tube joint kg, truss joint kg)."""
    block, basis, spin = inputs.block, inputs.basis, inputs.spin_rate_rad_s
    mode, phi = inputs.settings.mass_ratio_mode, inputs.settings.diagonal_angle_deg
    load_model = inputs.settings.truss_load_model
    design_length = inputs.design_segment_length_m
    design_count = basis.stick_length_m / design_length
    tube_ref = sizing.design_tube(basis, spin, design_length, mode)
    truss_ref = sizing.design_truss(basis, spin, design_length, phi, mode, load_model=load_model)
    joint_tube = block["joint_mass_fraction_1"] * tube_ref.mass_kg / (design_count + 1)
    joint_truss = block["joint_mass_fraction_1"] * truss_ref.mass_kg / (design_count + 1)
    rows = []
    for count in block["segment_counts"]:
        length = sizing.segment_length_for_count(basis, count)
        tube = sizing.design_tube(basis, spin, length, mode).mass_kg
        try:
            truss = sizing.design_truss(
                basis, spin, length, phi, mode, load_model=load_model
            ).mass_kg
        except DesignError:
            truss = math.nan
        rows.append(
            {
                "segments": count,
                "segment_length_m": length,
                "tube_kg": tube,
                "truss_kg": truss,
                "tube_with_joints_kg": sizing.mass_with_joints(tube, count, joint_tube),
                "truss_with_joints_kg": sizing.mass_with_joints(truss, count, joint_truss),
            }
        )
    return rows, joint_tube, joint_truss


def gyration_curves(inputs: SizingInputs) -> tuple[np.ndarray, list[GyrationCurve]]:
    """Figure 2-2: the required I0/A_s (Eq 2.6, m_r = 0) against 2L at the minimum spin rate,
    one curve per imperfection of the figure."""
    block = inputs.block
    spin = rev_per_hr_to_rad_s(inputs.minimum_spin_rate_rev_per_hr)
    lengths = np.linspace(*block["figure_segment_length_range_m"], 200)
    curves = []
    for delta in block["figure_imperfections_1"]:
        varied = replace(inputs.basis, imperfection=delta)
        ratio = [
            sizing.required_gyration_ratio(varied, spin, float(length), 0.0) for length in lengths
        ]
        curves.append((delta, ratio))
    return lengths, curves


def mass_change_percent(single: Design | None, fixed: Design | None) -> float:
    """Mass change (%) of the converged-m_r design against the configured one."""
    return 100 * (fixed.mass_kg / single.mass_kg - 1) if single and fixed else math.nan


def printed_unit(printed_value: str) -> float:
    """One unit in the last printed digit."""
    return float(Decimal(1).scaleb(printed_decimal(printed_value).as_tuple().exponent))


def boundary_gap(value: float, printed_value: str) -> float:
    """How far ``value`` lies from the rounding boundary half a unit from the print."""
    unit = printed_unit(printed_value)
    return abs(abs(value - float(printed_decimal(printed_value))) - 0.5 * unit)


def table_cells(
    values: Mapping[str, float],
    printed: Mapping[str, str],
    rounding_masses: Mapping[str, Mapping[str, float]],
) -> tuple[list[ScoredValue], list[dict]]:
    """The scored table cells, and the cells on a rounding boundary: within one unit of the
    print, not rounding to it. A boundary cell names ``sizing-rounding-boundary`` only when one
    intermediate rounding moves it by more than its distance from the boundary (the last digit
    then rests on arithmetic detail)."""
    scored, boundary = [], []
    for cid, value in sorted(values.items()):
        if cid not in printed:
            continue
        ledger, shift_units = "", None
        if not rounds_to_printed(value, printed[cid]):
            unit = printed_unit(printed[cid])
            gap = boundary_gap(value, printed[cid])
            shifts = [
                abs(masses[cid] - value) for masses in rounding_masses.values() if cid in masses
            ]
            if abs(value - float(printed_decimal(printed[cid]))) <= unit and shifts:
                if max(shifts) >= gap:
                    ledger = "sizing-rounding-boundary"
                    shift_units = max(shifts) / unit
                boundary.append(
                    {
                        "id": cid,
                        "value": value,
                        "printed": printed[cid],
                        "unit": unit,
                        "gap": gap,
                        "relative_gap": gap / value,
                    }
                )
        scored.append(ScoredValue(cid, value, ledger, shift_units=shift_units))
    return scored, boundary


def nominal_deflection_study(inputs: SizingInputs) -> NominalDeflection:
    basis, spin, printed = inputs.basis, inputs.spin_rate_rad_s, inputs.printed
    length, mode = inputs.design_segment_length_m, inputs.settings.mass_ratio_mode
    nominal = sizing.nominal_deflection_basis(basis)
    minimum_spin = rev_per_hr_to_rad_s(inputs.minimum_spin_rate_rev_per_hr)
    # spin rate at which the nominal-deflection tube of the design 2L would be as wide as printed
    target_width = float(printed_decimal(printed["ch2_nominal_H"]))
    rate_for_target = sizing.tube_spin_rate_for_diameter(nominal, target_width, length, mode)
    readings = sizing.nominal_deflection_widths(
        basis,
        [rev_per_hr_to_rad_s(rate) for rate in inputs.settings.spin_rates_rev_per_hr],
        [length, 2 * length],
        [basis.load_margin, 1.0],
        [mode, "none"],
    )
    hits = [
        reading
        for reading in readings
        if rounds_to_printed(reading["H_m"], printed["ch2_nominal_H"])
    ]
    # the qualitative example's reading: the printed size is beyond what the same stick needs
    # at any spin rate of the tables
    same_stick = [
        reading["H_m"]
        for reading in readings
        if reading["segment_length_m"] == length
        and reading["load_margin"] == basis.load_margin
        and reading["mode"] == mode
    ]
    return NominalDeflection(
        at_selected=sizing.design_tube(nominal, spin, length, mode),
        at_minimum=sizing.design_tube(nominal, minimum_spin, length, mode),
        at_double_length=sizing.design_tube(nominal, spin, 2 * length, mode),
        rate_for_printed_rev_per_hr=rate_for_target / rev_per_hr_to_rad_s(1.0),
        readings=readings,
        hits=hits,
        nearest=min(readings, key=lambda reading: abs(reading["H_m"] - target_width)),
        same_stick_widths_m=tuple(same_stick),
    )


def specific_stiffness_readings(inputs: SizingInputs) -> tuple[float, float]:
    """What the misprint explanation admits of the computed E0/rho_s: the ratio of the stated
    inputs is the one the tables follow, at the digits they use it to (half a unit of its
    last digit either side)."""
    tables_ratio = inputs.basis.specific_stiffness_m2_per_s2
    digits = inputs.block["specific_stiffness_significant_digits"]
    half_unit = 0.5 * 10.0 ** (math.floor(math.log10(tables_ratio)) - digits + 1)
    return (tables_ratio - half_unit, tables_ratio + half_unit)


# ------------------------------------------------------------------------------- run
def section_checks(
    basis: sizing.StickBasis, section: SectionDesigns
) -> tuple[dict[str, float], dict[str, tuple[float, float]]]:
    """Each Section 4.2 design checked with its actual mass: the displacement margin of every
    design, the (longeron, diagonal) Euler factors of every truss, by field name."""
    named = {name: getattr(section, name) for name in SectionDesigns.__dataclass_fields__}
    margins = {name: sizing.achieved_margin(basis, design) for name, design in named.items()}
    factors = {
        name: sizing.achieved_buckling_factors(basis, design)
        for name, design in named.items()
        if name.startswith("truss")
    }
    return margins, factors


def stick_design_record(inputs: SizingInputs, section: SectionDesigns) -> dict:
    """The stick design handed to spin, loads, members and vibration (stick_design.json)."""
    block, settings = inputs.block, inputs.settings
    return stick_interface.stick_design_record(
        basis=inputs.basis,
        spin_rate_rad_s=inputs.spin_rate_rad_s,
        spin_rate_rev_per_hr=inputs.spin_rate_rev_per_hr,
        segment_length_m=inputs.design_segment_length_m,
        youngs_modulus_pa=block["youngs_modulus_pa"],
        mass_ratio_mode=settings.mass_ratio_mode,
        truss_load_model=settings.truss_load_model,
        joint_mass_fraction=block["joint_mass_fraction_1"],
        tube=section.tube,
        truss=section.truss,
        construction=block["downstream_design"],
        mass_includes_elements=block["downstream_mass_includes_elements"],
    )


def bay_count_changes(designs: Mapping, unrounded: Mapping) -> list[dict]:
    """The truss cells whose bay count changes when the grid is sized with another E0/rho_s."""
    return [
        {
            "segment_length_m": key[1],
            "spin_rate_rev_per_hr": key[2],
            "bays": design.bays,
            "bays_unrounded": unrounded[key].bays,
            "H_m": design.H_m,
            "H_unrounded_m": unrounded[key].H_m,
        }
        for key, design in designs.items()
        if key[0] == "truss" and design and unrounded[key] and design.bays != unrounded[key].bays
    ]


def statement_values(
    inputs: SizingInputs,
    section: SectionDesigns,
    angle_deg: float,
    tube_minimum_spin: sizing.TubeDesign,
    nominal: NominalDeflection,
    unrounded_ratio: float,
    thickness_error_percent: float,
    ratio_explained: bool,
) -> list[ScoredValue]:
    """The scored values outside the tables: Section 4.2's designs and the statements of
    chapters 1 and 2."""
    tube, truss = section.tube, section.truss
    return [
        ScoredValue("s42_tube_H", tube.H_m),
        ScoredValue("s42_tube_ms", tube.mass_kg),
        ScoredValue("s42_truss_Hs", truss.H_m),
        ScoredValue("s42_truss_Dl", truss.D_longeron_m * 100.0),
        ScoredValue("s42_truss_Dd", truss.D_diagonal_m * 100.0),
        ScoredValue("s42_truss_phi", angle_deg),
        ScoredValue("s42_truss_ms", truss.mass_kg),
        ScoredValue("ch1_tube_H_1rev", tube_minimum_spin.H_m),
        ScoredValue(
            "ch2_nominal_H",
            nominal.at_selected.H_m,
            "" if nominal.hits else "sizing-nominal-deflection",
            nominal.same_stick_widths_m,
        ),
        ScoredValue(
            "s22_specific_stiffness",
            unrounded_ratio,
            "sizing-specific-stiffness" if ratio_explained else "",
            specific_stiffness_readings(inputs),
        ),
        ScoredValue("s24_thickness_I_error", thickness_error_percent),
        ScoredValue("s11_accuracy", inputs.basis.allowed_error_m * 100.0),
    ]


def run(inputs: SizingInputs) -> SizingResults:
    """The whole stage at ``inputs``."""
    block, basis, settings, printed = inputs.block, inputs.basis, inputs.settings, inputs.printed
    designs = grid(settings, basis)
    converged = grid(settings, basis, mode="fixed_point")
    consistent = grid(settings, basis, mode="fixed_point", load_model="consistent")
    values = cell_values(designs)
    section = section_designs(inputs)
    margins, factors = section_checks(basis, section)

    angle, angle_cells, _ = identify_angle(
        settings, basis, printed, tuple(block["diagonal_angle_search_deg"])
    )
    minimum_spin = rev_per_hr_to_rad_s(inputs.minimum_spin_rate_rev_per_hr)
    tube_min = sizing.design_tube(
        basis, minimum_spin, inputs.design_segment_length_m, settings.mass_ratio_mode
    )
    nominal = nominal_deflection_study(inputs)
    ratio = sizing.specific_stiffness(block["youngs_modulus_pa"], block["density_kg_per_m3"])
    unrounded = grid(settings, replace(basis, specific_stiffness_m2_per_s2=ratio))
    thickness_error = 100 * block["wall_thickness_tolerance_m"] / block["wall_thickness_m"]

    variants = variant_study(block, basis, printed)
    by_name = {row["variant"]: row for row in variants}
    rounding_masses, rounding_matched = intermediate_rounding_study(settings, basis, printed)
    ratio_explained = by_name["specific-stiffness-as-printed"]["matched"] < variants[0]["matched"]
    cells, boundary = table_cells(values, printed, rounding_masses)
    statements = statement_values(
        inputs, section, angle, tube_min, nominal, ratio, thickness_error, ratio_explained
    )

    segments, joint_tube, joint_truss = segment_study(inputs)
    lengths, curves = gyration_curves(inputs)
    results = SizingResults(
        designs=designs,
        converged=converged,
        consistent=consistent,
        settings=settings,
        printed=printed,
        design_rows={
            "designs": design_rows(designs, basis),
            "converged": design_rows(converged, basis),
            "consistent": design_rows(consistent, basis),
        },
        cell_values=values,
        section=section,
        achieved_margins=margins,
        buckling_factors=factors,
        variants=variants,
        rounding_masses=rounding_masses,
        rounding_matched=rounding_matched,
        angle_found_deg=angle,
        angle_cells=angle_cells,
        boundary_cells=boundary,
        segments=segments,
        joint_tube_kg=joint_tube,
        joint_truss_kg=joint_truss,
        gyration_lengths_m=lengths,
        gyration_curves=curves,
        mass_ratio_change={
            (shape, length): [
                mass_change_percent(designs[shape, length, rate], converged[shape, length, rate])
                for rate in settings.spin_rates_rev_per_hr
            ]
            for shape in ("tube", "truss")
            for length in settings.segment_lengths_m
        },
        stick_design=stick_design_record(inputs, section),
        tube_minimum_spin=tube_min,
        nominal=nominal,
        unrounded_ratio=ratio,
        bay_flips=bay_count_changes(designs, unrounded),
        thickness_error_percent=thickness_error,
        scored=[*cells, *statements],
    )
    results.facts.update(ledger_facts(inputs, results))
    return results


# ----------------------------------------------------------------------------- facts
def grid_changes(basis: sizing.StickBasis, results: SizingResults) -> dict[str, list[float]]:
    """Over the grid: the mass change (%) of each design with the converged m_r against the
    configured one, by shape (where both exist); the configured trusses' diagonal Euler
    factors; the consistent trusses' mass change (%) against the configured ones."""
    designs = results.designs
    changes: dict[str, list[float]] = {"tube": [], "truss": []}
    for key, single in designs.items():
        fixed = results.converged[key]
        if single and fixed:
            changes[key[0]].append(100 * (fixed.mass_kg / single.mass_kg - 1))
    trusses = [key for key, design in designs.items() if key[0] == "truss" and design]
    return {
        "tube_change": changes["tube"],
        "truss_change": changes["truss"],
        "diagonal_factors": [
            sizing.achieved_buckling_factors(basis, designs[key])[1] for key in trusses
        ],
        "consistent_change": [
            100 * (results.consistent[key].mass_kg / designs[key].mass_kg - 1)
            for key in trusses
            if results.consistent[key]
        ],
    }


def least_mass_row(rows: list[dict], column: str) -> dict:
    """The row of the least finite ``column`` (the first of equals)."""
    return min((row for row in rows if not math.isnan(row[column])), key=lambda row: row[column])


def variant_facts(inputs: SizingInputs, results: SizingResults) -> dict:
    """The variant study's rows by name, and the row of each m_r option (the configured inputs
    for the configured option)."""
    by_name = {row["variant"]: row for row in results.variants}
    found = results.variants[0]
    mode = inputs.settings.mass_ratio_mode
    return {
        "variants": by_name,
        "found": found,
        "cells_per_table": int(found["cells"]) // 2,
        "cells_by_mode": {
            option: found if option == mode else by_name[f"mass-ratio-{option}"]
            for option in sizing.MASS_RATIO_MODES
        },
    }


def rounding_facts(results: SizingResults) -> dict:
    """The cells on a rounding boundary and what each intermediate rounding makes of them."""
    boundary, masses, matched = (
        results.boundary_cells,
        results.rounding_masses,
        results.rounding_matched,
    )
    return {
        "boundary_cells": boundary,
        "largest_boundary_gap": max((cell["gap"] for cell in boundary), default=None),
        "roundings": [
            {
                "name": name,
                "matched": matched[name][0],
                "cells": matched[name][1],
                "boundary_masses": [masses[name][cell["id"]] for cell in boundary],
                "quantity": rounding.quantity,
                "digits": rounding.digits,
                "decimals": rounding.decimals,
            }
            for name, rounding in INTERMEDIATE_ROUNDINGS.items()
        ],
        "rounding_best_cells": max(reproduced for reproduced, _ in matched.values()),
        "rounding_cells": max(cells for _, cells in matched.values()),
        "truss_mass_cells_unrounded": count_matches(results.cell_values, results.printed, "t22_ms")[
            0
        ],
    }


def nominal_facts(inputs: SizingInputs, results: SizingResults) -> dict:
    nominal, rev_per_hr = results.nominal, rev_per_hr_to_rad_s(1.0)
    return {
        "nominal": nominal,
        "nominal_hits": [
            {**reading, "spin_rev_per_hr": reading["spin_rad_s"] / rev_per_hr}
            for reading in nominal.hits
        ],
        "nominal_nearest_rev_per_hr": nominal.nearest["spin_rad_s"] / rev_per_hr,
        "nominal_printed_width_m": float(printed_decimal(inputs.printed["ch2_nominal_H"])),
    }


def design_facts(inputs: SizingInputs, results: SizingResults) -> dict:
    """The Section 4.2 designs, their checks and the segment study."""
    section, basis = results.section, inputs.basis
    tube, truss = section.tube, section.truss
    return {
        "section": section,
        "margins": results.achieved_margins,
        "factors": results.buckling_factors,
        "printed_eq_2_15": sizing.truss_width_eq_2_15_as_printed(
            inputs.design_segment_length_m,
            truss.H_required_m,
            math.radians(inputs.settings.diagonal_angle_deg),
        ),
        "tube_minimum_spin": results.tube_minimum_spin,
        "element_mass_kg": basis.element_mass_kg,
        "stick_mass_kg": results.stick_design["stick_mass_kg"],
        "tube_inertia_closed_form_m4": math.pi * tube.H_m**3 * tube.t_m / 8,
        "rod_area_cm2": truss.A_m2 * 1e4,
        "nine_longeron_area_cm2": 9 * truss.A_longeron_m2 * 1e4,
        "tube_mass_change_percent": mass_change_percent(tube, section.tube_fixed_point),
        "truss_mass_change_percent": mass_change_percent(truss, section.truss_fixed_point),
        "consistent_mass_change_percent": mass_change_percent(truss, section.truss_consistent),
        "best_tube": least_mass_row(results.segments, "tube_with_joints_kg"),
        "best_truss": least_mass_row(results.segments, "truss_with_joints_kg"),
        "finest": max(results.segments, key=lambda row: row["segments"]),
        "joint_tube_kg": results.joint_tube_kg,
        "joint_truss_kg": results.joint_truss_kg,
    }


def ledger_facts(inputs: SizingInputs, results: SizingResults) -> dict:
    """The computed facts the ledger's and the notes' words, and the macros, are filled from."""
    block, basis, printed = inputs.block, inputs.basis, inputs.printed
    mode = inputs.settings.mass_ratio_mode
    printed_ratio = float(printed_decimal(printed["s22_specific_stiffness"]))
    return {
        "printed": printed,
        "basis": basis,
        "mode": mode,
        "mode_name": mode.replace("_", " "),
        "spin_rate_rev_per_hr": inputs.spin_rate_rev_per_hr,
        "minimum_rate_rev_per_hr": inputs.minimum_spin_rate_rev_per_hr,
        "design_length_m": inputs.design_segment_length_m,
        "double_length_m": 2 * inputs.design_segment_length_m,
        "segments_n": basis.stick_length_m / inputs.design_segment_length_m,
        "spin_rates_count": len(inputs.settings.spin_rates_rev_per_hr),
        "inputs": {key: block[key] for key in PERTURBED_INPUTS},
        "youngs_modulus_gpa": block["youngs_modulus_pa"] / 1e9,
        "density_kg_per_m3": block["density_kg_per_m3"],
        "wall_thickness_tolerance_mm": 1000 * block["wall_thickness_tolerance_m"],
        # the constant of Eqs 2.22 and 2.26 without its sqrt(3)
        "rod_diameter_constant": sizing.rod_diameter_coefficient(
            basis.buckling_safety_factor, sizing.THESIS_AREA_RATIO
        )
        / math.sqrt(3.0),
        "specific_stiffness_digits": block["specific_stiffness_significant_digits"],
        "variant_step_percent": 100 * block["variant_relative_step_1"],
        "joint_fraction_percent": 100 * block["joint_mass_fraction_1"],
        "wave_frequency_ghz": block["wave_frequency_hz"] / 1e9,
        "specific_stiffness": basis.specific_stiffness_m2_per_s2,
        "unrounded_ratio": results.unrounded_ratio,
        # the inputs the printed E0/rho_s would need, each with the other as stated
        "density_for_printed": block["youngs_modulus_pa"] / printed_ratio,
        "modulus_for_printed_gpa": printed_ratio * block["density_kg_per_m3"] / 1e9,
        "bay_flips": results.bay_flips,
        "thickness_error_percent": results.thickness_error_percent,
        "angle_found_deg": results.angle_found_deg,
        "angle_cells": results.angle_cells,
        **grid_changes(basis, results),
        **variant_facts(inputs, results),
        **rounding_facts(results),
        **nominal_facts(inputs, results),
        **design_facts(inputs, results),
    }
