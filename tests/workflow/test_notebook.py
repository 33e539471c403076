"""docs/explore.ipynb runs top to bottom on a finished run (the workflow tests' tiny one)."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
NOTEBOOK = REPO / "docs" / "explore.ipynb"
pytestmark = pytest.mark.workflow


def test_the_explore_notebook_executes_on_a_finished_run(workflow_run, monkeypatch):
    import nbclient
    import nbformat

    monkeypatch.setenv("PAMFLOW_CONFIG", str(workflow_run / "tiny.yaml"))
    monkeypatch.setenv("PAMFLOW_RESULTS", str(workflow_run / "results"))
    monkeypatch.setenv("PAMFLOW_SCENE", "tiny_rep")  # 2 replicas: a band, two Z curves
    nb = nbformat.read(NOTEBOOK, as_version=4)
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": str(workflow_run)}}).execute()
    outputs = [o for cell in nb.cells if cell.cell_type == "code" for o in cell.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    text = "".join(o.get("text", "") for o in outputs if o.output_type == "stream")
    assert "tiny_rep: 2 replica(s) of compression" in text
    assert "tiny_rep_r1: 6 rings x 40 points" in text
    # the three figures: stress-strain, snapshot, contacts per ring
    images = [o for o in outputs if "image/png" in o.get("data", {})]
    assert len(images) == 3, [o.output_type for o in outputs]
