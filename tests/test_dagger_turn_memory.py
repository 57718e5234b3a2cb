"""`benchmarks/dagger_turn_memory.py` (issue 10 pilot) uses the core's memory and labels
(observation.turn_latch, teacher.hold_turn; their values: tests/test_turn_latch.py), so the pilot's
arm is the ``ego_trig_latch`` layout that training and the agent node run."""
import sys

import numpy as np
import pytest

from test_cli import ROOT

pytest.importorskip("torch")
sys.path.insert(0, str(ROOT / "benchmarks"))

import dagger_turn_memory as dtm  # noqa: E402

from etcc_agent.core.observation import turn_latch  # noqa: E402
from etcc_agent.core.teacher import hold_turn  # noqa: E402


def test_the_pilot_memory_is_the_cores():
    assert dtm.latch_state is turn_latch and dtm.latched is hold_turn
    prev = np.array([[[0.0, 2.0, -1], [0.3, 2.0, -1]]])
    assert dtm.latch_state(prev).tolist() == [[1.0, 0.0]]
