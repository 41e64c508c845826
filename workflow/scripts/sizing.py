"""Stage `sizing`: antenna sticks sized for displacement accuracy (seed 000 ch. 2, sec. 4.2).

Thin adapter: reads the config block, the spin selection and the published values, calls
`lss.sizing`, and writes tables, figures, the stick design for downstream stages, the
reproduced values and the ledger.
"""

import copy
import math
from dataclasses import replace
from decimal import Decimal

import numpy as np
import pandas as pd

from lss import sizing
from lss.errors import DesignError
from lss.units import rev_per_hr_to_rad_s, to_si
from pipeline import figures, unit_factors
from pipeline.io import INTERFACE_DIGITS, read_json, write_csv, write_json
from pipeline.latex import number_tex, write_macros, write_table
from pipeline.scoring import (
    bound_up,
    format_prediction,
    printed_decimal,
    read_published,
    rounds_to_printed,
    span_prediction,
    write_ledger,
    write_reproduced,
)
from studies import stick_interface

# factors that earlier jobs found: pint is imported only for a unit pair none has met
unit_factors.install()

SHAPES = {"tube": "t21", "truss": "t22"}
QUANTITY_TEX = {
    "H (m)": "$H$ (m)",
    "H_s (m)": "$H_s$ (m)",
    "m_s (kg)": "$m_s$ (kg)",
    "m_r": "$m_r$",
    "b": "$b$",
    "D_l (cm)": "$D_l$ (cm)",
    "D_d (cm)": "$D_d$ (cm)",
    "phi (deg)": r"$\phi$ (deg)",
    "margin": "displacement margin",
    "longeron factor": "longeron Euler factor",
    "diagonal factor": "diagonal Euler factor",
}
WIDTH_KEY = {"tube": "H", "truss": "Hs"}
WIDTH_TEX = {"tube": "H", "truss": "H_s"}


# ----------------------------------------------------------------------------------- grid
def grid(cfg, basis, *, mode=None, phi_deg=None, bay_rounding="floor", load_model=None):
    """Tube and truss designs on the tables' grid, as {(shape, 2L, rev/hr): design}."""
    mode = mode or cfg["mass_ratio_mode"]
    load_model = load_model or cfg["truss_load_model"]
    phi_deg = cfg["diagonal_angle_deg"] if phi_deg is None else phi_deg
    designs = {}
    for rate in cfg["spin_rates_rev_per_hr"]:
        spin = rev_per_hr_to_rad_s(rate)
        for length in cfg["segment_lengths_m"]:
            designs["tube", length, rate] = sizing.design_tube(basis, spin, length, mode)
            try:
                designs["truss", length, rate] = sizing.design_truss(
                    basis, spin, length, phi_deg, mode, bay_rounding, load_model
                )
            except DesignError:
                designs["truss", length, rate] = None
    return designs


def cell_id(shape, quantity, length, rate):
    return f"{SHAPES[shape]}_{quantity}_{length:g}_{rate:02g}"


def cell_values(designs):
    """{published id: value in the published unit} for every grid cell."""
    values = {}
    for (shape, length, rate), design in designs.items():
        mass = design.mass_kg if design else math.nan
        width = design.H_m if design else math.nan
        values[cell_id(shape, "ms", length, rate)] = mass
        values[cell_id(shape, WIDTH_KEY[shape], length, rate)] = width
    return values


def count_matches(values, printed, prefix=""):
    ids = [i for i in values if i in printed and i.startswith(prefix)]
    return sum(rounds_to_printed(values[i], printed[i]) for i in ids), len(ids)


# ------------------------------------------------------------------------------- variants
def variant_study(cfg, basis, printed):
    """Which inputs reproduce the tables: cells matched under the found variant and under
    alternatives (one input perturbed, or another reading of an equation)."""
    step = cfg["variant_relative_step_1"]
    rows = []

    def record(name, description, designs):
        values = cell_values(designs)
        tube, n_tube = count_matches(values, printed, "t21")
        truss, n_truss = count_matches(values, printed, "t22")
        rows.append(
            {
                "variant": name,
                "description": description,
                "tube_cells": tube,
                "truss_cells": truss,
                "matched": tube + truss,
                "cells": n_tube + n_truss,
            }
        )

    record(
        "found",
        "the inputs of config (the variant that reproduces the tables)",
        grid(cfg, basis),
    )
    scalar_inputs = {
        "element_mass_per_length_kg_per_m": "antenna element mass",
        "radius_m": "radius R",
        "imperfection_1": "imperfection delta",
        "wall_thickness_m": "wall thickness t",
        "wave_frequency_hz": "wave frequency f",
        "diagonal_angle_deg": "diagonal angle phi",
        "load_margin_1": "load margin",
        "buckling_safety_factor_1": "buckling safety factor",
    }
    for key, label in scalar_inputs.items():
        for sign in (-1, 1):
            varied = copy.deepcopy(cfg)
            varied[key] = cfg[key] * (1 + sign * step)
            name = f"{key}{'-' if sign < 0 else '+'}"
            record(
                name,
                f"{label} {'-' if sign < 0 else '+'}{100 * step:g} %",
                grid(varied, sizing.basis_from_config(varied)),
            )
    unrounded = sizing.basis_from_config({**cfg, "specific_stiffness_significant_digits": 0})
    record(
        "specific-stiffness-unrounded",
        f"E0/rho_s = {cfg['youngs_modulus_pa'] / 1e9:g} GPa / {cfg['density_kg_per_m3']:g} "
        "unrounded",
        grid(cfg, unrounded),
    )
    printed_ratio = float(printed_decimal(printed["s22_specific_stiffness"]))
    record(
        "specific-stiffness-as-printed",
        "E0/rho_s as printed in sec. 2.2",
        grid(cfg, replace(basis, specific_stiffness_m2_per_s2=printed_ratio)),
    )
    exact_c = sizing.basis_from_config(
        {**cfg, "speed_of_light_m_per_s": to_si(1.0, "speed_of_light", "m/s")}
    )
    record("speed-of-light-exact", "c = 299 792 458 m/s instead of 3e8", grid(cfg, exact_c))
    for mode in sizing.MASS_RATIO_MODES:
        if mode != cfg["mass_ratio_mode"]:
            record(f"mass-ratio-{mode}", f"m_r by '{mode}'", grid(cfg, basis, mode=mode))
    for load_model in sizing.LOAD_MODELS:
        if load_model != cfg["truss_load_model"]:
            record(
                f"truss-load-{load_model}",
                f"truss loads by the '{load_model}' model",
                grid(cfg, basis, load_model=load_model),
            )
    for rounding in ("nearest", "ceil"):
        record(
            f"bays-{rounding}",
            f"bay count b rounded {rounding} instead of INT",
            grid(cfg, basis, bay_rounding=rounding),
        )
    return pd.DataFrame(rows)


def significant(value, digits):
    """``value`` rounded to ``digits`` significant digits."""
    return float(f"{value:.{digits}g}")


# Intermediate roundings a hand or calculator computation of the tables might have made, each
# applied alone to the tables' procedure (m_r by a single update): name -> (description, spin
# rate rounding, m_r rounding).
INTERMEDIATE_ROUNDINGS = {
    "spin-4-digits": ("Omega (rad/s) to 4 significant digits", lambda w: significant(w, 4), None),
    "spin-5-digits": ("Omega (rad/s) to 5 significant digits", lambda w: significant(w, 5), None),
    "mass-ratio-3-digits": ("m_r to 3 significant digits", None, lambda m: significant(m, 3)),
    "mass-ratio-4-digits": ("m_r to 4 significant digits", None, lambda m: significant(m, 4)),
    "mass-ratio-3-decimals": ("m_r to 3 decimals", None, lambda m: round(m, 3)),
}


def intermediate_rounding_study(cfg, basis, printed):
    """Table 2-2 masses with one intermediate value rounded: {name: {cell id: mass}}, and the
    number of the table's mass cells each reproduces."""
    phi = cfg["diagonal_angle_deg"]
    masses, matched = {}, {}
    for name, (_, spin_rounding, ratio_rounding) in INTERMEDIATE_ROUNDINGS.items():
        cells = {}
        for rate in cfg["spin_rates_rev_per_hr"]:
            spin = rev_per_hr_to_rad_s(rate)
            spin = spin_rounding(spin) if spin_rounding else spin
            for length in cfg["segment_lengths_m"]:
                try:
                    first = sizing.truss_design(basis, spin, length, phi, 0.0)
                    ratio = basis.element_mass_kg / first.mass_kg
                    ratio = ratio_rounding(ratio) if ratio_rounding else ratio
                    mass = sizing.truss_design(basis, spin, length, phi, ratio).mass_kg
                except DesignError:
                    mass = math.nan
                cells[cell_id("truss", "ms", length, rate)] = mass
        masses[name] = cells
        matched[name] = count_matches(cells, printed, "t22")
    return masses, matched


def identify_angle(cfg, basis, printed):
    """The integer diagonal angle that reproduces the most Table 2-2 cells."""
    low, high = cfg["diagonal_angle_search_deg"]
    scores = []
    for angle in range(math.ceil(low), math.floor(high) + 1):
        values = cell_values(grid(cfg, basis, phi_deg=float(angle)))
        scores.append((count_matches(values, printed, "t22")[0], float(angle)))
    best = max(scores)
    return best[1], best[0], scores


# ------------------------------------------------------------------------------- figures
def figure_gyration(cfg, basis, path):
    spin = rev_per_hr_to_rad_s(cfg["minimum_spin_rate_rev_per_hr"])
    lengths = np.linspace(*cfg["figure_segment_length_range_m"], 200)
    fig, ax = figures.new()
    for delta in cfg["figure_imperfections_1"]:
        varied = replace(basis, imperfection=delta)
        ratio = [sizing.required_gyration_ratio(varied, spin, float(x), 0.0) for x in lengths]
        ax.loglog(lengths, ratio, label=rf"$\delta$ = {100 * delta:g} %")
    ax.set_xlabel("segment length 2L (m)")
    ax.set_ylabel(r"required $I_0/A_s$ (m$^2$)")
    ax.set_title(rf"Eq 2.6 at $\Omega$ = {cfg['minimum_spin_rate_rev_per_hr']:g} rev/hr, $m_r$ = 0")
    ax.legend()
    figures.save(fig, path)


def figure_mass(cfg, designs, printed, shape, path):
    fig, ax = figures.new()
    rates = cfg["spin_rates_rev_per_hr"]
    for length in cfg["segment_lengths_m"]:
        masses = [
            designs[shape, length, r].mass_kg if designs[shape, length, r] else math.nan
            for r in rates
        ]
        (line,) = ax.plot(rates, masses, label=f"2L = {length:g} m, computed")
        pub = [printed.get(cell_id(shape, "ms", length, r)) for r in rates]
        pub_rates = [r for r, p in zip(rates, pub, strict=True) if p is not None]
        pub_vals = [float(printed_decimal(p)) for p in pub if p is not None]
        if pub_vals:
            ax.plot(
                pub_rates,
                pub_vals,
                "o",
                mfc="none",
                color=line.get_color(),
                label=f"2L = {length:g} m, printed",
            )
    ax.set_xlabel(r"spin rate $\Omega$ (rev/hr)")
    ax.set_ylabel(r"stick mass $m_s$ (kg)")
    ax.set_title(f"{shape} stick, {cfg['stick_length_m']:g} m, m_r: {cfg['mass_ratio_mode']}")
    ax.legend(fontsize=8)
    figures.save(fig, path)


def figure_mass_ratio(cfg, designs, converged, path):
    fig, ax = figures.new()
    rates = cfg["spin_rates_rev_per_hr"]
    for shape, style in (("tube", "-"), ("truss", "--")):
        for length in cfg["segment_lengths_m"]:
            change = []
            for r in rates:
                a, b = designs[shape, length, r], converged[shape, length, r]
                change.append(100 * (b.mass_kg / a.mass_kg - 1) if a and b else math.nan)
            ax.plot(rates, change, style, label=f"{shape}, 2L = {length:g} m")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel(r"spin rate $\Omega$ (rev/hr)")
    ax.set_ylabel(r"mass change, fixed point vs configured $m_r$ (%)")
    ax.legend(fontsize=8, ncol=2)
    figures.save(fig, path)


def figure_segments(table, path):
    fig, ax = figures.new()
    for shape, marker, color in (("tube", "o", "C0"), ("truss", "s", "C2")):
        ax.semilogy(table["segments"], table[f"{shape}_kg"], marker + "-", color=color, label=shape)
        ax.semilogy(
            table["segments"],
            table[f"{shape}_with_joints_kg"],
            marker + ":",
            color=color,
            mfc="none",
            label=f"{shape} + joints",
        )
    ax.xaxis.get_major_locator().set_params(integer=True)
    ax.set_xlabel("number of segments n (2L = 2s / n)")
    ax.set_ylabel("stick mass (kg)")
    ax.legend()
    figures.save(fig, path)


# ---------------------------------------------------------------------------------- tables
def wide_table(cfg, designs, shape):
    rows = []
    for rate in cfg["spin_rates_rev_per_hr"]:
        row = {"rate": rate}
        for length in cfg["segment_lengths_m"]:
            design = designs[shape, length, rate]
            row[f"m{length:g}"] = design.mass_kg if design else math.nan
        for length in cfg["segment_lengths_m"]:
            design = designs[shape, length, rate]
            row[f"H{length:g}"] = design.H_m if design else math.nan
        rows.append(row)
    return pd.DataFrame(rows)


def long_table(designs, basis):
    rows = []
    for (shape, length, rate), d in sorted(
        designs.items(), key=lambda kv: (kv[0][0], kv[0][1], kv[0][2])
    ):
        if d is None:
            continue
        row = {
            "shape": shape,
            "segment_length_m": length,
            "spin_rate_rev_per_hr": rate,
            "mass_ratio": d.mass_ratio,
            "H_m": d.H_m,
            "mass_kg": d.mass_kg,
            "A_m2": d.A_m2,
            "I_m4": d.I_m4,
            "achieved_margin": sizing.achieved_margin(basis, d),
        }
        if shape == "truss":
            longeron_factor, diagonal_factor = sizing.achieved_buckling_factors(basis, d)
            row.update(
                longeron_factor=longeron_factor,
                diagonal_factor=diagonal_factor,
                bays=d.bays,
                H_required_m=d.H_required_m,
                D_longeron_m=d.D_longeron_m,
                D_diagonal_m=d.D_diagonal_m,
            )
        rows.append(row)
    return pd.DataFrame(rows)


def section_4_2_table(basis, printed, tubes, trusses):
    """Printed against computed Section 4.2 designs, one column per variant, plus the checks
    of each design with its actual mass (margin and Euler factors)."""
    rows = [
        ("tube", "H (m)", printed["s42_tube_H"], [d.H_m for d in tubes]),
        ("tube", "m_s (kg)", printed["s42_tube_ms"], [d.mass_kg for d in tubes]),
        ("tube", "m_r", "--", [d.mass_ratio for d in tubes]),
        ("tube", "margin", "--", [sizing.achieved_margin(basis, d) for d in tubes]),
        ("truss", "H_s (m)", printed["s42_truss_Hs"], [d.H_m for d in trusses]),
        ("truss", "b", "--", [d.bays for d in trusses]),
        ("truss", "D_l (cm)", printed["s42_truss_Dl"], [100 * d.D_longeron_m for d in trusses]),
        ("truss", "D_d (cm)", printed["s42_truss_Dd"], [100 * d.D_diagonal_m for d in trusses]),
        ("truss", "phi (deg)", printed["s42_truss_phi"], [d.phi_deg for d in trusses]),
        ("truss", "m_s (kg)", printed["s42_truss_ms"], [d.mass_kg for d in trusses]),
        ("truss", "m_r", "--", [d.mass_ratio for d in trusses]),
        ("truss", "margin", "--", [sizing.achieved_margin(basis, d) for d in trusses]),
    ]
    factors = [sizing.achieved_buckling_factors(basis, d) for d in trusses]
    rows.append(("truss", "longeron factor", "--", [f[0] for f in factors]))
    rows.append(("truss", "diagonal factor", "--", [f[1] for f in factors]))
    columns = ["configured", "fixed_point", "no_elements", "consistent"]
    return pd.DataFrame(
        [
            {
                "shape": shape,
                "quantity": quantity,
                "printed": p,
                **dict(zip(columns, v, strict=True)),
            }
            for shape, quantity, p, v in rows
        ]
    )


def segment_study(cfg, basis, spin):
    """Stick mass against the number of equal segments, with and without a joint mass that is
    calibrated as the thesis's joint allowance at its own design and then held per joint."""
    mode, phi = cfg["mass_ratio_mode"], cfg["diagonal_angle_deg"]
    design_count = basis.stick_length_m / cfg["design_segment_length_m"]
    tube_ref = sizing.design_tube(basis, spin, cfg["design_segment_length_m"], mode)
    load_model = cfg["truss_load_model"]
    truss_ref = sizing.design_truss(
        basis, spin, cfg["design_segment_length_m"], phi, mode, load_model=load_model
    )
    joint_tube = cfg["joint_mass_fraction_1"] * tube_ref.mass_kg / (design_count + 1)
    joint_truss = cfg["joint_mass_fraction_1"] * truss_ref.mass_kg / (design_count + 1)
    rows = []
    for count in cfg["segment_counts"]:
        length = sizing.segment_length_for_count(basis, count)
        tube = sizing.design_tube(basis, spin, length, mode).mass_kg
        try:
            truss = sizing.design_truss(
                basis, spin, length, phi, mode, load_model=load_model
            ).mass_kg
        except DesignError:
            truss = math.nan
        rows.append(
            {
                "segments": count,
                "segment_length_m": length,
                "tube_kg": tube,
                "truss_kg": truss,
                "tube_with_joints_kg": sizing.mass_with_joints(tube, count, joint_tube),
                "truss_with_joints_kg": sizing.mass_with_joints(truss, count, joint_truss),
            }
        )
    return pd.DataFrame(rows), joint_tube, joint_truss


def num(value, pattern):
    """A typeset number with a chosen format (macros whose digits matter)."""
    return number_tex(f"{pattern.format(value)}")


def sci(value, digits):
    """``value`` in scientific notation with ``digits`` significant digits, typeset."""
    mantissa, exponent = f"{value:.{digits - 1}e}".split("e")
    return number_tex(f"{mantissa}e{int(exponent)}")


def marked_cell(value, printed_value, digits):
    """A table cell: ``value`` with the printed number of decimals, daggered when it does not
    round to the printed value."""
    if value is None or not math.isfinite(value):
        return "--"
    if printed_value is None:
        return number_tex(f"{value:.{digits}f}")
    places = max(0, -printed_decimal(printed_value).as_tuple().exponent)
    text = number_tex(f"{value:.{places}f}")
    return text if rounds_to_printed(value, printed_value) else text + r"$^\dagger$"


def printed_unit(printed_value):
    """One unit in the last printed digit."""
    return float(Decimal(1).scaleb(printed_decimal(printed_value).as_tuple().exponent))


def fmt_digits(value, like):
    """``value`` with as many decimals as the printed string ``like``."""
    places = max(0, -printed_decimal(like).as_tuple().exponent)
    return f"{value:,.{places}f}"


# -------------------------------------------------------------------------------------- main
def main(snakemake):
    cfg = snakemake.params.cfg
    out = snakemake.output
    basis = sizing.basis_from_config(cfg)
    published = read_published(snakemake.input.published)
    printed = dict(zip(published["id"], published["published"], strict=True))
    selection = read_json(snakemake.input.selection)
    spin = float(selection["spin_rate_rad_s"])
    mode, phi = cfg["mass_ratio_mode"], cfg["diagonal_angle_deg"]
    design_length = cfg["design_segment_length_m"]

    designs = grid(cfg, basis)
    converged = grid(cfg, basis, mode="fixed_point")
    consistent = grid(cfg, basis, mode="fixed_point", load_model="consistent")
    diagonal_factors = [
        sizing.achieved_buckling_factors(basis, d)[1]
        for (shape, *_), d in designs.items()
        if shape == "truss" and d
    ]
    consistent_change = [
        100 * (consistent[key].mass_kg / d.mass_kg - 1)
        for key, d in designs.items()
        if key[0] == "truss" and d and consistent[key]
    ]
    values = cell_values(designs)

    # --- Section 4.2 designs at the selected spin rate, and the other m_r options
    tube = sizing.design_tube(basis, spin, design_length, mode)
    load_model = cfg["truss_load_model"]
    truss = sizing.design_truss(basis, spin, design_length, phi, mode, load_model=load_model)
    tube_fp = sizing.design_tube(basis, spin, design_length, "fixed_point")
    truss_fp = sizing.design_truss(
        basis, spin, design_length, phi, "fixed_point", load_model=load_model
    )
    tube_0 = sizing.design_tube(basis, spin, design_length, "none")
    truss_0 = sizing.design_truss(basis, spin, design_length, phi, "none", load_model=load_model)
    truss_exact = sizing.design_truss(
        basis, spin, design_length, phi, "fixed_point", load_model="consistent"
    )
    segments_n = basis.stick_length_m / design_length

    angle, angle_cells, _ = identify_angle(cfg, basis, printed)
    minimum_spin = rev_per_hr_to_rad_s(cfg["minimum_spin_rate_rev_per_hr"])
    tube_min = sizing.design_tube(basis, minimum_spin, design_length, mode)
    nominal = sizing.nominal_deflection_basis(basis)
    nominal_sel = sizing.design_tube(nominal, spin, design_length, mode)
    nominal_min = sizing.design_tube(nominal, minimum_spin, design_length, mode)
    nominal_double = sizing.design_tube(nominal, spin, 2 * design_length, mode)
    # spin rate at which the nominal-deflection tube of the design 2L would be as wide as printed
    target_width = float(printed_decimal(printed["ch2_nominal_H"]))
    rate_for_target = sizing.tube_spin_rate_for_diameter(nominal, target_width, design_length, mode)
    rate_for_target_rev_hr = rate_for_target / rev_per_hr_to_rad_s(1.0)

    unrounded_ratio = sizing.specific_stiffness(cfg["youngs_modulus_pa"], cfg["density_kg_per_m3"])
    unrounded = grid(cfg, replace(basis, specific_stiffness_m2_per_s2=unrounded_ratio))
    bay_flips = [
        f"2L = {key[1]:g} m, {key[2]:g} rev/hr (b = {d.bays} -> {unrounded[key].bays}, "
        f"H_s = {d.H_m:.2f} -> {unrounded[key].H_m:.2f} m)"
        for key, d in designs.items()
        if key[0] == "truss" and d and unrounded[key] and d.bays != unrounded[key].bays
    ]
    thickness_error = 100 * cfg["wall_thickness_tolerance_m"] / cfg["wall_thickness_m"]

    variants = variant_study(cfg, basis, printed)
    found = variants.iloc[0]
    by_name = variants.set_index("variant")
    rounding_masses, rounding_matched = intermediate_rounding_study(cfg, basis, printed)

    # the nominal-deflection tube under each reading of the chapter-2 introduction's example
    nominal_readings = sizing.nominal_deflection_widths(
        basis,
        [rev_per_hr_to_rad_s(r) for r in cfg["spin_rates_rev_per_hr"]],
        [design_length, 2 * design_length],
        [basis.load_margin, 1.0],
        [mode, "none"],
    )
    nominal_hits = [
        r for r in nominal_readings if rounds_to_printed(r["H_m"], printed["ch2_nominal_H"])
    ]
    nominal_nearest = min(nominal_readings, key=lambda r: abs(r["H_m"] - target_width))
    # the inputs that would give the printed E0/rho_s, each with the other as stated
    printed_ratio = float(printed_decimal(printed["s22_specific_stiffness"]))
    density_for_printed = cfg["youngs_modulus_pa"] / printed_ratio
    modulus_for_printed = printed_ratio * cfg["density_kg_per_m3"]
    ratio_explained = by_name.loc["specific-stiffness-as-printed"].matched < found.matched
    # what the misprint explanation predicts: the ratio of the stated inputs is the one the
    # tables follow, at the digits they use it to
    tables_ratio = basis.specific_stiffness_m2_per_s2
    half_unit = 0.5 * 10.0 ** (
        math.floor(math.log10(tables_ratio)) - cfg["specific_stiffness_significant_digits"] + 1
    )
    ratio_prediction = span_prediction(
        printed_ratio, [tables_ratio - half_unit, tables_ratio + half_unit]
    )
    # what the qualitative example predicts: the printed size is beyond what the same stick
    # needs at any spin rate of the tables
    same_stick = [
        r["H_m"]
        for r in nominal_readings
        if r["segment_length_m"] == design_length
        and r["load_margin"] == basis.load_margin
        and r["mode"] == mode
    ]
    nominal_prediction = span_prediction(target_width, same_stick)

    # --- reproduced rows
    rows = []
    boundary_cells = []
    for cid, value in sorted(values.items()):
        if cid not in printed:
            continue
        ledger = prediction = ""
        if not rounds_to_printed(value, printed[cid]):
            unit = printed_unit(printed[cid])
            gap = abs(abs(value - float(printed_decimal(printed[cid]))) - 0.5 * unit)
            # explained when one intermediate rounding moves the cell by more than its distance
            # from the rounding boundary (the last digit then rests on arithmetic detail)
            shifts = [abs(m[cid] - value) for m in rounding_masses.values() if cid in m]
            if abs(value - float(printed_decimal(printed[cid]))) <= unit and shifts:
                if max(shifts) >= gap:
                    ledger = "sizing-rounding-boundary"
                    # what it predicts: the cell lies past the rounding boundary by no more
                    # than an intermediate rounding moves it
                    prediction = format_prediction("digits", bound_up(0.5 + max(shifts) / unit, 3))
                boundary_cells.append((cid, value, printed[cid], unit))
        rows.append(
            {
                "id": cid,
                "reproduced": value,
                "ledger": ledger,
                "prediction": prediction,
                "note": f"m_r: {mode}",
            }
        )

    to_cm = 100.0
    rows += [
        {"id": "s42_tube_H", "reproduced": tube.H_m, "note": f"m_r: {mode}"},
        {"id": "s42_tube_ms", "reproduced": tube.mass_kg, "note": f"m_r: {mode}"},
        {
            "id": "s42_truss_Hs",
            "reproduced": truss.H_m,
            "note": f"m_r: {mode}; b = {truss.bays}",
        },
        {
            "id": "s42_truss_Dl",
            "reproduced": truss.D_longeron_m * to_cm,
            "note": f"m_r: {mode}",
        },
        {
            "id": "s42_truss_Dd",
            "reproduced": truss.D_diagonal_m * to_cm,
            "note": f"m_r: {mode}",
        },
        {
            "id": "s42_truss_phi",
            "reproduced": angle,
            "note": f"integer angle matching most Table 2-2 cells ({angle_cells})",
        },
        {"id": "s42_truss_ms", "reproduced": truss.mass_kg, "note": f"m_r: {mode}"},
        {"id": "ch1_tube_H_1rev", "reproduced": tube_min.H_m, "note": f"m_r: {mode}"},
        {
            "id": "ch2_nominal_H",
            "reproduced": nominal_sel.H_m,
            "ledger": "" if nominal_hits else "sizing-nominal-deflection",
            "prediction": "" if nominal_hits else nominal_prediction,
            "note": "at the selected spin rate",
        },
        {
            "id": "s22_specific_stiffness",
            "reproduced": unrounded_ratio,
            "ledger": "sizing-specific-stiffness" if ratio_explained else "",
            "prediction": ratio_prediction if ratio_explained else "",
            "note": "E0/rho_s computed",
        },
        {
            "id": "s24_thickness_I_error",
            "reproduced": thickness_error,
            "note": "I proportional to t",
        },
        {
            "id": "s11_accuracy",
            "reproduced": basis.allowed_error_m * to_cm,
            "note": "c/(4f)",
        },
    ]
    write_reproduced(rows, out.reproduced)

    # --- how much the m_r option changes each design
    change = []
    for key, single in designs.items():
        fixed = converged[key]
        if single and fixed:
            change.append((key, 100 * (fixed.mass_kg / single.mass_kg - 1)))
    tube_change = [c for k, c in change if k[0] == "tube"]
    truss_change = [c for k, c in change if k[0] == "truss"]

    # --- segment count study at the selected spin
    segments, joint_tube, joint_truss = segment_study(cfg, basis, spin)
    best_tube = segments.loc[segments["tube_with_joints_kg"].idxmin()]
    best_truss = segments.loc[segments["truss_with_joints_kg"].idxmin()]
    finest = segments.loc[segments["segments"].idxmax()]

    # --- ledger
    def cells(name):
        row = by_name.loc[name]
        return f"{row.matched}/{row.cells}"

    n_cells = int(found.cells)
    printed_eq_2_15 = sizing.truss_width_eq_2_15_as_printed(
        design_length, truss.H_required_m, math.radians(phi)
    )
    per_table = n_cells // 2
    ledger = [
        {
            "id": "sizing-specific-stiffness",
            "topic": "E0/rho_s of graphite-epoxy (sec. 2.2)",
            # A quotation of the source: its inputs as printed, its result from the CSV.
            "source_says": f"E0/rho_s = {printed['s22_specific_stiffness']} m2/s2 for E0 = 110.2 "
            "GPa and rho_s = 1522 kg/m3.",
            "finding": "The printed ratio is a misprint of "
            f"{basis.specific_stiffness_m2_per_s2:.3e}: {cfg['youngs_modulus_pa'] / 1e9:g} GPa / "
            f"{cfg['density_kg_per_m3']:g} kg/m3 = "
            f"{unrounded_ratio:.5e} m2/s2, and the tables were computed with this ratio rounded to "
            f"{cfg['specific_stiffness_significant_digits']} digits "
            f"({basis.specific_stiffness_m2_per_s2:.4e}).",
            "evidence": "Cells of Tables 2-1/2-2 reproduced to the printed digits: "
            f"{cells('found')} with "
            f"{basis.specific_stiffness_m2_per_s2:.4e}; {cells('specific-stiffness-unrounded')} "
            "with the unrounded "
            f"{unrounded_ratio:.5e}; {cells('specific-stiffness-as-printed')} with the printed "
            "value. The printed ratio would need rho_s = "
            f"{density_for_printed:.1f} kg/m3 at the stated E0, or E0 = "
            f"{modulus_for_printed / 1e9:.2f} GPa at the stated rho_s; neither is stated in the "
            "source, and the tables follow the stated pair. The unrounded "
            "ratio changes the bay count of the truss cells "
            + (", ".join(bay_flips) or "(none)")
            + ".",
        },
        {
            "id": "sizing-mass-ratio",
            "topic": "antenna-element mass ratio m_r (sec. 2.4)",
            "source_says": "A preliminary m_r is found by first sizing with m_r = 0; that mass "
            "gives a more realistic m_r.",
            "finding": "The tables use exactly one update: size with m_r = 0, set m_r = (element "
            "mass per length x 2s)/m_s, size again. "
            "The converged fixed point m_r = M_e/m_s(m_r) gives lighter sticks, the truss much "
            "lighter, "
            "because its m_r = 0 mass is far below its final mass.",
            "evidence": "Cells reproduced: single update "
            f"{cells('found') if mode == 'single_update' else cells('mass-ratio-single_update')}, "
            "fixed point "
            f"{cells('mass-ratio-fixed_point') if mode != 'fixed_point' else cells('found')}, "
            f"m_r = 0 {cells('mass-ratio-none') if mode != 'none' else cells('found')}. Fixed "
            "point against the configured "
            f"option, over the grid: tube {min(tube_change):+.2f} % to {max(tube_change):+.2f} %, "
            "truss "
            f"{min(truss_change):+.1f} % to {max(truss_change):+.1f} %. At the Section 4.2 point: "
            "tube "
            f"{tube.mass_kg:.0f} -> {tube_fp.mass_kg:.0f} kg, truss {truss.mass_kg:.0f} -> "
            f"{truss_fp.mass_kg:.0f} kg "
            f"(m_r {truss.mass_ratio:.3f} -> {truss_fp.mass_ratio:.3f}; b {truss.bays} -> "
            f"{truss_fp.bays}).",
        },
        {
            "id": "sizing-bay-count-eq-2-15",
            "topic": "integer bay count and truss width (Eqs 2.14, 2.15)",
            "source_says": "H_s = (2L/tan phi) INT[(tan phi/2L) sqrt(22.5 ...)] (Eq 2.15), from b "
            "= INT(2L/(H tan phi)) (Eq 2.14).",
            "finding": "Eq 2.15 as printed takes INT of 1/b (< 1) and gives H_s = 0; the tables "
            "use "
            "H_s = 2L/(b tan phi) with b = INT(2L/(H tan phi)) of Eq 2.14, truncated (never "
            "narrower than H).",
            "evidence": f"Eq 2.15 as printed at the Section 4.2 point: H_s = "
            f"{printed_eq_2_15:g} m "
            f"(H = {truss.H_required_m:.3f} m, b = {truss.bays}, H_s = {truss.H_m:.3f} m from Eq "
            "2.14). "
            f"Truss cells reproduced: INT (floor) {by_name.loc['found'].truss_cells}/{per_table}, "
            "nearest "
            f"{by_name.loc['bays-nearest'].truss_cells}/{per_table}, ceiling "
            f"{by_name.loc['bays-ceil'].truss_cells}/{per_table}.",
        },
        {
            "id": "sizing-rounding-boundary",
            "topic": "truss masses on a rounding boundary (Table 2-2)",
            "source_says": "Table 2-2 prints masses to the kilogram.",
            "finding": "The cells listed lie within "
            + (
                f"{max(abs(abs(v - float(printed_decimal(p))) - 0.5 * u) for _, v, p, u in boundary_cells):.2g}"
                if boundary_cells
                else "--"
            )
            + " kg of the half-kilogram boundary, so the last printed digit depends on arithmetic "
            "detail that the thesis does not give; all other cells agree to the printed digit "
            "with the same inputs. Rounding one intermediate value as a hand computation might "
            "(Omega or m_r to 3-5 digits) moves each of these cells by more than its distance "
            "from the boundary, but no such rounding reproduces the whole table: the best "
            f"reproduces {max(m for m, _ in rounding_matched.values())} of the "
            f"{max(n for _, n in rounding_matched.values())} mass cells of Table 2-2, against "
            f"{count_matches(values, printed, 't22_ms')[0]} unrounded.",
            "evidence": "; ".join(
                f"{cid}: computed {v:.3f}, printed {p}, "
                f"{abs(abs(v - float(printed_decimal(p))) - 0.5 * u):.3f} "
                "from the boundary (relative "
                f"{abs(abs(v - float(printed_decimal(p))) - 0.5 * u) / v:.1e})"
                for cid, v, p, u in boundary_cells
            )
            + ". Intermediate roundings (Table 2-2 mass cells reproduced; the cells above): "
            + "; ".join(
                f"{INTERMEDIATE_ROUNDINGS[name][0]}: {rounding_matched[name][0]}/"
                f"{rounding_matched[name][1]}, "
                + ", ".join(f"{cid} {rounding_masses[name][cid]:.3f}" for cid, *_ in boundary_cells)
                for name in INTERMEDIATE_ROUNDINGS
            )
            if boundary_cells
            else "no cell of this run lies on a rounding boundary",
        },
        {
            "id": "sizing-nominal-deflection",
            "topic": "tube sized on the whole deflection (ch. 2 introduction)",
            "source_says": "Setting the maximum deflection of Eq 2.2 to 0.5 cm, a 250-m-long tube "
            f"segment would need a diameter of {printed['ch2_nominal_H']} m.",
            "finding": "No spin rate is given. With the Chapter-2 procedure (margin, m_r single "
            "update) and "
            f"g(delta) replaced by 1, the {design_length:g} m tube needs far less than "
            f"{printed['ch2_nominal_H']} m at {selection['spin_rate_rev_per_hr']:g} rev/hr; "
            f"{printed['ch2_nominal_H']} m follows for the same stick only at "
            f"{rate_for_target_rev_hr:.1f} rev/hr, beyond the tables' spin rates. Searched over "
            "the readings the example leaves open (2L or L = 250 m, with or without the load "
            "margin, m_r updated or not, every spin rate of the tables), "
            + (
                f"{len(nominal_hits)} give the printed number"
                if nominal_hits
                else f"none gives the printed number; the nearest is {nominal_nearest['H_m']:.1f} m"
            )
            + ". The statement is qualitative: the deflection-based size is unreasonably large.",
            "evidence": f"Nominal-deflection tube, 2L = {design_length:g} m: {nominal_min.H_m:.2f} "
            "m at "
            f"{cfg['minimum_spin_rate_rev_per_hr']:g} rev/hr, {nominal_sel.H_m:.2f} m at "
            f"{selection['spin_rate_rev_per_hr']:g} rev/hr; "
            f"{target_width:g} m needs {rate_for_target_rev_hr:.1f} rev/hr. For 2L = "
            f"{2 * design_length:g} m at "
            f"{selection['spin_rate_rev_per_hr']:g} rev/hr: {nominal_double.H_m:.1f} m. "
            f"Readings searched: {len(nominal_readings)} (2L = {design_length:g} or "
            f"{2 * design_length:g} m, margin {basis.load_margin:g} or 1, m_r {mode} or none, "
            f"the tables' {len(cfg['spin_rates_rev_per_hr'])} spin rates); "
            f"{len(nominal_hits)} give the printed {printed['ch2_nominal_H']} m"
            + (
                " ("
                + "; ".join(
                    f"2L = {r['segment_length_m']:g} m, margin {r['load_margin']:g}, m_r "
                    f"{r['mode']}, {r['spin_rad_s'] / rev_per_hr_to_rad_s(1.0):.3g} rev/hr"
                    for r in nominal_hits
                )
                + ")"
                if nominal_hits
                else ""
            )
            + f"; nearest {nominal_nearest['H_m']:.2f} m at 2L = "
            f"{nominal_nearest['segment_length_m']:g} m, margin "
            f"{nominal_nearest['load_margin']:g}, m_r {nominal_nearest['mode']}, "
            f"{nominal_nearest['spin_rad_s'] / rev_per_hr_to_rad_s(1.0):.3g} rev/hr.",
        },
        {
            "id": "sizing-s42-bays",
            "topic": "Section 4.2 design lists (seed OCR)",
            "source_says": "The truss parameters list 'number of segments = n =' and 'number of "
            "bays = b =' with the values lost in the OCR.",
            "finding": "The computation fixes them: n = 2s/2L and b from Eq 2.14 at the selected "
            "spin rate.",
            "evidence": f"n = {segments_n:g}, b = {truss.bays} (bay length "
            f"{truss.bay_length_m:.3f} m); "
            f"with b = {truss.bays} the printed H_s, D_l, D_d and m_s are all reproduced (H_s = "
            f"{truss.H_m:.3f} m, "
            f"D_l = {100 * truss.D_longeron_m:.4f} cm, D_d = {100 * truss.D_diagonal_m:.4f} cm, "
            f"m_s = {truss.mass_kg:.2f} kg).",
        },
        {
            "id": "sizing-downstream-mass",
            "topic": "the stick mass carried into sec. 4.4.4 and ch. 5",
            "source_says": "Sec. 4.2 masses exclude joints and antenna elements; sec. 4.4.4 and "
            "ch. 5 use m_s = 12,573 kg, "
            "'the thin-walled round tube antenna stick mass (with antenna elements)'.",
            "finding": "That mass is the Sec. 4.2 tube plus the antenna elements "
            f"({basis.element_mass_per_length_kg_per_m:g} kg/m over {basis.stick_length_m:g} m); "
            "stick_design.json hands it on as stick_mass_kg, with both parts separately.",
            "evidence": f"tube {tube.mass_kg:.2f} kg + elements {basis.element_mass_kg:.2f} kg = "
            f"{tube.mass_kg + basis.element_mass_kg:.2f} kg.",
        },
        {
            "id": "sizing-truss-area",
            "topic": "truss area assumption A_s = 9 A_l (Eq 2.10)",
            "source_says": "The diagonal area is about the longeron area, so A_s = 3A_l + 6A_d ~ "
            "9A_l.",
            "finding": "The designed diagonals are thinner than the longerons and inclined, so the "
            "stick's actual mass per length differs from 9 rho A_l (1 + m_r); the truss ends up "
            f"with more margin than the {basis.load_margin:g} asked for (most with the single "
            "update), the tube with that margin or slightly more.",
            "evidence": "Section 4.2 truss: D_d/D_l = "
            f"{truss.D_diagonal_m / truss.D_longeron_m:.3f}; actual rod area "
            f"{truss.A_m2 * 1e4:.3f} cm2 per unit length against 9 A_l = "
            f"{9 * truss.A_longeron_m2 * 1e4:.3f} cm2; "
            "margin achieved with the actual mass and EI: truss "
            f"{sizing.achieved_margin(basis, truss):.3f}, "
            f"tube {sizing.achieved_margin(basis, tube):.4f} (fixed point: truss "
            f"{sizing.achieved_margin(basis, truss_fp):.3f}, tube "
            f"{sizing.achieved_margin(basis, tube_fp):.4f}).",
        },
    ]
    ledger.append(
        {
            "id": "sizing-tube-inertia",
            "topic": "second moment of a thin-walled tube (sec. 2.4)",
            "source_says": "A 0.025 mm tolerance on t gives "
            f"a {printed['s24_thickness_I_error']} % error in I, 'since I = pi D^3 t "
            "for a thin-walled tube'.",
            "finding": "A thin-walled tube has I = pi D^3 t / 8 (the I/A = H^2/8 of Eq 2.7b, with "
            f"which Table 2-1 is reproduced); the missing 1/8 does not affect the "
            f"{printed['s24_thickness_I_error']} %, which "
            "only needs I proportional to t.",
            "evidence": f"Section 4.2 tube: pi H^3 t / 8 = {math.pi * tube.H_m**3 * tube.t_m / 8:.5g} "
            f"m^4 = A H^2 / 8 = {tube.I_m4:.5g} m^4; tolerance / t = {thickness_error:.3f} %.",
        }
    )
    exact_factors = sizing.achieved_buckling_factors(basis, truss_exact)
    ledger.append(
        {
            "id": "sizing-diagonal-load",
            "topic": "load on the truss diagonals (Eqs 2.25, 2.26)",
            "source_says": "The Euler load of a diagonal is set to 1.5 P_d with Q0 = rho_s (9 A_d) "
            "(1 + m_r) Omega^2 R, giving D_d independent of D_l (Eq 2.26).",
            "finding": "The shear that the diagonals carry comes from the whole stick's load, "
            "rho_s A_s (1 + m_r) Omega^2 R with A_s of the longerons and diagonals together; writing "
            "it with the diagonal's own area under-loads the diagonals because they come out thinner "
            "than the longerons. Checked with its actual mass, the thesis's truss has a diagonal "
            "safety factor below the intended one; a consistent design (actual A_s, whole-stick load "
            "on both rod types, converged m_r) meets every factor and weighs less than the printed "
            "design.",
            "evidence": "Section 4.2 truss checked with its actual mass per length: longeron factor "
            f"{sizing.achieved_buckling_factors(basis, truss)[0]:.3f}, diagonal factor "
            f"{sizing.achieved_buckling_factors(basis, truss)[1]:.3f} (asked "
            f"{basis.buckling_safety_factor:g}); with converged m_r the thesis model gives "
            f"{sizing.achieved_buckling_factors(basis, truss_fp)[1]:.3f}. Over the grid the "
            f"configured designs' diagonal factors run {min(diagonal_factors):.3f} to "
            f"{max(diagonal_factors):.3f}. Consistent design at the Section 4.2 point: b = "
            f"{truss_exact.bays}, H_s = {truss_exact.H_m:.3f} m, D_l = "
            f"{100 * truss_exact.D_longeron_m:.3f} cm, D_d = {100 * truss_exact.D_diagonal_m:.3f} cm, "
            f"m_s = {truss_exact.mass_kg:.1f} kg, margin {sizing.achieved_margin(basis, truss_exact):.3f}, "
            f"factors {exact_factors[0]:.3f} and {exact_factors[1]:.3f}; over the grid its mass "
            f"differs from the configured designs' by {min(consistent_change):+.1f} % to "
            f"{max(consistent_change):+.1f} %.",
        }
    )
    labels = {
        "element_mass_per_length_kg_per_m": (
            "sizing-input-element-mass",
            "antenna element mass",
            "0.82 kg/m (ch. 1, ch. 2)",
        ),
        "radius_m": ("sizing-input-radius", "radius R", "R = 577.35 m (sec. 2.2)"),
        "imperfection_1": (
            "sizing-input-imperfection",
            "imperfection delta",
            "delta = 10 % (sec. 2.4)",
        ),
        "wall_thickness_m": (
            "sizing-input-thickness",
            "wall thickness t",
            "t_m = 0.381 mm (sec. 2.4)",
        ),
        "wave_frequency_hz": (
            "sizing-input-frequency",
            "wave frequency f",
            "15 GHz antennas (ch. 1); Eq 2.5 leaves f symbolic",
        ),
        "diagonal_angle_deg": (
            "sizing-input-diagonal-angle",
            "diagonal angle phi",
            "phi = 30 deg (sec. 4.2 only)",
        ),
    }
    for key, (lid, label, says) in labels.items():
        ledger.append(
            {
                "id": lid,
                "topic": f"input pinned by the tables: {label}",
                "source_says": says,
                "finding": f"The tables are reproduced with {label} = {cfg[key]:g} and lose cells "
                "when it moves by "
                f"{100 * cfg['variant_relative_step_1']:g} %: the value is the one the tables were "
                "computed with.",
                "evidence": f"cells reproduced: {cells('found')} as configured, {cells(key + '-')} "
                "at -"
                f"{100 * cfg['variant_relative_step_1']:g} %, {cells(key + '+')} at "
                f"+{100 * cfg['variant_relative_step_1']:g} %"
                + (
                    f"; integer angles searched: best {angle:g} deg with {angle_cells}/{per_table} "
                    "truss cells"
                    if key == "diagonal_angle_deg"
                    else ""
                ),
            }
        )
    write_ledger(ledger, out.ledger)

    # --- stick design handed downstream
    element_mass = basis.element_mass_kg
    stick_design = stick_interface.stick_design_record(
        basis=basis,
        spin_rate_rad_s=spin,
        spin_rate_rev_per_hr=float(selection["spin_rate_rev_per_hr"]),
        segment_length_m=design_length,
        youngs_modulus_pa=cfg["youngs_modulus_pa"],
        mass_ratio_mode=mode,
        truss_load_model=load_model,
        joint_mass_fraction=cfg["joint_mass_fraction_1"],
        tube=tube,
        truss=truss,
        construction=cfg["downstream_design"],
        mass_includes_elements=cfg["downstream_mass_includes_elements"],
    )
    write_json(stick_design, out.stick_design, digits=INTERFACE_DIGITS)

    # --- tables
    write_csv(long_table(designs, basis), out.designs)
    write_csv(long_table(converged, basis), out.designs_fixed_point)
    write_csv(long_table(consistent, basis), out.designs_consistent)
    lengths = cfg["segment_lengths_m"]
    for shape, path, caption, label, hdigits in (
        (
            "tube",
            out.table_2_1,
            "Table 2-1 recomputed: thin-walled round tube stick, mass $m_s$ (kg) and diameter $H$ "
            "(m)",
            "tab:sizing-t21",
            3,
        ),
        (
            "truss",
            out.table_2_2,
            "Table 2-2 recomputed: three-longeron truss stick, mass $m_s$ (kg) and width $H_s$ (m)",
            "tab:sizing-t22",
            2,
        ),
    ):
        frame = wide_table(cfg, designs, shape)
        headers = {"rate": r"$\Omega$ (rev/hr)"}
        cells_tex = {"rate": [f"{rate:g}" for rate in frame["rate"]]}
        for length in lengths:
            headers[f"m{length:g}"] = rf"$m_s$, {length:g} m"
            headers[f"H{length:g}"] = rf"${WIDTH_TEX[shape]}$, {length:g} m"
            for column, quantity, digits in (
                (f"m{length:g}", "ms", 0),
                (f"H{length:g}", WIDTH_KEY[shape], hdigits),
            ):
                cells_tex[column] = [
                    marked_cell(value, printed.get(cell_id(shape, quantity, length, rate)), digits)
                    for value, rate in zip(frame[column], frame["rate"], strict=True)
                ]
        write_table(
            pd.DataFrame(cells_tex)[list(frame.columns)],
            path,
            caption=caption + f"; $m_r$ by {mode.replace('_', ' ')}. "
            r"$^\dagger$: does not round to the printed digit (see the ledger).",
            label=label,
            headers=headers,
            formats=dict.fromkeys(frame.columns, str),
            align="r" * len(frame.columns),
        )

    compare = section_4_2_table(
        basis, printed, (tube, tube_fp, tube_0, tube_fp), (truss, truss_fp, truss_0, truss_exact)
    )
    write_csv(compare, out.section_4_2)
    write_table(
        compare,
        out.section_4_2_tex,
        caption=f"Section 4.2 stick designs at {selection['spin_rate_rev_per_hr']:g} rev/hr, "
        f"$2L$ = {design_length:g} m: printed; computed with $m_r$ by {mode.replace('_', ' ')}; "
        "with the converged $m_r$; with $m_r = 0$; and consistent (converged $m_r$, actual rod "
        "area, diagonals loaded by the whole stick). The last rows check each design with its "
        "actual mass: displacement margin and Euler factors of a longeron bay and a diagonal.",
        label="tab:sizing-s42",
        headers={
            "shape": "stick",
            "quantity": "quantity",
            "printed": "printed",
            "configured": "computed",
            "fixed_point": "fixed point",
            "no_elements": "$m_r = 0$",
            "consistent": "consistent",
        },
        formats={
            "quantity": lambda name: QUANTITY_TEX[name],
            "configured": "{:.5g}",
            "fixed_point": "{:.5g}",
            "no_elements": "{:.5g}",
            "consistent": "{:.5g}",
        },
        align="llrrrrr",
    )

    write_csv(variants, out.variants)
    write_table(
        variants[["description", "tube_cells", "truss_cells", "matched"]],
        out.variants_tex,
        caption="Which inputs reproduce Tables 2-1 and 2-2: cells that round to the printed "
        f"digits (of {int(found.cells) // 2} per table).",
        label="tab:sizing-variants",
        headers={
            "description": "variant",
            "tube_cells": "Table 2-1",
            "truss_cells": "Table 2-2",
            "matched": "both",
        },
        formats={"tube_cells": "{:.0f}", "truss_cells": "{:.0f}", "matched": "{:.0f}"},
        align="lrrr",
    )

    write_csv(segments, out.segments)
    write_table(
        segments,
        out.segments_tex,
        caption="Stick mass against the number of segments at "
        f"{selection['spin_rate_rev_per_hr']:g} rev/hr; joints "
        f"{joint_tube:.0f} kg (tube) and {joint_truss:.1f} kg (truss) each, calibrated as "
        f"{100 * cfg['joint_mass_fraction_1']:g} \\% "
        f"of the stick mass at $2L$ = {design_length:g} m.",
        label="tab:sizing-segments",
        headers={
            "segments": "$n$",
            "segment_length_m": "2L (m)",
            "tube_kg": "tube (kg)",
            "truss_kg": "truss (kg)",
            "tube_with_joints_kg": "tube + joints",
            "truss_with_joints_kg": "truss + joints",
        },
        formats={
            "segments": "{:.0f}",
            "segment_length_m": "{:.1f}",
            "tube_kg": "{:.0f}",
            "truss_kg": "{:.0f}",
            "tube_with_joints_kg": "{:.0f}",
            "truss_with_joints_kg": "{:.0f}",
        },
    )

    # --- figures
    figure_gyration(cfg, basis, out.fig_2_2)
    figure_mass(cfg, designs, printed, "tube", out.fig_2_4)
    figure_mass(cfg, designs, printed, "truss", out.fig_2_5)
    figure_mass_ratio(cfg, designs, converged, out.fig_mass_ratio)
    figure_segments(segments, out.fig_segments)

    # --- headline and macros
    matched_cells = int(found.matched)
    headline = {
        "cells": n_cells,
        "cells_matched": matched_cells,
        "tube": {
            "H_m": tube.H_m,
            "mass_kg": tube.mass_kg,
            "fixed_point_mass_kg": tube_fp.mass_kg,
        },
        "truss": {
            "H_m": truss.H_m,
            "bays": truss.bays,
            "mass_kg": truss.mass_kg,
            "fixed_point_mass_kg": truss_fp.mass_kg,
        },
        "stick_mass_kg": stick_design["stick_mass_kg"],
        "least_mass_segments_tube": int(best_tube.segments),
        "least_mass_segments_truss": int(best_truss.segments),
    }
    write_json(headline, out.headline)
    macros = {
        "Cells": n_cells,
        "CellsMatched": matched_cells,
        "CellsTableOneMatched": int(found.tube_cells),
        "CellsTableTwoMatched": int(found.truss_cells),
        "CellsUnrounded": int(by_name.loc["specific-stiffness-unrounded"].matched),
        "CellsPrintedRatio": int(by_name.loc["specific-stiffness-as-printed"].matched),
        "SpecificStiffnessUsed": sci(basis.specific_stiffness_m2_per_s2, 4),
        "SpecificStiffnessExact": sci(unrounded_ratio, 5),
        "AllowedErrorCm": basis.allowed_error_m * 100,
        "SpinRate": float(selection["spin_rate_rev_per_hr"]),
        "SegmentLength": design_length,
        "Segments": segments_n,
        "TubeH": round(tube.H_m, 3),
        "TubeMass": num(tube.mass_kg, "{:.0f}"),
        "TubeMassFixed": num(tube_fp.mass_kg, "{:.0f}"),
        "TubeMassRatio": tube.mass_ratio,
        "TubeMargin": num(sizing.achieved_margin(basis, tube), "{:.4f}"),
        "TrussH": round(truss.H_m, 3),
        "TrussHRequired": round(truss.H_required_m, 3),
        "TrussBays": truss.bays,
        "TrussBaysFixed": truss_fp.bays,
        "TrussDl": round(100 * truss.D_longeron_m, 4),
        "TrussDd": round(100 * truss.D_diagonal_m, 4),
        "TrussMass": num(truss.mass_kg, "{:.0f}"),
        "TrussMassFixed": num(truss_fp.mass_kg, "{:.0f}"),
        "TrussMassRatio": truss.mass_ratio,
        "TrussMassRatioFixed": truss_fp.mass_ratio,
        "TrussMargin": sizing.achieved_margin(basis, truss),
        "TrussMarginFixed": sizing.achieved_margin(basis, truss_fp),
        "TrussMassChange": num(100 * (truss_fp.mass_kg / truss.mass_kg - 1), "{:.1f}"),
        "TubeMassChange": num(100 * (tube_fp.mass_kg / tube.mass_kg - 1), "{:.2f}"),
        "TubeChangeMin": num(min(tube_change), "{:.1f}"),
        "TubeChangeMax": num(max(tube_change), "{:.3f}"),
        "TrussChangeMin": num(min(truss_change), "{:.1f}"),
        "TrussChangeMax": num(max(truss_change), "{:.1f}"),
        "AngleFound": angle,
        "NominalH": nominal_sel.H_m,
        "NominalHMin": nominal_min.H_m,
        "NominalHDouble": nominal_double.H_m,
        "NominalRate": rate_for_target_rev_hr,
        "StickMass": num(stick_design["stick_mass_kg"], "{:.0f}"),
        "ElementMass": num(element_mass, "{:.0f}"),
        "JointTube": joint_tube,
        "JointTruss": joint_truss,
        "BestSegmentsTube": int(best_tube.segments),
        "BestSegmentsTruss": int(best_truss.segments),
        "BestLengthTube": best_tube.segment_length_m,
        "BestLengthTruss": best_truss.segment_length_m,
        "FinestSegments": int(finest.segments),
        "FinestTubeMass": num(finest.tube_kg, "{:.0f}"),
        "BoundaryCells": len(boundary_cells),
        "ThicknessIError": num(thickness_error, "{:.2f}"),
        "MinimumRate": cfg["minimum_spin_rate_rev_per_hr"],
        "TubeHMin": tube_min.H_m,
        "ImperfectionPct": 100 * basis.imperfection,
        "ThicknessMm": 1000 * basis.wall_thickness_m,
        "ElementMassPerLength": basis.element_mass_per_length_kg_per_m,
        "Radius": num(basis.radius_m, "{:.2f}"),
        "FrequencyGHz": cfg["wave_frequency_hz"] / 1e9,
        "LoadMargin": basis.load_margin,
        "BucklingFactor": basis.buckling_safety_factor,
        "Phi": phi,
        "StickLength": basis.stick_length_m,
        "JointFractionPct": 100 * cfg["joint_mass_fraction_1"],
        "VariantStepPct": 100 * cfg["variant_relative_step_1"],
        "PrintedRatio": number_tex(f"{printed['s22_specific_stiffness']}"),
        "CellsFixedPoint": int(by_name.loc["mass-ratio-fixed_point"].matched)
        if mode != "fixed_point"
        else matched_cells,
        "CellsNone": int(by_name.loc["mass-ratio-none"].matched)
        if mode != "none"
        else matched_cells,
        "CellsBaysNearest": int(by_name.loc["bays-nearest"].truss_cells),
        "CellsBaysCeil": int(by_name.loc["bays-ceil"].truss_cells),
        "CellsPerTable": per_table,
        "TrussDdOverDl": truss.D_diagonal_m / truss.D_longeron_m,
        "TubeMarginFixed": num(sizing.achieved_margin(basis, tube_fp), "{:.4f}"),
        "TrussHFixed": truss_fp.H_m,
        "ModeName": mode.replace("_", " "),
        "DiagonalFactor": sizing.achieved_buckling_factors(basis, truss)[1],
        "LongeronFactor": sizing.achieved_buckling_factors(basis, truss)[0],
        "DiagonalFactorFixed": sizing.achieved_buckling_factors(basis, truss_fp)[1],
        "DiagonalFactorMin": min(diagonal_factors),
        "DiagonalFactorMax": max(diagonal_factors),
        "ExactMass": num(truss_exact.mass_kg, "{:.0f}"),
        "ExactBays": truss_exact.bays,
        "ExactH": truss_exact.H_m,
        "ExactDl": truss_exact.D_longeron_m * 100,
        "ExactDd": truss_exact.D_diagonal_m * 100,
        "ExactMargin": sizing.achieved_margin(basis, truss_exact),
        "ExactChange": num(100 * (truss_exact.mass_kg / truss.mass_kg - 1), "{:.1f}"),
        "ConsistentChangeMin": num(min(consistent_change), "{:.1f}"),
        "ConsistentChangeMax": num(max(consistent_change), "{:.1f}"),
    }
    macros["NominalNearest"] = number_tex(f"{nominal_nearest['H_m']:.1f}")
    macros["RoundingBestCells"] = str(max(m for m, _ in rounding_matched.values()))
    macros["RoundingCells"] = str(max(n for _, n in rounding_matched.values()))
    write_macros(out.macros, "Sizing", macros)


if __name__ == "__main__":
    with figures.batch():  # the figures are written side by side at the end
        main(snakemake)  # noqa: F821  (injected by Snakemake)
