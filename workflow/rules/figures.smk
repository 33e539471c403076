rule protocol_figure:
    input:
        unpack(ensemble_curves),
    output:
        report(
            f"{RESULTS}/figures/{{ensemble}}_{{protocol}}.png",
            caption="../report/protocol.rst",
            category="Stress-strain",
            subcategory="{ensemble}",
        ),
    log:
        "logs/{ensemble}/{protocol}_figure.log",
    wildcard_constraints:
        protocol="compression|shear",
        ensemble=ENSEMBLE_PATTERN,
    conda:
        "../../envs/pamflow.yaml"
    threads: 1
    params:
        kind="protocol",
    script:
        "../../scripts/make_figure.py"


rule snapshots:
    input:
        unpack(first_replica_files),
    output:
        report(
            f"{RESULTS}/figures/{{ensemble}}_{{protocol}}_snapshots.png",
            caption="../report/snapshots.rst",
            category="Snapshots",
            subcategory="{ensemble}",
        ),
    log:
        "logs/{ensemble}/{protocol}_snapshots.log",
    wildcard_constraints:
        protocol="compression|shear",
        ensemble=ENSEMBLE_PATTERN,
    conda:
        "../../envs/pamflow.yaml"
    threads: 1
    params:
        kind="snapshots",
        scene=lambda wc: ENSEMBLES[wc.ensemble][0].name,
    script:
        "../../scripts/make_figure.py"


rule composite_figure:
    input:
        unpack(composite_inputs),
    output:
        report(
            f"{RESULTS}/figures/{{figure}}.png",
            caption="../report/composite.rst",
            category="Paper figures",
        ),
    log:
        "logs/{figure}.log",
    wildcard_constraints:
        figure="figure2|figure3",
    conda:
        "../../envs/pamflow.yaml"
    threads: 1
    params:
        kind=lambda wc: wc.figure,
        selection=lambda wc: config["figures"][wc.figure],
    script:
        "../../scripts/make_figure.py"
