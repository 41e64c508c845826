"""design_loads.json, the compressive design loads per member type (CONTRIBUTING.md,
"Interfaces"), as a plain record.

The reproduction's loads stage and the design's structure analysis
(:mod:`studies.design_structure`) build it with the same function. No file I/O.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from lss import loads as loads_lib

# Table C-11's row that gives the thesis's worst compression of each member type (sec. 4.3.2).
THESIS_CASE_ROWS = {"stick": "stick_min", "cross": "cross_min", "diagonal": "diag_min"}


def design_loads_record(
    *,
    convention: str,
    thesis_factor: float,
    exact_factor: float,
    thesis_worst_n: Mapping[str, float],
    exact_worst_n: Mapping[str, float],
    spin_rate_rad_s: float,
    thrust_n: float,
) -> dict[str, Any]:
    """design_loads.json: the convention in force, with both conventions under ``variants``.

    ``thesis_worst_n`` and ``exact_worst_n`` are the most compressive (negative) forces per
    member type of the thesis's cases and of the exact envelope."""
    variants = {
        "thesis": loads_lib.design_loads("thesis", thesis_factor, thesis_worst_n, exact_worst_n),
        "exact": loads_lib.design_loads("exact", exact_factor, thesis_worst_n, exact_worst_n),
    }
    design = dict(variants[convention])
    design["variants"] = variants
    design["spin_rate_rad_s"] = spin_rate_rad_s
    design["thrust_n"] = thrust_n
    return design
