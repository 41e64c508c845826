"""Design part: the design given to the build beside the source's design, as the tables and
macros of paper/sections/design.tex (`presentation.design`; the words are in the section)."""

from pipeline import latex
from pipeline.io import read_json, write_records_csv
from presentation import design as presentation
from studies.design_inputs import PARTS, analysis_record, design_from_mapping


def _record(block, inputs, case):
    parts = {part: read_json(inputs[f"{case}_{part}"]) for part in PARTS}
    return analysis_record(design_from_mapping(block), **parts)


def main(smk) -> None:
    out = smk.output
    yours = _record(smk.params.design, smk.input, "yours")
    source = _record(smk.params.source, smk.input, "source")
    for name, rows in presentation.tables(yours, source).items():
        table = presentation.TABLES[name]
        write_records_csv(rows, table.columns, out[f"{name}_csv"])
        table.write_records(rows, out[f"{name}_tex"])
    values, switches = presentation.macros(yours, source)
    latex.write_macros(out.macros, "Design", values, switches)


main(snakemake)  # noqa: F821  (injected by Snakemake)
