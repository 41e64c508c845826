"""Element matrices and assembly of lss.femodal against closed forms and rigid-body invariants
(what mutation testing found untested): a stiffness matrix has no energy in a rigid motion, a
mass matrix gives the rigid body's mass and inertia, one element's static deflection is exact.
"""

import math

import numpy as np
import pytest

from lss import femodal as fe
from lss.errors import SolverError

E, G = 7.0e10, 2.6e10
SEC = fe.Section(E, G, 3.0e-3, 2.0e-6, 12.0, 0.5, shear_area_ratio_1=2.0)
L = 2.5


def rigid_motion(length, translation=(0.0, 0.0, 0.0), rotation=(0.0, 0.0, 0.0), centre=0.0):
    """12-DOF local vector of a rigid motion of an element along x: u = t + theta x (r - c)."""
    t, th = np.asarray(translation, float), np.asarray(rotation, float)
    out = np.zeros(12)
    for node, x in ((0, 0.0), (1, length)):
        r = np.array([x - centre, 0.0, 0.0])
        out[6 * node : 6 * node + 3] = t + np.cross(th, r)
        out[6 * node + 3 : 6 * node + 6] = th
    return out


RIGID = [rigid_motion(L, translation=e) for e in np.eye(3)] + [
    rigid_motion(L, rotation=e, centre=0.3) for e in np.eye(3)
]


# ------------------------------------------------------------------ stiffness
@pytest.mark.parametrize("theory", fe.THEORIES)
@pytest.mark.parametrize("kind", fe.ELEMENT_KINDS)
def test_stiffness_has_no_energy_in_rigid_motions(theory, kind):
    k = fe.local_stiffness(SEC, L, kind, theory)
    assert np.allclose(k, k.T, rtol=0, atol=1e-6 * np.abs(k).max())
    for motion in RIGID:
        if kind == "bar" and np.any(motion[3:6]):
            motion = motion.copy()
            motion[[3, 4, 5, 9, 10, 11]] = 0.0  # a bar has no rotations
            if not np.allclose(motion[[1, 2]], motion[[7, 8]]):
                continue  # a bar's rigid rotation moves its ends apart laterally only
        assert np.allclose(k @ motion, 0.0, atol=1e-9 * np.abs(k).max())


@pytest.mark.parametrize("theory", fe.THEORIES)
def test_one_element_cantilever_is_exact(theory):
    """Clamp node 1, load node 2: tip deflection P L^3/(3EI) (+ P L/(G A_s) with shear), tip
    rotation P L^2/(2EI), twist T L/(G J) with J = 2 I, extension N L/(E A)."""
    k = fe.local_stiffness(SEC, L, "beam", theory)
    free = list(range(6, 12))
    flex = np.linalg.inv(k[np.ix_(free, free)])
    ei = E * SEC.inertia_m4
    shear = L / (G * SEC.area_m2 / 2.0) if theory == "timoshenko" else 0.0
    assert flex[0, 0] == pytest.approx(L / (E * SEC.area_m2), rel=1e-12, abs=0.0)
    assert flex[3, 3] == pytest.approx(L / (G * 2.0 * SEC.inertia_m4), rel=1e-12, abs=0.0)
    for v, rot, sign in ((1, 5, 1.0), (2, 4, -1.0)):  # x-y plane: theta_z; x-z: -theta_y
        assert flex[v, v] == pytest.approx(L**3 / (3 * ei) + shear, rel=1e-12, abs=0.0)
        assert flex[rot, v] == pytest.approx(sign * L**2 / (2 * ei), rel=1e-12, abs=0.0)
        assert flex[rot, rot] == pytest.approx(L / ei, rel=1e-12, abs=0.0)


def test_bar_stiffness_is_axial_only():
    k = fe.local_stiffness(SEC, L, "bar", "euler_bernoulli")
    expected = np.zeros((12, 12))
    expected[np.ix_([0, 6], [0, 6])] = E * SEC.area_m2 / L * np.array([[1, -1], [-1, 1]])
    np.testing.assert_array_equal(k, expected)


def test_shear_parameter_and_unknown_theory():
    assert SEC.shear_parameter(L, "euler_bernoulli") == 0.0
    assert SEC.shear_parameter(L, "timoshenko") == pytest.approx(
        12 * E * 2.0e-6 / (G * 1.5e-3 * L**2), rel=1e-14
    )
    with pytest.raises(ValueError, match="unknown beam theory 'rayleigh'; expected one of"):
        SEC.shear_parameter(L, "rayleigh")


# ------------------------------------------------------------------ mass
@pytest.mark.parametrize("theory", fe.THEORIES)
@pytest.mark.parametrize("mass", [m for m in fe.MASS_KINDS if m != "consistent_rotations_deleted"])
def test_mass_of_rigid_motions(theory, mass):
    """Rigid translation: m L. Rigid rotation about a transverse axis through the centre:
    m L^3/12 plus the rotary inertia r L (consistent), about the axis: the polar 2 r L."""
    m = fe.local_mass(SEC, L, "beam", theory, mass)
    assert np.allclose(m, m.T, rtol=0, atol=1e-14 * np.abs(m).max())
    for e in np.eye(3):
        u = rigid_motion(L, translation=e)
        assert u @ m @ u == pytest.approx(12.0 * L, rel=1e-12)
    rotary = 0.5 * L if mass == "consistent" else 0.0
    polar = 2.0 * 0.5 * L if mass != "lumped" else 0.0
    if mass == "lumped":  # half the mass at each end: 2 (m L/2) (L/2)^2
        transverse = 12.0 * L**3 / 4.0
    else:
        transverse = 12.0 * L**3 / 12.0
    for axis in (1, 2):
        u = rigid_motion(L, rotation=np.eye(3)[axis], centre=L / 2)
        assert u @ m @ u == pytest.approx(transverse + rotary, rel=1e-12)
    u = rigid_motion(L, rotation=(1.0, 0.0, 0.0), centre=L / 2)
    assert u @ m @ u == pytest.approx(polar, rel=1e-12, abs=0.0)


@pytest.mark.parametrize("theory", fe.THEORIES)
def test_deleted_rotation_mass_keeps_the_translations_and_the_total_mass(theory):
    """The consistent matrix with its rotational rows and columns deleted: the translational
    entries are the consistent ones, every rotation carries nothing, a rigid translation
    still has the element's whole mass m L."""
    full = fe.local_mass(SEC, L, "beam", theory, "consistent")
    m = fe.local_mass(SEC, L, "beam", theory, "consistent_rotations_deleted")
    t = [0, 1, 2, 6, 7, 8]
    np.testing.assert_array_equal(m[np.ix_(t, t)], full[np.ix_(t, t)])
    assert np.all(m[[3, 4, 5, 9, 10, 11]] == 0.0) and np.all(m[:, [3, 4, 5, 9, 10, 11]] == 0.0)
    for e in np.eye(3):
        u = rigid_motion(L, translation=e)
        assert u @ m @ u == pytest.approx(12.0 * L, rel=1e-12)


def test_deleted_rotation_mass_of_the_cubic_beam_is_156_54():
    """Euler-Bernoulli, no rotary inertia: each bending plane's translational block is the
    Hermite beam's (m L / 420)[156 54; 54 156], the axial one m L / 6 [2 1; 1 2]."""
    bare = fe.Section(E, G, 3.0e-3, 2.0e-6, 12.0, 0.0)
    m = fe.local_mass(bare, L, "beam", "euler_bernoulli", "consistent_rotations_deleted")
    total = 12.0 * L
    for d in (1, 2):
        block = m[np.ix_([d, 6 + d], [d, 6 + d])]
        np.testing.assert_allclose(block, total / 420 * np.array([[156, 54], [54, 156]]), 1e-14)
    axial = m[np.ix_([0, 6], [0, 6])]
    np.testing.assert_allclose(axial, total / 6 * np.array([[2.0, 1.0], [1.0, 2.0]]), 1e-14)


@pytest.mark.parametrize(
    ("mass", "rocking_over_ml"),
    [
        ("consistent_no_rotary", 1.0 / 3.0),  # the rigid bar: condensing finds the rigid rotation
        ("consistent_rotations_deleted", 204.0 / 420.0),  # 2 * 156 - 2 * 54 over 420
        ("lumped", 1.0),  # m/2 at each end
    ],
)
def test_hinged_member_translation_and_rocking_inertias(mass, rocking_over_ml):
    bare = fe.Section(E, G, 3.0e-3, 2.0e-6, 12.0, 0.0)
    translation, rocking = fe.hinged_member_inertias(bare, L, "euler_bernoulli", mass)
    assert translation == pytest.approx(12.0 * L, rel=1e-12)
    assert rocking == pytest.approx(rocking_over_ml * 12.0 * L, rel=1e-12)


@pytest.mark.parametrize(
    ("mass_b", "end_share"),
    [("consistent_no_rotary", 140.0), ("consistent_rotations_deleted", 156.0)],
)
def test_right_angle_pair_frequency_in_closed_form(mass_b, end_share):
    """Joint 1 between member A (joints 0-1, along x) and member B (1-2, along y), both hinged,
    joints 0 and 2 held. Joint 1 moving along x stretches A and turns B about joint 2: omega^2 =
    (E A_A / L_A) / (m_A L_A / 3 + s m_B L_B / 420), s = 140 for the rigid bar (condensed mass),
    156 for the deleted rotations. A keeps the model's mass; B takes its own (Member.mass)."""
    sec_a = fe.Section(E, G, 3.0e-3, 2.0e-6, 12.0, 0.0)
    sec_b = fe.Section(E, G, 1.0e-3, 5.0e-7, 4.0, 0.0)
    la, lb = 2.5, 1.5
    joints = np.array([[0.0, 0.0, 0.0], [la, 0.0, 0.0], [la, lb, 0.0]])
    members = [fe.Member(0, 1, sec_a), fe.Member(1, 2, sec_b, mass=mass_b)]
    asm = fe.assemble(joints, members, mass="consistent_no_rotary")
    held = list(asm.node_dofs[0]) + list(asm.node_dofs[2])
    f = fe.solve_modes(asm, "right-angle pair", fixed_dofs=held).frequencies_hz
    x_mode = math.sqrt((E * 3.0e-3 / la) / (12.0 * la / 3 + end_share * 4.0 * lb / 420))
    assert np.any(np.isclose(2 * np.pi * f, x_mode, rtol=1e-12))
    with pytest.raises(ValueError, match="unknown mass matrix 'thesis'"):
        fe.Member(0, 1, sec_b, mass="thesis")


def test_lumped_mass_is_diagonal_on_the_translations():
    m = fe.local_mass(SEC, L, "beam", "timoshenko", "lumped")
    expected = np.zeros(12)
    expected[[0, 1, 2, 6, 7, 8]] = 6.0 * L
    np.testing.assert_array_equal(m, np.diag(expected))


def test_bar_mass_is_linear_interpolation():
    m = fe.local_mass(SEC, L, "bar", "euler_bernoulli", "consistent")
    block = 12.0 * L / 6.0 * np.array([[2.0, 1.0], [1.0, 2.0]])
    for d in (0, 1, 2):
        np.testing.assert_allclose(m[np.ix_([d, 6 + d], [d, 6 + d])], block, rtol=1e-15)
    assert np.all(m[3:6] == 0.0) and np.all(m[9:12] == 0.0)
    with pytest.raises(ValueError, match="unknown mass matrix 'diagonal'; expected one of"):
        fe.local_mass(SEC, L, "beam", "euler_bernoulli", "diagonal")


def test_timoshenko_consistent_mass_is_exact_for_a_shear_beam_mode():
    """Beyond rigid motions: the Timoshenko mass with Phi > 0 still reduces to the Euler form at
    Phi = 0, and its off-diagonal translational entries grow with Phi as Przemieniecki's."""
    thin = fe.Section(E, G, 3.0e-3, 2.0e-6, 12.0, 0.5, shear_area_ratio_1=1e-9)
    eb = fe.local_mass(SEC, L, "beam", "euler_bernoulli", "consistent_no_rotary")
    t0 = fe.local_mass(thin, L, "beam", "timoshenko", "consistent_no_rotary")
    np.testing.assert_allclose(t0, eb, rtol=1e-7, atol=1e-12)
    phi = SEC.shear_parameter(L, "timoshenko")
    t = fe.local_mass(SEC, L, "beam", "timoshenko", "consistent_no_rotary")
    c = 12.0 * L / (1 + phi) ** 2
    assert t[1, 1] == pytest.approx(c * (13 / 35 + 7 * phi / 10 + phi**2 / 3), rel=1e-14)
    assert t[1, 5] == pytest.approx(c * L * (11 / 210 + 11 * phi / 120 + phi**2 / 24), rel=1e-14)
    assert t[1, 7] == pytest.approx(c * (9 / 70 + 3 * phi / 10 + phi**2 / 6), rel=1e-14)
    assert t[5, 5] == pytest.approx(c * L**2 * (1 / 105 + phi / 60 + phi**2 / 120), rel=1e-14)


# ------------------------------------------------------------------ geometric stiffness
@pytest.mark.parametrize("kind", fe.ELEMENT_KINDS)
@pytest.mark.parametrize("force", [1.0, -350.0])
def test_geometric_stiffness_of_a_rigid_rotation_is_n_l(kind, force):
    """N int v'^2 dx over a rigid rotation v = theta (x - c): N theta^2 L; none in translation."""
    kg = fe.local_geometric_stiffness(force, L, kind)
    assert np.any(kg != 0.0)
    for axis in (1, 2):
        u = rigid_motion(L, rotation=np.eye(3)[axis], centre=0.7)
        if kind == "bar":
            u[[3, 4, 5, 9, 10, 11]] = 0.0
        assert u @ kg @ u == pytest.approx(force * L, rel=1e-12)
        t = rigid_motion(L, translation=np.eye(3)[axis])
        assert np.allclose(kg @ t, 0.0, atol=1e-12 * abs(force))
    assert not np.any(fe.local_geometric_stiffness(0.0, L, kind))


# ------------------------------------------------------------------ shape functions, spin terms
@pytest.mark.parametrize("kind", fe.ELEMENT_KINDS)
def test_shape_functions_reproduce_rigid_motions(kind):
    for motion in RIGID:
        if kind == "bar" and np.any(motion[3:6]):
            continue
        for xi in (0.0, 0.2, 0.5, 0.9, 1.0):
            n = fe._shape_functions(xi, L, kind)
            r = np.array([xi * L, 0.0, 0.0])
            t = motion[0:3] - np.cross(motion[3:6], np.array([0.0, 0.0, 0.0]))
            expected = t + np.cross(motion[3:6], r)
            assert np.allclose(n @ motion, expected, atol=1e-14), (motion, xi)
    n = fe._shape_functions(0.25, L, kind)
    # a unit end translation, the other end held: linear for a bar, Hermite cubic for a beam
    h1 = 0.75 if kind == "bar" else 1 - 3 * 0.25**2 + 2 * 0.25**3
    assert n[1, 1] == pytest.approx(h1) and n[2, 2] == pytest.approx(h1)
    if kind == "beam":
        assert n[1, 5] == pytest.approx((0.25 - 2 * 0.25**2 + 0.25**3) * L)
        assert n[2, 10] == pytest.approx(-(-(0.25**2) + 0.25**3) * L)


@pytest.mark.parametrize("kind", fe.ELEMENT_KINDS)
def test_spin_matrices_of_rigid_translations(kind):
    """For an element along global y: C gives m L for translations normal to the spin axis and
    nothing along it; G1 couples x to y as z x (.) does, with weight m L."""
    rot = fe.rotation_matrix([0.0, 1.0, 0.0])
    g, c = fe.local_spin_matrices(SEC, L, kind, rot)
    total = 12.0 * L
    for axis, expected in ((0, total), (1, total), (2, 0.0)):
        local = rot @ np.eye(3)[axis]
        u = rigid_motion(L, translation=local)
        assert u @ c @ u == pytest.approx(expected, abs=1e-9 * total)
    ux = rigid_motion(L, translation=rot @ [1.0, 0.0, 0.0])
    uy = rigid_motion(L, translation=rot @ [0.0, 1.0, 0.0])
    assert uy @ g @ ux == pytest.approx(total, rel=1e-12)  # (z x e_x) . e_y = 1
    assert ux @ g @ uy == pytest.approx(-total, rel=1e-12)
    # one end moving alone: int (1 - xi)^2 = 1/3 (bar) or int h1^2 = 13/35 (beam)
    end = np.zeros(12)
    end[:3] = rot @ [1.0, 0.0, 0.0]
    share = 1 / 3 if kind == "bar" else 13 / 35
    assert end @ c @ end == pytest.approx(share * total, rel=1e-12)


def test_rotation_matrix_frames():
    for axis in ([1, 0, 0], [0, 2, 0], [0.1, 0.2, 3.0], [1, 1, 1], [0, 0, -1]):
        rot = fe.rotation_matrix(axis)
        np.testing.assert_allclose(rot @ rot.T, np.eye(3), atol=1e-14)
        np.testing.assert_allclose(rot[0], np.asarray(axis) / np.linalg.norm(axis), atol=1e-14)
        assert np.linalg.det(rot) == pytest.approx(1.0)
    # local y is z x ex, or x x ex for an element within 26 deg of the z axis
    np.testing.assert_allclose(fe.rotation_matrix([1, 0, 0])[1], [0, 1, 0], atol=1e-15)
    np.testing.assert_allclose(fe.rotation_matrix([0, 0, 1])[1], [0, -1, 0], atol=1e-15)
    np.testing.assert_allclose(fe.rotation_matrix([0.0, 0.8, 0.6])[1], [-1.0, 0.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(
        fe.rotation_matrix([0.0, 0.4, 0.95])[1], [0.0, -0.95, 0.4] / np.hypot(0.95, 0.4)
    )


# ------------------------------------------------------------------ members and assembly
def test_member_checks_are_named():
    with pytest.raises(ValueError, match="unknown element kind 'rope'; expected one of"):
        fe.Member(0, 1, SEC, kind="rope")
    with pytest.raises(ValueError, match="member joins joint 2 to itself"):
        fe.Member(2, 2, SEC)
    with pytest.raises(ValueError, match=r"divisions must be a positive integer, got 1\.5"):
        fe.Member(0, 1, SEC, divisions=1.5)
    with pytest.raises(ValueError, match="divisions must be a positive integer, got 0"):
        fe.Member(0, 1, SEC, divisions=0)
    joints = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match="member 0-1 has zero length"):
        fe.assemble(joints, [fe.Member(0, 1, SEC)])
    with pytest.raises(ValueError, match="master_every must be a positive integer, got 0"):
        fe.assemble(joints, [fe.Member(0, 1, SEC)], master_every=0)
    with pytest.raises(ValueError, match=r"master_every must be a positive integer, got 2\.5"):
        fe.assemble(joints, [fe.Member(0, 1, SEC)], master_every=2.5, translations_only=True)
    with pytest.raises(ValueError, match="master_every > 1 needs translations_only"):
        fe.assemble(joints, [fe.Member(0, 1, SEC)], master_every=2)


def _line(divisions, pinned, kind="beam", length=4.0, section=SEC):
    joints = np.array([[0.0, 0.0, 0.0], [0.0, length, 0.0]])
    return joints, [fe.Member(0, 1, section, divisions=divisions, kind=kind, pinned=pinned)]


def test_dof_counts_and_defaults():
    joints, members = _line(3, (True, True))
    asm = fe.assemble(joints, members)
    # joints 2 x 3 translations; interiors 2 x (3 translations + 2 bending rotations, no twist)
    assert asm.size == 6 + 2 * 5
    assert asm.coriolis is None and asm.centrifugal is None
    rigid = fe.assemble(*_line(3, (False, False)))
    assert rigid.size == 6 + 6 + 2 * 6  # joint rotations and interior twist too
    bar = fe.assemble(*_line(3, (True, True), kind="bar"))
    assert bar.size == 6 + 2 * 3
    np.testing.assert_allclose(asm.node_xyz[2:], [[0.0, 4 / 3, 0.0], [0.0, 8 / 3, 0.0]])
    np.testing.assert_allclose(asm.node_frames[2], fe.rotation_matrix([0.0, 1.0, 0.0]))
    np.testing.assert_array_equal(asm.node_frames[0], np.eye(3))
    assert asm.member_nodes == ((0, 2, 3, 1),)
    reduced = fe.assemble(*_line(4, (True, True)), translations_only=True, master_every=2)
    assert reduced.size == 6 + 3
    assert reduced.member_nodes == ((0, 2, 1),)
    np.testing.assert_allclose(reduced.node_xyz[2], [0.0, 2.0, 0.0])


@pytest.mark.parametrize("pinned", [(False, False), (True, True)])
@pytest.mark.parametrize("translations_only", [False, True])
def test_beam_frequencies_match_the_closed_forms(pinned, translations_only):
    """Rigidly joined ends with the joints held in translation and rotation: clamped-clamped,
    beta L = 4.7300; hinged ends: simply supported, beta L = pi. f = (beta L)^2 sqrt(EI/(m l^4))
    / 2 pi. Eight cubic elements are within 1e-4 of the exact fundamental (rotary inertia
    1e-8 of m L^2)."""
    length = 6.0
    section = fe.Section(E, G, 3.0e-3, 2.0e-6, 12.0, 1.0e-7)
    joints, members = _line(8, pinned, length=length, section=section)
    asm = fe.assemble(joints, members, translations_only=translations_only)
    fixed = list(asm.node_dofs[0]) + list(asm.node_dofs[1])
    if not pinned[0] and not translations_only:
        fixed += list(range(6, 12))  # the two joints' rotations follow the translations
    modes = fe.solve_modes(asm, "test beam", fixed_dofs=fixed, count=4)
    beta = 4.730040745 if not pinned[0] else math.pi
    if not pinned[0] and translations_only:
        # the joints' rotations are condensed, not held: the hinged-end frequency again
        beta = math.pi
    exact = beta**2 * math.sqrt(E * SEC.inertia_m4 / (12.0 * length**4)) / (2 * math.pi)
    got = modes.frequencies_hz
    assert got[0] == pytest.approx(exact, rel=1e-4)
    assert got[1] == pytest.approx(got[0], rel=1e-9)  # the two bending planes
    assert modes.shapes.shape == (asm.size, 4)
    np.testing.assert_allclose(modes.shapes[fixed], 0.0)


def test_joint_masses_enter_the_mass_and_spin_matrices():
    joints, members = _line(1, (True, True), kind="bar")
    extra = np.array([2.0, 5.0])
    asm = fe.assemble(joints, members, joint_masses_kg=extra, spin_terms=True)
    total = 12.0 * 4.0 + 7.0
    for axis in range(3):
        u = np.zeros(asm.size)
        u[asm.node_dofs[:, axis]] = 1.0
        assert u @ asm.mass @ u == pytest.approx(total, rel=1e-12)
        assert u @ asm.centrifugal @ u == pytest.approx(total if axis < 2 else 0.0, abs=1e-9)
    ux, uy = np.zeros(asm.size), np.zeros(asm.size)
    ux[asm.node_dofs[:, 0]] = 1.0
    uy[asm.node_dofs[:, 1]] = 1.0
    assert uy @ asm.coriolis @ ux == pytest.approx(total, rel=1e-12)
    # one joint alone: its own point mass plus a third of the bar
    u = np.zeros(asm.size)
    u[asm.node_dofs[1, 0]] = 1.0
    assert u @ asm.mass @ u == pytest.approx(5.0 + 12.0 * 4.0 / 3.0, rel=1e-12)


def test_rotating_modes_satisfy_the_gyroscopic_equation():
    """Each returned shape phi with lambda = i omega solves
    (lambda^2 M + 2 Omega lambda G1 + K - Omega^2 C) phi = 0 on the free DOFs."""
    joints = np.array([[600.0, 0.0, 0.0], [600.0, 40.0, 0.0]])
    member = fe.Member(0, 1, SEC, divisions=6, pinned=(True, True), axial_force_n=2.0e3)
    asm = fe.assemble(joints, [member], translations_only=True, spin_terms=True)
    fixed = list(asm.node_dofs[0]) + list(asm.node_dofs[1])
    spin = 0.02
    modes = fe.solve_rotating_modes(asm, spin, "member", count=5, fixed_dofs=fixed)
    assert modes.shapes.dtype == complex
    free = np.setdiff1d(np.arange(asm.size), fixed)
    sub = np.ix_(free, free)
    k_eff = asm.stiffness[sub] - spin**2 * asm.centrifugal[sub]
    for f, phi in zip(modes.frequencies_hz, modes.shapes.T, strict=True):
        lam = 2j * np.pi * f
        v = phi[free]
        residual = (lam**2 * asm.mass[sub] + 2 * spin * lam * asm.coriolis[sub] + k_eff) @ v
        assert np.linalg.norm(residual) <= 1e-8 * np.linalg.norm(k_eff @ v)
        assert np.all(phi[fixed] == 0.0)
    assert np.all(np.diff(modes.frequencies_hz) >= 0.0)
    with pytest.raises(SolverError, match="member: assemble the model with spin_terms=True"):
        fe.solve_rotating_modes(fe.assemble(joints, [member]), spin, "member")


def test_a_spinning_free_member_without_preload_has_growing_modes():
    """Free in space and without a tension to balance it, a spinning member's rigid motion in
    the rotating frame diverges (centrifugal softening -Omega^2 m with nothing to hold it)."""
    joints = np.array([[600.0, 0.0, 0.0], [600.0, 40.0, 0.0]])
    member = fe.Member(0, 1, SEC, divisions=2, pinned=(True, True))
    asm = fe.assemble(joints, [member], translations_only=True, spin_terms=True)
    with pytest.raises(
        SolverError, match=r"free \(9 DOF\) spinning at 0\.02 rad/s has a growing mode"
    ):
        fe.solve_rotating_modes(asm, 0.02, "free")


def test_solve_modes_count_and_labels():
    joints, members = _line(4, (True, True))
    asm = fe.assemble(joints, members, translations_only=True)
    fixed = list(asm.node_dofs[0]) + list(asm.node_dofs[1])
    n_free = asm.size - len(fixed)
    every = fe.solve_modes(asm, fixed_dofs=fixed)
    assert len(every.frequencies_hz) == n_free
    same = fe.solve_modes(asm, fixed_dofs=fixed, count=n_free)
    np.testing.assert_allclose(same.frequencies_hz, every.frequencies_hz, rtol=1e-10)
    assert len(fe.solve_modes(asm, fixed_dofs=fixed, count=3).frequencies_hz) == 3
    compressed = fe.assemble(
        joints,
        [fe.Member(0, 1, SEC, divisions=4, pinned=(True, True), axial_force_n=-1.0e6)],
        translations_only=True,
    )
    with pytest.raises(SolverError, match=r"column .* has a negative eigenvalue .* not positive"):
        fe.solve_modes(compressed, "column", fixed_dofs=fixed)
