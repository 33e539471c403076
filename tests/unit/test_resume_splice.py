"""Splicing a resumed run's trajectory onto the interrupted run's (pamflow.stages.resume)."""

from __future__ import annotations

import numpy as np
import pandas as pd
from MDAnalysis.lib.formats.libdcd import DCDFile

from pamflow.analysis.protocol import spliced_frames
from pamflow.stages.resume import (
    PART_TRAJ,
    RESUME_SERIES,
    RESUME_TRAJ,
    SERIES,
    splice,
    spliced_series,
    trajectory_parts,
)


def write_dcd(path, steps, natoms=3):
    """Frames at `steps` (dump every steps[1]-steps[0]), atom k of frame s at (s, k, 0)."""
    with DCDFile(str(path), "w") as f:
        f.write_header(remarks="test", natoms=natoms, istart=steps[0],
                       nsavc=steps[1] - steps[0], delta=1.0, is_periodic=False)
        for s in steps:
            xyz = np.array([[s, k, 0.0] for k in range(natoms)], dtype=np.float32)
            f.write(xyz=xyz, box=np.zeros(6))


def frames(path):
    with DCDFile(str(path)) as f:
        return [int(fr.xyz[0, 0]) for fr in f]


def series(path, steps):
    path.write_text("# header\n" + "".join(f"{s} {s * 0.5}\n" for s in steps))


def test_a_resumed_run_that_wrote_no_frame_keeps_the_frames_before_the_checkpoint(tmp_path):
    # interrupted at step 500 with frames at 0..400; the resumed run starts at the
    # checkpoint (step 300) and ends at 380, before its first dump step: LAMMPS leaves an
    # empty DCD (this crashed the splice of a 4.8e6-step paper settle)
    write_dcd(tmp_path / PART_TRAJ, [0, 100, 200, 300, 400])
    (tmp_path / RESUME_TRAJ).write_bytes(b"")
    series(tmp_path / SERIES, [10 * k for k in range(1, 51)])
    series(tmp_path / RESUME_SERIES, [310, 320, 330, 340, 350, 360, 370, 380])
    (tmp_path / "log.lammps").write_text("Step Time\n300 0.0\n")
    assert splice(tmp_path) == 300
    # frames past the checkpoint came from the interrupted run and are not kept; the one at
    # the checkpoint's step is its state
    assert frames(tmp_path / PART_TRAJ) == [0, 100, 200, 300]
    assert not (tmp_path / RESUME_TRAJ).exists()
    rows = [int(ln.split()[0]) for ln in (tmp_path / SERIES).read_text().splitlines()
            if not ln.startswith("#")]
    assert rows == [10 * k for k in range(1, 31)] + [310, 320, 330, 340, 350, 360, 370, 380]


def test_frames_of_the_resumed_run_replace_those_past_the_checkpoint(tmp_path):
    write_dcd(tmp_path / PART_TRAJ, [0, 100, 200, 300, 400])
    write_dcd(tmp_path / RESUME_TRAJ, [300, 400, 500, 600])
    series(tmp_path / SERIES, [100, 200, 300, 400])
    series(tmp_path / RESUME_SERIES, [400, 500, 600])
    (tmp_path / "log.lammps").write_text("Step Time\n300 0.0\n")
    assert splice(tmp_path) == 300
    assert frames(tmp_path / PART_TRAJ) == [0, 100, 200, 300, 400, 500, 600]


def test_the_series_of_a_running_resumed_stage_can_be_read_without_splicing_it(tmp_path):
    series(tmp_path / SERIES, [100, 200, 300, 400])
    series(tmp_path / RESUME_SERIES, [400, 500])
    text, first = spliced_series(tmp_path)
    assert first == 400
    assert [ln.split()[0] for ln in text.splitlines()] == ["#", "100", "200", "300", "400", "500"]
    assert (tmp_path / RESUME_SERIES).exists()  # nothing written or removed
    assert len((tmp_path / SERIES).read_text().splitlines()) == 5


def test_trajectory_parts_are_the_finished_file_else_the_written_parts_in_order(tmp_path):
    assert trajectory_parts(tmp_path) == []  # nothing written yet
    write_dcd(tmp_path / PART_TRAJ, [0, 100])
    (tmp_path / RESUME_TRAJ).write_bytes(b"")  # a resumed attempt before its first frame
    assert trajectory_parts(tmp_path) == [tmp_path / PART_TRAJ]
    write_dcd(tmp_path / RESUME_TRAJ, [100, 200])
    assert trajectory_parts(tmp_path) == [tmp_path / PART_TRAJ, tmp_path / RESUME_TRAJ]
    write_dcd(tmp_path / "traj.dcd", [0, 100, 200])  # the stage finished: the whole, alone
    assert trajectory_parts(tmp_path) == [tmp_path / "traj.dcd"]


def test_spliced_frames_take_the_resumed_parts_frames_from_its_first_step_on():
    # interrupted at 500 with frames 0..400, resumed from the checkpoint at 300
    first = pd.DataFrame({"step": [0, 100, 200, 300, 400], "z": [0, 1, 2, 3, 4]})
    resumed = pd.DataFrame({"step": [300, 400, 500], "z": [30, 40, 50]})
    out = spliced_frames([first, resumed])
    assert out["step"].tolist() == [0, 100, 200, 300, 400, 500]
    assert out["z"].tolist() == [0, 1, 2, 30, 40, 50]  # the recomputed frames are the resumed
    assert spliced_frames([first])["z"].tolist() == [0, 1, 2, 3, 4]
