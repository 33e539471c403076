"""Tabulated wall laws for `fix wall/table` (the analytic `fix wall/lepton` re-parses its
expression every step here and costs ~30x more than the whole rest of a small run)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from pamflow.lammps.deck import num

WALL_TABLE_POINTS = 2000
# Innermost tabulated distance as a fraction of sigma: inside it the force exceeds
# 12 eps/sigma * 0.3^-13 ~ 1e7 eps/sigma, far past anything a stable run reaches.
WALL_TABLE_INNER = 0.3


WALL_TABLE_HEADER = "# pamflow wall table:"


def wall_table_sigma(path: Path) -> float:
    """The wall sigma (m) a `fix wall/table` file was written for, from its header line."""
    head = Path(path).read_text().split("\n", 1)[0]
    fields = dict(f.split("=", 1) for f in head.removeprefix(WALL_TABLE_HEADER).split() if "=" in f)
    if not head.startswith(WALL_TABLE_HEADER) or "sigma" not in fields:
        raise ValueError(f"{path}: not a pamflow wall table header: {head!r}")
    return float(fields["sigma"])


def wall_law(
    law: str, epsilon: float, sigma: float, r: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Energy and force (−dU/dr) of the contact law at distances r < sigma.

    eq1: U = eps (sigma/r)^12                      (the paper's Eq. 1; F jumps at sigma)
    wca: U = eps [(sigma/r)^12 - 2 (sigma/r)^6 + 1] (zero energy and force at sigma)
    """
    s = sigma / r
    # powers by multiplication: IEEE-exact steps, the same bits on every CPU (numpy's pow may
    # take a SIMD path whose last bit differs between machines; the runs are chaotic)
    s2 = s * s
    s6 = s2 * s2 * s2
    s12 = s6 * s6
    if law == "eq1":
        return epsilon * s12, 12.0 * epsilon * s12 / r
    if law == "wca":
        return epsilon * (s12 - 2.0 * s6 + 1.0), 12.0 * epsilon * (s12 - s6) / r
    raise ValueError(f"unknown contact law {law!r}")


def write_wall_table(
    path: Path,
    law: str,
    epsilon: float,
    sigma: float,
    keyword: str = "WALL",
    n: int = WALL_TABLE_POINTS,
) -> None:
    """Write a `fix wall/table` file with n points from WALL_TABLE_INNER*sigma to sigma."""
    r = np.linspace(WALL_TABLE_INNER * sigma, sigma, n)
    energy, force = wall_law(law, epsilon, sigma, r)
    lines = [
        f"{WALL_TABLE_HEADER} law={law} epsilon={num(epsilon)} J sigma={num(sigma)} m",
        "",
        keyword,
        f"N {n}",
        "",
    ]
    lines += [
        f"{i + 1} {num(ri)} {ei:.12e} {fi:.12e}"
        for i, (ri, ei, fi) in enumerate(zip(r, energy, force, strict=True))
    ]
    path.write_text("\n".join(lines) + "\n")
