"""Gauss linking numbers of polylines and the lattice catenation check."""

import math

import numpy as np
import pytest

from pamflow.geometry import (
    build_lattice,
    circle_polyline,
    gauss_linking_number,
    linking_matrix_check,
    linking_numbers,
)


def gauss_quadrature(c1: np.ndarray, c2: np.ndarray) -> float:
    """Midpoint-rule Gauss integral: an independent, approximate reference."""
    d1, d2 = np.roll(c1, -1, 0) - c1, np.roll(c2, -1, 0) - c2
    r = (c1 + d1 / 2)[:, None] - (c2 + d2 / 2)[None]
    num = np.einsum("ijk,ijk->ij", r, np.cross(d1[:, None], d2[None]))
    return float((num / np.linalg.norm(r, axis=2) ** 3).sum() / (4 * math.pi))


def torus_link(phase: float, n: int = 300) -> np.ndarray:
    t = np.linspace(0, 2 * math.pi, n, endpoint=False)
    rho = 2 + np.cos(2 * t + phase)
    return np.column_stack((rho * np.cos(t), rho * np.sin(t), np.sin(2 * t + phase)))


def test_circle_polyline() -> None:
    c = circle_polyline([1, 2, 3], [0, 1, 0], 2.0, n=20)
    assert c.shape == (20, 3)
    assert np.allclose(np.linalg.norm(c - [1, 2, 3], axis=1), 2.0)
    assert np.allclose(c[:, 1], 2.0)


def test_hopf_link_and_orientation() -> None:
    a = circle_polyline([0, 0, 0], [0, 0, 1], 1.0, 64)
    b = circle_polyline([1, 0, 0], [0, 1, 0], 1.0, 64)
    lk = gauss_linking_number(a, b)
    assert abs(lk) == pytest.approx(1.0, abs=1e-10)
    assert gauss_linking_number(a, b[::-1]) == pytest.approx(-lk, abs=1e-10)
    assert gauss_linking_number(b, a) == pytest.approx(lk, abs=1e-10)  # symmetric
    assert np.sign(lk) == np.sign(gauss_quadrature(a, b))


def test_exact_for_coarse_polylines() -> None:
    # a triangle and a square still link exactly once: the formula is exact for polylines
    a = circle_polyline([0, 0, 0], [0, 0, 1], 1.0, 3)
    b = circle_polyline([0.6, 0, 0], [0, 1, 0], 1.0, 4)
    assert abs(gauss_linking_number(a, b)) == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize(("offset", "expected"), [(2.5, 0), (1.0, 1), (0.3, 1), (-1.9, 1)])
def test_circle_pairs(offset: float, expected: int) -> None:
    a = circle_polyline([0, 0, 0], [0, 0, 1], 1.0, 48)
    b = circle_polyline([offset, 0, 0], [0, 1, 0], 1.0, 48)
    assert abs(gauss_linking_number(a, b)) == pytest.approx(expected, abs=1e-9)


def test_higher_linking_and_quadrature_agree() -> None:
    lk = gauss_linking_number(torus_link(0.0), torus_link(math.pi))
    assert abs(lk) == pytest.approx(2.0, abs=1e-9)
    assert lk == pytest.approx(gauss_quadrature(torus_link(0.0), torus_link(math.pi)), abs=1e-2)


def test_random_polylines_are_integer_and_batched() -> None:
    rng = np.random.default_rng(4)
    c1 = rng.normal(size=(20, 15, 3))
    c2 = rng.normal(size=(20, 11, 3))
    lk = linking_numbers(c1, c2)
    assert np.allclose(lk, np.rint(lk), atol=1e-8)
    assert lk[3] == pytest.approx(gauss_linking_number(c1[3], c2[3]))
    assert np.any(lk != 0)


@pytest.fixture(scope="module")
def j4() -> object:
    return build_lattice("J4", 1.0, 0.3, cells=(2, 2, 2))


def test_lattice_check_passes(j4) -> None:
    rep = linking_matrix_check(j4.centres, j4.normals, j4.Rm, j4.edges, reach=j4.L + 2 * j4.Rm)
    assert rep["ok"]
    assert rep["edges_linked_ok"] == rep["edges_total"] == j4.n_edges
    assert rep["edges_bad"] == [] and rep["nonedges_bad"] == []
    assert rep["pairs_checked"] > 3 * j4.n_edges  # non-edges were checked too
    assert rep["max_int_deviation"] < 1e-6
    assert rep["max_abs_lk"] == 1


def test_lattice_check_on_noisy_poses(j4) -> None:
    """Poses recovered from a trajectory are not exact: the check must still hold."""
    rng = np.random.default_rng(2)
    centres = j4.centres + rng.normal(scale=0.02 * j4.Rm, size=j4.centres.shape)
    normals = j4.normals + rng.normal(scale=0.02, size=j4.normals.shape)
    Rm = j4.Rm * (1 + rng.normal(scale=0.005, size=j4.n_rings))
    rep = linking_matrix_check(centres, normals, Rm, j4.edges, reach=2.1 * j4.Rm)
    assert rep["ok"]
    assert rep["max_int_deviation"] < 1e-6


def test_lattice_check_catches_unlinking_and_extra_links(j4) -> None:
    # ring 0 slips out of all its partners: move it along its normal
    centres = j4.centres.copy()
    centres[0] += 3 * j4.Rm * j4.normals[0]
    rep = linking_matrix_check(centres, j4.normals, j4.Rm, j4.edges, reach=2.1 * j4.Rm)
    assert not rep["ok"]
    bad = {tuple(p) for p in rep["edges_bad"]}
    assert bad == {tuple(e) for e in j4.edges.tolist() if 0 in e}
    # an edge missing from the list shows up as a linked non-edge
    rep = linking_matrix_check(j4.centres, j4.normals, j4.Rm, j4.edges[1:], reach=2.1 * j4.Rm)
    assert rep["nonedges_bad"] == [j4.edges[0].tolist()]
    assert not rep["ok"]


def test_check_is_json_ready(j4) -> None:
    import json

    rep = linking_matrix_check(j4.centres, j4.normals, j4.Rm, j4.edges, reach=2.1 * j4.Rm)
    assert json.loads(json.dumps(rep)) == rep
