"""pamflow: LAMMPS simulations of polycatenated architected materials, driven by Snakemake."""

__version__ = "0.1.0"
