"""Stage `pointing`: disturbing torques and pointing errors of large Earth-oriented reflectors
(seed 003, Chapter 1 without Appendix C).

Thin adapter: reads the config block, the published values and the standard-atmosphere data,
calls `lss.pointing` and `lss.pointing_dynamics`, and writes tables, figures, the reproduced
values, the ledger, macros and headline numbers. Chapter 4 (the sources of control moment) is
`pointing_control.py`, Appendix F `pointing_feedback.py`: rules of their own.
"""

import math

import numpy as np
import pandas as pd

from lss import pointing as pt
from lss import pointing_dynamics as dyn
from pipeline import figures
from pipeline.io import write_csv, write_json
from pipeline.latex import number_tex, write_macros, write_table
from pipeline.pointing_common import KM, Book, Environment

TAGS = {0.5: "05", 1.0: "10", 2.0: "20"}


def fd_tag(focal_ratio):
    return TAGS.get(focal_ratio, f"{focal_ratio:g}".replace(".", ""))


def main(snakemake):
    cfg = snakemake.params.cfg
    out = snakemake.output
    env = Environment(cfg)
    book = Book(snakemake.input.published)
    printed = book.printed
    pub, say, matches, put, finding = book.pub, book.say, book.matches, book.put, book.finding

    focal_ratios = cfg["focal_ratios_1"]
    gamma = math.radians(cfg["sun_angle_deg"])
    fd_ctrl = cfg["control_focal_ratio_1"]
    ps = cfg["solar_pressure_pa"]
    ps_design = cfg["solar_pressure_design_pa"]

    # ------------------------------------------------------------ orbit and penumbra
    h_pen = cfg["penumbra_altitude_km"] * KM
    sun_diameter = pt.sun_angular_diameter(cfg["sun_radius_m"], cfg["astronomical_unit_m"])
    pen_time, pen_length = pt.penumbra_crossing(env.mu, env.radius, h_pen, sun_diameter)
    period = pt.orbital_period(env.mu, env.radius, h_pen)
    put("s31_penumbra_time", pen_time, note="Sun's angular diameter / Omega")
    put("s33_penumbra_length", pen_length / KM, note="circular speed x crossing time")
    put("s33_period_over_penumbra", period / pen_time, "pointing-penumbra-fraction")
    finding(
        "pointing-penumbra-fraction",
        "Sec. 3.3: penumbra crossing against the orbital period",
        f"Eight seconds is less than 1/{say('s33_period_over_penumbra')} of the orbital period "
        "(500 km).",
        f"The crossing is about 1/{period / pen_time:.0f} of the period, not below "
        f"1/{say('s33_period_over_penumbra')}; the conclusion (a short transient against the "
        "pitch period) is unchanged.",
        f"Crossing {pen_time:.2f} s (Sun {math.degrees(sun_diameter):.3f} deg across, Omega "
        f"{2 * math.pi / period:.4e} rad/s); period {period:.0f} s; ratio {pen_time / period:.2e} "
        f"= 1/{period / pen_time:.0f}.",
    )
    solar_check = 2 * cfg["solar_constant_w_per_m2"] / cfg["speed_of_light_m_per_s"]
    put("s33_ps", solar_check, note="2 S / c, perfect reflection at 1 au")

    omega_rows = []
    for key in [k for k in printed if k.startswith("s51_omega2_")]:
        tail = key.rsplit("_", 1)[1]
        if tail == "geo":
            value = pt.synchronous_rate_squared(cfg["sidereal_day_s"])
            h_km = (env.mu / value) ** (1 / 3) / KM - env.radius / KM
        else:
            h_km = float(tail)
            value = env.rate2(h_km)
        omega_rows.append(
            {
                "altitude_km": h_km,
                "omega2_e6": value * 1e6,
                "printed": pub(key),
                "rounds": matches(key, value * 1e6),
            }
        )
        led = "" if matches(key, value * 1e6) else "pointing-omega-table"
        put(key, value * 1e6, led)
    omega_table = pd.DataFrame(omega_rows)
    slips = omega_table[~omega_table.rounds]
    finding(
        "pointing-omega-table",
        "Sec. 5.1 table of Omega^2 against altitude",
        "Omega^2 x 1e6 = "
        + ", ".join(say(k) for k in printed if k.startswith("s51_omega2_"))
        + " (rad/s)^2 for h = 0 to GEO.",
        "mu/(R + h)^3 with the Earth's mean radius reproduces the table; the entries listed in "
        "the evidence are truncated in their last digit instead of rounded.",
        f"mu = {env.mu:.6e} m3/s2, R = {env.radius / KM:g} km: "
        + ", ".join(
            f"{r.altitude_km:.0f} km: {r.omega2_e6:.5f} (printed {r.printed:g})"
            for r in slips.itertuples()
        )
        + ".",
    )

    # ------------------------------------------------------------- drag pressure
    ussa = pd.read_csv(snakemake.input.atmosphere)
    cn = cfg["normal_force_coefficient_1"]
    pd_rows = []
    for h_km, rho in zip(ussa["altitude_km"], ussa["density_kg_per_m3"], strict=True):
        key = f"s32_pd_{int(h_km)}"
        speed = pt.circular_speed(env.mu, env.radius, h_km * KM)
        model = 0.5 * rho * speed**2 * cn
        if key in printed:
            put(key, model, "pointing-atmosphere", "1976 Standard Atmosphere, circular speed")
            pd_rows.append(
                {
                    "altitude_km": h_km,
                    "printed": pub(key),
                    "ussa1976": model,
                    "ratio": pub(key) / model,
                    "implied_density": 2 * pub(key) / (cn * speed**2),
                }
            )
    pd_table = pd.DataFrame(pd_rows)
    finding(
        "pointing-atmosphere",
        "Sec. 3.2 table of the drag pressure P_d",
        f"P_d = rho V^2 C_N / 2 from {say('s32_pd_300')} N/m2 at 300 km to {say('s32_pd_1000')} "
        "at 1000 km.",
        "The table is not the 1976 Standard Atmosphere (moderate solar activity): it is "
        f"{pd_table.ratio.min():.1f} to {pd_table.ratio.max():.1f} times denser, by a factor "
        "that mostly grows with altitude, the signature of a hotter (high solar activity) "
        "thermosphere. The chapter's own table is used for every other result.",
        "Printed / 1976 standard: "
        + ", ".join(f"{r.altitude_km:.0f} km {r.ratio:.2f}" for r in pd_table.itertuples())
        + ".",
    )
    put("s32_ps_crossover", env.altitude_km(ps), note="log-linear in the Sec. 3.2 table")

    # ------------------------------------------------------- aerodynamic coefficients
    coefficient_rows = []
    cm_of, cd_of = {}, {}
    for fd in focal_ratios:
        tag = fd_tag(fd)
        cm = pt.drag_moment_coefficient(fd)
        cd = pt.drag_coefficient_from_moment(fd, cm)
        cm_num, cd_num = pt.drag_coefficients_numerical(fd)
        ks = pt.solar_moment_coefficient(fd, gamma)
        ks_cap = pt.solar_moment_coefficient_cap(fd, gamma)
        cm_of[fd], cd_of[fd] = cm, cd
        theta = pt.cap_half_angle(fd)
        naive = 4 / (3 * math.pi) * fd**3 * 6.4 * theta**5
        coefficient_rows.append(
            {
                "f_over_d": fd,
                "cm": cm,
                "cm_numerical": cm_num,
                "cm_leading": naive,
                "cd": cd,
                "cd_numerical": cd_num,
                "ks": ks,
                "ks_cap": ks_cap,
                "cm_printed": pub(f"appB_cm_{tag}"),
                "cd_printed": pub(f"appB_cd_{tag}"),
                "ks_printed": pub(f"s33_ks_{tag}"),
            }
        )
        led = "" if tag == "05" else "pointing-cm"
        put(f"appB_cm_{tag}", cm, led, "Eq B-8 (series near theta_D = 0)")
        put(f"s32_cm_{tag}", cm, led, "Eq B-8")
        put(f"appB_cd_{tag}", cd, led, "Eq B-10")
        put(f"s33_ks_{tag}", ks, note="Eq 7")
    coefficients = pd.DataFrame(coefficient_rows)
    cm_ctrl = pt.drag_moment_coefficient(fd_ctrl)
    c1 = coefficients.set_index("f_over_d")
    finding(
        "pointing-cm",
        "App. B: drag moment coefficient C_m for f/D = 1 and 2",
        f"C_m = {say('appB_cm_10')} (f/D = 1) and {say('appB_cm_20')} (f/D = 2); C_d = "
        f"{say('appB_cd_10')} and {say('appB_cd_20')}.",
        "Eq B-8 evaluated exactly, and an independent surface integration of the Newtonian "
        "pressure with the moment taken about the vertex, agree to "
        f"{max(abs(coefficients.cm_numerical / coefficients.cm - 1)):.0e} and give lower values: "
        "12 theta - 8 sin 2theta + sin 4theta cancels to about 6.4 theta^5, and the printed values "
        "look like that cancellation done with too few digits. Everything built on C_m (Sec. 3.2 "
        "moment table, Eqs 15 and 33-36, Eq 53) inherits the difference.",
        "; ".join(
            f"f/D = {fd:g}: C_m = {c1.cm[fd]:.5g} (surface integral {c1.cm_numerical[fd]:.5g}, "
            f"printed {c1.cm_printed[fd]:g}, {100 * (c1.cm_printed[fd] / c1.cm[fd] - 1):+.1f} %), "
            f"C_d = {c1.cd[fd]:.4g}"
            for fd in focal_ratios
        )
        + ".",
    )
    ks_ratio = pt.solar_moment_coefficient_cap(fd_ctrl, gamma) / pt.solar_moment_coefficient(
        fd_ctrl, gamma
    )
    finding(
        "pointing-solar-cap",
        "Sec. 3.3, Eqs 5-7: the solar moment coefficient k_s",
        "k_s = (1/24)(D/f) sin 2gamma, Eq 5 for a strip of chord D applied to the whole disc.",
        "Integrating the reflected-light pressure over the spherical cap (no shading) gives "
        "exactly (1/32)(D/f) sin 2gamma: the chords away from the centre line are shorter than "
        "D, so Eq 7 overstates the moment by 4/3. The chapter's k_s values follow Eq 7; results "
        "that use k_s (Eqs 10-12, 22-32, 37-40, 58-60) are conservative by that factor.",
        f"Cap integration at gamma = {cfg['sun_angle_deg']:g} deg: "
        + ", ".join(f"f/D = {fd:g}: {c1.ks_cap[fd]:.5f}" for fd in focal_ratios)
        + f"; ratio to Eq 7 = {ks_ratio:.4f}.",
    )

    # Sec. 3.2 moment table at 500 km with the exact C_m
    p500 = env.pd(cfg["moment_table_altitude_km"])
    moment_rows = []
    for fd in focal_ratios:
        row = {"f_over_d": fd}
        for d in cfg["diameters_m"]:
            key = f"s32_md_{fd_tag(fd)}_{d:g}"
            value = pt.drag_moment(cm_of[fd], p500, d)
            row[f"m{d:g}"] = value
            row[f"p{d:g}"] = pub(key) if key in printed else math.nan
            if key in printed:
                put(key, value, "pointing-moment-table")
        moment_rows.append(row)
    moments = pd.DataFrame(moment_rows)
    back = {
        fd: [
            pub(f"s32_md_{fd_tag(fd)}_{d:g}") / (math.pi / 4 * p500 * d**3)
            for d in cfg["diameters_m"]
        ]
        for fd in focal_ratios
    }
    finding(
        "pointing-moment-table",
        "Sec. 3.2 table of M_d against D and f/D at 500 km",
        f"M_d = C_m (pi/4) P_d D^3 with P_d = {say('s32_pd_500')} N/m2: "
        f"{say('s32_md_05_100')}, {say('s32_md_05_300')}, {say('s32_md_05_1000')} N m "
        "(f/D = 0.5) ...",
        "The 300 m and 1000 m columns follow Eq 2 with C_m close to, but not equal to, the "
        f"tabulated values; the 100 m entries for f/D = 0.5 and 1 ({say('s32_md_05_100')} and "
        f"{say('s32_md_10_100')}) are too large for any of them. With the exact C_m the table "
        "is the one printed in this report.",
        "C_m implied by each printed moment: "
        + "; ".join(
            f"f/D = {fd:g}: " + ", ".join(f"{v:.4g}" for v in back[fd]) for fd in focal_ratios
        )
        + f"; exact C_m {', '.join(f'{cm_of[fd]:.4g}' for fd in focal_ratios)}.",
    )

    # --------------------------------------- Secs. 4.5 and 5.4: solar against drag
    # (the rest of Chapter 4, the sources of control moment, is pointing_control.py)
    ks_ctrl = pt.solar_moment_coefficient(fd_ctrl, gamma)
    cm_stated = cfg["example_moment_coefficient_1"]
    crossover = env.altitude_km(ks_ctrl * ps_design / cm_stated)
    crossover_exact = env.altitude_km(ks_ctrl * ps_design / cm_ctrl)
    put("s45_solar_over_drag_km", crossover, "pointing-crossover", "k_s p_s = C_m P_d")
    amp2 = cfg["second_harmonic_amplification_1"]
    harmonic_cross = env.altitude_km(ks_ctrl * ps_design * amp2 / cm_stated)
    put("s54_harmonic_over_steady_km", harmonic_cross, "pointing-crossover", "Eq 59 = Eq 52")
    finding(
        "pointing-crossover",
        "Secs. 4.5 and 5.4: where solar pressure overtakes drag",
        f"Above {say('s45_solar_over_drag_km')} km the maximum solar moment exceeds the steady "
        "drag moment (Sec. 4.5); the second-harmonic solar response exceeds the steady drag "
        f"response above {say('s54_harmonic_over_steady_km')} km (Sec. 5.4).",
        "Both statements compare k_s p_s with C_m P_d (Eq 59 with amplification 1 against Eq 52), "
        "so they share one crossover, and it is lower than either: both statements hold, but "
        "the thresholds are not where the text puts them.",
        f"k_s p_s = {ks_ctrl * ps_design:.3e} N/m2 equals C_m P_d at {crossover:.0f} km "
        f"(C_m = {cm_stated:g}) or {crossover_exact:.0f} km (exact C_m), log-linear in the "
        "Sec. 3.2 table.",
    )

    # ------------------------------------------------------ gravity gradient, rigid
    shape, dist = cfg["reflector_shape"], cfg["reflector_mass_distribution"]
    feed_rows = []
    for fd in focal_ratios:
        tag = fd_tag(fd)
        row = {"f_over_d": fd, "printed": pub(f"s51_feed_{tag}")}
        for s in pt.SHAPES:
            for m in pt.MASS_DISTRIBUTIONS:
                row[f"{s}_{m}"] = pt.minimum_feed_ratio(fd, s, m)
        chosen = row[f"{shape}_{dist}"]
        feed_rows.append(row)
        for sec in ("s35", "s51"):
            key = f"{sec}_feed_{tag}"
            led = "" if matches(key, chosen) else "pointing-feed-mass"
            put(key, chosen, led, f"{shape}, mass per unit {dist} area")
    feeds = pd.DataFrame(feed_rows)
    example = pt.reflector_feed_inertia(fd_ctrl, cfg["example_feed_ratio_1"], shape, dist)
    variants = {
        (s, m): pt.reflector_feed_inertia(fd_ctrl, cfg["example_feed_ratio_1"], s, m)
        for s in pt.SHAPES
        for m in pt.MASS_DISTRIBUTIONS
    }
    put("eq53_ci", example.coefficient, note=f"{shape}, per unit {dist} area")
    put("s53_ci", example.coefficient, note=f"{shape}, per unit {dist} area")
    put("eq53_ratio", example.ratio)
    finding(
        "pointing-feed-mass",
        "Secs. 3.5 and 5.1: minimum feed mass for gravity-gradient stability",
        f"m_feed/m_refl of about {say('s51_feed_05')}, {say('s51_feed_10')} and "
        f"{say('s51_feed_20')} for f/D = 0.5, 1 and 2 (reflector mass uniform, supports "
        "massless).",
        f"The reflector model that reproduces Eq 53 to four digits ({shape}, mass uniform per "
        f"unit {dist} area, point feed at the focus) gives the f/D = 1 entry; the table's "
        f"{say('s51_feed_05')} and {say('s51_feed_20')} are rounded loosely ('approximate'), "
        f"{say('s51_feed_20')} on the unsafe side.",
        "Minimum feed ratio by model (f/D = 0.5, 1, 2): "
        + "; ".join(
            f"{s}/{m}: " + ", ".join(f"{v:.4f}" for v in feeds[f"{s}_{m}"])
            for s in pt.SHAPES
            for m in pt.MASS_DISTRIBUTIONS
        )
        + "; C_i and I_zz/I_xx at feed 1/2, f/D = 1: "
        + "; ".join(f"{s}/{m} {v.coefficient:.5f}, {v.ratio:.4f}" for (s, m), v in variants.items())
        + ".",
    )

    omega2_stated = cfg["example_omega_squared_rad2_per_s2"]
    rate_ex = env.rate2(cfg["example_altitude_km"])
    put("eq53_omega2", rate_ex, "pointing-eq53-omega")
    p_ex = env.pd(cfg["example_altitude_km"])
    theta0 = pt.steady_pitch_error(cm_stated, p_ex, example.coefficient, omega2_stated, 1.0)
    theta0_consistent = pt.steady_pitch_error(cm_ctrl, p_ex, example.coefficient, rate_ex, 1.0)
    put("eq53_pitch", theta0, note="stated C_m and Omega^2, C_i from the mass model")
    put("s51_md_limit", theta0 / cfg["pointing_tolerance_rad"])
    wy = pt.pitch_frequency_ratio(example.ratio)
    put("eq56_frequency", wy)
    amp = pt.amplification(cfg["harmonic_order_1"] / wy)
    put("eq57_amplification", amp)
    put("eq59_kp", ks_ctrl, note="k_s(45 deg): sin 2gamma turns at 2 Omega")
    put("eq59_ps", ps_design, "pointing-eq59-ps")
    theta2 = (
        pt.steady_pitch_error(ks_ctrl, ps_design, example.coefficient, omega2_stated, 1.0) * amp
    )
    theta2_consistent = (
        pt.steady_pitch_error(ks_ctrl, ps_design, example.coefficient, rate_ex, 1.0) * amp
    )
    put("eq60_pitch", theta2, note="stated Omega^2")
    finding(
        "pointing-eq53-omega",
        "Sec. 5.1, Eqs 53 and 60: Omega^2 at 500 km",
        f"Omega^2 = {say('eq53_omega2')} (rad/s)^2; theta_0 = {say('eq53_pitch')}/(m'D), "
        f"theta_2 = {say('eq60_pitch')}/(m'D).",
        f"The chapter's own table ({say('s51_omega2_500')}e-6) and mu/R^3 disagree with the "
        f"example's {say('eq53_omega2')}: a transposed digit, carried into Eqs 53 and 60. With "
        "the consistent inputs both errors are larger.",
        f"Omega^2(500 km) = {rate_ex:.4e}; theta_0 m'D = {theta0:.4f} (stated inputs) and "
        f"{theta0_consistent:.4f} (exact C_m, table Omega^2); theta_2 m'D = {theta2:.4f} and "
        f"{theta2_consistent:.4f}.",
    )
    finding(
        "pointing-eq59-ps",
        "Sec. 5.1, after Eq 59",
        f"The assumed value of p_s is {say('eq59_ps')} N/m2.",
        f"A misprint for {ps_design:g} N/m2 (Sec. 3.3): only that value gives Eq 60.",
        f"theta_2 m'D = {theta2:.4f} with {ps_design:g} N/m2, "
        f"{theta2 * pub('eq59_ps') / ps_design:.2f} with {say('eq59_ps')}.",
    )

    eps = cfg["mathieu_epsilon_1"]
    band1 = pt.instability_band(eps, 0.4, 0.6)
    band2 = pt.instability_band(eps, 0.95, 1.06)
    pert1 = pt.mathieu_band_perturbation(eps, 1)
    pert2 = pt.mathieu_band_perturbation(eps, 2)
    put("s51_mathieu_band1_low", band1[0], note="Floquet multipliers")
    put("s51_mathieu_band1_high", band1[1], note="Floquet multipliers")
    put("s51_mathieu_band2_low", band2[0], "pointing-mathieu")
    put("s51_mathieu_band2_high", band2[1], "pointing-mathieu")
    finding(
        "pointing-mathieu",
        "Sec. 5.1, after Eq 61: Mathieu instability near omega_y = Omega",
        f"For eps_1 = {eps:g} the unstable ranges of omega_y/Omega are "
        f"{say('s51_mathieu_band1_low')} to {say('s51_mathieu_band1_high')}, "
        f"{say('s51_mathieu_band2_low')} to {say('s51_mathieu_band2_high')}, etc.; the width of "
        "each range is about proportional to eps_1.",
        "Floquet multipliers of theta'' + omega_y^2 (1 + eps cos Omega t) theta = 0 confirm the "
        f"first range and give a second one {(band2[1] - band2[0]) / (pub('s51_mathieu_band2_high') - pub('s51_mathieu_band2_low')):.2f} "
        "times as wide as printed. Only the first range grows like eps; the second grows like "
        "eps^2.",
        f"First range {band1[0]:.4f}-{band1[1]:.4f} (perturbation theory "
        f"{pert1[0]:.4f}-{pert1[1]:.4f}); second {band2[0]:.4f}-{band2[1]:.4f} "
        f"(perturbation {pert2[0]:.4f}-{pert2[1]:.4f}).",
    )

    # rigid-body stability over the inertia plane (Eq D-10 against the roots of Eq D-2)
    low, high = cfg["stability_map_range_1"]
    izz_grid = np.linspace(low, high, 60)
    iyy_grid = np.linspace(low, high, 60)
    stable = np.array(
        [[pt.rigid_body_is_stable(1.0, iyy, izz) for izz in izz_grid] for iyy in iyy_grid]
    )
    lagrange = (izz_grid[None, :] > 1.0) & (iyy_grid[:, None] < 1.0)
    extra = stable & ~lagrange
    extra_points = [(izz_grid[j], iyy_grid[i]) for i, j in zip(*np.nonzero(extra), strict=True)]
    example_point = extra_points[len(extra_points) // 2] if extra_points else None
    finding(
        "pointing-debra-delp",
        "App. D, Eq D-10: stability of the Earth-pointing attitude",
        "It is seen from Figure D-1 that the conditions for stability are I_zz > I_xx > I_yy.",
        "Those are the conditions of static (Lagrange) stability. The roots of the full Eq D-2 "
        "show a second, gyroscopically stabilised region with I_yy > I_zz > I_xx (the "
        "DeBra-Delp region), outside the range that Figure D-1 draws; it is lost as soon as "
        "the structure dissipates energy, so the chapter's conditions are the right design rule.",
        f"On a {len(izz_grid)} x {len(iyy_grid)} grid of I_zz/I_xx and I_yy/I_xx in "
        f"[{low:g}, {high:g}]: {int(stable.sum())} stable points, {int(extra.sum())} of them "
        "outside Eq D-10"
        + (
            f", e.g. I_zz/I_xx = {example_point[0]:.3f}, I_yy/I_xx = {example_point[1]:.3f}"
            if example_point
            else ""
        )
        + ".",
    )

    # ---------------------------------------------------------- anchor and cable
    rate_anchor = env.rate2(cfg["anchor_altitude_km"])
    p_anchor = env.pd(cfg["anchor_altitude_km"])
    anchor_min = pt.minimum_anchor_parameter(cm_stated, p_anchor, rate_anchor)
    anchor_min_exact = pt.minimum_anchor_parameter(cm_ctrl, p_anchor, rate_anchor)
    put("eq68_example", anchor_min, "pointing-anchor", "stated C_m, table P_d and Omega^2")
    length = pt.anchor_cable_length(
        anchor_min,
        cfg["anchor_margin_1"],
        cfg["anchor_mass_per_area_kg_per_m2"],
        cfg["anchor_mass_ratio_1"],
    )
    put("eq69_length", length, "pointing-anchor")
    needed_pd = pub("eq68_example") * 3 * rate_anchor / (2 * cm_stated)
    finding(
        "pointing-anchor",
        "Sec. 5.3, Eqs 68-69: the anchor example at 400 km",
        f"(m' z_a m_a/m_r)_min = {say('eq68_example')} (from Figure 4), so z_a = "
        f"{say('eq69_length')} m.",
        f"Eq 68 with the chapter's own P_d and Omega^2 at 400 km gives {anchor_min:.2f}, so the "
        f"cable is {length / KM:.1f} km; {say('eq68_example')} would need P_d "
        f"{100 * (needed_pd / p_anchor - 1):.0f} % above the Sec. 3.2 table (Figure 4 was "
        "apparently drawn from a denser atmosphere). The arithmetic of Eq 69 is right: "
        f"{cfg['anchor_margin_1']:g} x {say('eq68_example')} / ({cfg['anchor_mass_per_area_kg_per_m2']:g}"
        f" x {cfg['anchor_mass_ratio_1']:g}) = "
        f"{pt.anchor_cable_length(pub('eq68_example'), cfg['anchor_margin_1'], cfg['anchor_mass_per_area_kg_per_m2'], cfg['anchor_mass_ratio_1']):.0f} m.",
        f"P_d(400 km) = {p_anchor:.3g} N/m2, Omega^2 = {rate_anchor:.4e}: minimum "
        f"{anchor_min:.4f} (stated C_m), {anchor_min_exact:.4f} (exact C_m); z_a = {length:.0f} m; "
        f"1.1 needs P_d = {needed_pd:.3g} N/m2.",
    )
    anchor_over_system = cfg["anchor_mass_ratio_1"] / (1 + cfg["example_feed_ratio_1"])
    roll_rows = []
    for ratio in cfg["figure_harness_ratios_1"]:
        z_a = pt.anchor_distance(1.0, anchor_over_system, 1.0, ratio)
        roll_rows.append((ratio, pt.roll_restoring_factor(ratio, 1.0, z_a), 1 + ratio / 4))
    finding(
        "pointing-roll-factor",
        "Sec. 5.3: restoring moment of the anchor cable in roll",
        "The roll restoring moment is the pitch moment T l theta times approximately "
        "(1 + l/(4 l_a)).",
        "Anchor equilibrium under the lateral gravity gradient tilts the cable back by "
        "l phi/(3 z_a + l_a), so the factor is 1 + l/(3 z_a + l_a); with z_a close to l + l_a "
        "this is the chapter's 1 + l/(4 l_a) when l << l_a, and slightly less otherwise.",
        "Factor exact / approximate (m_a/m = "
        f"{anchor_over_system:.4f}): "
        + ", ".join(f"l/l_a {r:g}: {e:.5f} / {a:.5f}" for r, e, a in roll_rows)
        + ".",
    )
    md_min = cfg["mass_per_area_range_kg_per_m2"][0] * cfg["diameter_range_m"][0]
    md_max = cfg["mass_per_area_range_kg_per_m2"][1] * cfg["diameter_range_m"][1]
    put("s53_md_min", md_min)
    put("s53_md_max", md_max)

    # ---------------------------------------------------------------- Appendix E
    alpha = cfg["participation_alpha_1"]
    part_rows = []
    for ratio in cfg["participation_harness_ratios_1"]:
        system = dyn.CableSystem(alpha, 1 + ratio)
        direct = dyn.participation_factors(system)
        printed_formula = dyn.participation_factors_as_printed(alpha, 1 + ratio)
        tag = f"{ratio:g}".replace("0.", "0")
        values, _ = dyn.modes_direct(system)
        static = float(np.sum(direct / values))
        part_rows.append(
            {
                "harness_ratio": ratio,
                "p1_printed_formula": printed_formula[0],
                "p2_printed_formula": printed_formula[1],
                "p1_direct": direct[0],
                "p2_direct": direct[1],
                "static_sum": static,
                "static_exact": 1 / (3 * alpha * (1 + ratio)),
            }
        )
        for i in (1, 2):
            key = f"appE_p{i}_{tag}"
            value = printed_formula[i - 1]
            led = "" if matches(key, value) else "pointing-participation"
            put(key, value, led, "Eq E-11 as printed")
    participation = pd.DataFrame(part_rows)
    pr = participation.set_index("harness_ratio")
    finding(
        "pointing-participation",
        "App. E.3, Eq E-11: modal participation factors",
        f"P_i = 1/(1 + alpha [l/l_a + (l_a/l)(theta_a/theta)^2]); for alpha = {alpha:g}: P = "
        f"{say('appE_p1_01')}, {say('appE_p2_01')} (l/l_a = 0.1) and {say('appE_p1_05')}, "
        f"{say('appE_p2_05')} (l/l_a = 0.5).",
        "Eq E-11 drops the cross term 2 theta_a/theta of the generalised mass "
        "I + m_bar (l theta + l_a theta_a)^2. The correct factors, from the modes of Eq E-5 "
        "solved directly, sum to the static response exactly; with them the 2nd mode carries "
        "nearly all of the reflector's response. The printed l/l_a = 0.5 values follow the "
        "printed formula; the 0.1 values follow neither.",
        "; ".join(
            f"l/l_a = {r:g}: printed formula {pr.p1_printed_formula[r]:.4f}, "
            f"{pr.p2_printed_formula[r]:.4f}; direct {pr.p1_direct[r]:.4f}, {pr.p2_direct[r]:.4f}"
            f" (sum P_i/x_i = {pr.static_sum[r]:.5f}, static 1/(3 alpha beta) = "
            f"{pr.static_exact[r]:.5f})"
            for r in cfg["participation_harness_ratios_1"]
        )
        + ".",
    )
    damping_rows = []
    for a, ratio in cfg["damping_cases_1"]:
        ad = dyn.damping_amplification(a, 1 + ratio)
        energy = dyn.damping_amplification_energy(dyn.CableSystem(a, 1 + ratio))
        system = dyn.CableSystem(a, 1 + ratio)
        direct = dyn.participation_factors(system)
        as_printed = dyn.participation_factors_as_printed(a, 1 + ratio)
        tag = f"a{a:g}_l{f'{ratio:.2f}'.replace('0.', '')}"
        row = {"alpha": a, "harness_ratio": ratio}
        for i in (1, 2):
            key = f"appE_ad{i}_{tag}"
            row[f"ad{i}"] = ad[i - 1]
            row[f"ad{i}_energy"] = energy[i - 1]
            row[f"ad{i}_printed"] = pub(key)
            row[f"score{i}"] = direct[i - 1] / math.sqrt(ad[i - 1])
            row[f"score{i}_printed_formula"] = as_printed[i - 1] / math.sqrt(ad[i - 1])
            led = "" if matches(key, ad[i - 1]) else "pointing-damping"
            put(key, ad[i - 1], led, "Eq E-18, exact Eq E-6 roots")
        damping_rows.append(row)
    damping = pd.DataFrame(damping_rows)
    damping["rss"] = np.hypot(damping.score1, damping.score2)
    damping["rss_printed_formula"] = np.hypot(
        damping.score1_printed_formula, damping.score2_printed_formula
    )
    finding(
        "pointing-random-response",
        "App. E.4: the harness length that minimises the random response",
        "The ratio P_i/sqrt(A_d) measures each mode's share of the random response; it appears "
        "that l/l_a between 0.1 and 0.5 would minimise the reflector's random response.",
        "With the correct participation factors the measure obeys sum P_i^2/A_d,i = 1 for "
        "every alpha and l/l_a: A_d,i = (omega_i/Omega)^2/(T l m_i) and sum P_i/(omega_i/Omega)^2 "
        "is the static compliance 1/(T l), with I = Omega = 1. The harness length only moves "
        "the response between the two modes; the apparent optimum comes from the printed "
        "participation formula (Eq E-11), which lacks the cross term.",
        "RSS of P_i/sqrt(A_d,i), direct / printed formula: "
        + "; ".join(
            f"alpha {r.alpha:g}, l/l_a {r.harness_ratio:g}: {r.rss:.6f} / {r.rss_printed_formula:.3f}"
            for r in damping.itertuples()
        )
        + ".",
    )
    off = damping.assign(
        e1=100 * (damping.ad1_printed / damping.ad1 - 1),
        e2=100 * (damping.ad2_printed / damping.ad2 - 1),
    )
    finding(
        "pointing-damping",
        "App. E.4 table of the damping amplification factor A_d",
        "A_d from Eq E-18 for alpha = 3, 10 and l/l_a = .01 to .5.",
        "Eq E-18 (with I^2 in Eq E-17, which the print shows as I) evaluated with the exact "
        f"roots of Eq E-6 agrees with the table to within "
        f"{max(abs(off.e1).max(), abs(off.e2).max()):.1f} %: the table was apparently "
        "computed with rounded frequencies. The energy form, evaluated on the directly solved "
        "modes, gives the same A_d.",
        "Printed / computed - 1 (%), 1st and 2nd mode: "
        + "; ".join(
            f"alpha {r.alpha:g}, l/l_a {r.harness_ratio:g}: {r.e1:+.2f}, {r.e2:+.2f}"
            for r in off.itertuples()
        )
        + ".",
    )
    amp_rows = []
    for ratio in cfg["figure_harness_ratios_1"]:
        system = dyn.CableSystem(cfg["figure_e4_alpha_1"], 1 + ratio)
        amp_rows.append(
            {
                "harness_ratio": ratio,
                "amp_2omega": dyn.amplification_direct(system, 2.0),
                "omega1": math.sqrt(dyn.modes_direct(system)[0][0]),
                "amp_printed_formula": dyn.amplification_as_printed(
                    cfg["figure_e4_alpha_1"], 1 + ratio, 2.0
                ),
            }
        )
    amps = pd.DataFrame(amp_rows)
    smallest = amps.loc[amps.harness_ratio.idxmin()]
    put(
        "s54_amp_2omega",
        smallest.amp_2omega,
        "pointing-amp2",
        f"alpha {cfg['figure_e4_alpha_1']:g}, l/l_a {smallest.harness_ratio:g}",
    )
    finding(
        "pointing-amp2",
        "Sec. 5.4: amplification of the 2nd harmonic (Figure E-4)",
        f"A typical value of the amplification factor at omega/Omega = 2 is {say('s54_amp_2omega')}.",
        "Eq E-5 solved at omega = 2 Omega (Eq E-8 agrees to rounding) gives a value that "
        "depends strongly on l/l_a: near 1 only for short harnesses. The first (rigid-body) "
        "resonance lies just below 2 Omega, and its participation, which grows with l/l_a, "
        "pulls the response at 2 Omega down and through zero. Figure 5 with the factor "
        f"{say('s54_amp_2omega')} is therefore a short-harness estimate.",
        "Amplification at 2 Omega, alpha = "
        f"{cfg['figure_e4_alpha_1']:g}: "
        + ", ".join(
            f"l/l_a {r.harness_ratio:g}: {r.amp_2omega:.3f} (omega_1 = {r.omega1:.3f} Omega)"
            for r in amps.itertuples()
        )
        + ".",
    )

    # ---------------------------------------------------------------- Appendix A
    thermal_rows = []
    for fd in focal_ratios:
        tag = fd_tag(fd)
        ratio_sphere = pt.strain_per_pointing_error(fd, "sphere")
        ratio_parab = pt.strain_per_pointing_error(fd, "paraboloid")
        chosen = pt.strain_per_pointing_error(fd, cfg["feed_support_shape"])
        exact = 1e-3 / pt.thermal_pointing_error_exact(fd, 1e-3, cfg["feed_support_shape"])
        thermal_rows.append(
            {
                "f_over_d": fd,
                "sphere": ratio_sphere,
                "paraboloid": ratio_parab,
                "exact_1e3": exact,
                "printed": pub(f"appA_ratio_{tag}"),
                "support_over_d": pt.feed_support_length(fd, cfg["feed_support_shape"]),
            }
        )
        put(f"appA_ratio_{tag}", chosen, note=f"supports to the focus, {cfg['feed_support_shape']}")
    thermal = pd.DataFrame(thermal_rows)
    put(
        "appA_allowable",
        cfg["allowable_pointing_error_rad"]
        * pt.strain_per_pointing_error(fd_ctrl, cfg["feed_support_shape"]),
    )
    finding(
        "pointing-feed-supports",
        "App. A: the feed-support geometry behind the Delta eps/theta table",
        "l/D is 'an easily computed function of f/D'; table "
        f"{say('appA_ratio_05')}, {say('appA_ratio_10')}, {say('appA_ratio_20')}.",
        "Straight supports from the rim to the focus of a sphere of radius 2f (the reflector of "
        "App. B) reproduce all three entries; a paraboloid rim does not. Eq A-2 is the "
        "small-strain limit: intersecting the lengthened and shortened supports exactly changes "
        "nothing at these strains.",
        "Delta eps/theta (f/D = 0.5, 1, 2): sphere "
        + ", ".join(f"{v:.4f}" for v in thermal.sphere)
        + "; paraboloid "
        + ", ".join(f"{v:.4f}" for v in thermal.paraboloid)
        + "; exact geometry at Delta eps = 1e-3 "
        + ", ".join(f"{v:.4f}" for v in thermal.exact_1e3)
        + ".",
    )

    # ------------------------------------------------------------------ outputs
    book.write(out.reproduced, out.ledger)

    write_csv(coefficients, out.coefficients)
    write_table(
        coefficients[
            [
                "f_over_d",
                "cm",
                "cm_numerical",
                "cm_printed",
                "cd",
                "cd_printed",
                "ks",
                "ks_cap",
                "ks_printed",
            ]
        ],
        out.coefficients_tex,
        caption="Moment coefficients of a smooth spherical reflector: drag $C_m$ by Eq B-8 and "
        "by surface integration, $C_d$ (Eq B-10), solar $k_s$ by Eq 7 and integrated over the cap "
        rf"($\gamma$ = {cfg['sun_angle_deg']:g} deg), each beside the printed value.",
        label="tab:pointing-coefficients",
        headers={
            "f_over_d": "$f/D$",
            "cm": "$C_m$",
            "cm_numerical": "$C_m$ (integral)",
            "cm_printed": "printed",
            "cd": "$C_d$",
            "cd_printed": "printed",
            "ks": "$k_s$ (Eq 7)",
            "ks_cap": "$k_s$ (cap)",
            "ks_printed": "printed",
        },
        formats={
            "f_over_d": "{:g}",
            "cm": "{:.4g}",
            "cm_numerical": "{:.4g}",
            "cm_printed": "{:g}",
            "cd": "{:.4g}",
            "cd_printed": "{:g}",
            "ks": "{:.4f}",
            "ks_cap": "{:.4f}",
            "ks_printed": "{:g}",
        },
    )
    write_csv(moments, out.moments)
    mcols = ["f_over_d"]
    for d in cfg["diameters_m"]:
        mcols += [f"m{d:g}", f"p{d:g}"]
    write_table(
        moments[mcols],
        out.moments_tex,
        caption=f"Aerodynamic pitching moment (N m) at {cfg['moment_table_altitude_km']:g} km, "
        rf"$P_d$ = {number_tex(f'{p500:.3g}')} N/m$^2$, exact $C_m$, beside the printed Sec. 3.2 table.",
        label="tab:pointing-moments",
        headers={
            "f_over_d": "$f/D$",
            **{f"m{d:g}": f"{d:g} m" for d in cfg["diameters_m"]},
            **{f"p{d:g}": "printed" for d in cfg["diameters_m"]},
        },
        formats={"f_over_d": "{:g}", **{c: "{:.4g}" for c in mcols[1:]}},
    )
    write_csv(pd_table, out.atmosphere)
    write_table(
        pd_table,
        out.atmosphere_tex,
        caption="The chapter's drag-pressure table against the 1976 Standard Atmosphere "
        f"($C_N$ = {cn:g}, circular speed).",
        label="tab:pointing-atmosphere",
        headers={
            "altitude_km": "$h$ (km)",
            "printed": "printed $P_d$ (N/m$^2$)",
            "ussa1976": "1976 std. (N/m$^2$)",
            "ratio": "ratio",
            "implied_density": r"implied $\rho$ (kg/m$^3$)",
        },
        formats={
            "altitude_km": "{:.0f}",
            "printed": "{:.3g}",
            "ussa1976": "{:.3g}",
            "ratio": "{:.2f}",
            "implied_density": "{:.3g}",
        },
    )
    write_csv(omega_table, out.omega)
    write_csv(feeds, out.feeds)
    write_table(
        feeds,
        out.feeds_tex,
        caption="Minimum feed-to-reflector mass ratio for $I_{zz} > I_{xx}$, by reflector model: "
        "paraboloid or sphere of radius $2f$, mass uniform per unit surface or aperture area, "
        "point feed at the focus, massless supports.",
        label="tab:pointing-feeds",
        headers={
            "f_over_d": "$f/D$",
            "printed": "printed",
            **{f"{s}_{m}": f"{s[:5]}., {m[:4]}." for s in pt.SHAPES for m in pt.MASS_DISTRIBUTIONS},
        },
        formats={
            "f_over_d": "{:g}",
            "printed": "{:g}",
            **{f"{s}_{m}": "{:.4f}" for s in pt.SHAPES for m in pt.MASS_DISTRIBUTIONS},
        },
    )
    write_csv(participation, out.participation)
    write_table(
        participation,
        out.participation_tex,
        caption=f"Modal participation factors, $\\alpha$ = {alpha:g}: Eq E-11 as printed and "
        "from the modes of Eq E-5; the last columns check $\\sum P_i/(\\omega_i/\\Omega)^2$ "
        "against the static response $1/(3\\alpha\\beta)$.",
        label="tab:pointing-participation",
        headers={
            "harness_ratio": "$l/l_a$",
            "p1_printed_formula": "$P_1$ (E-11)",
            "p2_printed_formula": "$P_2$ (E-11)",
            "p1_direct": "$P_1$ (direct)",
            "p2_direct": "$P_2$ (direct)",
            "static_sum": r"$\sum P_i/x_i$",
            "static_exact": r"$1/(3\alpha\beta)$",
        },
        formats={c: "{:.4f}" for c in participation.columns} | {"harness_ratio": "{:g}"},
    )
    write_csv(damping, out.damping)
    write_table(
        damping[
            [
                "alpha",
                "harness_ratio",
                "ad1",
                "ad1_printed",
                "ad2",
                "ad2_printed",
                "score1",
                "score2",
                "rss_printed_formula",
            ]
        ],
        out.damping_tex,
        caption="Damping amplification factors $A_d$ (Eq E-18) beside the printed table, and "
        r"the measure $P_i/\sqrt{A_{d,i}}$ of each mode's share of the random response (direct "
        "participation factors; their root sum square is exactly 1), and that root sum square "
        "with the participation factors of Eq E-11 as printed.",
        label="tab:pointing-damping",
        headers={
            "alpha": r"$\alpha$",
            "harness_ratio": "$l/l_a$",
            "ad1": "$A_{d,1}$",
            "ad1_printed": "printed",
            "ad2": "$A_{d,2}$",
            "ad2_printed": "printed",
            "score1": r"$P_1/\sqrt{A_{d,1}}$",
            "score2": r"$P_2/\sqrt{A_{d,2}}$",
            "rss_printed_formula": "RSS, Eq E-11",
        },
        formats={
            "alpha": "{:g}",
            "harness_ratio": "{:g}",
            "ad1": "{:.5f}",
            "ad1_printed": "{:g}",
            "ad2": "{:.4f}",
            "ad2_printed": "{:g}",
            "score1": "{:.3f}",
            "score2": "{:.3f}",
            "rss_printed_formula": "{:.3f}",
        },
    )
    write_csv(thermal, out.thermal)
    write_table(
        thermal[["f_over_d", "support_over_d", "sphere", "paraboloid", "exact_1e3", "printed"]],
        out.thermal_tex,
        caption=r"Differential strain per unit pointing error, $\Delta\epsilon/\theta$ (App. A): "
        "supports from the rim to the focus of a sphere of radius $2f$ or of a paraboloid, "
        r"the exact two-support geometry at $\Delta\epsilon = 10^{-3}$, and the printed table.",
        label="tab:pointing-thermal",
        headers={
            "f_over_d": "$f/D$",
            "support_over_d": r"$\ell/D$",
            "sphere": "sphere",
            "paraboloid": "paraboloid",
            "exact_1e3": "exact geometry",
            "printed": "printed",
        },
        formats={
            "f_over_d": "{:g}",
            "support_over_d": "{:.4f}",
            "sphere": "{:.4f}",
            "paraboloid": "{:.4f}",
            "exact_1e3": "{:.4f}",
            "printed": "{:g}",
        },
    )

    figure_pressures(cfg, env, out.fig_1)
    figure_pitch(cfg, env, cm_stated, ks_ctrl, ps_design, amp2, out.fig_3_5)
    figure_anchor(cfg, env, cm_of, out.fig_4)
    figure_rigid(out.fig_d1, izz_grid, iyy_grid, stable)
    printed_bands = [
        (pub(f"s51_mathieu_band{n}_low"), pub(f"s51_mathieu_band{n}_high")) for n in (1, 2)
    ]
    figure_mathieu(cfg, band1, band2, printed_bands, out.fig_mathieu)
    figure_cable(cfg, out.fig_e)

    headline = {
        "cm_f_over_d_1": cm_ctrl,
        "ks_cap_over_eq7": ks_ratio,
        "omega2_500km": rate_ex,
        "theta0_mD_stated": theta0,
        "theta0_mD_consistent": theta0_consistent,
        "mathieu_band2": list(band2),
        "anchor_minimum": anchor_min,
        "anchor_length_m": length,
        "crossover_km": crossover,
        "participation_direct": {f"{r:g}": [pr.p1_direct[r], pr.p2_direct[r]] for r in pr.index},
    }
    write_json(headline, out.headline)
    macros = {
        "CmOne": f"{cm_ctrl:.5f}",
        "CmTwo": f"{pt.drag_moment_coefficient(2.0):.6f}",
        "KsRatio": f"{ks_ratio:.3f}",
        "PenumbraTime": f"{pen_time:.1f}",
        "PenumbraLength": f"{pen_length / KM:.0f}",
        "PenumbraFraction": f"{period / pen_time:.0f}",
        "OmegaFive": f"{rate_ex * 1e6:.4f}",
        "ThetaZero": f"{theta0:.3f}",
        "ThetaZeroConsistent": f"{theta0_consistent:.3f}",
        "ThetaTwo": f"{theta2:.3f}",
        "ThetaTwoConsistent": f"{theta2_consistent:.3f}",
        "Ci": f"{example.coefficient:.4f}",
        "InertiaRatio": f"{example.ratio:.3f}",
        "PitchFrequency": f"{wy:.3f}",
        "BandOneLow": f"{band1[0]:.4f}",
        "BandOneHigh": f"{band1[1]:.4f}",
        "BandTwoLow": f"{band2[0]:.4f}",
        "BandTwoHigh": f"{band2[1]:.4f}",
        "Epsilon": f"{eps:g}",
        "AnchorMin": f"{anchor_min:.3f}",
        "AnchorLength": f"{length:.0f}",
        "Crossover": f"{crossover:.0f}",
        "CrossoverExact": f"{crossover_exact:.0f}",
        "SolarPressure": number_tex(f"{solar_check:.3e}"),
        "AtmosphereMin": f"{pd_table.ratio.min():.1f}",
        "AtmosphereMax": f"{pd_table.ratio.max():.1f}",
        "Shape": shape,
        "Distribution": dist,
        "CrossoverPs": f"{env.altitude_km(ps):.0f}",
        "CmOneDiff": f"{100 * (1 - cm_ctrl / pub('appB_cm_10')):.0f}",
        "PrintedCrossoverA": say("s45_solar_over_drag_km"),
        "PrintedCrossoverB": say("s54_harmonic_over_steady_km"),
        "PrintedAnchor": say("eq68_example"),
        "PrintedAnchorLength": f"{pub('eq69_length') / KM:g}",
        "PrintedOmegaExample": number_tex(f"{say('eq53_omega2')}"),
        "ReferenceAltitude": f"{cfg['example_altitude_km']:g}",
        "AnchorAltitude": f"{cfg['anchor_altitude_km']:g}",
        "SunAngle": f"{cfg['sun_angle_deg']:g}",
        "FocalRatio": f"{fd_ctrl:g}",
        "DesignFraction": f"{ps_design / ps:.3g}",
        "DiameterMin": f"{cfg['diameter_range_m'][0]:g}",
        "DiameterMax": f"{cfg['diameter_range_m'][1]:g}",
        "FeedRatio": f"{cfg['example_feed_ratio_1']:g}",
        "AlphaFigure": f"{cfg['figure_e4_alpha_1']:g}",
        "DampingAgreement": f"{max(abs(off.e1).max(), abs(off.e2).max()):.1f}",
        "BandTwoWidthRatio": f"{(band2[1] - band2[0]) / (pub('s51_mathieu_band2_high') - pub('s51_mathieu_band2_low')):.2f}",
    }
    write_macros(out.macros, "Pointing", macros)


# -------------------------------------------------------------------------- figures
def figure_pressures(cfg, env, path):
    heights = np.linspace(cfg["drag_table_altitudes_km"][0], 36000.0, 400)
    fig, ax = figures.new()
    drag = [env.pd(h) for h in heights if h <= cfg["drag_table_altitudes_km"][-1] + 200]
    ax.loglog(heights[: len(drag)], drag, label=r"drag $P_d$ (Sec. 3.2 table)")
    ax.axhline(cfg["solar_pressure_pa"], color="C1", label=r"solar $p_s$, normal incidence")
    for unbalance in cfg["unbalances_kg_per_m"]:
        ax.loglog(
            heights,
            [pt.gravity_gradient_equivalent_pressure(env.rate2(h), unbalance) for h in heights],
            "--",
            label=f"gravity gradient, unbalance {unbalance:g} kg/m",
        )
    ax.set_xlabel("altitude (km)")
    ax.set_ylabel("equivalent pressure (N/m$^2$)")
    ax.legend(fontsize=8)
    figures.save(fig, path)


def figure_pitch(cfg, env, cm, ks, ps, amp, path):
    """Figures 3 and 5 side by side: steady drag pitch and 2nd-harmonic solar pitch."""
    ci_md = np.logspace(-1, 5, 100)
    fig, axes = figures.new(1, 2, figsize=(9.0, 3.6), sharey=True)
    for ax, label in zip(
        axes, ("Fig. 3: steady, drag", "Fig. 5: 2nd harmonic, solar"), strict=True
    ):
        steady = label.startswith("Fig. 3")
        heights = cfg["figure_altitudes_km"] if steady else cfg["figure_harmonic_altitudes_km"]
        for h in heights:
            rate = env.rate2(h)
            if steady:
                theta = pt.steady_pitch_error(cm, env.pd(h), 1.0, rate, ci_md)
            else:
                theta = abs(amp) * pt.steady_pitch_error(ks, ps, 1.0, rate, ci_md)
            ax.loglog(ci_md, theta, label=f"{h:g} km")
        ax.set_xlabel(r"$C_i\,m'D$ (kg/m)")
        ax.set_title(f"{label}, f/D = {cfg['control_focal_ratio_1']:g}", fontsize=9)
    axes[0].set_ylabel("pitch angle (rad)")
    for ax in axes:
        ax.legend(fontsize=8)
    figures.save(fig, path)


def figure_anchor(cfg, env, cm_of, path):
    heights = np.linspace(
        cfg["drag_table_altitudes_km"][0], cfg["drag_table_altitudes_km"][-1], 200
    )
    fig, ax = figures.new()
    for fd, cm in cm_of.items():
        ax.semilogy(
            heights,
            [pt.minimum_anchor_parameter(cm, env.pd(h), env.rate2(h)) for h in heights],
            label=f"f/D = {fd:g}",
        )
    ax.set_xlabel("altitude (km)")
    ax.set_ylabel(r"minimum $m' z_a m_a/m_r$ (kg/m)")
    ax.legend()
    figures.save(fig, path)


def figure_rigid(path, izz_grid, iyy_grid, stable):
    """Figure D-1 (frequencies) beside the stability map of the full Eq D-2."""
    ratios = np.linspace(1.0, 10.0, 200)
    fig, (ax, ax_map) = figures.new(1, 2, figsize=(10.0, 3.8))
    ax.plot(ratios, [pt.pitch_frequency_ratio(r) for r in ratios], "k", label="pitch")
    for j, ixx_iyy in enumerate((1.0, 1.5, 3.0)):
        modes = [pt.roll_yaw_frequency_ratios(r, ixx_iyy) for r in ratios]
        for k, style in ((0, ":"), (1, "-")):
            ax.plot(
                ratios,
                [math.sqrt(max(m[k].real, 0.0)) for m in modes],
                style,
                color=f"C{j}",
                label=f"{'yaw' if k == 0 else 'roll'}, $I_{{xx}}/I_{{yy}}$ = {ixx_iyy:g}",
            )
    ax.axhline(2.0, color="grey", lw=0.6)
    ax.set_xlabel(r"$I_{zz}/I_{xx}$")
    ax.set_ylabel(r"$\omega/\Omega$")
    ax.set_title("Fig. D-1", fontsize=9)
    ax.legend(fontsize=7, ncol=2)
    ax_map.contourf(izz_grid, iyy_grid, stable.astype(float), levels=[0.5, 1.5], colors=["C0"])
    ax_map.plot([1.0, izz_grid[-1]], [1.0, 1.0], "k--", lw=0.8)
    ax_map.plot([1.0, 1.0], [iyy_grid[0], 1.0], "k--", lw=0.8)
    ax_map.plot(izz_grid, izz_grid, ":", color="grey", lw=0.8)
    ax_map.set_xlabel(r"$I_{zz}/I_{xx}$")
    ax_map.set_ylabel(r"$I_{yy}/I_{xx}$")
    ax_map.set_title("stable (shaded): roots of Eq D-2; dashed: Eq D-10", fontsize=9)
    figures.save(fig, path)


def figure_mathieu(cfg, band1, band2, printed_bands, path):
    """Unstable tongues of theta'' + w^2 (1 + eps cos t) theta = 0, with the chapter's ranges."""
    w = np.linspace(*cfg["mathieu_map_frequency_range_1"], 201)
    eps = np.linspace(0.0, cfg["mathieu_map_epsilon_max_1"], 41)
    unstable = np.abs(pt.floquet_traces(w[None, :], eps[:, None], steps=500)) > 2
    fig, ax = figures.new()
    ax.contourf(w, eps, unstable.astype(float), levels=[0.5, 1.5], colors=["C3"], alpha=0.6)
    e = cfg["mathieu_epsilon_1"]
    for band, label in ((band1, "computed"), (band2, None)):
        ax.plot(band, [e, e], "k-", lw=2, label=label)
    for k, band in enumerate(printed_bands):
        ax.plot(band, [e + 0.02, e + 0.02], "b-", lw=2, label="printed" if k == 0 else None)
    ax.set_xlabel(r"$\omega_y/\Omega$")
    ax.set_ylabel(r"$\epsilon_1$")
    ax.set_title("unstable (shaded): Floquet multipliers of Eq 54 with Eq 61", fontsize=9)
    ax.legend(fontsize=8)
    figures.save(fig, path)


def figure_cable(cfg, path):
    """Figures E-2, E-3 and E-4: frequencies, mode shapes and amplification of the anchor."""
    alphas = np.logspace(*np.log10(cfg["alpha_range_1"]), 120)
    fig, (ax_f, ax_s, ax_a) = figures.new(1, 3, figsize=(12.0, 3.6))
    w = np.linspace(0.01, 10.0, 1000)
    for j, ratio in enumerate(cfg["figure_harness_ratios_1"]):
        beta = 1 + ratio
        freqs = np.array([dyn.pitch_mode_frequencies(a, beta) for a in alphas])
        for k, style in ((0, "--"), (1, "-")):
            label = f"{'1st' if k == 0 else '2nd'}, l/l_a = {ratio:g}"
            ax_f.loglog(alphas, np.sqrt(freqs[:, k]), style, color=f"C{j}", label=label)
            shapes = [dyn.mode_ratio(x, beta) for x in freqs[:, k]]
            ax_s.semilogx(alphas, shapes, style, color=f"C{j}", label=label)
        system = dyn.CableSystem(cfg["figure_e4_alpha_1"], beta)
        values = np.abs([dyn.amplification_direct(system, x) for x in w])
        values[values > 50] = np.nan
        ax_a.semilogy(w, values, color=f"C{j}", label=f"l/l_a = {ratio:g}")
    ax_f.set(xlabel=r"$\alpha$", ylabel=r"$\omega/\Omega$", title="Fig. E-2")
    ax_s.set(xlabel=r"$\alpha$", ylabel=r"$\theta_a/\theta$", title="Fig. E-3")
    ax_a.axvline(2.0, color="grey", lw=0.6)
    ax_a.set(
        xlabel=r"$\omega/\Omega$",
        ylabel=r"$|\theta/\theta_0|$",
        title=rf"Fig. E-4, $\alpha$ = {cfg['figure_e4_alpha_1']:g}",
    )
    ax_f.legend(fontsize=6)
    ax_a.legend(fontsize=7)
    figures.save(fig, path)


if __name__ == "__main__":
    with figures.batch():  # the figures are written side by side at the end
        main(snakemake)  # noqa: F821  (injected by Snakemake)
