# Only charged scenes ask for this rule's outputs (uncharged scenes have no charge stage).
rule charge:
    input:
        unpack(stage_inputs("charge")),
    output:
        **stage_outputs("charge"),
    log:
        rule_log("{scene}", "charge"),
    benchmark:
        stage_benchmark("charge")
    conda:
        "../../envs/pamflow.yaml"
    threads: stage_threads("charge")
    resources:
        mem_mb=stage_mem_mb("charge"),
        runtime=stage_runtime("charge"),
    params:
        stage="charge",
        scene=stage_params("charge"),
        deck_format=DECK_FORMAT,
    script:
        "../../scripts/run_stage.py"
