"""Readings of the thesis's hand arithmetic (seed 000 App. C): rounding rules, the superposition
of single-thruster loads, and the search over readings of Tables C-5, C-6, C-9 and C-11."""

import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from lss import loads as L
from lss import loads_symbolic as S
from lss.errors import SolverError
from pipeline.scoring import rounds_to_printed
from tests.published import published

S_M = 500.0
R_M = 2.0 * S_M / math.sqrt(3.0)
T_N = 4.45
PUB = published("loads")
CONFIG = yaml.safe_load(
    (Path(__file__).resolve().parents[1] / "config" / "config.yaml").read_text()
)
LOADS_CFG = CONFIG["loads"]


@pytest.fixture(scope="module")
def model():
    return L.NineMassModel(S_M, R_M, 1000.0)


@pytest.fixture(scope="module")
def cases():
    ratio = S.exact_ratio(R_M, S_M)
    return S.derive(ratio, 6, (-1, 1, -1)), S.derive(ratio, 3, (1, 1, -1))


def test_round_value_rules_on_hand_cases():
    assert L.round_value(0.9575, "decimals", 3) == 0.958  # a printed tie rounds half up
    assert L.round_value(-0.9575, "decimals", 3) == -0.958
    assert L.round_value(-0.98889, "truncate", 2) == -0.98
    assert L.round_value(3.46111, "truncate", 2) == 3.46
    assert L.round_value(-4.4497, "significant", 3) == -4.45
    assert L.round_value(0.0012345, "significant", 2) == 0.0012
    assert L.round_value(1.23456, "none", 0) == 1.23456
    assert L.round_value(0.0, "significant", 3) == 0.0
    with pytest.raises(ValueError, match="unknown rounding rule 'ceil'"):
        L.round_value(1.0, "ceil", 2)
    with pytest.raises(ValueError, match="significant digits must be at least 1"):
        L.round_value(1.0, "significant", 0)


@settings(max_examples=30, deadline=None)
@given(
    st.lists(st.sampled_from([-1, 0, 1]), min_size=6, max_size=6),
    st.integers(1, 21),
)
def test_exact_superposition_equals_the_equilibrium_solve(model, signs, member):
    influence = L.influence_matrix(model)
    combo = L.combination({3: signs[:3], 6: signs[3:]}, T_N)
    direct = L.thruster_member_forces(model, combo)[member - 1]
    assert L.superposed_member_force(influence, member, combo) == pytest.approx(direct, abs=1e-12)


def test_single_thruster_loads_cut_to_two_decimals_give_the_printed_cross_load(model):
    """P12 = 2/9 T (-Tx at point 3) - 7/9 T (+Tx at point 6): -0.98889 and -3.46111 N cut to
    -0.98 and -3.46 N sum to -4.44 N; rounded they sum to -4.45 N (= -T exactly)."""
    influence = L.influence_matrix(model)
    combo = L.combination({3: (-1, 0, 0), 6: (1, 0, 0)}, T_N)
    assert L.superposed_member_force(influence, 12, combo) == pytest.approx(-T_N, rel=1e-12)
    assert L.superposed_member_force(influence, 12, combo, "truncate", 2) == pytest.approx(
        -4.44, abs=1e-12
    )
    assert L.superposed_member_force(influence, 12, combo, "decimals", 2) == pytest.approx(
        -4.45, abs=1e-12
    )


def test_evaluate_reading_exact_short_sqrt3_and_rounded_terms(cases):
    case6, _ = cases
    form = S.coefficients(case6.loads[1, 1])  # node 2 F_y: -sqrt3 Tx/18 - Ty/9 - sqrt3 Tz/18
    exact = float(case6.loads[1, 1].subs({S.TX: T_N, S.TY: T_N, S.TZ: T_N, S.W: 0}))
    assert S.evaluate_reading(form, (T_N,) * 3, S.HandReading("exact")) == pytest.approx(
        exact, rel=1e-14
    )
    short = S.evaluate_reading(form, (T_N,) * 3, S.HandReading("s", sqrt3=1.732))
    assert short == pytest.approx(-(2 * 1.732 / 18 + 1 / 9) * T_N, rel=1e-14)
    rounded = S.evaluate_reading(form, (T_N,) * 3, S.HandReading("r", "decimals", 5))
    assert rounded == pytest.approx(-(0.42820 + 0.49444 + 0.42820), abs=1e-12)
    # the spin load W enters with its own coefficient
    spin_form = S.coefficients(case6.loads[2, 1] + sp.Rational(1, 3) * S.W)
    with_w = S.evaluate_reading(spin_form, (0.0, 0.0, 0.0), S.HandReading("w"), spin_load_n=3.0)
    assert with_w == pytest.approx(float(spin_form["W"]) * 3.0, rel=1e-14)


def hand_forms(cases):
    case6, case3 = cases
    forms = [
        (f"C5_n{i + 1}_F{a}", S.coefficients(case6.loads[i, k]))
        for i in range(9)
        for k, a in enumerate(L.AXES)
    ]
    forms += [(f"C6_conv_P{j + 1}", S.coefficients(case6.forces[j])) for j in range(21)]
    forms += [
        (f"C9_n{i + 1}_F{a}", S.coefficients(case3.loads[i, k]))
        for i in range(9)
        for k, a in enumerate(L.AXES)
    ]
    return forms


def test_no_configured_hand_reading_reproduces_tables_c5_c6_c9(cases):
    forms = hand_forms(cases)
    misses = {}
    for r in LOADS_CFG["hand_readings"]:
        reading = S.HandReading(r["name"], r["term_rule"], int(r["digits"]), r["sqrt3"])
        misses[reading.name] = [
            rid
            for rid, form in forms
            if not rounds_to_printed(
                S.evaluate_reading(form, (T_N,) * 3, reading), PUB[rid]["published"]
            )
        ]
    # the exact loads miss exactly the three Table C-5 entries and C-6's P5 ...
    assert misses["exact"] == ["C5_n2_Fy", "C5_n4_Fy", "C5_n9_Fy", "C6_conv_P5"]
    # ... and no reading tried does better
    assert min(len(m) for m in misses.values()) == 4
    assert all(m for m in misses.values())


def test_no_configured_c11_reading_reproduces_every_row(model):
    influence = L.influence_matrix(model)
    matched = {}
    for reading in LOADS_CFG["c11_readings"]:
        rows = []
        for case in LOADS_CFG["table_c11_cases"]:
            rid = f"C11_{case['row']}"
            combo = L.combination(
                {3: case["point3_signs"], 6: case["point6_signs"]}, reading["thrust_n"]
            )
            value = L.superposed_member_force(
                influence, case["member"], combo, reading["part_rule"], reading["part_digits"]
            )
            if reading["total_rule"] == "truncate":
                value = L.round_value(value, "truncate", 2)
            if rounds_to_printed(value, PUB[rid]["published"]):
                rows.append(case["row"])
        matched[reading["name"]] = rows
    assert matched["exact superposition"] == ["stick_min", "stick_max", "cross_max"]
    assert "cross_min" in matched["parts cut to 2 decimals"]
    assert max(len(rows) for rows in matched.values()) < len(LOADS_CFG["table_c11_cases"])
    assert np.all([len(rows) >= 1 for rows in matched.values()])


def sections(inertia_scale):
    from lss import femodal

    return {
        kind: femodal.Section.from_material(1.102e11, 1522.0, 0.36, area, inertia * inertia_scale)
        for kind, area, inertia in (
            ("stick", 7.72e-3, 4.019e-2),
            ("cross", 6.649e-5, 2.959e-5),
            ("diagonal", 8.710e-5, 5.120e-5),
        )
    }


RESTRAINTS = {7: (1, 2), 8: (1, 2), 9: (0, 2)}


def test_frame_tends_to_the_pin_jointed_truss_as_bending_stiffness_vanishes(model):
    """Rigid joints redistribute load through bending in proportion to EI/L^2 against EA: with
    the Table 5-2 inertias scaled by 1e-3 and 1e-6 the frame's axial forces approach the
    determinate truss's, the gap shrinking with the scale."""
    loads = L.external_loads(model, L.thrust_array(L.combination({6: (-1, 1, -1)}, T_N)), 0.0)
    truss, _ = L.stiffness_member_forces(model, loads, RESTRAINTS)
    gaps = [
        np.max(np.abs(L.frame_member_forces(model, loads, RESTRAINTS, sections(k)) - truss))
        for k in (1.0, 1e-3, 1e-6)
    ]
    assert gaps[0] > 0.1  # the thesis's own sections: far from the truss
    assert gaps[1] < gaps[0] / 10 and gaps[2] < gaps[1] / 10
    assert gaps[2] < 1e-4 * T_N


def test_frame_forces_are_linear_and_need_the_supports(model):
    loads = L.external_loads(model, L.thrust_array(L.combination({3: (-1, 1, -1)}, T_N)), 0.0)
    one = L.frame_member_forces(model, loads, RESTRAINTS, sections(1.0), "timoshenko")
    two = L.frame_member_forces(model, 2.0 * loads, RESTRAINTS, sections(1.0), "timoshenko")
    np.testing.assert_allclose(two, 2.0 * one, rtol=1e-10, atol=1e-12)
    with pytest.raises(SolverError, match="frame stiffness matrix is singular"):
        L.frame_member_forces(model, loads, {7: (1, 2)}, sections(1.0))
