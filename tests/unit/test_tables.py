"""moduli.csv and stiffening.csv: paper values joined, broken catenation never a ratio."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from pamflow.analysis.ensemble import stiffening_table
from pamflow.analysis.tables import MODULI_COLUMNS, paper_modulus
from pamflow.config import load_scenes
from tests.conftest import make_config


def test_paper_modulus_for_figure3_scenes():
    cfg = make_config(**{"paper": "figure3"})
    un = load_scenes(cfg)["tiny"]
    assert paper_modulus(un, "compression") == pytest.approx(6.5e6)
    assert math.isnan(paper_modulus(un, "shear"))
    ch = load_scenes(make_config(**{"paper": "figure3", "effects.charge": {"amount": "1 nC"}}))
    assert paper_modulus(ch["tiny"], "compression") == pytest.approx(44e6)
    assert math.isnan(paper_modulus(load_scenes(make_config())["tiny"], "compression"))


def _row(scene, modulus, intact=True, paper=float("nan")):
    row = dict.fromkeys(MODULI_COLUMNS, float("nan"))
    row.update(scene=scene, replica=1, run=scene, protocol="compression", modulus_MPa=modulus,
               modulus_r2=0.9, catenation_intact=intact, paper_modulus_MPa=paper)
    return row


def test_stiffening_ratio_and_paper_ratio():
    moduli = pd.DataFrame([_row("u", 2.0, paper=6.5), _row("c", 14.0, paper=44.0)])
    t = stiffening_table(moduli, {"J4": {"uncharged": "u", "charged": "c"}})
    assert t.loc[0, "stiffening_ratio"] == pytest.approx(7.0)
    assert t.loc[0, "paper_ratio"] == pytest.approx(44 / 6.5)
    assert not t.loc[0, "resolved"]  # one run each: no interval, so not resolved


def test_broken_catenation_gives_no_ratio():
    moduli = pd.DataFrame([_row("u", 2.0), _row("c", 14.0, intact=False)])
    t = stiffening_table(moduli, {"J4": {"uncharged": "u", "charged": "c"}})
    assert math.isnan(t.loc[0, "stiffening_ratio"]) and t.loc[0, "n_broken_charged"] == 1
