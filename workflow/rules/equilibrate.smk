rule equilibrate:
    input:
        unpack(stage_inputs("equilibrate")),
    output:
        **stage_outputs("equilibrate"),
    log:
        rule_log("{scene}", "equilibrate"),
    benchmark:
        stage_benchmark("equilibrate")
    conda:
        "../../envs/pamflow.yaml"
    threads: stage_threads("equilibrate")
    resources:
        mem_mb=stage_mem_mb("equilibrate"),
        runtime=stage_runtime("equilibrate"),
    params:
        stage="equilibrate",
        scene=stage_params("equilibrate"),
        deck_format=DECK_FORMAT,
    script:
        "../../scripts/run_stage.py"
