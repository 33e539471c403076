"""Ring contacts against a brute-force numpy oracle (every point pair)."""

from __future__ import annotations

import numpy as np
import pytest

from pamflow.analysis.contacts import ring_contact_pairs
from pamflow.geometry import build_lattice, ring_points

NP = 40


def brute_force(points: np.ndarray, cutoff: float) -> set[tuple[int, int]]:
    d = np.linalg.norm(points[:, None] - points[None], axis=2)
    ring = np.arange(len(points)) // NP
    i, j = np.nonzero((d < cutoff) & (ring[:, None] < ring[None]))
    return {(int(a), int(b)) for a, b in zip(ring[i], ring[j], strict=True)}


@pytest.mark.parametrize("squeeze", [1.0, 0.8, 0.65])
def test_contact_pairs_match_every_point_pair(squeeze):
    lat = build_lattice("J4", 2.68e-3, 0.80e-3, cells=(1, 1, 2))
    centres = lat.centres * squeeze  # pull the rings together: more contacts
    pts = ring_points(type(lat)(**{**lat.__dict__, "centres": centres}), NP)
    cutoff = 1.12e-3
    got = {tuple(p) for p in ring_contact_pairs(pts, NP, cutoff).tolist()}
    assert got == brute_force(pts, cutoff)
    if squeeze < 1:
        assert got  # the test sees contacts at all


def test_no_contacts_beyond_the_cutoff():
    lat = build_lattice("J4", 2.68e-3, 0.80e-3, cells=(1, 1, 1))
    pts = ring_points(lat, NP)
    gap = min(np.linalg.norm(pts[a] - pts[b]) for a in range(0, len(pts), 7)
              for b in range(len(pts)) if a // NP != b // NP)
    assert len(ring_contact_pairs(pts, NP, 0.5 * gap)) == 0
