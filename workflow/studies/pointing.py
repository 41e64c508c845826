"""Pointing study, the chapter (seed 003 ch. 1 without Appendix C): the parts moved out of the
chapter's adapter so far, as pure functions of the rule's keys and the stage's score sheet.

Appendix A: the differential strain per unit pointing error of the feed supports
(:func:`thermal_study`). Each function scores its rows on the chapter's
:class:`studies.pointing_common.ScoreSheet` (in the order the chapter computes them) and returns
its table as plain records and the facts its ledger entry is filled from. No file I/O, no LaTeX.
"""

from __future__ import annotations

from collections.abc import Mapping

from lss import pointing as pt
from studies.pointing_common import ScoreSheet

# The published ids' tags of the chapter's focal ratios (f/D = 0.5 is "05").
FOCAL_RATIO_TAGS = {0.5: "05", 1.0: "10", 2.0: "20"}
# The differential strain at which the exact two-support geometry is compared with Eq A-2's
# small-strain limit: a strain well above any thermal one.
THERMAL_CHECK_STRAIN = 1e-3


def focal_ratio_tag(focal_ratio: float) -> str:
    return FOCAL_RATIO_TAGS.get(focal_ratio, f"{focal_ratio:g}".replace(".", ""))


def thermal_study(block: Mapping, sheet: ScoreSheet) -> tuple[list[dict], dict]:
    """Appendix A: Delta eps/theta of supports from the rim to the focus of a sphere of radius
    2f and of a paraboloid (Eq A-2), the exact two-support geometry, and the allowable strain
    of the example; scores the table's entries (the configured support shape) and the
    allowable strain. Returns the table's rows and the facts of its ledger entry."""
    shape = block["feed_support_shape"]
    rows = []
    for focal_ratio in block["focal_ratios_1"]:
        exact = THERMAL_CHECK_STRAIN / pt.thermal_pointing_error_exact(
            focal_ratio, THERMAL_CHECK_STRAIN, shape
        )
        rows.append(
            {
                "f_over_d": focal_ratio,
                "sphere": pt.strain_per_pointing_error(focal_ratio, "sphere"),
                "paraboloid": pt.strain_per_pointing_error(focal_ratio, "paraboloid"),
                "exact_1e3": exact,
                "printed": sheet.number(f"appA_ratio_{focal_ratio_tag(focal_ratio)}"),
                "support_over_d": pt.feed_support_length(focal_ratio, shape),
            }
        )
        sheet.put(
            f"appA_ratio_{focal_ratio_tag(focal_ratio)}",
            pt.strain_per_pointing_error(focal_ratio, shape),
        )
    sheet.put(
        "appA_allowable",
        block["allowable_pointing_error_rad"]
        * pt.strain_per_pointing_error(block["control_focal_ratio_1"], shape),
    )
    return rows, {"thermal": rows, "feed_support_shape": shape}
