"""Topology report, and every ring geometry of the paper builds without tube overlap."""

import dataclasses
import json

import pytest

from pamflow.geometry import GeometryError, build_lattice, max_d_over_R, verify_lattice

MM = 1e-3
# Ring geometries of the seed paper (reference/paper_values.yaml: figure2, actuation, figure3):
# (case, net, R, d, points per ring, cells to build)
PAPER_RINGS = [
    ("figure2_J4", "J4", 0.62 * MM, 0.37 * MM, 952, (2, 2, 2)),
    ("figure2_T6", "T6", 4.13 * MM, 1.79 * MM, 690, (3, 3, 3)),
    ("actuation_T_shape", "J4", 6.2 * MM, 3.7 * MM, 952, (2, 2, 2)),
    ("actuation_ladder", "J4", 2.68 * MM, 0.80 * MM, 100, (2, 2, 2)),
    ("figure3_J4", "J4", 2.68 * MM, 0.80 * MM, 100, (2, 2, 2)),
    ("figure3_T6", "T6", 2.35 * MM, 0.37 * MM, 95, (3, 3, 3)),
]


@pytest.mark.parametrize(
    ("case", "net", "R", "d", "Np", "cells"), PAPER_RINGS, ids=[c[0] for c in PAPER_RINGS]
)
def test_paper_rings_build_without_overlap(case, net, R, d, Np, cells) -> None:
    assert d / R < max_d_over_R(net)
    lat = build_lattice(net, R, d, cells=cells)
    rep = verify_lattice(lat, Np)
    assert rep["linking"]["ok"]
    clearance = rep["min_centreline_clearance_m"]
    assert clearance > d
    # points sit on the tube surfaces, so distinct rings' points are at least the surface gap
    gap = clearance - d
    assert rep["min_surface_gap_m"] == pytest.approx(gap)
    assert rep["min_point_distance_m"] >= gap * (1 - 1e-9) > 0


def test_report_contents_and_json() -> None:
    lat = build_lattice("J4", 1 * MM, 0.3 * MM, cells=(3, 3, 3))
    rep = verify_lattice(lat, 80)
    assert rep["rings"] == 162 and rep["edges"] == lat.n_edges and rep["dropped"] == 0
    assert rep["links_per_ring"] == {2: 18, 3: 72, 4: 72}
    assert sum(rep["links_per_ring"].values()) == rep["rings"]
    assert rep["linking"]["edges_linked_ok"] == rep["edges"]
    assert rep["linking"]["pairs_checked"] > rep["edges"]
    assert rep["points"] == 162 * 80
    text = json.dumps(rep)
    back = json.loads(text)
    assert back["rings"] == 162 and back["links_per_ring"] == {"2": 18, "3": 72, "4": 72}


def test_failed_catenation_raises() -> None:
    lat = build_lattice("J4", 1 * MM, 0.3 * MM, cells=(2, 2, 2))
    broken = dataclasses.replace(lat, edges=lat.edges[1:])  # one linked pair not listed
    with pytest.raises(GeometryError, match="catenation check failed"):
        verify_lattice(broken, 50)
