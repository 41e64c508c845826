"""The foil study's derived tables (seed 003 ch. 3 App. A and B): Tables A-2, A-7, A-9, B-2,
B-3 and B-6 recomputed from the recorded ones, the A-7 means the OCR's per-fold columns leave
open, and the value of g the printed load columns admit."""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from lss import foil_tables
from studies.foil_inputs import (
    G_TO_KG,
    IN_TO_M,
    STANDARD_GRAVITY,
    FoilInputs,
    FoilSettings,
    ScoredRows,
    agrees_value,
    numbers,
    wide_by_fold,
    written_like,
)


@dataclass(frozen=True)
class GravityScan:
    """The g (m/s^2) the printed load columns admit: of ``rows`` printed loads, ``covered``
    admit one common g in [``low``, ``high``]; standard gravity and the configured g reproduce
    ``standard_rows`` and ``configured_rows`` of them."""

    rows: int
    covered: int
    low: float
    high: float
    standard_rows: int
    configured_rows: int


def derived_tables(inputs: FoilInputs, rows: ScoredRows) -> dict:
    """Recompute Tables A-2, A-7, A-9, B-2, B-3, B-6 into ``rows``; return the data the model,
    the law, the findings and the figures use (SI units inside; percentages as printed)."""
    settings, tables = inputs.settings, inputs.tables
    out = {
        "first": _first_strip_test(settings, tables["a1"], rows),
        "second": _second_strip_test(settings, tables, rows),
        "third": _third_strip_test(settings, tables["a8"], rows),
    }
    out["square"] = _square_sheet(settings, tables, rows)
    out["wrinkle"] = _wrinkle_test(settings, tables, rows, out["square"])
    # Table B-2's average of the first test's sheet rolled flat: a measured average that no
    # published row scores, among the averages the source could have copied.
    b2 = tables["b2"]
    out["b2_rolled_flat_lavg_in"] = b2.loc[
        b2["load_case"] == "rolled_flat", "average_length_in"
    ].iloc[0]
    out["b3_rolled_flat_area_in2"] = out["square"]["rolled_flat_area_in2"]
    # The chapter's text values.
    rows.put("s3-folded-length", settings.strip_fold_count * settings.fold_spacing_m)
    rows.put(
        "a-flat-shortening", settings.strip_folded_length_m - settings.strip_rolled_flat_length_m
    )
    out["a2_weights_kg"] = out["first"]["weights_kg"]
    out["a3_weights_kg"] = out["second"]["weights_kg"]
    out["a8_weights_kg"] = out["third"]["weights_kg"]
    out["b1_grams"] = out["square"]["b1_grams"]
    out["b4_grams"] = out["wrinkle"]["grams"]
    return out


def _first_strip_test(settings: FoilSettings, a1: pd.DataFrame, rows: ScoredRows) -> dict:
    """Table A-2 from Table A-1: load, extension, relative contraction, effective load."""
    reference = settings.strip_folded_length_m
    weights = numbers(a1["weight_g"]) * G_TO_KG
    loaded, relieved = numbers(a1["loaded_extension_m"]), numbers(a1["relieved_extension_m"])
    a2 = foil_tables.strip_first_test(
        weights, loaded, relieved, settings.gravity_m_per_s2, settings.strip_width_m, reference
    )
    # The source's own procedure for two columns: the effective load written to a fixed number
    # of significant figures, and the relative contraction of some cases over the reference
    # length (ledger foil-a2-contraction, foil-a2-effective-load keep how far that is off).
    over_reference = foil_tables.relative_contraction_pct(loaded, relieved, reference)
    effective_written = foil_tables.round_significant(
        a2["effective_load_n_per_m"], settings.a2_effective_load_significant_figures
    )
    over_reference_cases = set(settings.a2_contraction_over_reference_cases)
    for i, case in enumerate(a1["load_case"].astype(int)):
        rows.put(f"a2-{case:02d}-load", a2["load_n"][i])
        rows.put(f"a2-{case:02d}-ext", a2["extension_loaded_pct"][i])
        if case in over_reference_cases:
            rows.put(f"a2-{case:02d}-rc", over_reference[i], "a2-contraction-over-reference")
        else:
            rows.put(f"a2-{case:02d}-rc", a2["relative_contraction_pct"][i])
        rows.put(f"a2-{case:02d}-eff", effective_written[i], "a2-effective-load-written")
        rows.put(f"a2-{case:02d}-extsq", a2["extension_loaded_squared_pct"][i])
    return {
        "weights_kg": weights,
        "effective_load": a2["effective_load_n_per_m"],
        "loaded_m": loaded,
        "extension_pct": a2["extension_loaded_pct"],
        "relative_contraction_pct": a2["relative_contraction_pct"],
        "relative_contraction_over_reference_pct": over_reference,
        "effective_load_exact": a2["effective_load_n_per_m"],
        "extension_squared_pct": a2["extension_loaded_squared_pct"],
    }


def _second_strip_test(settings: FoilSettings, tables, rows: ScoredRows) -> dict:
    """Table A-7 from Tables A-3 and A-4: effective load, extension, five-fold means."""
    loads = tables["a3_loads"]
    cases = len(loads)
    weights = numbers(loads["weight_g"]) * G_TO_KG
    loaded = numbers(loads["loaded_extension_m"])
    effective_load = foil_tables.strip_effective_load(
        weights, settings.gravity_m_per_s2, settings.strip_width_m
    )
    extension = foil_tables.percent_of(loaded, settings.strip_folded_length_m)
    heights, heights_unreadable = wide_by_fold(tables["a3_heights"], "fold_height_m", cases)
    angles, angles_unreadable = wide_by_fold(tables["a4_angles"], "fold_angle_deg", cases)
    mean_height, all_too_small = foil_tables.fold_means(heights, heights_unreadable)
    mean_angle, _ = foil_tables.fold_means(angles, angles_unreadable)
    for i in range(cases):
        case = i + 1
        rows.put(f"a7-{case:02d}-eff", effective_load[i])
        rows.put(f"a7-{case:02d}-ext", extension[i])
        if math.isfinite(mean_angle[i]):
            rows.put(f"a7-{case:02d}-angle", mean_angle[i], "a7-five-fold-mean")
        if all_too_small[i]:
            rows.put(f"a7-{case:02d}-height", settings.reading_resolution_m, "a7-height-resolution")
        elif math.isfinite(mean_height[i]):
            rows.put(f"a7-{case:02d}-height", mean_height[i], "a7-five-fold-mean")
    return {
        "weights_kg": weights,
        "effective_load": effective_load,
        "loaded_m": loaded,
        "extension_pct": extension,
        "mean_height_m": mean_height,
        "mean_angle_deg": mean_angle,
        "angles": angles,
    }


def _third_strip_test(settings: FoilSettings, a8: pd.DataFrame, rows: ScoredRows) -> dict:
    """Table A-9 from Table A-8: effective load and extension; the fold angles and heights."""
    weights = numbers(a8["weight_g"]) * G_TO_KG
    loaded = numbers(a8["loaded_extension_m"])
    effective_load = foil_tables.strip_effective_load(
        weights, settings.gravity_m_per_s2, settings.strip_width_m
    )
    extension = foil_tables.percent_of(loaded, settings.strip_folded_length_m)
    for i, case in enumerate(a8["load_case"].astype(int)):
        rows.put(f"a9-{case:02d}-eff", effective_load[i])
        rows.put(f"a9-{case:02d}-ext", extension[i])
    return {
        "weights_kg": weights,
        "effective_load": effective_load,
        "loaded_m": loaded,
        "extension_pct": extension,
        "angle_deg": numbers(a8["fold_angle_loaded_deg"]),
        "height_m": numbers(a8["fold_height_loaded_m"]),
        "height_bound": (a8["fold_height_qualifier"] == "less_than").to_numpy(),
    }


def _by_case(frame: pd.DataFrame, cases, column: str) -> np.ndarray:
    """cases x readings array of a long table's ``column`` (one row per reading)."""
    return np.array([numbers(frame.loc[frame["load_case"] == str(c), column]) for c in cases])


def _first_of_case(frame: pd.DataFrame, cases, column: str) -> np.ndarray:
    """Each case's ``column`` (repeated on every reading of the case), as floats."""
    return np.array([float(frame.loc[frame["load_case"] == str(c), column].iloc[0]) for c in cases])


def _square_sheet(settings: FoilSettings, tables, rows: ScoredRows) -> dict:
    """Tables B-2 and B-3 (App. B) from Table B-1 and the recorded areas: lengths in inches in
    the tables, SI inside."""
    g = settings.gravity_m_per_s2
    side = settings.square_side_in * IN_TO_M
    removed = settings.square_removed_area_fraction
    corner = side / math.sqrt(2.0)
    flat_area = (1.0 - removed) * side**2
    radius_original = foil_tables.catenary_radius(side, removed)
    rows.put("b2-orig-lavg", corner / IN_TO_M, "b2-half-diagonal")
    rows.put("b3-orig-area", flat_area / IN_TO_M**2, "b3-flat-area")
    rows.put("b3-orig-radius", radius_original / IN_TO_M, "b3-circular-arcs")
    rows.put("s3-square-side", side)

    b1 = tables["b1"]
    cases = sorted({int(c) for c in b1["load_case"]})
    lengths = _by_case(b1, cases, "center_to_corner_length_in")
    b1_grams = _first_of_case(b1, cases, "tension_load_2t_g")
    tension_2t = foil_tables.weight_force(b1_grams * G_TO_KG, g)
    # The source's chain: Table B-2 converts its own gram column (which differs from B-1 in
    # three cases, ledger foil-b2-grams), and Table B-3 divides half of that load by R.
    b2_grams = np.array(
        [
            rows.printed_value(f"b2-{case:02d}-grams")
            if f"b2-{case:02d}-grams" in rows.printed
            else recorded
            for case, recorded in zip(cases, b1_grams, strict=True)
        ]
    )
    tension_b2 = foil_tables.weight_force(b2_grams * G_TO_KG, g)
    mean_length, length_pct = foil_tables.square_length_deployment(lengths * IN_TO_M, corner)
    for i, case in enumerate(cases):
        rows.put(f"b2-{case:02d}-grams", b1_grams[i], "b2-b1-grams")
        rows.put(f"b2-{case:02d}-newtons", tension_b2[i], "b2-own-grams-newtons")
        rows.put(f"b2-{case:02d}-lavg", mean_length[i] / IN_TO_M)
        rows.put(f"b2-{case:02d}-pct", length_pct[i])

    b3 = tables["b3"]
    numbered = b3[b3["load_case"].str.isdigit()]
    area = numbers(numbered["area_in2"]) * IN_TO_M**2
    radius = numbers(numbered["radius_in"]) * IN_TO_M
    effective_load, area_pct = foil_tables.square_area_table(tension_2t, area, radius, flat_area)
    effective_load_source, _ = foil_tables.square_area_table(tension_b2, area, radius, flat_area)
    b3_cases = list(numbered["load_case"].astype(int))
    for i, case in enumerate(b3_cases):
        if math.isfinite(effective_load[i]):
            rows.put(f"b3-{case:02d}-eff", effective_load_source[i], "b3-own-grams-load")
        if math.isfinite(area_pct[i]):
            rows.put(f"b3-{case:02d}-pct", area_pct[i])
    original_area_in2 = float(b3.loc[b3["load_case"] == "original", "area_in2"].iloc[0])
    rows.put("b3-orig-pct", 100.0 * original_area_in2 * IN_TO_M**2 / flat_area, "b3-original-area")
    rolled_flat_area_in2 = float(b3.loc[b3["load_case"] == "rolled_flat", "area_in2"].iloc[0])
    rows.put("b3-flat-pct", 100.0 * rolled_flat_area_in2 * IN_TO_M**2 / flat_area)
    return {
        "side_m": side,
        "corner_m": corner,
        "flat_area_m2": flat_area,
        "radius0_m": radius_original,
        "b1_grams": b1_grams,
        "tension_2t_n": tension_2t,
        "effective_load": effective_load,
        "area_pct": area_pct,
        "b2_grams": b2_grams,
        "tension_b2_n": tension_b2,
        "effective_load_source": effective_load_source,
        "area_m2": area,
        "radius_m": radius,
        "length_pct": length_pct,
        "b3_cases": b3_cases,
        "rolled_flat_area_in2": rolled_flat_area_in2,
    }


def _wrinkle_test(settings: FoilSettings, tables, rows: ScoredRows, square: dict) -> dict:
    """Table B-6 from Tables B-4 and B-5 and the square's Table B-3: loads, average lengths and
    wrinkle heights, and the area deployment and effective load interpolated in load."""
    b4 = tables["b4"]
    cases = sorted({int(c) for c in b4["load_case"]})
    grams = _first_of_case(b4, cases, "tension_load_2t_g")
    lengths_in = _by_case(b4, cases, "center_to_corner_length_in")
    heights_in = _by_case(tables["b5"], cases, "fold_wrinkle_height_in")
    tension = foil_tables.weight_force(grams * G_TO_KG, settings.gravity_m_per_s2)
    mean_length = lengths_in.mean(axis=1) * IN_TO_M
    mean_height = heights_in.mean(axis=1) * IN_TO_M
    square_tension = square["tension_2t_n"]
    area_pct = foil_tables.interpolate_in_load(tension, square_tension, square["area_pct"])
    effective_load = foil_tables.interpolate_in_load(
        tension, square_tension, square["effective_load"]
    )
    # The source's Table B-6: the same interpolation, in Table B-2's loads, of the columns that
    # Table B-3 prints; where the OCR garbled a B-3 value the chain's value, written to the
    # printed digits, stands in (ledger foil-b3-row14).
    printed_b3_eff, printed_b3_pct = [], []
    garbled = set(settings.b3_garbled_cases)
    for i, case in enumerate(square["b3_cases"]):
        eff_id, pct_id = f"b3-{case:02d}-eff", f"b3-{case:02d}-pct"
        if eff_id not in rows.printed:
            printed_b3_eff.append(math.nan)
        elif case in garbled:
            chain = square["effective_load_source"][i]
            printed_b3_eff.append(written_like(chain, rows.printed[eff_id]))
        else:
            printed_b3_eff.append(rows.printed_value(eff_id))
        printed_b3_pct.append(rows.printed_value(pct_id) if pct_id in rows.printed else math.nan)
    area_pct_source = foil_tables.interpolate_in_load(
        tension, square["tension_b2_n"], printed_b3_pct
    )
    effective_load_source = foil_tables.interpolate_in_load(
        tension, square["tension_b2_n"], printed_b3_eff
    )
    for i, case in enumerate(cases):
        rows.put(f"b6-{case:02d}-newtons", tension[i])
        rows.put(f"b6-{case:02d}-lavg-in", mean_length[i] / IN_TO_M)
        rows.put(f"b6-{case:02d}-lavg-m", mean_length[i])
        rows.put(f"b6-{case:02d}-h-in", mean_height[i] / IN_TO_M)
        rows.put(f"b6-{case:02d}-h-m", mean_height[i])
        rows.put(f"b6-{case:02d}-pct", area_pct_source[i], "b6-interpolated")
        rows.put(f"b6-{case:02d}-eff", effective_load_source[i], "b6-interpolated")
    return {
        "grams": grams,
        "tension_2t_n": tension,
        "height_m": mean_height,
        "effective_load": effective_load,
        "area_pct": area_pct,
        "effective_load_source": effective_load_source,
        "area_pct_source": area_pct_source,
        "printed_b3_eff": np.array(printed_b3_eff),
        "lengths_in": lengths_in,
        # the readings as printed (their digits, for the search over averaging slips)
        "length_readings": [
            list(b4.loc[b4["load_case"] == str(c), "center_to_corner_length_in"]) for c in cases
        ],
    }


def ocr_alignment_search(
    table: pd.DataFrame, name: str, token_column: str, suffix: str, rows: ScoredRows, tolerance
) -> dict:
    """Five-fold means of Table A-7 from every alignment of the OCR's fold columns.

    Each column of Table A-3 or A-4 is kept as the OCR prints it; an alignment drops repeats
    inside runs until the column has one value per load case (``run_shortenings``). For each
    A-7 row (``a7-<case>-<suffix>``) the alignments that reproduce the most of the *other*
    printed rows survive; the row is reproduced when every survivor's mean agrees with it.
    Returns, per row, the alignment count, the survivors' means and whether they agree.
    """
    cases = {int(n) for n in table["load_cases"]}
    if len(cases) != 1:
        raise ValueError(f"{name}: the fold columns cover different numbers of load cases")
    count = cases.pop()
    per_fold = [
        foil_tables.run_shortenings([float(t) for t in row[token_column].split()], count)
        for _, row in table.iterrows()
    ]
    if not all(per_fold):
        raise ValueError(f"{name}: a fold column cannot be shortened to {count} values")
    means = np.array([np.mean(combo, axis=0) for combo in itertools.product(*per_fold)])
    ids = [f"a7-{c:02d}-{suffix}" for c in range(1, count + 1)]
    hits = np.array(
        [
            [
                pid in rows.printed and agrees_value(rows, pid, m[k], tolerance)
                for k, pid in enumerate(ids)
            ]
            for m in means
        ]
    )
    out = {}
    for k, pid in enumerate(ids):
        if pid not in rows.printed:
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
            "best": float(values[np.argmin(np.abs(values - rows.printed_value(pid)))]),
        }
    return out


def fill_from_ocr_alignments(inputs: FoilInputs, rows: ScoredRows) -> tuple[dict, dict]:
    """A-7 means that the transcribed per-fold tables leave open, from the OCR alignment search.

    Returns the rows filled and the searches of every row (by quantity).
    """
    tables, tolerance = inputs.tables, inputs.tolerance
    searches = {
        "height": ocr_alignment_search(
            tables["a3_ocr"], "Table A-3 OCR", "ocr_tokens_m", "height", rows, tolerance
        ),
        "angle": ocr_alignment_search(
            tables["a4_ocr"], "Table A-4 OCR", "ocr_tokens_deg", "angle", rows, tolerance
        ),
    }
    found = {}
    for results in searches.values():
        for pid, res in results.items():
            if pid in rows.rows:
                continue  # the transcribed per-fold tables give this mean
            found[pid] = res
            if res["agree"]:
                rows.put(
                    pid,
                    float(np.mean(res["values"])),
                    "a7-ocr-alignments-agree",
                    note_facts={"survivors": res["survivors"]},
                )
            else:
                rows.put(
                    pid,
                    math.nan,
                    "a7-ocr-alignments-differ",
                    note_facts={"survivors": res["survivors"]},
                )
    return found, searches


def gravity_scan(inputs: FoilInputs, data: dict) -> GravityScan:
    """Which g reproduces the printed load columns, and how many rows standard gravity misses.

    Uses every column that is weight times g (A-2 load; A-7, A-9 effective load times the
    strip width; B-2 newtons with B-2's own grams, B-6 newtons).
    """
    settings, pub = inputs.settings, inputs.printed
    width = settings.strip_width_m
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

    return GravityScan(
        rows=scan["rows"],
        covered=scan["covered"],
        low=scan["low"],
        high=scan["high"],
        standard_rows=admitted(STANDARD_GRAVITY),
        configured_rows=admitted(settings.gravity_m_per_s2),
    )
