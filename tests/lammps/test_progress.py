"""A real stage reports its progress with an ETA while LAMMPS runs (pamflow.stages.progress).

The tiny cube settles, then compresses slowly (1 cm/s: a few seconds of wall time) with a
report every 0.5 s instead of 30 s; the reports go to the logger "pamflow.progress"."""

from __future__ import annotations

import logging
import re

import pytest

from tests.conftest import make_config, run_chain

pytestmark = pytest.mark.lammps


def test_a_running_stage_reports_step_fraction_and_eta(tmp_path, monkeypatch, caplog):
    monkeypatch.setenv("PAMFLOW_PROGRESS_EVERY", "0.5")
    config = make_config(**{"protocols.shear": None,
                            "protocols.compression.rate": "1 cm/s"})
    with caplog.at_level(logging.INFO, logger="pamflow"):
        run_chain(tmp_path, config, stages=["equilibrate", "compression"])
    lines = [r.getMessage() for r in caplog.records if r.name == "pamflow.progress"]
    settle = [ln for ln in lines if "stage equilibrate" in ln]
    cycle = [ln for ln in lines if "stage compression" in ln]
    assert settle and all("x threshold" in ln and "of max_steps 200000" in ln
                          for ln in settle if "no output yet" not in ln)
    eta = re.compile(r"step \d+, t = \S+ s, strain \S+ (loading|unloading) \(amplitude 0\.05\), "
                     r"[0-9.]+% done, ETA [0-9.]+ (s|min|h)$")
    assert any(eta.search(ln) for ln in cycle), cycle
