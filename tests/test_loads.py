"""Nine-mass thruster-load model (seed 000 Sec. 4.3, App. C) against the thesis and mechanics.

Fixture inputs (the upstream stages' outputs, fixed here so that the library is tested alone):
the stick mass m_s = 1191 kg is the thesis's truss-column stick at 12 rev/hr (seed 000
Sec. 4.2, "m_s = mass 1191 kg"); the spin rate 12 rev/hr is the thesis's selected rate (seed 000
Sec. 4.2 / ch. 3). Geometry s = 500 m, R = 2s/sqrt(3) and T = 4.45 N as in the config block.
"""

import itertools
import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from lss import loads as L
from lss import loads_symbolic as S
from lss.errors import SolverError
from lss.units import rev_per_hr_to_rad_s
from pipeline.io import ROUND_OFF_RELATIVE
from pipeline.scoring import rounds_to_printed
from tests.published import published

FIXTURE = {"stick_mass_kg": 1191.0, "spin_rate_rad_s": rev_per_hr_to_rad_s(12.0)}
S_M = 500.0
R_M = 2.0 * S_M / math.sqrt(3.0)
T_N = 4.45
POINT6 = (-1, 1, -1)  # App. C text before Eq. C.5
POINT3_NODAL = (1, 1, -1)  # what Tables C-8 and C-9 use
RESTRAINTS = {7: (1, 2), 8: (1, 2), 9: (0, 2)}
PUB = published("loads")


@pytest.fixture(scope="module")
def model():
    return L.NineMassModel(S_M, R_M, FIXTURE["stick_mass_kg"])


@pytest.fixture(scope="module")
def influence(model):
    return L.influence_matrix(model)


@pytest.fixture(scope="module")
def ratio():
    return S.exact_ratio(R_M, S_M)


@pytest.fixture(scope="module")
def case6(ratio):
    return S.derive(ratio, 6, POINT6)


@pytest.fixture(scope="module")
def case3(ratio):
    return S.derive(ratio, 3, POINT3_NODAL)


def pv(key):
    return PUB[key]["value"]


def matches(value, key):
    return rounds_to_printed(float(value), PUB[key]["published"])


# --- geometry and inertia --------------------------------------------------------------------


def test_truss_is_statically_determinate(model):
    info = L.determinacy(model.positions())
    assert info["rank"] == 21 and info["rigid_body_modes"] == 6
    assert info["statically_determinate"]


def test_member_lengths_are_stick_halves_sides_and_diagonals(model):
    lengths = L.member_lengths(model.positions())
    kinds = L.member_types()
    for length, kind in zip(lengths, kinds, strict=True):
        expected = {"stick": S_M, "cross": 2 * S_M, "diagonal": math.sqrt(5) * S_M}[kind]
        assert length == pytest.approx(expected, rel=1e-12)
    assert kinds.count("stick") == 6 and kinds.count("cross") == 9
    assert kinds.count("diagonal") == 6


def test_principal_inertias_match_appendix_c(model):
    inertia = model.inertia_tensor()
    m_s = FIXTURE["stick_mass_kg"]
    assert np.allclose(inertia - np.diag(np.diag(inertia)), 0.0, atol=1e-6 * inertia.max())
    assert matches(inertia[0, 0] / (S_M**2 * m_s), "C_IxB")
    assert matches(inertia[1, 1] / (S_M**2 * m_s), "C_IyB")
    assert matches(inertia[2, 2] / (R_M**2 * m_s), "C_IzB")


@pytest.mark.parametrize(
    ("table", "axis", "groups"),
    [
        ("C1", 0, {"1278": (1, 2, 7, 8), "39": (3, 9), "45": (4, 5), "6": (6,)}),
        ("C7", 1, {"1278": (1, 2, 7, 8), "3459": (3, 4, 5, 9), "6": (6,)}),
    ],
)
def test_moment_arms_tables_c1_c7(model, table, axis, groups):
    m_s = FIXTURE["stick_mass_kg"]
    for group, nodes in groups.items():
        for node in nodes:
            arm = L.moment_arm(model, node, axis)
            assert matches(arm / S_M, f"{table}_arm_{group}")
            assert matches(model.node_mass_kg * arm**2 / (S_M**2 * m_s), f"{table}_I_{group}")


# --- rigid-body reactions --------------------------------------------------------------------


@settings(max_examples=30, deadline=None)
@given(
    st.lists(st.floats(-10.0, 10.0, allow_nan=False), min_size=27, max_size=27),
    st.floats(0.0, 0.05),
)
def test_external_loads_are_self_equilibrated(values, omega):
    model = L.NineMassModel(S_M, R_M, FIXTURE["stick_mass_kg"])
    thrust = np.array(values).reshape(9, 3)
    loads = L.external_loads(model, thrust, omega)
    r = model.positions()
    # zero in exact arithmetic: round-off of sums of nine terms of the loads' (moments') size;
    # below the smallest normal float (tiny thrusts) the spacing of subnormals sets it instead
    subnormal = 9 * np.finfo(float).tiny
    scale = np.abs(loads).max()
    assert np.allclose(loads.sum(axis=0), 0.0, atol=ROUND_OFF_RELATIVE * scale + subnormal)
    moment_scale = np.abs(r).max() * scale
    assert np.allclose(
        np.cross(r, loads).sum(axis=0), 0.0, atol=ROUND_OFF_RELATIVE * moment_scale + subnormal
    )


def test_table_c5_nodal_loads_point6(model):
    loads = L.external_loads(model, L.thrust_array(L.combination({6: POINT6}, T_N)))
    off = []
    for i in range(9):
        for k, axis in enumerate(L.AXES):
            if not matches(loads[i, k], f"C5_n{i + 1}_F{axis}"):
                off.append(f"C5_n{i + 1}_F{axis}")
                assert loads[i, k] == pytest.approx(pv(f"C5_n{i + 1}_F{axis}"), abs=1e-4)
    # Three last-digit slips in the source (ledger loads-c5-last-digit).
    assert off == ["C5_n2_Fy", "C5_n4_Fy", "C5_n9_Fy"]


def test_table_c9_uses_plus_x_at_point3(model):
    for signs, should_match in ((POINT3_NODAL, True), ((-1, 1, -1), False)):
        loads = L.external_loads(model, L.thrust_array(L.combination({3: signs}, T_N)))
        ok = all(
            matches(loads[i, k], f"C9_n{i + 1}_F{a}")
            for i in range(9)
            for k, a in enumerate(L.AXES)
        )
        assert ok is should_match


def test_rotational_reactions_eqs_c7_to_c13(model):
    assert matches(L.rotational_reaction_per_newton(model, 6, (-1, 0, 0), 1, 2), "C7_rotz")
    for key, node in (("C9a", 1), ("C9b", 3), ("C9c", 4), ("C9d", 6)):
        assert matches(L.rotational_reaction_per_newton(model, 6, (0, 0, -1), node, 0), key)
    assert matches(L.rotational_reaction_per_newton(model, 3, (-1, 0, 0), 2, 1), "C11a")
    assert matches(L.rotational_reaction_per_newton(model, 3, (-1, 0, 0), 9, 1), "C11b")
    for key, node in (("C13a", 8), ("C13b", 9), ("C13c", 5)):
        assert matches(L.rotational_reaction_per_newton(model, 3, (0, 1, 0), node, 0), key + "_Ty")
        assert matches(L.rotational_reaction_per_newton(model, 3, (0, 0, -1), node, 0), key + "_Tz")


# --- member forces ---------------------------------------------------------------------------


def test_table_c6_conventional_column(model):
    forces = L.thruster_member_forces(model, L.combination({6: POINT6}, T_N))
    off = [j + 1 for j in range(21) if not matches(forces[j], f"C6_conv_P{j + 1}")]
    assert off == [5]  # printed 0.1901 for 0.18985 (ledger loads-c6-p5)
    assert forces[4] == pytest.approx(pv("C6_conv_P5"), abs=3e-4)


def test_table_c10_point3_uses_the_texts_directions(model):
    text = L.thruster_member_forces(model, L.combination({3: (-1, 1, -1)}, T_N))
    table = L.thruster_member_forces(model, L.combination({3: POINT3_NODAL}, T_N))
    printed = np.array([pv(f"C10_P{j}") for j in range(1, 22)])
    assert np.max(np.abs(text - printed)) < 0.013  # the thesis's FE listing error
    assert np.max(np.abs(table - printed)) > 1.0


def test_stiffness_method_agrees_with_equilibrium_and_reactions(model):
    rng = np.random.default_rng(7)
    for _ in range(5):
        thrust = rng.normal(size=(9, 3))
        loads = L.external_loads(model, thrust, 0.02)
        direct = L.member_forces(model, loads)
        for ea in (1.0, 3.7e6):
            fe, reactions = L.stiffness_member_forces(model, loads, RESTRAINTS, ea)
            assert np.allclose(fe, direct, atol=1e-9 * max(1.0, np.abs(direct).max()))
            for node, axes in RESTRAINTS.items():
                for a in axes:
                    assert reactions[node - 1, a] == pytest.approx(
                        loads[node - 1, a], abs=ROUND_OFF_RELATIVE * np.abs(loads).max()
                    )


def test_spin_preload_only_in_cross_members(model):
    omega = FIXTURE["spin_rate_rad_s"]
    preload = L.spin_preload(model, omega)
    cross = np.array([k == "cross" for k in L.member_types()])
    m_s = FIXTURE["stick_mass_kg"]
    assert np.allclose(preload[~cross], 0.0, atol=1e-9)
    assert np.allclose(preload[cross], math.sqrt(3) * m_s * omega**2 * R_M / 9, rtol=1e-12)
    assert matches(preload[0] / (m_s * omega**2 * R_M), "S432_spin")


def test_unbalanced_loads_raise_solver_error(model):
    loads = np.zeros((9, 3))
    loads[0, 0] = 1.0
    with pytest.raises(SolverError, match="self-equilibrated"):
        L.member_forces(model, loads)


def test_singular_supports_raise_solver_error(model):
    loads = np.zeros((9, 3))
    with pytest.raises(SolverError, match="singular"):
        L.stiffness_member_forces(model, loads, {7: (0, 1, 2)})


@settings(max_examples=15, deadline=None)
@given(st.floats(10.0, 5000.0), st.floats(0.3, 3.0), st.floats(1.0, 1.0e4))
def test_thrust_loads_are_scale_free(s, shape, mass):
    """Thrust-induced member forces depend on R/s only: not on size or mass."""
    base = L.influence_matrix(L.NineMassModel(1.0, shape, 1.0))
    scaled = L.influence_matrix(L.NineMassModel(s, shape * s, mass))
    assert np.allclose(base, scaled, atol=1e-9)


# --- exact symbolic derivation ---------------------------------------------------------------


def test_exact_ratio_recognises_the_thesis_geometry():
    assert S.exact_ratio(R_M, S_M) == 2 * sp.sqrt(3) / 3
    assert S.exact_ratio(600.0, 500.0) == sp.Rational(6, 5)


def test_symbolic_member_loads_equal_numeric_influence(case6, influence):
    for j in range(21):
        c = S.coefficients(case6.forces[j])
        for k, name in enumerate(("Tx", "Ty", "Tz")):
            numeric = POINT6[k] * influence[j, 3 * 5 + k]
            assert float(c[name]) == pytest.approx(numeric, abs=1e-12)


def _printed_disagreements(prefix, expressions):
    off = set()
    for key, expr in expressions.items():
        for name, value in S.coefficients(expr).items():
            rid = f"{prefix}_{key}_{name}"
            if not matches(float(value), rid):
                off.add(rid)
    return off


def test_table_c4_every_coefficient(case6):
    forces = {f"P{j + 1}": case6.forces[j] for j in range(21)}
    # Misprints: P16's T_z term (printed -sqrt5/27, exact -sqrt5/12) and P21's T_x term (printed
    # 1/6, exact 1/9); Table C-6's numbers follow the exact forms (ledger loads-c4-coefficients).
    assert _printed_disagreements("C4", forces) == {"C4_P16_Tz", "C4_P21_Tx"}
    assert case6.forces[15].coeff(S.TZ) == -sp.sqrt(5) / 12
    assert case6.forces[20].coeff(S.TX) == sp.Rational(1, 9)


def test_table_c2_every_coefficient(case6):
    loads = {f"n{i + 1}_F{a}": case6.loads[i, k] for i in range(9) for k, a in enumerate("xyz")}
    assert _printed_disagreements("C2", loads) == set()


def test_table_c8_coefficients(case3):
    loads = {f"n{i + 1}_F{a}": case3.loads[i, k] for i in range(9) for k, a in enumerate("xyz")}
    assert _printed_disagreements("C8", loads) == {
        "C8_n1_Fy_Ty",
        "C8_n2_Fx_Tx",
        "C8_n2_Fy_Tx",
        "C8_n2_Fy_Ty",
        "C8_n3_Fx_Tx",
        "C8_n7_Fx_Tx",
        "C8_n8_Fx_Tx",
    }


def test_spin_terms_of_table_c4(case6):
    for j, kind in enumerate(L.member_types()):
        expected = sp.sqrt(3) / 9 if kind == "cross" else 0
        assert sp.simplify(case6.forces[j].coeff(S.W) - expected) == 0


# --- worst cases -----------------------------------------------------------------------------


def test_closed_form_worst_case_equals_enumeration(influence):
    thrusters = L.all_thrusters([3, 6])
    cases = L.worst_compression(influence, T_N, thrusters)
    brute = L.worst_compression_by_enumeration(influence, T_N, thrusters)
    assert np.allclose([c.force_n for c in cases], brute, atol=1e-12)


@settings(max_examples=20, deadline=None)
@given(
    st.lists(st.integers(0, 26), min_size=1, max_size=5, unique=True),
    st.integers(1, 5),
    st.floats(-5.0, 5.0),
)
def test_limited_firing_equals_enumeration(columns, limit, preload):
    model = L.NineMassModel(S_M, R_M, 1.0)
    influence = L.influence_matrix(model)
    thrusters = [(c // 3 + 1, c % 3) for c in columns]
    base = np.full(21, preload)
    cases = L.worst_compression(influence, T_N, thrusters, base, max_firing=limit)
    states = [
        s
        for s in itertools.product((-1, 0, 1), repeat=len(columns))
        if np.count_nonzero(s) <= limit
    ]
    coeff = influence[:, [3 * (n - 1) + a for n, a in thrusters]]
    brute = (base[:, None] + T_N * coeff @ np.array(states, dtype=float).T).min(axis=1)
    assert np.allclose([c.force_n for c in cases], brute, atol=1e-12)


def test_envelope_by_count_is_monotone_and_ends_at_full_envelope(influence):
    env = L.envelope_by_count(influence, T_N, L.all_thrusters())
    full = [c.force_n for c in L.worst_compression(influence, T_N, L.all_thrusters())]
    assert np.all(np.diff(env, axis=1) <= 1e-12)
    assert np.allclose(env[:, -1], full)


def test_table_c11_combinations(model):
    def force(member, point3, point6):
        combo = L.combination({3: point3, 6: point6}, T_N)
        return L.thruster_member_forces(model, combo)[member - 1]

    # Stick rows: the thrusters printed under point 6 reproduce the loads at point 3.
    assert matches(force(4, (-1, 1, -1), (0, 0, 0)), "C11_stick_min")
    assert matches(force(4, (1, 0, 1), (0, 0, 0)), "C11_stick_max")
    assert not matches(force(4, (0, 0, 0), (-1, 1, -1)), "C11_stick_min")
    assert matches(force(12, (0, 0, 0), (-1, 1, 1)), "C11_cross_max")
    # Cross: -T exactly, printed -4.44; diagonal P18: -5.7575, printed -5.75 (FE error).
    assert force(12, (-1, 0, 0), (1, 0, 0)) == pytest.approx(-T_N, rel=1e-12)
    assert force(18, (-1, 1, 1), (-1, 1, 1)) == pytest.approx(pv("C11_diag_min"), abs=0.01)


def test_thesis_missed_worse_cases_and_factor_three_falls_short(influence):
    search = L.worst_by_type(L.worst_compression(influence, T_N, L.all_thrusters([3, 6])))
    full = L.worst_by_type(L.worst_compression(influence, T_N, L.all_thrusters()))
    thesis = {"stick": "C11_stick_min", "cross": "C11_cross_min", "diagonal": "C11_diag_min"}
    for kind, key in thesis.items():
        assert search[kind].force_n < pv(key) - 1.0
        assert full[kind].force_n < 3 * pv(key)


def test_spin_preload_removes_cross_member_compression(model, influence):
    preload = L.spin_preload(model, FIXTURE["spin_rate_rad_s"])
    spun = L.worst_by_type(L.worst_compression(influence, T_N, L.all_thrusters(), preload))
    still = L.worst_by_type(L.worst_compression(influence, T_N, L.all_thrusters()))
    assert spun["cross"].force_n > 0
    assert spun["diagonal"].force_n == pytest.approx(still["diagonal"].force_n)


def test_design_loads_conventions():
    thesis = {"stick": -4.5, "cross": -4.45, "diagonal": -5.7575}
    exact = {"stick": -15.0, "cross": 2.0, "diagonal": -24.0}
    d = L.design_loads("thesis", 3.0, thesis, exact)
    assert d == {
        "convention": "thesis",
        "factor": 3.0,
        "stick_n": 13.5,
        "cross_n": pytest.approx(13.35),
        "diagonal_n": pytest.approx(17.2725),
    }
    e = L.design_loads("exact", 1.0, thesis, exact)
    assert e["cross_n"] == 0.0 and e["diagonal_n"] == 24.0
    with pytest.raises(ValueError, match="convention"):
        L.design_loads("guess", 1.0, thesis, exact)


def test_eq_c10_one_way_worst_cases(case6):
    one_way = S.one_way_compression(case6.forces)
    totals = {j: sum(float(v) for v in c.values()) for j, c in one_way.items()}
    kinds = L.member_types()
    for member, kind in ((13, "stick"), (2, "cross"), (9, "diagonal")):
        assert totals[member] == pytest.approx(
            min(t for j, t in totals.items() if kinds[j - 1] == kind), abs=1e-12
        )
    for rid in [r for r in PUB if r.startswith("EqC10")]:
        member, name = int(rid.split("_")[1][1:]), rid.split("_")[2]
        assert matches(float(one_way[member][name]), rid)


def test_figure_4_2_angles():
    for k, value in L.figure_angles_deg(S_M, R_M).items():
        assert matches(value, f"fig42_theta{k}")
