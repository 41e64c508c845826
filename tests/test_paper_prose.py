"""The report's prose types no number that the configuration or a computation holds.

A number in `paper/sections/*.tex` is either a macro (written by the stage from its inputs and
results, so that it follows them) or one of the sources' own names for things: equation, table,
figure, section, appendix and chapter numbers, the numbering of nodes, members, modes and
cases, the reports' designations and years. Mathematics (inline formulas, equation and table
environments) is left to the formulas. What is left after taking those out must hold no digit.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SECTIONS = sorted((ROOT / "paper" / "sections").glob("*.tex"))

# Environments whose content is mathematics, tables or figures, not prose.
NOT_PROSE_ENVIRONMENTS = (
    "equation",
    "equation*",
    "align",
    "align*",
    "tabular",
    "longtable",
    "table",
    "figure",
)
# Commands whose argument is a name, a path or a heading, not prose.
NAME_COMMANDS = (
    "label",
    "ref",
    "eqref",
    "pageref",
    "input",
    "include",
    "includegraphics",
    "texttt",
    "url",
    "cite",
    "section",
    "subsection",
    "subsubsection",
    "paragraph",
    "part",
    "hyperref",
)
# How the sources number their things, followed by the number (ranges and lists included):
# the number names something, it states no quantity.
NUMBERED = (
    r"(?:Eqs?|[Ee]quations?|Tables?|Figs?|Figures?|[Ss]ecs?|[Ss]ections?|App|Appendix|Appendices"
    r"|Chapters?|ch|[Ss]eed|Items?|[Nn]odes?|[Mm]embers?|[Mm]odes?|[Cc]ases?|[Rr]ows?"
    r"|[Cc]olumns?|[Ss]teps?|[Pp]oints?|[Nn]otes?|[Pp]ages?|[Pp]arts?|[Ll]evels?|[Tt]ests?"
    r"|[Ee]ntr(?:y|ies)|[Cc]ells?|[Ss]pecimens?|[Ss]trips?|[Bb]ooms?)"
)
ONE_NUMBER = r"[A-Z]?[.-]?\d+(?:[.-]\d+)*[a-z]?"
NUMBER_LIST = rf"{ONE_NUMBER}(?:(?:[\s~]*(?:--|-|,|and|to|or)[\s~]*)(?:{ONE_NUMBER}|[a-z]\b))*"
# The reports' designations (NASA TN D-3173, CR-165744, SP-8013), the years of citations and
# decades (the 1960s).
DESIGNATIONS = r"(?:TN\s*D-\d+|CR-\d+|SP-\d+|\b(?:19|20)\d\ds?\b)"
# An aluminium alloy series (an annealed 1000-series foil) names a material, not a quantity.
ALLOY_SERIES = r"\b[1-8]000-series\b"
# A reciprocal unit after its quantity (a growth rate in 1/s): the 1 is the unit's, no quantity.
RECIPROCAL_UNIT = r"(?<=~)1/s\b"
# Names that hold a digit and state no quantity: the classical fourth-order Runge-Kutta method
# (RK4) and the astronomical unit as the reference distance a solar flux is quoted at (1 AU).
NAMED = r"\bRK4\b|\b1~AU\b"
# An equation number in parentheses, as the sources cite them: (2.6), (A.15), (13), (E-18).
ONE_EQUATION = r"(?:[A-Z][.-]?)?\d+(?:[.-]\d+)?[a-z]?"
EQUATION_NUMBER = rf"\({ONE_EQUATION}(?:(?:--|,\s*){ONE_EQUATION})*\)"


def prose(text: str) -> str:
    """The words of a section: comments, mathematics, tables, figures, names and the sources'
    numbering taken out, and every macro (a macro's digits are the stage's, not typed)."""
    text = re.sub(r"(?<!\\)%.*", "", text)
    for name in NOT_PROSE_ENVIRONMENTS:
        escaped = re.escape(name)
        text = re.sub(rf"\\begin\{{{escaped}\}}.*?\\end\{{{escaped}\}}", " ", text, flags=re.DOTALL)
    text = re.sub(r"\$\$.*?\$\$|\$[^$]*\$|\\\(.*?\\\)|\\\[.*?\\\]", " ", text, flags=re.DOTALL)
    commands = "|".join(NAME_COMMANDS)
    text = re.sub(rf"\\(?:{commands})\*?(?:\[[^]]*\])?\{{[^}}]*\}}", " ", text)
    # a conditional's test (\ifnum\Macro=1) is code, not prose
    text = re.sub(r"\\ifnum\s*\\[A-Za-z@]+\s*[=<>]\s*\d+", " ", text)
    text = re.sub(r"\\[A-Za-z@]+", " ", text)
    text = re.sub(rf"\b{NUMBERED}\.?[~\s]*{NUMBER_LIST}", " ", text)
    text = re.sub(DESIGNATIONS, " ", text)
    text = re.sub(ALLOY_SERIES, " ", text)
    text = re.sub(RECIPROCAL_UNIT, " ", text)
    text = re.sub(NAMED, " ", text)
    return re.sub(EQUATION_NUMBER, " ", text)


def typed_numbers(text: str) -> list[str]:
    """The lines of the section's prose that still hold a digit."""
    return [line.strip() for line in prose(text).splitlines() if re.search(r"\d", line)]


@pytest.mark.parametrize("section", SECTIONS, ids=lambda path: path.stem)
def test_the_prose_types_no_number(section):
    """Every quantity in the prose is a macro: none is typed into the section."""
    typed = typed_numbers(section.read_text(encoding="utf-8"))
    assert not typed, f"{section.name}: numbers typed into the prose: {typed}"


def test_a_typed_quantity_is_found():
    assert typed_numbers(r"The stick is 1000~m long, \DesignInGeometryStickLength{}.")
    assert typed_numbers(r"a spin of 12~rev/hr (Table~2-1)")
    assert typed_numbers(r"a 1000-foot boom of 6000-series alloy")
    assert typed_numbers(r"a growth rate of 0.5~1/s")
    assert typed_numbers(r"the flux at 1.5~AU, integrated by RK45")


def test_the_sources_numbering_is_not_a_quantity():
    text = (
        r"Equation~(2.6) and Eqs 2.3a--d, Table~5-3 (modes 7--21), Figures A-7 to A-10, "
        r"sec.~4.4, the matrix equation D-2, Appendix~C, nodes 1--3, NASA CR-165744 (1981), "
        r"(A.15), $E = 110.2$~GPa, \SizingStickMass{} of a 1000-series foil, "
        r"\VibrationFreeGrowth~1/s, a fixed-step RK4, the flux at 1~AU"
    )
    assert typed_numbers(text) == []
