"""Study tables from run folders laid out as the workflow writes them (synthetic values)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from pamflow.analysis.study import pareto_front, preset_table, study_table
from pamflow.plots.study import plot_error_vs_time, plot_pareto

BENCH_HEADER = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"


def fake_run(res: Path, run: str, modulus: float, peak: float, hyst: float, wall: float,
             settle_wall: float = 1.0, height: float = 0.006, pe: float = -1e-3) -> None:
    for stage, seconds in (("equilibrate", settle_wall), ("compression", wall)):
        d = res / run / stage
        d.mkdir(parents=True)
        (d / "run.json").write_text(json.dumps({"steps": 1000, "timestep_s": 1e-6}))
        (d / "log.lammps").write_text(
            f"Loop time of {0.3 * seconds} on 1 procs for 600 steps with 360 atoms\n"
            f"Loop time of {0.5 * seconds} on 1 procs for 400 steps with 360 atoms\n")
        (d / "benchmark.tsv").write_text(BENCH_HEADER + f"{seconds}\t0:00:01\t50\t60\t40\t45"
                                         f"\t0\t0\t90\t{0.9 * seconds}\n")
    pd.DataFrame({"zmin_m": [0.0, 0.001], "zmax_m": [0.01, 0.001 + height],
                  "pe_J": [0.0, pe]}).to_csv(res / run / "equilibrate" / "thermo.csv",
                                             index=False)
    row = {"modulus_MPa": modulus, "peak_stress_MPa": peak, "hysteresis_kJ_m3": hyst,
           "modulus_r2": 0.9, "loss_ratio": 0.5, "catenation_intact": True}
    (res / run / "compression" / "summary.json").write_text(json.dumps({"row": row}))


def point(knob, label, order, run, settings=None):
    return {"reference": "s", "knob": knob, "label": label, "order": order, "run": run,
            "settings": settings or {"dynamics.timestep": label}}


@pytest.fixture
def study(tmp_path):
    fake_run(tmp_path, "fine", 10.0, 2.0, 50.0, wall=40.0)
    fake_run(tmp_path, "mid", 10.5, 2.0, 55.0, wall=10.0)
    fake_run(tmp_path, "coarse", 8.0, 1.0, 50.0, wall=4.0)
    fake_run(tmp_path, "slow_settle", 10.0, 2.0, 50.0, wall=10.0, settle_wall=100.0,
             height=0.0063, pe=-1.1e-3)
    points = [point("timestep", "0.25us", 0, "fine"), point("timestep", "1us", 1, "mid"),
              point("timestep", "2us", 2, "coarse"),
              point("settle", "10us", 0, "slow_settle", {"settle.damping": "10 us"}),
              point("settle", "10ms", 1, "mid", {"settle.damping": "10 ms"}),
              point("preset", "paper", 0, "fine", {}), point("preset", "balanced", 1, "mid", {})]
    return tmp_path, study_table(points, tmp_path, "compression")


def test_errors_are_relative_to_the_first_setting(study):
    res, t = study
    ts = t[t["knob"] == "timestep"].set_index("label")
    assert ts.loc["1us", "err_modulus"] == pytest.approx(0.05)
    assert ts.loc["1us", "err_hysteresis"] == pytest.approx(0.1)
    assert ts.loc["2us", "err_peak_stress"] == pytest.approx(0.5)
    assert ts.loc["2us", "err_max"] == pytest.approx(0.5)
    assert ts.loc["2us", "speedup_protocol"] == pytest.approx(10.0)
    assert ts.loc["2us", "protocol_loop_s"] == pytest.approx(0.8 * 4.0)  # LAMMPS loops only
    assert ts.loc["2us", "speedup_protocol_loop"] == pytest.approx(10.0)
    # the reference is the sweep's order-0 setting wherever it is listed, not the first row
    # (its own error, 0, and speed-up, 1, hold by construction and are not checked)
    shuffled = [point("timestep", "2us", 2, "coarse"), point("timestep", "1us", 1, "mid"),
                point("timestep", "0.25us", 0, "fine")]
    again = study_table(shuffled, res, "compression").set_index("label")
    for column in ("err_modulus", "err_hysteresis", "err_peak_stress", "speedup_protocol"):
        assert again[column].to_dict() == pytest.approx(ts[column].to_dict()), column


def test_settle_knobs_are_timed_on_the_settle_and_compare_the_settled_state(study):
    _, t = study
    st = t[t["knob"] == "settle"].set_index("label")
    assert (st["acts_on"] == "equilibrate").all()
    assert st.loc["10ms", "knob_wall_s"] == 1.0
    assert st.loc["10ms", "speedup_knob"] == pytest.approx(100.0)
    assert st.loc["10ms", "err_settle_height"] == pytest.approx(0.3e-3 / 6.3e-3)
    assert st.loc["10ms", "err_settle_pe"] == pytest.approx(0.1 / 1.1)


def test_preset_table_speedups(study):
    _, t = study
    p = preset_table(t).set_index("preset")
    assert p.loc["balanced", "compared_with"] == "paper"
    assert p.loc["balanced", "speedup_protocol"] == pytest.approx(4.0)
    assert p.loc["balanced", "speedup_total"] == pytest.approx(41.0 / 11.0)
    assert p.loc["balanced", "err_modulus"] == pytest.approx(0.05)


def test_pareto_front_keeps_only_undominated_settings():
    time = np.array([40.0, 10.0, 4.0, 12.0, 1.0])
    err = np.array([0.0, 0.05, 0.2, 0.01, np.nan])
    assert pareto_front(time, err).tolist() == [2, 1, 3, 0]


def test_plots_are_written(study, tmp_path):
    _, t = study
    plot_error_vs_time(t, tmp_path / "e.png")
    plot_pareto(t, tmp_path / "p.png")
    assert (tmp_path / "e.png").stat().st_size > 10_000
    assert (tmp_path / "p.png").stat().st_size > 10_000


def test_drag_table_extrapolates_to_zero_speed(tmp_path):
    from pamflow.analysis.study import drag_table
    from pamflow.plots.study import plot_drag

    points = []
    for i, cm_s in enumerate([0.5, 1.0, 2.0]):
        v = cm_s / 100
        fake_run(tmp_path, f"r{i}", 1.0 + 100 * v, 0.5 + 50 * v, 10.0 + 400 * v, wall=1 / v)
        points.append(point("rate", f"{cm_s}cm_s", i, f"r{i}",
                            {"protocols.compression.rate": f"{cm_s} cm/s"}))
    fake_run(tmp_path, "qs", 1.2, 0.6, 11.0, wall=500.0)
    points.insert(0, point("rate", "quasistatic", 0, "qs",
                           {"protocols.compression.quasistatic": {"increments": 10}}))
    for p in points[1:]:
        p["order"] += 1
    table = study_table(points, tmp_path, "compression")
    drag = drag_table(table).set_index("quantity")
    h = drag.loc["hysteresis_kJ_m3"]
    assert h["zero_rate_extrapolation"] == pytest.approx(10.0)
    assert h["at_paper_rate"] == pytest.approx(14.0)
    assert h["fraction_surviving"] == pytest.approx(10.0 / 14.0)
    assert h["quasistatic_fraction"] == pytest.approx(11.0 / 14.0)
    assert drag.loc["modulus_MPa", "slope_per_m_s"] == pytest.approx(100.0)
    plot_drag(table, drag_table(table), tmp_path / "d.png")
    assert (tmp_path / "d.png").stat().st_size > 10_000
