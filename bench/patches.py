"""What each fix to Snakemake's overheads (workflow/pipeline/scheduling.py) saves, measured.

Builds a throw-away copy once, then, for every choice of fixes (all on, all off, each one off),
times a no-op build and a one-job rebuild (the scorecard page forced: a script job, the kind whose
params one fix pickles) as wall and CPU seconds (Snakemake and its jobs). The choices run
interleaved, ``--runs`` rounds, and the medians are reported, so that a neighbour's load falls on
all of them alike. Writes results/bench/patches.json and prints a Markdown table.

    .venv/bin/python bench/patches.py --runs 5
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))
sys.path.insert(0, str(ROOT / "workflow"))

from bench import fresh_copy, load_average, run  # noqa: E402
from pipeline.scheduling import PATCHES  # noqa: E402

OUT = ROOT / "results" / "bench" / "patches.json"


def choices() -> dict[str, str]:
    """Label -> value of LSS_SNAKEMAKE_PATCHES."""
    out = {"all on": "all", "all off": "none"}
    for name in PATCHES:
        out[f"{name} off"] = ",".join(p for p in PATCHES if p != name)
    return out


def measure(work: Path, runs: int) -> dict:
    samples = {label: {"noop": [], "one_job": []} for label in choices()}
    for _ in range(runs):
        for label, value in choices().items():
            os.environ["LSS_SNAKEMAKE_PATCHES"] = value
            samples[label]["noop"].append(run(work))
            samples[label]["one_job"].append(run(work, "--forcerun", "scorecard_page"))
    os.environ.pop("LSS_SNAKEMAKE_PATCHES", None)
    result = {}
    for label, kinds in samples.items():
        result[label] = {
            kind: {
                "wall_s": statistics.median(w for w, _ in runs_),
                "cpu_s": statistics.median(c for _, c in runs_),
                "runs_wall_s": [round(w, 3) for w, _ in runs_],
            }
            for kind, runs_ in kinds.items()
        }
    return result


def table(result: dict) -> str:
    lines = [
        "| fixes | no-op wall (s) | no-op CPU (s) | one-job rebuild wall (s) | one-job CPU (s) |",
        "|---|---|---|---|---|",
    ]
    for label, kinds in result.items():
        noop, one = kinds["noop"], kinds["one_job"]
        lines.append(
            f"| {label} | {noop['wall_s']:.2f} | {noop['cpu_s']:.2f} | "
            f"{one['wall_s']:.2f} | {one['cpu_s']:.2f} |"
        )
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = fresh_copy(tmp)
        run(work)  # the cold build, not measured
        before = load_average()
        result = measure(work, args.runs)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    record = {"runs": args.runs, "load_average_before": before, "choices": result}
    OUT.write_text(json.dumps(record, indent=2, sort_keys=True) + "\n")
    print(table(result))


if __name__ == "__main__":
    main()
