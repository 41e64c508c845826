"""Readings of the thesis's numbers that the exact loads miss (seed 000 App. C): the searches
over other formulations of its finite-element run, of its hand arithmetic and of its Table C-11
superposition. Each search scores every reading against the printed digits; one that gives every
entry would replace the exact values. Pure functions, no file I/O.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp

from lss import femodal, loads_symbolic
from lss import loads as loads_lib
from pipeline.scoring import printed_decimal, rounds_to_printed

# the frame theories of the rigid-jointed reading, as the readings' names spell them
FRAME_THEORIES = ("euler_bernoulli", "timoshenko")
# a nodal load of the single-axis thrust below this (N) is an exact zero of the model
ZERO_LOAD_N = 1e-12


def _printed_nodal(printed: Mapping[str, str], table: str) -> np.ndarray:
    """The nodal loads of Table ``table`` (C5 or C9) as printed, 9 x 3 (N)."""
    return np.array(
        [
            [float(printed[f"{table}_n{i + 1}_F{axis}"]) for axis in loads_lib.AXES]
            for i in range(loads_lib.N_NODES)
        ]
    )


def _misses(forces: np.ndarray, printed: Mapping[str, str], prefix: str) -> list[str]:
    """The ids ``<prefix><member>`` whose printed digits ``forces`` (21 members) miss."""
    return [
        f"{prefix}{j + 1}"
        for j in range(loads_lib.N_MEMBERS)
        if not rounds_to_printed(forces[j], printed[f"{prefix}{j + 1}"])
    ]


@dataclass(frozen=True)
class FeReadings:
    """The formulations of the thesis's FE run tried against its Table C-6 FE column and
    Table C-10: each reading's member forces (point 6, point 3; N) and the entries it misses."""

    forces: dict[str, tuple[np.ndarray, np.ndarray]]
    misses: dict[str, list[str]]
    best: str
    reproduces_all: bool
    states: int  # thrust-direction states searched by the entry-by-entry reading
    frame_names: dict[str, str]  # frame theory -> its reading's name


def direction_states(
    model: loads_lib.NineMassModel,
    thrust_n: float,
    point3_signs: Sequence[int],
    spin_rate_rad_s: float,
    restraints: Mapping[int, tuple[int, ...]],
    printed: Mapping[str, str],
) -> tuple[int, np.ndarray]:
    """The direction of each T_x nodal load at point 3 chosen entry by entry (the FE supports
    take up any imbalance): member forces are linear in the nodal loads, so the 2^n states are
    one matrix product over the n applied entries that T_x loads. Returns the number of states
    and the member forces (point 3) of the state that misses the fewest Table C-10 entries."""
    yz = loads_lib.thrust_array(
        loads_lib.combination({3: (0, point3_signs[1], point3_signs[2])}, thrust_n)
    )
    x_only = loads_lib.thrust_array(loads_lib.combination({3: (1, 0, 0)}, thrust_n))
    loads_yz = loads_lib.external_loads(model, yz, spin_rate_rad_s)
    loads_x = loads_lib.external_loads(model, x_only, 0.0)
    x_entries = [
        (i, k)
        for i in range(loads_lib.N_NODES)
        for k in range(3)
        if abs(loads_x[i, k]) > ZERO_LOAD_N and k not in restraints.get(i + 1, ())
    ]
    entry_forces = []
    for i, k in x_entries:
        single = np.zeros((loads_lib.N_NODES, 3))
        single[i, k] = loads_x[i, k]
        entry_forces.append(loads_lib.stiffness_member_forces(model, single, restraints)[0])
    entry_forces = np.array(entry_forces)
    base = loads_lib.stiffness_member_forces(model, loads_yz, restraints)[0]
    states = np.array(list(itertools.product((-1.0, 1.0), repeat=len(x_entries))))
    state_forces = base + states @ entry_forces
    c10_printed = [printed[f"C10_P{j + 1}"] for j in range(loads_lib.N_MEMBERS)]
    # count with |force - printed| < half a unit of the last printed digit (vectorised; it
    # differs from rounds_to_printed only at exact ties, and the chosen state is re-scored)
    c10_value = np.array([float(p) for p in c10_printed])
    c10_half = np.array([0.5 * 10.0 ** printed_decimal(p).as_tuple().exponent for p in c10_printed])
    state_misses = np.sum(np.abs(state_forces - c10_value) >= c10_half, axis=1)
    return len(states), state_forces[int(np.argmin(state_misses))]


def fe_readings(
    model: loads_lib.NineMassModel,
    *,
    thrust_n: float,
    point3_signs: Sequence[int],
    spin_rate_rad_s: float,
    restraints: Mapping[int, tuple[int, ...]],
    loads6: np.ndarray,
    loads3: np.ndarray,
    truss6: np.ndarray,
    truss3: np.ndarray,
    frame_sections: Mapping[str, Mapping[str, float]],
    printed: Mapping[str, str],
) -> FeReadings:
    """Does another model of the FE run reproduce the FE listing where the truss solve misses
    it: the nodal loads as printed (Tables C-5, C-9), rigidly jointed beams with the thesis's
    Table 5-2 sections, or the direction of each T_x nodal load at point 3 chosen entry by
    entry? ``truss6``/``truss3`` are the stiffness-method truss solves of the exact loads."""
    sections = {
        kind: femodal.Section.from_material(
            section["youngs_modulus_pa"],
            section["density_kg_per_m3"],
            section["poissons_ratio_1"],
            section["area_m2"],
            section["inertia_m4"],
            section["shear_area_ratio_1"],
        )
        for kind, section in frame_sections.items()
    }
    forces = {
        "pin-jointed truss, exact nodal loads": (truss6, truss3),
        "pin-jointed truss, nodal loads as printed (Tables C-5, C-9)": (
            loads_lib.stiffness_member_forces(model, _printed_nodal(printed, "C5"), restraints)[0],
            loads_lib.stiffness_member_forces(model, _printed_nodal(printed, "C9"), restraints)[0],
        ),
    }
    frame_names = {}
    for theory in FRAME_THEORIES:
        name = f"rigid-jointed frame, Table 5-2 sections, {theory.replace('_', '-')}"
        frame_names[theory] = name
        forces[name] = (
            loads_lib.frame_member_forces(model, loads6, restraints, sections, theory),
            loads_lib.frame_member_forces(model, loads3, restraints, sections, theory),
        )
    count, best_state = direction_states(
        model, thrust_n, point3_signs, spin_rate_rad_s, restraints, printed
    )
    forces[f"T_x direction entry by entry at point 3 (best of {count} states)"] = (
        truss6,
        best_state,
    )
    misses = {
        name: _misses(point6, printed, "C6_fe_P") + _misses(point3, printed, "C10_P")
        for name, (point6, point3) in forces.items()
    }
    best = min(misses, key=lambda name: len(misses[name]))
    return FeReadings(forces, misses, best, not misses[best], count, frame_names)


@dataclass(frozen=True)
class HandReadings:
    """The habits of hand arithmetic tried against Tables C-5, C-6 (conventional) and C-9:
    each reading's value of every entry, and the entries it misses."""

    values: dict[str, dict[str, float]]
    misses: dict[str, list[str]]
    best: str
    reproduces_all: bool
    entries: int


def hand_forms(
    case6: loads_symbolic.SymbolicCase, case3: loads_symbolic.SymbolicCase
) -> list[tuple[str, dict[str, sp.Expr]]]:
    """(published id, exact linear form) of every entry of Tables C-5, C-6 (conventional) and
    C-9."""
    forms = [
        (f"C5_n{i + 1}_F{axis}", loads_symbolic.coefficients(case6.loads[i, k]))
        for i in range(loads_lib.N_NODES)
        for k, axis in enumerate(loads_lib.AXES)
    ]
    forms += [
        (f"C6_conv_P{j + 1}", loads_symbolic.coefficients(case6.forces[j]))
        for j in range(loads_lib.N_MEMBERS)
    ]
    forms += [
        (f"C9_n{i + 1}_F{axis}", loads_symbolic.coefficients(case3.loads[i, k]))
        for i in range(loads_lib.N_NODES)
        for k, axis in enumerate(loads_lib.AXES)
    ]
    return forms


def hand_readings(
    readings: Sequence[loads_symbolic.HandReading],
    forms: Sequence[tuple[str, dict[str, sp.Expr]]],
    thrust_n: float,
    spin_load_n: float,
    printed: Mapping[str, str],
) -> HandReadings:
    """Does some habit of the hand computation (terms rounded or cut, a short sqrt(3))
    reproduce the entries that the exact loads miss?"""
    thrusts = (thrust_n, thrust_n, thrust_n)
    values = {
        reading.name: {
            rid: loads_symbolic.evaluate_reading(form, thrusts, reading, spin_load_n)
            for rid, form in forms
        }
        for reading in readings
    }
    misses = {
        name: [rid for rid, value in entries.items() if not rounds_to_printed(value, printed[rid])]
        for name, entries in values.items()
    }
    best = min(readings, key=lambda reading: len(misses[reading.name])).name
    return HandReadings(values, misses, best, not misses[best], len(forms))


@dataclass(frozen=True)
class SuperpositionReadings:
    """The readings of the Table C-11 superposition: each reading's value of every row, the
    rows it reproduces, and the best."""

    values: dict[str, dict[str, float]]
    matched: dict[str, list[str]]
    best: str
    reproduces_all: bool
    rows: int


def superposition_readings(
    influence: np.ndarray,
    cases: Sequence[Mapping],
    readings: Sequence[Mapping],
    printed: Mapping[str, str],
) -> SuperpositionReadings:
    """Single-thruster loads rounded or cut before the sum, the sum cut, or the thrust taken as
    exactly 1 lbf: does one reading give every row of Table C-11?"""
    rows = {f"C11_{case['row']}": case for case in cases}
    values = {}
    for reading in readings:
        entries = {}
        for rid, case in rows.items():
            combination = loads_lib.combination(
                {3: case["point3_signs"], 6: case["point6_signs"]}, float(reading["thrust_n"])
            )
            value = loads_lib.superposed_member_force(
                influence,
                int(case["member"]),
                combination,
                reading["part_rule"],
                int(reading["part_digits"]),
            )
            if reading["total_rule"] == "truncate":
                exponent = printed_decimal(printed[rid]).as_tuple().exponent
                value = loads_lib.round_value(value, "truncate", -exponent)
            entries[rid] = value
        values[reading["name"]] = entries
    matched = {
        name: [rid for rid, value in entries.items() if rounds_to_printed(value, printed[rid])]
        for name, entries in values.items()
    }
    best = max(matched, key=lambda name: len(matched[name]))
    return SuperpositionReadings(values, matched, best, len(matched[best]) == len(rows), len(rows))
