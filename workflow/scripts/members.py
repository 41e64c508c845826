"""Members stage: truss cross and diagonal members, Kevlar cords, mass budget (seed 000 4.4)."""

import math

import numpy as np
import pandas as pd

from lss import members as mem
from lss import members_truss as truss
from lss.errors import DesignError, SolverError
from pipeline import figures, io, latex, scoring
from studies import members_interface as interfaces

TYPES = ("cross", "diagonal")
LABEL = {"cross": "tension-compression cross member", "diagonal": "diagonal member"}


def load_sets(loads: dict) -> dict[str, dict[str, float]]:
    """Design-load sets in the loads file: the one in force, plus any alternatives it carries."""
    sets = {str(loads["convention"]): {k: float(loads[f"{k}_n"]) for k in TYPES}}

    def visit(node, name):
        if not isinstance(node, dict):
            return
        if all(f"{k}_n" in node for k in TYPES) and node is not loads:
            label = str(node.get("convention", name))
            sets.setdefault(label, {k: float(node[f"{k}_n"]) for k in TYPES})
        for key, value in node.items():
            visit(value, str(key))

    visit(loads, "")
    return sets


def thesis_factor(loads: dict) -> float:
    """The load factor of the loads stage's "thesis" convention (3 in sec. 4.4)."""
    if "variants" in loads and "thesis" in loads["variants"]:
        return float(loads["variants"]["thesis"]["factor"])
    if str(loads["convention"]) == "thesis":
        return float(loads["factor"])
    raise DesignError("design_loads.json carries no 'thesis' convention and so no thesis factor")


def half_unit(printed: str) -> float:
    """Half a unit of the printed number's last digit: how far rounding may have moved it."""
    exponent = scoring.printed_decimal(printed).as_tuple().exponent
    return 0.5 * 10.0**exponent


def spec_for(cfg, load_n, length_m, imperfection_ratio=None):
    return truss.TrussColumnSpec(
        load_n=load_n,
        length_m=length_m,
        imperfection_ratio=cfg["imperfection_ratio_1"]
        if imperfection_ratio is None
        else imperfection_ratio,
        youngs_modulus_pa=cfg["truss_youngs_modulus_pa"],
        density_kg_per_m3=cfg["truss_density_kg_per_m3"],
        joint_mass_fraction=cfg["joint_mass_fraction_1"],
    )


def study(cfg, spec):
    return truss.study_member(
        spec,
        cfg["phi_grid_deg"],
        cfg["bays_search_max_1"],
        cfg["bay_count_step_1"],
        (cfg["continuous_phi_min_deg"], cfg["continuous_phi_max_deg"]),
    )


def design_row(kind, variant, d):
    return {
        "member": kind,
        "variant": variant,
        "load_n": d.spec.load_n,
        "length_m": d.spec.length_m,
        "phi_deg": d.phi_deg,
        "bays": d.bays,
        "H_m": d.longeron_spacing_m,
        "r_longeron_mm": d.longeron_radius_m * 1e3,
        "r_diagonal_mm": d.diagonal_radius_m * 1e3,
        "load_ratio_P_over_PE": d.load_ratio,
        "mass_kg": d.mass_kg,
    }


def main(sm):
    cfg = sm.params.cfg
    loads = io.read_json(sm.input.loads)
    stick = io.read_json(sm.input.stick)
    published = scoring.read_published(sm.input.published).set_index("id")["published"]
    # The thesis's printed worst compressions of sec. 4.3.2, which sec. 4.4 multiplies by its
    # load factor (seed 000: P = 3*(4.44 N), 3*(5.75 N)); transcribed in the loads stage's file.
    published_loads = scoring.read_published(sm.input.published_loads).set_index("id")["published"]
    out = sm.output

    def pub(i):
        return float(scoring.printed_decimal(published[i]))

    geometry = mem.Geometry(
        stick_spacing_m=cfg["stick_spacing_m"],
        stick_length_m=cfg["stick_length_m"],
        tension_compression_levels_z_m=tuple(cfg["tension_compression_levels_z_m"]),
        tension_only_levels_z_m=tuple(cfg["tension_only_levels_z_m"]),
    )
    for name, ours, theirs in (
        ("radius", geometry.radius_m, stick["radius_m"]),
        ("stick length", geometry.stick_length_m, stick["stick_length_m"]),
    ):
        if abs(ours - theirs) > cfg["geometry_rel_tolerance_1"] * abs(ours):
            raise DesignError(
                f"members geometry {name} {ours} m disagrees with the sizing stage's {theirs} m: "
                "change config members.geometry or the sizing block so that they agree"
            )
    lengths = {"cross": geometry.cross_member_length_m, "diagonal": geometry.diagonal_length_m}
    counts = {"cross": geometry.cross_member_count, "diagonal": geometry.diagonal_count}

    # --- truss columns (Eqs 4.1-4.8) for the loads in force
    sets = load_sets(loads)
    in_force = str(loads["convention"])
    specs = {k: spec_for(cfg, sets[in_force][k], lengths[k]) for k in TYPES}
    studies = {k: study(cfg, specs[k]) for k in TYPES}
    chosen = {k: studies[k].chosen for k in TYPES}
    # The thesis's own inputs (printed loads and lengths), to check the method by itself.
    sec_of = {"cross": "s442", "diagonal": "s443"}
    thesis_specs = {
        k: spec_for(cfg, pub(f"{sec_of[k]}_load_{k}"), pub(f"{sec_of[k]}_length_{k}"))
        for k in TYPES
    }
    at_thesis = {
        k: truss.design(thesis_specs[k], pub(f"{sec_of[k]}_bays_{k}"), pub(f"{sec_of[k]}_phi_{k}"))
        for k in TYPES
    }

    rows = []
    for k in TYPES:
        s = studies[k]
        rows += [
            design_row(k, "chosen", s.chosen),
            design_row(k, "integer optimum", s.optimum),
            design_row(k, "continuous", s.continuous),
        ]
        for phi, b in s.best_bays_by_phi.items():
            rows.append(design_row(k, f"best b at {phi:g} deg", truss.design(specs[k], b, phi)))
    designs = pd.DataFrame(rows)
    io.write_csv(designs, out.designs_csv)

    # Mass against b for each phi of the grid (Figures 4-3 and 4-4).
    bays = np.arange(cfg["figure_bays_min_1"], cfg["figure_bays_max_1"] + 1)
    curves = []
    for k in TYPES:
        for phi in cfg["phi_grid_deg"]:
            mass = truss.design(specs[k], bays, float(phi))["mass_kg"]
            curves.append(
                pd.DataFrame({"member": k, "phi_deg": float(phi), "bays": bays, "mass_kg": mass})
            )
    curves = pd.concat(curves, ignore_index=True)
    io.write_csv(curves, out.curves_csv)
    for k, path, fig_no in (("cross", out.fig_cross, "4-3"), ("diagonal", out.fig_diagonal, "4-4")):
        fig, ax = figures.new()
        for phi in cfg["phi_grid_deg"]:
            c = curves[(curves.member == k) & (curves.phi_deg == float(phi))]
            ax.plot(c.bays, c.mass_kg, label=rf"$\phi$ = {phi:g}$^\circ$")
        s = studies[k]
        ax.plot([s.chosen.bays], [s.chosen.mass_kg], "ko", label="this run's design")
        sec = "s442" if k == "cross" else "s443"
        ax.plot(
            [pub(f"{sec}_bays_{k}")],
            [pub(f"{sec}_mass_{k}")],
            "rx",
            markersize=9,
            label="thesis's design",
        )
        ax.set_xlabel("number of bays b")
        ax.set_ylabel(f"mass of one {LABEL[k]} (kg)")
        ax.set_ylim(0, 3.0 * max(s.best_mass_by_phi.values()))
        ax.set_title(
            f"{LABEL[k]}, P = {s.spec.load_n:.4g} N, l = {s.spec.length_m:.5g} m "
            f"(cf. thesis Fig. {fig_no})",
            fontsize=9,
        )
        ax.legend()
        figures.save(fig, path)

    # Least mass against phi with b continuous: the discrete grid against the continuous optimum.
    phis = np.linspace(cfg["continuous_phi_min_deg"], cfg["continuous_phi_max_deg"], 84)
    fig, ax = figures.new()
    phi_rows = []
    for k, style in (("cross", "-"), ("diagonal", "--")):
        s = studies[k]
        guess = s.optimum.bays
        best = [truss.least_mass_over_bays(specs[k], float(p), guess) for p in phis]
        phi_rows += [
            {"member": k, "phi_deg": float(p), "bays": d.bays, "mass_kg": d.mass_kg}
            for p, d in zip(phis, best, strict=True)
        ]
        ax.plot(phis, [d.mass_kg for d in best], style, label=f"{LABEL[k]}, b continuous")
        grid = sorted(s.best_mass_by_phi)
        ax.plot(grid, [s.best_mass_by_phi[p] for p in grid], "s", label=f"{k}: integer b, grid")
        ax.plot([s.continuous.phi_deg], [s.continuous.mass_kg], "k*", markersize=10)
    ax.plot([], [], "k*", label="continuous optimum")
    ax.set_xlabel(r"diagonal angle $\phi$ (deg)")
    ax.set_ylabel("least mass of one member (kg)")
    ax.set_ylim(0, 3.0 * max(studies["diagonal"].best_mass_by_phi.values()))
    ax.legend(fontsize=8)
    figures.save(fig, out.fig_phi)
    io.write_csv(pd.DataFrame(phi_rows), out.phi_csv)

    # --- tension-only cords and spin tension (Eqs 4.9-4.10)
    m_s = stick["stick_mass_kg"]
    omega = stick["spin_rate_rad_s"]
    radius = geometry.radius_m
    n_tc = len(geometry.tension_compression_levels_z_m)
    equal = mem.equal_level_shares(geometry.levels_z_m)
    tributary = mem.tributary_level_shares(geometry.levels_z_m, geometry.stick_length_m)
    t_nine_mass = mem.cross_member_spin_tension_n(m_s, omega, radius, 1.0 / n_tc)  # Eq 4.9
    t_equal = mem.cross_member_spin_tension_n(m_s, omega, radius, max(equal.values()))
    t_trib = {
        z: mem.cross_member_spin_tension_n(m_s, omega, radius, f) for z, f in tributary.items()
    }
    t_trib_cord = max(t_trib[z] for z in geometry.tension_only_levels_z_m)
    p_to = cfg["cord_safety_factor_1"] * t_equal  # Eq 4.10
    cord = mem.design_cord(
        p_to,
        geometry.cross_member_length_m,
        cfg["cord_tensile_strength_pa"],
        cfg["cord_density_kg_per_m3"],
        cfg["cord_diameter_step_m"],
    )
    cord_trib = mem.design_cord(
        cfg["cord_safety_factor_1"] * t_trib_cord,
        cord.length_m,
        cfg["cord_tensile_strength_pa"],
        cfg["cord_density_kg_per_m3"],
        cfg["cord_diameter_step_m"],
    )

    # --- mass budget of the structure as designed in this run
    element_mpl = stick["element_mass_per_length_kg_per_m"]
    stick_structure = stick[stick["design"]]["mass_kg"]
    budget = mem.mass_budget(
        stick_structure,
        cfg["stick_joint_mass_fraction_1"],
        element_mpl * stick["stick_length_m"],
        chosen["cross"].mass_kg,
        counts["cross"],
        chosen["diagonal"].mass_kg,
        counts["diagonal"],
        cord.mass_kg,
        geometry.tension_only_count,
    )
    total = sum(line.mass_kg for line in budget)
    budget_df = pd.DataFrame(
        [
            {
                "item": ln.item,
                "count": ln.count,
                "unit_mass_kg": ln.unit_mass_kg,
                "mass_kg": ln.mass_kg,
                "share_percent": 100 * ln.mass_kg / total,
            }
            for ln in budget
        ]
        + [
            {
                "item": "total",
                "count": float("nan"),
                "unit_mass_kg": float("nan"),
                "mass_kg": total,
                "share_percent": 100.0,
            }
        ]
    )
    io.write_csv(budget_df, out.budget_csv)
    latex.write_table(
        budget_df,
        out.budget_tex,
        headers={
            "item": "item",
            "count": "count",
            "unit_mass_kg": "each (kg)",
            "mass_kg": "mass (kg)",
            "share_percent": "share (\\%)",
        },
        formats={
            "count": "{:.0f}",
            "unit_mass_kg": "{:.4g}",
            "mass_kg": "{:.5g}",
            "share_percent": "{:.2f}",
        },
        caption=f"Mass budget of the preliminary structure as designed in this run "
        f"({stick['design']} antenna sticks).",
        label="tab:members-budget",
    )
    support = sum(ln.mass_kg for ln in budget[3:])

    # --- alternative design loads (e.g. exact worst case), if the loads file carries them
    alt_rows = []
    for label, set_loads in sets.items():
        alt = {k: study(cfg, spec_for(cfg, set_loads[k], lengths[k])).chosen for k in TYPES}
        alt_rows.append(
            {
                "convention": label,
                "in_force": label == in_force,
                "cross_load_n": set_loads["cross"],
                "diagonal_load_n": set_loads["diagonal"],
                "cross_mass_kg": alt["cross"].mass_kg,
                "diagonal_mass_kg": alt["diagonal"].mass_kg,
                "support_truss_mass_kg": counts["cross"] * alt["cross"].mass_kg
                + counts["diagonal"] * alt["diagonal"].mass_kg,
            }
        )
    alt_df = pd.DataFrame(alt_rows)
    base_support = float(alt_df.loc[alt_df.in_force, "support_truss_mass_kg"].iloc[0])
    alt_df["change_vs_in_force_kg"] = alt_df.support_truss_mass_kg - base_support
    io.write_csv(alt_df, out.alternatives_csv)

    # --- comparison table with the thesis
    cmp_rows = []
    for k in TYPES:
        sec = sec_of[k]
        for q, sym, unit, scale in (
            ("load", "P", "N", 1.0),
            ("bays", "b", "", 1.0),
            ("H", "H", "m", 1.0),
            ("rl", "r_l", "mm", 1e3),
            ("rd", "r_d", "mm", 1e3),
            ("mass", "m", "kg", 1.0),
        ):
            attr = {
                "load": None,
                "bays": "bays",
                "H": "longeron_spacing_m",
                "rl": "longeron_radius_m",
                "rd": "diagonal_radius_m",
                "mass": "mass_kg",
            }[q]
            run = specs[k].load_n if attr is None else getattr(chosen[k], attr) * scale
            own = thesis_specs[k].load_n if attr is None else getattr(at_thesis[k], attr) * scale
            p = pub(f"{sec}_{q}_{k}")
            cmp_rows.append(
                {
                    "member": k,
                    "quantity": f"{sym} ({unit})" if unit else sym,
                    "thesis": p,
                    "at thesis's inputs": own,
                    "this run": run,
                    "difference (%)": 100 * (run / p - 1),
                }
            )
    cmp_df = pd.DataFrame(cmp_rows)
    io.write_csv(cmp_df, out.compare_csv)
    latex.write_table(
        cmp_df,
        out.compare_tex,
        caption="Truss-column designs of the thesis (sec. 4.4.2, 4.4.3); this stage's design "
        "at the thesis's stated inputs (printed load, length and number of bays); this run's "
        "design at the loads in force (difference against the thesis).",
        label="tab:members-compare",
        formats={
            "thesis": "{:.6g}",
            "at thesis's inputs": "{:.6g}",
            "this run": "{:.6g}",
            "difference (%)": "{:.3f}",
        },
    )
    design_tex = designs[
        designs.variant.isin(
            ["chosen", "continuous"] + [f"best b at {p:g} deg" for p in cfg["phi_grid_deg"]]
        )
    ]
    latex.write_table(
        design_tex,
        out.designs_tex,
        columns=[
            "member",
            "variant",
            "phi_deg",
            "bays",
            "H_m",
            "r_longeron_mm",
            "r_diagonal_mm",
            "load_ratio_P_over_PE",
            "mass_kg",
        ],
        formats={
            "phi_deg": "{:.2f}",
            "bays": "{:.1f}",
            "H_m": "{:.4f}",
            "r_longeron_mm": "{:.4f}",
            "r_diagonal_mm": "{:.4f}",
            "load_ratio_P_over_PE": "{:.3f}",
            "mass_kg": "{:.2f}",
        },
        headers={
            "member": "member",
            "variant": "design",
            "phi_deg": "$\\phi$ (deg)",
            "bays": "$b$",
            "H_m": "$H$ (m)",
            "r_longeron_mm": "$r_l$ (mm)",
            "r_diagonal_mm": "$r_d$ (mm)",
            "load_ratio_P_over_PE": "$P/P_E$",
            "mass_kg": "mass (kg)",
        },
        caption="Minimum-mass truss columns. chosen: the integer optimum over b at the lightest "
        "angle of the grid, b rounded as the thesis reports it; "
        "continuous: b and phi both continuous; best b at an angle: the integer optimum there.",
        size=r"\footnotesize",
        label="tab:members-designs",
    )

    # The loads in force against the thesis's printed loads: which printed digits each gives.
    def design_values(d):
        return {
            "H": d.longeron_spacing_m,
            "rl": d.longeron_radius_m * 1e3,
            "rd": d.diagonal_radius_m * 1e3,
            "mass": d.mass_kg,
        }

    def printed_ok(k, q, v):
        return scoring.rounds_to_printed(v, published[f"{sec_of[k]}_{q}_{k}"])

    # --- findings with evidence from this run (the thesis's numbers come from the published CSV)
    def said(i):
        return published[i]

    ledger = []
    d_printed = truss.design(
        thesis_specs["cross"], pub("s442_bays_cross"), pub("s442_phi_cross"), reading="printed"
    )
    d_derived = at_thesis["cross"]
    derived_ok = sum(printed_ok("cross", q, v) for q, v in design_values(d_derived).items())
    printed_reading_ok = sum(printed_ok("cross", q, v) for q, v in design_values(d_printed).items())
    ledger.append(
        {
            "id": "members-eq42",
            "topic": "Eq 4.2, the longeron cubic in r_l^2",
            "source_says": (
                "Eq 4.2 as printed (OCR-garbled): bracket [l/b + 2 b a sqrt3 tan(phi)] and "
                "constant term (2/3)[P l tan(phi)/(pi^3 E)]^2."
            ),
            "finding": (
                "Equilibrium of the most loaded longeron (P/3 plus the amplified bow moment "
                "over the longeron's distance H/sqrt3, buckling over one bay) gives the bracket "
                "[l/b + 2 sqrt3 a tan(phi)] and the constant (8/3)[P l tan(phi)/(pi^3 E)]^2. "
                f"At the thesis's inputs this reading reproduces {derived_ok} of the 4 printed "
                f"cross-member values, the printed reading {printed_reading_ok}."
            ),
            "evidence": (
                f"at b = {said('s442_bays_cross')}, phi = {said('s442_phi_cross')} deg, "
                f"P = {thesis_specs['cross'].load_n:.4g} N: derived reading r_l = "
                f"{d_derived.longeron_radius_m * 1e3:.4f} mm, m = {d_derived.mass_kg:.2f} kg "
                f"(thesis {said('s442_rl_cross')} mm, {said('s442_mass_cross')} kg); printed "
                f"reading r_l = {d_printed.longeron_radius_m * 1e3:.3f} mm, "
                f"m = {d_printed.mass_kg:.1f} kg."
            ),
        }
    )
    s_cross, s_diag = studies["cross"], studies["diagonal"]
    ledger.append(
        {
            "id": "members-bays",
            "topic": "number of bays b of the truss columns",
            "source_says": (
                f"mass is minimum at 'approximately' {said('s442_bays_cross')} (cross) "
                f"and {said('s443_bays_diagonal')} (diagonal) bays"
            ),
            "finding": (
                "The published b are the integer optima rounded to a round number (here to a "
                f"multiple of {cfg['bay_count_step_1']}); the mass curve is so flat there "
                "that the rounding costs a negligible mass."
            ),
            "evidence": (
                f"integer optima at phi = {s_cross.selected_phi_deg:g} deg: "
                f"b = {s_cross.optimum.bays:.0f} (cross, {s_cross.optimum.mass_kg:.4f} kg; at "
                f"b = {s_cross.chosen.bays:.0f}: {s_cross.chosen.mass_kg:.4f} kg) and "
                f"b = {s_diag.optimum.bays:.0f} (diagonal, {s_diag.optimum.mass_kg:.4f} kg; at "
                f"b = {s_diag.chosen.bays:.0f}: {s_diag.chosen.mass_kg:.4f} kg)."
            ),
        }
    )
    # What the published diagonal member follows from: solve for one input at a time.
    d_spec = thesis_specs["diagonal"]
    b_d, phi_d, m_d = pub("s443_bays_diagonal"), pub("s443_phi_diagonal"), pub("s443_mass_diagonal")
    at_stated = truss.design(d_spec, b_d, phi_d)
    min_stated = float(
        truss.design(d_spec, np.arange(1, cfg["bays_search_max_1"] + 1), phi_d)["mass_kg"].min()
    )
    printed_checks = (
        ("s443_rl_diagonal", "longeron_radius_m", 1e3),
        ("s443_rd_diagonal", "diagonal_radius_m", 1e3),
        ("s443_H_diagonal", "longeron_spacing_m", 1.0),
    )
    inferred = {}
    brackets = {
        "load_n": (0.5 * d_spec.load_n, 2 * d_spec.load_n),
        "imperfection_ratio": (0.2 * d_spec.imperfection_ratio, 5 * d_spec.imperfection_ratio),
        "length_m": (0.8 * d_spec.length_m, 1.2 * d_spec.length_m),
    }
    for field, bracket in brackets.items():
        try:
            value = truss.solve_for_input(d_spec, b_d, phi_d, field, m_d, bracket)
        except SolverError:
            inferred[field] = (float("nan"), None, 0)
            continue
        trial = truss.design(truss.TrussColumnSpec(**{**d_spec.__dict__, field: value}), b_d, phi_d)
        matches = sum(
            scoring.rounds_to_printed(getattr(trial, attr) * scale, published[i])
            for i, attr, scale in printed_checks
        )
        inferred[field] = (value, trial, matches)
    p_inf, a_inf, l_inf = inferred["load_n"], inferred["imperfection_ratio"], inferred["length_m"]
    diagonal_explained = min_stated > m_d

    def inferred_text(field, label, pattern, unit):
        value, trial, matches = inferred[field]
        lo, hi = brackets[field]
        if trial is None:
            return f"no {label} in [{lo:.4g}, {hi:.4g}] gives it"
        return (
            f"{label} = {value:{pattern}}{unit} gives r_l = "
            f"{trial.longeron_radius_m * 1e3:.4f} mm, "
            f"r_d = {trial.diagonal_radius_m * 1e3:.4f} mm, H = "
            f"{trial.longeron_spacing_m:.4f} m ({matches} of these 3 printed values match)"
        )

    ledger.append(
        {
            "id": "members-diagonal-inputs",
            "topic": "published diagonal member design (sec. 4.4.3)",
            "source_says": (
                f"P = {said('s443_load_diagonal')} N, l = {said('s443_length_diagonal')} m, "
                f"a/l = {d_spec.imperfection_ratio:g}, b = {said('s443_bays_diagonal')}, "
                f"phi = {said('s443_phi_diagonal')} deg give H = {said('s443_H_diagonal')} m, "
                f"r_l = {said('s443_rl_diagonal')} mm, r_d = {said('s443_rd_diagonal')} mm, "
                f"m = {said('s443_mass_diagonal')} kg."
            ),
            "finding": (
                (
                    "The published diagonal member does not follow from its stated inputs: it "
                    "is lighter than the lightest column over all b at those inputs. "
                    if diagonal_explained
                    else "At the configured inputs the published diagonal mass is attainable. "
                )
                + "Holding b and phi and solving for one input at a time to give the published "
                "mass: "
                + "; ".join(
                    inferred_text(f, lab, pat, unit)
                    for f, lab, pat, unit in (
                        ("imperfection_ratio", "a/l", ".6f", ""),
                        ("load_n", "P", ".4f", " N"),
                        ("length_m", "l", ".2f", " m"),
                    )
                )
                + "."
            ),
            "evidence": (
                f"at the stated inputs (P = {d_spec.load_n:.4g} N, l = {d_spec.length_m:.5g} m,"
                f" a/l = {d_spec.imperfection_ratio:g}, b = {b_d:.0f}, phi = {phi_d:g} deg): "
                f"r_l = {at_stated.longeron_radius_m * 1e3:.4f} mm, r_d = "
                f"{at_stated.diagonal_radius_m * 1e3:.4f} mm, m = {at_stated.mass_kg:.2f} kg; "
                f"least mass over all b = {min_stated:.2f} kg against the published "
                f"{m_d:g} kg."
            ),
        }
    )
    c = s_cross.continuous
    ledger.append(
        {
            "id": "members-continuous-optimum",
            "topic": "optimum over b and phi (sec. 4.4.2, Figures 4-3, 4-4)",
            "source_says": (
                f"phi = {said('s442_phi_cross')} deg is chosen as lighter than the other "
                "angles tried; b is found by iteration."
            ),
            "finding": (
                f"Mass keeps falling below {s_cross.selected_phi_deg:g} deg: with b and phi "
                f"continuous the optimum lies at phi = {c.phi_deg:.1f} deg, "
                f"{100 * (1 - c.mass_kg / s_cross.chosen.mass_kg):.1f} % lighter for the cross "
                f"member and {100 * (1 - s_diag.continuous.mass_kg / s_diag.chosen.mass_kg):.1f}"
                " % for the diagonal member than the discrete choice."
            ),
            "evidence": (
                f"cross member: phi = {c.phi_deg:.2f} deg, b = {c.bays:.1f}, "
                f"m = {c.mass_kg:.2f} kg vs {s_cross.chosen.mass_kg:.2f} kg at phi = "
                f"{s_cross.selected_phi_deg:g} deg, b = {s_cross.chosen.bays:.0f}; diagonal "
                f"member: phi = {s_diag.continuous.phi_deg:.2f} deg, b = "
                f"{s_diag.continuous.bays:.1f}, m = {s_diag.continuous.mass_kg:.2f} kg vs "
                f"{s_diag.chosen.mass_kg:.2f} kg."
            ),
        }
    )
    carries = "carries" if cord_trib.diameter_m <= cord.diameter_m else "does not carry"
    ledger.append(
        {
            "id": "members-level-shares",
            "topic": "spin tension shared among the levels (sec. 4.4.4)",
            "source_says": (
                "adding the two tension-only levels reduces the cross-member spin load by "
                "two-fifths: each of the five levels carries an equal share of m_s"
            ),
            "finding": (
                "Equal shares is a lumping assumption. Sharing by tributary stick length loads "
                f"the interior levels, the tension-only ones among them, "
                f"{100 * (max(tributary.values()) / max(equal.values()) - 1):.0f} % more; "
                f"the chosen cord {carries} that load."
            ),
            "evidence": (
                f"cord design load {p_to:.1f} N (equal shares) vs "
                f"{cord_trib.design_load_n:.1f} N (tributary); required diameter "
                f"{cord.required_diameter_m * 1e3:.3f} mm vs "
                f"{cord_trib.required_diameter_m * 1e3:.3f} mm; the chosen "
                f"{cord.diameter_m * 1e3:.2f} mm cord carries {cord.capacity_n:.0f} N."
            ),
        }
    )

    run_values = {k: design_values(chosen[k]) for k in TYPES}
    thesis_values = {k: design_values(at_thesis[k]) for k in TYPES}
    # The thesis's procedure for its design loads: factor x the printed sec. 4.3.2 compression.
    factor = thesis_factor(loads)
    compression_id = {"cross": "S432_cross", "diagonal": "S432_diag"}
    compression = {k: published_loads[compression_id[k]] for k in TYPES}
    procedure_load = {k: factor * float(scoring.printed_decimal(compression[k])) for k in TYPES}
    procedure_ok = {k: printed_ok(k, "load", procedure_load[k]) for k in TYPES}
    verdict = {k: "the printed load" if procedure_ok[k] else "not the printed load" for k in TYPES}
    # What unrounded compression the printed load stands for (its half-unit band over factor).
    printed_load = {k: pub(f"{sec_of[k]}_load_{k}") for k in TYPES}
    load_band = {
        k: tuple(
            (printed_load[k] + sign * half_unit(published[f"{sec_of[k]}_load_{k}"])) / factor
            for sign in (-1, 1)
        )
        for k in TYPES
    }
    in_force_compression = {k: specs[k].load_n / float(loads["factor"]) for k in TYPES}
    # The load row is explained when neither procedure reproduces it but the printed load is the
    # factor times a compression that prints as the printed one (the thesis's own unrounded
    # value): the gap is then the last digit of a compression the thesis does not print.
    load_explained = {
        k: not procedure_ok[k]
        and scoring.rounds_to_printed(printed_load[k] / factor, compression[k])
        for k in TYPES
    }
    ledger.append(
        {
            "id": "members-design-loads",
            "topic": "design loads of the truss columns (sec. 4.4.2, 4.4.3)",
            "source_says": (
                f"P = {said('s442_load_cross')} N for the cross member and "
                f"{said('s443_load_diagonal')} N for the diagonal member (3 times the "
                f"printed worst-case compression, {compression['cross']} N and "
                f"{compression['diagonal']} N, sec. 4.3.2)"
            ),
            "finding": (
                f"The thesis's procedure, {factor:g} x its printed compression, gives "
                + "; ".join(
                    f"{factor:g} x {compression[k]} N = {procedure_load[k]:.4f} N for the "
                    f"{k} member ({verdict[k]})"
                    for k in TYPES
                )
                + ". "
                + " ".join(
                    f"The printed {k} load {said(f'{sec_of[k]}_load_{k}')} N is {factor:g} x "
                    f"a compression between {load_band[k][0]:.4f} and {load_band[k][1]:.4f} N, "
                    f"which the thesis prints as {compression[k]} N; the loads stage's "
                    f"{in_force}-convention compression is {in_force_compression[k]:.4f} N "
                    f"(why it differs from the thesis's FE value is the loads stage's finding)."
                    for k in TYPES
                    if not procedure_ok[k]
                )
                + f" The loads in force (convention {in_force}) are "
                + " and ".join(
                    f"{specs[k].load_n:.4f} N ({100 * (specs[k].load_n / printed_load[k] - 1):+.2f}"
                    f" % on the printed {k} load)"
                    for k in TYPES
                )
                + "; the structure's members follow them, and the rows of the printed designs "
                "are computed at the printed loads."
            ),
            "evidence": "; ".join(
                f"{k}: P = {specs[k].load_n:.4f} N gives r_l = "
                f"{run_values[k]['rl']:.4f} mm, r_d = {run_values[k]['rd']:.4f} mm, m = "
                f"{run_values[k]['mass']:.3f} kg; P = {thesis_specs[k].load_n:.4g} N gives "
                f"r_l = {thesis_values[k]['rl']:.4f} mm, r_d = {thesis_values[k]['rd']:.4f} "
                f"mm, m = {thesis_values[k]['mass']:.3f} kg; {factor:g} x the printed "
                f"compression gives {procedure_load[k]:.4f} N"
                for k in TYPES
            )
            + ". Printed cross-member design values reproduced at the printed load: "
            f"{sum(printed_ok('cross', q, v) for q, v in thesis_values['cross'].items())} of 4,"
            " at the loads in force: "
            f"{sum(printed_ok('cross', q, v) for q, v in run_values['cross'].items())} of 4.",
        }
    )

    # The diagonal's printed mass rolled up from its printed radii (Eqs 4.3, 4.7, 4.8), and
    # the band that the radii's last printed digits leave it.
    rl_id, rd_id = "s443_rl_diagonal", "s443_rd_diagonal"
    radii_band = [
        truss.rolled_up_mass(
            pub("s443_length_diagonal"),
            b_d,
            phi_d,
            (pub(rl_id) + sign * half_unit(published[rl_id])) * 1e-3,
            (pub(rd_id) + sign * half_unit(published[rd_id])) * 1e-3,
            cfg["truss_density_kg_per_m3"],
            cfg["joint_mass_fraction_1"],
        )
        for sign in (-1, 0, 1)
    ]
    radii_mass = radii_band[1]
    ledger.append(
        {
            "id": "members-diagonal-mass-from-radii",
            "topic": "diagonal member mass from its printed rod radii (sec. 4.4.3)",
            "source_says": (
                f"r_l = {said(rl_id)} mm, r_d = {said(rd_id)} mm, b = {said('s443_bays_diagonal')}"
                f", l = {said('s443_length_diagonal')} m: m_dm = {said('s443_mass_diagonal')} kg."
            ),
            "finding": (
                "The printed mass is the mass of the printed rods: Eqs 4.3, 4.7 and 4.8 rolled "
                f"up from the printed radii give {radii_mass:.2f} kg, and the radii's last "
                f"printed digits leave it between {radii_band[0]:.2f} and {radii_band[2]:.2f} "
                f"kg, which holds the printed {said('s443_mass_diagonal')} kg. The unrounded "
                "chain at the stated inputs (the same equations from P, l, a/l, b, phi) gives "
                f"{at_stated.mass_kg:.2f} kg, {100 * (at_stated.mass_kg / m_d - 1):+.2f} % on "
                f"the printed mass and {100 * (at_stated.mass_kg / radii_mass - 1):+.2f} % on "
                "the rolled-up one (see members-diagonal-inputs for the radii)."
            ),
            "evidence": (
                f"rolled-up mass {radii_band[1]:.4f} kg (radii at the low ends of their "
                f"rounding: {radii_band[0]:.4f} kg, high ends: {radii_band[2]:.4f} kg; "
                f"relative half-width {max(radii_band[2] - radii_mass, radii_mass - radii_band[0]) / radii_mass:.2e}); "
                f"stated inputs: r_l = {at_stated.longeron_radius_m * 1e3:.4f} mm, r_d = "
                f"{at_stated.diagonal_radius_m * 1e3:.4f} mm, m = {at_stated.mass_kg:.4f} kg."
            ),
        }
    )
    # A ledger entry is named only where it explains the difference, which the evidence shows.

    def explanation(k, q):
        if printed_ok(k, q, thesis_values[k][q]):
            return ""
        if k == "diagonal" and diagonal_explained:
            return "members-diagonal-inputs"
        return ""

    # What members-diagonal-inputs predicts of a radius: the input that, solved for, gives the
    # published mass reproduces the printed value, and the stated inputs' value lies that far
    # from it.
    best_field = max(inferred, key=lambda field: inferred[field][2])
    best_trial = inferred[best_field][1]
    inferred_value = {
        i: getattr(best_trial, attr) * scale for i, attr, scale in printed_checks if best_trial
    }

    def explanation_prediction(k, q, value):
        rid = f"{sec_of[k]}_{q}_{k}"
        if not explanation(k, q) or rid not in inferred_value:
            return ""
        return scoring.equals_prediction(inferred_value[rid], value)

    scoring.write_ledger(ledger, out.ledger)

    # --- reproduced values
    rep = [
        {
            "id": f"{sec_of[k]}_load_{k}",
            "reproduced": procedure_load[k],
            "ledger": "members-design-loads" if procedure_ok[k] or load_explained[k] else "",
            # what it predicts: the printed load is the factor times a compression that prints
            # as the printed one, so within the factor times its half unit of the procedure's
            "prediction": scoring.format_prediction(
                "within_abs", factor * half_unit(compression[k])
            )
            if load_explained[k]
            else "",
            "note": f"the thesis's procedure: {factor:g} x the printed sec. 4.3.2 compression "
            f"{compression[k]} N (loads.csv {compression_id[k]}); loads in force "
            f"({in_force}): {specs[k].load_n:.6g} N",
        }
        for k in TYPES
    ] + [
        {"id": "s442_length_cross", "reproduced": lengths["cross"], "note": "from the geometry"},
        {
            "id": "s443_length_diagonal",
            "reproduced": lengths["diagonal"],
            "note": "from the geometry",
        },
        {"id": "s442_imperfection_cross", "reproduced": specs["cross"].imperfection_m},
    ]
    for k in TYPES:
        sec, st_k, d = sec_of[k], studies[k], chosen[k]
        rep += [
            {
                "id": f"{sec}_phi_{k}",
                "reproduced": st_k.selected_phi_deg,
                "note": "lightest angle of the grid",
            },
            {
                "id": f"{sec}_bays_{k}",
                "reproduced": d.bays,
                "ledger": "members-bays",
                # what it predicts: the rounded integer optimum is the printed count
                "prediction": "digits:0.5",
                "note": f"integer optimum {st_k.optimum.bays:.0f} rounded",
            },
        ]
        notes = {"rl": "Eq 4.2 as derived (members-eq42)"}
        for q, v in thesis_values[k].items():
            row = {
                "id": f"{sec}_{q}_{k}",
                "reproduced": v,
                "ledger": explanation(k, q),
                "prediction": explanation_prediction(k, q, v),
                "note": f"at the printed inputs (P = {thesis_specs[k].load_n:.4g} N); "
                + (notes[q] + "; " if q in notes else "")
                + f"at the loads in force {run_values[k][q]:.6g}",
            }
            if k == "diagonal" and q == "mass":
                row.update(
                    reproduced=radii_mass,
                    ledger="members-diagonal-mass-from-radii"
                    if radii_band[0] <= m_d <= radii_band[2]
                    else "",
                    # what it predicts: the printed radii's rounding band holds the mass
                    prediction=scoring.span_prediction(m_d, [radii_band[0], radii_band[2]])
                    if radii_band[0] <= m_d <= radii_band[2]
                    else "",
                    note="Eqs 4.3, 4.7, 4.8 rolled up from the printed radii (members.csv "
                    f"{rl_id}, {rd_id}); at the printed inputs {v:.6g}",
                )
            rep.append(row)
    rep += [
        {"id": "s444_stick_mass", "reproduced": m_s, "note": "stick_mass_kg from the sizing stage"},
        {"id": "s444_tension_load", "reproduced": p_to, "note": "equal shares over the levels"},
        {
            "id": "s444_cord_diameter",
            "reproduced": cord.diameter_m * 1e3,
            "note": f"required {cord.required_diameter_m * 1e3:.3f} mm, rounded up",
        },
        {"id": "s444_cord_mass", "reproduced": cord.mass_kg, "note": "assumed Kevlar density"},
    ]
    scoring.write_reproduced(rep, out.reproduced)

    # --- members.json for the vibration and meteoroid stages
    t_spin = t_equal  # spin tension in every cross member and cord with all levels in place
    members = {
        "stick": interfaces.stick_member_record(stick, cfg["truss_youngs_modulus_pa"]),
        "cross": interfaces.truss_member_record(
            chosen["cross"], counts["cross"], spin_tension_n=t_spin
        ),
        "diagonal": interfaces.truss_member_record(chosen["diagonal"], counts["diagonal"]),
        "tension": interfaces.cord_member_record(
            cord, geometry.tension_only_count, cfg["cord_youngs_modulus_pa"], t_spin
        ),
    }
    prop_rows = []
    for kind, rec in members.items():
        prop_rows.append(
            {
                "member": kind,
                "construction": rec["construction"],
                "count": rec["count"],
                "length_m": rec["length_m"],
                "EA_n": rec["E_pa"] * rec["A_m2"],
                "EI_n_m2": rec["E_pa"] * rec["I_m4"],
                "mass_per_length_kg_per_m": rec["mass_per_length_kg_per_m"],
                "mass_kg": rec["mass_kg"],
                "rods": "; ".join(
                    f"{r['count']} {r['role']} {1e3 * r['diameter_m']:.4g} mm x "
                    f"{r['length_m']:.4g} m"
                    for r in rec["rods"]
                ),
            }
        )
    props = pd.DataFrame(prop_rows)
    io.write_csv(props, out.properties_csv)
    latex.write_table(
        props,
        out.properties_tex,
        columns=[
            "member",
            "count",
            "length_m",
            "EA_n",
            "EI_n_m2",
            "mass_per_length_kg_per_m",
            "mass_kg",
            "rods",
        ],
        headers={
            "member": "member",
            "count": "count",
            "length_m": "$l$ (m)",
            "EA_n": "$EA$ (N)",
            "EI_n_m2": "$EI$ (N\\,m$^2$)",
            "mass_per_length_kg_per_m": "$m/l$ (kg/m)",
            "mass_kg": "mass (kg)",
            "rods": "rods (per member)",
        },
        formats={
            "count": "{:.0f}",
            "length_m": "{:.5g}",
            "EA_n": "{:.3e}",
            "EI_n_m2": "{:.3e}",
            "mass_per_length_kg_per_m": "{:.4g}",
            "mass_kg": "{:.5g}",
        },
        align="lrrrrrrp{3.6cm}",
        size=r"\footnotesize",
        caption="Member properties handed to the vibration and meteoroid stages "
        "(members.json). The stick's mass per length includes its antenna elements; its mass "
        "does not. Truss-column masses include the joint allowance.",
        label="tab:members-properties",
    )
    io.write_json(
        interfaces.members_record(members, in_force, omega, m_s),
        out.members,
        digits=io.INTERFACE_DIGITS,
    )

    headline = {
        "load_convention": in_force,
        "cross_mass_kg": chosen["cross"].mass_kg,
        "diagonal_mass_kg": chosen["diagonal"].mass_kg,
        "cross_bays": chosen["cross"].bays,
        "diagonal_bays": chosen["diagonal"].bays,
        "cross_continuous_mass_kg": c.mass_kg,
        "cross_continuous_phi_deg": c.phi_deg,
        "tension_only_load_n": p_to,
        "cord_diameter_m": cord.diameter_m,
        "structure_mass_kg": total,
        "support_structure_mass_kg": support,
        "load_sets": alt_rows,
    }
    io.write_json(headline, out.headline)

    alt_other = alt_df[~alt_df.in_force]
    if len(alt_other):
        alt_text = " ".join(
            f"Designed to the loads of the \\texttt{{{latex.escape(r.convention)}}} convention "
            f"(cross {latex.fmt(r.cross_load_n)} N, diagonal {latex.fmt(r.diagonal_load_n)} N), "
            f"the {counts['cross']} cross members would weigh {latex.fmt(r.cross_mass_kg)} kg "
            f"each and the {counts['diagonal']} diagonal members "
            f"{latex.fmt(r.diagonal_mass_kg)} kg each, "
            f"{latex.fmt(r.support_truss_mass_kg)} kg in all: "
            f"{latex.fmt(r.change_vs_in_force_kg)} kg "
            f"({latex.fmt(100 * r.change_vs_in_force_kg / base_support, 3)}\\,\\%) "
            f"{'more' if r.change_vs_in_force_kg > 0 else 'less'} than with the loads in force."
            for r in alt_other.itertuples()
        )
    else:
        alt_text = (
            "The loads file of this run carries only the convention in force, so the cost of "
            "another convention is not computed here; change the loads stage's convention and "
            "rebuild to obtain it."
        )

    def shown(value, attr=None, scale=1.0):
        """A number for the prose, or a dash where the inverse solve found none."""
        if attr is not None:
            value = float("nan") if value is None else getattr(value, attr) * scale
        return value if math.isfinite(value) else "--"

    macros = {
        "LoadConvention": latex.escape(in_force),
        "AlternativeText": alt_text,
        "CrossLoad": round(specs["cross"].load_n, 4),
        "DiagonalLoad": round(specs["diagonal"].load_n, 4),
        "CrossLength": lengths["cross"],
        "DiagonalLength": lengths["diagonal"],
        "CrossCount": counts["cross"],
        "DiagonalCount": counts["diagonal"],
        "CordCount": geometry.tension_only_count,
        "Imperfection": specs["cross"].imperfection_m,
        "CrossBays": int(chosen["cross"].bays),
        "CrossBaysOpt": int(s_cross.optimum.bays),
        "DiagonalBays": int(chosen["diagonal"].bays),
        "DiagonalBaysOpt": int(s_diag.optimum.bays),
        "CrossMass": chosen["cross"].mass_kg,
        "DiagonalMass": chosen["diagonal"].mass_kg,
        "CrossPhi": s_cross.selected_phi_deg,
        "CrossLoadRatio": chosen["cross"].load_ratio,
        "CrossRl": chosen["cross"].longeron_radius_m * 1e3,
        "CrossRlPrinted": d_printed.longeron_radius_m * 1e3,
        "CrossRlThesis": at_thesis["cross"].longeron_radius_m * 1e3,
        "CrossMassThesis": at_thesis["cross"].mass_kg,
        "CrossMassPrinted": d_printed.mass_kg,
        "DiagonalMassStated": at_stated.mass_kg,
        "DiagonalMinStated": min_stated,
        "DiagonalInferredAol": shown(a_inf[0]),
        "DiagonalInferredLoad": shown(p_inf[0]),
        "DiagonalInferredLoadThird": shown(p_inf[0] / 3),
        "ContPhi": c.phi_deg,
        "ContBays": c.bays,
        "ContMass": c.mass_kg,
        "ContSaving": 100 * (1 - c.mass_kg / s_cross.chosen.mass_kg),
        "ContDiagPhi": s_diag.continuous.phi_deg,
        "ContDiagMass": s_diag.continuous.mass_kg,
        "ContDiagSaving": 100 * (1 - s_diag.continuous.mass_kg / s_diag.chosen.mass_kg),
        "StickMass": round(m_s),
        "SpinRate": omega,
        "Radius": radius,
        "NineMassTension": t_nine_mass,
        "SpinTension": t_equal,
        "TensionLoad": p_to,
        "CordRequired": cord.required_diameter_m * 1e3,
        "CordDiameter": cord.diameter_m * 1e3,
        "CordCapacity": cord.capacity_n,
        "CordMass": cord.mass_kg,
        "TribTensionLoad": cord_trib.design_load_n,
        "TribCordRequired": cord_trib.required_diameter_m * 1e3,
        "TotalMass": round(total),
        "SupportMass": round(support),
        "StickDesign": latex.escape(stick["design"]),
        "StickStructureMass": round(stick_structure),
        "ElementMass": round(element_mpl * stick["stick_length_m"]),
        "CordUtilisation": 100 * cord.utilisation,
        "ThesisDiagonalMass": pub("s443_mass_diagonal"),
        "ThesisDiagonalRl": pub("s443_rl_diagonal"),
        "ThesisDiagonalLoad": pub("s443_load_diagonal"),
        "ThesisCrossLoad": pub("s442_load_cross"),
        "ThesisDiagonalLength": published["s443_length_diagonal"],
        "ThesisCrossBays": round(pub("s442_bays_cross")),
        "ThesisDiagonalBays": round(pub("s443_bays_diagonal")),
        "DiagonalRl": at_thesis["diagonal"].longeron_radius_m * 1e3,
        "DiagonalRd": at_thesis["diagonal"].diagonal_radius_m * 1e3,
        "AolRl": shown(a_inf[1], "longeron_radius_m", 1e3),
        "AolRd": shown(a_inf[1], "diagonal_radius_m", 1e3),
        "LoadRl": shown(p_inf[1], "longeron_radius_m", 1e3),
        "LoadRd": shown(p_inf[1], "diagonal_radius_m", 1e3),
        "LengthInferred": shown(l_inf[0]),
        "LoadSets": len(sets),
        "DiagonalExcess": 100 * (chosen["diagonal"].mass_kg / pub("s443_mass_diagonal") - 1),
        "YoungsGPa": cfg["truss_youngs_modulus_pa"] / 1e9,
        "Density": cfg["truss_density_kg_per_m3"],
        "Aol": cfg["imperfection_ratio_1"],
        "JointPercent": 100 * cfg["joint_mass_fraction_1"],
        "StickJointPercent": 100 * cfg["stick_joint_mass_fraction_1"],
        "PhiGrid": ", ".join(f"{p:g}" for p in cfg["phi_grid_deg"]),
        "TCLevels": ", ".join(f"{z:g}" for z in sorted(geometry.tension_compression_levels_z_m)),
        "TOLevels": ", ".join(f"{z:g}" for z in sorted(geometry.tension_only_levels_z_m)),
        "LevelCount": len(geometry.levels_z_m),
        "TCLevelCount": n_tc,
        "DiagonalRise": geometry.diagonal_rise_m,
        "CordSafety": cfg["cord_safety_factor_1"],
        "CordStrengthMPa": cfg["cord_tensile_strength_pa"] / 1e6,
        "CordDensity": cfg["cord_density_kg_per_m3"],
        "TribShare": max(tributary.values()),
        "RadiiMass": round(radii_mass, 2),
        "RadiiMassLow": round(radii_band[0], 2),
        "RadiiMassHigh": round(radii_band[2], 2),
        "ThesisDiagonalRd": pub(rd_id),
        "StatedMass": round(at_stated.mass_kg, 2),
        "StatedOverRadiiPct": round(100 * (at_stated.mass_kg / radii_mass - 1), 2),
        "LoadFactor": factor,
        "CrossCompression": compression["cross"],
        "DiagonalCompression": compression["diagonal"],
        "DiagonalProcedureLoad": procedure_load["diagonal"],
        "DiagonalBandLow": round(load_band["diagonal"][0], 4),
        "DiagonalBandHigh": round(load_band["diagonal"][1], 4),
    }
    latex.write_macros(out.macros, "Members", macros)


if __name__ == "__main__":
    with figures.batch():  # the figures are written side by side at the end
        main(snakemake)  # noqa: F821
