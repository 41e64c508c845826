"""The pointing stage's studies run in-process at the shipped inputs (config/config.yaml, the
published values of workflow/resources/published/pointing.csv), checked against closed forms,
a second method and the printed digits.

Tolerances: a closed form of the same arithmetic agrees to 1e-12 relative; a value found by a
root scan and bisection (the gain windows of Appendix F) to 1e-6; a printed value to its last
printed digit (:func:`pipeline.scoring.rounds_to_printed`), or else the ledger entry the row
names must predict it (:func:`pipeline.scoring.check_prediction`).
"""

import math

import numpy as np
import pytest

from lss import pointing as pt
from pipeline import ledger_text
from pipeline.scoring import check_prediction, read_published_rows, rounds_to_printed, score_rows
from presentation import pointing as feed_presentation
from presentation import pointing_control as control_presentation
from presentation import pointing_feedback as feedback_presentation
from presentation import pointing_stability as stability_presentation
from studies import pointing as pointing_study
from studies import (
    pointing_common,
    pointing_control,
    pointing_errors,
    pointing_feedback,
    pointing_stability,
    pointing_torques,
)
from studies.pointing_keys import rule_block
from tests.pointing_util import (
    BLOCK,
    LEDGER_DIR,
    LIGHT_SPEED,
    NOTES_DIR,
    PRINTED,
    PUBLISHED,
    STANDARD_ATMOSPHERE,
)

PUBLISHED_ROWS = read_published_rows(PUBLISHED)
EXACT = 1e-12
SCAN = 1e-6


def rule_inputs(rule):
    return rule_block(BLOCK, rule)


def assert_scored_rows_hold(scored, ledger_ids):
    """The scorer's verdict on a part's rows: each matches its printed value (to its last
    digit, or within the row's stated tolerance), or names one of ``ledger_ids`` whose
    prediction it meets; a row that matches names no entry."""
    assert scored
    ids = {row["id"] for row in scored}
    published = [row for row in PUBLISHED_ROWS if row["id"] in ids]
    verdicts = score_rows(
        published, [{**row, "note": ""} for row in scored], ledger_ids, "pointing"
    )
    by_id = {row["id"]: row for row in scored}
    for verdict in verdicts:
        key = verdict["id"]
        assert verdict["status"] in {"match", "explained"}, verdict
        assert (verdict["status"] == "explained") == bool(by_id[key]["ledger"]), verdict
        if by_id[key]["ledger"]:
            ok, why = check_prediction(
                by_id[key]["prediction"], by_id[key]["reproduced"], PRINTED[key]
            )
            assert ok, (key, why)


# ------------------------------------------------------------------------ Appendix F


@pytest.fixture(scope="module")
def feedback():
    return pointing_feedback.run(pointing_feedback.build_inputs(rule_inputs("pointing_feedback")))


def closed_loop_polynomial(gain, damping, rolloff, mode):
    """1 + F Z = 0 multiplied out, built here from Eqs F-2, F-4 and F-8 by hand: F = A (p^2 +
    w0 g p + w0^2) / (p (1 + p/w1)(1 + p/w2)), Z = 1/(I p^2) [+ 1/(I_i (p^2 + g_i w_i p +
    w_i^2))]."""
    inertia = BLOCK["feedback_inertia_kg_m2"]
    corner = BLOCK["feedback_corner_rad_per_s"]
    poly = np.polynomial.Polynomial
    p = poly([0.0, 1.0])
    feedback_num = gain * (p**2 + corner * damping * p + corner**2)
    feedback_den = p
    if rolloff is not None:
        feedback_den = feedback_den * (1 + p / rolloff[0]) * (1 + p / rolloff[1])
    rigid = inertia * p**2
    if mode is None:
        impedance_num, impedance_den = poly([1.0]), rigid
    else:
        modal = mode[0] * (p**2 + mode[2] * mode[1] * p + mode[1] ** 2)
        impedance_num, impedance_den = modal + rigid, rigid * modal
    return feedback_den * impedance_den + feedback_num * impedance_num


def stable(gain, damping, rolloff=None, mode=None):
    return bool(np.all(closed_loop_polynomial(gain, damping, rolloff, mode).roots().real < 0))


def test_feedback_table_has_a_row_per_damping_and_rolloff(feedback):
    dampings, rolloffs = BLOCK["feedback_damping_1"], BLOCK["feedback_rolloffs_rad_per_s"]
    assert len(feedback.gains) == len(dampings) * (1 + len(rolloffs))
    expected = [(g, None) for g in dampings]
    assert [(row["g"], None) for row in feedback.gains if math.isinf(row["w1"])] == expected


def test_feedback_bounds_are_the_closed_forms(feedback):
    inertia = BLOCK["feedback_inertia_kg_m2"]
    corner = BLOCK["feedback_corner_rad_per_s"]
    modal = (
        BLOCK["feedback_mode_mass_kg_m2"]
        * BLOCK["feedback_mode_damping_1"]
        * BLOCK["feedback_mode_frequency_rad_per_s"]
    )
    for row in feedback.gains:
        assert row["f7"] == pytest.approx(inertia * corner / row["g"], rel=EXACT)
        assert row["f11"] == pytest.approx(modal, rel=EXACT)
        if math.isinf(row["w1"]):
            # the Hurwitz condition of the cubic is exact: the roots find F-7
            assert row["a_min"] == pytest.approx(row["f7"], rel=SCAN)
            assert math.isinf(row["a_max"]) and math.isinf(row["f15"])
        else:
            assert row["f15"] == pytest.approx(inertia * (row["w1"] + row["w2"]), rel=EXACT)


def test_feedback_windows_are_the_edges_of_stability_by_a_second_method(feedback):
    """Just inside each edge of each window every root of the hand-built polynomial has a
    negative real part, just outside one does not."""
    mode = (
        BLOCK["feedback_mode_mass_kg_m2"],
        BLOCK["feedback_mode_frequency_rad_per_s"],
        BLOCK["feedback_mode_damping_1"],
    )
    step = 1e-3
    for row in feedback.gains:
        rolloff = None if math.isinf(row["w1"]) else (row["w1"], row["w2"])
        low = row["a_min"]
        assert stable(low * (1 + step), row["g"], rolloff)
        assert not stable(low * (1 - step), row["g"], rolloff)
        for high, with_mode in ((row["a_max"], None), (row["a_max_mode"], mode)):
            if math.isinf(high):
                assert stable(1e3 * low, row["g"], rolloff, with_mode)
                continue
            assert stable(high * (1 - step), row["g"], rolloff, with_mode)
            assert not stable(high * (1 + step), row["g"], rolloff, with_mode)


def test_feedback_loop_gain_and_the_simple_forms(feedback):
    mass, frequency, damping = (
        BLOCK["feedback_mode_mass_kg_m2"],
        BLOCK["feedback_mode_frequency_rad_per_s"],
        BLOCK["feedback_mode_damping_1"],
    )
    inertia = BLOCK["feedback_inertia_kg_m2"]
    corner = BLOCK["feedback_corner_rad_per_s"]
    g = BLOCK["feedback_damping_1"][0]
    gain = mass * damping * frequency
    p = 1j * frequency
    loop = gain * (p * p + corner * g * p + corner**2) / p
    loop *= 1 / (inertia * p * p) + 1 / (mass * (p * p + damping * frequency * p + frequency**2))
    assert feedback.loop_gain_exact == pytest.approx(abs(loop), rel=EXACT)
    assert feedback.loop_gain_approximate == pytest.approx(1.0, rel=EXACT)  # A = I_i g_i w_i
    # A/p and A(p + p0)/p on I p^2: I p^3 + A and I p^3 + A p + A p0 have roots in the right
    # half plane
    assert not feedback.integral_form_stable and not feedback.lead_form_stable
    assert np.roots([inertia, 0, 0, corner]).real.max() > 0


def test_feedback_ledger_quotes_the_computed_windows(feedback):
    entries = ledger_text.ledger_entries(LEDGER_DIR / "pointing_feedback.yaml", feedback.facts)
    assert set(entries) == {"pointing-feedback", "pointing-feedback-mode"}
    evidence = entries["pointing-feedback"]["evidence"]
    for row in feedback.gains:
        if not math.isinf(row["w1"]):
            assert f"A_max {row['a_max']:.4g} ({row['f15']:.4g})" in evidence
    assert f"{feedback.loop_gain_exact:.4f}" in entries["pointing-feedback-mode"]["evidence"]
    assert "A/p stable: False" in evidence
    # a fact the study did not compute is an error, not an empty string
    facts = dict(feedback.facts)
    del facts["loop_gain_exact"]
    with pytest.raises(ledger_text.TemplateError):
        ledger_text.ledger_entries(LEDGER_DIR / "pointing_feedback.yaml", facts)


def test_feedback_caption_macros_are_the_unit_case():
    inputs = pointing_feedback.build_inputs(rule_inputs("pointing_feedback"))
    macros = feedback_presentation.macros(
        pointing_feedback.FeedbackResults(inputs, (), *[0] * 5, {})
    )
    assert macros["FeedbackModeFrequency"] == f"{BLOCK['feedback_mode_frequency_rad_per_s']:g}"
    assert macros["FeedbackInertia"] == f"{BLOCK['feedback_inertia_kg_m2']:g}"


# ------------------------------------------------------------------------ Chapter 4


@pytest.fixture(scope="module")
def control():
    return pointing_control.run(
        pointing_control.build_inputs(rule_inputs("pointing_control"), PRINTED)
    )


def scored(results):
    return {row["id"]: row for row in results.scored}


def test_control_rows_match_the_print_or_are_explained(control):
    # pointing-cm is the chapter's entry (rule pointing), which two of these rows name
    assert_scored_rows_hold(control.scored, [*control_presentation.LEDGER_IDS, "pointing-cm"])
    explained = {key for key, row in scored(control).items() if row["ledger"]}
    assert explained == {"eq15_cd", "eq19_coefficient", "eq19_gravity", "eq33_cm"}


def test_control_values_are_the_chapters_closed_forms(control):
    rows = {key: row["reproduced"] for key, row in scored(control).items()}
    cfg = BLOCK
    mission = cfg["mission_years"] * cfg["year_s"]
    assert rows["s41_mission_s"] == pytest.approx(mission, rel=EXACT)
    assert rows["eq12_coefficient"] == pytest.approx(4 * float(PRINTED["eq10_coefficient"]))
    tip = math.sqrt(cfg["wheel_stress_pa"] / cfg["wheel_density_kg_per_m3"])
    assert rows["s42_tip_speed"] == pytest.approx(tip, rel=EXACT)
    gravity, isp = cfg["standard_gravity_m_per_s2"], cfg["specific_impulse_s"]
    assert rows["eq19_coefficient"] == pytest.approx(4 * tip / (gravity * isp), rel=EXACT)
    # Newtonian flat plate: sin^2 a cos a is greatest at tan a = sqrt 2, where it is 2/(3 sqrt 3)
    assert rows["s44_best_angle"] == pytest.approx(math.degrees(math.atan(math.sqrt(2))))
    assert rows["s44_max_plate"] == pytest.approx(2 / (3 * math.sqrt(3)), rel=EXACT)
    ratio = cfg["earth_radius_m"] / (cfg["earth_radius_m"] + 1e3 * cfg["magnetic_altitude_km"])
    latitude = math.radians(cfg["magnetic_latitude_deg"])
    field = cfg["dipole_surface_field_t"] * ratio**3 * math.sqrt(1 + 3 * math.sin(latitude) ** 2)
    assert rows["s46_field"] == pytest.approx(field, rel=EXACT)
    assert control.values["field_equator_t"] == pytest.approx(
        cfg["dipole_surface_field_t"] * ratio**3, rel=EXACT
    )
    panel = 0.25 * cfg["solar_pressure_design_pa"] * cfg["panel_area_per_mass_m2_per_kg"]
    assert rows["eq45_coefficient"] == pytest.approx(panel, rel=EXACT)
    assert rows["eq40_area_ratio"] == pytest.approx(4 * rows["eq37_coefficient"], rel=EXACT)
    assert rows["eq10_coefficient"] == pytest.approx(
        cfg["average_to_maximum_moment_1"] * rows["eq37_coefficient"], rel=EXACT
    )
    # Eq 12 exact: 4 k p_s t_m / (G I_sp) with the unrounded coefficient
    expelled = 4 * rows["eq10_coefficient"] * cfg["solar_pressure_design_pa"] * mission
    assert control.values["expelled_mass_kg_per_m2"] == pytest.approx(
        expelled / (gravity * isp), rel=EXACT
    )


def test_control_printed_digits_of_the_examples(control):
    """The worked examples of Secs. 4.1-4.6 at their printed digits (to 1 % beside them)."""
    rows = scored(control)
    for key in ("eq12_example", "eq32_yaw", "eq29_roll", "eq30_roll", "eq43_coefficient"):
        value, printed = rows[key]["reproduced"], float(PRINTED[key])
        assert rounds_to_printed(value, PRINTED[key]), key
        assert value == pytest.approx(printed, rel=1e-2), key


def test_control_ledger_and_notes_render_from_the_facts(control):
    entries = ledger_text.ledger_entries(LEDGER_DIR / "pointing_control.yaml", control.facts)
    assert set(entries) == set(control_presentation.LEDGER_IDS)
    assert f"{control.values['yaw_rad']:.2f} rad exact" in entries["pointing-eq32"]["evidence"]
    assert f"G = {PRINTED['eq19_gravity']}" in entries["pointing-eq19"]["source_says"]
    notes = ledger_text.notes(NOTES_DIR / "pointing_control.yaml", control.facts)
    assert set(notes) <= set(scored(control))
    assert notes["s46_field"].endswith(f"{BLOCK['magnetic_latitude_deg']:g} deg")


def test_control_rows_follow_a_changed_input():
    """Negative control: a longer mission changes the mission time and the exact expelled mass,
    and the rows that take the printed t_m stay."""
    block = dict(rule_inputs("pointing_control"))
    block["mission_years"] *= 2
    changed = pointing_control.run(pointing_control.build_inputs(block, PRINTED))
    rows = scored(changed)
    assert rows["s41_mission_s"]["reproduced"] == pytest.approx(
        block["mission_years"] * block["year_s"], rel=EXACT
    )
    assert not rounds_to_printed(rows["s41_mission_s"]["reproduced"], PRINTED["s41_mission_s"])
    base = pointing_control.run(
        pointing_control.build_inputs(rule_inputs("pointing_control"), PRINTED)
    )
    assert rows["eq12_example"] == scored(base)["eq12_example"]


# ----------------------------------------------------------------- shared score sheet


def test_score_sheet_skips_rows_the_inputs_do_not_reach_and_explains_only_gaps():
    sheet = pointing_common.ScoreSheet({"table": "434.5"})
    sheet.put("elsewhere", 1.0)
    assert not sheet.records() and math.isnan(sheet.number("elsewhere"))
    sheet.put("table", 435.11)
    assert sheet.slip_units("table") == pytest.approx(6.1, rel=1e-9)
    sheet.explain("table", "entry", accounted=False, prediction="negated")
    assert sheet.records()[0]["ledger"] == ""
    sheet.explain("table", "entry", accounted=True, prediction="negated")
    assert sheet.records()[0]["ledger"] == "entry"
    sheet.put("table", 434.52)  # rounds to the print: no entry, whatever the condition
    sheet.explain("table", "entry", accounted=True, prediction="negated")
    assert sheet.records()[0]["ledger"] == ""


def test_environment_orbit_rate_is_keplers():
    env = pointing_common.Environment.from_block(BLOCK)
    mu, radius = BLOCK["earth_gravitational_parameter_m3_per_s2"], BLOCK["earth_radius_m"]
    assert env.orbital_rate_squared(500.0) == pytest.approx(mu / (radius + 5e5) ** 3, rel=EXACT)
    # the table's own altitudes give its own pressures back
    altitude_km = BLOCK["drag_table_altitudes_km"][1]
    pressure = BLOCK["drag_table_pressures_pa"][1]
    assert env.drag_pressure(altitude_km) == pytest.approx(pressure, rel=EXACT)
    assert env.altitude_km(pressure) == pytest.approx(altitude_km, rel=1e-9)


# ------------------------------------------------------- attitude stability (Apps. D, E)


@pytest.fixture(scope="module")
def stability():
    return pointing_stability.run(
        pointing_stability.build_inputs(rule_inputs("pointing_stability"), PRINTED)
    )


def monodromy_trace(frequency_ratio, epsilon):
    """Trace of the monodromy matrix of theta'' + w^2 (1 + eps cos t) theta = 0 over one
    period, by an adaptive Runge-Kutta integration (a second method beside the fixed-step one
    of the library)."""
    from scipy.integrate import solve_ivp

    def rhs(t, y):
        stiffness = frequency_ratio**2 * (1 + epsilon * math.cos(t))
        return [y[1], -stiffness * y[0], y[3], -stiffness * y[2]]

    end = solve_ivp(rhs, (0, 2 * math.pi), [1, 0, 0, 1], rtol=1e-10, atol=1e-12).y[:, -1]
    return end[0] + end[3]


def test_mathieu_ranges_are_edges_of_instability_by_a_second_method(stability):
    epsilon = BLOCK["mathieu_epsilon_1"]
    for low, high in stability.bands:
        width = high - low
        assert abs(monodromy_trace(0.5 * (low + high), epsilon)) > 2
        for edge, outward in ((low, -1), (high, 1)):
            assert abs(monodromy_trace(edge - outward * 0.05 * width, epsilon)) > 2
            assert abs(monodromy_trace(edge + outward * 0.05 * width, epsilon)) < 2


def test_stability_rows_match_the_print_or_are_explained(stability):
    assert_scored_rows_hold(stability.scored, stability_presentation.LEDGER_IDS)
    explained = {row["id"] for row in stability.scored if row["ledger"]}
    # the printed second Mathieu range is wider than the true one
    assert {"s51_mathieu_band2_low", "s51_mathieu_band2_high"} <= explained
    assert "s51_mathieu_band1_low" not in explained


def test_participation_factors_sum_to_the_static_response(stability):
    """sum P_i/(omega_i/Omega)^2 is the static compliance 1/(3 alpha beta), beta = 1 + l/l_a,
    for the directly solved modes: a closed form the printed Eq E-11 misses."""
    alpha = BLOCK["participation_alpha_1"]
    for row in stability.participation:
        static = 1 / (3 * alpha * (1 + row["harness_ratio"]))
        assert row["static_exact"] == pytest.approx(static, rel=EXACT)
        assert row["static_sum"] == pytest.approx(static, rel=1e-9)
        assert row["p1_direct"] + row["p2_direct"] != pytest.approx(
            row["p1_printed_formula"] + row["p2_printed_formula"], rel=1e-3
        )


def test_random_response_measure_is_one_and_the_energy_form_agrees(stability):
    """sum P_i^2/A_d,i = 1 for every alpha and l/l_a with the direct factors (App. E.4's
    measure carries no optimum), and the energy form gives Eq E-18's A_d."""
    for row in stability.damping:
        assert row["rss"] == pytest.approx(1.0, rel=1e-9)
        assert row["rss_printed_formula"] != pytest.approx(1.0, rel=1e-3)
        for i in (1, 2):
            assert row[f"ad{i}_energy"] == pytest.approx(row[f"ad{i}"], rel=1e-9)
            assert row[f"ad{i}_printed"] == pytest.approx(
                float(
                    PRINTED[
                        f"appE_ad{i}_a{row['alpha']:g}_l{row['harness_ratio']:.2f}".replace(
                            "l0.", "l"
                        )
                    ]
                ),
                rel=EXACT,
            )


def test_stability_map_holds_the_lagrange_region_and_the_debra_delp_region(stability):
    grid = stability.stability_map
    izz, iyy = grid["izz_grid"][None, :], grid["iyy_grid"][:, None]
    lagrange = (izz > 1.0) & (iyy < 1.0)
    assert grid["stable"][lagrange].all()
    # DeBra-Delp: I_yy > I_zz > I_xx = 1 holds stable points too, the only ones outside D-10
    debra_delp = (iyy > izz) & (izz > 1.0)
    outside = grid["stable"] & ~lagrange
    assert outside.sum() == grid["extra_points"] > 0
    assert debra_delp[outside].all()


def test_stability_ledger_notes_and_macros_render_from_the_facts(stability):
    entries = ledger_text.ledger_entries(LEDGER_DIR / "pointing_stability.yaml", stability.facts)
    assert set(entries) == set(stability_presentation.LEDGER_IDS)
    band2 = stability.bands[1]
    assert f"second {band2[0]:.4f}-{band2[1]:.4f}" in entries["pointing-mathieu"]["evidence"]
    notes = ledger_text.notes(NOTES_DIR / "pointing_stability.yaml", stability.facts)
    assert notes["appE_p1_01"].endswith(f"{BLOCK['participation_first_mode_ratios_1'][0]:g}")
    macros = stability_presentation.macros(stability)
    assert macros["ParticipationAlpha"] == f"{BLOCK['participation_alpha_1']:g}"
    assert stability_presentation.headline(stability)["mathieu_band2"] == list(band2)


def test_a_tie_rounded_down_truncates_to_the_print_and_a_rounding_does_not():
    assert pointing_common.truncates_to(0.00277 / 2, "0.00138")  # 0.001385, printed rounded down
    assert not rounds_to_printed(0.00277 / 2, "0.00138")
    assert pointing_common.truncates_to(0.001389, "0.00138")  # cut, not rounded: still the print
    assert not pointing_common.truncates_to(0.001391, "0.00138")


def test_one_misprinted_digit():
    assert pointing_common.one_digit_from(1.2282e-6, "1.288e-6")  # 1.228 against 1.288
    assert not pointing_common.one_digit_from(1.1782e-6, "1.288e-6")  # two digits differ


def test_slip_units_count_the_printed_last_digit():
    assert pointing_common.slip_in_last_digits(547.6, "700") == pytest.approx(152.4, rel=1e-9)


# ------------------------------------------------------------------ the chapter: App. A


def support_strain_ratio(focal_ratio, rim_sag):
    """Delta eps/theta = (f/D)/(l/D)^2 (Eq A-2) for straight supports from a rim point
    ``rim_sag`` (in D) above the vertex to the focus, D = 1."""
    length_squared = 0.25 + (focal_ratio - rim_sag) ** 2
    return focal_ratio / length_squared, math.sqrt(length_squared)


@pytest.fixture(scope="module")
def thermal():
    sheet = pointing_common.ScoreSheet(PRINTED)
    rows, facts = pointing_errors.thermal_study(rule_inputs("pointing"), sheet)
    return rows, facts, sheet


def test_thermal_table_is_the_support_geometry_by_hand(thermal):
    rows, _, _ = thermal
    assert [row["f_over_d"] for row in rows] == BLOCK["focal_ratios_1"]
    for row in rows:
        focal_ratio = row["f_over_d"]
        radius = 2 * focal_ratio  # App. B's sphere of radius 2f
        sphere, sphere_length = support_strain_ratio(
            focal_ratio, radius - math.sqrt(radius**2 - 0.25)
        )
        paraboloid, _ = support_strain_ratio(focal_ratio, 0.25 / (4 * focal_ratio))
        assert row["sphere"] == pytest.approx(sphere, rel=EXACT)
        assert row["paraboloid"] == pytest.approx(paraboloid, rel=EXACT)
        assert row["support_over_d"] == pytest.approx(sphere_length, rel=EXACT)
        # the exact two-support geometry at a strain of 1e-3 is the small-strain limit
        assert row["exact_1e3"] == pytest.approx(row["sphere"], rel=1e-3)


def test_thermal_rows_reproduce_the_printed_table(thermal):
    rows, _, sheet = thermal
    assert_scored_rows_hold(sheet.records(), [])
    # the paraboloid misses the first printed entry: the rim is the sphere's
    first = rows[0]
    assert not rounds_to_printed(first["paraboloid"], PRINTED["appA_ratio_05"])
    allowable = sheet.reproduced("appA_allowable")
    one = next(row for row in rows if row["f_over_d"] == BLOCK["control_focal_ratio_1"])
    assert allowable == pytest.approx(
        BLOCK["allowable_pointing_error_rad"] * one["sphere"], rel=EXACT
    )


def test_thermal_ledger_and_notes_render(thermal):
    rows, facts, _ = thermal
    facts = {**chapter_facts()[0], **facts}
    entries = ledger_text.ledger_entries(LEDGER_DIR / "pointing.yaml", facts)
    evidence = entries["pointing-feed-supports"]["evidence"]
    assert evidence.startswith("Delta eps/theta (f/D = 0.5, 1, 2): sphere ")
    assert ", ".join(f"{row['paraboloid']:.4f}" for row in rows) in evidence
    notes = ledger_text.notes(NOTES_DIR / "pointing.yaml", facts)
    assert notes["appA_ratio_10"] == f"supports to the focus, {BLOCK['feed_support_shape']}"


def test_feed_table_model_gives_the_printed_entries_and_f_d_2_is_explained():
    sheet = pointing_common.ScoreSheet(PRINTED)
    rows, example, _ = pointing_errors.feed_study(rule_inputs("pointing"), sheet)
    assert_scored_rows_hold(sheet.records(), ["pointing-feed-mass"])
    explained = {row["id"] for row in sheet.records() if row["ledger"]}
    assert explained == {"s35_feed_20", "s51_feed_20"}
    # every reflector model needs more feed than the printed f/D = 2 entry
    last = rows[-1]
    assert all(last[c] > float(PRINTED["s51_feed_20"]) for c in feed_presentation.FEED_MODELS)
    # C_i and I_zz/I_xx of the example are of the configured reflector model
    assert sheet.reproduced("eq53_ci") == example.coefficient
    assert example.ratio > 1  # gravity-gradient stable at the example's feed ratio
    entries = ledger_text.ledger_entries(LEDGER_DIR / "pointing.yaml", chapter_facts()[0])
    assert f"{example.coefficient:.5f}" in entries["pointing-feed-mass"]["evidence"]


def chapter_facts():
    """The facts of the chapter's moved parts, computed in the chapter's order, and the sheet."""
    block, sheet = rule_inputs("pointing"), pointing_common.ScoreSheet(PRINTED)
    env = pointing_common.Environment.from_block(block)
    penumbra_values = pointing_torques.penumbra_study(block, env, sheet, LIGHT_SPEED)
    omega_rows, omega_facts = pointing_torques.omega_table_study(block, env, sheet)
    _, atmosphere_facts = pointing_torques.atmosphere_study(block, env, sheet, *STANDARD_ATMOSPHERE)
    coefficient_rows, coefficient_facts = pointing_torques.coefficients_study(block, sheet)
    moment_rows, moment_facts = pointing_torques.moment_table_study(
        block, env, sheet, coefficient_rows
    )
    _, example, feed_facts = pointing_errors.feed_study(block, sheet)
    focal_ratio = block["control_focal_ratio_1"]
    solar = pt.solar_moment_coefficient(focal_ratio, math.radians(block["sun_angle_deg"]))
    exact_moment = pt.drag_moment_coefficient(focal_ratio)
    crossover_values = pointing_torques.crossover_study(block, env, sheet, solar, exact_moment)
    example_values = pointing_errors.example_study(block, env, sheet, example, solar, exact_moment)
    anchor_values = pointing_errors.anchor_study(block, env, sheet, exact_moment)
    _, thermal_facts = pointing_errors.thermal_study(block, sheet)
    facts = {
        **penumbra_values,
        **omega_facts,
        **atmosphere_facts,
        **coefficient_facts,
        **moment_facts,
        **crossover_values,
        **feed_facts,
        **example_values,
        **anchor_values,
        **thermal_facts,
        "sun_angle_deg": block["sun_angle_deg"],
        "printed": PRINTED,
    }
    facts["omega_rows"] = omega_rows
    facts["moment_rows"] = moment_rows
    return facts, sheet, example


def test_example_pitch_errors_follow_eq_53_and_60_by_hand():
    facts, sheet, _ = chapter_facts()
    block = BLOCK
    # Omega^2 = G R^2/(R + h)^3 with the table's G and R, and mu/(R + h)^3 exact
    radius, gravity = block["omega_table_earth_radius_m"], block["omega_table_gravity_m_per_s2"]
    height = 1e3 * block["example_altitude_km"]
    assert facts["table_rate_squared"] == pytest.approx(
        gravity * radius**2 / (radius + height) ** 3, rel=EXACT
    )
    mu, earth = block["earth_gravitational_parameter_m3_per_s2"], block["earth_radius_m"]
    assert facts["rate_squared"] == pytest.approx(mu / (earth + height) ** 3, rel=EXACT)
    # Eq 60 is Eq 53's form with k_s p_s for C_m P_d, times the amplification: their ratio
    pressure = pointing_common.Environment.from_block(block).drag_pressure(
        block["example_altitude_km"]
    )
    solar = sheet.reproduced("eq59_kp") * block["solar_pressure_design_pa"]
    drag = block["example_moment_coefficient_1"] * pressure
    assert facts["theta2"] / facts["theta0"] == pytest.approx(
        solar / drag * facts["amplification"], rel=1e-9
    )
    # the printed p_s gives Eq 60 scaled by its ratio to the design value
    assert facts["theta2_printed_pressure"] == pytest.approx(
        facts["theta2"] * float(PRINTED["eq59_ps"]) / block["solar_pressure_design_pa"]
    )
    explained = {row["id"] for row in sheet.records() if row["ledger"]}
    assert {"eq53_omega2", "eq59_ps"} <= explained
    assert_scored_rows_hold(sheet.records(), feed_presentation.LEDGER_IDS)


def test_anchor_example_is_eqs_68_and_69_by_hand():
    facts, sheet, _ = chapter_facts()
    block = BLOCK
    # Eq 68: (m' z_a m_a/m_r)_min = 2 C_m P_d / (3 Omega^2); Eq 69: z_a = margin x that / (m' x
    # m_a/m_r)
    minimum = (
        2
        * block["example_moment_coefficient_1"]
        * facts["anchor_pressure"]
        / (3 * facts["anchor_rate_squared"])
    )
    assert facts["anchor_minimum"] == pytest.approx(minimum, rel=EXACT)
    divisor = block["anchor_mass_per_area_kg_per_m2"] * block["anchor_mass_ratio_1"]
    printed_minimum = float(PRINTED["eq68_example"])
    assert sheet.reproduced("eq69_length") == pytest.approx(
        block["anchor_margin_1"] * printed_minimum / divisor, rel=EXACT
    )
    assert facts["anchor_length_m"] == pytest.approx(
        block["anchor_margin_1"] * minimum / divisor, rel=EXACT
    )
    # Figure 4's value lies above every reading: the row names its entry
    row = next(row for row in sheet.records() if row["id"] == "eq68_example")
    assert row["ledger"] == "pointing-anchor"
    assert printed_minimum > facts["anchor_highest_reading"] >= facts["anchor_minimum"]
    # the roll factor's approximation is the chapter's 1 + l/(4 l_a), close to the exact one
    for factor in facts["roll_factors"]:
        assert factor["approximate"] == 1 + factor["harness_ratio"] / 4
        if factor["harness_ratio"] <= 0.1:  # l << l_a: the chapter's form
            assert factor["exact"] == pytest.approx(factor["approximate"], rel=1e-2)
        else:  # slightly less otherwise
            assert 1 < factor["exact"] < factor["approximate"]


def test_penumbra_crossing_is_the_suns_diameter_over_the_orbital_rate():
    facts, sheet, _ = chapter_facts()
    block = BLOCK
    mu, earth = block["earth_gravitational_parameter_m3_per_s2"], block["earth_radius_m"]
    orbit = earth + 1e3 * block["penumbra_altitude_km"]
    rate = math.sqrt(mu / orbit**3)
    diameter = 2 * math.asin(block["sun_radius_m"] / block["astronomical_unit_m"])
    assert facts["period_s"] == pytest.approx(2 * math.pi / rate, rel=EXACT)
    assert facts["penumbra_time_s"] == pytest.approx(diameter / rate, rel=1e-6)
    # the period over the crossing is 2 pi over the Sun's diameter, whatever the altitude
    assert facts["period_over_penumbra"] == pytest.approx(2 * math.pi / diameter, rel=1e-6)
    assert facts["reflected_solar_pressure_pa"] == pytest.approx(
        2 * block["solar_constant_w_per_m2"] / LIGHT_SPEED, rel=EXACT
    )
    row = next(row for row in sheet.records() if row["id"] == "s33_period_over_penumbra")
    assert row["ledger"] == "pointing-penumbra-fraction"
    assert float(PRINTED["s33_period_over_penumbra"]) > facts["greatest_period_ratio"]


def test_omega_table_is_its_own_formula_and_the_sidereal_day():
    facts, sheet, _ = chapter_facts()
    block = BLOCK
    gravity, radius = block["omega_table_gravity_m_per_s2"], block["omega_table_earth_radius_m"]
    for row in facts["omega_rows"]:
        if row["synchronous"]:
            expected = (2 * math.pi / block["sidereal_day_s"]) ** 2
        else:
            height = 1e3 * row["altitude_km"]
            expected = gravity * radius**2 / (radius + height) ** 3
        assert row["omega2_e6"] == pytest.approx(1e6 * expected, rel=EXACT)
    # the table's formula reproduces more entries than the exact orbit, and every entry it
    # misses names the ledger entry
    assert facts["omega_table_rounds"] > facts["omega_exact_rounds"]
    for row in sheet.records():
        if row["id"].startswith("s51_omega2_"):
            missed = not rounds_to_printed(row["reproduced"], PRINTED[row["id"]])
            assert (row["ledger"] == "pointing-omega-table") == missed


def test_drag_pressure_table_against_the_standard_atmosphere_by_hand():
    facts, sheet, _ = chapter_facts()
    block = BLOCK
    mu, earth = block["earth_gravitational_parameter_m3_per_s2"], block["earth_radius_m"]
    normal_force = block["normal_force_coefficient_1"]
    densities = dict(zip(*STANDARD_ATMOSPHERE, strict=True))
    for row in facts["atmosphere"]:
        speed_squared = mu / (earth + 1e3 * row["altitude_km"])
        model = 0.5 * densities[row["altitude_km"]] * speed_squared * normal_force
        assert row["ussa1976"] == pytest.approx(model, rel=EXACT, abs=0.0)
        assert row["implied_density"] == pytest.approx(
            densities[row["altitude_km"]] * row["ratio"], rel=1e-9, abs=0.0
        )
        assert row["ratio"] > 1  # the chapter's thermosphere is denser
    # the solar-pressure crossover lies where the table's drag pressure is the Eq 3 pressure
    env = pointing_common.Environment.from_block(block)
    crossover = sheet.reproduced("s32_ps_crossover")
    assert env.drag_pressure(crossover) == pytest.approx(
        block["solar_pressure_pa"], rel=1e-9, abs=0.0
    )


def test_solar_and_drag_coefficients_by_closed_form_and_second_method():
    facts, sheet, _ = chapter_facts()
    sun = math.radians(BLOCK["sun_angle_deg"])
    for row in facts["coefficients"]:
        inverse = 1 / row["f_over_d"]
        # Eq 7 for a strip of chord D, and the whole cap: (1/24) and (1/32) (D/f) sin 2 gamma
        assert row["ks"] == pytest.approx(inverse * math.sin(2 * sun) / 24, rel=1e-9)
        assert row["ks_cap"] == pytest.approx(inverse * math.sin(2 * sun) / 32, rel=1e-6)
        # Eq B-8 against the surface integration of the Newtonian pressure
        assert row["cm_numerical"] == pytest.approx(row["cm"], rel=1e-6)
        assert row["cd_numerical"] == pytest.approx(row["cd"], rel=1e-6)
    assert facts["cap_ratio"] == pytest.approx(0.75, rel=1e-6)
    # every printed C_m is the exact value, the leading term or between them (explained)
    cm_rows = [row for row in sheet.records() if row["id"].startswith(("appB_cm", "s32_cm"))]
    assert_scored_rows_hold(cm_rows, ["pointing-cm"])


def test_moment_table_is_eq_2_by_hand_and_its_misses_are_explained():
    facts, sheet, _ = chapter_facts()
    pressure = facts["moment_table_pressure"]
    exact = {row["f_over_d"]: row["cm"] for row in facts["coefficients"]}
    for row in facts["moment_rows"]:
        for diameter in BLOCK["diameters_m"]:
            moment = exact[row["f_over_d"]] * math.pi / 4 * pressure * diameter**3
            assert row[f"m{diameter:g}"] == pytest.approx(moment, rel=EXACT)
    moment_rows = [row for row in sheet.records() if row["id"].startswith("s32_md_")]
    assert len(moment_rows) == 9
    assert_scored_rows_hold(moment_rows, ["pointing-moment-table"])
    # the misses the finding lists are exactly the rows that do not round to the print
    missed = {row["id"] for row in moment_rows if row["ledger"]}
    assert {miss["key"] for miss in facts["moment_misses"]} == missed


def test_solar_drag_crossover_is_where_the_two_pressures_meet():
    facts, sheet, _ = chapter_facts()
    env = pointing_common.Environment.from_block(BLOCK)
    drag = env.drag_pressure(facts["crossover_km"]) * facts["stated_moment_coefficient"]
    assert drag == pytest.approx(facts["solar_moment_pressure"], rel=1e-9, abs=0.0)
    # the printed thresholds lie above every reading: both rows name the entry
    for key in ("s45_solar_over_drag_km", "s54_harmonic_over_steady_km"):
        assert float(PRINTED[key]) > facts["crossover_highest_km"]
        row = next(row for row in sheet.records() if row["id"] == key)
        assert row["ledger"] == "pointing-crossover"
    assert facts["crossover_readings"] == 8


# ------------------------------------------------------------------ the chapter as a whole


@pytest.fixture(scope="module")
def chapter():
    return pointing_study.run(
        pointing_study.build_inputs(
            rule_inputs("pointing"), PRINTED, LIGHT_SPEED, *STANDARD_ATMOSPHERE
        )
    )


def test_chapter_rows_match_the_print_or_are_explained(chapter):
    """Every row the chapter scores, by the scorer's rules; with Chapter 4's and the stability
    appendices' rows every published row of the stage is scored once."""
    assert_scored_rows_hold(chapter.scored, feed_presentation.LEDGER_IDS)
    control = pointing_control.run(
        pointing_control.build_inputs(rule_inputs("pointing_control"), PRINTED)
    )
    stability = pointing_stability.run(
        pointing_stability.build_inputs(rule_inputs("pointing_stability"), PRINTED)
    )
    ids = [row["id"] for part in (chapter, control, stability) for row in part.scored]
    assert len(ids) == len(set(ids))
    assert set(ids) == set(PRINTED)


def test_chapter_ledger_notes_macros_and_headline(chapter):
    entries = ledger_text.ledger_entries(LEDGER_DIR / "pointing.yaml", chapter.facts)
    assert set(entries) == set(feed_presentation.LEDGER_IDS)
    notes = ledger_text.notes(NOTES_DIR / "pointing.yaml", chapter.facts)
    assert set(notes) <= {row["id"] for row in chapter.scored}
    macros = feed_presentation.macros(chapter)
    assert macros["MomentAltitude"] == f"{BLOCK['moment_table_altitude_km']:g}"
    assert macros["CmOne"] == f"{pointing_study.pt.drag_moment_coefficient(1.0):.5f}"
    headline = feed_presentation.headline(chapter)
    assert headline["anchor_length_m"] == chapter.values["anchor_length_m"]
    # the rows the ledger names exist, and each named entry is the chapter's or Chapter 4's
    named = {row["ledger"] for row in chapter.scored if row["ledger"]}
    assert named <= set(entries)


def test_the_searches_behind_the_explanations_cover_every_reading(chapter, stability):
    """The searched ways of losing digits of C_m (series cut after 1 to 3 terms; angle, sines
    or terms rounded to each configured digit count), the readings of Eq 68 and of the
    crossover (2 x 2 x 2 each), and the mode ratio the printed P_2 implies."""
    ways = 3 + 3 * len(BLOCK["moment_search_digits"])
    assert all(row["ways"] == ways for row in chapter.facts["coefficients"])
    assert chapter.facts["anchor_readings"] == 8
    assert chapter.facts["crossover_readings"] == 8
    implied = [row["mode_ratio_2_implied"] for row in stability.participation]
    assert all(math.isfinite(value) for value in implied)
    # a printed P_2 of Eq E-11 with that ratio cut to two digits is the printed digits
    first = stability.participation[0]
    assert first["mode_ratio_2_implied"] != pytest.approx(first["mode_ratio_2"], rel=1e-2)
