# How the Snakemake workflow catalog shows pamflow's usage (README, "Deploy and use as a module").
# The workflow is workflow/Snakefile, its configuration is documented in config/README.md, its
# parameters in workflow/schemas/config.schema.yaml, and .test/ (config/ci.yaml) is the small
# case the catalog draws its rule graph from.
usage:
  mandatory-flags:
    desc: >-
      The environment that runs snakemake must have the pamflow package installed
      (`pip install -e .` in a clone, or `make install`): the rules import it, and it brings
      the pinned snakemake and the LAMMPS wheel (`lammps[mpi]`, with its own MPICH). No other
      software is needed. Give the cores; from a clone, profiles/default gives `--cores 2`.
      A config other than config/config.yaml replaces it (`--configfile my.yaml`).
    flags: --cores 2
  software-stack-deployment:
    # envs/pamflow.yaml describes the rules' environment for `--sdm conda`, but no test runs
    # it (no conda on the CI machine), and the Snakefile itself imports pamflow: say no.
    conda: false
    apptainer: false
    apptainer+conda: false
    # `snakemake --report report.zip` after a run (README, "Analysis, figures, report")
    report: true
