"""pamflow as a Snakemake module of another project, run from a folder outside the repo.

The project's Snakefile is the two lines the README gives (`module pamflow: snakefile: ...
config: config` and `use rule * from pamflow`): scripts, conda env, schema and report captions
must then be found relative to pamflow's own workflow files, not to the project's folder.

Cost: one scene of config/ci.yaml, ci_j4_ens, its first replica's compression only (a 6-ring
settle and one cycle, ~40 s on the shared 2-core machine), instead of all of ci.yaml (~2 min
more, and tests/regression runs it anyway). The scene keeps `replicas: 4`, so its run keeps
the name and seed it has in ci.yaml, and the runs are bit-reproducible: the module run must
give the moduli a direct run of ci.yaml gives, tests/regression/reference_moduli.csv (which
tests/regression holds the direct run to)."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest
import yaml

from pamflow.regression import CI_CONFIG, REFERENCE, compare
from tests.workflow.test_snakemake import REPO, snakemake

pytestmark = pytest.mark.workflow

SCENE, RUN, PROTOCOL = "ci_j4_ens", "ci_j4_ens_r1", "compression"

PROJECT_SNAKEFILE = """\
configfile: "config/config.yaml"


module pamflow:
    snakefile:
        "{snakefile}"
    config:
        config


use rule * from pamflow
"""


def one_scene_config(name: str) -> dict:
    """config/ci.yaml with only scene `name` (anchors resolved, figures dropped: they name
    other scenes)."""
    full = yaml.safe_load(CI_CONFIG.read_text())
    return {"threads": full["threads"], "scenes": {name: full["scenes"][name]}}


@pytest.fixture(scope="module")
def module_project(tmp_path_factory) -> Path:
    project = tmp_path_factory.mktemp("project")
    assert REPO not in project.resolve().parents  # outside the repo, so nothing resolves there
    (project / "config").mkdir()
    (project / "config" / "config.yaml").write_text(yaml.safe_dump(one_scene_config(SCENE)))
    (project / "Snakefile").write_text(
        PROJECT_SNAKEFILE.format(snakefile=REPO / "workflow" / "Snakefile"))
    target = f"results/{RUN}/{PROTOCOL}/summary.json"
    proc = snakemake(project, target, snakefile=project / "Snakefile")
    assert proc.returncode == 0, proc.stderr[-3000:]
    return project


def test_module_run_gives_the_direct_runs_moduli(module_project):
    row = json.loads((module_project / "results" / RUN / PROTOCOL / "summary.json")
                     .read_text())["row"]
    got = pd.DataFrame([row])
    reference = pd.read_csv(REFERENCE)
    reference = reference[(reference["run"] == RUN) & (reference["protocol"] == PROTOCOL)]
    assert len(reference) == 1
    problems = compare(got, reference)
    assert not problems, "\n".join(problems)


def test_module_jobs_ran_the_workflows_own_scripts_and_wrote_in_the_project(module_project):
    """The stage folders and rule logs are the project's; the deck is pamflow's."""
    stage = module_project / "results" / RUN / "equilibrate"
    assert f"scene '{RUN}' | stage 'equilibrate'" in (stage / "deck.lmp").read_text()
    assert (module_project / "logs" / RUN / "equilibrate.log").exists()
    assert not (module_project / "scripts").exists()  # nothing copied into the project
    assert not (module_project / "workflow").exists()
