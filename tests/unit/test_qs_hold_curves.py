"""benchmarks/qs_hold_curves.py finds a quasi-static run's holds in its series."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
from qs_hold_curves import holds, states_at  # noqa: E402


def series(steps_per_move: int = 3, steps_per_hold: int = 4) -> pd.DataFrame:
    """Two loading increments (wall moving, then held) and one unloading one, every 0.1 s."""
    strain = [0.0]
    for target in (0.01, 0.02):
        strain += list(np.linspace(strain[-1], target, steps_per_move + 1)[1:-1])
        strain += [target] * steps_per_hold
    leg = [1] * len(strain)
    strain += [0.015, 0.01, 0.01, 0.01]
    leg += [-1] * 4
    n = len(strain)
    return pd.DataFrame({"step": np.arange(1, n + 1) * 200, "time_s": np.arange(n) * 0.1,
                         "leg": leg, "strain": strain, "stress_Pa": np.linspace(0, 1, n)})


def test_holds_are_the_loading_rows_at_each_target_strain():
    s = series()
    h = holds(s)
    assert sorted(h["increment"].unique()) == [1, 2]
    first, second = h[h["increment"] == 1], h[h["increment"] == 2]
    assert (first["strain"] == 0.01).all() and (second["strain"] == 0.02).all()
    assert len(first) == len(second) == 4
    # the time since each hold began: 0, 0.1, 0.2, 0.3 s
    assert first["hold_s"].to_numpy() == pytest.approx([0, 0.1, 0.2, 0.3])
    assert second["hold_s"].to_numpy() == pytest.approx([0, 0.1, 0.2, 0.3])
    assert (h["leg"] > 0).all()  # the unloading hold at 1 % is not a loading increment


def test_a_run_still_moving_its_wall_has_no_hold():
    s = series().iloc[:3]  # start and the first two rows of the wall's move
    assert holds(s).empty


def test_states_at_picks_the_row_nearest_each_hold_time_and_the_last():
    s = series(steps_per_hold=6).assign(force_N=0.0, floor_force_N=0.0, ke_per_ring_J=1e-9)
    h = holds(s)  # holds of 0, 0.1, ..., 0.5 s
    got = states_at(h, times=(0.1, 0.22, 2.0))
    first = got[got["increment"] == 1]
    # 0.1 s, 0.2 s (nearest 0.22), no row for 2 s (never reached), then the last row (0.5 s)
    assert first["hold_s"].to_numpy() == pytest.approx([0.1, 0.2, 0.5])
    assert first["last"].tolist() == [False, False, True]
    assert not first["relaxed"].any()  # the synthetic series has no relaxed column
    held = h[h["increment"] == 1].set_index("step")["stress_Pa"]
    assert first["stress_Pa"].tolist() == held.loc[first["step"]].tolist()
