"""Vibration stage: member formulas, the FE modal solver, the thesis's models (seed 000 ch. 5)."""

import itertools
import math

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from lss import femodal as fe
from lss import vibration as vib
from lss.errors import SolverError
from lss.loads import CROSS, DIAGONAL, STICK
from pipeline import scoring
from tests.published import published, value
from tests.workflow_util import ROOT

CFG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["vibration"]
E, RHO, NU, KAPPA = (
    CFG["youngs_modulus_pa"],
    CFG["density_kg_per_m3"],
    CFG["poissons_ratio_1"],
    CFG["shear_area_ratio_1"],
)


def pub(key):
    return value("vibration", key)


def table_sections(table):
    props = {
        k: (CFG[f"table_{table}_{k}_area_m2"], CFG[f"table_{table}_{k}_inertia_m4"])
        for k in (STICK, CROSS, DIAGONAL)
    }
    return vib.thesis_sections(props, E, RHO, NU, KAPPA)


def tube_section():
    return fe.Section.from_material(
        E, RHO, NU, CFG["tube_test_area_m2"], CFG["tube_test_inertia_m4"], KAPPA
    )


def nine(table, **kw):
    return vib.nine_joint_model(
        CFG["thesis_half_stick_length_m"], CFG["thesis_circumradius_m"], table_sections(table), **kw
    )


# ------------------------------------------------------------------ conventional analysis


def test_beam_harmonics_scale_with_r_squared():
    f = vib.beam_frequencies_hz(3.0e6, 0.15, 1000.0, 5)
    assert np.allclose(f / f[0], np.arange(1, 6) ** 2)


def test_mode_shape_is_mass_normalised():
    m, length = 0.15, 1000.0
    x = np.linspace(0.0, length, 20001)
    for r in (1, 2, 5):
        y = vib.beam_mode_shape(m, length, r, x)
        assert np.trapezoid(m * y * y, x) == pytest.approx(1.0, rel=1e-6)


def test_tensioned_beam_contains_both_limits():
    ei, t, m, length = 3.2e6, 367.7, 0.147, 1000.0
    beam = vib.beam_frequencies_hz(ei, m, length, 4)
    string = vib.string_frequencies_hz(t, m, length, 4)
    both = vib.tensioned_beam_frequencies_hz(ei, t, m, length, 4)
    assert np.allclose(vib.tensioned_beam_frequencies_hz(ei, 0.0, m, length, 4), beam)
    assert np.allclose(both**2, beam**2 + string**2)
    with pytest.raises(SolverError):
        vib.tensioned_beam_frequencies_hz(ei, -10 * math.pi**2 * ei / length**2, m, length, 1)


@settings(max_examples=25, deadline=None)
@given(
    ei=st.floats(1e3, 1e10),
    m=st.floats(1e-3, 50.0),
    length=st.floats(10.0, 2000.0),
    scale=st.floats(1.1, 4.0),
)
def test_eq51_scaling(ei, m, length, scale):
    f = vib.beam_frequencies_hz(ei, m, length, 1)[0]
    assert vib.beam_frequencies_hz(ei, m, scale * length, 1)[0] == pytest.approx(f / scale**2)
    assert vib.beam_frequencies_hz(scale * ei, m, length, 1)[0] == pytest.approx(
        f * math.sqrt(scale)
    )


def test_timoshenko_tends_to_euler_bernoulli():
    slender = fe.Section.from_material(E, RHO, NU, 0.0077, 1.0e-6, KAPPA)
    eb = vib.beam_frequencies_hz(
        slender.bending_stiffness_n_m2, slender.mass_per_length_kg_per_m, 250.0, 3
    )
    assert np.allclose(vib.timoshenko_frequencies_hz(slender, 250.0, 3), eb, rtol=1e-5)
    tube = tube_section()
    assert (
        vib.timoshenko_frequencies_hz(tube, 250.0, 1)[0]
        < vib.beam_frequencies_hz(
            tube.bending_stiffness_n_m2, tube.mass_per_length_kg_per_m, 250.0, 1
        )[0]
    )


def test_table_5_1_from_the_thesis_chapter_4_designs():
    """The thesis's printed chapter 4 members (sec. 4.4.2, 4.4.3) give Table 5-1's first row."""
    r_c, h_c, m_c = 2.622e-3, 1.634, 146.6  # sec. 4.4.2
    r_d, h_d, m_d = 2.951e-3, 1.844, 207.8  # sec. 4.4.3
    i_c = math.pi * r_c**2 * h_c**2 / 2  # three longerons: I = A_l H^2 / 2
    i_d = math.pi * r_d**2 * h_d**2 / 2
    diag = math.hypot(1000.0, 500.0)
    f_c = vib.beam_frequencies_hz(E * i_c, m_c / 1000.0, 1000.0, 1)[0]
    f_d = vib.beam_frequencies_hz(E * i_d, m_d / diag, diag, 1)[0]
    assert round(f_c, 5) == pub("t51_cross_f1")
    assert round(f_d, 5) == pub("t51_diagonal_f1")
    t = 367.7  # sec. 5.1
    cord = vib.string_frequencies_hz(t, CFG["thesis_cord_mass_kg"] / 1000.0, 1000.0, 5)
    for r in range(1, 6):
        assert cord[r - 1] == pytest.approx(pub(f"t51_tension_f{r}"), rel=1e-5)
    assert vib.string_frequencies_hz(t, m_c / 1000.0, 1000.0, 1)[0] == pytest.approx(
        pub("s51_cross_string_f1"), rel=0.02
    )


def test_calculated_omega_1_rows_of_tables_5_2_and_5_4():
    lengths = vib.thesis_member_lengths(500.0, CFG["thesis_circumradius_m"])
    lengths[STICK] = CFG["thesis_stick_span_m"]
    for table in ("5_2", "5_4"):
        for k, sec in table_sections(table).items():
            f = vib.beam_frequencies_hz(
                sec.bending_stiffness_n_m2, sec.mass_per_length_kg_per_m, lengths[k], 1
            )[0]
            printed = published("vibration")[f"t{table.replace('_', '')}_{k}_w1"]["published"]
            assert f"{f:.{len(printed.split('.')[1])}f}" == printed


# ------------------------------------------------------------------ the FE solver


def test_tube_test_timoshenko_fe_reproduces_0487():
    tube = tube_section()
    fe_tim = vib.simply_supported_beam_fe(tube, 250.0, 25, "timoshenko", "consistent")[0]
    exact = vib.timoshenko_frequencies_hz(tube, 250.0, 1)[0]
    assert fe_tim == pytest.approx(exact, rel=2e-5)
    assert round(fe_tim, 3) == pub("s52_tube_fe")
    eb = vib.beam_frequencies_hz(
        tube.bending_stiffness_n_m2, tube.mass_per_length_kg_per_m, 250.0, 1
    )[0]
    assert round(eb, 3) != pub("s52_tube_conventional")  # the ledger's finding


def test_consistent_fe_converges_from_above_to_eq_51():
    sec = fe.Section.from_material(E, RHO, NU, 1e-4, 3e-5, KAPPA)
    exact = vib.beam_frequencies_hz(
        sec.bending_stiffness_n_m2, sec.mass_per_length_kg_per_m, 1000.0, 3
    )
    errors = []
    for n in (4, 8, 16):
        f = vib.simply_supported_beam_fe(
            sec, 1000.0, n, "euler_bernoulli", "consistent_no_rotary", count=6
        )
        errors.append(f[4] / exact[2] - 1)  # bending modes come in pairs (two planes)
    assert all(e > 0 for e in errors)
    assert errors[2] < errors[1] < errors[0] and errors[2] < 1e-3


def test_geometric_stiffness_matches_the_tensioned_beam():
    sec = fe.Section.from_material(E, RHO, NU, 7.7e-5, 3e-5, KAPPA)
    t = 367.7
    joints = np.array([[0.0, 0.0, 0.0], [1000.0, 0.0, 0.0]])
    member = fe.Member(0, 1, sec, divisions=16, axial_force_n=t)
    asm = fe.assemble(joints, [member], mass="consistent_no_rotary")
    fixed = list(asm.node_dofs[0]) + list(asm.node_dofs[1])
    f = fe.solve_modes(asm, fixed_dofs=fixed).frequencies_hz
    exact = vib.tensioned_beam_frequencies_hz(
        sec.bending_stiffness_n_m2, t, sec.mass_per_length_kg_per_m, 1000.0, 2
    )
    assert f[0] == pytest.approx(exact[0], rel=1e-3)
    assert f[1] == pytest.approx(exact[0], rel=1e-3)  # the other bending plane
    assert f[2] == pytest.approx(exact[1], rel=2e-3)


def test_tensioned_bar_chain_is_a_string():
    sec = fe.Section.from_material(E, 1440.0, NU, 7.85e-7, 4.9e-14, KAPPA)
    joints = np.array([[0.0, 0.0, 0.0], [0.0, 1000.0, 0.0]])
    member = fe.Member(0, 1, sec, divisions=40, kind="bar", axial_force_n=367.7)
    asm = fe.assemble(joints, [member])
    fixed = list(asm.node_dofs[0]) + list(asm.node_dofs[1])
    f = fe.solve_modes(asm, fixed_dofs=fixed).frequencies_hz
    exact = vib.string_frequencies_hz(367.7, sec.mass_per_length_kg_per_m, 1000.0, 1)[0]
    assert f[0] == pytest.approx(exact, rel=1e-3)


def test_compression_beyond_buckling_raises():
    sec = fe.Section.from_material(E, RHO, NU, 7.7e-5, 3e-5, KAPPA)
    euler = math.pi**2 * sec.bending_stiffness_n_m2 / 1000.0**2
    joints = np.array([[0.0, 0.0, 0.0], [1000.0, 0.0, 0.0]])
    member = fe.Member(0, 1, sec, divisions=8, axial_force_n=-1.5 * euler)
    asm = fe.assemble(joints, [member])
    fixed = list(asm.node_dofs[0]) + list(asm.node_dofs[1])
    with pytest.raises(SolverError, match="negative eigenvalue"):
        fe.solve_modes(asm, "compressed member", fixed_dofs=fixed)


def test_free_rigid_frame_has_six_rigid_body_modes():
    model = nine("5_2", pinned=False, translations_only=False)
    modes = vib.solve(model, "rigid frame")
    # counted, not measured: six zero eigenvalues (round-off of the largest), then elastic ones
    assert vib.rigid_body_count(modes) == 6
    assert np.all(modes.frequencies_hz[:6] == 0.0)
    assert modes.frequencies_hz[6] > 1e-4


def test_bad_inputs_are_refused():
    sec = tube_section()
    with pytest.raises(ValueError):
        fe.Member(0, 0, sec)
    with pytest.raises(ValueError):
        fe.Member(0, 1, sec, kind="cable")
    with pytest.raises(ValueError):
        fe.local_mass(sec, 1.0, "beam", "euler_bernoulli", "diagonalised")
    with pytest.raises(ValueError):
        sec.shear_parameter(1.0, "reissner")


# ------------------------------------------------------------------ the thesis's models


def test_27_dof_model_shape_and_rigid_body_modes():
    model = nine("5_2")
    assert model.dof == 27
    modes = vib.solve(model, "27-DOF")
    f = modes.frequencies_hz
    # a statically determinate free truss: six rigid-body modes, counted (their eigenvalues are
    # round-off, zero within vib.RIGID_BODY_EIGENVALUE_SHARE of the largest), 21 elastic ones
    assert vib.rigid_body_count(modes) == 6
    assert np.all(f[6:] > 0.0)
    # Three-fold symmetry: Table 5-3's degenerate pairs are degenerate here too.
    pairs = [(9, 10), (11, 12), (13, 14), (15, 16), (18, 19), (23, 24), (25, 26)]
    printed = [pub(f"t53_mode{n:02d}") for n in range(7, 28)]
    assert sum(printed[a - 7] == printed[b - 7] for a, b in pairs) == len(pairs)
    ours = f[6:]
    # degenerate: equal to the frequencies' precision on any machine (condition times eps)
    close = [b / a - 1 < vib.FREQUENCY_PRECISION for a, b in itertools.pairwise(ours)]
    assert sum(close) == len(pairs)


def test_27_dof_stick_axial_modes_of_table_5_3_do_not_depend_on_the_beam_theory():
    """Modes 22-27 stretch the sticks: with the thesis's mass, Euler-Bernoulli members give them
    to the five printed digits as Timoshenko members do, while the bending modes need the shear
    flexibility (mode 8 misses with Euler-Bernoulli). The design's condensed consistent mass,
    whose rotational inertia couples into the stretching, misses every one of them."""
    for theory in fe.THEORIES:
        f = vib.solve(nine("5_2", theory=theory, single_element_mass=THESIS_MASS), theory)
        for n in range(22, 28):
            assert scoring.rounds_to_printed(f.frequencies_hz[n - 1], printed(f"t53_mode{n:02d}"))
    euler = vib.solve(nine("5_2", single_element_mass=THESIS_MASS), "27").frequencies_hz
    assert not scoring.rounds_to_printed(euler[7], printed("t53_mode08"))
    design = vib.solve(nine("5_2"), "27-DOF").frequencies_hz
    for n in range(22, 28):
        assert not scoring.rounds_to_printed(design[n - 1], printed(f"t53_mode{n:02d}"))


def test_162_dof_model_with_four_elements_per_member():
    model = nine("5_4", divisions={CROSS: 4, DIAGONAL: 4})
    assert model.dof == 162
    modes = vib.solve(model, "162-DOF")
    info = vib.classify(model, modes, CFG["structural_share_1"])
    first_structural = next(i.number for i in info if i.structural)
    assert first_structural == 97
    firsts = vib.first_modes_of(info, DIAGONAL, CFG["harmonic_gap_1"])
    assert [m.number for m in firsts[:3]] == [7, 37, 67]
    assert [m.number for m in vib.first_modes_of(info, CROSS, CFG["harmonic_gap_1"])[:3]] == [
        19,
        49,
        79,
    ]
    # Consistent-mass elements bound each member mode from above, and more tightly the finer the
    # member (the continuous member's modes, n^2 times its first, lie below): the printed member
    # modes lie above the four-element model's and, where the three-element model has the
    # mode at the same number, below that one's. They are not the four-element model's values
    # (which the explained rows of Table 5-5 record), but they sit within one refinement of it.
    three = vib.solve(nine("5_4", divisions={CROSS: 3, DIAGONAL: 3}), "117-DOF").frequencies_hz
    lengths = vib.thesis_member_lengths(500.0, CFG["thesis_circumradius_m"])
    for n, group, harmonic in (
        (7, DIAGONAL, 1),
        (19, CROSS, 1),
        (39, DIAGONAL, 2),
        (49, CROSS, 2),
        (67, DIAGONAL, 3),
    ):
        sec = table_sections("5_4")[group]
        exact = vib.beam_frequencies_hz(
            sec.bending_stiffness_n_m2, sec.mass_per_length_kg_per_m, lengths[group], harmonic
        )[-1]
        four = modes.frequencies_hz[n - 1]
        assert exact < four < pub(f"t55_fea_mode{n:02d}")
        if harmonic < 3:
            assert pub(f"t55_fea_mode{n:02d}") < three[n - 1]


THESIS_MASS = CFG["thesis_single_element_mass"]


def printed(key):
    return published("vibration")[key]["published"]


def test_thesis_mass_reproduces_table_5_3_to_the_printed_digits():
    """Single-element hinged members with the cubic beam's consistent mass, rotations deleted:
    every elastic mode of Table 5-3 to its five printed digits (half a unit of the last digit
    is 4e-5 of the smallest); the condensed consistent mass is 3.7 to 16 % higher."""
    thesis = vib.solve(nine("5_2", theory="timoshenko", single_element_mass=THESIS_MASS), "27")
    consistent = vib.solve(nine("5_2", theory="timoshenko"), "27-DOF").frequencies_hz
    f = thesis.frequencies_hz
    for n in range(7, 28):
        assert scoring.rounds_to_printed(f[n - 1], printed(f"t53_mode{n:02d}"))
    raised = consistent[6:21] / f[6:21] - 1
    assert 0.03 < raised.min() and raised.max() < 0.17  # the gap the old ledger recorded


def test_thesis_mass_on_the_sticks_gives_the_structural_modes_of_table_5_5():
    """The 162-DOF model with its single-element sticks at the thesis's mass: modes 97-99
    within 0.1 %, the size of the subdivided members' formulation (their own modes differ from
    the printed ones by up to 0.36 %); the member modes do not depend on the sticks' mass."""
    div = {CROSS: 4, DIAGONAL: 4}
    f = vib.solve(nine("5_4", divisions=div, single_element_mass=THESIS_MASS), "162").frequencies_hz
    g = vib.solve(nine("5_4", divisions=div), "162-DOF").frequencies_hz
    for n in (97, 98, 99):
        assert f[n - 1] == pytest.approx(pub(f"t55_fea_mode{n:02d}"), rel=1e-3)
        assert g[n - 1] / f[n - 1] - 1 > 0.05
    for n in (7, 19, 39, 49, 67):
        assert f[n - 1] == pytest.approx(g[n - 1], rel=1e-4)


def test_predicted_column_as_the_thesis_filled_it():
    """Its rows for modes 97-99 are the 27-DOF modes named in the config; mode 67's is the rule
    with the decimal point shifted as configured."""
    f = vib.solve(nine("5_2", theory="timoshenko", single_element_mass=THESIS_MASS), "27")
    for n, m in zip(CFG["table_5_5_modes_1"], CFG["table_5_5_predicted_27dof_mode_1"], strict=True):
        if m:
            assert scoring.rounds_to_printed(
                f.frequencies_hz[m - 1], printed(f"t55_predicted_mode{n:02d}")
            )
    lengths = vib.thesis_member_lengths(500.0, CFG["thesis_circumradius_m"])
    sec = table_sections("5_4")[DIAGONAL]
    w_d = vib.beam_frequencies_hz(
        sec.bending_stiffness_n_m2, sec.mass_per_length_kg_per_m, lengths[DIAGONAL], 1
    )[0]
    k = CFG["table_5_5_modes_1"].index(67)
    shifted = vib.harmonic_rule_hz(w_d, 9) * 10.0 ** CFG["table_5_5_predicted_decimal_shift_1"][k]
    assert scoring.rounds_to_printed(shifted, printed("t55_predicted_mode67"))


def test_no_formulation_of_the_subdivided_members_gives_the_member_modes():
    """The search behind the explained rows of Table 5-5: no mass matrix or beam theory of the
    subdivided members reproduces a printed member mode, and each printed value lies inside the
    range the variants span (what the stage requires before it names the ledger entry)."""
    div = {CROSS: 4, DIAGONAL: 4}
    found = []
    for mass in fe.MASS_KINDS:
        for theory in fe.THEORIES:
            m = nine(
                "5_4", divisions=div, mass=mass, theory=theory, single_element_mass=THESIS_MASS
            )
            found.append(vib.solve(m, f"{mass}/{theory}").frequencies_hz)
    for n in (7, 19, 39, 49, 67, 97, 98, 99):
        values = [f[n - 1] for f in found]
        key = f"t55_fea_mode{n:02d}"
        assert not any(scoring.rounds_to_printed(v, printed(key)) for v in values)
        assert min(values) < pub(key) < max(values)


def test_element_properties_from_the_printed_chapter_4_designs():
    """The stick's entries of Tables 5-2 and 5-4 are sec. 4.2's printed tube by the thin-wall
    formulas; no candidate rollup of the printed truss columns gives a cross or diagonal entry,
    though each printed entry lies between the candidates (what the stage requires before it
    names the ledger entry)."""
    members = published("members")
    area, inertia = vib.thin_tube_properties(value("sizing", "s42_tube_H"), 3.81e-4)
    for table in ("52", "54"):
        assert scoring.rounds_to_printed(area, printed(f"t{table}_stick_area"))
        assert scoring.rounds_to_printed(inertia, printed(f"t{table}_stick_inertia"))
    for k, sec in ((CROSS, "s442"), (DIAGONAL, "s443")):
        column = vib.TrussColumn(
            members[f"{sec}_rl_{k}"]["value"] * 1e-3,
            members[f"{sec}_H_{k}"]["value"],
            members[f"{sec}_rd_{k}"]["value"] * 1e-3,
            members[f"{sec}_bays_{k}"]["value"],
            members[f"{sec}_phi_{k}"]["value"],
            members[f"{sec}_length_{k}"]["value"],
            members[f"{sec}_mass_{k}"]["value"],
        )
        areas, inertias = vib.truss_section_candidates(column, RHO, 0.15)
        for table in ("52", "54"):
            for q, found in (("area", areas), ("inertia", inertias)):
                key = f"t{table}_{k}_{q}"
                assert not any(scoring.rounds_to_printed(v, printed(key)) for v in found.values())
                assert min(found.values()) < pub(key) < max(found.values())


def test_cut_to_decimals_and_the_tube_test():
    assert vib.cut_to_decimals(0.48795, 3) == 0.487
    assert vib.cut_to_decimals(0.4999999, 3) == 0.499
    assert vib.cut_to_decimals(-1.2349, 2) == -1.23  # towards zero
    assert vib.cut_to_decimals(0.3, 1) == 0.3  # 0.3 is 0.29999... in binary; repr is cut
    stick = table_sections("5_2")[STICK]
    w1 = vib.beam_frequencies_hz(
        stick.bending_stiffness_n_m2, stick.mass_per_length_kg_per_m, CFG["thesis_stick_span_m"], 1
    )[0]
    digits = CFG["tube_test_quoted_decimals_1"]
    assert vib.cut_to_decimals(w1, digits) == pub("s52_tube_conventional")
    assert round(w1, digits) != pub("s52_tube_conventional")  # rounding would not give it


def test_twelve_elements_reduced_to_every_third_node_are_the_four_element_model():
    """Guyan reduction to every third node of a 12-element hinged member: the static shapes
    between masters are one element's cubics, so stiffness and mass are exactly the 4-element
    model's (the tolerance covers the eigensolver's round-off over the spectrum)."""
    four = nine("5_4", divisions={CROSS: 4, DIAGONAL: 4})
    twelve = nine("5_4", divisions={CROSS: 12, DIAGONAL: 12}, master_every=3)
    assert twelve.dof == four.dof == 162
    f4 = vib.solve(four, "4").frequencies_hz
    f12 = vib.solve(twelve, "12/3").frequencies_hz
    np.testing.assert_allclose(f12[6:], f4[6:], rtol=1e-8)


def test_twelve_elements_cannot_give_162_dof():
    """Three translations at each of the nine joints and at the eleven interior nodes of each
    of the 15 subdivided members: 522 DOF, not the thesis's 162 (which four elements give)."""
    model = nine("5_4", divisions={CROSS: 12, DIAGONAL: 12})
    subdivided = sum(g in (CROSS, DIAGONAL) for g in model.groups)
    assert subdivided == 15 and len(model.groups) == 21
    assert model.dof == 3 * (9 + 11 * subdivided) == 522
    four = nine("5_4", divisions={CROSS: 4, DIAGONAL: 4})
    assert four.dof == 3 * (9 + 3 * subdivided) == 162


def test_guyan_reduction_is_close_for_member_fundamentals():
    reduced = vib.solve(nine("5_4", divisions={CROSS: 4, DIAGONAL: 4}), "3-DOF")
    full = vib.solve(
        nine("5_4", divisions={CROSS: 4, DIAGONAL: 4}, translations_only=False), "6-DOF"
    )
    assert reduced.frequencies_hz[6] == pytest.approx(full.frequencies_hz[6], rel=1e-4)
    assert reduced.frequencies_hz[6] >= full.frequencies_hz[6]  # Guyan bounds from above


def test_predicted_column_rule():
    lengths = vib.thesis_member_lengths(500.0, CFG["thesis_circumradius_m"])
    sec = table_sections("5_4")
    w_d = vib.beam_frequencies_hz(
        sec[DIAGONAL].bending_stiffness_n_m2,
        sec[DIAGONAL].mass_per_length_kg_per_m,
        lengths[DIAGONAL],
        1,
    )[0]
    assert round(vib.harmonic_rule_hz(w_d, 4), 5) == pub("t55_predicted_mode39")
    # The printed third-harmonic prediction is ten times the rule (ledger vibration-predicted).
    assert vib.harmonic_rule_hz(w_d, 9) * 10 == pytest.approx(pub("t55_predicted_mode67"), rel=1e-3)


def test_spin_tension_stiffens_the_designed_cross_members():
    sec = {
        STICK: fe.Section.from_material(E, RHO, NU, 7.72e-3, 4.02e-2, KAPPA, 0.82),
        CROSS: fe.Section.from_material(E, RHO, NU, 6.5e-5, 2.9e-5, KAPPA, 0.05),
        DIAGONAL: fe.Section.from_material(E, RHO, NU, 8.3e-5, 4.7e-5, KAPPA, 0.06),
        vib.TENSION: fe.Section.from_material(1.12e11, 1440.0, NU, 7.85e-7, 4.9e-14, KAPPA),
    }
    div = {CROSS: 4, DIAGONAL: 4, vib.TENSION: 4}
    args = (500.0, 577.35, sec, div, (0.5, -0.5), 367.7)
    rest = vib.designed_model(*args)
    spin = vib.designed_model(*args, spin_rate_rad_s=0.0209)
    assert spin.dof > rest.dof  # the cords join in only when tensioned
    f_rest = vib.solve(rest, "rest", 120)
    f_spin = vib.solve(spin, "spin", 120)
    c_rest = vib.first_modes_of(vib.classify(rest, f_rest, 0.5), CROSS, 0.05)[0].frequency_hz
    c_spin = vib.first_modes_of(vib.classify(spin, f_spin, 0.5), CROSS, 0.05)[0].frequency_hz
    m = sec[CROSS].mass_per_length_kg_per_m
    ei = sec[CROSS].bending_stiffness_n_m2
    assert c_spin > 2 * c_rest
    exact = vib.tensioned_beam_frequencies_hz(ei, 367.7, m, 1000.0, 1)[0]
    assert c_spin == pytest.approx(exact, rel=0.02)


def test_members_in_the_spinning_frame():
    cord = fe.Section.from_material(1.12e11, 1440.0, NU, 7.85e-7, 4.9e-14, KAPPA)
    a, b = np.array([0.0, 0.0, 0.0]), np.array([1000.0, 0.0, 0.0])
    t, spin = 367.7, 0.02
    rest, spinning = vib.member_in_spinning_frame(cord, a, b, 24, t, spin, 2, kind="bar")
    # Without spin the rotating-frame solver returns the ordinary modes.
    _, still = vib.member_in_spinning_frame(cord, a, b, 24, t, 0.0, 2, kind="bar")
    assert np.allclose(still, rest, rtol=vib.FREQUENCY_PRECISION, atol=0.0)
    # A string across the spin axis: the in-plane motion softens by Omega^2 (its axial
    # stretching, which Coriolis couples it to, is stiff), the out-of-plane motion is unchanged.
    f_inplane = math.sqrt(rest[0] ** 2 - (spin / (2 * math.pi)) ** 2)
    assert spinning[0] == pytest.approx(f_inplane, rel=1e-3)
    assert spinning[1] == pytest.approx(rest[1], rel=vib.FREQUENCY_PRECISION)
    # A member along the spin axis whirls: the pair splits by about +-Omega.
    beam = table_sections("5_4")[DIAGONAL]
    top = np.array([0.0, 0.0, 1000.0])
    rest_v, spin_v = vib.member_in_spinning_frame(beam, a, top, 12, 0.0, spin, 2)
    f0, fs = rest_v[0], spin / (2 * math.pi)
    assert spin_v[0] == pytest.approx(f0 - fs, rel=0.05)
    assert spin_v[1] == pytest.approx(f0 + fs, rel=0.05)


def test_spin_terms_reduce_to_the_translational_mass():
    sec = table_sections("5_4")[CROSS]
    rot = np.eye(3)
    g, c = fe.local_spin_matrices(sec, 250.0, "beam", rot)
    m = fe.local_mass(sec, 250.0, "beam", "euler_bernoulli", "consistent_no_rotary")
    plane = [0, 1, 6, 7]  # u and v of both ends: the x-y plane of an element along x
    assert np.allclose(c[np.ix_(plane, plane)], m[np.ix_(plane, plane)])
    assert np.allclose(g, -g.T)
