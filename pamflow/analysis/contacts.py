"""Ring-ring contacts per frame: the coordination number <Z> of a ring packing.

Two distinct rings are in contact when any point of one lies closer than the contact sigma to
any point of the other (the range of both contact laws: Eq. 1 and WCA, cut and shifted at its
minimum, vanish beyond sigma, the distance at which the paper's contact starts to push). <Z> is
twice the number of such pairs over the number of rings; floor and walls do not count.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.spatial import cKDTree

from pamflow.analysis.structure import _RingAnalysis


def ring_contact_pairs(points: np.ndarray, points_per_ring: int, cutoff: float) -> np.ndarray:
    """Distinct ring pairs (i < j, 0-based) with any two points closer than `cutoff` (m)."""
    pairs = cKDTree(points).query_pairs(cutoff, output_type="ndarray")
    if len(pairs) == 0:
        return np.empty((0, 2), dtype=int)
    rings = pairs // int(points_per_ring)
    rings = rings[rings[:, 0] != rings[:, 1]]
    return np.unique(np.sort(rings, axis=1), axis=0)


class RingContacts(_RingAnalysis):
    """Contacting ring pairs and mean contacts per ring, per frame.

    Results (n_frames,): ``pairs`` (int), ``z_mean`` (2 pairs / rings); plus ``frames``,
    ``steps``, ``times`` (s)."""

    def __init__(self, universe, sigma: float, **kwargs) -> None:  # type: ignore[no-untyped-def]
        super().__init__(universe, **kwargs)
        self.sigma = float(sigma)

    def _prepare(self) -> None:
        super()._prepare()
        self.results.pairs = np.zeros(self.n_frames, dtype=int)
        self.results.z_mean = np.zeros(self.n_frames)

    def _single_frame(self) -> None:
        self._record_frame()
        pairs = ring_contact_pairs(self.atoms.positions.astype(float), self.points_per_ring,
                                   self.sigma)
        self.results.pairs[self._frame_index] = len(pairs)
        self.results.z_mean[self._frame_index] = 2.0 * len(pairs) / self.n_rings

    def to_frame(self) -> pd.DataFrame:
        cols = self._frame_columns()
        cols["contact_pairs"] = self.results.pairs
        cols["contacts_per_ring"] = self.results.z_mean
        return pd.DataFrame(cols)
