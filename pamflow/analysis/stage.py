"""One finished stage folder in one call: its trajectory as an MDAnalysis Universe and its
tables as DataFrames, so a notebook needs neither the DCD + data-file pairing nor the
``atom_style`` string (``load_universe`` knows both).

    >>> import pamflow
    >>> st = pamflow.open_stage("results/j4_cell_r1/compression")
    >>> st.universe.residues        # one residue per ring, positions in m, ts.time in s
    >>> st["stress_strain"]         # every CSV of the folder, by file stem
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import MDAnalysis as mda
import pandas as pd

from pamflow.analysis.structure import load_universe
from pamflow.layout import LATTICE_FILES, PROTOCOL_ANALYSIS_FILES, STAGE_FILES

__all__ = ["Stage", "open_stage"]


@dataclass(frozen=True)
class Stage:
    """A loaded stage folder (``results/<scene>/<stage>``).

    ``universe``: the stage's ``traj.dcd`` on the scene's ``lattice.data`` (residues = rings,
    metres, times in s); ``tables``: every CSV of the folder by file stem (``thermo``, and
    after the analysis ``stress_strain``, ``shape``; ``metrics``, ``actuation_times`` for an
    actuation) plus the lattice's ring table as ``rings``; ``run``: run.json; ``summary``:
    summary.json where the analysis wrote one.
    """

    path: Path
    universe: mda.Universe
    tables: dict[str, pd.DataFrame] = field(repr=False)
    run: dict[str, Any] = field(repr=False)
    summary: dict[str, Any] | None = field(default=None, repr=False)

    @property
    def scene(self) -> str:
        return self.path.parent.name

    @property
    def stage(self) -> str:
        return self.path.name

    def __getitem__(self, name: str) -> pd.DataFrame:
        try:
            return self.tables[name]
        except KeyError:
            raise KeyError(f"{self.path} has no table {name!r}; it has "
                           f"{sorted(self.tables)}") from None


def open_stage(path: str | Path) -> Stage:
    """Load ``results/<scene>/<stage>`` (a finished LAMMPS stage: equilibrate, charge,
    compression, shear or actuation) with its trajectory and tables."""
    path = Path(path)
    lattice = path.parent / "lattice"
    needed = [path / STAGE_FILES["traj"], path / STAGE_FILES["run"],
              lattice / LATTICE_FILES["data"]]
    missing = [str(p) for p in needed if not p.is_file()]
    if missing:
        raise FileNotFoundError(f"{path} is not a finished stage folder: missing {missing}")
    tables = {p.stem: pd.read_csv(p) for p in sorted(path.glob("*.csv"))}
    rings = lattice / LATTICE_FILES["rings"]
    if rings.is_file():
        tables.setdefault("rings", pd.read_csv(rings))
    summary_file = path / PROTOCOL_ANALYSIS_FILES["summary"]
    return Stage(
        path=path,
        universe=load_universe(lattice / LATTICE_FILES["data"], path / STAGE_FILES["traj"]),
        tables=tables,
        run=json.loads((path / STAGE_FILES["run"]).read_text()),
        summary=json.loads(summary_file.read_text()) if summary_file.is_file() else None,
    )
