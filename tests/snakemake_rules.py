"""The project's rules as Snakemake itself parses them: inputs, outputs, script and the keys of
each dict-valued param, read through Snakemake's API in a child process (the Snakefile sets
environment variables and timers that must not leak into the test process)."""

from __future__ import annotations

import json
import subprocess
import sys
from functools import cache
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _describe(root: Path) -> dict:
    from snakemake.api import SnakemakeApi
    from snakemake.settings.types import OutputSettings, ResourceSettings

    with SnakemakeApi(OutputSettings()) as api:
        workflow = api.workflow(
            resource_settings=ResourceSettings(cores=1),
            snakefile=root / "Snakefile",
            workdir=root,
        )._workflow
        table = {}
        for rule in workflow.rules:
            inputs = list(rule.input)
            dynamic = any(callable(f) for f in inputs)
            script = None
            if rule.script is not None:
                script = str((Path(rule.snakefile).parent / rule.script).resolve())
            table[rule.name] = {
                # an input function's files are known only to the rule's jobs
                "input": None if dynamic else sorted(str(f) for f in inputs),
                "output": {name: str(path) for name, path in rule.output.items()},
                # the named inputs that are files (an input function's are left out)
                "named_input": {
                    name: str(path)
                    for name, path in rule.input.items()
                    if isinstance(path, str) and not callable(path)
                },
                "script": script,
                "params": {
                    name: sorted(value) if isinstance(value, dict) else None
                    for name, value in rule.params.items()
                },
            }
        return table


@cache
def rule_table(workdir: Path = ROOT) -> dict:
    """``{rule: {"input": [...], "output": {name: path}, "named_input": {name: path},
    "script": path | None, "params": {name: keys | None}}}`` of the workflow in ``workdir``."""
    proc = subprocess.run(
        [sys.executable, __file__, str(workdir)],
        cwd=workdir,
        capture_output=True,
        text=True,
        check=False,
    )
    if proc.returncode != 0:
        raise AssertionError(f"reading the rules failed:\n{proc.stdout}\n{proc.stderr}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


if __name__ == "__main__":
    print(json.dumps(_describe(Path(sys.argv[1]).resolve()), sort_keys=True))
