"""The series is the mean over every step of its interval, on real LAMMPS, against numpy.

One point is driven (fix move, so its position at every step is known exactly) into the
top wall of an Eq. 1 wall table (1 J, 0.89 mm: the fig3 walls), through r = sigma where the
force jumps by 12 eps/sigma = 13.5 kN. The oracle is the wall table itself, linearly
interpolated by numpy at the point's position at every step: the averaged series must equal
its mean over each output interval, and the sampled series (`average=False`, the old
`ave/time N 1 N`) its value at the output step; the two differ by kN where the point
crosses sigma, so either assertion fails on the other fix."""

from __future__ import annotations

import numpy as np
import pytest

from pamflow.lammps.deck import Deck, num
from pamflow.lammps.effects import series_block
from pamflow.lammps.run import run_deck
from pamflow.lammps.tables import write_wall_table
from pamflow.stages.series import read_series

pytestmark = pytest.mark.lammps

EPS, SIGMA = 1.0, 0.89e-3  # J, m: the paper's Eq. 1 walls
DT = 1e-6  # s
EVERY = 50  # steps per output interval
STEPS = 500
ZWALL = 0.01  # m, the top wall
R0 = 1.05 * SIGMA  # start distance from the wall
SPEED = 0.02 * SIGMA / (EVERY * DT)  # 0.02 sigma per interval: crosses sigma at step 125


def deck(average: bool) -> str:
    d = Deck(["one point driven into an Eq. 1 wall at constant speed"])
    d.add("System", "units           si", "atom_style      atomic", "boundary        f f f",
          "atom_modify     map array",
          "region          box block -0.01 0.01 -0.01 0.01 0 0.02",
          "create_box      1 box", f"create_atoms    1 single 0 0 {num(ZWALL - R0)}",
          "mass            1 1e-3")
    d.add("Top wall, Eq. 1 tabulated as in pamflow's decks",
          f"fix             walls all wall/table linear 2000 zhi {num(ZWALL)} walls.table "
          f"WALL {num(SIGMA)}")
    d.add("Prescribed motion: z(step) = z0 + v dt step", f"fix             drive all move "
          f"linear 0 0 {num(SPEED)}", f"timestep        {num(DT)}",
          "variable        t equal time", "variable        z equal z[1]",
          "variable        fwall equal f_walls[1]")
    series_block(d, EVERY, ["v_t", "v_z", "v_fwall"], average=average)
    d.add("Run", f"run             {STEPS}", 'print           "PAMFLOW_DONE"')
    return d.render()


def table_force(r: np.ndarray) -> np.ndarray:
    """|F| of the wall table at distances r (linear interpolation, 0 from sigma on)."""
    rows = [ln.split() for ln in open("walls.table") if ln[:1].isdigit()]
    rt, ft = (np.array([float(x[k]) for x in rows]) for k in (1, 3))
    return np.where(r < SIGMA, np.interp(r, rt, ft), 0.0)


@pytest.mark.parametrize("average", [True, False], ids=["averaged", "sampled"])
def test_series_is_the_interval_mean_of_a_jumping_wall_force(tmp_path, monkeypatch, average):
    monkeypatch.chdir(tmp_path)
    write_wall_table(tmp_path / "walls.table", "eq1", EPS, SIGMA)
    (tmp_path / "deck.lmp").write_text(deck(average))
    run_deck(tmp_path, threads=1)
    s = read_series(tmp_path / "series.txt")

    steps = np.arange(STEPS + 1)
    z = (ZWALL - R0) + SPEED * DT * steps  # the point at every step
    force = table_force(ZWALL - z)
    ends = s["step"].to_numpy()
    if average:
        assert ends.tolist() == list(range(EVERY, STEPS + 1, EVERY))  # no row at step 0
        window = ends[:, None] - np.arange(EVERY)[None, :]  # steps S-EVERY+1 .. S
        expect_f, expect_z = force[window].mean(axis=1), z[window].mean(axis=1)
        expect_t = (ends - (EVERY - 1) / 2) * DT  # the middle of the interval
        other = force[ends]
    else:
        assert ends.tolist() == list(range(0, STEPS + 1, EVERY))
        expect_f, expect_z, expect_t = force[ends], z[ends], ends * DT
        window = ends[1:, None] - np.arange(EVERY)[None, :]
        other = np.concatenate(([0.0], force[window].mean(axis=1)))

    # the scene discriminates: where the point crosses sigma (interval 101..150) the mean
    # and the single sample differ by a good part of the 13.5 kN jump
    jump = 12 * EPS / SIGMA
    assert np.abs(expect_f - other).max() > 0.3 * jump
    # fix ave/time writes 6 significant digits
    assert s["force_N"].to_numpy() == pytest.approx(expect_f, rel=1e-5, abs=1e-6 * jump)
    # (z: 1e-4 sigma, against the 0.01 sigma between an interval's mean and its last step)
    assert s["v_z"].to_numpy() == pytest.approx(expect_z, rel=1e-5)
    assert s["time_s"].to_numpy() == pytest.approx(expect_t, rel=1e-5)
