"""How the pointing stage's Chapter 4 study is shown: the macros the section quotes and the
scored rows and ledger entries, handed to the recorder.

The words are the paper's: the ledger's in ``paper/ledger/pointing_control.yaml``, the scored
rows' notes in ``paper/notes/pointing_control.yaml``.
"""

from __future__ import annotations

from collections.abc import Mapping

from pipeline.latex import number_tex
from pipeline.record import Recorder
from studies.pointing_control import ControlResults

LEDGER_IDS = ("pointing-eq12", "pointing-eq19", "pointing-eq32")
# the entry of the chapter's rule that two of these rows name (the C_m of App. B)
LEDGER_ELSEWHERE = ("pointing-cm",)


def macros(results: ControlResults) -> dict[str, str]:
    """The values the section quotes (macros ``\\Pointing...``)."""
    values, config = results.values, results.inputs.block
    return {
        "AltitudeExact": f"{values['altitude_exact_km']:.0f}",
        "AltitudeStated": f"{values['altitude_stated_km']:.0f}",
        "AltitudeTenfold": f"{values['altitude_tenfold_km']:.0f}",
        "ExpellantFactor": f"{config['expellant_factor_1']:g}",
        "AreaExact": f"{values['area_ratio_exact']:.4f}",
        "PropellantMass": f"{values['expelled_mass_kg_per_m2']:.4f}",
        "Yaw": f"{values['yaw_rad']:.2f}",
        "Field": number_tex(f"{values['field_t']:.2e}"),
        "FieldEquator": number_tex(f"{values['field_equator_t']:.2e}"),
        "PrintedGravity": results.inputs.printed.get("eq19_gravity", "--"),
        "MagneticAltitude": f"{config['magnetic_altitude_km']:g}",
        "MissionYears": f"{config['mission_years']:g}",
        "SpecificImpulse": f"{config['specific_impulse_s']:g}",
        "Gravity": f"{config['standard_gravity_m_per_s2']:g}",
    }


def record(
    recorder: Recorder,
    results: ControlResults,
    notes: Mapping[str, str],
    ledger: Mapping[str, Mapping[str, str]],
) -> None:
    """The scored rows (with their notes) and the ledger entries, in the order computed."""
    recorder.scored_rows(results.scored, notes)
    recorder.findings(ledger, LEDGER_IDS)
