"""A LAMMPS input deck as a list of commented blocks, rendered like the LAMMPS examples.

Each block is one concept (system, contact, gravity, walls, integration, output, run) and
carries a comment saying why; stages append only the blocks their scene's effects need.

The deck checks what it is given, so a bad value fails here, with the text that carries it,
and not at job time inside LAMMPS: a command line is one printable line (no newline,
carriage return or control character) without a non-finite number (nan, inf); comments and
header entries may span lines (each becomes its own comment line), each line printable.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

# a nan or inf token as Python (repr, f"{x:g}") writes one, not part of a longer word
_NON_FINITE = re.compile(r"(?<![\w.$])[-+]?(?:nan|inf(?:inity)?)(?![\w.])", re.IGNORECASE)


def num(x: float) -> str:
    """A float as LAMMPS reads it back exactly enough (10 significant digits).

    A nan or inf comes out as such; `Deck.add` refuses the command line that holds it."""
    return f"{x:.10g}"


def count(x: float) -> str:
    """A step count or interval as LAMMPS reads it: an integer (50.0 -> "50")."""
    if isinstance(x, bool) or not math.isfinite(x) or x != int(x):
        raise ValueError(f"{x!r} is not a whole number of steps (LAMMPS wants an integer)")
    return str(int(x))


def _check_text(text: str, what: str) -> list[str]:
    """The lines of a comment or header entry, each refused if it is not printable."""
    lines = text.split("\n")
    for ln in lines:
        if not ln.isprintable():
            raise ValueError(f"{what} holds a carriage return or non-printable character: {ln!r}")
    return lines


def _check_command(line: str) -> str:
    if "\n" in line or not line.isprintable():
        raise ValueError(
            f"deck line holds a newline, carriage return or non-printable character: {line!r}"
        )
    if _NON_FINITE.search(line):
        raise ValueError(f"deck line holds a non-finite number: {line!r}")
    return line


@dataclass
class Block:
    comment: str
    lines: list[str]


@dataclass
class Deck:
    """An ordered set of blocks; `header` entries open the file as comments."""

    header: list[str] = field(default_factory=list)
    blocks: list[Block] = field(default_factory=list)

    def __post_init__(self) -> None:
        for h in self.header:
            _check_text(h, "deck header")

    def add(self, comment: str, *lines: str) -> Deck:
        _check_text(comment, "deck comment")
        self.blocks.append(Block(comment, [_check_command(ln) for ln in lines if ln is not None]))
        return self

    def render(self) -> str:
        lines = [ln for h in self.header for ln in _check_text(h, "deck header")]
        out = [f"# {ln}" if ln else "#" for ln in lines]
        for block in self.blocks:
            out.append("")
            out.extend(f"# {c}" for c in block.comment.splitlines())
            out.extend(block.lines)
        return "\n".join(out) + "\n"

    def commands(self) -> list[str]:
        """Non-comment command lines (for tests that ask what a deck contains)."""
        return [ln.strip() for b in self.blocks for ln in b.lines if ln.strip()]
