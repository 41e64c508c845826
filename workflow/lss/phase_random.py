"""Random surface errors with a correlation length (Ruze 1966), beyond seed 003 ch. 2.

A uniformly illuminated circular aperture of diameter D carries a Gaussian random phase field of
rms sigma and correlation exp(-r^2/c^2). Ruze's expectation of the normalised gain is

    <g(u)> = e^{-sigma^2} [ g0(u) + (2c/D)^2 sum_{n>=1} sigma^{2n}/(n n!) exp(-(u 2c/D)^2 / (4n)) ],

with u = (pi D / lambda) sin(theta) and g0 = (2 J1(u)/u)^2. It assumes c << D (edge effects of the
correlation ignored). The Monte Carlo check samples the field on a square grid over the aperture
(white noise convolved with a Gaussian kernel), and sums the far field directly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import special

from lss.errors import SolverError
from lss.phase_aperture import j1_over_u


def ruze_expected_gain(
    u: np.ndarray, sigma: float, c_over_d: float, tol: float = 1e-16
) -> np.ndarray:
    """Ruze's expected normalised gain (uniform illumination, Gaussian correlation)."""
    u = np.atleast_1d(np.asarray(u, dtype=float))
    g0 = (2.0 * j1_over_u(u)) ** 2
    return np.exp(-(sigma**2)) * (g0 + ruze_scattered(u, sigma, c_over_d, tol))


def ruze_scattered(u: np.ndarray, sigma: float, c_over_d: float, tol: float = 1e-16) -> np.ndarray:
    """The scattered (correlation) sum of Ruze's formula, before the e^{-sigma^2} factor."""
    u = np.atleast_1d(np.asarray(u, dtype=float))
    scale = (2.0 * c_over_d) ** 2
    total = np.zeros_like(u)
    for n in range(1, 400):
        try:
            weight = sigma ** (2 * n) / (n * special.factorial(n))
        except OverflowError:  # a Python float's power raises; numpy's gives inf (below)
            weight = math.inf
        term = weight * np.exp(-((u * 2.0 * c_over_d) ** 2) / (4 * n))
        if np.any(np.isinf(term)):
            raise SolverError(
                f"ruze_scattered: term {n} overflows for sigma={sigma}, c/D={c_over_d}; the "
                "series is summed for phase errors of a few radians at most"
            )
        total += term
        if np.all(term <= tol * np.maximum(total, 1e-300)):
            return scale * total
    raise SolverError(f"ruze_scattered: series did not converge for sigma={sigma}, c/D={c_over_d}")


@dataclass(frozen=True)
class CorrelatedMonteCarlo:
    u: np.ndarray
    mean_gain: np.ndarray
    standard_error: np.ndarray
    error_free_gain: np.ndarray
    sampled_rms: float
    trials: int


def correlated_field(
    n_grid: int, c_cells: float, trials: int, rng: np.random.Generator
) -> np.ndarray:
    """Unit-variance Gaussian fields with correlation exp(-r^2/c^2), c in grid cells.

    White noise convolved with exp(-2 r^2/c^2) (whose self-convolution is exp(-r^2/c^2)), on a
    periodic grid padded by four correlation lengths so that the wrap-around does not reach the
    aperture. The discrete kernel's energy fixes the variance exactly.
    """
    pad = int(np.ceil(4.0 * c_cells))
    size = int(2 ** np.ceil(np.log2(n_grid + 2 * pad)))
    k = np.fft.fftfreq(size, 1.0 / size)
    r2 = k[:, None] ** 2 + k[None, :] ** 2
    kernel = np.exp(-2.0 * r2 / c_cells**2)
    kernel /= np.sqrt(np.sum(kernel**2))
    noise = rng.standard_normal((trials, size, size))
    field = np.fft.ifft2(np.fft.fft2(noise) * np.fft.fft2(kernel)[None, :, :]).real
    return field[:, :n_grid, :n_grid]


def monte_carlo_correlated(
    u: np.ndarray,
    sigma: float,
    c_over_d: float,
    n_grid: int,
    trials: int,
    rng: np.random.Generator,
) -> CorrelatedMonteCarlo:
    """Sample mean of |e(u, phi=0)|^2 over random correlated phase fields on a sampled aperture."""
    u = np.atleast_1d(np.asarray(u, dtype=float))
    c_cells = c_over_d * n_grid
    if c_cells < 2.0:
        raise SolverError(
            f"monte_carlo_correlated: correlation length {c_cells:.2f} cells is under-resolved "
            f"(c/D={c_over_d}, n_grid={n_grid}); need at least 2 cells"
        )
    coord = (np.arange(n_grid) + 0.5) / n_grid * 2.0 - 1.0  # rho-units, aperture radius 1
    inside = (coord[:, None] ** 2 + coord[None, :] ** 2) <= 1.0
    phases = sigma * correlated_field(n_grid, c_cells, trials, rng)
    # phi = 0 cut: sum over y first, then a DFT along x with kernel e^{i u x}
    columns = np.sum(inside[None, :, :] * np.exp(1j * phases), axis=2)  # (trials, n_x)
    kernel = np.exp(1j * np.outer(u, coord))  # (n_u, n_x)
    fields = columns @ kernel.T
    reference = kernel @ np.sum(inside, axis=1)
    axis_power = np.sum(inside) ** 2
    gains = np.abs(fields) ** 2 / axis_power
    sampled = phases[:, inside]
    return CorrelatedMonteCarlo(
        u=u,
        mean_gain=gains.mean(axis=0),
        standard_error=gains.std(axis=0, ddof=1) / np.sqrt(trials),
        error_free_gain=np.abs(reference) ** 2 / axis_power,
        sampled_rms=float(np.sqrt(np.mean(sampled**2))),
        trials=trials,
    )


def exact_expected_gain(u: np.ndarray, sigma: float, c_over_d: float, n_grid: int) -> np.ndarray:
    """Exact expectation of |e(u, phi=0)|^2 for the sampled aperture of the Monte Carlo.

    <|e|^2> = (1/N^2) sum_{i,j} exp(-sigma^2 (1 - rho(r_i - r_j))) e^{i u (x_i - x_j)}; grouping
    the pairs by their offset, the count of pairs per offset is the aperture's autocorrelation
    (an FFT). No c << D assumption, unlike Ruze's formula.
    """
    u = np.atleast_1d(np.asarray(u, dtype=float))
    coord = (np.arange(n_grid) + 0.5) / n_grid * 2.0 - 1.0
    inside = ((coord[:, None] ** 2 + coord[None, :] ** 2) <= 1.0).astype(float)
    size = 2 * n_grid
    spectrum = np.fft.fft2(inside, s=(size, size))
    pairs = np.rint(np.fft.ifft2(np.abs(spectrum) ** 2).real)  # pair count per (dx, dy) offset
    offset = np.fft.fftfreq(size, 1.0 / size)  # in cells
    c_cells = c_over_d * n_grid
    r2 = offset[:, None] ** 2 + offset[None, :] ** 2
    weight = pairs * np.exp(-(sigma**2) * (1.0 - np.exp(-r2 / c_cells**2)))
    column = weight.sum(axis=1)  # sum over dy: phi = 0 cut depends on dx only
    dx = offset * (2.0 / n_grid)  # in aperture radii
    return (np.cos(np.outer(u, dx)) @ column) / inside.sum() ** 2
