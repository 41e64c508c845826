"""Pointing study, Appendix F: the gains that keep integral feedback stable, without and with
second-order roll-off and with one structural mode (seed 003, ch. 1).

Pure functions from the ``feedback_*`` keys of the config block (:func:`build_inputs`) to a
:class:`FeedbackResults`: the table of stable gains as plain records, the loop-gain peak of
Eq F-10 and the facts the ledger's words are filled from. No file I/O, no LaTeX.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from lss import pointing_dynamics as dynamics

# The gain, in units of the least stable gain (Eq F-7), at which the error peak of Eq F-4 is
# compared with its approximation 1/(A w0 g): a gain well inside the stable window.
PEAK_GAIN_OVER_LOWER_BOUND = 100


@dataclass(frozen=True)
class StructuralMode:
    """One structural mode of the impedance of Eq F-8."""

    mass_kg_m2: float
    frequency_rad_per_s: float
    damping_1: float

    def as_tuple(self) -> tuple[float, float, float]:
        """(I_i, w_i, g_i), the form `lss.pointing_dynamics` takes."""
        return (self.mass_kg_m2, self.frequency_rad_per_s, self.damping_1)


@dataclass(frozen=True)
class FeedbackInputs:
    inertia_kg_m2: float
    corner_rad_per_s: float
    dampings_1: tuple[float, ...]
    rolloffs_rad_per_s: tuple[tuple[float, float], ...]
    mode: StructuralMode


@dataclass(frozen=True)
class FeedbackResults:
    inputs: FeedbackInputs
    # one record per damping (no roll-off, w1 = w2 = inf) followed by one per roll-off
    gains: tuple[dict, ...]
    modal_gain_bound: float
    loop_gain_exact: float
    loop_gain_approximate: float
    integral_form_stable: bool
    lead_form_stable: bool
    facts: Mapping


def build_inputs(block: Mapping) -> FeedbackInputs:
    """The study's inputs from the ``feedback_*`` keys of the ``pointing`` block."""
    return FeedbackInputs(
        inertia_kg_m2=block["feedback_inertia_kg_m2"],
        corner_rad_per_s=block["feedback_corner_rad_per_s"],
        dampings_1=tuple(block["feedback_damping_1"]),
        rolloffs_rad_per_s=tuple(tuple(pair) for pair in block["feedback_rolloffs_rad_per_s"]),
        mode=StructuralMode(
            mass_kg_m2=block["feedback_mode_mass_kg_m2"],
            frequency_rad_per_s=block["feedback_mode_frequency_rad_per_s"],
            damping_1=block["feedback_mode_damping_1"],
        ),
    )


def gain_window(
    inputs: FeedbackInputs, damping: float, rolloff: tuple[float, float] | None
) -> dict:
    """The stable gains at one damping ``g`` and roll-off (w1, w2) (None: no roll-off), from
    the roots of Eq F-2, rigid and with the structural mode, beside Eqs F-7, F-11 and F-15."""
    inertia, corner, mode = inputs.inertia_kg_m2, inputs.corner_rad_per_s, inputs.mode.as_tuple()
    low, high = dynamics.stable_gain_range(inertia, corner, damping, rolloff)
    _, high_mode = dynamics.stable_gain_range(inertia, corner, damping, rolloff, mode=mode)
    if rolloff is None:
        peak, peak_approx = dynamics.peak_error(
            inertia, PEAK_GAIN_OVER_LOWER_BOUND * low, corner, damping
        )
        peak_ratio = peak / peak_approx
    else:
        peak_ratio = math.nan
    return {
        "g": damping,
        "w1": math.inf if rolloff is None else rolloff[0],
        "w2": math.inf if rolloff is None else rolloff[1],
        "a_min": low,
        "a_max": high,
        "f7": dynamics.lower_gain_bound(inertia, corner, damping),
        "f15": math.inf if rolloff is None else dynamics.upper_gain_bound(inertia, rolloff),
        "a_max_mode": high_mode,
        "f11": dynamics.modal_gain_bound(mode),
        "peak_ratio": peak_ratio,
    }


def run(inputs: FeedbackInputs) -> FeedbackResults:
    gains = []
    for damping in inputs.dampings_1:
        gains.append(gain_window(inputs, damping, None))
        gains.extend(gain_window(inputs, damping, rolloff) for rolloff in inputs.rolloffs_rad_per_s)
    mode = inputs.mode.as_tuple()
    modal_bound = dynamics.modal_gain_bound(mode)
    loop_exact, loop_approx = dynamics.loop_gain_peak(
        inputs.inertia_kg_m2, modal_bound, inputs.corner_rad_per_s, inputs.dampings_1[0], mode
    )
    integral_stable, lead_stable = dynamics.simple_forms_unstable(
        inputs.inertia_kg_m2, inputs.corner_rad_per_s, inputs.corner_rad_per_s
    )
    facts = {
        "mode": inputs.mode,
        "modal_gain_bound": modal_bound,
        "loop_gain_exact": loop_exact,
        "loop_gain_approximate": loop_approx,
        "without_rolloff": [row for row in gains if not math.isfinite(row["w1"])],
        "with_rolloff": [row for row in gains if math.isfinite(row["w1"])],
        "integral_form_stable": integral_stable,
        "lead_form_stable": lead_stable,
    }
    return FeedbackResults(
        inputs=inputs,
        gains=tuple(gains),
        modal_gain_bound=modal_bound,
        loop_gain_exact=loop_exact,
        loop_gain_approximate=loop_approx,
        integral_form_stable=integral_stable,
        lead_form_stable=lead_stable,
        facts=facts,
    )
