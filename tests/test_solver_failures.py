"""Solver failures: each raises SolverError naming what failed and with which inputs, and a job
that meets one fails, says so, and leaves none of its outputs behind.

Covered: a BVP that does not converge (lss.booms), a singular stiffness and an unbalanced
equilibrium (lss.loads), a truss column with no feasible design (lss.members_truss), an
eigen-solve with a negative eigenvalue or an indefinite mass (lss.femodal, lss.vibration).

The library cases go through each module's public API with inputs that defeat the solve; the
workflow case runs a real stage on a configuration that passes the schema but that the solver
cannot meet (a mesh limit far too small for the requested tolerance).
"""

from __future__ import annotations

import copy
import math
import re

import numpy as np
import pytest

from lss import booms, loads
from lss.errors import SolverError
from tests.designs import RAE_BOOM, RAE_ORBIT, RAE_THETA0
from tests.workflow_util import copy_project, load_config, override_args, snakemake, write_config

# A boom that the collocation solver can meet only with a fine mesh (the RAE boom of seed 001
# in SI; the exact values do not matter for the failure, only that they are named).
BOOM, ORBIT, THETA0 = RAE_BOOM, RAE_ORBIT, RAE_THETA0


def _assert_names(error: SolverError, *fragments: str) -> None:
    text = str(error)
    for fragment in fragments:
        assert re.search(fragment, text), f"message lacks {fragment!r}: {text}"


def test_collocation_that_cannot_converge_names_the_solve_and_the_boom():
    with pytest.raises(SolverError) as caught:
        booms.solve_boom(BOOM, ORBIT, THETA0, max_nodes=100, tolerance=1.0e-13)
    _assert_names(
        caught.value,
        r"solve_bvp did not converge",
        r"load factor 0\.25",
        r"mesh nodes",  # scipy's own reason is passed on
        r"l=228\.6 m",
        r"EI=4\.13253 N m\^2",
        r"theta0=22\.5 deg",
        r"alpha=90 deg",
        r"field=linear",
    )


def test_shooting_that_cannot_converge_names_the_solve_and_the_boom():
    # A hundredth of the stiffness: one load step from the straight boom is far outside the
    # Newton basin of the root values, so the shooting search gives up.
    soft = booms.Boom(**{**BOOM.__dict__, "bending_stiffness_n_m2": 4.13253e-3})
    with pytest.raises(SolverError) as caught:
        booms.shoot_boom(soft, ORBIT, THETA0, continuation_steps=1, samples=21)
    _assert_names(
        caught.value, r"shooting", r"did not converge", r"EI=0\.00413253", r"theta0=22\.5"
    )


def test_unknown_gravity_field_is_refused_before_solving():
    bad = booms.Environment(**{**ORBIT.__dict__, "field": "newtonian"})
    with pytest.raises(ValueError, match="newtonian"):
        booms.solve_boom(BOOM, bad, THETA0)


@pytest.fixture
def model():
    return loads.NineMassModel(
        half_stick_length_m=500.0, circumradius_m=577.35, stick_mass_kg=900.0
    )


def test_singular_stiffness_matrix_names_the_restraints_and_geometry(model):
    # One node pinned leaves the truss free to rotate about it: K_ff is singular.
    with pytest.raises(SolverError) as caught:
        loads.stiffness_member_forces(model, np.zeros((9, 3)), {7: (0, 1, 2)})
    _assert_names(
        caught.value,
        r"stiffness matrix is singular",
        r"condition",
        r"\{7: \(0, 1, 2\)\}",
        r"s=500\.0 m",
        r"R=577\.35 m",
    )


def test_unbalanced_equilibrium_names_the_residual_and_geometry(model):
    unbalanced = np.zeros((9, 3))
    unbalanced[4, 2] = 10.0  # a net force: the 27 equilibrium equations have no solution
    with pytest.raises(SolverError) as caught:
        loads.member_forces(model, unbalanced)
    _assert_names(
        caught.value,
        r"not self-equilibrated",
        r"residual [0-9.e+-]+ N",
        r"loads norm 1\.000e\+01",
        r"s=500\.0 m",
        r"R=577\.35 m",
    )


def test_adequate_restraints_do_solve(model):
    # The contrast that makes the singular case meaningful: six independent restraints suffice.
    restraints = {7: (0, 1, 2), 8: (1, 2), 9: (2,)}
    loads_ = loads.external_loads(model, loads.thrust_array({6: (10.0, 0.0, 0.0)}), 0.0)
    forces, reactions = loads.stiffness_member_forces(model, loads_, restraints)
    assert np.all(np.isfinite(forces))
    assert np.allclose(forces, loads.member_forces(model, loads_), atol=1e-6)
    assert np.all(np.isfinite(reactions))


def test_invalid_model_inputs_are_refused_with_their_name():
    with pytest.raises(ValueError, match="stick_mass_kg must be positive"):
        loads.NineMassModel(half_stick_length_m=500.0, circumradius_m=577.35, stick_mass_kg=0.0)
    with pytest.raises(ValueError, match="thruster node 10"):
        loads.thrust_array({10: (1.0, 0.0, 0.0)})


@pytest.mark.slow
@pytest.mark.workflow
def test_a_failing_solve_fails_its_job_and_leaves_no_output(tmp_path):
    work = copy_project(tmp_path / "project")
    config = copy.deepcopy(load_config(work))
    config["booms"]["solver"].update(max_nodes=100, collocation_tolerance=1.0e-13)
    override = write_config(work, config)
    proc = snakemake(work, "results/booms/reproduced.csv", *override_args(override), check=False)
    text = proc.stdout + proc.stderr
    log = work / "results" / "logs" / "booms.log"
    text += log.read_text() if log.exists() else ""
    assert proc.returncode != 0, "the job succeeded although the solve cannot converge"
    assert "Error in rule booms" in text
    assert "SolverError" in text and "solve_bvp did not converge" in text, text[-3000:]
    assert "theta0=" in text and "EI=" in text
    booms_dir = work / "results" / "booms"
    left = sorted(p.name for p in booms_dir.iterdir()) if booms_dir.exists() else []
    assert left == [], f"a failed job left outputs behind: {left}"


# --- lss.members: a truss column with no feasible design -------------------------------------


@pytest.fixture
def column():
    from lss import members_truss

    spec = members_truss.TrussColumnSpec(
        load_n=100.0,
        length_m=250.0,
        imperfection_ratio=1.0e-3,
        youngs_modulus_pa=1.3e11,
        density_kg_per_m3=1522.0,
        joint_mass_fraction=0.15,
    )
    return members_truss, spec


def test_a_bay_search_that_ends_on_its_limit_names_the_column(column):
    truss, spec = column
    with pytest.raises(SolverError) as caught:
        truss.best_integer_bays(spec, 30.0, 1)
    _assert_names(
        caught.value,
        r"mass still falls at the search limit b=1",
        r"P=100\.0 N",
        r"l=250\.0 m",
        r"phi=30\.0 deg",
        r"raise bays_search_max",
    )


def test_an_angle_optimum_on_the_bound_is_refused(column):
    truss, spec = column
    with pytest.raises(SolverError) as caught:
        truss.continuous_optimum(spec, (1.0, 2.0), 10.0)
    _assert_names(caught.value, r"not interior", r"\[1\.0, 2\.0\] deg", r"P=100\.0 N")


def test_an_input_search_with_no_root_in_its_bracket_names_the_field(column):
    truss, spec = column
    with pytest.raises(SolverError) as caught:
        truss.solve_for_input(spec, 10.0, 30.0, "load_n", 1.0e-9, (1.0, 2.0))
    _assert_names(caught.value, r"no load_n in \[1\.0, 2\.0\]", r"mass 1e-09 kg", r"b=10\.0")


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"load_n": -1.0}, r"load_n must be positive, got -1\.0"),
        ({"length_m": 0.0}, r"length_m must be positive"),
        ({"imperfection_ratio": 0.0}, r"need a/l > 0"),
        ({"joint_mass_fraction": -0.1}, r"joint mass fraction >= 0"),
    ],
)
def test_an_infeasible_column_specification_is_refused(column, change, message):
    from lss.errors import DesignError

    truss, spec = column
    with pytest.raises(DesignError, match=message):
        truss.TrussColumnSpec(**{**spec.__dict__, **change})


@pytest.mark.parametrize(
    ("bays", "phi", "message"), [(0.0, 30.0, r"bays must be positive"), (4, 90.0, r"\(0, 90\)")]
)
def test_an_impossible_column_geometry_is_refused(column, bays, phi, message):
    from lss.errors import DesignError

    truss, spec = column
    with pytest.raises(DesignError, match=message):
        truss.design(spec, bays, phi)


def test_the_determinacy_report_of_the_nine_mass_truss(model):
    info = loads.determinacy(model.positions())
    sv = np.linalg.svd(loads.equilibrium_matrix(model.positions()), compute_uv=False)
    assert {k: info[k] for k in ("equations", "members", "rank", "rigid_body_modes")} == {
        "equations": 27,
        "members": 21,
        "rank": 21,
        "rigid_body_modes": 6,
    }
    assert info["statically_determinate"] is True
    assert info["smallest_singular_value"] == pytest.approx(float(sv[-1]), rel=1e-12)
    assert info["smallest_singular_value"] > 1e-9 * sv[0]  # full column rank: 21 of 21


@pytest.mark.parametrize("name", ["half_stick_length_m", "circumradius_m", "stick_mass_kg"])
@pytest.mark.parametrize("bad", [0.0, -1.0])
def test_the_model_names_a_non_positive_input_and_its_value(name, bad):
    values = {"half_stick_length_m": 500.0, "circumradius_m": 577.35, "stick_mass_kg": 900.0}
    with pytest.raises(ValueError) as caught:
        loads.NineMassModel(**{**values, name: bad})
    assert str(caught.value) == f"{name} must be positive, got {bad!r}"


def test_a_thruster_off_the_truss_is_named():
    with pytest.raises(ValueError) as caught:
        loads.thrust_array({0: (1.0, 0.0, 0.0)})
    assert str(caught.value) == "thruster node 0 is not one of 1..9"
    t = loads.thrust_array({2: (1, 2, 3), 9: (0.5, 0.0, -1.0)})
    assert t.dtype == float and t.shape == (9, 3)
    assert t[1].tolist() == [1.0, 2.0, 3.0] and t[8].tolist() == [0.5, 0.0, -1.0]
    assert np.count_nonzero(t) == 5


def test_a_tiny_imbalance_is_caught_relative_to_the_loads(model):
    balanced = loads.external_loads(model, loads.thrust_array({6: (1.0e-3, 0.0, 0.0)}), 0.0)
    assert np.all(np.isfinite(loads.member_forces(model, balanced)))
    unbalanced = balanced.copy()
    unbalanced[0, 0] += 1.0e-6  # small, but a thousandth of the loads: not round-off
    with pytest.raises(SolverError, match="not self-equilibrated"):
        loads.member_forces(model, unbalanced)


# --- lss.femodal / lss.vibration: an eigen-solve with negative frequencies -------------------


def _assembled(stiffness, mass):
    from lss import femodal

    return femodal.Assembled(
        stiffness=np.asarray(stiffness, dtype=float),
        mass=np.asarray(mass, dtype=float),
        node_xyz=np.zeros((1, 3)),
        node_dofs=np.zeros((1, 3), dtype=int),
        node_frames=np.eye(3)[None],
        member_nodes=((0,),),
    )


def test_a_stiffness_with_a_negative_eigenvalue_is_refused_with_its_label():
    from lss import femodal

    assembled = _assembled(np.diag([-4.0, 2.0, 3.0]), np.eye(3))
    with pytest.raises(SolverError) as caught:
        femodal.solve_modes(assembled, "compressed column")
    _assert_names(
        caught.value,
        r"compressed column \(3 DOF\)",
        r"negative eigenvalue -4\.000e\+00",
        r"not positive semi-definite",
    )
    # Fixing the soft DOF removes the negative eigenvalue: the same model then solves.
    modes = femodal.solve_modes(assembled, "compressed column", fixed_dofs=[0])
    assert modes.frequencies_hz == pytest.approx(np.sqrt([2.0, 3.0]) / (2 * np.pi))


def test_a_mass_matrix_that_is_not_positive_definite_is_refused():
    from lss import femodal

    assembled = _assembled(np.eye(2), np.diag([1.0, -1.0]))
    with pytest.raises(SolverError, match=r"model \(2 DOF\) failed: the mass matrix is not posi"):
        femodal.solve_modes(assembled)


def test_a_beam_compressed_past_buckling_names_its_inputs():
    from lss import vibration

    # Euler load of the simply supported beam: pi^2 EI / l^2 = 9.87 N for EI = 100, l = 10.
    ok = vibration.tensioned_beam_frequencies_hz(100.0, -9.0, 1.0, 10.0, 3)
    assert np.all(ok > 0)
    with pytest.raises(SolverError) as caught:
        vibration.tensioned_beam_frequencies_hz(100.0, -10.0, 1.0, 10.0, 3)
    _assert_names(caught.value, r"EI=100\.0 N m\^2", r"l=10\.0 m", r"axial force -10\.0 N")


def _geometry(**change):
    from lss import members

    values = {
        "stick_spacing_m": 1000.0,
        "stick_length_m": 1000.0,
        "tension_compression_levels_z_m": (-500.0, 0.0, 500.0),
        "tension_only_levels_z_m": (-250.0, 250.0),
    }
    return members.Geometry(**{**values, **change})


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"stick_spacing_m": 0.0}, "geometry: stick spacing and length must be positive"),
        ({"stick_length_m": 0.0}, "geometry: stick spacing and length must be positive"),
        ({"stick_spacing_m": 0.5, "stick_length_m": -1.0}, "must be positive"),
        (
            {"tension_only_levels_z_m": (0.0,)},
            "geometry: a level is listed twice: (-500.0, 0.0, 0.0, 500.0)",
        ),
        (
            {"tension_only_levels_z_m": (600.0,)},
            "geometry: levels (-500.0, 0.0, 500.0, 600.0) must lie on sticks of length 2s=1000.0",
        ),
        (
            {"tension_compression_levels_z_m": (0.0,)},
            "geometry: diagonals need at least two tension-compression levels",
        ),
    ],
)
def test_an_infeasible_truss_geometry_is_refused_with_its_reason(change, message):
    from lss.errors import DesignError

    with pytest.raises(DesignError) as caught:
        _geometry(**change)
    assert message in str(caught.value)


def test_the_limits_of_a_feasible_geometry_are_accepted():
    # Small but positive sizes, levels at the very stick ends, exactly two TC levels.
    assert (
        _geometry(
            stick_spacing_m=0.5,
            stick_length_m=0.5,
            tension_compression_levels_z_m=(-0.25, 0.25),
            tension_only_levels_z_m=(),
        ).diagonal_rise_m
        == 0.5
    )
    assert _geometry(tension_only_levels_z_m=(-400.0,)).levels_z_m == (-500.0, -400.0, 0.0, 500.0)


def test_the_printed_reading_of_eq_4_2_has_the_printed_coefficients(column):
    truss, spec = column
    b, phi = 12.0, math.radians(30.0)
    c2, c1, c0 = truss.longeron_cubic(spec, b, phi, reading="printed")
    p, length, e, a = spec.load_n, spec.length_m, spec.youngs_modulus_pa, spec.imperfection_m
    tan = math.tan(phi)
    scale = 4.0 * length * p / (3.0 * math.pi**3 * e * b)
    assert float(c2) == pytest.approx(
        -2.0 * b**2 * p * tan**2 / (math.pi**3 * e), rel=1e-13, abs=0.0
    )
    assert float(c1) == pytest.approx(
        -scale * (length / b + 2.0 * b * a * math.sqrt(3.0) * tan), rel=1e-13, abs=0.0
    )
    assert float(c0) == pytest.approx(
        (2.0 / 3.0) * (p * length * tan / (math.pi**3 * e)) ** 2, rel=1e-13, abs=0.0
    )
    with pytest.raises(ValueError, match=r"unknown reading of Eq 4\.2: 'typed'"):
        truss.longeron_cubic(spec, b, phi, reading="typed")
