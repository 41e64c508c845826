"""Appendix A of seed 000: displacement error of a beam with an imperfect bending stiffness.

Thin adapter: reads the config block and the published-values file, calls lss.imperfection
(numerical exact solves) and lss.imperfection_symbolic (closed forms, printed forms), writes
tables, figures, the scorecard rows and the ledger through pipeline.
"""

import numpy as np
import pandas as pd
import sympy as sp

from lss import imperfection as imp
from lss import imperfection_symbolic as sym
from pipeline import figures, io, latex, scoring

SS, CL = "simply_supported", "clamped"
LABEL = {SS: "simply supported", CL: "clamped"}
# The two mechanically posed sets of step conditions compared for both supports; the thesis's
# printed clamped condition (Eq A.12f, continuity "a12f") is solved for the clamped beam alone.
COMPARED = ("beam", "thesis")
# Readings of "the maximum displacement error" searched for the sinusoid's peak (Figs A-7 to
# A-10), keys of lss.imperfection.sine_peak_search; eps = w0 - w, so the thesis's Eq A.21 sign
# (eps = delta w1 = w - w0) has its signed maximum where eps has its minimum.
PEAK_READINGS = {
    "first_order_abs": "largest |eps|, first order (the thesis's method)",
    "first_order_min": "largest signed delta w1 = w - w0 (Eq A.21's sign), first order",
    "first_order_max": "largest signed w0 - w, first order",
    "exact_abs": "largest |eps| of the exact solution",
}
AT_CENTRE = 5e-3  # |x/L - 1| below which a peak rounds to the printed x/L = 1.00


def step_normalised(support, delta, alpha, continuity, x):
    """eps * 24 (1 + delta) / delta: the normalisation of the thesis's figures."""
    return imp.solve_step(support, delta, alpha, continuity).error(x) * 24 * (1 + delta) / delta


def printed_clamped_profile(alpha, x):
    outer, inner = sym.printed_clamped_step()
    f_out = sp.lambdify(sym.X, outer.subs(sym.ALPHA, alpha), "numpy")
    f_in = sp.lambdify(sym.X, inner.subs(sym.ALPHA, alpha), "numpy")
    return np.where(x < 1 - alpha, f_out(x) + 0 * x, f_in(x) + 0 * x)


def main(published_path, out, cfg):
    delta = float(cfg["delta_1"])
    alphas = [float(a) for a in cfg["figure_alphas_1"]]
    waves = [int(n) for n in cfg["sine_half_waves"]]
    x = np.linspace(0.0, 1.0, int(cfg["profile_points"]))
    grid = int(cfg["alpha_grid_points"])
    ratio = delta / (1 + delta)

    # --- step: worst case over alpha, both supports and both sets of continuity conditions
    worst = {(s, c): imp.worst_step(s, delta, c, grid) for s in imp.SUPPORTS for c in COMPARED}
    # Eq A.15 the thesis's way: the clamped step solved with Eq A.12f's B1 = B2, worst over alpha
    worst[(CL, "a12f")] = imp.worst_step(CL, delta, "a12f", grid)
    a12f_centre = sym.normalized_centre_error(CL, "a12f")
    a12f_crit = [
        r for r in sp.solve(sp.diff(a12f_centre, sym.ALPHA), sym.ALPHA) if r.is_real and 0 < r < 1
    ]
    a12f_alpha_exact = max(a12f_crit, key=lambda r: a12f_centre.subs(sym.ALPHA, r))
    a12f_peak_exact = a12f_centre.subs(sym.ALPHA, a12f_alpha_exact)
    w0_centre = {s: float(imp.uniform_deflection(s, 1.0)) for s in imp.SUPPORTS}

    # printed Eq A.14b at x = L, maximised over alpha: where the thesis's 152/125 comes from
    printed_centre = sym.printed_clamped_step()[1].subs(sym.X, 1)
    crit = [
        r
        for r in sp.solve(sp.diff(printed_centre, sym.ALPHA), sym.ALPHA)
        if r.is_real and 0 < r < 1
    ]
    printed_alpha = float(max(crit, key=lambda r: printed_centre.subs(sym.ALPHA, r)))
    printed_peak = float(printed_centre.subs(sym.ALPHA, printed_alpha))
    printed_res = sym.printed_step_residuals(CL, printed_alpha)
    printed_ss_res = sym.printed_step_residuals(SS, printed_alpha)
    ss_thesis_outer, ss_thesis_inner = sym.step_errors(SS, "thesis")
    ss_printed_outer, ss_printed_inner = sym.printed_simply_supported_step()
    norm = 24 * (1 + sym.DELTA) / sym.DELTA
    # rational functions in x, alpha, delta: cancel() decides identity, simplify() is not needed
    ss_printed_gap = sp.cancel(ss_thesis_inner * norm - ss_printed_inner) == 0 and (
        sp.cancel(ss_thesis_outer * norm - ss_printed_outer) == 0
    )
    cl_thesis_outer = sp.expand(sp.cancel(sym.step_errors(CL, "thesis")[0] * norm))
    cl_printed_outer = sp.expand(sym.printed_clamped_step()[0])

    # alpha sweep of the centre error and the largest error
    sweep_alpha = np.linspace(0.0, 1.0, 41)
    sweep = {"alpha": sweep_alpha}
    for s in imp.SUPPORTS:
        for c in COMPARED:
            sweep[f"{s}_{c}"] = [
                imp.max_error_coefficient(s, delta, a, continuity=c) / (w0_centre[s] * ratio)
                for a in sweep_alpha
            ]
    sweep[f"{CL}_a12f"] = [
        imp.max_error_coefficient(CL, delta, a, continuity="a12f") / (w0_centre[CL] * ratio)
        for a in sweep_alpha
    ]
    f_printed = sp.lambdify(sym.ALPHA, printed_centre, "numpy")
    sweep["clamped_printed_A14b"] = f_printed(sweep_alpha) + 0 * sweep_alpha
    sweep = pd.DataFrame(sweep)
    io.write_csv(sweep, out.alpha_sweep)

    # the effect of the thesis's continuity conditions, across alpha
    diff = {s: np.max(np.abs(sweep[f"{s}_thesis"] - sweep[f"{s}_beam"])) for s in imp.SUPPORTS}
    diff_at = {
        s: float(sweep_alpha[np.argmax(np.abs(sweep[f"{s}_thesis"] - sweep[f"{s}_beam"]))])
        for s in imp.SUPPORTS
    }

    # table of normalised largest errors at the figure alphas
    rows = []
    for a in alphas:
        row = {"alpha": a}
        for s in imp.SUPPORTS:
            for c in COMPARED:
                peak = imp.step_error_maximum(imp.solve_step(s, delta, a, c))
                row[f"{s}_{c}"] = peak.magnitude / (w0_centre[s] * ratio)
                row[f"{s}_{c}_x"] = peak.x_over_l
        row["clamped_printed"] = float(f_printed(a))
        rows.append(row)
    step_table = pd.DataFrame(rows)
    io.write_csv(step_table, out.step_table_csv)
    latex.write_table(
        step_table,
        out.step_table_tex,
        columns=[
            "alpha",
            f"{SS}_beam",
            f"{SS}_thesis",
            f"{CL}_beam",
            f"{CL}_thesis",
            "clamped_printed",
        ],
        headers={
            "alpha": r"$\alpha$",
            f"{SS}_beam": "s.s., beam",
            f"{SS}_thesis": "s.s., Eq 2.3",
            f"{CL}_beam": "clamped, beam",
            f"{CL}_thesis": "clamped, Eq 2.3",
            "clamped_printed": "clamped, Eq A.14b",
        },
        formats={"alpha": "{:.2f}"} | {k: "{:.4f}" for k in step_table.columns if k != "alpha"},
        caption=(
            r"Largest displacement error of the step-imperfect beam in units of "
            r"$w_0(L)\,\delta/(1+\delta)$, at $\delta=" + latex.fmt(delta, 3) + r"$: "
            r"beam-theory continuity (moment and shear continuous), the thesis's Eqs 2.3a--d "
            r"($w''$, $w'''$ continuous), and the thesis's printed Eq A.14b at $x=L$."
        ),
        label="tab:imperfection-step",
    )

    # jumps of moment and shear that the thesis's conditions put at the step (figure alphas)
    jumps = {
        (s, a): imp.solve_step(s, delta, a, "thesis").interface_jumps()
        for s in imp.SUPPORTS
        for a in alphas
    }
    beam_jumps = max(
        abs(v)
        for s in imp.SUPPORTS
        for a in alphas
        for v in imp.solve_step(s, delta, a, "beam").interface_jumps().values()
    )

    # --- sinusoid: first order (the thesis's method) and exact
    sine_rows = []
    for n in waves:
        first = imp.sine_error_maximum(CL, None, n, int(cfg["profile_points"]))
        first_centre = float(imp.sine_first_order_error(CL, n, np.array([1.0]))[0])
        exact = imp.sine_error_maximum(CL, delta, n, int(cfg["profile_points"]))
        symbolic_centre = -float(sym.sine_first_order_deflection().subs({sym.N: n, sym.X: 1}))
        printed_centre_n = -float(sym.printed_sine_first_order().subs({sym.N: n, sym.X: 1}))
        # where the peak lies under each reading of "the maximum displacement error"
        peaks = imp.sine_peak_search(CL, delta, n, int(cfg["profile_points"]))
        sine_rows.append(
            {
                "n": n,
                "first_order_max": first.magnitude,
                "first_order_x": first.x_over_l,
                "first_order_centre": first_centre,
                "symbolic_centre": symbolic_centre,
                "printed_A20_centre": printed_centre_n,
                "exact_max_per_delta": exact.magnitude / delta,
                "exact_x": exact.x_over_l,
                "exact_over_first": exact.magnitude / delta / first.magnitude,
                **{f"x_{reading}": peaks[reading].x_over_l for reading in PEAK_READINGS},
            }
        )
    sine = pd.DataFrame(sine_rows)
    io.write_csv(sine, out.sine_table_csv)
    latex.write_table(
        sine,
        out.sine_table_tex,
        columns=[
            "n",
            "first_order_max",
            "first_order_x",
            "first_order_centre",
            "exact_max_per_delta",
            "exact_x",
        ],
        headers={
            "n": "$n$",
            "first_order_max": r"$\max|\epsilon|/\delta$, 1st order",
            "first_order_x": "at $x/L$",
            "first_order_centre": r"$\epsilon(L)/\delta$, 1st order",
            "exact_max_per_delta": r"$\max|\epsilon|/\delta$, exact",
            "exact_x": "at $x/L$",
        },
        formats={"n": "{:.0f}", "first_order_x": "{:.3f}", "exact_x": "{:.3f}"}
        | {k: "{:.5f}" for k in ("first_order_max", "first_order_centre", "exact_max_per_delta")},
        caption=(
            r"Clamped beam with $EI=E_0I_0(1+\delta\sin(n\pi x/2L))$: largest displacement error "
            r"in units of $\delta\,Q_0L^4/(E_0I_0)$, from the first-order perturbation "
            r"(Eqs A.17--A.21) and from the exact solution at $\delta="
            + latex.fmt(delta, 3)
            + r"$; "
            r"the signed first-order error at the centre for comparison."
        ),
        label="tab:imperfection-sine",
    )
    # Eq A.22 is the largest first-order error over the half-wave counts (n = 1 in the thesis).
    n1 = sine.loc[sine["first_order_max"].idxmax()]
    first_over_exact_pct = 100 * (
        float(n1["first_order_max"]) / float(n1["exact_max_per_delta"]) - 1
    )

    # exact vs first order across delta (n = first configured half-wave count)
    n_sweep = waves[0]
    first_n = imp.sine_error_maximum(CL, None, n_sweep, int(cfg["profile_points"])).magnitude
    dsweep = []
    for d in cfg["delta_sweep_1"]:
        exact = imp.sine_error_maximum(CL, float(d), n_sweep, int(cfg["profile_points"])).magnitude
        dsweep.append(
            {
                "delta": float(d),
                "n": n_sweep,
                "exact_max_per_delta": exact / float(d),
                "first_order_max_per_delta": first_n,
                "first_order_rel_error": first_n / (exact / float(d)) - 1,
                "step_clamped_per_delta": imp.max_error_coefficient(CL, float(d)) / float(d),
            }
        )
    dsweep = pd.DataFrame(dsweep)
    io.write_csv(dsweep, out.delta_sweep)

    # --- beyond the source: worst stiffness distribution of amplitude delta (centre error)
    worst_dist = {
        (sup, values): imp.worst_distribution(sup, delta, values)
        for sup in imp.SUPPORTS
        for values in ((0, 1), (-1, 1))
    }
    dist_rows = []
    for (sup, values), r in worst_dist.items():
        step_err = worst[(sup, "beam")].error
        dist_rows.append(
            {
                "support": LABEL[sup],
                "imperfection": "stiffer only" if values == (0, 1) else "either sign",
                "bands": ", ".join(f"{a:.3f}-{b:.3f}" for a, b in r.bands) or "none",
                "error_over_w0": abs(r.error) / w0_centre[sup],
                "over_step": abs(r.error) / step_err,
                "first_order_over_w0": abs(r.first_order) / w0_centre[sup],
                "k_stiffening_law": abs(r.error) / ratio,
                "k_tolerance_law": abs(r.error) / (delta / (1 - delta)),
            }
        )
    dist = pd.DataFrame(dist_rows)
    io.write_csv(dist, out.distribution_csv)
    latex.write_table(
        dist,
        out.distribution_tex,
        columns=["support", "imperfection", "bands", "error_over_w0", "over_step"],
        headers={
            "support": "ends",
            "imperfection": r"$\Delta EI$",
            "bands": r"$EI=E_0I_0(1+\delta)$ on $x/L$",
            "error_over_w0": r"$\max|\epsilon(L)|/w_0(L)$",
            "over_step": "/ full-width step",
        },
        formats={"error_over_w0": "{:.5f}", "over_step": "{:.5f}"},
        caption=(
            r"Worst stiffness distribution of amplitude $\delta=" + latex.fmt(delta, 3) + r"$ "
            r"for the centre error, symmetric about the centre (half-beam bands where "
            r"$EI=E_0I_0(1+\delta)$; elsewhere $E_0I_0$ or $E_0I_0(1-\delta)$), found by a "
            r"bang-bang iteration on the sign of $M_Q m$; compared with the full-width step."
        ),
        label="tab:imperfection-distribution",
    )

    # --- figures
    colors = ["C0", "C1", "C2", "C3"]
    fig, ax = figures.new()
    for a, col in zip(alphas, colors, strict=True):
        ax.plot(
            x,
            step_normalised(SS, delta, a, "beam", x),
            color=col,
            label=rf"$\alpha={a:g}$, beam theory",
        )
        ax.plot(
            x,
            step_normalised(SS, delta, a, "thesis", x),
            color=col,
            ls="--",
            label=rf"$\alpha={a:g}$, Eqs 2.3",
        )
        ax.plot(
            [1 - a], step_normalised(SS, delta, a, "beam", np.array([1 - a])), "o", color=col, ms=4
        )
    ax.set_xlabel("$x/L$")
    ax.set_ylabel(r"$\epsilon\,24E_0I_0(1+\delta)/(Q_0L^4\delta)$")
    ax.set_title(rf"Simply supported beam, central step in EI, $\delta={delta:g}$")
    ax.legend(fontsize=7, ncol=2)
    figures.save(fig, out.fig_a01)

    for a, path in zip(alphas, [out.fig_a02, out.fig_a03, out.fig_a04, out.fig_a05], strict=True):
        fig, ax = figures.new()
        ax.plot(
            x,
            step_normalised(CL, delta, a, "beam", x),
            label="beam theory (moment, shear continuous)",
        )
        ax.plot(
            x,
            step_normalised(CL, delta, a, "thesis", x),
            ls="--",
            label=r"Eqs 2.3 ($w''$, $w'''$ continuous)",
        )
        ax.plot(x, printed_clamped_profile(a, x), ls=":", color="k", label="printed Eqs A.14a-b")
        ax.axvline(1 - a, color="0.6", lw=0.8)
        ax.set_xlabel("$x/L$")
        ax.set_ylabel(r"$\epsilon\,24E_0I_0(1+\delta)/(Q_0L^4\delta)$")
        ax.set_title(
            rf"Clamped beam, central step of half-width $\alpha={a:g}$, $\delta={delta:g}$"
        )
        ax.legend(fontsize=8)
        figures.save(fig, path)

    fig, ax = figures.new()
    xx = np.linspace(0.0, 2.0, 801)
    for a in alphas:
        # full beam 0..2L: the half-beam stiffness mirrored about the centre
        half = imp.step_stiffness(1.0, delta, a, 1.0)
        ax.plot(xx / 2, half(np.minimum(xx, 2.0 - xx)), label=rf"$\alpha={a:g}$")
    ax.set_xlabel("$x/2L$")
    ax.set_ylabel(r"$EI/E_0I_0$")
    ax.set_title(rf"Central step in EI: amplitude $\delta={delta:g}$, width $2\alpha L$")
    ax.legend(fontsize=8)
    figures.save(fig, out.fig_2_1)

    fig, ax = figures.new()
    for n in waves:
        ax.plot(xx / 2, imp.sine_stiffness(1.0, delta, n, 1.0)(xx), label=f"$n={n}$")
    ax.set_xlabel("$x/2L$")
    ax.set_ylabel(r"$EI/E_0I_0$")
    ax.set_title(rf"Sinusoidal imperfection in EI, $\delta={delta:g}$")
    ax.legend(fontsize=8)
    figures.save(fig, out.fig_a06)

    for n, path in zip(waves, [out.fig_a07, out.fig_a08, out.fig_a09, out.fig_a10], strict=True):
        fig, ax = figures.new()
        ax.plot(x, imp.sine_first_order_error(CL, n, x), label="first order (Eq A.21)")
        ax.plot(
            x, imp.sine_error(CL, delta, n, x) / delta, ls="--", label=rf"exact, $\delta={delta:g}$"
        )
        ax.set_xlabel("$x/L$")
        ax.set_ylabel(r"$\epsilon\,E_0I_0/(Q_0L^4\delta)$")
        ax.set_title(f"Clamped beam, sinusoidal imperfection in EI, $n={n}$")
        ax.legend(fontsize=8)
        figures.save(fig, path)

    fig, ax = figures.new()
    for s, col in ((SS, "C0"), (CL, "C1")):
        ax.plot(sweep_alpha, sweep[f"{s}_beam"], color=col, label=f"{LABEL[s]}, beam theory")
        ax.plot(sweep_alpha, sweep[f"{s}_thesis"], color=col, ls="--", label=f"{LABEL[s]}, Eqs 2.3")
    ax.plot(
        sweep_alpha,
        sweep["clamped_printed_A14b"],
        color="k",
        ls=":",
        label="clamped, printed Eq A.14b at $x=L$",
    )
    ax.set_xlabel(r"step half-width $\alpha$")
    ax.set_ylabel(r"$\max|\epsilon|\,/\,(w_0(L)\,\delta/(1+\delta))$")
    ax.set_title(rf"Largest error against step width, $\delta={delta:g}$")
    ax.legend(fontsize=8)
    figures.save(fig, out.fig_alpha_sweep)

    fig, ax = figures.new()
    ax.plot(
        dsweep["delta"], dsweep["exact_max_per_delta"], "o-", label=f"exact, sinusoid $n={n_sweep}$"
    )
    ax.plot(
        dsweep["delta"], dsweep["first_order_max_per_delta"], "--", label="first order (Eq A.22)"
    )
    ax.plot(
        dsweep["delta"], dsweep["step_clamped_per_delta"], "s-", label=r"step, $\alpha=1$ (exact)"
    )
    ax.set_xlabel(r"$\delta$")
    ax.set_ylabel(r"$\max|\epsilon|\,E_0I_0/(Q_0L^4\delta)$")
    ax.set_title("Clamped beam: exact against first-order error")
    ax.legend(fontsize=8)
    figures.save(fig, out.fig_sine_delta)

    # --- scorecard rows
    ss_beam, cl_beam = worst[(SS, "beam")], worst[(CL, "beam")]
    cl_thesis = worst[(CL, "thesis")]
    cl_a12f = worst[(CL, "a12f")]
    by_n = {int(r["n"]): r for r in sine_rows}
    largest_n = int(sine.loc[sine["first_order_max"].idxmax(), "n"])
    x_at = {n: by_n[n]["first_order_x"] for n in waves}
    centre_by_reading = {
        reading: [n for n in waves if abs(by_n[n][f"x_{reading}"] - 1.0) <= AT_CENTRE]
        for reading in PEAK_READINGS
    }
    any_reading = any(set(ns) == set(waves) for ns in centre_by_reading.values())
    ss_poly, cl_poly = imp.uniform_coefficients(SS), imp.uniform_coefficients(CL)
    uniform_rows = [
        ("imperfection_a03c_A", 6 * ss_poly[3], "A = 6 x (coefficient of x^3)"),
        ("imperfection_a03d_C", ss_poly[1], "C = coefficient of x"),
        ("imperfection_a04_x4", 24 * ss_poly[4], "24 x coefficient of (x/L)^4"),
        ("imperfection_a04_x3", 24 * ss_poly[3], "24 x coefficient of (x/L)^3"),
        ("imperfection_a04_x1", 24 * ss_poly[1], "24 x coefficient of x/L"),
        ("imperfection_a10_x4", 24 * cl_poly[4], "24 x coefficient of (x/L)^4"),
        ("imperfection_a10_x3", 24 * cl_poly[3], "24 x coefficient of (x/L)^3"),
        ("imperfection_a10_x2", 24 * cl_poly[2], "24 x coefficient of (x/L)^2"),
    ]
    reproduced = [
        {"id": rid, "reproduced": value, "note": f"exact solve, uniform EI: {note}"}
        for rid, value, note in uniform_rows
    ] + [
        {
            "id": "imperfection_a05_w0_ss_centre",
            "reproduced": w0_centre[SS],
            "note": "exact solve, uniform EI",
        },
        {
            "id": "imperfection_a11_w0_clamped_centre",
            "reproduced": w0_centre[CL],
            "note": "exact solve, uniform EI",
        },
        {
            "id": "imperfection_eq24_factor",
            "reproduced": ss_beam.error / ratio,
            "note": f"worst step over alpha, beam theory, delta={delta:g}",
        },
        {
            "id": "imperfection_eq24_alpha",
            "reproduced": ss_beam.alpha,
            "note": "beam theory; Eqs 2.3 give the same",
        },
        {"id": "imperfection_eq24_x", "reproduced": ss_beam.x_over_l, "note": "beam theory"},
        {
            "id": "imperfection_a09_factor",
            "reproduced": ss_beam.error / ratio,
            "note": f"worst step over alpha, beam theory, delta={delta:g}",
        },
        {
            "id": "imperfection_a09_alpha",
            "reproduced": ss_beam.alpha,
            "note": "beam theory; Eqs 2.3 give the same",
        },
        {
            "id": "imperfection_a15_factor",
            "reproduced": cl_a12f.error / ratio / w0_centre[CL],
            "ledger": "imperfection-a15-clamped-step",
            "note": "worst step over alpha solved with Eq A.12f's B1 = B2 (the thesis's "
            f"procedure); beam theory gives {cl_beam.error / ratio / w0_centre[CL]:.6g}",
        },
        {
            "id": "imperfection_a15_alpha",
            "reproduced": cl_a12f.alpha,
            "ledger": "imperfection-a15-clamped-step",
            "note": "worst step over alpha with Eq A.12f's B1 = B2; beam theory gives "
            f"{cl_beam.alpha:.6g}",
        },
        {
            "id": "imperfection_a15_x",
            "reproduced": cl_a12f.x_over_l,
            "note": f"with Eq A.12f's B1 = B2; beam theory gives {cl_beam.x_over_l:.6g}",
        },
        {
            "id": "imperfection_a22_coefficient",
            "reproduced": float(n1["first_order_max"]),
            "note": f"first order as in the thesis; exact at delta={delta:g}: "
            f"{float(n1['exact_max_per_delta']):.5g}",
        },
        {
            "id": "imperfection_a22_ratio",
            "reproduced": float(n1["first_order_max"]) / w0_centre[CL],
            "note": "first order as in the thesis",
        },
        {
            "id": "imperfection_a22_n",
            "reproduced": largest_n,
            "note": f"largest first-order max |eps| among n = {waves}",
        },
    ]
    for n in waves:
        if n in x_at:
            # named only if no reading of the error puts every peak at x = L as the text says
            off_centre = abs(x_at[n] - 1.0) > AT_CENTRE
            ledger = "imperfection-sine-peak-location" if off_centre and not any_reading else ""
            # what it predicts: the peak stays inside the half-span, where the readings that
            # put it off the centre put it (the thesis's first-order |eps| among them)
            inner = [
                by_n[n][f"x_{reading}"]
                for reading in PEAK_READINGS
                if abs(by_n[n][f"x_{reading}"] - 1.0) > AT_CENTRE
            ]
            prediction = scoring.span_prediction(1.0, [*inner, x_at[n]]) if ledger else ""
            reproduced.append(
                {
                    "id": f"imperfection_a22_x_n{n}",
                    "reproduced": x_at[n],
                    "ledger": ledger,
                    "prediction": prediction,
                    "note": "first order, largest |eps| over the half-beam",
                }
            )
    # Rows only for the values the source prints (the configured n may differ from its four).
    published_rows = scoring.read_published(published_path)
    printed_ids = set(published_rows["id"])
    # The source's numbers as transcribed, for quoting them in the ledger (never for computing).
    printed = published_rows.set_index("id")["published"].to_dict()
    scoring.write_reproduced([r for r in reproduced if r["id"] in printed_ids], out.reproduced)

    # --- ledger
    a_show = alphas[1]

    def norm_max(s, c, a):
        return imp.max_error_coefficient(s, delta, a, continuity=c) / (w0_centre[s] * ratio)

    show = {f"{s}_{c}": norm_max(s, c, a_show) for s in imp.SUPPORTS for c in COMPARED}
    clamped_local_peak = norm_max(CL, "beam", 0.5)
    j_ss, j_cl = jumps[(SS, a_show)], jumps[(CL, a_show)]
    inner_x = [n for n in waves if abs(x_at[n] - 1.0) > AT_CENTRE]
    ss_w, ss_t = worst[(SS, "beam")], worst[(SS, "thesis")]
    cl_w, cl_t = worst[(CL, "beam")], worst[(CL, "thesis")]
    centre_n = [n for n in waves if n not in inner_x]
    opposite_n = [
        r["n"] for r in sine_rows if r["first_order_centre"] * float(n1["first_order_centre"]) < 0
    ]
    continuity_evidence = " ".join(
        [
            f"At delta = {delta:g}, alpha = {a_show:g} the thesis's conditions leave a moment",
            f"jump of {j_ss['moment']:.5g} Q0 L^2 and a shear jump of {j_ss['shear']:.5g} Q0 L",
            f"(simply supported), {j_cl['moment']:.5g} Q0 L^2 and {j_cl['shear']:.5g} Q0 L",
            f"(clamped); beam-theory jumps vanish {io.agreement(beam_jumps, 1.0)}.",
            f"Largest error in units of w0(L) delta/(1+delta) at alpha = {a_show:g}:",
            f"simply supported {show[SS + '_beam']:.4f} (beam) vs {show[SS + '_thesis']:.4f}",
            f"(Eqs 2.3), clamped {show[CL + '_beam']:.4f} vs {show[CL + '_thesis']:.4f};",
            f"largest difference over alpha {diff[SS]:.4f} (s.s., alpha = {diff_at[SS]:g})",
            f"and {diff[CL]:.4f} (clamped, alpha = {diff_at[CL]:g}).",
            "Worst case over alpha (coefficient of Q0 L^4 delta/(E0 I0 (1+delta))), beam vs",
            f"Eqs 2.3: s.s. {ss_w.error / ratio:.9f} vs {ss_t.error / ratio:.9f} at alpha",
            f"{ss_w.alpha:g}/{ss_t.alpha:g}; clamped {cl_w.error / ratio:.9f} vs",
            f"{cl_t.error / ratio:.9f} at alpha {cl_w.alpha:g}/{cl_t.alpha:g}.",
            "The printed Eqs A.8a-b equal the symbolic solve under Eqs 2.3 identically:",
            f"{ss_printed_gap}.",
        ]
    )
    cl_bad = sym.printed_constants_that_differ(CL)
    a12f = sym.step_constants(CL, "a12f")
    printed_cl = sym.printed_step_constants(CL)
    a12f_reproduces_print = all(sp.cancel(a12f[k] - printed_cl[k]) == 0 for k in sym.CONSTANT_NAMES)
    ss_bad = sym.printed_constants_that_differ(SS)

    def constants_text(bad):
        return "; ".join(
            f"{name}: solved {sp.sstr(got)}, printed {sp.sstr(printed)}"
            for name, (got, printed) in bad.items()
        )

    a15_evidence = " ".join(
        [
            "Constants of Eqs A.12 that differ from the solve under Eqs 2.3 (units Q0 L^k/(E0 I0)):",
            constants_text(cl_bad) + ".",
            "Solving with B1 = B2 (Eq A.12f) in place of w'' continuity reproduces all eight",
            f"printed constants of Eqs A.12: {a12f_reproduces_print}. With that condition the",
            f"normalised centre error is {sp.sstr(a12f_centre)}, largest at alpha =",
            f"{sp.sstr(a12f_alpha_exact)} with {sp.sstr(a12f_peak_exact)} (symbolic); the",
            f"numerical worst-step search gives alpha = {cl_a12f.alpha:.10g} and",
            f"{cl_a12f.error / ratio / w0_centre[CL]:.10g} at x/L = {cl_a12f.x_over_l:.6g};",
            "it leaves a moment jump of",
            f"{imp.solve_step(CL, delta, cl_a12f.alpha, 'a12f').interface_jumps()['moment']:.5g}",
            "Q0 L^2 at the step.",
            f"Exact worst step, clamped, delta = {delta:g}: alpha = {cl_w.alpha:g},",
            f"x/L = {cl_w.x_over_l:g}, max eps / (w0(L) delta/(1+delta)) =",
            f"{cl_w.error / ratio / w0_centre[CL]:.9f} (beam theory) and",
            f"{cl_t.error / ratio / w0_centre[CL]:.9f} at alpha = {cl_t.alpha:g} (Eqs 2.3).",
            "Under Eqs 2.3 the normalised centre error is",
            f"{sp.sstr(sym.normalized_centre_error(CL, 'thesis'))}; the symbolic outer error is",
            f"{sp.sstr(cl_thesis_outer)} against the printed A.14a {sp.sstr(cl_printed_outer)}.",
            f"Printed A.14 at alpha = {printed_alpha:g}: jump of eps'' at the step",
            f"{printed_res['curvature']:.5g} (normalised; zero required), jumps of eps, eps',",
            "eps''' vanish",
            io.agreement(max(abs(printed_res[k]) for k in ("w", "slope", "third")), 1.0) + ";",
            "the printed s.s. A.8's eps'' jump vanishes",
            io.agreement(printed_ss_res["curvature"], 1.0) + ".",
            f"Printed A.14b at x = L is maximal at alpha = {printed_alpha:.6g} with value",
            f"{printed_peak:.6g}. The beam-theory clamped error has a local maximum",
            f"{clamped_local_peak:.4f} near alpha = 0.5 (the centre deflection grows where the",
            "moments of the load and of a unit centre load have opposite signs).",
        ]
    )
    ledger = [
        {
            "id": "imperfection-continuity",
            "topic": "Continuity conditions at the stiffness step (Eqs 2.3a-d, A.6e-f, A.12e-f)",
            "source_says": "Both beam parts must have the same displacement and first three "
            "derivatives (w, w', w'', w''') at x = L(1 - alpha).",
            "finding": "Beam theory makes w, w', the moment EI w'' and the shear (EI w'')' "
            "continuous; with EI jumping by delta the thesis's conditions apply a couple and a "
            "point force at the step that no load provides. They change the error of a partial "
            f"step, but not the worst case (alpha = {ss_w.alpha:g} and {cl_w.alpha:g}: no "
            "interface), so Eqs 2.4/A.9 and the sizing built on them stand.",
            "evidence": continuity_evidence,
        },
        {
            "id": "imperfection-a15-clamped-step",
            "topic": f"Clamped beam with a step: Eq A.15 ({printed['imperfection_a15_factor']} "
            f"at alpha = {printed['imperfection_a15_alpha']})",
            "source_says": "The error of the clamped step beam is largest for alpha = "
            f"{printed['imperfection_a15_alpha']}, max eps = {printed['imperfection_a15_factor']} "
            "(152/125) delta/(1+delta) w0(L).",
            "finding": "Eq A.15 is the worst step of the clamped beam solved with the printed "
            "Eq A.12f, B1 = B2, in place of w'' continuity: so solved (numerically, worst "
            f"over alpha and x) the largest error is at alpha = {cl_a12f.alpha:.6g}, "
            f"x/L = {cl_a12f.x_over_l:.6g} and equals "
            f"{cl_a12f.error / ratio / w0_centre[CL]:.6g} delta/(1+delta) w0(L), the printed "
            "numbers. B1 = B2 drops the jump of the x^2/(2 EI) + A x terms of w'' at the step, "
            f"and {', '.join(cl_bad)} follow from it wrong (w'' then jumps at the step). Solved "
            "exactly (beam theory, or the thesis's Eqs 2.3), the largest error of the clamped "
            f"beam is at alpha = {cl_w.alpha:g} and equals "
            f"{cl_w.error / ratio / w0_centre[CL]:.6g} delta/(1+delta) w0(L): Eq A.15 "
            "overstates the clamped sensitivity by "
            f"{100 * (cl_a12f.error / cl_w.error - 1):.3g} % (conservative for sizing).",
            "evidence": a15_evidence,
        },
        {
            "id": "imperfection-a06h-constant",
            "topic": "Simply supported step: the constant D2 of Eq A.6h",
            "source_says": "D2 = -Q0 L^4 (1 - alpha)^4 / (24 E0 I0 (1 + delta)).",
            "finding": "A factor delta is missing: solved under the thesis's own conditions, "
            "D2 carries delta, as the printed solution Eq A.7b and the errors Eq A.8b do. A "
            "typographical slip with no effect on the results.",
            "evidence": "Constants of Eqs A.6 that differ from the symbolic solve under Eqs 2.3: "
            + constants_text(ss_bad)
            + f". Printed A.8a-b equal the solve identically: {ss_printed_gap}.",
        },
        {
            "id": "imperfection-imperfection-sign",
            "topic": "Sign of the stiffness imperfection (Eq 2.4, delta / (1 + delta))",
            "source_says": "EI 'has a step increase of magnitude delta'; the error law "
            "delta/(1+delta) of Eqs 2.4-2.6 follows; delta = 10% is motivated by a wall-thickness "
            "tolerance that changes I by 6.6% (sec. 2.4), of either sign.",
            "finding": "The source leaves the sign open. Over all stiffness distributions with "
            "0 <= dEI <= delta E0 I0 the worst centre error exceeds that of the full-width "
            f"step by only {100 * (worst_dist[(CL, (0, 1))].error / cl_w.error - 1):.2g} % "
            "(clamped; for simply supported ends the full-width step is the worst), so the "
            "design coefficients stand for any stiffening. A tolerance of either sign, |dEI| <= delta E0 I0, is worse: the "
            "uniformly softer beam gives delta/(1-delta) w0(L), "
            f"{100 * (abs(worst_dist[(SS, (-1, 1))].error) / ss_w.error - 1):.3g} % more than "
            f"delta/(1+delta) at delta = {delta:g}.",
            "evidence": "; ".join(
                f"{r['support']}, {r['imperfection']}: max |eps(L)|/w0(L) = "
                f"{r['error_over_w0']:.6f} ({r['over_step']:.6f} x the full-width step), bands "
                f"{r['bands']}, first order {r['first_order_over_w0']:.6f}"
                for r in dist_rows
            ),
        },
        {
            "id": "imperfection-sine-peak-location",
            "topic": "Sinusoidal imperfection: where the error peaks (Figures A-7 to A-10)",
            "source_says": "Normalised plots for n = 1, 3, 5, 7 show that the maximum "
            "displacement error always occurs at x = L; it is greatest for n = 1.",
            "finding": f"The peak is at x = L for n = {centre_n}, but inside the half-span for "
            f"n = {inner_x}; the centre error has the opposite sign for n = {opposite_n}. The "
            f"largest error is for n = {largest_n}, so Eq A.22 stands. "
            + (
                "One of the readings searched puts every peak at x = L"
                if any_reading
                else "None of the readings searched (below) puts the peak at x = L for every n"
            )
            + "; the printed Eq A.20 "
            "is the first-order solution itself (equal to it symbolically), so it peaks where "
            "the first-order solve does.",
            "evidence": "; ".join(
                f"n = {r['n']}: max |eps|/delta = {r['first_order_max']:.5f} at x/L = "
                f"{r['first_order_x']:.4f}, eps(L)/delta = {r['first_order_centre']:.5f} "
                f"(symbolic {r['symbolic_centre']:.5f}, printed Eq A.20 "
                f"{r['printed_A20_centre']:.5f})"
                for r in sine_rows
            )
            + ". Peak x/L by reading (exact at delta = "
            + f"{delta:g}): "
            + "; ".join(
                f"{label}: "
                + ", ".join(f"n = {r['n']} {r[f'x_{reading}']:.4f}" for r in sine_rows)
                + f" (at x = L for n = {centre_by_reading[reading]})"
                for reading, label in PEAK_READINGS.items()
            )
            + ".",
        },
        {
            "id": "imperfection-sine-first-order",
            "topic": "Sinusoidal imperfection: first-order perturbation (Eqs A.17-A.22) "
            "against the exact solution",
            "source_says": "The first perturbation term is taken as satisfactory; max eps = "
            f"{printed['imperfection_a22_coefficient']} Q0 L^4 delta/(E0 I0), linear in delta ('this solution assumes that the value "
            "of delta is small').",
            "finding": "Solved exactly (the beam equation with the full EI(x)), the error grows "
            "less than linearly; the first-order coefficient overstates it by "
            f"{first_over_exact_pct:.3g} % at delta = {delta:g} (n = {int(n1['n'])}).",
            "evidence": "; ".join(
                f"delta = {r.delta:g}: exact {r.exact_max_per_delta:.5f}, first order "
                f"{r.first_order_max_per_delta:.5f} (+{100 * r.first_order_rel_error:.2f} %)"
                for r in dsweep.itertuples()
            ),
        },
    ]
    scoring.write_ledger(ledger, out.ledger)

    # --- interface for the sizing and spin stages
    coefficients = {
        "delta_1": delta,
        "continuity": "beam",
        "units": "max error = coefficient * Q0 L^4/(E0 I0) at delta_1; coefficient = k * delta/(1 + delta) "
        "for the worst step (any delta > -1); L = half the segment length",
        "simply_supported": {
            "coefficient": ss_beam.error,
            "k": ss_beam.error / ratio,
            "alpha": ss_beam.alpha,
            "x_over_l": ss_beam.x_over_l,
        },
        "clamped": {
            "coefficient": cl_beam.error,
            "k": cl_beam.error / ratio,
            "alpha": cl_beam.alpha,
            "x_over_l": cl_beam.x_over_l,
        },
        "tolerance_either_sign": {
            "law": "delta/(1 - delta)",
            "simply_supported_k": abs(worst_dist[(SS, (-1, 1))].error) / (delta / (1 - delta)),
            "clamped_k": abs(worst_dist[(CL, (-1, 1))].error) / (delta / (1 - delta)),
        },
        "clamped_sine_worst_n": {
            "n": int(n1["n"]),
            "coefficient": float(n1["exact_max_per_delta"]) * delta,
            "first_order_per_delta": float(n1["first_order_max"]),
        },
    }
    io.write_json(coefficients, out.coefficients)
    headline = {
        "delta_1": delta,
        "ss_step_worst_factor": ss_beam.error / ratio,
        "clamped_step_worst_factor_of_w0": cl_beam.error / ratio / w0_centre[CL],
        "clamped_step_worst_alpha": cl_beam.alpha,
        "clamped_printed_peak_factor": printed_peak,
        "clamped_printed_peak_alpha": printed_alpha,
        "sine_first_order_coefficient": float(n1["first_order_max"]),
        "sine_exact_coefficient": float(n1["exact_max_per_delta"]),
    }
    io.write_json(headline, out.headline)

    # --- macros for the prose
    def num(v, digits=4):
        return latex.number_tex(f"{latex.fmt(float(v), digits)}")

    macros = {
        "Delta": num(delta, 3),
        "WzeroSS": num(w0_centre[SS], 6),
        "WzeroCl": num(w0_centre[CL], 6),
        "SSWorstFactor": num(ss_beam.error / ratio, 6),
        "SSWorstAlpha": num(ss_beam.alpha, 3),
        "SSCoefficient": num(ss_beam.error, 5),
        "ClWorstFactor": num(cl_beam.error / ratio, 6),
        "ClWorstFactorWzero": num(cl_beam.error / ratio / w0_centre[CL], 6),
        "ClWorstAlpha": num(cl_beam.alpha, 3),
        "ClCoefficient": num(cl_beam.error, 5),
        "ClThesisWorstFactorWzero": num(cl_thesis.error / ratio / w0_centre[CL], 6),
        "ClThesisWorstAlpha": num(cl_thesis.alpha, 3),
        "ClAtwelvefAlpha": num(cl_a12f.alpha, 4),
        "ClAtwelvefX": num(cl_a12f.x_over_l, 4),
        "ClAtwelvefFactor": num(cl_a12f.error / ratio / w0_centre[CL], 5),
        "PrintedPeakAlpha": num(printed_alpha, 4),
        "PrintedPeakFactor": num(printed_peak, 5),
        "PrintedOverstatePct": num(100 * (printed_peak - 1), 3),
        "PrintedCurvatureJump": num(printed_res["curvature"], 4),
        "ShowAlpha": num(a_show, 2),
        "SSBeamShow": num(show[SS + "_beam"], 4),
        "SSThesisShow": num(show[SS + "_thesis"], 4),
        "ClBeamShow": num(show[CL + "_beam"], 4),
        "ClThesisShow": num(show[CL + "_thesis"], 4),
        "SSMaxDiff": num(diff[SS], 4),
        "SSMaxDiffAlpha": num(diff_at[SS], 3),
        "ClMaxDiff": num(diff[CL], 4),
        "ClMaxDiffAlpha": num(diff_at[CL], 3),
        "SSMomentJump": num(j_ss["moment"], 4),
        "SSShearJump": num(j_ss["shear"], 4),
        "ClMomentJump": num(j_cl["moment"], 4),
        "ClShearJump": num(j_cl["shear"], 4),
        "ClLocalPeak": num(clamped_local_peak, 4),
        "SineFirst": num(float(n1["first_order_max"]), 4),
        "SineFirstWzero": num(float(n1["first_order_max"]) / w0_centre[CL], 4),
        "SineExact": num(float(n1["exact_max_per_delta"]), 4),
        "SineFirstOverPct": num(first_over_exact_pct, 3),
        "SineSweepMaxDelta": num(dsweep["delta"].max(), 3),
        "SineSweepMaxPct": num(
            100 * dsweep["first_order_rel_error"].iloc[dsweep["delta"].idxmax()], 3
        ),
        "SineLargestN": str(largest_n),
        "SineInnerN": ", ".join(str(n) for n in inner_x) if inner_x else "none",
        "SineInnerDetail": " and ".join(
            rf"$n={n}$ (at $x/L={latex.number_tex(latex.fmt(x_at[n], 3))}$)" for n in inner_x
        )
        or "none",
        "DistClGain": num(100 * (worst_dist[(CL, (0, 1))].error / cl_w.error - 1), 2),
        "DistSSPm": num(abs(worst_dist[(SS, (-1, 1))].error) / ss_w.error, 5),
        "DistClPm": num(abs(worst_dist[(CL, (-1, 1))].error) / cl_w.error, 5),
        "DistPmPct": num(100 * (abs(worst_dist[(SS, (-1, 1))].error) / ss_w.error - 1), 3),
        "SineWaves": ", ".join(str(n) for n in waves),
        "OrderingText": "the order the thesis states"
        if abs(ss_beam.error) > abs(cl_beam.error) > float(n1["exact_max_per_delta"]) * delta
        else "not the order the thesis states",
        "PrintedDiameterFactor": num(printed_peak**0.5, 4),
        "SineCentreN": ", ".join(str(n) for n in waves if n not in inner_x) or "none",
        "SineOppositeN": ", ".join(
            str(r["n"])
            for r in sine_rows
            if r["first_order_centre"] * float(n1["first_order_centre"]) < 0
        )
        or "none",
        "SSFormula": sp.latex(sym.normalized_centre_error(SS, "beam")),
        "SSThesisFormula": sp.latex(sym.normalized_centre_error(SS, "thesis")),
        "ClThesisFormula": sp.latex(sym.normalized_centre_error(CL, "thesis")),
        "ClPrintedFormula": sp.latex(sp.factor(sp.expand(printed_centre))),
        "SSCoefDelta": num(ss_beam.error, 5),
        "ClCoefDelta": num(cl_beam.error, 5),
        "SineCoefDelta": num(float(n1["exact_max_per_delta"]) * delta, 5),
    }
    for r in sine_rows:
        word = {1: "One", 3: "Three", 5: "Five", 7: "Seven"}.get(r["n"])
        if word:
            macros[f"SineX{word}"] = num(r["first_order_x"], 3)
            macros[f"SineMax{word}"] = num(r["first_order_max"], 4)
            macros[f"SineCentre{word}"] = num(r["first_order_centre"], 4)
    latex.write_macros(out.macros, "Imperfection", macros)


if __name__ == "__main__":
    with figures.batch():  # the figures are written side by side at the end
        main(snakemake.input.published, snakemake.output, snakemake.params.cfg)  # type: ignore[name-defined]  # noqa: F821
