"""How the loads stage's results are shown: its tables declared as data, its figures as
functions of the results, its macros, its headline and its scored rows.

The words are the paper's: table and figure captions in ``paper/sections/loads.tex``, the
ledger's in ``paper/ledger/loads.yaml``, the scored rows' notes in ``paper/notes/loads.yaml``.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from lss import loads as loads_lib
from lss.units import to_si
from pipeline import figures, latex, ledger_text
from pipeline.io import agreement, snap_round_off
from pipeline.record import Recorder
from pipeline.scoring import format_prediction
from studies.loads import LoadsInputs, LoadsResults
from studies.loads_findings import NOTE_KINDS

FORCE = "{:.4f}"
WORST = "{:.2f}"

TABLES = {
    "members": latex.Table(
        columns=("label", "type", "exact_point6", "point6_n", "point3_n"),
        headers={
            "label": "Member",
            "type": "Type",
            "exact_point6": r"Exact load, thrusters at point 6 ($W = m_s\Omega^2R$)",
            "point6_n": r"Pt.~6 (N)",
            "point3_n": r"Pt.~3 (N)",
        },
        formats={
            "label": lambda label: label,
            "exact_point6": lambda form: f"${form}$",
            "point6_n": FORCE,
            "point3_n": FORCE,
        },
    ),
    "summary": latex.Table(
        columns=(
            "type",
            "thesis_n",
            "thesis_design_n",
            "search_space_n",
            "one_node_n",
            "all_n",
            "all_with_spin_n",
            "needed_factor",
            "factor_covers_up_to",
        ),
        headers={
            "type": "Type",
            "thesis_n": "C-11",
            # the thesis's factor as the section's macro quotes it
            "thesis_design_n": r"\LoadsFactor$\times$C-11",
            "search_space_n": "Pts 3, 6",
            "one_node_n": "One point",
            "all_n": "All",
            "all_with_spin_n": "All, spin",
            "needed_factor": "Factor needed",
            "factor_covers_up_to": "Covers $k\\le$",
        },
        formats={
            "thesis_n": WORST,
            "thesis_design_n": WORST,
            "search_space_n": WORST,
            "one_node_n": WORST,
            "all_n": WORST,
            "all_with_spin_n": WORST,
            "needed_factor": WORST,
            "factor_covers_up_to": "{:d}",
        },
    ),
}


def frames(results: LoadsResults) -> dict[str, pd.DataFrame]:
    """The stage's tables, by output name (the CSV of each; ``members`` and ``summary`` are
    printed through :data:`TABLES`, the members with :func:`member_labels`)."""
    influence = pd.DataFrame(
        results.influence,
        columns=[f"n{n}_{a}" for n in range(1, 10) for a in loads_lib.AXES],
        index=range(1, 22),
    )
    return {
        "nodes": pd.DataFrame(results.nodes),
        "members": pd.DataFrame(results.members),
        "nodal_loads": pd.DataFrame(results.nodal_loads),
        "influence": influence.rename_axis("member").reset_index(),
        "worst": pd.DataFrame(results.worst_cases),
        "envelope": pd.DataFrame(results.envelope),
        "summary": pd.DataFrame(results.worst_by_type),
    }


def member_labels(results: LoadsResults, frame: pd.DataFrame) -> pd.DataFrame:
    """The member table with its printed labels: a dagger marks a misprinted Table C-4 form."""
    flagged = set(results.misprinted_members)
    return frame.assign(
        label=[f"P{j}" + (r"$^\dagger$" if j in flagged else "") for j in frame["member"]]
    )


def governing_figure(results: LoadsResults):
    """The governing case of each member type: the model coloured by member force."""
    fig = figures.plt.figure(figsize=(10.5, 3.9))
    ends = np.array([(a - 1, b - 1) for a, b, _ in loads_lib.MEMBERS])
    positions, half = results.positions, results.inputs.half_stick_length_m
    thrust_n = results.inputs.thrust_n
    cmap = figures.plt.get_cmap("coolwarm_r")
    for panel, case in enumerate(results.governing):
        ax = fig.add_subplot(1, 3, panel + 1, projection="3d")
        j, forces = case.member - 1, case.forces
        scale = np.max(np.abs(forces))
        for m, (a, b) in enumerate(ends):
            xyz = positions[[a, b]] / half
            ax.plot(*xyz.T, color=cmap(0.5 + 0.5 * forces[m] / scale), lw=4.5 if m == j else 2.0)
        ax.scatter(*(positions / half).T, color="k", s=10)
        firing = np.abs(case.thrust).sum(axis=1) > 0
        arrows = case.thrust[firing] / thrust_n * 0.35
        ax.quiver(*(positions[firing] / half).T, *arrows.T, color="darkgreen", lw=1.0)
        ax.set_title(
            f"{case.kind}: P{j + 1} = {forces[j]:.2f} N\n{case.firing} thrusters", fontsize=9
        )
        ax.set_xlabel("x/s", fontsize=8)
        ax.set_ylabel("y/s", fontsize=8)
        ax.set_zlabel("z/s", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.view_init(elev=18, azim=-60)
    bar = fig.colorbar(
        figures.plt.cm.ScalarMappable(norm=figures.plt.Normalize(-1.0, 1.0), cmap=cmap),
        ax=fig.axes,
        orientation="horizontal",
        fraction=0.04,
        pad=0.08,
    )
    bar.set_label("member force / largest |member force| (red: compression, blue: tension)")
    return fig


COLOURS = {"stick": "tab:blue", "cross": "tab:orange", "diagonal": "tab:green"}


def envelope_figure(results: LoadsResults):
    """The exact worst compression of each type against the thrusters firing, with the
    thesis's factored Table C-11 load."""
    fig, ax = figures.new(figsize=(6.0, 3.8))
    factor, envelope = results.inputs.thesis_factor, results.envelope
    for kind in loads_lib.MEMBER_TYPES:
        ax.plot(
            envelope["thrusters_firing"],
            -envelope[kind],
            "o-",
            ms=3,
            color=COLOURS[kind],
            label=f"{kind}, exact",
        )
        ax.axhline(
            -factor * results.by_type[kind]["thesis"],
            color=COLOURS[kind],
            ls="--",
            lw=1,
            label=f"{kind}, {factor:g} x Table C-11",
        )
    ax.set_xlabel("thrusters firing together, at most")
    ax.set_ylabel("worst compressive load (N)")
    ax.legend(fontsize=7, ncol=2)
    return fig


FIGURES = {"figure_governing": governing_figure, "figure_envelope": envelope_figure}


def exact_thrust_lbf(inputs: LoadsInputs) -> float:
    """The thrust, in lbf, of the one Table C-11 reading that takes a thrust other than the
    stage's (the thrust as exactly one pound-force)."""
    other = {float(r["thrust_n"]) for r in inputs.c11_readings} - {inputs.thrust_n}
    if len(other) != 1:
        raise ValueError(f"expected one Table C-11 reading with its own thrust, got {other}")
    return to_si(other.pop(), "newton", "lbf")


def level_nodes(results: LoadsResults, level: str) -> str:
    """The nodes of one level of the model as a range of their numbers (``1--3``)."""
    numbers = [
        int(n)
        for n, at in zip(results.nodes["node"], results.nodes["level"], strict=True)
        if at == level
    ]
    if numbers != list(range(numbers[0], numbers[-1] + 1)):
        raise ValueError(f"the {level} nodes {numbers} are not a range")
    return f"{numbers[0]}--{numbers[-1]}"


def macros(results: LoadsResults) -> dict:
    """The numbers the section quotes, by macro name (prefix ``Loads``)."""
    inputs, counts, printed = results.inputs, results.counts, results.inputs.printed
    factor, design = inputs.thesis_factor, results.design
    kinds = loads_lib.member_types()
    # one row of influence coefficients per member, one column (a unit solve) per thruster
    members, thrusters = results.influence.shape
    values = {
        "Members": members,
        "TopNodes": level_nodes(results, "top"),
        "CentreNodes": level_nodes(results, "centre"),
        "BottomNodes": level_nodes(results, "bottom"),
        "StickMembers": kinds.count(loads_lib.STICK),
        "CrossMembers": kinds.count(loads_lib.CROSS),
        "DiagMembers": kinds.count(loads_lib.DIAGONAL),
        # one equilibrium equation per node and axis: the rows of the equilibrium matrix
        "Equations": results.positions.size,
        "Thrusters": thrusters,
        "CFourCoefficients": sum(rid.startswith("C4_") for rid in printed),
        "ExactThrustLbf": exact_thrust_lbf(inputs),
        "Thrust": inputs.thrust_n,
        "HalfStick": inputs.half_stick_length_m,
        "Radius": inputs.circumradius_m,
        "StickMass": inputs.stick_mass_kg,
        "SpinRate": inputs.spin_rate_rad_s,
        "SpinPreload": results.preload_spin[0],
        "Rank": results.rank,
        "FeGap": latex.agreement(results.fe_gap_n, results.force_scale_n),
        "CFourWrong": counts["c4_wrong"],
        "Factor": factor,
        "SpinCrossMin": results.by_type["cross"]["all_spin"],
        "CEightWrong": counts["c8_wrong"],
        "FeListingMax": latex.number_tex(f"{results.facts['fe_listing_max_n']:.2g}"),
        "PrintedStick": latex.number_tex(f"{printed['C11_stick_min']}"),
        "PrintedCross": latex.number_tex(f"{printed['C11_cross_min']}"),
        "PrintedDiag": latex.number_tex(f"{printed['C11_diag_min']}"),
        "SpinRevPerHr": inputs.spin_rate_rev_per_hr,
        "Convention": design["convention"],
        "HandReadings": counts["hand_readings"],
        "HandEntries": counts["hand_entries"],
        "HandBestMisses": counts["hand_best_misses"],
        "ElevenReadings": counts["c11_readings"],
        "ElevenRows": counts["c11_rows"],
        "ElevenBestRows": counts["c11_best_rows"],
        "FeReadings": counts["fe_readings"],
        "FeBestMisses": counts["fe_best_misses"],
        "FrameSixteen": results.frame_p16_n,
        "PrintedFeSixteen": latex.number_tex(f"{printed['C6_fe_P16']}"),
    }
    for kind, short in (("stick", "Stick"), ("cross", "Cross"), ("diagonal", "Diag")):
        worst = results.by_type[kind]
        values |= {
            f"Thesis{short}": -worst["thesis"],
            f"ThesisDesign{short}": -factor * worst["thesis"],
            f"Search{short}": -worst["search"],
            f"OneNode{short}": -worst["one_node"],
            f"All{short}": -worst["all"],
            f"AllSpin{short}": -worst["all_spin"],
            f"Needed{short}": f"{worst['all'] / worst['thesis']:.2f}",
            f"Covers{short}": worst["covers"],
            f"Design{short}": design[f"{kind}_n"],
            f"Governing{short}": f"P{worst['governing']}",
        }
    return values


def headline(results: LoadsResults) -> dict:
    inputs, by_type = results.inputs, results.by_type
    return {
        "statically_determinate": results.statically_determinate,
        "rank": results.rank,
        "stick_mass_kg": inputs.stick_mass_kg,
        "spin_rate_rad_s": inputs.spin_rate_rad_s,
        "cross_spin_preload_n": results.preload_spin[0],
        "thesis_worst_n": results.thesis_worst_n,
        "exact_worst_n": {kind: worst["all"] for kind, worst in by_type.items()},
        "exact_worst_with_spin_n": {kind: worst["all_spin"] for kind, worst in by_type.items()},
        "search_space_worst_n": {kind: worst["search"] for kind, worst in by_type.items()},
        "design_loads": results.design,
        "fe_vs_equilibrium_max_n": snap_round_off(results.fe_gap_n, results.force_scale_n),
        # The config's geometry against the sizing stage's stick (a check, not an input).
        "sizing_radius_m": inputs.sizing_radius_m,
        "sizing_stick_length_m": inputs.sizing_stick_length_m,
        "geometry_matches_sizing": results.geometry_matches_sizing,
    }


def ledger_facts(results: LoadsResults, printed: Mapping) -> dict:
    """The facts the ledger's and notes' templates are filled from: the study's, the
    published values as printed, and the agreement of the two solves as the prose states it."""
    fe = results.facts["fe"]
    return {
        **results.facts,
        "printed": printed,
        "fe_solve_agreement": agreement(fe["gap_n"], fe["force_scale_n"]),
        "fe_reaction_agreement": agreement(fe["reaction_gap_n"], fe["load_scale_n"]),
    }


def record(
    recorder: Recorder,
    results: LoadsResults,
    note_templates: Mapping[str, str],
    entries: Mapping[str, Mapping[str, str]],
    facts: Mapping,
) -> None:
    """Hand the scored rows (with their notes, rendered per row) and the ledger entries the
    run recorded to ``recorder``."""
    used = {row.note for row in results.scored if row.note}
    unknown = sorted(used - set(note_templates))
    if unknown:
        raise ValueError(f"notes without words: {unknown}")
    stale = sorted(set(note_templates) - set(NOTE_KINDS))
    if stale:
        raise ValueError(f"notes templates of no kind of row: {stale}")
    for row in results.scored:
        note = ""
        if row.note:
            where = f"notes {row.note} ({row.id})"
            note = ledger_text.render(
                note_templates[row.note], {**facts, "row": row.note_facts}, where
            )
        prediction = format_prediction(*row.prediction) if row.prediction else ""
        recorder.value(row.id, row.reproduced, note=note, ledger=row.ledger, prediction=prediction)
    missing = sorted(set(results.recorded_ledger) - set(entries))
    if missing:
        raise ValueError(f"ledger entries without words: {missing}")
    for key in results.recorded_ledger:
        recorder.finding(key, **entries[key])
