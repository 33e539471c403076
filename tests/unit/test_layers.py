"""Imports point down the layers, and building the Snakemake DAG stays light.

Layers, lowest first: a module may import its own layer and the layers below it, never one
above. Every `import` / `from ... import` counts, at top level or inside a function (a lazy
import is still a dependency). The config layer sits above geometry because the config
check asks the geometry whether a lattice can be built; it builds the scenes the layers
above read.
"""

from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "pamflow"

LAYERS: list[tuple[str, tuple[str, ...]]] = [
    ("base", ("pamflow", "pamflow.errors", "pamflow.units", "pamflow.scene", "pamflow.layout")),
    ("geometry", ("pamflow.geometry", "pamflow.electrostatics")),
    ("config", ("pamflow.settings", "pamflow.config", "pamflow.study", "pamflow.convergence",
                "pamflow.charge_map", "pamflow.sweep", "pamflow.resources")),
    ("lammps", ("pamflow.lammps",)),
    ("stages", ("pamflow.stages",)),
    ("analysis", ("pamflow.analysis",)),
    ("plots", ("pamflow.plots",)),
    ("jobs", ("pamflow.lattice_files", "pamflow.figures", "pamflow.workflow", "pamflow.cli",
              "pamflow.regression", "pamflow.status")),
]

# What `snakemake -n` imports to build the DAG (workflow/rules/common.smk), and what it
# must not pull in.
DAG_MODULES = ("pamflow.config", "pamflow.study", "pamflow.convergence", "pamflow.charge_map",
               "pamflow.sweep", "pamflow.resources",
               "pamflow.stages.runner",
               "pamflow.scene", "pamflow.layout")
HEAVY = ("MDAnalysis", "matplotlib")


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def layer_of(module: str) -> int | None:
    """Index of the layer whose longest-matching prefix names `module`."""
    best, depth = None, -1
    for i, (_, prefixes) in enumerate(LAYERS):
        for prefix in prefixes:
            if (module == prefix or module.startswith(prefix + ".")) and \
                    prefix.count(".") > depth:
                best, depth = i, prefix.count(".")
    return best


def imported_modules(module: str, path: Path) -> set[str]:
    """pamflow modules that `module` imports anywhere in its source."""
    is_package = path.name == "__init__.py"
    package = module if is_package else module.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            for a in node.names:  # `from pamflow import resources` imports a module
                sub = f"{target}.{a.name}"
                found.add(sub if sub in MODULES else target)
    return {m for m in found if m == "pamflow" or m.startswith("pamflow.")}


def test_every_module_has_a_layer():
    assert [m for m in MODULES if layer_of(m) is None] == []


def test_the_walker_sees_lazy_relative_and_from_package_imports(tmp_path):
    src = tmp_path / "pamflow" / "stages" / "x.py"
    src.parent.mkdir(parents=True)
    src.write_text("from . import runner\nfrom ..analysis.structure import a\n"
                   "def f():\n    from pamflow import figures\n    import pamflow.plots.curves\n")
    found = imported_modules("pamflow.stages.x", src)
    assert found == {"pamflow.stages.runner", "pamflow.analysis.structure", "pamflow.figures",
                     "pamflow.plots.curves"}


@pytest.mark.parametrize("module", sorted(MODULES))
def test_no_import_points_up_a_layer(module):
    mine = layer_of(module)
    up = sorted(f"{m} ({LAYERS[layer_of(m)][0]})" for m in imported_modules(module, MODULES[module])
                if layer_of(m) is not None and layer_of(m) > mine)
    assert up == [], f"{module} ({LAYERS[mine][0]}) imports up: {up}"


def test_building_the_dag_loads_neither_mdanalysis_nor_matplotlib():
    """The modules common.smk imports, and the cost model the rules call on every scene."""
    code = (
        "import json, sys\n"
        + "".join(f"import {m}\n" for m in DAG_MODULES)
        + "from pamflow.config import load_config_file\n"
        "from pamflow import resources\n"
        "for scene in load_config_file('config/ci.yaml').values():\n"
        "    for stage in scene.stages:\n"
        "        resources.mem_mb(scene, stage), resources.runtime_min(scene, stage)\n"
        f"print(json.dumps([m for m in {HEAVY!r} if m in sys.modules]))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=PACKAGE.parent, capture_output=True,
                         text=True, check=True)
    assert json.loads(out.stdout) == []


def test_the_package_root_reexports_the_analysis_layer_lazily():
    """`pamflow.open_stage` is the one name the root takes from a layer above it, by design
    (one call for notebooks). It goes through `importlib` on first attribute access (PEP 562),
    which the walker above does not see, so it is pinned here: only declared names, each
    from the analysis layer, and `import pamflow` alone loads neither MDAnalysis nor
    matplotlib."""
    import pamflow

    analysis = [name for name, _ in LAYERS].index("analysis")
    assert pamflow._LAZY == {"open_stage": "pamflow.analysis.stage"}
    assert all(layer_of(m) == analysis for m in pamflow._LAZY.values())
    code = ("import json, sys\nimport pamflow\n"
            f"light = [m for m in {HEAVY!r} if m in sys.modules]\n"
            "pamflow.open_stage\n"
            "print(json.dumps([light, 'MDAnalysis' in sys.modules]))\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=PACKAGE.parent, capture_output=True,
                         text=True, check=True)
    assert json.loads(out.stdout) == [[], True]
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        pamflow.nope  # noqa: B018
