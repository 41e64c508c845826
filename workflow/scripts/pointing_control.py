"""Stage `pointing`, Chapter 4: the sources of control moment (seed 003 Secs. 4.1-4.6).

A sub-study with a rule of its own (`pointing_control`): the expelled mass, stored momentum,
aerodynamic surfaces, solar panels and magnetic loops read keys that nothing else in the chapter
reads, so that changing one re-runs this script, not the chapter. Its reproduced values, ledger
entries and macros join the chapter's.
"""

import math
from decimal import Decimal

from lss import pointing as pt
from pipeline.latex import number_tex, write_macros
from pipeline.pointing_common import KM, Book, Environment
from pipeline.scoring import printed_decimal, span_prediction


def main(snakemake):
    cfg = snakemake.params.cfg
    out = snakemake.output
    env = Environment(cfg)
    book = Book(snakemake.input.published)
    pub, say, matches, put, finding = book.pub, book.say, book.matches, book.put, book.finding

    gamma = math.radians(cfg["sun_angle_deg"])
    fd_ctrl = cfg["control_focal_ratio_1"]
    ps_design = cfg["solar_pressure_design_pa"]
    g0 = cfg["standard_gravity_m_per_s2"]
    isp = cfg["specific_impulse_s"]
    mission = cfg["mission_years"] * cfg["year_s"]
    # the chapter's coefficients at the control examples' f/D (App. B, Eq 7)
    cm_ctrl = pt.drag_moment_coefficient(fd_ctrl)
    cd_ctrl = pt.drag_coefficient_from_moment(fd_ctrl, cm_ctrl)

    # ------------------------------------------------------------- expelled mass
    ks_ctrl = pt.solar_moment_coefficient(fd_ctrl, gamma)
    k_avg = cfg["average_to_maximum_moment_1"] * ks_ctrl
    put("eq10_coefficient", k_avg, note="half of k_s, f/D = 1")
    # Eq 12 as the source evaluates it: four times its printed (rounded) Eq 10 coefficient, and
    # the example with that coefficient and the printed mission time
    put("eq12_coefficient", 4 * pub("eq10_coefficient"), note="4 x the printed Eq 10 coefficient")
    put("s41_mission_s", mission)
    mprop = pt.expelled_mass_per_area_solar(k_avg, ps_design, mission, g0, isp)
    mprop_printed = pt.expelled_mass_per_area_solar(
        pub("eq10_coefficient"), ps_design, pub("s41_mission_s"), g0, isp
    )
    put("eq12_example", mprop_printed, note="printed Eq 12 coefficient and t_m")
    finding(
        "pointing-eq12",
        "Sec. 4.1, Eq 12 and its example",
        f"m'_e = {say('eq12_coefficient')} p_s t_m/(G I_sp) = {say('eq12_example')} kg/m2.",
        f"The coefficient is 4 x {k_avg:.5f} = {4 * k_avg:.4f}; {say('eq12_coefficient')} is "
        f"four times the rounded {say('eq10_coefficient')}, and the example follows that "
        f"coefficient and t_m = {say('s41_mission_s')} s. Unrounded, m'_e is "
        f"{100 * (mprop / mprop_printed - 1):+.2f} % from the example.",
        f"Coefficient {4 * k_avg:.5f}; m'_e = {mprop:.5f} kg/m2 exact (t_m = {mission:.5g} s), "
        f"{mprop_printed:.5f} with the printed coefficient and t_m = {say('s41_mission_s')} s.",
    )
    # App. B's printed C_d at f/D = 1: Eq B-10 of its printed C_m (a tie, printed rounded down)
    cd_book = pt.drag_coefficient_from_moment(fd_ctrl, cfg["example_moment_coefficient_1"])
    put("eq15_cd", cd_book, note="Eq B-10 with App. B's printed C_m")
    book.explain("eq15_cd", "pointing-cm", book.truncates("eq15_cd"), "truncated")
    cd_stated = cfg["example_drag_coefficient_1"]
    m_exp = cfg["expellant_per_area_kg_per_m2"]
    pd_exp = pt.drag_pressure_for_expellant(m_exp, cd_stated, mission, g0, isp)
    put("eq15_example_pd", pd_exp, note="with the stated C_d")
    alt_stated = env.altitude_km(pd_exp, "linear")
    put("eq15_example_altitude", alt_stated, note="linear in the Sec. 3.2 table")
    pd_ten = pt.drag_pressure_for_expellant(
        m_exp * cfg["expellant_factor_1"], cd_stated, mission, g0, isp
    )
    alt_ten = env.altitude_km(pd_ten, "linear")
    put("eq15_tenfold_altitude", alt_ten, note="linear interpolation")
    alt_exact = env.altitude_km(pt.drag_pressure_for_expellant(m_exp, cd_ctrl, mission, g0, isp))

    # ------------------------------------------------------- stored angular momentum
    tip = pt.wheel_tip_speed(cfg["wheel_stress_pa"], cfg["wheel_density_kg_per_m3"])
    put("s42_tip_speed", tip)
    ratio_c = pt.wheel_to_jet_coefficient(tip, g0, isp)
    put("eq19_coefficient", ratio_c)
    put("eq19_gravity", g0, note="G of Eqs 12 and 15")
    misprint = pt.wheel_to_jet_coefficient(tip, pub("eq19_gravity"), isp)
    # every reading of Eq 19: the printed or exact tip speed, G of Eqs 12/15, as printed before
    # Eq 19, or standard; the G that the printed coefficient would need
    eq19_readings = {
        (t_name, g_name): pt.wheel_to_jet_coefficient(t_value, g_value, isp)
        for t_name, t_value in (
            ("exact tip speed", tip),
            ("printed tip speed", pub("s42_tip_speed")),
        )
        for g_name, g_value in (
            (f"G = {g0:g}", g0),
            (f"G = {say('eq19_gravity')}", pub("eq19_gravity")),
            (
                f"G = {cfg['standard_gravity_exact_m_per_s2']:g}",
                cfg["standard_gravity_exact_m_per_s2"],
            ),
        )
    }
    eq19_hits = [k for k, v in eq19_readings.items() if matches("eq19_coefficient", v)]
    g_needed = 4 * tip / (pub("eq19_coefficient") * isp)
    # the explanation: the coefficient is truncated, and the printed G is not the one used
    book.explain(
        "eq19_coefficient",
        "pointing-eq19",
        not eq19_hits and book.truncates("eq19_coefficient"),
        "truncated",
    )
    book.explain(
        "eq19_gravity",
        "pointing-eq19",
        book.one_digit_apart("eq19_gravity")
        and not any(
            matches("eq19_coefficient", v)
            for k, v in eq19_readings.items()
            if k[1] == f"G = {say('eq19_gravity')}"
        ),
        "one_digit",
    )
    finding(
        "pointing-eq19",
        "Sec. 4.2, Eq 19",
        f"Using G = {say('eq19_gravity')} m/s2 and I_sp = {isp:g} s, M_w/M_e = "
        f"{say('eq19_coefficient')} (m_w/m_e)(r/D).",
        f"4 sqrt(sigma/rho)/(G I_sp) is {ratio_c:.4f} with G = {g0:g}, truncated rather than "
        f"rounded in print; G = {say('eq19_gravity')} is a misprint of {g0:g} (it would give "
        f"{misprint:.3f}).",
        f"Coefficient {ratio_c:.4f} with G = {g0:g}; {misprint:.4f} with G = "
        f"{say('eq19_gravity')}; {len(eq19_readings)} readings (tip speed exact or printed, G = "
        f"{g0:g}, {say('eq19_gravity')} or {cfg['standard_gravity_exact_m_per_s2']:g}) give "
        f"{min(eq19_readings.values()):.4f} to {max(eq19_readings.values()):.4f}, "
        f"{len(eq19_hits)} of them the printed digits; the printed coefficient would need G = "
        f"{g_needed:.2f} m/s2.",
    )
    gyro = pt.gyrostabilizer(
        k_avg, ps_design, cfg["wheel_radius_m"], tip, cfg["wheel_mass_fraction_1"]
    )
    put("eq22_coefficient", gyro.moment_per_d3, "", "Eq 10 (average moment)")
    put("eq23_coefficient", gyro.momentum_per_wheel_mass)
    put("eq25_coefficient", gyro.roll_per_mass)
    put("eq27_coefficient", gyro.roll_per_area)
    put("eq28_coefficient", gyro.roll_with_fraction)
    roll_fav = (
        gyro.roll_with_fraction
        * cfg["favourable_diameter_m"] ** 3
        / cfg["favourable_mass_per_area_kg_per_m2"]
    )
    roll_unfav = (
        gyro.roll_with_fraction
        * cfg["unfavourable_diameter_m"] ** 3
        / cfg["unfavourable_mass_per_area_kg_per_m2"]
    )
    put("eq29_roll", roll_fav)
    put("eq30_roll", roll_unfav)
    # Eqs 31-32 as the source evaluates them: Eq 31 from its printed Eq 22 and 23
    # coefficients, Eq 32 from the printed Eq 31 coefficient and t_m, in the decimal arithmetic
    # of the printed numbers (the product lands on a rounding tie, which binary floats miss)
    yaw_coefficient_printed = pt.yaw_rate_coefficient(
        pub("eq22_coefficient"), pub("eq23_coefficient")
    )
    put("eq31_coefficient", yaw_coefficient_printed, note="printed Eq 22 and 23 coefficients")
    yaw = pt.yaw_drift(
        gyro.yaw_rate_per_area,
        cfg["yaw_diameter_m"],
        mission,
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
    put("eq32_yaw", yaw_printed, note="printed Eq 31 coefficient and t_m, decimal arithmetic")
    finding(
        "pointing-eq32",
        "Sec. 4.2, Eqs 22 and 31-32: the gyrostabilizer example",
        f"M_x is 'the maximum moment' from Eq 10; psi = {say('eq31_coefficient')} Dt, and "
        f"{say('eq32_yaw')} rad for D = {cfg['yaw_diameter_m']:g} m, t = "
        f"{cfg['mission_years']:g} years, m' = {cfg['yaw_wheel_mass_per_area_kg_per_m2']:g} kg/m2.",
        "Eq 31 lacks its divisor m'_w (the wheel's mass per unit area; the text's m' is m'_w). "
        f"{say('eq31_coefficient')} follows from the rounded Eq 22 and 23 coefficients "
        f"(M_x = {say('eq22_coefficient')} D^3, H = {say('eq23_coefficient')} m_w), and "
        f"{say('eq32_yaw')} from the rounded Eq 31 coefficient and t_m = "
        f"{say('s41_mission_s')} s; unrounded the yaw is {100 * (yaw / yaw_printed - 1):+.2f} % "
        "from it. "
        "Eq 10 is the average moment (half the maximum), so the roll and yaw errors of the "
        "maximum moment are twice Eqs 25-32.",
        f"psi = {gyro.yaw_rate_per_area:.5g} D t / m'_w = {yaw:.2f} rad exact; "
        f"{yaw_coefficient_printed:.5g} from the printed Eq 22 and 23 coefficients, "
        f"{yaw_printed:.4f} rad with the printed Eq 31 coefficient; maximum-moment roll for D = 1000 m, m' = 0.01: "
        f"{2 * roll_unfav:.3f} rad.",
    )

    # ------------------------------------------------------------ control surfaces
    cm_stated = cfg["example_moment_coefficient_1"]
    put("eq33_cm", cm_ctrl, note="Eq B-8")
    # the explanation (ledger pointing-cm): between Eq B-8's exact value and its leading term
    cm_lead = pt.drag_moment_coefficient_series(fd_ctrl, 1)
    book.explain(
        "eq33_cm",
        "pointing-cm",
        min(cm_ctrl, cm_lead) <= pub("eq33_cm") <= max(cm_ctrl, cm_lead),
        span_prediction(pub("eq33_cm"), [cm_ctrl, cm_lead]),
    )
    arm = cfg["control_arm_over_diameter_1"]
    put("eq35_coefficient", cm_stated / arm, note="with the stated C_m")
    best_alpha, best_value = pt.best_control_surface_angle()
    put("s44_max_plate", best_value)
    put("s44_best_angle", math.degrees(best_alpha))
    put("eq36_area_ratio", pt.aerodynamic_surface_area_ratio(cm_stated, arm), note="stated C_m")
    area_exact = pt.aerodynamic_surface_area_ratio(cm_ctrl, arm)
    put("eq37_coefficient", ks_ctrl)
    put("eq40_area_ratio", pt.solar_panel_area_ratio(ks_ctrl))

    # ----------------------------------------------------------------- magnetic
    field = pt.dipole_field(
        cfg["dipole_surface_field_t"],
        env.radius,
        cfg["magnetic_altitude_km"] * KM,
        math.radians(cfg["magnetic_latitude_deg"]),
    )
    field_eq = pt.dipole_field(
        cfg["dipole_surface_field_t"], env.radius, cfg["magnetic_altitude_km"] * KM, 0.0
    )
    put("s46_field", field, note=f"dipole at latitude {cfg['magnetic_latitude_deg']:g} deg")
    mag = pt.magnetic_torque_per_mass(
        cfg["magnetic_field_t"],
        cfg["power_mass_kg_per_w"],
        cfg["conductor_resistivity_ohm_m"],
        cfg["conductor_density_kg_per_m3"],
    )
    put("eq43_coefficient", mag)
    panel = pt.solar_panel_torque_per_mass(ps_design, cfg["panel_area_per_mass_m2_per_kg"])
    put("eq45_coefficient", panel)

    book.write(out.reproduced, out.ledger)
    macros = {
        "AltitudeExact": f"{alt_exact:.0f}",
        "AltitudeStated": f"{alt_stated:.0f}",
        "AltitudeTenfold": f"{alt_ten:.0f}",
        "ExpellantFactor": f"{cfg['expellant_factor_1']:g}",
        "AreaExact": f"{area_exact:.4f}",
        "PropellantMass": f"{mprop:.4f}",
        "Yaw": f"{yaw:.2f}",
        "Field": number_tex(f"{field:.2e}"),
        "FieldEquator": number_tex(f"{field_eq:.2e}"),
        "PrintedGravity": say("eq19_gravity"),
        "MagneticAltitude": f"{cfg['magnetic_altitude_km']:g}",
        "MissionYears": f"{cfg['mission_years']:g}",
        "SpecificImpulse": f"{isp:g}",
        "Gravity": f"{g0:g}",
    }
    write_macros(out.macros, "Pointing", macros)


if __name__ == "__main__":
    main(snakemake)  # noqa: F821  (injected by Snakemake)
