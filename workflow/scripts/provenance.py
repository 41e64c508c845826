"""Write the provenance appendix (commit, configuration hash, versions, the reproduction's
inputs this build overrides) and the list of every part's stages."""

import hashlib
import json
import subprocess

from pipeline import latex
from pipeline.io import atomic_write_text, write_json


def pdflatex_version():
    try:
        out = subprocess.run(["pdflatex", "--version"], capture_output=True, text=True, check=True)
        return out.stdout.splitlines()[0]
    except (OSError, subprocess.CalledProcessError, IndexError):
        return "not found"


def provenance_table(rows) -> str:
    lines = [
        r"\begin{tabular}{lp{9cm}}",
        r"\toprule",
        r"item & value \\",
        r"\midrule",
        *(rf"{latex.escape(k)} & \texttt{{\detokenize{{{v}}}}} \\" for k, v in rows),
        r"\bottomrule",
        r"\end{tabular}",
    ]
    return "\n".join(lines) + "\n"


def stages_tex(stages, design_stages, overridden) -> str:
    """The macros of every stage, the commands that input each part's sections in report
    order, and whether the reproduction's inputs are the shipped ones (``overridden`` keys)."""
    stage_lines = [rf"\input{{results/{stage}/macros.tex}}" for stage in [*stages, *design_stages]]
    parts = {"StageSections": stages, "DesignSections": design_stages}
    commands = "".join(
        f"\\newcommand{{\\{name}}}{{"
        + "".join(rf"\input{{paper/sections/{s}}}" for s in sections)
        + "}\n"
        for name, sections in parts.items()
    )
    state = "true" if overridden else "false"
    override = (
        f"\\newcommand{{\\ReproductionOverrides}}{{{len(overridden)}}}\n"
        f"\\newif\\ifReproductionOverridden\\ReproductionOverridden{state}\n"
    )
    return (
        "% generated: the macros of every stage, then the sections of each part in report order\n"
        + "\n".join(stage_lines)
        + "\n"
        + commands
        + override
    )


def main(smk) -> None:
    canonical = json.dumps(smk.params.config, sort_keys=True, separators=(",", ":"))
    config_hash = hashlib.sha256(canonical.encode()).hexdigest()
    versions = dict(smk.params.versions) | {"pdflatex": pdflatex_version()}
    overridden = list(smk.params.overridden)
    write_json(
        {
            "commit": smk.params.commit,
            "config_sha256": config_hash,
            "reproduction_overrides": overridden,
            "versions": versions,
        },
        smk.output.json,
    )
    # The hash in groups of 16 digits, so that the table fits the page.
    hash_groups = " ".join(config_hash[i : i + 16] for i in range(0, len(config_hash), 16))
    rows = [
        ("git commit", smk.params.commit),
        ("configuration (sha256 of canonical JSON)", hash_groups),
        ("reproduction's inputs overridden", ", ".join(overridden) or "none"),
        *((f"version of {name}", version) for name, version in sorted(versions.items())),
    ]
    atomic_write_text(smk.output.tex, provenance_table(rows))
    atomic_write_text(
        smk.output.stages,
        stages_tex(smk.params.stages, smk.params.design_stages, overridden),
    )


main(snakemake)  # noqa: F821  (injected by Snakemake)
