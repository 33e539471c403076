"""Snakemake entry point of rule lattice (logic lives in pamflow.workflow)."""

from pamflow.workflow import lattice_job

lattice_job(snakemake)  # type: ignore[name-defined]  # noqa: F821
