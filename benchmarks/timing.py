"""Shared by the benchmark scripts: cut a stage deck down to one timed run, read LAMMPS' timer."""

from __future__ import annotations

import re


def short_deck(text: str, steps: int) -> str:
    """The stage deck with its settle loop / protocol runs replaced by one timed run."""
    lines, out, skipping = text.splitlines(), [], False
    for ln in lines:
        if ln.startswith(("variable        calm equal 0", "# Protocol geometry", "# Free motion")):
            skipping = True
            out.append(f"run {steps}")
        if ln.startswith("# Final state"):
            skipping = False
        if not skipping:
            out.append(ln)
    return "\n".join(out) + "\n"


def ms_per_step(log: str) -> float:
    """Milliseconds per step of the last run in a LAMMPS log ("Loop time of ...")."""
    m = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps", log)
    t, n = m[-1]
    return 1e3 * float(t) / int(n)
