"""Snakemake entry point of the convergence rules (logic lives in pamflow.workflow)."""

from pamflow.workflow import convergence_job

convergence_job(snakemake)  # type: ignore[name-defined]  # noqa: F821
