"""Write the provenance appendix (commit, configuration hash, versions) and the stage list."""

import hashlib
import json
import subprocess

from pipeline import latex
from pipeline.io import atomic_write_text, write_json

sm = snakemake  # noqa: F821  (injected by Snakemake)

canonical = json.dumps(sm.params.config, sort_keys=True, separators=(",", ":"))
config_hash = hashlib.sha256(canonical.encode()).hexdigest()


def pdflatex_version():
    try:
        out = subprocess.run(["pdflatex", "--version"], capture_output=True, text=True, check=True)
        return out.stdout.splitlines()[0]
    except (OSError, subprocess.CalledProcessError, IndexError):
        return "not found"


versions = dict(sm.params.versions) | {"pdflatex": pdflatex_version()}
write_json(
    {"commit": sm.params.commit, "config_sha256": config_hash, "versions": versions},
    sm.output.json,
)

# The hash in groups of 16 digits, so that the table fits the page.
hash_groups = " ".join(config_hash[i : i + 16] for i in range(0, len(config_hash), 16))
rows = [
    ("git commit", sm.params.commit),
    ("configuration (sha256 of canonical JSON)", hash_groups),
    *((f"version of {name}", version) for name, version in sorted(versions.items())),
]
lines = [
    r"\begin{tabular}{lp{9cm}}",
    r"\toprule",
    r"item & value \\",
    r"\midrule",
    *(rf"{latex.escape(k)} & \texttt{{\detokenize{{{v}}}}} \\" for k, v in rows),
    r"\bottomrule",
    r"\end{tabular}",
]
atomic_write_text(sm.output.tex, "\n".join(lines) + "\n")

# The macros of every stage, then the commands that input each part's sections in report order.
stage_lines = [
    rf"\input{{results/{stage}/macros.tex}}"
    for stage in [*sm.params.stages, *sm.params.design_stages]
]
parts = {"StageSections": sm.params.stages, "DesignSections": sm.params.design_stages}
atomic_write_text(
    sm.output.stages,
    "% generated: the macros of every stage, then the sections of each part in report order\n"
    + "\n".join(stage_lines)
    + "\n"
    + "".join(
        f"\\newcommand{{\\{name}}}{{"
        + "".join(rf"\input{{paper/sections/{s}}}" for s in sections)
        + "}\n"
        for name, sections in parts.items()
    ),
)
