"""Regenerate ``workflow/resources/published/foil.csv`` from the derived-table transcriptions here.

Run by hand after editing a transcription
(``PYTHONPATH=workflow python workflow/resources/foil/build_published.py``);
``tests/test_foil_data.py`` checks that the two files agree. The tolerances encode how the source
rounded intermediate values before the next step (reasons in each row).
"""

from __future__ import annotations

import csv
from decimal import Decimal
from pathlib import Path

from pipeline.scoring import PUBLISHED_COLUMNS as HEADER  # one definition of the file's columns

HERE = Path(__file__).resolve().parent
OUT = HERE.parent / "published" / "foil.csv"
SEED = "003_55e4bafc5df86049.txt"


def _rows(name):
    with open(HERE / name, newline="") as handle:
        return list(csv.DictReader(handle))


def _half_quantum(text: str) -> Decimal:
    return Decimal(1).scaleb(Decimal(text).as_tuple().exponent) / 2


def _chained(intermediate: str, printed: str) -> str:
    """Relative error bound when the source rounds an intermediate value before the next step.

    Half a unit in the intermediate's last printed digit, plus the final rounding of the result.
    """
    bound = _half_quantum(intermediate) / Decimal(intermediate) + _half_quantum(printed) / Decimal(
        printed
    )
    return f"{float(bound):.3g}"


def build() -> list[list[str]]:
    out = []

    def add(pid, location, quantity, unit, printed, tolerance="", reason=""):
        if printed in ("", "n/a"):
            return
        out.append([pid, SEED, location, quantity, unit, printed, tolerance, reason])

    for r in _rows("table_a2_first_test_derived.csv"):
        c = int(r["load_case"])
        loc = f"ch. 3 Table A-2, load case {c}"
        add(f"a2-{c:02d}-load", loc, "load", "N", r["load_n"])
        add(f"a2-{c:02d}-ext", loc, "extension (loaded)", "%", r["extension_loaded_pct"])
        add(
            f"a2-{c:02d}-rc",
            loc,
            "relative contraction",
            "%",
            r["relative_contraction_pct"],
        )
        add(f"a2-{c:02d}-eff", loc, "effective load", "N/m", r["effective_load_n_per_m"])
        add(
            f"a2-{c:02d}-extsq",
            loc,
            "extension (loaded) squared",
            "%",
            r["extension_loaded_squared_pct"],
        )
    for r in _rows("table_a7_second_test_derived.csv"):
        c = int(r["load_case"])
        loc = f"ch. 3 Table A-7, load case {c}"
        add(f"a7-{c:02d}-eff", loc, "effective load", "N/m", r["effective_load_n_per_m"])
        add(f"a7-{c:02d}-ext", loc, "extension (loaded)", "%", r["extension_loaded_pct"])
        kind = "average" if c <= 8 else "tip"
        add(
            f"a7-{c:02d}-angle",
            loc,
            f"five-fold mean of the {kind} fold angle",
            "deg",
            r["average_fold_angle_deg"],
        )
        height, bound = r["average_fold_height_m"], r["average_fold_height_qualifier"]
        if bound == "less_than":
            add(
                f"a7-{c:02d}-height",
                loc,
                "average fold height, upper bound (printed <)",
                "m",
                height,
            )
        else:
            add(
                f"a7-{c:02d}-height",
                loc,
                "average fold height (loaded)",
                "m",
                height,
                f"{float(Decimal('0.00025') / Decimal(height)):.3g}",
                "the source rounds the five-fold mean to the 0.5 mm reading resolution",
            )
    for r in _rows("table_a9_third_test_derived.csv"):
        c = int(r["load_case"])
        loc = f"ch. 3 Table A-9, load case {c}"
        add(f"a9-{c:02d}-eff", loc, "effective load", "N/m", r["effective_load_n_per_m"])
        add(f"a9-{c:02d}-ext", loc, "extension (loaded)", "%", r["extension_loaded_pct"])
    for r in _rows("table_b2_square_derived.csv"):
        case = r["load_case"]
        if case == "original":
            add(
                "b2-orig-lavg",
                "ch. 3 Table B-2, original sheet",
                "centre-to-corner length",
                "in",
                r["average_length_in"],
            )
            continue
        if not case.isdigit():
            continue
        c = int(case)
        loc = f"ch. 3 Table B-2, load case {c}"
        add(f"b2-{c:02d}-grams", loc, "tension load 2T", "g", r["tension_load_2t_g"])
        add(f"b2-{c:02d}-newtons", loc, "tension load 2T", "N", r["tension_load_2t_n"])
        add(
            f"b2-{c:02d}-lavg",
            loc,
            "average centre-to-corner length",
            "in",
            r["average_length_in"],
        )
        add(
            f"b2-{c:02d}-pct",
            loc,
            "length deployment",
            "%",
            r["length_deployment_pct"],
            _chained(r["average_length_in"], r["length_deployment_pct"]),
            "the source divides the average length already rounded to 0.01 in",
        )
    for r in _rows("table_b3_square_area.csv"):
        case = r["load_case"]
        if case == "original":
            add(
                "b3-orig-area",
                "ch. 3 Table B-3, original sheet",
                "flat area",
                "in^2",
                r["area_in2"],
            )
            add(
                "b3-orig-radius",
                "ch. 3 Table B-3, original sheet",
                "catenary radius",
                "in",
                r["radius_in"],
            )
            add(
                "b3-orig-pct",
                "ch. 3 Table B-3, original sheet",
                "area deployment",
                "%",
                r["area_deployment_pct"],
            )
            continue
        if case == "rolled_flat":
            add(
                "b3-flat-pct",
                "ch. 3 Table B-3, rolled flat after test",
                "area deployment",
                "%",
                r["area_deployment_pct"],
            )
            continue
        c = int(case)
        loc = f"ch. 3 Table B-3, load case {c}"
        add(
            f"b3-{c:02d}-eff",
            loc,
            "effective load N = T/R",
            "N/m",
            r["effective_load_n_per_m"],
        )
        add(f"b3-{c:02d}-pct", loc, "area deployment", "%", r["area_deployment_pct"])
    for r in _rows("table_b6_wrinkle_derived.csv"):
        c = int(r["load_case"])
        loc = f"ch. 3 Table B-6, load case {c}"
        add(f"b6-{c:02d}-newtons", loc, "tension load 2T", "N", r["tension_load_2t_n"])
        add(
            f"b6-{c:02d}-lavg-in",
            loc,
            "average centre-to-corner length",
            "in",
            r["average_length_in"],
        )
        add(
            f"b6-{c:02d}-lavg-m",
            loc,
            "average centre-to-corner length",
            "m",
            r["average_length_m"],
            _chained(r["average_length_in"], r["average_length_m"]),
            "the source converts the inch average already rounded to 0.01 in",
        )
        add(
            f"b6-{c:02d}-h-in",
            loc,
            "average fold/wrinkle height",
            "in",
            r["average_height_in"],
        )
        add(
            f"b6-{c:02d}-h-m",
            loc,
            "average fold/wrinkle height",
            "m",
            r["average_height_m"],
            _chained(r["average_height_in"], r["average_height_m"]),
            "the source converts the inch average already rounded to 0.01 in",
        )
        add(
            f"b6-{c:02d}-pct",
            loc,
            "area deployment (interpolated in load)",
            "%",
            r["area_deployment_pct"],
        )
        add(
            f"b6-{c:02d}-eff",
            loc,
            "effective load (interpolated in load)",
            "N/m",
            r["effective_load_n_per_m"],
        )
    # Numbers in the chapter's text that follow from others.
    add(
        "s3-square-side",
        "ch. 3 sec. 3.2 (App. B: 18.0-in sides)",
        "square side",
        "m",
        "0.457",
    )
    add(
        "s3-folded-length",
        "ch. 3 sec. 3.1 (App. A: 50 folds 2 cm wide)",
        "folded section",
        "m",
        "1.00",
    )
    add(
        "a-flat-shortening",
        "ch. 3 App. A text",
        "rolled-flat length short of the original",
        "m",
        "0.0005",
    )
    return out


def main() -> None:
    rows = build()
    with open(OUT, "w", newline="") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(HEADER)
        writer.writerows(sorted(rows))


if __name__ == "__main__":
    main()
