"""Snakemake entry point of the figure rules (logic lives in pamflow.workflow)."""

from pamflow.workflow import figure_job

figure_job(snakemake)  # type: ignore[name-defined]  # noqa: F821
