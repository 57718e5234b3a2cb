"""Lint and code shape (issue 15): ``ruff check src tests benchmarks`` finds nothing
(config: ruff.toml, ruff pinned in requirements.lock), no function longer than MAX_FUNCTION_LINES.
"""
import ast
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MAX_FUNCTION_LINES = 100

#: Files with longer functions, pending (issue 15): others are changing them now, each is split
#: in its own change (train(), evaluate's _main, the agent node's state machine, World._build ...).
#: Remove a file from here once it passes.
LONG_FUNCTIONS_PENDING: set[str] = set()      # none left


def long_functions(path: Path, limit: int = MAX_FUNCTION_LINES) -> list[str]:
    """``name:line (n lines)`` of every function or method in ``path`` over ``limit`` lines."""
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            n = node.end_lineno - node.lineno + 1
            if n > limit:
                out.append(f"{node.name}:{node.lineno} ({n} lines)")
    return out


def test_the_check_sees_a_long_function(tmp_path):
    f = tmp_path / "m.py"
    f.write_text("def short():\n    pass\n\n\ndef long():\n" + "    x = 1\n" * 100)
    assert long_functions(f) == ["long:5 (101 lines)"]


def test_no_function_over_100_lines():
    found = []
    for path in sorted((ROOT / "src").rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        if rel not in LONG_FUNCTIONS_PENDING:
            found += [f"{rel}: {f}" for f in long_functions(path)]
    assert not found, (f"functions over {MAX_FUNCTION_LINES} lines (split them into named parts):\n"
                       + "\n".join(found))


def test_ruff_finds_nothing():
    """ruff (from the venv, the pinned version) over src, tests and the benchmark scripts with the
    repository's config."""
    p = subprocess.run([sys.executable, "-m", "ruff", "check", "--no-cache", "src", "tests",
                        "benchmarks"],
                       cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert "No module named ruff" not in p.stderr, "ruff is not installed: ./etcc setup"
    assert p.returncode == 0, (f"ruff check src tests benchmarks:\n{p.stdout[-6000:]}"
                               f"{p.stderr[-2000:]}")


def test_ruff_sees_a_finding(tmp_path):
    """The same command fails on a file that breaks a rule (so the test above can fail)."""
    (tmp_path / "bad.py").write_text("import os\n")
    p = subprocess.run([sys.executable, "-m", "ruff", "check", "--no-cache", "--config",
                        str(ROOT / "ruff.toml"), str(tmp_path / "bad.py")],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 1 and "F401" in p.stdout, p.stdout + p.stderr
