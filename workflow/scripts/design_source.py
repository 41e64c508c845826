"""Design part: the source's own design (from the reproduction's inputs) analysed for the
side-by-side with the user's design; re-run only when those inputs or the library change."""

from pipeline import unit_factors
from pipeline.io import write_json
from studies import design
from studies.design_inputs import design_from_mapping


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    analysis = design.analyse(
        design_from_mapping(smk.params.design), design.settings_from(smk.params.settings)
    )
    write_json(design.as_record(analysis), smk.output.analysis)


main(snakemake)  # noqa: F821  (injected by Snakemake)
