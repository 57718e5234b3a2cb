"""What the benchmark scripts share: writing a report as OUT.json and OUT.md.

Imported by the scripts beside it (benchmarks/ is on sys.path when one of them runs as a script,
and the tests put it there)."""
from __future__ import annotations

import json
from pathlib import Path


def write_report(out: Path, rep: dict, md: str) -> None:
    """``rep`` as ``OUT.json`` (indented, one trailing newline) and ``md`` as ``OUT.md``, the
    folder made first; prints where the markdown went."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.with_suffix(".json").write_text(json.dumps(rep, indent=1) + "\n")
    out.with_suffix(".md").write_text(md)
    print(f"wrote {out.with_suffix('.md')}")
