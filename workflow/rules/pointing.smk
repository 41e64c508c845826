# Stage `pointing`: disturbing torques and pointing errors of large Earth-oriented reflectors
# (seed 003 ch. 1; Appendix C belongs to the `meteoroids` stage).


rule pointing:
    input:
        published="workflow/resources/published/pointing.csv",
        atmosphere="workflow/resources/pointing/ussa1976_density.csv",
        lib=lib_sources("lss/pointing.py", "lss/pointing_dynamics.py"),
    output:
        reproduced="results/pointing/reproduced.csv",
        ledger="results/pointing/ledger.json",
        macros="results/pointing/macros.tex",
        headline="results/pointing/headline.json",
        coefficients="results/pointing/coefficients.csv",
        coefficients_tex="results/pointing/coefficients.tex",
        moments="results/pointing/moments.csv",
        moments_tex="results/pointing/moments.tex",
        atmosphere="results/pointing/atmosphere.csv",
        atmosphere_tex="results/pointing/atmosphere.tex",
        omega="results/pointing/omega.csv",
        feeds="results/pointing/feeds.csv",
        feeds_tex="results/pointing/feeds.tex",
        participation="results/pointing/participation.csv",
        participation_tex="results/pointing/participation.tex",
        damping="results/pointing/damping.csv",
        damping_tex="results/pointing/damping.tex",
        feedback="results/pointing/feedback.csv",
        feedback_tex="results/pointing/feedback.tex",
        thermal="results/pointing/thermal.csv",
        thermal_tex="results/pointing/thermal.tex",
        fig_1="results/pointing/fig_1_pressures.pdf",
        fig_3_5="results/pointing/fig_3_5_pitch.pdf",
        fig_4="results/pointing/fig_4_anchor.pdf",
        fig_d1="results/pointing/fig_d1_rigid_modes.pdf",
        fig_e="results/pointing/fig_e_cable.pdf",
        fig_mathieu="results/pointing/fig_mathieu.pdf",
    log:
        "results/logs/pointing.log",
    benchmark:
        "results/benchmarks/pointing.tsv"
    # a long job with no upstream: start it early so that it does not end the build
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg=config["pointing"],
    script:
        "../scripts/pointing.py"
