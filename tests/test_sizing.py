"""Antenna-stick sizing (lss.sizing) against Freeman's Tables 2-1, 2-2, Section 4.2, and limits."""

import math
from dataclasses import replace
from decimal import Decimal

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from lss import sizing
from lss.errors import DesignError, SolverError
from lss.units import rev_per_hr_to_rad_s
from pipeline.scoring import printed_decimal, rounds_to_printed
from tests.published import published
from tests.workflow_util import ROOT

CFG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["sizing"]
BASIS = sizing.basis_from_config(CFG)
PHI = CFG["diagonal_angle_deg"]
PUB = published("sizing")


def table_cells():
    for rid, row in PUB.items():
        if rid.startswith(("t21_", "t22_")):
            table, quantity, length, rate = rid.split("_")
            yield rid, table, quantity, float(length), float(rate), row["published"]


def design_for(table, length, rate, mode="single_update"):
    spin = rev_per_hr_to_rad_s(rate)
    if table == "t21":
        return sizing.design_tube(BASIS, spin, length, mode)
    return sizing.design_truss(BASIS, spin, length, PHI, mode)


def cell_value(table, quantity, length, rate):
    design = design_for(table, length, rate)
    return design.mass_kg if quantity == "ms" else design.H_m


def test_every_table_cell_is_published():
    cells = list(table_cells())
    assert len(cells) == 2 * 2 * 15 * 3


@pytest.mark.parametrize(
    "rid,table,quantity,length,rate,printed", list(table_cells()), ids=lambda v: str(v)
)
def test_table_cell(rid, table, quantity, length, rate, printed):
    """Each cell rounds to the printed digits, or (two truss masses) lies within a few 1e-5 of
    the rounding boundary next to the printed value: the ledger's sizing-rounding-boundary."""
    value = cell_value(table, quantity, length, rate)
    if rounds_to_printed(value, printed):
        return
    target = float(printed_decimal(printed))
    unit = float(Decimal(1).scaleb(printed_decimal(printed).as_tuple().exponent))
    boundary = target - math.copysign(0.5 * unit, target - value)
    assert abs(value - target) < unit, f"{rid}: {value} far from printed {printed}"
    assert abs(value - boundary) / target < 1e-4, f"{rid}: {value} not on a rounding boundary"


def test_only_two_cells_sit_on_a_rounding_boundary():
    off = [
        rid
        for rid, table, quantity, length, rate, printed in table_cells()
        if not rounds_to_printed(cell_value(table, quantity, length, rate), printed)
    ]
    assert sorted(off) == ["t22_ms_200_08", "t22_ms_250_01"]


def test_section_4_2_designs():
    spin = rev_per_hr_to_rad_s(CFG["selected_spin_rate_rev_per_hr"])
    length = CFG["design_segment_length_m"]
    tube = sizing.design_tube(BASIS, spin, length)
    truss = sizing.design_truss(BASIS, spin, length, PHI)
    assert rounds_to_printed(tube.H_m, PUB["s42_tube_H"]["published"])
    assert rounds_to_printed(tube.mass_kg, PUB["s42_tube_ms"]["published"])
    assert rounds_to_printed(truss.H_m, PUB["s42_truss_Hs"]["published"])
    assert rounds_to_printed(100 * truss.D_longeron_m, PUB["s42_truss_Dl"]["published"])
    assert rounds_to_printed(100 * truss.D_diagonal_m, PUB["s42_truss_Dd"]["published"])
    assert rounds_to_printed(truss.mass_kg, PUB["s42_truss_ms"]["published"])
    assert truss.bays == 28  # not printed (lost in the OCR); fixed by Eq 2.14
    # sec. 4.4.4 / ch. 5 carry 12,573 kg: the tube with its antenna elements
    assert round(tube.mass_kg + BASIS.element_mass_kg) == 12573


def test_specific_stiffness_is_the_rounded_ratio_not_the_printed_one():
    exact = sizing.specific_stiffness(CFG["youngs_modulus_pa"], CFG["density_kg_per_m3"])
    assert exact == pytest.approx(7.2405e7, rel=1e-4)
    assert BASIS.specific_stiffness_m2_per_s2 == 7.240e7
    assert abs(PUB["s22_specific_stiffness"]["value"] / exact - 1) > 0.06  # the printed 7.724e7


def test_other_published_statements():
    spin_min = rev_per_hr_to_rad_s(CFG["minimum_spin_rate_rev_per_hr"])
    tube = sizing.design_tube(BASIS, spin_min, CFG["design_segment_length_m"])
    assert rounds_to_printed(tube.H_m, PUB["ch1_tube_H_1rev"]["published"])
    assert rounds_to_printed(100 * BASIS.allowed_error_m, PUB["s11_accuracy"]["published"])
    error = 100 * CFG["wall_thickness_tolerance_m"] / CFG["wall_thickness_m"]
    assert rounds_to_printed(error, PUB["s24_thickness_I_error"]["published"])


def test_tables_reject_the_other_mass_ratio_options():
    """Single update is the variant: converged or absent m_r miss nearly every cell."""
    for mode in ("none", "fixed_point"):
        hits = sum(
            rounds_to_printed(
                (lambda d, q: d.mass_kg if q == "ms" else d.H_m)(
                    design_for(table, length, rate, mode), quantity
                ),
                printed,
            )
            for _, table, quantity, length, rate, printed in table_cells()
        )
        assert hits <= 5, f"m_r by {mode} reproduces {hits} cells"


# ------------------------------------------------------------------ analytic limits and laws
SPIN = rev_per_hr_to_rad_s(12.0)


def test_zero_imperfection_gives_zero_error_and_zero_size():
    perfect = replace(BASIS, imperfection=0.0)
    assert perfect.error_factor == 0.0
    assert sizing.required_gyration_ratio(perfect, SPIN, 250.0, 0.0) == 0.0
    assert sizing.displacement_error(perfect, SPIN, 250.0, 10.0, 1e9) == 0.0
    assert sizing.tube_design(perfect, SPIN, 250.0).H_m == 0.0


def test_error_of_eq_2_4_is_delta_over_one_plus_delta_of_the_deflection():
    """eps = delta/(1+delta) w0(L), w0(L) = 5 Q L^4 / (24 EI) (Eqs 2.2, 2.4)."""
    q, ei, length = 3.0, 2.0e8, 250.0
    w0 = 5 * q * (length / 2) ** 4 / (24 * ei)
    mass = q / (SPIN**2 * BASIS.radius_m)
    error = sizing.displacement_error(BASIS, SPIN, length, mass, ei)
    assert error == pytest.approx(BASIS.imperfection / (1 + BASIS.imperfection) * w0, rel=1e-12)


def test_tube_scales_with_square_of_length_and_with_spin():
    base = sizing.tube_design(BASIS, SPIN, 200.0).H_m
    assert sizing.tube_design(BASIS, SPIN, 400.0).H_m == pytest.approx(4 * base, rel=1e-12)
    assert sizing.tube_design(BASIS, 3 * SPIN, 200.0).H_m == pytest.approx(3 * base, rel=1e-12)


def test_tube_constant_matches_eq_2_8_and_truss_eq_2_12():
    """10 f/c ... and 22.5 f/c ...: the printed constants follow from margin 1.5, lambda/4."""
    f_over_c = CFG["wave_frequency_hz"] / CFG["speed_of_light_m_per_s"]
    load = (1 + 0.3) * SPIN**2 * BASIS.radius_m * 125.0**4 * 0.1 / 1.1
    core = f_over_c / BASIS.specific_stiffness_m2_per_s2 * load
    assert sizing.tube_design(BASIS, SPIN, 250.0, 0.3).H_m == pytest.approx(
        math.sqrt(10 * core), rel=1e-12
    )
    truss = sizing.truss_design(BASIS, SPIN, 250.0, PHI, 0.3)
    assert truss.H_required_m == pytest.approx(math.sqrt(22.5 * core), rel=1e-12)


def test_truss_rods_follow_eqs_2_22_and_2_26():
    truss = sizing.truss_design(BASIS, SPIN, 250.0, PHI, 0.5)
    phi = math.radians(PHI)
    core = (
        72 * math.sqrt(3) / BASIS.specific_stiffness_m2_per_s2 * 1.5 * SPIN**2 * BASIS.radius_m
    ) * 125.0**3
    assert truss.D_longeron_m == pytest.approx(
        math.sqrt(core * math.tan(phi) / (math.pi**2 * truss.bays)), rel=1e-12
    )
    assert truss.D_diagonal_m == pytest.approx(
        math.sqrt(core / (math.pi**2 * truss.bays**2 * math.sin(phi) ** 2 * math.cos(phi))),
        rel=1e-12,
    )


def test_clamped_coefficient_is_a_parameter():
    """Appendix A's clamped factor (152/125)/24 replaces 5/24: H scales with its square root."""
    clamped = replace(BASIS, error_coefficient=152 / 125 / 24)
    ratio = (
        sizing.tube_design(clamped, SPIN, 250.0).H_m / sizing.tube_design(BASIS, SPIN, 250.0).H_m
    )
    assert ratio == pytest.approx(math.sqrt((152 / 125) / 5), rel=1e-12)
    linear = replace(BASIS, imperfection_law="linear")
    assert linear.error_factor == pytest.approx(BASIS.error_coefficient * BASIS.imperfection)


def test_eq_2_15_as_printed_gives_zero_width():
    truss = sizing.design_truss(BASIS, SPIN, 250.0, PHI)
    phi = math.radians(PHI)
    assert sizing.truss_width_eq_2_15_as_printed(250.0, truss.H_required_m, phi) == 0.0
    assert truss.H_m == pytest.approx(250.0 / (truss.bays * math.tan(phi)))


def test_truss_that_fits_no_bay_is_rejected():
    with pytest.raises(DesignError):
        sizing.truss_design(replace(BASIS, radius_m=1e9), SPIN, 20.0, PHI)


def test_spin_rate_solve_reports_failure():
    with pytest.raises(SolverError, match="no spin rate"):
        sizing.tube_spin_rate_for_diameter(BASIS, 1e6, 250.0)
    rate = sizing.tube_spin_rate_for_diameter(BASIS, 5.0, 250.0)
    assert sizing.design_tube(BASIS, rate, 250.0).H_m == pytest.approx(5.0, rel=1e-9)


def test_converged_tube_meets_the_margin_exactly():
    tube = sizing.design_tube(BASIS, SPIN, 250.0, "fixed_point")
    assert sizing.achieved_margin(BASIS, tube) == pytest.approx(BASIS.load_margin, rel=1e-9)


# ------------------------------------------------------------------------- property tests
spins = st.floats(min_value=rev_per_hr_to_rad_s(0.5), max_value=rev_per_hr_to_rad_s(30.0))
lengths = st.floats(min_value=50.0, max_value=600.0)
deltas = st.floats(min_value=0.01, max_value=0.5)


@settings(max_examples=40, deadline=None)
@given(spin=spins, length=lengths, delta=deltas)
def test_truss_width_never_below_requirement(spin, length, delta):
    basis = replace(BASIS, imperfection=delta)
    truss = sizing.design_truss(basis, spin, length, PHI)
    assert truss.bays >= 1
    assert truss.H_m >= truss.H_required_m * (1 - 1e-12)
    # one bay more would make the truss narrower than required
    assert length / ((truss.bays + 1) * math.tan(math.radians(PHI))) < truss.H_required_m


@settings(max_examples=40, deadline=None)
@given(spin=spins, length=lengths)
def test_fixed_point_is_consistent_and_lighter_than_single_update(spin, length):
    fixed = sizing.design_tube(BASIS, spin, length, "fixed_point")
    single = sizing.design_tube(BASIS, spin, length, "single_update")
    assert fixed.mass_ratio == pytest.approx(BASIS.element_mass_kg / fixed.mass_kg, rel=1e-9)
    assert fixed.mass_kg <= single.mass_kg * (1 + 1e-12)
    truss = sizing.design_truss(BASIS, spin, length, PHI, "fixed_point")
    # conservative side of any bay-count jump: assumed m_r not below the actual ratio
    assert truss.mass_ratio >= BASIS.element_mass_kg / truss.mass_kg * (1 - 1e-9)


@settings(max_examples=30, deadline=None)
@given(spin=spins, length=lengths)
def test_consistent_truss_meets_every_requirement_with_its_actual_mass(spin, length):
    truss = sizing.design_truss(BASIS, spin, length, PHI, "fixed_point", load_model="consistent")
    longeron, diagonal = sizing.achieved_buckling_factors(BASIS, truss)
    # the rods are sized with the assumed m_r, which sits on the conservative side of the actual
    assert longeron >= BASIS.buckling_safety_factor * (1 - 1e-9)
    assert diagonal >= BASIS.buckling_safety_factor * (1 - 1e-9)
    assert sizing.achieved_margin(BASIS, truss) >= BASIS.load_margin * (1 - 1e-9)
    kappa = truss.A_m2 / truss.A_longeron_m2
    assert kappa == pytest.approx(sizing.consistent_area_ratio(truss.bays, math.radians(PHI)))


def test_thesis_diagonals_fall_short_of_their_safety_factor():
    """Eq 2.25 loads a diagonal by rho_s 9 A_d: at Section 4.2 the diagonal factor is < 1.5."""
    truss = sizing.design_truss(BASIS, SPIN, 250.0, PHI)
    longeron, diagonal = sizing.achieved_buckling_factors(BASIS, truss)
    assert longeron > BASIS.buckling_safety_factor
    assert 1.0 < diagonal < BASIS.buckling_safety_factor


def test_no_load_is_a_design_error_not_a_crash():
    with pytest.raises(DesignError, match="m_r"):
        sizing.design_tube(BASIS, 0.0, 250.0, "single_update")
    with pytest.raises(DesignError, match="zero stiffness"):
        sizing.truss_design(BASIS, 0.0, 250.0, PHI)
    assert sizing.design_tube(BASIS, 0.0, 250.0, "none").mass_kg == 0.0


def test_nominal_deflection_widths_follow_the_closed_form_scalings():
    # With m_r = 0 the tube diameter is sqrt(8 I/A) with I/A proportional to margin Omega^2 L^4,
    # so H scales with Omega, with (2L)^2 and with sqrt(margin): exact, not fitted.
    spins = [rev_per_hr_to_rad_s(r) for r in (1.0, 2.0)]
    rows = sizing.nominal_deflection_widths(BASIS, spins, [250.0, 500.0], [1.5, 1.0], ["none"])
    assert len(rows) == 8
    h = {(r["segment_length_m"], r["load_margin"], r["spin_rad_s"]): r["H_m"] for r in rows}
    w1, w2 = spins
    assert h[250.0, 1.5, w2] == pytest.approx(2 * h[250.0, 1.5, w1], rel=1e-12)
    assert h[500.0, 1.5, w1] == pytest.approx(4 * h[250.0, 1.5, w1], rel=1e-12)
    assert h[250.0, 1.5, w1] == pytest.approx(math.sqrt(1.5) * h[250.0, 1.0, w1], rel=1e-12)
    # and the configured procedure is the nominal-deflection tube of design_tube
    nominal = sizing.nominal_deflection_basis(BASIS)
    row = sizing.nominal_deflection_widths(
        BASIS, [w1], [250.0], [BASIS.load_margin], ["single_update"]
    )
    assert row[0]["H_m"] == sizing.design_tube(nominal, w1, 250.0, "single_update").H_m


def test_rod_diameter_coefficient_is_the_theses_72_sqrt3():
    """Eqs 2.22 and 2.26 print 72 sqrt(3) for n = 1.5 and A_s = 9 A_l; it scales with both."""
    coefficient = sizing.rod_diameter_coefficient(1.5, sizing.THESIS_AREA_RATIO)
    assert coefficient == pytest.approx(72 * math.sqrt(3), rel=1e-12)
    assert sizing.rod_diameter_coefficient(3.0, sizing.THESIS_AREA_RATIO) == pytest.approx(
        2 * coefficient, rel=1e-12
    )
    assert sizing.rod_diameter_coefficient(1.5, 18.0) != pytest.approx(coefficient)
