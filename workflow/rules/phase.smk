# Stage `phase`: phase errors and antenna performance (seed 003 ch. 2).

# Read only by the surface-requirements study (rule phase_requirements, below).
from studies.phase_keys import REQUIREMENT_KEYS as PHASE_REQUIREMENT_KEYS


rule phase:
    input:
        published="workflow/resources/published/phase.csv",
        lib=script_sources("phase.py"),
        ledger_text="paper/ledger/phase.yaml",
        notes_text="paper/notes/phase.yaml",
    output:
        reproduced="results/phase/reproduced.csv",
        ledger="results/phase/ledger.json",
        macros="results/phase/macros.tex",
        headline="results/phase/headline.json",
        table_one_csv="results/phase/table_one.csv",
        table_one_tex="results/phase/table_one.tex",
        patterns_csv="results/phase/patterns.csv",
        accuracy_csv="results/phase/expansion_accuracy.csv",
        accuracy_tex="results/phase/expansion_accuracy.tex",
        mainlobe_csv="results/phase/mainlobe_gain.csv",
        losses_csv="results/phase/surface_losses.csv",
        losses_tex="results/phase/surface_losses.tex",
        sidelobes_csv="results/phase/sidelobe_increment.csv",
        array_csv="results/phase/array_patterns.csv",
        array_checks="results/phase/array_checks.json",
        ruze_csv="results/phase/ruze.csv",
        ruze_summary_tex="results/phase/ruze.tex",
        equation_checks="results/phase/equation_checks.json",
        spherical_csv="results/phase/spherical_eq37.csv",
        spherical_tex="results/phase/spherical_eq37.tex",
        fig_overall="results/phase/fig2to5_overall_errors.pdf",
        fig6="results/phase/fig6_scallop.pdf",
        fig_array="results/phase/fig7to8_square_array.pdf",
        fig_gain="results/phase/fig9to10_gain_sidelobes.pdf",
        fig_ruze="results/phase/fig_ruze.pdf",
    log:
        "results/logs/phase.log",
    benchmark:
        "results/benchmarks/phase.tsv"
    # a long job with no upstream: start it early so that it does not end the build
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg={
            key: value
            for key, value in config["phase"].items()
            if key not in PHASE_REQUIREMENT_KEYS
        },
    script:
        "../scripts/phase.py"


# The surface-accuracy requirements (sec. 6) are the only study that reads the requirement
# limits: a rule of its own, so that changing a limit re-runs this study and not the chapter.
REPORT_EXTRA_RULES["phase"] = ["phase_requirements"]


rule phase_requirements:
    input:
        lib=script_sources("phase_requirements.py"),
    output:
        requirements_csv="results/phase/surface_requirements.csv",
        requirements_tex="results/phase/surface_requirements.tex",
        macros="results/phase/requirements_macros.tex",
    log:
        "results/logs/phase_requirements.log",
    benchmark:
        "results/benchmarks/phase_requirements.tsv"
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg=config["phase"],
    script:
        "../scripts/phase_requirements.py"
