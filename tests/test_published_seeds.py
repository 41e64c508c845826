"""Every published row names its source in one form: the seed file listed in resources/seeds.csv."""

import csv
from pathlib import Path

import pytest

from pipeline import scoring

ROOT = Path(__file__).resolve().parents[1]
SEEDS = ROOT / "workflow" / "resources" / "seeds.csv"
PUBLISHED = sorted((ROOT / "workflow" / "resources" / "published").glob("*.csv"))
SEED_DIR = ROOT.parent / "shared" / "seeds"


def test_seed_list_names_files_of_the_sources():
    names = scoring.read_seed_names(SEEDS)
    assert len(names) == 3
    for name in names:
        assert name.endswith(".txt") and name[:3].isdigit(), name
    if SEED_DIR.is_dir():  # the sources themselves sit beside the checkout where they are shipped
        assert names <= {p.name for p in SEED_DIR.iterdir()}


@pytest.mark.parametrize("path", PUBLISHED, ids=lambda p: p.stem)
def test_every_published_row_names_a_listed_seed_file(path):
    names = scoring.read_seed_names(SEEDS)
    rows = scoring.read_published_rows(path, names)
    assert all(row["seed"] in names for row in rows)


def test_a_seed_given_by_number_only_is_refused(tmp_path):
    path = tmp_path / "one.csv"
    with path.open("w", newline="") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(scoring.PUBLISHED_COLUMNS)
        writer.writerow(["x1", "003", "Eq 1", "q", "m", "1.0", "", ""])
        writer.writerow(["x2", "003_55e4bafc5df86049.txt", "Eq 2", "q", "m", "2.0", "", ""])
    with pytest.raises(ValueError, match=r"seed not one of .*\('x1', '003'\)"):
        scoring.read_published_rows(path, scoring.read_seed_names(SEEDS))
    assert len(scoring.read_published_rows(path)) == 2  # without the list, no check is asked for


def test_the_scorecard_refuses_an_unlisted_seed(tmp_path):
    pub = tmp_path / "pub.csv"
    with pub.open("w", newline="") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(scoring.PUBLISHED_COLUMNS)
        writer.writerow(["x1", "000", "Eq 1", "q", "m", "1.0", "", ""])
    rep = tmp_path / "rep.csv"
    scoring.write_reproduced([{"id": "x1", "reproduced": 1.0}], rep)
    led = tmp_path / "led.json"
    scoring.write_ledger([], led)
    names = scoring.read_seed_names(SEEDS)
    with pytest.raises(ValueError, match="seed not one of"):
        scoring.collect_rows(["one"], [pub], [rep], [led], names)
