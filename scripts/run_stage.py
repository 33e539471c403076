"""Snakemake entry point of the LAMMPS stage rules (logic lives in pamflow.workflow)."""

from pamflow.workflow import stage_job

stage_job(snakemake)  # type: ignore[name-defined]  # noqa: F821
