"""The topology report a built lattice must pass before anything is simulated on it."""

from __future__ import annotations

import numpy as np

from .errors import GeometryError
from .lattice import Lattice, min_interring_point_distance, ring_points
from .linking import linking_matrix_check
from .spacing import centreline_clearance
from .torus import mean_point_spacing


def verify_lattice(lattice: Lattice, Np: int, phases: np.ndarray | None = None) -> dict:
    """Check catenation and spacing of ``lattice`` with ``Np`` points per ring; report as a dict.

    The report holds only plain ints, floats, bools, strings, lists and dicts (the
    ``links_per_ring`` histogram {links: rings} has int keys), so ``json.dumps`` writes it as
    the topology file; lengths are in metres (``_m`` keys). Raises GeometryError if any edge
    is not linked exactly once or any non-edge pair is linked. Linking is checked for every
    pair with centres closer than 2 Rm + d: circles farther apart than 2 Rm cannot be linked,
    so no possibly linked pair is missed.
    """
    Rm = lattice.Rm
    reach = 2.0 * Rm + lattice.d
    link = linking_matrix_check(lattice.centres, lattice.normals, Rm, lattice.edges, reach)
    links = lattice.links_per_ring()
    hist: dict[int, int] = {}
    for value in sorted(set(links.tolist())):
        hist[int(value)] = int((links == value).sum())
    clearance = centreline_clearance(lattice.centres, lattice.normals, Rm)
    points = ring_points(lattice, Np, phases)
    min_pd = min_interring_point_distance(points, Np)
    lo, hi = lattice.surface_extent()

    def num(x: float) -> float | None:
        return float(x) if x == x and abs(x) != float("inf") else None

    # lengths carry a _m suffix (metres), like the other keys of the topology file
    report = {
        "net": lattice.net,
        "rings": lattice.n_rings,
        "edges": lattice.n_edges,
        "dropped": int(lattice.dropped),
        "points_per_ring": int(Np),
        "points": int(len(points)),
        "links_per_ring": hist,
        "R_m": float(lattice.R),
        "d_m": float(lattice.d),
        "Rm_m": float(Rm),
        "a_m": float(lattice.a),
        "L_m": float(lattice.L),
        "L_over_Rm": float(lattice.L / Rm),
        "linking": link,
        "linking_reach_m": float(reach),
        "min_centreline_clearance_m": num(clearance),
        "min_centreline_clearance_over_d": num(clearance / lattice.d),
        "min_surface_gap_m": num(clearance - lattice.d),
        "min_point_distance_m": num(min_pd),
        "mean_point_spacing_m": float(mean_point_spacing(lattice.R, lattice.d, Np)),
        "extent_lo_m": [float(x) for x in lo],
        "extent_hi_m": [float(x) for x in hi],
    }
    if not link["ok"]:
        raise GeometryError(
            f"catenation check failed for {lattice.net} lattice: "
            f"{len(link['edges_bad'])} edges not linked once (e.g. {link['edges_bad'][:5]}), "
            f"{len(link['nonedges_bad'])} non-edges linked (e.g. {link['nonedges_bad'][:5]})"
        )
    return report
