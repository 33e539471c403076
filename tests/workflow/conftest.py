"""The finished run of the workflow tests' tiny config, shared by every test in this folder
that reads results (test_snakemake, the report in a browser, the notebook): one run."""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def workflow_run(tmp_path_factory) -> Path:
    """`snakemake --cores 2` on TINY in a fresh directory: every stage, table and figure."""
    from tests.workflow.test_snakemake import TINY, snakemake

    wd = tmp_path_factory.mktemp("wf")
    (wd / "tiny.yaml").write_text(TINY)
    proc = snakemake(wd, "--configfile", str(wd / "tiny.yaml"))
    assert proc.returncode == 0, proc.stderr[-3000:]
    return wd
