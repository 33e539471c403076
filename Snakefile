# pamflow: polycatenated architected materials in LAMMPS.
# lattice -> equilibrate -> [charge] -> compression | shear, or equilibrate -> actuation; see README.md and config/README.md.
from snakemake.utils import min_version

min_version("9.0")


report: "workflow/report/workflow.rst"


# The demo config, unless the command line gives one (--configfile replaces it, never merges).
if not config:

    configfile: "config/config.yaml"



include: "workflow/rules/common.smk"
include: "workflow/rules/lattice.smk"
include: "workflow/rules/equilibrate.smk"
include: "workflow/rules/charge.smk"
include: "workflow/rules/mechanics.smk"
include: "workflow/rules/actuation.smk"
include: "workflow/rules/analysis.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/study.smk"
include: "workflow/rules/convergence.smk"
include: "workflow/rules/charge_map.smk"


# Light rules (analysis, tables, figures) run where snakemake runs, not as cluster jobs.
localrules:
    all,
    analyse,
    tables,
    protocol_figure,
    snapshots,
    composite_figure,
    analyse_actuation,
    actuation_figures,
    accuracy_cost,
    convergence,
    convergence_planned,
    charge_map,
    charge_map_planned,


rule all:
    input:
        get_final_output(),
    default_target: True
