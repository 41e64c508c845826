# Stage `pointing`: disturbing torques and pointing errors of large Earth-oriented reflectors
# (seed 003 ch. 1; Appendix C belongs to the `meteoroids` stage).

# The keys each rule passes its study: one declaration (studies/pointing_keys.py), so that
# changing a key re-runs only the rules that read it.
from studies.pointing_keys import rule_block


rule pointing:
    input:
        published="workflow/resources/published/pointing.csv",
        atmosphere="workflow/resources/pointing/ussa1976_density.csv",
        atmosphere_fit="workflow/resources/pointing/ussa1976_density_fit.csv",
        lib=script_sources("pointing.py"),
        ledger_text="paper/ledger/pointing.yaml",
        notes_text="paper/notes/pointing.yaml",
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
        thermal="results/pointing/thermal.csv",
        thermal_tex="results/pointing/thermal.tex",
        fig_1="results/pointing/fig_1_pressures.pdf",
        fig_3_5="results/pointing/fig_3_5_pitch.pdf",
        fig_4="results/pointing/fig_4_anchor.pdf",
    log:
        "results/logs/pointing.log",
    benchmark:
        "results/benchmarks/pointing.tsv"
    # a long job with no upstream: start it early so that it does not end the build
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg=rule_block(config["pointing"], "pointing"),
        constants=config["constants"],
    script:
        "../scripts/pointing.py"


# Chapter 4 (expelled mass, stored momentum, control surfaces, solar panels, magnetic loops) is
# the only reader of its own keys (CONTROL_KEYS of studies/pointing_keys.py): a rule of its own,
# so that changing one (the mission length, say) re-runs this study, not the chapter. Its
# reproduced values, ledger entries and macros join the chapter's.
REPORT_EXTRA_RULES["pointing"] = [
    "pointing_control",
    "pointing_stability",
    "pointing_feedback",
]


rule pointing_control:
    input:
        published="workflow/resources/published/pointing.csv",
        lib=script_sources("pointing_control.py"),
        ledger_text="paper/ledger/pointing_control.yaml",
        notes_text="paper/notes/pointing_control.yaml",
    output:
        reproduced="results/pointing/control_reproduced.csv",
        ledger="results/pointing/control_ledger.json",
        macros="results/pointing/control_macros.tex",
    log:
        "results/logs/pointing_control.log",
    benchmark:
        "results/benchmarks/pointing_control.tsv"
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg=rule_block(config["pointing"], "pointing_control"),
    script:
        "../scripts/pointing_control.py"


# The attitude-stability appendices (the rigid-body map of App. D, the Mathieu chart of Sec. 5.1,
# the anchor-cable dynamics of App. E) are the only readers of their own keys (STABILITY_KEYS) and need nothing of
# the orbit: a rule of their own, which also lets the chapter and them run side by side.


rule pointing_stability:
    input:
        published="workflow/resources/published/pointing.csv",
        lib=script_sources("pointing_stability.py"),
        ledger_text="paper/ledger/pointing_stability.yaml",
        notes_text="paper/notes/pointing_stability.yaml",
    output:
        reproduced="results/pointing/stability_reproduced.csv",
        ledger="results/pointing/stability_ledger.json",
        macros="results/pointing/stability_macros.tex",
        headline="results/pointing/stability_headline.json",
        participation="results/pointing/participation.csv",
        participation_tex="results/pointing/participation.tex",
        damping="results/pointing/damping.csv",
        damping_tex="results/pointing/damping.tex",
        fig_d1="results/pointing/fig_d1_rigid_modes.pdf",
        fig_e="results/pointing/fig_e_cable.pdf",
        fig_mathieu="results/pointing/fig_mathieu.pdf",
    log:
        "results/logs/pointing_stability.log",
    benchmark:
        "results/benchmarks/pointing_stability.tsv"
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg=rule_block(config["pointing"], "pointing_stability"),
    script:
        "../scripts/pointing_stability.py"


# Appendix F (integral feedback) reads only the feedback_* keys and adds no published value: a
# rule of its own, so that changing one re-runs this study, not the chapter. Its two ledger
# entries (output `ledger`) join the stage's in the scorecard.


rule pointing_feedback:
    input:
        lib=script_sources("pointing_feedback.py"),
        ledger_text="paper/ledger/pointing_feedback.yaml",
    output:
        feedback="results/pointing/feedback.csv",
        feedback_tex="results/pointing/feedback.tex",
        macros="results/pointing/feedback_macros.tex",
        ledger="results/pointing/feedback_ledger.json",
    log:
        "results/logs/pointing_feedback.log",
    benchmark:
        "results/benchmarks/pointing_feedback.tsv"
    priority: 20
    conda:
        "../envs/pipeline.yaml"
    params:
        cfg=rule_block(config["pointing"], "pointing_feedback"),
    script:
        "../scripts/pointing_feedback.py"
