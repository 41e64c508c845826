"""The foil study's derived tables (seed 003 ch. 3 App. A and B): Tables A-2, A-7, A-9, B-2,
B-3 and B-6 recomputed from the recorded ones, the A-7 means the OCR's per-fold columns leave
open, and the value of g the printed load columns admit."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pandas as pd

from lss import foil_tables
from studies.foil_inputs import (
    G_TO_KG,
    IN_TO_M,
    STANDARD_GRAVITY,
    FoilInputs,
    ScoredRows,
    agrees_value,
    numbers,
    wide_by_fold,
    written_like,
)


def derived_tables(inputs: FoilInputs, rows: ScoredRows) -> dict:
    """Recompute Tables A-2, A-7, A-9, B-2, B-3, B-6 into ``rows``; return the data the model,
    the law, the findings and the figures use."""
    settings, tables = inputs.settings, inputs.tables
    g, width = settings.gravity_m_per_s2, settings.strip_width_m
    ref = settings.strip_folded_length_m
    out = {}

    a1 = tables["a1"]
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
        a2["effective_load_n_per_m"], settings.a2_effective_load_significant_figures
    )
    slipped = set(settings.a2_contraction_over_reference_cases)
    for i, c in enumerate(a1["load_case"].astype(int)):
        rows.put(f"a2-{c:02d}-load", a2["load_n"][i])
        rows.put(f"a2-{c:02d}-ext", a2["extension_loaded_pct"][i])
        if c in slipped:
            rows.put(
                f"a2-{c:02d}-rc",
                over_reference[i],
                "a2-contraction-over-reference",
            )
        else:
            rows.put(f"a2-{c:02d}-rc", a2["relative_contraction_pct"][i])
        rows.put(
            f"a2-{c:02d}-eff",
            eff_written[i],
            "a2-effective-load-written",
        )
        rows.put(f"a2-{c:02d}-extsq", a2["extension_loaded_squared_pct"][i])
    out["first"] = {
        "effective_load": a2["effective_load_n_per_m"],
        "loaded_m": numbers(a1["loaded_extension_m"]),
        "extension_pct": a2["extension_loaded_pct"],
        "relative_contraction_pct": a2["relative_contraction_pct"],
        "relative_contraction_over_reference_pct": over_reference,
        "effective_load_exact": a2["effective_load_n_per_m"],
        "extension_squared_pct": a2["extension_loaded_squared_pct"],
    }

    a3 = tables["a3_loads"]
    cases = len(a3)
    eff7 = foil_tables.strip_effective_load(numbers(a3["weight_g"]) * G_TO_KG, g, width)
    ext7 = foil_tables.percent_of(numbers(a3["loaded_extension_m"]), ref)
    heights, h_censored = wide_by_fold(tables["a3_heights"], "fold_height_m", cases)
    angles, a_censored = wide_by_fold(tables["a4_angles"], "fold_angle_deg", cases)
    mean_h, all_small = foil_tables.fold_means(heights, h_censored)
    mean_a, _ = foil_tables.fold_means(angles, a_censored)
    resolution = settings.reading_resolution_m
    for i in range(cases):
        c = i + 1
        rows.put(f"a7-{c:02d}-eff", eff7[i])
        rows.put(f"a7-{c:02d}-ext", ext7[i])
        if math.isfinite(mean_a[i]):
            rows.put(f"a7-{c:02d}-angle", mean_a[i], "a7-five-fold-mean")
        if all_small[i]:
            rows.put(
                f"a7-{c:02d}-height",
                resolution,
                "a7-height-resolution",
            )
        elif math.isfinite(mean_h[i]):
            rows.put(f"a7-{c:02d}-height", mean_h[i], "a7-five-fold-mean")
    out["second"] = {
        "effective_load": eff7,
        "loaded_m": numbers(a3["loaded_extension_m"]),
        "extension_pct": ext7,
        "mean_height_m": mean_h,
        "mean_angle_deg": mean_a,
        "angles": angles,
    }

    a8 = tables["a8"]
    eff9 = foil_tables.strip_effective_load(numbers(a8["weight_g"]) * G_TO_KG, g, width)
    ext9 = foil_tables.percent_of(numbers(a8["loaded_extension_m"]), ref)
    for i, c in enumerate(a8["load_case"].astype(int)):
        rows.put(f"a9-{c:02d}-eff", eff9[i])
        rows.put(f"a9-{c:02d}-ext", ext9[i])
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
    side = settings.square_side_in * IN_TO_M
    removed = settings.square_removed_area_fraction
    corner = side / math.sqrt(2.0)
    flat_area = (1.0 - removed) * side**2
    radius0 = foil_tables.catenary_radius(side, removed)
    rows.put("b2-orig-lavg", corner / IN_TO_M, "b2-half-diagonal")
    rows.put("b3-orig-area", flat_area / IN_TO_M**2, "b3-flat-area")
    rows.put(
        "b3-orig-radius",
        radius0 / IN_TO_M,
        "b3-circular-arcs",
    )
    rows.put("s3-square-side", side)
    out["square"] = {"side_m": side, "corner_m": corner, "flat_area_m2": flat_area}
    out["square"]["radius0_m"] = radius0

    b1 = tables["b1"]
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
            rows.printed_value(f"b2-{c:02d}-grams") if f"b2-{c:02d}-grams" in rows.printed else b1
            for c, b1 in zip(b1_cases, grams, strict=True)
        ]
    )
    tension_b2 = foil_tables.weight_force(b2_grams * G_TO_KG, g)
    mean_len, len_pct = foil_tables.square_length_deployment(lengths * IN_TO_M, corner)
    for i, c in enumerate(b1_cases):
        rows.put(f"b2-{c:02d}-grams", grams[i], "b2-b1-grams")
        rows.put(f"b2-{c:02d}-newtons", tension_b2[i], "b2-own-grams-newtons")
        rows.put(f"b2-{c:02d}-lavg", mean_len[i] / IN_TO_M)
        rows.put(f"b2-{c:02d}-pct", len_pct[i])

    b3 = tables["b3"]
    numbered = b3[b3["load_case"].str.isdigit()]
    area = numbers(numbered["area_in2"]) * IN_TO_M**2
    radius = numbers(numbered["radius_in"]) * IN_TO_M
    eff_b3, area_pct = foil_tables.square_area_table(tension_2t, area, radius, flat_area)
    eff_b3_source, _ = foil_tables.square_area_table(tension_b2, area, radius, flat_area)
    for i, c in enumerate(numbered["load_case"].astype(int)):
        if math.isfinite(eff_b3[i]):
            rows.put(f"b3-{c:02d}-eff", eff_b3_source[i], "b3-own-grams-load")
        if math.isfinite(area_pct[i]):
            rows.put(f"b3-{c:02d}-pct", area_pct[i])
    original_row = b3[b3["load_case"] == "original"].iloc[0]
    rows.put(
        "b3-orig-pct",
        100.0 * float(original_row["area_in2"]) * IN_TO_M**2 / flat_area,
        "b3-original-area",
    )
    flat_row = b3[b3["load_case"] == "rolled_flat"].iloc[0]
    out["b3_rolled_flat_area_in2"] = float(flat_row["area_in2"])
    rows.put("b3-flat-pct", 100.0 * float(flat_row["area_in2"]) * IN_TO_M**2 / flat_area)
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

    b4 = tables["b4"]
    b4_cases = sorted({int(c) for c in b4["load_case"]})
    grams4 = np.array(
        [float(b4.loc[b4["load_case"] == str(c), "tension_load_2t_g"].iloc[0]) for c in b4_cases]
    )
    len4 = np.array(
        [numbers(b4.loc[b4["load_case"] == str(c), "center_to_corner_length_in"]) for c in b4_cases]
    )
    b5 = tables["b5"]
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
    garbled = set(settings.b3_garbled_cases)
    for i, c in enumerate(numbered["load_case"].astype(int)):
        pid = f"b3-{c:02d}-eff"
        if pid not in rows.printed:
            printed_eff3.append(math.nan)
        elif c in garbled:
            printed_eff3.append(written_like(eff_b3_source[i], rows.printed[pid]))
        else:
            printed_eff3.append(rows.printed_value(pid))
        pct_id = f"b3-{c:02d}-pct"
        printed_pct3.append(rows.printed_value(pct_id) if pct_id in rows.printed else math.nan)
    pct6_source = foil_tables.interpolate_in_load(tension4, tension_b2, printed_pct3)
    eff6_source = foil_tables.interpolate_in_load(tension4, tension_b2, printed_eff3)
    for i, c in enumerate(b4_cases):
        rows.put(f"b6-{c:02d}-newtons", tension4[i])
        rows.put(f"b6-{c:02d}-lavg-in", mean_len4[i] / IN_TO_M)
        rows.put(f"b6-{c:02d}-lavg-m", mean_len4[i])
        rows.put(f"b6-{c:02d}-h-in", mean_h4[i] / IN_TO_M)
        rows.put(f"b6-{c:02d}-h-m", mean_h4[i])
        rows.put(f"b6-{c:02d}-pct", pct6_source[i], "b6-interpolated")
        rows.put(f"b6-{c:02d}-eff", eff6_source[i], "b6-interpolated")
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
    b2 = tables["b2"]
    out["b2_rolled_flat_lavg_in"] = b2.loc[
        b2["load_case"] == "rolled_flat", "average_length_in"
    ].iloc[0]

    rows.put("s3-folded-length", settings.strip_fold_count * settings.fold_spacing_m)
    rows.put("a-flat-shortening", ref - settings.strip_rolled_flat_length_m)
    out["a2_weights_kg"] = numbers(a1["weight_g"]) * G_TO_KG
    out["a3_weights_kg"] = numbers(a3["weight_g"]) * G_TO_KG
    out["a8_weights_kg"] = numbers(a8["weight_g"]) * G_TO_KG
    out["b1_grams"], out["b4_grams"] = grams, grams4
    return out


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


def gravity_scan(inputs: FoilInputs, data: dict) -> dict:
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

    return scan | {
        "standard_rows": admitted(STANDARD_GRAVITY),
        "configured_rows": admitted(settings.gravity_m_per_s2),
    }
