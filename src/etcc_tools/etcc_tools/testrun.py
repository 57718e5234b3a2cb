"""`etcc test [pytest args]`: the project's test suite with ROS isolation set.

Each run gets its own ROS_DOMAIN_ID (from the pid) and localhost-only discovery, so parallel runs on
one machine do not see each other. ETCC_REQUIRE_ROS=1 makes a test that needs the workspace fail
rather than skip: here the workspace is built, so a skip would hide a broken build.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

HELP = """usage: etcc test [PYTEST ARGS ...]

Run etcc's test suite (what .ci/run runs) with ROS isolation: its own ROS_DOMAIN_ID and
localhost-only discovery, MPLBACKEND=Agg, and ETCC_REQUIRE_ROS=1 (a test that needs the built
workspace fails instead of skipping). `./etcc test` sets the workspace up first.

Every argument passes through to pytest, e.g.
  ./etcc test tests/test_cli.py -q -x      one file, quiet, stop at the first failure
  ./etcc test -k analyze                   the tests whose names match
  ./etcc test -m "not ros"                 skip the tests that start ROS processes
  ./etcc test --pytest-help                pytest's own (long) help
No test collected is a failure (exit status 1)."""


def isolate_ros(env=os.environ) -> None:
    """Give this process tree its own ROS_DOMAIN_ID (10..99, from the pid) and localhost-only
    discovery, unless the caller set them. Used by `etcc test` and by tests/conftest.py, so a
    plain `pytest` gets the same isolation."""
    env.setdefault("ROS_DOMAIN_ID", str(10 + os.getpid() % 90))
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")


def main(argv=None) -> int:
    args = list(argv or [])
    if args and args[0] in ("-h", "--help"):
        print(HELP)
        return 0
    args = ["--help" if a == "--pytest-help" else a for a in args]
    import pytest

    root = Path(os.environ.get("ETCC_ROOT", Path.cwd()))
    isolate_ros()
    os.environ["ETCC_REQUIRE_ROS"] = "1"
    os.environ.setdefault("MPLBACKEND", "Agg")
    rc = pytest.main(["-c", str(root / "pytest.ini"), "--rootdir", str(root), *args])
    if rc == pytest.ExitCode.NO_TESTS_COLLECTED:
        print("etcc test: no test was collected - that is a failure", file=sys.stderr)
        return 1
    return int(rc)
