"""The book of published rows that the pointing scripts score against and explain."""

import csv

import pytest

from pipeline.pointing_common import Book

COLUMNS = ["id", "seed", "location", "quantity", "unit", "published", "tolerance"]
COLUMNS += ["tolerance_reason"]


@pytest.fixture
def book(tmp_path):
    path = tmp_path / "published.csv"
    rows = {"tie": "0.00138", "digit": "1.288e-6", "table": "434.5", "round": "700"}
    with path.open("w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(COLUMNS)
        for key, printed in rows.items():
            writer.writerow([key, "003", "here", "q", "1", printed, "", ""])
    return Book(path)


def test_a_tie_rounded_down_truncates_to_the_print_and_a_rounding_does_not(book):
    book.put("tie", 0.00277 / 2)  # 0.001385: half-way, printed rounded down
    assert not book.matches("tie", 0.00277 / 2) and book.truncates("tie")
    book.put("tie", 0.001389)  # cut, not rounded, to the printed digits: still the print
    assert book.truncates("tie")
    book.put("tie", 0.001391)
    assert not book.truncates("tie")


def test_one_misprinted_digit(book):
    book.put("digit", 1.2282e-6)  # 1.228 against the printed 1.288
    assert book.one_digit_apart("digit")
    book.put("digit", 1.1782e-6)  # 1.178: two digits differ
    assert not book.one_digit_apart("digit")


def test_slip_units_count_the_printed_last_digit(book):
    book.put("table", 435.11)
    assert book.slip_units("table") == pytest.approx(6.1, rel=1e-9)
    book.put("round", 547.6)
    assert book.slip_units("round") == pytest.approx(152.4, rel=1e-9)


def test_explain_names_the_entry_only_for_a_disagreeing_row_whose_gap_is_accounted_for(book):
    book.put("table", 435.11)
    book.explain("table", "entry", accounted=False, prediction="negated")
    assert book.rows["table"]["ledger"] == ""
    book.explain("table", "entry", accounted=True, prediction="negated")
    assert book.rows["table"]["ledger"] == "entry"
    book.put("table", 434.52)  # rounds to the print: no entry, whatever the condition
    book.explain("table", "entry", accounted=True, prediction="negated")
    assert book.rows["table"]["ledger"] == ""
    # rows the configured inputs do not reach are left alone
    book.explain("missing", "entry", accounted=True, prediction="negated")
    assert "missing" not in book.rows
    assert not book.truncates("missing") and not book.one_digit_apart("missing")
