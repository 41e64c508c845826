# Stage `sizing`: antenna sticks sized for displacement accuracy (seed 000 ch. 2, sec. 4.2).


rule sizing:
    input:
        published="workflow/resources/published/sizing.csv",
        selection="results/spin/selection.json",
        lib=script_sources("sizing.py"),
        ledger_text="paper/ledger/sizing.yaml",
        notes_text="paper/notes/sizing.yaml",
    output:
        reproduced="results/sizing/reproduced.csv",
        ledger="results/sizing/ledger.json",
        macros="results/sizing/macros.tex",
        headline="results/sizing/headline.json",
        stick_design="results/sizing/stick_design.json",
        designs="results/sizing/designs.csv",
        designs_fixed_point="results/sizing/designs_fixed_point.csv",
        designs_consistent="results/sizing/designs_consistent.csv",
        table_2_1="results/sizing/table_2_1.tex",
        table_2_2="results/sizing/table_2_2.tex",
        section_4_2="results/sizing/section_4_2.csv",
        section_4_2_tex="results/sizing/section_4_2.tex",
        variants="results/sizing/variants.csv",
        variants_tex="results/sizing/variants.tex",
        segments="results/sizing/segments.csv",
        segments_tex="results/sizing/segments.tex",
        fig_2_2="results/sizing/fig_2_2_gyration.pdf",
        fig_2_4="results/sizing/fig_2_4_tube_mass.pdf",
        fig_2_5="results/sizing/fig_2_5_truss_mass.pdf",
        fig_mass_ratio="results/sizing/fig_mass_ratio.pdf",
        fig_segments="results/sizing/fig_segments.pdf",
    log:
        "results/logs/sizing.log",
    benchmark:
        "results/benchmarks/sizing.tsv"
    # on the chain sizing -> spin -> loads -> members -> (vibration, meteoroids): first
    priority: 30
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg=config["sizing"],
    script:
        "../scripts/sizing.py"
