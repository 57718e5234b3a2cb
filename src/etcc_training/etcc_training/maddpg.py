"""MADDPG with one actor shared by all agents and one ego-centric centralised critic (torch).

Actor (decentralised, paper Eq. (policy)): ``pi(o_i) -> [u_v, u_w, alpha]`` in [-1, 1]^3 (tanh);
the environment receives ``[u_v * v_max, u_w * w_max, alpha]``. Its parameters are shared by all
agents, so a policy trained at one N runs at any N.

Critic (centralised, MADDPG "centralised training"): for agent i,

    Q_i = Q(o_i, a_i, o_{j1}, a_{j1}, ..., o_{j_{N-1}}, a_{j_{N-1}})   j1 < j2 < ... (j != i)

i.e. the concatenation of all agents' observations and actions with agent i first ("ego-centric
ordering"). One critic network serves every agent (parameter sharing; agents differ by their
reward and by which agent sits first), so it is fixed to the training N but needs no agent
identity. The per-agent rewards of Eq. (reward) differ in the communication and distance terms,
hence one Q value per agent. Actor update (as in MADDPG): agent i's own action comes from the
current actor, the other agents' actions from the replay buffer; the gradient flows through
agent i's action only, averaged over all i.

Options (``TrainConfig``): twin critics with clipped double-Q, target-policy smoothing and delayed
actor updates (TD3), running observation normalisation (frozen into the exported policy).

Cost of one update (``benchmarks/trainer_throughput.md``): the replay batch is gathered with one
index array from one float32 row store into pre-allocated torch tensors; the actor step evaluates
only the first critic head and does not compute the critic's weight gradients (they were discarded
before: the next critic step zeroes them); Adam is torch's fused (else foreach) implementation
(``TrainConfig.adam``), gradient clipping and the soft target update use foreach ops; hidden ReLUs
run in place. None of this changes the maths (results differ from before by float rounding only).
"""
from __future__ import annotations

import copy

import numpy as np
import torch
import torch.nn as nn

from etcc_agent.core.observation import OBS_DIM

ACT_DIM = 3
#: Normalised observations are clipped to +-OBS_CLIP (also applied by core.policy).
OBS_CLIP = 10.0


def mlp(n_in: int, n_out: int, hidden: int, layers: int) -> nn.Sequential:
    """``layers`` hidden layers of ``hidden`` ReLU units and a linear output. The ReLUs work in
    place: call it on 2-D inputs (``run_2d``); on a view (a 3-D input's reshaped addmm output)
    autograd would add copy-back nodes that cost more than the saved allocation."""
    mods, d = [], n_in
    for _ in range(layers):
        mods += [nn.Linear(d, hidden), nn.ReLU(inplace=True)]   # in place: no parameters
        d = hidden
    mods.append(nn.Linear(d, n_out))
    return nn.Sequential(*mods)


def run_2d(net: nn.Module, x: torch.Tensor) -> torch.Tensor:
    """``net`` on ``x [..., d]`` flattened to ``[M, d]``, output back to ``[..., out]``."""
    if x.dim() == 2:
        return net(x)
    y = net(x.reshape(-1, x.shape[-1]))
    return y.view(*x.shape[:-1], y.shape[-1])


def adam_kwargs(impl: str, device: torch.device) -> dict:
    """``torch.optim.Adam`` keyword arguments for ``impl``: ``fused`` (one kernel for all
    parameters; falls back to ``foreach`` where this torch build has no fused Adam for
    ``device``), ``foreach`` (multi-tensor ops) or ``single`` (torch's per-parameter loop, the
    trainer's implementation before fused). Same update rule in all three."""
    if impl == "fused":
        try:
            p = torch.nn.Parameter(torch.zeros(1, device=device))
            p.grad = torch.zeros(1, device=device)
            torch.optim.Adam([p], fused=True).step()
            return {"fused": True, "foreach": False}
        except (RuntimeError, TypeError, ValueError):
            impl = "foreach"
    if impl == "foreach":
        return {"foreach": True, "fused": None}
    if impl == "single":
        return {"foreach": False, "fused": None}
    raise ValueError(f"adam: {impl!r} not fused|foreach|single")


def obs_dim(cfg) -> int:
    """The actor's input length for ``cfg.obs_layout`` (``observation.LAYOUTS``; 12 if the
    config names none)."""
    from etcc_agent.core.observation import LAYOUTS
    return len(LAYOUTS[getattr(cfg, "obs_layout", "world") or "world"])


class Actor(nn.Module):
    """Shared actor: normalised ``o_i [.., n_in] -> tanh [.., 3]``; holds the normaliser buffers.
    ``n_in``: the observation layout's length (12; 13 with the ``turn_latch`` memory)."""

    def __init__(self, hidden: int = 64, layers: int = 4, n_in: int = OBS_DIM):
        super().__init__()
        self.net = mlp(n_in, ACT_DIM, hidden, layers)
        self.register_buffer("obs_mean", torch.zeros(n_in))
        self.register_buffer("obs_std", torch.ones(n_in))

    def normalize(self, obs: torch.Tensor) -> torch.Tensor:
        return ((obs - self.obs_mean) / self.obs_std).clamp(-OBS_CLIP, OBS_CLIP)

    def forward(self, obs: torch.Tensor, normalized: bool = False) -> torch.Tensor:
        x = obs if normalized else self.normalize(obs)
        return torch.tanh(run_2d(self.net, x))


class Critic(nn.Module):
    """Ego-centric centralised critic for a fixed N (one or two Q heads)."""

    def __init__(self, n_agents: int, hidden: int = 64, layers: int = 4, twin: bool = False,
                 n_in: int = OBS_DIM):
        super().__init__()
        d = n_agents * (n_in + ACT_DIM)
        self.q1 = mlp(d, 1, hidden, layers)
        self.q2 = mlp(d, 1, hidden, layers) if twin else None
        idx = [[i] + [j for j in range(n_agents) if j != i] for i in range(n_agents)]
        self.register_buffer("ego", torch.tensor(idx, dtype=torch.long))   # [N, N]

    def inputs(self, obs_n: torch.Tensor, act: torch.Tensor, own: torch.Tensor | None = None):
        """obs_n ``[B, N, 12]`` (normalised), act ``[B, N, 3]`` -> ``[B, N, N*15]``; with ``own``
        ``[B, N, 3]`` agent i's own action (position 0 of its ego view) is replaced by own_i."""
        B, N = obs_n.shape[:2]
        o = obs_n[:, self.ego]                       # [B, N, N, 12]
        a = act[:, self.ego]                         # [B, N, N, 3]
        if own is not None:
            a = torch.cat([own[:, :, None, :], a[:, :, 1:]], 2)
        return torch.cat([o.reshape(B, N, -1), a.reshape(B, N, -1)], -1)

    def forward(self, x: torch.Tensor):
        q1 = run_2d(self.q1, x).squeeze(-1)
        return q1, (run_2d(self.q2, x).squeeze(-1) if self.q2 is not None else None)

    def q1_only(self, x: torch.Tensor) -> torch.Tensor:
        """The first head alone (the actor's objective; TD3 uses Q1 only)."""
        return run_2d(self.q1, x).squeeze(-1)


class RunningNorm:
    """Running mean/variance (parallel Welford) of observations ``[..., 12]`` in float64."""

    def __init__(self, dim: int = OBS_DIM, eps: float = 1e-2):
        self.mean = np.zeros(dim)
        self.var = np.ones(dim)
        self.count = 1e-4
        self.eps = eps

    def update(self, x: np.ndarray) -> None:
        x = np.asarray(x, dtype=np.float64).reshape(-1, self.mean.size)
        bm, bv, bc = x.mean(0), x.var(0), x.shape[0]
        delta, tot = bm - self.mean, self.count + bc
        self.mean = self.mean + delta * bc / tot
        m2 = self.var * self.count + bv * bc + delta ** 2 * self.count * bc / tot
        self.var, self.count = m2 / tot, tot

    @property
    def std(self) -> np.ndarray:
        # eps floor: constant columns (e_yaw in transport, x/y of the pinned payload) stay finite
        return np.sqrt(self.var) + self.eps

    def state_dict(self) -> dict:
        return {"mean": self.mean, "var": self.var, "count": self.count}

    def load_state_dict(self, d: dict) -> None:
        self.mean, self.var, self.count = (np.asarray(d["mean"], float),
                                           np.asarray(d["var"], float), float(d["count"]))


class ReplayBuffer:
    """Joint transitions ``(o [N,D], a [N,3], r [N], o' [N,D])`` in a float32 ring buffer
    (``D = obs_dim``, the actor layout's length: 12, or 13 with the ``turn_latch`` memory).

    Episodes end by the time limit only (no terminal states), so targets always bootstrap.
    All fields live in one row store ``data [cap, D]`` (row: ``o | o' | a | r | guided |
    label``); ``obs``, ``nxt``, ``act``, ``rew``, ``guided``, ``label`` are numpy views of it, so
    ``sample`` gathers a batch with one index op into pre-allocated torch tensors. ``label`` is
    the behaviour-cloning target of a transition: the executed action unless a teacher labelled
    the state (``TrainConfig.bc_target = "teacher"``: the teacher's action at every state).
    """

    def __init__(self, capacity: int, n_agents: int, obs_dim: int = OBS_DIM):
        self.cap, self.n, self.obs_dim = int(capacity), n_agents, int(obs_dim)
        n, no, na = n_agents, n_agents * self.obs_dim, n_agents * ACT_DIM
        self.cols = {"obs": (0, no), "nxt": (no, 2 * no), "act": (2 * no, 2 * no + na),
                     "rew": (2 * no + na, 2 * no + na + n), "guided": (2 * no + na + n,
                                                               2 * no + na + n + 1),
                     "label": (2 * no + na + n + 1, 2 * no + 2 * na + n + 1)}
        self.dim = 2 * no + 2 * na + n + 1
        self.data = np.zeros((self.cap, self.dim), np.float32)
        self.obs, self.nxt, self.act, self.rew, self.guided, self.label = self._views(self.data)
        self._data_t = torch.from_numpy(self.data)          # shares memory with data
        self._out = None                                     # [batch, D] sample tensor
        self.ptr, self.size = 0, 0

    def _views(self, a):
        """``(obs [., N, 12], nxt [., N, 12], act [., N, 3], rew [., N], guided [.], label
        [., N, 3])`` of the rows ``a [., D]`` (numpy or torch), without copies."""
        n, c = self.n, self.cols
        lead = tuple(a.shape[:-1])
        return (a[..., slice(*c["obs"])].reshape(lead + (n, self.obs_dim)),
                a[..., slice(*c["nxt"])].reshape(lead + (n, self.obs_dim)),
                a[..., slice(*c["act"])].reshape(lead + (n, ACT_DIM)),
                a[..., slice(*c["rew"])],
                a[..., c["guided"][0]],
                a[..., slice(*c["label"])].reshape(lead + (n, ACT_DIM)))

    def add(self, obs, act, rew, nxt, guided=None, label=None) -> None:
        b = obs.shape[0]
        idx = (self.ptr + np.arange(b)) % self.cap
        self.obs[idx], self.act[idx], self.rew[idx], self.nxt[idx] = obs, act, rew, nxt
        self.guided[idx] = 0.0 if guided is None else guided
        self.label[idx] = act if label is None else label
        self.ptr = int((self.ptr + b) % self.cap)
        self.size = int(min(self.size + b, self.cap))

    def sample(self, batch: int, rng: np.random.Generator):
        """``(obs, act, rew, nxt, guided, label)`` of ``batch`` uniformly drawn transitions as
        CPU torch tensors. They are views of one buffer that the NEXT call overwrites: consume
        (or clone) them first, as ``MADDPG.update`` does."""
        idx = rng.integers(0, self.size, size=batch)
        if self._out is None or self._out.shape[0] != batch:
            self._out = torch.empty((batch, self.dim), dtype=torch.float32)
            self._idx = torch.empty(batch, dtype=torch.long)
        self._idx.copy_(torch.from_numpy(idx))
        torch.index_select(self._data_t, 0, self._idx, out=self._out)
        obs, nxt, act, rew, guided, label = self._views(self._out)
        return obs, act, rew, nxt, guided, label

    def state_dict(self) -> dict:
        s = self.size
        keys = ("obs", "act", "rew", "nxt", "guided", "label")   # [:s]: small while not full
        return {**{k: getattr(self, k)[:s] for k in keys}, "ptr": self.ptr, "size": s}

    def load_state_dict(self, d: dict) -> None:
        s = int(d["size"])
        for k in ("obs", "act", "rew", "nxt", "guided", "label"):
            if k in d:
                getattr(self, k)[:s] = np.asarray(d[k])[:s]
        if "label" not in d:               # a checkpoint from before labels: label = action
            self.label[:s] = self.act[:s]
        self.ptr, self.size = int(d["ptr"]), s


def bc_distance(own, label, alpha_weight: float = 0.0, loss: str = "mse"):
    """The BC term's per-agent distance ``[..., N]`` between the actor's actions and the labels
    ``[..., N, 3]``: (u_v, u_w) squared (``mse``) or absolute (``l1``) error summed, plus
    ``alpha_weight`` times alpha's."""
    d = own - label
    d = d ** 2 if loss == "mse" else d.abs()
    out = d[..., :2].sum(-1)                                  # motion
    if alpha_weight > 0:                                      # and the trigger
        out = out + alpha_weight * d[..., 2]
    return out


class MADDPG:
    """Shared actor + ego-centric critic, their targets and optimisers."""

    def __init__(self, n_agents: int, cfg, device: torch.device):
        self.cfg, self.n, self.device = cfg, n_agents, device
        self.n_in = obs_dim(cfg)
        self.actor = Actor(cfg.hidden, cfg.layers, self.n_in).to(device)
        self.critic = Critic(n_agents, cfg.hidden, cfg.layers, cfg.twin_critic,
                             self.n_in).to(device)
        self.actor_t = copy.deepcopy(self.actor).requires_grad_(False)
        self.critic_t = copy.deepcopy(self.critic).requires_grad_(False)
        self.adam = adam_kwargs(getattr(cfg, "adam", "fused"), device)
        self.opt_a = torch.optim.Adam(self.actor.parameters(), lr=cfg.lr_actor, **self.adam)
        self.opt_c = torch.optim.Adam(self.critic.parameters(), lr=cfg.lr_critic, **self.adam)
        self._pa, self._pc = list(self.actor.parameters()), list(self.critic.parameters())
        self._pa_t, self._pc_t = list(self.actor_t.parameters()), list(self.critic_t.parameters())
        self._foreach = device.type in ("cpu", "cuda")
        self.norm = RunningNorm(self.n_in)
        self.n_updates = 0
        self.last = {"q_loss": float("nan"), "pi_loss": float("nan")}

    # ---------------------------------------------------------------------------------------
    def sync_norm(self) -> None:
        """Copy the running statistics into the actors (current and target) as float32."""
        if not self.cfg.obs_norm:
            return
        m = torch.as_tensor(self.norm.mean, dtype=torch.float32, device=self.device)
        s = torch.as_tensor(self.norm.std, dtype=torch.float32, device=self.device)
        for a in (self.actor, self.actor_t):
            a.obs_mean.copy_(m)
            a.obs_std.copy_(s)

    @torch.no_grad()
    def act(self, obs: np.ndarray) -> np.ndarray:
        """Deterministic actions in [-1, 1]^3 for ``obs [..., 12]`` (numpy in, numpy out)."""
        o = torch.as_tensor(obs, dtype=torch.float32, device=self.device)
        return self.actor(o).cpu().numpy()

    # ---------------------------------------------------------------------------------------
    def update(self, batch) -> None:
        cfg = self.cfg
        batch = tuple(batch)
        if len(batch) == 5:                  # (obs, act, rew, nxt, guided): label = action
            batch = batch + (batch[1],)
        obs, act, rew, nxt, guided, label = (torch.as_tensor(x, device=self.device)
                                             for x in batch)
        on, nn_ = self.actor.normalize(obs), self.actor.normalize(nxt)
        with torch.no_grad():
            a2 = self.actor_t(nn_, normalized=True)
            if cfg.target_noise > 0:
                eps = (torch.randn_like(a2) * cfg.target_noise).clamp(-cfg.target_noise_clip,
                                                                      cfg.target_noise_clip)
                a2 = (a2 + eps).clamp(-1.0, 1.0)
            q1t, q2t = self.critic_t(self.critic_t.inputs(nn_, a2))
            qt = torch.min(q1t, q2t) if q2t is not None else q1t
            y = rew + cfg.gamma * qt                             # time limit only: bootstrap
        q1, q2 = self.critic(self.critic.inputs(on, act))
        q_loss = ((q1 - y) ** 2).mean()
        if q2 is not None:
            q_loss = q_loss + ((q2 - y) ** 2).mean()
        self.opt_c.zero_grad(set_to_none=True)
        q_loss.backward()
        if cfg.grad_clip > 0:
            nn.utils.clip_grad_norm_(self._pc, cfg.grad_clip, foreach=self._foreach)
        self.opt_c.step()
        self.n_updates += 1
        self.last["q_loss"] = float(q_loss.detach())

        if self.n_updates <= cfg.critic_warmup:    # the critic learns the actor's Q first
            self.soft_update()
            return
        if self.n_updates % cfg.policy_delay == 0:
            own = self.actor(on, normalized=True)
            # the actor's objective needs dQ1/da only: no Q2, no critic weight gradients (the
            # next critic step zeroes those before its backward, so they were never used)
            for p in self._pc:
                p.requires_grad_(False)
            try:
                q_pi = self.critic.q1_only(self.critic.inputs(on, act, own=own))
                if cfg.bc_weight > 0:   # TD3+BC on guided samples towards their label
                    lam = 1.0 / q_pi.abs().mean().detach().clamp_min(1e-6)
                    d2 = bc_distance(own, label, cfg.bc_alpha_weight, cfg.bc_loss)
                    bc = (d2.mean(-1) * guided).sum()
                    pi_loss = (-lam * q_pi.mean()
                               + cfg.bc_weight * bc / guided.sum().clamp_min(1.0))
                else:
                    pi_loss = -q_pi.mean()
                self.opt_a.zero_grad(set_to_none=True)
                pi_loss.backward()
            finally:
                for p in self._pc:
                    p.requires_grad_(True)
            if cfg.grad_clip > 0:
                nn.utils.clip_grad_norm_(self._pa, cfg.grad_clip, foreach=self._foreach)
            self.opt_a.step()
            self.last["pi_loss"] = float(pi_loss.detach())
            self.soft_update()

    @torch.no_grad()
    def soft_update(self) -> None:
        """``target <- (1 - tau) target + tau online`` for actor and critic parameters (the same
        two ops as a per-parameter loop, as foreach ops)."""
        tau = self.cfg.tau
        tgt, src = self._pa_t + self._pc_t, self._pa + self._pc
        if self._foreach:
            torch._foreach_mul_(tgt, 1.0 - tau)
            torch._foreach_add_(tgt, src, alpha=tau)
        else:
            for p, pt in zip(src, tgt):
                pt.mul_(1.0 - tau).add_(p, alpha=tau)

    def bc_update(self, obs: np.ndarray, act: np.ndarray) -> float:
        """One actor-only behaviour-cloning step towards ``act[..., :2]`` (alpha untouched);
        the caller copies the actor into the target actor after the last one."""
        o = torch.as_tensor(obs, device=self.device)
        a = torch.as_tensor(act, device=self.device)
        loss = bc_distance(self.actor(o), a, 0.0, self.cfg.bc_loss).mean()
        self.opt_a.zero_grad(set_to_none=True)
        loss.backward()
        self.opt_a.step()
        return float(loss.detach())

    # ---------------------------------------------------------------------------------------
    def state_dict(self) -> dict:
        return {"actor": self.actor.state_dict(), "critic": self.critic.state_dict(),
                "actor_t": self.actor_t.state_dict(), "critic_t": self.critic_t.state_dict(),
                "opt_a": self.opt_a.state_dict(), "opt_c": self.opt_c.state_dict(),
                "norm": self.norm.state_dict(), "n_updates": self.n_updates}

    def load_state_dict(self, d: dict) -> None:
        self.actor.load_state_dict(d["actor"])
        self.critic.load_state_dict(d["critic"])
        self.actor_t.load_state_dict(d["actor_t"])
        self.critic_t.load_state_dict(d["critic_t"])
        self.opt_a.load_state_dict(d["opt_a"])
        self.opt_c.load_state_dict(d["opt_c"])
        for opt in (self.opt_a, self.opt_c):     # a checkpoint's groups carry its own fused/
            for g in opt.param_groups:           # foreach flags: this run's config decides
                g.update(self.adam)
        self.norm.load_state_dict(d["norm"])
        self.n_updates = int(d["n_updates"])

    def actor_arrays(self) -> dict[str, np.ndarray]:
        """Exported weights: ``W0, b0, ..., W{L}, b{L}`` (``W`` is ``[out, in]``, float32) and the
        normaliser ``obs_mean``, ``obs_std``."""
        out, i = {}, 0
        for m in self.actor.net:
            if isinstance(m, nn.Linear):
                out[f"W{i}"] = m.weight.detach().cpu().numpy().astype(np.float32)
                out[f"b{i}"] = m.bias.detach().cpu().numpy().astype(np.float32)
                i += 1
        out["obs_mean"] = self.actor.obs_mean.cpu().numpy().astype(np.float32)
        out["obs_std"] = self.actor.obs_std.cpu().numpy().astype(np.float32)
        return out
