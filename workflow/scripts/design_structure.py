"""Design part: the structure of one design (the source's or the one given to the build), and
its free vibration.

The vibration is computed from the structure's interfaces as written (at the interfaces'
digits), and written at the tables' digits (pipeline.io.SIGNIFICANT_DIGITS), not the
interfaces': the eigenvalues move in their ninth digit from one BLAS kernel to another
(docs/precision.md), and nothing downstream computes with them."""

from pipeline import unit_factors
from pipeline.io import INTERFACE_DIGITS, read_json, write_json
from studies import design
from studies.design_inputs import design_from_mapping


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    given = design_from_mapping(smk.params.design, partial=True)
    write_json(
        design.structure_part(given, smk.params.settings),
        smk.output.structure,
        digits=INTERFACE_DIGITS,
    )
    structure = read_json(smk.output.structure)
    write_json(design.vibration_part(structure, smk.params.settings), smk.output.vibration)


main(snakemake)  # noqa: F821  (injected by Snakemake)
