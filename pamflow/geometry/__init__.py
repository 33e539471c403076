"""Pure geometry of polycatenated ring lattices: rings, nets, spacing, catenation checks."""

from .errors import GeometryError
from .lattice import (
    Lattice,
    build_lattice,
    lattice_from_spec,
    min_interring_point_distance,
    ring_points,
)
from .linking import (
    circle_polyline,
    gauss_linking_number,
    linking_matrix_check,
    linking_numbers,
)
from .nets import J4, NETS, T6, Net, get_net, net_edges
from .poses import edges_from_rings_csv, ring_poses
from .spacing import best_edge_ratio, centreline_clearance, max_d_over_R, net_clearance
from .torus import (
    centreline_radius,
    mean_point_spacing,
    place_ring,
    ring_frame,
    ring_frames,
    torus_area,
    torus_points,
)
from .verify import verify_lattice

__all__ = [
    "GeometryError",
    "J4",
    "Lattice",
    "NETS",
    "Net",
    "T6",
    "best_edge_ratio",
    "build_lattice",
    "centreline_clearance",
    "centreline_radius",
    "circle_polyline",
    "edges_from_rings_csv",
    "gauss_linking_number",
    "get_net",
    "lattice_from_spec",
    "linking_matrix_check",
    "linking_numbers",
    "max_d_over_R",
    "mean_point_spacing",
    "min_interring_point_distance",
    "net_clearance",
    "net_edges",
    "place_ring",
    "ring_frame",
    "ring_frames",
    "ring_points",
    "ring_poses",
    "torus_area",
    "torus_points",
    "verify_lattice",
]
