"""pytest-xdist grouping (tests/conftest.py): a module's tests and the shared runs they use sit
on one worker, so a module-scoped fixture (the SLURM cluster, a LAMMPS run) is set up once."""

from __future__ import annotations

import inspect

import tests.slurm.test_slurm_executor as slurm_module
from tests.conftest import xdist_groups


def test_a_module_without_shared_runs_is_its_own_group():
    got = xdist_groups([("tests/a.py::t1", {"tmp_path"}), ("tests/a.py::t2", set()),
                        ("tests/b.py::t1", {"tmp_path"})])
    assert got == {"tests/a.py::t1": "tests/a.py", "tests/a.py::t2": "tests/a.py",
                   "tests/b.py::t1": "tests/b.py"}


def test_one_test_on_a_shared_run_pulls_its_whole_module_into_that_group():
    got = xdist_groups([("tests/a.py::t1", {"cluster"}), ("tests/a.py::t2", {"ci_moduli"}),
                        ("tests/b.py::t1", {"ci_summary"}), ("tests/c.py::t1", set())])
    assert got["tests/a.py::t1"] == got["tests/a.py::t2"] == got["tests/b.py::t1"] == "ci_run"
    assert got["tests/c.py::t1"] == "tests/c.py"


def test_a_module_on_two_shared_runs_joins_them():
    got = xdist_groups([("tests/a.py::t1", {"ci_run"}), ("tests/a.py::t2", {"workflow_run"}),
                        ("tests/b.py::t1", {"workflow_run"})])
    assert set(got.values()) == {"ci_run+workflow_run"}


def test_the_slurm_module_runs_on_one_worker():
    """Its module-scoped cluster writes /etc/slurm/slurm.conf: two workers each standing one
    up at once make the second fail ('another local test cluster is in place')."""
    tests = [(f"tests/slurm/test_slurm_executor.py::{name}",
              set(inspect.signature(fn).parameters))
             for name, fn in inspect.getmembers(slurm_module, inspect.isfunction)
             if name.startswith("test_")]
    assert any("ci_moduli" in fixtures for _, fixtures in tests)  # the case this guards
    assert len(set(xdist_groups(tests).values())) == 1
