"""A catalogue of bad inputs. Each is refused before any job runs, by a message that names the
key and the constraint it breaks, and nothing under results/ changes.

The first part checks the schema on each bad value (fast); the second, the build catalogue, holds
every way a configuration can fail to build (code in it, duplicate keys, bounded reading, the
jobs' preconditions, how it reaches Snakemake), each refused by the Snakefile's loading step with
the key or file:line named, within 2 s, and results/ untouched; the slow suite runs each through
Snakemake itself.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import re
import resource
import time

import pytest
import yaml

from pipeline import configcheck
from tests.config_util import assert_rejected_naming
from tests.workflow_util import ROOT, copy_project, snakemake

SCHEMA = configcheck.load_config_schema(ROOT / "config" / "schema.yaml")


def shipped() -> dict:
    with open(ROOT / "config" / "config.yaml", encoding="utf-8") as handle:
        return yaml.safe_load(handle)


def _set(dotted: str, value):
    """A mutation that sets ``dotted`` (a.b.c; list items by index) to ``value``."""

    def mutate(config):
        *parents, last = dotted.split(".")
        node = config
        for part in parents:
            node = node[int(part)] if isinstance(node, list) else node[part]
        assert (int(last) if isinstance(node, list) else last) in (
            range(len(node)) if isinstance(node, list) else node
        ), f"catalogue key {dotted} is not in the shipped config"
        node[int(last) if isinstance(node, list) else last] = value

    return mutate


def _drop(dotted: str):
    def mutate(config):
        *parents, last = dotted.split(".")
        node = config
        for part in parents:
            node = node[part]
        assert last in node, f"catalogue key {dotted} is not in the shipped config"
        del node[last]

    return mutate


def _add(dotted: str, value):
    def mutate(config):
        *parents, last = dotted.split(".")
        node = config
        for part in parents:
            node = node[part]
        node[last] = value

    return mutate


# (case id, mutation, fragments the message must contain: the key, then the constraint)
CATALOGUE = [
    # wrong types
    (
        "length as a list",
        _set("sizing.stick_length_m", [1000.0]),
        ["sizing.stick_length_m", "type"],
    ),
    ("length as a boolean", _set("sizing.stick_length_m", True), ["sizing.stick_length_m", "type"]),
    ("length as null", _set("booms.length_ft", None), ["booms.length_ft", "type"]),
    (
        "integer given a fraction",
        _set("loads.max_simultaneous_thrusters", 2.5),
        ["loads.max_simultaneous_thrusters", "integer"],
    ),
    (
        "epoch given a float",
        _set("report.source_date_epoch", 517968000.5),
        ["report.source_date_epoch", "integer"],
    ),
    ("block given a string", _set("foil", "defaults"), ["foil", "object"]),
    (
        "flag given a string",
        _set("sizing.downstream_mass_includes_elements", "yes"),
        ["sizing.downstream_mass_includes_elements", "boolean"],
    ),
    # strings for numbers
    (
        "number as a string",
        _set("sizing.density_kg_per_m3", "1522"),
        ["sizing.density_kg_per_m3", "type"],
    ),
    ("number with its unit", _set("loads.thrust_n", "10 N"), ["loads.thrust_n", "type"]),
    ("number in words", _set("booms.altitude_km", "six thousand"), ["booms.altitude_km", "type"]),
    # zero and negative lengths and masses
    (
        "zero length",
        _set("sizing.stick_length_m", 0.0),
        ["sizing.stick_length_m", "exclusiveMinimum"],
    ),
    ("negative length", _set("booms.length_ft", -750.0), ["booms.length_ft", "exclusiveMinimum"]),
    (
        "negative thickness",
        _set("foil.foil_thickness_m", -2.54e-5),
        ["foil.foil_thickness_m", "exclusiveMinimum"],
    ),
    (
        "zero density",
        _set("sizing.density_kg_per_m3", 0),
        ["sizing.density_kg_per_m3", "exclusiveMinimum"],
    ),
    (
        "negative mass per length",
        _set("sizing.element_mass_per_length_kg_per_m", -0.82),
        ["sizing.element_mass_per_length_kg_per_m", "minimum"],
    ),
    ("zero thrust", _set("loads.thrust_n", 0.0), ["loads.thrust_n", "exclusiveMinimum"]),
    (
        "negative spin rate",
        _set("loads.table_spin_rate_rad_s", -0.01),
        ["loads.table_spin_rate_rad_s", "minimum"],
    ),
    # angles out of range
    (
        "diagonal angle at 90 deg",
        _set("sizing.diagonal_angle_deg", 90.0),
        ["sizing.diagonal_angle_deg", "exclusiveMaximum"],
    ),
    (
        "negative half angle",
        _set("booms.v_half_angle_deg", -22.5),
        ["booms.v_half_angle_deg", "exclusiveMinimum"],
    ),
    (
        "fold angle past 90 deg",
        _set("foil.figure5_theta0_deg", 120.0),
        ["foil.figure5_theta0_deg", "exclusiveMaximum"],
    ),
    (
        "angle in a list out of range",
        _set("foil.figure2_theta0_deg.1", 95.0),
        ["foil.figure2_theta0_deg.1", "exclusiveMaximum"],
    ),
    (
        "sun angle past a turn",
        _set("booms.cases.b.sun_angle_deg", 400.0),
        ["booms.cases.b.sun_angle_deg", "maximum"],
    ),
    # NaN and infinities (YAML .nan, .inf, -.inf)
    ("NaN", _set("sizing.radius_m", math.nan), ["sizing.radius_m", "finite"]),
    ("+infinity", _set("booms.altitude_km", math.inf), ["booms.altitude_km", "finite"]),
    ("-infinity", _set("loads.circumradius_m", -math.inf), ["loads.circumradius_m", "finite"]),
    (
        "NaN in a list",
        _set("sizing.diagonal_angle_search_deg.0", math.nan),
        ["sizing.diagonal_angle_search_deg.0", "finite"],
    ),
    # unknown and missing keys, enums, list shapes
    (
        "misspelt key",
        _add("sizing.stick_lenght_m", 1000.0),
        ["sizing", "stick_lenght_m", "unknown key"],
    ),
    ("unknown block", _add("sizng", {}), ["sizng", "unknown key"]),
    ("missing key", _drop("sizing.radius_m"), ["sizing", "radius_m", "missing key"]),
    (
        "missing nested key",
        _drop("booms.solver.max_nodes"),
        ["booms.solver", "max_nodes", "missing key"],
    ),
    ("missing block", _drop("loads"), ["loads", "missing key"]),
    (
        "value outside an enum",
        _set("sizing.mass_ratio_mode", "sometimes"),
        ["sizing.mass_ratio_mode", "enum"],
    ),
    (
        "list too short",
        _set("sizing.diagonal_angle_search_deg", [20.0]),
        ["sizing.diagonal_angle_search_deg", "minItems"],
    ),
    (
        "thrust sign not -1, 0, 1",
        _set("loads.point6_thrust_signs", [1, 2, 0]),
        ["loads.point6_thrust_signs.1", "enum"],
    ),
    (
        "node outside the truss",
        _set("loads.thesis_search_nodes", [3, 6, 10]),
        ["loads.thesis_search_nodes.2", "maximum"],
    ),
]


def test_the_catalogue_is_large_and_distinct():
    ids = [case[0] for case in CATALOGUE]
    assert len(ids) >= 20 and len(set(ids)) == len(ids)


@pytest.mark.parametrize(("case", "mutate", "named"), CATALOGUE, ids=[c[0] for c in CATALOGUE])
def test_each_bad_value_is_named_with_its_constraint(case, mutate, named):
    config = copy.deepcopy(shipped())
    mutate(config)
    found, text = assert_rejected_naming(config, SCHEMA, named, case)
    # One problem, one message: the bad key is not buried under unrelated complaints.
    assert all(named[0].split(".")[0] in line for line in found), text


def test_a_config_that_is_not_a_mapping_is_refused():
    for bad in (None, [], "config", 3):
        found = configcheck.problems(bad, SCHEMA)
        assert found and "mapping" in found[0]


def test_validate_raises_with_every_problem_listed(tmp_path):
    config = copy.deepcopy(shipped())
    config["sizing"]["stick_length_m"] = -1.0
    config["booms"]["length_ft"] = "long"
    with pytest.raises(configcheck.ConfigError) as caught:
        configcheck.validate(config, ROOT / "config" / "schema.yaml")
    text = str(caught.value)
    assert "2 problem(s)" in text
    assert "sizing.stick_length_m" in text and "booms.length_ft" in text


# --- the build catalogue: refused before any job, through the Snakefile's own loading step ------
#
# Each case is given as a hostile or careless user would give it: an edit of config/config.yaml,
# an override file (--config override=PATH), or Snakemake's own options. In the fast suite each
# runs through pipeline.configcheck.build_config, the call with which the Snakefile reads and
# checks its configuration before any rule exists (test_the_snakefile_loads_through_build_config
# ties the two); the slow suite runs every case through Snakemake itself.

SHIPPED_TEXT = (ROOT / "config" / "config.yaml").read_text()
MARKER = "yte-ran.marker"
APPENDED_LINE = len(SHIPPED_TEXT.splitlines()) + 1  # first line of text appended to it


def _line_of(prefix: str) -> int:
    """1-based line of the first line of the shipped config that starts with ``prefix``."""
    for number, line in enumerate(SHIPPED_TEXT.splitlines(), start=1):
        if line.startswith(prefix):
            return number
    raise AssertionError(f"no line starts with {prefix!r}")


def _inserted_after(prefix: str, text: str) -> str:
    lines = SHIPPED_TEXT.splitlines(keepends=True)
    at = _line_of(prefix)
    return "".join([*lines[:at], text, *lines[at:]])


def _alias_bomb(levels: int = 9) -> str:
    rows = ['a0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for level in range(1, levels):
        refs = ", ".join([f"*a{level - 1}"] * 10)
        rows.append(f"a{level}: &a{level} [{refs}]")
    return "\n".join(rows) + "\n"


def _yte(marker: str) -> str:
    return (
        "__use_yte__: true\n"
        f'report:\n  source_date_epoch: ?__import__("pathlib").Path("{marker}").touch() or 1\n'
    )


def _grid(spins: int, segments: int, imperfections: int = 1, frequencies: int = 1) -> str:
    """A trade grid of spins x segments x imperfections x frequencies points around the shipped
    design (whose own values, 12 rev/hr, 4 segments and factor 1, are points of these axes)."""

    def values(count, start, step):
        return "[" + ", ".join(repr(start + i * step) for i in range(count)) + "]"

    return (
        f"trade:\n  spin_rates_rev_per_hr: {values(spins, 12.0, 1.0)}\n"
        f"  segment_counts: {values(segments, 4, 1)}\n"
        f"  imperfection_factors_1: {values(imperfections, 1.0, 0.01)}\n"
        f"  frequency_factors_1: {values(frequencies, 1.0, 0.01)}\n"
    )


# (case id, config.yaml text or None for the shipped one, override text or None, Snakemake's own
# configuration (--config entries) or None, fragments that the message must contain)
BUILD_CATALOGUE = [
    # configuration that runs code
    (
        "YTE template in config.yaml",
        SHIPPED_TEXT + _yte(MARKER),
        None,
        None,
        [
            f"config/config.yaml:{APPENDED_LINE}",
            "templating (__use_yte__) is not read",
        ],
    ),
    (
        "YTE template in an override",
        None,
        _yte(MARKER),
        None,
        ["override.yaml:1", "templating (__use_yte__) is not read"],
    ),
    (
        "python tag",
        None,
        'report:\n  source_date_epoch: !!python/object/apply:os.system ["true"]\n',
        None,
        ["override.yaml:2", "YAML tag 'tag:yaml.org,2002:python/object/apply:os.system'"],
    ),
    (
        "standard tag",
        None,
        "report:\n  source_date_epoch: !!int '1'\n",
        None,
        ["override.yaml:2", "YAML tag 'tag:yaml.org,2002:int' is not read"],
    ),
    (
        "local tag on a block",
        None,
        "report: !defaults\n  source_date_epoch: 1\n",
        None,
        ["override.yaml:1", "YAML tag '!defaults'"],
    ),
    # keys that the last one would silently win
    (
        "duplicate key in a block",
        _inserted_after("  radius_m:", "  radius_m: 600.0\n"),
        None,
        None,
        [
            f"config/config.yaml:{_line_of('  radius_m:') + 1}: duplicate key 'radius_m'",
            f"first given at line {_line_of('  radius_m:')}",
        ],
    ),
    (
        "duplicated block",
        SHIPPED_TEXT + "report:\n  source_date_epoch: 1\n",
        None,
        None,
        [
            f"config/config.yaml:{APPENDED_LINE}: duplicate key 'report'",
            f"first given at line {_line_of('report:')}",
        ],
    ),
    (
        "duplicate key in an override",
        None,
        "loads:\n  thrust_n: 4.0\n  thrust_n: 5.0\n",
        None,
        ["override.yaml:3: duplicate key 'thrust_n' (first given at line 2)"],
    ),
    (
        "merge key",
        None,
        "base: &b {thrust_n: 4.0}\nloads:\n  <<: *b\n",
        None,
        ["override.yaml:3: merge key '<<' is not read"],
    ),
    (
        "boolean key (YAML 1.1 'yes')",
        None,
        "report:\n  yes: 1\n",
        None,
        ["override.yaml:2: key True is a bool, not a string"],
    ),
    # work that reading the file itself would cost
    (
        "alias bomb (billion laughs)",
        None,
        _alias_bomb(),
        None,
        ["override.yaml:", "aliases expand the document beyond 50000 nodes"],
    ),
    (
        "recursive alias",
        None,
        "report: &r\n  again: *r\n",
        None,
        ["override.yaml:2: alias *r refers to itself"],
    ),
    (
        "nesting 100 deep",
        None,
        "a: " + "[" * 100 + "]" * 100 + "\n",
        None,
        ["override.yaml:1: nested deeper than 32 levels"],
    ),
    (
        "file of 2 MB",
        None,
        "report:\n  source_date_epoch: 1\n" + "#" * 2_000_000 + "\n",
        None,
        ["override.yaml is 2000032 bytes, more than 1000000"],
    ),
    (
        "two documents",
        None,
        "report: {source_date_epoch: 1}\n---\nreport: {}\n",
        None,
        ["override.yaml is not valid YAML at line 2", "but found another document"],
    ),
    # how the configuration reaches Snakemake
    (
        "missing override file",
        None,
        None,
        {"override": "no-such-case.yaml"},
        ["cannot read configuration file no-such-case.yaml", "No such file or directory"],
    ),
    (
        "override given no path",
        None,
        None,
        {"override": None},
        ["--config override= takes the path of a YAML file"],
    ),
    (
        "config entry other than the override",
        None,
        None,
        {"sizing": {"radius_m": 1.0}},
        [
            "Snakemake was given configuration directly (top-level keys ['sizing']",
            "--config override=PATH",
        ],
    ),
    # integers as integers
    (
        "integer written 64.0",
        None,
        "phase:\n  radial_nodes: 64.0\n",
        None,
        ["key 'phase.radial_nodes' = 64.0", "must be of type 'integer'", "override.yaml:2"],
    ),
    (
        "sweep_chunks: 2.0",
        None,
        "trade:\n  sweep_chunks: 2.0\n",
        None,
        ["key 'trade.sweep_chunks' = 2.0", "must be of type 'integer'"],
    ),
    # dates and epochs
    (
        "epoch that pdflatex cannot print",
        None,
        "report:\n  source_date_epoch: 100000000000000000\n",
        None,
        ["key 'report.source_date_epoch' = 100000000000000000", "maximum 253402300799"],
    ),
    (
        "epoch on 30 February",
        None,
        'spin:\n  epoch_utc: "1980-02-30T00:00:00"\n',
        None,
        [
            "key 'spin.epoch_utc' = '1980-02-30T00:00:00'",
            "day is out of range for month",
            "override.yaml:2",
        ],
    ),
    (
        "epoch with a trailing newline",
        None,
        'spin:\n  epoch_utc: "1980-06-21T00:00:00\\n"\n',
        None,
        ["key 'spin.epoch_utc' = '1980-06-21T00:00:00\\n'", "unconverted data remains"],
    ),
    # reversed ranges
    (
        "reversed *_range",
        None,
        "sizing:\n  figure_segment_length_range_m: [500.0, 50.0]\n",
        None,
        ["key 'sizing.figure_segment_length_range_m' = [500.0, 50.0]", "low < high"],
    ),
    (
        "reversed sweep range",
        None,
        "booms:\n  sweeps:\n    length_ft: [1000.0, 750.0]\n",
        None,
        ["key 'booms.sweeps.length_ft' = [1000.0, 750.0]", "low < high", "override.yaml:3"],
    ),
    (
        "reversed bracket in a list",
        None,
        "pointing:\n  mathieu_band_brackets_1: [[0.6, 0.4], [0.95, 1.06]]\n",
        None,
        ["key 'pointing.mathieu_band_brackets_1.0' = [0.6, 0.4]", "low < high"],
    ),
    (
        "min above max",
        None,
        "members:\n  figure_bays_min_1: 2000\n",
        None,
        ["key 'members.figure_bays_min_1' = 2000", "must be below 'figure_bays_max_1' = 1500"],
    ),
    # ranges the solvers handle
    (
        "imperfection 0",
        None,
        "sizing:\n  imperfection_1: 0.0\n",
        None,
        ["key 'sizing.imperfection_1' = 0.0", "outside (0, 1)", "m_r is undefined"],
    ),
    (
        "imperfection 10",
        None,
        "sizing:\n  imperfection_1: 10.0\n",
        None,
        ["key 'sizing.imperfection_1' = 10.0", "outside (0, 1)", "makes EI vanish"],
    ),
    (
        "antenna frequency 1e-3 Hz",
        None,
        "sizing:\n  wave_frequency_hz: 1.0e-3\n",
        None,
        ["key 'sizing.wave_frequency_hz' = 0.001", "outside (1e+09, inf)"],
    ),
    (
        "spin rate 1e-9 rev/hr",
        None,
        "spin:\n  spin_rates_rev_per_hr: [1.0e-9, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, "
        "10.0, 11.0, 12.0, 13.0, 14.0, 15.0]\n",
        None,
        ["key 'spin.spin_rates_rev_per_hr.0' = 1e-09", "at least one revolution"],
    ),
    # one stick, described in three blocks
    (
        "stick length changed in sizing only",
        None,
        "sizing:\n  stick_length_m: 1100.0\n",
        None,
        [
            "key 'loads.half_stick_length_m': 2 x half_stick_length_m = 1000 m disagrees with "
            "'sizing.stick_length_m' = 1100 m",
            "key 'members.stick_length_m'",
        ],
    ),
    (
        "circumradius changed in loads only",
        None,
        "loads:\n  circumradius_m: 600.0\n",
        None,
        [
            "key 'loads.circumradius_m'",
            "disagrees with 'sizing.radius_m' = 577.35 m",
            "override.yaml:2",
        ],
    ),
    # work and memory
    (
        "sweep_chunks 100000",
        None,
        "trade:\n  sweep_chunks: 100000\n",
        None,
        ["key 'trade.sweep_chunks' = 100000", "more than 1000 chunk jobs"],
    ),
    (
        "monte_carlo_chunks 100000",
        None,
        "trade:\n  monte_carlo_chunks: 100000\n",
        None,
        ["key 'trade.monte_carlo_chunks' = 100000", "more than 1000 chunk jobs"],
    ),
    (
        "more chunks than grid points",
        None,
        "trade:\n  sweep_chunks: 999\n",
        None,
        ["key 'trade.sweep_chunks' = 999", "more chunks than the 486 grid points"],
    ),
    (
        "a 10^5-point trade grid",
        None,
        _grid(100, 100, 10),
        None,
        ["design grid of 100000 points", "beyond its mem_mb=1000"],
    ),
    (
        "a chunk too big for its job",
        None,
        _grid(200, 200) + "  sweep_chunks: 1\n",
        None,
        ["key 'trade.sweep_chunks' = 1: 40000 grid points a chunk", "mem_mb=500"],
    ),
    (
        "Monte Carlo 1e7 trials a chunk",
        None,
        "trade:\n  monte_carlo_trials_per_chunk: 10000000\n",
        None,
        [
            "key 'trade.monte_carlo_trials_per_chunk' = 10000000",
            "about 38247 MB",
            "trade_montecarlo_chunk's mem_mb=500",
        ],
    ),
    (
        "Monte Carlo on a 1000 x 1000 array",
        None,
        "trade:\n  monte_carlo_elements_per_side: 1000\n",
        None,
        ["key 'trade.monte_carlo_trials_per_chunk' = 500", "1000 x 1000 element phases"],
    ),
    # broken files (Snakemake's own loader named neither file nor line)
    ("empty config file", "", None, None, ["config/config.yaml is empty"]),
    ("config file of comments only", "# nothing here\n", None, None, ["config.yaml is empty"]),
    (
        "config file is broken YAML",
        "sizing:\n  radius_m: [1, 2\n",
        None,
        None,
        ["config/config.yaml is not valid YAML at line 3, column 1"],
    ),
    (
        "config file is a list",
        "- sizing\n- booms\n",
        None,
        None,
        ["config/config.yaml must be a mapping of blocks, got a list"],
    ),
    (
        "override file is broken YAML",
        None,
        "report: [unclosed\n",
        None,
        ["override.yaml is not valid YAML at line 2"],
    ),
    (
        "override file is a list",
        None,
        "- sizing\n",
        None,
        ["override.yaml must be a mapping of blocks, got a list"],
    ),
    (
        "override contradicts the schema",
        None,
        "report:\n  source_date_epoch: yesterday\n",
        None,
        ["report.source_date_epoch", "integer", "override.yaml:2"],
    ),
    (
        "override with an unknown key",
        None,
        "loads:\n  thrust_lbf: 2.2\n",
        None,
        ["loads", "thrust_lbf", "unknown key"],
    ),
]
BUILD_IDS = [case[0] for case in BUILD_CATALOGUE]


def _tree(results) -> dict[str, str]:
    return {
        p.relative_to(results).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(results.rglob("*"))
        if p.is_file()
    }


@pytest.fixture(scope="module")
def project(tmp_path_factory):
    """A copy of the project with a results/ tree that stands for a finished build."""
    work = copy_project(tmp_path_factory.mktemp("bad-input") / "project")
    for rel in ("sizing/reproduced.csv", "report/report.pdf", "scorecard.csv"):
        path = work / "results" / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(f"stands for {rel}\n")
    return work


class _Given:
    """Writes a case's files into the project, restores them afterwards."""

    def __init__(self, work, config_text, override_text, given):
        self.work, self.config_text, self.override_text = work, config_text, override_text
        self.given = dict(given or {})
        if override_text is not None:
            self.given["override"] = "override.yaml"

    def __enter__(self):
        if self.config_text is not None:
            (self.work / "config" / "config.yaml").write_text(self.config_text)
        if self.override_text is not None:
            (self.work / "override.yaml").write_text(self.override_text)
        return self

    def __exit__(self, *exc):
        (self.work / "config" / "config.yaml").write_text(SHIPPED_TEXT)
        (self.work / "override.yaml").unlink(missing_ok=True)
        (self.work / MARKER).unlink(missing_ok=True)

    def snakemake_args(self) -> list[str]:
        args = []
        for key, value in self.given.items():
            if value is None:
                args.append(f"{key}=")
            elif isinstance(value, dict):
                args.append(f"{key}={json.dumps(value)}")
            else:
                args.append(f"{key}={value}")
        return ["--config", *args] if args else []


def _assert_named(case, text, named):
    for fragment in named:
        assert fragment in text, f"{case}: message does not name {fragment!r}:\n{text[-3000:]}"


@pytest.mark.parametrize(
    ("case", "config_text", "override_text", "given", "named"), BUILD_CATALOGUE, ids=BUILD_IDS
)
def test_each_case_is_refused_before_any_job(
    project, monkeypatch, case, config_text, override_text, given, named
):
    monkeypatch.chdir(project)
    before = _tree(project / "results")
    with _Given(project, config_text, override_text, given) as setup:
        started = time.perf_counter()
        with pytest.raises(configcheck.ConfigError) as caught:
            configcheck.build_config(
                "config/config.yaml",
                setup.given,
                project / "config" / "schema.yaml",
                design_default=configcheck.DESIGN_FILE,
            )
        elapsed = time.perf_counter() - started
        ran = (project / MARKER).exists()
    _assert_named(case, str(caught.value), named)
    assert not ran, f"{case}: the template ran"
    assert elapsed < 2.0, f"{case}: refused after {elapsed:.2f} s"
    assert _tree(project / "results") == before, f"{case}: results/ changed"


def test_the_catalogue_covers_the_shipped_config_unchanged(project, monkeypatch):
    """The catalogue's baseline builds: each case is refused for its own fault."""
    monkeypatch.chdir(project)
    config, lines = configcheck.build_config(
        "config/config.yaml", {}, project / "config" / "schema.yaml"
    )
    assert config == shipped()
    assert lines["sizing.radius_m"] == f"config/config.yaml:{_line_of('  radius_m:')}"


def test_the_snakefile_loads_through_build_config():
    """The in-process catalogue stands for Snakemake's start only if the Snakefile reads its
    configuration through build_config with Snakemake's config, and no configfile directive."""
    text = (ROOT / "Snakefile").read_text()
    assert "build_config(\n        CONFIG_FILE,\n        dict(config)," in text
    assert "design_default=DESIGN_FILE" in text
    assert not re.search(r"^configfile:", text, re.MULTILINE)
    assert text.index("build_config(") < text.index('include: "workflow/rules/common.smk"')


# What a refusal may cost: Snakemake's start, the configuration read and checked, no more.
REFUSAL_CPU_S = 3.0


def _run_snakemake(project, case, config_text, override_text, given, extra=()):
    before = _tree(project / "results")
    with _Given(project, config_text, override_text, given) as setup:
        usage = resource.getrusage(resource.RUSAGE_CHILDREN)
        proc = snakemake(project, "-n", *setup.snakemake_args(), *extra, check=False)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        ran = (project / MARKER).exists()
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0, f"{case}: the build started:\n{text[-2000:]}"
    assert "Traceback" not in text, f"{case}: a traceback:\n{text[-3000:]}"
    assert "Job stats" not in text and "Select jobs" not in text, f"{case}: jobs were planned"
    assert _tree(project / "results") == before, f"{case}: results/ changed"
    # CPU time, not wall time: the build machine is shared. Snakemake's own start is 1.0-1.5
    # CPU-s alone and up to 2.2 inside the whole slow suite; that no rule was parsed into a plan
    # is what the output assertions above check, this bounds the refusal's cost.
    cpu = after.ru_utime + after.ru_stime - usage.ru_utime - usage.ru_stime
    assert cpu < REFUSAL_CPU_S, f"{case}: Snakemake spent {cpu:.2f} CPU-s before refusing"
    return text, ran


FAST_THROUGH_SNAKEMAKE = {
    "YTE template in config.yaml",
    "YTE template in an override",
    "missing override file",
    "alias bomb (billion laughs)",
}


@pytest.mark.workflow
@pytest.mark.parametrize(
    ("case", "config_text", "override_text", "given", "named"),
    [
        c if c[0] in FAST_THROUGH_SNAKEMAKE else pytest.param(*c, marks=pytest.mark.slow)
        for c in BUILD_CATALOGUE
    ],
    ids=BUILD_IDS,
)
def test_snakemake_refuses_each_case_before_any_job(
    project, case, config_text, override_text, given, named
):
    text, ran = _run_snakemake(project, case, config_text, override_text, given)
    _assert_named(case, text, ["config error: ", *named])
    assert not ran, f"{case}: the template ran"


@pytest.mark.workflow
def test_a_bare_configfile_is_refused(project):
    """Snakemake reads a --configfile itself, through YTE, before the Snakefile runs: that
    cannot be prevented from inside the project, but the build is refused, naming the way in."""
    (project / "case.yaml").write_text("report:\n  source_date_epoch: 1\n")
    try:
        text, _ = _run_snakemake(
            project, "--configfile", None, None, None, extra=("--configfile", "case.yaml")
        )
    finally:
        (project / "case.yaml").unlink()
    _assert_named(
        "--configfile",
        text,
        [
            "Snakemake was given configuration directly (top-level keys ['report']",
            "--config override=PATH",
            "never with --configfile",
        ],
    )


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("", "is empty"),
        ("# only a comment\n", "is empty"),
        ("a: [1, 2\n", "is not valid YAML at line 2, column 1"),
        ("a:\n\tb: 1\n", "is not valid YAML at line 2, column 1"),
        ("- a\n- b\n", "must be a mapping of blocks, got a list"),
        ("just words\n", "must be a mapping of blocks, got a str"),
    ],
)
def test_a_bad_config_file_is_named_with_the_place_of_the_fault(tmp_path, text, fragment):
    path = tmp_path / "cfg.yaml"
    path.write_text(text)
    with pytest.raises(configcheck.ConfigError) as caught:
        configcheck.load_config_file(path)
    assert str(path) in str(caught.value) and fragment in str(caught.value), str(caught.value)


def test_a_missing_or_undecodable_config_file_is_named(tmp_path):
    with pytest.raises(
        configcheck.ConfigError, match=r"cannot read configuration file .*nope\.yaml"
    ):
        configcheck.load_config_file(tmp_path / "nope.yaml")
    latin = tmp_path / "latin.yaml"
    latin.write_bytes("a: caf\xe9\n".encode("latin-1"))
    with pytest.raises(configcheck.ConfigError, match="cannot read configuration file"):
        configcheck.load_config_file(latin)


def test_a_good_config_file_is_read_as_its_mapping():
    assert configcheck.load_config_file(ROOT / "config" / "config.yaml") == shipped()


# --- the validator's own contract (what mutation testing of pipeline.configcheck asked for) ---


def test_broken_yaml_message_carries_the_parsers_reason(tmp_path):
    path = tmp_path / "cfg.yaml"
    path.write_text("a: [1, 2\n")
    with pytest.raises(configcheck.ConfigError) as caught:
        configcheck.load_config_file(path)
    # libyaml's wording ("did not find expected ...") or PyYAML's ("expected ..., but got ...").
    message = str(caught.value)
    assert "is not valid YAML at line 2, column 1: " in message
    assert (
        message.split("column 1: ", 1)[1]
        .rstrip()
        .startswith(("did not find expected ',' or ']'", "expected ',' or ']'"))
    )


def test_messages_name_the_top_level_the_type_and_the_kind_of_input():
    found = configcheck.problems({**shipped(), "sizng": {}}, SCHEMA)
    assert any(line.startswith("key '<top level>': Additional properties") for line in found)
    config = copy.deepcopy(shipped())
    config["booms"]["length_ft"] = "long"
    (line,) = configcheck.problems(config, SCHEMA)
    assert line == (
        "key 'booms.length_ft' = 'long': 'long' is not of type 'number' "
        "(constraint: must be of type 'number')"
    )
    assert configcheck.problems(None, SCHEMA) == [
        "configuration must be a mapping of blocks, got NoneType"
    ]
    assert configcheck.problems([1], SCHEMA)[0].endswith("got list")


def test_validate_lists_each_problem_on_its_own_line():
    config = copy.deepcopy(shipped())
    config["sizing"]["stick_length_m"] = -1.0
    config["booms"]["length_ft"] = "long"
    with pytest.raises(configcheck.ConfigError) as caught:
        configcheck.validate(config, ROOT / "config" / "schema.yaml")
    lines = str(caught.value).split("\n")
    assert lines[0] == "invalid configuration (2 problem(s)):"
    assert lines[1].startswith("  - key 'booms.length_ft'")
    assert lines[2].startswith("  - key 'sizing.stick_length_m' = -1.0")


def _schema_tree(tmp_path, top: str, files: dict[str, str]):
    (tmp_path / "schema.yaml").write_text(top)
    for name, text in files.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text)
    return configcheck.load_config_schema(tmp_path / "schema.yaml")


def test_references_resolve_through_definitions_lists_and_escaped_names(tmp_path):
    schema = _schema_tree(
        tmp_path,
        "type: object\nrequired: [extra]\nproperties:\n  a: {$ref: schema/a.yaml}\n",
        {
            "schema/a.yaml": (
                "type: object\n"
                "$defs:\n"
                "  pos: {$ref: '#/$defs/base'}\n"  # a definition that points to another
                "  base: {type: number, exclusiveMinimum: 0}\n"
                "  'odd/na~me': {type: string}\n"
                "  shared: {$ref: common.yaml}\n"  # a definition that points to a file
                "properties:\n"
                "  x: {$ref: '#/$defs/pos'}\n"
                "  s: {$ref: '#/$defs/odd~1na~0me'}\n"
                "  c: {$ref: '#/$defs/shared'}\n"
                "  l: {anyOf: [{$ref: common.yaml}, {$ref: '#/$defs/base'}]}\n"
            ),
            "schema/common.yaml": "type: integer\nmaximum: 3\n",
        },
    )
    assert schema["required"] == ["a", "extra"]
    block = schema["properties"]["a"]
    assert "$defs" not in block
    assert block["properties"]["x"] == {"type": "number", "exclusiveMinimum": 0}
    assert block["properties"]["s"] == {"type": "string"}
    assert block["properties"]["c"] == {"type": "integer", "maximum": 3}
    assert block["properties"]["l"]["anyOf"][0] == {"type": "integer", "maximum": 3}
    good = {"a": {"x": 1.0, "s": "t", "c": 2, "l": 1}, "extra": 1}
    assert configcheck.problems(good, schema) == []
    bad = {"a": {"x": 0.0, "s": 1, "c": 9, "l": "q"}, "extra": 1}
    found = "\n".join(configcheck.problems(bad, schema))
    for key in ("a.x", "a.s", "a.c", "a.l"):
        assert f"key '{key}'" in found, found


def test_a_file_with_a_control_character_is_named_without_a_position(tmp_path):
    path = tmp_path / "cfg.yaml"
    path.write_text("a: 1\nb: \x07\n")
    with pytest.raises(configcheck.ConfigError) as caught:
        configcheck.load_config_file(path)
    text = str(caught.value)
    assert text.startswith(f"configuration file {path} is not valid YAML: ")
    assert "unacceptable character" in text


def test_a_schema_without_properties_requires_only_what_it_lists(tmp_path):
    (tmp_path / "schema.yaml").write_text("type: object\nrequired: [a]\n")
    schema = configcheck.load_config_schema(tmp_path / "schema.yaml")
    assert schema["required"] == ["a"]
    assert configcheck.problems({}, schema) == [
        "key '<top level>': 'a' is a required property (missing key)"
    ]
