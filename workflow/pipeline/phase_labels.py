"""LaTeX names of the phase-error cases, shared by the scripts of the `phase` stage."""

from pipeline import latex

CASE_TEXT = {
    "random": "random (local for side lobes)",
    "linear_uniform": r"linear $\cos 2\phi'$, uniform",
    "linear_quadratic": r"linear $\cos 2\phi'$, quadratic",
    "quadratic_quadratic": r"quadratic $\cos 2\phi'$, quadratic",
    "spherical": "spherical, quadratic",
    "scallop": "scallop, uniform",
}


def case_text(name: str) -> str:
    """The case's name in tables and legends (unknown names escaped as they are)."""
    return CASE_TEXT.get(name, latex.escape(name))
