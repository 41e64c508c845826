"""The unit edge: exact conversion factors of the units the sources use."""

import math

import pytest

from lss import units


@pytest.mark.parametrize(
    ("value", "unit", "target", "expected"),
    [
        (1.0, "ft", "m", 0.3048),
        (2.0, "inch", "m", 0.0508),
        (1.0, "lb", "kg", 0.45359237),
        (3.0, "lbf", "N", 3 * 4.4482216152605),
        (1.0, "psi", "Pa", 6894.757293168361),
        (1.0, "degree", "radian", math.pi / 180),
        (1.0, "rev_per_hr", "radian / second", 2 * math.pi / 3600),
        (0.0, "ft", "m", 0.0),
        (-4.0, "ft", "m", -1.2192),
    ],
)
def test_to_si_uses_exact_factors(value, unit, target, expected):
    got = units.to_si(value, unit, target)
    assert type(got) is float
    assert got == pytest.approx(expected, rel=1e-12, abs=0.0)


def test_rev_per_hr_to_rad_s_is_linear_with_the_exact_factor():
    assert units.rev_per_hr_to_rad_s(1.0) == pytest.approx(2 * math.pi / 3600, rel=1e-15)
    assert units.rev_per_hr_to_rad_s(3.0) == pytest.approx(3 * 2 * math.pi / 3600, rel=1e-15)
    assert units.rev_per_hr_to_rad_s(0.0) == 0.0
    assert type(units.rev_per_hr_to_rad_s(2.0)) is float


def test_quantity_and_registry_are_shared():
    q = units.Q_(1.0, "rev_per_hr")
    assert q.to("revolution / hour").magnitude == pytest.approx(1.0)
    assert q._REGISTRY is units.ureg


def test_incompatible_units_are_refused():
    with pytest.raises(Exception, match="Cannot convert"):
        units.to_si(1.0, "ft", "kg")


def test_registry_cache_is_used_and_a_truncated_cache_is_discarded(tmp_path, monkeypatch):
    cache = tmp_path / "pint-cache"
    monkeypatch.setenv("LSS_PINT_CACHE", str(cache))
    first = units._registry()
    pickles = sorted(cache.glob("*.pickle"))
    assert pickles, "pint wrote no cache file"
    for path in pickles:  # as a job killed while writing would leave them
        path.write_bytes(path.read_bytes()[:10])
    again = units._registry()
    assert not cache.exists() or not any(p.stat().st_size == 10 for p in cache.glob("*.pickle"))
    for registry in (first, again):
        assert registry.Quantity(1.0, "ft").to("m").magnitude == pytest.approx(0.3048, rel=1e-15)


def test_registry_without_cache_folder_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.delenv("LSS_PINT_CACHE", raising=False)
    monkeypatch.chdir(tmp_path)
    registry = units._registry()
    assert registry.Quantity(1.0, "inch").to("m").magnitude == pytest.approx(0.0254, rel=1e-15)
    assert list(tmp_path.iterdir()) == []


def test_registry_falls_back_when_the_cache_folder_cannot_be_made(tmp_path, monkeypatch):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("LSS_PINT_CACHE", str(blocker / "pint-cache"))
    registry = units._registry()
    assert registry.Quantity(2.0, "ft").to("m").magnitude == pytest.approx(0.6096, rel=1e-15)
    assert blocker.read_text() == "not a folder"


@pytest.fixture
def fresh_factors(monkeypatch):
    """lss.units as a new job finds it: no factor remembered yet."""
    monkeypatch.setattr(units, "_known", {})


SOURCE_PAIRS = [
    ("ft", "m"),
    ("inch", "m"),
    ("km", "m"),
    ("kg/m^3", "g/cm^3"),
    ("delta_degF", "K"),
    ("1/delta_degF", "1/K"),
    ("lbf*ft**2", "N*m**2"),
    ("slug * foot ** 2", "kg * m ** 2"),
    ("revolution / hour", "radian / second"),
    ("standard_gravity", "m/s^2"),
]


@pytest.mark.parametrize(("unit", "target"), SOURCE_PAIRS)
def test_remembered_factors_give_pints_own_bits(fresh_factors, unit, target):
    import random

    rng = random.Random(f"{unit}->{target}")
    values = [rng.uniform(-1e4, 1e4) * 10.0 ** rng.randint(-9, 9) for _ in range(50)] + [0.0, 3]
    direct = [float(units.Q_(v, unit).to(target).magnitude) for v in values]
    assert [units.to_si(v, unit, target) for v in values] == direct
    factor = units.remembered_factors()[f"{unit} -> {target}"]
    assert type(factor) is float and factor == float(units.Q_(1.0, unit).to(target).magnitude)


def test_handed_factors_are_used_without_pint(fresh_factors, monkeypatch):
    units.remember_factors({"lbf/ft -> N/m": 14.593902937206364})

    def no_pint():
        raise AssertionError("pint was needed for a remembered factor")

    monkeypatch.setattr(units, "registry", no_pint)
    assert units.to_si(2.0, "lbf/ft", "N/m") == 2.0 * 14.593902937206364


def test_offset_conversions_are_left_to_pint(fresh_factors):
    assert units.conversion_factor("degC", "K") is None
    assert units.to_si(20.0, "degC", "K") == pytest.approx(293.15, rel=1e-15, abs=0.0)
    assert units.to_si(-40.0, "degC", "degF") == pytest.approx(-40.0, rel=1e-13, abs=0.0)
    assert units.remembered_factors()["degC -> K"] is None


def test_a_wrong_conversion_is_refused_and_not_remembered(fresh_factors):
    with pytest.raises(Exception, match="Cannot convert"):
        units.to_si(1.0, "ft", "kg")
    assert "ft -> kg" not in units.remembered_factors()


@pytest.mark.parametrize(
    "factors", [{"ft": 0.3048}, {"ft -> m": "0.3048"}, {"ft -> m": True}, {"ft -> m": 1}]
)
def test_malformed_factors_are_refused_whole(fresh_factors, factors):
    key = next(iter(factors))
    message = "not a conversion key: 'ft'" if key == "ft" else "conversion factor for 'ft -> m'"
    with pytest.raises(ValueError, match=message):
        units.remember_factors({"inch -> m": 0.0254, **factors})
    assert units.remembered_factors() == {}


def test_an_unknown_module_attribute_is_named():
    with pytest.raises(AttributeError, match=r"module 'lss\.units' has no attribute 'nonesuch'"):
        units.nonesuch  # noqa: B018
