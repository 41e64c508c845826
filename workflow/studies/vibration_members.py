"""The members by conventional analysis and the element properties of the thesis's FE runs
(seed 000 secs 5.1 and 5.2): Table 5-1 (Eqs 5.1-5.4) and which mass and tension assumptions
reproduce each of its columns, the 25-element tube test of sec. 5.2, and the element properties
of Tables 5-2 and 5-4 against the thesis's printed chapter 4 design and this run's members.

Pure functions of the typed configuration (studies.vibration_settings), the members of
``members.json`` and the printed values (published id -> value as printed); no file I/O.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from lss import femodal, vibration
from lss.loads import CROSS, DIAGONAL, STICK
from pipeline.scoring import printed_decimal, rounds_to_printed
from studies.vibration_settings import VibrationSettings

TENSION = vibration.TENSION
MEMBER_TYPES = (STICK, CROSS, DIAGONAL, TENSION)
BEAM_TYPES = (STICK, CROSS, DIAGONAL)
SHORT = {STICK: "stick", CROSS: "cross", DIAGONAL: "diagonal", TENSION: "cord"}
PROPERTY_TABLES = ("5_2", "5_4")


def relative(value: float, reference: float) -> float:
    """(value - reference) / |reference|."""
    return (value - reference) / abs(reference)


def printed_number(printed: Mapping[str, str], key: str) -> float:
    """The published value ``key`` as a number (its printed digits)."""
    return float(printed_decimal(printed[key]))


def table_properties(settings: VibrationSettings, table: str) -> dict[str, tuple[float, float]]:
    """Member type -> (area m^2, inertia m^4) of Table 5-2 or 5-4 (``table`` "5_2", "5_4")."""
    return dict(settings.table_properties[table])


def table_sections(settings: VibrationSettings, table: str) -> dict[str, femodal.Section]:
    """The beam sections of Table 5-2 or 5-4 in the tables' material."""
    return vibration.thesis_sections(
        table_properties(settings, table),
        settings.youngs_modulus_pa,
        settings.density_kg_per_m3,
        settings.poissons_ratio,
        settings.shear_area_ratio,
    )


def thesis_lengths(settings: VibrationSettings) -> dict[str, float]:
    """Member type -> length (m) of the thesis's models; the stick over its calculated span."""
    lengths = vibration.thesis_member_lengths(
        settings.thesis_half_stick_length_m, settings.thesis_circumradius_m
    )
    lengths[STICK] = settings.thesis_stick_span_m
    return lengths


def beam_fundamental_hz(section: femodal.Section, length_m: float) -> float:
    """Eq 5.1's first frequency of a pinned-pinned beam of ``section``."""
    return float(
        vibration.beam_frequencies_hz(
            section.bending_stiffness_n_m2, section.mass_per_length_kg_per_m, length_m, 1
        )[0]
    )


@dataclass(frozen=True)
class ConventionalMembers:
    """Table 5-1 by Eqs 5.1 and 5.3 and the variants of its cross and cord columns."""

    span_m: float  # the stick segment between cord levels
    tension_n: float  # the cross members' spin tension
    frequencies_hz: Mapping[str, np.ndarray]  # member type -> its harmonics (Table 5-1)
    designed_cord_hz: np.ndarray  # the cord as designed at its own spin tension
    cross_string_hz: np.ndarray  # the cross member as a string (truss mass, spin tension)
    cross_tensioned_hz: np.ndarray  # the cross member as a tensioned beam
    rows: list[dict]  # Table 5-1 records


def conventional_members(
    settings: VibrationSettings, members: Mapping, span_m: float, printed: Mapping[str, str]
) -> ConventionalMembers:
    """Table 5-1: the harmonics of every member type (Eqs 5.1, 5.3) beside the thesis's."""
    harmonics = int(settings.harmonics)
    stick, cross, diagonal, cord = (members[kind] for kind in MEMBER_TYPES)
    tension_n = float(cross["spin_tension_n"])
    frequencies = {
        STICK: vibration.beam_frequencies_hz(
            stick["E_pa"] * stick["I_m4"], stick["mass_per_length_kg_per_m"], span_m, harmonics
        ),
        CROSS: vibration.beam_frequencies_hz(
            cross["E_pa"] * cross["I_m4"],
            cross["mass_per_length_kg_per_m"],
            cross["length_m"],
            harmonics,
        ),
        DIAGONAL: vibration.beam_frequencies_hz(
            diagonal["E_pa"] * diagonal["I_m4"],
            diagonal["mass_per_length_kg_per_m"],
            diagonal["length_m"],
            harmonics,
        ),
        TENSION: vibration.string_frequencies_hz(
            tension_n, settings.thesis_cord_mass_kg / cord["length_m"], cord["length_m"], harmonics
        ),
    }
    designed_cord = vibration.string_frequencies_hz(
        float(cord["spin_tension_n"]),
        cord["mass_per_length_kg_per_m"],
        cord["length_m"],
        harmonics,
    )
    cross_string = vibration.string_frequencies_hz(
        tension_n, cross["mass_per_length_kg_per_m"], cross["length_m"], harmonics
    )
    cross_tensioned = vibration.tensioned_beam_frequencies_hz(
        cross["E_pa"] * cross["I_m4"],
        tension_n,
        cross["mass_per_length_kg_per_m"],
        cross["length_m"],
        harmonics,
    )
    rows = []
    for harmonic in range(1, harmonics + 1):
        row = {"harmonic": harmonic}
        for kind in MEMBER_TYPES:
            row[f"{kind}_hz"] = float(frequencies[kind][harmonic - 1])
            key = f"t51_{kind}_f{harmonic}"
            row[f"{kind}_thesis_hz"] = printed_number(printed, key) if key in printed else np.nan
        row["cord_designed_hz"] = float(designed_cord[harmonic - 1])
        row["cross_string_hz"] = float(cross_string[harmonic - 1])
        row["cross_tensioned_hz"] = float(cross_tensioned[harmonic - 1])
        rows.append(row)
    return ConventionalMembers(
        span_m=span_m,
        tension_n=tension_n,
        frequencies_hz=frequencies,
        designed_cord_hz=designed_cord,
        cross_string_hz=cross_string,
        cross_tensioned_hz=cross_tensioned,
        rows=rows,
    )


def reproduces(
    frequency_hz: float, key: str, printed: Mapping[str, str], tolerance: Mapping[str, str]
) -> bool:
    """Whether a frequency gives published value ``key``: its printed digits, or within the
    row's stated tolerance."""
    stated = tolerance.get(key, "")
    within = bool(stated) and abs(relative(frequency_hz, printed_number(printed, key))) <= float(
        stated
    )
    return rounds_to_printed(frequency_hz, printed[key]) or within


def mass_assumptions(
    settings: VibrationSettings,
    members: Mapping,
    conventional: ConventionalMembers,
    printed: Mapping[str, str],
    tolerance: Mapping[str, str],
) -> list[dict]:
    """Which mass (and tension) assumptions reproduce the first harmonic of each column of
    Table 5-1: one record per member and assumption."""
    stick, cross, diagonal, cord = (members[kind] for kind in MEMBER_TYPES)
    tension_n = conventional.tension_n
    span_m = conventional.span_m

    def beam_f1(record, length, mass_per_length):
        return float(
            vibration.beam_frequencies_hz(
                record["E_pa"] * record["I_m4"], mass_per_length, length, 1
            )[0]
        )

    longeron_mass = {
        kind: settings.density_kg_per_m3 * members[kind]["A_m2"] for kind in (CROSS, DIAGONAL)
    }
    beam_cases = [
        (STICK, "tube + antenna elements", stick["mass_per_length_kg_per_m"]),
        (STICK, "tube only", stick["structural_mass_per_length_kg_per_m"]),
        (CROSS, "whole truss", cross["mass_per_length_kg_per_m"]),
        (CROSS, "longerons only", longeron_mass[CROSS]),
        (DIAGONAL, "whole truss", diagonal["mass_per_length_kg_per_m"]),
        (DIAGONAL, "longerons only", longeron_mass[DIAGONAL]),
    ]
    rows = []
    for kind, taken, mass_per_length in beam_cases:
        length = span_m if kind == STICK else members[kind]["length_m"]
        f1 = beam_f1(members[kind], length, mass_per_length)
        rows.append(
            {
                "member": SHORT[kind],
                "assumption": taken,
                "mass_per_length_kg_per_m": mass_per_length,
                "tension_n": float("nan"),
                "f1_hz": f1,
                "thesis_f1_hz": printed_number(printed, f"t51_{kind}_f1"),
                "error_percent": 100 * relative(f1, printed_number(printed, f"t51_{kind}_f1")),
                "key": f"t51_{kind}_f1",
            }
        )
    for taken, mass_per_length, tension in (
        ("thesis's cord mass", settings.thesis_cord_mass_kg / cord["length_m"], tension_n),
        ("cord as designed", cord["mass_per_length_kg_per_m"], tension_n),
    ):
        f1 = float(
            vibration.string_frequencies_hz(tension, mass_per_length, cord["length_m"], 1)[0]
        )
        rows.append(
            {
                "member": SHORT[TENSION],
                "assumption": taken,
                "mass_per_length_kg_per_m": mass_per_length,
                "tension_n": tension,
                "f1_hz": f1,
                "thesis_f1_hz": printed_number(printed, "t51_tension_f1"),
                "error_percent": 100 * relative(f1, printed_number(printed, "t51_tension_f1")),
                "key": "t51_tension_f1",
            }
        )
    string_thesis = printed_number(printed, "s51_cross_string_f1")
    for member, taken, f1 in (
        ("cross, string", "truss mass, spin tension", float(conventional.cross_string_hz[0])),
        ("cross, tensioned", "EI and spin tension", float(conventional.cross_tensioned_hz[0])),
    ):
        rows.append(
            {
                "member": member,
                "assumption": taken,
                "mass_per_length_kg_per_m": cross["mass_per_length_kg_per_m"],
                "tension_n": tension_n,
                "f1_hz": f1,
                "thesis_f1_hz": string_thesis,
                "error_percent": 100 * relative(f1, string_thesis),
                "key": "s51_cross_string_f1",
            }
        )
    for row in rows:
        row["reproduces"] = reproduces(row["f1_hz"], row.pop("key"), printed, tolerance)
    return rows


@dataclass(frozen=True)
class TubeTest:
    """The simply supported tube of sec. 5.2 by Eq 5.1, the exact Timoshenko beam and every
    finite-element formulation; the thesis's quoted conventional value."""

    length_m: float
    elements: int
    euler_bernoulli_hz: float
    timoshenko_hz: float
    fe_hz: Mapping[tuple[str, str], float]  # (beam theory, mass matrix) -> f1
    fe_used_hz: float  # the configured theory and mass
    table_5_2_stick_hz: float  # Table 5-2's stick by Eq 5.1 over the calculated span
    quoted_decimals: int
    conventional_hz: float  # that value cut to the quoted decimals (the thesis's procedure)
    rounded_hz: float  # the same value rounded instead
    rows: list[dict]


def tube_test(settings: VibrationSettings) -> TubeTest:
    """Sec. 5.2's test case: a 250 m simply supported tube in 25 beam elements."""
    tube = femodal.Section.from_material(
        settings.youngs_modulus_pa,
        settings.density_kg_per_m3,
        settings.poissons_ratio,
        settings.tube_test_area_m2,
        settings.tube_test_inertia_m4,
        settings.shear_area_ratio,
    )
    length = settings.tube_test_length_m
    elements = int(settings.tube_test_elements)
    euler_bernoulli = float(
        vibration.beam_frequencies_hz(
            tube.bending_stiffness_n_m2, tube.mass_per_length_kg_per_m, length, 1
        )[0]
    )
    timoshenko = float(vibration.timoshenko_frequencies_hz(tube, length, 1)[0])
    fe_hz = {
        (theory, mass): float(
            vibration.simply_supported_beam_fe(tube, length, elements, theory, mass)[0]
        )
        for theory in femodal.THEORIES
        for mass in femodal.MASS_KINDS
    }
    rows = [
        {"method": "Eq 5.1 (Euler-Bernoulli)", "f1_hz": euler_bernoulli},
        {"method": "exact Timoshenko beam", "f1_hz": timoshenko},
    ] + [
        {
            "method": f"{elements} elements, {theory.replace('_', '-')}, "
            f"{mass.replace('_', ' ')} mass",
            "f1_hz": f1,
        }
        for (theory, mass), f1 in fe_hz.items()
    ]
    digits = int(settings.tube_test_quoted_decimals)
    table_stick = beam_fundamental_hz(
        table_sections(settings, "5_2")[STICK], settings.thesis_stick_span_m
    )
    return TubeTest(
        length_m=length,
        elements=elements,
        euler_bernoulli_hz=euler_bernoulli,
        timoshenko_hz=timoshenko,
        fe_hz=fe_hz,
        fe_used_hz=fe_hz[(settings.model_theory, settings.model_mass)],
        table_5_2_stick_hz=table_stick,
        quoted_decimals=digits,
        # The thesis's conventional value of this tube is its Table 5-2 stick by Eq 5.1 (printed
        # there as the calculated omega_1), quoted in the text with the digits cut.
        conventional_hz=vibration.cut_to_decimals(table_stick, digits),
        rounded_hz=round(table_stick, digits),
        rows=rows,
    )


@dataclass(frozen=True)
class PrintedChapter4:
    """The thesis's printed chapter 2 and 4 design a beam element could take its properties
    from: sec. 4.2's tube diameter and the truss columns of secs 4.4.2 and 4.4.3."""

    tube_diameter_m: float
    wall_thickness_m: float
    columns: Mapping[str, vibration.TrussColumn]  # cross, diagonal
    joint_mass_fraction: float


def property_candidates(
    design: PrintedChapter4, density_kg_per_m3: float
) -> dict[str, tuple[dict[str, float], dict[str, float]]]:
    """Member type -> (area candidates, inertia candidates): name -> value (SI)."""
    tube_area, tube_inertia = vibration.thin_tube_properties(
        design.tube_diameter_m, design.wall_thickness_m
    )
    candidates = {
        STICK: (
            {"thin tube of sec. 4.2 (pi H t)": tube_area},
            {"thin tube of sec. 4.2 (A H^2 / 8)": tube_inertia},
        )
    }
    for kind in (CROSS, DIAGONAL):
        candidates[kind] = vibration.truss_section_candidates(
            design.columns[kind], density_kg_per_m3, design.joint_mass_fraction
        )
    return candidates


@dataclass(frozen=True)
class ElementProperties:
    """Tables 5-2 and 5-4: the properties, their calculated omega_1, and which rollup of the
    printed chapter 4 design gives each printed area and inertia."""

    rows: list[dict]  # per table and member: the table's and this run's properties
    fundamentals: list[dict]  # id, reproduced: the tables' calculated omega_1
    matches: list[dict]  # per printed area and inertia: the candidate taken and the search
    unexplained: list[str]  # ids no candidate reproduces
    differences: list[dict]  # this run's design against the tables, per cent


def element_properties(
    settings: VibrationSettings,
    members: Mapping,
    design: PrintedChapter4,
    printed: Mapping[str, str],
) -> ElementProperties:
    """Tables 5-2 and 5-4 against the candidates of :func:`property_candidates` and this run's
    designed members."""
    lengths = thesis_lengths(settings)
    candidates = property_candidates(design, settings.density_kg_per_m3)
    rows, fundamentals, matches, unexplained = [], [], [], []
    for table in PROPERTY_TABLES:
        sections = table_sections(settings, table)
        for kind in BEAM_TYPES:
            section = sections[kind]
            w1 = beam_fundamental_hz(section, lengths[kind])
            table_id = f"t{table.replace('_', '')}_{kind}"
            fundamentals.append({"id": f"{table_id}_w1", "reproduced": w1})
            for quantity, found in zip(("area", "inertia"), candidates[kind], strict=True):
                key = f"{table_id}_{quantity}"
                target = printed_number(printed, key)
                hits = [
                    name for name, value in found.items() if rounds_to_printed(value, printed[key])
                ]
                # The first candidate that gives the printed value; else the source's own
                # formula (the first), and the row is explained by the search.
                taken = hits[0] if hits else next(iter(found))
                if not hits:
                    unexplained.append(key)
                matches.append(
                    {
                        "id": key,
                        "printed": printed[key],
                        "printed_value": target,
                        "taken": taken,
                        "reproduced": found[taken],
                        "hit": bool(hits),
                        # explained only while the printed value lies among the candidates'
                        "bracketed": min(found.values()) <= target <= max(found.values()),
                        "candidates": [
                            {"name": name, "value": value, "percent": 100 * relative(value, target)}
                            for name, value in found.items()
                        ],
                        "closest": min(found, key=lambda name: abs(relative(found[name], target))),
                        "values": list(found.values()),
                    }
                )
            designed = members[kind]
            rows.append(
                {
                    "table": table.replace("_", "-"),
                    "member": kind,
                    "area_m2": section.area_m2,
                    "designed_area_m2": designed["A_m2"],
                    "inertia_m4": section.inertia_m4,
                    "designed_inertia_m4": designed["I_m4"],
                    "mass_per_length_kg_per_m": section.mass_per_length_kg_per_m,
                    "designed_mass_per_length_kg_per_m": designed["mass_per_length_kg_per_m"],
                    "w1_hz": w1,
                }
            )
    differences = [
        {
            "table": row["table"],
            "member": row["member"],
            "area_m2": row["area_m2"],
            "designed_area_m2": row["designed_area_m2"],
            "area_percent": 100 * relative(row["designed_area_m2"], row["area_m2"]),
            "inertia_m4": row["inertia_m4"],
            "designed_inertia_m4": row["designed_inertia_m4"],
            "inertia_percent": 100 * relative(row["designed_inertia_m4"], row["inertia_m4"]),
        }
        for row in rows
    ]
    return ElementProperties(
        rows=rows,
        fundamentals=fundamentals,
        matches=matches,
        unexplained=unexplained,
        differences=differences,
    )
