"""One ring: a torus surface sampled by evenly spaced points, and its placement in space.

A ring has inner (hole) radius ``R`` and tube thickness ``d`` (metres), so its centreline
radius is ``Rm = R + d/2`` and its tube radius ``r = d/2``. Local coordinates: centred at the
origin, symmetry axis along z; a surface point at toroidal angle theta and tube angle phi is

    ((Rm + r cos phi) cos theta, (Rm + r cos phi) sin theta, r sin phi),

so ``cos phi > 0`` is the outer half of the tube. The area element is
``r (Rm + r cos phi) dtheta dphi``: the outer side carries more area, hence more points.
"""

from __future__ import annotations

import math

import numpy as np

from .errors import GeometryError

_GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0


def _check_ring(R: float, d: float) -> None:
    if not (np.isfinite(R) and R > 0):
        raise GeometryError(f"ring inner radius R must be > 0 m, got R = {R!r}")
    if not (np.isfinite(d) and d > 0):
        raise GeometryError(f"ring thickness d must be > 0 m, got d = {d!r}")


def centreline_radius(R: float, d: float) -> float:
    """Radius of the tube centreline, ``Rm = R + d/2`` (m): what catenation and spacing use."""
    return float(R) + float(d) / 2.0


def torus_area(R: float, d: float) -> float:
    """Surface area ``4 pi^2 Rm r`` (m^2) of a ring; sets the point spacing."""
    Rm = centreline_radius(R, d)
    return 4.0 * math.pi**2 * Rm * (float(d) / 2.0)


def mean_point_spacing(R: float, d: float, n: int) -> float:
    """Typical distance between neighbouring surface points, ``sqrt(area / n)`` (m).

    This is the length a contact diameter sigma must exceed for rings not to slip through
    the gaps between each other's points.
    """
    return math.sqrt(torus_area(R, d) / int(n))


def _invert_phi_cdf(u: np.ndarray, eps: float) -> np.ndarray:
    """Solve ``(phi + eps sin phi) / (2 pi) = u`` for phi in [0, 2 pi).

    That is the cumulative area fraction at tube angle phi (eps = r/Rm < 1), so equally
    spaced u give phi spaced equally by area. The CDF is strictly increasing: bisection is
    exact and unconditionally convergent; two Newton steps polish to machine precision.
    """
    target = 2.0 * math.pi * np.asarray(u, dtype=float)
    lo = np.zeros_like(target)
    hi = np.full_like(target, 2.0 * math.pi)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        below = mid + eps * np.sin(mid) < target
        lo = np.where(below, mid, lo)
        hi = np.where(below, hi, mid)
    phi = 0.5 * (lo + hi)
    for _ in range(2):
        phi = phi - (phi + eps * np.sin(phi) - target) / (1.0 + eps * np.cos(phi))
    return phi


def _best_generator(n: int, Rm: float, r: float) -> int:
    """Generator g of the rank-1 lattice {((k+1/2)/n, k g/n) mod 1} with the most even spacing.

    In coordinates u = area-CDF(phi), v = theta/2pi the area element is constant, but the
    local metric is anisotropic and varies with phi: a step du has length 2 pi Rm r du / rho
    and a step dv has length 2 pi rho dv, rho = Rm + r cos phi. For each candidate g the
    shortest lattice vector under the local metric is found exactly by Lagrange-Gauss
    reduction at several tube angles; the g whose worst-case shortest vector is largest
    wins (smallest g on ties, so the choice is deterministic).
    """
    if n < 3:
        return 1
    g = np.arange(1, n // 2 + 1, dtype=float)  # g and n - g are mirror images
    phis = np.linspace(0.0, math.pi, 9)
    rho = Rm + r * np.cos(phis)
    su = 2.0 * math.pi * Rm * r / rho  # metres per unit u
    sv = 2.0 * math.pi * rho  # metres per unit v
    shape = (g.size, phis.size)
    # basis (1/n, g/n) and (0, 1) in (u, v), scaled to metres by the local metric
    b1 = np.stack(np.broadcast_arrays(su[None, :] / n, sv[None, :] * (g[:, None] / n)), -1)
    b2 = np.stack(np.broadcast_arrays(np.zeros(shape), sv[None, :] * np.ones(shape)), -1)
    b1 = b1.copy()
    b2 = b2.copy()
    for _ in range(200):
        n1 = np.einsum("...i,...i", b1, b1)
        n2 = np.einsum("...i,...i", b2, b2)
        swap = n2 < n1
        b1, b2 = np.where(swap[..., None], b2, b1), np.where(swap[..., None], b1, b2)
        n1 = np.minimum(n1, n2)
        mu = np.rint(np.einsum("...i,...i", b1, b2) / n1)
        if not np.any(mu):
            break
        b2 = b2 - mu[..., None] * b1
    shortest = np.sqrt(np.einsum("...i,...i", b1, b1)).min(axis=1)
    # favour the worst angle; round so float noise cannot break ties between equal lattices
    score = np.round(shortest / shortest.max(), 9)
    return int(g[np.argmax(score)])


def torus_points(R: float, d: float, n: int, seed: int = 0) -> np.ndarray:
    """``n`` evenly spaced points on the ring surface, uniform by area, shape (n, 3) in m.

    Construction (deterministic, low discrepancy): a rank-1 lattice on the unit square
    u_k = (k + 1/2)/n, v_k = k g / n mod 1, with phi = CDF^-1(u) for the area-weighted tube
    angle density (1 + (r/Rm) cos phi)/(2 pi) and theta = 2 pi v. The map (u, v) -> surface
    preserves area, so the points are uniform by area; the lattice is periodic in both
    angles (no seam) and its generator g is chosen to maximise the smallest neighbour
    distance on the actual surface, so spacing is even rather than random.

    ``seed`` does not add randomness: a nonzero seed only rotates the whole pattern about
    the ring axis by a deterministic angle (2 pi frac(seed * golden ratio)); seed = 0 is
    the reference pattern. A lattice places this same local pattern on every ring.
    """
    _check_ring(R, d)
    n = int(n)
    if n < 1:
        raise GeometryError(f"points per ring must be >= 1, got {n}")
    Rm = centreline_radius(R, d)
    r = float(d) / 2.0
    g = _best_generator(n, Rm, r)
    k = np.arange(n)
    u = (k + 0.5) / n
    v = np.mod(k * g / n + (seed * _GOLDEN) % 1.0, 1.0)
    phi = _invert_phi_cdf(u, r / Rm)
    theta = 2.0 * math.pi * v
    rho = Rm + r * np.cos(phi)
    return np.column_stack((rho * np.cos(theta), rho * np.sin(theta), r * np.sin(phi)))


def ring_frames(normals: np.ndarray) -> np.ndarray:
    """Rotation matrices (N, 3, 3) for N normals (N, 3); see :func:`ring_frame`."""
    nrm = np.asarray(normals, dtype=float).reshape(-1, 3)
    length = np.linalg.norm(nrm, axis=1)
    if not np.all(length > 0):
        raise GeometryError("ring normals must be non-zero")
    nrm = nrm / length[:, None]
    ref = np.zeros_like(nrm)
    near_x = np.abs(nrm[:, 0]) >= 0.9
    ref[~near_x, 0] = 1.0
    ref[near_x, 1] = 1.0
    e1 = ref - np.einsum("ij,ij->i", ref, nrm)[:, None] * nrm
    e1 /= np.linalg.norm(e1, axis=1, keepdims=True)
    e2 = np.cross(nrm, e1)
    return np.stack((e1, e2, nrm), axis=-1)


def place_rings(local: np.ndarray, centres: np.ndarray, normals: np.ndarray,
                phases: np.ndarray | None = None) -> np.ndarray:
    """The same ring-local points (K, 3) placed on N rings: (N * K, 3), ring i owning rows
    i*K .. (i+1)*K - 1; `phases` (N,) rad turns ring i's points about its own axis first."""
    frames = ring_frames(normals)
    if phases is not None:
        c, s = np.cos(phases), np.sin(phases)
        turn = np.zeros((len(frames), 3, 3))
        turn[:, 0, 0], turn[:, 0, 1], turn[:, 1, 0], turn[:, 1, 1] = c, -s, s, c
        turn[:, 2, 2] = 1.0
        frames = frames @ turn
    placed = np.einsum("nij,kj->nki", frames, local) + np.asarray(centres, float)[:, None, :]
    return placed.reshape(-1, 3)


def ring_frame(normal: np.ndarray) -> np.ndarray:
    """Rotation matrix (3, 3) whose columns (e1, e2, n) map local x, y, z to the world.

    z goes to the unit ``normal``; e1 is the world x axis projected into the ring plane
    (world y if the normal is within ~25 degrees of x), so the in-plane orientation is a
    fixed function of the normal and builds are reproducible. Proper rotation: det = +1.
    """
    nrm = np.asarray(normal, dtype=float)
    if nrm.shape != (3,):
        raise GeometryError(f"ring normal must be a 3-vector, got shape {nrm.shape}")
    return ring_frames(nrm[None])[0]


def place_ring(points_local: np.ndarray, centre: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """Move ring-local points (axis z, centre 0) to a ring at ``centre`` with axis ``normal``."""
    rot = ring_frame(normal)
    return np.asarray(points_local, dtype=float) @ rot.T + np.asarray(centre, dtype=float)
