rule lattice:
    output:
        data=stage_path("{scene}", "lattice", LATTICE_FILES["data"]),
        rings=stage_path("{scene}", "lattice", LATTICE_FILES["rings"]),
        topology=stage_path("{scene}", "lattice", LATTICE_FILES["topology"]),
        picture=report(
            stage_path("{scene}", "lattice", LATTICE_FILES["picture"]),
            caption="../report/lattice.rst",
            category="Lattices",
            subcategory="{scene}",
        ),
    log:
        rule_log("{scene}", "lattice"),
    conda:
        "../../envs/pamflow.yaml"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    params:
        stage="lattice",
        scene=stage_params("lattice"),
    script:
        "../../scripts/build_lattice.py"
