"""`etcc test [pytest args]`: the project's test suite with ROS isolation set.

Each run gets its own ROS_DOMAIN_ID (from the pid) and localhost-only discovery, so parallel runs on
one machine do not see each other. ETCC_REQUIRE_ROS=1 makes a test that needs the workspace fail
rather than skip: here the workspace is built, so a skip would hide a broken build.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path


def main(argv=None) -> int:
    import pytest

    root = Path(os.environ.get("ETCC_ROOT", Path.cwd()))
    os.environ.setdefault("ROS_DOMAIN_ID", str(10 + os.getpid() % 100))
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    os.environ["ETCC_REQUIRE_ROS"] = "1"
    os.environ.setdefault("MPLBACKEND", "Agg")
    args = list(argv or [])
    rc = pytest.main(["-c", str(root / "pytest.ini"), "--rootdir", str(root), *args])
    if rc == pytest.ExitCode.NO_TESTS_COLLECTED:
        print("etcc test: no test was collected - that is a failure", file=sys.stderr)
        return 1
    return int(rc)
