"""CI catches drift in the moduli: config/ci.yaml against the committed reference table.

The reference is produced by the code (`make regression-reference`), never typed in."""

from __future__ import annotations

import pandas as pd
import pytest

from pamflow.regression import REFERENCE, compare

pytestmark = pytest.mark.workflow

# ci_moduli (tests/conftest.py): one local run of config/ci.yaml, shared with the SLURM test

def test_ci_moduli_match_the_reference(ci_moduli):
    problems = compare(ci_moduli, pd.read_csv(REFERENCE))
    assert not problems, "\n".join(problems)


def test_ci_covers_both_nets_both_protocols_charged_and_not(ci_moduli):
    rows = set(zip(ci_moduli["topology"], ci_moduli["protocol"], ci_moduli["charged"],
                   strict=True))
    for needed in [("J4", "compression", False), ("J4", "shear", False),
                   ("T6", "compression", False), ("T6", "shear", False),
                   ("J4", "compression", True), ("T6", "compression", True)]:
        assert needed in rows


def test_compare_flags_a_one_percent_change(ci_moduli):
    shifted = ci_moduli.copy()
    shifted.loc[0, "modulus_MPa"] *= 1.01
    assert compare(shifted, ci_moduli)
    assert not compare(ci_moduli, ci_moduli)
