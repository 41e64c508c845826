"""How the meteoroid stage's results are shown: its tables declared as data, its figures as
functions of the results, its macros, its headline and its scored rows.

The words are the paper's: table and figure captions in ``paper/sections/meteoroids.tex``, the
ledger's in ``paper/ledger/meteoroids.yaml``, the scored rows' notes in
``paper/notes/meteoroids.yaml``.
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from pipeline import figures, latex
from pipeline.record import Recorder
from studies.meteoroids import CURVE_DIAMETERS_M, MeteoroidInputs, MeteoroidResults, worst_rod_set

SIG3 = "{:.3g}"

TABLES = {
    "checks": latex.Table(
        headers={
            "check": "closed form",
            "quadrature": "quadrature",
            "closed_form": "closed form value",
            "relative_difference": "relative difference",
        },
        formats={"quadrature": "{:.6g}", "closed_form": "{:.6g}", "relative_difference": "{:.1e}"},
    ),
    "examples": latex.Table(
        headers={
            "diameter_m": r"$d$ (m)",
            "length_m": r"$\ell$ (m)",
            "years": "years",
            "expected_fractures": "expected (linear)",
            "poisson_probability": r"$P$ (Poisson)",
            "poisson_probability_10x_period": r"$P$, ten times the period",
            "printed_law_expected": "printed law (expected)",
        },
        formats={
            c: SIG3
            for c in [
                "diameter_m",
                "length_m",
                "years",
                "expected_fractures",
                "poisson_probability",
                "poisson_probability_10x_period",
                "printed_law_expected",
            ]
        },
    ),
    "reflector": latex.Table(formats={"value": "{:.4g}"}),
    "structure": latex.Table(
        columns=(
            "member_type",
            "role",
            "diameter_m",
            "total_length_m",
            "fractures_per_km_year",
            "expected_fractures",
            "probability",
            "in_flux_model_range",
        ),
        headers={
            "member_type": "member",
            "role": "rods",
            "diameter_m": r"$d$ (m)",
            "total_length_m": r"length (m)",
            "fractures_per_km_year": "per km-year",
            "expected_fractures": "expected",
            "probability": r"$P$",
            "in_flux_model_range": r"$m^*\ge$ model limit",
        },
        formats={
            c: SIG3
            for c in [
                "diameter_m",
                "total_length_m",
                "fractures_per_km_year",
                "expected_fractures",
                "probability",
            ]
        },
    ),
}

# Line styles by mission life, colours by total length (left panel) or rod (right panel).
STYLES = ["-", "--", ":", "-."]
LENGTH_COLOURS = ["C0", "C1", "C2", "C3", "C4"]
ROD_COLOURS = ["C0", "C3"]
SENSITIVITY_LABELS = {
    "gamma": "flux exponent gamma",
    "penetration_k": "penetration constant k",
    "density_g_cm3": "meteoroid density (kg/m3)",
}
# the density is shown in kg/m^3, the environment holds it in g/cm^3
SHOWN_SCALE = {"density_g_cm3": 1000.0}


# The reflector chain's results whose excess over the source's carried digits the prose quotes.
CHAIN_RESULTS = (
    "single_impact_error_times_omega",
    "undamped_error_rad",
    "damped_error_coefficient",
)


def frames(results: MeteoroidResults) -> dict[str, pd.DataFrame]:
    """The stage's tables, by name (the CSV of each, and the LaTeX body of those in TABLES)."""
    reflector = [(k, v) for k, v in results.pointing.items()]
    reflector.append(("damping_for_allowed_error", results.damping))
    return {
        "checks": pd.DataFrame(results.checks),
        "examples": pd.DataFrame(results.examples),
        "reflector": pd.DataFrame(reflector, columns=["quantity", "value"]),
        "structure": pd.DataFrame(results.risk),
        "sensitivity": pd.DataFrame(results.sensitivity),
    }


def probability_figure(results: MeteoroidResults):
    """P(at least one fracture) against rod diameter (left) and total length (right)."""
    fig, (ax1, ax2) = figures.new(1, 2, figsize=(9.0, 3.8))
    for curve in results.probability_by_diameter:
        p = curve.params
        ax1.loglog(
            curve.x * 1000,
            curve.y,
            STYLES[p["life_index"] % 4],
            color=LENGTH_COLOURS[p["length_index"] % len(LENGTH_COLOURS)],
            label=f"{p['length_m']:g} m, {p['years']:g} yr",
        )
    ax1.set_xlabel("rod diameter (mm)")
    ax1.set_ylabel("probability of at least one fracture")
    ax1.set_ylim(1e-6, 1.5)
    ax1.legend(fontsize=6, ncol=2)
    for curve in results.probability_by_length:
        p = curve.params
        ax2.loglog(
            curve.x,
            curve.y,
            STYLES[p["life_index"] % 4],
            color=ROD_COLOURS[p["diameter_index"]],
            label=f"d = {p['diameter_m'] * 1000:g} mm, {p['years']:g} yr",
        )
    ax2.set_xlabel("total rod length (m)")
    ax2.set_ylim(1e-6, 1.5)
    ax2.legend(fontsize=6)
    return fig


def sensitivity_figure(results: MeteoroidResults):
    """The fracture rate relative to the baseline across each parameter's range."""
    fields = list(dict.fromkeys(c.params["field"] for c in results.sensitivity_curves))
    fig, axes = figures.new(1, len(fields), figsize=(9.0, 3.0), sharey=True)
    for ax, field in zip(axes, fields, strict=True):
        scale = SHOWN_SCALE.get(field, 1)
        curves = [c for c in results.sensitivity_curves if c.params["field"] == field]
        for curve in curves:
            d = curve.params["diameter_m"]
            shown = curve.x * scale if field in SHOWN_SCALE else curve.x
            colour = ROD_COLOURS[curve.params["diameter_index"]]
            ax.semilogy(shown, curve.y, color=colour, label=f"d = {d * 1000:g} mm")
        ax.axvline(curves[0].params["baseline"] * scale, color="0.5", lw=0.8)
        ax.set_xlabel(SENSITIVITY_LABELS[field])
    axes[0].set_ylabel("fracture rate / baseline")
    axes[0].legend(fontsize=7)
    return fig


def reflector_figure(results: MeteoroidResults):
    """Maximum pointing error against damping, with the undamped value and the allowed error."""
    fig, ax = figures.new(figsize=(5.0, 3.5))
    curve = results.damping_curve
    ax.loglog(curve.x, curve.y, label="damped, Eq C-21")
    ax.axhline(
        results.pointing["undamped_error_rad"],
        color="C1",
        ls="--",
        label=f"undamped, {results.reflector_life_years:.2g} years",
    )
    ax.axhline(results.allowed_error_rad, color="k", lw=0.8, label="allowed")
    ax.axvline(results.damping, color="0.5", ls=":")
    ax.set_xlabel("damping coefficient g = 2c/c_c")
    ax.set_ylabel("maximum pointing error (rad)")
    ax.legend(fontsize=8)
    return fig


FIGURES = {
    "fig_probability": probability_figure,
    "fig_sensitivity": sensitivity_figure,
    "fig_reflector": reflector_figure,
}


def headline(results: MeteoroidResults) -> dict:
    return {
        "rms_speed_m_s": results.rms_speed_m_s,
        "swept_area_ratio": results.swept_area_ratio,
        "rate_coefficient_per_m_s_cm": results.rate_per_m_s,
        "rate_exponent": results.rate_exponent,
        "structure_expected_fractures": results.structure_expected,
        "structure_probability": results.structure_probability,
        "mission_life_years": results.mission_life_years,
        "reflector_damping_required": results.damping,
    }


def macros(results: MeteoroidResults) -> dict:
    """The numbers the section quotes, by macro name (prefix ``Met``)."""
    one_cm, one_mm = results.examples[0], results.examples[1]
    worst = worst_rod_set(results.risk)
    # how far the unrounded reflector chain's results lie above those of the source's carried
    # digits (per cent): the single impact, the undamped and damped errors, the damping
    chain_excess = [results.facts["chain_excess_percent"][key] for key in CHAIN_RESULTS] + [
        results.facts["damping_excess_percent"]
    ]
    cords = sorted({row["diameter_m"] for row in results.risk if row["role"] == "cord"})
    return {
        "ChainExcessMinPct": f"{min(chain_excess):.0f}",
        "ChainExcessMaxPct": f"{max(chain_excess):.0f}",
        "CordDiameterMm": ", ".join(latex.fmt(diameter * 1000) for diameter in cords) or "--",
        "RmsSpeed": results.rms_speed_m_s / 1000,
        "Ratio": results.swept_area_ratio,
        "RateCoef": results.rate_per_m_s,
        "RateCoefYear": results.rate_per_m_year,
        "RateExp": results.rate_exponent,
        "MstarCoef": results.critical_mass_coefficient_g,
        "MstarExp": results.critical_mass_exponent,
        "ProbOneCm": one_cm["poisson_probability"],
        "ProbOneMm": one_mm["poisson_probability"],
        "ProbOneMmTen": results.one_mm_ten_years,
        "Life": results.mission_life_years,
        "StructExpected": results.structure_expected,
        "StructProb": results.structure_probability,
        "WorstMember": latex.escape(f"{worst['member_type']} {worst['role']}")
        if worst is not None
        else "--",
        "WorstExpected": float(worst["expected_fractures"]) if worst is not None else 0.0,
        "Damping": results.damping,
        "SourceDamping": results.source_damping,
        "PrintedLawOneCm": one_cm["printed_law_expected"],
        "PrintedLawOneMm": one_mm["printed_law_expected"],
        "UndampedError": results.pointing["undamped_error_rad"],
        "SingleImpact": results.pointing["single_impact_error_times_omega"],
        "ImpactMinutes": results.pointing["minutes_between_impacts"],
        "MaxCheck": results.largest_check_difference,
    }


def input_macros(inputs: MeteoroidInputs) -> dict:
    """The configured values the section quotes, in the units it prints them in (prefix ``Met``):
    the mean speed, the two worked examples and the reflector of Appendix C."""
    one_cm, one_mm = inputs.examples[0], inputs.examples[1]
    thin_rod_m, thick_rod_m = CURVE_DIAMETERS_M
    return {
        "MeanSpeed": inputs.environment.average_speed_m_s / 1000,
        "ExampleOneCmDiameterCm": one_cm.diameter_m * 100,
        "ExampleOneCmLengthKm": one_cm.length_m / 1000,
        "ExampleOneCmYears": one_cm.years,
        "ExampleOneMmDiameterMm": one_mm.diameter_m * 1000,
        "ExampleOneMmLengthKm": one_mm.length_m / 1000,
        "CurveThinRodMm": thin_rod_m * 1000,
        "CurveThickRodCm": thick_rod_m * 100,
        "ReflectorDiameter": inputs.impact.diameter,
        "ReflectorArealMass": inputs.impact.areal_mass,
    }


def scored_values(results: MeteoroidResults) -> list[tuple[str, float, str]]:
    """(published id, reproduced value, ledger id or "") of every scored row.

    The rows the source's own arithmetic reproduces take the values of its carried chains
    (``source_law``, ``source_chain``); the coefficients of Eqs 4, 7 and 9 come from quadrature.
    """
    u, law, chain = results.rms_speed_m_s, results.source_law, results.source_chain
    one_cm, one_mm = results.examples[0], results.examples[1]
    return [
        ("ch4-rms-speed", u / 1000, ""),
        ("ch4-density-constant", law["number_density_constant"], "met-k-rounded-speed"),
        ("ch4-ratio-exponent", results.ratio_exponent, ""),
        ("ch4-ratio-denominator", results.ratio_denominator, ""),
        ("ch4-ratio-gamma-argument", results.ratio_gamma_argument, ""),
        ("ch4-ratio", results.swept_area_ratio, ""),
        ("ch4-critical-mass-coefficient", law["critical_mass_coefficient_g"], ""),
        ("ch4-critical-mass-exponent", results.critical_mass_exponent, ""),
        ("ch4-rate-per-second", law["rate_coefficient_per_m_s"], "met-rate-exponent"),
        ("ch4-rate-per-year", results.source_rate_per_m_year, "met-rate-exponent"),
        ("ch4-rate-exponent", law["rate_exponent"], "met-rate-exponent"),
        ("ch4-probability-1cm", one_cm["printed_law_expected"], "met-probability-period"),
        ("ch4-probability-1mm", one_mm["printed_law_expected"], "met-probability-period"),
        ("ch4-flux-factor", results.quadrature_factors["flux"], ""),
        ("ch4-cylinder-factor", results.quadrature_factors["cylinder"], ""),
        ("ch4-average-speed-factor", results.quadrature_factors["average_speed"], ""),
        ("c-sheet-thickness", results.pointing["sheet_thickness_m"], ""),
        ("c-particle-diameter", results.pointing["particle_diameter_m"], ""),
        ("c-particle-mass", results.pointing["particle_mass_kg"], ""),
        ("c-particle-momentum", results.pointing["particle_momentum_ns"], ""),
        ("c-momentum-as-used", results.momentum_as_used_ns, ""),
        (
            "c-single-impact",
            chain["single_impact_error_times_omega"],
            "met-c8-rounded-momentum",
        ),
        ("c-impact-rate", chain["impact_rate_per_s"], ""),
        ("c-minutes-between-impacts", chain["minutes_between_impacts"], ""),
        ("c-impacts-in-life", chain["impacts_in_life"], ""),
        ("c-amplification", chain["life_amplification"], "met-c17-rounded-impacts"),
        ("c-undamped-coefficient", chain["undamped_error_times_omega"], "met-c8-rounded-momentum"),
        ("c-undamped-error", chain["undamped_error_rad"], "met-c8-rounded-momentum"),
        ("c-damped-impacts", chain["damped_impacts"], ""),
        ("c-damped-coefficient", chain["damped_error_coefficient"], "met-c8-rounded-momentum"),
        ("c-damping-appendix", results.source_damping, "met-c8-rounded-momentum"),
        ("c-damping-chapter", results.source_damping, "met-c8-rounded-momentum"),
    ]


def record(
    recorder: Recorder,
    results: MeteoroidResults,
    notes: Mapping[str, str],
    entries: Mapping[str, Mapping[str, str]],
) -> None:
    """Hand the scored rows (with their notes) and the ledger entries to ``recorder``."""
    rows = scored_values(results)
    stale = sorted(set(notes) - {key for key, _, _ in rows})
    if stale:
        raise ValueError(f"notes for ids that are not scored: {stale}")
    for key, value, ledger in rows:
        # a ledger entry here names the source's own procedure: it predicts the printed digits
        prediction = "digits:0.5" if ledger else ""
        recorder.value(key, value, note=notes.get(key, ""), ledger=ledger, prediction=prediction)
    for key, fields in entries.items():
        recorder.finding(key, **fields)
