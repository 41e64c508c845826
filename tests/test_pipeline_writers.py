"""The writers' exact contract: atomic replacement, fixed formats, JSON cleaning, LaTeX output.

These pin the behaviour that determinism and interruption safety rest on (what mutation testing
of pipeline.io and pipeline.latex found untested).
"""

from __future__ import annotations

import json
import math
import os

import numpy as np
import pandas as pd
import pytest

from pipeline import io, latex

# --- atomic replacement ----------------------------------------------------------------------


def test_atomic_write_creates_missing_parents_and_writes_utf8_unix_lines(tmp_path):
    path = tmp_path / "a" / "b" / "c.txt"
    io.atomic_write_text(path, "Δ = 1\nsecond\n")
    assert path.read_bytes() == "Δ = 1\nsecond\n".encode()
    assert sorted(os.listdir(path.parent)) == ["c.txt"], "a temporary file was left behind"


def test_atomic_write_goes_through_a_hidden_temporary_beside_the_target(tmp_path, monkeypatch):
    seen = []
    real_replace = os.replace

    def spy(src, dst):
        seen.append((os.path.dirname(src), os.path.basename(src), dst))
        return real_replace(src, dst)

    monkeypatch.setattr(io.os, "replace", spy)
    target = tmp_path / "out.csv"
    io.atomic_write_text(target, "x\n")
    ((folder, name, dst),) = seen
    assert folder == str(tmp_path), "the temporary must be on the target's file system"
    assert name.startswith(".out.csv.") and name.endswith(".tmp")
    assert str(dst) == str(target)


def test_a_failed_write_keeps_the_old_file_and_leaves_no_temporary(tmp_path, monkeypatch):
    target = tmp_path / "keep.txt"
    target.write_text("old\n")

    def broken(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(io.os, "replace", broken)
    with pytest.raises(OSError, match="disk full"):
        io.atomic_write_text(target, "new\n")
    assert target.read_text() == "old\n"
    assert os.listdir(tmp_path) == ["keep.txt"]


def test_an_unwritable_text_fails_without_a_temporary(tmp_path):
    with pytest.raises(TypeError):
        io.atomic_write_text(tmp_path / "x.txt", 123)
    assert os.listdir(tmp_path) == []


# --- CSV and JSON ----------------------------------------------------------------------------


def test_csv_has_no_index_the_policy_digits_unsigned_zeros_and_unix_lines(tmp_path):
    frame = pd.DataFrame({"x": [1 / 3, 2.0e-12, 123456789012.0, -0.0], "n": [1, 2, 3, 4]})
    io.write_csv(frame, tmp_path / "t.csv")
    assert (tmp_path / "t.csv").read_bytes() == (b"x,n\n0.333333,1\n2e-12,2\n1.23457e+11,3\n0,4\n")
    # scored values keep ten digits: one beyond the longest printed value they are rounded to
    io.write_csv(frame, tmp_path / "s.csv", float_format=io.SCORED_FORMAT)
    assert (tmp_path / "s.csv").read_bytes() == (
        b"x,n\n0.3333333333,1\n2e-12,2\n1.23456789e+11,3\n0,4\n"
    )


def test_floats_among_other_values_get_the_same_format(tmp_path):
    values = ["text", 1 / 3, 7, None, -0.0]
    frame = pd.DataFrame({"v": values, "n": range(5)})
    io.write_csv(frame, tmp_path / "t.csv")
    assert (tmp_path / "t.csv").read_text() == "v,n\ntext,0\n0.333333,1\n7,2\n,3\n0,4\n"
    rows = [{"v": v, "n": n} for n, v in enumerate(values)]
    io.write_records_csv(rows, ["v", "n"], tmp_path / "r.csv")
    assert (tmp_path / "r.csv").read_bytes() == (tmp_path / "t.csv").read_bytes()


def test_round_off_is_snapped_to_zero_against_the_problems_scale():
    # a value of 1e-12 of its scale is round-off; the same value in a problem of size 1e-9 is not
    assert io.snap_round_off(-1.2e-12, 612.8) == 0.0
    assert math.copysign(1.0, io.snap_round_off(-1.2e-12, 612.8)) == 1.0  # unsigned
    assert io.snap_round_off(1.2e-12, 1e-9) == 1.2e-12
    snapped = io.snap_round_off(np.array([3.3e-16, -4.4e-16, 0.5, -1.0]), 1.0)
    assert snapped.tolist() == [0.0, 0.0, 0.5, -1.0]
    assert io.snap_round_off(2e-12, 1.0, relative=1e-11) == 0.0


def test_values_are_resolved_to_the_precision_they_carry():
    # on the grid of the power of ten at most the resolution; below half of it, zero
    assert io.resolve(2.2690586e-4, 1e-5) == 0.00023
    assert io.resolve(2.2687712e-4, 1e-5) == 0.00023  # another kernel's round-off: same bytes
    assert io.resolve(5.6e-8, 1e-5) == 0.0 and io.resolve(-8.8e-8, 1e-5) == 0.0
    assert math.copysign(1.0, io.resolve(-8.8e-8, 1e-5)) == 1.0
    assert io.resolve(1.28584e-08, 2.7e-9) == 1.3e-8  # a grid of 1e-9
    assert math.isnan(io.resolve(math.nan, 1e-5))
    assert io.rounded(6.487620768426899e-05) == io.rounded(6.487620768426895e-05) == 6.48762e-05


def test_an_agreement_to_round_off_is_reported_as_a_bound():
    assert io.round_off_bound(24.244) == 2.5e-11  # 1e-12 of the scale, rounded up
    assert io.round_off_bound(0.0) == 0.0
    assert io.agreement(6.2e-15, 24.244) == "to round-off (below 2.5e-11)"
    assert io.agreement(4.9e-15, 24.244) == io.agreement(6.2e-15, 24.244)
    assert io.agreement(-3.1e-5, 24.244) == "to 3.1e-05"  # not round-off: the gap itself
    assert latex.agreement(8.4e-15, 24.244) == (
        r"to round-off, below \ensuremath{2.5\times10^{-11}}"
    )
    assert latex.agreement(3.1e-5, 24.244) == r"to \ensuremath{3.1\times10^{-5}}"


def test_json_cleans_numpy_and_non_finite_values_and_sorts_keys(tmp_path):
    data = {
        "z": 1,
        "a": 2.5,
        "m": "text",
        "np": np.float32(0.5),
        "arr": (np.int64(3), math.nan, math.inf, -math.inf),
        "nested": {2: np.bool_(True)},
        "none": None,
    }
    io.write_json(data, tmp_path / "d.json")
    text = (tmp_path / "d.json").read_text()
    assert text.endswith("}\n") and text.startswith('{\n  "a"')
    assert json.loads(text) == {
        "a": 2.5,
        "arr": [3, None, None, None],
        "m": "text",
        "nested": {"2": True},
        "none": None,
        "np": 0.5,
        "z": 1,
    }
    assert "NaN" not in text and "Infinity" not in text
    assert io.read_json(tmp_path / "d.json") == json.loads(text)


def test_json_floats_carry_the_policy_digits_and_no_signed_zero(tmp_path):
    io.write_json(
        {"a": 6.487620768426899e-05, "b": -0.0, "c": np.float64(1 / 3), "n": 7}, tmp_path / "d.json"
    )
    assert json.loads((tmp_path / "d.json").read_text()) == {
        "a": 6.48762e-05,
        "b": 0.0,
        "c": 0.333333,
        "n": 7,
    }
    assert "-0.0" not in (tmp_path / "d.json").read_text()


def test_json_keeps_plain_strings_and_bytes_alone():
    assert io._clean("item") == "item"
    assert io._clean(b"raw") == b"raw"
    assert io._clean([1, "a", 2.0]) == [1, "a", 2.0]


def test_json_refuses_what_it_cannot_represent(tmp_path):
    with pytest.raises(TypeError):
        io.write_json({"a": object()}, tmp_path / "bad.json")
    assert not (tmp_path / "bad.json").exists()


# --- LaTeX -----------------------------------------------------------------------------------


def test_escape_covers_every_special_character():
    assert latex.escape(r"\&%$#_{}~^") == (
        r"\textbackslash{}\&\%\$\#\_\{\}\textasciitilde{}\textasciicircum{}"
    )
    assert latex.escape(12) == "12"


@pytest.mark.parametrize(
    ("value", "digits", "text"),
    [
        (None, 4, "--"),
        (math.nan, 4, "--"),
        (math.inf, 4, "--"),
        (7, 4, "7"),
        (123456, 2, "123456"),
        (True, 4, "1"),
        (1234.5678, 4, "1235"),
        (0.000123456, 3, "0.000123"),
        (1.0e-7, 4, "1e-07"),
        (np.float64(2.5), 4, "2.5"),
    ],
)
def test_fmt_gives_significant_figures_and_dashes(value, digits, text):
    assert latex.fmt(value, digits) == text


def test_fmt_defaults_to_four_significant_figures():
    assert latex.fmt(3.14159265) == "3.142"


def test_macros_are_sorted_typeset_and_prefixed(tmp_path):
    path = tmp_path / "m.tex"
    latex.write_macros(path, "Loads", {"Thrust": 10.0, "Case": r"\emph{a}", "Count": 3})
    assert path.read_text() == (
        "% generated by the Loads stage; do not edit\n"
        "\\newcommand{\\LoadsCase}{\\emph{a}}\n"
        "\\newcommand{\\LoadsCount}{3}\n"
        "\\newcommand{\\LoadsThrust}{10}\n"
    )


@pytest.mark.parametrize("prefix", ["Stage1", "", "my_stage"])
def test_macro_prefix_must_be_letters(tmp_path, prefix):
    with pytest.raises(ValueError, match="letters only"):
        latex.write_macros(tmp_path / "m.tex", prefix, {"A": 1.0})
    assert not (tmp_path / "m.tex").exists()


def test_table_cells_format_by_type():
    frame = pd.DataFrame(
        {
            "name": ["a_b", None],
            "flag": [True, False],
            "x": [1234.5678, math.nan],
            "n": [3, 4],
        }
    )
    text = latex.table_tex(frame, caption="Cap", label="tab:x")
    body = text.splitlines()
    assert r"\begin{tabular}{lrrr}" in body
    assert r"name & flag & x & n \\" in body
    assert r"a\_b & yes & 1235 & 3 \\" in body
    assert r"-- & no & -- & 4 \\" in body
    assert r"\caption{Cap}\label{tab:x}" in body
    assert text.startswith("\\begin{table}[htbp]\n\\centering\n\\small\n")
    assert text.endswith("\\bottomrule\n\\end{tabular}\n\\end{table}\n")


def test_table_options_columns_headers_formats_align():
    frame = pd.DataFrame({"a": [1.0], "b": [2.0], "c": ["x"]})
    text = latex.table_tex(
        frame,
        caption="c",
        label="l",
        columns=["b", "c"],
        headers={"b": r"$b$ (m)"},
        formats={"b": "{:.2f}", "c": lambda v: rf"\texttt{{{v}}}"},
        align="cc",
        size=r"\footnotesize",
    )
    assert r"\begin{tabular}{cc}" in text
    assert r"$b$ (m) & c \\" in text
    assert r"2.00 & \texttt{x} \\" in text
    assert r"\footnotesize" in text and "a" not in text.split(r"\midrule")[1].split("&")[0]


def test_numeric_pattern_keeps_dashes_for_missing_values():
    frame = pd.DataFrame({"v": [None, math.inf, pd.NA, 1.5]}, dtype=object)
    text = latex.table_tex(frame, caption="c", label="l", formats={"v": "{:.1f}"})
    rows = [line for line in text.splitlines() if line.endswith(r"\\")][1:]
    assert rows == [r"-- \\", r"-- \\", r"-- \\", r"1.5 \\"]


def test_longtable_repeats_the_head_and_restores_the_size():
    frame = pd.DataFrame({"a": [1, 2]})
    fixed = latex.fixed_column(1.0, "r")
    text = latex.table_tex(frame, caption="c", label="l", longtable=True, align=fixed)
    lines = text.splitlines()
    assert lines[0] == r"\small" and lines[1] == rf"\begin{{longtable}}{{{fixed}}}"
    assert lines[2] == r"\caption{c}\label{l}\\"
    assert lines.count(r"a \\") == 2
    assert r"\endfirsthead" in lines and r"\endhead" in lines and r"\endfoot" in lines
    assert lines[-2:] == [r"\end{longtable}", r"\normalsize"]


def test_write_table_writes_what_table_tex_returns(tmp_path):
    frame = pd.DataFrame({"a": [1.5]})
    latex.write_table(frame, tmp_path / "t.tex", caption="c", label="l")
    assert (tmp_path / "t.tex").read_text() == latex.table_tex(frame, caption="c", label="l")


def test_cells_of_missing_and_tiny_values():
    assert latex._cell(None, None) == "--"
    assert latex._cell(math.nan, None) == "--"
    assert latex._cell(1.0e-7, None) == r"\ensuremath{1\times10^{-7}}"
    assert latex._cell("x & y", None) == r"x \& y"
    frame = pd.DataFrame({"name": ["x", None]})
    rows = latex.table_tex(frame, caption="c", label="l").splitlines()
    assert r"-- \\" in rows and r"x \\" in rows


def test_longtable_is_laid_out_exactly():
    frame = pd.DataFrame({"a": [1.5]})
    align = r">{\raggedleft\arraybackslash}p{1.5cm}"
    assert latex.table_tex(
        frame, caption="c", label="l", longtable=True, align=align
    ).splitlines() == [
        r"\small",
        r"\begin{longtable}{>{\raggedleft\arraybackslash}p{1.5cm}}",
        r"\caption{c}\label{l}\\",
        r"\toprule",
        r"a \\",
        r"\midrule",
        r"\endfirsthead",
        r"\toprule",
        r"a \\",
        r"\midrule",
        r"\endhead",
        r"\bottomrule",
        r"\endfoot",
        r"1.5 \\",
        r"\end{longtable}",
        r"\normalsize",
    ]


def test_fixed_columns_and_which_columns_take_their_width_from_the_cells():
    assert latex.fixed_column(2.25) == r">{\raggedright\arraybackslash}p{2.25cm}"
    assert latex.fixed_column(1, "c") == r">{\centering\arraybackslash}p{1cm}"
    assert latex.fixed_column(1.5, "r") == r">{\raggedleft\arraybackslash}p{1.5cm}"
    with pytest.raises(KeyError):
        latex.fixed_column(1.0, "x")
    assert latex.natural_width_columns(latex.fixed_column(1.0, "r") * 3) == ""
    assert latex.natural_width_columns(r"lr@{\,}c|p{2cm}m{1cm}b{3mm}<{\bf}r") == "lrcr"


@pytest.mark.parametrize("align", [None, "rl", latex.fixed_column(1.0) + "r"])
def test_a_longtable_with_natural_width_columns_is_refused(align):
    frame = pd.DataFrame({"a": [1.5], "b": ["x"]})
    with pytest.raises(ValueError, match="longtable 'tab:x' needs fixed-width columns"):
        latex.table_tex(frame, caption="c", label="tab:x", longtable=True, align=align)
    # the same columns are fine in a float, whose tabular is measured in one pass
    assert r"\begin{tabular}" in latex.table_tex(frame, caption="c", label="tab:x", align=align)


def test_table_is_laid_out_exactly():
    frame = pd.DataFrame({"a": [1.5]})
    assert latex.table_tex(frame, caption="c", label="l").splitlines() == [
        r"\begin{table}[htbp]",
        r"\centering",
        r"\small",
        r"\caption{c}\label{l}",
        r"\begin{tabular}{r}",
        r"\toprule",
        r"a \\",
        r"\midrule",
        r"1.5 \\",
        r"\bottomrule",
        r"\end{tabular}",
        r"\end{table}",
    ]


# --- figures ---------------------------------------------------------------------------------


def _figure_of(tmp_path, name, y, *, log=False):
    from pipeline import figures

    x = np.linspace(0.0, 2.0, 50)
    fig, ax = figures.new()
    ax.plot(x, y, label="line")
    ax.scatter(x[::10], y[::10])
    ax.fill_between(x, 0.9 * y, 1.1 * y, alpha=0.2)
    if log:
        ax.set_yscale("log")
    figures.save(fig, tmp_path / name)
    return (tmp_path / name).read_bytes()


@pytest.mark.parametrize("log", [False, True])
def test_round_off_in_the_data_does_not_change_a_figures_bytes(tmp_path, log):
    """Data on a grid of 1e-5 of the axes' span: a relative change of 1e-13 (a few hundred
    times machine precision, what another BLAS kernel makes of a solve) leaves the bytes, one
    of 1e-3 (a visible change) does not."""
    y = 1.0 + np.sin(np.linspace(0.0, 2.0, 50)) ** 2
    base = _figure_of(tmp_path, "a.pdf", y, log=log)
    assert _figure_of(tmp_path, "b.pdf", y * (1 + 1e-13), log=log) == base
    assert _figure_of(tmp_path, "c.pdf", y * (1 + 1e-3), log=log) != base


def test_the_grid_is_a_hundred_thousandth_of_the_axis_span():
    from pipeline import figures

    assert figures._grid_step(0.0, 2.5) == 1e-5
    assert figures._grid_step(-60.0, 2.0) == 1e-4
    assert figures._grid_step(0.0, 2.5, figures.GRID_SHARE_3D) == 1e-4
    assert figures._grid_step(1.0, 1.0) == 0.0
    on_grid = figures._on_axis_grid([0.12345678, -3e-17], 1e-5, log=False)
    assert on_grid.tolist() == [0.12346, 0.0]
    assert figures._on_axis_grid([0.012345678], 0.0, log=True).tolist() == [0.012346]


def test_a_saved_figure_lands_alone_in_new_folders_and_is_closed(tmp_path):
    import matplotlib.pyplot as plt

    from pipeline import figures

    fig, ax = figures.new()
    ax.plot([0, 1], [1, 0])
    target = tmp_path / "deep" / "er" / "f.pdf"
    figures.save(fig, target)
    assert target.read_bytes().startswith(b"%PDF")
    assert os.listdir(target.parent) == ["f.pdf"]
    assert not plt.fignum_exists(fig.number)


def test_a_failed_figure_save_leaves_nothing_and_closes_the_figure(tmp_path, monkeypatch):
    import matplotlib.pyplot as plt

    from pipeline import figures

    fig, _ = figures.new()

    def broken(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(figures.os, "replace", broken)
    with pytest.raises(OSError, match="disk full"):
        figures.save(fig, tmp_path / "f.png")
    assert os.listdir(tmp_path) == []
    assert not plt.fignum_exists(fig.number)


def test_figure_metadata_carries_no_date_or_tool(tmp_path):
    from pipeline import figures

    for suffix in (".pdf", ".png", ".svg"):
        fig, ax = figures.new()
        ax.plot([0, 1], [0, 1])
        figures.save(fig, tmp_path / f"f{suffix}")
    pdf = (tmp_path / "f.pdf").read_bytes()
    assert b"CreationDate" not in pdf and b"ModDate" not in pdf and b"Producer" not in pdf
    assert b"matplotlib" not in pdf.lower()
    assert b"Software" not in (tmp_path / "f.png").read_bytes()
    svg = (tmp_path / "f.svg").read_text()
    assert "<dc:date>" not in svg and "Matplotlib" not in svg


def test_new_passes_layout_and_options_and_save_closes_only_its_figure(tmp_path):
    import matplotlib.pyplot as plt

    from pipeline import figures

    fig, axes = figures.new(1, 2, figsize=(3.0, 2.0))
    assert len(axes) == 2 and tuple(fig.get_size_inches()) == (3.0, 2.0)
    other, _ = figures.new()  # the current figure now
    figures.save(fig, tmp_path / "f.png")
    assert not plt.fignum_exists(fig.number) and plt.fignum_exists(other.number)
    plt.close(other)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("929", "929"),
        ("1234", "1234"),  # four digits: no group separator (group-minimum-digits = 5)
        ("12345", r"12\,345"),
        ("-1234567", r"\ensuremath{-1\,234\,567}"),
        ("123456.789012", r"123\,456.789\,012"),
        ("0.00012345", r"0.000\,123\,45"),
        ("0.1234", "0.1234"),
        ("-0.012", r"\ensuremath{-0.012}"),
        ("+1.20", r"\ensuremath{+1.20}"),
        ("1e-07", r"\ensuremath{1\times10^{-7}}"),
        ("1.5e+03", r"\ensuremath{1.5\times10^{3}}"),
        ("-2.400E-14", r"\ensuremath{-2.400\times10^{-14}}"),
        (".5", "0.5"),
        (" 42 ", "42"),
        # zero has no sign: round-off of either sign reads the same
        ("-0.0", "0.0"),
        ("+0.00", "0.00"),
        ("-0", "0"),
        ("-0e+00", r"\ensuremath{0\times10^{0}}"),
        ("-0.01", r"\ensuremath{-0.01}"),
    ],
)
def test_numbers_are_typeset_like_siunitx_num(text, expected):
    assert latex.number_tex(text) == expected


@pytest.mark.parametrize("text", ["--", "nan", "inf", "a_b", "1.2.3", "e5", "", "-"])
def test_text_that_is_not_a_number_is_escaped_not_typeset(text):
    assert latex.number_tex(text) == latex.escape(text)


def test_written_files_get_the_mode_a_plain_open_would_give(tmp_path):
    old = os.umask(0o022)
    try:
        io.atomic_write_text(tmp_path / "a.txt", "x\n")
        (tmp_path / "b.txt").write_text("x\n")
    finally:
        os.umask(old)
    mode = (tmp_path / "a.txt").stat().st_mode & 0o777
    assert mode == 0o644 == (tmp_path / "b.txt").stat().st_mode & 0o777


def test_integers_keep_every_digit_and_numpy_numbers_are_typeset():
    assert latex._cell(123456, None) == r"123\,456"
    assert latex._cell(np.int64(123456), None) == r"123\,456"
    assert latex._cell(np.float64(-0.5), None) == r"\ensuremath{-0.5}"


def _page_size_pt(path):
    import re as _re

    box = _re.search(rb"/MediaBox \[\s*([\d.]+) ([\d.]+) ([\d.]+) ([\d.]+)\s*\]", path.read_bytes())
    x0, y0, x1, y1 = (float(v) for v in box.groups())
    return x1 - x0, y1 - y0


def test_figures_are_cropped_to_their_content_like_matplotlibs_tight_box(tmp_path):
    from pipeline import figures

    def drawing():
        fig, ax = figures.new()
        ax.plot([0, 1], [0, 1], label="a legend placed outside the axes, to the right")
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))
        return fig

    figures.save(drawing(), tmp_path / "ours.pdf")
    reference = drawing()
    reference.savefig(tmp_path / "tight.pdf", bbox_inches="tight")
    figures.plt.close(reference)
    width, height = _page_size_pt(tmp_path / "ours.pdf")
    tight_width, tight_height = _page_size_pt(tmp_path / "tight.pdf")
    assert width > 6.0 * 72.0 + 50.0  # the legend sticks out: the uncropped page is 432 pt wide
    assert abs(width - tight_width) < 3.0 and abs(height - tight_height) < 3.0


def test_figures_use_matplotlibs_own_fonts_whatever_the_font_cache_lists(monkeypatch):
    from pathlib import Path

    import matplotlib
    from matplotlib import font_manager

    from pipeline import figures

    bundled = Path(matplotlib.get_data_path(), "fonts", "ttf")
    manager = font_manager.fontManager
    system_copy = font_manager.FontEntry(
        fname="/usr/share/fonts/DejaVuSans.ttf", name="DejaVu Sans"
    )
    # A cache built by another matplotlib: no bundled fonts, a system DejaVu Sans first.
    stale = [system_copy] + [f for f in manager.ttflist if Path(f.fname).parent != bundled]
    monkeypatch.setattr(manager, "ttflist", stale)
    figures.use_bundled_fonts()
    assert manager.ttflist and all(Path(f.fname).parent == bundled for f in manager.ttflist)
    assert {Path(f.fname).name for f in manager.ttflist} == {p.name for p in bundled.glob("*.ttf")}
    chosen = manager.findfont("DejaVu Sans", rebuild_if_missing=False, fallback_to_default=False)
    assert Path(chosen) == bundled / "DejaVuSans.ttf"
    # a cache that already lists the bundled fonts (the usual case) is kept as it is
    kept = list(manager.ttflist)
    figures.use_bundled_fonts()
    assert manager.ttflist == kept


def test_rows_are_written_as_pandas_writes_the_same_table(tmp_path):
    records = [
        {"s": "plain", "f": 0.1 + 0.2, "i": 3, "b": True, "n": None},
        {"s": 'a, "quoted"\nline', "f": math.nan, "i": -7, "b": False, "n": math.inf},
        {"s": "", "f": -1.5e-12, "i": 0, "b": True, "n": 123456789012.5},
    ]
    columns = ["s", "f", "i", "b", "n"]
    io.write_records_csv(records, columns, tmp_path / "rows.csv")
    frame = pd.DataFrame(records, columns=columns).astype({"n": float})
    io.write_csv(frame, tmp_path / "frame.csv")
    assert (tmp_path / "rows.csv").read_bytes() == (tmp_path / "frame.csv").read_bytes()
    lines = (tmp_path / "rows.csv").read_text().split("\n")
    assert lines[0] == "s,f,i,b,n"
    assert lines[1] == "plain,0.3,3,True,"
    assert lines[-1] == ""


def test_rows_tables_default_to_a_small_float_and_match_frame_tables():
    rows = [{"name": "a_b", "n": 3, "x": 0.5}, {"name": "c", "n": 12345, "x": 1e-7}]
    text = latex.records_table_tex(
        rows, columns=["name", "n", "x"], align="lrr", caption="c", label="tab:r"
    )
    lines = text.splitlines()
    assert lines[:4] == [
        r"\begin{table}[htbp]",
        r"\centering",
        r"\small",
        r"\caption{c}\label{tab:r}",
    ]
    assert (
        r"a\_b & 3 & 0.5 \\" in lines and r"c & 12\,345 & \ensuremath{1\times10^{-7}} \\" in lines
    )
    frame = pd.DataFrame({"name": ["a_b", "c"], "n": ["3", "12345"], "x": [0.5, 1e-7]})
    from_frame = latex.table_tex(frame, caption="c", label="tab:r", align="lrr")
    assert from_frame.replace("12345", r"12\,345") == text


def test_the_longtable_refusal_says_why():
    with pytest.raises(ValueError) as refused:
        latex.records_table_tex(
            [], columns=["a"], align="r", caption="c", label="t", longtable=True
        )
    assert str(refused.value) == (
        "longtable 't' needs fixed-width columns (fixed_column), not 'r': natural widths are "
        "kept in the .aux and force a second pdflatex pass when they change"
    )


def _three_figures(figures):
    made = []
    for n in range(3):
        fig, ax = figures.new()
        ax.semilogy([1, 2, 3], [1, 10 ** (n + 1), 5], label=rf"$\alpha_{n}$")
        ax.legend()
        made.append(fig)
    return made


@pytest.mark.parametrize("workers", [1, 2])
def test_a_batch_writes_each_figure_as_save_would_and_closes_it(tmp_path, workers):
    import matplotlib.pyplot as plt

    from pipeline import figures

    for n, fig in enumerate(_three_figures(figures)):
        figures.save(fig, tmp_path / "one" / f"f{n}.pdf")
    with figures.batch(workers=workers):
        made = _three_figures(figures)
        for n, fig in enumerate(made):
            figures.save(fig, tmp_path / "batch" / f"f{n}.pdf")
        assert not (tmp_path / "batch").exists(), "written before the block ended"
        assert all(plt.fignum_exists(fig.number) for fig in made)
    for n in range(3):
        assert (tmp_path / "batch" / f"f{n}.pdf").read_bytes() == (
            tmp_path / "one" / f"f{n}.pdf"
        ).read_bytes()
    assert sorted(os.listdir(tmp_path / "batch")) == ["f0.pdf", "f1.pdf", "f2.pdf"]
    assert not any(plt.fignum_exists(fig.number) for fig in made)
    # after the block, save writes at once again
    fig, _ = figures.new()
    figures.save(fig, tmp_path / "after.pdf")
    assert (tmp_path / "after.pdf").exists()


def test_a_failing_batch_writes_no_figure_and_closes_them(tmp_path):
    import matplotlib.pyplot as plt

    from pipeline import figures

    made = []
    with pytest.raises(ValueError, match="stage failed"), figures.batch(workers=2):
        made += _three_figures(figures)
        for n, fig in enumerate(made):
            figures.save(fig, tmp_path / f"f{n}.pdf")
        raise ValueError("stage failed")
    assert os.listdir(tmp_path) == []
    assert not any(plt.fignum_exists(fig.number) for fig in made)
    fig, _ = figures.new()
    figures.save(fig, tmp_path / "after.pdf")  # the failed block left save as it was
    assert os.listdir(tmp_path) == ["after.pdf"]


def test_a_figure_that_fails_in_a_worker_is_named(tmp_path):
    import matplotlib.pyplot as plt

    from pipeline import figures

    (tmp_path / "taken").write_text("a file where a folder should be")
    figures.defer()
    made = _three_figures(figures)
    figures.save(made[0], tmp_path / "ok.pdf")
    figures.save(made[1], tmp_path / "taken" / "bad.pdf")
    figures.save(made[2], tmp_path / "ok2.pdf")
    with pytest.raises(RuntimeError, match=r"writing figure .*taken/bad\.pdf failed"):
        figures.write_deferred(workers=2)
    assert not any(plt.fignum_exists(fig.number) for fig in made)
    assert figures._pending is None


def test_an_inner_batch_leaves_the_writing_to_the_outer_one(tmp_path):
    from pipeline import figures

    with figures.batch(workers=1):
        with figures.batch(workers=1):
            fig, _ = figures.new()
            figures.save(fig, tmp_path / "inner.pdf")
        assert not (tmp_path / "inner.pdf").exists()
    assert (tmp_path / "inner.pdf").exists()


def test_a_batch_closes_its_figures_and_no_other(tmp_path):
    import matplotlib.pyplot as plt

    from pipeline import figures

    with figures.batch(workers=1):
        made = _three_figures(figures)
        for n, fig in enumerate(made):
            figures.save(fig, tmp_path / f"f{n}.pdf")
        other, _ = figures.new()  # made in the block, never saved: the caller's to close
    assert not any(plt.fignum_exists(fig.number) for fig in made)
    assert plt.fignum_exists(other.number)
    plt.close(other)


def test_the_batch_worker_count_wins_over_the_environment(tmp_path, monkeypatch):
    from pipeline import figures, parallel

    monkeypatch.setenv("LSS_WORKERS", "2")
    monkeypatch.setattr(parallel, "ProcessPoolExecutor", None)  # a pool would fail
    with figures.batch(workers=1):
        for n, fig in enumerate(_three_figures(figures)):
            figures.save(fig, tmp_path / f"f{n}.pdf")
    assert len(os.listdir(tmp_path)) == 3


def test_a_body_only_table_is_the_tabular_of_the_float(tmp_path):
    frame = pd.DataFrame({"name": ["a", "b"], "value": [1.5, 2.25]})
    kwargs = {"formats": {"value": "{:.2f}"}, "headers": {"value": "$v$"}}
    float_tex = latex.table_tex(frame, caption="Values.", label="tab:v", **kwargs)
    body = latex.table_tex(frame, body_only=True, **kwargs)
    assert body.startswith(r"\begin{tabular}{lr}") and body.endswith("\\end{tabular}\n")
    assert "caption" not in body and r"\begin{table}" not in body
    lines = float_tex.splitlines()
    assert lines[:4] == [
        r"\begin{table}[htbp]",
        r"\centering",
        r"\small",
        r"\caption{Values.}\label{tab:v}",
    ]
    assert "\n".join(lines[4:-1]) + "\n" == body
    latex.Table(**kwargs).write(frame, tmp_path / "body.tex")
    assert (tmp_path / "body.tex").read_text() == body
    with pytest.raises(ValueError, match="caption"):
        latex.table_tex(frame)
    with pytest.raises(ValueError, match="longtable"):
        latex.table_tex(frame, body_only=True, longtable=True, align="p{1cm}p{1cm}")


def test_write_frames_writes_every_csv_and_the_bodies_of_the_tabled_ones(tmp_path):
    import pandas as pd

    from pipeline.io import write_frames
    from pipeline.latex import Table

    frames = {
        "shown": pd.DataFrame({"a": [1.5, 2.25]}),
        "data_only": pd.DataFrame({"b": [3.0]}),
    }
    tables = {"shown": Table(columns=("a",), headers={"a": "$a$"}, formats={"a": "{:.2f}"})}
    outputs = {
        "shown_csv": tmp_path / "shown.csv",
        "shown_tex": tmp_path / "shown.tex",
        "data_only_csv": tmp_path / "data_only.csv",
    }
    write_frames(frames, tables, outputs)
    assert (tmp_path / "data_only.csv").read_text().splitlines()[0] == "b"
    assert "2.25" in (tmp_path / "shown.tex").read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["data_only.csv", "shown.csv", "shown.tex"]


def test_number_range_quotes_the_least_and_the_greatest():
    assert latex.number_range([3.0, 1.0, 15.0, 7.0]) == "1--15"
    assert latex.number_range([0.5, 12000.0]) == r"0.5--\ensuremath{1.2\times10^{4}}"


def test_number_series_lists_in_order_with_a_conjunction():
    assert latex.number_series([200.0, 250.0, 500.0]) == "200, 250 and 500"
    assert latex.number_series([13.0]) == "13"
    assert latex.number_series([1, 2], conjunction="or") == "1 or 2"
    assert latex.number_series([]) == ""
