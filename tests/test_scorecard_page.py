"""The browsable scorecard page: every row and ledger entry, sortable and filterable offline."""

import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

from pipeline import scorecard_html

ROOT = Path(__file__).resolve().parents[1]
TEMPLATE = (ROOT / "paper" / "web" / "scorecard.html.j2").read_text(encoding="utf-8")


def card_row(rid, stage, status, published, reproduced, rel, ledger="", note=""):
    return {
        "id": rid,
        "stage": stage,
        "seed": "000_cf90951d1c5f23d3.txt",
        "location": "Table 5-3",
        "quantity": "mode <7> & more",
        "unit": "Hz",
        "published": published,
        "reproduced": reproduced,
        "rel_error": rel,
        "status": status,
        "ledger": ledger,
        "prediction": "",
        "note": note,
    }


CARD = [
    card_row("a1", "sizing", "match", "1.25", "1.2500000001", "8e-11"),
    card_row("a2", "sizing", "explained", "2.0", "2.5", "0.25", ledger="sz-slip"),
    card_row("b1", "vibration", "mismatch", "10", "7.0", "-0.3"),
    card_row("b2", "vibration", "explained", "-4.50", "-4.0", "-0.111", ledger="vb-model"),
    card_row("b3", "vibration", "mismatch", "3.0", "", "", note="not computed"),
]
LEDGER = [
    {
        "stage": "sizing",
        "id": "sz-slip",
        "topic": "a slip",
        "source_says": "2.0",
        "finding": "2.5",
        "evidence": "x < y",
    },
    {
        "stage": "vibration",
        "id": "vb-model",
        "topic": "a model",
        "source_says": "-4.50",
        "finding": "-4.0",
        "evidence": "z",
    },
]


def test_page_holds_every_row_and_entry_escaped():
    page = scorecard_html.scorecard_page(CARD, LEDGER, TEMPLATE)
    assert page.count("<tr class=") == len(CARD)
    assert page.count('<dt id="ledger-') == len(LEDGER)
    assert "mode &lt;7&gt; &amp; more" in page and "mode <7>" not in page
    assert "x &lt; y" in page
    assert '<a href="#ledger-sz-slip">sz-slip</a>' in page
    assert "5 published values: 1 match, 2 explained, 2 mismatch; 2 ledger entries." in page


def test_page_loads_nothing_from_elsewhere():
    page = scorecard_html.scorecard_page(CARD, LEDGER, TEMPLATE)
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:|//)""", page)
    assert "<link" not in page and "@import" not in page


def test_cells_sort_by_the_full_value_and_show_six_digits():
    cells = {c["key"]: c for c in scorecard_html.page_cells(CARD[0])}
    assert cells["reproduced"] == {
        "key": "reproduced",
        "text": "1.25",
        "sort": "1.2500000001",
        "link": None,
    }
    assert cells["rel_error"]["sort"] == repr(100 * 8e-11)
    assert cells["published"]["text"] == "1.25" and cells["published"]["sort"] == "1.25"
    missing = {c["key"]: c for c in scorecard_html.page_cells(CARD[4])}
    assert missing["reproduced"]["text"] == "--" and missing["reproduced"]["sort"] == ""


def test_page_is_deterministic():
    one = scorecard_html.scorecard_page(CARD, LEDGER, TEMPLATE)
    two = scorecard_html.scorecard_page([dict(r) for r in CARD], LEDGER, TEMPLATE)
    assert one == two


def chromium():
    return shutil.which("chromium") or shutil.which("chromium-browser")


def dump_dom(page: Path, query: str) -> str:
    """The page's DOM after its script ran, in headless Chromium, offline."""
    with tempfile.TemporaryDirectory() as profile:
        result = subprocess.run(
            [
                chromium(),
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                f"--user-data-dir={profile}",
                "--dump-dom",
                f"{page.as_uri()}{query}",
            ],
            capture_output=True,
            text=True,
            timeout=120,
            check=True,
        )
    return result.stdout


def visible_ids(dom: str) -> list[str]:
    ids = []
    for row in re.findall(r"<tr [^>]*>.*?</tr>", dom, flags=re.S):
        if "hidden" in row.split(">", 1)[0]:
            continue
        ids.append(re.search(r'<td class="id">([^<]*)</td>', row).group(1))
    return ids


@pytest.mark.slow
def test_page_sorts_and_filters_in_a_real_browser(tmp_path):
    if chromium() is None:
        if os.environ.get("LSS_REQUIRE_BROWSER") == "1":
            pytest.fail("Chromium is required here (LSS_REQUIRE_BROWSER=1) and was not found")
        pytest.skip("no Chromium on this machine (make test-slow installs it as root)")
    page = tmp_path / "scorecard.html"
    scorecard_html.write_scorecard_page(CARD, LEDGER, ROOT / "paper/web/scorecard.html.j2", page)

    dom = dump_dom(page, "")
    assert 'data-ready="1"' in dom
    assert visible_ids(dom) == ["a1", "a2", "b1", "b2", "b3"]
    assert "5 of 5 rows shown" in dom

    # numeric sort (not text order: "-0.3" < "-0.111" < ... < "0.25"), missing values last
    dom = dump_dom(page, "?sort=rel_error")
    assert visible_ids(dom) == ["b1", "b2", "a1", "a2", "b3"]
    dom = dump_dom(page, "?sort=rel_error&order=desc")
    assert visible_ids(dom) == ["a2", "a1", "b2", "b1", "b3"]
    dom = dump_dom(page, "?sort=published")
    assert visible_ids(dom) == ["b2", "a1", "a2", "b3", "b1"]

    dom = dump_dom(page, "?status=explained,mismatch&stage=vibration")
    assert visible_ids(dom) == ["b1", "b2", "b3"]
    assert "3 of 5 rows shown" in dom
    dom = dump_dom(page, "?q=not%20computed")
    assert visible_ids(dom) == ["b3"]
