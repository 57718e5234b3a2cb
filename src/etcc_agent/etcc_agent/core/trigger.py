"""Event-triggered communication: who sends estimates to whom this control period.

``gamma[..., i, j]`` is True when agent i receives from agent j (docs/design.md). The paper's
trigger law, Eq. (comdec): ``gamma_ij = 1  <=>  alpha_i >= 0 and j in N_i``; then Eq. (update)
makes the topology undirected: ``gamma_ij <- 1 if gamma_ji = 1``, i.e. ``gamma | gamma.T``.

Schemes (``SCHEMES``):

* ``ours``   -- trigger law, symmetrised (consensus then runs dT/dt rounds, see consensus.py);
* ``full``   -- every K-nearest link, symmetrised;
* ``nocom``  -- no link;
* ``etc``    -- the same links as ``ours`` (the trigger law); it differs from ``ours`` only in the
  number of consensus rounds (one exchange per control period, ``consensus.rounds_for``);
* ``random`` -- every K-nearest link, symmetrised, then each *undirected* link dropped with
  probability 0.5 independently (the result stays symmetric).

All functions are vectorised over leading batch dimensions.
"""
from __future__ import annotations

import numpy as np

SCHEMES = ("ours", "full", "nocom", "etc", "random")

#: Probability with which the ``random`` scheme skips each undirected link (paper Sec. IV-B.5).
RANDOM_SKIP_P = 0.5


def check_scheme(scheme: str) -> str:
    """Return ``scheme`` if it is one of ``SCHEMES``, else raise ValueError."""
    if scheme not in SCHEMES:
        raise ValueError(f"unknown communication scheme {scheme!r}; expected one of {SCHEMES}")
    return scheme


def _no_diag(gamma: np.ndarray) -> np.ndarray:
    n = gamma.shape[-1]
    gamma[..., np.arange(n), np.arange(n)] = False
    return gamma


def _check_nbr(nbr) -> np.ndarray:
    nbr = np.asarray(nbr, dtype=bool)
    if nbr.ndim < 2 or nbr.shape[-1] != nbr.shape[-2]:
        raise ValueError(f"nbr must have shape [..., N, N], got {nbr.shape}")
    return nbr


def decide(alpha, nbr) -> np.ndarray:
    """Trigger law, paper Eq. (comdec): ``gamma_ij = (alpha_i >= 0) and nbr_ij``.

    Args:
        alpha: communication inputs ``[..., N]`` (policy output in [-1, 1]). NaN never triggers.
        nbr: K-nearest mask ``[..., N, N]`` (``grouping.knn_mask``).

    Returns:
        bool ``[..., N, N]`` (directed; diagonal False).
    """
    nbr = _check_nbr(nbr)
    alpha = np.asarray(alpha, dtype=float)
    if alpha.shape[-1:] != nbr.shape[-1:]:
        raise ValueError(f"alpha [..., N] and nbr [..., N, N] disagree: {alpha.shape} vs "
                         f"{nbr.shape}")
    return _no_diag((alpha[..., :, None] >= 0.0) & nbr)


def symmetrize(gamma) -> np.ndarray:
    """Paper Eq. (update): ``gamma_ij <- 1 if gamma_ji = 1``; returns ``gamma | gamma^T``."""
    gamma = _check_nbr(gamma)
    return gamma | np.swapaxes(gamma, -1, -2)


def _random_links(nbr: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    sym = symmetrize(nbr)
    keep = rng.random(sym.shape) >= RANDOM_SKIP_P
    keep = np.triu(keep, 1)                       # one coin per undirected pair (i < j)
    keep = keep | np.swapaxes(keep, -1, -2)
    return sym & keep


def links(scheme: str, alpha, nbr, rng: np.random.Generator | None = None) -> np.ndarray:
    """The symmetric links that carry estimates this control period.

    Args:
        scheme: one of ``SCHEMES``.
        alpha: communication inputs ``[..., N]``; used by ``ours`` and ``etc``, may be None else.
        nbr: K-nearest mask ``[..., N, N]``.
        rng: ``numpy.random.Generator``; required by ``random``.

    Returns:
        bool ``[..., N, N]``, symmetric, diagonal False.
    """
    check_scheme(scheme)
    nbr = _no_diag(_check_nbr(nbr).copy())
    if scheme in ("ours", "etc"):
        if alpha is None:
            raise ValueError(f"scheme {scheme!r} needs alpha")
        return symmetrize(decide(alpha, nbr))
    if scheme == "full":
        return symmetrize(nbr)
    if scheme == "nocom":
        return np.zeros_like(nbr)
    if not isinstance(rng, np.random.Generator):
        raise ValueError("scheme 'random' needs rng=numpy.random.Generator")
    return _random_links(nbr, rng)
