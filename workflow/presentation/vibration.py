"""How the vibration stage's results are shown: its tables declared as data, its figures as
functions of the results, its macros, its headline and its scored rows.

The words are the paper's: table and figure captions in ``paper/sections/vibration.tex``, the
ledger's in ``paper/ledger/vibration.yaml``, the scored rows' notes in
``paper/notes/vibration.yaml``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pandas as pd

from lss import femodal
from lss import vibration as vib
from lss.loads import CROSS, DIAGONAL, MEMBERS, STICK
from pipeline import figures, io, latex, ledger_text, scoring
from pipeline.record import Recorder
from studies import vibration as study
from studies.vibration_members import MEMBER_TYPES, SHORT, TENSION

LABEL = {
    STICK: "antenna stick segment",
    CROSS: "tension-compression cross member",
    DIAGONAL: "diagonal member",
    TENSION: "tension-only member",
}
# A scored finite-element frequency is written at the digits of its precision on any machine
# (lss.vibration.FREQUENCY_PRECISION, itself about 100 times the spread measured across OpenBLAS
# kernels), so that round-off seldom straddles its last digit, and three digits beyond the five
# the thesis prints, so that rounding it twice seldom changes a verdict.
FE_SCORED_DIGITS = round(-math.log10(vib.FREQUENCY_PRECISION))


def fe_scored(frequency_hz: float) -> float:
    """A finite-element frequency as the scorecard gets it (:data:`FE_SCORED_DIGITS`)."""
    return io.rounded(float(frequency_hz), FE_SCORED_DIGITS)


def _table_5_1() -> latex.Table:
    columns, headers = ["harmonic"], {"harmonic": "$r$"}
    for kind in MEMBER_TYPES:
        columns += [f"{kind}_thesis_hz", f"{kind}_hz"]
        headers[f"{kind}_thesis_hz"] = f"{SHORT[kind]}, thesis"
        headers[f"{kind}_hz"] = f"{SHORT[kind]}, ours"
    return latex.Table(
        columns=tuple(columns),
        headers=headers,
        formats={c: "{:.5g}" for c in columns[1:]} | {"harmonic": "{:.0f}"},
    )


TABLES = {
    "table_5_1": _table_5_1(),
    "assumptions": latex.Table(
        columns=(
            "member",
            "assumption",
            "mass_per_length_kg_per_m",
            "tension_n",
            "f1_hz",
            "thesis_f1_hz",
            "error_percent",
            "reproduces",
        ),
        headers={
            "reproduces": "reproduces",
            "member": "member",
            "assumption": "mass taken",
            "mass_per_length_kg_per_m": "$m$ (kg/m)",
            "tension_n": "$T$ (N)",
            "f1_hz": "$f_1$ (Hz)",
            "thesis_f1_hz": "thesis (Hz)",
            "error_percent": "error (\\%)",
        },
        formats={
            "mass_per_length_kg_per_m": "{:.5g}",
            "tension_n": "{:.5g}",
            "f1_hz": "{:.5g}",
            "thesis_f1_hz": "{:.5g}",
            "error_percent": "{:.3f}",
        },
    ),
    "properties": latex.Table(
        columns=(
            "table",
            "member",
            "area_m2",
            "designed_area_m2",
            "inertia_m4",
            "designed_inertia_m4",
            "mass_per_length_kg_per_m",
            "designed_mass_per_length_kg_per_m",
            "w1_hz",
        ),
        headers={
            "table": "table",
            "member": "member",
            "area_m2": "$A$ (m$^2$)",
            "designed_area_m2": "ours",
            "inertia_m4": "$I$ (m$^4$)",
            "designed_inertia_m4": "ours",
            "mass_per_length_kg_per_m": "$\\rho A$ (kg/m)",
            "designed_mass_per_length_kg_per_m": "ours $m$",
            "w1_hz": "$f_1$ (Hz)",
        },
        formats={
            "area_m2": "{:.4g}",
            "designed_area_m2": "{:.4g}",
            "inertia_m4": "{:.4g}",
            "designed_inertia_m4": "{:.4g}",
            "mass_per_length_kg_per_m": "{:.4g}",
            "designed_mass_per_length_kg_per_m": "{:.4g}",
            "w1_hz": "{:.5g}",
        },
    ),
    "variants": latex.Table(
        columns=(
            "joints",
            "mass",
            "theory",
            "mode7_hz",
            "mode8_hz",
            "mode22_hz",
            "rms_low_percent",
            "max_low_percent",
            "rms_high_percent",
        ),
        headers={
            "joints": "joints",
            "mass": "mass matrix",
            "theory": "beam",
            "mode7_hz": "mode 7",
            "mode8_hz": "mode 8",
            "mode22_hz": "mode 22",
            "rms_low_percent": "rms 7--21",
            "max_low_percent": "max 7--21",
            "rms_high_percent": "rms 22--27",
        },
        formats={
            "mode7_hz": "{:.5f}",
            "mode8_hz": "{:.5f}",
            "mode22_hz": "{:.4f}",
            "rms_low_percent": "{:.2f}",
            "max_low_percent": "{:.2f}",
            "rms_high_percent": "{:.2f}",
        },
    ),
    "table_5_3": latex.Table(
        columns=(
            "mode",
            "thesis_hz",
            "ours_hz",
            "error_percent",
            "consistent_hz",
            "thesis_mass_shift_percent",
        ),
        headers={
            "mode": "mode",
            "thesis_hz": "thesis (Hz)",
            "ours_hz": "ours (Hz)",
            "error_percent": "error (\\%)",
            "consistent_hz": "condensed (Hz)",
            "thesis_mass_shift_percent": "shift (\\%)",
        },
        formats={
            "mode": "{:.0f}",
            "thesis_hz": "{:.5g}",
            "ours_hz": "{:.6g}",
            "error_percent": "{:+.4f}",
            "consistent_hz": "{:.5g}",
            "thesis_mass_shift_percent": "{:+.2f}",
        },
    ),
    "table_5_5": latex.Table(
        columns=(
            "mode",
            "ours_is",
            "thesis_hz",
            "ours_hz",
            "error_percent",
            "rule",
            "thesis_predicted_hz",
            "rule_hz",
        ),
        headers={
            "mode": "mode",
            "ours_is": "ours is",
            "thesis_hz": "thesis (Hz)",
            "ours_hz": "ours (Hz)",
            "error_percent": "error (\\%)",
            "rule": "rule",
            "thesis_predicted_hz": "thesis pred.",
            "rule_hz": "rule (Hz)",
        },
        formats={
            "mode": "{:.0f}",
            "thesis_hz": "{:.5g}",
            "ours_hz": "{:.5g}",
            "error_percent": "{:.2f}",
            "thesis_predicted_hz": "{:.5g}",
            "rule_hz": "{:.5g}",
        },
    ),
    "convergence": latex.Table(
        columns=(
            "divisions",
            "dof_per_node",
            "dof",
            "diagonal_1_hz",
            "diagonal_3_hz",
            "cross_1_hz",
            "structural_1_hz",
            "structural_2_hz",
            "structural_3_hz",
            "first_structural_mode",
        ),
        headers={
            "divisions": "elements",
            "dof_per_node": "DOF/node",
            "dof": "DOF",
            "diagonal_1_hz": "diag. 1",
            "diagonal_3_hz": "diag. 3",
            "cross_1_hz": "cross 1",
            "structural_1_hz": "struct. 1",
            "structural_2_hz": "struct. 2",
            "structural_3_hz": "struct. 3",
            "first_structural_mode": "mode no.",
        },
        formats={
            "divisions": "{:.0f}",
            "dof": "{:.0f}",
            "diagonal_1_hz": "{:.6f}",
            "diagonal_3_hz": "{:.6f}",
            "cross_1_hz": "{:.6f}",
            "structural_1_hz": "{:.5f}",
            "structural_2_hz": "{:.5f}",
            "structural_3_hz": "{:.5f}",
            "first_structural_mode": "{:.0f}",
        },
    ),
    "designed": latex.Table(
        columns=(
            "order",
            "rest_mode",
            "rest_hz",
            "rest_crowded_by",
            "spin_mode",
            "spin_hz",
            "shift_percent",
            "spin_crowded_by",
        ),
        headers={
            "order": "",
            "rest_mode": "mode",
            "rest_hz": "at rest (Hz)",
            "rest_crowded_by": "member harmonics near",
            "spin_mode": "mode",
            "spin_hz": "spinning (Hz)",
            "shift_percent": "shift (\\%)",
            "spin_crowded_by": "member harmonics near",
        },
        formats={
            "order": "{:.0f}",
            "rest_mode": "{:.0f}",
            "spin_mode": "{:.0f}",
            "rest_hz": "{:.5f}",
            "spin_hz": "{:.5f}",
            "shift_percent": "{:+.2f}",
        },
    ),
    "spin_members": latex.Table(
        headers={
            "member": "member",
            "tension_n": "$T$ (N)",
            "rest_1_hz": "rest, 1 (Hz)",
            "rest_2_hz": "rest, 2 (Hz)",
            "spin_1_hz": "spinning, 1",
            "spin_2_hz": "spinning, 2",
            "split_low_percent": "change 1 (\\%)",
            "split_high_percent": "change 2 (\\%)",
        },
        formats={
            "tension_n": "{:.4g}",
            "rest_1_hz": "{:.5f}",
            "rest_2_hz": "{:.5f}",
            "spin_1_hz": "{:.5f}",
            "spin_2_hz": "{:.5f}",
            "split_low_percent": "{:+.1f}",
            "split_high_percent": "{:+.1f}",
        },
    ),
}


def frames(results: study.VibrationResults) -> dict[str, pd.DataFrame]:
    """Every table the stage writes as CSV (those of :data:`TABLES` also as LaTeX)."""
    return {
        "table_5_1": pd.DataFrame(results.conventional.rows),
        "assumptions": pd.DataFrame(results.assumptions),
        "tube": pd.DataFrame(results.tube.rows),
        "properties": pd.DataFrame(results.properties.rows),
        "variants": pd.DataFrame(results.model27.variants),
        "variants162": pd.DataFrame(results.model162.search_rows),
        "table_5_3": pd.DataFrame(results.model27.rows),
        "table_5_5": pd.DataFrame(results.model162.rows),
        "convergence": pd.DataFrame(results.convergence),
        "designed": pd.DataFrame(study.designed_mode_rows(results.designed)),
        "designed_members": pd.DataFrame(study.designed_member_rows(results.designed)),
        "spin_members": pd.DataFrame(study.spin_member_rows(results.designed)),
    }


# ---------------------------------------------------------------- figures


def convergence_figure(results: study.VibrationResults):
    convergence = pd.DataFrame(results.convergence)
    omega_d = results.model162.diagonal_fundamental_hz
    fig, ax = figures.new()
    for style, per_node in zip(("-o", "--s"), ("3 (Guyan)", "6"), strict=True):
        rows = convergence[convergence.dof_per_node == per_node]
        ax.plot(
            rows.divisions,
            study.models_study.error_percent(rows.diagonal_3_hz, 9 * omega_d),
            style,
            label=f"diagonal, 3rd harmonic, {per_node} DOF/node",
        )
        ax.plot(
            rows.divisions,
            study.models_study.error_percent(rows.diagonal_1_hz, omega_d),
            style,
            label=f"diagonal, 1st harmonic, {per_node} DOF/node",
        )
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("elements per cross and diagonal member")
    ax.set_ylabel("error against the exact beam (%)")
    ax.legend(fontsize=8)
    return fig


def mode_figure(model, modes, classified, shown: int, title: str):
    """The first ``shown`` structural modes of a model, the diagonals left out."""
    structural = [mode for mode in classified if mode.structural][:shown]
    fig = figures.plt.figure(figsize=(4.0 * max(1, len(structural)), 4.2))
    assembled = model.assembled
    xyz = assembled.node_xyz
    size = float(np.max(np.ptp(xyz, axis=0)))
    for place, mode in enumerate(structural):
        ax = fig.add_subplot(1, len(structural), place + 1, projection="3d")
        moved_by = assembled.translations(modes.shapes[:, mode.number - 1])
        # joints that do not move come out as round-off of either sign: zero
        moved_by = io.snap_round_off(moved_by, float(np.max(np.abs(moved_by))), vib.SHAPE_PRECISION)
        scale = 0.12 * size / max(float(np.max(np.abs(moved_by))), 1e-300)
        for group, chain in zip(model.groups, assembled.member_nodes, strict=True):
            if group == DIAGONAL:
                continue  # omitted for clarity, as in the thesis's figures
            points = xyz[list(chain)]
            ax.plot(*points.T, color="0.75", lw=0.8)
            moved = points + scale * moved_by[list(chain)]
            ax.plot(*moved.T, color="C0" if group == STICK else "C1", lw=1.4)
        ax.set_title(f"mode {mode.number}: {mode.frequency_hz:.4g} Hz", fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_zticks([])
        ax.view_init(elev=20, azim=-60)
    fig.suptitle(title, fontsize=10)
    return fig


def modes_27_figure(results: study.VibrationResults):
    model27 = results.model27
    return mode_figure(
        model27.model,
        model27.modes,
        model27.classified,
        int(results.inputs.settings.mode_shapes),
        "27-DOF model: first structural modes (cf. thesis Figs 5-2 to 5-4)",
    )


def modes_162_figure(results: study.VibrationResults):
    model162 = results.model162
    return mode_figure(
        model162.model,
        model162.modes,
        model162.classified,
        int(results.inputs.settings.mode_shapes),
        f"{model162.model.dof}-DOF model: first structural modes (cf. thesis Figs 5-5 to 5-7)",
    )


def spectrum_figure(results: study.VibrationResults):
    designed = results.designed
    fig, ax = figures.new()
    families = ((CROSS, "C1"), (DIAGONAL, "C2"), (TENSION, "C3"))
    for y, label in ((1.0, "at rest"), (0.0, "spinning")):
        state = study.designed_state(designed, label)
        structural = [mode.frequency_hz for mode in state.structural_modes]
        ax.plot(structural, [y] * len(structural), "k|", markersize=22)
        for k, (group, color) in enumerate(families):
            near = [f for f in state.member_harmonics_hz[group] if f < 2 * structural[-1]]
            ax.plot(near, [y + 0.15 + 0.1 * k] * len(near), "o", color=color, markersize=4)
    for group, color in families:
        ax.plot([], [], "o", color=color, label=f"{LABEL[group]} harmonics")
    ax.plot([], [], "k|", markersize=10, label="structural modes")
    ax.set_xscale("log")
    ax.set_yticks([0.2, 1.2])
    ax.set_yticklabels(["spinning", "at rest"])
    ax.set_ylim(-0.3, 1.8)
    ax.set_xlabel("frequency (Hz)")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title("Structure as designed: member harmonics among the structural modes", fontsize=9)
    return fig


FIGURES = {
    "fig_convergence": convergence_figure,
    "fig_modes_27": modes_27_figure,
    "fig_modes_162": modes_162_figure,
    "fig_spectrum": spectrum_figure,
}


# ---------------------------------------------------------------- headline and macros


def headline(results: study.VibrationResults) -> dict:
    conventional, designed = results.conventional, results.designed
    return {
        "stick_f1_hz": float(conventional.frequencies_hz[STICK][0]),
        "cross_f1_hz": float(conventional.frequencies_hz[CROSS][0]),
        "diagonal_f1_hz": float(conventional.frequencies_hz[DIAGONAL][0]),
        "cord_f1_hz": float(conventional.frequencies_hz[TENSION][0]),
        "cross_string_f1_hz": float(conventional.cross_string_hz[0]),
        "tube_test_fe_hz": results.tube.fe_used_hz,
        "model27_first_elastic_hz": float(results.model27.frequencies_hz[6]),
        "model27_rigid_body_modes": results.model27.rigid_body_modes,
        "model162_dof": results.model162.model.dof,
        "model162_first_structural_mode": results.model162.first_structural,
        "designed_first_structural_hz_at_rest": designed.first_structural_hz_at_rest,
        "designed_first_structural_hz_spinning": designed.first_structural_hz_spinning,
        "spin_rate_rad_s": designed.spin_rate_rad_s,
    }


def _words(name: str) -> str:
    """A configuration name as the report prints it (underscores as spaces), escaped."""
    return latex.escape(name.replace("_", " "))


def macros(results: study.VibrationResults, facts: Mapping) -> dict:
    """The ``\\Vibration...`` macros; a quantity this configuration does not produce (e.g. no
    cords) is printed as a dash."""
    settings = results.inputs.settings
    printed = results.inputs.printed
    f1, tube, designed = facts["f1_hz"], facts["tube"], facts["designed"]
    model27, model162 = facts["model27"], facts["model162"]
    convergence = facts["convergence"]
    values = {
        "Harmonics": facts["harmonics"],
        "SpinTension": facts["spin_tension_n"],
        "StickSpan": facts["stick_span_m"],
        "StickMpl": facts["stick_mass_per_length"],
        "StickStructMpl": facts["stick_structural_mass_per_length"],
        "StickFOne": f1[STICK],
        "CrossFOne": f1[CROSS],
        "DiagonalFOne": f1[DIAGONAL],
        "CordFOne": f1[TENSION],
        "CordDesignedFOne": results.designed.cord_f1_hz,
        "CordMassThesis": settings.thesis_cord_mass_kg,
        "CordMassDesigned": facts["cord_mass_designed_kg"],
        "CrossStringFOne": facts["cross_string_f1_hz"],
        "CrossTensionedFOne": facts["cross_tensioned_f1_hz"],
        "TubeEB": tube["euler_bernoulli_hz"],
        "TubeTim": tube["timoshenko_hz"],
        "TubeFE": tube["fe_used_hz"],
        "TubeElements": tube["elements"],
        "RigidCount": model27["rigid_body_modes"],
        "RigidShare": vib.RIGID_BODY_EIGENVALUE_SHARE,
        "ElasticMin": model27["first_elastic_hz"],
        "ModelDof": model27["dof"],
        "ElasticCount": model27["elastic_modes"],
        "ModelMembers": len(MEMBERS),
        # the translations a node keeps once the rotations are condensed out
        "NodeTranslations": len(femodal.TRANSLATIONS),
        "ShearAreaRatio": settings.shear_area_ratio,
        "BestRms": float(model27["best"]["rms_low_percent"]),
        "UsedRms": float(model27["used"]["rms_low_percent"]),
        "BestJoints": latex.escape(str(model27["best"]["joints"])),
        "BestMass": latex.escape(str(model27["best"]["mass"])),
        "HighMax": model27["high_max_percent"],
        "LowMax": model27["low_max_percent"],
        "RefinedDivisions": int(settings.refined_divisions),
        "StatedDivisions": int(settings.stated_divisions),
        "RefinedDof": model162["dof"],
        "StatedDof": model162["stated_dof"],
        "FirstStructRefined": model162["first_structural"],
        "FirstStructStated": model162["stated_first_structural"],
        "OmegaD": model162["omega_d_hz"],
        "OmegaC": model162["omega_c_hz"],
        "NineOmegaD": model162["nine_omega_d_hz"],
        "DesignedDof": results.designed.at_rest.dof,
        "DesignedSpinDof": results.designed.spinning.dof,
        "DesignedFirstRest": designed["first_rest_hz"],
        "DesignedFirstSpin": designed["first_spin_hz"],
        "DesignedShift": designed["shift_percent"],
        "DesignedCrossRest": designed["cross_rest_hz"],
        "DesignedCrossSpin": designed["cross_spin_hz"],
        "DesignedCordSpin": designed["cord_spin_hz"],
        "CrowdedRest": designed["crowded_rest"],
        "CrowdedSpin": designed["crowded_spin"],
        "DesignedModes": int(settings.designed_modes),
        "CrowdingBand": 100 * settings.crowding_band,
        "SpinRate": designed["spin_rate_rad_s"],
        "DesignedDivisions": int(settings.designed_divisions),
        "StructuralShare": settings.structural_share,
        "SpinDiagonalLow": designed["spin_diagonal_low_hz"],
        "SpinDiagonalHigh": designed["spin_diagonal_high_hz"],
        "SpinDiagonalRest": designed["spin_diagonal_rest_hz"],
        "SpinCrossLow": designed["spin_cross_low_hz"],
        "SpinCrossRest": designed["spin_cross_rest_hz"],
        "SpinFrameHz": designed["spin_frame_hz"],
        "FreeGrowth": results.designed.free_growth_per_s,
        "FreeGrowthRatio": designed["free_growth_ratio"],
        "SpinRatioStructural": designed["spin_ratio_structural"],
        "SpinRatioCross": designed["spin_ratio_cross"],
        "SpinRatioDiagonal": designed["spin_ratio_diagonal"],
        "TableFiveTwoStick": tube["table_stick_hz"],
        "StickNoElementsPercent": facts["stick_no_elements_percent"],
        "ThirdHarmonicExcess": model162["third_harmonic_excess_percent"],
        "ThesisTube": printed["s52_tube_conventional"],
        "TubeLength": tube["length_m"],
        "ThesisRefinedDof": printed["s522_dof"],
        "ClusterDiagonal": model162["cluster_diagonal"],
        "ClusterCross": model162["cluster_cross"],
        "InteriorNodes": int(settings.refined_divisions) - 1,
        "ConvStructCoarse": convergence["struct_coarse_hz"],
        "ConvStructFine": convergence["struct_fine_hz"],
        "ConvDivCoarse": convergence["divisions_coarse"],
        "ConvDivFine": convergence["divisions_fine"],
        "CrossLongeronFOne": facts["cross_longeron_f1_hz"],
        "TubeArea": settings.tube_test_area_m2,
        "ModelJoints": latex.escape(settings.model_joints),
        "ModelMass": _words(settings.model_mass),
        "ModelTheory": latex.escape(settings.model_theory.replace("_", "-")),
        "ConsHigh": model27["consistent_high_rms_percent"],
        "PinnedHigh": model27["high_rms_by_joints"]["pinned"],
        "RigidHigh": model27["high_rms_by_joints"]["rigid"],
        "LumpHigh": model27["lumped_high_rms_percent"],
        "ConvergenceGrid": ", ".join(str(int(d)) for d in settings.convergence_divisions),
        "MemberModeMaxErr": model162["member_max_percent"],
        "StructModeMinErr": model162["struct_min_percent"],
        "StructModeMaxErr": model162["struct_max_percent"],
        "ThesisMass": _words(settings.thesis_single_element_mass),
        "ThesisMassMax": model27["max_percent"],
        "ThesisMassRounded": model27["rounded"],
        "ThesisMassModes": model27["modes"],
        "RockingExcess": facts["rocking"]["bare_excess_percent"],
        "RockingExcessStick": facts["rocking"]["excess_percent"],
        "LoweringMin": model27["lowering_min_percent"],
        "LoweringMax": model27["lowering_max_percent"],
        "RaisingMin": model27["raising_min_percent"],
        "RaisingMax": model27["raising_max_percent"],
        "LoweringHighMax": model27["lowering_high_max_percent"],
        "StructLoweringMin": model162["struct_lowering_min_percent"],
        "StructLoweringMax": model162["struct_lowering_max_percent"],
        "StructModeAbsMax": model162["struct_abs_max_percent"],
        "SearchVariants": model162["search_variants"],
        "TubeCut": tube["conventional_hz"],
        "TubeRounded": f"{tube['rounded_hz']:.{tube['decimals']}f}",
        "PropsExplained": len(facts["properties"]["unexplained"]),
        # the numbers of the table captions, at the digits the captions print
        "ThesisModeSeven": printed["t53_mode07"],
        "ThesisModeEight": printed["t53_mode08"],
        "ThesisModeTwentyTwo": printed["t53_mode22"],
        "ExactOmegaD": f"{model162['omega_d_hz']:.6f}",
        "ExactNineOmegaD": f"{model162['nine_omega_d_hz']:.6f}",
        "ExactOmegaC": f"{model162['omega_c_hz']:.6f}",
        "SpinRateDigits": f"{designed['spin_rate_rad_s']:.5g}",
    }
    return {
        key: ("--" if isinstance(value, float) and not math.isfinite(value) else value)
        for key, value in values.items()
    }


# ---------------------------------------------------------------- scored rows


def note_key(published_id: str) -> str:
    """The key of a scored row's note in ``paper/notes/vibration.yaml``: a table's column shares
    one note (t51 for every Table 5-1 entry, t53 for every Table 5-3 mode, ...)."""
    table, _, rest = published_id.partition("_")
    if table in ("t51", "t53"):
        return table
    if table in ("t52", "t54"):
        return "w1" if rest.endswith("_w1") else "property"
    if table == "t55":
        return "t55_" + rest.split("_", 1)[0]
    return published_id


def scored_rows(results: study.VibrationResults) -> list[dict]:
    """Every scored value: id, reproduced, ledger, prediction and the row its note reads."""
    printed = results.inputs.printed
    conventional, tube = results.conventional, results.tube
    model27, model162 = results.model27, results.model162
    rows = []

    def add(key, value, ledger="", prediction="", row=None):
        rows.append(
            {"id": key, "value": value, "ledger": ledger, "prediction": prediction, "row": row}
        )

    for record in conventional.rows:
        for kind in MEMBER_TYPES:
            key = f"t51_{kind}_f{record['harmonic']}"
            if key in printed:
                add(key, record[f"{kind}_hz"])
    add("s51_spin_tension", conventional.tension_n)
    add("s51_cross_string_f1", float(conventional.cross_string_hz[0]))
    # what it predicts: the thesis's procedure (cut digits) gives the printed digits
    add("s52_tube_conventional", tube.conventional_hz, "vibration-tube-conventional", "digits:0.5")
    add("s52_tube_fe", fe_scored(tube.fe_used_hz))
    for fundamental in results.properties.fundamentals:
        add(fundamental["id"], fundamental["reproduced"])
    for match in results.properties.matches:
        # explained only while the printed value lies among the candidates' values: what it
        # predicts is that the value stays among them
        searched = not match["hit"] and match["bracketed"]
        add(
            match["id"],
            match["reproduced"],
            "vibration-element-properties" if searched else "",
            scoring.span_prediction(match["printed_value"], match["values"]) if searched else "",
            match,
        )
    for record in model27.rows:
        # what it predicts: this mass reproduces the printed digits
        key = f"t53_mode{record['mode']:02d}"
        add(key, fe_scored(record["ours_hz"]), "vibration-structural-modes", "digits:0.5")
    add("s521_dof", model27.model.dof)
    add(
        "s522_dof",
        model162.model.dof,
        ""
        if scoring.rounds_to_printed(model162.model.dof, printed["s522_dof"])
        else "vibration-162-dof",
    )
    rules = {rule.mode: rule for rule in model162.rules}
    for record, explained in zip(model162.rows, model162.explanations, strict=True):
        n = record["mode"]
        why, spread = explained["explained_by"], explained["spread"]
        ours = record["ours_hz"]
        # what it predicts: the mode stays among the values the formulations searched give (the
        # printed one lies among them)
        add(
            f"t55_fea_mode{n:02d}",
            fe_scored(ours),
            why,
            scoring.span_prediction(record["thesis_hz"], [*spread, fe_scored(ours)])
            if why and spread and math.isfinite(ours)
            else "",
            record,
        )
        # what it predicts: the column as the thesis filled it gives the printed digits
        slipped = explained["predicted_explained"]
        add(
            f"t55_predicted_mode{n:02d}",
            fe_scored(record["as_printed_hz"]),
            "vibration-predicted" if slipped else "",
            "digits:0.5" if slipped else "",
            {"rule": rules[n]},
        )
    return rows


def record(
    recorder: Recorder,
    results: study.VibrationResults,
    facts: Mapping,
    note_templates: Mapping[str, str],
    entries: Mapping[str, Mapping[str, str]],
) -> None:
    """Hand the scored rows (each with its note, rendered from its template with the row) and
    the ledger entries to ``recorder``."""
    rows = scored_rows(results)
    stale = sorted(set(note_templates) - {note_key(row["id"]) for row in rows})
    if stale:
        raise ValueError(f"notes for ids that are not scored: {stale}")
    for row in rows:
        template = note_templates.get(note_key(row["id"]), "")
        note = ledger_text.render(
            str(template), {**facts, "row": row["row"]}, f"note of {row['id']}"
        )
        recorder.value(
            row["id"], row["value"], note=note, ledger=row["ledger"], prediction=row["prediction"]
        )
    for key, fields in entries.items():
        recorder.finding(key, **fields)
