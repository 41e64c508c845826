# Stage loads: thruster loads on the nine-mass model (seed 000 Sec. 4.3, App. C).


rule loads:
    input:
        stick_design="results/sizing/stick_design.json",
        spin="results/spin/selection.json",
        published="workflow/resources/published/loads.csv",
        c11_printed="workflow/resources/loads/table_c11_printed.csv",
        lib=script_sources("loads.py"),
        ledger_text="paper/ledger/loads.yaml",
        notes_text="paper/notes/loads.yaml",
    output:
        reproduced="results/loads/reproduced.csv",
        ledger="results/loads/ledger.json",
        macros="results/loads/macros.tex",
        headline="results/loads/headline.json",
        design="results/loads/design_loads.json",
        nodes="results/loads/nodes.csv",
        members="results/loads/member_loads.csv",
        nodal_loads="results/loads/nodal_loads.csv",
        influence="results/loads/influence.csv",
        worst="results/loads/worst_cases.csv",
        envelope="results/loads/envelope_by_count.csv",
        summary="results/loads/worst_by_type.csv",
        members_tex="results/loads/member_loads.tex",
        summary_tex="results/loads/worst_by_type.tex",
        figure_governing="results/loads/governing_cases.pdf",
        figure_envelope="results/loads/envelope.pdf",
    log:
        "results/logs/loads.log",
    benchmark:
        "results/benchmarks/loads.tsv"
    # on the chain sizing -> spin -> loads -> members -> (vibration, meteoroids): first
    priority: 30
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg=config["loads"],
    script:
        "../scripts/loads.py"
