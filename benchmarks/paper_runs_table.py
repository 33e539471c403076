"""The paper's scenes as run: one row per (replica, protocol) with its results and costs.

Reads, under a results root in the standard layout, each named run's compression summary
(summary.json, written by rule analyse) and the run.json of every stage it went through
(steps, simulated time, wall time: summed over its parts for a stage resumed from a
checkpoint, since pamflow.stages.wall_parts; a stage run before that records only its last
part, and its total is in the rule log). A quasi-static run
still going (no summary yet) gets a row from the relaxed increments it has logged so far: the
same fit (pamflow.analysis.curves.fit_modulus, to 2 %) on those states, marked partial; the
loading states up to 2 % are the same in the whole cycle. Once its loading leg is relaxed up to
the cycle's amplitude, such a row's modulus and peak are final: it takes its scene's name and
joins the ensemble for them (its catenation checked on the trajectory so far; hysteresis
NaN). So does a continuous cycle still going, once its loading rows pass 2 % strain, as a row
of its own. Writes a CSV and
prints a markdown table beside the paper's value (pamflow/data/paper_values.yaml via the
scene's `paper` figure). Nothing is asserted; n = 1 per row.

With --ensemble, the finished runs are also grouped by scene (its replicas) into
pamflow.analysis.ensemble.summary_table (n, mean, std, bootstrap CI of the mean: the same
statistics as the workflow's results/tables/summary.csv), written there and printed beside a
Student-t interval of the mean: at 3 replicas the bootstrap interval covers the mean only
~78 % of the time (that module's docstring), the t interval is the textbook one for a normal
sample. For a positive quantity whose replicas spread by factors (T6 moduli 1.1-6.5 MPa), a
plain t interval can reach below 0; the geometric mean and the t interval of the logs, mapped
back, are printed and written beside it.

With --relaxed DIR, each quasi-static run's relaxed states (running or finished) go to
DIR/<run>_relaxed.csv with their force balance: floor force - weight - top-wall force. At
rest it is 0; what is left is the net drag on rings still drifting within the relax
criterion (settle.ke_per_ring), i.e. how well a relaxed wall force is known.

With --stress-at e1 e2 ..., each continuous cycle's loading stress near those strains: the
mean and standard deviation of its curve's loading rows within +-0.25 % of each strain, and
its contacts per ring <Z> (pamflow.analysis.contacts) in the loading frame nearest each
strain: a finished run's shape.csv, a running one's trajectory so far. A finished cycle also
gets its unloading stress near the same strains, and the strain where the wall lets go on
unloading: the largest unloading strain below which the stress stays under 1 % of the peak.
With --contacts DIR, each continuous cycle's <Z> in every frame goes to DIR/<run>_contacts.csv.

    python benchmarks/paper_runs_table.py --config config/paper.yaml \
        fig3_J4_r1 fig3_J4_qs_r1 [--out docs/tables/paper_runs.csv] [--ensemble summary.csv] \
        [--relaxed docs/tables] [--stress-at 0.02 0.04 0.06 0.08] [--contacts docs/tables]

With --findings, the finished rows are judged against the paper by the rules of
pamflow.analysis.findings (a claimed factor is reproduced when the bootstrap CI lies within a
factor 2 of it): each scene's modulus against the paper's value, and Fig. 3's uncharged T6 /
J4 peak stress ratio (the paper: about 5), a bootstrap CI of the ratio of the two means.

With --with-rows CSV ..., rows an earlier --out wrote join the table and the ensemble: runs made
on a machine that is gone pool with new replicas (a run named again replaces its old row).

With --paired NUM DEN (repeatable), two scenes run on the same settles are compared replica by
replica: each replica's modulus and peak in NUM over the same replica's in DEN (final rows
only), their geometric mean and the Student-t interval of the log ratios, mapped back; the
ratio is resolved when that interval excludes 1. Pairing removes the sample-to-sample spread
that both scenes share.
"""

from __future__ import annotations

import argparse
import functools
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from pamflow.analysis.contacts import RingContacts
from pamflow.analysis.curves import (
    FIT_STRAIN_MAX,
    AnalysisError,
    _relaxed_rows,
    check_output_grid,
    fit_modulus,
    stress_strain,
)
from pamflow.analysis.ensemble import summary_table
from pamflow.analysis.findings import figure3_peak_ratio, paper_value_row, to_markdown
from pamflow.analysis.protocol import series_rows, spliced_frames
from pamflow.analysis.structure import catenation_summary, load_universe
from pamflow.analysis.tables import paper_modulus
from pamflow.config import load_config_file, load_config_files
from pamflow.layout import STAGE_FILES, ProtocolFiles, stage_dir
from pamflow.scene import Scene, shared_settles
from pamflow.stages.resume import spliced_series, trajectory_parts
from pamflow.stages.series import parse_series


def stage_costs(results: str, run: str, stages: list[str]) -> dict[str, float]:
    """Steps, simulated time (s) and wall time (s) of each stage's last LAMMPS run."""
    out: dict[str, float] = {}
    for stage in stages:
        path = stage_dir(results, run, stage) / STAGE_FILES["run"]
        if not path.exists():  # a shared settle lives under the uncharged twin's name
            continue
        info = json.loads(path.read_text())
        out[f"{stage}_steps"] = info["steps"]
        out[f"{stage}_simulated_s"] = info["simulated_time_s"]
        out[f"{stage}_wall_s"] = info["wall_time_s"]
        if stage == "equilibrate":
            out["settled_height_mm"] = 1e3 * info["height_m"]
    return out


@functools.cache  # read once per call of main (the table, the balance and the partial row)
def relaxed_curve(results: str, run: str) -> tuple[pd.DataFrame, pd.DataFrame]:
    """A running quasi-static stage's series and its start and relaxed states so far, as a
    curve (the rows the analysis keeps: pamflow.analysis.curves)."""
    text, _ = spliced_series(stage_dir(results, run, "compression"))  # a resumed run's rows too
    series = parse_series(text)
    try:
        check_output_grid(series["step"].to_numpy())
    except AnalysisError as err:  # say so, and show what is there
        print(f"{run}: {err}", file=sys.stderr)
    try:
        relaxed = _relaxed_rows(series)
    except AnalysisError as err:  # the first increment is still being relaxed
        print(f"{run}: {err}", file=sys.stderr)
        relaxed = series.iloc[:0]
    return series, relaxed.assign(branch=["loading" if leg > 0 else "unloading"
                                          for leg in relaxed["leg"]])


def loading_relaxed(curve: pd.DataFrame, amplitude: float) -> bool:
    """Whether a quasi-static run's relaxed states include its loading leg's last state (the
    cycle's amplitude): then its loading branch, hence its modulus and peak, are final."""
    loading = curve[curve["branch"] == "loading"]
    return bool(len(loading)) and float(loading["strain"].max()) >= amplitude * (1 - 1e-6)


def loading_row(scene: Scene, files: ProtocolFiles, row: dict, curve: pd.DataFrame) -> dict:
    """A partial quasi-static row whose loading leg is relaxed, as a row of its scene: its
    modulus and peak (the loading branch's highest relaxed stress) are final; its catenation
    is checked on the trajectory so far."""
    intact = all(catenation_summary(files.data, t, files.rings, scene.lattice.R,
                                    scene.lattice.d)["intact"]
                 for t in trajectory_parts(files.traj.parent))
    loading = curve[curve["branch"] == "loading"]
    return row | {"scene": scene.ensemble_name, "replica": scene.replica or 1,
                  "topology": scene.lattice.topology, "charged": scene.charged,
                  "protocol": "compression", "catenation_intact": intact,
                  "paper_modulus_MPa": paper_modulus(scene, "compression") / 1e6,
                  "peak_stress_MPa": float(loading["stress_Pa"].max()) / 1e6,
                  "max_strain": float(loading["strain"].max())}


def partial_quasistatic(results: str, run: str) -> dict:
    """The modulus from the relaxed states a running quasi-static stage has logged."""
    series, curve = relaxed_curve(results, run)
    try:
        fit = fit_modulus(curve[["strain", "stress_Pa", "branch", "time_s"]])
        modulus = (fit.modulus_Pa / 1e6, fit.stderr_Pa / 1e6, fit.r2)
    except AnalysisError as err:  # too few relaxed states yet for the fit range
        print(f"{run}: no modulus yet: {err}", file=sys.stderr)
        modulus = (float("nan"),) * 3
    return {"run": run, "modulus_MPa": modulus[0],
            "modulus_stderr_MPa": modulus[1], "modulus_r2": modulus[2],
            "peak_stress_MPa": float("nan"), "hysteresis_kJ_m3": float("nan"),
            "contacts_per_ring": float("nan"), "paper_modulus_MPa": float("nan"),
            "partial": (f"{len(curve) - 1} relaxed increments to strain "
                        f"{curve['strain'].max():.3g}" if len(curve) else
                        f"no relaxed state yet (strain {series['strain'].iloc[-1]:.3g})"),
            "compression_steps": int(series["step"].iloc[-1]),
            "ke_per_ring_median_J": float(series["ke_per_ring_J"].median()),
            "compression_wall_s": float("nan")}


def relaxed_balance(results: str, run: str, weight: float) -> pd.DataFrame:
    """A quasi-static run's relaxed states with their force balance (N): the floor's upward
    push less the weight and the top wall's downward push."""
    _, curve = relaxed_curve(results, run)
    balance = -curve["floor_force_N"] - weight - curve["force_N"]
    return curve[["step", "time_s", "branch", "strain", "force_N", "stress_Pa",
                  "floor_force_N", "ke_per_ring_J"]].assign(
        weight_N=weight, imbalance_N=balance,
        imbalance_over_wall=balance.abs() / curve["force_N"].abs())


def loading_stress_at(curve: pd.DataFrame, strains: list[float], half_width: float = 0.0025,
                      branch: str = "loading") -> list[tuple[float, float, float]]:
    """(strain, mean, sd) of a curve's stress (Pa) on one branch within half_width of each
    strain."""
    rows = curve[curve["branch"] == branch]
    out = []
    for e in strains:
        near = rows[(rows["strain"] - e).abs() < half_width]["stress_Pa"]
        out.append((e, float(near.mean()), float(near.std())))
    return out


def release_strain(curve: pd.DataFrame, fraction: float = 0.01) -> float:
    """The largest unloading strain below which the stress stays under `fraction` of the
    peak: where the wall lets go of the sample on the way back (0 if it never does)."""
    unloading = curve[curve["branch"] == "unloading"].sort_values("strain")
    loaded = unloading["stress_Pa"] >= fraction * curve["stress_Pa"].max()
    return float(unloading["strain"][loaded].min()) if loaded.any() else float("nan")


def cycle_curve(results: str, run: str) -> tuple[pd.DataFrame, pd.DataFrame]:
    """A running continuous compression's series and its curve so far (the analysis' own)."""
    series = parse_series(spliced_series(stage_dir(results, run, "compression"))[0])
    return series, stress_strain(series)


@functools.cache  # a running run's frames are read once per call of main
def cycle_contacts(results: str, run: str, sigma: float) -> pd.DataFrame:
    """<Z> in every frame of a continuous compression, with the frame's strain and branch: the
    analysis' shape.csv once it has run, else the trajectory so far (a resumed run's frames
    replace the first part's from its first step on)."""
    files = ProtocolFiles.in_layout(results, run, "compression")
    out = files.traj.parent
    if files.shape.exists():
        frames = pd.read_csv(files.shape)[["step", "contacts_per_ring"]]
    else:
        parts = [RingContacts(load_universe(files.data, t), sigma=sigma).run().to_frame()
                 for t in trajectory_parts(out)]  # a finished stage not analysed
        if not parts:  # no frame written yet
            return pd.DataFrame(columns=["step", "contacts_per_ring", "strain", "leg", "branch"])
        frames = spliced_frames(parts)[["step", "contacts_per_ring"]]
    series, _ = cycle_curve(results, run)
    frames = frames.sort_values("step")
    row = series_rows(series, frames["step"].to_numpy())
    leg = series["leg"].to_numpy()[row]
    return frames.assign(strain=series["strain"].to_numpy()[row], leg=leg,
                         branch=np.where(leg > 0, "loading", "unloading"))


def contacts_at(frames: pd.DataFrame, strains: list[float]) -> list[tuple[float, float, float]]:
    """(strain, the loading frame's strain, its <Z>) of the loading frame nearest each strain."""
    loading = frames[frames["branch"] == "loading"].reset_index(drop=True)
    out = []
    for e in strains:
        i = int((loading["strain"] - e).abs().idxmin())
        out.append((e, float(loading["strain"][i]), float(loading["contacts_per_ring"][i])))
    return out


def partial_cycle(results: str, run: str, sigma: float) -> dict:
    """The modulus a running continuous compression has reached: the analysis' own curve and
    fit (pamflow.analysis.curves) on its loading rows so far, once they pass the fit range;
    <Z> at its start, as a finished row has it."""
    series, curve = cycle_curve(results, run)
    start = cycle_contacts(results, run, sigma)["contacts_per_ring"]
    top = float(curve["strain"].max())
    fit = fit_modulus(curve) if top >= FIT_STRAIN_MAX else None
    return {"run": run, "modulus_MPa": fit.modulus_Pa / 1e6 if fit else float("nan"),
            "modulus_stderr_MPa": fit.stderr_Pa / 1e6 if fit else float("nan"),
            "modulus_r2": fit.r2 if fit else float("nan"),
            "peak_stress_MPa": float("nan"), "hysteresis_kJ_m3": float("nan"),
            "contacts_per_ring": float(start.iloc[0]) if len(start) else float("nan"),
            "paper_modulus_MPa": float("nan"),
            "partial": f"loading to strain {top:.3g} so far",
            "compression_steps": int(series["step"].iloc[-1]),
            "ke_per_ring_median_J": float(series["ke_per_ring_J"].median()),
            "compression_wall_s": float("nan")}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", nargs="+", default=["config/paper.yaml"],
                    help="config files in --configfile order (a main config, then overlays)")
    ap.add_argument("--results", default="results")
    ap.add_argument("--out", help="write the table as CSV here")
    ap.add_argument("--ensemble", help="write the per-scene replica statistics as CSV here")
    ap.add_argument("--relaxed", help="write each quasi-static run's relaxed states here")
    ap.add_argument("--stress-at", nargs="*", type=float, default=[],
                    help="print each continuous cycle's loading stress near these strains")
    ap.add_argument("--contacts", help="write each continuous cycle's <Z> per frame here")
    ap.add_argument("--with-rows", nargs="*", default=[],
                    help="tables an earlier --out wrote: their rows join the table and the "
                         "ensemble (runs whose results are gone), unless a run is given again")
    ap.add_argument("--findings", action="store_true",
                    help="judge the finished rows against the paper (pamflow.analysis."
                         "findings): each scene's modulus against the paper's, and Fig. 3's "
                         "uncharged T6 / J4 peak ratio")
    ap.add_argument("--paired", nargs=2, action="append", default=[], metavar=("NUM", "DEN"),
                    help="print scene NUM's modulus and peak over scene DEN's, replica by "
                         "replica, with the t interval of the log ratios (repeatable)")
    ap.add_argument("runs", nargs="+")
    args = ap.parse_args()
    for folder in (args.relaxed, args.contacts):  # written per run, after long reads
        if folder:
            Path(folder).mkdir(parents=True, exist_ok=True)
    scenes = load_config_file(*map(Path, args.config))
    rows = []
    for run in args.runs:
        scene = scenes[run]
        files = ProtocolFiles.in_layout(args.results, run, "compression")
        summary = files.summary
        spec = scene.protocols["compression"]
        if args.stress_at and spec.quasistatic is None:
            near = loading_stress_at(cycle_curve(args.results, run)[1], args.stress_at)
            print(f"{run}: loading stress (MPa, mean +- sd within 0.25 % of the strain) "
                  + ", ".join(f"{e:g}: {m / 1e6:.3g} +- {sd / 1e6:.2g}" for e, m, sd in near))
            if summary.exists():
                curve = pd.read_csv(files.curve)
                back = loading_stress_at(curve, args.stress_at, branch="unloading")
                print(f"{run}: unloading stress (MPa, the same) "
                      + ", ".join(f"{e:g}: {m / 1e6:.3g} +- {sd / 1e6:.2g}"
                                  for e, m, sd in back)
                      + f"; the wall lets go at strain {release_strain(curve):.4f}")
        if (args.stress_at or args.contacts) and spec.quasistatic is None:
            frames = cycle_contacts(args.results, run, scene.contact.sigma)
            if args.contacts:
                frames.to_csv(Path(args.contacts) / f"{run}_contacts.csv", index=False)
            if args.stress_at:
                print(f"{run}: <Z> in the loading frame nearest the strain "
                      + ", ".join(f"{e:g} ({got:.4f}): {z:.2f}"
                                  for e, got, z in contacts_at(frames, args.stress_at)))
        if args.relaxed and spec.quasistatic is not None:
            own = files.rings  # not built yet when the lattice is the shared settle's
            rings = len(pd.read_csv(own if own.exists() else ProtocolFiles.in_layout(
                args.results, shared_settles(scenes)[run], "compression").rings))
            balance = relaxed_balance(args.results, run,
                                      rings * scene.lattice.mass * scene.gravity.g)
            balance.to_csv(Path(args.relaxed) / f"{run}_relaxed.csv", index=False)
            print(f"{run}: relaxed states and force balance (N)\n"
                  + balance.to_string(index=False, float_format=lambda v: f"{v:.4g}") + "\n")
        if not summary.exists() and spec.quasistatic is not None:
            row = partial_quasistatic(args.results, run)
            row["protocol_detail"] = f"quasi-static, partial: {row['partial']}"
            curve = relaxed_curve(args.results, run)[1]
            if loading_relaxed(curve, spec.strain):
                row = loading_row(scene, files, row, curve)
                row["protocol_detail"] += " (loading relaxed: in the ensemble)"
            rows.append(row)
            continue
        if not summary.exists():  # a continuous cycle still running
            row = partial_cycle(args.results, run, scene.contact.sigma)
            row["protocol_detail"] = (f"{spec.rate * 100:g} cm/s, TDAMP "
                                      f"{scene.damping('compression') * 1e6:g} us, partial: "
                                      f"{row['partial']}")
            rows.append(row)
            continue
        row = json.loads(summary.read_text())["row"]
        row["protocol_detail"] = ("quasi-static" if spec.quasistatic is not None else
                                  f"{spec.rate * 100:g} cm/s, TDAMP "
                                  f"{scene.damping('compression') * 1e6:g} us")
        row |= stage_costs(args.results, run, scene.stages)
        thermo = pd.read_csv(files.thermo)
        row["ke_per_ring_median_J"] = float(thermo["ke_per_ring_J"].median())
        rows.append(row)
    table = pd.DataFrame(rows)
    if args.with_rows:
        earlier = pd.concat([pd.read_csv(f, comment="#") for f in args.with_rows])
        earlier = earlier[~earlier["run"].isin(table["run"])]
        rows = earlier.to_dict("records") + rows
        table = pd.concat([earlier, table], ignore_index=True)
    if args.out:
        table.to_csv(args.out, index=False)
    print("| run | loading | modulus (MPa, fit to 2 %) | R² | peak stress (MPa) | "
          "hysteresis (kJ/m³) | ⟨Z⟩ | KE per ring, median (J) | paper modulus (MPa) | "
          "compression steps, wall |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| `{r['run']}` | {r['protocol_detail']} | {r['modulus_MPa']:.3g} ± "
              f"{r['modulus_stderr_MPa']:.2g} | {r['modulus_r2']:.2f} | "
              f"{r['peak_stress_MPa']:.2f} | {r['hysteresis_kJ_m3']:.0f} | "
              f"{r['contacts_per_ring']:.2f} | {r['ke_per_ring_median_J']:.2g} | "
              f"{r['paper_modulus_MPa']:g} | "
              f"{r['compression_steps']:.3g}, {r['compression_wall_s'] / 60:.0f} min |"
              .replace("nan", "—"))
    if args.ensemble:
        write_ensemble(table, args.ensemble)
    for numerator, denominator in args.paired:
        print_paired(table, numerator, denominator)
    if args.findings:
        print("\n" + to_markdown(judge(table, load_config_files(*map(Path, args.config)))))


def finished_rows(table: pd.DataFrame) -> pd.DataFrame:
    """The rows whose modulus is final: finished runs, and quasi-static runs whose loading
    leg is relaxed (loading_row; a partial row before that has no scene)."""
    return table[table["scene"].notna()] if "scene" in table else table.iloc[0:0]


def judge(table: pd.DataFrame, config: dict) -> pd.DataFrame:
    """The findings the finished rows can judge, by pamflow.analysis.findings' rules."""
    done = finished_rows(table)
    rows = [paper_value_row(done, scene, "modulus_MPa", float(paper))
            for scene, paper in done.groupby("scene", sort=False)["paper_modulus_MPa"].first()
            .items() if paper == paper]
    fig3 = config.get("figures", {}).get("figure3", {})
    if {"J4", "T6"} <= set(fig3):
        t6, j4 = fig3["T6"]["uncharged"], fig3["J4"]["uncharged"]
        if {t6, j4} <= set(done["scene"]):
            rows.append(figure3_peak_ratio(done, t6, j4))
    return pd.DataFrame(rows)


def t_interval(values: np.ndarray, confidence: float = 0.95) -> tuple[float, float]:
    """Student-t interval of the mean of `values` (NaN below 2 values)."""
    if len(values) < 2:
        return float("nan"), float("nan")
    low, high = stats.t.interval(confidence, len(values) - 1, loc=values.mean(),
                                 scale=stats.sem(values))
    return float(low), float(high)


def geometric_interval(values: np.ndarray, confidence: float = 0.95
                       ) -> tuple[float, float, float]:
    """Geometric mean and the Student-t interval of the mean of log(values), mapped back: the
    interval for a positive quantity whose replicas spread by factors (NaN unless all > 0)."""
    if len(values) < 2 or not np.all(values > 0):
        return float("nan"), float("nan"), float("nan")
    low, high = t_interval(np.log(values), confidence)
    return float(np.exp(np.log(values).mean())), float(np.exp(low)), float(np.exp(high))


def paired_ratios(table: pd.DataFrame, numerator: str, denominator: str,
                  quantity: str) -> pd.DataFrame:
    """Per replica that both scenes have (final rows), `quantity` in `numerator` over the same
    replica's in `denominator`: columns replica, numerator, denominator, ratio."""
    done = finished_rows(table)
    sides = []
    for scene in (numerator, denominator):
        rows = done[done["scene"] == scene]
        if rows["replica"].duplicated().any():
            raise ValueError(f"scene {scene!r} has two rows for one replica: "
                             f"{sorted(rows.loc[rows['replica'].duplicated(), 'replica'])}")
        sides.append(rows.set_index("replica")[quantity].astype(float))
    both = sides[0].index.intersection(sides[1].index).sort_values()
    num, den = sides[0][both].to_numpy(), sides[1][both].to_numpy()
    return pd.DataFrame({"replica": both, "numerator": num, "denominator": den,
                         "ratio": num / den})


def print_paired(table: pd.DataFrame, numerator: str, denominator: str) -> None:
    """The paired ratios of modulus and peak, with the t interval of their logs."""
    for q in ("modulus_MPa", "peak_stress_MPa"):
        pairs = paired_ratios(table, numerator, denominator, q)
        mean, low, high = geometric_interval(pairs["ratio"].to_numpy())
        verdict = ("resolved" if low > 1 or high < 1 else "not resolved") if low == low else \
            "no interval (n < 2)"
        print(f"paired {numerator} / {denominator}, {q}: n = {len(pairs)}, ratios "
              + ", ".join(f"r{int(r)} {v:.3g}" for r, v in zip(pairs["replica"], pairs["ratio"],
                                                               strict=True))
              + f"; geometric mean {mean:.3g}, 95 % t CI of the logs {low:.3g}-{high:.3g} "
              f"({verdict})")


def write_ensemble(table: pd.DataFrame, out: str) -> None:
    """Replica statistics of every scene with final moduli (finished_rows), as CSV, and a
    markdown table of the modulus and peak stress (NaN values left out per quantity)."""
    done = finished_rows(table)
    summary = summary_table(done)
    for q in ("modulus_MPa", "peak_stress_MPa"):
        values = [v[np.isfinite(v)] for v in (
            done.loc[done["scene"] == scene, q].to_numpy(dtype=float)
            for scene in summary["scene"])]
        bounds = [t_interval(v) for v in values]
        summary[f"{q}_t_low"] = [b[0] for b in bounds]
        summary[f"{q}_t_high"] = [b[1] for b in bounds]
        geo = [geometric_interval(v) for v in values]
        for i, name in enumerate(("geo_mean", "geo_t_low", "geo_t_high")):
            summary[f"{q}_{name}"] = [g[i] for g in geo]
    summary.to_csv(out, index=False)
    print("\n| scene | n | modulus mean ± std (MPa) | 95 % CI bootstrap | 95 % CI t | "
          "geometric mean, t CI of the logs | peak mean ± std (MPa) | 95 % CI bootstrap | "
          "95 % CI t | geometric mean, t CI of the logs |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for _, r in summary.iterrows():
        cells = [f"`{r['scene']}`", f"{r['n']}"]
        for q in ("modulus_MPa", "peak_stress_MPa"):
            cells += [f"{r[q + '_mean']:.3g} ± {r[q + '_std']:.2g}",
                      f"{r[q + '_ci_low']:.3g}–{r[q + '_ci_high']:.3g}",
                      f"{r[q + '_t_low']:.3g}–{r[q + '_t_high']:.3g}",
                      f"{r[q + '_geo_mean']:.3g}, {r[q + '_geo_t_low']:.3g}–"
                      f"{r[q + '_geo_t_high']:.3g}"]
        print(("| " + " | ".join(cells) + " |").replace("nan–nan", "—").replace("nan", "—"))


if __name__ == "__main__":
    main()
