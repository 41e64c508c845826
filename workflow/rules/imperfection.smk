# Appendix A of seed 000: displacement error of a beam with an imperfect bending stiffness.

IMPERFECTION = "results/imperfection"


rule imperfection:
    input:
        published="workflow/resources/published/imperfection.csv",
        lib=script_sources("imperfection.py"),
        ledger_text="paper/ledger/imperfection.yaml",
        notes_text="paper/notes/imperfection.yaml",
    output:
        reproduced=f"{IMPERFECTION}/reproduced.csv",
        ledger=f"{IMPERFECTION}/ledger.json",
        macros=f"{IMPERFECTION}/macros.tex",
        headline=f"{IMPERFECTION}/headline.json",
        coefficients=f"{IMPERFECTION}/error_coefficients.json",
        alpha_sweep=f"{IMPERFECTION}/alpha_sweep.csv",
        step_table_csv=f"{IMPERFECTION}/step_table.csv",
        step_table_tex=f"{IMPERFECTION}/step_table.tex",
        sine_table_csv=f"{IMPERFECTION}/sine_table.csv",
        sine_table_tex=f"{IMPERFECTION}/sine_table.tex",
        delta_sweep=f"{IMPERFECTION}/delta_sweep.csv",
        distribution_csv=f"{IMPERFECTION}/worst_distribution.csv",
        distribution_tex=f"{IMPERFECTION}/worst_distribution.tex",
        fig_2_1=f"{IMPERFECTION}/fig_2_1_step_stiffness.pdf",
        fig_a01=f"{IMPERFECTION}/fig_A01_ss_step.pdf",
        fig_a02=f"{IMPERFECTION}/fig_A02_clamped_step_1.pdf",
        fig_a03=f"{IMPERFECTION}/fig_A03_clamped_step_2.pdf",
        fig_a04=f"{IMPERFECTION}/fig_A04_clamped_step_3.pdf",
        fig_a05=f"{IMPERFECTION}/fig_A05_clamped_step_4.pdf",
        fig_a06=f"{IMPERFECTION}/fig_A06_sine_stiffness.pdf",
        fig_a07=f"{IMPERFECTION}/fig_A07_clamped_sine_1.pdf",
        fig_a08=f"{IMPERFECTION}/fig_A08_clamped_sine_2.pdf",
        fig_a09=f"{IMPERFECTION}/fig_A09_clamped_sine_3.pdf",
        fig_a10=f"{IMPERFECTION}/fig_A10_clamped_sine_4.pdf",
        fig_alpha_sweep=f"{IMPERFECTION}/fig_alpha_sweep.pdf",
        fig_sine_delta=f"{IMPERFECTION}/fig_sine_delta.pdf",
    log:
        "results/logs/imperfection.log",
    benchmark:
        "results/benchmarks/imperfection.tsv"
    # a long job with no upstream: start it early so that it does not end the build
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg=config["imperfection"],
    script:
        "../scripts/imperfection.py"
