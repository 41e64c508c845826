"""Stage `loads`: thruster loads on the nine-mass model (seed 000 Sec. 4.3, App. C), as pure
functions from the config block, the upstream stick and spin rate and the source's printed
values to a :class:`LoadsResults`.

The model's tables (geometry, the exact symbolic derivation, the numeric tables), the
enumeration of every thruster combination and the design loads are here; the searches over
other readings of the thesis's numbers are :mod:`studies.loads_readings`; which rows the
ledger explains, and the facts the ledger's words are filled from, :mod:`studies.loads_findings`.
No file I/O, no LaTeX, no plotting.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from lss import loads as loads_lib
from lss import loads_symbolic
from pipeline.io import snap_round_off
from studies import loads_findings, loads_interface, loads_readings


@dataclass(frozen=True)
class LoadsInputs:
    """The stage's inputs: the config block's values, the upstream interfaces' and the source's
    printed values (``printed``: published id -> the value as printed)."""

    thrust_n: float
    half_stick_length_m: float
    circumradius_m: float
    table_spin_rate_rad_s: float
    spin_rate_rad_s: float  # the selected spin rate (results/spin/selection.json)
    spin_rate_rev_per_hr: float
    stick_mass_kg: float  # m_s (results/sizing/stick_design.json)
    sizing_radius_m: float
    sizing_stick_length_m: float
    geometry_rel_tolerance: float  # the block's geometry against the sizing stick
    point6_signs: tuple[int, int, int]
    point3_signs: tuple[int, int, int]
    point3_nodal_signs: tuple[int, int, int]
    restraints: dict[int, tuple[int, ...]]
    thesis_search_nodes: tuple[int, ...]
    max_simultaneous_thrusters: int
    c11_cases: tuple[dict, ...]
    c11_readings: tuple[dict, ...]
    hand_readings: tuple[loads_symbolic.HandReading, ...]
    frame_sections: dict[str, dict[str, float]]
    design_convention: str
    thesis_factor: float
    exact_factor: float
    slip_last_digit_units: float
    fe_listing_gap_n: float
    coefficient_denominator_max: int
    printed: dict[str, str]
    printed_forms: dict[str, str]  # published id -> its quantity's "(printed ...)" text
    c11_printed: tuple[dict, ...]  # Table C-11's rows as printed (resources/loads)


def _printed_form(quantity: str) -> str:
    """The "(printed ...)" part of a published row's quantity, or "" when it has none."""
    return quantity.split("(printed ", 1)[1][:-1] if "(printed " in quantity else ""


def geometry_error(inputs: LoadsInputs) -> str:
    """Why the block's geometry and the sizing stick describe two sticks, or "" if they agree:
    the stick mass comes from sizing, the geometry from this block, and the member loads would
    silently mix two designs."""
    radius, half = inputs.circumradius_m, inputs.half_stick_length_m
    tolerance = inputs.geometry_rel_tolerance
    if math.isclose(inputs.sizing_radius_m, radius, rel_tol=tolerance) and math.isclose(
        inputs.sizing_stick_length_m, 2 * half, rel_tol=tolerance
    ):
        return ""
    return (
        f"loads geometry (circumradius_m = {radius}, 2 x half_stick_length_m = {2 * half}) "
        f"disagrees with the sizing stick (radius_m = {inputs.sizing_radius_m}, stick_length_m "
        f"= {inputs.sizing_stick_length_m}) beyond geometry_rel_tolerance_1 = {tolerance}; "
        "change both config blocks together"
    )


def build_inputs(
    cfg: Mapping,
    stick: Mapping,
    spin: Mapping,
    published_rows: Sequence[Mapping],
    c11_printed_rows: Sequence[Mapping],
) -> LoadsInputs:
    """The inputs from config block ``loads``, ``stick_design.json``, ``selection.json``, the
    stage's published rows and Table C-11 as printed; a geometry that disagrees with the
    sizing stick is a ValueError."""
    inputs = LoadsInputs(
        thrust_n=float(cfg["thrust_n"]),
        half_stick_length_m=float(cfg["half_stick_length_m"]),
        circumradius_m=float(cfg["circumradius_m"]),
        table_spin_rate_rad_s=float(cfg["table_spin_rate_rad_s"]),
        spin_rate_rad_s=float(spin["spin_rate_rad_s"]),
        spin_rate_rev_per_hr=float(spin["spin_rate_rev_per_hr"]),
        stick_mass_kg=float(stick["stick_mass_kg"]),
        sizing_radius_m=stick["radius_m"],
        sizing_stick_length_m=stick["stick_length_m"],
        geometry_rel_tolerance=float(cfg["geometry_rel_tolerance_1"]),
        point6_signs=tuple(cfg["point6_thrust_signs"]),
        point3_signs=tuple(cfg["point3_thrust_signs"]),
        point3_nodal_signs=tuple(cfg["point3_nodal_table_signs"]),
        restraints={int(r["node"]): tuple(r["axes"]) for r in cfg["fe_restraints"]},
        thesis_search_nodes=tuple(int(n) for n in cfg["thesis_search_nodes"]),
        max_simultaneous_thrusters=int(cfg["max_simultaneous_thrusters"]),
        c11_cases=tuple(dict(case) for case in cfg["table_c11_cases"]),
        c11_readings=tuple(dict(reading) for reading in cfg["c11_readings"]),
        hand_readings=tuple(
            loads_symbolic.HandReading(r["name"], r["term_rule"], int(r["digits"]), r["sqrt3"])
            for r in cfg["hand_readings"]
        ),
        frame_sections={kind: dict(sec) for kind, sec in cfg["fe_frame_sections"].items()},
        design_convention=cfg["design_convention"],
        thesis_factor=float(cfg["thesis_factor"]),
        exact_factor=float(cfg["exact_factor"]),
        slip_last_digit_units=float(cfg["slip_last_digit_units_1"]),
        fe_listing_gap_n=float(cfg["fe_listing_gap_n"]),
        coefficient_denominator_max=int(cfg["coefficient_misprint_denominator_max"]),
        printed={str(row["id"]): str(row["published"]) for row in published_rows},
        printed_forms={
            str(row["id"]): _printed_form(str(row["quantity"])) for row in published_rows
        },
        c11_printed=tuple(dict(row) for row in c11_printed_rows),
    )
    problem = geometry_error(inputs)
    if problem:
        raise ValueError(problem)
    return inputs


def clean(values) -> np.ndarray:
    """Exact zeros of the model come out as round-off of either sign (of the size of the
    largest value): they are 0."""
    values = np.asarray(values, dtype=float)
    return snap_round_off(values, np.max(np.abs(values)))


def first_lowest(values) -> int:
    """Index of the first of the lowest ``values``: symmetric members and nodes tie to
    round-off, and the first of them is taken, not the one round-off favours on this machine."""
    values = np.asarray(values, dtype=float)
    ties = snap_round_off(values - values.min(), np.max(np.abs(values))) == 0.0
    return int(np.flatnonzero(ties)[0])


def members_of(kind: str) -> list[int]:
    """The 0-based indices of the members of type ``kind``."""
    return [j for j, member_kind in enumerate(loads_lib.member_types()) if member_kind == kind]


@dataclass(frozen=True)
class ThrusterEnumeration:
    """The exact worst compression of each member over the thruster combinations (N): within
    the thesis's search (points 3 and 6), at any one hinge point, at all nine (at most
    ``max_firing`` firing, at the table spin rate and with the selected spin's preload), and
    the envelope against the number firing (21 members x k)."""

    influence: np.ndarray
    search_space: list[loads_lib.WorstCase]
    single_node: list[list[loads_lib.WorstCase]]
    all_nodes: list[loads_lib.WorstCase]
    all_nodes_spin: list[loads_lib.WorstCase]
    envelope: np.ndarray


def enumerate_thrusters(
    model: loads_lib.NineMassModel,
    thrust_n: float,
    search_nodes: Sequence[int],
    max_firing: int,
    preload_table: np.ndarray,
    preload_spin: np.ndarray,
) -> ThrusterEnumeration:
    """Every combination of thrusters (off, +T, -T) in closed form over the influence matrix."""
    influence = loads_lib.influence_matrix(model)
    every = loads_lib.all_thrusters()
    worst = loads_lib.worst_compression
    return ThrusterEnumeration(
        influence=influence,
        search_space=worst(
            influence, thrust_n, loads_lib.all_thrusters(search_nodes), preload_table
        ),
        single_node=[
            worst(influence, thrust_n, loads_lib.all_thrusters([node]), preload_table)
            for node in range(1, loads_lib.N_NODES + 1)
        ],
        all_nodes=worst(influence, thrust_n, every, preload_table, max_firing=max_firing),
        all_nodes_spin=worst(influence, thrust_n, every, preload_spin, max_firing=max_firing),
        envelope=loads_lib.envelope_by_count(influence, thrust_n, every, preload_table),
    )


@dataclass(frozen=True)
class GoverningCase:
    """The governing combination of a member type: the member, its force and every member's
    force under it (N, at the table spin rate), and the thrust at each node (9 x 3, N)."""

    kind: str
    member: int
    firing: int
    thrust: np.ndarray
    forces: np.ndarray


@dataclass(frozen=True)
class LoadsResults:
    """What the stage computed: the scored rows and ledger entries, the tables as columns or
    records, the figures' data, the design loads and ``facts`` for the ledger's words."""

    inputs: LoadsInputs
    positions: np.ndarray
    rank: int
    statically_determinate: bool
    geometry_matches_sizing: bool
    preload_spin: np.ndarray
    nodes: dict[str, object]
    members: dict[str, object]
    nodal_loads: list[dict]
    influence: np.ndarray
    worst_cases: list[dict]
    envelope: dict[str, object]
    worst_by_type: list[dict]
    by_type: dict[str, dict]
    governing: list[GoverningCase]
    thesis_worst_n: dict[str, float]
    design: dict
    fe_gap_n: float
    force_scale_n: float
    misprinted_members: list[int]  # members with a misprinted Table C-4 coefficient
    scored: list[loads_findings.ScoredRow]
    recorded_ledger: list[str]
    counts: dict[str, int]
    frame_p16_n: float  # P16 of the Euler-Bernoulli frame reading (point 6)
    facts: dict = field(default_factory=dict)


def governing_cases(
    model: loads_lib.NineMassModel,
    enumeration: ThrusterEnumeration,
    by_type: Mapping[str, Mapping],
    thrust_n: float,
    spin_rate_rad_s: float,
) -> list[GoverningCase]:
    """The combination that governs each member type, solved for every member's force."""
    cases = []
    for kind in loads_lib.MEMBER_TYPES:
        j = by_type[kind]["governing"] - 1
        case = enumeration.all_nodes[j]
        thrust = np.zeros((loads_lib.N_NODES, 3))
        for (node, axis), sign in zip(case.thrusters, case.signs, strict=True):
            thrust[node - 1, axis] += sign * thrust_n
        forces = loads_lib.member_forces(
            model, loads_lib.external_loads(model, thrust, spin_rate_rad_s)
        )
        cases.append(GoverningCase(kind, j + 1, int(np.count_nonzero(case.signs)), thrust, forces))
    return cases


@dataclass(frozen=True)
class NumericTables:
    """The exact symbolic derivation (Tables C-2, C-4, C-8) and the numeric tables at
    T = thrust_n, Omega = the table spin rate (C-5, C-6, C-9, C-10): nodal loads (9 x 3, N)
    and member forces (21, N) by the equilibrium solve and the stiffness method, with the gaps
    between the two solves and the sizes those gaps are round-off of."""

    case6: loads_symbolic.SymbolicCase
    case3: loads_symbolic.SymbolicCase
    loads6: np.ndarray
    loads3: np.ndarray
    loads3_nodal: np.ndarray
    forces6: np.ndarray
    forces3: np.ndarray
    forces3_nodal: np.ndarray
    fe6: np.ndarray
    fe3: np.ndarray
    fe_gap: float
    force_scale: float
    reaction_gap: float
    load_scale: float


def solve_tables(model: loads_lib.NineMassModel, inputs: LoadsInputs) -> NumericTables:
    """Appendix C's tables for thrusters at point 6 and point 3 (both readings of the point-3
    directions)."""
    thrust, omega, restraints = inputs.thrust_n, inputs.table_spin_rate_rad_s, inputs.restraints
    ratio = loads_symbolic.exact_ratio(inputs.circumradius_m, inputs.half_stick_length_m)

    def applied(node, signs):
        thrusters = loads_lib.thrust_array(loads_lib.combination({node: signs}, thrust))
        return loads_lib.external_loads(model, thrusters, omega)

    loads6, loads3 = applied(6, inputs.point6_signs), applied(3, inputs.point3_signs)
    loads3_nodal = applied(3, inputs.point3_nodal_signs)
    forces6 = loads_lib.member_forces(model, loads6)
    fe6, reactions6 = loads_lib.stiffness_member_forces(model, loads6, restraints)
    forces3 = loads_lib.member_forces(model, loads3)
    fe3, reactions3 = loads_lib.stiffness_member_forces(model, loads3, restraints)
    fixed = [(n - 1, a) for n, axes in restraints.items() for a in axes]
    return NumericTables(
        case6=loads_symbolic.derive(ratio, 6, inputs.point6_signs),
        case3=loads_symbolic.derive(ratio, 3, inputs.point3_nodal_signs),
        loads6=loads6,
        loads3=loads3,
        loads3_nodal=loads3_nodal,
        forces6=forces6,
        forces3=forces3,
        forces3_nodal=loads_lib.member_forces(model, loads3_nodal),
        fe6=fe6,
        fe3=fe3,
        fe_gap=float(max(np.max(np.abs(fe6 - forces6)), np.max(np.abs(fe3 - forces3)))),
        force_scale=float(max(np.max(np.abs(forces6)), np.max(np.abs(forces3)))),
        reaction_gap=float(
            max(
                max(abs(reactions6[i, a] - loads6[i, a]) for i, a in fixed),
                max(abs(reactions3[i, a] - loads3[i, a]) for i, a in fixed),
            )
        ),
        load_scale=float(max(np.max(np.abs(loads6)), np.max(np.abs(loads3)))),
    )


def table_c11(
    model: loads_lib.NineMassModel,
    inputs: LoadsInputs,
    superposition: loads_readings.SuperpositionReadings,
) -> tuple[dict, dict[str, float]]:
    """Table C-11's rows as this stage reads its combinations ({row: {member, force}}, N), by
    the superposition reading that gives every row if one does, and the thesis's worst
    compression of each member type (Sec. 4.3.2)."""
    c11 = {}
    for case in inputs.c11_cases:
        combination = loads_lib.combination(
            {3: case["point3_signs"], 6: case["point6_signs"]}, inputs.thrust_n
        )
        forces = loads_lib.thruster_member_forces(model, combination, inputs.table_spin_rate_rad_s)
        c11[case["row"]] = {
            "member": int(case["member"]),
            "force": float(forces[case["member"] - 1]),
        }
    if superposition.reproduces_all:
        for row, value in c11.items():
            value["force"] = superposition.values[superposition.best][f"C11_{row}"]
    thesis_worst = {}
    for kind, row in loads_interface.THESIS_CASE_ROWS.items():
        if row not in c11:
            raise KeyError(f"table_c11_cases has no row {row!r}, needed for the {kind} design load")
        thesis_worst[kind] = c11[row]["force"]
    return c11, thesis_worst


def worst_case_rows(enumeration: ThrusterEnumeration) -> list[dict]:
    """Each member's worst compression (N) within the thesis's search, at the one hinge point
    that loads it most, and at all nine points."""
    kinds = loads_lib.member_types()
    rows = []
    for j in range(loads_lib.N_MEMBERS):
        best_node = 1 + first_lowest([cases[j].force_n for cases in enumeration.single_node])
        rows.append(
            {
                "member": j + 1,
                "type": kinds[j],
                "search_space_n": enumeration.search_space[j].force_n,
                "one_node_n": enumeration.single_node[best_node - 1][j].force_n,
                "one_node_at": best_node,
                "all_n": enumeration.all_nodes[j].force_n,
                "all_firing": int(np.count_nonzero(enumeration.all_nodes[j].signs)),
                "all_with_spin_n": enumeration.all_nodes_spin[j].force_n,
            }
        )
    return rows


def worst_by_member_type(
    enumeration: ThrusterEnumeration,
    worst_cases: Sequence[Mapping],
    thesis_worst: Mapping[str, float],
    envelope: Mapping[str, np.ndarray],
    factor: float,
) -> tuple[dict[str, dict], list[dict]]:
    """Per member type: the thesis's worst case against the exact ones (N), the governing
    member, the factor Table C-11 would need and the number of simultaneous thrusters that
    ``factor`` times it covers; and the same as the summary table's rows."""
    by_type, rows = {}, []
    for kind in loads_lib.MEMBER_TYPES:
        members = members_of(kind)
        all_nodes = [enumeration.all_nodes[j].force_n for j in members]
        worst = {
            "thesis": thesis_worst[kind],
            "search": min(enumeration.search_space[j].force_n for j in members),
            "one_node": min(worst_cases[j]["one_node_n"] for j in members),
            "all": min(all_nodes),
            "all_spin": min(enumeration.all_nodes_spin[j].force_n for j in members),
            "governing": members[first_lowest(all_nodes)] + 1,
        }
        worst["covers"] = int(np.sum(envelope[kind] >= factor * worst["thesis"] - 1e-12))
        worst["needed"] = worst["all"] / worst["thesis"]
        by_type[kind] = worst
        rows.append(
            {
                "type": kind,
                "thesis_n": worst["thesis"],
                "thesis_design_n": factor * worst["thesis"],
                "search_space_n": worst["search"],
                "one_node_n": worst["one_node"],
                "all_n": worst["all"],
                "all_with_spin_n": worst["all_spin"],
                "governing_member": worst["governing"],
                "needed_factor": worst["needed"],
                "factor_covers_up_to": worst["covers"],
            }
        )
    return by_type, rows


def table_columns(
    model: loads_lib.NineMassModel, tables: NumericTables, preload_spin: np.ndarray
) -> dict:
    """The node, member and nodal-load tables (columns or records; exact zeros snapped)."""
    positions = model.positions()
    case6, case3 = tables.case6, tables.case3
    members = {
        "member": np.arange(1, 22),
        "type": loads_lib.member_types(),
        "node_a": [a for a, _, _ in loads_lib.MEMBERS],
        "node_b": [b for _, b, _ in loads_lib.MEMBERS],
        "length_m": loads_lib.member_lengths(positions),
        "exact_point6": [loads_symbolic.latex_linear_form(e) for e in case6.forces],
        "point6_n": clean(tables.forces6),
        "point6_fe_n": clean(tables.fe6),
        "point3_n": clean(tables.forces3),
        "point3_fe_n": clean(tables.fe3),
        "point3_nodal_table_signs_n": clean(tables.forces3_nodal),
        "spin_preload_n": clean(preload_spin),
    }
    nodal_loads = [
        {
            "node": i + 1,
            "axis": axis,
            "point6_exact": loads_symbolic.latex_linear_form(case6.loads[i, k]),
            "point6_n": float(clean(tables.loads6[i, k])),
            "point3_exact": loads_symbolic.latex_linear_form(case3.loads[i, k]),
            "point3_nodal_table_n": float(clean(tables.loads3_nodal[i, k])),
            "point3_n": float(clean(tables.loads3[i, k])),
        }
        for i in range(loads_lib.N_NODES)
        for k, axis in enumerate(loads_lib.AXES)
    ]
    nodes = {
        "node": np.arange(1, 10),
        "level": ["top"] * 3 + ["centre"] * 3 + ["bottom"] * 3,
        "x_m": positions[:, 0],
        "y_m": positions[:, 1],
        "z_m": positions[:, 2],
        **{
            f"arm_{axis}_m": [loads_lib.moment_arm(model, n, k) for n in range(1, 10)]
            for k, axis in enumerate(loads_lib.AXES)
        },
    }
    return {"nodes": nodes, "members": members, "nodal_loads": nodal_loads}


def run(inputs: LoadsInputs) -> LoadsResults:
    """The whole stage at ``inputs``."""
    thrust, omega_table = inputs.thrust_n, inputs.table_spin_rate_rad_s
    model = loads_lib.NineMassModel(
        inputs.half_stick_length_m, inputs.circumradius_m, inputs.stick_mass_kg
    )
    determinacy = loads_lib.determinacy(model.positions())
    preload_table = loads_lib.spin_preload(model, omega_table)
    preload_spin = loads_lib.spin_preload(model, inputs.spin_rate_rad_s)
    tables = solve_tables(model, inputs)
    fe = loads_readings.fe_readings(
        model,
        thrust_n=thrust,
        point3_signs=inputs.point3_signs,
        spin_rate_rad_s=omega_table,
        restraints=inputs.restraints,
        loads6=tables.loads6,
        loads3=tables.loads3,
        truss6=tables.fe6,
        truss3=tables.fe3,
        frame_sections=inputs.frame_sections,
        printed=inputs.printed,
    )
    hand = loads_readings.hand_readings(
        inputs.hand_readings,
        loads_readings.hand_forms(tables.case6, tables.case3),
        thrust,
        inputs.stick_mass_kg * omega_table**2 * inputs.circumradius_m,
        inputs.printed,
    )
    enumeration = enumerate_thrusters(
        model,
        thrust,
        inputs.thesis_search_nodes,
        inputs.max_simultaneous_thrusters,
        preload_table,
        preload_spin,
    )
    superposition = loads_readings.superposition_readings(
        enumeration.influence, inputs.c11_cases, inputs.c11_readings, inputs.printed
    )
    c11, thesis_worst = table_c11(model, inputs, superposition)
    worst_cases = worst_case_rows(enumeration)
    envelope = {
        "thrusters_firing": np.arange(1, enumeration.envelope.shape[1] + 1),
        **{
            kind: enumeration.envelope[members_of(kind)].min(axis=0)
            for kind in loads_lib.MEMBER_TYPES
        },
    }
    by_type, summary = worst_by_member_type(
        enumeration, worst_cases, thesis_worst, envelope, inputs.thesis_factor
    )
    design = loads_interface.design_loads_record(
        convention=inputs.design_convention,
        thesis_factor=inputs.thesis_factor,
        exact_factor=inputs.exact_factor,
        thesis_worst_n=thesis_worst,
        exact_worst_n={kind: worst["all"] for kind, worst in by_type.items()},
        spin_rate_rad_s=omega_table,
        thrust_n=thrust,
    )
    solved = loads_findings.Solved(
        model=model,
        tables=tables,
        influence=enumeration.influence,
        enumeration=enumeration,
        c11=c11,
        by_type=by_type,
    )
    findings = loads_findings.score(inputs, solved, fe, hand, superposition)
    return LoadsResults(
        inputs=inputs,
        positions=model.positions(),
        rank=determinacy["rank"],
        statically_determinate=determinacy["statically_determinate"],
        geometry_matches_sizing=not geometry_error(inputs),
        preload_spin=preload_spin,
        **table_columns(model, tables, preload_spin),
        influence=clean(enumeration.influence),
        worst_cases=worst_cases,
        envelope=envelope,
        worst_by_type=summary,
        by_type=by_type,
        governing=governing_cases(model, enumeration, by_type, thrust, omega_table),
        thesis_worst_n=thesis_worst,
        design=design,
        fe_gap_n=tables.fe_gap,
        force_scale_n=tables.force_scale,
        misprinted_members=findings.misprinted_members,
        scored=findings.rows,
        recorded_ledger=findings.recorded_ledger,
        counts=findings.counts,
        frame_p16_n=float(fe.forces[fe.frame_names["euler_bernoulli"]][0][15]),
        facts=findings.facts,
    )
