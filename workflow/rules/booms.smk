# Flatley (seed 001): equilibrium shapes of the Radio Astronomy Explorer booms in orbit.


rule booms:
    input:
        published="workflow/resources/published/booms.csv",
        lib=script_sources("booms.py"),
        ledger_text="paper/ledger/booms.yaml",
        notes_text="paper/notes/booms.yaml",
    output:
        reproduced="results/booms/reproduced.csv",
        ledger="results/booms/ledger.json",
        macros="results/booms/macros.tex",
        headline="results/booms/headline.json",
        booms_csv="results/booms/booms.csv",
        booms_tex="results/booms/booms.tex",
        cases_csv="results/booms/cases.csv",
        cases_tex="results/booms/cases.tex",
        checks_csv="results/booms/checks.csv",
        checks_tex="results/booms/checks.tex",
        stability_tex="results/booms/stability.tex",
        appendix_csv="results/booms/appendix_a.csv",
        appendix_tex="results/booms/appendix_a.tex",
        sweeps_csv="results/booms/sweeps.csv",
        branch_csv="results/booms/load_branch.csv",
        search_csv="results/booms/equilibrium_search.csv",
        fig_shapes="results/booms/shapes.pdf",
        fig_sweeps="results/booms/sweeps.pdf",
        fig_branch="results/booms/load_branch.pdf",
    log:
        "results/logs/booms.log",
    benchmark:
        "results/benchmarks/booms.tsv"
    # a long job with no upstream: start it early so that it does not end the build
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg=config["booms"],
    script:
        "../scripts/booms.py"
