"""The deck writer refuses text LAMMPS would misread, and writes step counts as integers."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from pamflow.config import load_scenes
from pamflow.lammps.deck import Deck, count
from pamflow.stages.decks import DECK_BUILDERS, StageInputs
from tests.conftest import make_config

INPUTS = StageInputs(source="SOURCE", n_rings=6, ring_extent=7e-3, top_rings=(5, 6),
                     bottom_rings=(1, 2), points_per_ring=40)


@pytest.mark.parametrize("bad", ["run 100\nquit", "run 100\r", "run\x00100", "run\t100",
                                 "variable x equal 1\x1b"])
def test_a_command_line_must_be_one_printable_line(bad):
    with pytest.raises(ValueError, match="non-printable") as err:
        Deck().add("comment", bad)
    assert repr(bad) in str(err.value)  # names the offending text


@pytest.mark.parametrize("bad", ["why\r", "a\x07b", "line one\nline\x00two"])
def test_comments_and_header_entries_must_be_printable(bad):
    with pytest.raises(ValueError, match="deck comment"):
        Deck().add(bad, "run 1")
    with pytest.raises(ValueError, match="deck header"):
        Deck([bad])


def test_header_entries_split_into_comment_lines_like_block_comments():
    text = Deck(["scene 'x", "' | stage 'y'", "two\nlines", ""]).add("a\nb", "run 1").render()
    assert text == "# scene 'x\n# ' | stage 'y'\n# two\n# lines\n#\n\n# a\n# b\nrun 1\n"
    assert all(ln.startswith("#") or ln in ("", "run 1") for ln in text.splitlines())


@pytest.mark.parametrize("line", ["variable x equal nan", "variable x equal -inf",
                                  "fix f all halt 10 v_r < inf error hard",
                                  "variable h0 equal NaN", "variable x equal +Infinity"])
def test_non_finite_numbers_are_refused_in_commands(line):
    with pytest.raises(ValueError, match="non-finite") as err:
        Deck().add("comment", line)
    assert repr(line) in str(err.value)


@pytest.mark.parametrize("line", ["info all", "variable infx equal v_nan_count",
                                  "print \"${inf_like}\"", "variable x equal 1e-10"])
def test_words_that_merely_contain_nan_or_inf_pass(line):
    assert Deck().add("nan and inf are fine in a comment", line).commands() == [line]


def test_count_renders_integral_numbers_as_integers_and_refuses_the_rest():
    assert count(50.0) == "50" and count(1000) == "1000"
    for bad in (50.5, math.nan, math.inf, True):
        with pytest.raises(ValueError):
            count(bad)


def _tiny():
    return load_scenes(make_config())["tiny"]


def test_float_step_counts_render_as_integers():
    """A scene holding 1000.0 (not through the config, which casts) still writes `run 1000`."""
    ints = _tiny()
    settle = replace(ints.settle, check_every=1000.0, max_steps=200000.0, dump_every=2000.0,
                     calm_checks=2.0, min_steps=2000.0)
    protos = {k: replace(v, output_every=50.0, dump_every=2000.0)
              for k, v in ints.protocols.items()}
    health = replace(ints.health, checkpoint_every=20000.0)
    scene = replace(ints, settle=settle, protocols=protos, health=health)
    for stage in ints.stages:
        expected = DECK_BUILDERS[stage](ints, INPUTS).render()
        assert DECK_BUILDERS[stage](scene, INPUTS).render() == expected, stage
    cmds = DECK_BUILDERS["equilibrate"](scene, INPUTS).commands()
    assert "run           1000 post no".split() in [c.split() for c in cmds]
    assert "dump            traj points dcd 2000 traj.part.dcd".split() in [c.split() for c in cmds]


def test_non_integral_step_counts_are_refused():
    scene = _tiny()
    scene = replace(scene, settle=replace(scene.settle, check_every=1000.5))
    with pytest.raises(ValueError, match="1000.5"):
        DECK_BUILDERS["equilibrate"](scene, INPUTS)


def test_a_value_blanked_to_nan_fails_the_deck_loudly():
    scene = _tiny()
    scene = replace(scene, settle=replace(scene.settle, ke_per_ring=math.nan))
    with pytest.raises(ValueError, match="non-finite"):
        DECK_BUILDERS["equilibrate"](scene, INPUTS)
