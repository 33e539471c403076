"""Shared fixtures: tiny scenes built from config dicts, the way users write them."""

from __future__ import annotations

import copy
from typing import Any

import pytest

# Session fixtures that run a whole workflow: the tests that use one share a pytest-xdist
# worker (group), so under `make test` (-n 2 --dist loadgroup) each runs once.
SHARED_RUNS = {"ci_run": "ci_run", "ci_moduli": "ci_run", "ci_summary": "ci_run",
               "workflow_run": "workflow_run"}


def xdist_groups(items: list[tuple[str, set[str]]]) -> dict[str, str]:
    """Group name of each test id, from (test id, fixture names) pairs.

    A test's module and every shared run it uses must sit on one worker, since module-scoped
    fixtures (a LAMMPS run, a SLURM cluster) and session runs would otherwise be set up once
    per worker. So groups are the connected components of modules and shared runs: a module
    with one test on `ci_moduli` puts all its tests, and every other module on `ci_run`, in
    one group. A component is named by its shared runs, or by its module if it has none."""
    parent: dict[str, str] = {}

    def find(x: str) -> str:
        parent.setdefault(x, x)
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    def module(nodeid: str) -> str:
        return "module:" + nodeid.split("::")[0]

    for nodeid, fixtures in items:
        find(module(nodeid))
        for run in {SHARED_RUNS[f] for f in fixtures if f in SHARED_RUNS}:
            parent[find("run:" + run)] = find(module(nodeid))
    members: dict[str, set[str]] = {}
    for node in list(parent):
        members.setdefault(find(node), set()).add(node)

    def name(root: str) -> str:
        runs = sorted(n[4:] for n in members[root] if n.startswith("run:"))
        return "+".join(runs) if runs else root[7:]

    return {nodeid: name(find(module(nodeid))) for nodeid, _ in items}


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Mark each test with its xdist_group (xdist_groups) for pytest-xdist's loadgroup; an
    explicit xdist_group mark wins. Without xdist the marks do nothing."""
    groups = xdist_groups([(item.nodeid, set(getattr(item, "fixturenames", ())))
                           for item in items])
    for item in items:
        if not item.get_closest_marker("xdist_group"):
            item.add_marker(pytest.mark.xdist_group(groups[item.nodeid]))


TINY_SCENE: dict[str, Any] = {
    "lattice": {
        "topology": "J4",
        "cells": [1, 1, 1],
        "R": "2.68 mm",
        "d": "0.80 mm",
        "points": 40,
        "mass": "10 g",
    },
    "effects": {
        "contact": {"law": "wca", "epsilon": "0.01 J", "sigma": "1.12 mm"},
        "gravity": {"g": "9.81 m/s^2"},
    },
    "dynamics": {"timestep": "1 us", "damping": "100 us"},
    "settle": {
        "timestep": "5 us",
        "check_every": 1000,
        "min_steps": 2000,
        "max_steps": 200000,
        "ke_per_ring": "1e-9 J",
        "calm_checks": 2,
    },
    "protocols": {
        "compression": {"strain": 0.05, "rate": "20 cm/s", "output_every": 50},
        "shear": {"strain": 0.05, "rate": "20 cm/s", "layer": 0.3, "output_every": 50},
    },
}


def make_config(**changes: Any) -> dict[str, Any]:
    """A one-scene config ('tiny'); `changes` maps dotted paths to new values (None deletes)."""
    scene = copy.deepcopy(TINY_SCENE)
    for path, value in changes.items():
        keys = path.split(".")
        node = scene
        for k in keys[:-1]:
            node = node.setdefault(k, {})
        if value is None:
            node.pop(keys[-1], None)
        else:
            node[keys[-1]] = value
    return {"scenes": {"tiny": scene}}


def past_the_config_check(scene, protocol: str, timestep: float):
    """The scene with a protocol timestep the config check would refuse (omega*dt >= 2), for
    testing what LAMMPS and the runtime monitors do with it."""
    from dataclasses import replace

    spec = replace(scene.protocols[protocol], timestep=timestep)
    return replace(scene, protocols={**scene.protocols, protocol: spec})


def run_chain(results, config, stages=None):
    """Build the 'tiny' scene's lattice and run its stages (all, or `stages`) on real LAMMPS."""
    from pamflow.config import load_scenes
    from pamflow.lattice_files import build_lattice_files
    from pamflow.stages.runner import run_stage

    scene = load_scenes(config)["tiny"]
    build_lattice_files(scene, results / "tiny" / "lattice")
    infos = {}
    for stage in stages or scene.stages:
        infos[stage] = run_stage(scene, stage, results, threads=1)
    return scene, infos


@pytest.fixture
def tiny_config() -> dict[str, Any]:
    return make_config()


@pytest.fixture(scope="session")
def ci_run(tmp_path_factory):
    """One local run of config/ci.yaml (snakemake --cores 2): its folder and moduli, shared
    by the regression tests and the SLURM executor test."""
    from pamflow.regression import run_ci_config

    wd = tmp_path_factory.mktemp("ci")
    return wd, run_ci_config(wd)


@pytest.fixture(scope="session")
def ci_moduli(ci_run):
    return ci_run[1]


@pytest.fixture(scope="session")
def ci_summary(ci_run):
    import pandas as pd

    return pd.read_csv(ci_run[0] / "results" / "tables" / "summary.csv")
