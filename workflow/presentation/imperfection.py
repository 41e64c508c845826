"""How the imperfection stage's results are shown: its tables declared as data, its figures as
functions of the results, its macros, its headline, the design coefficients other stages may
read and its scored rows.

The words are the paper's: table captions in ``paper/sections/imperfection.tex``, the ledger's in
``paper/ledger/imperfection.yaml``, the scored rows' notes in ``paper/notes/imperfection.yaml``.
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd
import sympy as sp

from pipeline import figures, io, latex, scoring
from pipeline.record import Recorder
from studies import imperfection as study
from studies.imperfection import (
    AT_CENTRE,
    CLAMPED,
    EITHER_SIGN,
    PEAK_READINGS,
    SIMPLY_SUPPORTED,
    STIFFER_ONLY,
    ImperfectionResults,
)

SUPPORT_LABELS = {SIMPLY_SUPPORTED: "simply supported", CLAMPED: "clamped"}
# the table's words for the two stiffness sets of the worst distribution
VALUE_LABELS = {STIFFER_ONLY: "stiffer only", EITHER_SIGN: "either sign"}
ERROR_FORMAT = "{:.5f}"

TABLES = {
    "step_table": latex.Table(
        columns=(
            "alpha",
            f"{SIMPLY_SUPPORTED}_beam",
            f"{SIMPLY_SUPPORTED}_thesis",
            f"{CLAMPED}_beam",
            f"{CLAMPED}_thesis",
            "clamped_printed",
        ),
        headers={
            "alpha": r"$\alpha$",
            f"{SIMPLY_SUPPORTED}_beam": "s.s., beam",
            f"{SIMPLY_SUPPORTED}_thesis": "s.s., Eq 2.3",
            f"{CLAMPED}_beam": "clamped, beam",
            f"{CLAMPED}_thesis": "clamped, Eq 2.3",
            "clamped_printed": "clamped, Eq A.14b",
        },
        formats={"alpha": "{:.2f}"}
        | {
            k: "{:.4f}"
            for k in (
                f"{SIMPLY_SUPPORTED}_beam",
                f"{SIMPLY_SUPPORTED}_thesis",
                f"{CLAMPED}_beam",
                f"{CLAMPED}_thesis",
                "clamped_printed",
            )
        },
    ),
    "sine_table": latex.Table(
        columns=(
            "n",
            "first_order_max",
            "first_order_x",
            "first_order_centre",
            "exact_max_per_delta",
            "exact_x",
        ),
        headers={
            "n": "$n$",
            "first_order_max": r"$\max|\epsilon|/\delta$, 1st order",
            "first_order_x": "at $x/L$",
            "first_order_centre": r"$\epsilon(L)/\delta$, 1st order",
            "exact_max_per_delta": r"$\max|\epsilon|/\delta$, exact",
            "exact_x": "at $x/L$",
        },
        formats={"n": "{:.0f}", "first_order_x": "{:.3f}", "exact_x": "{:.3f}"}
        | {
            k: ERROR_FORMAT
            for k in ("first_order_max", "first_order_centre", "exact_max_per_delta")
        },
    ),
    "distribution": latex.Table(
        columns=("support", "imperfection", "bands", "error_over_w0", "over_step"),
        headers={
            "support": "ends",
            "imperfection": r"$\Delta EI$",
            "bands": r"$EI=E_0I_0(1+\delta)$ on $x/L$",
            "error_over_w0": r"$\max|\epsilon(L)|/w_0(L)$",
            "over_step": "/ full-width step",
        },
        formats={"error_over_w0": ERROR_FORMAT, "over_step": ERROR_FORMAT},
    ),
}


def distribution_records(results: ImperfectionResults) -> list[dict]:
    """The worst distributions as the table and the ledger list them."""
    return [
        {
            "support": SUPPORT_LABELS[row["support"]],
            "imperfection": VALUE_LABELS[row["values"]],
            "bands": ", ".join(f"{start:.3f}-{end:.3f}" for start, end in row["bands"]) or "none",
            **{
                key: row[key]
                for key in (
                    "error_over_w0",
                    "over_step",
                    "first_order_over_w0",
                    "k_stiffening_law",
                    "k_tolerance_law",
                )
            },
        }
        for row in results.distribution_rows
    ]


def frames(results: ImperfectionResults) -> dict[str, pd.DataFrame]:
    """The stage's tables, by name (the CSV of each, and the LaTeX body of those in TABLES)."""
    return {
        "alpha_sweep": pd.DataFrame(dict(results.alpha_sweep)),
        "step_table": pd.DataFrame(list(results.step_rows)),
        "sine_table": pd.DataFrame(list(results.sine_rows)),
        "delta_sweep": pd.DataFrame(list(results.delta_sweep_rows)),
        "distribution": pd.DataFrame(distribution_records(results)),
    }


# --- figures

NORMALISED_ERROR_LABEL = r"$\epsilon\,24E_0I_0(1+\delta)/(Q_0L^4\delta)$"
STEP_COLOURS = ["C0", "C1", "C2", "C3"]


def simply_supported_step_figure(results: ImperfectionResults):
    """Figure A-1: the simply supported beam's normalised error for the plotted widths."""
    inputs = results.inputs
    fig, ax = figures.new()
    for alpha, colour in zip(inputs.figure_alphas, STEP_COLOURS, strict=True):
        beam = results.step_profiles[(SIMPLY_SUPPORTED, "beam", alpha)]
        thesis = results.step_profiles[(SIMPLY_SUPPORTED, "thesis", alpha)]
        marker = results.step_markers[alpha]
        ax.plot(beam.x, beam.y, color=colour, label=rf"$\alpha={alpha:g}$, beam theory")
        ax.plot(thesis.x, thesis.y, color=colour, ls="--", label=rf"$\alpha={alpha:g}$, Eqs 2.3")
        ax.plot(marker.x, marker.y, "o", color=colour, ms=4)
    ax.set_xlabel("$x/L$")
    ax.set_ylabel(NORMALISED_ERROR_LABEL)
    ax.set_title(rf"Simply supported beam, central step in EI, $\delta={inputs.delta:g}$")
    ax.legend(fontsize=7, ncol=2)
    return fig


def clamped_step_figure(results: ImperfectionResults, alpha: float):
    """Figures A-2 to A-5: the clamped beam's normalised error at one width."""
    delta = results.inputs.delta
    fig, ax = figures.new()
    beam = results.step_profiles[(CLAMPED, "beam", alpha)]
    thesis = results.step_profiles[(CLAMPED, "thesis", alpha)]
    printed = results.printed_profiles[alpha]
    ax.plot(beam.x, beam.y, label="beam theory (moment, shear continuous)")
    ax.plot(thesis.x, thesis.y, ls="--", label=r"Eqs 2.3 ($w''$, $w'''$ continuous)")
    ax.plot(printed.x, printed.y, ls=":", color="k", label="printed Eqs A.14a-b")
    ax.axvline(1 - alpha, color="0.6", lw=0.8)
    ax.set_xlabel("$x/L$")
    ax.set_ylabel(NORMALISED_ERROR_LABEL)
    ax.set_title(
        rf"Clamped beam, central step of half-width $\alpha={alpha:g}$, $\delta={delta:g}$"
    )
    ax.legend(fontsize=8)
    return fig


def step_stiffness_figure(results: ImperfectionResults):
    """Figure 2-1: the central step in EI over the whole beam."""
    fig, ax = figures.new()
    for alpha, curve in results.stiffness_profiles["step"].items():
        ax.plot(curve.x, curve.y, label=rf"$\alpha={alpha:g}$")
    ax.set_xlabel("$x/2L$")
    ax.set_ylabel(r"$EI/E_0I_0$")
    ax.set_title(
        rf"Central step in EI: amplitude $\delta={results.inputs.delta:g}$, width $2\alpha L$"
    )
    ax.legend(fontsize=8)
    return fig


def sine_stiffness_figure(results: ImperfectionResults):
    """Figure A-6: the sinusoidal imperfection in EI."""
    fig, ax = figures.new()
    for n, curve in results.stiffness_profiles["sine"].items():
        ax.plot(curve.x, curve.y, label=f"$n={n}$")
    ax.set_xlabel("$x/2L$")
    ax.set_ylabel(r"$EI/E_0I_0$")
    ax.set_title(rf"Sinusoidal imperfection in EI, $\delta={results.inputs.delta:g}$")
    ax.legend(fontsize=8)
    return fig


def clamped_sine_figure(results: ImperfectionResults, n: int):
    """Figures A-7 to A-10: first-order and exact error of the clamped sinusoid."""
    first, exact = results.sine_profiles[n]
    fig, ax = figures.new()
    ax.plot(first.x, first.y, label="first order (Eq A.21)")
    ax.plot(exact.x, exact.y, ls="--", label=rf"exact, $\delta={results.inputs.delta:g}$")
    ax.set_xlabel("$x/L$")
    ax.set_ylabel(r"$\epsilon\,E_0I_0/(Q_0L^4\delta)$")
    ax.set_title(f"Clamped beam, sinusoidal imperfection in EI, $n={n}$")
    ax.legend(fontsize=8)
    return fig


def alpha_sweep_figure(results: ImperfectionResults):
    """The largest error against the step width, both supports and both conditions."""
    sweep = results.alpha_sweep
    fig, ax = figures.new()
    for support, colour in ((SIMPLY_SUPPORTED, "C0"), (CLAMPED, "C1")):
        label = SUPPORT_LABELS[support]
        ax.plot(
            sweep["alpha"], sweep[f"{support}_beam"], color=colour, label=f"{label}, beam theory"
        )
        ax.plot(
            sweep["alpha"],
            sweep[f"{support}_thesis"],
            color=colour,
            ls="--",
            label=f"{label}, Eqs 2.3",
        )
    ax.plot(
        sweep["alpha"],
        sweep["clamped_printed_A14b"],
        color="k",
        ls=":",
        label="clamped, printed Eq A.14b at $x=L$",
    )
    ax.set_xlabel(r"step half-width $\alpha$")
    ax.set_ylabel(r"$\max|\epsilon|\,/\,(w_0(L)\,\delta/(1+\delta))$")
    ax.set_title(rf"Largest error against step width, $\delta={results.inputs.delta:g}$")
    ax.legend(fontsize=8)
    return fig


def sine_delta_figure(results: ImperfectionResults):
    """Exact against first-order error of the clamped sinusoid across delta."""
    sweep = pd.DataFrame(list(results.delta_sweep_rows))
    n = results.inputs.sine_half_waves[0]
    fig, ax = figures.new()
    ax.plot(sweep["delta"], sweep["exact_max_per_delta"], "o-", label=f"exact, sinusoid $n={n}$")
    ax.plot(sweep["delta"], sweep["first_order_max_per_delta"], "--", label="first order (Eq A.22)")
    ax.plot(
        sweep["delta"], sweep["step_clamped_per_delta"], "s-", label=r"step, $\alpha=1$ (exact)"
    )
    ax.set_xlabel(r"$\delta$")
    ax.set_ylabel(r"$\max|\epsilon|\,E_0I_0/(Q_0L^4\delta)$")
    ax.set_title("Clamped beam: exact against first-order error")
    ax.legend(fontsize=8)
    return fig


def figure_drawers(results: ImperfectionResults) -> dict:
    """Output name -> a function drawing that figure from ``results``, in the order drawn."""
    inputs = results.inputs
    drawers = {"fig_a01": simply_supported_step_figure}
    clamped_steps = ("fig_a02", "fig_a03", "fig_a04", "fig_a05")
    for name, alpha in zip(clamped_steps, inputs.figure_alphas, strict=True):
        drawers[name] = lambda results, alpha=alpha: clamped_step_figure(results, alpha)
    drawers["fig_2_1"] = step_stiffness_figure
    drawers["fig_a06"] = sine_stiffness_figure
    clamped_sines = ("fig_a07", "fig_a08", "fig_a09", "fig_a10")
    for name, n in zip(clamped_sines, inputs.sine_half_waves, strict=True):
        drawers[name] = lambda results, n=n: clamped_sine_figure(results, n)
    drawers["fig_alpha_sweep"] = alpha_sweep_figure
    drawers["fig_sine_delta"] = sine_delta_figure
    return drawers


# --- interfaces


def coefficients(results: ImperfectionResults) -> dict:
    """``error_coefficients.json``: the worst-step coefficients of both supports (beam theory),
    the either-sign tolerance's k and the clamped sinusoid's."""
    delta = results.inputs.delta
    tolerance_law = delta / (1 - delta)
    largest = results.largest_sine
    by_support = {}
    for support in (SIMPLY_SUPPORTED, CLAMPED):
        worst = results.worst[(support, "beam")]
        by_support[support] = {
            "coefficient": worst.error,
            "k": results.normalised(support, "beam"),
            "alpha": worst.alpha,
            "x_over_l": worst.x_over_l,
        }
    return {
        "delta_1": delta,
        "continuity": "beam",
        "units": "max error = coefficient * Q0 L^4/(E0 I0) at delta_1; coefficient = k * "
        "delta/(1 + delta) for the worst step (any delta > -1); L = half the segment length",
        **by_support,
        "tolerance_either_sign": {
            "law": "delta/(1 - delta)",
            "simply_supported_k": abs(results.distributions[(SIMPLY_SUPPORTED, EITHER_SIGN)].error)
            / tolerance_law,
            "clamped_k": abs(results.distributions[(CLAMPED, EITHER_SIGN)].error) / tolerance_law,
        },
        "clamped_sine_worst_n": {
            "n": int(largest["n"]),
            "coefficient": float(largest["exact_max_per_delta"]) * delta,
            "first_order_per_delta": float(largest["first_order_max"]),
        },
    }


def headline(results: ImperfectionResults) -> dict:
    largest = results.largest_sine
    return {
        "delta_1": results.inputs.delta,
        "ss_step_worst_factor": results.normalised(SIMPLY_SUPPORTED, "beam"),
        "clamped_step_worst_factor_of_w0": results.normalised_of_w0(CLAMPED, "beam"),
        "clamped_step_worst_alpha": results.worst[(CLAMPED, "beam")].alpha,
        "clamped_printed_peak_factor": results.printed.printed_peak,
        "clamped_printed_peak_alpha": results.printed.printed_alpha,
        "sine_first_order_coefficient": float(largest["first_order_max"]),
        "sine_exact_coefficient": float(largest["exact_max_per_delta"]),
    }


# --- macros

# the macro names of the half-wave counts the section quotes one by one
WAVE_NAMES = {1: "One", 3: "Three", 5: "Five", 7: "Seven"}


def _number(value, digits: int = 4) -> str:
    return latex.number_tex(f"{latex.fmt(float(value), digits)}")


def _listed(numbers) -> str:
    return ", ".join(str(n) for n in numbers)


def step_macros(results: ImperfectionResults) -> dict:
    """The step's numbers and the printed forms' the section quotes."""
    inputs, printed, w0 = results.inputs, results.printed, results.uniform_centre
    delta = inputs.delta
    simply_worst = results.worst[(SIMPLY_SUPPORTED, "beam")]
    clamped_worst = results.worst[(CLAMPED, "beam")]
    clamped_thesis = results.worst[(CLAMPED, "thesis")]
    clamped_a12f = results.worst[(CLAMPED, "a12f")]
    jumps = results.shown_jumps
    shown = results.shown_errors
    difference, difference_alpha = (
        results.continuity_difference,
        results.continuity_difference_alpha,
    )
    return {
        "Delta": _number(delta, 3),
        "WzeroSS": _number(w0[SIMPLY_SUPPORTED], 6),
        "WzeroCl": _number(w0[CLAMPED], 6),
        "SSWorstFactor": _number(results.normalised(SIMPLY_SUPPORTED, "beam"), 6),
        "SSWorstAlpha": _number(simply_worst.alpha, 3),
        "SSCoefficient": _number(simply_worst.error, 5),
        "ClWorstFactor": _number(results.normalised(CLAMPED, "beam"), 6),
        "ClWorstFactorWzero": _number(results.normalised_of_w0(CLAMPED, "beam"), 6),
        "ClWorstAlpha": _number(clamped_worst.alpha, 3),
        "ClCoefficient": _number(clamped_worst.error, 5),
        "ClThesisWorstFactorWzero": _number(results.normalised_of_w0(CLAMPED, "thesis"), 6),
        "ClThesisWorstAlpha": _number(clamped_thesis.alpha, 3),
        "ClAtwelvefAlpha": _number(clamped_a12f.alpha, 4),
        "ClAtwelvefX": _number(clamped_a12f.x_over_l, 4),
        "ClAtwelvefFactor": _number(results.normalised_of_w0(CLAMPED, "a12f"), 5),
        "PrintedPeakAlpha": _number(printed.printed_alpha, 4),
        "PrintedPeakFactor": _number(printed.printed_peak, 5),
        "PrintedOverstatePct": _number(100 * (printed.printed_peak - 1), 3),
        "PrintedCurvatureJump": _number(printed.printed_residuals["curvature"], 4),
        "ShowAlpha": _number(inputs.shown_alpha, 2),
        "SSBeamShow": _number(shown[f"{SIMPLY_SUPPORTED}_beam"], 4),
        "SSThesisShow": _number(shown[f"{SIMPLY_SUPPORTED}_thesis"], 4),
        "ClBeamShow": _number(shown[f"{CLAMPED}_beam"], 4),
        "ClThesisShow": _number(shown[f"{CLAMPED}_thesis"], 4),
        "SSMaxDiff": _number(difference[SIMPLY_SUPPORTED], 4),
        "SSMaxDiffAlpha": _number(difference_alpha[SIMPLY_SUPPORTED], 3),
        "ClMaxDiff": _number(difference[CLAMPED], 4),
        "ClMaxDiffAlpha": _number(difference_alpha[CLAMPED], 3),
        "SSMomentJump": _number(jumps[SIMPLY_SUPPORTED]["moment"], 4),
        "SSShearJump": _number(jumps[SIMPLY_SUPPORTED]["shear"], 4),
        "ClMomentJump": _number(jumps[CLAMPED]["moment"], 4),
        "ClShearJump": _number(jumps[CLAMPED]["shear"], 4),
        "ClLocalPeak": _number(results.clamped_local_peak, 4),
        "SSFormula": sp.latex(printed.centre_errors[(SIMPLY_SUPPORTED, "beam")]),
        "SSThesisFormula": sp.latex(printed.centre_errors[(SIMPLY_SUPPORTED, "thesis")]),
        "ClThesisFormula": sp.latex(printed.centre_errors[(CLAMPED, "thesis")]),
        "ClPrintedFormula": sp.latex(sp.factor(sp.expand(printed.printed_centre))),
        "PrintedDiameterFactor": _number(printed.printed_peak**0.5, 4),
        "SSCoefDelta": _number(simply_worst.error, 5),
        "ClCoefDelta": _number(clamped_worst.error, 5),
    }


def sine_and_distribution_macros(results: ImperfectionResults) -> dict:
    """The sinusoid's and the worst distributions' numbers the section quotes."""
    inputs, w0 = results.inputs, results.uniform_centre
    largest = results.largest_sine
    clamped_worst = results.worst[(CLAMPED, "beam")]
    sweep = pd.DataFrame(list(results.delta_sweep_rows))
    inner = results.inner_peak_waves
    x_at = {row["n"]: row["first_order_x"] for row in results.sine_rows}
    values = {
        "SineFirst": _number(largest["first_order_max"], 4),
        "SineFirstWzero": _number(float(largest["first_order_max"]) / w0[CLAMPED], 4),
        "SineExact": _number(largest["exact_max_per_delta"], 4),
        "SineFirstOverPct": _number(results.first_over_exact_percent, 3),
        "SineSweepMaxDelta": _number(sweep["delta"].max(), 3),
        "SineSweepMaxPct": _number(
            100 * sweep["first_order_rel_error"].iloc[sweep["delta"].idxmax()], 3
        ),
        "SineLargestN": str(int(largest["n"])),
        "SineInnerN": _listed(inner) if inner else "none",
        "SineInnerDetail": " and ".join(
            rf"$n={n}$ (at $x/L={latex.number_tex(latex.fmt(x_at[n], 3))}$)" for n in inner
        )
        or "none",
        "DistClGain": _number(
            100 * (results.distributions[(CLAMPED, STIFFER_ONLY)].error / clamped_worst.error - 1),
            2,
        ),
        "DistSSPm": _number(results.distribution_gain(SIMPLY_SUPPORTED, EITHER_SIGN), 5),
        "DistClPm": _number(results.distribution_gain(CLAMPED, EITHER_SIGN), 5),
        "DistPmPct": _number(
            100 * (results.distribution_gain(SIMPLY_SUPPORTED, EITHER_SIGN) - 1), 3
        ),
        "SineWaves": _listed(inputs.sine_half_waves),
        "SineCentreN": _listed(results.centre_peak_waves) or "none",
        "SineOppositeN": _listed(results.opposite_sign_waves) or "none",
        "SineCoefDelta": _number(float(largest["exact_max_per_delta"]) * inputs.delta, 5),
    }
    for row in results.sine_rows:
        word = WAVE_NAMES.get(row["n"])
        if word:
            values[f"SineX{word}"] = _number(row["first_order_x"], 3)
            values[f"SineMax{word}"] = _number(row["first_order_max"], 4)
            values[f"SineCentre{word}"] = _number(row["first_order_centre"], 4)
    return values


def macros(results: ImperfectionResults) -> dict:
    """The numbers (and formulas) the section quotes, by macro name (prefix ``Imperfection``)."""
    return {**step_macros(results), **sine_and_distribution_macros(results)}


# The source's printed values the prose quotes: macro name -> published id.
PRINTED_MACROS = {
    "PrintedSineFirst": "imperfection_a22_coefficient",
    "PrintedSineFirstWzero": "imperfection_a22_ratio",
}


def printed_macros(printed: Mapping[str, str]) -> dict[str, str]:
    """The printed values the section quotes, with the source's digits."""
    return {
        name: latex.number_tex(str(scoring.printed_decimal(printed[key])))
        for name, key in PRINTED_MACROS.items()
    }


def switches(results: ImperfectionResults) -> dict[str, bool]:
    """The section's conditionals: whether the three cases come in the thesis's order."""
    return {"ThesisOrdering": results.thesis_ordering}


# --- scored rows and ledger


def facts(results: ImperfectionResults, printed_values: Mapping[str, str]) -> dict:
    """The facts the ledger's and the notes' templates are filled from: the study's, the
    agreement of the round-off checks as the ledger words them, the worst distributions as the
    table lists them and the source's printed values."""
    residuals = results.printed.printed_residuals
    return {
        **study.ledger_facts(results),
        "beam_jumps_agreement": io.agreement(results.beam_jumps, 1.0),
        "printed_other_jumps_agreement": io.agreement(
            max(abs(residuals[k]) for k in ("w", "slope", "third")), 1.0
        ),
        "printed_ss_curvature_agreement": io.agreement(
            results.printed.printed_ss_residuals["curvature"], 1.0
        ),
        "distributions": distribution_records(results),
        "printed": dict(printed_values),
    }


UNIFORM_ROWS = (
    # (published id, support, power of x, factor): the uniform beam's polynomial coefficients
    ("imperfection_a03c_A", SIMPLY_SUPPORTED, 3, 6),
    ("imperfection_a03d_C", SIMPLY_SUPPORTED, 1, 1),
    ("imperfection_a04_x4", SIMPLY_SUPPORTED, 4, 24),
    ("imperfection_a04_x3", SIMPLY_SUPPORTED, 3, 24),
    ("imperfection_a04_x1", SIMPLY_SUPPORTED, 1, 24),
    ("imperfection_a10_x4", CLAMPED, 4, 24),
    ("imperfection_a10_x3", CLAMPED, 3, 24),
    ("imperfection_a10_x2", CLAMPED, 2, 24),
)
PEAK_LOCATION_LEDGER = "imperfection-sine-peak-location"
A15_LEDGER = "imperfection-a15-clamped-step"


def scored_values(
    results: ImperfectionResults, printed_values: Mapping[str, str]
) -> list[tuple[str, float, str, str]]:
    """(published id, reproduced value, ledger id or "", prediction or "") of every scored row
    the configured inputs give (the configured n may differ from the source's four)."""
    w0 = results.uniform_centre
    simply_worst = results.worst[(SIMPLY_SUPPORTED, "beam")]
    clamped_a12f = results.worst[(CLAMPED, "a12f")]
    largest = results.largest_sine
    rows = [
        (key, factor * results.uniform_coefficients[support][power], "", "")
        for key, support, power, factor in UNIFORM_ROWS
    ]
    rows += [
        ("imperfection_a05_w0_ss_centre", w0[SIMPLY_SUPPORTED], "", ""),
        ("imperfection_a11_w0_clamped_centre", w0[CLAMPED], "", ""),
        ("imperfection_eq24_factor", results.normalised(SIMPLY_SUPPORTED, "beam"), "", ""),
        ("imperfection_eq24_alpha", simply_worst.alpha, "", ""),
        ("imperfection_eq24_x", simply_worst.x_over_l, "", ""),
        ("imperfection_a09_factor", results.normalised(SIMPLY_SUPPORTED, "beam"), "", ""),
        ("imperfection_a09_alpha", simply_worst.alpha, "", ""),
        ("imperfection_a15_factor", results.normalised_of_w0(CLAMPED, "a12f"), A15_LEDGER, ""),
        ("imperfection_a15_alpha", clamped_a12f.alpha, A15_LEDGER, ""),
        ("imperfection_a15_x", clamped_a12f.x_over_l, "", ""),
        ("imperfection_a22_coefficient", float(largest["first_order_max"]), "", ""),
        ("imperfection_a22_ratio", float(largest["first_order_max"]) / w0[CLAMPED], "", ""),
        ("imperfection_a22_n", int(largest["n"]), "", ""),
    ]
    for row in results.sine_rows:
        # named only if no reading of the error puts every peak at x = L as the text says
        off_centre = abs(row["first_order_x"] - 1.0) > AT_CENTRE
        ledger = PEAK_LOCATION_LEDGER if off_centre and not results.any_reading_at_centre else ""
        # what it predicts: the peak stays inside the half-span, where the readings that put it
        # off the centre put it (the thesis's first-order |eps| among them)
        inner = [
            row[f"x_{reading}"]
            for reading in PEAK_READINGS
            if abs(row[f"x_{reading}"] - 1.0) > AT_CENTRE
        ]
        prediction = scoring.span_prediction(1.0, [*inner, row["first_order_x"]]) if ledger else ""
        rows.append((f"imperfection_a22_x_n{row['n']}", row["first_order_x"], ledger, prediction))
    return [row for row in rows if row[0] in printed_values]


def record(
    recorder: Recorder,
    results: ImperfectionResults,
    printed_values: Mapping[str, str],
    notes: Mapping[str, str],
    entries: Mapping[str, Mapping[str, str]],
) -> None:
    """Hand the scored rows (with their notes) and the ledger entries to ``recorder``."""
    rows = scored_values(results, printed_values)
    stale = sorted(set(notes) - set(printed_values))
    if stale:
        raise ValueError(f"notes for ids that are not published: {stale}")
    for key, value, ledger, prediction in rows:
        recorder.value(key, value, note=notes.get(key, ""), ledger=ledger, prediction=prediction)
    for key, fields in entries.items():
        recorder.finding(key, **fields)
