"""How the sizing stage's results are shown: its tables declared as data, its figures as
functions of the results, its macros, its headline and its scored rows.

The words are the paper's: the table captions in ``paper/sections/sizing.tex``, the ledger's in
``paper/ledger/sizing.yaml``, the scored rows' notes in ``paper/notes/sizing.yaml``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import pandas as pd

from lss import sizing
from pipeline import figures
from pipeline.latex import number_range, number_series, number_tex, write_table
from pipeline.record import Recorder
from pipeline.scoring import (
    bound_up,
    format_prediction,
    printed_decimal,
    rounds_to_printed,
    span_prediction,
)
from studies.sizing import ScoredValue, SizingResults
from studies.sizing_variants import WIDTH_KEY, cell_id

QUANTITY_TEX = {
    "H (m)": "$H$ (m)",
    "H_s (m)": "$H_s$ (m)",
    "m_s (kg)": "$m_s$ (kg)",
    "m_r": "$m_r$",
    "b": "$b$",
    "D_l (cm)": "$D_l$ (cm)",
    "D_d (cm)": "$D_d$ (cm)",
    "phi (deg)": r"$\phi$ (deg)",
    "margin": "displacement margin",
    "longeron factor": "longeron Euler factor",
    "diagonal factor": "diagonal Euler factor",
}
WIDTH_TEX = {"tube": "H", "truss": "H_s"}
# the wide tables of the grid: shape -> (published table, decimals of the widths where no
# printed value sets them)
GRID_TABLES = {"tube": ("table_2_1", 3), "truss": ("table_2_2", 2)}
SECTION_COLUMNS = ("configured", "fixed_point", "no_elements", "consistent")
SECTION_TABLE = {
    "headers": {
        "shape": "stick",
        "quantity": "quantity",
        "printed": "printed",
        "configured": "computed",
        "fixed_point": "fixed point",
        "no_elements": "$m_r = 0$",
        "consistent": "consistent",
    },
    "formats": {
        "quantity": lambda name: QUANTITY_TEX[name],
        "configured": "{:.5g}",
        "fixed_point": "{:.5g}",
        "no_elements": "{:.5g}",
        "consistent": "{:.5g}",
    },
    "align": "llrrrrr",
}
VARIANTS_TABLE = {
    "columns": ["description", "tube_cells", "truss_cells", "matched"],
    "headers": {
        "description": "variant",
        "tube_cells": "Table 2-1",
        "truss_cells": "Table 2-2",
        "matched": "both",
    },
    "formats": {"tube_cells": "{:.0f}", "truss_cells": "{:.0f}", "matched": "{:.0f}"},
    "align": "lrrr",
}
SEGMENTS_TABLE = {
    "headers": {
        "segments": "$n$",
        "segment_length_m": "2L (m)",
        "tube_kg": "tube (kg)",
        "truss_kg": "truss (kg)",
        "tube_with_joints_kg": "tube + joints",
        "truss_with_joints_kg": "truss + joints",
    },
    "formats": {
        "segments": "{:.0f}",
        "segment_length_m": "{:.1f}",
        "tube_kg": "{:.0f}",
        "truss_kg": "{:.0f}",
        "tube_with_joints_kg": "{:.0f}",
        "truss_with_joints_kg": "{:.0f}",
    },
}


# ------------------------------------------------------------------------------ frames
def wide_table(results: SizingResults, shape: str) -> pd.DataFrame:
    """A table of the grid as the thesis prints it: one row per spin rate, the masses then the
    widths of each segment length."""
    settings = results.settings
    rows = []
    for rate in settings.spin_rates_rev_per_hr:
        row = {"rate": rate}
        for length in settings.segment_lengths_m:
            design = results.designs[shape, length, rate]
            row[f"m{length:g}"] = design.mass_kg if design else math.nan
        for length in settings.segment_lengths_m:
            design = results.designs[shape, length, rate]
            row[f"H{length:g}"] = design.H_m if design else math.nan
        rows.append(row)
    return pd.DataFrame(rows)


def section_table(results: SizingResults) -> pd.DataFrame:
    """Printed against computed Section 4.2 designs, one column per m_r option, plus the checks
    of each design with its actual mass (margin and Euler factors)."""
    section, printed = results.section, results.printed
    margins, factors = results.achieved_margins, results.buckling_factors
    tube_names = ("tube", "tube_fixed_point", "tube_no_elements", "tube_fixed_point")
    truss_names = ("truss", "truss_fixed_point", "truss_no_elements", "truss_consistent")
    tubes = [getattr(section, name) for name in tube_names]
    trusses = [getattr(section, name) for name in truss_names]
    rows = [
        ("tube", "H (m)", printed["s42_tube_H"], [design.H_m for design in tubes]),
        ("tube", "m_s (kg)", printed["s42_tube_ms"], [design.mass_kg for design in tubes]),
        ("tube", "m_r", "--", [design.mass_ratio for design in tubes]),
        ("tube", "margin", "--", [margins[name] for name in tube_names]),
        ("truss", "H_s (m)", printed["s42_truss_Hs"], [design.H_m for design in trusses]),
        ("truss", "b", "--", [design.bays for design in trusses]),
        (
            "truss",
            "D_l (cm)",
            printed["s42_truss_Dl"],
            [100 * design.D_longeron_m for design in trusses],
        ),
        (
            "truss",
            "D_d (cm)",
            printed["s42_truss_Dd"],
            [100 * design.D_diagonal_m for design in trusses],
        ),
        ("truss", "phi (deg)", printed["s42_truss_phi"], [design.phi_deg for design in trusses]),
        ("truss", "m_s (kg)", printed["s42_truss_ms"], [design.mass_kg for design in trusses]),
        ("truss", "m_r", "--", [design.mass_ratio for design in trusses]),
        ("truss", "margin", "--", [margins[name] for name in truss_names]),
        ("truss", "longeron factor", "--", [factors[name][0] for name in truss_names]),
        ("truss", "diagonal factor", "--", [factors[name][1] for name in truss_names]),
    ]
    return pd.DataFrame(
        [
            {
                "shape": shape,
                "quantity": quantity,
                "printed": value,
                **dict(zip(SECTION_COLUMNS, computed, strict=True)),
            }
            for shape, quantity, value, computed in rows
        ]
    )


def variant_descriptions(results: SizingResults) -> dict[str, str]:
    """The variant study's row labels."""
    facts = results.facts
    step = facts["variant_step_percent"]
    labels = {
        "element_mass_per_length_kg_per_m": "antenna element mass",
        "radius_m": "radius R",
        "imperfection_1": "imperfection delta",
        "wall_thickness_m": "wall thickness t",
        "wave_frequency_hz": "wave frequency f",
        "diagonal_angle_deg": "diagonal angle phi",
        "load_margin_1": "load margin",
        "buckling_safety_factor_1": "buckling safety factor",
    }
    descriptions = {"found": "the inputs of config (the variant that reproduces the tables)"}
    for key, label in labels.items():
        descriptions[f"{key}-"] = f"{label} -{step:g} %"
        descriptions[f"{key}+"] = f"{label} +{step:g} %"
    descriptions["specific-stiffness-unrounded"] = (
        f"E0/rho_s = {facts['youngs_modulus_gpa']:g} GPa / {facts['density_kg_per_m3']:g} unrounded"
    )
    descriptions["specific-stiffness-as-printed"] = "E0/rho_s as printed in sec. 2.2"
    descriptions["speed-of-light-exact"] = "c = 299 792 458 m/s instead of 3e8"
    for mode in sizing.MASS_RATIO_MODES:
        descriptions[f"mass-ratio-{mode}"] = f"m_r by '{mode}'"
    for model in sizing.LOAD_MODELS:
        descriptions[f"truss-load-{model}"] = f"truss loads by the '{model}' model"
    for rounding in sizing.BAY_ROUNDINGS:
        descriptions[f"bays-{rounding}"] = f"bay count b rounded {rounding} instead of INT"
    return descriptions


def variants_frame(results: SizingResults) -> pd.DataFrame:
    descriptions = variant_descriptions(results)
    rows = [
        {"variant": row["variant"], "description": descriptions[row["variant"]], **row}
        for row in results.variants
    ]
    columns = ["variant", "description", "tube_cells", "truss_cells", "matched", "cells"]
    return pd.DataFrame(rows)[columns]


def frames(results: SizingResults) -> dict[str, pd.DataFrame]:
    """The CSV tables, by the rule's output name."""
    return {
        "designs": pd.DataFrame(results.design_rows["designs"]),
        "designs_fixed_point": pd.DataFrame(results.design_rows["converged"]),
        "designs_consistent": pd.DataFrame(results.design_rows["consistent"]),
        "section_4_2": section_table(results),
        "variants": variants_frame(results),
        "segments": pd.DataFrame(results.segments),
    }


# ------------------------------------------------------------------------------ tables
def marked_cell(value: float, printed_value: str | None, digits: int) -> str:
    """A table cell: ``value`` with the printed number of decimals, daggered when it does not
    round to the printed value."""
    if value is None or not math.isfinite(value):
        return "--"
    if printed_value is None:
        return number_tex(f"{value:.{digits}f}")
    places = max(0, -printed_decimal(printed_value).as_tuple().exponent)
    text = number_tex(f"{value:.{places}f}")
    return text if rounds_to_printed(value, printed_value) else text + r"$^\dagger$"


def grid_table_cells(results: SizingResults, shape: str) -> tuple[pd.DataFrame, dict]:
    """The cells of Table 2-1 or 2-2 as typeset, and the table's headers."""
    printed = results.printed
    frame = wide_table(results, shape)
    width_digits = GRID_TABLES[shape][1]
    headers = {"rate": r"$\Omega$ (rev/hr)"}
    cells = {"rate": [f"{rate:g}" for rate in frame["rate"]]}
    for length in results.settings.segment_lengths_m:
        headers[f"m{length:g}"] = rf"$m_s$, {length:g} m"
        headers[f"H{length:g}"] = rf"${WIDTH_TEX[shape]}$, {length:g} m"
        for column, quantity, digits in (
            (f"m{length:g}", "ms", 0),
            (f"H{length:g}", WIDTH_KEY[shape], width_digits),
        ):
            cells[column] = [
                marked_cell(value, printed.get(cell_id(shape, quantity, length, rate)), digits)
                for value, rate in zip(frame[column], frame["rate"], strict=True)
            ]
    return pd.DataFrame(cells)[list(frame.columns)], headers


def write_tables(results: SizingResults, frames_by_name: Mapping, out) -> None:
    """The LaTeX tables' bodies, each under its rule output name (the captions and labels are
    the section's)."""
    for shape, (name, _) in GRID_TABLES.items():
        cells, headers = grid_table_cells(results, shape)
        write_table(
            cells,
            getattr(out, name),
            body_only=True,
            headers=headers,
            formats=dict.fromkeys(cells.columns, str),
            align="r" * len(cells.columns),
        )
    write_table(
        frames_by_name["section_4_2"],
        out.section_4_2_tex,
        body_only=True,
        **SECTION_TABLE,
    )
    write_table(
        frames_by_name["variants"][VARIANTS_TABLE["columns"]],
        out.variants_tex,
        body_only=True,
        **{k: v for k, v in VARIANTS_TABLE.items() if k != "columns"},
    )
    write_table(
        frames_by_name["segments"],
        out.segments_tex,
        body_only=True,
        **SEGMENTS_TABLE,
    )


# ----------------------------------------------------------------------------- figures
def gyration_figure(results: SizingResults):
    """Figure 2-2: required I0/A_s against 2L, one curve per imperfection."""
    fig, ax = figures.new()
    for delta, ratio in results.gyration_curves:
        ax.loglog(results.gyration_lengths_m, ratio, label=rf"$\delta$ = {100 * delta:g} %")
    ax.set_xlabel("segment length 2L (m)")
    ax.set_ylabel(r"required $I_0/A_s$ (m$^2$)")
    rate = results.facts["minimum_rate_rev_per_hr"]
    ax.set_title(rf"Eq 2.6 at $\Omega$ = {rate:g} rev/hr, $m_r$ = 0")
    ax.legend()
    return fig


def mass_figure(results: SizingResults, shape: str):
    """Figures 2-4 and 2-5: stick mass against spin rate, computed and printed."""
    facts = results.facts
    printed, settings = results.printed, results.settings
    fig, ax = figures.new()
    rates = settings.spin_rates_rev_per_hr
    for length in settings.segment_lengths_m:
        masses = [
            results.designs[shape, length, rate].mass_kg
            if results.designs[shape, length, rate]
            else math.nan
            for rate in rates
        ]
        (line,) = ax.plot(rates, masses, label=f"2L = {length:g} m, computed")
        prints = [printed.get(cell_id(shape, "ms", length, rate)) for rate in rates]
        printed_rates = [rate for rate, text in zip(rates, prints, strict=True) if text is not None]
        printed_masses = [float(printed_decimal(text)) for text in prints if text is not None]
        if printed_masses:
            ax.plot(
                printed_rates,
                printed_masses,
                "o",
                mfc="none",
                color=line.get_color(),
                label=f"2L = {length:g} m, printed",
            )
    ax.set_xlabel(r"spin rate $\Omega$ (rev/hr)")
    ax.set_ylabel(r"stick mass $m_s$ (kg)")
    ax.set_title(f"{shape} stick, {facts['basis'].stick_length_m:g} m, m_r: {facts['mode']}")
    ax.legend(fontsize=8)
    return fig


def mass_ratio_figure(results: SizingResults):
    """Mass change of the converged m_r against the configured one, over the grid."""
    fig, ax = figures.new()
    rates = results.settings.spin_rates_rev_per_hr
    for shape, style in (("tube", "-"), ("truss", "--")):
        for length in results.settings.segment_lengths_m:
            change = results.mass_ratio_change[shape, length]
            ax.plot(rates, change, style, label=f"{shape}, 2L = {length:g} m")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel(r"spin rate $\Omega$ (rev/hr)")
    ax.set_ylabel(r"mass change, fixed point vs configured $m_r$ (%)")
    ax.legend(fontsize=8, ncol=2)
    return fig


def segments_figure(results: SizingResults):
    """Stick mass against the number of segments, without and with joints."""
    table = pd.DataFrame(results.segments)
    fig, ax = figures.new()
    for shape, marker, color in (("tube", "o", "C0"), ("truss", "s", "C2")):
        ax.semilogy(table["segments"], table[f"{shape}_kg"], marker + "-", color=color, label=shape)
        ax.semilogy(
            table["segments"],
            table[f"{shape}_with_joints_kg"],
            marker + ":",
            color=color,
            mfc="none",
            label=f"{shape} + joints",
        )
    ax.xaxis.get_major_locator().set_params(integer=True)
    ax.set_xlabel("number of segments n (2L = 2s / n)")
    ax.set_ylabel("stick mass (kg)")
    ax.legend()
    return fig


FIGURES = {
    "fig_2_2": gyration_figure,
    "fig_2_4": lambda results: mass_figure(results, "tube"),
    "fig_2_5": lambda results: mass_figure(results, "truss"),
    "fig_mass_ratio": mass_ratio_figure,
    "fig_segments": segments_figure,
}


# ---------------------------------------------------------------------- headline, macros
def headline(results: SizingResults) -> dict:
    facts, section = results.facts, results.section
    found = facts["found"]
    return {
        "cells": int(found["cells"]),
        "cells_matched": int(found["matched"]),
        "tube": {
            "H_m": section.tube.H_m,
            "mass_kg": section.tube.mass_kg,
            "fixed_point_mass_kg": section.tube_fixed_point.mass_kg,
        },
        "truss": {
            "H_m": section.truss.H_m,
            "bays": section.truss.bays,
            "mass_kg": section.truss.mass_kg,
            "fixed_point_mass_kg": section.truss_fixed_point.mass_kg,
        },
        "stick_mass_kg": results.stick_design["stick_mass_kg"],
        "least_mass_segments_tube": int(facts["best_tube"]["segments"]),
        "least_mass_segments_truss": int(facts["best_truss"]["segments"]),
    }


def fixed(value: float, pattern: str) -> str:
    """A typeset number with a chosen format (macros whose digits matter)."""
    return number_tex(f"{pattern.format(value)}")


def scientific(value: float, digits: int) -> str:
    """``value`` in scientific notation with ``digits`` significant digits, typeset."""
    mantissa, exponent = f"{value:.{digits - 1}e}".split("e")
    return number_tex(f"{mantissa}e{int(exponent)}")


def cell_macros(results: SizingResults) -> dict:
    """The tables' cells reproduced, under the configured inputs and the variants."""
    facts = results.facts
    variants, found = facts["variants"], facts["found"]
    return {
        "Cells": int(found["cells"]),
        "CellsMatched": int(found["matched"]),
        "CellsTableOneMatched": int(found["tube_cells"]),
        "CellsTableTwoMatched": int(found["truss_cells"]),
        "CellsUnrounded": int(variants["specific-stiffness-unrounded"]["matched"]),
        "CellsPrintedRatio": int(variants["specific-stiffness-as-printed"]["matched"]),
        "CellsFixedPoint": int(facts["cells_by_mode"]["fixed_point"]["matched"]),
        "CellsNone": int(facts["cells_by_mode"]["none"]["matched"]),
        "CellsBaysNearest": int(variants["bays-nearest"]["truss_cells"]),
        "CellsBaysCeil": int(variants["bays-ceil"]["truss_cells"]),
        "CellsPerTable": facts["cells_per_table"],
        "BoundaryCells": len(results.boundary_cells),
        "RoundingBestCells": str(facts["rounding_best_cells"]),
        "RoundingCells": str(facts["rounding_cells"]),
        "AngleFound": results.angle_found_deg,
        "TubeChangeMin": fixed(min(facts["tube_change"]), "{:.1f}"),
        "TubeChangeMax": fixed(max(facts["tube_change"]), "{:.3f}"),
        "TrussChangeMin": fixed(min(facts["truss_change"]), "{:.1f}"),
        "TrussChangeMax": fixed(max(facts["truss_change"]), "{:.1f}"),
        "DiagonalFactorMin": min(facts["diagonal_factors"]),
        "DiagonalFactorMax": max(facts["diagonal_factors"]),
        "ConsistentChangeMin": fixed(min(facts["consistent_change"]), "{:.1f}"),
        "ConsistentChangeMax": fixed(max(facts["consistent_change"]), "{:.1f}"),
    }


def design_macros(results: SizingResults) -> dict:
    """The Section 4.2 designs under each m_r option and their checks."""
    facts, section = results.facts, results.section
    tube, truss = section.tube, section.truss
    tube_fixed, truss_fixed = section.tube_fixed_point, section.truss_fixed_point
    exact = section.truss_consistent
    margins, factors = results.achieved_margins, results.buckling_factors
    return {
        "TubeH": round(tube.H_m, 3),
        "TubeMass": fixed(tube.mass_kg, "{:.0f}"),
        "TubeMassFixed": fixed(tube_fixed.mass_kg, "{:.0f}"),
        "TubeMassRatio": tube.mass_ratio,
        "TubeMargin": fixed(margins["tube"], "{:.4f}"),
        "TubeMarginFixed": fixed(margins["tube_fixed_point"], "{:.4f}"),
        "TubeMassChange": fixed(facts["tube_mass_change_percent"], "{:.2f}"),
        "TubeHMin": results.tube_minimum_spin.H_m,
        "TrussH": round(truss.H_m, 3),
        "TrussHRequired": round(truss.H_required_m, 3),
        "TrussHFixed": truss_fixed.H_m,
        "TrussBays": truss.bays,
        "TrussBaysFixed": truss_fixed.bays,
        "TrussDl": round(100 * truss.D_longeron_m, 4),
        "TrussDd": round(100 * truss.D_diagonal_m, 4),
        "TrussDdOverDl": truss.D_diagonal_m / truss.D_longeron_m,
        "TrussMass": fixed(truss.mass_kg, "{:.0f}"),
        "TrussMassFixed": fixed(truss_fixed.mass_kg, "{:.0f}"),
        "TrussMassRatio": truss.mass_ratio,
        "TrussMassRatioFixed": truss_fixed.mass_ratio,
        "TrussMargin": margins["truss"],
        "TrussMarginFixed": margins["truss_fixed_point"],
        "TrussMassChange": fixed(facts["truss_mass_change_percent"], "{:.1f}"),
        "LongeronFactor": factors["truss"][0],
        "DiagonalFactor": factors["truss"][1],
        "DiagonalFactorFixed": factors["truss_fixed_point"][1],
        "ExactMass": fixed(exact.mass_kg, "{:.0f}"),
        "ExactBays": exact.bays,
        "ExactH": exact.H_m,
        "ExactDl": exact.D_longeron_m * 100,
        "ExactDd": exact.D_diagonal_m * 100,
        "ExactMargin": margins["truss_consistent"],
        "ExactChange": fixed(facts["consistent_mass_change_percent"], "{:.1f}"),
        "StickMass": fixed(results.stick_design["stick_mass_kg"], "{:.0f}"),
    }


def study_macros(results: SizingResults) -> dict:
    """The nominal-deflection example and the segment-count study."""
    facts, nominal = results.facts, results.nominal
    best_tube, best_truss, finest = facts["best_tube"], facts["best_truss"], facts["finest"]
    return {
        "NominalH": nominal.at_selected.H_m,
        "NominalHMin": nominal.at_minimum.H_m,
        "NominalHDouble": nominal.at_double_length.H_m,
        "NominalRate": nominal.rate_for_printed_rev_per_hr,
        "NominalNearest": number_tex(f"{nominal.nearest['H_m']:.1f}"),
        "JointTube": results.joint_tube_kg,
        "JointTruss": results.joint_truss_kg,
        "JointTubeRounded": fixed(results.joint_tube_kg, "{:.0f}"),
        "JointTrussRounded": fixed(results.joint_truss_kg, "{:.1f}"),
        "BestSegmentsTube": int(best_tube["segments"]),
        "BestSegmentsTruss": int(best_truss["segments"]),
        "BestLengthTube": best_tube["segment_length_m"],
        "BestLengthTruss": best_truss["segment_length_m"],
        "FinestSegments": int(finest["segments"]),
        "FinestTubeMass": fixed(finest["tube_kg"], "{:.0f}"),
    }


def input_macros(results: SizingResults) -> dict:
    """The inputs as the section quotes them."""
    facts = results.facts
    basis = facts["basis"]
    return {
        "SpecificStiffnessUsed": scientific(basis.specific_stiffness_m2_per_s2, 4),
        "SpecificStiffnessExact": scientific(results.unrounded_ratio, 5),
        "PrintedRatio": number_tex(f"{results.printed['s22_specific_stiffness']}"),
        "PrintedTubeHMin": number_tex(results.printed["ch1_tube_H_1rev"]),
        "PrintedThicknessIError": number_tex(results.printed["s24_thickness_I_error"]),
        "PrintedNominalH": number_tex(results.printed["ch2_nominal_H"]),
        "GridSpinRates": number_range(results.settings.spin_rates_rev_per_hr),
        "GridSegmentLengths": number_series(results.settings.segment_lengths_m),
        "YoungsModulusGPa": facts["youngs_modulus_gpa"],
        "Density": facts["density_kg_per_m3"],
        "ThicknessToleranceMm": facts["wall_thickness_tolerance_mm"],
        "RodDiameterConstant": facts["rod_diameter_constant"],
        "AllowedErrorCm": basis.allowed_error_m * 100,
        "SpinRate": facts["spin_rate_rev_per_hr"],
        "SegmentLength": facts["design_length_m"],
        "Segments": facts["segments_n"],
        "ThicknessIError": fixed(results.thickness_error_percent, "{:.2f}"),
        "MinimumRate": facts["minimum_rate_rev_per_hr"],
        "ImperfectionPct": 100 * basis.imperfection,
        "ThicknessMm": 1000 * basis.wall_thickness_m,
        "ElementMassPerLength": basis.element_mass_per_length_kg_per_m,
        "ElementMass": fixed(basis.element_mass_kg, "{:.0f}"),
        "Radius": fixed(basis.radius_m, "{:.2f}"),
        "FrequencyGHz": facts["wave_frequency_ghz"],
        "LoadMargin": basis.load_margin,
        "BucklingFactor": basis.buckling_safety_factor,
        "Phi": results.settings.diagonal_angle_deg,
        "StickLength": basis.stick_length_m,
        "JointFractionPct": facts["joint_fraction_percent"],
        "VariantStepPct": facts["variant_step_percent"],
        "ModeName": facts["mode_name"],
    }


def macros(results: SizingResults) -> dict:
    """The numbers the section quotes (prefix ``Sizing``)."""
    groups = (cell_macros, design_macros, study_macros, input_macros)
    merged: dict = {}
    for group in groups:
        values = group(results)
        repeated = sorted(set(values) & set(merged))
        if repeated:
            raise ValueError(f"macros defined twice: {repeated}")
        merged.update(values)
    return merged


# -------------------------------------------------------------------------- scored rows
def prediction(row: ScoredValue, printed: Mapping[str, str]) -> str:
    """What the ledger entry a row names predicts of its value (empty for a row naming none):
    a cell on a rounding boundary lies past it by no more than an intermediate rounding moves
    it; a value whose explanation searched readings stays among them."""
    if not row.ledger:
        return ""
    if row.shift_units is not None:
        return format_prediction("digits", bound_up(0.5 + row.shift_units, 3))
    return span_prediction(float(printed_decimal(printed[row.id])), row.readings)


def record(
    recorder: Recorder,
    results: SizingResults,
    notes: Mapping[str, str],
    entries: Mapping[str, Mapping[str, str]],
) -> None:
    """Hand the scored rows (with their notes) and the ledger entries to ``recorder``."""
    scored_ids = {row.id for row in results.scored}
    stale = sorted(set(notes) - scored_ids)
    if stale:
        raise ValueError(f"notes for ids that are not scored: {stale}")
    for row in results.scored:
        recorder.value(
            row.id,
            row.reproduced,
            note=notes.get(row.id, ""),
            ledger=row.ledger,
            prediction=prediction(row, results.printed),
        )
    for key, fields in entries.items():
        recorder.finding(key, **fields)
