"""Inputs that several test files build the same way: a hand-written stick basis, the RAE boom."""

from __future__ import annotations

import math

from lss import booms, sizing


def hand_basis(**changes) -> sizing.StickBasis:
    """A stick basis of round numbers, independent of the config; ``changes`` override fields."""
    values = dict(
        specific_stiffness_m2_per_s2=7.0e7,
        density_kg_per_m3=1500.0,
        wall_thickness_m=4.0e-4,
        stick_length_m=1000.0,
        element_mass_per_length_kg_per_m=0.8,
        radius_m=600.0,
        allowed_error_m=5.0e-3,
        load_margin=1.5,
        buckling_safety_factor=1.5,
        error_coefficient=5.0 / 24.0,
        imperfection=0.1,
    )
    values.update(changes)
    return sizing.StickBasis(**values)


# The Radio Astronomy Explorer boom of seed 001 in SI, in the 5900 km orbit of its Figure 23.
RAE_BOOM = booms.Boom(
    length_m=228.6,
    bending_stiffness_n_m2=4.13253,
    mass_per_length_kg_per_m=0.0305,
    diameter_m=0.0127,
    thermal_expansion_per_k=1.8e-5,
)
RAE_ORBIT = booms.Environment(
    orbit_rate_rad_s=4.58482e-4,
    orbit_radius_m=6.378e6 + 5.9e6,
    solar_pressure_pa=4.54862e-6,
    delta_t_max_k=1.11111,
    sun_angle_rad=math.pi / 2,
)
RAE_THETA0 = math.radians(22.5)
