"""Foil stage (seed 003 ch. 3): derived experiment tables, Section 2 fold model, deployment law."""

import math
from decimal import Decimal

import numpy as np
import pandas as pd

from lss import foil_tables
from pipeline import figures, ledger_text, unit_factors
from pipeline.io import write_csv, write_json
from pipeline.latex import write_macros, write_table
from pipeline.record import Recorder
from pipeline.scoring import (
    equals_prediction,
    format_prediction,
    ledger_entry,
    read_published_rows,
    span_prediction,
)
from presentation import foil as presentation
from studies import foil as study
from studies.foil_inputs import (
    G_TO_KG,
    IN_TO_M,
    STANDARD_GRAVITY,
    TABLE_NAMES,
    agrees_value,
    last_digit_units,
    status_of,
    written_like,
)

# Roundings of Table B-1's loads tried against Table B-2's gram column (ledger foil-b2-grams).
GRAM_STEPS = (1.0, 5.0, 10.0, 25.0, 50.0, 100.0)
GRAM_SIGNIFICANT_FIGURES = (2, 3, 4)


def averaging_slip_search(
    rec, inch_id: str, metre_id: str, readings_by_case, rolled_flat_in: str, factor
) -> dict:
    """The single slips in averaging one case's B-4 readings that print as B-6's inch and metre
    averages (``foil_tables.averaging_slips``): with the neighbouring rows, and the averages
    Tables B-2 and B-6 print elsewhere as the ones that could have been copied."""
    case = int(inch_id.split("-")[1])
    readings = readings_by_case[case - 1]
    neighbours = [
        readings_by_case[k - 1] for k in (case - 1, case + 1) if 1 <= k <= len(readings_by_case)
    ]
    others = {
        f"Table B-2 case {int(pid.split('-')[1])} average": rec.printed[pid]
        for pid in sorted(rec.printed)
        if pid.startswith("b2-") and pid.endswith("-lavg") and pid.split("-")[1].isdigit()
    }
    others["Table B-2 original length"] = rec.printed["b2-orig-lavg"]
    others["Table B-2 rolled-flat average"] = rolled_flat_in
    others |= {
        f"Table B-6 case {k} average": rec.printed[f"b6-{k:02d}-lavg-in"]
        for k in range(1, len(readings_by_case) + 1)
        if k != case and f"b6-{k:02d}-lavg-in" in rec.printed
    }
    slips = foil_tables.averaging_slips(readings, neighbours, others)
    printed_in, printed_m = rec.printed[inch_id], rec.printed[metre_id]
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


def conversions_of_the_other_rows(rec, readings_by_case, factor, skip) -> dict:
    """Which conversion of the mean (``foil_tables.CONVERSIONS``) prints as B-6's metre average,
    for each case whose inch average is reproduced: conversion -> the cases, as text."""
    cases = {}
    for k, readings in enumerate(readings_by_case, start=1):
        inch_id, metre_id = f"b6-{k:02d}-lavg-in", f"b6-{k:02d}-lavg-m"
        if k in skip or inch_id not in rec.printed or metre_id not in rec.printed:
            continue
        mean = sum((Decimal(r) for r in readings), Decimal(0)) / len(readings)
        if not foil_tables.prints_as(mean, rec.printed[inch_id]):
            continue
        for conversion in foil_tables.conversions_printing_as(
            mean, rec.printed[inch_id], rec.printed[metre_id], factor
        ):
            cases.setdefault(conversion, []).append(str(k))
    return {f"the {name}": ", ".join(found) for name, found in cases.items()}


def _pairs(rec, ids) -> str:
    return "; ".join(f"{pid}: printed {rec.printed[pid]}, ours {rec.value(pid):.5g}" for pid in ids)


def build_ledger(rec, tolerance, scan, model, settings, data) -> list[dict]:
    """Ledger entries; each cites only the rows that this run finds in disagreement."""
    entries = []

    def disagreeing(prefixes, suffixes):
        return [
            pid
            for pid in sorted(rec.rows)
            if pid.split("-")[0] in prefixes
            and any(pid.endswith(x) for x in suffixes)
            and not status_of(rec, pid, tolerance)
        ]

    def entry(eid, topic, source_says, finding, evidence, ids=(), always=False, predict=None):
        """Record entry ``eid`` and cite it on ``ids``; ``predict(pid)`` is what the entry's
        explanation predicts of each cited row's value (a prediction spec)."""
        ids = [pid for pid in ids if pid in rec.rows]
        if not ids and not always:
            return
        for pid in ids:
            rec.cite(pid, eid, predict(pid) if predict else "")
        entries.append(ledger_entry(eid, topic, source_says, finding, evidence))

    def slip_prediction(pid):
        """A last-digit slip of the source's arithmetic: within the configured units."""
        return format_prediction("digits", settings.slip_last_digit_units_1)

    def ocr_note(ids, quantity):
        """How many alignments of the OCR's per-fold columns would print each row as printed."""
        search = data.get("ocr_search_all", {}).get(quantity, {})
        found = [pid for pid in ids if pid in search]
        if not found:
            return ""
        return (
            "; alignments of the OCR's per-fold columns that give the printed value: "
            + ", ".join(
                f"{pid} {search[pid]['agreeing_anywhere']} of {search[pid]['alignments']}"
                for pid in found
            )
        )

    g = settings.gravity_m_per_s2
    entry(
        "foil-gravity",
        "acceleration used to turn dead weights into newtons (Tables A-2, A-7, A-9, B-2, B-6)",
        "loads are given in grams and converted to newtons without stating g",
        f"a single g reproduces the printed load columns; it is not standard gravity; the run uses "
        f"g = {g:.6g} m/s^2",
        f"of {scan['rows']} printed load values, {scan['covered']} admit one common g, in "
        f"[{scan['low']:.6f}, {scan['high']:.6f}] m/s^2; standard gravity "
        f"{STANDARD_GRAVITY:.5f} m/s^2 reproduces {scan['standard_rows']}, the configured g "
        f"{scan['configured_rows']}",
        always=True,
    )
    # Table A-2, relative contraction: the configured cases are reproduced by the source's own
    # procedure (over the reference length); the entry keeps how far that is from the definition,
    # and which procedure each of the other cases follows.
    first = data["first"]
    rc_ids = [
        f"a2-{c:02d}-rc"
        for c in settings.a2_contraction_over_reference_cases
        if f"a2-{c:02d}-rc" in rec.rows
    ]
    definition = first["relative_contraction_pct"]
    over_ref = first["relative_contraction_over_reference_pct"]
    others = [
        (pid, int(pid.split("-")[1]) - 1)
        for pid in sorted(rec.rows)
        if pid.startswith("a2-") and pid.endswith("-rc") and pid not in rc_ids
    ]
    follow_definition = sum(agrees_value(rec, pid, definition[i], tolerance) for pid, i in others)
    follow_reference = sum(agrees_value(rec, pid, over_ref[i], tolerance) for pid, i in others)
    entry(
        "foil-a2-contraction",
        "Table A-2 relative contraction, load cases "
        + ", ".join(str(c) for c in settings.a2_contraction_over_reference_cases),
        "relative contraction = (loaded - relieved extension) / loaded extension",
        "for these rows the source divided by the reference length of the folded section instead "
        "of the loaded extension; the rows are reproduced that way, and the printed values "
        "understate the defined contraction by the amounts below",
        "; ".join(
            f"{pid}: printed {rec.printed[pid]}, over the reference length "
            f"{over_ref[int(pid.split('-')[1]) - 1]:.4g}, over the loaded extension "
            f"{definition[int(pid.split('-')[1]) - 1]:.4g} "
            f"({100 * (over_ref[int(pid.split('-')[1]) - 1] / definition[int(pid.split('-')[1]) - 1] - 1):.2f} %)"
            for pid in rc_ids
        )
        + f". Of the other {len(others)} cases, {follow_definition} agree with the definition "
        f"and {follow_reference} with the reference-length division",
        [pid for pid in rc_ids if status_of(rec, pid, tolerance)],
    )
    # Table A-2, effective load: the column is written to the configured significant figures
    # (the source's rounding); the entry keeps the rows where that rounding is what makes them
    # agree, and searches the remaining ones.
    width = settings.strip_width_m
    exact_eff = first["effective_load_exact"]
    eff_ids = sorted(p for p in rec.rows if p.startswith("a2-") and p.endswith("-eff"))
    by_rounding = [
        pid
        for pid in eff_ids
        if status_of(rec, pid, tolerance)
        and not agrees_value(rec, pid, exact_eff[int(pid.split("-")[1]) - 1], tolerance)
    ]
    weights = data["a2_weights_kg"]
    open_eff = [pid for pid in eff_ids if not status_of(rec, pid, tolerance)]
    search = {}
    for pid in open_eff:
        i = int(pid.split("-")[1]) - 1
        load_id = pid.replace("-eff", "-load")
        candidates = {
            "configured g": weights[i] * settings.gravity_m_per_s2 / width,
            "standard gravity": weights[i] * STANDARD_GRAVITY / width,
        }
        if load_id in rec.printed:
            candidates["printed load / width"] = rec.printed_value(load_id) / width
        procedures = {}
        for name, value in candidates.items():
            for digits in (2, 3, 4):
                procedures[f"{name}, {digits} s.f."] = float(
                    foil_tables.round_significant(value, digits)
                )
            procedures[name] = value
        hits = [name for name, v in procedures.items() if agrees_value(rec, pid, v, tolerance)]
        best = min(procedures.items(), key=lambda kv: abs(kv[1] - rec.printed_value(pid)))
        search[pid] = (len(procedures), hits, best)
    slips_eff = [
        pid for pid in open_eff if last_digit_units(rec, pid) <= settings.slip_last_digit_units_1
    ]
    entry(
        "foil-a2-effective-load",
        "Table A-2 effective load",
        "effective load = load / strip width",
        f"the column is written to {settings.a2_effective_load_significant_figures} significant "
        f"figures; {len(by_rounding)} rows agree only that way (a zero appended to align the "
        f"decimals), and {len(slips_eff)} printed values do not follow the column's rounding "
        f"({sum(1 for p in slips_eff if search[p][1])} of them follow a rounding the column uses "
        "nowhere else): arithmetic or rounding slips in the source of at most "
        f"{settings.slip_last_digit_units_1:g} units of the last printed digit",
        "written to the column's figures: "
        + "; ".join(
            f"{pid}: printed {rec.printed[pid]}, written {rec.value(pid):.4g}, load / width "
            f"{exact_eff[int(pid.split('-')[1]) - 1]:.5g} "
            f"({100 * (rec.printed_value(pid) / exact_eff[int(pid.split('-')[1]) - 1] - 1):.2f} % "
            "printed over exact)"
            for pid in by_rounding
        )
        + ". Search (configured g, standard gravity, the printed load column; unrounded and at "
        "2, 3, 4 significant figures): "
        + "; ".join(
            f"{pid}: printed {rec.printed[pid]}, {len(hits)} of {n} procedures agree"
            + (f" ({', '.join(hits)})" if hits else "")
            + f", closest {best[0]} = {best[1]:.4g} "
            f"({last_digit_units(rec, pid, best[1]):.2f} last-digit units off)"
            for pid, (n, hits, best) in search.items()
        ),
        by_rounding + slips_eff,
        predict=slip_prediction,
    )
    # The entry explains only a case-5 value that duplicates the printed case 4 while the
    # recomputed value lies between its neighbours; any other disagreement stays unexplained.
    case5 = [pid for pid in disagreeing({"a7"}, ("-eff",)) if pid == "a7-05-eff"]
    neighbours = ("a7-04-eff", "a7-05-eff", "a7-06-eff")
    if case5 and all(pid in rec.rows and pid in rec.printed for pid in neighbours):
        duplicate = rec.printed["a7-05-eff"] == rec.printed["a7-04-eff"]
        a7_eff_others = [
            p for p in rec.rows if p.startswith("a7-") and p.endswith("-eff") and p != "a7-05-eff"
        ]
        a7_eff_agree = sum(status_of(rec, p, tolerance) for p in a7_eff_others)
        between = rec.value("a7-04-eff") < rec.value("a7-05-eff") < rec.value("a7-06-eff")
        entry(
            "foil-a7-case5-load",
            "Table A-7 effective load, load case 5",
            f"{rec.printed['a7-05-eff']} N/m for load case 5",
            "an OCR artefact, not a source slip: the printed value repeats case 4 (the OCR "
            "repeats a value of the extension column on the same lines), and the recorded load "
            "gives a value that continues the monotone column, whose other rows all follow "
            "weight x g / width",
            _pairs(rec, case5)
            + f"; printed cases 4, 5, 6: {rec.printed['a7-04-eff']}, {rec.printed['a7-05-eff']}, "
            f"{rec.printed['a7-06-eff']}; ours {rec.value('a7-04-eff'):.4g}, "
            f"{rec.value('a7-05-eff'):.4g}, {rec.value('a7-06-eff'):.4g}; the other A-7 "
            f"effective loads agree in {a7_eff_agree} of {len(a7_eff_others)}",
            case5 if duplicate and between else [],
            # what it predicts: the recomputed value continues the column between its neighbours
            predict=lambda pid: span_prediction(
                rec.printed_value(pid), [rec.value("a7-04-eff"), rec.value("a7-06-eff")]
            ),
        )
    ids = [pid for pid in disagreeing({"a7"}, ("-height",)) if math.isfinite(rec.value(pid))]
    # Which load case's five-fold mean, read to the 0.5 mm resolution, prints as each
    # disagreeing value: a shifted column shows up as a neighbouring case.
    resolution = settings.reading_resolution_m
    means = {
        int(pid.split("-")[1]): rec.value(pid)
        for pid in rec.rows
        if pid.startswith("a7-") and pid.endswith("-height") and math.isfinite(rec.value(pid))
    }

    def cases_printing_as(pid):
        return ", ".join(f"case {c}" for c in case_means_printing_as(pid)) or "no case"

    def case_means_printing_as(pid):
        target = rec.printed_value(pid)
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
        here = int(pid.split("-")[1])
        nearest = min(found, key=lambda c: abs(c - here))
        read = round(found[nearest] / resolution) * resolution
        return equals_prediction(read, rec.value(pid))

    entry(
        "foil-a7-heights",
        "Table A-7 average fold height",
        "average of the five folds of Table A-3",
        "an OCR artefact of Table A-7's column, not a source slip: printed values that are the "
        "mean of no load case where they stand (nor under any alignment of the per-fold "
        "columns); the column breaks its monotone decrease there, and a printed value that is "
        "the rounded mean of a neighbouring case shows it shifted by a row; the five-fold means "
        "are those of the transcribed folds",
        _pairs(rec, ids)
        + "; the printed value is the rounded five-fold mean of: "
        + "; ".join(f"{pid} -> {cases_printing_as(pid)}" for pid in ids)
        + ocr_note(ids, "height"),
        # only a value that another case's mean prints as shows the shifted column
        [pid for pid in ids if cases_printing_as(pid) != "no case"],
        predict=shifted_prediction,
    )
    # Table A-7 angles: which statistic of the five folds, written to whole degrees, the column
    # follows (cases whose five readings are all transcribed); the two outliers are attached
    # only when no statistic reproduces them and they lie within the stated reading accuracy.
    accuracy = settings.fold_angle_accuracy_deg
    angles = data["second"]["angles"]
    statistics = {
        "mean": lambda r: float(np.mean(r)),
        "median": lambda r: float(np.median(r)),
        "midrange": lambda r: float((np.min(r) + np.max(r)) / 2.0),
        "mean without the highest and lowest": lambda r: float(np.mean(np.sort(r)[1:-1])),
    }
    full = [
        (f"a7-{i + 1:02d}-angle", row)
        for i, row in enumerate(angles)
        if np.isfinite(row).all() and f"a7-{i + 1:02d}-angle" in rec.printed
    ]
    stat_hits = {
        name: [pid for pid, row in full if agrees_value(rec, pid, f(row), tolerance)]
        for name, f in statistics.items()
    }
    outliers = [
        pid
        for pid in disagreeing({"a7"}, ("-angle",))
        if math.isfinite(rec.value(pid)) and any(pid == p for p, _ in full)
    ]
    unreached = [pid for pid in outliers if not any(pid in hits for hits in stat_hits.values())]
    ids = [
        pid
        for pid in outliers
        if abs(rec.value(pid) - rec.printed_value(pid)) <= accuracy
        and not all(pid in hits for hits in stat_hits.values())
    ]
    gaps = [abs(rec.value(pid) - rec.printed_value(pid)) for pid in ids] or [math.nan]
    entry(
        "foil-a7-angles",
        "Table A-7 average fold angle",
        "average of the five folds of Table A-4 (estimated accuracy +-5 deg)",
        f"{len(ids)} printed means differ from the mean of the printed folds by "
        f"{min(gaps):g}-{max(gaps):g} deg, inside the stated reading accuracy; no single "
        "statistic of the five folds reproduces the whole column",
        _pairs(rec, ids)
        + f". Of the {len(full)} cases with five readings: "
        + "; ".join(
            f"{name} reproduces {len(hits)}"
            + (
                f" (of these rows {', '.join(p for p in ids if p in hits)})"
                if set(ids) & set(hits)
                else ""
            )
            for name, hits in stat_hits.items()
        )
        + f"; rows no statistic reproduces: {', '.join(unreached) or 'none'}"
        + ocr_note(ids, "angle"),
        ids,
        # what it predicts: the mean lies within the stated reading accuracy of the printed one
        predict=lambda pid: format_prediction("within_abs", accuracy),
    )
    # Table A-7 means that the transcribed per-fold tables leave open: every alignment of the
    # OCR's columns was tried (fill_from_ocr_alignments).
    searched = data.get("ocr_search", {})
    ocr_ids = sorted(searched)
    entry(
        "foil-a-ocr-alignment",
        "Tables A-3 and A-4 per-fold readings, later load cases",
        "five columns of readings, one value per load case",
        "the OCR gives some columns more values than load cases. Every way of dropping repeats "
        "inside runs of equal readings was tried; where the alignments that reproduce the most "
        "other A-7 rows all agree with a row it is reproduced, otherwise the OCR leaves the mean "
        "undetermined (the columns of folds #29 and #3 hold long runs that no printed value "
        "breaks)",
        "; ".join(
            f"{pid}: {res['alignments']} alignments, {res['survivors']} reproduce "
            f"{res['others_reproduced']} of the other {res['others']} rows; their means "
            + ", ".join(f"{v:.4g}" for v in sorted(set(np.round(res["values"], 10))))
            + f" against printed {rec.printed[pid]} ({res['agreeing']} of {res['survivors']} "
            "agree)"
            for pid, res in searched.items()
        ),
        ocr_ids,
        # what it predicts: the alignments the OCR admits give means that differ at the
        # printed precision, so no value is reproduced
        predict=lambda pid: format_prediction(
            "undetermined", min(searched[pid]["values"]), max(searched[pid]["values"])
        ),
    )

    def slips(ids):
        # Only disagreements of the size a last-digit slip accounts for; larger ones stay open.
        return [
            pid for pid in ids if last_digit_units(rec, pid) <= settings.slip_last_digit_units_1
        ]

    sq, wr = data["square"], data["wrinkle"]
    cases_b = list(range(1, len(sq["b2_grams"]) + 1))
    # Table B-2's gram column against B-1's: does any rounding of the recorded loads give it?
    b1_grams = data["b1_grams"]
    gram_ids = [f"b2-{c:02d}-grams" for c in cases_b if f"b2-{c:02d}-grams" in rec.printed]
    roundings = {f"nearest {step:g} g": np.round(b1_grams / step) * step for step in GRAM_STEPS}
    roundings |= {
        f"{d} significant figures": foil_tables.round_significant(b1_grams, d)
        for d in GRAM_SIGNIFICANT_FIGURES
    }
    rounding_hits = {
        name: sum(
            agrees_value(rec, f"b2-{c:02d}-grams", float(v), tolerance)
            for c, v in zip(cases_b, values, strict=True)
            if f"b2-{c:02d}-grams" in rec.printed
        )
        for name, values in roundings.items()
    }
    best_rounding = max(rounding_hits.items(), key=lambda kv: kv[1])
    grams_open = [pid for pid in gram_ids if not status_of(rec, pid, tolerance)]
    newton_ids = [pid.replace("-grams", "-newtons") for pid in grams_open]

    def b2_grams_prediction(pid):
        """A gram row: the recorded B-1 load stays between itself and the grams that B-2's own
        newtons imply (the printed grams lie there); a newton row: B-2's grams give it."""
        if pid.endswith("-newtons"):
            return "digits:0.5"
        implied = rec.printed_value(pid.replace("-grams", "-newtons")) / (
            settings.gravity_m_per_s2 * G_TO_KG
        )
        return span_prediction(rec.printed_value(pid), [rec.value(pid), implied])

    entry(
        "foil-b2-grams",
        "Table B-2 loads against Table B-1",
        "B-2 lists the loads of B-1",
        "B-2 lists other grams than B-1 for some cases, and no rounding of the recorded loads "
        "gives its column: a transcription slip in the source. Its newtons (and Table B-3) follow "
        "its own grams, which the run uses to reproduce them; the recorded B-1 loads differ by the "
        "amounts below",
        _pairs(rec, grams_open)
        + f". Roundings of the B-1 loads tried ({len(roundings)}): best {best_rounding[0]} "
        f"reproduces {best_rounding[1]} of {len(gram_ids)} B-2 gram values. Newtons from B-2's "
        "grams against B-1's: "
        + "; ".join(
            f"{pid}: printed {rec.printed[pid]}, B-2 grams {rec.value(pid):.5g}, B-1 grams "
            f"{sq['tension_2t_n'][int(pid.split('-')[1]) - 1]:.5g} "
            f"({100 * (rec.value(pid) / sq['tension_2t_n'][int(pid.split('-')[1]) - 1] - 1):+.2f} %)"
            for pid in newton_ids
        ),
        # the gram rows are explained by B-2's newtons following them
        [pid for pid in grams_open if status_of(rec, pid.replace("-grams", "-newtons"), tolerance)]
        + [pid for pid in newton_ids if status_of(rec, pid, tolerance)],
        predict=b2_grams_prediction,
    )
    # Table B-3's effective load: the chains the source may have used, per case.
    radius = sq["radius_m"]
    chains = {
        "B-1 grams": sq["tension_2t_n"] / 2.0 / radius,
        "B-2 grams": sq["tension_b2_n"] / 2.0 / radius,
        "B-2 printed newtons": np.array(
            [
                rec.printed_value(f"b2-{c:02d}-newtons")
                if f"b2-{c:02d}-newtons" in rec.printed
                else math.nan
                for c in cases_b
            ]
        )
        / 2.0
        / radius,
    }
    eff3_ids = [f"b3-{c:02d}-eff" for c in cases_b if f"b3-{c:02d}-eff" in rec.printed]
    garbled = {f"b3-{c:02d}-eff" for c in settings.b3_garbled_cases}
    chain_hits = {
        name: [
            pid
            for pid in eff3_ids
            if pid not in garbled
            and agrees_value(rec, pid, float(values[int(pid.split("-")[1]) - 1]), tolerance)
        ]
        for name, values in chains.items()
    }

    def chain_report(pid):
        i = int(pid.split("-")[1]) - 1
        return f"{pid} printed {rec.printed[pid]}: " + ", ".join(
            f"{name} {values[i]:.4f}" for name, values in chains.items()
        )

    eff3_open = [
        pid for pid in eff3_ids if pid not in garbled and not status_of(rec, pid, tolerance)
    ]
    chain_open = [pid for pid in eff3_open if any(pid in hits for hits in chain_hits.values())]
    by_b2_grams = [
        pid
        for pid in eff3_ids
        if status_of(rec, pid, tolerance) and pid not in chain_hits["B-1 grams"]
    ]
    entry(
        "foil-b3-chain",
        "Table B-3 effective load N = T/R: which load the source divided",
        "N = T/R with T half the applied 2T of Table B-2",
        "the column follows T from Table B-2's own grams, which the run uses; no single chain "
        "reproduces every case: the cases listed open follow B-2's rounded newtons instead",
        f"cases reproduced by each chain (of {len(eff3_ids) - len(garbled & set(eff3_ids))}): "
        + "; ".join(f"{name} {len(hits)}" for name, hits in chain_hits.items())
        + ". Open: "
        + ("; ".join(chain_report(pid) for pid in chain_open) or "none")
        + ". Reproduced through B-2's grams only: "
        + ("; ".join(chain_report(pid) for pid in by_b2_grams) or "none"),
        slips(chain_open) + by_b2_grams,
        # what it predicts: an open case stays among the chains' values (the printed one lies
        # among them); a case through B-2's grams alone is reproduced
        predict=lambda pid: (
            span_prediction(
                rec.printed_value(pid),
                [values[int(pid.split("-")[1]) - 1] for values in chains.values()],
            )
            if pid in chain_open
            else "digits:0.5"
        ),
    )
    for pid in sorted(garbled):
        if pid not in rec.rows or status_of(rec, pid, tolerance):
            continue
        i = int(pid.split("-")[1]) - 1
        # The Table B-6 rows interpolated across this case: with the OCR's value and with the
        # chain's, in the same procedure that reproduces B-6.
        as_ocr = wr["printed_b3_eff"].copy()
        as_ocr[i] = rec.printed_value(pid)
        with_ocr = foil_tables.interpolate_in_load(wr["tension_2t_n"], sq["tension_b2_n"], as_ocr)
        across = [
            k
            for k, load in enumerate(wr["tension_2t_n"])
            if sq["tension_b2_n"][max(i - 1, 0)]
            < load
            <= sq["tension_b2_n"][min(i + 1, len(cases_b) - 1)]
            and f"b6-{k + 1:02d}-eff" in rec.rows
        ]
        entry(
            f"foil-b3-row{i + 1}",
            f"Table B-3 effective load, load case {i + 1}",
            f"{rec.printed[pid]} N/m",
            "an OCR garble of the first digit: T/R of the chain gives the value below, and Table "
            "B-6, which interpolates across this case, is reproduced with that value and not with "
            "the OCR's",
            f"{_pairs(rec, [pid])} (written {written_like(rec.value(pid), rec.printed[pid])}); "
            "Table B-6 rows interpolated across this case: "
            + "; ".join(
                f"b6-{k + 1:02d}-eff printed {rec.printed[f'b6-{k + 1:02d}-eff']}: interpolated "
                f"with the chain's value {rec.value(f'b6-{k + 1:02d}-eff'):.4g}, with the OCR's "
                f"{with_ocr[k]:.4g}"
                for k in across
            ),
            [pid],
            # what it predicts: the printed value is the chain's with its first digit garbled
            predict=lambda pid: "one_digit",
        )
    # Table B-3's original radius: the segment-area rules a hand computation may have used.
    side = sq["side_m"]
    fraction = settings.square_removed_area_fraction
    radii = {
        rule: foil_tables.catenary_radius(side, fraction, rule) / IN_TO_M
        for rule in foil_tables.SEGMENT_AREA_RULES
    }
    r0 = rec.printed_value("b3-orig-radius") * IN_TO_M
    removed = {
        rule: 4.0 * foil_tables.segment_area(r0, side, rule) / side**2
        for rule in foil_tables.SEGMENT_AREA_RULES
    }
    best_rule = min(radii.items(), key=lambda kv: abs(kv[1] - rec.printed_value("b3-orig-radius")))
    entry(
        "foil-b3-radius",
        "Table B-3 original catenary radius",
        f"{rec.printed['b3-orig-radius']} in for catenaries that cut about "
        f"{100 * fraction:g} % of the square",
        "circular arcs cutting exactly the configured fraction have a larger radius; no segment "
        f"rule tried gives {rec.printed['b3-orig-radius']} in, which cuts a little more",
        f"{_pairs(rec, ['b3-orig-radius'])}; radius by segment rule: "
        + ", ".join(f"{rule} {r:.4g} in" for rule, r in radii.items())
        + f" (closest {best_rule[0]}); the printed radius removes "
        + ", ".join(f"{100 * v:.3f} % ({rule})" for rule, v in removed.items())
        + f" of the square (configured {100 * fraction:g} %)",
        disagreeing({"b3"}, ("orig-radius",)),
        # what it predicts: the radius stays among the segment rules' radii (the printed one
        # lies among them)
        predict=lambda pid: span_prediction(rec.printed_value(pid), radii.values()),
    )
    # Table B-6 average length against the B-4 readings: statistics, and every single slip in
    # averaging the printed readings (foil_tables.averaging_slips), kept when it reproduces both
    # the inch and the metre column.
    ids = disagreeing({"b6"}, ("-lavg-in", "-lavg-m"))
    length_search, slip_search = [], {}
    readings_by_case = wr["length_readings"]
    factor = Decimal(repr(IN_TO_M))
    for pid in [p for p in ids if p.endswith("-in")]:
        case = int(pid.split("-")[1])
        row = wr["lengths_in"][case - 1]
        stats = {
            "mean": float(np.mean(row)),
            "median": float(np.median(row)),
            **{
                f"mean without L{j + 1}": float(np.mean(np.delete(row, j))) for j in range(len(row))
            },
        }
        stat_hits = [n for n, v in stats.items() if agrees_value(rec, pid, v, tolerance)]
        needed = rec.printed_value(pid) * len(row) - row.sum()
        length_search.append(
            f"{pid}: {len(stat_hits)} of {len(stats)} statistics agree; the four readings sum "
            f"{-needed:.3f} in more than {len(row)} times the printed mean"
        )
        metre_id = pid.replace("-in", "-m")
        if metre_id not in rec.printed:
            continue
        slip_search[case] = averaging_slip_search(
            rec, pid, metre_id, readings_by_case, data["b2_rolled_flat_lavg_in"], factor
        )
    conversion_rows = conversions_of_the_other_rows(rec, readings_by_case, factor, slip_search)

    def slip_text(slip, readings) -> str:
        where = f"L{slip.reading} {readings[slip.reading - 1]}"
        if slip.kind == foil_tables.AVERAGING_SLIP_KINDS[4]:
            return f"{where} counted twice (five values averaged): {slip.mean:f}"
        if slip.kind == foil_tables.AVERAGING_SLIP_KINDS[8]:
            return f"{slip.used} copied: {slip.mean:f}"
        return f"{slip.kind}, {where} read {slip.used}: {slip.mean:f}"

    slip_evidence = []
    for case, found in slip_search.items():
        both, of_readings = found["both"], found["of_readings"]
        not_exact = [slip for slip in both if slip not in found["exact"]]
        slip_evidence.append(
            f"case {case}: {found['searched']} single slips searched (each digit of each reading "
            "misread as each other digit, adjacent digits transposed, a digit left out, a reading "
            "left out or counted twice, a reading of the neighbouring row or of another column, "
            f"the sum divided by {len(found['readings']) - 1} or {len(found['readings']) + 1}, an "
            f"average printed elsewhere copied); {found['inch']} print the inch average as "
            f"{found['printed_in']}, and {len(both)} of these the metre average as "
            f"{found['printed_m']} when the inch average written to its printed digits is "
            "converted: "
            + "; ".join(slip_text(slip, found["readings"]) for slip in both)
            + (
                ". Converting the exact mean instead rules out "
                + "; ".join(slip_text(slip, found["readings"]) for slip in not_exact)
                if not_exact
                else ""
            )
            + (
                f". Slips of the averaging left: {len(of_readings)} in {len(found['classes'])} "
                f"classes ({', '.join(found['classes'])}), averages {found['low']:f} to "
                f"{found['high']:f} in, all printing as the source's; the prediction takes the "
                f"average {found['value']:f} in that {found['value_count']} of them give"
                if of_readings
                else ". No slip of the averaging is left"
            )
            + (
                "; besides, "
                + ", ".join(slip.used for slip in found["copies"])
                + " prints the same digits"
                if found["copies"]
                else ""
            )
        )
    classes = sorted({kind for found in slip_search.values() for kind in found["classes"]})
    entry(
        "foil-b4-row5",
        "Table B-6 average length against Table B-4",
        "average of the four centre-to-corner lengths of B-4",
        "the B-4 readings of this case (the OCR prints them as transcribed) sum to more than "
        "B-6's average implies, and no statistic of the four gives it: the source averaged them "
        "with a slip. Several single slips reproduce both the inch and the metre value ("
        + ", ".join(classes)
        + "), and every one "
        "gives the printed digits: the printed average is accounted for, but which slip the "
        "source made cannot be told (an average printed elsewhere with the same digits is a "
        "rival the readings cannot rule out). The run keeps B-4 as printed; its average lies as "
        "far from the slipped one as the slips account for",
        _pairs(rec, ids)
        + "; "
        + "; ".join(length_search)
        + ". "
        + ". ".join(slip_evidence)
        + ". B-6's other metre averages are converted from "
        + "; ".join(f"{name} (cases {cases})" for name, cases in conversion_rows.items()),
        # explained only while slips of the averaging reproduce both printed values of the case
        [pid for pid in ids if slip_search.get(int(pid.split("-")[1]), {}).get("of_readings")],
        predict=lambda pid: equals_prediction(
            float(slip_search[int(pid.split("-")[1])]["value"])
            * (1.0 if pid.endswith("-in") else IN_TO_M),
            rec.value(pid),
        ),
    )
    # Table B-6 "based on load": the source interpolates, in B-2's loads, the columns B-3 prints.
    b6_ids = sorted(p for p in rec.rows if p.startswith("b6-") and p.endswith(("-eff", "-pct")))
    exact = {"eff": wr["effective_load"], "pct": wr["area_pct"]}
    entry(
        "foil-b6-chain",
        "Table B-6 area deployment and effective load 'based on load'",
        "percent area deployment and effective load based on load",
        "the source interpolates linearly, in Table B-2's loads, the columns that Table B-3 "
        "prints (its own rounded values and slips included); the run reproduces it that way. "
        "Interpolated in the exact recomputation from the recorded B-1 loads the values differ "
        "by the amounts below",
        "; ".join(
            f"{pid}: printed {rec.printed[pid]}, source procedure {rec.value(pid):.4g}, exact "
            f"{exact[pid.split('-')[-1]][int(pid.split('-')[1]) - 1]:.4g}"
            for pid in b6_ids
        ),
        [pid for pid in b6_ids if status_of(rec, pid, tolerance)],
    )
    # Last-digit slips of Tables B-2 and B-3, each with the procedures tried.
    ids = disagreeing({"b2", "b3"}, ("-newtons", "-pct", "-eff"))
    ids = slips([pid for pid in ids if not rec.rows[pid]["ledger"]])
    tried = []
    areas = {
        "flat area (square less the cuts)": sq["flat_area_m2"],
        "rolled-flat area": float(data["b3_rolled_flat_area_in2"]) * IN_TO_M**2,
        "full square": side**2,
    }
    for pid in ids:
        i = int(pid.split("-")[1]) - 1
        if pid.endswith("-newtons"):
            one = foil_tables.consistent_scale([sq["b2_grams"][i] * G_TO_KG], [rec.printed[pid]])
            tried.append(
                f"{pid}: g admitted by this row alone [{one['low']:.5f}, {one['high']:.5f}] "
                f"m/s^2, outside the common [{scan['low']:.5f}, {scan['high']:.5f}]"
            )
        elif pid.endswith("-pct"):
            tried.append(
                f"{pid}: printed area over "
                + ", ".join(f"{name} {100 * sq['area_m2'][i] / a:.4g}" for name, a in areas.items())
            )
        else:
            tried.append(chain_report(pid))
    entry(
        "foil-b-slips",
        "last-digit slips in Tables B-2 and B-3",
        "values computed from the recorded data",
        "isolated rows disagree in the last printed digit with every consistent constant and "
        "every procedure tried (arithmetic or rounding slips in the source)",
        _pairs(rec, ids)
        + "; units of the last printed digit: "
        + ", ".join(f"{pid} {last_digit_units(rec, pid):.2f}" for pid in ids)
        + ". Tried: "
        + "; ".join(tried),
        ids,
        predict=slip_prediction,
    )
    entry(
        "foil-eq8-factor",
        "Eqs 8-10: rms fold displacement",
        "dw = -sqrt(2EI/(N l)) d(sin theta)/sqrt(1 - sin theta), leading to Eq 9 and Eq 10",
        "differentiating Eq 6 gives half that dw; Eqs 8-10 double the mean square, so Eq 10 "
        "overstates the rms displacement by sqrt(2). The closed form of Eq 10 itself integrates "
        "Eq 9 correctly",
        f"at EI/(b^2 N l) = {model['tau_check']:g}, theta0 = {settings.figure5_theta0_deg:g} deg: "
        f"Eq 10 {model['eq10']:.6g}, Eq 9 by quadrature {model['eq9']:.6g}, Eqs 1-3 integrated "
        f"as an ODE {model['direct']:.6g} (ratio {model['eq10'] / model['direct']:.6f}); the ODE "
        f"tail's fold height {model['tail_ode'].fold_height_nd:.8f} lambda against Eq 6 "
        f"{model['tail_exact'].fold_height_nd:.8f} lambda",
        always=True,
    )
    entry(
        "foil-eq13-yield",
        "Eq 13: fold angle of a plastic hinge",
        "theta0 = asin(1 - 3 sigma_y^2 t / (8 N E)); the model is not useful for work-hardening "
        "aluminium; no yield stress is given",
        f"with the assumed sigma_y = {settings.yield_stress_pa / 1e6:g} MPa Eq 13 opens the folds "
        "far too early; the angles measured in the third test imply a hinge yield stress that "
        "rises with the tension (work hardening)",
        f"Eq 13 gives 60 deg at N = {model['hinge_60_load']:.3g} N/m (moment balance of Eqs 6 "
        f"and 11 solved numerically: {model['hinge_60_balance_deg']:.6f} deg); Table A-8 first "
        f"reaches {settings.figure5_theta0_deg:g} deg at {model['third_reaches_60_load']:.3g} N/m; "
        f"implied sigma_y from Table A-8 "
        f"{model['implied_yield_min_pa'] / 1e6:.0f}-{model['implied_yield_max_pa'] / 1e6:.0f} MPa, "
        f"median {model['implied_yield_median_pa'] / 1e6:.0f} MPa",
        always=True,
    )
    return entries


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    out = smk.output
    published = read_published_rows(smk.input.published)
    tables = {
        name: pd.read_csv(smk.input[name], dtype=str, keep_default_na=False) for name in TABLE_NAMES
    }
    inputs = study.build_inputs(smk.params.cfg, tables, published)
    results = study.run(inputs)
    entries = build_ledger(
        results.rows, inputs.tolerance, results.scan, results.model, inputs.settings, results.data
    )
    with figures.batch():  # the figures are written side by side at the end
        recorder = Recorder(published)
        presentation.record(
            recorder, results, ledger_text.read_templates(smk.input.notes_text), entries
        )
        recorder.write(out.reproduced, out.ledger)
        written = presentation.frames(results)
        paths = {"derived": out.derived, "summary": out.summary_csv, "fit": out.fit_csv}
        paths["model"] = out.model_csv
        for name, frame in written.items():
            write_csv(frame, paths[name])
        tex = {"summary": out.summary_tex, "fit": out.fit_tex, "model": out.model_tex}
        specs = presentation.table_specs(results)
        for name, frame in presentation.tables(results, written).items():
            write_table(frame, tex[name], **specs[name])
        write_macros(out.macros, "Foil", presentation.macros(results, written["derived"]))
        write_json(presentation.headline(results), out.headline)
        for name, draw in presentation.FIGURES.items():
            figures.save(draw(results), out[name])


main(snakemake)  # noqa: F821  (injected by Snakemake)
