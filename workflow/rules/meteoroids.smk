# Meteoroid damage to rods (seed 003 ch. 4) and reflector pointing (seed 003 ch. 1 App. C),
# applied to the members designed in this run.


rule meteoroids:
    input:
        members="results/members/members.json",
        published="workflow/resources/published/meteoroids.csv",
        lib=script_sources("meteoroids.py"),
        ledger_text="paper/ledger/meteoroids.yaml",
        notes_text="paper/notes/meteoroids.yaml",
    output:
        reproduced="results/meteoroids/reproduced.csv",
        ledger="results/meteoroids/ledger.json",
        macros="results/meteoroids/macros.tex",
        headline="results/meteoroids/headline.json",
        checks_csv="results/meteoroids/checks.csv",
        checks_tex="results/meteoroids/checks.tex",
        examples_csv="results/meteoroids/examples.csv",
        examples_tex="results/meteoroids/examples.tex",
        reflector_csv="results/meteoroids/reflector.csv",
        reflector_tex="results/meteoroids/reflector.tex",
        structure_csv="results/meteoroids/structure.csv",
        structure_tex="results/meteoroids/structure.tex",
        sensitivity_csv="results/meteoroids/sensitivity.csv",
        fig_probability="results/meteoroids/fracture_probability.pdf",
        fig_sensitivity="results/meteoroids/sensitivity.pdf",
        fig_reflector="results/meteoroids/reflector_pointing.pdf",
    log:
        "results/logs/meteoroids.log",
    benchmark:
        "results/benchmarks/meteoroids.tsv"
    # waits on the chain; start it as soon as it is ready
    priority: 10
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg=config["meteoroids"],
    script:
        "../scripts/meteoroids.py"
