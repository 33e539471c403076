"""config/paper.yaml builds the paper's samples: ring counts of Table 1 / Figs. 2-3."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
import yaml

from pamflow.config import load_scenes
from pamflow.geometry import lattice_from_spec
from pamflow.scene import SHAREABLE_STAGES, stage_key

PAPER = Path(__file__).resolve().parents[2] / "config" / "paper.yaml"
# The paper's counts; T6 Fig. 3 reports 198 rings, the 3a x 3a x 3.5a trim of the net gives 195
# (the nearest trims give 124 or 195; the 3 rings' difference is stated in config/paper.yaml).
EXPECTED_RINGS = {"fig2_J4": 384, "fig2_T6": 543, "fig3_J4_r1": 162, "fig3_J4_charged_r1": 162,
                  "fig3_T6_r1": 195, "fig3_T6_charged_r1": 195, "T_shape": 192, "ladder": 540}


@pytest.fixture(scope="module")
def scenes():
    return load_scenes(yaml.safe_load(PAPER.read_text()))


@pytest.mark.parametrize("name", sorted(EXPECTED_RINGS))
def test_paper_scene_ring_count(scenes, name):
    assert len(lattice_from_spec(scenes[name].lattice).centres) == EXPECTED_RINGS[name]


@pytest.mark.parametrize("name", ["fig2_T6", "fig3_T6_r1"])
def test_paper_trims_are_not_on_a_lattice_plane(scenes, name):
    """A trim bound on a plane of ring centres makes the count hinge on rounding."""
    spec = scenes[name].lattice
    lo, hi = spec.trim
    for factor in (0.998, 1.002):
        moved = dataclasses.replace(spec, trim=(lo, tuple(h * factor for h in hi)))
        assert len(lattice_from_spec(moved).centres) == EXPECTED_RINGS[name], factor


@pytest.mark.parametrize("fit,full", [("fig3_J4_qs_fit", "fig3_J4_qs"),
                                      ("fig3_J4_charged_qs_fit", "fig3_J4_charged_qs"),
                                      ("fig3_T6_qs_calm_fit", "fig3_T6_qs_calm")])
def test_quasistatic_fit_twins_are_the_first_increments_of_the_whole_cycle(scenes, fit, full):
    """A `_fit` twin runs only the modulus' fit range quasi-statically: the same settle and
    charge relax as its whole-cycle twin (simulated once), the same strain per increment and
    relax criterion, and its amplitude is the analysis' fit range."""
    config = yaml.safe_load(PAPER.read_text())
    for k in (1, 2, 3):
        a, b = scenes[f"{fit}_r{k}"], scenes[f"{full}_r{k}"]
        for stage in SHAREABLE_STAGES:
            if stage in b.stages:
                assert stage_key(a, stage) == stage_key(b, stage), (k, stage)
        qa, qb = a.protocols["compression"], b.protocols["compression"]
        assert qa.strain / qa.quasistatic.increments == qb.strain / qb.quasistatic.increments
        assert dataclasses.replace(qa.quasistatic, increments=0) == \
            dataclasses.replace(qb.quasistatic, increments=0)
        assert (qa.rate, qa.output_every) == (qb.rate, qb.output_every)
        assert qa.strain == config["analysis"]["fit_strain_max"]


def test_t_shape_rest10_differs_from_t_shape_only_in_its_settle_tolerance(scenes):
    """T_shape_rest10 is T_shape started from a looser rest state: the same lattice, effects,
    dynamics and actuation, the settle stopped at 10 % of a ring's weight instead of 1 %."""
    a, b = scenes["T_shape_rest10"], scenes["T_shape"]
    assert a.lattice == b.lattice
    assert (a.settle.residual_force, b.settle.residual_force) == (0.1, 0.01)
    assert dataclasses.replace(a.settle, residual_force=b.settle.residual_force,
                               ke_per_ring=b.settle.ke_per_ring) == b.settle
    for field in ("contact", "gravity", "charge", "dynamics", "protocols", "health"):
        assert getattr(a, field) == getattr(b, field), field


@pytest.mark.parametrize("twin,dt", [("fig3_J4_dt01", 0.1e-6), ("fig3_J4_dt025", 0.25e-6),
                                    ("fig3_J4_dt05", 0.5e-6), ("fig3_J4_dt2", 2e-6),
                                    ("fig3_J4_ppm1", 1.000001e-6), ("fig3_J4_ppm2", 1.000002e-6),
                                    ("fig3_J4_ppm3", 1.000003e-6)])
def test_timestep_twins_differ_from_fig3_j4_only_in_the_compression_timestep(scenes, twin, dt):
    """The dt and ppm twins run fig3_J4's compression on its settles (shared: the same stage
    view) at another timestep, sampled over the same 200 us intervals of simulated time."""
    for k in (1, 2, 3):
        a, b = scenes[f"{twin}_r{k}"], scenes[f"fig3_J4_r{k}"]
        assert stage_key(a, "equilibrate") == stage_key(b, "equilibrate"), k
        ca, cb = a.protocols["compression"], b.protocols["compression"]
        assert (ca.timestep, cb.timestep) == (pytest.approx(dt), None)
        # the same 200 us intervals (to the ppm twins' ppm)
        assert ca.output_every * dt == pytest.approx(cb.output_every * b.dynamics.timestep,
                                                     rel=1e-5)
        assert dataclasses.replace(ca, timestep=None, output_every=0, dump_every=0) == \
            dataclasses.replace(cb, output_every=0, dump_every=0)
        assert (a.contact, a.dynamics, a.lattice) == (b.contact, b.dynamics, b.lattice)


@pytest.mark.parametrize("at_rest,paper,uncharged", [
    ("fig3_J4_charged_qs_fit_calm_1ms", "fig3_J4_charged", "fig3_J4_qs_fit_calm_1ms"),
    ("fig3_T6_charged_qs_fit_calm_1ms", "fig3_T6_charged", "fig3_T6_qs_calm_fit_1ms"),
    ("fig3_J4_charged_relax1ms_qs_fit_calm_1ms", "fig3_J4_charged_relax1ms",
     "fig3_J4_qs_fit_calm_1ms")])
def test_charged_at_rest_shares_the_charge_relax_and_holds_like_its_uncharged_twin(
        scenes, at_rest, paper, uncharged):
    """A charged scene at rest compresses the charged paper scene's charge relax (shared, not
    repeated) with its uncharged twin's quasi-static protocol, so the two compare paired."""
    for k in (1, 2, 3):
        a, b, u = (scenes[f"{n}_r{k}"] for n in (at_rest, paper, uncharged))
        for stage in ("equilibrate", "charge"):
            assert stage_key(a, stage) == stage_key(b, stage), (k, stage)
        assert stage_key(a, "equilibrate") == stage_key(u, "equilibrate"), k
        assert a.protocols["compression"] == u.protocols["compression"], k
        assert a.contact == u.contact and a.contact.law == "wca"


def test_more_replicas_overlay_keeps_replicas_1_to_3(scenes):
    """config/fig3_more_replicas.yaml adds replicas of fig3_J4 (to 8) and fig3_T6 (to 5); 1-3
    stay the runs of config/paper.yaml (same lattice realisation, same settle and compression
    views), so all can be pooled."""
    from snakemake.utils import update_config

    config = yaml.safe_load(PAPER.read_text())
    update_config(config, yaml.safe_load((PAPER.parent / "fig3_more_replicas.yaml").read_text()))
    more = load_scenes(config)
    for name, n in (("fig3_J4", 8), ("fig3_T6", 5)):
        for k in (1, 2, 3):
            a, b = more[f"{name}_r{k}"], scenes[f"{name}_r{k}"]
            assert a.lattice == b.lattice, (name, k)
            for stage in ("equilibrate", "compression"):
                assert stage_key(a, stage) == stage_key(b, stage), (name, k, stage)
        seeds = {more[f"{name}_r{k}"].lattice.replica_seed for k in range(1, n + 1)}
        assert len(seeds) == n and f"{name}_r{n + 1}" not in more


def test_at_rest_on_two_relax_drags_differs_only_in_the_relax(scenes):
    """The charged J4 at rest after the 1 ms relax pairs with the one after the 100 us relax:
    the same settle and holds, a different charge relax (its drag, nothing else)."""
    for k in (1, 2, 3):
        a = scenes[f"fig3_J4_charged_relax1ms_qs_fit_calm_1ms_r{k}"]
        b = scenes[f"fig3_J4_charged_qs_fit_calm_1ms_r{k}"]
        assert stage_key(a, "equilibrate") == stage_key(b, "equilibrate"), k
        assert stage_key(a, "charge") != stage_key(b, "charge"), k
        assert a.protocols == b.protocols and a.contact == b.contact, k
        assert dataclasses.replace(a.charging, damping=None) == b.charging, k
