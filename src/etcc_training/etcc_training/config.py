"""Training hyper-parameters: ONE dataclass, named presets, YAML files and ``--set key=value``.

Precedence (later wins): dataclass defaults < preset (``--preset``) < YAML file (``--config``) <
``--set key=value`` (values parsed as YAML scalars, so ``--set lr_actor=3e-4 --set obs_norm=true``).

Presets
-------
``paper``
    Paper Table I/II wherever the paper gives a value (4 hidden layers of 64 ReLU for actor and
    critic, tanh actor outputs, gamma 0.99, batch 4096, replay 1e6 transitions); where the paper is
    silent, the defaults of the MADDPG reference code it cites (openai/maddpg: Adam lr 1e-2,
    tau 0.01, gradient-norm clip 0.5, one gradient update every 100 environment steps once the
    buffer holds ``batch * max_episode_len`` transitions). One environment, no observation
    normalisation, one critic per MADDPG (no twin), Gaussian exploration (the reference code's
    continuous policy samples from a Gaussian).
``fast``
    What fits a 2-core CPU budget: 16 parallel worlds, obs normalisation (running mean/std, frozen
    into the exported policy), TD3-style twin critics + target-policy smoothing + delayed actor
    updates, lr 1e-3, batch 512, one gradient update per parallel step (16 worlds), decaying
    Gaussian exploration. Exploration starts with uniformly random actions.
``fast_guided`` (rotation)
    ``fast`` with small temporally correlated (OU, stationary std 0.16 -> 0.06) exploration and
    guided exploration: every world of the first 128 episodes and a quarter of the worlds up to
    episode 1500 are driven by the hand-written pusher of ``etcc_training/guide.py`` (``guide``; it
    reads the env's state) plus OU noise, and the actor loss gets a
    TD3+BC term (Fujimoto & Gu 2021: ``-Q / mean|Q| + bc_weight * ||(u_v, u_w) - pusher||^2`` on
    guided samples only; alpha is never imitated). After the first 128 episodes the actor gets
    5000 behaviour-cloning steps (actor only, (u_v, u_w) only) on the pusher's samples, a cheap
    warm start before the TD3 updates take over. Random exploration almost never turns the bar
    (it needs two agents pushing the same way), so without it a CPU budget sees no reward signal.
``fast_guided_ego``
    ``fast_guided`` with the egocentric actor input (``obs_layout: ego``,
    ``core.observation.policy_input``): the world observation re-expressed in the agent's body
    frame, with the payload's centroid and yaw relative to the agent. Same information, no new
    sensor; the world layout hides where the payload is from a transport agent. Guided
    exploration works for both tasks (the pusher reads the env's state).
``smoke``
    Tiny sizes for the test suite (a few episodes in seconds). Not for results.

Each preset names the preset it derives from and only the keys it changes (``PRESET_BASES``);
only presets that a shipped policy, a sweep file (``config/sweeps/``) or the tests use are kept.
Where a run's config value comes from: docs/training.md, "Where a config value comes from".
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any, Mapping

__all__ = ["TrainConfig", "PRESETS", "PRESET_BASES", "make_config", "parse_set", "ConfigError"]


class ConfigError(ValueError):
    """An unknown key, a bad value or an unknown preset."""


@dataclass
class TrainConfig:
    # --- what is trained ------------------------------------------------------------------
    task: str = "transport"          # task name or YAML path (config/tasks/<task>.yaml)
    scheme: str = "ours"             # ours | full | nocom | etc | random (passed to BatchEnv)
    n_agents: int = 0                # 0: the task's agents.n_default (training N)
    randomization: bool = False      # per-episode payload randomisation (task file ranges)
    seed: int = 0                    # 0..99; training world seeds are seed*10^7 + episode index
    obs_layout: str = "world"        # actor input: world (paper's o_i) | ego (observation.LAYOUTS)
    # --- budget -----------------------------------------------------------------------------
    episodes: int = 100_000          # world-episodes to train (each parallel world counts one)
    max_minutes: float = 0.0         # stop (after a checkpoint) after this wall time; 0: no limit
    # --- networks ---------------------------------------------------------------------------
    hidden: int = 64                 # units per hidden layer (Table I)
    layers: int = 4                  # hidden layers, actor and critic (Table I)
    twin_critic: bool = False        # TD3 clipped double-Q
    # --- optimisation -----------------------------------------------------------------------
    gamma: float = 0.99              # Table I
    tau: float = 0.01                # soft target update
    lr_actor: float = 1e-2
    lr_critic: float = 1e-2
    grad_clip: float = 0.5           # gradient-norm clip (0: off)
    adam: str = "fused"              # fused | foreach | single: torch Adam implementation (same
                                     # maths; fused falls back to foreach where unsupported)
    batch_size: int = 4096           # Table I
    buffer_size: int = 1_000_000     # joint (all-agent) transitions kept (Table I)
    learning_starts: int = 0         # joint transitions before the first update; 0: batch*steps
    update_every: int = 100          # environment (parallel) steps between update rounds
    updates_per_round: int = 1       # gradient updates per round
    policy_delay: int = 1            # actor + target update every this many critic updates
    critic_warmup: int = 0           # critic-only updates before the actor's first step (a
                                     # fine-tuned init_actor is not pulled by a random critic)
    target_noise: float = 0.0        # TD3 target-policy smoothing std (action units [-1, 1])
    target_noise_clip: float = 0.5
    # --- exploration ------------------------------------------------------------------------
    n_envs: int = 1                  # parallel worlds per BatchEnv
    noise: str = "gaussian"          # gaussian | ou
    noise_std: float = 0.1           # initial std (action units [-1, 1])
    noise_std_final: float = 0.1     # linearly reached at noise_decay_episodes
    noise_decay_episodes: int = 1
    ou_theta: float = 0.15
    random_episodes: int = 0         # first episodes with uniformly random actions
    obs_norm: bool = False           # running mean/std input normalisation
    guide: str = "pusher"            # pusher | scripted | agree | teacher (guide.py GUIDES)
    guide_fraction: float = 0.0      # share of worlds driven by the pusher (etcc_training/guide.py)
    guide_episodes: int = 0          # ... during the first this many episodes
    guide_noise: float = 0.05        # Gaussian std added to the pusher's actions
    guide_all_episodes: int = 0      # first episodes with every world driven by the pusher
    bc_pretrain_steps: int = 0       # actor-only behaviour-cloning steps on those (u_v, u_w)
    bc_target: str = "action"        # action: BC towards the guided samples' own actions;
                                     # teacher: the task's teacher (dagger.make_teacher) labels
                                     # EVERY transition and the BC term covers all samples
                                     # (DAgger-style anchor)
    bc_alpha_weight: float = 0.0     # weight of alpha in the BC term (0: alpha never imitated)
    teacher_set: str = ""            # the teacher's parameters (guide / bc_target teacher) as
                                     # "field=value field=value" (core.teacher.TeacherParams,
                                     # rotation: core.scripted.AgreeParams; dagger's
                                     # --teacher-set); "": its defaults
    init_actor: str = ""             # policy dir (e.g. a DAgger run's policy/) to start the
                                     # actor from; its normaliser is kept frozen
    bc_weight: float = 0.0           # TD3+BC-style term pulling (u_v, u_w) to the pusher's on
                                     # guided samples (alpha is never imitated); 0: off
    bc_loss: str = "mse"             # the BC term's distance: mse (squared) or l1 (absolute: the
                                     # labels' median, as dagger.py --loss l1)
    # --- bookkeeping ------------------------------------------------------------------------
    device: str = "auto"             # auto | cpu | cuda
    threads: int = 1                 # torch intra-op threads
    checkpoint_minutes: float = 5.0
    checkpoint_replay: bool = True   # store the replay buffer with the checkpoint
    progress: bool = True            # tqdm bar

    def validate(self) -> "TrainConfig":
        from etcc_agent.core.scripted import AgreeParams
        from etcc_agent.core.teacher import TeacherParams, parse_overrides
        from etcc_agent.core.trigger import SCHEMES
        # the teacher is the task's (dagger.make_teacher): transport's TeacherParams or
        # rotation's AgreeParams; the task file is not read here, so fields that are all
        # AgreeParams' are checked against it, any other against TeacherParams, and train()
        # checks them again against the task's own teacher
        keys = {pair.partition("=")[0] for pair in self.teacher_set.split()}
        params = (AgreeParams if keys and keys <= {f.name for f in dataclasses.fields(AgreeParams)}
                  else TeacherParams)
        try:
            parse_overrides(params, self.teacher_set.split(), flag="teacher_set")
        except ValueError as e:
            raise ConfigError(str(e)) from None
        if self.scheme not in SCHEMES:
            raise ConfigError(f"scheme: {self.scheme!r} not one of {SCHEMES}")
        from etcc_agent.core.observation import LAYOUTS
        if self.obs_layout not in LAYOUTS:
            raise ConfigError(f"obs_layout: {self.obs_layout!r} not one of {sorted(LAYOUTS)}")
        from .guide import GUIDES
        if self.guide not in GUIDES:
            raise ConfigError(f"guide: {self.guide!r} not one of {sorted(GUIDES)}")
        if self.bc_target not in ("action", "teacher"):
            raise ConfigError(f"bc_target: {self.bc_target!r} not action|teacher")
        if self.bc_loss not in ("mse", "l1"):
            raise ConfigError(f"bc_loss: {self.bc_loss!r} not mse|l1")
        if self.noise not in ("gaussian", "ou"):
            raise ConfigError(f"noise: {self.noise!r} not gaussian|ou")
        if self.adam not in ("fused", "foreach", "single"):
            raise ConfigError(f"adam: {self.adam!r} not fused|foreach|single")
        if self.device not in ("auto", "cpu", "cuda"):
            raise ConfigError(f"device: {self.device!r} not auto|cpu|cuda")
        if not 0 <= self.seed < 100:
            raise ConfigError(f"seed: {self.seed} outside 0..99 (training seed ranges, "
                              f"docs/training.md)")
        for k in ("hidden", "layers", "batch_size", "buffer_size", "update_every",
                  "updates_per_round", "policy_delay", "n_envs", "episodes", "threads"):
            if getattr(self, k) < 1:
                raise ConfigError(f"{k}: must be >= 1, got {getattr(self, k)}")
        if self.critic_warmup < 0:
            raise ConfigError(f"critic_warmup: must be >= 0, got {self.critic_warmup}")
        if not 0 < self.tau <= 1 or not 0 <= self.gamma <= 1:
            raise ConfigError("tau must be in (0, 1] and gamma in [0, 1]")
        return self

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


#: Each preset: (the preset it derives from, or None for the dataclass defaults; the keys it
#: changes). Only presets that a shipped policy, a sweep file or the tests use are kept.
PRESET_BASES: dict[str, tuple[str | None, dict[str, Any]]] = {
    "paper": (None, {}),
    "fast": ("paper", dict(n_envs=16, obs_norm=True, twin_critic=True, policy_delay=2,
                           target_noise=0.2, lr_actor=1e-3, lr_critic=1e-3, batch_size=512,
                           buffer_size=300_000, learning_starts=5_000, update_every=1,
                           noise_std=0.3, noise_std_final=0.05,
                           noise_decay_episodes=4_000, random_episodes=32, tau=0.005,
                           grad_clip=1.0)),
    "fast_guided": ("fast", dict(noise="ou", ou_theta=0.05, noise_std=0.05, noise_std_final=0.02,
                                 noise_decay_episodes=3_000, random_episodes=0,
                                 guide_fraction=0.25, guide_episodes=1_500,
                                 guide_all_episodes=128, bc_pretrain_steps=5_000, bc_weight=2.5)),
    # the egocentric actor input (observation.policy_input, layout "ego")
    "fast_guided_ego": ("fast_guided", dict(obs_layout="ego")),
    "smoke": ("paper", dict(n_envs=2, batch_size=32, buffer_size=2_000, learning_starts=64,
                            update_every=1, episodes=4, hidden=16,
                            lr_actor=1e-3, lr_critic=1e-3, obs_norm=True, twin_critic=True,
                            policy_delay=2, target_noise=0.2, checkpoint_minutes=0.0,
                            progress=False)),
}


def _resolve_preset(name: str) -> dict[str, Any]:
    """The keys a preset sets over the dataclass defaults (its base's, then its own)."""
    base, changes = PRESET_BASES[name]
    return {**(_resolve_preset(base) if base is not None else {}), **changes}


#: preset name -> every key it sets over the dataclass defaults (resolved ``PRESET_BASES``)
PRESETS: dict[str, dict[str, Any]] = {name: _resolve_preset(name) for name in PRESET_BASES}

_FIELDS = {f.name: f for f in fields(TrainConfig)}


def _coerce(key: str, value: Any) -> Any:
    if key not in _FIELDS:
        raise ConfigError(f"unknown training key {key!r} (known: {', '.join(sorted(_FIELDS))})")
    default = getattr(TrainConfig(), key)
    numeric = isinstance(default, (int, float)) and not isinstance(default, bool)
    if isinstance(value, str) and numeric:
        try:            # YAML 1.1 reads "3e-4" as a string
            value = float(value)
        except ValueError:
            pass
    if isinstance(default, bool):
        if isinstance(value, bool):
            return value
        raise ConfigError(f"{key}: expected true/false, got {value!r}")
    if isinstance(default, int):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or int(value) != value:
            raise ConfigError(f"{key}: expected an integer, got {value!r}")
        return int(value)
    if isinstance(default, float):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{key}: expected a number, got {value!r}")
        return float(value)
    if not isinstance(value, str):
        raise ConfigError(f"{key}: expected a string, got {value!r}")
    return value


def parse_set(items) -> dict[str, Any]:
    """``["a=1", "b=true"]`` -> ``{"a": 1, "b": True}`` (values as YAML scalars)."""
    import yaml
    out = {}
    for it in items or ():
        if "=" not in it:
            raise ConfigError(f"--set expects key=value, got {it!r}")
        k, v = it.split("=", 1)
        out[k.strip()] = yaml.safe_load(v) if v.strip() else ""
    return out


def make_config(preset: str = "fast", yaml_path: str | Path | None = None,
                overrides: Mapping[str, Any] | None = None, base: Mapping[str, Any] | None = None
                ) -> TrainConfig:
    """Build a validated ``TrainConfig``: base (e.g. a resumed run's config) or defaults + preset,
    then a YAML file, then ``overrides``."""
    import yaml
    values: dict[str, Any] = {}
    if base is not None:
        values.update(base)
    else:
        if preset not in PRESETS:
            raise ConfigError(f"unknown preset {preset!r} (known: {', '.join(PRESETS)})")
        values.update(PRESETS[preset])
    if yaml_path is not None:
        raw = yaml.safe_load(Path(yaml_path).read_text()) or {}
        if not isinstance(raw, Mapping):
            raise ConfigError(f"{yaml_path}: expected a mapping of training keys")
        values.update(raw)
    values.update(overrides or {})
    return TrainConfig(**{k: _coerce(k, v) for k, v in values.items()}).validate()
