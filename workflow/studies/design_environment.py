"""The design's environment: meteoroid risk over its mission life and the drift of its spin axis.

Two analyses of a user's :class:`studies.design_inputs.Design`, from the interfaces the
structure analysis hands on (``members.json``'s ``members``, ``stick_design.json``):

* :func:`meteoroid_risk`: expected fractures of every rod and cord of the structure over the
  mission life, by the meteoroid stage's own rod-set risk (seed 003 ch. 4);
* :func:`spin_axis_pointing`: the spin axis's drift over the attitude-adjustment interval from
  the first-principles solar-pressure model of the spin stage (seed 000 ch. 3), against the
  pointing budget, and the least spin rate that meets the budget with the structure held fixed.

The settings (environment, physical constants, numerical settings) come from the
reproduction's configuration blocks (:data:`METEOROID_CONFIG_KEYS`,
:data:`POINTING_CONFIG_KEYS`); the design's facts come from the :class:`Design` only.

The drift follows the spin stage's spin-averaged torque path: the solar force and torque
averaged over one revolution at the sun's declination in the middle of the stage's run (the
shadow windows by quadrature), held constant, tilt the angular momentum by
``atan(tau t / H)``. The 24-hour integration of the stage adds the gravity gradient on the
centre-of-mass excursion the solar force drives and the sun's motion over the day; at the
source's design the two differ by a few tenths of a per cent (tests/test_design_environment.py
bounds it), while the integration costs the better part of a second and this path a few
hundredths.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from datetime import UTC, datetime
from typing import Any

import numpy as np

from lss import meteoroids as met
from lss import spin as spin_rules
from lss import spin_precession as precession
from lss.errors import DesignError
from lss.units import to_si
from studies import design_settings
from studies import meteoroids as meteoroid_study
from studies.design_inputs import Design

# --- configuration ------------------------------------------------------------------------------

# Every key of the reproduction's configuration that each analysis reads, as ``block.key``: a
# rule passes exactly these (``config_subset``), so that editing another key re-runs neither.
# Declared with the design rules' other settings keys.
METEOROID_CONFIG_KEYS = design_settings.METEOROID_CONFIG_KEYS
POINTING_CONFIG_KEYS = design_settings.POINTING_CONFIG_KEYS


def config_subset(config: Mapping[str, Any], keys: tuple[str, ...]) -> dict[str, dict[str, Any]]:
    """The blocks of ``config`` cut down to ``keys`` (``block.key``): what a rule's params carry."""
    subset: dict[str, dict[str, Any]] = {}
    for dotted in keys:
        block, key = dotted.split(".")
        subset.setdefault(block, {})[key] = config[block][key]
    return subset


# --- meteoroid risk -----------------------------------------------------------------------------


@dataclass(frozen=True)
class MeteoroidSettings:
    """The meteoroid environment and penetration law (seed 003 ch. 4) and the year's length."""

    environment: met.Environment
    seconds_per_year_s: float
    flux_model_min_mass_g: float


@dataclass(frozen=True)
class MeteoroidRisk:
    mission_life_years: float
    # expected fractures of every rod and cord of the structure over the life (Poisson mean)
    expected_fractures_1: float
    # probability of at least one fracture, 1 - exp(-expected)
    fracture_probability_1: float
    # member family (stick, cross, diagonal, tension, ...) -> its expected fractures
    expected_fractures_by_family_1: Mapping[str, float]
    # the family with the most expected fractures (the first of equals), None without rods
    most_at_risk_family: str | None
    most_at_risk_family_expected_fractures_1: float
    # the stage's row of every rod set (member type, role, diameter, total length, m*, ...)
    rod_sets: tuple[Mapping[str, Any], ...]
    # rod sets so thin that their critical mass lies below the flux model's range
    rod_sets_below_flux_model: int


def meteoroid_settings(config: Mapping[str, Any]) -> MeteoroidSettings:
    """The settings of the ``meteoroids`` block (the whole configuration or its
    :data:`METEOROID_CONFIG_KEYS` subset)."""
    block = config["meteoroids"]
    return MeteoroidSettings(
        environment=meteoroid_study.environment_from(block),
        seconds_per_year_s=block["seconds_per_year_s"],
        flux_model_min_mass_g=block["flux_model_min_mass_g"],
    )


def meteoroid_risk(
    members: Mapping, mission_life_years: float, settings: MeteoroidSettings
) -> MeteoroidRisk:
    """The structure's meteoroid risk over ``mission_life_years``: the meteoroid stage's rod-set
    risk of ``members`` (``members.json``'s ``members``), summed by member family."""
    rows, expected, probability = meteoroid_study.rod_sets_risk(
        settings.environment,
        meteoroid_study.rod_sets(members),
        mission_life_years,
        settings.flux_model_min_mass_g,
        settings.seconds_per_year_s,
    )
    by_family: dict[str, float] = {}
    for row in rows:
        family = row["member_type"]
        by_family[family] = by_family.get(family, 0.0) + row["expected_fractures"]
    worst = max(by_family, key=by_family.__getitem__) if by_family else None
    return MeteoroidRisk(
        mission_life_years=mission_life_years,
        expected_fractures_1=expected,
        fracture_probability_1=probability,
        expected_fractures_by_family_1=by_family,
        most_at_risk_family=worst,
        most_at_risk_family_expected_fractures_1=by_family[worst] if worst else 0.0,
        rod_sets=tuple(rows),
        rod_sets_below_flux_model=sum(1 for row in rows if not row["in_flux_model_range"]),
    )


# --- spin-axis pointing -------------------------------------------------------------------------

DRIFT_MODEL = (
    "spin-averaged solar torque (shadows included) at the run's middle sun declination, "
    "constant over the day; gravity gradient left out"
)
# How the sticks' surface enters the solar-pressure model, by stick construction.
STICK_SURFACES = {
    "tube": "closed round tube",
    "truss": "the truss's envelope taken as an opaque round cylinder (overstates the lit area)",
}


@dataclass(frozen=True)
class PointingSettings:
    """The spin stage's solar-pressure model (seed 000 sec. 3.2), its run and budget rules."""

    optics: precession.Optics
    closed_ends: bool
    first_cylinder_azimuth_rad: float
    epoch_days_j2000: float
    duration_s: float
    day_s: float
    shadow_window_nodes: int
    shadow_circumference_nodes: int
    budget_rule: str
    extrapolation_rule: str


@dataclass(frozen=True)
class SpinPointing:
    spin_rate_rev_per_hr: float
    stick_construction: str
    stick_surface: str
    stick_diameter_m: float
    total_mass_kg: float
    inertia_xx_kg_m2: float
    inertia_zz_kg_m2: float
    angular_momentum_n_m_s: float
    sun_declination_deg: float
    # spin-averaged solar load; the torque is its part across the spin axis (what tilts H)
    solar_force_n: float
    solar_torque_n_m: float
    daily_drift_deg: float
    attitude_adjustment_interval_days: float
    # drift over the attitude-adjustment interval by the extrapolation rule (a week: weekly)
    drift_per_interval_deg: float
    pointing_requirement_deg: float
    other_sources_allowance_1: float
    budget_rule: str
    extrapolation_rule: str
    budget_deg: float  # drift allowed to solar pressure over the interval
    margin_vs_budget_1: float  # (budget - drift) / budget
    margin_vs_requirement_1: float  # requirement / drift - 1 (the thesis's measure)
    meets_pointing_budget: bool
    # the least spin rate at which the same structure meets the budget (torque and inertia
    # held as designed; a structure sized for another rate would differ)
    least_spin_rate_rev_per_hr: float
    # one revolution at the least rate lasts less than the day the averaged torque is held
    # over; otherwise the spin-averaged path does not hold there and the rate is indicative
    least_spin_rate_spin_averaged: bool
    drift_model: str


def pointing_settings(config: Mapping[str, Any]) -> PointingSettings:
    """The settings of the ``spin`` block (the whole configuration or its
    :data:`POINTING_CONFIG_KEYS` subset)."""
    block = config["spin"]
    epoch = datetime.fromisoformat(block["epoch_utc"]).replace(tzinfo=UTC)
    return PointingSettings(
        optics=precession.Optics(
            block["solar_momentum_flux_pa"],
            block["opacity_1"],
            block["specular_reflection_1"],
            block["diffuse_reflection_1"],
        ),
        closed_ends=block["closed_ends"],
        first_cylinder_azimuth_rad=math.radians(block["first_cylinder_azimuth_deg"]),
        epoch_days_j2000=precession.days_since_j2000(epoch),
        duration_s=to_si(block["duration_hr"], "hour", "s"),
        day_s=to_si(1.0, "day", "s"),
        shadow_window_nodes=block["shadow_window_nodes"],
        shadow_circumference_nodes=block["shadow_circumference_nodes"],
        budget_rule=block["budget_rule"],
        extrapolation_rule=block["extrapolation_rule"],
    )


def _check_interface(design: Design, stick_design: Mapping) -> None:
    """Refuse a stick design sized for another stick length or spin rate than the design's."""
    pairs = (
        ("stick_length_m", design.geometry.stick_length_m),
        ("spin_rate_rad_s", design.spin.spin_rate_rad_s),
    )
    for key, value in pairs:
        # the interface is written to INTERFACE_DIGITS significant digits
        if not math.isclose(stick_design[key], value, rel_tol=1e-6):
            raise DesignError(
                f"stick_design {key} = {stick_design[key]!r} is not the design's {value!r}: "
                "the interface was sized for another design"
            )


def spin_axis_pointing(
    design: Design, stick_design: Mapping, settings: PointingSettings
) -> SpinPointing:
    """The design's spin-axis drift against its pointing budget (see the module's note on the
    torque path): three cylinders of the stick's diameter and length at the design's radius,
    the rigid three-stick inertia of the interface's masses, the design's spin rate."""
    _check_interface(design, stick_design)
    construction = stick_design["design"]
    if construction not in STICK_SURFACES:
        raise DesignError(f"stick construction {construction!r} is not one of {STICK_SURFACES}")
    diameter = stick_design[construction]["H_m"]
    stick_mass = stick_design["stick_mass_kg"]
    if not stick_design["stick_mass_includes_elements"]:
        stick_mass += stick_design["element_mass_kg"]
    # Appendix B's total: three sticks, their antenna elements and the joint allowance
    total_mass = 3.0 * (1.0 + stick_design["joint_mass_fraction"]) * stick_mass
    geometry = design.geometry
    inertia_xx, inertia_zz = spin_rules.three_stick_inertia_kg_m2(
        total_mass, geometry.half_stick_length_m, geometry.radius_m
    )
    cylinders = precession.ThreeCylinders(
        0.5 * diameter,
        geometry.half_stick_length_m,
        geometry.radius_m,
        settings.first_cylinder_azimuth_rad,
        settings.closed_ends,
    )
    # the spin axis stands on the equator (the thesis's initial state): the sun's declination
    # is its elevation above the spin plane
    middle = settings.epoch_days_j2000 + 0.5 * settings.duration_s / settings.day_s
    sun, _ = precession.sun_direction_eci(middle)
    declination = float(np.arcsin(sun[2]))
    force, torque = precession.spin_averaged_load(
        cylinders,
        settings.optics,
        declination,
        settings.shadow_window_nodes,
        settings.shadow_circumference_nodes,
    )
    transverse_torque = float(np.hypot(torque[0], torque[1]))
    spin = design.spin
    angular_momentum = inertia_zz * spin.spin_rate_rad_s
    daily = float(
        precession.precession_from_constant_torque_deg(
            transverse_torque, angular_momentum, settings.day_s
        )
    )
    interval = spin.attitude_adjustment_interval_days
    drift = float(spin_rules.weekly_precession_deg(daily, interval, settings.extrapolation_rule))
    budget = float(
        spin_rules.precession_budget_deg(
            spin.pointing_requirement_deg, spin.other_sources_allowance_1, settings.budget_rule
        )
    )
    # both extrapolation rules are proportional to the daily drift: the daily drift allowed
    allowed_daily = budget / float(
        spin_rules.weekly_precession_deg(1.0, interval, settings.extrapolation_rule)
    )
    least_momentum = transverse_torque * settings.day_s / math.tan(math.radians(allowed_daily))
    least_rate_rad_s = least_momentum / inertia_zz
    rev_per_hr_per_rad_s = spin.spin_rate_rev_per_hr / spin.spin_rate_rad_s
    return SpinPointing(
        spin_rate_rev_per_hr=spin.spin_rate_rev_per_hr,
        stick_construction=construction,
        stick_surface=STICK_SURFACES[construction],
        stick_diameter_m=diameter,
        total_mass_kg=total_mass,
        inertia_xx_kg_m2=inertia_xx,
        inertia_zz_kg_m2=inertia_zz,
        angular_momentum_n_m_s=angular_momentum,
        sun_declination_deg=math.degrees(declination),
        solar_force_n=float(np.linalg.norm(force)),
        solar_torque_n_m=transverse_torque,
        daily_drift_deg=daily,
        attitude_adjustment_interval_days=interval,
        drift_per_interval_deg=drift,
        pointing_requirement_deg=spin.pointing_requirement_deg,
        other_sources_allowance_1=spin.other_sources_allowance_1,
        budget_rule=settings.budget_rule,
        extrapolation_rule=settings.extrapolation_rule,
        budget_deg=budget,
        margin_vs_budget_1=(budget - drift) / budget,
        margin_vs_requirement_1=(
            spin.pointing_requirement_deg / drift - 1.0 if drift > 0.0 else math.inf
        ),
        meets_pointing_budget=drift <= budget,
        least_spin_rate_rev_per_hr=least_rate_rad_s * rev_per_hr_per_rad_s,
        least_spin_rate_spin_averaged=2.0 * math.pi / least_rate_rad_s < settings.day_s,
        drift_model=DRIFT_MODEL,
    )
