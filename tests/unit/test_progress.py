"""Progress lines of a running stage (pamflow.stages.progress): pure parts and the file tail."""

from __future__ import annotations

import logging
import math

import pytest

from pamflow.config import load_scenes
from pamflow.stages.progress import (
    Sample,
    Target,
    Watcher,
    duration_text,
    fraction_done,
    progress_line,
    read_tail,
    settle_estimate,
    settle_history,
    tail_rows,
    target_for,
)
from tests.conftest import make_config

CYCLE = Target("protocol", total_steps=20000, strain=0.05)


def test_durations_read_at_a_glance():
    assert duration_text(42) == "42 s"
    assert duration_text(750) == "12.5 min"
    assert duration_text(3 * 3600) == "3.0 h"


def test_a_cycle_counts_steps_over_both_legs():
    assert fraction_done(Sample(step=5000), CYCLE) == 0.25
    assert fraction_done(Sample(step=25000), CYCLE) == 1.0


def test_without_the_step_count_the_strain_along_the_legs_says_where_it_is():
    t = Target("protocol", strain=0.1)
    assert fraction_done(Sample(step=1, strain=0.05, leg=1), t) == pytest.approx(0.25)
    assert fraction_done(Sample(step=1, strain=0.05, leg=-1), t) == pytest.approx(0.75)
    probe = Target("protocol", strain=0.1, legs=1)
    assert fraction_done(Sample(step=1, strain=0.05, leg=1), probe) == pytest.approx(0.5)


def test_a_cycle_line_gives_step_time_strain_fraction_and_eta():
    line = progress_line("scene s, stage compression",
                         Sample(step=5000, time_s=0.01, strain=0.025, leg=1), CYCLE, 60.0)
    assert "step 5000" in line and "t = 0.01 s" in line
    assert "strain 0.025 loading (amplitude 0.05)" in line
    assert "25.0% done" in line
    assert "ETA 3.0 min" in line  # a quarter in a minute: three more


def test_a_quasistatic_line_says_how_far_the_increment_is_from_relaxed():
    t = Target("protocol", strain=0.02, relax_ke=1e-9)
    history = [(s, 1e-7 * math.exp(-s / 1000)) for s in range(0, 5001, 500)]  # e-fold / 1000
    line = progress_line("x", Sample(step=5000, strain=0.01, leg=1, ke=history[-1][1]), t,
                         50.0, history=history)  # 10 ms per step
    assert "strain 0.01 loading" in line and "25.0% done" in line
    assert "KE/ring 6.74e-10 J = 0.674 x the relax threshold" in line  # below: no estimate
    far = [(s, 1e-6 * math.exp(-s / 1000)) for s in range(0, 5001, 500)]
    line = progress_line("x", Sample(step=5000, strain=0.01, leg=1, ke=far[-1][1]), t,
                         50.0, history=far)
    # ln(6.74e-9 / 1e-9) = 1.91 e-folds: 1908 steps at 10 ms
    assert "= 6.74 x the relax threshold (below it in ~19 s, from the KE decrease" in line
    rising = [(s, 1e-9 * math.exp(s / 1000)) for s in range(0, 5001, 500)]
    line = progress_line("x", Sample(step=5000, strain=0.01, leg=1, ke=rising[-1][1]), t,
                         50.0, history=rising)
    assert "x the relax threshold," in line  # KE rising (a wall move): no estimate
    assert "relax" not in progress_line("x", Sample(step=5000, strain=0.025, leg=1, ke=1.0),
                                        CYCLE, 60.0)  # a continuous cycle has no threshold


def test_a_resumed_run_counts_its_rate_from_the_checkpoint():
    line = progress_line("x", Sample(step=15000, strain=0.025, leg=-1), CYCLE, 60.0,
                         start_step=10000)
    assert "75.0% done" in line and "ETA 60 s" in line  # 25 % per minute since 10000


def test_the_eta_counts_the_steps_left_at_the_recent_step_rate():
    # 5000 steps in 60 s over the run, but the last 1000 steps took 60 s: load went up
    line = progress_line("x", Sample(step=5000, strain=0.025, leg=1), CYCLE, 60.0,
                         recent=(60.0, 1000))
    assert "25.0% done" in line and "ETA 15.0 min" in line  # 15000 steps at 60 ms


def test_a_settle_eta_uses_the_recent_step_rate_too():
    t = Target("settle", ke_threshold=1e-9, max_steps=100000)
    history = [(s, 1e-5 * math.exp(-s / 1000)) for s in range(1000, 5001, 500)]
    left = 1000 * math.log(1e4) - 5000
    line = progress_line("x", Sample(step=5000, ke=history[-1][1]), t, 50.0,
                         history=history, recent=(10.0, 500))
    assert f"ETA ~{duration_text(left * 0.02)} (estimate" in line


def test_an_actuation_line_gives_the_time_against_the_duration():
    t = Target("duration", total_steps=1000, duration=2e-3)
    line = progress_line("x", Sample(step=250, time_s=5e-4), t, 10.0)
    assert "t = 0.0005 s" in line and "of 0.002 s" in line and "25.0% done" in line
    assert "ETA 30 s" in line


def test_a_settle_extrapolates_the_ke_decrease_and_says_it_is_an_estimate():
    t = Target("settle", ke_threshold=1e-9, max_steps=100000, calm_steps=2000)
    history = [(s, 1e-5 * math.exp(-s / 1000)) for s in range(1000, 5001, 500)]
    assert settle_estimate(history, 1e-9) == pytest.approx(1000 * math.log(1e4) - 5000)
    line = progress_line("x", Sample(step=5000, time_s=0.025, ke=history[-1][1]), t, 50.0,
                         history=history)
    assert "x threshold" in line and "5.0% of max_steps 100000" in line
    left = 1000 * math.log(1e4) - 5000 + 2000  # steps to the threshold, then the calm checks
    assert f"ETA ~{duration_text(left * 0.01)} (estimate" in line


def test_a_settle_below_its_threshold_counts_the_calm_steps_already_behind():
    t = Target("settle", ke_threshold=1e-9, max_steps=100000, calm_steps=3000)
    history = [(4000, 2e-9), (5000, 8e-10), (6000, 5e-10), (7000, 3e-10)]
    line = progress_line("x", Sample(step=7000, ke=3e-10), t, 70.0, history=history)
    assert f"ETA ~{duration_text(1000 * 0.01)} (KE below" in line  # 3000 - (7000 - 5000) left
    calm = [(s, 1e-10) for s in range(4000, 8001, 1000)]
    line = progress_line("x", Sample(step=8000, ke=1e-10), t, 80.0, history=calm)
    assert f"ETA ~{duration_text(0)} (KE below the threshold: the calm checks" in line


def test_a_settle_whose_ke_does_not_decrease_has_no_eta():
    t = Target("settle", ke_threshold=1e-9, max_steps=100000)
    history = [(s, 1e-6) for s in range(1000, 5001, 500)]
    line = progress_line("x", Sample(step=5000, ke=1e-6), t, 50.0, history=history)
    assert "no ETA" in line and "1e+03 x threshold" in line
    # but the step rate and the bound it gives: 95000 steps to max_steps at 10 ms
    assert "10 ms/step" in line and f"at most {duration_text(95000 * 0.01)} to max_steps" in line
    line = progress_line("x", Sample(step=5000, ke=1e-6), t, 50.0, history=history,
                         recent=(20.0, 1000))  # the recent rate, 20 ms a step
    assert "20 ms/step" in line and f"at most {duration_text(95000 * 0.02)}" in line


def test_before_the_first_row_the_line_says_lammps_is_starting():
    assert "no output yet" in progress_line("x", None, CYCLE, 3.0)


def test_targets_of_the_stages():
    scene = load_scenes(make_config())["tiny"]
    settle = target_for(scene, "equilibrate")
    assert settle.kind == "settle" and settle.ke_threshold == pytest.approx(1e-9)
    assert settle.max_steps == 200000 and settle.calm_steps == 2000
    assert target_for(scene, "compression").strain == pytest.approx(0.05)
    assert target_for(scene, "shear", probe=True).legs == 1


SERIES = ("# Time-averaged data for fix series\n"
          "# TimeStep v_t v_leg v_ztop v_strain v_fwall v_stress f_walls[1] v_ke_ring\n")


def write_series(folder, steps, leg: int, strain) -> None:
    """A compression series.txt with one row per step of `steps` on `leg`, strain(step)."""
    rows = "".join(f"{s} {s * 1e-6} {leg} 0 {strain(s)} 0 0 0 1e-6\n" for s in steps)
    (folder / "series.txt").write_text(SERIES + rows)


def test_the_watcher_reads_complete_rows_and_the_cycle_length(tmp_path, caplog):
    rows = "".join(f"{s} {s * 1e-6} 1 0 {s / 20000 * 0.1} 0 0 0 1e-6\n"
                   for s in range(50, 5001, 50))
    (tmp_path / "series.txt").write_text(SERIES + rows + "5050 0.00")  # a torn last row
    (tmp_path / "protocol.json").write_text('{"steps_per_leg": 10000}')
    names, got = read_tail(tmp_path / "series.txt", nbytes=400)
    assert names[0] == "TimeStep" and got[-1][0] == 5000 and len(got) < 100
    w = Watcher("scene tiny, stage compression", tmp_path, "series.txt",
                Target("protocol", strain=0.05), every=1)
    with caplog.at_level(logging.INFO, logger="pamflow"):
        w(60.0)
    assert "step 5000" in caplog.text and "25.0% done" in caplog.text
    assert "ETA 3.0 min" in caplog.text


def test_a_cut_tail_drops_its_first_fragment_and_the_settle_fits_its_second_half():
    names = SERIES.splitlines()[1][2:].split()
    full = "".join(f"{s} 0 0 0 0 0 0 0 {1e-6 * 0.9 ** (s / 100)}\n"
                   for s in range(100, 1001, 100)).encode()
    cut = full[1:]  # starts inside the first row, whose fragment "00 0 ... 9e-07" parses
    assert tail_rows(names, full, cut=False)[0][0] == 100
    assert tail_rows(names, cut, cut=False)[0][0] == 0  # what keeping the fragment reads
    assert tail_rows(names, cut, cut=True)[0][0] == 200
    history = settle_history(names, tail_rows(names, full, cut=False))
    assert [s for s, _ in history] == [600, 700, 800, 900, 1000]
    assert history[0][1] == pytest.approx(1e-6 * 0.9 ** 6)
    assert settle_history(names[:-1], [[1.0] * 8]) == []  # no KE column: not a settle


def test_run_deck_calls_the_watcher_while_lammps_runs_and_survives_a_failing_one(
        monkeypatch, tmp_path, caplog):
    import time

    from pamflow.lammps import run as lammps_run

    class Proc:
        returncode = 0

    def slow_run(cmd, cwd, stdout, **kw):  # LAMMPS, 0.5 s long
        time.sleep(0.5)
        stdout.write("PAMFLOW_DONE\n")
        return Proc()

    monkeypatch.setattr(lammps_run.subprocess, "run", slow_run)
    monkeypatch.setattr(lammps_run, "lmp_executable", lambda: "lmp")
    seen: list[float] = []
    lammps_run.run_deck(tmp_path, watch=seen.append, watch_every=0.1)
    assert len(seen) >= 2 and seen == sorted(seen) and 0.05 < seen[0] < 0.5

    def broken(elapsed):
        raise RuntimeError("no series")

    with caplog.at_level(logging.WARNING):
        lammps_run.run_deck(tmp_path, watch=broken, watch_every=0.1)  # the run still counts
    assert "progress report failed (no series)" in caplog.text


def test_the_watcher_eta_follows_a_change_of_step_rate(tmp_path, monkeypatch):
    from pamflow.stages import progress

    monkeypatch.setattr(progress, "RATE_WINDOW", 100.0)
    (tmp_path / "protocol.json").write_text('{"steps_per_leg": 10000}')
    w = Watcher("x", tmp_path, "series.txt", Target("protocol", strain=0.05), every=1)

    def report(elapsed: float, last: int) -> str:
        write_series(tmp_path, range(50, last + 1, 50), 1, lambda s: s / 20000 * 0.1)
        return w.line(elapsed)

    report(50.0, 1000)
    report(100.0, 2000)  # 20 steps/s so far
    report(200.0, 2500)  # 5 steps/s over the last 100 s: the machine got busy
    line = report(300.0, 3000)
    assert "ETA 56.7 min" in line  # 17000 steps left at 5 steps/s (the run's mean: 10 steps/s)


def test_a_resumed_run_without_a_step_count_measures_its_rate_from_its_own_reports(
        tmp_path):
    # a quasi-static cycle resumed at strain 0.075 on the unloading leg (62.5 % done): its
    # first report has no rate yet, later ones the fraction gained per wall second since it,
    # holds included
    w = Watcher("x", tmp_path, "series.txt", Target("protocol", strain=0.1), every=1)

    def report(elapsed: float, last: int) -> str:
        write_series(tmp_path, range(100050, last + 1, 50), -1,
                     lambda s: 0.075 - (s - 100000) * 1e-6)
        return w.line(elapsed)

    first = report(30.0, 101000)
    assert "63.0% done" in first and "no ETA yet" in first  # not "ETA 18 s"
    report(60.0, 101000)  # a hold: relaxing at the same strain
    line = report(90.0, 106000)  # strain 0.074 -> 0.069: 2.5 % of the cycle in 60 s
    assert "65.5% done" in line and "ETA 13.8 min" in line  # 34.5 % left at 2.5 %/min
