rule analyse:
    input:
        **analysis_inputs("{protocol}"),
    output:
        curve=analysis_output("{protocol}", "curve"),
        shape=analysis_output("{protocol}", "shape"),
        summary=analysis_output("{protocol}", "summary"),
    log:
        "logs/{scene}/{protocol}_analysis.log",
    wildcard_constraints:
        protocol="compression|shear",
    conda:
        "../../envs/pamflow.yaml"
    threads: 1
    resources:
        mem_mb=2000,
    params:
        analysis=config["analysis"],
        scene=lambda wc: scene_params(ALL_SCENES[wc.scene].stage_view(wc.protocol)),
    script:
        "../../scripts/analyse_protocol.py"


rule tables:
    input:
        summaries=all_summaries(),
    output:
        moduli=report(
            f"{RESULTS}/tables/moduli.csv",
            caption="../report/moduli.rst",
            category="Tables",
        ),
        summary=report(
            f"{RESULTS}/tables/summary.csv",
            caption="../report/summary.rst",
            category="Tables",
        ),
        stiffening=report(
            f"{RESULTS}/tables/stiffening.csv",
            caption="../report/stiffening.rst",
            category="Tables",
        ),
    log:
        "logs/tables.log",
    conda:
        "../../envs/pamflow.yaml"
    threads: 1
    params:
        figure3=config["figures"].get("figure3", {}),
        r2_min=config["analysis"]["poor_fit_r2"],
    script:
        "../../scripts/make_tables.py"
