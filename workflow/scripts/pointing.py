"""Stage `pointing`: disturbing torques and pointing errors of large Earth-oriented reflectors
(seed 003, Chapter 1 without Appendix C).

Thin adapter: reads the config block, the published values and the standard-atmosphere data,
calls `lss.pointing`, and writes tables, figures, the reproduced values, the ledger, macros and
headline numbers. Chapter 4 (the sources of control moment) is `pointing_control.py`, the
attitude-stability appendices (D, E and the Mathieu chart) `pointing_stability.py`, Appendix F
`pointing_feedback.py`: rules of their own.
"""

import math

import numpy as np
import pandas as pd

from lss import pointing as pt
from pipeline import figures, ledger_text
from pipeline.io import write_csv, write_json
from pipeline.latex import number_tex, write_macros, write_table
from pipeline.record import Recorder
from pipeline.scoring import read_published_rows
from presentation import pointing as presentation
from studies import pointing as study
from studies.pointing_common import KM, Environment, ScoreSheet


def listed(values):
    """Numbers as the prose lists them ('none' for an empty list)."""
    return ", ".join(f"{v:g}" for v in values) or "none"


def main(snakemake):
    cfg = snakemake.params.cfg
    constants = snakemake.params.constants
    out = snakemake.output
    env = Environment.from_block(cfg)
    published_rows = read_published_rows(snakemake.input.published)
    printed = {row["id"]: row["published"] for row in published_rows}
    book = ScoreSheet(printed)
    pub, say = book.number, book.text
    notes, findings = {}, []

    def put(key, value, ledger="", note=""):
        book.put(key, value)
        if key in book.rows:
            book.rows[key]["ledger"] = ledger
            notes[key] = note

    def finding(key, topic, source_says, text, evidence):
        findings.append(
            (
                key,
                {"topic": topic, "source_says": source_says, "finding": text, "evidence": evidence},
            )
        )

    gamma = math.radians(cfg["sun_angle_deg"])
    fd_ctrl = cfg["control_focal_ratio_1"]
    ps = cfg["solar_pressure_pa"]
    ps_design = cfg["solar_pressure_design_pa"]

    # ------------------------------------------------------------ orbit and penumbra
    penumbra_values = study.penumbra_study(cfg, env, book, constants["speed_of_light_m_per_s"])
    pen_time = penumbra_values["penumbra_time_s"]
    solar_check = penumbra_values["reflected_solar_pressure_pa"]

    # the Sec. 5.1 table: Omega^2 = G R^2/(R + h)^3 with the chapter's G and a round radius
    omega_rows, omega_facts = study.omega_table_study(cfg, env, book)
    omega_table = pd.DataFrame(omega_rows)
    g_table = cfg["omega_table_gravity_m_per_s2"]
    r_table = cfg["omega_table_earth_radius_m"]

    # ------------------------------------------------------------- drag pressure
    ussa = pd.read_csv(snakemake.input.atmosphere)
    atmosphere_rows, atmosphere_facts = study.atmosphere_study(
        cfg, env, book, ussa["altitude_km"].tolist(), ussa["density_kg_per_m3"].tolist()
    )
    pd_table = pd.DataFrame(atmosphere_rows)

    # ------------------------------------------------------- aerodynamic coefficients
    coefficient_rows, coefficient_facts = study.coefficients_study(cfg, book)
    coefficients = pd.DataFrame(coefficient_rows)
    cm_of = {row["f_over_d"]: row["cm"] for row in coefficient_rows}
    cm_ctrl = pt.drag_moment_coefficient(fd_ctrl)
    ks_ratio = coefficient_facts["cap_ratio"]
    series_terms = cfg["moment_series_terms"]

    moment_rows, moment_facts = study.moment_table_study(cfg, env, book, coefficient_rows)
    moments = pd.DataFrame(moment_rows)
    p500 = moment_facts["moment_table_pressure"]

    # --------------------------------------- Secs. 4.5 and 5.4: solar against drag
    # (the rest of Chapter 4, the sources of control moment, is pointing_control.py)
    ks_ctrl = pt.solar_moment_coefficient(fd_ctrl, gamma)
    cm_stated = cfg["example_moment_coefficient_1"]
    amp2 = cfg["second_harmonic_amplification_1"]
    crossover_values = study.crossover_study(cfg, env, book, ks_ctrl, cm_ctrl)
    crossover = crossover_values["crossover_km"]
    crossover_exact = crossover_values["crossover_exact_km"]

    # ------------------------------------------------------ gravity gradient, rigid
    shape, dist = cfg["reflector_shape"], cfg["reflector_mass_distribution"]
    feed_rows, example, feed_facts = study.feed_study(cfg, book)
    feeds = pd.DataFrame(feed_rows)

    example_values = study.example_study(cfg, env, book, example, ks_ctrl, cm_ctrl)
    rate_ex = example_values["rate_squared"]
    theta0, theta0_consistent = example_values["theta0"], example_values["theta0_consistent"]
    theta2, theta2_consistent = example_values["theta2"], example_values["theta2_consistent"]
    wy = example_values["pitch_frequency"]

    # ---------------------------------------------------------- anchor and cable
    anchor_values = study.anchor_study(cfg, env, book, cm_ctrl)
    anchor_min, length = anchor_values["anchor_minimum"], anchor_values["anchor_length_m"]

    # ---------------------------------------------------------------- Appendix A
    thermal_rows, thermal_facts = study.thermal_study(cfg, book)
    thermal = pd.DataFrame(thermal_rows)

    # the entries and notes whose words are templates (paper/ledger/, paper/notes/)
    facts = {
        **penumbra_values,
        **omega_facts,
        **atmosphere_facts,
        **coefficient_facts,
        **moment_facts,
        **crossover_values,
        **feed_facts,
        **example_values,
        **anchor_values,
        **thermal_facts,
        "sun_angle_deg": cfg["sun_angle_deg"],
        "printed": printed,
    }
    template_notes = ledger_text.notes(snakemake.input.notes_text, facts)
    templated = ledger_text.ledger_entries(snakemake.input.ledger_text, facts)
    findings += [(key, templated[key]) for key in presentation.LEDGER_IDS]

    # ------------------------------------------------------------------ outputs
    recorder = Recorder(published_rows)
    for row in book.records():
        recorder.value(
            row["id"],
            row["reproduced"],
            note=notes.get(row["id"], template_notes.get(row["id"], "")),
            ledger=row["ledger"],
            prediction=row["prediction"],
        )
    for key, fields in findings:
        recorder.finding(key, **fields)
    recorder.write(out.reproduced, out.ledger)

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
    presentation.TABLES["atmosphere"].write(pd_table, out.atmosphere_tex)
    write_csv(omega_table, out.omega)
    write_csv(feeds, out.feeds)
    presentation.TABLES["feeds"].write(feeds, out.feeds_tex)
    write_csv(thermal, out.thermal)
    presentation.TABLES["thermal"].write(thermal, out.thermal_tex)

    figure_pressures(cfg, env, out.fig_1)
    figure_pitch(cfg, env, cm_stated, ks_ctrl, ps_design, amp2, out.fig_3_5)
    figure_anchor(cfg, env, cm_of, out.fig_4)

    headline = {
        "cm_f_over_d_1": cm_ctrl,
        "ks_cap_over_eq7": ks_ratio,
        "omega2_500km": rate_ex,
        "theta0_mD_stated": theta0,
        "theta0_mD_consistent": theta0_consistent,
        "anchor_minimum": anchor_min,
        "anchor_length_m": length,
        "crossover_km": crossover,
    }
    write_json(headline, out.headline)
    macros = {
        "CmOne": f"{cm_ctrl:.5f}",
        "OmegaTableRadius": f"{r_table / KM:.1f}",
        "OmegaTableGravity": f"{g_table:g}",
        "OmegaTableOff": f"{omega_facts['omega_offset_greatest_percent']:.1f}",
        "CmLeadTwo": f"{pt.drag_moment_coefficient_series(2.0, series_terms):.6f}",
        "CmTwo": f"{pt.drag_moment_coefficient(2.0):.6f}",
        "KsRatio": f"{ks_ratio:.3f}",
        "PenumbraTime": f"{pen_time:.1f}",
        "PenumbraLength": f"{penumbra_values['penumbra_length_km']:.0f}",
        "PenumbraFraction": f"{penumbra_values['period_over_penumbra']:.0f}",
        "OmegaFive": f"{rate_ex * 1e6:.4f}",
        "ThetaZero": f"{theta0:.3f}",
        "ThetaZeroConsistent": f"{theta0_consistent:.3f}",
        "ThetaTwo": f"{theta2:.3f}",
        "ThetaTwoConsistent": f"{theta2_consistent:.3f}",
        "Ci": f"{example.coefficient:.4f}",
        "InertiaRatio": f"{example.ratio:.3f}",
        "PitchFrequency": f"{wy:.3f}",
        "AnchorMin": f"{anchor_min:.3f}",
        "AnchorLength": f"{length:.0f}",
        "Crossover": f"{crossover:.0f}",
        "CrossoverExact": f"{crossover_exact:.0f}",
        "SolarPressure": number_tex(f"{solar_check:.3e}"),
        "AtmosphereMin": f"{atmosphere_facts['density_ratio_least']:.1f}",
        "AtmosphereMax": f"{atmosphere_facts['density_ratio_greatest']:.1f}",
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
        "NormalForce": f"{cfg['normal_force_coefficient_1']:g}",
    }
    write_macros(out.macros, "Pointing", macros)


# -------------------------------------------------------------------------- figures
def figure_pressures(cfg, env, path):
    heights = np.linspace(cfg["drag_table_altitudes_km"][0], 36000.0, 400)
    fig, ax = figures.new()
    drag = [env.drag_pressure(h) for h in heights if h <= cfg["drag_table_altitudes_km"][-1] + 200]
    ax.loglog(heights[: len(drag)], drag, label=r"drag $P_d$ (Sec. 3.2 table)")
    ax.axhline(cfg["solar_pressure_pa"], color="C1", label=r"solar $p_s$, normal incidence")
    for unbalance in cfg["unbalances_kg_per_m"]:
        ax.loglog(
            heights,
            [
                pt.gravity_gradient_equivalent_pressure(env.orbital_rate_squared(h), unbalance)
                for h in heights
            ],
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
            rate = env.orbital_rate_squared(h)
            if steady:
                theta = pt.steady_pitch_error(cm, env.drag_pressure(h), 1.0, rate, ci_md)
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
            [
                pt.minimum_anchor_parameter(cm, env.drag_pressure(h), env.orbital_rate_squared(h))
                for h in heights
            ],
            label=f"f/D = {fd:g}",
        )
    ax.set_xlabel("altitude (km)")
    ax.set_ylabel(r"minimum $m' z_a m_a/m_r$ (kg/m)")
    ax.legend()
    figures.save(fig, path)


if __name__ == "__main__":
    with figures.batch():  # the figures are written side by side at the end
        main(snakemake)  # noqa: F821  (injected by Snakemake)
