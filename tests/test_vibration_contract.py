"""Closed forms, defaults and checks of lss.vibration by hand (what mutation testing found)."""

import math

import numpy as np
import pytest

from lss import femodal as fe
from lss import vibration as vib
from lss.errors import SolverError

E, NU = 7.0e10, 0.3


def test_member_section_by_hand():
    sec = vib.member_section(E, NU, 2.0e-3, 5.0e-6, 9.0, 3.0, 2.0)
    assert sec.youngs_modulus_pa == E
    assert sec.shear_modulus_pa == pytest.approx(E / 2.6, rel=1e-15)
    assert sec.area_m2 == 2.0e-3 and sec.inertia_m4 == 5.0e-6
    assert sec.mass_per_length_kg_per_m == 9.0
    assert sec.rotary_inertia_kg_m == pytest.approx(3.0 * 5.0e-6 / 2.0e-3, rel=1e-15)
    assert sec.shear_area_ratio_1 == 2.0


def test_string_needs_a_positive_tension():
    for tension in (0.0, -1.0):
        with pytest.raises(ValueError, match="a string needs a positive tension, got"):
            vib.string_frequencies_hz(tension, 1.0, 1.0, 2)
    # T = 0.5 N, m = 2 kg/m, l = 0.5 m: f_1 = sqrt(T/m) / 2l = 0.5 Hz
    np.testing.assert_allclose(vib.string_frequencies_hz(0.5, 2.0, 0.5, 2), [0.5, 1.0])


def test_tensioned_beam_with_nothing_to_restore_it_has_zero_frequency():
    np.testing.assert_array_equal(vib.tensioned_beam_frequencies_hz(0.0, 0.0, 1.0, 2.0, 2), 0.0)
    ei, length = 3.0, 2.0
    critical = -ei * (math.pi / length) ** 2
    with pytest.raises(SolverError, match="buckles under the axial force"):
        vib.tensioned_beam_frequencies_hz(ei, 1.01 * critical, 1.0, length, 1)


def test_timoshenko_frequency_is_the_lower_root_of_the_quartic():
    sec = vib.member_section(E, NU, 2.0e-3, 5.0e-4, 9.0, 6.0, 2.0)  # deep: shear matters
    length = 3.0
    got = vib.timoshenko_frequencies_hz(sec, length, 3)
    ei, m, j = E * 5.0e-4, 9.0, sec.rotary_inertia_kg_m
    gas = sec.shear_modulus_pa * 2.0e-3 / 2.0
    for r, f in zip(range(1, 4), got, strict=True):
        k = r * math.pi / length
        # j m / (G A_s) w^4 - (m + (j + EI m / (G A_s)) k^2) w^2 + EI k^4 = 0
        roots = np.roots([j * m / gas, -(m + (j + ei * m / gas) * k**2), ei * k**4])
        assert f == pytest.approx(math.sqrt(min(roots.real)) / (2 * math.pi), rel=1e-10)


def test_nine_joint_members_default_to_hinged_ends():
    sec = vib.member_section(E, NU, 2.0e-3, 5.0e-6, 9.0, 3.0, 2.0)
    sections = {"stick": sec, "cross": sec, "diagonal": sec}
    members = vib.nine_joint_members(sections, {"stick": 3})
    assert len(members) == 21
    assert all(m.pinned == (True, True) for m in members)
    assert {m.divisions for m in members if m.group == "stick"} == {3}
    rigid = vib.nine_joint_members(sections, {}, pinned=False, axial_forces_n={"cross": 5.0})
    assert all(m.pinned == (False, False) for m in rigid)
    assert {m.axial_force_n for m in rigid if m.group == "cross"} == {5.0}
    assert {m.axial_force_n for m in rigid if m.group != "cross"} == {0.0}
    model = vib.nine_joint_model(500.0, 577.35, sections, {"stick": 2})
    assert model.members == tuple(vib.nine_joint_members(sections, {"stick": 2}))
    assert model.n_joints == 9


def test_designed_model_refuses_cord_levels_outside_a_stick_half():
    sec = vib.member_section(E, NU, 2.0e-3, 5.0e-6, 9.0, 3.0, 2.0)
    sections = {"stick": sec, "cross": sec, "diagonal": sec, "tension": sec}
    for bad in (0.0, 1.0, -1.0, 1.5):
        with pytest.raises(ValueError, match="a cord level must lie strictly inside a stick half"):
            vib.designed_model(500.0, 577.35, sections, {}, (0.5, bad), 1.0e3)


def test_designed_model_at_rest_and_spinning():
    """At rest: 21 - 3 + 3 * 4 stick pieces (two cord levels cut each stick half in two), no
    cords; spinning: 6 tension-only cords, and every cross member and cord carries the tension.
    The stick pieces are hinged at the nine main joints only."""
    sec = vib.member_section(E, NU, 2.0e-3, 5.0e-6, 9.0, 3.0, 2.0)
    sections = {"stick": sec, "cross": sec, "diagonal": sec, "tension": sec}
    rest = vib.designed_model(500.0, 577.35, sections, {}, (0.5, -0.5), 1.0e3)
    assert rest.n_joints == 9 + 6
    assert rest.groups.count("stick") == 12 and "tension" not in rest.groups
    assert all(m.axial_force_n == 0.0 for m in rest.members)
    assert rest.assembled.coriolis is None
    pieces = [m for m in rest.members if m.group == "stick"]
    for m in pieces:
        assert m.pinned == (m.i < 9, m.j < 9)
        zi, zj = rest.assembled.node_xyz[m.i][2], rest.assembled.node_xyz[m.j][2]
        assert zi > zj and abs(zi - zj) == pytest.approx(250.0)  # from upper to lower
    spinning = vib.designed_model(
        500.0, 577.35, sections, {}, (0.5, -0.5), 1.0e3, spin_rate_rad_s=0.02, spin_terms=True
    )
    cords = [m for m in spinning.members if m.group == "tension"]
    assert len(cords) == 6 and all(m.kind == "bar" and m.axial_force_n == 1.0e3 for m in cords)
    pairs = {tuple(sorted((m.i, m.j))) for m in cords}
    assert len(pairs) == 6  # each ring closes over three distinct sides
    cross = [m for m in spinning.members if m.group == "cross"]
    assert all(m.axial_force_n == 1.0e3 for m in cross)
    assert spinning.assembled.coriolis is not None


def test_solve_rotating_passes_everything_on():
    sec = vib.member_section(E, NU, 2.0e-3, 5.0e-6, 9.0, 3.0, 2.0)
    a, b = np.array([600.0, 0.0, 0.0]), np.array([600.0, 40.0, 0.0])
    rest, spinning = vib.member_in_spinning_frame(sec, a, b, 6, 2.0e3, 0.02, 4)
    joints = np.array([a, b])
    member = fe.Member(0, 1, sec, divisions=6, pinned=(True, True), axial_force_n=2.0e3)
    asm = fe.assemble(joints, [member], translations_only=True, spin_terms=True)
    fixed = list(asm.node_dofs[0]) + list(asm.node_dofs[1])
    direct = fe.solve_rotating_modes(asm, 0.02, "m", count=4, fixed_dofs=fixed)
    np.testing.assert_allclose(spinning, direct.frequencies_hz, rtol=1e-10)
    assert len(rest) == 4
    # a string-like member: the lowest lateral frequency at rest is the tensioned beam's
    exact = vib.tensioned_beam_frequencies_hz(E * 5.0e-6, 2.0e3, 9.0, 40.0, 1)[0]
    assert rest[0] == pytest.approx(exact, rel=1e-4)
    # the structure-level wrappers hand the model, rate and count on
    model = vib.StructureModel(asm, (member,), ("cross",), 2)
    wrapped = vib.solve_rotating(model, 0.02, "m1", count=3)
    plain = fe.solve_rotating_modes(asm, 0.02, "m1", count=3)
    np.testing.assert_allclose(wrapped.frequencies_hz, plain.frequencies_hz, rtol=1e-12)
    unloaded = fe.Member(0, 1, sec, divisions=6, pinned=(True, True))
    asm0 = fe.assemble(joints, [unloaded], translations_only=True)
    model0 = vib.StructureModel(asm0, (unloaded,), ("cross",), 2)
    got = vib.solve(model0, "m0", count=9).frequencies_hz
    assert len(got) == 9
    np.testing.assert_allclose(got, fe.solve_modes(asm0, count=9).frequencies_hz, rtol=1e-12)


def test_simply_supported_beam_fe_defaults():
    sec = vib.member_section(E, NU, 2.0e-3, 5.0e-6, 9.0, 0.0 + 1e-9, 2.0)
    got = vib.simply_supported_beam_fe(sec, 10.0, 16)
    assert len(got) == 4
    exact = vib.beam_frequencies_hz(E * 5.0e-6, 9.0, 10.0, 4)
    np.testing.assert_allclose(got, np.repeat(exact[:2], 2), rtol=1e-3)
    lumped = vib.simply_supported_beam_fe(sec, 10.0, 16, mass="lumped", count=2)
    assert lumped[0] == pytest.approx(exact[0], rel=1e-2)


def test_thin_tube_properties_against_the_exact_annulus():
    """A = pi H t and I = A H^2 / 8 are the annulus of mean diameter H to first order in t/H:
    the exact I = pi H t (H^2 + t^2) / 8, so the relative gap is (t/H)^2."""
    h, t = 6.452, 3.81e-4
    area, inertia = vib.thin_tube_properties(h, t)
    outer, inner = h + t, h - t
    assert area == pytest.approx(math.pi * (outer**2 - inner**2) / 4, rel=1e-14)
    exact_i = math.pi * h * t * (h**2 + t**2) / 8  # (outer^4 - inner^4) / 64, expanded
    # the fourth powers cancel to t/H = 6e-5: 1e-9 is what double precision leaves of them
    assert math.pi * (outer**4 - inner**4) / 64 == pytest.approx(exact_i, rel=1e-9)
    assert inertia == pytest.approx(exact_i * h**2 / (h**2 + t**2), rel=1e-14)
    with pytest.raises(ValueError, match="positive diameter and wall"):
        vib.thin_tube_properties(h, 0.0)


def test_truss_section_candidates_by_a_second_method():
    """Three longerons at the corners of an equilateral triangle of side H, summed point by
    point (parallel axes about both centroidal axes); the diagonals' volume rod by rod."""
    col = vib.TrussColumn(2.6e-3, 1.6, 0.7e-3, 1000.0, 30.0, 1000.0, 150.0)
    areas, inertias = vib.truss_section_candidates(col, 1500.0, 0.15)
    a_l = math.pi * col.longeron_radius_m**2
    corners = [(0.0, 1.6 / math.sqrt(3.0)), (0.8, -0.8 / math.sqrt(3.0))]
    corners.append((-0.8, corners[1][1]))
    for axis in (0, 1):
        assert sum(a_l * p[axis] ** 2 for p in corners) == pytest.approx(
            inertias["longerons, Eq 4.4"], rel=1e-12
        )
    assert areas["longerons"] == pytest.approx(3 * a_l, rel=1e-15)
    rod = math.pi * 0.7e-3**2 * (1000.0 / 1000.0) / math.sin(math.radians(30.0))
    volume = 3 * a_l * 1000.0 + 6 * 1000.0 * rod
    assert areas["longerons and smeared diagonals"] == pytest.approx(volume / 1000.0, rel=1e-12)
    assert areas["printed mass"] == pytest.approx(150.0 / (1500.0 * 1000.0), rel=1e-15)
    assert areas["printed mass"] / areas["printed mass without joints"] == pytest.approx(1.15)
    own = inertias["longerons with their own inertia"] - inertias["longerons, Eq 4.4"]
    assert own == pytest.approx(3 * math.pi * col.longeron_radius_m**4 / 4, rel=1e-9, abs=0.0)
    assert inertias["printed mass, at the longerons"] == pytest.approx(
        areas["printed mass"] * 1.6**2 / 6, rel=1e-15
    )
