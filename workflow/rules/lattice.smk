rule lattice:
    output:
        data=f"{RESULTS}/{{scene}}/lattice/lattice.data",
        rings=f"{RESULTS}/{{scene}}/lattice/rings.csv",
        topology=f"{RESULTS}/{{scene}}/lattice/topology.json",
        picture=report(
            f"{RESULTS}/{{scene}}/lattice/lattice.png",
            caption="../report/lattice.rst",
            category="Lattices",
            subcategory="{scene}",
        ),
    log:
        "logs/{scene}/lattice.log",
    params:
        stage="lattice",
        settings=stage_settings("lattice"),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    conda:
        "../../envs/pamflow.yaml"
    script:
        "../../scripts/build_lattice.py"
