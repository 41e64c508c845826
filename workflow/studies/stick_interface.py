"""stick_design.json, the sized antenna stick handed downstream (CONTRIBUTING.md, "Interfaces"),
as a plain record of SI floats.

The reproduction's sizing stage and the design's structure analysis
(:mod:`studies.design_structure`) build it with the same functions, so downstream code reads
either without knowing which produced it. No file I/O.
"""

from __future__ import annotations

from typing import Any

from lss import sizing as sizing_lib


def design_stick_basis(
    design: Any, frequency_hz: float, imperfection: float, speed_of_light_m_per_s: float
) -> sizing_lib.StickBasis:
    """The Chapter-2 sizing basis of a design (its ``material``, ``stick``, ``antenna`` and
    ``geometry`` sections) at a frequency and an imperfection, in exact arithmetic: E/rho as the
    material gives it (unrounded), R = spacing / sqrt(3), the allowed error a fraction of the
    wavelength c / f. The design part sizes its stick with it, the trade every grid point."""
    material, stick, antenna = design.material, design.stick, design.antenna
    return sizing_lib.StickBasis(
        specific_stiffness_m2_per_s2=sizing_lib.specific_stiffness(
            material.youngs_modulus_pa, material.density_kg_per_m3
        ),
        density_kg_per_m3=material.density_kg_per_m3,
        wall_thickness_m=material.wall_thickness_m,
        stick_length_m=design.geometry.stick_length_m,
        element_mass_per_length_kg_per_m=antenna.element_mass_per_length_kg_per_m,
        radius_m=design.geometry.radius_m,
        allowed_error_m=sizing_lib.allowed_displacement_error(
            speed_of_light_m_per_s, frequency_hz, antenna.accuracy_wavelength_fraction_1
        ),
        load_margin=stick.load_margin_1,
        buckling_safety_factor=stick.buckling_safety_factor_1,
        error_coefficient=stick.error_coefficient_1,
        imperfection=imperfection,
        imperfection_law=stick.imperfection_law,
    )


def tube_record(tube: sizing_lib.TubeDesign) -> dict[str, float]:
    """The ``tube`` entry of stick_design.json."""
    return {
        "H_m": tube.H_m,
        "t_m": tube.t_m,
        "mass_kg": tube.mass_kg,
        "A_m2": tube.A_m2,
        "I_m4": tube.I_m4,
        "mass_ratio": tube.mass_ratio,
    }


def truss_record(truss: sizing_lib.TrussDesign) -> dict[str, float]:
    """The ``truss`` entry of stick_design.json."""
    return {
        "H_m": truss.H_m,
        "bays": truss.bays,
        "phi_deg": truss.phi_deg,
        "D_longeron_m": truss.D_longeron_m,
        "D_diagonal_m": truss.D_diagonal_m,
        "t_m": truss.t_m,
        "mass_kg": truss.mass_kg,
        "A_m2": truss.A_m2,
        "I_m4": truss.I_m4,
        "mass_ratio": truss.mass_ratio,
    }


def stick_design_record(
    *,
    basis: sizing_lib.StickBasis,
    spin_rate_rad_s: float,
    spin_rate_rev_per_hr: float,
    segment_length_m: float,
    youngs_modulus_pa: float,
    mass_ratio_mode: str,
    truss_load_model: str,
    joint_mass_fraction: float,
    tube: sizing_lib.TubeDesign | None,
    truss: sizing_lib.TrussDesign | None,
    construction: str,
    mass_includes_elements: bool,
) -> dict[str, Any]:
    """stick_design.json: both constructions at the design point and the one carried on.

    ``stick_mass_kg`` is one stick's mass as the downstream stages use it (the thesis's m_s:
    the structure, plus the antenna elements when ``mass_includes_elements``). A construction
    that cannot be built at this point (``None``) is written as null; the carried one must exist.
    """
    chosen = {"tube": tube, "truss": truss}[construction]
    if chosen is None:
        raise ValueError(f"the carried construction {construction!r} has no design")
    element_mass = basis.element_mass_kg
    return {
        "spin_rate_rad_s": spin_rate_rad_s,
        "spin_rate_rev_per_hr": spin_rate_rev_per_hr,
        "segment_length_m": segment_length_m,
        "segments": basis.stick_length_m / segment_length_m,
        "stick_length_m": basis.stick_length_m,
        "radius_m": basis.radius_m,
        "element_mass_per_length_kg_per_m": basis.element_mass_per_length_kg_per_m,
        "element_mass_kg": element_mass,
        "youngs_modulus_pa": youngs_modulus_pa,
        "density_kg_per_m3": basis.density_kg_per_m3,
        "specific_stiffness_m2_per_s2": basis.specific_stiffness_m2_per_s2,
        "mass_ratio_mode": mass_ratio_mode,
        "truss_load_model": truss_load_model,
        "joint_mass_fraction": joint_mass_fraction,
        "tube": None if tube is None else tube_record(tube),
        "truss": None if truss is None else truss_record(truss),
        "design": construction,
        "stick_structure_mass_kg": chosen.mass_kg,
        "stick_mass_includes_elements": mass_includes_elements,
        "stick_mass_kg": chosen.mass_kg + (element_mass if mass_includes_elements else 0.0),
    }
