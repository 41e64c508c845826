"""Stage `loads`: thruster loads on the nine-mass model (seed 000 Sec. 4.3, App. C)."""

import itertools
import math
from fractions import Fraction

import numpy as np
import pandas as pd
import sympy as sp

from lss import femodal
from lss import loads as L
from lss import loads_symbolic as S
from lss.units import to_si
from pipeline import figures, latex, scoring, unit_factors
from pipeline.io import (
    INTERFACE_DIGITS,
    agreement,
    read_json,
    snap_round_off,
    write_csv,
    write_json,
)
from studies import loads_interface

# figures are recorded as they are made and written side by side at the end
figures.defer()

# factors that earlier jobs found: pint is imported only for a unit pair none has met
unit_factors.install()

sm = snakemake  # noqa: F821  (injected by Snakemake)
cfg = sm.params.cfg
out = sm.output

stick = read_json(sm.input.stick_design)
spin = read_json(sm.input.spin)
printed = {row["id"]: row for row in scoring.read_published(sm.input.published).to_dict("records")}
c11_printed = pd.read_csv(sm.input.c11_printed, dtype=str, keep_default_na=False)

T = float(cfg["thrust_n"])
s = float(cfg["half_stick_length_m"])
R = float(cfg["circumradius_m"])
omega_table = float(cfg["table_spin_rate_rad_s"])
omega_spin = float(spin["spin_rate_rad_s"])
m_s = float(stick["stick_mass_kg"])
# The stick mass comes from sizing, the geometry from this block: they must describe one stick,
# or the member loads would silently mix two designs.
geometry_tolerance = float(cfg["geometry_rel_tolerance_1"])
geometry_matches_sizing = math.isclose(
    stick["radius_m"], R, rel_tol=geometry_tolerance
) and math.isclose(stick["stick_length_m"], 2 * s, rel_tol=geometry_tolerance)
if not geometry_matches_sizing:
    raise ValueError(
        f"loads geometry (circumradius_m = {R}, 2 x half_stick_length_m = {2 * s}) disagrees "
        f"with the sizing stick (radius_m = {stick['radius_m']}, stick_length_m = "
        f"{stick['stick_length_m']}) beyond geometry_rel_tolerance_1 = {geometry_tolerance}; "
        "change both config blocks together"
    )
signs6 = tuple(cfg["point6_thrust_signs"])
signs3 = tuple(cfg["point3_thrust_signs"])
signs3_nodal = tuple(cfg["point3_nodal_table_signs"])
restraints = {int(r["node"]): tuple(r["axes"]) for r in cfg["fe_restraints"]}

model = L.NineMassModel(s, R, m_s)
positions = model.positions()
kinds = L.member_types()
lengths = L.member_lengths(positions)
reproduced: dict[str, dict] = {}


def put(rid, value, note="", ledger=""):
    if rid not in printed:
        raise KeyError(f"reproduced id {rid} has no published row")
    value = float(value) if abs(float(value)) >= 1e-12 else 0.0  # round-off of an exact zero
    reproduced[rid] = {"id": rid, "reproduced": value, "note": note, "ledger": ledger}


def agrees(rid):
    return scoring.rounds_to_printed(reproduced[rid]["reproduced"], printed[rid]["published"])


# A ledger entry explains a row only while the disagreement has the size that the entry's
# explanation accounts for; with other inputs the row stays a mismatch.
SLIP_UNITS = float(cfg["slip_last_digit_units_1"])  # a hand-computed table's last-digit slip
FE_LISTING_N = float(cfg["fe_listing_gap_n"])  # the thesis's FE listing error
# the largest denominator of the rational factor by which a misprinted coefficient of the
# symbolic tables differs from the exact one (the tables' forms are over 36 at most)
COEFFICIENT_DENOMINATOR_MAX = int(cfg["coefficient_misprint_denominator_max"])


def abs_gap(rid):
    return abs(reproduced[rid]["reproduced"] - float(printed[rid]["published"]))


def slip_units(rid):
    exponent = scoring.printed_decimal(printed[rid]["published"]).as_tuple().exponent
    return abs_gap(rid) / 10.0**exponent


def explain(rid, lid, bound_ok, prediction):
    """Name ledger entry ``lid`` for a disagreeing row while ``bound_ok``, with ``prediction``,
    what the entry's explanation predicts of the reproduced value (checked by the scorecard)."""
    if not agrees(rid) and bound_ok:
        reproduced[rid]["ledger"] = lid
        reproduced[rid]["prediction"] = prediction


def slip_prediction():
    """A last-digit slip of a hand-computed table: within the configured units."""
    return scoring.format_prediction("digits", SLIP_UNITS)


def fe_prediction():
    """A value of the thesis's FE listing: within the configured listing error."""
    return scoring.format_prediction("within_abs", FE_LISTING_N)


def coefficient_prediction(rid):
    """A misprinted rational coefficient: the printed one is a small fraction of the exact
    one (a dropped sign, or another numerator or denominator)."""
    factor = Fraction(float(printed[rid]["published"]) / reproduced[rid]["reproduced"])
    factor = factor.limit_denominator(COEFFICIENT_DENOMINATOR_MAX)
    if factor == -1:
        return "negated"
    return scoring.format_prediction("scaled", f"{factor.numerator}/{factor.denominator}")


# --- geometry, determinacy, inertia (Fig. 4-2, Tables C-1 and C-7) ---------------------------
info = L.determinacy(positions)
for k, value in L.figure_angles_deg(s, R).items():
    put(f"fig42_theta{k}", value, "from s and R of the config")
inertia = model.inertia_tensor()
put("C_IzB", inertia[2, 2] / (R**2 * m_s))
put("C_IxB", inertia[0, 0] / (s**2 * m_s))
put("C_IyB", inertia[1, 1] / (s**2 * m_s))
for table, axis, groups in (
    ("C1", 0, {"1278": 1, "39": 3, "45": 4, "6": 6}),
    ("C7", 1, {"1278": 1, "3459": 3, "6": 6}),
):
    for group, node in groups.items():
        arm = L.moment_arm(model, node, axis)
        put(f"{table}_arm_{group}", arm / s, f"node {node}")
        put(f"{table}_I_{group}", model.node_mass_kg * arm**2 / (s**2 * m_s), f"node {node}")

nodes_df = pd.DataFrame(
    {
        "node": np.arange(1, 10),
        "level": ["top"] * 3 + ["centre"] * 3 + ["bottom"] * 3,
        "x_m": positions[:, 0],
        "y_m": positions[:, 1],
        "z_m": positions[:, 2],
        "arm_x_m": [L.moment_arm(model, n, 0) for n in range(1, 10)],
        "arm_y_m": [L.moment_arm(model, n, 1) for n in range(1, 10)],
        "arm_z_m": [L.moment_arm(model, n, 2) for n in range(1, 10)],
    }
)
write_csv(nodes_df, out.nodes)

# --- rotational reactions (Eqs. C.5 to C.13) and the spin preload (Sec. 4.3.2) ---------------
unit6 = tuple(float(v) for v in signs6)
unit3 = tuple(float(v) for v in signs3)
x_only, y_only, z_only = (signs3[0], 0, 0), (0, signs3[1], 0), (0, 0, signs3[2])
put("C5_trans", model.node_mass_kg / model.total_mass_kg)
put("C7_rotz", L.rotational_reaction_per_newton(model, 6, (signs6[0], 0, 0), 1, 2))
for rid, node in (("C9a", 1), ("C9b", 3), ("C9c", 4), ("C9d", 6)):
    put(rid, L.rotational_reaction_per_newton(model, 6, (0, 0, signs6[2]), node, 0))
put("C11a", L.rotational_reaction_per_newton(model, 3, x_only, 1, 1))
put("C11b", L.rotational_reaction_per_newton(model, 3, x_only, 3, 1))
for rid, node in (("C13a", 1), ("C13b", 3), ("C13c", 4)):
    put(f"{rid}_Ty", L.rotational_reaction_per_newton(model, 3, y_only, node, 0))
    put(f"{rid}_Tz", L.rotational_reaction_per_newton(model, 3, z_only, node, 0))
unit_spin = L.spin_preload(model, 1.0)
put("S432_spin", unit_spin[0] / (m_s * R), "P1 per m_s Omega^2 R")
preload_table = L.spin_preload(model, omega_table)
preload_spin = L.spin_preload(model, omega_spin)

# --- exact symbolic derivation (Tables C-2, C-4, C-8) ----------------------------------------
ratio = S.exact_ratio(R, s)
case6 = S.derive(ratio, 6, signs6)
case3 = S.derive(ratio, 3, signs3_nodal)
symbolic_rows = []
for table, case in (("C2", case6), ("C8", case3)):
    for i in range(L.N_NODES):
        for k, axis in enumerate(L.AXES):
            for name, value in S.coefficients(case.loads[i, k]).items():
                put(f"{table}_n{i + 1}_F{axis}_{name}", float(value), sp.sstr(value))
for j in range(L.N_MEMBERS):
    for name, value in S.coefficients(case6.forces[j]).items():
        put(f"C4_P{j + 1}_{name}", float(value), sp.sstr(value))


# Eq. C.10: the worst compression per member type for thrusters that fire one way only.
one_way = S.one_way_compression(case6.forces)
one_way_min = {
    kind: min(sum(float(v) for v in one_way[j + 1].values()) for j in range(21) if kinds[j] == kind)
    for kind in L.MEMBER_TYPES
}
for rid in [r for r in printed if r.startswith("EqC10")]:
    member, name = int(rid.split("_")[1][1:]), rid.split("_")[2]
    worst = sum(float(v) for v in one_way[member].values())
    is_worst = abs(worst - one_way_min[kinds[member - 1]]) < 1e-12
    note = f"P{member} is{'' if is_worst else ' not'} the worst one-way case of its type"
    put(rid, float(one_way[member][name]), note)


def disagreeing(prefix):
    return [rid for rid in reproduced if rid.startswith(prefix) and not agrees(rid)]


# --- numeric tables for T = thrust_n, Omega = table spin rate (C-5, C-6, C-9, C-10) ----------
thrust6 = L.thrust_array(L.combination({6: signs6}, T))
thrust3 = L.thrust_array(L.combination({3: signs3}, T))
thrust3_nodal = L.thrust_array(L.combination({3: signs3_nodal}, T))
loads6 = L.external_loads(model, thrust6, omega_table)
loads3 = L.external_loads(model, thrust3, omega_table)
loads3_nodal = L.external_loads(model, thrust3_nodal, omega_table)
for table, loads, note in (
    ("C5", loads6, f"thrust signs {signs6} at point 6"),
    ("C9", loads3_nodal, f"thrust signs {signs3_nodal} at point 3"),
):
    for i in range(L.N_NODES):
        for k, axis in enumerate(L.AXES):
            put(f"{table}_n{i + 1}_F{axis}", loads[i, k], note)

forces6 = L.member_forces(model, loads6)
fe6, reactions6 = L.stiffness_member_forces(model, loads6, restraints)
forces3 = L.member_forces(model, loads3)
fe3, reactions3 = L.stiffness_member_forces(model, loads3, restraints)
forces3_nodal = L.member_forces(model, loads3_nodal)
fixed = [(n - 1, a) for n, axes in restraints.items() for a in axes]
fe_gap = float(max(np.max(np.abs(fe6 - forces6)), np.max(np.abs(fe3 - forces3))))
reaction_gap = float(
    max(
        max(abs(reactions6[i, a] - loads6[i, a]) for i, a in fixed),
        max(abs(reactions3[i, a] - loads3[i, a]) for i, a in fixed),
    )
)


# --- readings of the thesis's FE model (Table C-6 FE column, Table C-10) ----------------------
# Does another model of the FE run reproduce the FE listing where the truss solve misses it: the
# nodal loads as printed (Tables C-5, C-9), rigidly jointed beams with the thesis's Table 5-2
# sections, or the direction of each T_x nodal load at point 3 chosen entry by entry (the FE
# supports take up any imbalance)? One that gives every FE entry replaces the truss solve.
def printed_nodal(table):
    return np.array(
        [[float(printed[f"{table}_n{i + 1}_F{a}"]["published"]) for a in L.AXES] for i in range(9)]
    )


frame_sections = {
    kind: femodal.Section.from_material(
        sec["youngs_modulus_pa"],
        sec["density_kg_per_m3"],
        sec["poissons_ratio_1"],
        sec["area_m2"],
        sec["inertia_m4"],
        sec["shear_area_ratio_1"],
    )
    for kind, sec in cfg["fe_frame_sections"].items()
}
fe_formulations = {
    "pin-jointed truss, exact nodal loads": (fe6, fe3),
    "pin-jointed truss, nodal loads as printed (Tables C-5, C-9)": (
        L.stiffness_member_forces(model, printed_nodal("C5"), restraints)[0],
        L.stiffness_member_forces(model, printed_nodal("C9"), restraints)[0],
    ),
}
for theory in ("euler_bernoulli", "timoshenko"):
    fe_formulations[f"rigid-jointed frame, Table 5-2 sections, {theory.replace('_', '-')}"] = (
        L.frame_member_forces(model, loads6, restraints, frame_sections, theory),
        L.frame_member_forces(model, loads3, restraints, frame_sections, theory),
    )
# T_x direction entry by entry at point 3: member forces are linear in the nodal loads, so the
# 2^n states are one matrix product over the n applied entries that T_x loads.
thrust3_yz = L.thrust_array(L.combination({3: (0, signs3[1], signs3[2])}, T))
thrust3_x = L.thrust_array(L.combination({3: (1, 0, 0)}, T))
loads3_yz = L.external_loads(model, thrust3_yz, omega_table)
loads3_x = L.external_loads(model, thrust3_x, 0.0)
x_entries = [
    (i, k)
    for i in range(L.N_NODES)
    for k in range(3)
    if abs(loads3_x[i, k]) > 1e-12 and k not in restraints.get(i + 1, ())
]
entry_forces = []
for i, k in x_entries:
    single = np.zeros((L.N_NODES, 3))
    single[i, k] = loads3_x[i, k]
    entry_forces.append(L.stiffness_member_forces(model, single, restraints)[0])
entry_forces = np.array(entry_forces)
base3 = L.stiffness_member_forces(model, loads3_yz, restraints)[0]
x_states = np.array(list(itertools.product((-1.0, 1.0), repeat=len(x_entries))))
state_forces = base3 + x_states @ entry_forces
c10_printed = [printed[f"C10_P{j + 1}"]["published"] for j in range(L.N_MEMBERS)]
# count with |force - printed| < half a unit of the last printed digit (vectorised; it differs
# from rounds_to_printed only at exact ties, and the chosen state is re-scored below)
c10_value = np.array([float(p) for p in c10_printed])
c10_half = np.array(
    [0.5 * 10.0 ** scoring.printed_decimal(p).as_tuple().exponent for p in c10_printed]
)
state_misses = np.sum(np.abs(state_forces - c10_value) >= c10_half, axis=1)
best_state = int(np.argmin(state_misses))
fe_formulations[f"T_x direction entry by entry at point 3 (best of {len(x_states)} states)"] = (
    fe6,
    state_forces[best_state],
)
fe_misses = {}
for name, (f6, f3) in fe_formulations.items():
    fe_misses[name] = [
        f"C6_fe_P{j + 1}"
        for j in range(L.N_MEMBERS)
        if not scoring.rounds_to_printed(f6[j], printed[f"C6_fe_P{j + 1}"]["published"])
    ] + [
        f"C10_P{j + 1}"
        for j in range(L.N_MEMBERS)
        if not scoring.rounds_to_printed(f3[j], c10_printed[j])
    ]
fe_best = min(fe_misses, key=lambda name: len(fe_misses[name]))
fe_reproduces_all = not fe_misses[fe_best]
fe_used = fe_formulations[fe_best] if fe_reproduces_all else (fe6, fe3)
fe_note = f"FE reading: {fe_best}" if fe_reproduces_all else "stiffness-method solve"

# the sizes the two gaps are round-off of
force_scale = float(max(np.max(np.abs(forces6)), np.max(np.abs(forces3))))
load_scale = float(max(np.max(np.abs(loads6)), np.max(np.abs(loads3))))
for j in range(L.N_MEMBERS):
    put(f"C6_conv_P{j + 1}", forces6[j], "equilibrium solve")
    put(f"C6_fe_P{j + 1}", fe_used[0][j], fe_note)
    put(f"C10_P{j + 1}", fe_used[1][j], f"{fe_note}, thrust signs {signs3} at point 3")


# --- readings of the thesis's hand arithmetic (Tables C-5, C-6 conventional, C-9) -------------
# Does some habit of the hand computation (terms rounded or cut, a short sqrt(3)) reproduce the
# entries that the exact loads miss? A reading that gives every entry would replace the exact
# values; otherwise the misses stay explained (ledger loads-c5-last-digit, loads-c6-p5).
hand_readings = [
    S.HandReading(r["name"], r["term_rule"], int(r["digits"]), r["sqrt3"])
    for r in cfg["hand_readings"]
]
spin_load_table = m_s * omega_table**2 * R
hand_forms = [
    (f"C5_n{i + 1}_F{a}", S.coefficients(case6.loads[i, k]))
    for i in range(L.N_NODES)
    for k, a in enumerate(L.AXES)
]
hand_forms += [(f"C6_conv_P{j + 1}", S.coefficients(case6.forces[j])) for j in range(L.N_MEMBERS)]
hand_forms += [
    (f"C9_n{i + 1}_F{a}", S.coefficients(case3.loads[i, k]))
    for i in range(L.N_NODES)
    for k, a in enumerate(L.AXES)
]
hand_values = {
    reading.name: {
        rid: S.evaluate_reading(form, (T, T, T), reading, spin_load_table)
        for rid, form in hand_forms
    }
    for reading in hand_readings
}
hand_misses = {
    name: [
        rid
        for rid, v in values.items()
        if not scoring.rounds_to_printed(v, printed[rid]["published"])
    ]
    for name, values in hand_values.items()
}
hand_best = min(hand_readings, key=lambda r: len(hand_misses[r.name]))
hand_reproduces_all = not hand_misses[hand_best.name]
if hand_reproduces_all:
    for rid, value in hand_values[hand_best.name].items():
        put(rid, value, f"hand reading: {hand_best.name}")


def clean(values):
    """Exact zeros of the model come out as round-off of either sign (of the size of the
    largest value): print them as 0."""
    values = np.asarray(values, dtype=float)
    return snap_round_off(values, np.max(np.abs(values)))


def first_lowest(values) -> int:
    """Index of the first of the lowest ``values``: symmetric members and nodes tie to round-off,
    and the first of them is taken, not the one round-off favours on this machine."""
    values = np.asarray(values, dtype=float)
    ties = snap_round_off(values - values.min(), np.max(np.abs(values))) == 0.0
    return int(np.flatnonzero(ties)[0])


member_df = pd.DataFrame(
    {
        "member": np.arange(1, 22),
        "type": kinds,
        "node_a": [a for a, _, _ in L.MEMBERS],
        "node_b": [b for _, b, _ in L.MEMBERS],
        "length_m": lengths,
        "exact_point6": [S.latex_linear_form(e) for e in case6.forces],
        "point6_n": clean(forces6),
        "point6_fe_n": clean(fe6),
        "point3_n": clean(forces3),
        "point3_fe_n": clean(fe3),
        "point3_nodal_table_signs_n": clean(forces3_nodal),
        "spin_preload_n": clean(preload_spin),
    }
)
write_csv(member_df, out.members)
loads_df = pd.DataFrame(
    [
        {
            "node": i + 1,
            "axis": axis,
            "point6_exact": S.latex_linear_form(case6.loads[i, k]),
            "point6_n": float(clean(loads6[i, k])),
            "point3_exact": S.latex_linear_form(case3.loads[i, k]),
            "point3_nodal_table_n": float(clean(loads3_nodal[i, k])),
            "point3_n": float(clean(loads3[i, k])),
        }
        for i in range(L.N_NODES)
        for k, axis in enumerate(L.AXES)
    ]
)
write_csv(loads_df, out.nodal_loads)

# --- influence coefficients and exact worst cases --------------------------------------------
G = L.influence_matrix(model)
write_csv(
    pd.DataFrame(
        clean(G), columns=[f"n{n}_{a}" for n in range(1, 10) for a in L.AXES], index=range(1, 22)
    )
    .rename_axis("member")
    .reset_index(),
    out.influence,
)
every = L.all_thrusters()
limit = int(cfg["max_simultaneous_thrusters"])
search_nodes = [int(n) for n in cfg["thesis_search_nodes"]]
thesis_space = L.worst_compression(G, T, L.all_thrusters(search_nodes), preload_table)
single_node = [L.worst_compression(G, T, L.all_thrusters([n]), preload_table) for n in range(1, 10)]
exact_all = L.worst_compression(G, T, every, preload_table, max_firing=limit)
exact_spin = L.worst_compression(G, T, every, preload_spin, max_firing=limit)
envelope = L.envelope_by_count(G, T, every, preload_table)

worst_rows = []
for j in range(L.N_MEMBERS):
    best_node = 1 + first_lowest([cases[j].force_n for cases in single_node])
    one = single_node[best_node - 1][j]
    worst_rows.append(
        {
            "member": j + 1,
            "type": kinds[j],
            "search_space_n": thesis_space[j].force_n,
            "one_node_n": one.force_n,
            "one_node_at": best_node,
            "all_n": exact_all[j].force_n,
            "all_firing": int(np.count_nonzero(exact_all[j].signs)),
            "all_with_spin_n": exact_spin[j].force_n,
        }
    )
worst_df = pd.DataFrame(worst_rows)
write_csv(worst_df, out.worst)
envelope_df = pd.DataFrame(
    {
        "thrusters_firing": np.arange(1, envelope.shape[1] + 1),
        **{
            kind: envelope[[j for j in range(21) if kinds[j] == kind]].min(axis=0)
            for kind in L.MEMBER_TYPES
        },
    }
)
write_csv(envelope_df, out.envelope)

# --- Table C-11 and Sec. 4.3.2: the thesis's combinations ------------------------------------
c11 = {}
for case in cfg["table_c11_cases"]:
    combo = L.combination({3: case["point3_signs"], 6: case["point6_signs"]}, T)
    forces = L.thruster_member_forces(model, combo, omega_table)
    c11[case["row"]] = {"member": int(case["member"]), "force": float(forces[case["member"] - 1])}
    c11[case["row"]]["forces"] = forces


def combo_text(case):
    parts = []
    for node in (3, 6):
        signs = case[f"point{node}_signs"]
        on = [("+" if v > 0 else "-") + f"T{a}" for v, a in zip(signs, L.AXES, strict=True) if v]
        if on:
            parts.append(f"point {node}: " + " ".join(on))
    return "; ".join(parts)


cases_by_row = {case["row"]: case for case in cfg["table_c11_cases"]}

# Readings of the Table C-11 superposition: single-thruster loads rounded or cut before the sum,
# the sum cut, or the thrust taken as exactly 1 lbf. One that gives every row replaces the exact
# superposition; otherwise the rows it misses stay explained (ledger loads-c11-*).
c11_rows = {f"C11_{case['row']}": case for case in cfg["table_c11_cases"]}
c11_reading_values = {}
for reading in cfg["c11_readings"]:
    values = {}
    for rid, case in c11_rows.items():
        combo = L.combination(
            {3: case["point3_signs"], 6: case["point6_signs"]}, float(reading["thrust_n"])
        )
        value = L.superposed_member_force(
            G, int(case["member"]), combo, reading["part_rule"], int(reading["part_digits"])
        )
        if reading["total_rule"] == "truncate":
            exponent = scoring.printed_decimal(printed[rid]["published"]).as_tuple().exponent
            value = L.round_value(value, "truncate", -exponent)
        values[rid] = value
    c11_reading_values[reading["name"]] = values
c11_matched = {
    name: [
        rid for rid, v in values.items() if scoring.rounds_to_printed(v, printed[rid]["published"])
    ]
    for name, values in c11_reading_values.items()
}
c11_best = max(c11_matched, key=lambda name: len(c11_matched[name]))
c11_reproduces_all = len(c11_matched[c11_best]) == len(c11_rows)
c11_ledger = {
    "cross_min": "loads-c11-cross",
    "diag_min": "loads-c11-diagonal",
}
for row, value in c11.items():
    note = f"P{value['member']}, {combo_text(cases_by_row[row])}"
    if c11_reproduces_all:
        value["force"] = c11_reading_values[c11_best][f"C11_{row}"]
        note += f"; reading: {c11_best}"
    put(f"C11_{row}", value["force"], note)
    if row in c11_ledger:
        explain(
            f"C11_{row}",
            c11_ledger[row],
            abs_gap(f"C11_{row}") <= FE_LISTING_N and not c11_reproduces_all,
            fe_prediction(),
        )
type_row = loads_interface.THESIS_CASE_ROWS
s432 = {"stick": "S432_stick", "cross": "S432_cross", "diagonal": "S432_diag"}
thesis_worst = {}
for kind, row in type_row.items():
    if row not in c11:
        raise KeyError(f"table_c11_cases has no row {row!r}, needed for the {kind} design load")
    thesis_worst[kind] = c11[row]["force"]
    put(s432[kind], -c11[row]["force"], f"as Table C-11 row {row}")
    if row in c11_ledger:
        explain(
            s432[kind],
            c11_ledger[row],
            abs_gap(s432[kind]) <= FE_LISTING_N and not c11_reproduces_all,
            fe_prediction(),
        )

by_type = {}
for kind in L.MEMBER_TYPES:
    members = [j for j in range(21) if kinds[j] == kind]
    by_type[kind] = {
        "thesis": thesis_worst[kind],
        "search": min(thesis_space[j].force_n for j in members),
        "one_node": min(worst_rows[j]["one_node_n"] for j in members),
        "all": min(exact_all[j].force_n for j in members),
        "all_spin": min(exact_spin[j].force_n for j in members),
        "governing": members[first_lowest([exact_all[j].force_n for j in members])] + 1,
    }
factor = float(cfg["thesis_factor"])
summary_rows = []
for kind, v in by_type.items():
    needed = v["all"] / v["thesis"]
    enough_k = int(np.sum(envelope_df[kind].to_numpy() >= factor * v["thesis"] - 1e-12))
    summary_rows.append(
        {
            "type": kind,
            "thesis_n": v["thesis"],
            "thesis_design_n": factor * v["thesis"],
            "search_space_n": v["search"],
            "one_node_n": v["one_node"],
            "all_n": v["all"],
            "all_with_spin_n": v["all_spin"],
            "governing_member": v["governing"],
            "needed_factor": needed,
            "factor_covers_up_to": enough_k,
        }
    )
summary_df = pd.DataFrame(summary_rows)
write_csv(summary_df, out.summary)

# --- design loads for the members stage ------------------------------------------------------
exact_worst = {kind: v["all"] for kind, v in by_type.items()}
design = loads_interface.design_loads_record(
    convention=cfg["design_convention"],
    thesis_factor=factor,
    exact_factor=float(cfg["exact_factor"]),
    thesis_worst_n=thesis_worst,
    exact_worst_n=exact_worst,
    spin_rate_rad_s=omega_table,
    thrust_n=T,
)
write_json(design, out.design, digits=INTERFACE_DIGITS)

# --- ledger ------------------------------------------------------------------------------------
ledger = []


def entry(lid, topic, source_says, finding, evidence):
    ledger.append(scoring.ledger_entry(lid, topic, source_says, finding, evidence))


def printed_text(rid):
    return printed[rid]["quantity"].split("(printed ", 1)[1][:-1]


def t4(value):
    return f"{value:+.4f}"


def misses_text(rows):
    return f"{len(rows)}" + (f" ({', '.join(rows)})" if 0 < len(rows) <= 6 else "")


hand_text = (
    f"Readings of the hand arithmetic tried (entries of Tables C-5, C-6 conventional and C-9 "
    f"not reproduced, of {len(hand_forms)}): "
    + "; ".join(f"{name}: {misses_text(m)}" for name, m in hand_misses.items())
    + f". Best: {hand_best.name}."
)
c11_text = (
    f"Readings of the superposition tried (rows of Table C-11 reproduced, of {len(c11_rows)}; "
    "cross and diagonal worst compression under each): "
    + "; ".join(
        f"{name}: {len(c11_matched[name])} (cross {t4(v['C11_cross_min'])} N, diagonal "
        f"{t4(v['C11_diag_min'])} N)"
        for name, v in c11_reading_values.items()
    )
    + f". No reading gives every row; best: {c11_best}."
    if not c11_reproduces_all
    else f"The reading '{c11_best}' reproduces every row of Table C-11."
)

c6_follows_exact = all(slip_units(f"C6_conv_P{j}") <= SLIP_UNITS for j in range(1, 22))
wrong_c4 = disagreeing("C4_")
if wrong_c4:
    lines = []
    for rid in wrong_c4:
        member = int(rid.split("_")[1][1:])
        name = rid.split("_")[2]
        exact = reproduced[rid]["reproduced"]
        typo = float(printed[rid]["published"])
        coeffs = S.coefficients(case6.forces[member - 1])
        load_of = {"Tx": T, "Ty": T, "Tz": T, "W": 0.0}
        with_typo = (
            sum(float(c) * load_of[n] for n, c in coeffs.items()) + (typo - exact) * (load_of[name])
        )
        c6_printed = printed[f"C6_conv_P{member}"]["published"]
        lines.append(
            f"P{member}, {name}: printed {printed_text(rid)}, exact {reproduced[rid]['note']}; "
            f"at T = {T} N the printed form gives {t4(with_typo)} N, the exact one "
            f"{t4(forces6[member - 1])} N, Table C-6 prints {c6_printed} N"
        )
        # a misprint only while the thesis's own numbers did not use the printed coefficient
        explain(
            rid,
            "loads-c4-coefficients",
            c6_follows_exact and not scoring.rounds_to_printed(with_typo, c6_printed),
            coefficient_prediction(rid),
        )
    entry(
        "loads-c4-coefficients",
        "Table C-4 symbolic member loads (thrusters at point 6)",
        "Table C-4 prints the 21 member loads as linear forms in T_x, T_y, T_z and m_s Omega^2 R.",
        f"{len(wrong_c4)} of the 84 printed coefficients disagree with the exact sympy "
        "derivation; every other coefficient agrees. The thesis's own numbers in Table C-6 "
        "follow the exact coefficients, so these are misprints in Table C-4 (or in its scan).",
        "; ".join(lines) + ".",
    )

for table, nodal, lid, topic in (
    ("C2", loads6, "loads-c2-coefficients", "Table C-2 external loads (point 6)"),
    ("C8", loads3_nodal, "loads-c8-coefficients", "Table C-8 external loads (point 3)"),
):
    wrong = disagreeing(f"{table}_")
    if not wrong:
        continue
    lines = []
    numeric = "C5" if table == "C2" else "C9"
    numeric_rows = [r for r in reproduced if r.startswith(numeric + "_")]
    # the numeric entry that the printed coefficients of each symbolic entry would give
    with_printed = {}
    for rid in wrong:
        entry_id = "_".join(rid.split("_")[1:3])
        node, axis = int(entry_id.split("_")[0][1:]), entry_id.split("_")[1][1]
        typo_shift = (float(printed[rid]["published"]) - reproduced[rid]["reproduced"]) * T
        with_printed[entry_id] = (
            with_printed.get(entry_id, nodal[node - 1, L.AXES.index(axis)]) + typo_shift
        )
    for rid in wrong:
        node = int(rid.split("_")[1][1:])
        axis = rid.split("_")[2][1]
        entry_id = "_".join(rid.split("_")[1:3])
        numeric_printed = printed[f"{numeric}_{entry_id}"]["published"]
        explain(
            rid,
            lid,
            all(slip_units(r) <= SLIP_UNITS for r in numeric_rows)
            and not scoring.rounds_to_printed(with_printed[entry_id], numeric_printed),
            coefficient_prediction(rid),
        )
        k = L.AXES.index(axis)
        lines.append(
            f"node {node} F_{axis}, {rid.split('_')[3]}: printed {printed_text(rid)}, exact "
            f"{reproduced[rid]['note']} (nodal load at T = {T} N: exact {t4(nodal[node - 1, k])} "
            f"N, with the printed coefficients {t4(with_printed[entry_id])} N, Table "
            f"{numeric[0]}-{numeric[1:]} prints {numeric_printed} N)"
        )
    gap = max(
        abs(reproduced[r]["reproduced"] - float(printed[r]["published"]))
        for r in reproduced
        if r.startswith(numeric + "_")
    )
    entry(
        lid,
        topic,
        f"Table {table[0]}-{table[1:]} prints the nodal loads as linear forms in the thrusts.",
        f"{len(wrong)} printed coefficients disagree with the exact derivation. The numeric "
        f"Table {numeric[0]}-{numeric[1:]} agrees with the exact forms, so these are misprints "
        "(or scan errors) in the symbolic table only.",
        "; ".join(lines) + f". Largest difference between the exact nodal loads and Table "
        f"{numeric[0]}-{numeric[1:]}: {gap:.2e} N.",
    )


def max_gap(prefix, values):
    return max(abs(values[j] - float(printed[f"{prefix}{j + 1}"]["published"])) for j in range(21))


def max_gap_nodal(prefix, loads):
    return max(
        abs(loads[i, k] - float(printed[f"{prefix}n{i + 1}_F{a}"]["published"]))
        for i in range(9)
        for k, a in enumerate(L.AXES)
    )


entry(
    "loads-point3-directions",
    "Thrust directions at point 3 (Tables C-8, C-9, C-10)",
    "App. C: the thrusters at point 3 act like those at point 6 (-x, +y, -z): M_x is negative "
    "(Eq. C.12) and the reaction to M_z is 'the same as in the previous analysis'; but the "
    "same paragraph gives M_y = +s T_x, which needs T_x along +x.",
    "Table C-10 (member loads) follows these directions, but the nodal loads of Tables C-8 and "
    f"C-9 are those of a thruster along +x (signs {signs3_nodal}). The FE run of Table C-10 "
    "therefore cannot have used the loads of Table C-9 as printed. Rows C9_* are computed with "
    "the table's +x.",
    f"Largest |computed - printed| over Table C-9: {max_gap_nodal('C9_', loads3_nodal):.2e} N "
    f"with signs {signs3_nodal}, {max_gap_nodal('C9_', loads3):.3f} N with the text's "
    f"{signs3}. Over Table C-10: {max_gap('C10_P', fe3):.3f} N with {signs3}, "
    f"{max_gap('C10_P', forces3_nodal):.3f} N with {signs3_nodal} (P4 = {t4(fe3[3])} N "
    f"against {t4(forces3_nodal[3])} N).",
)

c5_wrong = disagreeing("C5_")
if c5_wrong:
    parts = []
    for rid in c5_wrong:
        printed_value = printed[rid]["published"]
        units = slip_units(rid)
        parts.append(
            f"{rid}: printed {printed_value}, exact {reproduced[rid]['reproduced']:.6f} "
            f"({units:.2f} units of the last printed digit)"
        )
        explain(
            rid,
            "loads-c5-last-digit",
            slip_units(rid) <= SLIP_UNITS and not hand_reproduces_all,
            slip_prediction(),
        )
    same = [
        f"C9_n5_Fy exact {loads3_nodal[4, 1]:.6f} N" if "C5_n4_Fy" in c5_wrong else "",
    ]
    entry(
        "loads-c5-last-digit",
        "Table C-5 nodal loads, last digits",
        "Table C-5 lists the nodal loads applied to the FE model for thrusters at point 6.",
        f"{len(c5_wrong)} entries differ by one in the last printed digit; the same quantity "
        "appears correctly rounded elsewhere (Table C-9 prints the combination sqrt3 T/18 - T/9 "
        f"as {printed['C9_n5_Fy']['published']} N), and no reading of the hand arithmetic tried "
        "(terms rounded or cut before the sum, a short sqrt(3)) gives every entry: slips in the "
        "table's last digit.",
        "; ".join(parts) + ("; " + same[0] if same[0] else "") + ". " + hand_text,
    )

p5_printed_form = (
    sum(float(printed[f"C4_P5_{n}"]["published"]) * (T if n != "W" else 0.0) for n in S.LOAD_NAMES)
    * 1.0
)
if not agrees("C6_conv_P5"):
    explain(
        "C6_conv_P5",
        "loads-c6-p5",
        slip_units("C6_conv_P5") <= SLIP_UNITS and not hand_reproduces_all,
        slip_prediction(),
    )
    entry(
        "loads-c6-p5",
        "Table C-6, conventional column, P5",
        f"Table C-6 prints P5 = {printed['C6_conv_P5']['published']} N (conventional analysis).",
        "The exact value rounds differently, and so does the thesis's own Table C-4 form of P5 "
        f"evaluated at T = {T} N; its FE column ({printed['C6_fe_P5']['published']} N) agrees "
        "with both. A last-digit slip in the table.",
        f"P5 exact {forces6[4]:.5f} N; stiffness solve {fe6[4]:.5f} N; Table C-4's printed form "
        f"at T = {T} N: {p5_printed_form:.5f} N; P5 under each hand reading: "
        + ", ".join(f"{name} {values['C6_conv_P5']:.5f} N" for name, values in hand_values.items())
        + ". "
        + hand_text,
    )

fe_rows = [f"C6_fe_P{j + 1}" for j in range(21)] + [f"C10_P{j + 1}" for j in range(21)]
fe_wrong = [rid for rid in fe_rows if not agrees(rid)]
if fe_wrong:
    for rid in fe_wrong:
        explain(
            rid,
            "loads-fe-listing",
            abs_gap(rid) <= FE_LISTING_N and not fe_reproduces_all,
            fe_prediction(),
        )
    diffs = [
        f"{rid.replace('C6_fe_', 'C-6 FE ').replace('C10_', 'C-10 ')}: printed "
        f"{printed[rid]['published']}, exact {reproduced[rid]['reproduced']:.4f}"
        for rid in fe_wrong
    ]
    worst_fe = max(
        abs(reproduced[r]["reproduced"] - float(printed[r]["published"])) for r in fe_wrong
    )
    entry(
        "loads-fe-listing",
        "Finite-element member loads (Table C-6 FE column, Table C-10)",
        "The thesis's SUPERB beam-element model 'confirms the load values of the conventional "
        "analysis to three significant digits' (Table C-6) and gives Table C-10.",
        f"{len(fe_wrong)} FE values differ from the exact member loads in the last printed "
        f"digit, by at most {worst_fe:.4f} N: the thesis's FE listing carries small numerical "
        "errors (its output rounding or its run). Our stiffness-method truss solve agrees with "
        "the equilibrium solve to round-off, and no other reading of the FE model tried (the "
        "printed nodal loads, rigid joints with the thesis's beam sections, the T_x directions "
        "entry by entry) gives the listing: rigid joints move the loads much further away.",
        "; ".join(diffs) + f". Our stiffness and equilibrium solves agree "
        f"{agreement(fe_gap, force_scale)} N; the support reactions and the unapplied nodal "
        f"loads agree {agreement(reaction_gap, load_scale)} N. "
        f"Readings of the FE model tried (entries of the two FE columns not reproduced, of "
        f"{2 * L.N_MEMBERS}): "
        + "; ".join(
            f"{name}: C-6 {misses_text([r for r in m if r.startswith('C6')])}, C-10 "
            f"{misses_text([r for r in m if r.startswith('C10')])}"
            for name, m in fe_misses.items()
        )
        + f". Best: {fe_best}; the frame moves P16 to "
        + ", ".join(
            f"{t4(fe_formulations[n][0][15])} N ({n.split(', ')[-1]})"
            for n in fe_formulations
            if n.startswith("rigid")
        )
        + f" against the printed {printed['C6_fe_P16']['published']} N.",
    )

# Table C-11: the printed combinations, evaluated.
c11_rec = {rec["row"]: rec for rec in c11_printed.to_dict("records")}
printed_eval = {}
for rec in c11_printed.to_dict("records"):
    combo = {
        3: [int(v) for v in rec["point3_signs"].split()],
        6: [int(v) for v in rec["point6_signs"].split()],
    }
    forces = L.thruster_member_forces(model, L.combination(combo, T), omega_table)
    member = int(rec["member"])
    if member == 0:
        members = [j for j in range(21) if kinds[j] == rec["member_type"]]
        member = 1 + min(members, key=lambda j: forces[j])
    printed_eval[rec["row"]] = (member, float(forces[member - 1]))
swap = {
    row: L.thruster_member_forces(
        model,
        L.combination({3: [int(v) for v in rec["point6_signs"].split()]}, T),
        omega_table,
    )[3]
    for row, rec in zip(c11_printed["row"], c11_printed.to_dict("records"), strict=True)
    if row.startswith("stick")
}
entry(
    "loads-c11-stick-columns",
    "Table C-11 stick rows and Sec. 4.3.2 ('the antenna stick ... thrusters firing at point 6 "
    "only')",
    f"Table C-11 puts the stick's worst loads (P4 = {printed['C11_stick_min']['published']} N "
    f"and {printed['C11_stick_max']['published']} N) under point-6 thrusters "
    f"({c11_rec['stick_min']['point6_printed']}, and {c11_rec['stick_max']['point6_printed']}) "
    "with none at point 3; Sec. 4.3.2 repeats 'point 6 only'.",
    "Those thrusters at point 6 cannot load P4 so: with them P4 is "
    f"{t4(printed_eval['stick_min'][1])} N and {t4(printed_eval['stick_max'][1])} N. The same "
    "thrusters at point 3 give the printed loads: the point-3 and point-6 columns are swapped "
    f"in the stick rows (and Table C-10 indeed lists P4 = {printed['C10_P4']['published']} N "
    "for point 3).",
    f"P4 with the printed point-6 thrusters moved to point 3: {t4(swap['stick_min'])} N and "
    f"{t4(swap['stick_max'])} N. Largest |P4| from point-6 thrusters alone: "
    f"{-single_node[5][3].force_n:.4f} N.",
)
lbf = to_si(1.0, "lbf", "N")
# How close can any state of the thrusters at points 3 and 6 come to the printed cross load?
states = np.array(list(itertools.product((-1, 0, 1), repeat=6)), dtype=float)
p12_states = T * G[11, [6, 7, 8, 15, 16, 17]] @ states.T
cross_printed = float(printed["C11_cross_min"]["published"])
cross_closest = float(p12_states[np.argmin(np.abs(p12_states - cross_printed))])
p12_coeffs = ", ".join(
    f"{sp.nsimplify(round(G[11, 3 * (n - 1)], 12))} per newton along +x at point {n}"
    for n in (3, 6)
)
fe_listing_max = max([abs_gap(r) for r in fe_wrong] or [0.0])
entry(
    "loads-c11-cross",
    "Table C-11 cross-member worst compression",
    f"Table C-11: P12 = {cross_printed} N (point-3 entry {c11_rec['cross_min']['point3_printed']}"
    f", point 6: {c11_rec['cross_min']['point6_printed']}).",
    f"P12 takes {p12_coeffs}: +Tx at point 6 with -Tx at point 3 gives "
    f"{t4(c11['cross_min']['force'])} N at T = {T} N, and the state of the thrusters at points 3 "
    f"and 6 closest to the printed value gives {t4(cross_closest)} N. The printed value is the "
    "thesis's FE value of this superposition (its FE listing is off by up to "
    f"{fe_listing_max:.3f} N, ledger loads-fe-listing): of the readings of the superposition "
    "tried, "
    + (", ".join(f"'{n}'" for n, rows in c11_matched.items() if "C11_cross_min" in rows) or "none")
    + " gives the printed digits here, and no reading gives every row of Table C-11.",
    f"P12 for this combination at T = {T} N: {t4(c11['cross_min']['force'])} N; at exactly "
    f"1 lbf = {lbf:.5f} N: {t4(c11['cross_min']['force'] * lbf / T)} N. With +Tx at point 6 "
    f"alone: {t4(printed_eval['cross_min'][1])} N. " + c11_text,
)
entry(
    "loads-c11-diagonal",
    "Table C-11 diagonal worst compression",
    "Table C-11: a diagonal (member number illegible in the scan) carries "
    f"{printed['C11_diag_min']['published']} N with {c11_rec['diag_min']['point3_printed']} at "
    f"point 3 and {c11_rec['diag_min']['point6_printed']} at point 6.",
    "The printed thrusters load P"
    f"{printed_eval['diag_min'][0]} most, with {t4(printed_eval['diag_min'][1])} N: the row is "
    f"P{printed_eval['diag_min'][0]}. The printed last digit differs by "
    f"{abs_gap('C11_diag_min'):.4f} N, within the thesis's FE error (its FE value of P18 in "
    f"Table C-6 is {abs_gap('C6_fe_P18'):.4f} N off, ledger loads-fe-listing).",
    f"P{c11['diag_min']['member']} = {t4(c11['diag_min']['force'])} N for "
    f"{combo_text(cases_by_row['diag_min'])} at T = {T} N; at exactly 1 lbf = {lbf:.5f} N: "
    f"{t4(c11['diag_min']['force'] * lbf / T)} N. " + c11_text,
)
search_text = ", ".join(
    f"{k} {t4(v['search'])} N (Table C-11 {t4(v['thesis'])} N)" for k, v in by_type.items()
)
entry(
    "loads-thesis-search",
    "Worst case within the thesis's own search (thrusters at points 3 and 6)",
    "App. C: 'the worst-case loads found by combining the two analyses are used as design "
    "loads'; calculating all combinations is 'too time-consuming'.",
    "Even among the 3^6 = 729 states of the six thrusters at points 3 and 6, Table C-11 misses "
    "the worst compression of every member type: the exact minima follow.",
    f"Exact over points {search_nodes}: {search_text}.",
)
covers = summary_df.set_index("type")["factor_covers_up_to"]
short_types = [k for k, v in by_type.items() if v["all"] < factor * v["thesis"]]
all_text = ", ".join(
    f"{k} {t4(v['all'])} N (P{v['governing']}; factor needed {v['all'] / v['thesis']:.2f}, "
    f"factor {factor:g} covers up to {int(covers[k])} "
    "simultaneous thrusters)"
    for k, v in by_type.items()
)
entry(
    "loads-factor-three",
    f"Is the factor of {factor:g} on the Table C-11 loads enough?",
    f"Sec. 4.3.2: 'A factor of {factor:g} will be used' to allow for more severe combinations.",
    "Over every combination of thrusters (off, +T, -T) at all nine hinge points the exact "
    f"worst compression exceeds {factor:g} x Table C-11 for "
    + (", ".join(short_types) if short_types else "no member type")
    + (
        ": the factor is not enough if many thrusters may fire at once; it covers the cases "
        "with few thrusters (below)."
        if short_types
        else "."
    ),
    f"Exact envelope at Omega = {omega_table} rad/s: {all_text}.",
)

# --- reproduced, ledger, tables, macros, headline --------------------------------------------
missing = sorted(set(printed) - set(reproduced))
if missing:
    raise KeyError(f"published rows not computed: {missing}")
scoring.write_reproduced(reproduced.values(), out.reproduced)
# Entries that explain row disagreements are kept only while some row needs them.
ROW_EXPLANATIONS = {
    "loads-c4-coefficients",
    "loads-c2-coefficients",
    "loads-c8-coefficients",
    "loads-c5-last-digit",
    "loads-c6-p5",
    "loads-fe-listing",
}
referenced = {row["ledger"] for row in reproduced.values()}
ledger = [e for e in ledger if e["id"] not in ROW_EXPLANATIONS or e["id"] in referenced]
scoring.write_ledger(ledger, out.ledger)

flag = set()
for rid in wrong_c4:
    flag.add(int(rid.split("_")[1][1:]))
tex_df = member_df.assign(
    label=[f"P{j}" + (r"$^\dagger$" if j in flag else "") for j in member_df["member"]]
)
latex.write_table(
    tex_df,
    out.members_tex,
    columns=["label", "type", "exact_point6", "point6_n", "point3_n"],
    headers={
        "label": "Member",
        "type": "Type",
        "exact_point6": r"Exact load, thrusters at point 6 ($W = m_s\Omega^2R$)",
        "point6_n": r"Pt.~6 (N)",
        "point3_n": r"Pt.~3 (N)",
    },
    formats={
        "label": lambda v: v,
        "exact_point6": lambda v: f"${v}$",
        "point6_n": "{:.4f}",
        "point3_n": "{:.4f}",
    },
    caption=(
        "Member loads of the nine-mass model (tension positive), derived exactly with sympy "
        r"(Table C-4), and their values at $T=\,$" + f"{T:g}" + r"~N, $\Omega=0$ for thrusters at "
        r"point 6 (Table C-6) and point 3 (Table C-10). $^\dagger$: Table C-4 misprints a "
        "coefficient of this member."
    ),
    label="tab:loads-members",
    size=r"\footnotesize",
)
latex.write_table(
    summary_df,
    out.summary_tex,
    columns=[
        "type",
        "thesis_n",
        "thesis_design_n",
        "search_space_n",
        "one_node_n",
        "all_n",
        "all_with_spin_n",
        "needed_factor",
        "factor_covers_up_to",
    ],
    headers={
        "type": "Type",
        "thesis_n": "C-11",
        "thesis_design_n": f"{factor:g}$\\times$C-11",
        "search_space_n": "Pts 3, 6",
        "one_node_n": "One point",
        "all_n": "All",
        "all_with_spin_n": "All, spin",
        "needed_factor": "Factor needed",
        "factor_covers_up_to": "Covers $k\\le$",
    },
    formats={
        "thesis_n": "{:.2f}",
        "thesis_design_n": "{:.2f}",
        "search_space_n": "{:.2f}",
        "one_node_n": "{:.2f}",
        "all_n": "{:.2f}",
        "all_with_spin_n": "{:.2f}",
        "needed_factor": "{:.2f}",
        "factor_covers_up_to": "{:d}",
    },
    caption=(
        "Most compressive member load of each type (N): the thesis's Table C-11 case and "
        f"{factor:g} times it; the exact worst over every state of the thrusters at points 3 "
        "and 6, at any one hinge point, and at all nine points ($\\Omega=0$, and with the spin "
        "preload of the selected spin rate, where a positive entry means the member stays in "
        "tension); the factor that Table C-11 would need; the largest "
        f"number $k$ of simultaneous thrusters for which {factor:g}$\\times$C-11 still covers "
        "the exact worst case."
    ),
    label="tab:loads-worst",
)

# Figures: the governing case of each type, and the envelope against the thrusters firing.
fig = figures.plt.figure(figsize=(10.5, 3.9))
ends = np.array([(a - 1, b - 1) for a, b, _ in L.MEMBERS])
for panel, kind in enumerate(L.MEMBER_TYPES):
    ax = fig.add_subplot(1, 3, panel + 1, projection="3d")
    j = by_type[kind]["governing"] - 1
    case = exact_all[j]
    thrust = np.zeros((9, 3))
    for (node, axis), sign in zip(case.thrusters, case.signs, strict=True):
        thrust[node - 1, axis] += sign * T
    forces = L.member_forces(model, L.external_loads(model, thrust, omega_table))
    scale = np.max(np.abs(forces))
    cmap = figures.plt.get_cmap("coolwarm_r")
    for m, (a, b) in enumerate(ends):
        xyz = positions[[a, b]] / s
        ax.plot(*xyz.T, color=cmap(0.5 + 0.5 * forces[m] / scale), lw=4.5 if m == j else 2.0)
    ax.scatter(*(positions / s).T, color="k", s=10)
    firing = np.abs(thrust).sum(axis=1) > 0
    arrows = thrust[firing] / T * 0.35
    ax.quiver(*(positions[firing] / s).T, *arrows.T, color="darkgreen", lw=1.0)
    ax.set_title(
        f"{kind}: P{j + 1} = {forces[j]:.2f} N\n{int(np.count_nonzero(case.signs))} thrusters",
        fontsize=9,
    )
    ax.set_xlabel("x/s", fontsize=8)
    ax.set_ylabel("y/s", fontsize=8)
    ax.set_zlabel("z/s", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.view_init(elev=18, azim=-60)
bar = fig.colorbar(
    figures.plt.cm.ScalarMappable(norm=figures.plt.Normalize(-1.0, 1.0), cmap=cmap),
    ax=fig.axes,
    orientation="horizontal",
    fraction=0.04,
    pad=0.08,
)
bar.set_label("member force / largest |member force| (red: compression, blue: tension)")
figures.save(fig, out.figure_governing)

fig, ax = figures.new(figsize=(6.0, 3.8))
colours = {"stick": "tab:blue", "cross": "tab:orange", "diagonal": "tab:green"}
for kind in L.MEMBER_TYPES:
    ax.plot(
        envelope_df["thrusters_firing"],
        -envelope_df[kind],
        "o-",
        ms=3,
        color=colours[kind],
        label=f"{kind}, exact",
    )
    ax.axhline(
        -factor * by_type[kind]["thesis"],
        color=colours[kind],
        ls="--",
        lw=1,
        label=f"{kind}, {factor:g} x Table C-11",
    )
ax.set_xlabel("thrusters firing together, at most")
ax.set_ylabel("worst compressive load (N)")
ax.legend(fontsize=7, ncol=2)
figures.save(fig, out.figure_envelope)

macros = {
    "Thrust": T,
    "HalfStick": s,
    "Radius": R,
    "StickMass": m_s,
    "SpinRate": omega_spin,
    "SpinPreload": preload_spin[0],
    "Rank": info["rank"],
    "FeGap": latex.agreement(fe_gap, force_scale),
    "CFourWrong": len(wrong_c4),
    "Factor": factor,
    "SpinCrossMin": by_type["cross"]["all_spin"],
    "CEightWrong": len(disagreeing("C8_")),
    "FeListingMax": latex.number_tex(f"{fe_listing_max:.2g}"),
    "PrintedStick": latex.number_tex(f"{printed['C11_stick_min']['published']}"),
    "PrintedCross": latex.number_tex(f"{printed['C11_cross_min']['published']}"),
    "PrintedDiag": latex.number_tex(f"{printed['C11_diag_min']['published']}"),
    "SpinRevPerHr": float(spin["spin_rate_rev_per_hr"]),
    "Convention": design["convention"],
    "HandReadings": len(hand_readings),
    "HandEntries": len(hand_forms),
    "HandBestMisses": len(hand_misses[hand_best.name]),
    "ElevenReadings": len(c11_reading_values),
    "ElevenRows": len(c11_rows),
    "ElevenBestRows": len(c11_matched[c11_best]),
    "FeReadings": len(fe_formulations),
    "FeBestMisses": len(fe_misses[fe_best]),
    "FrameSixteen": float(
        fe_formulations["rigid-jointed frame, Table 5-2 sections, euler-bernoulli"][0][15]
    ),
    "PrintedFeSixteen": latex.number_tex(f"{printed['C6_fe_P16']['published']}"),
}
for kind, short in (("stick", "Stick"), ("cross", "Cross"), ("diagonal", "Diag")):
    v = by_type[kind]
    macros |= {
        f"Thesis{short}": -v["thesis"],
        f"ThesisDesign{short}": -factor * v["thesis"],
        f"Search{short}": -v["search"],
        f"OneNode{short}": -v["one_node"],
        f"All{short}": -v["all"],
        f"AllSpin{short}": -v["all_spin"],
        f"Needed{short}": f"{v['all'] / v['thesis']:.2f}",
        f"Covers{short}": int(summary_df.set_index("type").loc[kind, "factor_covers_up_to"]),
        f"Design{short}": design[f"{kind}_n"],
        f"Governing{short}": f"P{v['governing']}",
    }
latex.write_macros(out.macros, "Loads", macros)
write_json(
    {
        "statically_determinate": info["statically_determinate"],
        "rank": info["rank"],
        "stick_mass_kg": m_s,
        "spin_rate_rad_s": omega_spin,
        "cross_spin_preload_n": preload_spin[0],
        "thesis_worst_n": thesis_worst,
        "exact_worst_n": {k: v["all"] for k, v in by_type.items()},
        "exact_worst_with_spin_n": {k: v["all_spin"] for k, v in by_type.items()},
        "search_space_worst_n": {k: v["search"] for k, v in by_type.items()},
        "design_loads": design,
        "fe_vs_equilibrium_max_n": snap_round_off(fe_gap, force_scale),
        # The config's geometry against the sizing stage's stick (a check, not an input).
        "sizing_radius_m": stick.get("radius_m"),
        "sizing_stick_length_m": stick.get("stick_length_m"),
        "geometry_matches_sizing": bool(geometry_matches_sizing),
    },
    out.headline,
)
figures.write_deferred()
