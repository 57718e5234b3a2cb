"""Trained-policy inference without torch: ``policies/<task>_<scheme>/{actor.npz, manifest.yaml}``.

``actor.npz`` holds the actor MLP as float32 arrays ``W0, b0, ..., W{L}, b{L}`` (``W`` is
``[out, in]`` as in torch's ``nn.Linear``); hidden layers are ReLU, the output tanh. The manifest
(YAML) says how to use them:

```
format: etcc-policy-1
task: rotation            scheme: ours
n_agents_trained: 5       K_trained: 2
observation: {layout: [e_x, ..., c_T], mean: [12 floats], std: [12 floats], clip: 10.0}
                          # layout: observation.OBS_LAYOUT ("world") or EGO_LAYOUT ("ego")
action: {layout: [u_v, u_w, alpha], scale: [v_max, w_max, 1.0]}
network: {hidden: [64, 64, 64, 64], activation: relu, output_activation: tanh}
training: {...}   evaluation: {...}     # provenance, not needed for inference
```

``Policy.act(obs[..., 12], goal_pos, goal_yaw, latch=None) -> [..., 3]``: ``obs`` is always the
world-frame observation (``OBS_LAYOUT``, what the env and the agent node build); a policy whose
manifest names the ``ego`` layout re-expresses it first with ``observation.policy_input`` (which
needs the goal). A layout with memory (``observation.MEMORY_LAYOUTS``: ``ego_trig_latch``, one
more input than the 12) also needs ``latch``, ``observation.turn_latch`` of each agent's previous
executed command; the caller keeps that memory (``Policy.memory``) and the policy stays a pure
function. Then ``x = clip((input - mean) / std, -clip, clip)``, the MLP,
``tanh``, times ``scale``. ``load_policy`` raises ``PolicyError`` (a ``ValueError``) naming the file
and the problem for: a missing or unreadable file, a truncated/corrupt npz, a missing array, array
shapes that disagree with the manifest, an observation layout that is none of
``observation.LAYOUTS``, a ``network`` other than the one ``act`` runs (``activation`` not relu,
``output_activation`` not tanh, ``type`` not mlp, ``inputs`` not the layout's length,
``outputs`` not 3, an unknown key), and non-finite weights or normalisation.
"""
from __future__ import annotations

import os
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .observation import LAYOUTS, MEMORY_LAYOUTS, OBS_DIM, layout_name, policy_input

__all__ = ["Policy", "PolicyError", "load_policy", "save_policy", "ACTION_LAYOUT", "FORMAT"]

FORMAT = "etcc-policy-1"
ACTION_LAYOUT = ("u_v", "u_w", "alpha")


class PolicyError(ValueError):
    """A policy directory cannot be used; the message names the file and the mismatch."""


@dataclass(frozen=True)
class Policy:
    """A loaded actor. ``weights`` is ``[(W [out, in], b [out]), ...]`` float32."""
    weights: tuple
    obs_mean: np.ndarray
    obs_std: np.ndarray
    obs_clip: float
    action_scale: np.ndarray
    manifest: dict
    path: str
    layout: str = "world"   # the manifest's observation layout: world | ego (observation.LAYOUTS)

    @property
    def task(self) -> str:
        return str(self.manifest.get("task"))

    @property
    def scheme(self) -> str:
        return str(self.manifest.get("scheme"))

    @property
    def memory(self) -> bool:
        """True when ``act`` needs ``latch=`` (the layout has the ``turn_latch`` input)."""
        return self.layout in MEMORY_LAYOUTS

    def act(self, obs, goal_pos=None, goal_yaw=None, latch=None) -> np.ndarray:
        """``obs [..., 12]`` (world ``OBS_LAYOUT``) -> ``[..., 3]`` = ``(u_v, u_w, alpha)`` scaled
        to the task's limits (alpha in [-1, 1]). The goal (``goal_pos [..., 2]``, ``goal_yaw
        [...]`` without the agent axis) is needed by ``ego`` policies only; ``latch [...]``
        (``observation.turn_latch`` of the previous executed commands, 0 at the start) by a
        ``memory`` policy only, and ignored otherwise. Computed in float32."""
        x = np.asarray(obs, dtype=np.float32)
        if x.shape[-1:] != (OBS_DIM,):
            raise ValueError(f"obs must have last dimension {OBS_DIM}, got shape {x.shape}")
        x = policy_input(x, goal_pos, goal_yaw, self.layout,
                         latch=latch if self.memory else None)
        x = np.clip((x - self.obs_mean) / self.obs_std, -self.obs_clip, self.obs_clip)
        last = len(self.weights) - 1
        for i, (W, b) in enumerate(self.weights):
            x = x @ W.T + b
            x = np.maximum(x, np.float32(0)) if i < last else np.tanh(x)
        return (x * self.action_scale).astype(np.float32)


def _fail(path, msg):
    raise PolicyError(f"{path}: {msg}")


def _vec(man_path, man, key, sub, n):
    try:
        v = np.asarray(man[key][sub], dtype=np.float32)
    except (KeyError, TypeError, ValueError):
        _fail(man_path, f"{key}.{sub}: missing or not a list of numbers")
    if v.shape != (n,):
        _fail(man_path, f"{key}.{sub}: expected {n} numbers, got shape {v.shape}")
    if not np.all(np.isfinite(v)):
        _fail(man_path, f"{key}.{sub}: non-finite value(s) {v.tolist()}")
    return v


#: what ``Policy.act`` computes; a manifest may name these (older ones leave them out)
NETWORK = {"type": "mlp", "activation": "relu", "output_activation": "tanh"}
NETWORK_KEYS = {"type", "hidden", "activation", "output_activation", "inputs", "outputs"}


def _check_network(man_path, net: dict, n_inputs: int) -> None:
    """``network``: the MLP that ``Policy.act`` runs (ReLU hidden, tanh out) with
    ``inputs`` = the observation layout's length and ``outputs`` = 3, no other key."""
    unknown = sorted(set(net) - NETWORK_KEYS)
    if unknown:
        _fail(man_path, f"network: unknown key(s) {unknown} (known: {sorted(NETWORK_KEYS)})")
    for key, want in NETWORK.items():
        if key in net and net[key] != want:
            _fail(man_path, f"network.{key}: {net[key]!r} is not supported (etcc runs {want!r})")
    for key, want in (("inputs", n_inputs), ("outputs", len(ACTION_LAYOUT))):
        if key in net:
            v = net[key]
            if isinstance(v, bool) or not isinstance(v, int):
                _fail(man_path, f"network.{key}: expected an integer, got {v!r}")
            if v != want:
                what = ("the observation layout's length" if key == "inputs"
                        else f"the action layout {list(ACTION_LAYOUT)}")
                _fail(man_path, f"network.{key}: {v} does not match {what} ({want})")


def load_policy(path) -> Policy:
    """Load and validate ``<path>/manifest.yaml`` and ``<path>/actor.npz`` (see module docstring).

    Raises:
        PolicyError: naming the file and what is wrong.
    """
    import yaml

    d = Path(path)
    man_path, npz_path = d / "manifest.yaml", d / "actor.npz"
    for p in (man_path, npz_path):
        if not p.is_file():
            _fail(p, "missing file" + ("" if d.is_dir() else f" (no policy directory {d})"))
    try:
        man = yaml.safe_load(man_path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        _fail(man_path, f"unreadable manifest: {exc}")
    if not isinstance(man, dict):
        _fail(man_path, "expected a mapping")
    if man.get("format") != FORMAT:
        _fail(man_path, f"format: expected {FORMAT!r}, got {man.get('format')!r}")
    layout = tuple((man.get("observation") or {}).get("layout") or ())
    lay_name = layout_name(layout)
    if lay_name is None:
        _fail(man_path, f"observation.layout {list(layout)} matches none of the known layouts "
                        + "; ".join(f"{k}: {list(v)}" for k, v in LAYOUTS.items()))
    alay = tuple((man.get("action") or {}).get("layout") or ())
    if alay != ACTION_LAYOUT:
        _fail(man_path, f"action.layout {list(alay)} does not match {list(ACTION_LAYOUT)}")
    mean = _vec(man_path, man, "observation", "mean", len(layout))
    std = _vec(man_path, man, "observation", "std", len(layout))
    if np.any(std <= 0):
        _fail(man_path, f"observation.std: must be positive, got {std.tolist()}")
    clip = float((man.get("observation") or {}).get("clip", np.inf))
    scale = _vec(man_path, man, "action", "scale", len(ACTION_LAYOUT))
    try:
        hidden = [int(h) for h in man["network"]["hidden"]]
    except (KeyError, TypeError, ValueError):
        _fail(man_path, "network.hidden: missing or not a list of integers")
    _check_network(man_path, man["network"], len(layout))
    sizes = [len(layout)] + hidden + [len(ACTION_LAYOUT)]

    try:
        with np.load(npz_path, allow_pickle=False) as z:
            arrays = {k: np.asarray(z[k]) for k in z.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile, KeyError) as exc:
        _fail(npz_path, f"truncated or corrupt npz ({type(exc).__name__}: {exc})")
    weights = []
    for i in range(len(sizes) - 1):
        for name, shape in ((f"W{i}", (sizes[i + 1], sizes[i])), (f"b{i}", (sizes[i + 1],))):
            if name not in arrays:
                _fail(npz_path, f"missing array {name} (manifest network.hidden={hidden} "
                                f"needs W0..W{len(sizes) - 2})")
            if arrays[name].shape != shape:
                _fail(npz_path, f"{name} has shape {arrays[name].shape}, manifest network "
                                f"{sizes} needs {shape}")
            if not np.all(np.isfinite(arrays[name])):
                _fail(npz_path, f"{name} holds non-finite (NaN/inf) weights")
        weights.append((arrays[f"W{i}"].astype(np.float32), arrays[f"b{i}"].astype(np.float32)))
    extra = sorted(set(arrays) - {f"{p}{i}" for i in range(len(sizes) - 1) for p in "Wb"})
    if extra:
        _fail(npz_path, f"unexpected arrays {extra} for manifest network {sizes}")
    return Policy(weights=tuple(weights), obs_mean=mean, obs_std=std, obs_clip=clip,
                  action_scale=scale, manifest=man, path=str(d), layout=lay_name)


def save_policy(path, weights: dict, manifest: dict) -> None:
    """Write ``actor.npz`` (float32 ``W*``/``b*``) and ``manifest.yaml`` atomically (tmp+rename).

    ``manifest`` must already hold ``observation``/``action``/``network``; ``format`` is set here.
    """
    import yaml

    d = Path(path)
    d.mkdir(parents=True, exist_ok=True)
    arrs = {k: np.asarray(v, dtype=np.float32) for k, v in weights.items()}
    tmp = d / "actor.npz.tmp"
    with open(tmp, "wb") as fh:
        np.savez(fh, **arrs)
    os.replace(tmp, d / "actor.npz")
    man = {"format": FORMAT, **{k: v for k, v in manifest.items() if k != "format"}}
    tmp = d / "manifest.yaml.tmp"
    tmp.write_text(yaml.safe_dump(man, sort_keys=False, width=100), encoding="utf-8")
    os.replace(tmp, d / "manifest.yaml")
