"""What a design's structure must be to be built, checked without a solve.

:func:`design_problems` lists every violated constraint with the dotted key that breaks it, so
a loader can refuse a design before any job runs; :mod:`studies.design_structure` runs the same
checks before it sizes anything. Light on purpose: the standard library and the sizing's
option names only (no numpy), so a configuration check may import it cheaply.
"""

from __future__ import annotations

import math

from lss import sizing as sizing_lib
from studies.design_inputs import Design, design_from_mapping

CONSTRUCTIONS = ("tube", "truss")
LOAD_CONVENTIONS = ("thesis", "exact")
# stick length / segment length may miss a whole number by this much (a length typed to a
# millimetre on a kilometre stick; the configuration loader's check allows the same)
SEGMENT_COUNT_TOLERANCE_1 = 1e-6

_POSITIVE = (
    "antenna.wave_frequency_hz",
    "antenna.accuracy_wavelength_fraction_1",
    "geometry.stick_length_m",
    "geometry.stick_spacing_m",
    "geometry.segment_length_m",
    "material.youngs_modulus_pa",
    "material.density_kg_per_m3",
    "material.wall_thickness_m",
    "stick.imperfection_1",
    "stick.error_coefficient_1",
    "stick.load_margin_1",
    "stick.buckling_safety_factor_1",
    "spin.spin_rate_rev_per_hr",
    "support_truss.thrust_n",
    "support_truss.thruster_load_factor_1",
    "support_truss.member_imperfection_ratio_1",
    "support_truss.cord_safety_factor_1",
    "support_truss.cord_tensile_strength_pa",
    "support_truss.cord_density_kg_per_m3",
    "support_truss.cord_youngs_modulus_pa",
    "support_truss.cord_diameter_step_m",
)
_NOT_NEGATIVE = (
    "antenna.element_mass_per_length_kg_per_m",
    "stick.joint_mass_fraction_1",
    "support_truss.member_joint_mass_fraction_1",
)
_CHOICES = {
    "stick.construction": CONSTRUCTIONS,
    "stick.imperfection_law": sizing_lib.IMPERFECTION_LAWS,
    "stick.mass_ratio_mode": sizing_lib.MASS_RATIO_MODES,
    "stick.truss_load_model": sizing_lib.LOAD_MODELS,
    "support_truss.load_convention": LOAD_CONVENTIONS,
}
_WHY_POSITIVE = {
    "stick.imperfection_1": "with no imperfection the accuracy asks no stiffness, so no stick "
    "follows from the sizing",
    "stick.error_coefficient_1": "with no error coefficient the accuracy asks no stiffness",
    "spin.spin_rate_rev_per_hr": "without spin there is no centrifugal load, so the sizing has "
    "no solution",
}


def _segment_count(design: Design) -> float:
    return design.geometry.stick_length_m / design.geometry.segment_length_m


def design_problems(design: Design) -> list[str]:
    """Why the structure of ``design`` cannot be built, each message naming the dotted key
    (``design.geometry.segment_length_m`` ...) and the constraint; empty when it can be tried.

    The checks need no solve; :func:`studies.design_structure.analyse_structure` refuses further
    designs that only the sizing reveals (a truss too wide for one bay, a wall thicker than the
    tube it forms)."""
    inputs = design.inputs()
    found = []
    for key in _POSITIVE:
        value = inputs[key]
        if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
            why = _WHY_POSITIVE.get(key, "")
            found.append(
                f"design.{key} = {value!r}: must be a positive number"
                + (f" ({why})" if why else "")
            )
    for key in _NOT_NEGATIVE:
        value = inputs[key]
        if not (isinstance(value, int | float) and math.isfinite(value) and value >= 0):
            found.append(f"design.{key} = {value!r}: must be a number not below zero")
    for key, choices in _CHOICES.items():
        if inputs[key] not in choices:
            found.append(f"design.{key} = {inputs[key]!r}: must be one of {', '.join(choices)}")
    angle = inputs["stick.diagonal_angle_deg"]
    if not (isinstance(angle, int | float) and 0.0 < angle < 90.0):
        found.append(
            f"design.stick.diagonal_angle_deg = {angle!r}: must lie strictly between 0 and 90 deg"
        )
    geometry = design.geometry
    lengths_ok = all(
        isinstance(v, int | float) and math.isfinite(v) and v > 0
        for v in (geometry.stick_length_m, geometry.segment_length_m)
    )
    if lengths_ok:
        count = _segment_count(design)
        whole = round(count)
        if geometry.segment_length_m > geometry.stick_length_m:
            found.append(
                f"design.geometry.segment_length_m = {geometry.segment_length_m!r}: a segment "
                f"must not be longer than the stick (design.geometry.stick_length_m = "
                f"{geometry.stick_length_m!r})"
            )
        elif abs(count - whole) > SEGMENT_COUNT_TOLERANCE_1:
            found.append(
                f"design.geometry.segment_length_m = {geometry.segment_length_m!r}: the stick "
                f"(design.geometry.stick_length_m = {geometry.stick_length_m!r}) must be a whole "
                f"number of segments, not {count:.6g}"
            )
        elif whole % 2:
            found.append(
                f"design.geometry.segment_length_m = {geometry.segment_length_m!r}: the stick "
                f"must be an even number of segments (not {whole}) so that the support truss's "
                "middle level sits on a joint"
            )
    return found


def block_problems(block: dict) -> list[str]:
    """:func:`design_problems` of a ``design`` block that its schema accepts (the loader's
    check, before any job)."""
    return design_problems(design_from_mapping(block))
