"""Writing LAMMPS decks from a scene's effects and running them with the PyPI LAMMPS."""
