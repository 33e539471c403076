"""A LAMMPS input deck as a list of commented blocks, rendered like the LAMMPS examples.

Each block is one concept (system, contact, gravity, walls, integration, output, run) and
carries a comment saying why; stages append only the blocks their scene's effects need.
"""

from __future__ import annotations

from dataclasses import dataclass, field


def num(x: float) -> str:
    """A float as LAMMPS reads it back exactly enough (10 significant digits)."""
    return f"{x:.10g}"


@dataclass
class Block:
    comment: str
    lines: list[str]


@dataclass
class Deck:
    """An ordered set of blocks; `header` lines open the file as comments."""

    header: list[str] = field(default_factory=list)
    blocks: list[Block] = field(default_factory=list)

    def add(self, comment: str, *lines: str) -> Deck:
        self.blocks.append(Block(comment, [ln for ln in lines if ln is not None]))
        return self

    def render(self) -> str:
        out = [f"# {h}" if h else "#" for h in self.header]
        for block in self.blocks:
            out.append("")
            out.extend(f"# {c}" for c in block.comment.splitlines())
            out.extend(block.lines)
        return "\n".join(out) + "\n"

    def commands(self) -> list[str]:
        """Non-comment command lines (for tests that ask what a deck contains)."""
        return [ln.strip() for b in self.blocks for ln in b.lines if ln.strip()]
