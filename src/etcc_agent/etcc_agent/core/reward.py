"""Reward of agent i, paper Eqs. (reward), (penalty):

    r_i = -||e||_2 - lambda1 * sum_j gamma_ij - lambda2 * [ ||x_i - x||_2 > delta ].

The first term (``error_term``) is shared by all agents and is what the training curves report
(paper Figs. reward1sim1/reward1sim2). ``gamma`` is the link matrix whose rows are charged; the
trainer passes the symmetrised links of the period (what agent i actually receives). Passing
``nbr`` restricts the sum to ``j in N_i`` as Eq. (reward) is written.
"""
from __future__ import annotations

import numpy as np


def error_term(e) -> np.ndarray:
    """``-||e||_2`` over the last axis: ``[..., 3] -> [...]``."""
    return -np.linalg.norm(np.asarray(e, dtype=float), axis=-1)


def comm_term(gamma, lambda1: float, nbr=None) -> np.ndarray:
    """``-lambda1 * sum_j gamma_ij`` (restricted to ``nbr`` if given): ``[..., N, N] -> [..., N]``."""
    g = np.asarray(gamma, dtype=bool)
    if nbr is not None:
        g = g & np.asarray(nbr, dtype=bool)
    n = g.shape[-1]
    g = g & ~np.eye(n, dtype=bool)
    return -float(lambda1) * g.sum(-1)


def distance_penalty(agent_pos, payload_pos, lambda2: float, delta: float) -> np.ndarray:
    """``-lambda2 * [||x_i - x|| > delta]``: agent_pos ``[..., N, 2]``, payload_pos ``[..., 2]``."""
    d = np.linalg.norm(np.asarray(agent_pos, float) - np.asarray(payload_pos, float)[..., None, :],
                       axis=-1)
    return -float(lambda2) * (d > delta)


def compute(e, gamma, agent_pos, payload_pos, lambda1: float, lambda2: float, delta: float,
            nbr=None) -> np.ndarray:
    """Per-agent reward ``[..., N]``.

    Args:
        e: error vector ``[..., 3]`` (``observation.error``).
        gamma: links ``[..., N, N]``.
        agent_pos: ``[..., N, 2]``; payload_pos: ``[..., 2]``.
        lambda1, lambda2, delta: paper hyperparameters (non-negative).
        nbr: optional K-nearest mask restricting the communication sum.
    """
    for name, v in (("lambda1", lambda1), ("lambda2", lambda2), ("delta", delta)):
        if not np.isfinite(v) or v < 0:
            raise ValueError(f"{name} must be finite and non-negative, got {v!r}")
    r = error_term(e)[..., None] + comm_term(gamma, lambda1, nbr)
    return r + distance_penalty(agent_pos, payload_pos, lambda2, delta)
