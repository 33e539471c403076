"""A settle that fails at its step cap continues from its checkpoints once the cap is raised
(its failure message says to raise it), instead of starting again from step 0.

The tiny cube settles overdamped to 1 % of a ring's weight in ~6e5 steps (as
test_resume_settle's), so a cap of 2e5 stops it with checkpoints at 5e4 … 2e5. Raised to 2e6
the same stage resumes at the newest checkpoint and settles; run.json records where it
resumed. A change of what the settle computes (its threshold) still starts it afresh.
"""

from __future__ import annotations

import pytest

from pamflow.config import load_scenes
from pamflow.errors import StageError
from pamflow.lattice_files import build_lattice_files
from pamflow.stages.runner import run_stage
from tests.conftest import make_config
from tests.lammps.test_resume_settle import CHANGES

pytestmark = pytest.mark.lammps


def _scene(**changes):
    return load_scenes(make_config(**(CHANGES | changes)))["tiny"]


def test_a_settle_stopped_by_its_cap_resumes_when_the_cap_is_raised(tmp_path):
    low = _scene(**{"settle.max_steps": 200000})
    build_lattice_files(low, tmp_path / "tiny" / "lattice")
    with pytest.raises(StageError, match="raise settle.max_steps"):
        run_stage(low, "equilibrate", tmp_path, threads=1)
    info = run_stage(_scene(), "equilibrate", tmp_path, threads=1)
    assert info["resumed_from_step"] is not None
    assert 150000 <= info["resumed_from_step"] <= 200000
    assert info["steps"] > 200000  # it went on past the old cap, to its rest state


def test_a_changed_threshold_still_starts_the_settle_afresh(tmp_path):
    low = _scene(**{"settle.max_steps": 100000})
    build_lattice_files(low, tmp_path / "tiny" / "lattice")
    with pytest.raises(StageError):
        run_stage(low, "equilibrate", tmp_path, threads=1)
    looser = _scene(**{"settle.residual_force": 0.5})
    info = run_stage(looser, "equilibrate", tmp_path, threads=1)
    assert info["resumed_from_step"] is None
