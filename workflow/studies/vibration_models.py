"""The thesis's finite-element models of the structure (seed 000 sec. 5.2): the 27-DOF model
of Table 5-3 and its variants, the refined (162-DOF) model of Table 5-5 with the search over
the subdivided members' formulation and the reading of its prediction column, and the
convergence of the member and structural modes as the members are cut into more elements.

Pure functions of the typed configuration (studies.vibration_settings) and the printed values
(published id -> value as printed); no file I/O.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from functools import partial

import numpy as np

from lss import femodal
from lss import vibration as vib
from lss.loads import CROSS, DIAGONAL, STICK
from pipeline.io import resolve
from pipeline.scoring import rounds_to_printed
from studies.vibration_members import (
    beam_fundamental_hz,
    printed_number,
    relative,
    table_sections,
    thesis_lengths,
)
from studies.vibration_settings import VibrationSettings

# A relative difference of two frequencies is resolved on a grid 100 times their precision.
FREQUENCY_DIFFERENCE_GRID = 100 * vib.FREQUENCY_PRECISION
TABLE_5_3_MODES = range(7, 28)  # the elastic modes of the 27-DOF model
LOW_MODES_END = 22  # modes 7-21 are structural, 22-27 the sticks' axial modes
MEMBER_GROUPS = (DIAGONAL, CROSS)
CLUSTER_HARMONICS = 3


def frequency_percent(relative_difference: float) -> float:
    """A relative difference of frequencies in percent, on :data:`FREQUENCY_DIFFERENCE_GRID`."""
    return resolve(100 * relative_difference, 100 * FREQUENCY_DIFFERENCE_GRID)


def error_percent(frequencies_hz, exact_hz: float) -> list[float]:
    """|f / exact - 1| in percent, to the frequencies' precision (below it: zero)."""
    errors = np.abs(np.asarray(frequencies_hz) / exact_hz - 1) * 100
    return [resolve(error, 100 * FREQUENCY_DIFFERENCE_GRID) for error in errors]


def nine_joint(settings: VibrationSettings, sections, **options) -> vib.NineJointModel:
    """The thesis's nine-joint model at its geometry, with the configured joints, beam theory
    and mass unless ``options`` says otherwise."""
    chosen = {
        "pinned": settings.model_joints == "pinned",
        "theory": settings.model_theory,
        "mass": settings.model_mass,
    } | options
    return vib.nine_joint_model(
        settings.thesis_half_stick_length_m, settings.thesis_circumradius_m, sections, **chosen
    )


@dataclass(frozen=True)
class Model27:
    """The 27-DOF model (Table 5-2 properties) with the thesis's single-element mass, the
    configured mass, and every variant of joint, mass matrix and beam theory."""

    model: vib.NineJointModel
    modes: vib.Modes
    frequencies_hz: np.ndarray
    consistent_hz: np.ndarray  # the configured (condensed) mass
    classified: list
    rigid_body_modes: int
    variants: list[dict]
    best: dict  # the variant of the smallest rms error over modes 7-21 (first of equals)
    used: dict  # the variant that the thesis's procedure takes
    consistent_high_rms_percent: float
    lumped_high_rms_percent: float
    high_rms_by_joints: Mapping[str, float]
    rows: list[dict]  # Table 5-3 records


def variant_errors(frequencies_hz: np.ndarray, thesis_hz: np.ndarray) -> dict:
    """The rms and largest logarithmic errors (per cent) over modes 7-21 and 22-27."""
    low_count = LOW_MODES_END - TABLE_5_3_MODES.start
    errors = np.log(frequencies_hz[6:27] / thesis_hz)
    return {
        "rms_low_percent": 100 * float(np.sqrt(np.mean(errors[:low_count] ** 2))),
        "max_low_percent": 100 * float(np.max(np.abs(errors[:low_count]))),
        "rms_high_percent": 100 * float(np.sqrt(np.mean(errors[low_count:] ** 2))),
    }


def model_27(settings: VibrationSettings, printed: Mapping[str, str]) -> Model27:
    """Table 5-3: the thesis's procedure (its single-element members with their mass), the
    mechanically consistent model it is measured against, and the variants."""
    sections = table_sections(settings, "5_2")
    thesis_mass = settings.thesis_single_element_mass
    model = nine_joint(settings, sections, single_element_mass=thesis_mass)
    modes = vib.solve(model, "27-DOF model")
    frequencies = modes.frequencies_hz
    consistent = vib.solve(
        nine_joint(settings, sections, single_element_mass=""), "27-DOF model, configured mass"
    ).frequencies_hz
    thesis = np.array([printed_number(printed, f"t53_mode{n:02d}") for n in TABLE_5_3_MODES])
    variants = []
    for joints in ("pinned", "rigid"):
        for mass in femodal.MASS_KINDS:
            for theory in femodal.THEORIES:
                variant = nine_joint(
                    settings, sections, pinned=joints == "pinned", theory=theory, mass=mass
                )
                variant_hz = vib.solve(
                    variant, f"27-DOF variant {joints}/{mass}/{theory}"
                ).frequencies_hz
                variants.append(
                    {
                        "joints": joints,
                        "mass": mass.replace("_", " "),
                        "theory": theory.replace("_", "-"),
                        "dof": variant.dof,
                        "mode7_hz": variant_hz[6],
                        "mode8_hz": variant_hz[7],
                        "mode22_hz": variant_hz[21],
                        **variant_errors(variant_hz, thesis),
                        "used": joints == settings.model_joints
                        and mass == thesis_mass
                        and theory == settings.model_theory,
                    }
                )
    best = min(variants, key=lambda row: row["rms_low_percent"])
    same_joints = [row for row in variants if row["joints"] == settings.model_joints]

    def high_rms(rows, mass):
        return float(min(row["rms_high_percent"] for row in rows if row["mass"] == mass))

    rows = []
    for n in TABLE_5_3_MODES:
        ours = float(frequencies[n - 1])
        thesis_hz = printed_number(printed, f"t53_mode{n:02d}")
        rows.append(
            {
                "mode": n,
                "thesis_hz": thesis_hz,
                "ours_hz": ours,
                "error_percent": frequency_percent(relative(ours, thesis_hz)),
                "consistent_hz": float(consistent[n - 1]),
                "thesis_mass_shift_percent": frequency_percent(
                    relative(ours, float(consistent[n - 1]))
                ),
            }
        )
    return Model27(
        model=model,
        modes=modes,
        frequencies_hz=frequencies,
        consistent_hz=consistent,
        classified=vib.classify(model, modes, settings.structural_share),
        rigid_body_modes=vib.rigid_body_count(modes),
        variants=variants,
        best=best,
        used=next(row for row in variants if row["used"]),
        consistent_high_rms_percent=high_rms(same_joints, "consistent"),
        lumped_high_rms_percent=high_rms(same_joints, "lumped"),
        high_rms_by_joints={
            joints: high_rms([row for row in variants if row["joints"] == joints], "consistent")
            for joints in ("pinned", "rigid")
        },
        rows=rows,
    )


def refined_model(
    settings: VibrationSettings,
    divisions: int,
    translations_only: bool = True,
    label: str = "refined model",
    count: int | None = None,
    thesis: bool = True,
    mass: str | None = None,
):
    """The refined model (Table 5-4 properties, ``divisions`` elements per cross and diagonal
    member): with ``thesis``, its single-element members (the sticks) take the thesis's mass,
    as Table 5-5 needs; the subdivided members take ``mass`` (configured). Returns the model,
    its modes and their classification."""
    model = nine_joint(
        settings,
        table_sections(settings, "5_4"),
        divisions={CROSS: divisions, DIAGONAL: divisions},
        mass=mass or settings.model_mass,
        translations_only=translations_only,
        single_element_mass=settings.thesis_single_element_mass if thesis else "",
    )
    modes = vib.solve(model, label, count)
    return model, modes, vib.classify(model, modes, settings.structural_share)


def first_modes(classified, gap: float):
    """The first mode of each member harmonic cluster per group, and the structural modes."""
    firsts = {group: vib.first_modes_of(classified, group, gap) for group in MEMBER_GROUPS}
    structural = [mode for mode in classified if mode.structural]
    return firsts, structural


def clusters(firsts, classified, gap: float) -> list[dict]:
    """The first three harmonic clusters of each member group: where each starts, its
    frequency and how many modes it holds."""
    rows = []
    for group in MEMBER_GROUPS:
        for harmonic, first in enumerate(firsts[group][:CLUSTER_HARMONICS], 1):
            size = sum(
                1
                for mode in classified
                if mode.dominant_group == group
                and mode.number >= first.number
                and mode.frequency_hz <= first.frequency_hz * (1 + gap)
            )
            rows.append(
                {
                    "group": group,
                    "harmonic": harmonic,
                    "mode": first.number,
                    "frequency_hz": first.frequency_hz,
                    "size": size,
                }
            )
    return rows


@dataclass(frozen=True)
class HarmonicRule:
    """One row of Table 5-5's prediction column as the config reads it."""

    mode: int
    factor: float
    group: str
    from_27dof_mode: int  # 0: the harmonic rule
    decimal_shift: int


def harmonic_rules(settings: VibrationSettings) -> list[HarmonicRule]:
    return [
        HarmonicRule(int(n), float(factor), group, int(from_27), int(shift))
        for n, factor, group, from_27, shift in zip(
            settings.table_5_5_modes,
            settings.table_5_5_harmonic_factors,
            settings.table_5_5_harmonic_members,
            settings.table_5_5_predicted_27dof_mode,
            settings.table_5_5_predicted_decimal_shift,
            strict=True,
        )
    ]


@dataclass(frozen=True)
class Model162:
    """The refined model of Table 5-5 at the subdivision that gives the printed DOF and mode
    numbering, the stated subdivision, the stated one reduced (Guyan), the formulation search
    and the prediction column."""

    model: vib.NineJointModel
    modes: vib.Modes
    classified: list
    stated_model: vib.NineJointModel
    reduced_every: int
    reduced_model: vib.NineJointModel | None
    reduced_hz: np.ndarray | None
    diagonal_fundamental_hz: float  # Eq 5.1, Table 5-4 diagonal
    cross_fundamental_hz: float
    rules: list[HarmonicRule]
    search: Mapping[tuple[str, str], Mapping[int, float]]  # (mass, theory) -> mode -> Hz
    search_rows: list[dict]
    consistent_hz: np.ndarray
    rows: list[dict]  # Table 5-5 records, with how each row is explained
    explanations: list[dict]  # per row: the ledger entry that explains it, the spread
    predicted_off: list[int]  # modes whose printed prediction the rule does not give
    clusters: list[dict]
    stated_clusters: list[dict]
    first_structural: int | None
    stated_first_structural: int | None


def formulation_search(
    settings: VibrationSettings, sections, divisions: int, rules: list[HarmonicRule]
) -> dict[tuple[str, str], dict[int, float]]:
    """Which formulation of the subdivided members (mass matrix, beam theory; the sticks keep
    the thesis's mass) could give Table 5-5? Each variant's frequency of every listed mode."""
    thesis_mass = settings.thesis_single_element_mass
    search = {}
    for mass_kind in femodal.MASS_KINDS:
        for theory in femodal.THEORIES:
            variant = nine_joint(
                settings,
                sections,
                divisions={CROSS: divisions, DIAGONAL: divisions},
                theory=theory,
                mass=mass_kind,
                single_element_mass=thesis_mass,
            )
            variant_hz = vib.solve(
                variant, f"{variant.dof}-DOF variant {mass_kind}/{theory}"
            ).frequencies_hz
            search[(mass_kind, theory)] = {
                rule.mode: float(variant_hz[rule.mode - 1])
                if rule.mode <= len(variant_hz)
                else float("nan")
                for rule in rules
            }
    return search


def table_5_5_rows(
    rules: list[HarmonicRule],
    classified,
    frequencies: np.ndarray,
    consistent: np.ndarray,
    search: Mapping[tuple[str, str], Mapping[int, float]],
    fundamentals_hz: Mapping[str, float],
    model27_hz: np.ndarray,
    printed: Mapping[str, str],
) -> tuple[list[dict], list[dict], list[int]]:
    """Table 5-5's rows: our mode, what it is, the searched range, the prediction column by the
    rule and as the thesis filled it; per row the ledger entry that explains it; the modes
    whose printed prediction the rule does not give."""
    omega_d, omega_c = fundamentals_hz[DIAGONAL], fundamentals_hz[CROSS]
    rows, explanations, predicted_off = [], [], []
    for rule in rules:
        n = rule.mode
        base = omega_d if rule.group == DIAGONAL else omega_c
        predicted = vib.harmonic_rule_hz(base, rule.factor)
        # A refined model with fewer DOF than the printed mode number has no such mode.
        mode = classified[n - 1] if n <= len(classified) else None
        ours = float(frequencies[n - 1]) if mode is not None else float("nan")
        fea_key, predicted_key = f"t55_fea_mode{n:02d}", f"t55_predicted_mode{n:02d}"
        if fea_key not in printed or predicted_key not in printed:
            raise ValueError(
                f"vibration.table_5_5_modes_1 lists mode {n}, which Table 5-5 (the published "
                "values) does not"
            )
        fea_ok = rounds_to_printed(ours, printed[fea_key])
        predicted_ok = rounds_to_printed(predicted, printed[predicted_key])
        if not predicted_ok:
            predicted_off.append(n)
        # The printed column as the thesis filled it: a 27-DOF mode where it printed one, the
        # rule with its decimal point shifted where it slipped (config, ledger vibration-predicted).
        if rule.from_27dof_mode:
            as_printed = float(model27_hz[rule.from_27dof_mode - 1])
        else:
            as_printed = predicted * 10.0**rule.decimal_shift
        as_printed_ok = rounds_to_printed(as_printed, printed[predicted_key])
        spread = [found[n] for found in search.values() if math.isfinite(found[n])]
        thesis_hz = printed_number(printed, fea_key)
        within = bool(spread) and min(spread) <= thesis_hz <= max(spread)
        if mode is None:
            kind, why = "none (too few DOF)", "vibration-162-dof"
        elif mode.structural:
            kind, why = "structure", "vibration-structural-modes" if fea_ok or within else ""
        else:
            kind, why = mode.dominant_group, "vibration-member-modes" if fea_ok or within else ""
        rows.append(
            {
                "mode": n,
                "ours_is": kind,
                "thesis_hz": thesis_hz,
                "ours_hz": ours,
                "error_percent": frequency_percent(relative(ours, thesis_hz)),
                "consistent_hz": float(consistent[n - 1]) if n <= len(consistent) else float("nan"),
                "search_low_hz": min(spread) if spread else float("nan"),
                "search_high_hz": max(spread) if spread else float("nan"),
                "rule": f"{rule.factor:g} x omega_{'d' if rule.group == DIAGONAL else 'c'}",
                "thesis_predicted_hz": printed_number(printed, predicted_key),
                "rule_hz": predicted,
                "as_printed_hz": as_printed,
            }
        )
        explanations.append(
            {
                "mode": n,
                "explained_by": why,
                "spread": spread,
                "predicted_explained": not predicted_ok and as_printed_ok,
                "as_printed_ok": as_printed_ok,
            }
        )
    return rows, explanations, predicted_off


def model_162(
    settings: VibrationSettings, printed: Mapping[str, str], model27_hz: np.ndarray
) -> Model162:
    """Table 5-5 with everything the ledger says of it."""
    sections = table_sections(settings, "5_4")
    gap = settings.harmonic_gap
    thesis_mass = settings.thesis_single_element_mass
    divisions = int(settings.refined_divisions)
    model, modes, classified = refined_model(
        settings, divisions, label=f"{divisions}-element refined model"
    )
    stated = int(settings.stated_divisions)
    stated_model, _stated_modes, stated_classified = refined_model(
        settings, stated, label=f"{stated}-element refined model", count=settings.solved_modes
    )
    frequencies = modes.frequencies_hz
    # The stated elements reduced to the refined model's master nodes (Guyan): the same DOF?
    reduced_every = stated // divisions if stated % divisions == 0 else 0
    reduced_model = (
        nine_joint(
            settings,
            sections,
            divisions={CROSS: stated, DIAGONAL: stated},
            single_element_mass=thesis_mass,
            master_every=reduced_every,
        )
        if reduced_every > 1
        else None
    )
    reduced_hz = (
        vib.solve(reduced_model, "reduced stated model").frequencies_hz if reduced_model else None
    )
    lengths = thesis_lengths(settings)
    omega_d = beam_fundamental_hz(sections[DIAGONAL], lengths[DIAGONAL])
    omega_c = beam_fundamental_hz(sections[CROSS], lengths[CROSS])
    rules = harmonic_rules(settings)
    search = formulation_search(settings, sections, divisions, rules)
    consistent = refined_model(
        settings, divisions, label="refined model, configured mass", thesis=False
    )[1].frequencies_hz
    search_rows = [
        {"members_mass": mass_kind.replace("_", " "), "theory": theory.replace("_", "-")}
        | {
            f"mode{n}_percent": 100 * relative(f, printed_number(printed, f"t55_fea_mode{n:02d}"))
            for n, f in found.items()
        }
        for (mass_kind, theory), found in search.items()
    ]
    rows, explanations, predicted_off = table_5_5_rows(
        rules,
        classified,
        frequencies,
        consistent,
        search,
        {DIAGONAL: omega_d, CROSS: omega_c},
        model27_hz,
        printed,
    )
    firsts, structural = first_modes(classified, gap)
    stated_firsts, stated_structural = first_modes(stated_classified, gap)
    return Model162(
        model=model,
        modes=modes,
        classified=classified,
        stated_model=stated_model,
        reduced_every=reduced_every,
        reduced_model=reduced_model,
        reduced_hz=reduced_hz,
        diagonal_fundamental_hz=omega_d,
        cross_fundamental_hz=omega_c,
        rules=rules,
        search=search,
        search_rows=search_rows,
        consistent_hz=consistent,
        rows=rows,
        explanations=explanations,
        predicted_off=predicted_off,
        clusters=clusters(firsts, classified, gap),
        stated_clusters=clusters(stated_firsts, stated_classified, gap),
        first_structural=structural[0].number if structural else None,
        stated_first_structural=stated_structural[0].number if stated_structural else None,
    )


@dataclass(frozen=True)
class RockingInertia:
    """The thesis's single-element mass against the condensed consistent one: the rocking of a
    hinged stick element (Table 5-2 properties), and of a bare Euler-Bernoulli element."""

    element_length_m: float
    element_mass_kg: float
    stick: Mapping[str, tuple[float, float]]  # mass kind -> (translation, rocking) inertias
    bare: Mapping[str, tuple[float, float]]
    excess_percent: float  # the thesis's rocking inertia over the configured one (stick)
    bare_excess_percent: float  # the same of the bare element against the consistent mass


def rocking_inertia(settings: VibrationSettings) -> RockingInertia:
    stick = table_sections(settings, "5_2")[STICK]
    length = settings.thesis_half_stick_length_m  # one element per stick half, joint to joint
    thesis_mass, model_mass = settings.thesis_single_element_mass, settings.model_mass
    inertias = {
        kind: femodal.hinged_member_inertias(stick, length, settings.model_theory, kind)
        for kind in (thesis_mass, model_mass)
    }
    bare_section = replace(stick, rotary_inertia_kg_m=0.0)
    bare = {
        kind: femodal.hinged_member_inertias(bare_section, length, "euler_bernoulli", kind)
        for kind in (thesis_mass, "consistent")
    }
    return RockingInertia(
        element_length_m=length,
        element_mass_kg=stick.mass_per_length_kg_per_m * length,
        stick=inertias,
        bare=bare,
        excess_percent=100 * relative(inertias[thesis_mass][1], inertias[model_mass][1]),
        bare_excess_percent=100 * relative(bare[thesis_mass][1], bare["consistent"][1]),
    )


def convergence_row(settings: VibrationSettings, divisions: int, translations_only: bool) -> dict:
    """Member harmonics and the first structural modes at one subdivision."""
    model, _modes, classified = refined_model(
        settings,
        divisions,
        translations_only,
        f"convergence model ({divisions} elements per member)",
        settings.solved_modes,
        thesis=False,
    )
    firsts, structural = first_modes(classified, settings.harmonic_gap)
    row = {
        "divisions": divisions,
        "dof_per_node": "3 (Guyan)" if translations_only else "6",
        "dof": model.dof,
    }
    for group, short in ((DIAGONAL, "diagonal"), (CROSS, "cross")):
        for harmonic in (1, 2, 3):
            found = firsts[group]
            row[f"{short}_{harmonic}_hz"] = (
                found[harmonic - 1].frequency_hz if len(found) >= harmonic else np.nan
            )
    for j in range(3):
        row[f"structural_{j + 1}_hz"] = (
            structural[j].frequency_hz if len(structural) > j else np.nan
        )
    row["first_structural_mode"] = structural[0].number if structural else np.nan
    return row


def convergence_tasks(settings: VibrationSettings) -> list[tuple[str, Callable[[], dict]]]:
    """The convergence models as (label, task): independent, so that a caller may solve them
    side by side. A mass without rotary inertia (lumped, rotations deleted) has only the
    condensed (3 DOF/node) model."""
    both = (True,) if settings.model_mass in femodal.ROTATIONLESS_MASS_KINDS else (True, False)
    return [
        (
            f"convergence model, {divisions} elements, {'3' if only else '6'} DOF/node",
            partial(convergence_row, settings, int(divisions), only),
        )
        for divisions in settings.convergence_divisions
        for only in both
    ]
