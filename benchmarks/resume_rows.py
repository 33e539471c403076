"""How far a resumed stage's rows are from the killed run's, over the steps both wrote.

A stage killed after its last checkpoint has series rows past it; the run resumed from that
checkpoint writes the same steps again to series.resume.txt (pamflow.stages.resume) until the
two are spliced. On one MPI rank a resumed run repeats its rows bit for bit; on several the
restart can change the order in which forces are summed, and a contact law with a force jump
(Eq. 1) or an underdamped stage can turn that round-off into different rows. Prints, per
series column, the mean of each run over the common steps and the rms and largest difference
of a row. Run it while the resumed run is still going (before the splice). Nothing asserted.

    python benchmarks/resume_rows.py results/fig3_J4_charged_r2/compression
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from pamflow.stages.resume import RESUME_SERIES, SERIES
from pamflow.stages.series import parse_series


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("stage_dir", type=Path)
    args = ap.parse_args()
    killed = parse_series((args.stage_dir / SERIES).read_text()).set_index("step")
    resumed_path = args.stage_dir / RESUME_SERIES
    if not resumed_path.exists():
        raise SystemExit(f"no {RESUME_SERIES} in {args.stage_dir}: nothing resumed, or spliced")
    resumed = parse_series(resumed_path.read_text()).set_index("step")
    common = killed.index.intersection(resumed.index)
    if common.empty:
        raise SystemExit("the resumed run has not yet written a step the killed run wrote")
    a, b = killed.loc[common], resumed.loc[common]
    print(f"{len(common)} common rows, steps {common.min()}-{common.max()}; "
          f"first row that differs: "
          f"{next((s for s in common if not a.loc[s].equals(b.loc[s])), 'none')}")
    print("| column | killed run, mean | resumed run, mean | relative | rms row difference | "
          "largest |")
    print("|---|---|---|---|---|---|")
    for col in a.columns:
        d = (b[col] - a[col]).to_numpy()
        ma, mb = float(a[col].mean()), float(b[col].mean())
        rel = (mb - ma) / abs(ma) if ma else float("nan")
        print(f"| {col} | {ma:.6g} | {mb:.6g} | {rel:.2g} | {np.sqrt(np.mean(d ** 2)):.3g} | "
              f"{np.abs(d).max():.3g} |")


if __name__ == "__main__":
    main()
