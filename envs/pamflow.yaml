# Conda environment for every pamflow rule (for `snakemake --sdm conda`); pip users get the
# same pinned set from pyproject.toml (`pip install -e .`).
channels:
  - conda-forge
dependencies:
  - python>=3.11
  - pip
  - pip:
      - "lammps[mpi]==2025.7.22.4.0"
      - "MDAnalysis>=2.7,<3"
      - "pandas>=2.1,<4"
      - "pyyaml>=6,<7"
      - "numpy>=1.26,<3"
      - "scipy>=1.11,<2"
      - "matplotlib>=3.8,<4"
      - "pint>=0.23,<1"
      - "jsonschema>=4.18,<5"
      - "-e ../"
