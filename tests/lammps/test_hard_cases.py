"""Hard cases on real LAMMPS (tiny scenes): each completes stably or stops with its diagnosis.

Limits quoted in the README's hard-case table come from these scenes (J4 1x1x2 cells, 40
points, compression at 20 cm/s; see tests/conftest.py for the base scene)."""

from __future__ import annotations

import json

import pytest

from pamflow.config import load_scenes
from pamflow.errors import ConfigError, StageError
from pamflow.lattice_files import build_lattice_files
from pamflow.stages.runner import run_stage
from tests.conftest import make_config, past_the_config_check, run_chain

pytestmark = pytest.mark.lammps

TWO_CELLS = {"lattice.cells": [1, 1, 2], "protocols.shear": None}


def run_changed(results, **changes):
    return run_chain(results, make_config(**changes))


def health(results, stage):
    return json.loads((results / "tiny" / stage / "health.json").read_text())


@pytest.fixture(scope="module")
def settled(tmp_path_factory):
    """One settled tiny J4 that the protocol cases below start from."""
    results = tmp_path_factory.mktemp("settled")
    scene = load_scenes(make_config(**TWO_CELLS))["tiny"]
    build_lattice_files(scene, results / "tiny" / "lattice")
    run_stage(scene, "equilibrate", results, threads=1)
    return results


def compression_with(settled, **changes):
    scene = load_scenes(make_config(**TWO_CELLS, **changes))["tiny"]
    return run_stage(scene, "compression", settled, threads=1)


def test_timestep_near_the_stability_limit_completes(settled):
    info = compression_with(settled, **{"dynamics.damping": "10 ms",
                                        "protocols.compression.timestep": "12 us"})
    h = health(settled, "compression")
    assert info["exit_state"] == "completed" and h["status"] == "ok"
    assert h["catenation"]["intact"]


def test_timestep_past_the_stability_limit_is_refused_by_the_config():
    with pytest.raises(ConfigError) as err:
        load_scenes(make_config(**TWO_CELLS, **{"dynamics.damping": "10 ms",
                                                "protocols.compression.timestep": "20 us"}))
    assert err.value.key == "scenes.tiny.protocols.compression.timestep"
    assert "omega*dt = 2.8" in str(err.value)


def test_timestep_past_the_stability_limit_trips_the_speed_monitor(settled):
    """The runtime monitor, for what the config check cannot foresee: the scene is built at
    12 us (accepted) and its timestep raised to 20 us behind the check's back. The top wall
    meets the sample within a few steps and the integration blows up at once (step 2), so
    the monitors check, and the checkpoints are written, every step here."""
    scene = past_the_config_check(load_scenes(make_config(
        **TWO_CELLS, **{"dynamics.damping": "10 ms", "health.checkpoint_every": 1,
                        "protocols.compression.output_every": 1}))["tiny"],
        "compression", 20e-6)
    with pytest.raises(StageError) as err:
        run_stage(scene, "compression", settled, threads=1)
    assert "faster than health.max_step" in str(err.value)
    h = health(settled, "compression")
    assert h["status"] == "failed"
    assert h["tripped"]["monitor"] == "max_speed"
    assert h["tripped"]["value"] > h["limits"]["max_speed_m_s"]
    assert 0 < h["last_strain"] < 0.05  # stopped on the way down, with the strain recorded
    assert h["last_good_restart"] in ("checkpoint.a.restart", "checkpoint.b.restart")
    assert (settled / "tiny" / "compression" / h["last_good_restart"]).stat().st_size > 0


def test_compression_to_30_percent_stays_catenated(settled):
    info = compression_with(settled, **{"protocols.compression.strain": 0.3})
    h = health(settled, "compression")
    assert h["status"] == "ok" and h["catenation"]["intact"]
    assert h["max_strain"] == pytest.approx(0.3, abs=0.01)
    assert info["catenation_intact"] is True


def test_eq1_contact_cannot_settle_and_says_why(tmp_path):
    """The paper's law: its force jump at r = sigma makes resting contacts chatter until the
    speed monitor stops the settle (measured: step 17600 of this scene at 5 us)."""
    with pytest.raises(StageError) as err:
        run_changed(tmp_path, **TWO_CELLS, **{"effects.contact.law": "eq1",
                                            "settle.max_steps": 40000})
    msg = str(err.value)
    assert "stage 'equilibrate'" in msg
    assert "faster than health.max_step" in msg or "not settled" in msg
    assert "eq1" in msg and "12 eps/sigma" in msg and "settle.contact_law: wca" in msg
    assert health(tmp_path, "equilibrate")["status"] == "failed"


def test_eq1_contact_settled_with_wca_runs_its_protocols(tmp_path):
    _, infos = run_changed(tmp_path, **{"lattice.cells": [1, 1, 2],
                                      "effects.contact.law": "eq1",
                                      "settle.contact_law": "wca"})
    assert "pair_style      lj/cut" in (tmp_path / "tiny/equilibrate/deck.lmp").read_text()
    assert "pair_style      lepton" in (tmp_path / "tiny/compression/deck.lmp").read_text()
    assert all(info["catenation_intact"] for info in infos.values())


def test_one_microcoulomb_per_ring_is_diagnosed(tmp_path):
    """1 uC per ring on 6 rings: ~1 J of Coulomb energy per ring pair against mJ of gravity.
    The rings fly apart (and off the floor) within 100 steps; the speed monitor stops it."""
    with pytest.raises(StageError) as err:
        run_changed(tmp_path, **{"protocols.shear": None,
                               "effects.charge": {"amount": "1 uC", "per": "ring"}})
    assert "stage 'charge'" in str(err.value)
    h = health(tmp_path, "charge")
    assert h["status"] == "failed" and h["tripped"]["monitor"] == "max_speed"
    assert h["tripped"]["step"] <= 1000
    assert (tmp_path / "tiny" / "equilibrate" / "final.restart").exists()


def test_largest_d_over_r_for_this_sigma_is_stable(tmp_path):
    """d = 0.95 mm (d/R 0.35) leaves linked surfaces 0.90 mm apart, just above 0.8 sigma."""
    _, infos = run_changed(tmp_path, **TWO_CELLS, **{"lattice.d": "0.95 mm",
                                                    "lattice.points": 60})
    assert infos["compression"]["catenation_intact"]


@pytest.mark.parametrize("d", ["1.0 mm", "2.2 mm"])
def test_d_over_r_beyond_what_sigma_allows_is_refused_before_any_run(d):
    """2.2 mm is d/R 0.82, inside the J4 tube-overlap limit 0.828, but its linked surfaces
    start 14 um apart against sigma = 1.12 mm: refused by the start-gap rule (0.8 sigma)."""
    with pytest.raises(ConfigError) as err:
        load_scenes(make_config(**{"lattice.d": d, "lattice.points": 60}))
    assert "scenes.tiny.lattice.d" in str(err.value) and "surfaces" in str(err.value)


def test_shear_to_failure_finds_the_limit_then_cycles_below_it(tmp_path):
    _, infos = run_changed(tmp_path, **{"lattice.cells": [1, 1, 2], "protocols.compression": None,
                                      "protocols.shear.strain": 0.6,
                                      "protocols.shear.to_failure": True})
    probe = infos["shear"]["shear_to_failure"]
    # the probe fails by a monitor trip, or, when a ring is launched between two checks, by
    # LAMMPS losing it; either way the last good strain bounds the cycle
    assert probe["failed"]
    assert (probe["tripped"] or {}).get("monitor") in ("min_distance", "max_speed") \
        or "Lost atoms" in probe["cause"], probe
    smax = probe["max_sustainable_strain"]
    assert 0 < smax < 0.6
    assert probe["cycle_strain"] == pytest.approx(0.9 * smax)
    h = health(tmp_path, "shear")
    assert h["status"] == "ok" and h["catenation"]["intact"]
    assert h["max_strain"] == pytest.approx(0.9 * smax, rel=0.05)  # the cycle reached it
    assert json.loads((tmp_path / "tiny/shear/failure.json").read_text())["failed"]
