"""Design part: the free vibration of one design's structure, from its interfaces.

Written at the tables' digits (pipeline.io.SIGNIFICANT_DIGITS), not the interfaces': the
eigenvalues move in their ninth digit from one BLAS kernel to another (docs/precision.md), and
nothing downstream computes with them."""

from pipeline.io import read_json, write_json
from studies import design


def main(smk) -> None:
    structure = read_json(smk.input.structure)
    write_json(design.vibration_part(structure, smk.params.settings), smk.output.vibration)


main(snakemake)  # noqa: F821  (injected by Snakemake)
