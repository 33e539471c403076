rule protocol_figure:
    input:
        curve=f"{RESULTS}/{{scene}}/{{protocol}}/stress_strain.csv",
        summary=f"{RESULTS}/{{scene}}/{{protocol}}/summary.json",
    output:
        report(
            f"{RESULTS}/figures/{{scene}}_{{protocol}}.png",
            caption="../report/protocol.rst",
            category="Stress-strain",
            subcategory="{scene}",
        ),
    log:
        "logs/{scene}/{protocol}_figure.log",
    wildcard_constraints:
        protocol="compression|shear",
    params:
        kind="protocol",
    threads: 1
    conda:
        "../../envs/pamflow.yaml"
    script:
        "../../scripts/make_figure.py"


rule snapshots:
    input:
        traj=f"{RESULTS}/{{scene}}/{{protocol}}/traj.dcd",
        thermo=f"{RESULTS}/{{scene}}/{{protocol}}/thermo.csv",
        data=f"{RESULTS}/{{scene}}/lattice/lattice.data",
    output:
        report(
            f"{RESULTS}/figures/{{scene}}_{{protocol}}_snapshots.png",
            caption="../report/snapshots.rst",
            category="Snapshots",
            subcategory="{scene}",
        ),
    log:
        "logs/{scene}/{protocol}_snapshots.log",
    wildcard_constraints:
        protocol="compression|shear",
    params:
        kind="snapshots",
    threads: 1
    conda:
        "../../envs/pamflow.yaml"
    script:
        "../../scripts/make_figure.py"


rule composite_figure:
    input:
        composite_inputs,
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
    params:
        kind=lambda wc: wc.figure,
        selection=lambda wc: config["figures"][wc.figure],
    threads: 1
    conda:
        "../../envs/pamflow.yaml"
    script:
        "../../scripts/make_figure.py"
