"""Evaluation metrics of the paper (Eqs. (control), (com), transport time P, appendix R_c).

Per-trial functions return one value per trial (leading dims kept); ``summarize`` averages
over the M trials (the 1/M sum in Eqs. (control) and (com)). Choices the paper leaves open are
documented in docs/method.md.
"""
from __future__ import annotations

from collections import deque
from typing import Mapping, Sequence

import numpy as np

from .consensus import laplacian, period_ratio
from .observation import yaw_error

#: Named component selectors for ``final_error`` over ``e = [e_x, e_y, e_yaw]``.
COMPONENTS = {"all": [0, 1, 2], "position": [0, 1], "yaw": [2]}


def final_error(e_T, components="all", symmetry: int = 1) -> np.ndarray:
    """``||e_m(T)||_2`` over the selected components (Eq. (control) before the trial mean).

    Args:
        e_T: final error vectors ``[..., 3]``.
        components: ``"all"``, ``"position"``, ``"yaw"`` or a sequence of column indices. The
            rotation task passes ``"yaw"`` (the yaw error is wrapped before the norm).
        symmetry: the task's ``goal.yaw_symmetry``: the yaw column is reduced by
            ``observation.yaw_error(e, 0, symmetry)`` first (2: to the nearer end of the axis).
            An error that already went through it is unchanged.
    Returns:
        ``[...]``.
    """
    e = np.array(e_T, dtype=float)
    if isinstance(components, str):
        if components not in COMPONENTS:
            raise ValueError(f"components must be one of {tuple(COMPONENTS)} or indices, "
                             f"got {components!r}")
        components = COMPONENTS[components]
    if e.shape[-1] == 3:
        e[..., 2] = yaw_error(e[..., 2], 0.0, symmetry)
    return np.linalg.norm(e[..., list(components)], axis=-1)


def _gammas(gammas) -> np.ndarray:
    g = np.asarray(gammas)
    if g.ndim < 3 or g.shape[-1] != g.shape[-2]:
        raise ValueError(f"gammas must have shape [..., T, N, N], got {g.shape}")
    n = g.shape[-1]
    return (g != 0) & ~np.eye(n, dtype=bool)


def comm_cost_of_links(links, dT: float, dt: float) -> np.ndarray:
    """Paper Eq. (com) from ``links = sum_k sum_ij gamma_ij(k)`` (active directed links summed
    over the trial's steps, diagonal excluded): ``links * dT/dt``.

    The one place the factor is applied; for a loop that counts links step by step (train.py).
    ``links [...] -> [...]``.
    """
    return np.asarray(links) * period_ratio(dT, dt)


def comm_cost(gammas, dT: float, dt: float) -> np.ndarray:
    """Paper Eq. (com) for one trial: ``sum_k sum_ij gamma_ij(k) * dT/dt``.

    Assumes every active directed link sends one message per consensus round at dT/dt rounds,
    whatever the scheme. ``gammas [..., T, N, N] -> [...]``. The diagonal is never counted.
    """
    return comm_cost_of_links(_gammas(gammas).sum((-3, -2, -1)), dT, dt)


def messages(gammas, rounds) -> np.ndarray:
    """Messages actually sent: ``sum_k rounds(k) * sum_ij gamma_ij(k)``.

    ``rounds`` is an int (``consensus.rounds_for``) or an array ``[..., T]``; this differs from
    ``comm_cost`` for ``etc`` (1 round) and ``nocom``.
    """
    per_step = _gammas(gammas).sum((-2, -1))
    return (per_step * np.asarray(rounds)).sum(-1)


def transport_time(yaw_err, dT: float, tol_deg: float = 10.0, t0: float | None = None,
                   symmetry: int = 1):
    """Time after which ``|yaw error|`` stays within ``tol_deg`` until the end of the trial.

    Args:
        yaw_err: yaw errors in radians ``[..., T]`` (wrapped here); sample k is at time
            ``t0 + k * dT``, ``t0`` defaulting to ``dT`` (the state after control step 1,
            matching the paper's sums over k = 1..T).
        dT: control period (s).
        tol_deg: tolerance in degrees (inclusive).
        symmetry: the task's ``goal.yaw_symmetry``; the errors are reduced by
            ``observation.yaw_error(yaw_err, 0, symmetry)`` first (idempotent).

    Returns:
        ``[...]`` float seconds; NaN where the last sample is outside the tolerance.
    """
    err = np.abs(yaw_error(np.asarray(yaw_err, dtype=float), 0.0, symmetry))
    err = np.asarray(err)
    if err.ndim < 1 or err.shape[-1] == 0:
        raise ValueError(f"yaw_err must be [..., T] with T >= 1, got {err.shape}")
    return settle_time(err <= np.deg2rad(tol_deg), dT, t0)


def settle_time(inside, dT: float, t0: float | None = None):
    """P: the time after which a criterion holds at every later sample of the trial.

    Args:
        inside: bool ``[..., T]``, the criterion at sample k (time ``t0 + k * dT``; ``t0``
            defaults to ``dT``, the state after control step 1). Rotation passes
            ``|yaw error| <= 10 deg`` (``transport_time``), transport the task's success check.
        dT: control period (s).

    Returns:
        ``[...]`` float seconds: the time of the first sample of the trailing run of True
        samples; NaN where the last sample is False.
    """
    inside = np.asarray(inside, dtype=bool)
    if inside.ndim < 1 or inside.shape[-1] == 0:
        raise ValueError(f"inside must be [..., T] with T >= 1, got {inside.shape}")
    tail = np.cumprod(inside[..., ::-1], axis=-1).sum(-1)      # trailing samples inside
    first = inside.shape[-1] - tail
    t = (dT if t0 is None else t0) + first * dT
    out = np.where(tail > 0, t, np.nan)
    return float(out) if out.ndim == 0 else out


def success(pos_err_T, radius: float = 0.1) -> np.ndarray:
    """True where the final position error ``[..., 2]`` is within ``radius`` metres (inclusive)."""
    p = np.asarray(pos_err_T, dtype=float)
    if p.shape[-1:] != (2,):
        raise ValueError(f"pos_err_T must be the position error [..., 2], got {p.shape}")
    return np.linalg.norm(p, axis=-1) <= radius


def _square(A) -> np.ndarray:
    A = np.asarray(A)
    if A.ndim < 2 or A.shape[-1] != A.shape[-2] or A.shape[-1] == 0:
        raise ValueError(f"A must have shape [..., N, N] with N >= 1, got {A.shape}")
    return A


def _bfs_connected(adj: np.ndarray) -> bool:
    n = adj.shape[0]
    seen = np.zeros(n, dtype=bool)
    seen[0] = True
    queue = deque([0])
    while queue:
        i = queue.popleft()
        for j in np.flatnonzero(adj[i] & ~seen):
            seen[j] = True
            queue.append(j)
    return bool(seen.all())


def is_connected(A):
    """Breadth-first search connectivity of the graph ``A [..., N, N]``, links taken undirected
    (``A | A.T``, weak connectivity). Returns bool (or bool ``[...]`` for a batch)."""
    A = _square(A) != 0
    und = A | np.swapaxes(A, -1, -2)
    flat = und.reshape((-1,) + und.shape[-2:])
    out = np.array([_bfs_connected(a) for a in flat]).reshape(und.shape[:-2])
    return bool(out) if out.ndim == 0 else out


def laplacian_rank_connected(A):
    """Paper Eq. (rank): ``rank(L) == N - 1`` by ``numpy.linalg.matrix_rank``; bool or ``[...]``.

    Agrees with ``is_connected`` on undirected graphs (the symmetrised links)."""
    A = _square(A)
    out = np.linalg.matrix_rank(laplacian(A != 0)) == A.shape[-1] - 1
    return bool(out) if np.ndim(out) == 0 else out


def connectivity_ratio(A_seq):
    """Appendix metric ``R_c = (1/N) sum_i sum_k beta(k) / sum_k b_i(k)`` for one trial.

    ``beta(k)`` = 1 iff rank(L(A_k)) = N - 1; ``b_i(k)`` = 1 iff agent i has at least one active
    link (sending or receiving) at step k. An agent with ``sum_k b_i(k) = 0`` contributes 0 (it
    never communicated, so the ratio is undefined; 0 makes Nocom score 0 as in the paper's table).
    ``A_seq [..., T, N, N] -> float [...]``.
    """
    A = _square(A_seq) != 0
    if A.ndim < 3:
        raise ValueError(f"A_seq must have shape [..., T, N, N], got {A.shape}")
    beta = np.asarray(laplacian_rank_connected(A)).sum(-1)                   # [...]
    b = (A.any(-1) | A.any(-2)).sum(-2)                                        # [..., N]
    ratio = np.divide(beta[..., None], b, out=np.zeros(b.shape, float), where=b > 0)
    out = ratio.mean(-1)
    return float(out) if out.ndim == 0 else out


def _columns(trials) -> dict[str, np.ndarray]:
    if isinstance(trials, Mapping):
        return {k: np.asarray(v, dtype=float).ravel() for k, v in trials.items()}
    trials = list(trials)
    keys = list(trials[0]) if trials else []
    for t in trials:
        if list(t) != keys:
            raise ValueError(f"every trial must report the same metrics; {list(t)} vs {keys}")
    return {k: np.array([t[k] for t in trials], dtype=float) for k in keys}


def summarize(trials: Mapping[str, Sequence] | Sequence[Mapping[str, float]]) -> dict:
    """Aggregate M trials into ``{metric: {"mean", "std", "n", "n_total"}}``.

    Args:
        trials: either ``{metric: values[M]}`` or a list of M ``{metric: value}`` dicts. Values may
            be bool (``success`` -> its mean is the success rate) or NaN (e.g. ``transport_time``
            of a trial that never settled): NaNs are left out; ``n`` counts the finite values.
    Returns:
        ``mean`` and sample ``std`` (ddof=1; 0 when n = 1; NaN when n = 0) over finite values.
    """
    out = {}
    for name, v in _columns(trials).items():
        fin = v[np.isfinite(v)]
        n = fin.size
        out[name] = {"mean": float(fin.mean()) if n else float("nan"),
                     "std": float(fin.std(ddof=1)) if n > 1 else (0.0 if n else float("nan")),
                     "n": int(n), "n_total": int(v.size)}
    return out
