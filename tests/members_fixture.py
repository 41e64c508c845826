"""The members stage's two upstream interfaces as small fixtures: stick_design.json with the
thesis's sec. 4.2 stick, design_loads.json built by the loads stage's interface function from
the thesis's printed sec. 4.3.2 worst compressions."""

from __future__ import annotations

import math

from lss.units import rev_per_hr_to_rad_s
from studies import loads_interface
from tests.published import value


def stick_fixture() -> dict:
    """stick_design.json as the sizing stage writes it, with the thesis's sec. 4.2 numbers
    (tube 6.452 m x 0.381 mm, 11,753 kg; truss 15.46 m, 28 bays, 6.943/3.711 cm, 1191 kg),
    0.82 kg/m of antenna elements (sec. 2), m_s = 12,573 kg (sec. 4.4.4), 12 rev/hr, R = 577.35 m.
    """
    t = 0.381e-3
    h, dl, dd, hs = 6.452, 6.943e-2, 3.711e-2, 15.46
    a_l = math.pi * dl * t
    return {
        "spin_rate_rad_s": rev_per_hr_to_rad_s(12.0),
        "segment_length_m": 250.0,
        "stick_length_m": 1000.0,
        "radius_m": 577.35,
        "element_mass_per_length_kg_per_m": 0.82,
        "tube": {
            "H_m": h,
            "t_m": t,
            "mass_kg": 11753.0,
            "A_m2": math.pi * h * t,
            "I_m4": math.pi * h**3 * t / 8,
        },
        "truss": {
            "H_m": hs,
            "bays": 28,
            "phi_deg": 30.0,
            "D_longeron_m": dl,
            "D_diagonal_m": dd,
            "t_m": t,
            "mass_kg": 1191.0,
            "A_m2": 9 * a_l,
            "I_m4": a_l * hs**2 / 2,
        },
        "design": "tube",
        "stick_mass_kg": 12573.0,
    }


# an exact envelope above the thesis's factored worst cases, near the loads stage's (made up
# here: the members stage only costs it)
EXACT_WORST_N = {"stick": -15.3, "cross": -14.8, "diagonal": -24.2}


def loads_fixture(convention: str = "thesis", exact_factor: float = 1.0) -> dict:
    """design_loads.json: the loads stage's record of 3 x the printed worst compressions
    (4.50, 4.44, 5.75 N; seed 000 sec. 4.3.2) and the exact envelope above."""
    thesis_worst = {
        "stick": -value("loads", "S432_stick"),
        "cross": -value("loads", "S432_cross"),
        "diagonal": -value("loads", "S432_diag"),
    }
    return loads_interface.design_loads_record(
        convention=convention,
        thesis_factor=3.0,
        exact_factor=exact_factor,
        thesis_worst_n=thesis_worst,
        exact_worst_n=EXACT_WORST_N,
        spin_rate_rad_s=0.0,
        thrust_n=4.45,
    )
