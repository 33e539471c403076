"""Snakemake entry point of rule analyse_actuation (logic lives in pamflow.workflow)."""

from pamflow.workflow import actuation_analysis_job

actuation_analysis_job(snakemake)  # type: ignore[name-defined]  # noqa: F821
