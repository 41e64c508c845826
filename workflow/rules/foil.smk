# Seed 003 ch. 3: deployment of folded foil surfaces.

FOIL_DATA = "workflow/resources/foil"


rule foil:
    input:
        a1=f"{FOIL_DATA}/table_a1_first_test_recorded.csv",
        a3_loads=f"{FOIL_DATA}/table_a3_second_test_loads.csv",
        a3_heights=f"{FOIL_DATA}/table_a3_second_test_fold_height_loaded.csv",
        a4_angles=f"{FOIL_DATA}/table_a4_second_test_fold_angle_loaded.csv",
        a3_ocr=f"{FOIL_DATA}/table_a3_ocr_fold_height_columns.csv",
        a4_ocr=f"{FOIL_DATA}/table_a4_ocr_fold_angle_columns.csv",
        a8=f"{FOIL_DATA}/table_a8_third_test_recorded.csv",
        b1=f"{FOIL_DATA}/table_b1_square_recorded.csv",
        b2=f"{FOIL_DATA}/table_b2_square_derived.csv",
        b3=f"{FOIL_DATA}/table_b3_square_area.csv",
        b4=f"{FOIL_DATA}/table_b4_wrinkle_test_lengths.csv",
        b5=f"{FOIL_DATA}/table_b5_wrinkle_heights.csv",
        published="workflow/resources/published/foil.csv",
        lib=script_sources("foil.py"),
        ledger_text="paper/ledger/foil.yaml",
        notes_text="paper/notes/foil.yaml",
    output:
        reproduced="results/foil/reproduced.csv",
        ledger="results/foil/ledger.json",
        macros="results/foil/macros.tex",
        headline="results/foil/headline.json",
        derived="results/foil/derived_tables.csv",
        summary_csv="results/foil/derived_summary.csv",
        summary_tex="results/foil/derived_summary.tex",
        fit_csv="results/foil/deployment_law.csv",
        fit_tex="results/foil/deployment_law.tex",
        model_csv="results/foil/model_vs_third_test.csv",
        model_tex="results/foil/model_vs_third_test.tex",
        fig2="results/foil/fig2_rms_fold_height.pdf",
        fig4="results/foil/fig4_extension.pdf",
        fig5="results/foil/fig5_fold_height.pdf",
        fig6_7="results/foil/fig6_7_square_deployment.pdf",
        fig_a6_a7="results/foil/figA6_A7_relative_contraction.pdf",
        fig_a12="results/foil/figA12_fold_height_near_deployment.pdf",
        fig_law="results/foil/fig_deployment_law.pdf",
        fig_hinge="results/foil/fig_hinge_angle.pdf",
    log:
        "results/logs/foil.log",
    benchmark:
        "results/benchmarks/foil.tsv"
    # a long job with no upstream: start it early so that it does not end the build
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg=config["foil"],
    script:
        "../scripts/foil.py"
