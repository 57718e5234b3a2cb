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
"""
from __future__ import annotations

import copy

import numpy as np
import torch
import torch.nn as nn

from ..core.observation import OBS_DIM

ACT_DIM = 3
#: Normalised observations are clipped to +-OBS_CLIP (also applied by core.policy).
OBS_CLIP = 10.0


def mlp(n_in: int, n_out: int, hidden: int, layers: int) -> nn.Sequential:
    """``layers`` hidden layers of ``hidden`` ReLU units and a linear output."""
    mods, d = [], n_in
    for _ in range(layers):
        mods += [nn.Linear(d, hidden), nn.ReLU()]
        d = hidden
    mods.append(nn.Linear(d, n_out))
    return nn.Sequential(*mods)


class Actor(nn.Module):
    """Shared actor: normalised ``o_i [.., 12] -> tanh [.., 3]``; holds the normaliser buffers."""

    def __init__(self, hidden: int = 64, layers: int = 4):
        super().__init__()
        self.net = mlp(OBS_DIM, ACT_DIM, hidden, layers)
        self.register_buffer("obs_mean", torch.zeros(OBS_DIM))
        self.register_buffer("obs_std", torch.ones(OBS_DIM))

    def normalize(self, obs: torch.Tensor) -> torch.Tensor:
        return ((obs - self.obs_mean) / self.obs_std).clamp(-OBS_CLIP, OBS_CLIP)

    def forward(self, obs: torch.Tensor, normalized: bool = False) -> torch.Tensor:
        x = obs if normalized else self.normalize(obs)
        return torch.tanh(self.net(x))


class Critic(nn.Module):
    """Ego-centric centralised critic for a fixed N (one or two Q heads)."""

    def __init__(self, n_agents: int, hidden: int = 64, layers: int = 4, twin: bool = False):
        super().__init__()
        d = n_agents * (OBS_DIM + ACT_DIM)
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
        q1 = self.q1(x).squeeze(-1)
        return q1, (self.q2(x).squeeze(-1) if self.q2 is not None else None)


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
    """Joint transitions ``(o [N,12], a [N,3], r [N], o' [N,12])`` in a float32 ring buffer.

    Episodes end by the time limit only (no terminal states), so targets always bootstrap.
    """

    def __init__(self, capacity: int, n_agents: int):
        self.cap, self.n = int(capacity), n_agents
        self.obs = np.zeros((self.cap, n_agents, OBS_DIM), np.float32)
        self.act = np.zeros((self.cap, n_agents, ACT_DIM), np.float32)
        self.rew = np.zeros((self.cap, n_agents), np.float32)
        self.nxt = np.zeros((self.cap, n_agents, OBS_DIM), np.float32)
        self.guided = np.zeros(self.cap, np.float32)      # 1: action from the pusher
        self.ptr, self.size = 0, 0

    def add(self, obs, act, rew, nxt, guided=None) -> None:
        b = obs.shape[0]
        idx = (self.ptr + np.arange(b)) % self.cap
        self.obs[idx], self.act[idx], self.rew[idx], self.nxt[idx] = obs, act, rew, nxt
        self.guided[idx] = 0.0 if guided is None else guided
        self.ptr = int((self.ptr + b) % self.cap)
        self.size = int(min(self.size + b, self.cap))

    def sample(self, batch: int, rng: np.random.Generator):
        idx = rng.integers(0, self.size, size=batch)
        return self.obs[idx], self.act[idx], self.rew[idx], self.nxt[idx], self.guided[idx]

    def state_dict(self) -> dict:
        s = self.size
        keys = ("obs", "act", "rew", "nxt", "guided")   # [:s]: small while not full
        return {**{k: getattr(self, k)[:s] for k in keys}, "ptr": self.ptr, "size": s}

    def load_state_dict(self, d: dict) -> None:
        s = int(d["size"])
        for k in ("obs", "act", "rew", "nxt", "guided"):
            if k in d:
                getattr(self, k)[:s] = np.asarray(d[k])[:s]
        self.ptr, self.size = int(d["ptr"]), s


class MADDPG:
    """Shared actor + ego-centric critic, their targets and optimisers."""

    def __init__(self, n_agents: int, cfg, device: torch.device):
        self.cfg, self.n, self.device = cfg, n_agents, device
        self.actor = Actor(cfg.hidden, cfg.layers).to(device)
        self.critic = Critic(n_agents, cfg.hidden, cfg.layers, cfg.twin_critic).to(device)
        self.actor_t = copy.deepcopy(self.actor).requires_grad_(False)
        self.critic_t = copy.deepcopy(self.critic).requires_grad_(False)
        self.opt_a = torch.optim.Adam(self.actor.parameters(), lr=cfg.lr_actor)
        self.opt_c = torch.optim.Adam(self.critic.parameters(), lr=cfg.lr_critic)
        self.norm = RunningNorm()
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
        obs, act, rew, nxt, guided = (torch.as_tensor(x, device=self.device) for x in batch)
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
            nn.utils.clip_grad_norm_(self.critic.parameters(), cfg.grad_clip)
        self.opt_c.step()
        self.n_updates += 1
        self.last["q_loss"] = float(q_loss.detach())

        if self.n_updates % cfg.policy_delay == 0:
            own = self.actor(on, normalized=True)
            q_pi, _ = self.critic(self.critic.inputs(on, act, own=own))
            if cfg.bc_weight > 0:   # TD3+BC on guided samples, motion only (not alpha)
                lam = 1.0 / q_pi.abs().mean().detach().clamp_min(1e-6)
                bc = (((own - act)[..., :2] ** 2).sum(-1).mean(-1) * guided).sum()
                pi_loss = -lam * q_pi.mean() + cfg.bc_weight * bc / guided.sum().clamp_min(1.0)
            else:
                pi_loss = -q_pi.mean()
            self.opt_a.zero_grad(set_to_none=True)
            pi_loss.backward()
            if cfg.grad_clip > 0:
                nn.utils.clip_grad_norm_(self.actor.parameters(), cfg.grad_clip)
            self.opt_a.step()
            self.last["pi_loss"] = float(pi_loss.detach())
            with torch.no_grad():
                for net, tgt in ((self.actor, self.actor_t), (self.critic, self.critic_t)):
                    for p, pt in zip(net.parameters(), tgt.parameters()):
                        pt.mul_(1.0 - cfg.tau).add_(p, alpha=cfg.tau)

    def bc_update(self, obs: np.ndarray, act: np.ndarray) -> float:
        """One actor-only behaviour-cloning step towards ``act[..., :2]`` (alpha untouched);
        the target actor is copied afterwards by the caller (``sync_targets``)."""
        o = torch.as_tensor(obs, device=self.device)
        a = torch.as_tensor(act, device=self.device)
        loss = ((self.actor(o)[..., :2] - a[..., :2]) ** 2).sum(-1).mean()
        self.opt_a.zero_grad(set_to_none=True)
        loss.backward()
        self.opt_a.step()
        return float(loss.detach())

    def sync_targets(self) -> None:
        self.actor_t.load_state_dict(self.actor.state_dict())
        self.critic_t.load_state_dict(self.critic.state_dict())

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
