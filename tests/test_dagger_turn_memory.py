"""`benchmarks/dagger_turn_memory.py` (issue 10 pilot): the memory d and the latched teacher's
labels are what its docstring says, so the arm compared is the one described."""
import sys

import numpy as np
import pytest

from test_cli import ROOT

pytest.importorskip("torch")
sys.path.insert(0, str(ROOT / "benchmarks"))

import dagger_turn_memory as dtm  # noqa: E402


def test_d_is_the_direction_of_the_previous_turn_on_the_spot_else_zero():
    prev = np.array([[[0.0, 2.0, -1], [0.0, -1.0, 1], [0.3, 2.0, -1], [0.0, 0.2, -1]]])
    assert dtm.latch_state(prev).tolist() == [[1.0, -1.0, 0.0, 0.0]]


def test_the_latched_teacher_keeps_the_direction_only_while_it_turns_on_the_spot():
    lab = np.array([[[0.0, -2.0, -1], [0.0, -2.0, -1], [0.2, -2.0, -1], [0.0, 2.0, 1]]])
    d = np.array([[1.0, 0.0, 1.0, 1.0]])
    out = dtm.latched(lab, d)
    # flipped / no memory / drives / agrees already
    assert out[..., 1].tolist() == [[2.0, -2.0, -2.0, 2.0]]
    assert np.array_equal(out[..., [0, 2]], lab[..., [0, 2]])
    assert lab[0, 0, 1] == -2.0             # the labels passed in are not changed
