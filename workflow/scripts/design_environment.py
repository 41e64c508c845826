"""Design part: the meteoroid risk and the spin-axis pointing of one design."""

from pipeline import unit_factors
from pipeline.io import INTERFACE_DIGITS, read_json, write_json
from studies import design
from studies.design_inputs import design_from_mapping


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    given = design_from_mapping(smk.params.design, partial=True)
    structure = read_json(smk.input.structure)
    write_json(
        design.environment_part(given, structure, smk.params.settings),
        smk.output.environment,
        digits=INTERFACE_DIGITS,
    )


main(snakemake)  # noqa: F821  (injected by Snakemake)
