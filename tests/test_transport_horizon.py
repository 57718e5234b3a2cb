"""`benchmarks/transport_horizon.py` (issue 10): its success at 15 s is `etcc evaluate`'s success.

The script re-runs each policy past the paper's horizon and reads the error at several times; the
reading at 15 s must be the success that `evaluate.run_trials` reports for the same worlds, or the
later horizons would be measured off by a step.
"""
import sys

import numpy as np
import pytest

from test_cli import ROOT

pytest.importorskip("pymunk")
sys.path.insert(0, str(ROOT / "benchmarks"))

import transport_horizon as th  # noqa: E402
from transport_overlap import policy_act  # noqa: E402

from etcc_agent.core.policy import load_policy  # noqa: E402
from etcc_agent.core.task import load_task  # noqa: E402
from etcc_training.evaluate import run_trials  # noqa: E402
from etcc_training.train import world_seed  # noqa: E402


def test_error_at_the_papers_horizon_is_evaluates_success():
    task = load_task("transport").with_randomization(False)
    pol = load_policy(ROOT / "policies" / "transport_ours")
    seed0 = world_seed(99, 1000)
    seeds = [seed0 + i for i in range(6)]
    e = th.errors_at(task, seeds, "ours",
                     policy_act(pol),
                     (5, 15))
    res, _ = run_trials(task, pol, "ours", 2, 6, seed_base=seed0)
    assert e.shape == (2, 6)
    np.testing.assert_array_equal(e[1] <= task.success.position_tol, res["success"] > 0.5)
    assert not np.allclose(e[0], e[1])           # 5 s is read at another step than 15 s
