"""Free vibration of the antenna structure's members and of the whole structure (seed 000, ch. 5).

Members by conventional analysis: a simply supported uniform beam (Eqs 5.1, 5.2), a string under
tension (Eqs 5.3, 5.4), and the exact frequencies of a beam under tension and of a Timoshenko
beam, to show what the simple formulas leave out. The structure by finite elements
(:mod:`lss.femodal`) on the nine-joint geometry and member numbering of :mod:`lss.loads`: one
element per member (the thesis's 27-DOF model), members cut into several elements (its 162-DOF
model), and the structure as designed upstream, spinning or not.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from decimal import ROUND_DOWN, Decimal

import numpy as np

from lss import femodal
from lss.errors import SolverError
from lss.loads import CROSS, MEMBERS, STICK, node_positions

TENSION = "tension"
N_RIGID_BODY_MODES = 6


# --------------------------------------------------------------------------- conventional analysis


def beam_frequencies_hz(
    bending_stiffness_n_m2: float, mass_per_length_kg_per_m: float, length_m: float, count: int
) -> np.ndarray:
    """Eq 5.1: f_r = (r pi)^2 sqrt(EI / (m l^4)) / 2 pi, r = 1..count (simply supported)."""
    r = np.arange(1, count + 1)
    omega = (r * np.pi) ** 2 * np.sqrt(
        bending_stiffness_n_m2 / (mass_per_length_kg_per_m * length_m**4)
    )
    return omega / (2.0 * np.pi)


def beam_mode_shape(mass_per_length_kg_per_m: float, length_m: float, r: int, x_m):
    """Eq 5.2: Y_r(x) = sqrt(2 / (m l)) sin(r pi x / l), normalised to int m Y^2 dx = 1."""
    x = np.asarray(x_m, dtype=float)
    return np.sqrt(2.0 / (mass_per_length_kg_per_m * length_m)) * np.sin(r * np.pi * x / length_m)


def string_frequencies_hz(
    tension_n: float, mass_per_length_kg_per_m: float, length_m: float, count: int
) -> np.ndarray:
    """Eq 5.3: f_r = r pi sqrt(T / (m l^2)) / 2 pi, r = 1..count."""
    if tension_n <= 0:
        raise ValueError(f"a string needs a positive tension, got {tension_n!r} N")
    r = np.arange(1, count + 1)
    return r * np.pi * np.sqrt(tension_n / (mass_per_length_kg_per_m * length_m**2)) / (2 * np.pi)


def tensioned_beam_frequencies_hz(
    bending_stiffness_n_m2: float,
    tension_n: float,
    mass_per_length_kg_per_m: float,
    length_m: float,
    count: int,
) -> np.ndarray:
    """Exact simply supported beam under axial tension T: w^2 m = EI k^4 + T k^2, k = r pi / l.

    It contains both limits: T = 0 gives Eq 5.1, EI = 0 gives Eq 5.3."""
    k = np.arange(1, count + 1) * np.pi / length_m
    omega2 = (bending_stiffness_n_m2 * k**4 + tension_n * k**2) / mass_per_length_kg_per_m
    if np.any(omega2 < 0):
        raise SolverError(
            f"beam of EI={bending_stiffness_n_m2} N m^2, l={length_m} m buckles under the axial "
            f"force {tension_n} N (tension positive)"
        )
    return np.sqrt(omega2) / (2 * np.pi)


def timoshenko_frequencies_hz(section: femodal.Section, length_m: float, count: int) -> np.ndarray:
    """Exact simply supported Timoshenko beam (shear deformation and rotary inertia), lower
    branch of EI k^4 - m w^2 - (J + EI m / (G A_s)) k^2 w^2 + J m / (G A_s) w^4 = 0, with
    J the rotary inertia per length and m the mass per length."""
    k = np.arange(1, count + 1) * np.pi / length_m
    ei = section.bending_stiffness_n_m2
    m = section.mass_per_length_kg_per_m
    rot = section.rotary_inertia_kg_m
    gas = section.shear_modulus_pa * section.area_m2 / section.shear_area_ratio_1
    a = rot * m / gas
    b = -(m + (rot + ei * m / gas) * k**2)
    c = ei * k**4
    # Lower root of a w^4 + b w^2 + c = 0 in the cancellation-free form 2c / (-b + sqrt(D)).
    omega2 = 2 * c / (-b + np.sqrt(b * b - 4 * a * c))
    return np.sqrt(omega2) / (2 * np.pi)


def cut_to_decimals(value: float, decimals: int) -> float:
    """``value`` cut (truncated towards zero, not rounded) to ``decimals`` decimal places, as a
    figure quoted by dropping digits; the decimal expansion of repr(value) is cut, so that
    binary round-off cannot move the result by one unit."""
    quantum = Decimal(1).scaleb(-int(decimals))
    return float(Decimal(repr(float(value))).quantize(quantum, rounding=ROUND_DOWN))


def harmonic_rule_hz(fundamental_hz: float, harmonic_factor: float) -> float:
    """The 'predicted' frequency of Table 5-5: a member's fundamental times r^2."""
    return float(harmonic_factor * fundamental_hz)


# --------------------------------------------------------------------------- structure models


@dataclass(frozen=True)
class StructureModel:
    """A finite-element model of the antenna structure, ready to solve."""

    assembled: femodal.Assembled
    members: tuple[femodal.Member, ...]
    groups: tuple[str, ...]  # member type of each member
    n_joints: int

    @property
    def dof(self) -> int:
        return self.assembled.size


def nine_joint_members(
    sections: dict[str, femodal.Section],
    divisions: dict[str, int],
    pinned: bool = True,
    axial_forces_n: dict[str, float] | None = None,
    kind: str = "beam",
    single_element_mass: str = "",
) -> list[femodal.Member]:
    """The 21 members of the thesis's numbering (lss.loads.MEMBERS), 0-based joints. Members
    that are one element take the mass matrix ``single_element_mass`` when it is given (the
    model's otherwise)."""
    forces = axial_forces_n or {}
    ends = (True, True) if pinned else (False, False)
    return [
        femodal.Member(
            a - 1,
            b - 1,
            sections[group],
            divisions=int(divisions.get(group, 1)),
            kind=kind,
            pinned=ends,
            axial_force_n=float(forces.get(group, 0.0)),
            group=group,
            mass=single_element_mass if int(divisions.get(group, 1)) == 1 else "",
        )
        for a, b, group in MEMBERS
    ]


def nine_joint_model(
    half_stick_length_m: float,
    circumradius_m: float,
    sections: dict[str, femodal.Section],
    divisions: dict[str, int] | None = None,
    pinned: bool = True,
    theory: str = "euler_bernoulli",
    mass: str = "consistent",
    translations_only: bool = True,
    axial_forces_n: dict[str, float] | None = None,
    single_element_mass: str = "",
    master_every: int = 1,
) -> StructureModel:
    """The thesis's model: nine joints, 21 members (sticks, cross members, diagonals); the
    members that are one element may take a mass matrix of their own (``single_element_mass``,
    see :func:`nine_joint_members`); with ``master_every`` = k > 1 only every k-th interior node
    of a member keeps its translations (Guyan master DOFs, see :func:`lss.femodal.assemble`)."""
    joints = node_positions(half_stick_length_m, circumradius_m)
    members = nine_joint_members(
        sections, divisions or {}, pinned, axial_forces_n, single_element_mass=single_element_mass
    )
    asm = femodal.assemble(
        joints,
        members,
        theory=theory,
        mass=mass,
        translations_only=translations_only,
        master_every=master_every,
    )
    return StructureModel(asm, tuple(members), tuple(m.group for m in members), len(joints))


def designed_model(
    half_stick_length_m: float,
    circumradius_m: float,
    sections: dict[str, femodal.Section],
    divisions: dict[str, int],
    cord_level_fractions: tuple[float, ...],
    spin_tension_n: float,
    theory: str = "euler_bernoulli",
    mass: str = "consistent",
    translations_only: bool = True,
    spin_rate_rad_s: float = 0.0,
    spin_terms: bool = False,
) -> StructureModel:
    """The structure as designed: the nine joints plus joints on each stick at the levels of the
    tension-only cords (z = fraction * s), the sticks hinged at every joint, the cords present
    only when the spin tensions them (a slack cord carries nothing). At a spin rate the cross
    members and cords carry ``spin_tension_n`` through their geometric stiffness. The rotating
    frame's own terms (centrifugal softening -Omega^2 m and Coriolis coupling) are assembled when
    ``spin_terms`` is set, for :func:`lss.femodal.solve_rotating_modes`."""
    base = node_positions(half_stick_length_m, circumradius_m)
    n_main = len(base)
    joints = [p for p in base]
    stick_chains = [[0, 3, 6], [1, 4, 7], [2, 5, 8]]  # top, centre, bottom joints of each stick
    level_joints = {}
    for fraction in sorted(cord_level_fractions, reverse=True):
        z = fraction * half_stick_length_m
        if not -half_stick_length_m < z < half_stick_length_m or z == 0.0:
            raise ValueError(f"a cord level must lie strictly inside a stick half, got z={z} m")
        for stick, chain in enumerate(stick_chains):
            xy = base[chain[0], :2]
            joints.append(np.array([xy[0], xy[1], z]))
            level_joints[(fraction, stick)] = len(joints) - 1
    joints = np.array(joints)
    spinning = spin_rate_rad_s > 0.0
    members: list[femodal.Member] = []
    ends = (True, True)

    def add(a, b, group, force=0.0, kind="beam", pinned=ends):
        members.append(
            femodal.Member(
                a,
                b,
                sections[group],
                divisions=int(divisions.get(group, 1)),
                kind=kind,
                pinned=pinned,
                axial_force_n=force,
                group=group,
            )
        )

    for a, b, group in MEMBERS:
        if group == STICK:
            continue
        add(a - 1, b - 1, group, spin_tension_n if (spinning and group == CROSS) else 0.0)
    for stick, chain in enumerate(stick_chains):
        stations = sorted(
            [(base[n, 2], n) for n in chain]
            + [(joints[j, 2], j) for (f, s), j in level_joints.items() if s == stick],
            reverse=True,
        )
        for (_, upper), (_, lower) in itertools.pairwise(stations):
            # Hinged at the nine main joints; continuous through a cord level, whose cords
            # are slack at rest and could not hold a hinge there.
            add(upper, lower, STICK, pinned=(upper < n_main, lower < n_main))
    if spinning:
        for fraction in sorted(cord_level_fractions, reverse=True):
            ring = [level_joints[(fraction, s)] for s in range(3)]
            for a, b in ((ring[0], ring[2]), (ring[0], ring[1]), (ring[1], ring[2])):
                add(a, b, TENSION, spin_tension_n, kind="bar")
    asm = femodal.assemble(
        joints,
        members,
        theory=theory,
        mass=mass,
        translations_only=translations_only,
        spin_terms=spin_terms,
    )
    return StructureModel(asm, tuple(members), tuple(m.group for m in members), len(joints))


# A free structure's rigid-body modes have zero eigenvalues w^2. A backward-stable solver returns
# them as round-off of about n * eps * w_max^2 (n DOF, eps = 2.2e-16: 1e-14 of w_max^2 for 27
# DOF, 1e-13 for 500), of a sign and size that depend on the BLAS kernel; the lowest elastic
# modes of the models here lie above 1e-7 of it. Eigenvalues below this share are zero.
RIGID_BODY_EIGENVALUE_SHARE = 1e-11


# Relative precision of a finite-element frequency on any machine: the eigenvalue's error is
# about its condition (w_max^2 / w^2) times eps, measured across OpenBLAS kernels up to 2e-9
# for the lowest modes of the models here. A relative change of a frequency below it is zero.
FREQUENCY_PRECISION = 1e-8
# Relative precision of a mode shape's components (against its largest) on any machine: measured
# across OpenBLAS kernels up to 2e-11 for the drawn modes; a component below it is zero.
SHAPE_PRECISION = 1e-9


def largest_eigenvalue_bound(assembled: femodal.Assembled) -> float:
    """A lower bound of K phi = w^2 M phi's largest eigenvalue (rad/s)^2 that needs no solve:
    the largest Rayleigh quotient K_ii / M_ii of a single DOF."""
    k, m = np.diag(assembled.stiffness), np.diag(assembled.mass)
    held = m > 0
    return float(np.max(k[held] / m[held])) if np.any(held) else 0.0


def solve(model: StructureModel, label: str, count: int | None = None) -> femodal.Modes:
    """The lowest ``count`` modes (all by default) of a structure model; the frequencies of
    rigid-body modes are exactly zero (see :data:`RIGID_BODY_EIGENVALUE_SHARE`), and the shapes
    of equal frequencies are those of :func:`canonical_shapes`."""
    modes = femodal.solve_modes(model.assembled, label, count=count)
    omega2 = (2.0 * np.pi * modes.frequencies_hz) ** 2
    scale = max(largest_eigenvalue_bound(model.assembled), float(np.max(omega2, initial=0.0)))
    rigid = omega2 <= RIGID_BODY_EIGENVALUE_SHARE * scale
    frequencies = np.where(rigid, 0.0, modes.frequencies_hz)
    return femodal.Modes(
        frequencies, canonical_shapes(frequencies, modes.shapes, model.assembled.mass)
    )


def equal_frequency_groups(frequencies_hz: np.ndarray) -> list[range]:
    """Runs of ascending frequencies equal to :data:`FREQUENCY_PRECISION` (zeros included)."""
    groups, start = [], 0
    for k in range(1, len(frequencies_hz) + 1):
        if k == len(frequencies_hz) or (
            frequencies_hz[k] - frequencies_hz[k - 1] > FREQUENCY_PRECISION * frequencies_hz[k]
        ):
            groups.append(range(start, k))
            start = k
    return groups


def canonical_shapes(frequencies_hz: np.ndarray, shapes: np.ndarray, mass: np.ndarray):
    """Mode shapes that do not depend on the solver's round-off.

    A mode's sign, and the basis of a space of equal frequencies (the rigid-body modes, the
    pairs of a three-fold symmetric structure), are arbitrary: the solver's choice changes with
    the BLAS kernel. Each space is spanned instead by the M-projections of fixed probe vectors
    onto it, made M-orthonormal in turn: the same shapes, to round-off, on any machine.
    """
    shapes = np.array(shapes, dtype=float)
    probes = np.random.default_rng(0).standard_normal((shapes.shape[0], shapes.shape[1]))
    for group in equal_frequency_groups(frequencies_hz):
        cols = list(group)
        basis = shapes[:, cols]
        # projections of the first probes onto the space, M-orthonormalised (Cholesky)
        spanned = basis @ (basis.T @ (mass @ probes[:, : len(cols)]))
        gram = spanned.T @ mass @ spanned
        lower = np.linalg.cholesky(0.5 * (gram + gram.T))
        shapes[:, cols] = np.linalg.solve(lower, spanned.T).T
    return shapes


def rigid_body_count(modes: femodal.Modes) -> int:
    """How many of the modes :func:`solve` found are rigid-body modes (zero frequency)."""
    return int(np.count_nonzero(modes.frequencies_hz == 0.0))


def solve_rotating(
    model: StructureModel, spin_rate_rad_s: float, label: str, count: int | None = None
) -> femodal.RotatingModes:
    """The lowest ``count`` modes of a structure model seen in its spinning frame."""
    return femodal.solve_rotating_modes(model.assembled, spin_rate_rad_s, label, count=count)


# --------------------------------------------------------------------------- mode classification


@dataclass(frozen=True)
class ModeInfo:
    number: int  # 1-based mode number
    frequency_hz: float
    joint_share: float  # fraction of the modal kinetic energy in the joints' translations
    dominant_group: str  # member type whose interior nodes carry most of the rest
    structural: bool


def classify(
    model: StructureModel, modes: femodal.Modes, structural_share: float, count: int | None = None
) -> list[ModeInfo]:
    """Split the kinetic energy of each mode (phi^T M phi = 1) between the joints and the
    interiors of each member type; a mode is structural when the joints carry at least
    ``structural_share`` of it, otherwise it belongs to the member type that moves most."""
    asm = model.assembled
    n = len(modes.frequencies_hz) if count is None else min(count, len(modes.frequencies_hz))
    owner = {}
    for group, chain in zip(model.groups, asm.member_nodes, strict=True):
        for node in chain[1:-1]:
            owner[node] = group
    joint_dofs = asm.node_dofs[: model.n_joints].ravel()
    group_dofs: dict[str, list[int]] = {}
    for node, group in owner.items():
        group_dofs.setdefault(group, []).extend(int(d) for d in asm.node_dofs[node])
    out = []
    for k in range(n):
        phi = modes.shapes[:, k]
        energy = np.real(np.conj(phi) * (asm.mass @ phi))  # complex in the rotating frame
        total = float(np.sum(energy))
        joint = float(np.sum(energy[joint_dofs])) / total
        shares = {g: float(np.sum(energy[d])) / total for g, d in group_dofs.items()}
        dominant = max(sorted(shares), key=lambda g: shares[g]) if shares else ""
        structural = k >= N_RIGID_BODY_MODES and joint >= structural_share
        out.append(
            ModeInfo(
                k + 1,
                float(modes.frequencies_hz[k]),
                joint,
                dominant if not structural else "structure",
                structural,
            )
        )
    return out


def first_modes_of(infos: list[ModeInfo], group: str, harmonic_gap: float) -> list[ModeInfo]:
    """The first mode of each successive cluster (harmonic) of a member type's modes: a new
    cluster starts where the frequency rises by more than ``harmonic_gap`` (relative)."""
    mine = [m for m in infos if m.number > N_RIGID_BODY_MODES and m.dominant_group == group]
    firsts = []
    last = None
    for m in mine:
        if last is None or m.frequency_hz > last * (1.0 + harmonic_gap):
            firsts.append(m)
        last = m.frequency_hz
    return firsts


def member_section(
    youngs_modulus_pa: float,
    poissons_ratio: float,
    area_m2: float,
    inertia_m4: float,
    mass_per_length_kg_per_m: float,
    structural_mass_per_length_kg_per_m: float,
    shear_area_ratio_1: float,
) -> femodal.Section:
    """A member as designed: the rotary inertia per length is the structural mass per length
    times the section's I / A (the carried mass, antenna elements, is taken on the axis)."""
    return femodal.Section(
        youngs_modulus_pa=youngs_modulus_pa,
        shear_modulus_pa=youngs_modulus_pa / (2.0 * (1.0 + poissons_ratio)),
        area_m2=area_m2,
        inertia_m4=inertia_m4,
        mass_per_length_kg_per_m=mass_per_length_kg_per_m,
        rotary_inertia_kg_m=structural_mass_per_length_kg_per_m * inertia_m4 / area_m2,
        shear_area_ratio_1=shear_area_ratio_1,
    )


def simply_supported_beam_fe(
    section: femodal.Section,
    length_m: float,
    elements: int,
    theory: str = "euler_bernoulli",
    mass: str = "consistent",
    count: int = 4,
) -> np.ndarray:
    """The lowest ``count`` frequencies (Hz) of a straight beam of ``elements`` beam elements
    whose end translations are held (simply supported: the ends turn freely), as the thesis's
    25-element test case."""
    joints = np.array([[0.0, 0.0, 0.0], [length_m, 0.0, 0.0]])
    member = femodal.Member(0, 1, section, divisions=int(elements), pinned=(True, True))
    asm = femodal.assemble(
        joints,
        [member],
        theory=theory,
        mass=mass,
        translations_only=mass in femodal.ROTATIONLESS_MASS_KINDS,
    )
    fixed = list(asm.node_dofs[0]) + list(asm.node_dofs[1])
    modes = femodal.solve_modes(asm, "simply supported test beam", fixed_dofs=fixed, count=count)
    return modes.frequencies_hz


def thesis_sections(
    props: dict[str, tuple[float, float]],
    youngs_modulus_pa: float,
    density_kg_per_m3: float,
    poissons_ratio: float,
    shear_area_ratio: float,
) -> dict[str, femodal.Section]:
    """Sections of a thesis table: ``props[type] = (A, I)``, one material."""
    return {
        group: femodal.Section.from_material(
            youngs_modulus_pa, density_kg_per_m3, poissons_ratio, a, i, shear_area_ratio
        )
        for group, (a, i) in props.items()
    }


def thin_tube_properties(diameter_m: float, wall_m: float) -> tuple[float, float]:
    """Area and moment of inertia of a thin-walled round tube (seed 000 Eqs 2.7b-2.8):
    A = pi H t, I = A H^2 / 8."""
    if not (diameter_m > 0 and wall_m > 0):
        raise ValueError(f"a tube needs a positive diameter and wall, got {diameter_m}, {wall_m}")
    area = np.pi * diameter_m * wall_m
    return float(area), float(area * diameter_m**2 / 8.0)


@dataclass(frozen=True)
class TrussColumn:
    """A three-longeron double-laced truss column as seed 000 sec. 4.4.1 describes it: solid
    rods, b bays of diagonals at angle phi, longerons H apart, mass m with its joints."""

    longeron_radius_m: float
    spacing_m: float
    diagonal_radius_m: float
    bays: float
    phi_deg: float
    length_m: float
    mass_kg: float


def truss_section_candidates(
    column: TrussColumn, density_kg_per_m3: float, joint_mass_fraction: float
) -> tuple[dict[str, float], dict[str, float]]:
    """The plausible areas and moments of inertia (m^2, m^4) that a beam element standing for
    the truss column could take, by name: the three longerons (A = 3 pi r_l^2, and Eq 4.4's
    I_c = A_l H^2 / 2, with or without the rods' own inertia), the longerons with the 6 b
    diagonals (l_d = l / (b sin phi)) smeared along the column, and the area of the printed mass
    (with or without the Eq 4.8 joints); each smeared area also as I = A H^2 / 6 (its material
    at the longerons' positions)."""
    c = column
    a_l = np.pi * c.longeron_radius_m**2
    diag_length = c.length_m / (c.bays * np.sin(np.radians(c.phi_deg)))
    smeared = 6.0 * c.bays * np.pi * c.diagonal_radius_m**2 * diag_length / c.length_m
    areas = {
        "longerons": 3.0 * a_l,
        "longerons and smeared diagonals": 3.0 * a_l + smeared,
        "printed mass without joints": c.mass_kg
        / ((1.0 + joint_mass_fraction) * density_kg_per_m3 * c.length_m),
        "printed mass": c.mass_kg / (density_kg_per_m3 * c.length_m),
    }
    inertias = {
        "longerons, Eq 4.4": a_l * c.spacing_m**2 / 2.0,
        "longerons with their own inertia": a_l * c.spacing_m**2 / 2.0
        + 3.0 * np.pi * c.longeron_radius_m**4 / 4.0,
    }
    for name, area in areas.items():
        if name != "longerons":
            inertias[f"{name}, at the longerons"] = area * c.spacing_m**2 / 6.0
    return {k: float(v) for k, v in areas.items()}, {k: float(v) for k, v in inertias.items()}


def thesis_member_lengths(half_stick_length_m: float, circumradius_m: float) -> dict[str, float]:
    """Member lengths of the nine-joint geometry by type (m)."""
    side = circumradius_m * np.sqrt(3.0)
    return {
        STICK: half_stick_length_m,
        CROSS: float(side),
        "diagonal": float(np.hypot(side, half_stick_length_m)),
    }


def member_in_spinning_frame(
    section: femodal.Section,
    end_a: np.ndarray,
    end_b: np.ndarray,
    divisions: int,
    axial_force_n: float,
    spin_rate_rad_s: float,
    count: int,
    theory: str = "euler_bernoulli",
    mass: str = "consistent",
    kind: str = "beam",
) -> tuple[np.ndarray, np.ndarray]:
    """Lateral frequencies (Hz) of one member with held (hinged) ends, at rest and as seen in the
    frame spinning at Omega about z (Coriolis and centrifugal terms of its own mass; the heavy
    sticks hold its ends). Returns (at rest, spinning), ``count`` each."""
    joints = np.array([end_a, end_b], dtype=float)
    member = femodal.Member(
        0,
        1,
        section,
        divisions=divisions,
        kind=kind,
        pinned=(True, True),
        axial_force_n=axial_force_n,
    )
    asm = femodal.assemble(
        joints, [member], theory=theory, mass=mass, translations_only=True, spin_terms=True
    )
    fixed = list(asm.node_dofs[0]) + list(asm.node_dofs[1])
    rest = femodal.solve_modes(asm, "member at rest", fixed_dofs=fixed, count=count).frequencies_hz
    spinning = femodal.solve_rotating_modes(
        asm, spin_rate_rad_s, "member in the spinning frame", count=count, fixed_dofs=fixed
    ).frequencies_hz
    return rest, spinning
