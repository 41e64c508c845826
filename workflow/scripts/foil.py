"""Foil stage (seed 003 ch. 3): derived experiment tables, Section 2 fold model, deployment law."""

import itertools
import math
from decimal import ROUND_HALF_UP, Decimal

import numpy as np
import pandas as pd

from lss import foil_fit, foil_fold, foil_tables
from lss.units import to_si
from pipeline import figures, unit_factors
from pipeline.io import write_csv, write_json
from pipeline.latex import number_tex, write_macros, write_table
from pipeline.scoring import (
    equals_prediction,
    format_prediction,
    ledger_entry,
    printed_decimal,
    read_published,
    rounds_to_printed,
    span_prediction,
    write_ledger,
    write_reproduced,
)

# factors that earlier jobs found: pint is imported only for a unit pair none has met
unit_factors.install()

IN_TO_M = to_si(1.0, "inch", "m")
G_TO_KG = to_si(1.0, "gram", "kg")
STANDARD_GRAVITY = to_si(1.0, "standard_gravity", "m/s^2")
TESTS = ("first", "second", "third")
# Roundings of Table B-1's loads tried against Table B-2's gram column (ledger foil-b2-grams).
GRAM_STEPS = (1.0, 5.0, 10.0, 25.0, 50.0, 100.0)
GRAM_SIGNIFICANT_FIGURES = (2, 3, 4)


def read_table(path) -> pd.DataFrame:
    return pd.read_csv(path, dtype=str, keep_default_na=False)


def numbers(column: pd.Series) -> np.ndarray:
    """Printed strings as floats; an empty cell is NaN."""
    return np.array([float(v) if v.strip() else math.nan for v in column])


def wide_by_fold(frame: pd.DataFrame, value: str, cases: int):
    """cases x folds arrays of readings and of 'not measurable' flags from a long table."""
    folds = sorted({int(f) for f in frame["fold"]})
    values = np.full((cases, len(folds)), np.nan)
    censored = np.zeros((cases, len(folds)), dtype=bool)
    for _, row in frame.iterrows():
        i, j = int(row["load_case"]) - 1, folds.index(int(row["fold"]))
        if i >= cases:
            continue
        values[i, j] = float(row[value]) if row[value] else math.nan
        censored[i, j] = row["qualifier"] == "not_measurable"
    return values, censored


class Recorder:
    """Collects reproduced rows keyed by published id, with ledger references."""

    def __init__(self, published: pd.DataFrame):
        self.printed = dict(zip(published["id"], published["published"], strict=True))
        self.rows: dict[str, dict] = {}

    def put(self, pid: str, value: float, note: str = "", ledger: str = "") -> None:
        if pid not in self.printed:
            return  # the table printed nothing there (n/a or missing)
        self.rows[pid] = {
            "id": pid,
            "reproduced": float(value),
            "note": note,
            "ledger": ledger,
        }

    def cite(self, pid: str, ledger: str, prediction: str = "") -> None:
        self.rows[pid]["ledger"] = ledger
        self.rows[pid]["prediction"] = prediction

    def value(self, pid: str) -> float:
        return self.rows[pid]["reproduced"]

    def printed_value(self, pid: str) -> float:
        return float(printed_decimal(self.printed[pid]))

    def rel(self, pid: str) -> float:
        return self.value(pid) / self.printed_value(pid) - 1.0


def derived_tables(inp, cfg, rec: Recorder) -> dict:
    """Recompute Tables A-2, A-7, A-9, B-2, B-3, B-6 and record them; return data for figures."""
    g, width = cfg["gravity_m_per_s2"], cfg["strip_width_m"]
    ref = cfg["strip_folded_length_m"]
    out = {}

    a1 = read_table(inp.a1)
    a2 = foil_tables.strip_first_test(
        numbers(a1["weight_g"]) * G_TO_KG,
        numbers(a1["loaded_extension_m"]),
        numbers(a1["relieved_extension_m"]),
        g,
        width,
        ref,
    )
    # The source's own procedure for two columns: the effective load written to a fixed number
    # of significant figures, and the relative contraction of some cases over the reference
    # length (ledger foil-a2-contraction, foil-a2-effective-load keep how far that is off).
    over_reference = foil_tables.relative_contraction_pct(
        numbers(a1["loaded_extension_m"]), numbers(a1["relieved_extension_m"]), ref
    )
    eff_written = foil_tables.round_significant(
        a2["effective_load_n_per_m"], cfg["a2_effective_load_significant_figures"]
    )
    slipped = set(cfg["a2_contraction_over_reference_cases"])
    for i, c in enumerate(a1["load_case"].astype(int)):
        rec.put(f"a2-{c:02d}-load", a2["load_n"][i])
        rec.put(f"a2-{c:02d}-ext", a2["extension_loaded_pct"][i])
        if c in slipped:
            rec.put(
                f"a2-{c:02d}-rc",
                over_reference[i],
                "the source's procedure here: over the reference length, not the loaded extension",
            )
        else:
            rec.put(f"a2-{c:02d}-rc", a2["relative_contraction_pct"][i])
        rec.put(
            f"a2-{c:02d}-eff",
            eff_written[i],
            "load / width written to the column's significant figures",
        )
        rec.put(f"a2-{c:02d}-extsq", a2["extension_loaded_squared_pct"][i])
    out["first"] = {
        "effective_load": a2["effective_load_n_per_m"],
        "loaded_m": numbers(a1["loaded_extension_m"]),
        "extension_pct": a2["extension_loaded_pct"],
        "relative_contraction_pct": a2["relative_contraction_pct"],
        "relative_contraction_over_reference_pct": over_reference,
        "effective_load_exact": a2["effective_load_n_per_m"],
        "extension_squared_pct": a2["extension_loaded_squared_pct"],
    }

    a3 = read_table(inp.a3_loads)
    cases = len(a3)
    eff7 = foil_tables.strip_effective_load(numbers(a3["weight_g"]) * G_TO_KG, g, width)
    ext7 = foil_tables.percent_of(numbers(a3["loaded_extension_m"]), ref)
    heights, h_censored = wide_by_fold(read_table(inp.a3_heights), "fold_height_m", cases)
    angles, a_censored = wide_by_fold(read_table(inp.a4_angles), "fold_angle_deg", cases)
    mean_h, all_small = foil_tables.fold_means(heights, h_censored)
    mean_a, _ = foil_tables.fold_means(angles, a_censored)
    resolution = cfg["reading_resolution_m"]
    for i in range(cases):
        c = i + 1
        rec.put(f"a7-{c:02d}-eff", eff7[i])
        rec.put(f"a7-{c:02d}-ext", ext7[i])
        if math.isfinite(mean_a[i]):
            rec.put(f"a7-{c:02d}-angle", mean_a[i], "mean of the five transcribed folds")
        if all_small[i]:
            rec.put(
                f"a7-{c:02d}-height",
                resolution,
                "all five folds too small to read: resolution",
            )
        elif math.isfinite(mean_h[i]):
            rec.put(f"a7-{c:02d}-height", mean_h[i], "mean of the five transcribed folds")
    out["second"] = {
        "effective_load": eff7,
        "loaded_m": numbers(a3["loaded_extension_m"]),
        "extension_pct": ext7,
        "mean_height_m": mean_h,
        "mean_angle_deg": mean_a,
        "angles": angles,
    }

    a8 = read_table(inp.a8)
    eff9 = foil_tables.strip_effective_load(numbers(a8["weight_g"]) * G_TO_KG, g, width)
    ext9 = foil_tables.percent_of(numbers(a8["loaded_extension_m"]), ref)
    for i, c in enumerate(a8["load_case"].astype(int)):
        rec.put(f"a9-{c:02d}-eff", eff9[i])
        rec.put(f"a9-{c:02d}-ext", ext9[i])
    height8 = numbers(a8["fold_height_loaded_m"])
    out["third"] = {
        "effective_load": eff9,
        "loaded_m": numbers(a8["loaded_extension_m"]),
        "extension_pct": ext9,
        "angle_deg": numbers(a8["fold_angle_loaded_deg"]),
        "height_m": height8,
        "height_bound": (a8["fold_height_qualifier"] == "less_than").to_numpy(),
    }

    # Square sheet (App. B): lengths in inches in the tables, SI inside.
    side = cfg["square_side_in"] * IN_TO_M
    removed = cfg["square_removed_area_fraction"]
    corner = side / math.sqrt(2.0)
    flat_area = (1.0 - removed) * side**2
    radius0 = foil_tables.catenary_radius(side, removed)
    rec.put("b2-orig-lavg", corner / IN_TO_M, "half diagonal of the square")
    rec.put("b3-orig-area", flat_area / IN_TO_M**2, "square less the four catenary cuts")
    rec.put(
        "b3-orig-radius",
        radius0 / IN_TO_M,
        "circular arcs cutting the configured fraction",
    )
    rec.put("s3-square-side", side)
    out["square"] = {"side_m": side, "corner_m": corner, "flat_area_m2": flat_area}
    out["square"]["radius0_m"] = radius0

    b1 = read_table(inp.b1)
    b1_cases = sorted({int(c) for c in b1["load_case"]})
    lengths = np.array(
        [numbers(b1.loc[b1["load_case"] == str(c), "center_to_corner_length_in"]) for c in b1_cases]
    )
    grams = np.array(
        [float(b1.loc[b1["load_case"] == str(c), "tension_load_2t_g"].iloc[0]) for c in b1_cases]
    )
    tension_2t = foil_tables.weight_force(grams * G_TO_KG, g)
    # The source's chain: Table B-2 converts its own gram column (which differs from B-1 in
    # three cases, ledger foil-b2-grams), and Table B-3 divides half of that load by R.
    b2_grams = np.array(
        [
            rec.printed_value(f"b2-{c:02d}-grams") if f"b2-{c:02d}-grams" in rec.printed else b1
            for c, b1 in zip(b1_cases, grams, strict=True)
        ]
    )
    tension_b2 = foil_tables.weight_force(b2_grams * G_TO_KG, g)
    mean_len, len_pct = foil_tables.square_length_deployment(lengths * IN_TO_M, corner)
    for i, c in enumerate(b1_cases):
        rec.put(f"b2-{c:02d}-grams", grams[i], "Table B-1 load")
        rec.put(f"b2-{c:02d}-newtons", tension_b2[i], "Table B-2's own grams times g")
        rec.put(f"b2-{c:02d}-lavg", mean_len[i] / IN_TO_M)
        rec.put(f"b2-{c:02d}-pct", len_pct[i])

    b3 = read_table(inp.b3)
    numbered = b3[b3["load_case"].str.isdigit()]
    area = numbers(numbered["area_in2"]) * IN_TO_M**2
    radius = numbers(numbered["radius_in"]) * IN_TO_M
    eff_b3, area_pct = foil_tables.square_area_table(tension_2t, area, radius, flat_area)
    eff_b3_source, _ = foil_tables.square_area_table(tension_b2, area, radius, flat_area)
    for i, c in enumerate(numbered["load_case"].astype(int)):
        if math.isfinite(eff_b3[i]):
            rec.put(f"b3-{c:02d}-eff", eff_b3_source[i], "T/R from Table B-2's own grams")
        if math.isfinite(area_pct[i]):
            rec.put(f"b3-{c:02d}-pct", area_pct[i])
    original_row = b3[b3["load_case"] == "original"].iloc[0]
    rec.put(
        "b3-orig-pct",
        100.0 * float(original_row["area_in2"]) * IN_TO_M**2 / flat_area,
        "recorded original area over the square less its catenary cuts",
    )
    flat_row = b3[b3["load_case"] == "rolled_flat"].iloc[0]
    out["b3_rolled_flat_area_in2"] = float(flat_row["area_in2"])
    rec.put("b3-flat-pct", 100.0 * float(flat_row["area_in2"]) * IN_TO_M**2 / flat_area)
    out["square"].update(
        {
            "tension_2t_n": tension_2t,
            "effective_load": eff_b3,
            "area_pct": area_pct,
            "b2_grams": b2_grams,
            "tension_b2_n": tension_b2,
            "effective_load_source": eff_b3_source,
            "area_m2": area,
            "radius_m": radius,
        }
    )
    out["square"]["length_pct"] = len_pct

    b4 = read_table(inp.b4)
    b4_cases = sorted({int(c) for c in b4["load_case"]})
    grams4 = np.array(
        [float(b4.loc[b4["load_case"] == str(c), "tension_load_2t_g"].iloc[0]) for c in b4_cases]
    )
    len4 = np.array(
        [numbers(b4.loc[b4["load_case"] == str(c), "center_to_corner_length_in"]) for c in b4_cases]
    )
    b5 = read_table(inp.b5)
    h5 = np.array(
        [numbers(b5.loc[b5["load_case"] == str(c), "fold_wrinkle_height_in"]) for c in b4_cases]
    )
    tension4 = foil_tables.weight_force(grams4 * G_TO_KG, g)
    mean_len4 = len4.mean(axis=1) * IN_TO_M
    mean_h4 = h5.mean(axis=1) * IN_TO_M
    pct6 = foil_tables.interpolate_in_load(tension4, tension_2t, area_pct)
    eff6 = foil_tables.interpolate_in_load(tension4, tension_2t, eff_b3)
    # The source's Table B-6: the same interpolation, in Table B-2's loads, of the columns that
    # Table B-3 prints; where the OCR garbled a B-3 value the chain's value, written to the
    # printed digits, stands in (ledger foil-b3-row14).
    printed_eff3, printed_pct3 = [], []
    garbled = set(cfg["b3_garbled_cases"])
    for i, c in enumerate(numbered["load_case"].astype(int)):
        pid = f"b3-{c:02d}-eff"
        if pid not in rec.printed:
            printed_eff3.append(math.nan)
        elif c in garbled:
            printed_eff3.append(written_like(eff_b3_source[i], rec.printed[pid]))
        else:
            printed_eff3.append(rec.printed_value(pid))
        pct_id = f"b3-{c:02d}-pct"
        printed_pct3.append(rec.printed_value(pct_id) if pct_id in rec.printed else math.nan)
    pct6_source = foil_tables.interpolate_in_load(tension4, tension_b2, printed_pct3)
    eff6_source = foil_tables.interpolate_in_load(tension4, tension_b2, printed_eff3)
    for i, c in enumerate(b4_cases):
        rec.put(f"b6-{c:02d}-newtons", tension4[i])
        rec.put(f"b6-{c:02d}-lavg-in", mean_len4[i] / IN_TO_M)
        rec.put(f"b6-{c:02d}-lavg-m", mean_len4[i])
        rec.put(f"b6-{c:02d}-h-in", mean_h4[i] / IN_TO_M)
        rec.put(f"b6-{c:02d}-h-m", mean_h4[i])
        rec.put(f"b6-{c:02d}-pct", pct6_source[i], "interpolated in the printed Table B-3")
        rec.put(f"b6-{c:02d}-eff", eff6_source[i], "interpolated in the printed Table B-3")
    out["wrinkle"] = {
        "tension_2t_n": tension4,
        "height_m": mean_h4,
        "effective_load": eff6,
    }
    out["wrinkle"]["area_pct"] = pct6
    out["wrinkle"]["effective_load_source"] = eff6_source
    out["wrinkle"]["area_pct_source"] = pct6_source
    out["wrinkle"]["printed_b3_eff"] = np.array(printed_eff3)
    out["wrinkle"]["lengths_in"] = len4
    # The readings as printed (their digits, for the search over averaging slips).
    out["wrinkle"]["length_readings"] = [
        list(b4.loc[b4["load_case"] == str(c), "center_to_corner_length_in"]) for c in b4_cases
    ]
    # Table B-2's average of the first test's sheet rolled flat: a measured average that no
    # published row scores, among the averages the source could have copied.
    b2 = read_table(inp.b2)
    out["b2_rolled_flat_lavg_in"] = b2.loc[
        b2["load_case"] == "rolled_flat", "average_length_in"
    ].iloc[0]

    rec.put("s3-folded-length", cfg["strip_fold_count"] * cfg["fold_spacing_m"])
    rec.put("a-flat-shortening", ref - cfg["strip_rolled_flat_length_m"])
    out["a2_weights_kg"] = numbers(a1["weight_g"]) * G_TO_KG
    out["a3_weights_kg"] = numbers(a3["weight_g"]) * G_TO_KG
    out["a8_weights_kg"] = numbers(a8["weight_g"]) * G_TO_KG
    out["b1_grams"], out["b4_grams"] = grams, grams4
    return out


def agrees_value(rec: Recorder, pid: str, value: float, tolerance: dict) -> bool:
    """Whether ``value`` would score as ``pid``'s printed number (digits or stated tolerance)."""
    if not math.isfinite(value):
        return False
    if rounds_to_printed(value, rec.printed[pid]):
        return True
    tol = tolerance.get(pid)
    return tol is not None and abs(value / rec.printed_value(pid) - 1.0) <= tol


def ocr_alignment_search(path, token_column: str, suffix: str, rec, tolerance) -> dict:
    """Five-fold means of Table A-7 from every alignment of the OCR's fold columns.

    Each column of Table A-3 or A-4 is kept as the OCR prints it; an alignment drops repeats
    inside runs until the column has one value per load case (``run_shortenings``). For each
    A-7 row (``a7-<case>-<suffix>``) the alignments that reproduce the most of the *other*
    printed rows survive; the row is reproduced when every survivor's mean agrees with it.
    Returns, per row, the alignment count, the survivors' means and whether they agree.
    """
    table = read_table(path)
    cases = {int(n) for n in table["load_cases"]}
    if len(cases) != 1:
        raise ValueError(f"{path}: the fold columns cover different numbers of load cases")
    count = cases.pop()
    per_fold = [
        foil_tables.run_shortenings([float(t) for t in row[token_column].split()], count)
        for _, row in table.iterrows()
    ]
    if not all(per_fold):
        raise ValueError(f"{path}: a fold column cannot be shortened to {count} values")
    means = np.array([np.mean(combo, axis=0) for combo in itertools.product(*per_fold)])
    ids = [f"a7-{c:02d}-{suffix}" for c in range(1, count + 1)]
    hits = np.array(
        [
            [
                pid in rec.printed and agrees_value(rec, pid, m[k], tolerance)
                for k, pid in enumerate(ids)
            ]
            for m in means
        ]
    )
    out = {}
    for k, pid in enumerate(ids):
        if pid not in rec.printed:
            continue
        others = np.delete(hits, k, axis=1).sum(axis=1)
        survivors = others == others.max()
        values = means[survivors, k]
        out[pid] = {
            "alignments": len(means),
            "survivors": int(survivors.sum()),
            "others_reproduced": int(others.max()),
            "others": count - 1,
            "values": values,
            "agree": bool(hits[survivors, k].all()),
            "agreeing": int(hits[survivors, k].sum()),
            "agreeing_anywhere": int(hits[:, k].sum()),
            "best": float(values[np.argmin(np.abs(values - rec.printed_value(pid)))]),
        }
    return out


def fill_from_ocr_alignments(inp, rec, tolerance) -> tuple[dict, dict]:
    """A-7 means that the transcribed per-fold tables leave open, from the OCR alignment search.

    Returns the rows filled and the searches of every row (by quantity).
    """
    searches = {
        "height": ocr_alignment_search(inp.a3_ocr, "ocr_tokens_m", "height", rec, tolerance),
        "angle": ocr_alignment_search(inp.a4_ocr, "ocr_tokens_deg", "angle", rec, tolerance),
    }
    found = {}
    for results in searches.values():
        for pid, res in results.items():
            if pid in rec.rows:
                continue  # the transcribed per-fold tables give this mean
            found[pid] = res
            if res["agree"]:
                rec.put(
                    pid,
                    float(np.mean(res["values"])),
                    f"mean over the {res['survivors']} OCR alignments that reproduce the most "
                    "other rows; all of them agree",
                )
            else:
                rec.put(
                    pid,
                    math.nan,
                    f"the {res['survivors']} OCR alignments that reproduce the most other rows "
                    "do not all agree (ledger foil-a-ocr-alignment)",
                )
    return found, searches


def averaging_slip_search(
    rec: Recorder, inch_id: str, metre_id: str, readings_by_case, rolled_flat_in: str, factor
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


def conversions_of_the_other_rows(rec: Recorder, readings_by_case, factor, skip) -> dict:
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


def written_like(value: float, printed: str) -> float:
    """``value`` rounded half up to the decimals of ``printed``."""
    quantum = Decimal(1).scaleb(printed_decimal(printed).as_tuple().exponent)
    return float(Decimal(repr(float(value))).quantize(quantum, rounding=ROUND_HALF_UP))


def gravity_scan(published: pd.DataFrame, data: dict, cfg) -> dict:
    """Which g reproduces the printed load columns, and how many rows standard gravity misses.

    Uses every column that is weight times g (A-2 load; A-7, A-9 effective load times the
    strip width; B-2 newtons with B-2's own grams, B-6 newtons).
    """
    pub = dict(zip(published["id"], published["published"], strict=True))
    width = cfg["strip_width_m"]
    pairs = []
    for i, mass in enumerate(data["a2_weights_kg"]):
        pairs.append((mass, pub.get(f"a2-{i + 1:02d}-load")))
    for key, masses in (("a7", data["a3_weights_kg"]), ("a9", data["a8_weights_kg"])):
        for i, mass in enumerate(masses):
            pairs.append((mass / width, pub.get(f"{key}-{i + 1:02d}-eff")))
    # Table B-2's newtons follow its own gram column (ledger foil-b2-grams).
    for key, grams in (("b2", data["square"]["b2_grams"]), ("b6", data["b4_grams"])):
        for i, gram in enumerate(grams):
            pairs.append((gram * G_TO_KG, pub.get(f"{key}-{i + 1:02d}-newtons")))
    pairs = [(m, p) for m, p in pairs if p is not None and m > 0]
    masses, printed = [m for m, _ in pairs], [p for _, p in pairs]
    scan = foil_tables.consistent_scale(masses, printed)

    def admitted(g):
        return sum(
            foil_tables.consistent_scale([m], [p])["low"]
            <= g
            <= foil_tables.consistent_scale([m], [p])["high"]
            for m, p in pairs
        )

    return scan | {
        "standard_rows": admitted(STANDARD_GRAVITY),
        "configured_rows": admitted(cfg["gravity_m_per_s2"]),
    }


def fold_model(cfg, data) -> dict:
    """Section 2: Eq 10 against Eq 9 and Eqs 1-3, Eq 6, Eq 13, and the model against test 3."""
    stiffness = foil_fold.bending_stiffness_per_width(
        cfg["youngs_modulus_pa"], cfg["foil_thickness_m"]
    )
    theta5 = math.radians(cfg["figure5_theta0_deg"])
    tail_ode = foil_fold.tail_from_far_field(theta5)
    tail_exact = foil_fold.tail_closed_form(theta5)
    tau_check = cfg["figure2_tension_parameter_max"] / 10.0
    eq10 = float(foil_fold.rms_ratio_eq10(tau_check, theta5))
    eq9 = foil_fold.rms_ratio_eq9_quadrature(tau_check, theta5)
    direct = float(foil_fold.rms_ratio_direct(tau_check, theta5))

    half_cell = cfg["fold_spacing_m"] / 2.0  # the source's b: folds are 2b apart
    third = data["third"]
    rows = []
    for load, angle, height, ext in zip(
        third["effective_load"],
        third["angle_deg"],
        third["height_m"],
        third["extension_pct"],
        strict=True,
    ):
        lam = foil_fold.boundary_layer_length(stiffness, load)
        theta0 = math.radians(angle)
        if angle >= 90.0:
            periodic_u, tail_u, w0 = 0.0, 0.0, 0.0
        else:
            tail = foil_fold.tail_closed_form(theta0)
            tail_u = tail.shortening_nd * lam / half_cell
            periodic = foil_fold.periodic_arc(theta0, half_cell / lam)
            periodic_u, w0 = periodic.undeployed_fraction, periodic.fold_height_nd * lam
        rows.append(
            {
                "effective_load_n_per_m": load,
                "fold_angle_deg": angle,
                "measured_undeployed_pct": 100.0 - ext,
                "tail_model_undeployed_pct": 100.0 * tail_u,
                "periodic_model_undeployed_pct": 100.0 * periodic_u,
                "boundary_layer_over_b": lam / half_cell,
                "measured_fold_height_m": height,
                "model_fold_height_m": w0,
                "eq6_60deg_fold_height_m": float(
                    foil_fold.fold_height_eq6(stiffness, load, theta5)
                ),
                "eq13_angle_deg": math.degrees(
                    float(
                        foil_fold.hinge_angle_eq13(
                            cfg["yield_stress_pa"],
                            cfg["foil_thickness_m"],
                            cfg["youngs_modulus_pa"],
                            load,
                        )
                    )
                ),
                "implied_yield_stress_pa": float(
                    foil_fold.implied_yield_stress(
                        theta0, cfg["foil_thickness_m"], cfg["youngs_modulus_pa"], load
                    )
                ),
            }
        )
    compare = pd.DataFrame(rows)
    # Eq 13 against the moment balance it comes from, at the tension where theta0 = 60 deg.
    k = (
        3.0
        * cfg["yield_stress_pa"] ** 2
        * cfg["foil_thickness_m"]
        / (8.0 * cfg["youngs_modulus_pa"])
    )
    n60 = k / (1.0 - math.sin(theta5))
    balance = foil_fold.hinge_angle_from_moment_balance(
        cfg["yield_stress_pa"], cfg["foil_thickness_m"], cfg["youngs_modulus_pa"], n60
    )
    opened = compare["fold_angle_deg"] < 90.0
    return {
        "stiffness": stiffness,
        "tail_ode": tail_ode,
        "tail_exact": tail_exact,
        "tau_check": tau_check,
        "eq10": eq10,
        "eq9": eq9,
        "direct": direct,
        "compare": compare,
        "hinge_open_load": k,  # N at which Eq 13 gives theta0 = 0
        "hinge_60_load": n60,
        "hinge_60_balance_deg": math.degrees(balance),
        "third_reaches_60_load": float(
            compare.loc[
                compare["fold_angle_deg"] >= cfg["figure5_theta0_deg"],
                "effective_load_n_per_m",
            ].min()
        ),
        "implied_yield_median_pa": float(compare.loc[opened, "implied_yield_stress_pa"].median()),
        "implied_yield_min_pa": float(compare.loc[opened, "implied_yield_stress_pa"].min()),
        "implied_yield_max_pa": float(compare.loc[opened, "implied_yield_stress_pa"].max()),
    }


def deployment_law(cfg, data) -> dict:
    """Fit u = a N^-p to the three strip tests: pooled, per test, and with L_F as reference."""
    umax = cfg["fit_max_undeployed_fraction"]
    ref, flat = cfg["strip_folded_length_m"], cfg["strip_rolled_flat_length_m"]

    def points(reference):
        loads, us, tags = [], [], []
        for test in TESTS:
            d = data[test]
            u = 1.0 - d["loaded_m"] / reference
            keep = (u < umax) & (u > 0.0) & (d["effective_load"] > 0.0)
            loads += list(d["effective_load"][keep])
            us += list(u[keep])
            tags += [test] * int(keep.sum())
        return np.array(loads), np.array(us), np.array(tags)

    loads, us, tags = points(ref)
    pooled = foil_fit.fit_power_law(loads, us)
    per_test = {t: foil_fit.fit_power_law(loads[tags == t], us[tags == t]) for t in TESTS}
    loads_f, us_f, _ = points(flat)
    pooled_flat = foil_fit.fit_power_law(loads_f, us_f)
    conf = cfg["fit_confidence"]
    rows = []
    for label, law in [
        ("pooled", pooled),
        *per_test.items(),
        ("pooled, L_F reference", pooled_flat),
    ]:
        row = {
            "data": label,
            "points": law.points,
            "a": law.a,
            "p": law.p,
            "p_se": law.p_se,
            "residual_sd_ln": law.residual_sd,
        }
        for target in cfg["fit_target_deployed_fractions"]:
            u_target = 1.0 - target
            tag = f"{100 * target:g}"
            row[f"load_{tag}_n_per_m"] = law.load_for(u_target)
            lo, hi = law.load_interval(u_target, conf)
            row[f"load_{tag}_low"], row[f"load_{tag}_high"] = lo, hi
        rows.append(row)
    # The square sheet against the strip law: undeployed area over twice the strips' undeployed
    # length (a sheet shortened by u in both directions loses about 2u of its area).
    sq = data["square"]
    u_area = 1.0 - sq["area_pct"] / 100.0
    in_range = (u_area < umax) & np.isfinite(sq["effective_load"])
    square_ratio = u_area[in_range] / (2.0 * pooled.undeployed(sq["effective_load"][in_range]))
    return {
        "square_ratio": square_ratio,
        "square_loads": sq["effective_load"][in_range],
        "pooled": pooled,
        "per_test": per_test,
        "pooled_flat": pooled_flat,
        "table": pd.DataFrame(rows),
        "points": (loads, us, tags),
        "max_load": float(max(data[t]["effective_load"].max() for t in TESTS)),
    }


def status_of(rec: Recorder, pid: str, tolerance: dict) -> bool:
    """Whether a reproduced row agrees (printed digits or stated tolerance), as the scorecard asks."""
    value = rec.value(pid)
    if not math.isfinite(value):
        return False
    if rounds_to_printed(value, rec.printed[pid]):
        return True
    tol = tolerance.get(pid)
    return tol is not None and abs(rec.rel(pid)) <= tol


def last_digit_units(rec: Recorder, pid: str, value: float | None = None) -> float:
    """How many units of the printed last digit ``value`` (default: the row's) is off."""
    printed = printed_decimal(rec.printed[pid])
    value = rec.value(pid) if value is None else value
    return abs(value - float(printed)) / 10.0 ** printed.as_tuple().exponent


def _pairs(rec: Recorder, ids) -> str:
    return "; ".join(f"{pid}: printed {rec.printed[pid]}, ours {rec.value(pid):.5g}" for pid in ids)


def build_ledger(rec: Recorder, tolerance, scan, model, cfg, data) -> list[dict]:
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
        return format_prediction("digits", cfg["slip_last_digit_units_1"])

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

    g = cfg["gravity_m_per_s2"]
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
        for c in cfg["a2_contraction_over_reference_cases"]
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
        + ", ".join(str(c) for c in cfg["a2_contraction_over_reference_cases"]),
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
    width = cfg["strip_width_m"]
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
            "configured g": weights[i] * cfg["gravity_m_per_s2"] / width,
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
        pid for pid in open_eff if last_digit_units(rec, pid) <= cfg["slip_last_digit_units_1"]
    ]
    entry(
        "foil-a2-effective-load",
        "Table A-2 effective load",
        "effective load = load / strip width",
        f"the column is written to {cfg['a2_effective_load_significant_figures']} significant "
        f"figures; {len(by_rounding)} rows agree only that way (a zero appended to align the "
        f"decimals), and {len(slips_eff)} printed values do not follow the column's rounding "
        f"({sum(1 for p in slips_eff if search[p][1])} of them follow a rounding the column uses "
        "nowhere else): arithmetic or rounding slips in the source of at most "
        f"{cfg['slip_last_digit_units_1']:g} units of the last printed digit",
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
    resolution = cfg["reading_resolution_m"]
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
    accuracy = cfg["fold_angle_accuracy_deg"]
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
        return [pid for pid in ids if last_digit_units(rec, pid) <= cfg["slip_last_digit_units_1"]]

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
            cfg["gravity_m_per_s2"] * G_TO_KG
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
    garbled = {f"b3-{c:02d}-eff" for c in cfg["b3_garbled_cases"]}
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
    fraction = cfg["square_removed_area_fraction"]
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
        f"at EI/(b^2 N l) = {model['tau_check']:g}, theta0 = {cfg['figure5_theta0_deg']:g} deg: "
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
        f"with the assumed sigma_y = {cfg['yield_stress_pa'] / 1e6:g} MPa Eq 13 opens the folds "
        "far too early; the angles measured in the third test imply a hinge yield stress that "
        "rises with the tension (work hardening)",
        f"Eq 13 gives 60 deg at N = {model['hinge_60_load']:.3g} N/m (moment balance of Eqs 6 "
        f"and 11 solved numerically: {model['hinge_60_balance_deg']:.6f} deg); Table A-8 first "
        f"reaches {cfg['figure5_theta0_deg']:g} deg at {model['third_reaches_60_load']:.3g} N/m; "
        f"implied sigma_y from Table A-8 "
        f"{model['implied_yield_min_pa'] / 1e6:.0f}-{model['implied_yield_max_pa'] / 1e6:.0f} MPa, "
        f"median {model['implied_yield_median_pa'] / 1e6:.0f} MPa",
        always=True,
    )
    return entries


def _source_table(pid: str) -> str:
    """The printed table a published id belongs to; text values of the chapter go together."""
    prefix = pid.split("-")[0]
    return "chapter text" if prefix in ("a", "s3") else f"Table {prefix[0].upper()}-{prefix[1:]}"


def _num(value: float, digits: int) -> str:
    """A siunitx number with ``digits`` significant figures, for the prose."""
    return number_tex(f"{_sig(value, digits)}")


def _sig(value: float, digits: int = 3) -> str:
    """``digits`` significant figures, never in exponent notation for large values."""
    if abs(value) >= 10 ** (digits - 1):
        return f"{value:.0f}"
    return f"{value:.{digits}g}"


ORDINALS = ("First", "Second", "Third", "Fourth", "Fifth")


def write_outputs(out, cfg, rec, tolerance, scan, model, law, data) -> None:
    """Tables, macros and headline numbers."""
    rows = []
    for pid in sorted(rec.rows):
        value = rec.value(pid)
        agrees = status_of(rec, pid, tolerance)
        rows.append(
            {
                "id": pid,
                "table": _source_table(pid),
                "printed": rec.printed[pid],
                "reproduced": value,
                "agrees": bool(agrees),
                "ledger": rec.rows[pid]["ledger"],
            }
        )
    derived = pd.DataFrame(rows)
    write_csv(derived, out.derived)
    summary = (
        derived.assign(
            explained=lambda f: (~f["agrees"]) & (f["ledger"] != ""),
            open_=lambda f: (~f["agrees"]) & (f["ledger"] == ""),
        )
        .groupby("table", sort=True)
        .agg(
            rows=("id", "size"),
            agree=("agrees", "sum"),
            explained=("explained", "sum"),
            unexplained=("open_", "sum"),
        )
        .reset_index()
    )
    write_csv(summary, out.summary_csv)
    write_table(
        summary.rename(columns={"table": "Source table"}),
        out.summary_tex,
        caption="Derived experiment tables recomputed from the recorded ones: rows that agree with "
        "the printed digits (or the stated rounding tolerance), rows whose disagreement a ledger "
        "entry explains, and rows left unexplained.",
        label="tab:foil-derived",
    )

    fit = law["table"]
    write_csv(fit, out.fit_csv)
    targets = cfg["fit_target_deployed_fractions"]
    cols = {"data": "Data", "points": "Points", "p": "$p$", "p_se": "s.e. $p$"}
    shown = fit[["data", "points", "a", "p", "p_se"]].copy()
    for target in targets:
        tag = f"{100 * target:g}"
        shown[f"N {tag} %"] = [
            f"{_sig(n)} [{_sig(lo)}, {_sig(hi)}]"
            for n, lo, hi in zip(
                fit[f"load_{tag}_n_per_m"],
                fit[f"load_{tag}_low"],
                fit[f"load_{tag}_high"],
                strict=True,
            )
        ]
    write_table(
        shown,
        out.fit_tex,
        headers=cols | {"a": "$a$"},
        formats={"a": "{:.3g}", "p": "{:.3f}", "p_se": "{:.3f}"},
        caption=f"Empirical law $u = a N^{{-p}}$ for the undeployed fraction $u$ of the folded "
        f"strips against effective load $N$ (N/m), fitted where $u < "
        f"{cfg['fit_max_undeployed_fraction']:g}$; tensions (N/m) for the target deployments with "
        f"{100 * cfg['fit_confidence']:g}\\,\\% confidence intervals.",
        label="tab:foil-law",
    )
    compare = model["compare"]
    write_csv(compare, out.model_csv)
    chosen = compare.iloc[:: max(1, len(compare) // 8)]
    write_table(
        chosen[
            [
                "effective_load_n_per_m",
                "fold_angle_deg",
                "measured_undeployed_pct",
                "periodic_model_undeployed_pct",
                "tail_model_undeployed_pct",
                "measured_fold_height_m",
                "model_fold_height_m",
            ]
        ],
        out.model_tex,
        headers={
            "effective_load_n_per_m": "$N$ (N/m)",
            "fold_angle_deg": r"$\theta_0$ (deg)",
            "measured_undeployed_pct": r"$u$ test (\%)",
            "periodic_model_undeployed_pct": r"$u$ elastica (\%)",
            "tail_model_undeployed_pct": r"$u$ tail (\%)",
            "measured_fold_height_m": "height test (m)",
            "model_fold_height_m": "$w_0$ elastica (m)",
        },
        formats={
            "effective_load_n_per_m": "{:.3g}",
            "fold_angle_deg": "{:.0f}",
            "measured_undeployed_pct": "{:.3g}",
            "periodic_model_undeployed_pct": "{:.3g}",
            "tail_model_undeployed_pct": "{:.3g}",
            "measured_fold_height_m": "{:.4f}",
            "model_fold_height_m": "{:.4f}",
        },
        caption="Section 2's elastica, fed with the fold angles measured in the third strip test, "
        "against that test: undeployed fraction and fold height.",
        label="tab:foil-model",
    )

    both = compare[
        (compare["measured_undeployed_pct"] > 0) & (compare["periodic_model_undeployed_pct"] > 0)
    ]
    ratio = both["periodic_model_undeployed_pct"] / both["measured_undeployed_pct"]
    under = both.loc[ratio < 1.0, "effective_load_n_per_m"]
    # How far the boundary-layer (isolated tail) approximation is from the exact periodic cell.
    tail_err = (
        both["tail_model_undeployed_pct"] / both["periodic_model_undeployed_pct"] - 1.0
    ).abs()
    close = both.loc[tail_err < 0.01, "effective_load_n_per_m"]
    pooled = law["pooled"]
    per_test_high = [law["per_test"][t].load_for(1.0 - targets[-1]) for t in TESTS]
    counts = (
        derived["agrees"].sum(),
        ((~derived["agrees"]) & (derived["ledger"] != "")).sum(),
    )
    macros = {
        "Rows": len(derived),
        "RowsAgree": int(counts[0]),
        "RowsExplained": int(counts[1]),
        "RowsOpen": int(len(derived) - counts[0] - counts[1]),
        "GravityLow": number_tex(f"{scan['low']:.5f}"),
        "GravityHigh": number_tex(f"{scan['high']:.5f}"),
        "GravityStandard": number_tex(f"{STANDARD_GRAVITY:.5f}"),
        "GravityRows": int(scan["rows"]),
        "GravityCovered": int(scan["covered"]),
        "GravityStandardRows": int(scan["standard_rows"]),
        "Gravity": float(cfg["gravity_m_per_s2"]),
        "EqTenRatio": model["eq10"] / model["direct"],
        "EqTenTau": model["tau_check"],
        "ThetaFive": float(cfg["figure5_theta0_deg"]),
        "TailShortening": model["tail_exact"].shortening_nd,
        "TailHeight": model["tail_exact"].fold_height_nd,
        "Stiffness": model["stiffness"],
        "YieldAssumedMPa": cfg["yield_stress_pa"] / 1e6,
        "HingeSixtyLoad": _num(model["hinge_60_load"], 3),
        "HingeOpenLoad": _num(model["hinge_open_load"], 3),
        "ThirdSixtyLoad": _num(model["third_reaches_60_load"], 3),
        "YieldMedianMPa": _num(model["implied_yield_median_pa"] / 1e6, 2),
        "YieldMinMPa": _num(model["implied_yield_min_pa"] / 1e6, 2),
        "YieldMaxMPa": _num(model["implied_yield_max_pa"] / 1e6, 2),
        "LawA": _num(pooled.a, 3),
        "LawP": _num(pooled.p, 3),
        "LawPse": _num(pooled.p_se, 2),
        "LawPoints": pooled.points,
        "LawSd": _num(pooled.residual_sd, 2),
        "LawMaxLoad": law["max_load"],
        "LawFlatP": _num(law["pooled_flat"].p, 3),
        "LawUmax": cfg["fit_max_undeployed_fraction"],
        "Confidence": 100.0 * cfg["fit_confidence"],
        "PerTestHighMin": _num(min(per_test_high), 3),
        "PerTestHighMax": _num(max(per_test_high), 3),
        "FlatHigh": law["pooled_flat"].load_for(1.0 - targets[-1]),
        "YoungsGPa": cfg["youngs_modulus_pa"] / 1e9,
        "Thickness": cfg["foil_thickness_m"],
        "FoldSpacing": cfg["fold_spacing_m"],
        "RefLength": number_tex(f"{cfg['strip_folded_length_m']:.3f}"),
        "RemovedPct": 100.0 * cfg["square_removed_area_fraction"],
        "HingeRatio": _num(model["third_reaches_60_load"] / model["hinge_60_load"], 2),
        "BThreeRowFourteenPrinted": number_tex(f"{rec.printed['b3-14-eff']}"),
        "BThreeRowFourteenOurs": _num(rec.value("b3-14-eff"), 4),
        "SquareRatioMin": _num(float(law["square_ratio"].min()), 2),
        "SquareRatioMax": _num(float(law["square_ratio"].max()), 2),
        "SquareLoadMin": _num(float(law["square_loads"].min()), 2),
        "SquareLoadMax": _num(float(law["square_loads"].max()), 2),
        "SquarePoints": len(law["square_ratio"]),
        "TailErrLow": _num(100.0 * float(tail_err.iloc[0]), 2),
        "TailErrLowLoad": _num(float(both["effective_load_n_per_m"].iloc[0]), 3),
        "TailCloseLoad": _num(float(close.min()), 2) if len(close) else "--",
        "ModelRatioMax": _num(float(ratio.max()), 2),
        "ModelRatioMin": _num(float(ratio.min()), 2),
        "ModelUnderLoad": float(under.min()) if len(under) else math.nan,
        "ModelLowLoad": float(both["effective_load_n_per_m"].min()),
        "TestOneLowRatio": float(ratio.iloc[0]),
    }
    headline = {
        "gravity_interval_m_per_s2": [scan["low"], scan["high"]],
        "eq10_over_direct_rms": model["eq10"] / model["direct"],
        "implied_hinge_yield_stress_median_pa": model["implied_yield_median_pa"],
        "law": {
            "a": pooled.a,
            "p": pooled.p,
            "p_se": pooled.p_se,
            "points": pooled.points,
        },
        "targets": {},
    }
    for k, target in enumerate(targets):
        n = pooled.load_for(1.0 - target)
        lo, hi = pooled.load_interval(1.0 - target, cfg["fit_confidence"])
        name = ORDINALS[k] if k < len(ORDINALS) else "Later"
        macros[f"Target{name}Pct"] = 100.0 * target
        macros[f"Target{name}Load"] = _num(n, 3)
        macros[f"Target{name}Low"] = _num(lo, 3)
        macros[f"Target{name}High"] = _num(hi, 3)
        headline["targets"][f"{100 * target:g}"] = {
            "load_n_per_m": n,
            "interval": [lo, hi],
        }
    write_macros(out.macros, "Foil", macros)
    write_json(headline, out.headline)


def make_figures(out, cfg, model, law, data) -> None:
    markers = {"first": "o", "second": "s", "third": "^"}
    labels = {
        "first": "strip test 1 (A-1)",
        "second": "strip test 2 (A-3)",
        "third": "strip test 3 (A-8)",
    }

    # Figure 2: rms fold displacement against the tension parameter.
    tau = np.geomspace(
        cfg["figure2_tension_parameter_min"], cfg["figure2_tension_parameter_max"], 60
    )
    fig, ax = figures.new()
    for k, theta_deg in enumerate(cfg["figure2_theta0_deg"]):
        theta = math.radians(theta_deg)
        color = f"C{k}"
        ax.loglog(
            tau,
            foil_fold.rms_ratio_eq10(tau, theta),
            color=color,
            label=f"Eq 10, θ0 = {theta_deg:g}°",
        )
        ax.loglog(tau, foil_fold.rms_ratio_direct(tau, theta), color=color, ls="--")
    ax.plot([], [], "k--", label="Eqs 1-3 integrated (corrected)")
    ax.set_xlabel(r"tension parameter $EI/(b^2 N \ell)$")
    ax.set_ylabel(r"$\sqrt{\overline{w^2}}/b$")
    ax.legend(fontsize=8)
    figures.save(fig, out.fig2)

    # Figure 4: extension against load.
    fig, ax = figures.new()
    for test in TESTS:
        d = data[test]
        ax.semilogx(
            d["effective_load"],
            d["extension_pct"],
            markers[test],
            ms=4,
            label=labels[test],
            mfc="none",
        )
    ax.set_xlabel("effective load N (N/m)")
    ax.set_ylabel("extension under load (% of folded length)")
    ax.legend()
    figures.save(fig, out.fig4)

    # Figure 5: fold height against load, with Eq 6 for the configured theta0.
    theta5 = math.radians(cfg["figure5_theta0_deg"])
    load = np.geomspace(0.1, 1000.0, 100)
    w0 = foil_fold.fold_height_eq6(model["stiffness"], load, theta5)
    fig, ax = figures.new()
    ax.loglog(
        load,
        w0,
        "k-",
        label=f"Eq 6, w0, θ0 = {cfg['figure5_theta0_deg']:g}°",
    )
    ax.loglog(load, 2.0 * w0, "k:", label="Eq 6, 2 w0")
    second, third = data["second"], data["third"]
    ax.loglog(
        second["effective_load"],
        second["mean_height_m"],
        "s",
        mfc="none",
        ms=4,
        label="test 2, five-fold mean (A-3)",
    )
    shown = ~third["height_bound"]
    ax.loglog(
        third["effective_load"][shown],
        third["height_m"][shown],
        "^",
        mfc="none",
        ms=4,
        label="test 3, mean of all folds (A-8)",
    )
    ax.loglog(
        third["effective_load"][~shown],
        third["height_m"][~shown],
        "v",
        color="C1",
        ms=4,
        label="test 3, below reading resolution",
    )
    ax.set_xlabel("effective load N (N/m)")
    ax.set_ylabel("fold height (m)")
    ax.legend(fontsize=8)
    figures.save(fig, out.fig5)

    # Figures 6 and 7: the square sheet folded in two directions.
    sq, wr = data["square"], data["wrinkle"]
    fig, axes = figures.new(1, 3, figsize=(11.0, 3.6))
    axes[0].semilogx(sq["tension_2t_n"], sq["area_pct"], "o-", ms=4, label="area (B-3)")
    axes[0].semilogx(
        sq["tension_2t_n"],
        sq["length_pct"],
        "s-",
        ms=4,
        label="centre-to-corner length (B-2)",
    )
    axes[0].set_xlabel("tension load 2T (N)")
    axes[0].set_ylabel("deployment (% of flat sheet)")
    axes[0].legend(fontsize=8)
    axes[1].semilogx(sq["effective_load"], sq["area_pct"], "o", ms=4, label="test 1 (B-3)")
    axes[1].semilogx(
        wr["effective_load"], wr["area_pct"], "x", ms=5, label="test 2 (B-6, from load)"
    )
    for test in TESTS:
        d = data[test]
        axes[1].semilogx(
            d["effective_load"],
            d["extension_pct"],
            markers[test],
            ms=3,
            color="0.6",
            mfc="none",
        )
    axes[1].plot([], [], "o", color="0.6", mfc="none", label="strips (A-2, A-7, A-9)")
    axes[1].set_xlabel("effective load N = T/R (N/m)")
    axes[1].set_ylabel("deployment (%)")
    axes[1].legend(fontsize=8)
    axes[2].loglog(wr["effective_load"], wr["height_m"], "x-", ms=5, label="square, wrinkles (B-6)")
    axes[2].loglog(
        third["effective_load"][shown],
        third["height_m"][shown],
        "^",
        mfc="none",
        ms=4,
        color="0.6",
        label="strip test 3 (A-8)",
    )
    axes[2].set_xlabel("effective load N (N/m)")
    axes[2].set_ylabel("fold/wrinkle height (m)")
    axes[2].legend(fontsize=8)
    figures.save(fig, out.fig6_7)

    # Figures A-6 and A-7: relative contraction of the first strip test.
    first = data["first"]
    fig, axes = figures.new(1, 2, figsize=(9.0, 3.6))
    axes[0].plot(first["extension_pct"], first["relative_contraction_pct"], "o-", ms=4)
    axes[0].set_xlabel("extension under load (%)")
    axes[0].set_ylabel("relative contraction (%)")
    axes[1].plot(first["extension_squared_pct"], first["relative_contraction_pct"], "o-", ms=4)
    axes[1].set_xlabel("extension under load, squared (%)")
    axes[1].set_ylabel("relative contraction (%)")
    figures.save(fig, out.fig_a6_a7)

    # Figure A-12: fold height near full deployment (third test).
    near = third["extension_pct"] >= 90.0
    fig, ax = figures.new()
    ax.plot(
        third["extension_pct"][near & shown],
        third["height_m"][near & shown],
        "^-",
        ms=4,
        label="measured",
    )
    ax.plot(
        third["extension_pct"][near & ~shown],
        third["height_m"][near & ~shown],
        "v",
        ms=4,
        label="below reading resolution (upper bound)",
    )
    ax.set_xlabel("extension under load (%)")
    ax.set_ylabel("fold height (m)")
    ax.legend()
    figures.save(fig, out.fig_a12)

    # The deployment law, with Section 2's elastica for comparison.
    loads = law["points"][0]
    pooled = law["pooled"]
    fig, ax = figures.new()
    for test in TESTS:
        d = data[test]
        u_all = 1.0 - d["loaded_m"] / cfg["strip_folded_length_m"]
        ax.loglog(
            d["effective_load"],
            u_all,
            markers[test],
            ms=4,
            mfc="none",
            label=labels[test],
        )
    grid = np.geomspace(
        min(loads) / 2.0,
        2.0 * pooled.load_for(1.0 - cfg["fit_target_deployed_fractions"][-1]),
        50,
    )
    ax.loglog(
        grid,
        pooled.undeployed(grid),
        "k-",
        label=f"fit u = {pooled.a:.3g} N^-{pooled.p:.3f}",
    )
    compare = model["compare"]
    opened = compare["periodic_model_undeployed_pct"] > 0.0
    ax.loglog(
        compare.loc[opened, "effective_load_n_per_m"],
        compare.loc[opened, "periodic_model_undeployed_pct"] / 100.0,
        "k:",
        label="elastica with measured θ0 (test 3)",
    )
    for target in cfg["fit_target_deployed_fractions"]:
        ax.axhline(1.0 - target, color="0.7", lw=0.8)
    ax.set_xlabel("effective load N (N/m)")
    ax.set_ylabel("undeployed fraction u")
    ax.legend(fontsize=8)
    figures.save(fig, out.fig_law)

    # The plastic hinge: Eq 13 against the fold angles of the third test.
    fig, ax = figures.new()
    theta_assumed = foil_fold.hinge_angle_eq13(
        cfg["yield_stress_pa"], cfg["foil_thickness_m"], cfg["youngs_modulus_pa"], load
    )
    theta_implied = foil_fold.hinge_angle_eq13(
        model["implied_yield_median_pa"],
        cfg["foil_thickness_m"],
        cfg["youngs_modulus_pa"],
        load,
    )
    ax.semilogx(
        load,
        np.degrees(theta_assumed),
        "k-",
        label=f"Eq 13, σy = {cfg['yield_stress_pa'] / 1e6:.0f} MPa (assumed)",
    )
    ax.semilogx(
        load,
        np.degrees(theta_implied),
        "k--",
        label=f"Eq 13, σy = {model['implied_yield_median_pa'] / 1e6:.0f} MPa (median implied)",
    )
    ax.semilogx(
        third["effective_load"],
        third["angle_deg"],
        "^",
        mfc="none",
        label="test 3 (A-8)",
    )
    ax.set_xlabel("effective load N (N/m)")
    ax.set_ylabel("fold half angle θ0 (deg)")
    ax.set_ylim(-5, 95)
    ax.legend(fontsize=8)
    figures.save(fig, out.fig_hinge)


def main(inp, out, cfg) -> None:
    published = read_published(inp.published)
    tolerance = {r["id"]: float(r["tolerance"]) for _, r in published.iterrows() if r["tolerance"]}
    rec = Recorder(published)
    data = derived_tables(inp, cfg, rec)
    data["ocr_search"], data["ocr_search_all"] = fill_from_ocr_alignments(inp, rec, tolerance)
    scan = gravity_scan(published, data, cfg)
    model = fold_model(cfg, data)
    law = deployment_law(cfg, data)
    ledger = build_ledger(rec, tolerance, scan, model, cfg, data)
    write_reproduced(rec.rows.values(), out.reproduced)
    write_ledger(ledger, out.ledger)
    write_outputs(out, cfg, rec, tolerance, scan, model, law, data)
    make_figures(out, cfg, model, law, data)


if __name__ == "__main__":
    with figures.batch():  # the figures are written side by side at the end
        main(snakemake.input, snakemake.output, snakemake.params.cfg)  # noqa: F821
