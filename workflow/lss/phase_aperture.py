"""Secondary patterns of a circular aperture with phase errors (seed 003, chapter 2).

Normalised variables throughout: rho = r/a in [0, 1], u = (2 pi a / lambda) sin(theta), and the
far field e(u, phi) = E / A, with A = pi a^2 the aperture area, so that a uniformly illuminated
error-free aperture has e(0) = 1. The normalised gain is

    g(u, phi) = |e(u, phi)|^2 / eta_f,   eta_f = (1/A) int f^2 dA,

which is the gain of Eq. (6) divided by the ideal gain 4 pi A / lambda^2 of Eq. (8).

Two independent ways of evaluating the far-field integral are provided:

* ``far_field``: direct numerical integration of Eq. (2). The azimuthal integral is done by the
  trapezoidal rule on the aperture samples (an FFT gives their angular harmonics), each harmonic
  m is carried to the far field with its exact kernel 2 pi i^m J_m(u rho) e^{i m phi}, and the
  radial integral is Gauss-Legendre. No small-error expansion is involved.
* ``expansion_gain``: the report's second-order expansion of e^{i delta} (Eqs. 14-17), squared
  and truncated after the mean-square term, as in Eqs. (24), (26), (31), (35).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy import optimize, special

from lss.errors import SolverError

PhaseFunction = Callable[[np.ndarray, np.ndarray], np.ndarray]


# --------------------------------------------------------------------------------------------
# Quadrature and illumination
# --------------------------------------------------------------------------------------------


@lru_cache(maxsize=16)
def radial_nodes(n_rho: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre nodes and weights on rho in [0, 1] (read-only: they are cached, since
    the eigenvalue problem behind them was most of the cost of a gain evaluation)."""
    x, w = np.polynomial.legendre.leggauss(n_rho)
    rho, weights = 0.5 * (x + 1.0), 0.5 * w
    rho.setflags(write=False)
    weights.setflags(write=False)
    return rho, weights


def illumination(p: int, normalised: bool = True) -> Callable[[np.ndarray], np.ndarray]:
    """The (1 - rho^2)^p taper; normalised as in Eq. (10) so that its aperture mean is 1."""
    scale = (1.0 + p) if normalised else 1.0
    return lambda rho: scale * (1.0 - np.asarray(rho) ** 2) ** p


def aperture_mean(values: np.ndarray, rho: np.ndarray, w: np.ndarray) -> float:
    """(1/A) int values dA for a radially symmetric integrand sampled at the radial nodes."""
    return float(2.0 * np.sum(w * rho * values))


def taper_efficiency(f: Callable[[np.ndarray], np.ndarray], n_rho: int = 64) -> float:
    """eta_f = (1/A) int f^2 dA, the denominator of the gain (Eq. 6, Eq. 30 for f = 2(1-rho^2))."""
    rho, w = radial_nodes(n_rho)
    return aperture_mean(f(rho) ** 2, rho, w)


def gain_factor(p: int, n_rho: int = 64) -> float:
    """On-axis gain of the (1-rho^2)^p taper relative to uniform illumination (Table I column G)."""
    f = illumination(p, normalised=False)
    rho, w = radial_nodes(n_rho)
    mean_f = aperture_mean(f(rho), rho, w)
    return mean_f**2 / aperture_mean(f(rho) ** 2, rho, w)


# --------------------------------------------------------------------------------------------
# Direct numerical integration of the far-field integral, Eq. (2)
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Grid:
    """Aperture quadrature: Gauss-Legendre points in rho, equispaced points in phi'."""

    n_rho: int
    n_phi: int
    harmonic_tol: float = 1.0e-13


def far_field(
    f: Callable[[np.ndarray], np.ndarray],
    delta: PhaseFunction,
    u: np.ndarray,
    phi: float,
    grid: Grid,
) -> np.ndarray:
    """e(u, phi) = (1/A) int f(rho) exp(i[delta(rho, phi') + u rho cos(phi - phi')]) dA."""
    u = np.atleast_1d(np.asarray(u, dtype=float))
    rho, w = radial_nodes(grid.n_rho)
    phis = 2.0 * np.pi * np.arange(grid.n_phi) / grid.n_phi
    samples = f(rho)[:, None] * np.exp(1j * delta(rho[:, None], phis[None, :]))
    harmonics = np.fft.fft(samples, axis=1) / grid.n_phi  # samples = sum_m c_m e^{i m phi'}
    orders = np.rint(np.fft.fftfreq(grid.n_phi, 1.0 / grid.n_phi)).astype(int)
    size = np.max(np.abs(harmonics), axis=0)
    keep = size > grid.harmonic_tol * size.max()
    nyquist_band = np.abs(orders) >= grid.n_phi // 2 - 2
    if np.any(keep & nyquist_band):
        raise SolverError(
            "far_field: azimuthal grid too coarse, phase-error harmonics reach the Nyquist "
            f"order (n_phi={grid.n_phi}, largest harmonic {size[nyquist_band].max():.3e})"
        )
    # Harmonics -m and m share |J_m|: J_-m = (-1)^m J_m, so i^-m J_-m = i^m J_m.
    by_order: dict[int, np.ndarray] = {}
    for m, c_m in zip(orders[keep], harmonics[:, keep].T, strict=False):
        by_order.setdefault(abs(int(m)), np.zeros(grid.n_rho, dtype=complex))
        by_order[abs(int(m))] += c_m * np.exp(1j * m * phi)
    result = np.zeros(u.shape, dtype=complex)
    urho = u[:, None] * rho[None, :]
    for m in sorted(by_order):
        radial = special.jv(m, urho) @ (w * rho * by_order[m])
        result += 2.0 * (1j**m) * radial
    return result


def direct_gain(
    f: Callable[[np.ndarray], np.ndarray],
    delta: PhaseFunction,
    u: np.ndarray,
    phi: float,
    grid: Grid,
) -> np.ndarray:
    """Normalised gain |e|^2 / eta_f from the direct integration."""
    e = far_field(f, delta, u, phi, grid)
    return np.abs(e) ** 2 / taper_efficiency(f, grid.n_rho)


# --------------------------------------------------------------------------------------------
# Error families: delta = c (rho^k cos(n phi') - mean), scaled to a weighted rms (Eq. 13)
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ErrorCase:
    """A phase-error pattern rho^k cos(n phi') on a (1-rho^2)^p illumination.

    n = 0 is a radially symmetric error (the spherical reflector: k = 4); its weighted mean
    (a piston that does not change the pattern) is removed so that the rms is about zero.
    """

    name: str
    illumination_p: int
    radial_power: int
    azimuthal_order: int

    def taper(self) -> Callable[[np.ndarray], np.ndarray]:
        return illumination(self.illumination_p, normalised=True)

    def shape_moments(self, n_rho: int = 64) -> tuple[float, float]:
        """Weighted mean and rms of the unit shape rho^k cos(n phi') (Eq. 13 with f of Eq. 10)."""
        rho, w = radial_nodes(n_rho)
        f = self.taper()(rho)
        angular_ms = 1.0 if self.azimuthal_order == 0 else 0.5
        mean_f = aperture_mean(f, rho, w)
        radial = rho**self.radial_power
        mean = aperture_mean(f * radial, rho, w) / mean_f if self.azimuthal_order == 0 else 0.0
        ms = angular_ms * aperture_mean(f * radial**2, rho, w) / mean_f - mean**2
        return mean, float(np.sqrt(ms))

    def amplitude(self, rms: float, n_rho: int = 64) -> float:
        """Coefficient c such that c rho^k cos(n phi') has weighted rms `rms`."""
        return rms / self.shape_moments(n_rho)[1]

    def phase(self, rms: float, n_rho: int = 64) -> PhaseFunction:
        mean, sd = self.shape_moments(n_rho)
        c = rms / sd
        k, n = self.radial_power, self.azimuthal_order

        def delta(rho: np.ndarray, phi: np.ndarray) -> np.ndarray:
            return c * (rho**k * np.cos(n * phi) - mean)

        return delta

    def gain(self, rms: float, u: np.ndarray, phi: float, grid: Grid) -> np.ndarray:
        """Exact normalised gain pattern by direct integration."""
        return direct_gain(self.taper(), self.phase(rms, grid.n_rho), u, phi, grid)


def weighted_rms(f: Callable[[np.ndarray], np.ndarray], delta: PhaseFunction, grid: Grid) -> float:
    """Eq. (13) evaluated by quadrature over the aperture (about the weighted mean)."""
    rho, w = radial_nodes(grid.n_rho)
    phis = 2.0 * np.pi * np.arange(grid.n_phi) / grid.n_phi
    fr = f(rho)[:, None]
    d = delta(rho[:, None], phis[None, :])
    weight = (w * rho)[:, None] * fr
    mean = np.sum(weight * d) / np.sum(weight * np.ones_like(d))
    return float(np.sqrt(np.sum(weight * (d - mean) ** 2) / np.sum(weight * np.ones_like(d))))


# --------------------------------------------------------------------------------------------
# Bessel moments (Eqs. 19, 28, 33) and the small-error expansion (Eqs. 14-17)
# --------------------------------------------------------------------------------------------


def bessel_moment(k: int, n: int, u: np.ndarray, n_rho: int = 64) -> np.ndarray:
    """int_0^1 rho^k J_n(u rho) d rho by Gauss-Legendre.

    F_n, G_n, H_n, I_n, K_n of Eqs. 19, 28, 33 are k = 2, 3, 4, 5, 7."""
    rho, w = radial_nodes(n_rho)
    u = np.atleast_1d(np.asarray(u, dtype=float))
    return special.jv(n, u[:, None] * rho[None, :]) @ (w * rho**k)


def bessel_moment_series(k: int, n: int, u: np.ndarray, terms: int = 60) -> np.ndarray:
    """The power series of Eq. (19) (Appendix A's calculator program), for cross-checking."""
    u = np.atleast_1d(np.asarray(u, dtype=float))
    total = np.zeros_like(u)
    for p in range(terms):
        coeff = (-1.0) ** p / (
            (2 * p + n + k + 1) * special.factorial(p) * special.factorial(p + n)
        )
        total += coeff * (u / 2.0) ** (2 * p + n)
    return total


def expansion_gain(
    case: ErrorCase,
    rms: float,
    u: np.ndarray,
    phi: float,
    n_rho: int = 64,
    second_harmonic: int | None = None,
):
    """Gain from the second-order expansion of exp(i delta), truncated at order rms^2.

    e = e0 + e1 + e2 with e1 = O(rms), e2 = O(rms^2) (Eq. 17 for n >= 1; the n = 0 analogue
    1 + i delta - delta^2/2 for radially symmetric errors); |e|^2 ~ e0^2 + 2 Re(e0 e1*) + |e1|^2
    + 2 Re(e0 e2*), which is Eqs. (24), (31), (35) in general form. `second_harmonic` replaces
    the azimuthal order 2n of the g^2 J_2n cos(2n phi) term (to evaluate a misprint of it).
    """
    u = np.atleast_1d(np.asarray(u, dtype=float))
    rho, w = radial_nodes(n_rho)
    f = case.taper()(rho)
    mean, sd = case.shape_moments(n_rho)
    c = rms / sd
    n = case.azimuthal_order
    urho = u[:, None] * rho[None, :]
    weight = 2.0 * w * rho * f  # (1/A) int ... dA  ->  2 int ... rho d rho
    j0 = special.jv(0, urho)
    e0 = j0 @ weight
    if n == 0:
        g = c * (rho**case.radial_power - mean)
        e1 = 1j * (j0 @ (weight * g))
        e2 = -0.5 * (j0 @ (weight * g**2))
    else:
        g = c * rho**case.radial_power
        e1 = 1j ** (n + 1) * np.cos(n * phi) * (special.jv(n, urho) @ (weight * g))
        order = 2 * n if second_harmonic is None else second_harmonic
        e2 = -0.25 * (j0 @ (weight * g**2)) - (-1.0) ** n * 0.25 * np.cos(order * phi) * (
            special.jv(2 * n, urho) @ (weight * g**2)
        )
    power = (
        e0**2 + 2.0 * np.real(e0 * np.conj(e1)) + np.abs(e1) ** 2 + 2.0 * np.real(e0 * np.conj(e2))
    )
    return power / taper_efficiency(case.taper(), n_rho)


# --------------------------------------------------------------------------------------------
# The report's closed forms, written as printed and as corrected
# --------------------------------------------------------------------------------------------


def eq26_gain(rms: float, u: np.ndarray, phi: float, n_rho: int = 64) -> np.ndarray:
    """Eq. (26): uniform illumination, delta = 2 rms rho cos(2 phi'); normalised gain."""
    u = np.atleast_1d(np.asarray(u, dtype=float))
    j1u = j1_over_u(u)
    g0, g4, f2 = (bessel_moment(k, n, u, n_rho) for k, n in ((3, 0), (3, 4), (2, 2)))
    s2 = rms**2
    return (
        4 * j1u**2
        - 8 * s2 * j1u * (g0 + g4 * np.cos(4 * phi))
        + 16 * s2 * f2**2 * np.cos(2 * phi) ** 2
    )


def eq31_gain(rms: float, u: np.ndarray, phi: float, n_rho: int = 64) -> np.ndarray:
    """Eq. (31): quadratic illumination, delta = sqrt(6) rms rho cos(2 phi').

    Normalised by the ideal gain 4 pi A / lambda^2."""
    u = np.atleast_1d(np.asarray(u, dtype=float))
    m = {(k, n): bessel_moment(k, n, u, n_rho) for k, n in ((3, 0), (5, 0), (3, 4), (5, 4))}
    f2, h2 = bessel_moment(2, 2, u, n_rho), bessel_moment(4, 2, u, n_rho)
    x = j1_over_u(u) - m[(3, 0)]
    s2 = rms**2
    bracket = (
        x * (m[(3, 0)] - m[(5, 0)] + (m[(3, 4)] - m[(5, 4)]) * np.cos(4 * phi))
        - 2 * (f2 - h2) ** 2 * np.cos(2 * phi) ** 2
    )
    return 0.75 * (16 * x**2 - 48 * s2 * bracket)


def eq35_gain(rms: float, u: np.ndarray, cross_factor: float, n_rho: int = 64) -> np.ndarray:
    """Eq. (35) at phi = 0 (quadratic illumination, delta = 2 sqrt(3) rms rho^2 cos 2phi').

    3piA/lambda^2 {16 X^2 - 96 rms^2 [X (I0-K0+I4-K4) - cross_factor (G2-I2)^2]}, normalised.
    The printed equation reads cross_factor = 1; the expansion of Eq. (34) gives 2.
    """
    u = np.atleast_1d(np.asarray(u, dtype=float))
    i0, k0, i4, k4 = (bessel_moment(k, n, u, n_rho) for k, n in ((5, 0), (7, 0), (5, 4), (7, 4)))
    g0, g2, i2 = (bessel_moment(k, n, u, n_rho) for k, n in ((3, 0), (3, 2), (5, 2)))
    x = j1_over_u(u) - g0
    s2 = rms**2
    return 0.75 * (16 * x**2 - 96 * s2 * (x * (i0 - k0 + i4 - k4) - cross_factor * (g2 - i2) ** 2))


def spherical_mn(rms: float, u: np.ndarray, n_rho: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """M(u), N(u) of Eq. (41) by quadrature: 4 int (rho - rho^3) J0(u rho) {cos, sin}(b rho^4)."""
    u = np.atleast_1d(np.asarray(u, dtype=float))
    rho, w = radial_nodes(n_rho)
    b = SPHERICAL.amplitude(rms, n_rho)
    j0 = special.jv(0, u[:, None] * rho[None, :])
    base = 4.0 * w * (rho - rho**3)
    return j0 @ (base * np.cos(b * rho**4)), j0 @ (base * np.sin(b * rho**4))


def eq43_gain(rms: float, u: np.ndarray, n_rho: int = 64) -> np.ndarray:
    """Eq. (43): (3 pi A / lambda^2)(M^2 + N^2), normalised by 4 pi A / lambda^2."""
    m, n = spherical_mn(rms, u, n_rho)
    return 0.75 * (m**2 + n**2)


def scallop_field(rms: float, u: np.ndarray) -> np.ndarray:
    """Eq. (50) (large-n limit of delta = 2 rms rho cos n phi'), as e = E/A; Lommel's integral."""
    u = np.atleast_1d(np.asarray(u, dtype=float))
    b = 2.0 * rms
    out = np.empty_like(u)
    near = np.abs(u - b) < 1.0e-6 * max(b, 1.0)
    uu = u[~near]
    out[~near] = (
        2.0
        * (uu * special.j0(b) * special.j1(uu) - b * special.j0(uu) * special.j1(b))
        / (uu**2 - b**2)
    )
    # u = 2 rms: int_0^1 J0(b rho)^2 rho d rho = (J0(b)^2 + J1(b)^2) / 2
    out[near] = special.j0(b) ** 2 + special.j1(b) ** 2
    return out


def eq51_gain(rms: float, u: np.ndarray, denominator_coeff: float) -> np.ndarray:
    """Eq. (51): 4 [u J0(2s) J1(u) - 2s J0(u) J1(2s)]^2 / (u^2 - c s^2)^2.

    Printed with c = 2; Eq. (50) and the Lommel integral give c = 4.
    """
    u = np.atleast_1d(np.asarray(u, dtype=float))
    b = 2.0 * rms
    numerator = u * special.j0(b) * special.j1(u) - b * special.j0(u) * special.j1(b)
    return 4.0 * numerator**2 / (u**2 - denominator_coeff * rms**2) ** 2


def eq52_gain(rms: np.ndarray) -> np.ndarray:
    """Eq. (52): on-axis gain J1^2(2s) / s^2 of the scallop error."""
    rms = np.asarray(rms, dtype=float)
    return np.where(rms > 0, (2.0 * j1_over_u(2.0 * rms)) ** 2, 1.0)


def eq53_ratio_as_printed(rms: float, u: np.ndarray) -> np.ndarray:
    """Eq. (53) as printed: 4 s^2 / (u^2 - 4 s^2)^2 [2 J0(2s)/J1(2s) - 2 s J0(u)]^2."""
    u = np.atleast_1d(np.asarray(u, dtype=float))
    b = 2.0 * rms
    return (
        4.0
        * rms**2
        / (u**2 - b**2) ** 2
        * (2.0 * special.j0(b) / special.j1(b) - b * special.j0(u)) ** 2
    )


def eq53_ratio_corrected(rms: float, u: np.ndarray) -> np.ndarray:
    """G(u)/G(0) from Eqs. (51)-(52): 4 s^2/(u^2-4s^2)^2 [u J1(u) J0(2s)/J1(2s) - 2 s J0(u)]^2."""
    u = np.atleast_1d(np.asarray(u, dtype=float))
    b = 2.0 * rms
    return (
        4.0
        * rms**2
        / (u**2 - b**2) ** 2
        * (u * special.j1(u) * special.j0(b) / special.j1(b) - b * special.j0(u)) ** 2
    )


def j1_over_u(u: np.ndarray) -> np.ndarray:
    """J1(u)/u, with its series 1/2 - u^2/16 near 0 (where J1 underflows for tiny u)."""
    u = np.asarray(u, dtype=float)
    small = np.abs(u) < 1e-6
    safe = np.where(small, 1.0, u)
    return np.where(small, 0.5 - u**2 / 16.0, special.j1(safe) / safe)


# The cases for which the report prints closed forms (sec. 3.1-3.4, 4): the printed equations
# hold for these definitions only, whatever the configured study cases are.
EQ26_CASE = ErrorCase("eq26", illumination_p=0, radial_power=1, azimuthal_order=2)
EQ31_CASE = ErrorCase("eq31", illumination_p=1, radial_power=1, azimuthal_order=2)
EQ35_CASE = ErrorCase("eq35", illumination_p=1, radial_power=2, azimuthal_order=2)
SPHERICAL = ErrorCase("spherical", illumination_p=1, radial_power=4, azimuthal_order=0)


def scallop_case(order: int) -> ErrorCase:
    """Sec. 4: uniform illumination, delta = 2 rms rho cos(n phi') with large n."""
    return ErrorCase(f"scallop_n{order}", illumination_p=0, radial_power=1, azimuthal_order=order)


# --------------------------------------------------------------------------------------------
# Pattern characteristics: Table I and side-lobe increments
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class PatternCharacteristics:
    p: int
    gain_factor: float
    half_power_u: float
    first_zero_u: float
    second_zero_u: float
    first_sidelobe_u: float
    first_sidelobe_db: float

    @property
    def half_power_width_lambda_over_d(self) -> float:
        """Full half-power width in units of lambda/D for D >> lambda (theta = 2u/(pi D/lambda))."""
        return 2.0 * self.half_power_u / np.pi

    @property
    def first_zero_lambda_over_d(self) -> float:
        """sin(theta_0) D / lambda = u_0 / pi."""
        return self.first_zero_u / np.pi


def pattern_zeros(
    field: Callable[[np.ndarray], np.ndarray], u_max: float, step: float
) -> list[float]:
    """Sign changes of a real far field e(u) on (0, u_max], refined with Brent's method."""
    grid = np.arange(step, u_max + step, step)
    values = field(grid)
    roots = []
    for a, b, fa, fb in zip(grid[:-1], grid[1:], values[:-1], values[1:], strict=False):
        if fa == 0.0:
            roots.append(float(a))
        elif fa * fb < 0:
            roots.append(
                float(optimize.brentq(lambda x: field(np.array([x]))[0], a, b, xtol=1e-13))
            )
    return roots


def table_one_row(
    p: int,
    n_rho: int = 64,
    u_max: float = 30.0,
    step: float = 0.05,
    half_power_level: float = 0.5,
) -> PatternCharacteristics:
    """Gain factor, half-power point, first zero and first side lobe of the (1-rho^2)^p taper,
    from numerical integration of Eq. (4) (not from the Lambda-function formula).

    ``half_power_level`` is the relative power at which the beam width is taken (1/2: half
    power; 10^-0.3 for a width read 3 dB down)."""
    f = illumination(p, normalised=False)
    rho, w = radial_nodes(n_rho)
    weight = 2.0 * w * rho * f(rho)

    def field(u: np.ndarray) -> np.ndarray:
        return special.j0(np.asarray(u)[:, None] * rho[None, :]) @ weight

    e_axis = field(np.array([0.0]))[0]
    zeros = pattern_zeros(field, u_max, step)
    if len(zeros) < 2:
        raise SolverError(f"table_one_row: fewer than two pattern zeros below u={u_max} for p={p}")
    z1, z2 = zeros[0], zeros[1]
    half = optimize.brentq(
        lambda x: (field(np.array([x]))[0] / e_axis) ** 2 - half_power_level, 1e-9, z1, xtol=1e-13
    )
    lobe = optimize.minimize_scalar(
        lambda x: -((field(np.array([x]))[0] / e_axis) ** 2),
        bounds=(z1, z2),
        method="bounded",
        options={"xatol": 1e-10},
    )
    if not lobe.success:
        raise SolverError(f"table_one_row: side-lobe search failed for p={p} on ({z1}, {z2})")
    return PatternCharacteristics(
        p=p,
        gain_factor=gain_factor(p, n_rho),
        half_power_u=float(half),
        first_zero_u=z1,
        second_zero_u=z2,
        first_sidelobe_u=float(lobe.x),
        first_sidelobe_db=float(10.0 * np.log10(-1.0 / lobe.fun)),
    )


def tabulated_half_power_u(
    p: int, table_step: float, n_rho: int = 64, interpolate: bool = False, level: float = 0.5
) -> float:
    """The half-power point of the (1-rho^2)^p taper read from a table of its power pattern.

    The table holds the relative power at u = 0, table_step, 2 table_step, ... . Without
    ``interpolate`` the entry nearest to the crossing of ``level`` is taken (a reading
    accurate to half a step); with it, the power is interpolated linearly between the two
    entries that bracket the crossing.
    """
    f = illumination(p, normalised=False)
    rho, w = radial_nodes(n_rho)
    weight = 2.0 * w * rho * f(rho)

    def power(u: np.ndarray) -> np.ndarray:
        e = special.j0(np.asarray(u)[:, None] * rho[None, :]) @ weight
        return (e / weight.sum()) ** 2

    u = table_step * np.arange(int(np.ceil(10.0 / table_step)) + 1)
    g = power(u)
    below = np.flatnonzero(g < level)
    if below.size == 0:
        raise SolverError(f"tabulated_half_power_u: power stays above {level} for u <= {u[-1]}")
    k = int(below[0])
    if interpolate:
        return float(u[k - 1] + (g[k - 1] - level) / (g[k - 1] - g[k]) * table_step)
    return float(u[k - 1] if g[k - 1] - level < level - g[k] else u[k])


def sidelobe_peak(
    gain: Callable[[np.ndarray], np.ndarray], window: tuple[float, float], n_u: int
) -> tuple[float, float]:
    """Largest value of a pattern on a u window: dense scan, refined by a parabola through the
    best scan point and its neighbours (one pattern evaluation in all)."""
    grid = np.linspace(window[0], window[1], n_u)
    values = gain(grid)
    i = int(np.argmax(values))
    if 0 < i < n_u - 1:
        y0, y1, y2 = values[i - 1], values[i], values[i + 1]
        curvature = y0 - 2.0 * y1 + y2
        if curvature < 0:
            shift = 0.5 * (y0 - y2) / curvature
            h = grid[1] - grid[0]
            return float(grid[i] + shift * h), float(y1 - 0.25 * (y0 - y2) * shift)
    return float(grid[i]), float(values[i])


def relative_gain(case: ErrorCase, rms: float, u: np.ndarray, phi: float, grid: Grid) -> np.ndarray:
    """g(u; rms) / g(0; rms): the pattern relative to its own (degraded) main lobe."""
    axis = case.gain(rms, np.array([0.0]), phi, grid)[0]
    return case.gain(rms, np.atleast_1d(u), phi, grid) / axis


def sidelobe_increment(
    case: ErrorCase, rms: float, phi: float, u_sidelobe: float, grid: Grid
) -> float:
    """Relative side-lobe increment (Eq. 66): g(u; rms)/g(0; rms) - g(u; 0)/g(0; 0), taken at
    the error-free side-lobe peak u_sidelobe, as the source does in Eqs. (67) and (77)-(78).
    (Errors fill the nulls, so a 'peak' of the degraded pattern may not exist.)"""
    u = np.array([u_sidelobe])
    return float(
        relative_gain(case, rms, u, phi, grid)[0] - relative_gain(case, 0.0, u, phi, grid)[0]
    )


def eq37_rms(f_over_d: float, d_over_lambda: float) -> float:
    """Eq. (37): rms phase of a spherical reflector with the feed at the paraxial focus."""
    return np.sqrt(7.0 / 5.0) / 6.0 * np.pi / 256.0 * d_over_lambda / f_over_d**3


def spherical_path_phase(rho: np.ndarray, f_over_d: float, d_over_lambda: float) -> np.ndarray:
    """Exact aperture phase (rad) of a sphere of radius 2F with the feed at the paraxial focus.

    Receiving an axial plane wave: path from a plane above the dish to the surface point
    (r, z_s) plus the path from there to the feed at (0, F); relative to the axial ray. For a
    paraboloid this is constant; Eq. (37) keeps its leading, rho^4, term (2 x the sag difference).
    """
    f = f_over_d  # lengths in units of D
    radius = 2.0 * f
    r = 0.5 * np.asarray(rho, dtype=float)
    if np.any(r >= radius):
        raise SolverError(f"spherical_path_phase: aperture exceeds the sphere (F/D={f_over_d})")
    sag = radius - np.sqrt(radius**2 - r**2)
    path = -sag + np.sqrt(r**2 + (f - sag) ** 2) - f
    return 2.0 * np.pi * d_over_lambda * path


def surface_to_phase_rms(surface_rms_over_lambda: float, path_factor: float) -> float:
    """rms phase (rad) of a reflector whose surface rms is a fraction of the wavelength;
    `path_factor` is the optical path per unit surface deviation (2 at normal incidence)."""
    return 2.0 * np.pi * path_factor * surface_rms_over_lambda
