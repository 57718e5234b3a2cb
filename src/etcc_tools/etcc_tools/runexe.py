"""`etcc run PACKAGE EXECUTABLE [args...]`: what `ros2 run` does, for installs without the ros2
CLI."""
from __future__ import annotations

import os
import sys

from etcc_tools.launcher import LaunchError, find_executable


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] in ("-h", "--help"):
        print("usage: etcc run PACKAGE EXECUTABLE [args...] [--ros-args ...]\n\n"
              "Run one executable of a built package, like `ros2 run` (the arguments after it "
              "are its own).")
        return 0
    if len(argv) < 2:
        print("etcc run: error: expected PACKAGE EXECUTABLE [args...] (etcc run -h)",
              file=sys.stderr)
        return 2
    try:
        exe = find_executable(argv[0], argv[1])
    except LaunchError as e:
        print(f"etcc run: error: {e}", file=sys.stderr)
        return 2
    os.execv(exe, [exe, *argv[2:]])
    return 0  # not reached
