"""`etcc demo`: the main job. PLACEHOLDER until the simulator and agent nodes exist (issue 5)."""
from __future__ import annotations


def main(argv=None) -> int:
    print("etcc demo: PLACEHOLDER - the simulator and agent nodes do not exist yet, so there is "
          "nothing to run. The workspace is set up; `./etcc test` runs the tests.")
    return 0
