"""Snakemake entry point of the charge_map rules (logic lives in pamflow.workflow)."""

from pamflow.workflow import charge_map_job

charge_map_job(snakemake)  # type: ignore[name-defined]  # noqa: F821
