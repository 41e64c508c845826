"""Design part: the booms of one design (the source's or the one given to the build).

Written at the tables' digits, the stability exponents on the grids of their measured
precision as the booms stage writes them (lss.booms_stability: the Coriolis growth and the
damping it needs move in their fourth digit from one BLAS kernel to another)."""

from lss.booms_stability import EXPONENT_PRECISION, GROWTH_PRECISION
from pipeline import unit_factors
from pipeline.io import resolve, write_json
from studies import design
from studies.design_inputs import design_from_mapping


def resolved(record: dict) -> dict:
    """A boom result's stability exponents on their precision grids, at the top and per case."""
    lowest = record["lowest_frequency_over_orbit_rate_1"]
    out = dict(record)
    out["lowest_frequency_over_orbit_rate_1"] = resolve(lowest, EXPONENT_PRECISION)
    out["coriolis_growth_over_orbit_rate_1"] = resolve(
        record["coriolis_growth_over_orbit_rate_1"], GROWTH_PRECISION
    )
    out["damping_ratio_needed_1"] = resolve(
        record["damping_ratio_needed_1"], GROWTH_PRECISION / lowest
    )
    if "cases" in record:
        out["cases"] = [resolved(case) for case in record["cases"]]
    return out


def main(smk) -> None:
    # factors that earlier jobs found: pint is imported only for a unit pair none has met
    unit_factors.install()
    given = design_from_mapping(smk.params.design, partial=True)
    write_json(resolved(design.booms_part(given, smk.params.settings)), smk.output.booms)


main(snakemake)  # noqa: F821  (injected by Snakemake)
