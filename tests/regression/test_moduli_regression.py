"""CI catches drift in the moduli: config/ci.yaml against the committed reference table.

The reference is produced by the code (`make regression-reference`), never typed in."""

from __future__ import annotations

import pandas as pd
import pytest

from pamflow.regression import (
    REFERENCE,
    SUMMARY_REFERENCE,
    compare,
    compare_resolved,
    resolved_values,
)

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


def test_resolved_ensemble_values_match_within_their_spread(ci_summary):
    reference = pd.read_csv(SUMMARY_REFERENCE)
    assert len(reference) >= 3  # something is pinned, a modulus among it
    assert "modulus_MPa" in set(reference["quantity"])
    problems = compare_resolved(ci_summary, reference)
    assert not problems, "\n".join(problems)


def test_only_resolved_well_fitted_values_are_pinned(ci_summary):
    pinned = resolved_values(ci_summary)
    summary = ci_summary.set_index(["scene", "protocol"])
    for _, p in pinned.iterrows():
        row = summary.loc[(p["scene"], p["protocol"])]
        q = p["quantity"]
        assert row[f"{q}_resolved"] and row[f"{q}_n"] >= 3
        assert row[f"{q}_ci_low"] > 0 or row[f"{q}_ci_high"] < 0
        if q == "modulus_MPa":
            assert row["n_poor_fit"] == 0


def test_compare_resolved_flags_a_shift_the_ensemble_resolves(ci_summary):
    pinned = resolved_values(ci_summary)
    assert not compare_resolved(ci_summary, pinned)
    moved = pinned.copy()
    moved.loc[0, "mean"] += 5 * moved.loc[0, "sem"] * 2 ** 0.5  # 5 combined sems away
    assert compare_resolved(ci_summary, moved)
    near = pinned.copy()
    near.loc[0, "mean"] += 1 * near.loc[0, "sem"]  # within the spread
    assert not compare_resolved(ci_summary, near)
