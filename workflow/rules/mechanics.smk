rule compression:
    input:
        unpack(stage_inputs("compression")),
    output:
        **stage_outputs("compression"),
    log:
        rule_log("{scene}", "compression"),
    benchmark:
        stage_benchmark("compression")
    conda:
        "../../envs/pamflow.yaml"
    threads: stage_threads("compression")
    resources:
        mem_mb=stage_mem_mb("compression"),
        runtime=stage_runtime("compression"),
    params:
        stage="compression",
        scene=stage_params("compression"),
        deck_format=DECK_FORMAT,
    script:
        "../../scripts/run_stage.py"


rule shear:
    input:
        unpack(stage_inputs("shear")),
    output:
        **stage_outputs("shear"),
    log:
        rule_log("{scene}", "shear"),
    benchmark:
        stage_benchmark("shear")
    conda:
        "../../envs/pamflow.yaml"
    threads: stage_threads("shear")
    resources:
        mem_mb=stage_mem_mb("shear"),
        runtime=stage_runtime("shear"),
    params:
        stage="shear",
        scene=stage_params("shear"),
        deck_format=DECK_FORMAT,
    script:
        "../../scripts/run_stage.py"
