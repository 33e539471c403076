# Electrostatic actuation: charges on in the settled structure, free motion, shape metrics.
rule actuation:
    input:
        unpack(stage_inputs("actuation")),
    output:
        **stage_outputs("actuation"),
    log:
        rule_log("{scene}", "actuation"),
    benchmark:
        stage_benchmark("actuation")
    conda:
        "../../envs/pamflow.yaml"
    threads: stage_threads("actuation")
    resources:
        mem_mb=stage_mem_mb("actuation"),
        runtime=stage_runtime("actuation"),
    params:
        stage="actuation",
        scene=stage_params("actuation"),
        deck_format=DECK_FORMAT,
    script:
        "../../scripts/run_stage.py"


rule analyse_actuation:
    input:
        **analysis_inputs("actuation"),
    output:
        metrics=analysis_output("actuation", "metrics"),
        times=report(
            analysis_output("actuation", "times"),
            caption="../report/actuation_times.rst",
            category="Actuation",
            subcategory="{scene}",
        ),
        summary=analysis_output("actuation", "summary"),
    log:
        "logs/{scene}/actuation_analysis.log",
    conda:
        "../../envs/pamflow.yaml"
    threads: 1
    resources:
        mem_mb=2000,
    params:
        analysis=config["analysis"],
    script:
        "../../scripts/analyse_actuation.py"


rule actuation_figures:
    input:
        metrics=analysis_output("actuation", "metrics"),
        times=analysis_output("actuation", "times"),
        summary=analysis_output("actuation", "summary"),
        traj=stage_path("{scene}", "actuation", STAGE_FILES["traj"]),
        data=stage_path("{scene}", "lattice", LATTICE_FILES["data"]),
    output:
        plot=report(
            f"{RESULTS}/figures/{{scene}}_actuation.png",
            caption="../report/actuation.rst",
            category="Actuation",
            subcategory="{scene}",
        ),
        movie=report(
            f"{RESULTS}/figures/{{scene}}_actuation.gif",
            caption="../report/actuation_movie.rst",
            category="Actuation",
            subcategory="{scene}",
        ),
    log:
        "logs/{scene}/actuation_figures.log",
    conda:
        "../../envs/pamflow.yaml"
    threads: 1
    resources:
        mem_mb=2000,
    script:
        "../../scripts/actuation_figures.py"
