# The design part: the user's design (config["design"], from config/design.yaml or make report
# DESIGN=PATH) sized and analysed by the library, beside the source's own design, which is read
# from the reproduction's configuration (studies.design_inputs.SOURCE_KEYS) and so is not re-run
# by a change of the user's design.

from pipeline.configcheck import lookup
from studies.design_inputs import SOURCE_NAME, source_block
from studies.design_settings import DESIGN_SETTINGS_KEYS

# The reproduction's keys the design analysis reads besides the design: physical constants and
# numerical settings (studies.design_settings), each by its dotted name.
DESIGN_SETTINGS = {key: lookup(config, key) for key in DESIGN_SETTINGS_KEYS}
DESIGN_LIBRARY = [
    "studies/design.py",
    "studies/design_inputs.py",
    "studies/design_settings.py",
    "studies/design_structure.py",
    "studies/vibration_design.py",
    "studies/design_environment.py",
    "studies/design_booms.py",
    "studies/meteoroids.py",
    "lss/sizing.py",
    "lss/loads.py",
    "lss/femodal.py",
    "lss/members.py",
    "lss/members_truss.py",
    "lss/vibration.py",
    "lss/meteoroids.py",
    "lss/spin.py",
    "lss/spin_precession.py",
    "lss/booms.py",
    "lss/booms_study.py",
    "lss/booms_stability.py",
]


rule design_source:
    input:
        lib=stage_sources("design", *DESIGN_LIBRARY),
    output:
        analysis="results/design/source/analysis.json",
    log:
        "results/logs/design_source.log",
    benchmark:
        "results/benchmarks/design_source.tsv"
    conda:
        "../envs/pipeline.yaml"
    params:
        design=source_block(config, SOURCE_NAME),
        settings=DESIGN_SETTINGS,
    script:
        "../scripts/design_source.py"


rule design:
    input:
        source=rules.design_source.output.analysis,
        lib=stage_sources("design", *DESIGN_LIBRARY),
    output:
        analysis="results/design/analysis.json",
        macros="results/design/macros.tex",
        inputs_csv="results/design/inputs.csv",
        inputs_tex="results/design/inputs.tex",
        headline_csv="results/design/headline.csv",
        headline_tex="results/design/headline.tex",
    log:
        "results/logs/design.log",
    benchmark:
        "results/benchmarks/design.tsv"
    # the design part's only job on a design change besides the report: first
    priority: 30
    conda:
        "../envs/pipeline.yaml"
    params:
        design=config["design"],
        source=source_block(config, SOURCE_NAME),
        settings=DESIGN_SETTINGS,
    script:
        "../scripts/design.py"
