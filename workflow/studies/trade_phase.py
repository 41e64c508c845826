"""The trade study's phase-error part: the pooled Monte Carlo of the element array against
Eq. (65) of seed 003 ch. 2, and the rms phase and displacement each loss budget allows at the
grid's frequencies."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from lss import trade_montecarlo


def montecarlo_summary(cfg: Mapping[str, Any], chunks: Sequence[Mapping]) -> list[dict]:
    """Every chunk's realisations pooled at each rms phase, against Eq. (65)."""
    if sorted(c["chunk"] for c in chunks) != list(range(cfg["monte_carlo_chunks"])):
        raise ValueError("the Monte Carlo chunks do not cover 0..monte_carlo_chunks-1 once")
    elements = cfg["monte_carlo_elements_per_side"]
    rows = []
    for sigma in cfg["monte_carlo_rms_phase_rad"]:
        parts = [
            trade_montecarlo.GainSample(**s)
            for c in chunks
            for s in c["samples"]
            if s["rms_phase_rad"] == sigma
        ]
        pooled = trade_montecarlo.pool(parts)
        expected = trade_montecarlo.expected_mainlobe_gain(elements, sigma)
        error = math.sqrt(pooled.variance / pooled.trials)
        rows.append(
            {
                "rms_phase_rad": sigma,
                "trials": pooled.trials,
                "mean_gain": pooled.mean,
                "standard_error": error,
                "eq65_gain": expected,
                "z": (pooled.mean - expected) / error if error > 0 else math.nan,
                "mean_loss_db": -10.0 * math.log10(pooled.mean),
                "eq65_loss_db": -10.0 * math.log10(expected),
            }
        )
    return rows


def phase_tolerance(
    cfg: Mapping[str, Any], frequencies_hz: Sequence[float], design_frequency_hz: float
) -> list[dict]:
    """The rms phase, and rms element displacement, each loss budget allows at each frequency;
    ``at_design`` marks the design's frequency."""
    elements = cfg["monte_carlo_elements_per_side"]
    rows = []
    for budget in cfg["gain_loss_budgets_db"]:
        sigma = trade_montecarlo.largest_rms_phase(elements, budget)
        for frequency in sorted(frequencies_hz):
            rows.append(
                {
                    "loss_budget_db": budget,
                    "rms_phase_rad": sigma,
                    "frequency_hz": frequency,
                    "at_design": frequency == design_frequency_hz,
                    "rms_displacement_m": trade_montecarlo.displacement_for_phase(
                        sigma, cfg["speed_of_light_m_per_s"], frequency
                    ),
                }
            )
    return rows
