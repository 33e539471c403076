"""The workflow catalog's standard: the files it reads are where it looks, and say what it needs."""

from __future__ import annotations

import re
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[2]


def test_catalog_file_declares_usage_and_stack():
    spec = yaml.safe_load((REPO / ".snakemake-workflow-catalog.yml").read_text())
    usage = spec["usage"]
    assert usage["mandatory-flags"]["desc"].strip()
    assert "--cores" in usage["mandatory-flags"]["flags"]
    stack = usage["software-stack-deployment"]
    assert set(stack) == {"conda", "apptainer", "apptainer+conda", "report"}
    assert all(isinstance(v, bool) for v in stack.values())


def test_standard_layout_files_exist():
    """workflow/Snakefile (not a root one, which snakemake would pick first), the config page,
    the schema the parameter table is parsed from, and the small test case."""
    assert (REPO / "workflow" / "Snakefile").is_file()
    assert not (REPO / "Snakefile").exists()
    assert (REPO / "config" / "README.md").is_file()
    assert (REPO / "workflow" / "schemas" / "config.schema.yaml").is_file()
    test_config = REPO / ".test" / "config" / "config.yaml"
    assert yaml.safe_load(test_config.read_text())["scenes"]


def test_rules_name_their_files_relative_to_themselves():
    """A module's rule files are resolved against the workflow's location: a path that reaches
    outside the repository, or an absolute one, would break `module pamflow:`."""
    named = 0
    for smk in (REPO / "workflow").rglob("*.smk"):
        for text in re.findall(r'"([^"\s{}]+\.(?:py|yaml|rst))"', smk.read_text()):
            resolved = (smk.parent / text).resolve()
            assert not text.startswith("/"), (smk.name, text)
            assert REPO in resolved.parents and resolved.exists(), (smk.name, text)
            named += 1
    assert named > 20  # the scripts, env and captions of every rule


def test_a_package_installed_without_its_workflow_says_so(monkeypatch, tmp_path):
    """A non-editable install has no workflow/schemas beside it: a clear error, not a bare
    FileNotFoundError from deep inside the config check."""
    import pytest

    from pamflow import config
    from pamflow.errors import PamflowError

    monkeypatch.setattr(config, "SCHEMA_PATH", tmp_path / "workflow" / "config.schema.yaml")
    config._schema.cache_clear()
    config._validator.cache_clear()
    try:
        with pytest.raises(PamflowError, match="pip install -e"):
            config.load_scenes({"scenes": {}})
    finally:
        config._schema.cache_clear()
        config._validator.cache_clear()
