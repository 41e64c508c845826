"""The configuration block ``vibration`` typed (config/schema/vibration.yaml): the thesis's
material, element properties and models (seed 000 ch. 5), the tube test, and the numerical
settings of the models, the searches and the structure as designed.

Values are kept as the configuration gives them; :func:`settings_from_block` reads every key
the vibration study uses, and only those.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

BEAM_TYPES = ("stick", "cross", "diagonal")
PROPERTY_TABLES = ("5_2", "5_4")


@dataclass(frozen=True)
class VibrationSettings:
    harmonics: int  # Table 5-1's frequencies per member type
    thesis_cord_mass_kg: float  # the cord of Table 5-1's tension-only column
    # material of the finite-element runs (Tables 5-2 and 5-4)
    youngs_modulus_pa: float
    density_kg_per_m3: float
    poissons_ratio: float
    shear_area_ratio: float
    # sec. 5.2's simply supported test tube
    tube_test_area_m2: float
    tube_test_inertia_m4: float
    tube_test_length_m: float
    tube_test_elements: int
    tube_test_quoted_decimals: int
    # Table ("5_2", "5_4") -> member type -> (area m^2, inertia m^4)
    table_properties: Mapping[str, Mapping[str, tuple[float, float]]]
    # the thesis's models' geometry
    thesis_half_stick_length_m: float
    thesis_circumradius_m: float
    thesis_stick_span_m: float
    model_joints: str  # pinned or rigid
    model_mass: str  # lss.femodal mass kind of the configured (consistent) model
    thesis_single_element_mass: str  # the mass of the thesis's single-element members
    model_theory: str  # euler_bernoulli or timoshenko
    refined_divisions: int  # elements per member that give the printed DOF
    stated_divisions: int  # the text's elements per member
    # Table 5-5's rows and how its prediction column was filled
    table_5_5_modes: tuple[int, ...]
    table_5_5_harmonic_factors: tuple[float, ...]
    table_5_5_harmonic_members: tuple[str, ...]
    table_5_5_predicted_27dof_mode: tuple[int, ...]
    table_5_5_predicted_decimal_shift: tuple[int, ...]
    convergence_divisions: tuple[int, ...]
    structural_share: float  # joints' kinetic-energy share of a structural mode
    harmonic_gap: float  # relative jump that starts a member mode cluster
    solved_modes: int
    mode_shapes: int  # structural modes drawn per model
    # the structure as designed
    designed_divisions: int
    crowding_band: float
    designed_modes: int


def settings_from_block(block: Mapping) -> VibrationSettings:
    """The typed settings of the configuration block ``vibration``."""
    return VibrationSettings(
        harmonics=block["harmonics_1"],
        thesis_cord_mass_kg=block["thesis_cord_mass_kg"],
        youngs_modulus_pa=block["youngs_modulus_pa"],
        density_kg_per_m3=block["density_kg_per_m3"],
        poissons_ratio=block["poissons_ratio_1"],
        shear_area_ratio=block["shear_area_ratio_1"],
        tube_test_area_m2=block["tube_test_area_m2"],
        tube_test_inertia_m4=block["tube_test_inertia_m4"],
        tube_test_length_m=block["tube_test_length_m"],
        tube_test_elements=block["tube_test_elements_1"],
        tube_test_quoted_decimals=block["tube_test_quoted_decimals_1"],
        table_properties={
            table: {
                kind: (
                    block[f"table_{table}_{kind}_area_m2"],
                    block[f"table_{table}_{kind}_inertia_m4"],
                )
                for kind in BEAM_TYPES
            }
            for table in PROPERTY_TABLES
        },
        thesis_half_stick_length_m=block["thesis_half_stick_length_m"],
        thesis_circumradius_m=block["thesis_circumradius_m"],
        thesis_stick_span_m=block["thesis_stick_span_m"],
        model_joints=block["model_joints"],
        model_mass=block["model_mass"],
        thesis_single_element_mass=block["thesis_single_element_mass"],
        model_theory=block["model_theory"],
        refined_divisions=block["refined_divisions_1"],
        stated_divisions=block["stated_divisions_1"],
        table_5_5_modes=tuple(block["table_5_5_modes_1"]),
        table_5_5_harmonic_factors=tuple(block["table_5_5_harmonic_factors_1"]),
        table_5_5_harmonic_members=tuple(block["table_5_5_harmonic_members"]),
        table_5_5_predicted_27dof_mode=tuple(block["table_5_5_predicted_27dof_mode_1"]),
        table_5_5_predicted_decimal_shift=tuple(block["table_5_5_predicted_decimal_shift_1"]),
        convergence_divisions=tuple(block["convergence_divisions_1"]),
        structural_share=block["structural_share_1"],
        harmonic_gap=block["harmonic_gap_1"],
        solved_modes=block["solved_modes_1"],
        mode_shapes=block["mode_shapes_1"],
        designed_divisions=block["designed_divisions_1"],
        crowding_band=block["crowding_band_1"],
        designed_modes=block["designed_modes_1"],
    )
