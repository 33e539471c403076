"""Snakemake entry point of rule tables (logic lives in pamflow.workflow)."""

from pamflow.workflow import tables_job

tables_job(snakemake)  # type: ignore[name-defined]  # noqa: F821
