"""Pitch dynamics of the anchor-cable gravity-gradient system (Hedgepeth et al. 1981, Ch. 1,
Appendix E) and integral-feedback stability (Appendix F).

Appendix E: a rigid reflector-feed body (pitch inertia I, mass m) hangs by a harness of length l
from a long cable of length l_a to an anchor of mass m_a. Degrees of freedom theta (reflector
pitch) and theta_a (cable angle); the cable tension T = 3 Omega^2 m_bar (l + l_a). Everything is
non-dimensional here: I = 1, Omega = 1, l_a = 1, so that the two parameters are

    alpha = m_bar l l_a / I,      beta = 1 + l / l_a,      m_bar = m m_a / (m + m_a).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import linalg

from lss.errors import SolverError


# ------------------------------------------------------------------ Appendix E system
@dataclass(frozen=True)
class CableSystem:
    alpha: float
    beta: float

    def __post_init__(self):
        if self.alpha <= 0 or self.beta <= 1:
            raise ValueError(f"need alpha > 0 and beta > 1, got {self.alpha}, {self.beta}")

    @property
    def harness(self) -> float:  # l / l_a
        return self.beta - 1.0

    @property
    def reduced_mass(self) -> float:  # m_bar with I = l_a = 1
        return self.alpha / self.harness

    @property
    def tension(self) -> float:  # T / (I Omega^2 / l_a)
        return 3.0 * self.reduced_mass * self.beta

    def matrices(self) -> tuple[np.ndarray, np.ndarray]:
        """(mass, stiffness) of Eq E-5 for (theta, theta_a)."""
        m, ell = self.reduced_mass, self.harness
        mass = np.array([[1.0 + m * ell**2, m * ell], [m * ell, m]])
        stiffness = np.diag([self.tension * ell, self.tension])
        return mass, stiffness


def pitch_mode_frequencies(alpha: float, beta: float) -> tuple[float, float]:
    """(omega_1/Omega)^2, (omega_2/Omega)^2 by the closed form Eq E-6."""
    s = 1 + alpha * beta
    disc = s * s - 4 * alpha
    if disc < 0:
        raise SolverError(f"Eq E-6 discriminant negative for alpha = {alpha}, beta = {beta}")
    root = math.sqrt(disc)
    return 1.5 * beta * (s - root), 1.5 * beta * (s + root)


def mode_ratio(frequency_squared: float, beta: float) -> float:
    """theta_a/theta of a mode, from the second row of Eq E-5 (Eq E-7)."""
    return (beta - 1) / (3 * beta / frequency_squared - 1)


def modes_direct(system: CableSystem) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues (omega/Omega)^2 and mode shapes (theta = 1) of Eq E-5 by a generalised
    symmetric eigen-solution, independent of Eqs E-6 and E-7."""
    mass, stiffness = system.matrices()
    values, vectors = linalg.eigh(stiffness, mass)
    return values, vectors / vectors[0]


def participation_factors(system: CableSystem) -> np.ndarray:
    """P_i = I / m_i with the generalised mass m_i = phi^T M phi of mode phi = (1, theta_a/theta):
    theta = (M_y / I omega^2) sum P_i / ((omega_i/omega)^2 - 1) (Eq E-10)."""
    mass, _ = system.matrices()
    _, shapes = modes_direct(system)
    return np.array([1.0 / (shapes[:, i] @ mass @ shapes[:, i]) for i in range(2)])


def participation_factors_as_printed(alpha: float, beta: float) -> tuple[float, float]:
    """Eq E-11 as printed, 1/(1 + alpha [l/l_a + (l_a/l)(theta_a/theta)^2]): the generalised
    mass without its cross term 2 m_bar l l_a theta_a/theta."""
    return tuple(
        participation_factor_as_printed(alpha, beta, mode_ratio(x, beta))
        for x in pitch_mode_frequencies(alpha, beta)
    )


def participation_factor_as_printed(alpha: float, beta: float, ratio: float) -> float:
    """Eq E-11 as printed for a mode of ratio theta_a/theta = ``ratio`` (any value: a rounded
    or read-off one as well as the root of Eq E-7)."""
    ell = beta - 1
    return 1.0 / (1.0 + alpha * (ell + ratio * ratio / ell))


def mode_ratio_for_participation(alpha: float, beta: float, factor: float) -> float:
    """|theta_a/theta| for which Eq E-11 as printed gives the participation factor ``factor``:
    the inverse of :func:`participation_factor_as_printed`."""
    ell = beta - 1
    # the largest factor, that of a mode with theta_a = 0
    if not 0.0 < factor <= 1.0 / (1.0 + alpha * ell):
        raise ValueError(
            f"no mode ratio gives P = {factor:g} at alpha = {alpha:g}, l/l_a = {ell:g}"
        )
    return math.sqrt(max(((1.0 / factor - 1.0) / alpha - ell) * ell, 0.0))


def amplification_direct(system: CableSystem, frequency_ratio: float) -> float:
    """theta / theta_0 under M_y sin(omega t), theta_0 = M_y / (T l), by solving Eq E-5."""
    mass, stiffness = system.matrices()
    x = frequency_ratio**2
    response = np.linalg.solve(stiffness - x * mass, np.array([1.0, 0.0]))
    return response[0] * system.tension * system.harness


def amplification_as_printed(alpha: float, beta: float, frequency_ratio: float) -> float:
    """The bracket of Eq E-8 as printed."""
    x = frequency_ratio**2
    bracket = (
        1
        - (1 - alpha + alpha * beta) / (3 * alpha * beta) * x
        - (beta - 1) / (9 * beta**2) * x * x / (1 - x / (3 * beta))
    )
    return 1.0 / bracket


def damping_amplification(
    alpha: float, beta: float, frequency_digits: int | None = None
) -> tuple[float, float]:
    """A_d of both modes (Eq E-18): (omega/Omega)^4 / (9 alpha^2 beta^2 (1 + r^2/(beta - 1))),
    r = theta_a/theta of Eq E-7. With ``frequency_digits``, omega/Omega is first cut to that
    many significant digits (as a table computed from rounded roots of Eq E-6 would be)."""
    out = []
    for x in pitch_mode_frequencies(alpha, beta):
        if frequency_digits is not None:
            x = float(f"{math.sqrt(x):.{frequency_digits}g}") ** 2
        r = mode_ratio(x, beta)
        out.append(x * x / (9 * alpha**2 * beta**2 * (1 + r * r / (beta - 1))))
    return tuple(out)


def damping_amplification_energy(system: CableSystem) -> np.ndarray:
    """A_d from the energies of Eqs E-13 to E-17 evaluated on the direct mode shapes:
    A_d = omega^4 I^2 theta^2 / (T l . T (l theta^2 + l_a theta_a^2)), with I = 1."""
    values, shapes = modes_direct(system)
    t, ell = system.tension, system.harness
    out = []
    for i in range(2):
        theta, theta_a = shapes[:, i]
        potential = t * (ell * theta**2 + theta_a**2)  # twice E_p of Eq E-2
        out.append(values[i] ** 2 * theta**2 / (t * ell * potential))
    return np.array(out)


# ------------------------------------------------------------------ Appendix F
def closed_loop_parts(
    inertia: float,
    corner: float,
    damping: float,
    rolloff: tuple[float, float] | None = None,
    mode: tuple[float, float, float] | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """(P0, P1), equal-length coefficient arrays (highest power first) with the characteristic
    polynomial of :func:`characteristic_polynomial` equal to P0 + A P1: the gain A enters the
    loop linearly, so a scan over A needs the polynomial products only once."""
    numerator = np.array([1.0, corner * damping, corner**2])
    denominator = np.array([1.0, 0.0])  # p
    if rolloff is not None:
        w1, w2 = rolloff
        denominator = np.polymul(denominator, np.polymul([1 / w1, 1.0], [1 / w2, 1.0]))
    if mode is None:
        plant, per_gain = np.polymul([inertia, 0.0, 0.0], denominator), numerator
    else:
        modal_mass, frequency, modal_damping = mode
        modal = modal_mass * np.array([1.0, modal_damping * frequency, frequency**2])
        # Z = (I_i q + I p^2) / (I p^2 I_i q): clear the fractions
        plant = np.polymul(denominator, np.polymul([inertia, 0.0, 0.0], modal))
        per_gain = np.polymul(numerator, np.polyadd(modal, [inertia, 0.0, 0.0]))
    size = max(len(plant), len(per_gain))
    return (
        np.pad(plant, (size - len(plant), 0)),
        np.pad(per_gain, (size - len(per_gain), 0)),
    )


def characteristic_polynomial(
    inertia: float,
    gain: float,
    corner: float,
    damping: float,
    rolloff: tuple[float, float] | None = None,
    mode: tuple[float, float, float] | None = None,
) -> np.ndarray:
    """Coefficients (highest power first) of the closed loop 1 + F(p) Z(p) = 0 for the feedback
    F(p) = A (p^2 + w0 g p + w0^2) / p (Eq F-4), with the roll-off (1 + p/w1)(1 + p/w2) when
    ``rolloff`` = (w1, w2) is given (Eq F-14), and the rigid body Z = 1/(I p^2) plus, when
    ``mode`` = (I_i, w_i, g_i) is given, one structural mode 1/(I_i (p^2 + g_i w_i p + w_i^2))
    (Eq F-8). Without a mode this is I p^2 H(p) + G(p) = 0 (Eq F-2)."""
    fixed, per_gain = closed_loop_parts(inertia, corner, damping, rolloff, mode)
    return fixed + gain * per_gain


def is_stable(coefficients: np.ndarray) -> bool:
    return bool(np.all(np.roots(coefficients).real < 0))


def all_roots_stable(coefficients: np.ndarray) -> np.ndarray:
    """:func:`is_stable` of each row of ``coefficients`` (leading coefficients nonzero), from
    one batched eigenvalue call on the rows' companion matrices (the matrices np.roots builds)."""
    rows = np.atleast_2d(np.asarray(coefficients, dtype=float))
    degree = rows.shape[1] - 1
    if np.any(rows[:, 0] == 0.0):
        raise ValueError("all_roots_stable needs nonzero leading coefficients")
    companion = np.zeros((len(rows), degree, degree))
    companion[:, 0, :] = -rows[:, 1:] / rows[:, :1]
    companion[:, np.arange(1, degree), np.arange(degree - 1)] = 1.0
    return np.all(np.linalg.eigvals(companion).real < 0, axis=1)


def stable_gain_range(
    inertia: float,
    corner: float,
    damping: float,
    rolloff: tuple[float, float] | None = None,
    span: tuple[float, float] = (1e-6, 1e6),
    points: int = 241,
    mode: tuple[float, float, float] | None = None,
) -> tuple[float, float]:
    """(A_min, A_max) of the gains that make every root of Eq F-2 stable, from a log scan of
    A refined by bisection on the root real parts; A_max = inf without roll-off."""
    fixed, per_gain = closed_loop_parts(inertia, corner, damping, rolloff, mode)

    def stable(a):
        return is_stable(fixed + a * per_gain)

    scale = inertia * corner
    gains = scale * np.logspace(math.log10(span[0]), math.log10(span[1]), points)
    flags = all_roots_stable(fixed + gains[:, None] * per_gain)
    if not flags.any():
        raise SolverError(
            f"no stabilising gain for I = {inertia}, w0 = {corner}, g = {damping}, "
            f"roll-off = {rolloff}"
        )
    idx = np.flatnonzero(flags)
    if np.any(np.diff(idx) != 1):
        raise SolverError("the stable gains do not form one interval")

    def edge(lo, hi):
        # lo and hi differ in stability; bisect in log A
        want = stable(lo)
        for _ in range(40):
            mid = math.sqrt(lo * hi)
            if stable(mid) == want:
                lo = mid
            else:
                hi = mid
        return math.sqrt(lo * hi)

    first, last = idx[0], idx[-1]
    low = edge(gains[first - 1], gains[first]) if first > 0 else 0.0
    high = edge(gains[last + 1], gains[last]) if last < points - 1 else math.inf
    return low, high


def lower_gain_bound(inertia: float, corner: float, damping: float) -> float:
    """A > I w0 / g (Eq F-7), the Hurwitz condition of the cubic Eq F-6."""
    return inertia * corner / damping


def modal_gain_bound(mode: tuple[float, float, float]) -> float:
    """A < I_i g_i w_i (Eq F-11): the loop-gain peak A/(I_i g_i w_i) of Eq F-10 below one."""
    modal_mass, frequency, modal_damping = mode
    return modal_mass * modal_damping * frequency


def loop_gain_peak(
    inertia: float, gain: float, corner: float, damping: float, mode: tuple[float, float, float]
) -> tuple[float, float]:
    """(|F Z| at p = i w_i exactly, Eq F-10's A/(I_i g_i w_i)) for the feedback of Eq F-4."""
    modal_mass, frequency, modal_damping = mode
    p = 1j * frequency
    feedback = gain * (p * p + corner * damping * p + corner**2) / p
    impedance = 1 / (inertia * p * p) + 1 / (
        modal_mass * (p * p + modal_damping * frequency * p + frequency**2)
    )
    return float(abs(feedback * impedance)), gain / modal_gain_bound(mode)


def upper_gain_bound(inertia: float, rolloff: tuple[float, float]) -> float:
    """A < I (w1 + w2) (Eq F-15), valid for w0^2 << w1 w2."""
    return inertia * (rolloff[0] + rolloff[1])


def peak_error(inertia: float, gain: float, corner: float, damping: float) -> tuple[float, float]:
    """(|error|/M at p = i w0 exactly, the approximation 1/(A w0 g)) for Eq F-4 feedback."""
    p = 1j * corner
    exact = abs(p / np.polyval(characteristic_polynomial(inertia, gain, corner, damping), p))
    return float(exact), 1.0 / (gain * corner * damping)


def simple_forms_unstable(inertia: float, gain: float, zero: float) -> tuple[bool, bool]:
    """Stability of F = A/p and F = A (p + p0)/p (Eq F-3): both should be unstable."""
    integral = np.polyadd(np.polymul([inertia, 0, 0], [1.0, 0.0]), [gain])
    lead = np.polyadd(np.polymul([inertia, 0, 0], [1.0, 0.0]), gain * np.array([1.0, zero]))
    return is_stable(integral), is_stable(lead)
