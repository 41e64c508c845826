"""Benchmark the build: cold, no-op, and a one-parameter rebuild, as medians of several runs;
and the scale-out of the design sweep (stage `trade`) with its number of jobs.

Runs on a throw-away copy of the project so that results/ is left alone:

    .venv/bin/python bench/bench.py [--runs 3] [--param sizing.delta_1]
        [--design-param meteoroids.mission_life_years]
    .venv/bin/python bench/bench.py --scale [--chunks 1 2 4 8 16]

Every timing is given as wall time and as CPU time (user + system of Snakemake and every job
it ran): on a shared machine the wall time also measures the neighbours, the CPU time does not.
Writes results/bench/results.json (or results/bench/scale.json; --out another folder), outside
the tracked tree, and prints Markdown tables for docs/speed.md. `make bench-record` copies them to
docs/bench/, where the recorded measurements are kept.
"""

from __future__ import annotations

import argparse
import copy
import json
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.workflow_util import IGNORED  # noqa: E402

SNAKEMAKE = [sys.executable, "-m", "snakemake", "--cores", "2"]


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


JOB_LINE = re.compile(r"^\s*(localrule|rule) (\w+):", re.MULTILINE)


def run(workdir: Path, *args: str, jobs: list | None = None) -> tuple[float, float]:
    """(wall, cpu) seconds of one Snakemake invocation; the rules it ran go into ``jobs``."""
    cpu = _children_cpu()
    start = time.perf_counter()
    proc = subprocess.run([*SNAKEMAKE, *args], cwd=workdir, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    if proc.returncode != 0:
        raise SystemExit(f"snakemake {' '.join(args)} failed:\n{proc.stderr[-3000:]}")
    if jobs is not None:
        jobs[:] = sorted({name for _, name in JOB_LINE.findall(proc.stderr)} - {"all"})
    return elapsed, _children_cpu() - cpu


def load_average() -> float:
    return float(Path("/proc/loadavg").read_text().split()[0])


def default_param(config: dict) -> str:
    for stage, block in config.items():
        if stage == "report" or not isinstance(block, dict):
            continue
        for key, value in block.items():
            if isinstance(value, float):
                return f"{stage}.{key}"
    raise SystemExit("no float parameter to change; pass --param stage.key")


def fresh_copy(tmp: str) -> Path:
    work = Path(tmp) / "project"
    shutil.copytree(ROOT, work, ignore=IGNORED, symlinks=True)
    return work


def job_costs(work: Path) -> dict:
    """Wall and CPU seconds of every job, from Snakemake's benchmark files."""
    costs = {}
    for path in sorted((work / "results" / "benchmarks").glob("*.tsv")):
        lines = path.read_text().splitlines()
        if len(lines) > 1:
            header, values = lines[0].split("\t"), lines[1].split("\t")
            row = dict(zip(header, values, strict=True))
            costs[path.stem] = {"wall_s": float(row["s"]), "cpu_s": float(row["cpu_time"])}
    return costs


FLOOR_KEY = ("s0", "a")  # the floor's one-job change (its README: s0.a 1.0 -> 1.01)


def floor_copy(tmp: str, floor: Path) -> Path:
    work = Path(tmp) / "floor"
    shutil.copytree(floor, work, symlinks=True)
    return work


def floor_one_job(work: Path, run_index: int) -> tuple[float, float]:
    """The floor's one-job rebuild: its key changed by a new amount each run, then built."""
    path = work / "config.yaml"
    config = yaml.safe_load(path.read_text())
    block, key = FLOOR_KEY
    config[block][key] = round(1.0 + 0.01 * (run_index + 1), 6)
    path.write_text(yaml.safe_dump(config, sort_keys=False))
    return run(work)


def builds(args) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        work = fresh_copy(tmp)
        floor = floor_copy(tmp, args.floor) if args.floor else None
        config = yaml.safe_load((work / "config" / "config.yaml").read_text())
        design = yaml.safe_load((work / "config" / "design.yaml").read_text())
        params = args.param or ([] if args.design_param else [default_param(config)])
        designs = args.design_param or []
        samples = {
            "cold": [],
            "noop": [],
            **{f"one_param:{p}": [] for p in params},
            **{f"one_design_key:{p}": [] for p in designs},
        }
        if floor is not None:
            samples |= {"floor:cold": [], "floor:noop": [], "floor:one_job": []}
        rerun = {p: [] for p in params + designs}
        loads = []
        for i in range(args.runs):
            # A cold build is what `make clean` leaves: no results and no job records, but the
            # caches derived from the installed software (pint's, in .snakemake/pint-cache)
            # kept. The first run starts from a fresh copy, so it builds those caches too.
            # The floor's builds run beside each of ours, so that both meet the same load.
            for gone in ("results", ".snakemake/metadata", ".snakemake/incomplete"):
                shutil.rmtree(work / gone, ignore_errors=True)
                if floor is not None:
                    shutil.rmtree(floor / gone, ignore_errors=True)
            loads.append(load_average())
            if floor is not None:
                samples["floor:cold"].append(run(floor))
            samples["cold"].append(run(work))
            costs = job_costs(work)  # the cold build's jobs: every rule once
            if floor is not None:
                samples["floor:noop"].append(run(floor))
            samples["noop"].append(run(work))
            for param in params:
                if floor is not None:
                    samples["floor:one_job"].append(
                        floor_one_job(floor, len(samples["floor:one_job"]))
                    )
                stage, key = param.split(".")
                changed = copy.deepcopy(config)
                changed[stage][key] = config[stage][key] * (1.0 + 1e-3 * (i + 1))
                override = work / "bench-override.yaml"
                override.write_text(yaml.safe_dump(changed, sort_keys=False))
                samples[f"one_param:{param}"].append(
                    run(work, "--config", f"override={override}", jobs=rerun[param])
                )
                run(work)  # back to the shipped configuration for the next parameter
            for param in designs:
                # a key of the design (config/design.yaml), given as a design file of one's own
                if floor is not None:
                    samples["floor:one_job"].append(
                        floor_one_job(floor, len(samples["floor:one_job"]))
                    )
                section, key = param.split(".")
                changed = copy.deepcopy(design)
                changed["design"][section][key] *= 1.0 + 1e-3 * (i + 1)
                given = work / "bench-design.yaml"
                given.write_text(yaml.safe_dump(changed, sort_keys=False))
                samples[f"one_design_key:{param}"].append(
                    run(work, "--config", f"design={given}", jobs=rerun[param])
                )
                run(work)  # back to the shipped design for the next key

    def median(kind, index):
        return statistics.median(s[index] for s in samples[kind])

    ratios = {}
    if floor is not None:
        # ours over the floor's, by the medians of runs made side by side
        ratios["cold"] = median("cold", 0) / median("floor:cold", 0)
        ratios["noop"] = median("noop", 0) / median("floor:noop", 0)
        for kind in [f"one_param:{p}" for p in params] + [f"one_design_key:{p}" for p in designs]:
            ratios[kind] = median(kind, 0) / median("floor:one_job", 0)
    results = {
        "runs": args.runs,
        "floor_wall_ratios": ratios,
        "load_average_before_cold": loads,
        "median_wall_s": {kind: median(kind, 0) for kind in samples},
        "median_cpu_s": {kind: median(kind, 1) for kind in samples},
        "samples": {kind: [{"wall_s": w, "cpu_s": c} for w, c in s] for kind, s in samples.items()},
        "cold_job_costs": costs,
        "one_param_reruns": rerun,
    }
    _write(args.out, "results.json", results)
    print(f"load average before the cold builds: {loads}")
    print("| build | median wall (s) | median CPU (s) |\n|---|---|---|")
    for kind in samples:
        print(f"| {kind} | {median(kind, 0):.1f} | {median(kind, 1):.1f} |")
    if ratios:
        print("\n| build | ratio to the floor (wall) |\n|---|---|")
        for kind, ratio in ratios.items():
            print(f"| {kind} | {ratio:.2f} |")
    print("\n| parameter | jobs re-run |\n|---|---|")
    for param, names in rerun.items():
        print(f"| `{param}` | {len(names)}: {', '.join(names)} |")
    print("\n| job (cold build) | wall (s) | CPU (s) |\n|---|---|---|")
    for name, cost in costs.items():
        print(f"| {name} | {cost['wall_s']:.2f} | {cost['cpu_s']:.2f} |")


def scale(args) -> None:
    """The sweep alone (target: the `trade` stage), cut into more and more jobs: (a) the same
    grid, so that extra CPU per extra job is the per-job overhead; (b) a grid that grows with
    the job count (the default grid per two jobs), for jobs per second as the sweep grows."""
    target = "results/trade/headline.json"
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        work = fresh_copy(tmp)
        config = yaml.safe_load((work / "config" / "config.yaml").read_text())
        base_rates = config["trade"]["spin_rates_rev_per_hr"]
        for study in ("same_grid", "grid_per_job"):
            for chunks in args.chunks:
                changed = copy.deepcopy(config)
                changed["trade"]["sweep_chunks"] = chunks
                if study == "grid_per_job":
                    copies = max(1, chunks // 2)
                    changed["trade"]["spin_rates_rev_per_hr"] = [
                        r * (1.0 + 1e-3 * k) for k in range(copies) for r in base_rates
                    ]
                override = work / "scale-override.yaml"
                override.write_text(yaml.safe_dump(changed, sort_keys=False))
                shutil.rmtree(work / "results" / "trade", ignore_errors=True)
                load = load_average()
                wall, cpu = run(work, target, "--config", f"override={override}")
                grid = changed["trade"]
                # the grid around the design, as the gather counted it
                headline = json.loads((work / target).read_text())
                points = headline["points"]
                rows.append(
                    {
                        "study": study,
                        "sweep_jobs": chunks,
                        "jobs": chunks + grid["monte_carlo_chunks"] + 1,
                        "points": points,
                        "wall_s": wall,
                        "cpu_s": cpu,
                        "jobs_per_s": (chunks + grid["monte_carlo_chunks"] + 1) / wall,
                        "load_average": load,
                    }
                )
                print(json.dumps(rows[-1]))
    same = [r for r in rows if r["study"] == "same_grid"]
    slope_cpu = _slope([r["sweep_jobs"] for r in same], [r["cpu_s"] for r in same])
    slope_wall = _slope([r["sweep_jobs"] for r in same], [r["wall_s"] for r in same])
    result = {"rows": rows, "per_job_cpu_s": slope_cpu, "per_job_wall_s_on_2_cores": slope_wall}
    _write(args.out, "scale.json", result)
    print(
        "| study | sweep jobs | points | wall (s) | CPU (s) | jobs/s |\n|---|---|---|---|---|---|"
    )
    for r in rows:
        print(
            f"| {r['study']} | {r['sweep_jobs']} | {r['points']} | {r['wall_s']:.1f} | "
            f"{r['cpu_s']:.1f} | {r['jobs_per_s']:.2f} |"
        )
    print(f"per-job overhead: {slope_cpu:.2f} CPU-s, {slope_wall:.2f} s wall on 2 cores")


def _write(folder: Path, name: str, data) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
    print(f"wrote {folder / name}")


def _slope(xs, ys) -> float:
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys, strict=True)) / sum(
        (x - mx) ** 2 for x in xs
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument(
        "--param", action="append", help="dotted key of a parameter to change (repeatable)"
    )
    parser.add_argument(
        "--design-param",
        action="append",
        help="section.key of the design (config/design.yaml) to change (repeatable)",
    )
    parser.add_argument("--scale", action="store_true", help="the sweep's scale-out instead")
    parser.add_argument(
        "--floor",
        type=Path,
        help="the floor pipeline (../shared/floor): run beside ours, ratios reported",
    )
    parser.add_argument("--chunks", type=int, nargs="+", default=[1, 2, 4, 8, 16])
    parser.add_argument(
        "--out",
        type=Path,
        default=ROOT / "results" / "bench",
        help="folder for results.json / scale.json (default: results/bench, not tracked)",
    )
    args = parser.parse_args()
    scale(args) if args.scale else builds(args)


if __name__ == "__main__":
    main()
