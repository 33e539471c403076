"""Read a stage's LAMMPS series file (fix ave/time) into a table with units in its columns."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

# LAMMPS names in the decks -> column names with units.
COLUMNS = {
    "TimeStep": "step",
    "v_t": "time_s",
    "v_ke_ring": "ke_per_ring_J",
    "v_zmin": "zmin_m",
    "v_zmax": "zmax_m",
    "v_pe": "pe_J",
    "f_walls[1]": "floor_force_N",
    "f_walls[2]": "top_wall_force_raw_N",
    "v_leg": "leg",
    "v_ztop": "top_wall_z_m",
    "v_strain": "strain",
    "v_disp": "displacement_m",
    "v_fwall": "force_N",
    "v_ftop": "force_N",
    "v_fnorm": "normal_force_N",
    "v_stress": "stress_Pa",
    "v_relaxed": "relaxed",  # quasi-static compression: 1 in the relaxed-state samples
    "v_xmin": "xmin_m",
    "v_xmax": "xmax_m",
    "v_ymin": "ymin_m",
    "v_ymax": "ymax_m",
    "v_comz": "com_z_m",
    "c_gyr": "rg_m",
    "c_gyr[1]": "gyr_xx_m2",
    "c_gyr[2]": "gyr_yy_m2",
    "c_gyr[3]": "gyr_zz_m2",
    "c_gyr[4]": "gyr_xy_m2",
    "c_gyr[5]": "gyr_xz_m2",
    "c_gyr[6]": "gyr_yz_m2",
}


def read_series(path: Path) -> pd.DataFrame:
    """Parse `series.txt`; repeated steps at run boundaries keep their last value."""
    return parse_series(path.read_text())


def parse_series(text: str) -> pd.DataFrame:
    """The table of a series file's text (read_series)."""
    lines = text.splitlines()
    header = next(ln for ln in lines if ln.startswith("# TimeStep"))
    names = header[2:].split()
    rows = [ln.split() for ln in lines if ln and not ln.startswith("#")]
    df = pd.DataFrame(rows, columns=names).apply(pd.to_numeric)
    df = df.drop_duplicates(subset="TimeStep", keep="last").reset_index(drop=True)
    df["TimeStep"] = df["TimeStep"].astype(int)
    return df.rename(columns={n: COLUMNS.get(n, n) for n in names})
