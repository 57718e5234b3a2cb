"""K-nearest-neighbour grouping (paper Algorithm 1, lines 4-5: the group N_i).

Row ``i`` of the mask holds the ``K`` agents nearest to agent ``i`` (Euclidean distance in the
plane), excluding ``i`` itself. ``K`` is clipped to ``N - 1``. Ties in distance are broken by the
lower agent index (a stable sort), so the result is deterministic. Everything is vectorised over
any number of leading batch dimensions: the batched trainer calls this every step for B worlds.
"""
from __future__ import annotations

import numpy as np


def _check(pos, K: int) -> tuple[np.ndarray, int]:
    pos = np.asarray(pos, dtype=float)
    if pos.ndim < 2 or pos.shape[-1] != 2:
        raise ValueError(f"pos must have shape [..., N, 2], got {pos.shape}")
    if int(K) != K or K < 0:
        raise ValueError(f"K must be a non-negative integer, got {K!r}")
    return pos, min(int(K), max(pos.shape[-2] - 1, 0))


def _sq_dists(pos: np.ndarray) -> np.ndarray:
    """Squared pairwise distances ``[..., N, N]`` with ``+inf`` on the diagonal."""
    diff = pos[..., :, None, :] - pos[..., None, :, :]
    d2 = np.einsum("...k,...k->...", diff, diff)
    n = pos.shape[-2]
    d2[..., np.arange(n), np.arange(n)] = np.inf
    return d2


def knn_indices(pos, K: int) -> np.ndarray:
    """Indices of the K nearest other agents.

    Args:
        pos: agent positions ``[..., N, 2]``.
        K: number of neighbours; clipped to ``N - 1``.

    Returns:
        int array ``[..., N, K']`` with ``K' = min(K, N - 1)``; row ``i`` is sorted by distance,
        ties by index. Never contains ``i`` itself.
    """
    pos, k = _check(pos, K)
    d2 = _sq_dists(pos)
    return np.argsort(d2, axis=-1, kind="stable")[..., :k]


def knn_mask(pos, K: int) -> np.ndarray:
    """Boolean K-nearest mask: ``mask[..., i, j]`` is True iff j is among i's K nearest.

    Args:
        pos: agent positions ``[..., N, 2]``.
        K: number of neighbours; clipped to ``N - 1``.

    Returns:
        bool ``[..., N, N]``, diagonal False, exactly ``min(K, N-1)`` True per row. Not symmetric
        in general (use ``trigger.symmetrize``).
    """
    pos = np.asarray(pos, dtype=float)
    idx = knn_indices(pos, K)
    n = pos.shape[-2]
    mask = np.zeros(pos.shape[:-1] + (n,), dtype=bool)
    np.put_along_axis(mask, idx, True, axis=-1)
    return mask
