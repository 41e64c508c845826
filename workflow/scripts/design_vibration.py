"""Design part: the free vibration of one design's structure, from its interfaces."""

from pipeline.io import INTERFACE_DIGITS, read_json, write_json
from studies import design


def main(smk) -> None:
    structure = read_json(smk.input.structure)
    write_json(
        design.vibration_part(structure, smk.params.settings),
        smk.output.vibration,
        digits=INTERFACE_DIGITS,
    )


main(snakemake)  # noqa: F821  (injected by Snakemake)
