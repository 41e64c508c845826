# Scorecard, provenance and the assembled LaTeX report.


# Small, and the report needs TeX Live: on a cluster they run where Snakemake runs.
localrules:
    scorecard,
    provenance,
    report,


rule scorecard:
    input:
        published=expand("workflow/resources/published/{stage}.csv", stage=STAGES),
        reproduced=[
            p for paths in stage_score_parts("reproduced").values() for p in paths
        ],
        ledger=[p for paths in stage_score_parts("ledger").values() for p in paths],
        lib=lib_sources(),
    output:
        csv="results/scorecard.csv",
        ledger="results/ledger.csv",
        counts="results/report/scorecard_counts.json",
        summary="results/report/scorecard_summary.txt",
        tex="results/report/scorecard.tex",
        by_stage="results/report/scorecard_by_stage.tex",
        ledger_tex="results/report/ledger.tex",
        macros="results/report/scorecard_macros.tex",
    log:
        "results/logs/scorecard.log",
    benchmark:
        "results/benchmarks/scorecard.tsv"
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        stages=STAGES,
        reproduced=stage_score_parts("reproduced"),
        ledgers=stage_score_parts("ledger"),
    script:
        "../scripts/scorecard.py"


rule provenance:
    input:
        lib=lib_sources(),
    output:
        tex="results/report/provenance.tex",
        stages="results/report/stages.tex",
        json="results/report/provenance.json",
    log:
        "results/logs/provenance.log",
    benchmark:
        "results/benchmarks/provenance.tsv"
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        commit=git_describe(),
        versions=package_versions(),
        config=config,
        stages=STAGES,
    script:
        "../scripts/provenance.py"


rule report:
    input:
        main="paper/report.tex",
        latexmkrc="paper/latexmkrc",
        sections=[f"paper/sections/{name}.tex" for name in ["introduction", *STAGES]],
        appendices="paper/sections/appendices.tex",
        stages=stage_outputs,
        scorecard=rules.scorecard.output,
        provenance=rules.provenance.output,
    output:
        pdf="results/report/report.pdf",
    log:
        "results/logs/report.log",
    benchmark:
        "results/benchmarks/report.tsv"
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        epoch=config["report"]["source_date_epoch"],
        build="results/report/build",
    # latexmk reuses its working files; after an interrupted compile they may be truncated (a
    # half-written .aux stops pdflatex), so they are kept only when the last compile finished.
    shell:
        "if [ ! -e {params.build}/.complete ]; then rm -rf {params.build}; fi; "
        "rm -f {params.build}/.complete; "
        "SOURCE_DATE_EPOCH={params.epoch} FORCE_SOURCE_DATE=1 TZ=UTC "
        "latexmk -r {input.latexmkrc} -pdf -interaction=nonstopmode -halt-on-error -file-line-error "
        "-outdir={params.build} {input.main} > {log} 2>&1 "
        "|| {{ tail -n 40 {log} >&2; exit 1; }}; "
        "cp {params.build}/report.pdf {output.pdf}.tmp && mv {output.pdf}.tmp {output.pdf} && "
        "touch {params.build}/.complete"
