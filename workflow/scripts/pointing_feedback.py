"""Stage `pointing`, Appendix F: the gains that keep integral feedback stable, with roll-off and
with one structural mode (seed 003, ch. 1).

A rule of its own: the feedback study reads only its own `feedback_*` keys and adds no published
value, so changing one re-runs this study, its two ledger entries and the report, not the
chapter. Thin adapter over `lss.pointing_dynamics`.
"""

import math

import numpy as np
import pandas as pd

from lss import pointing_dynamics as dyn
from pipeline.io import write_csv
from pipeline.latex import write_table
from pipeline.scoring import ledger_entry, write_ledger

sm = snakemake  # noqa: F821  (injected by Snakemake)
cfg = sm.params.cfg
out = sm.output
ledger = []


def finding(key, topic, source_says, text, evidence):
    ledger.append(ledger_entry(key, topic, source_says, text, evidence))


# ---------------------------------------------------------------- Appendix F
feedback_rows = []
inertia, corner = cfg["feedback_inertia_kg_m2"], cfg["feedback_corner_rad_per_s"]
mode = (
    cfg["feedback_mode_mass_kg_m2"],
    cfg["feedback_mode_frequency_rad_per_s"],
    cfg["feedback_mode_damping_1"],
)
for damping_g in cfg["feedback_damping_1"]:
    low, high = dyn.stable_gain_range(inertia, corner, damping_g)
    _, high_mode = dyn.stable_gain_range(inertia, corner, damping_g, mode=mode)
    peak, peak_approx = dyn.peak_error(inertia, 100 * low, corner, damping_g)
    feedback_rows.append(
        {
            "g": damping_g,
            "w1": math.inf,
            "w2": math.inf,
            "a_min": low,
            "a_max": high,
            "f7": dyn.lower_gain_bound(inertia, corner, damping_g),
            "f15": math.inf,
            "a_max_mode": high_mode,
            "f11": dyn.modal_gain_bound(mode),
            "peak_ratio": peak / peak_approx,
        }
    )
    for w1, w2 in cfg["feedback_rolloffs_rad_per_s"]:
        low, high = dyn.stable_gain_range(inertia, corner, damping_g, (w1, w2))
        _, high_mode = dyn.stable_gain_range(inertia, corner, damping_g, (w1, w2), mode=mode)
        feedback_rows.append(
            {
                "g": damping_g,
                "w1": w1,
                "w2": w2,
                "a_min": low,
                "a_max": high,
                "f7": dyn.lower_gain_bound(inertia, corner, damping_g),
                "f15": dyn.upper_gain_bound(inertia, (w1, w2)),
                "a_max_mode": high_mode,
                "f11": dyn.modal_gain_bound(mode),
                "peak_ratio": math.nan,
            }
        )
feedback = pd.DataFrame(feedback_rows)
loop_exact, loop_approx = dyn.loop_gain_peak(
    inertia, dyn.modal_gain_bound(mode), corner, cfg["feedback_damping_1"][0], mode
)
bare = feedback[~np.isfinite(feedback.w1)]
finding(
    "pointing-feedback-mode",
    "App. F, Eqs F-8 to F-13: integral feedback with a structural mode",
    "Gain stability against every structural mode needs A < I_i g_i w_i (Eq F-11), hence "
    "I w0/g < A < I_i g_i w_i (Eq F-12), which can only be met if Eq F-13 holds.",
    "Eq F-10 gives the loop-gain peak correctly, but keeping it below one is sufficient, not "
    "necessary: with the impedance of Eq F-8 (sensor and actuator collocated, positive "
    "modal residue) the feedback, rate-like near w_i, damps the mode. Without roll-off the "
    "roots stay stable for every gain above Eq F-7; the mode limits the gain only through "
    "the phase lag of the roll-off, and then far above I_i g_i w_i.",
    f"Mode I_i = {mode[0]:g}, w_i = {mode[1]:g}, g_i = {mode[2]:g}: F-11 bound "
    f"{dyn.modal_gain_bound(mode):.4g}; |F Z| at w_i for that gain {loop_exact:.4f} "
    f"(Eq F-10: {loop_approx:.4f}); largest stable gain without roll-off "
    + ", ".join(f"{a:.4g} (g = {g:g})" for g, a in zip(bare.g, bare.a_max_mode, strict=True))
    + "; with roll-off: "
    + "; ".join(
        f"g {r.g:g}, w1 {r.w1:g}, w2 {r.w2:g}: {r.a_max_mode:.4g} (rigid only {r.a_max:.4g})"
        for r in feedback[np.isfinite(feedback.w1)].itertuples()
    )
    + ".",
)
simple = dyn.simple_forms_unstable(inertia, corner, corner)
rolled = feedback[np.isfinite(feedback.w1)]
finding(
    "pointing-feedback",
    "App. F, Eqs F-7 and F-15: gains that keep integral feedback stable",
    "I w0/g < A < I (w1 + w2) when w0^2 << w1 w2.",
    "The roots of the characteristic polynomial confirm F-7 exactly (Hurwitz condition of "
    "the cubic) and F-3's forms are unstable; F-15's bounds are approximate: the true "
    "lower bound rises and the upper bound falls as the roll-off approaches w0.",
    "Exact / approximate bounds: "
    + "; ".join(
        f"g {r.g:g}, w1 {r.w1:g}, w2 {r.w2:g}: A_min {r.a_min:.4g} ({r.f7:.4g}), "
        f"A_max {r.a_max:.4g} ({r.f15:.4g})"
        for r in rolled.itertuples()
    )
    + f"; A/p stable: {simple[0]}, A(p + p0)/p stable: {simple[1]}.",
)


write_csv(feedback, out.feedback)
write_table(
    feedback[["g", "w1", "w2", "a_min", "f7", "a_max", "f15", "a_max_mode", "f11"]],
    out.feedback_tex,
    caption=f"Stable gains of integral feedback ($I$ = {inertia:g}, $\\omega_0$ = "
    f"{corner:g}) from the roots of Eq F-2, beside Eqs F-7 and F-15; the last two columns add "
    f"one structural mode ($I_i$ = {mode[0]:g}, $\\omega_i$ = {mode[1]:g}, $g_i$ = "
    f"{mode[2]:g}) and compare the largest stable gain with Eq F-11.",
    label="tab:pointing-feedback",
    headers={
        "g": "$g$",
        "w1": r"$\omega_1$",
        "w2": r"$\omega_2$",
        "a_min": "$A_{min}$",
        "f7": "F-7",
        "a_max": "$A_{max}$",
        "f15": "F-15",
        "a_max_mode": "$A_{max}$, mode",
        "f11": "F-11",
    },
    formats={
        "g": "{:g}",
        "w1": "{:g}",
        "w2": "{:g}",
        "a_min": "{:.4g}",
        "f7": "{:.4g}",
        "a_max": "{:.4g}",
        "f15": "{:.4g}",
        "a_max_mode": "{:.4g}",
        "f11": "{:.4g}",
    },
)
write_ledger(ledger, out.ledger)
