"""How a quasi-static hold's wall stress moves while the sample relaxes, for runs that differ
only in their relax criterion.

A quasi-static increment moves the wall and then holds it until the KE per ring stays below a
threshold. Twins on the same settle with different thresholds follow one trajectory (LAMMPS
is deterministic) until the looser twin stops, so the tighter twin's series shows what the
looser one's "relaxed" stress would have become had it waited. Plots, per increment (loading
leg), the wall stress and the KE per ring against the time since the hold began, each run's
relaxed state marked; prints those states. Nothing is asserted; n = 1 per curve.

    python benchmarks/qs_hold_curves.py --out docs/figures/fig3_J4_qs_hold_r5.png \
        fig3_J4_qs_fit_r5 fig3_J4_qs_fit_tight_r5 fig3_J4_qs_fit_calm_r5

`--log-time` puts the hold time on a log axis (e.g. with a twin held at another drag time,
`fig3_J4_qs_fit_calm_1ms_r5`, whose holds are shorter by the ratio of the drags).
"""

from __future__ import annotations

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
from paper_runs_table import relaxed_curve  # noqa: E402

from pamflow.plots.figure import save_figure  # noqa: E402


def holds(series: pd.DataFrame) -> pd.DataFrame:
    """The loading rows at each increment's target strain (the wall held), with the time
    since that hold began and the increment's number (1, 2, ...)."""
    load = series[series["leg"] > 0]
    strain = load["strain"].round(6)
    targets = sorted(s for s in strain.unique() if s > 0 and (strain == s).sum() > 1)
    parts = []
    for k, target in enumerate(targets, start=1):
        rows = load[strain == target]
        parts.append(rows.assign(increment=k, hold_s=rows["time_s"] - rows["time_s"].iloc[0]))
    return pd.concat(parts) if parts else load.iloc[:0].assign(increment=[], hold_s=[])


HOLD_TIMES_S = (0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0)


def states_at(held: pd.DataFrame, times: tuple[float, ...] = HOLD_TIMES_S) -> pd.DataFrame:
    """Each increment's series row nearest each hold time it reached (a row is the mean of
    its output interval), plus its last row (`relaxed`: the row the run called relaxed; a
    last row that is not relaxed is where a run stopped or stands now): the holds side by
    side at equal waiting."""
    rows = []
    for k, h in held.groupby("increment"):
        h = h.reset_index(drop=True)
        picks = [int((h["hold_s"] - t).abs().idxmin()) for t in times if t <= h["hold_s"].max()]
        for i in dict.fromkeys([*picks, len(h) - 1]):
            r = h.loc[i]
            rows.append({"increment": int(k), "strain": r["strain"],
                         "hold_s": round(float(r["hold_s"]), 6), "step": int(r["step"]),
                         "stress_Pa": r["stress_Pa"], "force_N": r["force_N"],
                         "floor_force_N": r["floor_force_N"],
                         "ke_per_ring_J": r["ke_per_ring_J"], "last": i == len(h) - 1,
                         "relaxed": bool(r.get("relaxed", 0) == 1)})
    return pd.DataFrame(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", default="results")
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default="")
    ap.add_argument("--csv", help="also write each hold's state at log-spaced hold times")
    ap.add_argument("--log-time", action="store_true",
                    help="hold time on a log axis, for holds at drags that differ by decades")
    ap.add_argument("runs", nargs="+")
    args = ap.parse_args()
    curves = {run: relaxed_curve(args.results, run) for run in args.runs}
    held = {run: holds(series) for run, (series, _) in curves.items()}
    n_inc = max((int(h["increment"].max()) for h in held.values() if len(h)), default=0)
    if n_inc == 0:
        raise SystemExit("no run has reached a hold at its target strain yet")
    fig, axes = plt.subplots(2, n_inc, figsize=(5.5 * n_inc, 6.4), squeeze=False, sharex="col")
    for i, (run, h) in enumerate(held.items()):
        colour = f"C{i}"
        relaxed = curves[run][1]
        relaxed = relaxed[(relaxed["branch"] == "loading") & (relaxed["strain"] > 0)]
        for k in range(1, n_inc + 1):
            rows = h[h["increment"] == k]
            if args.log_time:
                rows = rows[rows["hold_s"] > 0]
            if rows.empty:
                continue
            top, bottom = axes[0, k - 1], axes[1, k - 1]
            top.set_title(f"increment {k}: wall held at strain {rows['strain'].iloc[0]:.3g}")
            top.plot(rows["hold_s"], rows["stress_Pa"] / 1e3, color=colour, lw=0.7, label=run)
            bottom.semilogy(rows["hold_s"], rows["ke_per_ring_J"], color=colour, lw=0.7)
            done = relaxed[relaxed["step"].isin(rows["step"])]
            for _, r in done.iterrows():
                t = float(rows.loc[rows["step"] == r["step"], "hold_s"].iloc[0])
                top.plot(t, r["stress_Pa"] / 1e3, "o", color=colour, ms=6)
                bottom.plot(t, r["ke_per_ring_J"], "o", color=colour, ms=6)
                print(f"{run}: increment {k} (strain {r['strain']:.3g}) relaxed after "
                      f"{t:.4g} s of hold, step {int(r['step'])}: stress {r['stress_Pa']:.4g} Pa, "
                      f"KE per ring {r['ke_per_ring_J']:.3g} J")
            if done.empty:
                last = rows.iloc[-1]
                print(f"{run}: increment {k} still relaxing after {last['hold_s']:.4g} s of "
                      f"hold, step {int(last['step'])}: stress {last['stress_Pa']:.4g} Pa, "
                      f"KE per ring {last['ke_per_ring_J']:.3g} J")
    for k in range(1, n_inc + 1):
        axes[0, k - 1].set_ylabel("wall stress (kPa)")
        axes[1, k - 1].set_ylabel("KE per ring (J)")
        axes[1, k - 1].set_xlabel("time since the hold began (s)")
        if args.log_time:  # the hold's first row (t = 0) has no place on it
            axes[1, k - 1].set_xscale("log")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(args.title or "quasi-static holds; dots: the state each run called relaxed")
    save_figure(fig, args.out, dpi=130)
    print(f"wrote {args.out}")
    if args.csv:
        table = pd.concat([states_at(h).assign(run=run) for run, h in held.items() if len(h)])
        table[["run", *[c for c in table if c != "run"]]].to_csv(args.csv, index=False)
        print(f"wrote {args.csv}")


if __name__ == "__main__":
    main()
