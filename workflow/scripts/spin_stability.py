"""Spin stage, after the member design: the spin-stability inertia ratios of the structure.

The analysis is `studies.spin.stability`, the table and macros `presentation.spin`; the
table's caption is in `paper/sections/spin.tex`.
"""

from pipeline import latex
from pipeline.io import read_json, write_csv, write_json
from presentation import spin as presentation
from studies import spin as study


def main(smk) -> None:
    inputs = study.build_stability_inputs(
        smk.params.sizing, read_json(smk.input.members)["members"], read_json(smk.input.selection)
    )
    results = study.stability(inputs)
    frame = presentation.stability_frame(results)
    write_csv(frame, smk.output.csv)
    presentation.STABILITY_TABLE.write(frame, smk.output.tex)
    write_json(presentation.stability_interface(results), smk.output.json)
    latex.write_macros(
        smk.output.macros, "SpinStability", presentation.stability_macros(results, frame)
    )


if __name__ == "__main__":
    main(snakemake)  # noqa: F821  (injected by Snakemake)
