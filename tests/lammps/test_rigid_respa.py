"""Why pamflow does not evaluate Coulomb every N steps with rRESPA: LAMMPS' rigid-body fixes
integrate a wrong force under `run_style respa`.

The reproducer (docs/lammps_bug/rigid_small_respa.lmp) drops one rigid body under gravity for
1 s; the analytic velocity is -g t = -10 m/s. Under rRESPA with k inner steps per outer step,
the first inner half-kick of every outer step integrates the body force that the outer
level's integration left in the body instead of the inner level's, so the body gains
(F_outer - F_inner) dt_inner / 2 per outer step: -g t (1 - 1/(2k)) with gravity at the inner
level, -g t (1 + 1/(2k)) at the outer one. This test pins that error, with fix nve (no rigid
body) as the control; it fails once a LAMMPS version integrates rigid bodies correctly under
rRESPA, and then `benchmarks/coulomb_respa.py` is worth a new look (README "Charge models").
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from pamflow.lammps.run import lmp_executable

pytestmark = pytest.mark.lammps

REPRODUCER = Path(__file__).resolve().parents[2] / "docs" / "lammps_bug" / "rigid_small_respa.lmp"
G_T = 10.0  # g t of the reproducer, m/s


def fall_velocity(tmp_path: Path, **var: str) -> float:
    args = [a for k, v in var.items() for a in ("-var", k, v)]
    proc = subprocess.run([lmp_executable(), "-in", str(REPRODUCER), "-log", "none", "-nocite",
                           *args], cwd=tmp_path, capture_output=True, text=True, timeout=120,
                          env=dict(os.environ, OMP_NUM_THREADS="1"))
    assert proc.returncode == 0, proc.stdout[-2000:]
    return float(next(ln.split()[1] for ln in proc.stdout.splitlines() if ln.startswith("VZ ")))


def test_velocity_verlet_and_point_masses_fall_at_g_t(tmp_path):
    assert fall_velocity(tmp_path, style="verlet") == pytest.approx(-G_T, rel=1e-9)
    assert fall_velocity(tmp_path, style="respa", k="10", integrator="nve") == \
        pytest.approx(-G_T, rel=1e-9)


@pytest.mark.parametrize("integrator", ["rigid/small", "rigid", "rigid/nve/small", "rigid/nve"])
@pytest.mark.parametrize("k", [1, 4, 10])
@pytest.mark.parametrize("glevel,sign", [(1, -1), (2, +1)])
def test_rigid_bodies_under_respa_gain_the_wrong_half_kick(tmp_path, integrator, k, glevel,
                                                           sign):
    v = fall_velocity(tmp_path, style="respa", k=str(k), glevel=str(glevel),
                      integrator=integrator)
    assert v == pytest.approx(-G_T * (1 + sign / (2 * k)), rel=1e-9)
