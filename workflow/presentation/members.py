"""How the members stage's results are shown: its tables declared as data, its figures as
functions of the results, its macros, its headline and its scored rows.

The words are the paper's: table and figure captions in ``paper/sections/members.tex``, the
ledger's in ``paper/ledger/members.yaml``, the scored rows' notes in
``paper/notes/members.yaml``, the text macros' in ``paper/macros/members.yaml``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import pandas as pd

from pipeline import figures, latex, scoring
from pipeline.record import Recorder
from studies.members import MEMBER_TYPES, SECTION, MembersResults

LABEL = {"cross": "tension-compression cross member", "diagonal": "diagonal member"}
FIGURE_NUMBER = {"cross": "4-3", "diagonal": "4-4"}

TABLES = {
    "designs": latex.Table(
        columns=(
            "member",
            "variant",
            "phi_deg",
            "bays",
            "H_m",
            "r_longeron_mm",
            "r_diagonal_mm",
            "load_ratio_P_over_PE",
            "mass_kg",
        ),
        formats={
            "phi_deg": "{:.2f}",
            "bays": "{:.1f}",
            "H_m": "{:.4f}",
            "r_longeron_mm": "{:.4f}",
            "r_diagonal_mm": "{:.4f}",
            "load_ratio_P_over_PE": "{:.3f}",
            "mass_kg": "{:.2f}",
        },
        headers={
            "member": "member",
            "variant": "design",
            "phi_deg": "$\\phi$ (deg)",
            "bays": "$b$",
            "H_m": "$H$ (m)",
            "r_longeron_mm": "$r_l$ (mm)",
            "r_diagonal_mm": "$r_d$ (mm)",
            "load_ratio_P_over_PE": "$P/P_E$",
            "mass_kg": "mass (kg)",
        },
    ),
    "compare": latex.Table(
        formats={
            "thesis": "{:.6g}",
            "at thesis's inputs": "{:.6g}",
            "this run": "{:.6g}",
            "difference (%)": "{:.3f}",
        },
    ),
    "budget": latex.Table(
        headers={
            "item": "item",
            "count": "count",
            "unit_mass_kg": "each (kg)",
            "mass_kg": "mass (kg)",
            "share_percent": "share (\\%)",
        },
        formats={
            "count": "{:.0f}",
            "unit_mass_kg": "{:.4g}",
            "mass_kg": "{:.5g}",
            "share_percent": "{:.2f}",
        },
    ),
    "properties": latex.Table(
        columns=(
            "member",
            "count",
            "length_m",
            "EA_n",
            "EI_n_m2",
            "mass_per_length_kg_per_m",
            "mass_kg",
            "rods",
        ),
        headers={
            "member": "member",
            "count": "count",
            "length_m": "$l$ (m)",
            "EA_n": "$EA$ (N)",
            "EI_n_m2": "$EI$ (N\\,m$^2$)",
            "mass_per_length_kg_per_m": "$m/l$ (kg/m)",
            "mass_kg": "mass (kg)",
            "rods": "rods (per member)",
        },
        formats={
            "count": "{:.0f}",
            "length_m": "{:.5g}",
            "EA_n": "{:.3e}",
            "EI_n_m2": "{:.3e}",
            "mass_per_length_kg_per_m": "{:.4g}",
            "mass_kg": "{:.5g}",
        },
        align="lrrrrrrp{3.6cm}",
    ),
}


def designs_frame(results: MembersResults) -> pd.DataFrame:
    return pd.DataFrame(results.designs)


def designs_table_frame(results: MembersResults) -> pd.DataFrame:
    """The designs the report prints: the chosen, the continuous and the best b of each angle."""
    designs = designs_frame(results)
    shown = ["chosen", "continuous"] + [
        f"best b at {phi:g} deg" for phi in results.inputs.settings.phi_grid_deg
    ]
    return designs[designs.variant.isin(shown)]


def curves_frame(results: MembersResults) -> pd.DataFrame:
    return pd.concat(
        [
            pd.DataFrame(
                {
                    "member": curve.member,
                    "phi_deg": curve.phi_deg,
                    "bays": curve.bays,
                    "mass_kg": curve.mass_kg,
                }
            )
            for curve in results.curves
        ],
        ignore_index=True,
    )


def phi_frame(results: MembersResults) -> pd.DataFrame:
    return pd.DataFrame(
        [
            {"member": k, "phi_deg": float(phi), "bays": column.bays, "mass_kg": column.mass_kg}
            for k in MEMBER_TYPES
            for phi, column in zip(results.phi_curve_deg, results.phi_curves[k], strict=True)
        ]
    )


def budget_frame(results: MembersResults) -> pd.DataFrame:
    total = results.total_mass_kg
    return pd.DataFrame(
        [
            {
                "item": line.item,
                "count": line.count,
                "unit_mass_kg": line.unit_mass_kg,
                "mass_kg": line.mass_kg,
                "share_percent": 100 * line.mass_kg / total,
            }
            for line in results.budget
        ]
        + [
            {
                "item": "total",
                "count": float("nan"),
                "unit_mass_kg": float("nan"),
                "mass_kg": total,
                "share_percent": 100.0,
            }
        ]
    )


def alternatives_frame(results: MembersResults) -> pd.DataFrame:
    frame = pd.DataFrame(results.alternatives)
    frame["change_vs_in_force_kg"] = results.alternative_changes_kg
    return frame


def rods_text(record: Mapping) -> str:
    """The rods of a member record as a table cell."""
    return "; ".join(
        f"{rod['count']} {rod['role']} {1e3 * rod['diameter_m']:.4g} mm x {rod['length_m']:.4g} m"
        for rod in record["rods"]
    )


def properties_frame(results: MembersResults) -> pd.DataFrame:
    return pd.DataFrame(
        [
            {
                "member": kind,
                "construction": record["construction"],
                "count": record["count"],
                "length_m": record["length_m"],
                "EA_n": record["E_pa"] * record["A_m2"],
                "EI_n_m2": record["E_pa"] * record["I_m4"],
                "mass_per_length_kg_per_m": record["mass_per_length_kg_per_m"],
                "mass_kg": record["mass_kg"],
                "rods": rods_text(record),
            }
            for kind, record in results.members.items()
        ]
    )


def frames(results: MembersResults) -> dict[str, pd.DataFrame]:
    """Each CSV's frame (``<name>_csv`` outputs)."""
    return {
        "designs": designs_frame(results),
        "compare": pd.DataFrame(results.comparison),
        "curves": curves_frame(results),
        "budget": budget_frame(results),
        "alternatives": alternatives_frame(results),
        "phi": phi_frame(results),
        "properties": properties_frame(results),
    }


def table_frames(results: MembersResults, frames_by_name: Mapping) -> dict[str, pd.DataFrame]:
    """Each printed table's frame (``<name>_tex`` outputs)."""
    return {
        "designs": designs_table_frame(results),
        "compare": frames_by_name["compare"],
        "budget": frames_by_name["budget"],
        "properties": frames_by_name["properties"],
    }


def printed_value(results: MembersResults, rid: str) -> float:
    return float(scoring.printed_decimal(results.inputs.printed[rid]))


def mass_against_bays_figure(results: MembersResults, k: str):
    """Mass of one member against b for each angle of the grid (thesis Figures 4-3, 4-4)."""
    curves = curves_frame(results)
    member_study = results.studies[k]
    fig, ax = figures.new()
    for phi in results.inputs.settings.phi_grid_deg:
        curve = curves[(curves.member == k) & (curves.phi_deg == float(phi))]
        ax.plot(curve.bays, curve.mass_kg, label=rf"$\phi$ = {phi:g}$^\circ$")
    ax.plot(
        [member_study.chosen.bays], [member_study.chosen.mass_kg], "ko", label="this run's design"
    )
    ax.plot(
        [printed_value(results, f"{SECTION[k]}_bays_{k}")],
        [printed_value(results, f"{SECTION[k]}_mass_{k}")],
        "rx",
        markersize=9,
        label="thesis's design",
    )
    ax.set_xlabel("number of bays b")
    ax.set_ylabel(f"mass of one {LABEL[k]} (kg)")
    ax.set_ylim(0, 3.0 * max(member_study.best_mass_by_phi.values()))
    ax.set_title(
        f"{LABEL[k]}, P = {member_study.spec.load_n:.4g} N, "
        f"l = {member_study.spec.length_m:.5g} m (cf. thesis Fig. {FIGURE_NUMBER[k]})",
        fontsize=9,
    )
    ax.legend()
    return fig


def mass_against_phi_figure(results: MembersResults):
    """Least mass against phi with b continuous, the grid's integer optima, the optimum."""
    fig, ax = figures.new()
    for k, style in (("cross", "-"), ("diagonal", "--")):
        member_study = results.studies[k]
        ax.plot(
            results.phi_curve_deg,
            [column.mass_kg for column in results.phi_curves[k]],
            style,
            label=f"{LABEL[k]}, b continuous",
        )
        grid = sorted(member_study.best_mass_by_phi)
        ax.plot(
            grid,
            [member_study.best_mass_by_phi[phi] for phi in grid],
            "s",
            label=f"{k}: integer b, grid",
        )
        ax.plot(
            [member_study.continuous.phi_deg],
            [member_study.continuous.mass_kg],
            "k*",
            markersize=10,
        )
    ax.plot([], [], "k*", label="continuous optimum")
    ax.set_xlabel(r"diagonal angle $\phi$ (deg)")
    ax.set_ylabel("least mass of one member (kg)")
    ax.set_ylim(0, 3.0 * max(results.studies["diagonal"].best_mass_by_phi.values()))
    ax.legend(fontsize=8)
    return fig


FIGURES = {
    "fig_cross": lambda results: mass_against_bays_figure(results, "cross"),
    "fig_diagonal": lambda results: mass_against_bays_figure(results, "diagonal"),
    "fig_phi": mass_against_phi_figure,
}


def prediction_spec(prediction: tuple) -> str:
    """The scorecard's prediction spec of a study's (kind, arguments...)."""
    if not prediction:
        return ""
    kind, *arguments = prediction
    if kind == "equals":
        return scoring.equals_prediction(*arguments)
    if kind == "span":
        return scoring.span_prediction(*arguments)
    if kind == "within_abs":
        return scoring.format_prediction("within_abs", *arguments)
    if kind == "digits":  # within half a unit of the printed count
        return "digits:0.5"
    raise ValueError(f"unknown prediction kind {kind!r}")


def record(
    recorder: Recorder,
    results: MembersResults,
    notes: Mapping[str, str],
    ledger: Mapping[str, Mapping[str, str]],
) -> None:
    """Hand the scored rows (with their notes) and the ledger entries to the recorder."""
    recorder.scored_rows(results.scored, notes, prediction_spec)
    recorder.findings(ledger)


def text_facts(results: MembersResults) -> dict:
    """What the text macros' words are filled from: the other load sets, escaped for LaTeX."""
    others = [
        {**record, "convention_tex": latex.escape(record["convention"]), "change_kg": change}
        for record, change in zip(results.alternatives, results.alternative_changes_kg, strict=True)
        if not record["in_force"]
    ]
    return {
        "other_load_sets": others,
        "counts": results.counts,
        "in_force_support_kg": results.in_force_support_kg,
    }


def headline(results: MembersResults) -> dict:
    chosen, cross = results.chosen, results.studies["cross"]
    cords = results.cords
    return {
        "load_convention": results.inputs.in_force,
        "cross_mass_kg": chosen["cross"].mass_kg,
        "diagonal_mass_kg": chosen["diagonal"].mass_kg,
        "cross_bays": chosen["cross"].bays,
        "diagonal_bays": chosen["diagonal"].bays,
        "cross_continuous_mass_kg": cross.continuous.mass_kg,
        "cross_continuous_phi_deg": cross.continuous.phi_deg,
        "tension_only_load_n": cords.design_load_n,
        "cord_diameter_m": cords.cord.diameter_m,
        "structure_mass_kg": results.total_mass_kg,
        "support_structure_mass_kg": results.support_mass_kg,
        "load_sets": results.alternatives,
    }


def shown(value, attribute: str | None = None, scale: float = 1.0):
    """A number for the prose, or a dash where the inverse solve found none."""
    if attribute is not None:
        value = float("nan") if value is None else getattr(value, attribute) * scale
    return value if math.isfinite(value) else "--"


def macros(results: MembersResults, text: Mapping[str, str]) -> dict:
    """The stage's macros (prefix Members); ``text`` holds the rendered text macros."""
    inputs, settings, thesis = results.inputs, results.inputs.settings, results.thesis
    geometry, stick, cords = inputs.geometry, inputs.stick, results.cords
    chosen, specs, lengths, counts = (
        results.chosen,
        results.specs,
        results.lengths_m,
        results.counts,
    )
    cross, diagonal = results.studies["cross"], results.studies["diagonal"]
    continuous = cross.continuous
    cord, tributary_cord = cords.cord, cords.tributary_cord
    printed_reading = thesis.printed_reading
    at_stated = thesis.at_printed_inputs["diagonal"]
    inferred_bow = thesis.inferred["imperfection_ratio"]
    inferred_load = thesis.inferred["load_n"]
    low, radii_mass, high = thesis.radii_masses_kg

    def printed(rid):
        return printed_value(results, rid)

    return {
        "LoadConvention": latex.escape(inputs.in_force),
        "AlternativeText": text["AlternativeText"],
        "CrossLoad": round(specs["cross"].load_n, 4),
        "DiagonalLoad": round(specs["diagonal"].load_n, 4),
        "CrossLength": lengths["cross"],
        "DiagonalLength": lengths["diagonal"],
        "CrossCount": counts["cross"],
        "DiagonalCount": counts["diagonal"],
        "CordCount": geometry.tension_only_count,
        "Imperfection": specs["cross"].imperfection_m,
        "CrossBays": int(chosen["cross"].bays),
        "CrossBaysOpt": int(cross.optimum.bays),
        "DiagonalBays": int(chosen["diagonal"].bays),
        "DiagonalBaysOpt": int(diagonal.optimum.bays),
        "CrossMass": chosen["cross"].mass_kg,
        "DiagonalMass": chosen["diagonal"].mass_kg,
        "CrossPhi": cross.selected_phi_deg,
        "CrossLoadRatio": chosen["cross"].load_ratio,
        "CrossRl": chosen["cross"].longeron_radius_m * 1e3,
        "CrossRlPrinted": printed_reading.longeron_radius_m * 1e3,
        "CrossRlThesis": thesis.at_printed_inputs["cross"].longeron_radius_m * 1e3,
        "CrossMassThesis": thesis.at_printed_inputs["cross"].mass_kg,
        "CrossMassPrinted": printed_reading.mass_kg,
        "DiagonalMassStated": at_stated.mass_kg,
        "DiagonalMinStated": thesis.least_stated_mass_kg,
        "DiagonalInferredAol": shown(inferred_bow.value),
        "DiagonalInferredLoad": shown(inferred_load.value),
        "DiagonalInferredLoadThird": shown(inferred_load.value / 3),
        "ContPhi": continuous.phi_deg,
        "ContBays": continuous.bays,
        "ContMass": continuous.mass_kg,
        "ContSaving": 100 * (1 - continuous.mass_kg / cross.chosen.mass_kg),
        "ContDiagPhi": diagonal.continuous.phi_deg,
        "ContDiagMass": diagonal.continuous.mass_kg,
        "ContDiagSaving": 100 * (1 - diagonal.continuous.mass_kg / diagonal.chosen.mass_kg),
        "StickMass": round(cords.stick_mass_kg),
        "SpinRate": cords.spin_rate_rad_s,
        "Radius": cords.radius_m,
        "NineMassTension": cords.nine_mass_tension_n,
        "SpinTension": cords.spin_tension_n,
        "TensionLoad": cords.design_load_n,
        "CordRequired": cord.required_diameter_m * 1e3,
        "CordDiameter": cord.diameter_m * 1e3,
        "CordCapacity": cord.capacity_n,
        "CordMass": cord.mass_kg,
        "TribTensionLoad": tributary_cord.design_load_n,
        "TribCordRequired": tributary_cord.required_diameter_m * 1e3,
        "TotalMass": round(results.total_mass_kg),
        "SupportMass": round(results.support_mass_kg),
        "StickDesign": latex.escape(stick["design"]),
        "StickStructureMass": round(results.stick_structure_mass_kg),
        "ElementMass": round(results.element_mass_kg),
        "CordUtilisation": 100 * cord.utilisation,
        "ThesisDiagonalMass": printed("s443_mass_diagonal"),
        "ThesisDiagonalRl": printed("s443_rl_diagonal"),
        "ThesisDiagonalLoad": printed("s443_load_diagonal"),
        "ThesisCrossLoad": printed("s442_load_cross"),
        "ThesisCordMass": latex.number_tex(inputs.printed["s444_cord_mass"]),
        "ThesisDiagonalLength": inputs.printed["s443_length_diagonal"],
        "ThesisCrossBays": round(printed("s442_bays_cross")),
        "ThesisDiagonalBays": round(printed("s443_bays_diagonal")),
        "DiagonalRl": at_stated.longeron_radius_m * 1e3,
        "DiagonalRd": at_stated.diagonal_radius_m * 1e3,
        "AolRl": shown(inferred_bow.trial, "longeron_radius_m", 1e3),
        "AolRd": shown(inferred_bow.trial, "diagonal_radius_m", 1e3),
        "LoadRl": shown(inferred_load.trial, "longeron_radius_m", 1e3),
        "LoadRd": shown(inferred_load.trial, "diagonal_radius_m", 1e3),
        "LengthInferred": shown(thesis.inferred["length_m"].value),
        "LoadSets": len(inputs.load_sets),
        "DiagonalExcess": 100 * (chosen["diagonal"].mass_kg / printed("s443_mass_diagonal") - 1),
        "YoungsGPa": settings.truss_youngs_modulus_pa / 1e9,
        "Density": settings.truss_density_kg_per_m3,
        "Aol": settings.imperfection_ratio_1,
        "JointPercent": 100 * settings.joint_mass_fraction_1,
        "StickJointPercent": 100 * settings.stick_joint_mass_fraction_1,
        "PhiGrid": ", ".join(f"{phi:g}" for phi in settings.phi_grid_deg),
        "TCLevels": ", ".join(f"{z:g}" for z in sorted(geometry.tension_compression_levels_z_m)),
        "TOLevels": ", ".join(f"{z:g}" for z in sorted(geometry.tension_only_levels_z_m)),
        "LevelCount": len(geometry.levels_z_m),
        "TCLevelCount": len(geometry.tension_compression_levels_z_m),
        "DiagonalRise": geometry.diagonal_rise_m,
        "CordSafety": settings.cord_safety_factor_1,
        "CordStrengthMPa": settings.cord_tensile_strength_pa / 1e6,
        "CordDensity": settings.cord_density_kg_per_m3,
        "TribShare": max(cords.tributary_shares.values()),
        "RadiiMass": round(radii_mass, 2),
        "RadiiMassLow": round(low, 2),
        "RadiiMassHigh": round(high, 2),
        "ThesisDiagonalRd": printed("s443_rd_diagonal"),
        "StatedMass": round(at_stated.mass_kg, 2),
        "StatedOverRadiiPct": round(100 * (at_stated.mass_kg / radii_mass - 1), 2),
        "LoadFactor": inputs.thesis_factor,
        "CrossCompression": inputs.printed_compressions["cross"],
        "DiagonalCompression": inputs.printed_compressions["diagonal"],
        "DiagonalProcedureLoad": thesis.procedure_load_n["diagonal"],
        "DiagonalBandLow": round(thesis.load_band_n["diagonal"][0], 4),
        "DiagonalBandHigh": round(thesis.load_band_n["diagonal"][1], 4),
    }
