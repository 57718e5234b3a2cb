"""Reward of agent i, paper Eqs. (reward), (penalty):

    r_i = -||e||_2 - lambda1 * sum_j gamma_ij - lambda2 * [ ||x_i - x||_2 > delta ].

The first term (``error_term``) is shared by all agents and is what the training curves report
(paper Figs. reward1sim1/reward1sim2). The link charge is the paper's: ``gamma`` is the period's
link matrix after Eq. (update) (symmetrised, what agent i actually exchanges) and the sum runs
over ``j in N_i``, agent i's own K nearest (``nbr``), as Eq. (reward) is written. So agent i pays
``lambda1`` for each of its K neighbours it exchanges with -- when it asked (``alpha_i >= 0``: all
K), or when a neighbour of its own asked it -- but not for a link that an agent outside ``N_i``
opened to it by symmetrisation (``i in N_j``, ``j not in N_i``): i did not choose that link and
cannot refuse it. docs/method.md, "Reward: which gamma is charged". ``nbr=None`` charges the whole
row (the code's charge before issue 11; kept for comparison only).
"""
from __future__ import annotations

import numpy as np


def error_term(e) -> np.ndarray:
    """``-||e||_2`` over the last axis: ``[..., 3] -> [...]``."""
    return -np.linalg.norm(np.asarray(e, dtype=float), axis=-1)


def comm_term(gamma, lambda1: float, nbr=None) -> np.ndarray:
    """``-lambda1 * sum_j gamma_ij`` (restricted to ``nbr`` if given):
    ``[..., N, N] -> [..., N]``."""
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
            nbr) -> np.ndarray:
    """Per-agent reward ``[..., N]``, Eq. (reward).

    Args:
        e: error vector ``[..., 3]`` (``observation.error`` / ``Task.error``).
        gamma: the period's links ``[..., N, N]`` (symmetrised, Eq. (update)).
        agent_pos: ``[..., N, 2]``; payload_pos: ``[..., 2]``.
        lambda1, lambda2, delta: paper hyperparameters (non-negative).
        nbr: the K-nearest mask ``[..., N, N]`` (``grouping.knn_mask``): the charge sums
            ``gamma_ij`` over ``j in N_i`` (required; ``None`` explicitly charges the whole row,
            not the paper's reward).
    """
    for name, v in (("lambda1", lambda1), ("lambda2", lambda2), ("delta", delta)):
        if not np.isfinite(v) or v < 0:
            raise ValueError(f"{name} must be finite and non-negative, got {v!r}")
    r = error_term(e)[..., None] + comm_term(gamma, lambda1, nbr)
    return r + distance_penalty(agent_pos, payload_pos, lambda2, delta)
