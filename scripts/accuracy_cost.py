"""Snakemake entry point of rule accuracy_cost (logic lives in pamflow.workflow)."""

from pamflow.workflow import study_job

study_job(snakemake)  # type: ignore[name-defined]  # noqa: F821
