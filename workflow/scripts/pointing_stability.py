"""Attitude stability of the `pointing` chapter (seed 003): the rigid-body stability map of
Appendix D, the Mathieu instability of Sec. 5.1 and the anchor-cable dynamics of Appendix E.

Thin adapter like `pointing.py`: none of it needs the orbit or the drag table, so it is a rule of
its own (STABILITY_KEYS in rules/pointing.smk); its reproduced values, ledger entries and macros
join the chapter's.
"""

import math

import numpy as np
import pandas as pd

from lss import pointing as pt
from lss import pointing_dynamics as dyn
from pipeline import figures
from pipeline.io import write_csv, write_json
from pipeline.latex import write_macros, write_table
from pipeline.pointing_common import Book
from pipeline.scoring import equals_prediction, format_prediction, span_prediction


def main(snakemake):
    cfg = snakemake.params.cfg
    out = snakemake.output
    book = Book(snakemake.input.published)
    pub, say, matches, put, finding = book.pub, book.say, book.matches, book.put, book.finding

    # ------------------------------------------------------------ Sec. 5.1 and App. D
    eps = cfg["mathieu_epsilon_1"]
    band1, band2 = pt.instability_bands(eps, cfg["mathieu_band_brackets_1"])
    pert1 = pt.mathieu_band_perturbation(eps, 1)
    pert2 = pt.mathieu_band_perturbation(eps, 2)
    put("s51_mathieu_band1_low", band1[0], note="Floquet multipliers")
    put("s51_mathieu_band1_high", band1[1], note="Floquet multipliers")
    put("s51_mathieu_band2_low", band2[0], note="Floquet multipliers")
    put("s51_mathieu_band2_high", band2[1], note="Floquet multipliers")
    # the explanation: the printed second range is wider than the true one, and contains it
    wider = pub("s51_mathieu_band2_low") < band2[0] and pub("s51_mathieu_band2_high") > band2[1]
    # what it predicts: each computed edge lies between the printed edge and the computed
    # range's other edge (the computed range inside the printed one)
    inside = {
        "s51_mathieu_band2_low": span_prediction(
            pub("s51_mathieu_band2_low"), [pub("s51_mathieu_band2_low"), band2[1]]
        ),
        "s51_mathieu_band2_high": span_prediction(
            pub("s51_mathieu_band2_high"), [band2[0], pub("s51_mathieu_band2_high")]
        ),
    }
    for key in ("s51_mathieu_band2_low", "s51_mathieu_band2_high"):
        book.explain(key, "pointing-mathieu", wider, inside[key])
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
    izz_grid = np.linspace(low, high, cfg["stability_map_points"])
    iyy_grid = np.linspace(low, high, cfg["stability_map_points"])
    stable = pt.rigid_body_is_stable(1.0, iyy_grid[:, None], izz_grid[None, :])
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

    # ---------------------------------------------------------------- Appendix E
    alpha = cfg["participation_alpha_1"]
    first_mode_ratios = cfg["participation_first_mode_ratios_1"]
    if len(first_mode_ratios) != len(cfg["participation_harness_ratios_1"]):
        raise ValueError("participation_first_mode_ratios_1 needs one l/l_a per table column")
    part_rows = []
    for ratio, first_ratio in zip(
        cfg["participation_harness_ratios_1"], first_mode_ratios, strict=True
    ):
        system = dyn.CableSystem(alpha, 1 + ratio)
        direct = dyn.participation_factors(system)
        printed_formula = dyn.participation_factors_as_printed(alpha, 1 + ratio)
        first_formula = dyn.participation_factors_as_printed(alpha, 1 + first_ratio)
        first_direct = dyn.participation_factors(dyn.CableSystem(alpha, 1 + first_ratio))
        tag = f"{ratio:g}".replace("0.", "0")
        values, _ = dyn.modes_direct(system)
        static = float(np.sum(direct / values))
        # the mode ratio theta_a/theta that Eq E-11 needs for the printed 2nd-mode factor
        ratio2 = dyn.mode_ratio(dyn.pitch_mode_frequencies(alpha, 1 + ratio)[1], 1 + ratio)
        # (NaN where the table has no column at this l/l_a)
        try:
            implied = dyn.mode_ratio_for_participation(alpha, 1 + ratio, pub(f"appE_p2_{tag}"))
        except ValueError:
            implied = math.nan
        part_rows.append(
            {
                "harness_ratio": ratio,
                "p1_printed_formula": printed_formula[0],
                "p2_printed_formula": printed_formula[1],
                "p1_first_ratio": first_formula[0],
                "p2_first_ratio": first_formula[1],
                "p1_first_direct": first_direct[0],
                "p1_direct": direct[0],
                "p2_direct": direct[1],
                "static_sum": static,
                "static_exact": 1 / (3 * alpha * (1 + ratio)),
                "mode_ratio_2": abs(ratio2),
                "mode_ratio_2_implied": implied,
            }
        )
        put(
            f"appE_p1_{tag}",
            first_formula[0],
            note=f"Eq E-11 as printed, l/l_a = {first_ratio:g}",
        )
        key = f"appE_p2_{tag}"
        put(key, printed_formula[1], note="Eq E-11 as printed")
        # the explanation: the printed P_2 is Eq E-11 with theta_a/theta cut to two digits
        if math.isfinite(implied):
            two_digit = dyn.participation_factor_as_printed(alpha, 1 + ratio, round(implied, 2))
            book.explain(
                key,
                "pointing-participation",
                matches(key, two_digit),
                equals_prediction(two_digit, printed_formula[1]),
            )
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
        "printed formula. Of the column headed 0.1, P_1 is the printed formula at l/l_a = "
        f"{first_mode_ratios[0]:g} (that reading holds, the heading's does not), and P_2 the "
        "printed formula at l/l_a = 0.1 with a two-digit mode ratio theta_a/theta (perhaps read "
        "from Figure E-3) instead of the root of Eq E-7; at l/l_a = "
        f"{first_mode_ratios[0]:g} P_2 would be far larger.",
        "; ".join(
            f"l/l_a = {r:g}: printed formula {pr.p1_printed_formula[r]:.4f}, "
            f"{pr.p2_printed_formula[r]:.4f}; at l/l_a = {f:g} {pr.p1_first_ratio[r]:.5f}, "
            f"{pr.p2_first_ratio[r]:.4f} (direct P_1 {pr.p1_first_direct[r]:.5f}); direct {pr.p1_direct[r]:.4f}, {pr.p2_direct[r]:.4f}"
            f" (sum P_i/x_i = {pr.static_sum[r]:.5f}, static 1/(3 alpha beta) = "
            f"{pr.static_exact[r]:.5f}); 2nd-mode theta_a/theta {pr.mode_ratio_2[r]:.4f} by Eq E-7, "
            f"{pr.mode_ratio_2_implied[r]:.4f} implied by the printed P_2"
            for r, f in zip(cfg["participation_harness_ratios_1"], first_mode_ratios, strict=True)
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
            put(key, ad[i - 1], note="Eq E-18, exact Eq E-6 roots")
            readings = [ad[i - 1]] + [
                dyn.damping_amplification(a, 1 + ratio, n)[i - 1]
                for n in cfg["damping_search_digits"]
            ]
            nearest = min(readings, key=lambda v: abs(v - pub(key)))
            row[f"ad{i}_nearest"] = nearest
            row[f"ad{i}_hits"] = sum(matches(key, v) for v in readings)
            # the explanation: rounded roots of Eq E-6, or a hand slip of the size stated
            book.explain(
                key,
                "pointing-damping",
                abs(pub(key) / nearest - 1) <= cfg["damping_table_slip_1"],
                format_prediction("within", cfg["damping_table_slip_1"]),
            )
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
        n1=100 * (damping.ad1_printed / damping.ad1_nearest - 1),
        n2=100 * (damping.ad2_printed / damping.ad2_nearest - 1),
    )
    digits = ", ".join(f"{n}" for n in cfg["damping_search_digits"])
    finding(
        "pointing-damping",
        "App. E.4 table of the damping amplification factor A_d",
        "A_d from Eq E-18 for alpha = 3, 10 and l/l_a = .01 to .5.",
        "Eq E-18 (with I^2 in Eq E-17, which the print shows as I) evaluated with the exact "
        f"roots of Eq E-6 agrees with the table to within "
        f"{max(abs(off.e1).max(), abs(off.e2).max()):.1f} %. Roots of Eq E-6 cut to "
        f"{digits} significant digits give some entries' printed digits but not all, and no "
        "one cut gives them all: the rest are slips of the hand table (up to "
        f"{max(abs(off.n1).max(), abs(off.n2).max()):.1f} % from the nearest reading). The "
        "energy form, evaluated on the directly solved modes, gives the same A_d.",
        "Printed / computed - 1 (%), 1st and 2nd mode, exact roots, then nearest reading "
        f"(exact or cut to {digits} digits) and how many readings give the printed digits: "
        + "; ".join(
            f"alpha {r.alpha:g}, l/l_a {r.harness_ratio:g}: {r.e1:+.2f}, {r.e2:+.2f}; "
            f"{r.n1:+.2f} ({r.ad1_hits}), {r.n2:+.2f} ({r.ad2_hits})"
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
        note=f"alpha {cfg['figure_e4_alpha_1']:g}, l/l_a {smallest.harness_ratio:g}",
    )
    # the explanation: a 'typical' value read between the curves of Figure E-4 at 2 Omega
    book.explain(
        "s54_amp_2omega",
        "pointing-amp2",
        amps.amp_2omega.min() <= pub("s54_amp_2omega") <= amps.amp_2omega.max(),
        # the short-harness value is the printed round figure to within its last digit
        "digits:1",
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

    # ------------------------------------------------------------------ outputs
    book.write(out.reproduced, out.ledger)
    write_csv(participation, out.participation)
    shown = ["harness_ratio", "p1_printed_formula", "p2_printed_formula", "p1_direct"]
    shown += ["p2_direct", "static_sum", "static_exact"]
    write_table(
        participation[shown],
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
        formats={c: "{:.4f}" for c in shown} | {"harness_ratio": "{:g}"},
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

    figure_rigid(out.fig_d1, izz_grid, iyy_grid, stable)
    printed_bands = [
        (pub(f"s51_mathieu_band{n}_low"), pub(f"s51_mathieu_band{n}_high")) for n in (1, 2)
    ]
    figure_mathieu(cfg, band1, band2, printed_bands, out.fig_mathieu)
    figure_cable(cfg, out.fig_e)

    headline = {
        "mathieu_band2": list(band2),
        "participation_direct": {f"{r:g}": [pr.p1_direct[r], pr.p2_direct[r]] for r in pr.index},
    }
    write_json(headline, out.headline)
    macros = {
        "BandOneLow": f"{band1[0]:.4f}",
        "BandOneHigh": f"{band1[1]:.4f}",
        "BandTwoLow": f"{band2[0]:.4f}",
        "BandTwoHigh": f"{band2[1]:.4f}",
        "Epsilon": f"{eps:g}",
        "AlphaFigure": f"{cfg['figure_e4_alpha_1']:g}",
        "DampingAgreement": f"{max(abs(off.e1).max(), abs(off.e2).max()):.1f}",
        "ParticipationColumn": f"{cfg['participation_harness_ratios_1'][0]:g}",
        "ParticipationReading": f"{first_mode_ratios[0]:g}",
        "ParticipationImpliedRatio": f"{participation.mode_ratio_2_implied.iloc[0]:.4f}",
        "ParticipationModeRatio": f"{participation.mode_ratio_2.iloc[0]:.4f}",
        "BandTwoWidthRatio": f"{(band2[1] - band2[0]) / (pub('s51_mathieu_band2_high') - pub('s51_mathieu_band2_low')):.2f}",
    }
    write_macros(out.macros, "Pointing", macros)


# -------------------------------------------------------------------------- figures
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
