"""Pointing study, attitude stability (seed 003 ch. 1): the rigid-body stability map of
Appendix D, the Mathieu instability of Sec. 5.1 and the anchor-cable dynamics of Appendix E.

Pure functions from the keys of rule `pointing_stability` (:func:`build_inputs`) and the stage's
printed values to a :class:`StabilityResults`: the scored rows with the ledger entries that
explain them, the tables as plain records, the grids and curves the figures draw, and the facts
the ledger's words are filled from. The searches behind the explanations (roots of Eq E-6 cut
to fewer digits, the mode ratio the printed P_2 implies) are here too. No file I/O, no LaTeX,
no plotting.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from lss import pointing as pt
from lss import pointing_dynamics as dynamics
from pipeline.scoring import equals_prediction, format_prediction, span_prediction
from studies.pointing_common import ScoreSheet

# The figures' resolution: Figure D-1's I_zz/I_xx axis (from, to, points) and its curves'
# I_xx/I_yy; the Mathieu chart's grid (frequency and epsilon points, integration steps per
# period); Figures E-2 to E-4's alpha points, frequency axis (from, to, points) and the
# amplification above which a resonance is cut from the plot.
RIGID_RATIO_AXIS = (1.0, 10.0, 200)
RIGID_INERTIA_RATIOS = (1.0, 1.5, 3.0)
MATHIEU_FREQUENCY_POINTS = 201
MATHIEU_EPSILON_POINTS = 41
MATHIEU_STEPS = 500
CABLE_ALPHA_POINTS = 120
CABLE_FREQUENCY_AXIS = (0.01, 10.0, 1000)
CABLE_AMPLIFICATION_CUT = 50
# Figure E-4's frequency of the second harmonic, in units of the orbital rate.
SECOND_HARMONIC = 2.0


@dataclass(frozen=True)
class StabilityInputs:
    """The block's keys that the stability appendices read (units in the names), and the
    published values as printed (id -> text)."""

    block: Mapping
    printed: Mapping[str, str]


@dataclass(frozen=True)
class StabilityResults:
    inputs: StabilityInputs
    scored: tuple[dict, ...]  # id, reproduced, ledger, prediction: in the order computed
    bands: tuple[tuple[float, float], tuple[float, float]]  # Floquet ranges of omega_y/Omega
    printed_bands: tuple[tuple[float, float], tuple[float, float]]
    participation: tuple[dict, ...]
    damping: tuple[dict, ...]
    amplification: tuple[dict, ...]
    stability_map: Mapping  # izz_grid, iyy_grid, stable (the roots of Eq D-2)
    rigid_curves: Mapping  # Figure D-1
    mathieu_chart: Mapping  # frequencies, epsilons, unstable
    cable_curves: tuple[dict, ...]  # Figures E-2 to E-4, one per harness ratio
    values: Mapping  # what the section quotes, by name
    facts: Mapping


def build_inputs(block: Mapping, printed: Mapping[str, str]) -> StabilityInputs:
    return StabilityInputs(block=block, printed=dict(printed))


def mathieu_bands(cfg: Mapping, sheet: ScoreSheet) -> dict:
    """Sec. 5.1: the unstable ranges of omega_y/Omega from Floquet multipliers, scored, with the
    explanation of the printed second range (wider than the true one, and containing it)."""
    epsilon = cfg["mathieu_epsilon_1"]
    band1, band2 = pt.instability_bands(epsilon, cfg["mathieu_band_brackets_1"])
    for key, value in (
        ("s51_mathieu_band1_low", band1[0]),
        ("s51_mathieu_band1_high", band1[1]),
        ("s51_mathieu_band2_low", band2[0]),
        ("s51_mathieu_band2_high", band2[1]),
    ):
        sheet.put(key, value)
    low, high = sheet.number("s51_mathieu_band2_low"), sheet.number("s51_mathieu_band2_high")
    wider = low < band2[0] and high > band2[1]
    # what it predicts: each computed edge lies between the printed edge and the computed
    # range's other edge (the computed range inside the printed one)
    sheet.explain(
        "s51_mathieu_band2_low", "pointing-mathieu", wider, span_prediction(low, [low, band2[1]])
    )
    sheet.explain(
        "s51_mathieu_band2_high",
        "pointing-mathieu",
        wider,
        span_prediction(high, [band2[0], high]),
    )
    return {
        "epsilon": epsilon,
        "band1": band1,
        "band2": band2,
        "perturbation1": pt.mathieu_band_perturbation(epsilon, 1),
        "perturbation2": pt.mathieu_band_perturbation(epsilon, 2),
        "band2_width_ratio": (band2[1] - band2[0]) / (high - low),
    }


def stability_map(cfg: Mapping) -> dict:
    """Rigid-body stability over the inertia plane: the roots of Eq D-2 against Eq D-10."""
    low, high = cfg["stability_map_range_1"]
    izz_grid = np.linspace(low, high, cfg["stability_map_points"])
    iyy_grid = np.linspace(low, high, cfg["stability_map_points"])
    stable = pt.rigid_body_is_stable(1.0, iyy_grid[:, None], izz_grid[None, :])
    lagrange = (izz_grid[None, :] > 1.0) & (iyy_grid[:, None] < 1.0)
    extra = stable & ~lagrange
    extra_points = [(izz_grid[j], iyy_grid[i]) for i, j in zip(*np.nonzero(extra), strict=True)]
    return {
        "izz_grid": izz_grid,
        "iyy_grid": iyy_grid,
        "stable": stable,
        "range": (low, high),
        "stable_points": int(stable.sum()),
        "extra_points": int(extra.sum()),
        "example_point": extra_points[len(extra_points) // 2] if extra_points else None,
    }


def participation_rows(cfg: Mapping, sheet: ScoreSheet) -> list[dict]:
    """App. E.3: the participation factors of Eq E-11 as printed and from the modes of Eq E-5
    solved directly, scored, with the search for the mode ratio the printed P_2 implies."""
    alpha = cfg["participation_alpha_1"]
    first_mode_ratios = cfg["participation_first_mode_ratios_1"]
    if len(first_mode_ratios) != len(cfg["participation_harness_ratios_1"]):
        raise ValueError("participation_first_mode_ratios_1 needs one l/l_a per table column")
    rows = []
    for ratio, first_ratio in zip(
        cfg["participation_harness_ratios_1"], first_mode_ratios, strict=True
    ):
        system = dynamics.CableSystem(alpha, 1 + ratio)
        direct = dynamics.participation_factors(system)
        printed_formula = dynamics.participation_factors_as_printed(alpha, 1 + ratio)
        first_formula = dynamics.participation_factors_as_printed(alpha, 1 + first_ratio)
        first_direct = dynamics.participation_factors(dynamics.CableSystem(alpha, 1 + first_ratio))
        tag = f"{ratio:g}".replace("0.", "0")
        values, _ = dynamics.modes_direct(system)
        static = float(np.sum(direct / values))
        # the mode ratio theta_a/theta that Eq E-11 needs for the printed 2nd-mode factor
        ratio2 = dynamics.mode_ratio(
            dynamics.pitch_mode_frequencies(alpha, 1 + ratio)[1], 1 + ratio
        )
        # (NaN where the table has no column at this l/l_a)
        try:
            implied = dynamics.mode_ratio_for_participation(
                alpha, 1 + ratio, sheet.number(f"appE_p2_{tag}")
            )
        except ValueError:
            implied = math.nan
        rows.append(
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
        sheet.put(f"appE_p1_{tag}", first_formula[0])
        key = f"appE_p2_{tag}"
        sheet.put(key, printed_formula[1])
        # the explanation: the printed P_2 is Eq E-11 with theta_a/theta cut to two digits
        if math.isfinite(implied):
            two_digit = dynamics.participation_factor_as_printed(
                alpha, 1 + ratio, round(implied, 2)
            )
            sheet.explain(
                key,
                "pointing-participation",
                sheet.matches(key, two_digit),
                equals_prediction(two_digit, printed_formula[1]),
            )
    return rows


def damping_rows(cfg: Mapping, sheet: ScoreSheet) -> list[dict]:
    """App. E.4: the damping amplification factors of Eq E-18 (exact roots of Eq E-6 and the
    energy form), scored, with the search over roots cut to fewer digits, and each mode's share
    P_i/sqrt(A_d,i) of the random response."""
    slip = cfg["damping_table_slip_1"]
    rows = []
    for alpha, ratio in cfg["damping_cases_1"]:
        amplification = dynamics.damping_amplification(alpha, 1 + ratio)
        energy = dynamics.damping_amplification_energy(dynamics.CableSystem(alpha, 1 + ratio))
        direct = dynamics.participation_factors(dynamics.CableSystem(alpha, 1 + ratio))
        as_printed = dynamics.participation_factors_as_printed(alpha, 1 + ratio)
        tag = f"a{alpha:g}_l{f'{ratio:.2f}'.replace('0.', '')}"
        row = {"alpha": alpha, "harness_ratio": ratio}
        for i in (1, 2):
            key = f"appE_ad{i}_{tag}"
            printed = sheet.number(key)
            row[f"ad{i}"] = amplification[i - 1]
            row[f"ad{i}_energy"] = energy[i - 1]
            row[f"ad{i}_printed"] = printed
            row[f"score{i}"] = direct[i - 1] / math.sqrt(amplification[i - 1])
            row[f"score{i}_printed_formula"] = as_printed[i - 1] / math.sqrt(amplification[i - 1])
            sheet.put(key, amplification[i - 1])
            readings = [amplification[i - 1]] + [
                dynamics.damping_amplification(alpha, 1 + ratio, digits)[i - 1]
                for digits in cfg["damping_search_digits"]
            ]
            nearest = min(readings, key=lambda value: abs(value - printed))
            row[f"ad{i}_nearest"] = nearest
            row[f"ad{i}_hits"] = sum(sheet.matches(key, value) for value in readings)
            # the explanation: rounded roots of Eq E-6, or a hand slip of the size stated
            sheet.explain(
                key,
                "pointing-damping",
                abs(printed / nearest - 1) <= slip,
                format_prediction("within", slip),
            )
        rows.append(row)
    for row in rows:
        row["rss"] = np.hypot(row["score1"], row["score2"])
        row["rss_printed_formula"] = np.hypot(
            row["score1_printed_formula"], row["score2_printed_formula"]
        )
    return rows


def damping_offsets(rows: list[dict]) -> list[dict]:
    """Printed / computed - 1 (%) of each damping case, against the exact roots (e1, e2) and
    the nearest reading (n1, n2), with how many readings give the printed digits."""
    return [
        {
            "alpha": row["alpha"],
            "harness_ratio": row["harness_ratio"],
            "e1": 100 * (row["ad1_printed"] / row["ad1"] - 1),
            "e2": 100 * (row["ad2_printed"] / row["ad2"] - 1),
            "n1": 100 * (row["ad1_printed"] / row["ad1_nearest"] - 1),
            "n2": 100 * (row["ad2_printed"] / row["ad2_nearest"] - 1),
            "hits1": row["ad1_hits"],
            "hits2": row["ad2_hits"],
        }
        for row in rows
    ]


def amplification_rows(cfg: Mapping, sheet: ScoreSheet) -> list[dict]:
    """Sec. 5.4 and Figure E-4: the amplification at the second harmonic per harness ratio,
    the shortest harness scored, with the explanation of the printed 'typical' value."""
    alpha = cfg["figure_e4_alpha_1"]
    rows = []
    for ratio in cfg["figure_harness_ratios_1"]:
        system = dynamics.CableSystem(alpha, 1 + ratio)
        rows.append(
            {
                "harness_ratio": ratio,
                "amp_2omega": dynamics.amplification_direct(system, SECOND_HARMONIC),
                "omega1": math.sqrt(dynamics.modes_direct(system)[0][0]),
                "amp_printed_formula": dynamics.amplification_as_printed(
                    alpha, 1 + ratio, SECOND_HARMONIC
                ),
            }
        )
    shortest = min(rows, key=lambda row: row["harness_ratio"])
    sheet.put("s54_amp_2omega", shortest["amp_2omega"])
    amplifications = [row["amp_2omega"] for row in rows]
    # the explanation: a 'typical' value read between the curves of Figure E-4 at 2 Omega
    sheet.explain(
        "s54_amp_2omega",
        "pointing-amp2",
        min(amplifications) <= sheet.number("s54_amp_2omega") <= max(amplifications),
        # the short-harness value is the printed round figure to within its last digit
        "digits:1",
    )
    return rows


def rigid_body_curves() -> dict:
    """Figure D-1: pitch, and roll and yaw at each of :data:`RIGID_INERTIA_RATIOS`, against
    I_zz/I_xx."""
    ratios = np.linspace(*RIGID_RATIO_AXIS)
    pitch = [pt.pitch_frequency_ratio(r) for r in ratios]
    roll_yaw = {}
    for ixx_iyy in RIGID_INERTIA_RATIOS:
        modes = [pt.roll_yaw_frequency_ratios(r, ixx_iyy) for r in ratios]
        roll_yaw[ixx_iyy] = tuple(
            [math.sqrt(max(mode[which].real, 0.0)) for mode in modes] for which in (0, 1)
        )  # (yaw, roll)
    return {"ratios": ratios, "pitch": pitch, "roll_yaw": roll_yaw}


def mathieu_chart(cfg: Mapping) -> dict:
    """The unstable tongues of theta'' + w^2 (1 + eps cos t) theta = 0 over the map's range."""
    frequencies = np.linspace(*cfg["mathieu_map_frequency_range_1"], MATHIEU_FREQUENCY_POINTS)
    epsilons = np.linspace(0.0, cfg["mathieu_map_epsilon_max_1"], MATHIEU_EPSILON_POINTS)
    traces = pt.floquet_traces(frequencies[None, :], epsilons[:, None], steps=MATHIEU_STEPS)
    return {"frequencies": frequencies, "epsilons": epsilons, "unstable": np.abs(traces) > 2}


def cable_curves(cfg: Mapping) -> tuple[dict, ...]:
    """Figures E-2 to E-4 per harness ratio: mode frequencies and shapes against alpha, and
    the amplification against frequency at Figure E-4's alpha."""
    alphas = np.logspace(*np.log10(cfg["alpha_range_1"]), CABLE_ALPHA_POINTS)
    frequencies = np.linspace(*CABLE_FREQUENCY_AXIS)
    curves = []
    for ratio in cfg["figure_harness_ratios_1"]:
        beta = 1 + ratio
        modes = np.array([dynamics.pitch_mode_frequencies(a, beta) for a in alphas])
        shapes = [[dynamics.mode_ratio(x, beta) for x in modes[:, k]] for k in (0, 1)]
        system = dynamics.CableSystem(cfg["figure_e4_alpha_1"], beta)
        amplification = np.abs([dynamics.amplification_direct(system, x) for x in frequencies])
        amplification[amplification > CABLE_AMPLIFICATION_CUT] = np.nan
        curves.append(
            {
                "harness_ratio": ratio,
                "alphas": alphas,
                "frequency_squared": modes,
                "shapes": shapes,
                "frequencies": frequencies,
                "amplification": amplification,
            }
        )
    return tuple(curves)


def run(inputs: StabilityInputs) -> StabilityResults:
    cfg = inputs.block
    sheet = ScoreSheet(inputs.printed)
    mathieu = mathieu_bands(cfg, sheet)
    rigid_map = stability_map(cfg)
    participation = participation_rows(cfg, sheet)
    damping = damping_rows(cfg, sheet)
    offsets = damping_offsets(damping)
    amplification = amplification_rows(cfg, sheet)
    printed_bands = tuple(
        (sheet.number(f"s51_mathieu_band{n}_low"), sheet.number(f"s51_mathieu_band{n}_high"))
        for n in (1, 2)
    )
    damping_agreement = max(
        max(abs(row["e1"]) for row in offsets), max(abs(row["e2"]) for row in offsets)
    )
    values = {
        "damping_agreement_percent": damping_agreement,
        "band2_width_ratio": mathieu["band2_width_ratio"],
    }
    facts = {
        "config": cfg,
        "printed": {key: sheet.text(key) for key in inputs.printed},
        "mathieu": mathieu,
        "stability_map": {k: v for k, v in rigid_map.items() if k not in ("izz_grid", "iyy_grid")},
        "map_points": len(rigid_map["izz_grid"]),
        "participation": participation,
        "first_mode_ratios": cfg["participation_first_mode_ratios_1"],
        "participation_readings": list(
            zip(participation, cfg["participation_first_mode_ratios_1"], strict=True)
        ),
        "first_ratio_by_tag": {
            f"{ratio:g}".replace("0.", "0"): first
            for ratio, first in zip(
                cfg["participation_harness_ratios_1"],
                cfg["participation_first_mode_ratios_1"],
                strict=True,
            )
        },
        "shortest_harness_ratio": min(cfg["figure_harness_ratios_1"]),
        "damping": damping,
        "damping_offsets": offsets,
        "damping_agreement_percent": damping_agreement,
        "nearest_reading_percent": max(
            max(abs(row["n1"]) for row in offsets), max(abs(row["n2"]) for row in offsets)
        ),
        "amplification": amplification,
    }
    return StabilityResults(
        inputs=inputs,
        scored=sheet.records(),
        bands=(mathieu["band1"], mathieu["band2"]),
        printed_bands=printed_bands,
        participation=tuple(participation),
        damping=tuple(damping),
        amplification=tuple(amplification),
        stability_map=rigid_map,
        rigid_curves=rigid_body_curves(),
        mathieu_chart=mathieu_chart(cfg),
        cable_curves=cable_curves(cfg),
        values=values,
        facts=facts,
    )
