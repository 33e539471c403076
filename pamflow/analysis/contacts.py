"""Ring-ring contacts per frame: the coordination number <Z> of a ring packing.

Two distinct rings are in contact when any point of one lies within CONTACT_REACH contact
sigmas of any point of the other. Both contact laws vanish beyond sigma, but a frame catches
them differently: wca's force is continuous, so resting contacts sit just inside sigma; Eq. 1's
force jumps at sigma, so its contacts bounce in impulses and a frame finds their points hovering
just outside it (0.05-0.5 % of sigma in the paper's J4 and T6 cubes under load, where a
strict count within sigma reports 0-2 contacts per ring for a packing that carries the load on
6-7). The reach counts the hover and adds the few near-contacts within 1 % of touching (+0.2
per ring in a settled wca packing). <Z> is twice the number of such pairs over the number of
rings; floor and walls do not count here, they have their own count (`WallContacts`: the rings
each wall pushes on).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pandas as pd
from scipy.spatial import cKDTree

from pamflow.analysis.structure import _RingAnalysis

CONTACT_REACH = 1.01  # a point within this many sigmas of another ring or a wall touches it


def ring_pair_gaps(points: np.ndarray, points_per_ring: int,
                   cutoff: float) -> tuple[np.ndarray, np.ndarray]:
    """Distinct ring pairs (n, 2; i < j, 0-based) with any two points closer than `cutoff` (m),
    and the distance of each pair's closest two points (n,; m)."""
    points = np.asarray(points, dtype=float)
    pairs = cKDTree(points).query_pairs(cutoff, output_type="ndarray")
    rings = pairs // int(points_per_ring)
    keep = rings[:, 0] != rings[:, 1]
    if not keep.any():
        return np.empty((0, 2), dtype=int), np.empty(0)
    pairs, rings = pairs[keep], np.sort(rings[keep], axis=1)
    dist = np.linalg.norm(points[pairs[:, 0]] - points[pairs[:, 1]], axis=1)
    order = np.lexsort((dist, rings[:, 1], rings[:, 0]))  # by pair, closest first
    rings, dist = rings[order], dist[order]
    first = np.r_[True, (rings[1:] != rings[:-1]).any(axis=1)]
    return rings[first], dist[first]


def ring_contact_pairs(points: np.ndarray, points_per_ring: int, cutoff: float) -> np.ndarray:
    """Distinct ring pairs (i < j, 0-based) with any two points closer than `cutoff` (m)."""
    return ring_pair_gaps(points, points_per_ring, cutoff)[0]


class RingContacts(_RingAnalysis):
    """Contacting ring pairs and mean contacts per ring, per frame.

    Results (n_frames,): ``pairs`` (int), ``z_mean`` (2 pairs / rings); plus ``frames``,
    ``steps``, ``times`` (s)."""

    def __init__(self, universe, sigma: float, **kwargs) -> None:  # type: ignore[no-untyped-def]
        super().__init__(universe, **kwargs)
        self.sigma = float(sigma)
        self.cutoff = CONTACT_REACH * self.sigma

    def _prepare(self) -> None:
        super()._prepare()
        self.results.pairs = np.zeros(self.n_frames, dtype=int)
        self.results.z_mean = np.zeros(self.n_frames)

    def _single_frame(self) -> None:
        self._record_frame()
        pairs = ring_contact_pairs(self.atoms.positions, self.points_per_ring, self.cutoff)
        self.results.pairs[self._frame_index] = len(pairs)
        self.results.z_mean[self._frame_index] = 2.0 * len(pairs) / self.n_rings

    def to_frame(self) -> pd.DataFrame:
        cols = self._frame_columns()
        cols["contact_pairs"] = self.results.pairs
        cols["contacts_per_ring"] = self.results.z_mean
        return pd.DataFrame(cols)


def wall_ring_counts(points: np.ndarray, points_per_ring: int, reach: float,
                     top_z: float | None) -> tuple[int, int]:
    """Rings with a point within `reach` (m) of the floor (z = 0) and of a top wall at
    `top_z` (None: no top wall, count 0): the rings the walls' forces act on."""
    z = np.asarray(points, dtype=float)[:, 2].reshape(-1, int(points_per_ring))
    floor = int((z.min(axis=1) < reach).sum())
    top = 0 if top_z is None else int((z.max(axis=1) > top_z - reach).sum())
    return floor, top


class WallContacts(_RingAnalysis):
    """Rings at the floor and at the top wall, per frame.

    The walls push on a point closer than the wall sigma (both wall laws vanish beyond it).
    At small strain a settled sample's rough top meets the wall at a few rings only, and the
    stress is theirs; this counts them. A ring counts with a point within CONTACT_REACH wall
    sigmas, as for ring pairs: under Eq. 1 the points hover just outside the wall sigma (0.1-5
    um, up to 0.6 % of it, in the paper cube at 1 cm/s and TDAMP 10 us). ``top_wall_z``
    gives the wall's height (m) at a LAMMPS step (None: no top wall). Results (n_frames,):
    ``floor``, ``top`` (int); plus ``frames``, ``steps``, ``times`` (s)."""

    def __init__(self, universe, wall_sigma: float,  # type: ignore[no-untyped-def]
                 top_wall_z: Callable[[int], float] | None = None, **kwargs) -> None:
        super().__init__(universe, **kwargs)
        self.wall_sigma = CONTACT_REACH * float(wall_sigma)
        self.top_wall_z = top_wall_z

    def _prepare(self) -> None:
        super()._prepare()
        self.results.floor = np.zeros(self.n_frames, dtype=int)
        self.results.top = np.zeros(self.n_frames, dtype=int)

    def _single_frame(self) -> None:
        self._record_frame()
        i = self._frame_index
        step = int(self.results.steps[i])
        top_z = None if self.top_wall_z is None else float(self.top_wall_z(step))
        self.results.floor[i], self.results.top[i] = wall_ring_counts(
            self.atoms.positions, self.points_per_ring, self.wall_sigma, top_z)

    def to_frame(self) -> pd.DataFrame:
        cols = self._frame_columns()
        cols["floor_rings"] = self.results.floor
        cols["top_wall_rings"] = self.results.top
        return pd.DataFrame(cols)
