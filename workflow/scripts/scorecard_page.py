"""Write the whole scorecard and ledger as one self-contained, sortable HTML page."""

import csv

from pipeline.scorecard_html import write_scorecard_page


def read_rows(path):
    with open(path, encoding="utf-8", newline="") as handle:
        return list(csv.DictReader(handle))


def main(sm):
    card = read_rows(sm.input.csv)
    ledger = read_rows(sm.input.ledger)
    write_scorecard_page(card, ledger, sm.input.template, sm.output.html)


main(snakemake)  # noqa: F821  (injected by Snakemake)
