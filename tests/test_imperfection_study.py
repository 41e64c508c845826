"""The imperfection study (studies.imperfection) at the shipped inputs, run in-process, and its
presentation's scored rows, design coefficients, ledger, notes and tables.

The values are checked against a second method: the centre deflection of the half-beam by the
unit-load theorem, integrated by scipy's quadrature over the piecewise or sinusoidal stiffness
(no polynomial solve, no perturbation series), against the uniform beam's closed forms and
against the source's printed digits.
"""

from pathlib import Path

import numpy as np
import pytest
from scipy import integrate

from pipeline import latex, ledger_text
from pipeline.configcheck import load_config_file
from pipeline.record import Recorder
from pipeline.scoring import check_prediction, rounds_to_printed
from presentation import imperfection as presentation
from studies import imperfection as study
from tests.published import published

ROOT = Path(__file__).resolve().parents[1]
PUB = published("imperfection")
PRINTED = {key: row["published"] for key, row in PUB.items()}
BLOCK = load_config_file(ROOT / "config" / "config.yaml")["imperfection"]
SS, CL = study.SIMPLY_SUPPORTED, study.CLAMPED
# uniform beam of span 2L under a uniform load, centre deflection in units of Q0 L^4/(E0 I0):
# 5 q l^4/(384 EI) simply supported and q l^4/(384 EI) clamped, with l = 2L
W0_CENTRE = {SS: 5 / 24, CL: 1 / 24}
# the quadrature's relative accuracy, and the agreement asked of two methods that both hold it
QUAD_RELATIVE = 1e-13
TWO_METHODS = 1e-9


def centre_deflection(support, stiffness, breakpoints=()):
    """w(L)/(Q0 L^4/(E0 I0)) of the half-beam 0 <= x/L <= 1 with EI/E0I0 = stiffness(x).

    Unit-load theorem: w(L) = int_0^L x M(x)/EI dx with M the moment of the load, x(2 - x)/2
    on the simply supported span 2L; clamped ends add the constant end moment that makes the
    slope at the support vanish, int_0^L M/EI dx = 0 (by symmetry the centre's slope is zero).
    """
    points = sorted({float(b) for b in breakpoints if 0.0 < b < 1.0}) or None

    def quad(f):
        value, _ = integrate.quad(
            f, 0.0, 1.0, points=points, epsabs=0.0, epsrel=QUAD_RELATIVE, limit=200
        )
        return value

    def load_moment(x):
        return x * (2.0 - x) / 2.0

    end_moment = 0.0
    if support == CL:
        end_moment = -quad(lambda x: load_moment(x) / stiffness(x)) / quad(
            lambda x: 1.0 / stiffness(x)
        )
    return quad(lambda x: x * (load_moment(x) + end_moment) / stiffness(x))


def step_centre_error(support, delta, alpha):
    """eps(L) = w0(L) - w(L) for a central step of half-width alpha (EI = 1 + delta inside)."""
    edge = 1.0 - alpha
    deflection = centre_deflection(support, lambda x: 1.0 + delta * (x >= edge), [edge])
    return W0_CENTRE[support] - deflection


def sine_centre_error(support, delta, n):
    """eps(L) for EI = E0 I0 (1 + delta sin(n pi x / 2L))."""
    return W0_CENTRE[support] - centre_deflection(
        support, lambda x: 1.0 + delta * np.sin(n * np.pi * x / 2.0)
    )


@pytest.fixture(scope="module")
def inputs():
    return study.build_inputs(BLOCK)


@pytest.fixture(scope="module")
def results(inputs):
    return study.run(inputs)


@pytest.fixture(scope="module")
def facts(results):
    return presentation.facts(results, PRINTED)


def test_inputs_are_the_config_block(inputs):
    assert inputs.delta == BLOCK["delta_1"]
    assert inputs.figure_alphas == tuple(BLOCK["figure_alphas_1"])
    assert inputs.sine_half_waves == tuple(BLOCK["sine_half_waves"])
    assert inputs.ratio == pytest.approx(BLOCK["delta_1"] / (1 + BLOCK["delta_1"]), rel=1e-15)


def test_second_method_reproduces_the_uniform_beam_and_a_stiffer_one():
    """The quadrature itself: closed forms of the uniform and the uniformly stiffer beam."""
    for support, w0 in W0_CENTRE.items():
        assert centre_deflection(support, lambda x: 1.0) == pytest.approx(w0, rel=TWO_METHODS)
        assert centre_deflection(support, lambda x: 1.25) == pytest.approx(w0 / 1.25, rel=1e-9)


def test_every_scored_row_meets_its_printed_digits_or_its_ledger_prediction(results):
    rows = presentation.scored_values(results, PRINTED)
    assert {key for key, *_ in rows} == set(PUB)
    for key, value, ledger, prediction in rows:
        if prediction:
            met, why = check_prediction(prediction, value, PRINTED[key])
            assert met and ledger, (key, value, why)
        else:
            # Eq A.15's rows name the ledger entry that explains the print, and round to it
            assert rounds_to_printed(value, PRINTED[key]), (key, value, PRINTED[key])


def test_uniform_beam_polynomials_are_the_closed_forms(results):
    # w0(x) = (x^4 - 4 x^3 + 8 x)/24 simply supported, x^2 (2 - x)^2/24 clamped (x in units L)
    expected = {SS: (0.0, 8 / 24, 0.0, -4 / 24, 1 / 24), CL: (0.0, 0.0, 4 / 24, -4 / 24, 1 / 24)}
    for support, coefficients in expected.items():
        got = results.uniform_coefficients[support]
        assert np.allclose(got, coefficients, rtol=0.0, atol=1e-15), support
        assert results.uniform_centre[support] == pytest.approx(W0_CENTRE[support], rel=1e-14)


def test_worst_step_is_the_full_width_step_of_the_closed_form(results, inputs):
    """Beam theory (and Eqs 2.3, where no interface exists) puts the worst step at alpha = 1:
    the uniformly stiffer beam, eps = w0 delta/(1 + delta)."""
    for support in (SS, CL):
        for continuity in study.COMPARED:
            worst = results.worst[(support, continuity)]
            if support == CL and continuity == "thesis":
                continue  # Eqs 2.3 move the clamped beam's worst width inside the span
            assert worst.alpha == 1.0 and worst.x_over_l == 1.0, (support, continuity)
            closed_form = W0_CENTRE[support] * inputs.ratio
            assert worst.error == pytest.approx(closed_form, rel=1e-12), (support, continuity)


def test_step_table_centre_errors_agree_with_the_quadrature(results, inputs):
    for row in results.step_rows:
        for support in (SS, CL):
            scale = W0_CENTRE[support] * inputs.ratio
            centre = abs(step_centre_error(support, inputs.delta, row["alpha"])) / scale
            largest = row[f"{support}_beam"]
            if row[f"{support}_beam_x"] == 1.0:
                assert largest == pytest.approx(centre, rel=TWO_METHODS), (support, row["alpha"])
            else:
                assert largest >= centre * (1 - TWO_METHODS), (support, row["alpha"])


def test_the_thesis_conditions_differ_from_beam_theory_at_a_partial_step(results, inputs):
    """Negative control of the second method: beam theory agrees with the quadrature, Eqs 2.3's
    continuity of w'' and w''' (a couple and a force at the step) does not."""
    alpha = inputs.shown_alpha
    quadrature = abs(step_centre_error(SS, inputs.delta, alpha)) / (W0_CENTRE[SS] * inputs.ratio)
    row = next(r for r in results.step_rows if r["alpha"] == alpha)
    assert row[f"{SS}_beam"] == pytest.approx(quadrature, rel=TWO_METHODS)
    assert abs(row[f"{SS}_thesis"] - quadrature) > 1e-3


def test_worst_distributions_agree_with_the_quadrature(results, inputs):
    delta = inputs.delta
    for (support, values), found in results.distributions.items():
        low = values[0]
        edges = [edge for band in found.bands for edge in band]

        def stiffness(x, bands=found.bands, low=low):
            inside = any(start <= x <= end for start, end in bands)
            return 1.0 + delta * (1 if inside else low)

        error = W0_CENTRE[support] - centre_deflection(support, stiffness, edges)
        assert found.error == pytest.approx(error, rel=1e-8), (support, values)
    # simply supported, either sign: the uniformly softer beam, eps = -w0 delta/(1 - delta)
    softer = results.distributions[(SS, study.EITHER_SIGN)]
    assert softer.error == pytest.approx(-W0_CENTRE[SS] * delta / (1 - delta), rel=1e-10)


def test_sine_centre_errors_agree_with_the_quadrature(results, inputs):
    """First order: the derivative in delta at zero (central difference); exact: at delta."""
    step = 1e-4  # central difference: truncation error ~ step^2, far below the tolerance
    for row in results.sine_rows:
        n = row["n"]
        first = (sine_centre_error(CL, step, n) - sine_centre_error(CL, -step, n)) / (2 * step)
        assert row["first_order_centre"] == pytest.approx(first, rel=1e-6, abs=1e-12), n
        assert row["symbolic_centre"] == pytest.approx(first, rel=1e-6, abs=1e-12), n
        exact = abs(sine_centre_error(CL, inputs.delta, n)) / inputs.delta
        if abs(row["exact_x"] - 1.0) <= study.AT_CENTRE:
            assert row["exact_max_per_delta"] == pytest.approx(exact, rel=1e-6), n
        else:
            assert row["exact_max_per_delta"] > exact, n


def test_delta_sweep_exact_errors_agree_with_the_quadrature(results):
    step = 1e-4  # central difference, as above
    for row in results.delta_sweep_rows:
        n, delta = row["n"], row["delta"]
        first = (sine_centre_error(CL, step, n) - sine_centre_error(CL, -step, n)) / (2 * step)
        exact = abs(sine_centre_error(CL, delta, n)) / delta
        # the first configured sinusoid (n = 1) peaks at the centre at every amplitude
        assert row["first_order_max_per_delta"] == pytest.approx(abs(first), rel=1e-6), delta
        assert row["exact_max_per_delta"] == pytest.approx(exact, rel=1e-6), delta
        assert row["first_order_rel_error"] == pytest.approx(abs(first) / exact - 1, rel=1e-4)
        full_width = W0_CENTRE[CL] / (1 + delta)  # the full-width step: w0 delta/(1 + delta)
        assert row["step_clamped_per_delta"] == pytest.approx(full_width, rel=1e-12), delta
    # the linearisation overstates the exact error, more so as delta grows
    growth = [row["first_order_rel_error"] for row in results.delta_sweep_rows]
    assert growth == sorted(growth) and growth[0] > 0


def test_alpha_sweep_of_the_simply_supported_beam_agrees_with_the_quadrature(results, inputs):
    """The simply supported beam's error peaks at the centre for every width."""
    sweep = results.alpha_sweep
    scale = W0_CENTRE[SS] * inputs.ratio
    for alpha, largest in zip(sweep["alpha"], sweep[f"{SS}_beam"], strict=True):
        centre = abs(step_centre_error(SS, inputs.delta, alpha)) / scale
        assert largest == pytest.approx(centre, rel=TWO_METHODS, abs=1e-12), alpha
    for support in (SS, CL):
        assert sweep[f"{support}_beam"][-1] == pytest.approx(1.0, rel=1e-12)  # full width
        assert sweep[f"{support}_beam"][0] == pytest.approx(0.0, abs=1e-12)  # no step


def test_error_coefficients_interface_against_closed_forms_and_the_quadrature(results, inputs):
    """Each value of error_coefficients.json, computed a second way."""
    delta = inputs.delta
    coefficients = presentation.coefficients(results)
    assert coefficients["delta_1"] == delta and coefficients["continuity"] == "beam"
    for support in (SS, CL):
        entry = coefficients[support]
        assert entry["k"] == pytest.approx(W0_CENTRE[support], rel=1e-12)
        assert entry["coefficient"] == pytest.approx(W0_CENTRE[support] * delta / (1 + delta))
        assert entry["alpha"] == 1.0 and entry["x_over_l"] == 1.0
    tolerance = coefficients["tolerance_either_sign"]
    assert tolerance["law"] == "delta/(1 - delta)"
    assert tolerance["simply_supported_k"] == pytest.approx(W0_CENTRE[SS], rel=1e-10)
    # clamped: at least the uniformly softer beam's w0(L), at most w0 (1 - delta)/delta times
    # the largest centre error any EI between (1 - delta) and (1 + delta) E0 I0 can give
    clamped = results.distributions[(CL, study.EITHER_SIGN)]
    edges = [edge for band in clamped.bands for edge in band]

    def stiffness(x):
        return 1.0 + delta * (1 if any(start <= x <= end for start, end in clamped.bands) else -1)

    quadrature = abs(W0_CENTRE[CL] - centre_deflection(CL, stiffness, edges))
    assert tolerance["clamped_k"] == pytest.approx(quadrature / (delta / (1 - delta)), rel=1e-8)
    assert tolerance["clamped_k"] >= W0_CENTRE[CL] * (1 - 1e-12)
    sine = coefficients["clamped_sine_worst_n"]
    assert sine["n"] == 1
    assert sine["coefficient"] == pytest.approx(abs(sine_centre_error(CL, delta, 1)), rel=1e-6)
    step = 1e-4
    first = (sine_centre_error(CL, step, 1) - sine_centre_error(CL, -step, 1)) / (2 * step)
    assert sine["first_order_per_delta"] == pytest.approx(abs(first), rel=1e-6)


def test_headline_against_closed_forms_and_the_quadrature(results, inputs):
    headline = presentation.headline(results)
    assert headline["delta_1"] == inputs.delta
    assert headline["ss_step_worst_factor"] == pytest.approx(W0_CENTRE[SS], rel=1e-12)
    # the clamped full-width step: w0(L) delta/(1 + delta), i.e. one in units of it
    assert headline["clamped_step_worst_factor_of_w0"] == pytest.approx(1.0, rel=1e-12)
    assert headline["clamped_step_worst_alpha"] == 1.0
    assert headline["clamped_printed_peak_factor"] == pytest.approx(152 / 125, rel=1e-12)
    assert rounds_to_printed(
        headline["clamped_printed_peak_alpha"], PRINTED["imperfection_a15_alpha"]
    )
    step = 1e-4
    first = (sine_centre_error(CL, step, 1) - sine_centre_error(CL, -step, 1)) / (2 * step)
    assert headline["sine_first_order_coefficient"] == pytest.approx(abs(first), rel=1e-6)
    exact = abs(sine_centre_error(CL, inputs.delta, 1)) / inputs.delta
    assert headline["sine_exact_coefficient"] == pytest.approx(exact, rel=1e-6)


def test_printed_eq_a14b_peak_is_152_over_125(results):
    """The printed clamped error at x = L, largest over alpha: the thesis's 152/125 at 0.4."""
    printed = results.printed
    assert printed.printed_peak == pytest.approx(152 / 125, rel=1e-12)
    assert rounds_to_printed(printed.printed_alpha, PRINTED["imperfection_a15_alpha"])
    assert printed.a12f_reproduces_print and printed.simply_supported_print_matches
    # a negative control: under Eqs 2.3 the printed constants of Eqs A.12 do not all hold
    assert printed.clamped_constants_that_differ


def test_ledger_and_notes_render_from_the_facts_and_record(results, facts, tmp_path):
    entries = ledger_text.ledger_entries(ROOT / "paper/ledger/imperfection.yaml", facts)
    notes = ledger_text.notes(ROOT / "paper/notes/imperfection.yaml", facts)
    assert set(notes) == set(PUB)
    continuity = entries["imperfection-continuity"]
    assert "beam-theory jumps vanish to round-off" in continuity["evidence"]
    assert "(alpha = 1 and 1: no interface)" in continuity["finding"]
    peaks = entries["imperfection-sine-peak-location"]["finding"]
    assert "inside the half-span for n = [3, 7]" in peaks
    assert "None of the readings searched (below)" in peaks
    a15 = entries["imperfection-a15-clamped-step"]
    assert a15["topic"].startswith(
        f"Clamped beam with a step: Eq A.15 ({PRINTED['imperfection_a15_factor']}"
    )
    assert "reproduces all eight printed constants of Eqs A.12: True" in a15["evidence"]
    assert "  " not in "".join(f for entry in entries.values() for f in entry.values())
    assert notes["imperfection_eq24_factor"] == (
        f"worst step over alpha, beam theory, delta={BLOCK['delta_1']:g}"
    )
    recorder = Recorder(PUB.values())
    presentation.record(recorder, results, PRINTED, notes, entries)
    recorder.write(tmp_path / "reproduced.csv", tmp_path / "ledger.json")
    assert (tmp_path / "ledger.json").read_text().count('"id"') == len(entries)


def test_a_missing_fact_stops_the_ledger(facts):
    partial = {key: value for key, value in facts.items() if key != "a12f_moment_jump"}
    with pytest.raises(ledger_text.TemplateError, match="a12f_moment_jump"):
        ledger_text.ledger_entries(ROOT / "paper/ledger/imperfection.yaml", partial)


def test_tables_write_bodies_only_and_macros_quote_the_closed_forms(results, tmp_path):
    for name, frame in presentation.frames(results).items():
        if name in presentation.TABLES:
            path = tmp_path / f"{name}.tex"
            presentation.TABLES[name].write(frame, path)
            text = path.read_text()
            assert r"\begin{tabular}" in text and r"\caption" not in text, name
    macros = presentation.macros(results)
    assert macros["WzeroSS"] == latex.number_tex(latex.fmt(5 / 24, 6))
    assert macros["WzeroCl"] == latex.number_tex(latex.fmt(1 / 24, 6))
    assert macros["PrintedPeakFactor"] == latex.number_tex(latex.fmt(152 / 125, 5))
    assert presentation.switches(results) == {"ThesisOrdering": True}
