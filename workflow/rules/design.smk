# The design part: a design sized and analysed by the library, part by part, for two cases:
# `yours`, the design given to the build (config["design"]: config/design.yaml, or make report
# DESIGN=PATH), and `source`, the source's own design, read from the reproduction's inputs
# (studies.design_inputs.SOURCE_KEYS). Each part's params carry only the design sections and
# the reproduction keys it reads (studies.design_settings), so a design change re-runs the
# parts that read it, and never the source's case or the reproduction.


wildcard_constraints:
    case="source|yours",


rule design_structure:
    input:
        lib=script_sources("design_structure.py"),
    output:
        structure="results/design/{case}/structure.json",
        # the free vibration reads nothing but the structure's interfaces: one job, not a
        # second process on the chain of every structural change
        vibration="results/design/{case}/vibration.json",
    log:
        "results/logs/design_structure_{case}.log",
    benchmark:
        "results/benchmarks/design_structure_{case}.tsv"
    priority: 30
    conda:
        "../envs/pipeline.yaml"
    params:
        design=design_part("structure"),
        settings=settings_of(*STRUCTURE_CONFIG_KEYS, *DESIGNED_CONFIG_KEYS),
    script:
        "../scripts/design_structure.py"


rule design_environment:
    input:
        structure=STRUCTURE_OF_CASE,
        lib=script_sources("design_environment.py"),
    output:
        environment="results/design/{case}/environment.json",
    log:
        "results/logs/design_environment_{case}.log",
    benchmark:
        "results/benchmarks/design_environment_{case}.tsv"
    conda:
        "../envs/pipeline.yaml"
    params:
        design=design_part("environment"),
        settings=settings_of(*METEOROID_CONFIG_KEYS, *POINTING_CONFIG_KEYS),
    script:
        "../scripts/design_environment.py"


rule design_booms:
    input:
        lib=script_sources("design_booms.py"),
    output:
        booms="results/design/{case}/booms.json",
    log:
        "results/logs/design_booms_{case}.log",
    benchmark:
        "results/benchmarks/design_booms_{case}.tsv"
    conda:
        "../envs/pipeline.yaml"
    params:
        design=design_part("booms"),
        settings=settings_of(*BOOM_CONFIG_KEYS),
    script:
        "../scripts/design_booms.py"


rule design:
    input:
        **{f"source_{part}": f"results/design/source/{part}.json" for part in PARTS},
        **{
            f"yours_{part}": f"results/design/{part_case(part)}/{part}.json"
            for part in PARTS
        },
        lib=script_sources("design.py"),
    output:
        macros="results/design/macros.tex",
        inputs_csv="results/design/inputs.csv",
        inputs_tex="results/design/inputs.tex",
        headline_csv="results/design/headline.csv",
        headline_tex="results/design/headline.tex",
    log:
        "results/logs/design.log",
    benchmark:
        "results/benchmarks/design.tsv"
    conda:
        "../envs/pipeline.yaml"
    params:
        design=config["design"],
        source=DESIGN_CASES["source"],
    script:
        "../scripts/design.py"
