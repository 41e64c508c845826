"""Empirical deployment law for the folded strips: undeployed fraction u = a * N^(-p).

Fitted by least squares on log u against log N (N the effective load, N/m). Uncertainties are
the usual OLS standard errors from the residual scatter; the tension for a target deployment
carries them to first order (delta method), including the a-p covariance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# Student's t quantile from scipy.special: what scipy.stats.t.ppf calls, without the ~1 s import.
from scipy.special import stdtrit

from lss.errors import SolverError


@dataclass(frozen=True)
class PowerLaw:
    log_a: float  # natural log of a (a in units of (N/m)^p)
    p: float
    cov: tuple[tuple[float, float], tuple[float, float]]  # covariance of (log_a, p)
    points: int
    residual_sd: float

    @property
    def a(self) -> float:
        return math.exp(self.log_a)

    @property
    def p_se(self) -> float:
        return math.sqrt(self.cov[1][1])

    @property
    def log_a_se(self) -> float:
        return math.sqrt(self.cov[0][0])

    def undeployed(self, load_n_per_m) -> np.ndarray:
        return np.exp(self.log_a - self.p * np.log(np.asarray(load_n_per_m, dtype=float)))

    def load_for(self, undeployed_fraction: float) -> float:
        """Effective load (N/m) at which the law reaches ``undeployed_fraction``."""
        return math.exp((self.log_a - math.log(undeployed_fraction)) / self.p)

    def load_interval(self, undeployed_fraction: float, confidence: float) -> tuple[float, float]:
        """Confidence interval of :meth:`load_for` (log-normal, delta method)."""
        log_n = (self.log_a - math.log(undeployed_fraction)) / self.p
        grad = np.array([1.0 / self.p, -log_n / self.p])
        sd = math.sqrt(float(grad @ np.array(self.cov) @ grad))
        t = stdtrit(self.points - 2, 0.5 + confidence / 2.0)
        return math.exp(log_n - t * sd), math.exp(log_n + t * sd)

    def p_interval(self, confidence: float) -> tuple[float, float]:
        t = stdtrit(self.points - 2, 0.5 + confidence / 2.0)
        return self.p - t * self.p_se, self.p + t * self.p_se


def fit_power_law(load_n_per_m, undeployed_fraction) -> PowerLaw:
    """Least squares of log u = log a - p log N over the given points."""
    load = np.asarray(load_n_per_m, dtype=float)
    u = np.asarray(undeployed_fraction, dtype=float)
    keep = (load > 0.0) & (u > 0.0) & np.isfinite(load) & np.isfinite(u)
    load, u = load[keep], u[keep]
    if load.size < 3:
        raise SolverError(f"power-law fit needs at least 3 points with N>0, u>0; got {load.size}")
    design = np.column_stack([np.ones(load.size), -np.log(load)])
    target = np.log(u)
    coef, _res, rank, _sv = np.linalg.lstsq(design, target, rcond=None)
    if rank < 2:
        raise SolverError(f"power-law fit is degenerate: loads {sorted(set(load.tolist()))}")
    residual = target - design @ coef
    dof = load.size - 2
    variance = float(residual @ residual) / dof if dof > 0 else math.nan
    cov = variance * np.linalg.inv(design.T @ design)
    return PowerLaw(
        log_a=float(coef[0]),
        p=float(coef[1]),
        cov=(
            (float(cov[0, 0]), float(cov[0, 1])),
            (float(cov[1, 0]), float(cov[1, 1])),
        ),
        points=int(load.size),
        residual_sd=math.sqrt(variance),
    )
