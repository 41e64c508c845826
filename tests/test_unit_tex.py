"""Units typeset with siunitx, from the plain form the published-values files write them in."""

import re
from pathlib import Path

import pytest

from pipeline import latex
from pipeline.scoring import read_published_rows

ROOT = Path(__file__).resolve().parents[1]
SIUNITX_BUILT_IN = {
    "kilogram",
    "gram",
    "metre",
    "kilo",
    "centi",
    "milli",
    "second",
    "minute",
    "newton",
    "hertz",
    "radian",
    "degree",
    "tesla",
    "decibel",
    "percent",
    "day",
    "pascal",
}


@pytest.mark.parametrize(
    ("unit", "tex"),
    [
        ("1", "1"),
        ("N", r"\unit{\newton}"),
        ("lb/ft^2", r"\unit{\pound\per\foot\squared}"),
        ("1/s^2", r"\unit{\per\second\squared}"),
        ("kg/(m3 s)", r"\unit{\kilogram\per\metre\cubed\per\second}"),
        ("N m/(m kg)", r"\unit{\newton\metre\per\metre\per\kilogram}"),
        ("fractures/m/yr", r"\unit{\fractures\per\metre\per\yr}"),
        ("m^4", r"\unit{\metre\tothe{4}}"),
        ("1e9 slug ft^2", r"\num{e9}\,\unit{\slug\foot\squared}"),
        # the value is Omega^2 times 1e6, so its unit is 1e-6 (rad/s)^2
        ("(rad/s)^2 x 1e6", r"\num{e-6}\,\unit{\radian\squared\per\second\squared}"),
    ],
)
def test_units_as_siunitx_reads_them(unit, tex):
    assert latex.unit_tex(unit) == tex


@pytest.mark.parametrize(
    ("unit", "message"),
    [
        ("furlong", "has no siunitx macro"),
        ("kg/(m3 s", "unbalanced"),
        ("kg/m3) s", "unbalanced"),
        ("3e9 slug", "not a power of ten"),
        ("kg & m", "does not read"),
    ],
)
def test_a_unit_the_grammar_cannot_read_is_refused(unit, message):
    with pytest.raises(ValueError, match=message):
        latex.unit_tex(unit)


def test_every_published_unit_is_typeset():
    units = {
        row["unit"]
        for path in (ROOT / "workflow" / "resources" / "published").glob("*.csv")
        for row in read_published_rows(path)
    }
    assert len(units) > 40
    for unit in units:
        assert latex.unit_tex(unit)


def test_every_unit_not_built_into_siunitx_is_declared_in_the_report():
    preamble = (ROOT / "paper" / "report.tex").read_text(encoding="utf-8")
    declared = set(re.findall(r"\\DeclareSIUnit\\(\w+)", preamble))
    used = {name for macro in latex.UNIT_MACROS.values() for name in macro.split("\\") if name}
    assert used - SIUNITX_BUILT_IN == declared
