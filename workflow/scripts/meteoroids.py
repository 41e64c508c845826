"""Meteoroid stage: flux and fracture statistics of rods, reflector pointing, the designed structure."""

import dataclasses
import math

import numpy as np
import pandas as pd

from lss import meteoroids as met
from lss.units import to_si
from pipeline import figures, latex, scoring, unit_factors
from pipeline.io import read_json, write_csv, write_json
from pipeline.scoring import read_published

# figures are recorded as they are made and written side by side at the end
figures.defer()

# factors that earlier jobs found: pint is imported only for a unit pair none has met
unit_factors.install()

sm = snakemake  # noqa: F821  (injected by Snakemake)
cfg = sm.params.cfg
out = sm.output
year = cfg["seconds_per_year_s"]
# The source's printed values, quoted in the ledger. One of them is data of the source: the
# printed rate law (coefficient and exponent), evaluated where the chapter evaluates it.
printed = read_published(sm.input.published).set_index("id")["published"].to_dict()


def environment(**overrides):
    values = {
        "flux_coefficient": cfg["flux_coefficient_per_m2_s"],
        "gamma": cfg["flux_mass_exponent"],
        "eta": cfg["shadowing_factor"],
        "average_speed_m_s": cfg["average_speed_m_per_s"],
        "penetration_k": cfg["penetration_k_cgs"],
        "mass_exponent": cfg["penetration_mass_exponent"],
        "density_exponent": cfg["penetration_density_exponent"],
        "velocity_exponent": cfg["penetration_velocity_exponent"],
        "density_g_cm3": to_si(cfg["meteoroid_density_kg_per_m3"], "kg/m^3", "g/cm^3"),
    }
    return met.Environment(**(values | overrides))


env = environment()
u = env.rms_speed_m_s
ratio = met.swept_area_ratio(env.gamma, env.mass_exponent, env.velocity_exponent)
q = env.gamma * env.velocity_exponent / (2 * env.mass_exponent)
mstar_coef, mstar_exp = env.critical_mass_law()
rate_s, rate_yr, rate_exp = met.fracture_rate_law(env, year)
# The chapter's own arithmetic: each step carried at the digits it prints.
source_law = met.rate_law_chain(env, cfg["source_rate_law_digits"])
exact_law = met.rate_law_chain(env)

# Derivation checks: each closed form of the chapter against direct quadrature.
checks = pd.DataFrame(
    [
        (
            "Eq 4: flux per unit density",
            met.one_sided_flux_factor_numeric(u),
            u / math.sqrt(6 * math.pi),
        ),
        (
            "Eq 7: cylinder hits per unit density",
            met.cylinder_hit_factor_numeric(u),
            math.pi * u / math.sqrt(6 * math.pi),
        ),
        ("Eq 9: average speed", met.average_speed_numeric(u), env.average_speed_m_s),
        ("Eq 17: fractures per m per s, d = 1 cm", met.fracture_rate_numeric(env, 0.01), rate_s),
        (
            "Eq 17: fractures per m per s, d = 1 mm",
            met.fracture_rate_numeric(env, 0.001),
            float(met.fracture_rate(env, 0.001)),
        ),
    ],
    columns=["check", "quadrature", "closed_form"],
)
checks["relative_difference"] = checks["quadrature"] / checks["closed_form"] - 1.0
write_csv(checks, out.checks_csv)
latex.write_table(
    checks,
    out.checks_tex,
    headers={
        "check": "closed form",
        "quadrature": "quadrature",
        "closed_form": "closed form value",
        "relative_difference": "relative difference",
    },
    formats={"quadrature": "{:.6g}", "closed_form": "{:.6g}", "relative_difference": "{:.1e}"},
    caption="The chapter's closed forms against direct numerical integration over the Gaussian velocity distribution and the mass spectrum.",
    label="tab:meteoroids-checks",
)

# Worked examples: linear and Poisson estimates for the configured cases.
examples = []
for case in cfg["examples"]:
    expected = (
        float(met.fracture_rate(env, case["diameter_m"], case["length_m"])) * case["years"] * year
    )
    # the printed law, evaluated as the chapter does for its worked probabilities
    printed_law = float(
        met.power_law_fractures(
            float(printed["ch4-rate-per-second"]),
            float(printed["ch4-rate-exponent"]),
            case["diameter_m"],
            case["length_m"],
            case["years"] * year,
            cfg["printed_law_diameter_unit_m"],
        )
    )
    examples.append(
        {
            "diameter_m": case["diameter_m"],
            "length_m": case["length_m"],
            "years": case["years"],
            "expected_fractures": expected,
            "poisson_probability": float(met.fracture_probability(expected)),
            "poisson_probability_10x_period": float(met.fracture_probability(10 * expected)),
            "printed_law_expected": printed_law,
        }
    )
examples = pd.DataFrame(examples)
write_csv(examples, out.examples_csv)
latex.write_table(
    examples,
    out.examples_tex,
    headers={
        "diameter_m": r"$d$ (m)",
        "length_m": r"$\ell$ (m)",
        "years": "years",
        "expected_fractures": "expected (linear)",
        "poisson_probability": r"$P$ (Poisson)",
        "poisson_probability_10x_period": r"$P$, ten times the period",
        "printed_law_expected": "printed law (expected)",
    },
    formats={c: "{:.3g}" for c in examples.columns},
    caption="Worked fracture probabilities: the linear estimate (expected number) and the Poisson probability of at least one fracture, and the expected number from the chapter's printed law.",
    label="tab:meteoroids-examples",
)

# Reflector pointing error (ch. 1 App. C).
r = cfg["reflector"]
impact = met.ReflectorImpact(
    particle_density=r["particle_density_kg_per_m3"],
    sheet_density=r["sheet_density_kg_per_m3"],
    areal_mass=r["areal_mass_kg_per_m2"],
    diameter=r["diameter_m"],
    particle_speed=r["particle_speed_m_per_s"],
    inertia_shape_factor=r["inertia_shape_factor"],
    penetrating_flux=r["penetrating_flux_per_m2_s"],
    control_frequency=r["control_frequency_rad_per_s"],
    life=r["life_s"],
    particle_to_sheet=r["particle_to_sheet_ratio"],
    small_particle_factor=r["small_particle_factor"],
)
pointing = met.reflector_pointing(impact)
damping = met.damping_for_error(pointing["damped_error_coefficient"], r["allowed_error_rad"])


# The appendix's own arithmetic: each step carried into the next at the digits it prints.
carried = r["source_carried_digits"]
source_chain = met.reflector_pointing(impact, carried)
source_damping = met.reflector_damping(impact, r["allowed_error_rad"], carried)
# Only the momentum rounded (the step the source rounds hardest), for the ledger.
momentum_only = {"particle_momentum_ns": carried["particle_momentum_ns"]}
momentum_chain = met.reflector_pointing(impact, momentum_only)
momentum_damping = met.reflector_damping(impact, r["allowed_error_rad"], momentum_only)


def excess(exact, source):
    return f"{100 * (exact / source - 1):+.2f} %"


def log_slope(field, step=1.01, **change):
    ((name, value),) = change.items()
    shifted = met.reflector_pointing(dataclasses.replace(impact, **{name: value * step}))
    return math.log(shifted[field] / pointing[field]) / math.log(step)


law = {
    "areal mass m'": log_slope("undamped_error_times_omega", areal_mass=impact.areal_mass),
    "diameter D": log_slope("undamped_error_times_omega", diameter=impact.diameter),
    "control frequency omega (damped)": log_slope(
        "damped_error_coefficient", control_frequency=impact.control_frequency
    ),
}
reflector_rows = pd.DataFrame(
    [(k, v) for k, v in pointing.items()] + [("damping_for_allowed_error", damping)],
    columns=["quantity", "value"],
)
write_csv(reflector_rows, out.reflector_csv)
latex.write_table(
    reflector_rows,
    out.reflector_tex,
    formats={"value": "{:.4g}"},
    caption="Micrometeoroid pointing error of a 100 m reflector (seed 003, ch. 1, App. C), every step recomputed.",
    label="tab:meteoroids-reflector",
)

# The structure designed in this run.
members = read_json(sm.input.members)["members"]
rods = []
for member_type, member in sorted(members.items()):
    for rod in member.get("rods", []):
        total = member.get("count", 1) * rod["count"] * rod["length_m"]
        rods.append(met.RodSet(member_type, rod["role"], rod["diameter_m"], total))
life_s = cfg["mission_life_years"] * year
risk = pd.DataFrame(met.structure_risk(env, rods, life_s, cfg["flux_model_min_mass_g"], year))
total_expected = float(risk["expected_fractures"].sum()) if len(risk) else 0.0
total_probability = float(met.fracture_probability(total_expected))
write_csv(risk, out.structure_csv)
latex.write_table(
    risk,
    out.structure_tex,
    columns=[
        "member_type",
        "role",
        "diameter_m",
        "total_length_m",
        "fractures_per_km_year",
        "expected_fractures",
        "probability",
        "in_flux_model_range",
    ],
    headers={
        "member_type": "member",
        "role": "rods",
        "diameter_m": r"$d$ (m)",
        "total_length_m": r"length (m)",
        "fractures_per_km_year": "per km-year",
        "expected_fractures": "expected",
        "probability": r"$P$",
        "in_flux_model_range": r"$m^*\ge$ model limit",
    },
    formats={
        c: "{:.3g}"
        for c in [
            "diameter_m",
            "total_length_m",
            "fractures_per_km_year",
            "expected_fractures",
            "probability",
        ]
    },
    caption=(
        "Expected meteoroid fractures and probability of at least one, over the mission life, for "
        "every set of rods of the structure designed in this run."
    ),
    label="tab:meteoroids-structure",
)

# Figures -------------------------------------------------------------------------------------
d_lo, d_hi = cfg["figure_diameter_range_m"]
diam = np.geomspace(d_lo, d_hi, 120)
fig, (ax1, ax2) = figures.new(1, 2, figsize=(9.0, 3.8))
styles = ["-", "--", ":", "-."]
for i, years in enumerate(cfg["figure_lives_years"]):
    for length, colour in zip(
        cfg["figure_lengths_m"], ["C0", "C1", "C2", "C3", "C4"], strict=False
    ):
        n = met.fracture_rate(env, diam, length) * years * year
        ax1.loglog(
            diam * 1000,
            met.fracture_probability(n),
            styles[i % 4],
            color=colour,
            label=f"{length:g} m, {years:g} yr",
        )
ax1.set_xlabel("rod diameter (mm)")
ax1.set_ylabel("probability of at least one fracture")
ax1.set_ylim(1e-6, 1.5)
ax1.legend(fontsize=6, ncol=2)
for i, years in enumerate(cfg["figure_lives_years"]):
    for d in (0.001, 0.01):
        lengths = np.geomspace(10, 1e5, 80)
        n = met.fracture_rate(env, d, lengths) * years * year
        ax2.loglog(
            lengths,
            met.fracture_probability(n),
            styles[i % 4],
            color="C0" if d < 0.005 else "C3",
            label=f"d = {d * 1000:g} mm, {years:g} yr",
        )
ax2.set_xlabel("total rod length (m)")
ax2.set_ylim(1e-6, 1.5)
ax2.legend(fontsize=6)
figures.save(fig, out.fig_probability)

fig, axes = figures.new(1, 3, figsize=(9.0, 3.0), sharey=True)
ranges = [
    ("flux exponent gamma", "gamma", cfg["sensitivity_gamma_range"], env.gamma),
    ("penetration constant k", "penetration_k", cfg["sensitivity_k_range_cgs"], env.penetration_k),
    (
        "meteoroid density (kg/m3)",
        "density_g_cm3",
        [to_si(v, "kg/m^3", "g/cm^3") for v in cfg["sensitivity_density_range_kg_per_m3"]],
        env.density_g_cm3,
    ),
]
sensitivity = []
for ax, (label, field, (lo, hi), base) in zip(axes, ranges, strict=True):
    values = np.linspace(lo, hi, 41)
    for d, colour in ((0.001, "C0"), (0.01, "C3")):
        base_rate = float(met.fracture_rate(env, d))
        rel = [float(met.fracture_rate(environment(**{field: v}), d)) / base_rate for v in values]
        shown = values * 1000 if field == "density_g_cm3" else values
        ax.semilogy(shown, rel, color=colour, label=f"d = {d * 1000:g} mm")
        sensitivity.append(
            {
                "parameter": field,
                "diameter_m": d,
                "low": lo,
                "high": hi,
                "rate_ratio_low": rel[0],
                "rate_ratio_high": rel[-1],
            }
        )
    ax.axvline(base * (1000 if field == "density_g_cm3" else 1), color="0.5", lw=0.8)
    ax.set_xlabel(label)
axes[0].set_ylabel("fracture rate / baseline")
axes[0].legend(fontsize=7)
figures.save(fig, out.fig_sensitivity)
write_csv(pd.DataFrame(sensitivity), out.sensitivity_csv)

fig, ax = figures.new(figsize=(5.0, 3.5))
g = np.geomspace(1e-5, 1e-1, 100)
ax.loglog(g, pointing["damped_error_coefficient"] / np.sqrt(g), label="damped, Eq C-21")
ax.axhline(pointing["undamped_error_rad"], color="C1", ls="--", label="undamped, 10 years")
ax.axhline(r["allowed_error_rad"], color="k", lw=0.8, label="allowed")
ax.axvline(damping, color="0.5", ls=":")
ax.set_xlabel("damping coefficient g = 2c/c_c")
ax.set_ylabel("maximum pointing error (rad)")
ax.legend(fontsize=8)
figures.save(fig, out.fig_reflector)

# Scorecard -----------------------------------------------------------------------------------
SOURCE_CHAIN = "the chapter's arithmetic, each step carried at its printed digits"
law_digits = cfg["source_rate_law_digits"]
carried_u = met.significant(u, law_digits["rms_speed_m_s"])
carried_e = met.significant(mstar_exp, law_digits["critical_mass_exponent"])
APPENDIX_CHAIN = "the appendix's arithmetic, each step carried at its printed digits"
reproduced = [
    {"id": "ch4-rms-speed", "reproduced": u / 1000},
    {
        "id": "ch4-density-constant",
        "reproduced": source_law["number_density_constant"],
        "ledger": "met-k-rounded-speed",
        "note": f"{SOURCE_CHAIN} (U = {carried_u / 1000:g} km/s)",
    },
    {"id": "ch4-ratio-exponent", "reproduced": q},
    {"id": "ch4-ratio-denominator", "reproduced": env.gamma / env.mass_exponent - 1},
    {"id": "ch4-ratio-gamma-argument", "reproduced": 2 + q},
    {"id": "ch4-ratio", "reproduced": ratio},
    {
        "id": "ch4-critical-mass-coefficient",
        "reproduced": source_law["critical_mass_coefficient_g"],
        "note": f"{SOURCE_CHAIN} (U = {carried_u / 1000:g} km/s)",
    },
    {"id": "ch4-critical-mass-exponent", "reproduced": mstar_exp},
    {
        "id": "ch4-rate-per-second",
        "reproduced": source_law["rate_coefficient_per_m_s"],
        "ledger": "met-rate-exponent",
        "note": SOURCE_CHAIN,
    },
    {
        "id": "ch4-rate-per-year",
        "reproduced": source_law["rate_coefficient_per_m_s"] * year,
        "ledger": "met-rate-exponent",
        "note": SOURCE_CHAIN,
    },
    {
        "id": "ch4-rate-exponent",
        "reproduced": source_law["rate_exponent"],
        "ledger": "met-rate-exponent",
        "note": f"{SOURCE_CHAIN} (1 - {carried_e:g} gamma)",
    },
    {
        "id": "ch4-probability-1cm",
        "reproduced": examples.loc[0, "printed_law_expected"],
        "ledger": "met-probability-period",
        "note": f"the printed law, expected fractures in {examples.loc[0, 'years']:g} years",
    },
    {
        "id": "ch4-probability-1mm",
        "reproduced": examples.loc[1, "printed_law_expected"],
        "ledger": "met-probability-period",
        "note": f"the printed law, expected fractures in {examples.loc[1, 'years']:g} year",
    },
    {
        "id": "ch4-flux-factor",
        "reproduced": checks.loc[0, "quadrature"] / u,
        "note": "quadrature of Eq 3 over the Gaussian velocity distribution",
    },
    {
        "id": "ch4-cylinder-factor",
        "reproduced": checks.loc[1, "quadrature"] / u,
        "note": "quadrature of the hit integral over the Gaussian velocity distribution",
    },
    {
        "id": "ch4-average-speed-factor",
        "reproduced": checks.loc[2, "quadrature"] / u,
        "note": "quadrature of the mean speed over the Gaussian velocity distribution",
    },
    {"id": "c-sheet-thickness", "reproduced": pointing["sheet_thickness_m"]},
    {"id": "c-particle-diameter", "reproduced": pointing["particle_diameter_m"]},
    {"id": "c-particle-mass", "reproduced": pointing["particle_mass_kg"]},
    {"id": "c-particle-momentum", "reproduced": pointing["particle_momentum_ns"]},
    {
        "id": "c-momentum-as-used",
        "reproduced": met.significant(
            source_chain["particle_momentum_ns"], carried["particle_momentum_ns"]
        ),
        "note": "the momentum carried at two digits from Eq C-8 on",
    },
    {
        "id": "c-single-impact",
        "reproduced": source_chain["single_impact_error_times_omega"],
        "ledger": "met-c8-rounded-momentum",
        "note": APPENDIX_CHAIN,
    },
    {"id": "c-impact-rate", "reproduced": source_chain["impact_rate_per_s"]},
    {
        "id": "c-minutes-between-impacts",
        "reproduced": source_chain["minutes_between_impacts"],
        "note": APPENDIX_CHAIN,
    },
    {"id": "c-impacts-in-life", "reproduced": source_chain["impacts_in_life"]},
    {
        "id": "c-amplification",
        "reproduced": source_chain["life_amplification"],
        "ledger": "met-c17-rounded-impacts",
        "note": APPENDIX_CHAIN,
    },
    {
        "id": "c-undamped-coefficient",
        "reproduced": source_chain["undamped_error_times_omega"],
        "ledger": "met-c8-rounded-momentum",
        "note": APPENDIX_CHAIN,
    },
    {
        "id": "c-undamped-error",
        "reproduced": source_chain["undamped_error_rad"],
        "ledger": "met-c8-rounded-momentum",
        "note": APPENDIX_CHAIN,
    },
    {"id": "c-damped-impacts", "reproduced": source_chain["damped_impacts"]},
    {
        "id": "c-damped-coefficient",
        "reproduced": source_chain["damped_error_coefficient"],
        "ledger": "met-c8-rounded-momentum",
        "note": APPENDIX_CHAIN,
    },
    {
        "id": "c-damping-appendix",
        "reproduced": source_damping,
        "ledger": "met-c8-rounded-momentum",
        "note": APPENDIX_CHAIN,
    },
    {
        "id": "c-damping-chapter",
        "reproduced": source_damping,
        "ledger": "met-c8-rounded-momentum",
        "note": APPENDIX_CHAIN,
    },
]
scoring.write_reproduced(reproduced, out.reproduced)

c7_printed = pointing["particle_momentum_ns"] / (
    impact.inertia_shape_factor * math.sqrt(2) * impact.areal_mass * impact.diameter**3
)
one_mm_ten_years = float(met.fracture_probability(10 * examples.loc[1, "expected_fractures"]))
ledger = [
    {
        "id": "met-k-rounded-speed",
        "topic": "Number-density constant K computed with a rounded U",
        "source_says": f"K = {printed['ch4-density-constant']} particles/m^3, from Eq 5 with U = {printed['ch4-rms-speed']} km/s.",
        "finding": (
            f"The source divided by U rounded to {law_digits['rms_speed_m_s']} digits; that reproduces its K (the row is scored so). "
            f"U unrounded (from V_ave = {env.average_speed_m_s / 1000:g} km/s by Eq 9) gives a K "
            + (
                "lower"
                if exact_law["number_density_constant"] < source_law["number_density_constant"]
                else "higher"
            )
            + " by the amount in the evidence."
        ),
        "evidence": f"U = {carried_u / 1000:g} km/s: K = {source_law['number_density_constant']:.4e}; U = {u / 1000:.5f} km/s: K = {exact_law['number_density_constant']:.4e} ({excess(exact_law['number_density_constant'], source_law['number_density_constant'])}).",
    },
    {
        "id": "met-rate-exponent",
        "topic": "Fracture-rate law multiplied out from the chapter's rounded factors",
        "source_says": f"N_f = {printed['ch4-rate-per-second']} d^{printed['ch4-rate-exponent']} fractures/m/s (d in cm), with the exponent 1 - {printed['ch4-critical-mass-exponent']} gamma.",
        "finding": (
            f"The chapter multiplies out U, K, the ratio {printed['ch4-ratio']} and m*(U) = {printed['ch4-critical-mass-coefficient']} d^{printed['ch4-critical-mass-exponent']} as it prints them; "
            f"redone so (the rows are scored so) its coefficients and exponent follow. The exact exponent is 1 - gamma/{env.mass_exponent:g}: "
            f"the rounded 1/{env.mass_exponent:g} = {printed['ch4-critical-mass-exponent']} moves its second decimal; the coefficients move far below their printed digits."
        ),
        "evidence": (
            f"Carried digits: coefficient {source_law['rate_coefficient_per_m_s']:.4e} /m/s ({source_law['rate_coefficient_per_m_s'] * year:.4e} /m/yr), exponent {source_law['rate_exponent']:.4f}. "
            f"Exact: coefficient {exact_law['rate_coefficient_per_m_s']:.4e} /m/s ({excess(exact_law['rate_coefficient_per_m_s'], source_law['rate_coefficient_per_m_s'])}), exponent {exact_law['rate_exponent']:.4f}; "
            f"Eq 17 in closed form {rate_s:.4e} /m/s."
        ),
    },
    {
        "id": "met-c8-rounded-momentum",
        "topic": "Appendix C carries its intermediate values at their printed digits",
        "source_says": (
            f"m_p V_p = {printed['c-particle-momentum']} N s, then Eq C-8 uses {printed['c-momentum-as-used']}, giving "
            f"{printed['c-single-impact']}/omega_c, {printed['c-undamped-error']} rad undamped, {printed['c-damped-coefficient']}/sqrt(g) damped and g = "
            f"{printed['c-damping-appendix']} ({printed['c-damping-chapter']} in sec. 3.4)."
        ),
        "finding": (
            "The appendix goes on with each number as it prints it ("
            + ", ".join(
                printed[k]
                for k in (
                    "c-momentum-as-used",
                    "c-single-impact",
                    "c-impact-rate",
                    "c-impacts-in-life",
                    "c-damped-impacts",
                    "c-damped-coefficient",
                )
            )
            + "); redone so, its chain reproduces every printed value (the rows are scored so). "
            "The unrounded chain gives the higher values in the evidence; the design keeps the unrounded chain."
        ),
        "evidence": (
            f"Carried digits: theta1 omega = {source_chain['single_impact_error_times_omega']:.4e}, undamped {source_chain['undamped_error_rad']:.4e} rad, "
            f"damped {source_chain['damped_error_coefficient']:.4e}/sqrt(g), g = {source_damping:.4e}. "
            f"Unrounded: theta1 omega = {pointing['single_impact_error_times_omega']:.4e} ({excess(pointing['single_impact_error_times_omega'], source_chain['single_impact_error_times_omega'])}), "
            f"undamped {pointing['undamped_error_rad']:.4e} rad ({excess(pointing['undamped_error_rad'], source_chain['undamped_error_rad'])}), "
            f"damped {pointing['damped_error_coefficient']:.4e}/sqrt(g) ({excess(pointing['damped_error_coefficient'], source_chain['damped_error_coefficient'])}), "
            f"g = {damping:.4e} ({excess(damping, source_damping)}). "
            f"Only the momentum rounded: theta1 omega = {momentum_chain['single_impact_error_times_omega']:.4e}, g = {momentum_damping:.4e}."
        ),
    },
    {
        "id": "met-c17-rounded-impacts",
        "topic": "2 sqrt(N_p) from the rounded impact count",
        "source_says": f"N_p = {printed['c-impacts-in-life']} impacts in 10 years, 2 sqrt(N_p) = {printed['c-amplification']}.",
        "finding": "The printed amplification is 2 sqrt of the impact count as printed (three digits), which the row is scored with; the unrounded count gives a slightly larger value.",
        "evidence": f"N_p = {source_chain['impacts_in_life']:.5g} carried as {met.significant(source_chain['impacts_in_life'], carried['impacts_in_life']):.3g}: 2 sqrt(N_p) = {source_chain['life_amplification']:.2f}; unrounded N_p = {pointing['impacts_in_life']:.5g}: {pointing['life_amplification']:.2f} ({excess(pointing['life_amplification'], source_chain['life_amplification'])}).",
    },
    {
        "id": "met-c7-misprint",
        "topic": "Eq C-7 lacks a factor pi",
        "source_says": "theta1 = m_p V_p k_p / (C_i sqrt(2) m' D^3 omega_c) (Eq C-7); Eq C-8 then divides by 0.15 x pi/sqrt(2).",
        "finding": "Substituting Eqs C-4 and C-6 with x_i = D/(2 sqrt 2) gives C_i (pi/sqrt 2) in the denominator, as Eq C-8 uses; Eq C-7 as printed is a misprint and would give a different number.",
        "evidence": f"Derived: theta1 omega = {pointing['single_impact_error_times_omega']:.4e}; Eq C-7 as printed: {c7_printed:.4e} (ratio {c7_printed / pointing['single_impact_error_times_omega']:.4f} = pi/2).",
    },
    {
        "id": "met-probability-period",
        "topic": "Which period and which estimate the 1 mm probability means",
        "source_says": f"For 1 mm rods and 1 km, the probability of a fracture in one year is about {printed['ch4-probability-1mm']}.",
        "finding": "The chapter evaluates its printed law (the expected number stands for the probability while it is small); the rows are scored so. The figure holds for one year, as the text says; the exact law and its Poisson probability also round to the printed digits. Over ten years a fracture is almost certain.",
        "evidence": f"1 mm, 1 km, one year: printed law {examples.loc[1, 'printed_law_expected']:.3f}, exact law expected {examples.loc[1, 'expected_fractures']:.3f}, Poisson {examples.loc[1, 'poisson_probability']:.3f}; ten years: Poisson {one_mm_ten_years:.3f}. 1 cm, 1 km, 10 years: printed law {examples.loc[0, 'printed_law_expected']:.4f}, exact law expected {examples.loc[0, 'expected_fractures']:.4f}, Poisson {examples.loc[0, 'poisson_probability']:.4f}.",
    },
    {
        "id": "met-eq8-scaling",
        "topic": "Eq 8 scaling checked against Appendix C's chain",
        "source_says": "theta_max = k m'^2 / (D^2 (omega^3 g)^(1/2)).",
        "finding": "Logarithmic derivatives of the recomputed chain confirm the exponents.",
        "evidence": "; ".join(f"{k}: {v:.3f}" for k, v in law.items()),
    },
    {
        "id": "met-tubes",
        "topic": "Swept-area criterion applied to every rod of the structure",
        "source_says": "The criterion suits solid unidirectional filamentary rods (ch. 4).",
        "finding": "We apply it to the outer diameter of every rod, tubes included; a thin-walled tube is more easily holed, so for tubes the estimate is optimistic. Rods whose critical mass falls below the flux model's lower limit are flagged.",
        "evidence": f"{int((~risk['in_flux_model_range']).sum()) if len(risk) else 0} of {len(risk)} rod sets lie below the {cfg['flux_model_min_mass_g']:g} g limit of the flux model.",
    },
]
scoring.write_ledger(ledger, out.ledger)

worst = risk.sort_values("expected_fractures", ascending=False).iloc[0] if len(risk) else None
headline = {
    "rms_speed_m_s": u,
    "swept_area_ratio": ratio,
    "rate_coefficient_per_m_s_cm": rate_s,
    "rate_exponent": rate_exp,
    "structure_expected_fractures": total_expected,
    "structure_probability": total_probability,
    "mission_life_years": cfg["mission_life_years"],
    "reflector_damping_required": damping,
}
write_json(headline, out.headline)
latex.write_macros(
    out.macros,
    "Met",
    {
        "RmsSpeed": u / 1000,
        "Ratio": ratio,
        "RateCoef": rate_s,
        "RateCoefYear": rate_yr,
        "RateExp": rate_exp,
        "MstarCoef": mstar_coef,
        "MstarExp": mstar_exp,
        "ProbOneCm": examples.loc[0, "poisson_probability"],
        "ProbOneMm": examples.loc[1, "poisson_probability"],
        "ProbOneMmTen": one_mm_ten_years,
        "Life": cfg["mission_life_years"],
        "StructExpected": total_expected,
        "StructProb": total_probability,
        "WorstMember": latex.escape(f"{worst['member_type']} {worst['role']}")
        if worst is not None
        else "--",
        "WorstExpected": float(worst["expected_fractures"]) if worst is not None else 0.0,
        "Damping": damping,
        "SourceDamping": source_damping,
        "PrintedLawOneCm": examples.loc[0, "printed_law_expected"],
        "PrintedLawOneMm": examples.loc[1, "printed_law_expected"],
        "UndampedError": pointing["undamped_error_rad"],
        "SingleImpact": pointing["single_impact_error_times_omega"],
        "ImpactMinutes": pointing["minutes_between_impacts"],
        "MaxCheck": float(checks["relative_difference"].abs().max()),
    },
)
figures.write_deferred()
