"""Snakemake entry point of rule actuation_figures (logic lives in pamflow.workflow)."""

from pamflow.workflow import actuation_figures_job

actuation_figures_job(snakemake)  # type: ignore[name-defined]  # noqa: F821
