"""Vibration stage study (seed 000 ch. 5): the members by conventional analysis, the thesis's
finite-element models, and the structure as designed in this run.

:func:`build_inputs` types the configuration block, the upstream interfaces (``members.json``,
``stick_design.json``) and the printed values; :func:`run` returns a :class:`VibrationResults`
with the values, the tables as plain records, and ``facts``, the computed numbers the ledger's
and notes' words are filled from. The parts are :mod:`studies.vibration_members` (Table 5-1,
the tube test, the element properties), :mod:`studies.vibration_models` (Tables 5-3 and 5-5,
the variant searches, the convergence study) and :mod:`studies.vibration_design` (the
structure as designed). No file I/O.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass

import numpy as np

from lss import vibration as vib
from lss.loads import CROSS, DIAGONAL, STICK
from lss.units import to_si
from pipeline.io import snap_round_off
from pipeline.scoring import printed_decimal, rounds_to_printed
from studies import vibration_design
from studies import vibration_members as members_study
from studies import vibration_models as models_study
from studies.vibration_members import MEMBER_TYPES, SHORT, TENSION, relative
from studies.vibration_settings import VibrationSettings, settings_from_block


@dataclass(frozen=True)
class VibrationInputs:
    block: Mapping  # the configuration block ``vibration`` as read (the words quote it)
    settings: VibrationSettings  # the same, typed
    members_file: Mapping  # members.json: the members and the spin rate of their tensions
    stick_design: Mapping  # stick_design.json of the sizing stage
    printed: Mapping[str, str]  # published id -> value as printed (Table 5-1 to 5-5, text)
    tolerance: Mapping[str, str]  # published id -> stated relative tolerance ("" for none)
    chapter4: members_study.PrintedChapter4

    @property
    def members(self) -> Mapping:
        return self.members_file["members"]


def _printed_si(rows: Mapping[str, Mapping], key: str, unit: str) -> float:
    row = rows[key]
    return to_si(float(printed_decimal(row["published"])), row["unit"], unit)


def printed_chapter4(
    members_rows: Iterable[Mapping],
    sizing_rows: Iterable[Mapping],
    wall_thickness_m: float,
    joint_mass_fraction: float,
) -> members_study.PrintedChapter4:
    """The thesis's printed chapter 2 and 4 design from the published rows of the members and
    sizing stages (sec. 4.2's tube; secs 4.4.2-4.4.3's truss columns)."""
    by_member = {row["id"]: row for row in members_rows}
    by_sizing = {row["id"]: row for row in sizing_rows}
    columns = {}
    for kind, section in ((CROSS, "s442"), (DIAGONAL, "s443")):
        columns[kind] = vib.TrussColumn(
            longeron_radius_m=_printed_si(by_member, f"{section}_rl_{kind}", "m"),
            spacing_m=_printed_si(by_member, f"{section}_H_{kind}", "m"),
            diagonal_radius_m=_printed_si(by_member, f"{section}_rd_{kind}", "m"),
            bays=float(printed_decimal(by_member[f"{section}_bays_{kind}"]["published"])),
            phi_deg=_printed_si(by_member, f"{section}_phi_{kind}", "deg"),
            length_m=_printed_si(by_member, f"{section}_length_{kind}", "m"),
            mass_kg=_printed_si(by_member, f"{section}_mass_{kind}", "kg"),
        )
    return members_study.PrintedChapter4(
        tube_diameter_m=_printed_si(by_sizing, "s42_tube_H", "m"),
        wall_thickness_m=wall_thickness_m,
        columns=columns,
        joint_mass_fraction=joint_mass_fraction,
    )


def build_inputs(
    block: Mapping,
    members_file: Mapping,
    stick_design: Mapping,
    published_rows: Iterable[Mapping],
    chapter4: members_study.PrintedChapter4,
) -> VibrationInputs:
    rows = list(published_rows)
    return VibrationInputs(
        block=block,
        settings=settings_from_block(block),
        members_file=members_file,
        stick_design=stick_design,
        printed={row["id"]: row["published"] for row in rows},
        tolerance={row["id"]: row["tolerance"] for row in rows},
        chapter4=chapter4,
    )


@dataclass(frozen=True)
class VibrationResults:
    inputs: VibrationInputs
    conventional: members_study.ConventionalMembers
    assumptions: list[dict]
    tube: members_study.TubeTest
    properties: members_study.ElementProperties
    model27: models_study.Model27
    model162: models_study.Model162
    rocking: models_study.RockingInertia
    convergence: list[dict]
    designed: vibration_design.DesignedVibration


def run_in_order(tasks: Iterable[tuple[str, Callable[[], dict]]]) -> list[dict]:
    """The convergence tasks one after the other (a caller may pass a parallel runner)."""
    return [task() for _label, task in tasks]


def run(
    inputs: VibrationInputs,
    run_tasks: Callable[[list], list[dict]] = run_in_order,
) -> VibrationResults:
    settings = inputs.settings
    conventional = members_study.conventional_members(
        settings, inputs.members, float(inputs.stick_design["segment_length_m"]), inputs.printed
    )
    model27 = models_study.model_27(settings, inputs.printed)
    return VibrationResults(
        inputs=inputs,
        conventional=conventional,
        assumptions=members_study.mass_assumptions(
            settings, inputs.members, conventional, inputs.printed, inputs.tolerance
        ),
        tube=members_study.tube_test(settings),
        properties=members_study.element_properties(
            settings, inputs.members, inputs.chapter4, inputs.printed
        ),
        model27=model27,
        model162=models_study.model_162(settings, inputs.printed, model27.frequencies_hz),
        rocking=models_study.rocking_inertia(settings),
        convergence=run_tasks(models_study.convergence_tasks(settings)),
        designed=vibration_design.analyse_designed_structure(
            inputs.stick_design,
            inputs.members_file,
            vibration_design.designed_settings({"vibration": inputs.block}),
        ),
    )


# ---------------------------------------------------------------- the structure as designed


def crowded_by(mode: vibration_design.StructuralMode) -> str:
    """The member harmonics within the crowding band of a structural mode ("--": none)."""
    return ", ".join(f"{h.family} {h.harmonic}" for h in mode.crowded_by) or "--"


def designed_mode_rows(designed: vibration_design.DesignedVibration) -> list[dict]:
    """The structural modes at rest and spinning, side by side."""
    return [
        {
            "order": j + 1,
            "rest_mode": rest.number,
            "rest_hz": rest.frequency_hz,
            "spin_mode": spin.number,
            "spin_hz": spin.frequency_hz,
            "shift_percent": 100 * relative(spin.frequency_hz, rest.frequency_hz),
            "rest_crowded_by": crowded_by(rest),
            "spin_crowded_by": crowded_by(spin),
        }
        for j, (rest, spin) in enumerate(
            zip(designed.at_rest.structural_modes, designed.spinning.structural_modes, strict=False)
        )
    ]


DESIGNED_STATES = ("at rest", "spinning")


def designed_state(designed: vibration_design.DesignedVibration, label: str):
    return designed.at_rest if label == "at rest" else designed.spinning


def designed_member_rows(designed: vibration_design.DesignedVibration) -> list[dict]:
    """The first three member harmonics of each type, at rest and spinning."""
    rows = []
    for group in (DIAGONAL, CROSS, TENSION):
        for label in DESIGNED_STATES:
            found = designed_state(designed, label).member_harmonics_hz[group]
            rows.append(
                {
                    "member": group,
                    "state": label,
                    **{
                        f"h{h}_hz": (found[h - 1] if len(found) >= h else np.nan) for h in (1, 2, 3)
                    },
                }
            )
    return rows


def spin_member_rows(designed: vibration_design.DesignedVibration) -> list[dict]:
    """Single members in the spinning frame (ends held by the heavy sticks)."""
    rows = []
    for member in designed.spin_members:
        rest, spinning = member.rest_hz, member.spinning_hz
        rows.append(
            {
                "member": SHORT[member.family],
                "tension_n": member.tension_n,
                "rest_1_hz": rest[0],
                "rest_2_hz": rest[1],
                "spin_1_hz": spinning[0],
                "spin_2_hz": spinning[1],
                # changes below the frequencies' precision are round-off: zero
                **{
                    f"split_{side}_percent": snap_round_off(
                        100 * relative(spinning[k], rest[k]), 100, vib.FREQUENCY_PRECISION
                    )
                    for k, side in enumerate(("low", "high"))
                },
            }
        )
    return rows


# ---------------------------------------------------------------- facts


def _finite_or_nan(values, pick) -> float:
    values = list(values)
    return float(pick(values)) if values else float("nan")


def members_facts(results: VibrationResults) -> dict:
    """Table 5-1 and its mass assumptions."""
    settings, members = results.inputs.settings, results.inputs.members
    conventional, assumptions = results.conventional, results.assumptions
    return {
        "harmonics": int(settings.harmonics),
        "spin_tension_n": conventional.tension_n,
        "stick_span_m": conventional.span_m,
        "stick_mass_per_length": members[STICK]["mass_per_length_kg_per_m"],
        "stick_structural_mass_per_length": members[STICK]["structural_mass_per_length_kg_per_m"],
        "f1_hz": {kind: float(conventional.frequencies_hz[kind][0]) for kind in MEMBER_TYPES},
        "cross_string_f1_hz": float(conventional.cross_string_hz[0]),
        "cross_tensioned_f1_hz": float(conventional.cross_tensioned_hz[0]),
        "cord_mass_designed_kg": members[TENSION]["mass_kg"],
        "stick_no_elements_percent": float(assumptions[1]["f1_hz"] / assumptions[0]["f1_hz"] - 1)
        * 100,
        "cross_longeron_f1_hz": float(assumptions[3]["f1_hz"]),
    }


def tube_facts(tube: members_study.TubeTest, printed: Mapping[str, str]) -> dict:
    """The tube test of sec. 5.2 against the quoted value."""
    return {
        "length_m": tube.length_m,
        "elements": tube.elements,
        "euler_bernoulli_hz": tube.euler_bernoulli_hz,
        "euler_bernoulli_percent": 100
        * relative(
            tube.euler_bernoulli_hz,
            members_study.printed_number(printed, "s52_tube_conventional"),
        ),
        "timoshenko_hz": tube.timoshenko_hz,
        "timoshenko_rounds": rounds_to_printed(
            tube.timoshenko_hz, printed["s52_tube_conventional"]
        ),
        "fe_timoshenko_consistent_hz": tube.fe_hz[("timoshenko", "consistent")],
        "fe": [
            {"theory": theory, "mass": mass, "hz": hz} for (theory, mass), hz in tube.fe_hz.items()
        ],
        "fe_used_hz": tube.fe_used_hz,
        "table_stick_hz": tube.table_5_2_stick_hz,
        "decimals": tube.quoted_decimals,
        "conventional_hz": tube.conventional_hz,
        "rounded_hz": tube.rounded_hz,
        "cut_percent": 100 * relative(tube.conventional_hz, tube.table_5_2_stick_hz),
    }


def model27_facts(model27: models_study.Model27, printed: Mapping[str, str]) -> dict:
    """Table 5-3: the thesis's mass against the printed digits and the condensed consistent
    mass."""
    table_rows = model27.rows
    errors = np.array([row["error_percent"] for row in table_rows])
    shifts = np.array([row["thesis_mass_shift_percent"] for row in table_rows])
    is_high = np.array([row["mode"] >= models_study.LOW_MODES_END for row in table_rows])
    lowering = -shifts[~is_high]
    lowering_high = -shifts[is_high]
    # the same shift as the consistent mass raising the thesis's frequencies
    raising = 1 / (1 - lowering / 100) - 1
    rounded = sum(
        rounds_to_printed(row["ours_hz"], printed[f"t53_mode{row['mode']:02d}"])
        for row in table_rows
    )
    return {
        "dof": model27.model.dof,
        "rigid_body_modes": model27.rigid_body_modes,
        "elastic_modes": model27.model.dof - model27.rigid_body_modes,
        "first_elastic_hz": float(model27.frequencies_hz[6]),
        "best": model27.best,
        "used": model27.used,
        "consistent_high_rms_percent": model27.consistent_high_rms_percent,
        "lumped_high_rms_percent": model27.lumped_high_rms_percent,
        "high_rms_by_joints": dict(model27.high_rms_by_joints),
        "high_max_percent": float(np.max(np.abs(errors[is_high]))),
        "low_max_percent": float(np.max(np.abs(errors[~is_high]))),
        "max_percent": float(np.max(np.abs(errors))),
        "rounded": rounded,
        "modes": len(table_rows),
        "rows": table_rows,
        "lowering_min_percent": float(lowering.min()),
        "lowering_max_percent": float(lowering.max()),
        "raising_min_percent": float(100 * raising.min()),
        "raising_max_percent": float(100 * raising.max()),
        "lowering_high_max_percent": float(np.max(np.abs(lowering_high))),
    }


def rocking_facts(rocking: models_study.RockingInertia, settings: VibrationSettings) -> dict:
    """The rocking inertia of the thesis's single-element mass."""
    thesis_mass = settings.thesis_single_element_mass
    return {
        "element_length_m": rocking.element_length_m,
        "element_mass_kg": rocking.element_mass_kg,
        "thesis": rocking.stick[thesis_mass],
        "model": rocking.stick[settings.model_mass],
        "bare_thesis_ratio": rocking.bare[thesis_mass][1] / rocking.element_mass_kg,
        "bare_consistent_ratio": rocking.bare["consistent"][1] / rocking.element_mass_kg,
        "excess_percent": rocking.excess_percent,
        "bare_excess_percent": rocking.bare_excess_percent,
    }


def model162_facts(model162: models_study.Model162, printed: Mapping[str, str]) -> dict:
    """Table 5-5: the member and structural rows, the prediction column, the subdivision."""

    def number(key):
        return members_study.printed_number(printed, key)

    table_rows = model162.rows
    member_rows = [row for row in table_rows if row["ours_is"] in (CROSS, DIAGONAL)]
    struct_rows = [row for row in table_rows if row["ours_is"] == "structure"]
    struct_lowering = [-100 * relative(row["ours_hz"], row["consistent_hz"]) for row in struct_rows]
    struct_rounded = sum(
        rounds_to_printed(row["ours_hz"], printed[f"t55_fea_mode{row['mode']:02d}"])
        for row in struct_rows
    )
    listed = [rule.mode for rule in model162.rules]
    shift = {rule.mode: rule.decimal_shift for rule in model162.rules}
    from_27 = {rule.mode: rule.from_27dof_mode for rule in model162.rules}
    by_mode = {row["mode"]: row for row in table_rows}
    shifted = [
        {"mode": n, "places": shift[n], "factor": 10 ** shift[n]}
        for n in model162.predicted_off
        if shift[n]
        and rounds_to_printed(by_mode[n]["as_printed_hz"], printed[f"t55_predicted_mode{n:02d}"])
    ]
    copied = [
        {"mode": n, "model27_mode": from_27[n]}
        for n in model162.predicted_off
        if from_27[n]
        and rounds_to_printed(by_mode[n]["as_printed_hz"], printed[f"t55_predicted_mode{n:02d}"])
    ]
    reduced_gap = (
        max(
            abs(relative(model162.reduced_hz[n - 1], model162.modes.frequencies_hz[n - 1]))
            for n in listed
        )
        if model162.reduced_model is not None
        else float("nan")
    )
    third_diagonal = [c for c in model162.clusters if c["group"] == DIAGONAL and c["harmonic"] == 3]
    stated_third = [
        c for c in model162.stated_clusters if c["group"] == DIAGONAL and c["harmonic"] == 3
    ]
    omega_d = model162.diagonal_fundamental_hz
    return {
        "dof": model162.model.dof,
        "stated_dof": model162.stated_model.dof,
        "reduced_dof": model162.reduced_model.dof if model162.reduced_model else None,
        "reduced_every": model162.reduced_every,
        "reduced_max_relative": reduced_gap,
        "reduced_within_precision": bool(abs(reduced_gap) <= vib.FREQUENCY_PRECISION),
        "first_structural": model162.first_structural,
        "stated_first_structural": model162.stated_first_structural,
        "clusters": model162.clusters,
        "stated_third_diagonal_hz": stated_third[0]["frequency_hz"] if stated_third else None,
        "third_diagonal_hz": third_diagonal[0]["frequency_hz"] if third_diagonal else None,
        "omega_d_hz": omega_d,
        "omega_c_hz": model162.cross_fundamental_hz,
        "nine_omega_d_hz": 9 * omega_d,
        "third_harmonic_excess_percent": 100 * relative(number("t55_fea_mode67"), 9 * omega_d),
        "cluster_diagonal": next(
            (c["size"] for c in model162.clusters if c["group"] == DIAGONAL), 0
        ),
        "cluster_cross": next((c["size"] for c in model162.clusters if c["group"] == CROSS), 0),
        "listed_modes": listed,
        "search_variants": len(model162.search),
        "search_rows": model162.search_rows,
        "member_rows": member_rows,
        "struct_rows": struct_rows,
        "rows": table_rows,
        "member_max_percent": _finite_or_nan(
            (abs(row["error_percent"]) for row in member_rows), max
        ),
        "struct_min_percent": _finite_or_nan((row["error_percent"] for row in struct_rows), min),
        "struct_max_percent": _finite_or_nan((row["error_percent"] for row in struct_rows), max),
        "struct_abs_max_percent": _finite_or_nan(
            (abs(row["error_percent"]) for row in struct_rows), max
        ),
        "struct_rounded": struct_rounded,
        "struct_lowering_min_percent": min(struct_lowering, default=np.nan),
        "struct_lowering_max_percent": max(struct_lowering, default=np.nan),
        "predicted_good": [n for n in listed if n not in model162.predicted_off],
        "predicted_shifted": shifted,
        "predicted_copied": copied,
    }


def convergence_facts(convergence: list[dict]) -> dict:
    """The convergence study: its full (6 DOF/node) rows, else all."""
    full_rows = sorted(
        (row for row in convergence if row["dof_per_node"] == "6"),
        key=lambda row: row["divisions"],
    ) or sorted(convergence, key=lambda row: row["divisions"])
    return {
        "struct_coarse_hz": float(full_rows[0]["structural_1_hz"]),
        "struct_fine_hz": float(full_rows[-1]["structural_1_hz"]),
        "divisions_coarse": int(full_rows[0]["divisions"]),
        "divisions_fine": int(full_rows[-1]["divisions"]),
    }


def designed_facts(designed: vibration_design.DesignedVibration) -> dict:
    """The structure as designed, at rest and spinning."""
    first_rest = designed.first_structural_hz_at_rest
    first_spin = designed.first_structural_hz_spinning
    spin_rate = designed.spin_rate_rad_s
    cross_rest = designed.at_rest.member_harmonics_hz[CROSS]
    cross_spin = designed.spinning.member_harmonics_hz[CROSS]
    cord_spin = designed.spinning.member_harmonics_hz[TENSION]
    diagonal_spin = designed.spinning.member_harmonics_hz[DIAGONAL]
    mode_rows = designed_mode_rows(designed)
    spin_rows = spin_member_rows(designed)
    return {
        "first_rest_hz": first_rest if first_rest is not None else np.nan,
        "first_spin_hz": first_spin if first_spin is not None else np.nan,
        "shift_percent": 100 * relative(first_spin, first_rest)
        if first_rest is not None and first_spin is not None
        else np.nan,
        "cross_rest_hz": cross_rest[0] if cross_rest else np.nan,
        "cross_spin_hz": cross_spin[0] if cross_spin else np.nan,
        "cord_spin_hz": cord_spin[0] if cord_spin else np.nan,
        "crowded_rest": int(sum(1 for row in mode_rows if row["rest_crowded_by"] != "--")),
        "crowded_spin": int(sum(1 for row in mode_rows if row["spin_crowded_by"] != "--")),
        "spin_rate_rad_s": spin_rate,
        "spin_frame_hz": spin_rate / (2 * np.pi),
        "free_growth_ratio": designed.free_growth_per_s / spin_rate,
        # size of the rotating-frame terms left out, (Omega / omega)^2
        "spin_ratio_structural": (spin_rate / (2 * np.pi * first_spin)) ** 2
        if first_spin is not None
        else np.nan,
        "spin_ratio_cross": (spin_rate / (2 * np.pi * cross_spin[0])) ** 2
        if cross_spin
        else np.nan,
        "spin_ratio_diagonal": (spin_rate / (2 * np.pi * diagonal_spin[0])) ** 2,
        "spin_diagonal_low_hz": float(spin_rows[0]["spin_1_hz"]),
        "spin_diagonal_high_hz": float(spin_rows[0]["spin_2_hz"]),
        "spin_diagonal_rest_hz": float(spin_rows[0]["rest_1_hz"]),
        "spin_cross_low_hz": float(spin_rows[1]["spin_1_hz"]),
        "spin_cross_rest_hz": float(spin_rows[1]["rest_1_hz"]),
    }


def facts(results: VibrationResults) -> dict:
    """The computed numbers the macros and the ledger's and notes' words are filled from."""
    block, printed = results.inputs.block, results.inputs.printed
    return {
        "block": dict(block),
        "precision": vib.FREQUENCY_PRECISION,
        **members_facts(results),
        "tube": tube_facts(results.tube, printed),
        "properties": {
            "unexplained": results.properties.unexplained,
            "matches": results.properties.matches,
            "differences": results.properties.differences,
        },
        "model27": model27_facts(results.model27, printed),
        "rocking": rocking_facts(results.rocking, results.inputs.settings),
        "model162": model162_facts(results.model162, printed),
        "convergence": convergence_facts(results.convergence),
        "designed": designed_facts(results.designed),
    }
