"""The design's structure: stick sizing, thruster loads and support-truss members.

The user's :class:`studies.design_inputs.Design` is analysed with the physics library the
reproduction's stages use (:mod:`lss.sizing`, :mod:`lss.loads`, :mod:`lss.members`,
:mod:`lss.members_truss`), and the three structure interfaces are built with the stages' own
record functions (:mod:`studies.stick_interface`, :mod:`studies.loads_interface`,
:mod:`studies.members_interface`), so the downstream studies take the design's structure
unchanged.

Exact arithmetic where the reproduction follows the thesis's rounding: the reproduction's
sizing stage uses R = 577.35 m and E/rho rounded to 4 significant digits (7.240e7 m^2/s^2,
the values Tables 2-1 and 2-2 were computed with) and c = 3e8 m/s; the design uses
R = spacing / sqrt(3), the exact E/rho of its material and the SI speed of light. At the source's
design the two differ by a few 1e-4 relative in the stick (the speed of light dominates); the
thruster loads at the spin-up case (Omega = 0) do
not depend on the stick mass, so they and the members sized from them agree exactly.

Geometry comes only from ``design.geometry``: R = spacing / sqrt(3), s = length / 2, the
tension-compression levels of the support truss at the top, middle and bottom (the nine-mass
model's hinge points, z = +s, 0, -s), and tension-only cords at every other joint between
segments (the source's four 250 m segments put them at z = +-250 m). The middle level must sit
on a joint, so the stick is an even number of segments. The stick's mass handed downstream (the
thesis's m_s) always includes the antenna elements it carries.

What is not a design fact (the speed of light, the thesis's thruster cases, how many thrusters
may fire at once, the member search's grid) is read from the reproduction's configuration by
:func:`structure_settings` (:data:`STRUCTURE_CONFIG_KEYS`). No file I/O.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from lss import loads as loads_lib
from lss import members as members_lib
from lss import members_truss as truss_lib
from lss import sizing as sizing_lib
from lss.errors import DesignError, SolverError
from studies import design_settings, loads_interface, members_interface, stick_interface
from studies.design_checks import CONSTRUCTIONS, design_problems
from studies.design_inputs import Design

__all__ = [
    "STRUCTURE_CONFIG_KEYS",
    "StructureResults",
    "StructureSettings",
    "analyse_structure",
    "design_problems",
    "structure_settings",
]

# The dotted keys of the reproduction's configuration that :func:`structure_settings` reads
# (declared with the design rules' other settings keys).
STRUCTURE_CONFIG_KEYS = design_settings.STRUCTURE_CONFIG_KEYS
_POINT_SIGNS = re.compile(r"^point(\d+)_signs$")
# Superposed member forces that are equal in exact arithmetic (a factor times one thruster's
# force against several thrusters' sum) differ by round-off: a comparison of loads allows this
# share of their scale, so that a tie goes to "covered" rather than to the last bit.
ROUND_OFF_RELATIVE = 1e-12


@dataclass(frozen=True)
class ThrusterCase:
    """One row of the thesis's Table C-11: thrusters at hinge points, the member it loads."""

    row: str
    member: int  # 1-based member number of the nine-mass model
    signs_by_node: tuple[tuple[int, tuple[int, int, int]], ...]  # (node, sign per axis)


@dataclass(frozen=True)
class StructureSettings:
    """Physical constants and numerical settings of the structure analysis (not design facts)."""

    speed_of_light_m_per_s: float
    load_case_spin_rate_rad_s: float  # the thrusters spin the craft up from rest
    thesis_cases: tuple[ThrusterCase, ...]
    max_simultaneous_thrusters: int
    exact_load_factor_1: float  # factor on the exact envelope under the "exact" convention
    member_phi_grid_deg: tuple[float, ...]
    member_bays_search_max: int
    member_bay_count_step: int


def _lookup(config: Mapping[str, Any], dotted: str) -> Any:
    block, key = dotted.split(".")
    return config[block][key]


def structure_settings(config: Mapping[str, Any]) -> StructureSettings:
    """The settings of :data:`STRUCTURE_CONFIG_KEYS` from the reproduction's configuration."""
    value = {key: _lookup(config, key) for key in STRUCTURE_CONFIG_KEYS}
    cases = []
    for case in value["loads.table_c11_cases"]:
        signs = []
        for name, entry in case.items():
            match = _POINT_SIGNS.match(name)
            if match:
                signs.append((int(match.group(1)), tuple(int(s) for s in entry)))
        cases.append(ThrusterCase(str(case["row"]), int(case["member"]), tuple(sorted(signs))))
    missing = sorted(set(loads_interface.THESIS_CASE_ROWS.values()) - {c.row for c in cases})
    if missing:
        raise ValueError(
            f"key 'loads.table_c11_cases' has no row {missing}: the thesis's design loads "
            "scale those cases"
        )
    return StructureSettings(
        speed_of_light_m_per_s=float(value["constants.speed_of_light_m_per_s"]),
        load_case_spin_rate_rad_s=float(value["loads.table_spin_rate_rad_s"]),
        thesis_cases=tuple(cases),
        max_simultaneous_thrusters=int(value["loads.max_simultaneous_thrusters"]),
        exact_load_factor_1=float(value["loads.exact_factor"]),
        member_phi_grid_deg=tuple(float(p) for p in value["members.phi_grid_deg"]),
        member_bays_search_max=int(value["members.bays_search_max_1"]),
        member_bay_count_step=int(value["members.bay_count_step_1"]),
    )


# ---------------------------------------------------------------------------------- results
@dataclass(frozen=True)
class StructureResults:
    """The design's structure: the three interfaces and the headline numbers (SI units)."""

    stick_design: dict  # the shape of results/sizing/stick_design.json
    design_loads: dict  # the shape of results/loads/design_loads.json
    members: dict  # the shape of results/members/members.json
    # --- the stick
    construction: str
    stick_segments: int
    stick_structure_mass_kg: float  # tube or truss alone
    stick_mass_kg: float  # with the antenna elements: the m_s handed downstream
    stick_mass_with_joints_kg: float  # with the elements and the joint allowance
    stick_width_m: float  # tube diameter H, or truss width H_s
    stick_bays: int | None  # bays per segment of a truss stick
    accuracy_margin_1: float  # allowed error over the error the stick commits
    longeron_buckling_factor_1: float | None  # truss stick: Euler load over load
    diagonal_buckling_factor_1: float | None
    # --- the thruster loads (compressive, N)
    load_convention: str
    load_factor_1: float  # the factor of the convention in force
    thruster_load_factor_1: float  # the design's factor on the thesis's cases
    design_stick_load_n: float
    design_cross_load_n: float
    design_diagonal_load_n: float
    thesis_case_stick_load_n: float  # Table C-11's case, no factor
    thesis_case_cross_load_n: float
    thesis_case_diagonal_load_n: float
    exact_stick_load_n: float  # the exact envelope over every thruster combination
    exact_cross_load_n: float
    exact_diagonal_load_n: float
    required_load_factor_by_type: dict  # member type -> exact envelope / thesis-case load
    required_load_factor_1: float  # the largest over the types
    load_factor_sufficient: bool  # the design's factor covers the exact envelope
    load_factor_covers_firing_by_type: dict  # type -> most thrusters firing it still covers
    # --- the support truss
    cross_member_mass_kg: float  # one member, joints included
    diagonal_member_mass_kg: float
    cross_member_bays: int
    diagonal_member_bays: int
    cross_member_count: int
    diagonal_member_count: int
    cord_count: int
    cross_spin_tension_n: float
    cord_design_load_n: float
    cord_diameter_m: float
    cord_mass_kg: float  # one cord
    support_truss_mass_kg: float  # cross members, diagonals and cords, all of them
    total_structure_mass_kg: float  # sticks, joints, elements and the support truss

    def headline(self) -> dict[str, Any]:
        """Every scalar result by name (the three interfaces and the per-type dicts left out)."""
        return {
            f.name: getattr(self, f.name)
            for f in fields(self)
            if not isinstance(getattr(self, f.name), dict)
        }


def design_basis(design: Design, settings: StructureSettings) -> sizing_lib.StickBasis:
    """The Chapter-2 sizing basis of the design, in exact arithmetic (module docstring)."""
    return stick_interface.design_stick_basis(
        design,
        design.antenna.wave_frequency_hz,
        design.stick.imperfection_1,
        settings.speed_of_light_m_per_s,
    )


def _size_stick(design: Design, basis: sizing_lib.StickBasis):
    """Tube and truss at the design point; the one not carried is ``None`` if it cannot be
    built, the carried one raises a :class:`DesignError` naming the keys that defeat it."""
    spin = design.spin.spin_rate_rad_s
    segment = design.geometry.segment_length_m
    stick = design.stick
    built: dict[str, Any] = {}
    for construction in CONSTRUCTIONS:
        try:
            if construction == "tube":
                built[construction] = sizing_lib.design_tube(
                    basis, spin, segment, stick.mass_ratio_mode
                )
            else:
                built[construction] = sizing_lib.design_truss(
                    basis,
                    spin,
                    segment,
                    stick.diagonal_angle_deg,
                    stick.mass_ratio_mode,
                    load_model=stick.truss_load_model,
                )
        except (DesignError, SolverError) as exc:
            if construction == stick.construction:
                raise DesignError(
                    f"design.stick.construction = {construction!r}: no {construction} stick at "
                    f"design.spin.spin_rate_rev_per_hr = {design.spin.spin_rate_rev_per_hr!r}, "
                    f"design.geometry.segment_length_m = {segment!r}"
                    + (
                        f", design.stick.diagonal_angle_deg = {stick.diagonal_angle_deg!r}"
                        if construction == "truss"
                        else ""
                    )
                    + f" ({exc})"
                ) from exc
            built[construction] = None
    chosen = built[stick.construction]
    wall = basis.wall_thickness_m
    diameters = (
        {"tube diameter": chosen.H_m}
        if stick.construction == "tube"
        else {"longeron diameter": chosen.D_longeron_m, "diagonal diameter": chosen.D_diagonal_m}
    )
    for name, diameter in diameters.items():
        if not diameter > 2.0 * wall:
            raise DesignError(
                f"design.material.wall_thickness_m = {wall!r}: the {stick.construction} stick's "
                f"{name} is {diameter:.4g} m, not more than two walls (the thin-walled sizing "
                "needs a wall well below the diameter)"
            )
    return built["tube"], built["truss"], chosen


def _thesis_case_forces(
    model: loads_lib.NineMassModel, settings: StructureSettings, thrust_n: float
) -> dict[str, float]:
    """Force (tension +, N) in the member each of Table C-11's cases names, at the load case's
    spin rate, by the full nodal solve the loads stage uses."""
    forces = {}
    for case in settings.thesis_cases:
        combo = loads_lib.combination(dict(case.signs_by_node), thrust_n)
        solved = loads_lib.thruster_member_forces(model, combo, settings.load_case_spin_rate_rad_s)
        forces[case.row] = float(solved[case.member - 1])
    return forces


def _level_layout(design: Design) -> members_lib.Geometry:
    """Tension-compression levels at z = +s, 0, -s; tension-only cords at the other joints."""
    geometry = design.geometry
    half = geometry.half_stick_length_m
    count = geometry.segment_count
    joints = [-half + k * geometry.segment_length_m for k in range(count + 1)]
    middle = count // 2
    tension_only = tuple(z for k, z in enumerate(joints) if k not in (0, middle, count))
    return members_lib.Geometry(
        stick_spacing_m=geometry.stick_spacing_m,
        stick_length_m=geometry.stick_length_m,
        tension_compression_levels_z_m=(-half, 0.0, half),
        tension_only_levels_z_m=tension_only,
    )


@dataclass(frozen=True)
class _Loads:
    """Compressive (negative) worst forces per member type and what follows from them."""

    thesis_worst_n: dict  # Table C-11's case of each type
    exact_worst_n: dict  # the exact envelope
    required_factor: dict  # exact envelope over the thesis's case
    covers_firing: dict  # most thrusters firing that the design's factor still covers
    record: dict  # design_loads.json


def _thruster_loads(design: Design, settings: StructureSettings, stick_mass_kg: float) -> _Loads:
    """The nine-mass model's worst compressions (sec. 4.3, App. C) and the design loads."""
    geometry, truss_inputs = design.geometry, design.support_truss
    model = loads_lib.NineMassModel(geometry.half_stick_length_m, geometry.radius_m, stick_mass_kg)
    thrust = truss_inputs.thrust_n
    influence = loads_lib.influence_matrix(model)
    preload = loads_lib.spin_preload(model, settings.load_case_spin_rate_rad_s)
    every = loads_lib.all_thrusters()
    exact_cases = loads_lib.worst_compression(
        influence, thrust, every, preload, max_firing=settings.max_simultaneous_thrusters
    )
    envelope = loads_lib.envelope_by_count(influence, thrust, every, preload)
    kinds = loads_lib.member_types()
    exact_worst = {
        kind: float(min(c.force_n for c in exact_cases if c.kind == kind))
        for kind in loads_lib.MEMBER_TYPES
    }
    case_forces = _thesis_case_forces(model, settings, thrust)
    thesis_worst = {
        kind: case_forces[row] for kind, row in loads_interface.THESIS_CASE_ROWS.items()
    }
    factor = truss_inputs.thruster_load_factor_1
    required, covers = {}, {}
    for kind in loads_lib.MEMBER_TYPES:
        compression = -thesis_worst[kind]
        required[kind] = -exact_worst[kind] / compression if compression > 0 else math.inf
        by_count = envelope[[j for j, k in enumerate(kinds) if k == kind]].min(axis=0)
        slack = ROUND_OFF_RELATIVE * factor * abs(thesis_worst[kind])
        covers[kind] = int(np.sum(by_count >= factor * thesis_worst[kind] - slack))
    convention = truss_inputs.load_convention
    record = loads_interface.design_loads_record(
        convention=convention,
        thesis_factor=factor,
        exact_factor=settings.exact_load_factor_1,
        thesis_worst_n=thesis_worst,
        exact_worst_n=exact_worst,
        spin_rate_rad_s=settings.load_case_spin_rate_rad_s,
        thrust_n=thrust,
    )
    for kind in ("cross", "diagonal"):
        if not record[f"{kind}_n"] > 0:
            raise DesignError(
                f"design.support_truss.load_convention = {convention!r}: the {kind} members of "
                "this geometry take no compression under that convention, so no truss column "
                "is sized for them (the exact convention covers every thruster combination)"
            )
    return _Loads(thesis_worst, exact_worst, required, covers, record)


@dataclass(frozen=True)
class _Support:
    """The support truss as designed: its member types, their layout and the cords."""

    layout: members_lib.Geometry
    columns: dict  # "cross", "diagonal" -> lss.members_truss.TrussColumnDesign
    spin_tension_n: float
    cord: members_lib.CordDesign


def _support_truss(
    design: Design, settings: StructureSettings, loads: _Loads, stick_mass_kg: float
) -> _Support:
    """Truss columns for the design loads (Eqs 4.1-4.8) and the cords (Eqs 4.9-4.10)."""
    truss_inputs = design.support_truss
    layout = _level_layout(design)
    lengths = {"cross": layout.cross_member_length_m, "diagonal": layout.diagonal_length_m}
    columns = {}
    for kind, length in lengths.items():
        spec = truss_lib.TrussColumnSpec(
            load_n=loads.record[f"{kind}_n"],
            length_m=length,
            imperfection_ratio=truss_inputs.member_imperfection_ratio_1,
            youngs_modulus_pa=design.material.youngs_modulus_pa,
            density_kg_per_m3=design.material.density_kg_per_m3,
            joint_mass_fraction=truss_inputs.member_joint_mass_fraction_1,
        )
        columns[kind] = truss_lib.chosen_design(
            spec,
            settings.member_phi_grid_deg,
            settings.member_bays_search_max,
            settings.member_bay_count_step,
        )
    # every level's cross members carry the spin tension of an equal share of m_s
    shares = members_lib.equal_level_shares(layout.levels_z_m)
    spin_tension = members_lib.cross_member_spin_tension_n(
        stick_mass_kg, design.spin.spin_rate_rad_s, design.geometry.radius_m, max(shares.values())
    )
    cord = members_lib.design_cord(
        truss_inputs.cord_safety_factor_1 * spin_tension,
        layout.cross_member_length_m,
        truss_inputs.cord_tensile_strength_pa,
        truss_inputs.cord_density_kg_per_m3,
        truss_inputs.cord_diameter_step_m,
    )
    return _Support(layout, columns, spin_tension, cord)


def analyse_structure(design: Design, settings: StructureSettings) -> StructureResults:
    """Size the design's stick, load its support truss and design the truss's members."""
    problems = design_problems(design)
    if problems:
        raise DesignError("; ".join(problems))
    stick = design.stick
    basis = design_basis(design, settings)
    spin = design.spin.spin_rate_rad_s

    # --- the stick (Chapter 2, sec. 4.2)
    tube, truss, chosen = _size_stick(design, basis)
    stick_design = stick_interface.stick_design_record(
        basis=basis,
        spin_rate_rad_s=spin,
        spin_rate_rev_per_hr=design.spin.spin_rate_rev_per_hr,
        segment_length_m=design.geometry.segment_length_m,
        youngs_modulus_pa=design.material.youngs_modulus_pa,
        mass_ratio_mode=stick.mass_ratio_mode,
        truss_load_model=stick.truss_load_model,
        joint_mass_fraction=stick.joint_mass_fraction_1,
        tube=tube,
        truss=truss,
        construction=stick.construction,
        mass_includes_elements=True,
    )
    stick_mass = float(stick_design["stick_mass_kg"])
    if stick.construction == "truss":
        longeron_factor, diagonal_factor = sizing_lib.achieved_buckling_factors(basis, chosen)
        bays = int(chosen.bays)
    else:
        longeron_factor = diagonal_factor = bays = None

    loads = _thruster_loads(design, settings, stick_mass)
    support = _support_truss(design, settings, loads, stick_mass)
    layout, columns, cord = support.layout, support.columns, support.cord
    counts = {"cross": layout.cross_member_count, "diagonal": layout.diagonal_count}
    budget = members_lib.mass_budget(
        chosen.mass_kg,
        stick.joint_mass_fraction_1,
        basis.element_mass_kg,
        columns["cross"].mass_kg,
        counts["cross"],
        columns["diagonal"].mass_kg,
        counts["diagonal"],
        cord.mass_kg,
        layout.tension_only_count,
    )
    convention = design.support_truss.load_convention
    members = members_interface.members_record(
        {
            "stick": members_interface.stick_member_record(
                stick_design, design.material.youngs_modulus_pa
            ),
            "cross": members_interface.truss_member_record(
                columns["cross"], counts["cross"], spin_tension_n=support.spin_tension_n
            ),
            "diagonal": members_interface.truss_member_record(
                columns["diagonal"], counts["diagonal"]
            ),
            "tension": members_interface.cord_member_record(
                cord,
                layout.tension_only_count,
                design.support_truss.cord_youngs_modulus_pa,
                support.spin_tension_n,
            ),
        },
        convention,
        spin,
        stick_mass,
    )
    factor = design.support_truss.thruster_load_factor_1
    required_max = max(loads.required_factor.values())
    thesis, exact = loads.thesis_worst_n, loads.exact_worst_n
    return StructureResults(
        stick_design=stick_design,
        design_loads=loads.record,
        members=members,
        construction=stick.construction,
        stick_segments=design.geometry.segment_count,
        stick_structure_mass_kg=chosen.mass_kg,
        stick_mass_kg=stick_mass,
        stick_mass_with_joints_kg=stick_mass + stick.joint_mass_fraction_1 * chosen.mass_kg,
        stick_width_m=chosen.H_m,
        stick_bays=bays,
        accuracy_margin_1=sizing_lib.achieved_margin(basis, chosen),
        longeron_buckling_factor_1=longeron_factor,
        diagonal_buckling_factor_1=diagonal_factor,
        load_convention=convention,
        load_factor_1=float(loads.record["factor"]),
        thruster_load_factor_1=factor,
        design_stick_load_n=loads.record["stick_n"],
        design_cross_load_n=loads.record["cross_n"],
        design_diagonal_load_n=loads.record["diagonal_n"],
        thesis_case_stick_load_n=-thesis["stick"],
        thesis_case_cross_load_n=-thesis["cross"],
        thesis_case_diagonal_load_n=-thesis["diagonal"],
        exact_stick_load_n=-exact["stick"],
        exact_cross_load_n=-exact["cross"],
        exact_diagonal_load_n=-exact["diagonal"],
        required_load_factor_by_type=dict(loads.required_factor),
        required_load_factor_1=required_max,
        load_factor_sufficient=bool(factor >= required_max * (1.0 - ROUND_OFF_RELATIVE)),
        load_factor_covers_firing_by_type=dict(loads.covers_firing),
        cross_member_mass_kg=columns["cross"].mass_kg,
        diagonal_member_mass_kg=columns["diagonal"].mass_kg,
        cross_member_bays=int(columns["cross"].bays),
        diagonal_member_bays=int(columns["diagonal"].bays),
        cross_member_count=counts["cross"],
        diagonal_member_count=counts["diagonal"],
        cord_count=layout.tension_only_count,
        cross_spin_tension_n=support.spin_tension_n,
        cord_design_load_n=cord.design_load_n,
        cord_diameter_m=cord.diameter_m,
        cord_mass_kg=cord.mass_kg,
        support_truss_mass_kg=sum(line.mass_kg for line in budget[3:]),
        total_structure_mass_kg=sum(line.mass_kg for line in budget),
    )
