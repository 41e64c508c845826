"""The numbers the stages hand each other, each against an independent computation.

The spin, sizing, loads and members scripts run in-process, one after the other as the build
chains them (each reads the file its upstream stage wrote), with the shipped configuration read
through ``pipeline.configcheck`` as the Snakefile reads it; figures are drawn but not written.
Every value of ``selection.json``, ``stick_design.json``, ``design_loads.json`` and
``members.json`` is then recomputed here without the library: from the rules and formulas of
the source written out again (the selection rule, Eqs 2.4-2.26, Eqs 4.1-4.10) or by another
route (the nine-mass equilibrium in a rotated frame with its own supports, the truss-column
longeron by bisection on its equilibrium instead of the cubic of Eq 4.2).

Tolerances: the writers round every float to ``INTERFACE_DIGITS`` significant digits, so a
written value may differ from the exact one by half a unit of its last digit; on top of that
closed forms agree to 1e-12 relative, the direct equilibrium solve to 1e-12 once its condition
number is checked to allow it, and the two root-finding routes of the truss column (the cubic's
eigenvalues polished by a Newton step, and bisection down to one ulp of the radius) to 1e-12.
A stage is checked against the values it read as written upstream (each checked in its turn):
the half unit of the tenth digit of the spin rate alone moves the stick width by 2e-10. Each
file's keys are listed here: a key added or removed without this test knowing fails it.
"""

from __future__ import annotations

import csv
import math
import runpy
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from pipeline import configcheck, figures
from pipeline.io import INTERFACE_DIGITS, read_json
from tests.snakemake_rules import rule_table

ROOT = Path(__file__).resolve().parents[1]
CLOSED_FORM = 1e-12  # closed forms evaluated two ways: a few hundred ulps at most
EPS = np.finfo(float).eps

PUBLISHED = ROOT / "workflow" / "resources" / "published"


@pytest.fixture(scope="module")
def config():
    settings, _ = configcheck.build_config(
        ROOT / "config" / "config.yaml", {}, ROOT / "config" / "schema.yaml"
    )
    return settings


class Files(SimpleNamespace):
    """Snakemake's named file lists: read by attribute or by name."""

    def __getitem__(self, name):
        return getattr(self, name)


def _run_stage(stage, tmp, upstream, params):
    """The stage's script as its rule runs it: the rule's own files (published values, word
    templates, data) and outputs as Snakemake parses them, the upstream interfaces from
    ``upstream`` (the chain's earlier stages, in ``tmp``)."""
    rule = rule_table()[stage]
    out = tmp / stage
    out.mkdir()
    inputs = {
        name: str(ROOT / path)
        for name, path in rule["named_input"].items()
        if not path.startswith("results/")
    }
    assert {
        name for name, path in rule["named_input"].items() if path.startswith("results/")
    } == set(upstream), f"{stage}: the rule reads other upstream files"
    inputs |= {name: str(path) for name, path in upstream.items()}
    sm = SimpleNamespace(
        input=Files(**inputs),
        output=Files(**{name: str(out / Path(path).name) for name, path in rule["output"].items()}),
        params=SimpleNamespace(**params),
        log=[str(tmp / f"{stage}.log")],
    )
    script = str(ROOT / "workflow" / "scripts" / f"{stage}.py")
    # Scripts without a main() run on import with Snakemake's injected `snakemake`; the others
    # are imported and their main() called, as their `__main__` block does.
    namespace = runpy.run_path(script, init_globals={"snakemake": sm}, run_name=f"{stage}_stage")
    if "main" in namespace:
        namespace["main"](sm)
    return out


@pytest.fixture(scope="module")
def built(config, tmp_path_factory):
    """The four interface files, written by the stage scripts chained as in the build."""
    tmp = tmp_path_factory.mktemp("interfaces")
    with pytest.MonkeyPatch.context() as patch:
        # the figures are drawn but not written: writing them is most of a stage's time
        patch.setattr(figures, "save", lambda fig, _path: figures.plt.close(fig))
        patch.setattr(figures, "defer", lambda: None)
        patch.setattr(figures, "write_deferred", lambda workers=None: None)
        # the spin rule passes the sizing keys of Appendix B's sizing (SPIN_SIZING_KEYS); the
        # whole block holds them
        spin = _run_stage(
            "spin",
            tmp,
            {},
            {"cfg": config["spin"], "sizing": config["sizing"]},
        )
        sizing = _run_stage(
            "sizing",
            tmp,
            {"selection": spin / "selection.json"},
            {"cfg": config["sizing"]},
        )
        loads = _run_stage(
            "loads",
            tmp,
            {"stick_design": sizing / "stick_design.json", "spin": spin / "selection.json"},
            {"cfg": config["loads"]},
        )
        members = _run_stage(
            "members",
            tmp,
            {"loads": loads / "design_loads.json", "stick": sizing / "stick_design.json"},
            {"cfg": config["members"]},
        )
    return SimpleNamespace(
        selection=read_json(spin / "selection.json"),
        stick=read_json(sizing / "stick_design.json"),
        loads=read_json(loads / "design_loads.json"),
        members=read_json(members / "members.json"),
    )


def assert_written(value, exact, rel=CLOSED_FORM, what=""):
    """``value`` as written (``INTERFACE_DIGITS`` significant digits) against the ``exact``
    one: half a unit of the written last digit, plus ``rel`` for the two routes' round-off."""
    if exact == 0.0:
        assert value == 0.0, f"{what}: {value!r} written for an exact zero"
        return
    magnitude = max(abs(value), abs(exact))
    half_unit = 0.5 * 10.0 ** (math.floor(math.log10(magnitude)) - (INTERFACE_DIGITS - 1))
    gap = abs(value - exact)
    assert gap <= half_unit + rel * abs(exact), (
        f"{what}: written {value!r}, independent {exact!r} (gap {gap:.3e}, allowed "
        f"{half_unit:.3e} + {rel:g} relative)"
    )


# --- spin: the selection rule of sec. 3.1-3.2 ---------------------------------------------------
SELECTION_KEYS = {
    "spin_rate_rev_per_hr",
    "spin_rate_rad_s",
    "source",
    "weekly_precession_deg",
    "budget_deg_per_week",
    "margin_vs_budget_1",
    "margin_vs_requirement_1",
    "extrapolation_rule",
}


def independent_selection(config):
    """The least rate of the list whose week of Appendix B's 24-hour precession (times seven
    days, linear) stays within the budget 1 deg / (1 + 20 %), and the rate in rad/s by hand."""
    cfg = config["spin"]
    assert (cfg["precession_source"], cfg["extrapolation_rule"], cfg["budget_rule"]) == (
        "published",
        "linear",
        "divide",
    ), "the configuration changed the selection rule this check computes"
    with open(PUBLISHED / "spin.csv", encoding="utf-8", newline="") as handle:
        printed = {row["id"]: row["published"] for row in csv.DictReader(handle)}
    requirement = cfg["pointing_requirement_deg"]
    budget = requirement / (1.0 + cfg["other_sources_allowance_1"])
    for rate in sorted(cfg["spin_rates_rev_per_hr"]):
        weekly = float(printed[f"b-precess-{rate:g}"]) * cfg["attitude_adjustment_interval_days"]
        if weekly <= budget:
            break
    else:
        raise AssertionError("no listed rate meets the budget")
    return {
        "spin_rate_rev_per_hr": rate,
        "spin_rate_rad_s": rate * 2.0 * math.pi / 3600.0,  # one revolution = 2 pi rad, 1 h
        "source": "published",
        "weekly_precession_deg": weekly,
        "budget_deg_per_week": budget,
        "margin_vs_budget_1": (budget - weekly) / budget,
        "margin_vs_requirement_1": requirement / weekly - 1.0,
        "extrapolation_rule": "linear",
    }


def test_selection_values_follow_the_selection_rule(built, config):
    written, expected = built.selection, independent_selection(config)
    assert set(written) == SELECTION_KEYS
    assert set(expected) == SELECTION_KEYS
    for key, value in expected.items():
        if isinstance(value, str):
            assert written[key] == value, key
        else:
            assert_written(written[key], value, what=key)
    # the shipped inputs select the thesis's 12 rev/hr (sec. 3.2), 0.117 deg a day x 7
    assert written["spin_rate_rev_per_hr"] == 12.0


# --- sizing: Eqs 2.4-2.26 at the selected spin rate -------------------------------------------
STICK_KEYS = {
    "spin_rate_rad_s",
    "spin_rate_rev_per_hr",
    "segment_length_m",
    "segments",
    "stick_length_m",
    "radius_m",
    "element_mass_per_length_kg_per_m",
    "element_mass_kg",
    "youngs_modulus_pa",
    "density_kg_per_m3",
    "specific_stiffness_m2_per_s2",
    "mass_ratio_mode",
    "truss_load_model",
    "joint_mass_fraction",
    "tube",
    "truss",
    "design",
    "stick_structure_mass_kg",
    "stick_mass_includes_elements",
    "stick_mass_kg",
}
TUBE_KEYS = {"H_m", "t_m", "mass_kg", "A_m2", "I_m4", "mass_ratio"}
TRUSS_KEYS = {
    "H_m",
    "bays",
    "phi_deg",
    "D_longeron_m",
    "D_diagonal_m",
    "t_m",
    "mass_kg",
    "A_m2",
    "I_m4",
    "mass_ratio",
}


def independent_sticks(config, spin):
    """Tube and truss sticks of Chapter 2 at ``spin`` rad/s, m_r updated once (sec. 2.4)."""
    cfg = config["sizing"]
    assert (cfg["mass_ratio_mode"], cfg["truss_load_model"], cfg["imperfection_law"]) == (
        "single_update",
        "thesis",
        "step",
    ), "the configuration changed the sizing rules this check computes"
    rho, t = cfg["density_kg_per_m3"], cfg["wall_thickness_m"]
    # E0/rho_s as the tables use it: rounded to its significant digits (sizing-specific-stiffness)
    specific = float(
        f"{cfg['youngs_modulus_pa'] / rho:.{cfg['specific_stiffness_significant_digits'] - 1}e}"
    )
    length = cfg["stick_length_m"]
    half = cfg["design_segment_length_m"] / 2.0  # L
    allowed = cfg["accuracy_wavelength_fraction_1"] * cfg["speed_of_light_m_per_s"]
    allowed /= cfg["wave_frequency_hz"]  # lambda / 4
    delta = cfg["imperfection_1"]
    k_g = cfg["error_coefficient_1"] * delta / (1.0 + delta)
    centrifugal = spin**2 * cfg["radius_m"]
    margin, n = cfg["load_margin_1"], cfg["buckling_safety_factor_1"]
    elements = cfg["element_mass_per_length_kg_per_m"] * length

    def gyration(ratio):
        # margin * eps = allowed with eps = k g Q0 L^4 / (E0 I0), Q0 = rho A (1 + m_r) w^2 R
        return margin * k_g * (1.0 + ratio) * centrifugal * half**4 / (allowed * specific)

    def tube(ratio):
        width = math.sqrt(8.0 * gyration(ratio))  # thin tube: I / A = (H/2)^2 / 2
        area = math.pi * width * t
        return {
            "H_m": width,
            "t_m": t,
            "A_m2": area,
            "I_m4": math.pi * (width / 2.0) ** 3 * t,
            "mass_kg": rho * area * length,
            "mass_ratio": ratio,
        }

    def truss(ratio):
        phi = math.radians(cfg["diagonal_angle_deg"])
        required = math.sqrt(18.0 * gyration(ratio))  # I0/A_s = (A_l H^2/2) / (9 A_l)
        bays = math.floor(2.0 * half / (required * math.tan(phi)))  # Eq 2.14
        bay = 2.0 * half / bays
        spacing = bay / math.tan(phi)
        # the load per length on the stick, per unit rod area: rho 9 (1 + m_r) w^2 R (Eq 2.10)
        q_per_area = rho * 9.0 * (1.0 + ratio) * centrifugal
        # longeron: n x (force Q0 L^2 / (sqrt3 H_s)) = Euler load pi^2 E (pi D^3 t / 8) / bay^2
        # with Q0 = q A_l, A_l = pi D t; solved for D
        d_l = math.sqrt(
            n
            * q_per_area
            * half**2
            / (math.sqrt(3.0) * spacing)
            * 8.0
            * bay**2
            / (math.pi**2 * rho * specific)
        )
        # diagonal: n x (Q0 L / (2 sqrt3 cos phi)) = pi^2 E (pi D^3 t / 8) / l_d^2, Q0 = q A_d
        l_d = bay / math.sin(phi)
        d_d = math.sqrt(
            n
            * q_per_area
            * half
            / (2.0 * math.sqrt(3.0) * math.cos(phi))
            * 8.0
            * l_d**2
            / (math.pi**2 * rho * specific)
        )
        a_l, a_d = math.pi * d_l * t, math.pi * d_d * t
        area = 3.0 * a_l + 6.0 * a_d * l_d / bay  # six diagonals of length l_d in each bay
        return {
            "H_m": spacing,
            "bays": bays,
            "phi_deg": cfg["diagonal_angle_deg"],
            "D_longeron_m": d_l,
            "D_diagonal_m": d_d,
            "t_m": t,
            "A_m2": area,
            "I_m4": a_l * spacing**2 / 2.0,
            "mass_kg": rho * area * length,
            "mass_ratio": ratio,
        }

    first_tube, first_truss = tube(0.0), truss(0.0)
    return (
        tube(elements / first_tube["mass_kg"]),
        truss(elements / first_truss["mass_kg"]),
        specific,
        elements,
    )


def test_stick_design_values_follow_the_sizing_formulas(built, config):
    written, cfg = built.stick, config["sizing"]
    selection = independent_selection(config)
    # the stage computes with the rate as written (checked above against the exact one): the
    # half unit of its tenth digit moves H by up to 2.4e-10 relative, more than the writer's own
    # half unit of H, so the exact rate would not do here
    spin = built.selection["spin_rate_rad_s"]
    tube, truss, specific, elements = independent_sticks(config, spin)
    assert set(written) == STICK_KEYS
    assert set(written["tube"]) == TUBE_KEYS == set(tube)
    assert set(written["truss"]) == TRUSS_KEYS == set(truss)
    for part, expected in (("tube", tube), ("truss", truss)):
        for key, value in expected.items():
            if key == "bays":
                assert written[part][key] == value
            else:
                assert_written(written[part][key], value, what=f"{part}.{key}")
    assert cfg["downstream_design"] == "tube" and cfg["downstream_mass_includes_elements"]
    exact = {
        "spin_rate_rad_s": spin,
        "spin_rate_rev_per_hr": selection["spin_rate_rev_per_hr"],
        "segment_length_m": cfg["design_segment_length_m"],
        "segments": cfg["stick_length_m"] / cfg["design_segment_length_m"],
        "stick_length_m": cfg["stick_length_m"],
        "radius_m": cfg["radius_m"],
        "element_mass_per_length_kg_per_m": cfg["element_mass_per_length_kg_per_m"],
        "element_mass_kg": elements,
        "youngs_modulus_pa": cfg["youngs_modulus_pa"],
        "density_kg_per_m3": cfg["density_kg_per_m3"],
        "specific_stiffness_m2_per_s2": specific,
        "joint_mass_fraction": cfg["joint_mass_fraction_1"],
        "stick_structure_mass_kg": tube["mass_kg"],
        "stick_mass_kg": tube["mass_kg"] + elements,  # m_s with antenna elements (sec. 4.4.4)
    }
    for key, value in exact.items():
        assert_written(written[key], value, what=key)
    assert written["design"] == "tube"
    assert written["stick_mass_includes_elements"] is True
    assert (written["mass_ratio_mode"], written["truss_load_model"]) == ("single_update", "thesis")
    # the rate handed on is the one spin selected, as written there
    assert written["spin_rate_rad_s"] == built.selection["spin_rate_rad_s"]
    # the sized tube meets Eq 2.6 with the m_r it was sized for: margin x error = lambda / 4
    q0 = cfg["density_kg_per_m3"] * tube["A_m2"] * (1 + tube["mass_ratio"]) * spin**2
    error = k_error(cfg) * q0 * cfg["radius_m"] * (cfg["design_segment_length_m"] / 2) ** 4
    error /= specific * cfg["density_kg_per_m3"] * tube["I_m4"]
    allowed = cfg["accuracy_wavelength_fraction_1"] * cfg["speed_of_light_m_per_s"]
    allowed /= cfg["wave_frequency_hz"]
    assert cfg["load_margin_1"] * error == pytest.approx(allowed, rel=CLOSED_FORM)


def k_error(cfg):
    delta = cfg["imperfection_1"]
    return cfg["error_coefficient_1"] * delta / (1.0 + delta)


# --- loads: the nine-mass model of App. C solved in another frame ----------------------------
LOADS_KEYS = {
    "convention",
    "factor",
    "stick_n",
    "cross_n",
    "diagonal_n",
    "variants",
    "spin_rate_rad_s",
    "thrust_n",
}
VARIANT_KEYS = {"convention", "factor", "stick_n", "cross_n", "diagonal_n"}
# Fig. C-2 / Table C-3: the 21 members (node pairs, 1-based) and their types
NINE_MASS_MEMBERS = [
    (1, 3, "cross"),
    (1, 2, "cross"),
    (2, 3, "cross"),
    (3, 6, "stick"),
    (1, 4, "stick"),
    (2, 5, "stick"),
    (1, 6, "diagonal"),
    (2, 4, "diagonal"),
    (3, 5, "diagonal"),
    (4, 6, "cross"),
    (4, 5, "cross"),
    (5, 6, "cross"),
    (6, 9, "stick"),
    (4, 7, "stick"),
    (5, 8, "stick"),
    (6, 7, "diagonal"),
    (4, 8, "diagonal"),
    (5, 9, "diagonal"),
    (7, 9, "cross"),
    (7, 8, "cross"),
    (8, 9, "cross"),
]


class NineMass:
    """The free nine-mass truss in a frame turned and shifted from the thesis's (the member
    forces cannot depend on it): d'Alembert loads about the computed centre of mass, and the
    27 nodal equations reduced to 21 by dropping those of a 3-2-1 support (nodes 7, 8, 9), a
    square direct solve whose dropped equations must then hold by themselves."""

    def __init__(self, s, radius, stick_mass):
        # thesis frame: sticks 1-4-7, 2-5-8, 3-6-9 at the corners, levels z = s, 0, -s
        corners = [
            (-radius * math.sqrt(3) / 2, -radius / 2),
            (radius * math.sqrt(3) / 2, -radius / 2),
        ]
        corners.append((0.0, radius))
        thesis = np.array([[x, y, z] for z in (s, 0.0, -s) for x, y in corners])
        a, b, c = 0.7, -0.4, 1.1  # a rotation about three axes in turn
        rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
        ry = np.array([[math.cos(b), 0, math.sin(b)], [0, 1, 0], [-math.sin(b), 0, math.cos(b)]])
        rz = np.array([[math.cos(c), -math.sin(c), 0], [math.sin(c), math.cos(c), 0], [0, 0, 1]])
        self.turn = rz @ ry @ rx
        self.nodes = thesis @ self.turn.T + np.array([123.0, -456.0, 789.0])
        self.mass = stick_mass / 3.0
        self.centre = self.nodes.mean(axis=0)
        arms = self.nodes - self.centre
        self.inertia = self.mass * sum(np.dot(r, r) * np.eye(3) - np.outer(r, r) for r in arms)
        self.spin_axis = self.turn @ np.array([0.0, 0.0, 1.0])
        matrix = np.zeros((27, 21))
        for j, (na, nb, _) in enumerate(NINE_MASS_MEMBERS):
            along = self.nodes[nb - 1] - self.nodes[na - 1]
            along /= np.linalg.norm(along)
            matrix[3 * (na - 1) : 3 * na, j] += along  # a tension pulls node a towards b
            matrix[3 * (nb - 1) : 3 * nb, j] -= along
        dropped = [18, 19, 20, 22, 23, 26]  # node 7 (x, y, z), node 8 (y, z), node 9 (z)
        self.kept = [i for i in range(27) if i not in dropped]
        self.dropped = dropped
        self.matrix = matrix
        self.condition = np.linalg.cond(matrix[self.kept])

    def forces(self, thrusts, spin_rad_s):
        """Member forces (N, tension positive) for thrusts given in the thesis frame."""
        applied = np.asarray(thrusts, dtype=float) @ self.turn.T
        arms = self.nodes - self.centre
        accel = applied.sum(axis=0) / (9 * self.mass)
        alpha = np.linalg.solve(self.inertia, np.cross(arms, applied).sum(axis=0))
        radial = arms - np.outer(arms @ self.spin_axis, self.spin_axis)
        loads = (
            applied
            - self.mass * (accel + np.cross(alpha, arms))
            + self.mass * spin_rad_s**2 * radial
        ).reshape(-1)
        # equilibrium at each node: sum of member pulls + external load = 0
        p = np.linalg.solve(self.matrix[self.kept], -loads[self.kept])
        leftover = self.matrix[self.dropped] @ p + loads[self.dropped]
        assert np.max(np.abs(leftover)) <= 1e-9 * max(1.0, np.max(np.abs(loads)))
        return p


def thrusters(signs_by_node, thrust):
    out = np.zeros((9, 3))
    for node, signs in signs_by_node.items():
        out[node - 1] = thrust * np.asarray(signs, dtype=float)
    return out


def independent_design_loads(config, stick_mass):
    cfg = config["loads"]
    model = NineMass(cfg["half_stick_length_m"], cfg["circumradius_m"], stick_mass)
    # a direct solve is good to about cond x eps of its largest force: 1e-12 needs cond < 1e3
    assert model.condition * EPS < 1e-13, model.condition
    thrust, omega = cfg["thrust_n"], cfg["table_spin_rate_rad_s"]
    kinds = [kind for *_, kind in NINE_MASS_MEMBERS]
    # thesis convention: the factor on the member force of each Table C-11 combination
    cases = {case["row"]: case for case in cfg["table_c11_cases"]}
    thesis = {}
    for kind, row in (("stick", "stick_min"), ("cross", "cross_min"), ("diagonal", "diag_min")):
        case = cases[row]
        combo = thrusters({3: case["point3_signs"], 6: case["point6_signs"]}, thrust)
        force = model.forces(combo, omega)[case["member"] - 1]
        thesis[kind] = cfg["thesis_factor"] * max(0.0, -force)
    # exact convention: every thruster (27 = 9 nodes x 3 axes) off or at +-T; the force is linear
    # in each thrust, so the worst fires each one against its own influence coefficient
    assert cfg["max_simultaneous_thrusters"] == 27
    preload = model.forces(np.zeros((9, 3)), omega)
    unit = np.array(
        [model.forces(np.eye(27)[col].reshape(9, 3), 0.0) for col in range(27)]
    ).T  # 21 x 27, N per N
    worst = preload - thrust * np.abs(unit).sum(axis=1)
    for j in range(21):  # that combination fired at once gives the same force
        fired = thrusters({n + 1: -np.sign(unit[j, 3 * n : 3 * n + 3]) for n in range(9)}, thrust)
        assert model.forces(fired, omega)[j] == pytest.approx(worst[j], rel=CLOSED_FORM)
    exact = {
        kind: cfg["exact_factor"]
        * max(0.0, -min(w for w, k in zip(worst, kinds, strict=True) if k == kind))
        for kind in ("stick", "cross", "diagonal")
    }
    return thesis, exact


def test_design_loads_follow_the_nine_mass_equilibrium(built, config):
    written, cfg = built.loads, config["loads"]
    thesis, exact = independent_design_loads(config, built.stick["stick_mass_kg"])
    assert set(written) == LOADS_KEYS
    assert set(written["variants"]) == {"thesis", "exact"}
    for name, values, factor in (
        ("thesis", thesis, cfg["thesis_factor"]),
        ("exact", exact, cfg["exact_factor"]),
    ):
        variant = written["variants"][name]
        assert set(variant) == VARIANT_KEYS
        assert variant["convention"] == name
        assert variant["factor"] == factor
        for kind, value in values.items():
            assert_written(variant[f"{kind}_n"], value, what=f"{name}.{kind}_n")
    in_force = written["variants"][cfg["design_convention"]]
    assert {k: written[k] for k in VARIANT_KEYS} == in_force
    assert written["spin_rate_rad_s"] == cfg["table_spin_rate_rad_s"]
    assert written["thrust_n"] == cfg["thrust_n"]
    # the thesis's restricted search misses worse combinations: the exact envelope exceeds it
    # once the factor of 3 is taken off (Sec. 4.3.2: 4.50, 4.44, 5.75 N before the factor)
    for kind in ("stick", "cross", "diagonal"):
        assert exact[kind] > thesis[kind] / cfg["thesis_factor"]


# --- members: Eqs 4.1-4.10 -------------------------------------------------------------------
MEMBERS_TOP_KEYS = {"members", "load_convention", "spin_rate_rad_s", "stick_mass_kg"}
TRUSS_MEMBER_KEYS = {
    "length_m",
    "count",
    "A_m2",
    "I_m4",
    "mass_per_length_kg_per_m",
    "mass_kg",
    "E_pa",
    "construction",
    "bays",
    "phi_deg",
    "H_m",
    "design_load_n",
    "rods",
}
MEMBER_KEYS = {
    "stick": {
        "length_m",
        "count",
        "A_m2",
        "I_m4",
        "mass_per_length_kg_per_m",
        "structural_mass_per_length_kg_per_m",
        "element_mass_per_length_kg_per_m",
        "mass_kg",
        "E_pa",
        "construction",
        "segment_length_m",
        "segments",
        "rods",
    },
    "cross": TRUSS_MEMBER_KEYS | {"spin_tension_n"},
    "diagonal": TRUSS_MEMBER_KEYS,
    "tension": {
        "length_m",
        "count",
        "A_m2",
        "I_m4",
        "mass_per_length_kg_per_m",
        "mass_kg",
        "E_pa",
        "construction",
        "design_load_n",
        "spin_tension_n",
        "rods",
    },
}
ROD_KEYS = {"role", "diameter_m", "count", "length_m"}


def longeron_radius(load, length, bow, modulus, bays, phi):
    """r_l at which a longeron buckles over one bay exactly under its share of the bowed column's
    load, pi^3 E r^4 b^2 / (4 l^2) = P/3 + 2 M / (sqrt3 H), M = P a / (1 - P/P_E(r)): bisection
    (arrays of b at once), above the radius at which P_E = P (the whole column buckles)."""
    bays = np.asarray(bays, dtype=float)
    spacing = length / (bays * math.tan(phi))

    def excess(r):
        euler_column = math.pi**3 * modulus * r**2 / (2.0 * bays**2 * math.tan(phi) ** 2)
        moment = load * bow / (1.0 - load / euler_column)
        share = load / 3.0 + 2.0 * moment / (math.sqrt(3.0) * spacing)
        return math.pi**3 * modulus * r**4 * bays**2 / (4.0 * length**2) - share

    low = np.sqrt(2.0 * bays**2 * math.tan(phi) ** 2 * load / (math.pi**3 * modulus))
    high = 2.0 * low
    while np.any(excess(high) < 0):
        high = np.where(excess(high) < 0, 2.0 * high, high)
    for _ in range(200):  # halve until the bracket is one ulp wide
        mid = 0.5 * (low + high)
        below = excess(mid) < 0
        if np.all((mid == low) | (mid == high)):
            break
        low, high = np.where(below, mid, low), np.where(below, high, mid)
    return 0.5 * (low + high), spacing


def truss_column(cfg, load, length, bays, phi_deg):
    """One truss column (sec. 4.4.1-4.4.3) for ``bays`` (a number or an array)."""
    phi = math.radians(phi_deg)
    e, rho = cfg["truss_youngs_modulus_pa"], cfg["truss_density_kg_per_m3"]
    bow = cfg["imperfection_ratio_1"] * length
    r_l, spacing = longeron_radius(load, length, bow, e, bays, phi)
    bays = np.asarray(bays, dtype=float)
    euler_column = math.pi**3 * e * r_l**2 / (2.0 * bays**2 * math.tan(phi) ** 2)
    # diagonal: the amplified peak shear pi P a / l over the faces' diagonals (Eq 4.5), and a
    # diagonal of length l_d buckles under it: pi^2 E (pi r^4 / 4) / l_d^2 = P_d
    p_d = load * math.pi * bow / length / (1.0 - load / euler_column)
    p_d /= 2.0 * math.sqrt(3.0) * math.cos(phi)
    l_d = length / (bays * math.sin(phi))
    r_d = (4.0 * p_d * l_d**2 / (math.pi**3 * e)) ** 0.25
    rods = 3.0 * rho * math.pi * r_l**2 * length + 6.0 * bays * rho * math.pi * r_d**2 * l_d
    return {
        "r_l": r_l,
        "r_d": r_d,
        "l_d": l_d,
        "H": spacing,
        "mass": (1.0 + cfg["joint_mass_fraction_1"]) * rods,
    }


def independent_column(cfg, load, length):
    """The thesis's search: for each angle of the grid the integer b of least mass, the lightest
    angle, and its b reported to the nearest multiple of the step (sec. 4.4.2)."""
    bays = np.arange(1, cfg["bays_search_max_1"] + 1)
    best = {}
    for phi in cfg["phi_grid_deg"]:
        mass = truss_column(cfg, load, length, bays, phi)["mass"]
        best[phi] = (float(mass.min()), int(bays[np.argmin(mass)]))
        assert best[phi][1] < bays[-1]  # the optimum lies inside the searched range
    phi = min(best, key=lambda p: best[p][0])
    step = cfg["bay_count_step_1"]
    chosen = max(step, step * math.floor(best[phi][1] / step + 0.5))
    design = {k: float(v[0]) for k, v in truss_column(cfg, load, length, [chosen], phi).items()}
    return chosen, phi, design


def test_members_values_follow_the_member_formulas(built, config):
    written, cfg = built.members, config["members"]
    spin = built.selection["spin_rate_rad_s"]  # as handed on, checked above
    tube, _, _, elements = independent_sticks(config, spin)
    stick_mass = tube["mass_kg"] + elements
    loads = built.loads  # as handed on, checked above
    assert set(written) == MEMBERS_TOP_KEYS
    assert set(written["members"]) == set(MEMBER_KEYS)
    for kind, keys in MEMBER_KEYS.items():
        assert set(written["members"][kind]) == keys, kind
        for rod in written["members"][kind]["rods"]:
            assert set(rod) - {"wall_thickness_m"} == ROD_KEYS, kind
    assert written["load_convention"] == loads["convention"]
    assert_written(written["spin_rate_rad_s"], spin, what="spin_rate_rad_s")
    assert_written(written["stick_mass_kg"], stick_mass, what="stick_mass_kg")

    # geometry of sec. 4.1: sticks 1 km apart; diagonals rise between the truss levels
    spacing = cfg["stick_spacing_m"]
    levels = sorted(cfg["tension_compression_levels_z_m"])
    rise = levels[1] - levels[0]
    lengths = {"cross": spacing, "diagonal": math.sqrt(spacing**2 + rise**2)}
    counts = {"cross": 3 * len(levels), "diagonal": 3 * (len(levels) - 1)}
    omega = built.stick["spin_rate_rad_s"]
    m_s = built.stick["stick_mass_kg"]
    # spin tension (Eq 4.9): one level's equal share of m_s pulled out at m w^2 R, held by two
    # cross members at 30 deg to the radius: 2 T cos 30 = sqrt3 T
    n_levels = len(levels) + len(cfg["tension_only_levels_z_m"])
    spin_tension = m_s / n_levels * omega**2 * (spacing / math.sqrt(3.0)) / math.sqrt(3.0)
    for kind in ("cross", "diagonal"):
        load, length = loads[f"{kind}_n"], lengths[kind]
        bays, phi, column = independent_column(cfg, load, length)
        got = written["members"][kind]
        assert (got["bays"], got["phi_deg"], got["count"]) == (bays, phi, counts[kind]), kind
        area = math.pi * column["r_l"] ** 2
        exact = {
            "length_m": length,
            "A_m2": 3.0 * area,
            "I_m4": area * column["H"] ** 2 / 2.0,
            "mass_per_length_kg_per_m": column["mass"] / length,
            "mass_kg": column["mass"],
            "E_pa": cfg["truss_youngs_modulus_pa"],
            "H_m": column["H"],
            "design_load_n": load,
        }
        if kind == "cross":
            exact["spin_tension_n"] = spin_tension
        for key, value in exact.items():
            assert_written(got[key], value, what=f"{kind}.{key}")
        assert got["construction"] == "three-longeron double-laced truss of solid rods"
        longeron, diagonal = got["rods"]
        assert (longeron["role"], longeron["count"]) == ("longeron", 3)
        assert (diagonal["role"], diagonal["count"]) == ("diagonal", 6 * bays)
        assert_written(longeron["diameter_m"], 2 * column["r_l"], what=f"{kind} longeron")
        assert_written(longeron["length_m"], length, what=f"{kind} longeron length")
        assert_written(diagonal["diameter_m"], 2 * column["r_d"], what=f"{kind} diagonal")
        assert_written(diagonal["length_m"], column["l_d"], what=f"{kind} diagonal length")

    # tension-only cords (Eq 4.10): 1.5 x the spin tension on the least stocked diameter
    cord = written["members"]["tension"]
    design_load = cfg["cord_safety_factor_1"] * spin_tension
    step = cfg["cord_diameter_step_m"]
    required = math.sqrt(design_load / (cfg["cord_tensile_strength_pa"] * math.pi / 4.0))
    diameter = step * math.ceil(required / step)
    assert required / step % 1.0 > 1e-6  # not at a multiple of the step, where round-off decides
    area = math.pi * (diameter / 2.0) ** 2
    exact = {
        "length_m": spacing,
        "A_m2": area,
        "I_m4": math.pi * (diameter / 2.0) ** 4 / 4.0,
        "mass_kg": cfg["cord_density_kg_per_m3"] * area * spacing,
        "mass_per_length_kg_per_m": cfg["cord_density_kg_per_m3"] * area,
        "E_pa": cfg["cord_youngs_modulus_pa"],
        "design_load_n": design_load,
        "spin_tension_n": spin_tension,
    }
    for key, value in exact.items():
        assert_written(cord[key], value, what=f"tension.{key}")
    assert cord["count"] == 3 * len(cfg["tension_only_levels_z_m"])
    assert cord["construction"] == "Kevlar cord"
    (rod,) = cord["rods"]
    assert (rod["role"], rod["count"]) == ("cord", 1)
    assert_written(rod["diameter_m"], diameter, what="cord diameter")
    assert_written(rod["length_m"], spacing, what="cord length")

    # the stick as sized upstream, with its antenna elements in the vibrating mass
    stick = written["members"]["stick"]
    length = config["sizing"]["stick_length_m"]
    segment = config["sizing"]["design_segment_length_m"]
    element_mpl = config["sizing"]["element_mass_per_length_kg_per_m"]
    exact = {
        "length_m": length,
        "A_m2": tube["A_m2"],
        "I_m4": tube["I_m4"],
        "mass_kg": tube["mass_kg"],
        "mass_per_length_kg_per_m": tube["mass_kg"] / length + element_mpl,
        "structural_mass_per_length_kg_per_m": tube["mass_kg"] / length,
        "element_mass_per_length_kg_per_m": element_mpl,
        "E_pa": cfg["truss_youngs_modulus_pa"],
        "segment_length_m": segment,
    }
    for key, value in exact.items():
        assert_written(stick[key], value, what=f"stick.{key}")
    assert (stick["count"], stick["construction"]) == (3, "tube")
    assert stick["segments"] == round(length / segment) == 4
    (rod,) = stick["rods"]
    assert (rod["role"], rod["count"]) == ("tube", 4)
    assert_written(rod["diameter_m"], tube["H_m"], what="stick tube diameter")
    assert_written(rod["length_m"], segment, what="stick tube length")
    assert_written(rod["wall_thickness_m"], tube["t_m"], what="stick wall")
