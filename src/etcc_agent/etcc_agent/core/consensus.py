"""Laplacian-averaging consensus on the force/torque estimates (paper Eqs. (consensus), (ETC)).

Each control period every agent resets ``c_i <- [f_i, tau_i]`` (Algorithm 1, line 9) and then runs
``rounds_for(scheme, dT, dt)`` consensus rounds over the links of that period:

    c_i <- c_i + k * sum_{j : A_ij} (c_j - c_i)        i.e.  c <- c - k L(A) c.

The gain ``k`` of the paper (task file key ``control.k``, ``ControlSpec.k``) is the argument
``gain`` here, so that ``k`` stays the control-step index (``k`` in Eq. (com), the agents' step).

Missing estimates (``missing=``). The paper's Eq. (ETC) says a non-received ``c_j`` counts as 0.
Read literally, every K-nearest neighbour j whose link is off adds ``k * (0 - c_i)``, which drags
``c_i`` towards 0 and destroys the average. We implement, by default, ``missing="skip"``: an off or
missing link contributes no term (the Laplacian of the active graph), which keeps the sum
``sum_i c_i`` and converges to the average on a connected undirected graph with ``0 < k < 2/N``.
``missing="zero"`` keeps the literal reading: ``c <- c - k L(A) c - k m * c`` where ``m_i`` counts
the neighbours j with ``nbr_ij`` True and ``A_ij`` False. See docs/method.md.

Arrays: ``c`` is ``[..., N, D]`` (D = 3 for ``[Fx, Fy, T]``), ``A`` and ``nbr`` are
``[..., N, N]``; leading dimensions broadcast. The diagonal of ``A`` is ignored.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from .trigger import check_scheme

MISSING = ("skip", "zero")
RATIO_TOL = 1e-9


def _floats(x) -> np.ndarray:
    x = np.asarray(x)
    return x if np.issubdtype(x.dtype, np.floating) else x.astype(float)


def _offdiag(A, dtype) -> np.ndarray:
    A = np.asarray(A).astype(dtype, copy=True)
    if A.ndim < 2 or A.shape[-1] != A.shape[-2]:
        raise ValueError(f"A must have shape [..., N, N], got {A.shape}")
    n = A.shape[-1]
    A[..., np.arange(n), np.arange(n)] = 0
    return A


def _check_gain(gain: float) -> float:
    if not np.isfinite(gain) or gain <= 0:
        raise ValueError(f"consensus gain k must be positive and finite, got {gain!r}")
    return float(gain)


def laplacian(A, dtype=float) -> np.ndarray:
    """Graph Laplacian ``L = D - A`` (paper Sec. III-B), ``[..., N, N]``; the diagonal of A ignored.

    ``D`` holds the row sums (the number of agents i receives from).
    """
    A = _offdiag(A, dtype)
    L = -A
    n = A.shape[-1]
    L[..., np.arange(n), np.arange(n)] = A.sum(-1)
    return L


def _missing_counts(A, nbr, dtype) -> np.ndarray:
    """``m_i`` = number of neighbours j with ``nbr_ij`` and not ``A_ij``, shape ``[..., N, 1]``."""
    if nbr is None:
        raise ValueError('missing="zero" needs nbr (the K-nearest mask)')
    off = np.asarray(nbr, dtype=bool) & ~(np.asarray(A) != 0)
    n = off.shape[-1]
    off[..., np.arange(n), np.arange(n)] = False
    return off.sum(-1, keepdims=True).astype(dtype)


def step_matrix(c, A, gain: float, nbr=None, missing: str = "skip") -> np.ndarray:
    """One consensus round for all agents: ``c - k L(A) c`` (``skip``), minus ``k m c`` (``zero``).

    Args:
        c: estimates ``[..., N, D]``.
        A: active links ``[..., N, N]`` (bool or 0/1), ``A[i, j]``: i receives from j.
        gain: the consensus gain ``k`` (positive).
        nbr: K-nearest mask ``[..., N, N]``; needed only for ``missing="zero"``.
        missing: ``"skip"`` (default) or ``"zero"``, see the module docstring.

    Returns:
        New estimates ``[..., N, D]`` (same float dtype as ``c``).
    """
    if missing not in MISSING:
        raise ValueError(f"missing must be one of {MISSING}, got {missing!r}")
    c = _floats(c)
    gain = _check_gain(gain)
    out = c - gain * (laplacian(A, c.dtype) @ c)
    if missing == "zero":
        out = out - gain * _missing_counts(A, nbr, c.dtype) * c
    return out


def step_agent(c_i, received: Sequence, gain: float, n_missing: int = 0) -> np.ndarray:
    """One consensus round as agent i computes it from the estimates it actually received.

    ``c_i + k * sum_j (c_j - c_i)`` over ``received``; with the literal reading of Eq. (ETC)
    (``missing="zero"``) pass ``n_missing`` = the number of K-nearest neighbours not heard from,
    each adding ``k * (0 - c_i)``.

    Args:
        c_i: own estimate ``[D]``.
        received: list (possibly empty) of ``c_j`` arrays ``[D]``, or an array ``[M, D]``.
        gain: the consensus gain ``k`` (positive).
        n_missing: non-negative int; 0 for the default ``missing="skip"``.
    """
    c_i = _floats(c_i)
    gain = _check_gain(gain)
    if int(n_missing) != n_missing or n_missing < 0:
        raise ValueError(f"n_missing must be a non-negative integer, got {n_missing!r}")
    rec = np.asarray(received, dtype=c_i.dtype).reshape(-1, c_i.shape[-1])
    return c_i + gain * (rec - c_i).sum(0) - gain * n_missing * c_i


def period_ratio(dT: float, dt: float) -> int:
    """``dT / dt`` as an int; ValueError unless both are positive and the ratio is an integer
    within ``1e-9``."""
    if not (dT > 0 and dt > 0 and np.isfinite(dT) and np.isfinite(dt)):
        raise ValueError(f"periods must be positive and finite, got dT={dT!r}, dt={dt!r}")
    ratio = dT / dt
    r = int(round(ratio))
    if r < 1 or abs(ratio - r) > RATIO_TOL:
        raise ValueError(f"control period dT={dT} is not an integer multiple of consensus "
                         f"period dt={dt} (dT/dt={ratio!r})")
    return r


def rounds_for(scheme: str, dT: float, dt: float) -> int:
    """Consensus rounds per control period: ``dT/dt`` for ours/full/random, 1 for etc, 0 for nocom.

    The ratio is validated for every scheme so that a bad task file fails the same way everywhere.
    """
    check_scheme(scheme)
    r = period_ratio(dT, dt)
    return {"nocom": 0, "etc": 1}.get(scheme, r)


def run(c0, A, gain: float, rounds: int, nbr=None, missing: str = "skip") -> np.ndarray:
    """``rounds`` consensus rounds on a fixed link matrix; returns ``[..., N, D]`` (a new array)."""
    if int(rounds) != rounds or rounds < 0:
        raise ValueError(f"rounds must be a non-negative integer, got {rounds!r}")
    c = _floats(c0).copy()
    for _ in range(int(rounds)):
        c = step_matrix(c, A, gain, nbr=nbr, missing=missing)
    return c


def estimate(f, tau, A, gain: float, rounds: int, nbr=None, missing: str = "skip") -> np.ndarray:
    """Reset ``c_i <- [f_i, tau_i]`` (not divided by N, Algorithm 1 line 9), then ``run``.

    Args:
        f: measured contact forces ``[..., N, 2]``.
        tau: measured torques ``[..., N]``.
        A: active links this period ``[..., N, N]``.

    Returns:
        ``c`` ``[..., N, 3]`` = ``[Fx, Fy, T] / N`` estimates.
    """
    f = _floats(f)
    tau = np.asarray(tau, dtype=f.dtype)
    if f.shape[-1] != 2 or tau.shape != f.shape[:-1]:
        raise ValueError(f"f must be [..., N, 2] and tau [..., N]; got {f.shape} and {tau.shape}")
    return run(np.concatenate([f, tau[..., None]], -1), A, gain, rounds, nbr=nbr, missing=missing)
