"""How the pointing chapter's moved parts are shown: their tables declared as data.

The words are the paper's: the captions in ``paper/sections/pointing.tex``, the ledger's in
``paper/ledger/pointing.yaml``, the scored rows' notes in ``paper/notes/pointing.yaml``.
"""

from __future__ import annotations

from lss import pointing as pt
from pipeline import latex

FEED_MODELS = [f"{s}_{m}" for s in pt.SHAPES for m in pt.MASS_DISTRIBUTIONS]
TABLES = {
    "atmosphere": latex.Table(
        headers={
            "altitude_km": "$h$ (km)",
            "printed": "printed $P_d$ (N/m$^2$)",
            "ussa1976": "1976 std. (N/m$^2$)",
            "ratio": "ratio",
            "implied_density": r"implied $\rho$ (kg/m$^3$)",
        },
        formats={
            "altitude_km": "{:.0f}",
            "printed": "{:.3g}",
            "ussa1976": "{:.3g}",
            "ratio": "{:.2f}",
            "implied_density": "{:.3g}",
        },
    ),
    "feeds": latex.Table(
        headers={
            "f_over_d": "$f/D$",
            "printed": "printed",
            **{f"{s}_{m}": f"{s[:5]}., {m[:4]}." for s in pt.SHAPES for m in pt.MASS_DISTRIBUTIONS},
        },
        formats={"f_over_d": "{:g}", "printed": "{:g}", **{c: "{:.4f}" for c in FEED_MODELS}},
    ),
    "thermal": latex.Table(
        columns=("f_over_d", "support_over_d", "sphere", "paraboloid", "exact_1e3", "printed"),
        headers={
            "f_over_d": "$f/D$",
            "support_over_d": r"$\ell/D$",
            "sphere": "sphere",
            "paraboloid": "paraboloid",
            "exact_1e3": "exact geometry",
            "printed": "printed",
        },
        formats={
            "f_over_d": "{:g}",
            "support_over_d": "{:.4f}",
            "sphere": "{:.4f}",
            "paraboloid": "{:.4f}",
            "exact_1e3": "{:.4f}",
            "printed": "{:g}",
        },
    ),
}
# The chapter's ledger entries whose words are templates (paper/ledger/pointing.yaml).
LEDGER_IDS = (
    "pointing-penumbra-fraction",
    "pointing-omega-table",
    "pointing-atmosphere",
    "pointing-cm",
    "pointing-solar-cap",
    "pointing-moment-table",
    "pointing-crossover",
    "pointing-feed-mass",
    "pointing-eq53-omega",
    "pointing-eq59-ps",
    "pointing-anchor",
    "pointing-roll-factor",
    "pointing-feed-supports",
)
