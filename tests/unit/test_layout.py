"""The file layout: one name per file, shared by the rules and the Python entry points."""

from dataclasses import fields
from pathlib import Path

from pamflow.layout import (
    ACTUATION_ANALYSIS_FILES,
    PROTOCOL_ANALYSIS_FILES,
    ActuationFiles,
    ProtocolFiles,
    analysis_input_files,
)


def test_analysis_files_are_exactly_what_the_analyses_read_and_write():
    reads = set(analysis_input_files("res", "s", "compression"))
    assert {f.name for f in fields(ProtocolFiles)} == reads | set(PROTOCOL_ANALYSIS_FILES)
    assert {f.name for f in fields(ActuationFiles)} == reads | set(ACTUATION_ANALYSIS_FILES)


def test_in_layout_puts_the_stage_files_in_the_stage_folder_and_the_lattice_in_its_own():
    files = ProtocolFiles.in_layout("res", "j4", "shear")
    assert files.summary == Path("res/j4/shear/summary.json")
    assert files.traj == Path("res/j4/shear/traj.dcd")
    assert files.data == Path("res/j4/lattice/lattice.data")
    act = ActuationFiles.in_layout("res", "t")
    assert act.times == Path("res/t/actuation/actuation_times.csv")
    assert act.rings == Path("res/t/lattice/rings.csv")
