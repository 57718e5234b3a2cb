"""Every etcc_* package a package imports is declared in its package.xml (issue 15).

Imports are read with ast from every module of src/<pkg>/ (also the ones inside functions); a
dependency counts as declared by <depend>, <exec_depend> or <build_export_depend>. The graph of
the declared etcc_* dependencies must have no cycle (colcon refuses one).
"""
import ast
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RUN_DEPENDS = ("depend", "exec_depend", "build_export_depend")

#: (package, imported package) -> the folder whose imports are pending: training (which imports
#: the simulator) moves out of etcc_agent into its own package above etcc_sim (issue 15);
#: declaring etcc_sim in etcc_agent today would be a cycle (etcc_sim depends on etcc_agent).
PENDING = {("etcc_agent", "etcc_sim"): "etcc_agent/training/"}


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
