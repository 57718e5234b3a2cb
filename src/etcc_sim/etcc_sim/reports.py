"""Where a benchmark's ``--out STEM`` goes: ``STEM.json`` and ``STEM.md`` (no rclpy, no torch).

``Path.with_suffix`` would take everything after a stem's last dot for a suffix, so
``--out runs/floor_0.085`` and ``--out runs/floor_0.07`` both wrote ``runs/floor_0.json`` (the
second overwrote the first). Only a trailing ``.json`` or ``.md`` is taken for the file type.
"""
from __future__ import annotations

from pathlib import Path

__all__ = ["report_paths"]


def report_paths(stem) -> tuple[Path, Path]:
    """``(STEM.json, STEM.md)`` for ``stem`` (a str or Path); ``foo.md`` or ``foo.json`` name
    the same pair as ``foo``, any other dot is part of the name."""
    p = Path(stem)
    if p.suffix in (".json", ".md"):
        p = p.with_suffix("")
    return p.with_name(p.name + ".json"), p.with_name(p.name + ".md")
