"""Meteoroid hits and fractures of long thin rods (seed 003, Chapter 4), and the micrometeoroid
pointing error of a reflector (seed 003, Chapter 1, Appendix C).

Conventions follow the source's flux model, which is written in mixed units: meteoroid mass in
grams, penetration depth and rod diameter in centimetres, velocity in km/s inside the penetration
law. Everything else is SI. The conversions sit in :class:`Environment`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import integrate, special

from lss.errors import SolverError

# ---------------------------------------------------------------------------------------------
# Velocity statistics (Eqs 1-9): isotropic Gaussian components with rms speed U.


def speed_density(speed, rms_speed):
    """Probability density of the speed |v| when each component is Gaussian with variance U^2/3."""
    speed = np.asarray(speed, dtype=float)
    scale = 3.0 / (2.0 * rms_speed**2)
    return 4.0 * np.pi * speed**2 * (scale / np.pi) ** 1.5 * np.exp(-scale * speed**2)


def rms_from_average_speed(average_speed):
    """U from the mean speed, Eq 9: V_ave = sqrt(8 / (3 pi)) U."""
    return average_speed / math.sqrt(8.0 / (3.0 * math.pi))


# Quadrature tolerances: the closed forms of Eqs 4, 7 and 9 are scored to eight decimals.
_QUAD_EPSREL = 1e-12


def average_speed_numeric(rms_speed):
    """Mean speed by quadrature over the speed density (checks Eq 9)."""
    value, _ = integrate.quad(
        lambda v: v * speed_density(v, rms_speed),
        0,
        12 * rms_speed,
        epsabs=0.0,
        epsrel=_QUAD_EPSREL,
    )
    return value


def one_sided_flux_factor_numeric(rms_speed):
    """Flux through a unit area from one side per unit number density, Eq 3, by quadrature.

    Eq 4 says this is U / sqrt(6 pi).
    """
    scale = 3.0 / (2.0 * rms_speed**2)
    norm = (scale / np.pi) ** 1.5

    def integrand(theta, speed):
        # azimuth integral gives 2 pi; V cos(theta) is the normal velocity
        return (
            2
            * np.pi
            * speed
            * np.cos(theta)
            * np.sin(theta)
            * speed**2
            * norm
            * np.exp(-scale * speed**2)
        )

    value, _ = integrate.dblquad(
        integrand, 0, 12 * rms_speed, 0, np.pi / 2, epsabs=0.0, epsrel=_QUAD_EPSREL
    )
    return value


def cylinder_hit_factor_numeric(rms_speed):
    """Hits per unit time on a cylinder of unit diameter and length per unit number density, Eq 7.

    Eq 7 says this is pi U / sqrt(6 pi): the projected width d sin(theta) swept at speed V.
    """
    scale = 3.0 / (2.0 * rms_speed**2)
    norm = (scale / np.pi) ** 1.5

    def integrand(theta, speed):
        return 2 * np.pi * speed * np.sin(theta) ** 2 * speed**2 * norm * np.exp(-scale * speed**2)

    value, _ = integrate.dblquad(
        integrand, 0, 12 * rms_speed, 0, np.pi, epsabs=0.0, epsrel=_QUAD_EPSREL
    )
    return value


# ---------------------------------------------------------------------------------------------
# Intermediate values carried at a printed number of significant digits


def significant(value: float, digits: int | None) -> float:
    """``value`` rounded to ``digits`` significant digits; ``None`` keeps it unrounded.

    A hand calculation that prints an intermediate at a few digits and goes on with the printed
    number is redone by passing each intermediate through this function.
    """
    if digits is None:
        return float(value)
    if digits < 1:
        raise ValueError(f"significant digits must be at least 1, got {digits}")
    return float(f"{float(value):.{digits - 1}e}")


def _carrier(names, carried_digits):
    digits = dict(carried_digits or {})
    unknown = sorted(set(digits) - set(names))
    if unknown:
        raise ValueError(f"no intermediate named {unknown}; known: {sorted(names)}")
    return lambda name, value: significant(value, digits.get(name))


# ---------------------------------------------------------------------------------------------
# Environment and penetration (Eqs 5, 6, 10, 13)


def number_density_constant(flux_coefficient: float, eta: float, rms_speed_m_s: float) -> float:
    """K of N(m) = K m^-gamma (per m^3, m in grams), from Eq 5: N = sqrt(6 pi) Phi / U."""
    return flux_coefficient * eta * math.sqrt(6 * math.pi) / rms_speed_m_s


@dataclass(frozen=True)
class Environment:
    """Meteoroid environment and penetration law.

    flux_coefficient: Phi(m) = flux_coefficient * eta * m^-gamma, per m^2 per s, m in grams.
    penetration_k: k_inf in P = k m^a rho^(1/6) V^(2/3) (P cm, m g, rho g/cm^3, V km/s).
    """

    flux_coefficient: float
    gamma: float
    eta: float
    average_speed_m_s: float
    penetration_k: float
    mass_exponent: float
    density_exponent: float
    velocity_exponent: float
    density_g_cm3: float

    @property
    def rms_speed_m_s(self) -> float:
        return rms_from_average_speed(self.average_speed_m_s)

    @property
    def number_density_constant(self) -> float:
        """K of N(m) = K m^-gamma (per m^3, m in grams), from Eq 5: N = sqrt(6 pi) Phi / U."""
        return number_density_constant(self.flux_coefficient, self.eta, self.rms_speed_m_s)

    def penetration_cm(self, mass_g, speed_m_s):
        speed_km_s = np.asarray(speed_m_s) / 1000.0
        return (
            self.penetration_k
            * np.asarray(mass_g) ** self.mass_exponent
            * self.density_g_cm3**self.density_exponent
            * speed_km_s**self.velocity_exponent
        )

    def critical_mass_g(self, diameter_cm, speed_m_s):
        """m*(V), Eq 13: the mass whose penetration depth equals the rod radius."""
        speed_km_s = np.asarray(speed_m_s) / 1000.0
        reach = self.penetration_k * self.density_g_cm3**self.density_exponent
        reach = reach * speed_km_s**self.velocity_exponent
        return (np.asarray(diameter_cm) / (2.0 * reach)) ** (1.0 / self.mass_exponent)

    def critical_mass_law(self, speed_m_s: float | None = None):
        """(coefficient, exponent) of m*(V) = c d^e with d in cm, the form the source prints.

        At the rms speed U unless ``speed_m_s`` is given.
        """
        speed = self.rms_speed_m_s if speed_m_s is None else speed_m_s
        coefficient = float(self.critical_mass_g(1.0, speed))
        return coefficient, 1.0 / self.mass_exponent


def swept_area_ratio(gamma, mass_exponent, velocity_exponent=2.0 / 3.0):
    """N_f / N_f0 of Eq 17: swept-area fractures over the simple estimate at m*(U).

    Written for a general velocity exponent b (the source has b = 2/3, whence its 1.056 = 3a).
    """
    if gamma <= mass_exponent:
        raise SolverError(
            f"fracture integral diverges: flux exponent gamma={gamma} must exceed the penetration "
            f"mass exponent a={mass_exponent}"
        )
    q = gamma * velocity_exponent / (2.0 * mass_exponent)  # V-power exponent / 2
    return (2.0 / 3.0) ** q * special.gamma(2.0 + q) / (gamma / mass_exponent - 1.0)


def simple_fracture_rate(env: Environment, diameter_m, length_m=1.0):
    """N_f0 of Eq 16: every meteoroid heavier than m*(U) that hits the rod breaks it (per s)."""
    diameter_cm = np.asarray(diameter_m) * 100.0
    critical = env.critical_mass_g(diameter_cm, env.rms_speed_m_s)
    number = env.number_density_constant * critical ** (-env.gamma)
    return math.sqrt(math.pi / 6.0) * np.asarray(diameter_m) * length_m * env.rms_speed_m_s * number


def fracture_rate(env: Environment, diameter_m, length_m=1.0):
    """Fractures per second of a rod by the swept-area criterion (Eqs 11-17), closed form."""
    ratio = swept_area_ratio(env.gamma, env.mass_exponent, env.velocity_exponent)
    return ratio * simple_fracture_rate(env, diameter_m, length_m)


def fracture_rate_numeric(env: Environment, diameter_m, length_m=1.0):
    """Fractures per second by direct quadrature of Eq 11 over speed and mass.

    The mass integral of (2 P - d) n(m) above m*(V) is done in closed form only for its
    power-law antiderivative check; here both integrals are numerical, in log-mass.
    """
    diameter_cm = diameter_m * 100.0
    u = env.rms_speed_m_s
    k = env.number_density_constant

    def mass_integral(speed):
        m_star = float(env.critical_mass_g(diameter_cm, speed))

        def integrand(log_ratio):
            mass = m_star * math.exp(log_ratio)
            depth = float(env.penetration_cm(mass, speed))
            density = env.gamma * k * mass ** (-env.gamma - 1.0)
            # (2 P - d) in metres times n(m) dm, dm = m d(log m)
            return (2.0 * depth - diameter_cm) / 100.0 * density * mass

        value, _ = integrate.quad(
            integrand, 0.0, 60.0 / max(env.gamma - env.mass_exponent, 1e-3), epsrel=1e-10
        )
        return value

    def speed_integrand(speed):
        # pi^2 V^3 f(V) l in Eq 11 equals (pi/4) V * speed_density(V) * l
        return np.pi / 4.0 * speed * speed_density(speed, u) * mass_integral(speed)

    value, error = integrate.quad(speed_integrand, 1e-6 * u, 8.0 * u, limit=200)
    if not math.isfinite(value) or abs(error) > 1e-2 * abs(value):
        raise SolverError(
            f"fracture-rate quadrature did not converge for d={diameter_m} m (value {value}, "
            f"error estimate {error})"
        )
    return value * length_m


def fracture_rate_law(env: Environment, seconds_per_year: float):
    """(coefficient per m per s, coefficient per m per year, exponent) with d in cm."""
    per_second = float(fracture_rate(env, 0.01))  # d = 1 cm, so the coefficient is the rate
    exponent = 1.0 - env.gamma / env.mass_exponent
    return per_second, per_second * seconds_per_year, exponent


def rate_law_from_factors(
    ratio: float,
    rms_speed_m_s: float,
    density_constant: float,
    critical_mass_coefficient_g: float,
    critical_mass_exponent: float,
    gamma: float,
) -> tuple[float, float]:
    """(coefficient per m per s, exponent) of N_f = c d^e, d in cm, from the factors of Eq 16.

    N_f = ratio sqrt(pi/6) d U K m*(U)^-gamma per metre of rod (Eqs 16, 17) with the critical
    mass written as m*(U) = c_m d^e_m (d in cm, m* in grams); the diameter factor d is in
    metres, d_cm / 100. With the exact factors this is :func:`fracture_rate_law`; with the
    factors rounded as a hand calculation prints them it is that calculation's law.
    """
    coefficient = (
        ratio
        * math.sqrt(math.pi / 6.0)
        / 100.0
        * rms_speed_m_s
        * density_constant
        * critical_mass_coefficient_g ** (-gamma)
    )
    return coefficient, 1.0 - critical_mass_exponent * gamma


RATE_LAW_STEPS = (
    "rms_speed_m_s",
    "number_density_constant",
    "swept_area_ratio",
    "critical_mass_coefficient_g",
    "critical_mass_exponent",
)


def rate_law_chain(env: Environment, carried_digits=None) -> dict[str, float]:
    """The fracture-rate law worked out step by step (Eqs 9, 5, 17, 13, 16).

    ``carried_digits`` maps a step of :data:`RATE_LAW_STEPS` to the significant digits at
    which the calculation carries it into the later steps. Each returned value is what its step
    computes from the carried earlier values (before its own rounding); without rounding the
    law is :func:`fracture_rate_law`'s.
    """
    carry = _carrier(RATE_LAW_STEPS, carried_digits)
    speed = env.rms_speed_m_s
    u = carry("rms_speed_m_s", speed)
    k = number_density_constant(env.flux_coefficient, env.eta, u)
    ratio = swept_area_ratio(env.gamma, env.mass_exponent, env.velocity_exponent)
    coefficient_g, exponent_d = env.critical_mass_law(u)
    law = rate_law_from_factors(
        carry("swept_area_ratio", ratio),
        u,
        carry("number_density_constant", k),
        carry("critical_mass_coefficient_g", coefficient_g),
        carry("critical_mass_exponent", exponent_d),
        env.gamma,
    )
    return {
        "rms_speed_m_s": speed,
        "number_density_constant": k,
        "swept_area_ratio": ratio,
        "critical_mass_coefficient_g": coefficient_g,
        "critical_mass_exponent": exponent_d,
        "rate_coefficient_per_m_s": law[0],
        "rate_exponent": law[1],
    }


def power_law_fractures(
    coefficient_per_m_s: float,
    exponent: float,
    diameter_m,
    length_m,
    duration_s,
    diameter_unit_m: float,
):
    """Expected fractures of a rod from a law N_f = c (d / d_unit)^e per metre per second.

    Evaluates a fracture-rate law given as data (a coefficient, an exponent and the unit of d
    the law is written in) for rods of the given diameter and length over ``duration_s``.
    """
    diameter = np.asarray(diameter_m, dtype=float) / diameter_unit_m
    return coefficient_per_m_s * diameter**exponent * np.asarray(length_m) * np.asarray(duration_s)


def fracture_probability(expected_fractures):
    """Probability of at least one fracture for a Poisson count with the given mean."""
    return -np.expm1(-np.asarray(expected_fractures, dtype=float))


# ---------------------------------------------------------------------------------------------
# Chapter 1, Appendix C: pointing error of a reflector from micrometeoroid impacts


@dataclass(frozen=True)
class ReflectorImpact:
    particle_density: float  # kg/m^3
    sheet_density: float  # kg/m^3
    areal_mass: float  # m', kg/m^2
    diameter: float  # D, m
    particle_speed: float  # m/s
    inertia_shape_factor: float  # C_i of Eq C-6
    penetrating_flux: float  # particles per m^2 per s heavier than the just-penetrating mass
    control_frequency: float  # omega_c, rad/s
    life: float  # s
    particle_to_sheet: float  # d_p / t_s, Eq C-1
    small_particle_factor: float  # Eq C-16: smaller particles double H


REFLECTOR_STEPS = (
    "sheet_thickness_m",
    "particle_diameter_m",
    "particle_mass_kg",
    "particle_momentum_ns",
    "inertia_kg_m2",
    "single_impact_error_times_omega",
    "impact_rate_per_s",
    "impacts_in_life",
    "life_amplification",
    "undamped_error_times_omega",
    "damped_impacts",
    "damped_error_coefficient",
)


def reflector_pointing(p: ReflectorImpact, carried_digits=None) -> dict[str, float]:
    """Every intermediate of Appendix C, computed from the inputs (Eqs C-1 to C-22).

    ``carried_digits`` maps a step of :data:`REFLECTOR_STEPS` to the significant digits at
    which the calculation carries it into the later steps (as a hand calculation that goes on
    with its printed numbers). Each returned value is what its step computes from the carried
    earlier values, before its own rounding; ``undamped_error_rad`` and
    ``minutes_between_impacts`` follow from the carried values. Without rounding every value is
    the exact chain's.
    """
    carry = _carrier(REFLECTOR_STEPS, carried_digits)
    sheet = p.areal_mass / p.sheet_density
    particle_d = p.particle_to_sheet * carry("sheet_thickness_m", sheet)
    particle_m = math.pi / 6.0 * p.particle_density * carry("particle_diameter_m", particle_d) ** 3
    momentum = carry("particle_mass_kg", particle_m) * p.particle_speed
    inertia = p.inertia_shape_factor * math.pi / 4.0 * p.areal_mass * p.diameter**4
    arm = p.diameter / (2.0 * math.sqrt(2.0))
    # theta^(1) * omega_c, Eq C-7/C-8
    single = arm * carry("particle_momentum_ns", momentum) / carry("inertia_kg_m2", inertia)
    single_c = carry("single_impact_error_times_omega", single)
    rate = math.pi / 4.0 * p.diameter**2 * p.penetrating_flux
    rate_c = carry("impact_rate_per_s", rate)
    impacts_life = rate_c * p.life
    amplification = p.small_particle_factor * math.sqrt(carry("impacts_in_life", impacts_life))
    undamped = carry("life_amplification", amplification) * single_c
    # Damped: N_p counts the impacts within one time constant 2 / (omega_c g), Eq C-19;
    # damped_impacts is N_p g (Eq C-20)
    damped_impacts = rate_c * 2.0 / p.control_frequency
    damped_coefficient = (
        p.small_particle_factor
        * math.sqrt(carry("damped_impacts", damped_impacts))
        * single_c
        / p.control_frequency
    )
    return {
        "sheet_thickness_m": sheet,
        "particle_diameter_m": particle_d,
        "particle_mass_kg": particle_m,
        "particle_momentum_ns": momentum,
        "inertia_kg_m2": inertia,
        "single_impact_error_times_omega": single,
        "impact_rate_per_s": rate,
        "minutes_between_impacts": 1.0 / rate_c / 60.0,
        "impacts_in_life": impacts_life,
        "life_amplification": amplification,
        "undamped_error_times_omega": undamped,
        "undamped_error_rad": carry("undamped_error_times_omega", undamped) / p.control_frequency,
        "damped_impacts": damped_impacts,
        "damped_error_coefficient": damped_coefficient,  # theta_max = this / sqrt(g)
    }


def damping_for_error(damped_coefficient: float, allowed_error: float) -> float:
    """g that holds the damped error to ``allowed_error`` (Eq C-22): g = (coefficient/error)^2."""
    return (damped_coefficient / allowed_error) ** 2


def reflector_damping(p: ReflectorImpact, allowed_error: float, carried_digits=None) -> float:
    """Eq C-22 at the end of :func:`reflector_pointing`'s chain, from the carried coefficient."""
    chain = reflector_pointing(p, carried_digits)
    carry = _carrier(REFLECTOR_STEPS, carried_digits)
    coefficient = carry("damped_error_coefficient", chain["damped_error_coefficient"])
    return damping_for_error(coefficient, allowed_error)


# ---------------------------------------------------------------------------------------------
# Application to a designed structure


@dataclass(frozen=True)
class RodSet:
    member_type: str
    role: str
    diameter_m: float
    total_length_m: float


def structure_risk(
    env: Environment,
    rods: list[RodSet],
    life_s: float,
    min_mass_g: float,
    seconds_per_year: float,
):
    """Expected fractures and P(at least one) over ``life_s`` for every set of rods.

    Also flags rods so thin that their critical mass m*(U) lies below the flux model's range.
    """
    rows = []
    for rod in rods:
        rate = float(fracture_rate(env, rod.diameter_m, rod.total_length_m))
        expected = rate * life_s
        critical = float(env.critical_mass_g(rod.diameter_m * 100.0, env.rms_speed_m_s))
        rows.append(
            {
                "member_type": rod.member_type,
                "role": rod.role,
                "diameter_m": rod.diameter_m,
                "total_length_m": rod.total_length_m,
                "critical_mass_g": critical,
                "in_flux_model_range": bool(critical >= min_mass_g),
                "fractures_per_km_year": float(fracture_rate(env, rod.diameter_m, 1000.0))
                * seconds_per_year,
                "expected_fractures": expected,
                "probability": float(fracture_probability(expected)),
            }
        )
    return rows
