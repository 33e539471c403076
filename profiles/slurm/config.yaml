# Cluster runs through SLURM (snakemake-executor-plugin-slurm, pinned in pyproject.toml):
#   snakemake --executor slurm --profile profiles/slurm --configfile config/paper.yaml
# Each LAMMPS stage (lattice, equilibrate, charge, compression, shear, actuation) is one SLURM
# job whose cores, memory and wall time come from the scene (workflow/rules/common.smk ->
# pamflow/resources.py; README "Running on a cluster"). Analysis, tables and figures are
# localrules (workflow/Snakefile): they run where snakemake runs.
# Site settings go on the command line or into a copy of this file, e.g.
#   --slurm-account=ACCOUNT  --default-resources slurm_partition=PARTITION
# and, on a cluster without slurmdbd (sacct cannot answer):
#   --slurm-status-command squeue   (needs MinJobAge >= 2 min in slurm.conf)
executor: slurm
jobs: 50
local-cores: 1
latency-wait: 60
printshellcmds: true
rerun-incomplete: true
keep-going: true
