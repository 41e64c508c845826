"""The foil study's findings (seed 003 ch. 3): for the rows that disagree with the print, the
procedures the source may have followed, searched, and the ledger entries that explain them.

:func:`findings` cites each explained row with the entry and what the entry predicts of its
value (a :data:`Prediction`), and returns the entries as :class:`Finding`: the entry's id, its
template in paper/ledger/foil.yaml and the facts the template is filled from. Every entry cites
only the rows that this run finds in disagreement; an entry with no such row is not recorded
(except the ones marked always: findings about the equations).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from decimal import Decimal

import numpy as np

from lss import foil_tables
from studies.foil_inputs import (
    G_TO_KG,
    IN_TO_M,
    STANDARD_GRAVITY,
    FoilInputs,
    ScoredRows,
    agrees_value,
    last_digit_units,
    status_of,
    written_like,
)

# Roundings of Table B-1's loads tried against Table B-2's gram column (ledger foil-b2-grams).
GRAM_STEPS = (1.0, 5.0, 10.0, 25.0, 50.0, 100.0)
GRAM_SIGNIFICANT_FIGURES = (2, 3, 4)
# Significant figures of the procedures tried on Table A-2's open effective loads.
A2_SEARCH_SIGNIFICANT_FIGURES = (2, 3, 4)
# What an entry predicts of a cited row's value: ``("span", printed, readings)`` (the row
# stays among the readings' values), ``("equals", value, reproduced)`` (the source's
# procedure gives ``value``), or a prediction kind and its arguments (``("digits", 3.0)``).
Prediction = tuple


@dataclass(frozen=True)
class Finding:
    """One ledger entry: its id, its template (a key of paper/ledger/foil.yaml) and facts."""

    id: str
    template: str
    facts: Mapping


class _Ledger:
    """The entries found so far, and the citations they made on the scored rows."""

    def __init__(self, rows: ScoredRows):
        self.rows = rows
        self.found: list[Finding] = []

    def entry(
        self,
        eid: str,
        facts: Mapping,
        ids: Sequence[str] = (),
        always: bool = False,
        predict: Callable[[str], Prediction] | None = None,
        template: str | None = None,
    ) -> None:
        """Record entry ``eid`` and cite it on ``ids``; ``predict(pid)`` is what the entry's
        explanation predicts of each cited row's value."""
        ids = [pid for pid in ids if pid in self.rows.rows]
        if not ids and not always:
            return
        for pid in ids:
            self.rows.cite(pid, eid, predict(pid) if predict else None)
        self.found.append(Finding(eid, template or eid, dict(facts)))


def _case(pid: str) -> int:
    """The load case of a published id such as ``a7-05-eff``."""
    return int(pid.split("-")[1])


def _pairs(rows: ScoredRows, ids) -> list[dict]:
    """Each row's printed and reproduced value, for the evidence."""
    return [{"id": pid, "printed": rows.printed[pid], "ours": rows.value(pid)} for pid in ids]


def _ocr_counts(search: Mapping, ids) -> list[dict]:
    """How many alignments of the OCR's per-fold columns print each row as printed."""
    return [
        {
            "id": pid,
            "agreeing_anywhere": search[pid]["agreeing_anywhere"],
            "alignments": search[pid]["alignments"],
        }
        for pid in ids
        if pid in search
    ]


def averaging_slip_search(
    rows: ScoredRows, inch_id: str, metre_id: str, readings_by_case, rolled_flat_in: str, factor
) -> dict:
    """The single slips in averaging one case's B-4 readings that print as B-6's inch and metre
    averages (``foil_tables.averaging_slips``): with the neighbouring rows, and the averages
    Tables B-2 and B-6 print elsewhere as the ones that could have been copied (labelled
    ``<table kind>:<case>``: ``b2-case``, ``b2-original``, ``b2-rolled-flat``, ``b6-case``)."""
    case = _case(inch_id)
    readings = readings_by_case[case - 1]
    neighbours = [
        readings_by_case[k - 1] for k in (case - 1, case + 1) if 1 <= k <= len(readings_by_case)
    ]
    others = {
        f"b2-case:{_case(pid)}": rows.printed[pid]
        for pid in sorted(rows.printed)
        if pid.startswith("b2-") and pid.endswith("-lavg") and pid.split("-")[1].isdigit()
    }
    others["b2-original:"] = rows.printed["b2-orig-lavg"]
    others["b2-rolled-flat:"] = rolled_flat_in
    others |= {
        f"b6-case:{k}": rows.printed[f"b6-{k:02d}-lavg-in"]
        for k in range(1, len(readings_by_case) + 1)
        if k != case and f"b6-{k:02d}-lavg-in" in rows.printed
    }
    slips = foil_tables.averaging_slips(readings, neighbours, others)
    printed_in, printed_m = rows.printed[inch_id], rows.printed[metre_id]
    both = foil_tables.slips_reproducing(slips, printed_in, printed_m, factor)
    exact = foil_tables.slips_reproducing(
        slips, printed_in, printed_m, factor, foil_tables.CONVERSIONS[:1]
    )
    # Slips of the averaging itself; a copied average explains nothing of the readings and is
    # reported beside them as a rival.
    copied = foil_tables.AVERAGING_SLIP_KINDS[8]
    of_readings = [slip for slip in both if slip.kind != copied]
    means = [slip.mean for slip in of_readings]
    # the average most candidates give; ties to the first listed
    value = max(dict.fromkeys(means), key=means.count) if means else None
    return {
        "readings": readings,
        "searched": len(slips),
        "inch": sum(foil_tables.prints_as(slip.mean, printed_in) for slip in slips),
        "both": both,
        "of_readings": of_readings,
        "copies": [slip for slip in both if slip.kind == copied],
        "exact": exact,
        "classes": list(dict.fromkeys(slip.kind for slip in of_readings)),
        "low": min(means) if means else None,
        "high": max(means) if means else None,
        "value": value,
        "value_count": means.count(value),
        "printed_in": printed_in,
        "printed_m": printed_m,
    }


def conversions_of_the_other_rows(rows: ScoredRows, readings_by_case, factor, skip) -> list:
    """Which conversion of the mean (``foil_tables.CONVERSIONS``) prints as B-6's metre average,
    for each case whose inch average is reproduced: the conversion and its cases."""
    cases = {}
    for k, readings in enumerate(readings_by_case, start=1):
        inch_id, metre_id = f"b6-{k:02d}-lavg-in", f"b6-{k:02d}-lavg-m"
        if k in skip or inch_id not in rows.printed or metre_id not in rows.printed:
            continue
        mean = sum((Decimal(r) for r in readings), Decimal(0)) / len(readings)
        if not foil_tables.prints_as(mean, rows.printed[inch_id]):
            continue
        for conversion in foil_tables.conversions_printing_as(
            mean, rows.printed[inch_id], rows.printed[metre_id], factor
        ):
            cases.setdefault(conversion, []).append(k)
    return [{"conversion": name, "cases": found} for name, found in cases.items()]


def _slip_facts(slip: foil_tables.AveragingSlip, readings) -> dict:
    """One averaging slip for the evidence: its kind (``twice``, ``copied`` or ``reading``)."""
    if slip.kind == foil_tables.AVERAGING_SLIP_KINDS[4]:
        form = "twice"
    elif slip.kind == foil_tables.AVERAGING_SLIP_KINDS[8]:
        form = "copied"
    else:
        form = "reading"
    return {
        "form": form,
        "kind": slip.kind,
        "reading": slip.reading,
        "reading_text": readings[slip.reading - 1] if slip.reading else "",
        "used": slip.used,
        "mean": slip.mean,
    }


def findings(inputs: FoilInputs, rows: ScoredRows, data: dict, scan: dict, model: dict) -> list:
    """The ledger's findings; cites the rows each explains (``rows.cite``)."""
    settings, tolerance = inputs.settings, inputs.tolerance
    ledger = _Ledger(rows)
    common = {"settings": dataclasses.asdict(settings), "standard_gravity": STANDARD_GRAVITY}

    def entry(eid, facts, ids=(), always=False, predict=None, template=None):
        ledger.entry(eid, common | facts, ids, always, predict, template)

    def disagreeing(prefixes, suffixes):
        return [
            pid
            for pid in sorted(rows.rows)
            if pid.split("-")[0] in prefixes
            and any(pid.endswith(x) for x in suffixes)
            and not status_of(rows, pid, tolerance)
        ]

    def slip_prediction(pid):
        """A last-digit slip of the source's arithmetic: within the configured units."""
        return ("digits", settings.slip_last_digit_units_1)

    entry("foil-gravity", {"scan": scan}, always=True)
    _a2_contraction(entry, rows, tolerance, settings, data)
    _a2_effective_load(entry, rows, tolerance, settings, data, slip_prediction)
    _a7_case5(entry, rows, tolerance, disagreeing)
    _a7_heights(entry, rows, settings, data, disagreeing)
    _a7_angles(entry, rows, tolerance, settings, data, disagreeing)
    _ocr_alignment(entry, rows, data)
    _b2_grams(entry, rows, tolerance, settings, data)
    chains = _b3_chain(entry, rows, tolerance, settings, data)
    _b3_garbled_rows(entry, rows, tolerance, settings, data)
    _b3_radius(entry, rows, settings, data, disagreeing)
    _b4_row5(entry, rows, tolerance, data, disagreeing)
    _b6_chain(entry, rows, tolerance, data)
    _b_slips(entry, rows, settings, data, scan, disagreeing, slip_prediction, chains)
    _equations(entry, settings, model)
    return ledger.found


def _a2_contraction(entry, rows, tolerance, settings, data) -> None:
    """Table A-2, relative contraction: the configured cases are reproduced by the source's own
    procedure (over the reference length); the entry keeps how far that is from the definition,
    and which procedure each of the other cases follows."""
    first = data["first"]
    rc_ids = [
        f"a2-{c:02d}-rc"
        for c in settings.a2_contraction_over_reference_cases
        if f"a2-{c:02d}-rc" in rows.rows
    ]
    definition = first["relative_contraction_pct"]
    over_ref = first["relative_contraction_over_reference_pct"]
    others = [
        (pid, _case(pid) - 1)
        for pid in sorted(rows.rows)
        if pid.startswith("a2-") and pid.endswith("-rc") and pid not in rc_ids
    ]
    cases = []
    for pid in rc_ids:
        i = _case(pid) - 1
        cases.append(
            {
                "id": pid,
                "printed": rows.printed[pid],
                "over_reference": over_ref[i],
                "definition": definition[i],
                "understated_pct": 100 * (over_ref[i] / definition[i] - 1),
            }
        )
    facts = {
        "cases": cases,
        "others": len(others),
        "follow_definition": sum(
            agrees_value(rows, pid, definition[i], tolerance) for pid, i in others
        ),
        "follow_reference": sum(
            agrees_value(rows, pid, over_ref[i], tolerance) for pid, i in others
        ),
    }
    entry(
        "foil-a2-contraction",
        facts,
        [pid for pid in rc_ids if status_of(rows, pid, tolerance)],
    )


def _a2_effective_load(entry, rows, tolerance, settings, data, slip_prediction) -> None:
    """Table A-2, effective load: the column is written to the configured significant figures
    (the source's rounding); the entry keeps the rows where that rounding is what makes them
    agree, and searches the remaining ones."""
    width = settings.strip_width_m
    exact_eff = data["first"]["effective_load_exact"]
    eff_ids = sorted(p for p in rows.rows if p.startswith("a2-") and p.endswith("-eff"))
    by_rounding = [
        pid
        for pid in eff_ids
        if status_of(rows, pid, tolerance)
        and not agrees_value(rows, pid, exact_eff[_case(pid) - 1], tolerance)
    ]
    weights = data["a2_weights_kg"]
    open_eff = [pid for pid in eff_ids if not status_of(rows, pid, tolerance)]
    search = {}
    for pid in open_eff:
        i = _case(pid) - 1
        load_id = pid.replace("-eff", "-load")
        candidates = {
            "configured_g": weights[i] * settings.gravity_m_per_s2 / width,
            "standard_gravity": weights[i] * STANDARD_GRAVITY / width,
        }
        if load_id in rows.printed:
            candidates["printed_load"] = rows.printed_value(load_id) / width
        procedures = {}
        for name, value in candidates.items():
            for digits in A2_SEARCH_SIGNIFICANT_FIGURES:
                procedures[(name, digits)] = float(foil_tables.round_significant(value, digits))
            procedures[(name, None)] = value
        hits = [name for name, v in procedures.items() if agrees_value(rows, pid, v, tolerance)]
        best = min(procedures.items(), key=lambda kv: abs(kv[1] - rows.printed_value(pid)))
        search[pid] = (len(procedures), hits, best)
    slips_eff = [
        pid for pid in open_eff if last_digit_units(rows, pid) <= settings.slip_last_digit_units_1
    ]

    def procedure(key):
        return {"source": key[0], "digits": key[1]}

    facts = {
        "by_rounding": [
            {
                "id": pid,
                "printed": rows.printed[pid],
                "written": rows.value(pid),
                "exact": exact_eff[_case(pid) - 1],
                "printed_over_exact_pct": 100
                * (rows.printed_value(pid) / exact_eff[_case(pid) - 1] - 1),
            }
            for pid in by_rounding
        ],
        "slips": len(slips_eff),
        "slips_following_other_rounding": sum(1 for p in slips_eff if search[p][1]),
        "search_figures": A2_SEARCH_SIGNIFICANT_FIGURES,
        "search": [
            {
                "id": pid,
                "printed": rows.printed[pid],
                "procedures": n,
                "hits": [procedure(hit) for hit in hits],
                "best": procedure(best[0]),
                "best_value": best[1],
                "best_units_off": last_digit_units(rows, pid, best[1]),
            }
            for pid, (n, hits, best) in search.items()
        ],
    }
    entry("foil-a2-effective-load", facts, by_rounding + slips_eff, predict=slip_prediction)


def _a7_case5(entry, rows, tolerance, disagreeing) -> None:
    """The entry explains only a case-5 value that duplicates the printed case 4 while the
    recomputed value lies between its neighbours; any other disagreement stays unexplained."""
    case5 = [pid for pid in disagreeing({"a7"}, ("-eff",)) if pid == "a7-05-eff"]
    neighbours = ("a7-04-eff", "a7-05-eff", "a7-06-eff")
    if not (case5 and all(pid in rows.rows and pid in rows.printed for pid in neighbours)):
        return
    duplicate = rows.printed["a7-05-eff"] == rows.printed["a7-04-eff"]
    others = [
        p for p in rows.rows if p.startswith("a7-") and p.endswith("-eff") and p != "a7-05-eff"
    ]
    between = rows.value("a7-04-eff") < rows.value("a7-05-eff") < rows.value("a7-06-eff")
    facts = {
        "pairs": _pairs(rows, case5),
        "ours": {pid: rows.value(pid) for pid in neighbours},
        "others_agree": sum(status_of(rows, p, tolerance) for p in others),
        "others": len(others),
    }
    entry(
        "foil-a7-case5-load",
        facts,
        case5 if duplicate and between else [],
        # what it predicts: the recomputed value continues the column between its neighbours
        predict=lambda pid: (
            "span",
            rows.printed_value(pid),
            [rows.value("a7-04-eff"), rows.value("a7-06-eff")],
        ),
    )


def _a7_heights(entry, rows, settings, data, disagreeing) -> None:
    """Which load case's five-fold mean, read to the 0.5 mm resolution, prints as each
    disagreeing Table A-7 height: a shifted column shows up as a neighbouring case."""
    ids = [pid for pid in disagreeing({"a7"}, ("-height",)) if math.isfinite(rows.value(pid))]
    resolution = settings.reading_resolution_m
    means = {
        _case(pid): rows.value(pid)
        for pid in rows.rows
        if pid.startswith("a7-") and pid.endswith("-height") and math.isfinite(rows.value(pid))
    }

    def case_means_printing_as(pid):
        target = rows.printed_value(pid)
        return {
            c: m
            for c, m in sorted(means.items())
            if abs(round(m / resolution) * resolution - target) < 0.5 * resolution
        }

    def shifted_prediction(pid):
        """What the shifted column predicts: the printed value is the mean, read to the
        resolution, of the case nearest this one that prints as it, and this case's mean lies
        as far from it as computed."""
        found = case_means_printing_as(pid)
        here = _case(pid)
        nearest = min(found, key=lambda c: abs(c - here))
        read = round(found[nearest] / resolution) * resolution
        return ("equals", read, rows.value(pid))

    facts = {
        "pairs": _pairs(rows, ids),
        "shifted": [{"id": pid, "cases": list(case_means_printing_as(pid))} for pid in ids],
        "ocr": _ocr_counts(data.get("ocr_search_all", {}).get("height", {}), ids),
    }
    entry(
        "foil-a7-heights",
        facts,
        # only a value that another case's mean prints as shows the shifted column
        [pid for pid in ids if case_means_printing_as(pid)],
        predict=shifted_prediction,
    )


# Statistics of five fold readings tried against Table A-7's angle column.
ANGLE_STATISTICS = {
    "mean": lambda r: float(np.mean(r)),
    "median": lambda r: float(np.median(r)),
    "midrange": lambda r: float((np.min(r) + np.max(r)) / 2.0),
    "trimmed_mean": lambda r: float(np.mean(np.sort(r)[1:-1])),
}


def _a7_angles(entry, rows, tolerance, settings, data, disagreeing) -> None:
    """Table A-7 angles: which statistic of the five folds, written to whole degrees, the column
    follows (cases whose five readings are all transcribed); the two outliers are attached
    only when no statistic reproduces them and they lie within the stated reading accuracy."""
    accuracy = settings.fold_angle_accuracy_deg
    angles = data["second"]["angles"]
    full = [
        (f"a7-{i + 1:02d}-angle", row)
        for i, row in enumerate(angles)
        if np.isfinite(row).all() and f"a7-{i + 1:02d}-angle" in rows.printed
    ]
    stat_hits = {
        name: [pid for pid, row in full if agrees_value(rows, pid, f(row), tolerance)]
        for name, f in ANGLE_STATISTICS.items()
    }
    outliers = [
        pid
        for pid in disagreeing({"a7"}, ("-angle",))
        if math.isfinite(rows.value(pid)) and any(pid == p for p, _ in full)
    ]
    unreached = [pid for pid in outliers if not any(pid in hits for hits in stat_hits.values())]
    ids = [
        pid
        for pid in outliers
        if abs(rows.value(pid) - rows.printed_value(pid)) <= accuracy
        and not all(pid in hits for hits in stat_hits.values())
    ]
    gaps = [abs(rows.value(pid) - rows.printed_value(pid)) for pid in ids] or [math.nan]
    facts = {
        "cited": len(ids),
        "gap_min": min(gaps),
        "gap_max": max(gaps),
        "pairs": _pairs(rows, ids),
        "full": len(full),
        "statistics": [
            {"statistic": name, "count": len(hits), "cited": [p for p in ids if p in hits]}
            for name, hits in stat_hits.items()
        ],
        "unreached": unreached,
        "ocr": _ocr_counts(data.get("ocr_search_all", {}).get("angle", {}), ids),
    }
    entry(
        "foil-a7-angles",
        facts,
        ids,
        # what it predicts: the mean lies within the stated reading accuracy of the printed one
        predict=lambda pid: ("within_abs", accuracy),
    )


def _ocr_alignment(entry, rows, data) -> None:
    """Table A-7 means that the transcribed per-fold tables leave open: every alignment of the
    OCR's columns was tried (``studies.foil_derived.fill_from_ocr_alignments``)."""
    searched = data.get("ocr_search", {})
    facts = {
        "searched": [
            {
                "id": pid,
                "alignments": res["alignments"],
                "survivors": res["survivors"],
                "others_reproduced": res["others_reproduced"],
                "others": res["others"],
                "means": sorted(set(np.round(res["values"], 10))),
                "printed": rows.printed[pid],
                "agreeing": res["agreeing"],
            }
            for pid, res in searched.items()
        ]
    }
    entry(
        "foil-a-ocr-alignment",
        facts,
        sorted(searched),
        # what it predicts: the alignments the OCR admits give means that differ at the
        # printed precision, so no value is reproduced
        predict=lambda pid: (
            "undetermined",
            min(searched[pid]["values"]),
            max(searched[pid]["values"]),
        ),
    )


def _slips(rows: ScoredRows, settings, ids) -> list[str]:
    """Only disagreements of the size a last-digit slip accounts for; larger ones stay open."""
    return [pid for pid in ids if last_digit_units(rows, pid) <= settings.slip_last_digit_units_1]


def _b2_grams(entry, rows, tolerance, settings, data) -> None:
    """Table B-2's gram column against B-1's: does any rounding of the recorded loads give it?"""
    square = data["square"]
    cases_b = list(range(1, len(square["b2_grams"]) + 1))
    # Table B-2's gram column against B-1's: does any rounding of the recorded loads give it?
    b1_grams = data["b1_grams"]
    gram_ids = [f"b2-{c:02d}-grams" for c in cases_b if f"b2-{c:02d}-grams" in rows.printed]
    roundings = {("step", step): np.round(b1_grams / step) * step for step in GRAM_STEPS}
    roundings |= {
        ("figures", d): foil_tables.round_significant(b1_grams, d) for d in GRAM_SIGNIFICANT_FIGURES
    }
    rounding_hits = {
        name: sum(
            agrees_value(rows, f"b2-{c:02d}-grams", float(v), tolerance)
            for c, v in zip(cases_b, values, strict=True)
            if f"b2-{c:02d}-grams" in rows.printed
        )
        for name, values in roundings.items()
    }
    best_rounding = max(rounding_hits.items(), key=lambda kv: kv[1])
    grams_open = [pid for pid in gram_ids if not status_of(rows, pid, tolerance)]
    newton_ids = [pid.replace("-grams", "-newtons") for pid in grams_open]

    def b2_grams_prediction(pid):
        """A gram row: the recorded B-1 load stays between itself and the grams that B-2's own
        newtons imply (the printed grams lie there); a newton row: B-2's grams give it."""
        if pid.endswith("-newtons"):
            return ("digits", 0.5)
        implied = rows.printed_value(pid.replace("-grams", "-newtons")) / (
            settings.gravity_m_per_s2 * G_TO_KG
        )
        return ("span", rows.printed_value(pid), [rows.value(pid), implied])

    facts = {
        "pairs": _pairs(rows, grams_open),
        "roundings": len(roundings),
        "best_rounding": {"rule": best_rounding[0][0], "amount": best_rounding[0][1]},
        "best_rounding_hits": best_rounding[1],
        "gram_rows": len(gram_ids),
        "newtons": [
            {
                "id": pid,
                "printed": rows.printed[pid],
                "b2": rows.value(pid),
                "b1": square["tension_2t_n"][_case(pid) - 1],
                "pct": 100 * (rows.value(pid) / square["tension_2t_n"][_case(pid) - 1] - 1),
            }
            for pid in newton_ids
        ],
    }
    entry(
        "foil-b2-grams",
        facts,
        # the gram rows are explained by B-2's newtons following them
        [pid for pid in grams_open if status_of(rows, pid.replace("-grams", "-newtons"), tolerance)]
        + [pid for pid in newton_ids if status_of(rows, pid, tolerance)],
        predict=b2_grams_prediction,
    )


def _b3_chain(entry, rows, tolerance, settings, data) -> dict:
    """Table B-3's effective load N = T/R: which load the source divided. Returns the chains
    (chain -> N per case, N/m) for the slips' evidence."""
    square = data["square"]
    cases_b = list(range(1, len(square["b2_grams"]) + 1))
    # Table B-3's effective load: the chains the source may have used, per case.
    radius = square["radius_m"]
    chains = {
        "b1_grams": square["tension_2t_n"] / 2.0 / radius,
        "b2_grams": square["tension_b2_n"] / 2.0 / radius,
        "b2_printed_newtons": np.array(
            [
                rows.printed_value(f"b2-{c:02d}-newtons")
                if f"b2-{c:02d}-newtons" in rows.printed
                else math.nan
                for c in cases_b
            ]
        )
        / 2.0
        / radius,
    }
    eff3_ids = [f"b3-{c:02d}-eff" for c in cases_b if f"b3-{c:02d}-eff" in rows.printed]
    garbled = {f"b3-{c:02d}-eff" for c in settings.b3_garbled_cases}
    chain_hits = {
        name: [
            pid
            for pid in eff3_ids
            if pid not in garbled
            and agrees_value(rows, pid, float(values[_case(pid) - 1]), tolerance)
        ]
        for name, values in chains.items()
    }
    eff3_open = [
        pid for pid in eff3_ids if pid not in garbled and not status_of(rows, pid, tolerance)
    ]
    chain_open = [pid for pid in eff3_open if any(pid in hits for hits in chain_hits.values())]
    by_b2_grams = [
        pid
        for pid in eff3_ids
        if status_of(rows, pid, tolerance) and pid not in chain_hits["b1_grams"]
    ]
    facts = {
        "scored": len(eff3_ids) - len(garbled & set(eff3_ids)),
        "chain_hits": [{"chain": name, "count": len(hits)} for name, hits in chain_hits.items()],
        "open": [_chain_report(rows, chains, pid) for pid in chain_open],
        "by_b2_grams": [_chain_report(rows, chains, pid) for pid in by_b2_grams],
    }
    entry(
        "foil-b3-chain",
        facts,
        _slips(rows, settings, chain_open) + by_b2_grams,
        # what it predicts: an open case stays among the chains' values (the printed one lies
        # among them); a case through B-2's grams alone is reproduced
        predict=lambda pid: (
            (
                "span",
                rows.printed_value(pid),
                [values[_case(pid) - 1] for values in chains.values()],
            )
            if pid in chain_open
            else ("digits", 0.5)
        ),
    )
    return chains


def _b3_garbled_rows(entry, rows, tolerance, settings, data) -> None:
    """Table B-3's rows the OCR garbled (configured): the chain's value, and the Table B-6 rows
    interpolated across the case with it and with the OCR's."""
    square = data["square"]
    cases_b = list(range(1, len(square["b2_grams"]) + 1))
    wrinkle = data["wrinkle"]
    garbled = {f"b3-{c:02d}-eff" for c in settings.b3_garbled_cases}
    for pid in sorted(garbled):
        if pid not in rows.rows or status_of(rows, pid, tolerance):
            continue
        i = _case(pid) - 1
        # The Table B-6 rows interpolated across this case: with the OCR's value and with the
        # chain's, in the same procedure that reproduces B-6.
        as_ocr = wrinkle["printed_b3_eff"].copy()
        as_ocr[i] = rows.printed_value(pid)
        with_ocr = foil_tables.interpolate_in_load(
            wrinkle["tension_2t_n"], square["tension_b2_n"], as_ocr
        )
        across = [
            k
            for k, load in enumerate(wrinkle["tension_2t_n"])
            if square["tension_b2_n"][max(i - 1, 0)]
            < load
            <= square["tension_b2_n"][min(i + 1, len(cases_b) - 1)]
            and f"b6-{k + 1:02d}-eff" in rows.rows
        ]
        facts = {
            "case": i + 1,
            "id": pid,
            "pairs": _pairs(rows, [pid]),
            "written": written_like(rows.value(pid), rows.printed[pid]),
            "across": [
                {
                    "id": f"b6-{k + 1:02d}-eff",
                    "printed": rows.printed[f"b6-{k + 1:02d}-eff"],
                    "chain": rows.value(f"b6-{k + 1:02d}-eff"),
                    "ocr": with_ocr[k],
                }
                for k in across
            ],
        }
        entry(
            f"foil-b3-row{i + 1}",
            facts,
            [pid],
            # what it predicts: the printed value is the chain's with its first digit garbled
            predict=lambda pid: ("one_digit",),
            template="foil-b3-row",
        )


def _b3_radius(entry, rows, settings, data, disagreeing) -> None:
    """Table B-3's original radius: the segment-area rules a hand computation may have used."""
    square = data["square"]
    # Table B-3's original radius: the segment-area rules a hand computation may have used.
    side = square["side_m"]
    fraction = settings.square_removed_area_fraction
    radii = {
        rule: foil_tables.catenary_radius(side, fraction, rule) / IN_TO_M
        for rule in foil_tables.SEGMENT_AREA_RULES
    }
    printed_radius = rows.printed_value("b3-orig-radius") * IN_TO_M
    removed = {
        rule: 4.0 * foil_tables.segment_area(printed_radius, side, rule) / side**2
        for rule in foil_tables.SEGMENT_AREA_RULES
    }
    best_rule = min(radii.items(), key=lambda kv: abs(kv[1] - rows.printed_value("b3-orig-radius")))
    facts = {
        "pairs": _pairs(rows, ["b3-orig-radius"]),
        "fraction_pct": 100 * fraction,
        "radii": [{"rule": rule, "radius_in": r} for rule, r in radii.items()],
        "closest": best_rule[0],
        "removed": [{"rule": rule, "pct": 100 * v} for rule, v in removed.items()],
    }
    entry(
        "foil-b3-radius",
        facts,
        disagreeing({"b3"}, ("orig-radius",)),
        # what it predicts: the radius stays among the segment rules' radii (the printed one
        # lies among them)
        predict=lambda pid: ("span", rows.printed_value(pid), list(radii.values())),
    )


def _chain_report(rows, chains, pid) -> dict:
    """A B-3 effective load against the value of each chain."""
    i = _case(pid) - 1
    return {
        "id": pid,
        "printed": rows.printed[pid],
        "chains": [{"chain": name, "value": values[i]} for name, values in chains.items()],
    }


def _b4_row5(entry, rows, tolerance, data, disagreeing) -> None:
    """Table B-6 average length against the B-4 readings: statistics, and every single slip in
    averaging the printed readings (``foil_tables.averaging_slips``), kept when it reproduces
    both the inch and the metre column."""
    wrinkle = data["wrinkle"]
    ids = disagreeing({"b6"}, ("-lavg-in", "-lavg-m"))
    length_search, slip_search = [], {}
    readings_by_case = wrinkle["length_readings"]
    factor = Decimal(repr(IN_TO_M))
    for pid in [p for p in ids if p.endswith("-in")]:
        case = _case(pid)
        row = wrinkle["lengths_in"][case - 1]
        stats = {
            "mean": float(np.mean(row)),
            "median": float(np.median(row)),
            **{f"without {j + 1}": float(np.mean(np.delete(row, j))) for j in range(len(row))},
        }
        stat_hits = [n for n, v in stats.items() if agrees_value(rows, pid, v, tolerance)]
        needed = rows.printed_value(pid) * len(row) - row.sum()
        length_search.append(
            {
                "id": pid,
                "hits": len(stat_hits),
                "statistics": len(stats),
                "excess_in": -needed,
                "readings": len(row),
            }
        )
        metre_id = pid.replace("-in", "-m")
        if metre_id not in rows.printed:
            continue
        slip_search[case] = averaging_slip_search(
            rows, pid, metre_id, readings_by_case, data["b2_rolled_flat_lavg_in"], factor
        )
    conversion_rows = conversions_of_the_other_rows(rows, readings_by_case, factor, slip_search)
    searches = []
    for case, found in slip_search.items():
        readings = found["readings"]
        searches.append(
            {
                "case": case,
                "searched": found["searched"],
                "readings": len(readings),
                "inch": found["inch"],
                "printed_in": found["printed_in"],
                "printed_m": found["printed_m"],
                "both": [_slip_facts(slip, readings) for slip in found["both"]],
                "not_exact": [
                    _slip_facts(slip, readings)
                    for slip in found["both"]
                    if slip not in found["exact"]
                ],
                "of_readings": len(found["of_readings"]),
                "classes": found["classes"],
                "low": found["low"],
                "high": found["high"],
                "value": found["value"],
                "value_count": found["value_count"],
                "copies": [slip.used for slip in found["copies"]],
            }
        )
    facts = {
        "pairs": _pairs(rows, ids),
        "classes": sorted({kind for found in slip_search.values() for kind in found["classes"]}),
        "length_search": length_search,
        "searches": searches,
        "conversions": conversion_rows,
    }
    entry(
        "foil-b4-row5",
        facts,
        # explained only while slips of the averaging reproduce both printed values of the case
        [pid for pid in ids if slip_search.get(_case(pid), {}).get("of_readings")],
        predict=lambda pid: (
            "equals",
            float(slip_search[_case(pid)]["value"]) * (1.0 if pid.endswith("-in") else IN_TO_M),
            rows.value(pid),
        ),
    )


def _b6_chain(entry, rows, tolerance, data) -> None:
    """Table B-6 "based on load": the source interpolates, in B-2's loads, the columns B-3
    prints."""
    wrinkle = data["wrinkle"]
    b6_ids = sorted(p for p in rows.rows if p.startswith("b6-") and p.endswith(("-eff", "-pct")))
    exact = {"eff": wrinkle["effective_load"], "pct": wrinkle["area_pct"]}
    facts = {
        "rows": [
            {
                "id": pid,
                "printed": rows.printed[pid],
                "source": rows.value(pid),
                "exact": exact[pid.split("-")[-1]][_case(pid) - 1],
            }
            for pid in b6_ids
        ]
    }
    entry("foil-b6-chain", facts, [pid for pid in b6_ids if status_of(rows, pid, tolerance)])


def _b_slips(entry, rows, settings, data, scan, disagreeing, slip_prediction, chains) -> None:
    """Last-digit slips of Tables B-2 and B-3, each with the procedures tried."""
    square = data["square"]
    ids = disagreeing({"b2", "b3"}, ("-newtons", "-pct", "-eff"))
    ids = [
        pid
        for pid in ids
        if not rows.rows[pid]["ledger"]
        and last_digit_units(rows, pid) <= settings.slip_last_digit_units_1
    ]
    areas = {
        "flat": square["flat_area_m2"],
        "rolled_flat": float(data["b3_rolled_flat_area_in2"]) * IN_TO_M**2,
        "square": square["side_m"] ** 2,
    }
    tried = []
    for pid in ids:
        i = _case(pid) - 1
        if pid.endswith("-newtons"):
            one = foil_tables.consistent_scale(
                [square["b2_grams"][i] * G_TO_KG], [rows.printed[pid]]
            )
            tried.append({"form": "newtons", "id": pid, "low": one["low"], "high": one["high"]})
        elif pid.endswith("-pct"):
            tried.append(
                {
                    "form": "area",
                    "id": pid,
                    "areas": [
                        {"area": name, "pct": 100 * square["area_m2"][i] / a}
                        for name, a in areas.items()
                    ],
                }
            )
        else:
            tried.append({"form": "chain"} | _chain_report(rows, chains, pid))
    facts = {
        "pairs": _pairs(rows, ids),
        "units": [{"id": pid, "units": last_digit_units(rows, pid)} for pid in ids],
        "tried": tried,
        "scan": scan,
    }
    entry("foil-b-slips", facts, ids, predict=slip_prediction)


def _equations(entry, settings, model) -> None:
    """Findings about Section 2's equations: Eq 10's factor and Eq 13's yield stress."""
    entry(
        "foil-eq8-factor",
        {
            "tau_check": model.tau_check,
            "eq10": model.eq10,
            "eq9": model.eq9,
            "direct": model.direct,
            "ratio": model.eq10 / model.direct,
            "tail_ode_height": model.tail_ode.fold_height_nd,
            "tail_exact_height": model.tail_exact.fold_height_nd,
        },
        always=True,
    )
    entry(
        "foil-eq13-yield",
        {
            "yield_mpa": settings.yield_stress_pa / 1e6,
            "hinge_60_load": model.hinge_60_load,
            "hinge_60_balance_deg": model.hinge_60_balance_deg,
            "third_reaches_60_load": model.third_reaches_60_load,
            "implied_min_mpa": model.implied_yield_min_pa / 1e6,
            "implied_max_mpa": model.implied_yield_max_pa / 1e6,
            "implied_median_mpa": model.implied_yield_median_pa / 1e6,
        },
        always=True,
    )
