"""The 1976 Standard Atmosphere densities that the pointing stage reads, checked independently.

The eight densities of workflow/resources/pointing/ussa1976_density.csv were typed from the
standard's geometric-altitude table. Here they are compared
with a published fit to that table: ln rho(z) = A z^4 + B z^3 + C z^2 + D z + E per altitude band
(z in km, rho in kg/m^3; the coefficients R. A. Braeunig fitted to NOAA-S/T 76-1562, as
distributed with poliastro 0.17 in data/coesa76_rho.dat). The fit follows the table to about
0.1 %; a mistyped digit in the file moves a value by more than that. The pointing stage holds
its own copy of the fit (ussa1976_density_fit.csv beside the densities), to state how closely
the table follows it: that copy is checked against the coefficients typed here.
"""

import csv
import math
from pathlib import Path

import pytest

ATMOSPHERE = (
    Path(__file__).resolve().parents[1]
    / "workflow"
    / "resources"
    / "pointing"
    / "ussa1976_density.csv"
)

# band start (km) -> (A, B, C, D, E); a band runs to the next start.
FIT_BANDS = {
    300.0: (1.140564e-10, -2.130756e-07, 1.570762e-04, -7.029296e-02, -12.89844),
    500.0: (8.105631e-12, -2.358417e-09, -2.63511e-06, -1.562608e-02, -20.02246),
    750.0: (-3.701195e-12, -8.608611e-09, 5.118829e-05, -6.600998e-02, -6.137674),
}


def fitted_density(z_km: float) -> float:
    start = max(b for b in FIT_BANDS if b <= z_km)
    a, b, c, d, e = FIT_BANDS[start]
    return math.exp(a * z_km**4 + b * z_km**3 + c * z_km**2 + d * z_km + e)


def rows():
    with ATMOSPHERE.open(newline="") as handle:
        return [
            (float(r["altitude_km"]), float(r["density_kg_per_m3"])) for r in csv.DictReader(handle)
        ]


def test_every_altitude_of_the_file_is_checked():
    assert [z for z, _ in rows()] == [300.0, 400.0, 500.0, 600.0, 700.0, 800.0, 900.0, 1000.0]


@pytest.mark.parametrize("z_km, density", rows())
def test_density_agrees_with_the_fit_to_the_1976_table(z_km, density):
    assert density == pytest.approx(fitted_density(z_km), rel=1.0e-3, abs=0.0)


def test_the_fit_reproduces_the_two_values_known_exactly():
    # Table entries quoted in poliastro's COESA76 documentation: 500 km and 1000 km.
    assert fitted_density(500.0) == pytest.approx(5.215e-13, rel=1.0e-3, abs=0.0)
    assert fitted_density(1000.0) == pytest.approx(3.561e-15, rel=1.0e-3, abs=0.0)


FIT_FILE = ATMOSPHERE.with_name("ussa1976_density_fit.csv")
FIT_COEFFICIENTS = ("z4_per_km4", "z3_per_km3", "z2_per_km2", "z1_per_km", "z0")


def pipeline_fit_bands():
    with FIT_FILE.open(newline="") as handle:
        return tuple(
            (float(r["band_start_km"]), tuple(float(r[c]) for c in FIT_COEFFICIENTS))
            for r in csv.DictReader(handle)
        )


def test_the_pipelines_copy_of_the_fit_is_the_one_typed_here():
    assert dict(pipeline_fit_bands()) == FIT_BANDS


@pytest.mark.parametrize("z_km", [300.0, 450.0, 500.0, 749.0, 750.0, 1000.0])
def test_the_stages_fit_evaluates_as_the_check_here(z_km):
    from studies.pointing import fitted_density as stage_fitted_density

    assert stage_fitted_density(z_km, pipeline_fit_bands()) == pytest.approx(
        fitted_density(z_km), rel=1e-12, abs=0.0
    )


def test_the_stage_reports_the_largest_deviation_from_the_fit():
    from studies import pointing

    altitudes, densities = zip(*rows(), strict=True)
    largest = max(abs(d / fitted_density(z) - 1) for z, d in rows())
    inputs = pointing.ChapterInputs(
        block={},
        environment=None,
        printed={},
        speed_of_light_m_per_s=0.0,
        atmosphere_altitudes_km=altitudes,
        atmosphere_densities_kg_per_m3=densities,
        atmosphere_fit_bands=pipeline_fit_bands(),
    )
    assert pointing.fit_deviation_greatest_percent(inputs) == pytest.approx(100 * largest)
    # negative control: a density off by 1 % shows as a deviation of about 1 %
    shifted = (densities[0] * 1.01, *densities[1:])
    moved = pointing.fit_deviation_greatest_percent(
        pointing.ChapterInputs(**{**inputs.__dict__, "atmosphere_densities_kg_per_m3": shifted})
    )
    assert moved == pytest.approx(100 * abs(1.01 * densities[0] / fitted_density(300.0) - 1))
    assert moved > 0.9
    # without a fit there is nothing to compare
    assert math.isnan(
        pointing.fit_deviation_greatest_percent(
            pointing.ChapterInputs(**{**inputs.__dict__, "atmosphere_fit_bands": ()})
        )
    )


@pytest.mark.parametrize(
    "value, text",
    [(0.0463, "0.05"), (0.05, "0.05"), (0.0501, "0.06"), (2.3, "3"), (17.0, "20"), (0.0, "--")],
)
def test_a_bound_is_rounded_up_to_one_figure(value, text):
    from presentation.pointing import upper_bound_text

    assert upper_bound_text(value) == text
