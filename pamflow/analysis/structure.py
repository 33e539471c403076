"""Per-frame structure of a ring trajectory: ring poses, sample shape and catenation.

A stage's ``traj.dcd`` (LAMMPS ``dump dcd``, unwrapped, SI units) is read together with the
lattice data file as an MDAnalysis Universe whose residues are the rings (residue = LAMMPS
molecule, its points consecutive atoms). MDAnalysis labels the coordinates Å; they are
metres here and nothing is converted. Rings are rigid, so a ring's pose (centre, normal)
is all that is needed to rebuild its centreline circle and re-run the lattice's Gauss
linking check (DESIGN.md §4) on every frame: rings slipping through each other between
points is the silent failure this catches.

Frame times. The DCD header written by LAMMPS holds the first step (``istart``), the steps
between frames (``nsavc``) and the timestep (``delta``, float32, in LAMMPS units: s here).
MDAnalysis would read ``delta`` as AKMA time and report ``ts.time`` in ps; ``load_universe``
hands the reader the frame interval in seconds instead, so ``ts.time`` and ``ts.dt`` are in
the simulation's units (s; MDAnalysis still calls them ps). Every analysis here stores
``results.frames`` (trajectory frame indices), ``results.steps`` (LAMMPS steps,
``istart + frame * nsavc``) and ``results.times`` (s, ``step * delta``, up to the float32
``delta``) from the header, whatever ``dt`` the Universe was opened with. That assumes one
timestep and no ``reset_timestep`` inside the file, true of the protocol stages; callers who
know better can map ``results.frames`` themselves. For non-DCD readers ``ts.time`` is taken
as MDAnalysis ps and converted to s, and steps are -1.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import MDAnalysis as mda
import numpy as np
import pandas as pd
from MDAnalysis.analysis.base import AnalysisBase
from MDAnalysis.coordinates.DCD import DCDReader
from MDAnalysis.lib.formats.libdcd import DCDFile

from pamflow.geometry.linking import linking_matrix_check
from pamflow.geometry.poses import edges_from_rings_csv, ring_poses
from pamflow.geometry.torus import centreline_radius

__all__ = [
    "Catenation",
    "RingPoses",
    "SampleShape",
    "catenation_summary",
    "load_universe",
]

ATOM_STYLE = "id resid type charge x y z"  # LAMMPS atom_style full, as the data file has it
LINK_POLYGON = 32  # centreline polygon vertices: sagitta 0.5 % of Rm, far below any tube gap


def load_universe(lattice_data: str | Path, dcd: str | Path) -> mda.Universe:
    """Universe of a stage trajectory on the lattice topology (residues = rings, units m,
    ``ts.time`` in s: the frame interval comes from the DCD header, not MDAnalysis' ps)."""
    with DCDFile(str(dcd)) as f:
        header = f.header
    dt_s = float(header["delta"]) * int(header["nsavc"])
    with warnings.catch_warnings():
        # MDAnalysis 2.x notice that DCD timesteps are copies; nothing here keeps a ts
        warnings.filterwarnings(
            "ignore", message="DCDReader currently makes", category=DeprecationWarning
        )
        return mda.Universe(str(lattice_data), str(dcd), format="DCD", atom_style=ATOM_STYLE,
                            dt=dt_s)


def _points_per_ring(universe: mda.Universe) -> int:
    """Points per ring, refusing topologies whose rings differ in size or are not contiguous."""
    sizes = np.array([len(r.atoms) for r in universe.residues])
    if len(sizes) == 0 or np.any(sizes != sizes[0]):
        raise ValueError(f"rings must all have the same number of points, got {set(sizes)}")
    resindex = universe.atoms.resindices
    if np.any(np.diff(resindex) < 0):
        raise ValueError("each ring's points must be consecutive atoms (sorted by molecule)")
    return int(sizes[0])


def _step_and_time(trajectory, ts) -> tuple[int, float]:
    """LAMMPS step and time (s) of a frame, from the DCD header (module docstring)."""
    if isinstance(trajectory, DCDReader):
        header = trajectory._file.header
        step = int(header["istart"]) + int(ts.frame) * int(header["nsavc"])
        return step, step * float(header["delta"])
    return -1, float(ts.time) * 1e-12


class _RingAnalysis(AnalysisBase):
    """Shared frame bookkeeping: which frames ran, at which LAMMPS step and time (s)."""

    def __init__(self, universe: mda.Universe, verbose: bool = False, **kwargs) -> None:
        super().__init__(universe.trajectory, verbose=verbose, **kwargs)
        self.universe = universe
        self.atoms = universe.atoms
        self.points_per_ring = _points_per_ring(universe)
        self.n_rings = len(universe.residues)

    def _prepare(self) -> None:
        self.results.steps = np.full(self.n_frames, -1, dtype=int)
        self.results.times = np.full(self.n_frames, np.nan)

    def _record_frame(self) -> None:
        step, time_s = _step_and_time(self._trajectory, self._ts)
        self.results.steps[self._frame_index] = step
        self.results.times[self._frame_index] = time_s

    def _conclude(self) -> None:
        self.results.frames = np.asarray(self.frames, dtype=int)

    def _frame_columns(self) -> dict[str, np.ndarray]:
        return {
            "frame": self.results.frames,
            "step": self.results.steps,
            "time_s": self.results.times,
        }


class RingPoses(_RingAnalysis):
    """Ring centres and normals per frame.

    Results: ``centres`` and ``normals`` (n_frames, N, 3) (m; unit), ``frames``, ``steps``,
    ``times`` (s). Normals keep a continuous sign along the run (each frame is oriented
    along the previous one; the first by ``reference``, or largest component positive), so
    a ring's tilt can be followed without 180-degree jumps.
    """

    def __init__(
        self, universe: mda.Universe, reference: np.ndarray | None = None, **kwargs
    ) -> None:
        super().__init__(universe, **kwargs)
        self.reference = None if reference is None else np.asarray(reference, dtype=float)

    def _prepare(self) -> None:
        super()._prepare()
        self.results.centres = np.empty((self.n_frames, self.n_rings, 3))
        self.results.normals = np.empty((self.n_frames, self.n_rings, 3))
        self._last = self.reference

    def _single_frame(self) -> None:
        self._record_frame()
        c, n = ring_poses(self.atoms.positions, self.points_per_ring, self._last)
        self.results.centres[self._frame_index] = c
        self.results.normals[self._frame_index] = n
        self._last = n


class SampleShape(_RingAnalysis):
    """Bounding box, footprint, centre-of-mass height and gyration of the sample per frame.

    Everything is over all points (not ring centres), so ``height`` and ``footprint`` are
    the quantities the protocol decks freeze as h0 and area0 (bounds of all atoms). Centre
    of mass and the gyration tensor are weighted by point mass (the data file's masses:
    each ring's mass split over its points). Results (n_frames,) arrays: ``zmin``, ``zmax``,
    ``height``, ``xmin``, ``xmax``, ``ymin``, ``ymax``, ``x_extent``, ``y_extent`` (m),
    ``footprint`` = x_extent * y_extent (m^2), ``com`` (n_frames, 3) (m), ``com_z`` (m),
    ``gyration_eigenvalues`` (n_frames, 3) ascending (m^2), ``rg`` (m); plus ``frames``,
    ``steps``, ``times`` (s).
    """

    _LENGTHS = ("zmin", "zmax", "height", "xmin", "xmax", "ymin", "ymax", "x_extent", "y_extent")
    _SCALARS = (*_LENGTHS, "footprint", "com_z", "rg")

    def _prepare(self) -> None:
        super()._prepare()
        for name in self._SCALARS:
            self.results[name] = np.empty(self.n_frames)
        self.results.com = np.empty((self.n_frames, 3))
        self.results.gyration_eigenvalues = np.empty((self.n_frames, 3))
        m = np.asarray(self.atoms.masses, dtype=float)
        if not (np.all(np.isfinite(m)) and m.sum() > 0):
            m = np.ones(len(self.atoms))  # no usable masses: plain point average
        self._w = m / m.sum()

    def _single_frame(self) -> None:
        self._record_frame()
        i = self._frame_index
        r = self.results
        p = self.atoms.positions.astype(float)
        lo, hi = p.min(axis=0), p.max(axis=0)
        r.xmin[i], r.ymin[i], r.zmin[i] = lo
        r.xmax[i], r.ymax[i], r.zmax[i] = hi
        r.x_extent[i], r.y_extent[i], r.height[i] = hi - lo
        r.footprint[i] = r.x_extent[i] * r.y_extent[i]
        com = self._w @ p
        r.com[i] = com
        r.com_z[i] = com[2]
        x = p - com
        gyr = np.einsum("k,ki,kj->ij", self._w, x, x)
        r.gyration_eigenvalues[i] = np.linalg.eigvalsh(gyr)
        r.rg[i] = math.sqrt(max(float(np.trace(gyr)), 0.0))

    def to_frame(self) -> pd.DataFrame:
        """One row per analysed frame, units in the column names."""
        r = self.results
        cols = self._frame_columns()
        for name in self._LENGTHS:
            cols[f"{name}_m"] = r[name]
        cols["footprint_m2"] = r.footprint
        cols["com_x_m"], cols["com_y_m"], cols["com_z_m"] = r.com.T
        for k in range(3):
            cols[f"gyration_l{k + 1}_m2"] = r.gyration_eigenvalues[:, k]
        cols["rg_m"] = r.rg
        return pd.DataFrame(cols)


class Catenation(_RingAnalysis):
    """Gauss linking check of every frame's ring poses against the lattice's edges.

    ``edges`` (E, 2) 0-based ring pairs that must stay linked (|Lk| = 1); every other pair
    within ``reach`` of each other must stay unlinked (Lk = 0). ``Rm`` centreline radius
    (m, scalar or per ring); ``reach`` defaults to 2 max(Rm), beyond which two circles
    cannot link. ``n`` polygon vertices per centreline (see ``linking_matrix_check``: the
    result is exact unless centrelines come closer than Rm (1 - cos(pi/n)), 0.5 % of Rm at
    n = 32). Cost grows with edges + near pairs per frame; subsample with ``run(step=...)``.

    Results, per analysed frame (n_frames,): ``edges_ok`` (edges with |Lk| = 1),
    ``nonedges_linked`` (other pairs with Lk != 0), ``pairs_checked``,
    ``max_int_deviation`` (largest |Lk - round(Lk)|: pose noise gauge), ``intact`` (bool),
    ``edges_bad`` / ``nonedges_bad`` (per frame lists of [i, j], 0-based); scalars
    ``edges_total`` and ``first_broken_frame`` (trajectory frame index of the first
    analysed frame that is not intact, or None); plus ``frames``, ``steps``, ``times`` (s).
    """

    def __init__(
        self,
        universe: mda.Universe,
        edges: np.ndarray,
        Rm: float | np.ndarray,
        reach: float | None = None,
        *,
        n: int = LINK_POLYGON,
        **kwargs,
    ) -> None:
        super().__init__(universe, **kwargs)
        self.edges = np.asarray(edges, dtype=int).reshape(-1, 2)
        if self.edges.size and (self.edges.min() < 0 or self.edges.max() >= self.n_rings):
            raise ValueError(f"edges must be 0-based ring indices below {self.n_rings}")
        self.Rm = np.broadcast_to(np.asarray(Rm, dtype=float), (self.n_rings,)).copy()
        self.reach = 2.0 * float(self.Rm.max()) if reach is None else float(reach)
        self.n = int(n)

    def _prepare(self) -> None:
        super()._prepare()
        r = self.results
        for name in ("edges_ok", "nonedges_linked", "pairs_checked"):
            r[name] = np.zeros(self.n_frames, dtype=int)
        r.max_int_deviation = np.zeros(self.n_frames)
        r.intact = np.zeros(self.n_frames, dtype=bool)
        r.edges_bad = [[] for _ in range(self.n_frames)]
        r.nonedges_bad = [[] for _ in range(self.n_frames)]
        r.edges_total = len({(min(i, j), max(i, j)) for i, j in self.edges.tolist()})

    def _single_frame(self) -> None:
        self._record_frame()
        i = self._frame_index
        c, nrm = ring_poses(self.atoms.positions, self.points_per_ring)
        rep = linking_matrix_check(c, nrm, self.Rm, self.edges, self.reach, n=self.n)
        r = self.results
        r.edges_ok[i] = rep["edges_linked_ok"]
        r.nonedges_linked[i] = len(rep["nonedges_bad"])
        r.pairs_checked[i] = rep["pairs_checked"]
        r.max_int_deviation[i] = rep["max_int_deviation"]
        r.intact[i] = rep["ok"]
        r.edges_bad[i] = rep["edges_bad"]
        r.nonedges_bad[i] = rep["nonedges_bad"]

    def _conclude(self) -> None:
        super()._conclude()
        broken = np.flatnonzero(~self.results.intact)
        self.results.first_broken_frame = (
            int(self.results.frames[broken[0]]) if len(broken) else None
        )

    def to_frame(self) -> pd.DataFrame:
        """One row per analysed frame: link counts and the intact flag."""
        r = self.results
        cols = self._frame_columns()
        cols.update(
            edges_ok=r.edges_ok,
            edges_total=np.full(len(r.edges_ok), r.edges_total),
            edges_broken=r.edges_total - r.edges_ok,
            nonedges_linked=r.nonedges_linked,
            pairs_checked=r.pairs_checked,
            max_int_deviation=r.max_int_deviation,
            intact=r.intact,
        )
        return pd.DataFrame(cols)


def catenation_summary(
    data: str | Path, traj: str | Path, rings: str | Path, R: float, d: float, step: int = 1
) -> dict:
    """Did a stage keep its catenation? Checks every ``step``-th frame of its trajectory.

    Reads the lattice's ``data`` file and ring table ``rings`` and the stage's ``traj``
    (DCD); rings of inner radius ``R`` and thickness ``d`` (m). Returns JSON-ready
    ``frames_checked``, ``intact`` (all checked frames), ``first_broken_frame`` (frame index
    or None), ``min_edges_ok``, ``edges_total``, ``max_nonedges_linked``,
    ``max_int_deviation`` and ``broken_edges`` (0-based pairs at the first broken frame).
    """
    u = load_universe(Path(data), Path(traj))
    edges = edges_from_rings_csv(Path(rings))
    cat = Catenation(u, edges, centreline_radius(R, d)).run(step=int(step))
    r = cat.results
    first = r.first_broken_frame
    at = int(np.flatnonzero(~r.intact)[0]) if first is not None else None
    return {
        "frames_checked": int(cat.n_frames),
        "intact": bool(r.intact.all()),
        "first_broken_frame": first,
        "min_edges_ok": int(r.edges_ok.min()) if cat.n_frames else 0,
        "edges_total": int(r.edges_total),
        "max_nonedges_linked": int(r.nonedges_linked.max()) if cat.n_frames else 0,
        "max_int_deviation": float(r.max_int_deviation.max()) if cat.n_frames else 0.0,
        "broken_edges": r.edges_bad[at] if at is not None else [],
    }
