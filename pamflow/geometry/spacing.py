"""How far apart ring centrelines stay, and the lattice spacing that keeps them farthest apart.

Tubes of thickness d touch when two centrelines come within d, so the clearance (minimum
centreline-centreline distance over all ring pairs, linked or not) decides which rings a net
can hold. For a given net the clearance scales with Rm and depends only on L/Rm; the builder
picks the L/Rm that maximises it.
"""

from __future__ import annotations

import math
from functools import cache, lru_cache

import numpy as np
from scipy.optimize import minimize_scalar
from scipy.spatial import cKDTree

from .nets import NETS, Net, get_net
from .torus import ring_frames

_GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0
_CHUNK = 200_000  # sample points per numpy batch


def _circle_points(centres, e1, e2, Rm, theta):
    """Points on circles (P, 3 each) at angles theta (P, k) -> (P, k, 3)."""
    c, s = np.cos(theta)[..., None], np.sin(theta)[..., None]
    return centres[:, None, :] + Rm * (c * e1[:, None, :] + s * e2[:, None, :])


def _dist_to_circle(points, centres, normals, Rm):
    """Exact distance from points (P, k, 3) to circles (P) of radius Rm: sqrt(z^2 + (rho-Rm)^2)."""
    q = points - centres[:, None, :]
    z = np.einsum("pki,pi->pk", q, normals)
    rho = np.sqrt(np.maximum(np.einsum("pki,pki->pk", q, q) - z * z, 0.0))
    return np.hypot(z, rho - Rm)


def _pair_clearances(ci, ui, vi, cj, nj, Rm, n):
    """Minimum distance between circle pairs (i, j), one value per pair, to ~1e-12 * Rm.

    For a point on circle i the nearest point of circle j is analytic, so the circle-circle
    distance is a 1-D minimisation over the angle on circle i. Sample n angles; the sampled
    function is Rm-Lipschitz, so only pairs and samples within Rm*h/2 of the best sampled
    value (h = 2 pi/n) can hold the true minimum. Those discrete local minima are refined
    by a vectorised golden-section search on [theta - h, theta + h].
    """
    P = len(ci)
    h = 2.0 * math.pi / n
    theta = h * np.arange(n)
    f = np.empty((P, n))
    step = max(1, _CHUNK // n)
    for s in range(0, P, step):
        sl = slice(s, s + step)
        pts = _circle_points(ci[sl], ui[sl], vi[sl], Rm, np.broadcast_to(theta, (len(ci[sl]), n)))
        f[sl] = _dist_to_circle(pts, cj[sl], nj[sl], Rm)
    best = f.min(axis=1)
    out = best.copy()
    threshold = best.min() + 0.5 * Rm * h
    local_min = (f <= np.roll(f, 1, axis=1)) & (f <= np.roll(f, -1, axis=1)) & (f <= threshold)
    p_idx, k_idx = np.nonzero(local_min)
    if len(p_idx) == 0:
        return out

    def fun(t):
        pts = _circle_points(ci[p_idx], ui[p_idx], vi[p_idx], Rm, t[:, None])
        return _dist_to_circle(pts, cj[p_idx], nj[p_idx], Rm)[:, 0]

    a = theta[k_idx] - h
    b = theta[k_idx] + h
    x1 = b - _GOLDEN * (b - a)
    x2 = a + _GOLDEN * (b - a)
    f1, f2 = fun(x1), fun(x2)
    for _ in range(64):  # bracket shrinks by 0.618^64 ~ 4e-14
        left = f1 < f2
        b = np.where(left, x2, b)
        a = np.where(left, a, x1)
        x1, x2 = (
            np.where(left, b - _GOLDEN * (b - a), x2),
            np.where(left, x1, a + _GOLDEN * (b - a)),
        )
        fe = fun(np.where(left, x1, x2))
        f1, f2 = np.where(left, fe, f2), np.where(left, f1, fe)
    refined = np.minimum(fun(x1), fun(x2))
    np.minimum.at(out, p_idx, refined)
    return out


def centreline_clearance(
    centres: np.ndarray,
    normals: np.ndarray,
    Rm: float,
    n: int = 360,
    pairs: np.ndarray | None = None,
    *,
    reach: float | None = None,
) -> float:
    """Minimum distance (m) between the centrelines of any two distinct rings.

    ``pairs`` (P, 2) restricts the pairs considered; by default all pairs whose centres are
    within ``reach`` (default 3 Rm). That default misses nothing as soon as any pair is
    linked: a linked pair is always closer than Rm, and circles with centres D apart are at
    least D - 2 Rm apart. ``n`` angle samples per circle before refinement; the result is
    accurate to ~1e-9 relative. Returns inf when there is no pair.
    """
    centres = np.asarray(centres, dtype=float).reshape(-1, 3)
    normals = np.asarray(normals, dtype=float).reshape(-1, 3)
    normals = normals / np.linalg.norm(normals, axis=1, keepdims=True)
    if pairs is None:
        r = 3.0 * Rm if reach is None else float(reach)
        pairs = cKDTree(centres).query_pairs(r, output_type="ndarray") if len(centres) > 1 else []
    pairs = np.asarray(pairs, dtype=int).reshape(-1, 2)
    if len(pairs) == 0:
        return math.inf
    frames = ring_frames(normals)
    i, j = pairs[:, 0], pairs[:, 1]
    d = _pair_clearances(
        centres[i], frames[i, :, 0], frames[i, :, 1], centres[j], normals[j], float(Rm), int(n)
    )
    return float(d.min())


def _net_patch(net: Net, ratio: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rings (Rm = 1, L = ratio) of the cell at the origin and every image within 3 Rm.

    Returns centres, normals and the pairs (basis ring, other ring): by translation symmetry
    every pair of the infinite net is equivalent to one of these.
    """
    a = ratio / net.edge_factor
    m = int(math.ceil(3.0 / a)) + 1
    rng = np.arange(-m, m + 1)
    cells = np.stack(np.meshgrid(rng, rng, rng, indexing="ij"), -1).reshape(-1, 3)
    cells = np.concatenate([np.zeros((1, 3), dtype=int), cells[np.any(cells != 0, axis=1)]])
    k = len(net.sites)
    centres = ((cells[:, None, :] + net.sites[None, :, :]) * a).reshape(-1, 3)
    normals = np.tile(net.normals, (len(cells), 1))
    tree = cKDTree(centres)
    pairs = []
    for b in range(k):
        for j in tree.query_ball_point(centres[b], 3.0):
            if j != b and not (j < k and j < b):
                pairs.append((b, j))
    return centres, normals, np.array(pairs, dtype=int)


def net_clearance(net: str | Net, ratio: float, n: int = 360) -> float:
    """Centreline clearance / Rm of the infinite net at edge length L = ratio * Rm."""
    net = get_net(net)
    if NETS.get(net.name) is net:
        return _net_clearance_cached(net.name, float(ratio), int(n))
    return _net_clearance(net, float(ratio), int(n))


def _net_clearance(net: Net, ratio: float, n: int) -> float:
    centres, normals, pairs = _net_patch(net, ratio)
    return centreline_clearance(centres, normals, 1.0, n=n, pairs=pairs)


@lru_cache(maxsize=256)
def _net_clearance_cached(name: str, ratio: float, n: int) -> float:
    return _net_clearance(NETS[name], ratio, n)


def _best_edge_ratio(net: Net) -> tuple[float, float]:
    # linking needs 0 < L < 2 Rm; at L <= Rm rims of rings sharing a neighbour cross
    lo, hi = 1.0, 2.0
    xs = np.linspace(lo, hi, 41)[1:-1]
    cs = np.array([_net_clearance(net, float(x), 180) for x in xs])
    k = int(np.argmax(cs))
    dx = xs[1] - xs[0]
    res = minimize_scalar(
        lambda x: -_net_clearance(net, float(x), 360),
        bounds=(max(lo, xs[k] - dx), min(hi, xs[k] + dx)),
        method="bounded",
        options={"xatol": 1e-10},
    )
    return float(res.x), float(-res.fun)


@cache
def _best_edge_ratio_cached(name: str) -> tuple[float, float]:
    return _best_edge_ratio(NETS[name])


def best_edge_ratio(net: str | Net) -> tuple[float, float]:
    """(L/Rm, clearance/Rm) at the L/Rm in (1, 2) that maximises centreline clearance.

    Measured numerically on the infinite net (all pairs involving one cell's rings), by a
    scan of L/Rm then a bounded scalar optimisation. Cached per registered net name.
    """
    net = get_net(net)
    if NETS.get(net.name) is net:
        return _best_edge_ratio_cached(net.name)
    return _best_edge_ratio(net)


def max_d_over_R(net: str | Net) -> float:
    """Largest d/R whose tubes do not touch at the best spacing.

    Tubes are clear iff clearance c*Rm > d; with Rm = R + d/2 that is d/R < c / (1 - c/2).
    """
    c = best_edge_ratio(net)[1]
    return c / (1.0 - c / 2.0)
