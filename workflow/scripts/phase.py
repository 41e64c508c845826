"""Stage `phase`: phase errors and antenna performance (seed 003 ch. 2).

Thin adapter: read the config block from snakemake.params, call lss.phase_study, write tables,
figures, macros, the reproduced values and the ledger.
"""

from decimal import ROUND_DOWN, Decimal

import numpy as np
import pandas as pd

from lss import phase_study as ps
from pipeline import figures, latex
from pipeline.io import snap_round_off, write_csv, write_json
from pipeline.phase_labels import case_text
from pipeline.scoring import (
    printed_decimal,
    read_published,
    rounds_to_printed,
    write_ledger,
    write_reproduced,
)

# figures are recorded as they are made and written side by side at the end
figures.defer()

sm = snakemake  # noqa: F821  (injected by Snakemake)
cfg = sm.params.cfg
out = sm.output
# The source's numbers as transcribed, for quoting them in the ledger and for holding the
# search over Table I's formulations against them (never for computing).
printed = read_published(sm.input.published).set_index("id")["published"].to_dict()


def truncates_to_printed(value, text):
    """True when ``value`` cut off (not rounded) at the printed number's last digit equals it."""
    target = printed_decimal(text)
    quantum = Decimal(1).scaleb(target.as_tuple().exponent)
    return Decimal(repr(float(value))).quantize(quantum, rounding=ROUND_DOWN) == target


def db(x):
    return 10.0 * np.log10(np.maximum(np.asarray(x, dtype=float), 1e-300))


# ------------------------------------------------------------------------------------------
# Computation
# ------------------------------------------------------------------------------------------
table = pd.DataFrame(ps.table_one(cfg))
t0 = ps.table_one({**cfg, "table_illumination_p": [0]})[0]  # the uniform aperture, always
# Table I's half-power widths under each formulation and reading rule, against the printed
# column: a formulation that gave every printed width would be the source's.
hpw_search = pd.DataFrame(ps.half_power_width_search(cfg))
hpw_ids = {p: f"t1-hpw-p{p}" for p in hpw_search["p"].unique() if f"t1-hpw-p{p}" in printed}
hpw_rules = {"rounded": rounds_to_printed, "truncated": truncates_to_printed}
hpw_outcomes = []
for name, group in hpw_search.groupby("formulation", sort=False):
    for rule, agrees in hpw_rules.items():
        hits = [
            int(r["p"])
            for _, r in group.iterrows()
            if r["p"] in hpw_ids and agrees(r["width_lambda_over_d"], printed[hpw_ids[r["p"]]])
        ]
        hpw_outcomes.append((name, rule, hits))
hpw_all = [f"{n} ({rule})" for n, rule, hits in hpw_outcomes if len(hits) == len(hpw_ids)]
hpw_exact_cut = next(
    hits for n, rule, hits in hpw_outcomes if n == "exact half-power point" and rule == "truncated"
)
# The entry explains the p = 0 row while no formulation gives the whole column and the exact
# width exceeds the printed one by less than a unit of its last digit (a cut-off digit).
hpw0_truncated = truncates_to_printed(t0["half_power_width_lambda_over_d"], printed["t1-hpw-p0"])
hpw0_explained = not hpw_all and hpw0_truncated
patterns = pd.DataFrame(ps.pattern_curves(cfg))
# gains relative to the ideal on-axis gain (1): an exact zero comes out as round-off
patterns["gain"] = snap_round_off(patterns["gain"].to_numpy(), 1.0)
accuracy = pd.DataFrame(ps.expansion_accuracy(cfg))
mainlobe = pd.DataFrame(ps.mainlobe_curves(cfg))
losses = pd.DataFrame(ps.surface_losses(cfg))
sidelobes = pd.DataFrame(ps.sidelobe_curves(cfg))
array = pd.DataFrame(ps.array_curves(cfg))
checks = ps.array_checks(cfg)
# relative powers (of size 1) of the element sum against the closed form: round-off is zero
checks["checkerboard_max_abs_difference"] = snap_round_off(
    checks["checkerboard_max_abs_difference"], 1.0
)
ruze = pd.DataFrame(ps.ruze_study(cfg))
eqs = ps.equation_checks(cfg)
spherical = pd.DataFrame(ps.spherical_eq37_check(cfg))
phase50, phase16 = ps.surface_phases(cfg)
# Labels of the two surfaces as lambda/N, from the configured fractions (sec. 6: N = 50, 16).
label50, label16 = (
    rf"$\lambda/{1 / fraction:.3g}$" for fraction in cfg["surface_rms_over_wavelength"]
)
overall50 = ps.overall_sidelobe_at(cfg, phase50)
local16 = ps.local_sidelobe_at(cfg, phase16)
dist16 = ps.distribution_check(phase16)

# ------------------------------------------------------------------------------------------
# Tables
# ------------------------------------------------------------------------------------------
write_csv(table, out.table_csv)
latex.write_table(
    table,
    out.table_tex,
    columns=[
        "p",
        "gain_factor",
        "half_power_width_lambda_over_d",
        "first_zero_lambda_over_d",
        "first_sidelobe_db",
    ],
    headers={
        "p": "$p$",
        "gain_factor": "gain factor $G$",
        "half_power_width_lambda_over_d": r"half-power width ($\lambda/D$)",
        "first_zero_lambda_over_d": r"first zero, $\sin\theta$ ($\lambda/D$)",
        "first_sidelobe_db": "first side lobe (dB below peak)",
    },
    formats={
        "gain_factor": "{:.4f}",
        "half_power_width_lambda_over_d": "{:.4f}",
        "first_zero_lambda_over_d": "{:.4f}",
        "first_sidelobe_db": "{:.2f}",
    },
    caption=r"Table I recomputed by numerical integration of the Fraunhofer integral for the "
    r"$(1-\rho^2)^p$ tapers, including the side lobes the source leaves blank ($p = 3, 4$).",
    label="tab:phase-table-one",
)
write_csv(patterns, out.patterns)
write_csv(accuracy, out.accuracy_csv)
latex.write_table(
    accuracy,
    out.accuracy_tex,
    columns=[
        "case",
        "rms_rad",
        "axis_gain_direct",
        "axis_error_pct",
        "sidelobe_direct_db",
        "sidelobe_expansion_db",
    ],
    headers={
        "case": "error type",
        "rms_rad": r"rms (rad)",
        "axis_gain_direct": r"$g(0)$",
        "axis_error_pct": r"exp.\ error (\%)",
        "sidelobe_direct_db": "SL (dB)",
        "sidelobe_expansion_db": r"SL exp.\ (dB)",
    },
    formats={
        "case": case_text,
        "rms_rad": "{:.3f}",
        "axis_gain_direct": "{:.4f}",
        "axis_error_pct": "{:.2f}",
        "sidelobe_direct_db": "{:.2f}",
        "sidelobe_expansion_db": "{:.2f}",
    },
    caption=r"The small-error expansion (Eqs.~14--17, squared to order $\overline{\delta^2}$) "
    r"against direct integration: exact on-axis gain $g(0)$ and the expansion's error in it; "
    r"level (SL) at the error-free first side-lobe peak relative to the degraded main lobe, "
    r"exact and by the expansion, "
    r"at $\phi = 0$. A dash marks an expansion that has gone negative.",
    label="tab:phase-expansion",
)
write_csv(mainlobe, out.mainlobe)
write_csv(losses, out.losses_csv)
latex.write_table(
    losses,
    out.losses_tex,
    columns=[
        "surface_rms_over_lambda",
        "case",
        "loss_exact_pct",
        "ruze_error_pct",
        "spencer_error_pct",
        "beam_broadening_pct",
    ],
    headers={
        "surface_rms_over_lambda": r"surface ($\lambda$)",
        "case": "error type",
        "loss_exact_pct": r"loss (\%)",
        "ruze_error_pct": r"$e^{-\overline{\delta^2}}$ (\%)",
        "spencer_error_pct": r"$1-\overline{\delta^2}$ (\%)",
        "beam_broadening_pct": r"HPBW (\%)",
    },
    formats={
        "case": case_text,
        "surface_rms_over_lambda": "{:.4f}",
        "loss_exact_pct": "{:.2f}",
        "ruze_error_pct": "{:.2f}",
        "spencer_error_pct": "{:.2f}",
        "beam_broadening_pct": "{:.2f}",
    },
    caption=f"Main-lobe power lost at the {label50} and {label16} surfaces (surface rms in "
    r"wavelengths), exact by direct integration; the relative errors of Ruze's "
    r"$e^{-\overline{\delta^2}}$ and Spencer's $1-\overline{\delta^2}$ against it; and the "
    r"growth of the half-power beam width (HPBW).",
    label="tab:phase-losses",
)
write_csv(sidelobes, out.sidelobes)
write_csv(array, out.array)
write_json(checks, out.array_checks)
write_csv(ruze, out.ruze_csv)
write_json(eqs, out.equation_checks)
write_csv(spherical, out.spherical_csv)
latex.write_table(
    spherical,
    out.spherical_tex,
    columns=[
        "f_over_d",
        "rms_eq37_rad",
        "rms_exact_rad",
        "rms_ratio",
        "gain_eq36_eq37",
        "gain_exact_path",
    ],
    headers={
        "f_over_d": "$F/D$",
        "rms_eq37_rad": "rms Eq.~37 (rad)",
        "rms_exact_rad": "rms exact (rad)",
        "rms_ratio": "exact/Eq.~37",
        "gain_eq36_eq37": "$g(0)$, Eqs.~36--37",
        "gain_exact_path": "$g(0)$, exact path",
    },
    formats={
        "f_over_d": "{:.2f}",
        "rms_eq37_rad": "{:.4f}",
        "rms_exact_rad": "{:.4f}",
        "rms_ratio": "{:.4f}",
        "gain_eq36_eq37": "{:.4f}",
        "gain_exact_path": "{:.4f}",
    },
    caption=rf"Spherical reflector, $D/\lambda = {cfg['spherical_diameter_over_wavelength']:g}$, feed "
    r"at the paraxial focus: the rms phase of Eq.~(37) (leading $\rho^4$ term of twice the "
    r"sag difference) against the exact ray path, and the on-axis gain (relative to the "
    r"error-free quadratic taper) of each.",
    label="tab:phase-spherical",
)

ruze_summary = pd.DataFrame(ps.ruze_summary(ruze.to_dict("records"), cfg["ruze_wide_angle_u"]))
latex.write_table(
    ruze_summary,
    out.ruze_tex,
    columns=list(ruze_summary.columns),
    headers={
        "c_over_d": "$c/D$",
        "rms_rad": r"$\sigma$ (rad)",
        "axis_monte_carlo": "$g(0)$ MC",
        "axis_standard_error": "s.e.",
        "axis_exact": "$g(0)$ exact",
        "axis_ruze": "$g(0)$ Ruze",
        "wide_scattered_ratio_min": "ratio min",
        "wide_scattered_ratio_max": "ratio max",
        "monte_carlo_rms_z": "MC $z$",
    },
    formats={
        "c_over_d": "{:.3f}",
        "rms_rad": "{:.3f}",
        "axis_monte_carlo": "{:.4f}",
        "axis_standard_error": "{:.4f}",
        "axis_exact": "{:.4f}",
        "axis_ruze": "{:.4f}",
        "wide_scattered_ratio_min": "{:.3f}",
        "wide_scattered_ratio_max": "{:.3f}",
        "monte_carlo_rms_z": "{:.2f}",
    },
    caption=r"Correlated random errors: on-axis gain by Monte Carlo over sampled apertures "
    rf"(MC, {cfg['ruze_trials']} trials, {cfg['ruze_grid']} samples per diameter; s.e.: its "
    r"standard error), by the exact "
    r"expectation for the same aperture, and by Ruze's formula; the range, for "
    rf"$u \ge {cfg['ruze_wide_angle_u']:g}$, of the exact scattered power divided by Ruze's "
    r"(ratio min, max); and the rms difference of Monte Carlo and exact expectation in "
    r"standard errors (MC $z$).",
    label="tab:phase-ruze",
)

# ------------------------------------------------------------------------------------------
# Figures
# ------------------------------------------------------------------------------------------
colours = ["black", "tab:blue", "tab:red", "tab:green", "tab:purple"]


def pattern_panel(ax, figure, title):
    data = patterns[patterns["figure"] == figure]
    for colour, (rms, group) in zip(colours, data.groupby("rms_rad"), strict=False):
        direct = group[group["method"] == "direct"]
        ax.plot(direct["u"], db(direct["gain"]), color=colour, label=f"rms {rms:g} rad, exact")
        if rms > 0:
            exp = group[group["method"] == "expansion"]
            ax.plot(exp["u"], db(exp["gain"]), color=colour, ls="--", lw=1, label="expansion")
            limit = group[group["method"] == "large_n_limit"]
            if len(limit):
                ax.plot(
                    limit["u"],
                    db(limit["gain"]),
                    color=colour,
                    ls=":",
                    lw=1.5,
                    label="Eq. 50 (large n)",
                )
    ax.set_ylim(-60, 2)
    ax.set_xlabel(r"$u = (2\pi a/\lambda)\sin\theta$")
    ax.set_ylabel("gain / ideal gain (dB)")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=6, ncol=2, loc="upper right")


fig, axes = figures.new(2, 2, figsize=(11.0, 8.0))
fig.subplots_adjust(hspace=0.3)
pattern_panel(axes[0, 0], "fig2", r"Fig. 2: linear $\cos 2\phi'$ error, uniform taper")
pattern_panel(axes[0, 1], "fig3", r"Fig. 3: linear $\cos 2\phi'$ error, quadratic taper")
pattern_panel(axes[1, 0], "fig4", r"Fig. 4: quadratic $\cos 2\phi'$ error, quadratic taper")
pattern_panel(axes[1, 1], "fig5", "Fig. 5: spherical reflector, quadratic taper")
figures.save(fig, out.fig_overall)

fig, ax = figures.new()
pattern_panel(ax, "fig6", f"Fig. 6: small-scale error, n = {cfg['scallop_order']}, uniform taper")
figures.save(fig, out.fig6)

fig, (ax, ax8, ax_random) = figures.new(1, 3, figsize=(15.0, 4.0))
fig7 = array[array["figure"] == "fig7"]
for colour, (cut, group) in zip(colours, fig7.groupby("cut"), strict=False):
    eq = group[group["method"] == "eq61"]
    su = group[group["method"] == "array_sum"]
    name = r"$\phi = 0$" if cut == "phi0" else r"$\phi = \pi/4$"
    ax.plot(eq["u"], db(eq["power"]), color=colour, label=f"{name}, Eq. 61-62")
    ax.plot(
        su["u"][::6], db(su["power"][::6]), "o", ms=3, mfc="none", color=colour, label="array sum"
    )
ax.set_ylim(-80, 2)
ax.set_xlabel(r"$U = (\pi L/\lambda)\sin\theta$")
ax.set_ylabel("relative power (dB)")
ax.set_title(
    f"Fig. 7: square array without errors, N = {cfg['array_elements_per_side']}", fontsize=9
)
ax.legend(fontsize=7, loc="lower left")

ax = ax8
fig8 = array[array["figure"] == "fig8"]
for colour, (delta, group) in zip(colours, fig8.groupby("delta_rad"), strict=False):
    eq = group[group["method"] == "eq74"]
    su = group[group["method"] == "array_sum"]
    ax.plot(
        eq["u"], db(eq["power"]), color=colour, lw=1, label=rf"$\delta$ = {delta:g} rad, Eq. 74/86"
    )
    ax.plot(
        su["u"][::6], db(su["power"][::6]), "o", ms=3, mfc="none", color=colour, label="array sum"
    )
ax.set_ylim(-100, 2)
ax.set_xlabel(r"$U = (\pi L/\lambda)\sin\theta$, $\phi = \pi/4$")
ax.set_ylabel("relative power (dB)")
ax.set_title(f"Fig. 8: checkerboard phase errors, N = {cfg['array_elements_per_side']}", fontsize=9)
ax.legend(fontsize=7, loc="lower left")
random_rows = array[array["figure"] == "random"]
p0_cut = array[(array["figure"] == "fig7") & (array["cut"] == "phi0") & (array["method"] == "eq61")]
ax_random.plot(p0_cut["u"], db(p0_cut["power"]), color="black", lw=0.8, label="no errors")
eq64 = random_rows[random_rows["method"] == "eq64"]
ax_random.plot(eq64["u"], db(eq64["power"]), color="tab:red", label="Eq. 64 expectation")
mc_rows = random_rows[random_rows["method"] == "monte_carlo"]
ax_random.plot(
    mc_rows["u"][::3],
    db(mc_rows["power"][::3]),
    "o",
    ms=3,
    mfc="none",
    color="tab:red",
    label=f"Monte Carlo mean, {cfg['random_trials']} trials",
)
ax_random.set_ylim(-80, 2)
ax_random.set_xlabel(r"$U = (\pi L/\lambda)\sin\theta$, $\phi = 0$")
ax_random.set_ylabel("relative power (dB)")
ax_random.set_title(
    rf"random element phases, $\sigma$ = {cfg['random_phase_rms_rad']:g} rad, "
    f"N = {cfg['array_elements_per_side']}",
    fontsize=9,
)
ax_random.legend(fontsize=7, loc="lower left")
figures.save(fig, out.fig_array)

labels = {
    "ruze_random": r"random, $e^{-\overline{\delta^2}}$ (Ruze)",
    "spencer_one_minus": r"$1-\overline{\delta^2}$ (Spencer)",
    "square_array_random": f"random square array, N = {cfg['array_elements_per_side']} (Eq. 65)",
    "scallop_eq52": "scallop, Eq. 52",
    "checkerboard_eq75": "checkerboard, Eq. 75",
}
fig, (ax, ax10) = figures.new(1, 2, figsize=(11.0, 4.2))
for name, group in mainlobe.groupby("curve", sort=False):
    style = "-" if not name.startswith("exact_") else "--"
    label = labels.get(name, "exact: " + name.removeprefix("exact_").replace("_", " "))
    ax.plot(group["rms_rad"], group["gain"], ls=style, lw=1.2, label=label)
for rms, text in ((phase50, label50), (phase16, label16)):
    ax.axvline(rms, color="grey", lw=0.8)
    ax.text(rms, 1.0, text, fontsize=8, rotation=90, va="top", ha="right")
ax.set_ylim(0, 1.02)
ax.set_xlabel("rms phase error (rad)")
ax.set_ylabel("main-lobe gain / error-free gain")
ax.set_title("Fig. 9: effect of errors on main-lobe gain", fontsize=9)
ax.legend(fontsize=6.5, loc="lower left")

ax = ax10
for name, group in sidelobes.groupby("curve", sort=False):
    positive = group["increment"] > 0
    label = name.replace("_", " ")
    style = "o-" if name.startswith("exact_") else "-"
    if name == "exact_scallop":
        down = ~positive
        ax.plot(
            group["rms_rad"][down],
            db(-group["increment"][down]),
            "x:",
            ms=4,
            label="scallop (decrease)",
        )
        ax.plot(
            group["rms_rad"][positive],
            db(group["increment"][positive]),
            "+:",
            ms=5,
            label="scallop (increase)",
        )
        continue
    ax.plot(
        group["rms_rad"][positive],
        db(group["increment"][positive]),
        style,
        ms=3,
        lw=1.2,
        label=label,
    )
for rms, text in ((phase50, label50), (phase16, label16)):
    ax.axvline(rms, color="grey", lw=0.8)
    ax.text(rms, -1.0, text, fontsize=8, rotation=90, va="top", ha="right")
ax.set_ylim(-80, 0)
ax.set_xlabel("rms phase error (rad)")
ax.set_ylabel("side-lobe increment / degraded main lobe (dB)")
ax.set_title("Fig. 10: effect of errors on the first side lobe", fontsize=9)
ax.legend(fontsize=6.5, ncol=2, loc="lower right")
figures.save(fig, out.fig_gain)

fig, ax = figures.new(figsize=(7.0, 4.5))
ruze_groups = ruze.groupby(["c_over_d", "rms_rad"])
for colour, ((c, s), group) in zip(colours[1:], ruze_groups, strict=False):
    ax.plot(
        group["u"], db(group["ruze"]), color=colour, lw=1, label=f"Ruze, c/D = {c:g}, rms {s:g}"
    )
    ax.plot(group["u"], db(group["exact"]), color=colour, ls="--", lw=1, label="exact, sampled")
    ax.plot(
        group["u"],
        db(group["monte_carlo"]),
        "o",
        ms=3,
        mfc="none",
        color=colour,
        label="Monte Carlo",
    )
ax.set_ylim(-60, 2)
ax.set_xlabel(r"$u = (\pi D/\lambda)\sin\theta$")
ax.set_ylabel("mean gain / ideal gain (dB)")
ax.set_title("Correlated random errors: Ruze, exact expectation, Monte Carlo", fontsize=9)
ax.legend(fontsize=6.5, ncol=2, loc="upper right")
figures.save(fig, out.fig_ruze)

# ------------------------------------------------------------------------------------------
# Reproduced values
# ------------------------------------------------------------------------------------------
rows = []
for _, r in table.iterrows():
    p = int(r["p"])
    rows.append({"id": f"t1-gain-p{p}", "reproduced": r["gain_factor"], "note": "quadrature"})
    rows.append(
        {
            "id": f"t1-hpw-p{p}",
            "reproduced": r["half_power_width_lambda_over_d"],
            "ledger": "phase-table1-hpw-p0" if p == 0 and hpw0_explained else "",
            # what it predicts: the width cut (not rounded) to the printed digits
            "prediction": "truncated" if p == 0 and hpw0_explained else "",
            "note": "2 u_1/2 / pi, D >> lambda",
        }
    )
    rows.append(
        {"id": f"t1-zero-p{p}", "reproduced": r["first_zero_lambda_over_d"], "note": "u_0 / pi"}
    )
    if p <= 2:
        rows.append({"id": f"t1-sl-p{p}", "reproduced": r["first_sidelobe_db"]})
ruze50 = float(np.exp(-(phase50**2)))
rows.append(
    {
        "id": "s6-loss-lambda50",
        "reproduced": 100 * (1 - ruze50),
        "ledger": "phase-surface-to-phase",
        "prediction": "digits:0.5",  # the source's Ruze reading gives the printed digits
        "note": f"e^(-rms^2), rms = {phase50:.4f} rad; exact range over error types "
        f"{losses[losses.rms_rad == phase50].loss_exact_pct.min():.2f}-"
        f"{losses[losses.rms_rad == phase50].loss_exact_pct.max():.2f} %",
    }
)
worst_name = max((k for k in overall50 if k != "scallop"), key=lambda k: overall50[k])
rows.append(
    {
        "id": "s6-sl-overall-lambda50",
        "reproduced": -10 * np.log10(overall50[worst_name]),
        "note": f"largest overall increment ({worst_name}); "
        + ", ".join(
            f"{k} {-10 * np.log10(abs(v)):.1f} dB{' (decrease)' if v < 0 else ''}"
            for k, v in sorted(overall50.items())
        ),
    }
)
rows.append(
    {
        "id": "s6-sl-local-lambda16",
        "reproduced": -10 * np.log10(local16["eq67"]),
        "note": f"Eq. 67 exact at the first side lobe with N^2 = 1/area ratio; Eq. 68 gives "
        f"{-10 * np.log10(local16['eq68']):.1f} dB",
    }
)
write_reproduced(rows, out.reproduced)

# ------------------------------------------------------------------------------------------
# Ledger (evidence from this run)
# ------------------------------------------------------------------------------------------
e35 = eqs["eq35"]
e51, e53 = eqs["eq51"], eqs["eq53"]
mc = checks["monte_carlo"]
max_z = max(abs(m["z_score"]) for m in mc)
ruze_wide = ruze_summary.sort_values(["c_over_d", "rms_rad"])
ledger = [
    {
        "id": "phase-table1-hpw-p0",
        "topic": "Table I, half-power width of the uniform aperture",
        "source_says": f"{printed['t1-hpw-p0']} lambda/D for p = 0",
        "finding": "the half-power width of (2 J1(u)/u)^2 is "
        f"{t0['half_power_width_lambda_over_d']:.3f} lambda/D, which "
        + ("cut off at" if hpw0_truncated else "neither rounds nor cuts off to")
        + " the printed digits gives the printed value; "
        + (
            f"{', '.join(hpw_all)} would give the whole printed column"
            if hpw_all
            else "no formulation searched gives the whole printed column (cut off, the exact "
            "widths miss p = "
            + ", ".join(str(p) for p in hpw_ids if p not in hpw_exact_cut)
            + "), so this entry alone has a cut-off last digit"
        ),
        "evidence": f"half-power point u = {t0['half_power_u']:.5f}, width 2u/pi = "
        f"{t0['half_power_width_lambda_over_d']:.5f} lambda/D. Printed widths of p = "
        + ", ".join(str(p) for p in hpw_ids)
        + " reproduced by: "
        + "; ".join(
            f"{n}, {rule}: " + (", ".join(f"p = {p}" for p in hits) if hits else "none")
            for n, rule, hits in hpw_outcomes
        ),
    },
    {
        "id": "phase-eq35",
        "topic": "Eq. 35, gain of quadratic errors with quadratic illumination",
        "source_says": "G = (3piA/lambda^2){16X^2 - 96 d2 [X(I0-K0+I4-K4) - (G2-I2)^2]} (bracket "
        "as printed, X = J1/u - G0)",
        "finding": "squaring Eq. 34 gives 2(G2-I2)^2 inside the bracket (as Eq. 31 has "
        "2(F2-H2)^2); "
        "the printed factor 1 halves the error's contribution to the side lobes",
        "evidence": f"at rms {eqs['rms_rad']:g} rad the first side-lobe peak is "
        f"{e35['direct']['gain']:.6f} by direct integration, {e35['corrected']['gain']:.6f} with "
        f"the factor 2 and {e35['printed']['gain']:.6f} as printed (error-free "
        f"{e35['error_free']:.6f})",
    },
    {
        "id": "phase-eq32-azimuth",
        "topic": "Sec. 3.3, form of the quadratic error",
        "source_says": "delta = 2 sqrt(3) rms rho^2 cos(phi')",
        "finding": "Eqs. 32-35 use J2 cos 2phi and J4 cos 4phi, i.e. delta = 2 sqrt(3) rms rho^2 "
        "cos(2 phi'); both forms have the same rms, only the cos 2phi' form matches Eq. 35",
        "evidence": f"gain at u = {eqs['eq35_azimuth']['u']:.3f}, rms {eqs['rms_rad']:g}: "
        f"cos 2phi' direct {eqs['eq35_azimuth']['cos2_direct']:.6f}, cos phi' direct "
        f"{eqs['eq35_azimuth']['cos1_direct']:.6f}, Eq. 35 corrected "
        f"{eqs['eq35_azimuth']['eq35_corrected']:.6f}",
    },
    {
        "id": "phase-eq29-harmonic",
        "topic": "Eqs. 18, 27, 29, harmonic of the second-order term",
        "source_says": "the g^2 term carries J_n and cos(n phi) (Eq. 18) or J_2n cos(n phi) "
        "(Eqs. 27, 29)",
        "finding": "Eq. 17 gives J_2n cos(2n phi); Eqs. 22, 26 and 31 use the right harmonic, so "
        "only the intermediate equations are misprinted",
        "evidence": "quadratic taper, linear error, phi = pi/8, u = 3, "
        f"rms {eqs['rms_rad']:g}: direct "
        f"{eqs['eq29']['direct']:.6f}, Eq. 31 {eqs['eq29']['eq31']:.6f}, with cos(n phi) "
        f"{eqs['eq29']['printed_harmonic']:.6f}",
    },
    {
        "id": "phase-eq51",
        "topic": "Eq. 51, gain pattern of small-scale (scallop) errors",
        "source_says": "G(u) = 4[u J0(2s) J1(u) - 2s J0(u) J1(2s)]^2 / (u^2 - 2 d2)^2",
        "finding": "Eq. 50 (Lommel's integral) has (u^2 - 4 d2); with the printed 2 the on-axis "
        f"value is {e51['printed'][0] / e51['corrected'][0]:.4g} times Eq. 52",
        "evidence": f"rms {e51['rms_rad']:g} rad, u = {e51['u']}: direct integration (n = "
        f"{int(e51['direct_n'])}) {[round(v, 6) for v in e51['direct']]}, corrected "
        f"{[round(v, 6) for v in e51['corrected']]}, "
        f"printed {[round(v, 6) for v in e51['printed']]}; "
        f"Eq. 52 {e51['eq52']:.6f}",
    },
    {
        "id": "phase-eq53",
        "topic": "Eq. 53, scallop pattern relative to its on-axis gain",
        "source_says": "G/G(0) = 4J^2/(u^2-4d2)^2 [2 J0(2s)/J1(2s) - 2s J0(u)]^2",
        "finding": "dividing Eq. 51 by Eq. 52 gives 4 d2/(u^2-4d2)^2 [u J1(u) J0(2s)/J1(2s) - "
        "2s J0(u)]^2; the printed form lacks u J1(u) and is not 1 on axis",
        "evidence": f"rms {e53['rms_rad']:g} rad, u = {e53['u']}: printed "
        f"{[round(v, 6) for v in e53['printed']]}, "
        f"corrected {[round(v, 6) for v in e53['corrected']]}, "
        f"direct {[round(v, 6) for v in e53['direct']]}",
    },
    {
        "id": "phase-eq68",
        "topic": "Eq. 68, side-lobe increment of random element errors",
        "source_says": "Delta = (e^{-sigma^2} - 1)/N^2",
        "finding": "Eq. 67 gives a positive increment (1 - e^{-sigma^2})(EF - P0)/(N^2 G0); the "
        "printed sign is reversed. Dropping EF - P0 and G0 (the 'C << L' step) changes it by "
        "the factor (EF - P0)/G0, which exceeds 1 once G0 < EF - P0",
        "evidence": f"N = {checks['elements_per_side']}, sigma = {checks['sigma_rad']:g} rad, "
        f"first side lobe X = {checks['x_sidelobe']:.4f}: "
        f"printed {checks['eq68_printed_sign']:.6f}, sign "
        f"corrected {checks['eq68_corrected']:.6f}, Eq. 67 exact {checks['eq67_exact']:.6f}; Monte "
        f"Carlo ({checks['monte_carlo_trials']} trials) agrees with Eq. 64 within "
        f"{max_z:.2f} standard errors at {len(mc)} angles",
    },
    {
        "id": "phase-eq84",
        "topic": "Eq. 84, grating side-lobe increment of the checkerboard",
        "source_says": "16 sin^2(N pi/2 tan phi) tan^2(pi/2 tan phi) tan^2 d / (N^2 pi^4 tan^2 d)",
        "finding": "the denominator is N^2 pi^4 tan^2(phi): with tan^2 d there the increment would "
        "not depend on the error; Eq. 85 (16/pi^4 tan^2 d at phi = pi/4) follows from the "
        "corrected form",
        "evidence": f"N = {checks['elements_per_side']}, tan phi = {checks['eq84_tan_phi']:g}: "
        + "; ".join(
            f"d = {g['delta_rad']:g}: array sum {g['direct']:.6g}, corrected {g['corrected']:.6g}, "
            f"printed {g['printed']:.6g}"
            for g in checks["eq84"]
        )
        + "; at phi = pi/4 array sum / Eq. 85: "
        + ", ".join(f"{g['direct']:.6g}/{g['limit']:.6g}" for g in checks["grating"]),
    },
    {
        "id": "phase-eq82",
        "topic": "Eqs. 82-83, limit at the checkerboard grating lobe",
        "source_says": "lim sin(pi L/lambda sin th cos ph) / cos^2(pi C/lambda sin th cos ph) "
        "= N (-1)^(N/2)",
        "finding": "the finite limit is that of sin X / cos(X/N) (first power, argument "
        "2 pi C/lambda sin th cos ph), and it is -(-1)^(N/2) N; the sign drops out of Eq. 84 "
        "because the limit is squared",
        "evidence": f"N = {eqs['eq82']['elements_per_side']}, X/N = pi/2 - 1e-7: sin X / cos(X/N) "
        f"= {eqs['eq82']['ratio_cos']:.6f}, sin X / cos^2(X/N) = "
        f"{eqs['eq82']['ratio_cos_squared']:.6g}, printed limit {eqs['eq82']['printed_limit']:g}",
    },
    {
        "id": "phase-surface-to-phase",
        "topic": "Sec. 6, rms phase of a lambda/50 and lambda/16 surface",
        "source_says": "'Even at lambda/50 ... the power loss due to errors is "
        f"{printed['s6-loss-lambda50']} percent'",
        "finding": "the source does not state the surface-to-phase conversion; we assume "
        f"{cfg['surface_path_factor']:g} x (2 pi/lambda) x surface rms (normal incidence), and "
        f"the {printed['s6-loss-lambda50']} % then holds for every error type, not only the random one",
        "evidence": f"lambda/50 -> {phase50:.4f} rad: e^(-rms^2) loss {100 * (1 - ruze50):.2f} %, "
        f"exact losses {losses[losses.rms_rad == phase50].loss_exact_pct.min():.2f}-"
        f"{losses[losses.rms_rad == phase50].loss_exact_pct.max():.2f} %; lambda/16 -> "
        f"{phase16:.4f} rad: exact losses "
        f"{losses[losses.rms_rad == phase16].loss_exact_pct.min():.1f}-"
        f"{losses[losses.rms_rad == phase16].loss_exact_pct.max():.1f} % (1 - rms^2 predicts "
        f"{100 * phase16**2:.1f} %)",
    },
    {
        "id": "phase-eq37",
        "topic": "Eq. 37, rms phase error of a spherical reflector",
        "source_says": "rms = (1/6) sqrt(7/5) (pi/256) (D/lambda) / (F/D)^3",
        "finding": "Eq. 37 keeps the leading rho^4 term of the path error (twice the sag "
        "difference at normal incidence); the exact ray path is smaller, by a margin that grows "
        "as the dish deepens",
        "evidence": f"D/lambda = {cfg['spherical_diameter_over_wavelength']:g}: "
        + "; ".join(
            f"F/D {r.f_over_d:g}: Eq. 37 {r.rms_eq37_rad:.4f} rad, exact {r.rms_exact_rad:.4f} "
            f"rad (ratio {r.rms_ratio:.4f}); gain {r.gain_eq36_eq37:.4f} vs {r.gain_exact_path:.4f}"
            for r in spherical.itertuples()
        ),
    },
    {
        "id": "phase-spherical-sidelobes",
        "topic": "Sec. 6, side lobes of the spherical reflector",
        "source_says": "overall errors (spherical aberration, cos 2phi, grating side lobes) give a "
        f"large side-lobe increment, about {printed['s6-sl-overall-lambda50']} dB down at lambda/50",
        "finding": f"the cos 2phi and grating increments are about {printed['s6-sl-overall-lambda50']} dB down, but the radially "
        "symmetric spherical error, on its quadratic taper, raises the first side lobe much less",
        "evidence": "increments at lambda/50 (dB below the degraded main lobe): "
        + ", ".join(
            f"{k} {-10 * np.log10(abs(v)):.1f}{' (a decrease)' if v < 0 else ''}"
            for k, v in sorted(overall50.items())
        ),
    },
    {
        "id": "phase-eq52-not-small-scale",
        "topic": "Eq. 52 and Figure 9, 'scallop error' main-lobe curve",
        "source_says": "the scallop curve of Figure 9 comes from the large-n analysis (Eq. 52)",
        "finding": "for delta = 2 rms rho cos(n phi') on a uniform aperture the exact on-axis gain "
        "is J1^2(2 rms)/rms^2 for every n >= 1, so Eq. 52 also is the exact main-lobe gain of the "
        "overall cos 2phi' error",
        "evidence": "rms "
        + ", ".join(f"{r:g}" for r in eqs["axis_equivalence"]["rms_rad"])
        + ": cos 2phi' direct "
        + ", ".join(f"{v:.8f}" for v in eqs["axis_equivalence"]["linear_cos2_direct"])
        + "; Eq. 52 "
        + ", ".join(f"{v:.8f}" for v in eqs["axis_equivalence"]["eq52"]),
    },
    {
        "id": "phase-gaussian-errors",
        "topic": "Eq. 63, expectation of exp(i(d_mn - d_pq))",
        "source_says": "e^{-sigma^2} for distinct elements, 'sigma_d ... assumed to be uniform'",
        "finding": "e^{-sigma^2} = |<e^{i d}>|^2 holds for Gaussian phase errors; the Monte Carlo "
        "uses Gaussian errors. A uniform distribution of the same rms gives a different factor",
        "evidence": f"at rms {phase16:.4f} rad: Gaussian {dist16['gaussian']:.4f}, uniform "
        f"{dist16['uniform']:.4f}",
    },
    {
        "id": "phase-ruze-correlation",
        "topic": "Ruze's correlated random errors (beyond the source)",
        "source_says": "the random-error band of Figure 9 'applies to both the analysis of "
        "Ruze ... and the square aperture results'",
        "finding": "the exact expectation for a finite aperture (checked by Monte Carlo) agrees "
        "with Ruze's formula on axis; the wide-angle scattered power departs from Ruze's as c/D "
        "grows, because the formula takes every correlated pair to lie wholly inside the aperture",
        "evidence": "; ".join(
            f"c/D {r.c_over_d:g}, rms {r.rms_rad:g}: g(0) MC {r.axis_monte_carlo:.4f} +- "
            f"{r.axis_standard_error:.4f}, exact {r.axis_exact:.4f}, Ruze {r.axis_ruze:.4f}; "
            f"scattered exact/Ruze {r.wide_scattered_ratio_min:.3f}-"
            f"{r.wide_scattered_ratio_max:.3f} for u >= {cfg['ruze_wide_angle_u']:g}; MC vs exact "
            f"rms z {r.monte_carlo_rms_z:.2f}"
            for r in ruze_wide.itertuples()
        ),
    },
]
write_ledger(ledger, out.ledger)

# ------------------------------------------------------------------------------------------
# Macros and headline
# ------------------------------------------------------------------------------------------
acc = accuracy.set_index(["case", "rms_rad"])
macros = {
    # the error levels the prose names (config), as LaTeX text
    "EqCheckRms": f"{eqs['rms_rad']:g}",
    # largest side-lobe gap between expansion and direct integration at the source's levels
    "ExpansionSourceMaxDb": float(
        (accuracy.sidelobe_direct_db - accuracy.sidelobe_expansion_db)[
            accuracy.rms_rad < max(cfg["expansion_rms_rad"])
        ]
        .abs()
        .max()
    ),
    "ExpansionLevels": " and ".join(f"{r:g}" for r in sorted(cfg["expansion_rms_rad"])[:-1]),
    "ExpansionLargest": f"{max(cfg['expansion_rms_rad']):g}",
    "PrintedHpwPzero": printed["t1-hpw-p0"],
    "HpwSearchStep": cfg["hpw_search_table_step_u"],
    "HpwSearchLevelDb": cfg["hpw_search_level_db"],
    "PhaseFiftyRad": phase50,
    "PhaseSixteenRad": phase16,
    "LossFiftyPct": 100 * (1 - ruze50),
    "LossFiftyMinPct": losses[losses.rms_rad == phase50].loss_exact_pct.min(),
    "LossFiftyMaxPct": losses[losses.rms_rad == phase50].loss_exact_pct.max(),
    "LossSixteenMinPct": losses[losses.rms_rad == phase16].loss_exact_pct.min(),
    "LossSixteenMaxPct": losses[losses.rms_rad == phase16].loss_exact_pct.max(),
    "LossSixteenRuzePct": 100 * (1 - np.exp(-(phase16**2))),
    "LossSixteenRuzeDb": 10 * np.log10(np.e) * phase16**2,
    "LossSixteenSpencerPct": 100 * phase16**2,
    "SideOverallFiftyDb": -10 * np.log10(overall50[worst_name]),
    "SideGratingFiftyDb": -10 * np.log10(overall50["grating_eq85"]),
    "SideSphericalFiftyDb": -10 * np.log10(overall50["spherical"]),
    "SideLocalSixteenDb": -10 * np.log10(local16["eq67"]),
    "SideLocalSixteenApproxDb": -10 * np.log10(local16["eq68"]),
    "LocalN": local16["n_equivalent"],
    "HpwPzero": float(t0["half_power_width_lambda_over_d"]),
    "SlPthreeDb": float(table[table.p == 3].first_sidelobe_db.iloc[0])
    if (table.p == 3).any()
    else float("nan"),
    "SlPfourDb": float(table[table.p == 4].first_sidelobe_db.iloc[0])
    if (table.p == 4).any()
    else float("nan"),
    "ExpansionErrSixteenPct": -float(acc.loc[("linear_uniform", phase16), "axis_error_pct"]),
    "ExpansionErrFiftyPct": -float(acc.loc[("linear_uniform", phase50), "axis_error_pct"]),
    "BroadenSixteenMaxPct": losses[losses.rms_rad == phase16].beam_broadening_pct.max(),
    "BroadenFiftyMaxPct": losses[losses.rms_rad == phase50].beam_broadening_pct.max(),
    "CheckerMaxDiff": latex.agreement(checks["checkerboard_max_abs_difference"], 1.0),
    "McMaxZ": max_z,
    "McTrials": int(checks["monte_carlo_trials"]),
    "ArrayN": int(cfg["array_elements_per_side"]),
    "ScallopN": int(cfg["scallop_order"]),
    "EqThirtyFiveDirect": e35["direct"]["gain"],
    "EqThirtyFiveCorrected": e35["corrected"]["gain"],
    "EqThirtyFivePrinted": e35["printed"]["gain"],
    "EqFiftyOneAxisRatio": e51["printed"][0] / e51["corrected"][0],
    "SeriesMaxDiff": eqs["bessel_series_max_difference"],
    "RuzeTrials": int(cfg["ruze_trials"]),
    "RuzeGrid": int(cfg["ruze_grid"]),
    "SphericalRatioMin": float(spherical.rms_ratio.min()),
    "SphericalRatioMax": float(spherical.rms_ratio.max()),
}
latex.write_macros(out.macros, "Phase", macros)
write_json(
    {
        "table_one": table.to_dict("records"),
        "surface_rms_phase_rad": {"lambda_50": phase50, "lambda_16": phase16},
        "loss_lambda_50_pct_ruze": 100 * (1 - ruze50),
        "sidelobe_increment_lambda_50": overall50,
        "local_sidelobe_lambda_16": local16,
    },
    out.headline,
)
figures.write_deferred()
