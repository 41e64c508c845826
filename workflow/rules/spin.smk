# Stage `spin`: spin-rate selection from disturbance torques (seed 000 ch. 3, App. B).

from studies.spin_keys import SPIN_SIZING_KEYS, STABILITY_SIZING_KEYS


rule spin:
    input:
        published="workflow/resources/published/spin.csv",
        lib=script_sources("spin.py"),
        ledger_text="paper/ledger/spin.yaml",
        notes_text="paper/notes/spin.yaml",
    output:
        reproduced="results/spin/reproduced.csv",
        ledger="results/spin/ledger.json",
        macros="results/spin/macros.tex",
        headline="results/spin/headline.json",
        selection="results/spin/selection.json",
        precession="results/spin/precession.csv",
        appendix_b_tex="results/spin/appendix_b.tex",
        variants="results/spin/variants.csv",
        precession_search="results/spin/precession_search.csv",
        variants_tex="results/spin/variants.tex",
        study="results/spin/selection_study.csv",
        study_tex="results/spin/selection_study.tex",
        history="results/spin/history.csv",
        fig_3_1="results/spin/fig_3_1_precession.pdf",
        fig_3_2="results/spin/fig_3_2_history.pdf",
        fig_study="results/spin/fig_selection_study.pdf",
        declination="results/spin/declination_study.csv",
        fig_declination="results/spin/fig_declination.pdf",
    log:
        "results/logs/spin.log",
    benchmark:
        "results/benchmarks/spin.tsv"
    # on the chain sizing -> spin -> loads -> members -> (vibration, meteoroids): first
    priority: 30
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg=config["spin"],
        sizing={key: config["sizing"][key] for key in SPIN_SIZING_KEYS},
    script:
        "../scripts/spin.py"


# Spin-stability inertia ratios of the structure as designed: needs the member design, which
# itself needs this stage's selection, so it is a rule of its own after the members stage.
REPORT_EXTRA_RULES["spin"] = ["spin_stability"]


rule spin_stability:
    input:
        members="results/members/members.json",
        selection="results/spin/selection.json",
        # the stability study is a function of the stage's study module (and its imports)
        lib=script_sources("spin_stability.py"),
    output:
        json="results/spin/stability.json",
        csv="results/spin/stability.csv",
        tex="results/spin/stability.tex",
        macros="results/spin/stability_macros.tex",
    log:
        "results/logs/spin_stability.log",
    benchmark:
        "results/benchmarks/spin_stability.tsv"
    conda:
        "../envs/pipeline.yaml"
    params:
        sizing={key: config["sizing"][key] for key in STABILITY_SIZING_KEYS},
    script:
        "../scripts/spin_stability.py"
