# Stage vibration: free vibration of the members and of the structure (seed 000 ch. 5).


rule vibration:
    input:
        published="workflow/resources/published/vibration.csv",
        # the thesis's printed chapter 2 and 4 designs (Tables 5-2 and 5-4 against them)
        published_members="workflow/resources/published/members.csv",
        published_sizing="workflow/resources/published/sizing.csv",
        # the members and the spin rate their spin tensions belong to, at which the designed
        # structure spins
        members="results/members/members.json",
        stick="results/sizing/stick_design.json",
        lib=script_sources("vibration.py"),
        ledger_text="paper/ledger/vibration.yaml",
        notes_text="paper/notes/vibration.yaml",
    output:
        reproduced="results/vibration/reproduced.csv",
        ledger="results/vibration/ledger.json",
        macros="results/vibration/macros.tex",
        headline="results/vibration/headline.json",
        table_5_1_csv="results/vibration/table_5_1.csv",
        table_5_1_tex="results/vibration/table_5_1.tex",
        assumptions_csv="results/vibration/table_5_1_assumptions.csv",
        assumptions_tex="results/vibration/table_5_1_assumptions.tex",
        tube_csv="results/vibration/tube_test.csv",
        properties_csv="results/vibration/element_properties.csv",
        properties_tex="results/vibration/element_properties.tex",
        variants_csv="results/vibration/model27_variants.csv",
        variants_tex="results/vibration/model27_variants.tex",
        variants162_csv="results/vibration/model162_variants.csv",
        table_5_3_csv="results/vibration/table_5_3.csv",
        table_5_3_tex="results/vibration/table_5_3.tex",
        table_5_5_csv="results/vibration/table_5_5.csv",
        table_5_5_tex="results/vibration/table_5_5.tex",
        convergence_csv="results/vibration/convergence.csv",
        convergence_tex="results/vibration/convergence.tex",
        fig_convergence="results/vibration/convergence.pdf",
        fig_modes_27="results/vibration/modes_27dof.pdf",
        fig_modes_162="results/vibration/modes_162dof.pdf",
        designed_csv="results/vibration/designed_modes.csv",
        designed_tex="results/vibration/designed_modes.tex",
        designed_members_csv="results/vibration/designed_member_modes.csv",
        fig_spectrum="results/vibration/designed_spectrum.pdf",
        spin_members_csv="results/vibration/spin_members.csv",
        spin_members_tex="results/vibration/spin_members.tex",
    log:
        "results/logs/vibration.log",
    benchmark:
        "results/benchmarks/vibration.tsv"
    # waits on the chain; start it as soon as it is ready
    priority: 10
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    params:
        cfg=config["vibration"],
        wall_m=config["sizing"]["wall_thickness_m"],
        joint_mass_fraction=config["members"]["joint_mass_fraction_1"],
    script:
        "../scripts/vibration.py"
