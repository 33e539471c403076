"""The stage chain: equilibrate -> [charge] -> compression | shear, one LAMMPS run each."""
