"""Vibration stage: member frequencies, the thesis's FE models, the structure as designed (seed 000
ch. 5)."""

import math
from dataclasses import replace
from functools import partial

import numpy as np
import pandas as pd

from lss import femodal as fe
from lss import vibration as vib
from lss.loads import CROSS, DIAGONAL, STICK
from lss.units import to_si
from pipeline import figures, io, latex, parallel, scoring, unit_factors
from studies import vibration_design

# factors that earlier jobs found: pint is imported only for a unit pair none has met
unit_factors.install()

TENSION = vib.TENSION
TYPES = (STICK, CROSS, DIAGONAL, TENSION)
LABEL = {
    STICK: "antenna stick segment",
    CROSS: "tension-compression cross member",
    DIAGONAL: "diagonal member",
    TENSION: "tension-only member",
}
NARROW = r"\footnotesize\setlength{\tabcolsep}{3pt}"  # wide tables: smaller type, tighter columns
SHORT = {STICK: "stick", CROSS: "cross", DIAGONAL: "diagonal", TENSION: "cord"}
ORDINAL = {1: "first", 2: "second", 3: "third", 4: "fourth", 5: "fifth", 6: "sixth"}


def table_props(cfg, table):
    return {
        k: (cfg[f"table_{table}_{k}_area_m2"], cfg[f"table_{table}_{k}_inertia_m4"])
        for k in (STICK, CROSS, DIAGONAL)
    }


def sections_of(cfg, table):
    return vib.thesis_sections(
        table_props(cfg, table),
        cfg["youngs_modulus_pa"],
        cfg["density_kg_per_m3"],
        cfg["poissons_ratio_1"],
        cfg["shear_area_ratio_1"],
    )


# A scored finite-element frequency is written at the digits of its precision on any machine
# (lss.vibration.FREQUENCY_PRECISION, itself about 100 times the spread measured across OpenBLAS
# kernels), so that round-off seldom straddles its last digit, and three digits beyond the five
# the thesis prints, so that rounding it twice seldom changes a verdict.
FE_SCORED_DIGITS = round(-math.log10(vib.FREQUENCY_PRECISION))
# A relative difference of two frequencies, likewise, on a grid 100 times their precision.
FREQUENCY_DIFFERENCE_GRID = 100 * vib.FREQUENCY_PRECISION


def fe_scored(frequency_hz):
    """A finite-element frequency as the scorecard gets it (:data:`FE_SCORED_DIGITS`)."""
    return io.rounded(float(frequency_hz), FE_SCORED_DIGITS)


def frequency_percent(relative):
    """A relative difference of frequencies in percent, on :data:`FREQUENCY_DIFFERENCE_GRID`."""
    return io.resolve(100 * relative, 100 * FREQUENCY_DIFFERENCE_GRID)


def same_frequencies(relative):
    """How closely two models' frequencies agree, without printing their round-off."""
    if abs(relative) <= vib.FREQUENCY_PRECISION:
        return f"agree to the frequencies' precision, {vib.FREQUENCY_PRECISION:.0e} relative"
    return f"agree within {100 * abs(relative):.1e} %"


def rel(a, b):
    return (a - b) / abs(b)


def main(sm):
    cfg = sm.params.cfg
    out = sm.output
    pub_frame = scoring.read_published(sm.input.published).set_index("id")
    printed = pub_frame["published"]

    def pub(i):
        return float(scoring.printed_decimal(printed[i]))

    members_file = io.read_json(sm.input.members)
    members = members_file["members"]
    stick_design = io.read_json(sm.input.stick)
    n_h = int(cfg["harmonics_1"])
    rep, ledger, macros = [], [], {}

    # ------------------------------------------------------------------ Table 5-1 (Eqs 5.1-5.4)
    span = float(stick_design["segment_length_m"])
    st, cr, dg, cd = (members[k] for k in TYPES)
    tension_n = float(cr["spin_tension_n"])
    f51 = {
        STICK: vib.beam_frequencies_hz(
            st["E_pa"] * st["I_m4"], st["mass_per_length_kg_per_m"], span, n_h
        ),
        CROSS: vib.beam_frequencies_hz(
            cr["E_pa"] * cr["I_m4"], cr["mass_per_length_kg_per_m"], cr["length_m"], n_h
        ),
        DIAGONAL: vib.beam_frequencies_hz(
            dg["E_pa"] * dg["I_m4"], dg["mass_per_length_kg_per_m"], dg["length_m"], n_h
        ),
        TENSION: vib.string_frequencies_hz(
            tension_n, cfg["thesis_cord_mass_kg"] / cd["length_m"], cd["length_m"], n_h
        ),
    }
    designed_cord = vib.string_frequencies_hz(
        float(cd["spin_tension_n"]), cd["mass_per_length_kg_per_m"], cd["length_m"], n_h
    )
    cross_string = vib.string_frequencies_hz(
        tension_n, cr["mass_per_length_kg_per_m"], cr["length_m"], n_h
    )
    cross_tensioned = vib.tensioned_beam_frequencies_hz(
        cr["E_pa"] * cr["I_m4"], tension_n, cr["mass_per_length_kg_per_m"], cr["length_m"], n_h
    )
    rows51 = []
    for r in range(1, n_h + 1):
        row = {"harmonic": r}
        for k in TYPES:
            row[f"{k}_hz"] = float(f51[k][r - 1])
            key = f"t51_{k}_f{r}"
            row[f"{k}_thesis_hz"] = pub(key) if key in printed.index else float("nan")
            if key in printed.index:
                rep.append({"id": key, "reproduced": row[f"{k}_hz"], "note": "Eq 5.1 / 5.3"})
        row["cord_designed_hz"] = float(designed_cord[r - 1])
        row["cross_string_hz"] = float(cross_string[r - 1])
        row["cross_tensioned_hz"] = float(cross_tensioned[r - 1])
        rows51.append(row)
    t51 = pd.DataFrame(rows51)
    io.write_csv(t51, out.table_5_1_csv)
    cols51 = ["harmonic"]
    heads51 = {"harmonic": "$r$"}
    for k, short in ((STICK, "stick"), (CROSS, "cross"), (DIAGONAL, "diagonal"), (TENSION, "cord")):
        cols51 += [f"{k}_thesis_hz", f"{k}_hz"]
        heads51[f"{k}_thesis_hz"] = f"{short}, thesis"
        heads51[f"{k}_hz"] = f"{short}, ours"
    latex.write_table(
        t51,
        out.table_5_1_tex,
        columns=cols51,
        headers=heads51,
        formats={c: "{:.5g}" for c in cols51[1:]} | {"harmonic": "{:.0f}"},
        caption="Lateral frequencies (Hz) of the members by conventional analysis (Table 5-1): "
        "the thesis against this run's members (Eqs 5.1 and 5.3).",
        label="tab:vibration-t51",
        size=NARROW,
    )
    rep.append({"id": "s51_spin_tension", "reproduced": tension_n, "note": "members.json"})
    rep.append(
        {
            "id": "s51_cross_string_f1",
            "reproduced": float(cross_string[0]),
            "note": "Eq 5.3 with the truss mass per length",
        }
    )

    # Which mass and tension assumptions reproduce each column.
    def beam_f1(rec, length, mpl):
        return float(vib.beam_frequencies_hz(rec["E_pa"] * rec["I_m4"], mpl, length, 1)[0])

    stick_struct = st["structural_mass_per_length_kg_per_m"]
    longeron_mpl = {k: cfg["density_kg_per_m3"] * members[k]["A_m2"] for k in (CROSS, DIAGONAL)}
    assumptions = [
        (STICK, "tube + antenna elements", st["mass_per_length_kg_per_m"]),
        (STICK, "tube only", stick_struct),
        (CROSS, "whole truss", cr["mass_per_length_kg_per_m"]),
        (CROSS, "longerons only", longeron_mpl[CROSS]),
        (DIAGONAL, "whole truss", dg["mass_per_length_kg_per_m"]),
        (DIAGONAL, "longerons only", longeron_mpl[DIAGONAL]),
    ]
    arows = []
    for k, what, mpl in assumptions:
        length = span if k == STICK else members[k]["length_m"]
        f1 = beam_f1(members[k], length, mpl)
        arows.append(
            {
                "member": SHORT[k],
                "assumption": what,
                "mass_per_length_kg_per_m": mpl,
                "tension_n": float("nan"),
                "f1_hz": f1,
                "thesis_f1_hz": pub(f"t51_{k}_f1"),
                "error_percent": 100 * rel(f1, pub(f"t51_{k}_f1")),
                "key": f"t51_{k}_f1",
            }
        )
    for what, mpl, t in (
        (
            "thesis's cord mass",
            cfg["thesis_cord_mass_kg"] / cd["length_m"],
            tension_n,
        ),
        ("cord as designed", cd["mass_per_length_kg_per_m"], tension_n),
    ):
        f1 = float(vib.string_frequencies_hz(t, mpl, cd["length_m"], 1)[0])
        arows.append(
            {
                "member": SHORT[TENSION],
                "assumption": what,
                "mass_per_length_kg_per_m": mpl,
                "tension_n": t,
                "f1_hz": f1,
                "thesis_f1_hz": pub("t51_tension_f1"),
                "error_percent": 100 * rel(f1, pub("t51_tension_f1")),
                "key": "t51_tension_f1",
            }
        )
    arows.append(
        {
            "member": "cross, string",
            "assumption": "truss mass, spin tension",
            "mass_per_length_kg_per_m": cr["mass_per_length_kg_per_m"],
            "tension_n": tension_n,
            "f1_hz": float(cross_string[0]),
            "thesis_f1_hz": pub("s51_cross_string_f1"),
            "error_percent": 100 * rel(float(cross_string[0]), pub("s51_cross_string_f1")),
            "key": "s51_cross_string_f1",
        }
    )
    arows.append(
        {
            "member": "cross, tensioned",
            "assumption": "EI and spin tension",
            "mass_per_length_kg_per_m": cr["mass_per_length_kg_per_m"],
            "tension_n": tension_n,
            "f1_hz": float(cross_tensioned[0]),
            "thesis_f1_hz": pub("s51_cross_string_f1"),
            "error_percent": 100 * rel(float(cross_tensioned[0]), pub("s51_cross_string_f1")),
            "key": "s51_cross_string_f1",
        }
    )

    def reproduces(f, key):
        tol = pub_frame.loc[key, "tolerance"]
        within = bool(tol) and abs(rel(f, pub(key))) <= float(tol)
        return scoring.rounds_to_printed(f, printed[key]) or within

    for row in arows:
        row["reproduces"] = reproduces(row["f1_hz"], row.pop("key"))
    assume = pd.DataFrame(arows)
    io.write_csv(assume, out.assumptions_csv)
    latex.write_table(
        assume,
        out.assumptions_tex,
        columns=[
            "member",
            "assumption",
            "mass_per_length_kg_per_m",
            "tension_n",
            "f1_hz",
            "thesis_f1_hz",
            "error_percent",
            "reproduces",
        ],
        headers={
            "reproduces": "reproduces",
            "member": "member",
            "assumption": "mass taken",
            "mass_per_length_kg_per_m": "$m$ (kg/m)",
            "tension_n": "$T$ (N)",
            "f1_hz": "$f_1$ (Hz)",
            "thesis_f1_hz": "thesis (Hz)",
            "error_percent": "error (\\%)",
        },
        formats={
            "mass_per_length_kg_per_m": "{:.5g}",
            "tension_n": "{:.5g}",
            "f1_hz": "{:.5g}",
            "thesis_f1_hz": "{:.5g}",
            "error_percent": "{:.3f}",
        },
        caption="Which mass and tension assumptions reproduce each column of Table 5-1 "
        "(first harmonic).",
        label="tab:vibration-assumptions",
        size=NARROW,
    )

    # ------------------------------------------------------------------ the 25-element tube test
    tube = fe.Section.from_material(
        cfg["youngs_modulus_pa"],
        cfg["density_kg_per_m3"],
        cfg["poissons_ratio_1"],
        cfg["tube_test_area_m2"],
        cfg["tube_test_inertia_m4"],
        cfg["shear_area_ratio_1"],
    )
    tl = cfg["tube_test_length_m"]
    n_el = int(cfg["tube_test_elements_1"])
    tube_eb = float(
        vib.beam_frequencies_hz(tube.bending_stiffness_n_m2, tube.mass_per_length_kg_per_m, tl, 1)[
            0
        ]
    )
    tube_tim = float(vib.timoshenko_frequencies_hz(tube, tl, 1)[0])
    tube_fe = {
        (theory, mass): float(vib.simply_supported_beam_fe(tube, tl, n_el, theory, mass)[0])
        for theory in fe.THEORIES
        for mass in fe.MASS_KINDS
    }
    tube_fe_used = tube_fe[(cfg["model_theory"], cfg["model_mass"])]
    tube_rows = [
        {"method": "Eq 5.1 (Euler-Bernoulli)", "f1_hz": tube_eb},
        {"method": "exact Timoshenko beam", "f1_hz": tube_tim},
    ] + [
        {
            "method": f"{n_el} elements, {t.replace('_', '-')}, {m.replace('_', ' ')} mass",
            "f1_hz": f,
        }
        for (t, m), f in tube_fe.items()
    ]
    io.write_csv(pd.DataFrame(tube_rows), out.tube_csv)
    tube_digits = int(cfg["tube_test_quoted_decimals_1"])
    stick52 = sections_of(cfg, "5_2")[STICK]
    stick52_w1 = float(
        vib.beam_frequencies_hz(
            stick52.bending_stiffness_n_m2,
            stick52.mass_per_length_kg_per_m,
            cfg["thesis_stick_span_m"],
            1,
        )[0]
    )
    # The thesis's conventional value of this tube is its Table 5-2 stick by Eq 5.1 (printed
    # there as the calculated omega_1), quoted in the text with the digits cut.
    tube_conventional = vib.cut_to_decimals(stick52_w1, tube_digits)
    rep.append(
        {
            "id": "s52_tube_conventional",
            "reproduced": tube_conventional,
            "ledger": "vibration-tube-conventional",
            # what it predicts: the thesis's procedure (cut digits) gives the printed digits
            "prediction": "digits:0.5",
            "note": f"Eq 5.1, Table 5-2 stick over {cfg['thesis_stick_span_m']:g} m, cut to "
            f"{tube_digits} decimals",
        }
    )
    rep.append(
        {
            "id": "s52_tube_fe",
            "reproduced": fe_scored(tube_fe_used),
            "note": f"{n_el} elements, {cfg['model_theory']}, {cfg['model_mass']} mass",
        }
    )
    quoted = printed["s52_tube_conventional"]
    ledger.append(
        {
            "id": "vibration-tube-conventional",
            "topic": f"conventional fundamental of the {tl:g} m test tube (sec. 5.2)",
            "source_says": f"conventional analysis predicts {quoted} Hz and the finite-element "
            "model an identical value",
            "finding": "The quoted figure is the thesis's own conventional value of this tube, "
            f"Eq 5.1 with its Table 5-2 stick over {cfg['thesis_stick_span_m']:g} m "
            f"({stick52_w1:.5f} Hz, Table 5-2's calculated omega_1), cut to {tube_digits} "
            f"decimals ({tube_conventional:.{tube_digits}f} Hz) where rounding gives "
            f"{round(stick52_w1, tube_digits):.{tube_digits}f} Hz: cutting moves it by "
            f"{100 * rel(tube_conventional, stick52_w1):+.3f} %. Eq 5.1 with the text's rounded "
            f"area gives {tube_eb:.5f} Hz ({100 * rel(tube_eb, pub('s52_tube_conventional')):+.3f}"
            " % from the quoted value). The exact Timoshenko beam "
            + (
                "rounds to the quoted value too"
                if scoring.rounds_to_printed(tube_tim, quoted)
                else "does not round to the quoted value"
            )
            + f" ({tube_tim:.5f} Hz), as the Timoshenko finite-element model does "
            f"({tube_fe[('timoshenko', 'consistent')]:.5f} Hz): the 'identical value' of the "
            "finite-element run.",
            "evidence": f"Eq 5.1 (text's area): {tube_eb:.5f} Hz; exact Timoshenko: "
            f"{tube_tim:.5f} Hz; Table 5-2 stick by Eq 5.1: {stick52_w1:.5f} Hz, cut "
            f"{tube_conventional:.{tube_digits}f} Hz; "
            + "; ".join(f"FE {t}/{m}: {f:.5f} Hz" for (t, m), f in tube_fe.items()),
        }
    )

    # ------------------------------------------------------------------ Tables 5-2 and 5-4
    s_t = cfg["thesis_half_stick_length_m"]
    r_t = cfg["thesis_circumradius_m"]
    lengths_t = vib.thesis_member_lengths(s_t, r_t)
    lengths_t[STICK] = cfg["thesis_stick_span_m"]
    designed_props = {
        STICK: (st["A_m2"], st["I_m4"]),
        CROSS: (cr["A_m2"], cr["I_m4"]),
        DIAGONAL: (dg["A_m2"], dg["I_m4"]),
    }
    # The thesis's own chapter 2 and 4 designs, as printed (sec. 4.2's tube; secs 4.4.2-4.4.3's
    # truss columns), and the areas and inertias a beam element could take from them.
    printed_members = scoring.read_published(sm.input.published_members).set_index("id")
    printed_sizing = scoring.read_published(sm.input.published_sizing).set_index("id")

    def printed_si(frame, key, unit):
        row = frame.loc[key]
        return to_si(float(scoring.printed_decimal(row["published"])), row["unit"], unit)

    tube_props = vib.thin_tube_properties(
        printed_si(printed_sizing, "s42_tube_H", "m"), sm.params.wall_m
    )
    candidates = {
        STICK: (
            {"thin tube of sec. 4.2 (pi H t)": tube_props[0]},
            {"thin tube of sec. 4.2 (A H^2 / 8)": tube_props[1]},
        )
    }
    for k, sec_id in ((CROSS, "s442"), (DIAGONAL, "s443")):
        column = vib.TrussColumn(
            longeron_radius_m=printed_si(printed_members, f"{sec_id}_rl_{k}", "m"),
            spacing_m=printed_si(printed_members, f"{sec_id}_H_{k}", "m"),
            diagonal_radius_m=printed_si(printed_members, f"{sec_id}_rd_{k}", "m"),
            bays=float(
                scoring.printed_decimal(printed_members.loc[f"{sec_id}_bays_{k}", "published"])
            ),
            phi_deg=printed_si(printed_members, f"{sec_id}_phi_{k}", "deg"),
            length_m=printed_si(printed_members, f"{sec_id}_length_{k}", "m"),
            mass_kg=printed_si(printed_members, f"{sec_id}_mass_{k}", "kg"),
        )
        candidates[k] = vib.truss_section_candidates(
            column, cfg["density_kg_per_m3"], sm.params.joint_mass_fraction
        )
    prop_rows = []
    prop_mismatch = []
    prop_search = []
    for table in ("5_2", "5_4"):
        secs = sections_of(cfg, table)
        for k in (STICK, CROSS, DIAGONAL):
            sec = secs[k]
            w1 = float(
                vib.beam_frequencies_hz(
                    sec.bending_stiffness_n_m2, sec.mass_per_length_kg_per_m, lengths_t[k], 1
                )[0]
            )
            tid = f"t{table.replace('_', '')}_{k}"
            rep.append({"id": f"{tid}_w1", "reproduced": w1, "note": "Eq 5.1, rho A"})
            for q, found in zip(("area", "inertia"), candidates[k], strict=True):
                key = f"{tid}_{q}"
                hits = [n for n, v in found.items() if scoring.rounds_to_printed(v, printed[key])]
                # The first candidate that gives the printed value; else the source's own
                # formula (the first), and the row is explained by the search.
                name = hits[0] if hits else next(iter(found))
                if not hits:
                    prop_mismatch.append(key)
                closest = min(found, key=lambda n: abs(rel(found[n], pub(key))))
                prop_search.append(
                    f"{key} printed {printed[key]}: "
                    + ", ".join(
                        f"{n} {v:.4g} ({100 * rel(v, pub(key)):+.2f} %)" for n, v in found.items()
                    )
                    + f"; closest: {closest}"
                )
                # Explained only while the printed value lies among the candidates' values.
                bracketed = min(found.values()) <= pub(key) <= max(found.values())
                rep.append(
                    {
                        "id": key,
                        "reproduced": found[name],
                        "ledger": "" if hits or not bracketed else "vibration-element-properties",
                        # what it predicts: the value stays among the candidates' values
                        "prediction": ""
                        if hits or not bracketed
                        else scoring.span_prediction(pub(key), found.values()),
                        "note": f"the thesis's printed chapter 4 design: {name}",
                    }
                )
            prop_rows.append(
                {
                    "table": table.replace("_", "-"),
                    "member": k,
                    "area_m2": sec.area_m2,
                    "designed_area_m2": designed_props[k][0],
                    "inertia_m4": sec.inertia_m4,
                    "designed_inertia_m4": designed_props[k][1],
                    "mass_per_length_kg_per_m": sec.mass_per_length_kg_per_m,
                    "designed_mass_per_length_kg_per_m": members[k]["mass_per_length_kg_per_m"],
                    "w1_hz": w1,
                }
            )
    props_df = pd.DataFrame(prop_rows)
    io.write_csv(props_df, out.properties_csv)
    latex.write_table(
        props_df,
        out.properties_tex,
        columns=[
            "table",
            "member",
            "area_m2",
            "designed_area_m2",
            "inertia_m4",
            "designed_inertia_m4",
            "mass_per_length_kg_per_m",
            "designed_mass_per_length_kg_per_m",
            "w1_hz",
        ],
        headers={
            "table": "table",
            "member": "member",
            "area_m2": "$A$ (m$^2$)",
            "designed_area_m2": "ours",
            "inertia_m4": "$I$ (m$^4$)",
            "designed_inertia_m4": "ours",
            "mass_per_length_kg_per_m": "$\\rho A$ (kg/m)",
            "designed_mass_per_length_kg_per_m": "ours $m$",
            "w1_hz": "$f_1$ (Hz)",
        },
        formats={
            "area_m2": "{:.4g}",
            "designed_area_m2": "{:.4g}",
            "inertia_m4": "{:.4g}",
            "designed_inertia_m4": "{:.4g}",
            "mass_per_length_kg_per_m": "{:.4g}",
            "designed_mass_per_length_kg_per_m": "{:.4g}",
            "w1_hz": "{:.5g}",
        },
        caption="Element properties of the thesis's finite-element runs (Tables 5-2 and 5-4) "
        "against this run's designed members; $f_1$ by Eq 5.1 from the table's properties "
        "with $m = \\rho A$ (the tables' 'calculated $\\omega_1$').",
        label="tab:vibration-properties",
        size=NARROW,
    )
    diffs = []
    for r in prop_rows:
        diffs.append(
            f"{r['table']} {r['member']}: A {r['area_m2']:.4g} vs designed "
            f"{r['designed_area_m2']:.4g} ({100 * rel(r['designed_area_m2'], r['area_m2']):+.2f}"
            f" %), I {r['inertia_m4']:.4g} vs {r['designed_inertia_m4']:.4g} "
            f"({100 * rel(r['designed_inertia_m4'], r['inertia_m4']):+.2f} %)"
        )
    ledger.append(
        {
            "id": "vibration-element-properties",
            "topic": "element properties of the FE runs (Tables 5-2, 5-4) against chapter 4",
            "source_says": "the properties of the elements differ slightly from those "
            "calculated in Chapter 4 (sec. 5.2.1); the two tables also differ from each other",
            "finding": "The sticks' properties follow from the thesis's printed tube (sec. 4.2's "
            "diameter, the 0.381 mm wall) by the thin-wall formulas, and are scored so. "
            + (
                f"The {len(prop_mismatch)} cross and diagonal entries "
                + "("
                + ", ".join(prop_mismatch)
                + ") "
                "follow from no rollup of the printed truss columns of secs 4.4.2 and 4.4.3 "
                "(longerons alone as Eq 4.4 takes them, with the diagonals smeared along the "
                "column, the area of the printed mass with or without joints; the inertias "
                "likewise), though each lies between those candidates: they are inputs the "
                "thesis chose among the ways of counting the truss's material, as it says. The "
                "rows carry Eq 4.4's longeron values, and are explained only while the printed "
                "value lies inside the candidates' range. "
                if prop_mismatch
                else ""
            )
            + "The FE models here take the tables' values (to reproduce Tables 5-3 and 5-5); "
            "the designed structure is analysed separately, with this run's designed members, "
            "which differ from the tables by the percentages below. The tables also take "
            "m = rho A, which leaves out the truss diagonals, the joints and the antenna "
            "elements.",
            "evidence": "Candidates: "
            + "; ".join(prop_search)
            + ". This run's design against the tables: "
            + "; ".join(diffs),
        }
    )

    # ------------------------------------------------------------------ the 27-DOF model
    joints_pinned = cfg["model_joints"] == "pinned"
    thesis_mass = cfg["thesis_single_element_mass"]
    sec52 = sections_of(cfg, "5_2")

    def model27(single_element_mass):
        return vib.nine_joint_model(
            s_t,
            r_t,
            sec52,
            pinned=joints_pinned,
            theory=cfg["model_theory"],
            mass=cfg["model_mass"],
            single_element_mass=single_element_mass,
        )

    # The thesis's procedure (its single-element members with their mass) reproduces Table 5-3;
    # the configured mass, condensed, is the mechanically consistent model it is measured against.
    m27 = model27(thesis_mass)
    modes27 = vib.solve(m27, "27-DOF model")
    f27 = modes27.frequencies_hz
    f27_consistent = vib.solve(model27(""), "27-DOF model, configured mass").frequencies_hz
    thesis53 = np.array([pub(f"t53_mode{n:02d}") for n in range(7, 28)])
    variants = []
    for joints in ("pinned", "rigid"):
        for mass in fe.MASS_KINDS:
            for theory in fe.THEORIES:
                mv = vib.nine_joint_model(
                    s_t, r_t, sec52, pinned=joints == "pinned", theory=theory, mass=mass
                )
                fv = vib.solve(mv, f"27-DOF variant {joints}/{mass}/{theory}").frequencies_hz
                err = np.log(fv[6:27] / thesis53)
                variants.append(
                    {
                        "joints": joints,
                        "mass": mass.replace("_", " "),
                        "theory": theory.replace("_", "-"),
                        "dof": mv.dof,
                        "mode7_hz": fv[6],
                        "mode8_hz": fv[7],
                        "mode22_hz": fv[21],
                        "rms_low_percent": 100 * float(np.sqrt(np.mean(err[:15] ** 2))),
                        "max_low_percent": 100 * float(np.max(np.abs(err[:15]))),
                        "rms_high_percent": 100 * float(np.sqrt(np.mean(err[15:] ** 2))),
                        "used": joints == cfg["model_joints"]
                        and mass == thesis_mass
                        and theory == cfg["model_theory"],
                    }
                )
    var_df = pd.DataFrame(variants)
    io.write_csv(var_df, out.variants_csv)
    latex.write_table(
        var_df,
        out.variants_tex,
        columns=[
            "joints",
            "mass",
            "theory",
            "mode7_hz",
            "mode8_hz",
            "mode22_hz",
            "rms_low_percent",
            "max_low_percent",
            "rms_high_percent",
        ],
        headers={
            "joints": "joints",
            "mass": "mass matrix",
            "theory": "beam",
            "mode7_hz": "mode 7",
            "mode8_hz": "mode 8",
            "mode22_hz": "mode 22",
            "rms_low_percent": "rms 7--21",
            "max_low_percent": "max 7--21",
            "rms_high_percent": "rms 22--27",
        },
        formats={
            "mode7_hz": "{:.5f}",
            "mode8_hz": "{:.5f}",
            "mode22_hz": "{:.4f}",
            "rms_low_percent": "{:.2f}",
            "max_low_percent": "{:.2f}",
            "rms_high_percent": "{:.2f}",
        },
        caption="The 27-DOF model (Table 5-2 properties) in every variant of joint, mass matrix "
        "and beam theory, against Table 5-3 (thesis: mode 7 "
        f"{printed['t53_mode07']} Hz, mode 8 {printed['t53_mode08']} Hz, mode 22 "
        f"{printed['t53_mode22']} Hz); rms and largest errors (logarithmic, per cent) over "
        "the structural modes 7--21 and the stick modes 22--27.",
        label="tab:vibration-variants",
        size=NARROW,
    )
    best = var_df.sort_values("rms_low_percent", kind="stable").iloc[0]
    same_joints = var_df[var_df.joints == cfg["model_joints"]]
    cons_high = float(same_joints[same_joints["mass"] == "consistent"].rms_high_percent.min())
    lump_high = float(same_joints[same_joints["mass"] == "lumped"].rms_high_percent.min())
    high_by_joints = {
        j: float(
            var_df[(var_df.joints == j) & (var_df["mass"] == "consistent")].rms_high_percent.min()
        )
        for j in ("pinned", "rigid")
    }
    used = var_df[var_df.used].iloc[0]
    rows53 = []
    for n in range(7, 28):
        ours = float(f27[n - 1])
        rows53.append(
            {
                "mode": n,
                "thesis_hz": pub(f"t53_mode{n:02d}"),
                "ours_hz": ours,
                "error_percent": frequency_percent(rel(ours, pub(f"t53_mode{n:02d}"))),
                "consistent_hz": float(f27_consistent[n - 1]),
                "thesis_mass_shift_percent": frequency_percent(
                    rel(ours, float(f27_consistent[n - 1]))
                ),
            }
        )
    t53 = pd.DataFrame(rows53)
    high = t53[t53["mode"] >= 22]
    low = t53[t53["mode"] < 22]
    for r in rows53:
        key = f"t53_mode{r['mode']:02d}"
        rep.append(
            {
                "id": key,
                "reproduced": fe_scored(r["ours_hz"]),
                "ledger": "vibration-structural-modes",
                # what it predicts: this mass reproduces the printed digits
                "prediction": "digits:0.5",
                "note": f"{cfg['model_joints']} joints, {thesis_mass.replace('_', ' ')} mass "
                f"(the thesis's single-element members), {cfg['model_theory']}",
            }
        )
    io.write_csv(t53, out.table_5_3_csv)
    rigid_count = vib.rigid_body_count(modes27)
    rep.append({"id": "s521_dof", "reproduced": m27.dof, "note": "3 translations x 9 joints"})
    elastic_min = float(f27[6])

    # ------------------------------------------------------------------ the 162-DOF model
    sec54 = sections_of(cfg, "5_4")
    share = cfg["structural_share_1"]
    gap = cfg["harmonic_gap_1"]

    def refined(
        divisions, translations_only=True, label="refined model", count=None, thesis=True, mass=None
    ):
        """The refined model: with ``thesis``, its single-element members (the sticks) take the
        thesis's mass, as Table 5-5 needs; the subdivided members take ``mass`` (configured)."""
        m = vib.nine_joint_model(
            s_t,
            r_t,
            sec54,
            divisions={CROSS: divisions, DIAGONAL: divisions},
            pinned=joints_pinned,
            theory=cfg["model_theory"],
            mass=mass or cfg["model_mass"],
            translations_only=translations_only,
            single_element_mass=thesis_mass if thesis else "",
        )
        modes = vib.solve(m, label, count)
        return m, modes, vib.classify(m, modes, share)

    d_ref = int(cfg["refined_divisions_1"])
    m162, modes162, info162 = refined(d_ref, label=f"{d_ref}-element refined model")
    d_st = int(cfg["stated_divisions_1"])
    m_st, _modes_st, info_st = refined(
        d_st, label=f"{d_st}-element refined model", count=cfg["solved_modes_1"]
    )
    f162 = modes162.frequencies_hz
    # The stated elements reduced to the refined model's master nodes (Guyan): the same DOF?
    reduced_every = d_st // d_ref if d_st % d_ref == 0 else 0
    m_red = (
        vib.nine_joint_model(
            s_t,
            r_t,
            sec54,
            divisions={CROSS: d_st, DIAGONAL: d_st},
            pinned=joints_pinned,
            theory=cfg["model_theory"],
            mass=cfg["model_mass"],
            single_element_mass=thesis_mass,
            master_every=reduced_every,
        )
        if reduced_every > 1
        else None
    )
    f_red = vib.solve(m_red, "reduced stated model").frequencies_hz if m_red else None
    rep.append(
        {
            "id": "s522_dof",
            "reproduced": m162.dof,
            "ledger": ""
            if scoring.rounds_to_printed(m162.dof, printed["s522_dof"])
            else "vibration-162-dof",
            "note": f"{d_ref} elements per cross and diagonal member, 3 DOF per node",
        }
    )

    def summary(info):
        firsts = {g: vib.first_modes_of(info, g, gap) for g in (DIAGONAL, CROSS)}
        structural = [i for i in info if i.structural]
        return firsts, structural

    firsts162, struct162 = summary(info162)
    firsts_st, struct_st = summary(info_st)
    omega_d = float(
        vib.beam_frequencies_hz(
            sec54[DIAGONAL].bending_stiffness_n_m2,
            sec54[DIAGONAL].mass_per_length_kg_per_m,
            lengths_t[DIAGONAL],
            1,
        )[0]
    )
    omega_c = float(
        vib.beam_frequencies_hz(
            sec54[CROSS].bending_stiffness_n_m2,
            sec54[CROSS].mass_per_length_kg_per_m,
            lengths_t[CROSS],
            1,
        )[0]
    )
    # The printed harmonic factors of Table 5-5 ("near harmonics" column).
    rule = {
        int(n): (float(factor), group)
        for n, factor, group in zip(
            cfg["table_5_5_modes_1"],
            cfg["table_5_5_harmonic_factors_1"],
            cfg["table_5_5_harmonic_members"],
            strict=True,
        )
    }
    # Which formulation of the subdivided members (mass matrix, beam theory; the sticks keep the
    # thesis's mass) could give Table 5-5? Each variant's frequency of every listed mode.
    search162 = {}
    for mass_kind in fe.MASS_KINDS:
        for theory in fe.THEORIES:
            mv = vib.nine_joint_model(
                s_t,
                r_t,
                sec54,
                divisions={CROSS: d_ref, DIAGONAL: d_ref},
                pinned=joints_pinned,
                theory=theory,
                mass=mass_kind,
                single_element_mass=thesis_mass,
            )
            fv = vib.solve(mv, f"{mv.dof}-DOF variant {mass_kind}/{theory}").frequencies_hz
            search162[(mass_kind, theory)] = {
                n: float(fv[n - 1]) if n <= len(fv) else float("nan") for n in rule
            }
    f162_consistent = refined(d_ref, label="refined model, configured mass", thesis=False)[
        1
    ].frequencies_hz
    search_df = pd.DataFrame(
        [
            {"members_mass": k.replace("_", " "), "theory": t.replace("_", "-")}
            | {f"mode{n}_percent": 100 * rel(f, pub(f"t55_fea_mode{n:02d}")) for n, f in v.items()}
            for (k, t), v in search162.items()
        ]
    )
    io.write_csv(search_df, out.variants162_csv)
    from_27 = dict(zip(rule, cfg["table_5_5_predicted_27dof_mode_1"], strict=True))
    shift = dict(zip(rule, cfg["table_5_5_predicted_decimal_shift_1"], strict=True))
    rows55 = []
    predicted_off = []
    for n, (factor, group) in rule.items():
        base = omega_d if group == DIAGONAL else omega_c
        predicted = vib.harmonic_rule_hz(base, factor)
        # A refined model with fewer DOF than the printed mode number has no such mode.
        info = info162[n - 1] if n <= len(info162) else None
        ours = float(f162[n - 1]) if info is not None else float("nan")
        fea_key, pred_key = f"t55_fea_mode{n:02d}", f"t55_predicted_mode{n:02d}"
        if fea_key not in printed.index or pred_key not in printed.index:
            raise ValueError(
                f"vibration.table_5_5_modes_1 lists mode {n}, which Table 5-5 (the published "
                "values) does not"
            )
        fea_ok = scoring.rounds_to_printed(ours, printed[fea_key])
        pred_ok = scoring.rounds_to_printed(predicted, printed[pred_key])
        if not pred_ok:
            predicted_off.append(n)
        # The printed column as the thesis filled it: a 27-DOF mode where it printed one, the rule
        # with its decimal point shifted where it slipped (config, ledger vibration-predicted).
        if from_27[n]:
            as_printed = float(f27[from_27[n] - 1])
            how = f"27-DOF mode {from_27[n]} (Table 5-3 procedure)"
        else:
            as_printed = predicted * 10.0 ** shift[n]
            how = f"{factor:g} x Table 5-4 omega_1" + (
                f", decimal point shifted {shift[n]} place(s) as printed" if shift[n] else ""
            )
        spread = [v[n] for v in search162.values() if math.isfinite(v[n])]
        within = bool(spread) and min(spread) <= pub(fea_key) <= max(spread)
        if info is None:
            kind, why = "none (too few DOF)", "vibration-162-dof"
        elif info.structural:
            kind, why = "structure", "vibration-structural-modes" if fea_ok or within else ""
        else:
            kind, why = info.dominant_group, "vibration-member-modes" if fea_ok or within else ""
        rows55.append(
            {
                "mode": n,
                "ours_is": kind,
                "thesis_hz": pub(fea_key),
                "ours_hz": ours,
                "error_percent": frequency_percent(rel(ours, pub(fea_key))),
                "consistent_hz": float(f162_consistent[n - 1])
                if n <= len(f162_consistent)
                else float("nan"),
                "search_low_hz": min(spread) if spread else float("nan"),
                "search_high_hz": max(spread) if spread else float("nan"),
                "rule": f"{factor:g} x omega_{'d' if group == DIAGONAL else 'c'}",
                "thesis_predicted_hz": pub(pred_key),
                "rule_hz": predicted,
                "as_printed_hz": as_printed,
            }
        )
        rep.append(
            {
                "id": fea_key,
                "reproduced": fe_scored(ours),
                "ledger": why,
                # what it predicts: the mode stays among the values the formulations searched
                # give (the printed one lies among them)
                "prediction": scoring.span_prediction(pub(fea_key), [*spread, fe_scored(ours)])
                if why and spread and math.isfinite(ours)
                else "",
                "note": f"{d_ref} elements per member, {m162.dof} DOF, single-element sticks "
                f"with {thesis_mass.replace('_', ' ')} mass; our mode {n}: {kind}",
            }
        )
        rep.append(
            {
                "id": pred_key,
                "reproduced": fe_scored(as_printed),
                "ledger": "vibration-predicted"
                if not pred_ok and scoring.rounds_to_printed(as_printed, printed[pred_key])
                else "",
                # what it predicts: the column as the thesis filled it gives the printed digits
                "prediction": "digits:0.5"
                if not pred_ok and scoring.rounds_to_printed(as_printed, printed[pred_key])
                else "",
                "note": how,
            }
        )
    t55 = pd.DataFrame(rows55)
    io.write_csv(t55, out.table_5_5_csv)
    latex.write_table(
        t55,
        out.table_5_5_tex,
        columns=[
            "mode",
            "ours_is",
            "thesis_hz",
            "ours_hz",
            "error_percent",
            "rule",
            "thesis_predicted_hz",
            "rule_hz",
        ],
        headers={
            "mode": "mode",
            "ours_is": "ours is",
            "thesis_hz": "thesis (Hz)",
            "ours_hz": "ours (Hz)",
            "error_percent": "error (\\%)",
            "rule": "rule",
            "thesis_predicted_hz": "thesis pred.",
            "rule_hz": "rule (Hz)",
        },
        formats={
            "mode": "{:.0f}",
            "thesis_hz": "{:.5g}",
            "ours_hz": "{:.5g}",
            "error_percent": "{:.2f}",
            "thesis_predicted_hz": "{:.5g}",
            "rule_hz": "{:.5g}",
        },
        caption=f"Selected modes of the refined model (Table 5-5): {d_ref} elements per cross "
        f"and diagonal member, {m162.dof} DOF, Table 5-4 properties; the harmonic rule "
        "$r^2 \\omega_1$ from the Table 5-4 fundamentals.",
        label="tab:vibration-t55",
        size=r"\footnotesize",
    )

    def cluster_table(firsts, struct, info):
        rows = []
        for g in (DIAGONAL, CROSS):
            for h, m in enumerate(firsts[g][:3], 1):
                size = sum(
                    1
                    for i in info
                    if i.dominant_group == g
                    and i.number >= m.number
                    and i.frequency_hz <= m.frequency_hz * (1 + gap)
                )
                rows.append((g, h, m.number, m.frequency_hz, size))
        return rows, (struct[0].number if struct else None)

    clusters162, first_struct162 = cluster_table(firsts162, struct162, info162)
    clusters_st, first_struct_st = cluster_table(firsts_st, struct_st, info_st)
    exact3d = 9 * omega_d
    ours3d = [c for c in clusters162 if c[0] == DIAGONAL and c[1] == 3]
    st3d = [c for c in clusters_st if c[0] == DIAGONAL and c[1] == 3]
    ledger.append(
        {
            "id": "vibration-162-dof",
            "topic": "subdivision of the 162-DOF model (sec. 5.2.2)",
            "source_says": f"each cross and diagonal member is made of {d_st} beam elements; the "
            f"model has {printed['s522_dof']} degrees of freedom; it lists modes "
            + ", ".join(str(n) for n in rule)
            + " as member modes and the first structural modes",
            "finding": f"{d_st} elements per member with three translations at every node give "
            f"{m_st.dof} DOF, not {printed['s522_dof']}. {d_ref} elements per member with three translations per "
            f"node give {m162.dof} DOF and reproduce the printed mode numbering: the member "
            "modes come in clusters of 12 (six diagonals, two planes) and 18 (nine cross "
            "members), three harmonics each, so the first structural mode is mode "
            f"{first_struct162}. With {d_st} elements it would be mode {first_struct_st}. The "
            "printed third diagonal harmonic also carries the discretisation error of a "
            "coarse mesh, which the finer mesh does not."
            + (
                f" The two statements do fit if the {d_st}-element members were reduced to the "
                f"translations of one node in {reduced_every} (Guyan master DOFs): that model "
                f"has {m_red.dof} DOF and the frequencies of the {d_ref}-element model (listed "
                f"modes {same_frequencies(max(abs(rel(f_red[n - 1], f162[n - 1])) for n in rule))}"
                "), since "
                "the static shapes between master nodes are one element's cubics, so the "
                "reduced stiffness and mass are the coarser mesh's."
                if m_red is not None and m_red.dof == m162.dof
                else ""
            ),
            "evidence": f"{d_ref} elements: "
            + "; ".join(
                f"{g} harmonic {h} starts at mode {n} ({f:.6f} Hz, cluster of {c})"
                for g, h, n, f, c in clusters162
            )
            + f"; first structural mode {first_struct162}. {d_st} elements: first structural "
            f"mode {first_struct_st}, third diagonal harmonic "
            + (f"{st3d[0][3]:.6f} Hz" if st3d else "not found")
            + f". Printed mode 67: {printed['t55_fea_mode67']} Hz; 9 omega_d = {exact3d:.6f} Hz; "
            + (f"ours ({d_ref} elements) {ours3d[0][3]:.6f} Hz" if ours3d else ""),
        }
    )
    member_rows = [r for r in rows55 if r["ours_is"] in (CROSS, DIAGONAL)]
    struct_rows = [r for r in rows55 if r["ours_is"] == "structure"]

    def search_evidence(rows):
        return "; ".join(
            f"mode {r['mode']}: thesis {r['thesis_hz']:.5g} Hz, ours {r['ours_hz']:.5g} Hz "
            f"({r['error_percent']:+.3f} %), variants {r['search_low_hz']:.5g} to "
            f"{r['search_high_hz']:.5g} Hz"
            for r in rows
        )

    search_text = "; ".join(
        f"{row.members_mass}/{row.theory}: "
        + ", ".join(f"{n} {getattr(row, f'mode{n}_percent'):+.3f} %" for n in rule)
        for row in search_df.itertuples()
    )
    ledger.append(
        {
            "id": "vibration-member-modes",
            "topic": "member modes of the 162-DOF model (Table 5-5)",
            "source_says": "FEA frequencies to five digits (modes 7 to 67)",
            "finding": "Our refined model (same subdivision, Table 5-4 properties, hinged member "
            "ends, the sticks with the thesis's single-element mass) reproduces the member modes "
            "to a few tenths of a per cent, including the coarse mesh's overestimate of the third "
            "harmonic, but not to the printed five digits. A search over the formulation of the "
            f"subdivided members ({len(search162)} variants: every mass matrix of lss.femodal, "
            "both beam theories) finds none that does; each printed value lies between the "
            "variants' extremes (lumped mass below, the mass with deleted rotations above), so "
            "the gap is of the size that the undocumented beam element of SUPERB accounts for. "
            "A row is explained only while its printed value lies inside that range.",
            "evidence": search_evidence(member_rows)
            + ". Variants (error per listed mode): "
            + search_text,
        }
    )
    # The thesis's mass against the condensed consistent one: the rocking of a hinged member.
    stick_len = s_t  # one element per stick half, joint to joint
    stick_inertias = {
        k: fe.hinged_member_inertias(sec52[STICK], stick_len, cfg["model_theory"], k)
        for k in (thesis_mass, cfg["model_mass"])
    }
    bare = replace(sec52[STICK], rotary_inertia_kg_m=0.0)
    bare_inertias = {
        k: fe.hinged_member_inertias(bare, stick_len, "euler_bernoulli", k)
        for k in (thesis_mass, "consistent")
    }
    stick_mass = sec52[STICK].mass_per_length_kg_per_m * stick_len
    rocking_excess = 100 * rel(stick_inertias[thesis_mass][1], stick_inertias[cfg["model_mass"]][1])
    bare_excess = 100 * rel(bare_inertias[thesis_mass][1], bare_inertias["consistent"][1])
    t53_ok = sum(
        scoring.rounds_to_printed(r["ours_hz"], printed[f"t53_mode{r['mode']:02d}"]) for r in rows53
    )
    lowering = -low.thesis_mass_shift_percent
    lowering_high = -high.thesis_mass_shift_percent
    struct_lowering = [-100 * rel(r["ours_hz"], r["consistent_hz"]) for r in struct_rows]
    struct_ok = sum(
        scoring.rounds_to_printed(r["ours_hz"], printed[f"t55_fea_mode{r['mode']:02d}"])
        for r in struct_rows
    )
    low_mode_list = "; ".join(
        f"mode {int(r.mode)}: {r.thesis_hz:.5g} vs {r.ours_hz:.6g} Hz ({r.error_percent:+.4f} %;"
        f" condensed consistent {r.consistent_hz:.5g} Hz)"
        for r in t53.itertuples()
    )
    ledger.append(
        {
            "id": "vibration-structural-modes",
            "topic": "structural modes of the 27-DOF and 162-DOF models (Tables 5-3, 5-5)",
            "source_says": "Table 5-3 lists 21 elastic modes of the 27-DOF model; Table 5-5 the "
            "first three structural modes of the 162-DOF model",
            "finding": "The thesis's single-element, pin-ended members carry the cubic beam's "
            "consistent mass with the rotational degrees of freedom deleted, not condensed "
            f"(lss.femodal mass '{thesis_mass}'), and the linear axial mass. With it the 27-DOF "
            f"model reproduces Table 5-3: {t53_ok} of {len(rows53)} modes round to the printed "
            f"digits, the largest difference {float(np.max(np.abs(t53.error_percent))):.4f} %. "
            "The same mass on the single-element sticks of the refined model gives the "
            f"structural modes 97 to 99 of Table 5-5 to within "
            f"{max(abs(r['error_percent']) for r in struct_rows):.3f} % ({struct_ok} of "
            f"{len(struct_rows)} round to the printed digits); what remains is of the size of the "
            "subdivided members' formulation (ledger vibration-member-modes). That mass is not "
            "mechanically consistent: a hinged member turning about its centre moves as a rigid "
            "bar, whose inertia m a^2/3 (end displacements +a and -a) the condensed consistent "
            "mass gives, while the deleted rotations leave 204/420 m a^2: the rocking inertia is "
            f"overstated by {bare_excess:.1f} % (Euler-Bernoulli, no rotary inertia; "
            f"{rocking_excess:.1f} % for the Table 5-2 stick with {cfg['model_theory']} terms), "
            "the translation inertia m a^2 is the same. The low structural modes, in which the "
            "sticks rock, come out lower than with the condensed consistent mass, which the "
            f"design analysis keeps: modes 7 to 21 by {lowering.min():.1f} to "
            f"{lowering.max():.1f} % (the consistent mass gives them "
            f"{100 * float((1 / (1 - lowering / 100) - 1).min()):.1f} to "
            f"{100 * float((1 / (1 - lowering / 100) - 1).max()):.1f} % higher), the stick axial modes 22 to 27 by at most "
            f"{float(np.max(np.abs(lowering_high))):.3f} %, the 162-DOF modes 97 to 99 by "
            f"{min(struct_lowering):.1f} to {max(struct_lowering):.1f} %.",
            "evidence": f"Table 5-2 stick element ({stick_len:g} m, {stick_mass:.6g} kg): "
            f"translation inertia {stick_inertias[thesis_mass][0]:.6g} kg ("
            f"{thesis_mass}) vs {stick_inertias[cfg['model_mass']][0]:.6g} kg "
            f"({cfg['model_mass']}); rocking {stick_inertias[thesis_mass][1]:.6g} kg vs "
            f"{stick_inertias[cfg['model_mass']][1]:.6g} kg; bare Euler-Bernoulli element: "
            f"rocking / (m L) = {bare_inertias[thesis_mass][1] / stick_mass:.6f} vs "
            f"{bare_inertias['consistent'][1] / stick_mass:.6f}. 27-DOF: "
            + low_mode_list
            + "; 162-DOF: "
            + search_evidence(struct_rows),
        }
    )
    rule_of = {r["mode"]: r for r in rows55}
    predicted_findings = []
    good = [n for n in rule if n not in predicted_off]
    if good:
        predicted_findings.append(
            "The rule reproduces the entries for modes " + ", ".join(map(str, good)) + "."
        )
    for n in predicted_off:
        r = rule_of[n]
        if shift[n] and scoring.rounds_to_printed(
            r["as_printed_hz"], printed[f"t55_predicted_mode{n:02d}"]
        ):
            predicted_findings.append(
                f"Mode {n}: the printed value is the rule with its decimal point shifted "
                f"{shift[n]} place(s), i.e. {10 ** shift[n]:g} times the rule (a slip); the row "
                "is scored as printed."
            )
    copied = [
        n
        for n in predicted_off
        if from_27[n]
        and scoring.rounds_to_printed(
            rule_of[n]["as_printed_hz"], printed[f"t55_predicted_mode{n:02d}"]
        )
    ]
    if copied:
        predicted_findings.append(
            "The entries for modes "
            + ", ".join(str(n) for n in copied)
            + " are not the harmonic rule: they are the 27-DOF model's modes "
            + ", ".join(str(from_27[n]) for n in copied)
            + " (Table 5-3), printed in the prediction column; our 27-DOF model with the "
            "thesis's mass reproduces them, and the rows are scored so."
        )
    ledger.append(
        {
            "id": "vibration-predicted",
            "topic": "'predicted' frequencies of Table 5-5",
            "source_says": "a predicted frequency from the near harmonic of a member "
            "(r^2 times the member's fundamental) for each listed mode",
            "finding": " ".join(predicted_findings),
            "evidence": "; ".join(
                f"mode {r['mode']}: printed {r['thesis_predicted_hz']:.5g} Hz, rule "
                f"{r['rule']} = {r['rule_hz']:.5g} Hz, as the thesis filled the column "
                f"{r['as_printed_hz']:.5g} Hz"
                for r in rows55
            ),
        }
    )

    # ------------------------------------------------------------------ convergence study
    def convergence_row(d, translations_only):
        m, _modes, info = refined(
            d,
            translations_only,
            f"convergence model ({d} elements per member)",
            cfg["solved_modes_1"],
            thesis=False,
        )
        firsts, struct = summary(info)
        row = {
            "divisions": d,
            "dof_per_node": "3 (Guyan)" if translations_only else "6",
            "dof": m.dof,
        }
        for g, short in ((DIAGONAL, "diagonal"), (CROSS, "cross")):
            for h in (1, 2, 3):
                lst = firsts[g]
                row[f"{short}_{h}_hz"] = lst[h - 1].frequency_hz if len(lst) >= h else np.nan
        for j in range(3):
            row[f"structural_{j + 1}_hz"] = struct[j].frequency_hz if len(struct) > j else np.nan
        row["first_structural_mode"] = struct[0].number if struct else np.nan
        return row

    # The models are independent (and the finest the costliest): solved side by side where
    # CPUs are free. A mass without rotary inertia (lumped, rotations deleted) has only the
    # condensed (3 DOF/node) model.
    conv_tasks = [
        (
            f"convergence model, {d} elements, {'3' if tonly else '6'} DOF/node",
            partial(convergence_row, int(d), tonly),
        )
        for d in cfg["convergence_divisions_1"]
        for tonly in ((True,) if cfg["model_mass"] in fe.ROTATIONLESS_MASS_KINDS else (True, False))
    ]
    conv = pd.DataFrame(parallel.run_side_by_side(conv_tasks))
    full_rows = conv[conv.dof_per_node == "6"].sort_values("divisions")
    if full_rows.empty:
        full_rows = conv.sort_values("divisions")
    io.write_csv(conv, out.convergence_csv)
    latex.write_table(
        conv,
        out.convergence_tex,
        columns=[
            "divisions",
            "dof_per_node",
            "dof",
            "diagonal_1_hz",
            "diagonal_3_hz",
            "cross_1_hz",
            "structural_1_hz",
            "structural_2_hz",
            "structural_3_hz",
            "first_structural_mode",
        ],
        headers={
            "divisions": "elements",
            "dof_per_node": "DOF/node",
            "dof": "DOF",
            "diagonal_1_hz": "diag. 1",
            "diagonal_3_hz": "diag. 3",
            "cross_1_hz": "cross 1",
            "structural_1_hz": "struct. 1",
            "structural_2_hz": "struct. 2",
            "structural_3_hz": "struct. 3",
            "first_structural_mode": "mode no.",
        },
        formats={
            "divisions": "{:.0f}",
            "dof": "{:.0f}",
            "diagonal_1_hz": "{:.6f}",
            "diagonal_3_hz": "{:.6f}",
            "cross_1_hz": "{:.6f}",
            "structural_1_hz": "{:.5f}",
            "structural_2_hz": "{:.5f}",
            "structural_3_hz": "{:.5f}",
            "first_structural_mode": "{:.0f}",
        },
        caption="Convergence as the cross and diagonal members are cut into more elements "
        "(Table 5-4 properties): member harmonics and the first three structural modes (Hz), "
        "and the number of the first structural mode. Exact beam values: "
        f"diagonal {omega_d:.6f} Hz and {9 * omega_d:.6f} Hz, cross {omega_c:.6f} Hz.",
        label="tab:vibration-convergence",
        size=NARROW,
    )

    def error_percent(f_hz, exact_hz):
        """|f / exact - 1| in percent, to the frequencies' precision (below it: zero)."""
        errors = np.abs(np.asarray(f_hz) / exact_hz - 1) * 100
        return [io.resolve(e, 100 * FREQUENCY_DIFFERENCE_GRID) for e in errors]

    fig, ax = figures.new()
    for style, (tonly, sub) in zip(("-o", "--s"), ((True, "3 (Guyan)"), (False, "6")), strict=True):
        c = conv[conv.dof_per_node == sub]
        ax.plot(
            c.divisions,
            error_percent(c.diagonal_3_hz, 9 * omega_d),
            style,
            label=f"diagonal, 3rd harmonic, {sub} DOF/node",
        )
        ax.plot(
            c.divisions,
            error_percent(c.diagonal_1_hz, omega_d),
            style,
            label=f"diagonal, 1st harmonic, {sub} DOF/node",
        )
        del tonly
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("elements per cross and diagonal member")
    ax.set_ylabel("error against the exact beam (%)")
    ax.legend(fontsize=8)
    figures.save(fig, out.fig_convergence)

    # ------------------------------------------------------------------ mode-shape figures
    def mode_figure(model, modes, info, path, title):
        n_show = int(cfg["mode_shapes_1"])
        struct = [i for i in info if i.structural][:n_show]
        fig = figures.plt.figure(figsize=(4.0 * max(1, len(struct)), 4.2))
        asm = model.assembled
        xyz = asm.node_xyz
        size = float(np.max(np.ptp(xyz, axis=0)))
        for p, mi in enumerate(struct):
            ax = fig.add_subplot(1, len(struct), p + 1, projection="3d")
            disp = asm.translations(modes.shapes[:, mi.number - 1])
            # joints that do not move come out as round-off of either sign: zero
            disp = io.snap_round_off(disp, float(np.max(np.abs(disp))), vib.SHAPE_PRECISION)
            scale = 0.12 * size / max(float(np.max(np.abs(disp))), 1e-300)
            for group, chain in zip(model.groups, asm.member_nodes, strict=True):
                if group == DIAGONAL:
                    continue  # omitted for clarity, as in the thesis's figures
                pts = xyz[list(chain)]
                ax.plot(*pts.T, color="0.75", lw=0.8)
                moved = pts + scale * disp[list(chain)]
                ax.plot(*moved.T, color="C0" if group == STICK else "C1", lw=1.4)
            ax.set_title(f"mode {mi.number}: {mi.frequency_hz:.4g} Hz", fontsize=9)
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_zticks([])
            ax.view_init(elev=20, azim=-60)
        fig.suptitle(title, fontsize=10)
        figures.save(fig, path)

    info27 = vib.classify(m27, modes27, share)
    mode_figure(
        m27,
        modes27,
        info27,
        out.fig_modes_27,
        "27-DOF model: first structural modes (cf. thesis Figs 5-2 to 5-4)",
    )
    mode_figure(
        m162,
        modes162,
        info162,
        out.fig_modes_162,
        f"{m162.dof}-DOF model: first structural modes (cf. thesis Figs 5-5 to 5-7)",
    )

    # ------------------------------------------------------------------ structure as designed
    designed = vibration_design.analyse_designed_structure(
        stick_design, members_file, vibration_design.designed_settings({"vibration": cfg})
    )
    spin_rate = designed.spin_rate_rad_s
    n_des = int(cfg["designed_modes_1"])
    band = cfg["crowding_band_1"]
    states = {"at rest": designed.at_rest, "spinning": designed.spinning}

    def crowded_by(mode):
        return ", ".join(f"{h.family} {h.harmonic}" for h in mode.crowded_by) or "--"

    des_rows = []
    for j, (rest, spin) in enumerate(
        zip(designed.at_rest.structural_modes, designed.spinning.structural_modes, strict=False)
    ):
        des_rows.append(
            {
                "order": j + 1,
                "rest_mode": rest.number,
                "rest_hz": rest.frequency_hz,
                "spin_mode": spin.number,
                "spin_hz": spin.frequency_hz,
                "shift_percent": 100 * rel(spin.frequency_hz, rest.frequency_hz),
                "rest_crowded_by": crowded_by(rest),
                "spin_crowded_by": crowded_by(spin),
            }
        )
    des = pd.DataFrame(des_rows)
    io.write_csv(des, out.designed_csv)
    latex.write_table(
        des,
        out.designed_tex,
        columns=[
            "order",
            "rest_mode",
            "rest_hz",
            "rest_crowded_by",
            "spin_mode",
            "spin_hz",
            "shift_percent",
            "spin_crowded_by",
        ],
        headers={
            "order": "",
            "rest_mode": "mode",
            "rest_hz": "at rest (Hz)",
            "rest_crowded_by": "member harmonics near",
            "spin_mode": "mode",
            "spin_hz": "spinning (Hz)",
            "shift_percent": "shift (\\%)",
            "spin_crowded_by": "member harmonics near",
        },
        formats={
            "order": "{:.0f}",
            "rest_mode": "{:.0f}",
            "spin_mode": "{:.0f}",
            "rest_hz": "{:.5f}",
            "spin_hz": "{:.5f}",
            "shift_percent": "{:+.2f}",
        },
        caption="Structural modes of the structure as designed in this run, at rest and at the "
        f"selected spin rate ({spin_rate:.5g} rad/s); member harmonics (our FE clusters) within "
        f"{100 * band:.0f} \\% of each structural frequency.",
        label="tab:vibration-designed",
        size=NARROW,
    )
    mem_rows = []
    for g in (DIAGONAL, CROSS, TENSION):
        for label in ("at rest", "spinning"):
            lst = states[label].member_harmonics_hz[g]
            mem_rows.append(
                {
                    "member": g,
                    "state": label,
                    **{f"h{h}_hz": (lst[h - 1] if len(lst) >= h else np.nan) for h in (1, 2, 3)},
                }
            )
    io.write_csv(pd.DataFrame(mem_rows), out.designed_members_csv)

    # Single members in the spinning frame (ends held by the heavy sticks).
    srows = []
    for member in designed.spin_members:
        rest_f, spin_f = member.rest_hz, member.spinning_hz
        srows.append(
            {
                "member": SHORT[member.family],
                "tension_n": member.tension_n,
                "rest_1_hz": rest_f[0],
                "rest_2_hz": rest_f[1],
                "spin_1_hz": spin_f[0],
                "spin_2_hz": spin_f[1],
                # changes below the frequencies' precision are round-off: zero
                **{
                    f"split_{side}_percent": io.snap_round_off(
                        100 * rel(spin_f[k], rest_f[k]), 100, vib.FREQUENCY_PRECISION
                    )
                    for k, side in enumerate(("low", "high"))
                },
            }
        )
    spin_df = pd.DataFrame(srows)
    io.write_csv(spin_df, out.spin_members_csv)
    latex.write_table(
        spin_df,
        out.spin_members_tex,
        columns=list(spin_df.columns),
        headers={
            "member": "member",
            "tension_n": "$T$ (N)",
            "rest_1_hz": "rest, 1 (Hz)",
            "rest_2_hz": "rest, 2 (Hz)",
            "spin_1_hz": "spinning, 1",
            "spin_2_hz": "spinning, 2",
            "split_low_percent": "change 1 (\\%)",
            "split_high_percent": "change 2 (\\%)",
        },
        formats={
            "tension_n": "{:.4g}",
            "rest_1_hz": "{:.5f}",
            "rest_2_hz": "{:.5f}",
            "spin_1_hz": "{:.5f}",
            "spin_2_hz": "{:.5f}",
            "split_low_percent": "{:+.1f}",
            "split_high_percent": "{:+.1f}",
        },
        caption="The two lowest lateral frequencies of single members (ends held) at rest and "
        "as seen in the frame spinning at the selected rate, with the Coriolis and centrifugal "
        "terms of the member's own mass and its spin tension.",
        label="tab:vibration-spin-members",
        size=NARROW,
    )

    fig, ax = figures.new()
    for y, label in ((1.0, "at rest"), (0.0, "spinning")):
        sf = [mode.frequency_hz for mode in states[label].structural_modes]
        ax.plot(sf, [y] * len(sf), "k|", markersize=22)
        for k, (g, color) in enumerate(((CROSS, "C1"), (DIAGONAL, "C2"), (TENSION, "C3"))):
            mf = [f for f in states[label].member_harmonics_hz[g] if f < 2 * sf[-1]]
            ax.plot(mf, [y + 0.15 + 0.1 * k] * len(mf), "o", color=color, markersize=4)
    for g, color in ((CROSS, "C1"), (DIAGONAL, "C2"), (TENSION, "C3")):
        ax.plot([], [], "o", color=color, label=f"{LABEL[g]} harmonics")
    ax.plot([], [], "k|", markersize=10, label="structural modes")
    ax.set_xscale("log")
    ax.set_yticks([0.2, 1.2])
    ax.set_yticklabels(["spinning", "at rest"])
    ax.set_ylim(-0.3, 1.8)
    ax.set_xlabel("frequency (Hz)")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title("Structure as designed: member harmonics among the structural modes", fontsize=9)
    figures.save(fig, out.fig_spectrum)

    # ------------------------------------------------------------------ outputs
    scoring.write_ledger(ledger, out.ledger)
    scoring.write_reproduced(rep, out.reproduced)

    t53_tex = t53.copy()
    latex.write_table(
        t53_tex,
        out.table_5_3_tex,
        columns=[
            "mode",
            "thesis_hz",
            "ours_hz",
            "error_percent",
            "consistent_hz",
            "thesis_mass_shift_percent",
        ],
        headers={
            "mode": "mode",
            "thesis_hz": "thesis (Hz)",
            "ours_hz": "ours (Hz)",
            "error_percent": "error (\\%)",
            "consistent_hz": "condensed (Hz)",
            "thesis_mass_shift_percent": "shift (\\%)",
        },
        formats={
            "mode": "{:.0f}",
            "thesis_hz": "{:.5g}",
            "ours_hz": "{:.6g}",
            "error_percent": "{:+.4f}",
            "consistent_hz": "{:.5g}",
            "thesis_mass_shift_percent": "{:+.2f}",
        },
        caption="Modes of the 27-DOF model (Table 5-3): the thesis against our model "
        f"({cfg['model_joints']} joints, {thesis_mass.replace('_', ' ')} mass as the thesis's "
        f"single-element members, {cfg['model_theory'].replace('_', '-')}, Table 5-2 "
        "properties), and the shift that the thesis's mass makes against the condensed "
        f"{cfg['model_mass'].replace('_', ' ')} mass.",
        label="tab:vibration-t53",
        size=r"\footnotesize",
    )
    first_rest = designed.first_structural_hz_at_rest
    first_spin = designed.first_structural_hz_spinning
    headline = {
        "stick_f1_hz": float(f51[STICK][0]),
        "cross_f1_hz": float(f51[CROSS][0]),
        "diagonal_f1_hz": float(f51[DIAGONAL][0]),
        "cord_f1_hz": float(f51[TENSION][0]),
        "cross_string_f1_hz": float(cross_string[0]),
        "tube_test_fe_hz": tube_fe_used,
        "model27_first_elastic_hz": elastic_min,
        "model27_rigid_body_modes": rigid_count,
        "model162_dof": m162.dof,
        "model162_first_structural_mode": first_struct162,
        "designed_first_structural_hz_at_rest": first_rest,
        "designed_first_structural_hz_spinning": first_spin,
        "spin_rate_rad_s": spin_rate,
    }
    io.write_json(headline, out.headline)

    cross_rest = designed.at_rest.member_harmonics_hz[CROSS]
    cross_spin = designed.spinning.member_harmonics_hz[CROSS]
    cord_spin = designed.spinning.member_harmonics_hz[TENSION]
    diagonal_spin = designed.spinning.member_harmonics_hz[DIAGONAL]
    crowded_rest = int(sum(1 for r in des_rows if r["rest_crowded_by"] != "--"))
    crowded_spin = int(sum(1 for r in des_rows if r["spin_crowded_by"] != "--"))
    macros.update(
        {
            "Harmonics": n_h,
            "SpinTension": tension_n,
            "StickSpan": span,
            "StickMpl": st["mass_per_length_kg_per_m"],
            "StickStructMpl": stick_struct,
            "StickFOne": float(f51[STICK][0]),
            "CrossFOne": float(f51[CROSS][0]),
            "DiagonalFOne": float(f51[DIAGONAL][0]),
            "CordFOne": float(f51[TENSION][0]),
            "CordDesignedFOne": designed.cord_f1_hz,
            "CordMassThesis": cfg["thesis_cord_mass_kg"],
            "CordMassDesigned": cd["mass_kg"],
            "CrossStringFOne": float(cross_string[0]),
            "CrossTensionedFOne": float(cross_tensioned[0]),
            "TubeEB": tube_eb,
            "TubeTim": tube_tim,
            "TubeFE": tube_fe_used,
            "TubeElements": n_el,
            "RigidCount": rigid_count,
            "RigidShare": vib.RIGID_BODY_EIGENVALUE_SHARE,
            "ElasticMin": elastic_min,
            "ModelDof": m27.dof,
            "BestRms": float(best.rms_low_percent),
            "UsedRms": float(used.rms_low_percent),
            "BestJoints": latex.escape(str(best.joints)),
            "BestMass": latex.escape(str(best["mass"])),
            "HighMax": float(np.max(np.abs(high.error_percent))),
            "LowMax": float(np.max(np.abs(low.error_percent))),
            "RefinedDivisions": d_ref,
            "StatedDivisions": d_st,
            "RefinedDof": m162.dof,
            "StatedDof": m_st.dof,
            "FirstStructRefined": first_struct162,
            "FirstStructStated": first_struct_st,
            "OmegaD": omega_d,
            "OmegaC": omega_c,
            "NineOmegaD": 9 * omega_d,
            "DesignedDof": designed.at_rest.dof,
            "DesignedSpinDof": designed.spinning.dof,
            "DesignedFirstRest": first_rest if first_rest is not None else np.nan,
            "DesignedFirstSpin": first_spin if first_spin is not None else np.nan,
            "DesignedShift": 100 * rel(first_spin, first_rest)
            if first_rest is not None and first_spin is not None
            else np.nan,
            "DesignedCrossRest": cross_rest[0] if cross_rest else np.nan,
            "DesignedCrossSpin": cross_spin[0] if cross_spin else np.nan,
            "DesignedCordSpin": cord_spin[0] if cord_spin else np.nan,
            "CrowdedRest": crowded_rest,
            "CrowdedSpin": crowded_spin,
            "DesignedModes": n_des,
            "CrowdingBand": 100 * band,
            "SpinRate": spin_rate,
            "DesignedDivisions": int(cfg["designed_divisions_1"]),
            "StructuralShare": share,
            # Size of the rotating-frame terms left out, (Omega / omega)^2.
            "SpinDiagonalLow": float(spin_df.spin_1_hz.iloc[0]),
            "SpinDiagonalHigh": float(spin_df.spin_2_hz.iloc[0]),
            "SpinDiagonalRest": float(spin_df.rest_1_hz.iloc[0]),
            "SpinCrossLow": float(spin_df.spin_1_hz.iloc[1]),
            "SpinCrossRest": float(spin_df.rest_1_hz.iloc[1]),
            "SpinFrameHz": spin_rate / (2 * np.pi),
            "FreeGrowth": designed.free_growth_per_s,
            "FreeGrowthRatio": designed.free_growth_per_s / spin_rate,
            "SpinRatioStructural": (spin_rate / (2 * np.pi * first_spin)) ** 2
            if first_spin is not None
            else np.nan,
            "SpinRatioCross": (spin_rate / (2 * np.pi * cross_spin[0])) ** 2
            if cross_spin
            else np.nan,
            "SpinRatioDiagonal": (spin_rate / (2 * np.pi * diagonal_spin[0])) ** 2,
            "TableFiveTwoStick": stick52_w1,
            "StickNoElementsPercent": float(assume.loc[1, "f1_hz"] / assume.loc[0, "f1_hz"] - 1)
            * 100,
            "ThirdHarmonicExcess": 100 * rel(pub("t55_fea_mode67"), 9 * omega_d),
            "ThesisTube": printed["s52_tube_conventional"],
            "TubeLength": tl,
            "ThesisRefinedDof": printed["s522_dof"],
            "ClusterDiagonal": next((c[4] for c in clusters162 if c[0] == DIAGONAL), 0),
            "ClusterCross": next((c[4] for c in clusters162 if c[0] == CROSS), 0),
            "InteriorNodes": d_ref - 1,
            "ConvStructCoarse": float(full_rows.structural_1_hz.iloc[0]),
            "ConvStructFine": float(full_rows.structural_1_hz.iloc[-1]),
            "ConvDivCoarse": int(full_rows.divisions.iloc[0]),
            "ConvDivFine": int(full_rows.divisions.iloc[-1]),
            "CrossLongeronFOne": float(assume.loc[3, "f1_hz"]),
            "TubeArea": cfg["tube_test_area_m2"],
            "ModelJoints": latex.escape(cfg["model_joints"]),
            "ModelMass": latex.escape(cfg["model_mass"].replace("_", " ")),
            "ModelTheory": latex.escape(cfg["model_theory"].replace("_", "-")),
            "ConsHigh": cons_high,
            "PinnedHigh": high_by_joints["pinned"],
            "RigidHigh": high_by_joints["rigid"],
            "LumpHigh": lump_high,
            "ConvergenceGrid": ", ".join(str(int(d)) for d in cfg["convergence_divisions_1"]),
            "MemberModeMaxErr": float(
                max((abs(r["error_percent"]) for r in member_rows), default=np.nan)
            ),
            "StructModeMinErr": float(
                min((r["error_percent"] for r in struct_rows), default=np.nan)
            ),
            "StructModeMaxErr": float(
                max((r["error_percent"] for r in struct_rows), default=np.nan)
            ),
            "ThesisMass": latex.escape(thesis_mass.replace("_", " ")),
            "ThesisMassMax": float(np.max(np.abs(t53.error_percent))),
            "ThesisMassRounded": t53_ok,
            "ThesisMassModes": len(rows53),
            "RockingExcess": bare_excess,
            "RockingExcessStick": rocking_excess,
            "LoweringMin": float(lowering.min()),
            "LoweringMax": float(lowering.max()),
            "RaisingMin": float(100 * (1 / (1 - lowering / 100) - 1).min()),
            "RaisingMax": float(100 * (1 / (1 - lowering / 100) - 1).max()),
            "LoweringHighMax": float(np.max(np.abs(lowering_high))),
            "StructLoweringMin": min(struct_lowering, default=np.nan),
            "StructLoweringMax": max(struct_lowering, default=np.nan),
            "StructModeAbsMax": float(
                max((abs(r["error_percent"]) for r in struct_rows), default=np.nan)
            ),
            "SearchVariants": len(search162),
            "TubeCut": tube_conventional,
            "PropsExplained": len(prop_mismatch),
        }
    )
    # A quantity this configuration does not produce (e.g. no cords) is printed as a dash.
    macros = {
        k: ("--" if isinstance(v, float) and not math.isfinite(v) else v) for k, v in macros.items()
    }
    latex.write_macros(out.macros, "Vibration", macros)


if __name__ == "__main__":
    with figures.batch():  # the figures are written side by side at the end
        main(snakemake)  # noqa: F821
