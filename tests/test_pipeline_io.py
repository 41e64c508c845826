"""Deterministic writers: same data, same bytes; figures without dates."""

import hashlib

import numpy as np
import pandas as pd

from pipeline import figures, io, latex


def _sha(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_csv_and_json_are_byte_stable(tmp_path):
    frame = pd.DataFrame({"x": [1.0, 2.5, 1 / 3], "n": [1, 2, 3]})
    io.write_csv(frame, tmp_path / "a.csv")
    io.write_csv(frame.copy(), tmp_path / "b.csv")
    assert _sha(tmp_path / "a.csv") == _sha(tmp_path / "b.csv")
    io.write_json({"b": np.float64(1.5), "a": [np.int64(2)]}, tmp_path / "a.json")
    assert (tmp_path / "a.json").read_text() == '{\n  "a": [\n    2\n  ],\n  "b": 1.5\n}\n'


def test_figures_are_byte_stable(tmp_path):
    for name in ("a.pdf", "b.pdf", "a.png", "b.png"):
        fig, ax = figures.new()
        ax.plot([0, 1, 2], [0, 1, 4])
        figures.save(fig, tmp_path / name)
    assert _sha(tmp_path / "a.pdf") == _sha(tmp_path / "b.pdf")
    assert _sha(tmp_path / "a.png") == _sha(tmp_path / "b.png")
    assert b"CreationDate" not in (tmp_path / "a.pdf").read_bytes()


def test_macros_reject_digits(tmp_path):
    try:
        latex.write_macros(tmp_path / "m.tex", "Sizing", {"H12": 1.0})
    except ValueError as error:
        assert "letters only" in str(error)
    else:
        raise AssertionError("a macro name with digits was accepted")


def test_table_escapes_text_and_formats_numbers(tmp_path):
    frame = pd.DataFrame({"name": ["a_b & c"], "value": [1234.5678]})
    text = latex.table_tex(frame, caption="c", label="l", formats={"value": "{:.1f}"})
    assert r"a\_b \& c" in text
    assert r"& 1234.6 \\" in text
    assert r"\toprule" in text and r"\bottomrule" in text
