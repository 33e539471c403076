"""The timestep stored in a LAMMPS binary restart file, read from its header.

A stage's two alternating checkpoints are ordered by the step they hold, not only by their
modification times: a copy or a restore of a results folder that does not keep the times
(both files get the same one) would otherwise pick either, and resuming from the older one
recomputes a checkpoint interval.

The header (LAMMPS `write_restart`, format revision 3): the magic string, an endianness int,
the revision int, then (int flag, value) pairs in a fixed order up to NTIMESTEP: VERSION
(string), SMALLINT, IMAGEINT, TAGINT, BIGINT (the sizes of LAMMPS' integer types, ints),
UNITS (string), NTIMESTEP (a bigint). A string is an int length then that many bytes.
"""

from __future__ import annotations

import struct
from pathlib import Path

MAGIC = b"LammpS RestartT\x00"
ENDIAN = 1
REVISION = 3
VERSION, SMALLINT, TAGINT, BIGINT, UNITS, NTIMESTEP, IMAGEINT = 0, 1, 2, 3, 4, 5, 48
STRINGS = (VERSION, UNITS)
SIZES = (SMALLINT, IMAGEINT, TAGINT, BIGINT)
HEADER_BYTES = 512  # more than the header up to NTIMESTEP


def restart_timestep(path: Path) -> int | None:
    """The timestep a restart file holds, or None when its header is not one this reader
    knows (not a restart file, another format revision or byte order, cut short)."""
    try:
        with open(path, "rb") as f:
            head = f.read(HEADER_BYTES)
    except OSError:
        return None
    if not head.startswith(MAGIC):
        return None
    at = len(MAGIC)
    bigint = 8
    try:
        endian, revision = struct.unpack_from("<ii", head, at)
        if (endian, revision) != (ENDIAN, REVISION):
            return None
        at += 8
        while True:
            (flag,) = struct.unpack_from("<i", head, at)
            at += 4
            if flag in STRINGS:
                (length,) = struct.unpack_from("<i", head, at)
                at += 4 + length
            elif flag in SIZES:
                (size,) = struct.unpack_from("<i", head, at)
                at += 4
                if flag == BIGINT:
                    bigint = size
            elif flag == NTIMESTEP:
                return struct.unpack_from("<q" if bigint == 8 else "<i", head, at)[0]
            else:
                return None
    except struct.error:
        return None
