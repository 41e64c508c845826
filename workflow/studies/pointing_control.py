"""Pointing study, Chapter 4: the sources of control moment (seed 003 Secs. 4.1-4.6): expelled
mass, stored angular momentum, aerodynamic surfaces, solar panels and magnetic loops.

Pure functions from the keys of rule `pointing_control` (:func:`build_inputs`) and the stage's
printed values to a :class:`ControlResults`: the scored rows with the ledger entries that
explain them, the values the section quotes and the facts the ledger's words are filled from.
The searches behind the explanations (the readings of Eq 19, the truncations and misprints)
are here too. No file I/O, no LaTeX.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from decimal import Decimal

from lss import pointing as pt
from pipeline.scoring import printed_decimal, span_prediction
from studies.pointing_common import KM, Environment, ScoreSheet


@dataclass(frozen=True)
class ControlInputs:
    """The block's keys that Chapter 4 reads, by their config names (units in the names)."""

    block: Mapping
    environment: Environment
    printed: Mapping[str, str]


@dataclass(frozen=True)
class ControlResults:
    inputs: ControlInputs
    scored: tuple[dict, ...]  # id, reproduced, ledger, prediction: in the order computed
    values: Mapping[str, float]  # what the section quotes, by name
    facts: Mapping


def build_inputs(block: Mapping, printed: Mapping[str, str]) -> ControlInputs:
    """The study's inputs: the rule's keys of the ``pointing`` block and the published values
    as printed (id -> text)."""
    return ControlInputs(
        block=block, environment=Environment.from_block(block), printed=dict(printed)
    )


@dataclass(frozen=True)
class ControlBasis:
    """What Chapter 4's sections share: the control examples' f/D, the design solar pressure,
    G and I_sp of the jets, the mission time, and the chapter's coefficients at that f/D (C_m of
    Eq B-8, C_d of Eq B-10, k_s of Eq 7 and the average moment's share of it, Eq 10)."""

    focal_ratio: float
    solar_pressure_pa: float
    gravity_m_per_s2: float
    specific_impulse_s: float
    mission_s: float
    moment_coefficient: float
    drag_coefficient: float
    solar_coefficient: float
    average_coefficient: float


def control_basis(cfg: Mapping) -> ControlBasis:
    focal_ratio = cfg["control_focal_ratio_1"]
    moment_coefficient = pt.drag_moment_coefficient(focal_ratio)
    solar_coefficient = pt.solar_moment_coefficient(focal_ratio, math.radians(cfg["sun_angle_deg"]))
    return ControlBasis(
        focal_ratio=focal_ratio,
        solar_pressure_pa=cfg["solar_pressure_design_pa"],
        gravity_m_per_s2=cfg["standard_gravity_m_per_s2"],
        specific_impulse_s=cfg["specific_impulse_s"],
        mission_s=cfg["mission_years"] * cfg["year_s"],
        moment_coefficient=moment_coefficient,
        drag_coefficient=pt.drag_coefficient_from_moment(focal_ratio, moment_coefficient),
        solar_coefficient=solar_coefficient,
        average_coefficient=cfg["average_to_maximum_moment_1"] * solar_coefficient,
    )


def expelled_mass_study(
    cfg: Mapping, env: Environment, sheet: ScoreSheet, basis: ControlBasis
) -> dict:
    """Sec. 4.1: the expelled mass of jets against the solar moment (Eqs 10-12) and against
    drag (Eq 15), scored as the source evaluates them (its rounded coefficients and t_m)."""
    pub, put = sheet.number, sheet.put
    focal_ratio, solar_pressure = basis.focal_ratio, basis.solar_pressure_pa
    gravity, specific_impulse = basis.gravity_m_per_s2, basis.specific_impulse_s
    mission_s = basis.mission_s
    average_coefficient, drag_coefficient = basis.average_coefficient, basis.drag_coefficient
    put("eq10_coefficient", average_coefficient)
    # Eq 12 as the source evaluates it: four times its printed (rounded) Eq 10 coefficient, and
    # the example with that coefficient and the printed mission time
    put("eq12_coefficient", 4 * pub("eq10_coefficient"))
    put("s41_mission_s", mission_s)
    expelled = pt.expelled_mass_per_area_solar(
        average_coefficient, solar_pressure, mission_s, gravity, specific_impulse
    )
    expelled_printed = pt.expelled_mass_per_area_solar(
        pub("eq10_coefficient"), solar_pressure, pub("s41_mission_s"), gravity, specific_impulse
    )
    put("eq12_example", expelled_printed)
    # App. B's printed C_d at f/D = 1: Eq B-10 of its printed C_m (a tie, printed rounded down)
    put(
        "eq15_cd", pt.drag_coefficient_from_moment(focal_ratio, cfg["example_moment_coefficient_1"])
    )
    sheet.explain("eq15_cd", "pointing-cm", sheet.truncates("eq15_cd"), "truncated")
    stated_drag = cfg["example_drag_coefficient_1"]
    expellant = cfg["expellant_per_area_kg_per_m2"]
    pressure_stated = pt.drag_pressure_for_expellant(
        expellant, stated_drag, mission_s, gravity, specific_impulse
    )
    put("eq15_example_pd", pressure_stated)
    altitude_stated = env.altitude_km(pressure_stated, "linear")
    put("eq15_example_altitude", altitude_stated)
    pressure_tenfold = pt.drag_pressure_for_expellant(
        expellant * cfg["expellant_factor_1"], stated_drag, mission_s, gravity, specific_impulse
    )
    altitude_tenfold = env.altitude_km(pressure_tenfold, "linear")
    put("eq15_tenfold_altitude", altitude_tenfold)
    altitude_exact = env.altitude_km(
        pt.drag_pressure_for_expellant(
            expellant, drag_coefficient, mission_s, gravity, specific_impulse
        )
    )

    return {
        "altitude_exact_km": altitude_exact,
        "altitude_stated_km": altitude_stated,
        "altitude_tenfold_km": altitude_tenfold,
        "expelled_mass_kg_per_m2": expelled,
        "average_coefficient": average_coefficient,
        "eq12_coefficient": 4 * average_coefficient,
        "expelled_printed_kg_per_m2": expelled_printed,
        "expelled_excess_percent": 100 * (expelled / expelled_printed - 1),
        "mission_s": mission_s,
    }


def stored_momentum_study(cfg: Mapping, sheet: ScoreSheet, basis: ControlBasis) -> dict:
    """Sec. 4.2: wheels against jets (Eq 19, with every reading behind the explanation of its
    printed coefficient and G) and the gyrostabilizer example (Eqs 22-32)."""
    pub, put = sheet.number, sheet.put
    solar_pressure = basis.solar_pressure_pa
    gravity, specific_impulse = basis.gravity_m_per_s2, basis.specific_impulse_s
    mission_s = basis.mission_s
    say, matches = sheet.text, sheet.matches
    tip_speed = pt.wheel_tip_speed(cfg["wheel_stress_pa"], cfg["wheel_density_kg_per_m3"])
    put("s42_tip_speed", tip_speed)
    wheel_ratio = pt.wheel_to_jet_coefficient(tip_speed, gravity, specific_impulse)
    put("eq19_coefficient", wheel_ratio)
    put("eq19_gravity", gravity)
    misprint = pt.wheel_to_jet_coefficient(tip_speed, pub("eq19_gravity"), specific_impulse)
    # every reading of Eq 19: the printed or exact tip speed, G of Eqs 12/15, as printed before
    # Eq 19, or standard; the G that the printed coefficient would need
    gravities = {
        "chapter": gravity,
        "printed": pub("eq19_gravity"),
        "standard": cfg["standard_gravity_exact_m_per_s2"],
    }
    tip_speeds = {"exact": tip_speed, "printed": pub("s42_tip_speed")}
    eq19_readings = {
        (tip_name, gravity_name): pt.wheel_to_jet_coefficient(tip, g_value, specific_impulse)
        for tip_name, tip in tip_speeds.items()
        for gravity_name, g_value in gravities.items()
    }
    eq19_hits = [k for k, v in eq19_readings.items() if matches("eq19_coefficient", v)]
    gravity_needed = 4 * tip_speed / (pub("eq19_coefficient") * specific_impulse)
    # the explanation: the coefficient is truncated, and the printed G is not the one used
    sheet.explain(
        "eq19_coefficient",
        "pointing-eq19",
        not eq19_hits and sheet.truncates("eq19_coefficient"),
        "truncated",
    )
    sheet.explain(
        "eq19_gravity",
        "pointing-eq19",
        sheet.one_digit_apart("eq19_gravity")
        and not any(
            matches("eq19_coefficient", v)
            for (_, gravity_name), v in eq19_readings.items()
            if gravity_name == "printed"
        ),
        "one_digit",
    )
    gyro = pt.gyrostabilizer(
        basis.average_coefficient,
        solar_pressure,
        cfg["wheel_radius_m"],
        tip_speed,
        cfg["wheel_mass_fraction_1"],
    )
    put("eq22_coefficient", gyro.moment_per_d3)
    put("eq23_coefficient", gyro.momentum_per_wheel_mass)
    put("eq25_coefficient", gyro.roll_per_mass)
    put("eq27_coefficient", gyro.roll_per_area)
    put("eq28_coefficient", gyro.roll_with_fraction)
    roll_favourable = (
        gyro.roll_with_fraction
        * cfg["favourable_diameter_m"] ** 3
        / cfg["favourable_mass_per_area_kg_per_m2"]
    )
    roll_unfavourable = (
        gyro.roll_with_fraction
        * cfg["unfavourable_diameter_m"] ** 3
        / cfg["unfavourable_mass_per_area_kg_per_m2"]
    )
    put("eq29_roll", roll_favourable)
    put("eq30_roll", roll_unfavourable)
    # Eqs 31-32 as the source evaluates them: Eq 31 from its printed Eq 22 and 23
    # coefficients, Eq 32 from the printed Eq 31 coefficient and t_m, in the decimal arithmetic
    # of the printed numbers (the product lands on a rounding tie, which binary floats miss)
    yaw_coefficient_printed = pt.yaw_rate_coefficient(
        pub("eq22_coefficient"), pub("eq23_coefficient")
    )
    put("eq31_coefficient", yaw_coefficient_printed)
    yaw = pt.yaw_drift(
        gyro.yaw_rate_per_area,
        cfg["yaw_diameter_m"],
        mission_s,
        cfg["yaw_wheel_mass_per_area_kg_per_m2"],
    )
    yaw_printed = float(
        pt.yaw_drift(
            printed_decimal(say("eq31_coefficient")),
            Decimal(repr(cfg["yaw_diameter_m"])),
            printed_decimal(say("s41_mission_s")),
            Decimal(repr(cfg["yaw_wheel_mass_per_area_kg_per_m2"])),
        )
    )
    put("eq32_yaw", yaw_printed)

    return {
        "yaw_rad": yaw,
        "wheel_ratio": wheel_ratio,
        "misprint_ratio": misprint,
        "gravities": gravities,
        "eq19_readings": len(eq19_readings),
        "eq19_least": min(eq19_readings.values()),
        "eq19_greatest": max(eq19_readings.values()),
        "eq19_hits": len(eq19_hits),
        "gravity_needed_m_per_s2": gravity_needed,
        "yaw_printed_rad": yaw_printed,
        "yaw_excess_percent": 100 * (yaw / yaw_printed - 1),
        "yaw_rate_per_area": gyro.yaw_rate_per_area,
        "yaw_coefficient_printed": yaw_coefficient_printed,
        # Eq 10 is the average moment: the maximum moment's roll is twice Eq 30's
        "roll_unfavourable_maximum_moment_rad": 2 * roll_unfavourable,
    }


def control_surface_study(cfg: Mapping, sheet: ScoreSheet, basis: ControlBasis) -> dict:
    """Secs. 4.4-4.5: aerodynamic control surfaces (Eqs 33-36) and solar panels (Eqs 37-40)."""
    pub, put = sheet.number, sheet.put
    focal_ratio, moment_coefficient = basis.focal_ratio, basis.moment_coefficient
    solar_coefficient = basis.solar_coefficient
    stated_moment = cfg["example_moment_coefficient_1"]
    put("eq33_cm", moment_coefficient)
    # the explanation (ledger pointing-cm): between Eq B-8's exact value and its leading term
    moment_leading = pt.drag_moment_coefficient_series(focal_ratio, 1)
    sheet.explain(
        "eq33_cm",
        "pointing-cm",
        min(moment_coefficient, moment_leading)
        <= pub("eq33_cm")
        <= max(moment_coefficient, moment_leading),
        span_prediction(pub("eq33_cm"), [moment_coefficient, moment_leading]),
    )
    arm = cfg["control_arm_over_diameter_1"]
    put("eq35_coefficient", stated_moment / arm)
    best_angle, best_plate = pt.best_control_surface_angle()
    put("s44_max_plate", best_plate)
    put("s44_best_angle", math.degrees(best_angle))
    put("eq36_area_ratio", pt.aerodynamic_surface_area_ratio(stated_moment, arm))
    area_exact = pt.aerodynamic_surface_area_ratio(moment_coefficient, arm)
    put("eq37_coefficient", solar_coefficient)
    put("eq40_area_ratio", pt.solar_panel_area_ratio(solar_coefficient))

    return {"area_ratio_exact": area_exact}


def magnetic_study(cfg: Mapping, env: Environment, sheet: ScoreSheet, basis: ControlBasis) -> dict:
    """Sec. 4.6: the dipole field at the example's altitude and latitude, magnetic loops
    (Eq 43) and solar panels as torquers (Eq 45)."""
    put, solar_pressure = sheet.put, basis.solar_pressure_pa
    altitude_m = cfg["magnetic_altitude_km"] * KM
    surface_field = cfg["dipole_surface_field_t"]
    field = pt.dipole_field(
        surface_field,
        env.earth_radius_m,
        altitude_m,
        math.radians(cfg["magnetic_latitude_deg"]),
    )
    field_equator = pt.dipole_field(surface_field, env.earth_radius_m, altitude_m, 0.0)
    put("s46_field", field)
    put(
        "eq43_coefficient",
        pt.magnetic_torque_per_mass(
            cfg["magnetic_field_t"],
            cfg["power_mass_kg_per_w"],
            cfg["conductor_resistivity_ohm_m"],
            cfg["conductor_density_kg_per_m3"],
        ),
    )
    put(
        "eq45_coefficient",
        pt.solar_panel_torque_per_mass(solar_pressure, cfg["panel_area_per_mass_m2_per_kg"]),
    )

    return {"field_t": field, "field_equator_t": field_equator}


VALUE_NAMES = (
    "altitude_exact_km",
    "altitude_stated_km",
    "altitude_tenfold_km",
    "area_ratio_exact",
    "expelled_mass_kg_per_m2",
    "yaw_rad",
    "field_t",
    "field_equator_t",
)


def run(inputs: ControlInputs) -> ControlResults:
    cfg, env = inputs.block, inputs.environment
    sheet = ScoreSheet(inputs.printed)
    basis = control_basis(cfg)
    found = {
        **expelled_mass_study(cfg, env, sheet, basis),
        **stored_momentum_study(cfg, sheet, basis),
        **control_surface_study(cfg, sheet, basis),
        **magnetic_study(cfg, env, sheet, basis),
    }
    values = {name: found[name] for name in VALUE_NAMES}
    facts = {
        **found,
        "config": cfg,
        "printed": {key: sheet.text(key) for key in inputs.printed},
    }
    return ControlResults(inputs=inputs, scored=sheet.records(), values=values, facts=facts)
