"""Design part adapter: analyse the design given to this build, set it beside the source's
design (the analysis of rule design_source) and write the tables and macros of its section.

The analysis is `studies.design`, the tables and macros are `presentation.design`, the words
are in `paper/sections/design.tex`.
"""

from pipeline import latex, unit_factors
from pipeline.io import read_json, write_csv, write_json
from presentation import design as presentation
from studies import design
from studies.design_inputs import design_from_mapping


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    out = smk.output
    analysis = design.analyse(
        design_from_mapping(smk.params.design), design.settings_from(smk.params.settings)
    )
    record = design.as_record(analysis)
    source = read_json(smk.input.source)
    write_json(record, out.analysis)
    for name, frame in presentation.frames(record, source).items():
        write_csv(frame, out[f"{name}_csv"])
        presentation.TABLES[name].write(frame, out[f"{name}_tex"])
    values, switches = presentation.macros(record, source)
    latex.write_macros(out.macros, "Design", values, switches)


main(snakemake)  # noqa: F821  (injected by Snakemake)
