# Helpers only: config validation, scene lookup and the file lists rules ask for.
from snakemake.utils import validate

from pamflow import resources as stage_cost
from pamflow.config import ensembles, load_scenes
from pamflow.charge_map import charge_map_points
from pamflow.convergence import convergence_points
from pamflow.scene import MECHANICAL
from pamflow.layout import (
    ACTUATION_ANALYSIS_FILES,
    BENCHMARK_FILE,
    LATTICE_FILES,
    PROTOCOL_ANALYSIS_FILES,
    STAGE_FILES,
    analysis_input_files,
    rule_log,
    stage_file,
    stage_input_files,
)
from pamflow.scene import scene_params, shared_stages, stage_runs
from pamflow.settings import expand_bases
from pamflow.stages.decks import DECK_FORMAT
from pamflow.study import all_scenes, plan_study, study_scenes
from pamflow.sweep import all_sweep_scenes

# A scene's `base` first (a variant states only what it changes), then structure, types and
# defaults (the same schema pamflow.config uses), then units and physics, all before any job
# is scheduled: a bad value stops here with its key path.
config.update(expand_bases(config))
validate(config, schema="../schemas/config.schema.yaml")
SCENES = load_scenes(config)
# The accuracy-cost study's runs (config 'study'): scenes of their own, run by the same
# rules, asked for only by the accuracy_cost target.
STUDY = plan_study(config)
ALL_SCENES = all_scenes(config, STUDY)  # refuses a scene named like a study run
# The sweeps' runs (config 'convergence', 'charge_map'), planned sizes included: scenes of
# their own, asked for only by the sweep targets.
SWEEPS = all_sweep_scenes(config)
if set(SWEEPS) & set(ALL_SCENES):
    raise ValueError(
        f"scene names clash with sweep runs (conv_..., cmap_...): "
        f"{sorted(set(SWEEPS) & set(ALL_SCENES))[:3]}"
    )
ALL_SCENES |= SWEEPS
STUDY_RUNS = study_scenes(config, STUDY)  # the plan's own scenes, not built again
RESULTS = config.get("results", "results")
# A settle (or charge relax) shared by scenes with the same lattice and settle (and charge)
# runs once; the others start from it (pamflow.scene.shared_stages): a charged scene from
# its uncharged twin's settle, a quasi-static twin from the rate twin's charge relax.
# (Study runs keep their own: the study times each run's stages.)
SHARED = shared_stages(SCENES | SWEEPS)
STAGE_RUNS = stage_runs(SCENES | SWEEPS)
# The config's scenes by name, each with its replicas (one scene without replicas).
ENSEMBLES = ensembles(SCENES)
ENSEMBLE_PATTERN = "|".join(sorted(ENSEMBLES)) or "NONE"


wildcard_constraints:
    scene="|".join(sorted(ALL_SCENES)) or "NONE",


def stage_path(scene, stage, name):
    return stage_file(RESULTS, scene, stage, name)


def analysis_inputs(stage):
    """What the analysis of a stage reads (with the {scene} wildcard)."""
    return analysis_input_files(RESULTS, "{scene}", stage)


def analysis_output(stage, key):
    """One file the analysis of a stage writes (with the {scene} wildcard)."""
    names = ACTUATION_ANALYSIS_FILES if stage == "actuation" else PROTOCOL_ANALYSIS_FILES
    return stage_path("{scene}", stage, names[key])


def stage_outputs(stage):
    """The files every stage folder holds (with the {scene} wildcard)."""
    return {key: stage_path("{scene}", stage, name) for key, name in STAGE_FILES.items()}


def stage_inputs(stage):
    """Input function: the lattice, and the restart of the stage this one starts from."""

    def inputs(wildcards):
        previous = ALL_SCENES[wildcards.scene].previous_stage(stage)
        source = SHARED.get(wildcards.scene, {}).get(previous, wildcards.scene)
        return stage_input_files(RESULTS, source, previous)

    return inputs


def stage_params(stage):
    """Params of a stage rule: the stage's view of its scene (Scene.stage_view), the one
    value its job builds the deck from, so editing anything the stage reads reruns it
    (Snakemake's params rerun trigger) and nothing else does."""
    return lambda wildcards: scene_params(ALL_SCENES[wildcards.scene].stage_view(stage))


def stage_threads(stage):
    """LAMMPS cores of a stage: config 'threads' for the loading stages, 1 for the settle
    (short, and 1 thread keeps it reproducible); study runs use study.threads throughout."""

    def threads(wildcards):
        if wildcards.scene in STUDY_RUNS:
            return config["study"]["threads"]
        return config["threads"] if stage in ("compression", "shear", "charge", "actuation") else 1

    return threads


def stage_benchmark(stage):
    """Snakemake's benchmark file of a stage job (wall and CPU time, memory)."""
    return f"{RESULTS}/{{scene}}/{stage}/{BENCHMARK_FILE}"


def stage_mem_mb(stage):
    """Memory request (MB) of a stage job, from the scene's size and charge model
    (pamflow.resources.mem_mb)."""
    return lambda wildcards: stage_cost.mem_mb(ALL_SCENES[wildcards.scene], stage)


def stage_runtime(stage):
    """Wall-time request (minutes) of a stage job: its step count (cap, loading legs or
    duration) x the measured cost per step, with margin (pamflow.resources.runtime_min)."""
    return lambda wildcards: stage_cost.runtime_min(ALL_SCENES[wildcards.scene], stage)


def all_summaries():
    """summary.json of every protocol of every scene (the rows of moduli.csv)."""
    return [
        stage_path(name, protocol, PROTOCOL_ANALYSIS_FILES["summary"])
        for name, scene in SCENES.items()
        for protocol in scene.protocols
        if protocol in MECHANICAL
    ]


def ensemble_curves(wildcards):
    """The stress-strain tables and summaries of every replica of a (config) scene."""
    runs = [sc.name for sc in ENSEMBLES[wildcards.ensemble]]
    return {
        "curves": [
            stage_path(r, wildcards.protocol, PROTOCOL_ANALYSIS_FILES["curve"]) for r in runs
        ],
        "summaries": [
            stage_path(r, wildcards.protocol, PROTOCOL_ANALYSIS_FILES["summary"]) for r in runs
        ],
    }


def first_replica_files(wildcards):
    """What a snapshot figure is drawn from: the first replica's trajectory and series."""
    run = ENSEMBLES[wildcards.ensemble][0].name
    return {
        "traj": stage_path(run, wildcards.protocol, STAGE_FILES["traj"]),
        "thermo": stage_path(run, wildcards.protocol, STAGE_FILES["thermo"]),
        "data": stage_path(run, "lattice", LATTICE_FILES["data"]),
    }


def composite_inputs(wildcards):
    """The stress-strain tables and summaries (of every replica) a composite figure (figure2,
    figure3) is drawn from, and each selected scene's first trajectory for its inset."""
    selection = config["figures"][wildcards.figure]
    names = [
        n for ref in selection.values() for n in (ref.values() if isinstance(ref, dict) else [ref])
    ]
    protocols = ("compression", "shear") if wildcards.figure == "figure2" else ("compression",)
    runs = [(sc.name, p) for n in names for p in protocols for sc in ENSEMBLES[n]]
    firsts = [ENSEMBLES[n][0].name for n in names]  # their insets: the sample before loading
    return {
        "curves": [stage_path(r, p, PROTOCOL_ANALYSIS_FILES["curve"]) for r, p in runs],
        "summaries": [stage_path(r, p, PROTOCOL_ANALYSIS_FILES["summary"]) for r, p in runs],
        "trajs": [stage_path(r, "compression", STAGE_FILES["traj"]) for r in firsts],
        "datas": [stage_path(r, "lattice", LATTICE_FILES["data"]) for r in firsts],
    }


def get_final_output():
    """Every stage folder, the lattice pictures, the tables and every figure."""
    out = [f"{RESULTS}/tables/{t}.csv" for t in ("moduli", "summary", "stiffening")]
    for name, scene in SCENES.items():
        out.append(stage_path(name, "lattice", LATTICE_FILES["picture"]))
        out += [stage_path(name, stage, STAGE_FILES["run"]) for stage in STAGE_RUNS[name]]
        for protocol in scene.protocols:
            if protocol == "actuation":
                out.append(f"{RESULTS}/figures/{name}_actuation.png")
                out.append(f"{RESULTS}/figures/{name}_actuation.gif")
    for ensemble, members in ENSEMBLES.items():  # one figure over a scene's replicas
        for protocol in members[0].protocols:
            if protocol in MECHANICAL:
                out.append(f"{RESULTS}/figures/{ensemble}_{protocol}.png")
                out.append(f"{RESULTS}/figures/{ensemble}_{protocol}_snapshots.png")
    out += [f"{RESULTS}/figures/{fig}.png" for fig in config["figures"]]
    return out


def study_inputs(wildcards):
    """Everything the accuracy_cost tables read: per run, the protocol's summary, and each
    stage's run.json, benchmark, series, LAMMPS log (its loop times) and final state."""
    if STUDY is None:
        raise ValueError("the accuracy_cost target needs a 'study' section in the config")
    files = []
    for name in sorted(STUDY.runs):
        scene = STUDY_RUNS[name]
        files.append(stage_path(name, STUDY.protocol, PROTOCOL_ANALYSIS_FILES["summary"]))
        files += [stage_path(name, "lattice", LATTICE_FILES[k]) for k in ("rings", "topology")]
        for stage in scene.preparation_stages + [STUDY.protocol]:
            files += [
                stage_path(name, stage, f)
                for f in (
                    *(STAGE_FILES[k] for k in ("run", "thermo", "lammps_log", "state")),
                    BENCHMARK_FILE,
                )
            ]
    return files


def sweep_inputs(points):
    """Per run of a sweep's points (the config scenes of its point dicts), its compression
    summary and the run.json of every stage it runs (wall times, settled heights)."""
    names = {p["scene"] for p in points}
    runs = [sc for sc in SWEEPS.values() if sc.ensemble_name in names]
    return {
        "summaries": [
            stage_path(sc.name, "compression", PROTOCOL_ANALYSIS_FILES["summary"]) for sc in runs
        ],
        "runs": [
            stage_path(sc.name, st, STAGE_FILES["run"]) for sc in runs for st in STAGE_RUNS[sc.name]
        ],
    }


def sweep_shared(points):
    """Per run of a sweep's points, whose run of each shareable stage it uses (SHARED), so
    that its tables can charge each replica for the settle and relax it starts from."""
    names = {p["scene"] for p in points}
    return {sc.name: SHARED[sc.name] for sc in SWEEPS.values() if sc.ensemble_name in names}


def convergence_inputs(planned):
    """Input function of a convergence target (sweep_inputs of its points)."""

    def inputs(wildcards):
        points = convergence_points(config, planned)
        if not points:
            raise ValueError("the convergence target needs a 'convergence' section")
        return sweep_inputs(points)

    return inputs


def charge_map_inputs(planned):
    """Input function of a charge_map target (sweep_inputs of its points)."""

    def inputs(wildcards):
        points = charge_map_points(config, planned)
        if not points:
            raise ValueError(
                "the charge_map target needs a 'charge_map' section"
                + (" with planned_cells" if planned else "")
            )
        return sweep_inputs(points)

    return inputs
