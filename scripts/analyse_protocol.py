"""Snakemake entry point of rule analyse (logic lives in pamflow.workflow)."""

from pamflow.workflow import analysis_job

analysis_job(snakemake)  # type: ignore[name-defined]  # noqa: F821
