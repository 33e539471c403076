"""Figures, each drawn from a table or a lattice (matplotlib, Agg backend)."""
