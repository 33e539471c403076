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


def brute_force_gaps(points: np.ndarray, cutoff: float) -> dict[tuple[int, int], float]:
    d = np.linalg.norm(points[:, None] - points[None], axis=2)
    ring = np.arange(len(points)) // NP
    out: dict[tuple[int, int], float] = {}
    for i, j in zip(*np.nonzero((d < cutoff) & (ring[:, None] < ring[None])), strict=True):
        key = (int(ring[i]), int(ring[j]))
        out[key] = min(out.get(key, np.inf), float(d[i, j]))
    return out


def test_each_pair_gap_is_its_closest_two_points():
    from pamflow.analysis.contacts import ring_pair_gaps

    lat = build_lattice("J4", 2.68e-3, 0.80e-3, cells=(1, 1, 2))
    pts = ring_points(type(lat)(**{**lat.__dict__, "centres": lat.centres * 0.8}), NP)
    pairs, dist = ring_pair_gaps(pts, NP, 1.12e-3)
    want = brute_force_gaps(pts, 1.12e-3)
    assert len(want) > 3
    assert {tuple(p): d for p, d in zip(pairs.tolist(), dist, strict=True)} == pytest.approx(want)


@pytest.mark.parametrize(("gap", "touching"), [(-0.02, True), (0.004, True), (0.02, False)])
def test_a_ring_hovering_just_outside_sigma_touches(gap, touching):
    """Eq. 1's resting contacts hover a fraction of a percent outside sigma: they count, a pair
    2 % away does not (CONTACT_REACH)."""
    import MDAnalysis as mda

    from pamflow.analysis.contacts import CONTACT_REACH, RingContacts

    sigma = 1.0e-3
    t = np.linspace(0, 2 * np.pi, NP, endpoint=False)
    ring = np.c_[5e-3 * np.cos(t), 5e-3 * np.sin(t), np.zeros(NP)]  # in the xy plane
    pts = np.r_[ring, ring + [0, 0, (1 + gap) * sigma]]  # stacked one gap above
    u = mda.Universe.empty(2 * NP, n_residues=2, atom_resindex=np.repeat([0, 1], NP),
                           trajectory=True)
    u.load_new(pts[None].astype(np.float32), format="MEMORY")
    assert 1.004 < CONTACT_REACH < 1.02
    got = RingContacts(u, sigma=sigma).run().to_frame()
    assert got["contact_pairs"].tolist() == [int(touching)]
    assert got["contacts_per_ring"].tolist() == [1.0 if touching else 0.0]
