"""Imperfection study: displacement error of a beam with an imperfect bending stiffness
(seed 000 App. A, Eqs 2.3-2.4 and A.1-A.22).

Pure functions from the stage's inputs (:func:`build_inputs` of the config block) to an
:class:`ImperfectionResults`: the worst step over its width for both supports and the three
sets of step conditions, the printed closed forms checked symbolically
(:mod:`studies.imperfection_printed`), the sinusoid to first order and exactly, the worst
stiffness distribution of a given amplitude, tables as plain records, the curves the figures
draw and the facts the ledger's words are filled from. No file I/O, no LaTeX, no plotting.

Lengths are in units of the half-span L, errors eps = w0 - w in units of Q0 L^4/(E0 I0).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import sympy as sp

from lss import imperfection
from studies.imperfection_printed import PrintedForms, printed_forms

SIMPLY_SUPPORTED, CLAMPED = imperfection.SUPPORTS
# The two mechanically posed sets of step conditions compared for both supports; the thesis's
# printed clamped condition (Eq A.12f, continuity "a12f") is solved for the clamped beam alone.
COMPARED = ("beam", "thesis")
# Readings of "the maximum displacement error" searched for the sinusoid's peak (Figs A-7 to
# A-10), keys of lss.imperfection.sine_peak_search; eps = w0 - w, so the thesis's Eq A.21 sign
# (eps = delta w1 = w - w0) has its signed maximum where eps has its minimum.
PEAK_READINGS = ("first_order_abs", "first_order_min", "first_order_max", "exact_abs")
# |x/L - 1| below which a peak rounds to the printed x/L = 1.00
AT_CENTRE = 5e-3
# Stiffness sets of the worst distribution: stiffening only (the thesis's sign), either sign.
STIFFER_ONLY, EITHER_SIGN = (0, 1), (-1, 1)


@dataclass(frozen=True)
class ImperfectionInputs:
    """The stage's inputs (config block ``imperfection``)."""

    delta: float  # relative amplitude of the EI imperfection
    figure_alphas: tuple[float, ...]  # step half-widths of Figures A-1 to A-5 (units of L)
    sine_half_waves: tuple[int, ...]  # half-wave counts n of Figures
    delta_sweep: tuple[float, ...]  # amplitudes of the exact against first-order sweep
    alpha_grid_points: int  # grid of the worst-step search
    profile_points: int  # points per plotted curve and per sine-peak search
    alpha_sweep_points: int  # step widths of the alpha sweep
    stiffness_profile_points: int  # points of the stiffness profiles over 0 <= x <= 2L
    local_peak_alpha: float  # step half-width of the clamped error's local maximum (units of L)

    @property
    def ratio(self) -> float:
        """delta / (1 + delta): the error law of Eqs 2.4-2.6."""
        return self.delta / (1 + self.delta)

    @property
    def shown_alpha(self) -> float:
        """The figure width the ledger and the section quote (the second plotted)."""
        return self.figure_alphas[1]


def build_inputs(cfg: Mapping) -> ImperfectionInputs:
    """The typed inputs of the config block ``imperfection``."""
    return ImperfectionInputs(
        delta=float(cfg["delta_1"]),
        figure_alphas=tuple(float(a) for a in cfg["figure_alphas_1"]),
        sine_half_waves=tuple(int(n) for n in cfg["sine_half_waves"]),
        delta_sweep=tuple(float(d) for d in cfg["delta_sweep_1"]),
        alpha_grid_points=int(cfg["alpha_grid_points"]),
        profile_points=int(cfg["profile_points"]),
        alpha_sweep_points=int(cfg["alpha_sweep_points"]),
        stiffness_profile_points=int(cfg["stiffness_profile_points"]),
        local_peak_alpha=float(cfg["ledger_local_peak_alpha_1"]),
    )


@dataclass(frozen=True)
class Curve:
    """One plotted curve: ``y`` against ``x`` (x/L, or x/2L for the stiffness profiles)."""

    x: np.ndarray
    y: np.ndarray


@dataclass(frozen=True)
class ImperfectionResults:
    inputs: ImperfectionInputs
    uniform_centre: Mapping[str, float]  # w0(L), units Q0 L^4/(E0 I0), by support
    uniform_coefficients: Mapping[str, tuple[float, ...]]  # w0(x) polynomial coefficients
    worst: Mapping[tuple[str, str], imperfection.WorstStep]  # by (support, continuity)
    printed: PrintedForms  # the printed closed forms, checked symbolically
    alpha_sweep: Mapping[str, np.ndarray]  # column -> values across alpha (normalised error)
    continuity_difference: Mapping[str, float]  # largest |thesis - beam| over alpha, by support
    continuity_difference_alpha: Mapping[str, float]  # where it is largest
    step_rows: tuple[dict, ...]  # normalised largest errors at the figure alphas
    shown_jumps: Mapping[str, Mapping[str, float]]  # Eqs 2.3's jumps at the shown alpha
    beam_jumps: float  # largest jump that beam-theory conditions leave (round-off)
    a12f_moment_jump: float  # moment jump of Eq A.12f's solve at its worst alpha, Q0 L^2
    shown_errors: Mapping[str, float]  # normalised largest error at the shown alpha
    clamped_local_peak: float  # beam-theory clamped normalised error at local_peak_alpha
    sine_rows: tuple[dict, ...]  # the sinusoid by half-wave count
    delta_sweep_rows: tuple[dict, ...]  # exact against first order across delta
    distributions: Mapping[tuple[str, tuple[int, int]], imperfection.WorstDistribution]
    distribution_rows: tuple[dict, ...]
    step_profiles: Mapping[tuple[str, str, float], Curve]  # normalised error, Figs
    step_markers: Mapping[float, Curve]  # the simply supported error at the step, by alpha
    printed_profiles: Mapping[float, Curve]  # printed Eqs A.14a-b by alpha
    stiffness_profiles: Mapping[str, Mapping[float, Curve]]  # "step" by alpha, "sine" by n
    sine_profiles: Mapping[int, tuple[Curve, Curve]]  # (first order, exact / delta) by n

    # --- derived values the tables, macros, scored rows and words share

    def normalised(self, support: str, continuity: str) -> float:
        """The worst step's error in units of delta/(1+delta) Q0 L^4/(E0 I0)."""
        return self.worst[(support, continuity)].error / self.inputs.ratio

    def normalised_of_w0(self, support: str, continuity: str) -> float:
        """The worst step's error in units of w0(L) delta/(1+delta)."""
        return self.normalised(support, continuity) / self.uniform_centre[support]

    @property
    def largest_sine(self) -> dict:
        """The sinusoid with the largest first-order error (Eq A.22: n = 1 in the thesis)."""
        return max(self.sine_rows, key=lambda row: row["first_order_max"])

    @property
    def first_over_exact_percent(self) -> float:
        row = self.largest_sine
        return 100 * (float(row["first_order_max"]) / float(row["exact_max_per_delta"]) - 1)

    @property
    def inner_peak_waves(self) -> list[int]:
        """Half-wave counts whose first-order peak lies inside the half-span."""
        return [row["n"] for row in self.sine_rows if abs(row["first_order_x"] - 1.0) > AT_CENTRE]

    @property
    def centre_peak_waves(self) -> list[int]:
        inner = self.inner_peak_waves
        return [n for n in self.inputs.sine_half_waves if n not in inner]

    @property
    def opposite_sign_waves(self) -> list[int]:
        """Half-wave counts whose centre error has the sign opposite to the largest's."""
        reference = float(self.largest_sine["first_order_centre"])
        return [row["n"] for row in self.sine_rows if row["first_order_centre"] * reference < 0]

    @property
    def centre_waves_by_reading(self) -> dict[str, list[int]]:
        """For each reading of "the maximum error", the half-wave counts it puts at x = L."""
        return {
            reading: [
                row["n"] for row in self.sine_rows if abs(row[f"x_{reading}"] - 1.0) <= AT_CENTRE
            ]
            for reading in PEAK_READINGS
        }

    @property
    def any_reading_at_centre(self) -> bool:
        """Whether one reading puts every peak at x = L, as the thesis says."""
        waves = set(self.inputs.sine_half_waves)
        return any(set(ns) == waves for ns in self.centre_waves_by_reading.values())

    @property
    def thesis_ordering(self) -> bool:
        """The thesis's order of the largest errors: s.s. step > clamped step > clamped sine."""
        sine = float(self.largest_sine["exact_max_per_delta"]) * self.inputs.delta
        simply = abs(self.worst[(SIMPLY_SUPPORTED, "beam")].error)
        return simply > abs(self.worst[(CLAMPED, "beam")].error) > sine

    def distribution_gain(self, support: str, values: tuple[int, int]) -> float:
        """|worst distribution's centre error| over the full-width (beam) step's."""
        return (
            abs(self.distributions[(support, values)].error) / self.worst[(support, "beam")].error
        )


def normalised_step_error(
    support: str, delta: float, alpha: float, continuity: str, x: np.ndarray
) -> np.ndarray:
    """eps * 24 (1 + delta) / delta: the normalisation of the thesis's figures."""
    return (
        imperfection.solve_step(support, delta, alpha, continuity).error(x)
        * 24
        * (1 + delta)
        / delta
    )


def _normalised_max(
    inputs: ImperfectionInputs, w0: Mapping[str, float], support: str, continuity: str, alpha: float
) -> float:
    """The largest error at width ``alpha`` in units of w0(L) delta/(1+delta)."""
    error = imperfection.max_error_coefficient(support, inputs.delta, alpha, continuity=continuity)
    return error / (w0[support] * inputs.ratio)


def worst_steps(inputs: ImperfectionInputs) -> dict[tuple[str, str], imperfection.WorstStep]:
    """Worst step over alpha, both supports and both compared conditions, and Eq A.15 the
    thesis's way: the clamped step solved with Eq A.12f's B1 = B2."""
    delta, grid = inputs.delta, inputs.alpha_grid_points
    worst = {
        (s, c): imperfection.worst_step(s, delta, c, grid)
        for s in imperfection.SUPPORTS
        for c in COMPARED
    }
    worst[(CLAMPED, "a12f")] = imperfection.worst_step(CLAMPED, delta, "a12f", grid)
    return worst


def alpha_sweep(inputs: ImperfectionInputs, w0: Mapping, printed: PrintedForms) -> dict:
    """The normalised largest error across alpha, per support and set of conditions."""
    alphas = np.linspace(0.0, 1.0, inputs.alpha_sweep_points)
    sweep = {"alpha": alphas}
    for support in imperfection.SUPPORTS:
        for continuity in COMPARED:
            sweep[f"{support}_{continuity}"] = [
                _normalised_max(inputs, w0, support, continuity, a) for a in alphas
            ]
    sweep[f"{CLAMPED}_a12f"] = [_normalised_max(inputs, w0, CLAMPED, "a12f", a) for a in alphas]
    sweep["clamped_printed_A14b"] = printed.centre_by_alpha(alphas) + 0 * alphas
    return sweep


def step_rows(inputs: ImperfectionInputs, w0: Mapping, printed: PrintedForms) -> list[dict]:
    """Normalised largest errors (and where) at the figure alphas."""
    rows = []
    for alpha in inputs.figure_alphas:
        row = {"alpha": alpha}
        for support in imperfection.SUPPORTS:
            for continuity in COMPARED:
                solution = imperfection.solve_step(support, inputs.delta, alpha, continuity)
                peak = imperfection.step_error_maximum(solution)
                row[f"{support}_{continuity}"] = peak.magnitude / (w0[support] * inputs.ratio)
                row[f"{support}_{continuity}_x"] = peak.x_over_l
        row["clamped_printed"] = float(printed.centre_by_alpha(alpha))
        rows.append(row)
    return rows


def sine_rows(inputs: ImperfectionInputs, printed: PrintedForms) -> list[dict]:
    """The clamped sinusoid by half-wave count: first order (the thesis's method) and exact,
    and where the peak lies under each reading of "the maximum displacement error"."""
    delta, points = inputs.delta, inputs.profile_points
    rows = []
    for n in inputs.sine_half_waves:
        first = imperfection.sine_error_maximum(CLAMPED, None, n, points)
        first_centre = float(imperfection.sine_first_order_error(CLAMPED, n, np.array([1.0]))[0])
        exact = imperfection.sine_error_maximum(CLAMPED, delta, n, points)
        peaks = imperfection.sine_peak_search(CLAMPED, delta, n, points)
        rows.append(
            {
                "n": n,
                "first_order_max": first.magnitude,
                "first_order_x": first.x_over_l,
                "first_order_centre": first_centre,
                "symbolic_centre": printed.sine_centre_symbolic[n],
                "printed_A20_centre": printed.sine_centre_printed[n],
                "exact_max_per_delta": exact.magnitude / delta,
                "exact_x": exact.x_over_l,
                "exact_over_first": exact.magnitude / delta / first.magnitude,
                **{f"x_{reading}": peaks[reading].x_over_l for reading in PEAK_READINGS},
            }
        )
    return rows


def delta_sweep_rows(inputs: ImperfectionInputs) -> list[dict]:
    """Exact against first-order sinusoid error across delta (first configured n), with the
    full-width clamped step beside it."""
    n = inputs.sine_half_waves[0]
    first = imperfection.sine_error_maximum(CLAMPED, None, n, inputs.profile_points).magnitude
    rows = []
    for delta in inputs.delta_sweep:
        exact = imperfection.sine_error_maximum(CLAMPED, delta, n, inputs.profile_points).magnitude
        rows.append(
            {
                "delta": delta,
                "n": n,
                "exact_max_per_delta": exact / delta,
                "first_order_max_per_delta": first,
                "first_order_rel_error": first / (exact / delta) - 1,
                "step_clamped_per_delta": imperfection.max_error_coefficient(CLAMPED, delta)
                / delta,
            }
        )
    return rows


def distribution_rows(
    inputs: ImperfectionInputs, distributions: Mapping, worst: Mapping, w0: Mapping
) -> list[dict]:
    """The worst distributions against the full-width step, and their k under both laws."""
    delta = inputs.delta
    rows = []
    for (support, values), found in distributions.items():
        rows.append(
            {
                "support": support,
                "values": values,
                "bands": found.bands,
                "error_over_w0": abs(found.error) / w0[support],
                "over_step": abs(found.error) / worst[(support, "beam")].error,
                "first_order_over_w0": abs(found.first_order) / w0[support],
                "k_stiffening_law": abs(found.error) / inputs.ratio,
                "k_tolerance_law": abs(found.error) / (delta / (1 - delta)),
            }
        )
    return rows


def profiles(inputs: ImperfectionInputs, printed: PrintedForms) -> dict:
    """The curves of the figures: normalised step errors, the printed clamped profile, the
    stiffness distributions and the sinusoid's first-order and exact errors."""
    delta = inputs.delta
    x = np.linspace(0.0, 1.0, inputs.profile_points)
    steps, markers = {}, {}
    for alpha in inputs.figure_alphas:
        for support in imperfection.SUPPORTS:
            for continuity in COMPARED:
                y = normalised_step_error(support, delta, alpha, continuity, x)
                steps[(support, continuity, alpha)] = Curve(x, y)
        # the marker at the step of Figure A-1
        at_step = np.array([1 - alpha])
        y = normalised_step_error(SIMPLY_SUPPORTED, delta, alpha, "beam", at_step)
        markers[alpha] = Curve(at_step, y)
    printed_profiles = {a: Curve(x, printed.clamped_profile(a, x)) for a in inputs.figure_alphas}
    whole = np.linspace(0.0, 2.0, inputs.stiffness_profile_points)
    stiffness = {"step": {}, "sine": {}}
    for alpha in inputs.figure_alphas:
        # full beam 0..2L: the half-beam stiffness mirrored about the centre
        half = imperfection.step_stiffness(1.0, delta, alpha, 1.0)
        stiffness["step"][alpha] = Curve(whole / 2, half(np.minimum(whole, 2.0 - whole)))
    for n in inputs.sine_half_waves:
        stiffness["sine"][n] = Curve(
            whole / 2, imperfection.sine_stiffness(1.0, delta, n, 1.0)(whole)
        )
    sines = {
        n: (
            Curve(x, imperfection.sine_first_order_error(CLAMPED, n, x)),
            Curve(x, imperfection.sine_error(CLAMPED, delta, n, x) / delta),
        )
        for n in inputs.sine_half_waves
    }
    return {
        "step_profiles": steps,
        "step_markers": markers,
        "printed_profiles": printed_profiles,
        "stiffness_profiles": stiffness,
        "sine_profiles": sines,
    }


def run(inputs: ImperfectionInputs) -> ImperfectionResults:
    """The whole study at ``inputs``."""
    delta = inputs.delta
    w0 = {s: float(imperfection.uniform_deflection(s, 1.0)) for s in imperfection.SUPPORTS}
    worst = worst_steps(inputs)
    printed = printed_forms(inputs.sine_half_waves)
    sweep = alpha_sweep(inputs, w0, printed)
    gaps = {
        s: np.abs(np.asarray(sweep[f"{s}_thesis"]) - np.asarray(sweep[f"{s}_beam"]))
        for s in imperfection.SUPPORTS
    }
    shown = inputs.shown_alpha
    beam_jumps = max(
        abs(value)
        for s in imperfection.SUPPORTS
        for a in inputs.figure_alphas
        for value in imperfection.solve_step(s, delta, a, "beam").interface_jumps().values()
    )
    a12f_alpha = worst[(CLAMPED, "a12f")].alpha
    distributions = {
        (s, values): imperfection.worst_distribution(s, delta, values)
        for s in imperfection.SUPPORTS
        for values in (STIFFER_ONLY, EITHER_SIGN)
    }
    return ImperfectionResults(
        inputs=inputs,
        uniform_centre=w0,
        uniform_coefficients={
            s: imperfection.uniform_coefficients(s) for s in imperfection.SUPPORTS
        },
        worst=worst,
        printed=printed,
        alpha_sweep=sweep,
        continuity_difference={s: float(np.max(gaps[s])) for s in imperfection.SUPPORTS},
        continuity_difference_alpha={
            s: float(sweep["alpha"][np.argmax(gaps[s])]) for s in imperfection.SUPPORTS
        },
        step_rows=tuple(step_rows(inputs, w0, printed)),
        shown_jumps={
            s: imperfection.solve_step(s, delta, shown, "thesis").interface_jumps()
            for s in imperfection.SUPPORTS
        },
        beam_jumps=beam_jumps,
        a12f_moment_jump=imperfection.solve_step(
            CLAMPED, delta, a12f_alpha, "a12f"
        ).interface_jumps()["moment"],
        shown_errors={
            f"{s}_{c}": _normalised_max(inputs, w0, s, c, shown)
            for s in imperfection.SUPPORTS
            for c in COMPARED
        },
        clamped_local_peak=_normalised_max(inputs, w0, CLAMPED, "beam", inputs.local_peak_alpha),
        sine_rows=tuple(sine_rows(inputs, printed)),
        delta_sweep_rows=tuple(delta_sweep_rows(inputs)),
        distributions=distributions,
        distribution_rows=tuple(distribution_rows(inputs, distributions, worst, w0)),
        **profiles(inputs, printed),
    )


def _worst_facts(results: ImperfectionResults, support: str, continuity: str) -> dict:
    found = results.worst[(support, continuity)]
    return {
        "alpha": found.alpha,
        "x_over_l": found.x_over_l,
        "error": found.error,
        "k": results.normalised(support, continuity),
        "k_of_w0": results.normalised_of_w0(support, continuity),
    }


def _constants(differ: Mapping) -> list[dict]:
    return [
        {"name": name, "solved": sp.sstr(solved), "printed": sp.sstr(printed)}
        for name, (solved, printed) in differ.items()
    ]


def ledger_facts(results: ImperfectionResults) -> dict:
    """The computed facts the ledger's and the notes' words are filled from (expressions as
    sympy prints them)."""
    inputs, printed = results.inputs, results.printed
    worst = {
        support: {c: _worst_facts(results, support, c) for c in COMPARED}
        for support in imperfection.SUPPORTS
    }
    worst[CLAMPED]["a12f"] = _worst_facts(results, CLAMPED, "a12f")
    clamped_beam = results.worst[(CLAMPED, "beam")]
    largest = results.largest_sine
    return {
        "delta": inputs.delta,
        "waves": list(inputs.sine_half_waves),
        "shown_alpha": inputs.shown_alpha,
        "local_peak_alpha": inputs.local_peak_alpha,
        "worst": worst,
        "shown_jumps": results.shown_jumps,
        "shown": results.shown_errors,
        "continuity_difference": results.continuity_difference,
        "continuity_difference_alpha": results.continuity_difference_alpha,
        "clamped_local_peak": results.clamped_local_peak,
        "a12f_moment_jump": results.a12f_moment_jump,
        "a12f_overstates_percent": 100
        * (results.worst[(CLAMPED, "a12f")].error / clamped_beam.error - 1),
        "simply_supported_print_matches": printed.simply_supported_print_matches,
        "a12f_reproduces_print": printed.a12f_reproduces_print,
        "a12f_centre": sp.sstr(printed.a12f_centre),
        "a12f_alpha": sp.sstr(printed.a12f_alpha),
        "a12f_peak": sp.sstr(printed.a12f_peak),
        "clamped_thesis_centre": sp.sstr(printed.centre_errors[(CLAMPED, "thesis")]),
        "clamped_thesis_outer": sp.sstr(printed.clamped_thesis_outer),
        "clamped_printed_outer": sp.sstr(printed.clamped_printed_outer),
        "clamped_constants_that_differ": _constants(printed.clamped_constants_that_differ),
        "simply_supported_constants_that_differ": _constants(
            printed.simply_supported_constants_that_differ
        ),
        "printed_alpha": printed.printed_alpha,
        "printed_peak": printed.printed_peak,
        "printed_curvature_jump": printed.printed_residuals["curvature"],
        "stiffer_clamped_gain_percent": 100
        * (results.distributions[(CLAMPED, STIFFER_ONLY)].error / clamped_beam.error - 1),
        "either_sign_percent": 100 * (results.distribution_gain(SIMPLY_SUPPORTED, EITHER_SIGN) - 1),
        "sine_rows": list(results.sine_rows),
        "largest_n": int(largest["n"]),
        "largest_exact": float(largest["exact_max_per_delta"]),
        "inner_waves": results.inner_peak_waves,
        "centre_waves": results.centre_peak_waves,
        "opposite_waves": results.opposite_sign_waves,
        "any_reading_at_centre": results.any_reading_at_centre,
        "centre_waves_by_reading": results.centre_waves_by_reading,
        "first_over_exact_percent": results.first_over_exact_percent,
        "delta_sweep": list(results.delta_sweep_rows),
    }
