"""Design part: the design given to the build beside the source's design, as the tables and
macros of paper/sections/design.tex (`presentation.design`; the words are in the section)."""

from pipeline import latex
from pipeline.io import read_json, write_csv
from presentation import design as presentation
from studies import design
from studies.design_inputs import design_from_mapping


def _record(block, inputs, which):
    parts = {part: read_json(inputs[f"{which}_{part}"]) for part in design.PARTS}
    return design.record(design_from_mapping(block), **parts)


def main(smk) -> None:
    out = smk.output
    yours = _record(smk.params.design, smk.input, "yours")
    source = _record(smk.params.source, smk.input, "source")
    for name, frame in presentation.frames(yours, source).items():
        write_csv(frame, out[f"{name}_csv"])
        presentation.TABLES[name].write(frame, out[f"{name}_tex"])
    values, switches = presentation.macros(yours, source)
    latex.write_macros(out.macros, "Design", values, switches)


main(snakemake)  # noqa: F821  (injected by Snakemake)
