# Stage `pointing`: disturbing torques and pointing errors of large Earth-oriented reflectors
# (seed 003 ch. 1; Appendix C belongs to the `meteoroids` stage).

# The keys of the Appendix F feedback study (rule pointing_feedback, below).
FEEDBACK_PREFIX = "feedback_"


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
        cfg={
            key: value
            for key, value in config["pointing"].items()
            if not key.startswith(FEEDBACK_PREFIX)
        },
    script:
        "../scripts/pointing.py"


# Appendix F (integral feedback) reads only the feedback_* keys and adds no published value: a
# rule of its own, so that changing one re-runs this study, not the chapter. Its two ledger
# entries (output `ledger`) join the stage's in the scorecard.
REPORT_EXTRA_RULES["pointing"] = ["pointing_feedback"]


rule pointing_feedback:
    input:
        lib=lib_sources("lss/pointing_dynamics.py"),
    output:
        feedback="results/pointing/feedback.csv",
        feedback_tex="results/pointing/feedback.tex",
        ledger="results/pointing/feedback_ledger.json",
    log:
        "results/logs/pointing_feedback.log",
    benchmark:
        "results/benchmarks/pointing_feedback.tsv"
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg={
            key: value
            for key, value in config["pointing"].items()
            if key.startswith(FEEDBACK_PREFIX)
        },
    script:
        "../scripts/pointing_feedback.py"
