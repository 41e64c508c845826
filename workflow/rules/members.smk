# Members stage (seed 000 sec. 4.4): truss-column cross and diagonal members, Kevlar cords,
# mass budget; writes results/members/members.json for the vibration and meteoroid stages.


rule members:
    input:
        loads="results/loads/design_loads.json",
        stick="results/sizing/stick_design.json",
        published="workflow/resources/published/members.csv",
        # the printed sec. 4.3.2 compressions that sec. 4.4 multiplies by its load factor
        published_loads="workflow/resources/published/loads.csv",
        lib=script_sources("members.py"),
        ledger_text="paper/ledger/members.yaml",
        notes_text="paper/notes/members.yaml",
        macros_text="paper/macros/members.yaml",
    output:
        members="results/members/members.json",
        reproduced="results/members/reproduced.csv",
        ledger="results/members/ledger.json",
        macros="results/members/macros.tex",
        headline="results/members/headline.json",
        designs_csv="results/members/designs.csv",
        designs_tex="results/members/designs.tex",
        compare_csv="results/members/compare.csv",
        compare_tex="results/members/compare.tex",
        curves_csv="results/members/mass_vs_bays.csv",
        budget_csv="results/members/mass_budget.csv",
        budget_tex="results/members/mass_budget.tex",
        alternatives_csv="results/members/load_conventions.csv",
        fig_cross="results/members/cross_mass_vs_bays.pdf",
        fig_diagonal="results/members/diagonal_mass_vs_bays.pdf",
        fig_phi="results/members/mass_vs_phi.pdf",
        phi_csv="results/members/mass_vs_phi.csv",
        properties_csv="results/members/properties.csv",
        properties_tex="results/members/properties.tex",
    log:
        "results/logs/members.log",
    benchmark:
        "results/benchmarks/members.tsv"
    # on the chain sizing -> spin -> loads -> members -> (vibration, meteoroids): first
    priority: 30
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg=config["members"],
    script:
        "../scripts/members.py"
