"""The members stage's checks of the thesis's printed designs (seed 000 sec. 4.4.2-4.4.4): its
columns at its own stated inputs, both readings of Eq 4.2, the inputs the published diagonal
member follows from (one input solved for at a time), its design loads redone by its own
procedure (load factor x printed compression), and its diagonal mass rolled up from its
printed radii; and the scored rows with the ledger entry each names only while the computed
condition of that entry holds. Pure functions; the words are under ``paper/``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from lss import members_truss as truss_lib
from lss.errors import SolverError
from pipeline.scoring import printed_decimal, rounds_to_printed

if TYPE_CHECKING:
    from studies.members import CordStudy, MembersInputs

MEMBER_TYPES = ("cross", "diagonal")
# the published ids' section of each member type: seed 000 sec. 4.4.2 and 4.4.3
SECTION = {"cross": "s442", "diagonal": "s443"}
# the printed sec. 4.3.2 worst compressions (the loads stage's published ids) that sec. 4.4
# multiplies by its load factor
COMPRESSION_ID = {"cross": "S432_cross", "diagonal": "S432_diag"}
DESIGN_QUANTITIES = ("H", "rl", "rd", "mass")
# the diagonal's printed values an inferred input is checked against: id, design field, scale
PRINTED_CHECKS = (
    ("s443_rl_diagonal", "longeron_radius_m", 1e3),
    ("s443_rd_diagonal", "diagonal_radius_m", 1e3),
    ("s443_H_diagonal", "longeron_spacing_m", 1.0),
)
RADII_ID = ("s443_rl_diagonal", "s443_rd_diagonal")


def half_unit(printed: str) -> float:
    """Half a unit of the printed number's last digit: how far rounding may have moved it."""
    exponent = printed_decimal(printed).as_tuple().exponent
    return 0.5 * 10.0**exponent


def printed_values(printed: Mapping[str, str]) -> dict[str, float]:
    """The printed values as numbers."""
    return {key: float(printed_decimal(text)) for key, text in printed.items()}


def design_values(column: truss_lib.TrussColumnDesign) -> dict[str, float]:
    """The printed quantities of a column design: H (m), r_l and r_d (mm), mass (kg)."""
    return {
        "H": column.longeron_spacing_m,
        "rl": column.longeron_radius_m * 1e3,
        "rd": column.diagonal_radius_m * 1e3,
        "mass": column.mass_kg,
    }


@dataclass(frozen=True)
class Inference:
    """One input of the diagonal member solved for to give the published mass."""

    field: str
    bracket: tuple[float, float]
    value: float  # nan where no value in the bracket gives the mass
    trial: truss_lib.TrussColumnDesign | None  # the design at that value
    matches: int  # how many of PRINTED_CHECKS the trial reproduces


@dataclass(frozen=True)
class ThesisChecks:
    specs: dict[str, truss_lib.TrussColumnSpec]  # at the printed loads and lengths
    at_printed_inputs: dict[str, truss_lib.TrussColumnDesign]  # and the printed b, phi
    printed_reading: truss_lib.TrussColumnDesign  # cross member, Eq 4.2 as printed
    derived_matches: int  # printed cross values the derived reading reproduces (of 4)
    printed_reading_matches: int  # and the printed reading
    least_stated_mass_kg: float  # the lightest diagonal over all b at its stated inputs
    inferred: dict[str, Inference]
    diagonal_explained: bool  # the published diagonal is lighter than its inputs allow
    procedure_load_n: dict[str, float]  # factor x the printed compression
    procedure_matches: dict[str, bool]  # that product reproduces the printed load
    printed_load_n: dict[str, float]
    load_band_n: dict[str, tuple[float, float]]  # compressions the printed load stands for
    in_force_compression_n: dict[str, float]  # the loads in force over their factor
    load_explained: dict[str, bool]
    radii_masses_kg: tuple[float, float, float]  # the radii at low end, as printed, high end
    thesis_values: dict[str, dict[str, float]]  # design_values at the printed inputs
    run_values: dict[str, dict[str, float]]  # design_values at the loads in force
    printed_matches: dict[str, dict[str, bool]]  # thesis_values rounding to the print
    run_matches: dict[str, dict[str, bool]]  # run_values rounding to the print
    printed_mass_diagonal_kg: float  # the published diagonal mass

    @property
    def radii_mass_kg(self) -> float:
        return self.radii_masses_kg[1]

    @property
    def diagonal_mass_in_radii_band(self) -> bool:
        low, _, high = self.radii_masses_kg
        return low <= self.printed_mass_diagonal_kg <= high


def infer_diagonal_inputs(
    spec: truss_lib.TrussColumnSpec,
    bays: float,
    phi_deg: float,
    target_mass_kg: float,
    printed: Mapping[str, str],
    search_ranges: Mapping[str, tuple[float, float]],
) -> dict[str, Inference]:
    """Each input of ``search_ranges`` (spec field -> factors of its stated value bracketing
    the search) solved for, the others held, to give the mass."""
    inferred = {}
    for field, (low_factor, high_factor) in search_ranges.items():
        stated = getattr(spec, field)
        bracket = (low_factor * stated, high_factor * stated)
        try:
            value = truss_lib.solve_for_input(spec, bays, phi_deg, field, target_mass_kg, bracket)
        except SolverError:
            inferred[field] = Inference(field, bracket, float("nan"), None, 0)
            continue
        trial = truss_lib.design(
            truss_lib.TrussColumnSpec(**{**spec.__dict__, field: value}), bays, phi_deg
        )
        matches = sum(
            rounds_to_printed(getattr(trial, attribute) * scale, printed[rid])
            for rid, attribute, scale in PRINTED_CHECKS
        )
        inferred[field] = Inference(field, bracket, value, trial, matches)
    return inferred


def check(
    inputs: MembersInputs,
    thesis_specs: Mapping[str, truss_lib.TrussColumnSpec],
    specs: Mapping[str, truss_lib.TrussColumnSpec],
    chosen: Mapping[str, truss_lib.TrussColumnDesign],
) -> ThesisChecks:
    """The thesis's designs at its printed inputs (``thesis_specs``: its printed loads and
    lengths) against its printed values, and this run's (``specs``, ``chosen``) beside them."""
    settings, printed = inputs.settings, inputs.printed
    value = printed_values(printed)

    def printed_id(k, quantity):
        return f"{SECTION[k]}_{quantity}_{k}"

    def matches_print(k, quantity, reproduced):
        return rounds_to_printed(reproduced, printed[printed_id(k, quantity)])

    at_printed_inputs = {
        k: truss_lib.design(
            thesis_specs[k], value[printed_id(k, "bays")], value[printed_id(k, "phi")]
        )
        for k in MEMBER_TYPES
    }
    printed_reading = truss_lib.design(
        thesis_specs["cross"],
        value["s442_bays_cross"],
        value["s442_phi_cross"],
        reading="printed",
    )
    thesis_values = {k: design_values(at_printed_inputs[k]) for k in MEMBER_TYPES}
    run_values = {k: design_values(chosen[k]) for k in MEMBER_TYPES}

    # What the published diagonal member follows from: solve for one input at a time.
    bays_d, phi_d = value["s443_bays_diagonal"], value["s443_phi_diagonal"]
    mass_d = value["s443_mass_diagonal"]
    least_stated = float(
        truss_lib.design(
            thesis_specs["diagonal"], np.arange(1, settings.bays_search_max_1 + 1), phi_d
        )["mass_kg"].min()
    )
    search_ranges = {
        "load_n": settings.diagonal_search_load_range_1,
        "imperfection_ratio": settings.diagonal_search_imperfection_range_1,
        "length_m": settings.diagonal_search_length_range_1,
    }
    inferred = infer_diagonal_inputs(
        thesis_specs["diagonal"], bays_d, phi_d, mass_d, printed, search_ranges
    )

    # The thesis's procedure for its design loads: factor x the printed sec. 4.3.2 compression,
    # and what unrounded compression the printed load stands for (its half-unit band / factor).
    factor = inputs.thesis_factor
    compression = inputs.printed_compressions
    procedure_load = {k: factor * float(printed_decimal(compression[k])) for k in MEMBER_TYPES}
    procedure_ok = {k: matches_print(k, "load", procedure_load[k]) for k in MEMBER_TYPES}
    printed_load = {k: value[printed_id(k, "load")] for k in MEMBER_TYPES}
    load_band = {
        k: tuple(
            (printed_load[k] + sign * half_unit(printed[printed_id(k, "load")])) / factor
            for sign in (-1, 1)
        )
        for k in MEMBER_TYPES
    }
    # The load row is explained when the procedure does not reproduce it but the printed load
    # is the factor times a compression that prints as the printed one (the thesis's own
    # unrounded value): the gap is then the last digit of a compression it does not print.
    load_explained = {
        k: not procedure_ok[k] and rounds_to_printed(printed_load[k] / factor, compression[k])
        for k in MEMBER_TYPES
    }

    # The diagonal's printed mass rolled up from its printed radii (Eqs 4.3, 4.7, 4.8), and
    # the band that the radii's last printed digits leave it.
    radius_l, radius_d = RADII_ID
    radii_masses = tuple(
        truss_lib.rolled_up_mass(
            value["s443_length_diagonal"],
            bays_d,
            phi_d,
            (value[radius_l] + sign * half_unit(printed[radius_l])) * 1e-3,
            (value[radius_d] + sign * half_unit(printed[radius_d])) * 1e-3,
            settings.truss_density_kg_per_m3,
            settings.joint_mass_fraction_1,
        )
        for sign in (-1, 0, 1)
    )
    return ThesisChecks(
        specs=dict(thesis_specs),
        at_printed_inputs=at_printed_inputs,
        printed_reading=printed_reading,
        derived_matches=sum(
            matches_print("cross", q, v) for q, v in thesis_values["cross"].items()
        ),
        printed_reading_matches=sum(
            matches_print("cross", q, v) for q, v in design_values(printed_reading).items()
        ),
        least_stated_mass_kg=least_stated,
        inferred=inferred,
        diagonal_explained=least_stated > mass_d,
        procedure_load_n=procedure_load,
        procedure_matches=procedure_ok,
        printed_load_n=printed_load,
        load_band_n=load_band,
        in_force_compression_n={k: specs[k].load_n / inputs.in_force_factor for k in MEMBER_TYPES},
        load_explained=load_explained,
        radii_masses_kg=radii_masses,
        thesis_values=thesis_values,
        run_values=run_values,
        printed_matches={
            k: {q: matches_print(k, q, v) for q, v in thesis_values[k].items()}
            for k in MEMBER_TYPES
        },
        run_matches={
            k: {q: matches_print(k, q, v) for q, v in run_values[k].items()} for k in MEMBER_TYPES
        },
        printed_mass_diagonal_kg=mass_d,
    )


def scored_row(
    rid: str, reproduced: float, ledger: str = "", prediction: tuple = ()
) -> dict[str, Any]:
    """A scored row: ``prediction`` is (kind, arguments...) of what the ledger entry's
    explanation predicts (``equals``, ``span``, ``within_abs``, ``digits``), or empty."""
    return {"id": rid, "reproduced": reproduced, "ledger": ledger, "prediction": prediction}


def scored_rows(
    inputs: MembersInputs,
    thesis: ThesisChecks,
    studies: Mapping[str, truss_lib.MemberStudy],
    lengths: Mapping[str, float],
    specs: Mapping[str, truss_lib.TrussColumnSpec],
    cords: CordStudy,
) -> list[dict[str, Any]]:
    """The stage's scored rows, each naming a ledger entry only while the entry's computed
    condition holds, with what its explanation predicts."""
    factor = inputs.thesis_factor
    rows = []
    for k in MEMBER_TYPES:
        explained = thesis.load_explained[k]
        rows.append(
            scored_row(
                f"{SECTION[k]}_load_{k}",
                thesis.procedure_load_n[k],
                "members-design-loads" if thesis.procedure_matches[k] or explained else "",
                # the printed load is the factor times a compression that prints as the printed
                # one, so within the factor times its half unit of the procedure's
                ("within_abs", factor * half_unit(inputs.printed_compressions[k]))
                if explained
                else (),
            )
        )
    rows += [
        scored_row("s442_length_cross", lengths["cross"]),
        scored_row("s443_length_diagonal", lengths["diagonal"]),
        scored_row("s442_imperfection_cross", specs["cross"].imperfection_m),
    ]
    # What members-diagonal-inputs predicts of a radius: the input that, solved for, gives the
    # published mass reproduces the printed value, and the stated inputs' value lies that far
    # from it.
    best = max(thesis.inferred.values(), key=lambda inference: inference.matches)
    inferred_value = {
        rid: getattr(best.trial, attribute) * scale
        for rid, attribute, scale in PRINTED_CHECKS
        if best.trial
    }
    for k in MEMBER_TYPES:
        member_study = studies[k]
        rows += [
            scored_row(f"{SECTION[k]}_phi_{k}", member_study.selected_phi_deg),
            # the rounded integer optimum is the printed count
            scored_row(
                f"{SECTION[k]}_bays_{k}", member_study.chosen.bays, "members-bays", ("digits",)
            ),
        ]
        for quantity, reproduced in thesis.thesis_values[k].items():
            rid = f"{SECTION[k]}_{quantity}_{k}"
            explained = (
                not thesis.printed_matches[k][quantity]
                and k == "diagonal"
                and thesis.diagonal_explained
            )
            ledger = "members-diagonal-inputs" if explained else ""
            prediction = (
                ("equals", inferred_value[rid], reproduced)
                if explained and rid in inferred_value
                else ()
            )
            if rid == "s443_mass_diagonal":
                in_band = thesis.diagonal_mass_in_radii_band
                low, _, high = thesis.radii_masses_kg
                rows.append(
                    scored_row(
                        rid,
                        thesis.radii_mass_kg,
                        "members-diagonal-mass-from-radii" if in_band else "",
                        # the printed radii's rounding band holds the mass
                        ("span", thesis.printed_mass_diagonal_kg, [low, high]) if in_band else (),
                    )
                )
            else:
                rows.append(scored_row(rid, reproduced, ledger, prediction))
    rows += [
        scored_row("s444_stick_mass", cords.stick_mass_kg),
        scored_row("s444_tension_load", cords.design_load_n),
        scored_row("s444_cord_diameter", cords.cord.diameter_m * 1e3),
        scored_row("s444_cord_mass", cords.cord.mass_kg),
    ]
    return rows


def facts(thesis: ThesisChecks) -> dict[str, Any]:
    """The thesis checks' numbers for the ledger's and notes' words."""
    low, middle, high = thesis.radii_masses_kg
    stated = thesis.at_printed_inputs["diagonal"]
    return {
        "thesis_specs": thesis.specs,
        "at_printed_inputs": thesis.at_printed_inputs,
        "printed_reading": thesis.printed_reading,
        "derived_matches": thesis.derived_matches,
        "printed_reading_matches": thesis.printed_reading_matches,
        "least_stated_mass_kg": thesis.least_stated_mass_kg,
        "inferred": thesis.inferred,
        "diagonal_explained": thesis.diagonal_explained,
        "procedure_load": thesis.procedure_load_n,
        "procedure_ok": thesis.procedure_matches,
        "load_band": thesis.load_band_n,
        "in_force_compression": thesis.in_force_compression_n,
        "printed_load": thesis.printed_load_n,
        "thesis_values": thesis.thesis_values,
        "derived_cross_matches": sum(thesis.printed_matches["cross"].values()),
        "run_cross_matches": sum(thesis.run_matches["cross"].values()),
        "radii_mass_low": low,
        "radii_mass": middle,
        "radii_mass_high": high,
        "radii_half_width": max(high - middle, middle - low) / middle,
        "stated_mass": stated.mass_kg,
        "stated_over_printed_percent": 100 * (stated.mass_kg / thesis.printed_mass_diagonal_kg - 1),
        "stated_over_radii_percent": 100 * (stated.mass_kg / middle - 1),
    }
