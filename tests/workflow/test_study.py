"""`snakemake accuracy_cost` end to end on a tiny study: runs, benchmarks, tables, plots."""

from __future__ import annotations

import pandas as pd
import pytest

from tests.workflow.test_snakemake import snakemake

pytestmark = pytest.mark.workflow

STUDY = """
scenes:
  cell:
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 40, mass: 10 g}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {timestep: 5 us, check_every: 1000, ke_per_ring: 1e-9 J}
    protocols:
      compression: {strain: 0.04, rate: 20 cm/s, output_every: 20}
presets:
  fine: {set: {dynamics.timestep: 0.5 us}}
  same: {set: {dynamics.timestep: 1 us}}
study:
  set: {protocols.compression.rate: 40 cm/s}
  presets: [fine, same]
  sweeps:
    cell:
      timestep: {key: dynamics.timestep, values: [0.5 us, 1 us]}
      settle:
        labels: [20ms, 5ms]
        values: [{settle.damping: 20 ms}, {settle.damping: 5 ms}]
"""


@pytest.fixture(scope="module")
def study_run(tmp_path_factory):
    wd = tmp_path_factory.mktemp("study")
    (wd / "study.yaml").write_text(STUDY)
    proc = snakemake(wd, "accuracy_cost", "--configfile", str(wd / "study.yaml"))
    assert proc.returncode == 0, proc.stderr[-3000:]
    return wd


def test_tables_plots_and_shared_runs(study_run):
    out = study_run / "results" / "study"
    table = pd.read_csv(out / "settings.csv")
    assert len(table) == 6  # 2 timesteps + 2 settles + 2 presets
    # 0.5 us = preset fine; 1 us = preset same = settle 20 ms (the scene's own): 3 runs
    assert table["run"].nunique() == 3
    for run in table["run"].unique():
        for stage in ("equilibrate", "compression"):
            assert (study_run / "results" / run / stage / "benchmark.tsv").exists()
    # each sweep's errors are against its order-0 setting's own measured values (that
    # setting's own error is 0 by construction and not checked); a run that differs from the
    # reference's (another timestep, another settle) gives another modulus
    for _, sweep in table.groupby(["reference", "knob"]):
        ref = sweep[sweep["order"] == 0].iloc[0]
        for value, err in (("modulus_MPa", "err_modulus"), ("hysteresis_kJ_m3", "err_hysteresis")):
            expect = (sweep[value] - ref[value]).abs() / abs(ref[value])
            assert sweep[err].to_numpy() == pytest.approx(expect.to_numpy()), err
        assert (sweep.loc[sweep["run"] != ref["run"], "err_modulus"] > 0).all()
    assert (table["protocol_wall_s"] > 0).all()
    assert (table["protocol_timestep_s"].isin([0.5e-6, 1e-6])).all()
    # the settle knob is timed on the settle and compares the settled state
    settle = table[table["knob"] == "settle"]
    assert (settle["acts_on"] == "equilibrate").all()
    assert settle["err_settle_height"].notna().all()
    assert settle["err_settle_com_z"].notna().all()
    # the centre of mass lies between the floor (points rest ~wall sigma 0.89 mm above z = 0)
    # and the top of the sample
    com = table["settle_com_z_m"]
    assert ((com > 0.0008) & (com < table["settle_height_m"] + 0.0009)).all()
    presets = pd.read_csv(out / "presets.csv")
    assert list(presets["preset"]) == ["fine", "same"]
    # twice the timestep, half the steps, up to each of the 2 legs rounding up to whole output
    # intervals (output_every 20). The speed-up is a ratio of measured wall times and this
    # tiny scene is start-up dominated, so only its arithmetic is pinned, not its size (a
    # "> 1" check failed once on a loaded CI machine: 0.79).
    n_fine, n_same = presets["protocol_steps"]
    assert n_fine != n_same and abs(n_fine - 2 * n_same) <= 2 * 20
    fine, same = presets["protocol_wall_s"]
    assert presets["speedup_protocol"].iloc[1] == pytest.approx(fine / same)
    assert list(presets["compared_with"]) == ["fine", "fine"]  # both against the first preset
    for png in ("error_vs_time.png", "pareto.png"):
        assert (out / png).stat().st_size > 10_000


def test_the_main_target_does_not_run_the_study(study_run):
    proc = snakemake(study_run, "--configfile", str(study_run / "study.yaml"), "-n")
    assert proc.returncode == 0
    text = proc.stdout + proc.stderr
    assert "scene=cell" in text  # the default target plans the config's own scene ...
    assert "scene=study_" not in text  # ... and none of the study's runs
