"""What drives a robot: a trained policy from policies/, or the scripted pushing controller.

`load_controller(spec, task)`: spec "idle" never moves (bring-up); "scripted" gives the scripted
controller (the stand-in until trained policies exist); anything else is a policy directory
(`policies/<task>_<scheme>` or a path), loaded with numpy only (core.policy) so that a robot
needs no torch. Every controller maps one agent's observation (core.observation.OBS_LAYOUT) and
the goal to (u_v, u_w, alpha), and says which it is (`kind`), so logs and telemetry always show
who is driving.
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np


class ControllerError(ValueError):
    """The controller cannot be loaded (missing/mismatched policy files, wrong task)."""


class ScriptedDriver:
    kind = "scripted"
    scheme = None  # the scripted controller ignores estimates; any scheme may run beside it

    def __init__(self, task):
        from etcc_agent.core.scripted import ScriptedController
        self.name = "scripted"
        self._ctl = ScriptedController(task)

    def act(self, obs, goal) -> np.ndarray:
        out = self._ctl.act_obs(np.asarray(obs)[None], goal[0], goal[1])[0]
        return np.asarray(out, dtype=float)


class IdleDriver:
    """Never moves, always asks for links: for bring-up (check mocap, links and consensus on real
    robots without driving them)."""
    kind = "idle"
    scheme = None
    name = "idle"

    def __init__(self, task):
        pass

    def act(self, obs, goal) -> np.ndarray:
        return np.array([0.0, 0.0, 1.0])


class PolicyDriver:
    kind = "policy"

    def __init__(self, path: Path, task):
        from etcc_agent.core.policy import PolicyError, load_policy
        try:
            self._pol = load_policy(path)
        except PolicyError as e:
            raise ControllerError(str(e)) from None
        man = self._pol.manifest
        if man.get("task") != task.name:
            raise ControllerError(f"{path}: policy trained for task {man.get('task')!r}, "
                                  f"not {task.name!r}")
        from etcc_agent.core.observation import check_layout
        try:
            check_layout(self._pol.layout, task)
        except ValueError as e:
            raise ControllerError(f"{path}: {e}") from None
        self.name = path.name
        self.scheme = man.get("scheme")
        #: the policy reads the turn_latch memory: the caller passes the last command it sent
        self.memory = self._pol.memory

    def act(self, obs, goal, prev_cmd=None) -> np.ndarray:
        """One agent's ``(u_v, u_w, alpha)``. A ``memory`` policy also reads ``prev_cmd``, the
        ``(u_v, u_w)`` this robot was last commanded ((0, 0) at the start and after a stop;
        None counts as that), through ``observation.turn_latch``."""
        latch = None
        if self.memory:
            from etcc_agent.core.observation import turn_latch
            latch = turn_latch(np.zeros(2) if prev_cmd is None else prev_cmd)
        return np.asarray(self._pol.act(np.asarray(obs, dtype=np.float32), goal[0], goal[1],
                                        latch=latch), dtype=float).reshape(-1)


def policy_dirs() -> list[Path]:
    """Where policy names are looked up: $ETCC_POLICY_DIR, then <repo or $ETCC_ROOT>/policies."""
    dirs = []
    if os.environ.get("ETCC_POLICY_DIR"):
        dirs.append(Path(os.environ["ETCC_POLICY_DIR"]))
    if os.environ.get("ETCC_ROOT"):
        dirs.append(Path(os.environ["ETCC_ROOT"]) / "policies")
    dirs.append(Path(__file__).resolve().parents[3] / "policies")
    return dirs


def resolve_policy(spec: str) -> Path:
    p = Path(spec)
    if p.is_dir():
        return p
    for d in policy_dirs():
        if (d / spec).is_dir():
            return d / spec
    looked = [str(d) for d in policy_dirs()]
    raise ControllerError(f"policy {spec!r} not found (looked in {looked})")


def load_controller(spec: str, task):
    if spec == "scripted":
        return ScriptedDriver(task)
    if spec == "idle":
        return IdleDriver(task)
    return PolicyDriver(resolve_policy(spec), task)
