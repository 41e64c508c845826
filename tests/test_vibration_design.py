"""The designed structure's free vibration (studies.vibration_design) at the interfaces of the
shipped build (tests/expected/vibration_design.json, see tests/vibration_design_fixture.py).

Checked: the member fundamentals against the closed forms written out again (a pinned-pinned
beam's f1 = (pi / 2 l^2) sqrt(EI / m'), a string's f1 = (1 / 2 l) sqrt(T / m')) to 1e-12
relative; the finite-element results against what the vibration stage reported, to half a unit
of the written sixth digit plus the frequencies' precision (lss.vibration.FREQUENCY_PRECISION);
the directions of change when the stick stiffens, the spin rate rises or the circumradius grows,
each with what must not move; the settings' keys.
"""

from __future__ import annotations

import copy
import math
from pathlib import Path

import pytest

from lss import members as mem
from lss import vibration as vib
from lss.errors import SolverError
from pipeline import configcheck
from studies import vibration_design as vd
from tests import vibration_design_fixture

# the spin, sizing, loads and members stages chained in-process (tests/test_interfaces.py), for
# the slow check of the fixture
from tests.test_interfaces import built, config  # noqa: F401

ROOT = Path(__file__).resolve().parents[1]
CLOSED_FORM = 1e-12  # the same closed form evaluated two ways: a few ulps
WRITTEN_DIGITS = 6  # pipeline.io.SIGNIFICANT_DIGITS, the digits of the stage's tables
SHORT = {"diagonal": "diagonal", "cross": "cross", "cord": vib.TENSION}


@pytest.fixture(scope="module")
def shipped_config():
    settings, _ = configcheck.build_config(
        ROOT / "config" / "config.yaml", {}, ROOT / "config" / "schema.yaml"
    )
    return settings


@pytest.fixture(scope="module")
def settings(shipped_config):
    return vd.designed_settings(shipped_config)


@pytest.fixture(scope="module")
def fixture():
    return vibration_design_fixture.load()


@pytest.fixture(scope="module")
def shipped(fixture, settings):
    return vd.analyse_designed_structure(fixture["stick_design"], fixture["members"], settings)


def assert_reported(value, written, what):
    """``value`` against the stage's ``written`` number (six significant digits)."""
    written = float(written)
    if written == 0.0:
        assert abs(value) <= vib.FREQUENCY_PRECISION, what
        return
    half_unit = 0.5 * 10.0 ** (math.floor(math.log10(abs(written))) - (WRITTEN_DIGITS - 1))
    allowed = half_unit + vib.FREQUENCY_PRECISION * abs(written)
    assert abs(value - written) <= allowed, f"{what}: {value!r} against written {written!r}"


def crowding_text(mode):
    return ", ".join(f"{h.family} {h.harmonic}" for h in mode.crowded_by) or "--"


# --- settings ------------------------------------------------------------------------------------


def test_the_settings_are_read_from_the_listed_keys_only(shipped_config, settings):
    only = {}
    for dotted in vd.DESIGNED_CONFIG_KEYS:
        block, key = dotted.split(".")
        only.setdefault(block, {})[key] = shipped_config[block][key]
    assert vd.designed_settings(only) == settings
    for dotted in vd.DESIGNED_CONFIG_KEYS:
        block, key = dotted.split(".")
        fewer = {
            b: {k: v for k, v in keys.items() if (b, k) != (block, key)} for b, keys in only.items()
        }
        with pytest.raises(KeyError):
            vd.designed_settings(fewer)
    # the model's geometry is the interfaces', never the thesis's
    assert not [k for k in vd.DESIGNED_CONFIG_KEYS if ".thesis_" in k]
    assert len(set(vd.DESIGNED_CONFIG_KEYS)) == len(vd.DESIGNED_CONFIG_KEYS)


# --- at the shipped interfaces -------------------------------------------------------------------


def test_member_fundamentals_are_the_closed_forms(fixture, shipped):
    records = fixture["members"]["members"]
    span = fixture["stick_design"]["segment_length_m"]

    def pinned_beam_f1(record, length):
        bending = record["E_pa"] * record["I_m4"]
        return math.pi / (2.0 * length**2) * math.sqrt(bending / record["mass_per_length_kg_per_m"])

    cord = records["tension"]
    expected = {
        "stick_f1_hz": pinned_beam_f1(records["stick"], span),
        "cross_f1_hz": pinned_beam_f1(records["cross"], records["cross"]["length_m"]),
        "diagonal_f1_hz": pinned_beam_f1(records["diagonal"], records["diagonal"]["length_m"]),
        "cord_f1_hz": math.sqrt(cord["spin_tension_n"] / cord["mass_per_length_kg_per_m"])
        / (2.0 * cord["length_m"]),
    }
    for field, value in expected.items():
        assert getattr(shipped, field) == pytest.approx(value, rel=CLOSED_FORM), field
    for field in ("stick_f1_hz", "cross_f1_hz", "diagonal_f1_hz"):
        assert_reported(getattr(shipped, field), fixture["reported"]["headline"][field], field)
    assert shipped.stick_span_m == span


def test_the_designed_structure_is_what_the_stage_reported(fixture, settings, shipped):
    reported = fixture["reported"]
    headline = reported["headline"]
    assert shipped.spin_rate_rad_s == fixture["members"]["spin_rate_rad_s"]
    assert_reported(shipped.spin_rate_rad_s, headline["spin_rate_rad_s"], "spin rate")
    assert_reported(
        shipped.first_structural_hz_at_rest,
        headline["designed_first_structural_hz_at_rest"],
        "first structural at rest",
    )
    assert_reported(
        shipped.first_structural_hz_spinning,
        headline["designed_first_structural_hz_spinning"],
        "first structural spinning",
    )
    assert shipped.half_stick_length_m == fixture["stick_design"]["stick_length_m"] / 2
    assert shipped.radius_m == fixture["stick_design"]["radius_m"]

    rows = reported["designed_modes"]
    pairs = list(
        zip(shipped.at_rest.structural_modes, shipped.spinning.structural_modes, strict=False)
    )
    assert len(pairs) == len(rows) > 0
    for row, (rest, spin) in zip(rows, pairs, strict=True):
        assert (rest.number, spin.number) == (int(row["rest_mode"]), int(row["spin_mode"]))
        assert_reported(rest.frequency_hz, row["rest_hz"], f"rest mode {rest.number}")
        assert_reported(spin.frequency_hz, row["spin_hz"], f"spinning mode {spin.number}")
        assert crowding_text(rest) == row["rest_crowded_by"]
        assert crowding_text(spin) == row["spin_crowded_by"]
    # the families crowding the first structural frequency are those its row names
    for families, row_text in (
        (shipped.crowding_at_rest, rows[0]["rest_crowded_by"]),
        (shipped.crowding_spinning, rows[0]["spin_crowded_by"]),
    ):
        named = {part.split()[0] for part in row_text.split(", ") if part != "--"}
        assert set(families) == named
    # structural modes ascend, and every crowding harmonic lies within the band
    for state in (shipped.at_rest, shipped.spinning):
        frequencies = [m.frequency_hz for m in state.structural_modes]
        assert frequencies == sorted(frequencies)
        for mode in state.structural_modes:
            for near in mode.crowded_by:
                assert abs(near.frequency_hz / mode.frequency_hz - 1) <= settings.crowding_band_1

    states = {"at rest": shipped.at_rest, "spinning": shipped.spinning}
    for row in reported["designed_member_modes"]:
        harmonics = states[row["state"]].member_harmonics_hz[row["member"]]
        for h in (1, 2, 3):
            cell = row[f"h{h}_hz"]
            if cell == "":
                assert len(harmonics) < h, (row["member"], row["state"], h)
            else:
                assert_reported(harmonics[h - 1], cell, f"{row['member']} {row['state']} {h}")
    # the cords are slack at rest: no cord harmonics there
    assert shipped.at_rest.member_harmonics_hz[vib.TENSION] == ()

    members = {m.family: m for m in shipped.spin_members}
    for row in reported["spin_members"]:
        member = members[SHORT[row["member"]]]
        assert_reported(member.tension_n, row["tension_n"], f"{row['member']} tension")
        for k in (0, 1):
            assert_reported(member.rest_hz[k], row[f"rest_{k + 1}_hz"], row["member"])
            assert_reported(member.spinning_hz[k], row[f"spin_{k + 1}_hz"], row["member"])


def test_the_held_cord_is_a_chain_of_string_elements(fixture, settings, shipped):
    """The single cord with held ends, at rest: n linear elements of consistent mass under the
    tension T have w^2 = (6 T / m h^2)(1 - cos t)/(2 + cos t), t = pi / n, h = l / n (the
    discrete string), l the plan distance of two sticks' joints from the stick design's
    circumradius; that lies above Eq 5.3's continuous string by about t^2 / 24. Its two
    tabulated frequencies are the two lateral planes of that fundamental."""
    cord = fixture["members"]["members"]["tension"]
    tension, mass = cord["spin_tension_n"], cord["mass_per_length_kg_per_m"]
    length = math.sqrt(3.0) * fixture["stick_design"]["radius_m"]
    n = settings.spin_member_divisions_1
    held = next(m for m in shipped.spin_members if m.family == vib.TENSION)
    assert held.tension_n == tension
    t = math.pi / n
    omega2 = 6 * tension / (mass * (length / n) ** 2) * (1 - math.cos(t)) / (2 + math.cos(t))
    chain_f1 = math.sqrt(omega2) / (2 * math.pi)
    for plane in (0, 1):
        assert held.rest_hz[plane] == pytest.approx(chain_f1, rel=1e-9), plane
    string_f1 = math.sqrt(tension / mass) / (2 * length)
    excess = chain_f1 / string_f1 - 1
    assert excess > 0
    assert excess == pytest.approx(t**2 / 24, rel=0.01)


# --- directions of change ------------------------------------------------------------------------


def test_a_stiffer_stick_raises_the_structural_frequencies(fixture, settings, shipped):
    members = copy.deepcopy(fixture["members"])
    members["members"]["stick"]["I_m4"] *= 2.0
    stiffer = vd.analyse_designed_structure(fixture["stick_design"], members, settings)
    assert stiffer.stick_f1_hz == pytest.approx(math.sqrt(2.0) * shipped.stick_f1_hz, rel=1e-12)
    assert stiffer.first_structural_hz_at_rest > shipped.first_structural_hz_at_rest * 1.05
    assert stiffer.first_structural_hz_spinning > shipped.first_structural_hz_spinning * 1.05
    # the members' own fundamentals do not depend on the stick
    for field in ("cross_f1_hz", "diagonal_f1_hz", "cord_f1_hz"):
        assert getattr(stiffer, field) == getattr(shipped, field), field


def test_spin_tension_stiffens_the_cords(fixture, settings, shipped):
    """Half as fast again: the members' spin tensions follow Eq 4.9 (T proportional to
    Omega^2); the cords' frequencies rise as sqrt(T), the structure at rest does not move."""
    members = copy.deepcopy(fixture["members"])
    rate = members["spin_rate_rad_s"]
    faster_rate = 1.5 * rate
    stick = fixture["stick_design"]
    for family in ("cross", "tension"):
        record = members["members"][family]
        # the level share that Eq 4.9 needs to give the written tension at the written rate
        unit = mem.cross_member_spin_tension_n(
            members["stick_mass_kg"], rate, stick["radius_m"], 1.0
        )
        share = record["spin_tension_n"] / unit
        record["spin_tension_n"] = mem.cross_member_spin_tension_n(
            members["stick_mass_kg"], faster_rate, stick["radius_m"], share
        )
    members["spin_rate_rad_s"] = faster_rate
    faster = vd.analyse_designed_structure(stick, members, settings)
    assert faster.spin_rate_rad_s == faster_rate
    assert faster.cord_f1_hz == pytest.approx(1.5 * shipped.cord_f1_hz, rel=1e-12)
    cords = faster.spinning.member_harmonics_hz[vib.TENSION]
    for fe_hz, shipped_hz in zip(
        cords[:3], shipped.spinning.member_harmonics_hz[vib.TENSION][:3], strict=True
    ):
        assert fe_hz == pytest.approx(1.5 * shipped_hz, rel=1e-3)
    assert (
        faster.spinning.member_harmonics_hz["cross"][0]
        > shipped.spinning.member_harmonics_hz["cross"][0]
    )
    assert faster.first_structural_hz_spinning > shipped.first_structural_hz_spinning
    # negative control: at rest nothing carries the spin tension
    assert faster.at_rest == shipped.at_rest
    assert faster.stick_f1_hz == shipped.stick_f1_hz


def test_the_geometry_is_the_interfaces(fixture, settings, shipped, shipped_config):
    wider = dict(fixture["stick_design"], radius_m=1.1 * fixture["stick_design"]["radius_m"])
    result = vd.analyse_designed_structure(wider, fixture["members"], settings)
    assert result.radius_m == wider["radius_m"]
    assert result.first_structural_hz_at_rest != shipped.first_structural_hz_at_rest
    # negative control: the thesis's geometry keys of the vibration block play no part
    edited = copy.deepcopy(dict(shipped_config))
    edited["vibration"] = dict(edited["vibration"], thesis_circumradius_m=1.0)
    assert vd.designed_settings(edited) == settings


# --- refused -------------------------------------------------------------------------------------


def test_a_structure_at_rest_is_refused(fixture, settings):
    members = copy.deepcopy(fixture["members"])
    members["spin_rate_rad_s"] = 0.0
    with pytest.raises(ValueError, match="spins"):
        vd.analyse_designed_structure(fixture["stick_design"], members, settings)


def test_a_diagonal_spinning_faster_than_it_vibrates_is_named(fixture, settings, shipped):
    """Without tension, a held diagonal whose fundamental (rad/s) lies below the spin rate is
    softened past zero by the centrifugal field of its own mass; the solver says which member."""
    diagonal_rad_s = 2 * math.pi * shipped.spin_members[0].rest_hz[0]
    assert shipped.spin_rate_rad_s < diagonal_rad_s
    records = fixture["members"]["members"]
    with pytest.raises(SolverError, match="designed diagonal member"):
        vd.spinning_members(
            vd.member_sections(records, settings),
            shipped.half_stick_length_m,
            shipped.radius_m,
            records["cross"]["spin_tension_n"],
            records["tension"]["spin_tension_n"],
            1.05 * diagonal_rad_s,
            settings,
        )


# --- the fixture against the chain ---------------------------------------------------------------


def _close(written, computed, path=""):
    if isinstance(written, dict):
        assert set(written) == set(computed), path
        for key in written:
            _close(written[key], computed[key], f"{path}.{key}")
    elif isinstance(written, list):
        assert len(written) == len(computed), path
        for k, (a, b) in enumerate(zip(written, computed, strict=True)):
            _close(a, b, f"{path}[{k}]")
    elif isinstance(written, float):
        # one unit of the tenth written digit (pipeline.io.INTERFACE_DIGITS)
        assert written == pytest.approx(computed, rel=1e-9, abs=0.0), path
    else:
        assert written == computed, path


@pytest.mark.slow
def test_fixture_interfaces_are_the_chains(fixture, request):
    chained = request.getfixturevalue("built")
    _close(fixture["stick_design"], chained.stick, "stick_design")
    _close(fixture["members"], chained.members, "members")
