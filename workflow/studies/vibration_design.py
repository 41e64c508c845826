"""Free vibration of a structure as designed: its member fundamentals, its finite-element model at
rest and spinning, the member harmonics that crowd its structural modes, and single members seen
in the spinning frame (seed 000 ch. 5 applied beyond the source).

:func:`analyse_designed_structure` takes the two interfaces of a design, the sized stick
(``stick_design.json``: stick length, circumradius, segment length) and its members
(``members.json``: sections, lengths, spin tensions and the spin rate they were computed at), as
mappings of those files' shape, so that the reproduction's stage and the design part pass the
same shapes. :func:`designed_settings` reads the numerical settings and the material constants
the interfaces do not carry from the configuration (:data:`DESIGNED_CONFIG_KEYS`). No file I/O,
no LaTeX, no plotting.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from lss import femodal
from lss import vibration as vib
from lss.errors import SolverError
from lss.loads import CROSS, DIAGONAL, MEMBERS, STICK, node_positions
from studies import design_settings

TENSION = vib.TENSION
# The member types whose harmonics may crowd a structural mode (a stick is one element between
# joints, so it has no interior nodes and no modes of its own in the model).
CROWDING_FAMILIES = (CROSS, DIAGONAL, TENSION)
# Frequencies of a single member tabulated at rest and spinning: its lowest lateral pair.
SPIN_MEMBER_TABULATED = 2

# Each setting's dotted configuration key (declared with the design rules' settings keys).
_SETTING_KEYS = design_settings.VIBRATION_SETTING_KEYS
DESIGNED_CONFIG_KEYS = design_settings.DESIGNED_CONFIG_KEYS


@dataclass(frozen=True)
class DesignedVibrationSettings:
    """What the designed structure's analysis takes besides its two interfaces."""

    poissons_ratio_1: float  # G = E / 2(1 + nu) of every member's Timoshenko beam
    shear_area_ratio_1: float
    model_theory: str  # beam theory of lss.femodal (euler_bernoulli, timoshenko)
    model_mass: str  # mass formulation of lss.femodal
    divisions_1: int  # elements per cross member, diagonal and cord
    cord_level_fractions_1: tuple[float, ...]  # cord levels as fractions of half a stick
    solved_modes_1: int  # lowest modes solved of each model
    structural_share_1: float  # joint share of kinetic energy that makes a mode structural
    harmonic_gap_1: float  # relative rise that starts a new harmonic of a member type
    tabulated_modes_1: int  # lowest structural modes reported
    crowding_band_1: float  # relative distance within which a member harmonic crowds a mode
    spin_member_divisions_1: int  # elements of a single member in the spinning frame
    spin_member_modes_1: int  # lowest modes solved of a single member


def designed_settings(config: Mapping[str, Any]) -> DesignedVibrationSettings:
    """The settings from the configuration's blocks (each key of :data:`DESIGNED_CONFIG_KEYS`)."""

    def read(dotted: str) -> Any:
        block, key = dotted.split(".")
        return config[block][key]

    values = {name: read(dotted) for name, dotted in _SETTING_KEYS.items()}
    values["cord_level_fractions_1"] = tuple(float(f) for f in values["cord_level_fractions_1"])
    for name in (
        "divisions_1",
        "solved_modes_1",
        "tabulated_modes_1",
        "spin_member_divisions_1",
        "spin_member_modes_1",
    ):
        values[name] = int(values[name])
    return DesignedVibrationSettings(**values)


@dataclass(frozen=True)
class NearHarmonic:
    """A member type's harmonic within the crowding band of a structural frequency."""

    family: str  # member type (lss.loads.CROSS, DIAGONAL, lss.vibration.TENSION)
    harmonic: int  # 1-based: the cluster's place among that type's modes
    frequency_hz: float


@dataclass(frozen=True)
class StructuralMode:
    number: int  # 1-based mode number in the model (rigid-body and member modes included)
    frequency_hz: float
    crowded_by: tuple[NearHarmonic, ...]


@dataclass(frozen=True)
class DesignedState:
    """The designed structure's model at one spin rate (zero: at rest)."""

    spin_rate_rad_s: float
    dof: int
    structural_modes: tuple[StructuralMode, ...]  # the lowest, at most tabulated_modes_1
    # the first frequency (Hz) of each harmonic of each member type, ascending
    member_harmonics_hz: Mapping[str, tuple[float, ...]]

    @property
    def first_structural_hz(self) -> float | None:
        return self.structural_modes[0].frequency_hz if self.structural_modes else None

    @property
    def crowding_families(self) -> tuple[str, ...]:
        """The member types with a harmonic near the first structural frequency."""
        if not self.structural_modes:
            return ()
        near = {h.family for h in self.structural_modes[0].crowded_by}
        return tuple(f for f in CROWDING_FAMILIES if f in near)


@dataclass(frozen=True)
class SpinningMember:
    """One member with held ends, at rest and seen in the spinning frame (Coriolis and
    centrifugal terms of its own mass, its spin tension)."""

    family: str
    tension_n: float
    rest_hz: tuple[float, ...]  # lowest SPIN_MEMBER_TABULATED lateral frequencies
    spinning_hz: tuple[float, ...]
    # False: the member diverges in the spinning frame (its centrifugal softening exceeds its
    # stiffness), recorded with no frequencies when the analysis is asked to record it
    stable: bool = True


@dataclass(frozen=True)
class DesignedVibration:
    # the geometry of the model, from the interfaces
    half_stick_length_m: float
    radius_m: float
    stick_span_m: float  # a stick segment between joints
    spin_rate_rad_s: float  # the rate the members' spin tensions were computed at
    # member fundamentals by conventional analysis: simply supported beams (Eq 5.1) for the
    # stick span, cross members and diagonals; the cord as a string under its spin tension
    # (Eq 5.3), with its own mass
    stick_f1_hz: float
    cross_f1_hz: float
    diagonal_f1_hz: float
    cord_f1_hz: float
    at_rest: DesignedState
    spinning: DesignedState
    # largest real part (1/s) of the free spinning structure's eigenvalues in its rotating
    # frame: positive when the equal-share spin tension is not in equilibrium with the
    # centrifugal field
    free_growth_per_s: float
    spin_members: tuple[SpinningMember, ...]

    @property
    def first_structural_hz_at_rest(self) -> float | None:
        return self.at_rest.first_structural_hz

    @property
    def first_structural_hz_spinning(self) -> float | None:
        return self.spinning.first_structural_hz

    @property
    def crowding_at_rest(self) -> tuple[str, ...]:
        """Member types with a harmonic within the crowding band of the first structural
        frequency at rest."""
        return self.at_rest.crowding_families

    @property
    def crowding_spinning(self) -> tuple[str, ...]:
        return self.spinning.crowding_families


def member_sections(
    members: Mapping[str, Mapping[str, Any]], settings: DesignedVibrationSettings
) -> dict[str, femodal.Section]:
    """The finite-element section of each member type as designed: the stick's rotary inertia
    from its structure alone (its antenna elements ride on the axis), the others' from their
    whole mass."""
    sections = {}
    for family in (STICK, CROSS, DIAGONAL, TENSION):
        record = members[family]
        structural = record[
            "structural_mass_per_length_kg_per_m" if family == STICK else "mass_per_length_kg_per_m"
        ]
        sections[family] = vib.member_section(
            record["E_pa"],
            settings.poissons_ratio_1,
            record["A_m2"],
            record["I_m4"],
            record["mass_per_length_kg_per_m"],
            structural,
            settings.shear_area_ratio_1,
        )
    return sections


def _beam_f1_hz(record: Mapping[str, Any], length_m: float) -> float:
    bending = record["E_pa"] * record["I_m4"]
    return float(
        vib.beam_frequencies_hz(bending, record["mass_per_length_kg_per_m"], length_m, 1)[0]
    )


def _state(
    model: vib.StructureModel,
    spin_rate_rad_s: float,
    label: str,
    settings: DesignedVibrationSettings,
) -> DesignedState:
    modes = vib.solve(model, f"designed structure {label}", settings.solved_modes_1)
    info = vib.classify(model, modes, settings.structural_share_1)
    firsts = {
        family: vib.first_modes_of(info, family, settings.harmonic_gap_1)
        for family in CROWDING_FAMILIES
    }
    band = settings.crowding_band_1
    structural = []
    for mode in [i for i in info if i.structural][: settings.tabulated_modes_1]:
        near = tuple(
            NearHarmonic(family, harmonic, member.frequency_hz)
            for family in CROWDING_FAMILIES
            for harmonic, member in enumerate(firsts[family], 1)
            if abs(member.frequency_hz / mode.frequency_hz - 1) <= band
        )
        structural.append(StructuralMode(mode.number, mode.frequency_hz, near))
    return DesignedState(
        spin_rate_rad_s=spin_rate_rad_s,
        dof=model.dof,
        structural_modes=tuple(structural),
        member_harmonics_hz={
            family: tuple(m.frequency_hz for m in firsts[family]) for family in CROWDING_FAMILIES
        },
    )


def analyse_designed_structure(
    stick_design: Mapping[str, Any],
    members: Mapping[str, Any],
    settings: DesignedVibrationSettings,
    record_instability: bool = False,
) -> DesignedVibration:
    """The free vibration of the structure that ``stick_design`` and ``members`` describe.

    ``record_instability``: a member held in the spinning frame that diverges is recorded as
    unstable (:attr:`SpinningMember.stable`) instead of stopping the analysis (a design may
    spin faster than its members allow; the reproduction's stage stops).

    ``members`` is the whole ``members.json`` mapping: its ``members`` records (stick, cross,
    diagonal, tension) and the ``spin_rate_rad_s`` its spin tensions belong to. The model's
    geometry is the stick length and circumradius of ``stick_design`` (the nine joints of
    :func:`lss.loads.node_positions`), the stick span its segment length."""
    records = members["members"]
    spin_rate = float(members["spin_rate_rad_s"])
    if not spin_rate > 0.0:
        raise ValueError(
            f"the designed structure spins: members.json gives spin_rate_rad_s={spin_rate!r}"
        )
    stick, cross, diagonal, cord = (records[k] for k in (STICK, CROSS, DIAGONAL, TENSION))
    span = float(stick_design["segment_length_m"])
    half_length = float(stick_design["stick_length_m"]) / 2.0
    radius = float(stick_design["radius_m"])
    cross_tension = float(cross["spin_tension_n"])
    cord_tension = float(cord["spin_tension_n"])

    sections = member_sections(records, settings)
    divisions = {family: settings.divisions_1 for family in CROWDING_FAMILIES}
    states = {}
    for label, rate in (("at rest", 0.0), ("spinning", spin_rate)):
        model = vib.designed_model(
            half_length,
            radius,
            sections,
            divisions,
            settings.cord_level_fractions_1,
            cross_tension,
            theory=settings.model_theory,
            mass=settings.model_mass,
            spin_rate_rad_s=rate,
            spin_terms=rate > 0.0,
        )
        states[label] = (model, _state(model, rate, label, settings))
    # The free spinning structure in its rotating frame, with the equal-share spin tension: is
    # that preload in equilibrium with the centrifugal field? A growing mode says it is not.
    eigenvalues, _vectors, _free = femodal.rotating_eigenvalues(
        states["spinning"][0].assembled, spin_rate, "designed structure in the spinning frame"
    )
    free_growth = float(np.max(eigenvalues[np.isfinite(eigenvalues)].real))

    return DesignedVibration(
        half_stick_length_m=half_length,
        radius_m=radius,
        stick_span_m=span,
        spin_rate_rad_s=spin_rate,
        stick_f1_hz=_beam_f1_hz(stick, span),
        cross_f1_hz=_beam_f1_hz(cross, cross["length_m"]),
        diagonal_f1_hz=_beam_f1_hz(diagonal, diagonal["length_m"]),
        cord_f1_hz=float(
            vib.string_frequencies_hz(
                cord_tension, cord["mass_per_length_kg_per_m"], cord["length_m"], 1
            )[0]
        ),
        at_rest=states["at rest"][1],
        spinning=states["spinning"][1],
        free_growth_per_s=free_growth,
        spin_members=spinning_members(
            sections,
            half_length,
            radius,
            cross_tension,
            cord_tension,
            spin_rate,
            settings,
            record_instability,
        ),
    )


def spinning_members(
    sections: Mapping[str, femodal.Section],
    half_stick_length_m: float,
    radius_m: float,
    cross_tension_n: float,
    cord_tension_n: float,
    spin_rate_rad_s: float,
    settings: DesignedVibrationSettings,
    record_instability: bool = False,
) -> tuple[SpinningMember, ...]:
    """A diagonal, a cross member and a cord with held ends (the heavy sticks hold them), at
    rest and in the frame spinning at ``spin_rate_rad_s``. A free structure would need a
    preload in equilibrium with the whole centrifugal field, which the equal-share spin tension
    is not; held ends need none."""
    joints = node_positions(half_stick_length_m, radius_m)
    first_of = {kind: (a - 1, b - 1) for a, b, kind in reversed(MEMBERS)}  # first of each type
    # a mass formulation without rotations has no rotary inertia to spin: the consistent one
    mass = settings.model_mass
    if mass in femodal.ROTATIONLESS_MASS_KINDS:
        mass = "consistent"
    cases = (
        (DIAGONAL, first_of[DIAGONAL], 0.0, "beam"),
        (CROSS, first_of[CROSS], cross_tension_n, "beam"),
        # a cord spans the same plan distance as a cross member, at another level
        (TENSION, first_of[CROSS], cord_tension_n, "bar"),
    )
    out = []
    for family, (a, b), force, kind in cases:
        try:
            rest, spinning = vib.member_in_spinning_frame(
                sections[family],
                joints[a],
                joints[b],
                settings.spin_member_divisions_1,
                force,
                spin_rate_rad_s,
                settings.spin_member_modes_1,
                theory=settings.model_theory,
                mass=mass,
                kind=kind,
            )
        except SolverError as err:
            # e.g. a member without tension whose fundamental lies below the spin rate: the
            # centrifugal softening of its own mass exceeds its bending stiffness
            if record_instability:
                out.append(SpinningMember(family, force, (), (), stable=False))
                continue
            raise SolverError(
                f"designed {family} member (ends held, axial force {force} N) in the frame "
                f"spinning at {spin_rate_rad_s} rad/s: {err}"
            ) from err
        out.append(
            SpinningMember(
                family,
                force,
                tuple(float(f) for f in rest[:SPIN_MEMBER_TABULATED]),
                tuple(float(f) for f in spinning[:SPIN_MEMBER_TABULATED]),
            )
        )
    return tuple(out)
