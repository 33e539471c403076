"""The accuracy-cost study's plan: one run per distinct setting, named, checked up front."""

from __future__ import annotations

import pytest

from pamflow.errors import ConfigError
from pamflow.study import PRESET_KNOB, all_scenes, plan_study, study_scenes
from tests.conftest import make_config


def study_config(**study):
    cfg = make_config(**{"dynamics.damping": "10 us"})
    cfg["presets"] = {"paper": {"set": {"dynamics.timestep": "0.1 us"}},
                      "balanced": {"set": {"dynamics.timestep": "1 us"}}}
    cfg["study"] = {"sweeps": {"tiny": {
        "timestep": {"key": "dynamics.timestep", "values": ["0.25 us", "0.5 us", "1 us"]},
        "rate": {"key": "protocols.compression.rate", "values": ["10 cm/s", "20 cm/s"]},
    }}, "presets": ["paper", "balanced"]} | study
    return cfg


def test_points_runs_and_names():
    plan = plan_study(study_config())
    labels = [(p.knob, p.label, p.order) for p in plan.points]
    assert labels == [("timestep", "0.25us", 0), ("timestep", "0.5us", 1),
                      ("timestep", "1us", 2), ("rate", "10cm_s", 0), ("rate", "20cm_s", 1),
                      (PRESET_KNOB, "paper", 0), (PRESET_KNOB, "balanced", 1)]
    by = {(p.knob, p.label): p.run for p in plan.points}
    assert by[("timestep", "0.25us")] == "study_tiny_timestep_0p25us"
    # the scene's own settings (1 us, 20 cm/s) and the balanced preset are one run
    assert by[("rate", "20cm_s")] == by[("timestep", "1us")] == by[(PRESET_KNOB, "balanced")]
    assert len(plan.runs) == 5  # 0.25 us, 0.5 us, the shared one, 10 cm/s, paper


def test_runs_are_scenes_with_the_settings_applied():
    cfg = study_config()
    scenes = study_scenes(cfg)
    assert scenes["study_tiny_timestep_0p25us"].dynamics.timestep == pytest.approx(0.25e-6)
    assert scenes["study_tiny_rate_10cm_s"].protocols["compression"].rate == pytest.approx(0.1)
    assert scenes["study_tiny_preset_paper"].dynamics.timestep == pytest.approx(1e-7)
    assert all(s.dynamics.damping == pytest.approx(1e-5) for s in scenes.values())
    assert set(all_scenes(cfg)) == {"tiny"} | set(scenes)


def test_study_set_applies_to_every_run():
    cfg = study_config(set={"protocols.compression.strain": 0.02})
    assert {s.protocols["compression"].strain for s in study_scenes(cfg).values()} == {0.02}


def test_no_study_no_runs():
    assert plan_study(make_config()) is None
    assert study_scenes(make_config()) == {}


def test_settings_maps_need_labels():
    cfg = study_config(sweeps={"tiny": {"settle": {"values": [
        {"settle.damping": "1 ms"}, {"settle.damping": "10 ms"}]}}})
    with pytest.raises(ConfigError) as err:
        plan_study(cfg)
    assert err.value.key == "study.sweeps.tiny.settle.labels"


def test_label_count_must_match():
    cfg = study_config(sweeps={"tiny": {"settle": {"labels": ["a"], "values": [
        {"settle.damping": "1 ms"}, {"settle.damping": "10 ms"}]}}})
    with pytest.raises(ConfigError) as err:
        plan_study(cfg)
    assert "1 labels for 2 values" in str(err.value)


def test_unknown_reference_scene():
    cfg = study_config(sweeps={"nope": {"timestep": {"key": "dynamics.timestep",
                                                      "values": ["1 us", "2 us"]}}})
    with pytest.raises(ConfigError) as err:
        plan_study(cfg)
    assert err.value.key == "study.sweeps.nope"


def test_reference_scene_without_the_protocol():
    cfg = study_config()
    del cfg["scenes"]["tiny"]["protocols"]["compression"]
    with pytest.raises(ConfigError) as err:
        plan_study(cfg)
    assert "no compression protocol" in str(err.value)


def test_a_bad_value_names_the_knob():
    cfg = study_config(sweeps={"tiny": {"timestep": {"key": "dynamics.timestep",
                                                      "values": ["1 us", "3 m"]}}})
    with pytest.raises(ConfigError) as err:
        plan_study(cfg)
    assert err.value.key == "study.sweeps.tiny.timestep.values.1"
    assert "not a time" in str(err.value)


def test_unknown_preset_in_the_study():
    with pytest.raises(ConfigError) as err:
        plan_study(study_config(presets=["quick"]))
    assert err.value.key == "study.presets.0"


def test_demo_study_plans():
    from pamflow.config import REPO_ROOT, load_yaml

    plan = plan_study(load_yaml(REPO_ROOT / "config" / "config.yaml"))
    assert plan is not None and plan.threads == 1
    refs = {p.reference for p in plan.points}
    assert refs <= {"j4_cell", "t6_layer", "j4_charged"}
    assert len(plan.runs) < len(plan.points)  # shared runs are simulated once


def test_presets_run_only_on_preset_scenes():
    cfg = study_config()
    cfg["scenes"]["other"] = cfg["scenes"]["tiny"]
    cfg["study"]["sweeps"]["other"] = cfg["study"]["sweeps"]["tiny"]
    cfg["study"]["preset_scenes"] = ["other"]
    plan = plan_study(cfg)
    assert {p.reference for p in plan.points if p.knob == PRESET_KNOB} == {"other"}
    cfg["study"]["preset_scenes"] = ["nope"]
    with pytest.raises(ConfigError) as err:
        plan_study(cfg)
    assert err.value.key == "study.preset_scenes.0"


def test_a_job_finds_its_scene_or_study_run():
    from pamflow.study import scene_named

    cfg = study_config()
    assert scene_named(cfg, "tiny").name == "tiny"
    assert scene_named(cfg, "study_tiny_rate_10cm_s").protocols["compression"].rate == \
        pytest.approx(0.1)
    with pytest.raises(ConfigError):
        scene_named(cfg, "study_tiny_rate_3cm_s")


def test_a_scene_named_like_a_study_run_is_refused():
    cfg = study_config()
    cfg["scenes"]["study_tiny_rate_10cm_s"] = cfg["scenes"]["tiny"]
    with pytest.raises(ConfigError) as err:
        all_scenes(cfg)
    assert "taken by a study run" in str(err.value)
