"""The members stage's study (seed 000 sec. 4.4): truss-column cross and diagonal members
(Eqs 4.1-4.8), Kevlar tension-only cords (Eqs 4.9-4.10) and the structure's mass budget, as
pure functions from the configuration block and the upstream interfaces to a results record.

`build_inputs` types the configuration block, the sizing stage's stick design and the loads
stage's design loads; `run` designs the members at the loads in force, costs every load set
the loads file carries, and checks the thesis's printed designs against its own inputs and
procedure (`studies.members_thesis`). No file I/O, no LaTeX, no plotting.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from lss import members as members_lib
from lss import members_truss as truss_lib
from lss.errors import DesignError
from studies import members_interface as interfaces
from studies import members_thesis as thesis_checks
from studies.members_thesis import COMPRESSION_ID, MEMBER_TYPES, SECTION, design_values


@dataclass(frozen=True)
class MembersSettings:
    """The members block of config/config.yaml (its keys and sources are documented there)."""

    imperfection_ratio_1: float
    truss_youngs_modulus_pa: float
    truss_density_kg_per_m3: float
    joint_mass_fraction_1: float
    phi_grid_deg: tuple[float, ...]
    bays_search_max_1: int
    bay_count_step_1: int
    continuous_phi_min_deg: float
    continuous_phi_max_deg: float
    figure_bays_min_1: int
    figure_bays_max_1: int
    phi_curve_points_1: int
    diagonal_search_load_range_1: tuple[float, float]
    diagonal_search_imperfection_range_1: tuple[float, float]
    diagonal_search_length_range_1: tuple[float, float]
    stick_spacing_m: float
    stick_length_m: float
    tension_compression_levels_z_m: tuple[float, ...]
    tension_only_levels_z_m: tuple[float, ...]
    geometry_rel_tolerance_1: float
    cord_safety_factor_1: float
    cord_tensile_strength_pa: float
    cord_density_kg_per_m3: float
    cord_youngs_modulus_pa: float
    cord_diameter_step_m: float
    stick_joint_mass_fraction_1: float

    @classmethod
    def from_mapping(cls, block: Mapping[str, Any]) -> MembersSettings:
        values = dict(block)
        for key, value in values.items():
            if isinstance(value, list):
                values[key] = tuple(value)
        return cls(**values)


@dataclass(frozen=True)
class MembersInputs:
    """Everything the study reads: the configuration, the upstream interfaces and the printed
    values of the thesis that its checks start from."""

    settings: MembersSettings
    geometry: members_lib.Geometry
    stick: Mapping[str, Any]  # stick_design.json of the sizing stage
    load_sets: Mapping[str, Mapping[str, float]]  # convention -> member type -> load (N)
    in_force: str  # the convention the loads stage puts in force
    in_force_factor: float  # its load factor
    thesis_factor: float  # the load factor of the "thesis" convention (sec. 4.4: 3)
    printed: Mapping[str, str]  # the members' published values as printed
    printed_compressions: Mapping[str, str]  # member type -> printed sec. 4.3.2 compression


def load_sets(loads: Mapping[str, Any]) -> dict[str, dict[str, float]]:
    """Design-load sets in the loads file: the one in force, plus any alternatives it carries."""
    sets = {str(loads["convention"]): {k: float(loads[f"{k}_n"]) for k in MEMBER_TYPES}}

    def visit(node, name):
        if not isinstance(node, dict):
            return
        if all(f"{k}_n" in node for k in MEMBER_TYPES) and node is not loads:
            label = str(node.get("convention", name))
            sets.setdefault(label, {k: float(node[f"{k}_n"]) for k in MEMBER_TYPES})
        for key, value in node.items():
            visit(value, str(key))

    visit(loads, "")
    return sets


def thesis_factor(loads: Mapping[str, Any]) -> float:
    """The load factor of the loads stage's "thesis" convention (3 in sec. 4.4)."""
    if "variants" in loads and "thesis" in loads["variants"]:
        return float(loads["variants"]["thesis"]["factor"])
    if str(loads["convention"]) == "thesis":
        return float(loads["factor"])
    raise DesignError("design_loads.json carries no 'thesis' convention and so no thesis factor")


def geometry_of(settings: MembersSettings) -> members_lib.Geometry:
    return members_lib.Geometry(
        stick_spacing_m=settings.stick_spacing_m,
        stick_length_m=settings.stick_length_m,
        tension_compression_levels_z_m=settings.tension_compression_levels_z_m,
        tension_only_levels_z_m=settings.tension_only_levels_z_m,
    )


def check_geometry(
    geometry: members_lib.Geometry, stick: Mapping[str, Any], rel_tolerance: float
) -> None:
    """Refuse a members geometry whose radius or stick length disagrees with the sizing's."""
    for name, ours, theirs in (
        ("radius", geometry.radius_m, stick["radius_m"]),
        ("stick length", geometry.stick_length_m, stick["stick_length_m"]),
    ):
        if abs(ours - theirs) > rel_tolerance * abs(ours):
            raise DesignError(
                f"members geometry {name} {ours} m disagrees with the sizing stage's {theirs} m: "
                "change config members.geometry or the sizing block so that they agree"
            )


def build_inputs(
    block: Mapping[str, Any],
    stick: Mapping[str, Any],
    loads: Mapping[str, Any],
    printed: Mapping[str, str],
    printed_loads: Mapping[str, str],
) -> MembersInputs:
    """The study's inputs from the members block, stick_design.json, design_loads.json, the
    members' printed values and the loads stage's printed values (id -> printed text)."""
    settings = MembersSettings.from_mapping(block)
    geometry = geometry_of(settings)
    check_geometry(geometry, stick, settings.geometry_rel_tolerance_1)
    return MembersInputs(
        settings=settings,
        geometry=geometry,
        stick=stick,
        load_sets=load_sets(loads),
        in_force=str(loads["convention"]),
        in_force_factor=float(loads["factor"]),
        thesis_factor=thesis_factor(loads),
        printed=dict(printed),
        printed_compressions={k: printed_loads[COMPRESSION_ID[k]] for k in MEMBER_TYPES},
    )


def column_spec(
    settings: MembersSettings,
    load_n: float,
    length_m: float,
    imperfection_ratio: float | None = None,
) -> truss_lib.TrussColumnSpec:
    return truss_lib.TrussColumnSpec(
        load_n=load_n,
        length_m=length_m,
        imperfection_ratio=settings.imperfection_ratio_1
        if imperfection_ratio is None
        else imperfection_ratio,
        youngs_modulus_pa=settings.truss_youngs_modulus_pa,
        density_kg_per_m3=settings.truss_density_kg_per_m3,
        joint_mass_fraction=settings.joint_mass_fraction_1,
    )


def study_column(
    settings: MembersSettings, spec: truss_lib.TrussColumnSpec
) -> truss_lib.MemberStudy:
    """The thesis's discrete search (integer b, the grid of phi) and the continuous optimum."""
    return truss_lib.study_member(
        spec,
        settings.phi_grid_deg,
        settings.bays_search_max_1,
        settings.bay_count_step_1,
        (settings.continuous_phi_min_deg, settings.continuous_phi_max_deg),
    )


def design_record(member: str, variant: str, column: truss_lib.TrussColumnDesign) -> dict:
    """One row of the designs table."""
    return {
        "member": member,
        "variant": variant,
        "load_n": column.spec.load_n,
        "length_m": column.spec.length_m,
        "phi_deg": column.phi_deg,
        "bays": column.bays,
        "H_m": column.longeron_spacing_m,
        "r_longeron_mm": column.longeron_radius_m * 1e3,
        "r_diagonal_mm": column.diagonal_radius_m * 1e3,
        "load_ratio_P_over_PE": column.load_ratio,
        "mass_kg": column.mass_kg,
    }


@dataclass(frozen=True)
class MassCurve:
    """Mass of one member against b at one angle of the grid (Figures 4-3 and 4-4)."""

    member: str
    phi_deg: float
    bays: np.ndarray
    mass_kg: np.ndarray


@dataclass(frozen=True)
class CordStudy:
    """Spin tension of the cross members and the tension-only cords (Eqs 4.9, 4.10)."""

    stick_mass_kg: float  # m_s, the sizing stage's
    spin_rate_rad_s: float
    radius_m: float
    equal_shares: dict[float, float]  # level z -> share of m_s, all levels equal
    tributary_shares: dict[float, float]  # level z -> share by tributary stick length
    nine_mass_tension_n: float  # Eq 4.9: m_s lumped on the tension-compression levels
    spin_tension_n: float  # equal shares over every level
    tributary_cord_tension_n: float  # the most loaded cord level, tributary shares
    design_load_n: float  # P_TO, Eq 4.10
    cord: members_lib.CordDesign
    tributary_cord: members_lib.CordDesign


@dataclass(frozen=True)
class MembersResults:
    inputs: MembersInputs
    lengths_m: dict[str, float]
    counts: dict[str, int]
    specs: dict[str, truss_lib.TrussColumnSpec]  # at the loads in force
    studies: dict[str, truss_lib.MemberStudy]
    chosen: dict[str, truss_lib.TrussColumnDesign]
    designs: list[dict]  # the designs table
    curves: list[MassCurve]
    phi_curves: dict[str, list[truss_lib.TrussColumnDesign]]  # member -> least mass per phi
    phi_curve_deg: np.ndarray
    cords: CordStudy
    budget: list[members_lib.BudgetLine]
    total_mass_kg: float
    support_mass_kg: float
    stick_structure_mass_kg: float
    element_mass_kg: float  # antenna elements of one stick
    alternatives: list[dict]  # one record per load set
    alternative_changes_kg: list[float]  # support truss against the set in force, per set
    in_force_support_kg: float
    thesis: thesis_checks.ThesisChecks
    comparison: list[dict]  # the comparison table with the thesis
    members: dict[str, dict]  # members.json's member records
    scored: list[dict]  # id, reproduced, ledger, prediction: the scored rows
    facts: dict[str, Any]  # what the ledger's and notes' words are filled from

    @property
    def members_interface(self) -> dict[str, Any]:
        """members.json."""
        return interfaces.members_record(
            self.members,
            self.inputs.in_force,
            self.cords.spin_rate_rad_s,
            self.cords.stick_mass_kg,
        )


def mass_curves(
    settings: MembersSettings, specs: Mapping[str, truss_lib.TrussColumnSpec]
) -> list[MassCurve]:
    bays = np.arange(settings.figure_bays_min_1, settings.figure_bays_max_1 + 1)
    return [
        MassCurve(k, float(phi), bays, truss_lib.design(specs[k], bays, float(phi))["mass_kg"])
        for k in MEMBER_TYPES
        for phi in settings.phi_grid_deg
    ]


def cord_study(
    settings: MembersSettings, geometry: members_lib.Geometry, stick: Mapping[str, Any]
) -> CordStudy:
    stick_mass = stick["stick_mass_kg"]
    omega = stick["spin_rate_rad_s"]
    radius = geometry.radius_m
    levels_tc = len(geometry.tension_compression_levels_z_m)
    equal = members_lib.equal_level_shares(geometry.levels_z_m)
    tributary = members_lib.tributary_level_shares(geometry.levels_z_m, geometry.stick_length_m)
    nine_mass = members_lib.cross_member_spin_tension_n(stick_mass, omega, radius, 1 / levels_tc)
    spin_tension = members_lib.cross_member_spin_tension_n(
        stick_mass, omega, radius, max(equal.values())
    )
    tributary_tension = {
        z: members_lib.cross_member_spin_tension_n(stick_mass, omega, radius, share)
        for z, share in tributary.items()
    }
    tributary_cord_tension = max(tributary_tension[z] for z in geometry.tension_only_levels_z_m)
    design_load = settings.cord_safety_factor_1 * spin_tension  # Eq 4.10
    cord_materials = (
        settings.cord_tensile_strength_pa,
        settings.cord_density_kg_per_m3,
        settings.cord_diameter_step_m,
    )
    cord = members_lib.design_cord(design_load, geometry.cross_member_length_m, *cord_materials)
    tributary_cord = members_lib.design_cord(
        settings.cord_safety_factor_1 * tributary_cord_tension, cord.length_m, *cord_materials
    )
    return CordStudy(
        stick_mass_kg=stick_mass,
        spin_rate_rad_s=omega,
        radius_m=radius,
        equal_shares=equal,
        tributary_shares=tributary,
        nine_mass_tension_n=nine_mass,
        spin_tension_n=spin_tension,
        tributary_cord_tension_n=tributary_cord_tension,
        design_load_n=design_load,
        cord=cord,
        tributary_cord=tributary_cord,
    )


def cost_load_sets(
    inputs: MembersInputs, lengths: Mapping[str, float], counts: Mapping[str, int]
) -> tuple[list[dict], list[float], float]:
    """Each load set's designs and support-truss mass, and its change against the set in
    force (kg), with the support truss of the set in force."""
    records = []
    for label, set_loads in inputs.load_sets.items():
        designs = {
            k: study_column(
                inputs.settings, column_spec(inputs.settings, set_loads[k], lengths[k])
            ).chosen
            for k in MEMBER_TYPES
        }
        records.append(
            {
                "convention": label,
                "in_force": label == inputs.in_force,
                "cross_load_n": set_loads["cross"],
                "diagonal_load_n": set_loads["diagonal"],
                "cross_mass_kg": designs["cross"].mass_kg,
                "diagonal_mass_kg": designs["diagonal"].mass_kg,
                "support_truss_mass_kg": counts["cross"] * designs["cross"].mass_kg
                + counts["diagonal"] * designs["diagonal"].mass_kg,
            }
        )
    in_force = next(r["support_truss_mass_kg"] for r in records if r["in_force"])
    changes = [r["support_truss_mass_kg"] - in_force for r in records]
    return records, changes, in_force


def comparison_records(
    specs: Mapping[str, truss_lib.TrussColumnSpec],
    chosen: Mapping[str, truss_lib.TrussColumnDesign],
    thesis: thesis_checks.ThesisChecks,
    printed: Mapping[str, float],
) -> list[dict]:
    """The thesis's printed design, this stage's design at the thesis's inputs and this run's
    design, quantity by quantity (the comparison table)."""
    quantities = (
        ("load", "P", "N", None, 1.0),
        ("bays", "b", "", "bays", 1.0),
        ("H", "H", "m", "longeron_spacing_m", 1.0),
        ("rl", "r_l", "mm", "longeron_radius_m", 1e3),
        ("rd", "r_d", "mm", "diagonal_radius_m", 1e3),
        ("mass", "m", "kg", "mass_kg", 1.0),
    )
    records = []
    for k in MEMBER_TYPES:
        for quantity, symbol, unit, attribute, scale in quantities:
            if attribute is None:
                run_value = specs[k].load_n
                own = thesis.specs[k].load_n
            else:
                run_value = getattr(chosen[k], attribute) * scale
                own = getattr(thesis.at_printed_inputs[k], attribute) * scale
            printed_value = printed[f"{SECTION[k]}_{quantity}_{k}"]
            records.append(
                {
                    "member": k,
                    "quantity": f"{symbol} ({unit})" if unit else symbol,
                    "thesis": printed_value,
                    "at thesis's inputs": own,
                    "this run": run_value,
                    "difference (%)": 100 * (run_value / printed_value - 1),
                }
            )
    return records


def design_records(
    specs: Mapping[str, truss_lib.TrussColumnSpec],
    studies: Mapping[str, truss_lib.MemberStudy],
) -> list[dict]:
    """The designs table: each member's chosen, integer-optimum, continuous and per-angle
    designs."""
    records = []
    for k in MEMBER_TYPES:
        member_study = studies[k]
        records += [
            design_record(k, "chosen", member_study.chosen),
            design_record(k, "integer optimum", member_study.optimum),
            design_record(k, "continuous", member_study.continuous),
        ]
        for phi, bays in member_study.best_bays_by_phi.items():
            records.append(
                design_record(k, f"best b at {phi:g} deg", truss_lib.design(specs[k], bays, phi))
            )
    return records


def least_mass_against_phi(
    settings: MembersSettings,
    specs: Mapping[str, truss_lib.TrussColumnSpec],
    studies: Mapping[str, truss_lib.MemberStudy],
) -> tuple[np.ndarray, dict[str, list[truss_lib.TrussColumnDesign]]]:
    """The angles over the continuous range and, per member, the lightest column at each with
    b continuous (searched from the integer optimum)."""
    angles = np.linspace(
        settings.continuous_phi_min_deg,
        settings.continuous_phi_max_deg,
        settings.phi_curve_points_1,
    )
    curves = {
        k: [
            truss_lib.least_mass_over_bays(specs[k], float(phi), studies[k].optimum.bays)
            for phi in angles
        ]
        for k in MEMBER_TYPES
    }
    return angles, curves


def run(inputs: MembersInputs) -> MembersResults:
    """The members at the loads in force, every load set costed, the thesis checked."""
    settings, geometry, stick = inputs.settings, inputs.geometry, inputs.stick
    lengths = {"cross": geometry.cross_member_length_m, "diagonal": geometry.diagonal_length_m}
    counts = {"cross": geometry.cross_member_count, "diagonal": geometry.diagonal_count}

    # truss columns (Eqs 4.1-4.8) at the loads in force
    loads_in_force = inputs.load_sets[inputs.in_force]
    specs = {k: column_spec(settings, loads_in_force[k], lengths[k]) for k in MEMBER_TYPES}
    studies = {k: study_column(settings, specs[k]) for k in MEMBER_TYPES}
    chosen = {k: studies[k].chosen for k in MEMBER_TYPES}
    designs = design_records(specs, studies)
    phi_curve, phi_curves = least_mass_against_phi(settings, specs, studies)

    cords = cord_study(settings, geometry, stick)

    # mass budget of the structure as designed in this run
    element_mass = stick["element_mass_per_length_kg_per_m"] * stick["stick_length_m"]
    stick_structure = stick[stick["design"]]["mass_kg"]
    budget = members_lib.mass_budget(
        stick_structure,
        settings.stick_joint_mass_fraction_1,
        element_mass,
        chosen["cross"].mass_kg,
        counts["cross"],
        chosen["diagonal"].mass_kg,
        counts["diagonal"],
        cords.cord.mass_kg,
        geometry.tension_only_count,
    )
    total = sum(line.mass_kg for line in budget)
    # the support structure: the budget's lines after the sticks, their joints and elements
    support = sum(line.mass_kg for line in budget[3:])

    alternatives, changes, in_force_support = cost_load_sets(inputs, lengths, counts)
    # the thesis's own inputs (its printed loads and lengths), to check the method by itself
    printed_values = thesis_checks.printed_values(inputs.printed)
    thesis_specs = {
        k: column_spec(
            settings,
            printed_values[f"{SECTION[k]}_load_{k}"],
            printed_values[f"{SECTION[k]}_length_{k}"],
        )
        for k in MEMBER_TYPES
    }
    thesis = thesis_checks.check(inputs, thesis_specs, specs, chosen)
    comparison = comparison_records(specs, chosen, thesis, printed_values)

    # members.json: the spin tension is in every cross member and cord with all levels in place
    members = {
        "stick": interfaces.stick_member_record(stick, settings.truss_youngs_modulus_pa),
        "cross": interfaces.truss_member_record(
            chosen["cross"], counts["cross"], spin_tension_n=cords.spin_tension_n
        ),
        "diagonal": interfaces.truss_member_record(chosen["diagonal"], counts["diagonal"]),
        "tension": interfaces.cord_member_record(
            cords.cord,
            geometry.tension_only_count,
            settings.cord_youngs_modulus_pa,
            cords.spin_tension_n,
        ),
    }
    scored = thesis_checks.scored_rows(inputs, thesis, studies, lengths, specs, cords)
    results = MembersResults(
        inputs=inputs,
        lengths_m=lengths,
        counts=counts,
        specs=specs,
        studies=studies,
        chosen=chosen,
        designs=designs,
        curves=mass_curves(settings, specs),
        phi_curves=phi_curves,
        phi_curve_deg=phi_curve,
        cords=cords,
        budget=budget,
        total_mass_kg=total,
        support_mass_kg=support,
        stick_structure_mass_kg=stick_structure,
        element_mass_kg=element_mass,
        alternatives=alternatives,
        alternative_changes_kg=changes,
        in_force_support_kg=in_force_support,
        thesis=thesis,
        comparison=comparison,
        members=members,
        scored=scored,
        facts={},
    )
    return dataclasses.replace(results, facts=facts(results))


def facts(results: MembersResults) -> dict[str, Any]:
    """The computed numbers the ledger's and notes' words are filled from."""
    inputs, thesis, cords = results.inputs, results.thesis, results.cords
    cross, diagonal = results.studies["cross"], results.studies["diagonal"]
    return {
        "in_force": inputs.in_force,
        "factor": inputs.thesis_factor,
        "bay_count_step": inputs.settings.bay_count_step_1,
        "cross": cross,
        "diagonal": diagonal,
        "specs": results.specs,
        "run_values": {k: design_values(results.chosen[k]) for k in MEMBER_TYPES},
        "cords": cords,
        "tributary_excess_percent": 100
        * (max(cords.tributary_shares.values()) / max(cords.equal_shares.values()) - 1),
        "tributary_cord_carries": cords.tributary_cord.diameter_m <= cords.cord.diameter_m,
        "section": SECTION,
        "compression": inputs.printed_compressions,
        "compression_id": COMPRESSION_ID,
        "printed_value": thesis_checks.printed_values(inputs.printed),
        "printed_reading_values": design_values(thesis.printed_reading),
        "cross_saving_percent": 100 * (1 - cross.continuous.mass_kg / cross.chosen.mass_kg),
        "diagonal_saving_percent": 100
        * (1 - diagonal.continuous.mass_kg / diagonal.chosen.mass_kg),
        "load_change_percent": {
            k: 100 * (results.specs[k].load_n / thesis.printed_load_n[k] - 1) for k in MEMBER_TYPES
        },
        "member_types": MEMBER_TYPES,
        **thesis_checks.facts(thesis),
    }
