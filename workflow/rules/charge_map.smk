# The d/R x charge stiffening map (config 'charge_map'): `snakemake --cores 2 charge_map`.
# Its runs are scenes named cmap_<topology>_<cells>_dR<d/R>_G<group>_r<k>, run by the
# ordinary rules; `charge_map_planned` plans the same map at planned_cells (e.g. for SLURM).


rule charge_map:
    input:
        unpack(charge_map_inputs(planned=False)),
    output:
        table=report(
            f"{RESULTS}/charge_map/charge_map.csv",
            caption="../report/charge_map.rst",
            category="d/R x charge map",
        ),
        plot=report(
            f"{RESULTS}/charge_map/charge_map.png",
            caption="../report/charge_map.rst",
            category="d/R x charge map",
        ),
    log:
        "logs/charge_map/charge_map.log",
    conda:
        "../../envs/pamflow.yaml"
    threads: 1
    resources:
        mem_mb=2000,
    params:
        points=charge_map_points(config, planned=False),
        shared=sweep_shared(charge_map_points(config, planned=False)),
        r2_min=config["analysis"]["poor_fit_r2"],
    script:
        "../../scripts/charge_map.py"


rule charge_map_planned:
    input:
        unpack(charge_map_inputs(planned=True)),
    output:
        table=f"{RESULTS}/charge_map/charge_map_planned.csv",
        plot=f"{RESULTS}/charge_map/charge_map_planned.png",
    log:
        "logs/charge_map/charge_map_planned.log",
    conda:
        "../../envs/pamflow.yaml"
    threads: 1
    resources:
        mem_mb=2000,
    params:
        points=charge_map_points(config, planned=True),
        shared=sweep_shared(charge_map_points(config, planned=True)),
        r2_min=config["analysis"]["poor_fit_r2"],
    script:
        "../../scripts/charge_map.py"
