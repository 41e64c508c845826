"""Thruster loads on the nine-mass rigid-body model of the antenna structure (seed 000, App. C).

Three vertical antenna sticks (parallel to the spin axis z) of length 2s stand at the corners of
an equilateral triangle of circumradius R. Each stick is lumped into three point masses m_s/3
(top, centre and bottom hinge points); 21 massless pin-ended members join them: 6 stick segments,
9 tension-compression cross members (three horizontal triangles) and 6 diagonals. A set of
thrusters accelerates the free body; the inertial reactions (translation plus rotation about the
principal axes through the centre of mass) and the centrifugal spin load make the nodal loads
self-equilibrated, and the 27 nodal equilibrium equations give the 21 member forces.

Node and member numbering follow the thesis (Table C-3, Figure C-2). Forces are tension-positive.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal

import numpy as np

from lss.errors import SolverError

N_NODES = 9
N_MEMBERS = 21
STICK, CROSS, DIAGONAL = "stick", "cross", "diagonal"
MEMBER_TYPES = (STICK, CROSS, DIAGONAL)

# Member i (1-based, thesis numbering) joins nodes MEMBERS[i-1][0] and [1] (1-based node numbers).
# Top level 1, 2, 3; centre level 4, 5, 6; bottom level 7, 8, 9; node k+3 lies below node k.
MEMBERS: tuple[tuple[int, int, str], ...] = (
    (1, 3, CROSS),  # P1
    (1, 2, CROSS),  # P2
    (2, 3, CROSS),  # P3
    (3, 6, STICK),  # P4
    (1, 4, STICK),  # P5
    (2, 5, STICK),  # P6
    (1, 6, DIAGONAL),  # P7
    (2, 4, DIAGONAL),  # P8
    (3, 5, DIAGONAL),  # P9
    (4, 6, CROSS),  # P10
    (4, 5, CROSS),  # P11
    (5, 6, CROSS),  # P12
    (6, 9, STICK),  # P13
    (4, 7, STICK),  # P14
    (5, 8, STICK),  # P15
    (6, 7, DIAGONAL),  # P16
    (4, 8, DIAGONAL),  # P17
    (5, 9, DIAGONAL),  # P18
    (7, 9, CROSS),  # P19
    (7, 8, CROSS),  # P20
    (8, 9, CROSS),  # P21
)

AXES = ("x", "y", "z")
RANK_TOLERANCE = 1e-9
RESIDUAL_TOLERANCE = 1e-9
ZERO_COEFFICIENT = 1e-12  # influence coefficients below this (N/N) are round-off of zeros


@dataclass(frozen=True)
class NineMassModel:
    """Geometry and mass of the lumped model.

    half_stick_length_m: s, half the length of one antenna stick (level spacing).
    circumradius_m: R, distance of each stick from the spin axis.
    stick_mass_kg: m_s, the mass of one stick (each node carries m_s/3).
    """

    half_stick_length_m: float
    circumradius_m: float
    stick_mass_kg: float

    def __post_init__(self):
        for name in ("half_stick_length_m", "circumradius_m", "stick_mass_kg"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)!r}")

    @property
    def node_mass_kg(self) -> float:
        return self.stick_mass_kg / 3.0

    @property
    def total_mass_kg(self) -> float:
        return N_NODES * self.node_mass_kg

    def positions(self) -> np.ndarray:
        """Node coordinates (9 x 3, m); centre of mass at the origin, node 6 on the +y axis."""
        return node_positions(self.half_stick_length_m, self.circumradius_m)

    def inertia_tensor(self) -> np.ndarray:
        """Inertia tensor of the nine point masses about the centre of mass (kg m^2)."""
        r = self.positions()
        m = self.node_mass_kg
        return m * (np.sum(r * r) * np.eye(3) - r.T @ r)


def node_positions(s: float, radius: float) -> np.ndarray:
    """Coordinates of the nine nodes for half stick length ``s`` and circumradius ``radius``."""
    half_side = radius * np.sqrt(3.0) / 2.0
    plan = np.array(
        [
            [-half_side, -radius / 2.0],  # stick through nodes 1, 4, 7
            [half_side, -radius / 2.0],  # stick through nodes 2, 5, 8
            [0.0, radius],  # stick through nodes 3, 6, 9
        ]
    )
    rows = []
    for z in (s, 0.0, -s):
        for x, y in plan:
            rows.append([x, y, z])
    return np.array(rows)


def member_lengths(positions: np.ndarray) -> np.ndarray:
    ends = np.array([(a - 1, b - 1) for a, b, _ in MEMBERS])
    return np.linalg.norm(positions[ends[:, 1]] - positions[ends[:, 0]], axis=1)


def member_types() -> list[str]:
    return [kind for _, _, kind in MEMBERS]


def equilibrium_matrix(positions: np.ndarray) -> np.ndarray:
    """The 27 x 21 matrix A with A @ P = sum of member forces on the nodes (tension positive).

    Row 3*(n-1)+k is the k-direction equilibrium of node n; nodal equilibrium is A @ P = -F.
    """
    a = np.zeros((3 * N_NODES, N_MEMBERS))
    for j, (na, nb, _) in enumerate(MEMBERS):
        d = positions[nb - 1] - positions[na - 1]
        unit = d / np.linalg.norm(d)
        a[3 * (na - 1) : 3 * na, j] = unit  # tension pulls node a towards node b
        a[3 * (nb - 1) : 3 * nb, j] = -unit
    return a


def determinacy(positions: np.ndarray) -> dict:
    """Rank test of the free-floating truss: determinate iff rank(A) = 21 = 3*9 - 6."""
    a = equilibrium_matrix(positions)
    sv = np.linalg.svd(a, compute_uv=False)
    rank = int(np.sum(sv > RANK_TOLERANCE * sv[0]))
    return {
        "equations": a.shape[0],
        "members": a.shape[1],
        "rank": rank,
        "rigid_body_modes": a.shape[0] - rank,
        "statically_determinate": rank == N_MEMBERS and a.shape[0] - rank == 6,
        "smallest_singular_value": float(sv[-1]),
    }


def thrust_array(thrusters: dict[int, tuple[float, float, float]]) -> np.ndarray:
    """Applied thrust (9 x 3, N) from ``{node: (Fx, Fy, Fz)}`` with 1-based node numbers."""
    t = np.zeros((N_NODES, 3))
    for node, force in thrusters.items():
        if not 1 <= node <= N_NODES:
            raise ValueError(f"thruster node {node} is not one of 1..{N_NODES}")
        t[node - 1] += np.asarray(force, dtype=float)
    return t


def rigid_body_reactions(model: NineMassModel, thrust: np.ndarray) -> np.ndarray:
    """Inertial reactions -m (a + alpha x r) of each node to the applied thrust (9 x 3, N).

    Starting from a steady spin about the principal z axis, omega x (I omega) = 0, so Euler's
    equations give I alpha = M exactly; the centrifugal term is added separately.
    """
    r = model.positions()
    force = thrust.sum(axis=0)
    moment = np.cross(r, thrust).sum(axis=0)
    accel = force / model.total_mass_kg
    alpha = np.linalg.solve(model.inertia_tensor(), moment)
    return -model.node_mass_kg * (accel + np.cross(alpha, r))


def centrifugal_loads(model: NineMassModel, spin_rate_rad_s: float) -> np.ndarray:
    """Centrifugal load m Omega^2 r_perp at each node for a spin about z (9 x 3, N)."""
    r = model.positions().copy()
    r[:, 2] = 0.0
    return model.node_mass_kg * spin_rate_rad_s**2 * r


def external_loads(
    model: NineMassModel, thrust: np.ndarray, spin_rate_rad_s: float = 0.0
) -> np.ndarray:
    """Total external load on each node: thrust + inertial reactions + centrifugal (9 x 3, N)."""
    return thrust + rigid_body_reactions(model, thrust) + centrifugal_loads(model, spin_rate_rad_s)


def member_forces(model: NineMassModel, loads: np.ndarray) -> np.ndarray:
    """Solve the 27 local equilibrium equations A P = -F for the 21 member forces (N, tension +).

    Raises SolverError when the truss is not determinate or the loads are not self-equilibrated.
    """
    positions = model.positions()
    a = equilibrium_matrix(positions)
    info = determinacy(positions)
    if not info["statically_determinate"]:
        raise SolverError(
            f"nine-mass truss is not statically determinate (rank {info['rank']} of "
            f"{N_MEMBERS}) for s={model.half_stick_length_m} m, R={model.circumradius_m} m"
        )
    rhs = -np.asarray(loads, dtype=float).reshape(-1)
    p, *_ = np.linalg.lstsq(a, rhs, rcond=None)
    residual = np.linalg.norm(a @ p - rhs)
    scale = max(1.0, np.linalg.norm(rhs))
    if residual > RESIDUAL_TOLERANCE * scale:
        raise SolverError(
            f"nodal loads are not self-equilibrated: equilibrium residual {residual:.3e} N "
            f"(loads norm {np.linalg.norm(rhs):.3e} N) for s={model.half_stick_length_m} m, "
            f"R={model.circumradius_m} m"
        )
    return p


def thruster_member_forces(
    model: NineMassModel, thrusters: dict[int, tuple[float, float, float]], spin_rate_rad_s=0.0
) -> np.ndarray:
    """Member forces for a set of thrusters ``{node: (Fx, Fy, Fz)}`` and a spin rate."""
    loads = external_loads(model, thrust_array(thrusters), spin_rate_rad_s)
    return member_forces(model, loads)


def influence_matrix(model: NineMassModel) -> np.ndarray:
    """Member force per newton of thrust (21 x 27): column 3*(n-1)+k is a unit thrust at node n
    along axis k (with its inertial reactions); by linearity any thruster set superposes."""
    columns = []
    for node in range(1, N_NODES + 1):
        for k in range(3):
            unit = np.zeros(3)
            unit[k] = 1.0
            columns.append(thruster_member_forces(model, {node: tuple(unit)}))
    return np.array(columns).T


def spin_preload(model: NineMassModel, spin_rate_rad_s: float) -> np.ndarray:
    """Member forces from the centrifugal load alone (N, tension +)."""
    return member_forces(model, centrifugal_loads(model, spin_rate_rad_s))


@dataclass(frozen=True)
class WorstCase:
    member: int  # 1-based member number
    kind: str
    force_n: float  # most compressive (most negative) force
    signs: tuple[int, ...]  # -1, 0, +1 per candidate thruster (node, axis)
    thrusters: tuple[tuple[int, int], ...]  # candidate thrusters as (node, axis index)


def worst_compression(
    influence: np.ndarray,
    thrust_n: float,
    thrusters: list[tuple[int, int]],
    preload_n: np.ndarray | None = None,
    max_firing: int | None = None,
) -> list[WorstCase]:
    """Exact most compressive force in each member over every combination of the candidate
    thrusters, each off, +T or -T, with at most ``max_firing`` of them on (default: all).

    The force is linear in the thrusts, so over the box {-T, 0, +T}^k its minimum fires each
    thruster against the sign of its influence coefficient: min = P0 - T sum|c|. With at most m
    thrusters on, the m largest |c| are fired. Thrusters with a zero coefficient stay off.
    """
    columns = [3 * (node - 1) + axis for node, axis in thrusters]
    coeff = influence[:, columns]
    base = np.zeros(N_MEMBERS) if preload_n is None else np.asarray(preload_n, dtype=float)
    limit = len(columns) if max_firing is None else int(max_firing)
    if limit < 1:
        raise ValueError(f"max_firing must be at least 1, got {max_firing!r}")
    cases = []
    kinds = member_types()
    for j in range(N_MEMBERS):
        c = np.where(np.abs(coeff[j]) > ZERO_COEFFICIENT, coeff[j], 0.0)
        keep = np.argsort(-np.abs(c), kind="stable")[:limit]
        fired = np.zeros_like(c)
        fired[keep] = c[keep]
        signs = tuple(int(v) for v in -np.sign(fired))
        force = base[j] - thrust_n * float(np.sum(np.abs(fired)))
        cases.append(WorstCase(j + 1, kinds[j], force, signs, tuple(thrusters)))
    return cases


def envelope_by_count(
    influence: np.ndarray,
    thrust_n: float,
    thrusters: list[tuple[int, int]],
    preload_n: np.ndarray | None = None,
) -> np.ndarray:
    """Most compressive force of each member (21 x k) with at most 1, 2, ..., k thrusters on."""
    columns = [3 * (node - 1) + axis for node, axis in thrusters]
    mags = np.sort(np.abs(influence[:, columns]), axis=1)[:, ::-1]
    base = np.zeros(N_MEMBERS) if preload_n is None else np.asarray(preload_n, dtype=float)
    return base[:, None] - thrust_n * np.cumsum(mags, axis=1)


def combination(signs_by_node: dict[int, tuple[int, int, int]], thrust_n: float) -> dict:
    """Thrusters ``{node: (Fx, Fy, Fz)}`` from direction signs (-1, 0, +1) per axis."""
    return {n: tuple(thrust_n * float(s) for s in signs) for n, signs in signs_by_node.items()}


def worst_compression_by_enumeration(
    influence: np.ndarray,
    thrust_n: float,
    thrusters: list[tuple[int, int]],
    preload_n: np.ndarray | None = None,
) -> np.ndarray:
    """Brute-force minimum member force over all 3^k thruster states (for checks, small k)."""
    columns = [3 * (node - 1) + axis for node, axis in thrusters]
    coeff = influence[:, columns]
    states = np.array(list(itertools.product((-1, 0, 1), repeat=len(columns))), dtype=float)
    forces = thrust_n * coeff @ states.T
    if preload_n is not None:
        forces = forces + np.asarray(preload_n, dtype=float)[:, None]
    return forces.min(axis=1)


def worst_by_type(cases: list[WorstCase]) -> dict[str, WorstCase]:
    """The governing (most compressive) case of each member type."""
    best: dict[str, WorstCase] = {}
    for case in cases:
        if case.kind not in best or case.force_n < best[case.kind].force_n - 1e-12:
            best[case.kind] = case
    return best


def all_thrusters(nodes=range(1, N_NODES + 1)) -> list[tuple[int, int]]:
    return [(node, axis) for node in nodes for axis in range(3)]


def _solve_restrained(stiffness, force, dofs_per_node, restraints, cond_limit, what, model):
    """Displacements of a structure with the restrained DOFs held at zero (restraints: node
    number -> restrained axes), and the free DOFs; a stiffness too ill-conditioned to solve
    raises SolverError."""
    fixed = {
        dofs_per_node * (node - 1) + axis for node, axes in restraints.items() for axis in axes
    }
    free = [i for i in range(len(force)) if i not in fixed]
    k_ff = stiffness[np.ix_(free, free)]
    cond = np.linalg.cond(k_ff)
    if not np.isfinite(cond) or cond > cond_limit:
        raise SolverError(
            f"{what} is singular (condition {cond:.3e}) with restraints {restraints} "
            f"for s={model.half_stick_length_m} m, R={model.circumradius_m} m"
        )
    u = np.zeros(len(force))
    u[free] = np.linalg.solve(k_ff, force[free])
    return u, free


def stiffness_member_forces(
    model: NineMassModel,
    loads: np.ndarray,
    restraints: dict[int, tuple[int, ...]],
    axial_stiffness_n: float = 1.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Independent displacement-method solve of the pin-jointed truss (the thesis's FE check).

    ``restraints`` maps a 1-based node to the axes (0, 1, 2) fixed there; loads in restrained
    directions are not applied and come back as reactions. Returns (member forces, reactions
    9 x 3). For a determinate truss the forces do not depend on the axial stiffness EA.
    """
    positions = model.positions()
    a = equilibrium_matrix(positions)
    lengths = member_lengths(positions)
    # Compatibility: elongation = -A^T u; member force = EA/L * elongation; K = A diag(EA/L) A^T.
    k_members = axial_stiffness_n / lengths
    stiffness = a @ np.diag(k_members) @ a.T
    f = np.asarray(loads, dtype=float).reshape(-1)
    u, free = _solve_restrained(stiffness, f, 3, restraints, 1e12, "stiffness matrix", model)
    forces = -k_members * (a.T @ u)
    # Support forces: they stand in for the loads that were not applied in restrained directions.
    reactions = stiffness @ u
    reactions[free] = 0.0
    return forces, reactions.reshape(N_NODES, 3)


def design_loads(
    convention: str,
    factor: float,
    thesis_worst_n: dict[str, float],
    exact_worst_n: dict[str, float],
) -> dict:
    """Compressive design loads per member type (positive N).

    ``thesis``: the factor times the worst case of the thesis's restricted search;
    ``exact``: the exact worst case over all thruster combinations (factor applied as well, so a
    factor of 1 gives the bare envelope).
    """
    if convention not in ("thesis", "exact"):
        raise ValueError(f"unknown design-load convention {convention!r}")
    source = thesis_worst_n if convention == "thesis" else exact_worst_n
    out = {"convention": convention, "factor": float(factor)}
    for kind in MEMBER_TYPES:
        out[f"{kind}_n"] = float(factor * max(0.0, -source[kind]))
    return out


def rotational_reaction_per_newton(
    model: NineMassModel,
    thrust_node: int,
    direction: tuple[float, float, float],
    node: int,
    axis: int,
) -> float:
    """Magnitude of one node's inertial reaction to the moment component about one principal axis
    (Eqs. C.7, C.9, C.11, C.13), per newton of thrust along ``direction`` at ``thrust_node``:
    (m_s/3) * (distance of the node from the axis) * |M_u| / I_u."""
    r = model.positions()
    unit = np.asarray(direction, dtype=float)
    moment = np.cross(r[thrust_node - 1], unit)[axis]
    inertia = model.inertia_tensor()[axis, axis]
    others = [k for k in range(3) if k != axis]
    arm = float(np.hypot(*r[node - 1, others]))
    return model.node_mass_kg * arm * abs(moment) / inertia


def moment_arm(model: NineMassModel, node: int, axis: int) -> float:
    """Distance (m) of a node from a principal axis through the centre of mass."""
    r = model.positions()[node - 1]
    others = [k for k in range(3) if k != axis]
    return float(np.hypot(*r[others]))


def figure_angles_deg(s: float, radius: float) -> dict[int, float]:
    """The four angles of the thesis's Fig. 4-2 (degrees), as we read the lost figure:
    1: corner-to-centroid line against a cross member (plan view);
    2: atan(R/s), a stick end seen from the centre of mass (side view);
    3: a diagonal against the horizontal, atan(s / side);
    4: atan(half side / s), a stick end seen from the centre of mass (front view)."""
    half_side = radius * np.sqrt(3.0) / 2.0
    return {
        1: float(np.degrees(np.arctan2(radius / 2.0, half_side))),
        2: float(np.degrees(np.arctan2(radius, s))),
        3: float(np.degrees(np.arctan2(s, 2.0 * half_side))),
        4: float(np.degrees(np.arctan2(half_side, s))),
    }


# --- how a hand computation may have rounded (reading the thesis's printed tables) ------------

ROUNDING_RULES = ("none", "decimals", "truncate", "significant")


def round_value(value: float, rule: str, digits: int) -> float:
    """``value`` rounded half away from zero to ``digits`` decimals (``decimals``), cut toward
    zero to ``digits`` decimals (``truncate``), rounded to ``digits`` significant digits
    (``significant``), or left alone (``none``). Decimal arithmetic on the shortest repr, so that
    a printed tie (0.9575 to 3 decimals) rounds as on paper."""
    if rule == "none":
        return float(value)
    if rule not in ROUNDING_RULES:
        raise ValueError(f"unknown rounding rule {rule!r}; expected one of {ROUNDING_RULES}")
    if value == 0:
        return 0.0
    exact = Decimal(repr(float(value)))
    if rule == "significant":
        if digits < 1:
            raise ValueError(f"significant digits must be at least 1, got {digits}")
        exponent = exact.adjusted() - digits + 1
    else:
        exponent = -int(digits)
    mode = ROUND_DOWN if rule == "truncate" else ROUND_HALF_UP
    return float(exact.quantize(Decimal(1).scaleb(exponent), rounding=mode))


def superposed_member_force(
    influence: np.ndarray,
    member: int,
    thrusters: dict[int, tuple[float, float, float]],
    part_rule: str = "none",
    part_digits: int = 0,
) -> float:
    """Force in ``member`` (1-based) for ``thrusters`` ``{node: (Fx, Fy, Fz)}`` as Appendix C
    describes the combined case: the load of each single thruster (influence coefficient times
    its thrust), each first rounded by ``part_rule`` to ``part_digits`` (see
    :func:`round_value`), then summed. With ``part_rule="none"`` it is the exact superposition."""
    total = 0.0
    for node, force in thrusters.items():
        for k, value in enumerate(force):
            if value:
                part = float(influence[member - 1, 3 * (node - 1) + k]) * float(value)
                total += round_value(part, part_rule, part_digits)
    return total


def frame_member_forces(
    model: NineMassModel,
    loads: np.ndarray,
    restraints: dict[int, tuple[int, ...]],
    sections: dict,
    theory: str = "euler_bernoulli",
) -> np.ndarray:
    """Axial member forces (N, tension +) when the 21 members are beams rigidly joined at the
    nodes (6 degrees of freedom a node), a reading of the thesis's beam-element FE model.

    ``sections`` maps a member type (stick, cross, diagonal) to a :class:`lss.femodal.Section`;
    ``restraints`` and ``loads`` are as in :func:`stiffness_member_forces` (forces only, no
    applied moments). The joint rotations are free; the six translational restraints hold the
    rigid body. With vanishing bending stiffness the forces tend to the pin-jointed truss's.
    """
    # imported here: only this reading needs the beam element (and scipy)
    from lss import femodal

    positions = model.positions()
    size = 6 * N_NODES
    stiffness = np.zeros((size, size))
    elements = []
    for a, b, kind in MEMBERS:
        axis = positions[b - 1] - positions[a - 1]
        local = femodal.local_stiffness(sections[kind], float(np.linalg.norm(axis)), "beam", theory)
        transform = np.kron(np.eye(4), femodal.rotation_matrix(axis))
        dofs = [6 * (a - 1) + i for i in range(6)] + [6 * (b - 1) + i for i in range(6)]
        stiffness[np.ix_(dofs, dofs)] += transform.T @ local @ transform
        elements.append((dofs, transform, local))
    force = np.zeros(size)
    for i in range(N_NODES):
        force[6 * i : 6 * i + 3] = loads[i]
    u, _ = _solve_restrained(stiffness, force, 6, restraints, 1e15, "frame stiffness matrix", model)
    # end forces in local axes; the axial force is minus the first node's local x force
    return np.array([-(local @ (transform @ u[dofs]))[0] for dofs, transform, local in elements])
