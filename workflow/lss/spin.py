"""Spin-rate selection (seed 000, Chapter 3): the rigid three-cylinder model's inputs per spin
rate (Appendix B), the weekly-precession rule, the budget and the least acceptable spin rate.

Appendix B sizes each stick as a thin-walled round tube whose 2L segments are clamped at both
ends. The variant that reproduces its columns (found by this stage, see the report):

* displacement-error coefficient of the clamped beam with a step imperfection (Eq A.15,
  ``152/125 * Q L^4 / (24 E I)``) in place of the simply-supported ``5/24`` of Eq 2.4;
* imperfection factor ``delta`` (linear) rather than ``delta / (1 + delta)``;
* the element-to-stick mass ratio ``m_r`` taken from a first pass with ``m_r = 0`` (one
  update, not iterated to convergence, as Section 2.4 describes);
* total mass ``3 * (1 + joint allowance) * (tube + antenna elements)``;
* ``I_xx = I_yy = M s^2`` (sticks as thin rods of length 2s at radius R = 2s/sqrt(3)) and
  ``I_zz = M R^2``.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from lss.errors import DesignError, SolverError
from lss.sizing import StickBasis, design_tube


@dataclass(frozen=True)
class RigidModelInputs:
    """The rigid three-cylinder spacecraft of Appendix B at one or more spin rates (SI)."""

    spin_rad_s: np.ndarray
    cylinder_radius_m: np.ndarray
    tube_mass_kg: np.ndarray  # one stick, tube only
    stick_mass_kg: np.ndarray  # one stick, tube + antenna elements
    total_mass_kg: np.ndarray  # three sticks with the joint allowance
    inertia_xx_kg_m2: np.ndarray  # = I_yy
    inertia_zz_kg_m2: np.ndarray


def rigid_model_inputs(
    spin_rad_s, basis: StickBasis, segment_length_m: float, mass_ratio_mode: str, joint_1: float
) -> RigidModelInputs:
    """Appendix B's input columns at each spin rate: cylinder radius, total mass, I_xx = I_yy
    and I_zz of three round-tube sticks sized by :func:`lss.sizing.design_tube` on ``basis``."""
    spin = np.atleast_1d(np.asarray(spin_rad_s, dtype=float))
    tubes = [design_tube(basis, float(w), segment_length_m, mass_ratio_mode) for w in spin]
    diameter = np.array([t.H_m for t in tubes])
    tube = np.array([t.mass_kg for t in tubes])
    stick = tube + basis.element_mass_kg
    total = 3.0 * (1.0 + joint_1) * stick
    inertia_xx, inertia_zz = three_stick_inertia_kg_m2(
        total, 0.5 * basis.stick_length_m, basis.radius_m
    )
    return RigidModelInputs(spin, 0.5 * diameter, tube, stick, total, inertia_xx, inertia_zz)


def three_stick_inertia_kg_m2(total_mass_kg, half_length_m: float, radius_m: float):
    """I_xx (= I_yy) and I_zz of three equal thin sticks of length 2s at radius R, their
    total mass ``total_mass_kg`` (scalar or array) spread evenly along them.

    Each stick contributes m (2s)^2/12 about its own centre; the three centres at radius R
    contribute M R^2 / 2 about a transverse axis and M R^2 about the spin axis.
    """
    inertia_xx = total_mass_kg * (half_length_m**2 / 3.0 + radius_m**2 / 2.0)
    inertia_zz = total_mass_kg * radius_m**2
    return inertia_xx, inertia_zz


def integration_step_s(spin_rad_s, steps_per_spin_period: int):
    """Appendix B's step: the spin period over ``steps_per_spin_period``, cut to whole seconds."""
    period = 2.0 * np.pi / np.asarray(spin_rad_s, dtype=float)
    # a relative 1e-9 guard keeps whole quotients (3600 s / 9 / 40 = 10 s) whole in floating point
    return np.floor(period / steps_per_spin_period * (1.0 + 1e-9))


def precession_budget_deg(requirement_deg: float, other_sources_allowance_1: float, rule: str):
    """Weekly precession allowed to solar pressure and gravity gradient.

    ``divide``: the allowance is 20 % on top of this stage's share, ``share * 1.2 <= 1 deg``
    (gives the thesis's 0.83); ``subtract``: 20 % of the requirement is set aside (0.80).
    """
    if rule == "divide":
        return requirement_deg / (1.0 + other_sources_allowance_1)
    if rule == "subtract":
        return requirement_deg * (1.0 - other_sources_allowance_1)
    raise DesignError(f"unknown budget rule {rule!r} (divide or subtract)")


def weekly_precession_deg(daily_deg, days_per_week: float, rule: str):
    """Extrapolate the 24-hour precession to the attitude-adjustment interval.

    ``linear``: the thesis's rule, precession grows in proportion to time (x 7 for a week);
    ``random_walk``: independent daily increments, growth with the square root of time.
    """
    daily = np.asarray(daily_deg, dtype=float)
    if rule == "linear":
        return daily * days_per_week
    if rule == "random_walk":
        return daily * np.sqrt(days_per_week)
    raise DesignError(f"unknown extrapolation rule {rule!r} (linear or random_walk)")


@dataclass(frozen=True)
class Selection:
    spin_rate_rev_per_hr: float
    index: int
    weekly_precession_deg: float
    budget_deg_per_week: float
    margin_vs_budget_1: float  # (budget - weekly) / budget
    margin_vs_requirement_1: float  # requirement / weekly - 1 (the thesis's "22 %")


def select_spin_rate(
    rates_rev_per_hr, weekly_deg, budget_deg: float, requirement_deg: float
) -> Selection:
    """The least spin rate whose weekly precession does not exceed the budget."""
    rates = np.asarray(rates_rev_per_hr, dtype=float)
    weekly = np.asarray(weekly_deg, dtype=float)
    order = np.argsort(rates, kind="stable")
    for index in order:
        if weekly[index] <= budget_deg:
            return Selection(
                spin_rate_rev_per_hr=float(rates[index]),
                index=int(index),
                weekly_precession_deg=float(weekly[index]),
                budget_deg_per_week=float(budget_deg),
                margin_vs_budget_1=float((budget_deg - weekly[index]) / budget_deg),
                margin_vs_requirement_1=float(requirement_deg / weekly[index] - 1.0),
            )
    raise SolverError(
        f"no spin rate in {rates.min():g}..{rates.max():g} rev/hr meets the precession budget "
        f"{budget_deg:.4g} deg/week; least weekly precession is {weekly.min():.4g} deg"
    )


def selection_map(rates_rev_per_hr, weekly_deg, budgets_deg, uncertainties_1):
    """Selected rate (NaN where none qualifies) over a grid of budgets and relative
    uncertainties: a rate qualifies when ``weekly * (1 + u) <= budget``."""
    rates = np.asarray(rates_rev_per_hr, dtype=float)
    weekly = np.asarray(weekly_deg, dtype=float)
    budgets = np.asarray(budgets_deg, dtype=float)
    unc = np.asarray(uncertainties_1, dtype=float)
    ok = weekly[None, None, :] * (1.0 + unc[None, :, None]) <= budgets[:, None, None]
    candidate = np.where(ok, rates[None, None, :], np.inf)
    least = candidate.min(axis=2)
    return np.where(np.isfinite(least), least, np.nan)


def rod_inertia_kg_m2(mass_kg: float, end_a, end_b) -> np.ndarray:
    """Inertia tensor about the origin of a uniform thin rod from ``end_a`` to ``end_b``."""
    a = np.asarray(end_a, dtype=float)
    b = np.asarray(end_b, dtype=float)
    second = mass_kg * (np.outer(a, a) + 0.5 * (np.outer(a, b) + np.outer(b, a)) + np.outer(b, b))
    second /= 3.0
    return np.trace(second) * np.eye(3) - second


def point_inertia_kg_m2(mass_kg: float, position) -> np.ndarray:
    r = np.asarray(position, dtype=float)
    return mass_kg * (r @ r * np.eye(3) - np.outer(r, r))


def implied_torque_n_m(daily_precession_deg, angular_momentum_n_m_s, day_s: float):
    """The constant torque perpendicular to H that tilts H by the given angle in one day."""
    angle = np.radians(np.asarray(daily_precession_deg, dtype=float))
    return np.tan(angle) * np.asarray(angular_momentum_n_m_s, dtype=float) / day_s


def relative_residuals(reproduced, published):
    reproduced = np.asarray(reproduced, dtype=float)
    published = np.asarray(published, dtype=float)
    return reproduced / published - 1.0


@dataclass(frozen=True)
class MemberGroup:
    """Members of one type: mass of one member and their end points (n, 2, 3), metres."""

    name: str
    mass_each_kg: float
    ends_m: np.ndarray


def triangular_truss_layout(radius_m: float, half_length_m: float, first_azimuth_rad: float):
    """End points of the Figure 4-1 structure: stick segments between hinge levels, cross members
    in the levels z = -s, 0, s (tension-compression) and z = +-s/2 (tension only), and
    diagonals from each stick's z = 0 hinge to the next stick's z = +-s hinges."""
    angles = first_azimuth_rad + 2.0 * np.pi * np.arange(3) / 3.0
    corner = radius_m * np.stack([np.cos(angles), np.sin(angles)], axis=1)

    def point(i, z):
        return np.array([corner[i % 3, 0], corner[i % 3, 1], z])

    s = half_length_m
    sticks = np.array([[point(i, -s), point(i, s)] for i in range(3)])
    levels = {"cross": (-s, 0.0, s), "tension": (-0.5 * s, 0.5 * s)}
    members = {
        kind: np.array([[point(i, z), point(i + 1, z)] for z in zs for i in range(3)])
        for kind, zs in levels.items()
    }
    members["diagonal"] = np.array(
        [[point(i, 0.0), point(i + 1, z)] for z in (-s, s) for i in range(3)]
    )
    hinges = np.array([point(i, z) for i in range(3) for z in (-s, -0.5 * s, 0.0, 0.5 * s, s)])
    return sticks, members, hinges


def structure_inertia_kg_m2(groups: list[MemberGroup], point_masses_kg, points_m) -> np.ndarray:
    """Inertia tensor about the origin of thin uniform rods plus point masses."""
    total = np.zeros((3, 3))
    for group in groups:
        for a, b in group.ends_m:
            total += rod_inertia_kg_m2(group.mass_each_kg, a, b)
    for mass, where in zip(np.broadcast_to(point_masses_kg, len(points_m)), points_m, strict=True):
        total += point_inertia_kg_m2(float(mass), where)
    return total


def spin_stability_ratios(inertia_kg_m2) -> tuple[float, float]:
    """I_zz / I_xx and I_zz / I_yy (spin about z is stable when both exceed 1)."""
    inertia = np.asarray(inertia_kg_m2, dtype=float)
    return float(inertia[2, 2] / inertia[0, 0]), float(inertia[2, 2] / inertia[1, 1])


def designed_structure_inertia(
    members: dict[str, dict], radius_m: float, half_length_m: float, joint_1: float
):
    """Inertia of the Figure 4-1 structure as designed: each member type placed as
    :func:`triangular_truss_layout` places it, one member's mass = mass per length x length
    (the stick's includes its antenna elements), and the joint allowance ``joint_1`` of the
    stick mass as point masses shared among each stick's hinges.

    ``members`` maps a type (stick, cross, diagonal, tension) to ``{"length_m", "count",
    "mass_per_length_kg_per_m"}``. Returns the total inertia tensor and the contribution of
    each type (dict of tensors, including "joints").
    """
    sticks, layout, hinges = triangular_truss_layout(radius_m, half_length_m, 0.0)
    placed = {"stick": sticks, **layout}
    parts: dict[str, np.ndarray] = {}
    for kind, data in members.items():
        if kind not in placed:
            raise DesignError(f"member type {kind!r} has no place in the Figure 4-1 layout")
        ends = placed[kind]
        if int(data["count"]) != len(ends):
            raise DesignError(
                f"{data['count']} {kind} members given, the Figure 4-1 layout has {len(ends)}"
            )
        mass = float(data["mass_per_length_kg_per_m"]) * float(data["length_m"])
        parts[kind] = structure_inertia_kg_m2(
            [MemberGroup(kind, mass, ends)], 0.0, np.zeros((0, 3))
        )
    if "stick" not in members:
        raise DesignError("the structure needs its sticks")
    stick = members["stick"]
    joint_total = joint_1 * 3 * float(stick["mass_per_length_kg_per_m"]) * float(stick["length_m"])
    parts["joints"] = structure_inertia_kg_m2([], joint_total / len(hinges), hinges)
    return sum(parts.values()), parts


# --- reading Appendix B's printed columns ------------------------------------------------------

STEP_ROUNDING_RULES = ("floor", "ceil", "half_up", "half_even")


def rounded_step_s(spin_rad_s, steps_per_spin_period: int, rule: str):
    """The spin period over ``steps_per_spin_period`` made a whole number of seconds by ``rule``:
    ``floor`` (cut, as :func:`integration_step_s`), ``ceil``, ``half_up`` or ``half_even``."""
    period = 2.0 * np.pi / np.asarray(spin_rad_s, dtype=float)
    quotient = period / steps_per_spin_period
    # the same relative guard as integration_step_s: whole quotients stay whole
    if rule == "floor":
        return np.floor(quotient * (1.0 + 1e-9))
    if rule == "ceil":
        return np.ceil(quotient * (1.0 - 1e-9))
    if rule == "half_up":
        return np.floor(quotient + 0.5 + 1e-9 * quotient)
    if rule == "half_even":
        return np.round(quotient)
    raise ValueError(f"unknown step rounding rule {rule!r}; expected one of {STEP_ROUNDING_RULES}")


def step_rounding_search(spin_rad_s, steps_per_spin_period: int, printed_steps_s) -> dict:
    """For each rounding rule, the indices of the rows whose printed step it does not give."""
    printed = np.asarray(printed_steps_s, dtype=float)
    return {
        rule: [
            int(i)
            for i in np.flatnonzero(
                rounded_step_s(spin_rad_s, steps_per_spin_period, rule) != printed
            )
        ]
        for rule in STEP_ROUNDING_RULES
    }


def adjacent_digit_swaps(printed: str) -> list[float]:
    """Every number obtained from ``printed`` by exchanging two neighbouring, different digits
    (the typist's transposition), in order of the position of the swap."""
    text = str(printed).strip()
    digits = [i for i, ch in enumerate(text) if ch.isdigit()]
    swaps = []
    for a, b in itertools.pairwise(digits):
        if text[a] == text[b]:
            continue
        chars = list(text)
        chars[a], chars[b] = chars[b], chars[a]
        swaps.append(float("".join(chars)))
    return swaps


@dataclass(frozen=True)
class ScalingFit:
    """How well ``coefficient * basis`` reproduces a printed column.

    ``coefficient`` is the least-squares fit of log(printed / basis); ``max_abs_rel_err`` the
    largest relative error with it. ``rows_within_rounding`` is the most rows that any single
    coefficient puts within half a unit of the printed last digit, reached at
    ``coefficient_for_most_rows``: no member of the family does better on the printed digits.
    """

    family: str
    coefficient: float
    max_abs_rel_err: float
    rms_rel_err: float
    rows_within_rounding: int
    coefficient_for_most_rows: float


def most_rows_within_rounding(basis, printed, half_unit) -> tuple[int, float]:
    """The largest number of rows i with |c basis_i - printed_i| <= half_unit_i over all c > 0,
    and a c that reaches it (exact: a sweep over the rows' admissible intervals of c)."""
    basis = np.asarray(basis, dtype=float)
    printed = np.asarray(printed, dtype=float)
    half = np.broadcast_to(np.asarray(half_unit, dtype=float), printed.shape)
    if np.any(basis <= 0) or np.any(printed - half <= 0):
        raise ValueError("the basis and the printed values less half a unit must be positive")
    lows = (printed - half) / basis
    highs = (printed + half) / basis
    # closed intervals: at equal positions an opening is counted before a closing
    events = sorted([(lo, 0) for lo in lows] + [(hi, 1) for hi in highs])
    best, best_at, open_now = 0, float(lows[0]), 0
    for position, kind in events:
        open_now += 1 if kind == 0 else -1
        if kind == 0 and open_now > best:
            best, best_at = open_now, float(position)
    return best, best_at


def scaling_search(families: dict, printed, half_unit) -> list[ScalingFit]:
    """Fit each one-parameter family (name -> basis array, the column at coefficient 1) to the
    printed column; see :class:`ScalingFit`."""
    printed = np.asarray(printed, dtype=float)
    fits = []
    for name, basis in families.items():
        basis = np.asarray(basis, dtype=float)
        coefficient = float(np.exp(np.mean(np.log(printed / basis))))
        rel = coefficient * basis / printed - 1.0
        count, at = most_rows_within_rounding(basis, printed, half_unit)
        fits.append(
            ScalingFit(
                name,
                coefficient,
                float(np.max(np.abs(rel))),
                float(np.sqrt(np.mean(rel**2))),
                count,
                at,
            )
        )
    return fits
