"""The accuracy-cost study: which runs a config's `study` section asks for.

Each reference scene is varied one knob at a time (a sweep: the most accurate value first)
and run once per preset. A run is an ordinary scene (named study_<scene>_<knob>_<label>)
that goes through the same rules as any other; runs that come out identical after the
settings are applied (a knob value equal to the scene's own) are simulated once and shared.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterator, Mapping
from dataclasses import asdict, dataclass, field
from typing import Any

from pamflow.config import load_scenes, scene_from_config, validate
from pamflow.errors import ConfigError
from pamflow.scene import Scene
from pamflow.settings import apply_settings, expand_presets

PRESET_KNOB = "preset"  # the knob name of the preset comparison


@dataclass(frozen=True)
class StudyPoint:
    """One setting of one knob of one reference scene, and the run that measures it."""

    reference: str  # the reference scene's name
    knob: str  # knob name, or PRESET_KNOB
    label: str  # the setting's name
    order: int  # position in the sweep; 0 is the most accurate (the errors' reference)
    run: str  # name of the scene that is run for it
    settings: dict[str, Any] = field(default_factory=dict)


@dataclass
class StudyPlan:
    protocol: str
    threads: int
    points: list[StudyPoint]
    runs: dict[str, Scene]  # run name -> its scene (settings applied, validated)

    def as_params(self) -> dict[str, Any]:
        """What the accuracy_cost rule needs (Snakemake params: plain data)."""
        return {"protocol": self.protocol, "points": [asdict(p) for p in self.points]}


def _label(value: Any) -> str:
    text = re.sub(r"\s+", "", str(value)).replace("/", "_")
    if not re.fullmatch(r"[A-Za-z0-9._+-]+", text):
        raise ValueError(text)
    return text


def _run_name(reference: str, knob: str, label: str) -> str:
    return f"study_{reference}_{knob}_{label.replace('.', 'p').replace('+', '')}"


def _build(name: str, raw: Mapping[str, Any], presets: Mapping[str, Any]) -> tuple[Scene, str]:
    """The run's scene (validated like any config scene) and its SI content as text: equal
    text, equal simulation (so `n_sites: auto` and 14 on a J4 ring, or '1 cm/s' and
    '10 mm/s', are one run)."""
    data = validate(expand_presets({"scenes": {name: dict(raw)}, "presets": dict(presets)}))
    scene = scene_from_config(name, data["scenes"][name])
    text = json.dumps({k: v for k, v in asdict(scene).items() if k not in ("name", "description")},
                      sort_keys=True, default=str)
    return scene, text


@dataclass
class _Runs:
    """The points planned so far and their distinct runs: points whose scenes simulate the
    same (equal SI text) share one run, the first point's."""

    presets: Mapping[str, Any]
    points: list[StudyPoint] = field(default_factory=list)
    runs: dict[str, Scene] = field(default_factory=dict)
    by_text: dict[str, str] = field(default_factory=dict)

    def add(self, reference: str, knob: str, label: str, order: int, raw: dict[str, Any],
            settings: dict[str, Any], where: str) -> None:
        name = _run_name(reference, knob, label)
        try:
            scene, text = _build(name, raw, self.presets)
        except ConfigError as exc:
            raise ConfigError(where, f"gives an invalid scene: {exc}") from None
        run = self.by_text.setdefault(text, name)
        if run == name:
            self.runs[name] = scene
        self.points.append(StudyPoint(reference, knob, label, order, run, settings))


def _reference_base(study: Mapping[str, Any], base_scenes: Mapping[str, Any],
                    reference: str) -> dict[str, Any]:
    """The reference scene's raw section with the study's common settings applied."""
    where = f"study.sweeps.{reference}"
    if reference not in base_scenes:
        raise ConfigError(where, f"no scene named '{reference}' (scenes: "
                                 f"{', '.join(sorted(base_scenes))})")
    scene_raw = base_scenes[reference]
    protocol = study["protocol"]
    if protocol not in scene_raw.get("protocols", {}):
        raise ConfigError(where, f"scene '{reference}' has no {protocol} protocol, which "
                                 "the study measures")
    base = apply_settings({k: v for k, v in scene_raw.items() if k != "preset"},
                          study["set"], "study.set")
    base["description"] = f"accuracy-cost study run of scene '{reference}'"
    return base


def _knob_values(spec: Mapping[str, Any], kw: str) -> Iterator[tuple[int, str, dict[str, Any]]]:
    """A knob's values as (order, label, settings), checked one by one as they are planned."""
    labels = spec.get("labels")
    values = spec["values"]
    if labels is not None and len(labels) != len(values):
        raise ConfigError(f"{kw}.labels", f"{len(labels)} labels for "
                                          f"{len(values)} values")
    if len(set(labels or [])) != len(labels or []):
        raise ConfigError(f"{kw}.labels", "labels must differ from each other")
    for i, value in enumerate(values):
        if isinstance(value, Mapping):
            settings = dict(value)
        elif "key" in spec:
            settings = {spec["key"]: value}
        else:
            raise ConfigError(f"{kw}.values.{i}", "give the knob's 'key', or make "
                                                  "each value a settings map")
        if labels is not None:
            label = labels[i]
        else:
            try:
                label = _label(value)
            except ValueError:
                raise ConfigError(f"{kw}.labels", "give labels: the values do not "
                                                  "make names") from None
        yield i, label, settings


def _check_labels_distinct(points: list[StudyPoint]) -> None:
    """Two points of one knob with one label would share a run name and a plot label."""
    labels_seen: dict[tuple[str, str], set[str]] = {}
    for p in points:
        seen = labels_seen.setdefault((p.reference, p.knob), set())
        if p.label in seen:
            raise ConfigError(f"study.sweeps.{p.reference}.{p.knob}",
                              f"two values have the label '{p.label}'; give distinct labels")
        seen.add(p.label)


def plan_study(config: Mapping[str, Any]) -> StudyPlan | None:
    """The study's runs and points, or None when the config has no `study` section."""
    data = validate(config)
    study = data.get("study")
    if not study:
        return None
    presets = data.get("presets", {})
    base_scenes = expand_presets(data)["scenes"]
    plan = _Runs(presets)
    for reference, knobs in study["sweeps"].items():
        base = _reference_base(study, base_scenes, reference)
        for knob, spec in knobs.items():
            kw = f"study.sweeps.{reference}.{knob}"
            for i, label, settings in _knob_values(spec, kw):
                plan.add(reference, knob, label, i,
                         apply_settings(base, settings, f"{kw}.values.{i}"),
                         settings, f"{kw}.values.{i}")
        preset_scenes = study.get("preset_scenes", list(study["sweeps"]))
        for i, preset in enumerate(study["presets"] if reference in preset_scenes else []):
            pw = f"study.presets.{i}"
            if preset not in presets:
                raise ConfigError(pw, f"no preset named '{preset}' (presets: "
                                      f"{', '.join(sorted(presets)) or 'none defined'})")
            plan.add(reference, PRESET_KNOB, preset, i, base | {"preset": preset},
                     dict(presets[preset]["set"]), pw)
    for i, name in enumerate(study.get("preset_scenes", [])):
        if name not in study["sweeps"]:
            raise ConfigError(f"study.preset_scenes.{i}", f"'{name}' is not a reference scene "
                                                          "of study.sweeps")
    _check_labels_distinct(plan.points)
    return StudyPlan(protocol=study["protocol"], threads=study["threads"], points=plan.points,
                     runs=plan.runs)


def study_scenes(config: Mapping[str, Any], plan: StudyPlan | None = None) -> dict[str, Scene]:
    """The study's runs as scenes (empty without a study)."""
    plan = plan if plan is not None else plan_study(config)
    return dict(plan.runs) if plan is not None else {}


def scene_named(config: Mapping[str, Any], name: str) -> Scene:
    """The scene a job runs: one of the config's (or a replica of one), a sweep run
    (convergence, charge map), or else a study run (planning the study, ~2 s on the demo
    config, only for study jobs)."""
    from pamflow.sweep import all_sweep_scenes

    for scenes in (lambda: load_scenes(config), lambda: all_sweep_scenes(config)):
        found = scenes().get(name)
        if found is not None:
            return found
    runs = study_scenes(config)
    if name not in runs:
        raise ConfigError("scenes", f"no scene, replica, sweep or study run named "
                                    f"'{name}'")
    return runs[name]


def all_scenes(config: Mapping[str, Any], plan: StudyPlan | None = None) -> dict[str, Scene]:
    """The config's scenes and the study's runs: every scene a stage rule may be asked for."""
    scenes = load_scenes(config)
    runs = study_scenes(config, plan)
    clash = sorted(set(scenes) & set(runs))
    if clash:
        raise ConfigError(f"scenes.{clash[0]}", "the name is taken by a study run; rename "
                                                 "the scene (study runs are study_<scene>_...)")
    return scenes | runs
