# Design-space study around the design: the stick sizing over spin rate x segment length x
# imperfection x antenna frequency, cut into chunk jobs and merged by the gather rule `trade`.

from pipeline.configcheck import DECLARED_RESOURCES

# The sections of the design (config/design.yaml) that the study reads: a change of any of
# their keys re-runs the sweep, a key of another section or of the reproduction's blocks does not.
from studies.design_settings import TRADE_SECTIONS

TRADE_DESIGN = {section: config["design"][section] for section in TRADE_SECTIONS}

TRADE_CHUNKS = range(config["trade"]["sweep_chunks"])
TRADE_MC_CHUNKS = range(config["trade"]["monte_carlo_chunks"])


rule trade_sweep_chunk:
    input:
        lib=script_sources("trade_sweep_chunk.py"),
    output:
        rows="results/trade/chunks/sweep_{chunk}.json",
    log:
        "results/logs/trade_sweep_chunk_{chunk}.log",
    benchmark:
        "results/benchmarks/trade_sweep_chunk_{chunk}.tsv"
    wildcard_constraints:
        chunk=r"\d+",
    # waits on the chain; start it as soon as it is ready
    priority: 10
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    # the configuration's work is checked against these (pipeline.configcheck)
    resources:
        **DECLARED_RESOURCES["trade_sweep_chunk"],
    params:
        cfg=config["trade"],
        constants=config["constants"],
        design=TRADE_DESIGN,
    script:
        "../scripts/trade_sweep_chunk.py"


rule trade_montecarlo_chunk:
    input:
        lib=script_sources("trade_montecarlo_chunk.py"),
    output:
        samples="results/trade/chunks/montecarlo_{chunk}.json",
    log:
        "results/logs/trade_montecarlo_chunk_{chunk}.log",
    benchmark:
        "results/benchmarks/trade_montecarlo_chunk_{chunk}.tsv"
    wildcard_constraints:
        chunk=r"\d+",
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    # the configuration's work is checked against these (pipeline.configcheck)
    resources:
        **DECLARED_RESOURCES["trade_montecarlo_chunk"],
    params:
        cfg=config["trade"],
    script:
        "../scripts/trade_montecarlo_chunk.py"


# The Monte Carlo realisations pooled: their table, figure and summary do not depend on the
# design, so a design change does not redo them.
REPORT_EXTRA_RULES["trade"] = ["trade_montecarlo"]


rule trade_montecarlo:
    input:
        montecarlo=expand(
            "results/trade/chunks/montecarlo_{chunk}.json", chunk=TRADE_MC_CHUNKS
        ),
        lib=script_sources("trade_montecarlo.py"),
    output:
        summary="results/trade/montecarlo.json",
        montecarlo="results/trade/montecarlo.csv",
        montecarlo_tex="results/trade/montecarlo.tex",
        fig_montecarlo="results/trade/montecarlo.pdf",
    log:
        "results/logs/trade_montecarlo.log",
    benchmark:
        "results/benchmarks/trade_montecarlo.tsv"
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        **DECLARED_RESOURCES["trade"],
    params:
        cfg=config["trade"],
    script:
        "../scripts/trade_montecarlo.py"


rule trade:
    input:
        chunks=expand("results/trade/chunks/sweep_{chunk}.json", chunk=TRADE_CHUNKS),
        montecarlo="results/trade/montecarlo.json",
        published="workflow/resources/published/trade.csv",
        lib=script_sources("trade.py"),
    output:
        reproduced="results/trade/reproduced.csv",
        ledger="results/trade/ledger.json",
        macros="results/trade/macros.tex",
        headline="results/trade/headline.json",
        sweep="results/trade/sweep.csv",
        mass_table="results/trade/mass_table.csv",
        mass_table_tex="results/trade/mass_table.tex",
        feasible="results/trade/feasible.csv",
        feasible_tex="results/trade/feasible.tex",
        fig_mass="results/trade/mass_vs_spin.pdf",
        fig_region="results/trade/feasible_region.pdf",
        tolerance="results/trade/phase_tolerance.csv",
        tolerance_tex="results/trade/phase_tolerance.tex",
    log:
        "results/logs/trade.log",
    benchmark:
        "results/benchmarks/trade.tsv"
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        **DECLARED_RESOURCES["trade"],
    params:
        cfg=config["trade"],
        constants=config["constants"],
        design=TRADE_DESIGN,
    script:
        "../scripts/trade.py"
