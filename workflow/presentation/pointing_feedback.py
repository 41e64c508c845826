"""How the pointing stage's Appendix F study is shown: its table of stable gains declared as
data, the macros its caption reads and its two ledger entries, handed to the recorder.

The words are the paper's: the table's caption in ``paper/sections/pointing.tex``, the
ledger's in ``paper/ledger/pointing_feedback.yaml``.
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from pipeline import latex
from pipeline.record import Recorder
from studies.pointing_feedback import FeedbackResults

GAIN = "{:.4g}"
TABLE = latex.Table(
    columns=("g", "w1", "w2", "a_min", "f7", "a_max", "f15", "a_max_mode", "f11"),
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
        "a_min": GAIN,
        "f7": GAIN,
        "a_max": GAIN,
        "f15": GAIN,
        "a_max_mode": GAIN,
        "f11": GAIN,
    },
)


def frame(results: FeedbackResults) -> pd.DataFrame:
    """The table of stable gains, one row per damping and roll-off."""
    return pd.DataFrame(list(results.gains))


def macros(results: FeedbackResults) -> dict[str, str]:
    """The unit case the table's caption names (macros ``\\PointingFeedback...``)."""
    inputs = results.inputs
    return {
        "FeedbackInertia": f"{inputs.inertia_kg_m2:g}",
        "FeedbackCorner": f"{inputs.corner_rad_per_s:g}",
        "FeedbackModeMass": f"{inputs.mode.mass_kg_m2:g}",
        "FeedbackModeFrequency": f"{inputs.mode.frequency_rad_per_s:g}",
        "FeedbackModeDamping": f"{inputs.mode.damping_1:g}",
    }


def record(recorder: Recorder, ledger: Mapping[str, Mapping[str, str]]) -> None:
    """The study's ledger entries (it scores no published value)."""
    for key in ("pointing-feedback-mode", "pointing-feedback"):
        recorder.finding(key, **ledger[key])
