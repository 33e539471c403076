"""The documents' links and images point at files the repository has: results and tables move
between README.md and docs/, and a stale path there sends a reader to nothing."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
DOCUMENTS = [REPO / "README.md", *sorted((REPO / "docs").glob("**/*.md")),
             *sorted((REPO / "config").glob("*.md"))]
LINK = re.compile(r"\]\(([^)\s]+)\)")  # [text](target) and ![alt](target)


def local_targets(text: str) -> list[str]:
    """Link targets that name a file of the repository (no URL, no in-page anchor)."""
    targets = [t.split("#")[0] for t in LINK.findall(text)]
    return [t for t in targets if t and not re.match(r"[a-z]+:", t)]


def test_local_targets_keeps_only_repository_paths():
    text = ("![a](docs/figures/x.png) [b](https://example.org) [c](#layout) "
            "[d](paper_runs.md#the-charged-j4) [e](mailto:x@y.z)")
    assert local_targets(text) == ["docs/figures/x.png", "paper_runs.md"]


@pytest.mark.parametrize("doc", DOCUMENTS, ids=lambda p: str(p.relative_to(REPO)))
def test_every_local_link_resolves(doc: Path):
    missing = [t for t in local_targets(doc.read_text()) if not (doc.parent / t).exists()]
    assert not missing, f"{doc.relative_to(REPO)} links to missing files: {missing}"
