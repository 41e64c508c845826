"""The loads stage's scored rows, the ledger entries that explain the rows the source's numbers
miss, and the facts the ledger's and notes' words are filled from (seed 000 App. C).

A ledger entry explains a row only while the disagreement has the size that the entry's
explanation accounts for (a last-digit slip of a hand-computed table, the thesis's FE listing
error, a misprinted rational coefficient); with other inputs the row stays a mismatch. Pure
functions, no file I/O.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp

from lss import loads as loads_lib
from lss import loads_symbolic
from lss.units import to_si
from pipeline.scoring import printed_decimal, rounds_to_printed
from studies.loads_interface import THESIS_CASE_ROWS
from studies.loads_readings import FeReadings, HandReadings, SuperpositionReadings

if TYPE_CHECKING:  # studies.loads imports this module
    from studies.loads import NumericTables, ThrusterEnumeration

# round-off of an exact zero of a scored value (N or a ratio of order one)
SCORED_ZERO = 1e-12
# the entries that explain row disagreements, kept only while some row names them
ROW_EXPLANATIONS = (
    "loads-c4-coefficients",
    "loads-c2-coefficients",
    "loads-c8-coefficients",
    "loads-c5-last-digit",
    "loads-c6-p5",
    "loads-fe-listing",
)
# Table C-11's rows whose disagreement the thesis's FE error explains, with their entries
C11_LEDGER = {"cross_min": "loads-c11-cross", "diag_min": "loads-c11-diagonal"}
# Sec. 4.3.2's rows that quote Table C-11's worst case of each member type
S432_ROWS = {"stick": "S432_stick", "cross": "S432_cross", "diagonal": "S432_diag"}
# the notes templates (paper/notes/loads.yaml) a scored row may name
NOTE_KINDS = (
    "figure_angles",
    "node",
    "spin_preload",
    "exact_coefficient",
    "one_way",
    "point6_nodal",
    "point3_nodal",
    "equilibrium",
    "fe",
    "fe_point3",
    "hand_reading",
    "c11",
    "c11_row",
)
# The hinge points whose thrusters Table C-11 combines (its two columns)
C11_POINTS = (3, 6)


@dataclass(frozen=True)
class ScoredRow:
    """A reproduced value: ``note`` names the notes template (``paper/notes/loads.yaml``)
    that ``note_facts`` fill; ``ledger`` and ``prediction`` as the recorder takes them."""

    id: str
    reproduced: float
    note: str = ""
    note_facts: dict | None = None
    ledger: str = ""
    prediction: tuple = ()  # (kind, *args) for format_prediction of the scorer, or ()


@dataclass(frozen=True)
class Solved:
    """The model's solutions the findings read (forces in N, tension positive)."""

    model: loads_lib.NineMassModel
    tables: NumericTables  # the symbolic derivation and the numeric tables C-5 to C-10
    influence: np.ndarray
    enumeration: ThrusterEnumeration
    c11: dict
    by_type: dict


@dataclass(frozen=True)
class Findings:
    rows: list[ScoredRow]
    recorded_ledger: list[str]
    misprinted_members: list[int]
    counts: dict[str, int]
    facts: dict


class _Scores:
    """The rows as they are computed; a later value of an id replaces its value and note."""

    def __init__(self, printed):
        self.printed = printed
        self.rows: dict[str, dict] = {}

    def put(self, rid, value, note="", **note_facts):
        if rid not in self.printed:
            raise KeyError(f"reproduced id {rid} has no published row")
        value = float(value) if abs(float(value)) >= SCORED_ZERO else 0.0
        self.rows[rid] = {"reproduced": value, "note": note, "note_facts": note_facts}

    def value(self, rid) -> float:
        return self.rows[rid]["reproduced"]

    def agrees(self, rid) -> bool:
        return rounds_to_printed(self.value(rid), self.printed[rid])

    def gap(self, rid) -> float:
        return abs(self.value(rid) - float(self.printed[rid]))

    def slip_units(self, rid) -> float:
        exponent = printed_decimal(self.printed[rid]).as_tuple().exponent
        return self.gap(rid) / 10.0**exponent

    def disagreeing(self, prefix) -> list[str]:
        return [rid for rid in self.rows if rid.startswith(prefix) and not self.agrees(rid)]

    def explain(self, rid, ledger, bound_ok, prediction):
        """Name entry ``ledger`` for a disagreeing row while ``bound_ok``, with ``prediction``,
        what the entry's explanation predicts of the value (checked by the scorecard)."""
        if not self.agrees(rid) and bound_ok:
            self.rows[rid]["ledger"] = ledger
            self.rows[rid]["prediction"] = prediction

    def scored(self) -> list[ScoredRow]:
        return [ScoredRow(rid, **row) for rid, row in self.rows.items()]


def coefficient_prediction(printed: str, exact: float, denominator_max: int) -> tuple:
    """A misprinted rational coefficient: the printed one is a small fraction of the exact one
    (a dropped sign, or another numerator or denominator)."""
    factor = Fraction(float(printed) / exact).limit_denominator(denominator_max)
    if factor == -1:
        return ("negated",)
    return ("scaled", f"{factor.numerator}/{factor.denominator}")


def combination_terms(case) -> list[dict]:
    """The thrusters of a Table C-11 case, per hinge point: signed axis names (+Tx, -Tz)."""
    parts = []
    for node in C11_POINTS:
        signs = case[f"point{node}_signs"]
        terms = [
            ("+" if sign > 0 else "-") + f"T{axis}"
            for sign, axis in zip(signs, loads_lib.AXES, strict=True)
            if sign
        ]
        if terms:
            parts.append({"node": node, "terms": terms})
    return parts


def _geometry_rows(scores, inputs, model):
    """Fig. 4-2, the inertias and Tables C-1 and C-7, the rotational reactions (Eqs. C.5 to
    C.13) and the spin preload (Sec. 4.3.2)."""
    half, radius, stick_mass = (
        inputs.half_stick_length_m,
        inputs.circumradius_m,
        model.stick_mass_kg,
    )
    signs6, signs3 = inputs.point6_signs, inputs.point3_signs
    for k, value in loads_lib.figure_angles_deg(half, radius).items():
        scores.put(f"fig42_theta{k}", value, "figure_angles")
    inertia = model.inertia_tensor()
    scores.put("C_IzB", inertia[2, 2] / (radius**2 * stick_mass))
    scores.put("C_IxB", inertia[0, 0] / (half**2 * stick_mass))
    scores.put("C_IyB", inertia[1, 1] / (half**2 * stick_mass))
    for table, axis, groups in (
        ("C1", 0, {"1278": 1, "39": 3, "45": 4, "6": 6}),
        ("C7", 1, {"1278": 1, "3459": 3, "6": 6}),
    ):
        for group, node in groups.items():
            arm = loads_lib.moment_arm(model, node, axis)
            scores.put(f"{table}_arm_{group}", arm / half, "node", node=node)
            inertia_share = model.node_mass_kg * arm**2 / (half**2 * stick_mass)
            scores.put(f"{table}_I_{group}", inertia_share, "node", node=node)
    reaction = loads_lib.rotational_reaction_per_newton
    x_only, y_only, z_only = (signs3[0], 0, 0), (0, signs3[1], 0), (0, 0, signs3[2])
    scores.put("C5_trans", model.node_mass_kg / model.total_mass_kg)
    scores.put("C7_rotz", reaction(model, 6, (signs6[0], 0, 0), 1, 2))
    for rid, node in (("C9a", 1), ("C9b", 3), ("C9c", 4), ("C9d", 6)):
        scores.put(rid, reaction(model, 6, (0, 0, signs6[2]), node, 0))
    scores.put("C11a", reaction(model, 3, x_only, 1, 1))
    scores.put("C11b", reaction(model, 3, x_only, 3, 1))
    for rid, node in (("C13a", 1), ("C13b", 3), ("C13c", 4)):
        scores.put(f"{rid}_Ty", reaction(model, 3, y_only, node, 0))
        scores.put(f"{rid}_Tz", reaction(model, 3, z_only, node, 0))
    unit_spin = loads_lib.spin_preload(model, 1.0)
    scores.put("S432_spin", unit_spin[0] / (stick_mass * radius), "spin_preload")


def _symbolic_rows(scores, solved):
    """Tables C-2, C-4 and C-8 coefficient by coefficient, and Eq. C.10's one-way cases."""
    for table, case in (("C2", solved.tables.case6), ("C8", solved.tables.case3)):
        for i in range(loads_lib.N_NODES):
            for k, axis in enumerate(loads_lib.AXES):
                for name, value in loads_symbolic.coefficients(case.loads[i, k]).items():
                    rid = f"{table}_n{i + 1}_F{axis}_{name}"
                    scores.put(rid, float(value), "exact_coefficient", exact=sp.sstr(value))
    for j in range(loads_lib.N_MEMBERS):
        for name, value in loads_symbolic.coefficients(solved.tables.case6.forces[j]).items():
            scores.put(
                f"C4_P{j + 1}_{name}", float(value), "exact_coefficient", exact=sp.sstr(value)
            )
    # Eq. C.10: the worst compression per member type for thrusters that fire one way only
    kinds = loads_lib.member_types()
    one_way = loads_symbolic.one_way_compression(solved.tables.case6.forces)
    one_way_min = {
        kind: min(
            sum(float(term) for term in one_way[j + 1].values())
            for j in range(loads_lib.N_MEMBERS)
            if kinds[j] == kind
        )
        for kind in loads_lib.MEMBER_TYPES
    }
    for rid in [r for r in scores.printed if r.startswith("EqC10")]:
        member, name = int(rid.split("_")[1][1:]), rid.split("_")[2]
        worst = sum(float(term) for term in one_way[member].values())
        is_worst = abs(worst - one_way_min[kinds[member - 1]]) < SCORED_ZERO
        scores.put(rid, float(one_way[member][name]), "one_way", member=member, worst=is_worst)


def _numeric_rows(scores, solved, fe, hand):
    """Tables C-5, C-9 (nodal loads), C-6 and C-10 (member loads), with the readings."""
    for table, loads, note in (
        ("C5", solved.tables.loads6, "point6_nodal"),
        ("C9", solved.tables.loads3_nodal, "point3_nodal"),
    ):
        for i in range(loads_lib.N_NODES):
            for k, axis in enumerate(loads_lib.AXES):
                scores.put(f"{table}_n{i + 1}_F{axis}", loads[i, k], note)
    fe_used = fe.forces[fe.best] if fe.reproduces_all else (solved.tables.fe6, solved.tables.fe3)
    for j in range(loads_lib.N_MEMBERS):
        scores.put(f"C6_conv_P{j + 1}", solved.tables.forces6[j], "equilibrium")
        scores.put(f"C6_fe_P{j + 1}", fe_used[0][j], "fe")
        scores.put(f"C10_P{j + 1}", fe_used[1][j], "fe_point3")
    if hand.reproduces_all:
        for rid, value in hand.values[hand.best].items():
            scores.put(rid, value, "hand_reading")


def _table_c11_rows(scores, inputs, solved, superposition):
    """Table C-11 and the worst cases Sec. 4.3.2 quotes from it."""
    listing_bound = inputs.fe_listing_gap_n
    prediction = ("within_abs", listing_bound)
    cases = {case["row"]: case for case in inputs.c11_cases}
    for row, value in solved.c11.items():
        rid = f"C11_{row}"
        scores.put(
            rid, value["force"], "c11", member=value["member"], parts=combination_terms(cases[row])
        )
        if row in C11_LEDGER:
            bound_ok = scores.gap(rid) <= listing_bound and not superposition.reproduces_all
            scores.explain(rid, C11_LEDGER[row], bound_ok, prediction)
    for kind, row in THESIS_CASE_ROWS.items():
        rid = S432_ROWS[kind]
        scores.put(rid, -solved.c11[row]["force"], "c11_row", row=row)
        if row in C11_LEDGER:
            bound_ok = scores.gap(rid) <= listing_bound and not superposition.reproduces_all
            scores.explain(rid, C11_LEDGER[row], bound_ok, prediction)


def _explain_table_c4(scores, inputs, solved) -> dict:
    """Table C-4's misprinted coefficients: a misprint only while the thesis's own Table C-6
    follows the exact coefficients and not the printed one."""
    printed, thrust = inputs.printed, inputs.thrust_n
    c6_follows_exact = all(
        scores.slip_units(f"C6_conv_P{j}") <= inputs.slip_last_digit_units
        for j in range(1, loads_lib.N_MEMBERS + 1)
    )
    wrong = scores.disagreeing("C4_")
    lines = []
    for rid in wrong:
        member, name = int(rid.split("_")[1][1:]), rid.split("_")[2]
        exact, typo = scores.value(rid), float(printed[rid])
        coefficients = loads_symbolic.coefficients(solved.tables.case6.forces[member - 1])
        load_of = {"Tx": thrust, "Ty": thrust, "Tz": thrust, "W": 0.0}
        with_typo = (
            sum(float(value) * load_of[name] for name, value in coefficients.items())
            + (typo - exact) * (load_of[name])
        )
        c6_printed = printed[f"C6_conv_P{member}"]
        lines.append(
            {
                "member": member,
                "name": name,
                "printed_form": inputs.printed_forms[rid],
                "exact_form": scores.rows[rid]["note_facts"]["exact"],
                "with_printed_n": with_typo,
                "exact_n": float(solved.tables.forces6[member - 1]),
                "c6_printed": c6_printed,
            }
        )
        bound_ok = c6_follows_exact and not rounds_to_printed(with_typo, c6_printed)
        prediction = coefficient_prediction(printed[rid], exact, inputs.coefficient_denominator_max)
        scores.explain(rid, "loads-c4-coefficients", bound_ok, prediction)
    return {"count": len(wrong), "lines": lines, "wrong": wrong}


def _explain_symbolic_table(scores, inputs, table, numeric, nodal, ledger) -> dict:
    """Table C-2 or C-8's misprinted coefficients: misprints while the numeric table
    (``numeric``, C-5 or C-9) follows the exact forms and not the printed ones."""
    printed, thrust = inputs.printed, inputs.thrust_n
    wrong = scores.disagreeing(f"{table}_")
    numeric_rows = [r for r in scores.rows if r.startswith(numeric + "_")]
    numeric_follows_exact = all(
        scores.slip_units(r) <= inputs.slip_last_digit_units for r in numeric_rows
    )
    # the numeric entry that the printed coefficients of each symbolic entry would give
    with_printed = {}
    for rid in wrong:
        entry = "_".join(rid.split("_")[1:3])
        node, axis = int(entry.split("_")[0][1:]), entry.split("_")[1][1]
        shift = (float(printed[rid]) - scores.value(rid)) * thrust
        with_printed[entry] = (
            with_printed.get(entry, nodal[node - 1, loads_lib.AXES.index(axis)]) + shift
        )
    lines = []
    for rid in wrong:
        node, axis = int(rid.split("_")[1][1:]), rid.split("_")[2][1]
        entry = "_".join(rid.split("_")[1:3])
        numeric_printed = printed[f"{numeric}_{entry}"]
        bound_ok = numeric_follows_exact and (
            not rounds_to_printed(with_printed[entry], numeric_printed)
        )
        prediction = coefficient_prediction(
            printed[rid], scores.value(rid), inputs.coefficient_denominator_max
        )
        scores.explain(rid, ledger, bound_ok, prediction)
        lines.append(
            {
                "node": node,
                "axis": axis,
                "name": rid.split("_")[3],
                "printed_form": inputs.printed_forms[rid],
                "exact_form": scores.rows[rid]["note_facts"]["exact"],
                "exact_n": float(nodal[node - 1, loads_lib.AXES.index(axis)]),
                "with_printed_n": float(with_printed[entry]),
                "numeric_printed": numeric_printed,
            }
        )
    return {
        "count": len(wrong),
        "lines": lines,
        "numeric_gap_n": max(scores.gap(r) for r in numeric_rows),
    }


def _point3_directions(printed, solved) -> dict:
    """How far Tables C-9 and C-10 lie from the loads of either reading of the point-3 thrust
    directions (the text's and the nodal tables')."""

    def max_gap_members(prefix, values):
        return max(
            abs(values[j] - float(printed[f"{prefix}{j + 1}"])) for j in range(loads_lib.N_MEMBERS)
        )

    def max_gap_nodal(prefix, loads):
        return max(
            abs(loads[i, k] - float(printed[f"{prefix}n{i + 1}_F{axis}"]))
            for i in range(loads_lib.N_NODES)
            for k, axis in enumerate(loads_lib.AXES)
        )

    return {
        "c9_gap_table_signs_n": max_gap_nodal("C9_", solved.tables.loads3_nodal),
        "c9_gap_text_signs_n": max_gap_nodal("C9_", solved.tables.loads3),
        "c10_gap_text_signs_n": max_gap_members("C10_P", solved.tables.fe3),
        "c10_gap_table_signs_n": max_gap_members("C10_P", solved.tables.forces3_nodal),
        "p4_text_signs_n": float(solved.tables.fe3[3]),
        "p4_table_signs_n": float(solved.tables.forces3_nodal[3]),
    }


def _explain_hand_tables(scores, inputs, hand) -> tuple[list[str], dict]:
    """Table C-5's and C-6's (P5) last-digit slips, while no hand reading gives every entry."""
    slip_bound = inputs.slip_last_digit_units
    prediction = ("digits", slip_bound)
    c5_wrong = scores.disagreeing("C5_")
    parts = []
    for rid in c5_wrong:
        parts.append(
            {
                "id": rid,
                "printed": inputs.printed[rid],
                "exact": scores.value(rid),
                "units": scores.slip_units(rid),
            }
        )
        bound_ok = scores.slip_units(rid) <= slip_bound and not hand.reproduces_all
        scores.explain(rid, "loads-c5-last-digit", bound_ok, prediction)
    recorded = ["loads-c5-last-digit"] if c5_wrong else []
    if not scores.agrees("C6_conv_P5"):
        bound_ok = scores.slip_units("C6_conv_P5") <= slip_bound and not hand.reproduces_all
        scores.explain("C6_conv_P5", "loads-c6-p5", bound_ok, prediction)
        recorded.append("loads-c6-p5")
    return recorded, {"count": len(c5_wrong), "parts": parts, "n4_fy_wrong": "C5_n4_Fy" in c5_wrong}


def _explain_fe_listing(scores, inputs, fe) -> list[str]:
    """The FE columns' misses, while within the listing's error and no FE reading gives them."""
    rows = [f"C6_fe_P{j + 1}" for j in range(loads_lib.N_MEMBERS)]
    rows += [f"C10_P{j + 1}" for j in range(loads_lib.N_MEMBERS)]
    wrong = [rid for rid in rows if not scores.agrees(rid)]
    for rid in wrong:
        bound_ok = scores.gap(rid) <= inputs.fe_listing_gap_n and not fe.reproduces_all
        scores.explain(rid, "loads-fe-listing", bound_ok, ("within_abs", inputs.fe_listing_gap_n))
    return wrong


def _table_c11_as_printed(inputs, solved) -> dict:
    """Table C-11's printed thrusters evaluated on the member it names (or, where the member is
    illegible, the member of its type they load most); the stick rows' point-6 thrusters moved
    to point 3; and the state of the thrusters at points 3 and 6 closest to the printed cross
    load."""
    model, thrust, omega = solved.model, inputs.thrust_n, inputs.table_spin_rate_rad_s
    kinds = loads_lib.member_types()
    printed_eval = {}
    for printed_row in inputs.c11_printed:
        combination = {
            3: [int(sign) for sign in printed_row["point3_signs"].split()],
            6: [int(sign) for sign in printed_row["point6_signs"].split()],
        }
        forces = loads_lib.thruster_member_forces(
            model, loads_lib.combination(combination, thrust), omega
        )
        member = int(printed_row["member"])
        if member == 0:
            members = [
                j for j in range(loads_lib.N_MEMBERS) if kinds[j] == printed_row["member_type"]
            ]
            member = 1 + min(members, key=lambda j: forces[j])
        printed_eval[printed_row["row"]] = {"member": member, "force_n": float(forces[member - 1])}
    swapped = {
        printed_row["row"]: float(
            loads_lib.thruster_member_forces(
                model,
                loads_lib.combination(
                    {3: [int(sign) for sign in printed_row["point6_signs"].split()]}, thrust
                ),
                omega,
            )[3]
        )
        for printed_row in inputs.c11_printed
        if printed_row["row"].startswith("stick")
    }
    # P12 is member 12; the six thrusters are the three axes at nodes 3 and 6
    influence = solved.influence
    states = np.array(list(itertools.product((-1, 0, 1), repeat=6)), dtype=float)
    p12_states = thrust * influence[11, [6, 7, 8, 15, 16, 17]] @ states.T
    cross_printed = float(inputs.printed["C11_cross_min"])
    return {
        "printed_rows": {printed_row["row"]: printed_row for printed_row in inputs.c11_printed},
        "printed_eval": printed_eval,
        "swapped_n": swapped,
        "cross_printed": cross_printed,
        "cross_closest_n": float(p12_states[np.argmin(np.abs(p12_states - cross_printed))]),
        "p12_coefficients": [
            {
                "node": node,
                "coefficient": str(sp.nsimplify(round(influence[11, 3 * (node - 1)], 12))),
            }
            for node in C11_POINTS
        ],
    }


def _reading_facts(hand, fe, superposition) -> dict:
    """The three readings' searches as the ledger's words quote them."""
    return {
        "hand": {
            "entries": hand.entries,
            "misses": hand.misses,
            "best": hand.best,
            "reproduces_all": hand.reproduces_all,
            "p5_n": {name: values["C6_conv_P5"] for name, values in hand.values.items()},
        },
        "fe": {
            "entries": 2 * loads_lib.N_MEMBERS,
            "readings": [
                {
                    "name": name,
                    "c6": [r for r in missed if r.startswith("C6")],
                    "c10": [r for r in missed if r.startswith("C10")],
                }
                for name, missed in fe.misses.items()
            ],
            "best": fe.best,
            "reproduces_all": fe.reproduces_all,
            "frame_p16_n": [
                {"theory": name.split(", ")[-1], "force_n": float(fe.forces[name][0][15])}
                for name in fe.forces
                if name.startswith("rigid")
            ],
        },
        "c11": {
            "rows": superposition.rows,
            "values": superposition.values,
            "matched": superposition.matched,
            "best": superposition.best,
            "reproduces_all": superposition.reproduces_all,
            "cross_readings": [
                name for name, rows in superposition.matched.items() if "C11_cross_min" in rows
            ],
        },
    }


def _counts(inputs, scores, c4, hand, fe, superposition) -> dict[str, int]:
    """The counts the section quotes."""
    return {
        "c4_wrong": c4["count"],
        "c8_wrong": len(scores.disagreeing("C8_")),
        "hand_readings": len(inputs.hand_readings),
        "hand_entries": hand.entries,
        "hand_best_misses": len(hand.misses[hand.best]),
        "c11_readings": len(superposition.values),
        "c11_rows": superposition.rows,
        "c11_best_rows": len(superposition.matched[superposition.best]),
        "fe_readings": len(fe.forces),
        "fe_best_misses": len(fe.misses[fe.best]),
    }


def _facts(inputs, scores, solved, explained, readings) -> dict:
    """The facts the ledger's and notes' words are filled from."""
    printed, thrust = inputs.printed, inputs.thrust_n
    c4, symbolic, c5, fe_wrong = (explained[k] for k in ("c4", "symbolic", "c5", "fe_wrong"))
    fe_listing_max = max([scores.gap(r) for r in fe_wrong] or [0.0])
    cases = {case["row"]: case for case in inputs.c11_cases}
    by_type = solved.by_type
    facts = {
        "thrust_n": thrust,
        "table_spin_rate_rad_s": inputs.table_spin_rate_rad_s,
        "signs": {
            "point6": list(inputs.point6_signs),
            "point3": list(inputs.point3_signs),
            "point3_nodal": list(inputs.point3_nodal_signs),
        },
        "search_nodes": list(inputs.thesis_search_nodes),
        "factor": inputs.thesis_factor,
        "lbf_n": to_si(1.0, "lbf", "N"),
        "c4": {"count": c4["count"], "lines": c4["lines"]},
        "symbolic": symbolic,
        "directions": _point3_directions(printed, solved),
        "c5": {"count": c5["count"], "parts": c5["parts"]},
        "c9_n5_fy_exact_n": float(solved.tables.loads3_nodal[4, 1]),
        "c5_n4_fy_wrong": c5["n4_fy_wrong"],
        "hand": readings["hand"],
        "p5": {
            "exact_n": float(solved.tables.forces6[4]),
            "stiffness_n": float(solved.tables.fe6[4]),
            # Table C-4's printed form of P5 evaluated at T (the spin term W is 0 there)
            "printed_form_n": sum(
                float(printed[f"C4_P5_{load}"]) * (thrust if load != "W" else 0.0)
                for load in loads_symbolic.LOAD_NAMES
            )
            * 1.0,
        },
        "fe": {
            **readings["fe"],
            "wrong": [
                {"id": rid, "printed": printed[rid], "exact": scores.value(rid)} for rid in fe_wrong
            ],
            "count": len(fe_wrong),
            "worst_n": fe_listing_max,
            "gap_n": solved.tables.fe_gap,
            "force_scale_n": solved.tables.force_scale,
            "reaction_gap_n": solved.tables.reaction_gap,
            "load_scale_n": solved.tables.load_scale,
        },
        "c11": {
            **readings["c11"],
            **_table_c11_as_printed(inputs, solved),
            "computed": solved.c11,
            "point6_alone_stick_n": -solved.enumeration.single_node[5][3].force_n,
            "diag_parts": combination_terms(cases["diag_min"]),
            # the two rows' combinations at exactly 1 lbf instead of thrust_n (linear in it)
            "at_lbf_n": {
                row: solved.c11[row]["force"] * to_si(1.0, "lbf", "N") / thrust
                for row in ("cross_min", "diag_min")
            },
            "diag_gap_n": scores.gap("C11_diag_min"),
            "fe_p18_gap_n": scores.gap("C6_fe_P18"),
        },
        "by_type": by_type,
        "short_types": [
            kind
            for kind, worst in by_type.items()
            if worst["all"] < inputs.thesis_factor * worst["thesis"]
        ],
        "fe_listing_max_n": fe_listing_max,
    }
    return facts


def score(
    inputs,
    solved: Solved,
    fe: FeReadings,
    hand: HandReadings,
    superposition: SuperpositionReadings,
) -> Findings:
    """Every scored row, the ledger entries the run records, and the facts of their words."""
    scores = _Scores(inputs.printed)
    _geometry_rows(scores, inputs, solved.model)
    _symbolic_rows(scores, solved)
    _numeric_rows(scores, solved, fe, hand)
    _table_c11_rows(scores, inputs, solved, superposition)

    c4 = _explain_table_c4(scores, inputs, solved)
    recorded = ["loads-c4-coefficients"] if c4["count"] else []
    symbolic = {}
    for table, numeric, nodal, ledger in (
        ("C2", "C5", solved.tables.loads6, "loads-c2-coefficients"),
        ("C8", "C9", solved.tables.loads3_nodal, "loads-c8-coefficients"),
    ):
        symbolic[table] = _explain_symbolic_table(scores, inputs, table, numeric, nodal, ledger)
        if symbolic[table]["count"]:
            recorded.append(ledger)
    recorded.append("loads-point3-directions")
    hand_recorded, c5 = _explain_hand_tables(scores, inputs, hand)
    recorded += hand_recorded
    fe_wrong = _explain_fe_listing(scores, inputs, fe)
    if fe_wrong:
        recorded.append("loads-fe-listing")
    recorded += ["loads-c11-stick-columns", "loads-c11-cross", "loads-c11-diagonal"]
    recorded += ["loads-thesis-search", "loads-factor-three"]

    rows = scores.scored()
    referenced = {row.ledger for row in rows}
    recorded = [key for key in recorded if key not in ROW_EXPLANATIONS or key in referenced]
    explained = {"c4": c4, "symbolic": symbolic, "c5": c5, "fe_wrong": fe_wrong}
    facts = _facts(inputs, scores, solved, explained, _reading_facts(hand, fe, superposition))
    return Findings(
        rows=rows,
        recorded_ledger=recorded,
        misprinted_members=sorted({int(rid.split("_")[1][1:]) for rid in c4["wrong"]}),
        counts=_counts(inputs, scores, c4, hand, fe, superposition),
        facts=facts,
    )
