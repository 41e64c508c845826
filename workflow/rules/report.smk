# Scorecard, provenance and the assembled LaTeX report.


# Small, and the report needs TeX Live: on a cluster they run where Snakemake runs.
localrules:
    scorecard,
    scorecard_page,
    provenance,
    report_format,
    report,
    last_good,


rule scorecard:
    input:
        published=expand("workflow/resources/published/{stage}.csv", stage=STAGES),
        seeds="workflow/resources/seeds.csv",
        reproduced=[
            p for paths in stage_score_parts("reproduced").values() for p in paths
        ],
        ledger=[p for paths in stage_score_parts("ledger").values() for p in paths],
        lib=script_sources("scorecard.py"),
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


# The whole scorecard as a browsable page; off the report's path (it runs beside pdflatex).
rule scorecard_page:
    input:
        csv=rules.scorecard.output.csv,
        ledger=rules.scorecard.output.ledger,
        template="paper/web/scorecard.html.j2",
        lib=script_sources("scorecard_page.py"),
    output:
        html="results/report/scorecard.html",
    log:
        "results/logs/scorecard_page.log",
    benchmark:
        "results/benchmarks/scorecard_page.tsv"
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/scorecard_page.py"


rule provenance:
    input:
        lib=script_sources("provenance.py"),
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
        design_stages=DESIGN_STAGES,
        overridden=REPRODUCTION_OVERRIDES,
    script:
        "../scripts/provenance.py"


# The report's preamble (every package it loads) dumped into a format file: each pdflatex pass
# then starts from it instead of reading the packages again (0.12-0.17 s a pass).
rule report_format:
    input:
        main="paper/report.tex",
    output:
        fmt="results/report/format/report-preamble.fmt",
    log:
        "results/logs/report_format.log",
    benchmark:
        "results/benchmarks/report_format.tsv"
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        epoch=config["report"]["source_date_epoch"],
    shell:
        "SOURCE_DATE_EPOCH={params.epoch} FORCE_SOURCE_DATE=1 TZ=UTC "
        "pdflatex -ini -interaction=nonstopmode -halt-on-error -jobname=report-preamble "
        "-output-directory=$(dirname {output.fmt}) '&pdflatex' mylatexformat.ltx {input.main} "
        "> {log} 2>&1 || {{ tail -n 40 {log} >&2; exit 1; }}"


rule report:
    input:
        main="paper/report.tex",
        fmt=rules.report_format.output.fmt,
        latexmkrc="paper/latexmkrc",
        sections=[
            f"paper/sections/{name}.tex"
            for name in ["introduction", *STAGES, *DESIGN_STAGES]
        ],
        appendices="paper/sections/appendices.tex",
        stages=stage_outputs,
        design=design_outputs,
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
        epoch=report_epoch(),
        build="results/report/build",
    # latexmk reuses its working files; after an interrupted compile they may be truncated (a
    # half-written .aux stops pdflatex), so they are kept only when the last compile finished.
    shell:
        "if [ ! -e {params.build}/.complete ]; then rm -rf {params.build}; fi; "
        "rm -f {params.build}/.complete; "
        "SOURCE_DATE_EPOCH={params.epoch} FORCE_SOURCE_DATE=1 TZ=UTC "
        "TEXFORMATS=$(dirname {input.fmt}): "
        "latexmk -r {input.latexmkrc} -pdf -interaction=nonstopmode -halt-on-error -file-line-error "
        "-pdflatex='pdflatex -fmt=report-preamble %O %S' "
        "-outdir={params.build} {input.main} > {log} 2>&1 "
        "|| {{ tail -n 40 {log} >&2; exit 1; }}; "
        "cp {params.build}/report.pdf {output.pdf}.tmp && mv {output.pdf}.tmp {output.pdf} && "
        "touch {params.build}/.complete"


# The report, its scorecard (CSV and page) and the stages' tables of the last build that reached
# them, copied to results/last-good/: Snakemake deletes a job's outputs when it starts and when
# it fails, the copy it does not know of (pipeline/lastgood.py; the manifest lists the copy).
rule last_good:
    input:
        pdf=rules.report.output.pdf,
        page=rules.scorecard_page.output.html,
        scorecard=rules.scorecard.output,
        stages=stage_outputs,
        design=design_outputs,
        script="workflow/pipeline/lastgood.py",
    output:
        manifest="results/report/last_good.txt",
    log:
        "results/logs/last_good.log",
    benchmark:
        "results/benchmarks/last_good.tsv"
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        python=sys.executable,
    shell:
        "{params.python} {input.script} results/last-good {output.manifest} "
        "{input.pdf} {input.page} {input.scorecard} {input.stages} {input.design} > {log} 2>&1"
