# Convergence in sample size (config 'convergence'): `snakemake --cores 2 convergence`.
# Its runs are scenes named conv_<topology>_<size>_<role>_r<k>, run by the ordinary rules;
# `convergence_planned` adds the planned (larger) sizes, e.g. for a SLURM dry run.


rule convergence:
    input:
        unpack(convergence_inputs(planned=False)),
    output:
        table=report(
            f"{RESULTS}/convergence/convergence.csv",
            caption="../report/convergence.rst",
            category="Convergence in sample size",
        ),
        plot=report(
            f"{RESULTS}/convergence/convergence.png",
            caption="../report/convergence.rst",
            category="Convergence in sample size",
        ),
    log:
        "logs/convergence/convergence.log",
    conda:
        "../../envs/pamflow.yaml"
    threads: 1
    resources:
        mem_mb=2000,
    params:
        points=convergence_points(config, planned=False),
        shared=sweep_shared(convergence_points(config, planned=False)),
        r2_min=config["analysis"]["poor_fit_r2"],
    script:
        "../../scripts/convergence.py"


rule convergence_planned:
    input:
        unpack(convergence_inputs(planned=True)),
    output:
        table=f"{RESULTS}/convergence/convergence_planned.csv",
        plot=f"{RESULTS}/convergence/convergence_planned.png",
    log:
        "logs/convergence/convergence_planned.log",
    conda:
        "../../envs/pamflow.yaml"
    threads: 1
    resources:
        mem_mb=2000,
    params:
        points=convergence_points(config, planned=True),
        shared=sweep_shared(convergence_points(config, planned=True)),
        r2_min=config["analysis"]["poor_fit_r2"],
    script:
        "../../scripts/convergence.py"
