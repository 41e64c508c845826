"""Design part: the booms of one design (the source's or the one given to the build)."""

from pipeline import unit_factors
from pipeline.io import INTERFACE_DIGITS, write_json
from studies import design
from studies.design_inputs import design_from_mapping


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    given = design_from_mapping(smk.params.design, partial=True)
    write_json(
        design.booms_part(given, smk.params.settings), smk.output.booms, digits=INTERFACE_DIGITS
    )


main(snakemake)  # noqa: F821  (injected by Snakemake)
