"""pamflow: LAMMPS simulations of polycatenated architected materials, driven by Snakemake."""

from __future__ import annotations

from typing import Any

__version__ = "0.1.0"

# What `pamflow.<name>` gives from the analysis layer. Loaded on first use (PEP 562), so
# `import pamflow` (which building the Snakemake DAG does) stays free of MDAnalysis.
_LAZY = {"open_stage": "pamflow.analysis.stage"}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        from importlib import import_module

        return getattr(import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'pamflow' has no attribute {name!r}")
