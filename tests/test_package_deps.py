"""Every etcc_* package a package imports is declared in its package.xml (issue 15).

Imports are read with ast from every module of src/<pkg>/ (also the ones inside functions); a
dependency counts as declared by <depend>, <exec_depend> or <build_export_depend>. The graph of
the declared etcc_* dependencies must have no cycle (colcon refuses one). The robot-side package
(etcc_agent) imports neither the simulator, the trainer nor torch, and does not depend on them, so
a robot installs without them: read from the source (every import) and tried (every module
imported in a fresh interpreter in which they cannot be imported, a shipped policy loaded and run).
"""
import ast
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RUN_DEPENDS = ("depend", "exec_depend", "build_export_depend")

#: (package, imported package) -> the folder whose imports are pending (none left)
PENDING: dict = {}
#: what the robot-side package must not import (top-level module names)
NOT_ON_A_ROBOT = ("etcc_sim", "etcc_training", "torch")


def packages() -> dict:
    return {p.parent.name: p for p in sorted((ROOT / "src").glob("*/package.xml"))}


def declared(package_xml: Path) -> set:
    root = ET.parse(package_xml).getroot()
    return {e.text.strip() for e in root if e.tag in RUN_DEPENDS and e.text}


def imported(pkg_dir: Path, prefix: str = "etcc") -> dict:
    """{top-level package: [module paths relative to pkg_dir]} of the absolute imports."""
    out = {}
    for path in sorted(pkg_dir.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names = [node.module]
            else:
                continue
            for name in names:
                top = name.split(".")[0]
                if top.startswith(prefix) and top != pkg_dir.name:
                    out.setdefault(top, set()).add(path.relative_to(pkg_dir).as_posix())
    return {k: sorted(v) for k, v in out.items()}


def undeclared(pkg: str, xml: Path) -> list[str]:
    deps, missing = declared(xml), []
    for dep, files in imported(xml.parent).items():
        pending = PENDING.get((pkg, dep))
        files = [f for f in files if not (pending and f.startswith(pending))]
        if dep not in deps and files:
            missing.append(f"{pkg} imports {dep} undeclared ({', '.join(files)})")
    return missing


def test_the_check_sees_an_undeclared_import(tmp_path):
    pkg = tmp_path / "etcc_x"
    (pkg / "etcc_x").mkdir(parents=True)
    (pkg / "etcc_x" / "m.py").write_text("import numpy\n\n\ndef f():\n"
                                         "    from etcc_y.core import z\n")
    (pkg / "package.xml").write_text("<package format='3'><name>etcc_x</name>"
                                     "<exec_depend>etcc_z</exec_depend></package>")
    assert undeclared("etcc_x", pkg / "package.xml") == [
        "etcc_x imports etcc_y undeclared (etcc_x/m.py)"]


def test_every_imported_etcc_package_is_declared():
    missing = [m for pkg, xml in packages().items() for m in undeclared(pkg, xml)]
    assert not missing, "add an <exec_depend> to the package.xml:\n" + "\n".join(missing)


def test_declared_dependencies_have_no_cycle():
    pk = packages()
    graph = {p: {d for d in declared(x) if d in pk} for p, x in pk.items()}
    done, path = set(), []

    def visit(p):
        assert p not in path, "dependency cycle: " + " -> ".join(path[path.index(p):] + [p])
        if p in done:
            return
        path.append(p)
        for d in sorted(graph[p]):
            visit(d)
        path.pop()
        done.add(p)

    for p in sorted(graph):
        visit(p)


def test_the_robot_side_package_depends_on_neither_simulator_nor_torch():
    pk = packages()
    below, todo = set(), ["etcc_agent"]
    while todo:                      # etcc_agent and every etcc_* package it depends on
        p = todo.pop()
        below.add(p)
        todo += [d for d in declared(pk[p]) if d in pk and d not in below]
    for p in sorted(below):
        bad = [d for d in declared(pk[p]) if d in NOT_ON_A_ROBOT or "torch" in d]
        assert not bad, f"{p}/package.xml depends on {bad}: a robot would install them"


def test_the_robot_side_package_imports_neither_simulator_nor_torch():
    """Every import in src/etcc_agent, also those inside functions (never run by a test)."""
    found = {}
    for name in NOT_ON_A_ROBOT:
        found.update(imported(ROOT / "src" / "etcc_agent", name))
    assert not found, f"etcc_agent imports {found}: move that code up (etcc_sim, etcc_training)"


#: run in a fresh interpreter: block the names in argv[2], import every module of package argv[1],
#: then load and run the policy in argv[3] (if given); prints what was asked for and what failed
_PROBE = r"""
import importlib, importlib.abc, json, pkgutil, sys
BLOCK, asked, failed, current = set(sys.argv[2].split(",")), [], {}, sys.argv[1]
class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in BLOCK:
            asked.append([current, name])
            raise ModuleNotFoundError(f"{name} is blocked", name=name)
sys.meta_path.insert(0, Block())
pkg = importlib.import_module(current)
for m in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + ".", onerror=lambda n: None):
    current = m.name
    try:
        importlib.import_module(m.name)
    except Exception as e:
        failed[m.name] = repr(e)
if len(sys.argv) > 3:
    import numpy as np
    from etcc_agent.core.policy import load_policy
    current = "load_policy"
    a = load_policy(sys.argv[3]).act(np.zeros((2, 12), np.float32), np.zeros(2), 0.0)
    assert a.shape == (2, 3) and np.isfinite(a).all(), a
print(json.dumps({"asked": asked, "failed": failed,
                  "loaded": sorted(k for k in sys.modules if k.split(".")[0] in BLOCK)}))
"""


def probe(src: Path, package: str, block, policy=None) -> dict:
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(src), os.environ.get("PYTHONPATH", "")]))
    p = subprocess.run([sys.executable, "-c", _PROBE, package, ",".join(block)]
                       + ([str(policy)] if policy else []),
                       env=env, capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert p.returncode == 0, p.stderr[-3000:]
    return json.loads(p.stdout.splitlines()[-1])


def test_the_probe_sees_a_blocked_import(tmp_path):
    (tmp_path / "etcc_x").mkdir()
    (tmp_path / "etcc_x" / "__init__.py").write_text("")
    (tmp_path / "etcc_x" / "ok.py").write_text("import json\n")
    (tmp_path / "etcc_x" / "m.py").write_text("try:\n    import torch\nexcept ImportError:\n"
                                              "    torch = None\n")
    out = probe(tmp_path, "etcc_x", NOT_ON_A_ROBOT)
    assert out["asked"] == [["etcc_x.m", "torch"]] and out["failed"] == {}


def test_every_agent_module_imports_without_simulator_or_torch():
    """A robot's install: etcc_sim, etcc_training and torch absent; a shipped policy still runs
    (core.policy reads the numpy export). Modules that need rclpy or etcc_msgs are tried where
    the workspace is built (`./etcc test`); the core never needs them."""
    policy = next(p.parent for p in sorted((ROOT / "policies").glob("*/manifest.yaml")))
    out = probe(ROOT / "src" / "etcc_agent", "etcc_agent", NOT_ON_A_ROBOT, policy)
    assert out["asked"] == [] and out["loaded"] == [], out
    core = {m: e for m, e in out["failed"].items() if m.startswith("etcc_agent.core")}
    assert not core, core
