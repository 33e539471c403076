"""An actuation killed mid-run (SIGKILL) resumes from its last checkpoint: the same series
steps, the same actuation time and final shape as a run that went through.

Not bit for bit (the rigid bodies are re-created from the checkpoint: see
test_resume_settle.py); the tiny cube actuates under an overdamped drag (TDAMP 100 us) that
contracts such differences (measured: resumed at step 40000 of 200000, the headline
actuation time within 1.4e-7 relative, points within 3.2 nm). Tolerances: the headline
actuation time and its relative change within 1e-3, points within 1 % of the contact sigma
(11 um), as for the settle."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from pamflow.analysis.actuation import actuation_times, headline, shape_metrics
from pamflow.lammps.data_file import read_data_atoms
from tests.lammps.test_resume_settle import kill_and_resume

pytestmark = pytest.mark.lammps

# 50 nC per ring on 2 sites, 200 ms of free motion: 2e5 steps, ~7 s
CHANGES = {"effects.charge": {"model": "sites", "amount": "50 nC", "per": "ring"},
           "protocols": {"actuation": {"duration": "200 ms", "output_every": 100}},
           "health.checkpoint_every": 20000}


@pytest.fixture(scope="module")
def twin(tmp_path_factory):
    return kill_and_resume(tmp_path_factory, "actuation", CHANGES)


def test_the_killed_actuation_resumes_and_matches_the_straight_run(twin):
    scene, stage, straight_dir, killed_dir, straight, resumed, _, _ = twin
    start = resumed["resumed_from_step"]
    assert straight["resumed_from_step"] is None
    assert start is not None and start > 0 and start % 20000 == 0
    assert resumed["steps"] == straight["steps"] == 200000
    a = pd.read_csv(straight_dir / "tiny" / stage / "thermo.csv")
    b = pd.read_csv(killed_dir / "tiny" / stage / "thermo.csv")
    assert list(a["step"]) == list(b["step"])  # every sample once, in order
    before = a["step"] < start
    pd.testing.assert_frame_equal(a[before], b[before])  # the first part is kept as it was
    fraction = scene.protocols["actuation"].fraction
    ha = headline(actuation_times(shape_metrics(a), fraction=fraction))
    hb = headline(actuation_times(shape_metrics(b), fraction=fraction))
    assert hb["metric"] == ha["metric"]
    for key in ("t_actuation_s", "relative_change"):
        assert float(hb[key]) == pytest.approx(float(ha[key]), rel=1e-3), key
    xa = read_data_atoms(straight_dir / "tiny" / stage / "final.data")
    xb = read_data_atoms(killed_dir / "tiny" / stage / "final.data")
    assert (xa[0] == xb[0]).all()
    shift = np.abs(xa[3] - xb[3]).max()
    assert shift < 0.01 * scene.contact.sigma, f"largest shift {shift:.3g} m"


def test_the_actuation_records_its_sites_error_on_its_starting_state(twin):
    scene, stage, straight_dir, _, straight, resumed, _, _ = twin
    err = straight["charge_model_error"]
    assert err["n_sites"] == scene.charge.n_sites and err["rings_checked"] == err["rings"]
    assert 0 < err["force_rms_rel"] < 0.05  # sites are not points, but close
    assert (straight_dir / "tiny" / stage / "charge_model.json").exists()
    assert resumed["charge_model_error"] == err  # the same starting state, the same check
