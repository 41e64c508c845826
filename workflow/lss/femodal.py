"""A small three-dimensional finite-element modal solver: bars and beams, free vibration.

Two-node elements in space. A beam carries axial, torsional and two-plane bending stiffness
(Euler-Bernoulli, or Timoshenko with shear deformation through Phi = 12 EI / (G A_s L^2)); a bar
carries axial stiffness only. Mass is consistent (Przemieniecki's Timoshenko form, which reduces
to the Euler-Bernoulli matrix at Phi = 0, with or without rotary inertia), lumped (half the
element mass at each node), or the consistent matrix with its rotational rows and columns
deleted (``consistent_rotations_deleted``: the translations keep the cubic beam's entries, the
156/54 terms of (m/420)[156 22l 54 -13l; ...], and the rotations carry no inertia, so condensing
them moves no mass; a hinged single element then rocks with 204/420 m a^2 for end displacements
+-a instead of the rigid bar's m a^2/3 that the condensed consistent mass gives). An axial
force N (tension positive) adds the geometric stiffness of the element, so a spinning,
pre-tensioned structure can be analysed.

Joints may be rigid (rotations shared) or pinned: a pinned element end has its own rotations,
which are condensed out statically (Guyan) so that the pin carries no moment. The whole model may
also be reduced to its translational degrees of freedom by Guyan condensation, which is how a
"3 DOF per node" beam model is obtained. Frequencies come from the generalized symmetric
eigenproblem K phi = omega^2 M phi (scipy.linalg.eigh).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from lss.errors import SolverError

DOF_PER_NODE = 6
TRANSLATIONS = (0, 1, 2)
ROTATIONS = (3, 4, 5)
ELEMENT_KINDS = ("beam", "bar")
MASS_KINDS = ("consistent", "consistent_no_rotary", "lumped", "consistent_rotations_deleted")
# Mass matrices that put no inertia on the rotational DOFs: a model with them must condense its
# rotations (hinged ends, translations_only) or its mass matrix is singular.
ROTATIONLESS_MASS_KINDS = ("lumped", "consistent_rotations_deleted")
THEORIES = ("euler_bernoulli", "timoshenko")
# Relative size, against the largest eigenvalue magnitude, below which a negative eigenvalue is
# round-off of a zero (rigid-body) mode rather than an instability.
NEGATIVE_EIGENVALUE_TOLERANCE = 1e-9
# A rotating-frame eigenvalue whose real part exceeds this fraction of the largest |lambda| is
# a growing mode (round-off leaves tiny real parts on the neutral ones).
ROTATING_GROWTH_TOLERANCE = 1e-7
# Eigenvalues of a condensed block below this fraction of its largest are mechanisms (zero).
CONDENSATION_TOLERANCE = 1e-12


@dataclass(frozen=True)
class Section:
    """Properties of a uniform member.

    ``mass_per_length_kg_per_m`` is what vibrates (structure plus carried mass);
    ``rotary_inertia_kg_m`` is the mass moment of inertia per length about a transverse axis
    (rho I for a solid section); ``shear_area_ratio_1`` is A / A_shear (2 for a thin tube).
    Sections are axisymmetric (I_y = I_z = I), with torsion constant J = 2 I and polar mass
    inertia twice the transverse one.
    """

    youngs_modulus_pa: float
    shear_modulus_pa: float
    area_m2: float
    inertia_m4: float
    mass_per_length_kg_per_m: float
    rotary_inertia_kg_m: float
    shear_area_ratio_1: float = 2.0

    def __post_init__(self):
        for name in (
            "youngs_modulus_pa",
            "shear_modulus_pa",
            "area_m2",
            "inertia_m4",
            "mass_per_length_kg_per_m",
            "shear_area_ratio_1",
        ):
            if not getattr(self, name) > 0:
                raise ValueError(f"section {name} must be positive, got {getattr(self, name)!r}")
        if self.rotary_inertia_kg_m < 0:
            raise ValueError(f"rotary inertia must not be negative, got {self.rotary_inertia_kg_m}")

    @classmethod
    def from_material(
        cls,
        youngs_modulus_pa: float,
        density_kg_per_m3: float,
        poissons_ratio: float,
        area_m2: float,
        inertia_m4: float,
        shear_area_ratio_1: float = 2.0,
        extra_mass_per_length_kg_per_m: float = 0.0,
    ) -> Section:
        """A solid section of one material; G = E / 2(1 + nu) as SUPERB computes it."""
        return cls(
            youngs_modulus_pa=youngs_modulus_pa,
            shear_modulus_pa=youngs_modulus_pa / (2.0 * (1.0 + poissons_ratio)),
            area_m2=area_m2,
            inertia_m4=inertia_m4,
            mass_per_length_kg_per_m=density_kg_per_m3 * area_m2 + extra_mass_per_length_kg_per_m,
            rotary_inertia_kg_m=density_kg_per_m3 * inertia_m4,
            shear_area_ratio_1=shear_area_ratio_1,
        )

    @property
    def bending_stiffness_n_m2(self) -> float:
        return self.youngs_modulus_pa * self.inertia_m4

    def shear_parameter(self, length_m: float, theory: str) -> float:
        """Phi = 12 EI / (G A_s L^2); zero for Euler-Bernoulli."""
        if theory == "euler_bernoulli":
            return 0.0
        if theory != "timoshenko":
            raise ValueError(f"unknown beam theory {theory!r}; expected one of {THEORIES}")
        shear_area = self.area_m2 / self.shear_area_ratio_1
        return (
            12.0 * self.bending_stiffness_n_m2 / (self.shear_modulus_pa * shear_area * length_m**2)
        )


@dataclass(frozen=True)
class Member:
    """A straight member between joints ``i`` and ``j`` (0-based), cut into ``divisions`` equal
    elements.

    ``pinned`` says, per end, whether the end is a hinge (no moment passes; the member's end
    rotations are its own and are condensed out) or is rigidly joined to the joint's rotations.
    A member hinged at both ends has no torsional restraint at all: its twist about its own axis
    is left out (it couples to nothing in linear theory). ``axial_force_n`` is a preload (tension
    positive) that enters through the geometric stiffness. ``group`` labels the member type.
    ``mass`` names the member's mass matrix (one of MASS_KINDS); empty takes the model's.
    """

    i: int
    j: int
    section: Section
    divisions: int = 1
    kind: str = "beam"
    pinned: tuple[bool, bool] = (True, True)
    axial_force_n: float = 0.0
    group: str = ""
    mass: str = ""

    def __post_init__(self):
        if self.mass and self.mass not in MASS_KINDS:
            raise ValueError(f"unknown mass matrix {self.mass!r}; expected one of {MASS_KINDS}")
        if self.kind not in ELEMENT_KINDS:
            raise ValueError(f"unknown element kind {self.kind!r}; expected one of {ELEMENT_KINDS}")
        if self.i == self.j:
            raise ValueError(f"member joins joint {self.i} to itself")
        if int(self.divisions) != self.divisions or self.divisions < 1:
            raise ValueError(f"divisions must be a positive integer, got {self.divisions!r}")


# --------------------------------------------------------------------------- element matrices


def rotation_matrix(axis: np.ndarray) -> np.ndarray:
    """Rows are the local x (along the element), y and z unit vectors in global coordinates."""
    ex = np.asarray(axis, dtype=float)
    ex = ex / np.linalg.norm(ex)
    # Reference for the local y axis: global z unless the element is nearly parallel to it.
    ref = np.array([0.0, 0.0, 1.0]) if abs(ex[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    ey = np.cross(ref, ex)
    ey /= np.linalg.norm(ey)
    ez = np.cross(ex, ey)
    return np.vstack([ex, ey, ez])


def _bending_planes():
    """DOF indices (v1, rot1, v2, rot2) of the two bending planes in the 12-DOF local vector,
    with the sign of the rotation terms: x-y plane uses theta_z (+), x-z plane theta_y (-)."""
    return (((1, 5, 7, 11), 1.0), ((2, 4, 8, 10), -1.0))


def _sign_pattern(sign: float) -> np.ndarray:
    s = np.array([1.0, sign, 1.0, sign])
    return np.outer(s, s)


def local_stiffness(sec: Section, length: float, kind: str, theory: str) -> np.ndarray:
    """12 x 12 elastic stiffness in local axes (u, v, w, theta_x, theta_y, theta_z per node)."""
    k = np.zeros((12, 12))
    ea = sec.youngs_modulus_pa * sec.area_m2 / length
    k[np.ix_([0, 6], [0, 6])] = ea * np.array([[1.0, -1.0], [-1.0, 1.0]])
    if kind == "bar":
        return k
    gj = sec.shear_modulus_pa * 2.0 * sec.inertia_m4 / length
    k[np.ix_([3, 9], [3, 9])] = gj * np.array([[1.0, -1.0], [-1.0, 1.0]])
    phi = sec.shear_parameter(length, theory)
    ell = length
    kb = (sec.bending_stiffness_n_m2 / (ell**3 * (1.0 + phi))) * np.array(
        [
            [12.0, 6 * ell, -12.0, 6 * ell],
            [6 * ell, (4 + phi) * ell**2, -6 * ell, (2 - phi) * ell**2],
            [-12.0, -6 * ell, 12.0, -6 * ell],
            [6 * ell, (2 - phi) * ell**2, -6 * ell, (4 + phi) * ell**2],
        ]
    )
    for idx, sign in _bending_planes():
        k[np.ix_(idx, idx)] += kb * _sign_pattern(sign)
    return k


def local_mass(sec: Section, length: float, kind: str, theory: str, mass: str) -> np.ndarray:
    """12 x 12 mass matrix in local axes."""
    if mass not in MASS_KINDS:
        raise ValueError(f"unknown mass matrix {mass!r}; expected one of {MASS_KINDS}")
    if mass == "consistent_rotations_deleted":
        m = local_mass(sec, length, kind, theory, "consistent")
        rotations = [3, 4, 5, 9, 10, 11]
        m[rotations, :] = 0.0
        m[:, rotations] = 0.0
        return m
    m = np.zeros((12, 12))
    total = sec.mass_per_length_kg_per_m * length
    if mass == "lumped":
        for d in TRANSLATIONS:
            m[d, d] = m[6 + d, 6 + d] = total / 2.0
        return m
    axial = total / 6.0 * np.array([[2.0, 1.0], [1.0, 2.0]])
    m[np.ix_([0, 6], [0, 6])] = axial
    if kind == "bar":
        # Linear interpolation of the transverse motion: a rigid link between the two nodes.
        for d in (1, 2):
            m[np.ix_([d, 6 + d], [d, 6 + d])] = axial
        return m
    polar = 2.0 * sec.rotary_inertia_kg_m * length / 6.0
    m[np.ix_([3, 9], [3, 9])] = polar * np.array([[2.0, 1.0], [1.0, 2.0]])
    phi = sec.shear_parameter(length, theory)
    ell = length
    c = total / (1.0 + phi) ** 2
    m11 = 13 / 35 + 7 * phi / 10 + phi**2 / 3
    m12 = (11 / 210 + 11 * phi / 120 + phi**2 / 24) * ell
    m13 = 9 / 70 + 3 * phi / 10 + phi**2 / 6
    m14 = -(13 / 420 + 3 * phi / 40 + phi**2 / 24) * ell
    m22 = (1 / 105 + phi / 60 + phi**2 / 120) * ell**2
    m24 = -(1 / 140 + phi / 60 + phi**2 / 120) * ell**2
    mt = c * np.array(
        [
            [m11, m12, m13, m14],
            [m12, m22, -m14, m24],
            [m13, -m14, m11, -m12],
            [m14, m24, -m12, m22],
        ]
    )
    mr = np.zeros((4, 4))
    if mass == "consistent":
        r = sec.rotary_inertia_kg_m / (ell * (1.0 + phi) ** 2)
        r12 = (1 / 10 - phi / 2) * ell
        r22 = (2 / 15 + phi / 6 + phi**2 / 3) * ell**2
        r24 = -(1 / 30 + phi / 6 - phi**2 / 6) * ell**2
        mr = r * np.array(
            [
                [6 / 5, r12, -6 / 5, r12],
                [r12, r22, -r12, r24],
                [-6 / 5, -r12, 6 / 5, -r12],
                [r12, r24, -r12, r22],
            ]
        )
    for idx, sign in _bending_planes():
        m[np.ix_(idx, idx)] += (mt + mr) * _sign_pattern(sign)
    return m


def local_geometric_stiffness(force_n: float, length: float, kind: str) -> np.ndarray:
    """12 x 12 geometric stiffness of an axial force (tension positive), local axes.

    A bar rotates rigidly: N/L on the transverse translations. A beam uses the consistent
    (cubic) form N/(30 L) [36, 3L, -36, 3L; ...] in each bending plane."""
    kg = np.zeros((12, 12))
    if force_n == 0.0:
        return kg
    ell = length
    if kind == "bar":
        for d in (1, 2):
            kg[np.ix_([d, 6 + d], [d, 6 + d])] = (
                force_n / ell * np.array([[1.0, -1.0], [-1.0, 1.0]])
            )
        return kg
    g = (force_n / (30.0 * ell)) * np.array(
        [
            [36.0, 3 * ell, -36.0, 3 * ell],
            [3 * ell, 4 * ell**2, -3 * ell, -(ell**2)],
            [-36.0, -3 * ell, 36.0, -3 * ell],
            [3 * ell, -(ell**2), -3 * ell, 4 * ell**2],
        ]
    )
    for idx, sign in _bending_planes():
        kg[np.ix_(idx, idx)] += g * _sign_pattern(sign)
    return kg


# Gauss-Legendre points on [0, 1]: exact for the degree-6 products of cubic shape functions.
_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(4)
_GAUSS_X = 0.5 * (_GAUSS_X + 1.0)
_GAUSS_W = 0.5 * _GAUSS_W
SPIN_AXIS_SKEW = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])  # z x (.)
SPIN_PLANE = np.diag([1.0, 1.0, 0.0])  # projection normal to the spin axis z


def _shape_functions(xi: float, length: float, kind: str) -> np.ndarray:
    """3 x 12 matrix N: local displacement (u, v, w) at xi = x / L from the 12 element DOFs
    (Euler-Bernoulli cubics for a beam's bending, linear for a bar and for the axial part)."""
    n = np.zeros((3, 12))
    n[0, 0], n[0, 6] = 1.0 - xi, xi
    if kind == "bar":
        n[1, 1], n[1, 7] = 1.0 - xi, xi
        n[2, 2], n[2, 8] = 1.0 - xi, xi
        return n
    h1 = 1 - 3 * xi**2 + 2 * xi**3
    h2 = (xi - 2 * xi**2 + xi**3) * length
    h3 = 3 * xi**2 - 2 * xi**3
    h4 = (-(xi**2) + xi**3) * length
    n[1, [1, 5, 7, 11]] = h1, h2, h3, h4
    n[2, [2, 4, 8, 10]] = h1, -h2, h3, -h4
    return n


def local_spin_matrices(
    sec: Section, length: float, kind: str, rot: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Rotating-frame matrices of an element spinning about the global z axis, local DOFs:
    G1 = int m N^T S N dx (Coriolis per unit spin rate and factor 2; S = z x), and
    C = int m N^T P N dx (centrifugal, P the projection normal to z). Rotary inertia and the
    shear correction of the shapes are left out (the mass matrix's translational part)."""
    s_loc = rot @ SPIN_AXIS_SKEW @ rot.T
    p_loc = rot @ SPIN_PLANE @ rot.T
    g = np.zeros((12, 12))
    c = np.zeros((12, 12))
    for xi, w in zip(_GAUSS_X, _GAUSS_W, strict=True):
        n = _shape_functions(float(xi), length, kind)
        g += w * n.T @ s_loc @ n
        c += w * n.T @ p_loc @ n
    scale = sec.mass_per_length_kg_per_m * length
    return scale * g, scale * c


# --------------------------------------------------------------------------- assembly


@dataclass(frozen=True)
class Assembled:
    """Reduced global matrices and where each plotted node's translations live in them.

    ``node_xyz`` are the coordinates of every node (joints first, then member interiors);
    ``node_dofs[n]`` the three DOF indices of node n's translation components along
    ``node_frames[n]`` (rows: the frame's unit vectors in global axes)."""

    stiffness: np.ndarray
    mass: np.ndarray
    node_xyz: np.ndarray
    node_dofs: np.ndarray
    node_frames: np.ndarray
    member_nodes: tuple[tuple[int, ...], ...]
    coriolis: np.ndarray | None = None  # int m N^T S N (times 2 Omega in the equations)
    centrifugal: np.ndarray | None = None  # int m N^T P N (times Omega^2)

    @property
    def size(self) -> int:
        return self.stiffness.shape[0]

    def translations(self, vector: np.ndarray) -> np.ndarray:
        """Global (n_nodes, 3) translations of a vector in the reduced DOFs."""
        local = vector[self.node_dofs]
        return np.einsum("nij,ni->nj", self.node_frames, local)


def _member_chain(
    member: Member,
    length: float,
    theory: str,
    mass: str,
    geometric: bool,
    rot: np.ndarray,
    spin_terms: bool,
):
    """Local-frame K and the list [M] (or [M, G1, C] with the spin terms) of the member's element
    chain (6 DOF per chain node)."""
    parts = int(member.divisions)
    h = length / parts
    mass = member.mass or mass
    ke = local_stiffness(member.section, h, member.kind, theory)
    if geometric:
        ke = ke + local_geometric_stiffness(member.axial_force_n, h, member.kind)
    elements = [local_mass(member.section, h, member.kind, theory, mass)]
    if spin_terms:
        elements.extend(local_spin_matrices(member.section, h, member.kind, rot))
    size = DOF_PER_NODE * (parts + 1)
    k = np.zeros((size, size))
    mats = [np.zeros((size, size)) for _ in elements]
    for p in range(parts):
        idx = slice(DOF_PER_NODE * p, DOF_PER_NODE * (p + 2))
        k[idx, idx] += ke
        for target, element in zip(mats, elements, strict=True):
            target[idx, idx] += element
    return k, mats


def _soft_transfer(kss, ksm, what, n_slave):
    """-Kss^+ Ksm when Kss is singular: directions of the slave DOFs with no stiffness (a free
    twist, say) must not couple to the masters, and are then left out (pseudo-inverse)."""
    values, vectors = np.linalg.eigh(kss)
    scale = max(float(np.max(np.abs(values))), 1e-300)
    soft = values <= CONDENSATION_TOLERANCE * scale
    coupling = np.abs(vectors[:, soft].T @ ksm)
    ksm_scale = max(float(np.max(np.abs(ksm))), 1e-300)
    if np.any(coupling > np.sqrt(CONDENSATION_TOLERANCE) * ksm_scale):
        raise SolverError(
            f"static condensation of {what} failed: {int(soft.sum())} of its {n_slave} "
            "condensed DOFs have no stiffness but are coupled to the retained DOFs"
        )
    inverse = (vectors[:, ~soft] / values[~soft]) @ vectors[:, ~soft].T
    return -inverse @ ksm


def _condense(k, mats, keep, slave, what):
    """Static (Guyan) condensation of the ``slave`` DOFs onto the ``keep`` DOFs: K and each of
    the matrices ``mats`` (mass, and the spin terms) go through the same transformation."""
    keep = np.asarray(keep, dtype=int)
    slave = np.asarray(slave, dtype=int)
    if len(slave) == 0:
        return k[np.ix_(keep, keep)], [x[np.ix_(keep, keep)] for x in mats]
    kss = k[np.ix_(slave, slave)]
    ksm = k[np.ix_(slave, keep)]
    try:
        transfer = -scipy.linalg.cho_solve(scipy.linalg.cho_factor(kss), ksm)
    except (np.linalg.LinAlgError, scipy.linalg.LinAlgError):
        transfer = _soft_transfer(kss, ksm, what, len(slave))
    idx = np.concatenate([keep, slave])
    t = np.vstack([np.eye(len(keep)), transfer])
    k_red = t.T @ k[np.ix_(idx, idx)] @ t
    return 0.5 * (k_red + k_red.T), [t.T @ x[np.ix_(idx, idx)] @ t for x in mats]


def assemble(
    joints: np.ndarray,
    members: list[Member],
    theory: str = "euler_bernoulli",
    mass: str = "consistent",
    geometric: bool = True,
    translations_only: bool = False,
    joint_masses_kg: np.ndarray | None = None,
    master_every: int = 1,
    spin_terms: bool = False,
) -> Assembled:
    """Global stiffness and mass of members between ``joints`` ((n, 3) coordinates, m).

    Joints carry three translations, plus three rotations when some member is rigidly joined to
    them; member interior nodes carry their own DOFs in the member's frame. With
    ``translations_only`` every rotation is condensed out (Guyan), leaving 3 DOF per node, the
    form of a model whose only unknowns are nodal translations. ``joint_masses_kg`` adds point
    masses at the joints. With ``master_every`` = k > 1 (and ``translations_only``), only every
    k-th interior node of a member keeps its translations: the others are condensed too, as in a
    model reduced to selected master DOFs. With ``spin_terms`` the Coriolis and centrifugal
    matrices of a spin about z are assembled too (for :func:`solve_rotating_modes`)."""
    if int(master_every) != master_every or master_every < 1:
        raise ValueError(f"master_every must be a positive integer, got {master_every!r}")
    if master_every > 1 and not translations_only:
        raise ValueError("master_every > 1 needs translations_only (a Guyan-reduced model)")
    joints = np.asarray(joints, dtype=float)
    n_joints = len(joints)
    rigid = np.zeros(n_joints, dtype=bool)
    for mem in members:
        for end, node in enumerate((mem.i, mem.j)):
            if not mem.pinned[end] and mem.kind == "beam":
                rigid[node] = True
    # Global DOF numbering: joint translations, joint rotations (rigid joints), interiors.
    counter = 0
    joint_t = np.zeros((n_joints, 3), dtype=int)
    joint_r = -np.ones((n_joints, 3), dtype=int)
    for n in range(n_joints):
        joint_t[n] = np.arange(counter, counter + 3)
        counter += 3
    for n in range(n_joints):
        if rigid[n]:
            joint_r[n] = np.arange(counter, counter + 3)
            counter += 3
    rotation_dofs = [int(d) for d in joint_r[rigid].ravel()]
    slave_translations = []
    is_master = [True] * n_joints
    node_xyz = [p for p in joints]
    node_dofs = [row for row in joint_t]
    node_frames = [np.eye(3) for _ in range(n_joints)]
    member_nodes = []
    blocks = []  # (global indices, K, M) of each reduced member
    for mem in members:
        d = joints[mem.j] - joints[mem.i]
        length = float(np.linalg.norm(d))
        if length == 0.0:
            raise ValueError(f"member {mem.i}-{mem.j} has zero length")
        rot = rotation_matrix(d)
        parts = int(mem.divisions)
        k, mats = _member_chain(mem, length, theory, mass, geometric, rot, spin_terms)
        is_beam = mem.kind == "beam"
        both_pinned = mem.pinned[0] and mem.pinned[1]
        keep_local, slave_local = [], []
        mapping = []  # (local index, chain position, end or None, local DOF) of each kept DOF
        chain = [mem.i]
        interior_dofs = {}
        for p in range(1, parts):
            node_xyz.append(joints[mem.i] + d * p / parts)
            chain.append(len(node_xyz) - 1)
            start = counter
            counter += 3
            node_dofs.append(np.arange(start, start + 3))
            node_frames.append(rot)
            is_master.append(p % master_every == 0)
            if p % master_every:
                slave_translations.extend(range(start, start + 3))
            interior_dofs[p] = [start, start + 1, start + 2]
            if is_beam:
                n_rot = 2 if both_pinned else 3
                interior_dofs[p] += list(range(counter, counter + n_rot))
                rotation_dofs.extend(range(counter, counter + n_rot))
                counter += n_rot
        chain.append(mem.j)
        member_nodes.append(tuple(n for n in chain if is_master[n]))
        for p in range(parts + 1):
            base = DOF_PER_NODE * p
            end = 0 if p == 0 else (1 if p == parts else None)
            for dof in range(DOF_PER_NODE):
                li = base + dof
                if dof in ROTATIONS and (not is_beam or (both_pinned and dof == 3)):
                    continue  # a bar has no rotations; a twice-hinged beam has no twist
                if end is not None and dof in ROTATIONS and mem.pinned[end]:
                    slave_local.append(li)
                else:
                    keep_local.append(li)
                    mapping.append((li, p, end, dof))
        kr, mats_r = _condense(
            k, mats, keep_local, slave_local, f"the hinged end rotations of member {mem.i}-{mem.j}"
        )
        # Transform kept local DOFs to global: joint ends through the member frame.
        n_keep = len(keep_local)
        columns = []
        for row, (_, p, end, dof) in enumerate(mapping):
            if end is None:
                pos = dof if dof < 3 else 3 + (dof - 4 if both_pinned else dof - 3)
                columns.append(([row], [interior_dofs[p][pos]], np.ones((1, 1))))
        # Joint ends: group each end's translations (and rotations) and rotate them.
        for end, node in ((0, mem.i), (1, mem.j)):
            for group, target in ((TRANSLATIONS, joint_t[node]), (ROTATIONS, joint_r[node])):
                rows = [r for r, (_, _, e, dof) in enumerate(mapping) if e == end and dof in group]
                if rows:
                    columns.append((rows, list(target), rot))
        index = sorted({g for _, targets, _ in columns for g in targets})
        where = {g: c for c, g in enumerate(index)}
        t = np.zeros((n_keep, len(index)))
        for rows, targets, block in columns:
            cols = [where[g] for g in targets]
            t[np.ix_(rows, cols)] += block
        blocks.append((index, t.T @ kr @ t, [t.T @ x @ t for x in mats_r]))
    size = counter
    kg = np.zeros((size, size))
    mats_g = [np.zeros((size, size)) for _ in range(3 if spin_terms else 1)]
    for index, kb, xb in blocks:
        kg[np.ix_(index, index)] += kb
        for target, block in zip(mats_g, xb, strict=True):
            target[np.ix_(index, index)] += block
    if joint_masses_kg is not None:
        for n, mass_kg in enumerate(np.asarray(joint_masses_kg, dtype=float)):
            block = np.ix_(joint_t[n], joint_t[n])
            mats_g[0][block] += mass_kg * np.eye(3)
            if spin_terms:
                mats_g[1][block] += mass_kg * SPIN_AXIS_SKEW
                mats_g[2][block] += mass_kg * SPIN_PLANE
    if translations_only and rotation_dofs:
        rot_set = set(rotation_dofs) | set(slave_translations)
        keep = [g for g in range(size) if g not in rot_set]
        kg, mats_g = _condense(kg, mats_g, keep, sorted(rot_set), "the structure's slave DOFs")
        renumber = {g: c for c, g in enumerate(keep)}
        masters = [n for n in range(len(node_xyz)) if is_master[n]]
        new_index = {n: c for c, n in enumerate(masters)}
        node_xyz = [node_xyz[n] for n in masters]
        node_frames = [node_frames[n] for n in masters]
        node_dofs = [np.array([renumber[int(g)] for g in node_dofs[n]]) for n in masters]
        member_nodes = [tuple(new_index[n] for n in chain) for chain in member_nodes]
    mg = 0.5 * (mats_g[0] + mats_g[0].T)
    coriolis = 0.5 * (mats_g[1] - mats_g[1].T) if spin_terms else None
    centrifugal = 0.5 * (mats_g[2] + mats_g[2].T) if spin_terms else None
    return Assembled(
        kg,
        mg,
        np.array(node_xyz),
        np.array(node_dofs, dtype=int),
        np.array(node_frames),
        tuple(member_nodes),
        coriolis,
        centrifugal,
    )


def hinged_member_inertias(
    section: Section, length_m: float, theory: str = "euler_bernoulli", mass: str = "consistent"
) -> tuple[float, float]:
    """Inertias (kg) of one beam element hinged at both ends, in one bending plane, after its
    end rotations are condensed: v^T M v for the end displacements v = (1, 1) (translation; m L
    for every mass kind) and v = (1, -1) (rocking about the centre; the rigid bar's m L / 3 when
    the condensed shape is the rigid rotation)."""
    joints = np.array([[0.0, 0.0, 0.0], [length_m, 0.0, 0.0]])
    asm = assemble(joints, [Member(0, 1, section)], theory=theory, mass=mass, geometric=False)
    lateral = [int(asm.node_dofs[0][1]), int(asm.node_dofs[1][1])]
    block = asm.mass[np.ix_(lateral, lateral)]
    translation = np.array([1.0, 1.0])
    rocking = np.array([1.0, -1.0])
    return float(translation @ block @ translation), float(rocking @ block @ rocking)


# --------------------------------------------------------------------------- eigenproblem


@dataclass(frozen=True)
class Modes:
    frequencies_hz: np.ndarray
    shapes: np.ndarray  # columns: mass-normalised mode shapes in the assembled DOFs


def solve_modes(
    assembled: Assembled, label: str = "model", fixed_dofs=(), count: int | None = None
) -> Modes:
    """The lowest ``count`` (default: all) natural frequencies (Hz, ascending) and
    mass-normalised modes of K phi = w^2 M phi, with the ``fixed_dofs`` (support restraints)
    removed; shapes come back in the full DOFs.

    Raises SolverError when M is not positive definite or K has a clearly negative eigenvalue
    (a buckled, compressed structure)."""
    fixed = sorted({int(d) for d in fixed_dofs})
    free = np.setdiff1d(np.arange(assembled.size), fixed)
    k = assembled.stiffness[np.ix_(free, free)]
    m = assembled.mass[np.ix_(free, free)]
    try:
        subset = None if count is None or count >= len(free) else (0, int(count) - 1)
        values, vectors = scipy.linalg.eigh(k, m, subset_by_index=subset)
    except (np.linalg.LinAlgError, scipy.linalg.LinAlgError) as err:
        raise SolverError(
            f"generalized eigenproblem of {label} ({len(free)} DOF) failed: the mass "
            f"matrix is not positive definite ({err})"
        ) from err
    scale = max(float(np.max(np.abs(values))), 1e-300)
    if values[0] < -NEGATIVE_EIGENVALUE_TOLERANCE * scale:
        raise SolverError(
            f"{label} ({len(free)} DOF) has a negative eigenvalue {values[0]:.3e} (rad/s)^2: "
            "the stiffness with its preload is not positive semi-definite"
        )
    omega = np.sqrt(np.clip(values, 0.0, None))
    shapes = np.zeros((assembled.size, vectors.shape[1]))
    shapes[free] = vectors
    return Modes(omega / (2.0 * np.pi), shapes)


@dataclass(frozen=True)
class RotatingModes:
    frequencies_hz: np.ndarray  # ascending, one per conjugate pair
    shapes: np.ndarray  # complex displacement parts of the modes, columns


def rotating_eigenvalues(
    assembled: Assembled, spin_rate_rad_s: float, label: str = "model", fixed_dofs=()
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eigenvalues lambda (1/s), eigenvectors of the first-order form, and the free DOFs of
    M u'' + 2 Omega G1 u' + (K - Omega^2 C) u = 0 with the ``fixed_dofs`` held."""
    if assembled.coriolis is None or assembled.centrifugal is None:
        raise SolverError(f"{label}: assemble the model with spin_terms=True")
    free = np.setdiff1d(np.arange(assembled.size), sorted({int(d) for d in fixed_dofs}))
    sub = np.ix_(free, free)
    n = len(free)
    k_eff = assembled.stiffness[sub] - spin_rate_rad_s**2 * assembled.centrifugal[sub]
    g = 2.0 * spin_rate_rad_s * assembled.coriolis[sub]
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-k_eff, -g]])
    b = np.block([[np.eye(n), np.zeros((n, n))], [np.zeros((n, n)), assembled.mass[sub]]])
    try:
        values, vectors = scipy.linalg.eig(a, b)
    except (np.linalg.LinAlgError, scipy.linalg.LinAlgError) as err:
        raise SolverError(
            f"rotating-frame eigenproblem of {label} ({n} DOF) failed ({err})"
        ) from err
    return values, vectors, free


def solve_rotating_modes(
    assembled: Assembled,
    spin_rate_rad_s: float,
    label: str = "model",
    count: int | None = None,
    fixed_dofs=(),
) -> RotatingModes:
    """Free vibration seen in the frame spinning at Omega about z:
    M u'' + 2 Omega G1 u' + (K - Omega^2 C) u = 0, solved as a first-order (state-space)
    eigenproblem; each conjugate pair of eigenvalues +-i omega gives one frequency; the
    ``fixed_dofs`` are held. Raises SolverError when the spin terms are missing or a mode grows
    (a real part clearly > 0). A free structure needs a preload in equilibrium with the
    centrifugal field for its rigid-body modes to stay neutral; held supports do not."""
    values, vectors, free = rotating_eigenvalues(assembled, spin_rate_rad_s, label, fixed_dofs)
    n = len(free)
    finite = np.isfinite(values)
    values, vectors = values[finite], vectors[:, finite]
    scale = max(float(np.max(np.abs(values))), 1e-300)
    growth = float(np.max(values.real))
    if growth > ROTATING_GROWTH_TOLERANCE * scale:
        raise SolverError(
            f"{label} ({n} DOF) spinning at {spin_rate_rad_s} rad/s has a growing mode "
            f"(real part {growth:.3e} 1/s): the spinning structure is unstable"
        )
    keep = values.imag >= 0.0
    order = np.argsort(values.imag[keep], kind="stable")
    omega = values.imag[keep][order]
    shapes = np.zeros((assembled.size, len(omega)), dtype=complex)
    shapes[free] = vectors[:n, keep][:, order]
    if count is not None:
        omega, shapes = omega[:count], shapes[:, :count]
    return RotatingModes(omega / (2.0 * np.pi), shapes)
