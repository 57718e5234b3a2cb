"""`etcc sweep FILE.yaml`: a grid of training runs (task x scheme x seed x variant), resumable.

    etcc sweep config/sweeps/paper.yaml                       # on this machine
    etcc sweep config/sweeps/paper.yaml --max-concurrent 2 --only 'transport_*'
    etcc sweep config/sweeps/paper.yaml --backend ray --address HEAD:6379
    etcc sweep config/sweeps/paper.yaml --dry-run             # what would start/resume/skip
    etcc sweep config/sweeps/paper.yaml --export policies/sweeps/paper   # finished runs, to commit

Every run is a subprocess (``etcc train``, the DAgger trainer, or a command of the sweep file) in
its own run dir ``<sweep_dir>/<task>_<scheme>_s<seed>[_<tag>]``. At most ``--max-concurrent``
runs at once (default: ``os.cpu_count() // threads``, at least 1; with Ray: the cluster's CPUs //
threads, every run a Ray task with ``num_cpus = threads``). A train run with a ``checkpoint.pt``
is continued with ``--resume``; a run whose ``summary.yaml`` says it finished (its episode budget
or its ``max_minutes`` reached, ``train.py``) is skipped, so re-running the command continues
what is unfinished. A failed run is reported (exit code, last stderr line, log) and the others go
on; the exit status is 1 if any run failed. Ctrl-C / SIGTERM forwards SIGTERM to the running
trainers (``etcc train`` checkpoints and exports on it) and waits for them; a second one kills
them (they continue from their last periodic checkpoint next time).

The sweep file (YAML)::

    sweep_dir: runs/sweeps/paper         # default runs/sweeps/<file stem>
    max_concurrent: 4                    # optional; --max-concurrent wins
    ray:                                 # only for --backend ray (all optional)
      sweep_dir: /shared/etcc/sweeps/paper   # on a filesystem every node mounts at this path
      etcc_root: /shared/etcc            # the etcc checkout (set up) at this path on every node
    grids:
      - trainer: train                   # train (default) | dagger | command
        tasks: [transport]               # or task: transport
        schemes: [ours, full, nocom]
        seeds: [0, 1, 2]
        preset: fast_guided_ego          # train only
        set: {guide: scripted, max_minutes: 70}   # --set key=value of etcc train; a string
                                         #   value may hold {task} {scheme} {seed} {tag}
        args: []                         # extra arguments of the trainer
        tag: bc                          # optional run-name suffix
        variants:                        # optional: a grid axis of (tag, preset, set, args)
          - {tag: a, set: {lr_actor: 3e-4}}
      - trainer: command                 # any program: its argv, with {python} {task} {scheme}
        command: ["{python}", "my_trainer.py", "--out", "{run_dir}", "--seed", "{seed}"]
        done_file: DONE                  # finished when <run_dir>/DONE exists (default
        threads: 1                       #   policy/manifest.yaml)

``sweep_dir/sweep.json`` (rewritten on every change, ``SWEEP_INDEX_FORMAT``) indexes the runs:
``{"format", "sweep_file", "backend", "updated", "runs": [{"name", "task", "scheme", "seed",
"tag", "trainer", "run_dir", "policy_dir", "status", "exit_code", "episodes",
"success_last100", "validation": {"metric", "value"}, "log", "node"}]}`` with paths relative
to the sweep dir; ``status`` is one of pending, running, done, failed, stopped. ``seed_policies``
and ``median_seed`` read it for ``etcc evaluate``.

This module imports neither torch nor ray at import time.
"""
from __future__ import annotations

import argparse
import collections
import fnmatch
import json
import math
import os
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

SWEEP_INDEX = "sweep.json"
SWEEP_INDEX_FORMAT = "etcc-sweep/1"
TRAINERS = ("train", "dagger", "command")
STOP_FILE = ".sweep-stop"            # a Ray task SIGTERMs its trainer when this appears
LOG_OUT, LOG_ERR = "sweep-stdout.log", "sweep-stderr.log"
PY_TOKEN = "@PYTHON@"               # replaced by the Ray worker's own interpreter
TIMES_FILE = "sweep-times.jsonl"     # one {"start", "end", "rc", "node"} line per attempt
ROOT = Path(__file__).resolve().parents[3]
DAGGER_CHECKPOINT = "dagger_checkpoint.pt"   # dagger.CHECKPOINT (tests/test_sweep.py checks)
DAGGER_ITERATIONS = 5                # dagger.py's --iterations default (for its progress)

_TOP_KEYS = {"sweep_dir", "max_concurrent", "ray", "grids"}
_RAY_KEYS = {"sweep_dir", "etcc_root"}
_GRID_KEYS = {"name", "trainer", "task", "tasks", "scheme", "schemes", "seed", "seeds", "preset",
              "set", "args", "tag", "variants", "command", "done_file", "threads", "episodes"}
_VARIANT_KEYS = {"tag", "preset", "set", "args"}


class UsageError(Exception):
    """A wrong invocation or a bad sweep file: one line (exit 2)."""


# ---- the sweep file -----------------------------------------------------------------------------
@dataclass
class RunSpec:
    name: str
    task: str
    scheme: str
    seed: int
    tag: str = ""
    trainer: str = "train"
    preset: str = "fast"
    overrides: dict = field(default_factory=dict)
    args: list = field(default_factory=list)
    command: list = field(default_factory=list)
    done_file: str = "policy/manifest.yaml"
    threads: int = 1
    episodes: int = 0            # the budget (train: resolved config), for progress and 'done'
    max_minutes: float = 0.0


@dataclass
class Sweep:
    file: Path
    sweep_dir: Path
    runs: list
    max_concurrent: int | None = None
    etcc_root: Path = ROOT


def _listify(grid: dict, one: str, many: str, where: str) -> list:
    if one in grid and many in grid:
        raise UsageError(f"{where}: give {one} or {many}, not both")
    v = grid.get(many, grid.get(one))
    if v is None:
        raise UsageError(f"{where}: needs {many} (or {one})")
    return list(v) if isinstance(v, (list, tuple)) else [v]


def _unknown(keys, known, where):
    bad = sorted(set(keys) - known)
    if bad:
        raise UsageError(f"{where}: unknown key {bad[0]!r} (known: {', '.join(sorted(known))})")


def set_arg(key: str, value) -> str:
    """``key=value`` that ``config.parse_set`` (YAML scalars) reads back as ``value``."""
    import yaml
    if isinstance(value, str) and yaml.safe_load(value) == value:
        return f"{key}={value}"
    return f"{key}={json.dumps(value)}"


def load_sweep(path, sweep_dir=None, backend: str = "local") -> Sweep:
    """Read and check a sweep file (every train run's config is built and validated here, before
    anything starts); ``sweep_dir`` overrides the file's."""
    import yaml
    path = Path(path)
    try:
        raw = yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise UsageError(f"{path}: no such sweep file") from None
    except yaml.YAMLError as e:
        raise UsageError(f"{path}: not valid YAML: {' '.join(str(e).split())}") from None
    if not isinstance(raw, dict) or not isinstance(raw.get("grids"), list) or not raw["grids"]:
        raise UsageError(f"{path}: expected a mapping with a non-empty list 'grids'")
    _unknown(raw, _TOP_KEYS, str(path))
    ray_cfg = raw.get("ray") or {}
    if not isinstance(ray_cfg, dict):
        raise UsageError(f"{path}: ray: expected a mapping")
    _unknown(ray_cfg, _RAY_KEYS, f"{path}: ray")
    sd = sweep_dir or (ray_cfg.get("sweep_dir") if backend == "ray" else None) or raw.get(
        "sweep_dir") or f"runs/sweeps/{path.stem}"
    runs = []
    for gi, grid in enumerate(raw["grids"]):
        where = f"{path}: grids[{gi}]"
        if not isinstance(grid, dict):
            raise UsageError(f"{where}: expected a mapping")
        _unknown(grid, _GRID_KEYS, where)
        trainer = grid.get("trainer", "train")
        if trainer not in TRAINERS:
            raise UsageError(f"{where}: trainer {trainer!r} not one of {', '.join(TRAINERS)}")
        tasks = _listify(grid, "task", "tasks", where)
        schemes = _listify(grid, "scheme", "schemes", where)
        seeds = _listify(grid, "seed", "seeds", where)
        for s in seeds:
            if isinstance(s, bool) or not isinstance(s, int) or not 0 <= s < 100:
                raise UsageError(f"{where}: seed {s!r} is not an integer in 0..99")
        variants = grid.get("variants") or [{}]
        if not isinstance(variants, list):
            raise UsageError(f"{where}: variants: expected a list of mappings")
        if trainer == "command" and not isinstance(grid.get("command"), list):
            raise UsageError(f"{where}: trainer command needs command: [argv, ...]")
        for vi, var in enumerate(variants):
            if not isinstance(var, dict):
                raise UsageError(f"{where}: variants[{vi}]: expected a mapping")
            _unknown(var, _VARIANT_KEYS, f"{where}: variants[{vi}]")
            overrides = {**(grid.get("set") or {}), **(var.get("set") or {})}
            for k in ("task", "scheme", "seed"):
                if k in overrides:
                    raise UsageError(f"{where}: set: {k} comes from the grid ({k}s), not set")
            tag = "_".join(str(t) for t in (grid.get("tag"), var.get("tag")) if t)
            args = [str(a) for a in (grid.get("args") or []) + (var.get("args") or [])]
            preset = var.get("preset", grid.get("preset", "fast"))
            for task in tasks:
                for scheme in schemes:
                    for seed in seeds:
                        name = (f"{Path(str(task)).stem}_{scheme}_s{seed}"
                                + (f"_{tag}" if tag else ""))
                        subst = {"task": Path(str(task)).stem, "scheme": scheme,
                                 "seed": seed, "tag": tag}
                        spec = RunSpec(name=name, task=str(task), scheme=str(scheme), seed=seed,
                                       tag=tag, trainer=trainer, preset=preset,
                                       overrides=_fill(overrides, subst, where), args=args,
                                       command=[str(c) for c in grid.get("command") or []],
                                       done_file=str(grid.get("done_file", "policy/manifest.yaml")),
                                       threads=int(grid.get("threads", 1)),
                                       episodes=int(grid.get("episodes", 0)))
                        if trainer == "train":
                            _resolve_train(spec, where)
                        runs.append(spec)
    names = collections.Counter(r.name for r in runs)
    dup = [n for n, c in names.items() if c > 1]
    if dup:
        raise UsageError(f"{path}: run {dup[0]!r} appears twice (give the grids different tags)")
    mc = raw.get("max_concurrent")
    if mc is not None and (isinstance(mc, bool) or not isinstance(mc, int) or mc < 1):
        raise UsageError(f"{path}: max_concurrent must be an integer >= 1, got {mc!r}")
    return Sweep(file=path, sweep_dir=Path(sd), runs=runs, max_concurrent=mc,
                 etcc_root=Path(ray_cfg.get("etcc_root") or ROOT))


def _fill(overrides: dict, subst: dict, where: str) -> dict:
    """``set:`` string values with ``{task}``, ``{scheme}``, ``{seed}``, ``{tag}`` filled in per
    run (e.g. ``init_actor: policies/sweeps/x/transport_{scheme}_s{seed}/policy``); other values
    as they are."""
    return {k: _format(v, subst, f"{where}: set: {k}") if isinstance(v, str) and "{" in v else v
            for k, v in overrides.items()}


def _resolve_train(spec: RunSpec, where: str) -> None:
    """The run's TrainConfig as etcc train will build it: checks keys/values, and gives the
    budget (episodes, max_minutes) and the torch threads."""
    from .config import ConfigError, make_config
    try:
        cfg = make_config(spec.preset, None, {**spec.overrides, "task": spec.task,
                                              "scheme": spec.scheme, "seed": spec.seed})
    except ConfigError as e:
        raise UsageError(f"{where} ({spec.name}): {' '.join(str(e).split())}") from None
    spec.episodes, spec.max_minutes, spec.threads = cfg.episodes, cfg.max_minutes, cfg.threads


# ---- what a run dir holds ------------------------------------------------------------------------
def _read_yaml(p: Path):
    import yaml
    try:
        return yaml.safe_load(p.read_text())
    except (OSError, ValueError, yaml.YAMLError):
        return None


def run_state(spec: RunSpec, rd: Path) -> tuple[str, str]:
    """(state, why): ``done`` (skip), ``resume`` (train: continue from checkpoint.pt; dagger: from
    dagger_checkpoint.pt, the same argv), ``restart``
    (files of an attempt that left nothing to continue: start over) or ``new``."""
    if spec.trainer == "train":
        summ = _read_yaml(rd / "summary.yaml")
        cfg = _read_yaml(rd / "config.yaml") or {}
        want_ep = int(spec.overrides.get("episodes", cfg.get("episodes", spec.episodes)) or 0)
        want_mm = float(spec.overrides.get("max_minutes",
                                           cfg.get("max_minutes", spec.max_minutes)) or 0)
        if isinstance(summ, dict) and (rd / "policy" / "manifest.yaml").is_file():
            ep, wall = int(summ.get("episodes", 0)), float(summ.get("wall_time_s", 0))
            how = summ.get("stopped_by")
            if how in ("episodes", "max_minutes") and ep >= want_ep:
                return "done", f"finished: {ep} episodes (the budget, {want_ep})"
            if how in ("episodes", "max_minutes") and want_mm > 0 and wall >= 60 * want_mm - 0.5:
                return "done", f"finished: max_minutes={want_mm:g} reached ({ep} episodes)"
        if (rd / "checkpoint.pt").is_file():
            return "resume", "continues from its checkpoint.pt"
        if any((rd / f).exists() for f in ("progress.csv", "config.yaml", "command.txt")):
            return "restart", "an earlier attempt left no checkpoint: starts over (--force)"
        return "new", ""
    if (rd / spec.done_file).exists():
        return "done", f"finished: {spec.done_file} exists"
    if spec.trainer == "dagger" and (rd / DAGGER_CHECKPOINT).is_file():
        return "resume", "goes on after its last finished round (dagger_checkpoint.pt)"
    if rd.is_dir() and any(rd.iterdir()):
        return "restart", f"no {spec.done_file} yet: runs again from the start"
    return "new", ""


def build_argv(spec: RunSpec, rd: Path, state: str, python: str) -> list[str]:
    """The trainer's argv for this run (``python``: the interpreter to use)."""
    if spec.trainer == "train":
        sets = [a for k, v in spec.overrides.items() for a in ("--set", set_arg(k, v))]
        mod = [python, "-m", "etcc_training.train"]
        if state == "resume":
            return mod + ["--resume", str(rd), *sets, *spec.args]
        return mod + ["--task", spec.task, "--scheme", spec.scheme, "--seed", str(spec.seed),
                      "--preset", spec.preset, "--run-dir", str(rd), *sets, *spec.args] + (
                          ["--force"] if state == "restart" else [])
    if spec.trainer == "dagger":
        return [python, "-m", "etcc_training.dagger", "--task", spec.task, "--scheme",
                spec.scheme, "--seed", str(spec.seed), "--run-dir", str(rd), *spec.args]
    subst = {"python": python, "task": spec.task, "scheme": spec.scheme, "seed": str(spec.seed),
             "run_dir": str(rd), "tag": spec.tag, "name": spec.name}
    return [_format(c, subst, f"{spec.name}: command") for c in spec.command] + list(spec.args)


def _format(template: str, subst: dict, what: str) -> str:
    """``template.format(**subst)``; a placeholder outside ``subst`` is one UsageError line."""
    try:
        return template.format(**subst)
    except (KeyError, IndexError, ValueError) as e:
        raise UsageError(f"{what}: bad placeholder {e} (known: "
                         f"{', '.join('{' + k + '}' for k in subst)})") from None


class CsvTail:
    """Reads a growing progress.csv incrementally: last episode, the run's wall time, the success
    of the last 100 episodes and the episode rate (from the CSV's own wall_s)."""

    TAIL = 64 * 1024      # bytes read of a file that is already long (> 100 rows)

    def __init__(self, path: Path):
        self.path, self.pos, self.cols = Path(path), 0, None
        self.succ = collections.deque(maxlen=100)
        self.episode = 0          # episodes done (last row's episode + 1)
        self.wall = 0.0
        self.first = None         # (episode, wall) of the first row seen

    def read(self) -> None:
        try:
            if self.path.stat().st_size < self.pos:      # a resume truncated it
                self.pos, self.cols, self.first = 0, None, None
                self.succ.clear()
            with open(self.path, "rb") as fh:
                size = os.fstat(fh.fileno()).st_size
                if self.pos == 0 and size > self.TAIL:     # a long run: its header, then the tail
                    self.cols = {c: i for i, c in enumerate(
                        fh.readline().decode(errors="replace").strip().split(","))}
                    fh.seek(size - self.TAIL)
                    fh.readline()                          # a partial line
                    self.pos = fh.tell()
                fh.seek(self.pos)
                chunk = fh.read()
        except OSError:
            return
        end = chunk.rfind(b"\n") + 1               # a partial last line: next time
        self.pos += end
        for ln in chunk[:end].decode(errors="replace").splitlines():
            parts = ln.strip().split(",")
            if self.cols is None or (parts and parts[0] == "episode"):
                self.cols = {c: i for i, c in enumerate(parts)}
                continue
            try:
                ep = int(parts[self.cols["episode"]]) + 1
                wall = float(parts[self.cols["wall_s"]]) if "wall_s" in self.cols else 0.0
                if "success" in self.cols:
                    self.succ.append(float(parts[self.cols["success"]]))
            except (ValueError, IndexError, KeyError):
                continue
            self.episode, self.wall = ep, wall
            if self.first is None:
                self.first = (ep, wall)

    def success(self):
        return sum(self.succ) / len(self.succ) if self.succ else None

    def rate(self) -> float:
        if self.first is None or self.wall <= self.first[1]:
            return self.episode / self.wall if self.wall > 0 else 0.0
        return (self.episode - self.first[0]) / (self.wall - self.first[1])


def fmt_s(s: float) -> str:
    if not math.isfinite(s):
        return "?"
    return f"{s / 3600:.1f} h" if s >= 5400 else (f"{s / 60:.1f} min" if s >= 60 else f"{s:.0f} s")


def validation_score(spec_or_trainer, rd: Path) -> dict | None:
    """The figure a seed is ranked by: a DAgger run's last validation success
    (``dagger_log.json``), else the success rate of the last 100 training episodes
    (``progress.csv``)."""
    trainer = getattr(spec_or_trainer, "trainer", spec_or_trainer)
    if trainer == "dagger":
        try:
            log = json.loads((rd / "dagger_log.json").read_text())
            return {"metric": "dagger val_success", "value": float(log[-1]["val_success"])}
        except (OSError, ValueError, KeyError, IndexError, TypeError):
            return None
    t = CsvTail(rd / "progress.csv")
    t.read()
    s = t.success()
    return None if s is None else {"metric": "train success, last 100 episodes", "value": s}


class Tracker:
    """Progress of one run, read from its files (works for any backend on a shared FS)."""

    def __init__(self, spec: RunSpec, rd: Path):
        self.spec, self.rd = spec, rd
        self.csv = CsvTail(rd / "progress.csv")

    def update(self) -> None:
        self.csv.read()

    def line(self) -> str:
        s = self.spec
        if s.trainer == "dagger":
            try:
                log = json.loads((self.rd / "dagger_log.json").read_text())
            except (OSError, ValueError):
                log = []
            its = DAGGER_ITERATIONS + 1
            if "--iterations" in s.args[:-1]:
                its = int(s.args[s.args.index("--iterations") + 1]) + 1
            if not log:
                return f"{s.name}: iteration 0 of {its}, no validation yet"
            done, wall = len(log), float(log[-1].get("wall_s", 0))
            eta = wall / done * (its - done)
            return (f"{s.name}: iteration {done} of {its}, validation success "
                    f"{100 * float(log[-1].get('val_success', 0)):.0f} %, ETA {fmt_s(eta)}")
        self.update()
        c = self.csv
        if c.first is None:
            return f"{s.name}: starting, no episode finished yet"
        succ = c.success()
        budget = f" of {s.episodes}" if s.episodes else ""
        rate = c.rate()
        by_ep = (s.episodes - c.episode) / rate if s.episodes and rate > 0 else math.inf
        by_time = 60 * s.max_minutes - c.wall if s.max_minutes > 0 else math.inf
        eta = min(by_ep, by_time)
        which = ("" if not math.isfinite(eta)
                 else " (max_minutes)" if by_time < by_ep else " (episodes)")
        return (f"{s.name}: episode {c.episode}{budget}, success (last {len(c.succ)}) "
                f"{'-' if succ is None else f'{100 * succ:.0f} %'}, {fmt_s(c.wall)} of run time, "
                f"ETA {fmt_s(max(0.0, eta))}{which}")


# ---- the index (sweep.json) ----------------------------------------------------------------------
class Index:
    def __init__(self, sweep: Sweep, backend: str):
        self.sweep, self.path = sweep, sweep.sweep_dir / SWEEP_INDEX
        old = {}
        try:
            old = {r["name"]: r for r in json.loads(self.path.read_text()).get("runs", [])}
        except (OSError, ValueError, AttributeError, TypeError):
            pass
        self.runs = {}
        for r in sweep.runs:
            prev = old.get(r.name, {})
            self.runs[r.name] = {
                "name": r.name, "task": r.task, "scheme": r.scheme, "seed": r.seed, "tag": r.tag,
                "trainer": r.trainer, "run_dir": r.name, "policy_dir": f"{r.name}/policy",
                "status": prev.get("status", "pending"), "exit_code": prev.get("exit_code"),
                "episodes": prev.get("episodes"), "success_last100": prev.get("success_last100"),
                "validation": prev.get("validation"), "log": prev.get("log"),
                "node": prev.get("node")}
        for name, prev in old.items():          # runs of an earlier version of the file stay
            self.runs.setdefault(name, prev)
        self.backend = backend

    def set(self, name: str, **kw) -> None:
        self.runs[name].update(kw)
        self.write()

    def refresh(self, spec: RunSpec) -> None:
        """Episodes / success / validation of a run, from its files."""
        rd = self.sweep.sweep_dir / spec.name
        t = CsvTail(rd / "progress.csv")
        t.read()
        v = validation_score(spec, rd)
        self.runs[spec.name].update(episodes=t.episode if t.first else None,
                                    success_last100=(None if t.success() is None
                                                     else round(t.success(), 4)),
                                    validation=v)

    def write(self) -> None:
        doc = {"format": SWEEP_INDEX_FORMAT, "sweep_file": str(self.sweep.file),
               "backend": self.backend, "updated": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
               "runs": list(self.runs.values())}
        tmp = self.path.with_name(self.path.name + ".tmp")
        tmp.write_text(json.dumps(doc, indent=1) + "\n")
        os.replace(tmp, self.path)


def read_index(sweep_dir) -> dict:
    p = Path(sweep_dir) / SWEEP_INDEX
    try:
        doc = json.loads(p.read_text())
    except FileNotFoundError:
        raise ValueError(f"{p}: no sweep index (not a sweep dir, or the sweep never "
                         "started)") from None
    except ValueError as e:
        raise ValueError(f"{p}: not valid JSON: {e}") from None
    if doc.get("format") != SWEEP_INDEX_FORMAT:
        raise ValueError(f"{p}: format {doc.get('format')!r}, expected {SWEEP_INDEX_FORMAT!r}")
    return doc


def sweep_spec(spec) -> tuple[Path, frozenset | None]:
    """``DIR`` or ``DIR:scheme[,scheme...]`` (as ``etcc evaluate --sweep`` takes it) ->
    ``(DIR, schemes or None for all)``, so one report can take Ours from one sweep and Full and
    Nocom from another. A suffix that is not a list of known schemes stays part of the path."""
    from etcc_agent.core.trigger import SCHEMES
    text = str(spec)
    head, sep, tail = text.rpartition(":")
    names = [n.strip() for n in tail.split(",")] if sep else []
    if head and names and all(n in SCHEMES for n in names):
        return Path(head), frozenset(names)
    return Path(text), None


def seed_policies(sweep_dir, tag: str | None = None) -> dict:
    """``{(task, scheme): [policy dir, ...]}`` (absolute Paths, by seed) of the runs of a sweep
    that finished and hold a policy. ``tag``: only the runs with that tag ('' = untagged); with
    ``tag=None`` and two tags for one (task, scheme) a ValueError says to pick one."""
    sweep_dir = Path(sweep_dir).resolve()
    out, tags = {}, collections.defaultdict(set)
    runs = read_index(sweep_dir)["runs"]
    for r in sorted(runs, key=lambda r: (r["task"], r["scheme"], r["seed"])):
        if tag is not None and r.get("tag", "") != tag:
            continue
        pol = sweep_dir / r["policy_dir"]
        if r.get("status") != "done" or not (pol / "manifest.yaml").is_file():
            continue
        key = (Path(r["task"]).stem, r["scheme"])
        tags[key].add(r.get("tag", ""))
        out.setdefault(key, []).append(pol)
    clash = {k: v for k, v in tags.items() if len(v) > 1}
    if clash:
        k, v = next(iter(clash.items()))
        raise ValueError(f"{sweep_dir}: {k[0]}/{k[1]} has runs with tags {sorted(v)}: pass tag=")
    return out


def median_seed(policy_dirs, scores=None) -> Path:
    """The policy dir of the median seed by validation score (the lower median for an even
    count; ties by seed order). ``scores``: ``{policy dir: value}`` or a callable
    ``policy dir -> value``; by default ``validation`` of the sweep index next to the run dirs
    (a DAgger run's validation success, else the last-100 training success)."""
    dirs = [Path(p) for p in policy_dirs]
    if not dirs:
        raise ValueError("median_seed: no policy dirs")

    def default(p: Path) -> float:
        rd = p.resolve().parent
        try:
            for r in read_index(rd.parent)["runs"]:
                if r["run_dir"] == rd.name and r.get("validation"):
                    return float(r["validation"]["value"])
        except ValueError:
            pass
        v = validation_score("dagger" if (rd / "dagger_log.json").exists() else "train", rd)
        if v is None:
            raise ValueError(f"median_seed: no validation figure for {p}")
        return float(v["value"])

    if scores is None:
        fn = default
    elif callable(scores):
        fn = scores
    else:
        table = {Path(k).resolve(): float(v) for k, v in dict(scores).items()}
        fn = lambda p: table[p.resolve()]  # noqa: E731
    ranked = sorted(enumerate(dirs), key=lambda iv: (fn(iv[1]), iv[0]))
    return ranked[(len(ranked) - 1) // 2][1]


# ---- export: the finished runs of a sweep, into a folder to commit ------------------------------
EXPORT_FILES = ("dagger_log.json", "summary.yaml", "config.yaml")   # copied when a run has them
EXPORT_CSV_MAX = 1 << 20     # a MADDPG run's progress.csv up to 1 MiB is copied, else left out


def _exportable(sd: Path, runs, only) -> tuple[list, list]:
    """(index entries to copy, notes on the runs left out): a run is copied when its status is
    done and its policy dir holds a manifest.yaml."""
    keep, notes = [], []
    for r in runs:
        if only and not any(fnmatch.fnmatch(r["name"], g) for g in only):
            continue
        if r.get("status") != "done":
            notes.append(f"left out {r['name']}: status {r.get('status')}, not done")
        elif not (sd / r["policy_dir"] / "manifest.yaml").is_file():
            notes.append(f"left out {r['name']}: no {r['policy_dir']}/manifest.yaml")
        else:
            keep.append(r)
    return keep, notes


def _export_run(sd: Path, dest: Path, r: dict) -> list[str]:
    """Copy one run (its policy dir and small logs) to ``dest/<name>``, replacing what is there
    only once the copy is complete; returns notes on files left out."""
    name, notes = r["name"], []
    src, tmp = sd / r["run_dir"], dest / f".{r['name']}.export-tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    shutil.copytree(sd / r["policy_dir"], tmp / "policy")
    for f in EXPORT_FILES:
        if (src / f).is_file():
            shutil.copy2(src / f, tmp / f)
    csv = src / "progress.csv"
    if csv.is_file() and csv.stat().st_size <= EXPORT_CSV_MAX:
        shutil.copy2(csv, tmp / "progress.csv")
    elif csv.is_file():
        notes.append(f"{name}: progress.csv left out ({csv.stat().st_size / 2**20:.1f} MiB, "
                     f"over {EXPORT_CSV_MAX / 2**20:g} MiB)")
    shutil.rmtree(dest / name, ignore_errors=True)
    os.replace(tmp, dest / name)
    return notes


def export_sweep(sweep_dir, dest, only=(), force: bool = False) -> tuple[list, list]:
    """Copy every finished run of ``sweep_dir`` (``only``: the names matching one of these globs)
    to ``dest/<run>/`` (``policy/`` as it is, ``dagger_log.json``, ``summary.yaml``,
    ``config.yaml``, ``progress.csv`` up to ``EXPORT_CSV_MAX``) and index them in
    ``dest/sweep.json`` (paths relative to ``dest``; runs already indexed there stay), so that
    ``seed_policies``, ``etcc evaluate --sweep`` and ``curves`` read the copy. A run already in
    ``dest`` is replaced only with ``force``. Returns (exported names, notes)."""
    sd, dest = Path(sweep_dir), Path(dest)
    try:
        doc = read_index(sd)
        old = read_index(dest)["runs"] if (dest / SWEEP_INDEX).exists() else []
    except ValueError as e:
        raise UsageError(" ".join(str(e).split())) from None
    keep, notes = _exportable(sd, doc["runs"], only)
    if not keep:
        raise UsageError(f"{sd}: no finished run with a policy to export"
                         + (f" ({'; '.join(notes)})" if notes else ""))
    there = [r["name"] for r in keep if (dest / r["name"]).exists()]
    if there and not force:
        raise UsageError(f"--export {dest}: already holds {', '.join(there)}; add --force to "
                         "replace them")
    dest.mkdir(parents=True, exist_ok=True)
    runs = {r["name"]: r for r in old}
    for r in keep:
        notes += _export_run(sd, dest, r)
        runs[r["name"]] = {**r, "run_dir": r["name"],
                           "policy_dir": f"{r['name']}/policy",
                           "log": None}               # the sweep's stderr logs stay behind
    out = {"format": SWEEP_INDEX_FORMAT, "sweep_file": doc.get("sweep_file"),
           "backend": doc.get("backend"), "updated": doc.get("updated"),
           "exported_from": str(sd), "exported": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
           "runs": list(runs.values())}
    tmp = dest / (SWEEP_INDEX + ".tmp")
    tmp.write_text(json.dumps(out, indent=1) + "\n")
    os.replace(tmp, dest / SWEEP_INDEX)
    return [r["name"] for r in keep], notes


# ---- backends -----------------------------------------------------------------------------------
def _pdeathsig():
    """In the child: SIGTERM when the parent (the sweep, or a Ray worker) dies, so a killed
    sweep leaves no trainer behind (and the trainer checkpoints)."""
    try:
        import ctypes
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)   # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def _last_line(p: Path) -> str:
    try:
        with open(p, "rb") as fh:
            fh.seek(max(0, os.path.getsize(p) - 4096))
            text = fh.read().decode(errors="replace")
            lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
        return lines[-1][:300] if lines else ""
    except OSError:
        return ""


def _append_times(rd: Path, rec: dict) -> None:
    with open(rd / TIMES_FILE, "a") as fh:
        fh.write(json.dumps(rec) + "\n")


def run_task(argv: list, rd: str, cwd: str, check_file: str, wrap_root: str = "") -> dict:
    """Run one trainer to its end (standard library only: it also runs as a Ray task on another
    node, pickled by value). Logs go to the run dir; a ``STOP_FILE`` appearing there makes it
    SIGTERM the trainer and wait. ``wrap_root``: run inside that etcc checkout's workspace."""
    import signal as _signal
    import socket as _socket
    import subprocess as _sp
    import sys as _sys
    import time as _time
    from pathlib import Path as _P
    rdp, node = _P(rd), _socket.gethostname()
    if check_file and not _P(check_file).exists():
        return {"rc": 255, "node": node, "error": f"{check_file} is not visible on node {node}: "
                "the Ray backend needs the sweep dir on a filesystem shared by every node"}
    rdp.mkdir(parents=True, exist_ok=True)
    argv = [_sys.executable if a == PY_TOKEN else a for a in argv]
    if wrap_root:
        argv = ["bash", "-c", 'source "$0/.venv/bin/activate" && source "$0/install/setup.bash" '
                '&& cd "$0" && exec "$@"', wrap_root, *argv]
    t0 = _time.time()
    with open(rdp / LOG_OUT, "ab") as out, open(rdp / LOG_ERR, "ab") as err:
        for fh in (out, err):
            fh.write(f"\n=== {_time.strftime('%F %T')} on {node}: {argv}\n".encode())
            fh.flush()
        proc = _sp.Popen(argv, cwd=cwd, stdout=out, stderr=err, stdin=_sp.DEVNULL,
                         start_new_session=True, preexec_fn=_pdeathsig)
        stop = rdp / STOP_FILE
        termed = 0.0
        while proc.poll() is None:
            if stop.exists() and not termed:
                proc.send_signal(_signal.SIGTERM)
                termed = _time.time()
            if termed and stop.exists() and stop.read_text().strip() == "kill":
                proc.kill()
            _time.sleep(0.2)
    rec = {"start": t0, "end": _time.time(), "rc": proc.returncode, "node": node}
    _append_times(rdp, rec)
    return rec


class Runner:
    """The scheduler: starts runs up to the limit, tracks them, forwards SIGTERM."""

    def __init__(self, sweep: Sweep, index: Index, todo: list, limit: int, interval: float,
                 out=None):
        self.sweep, self.index, self.todo, self.limit = sweep, index, list(todo), limit
        self.interval, self.out = interval, out or sys.stdout
        self.results = {}       # name -> (status, note)
        self.stopping = 0       # 1: SIGTERM sent, 2: killed
        self.signame = ""
        self.t0 = time.time()

    def say(self, text: str) -> None:
        self.out.write(f"etcc sweep: {text}\n")
        self.out.flush()

    def on_signal(self, signum, _frame) -> None:
        self.stopping += 1
        self.signame = self.signame or signal.Signals(signum).name
        self.stop_all(kill=self.stopping > 1)

    def finish(self, spec: RunSpec, rec: dict) -> None:
        rd = self.sweep.sweep_dir / spec.name
        self.index.refresh(spec)
        rc = rec.get("rc")
        state, why = run_state(spec, rd)
        summ = _read_yaml(rd / "summary.yaml") if spec.trainer == "train" else None
        stopped_by = summ.get("stopped_by") if isinstance(summ, dict) else None
        log = str(rd / LOG_ERR)
        if rc == 0 and state == "done":
            status, note = "done", why
        elif rc == 0 and stopped_by in ("SIGTERM", "SIGINT"):
            status, note = "stopped", f"stopped by {stopped_by}, checkpointed: a re-run resumes it"
        elif self.stopping and rc in (0, -signal.SIGTERM, -signal.SIGKILL, 143, 137):
            status, note = "stopped", (f"stopped (exit {rc}): a re-run continues it"
                                       + (" from its last checkpoint"
                                          if spec.trainer == "train" else ""))
        else:
            last = rec.get("error") or _last_line(rd / LOG_ERR) or "(no stderr)"
            status = "failed"
            note = (f"exit code {rc}, last stderr line: {last}, log: {log}" if rc != 0 else
                    f"exit code 0 but not finished ({why or 'no summary'}), log: {log}")
        self.results[spec.name] = (status, note)
        self.index.set(spec.name, status=status, exit_code=rc, log=f"{spec.name}/{LOG_ERR}",
                       node=rec.get("node"))
        took = fmt_s(rec.get("end", time.time()) - rec.get("start", time.time()))
        shown = status.upper() if status == "failed" else status
        self.say(f"{shown} {spec.name} after {took}: {note}")

    def progress(self, trackers) -> None:
        n_done = sum(1 for s, _ in self.results.values())
        total = len(self.todo) + len(self.results) + len(trackers)
        for tr in trackers:
            self.say(f"[{n_done}/{total} ended] {tr.line()}")

    def start_msg(self, spec: RunSpec, state: str, why: str) -> None:
        self.say(f"start {spec.name} ({state}{': ' + why if why else ''})")


class LocalRunner(Runner):
    """Each run a subprocess of this process (its own session: a terminal's Ctrl-C reaches only
    the sweep, which forwards one SIGTERM)."""

    def run(self) -> None:
        self.running = {}   # name -> (spec, Popen, tracker, t0, log files)
        last = time.time()
        while (self.todo and not self.stopping) or self.running:
            while self.todo and not self.stopping and len(self.running) < self.limit:
                spec = self.todo.pop(0)
                rd = self.sweep.sweep_dir / spec.name
                state, why = run_state(spec, rd)
                argv = build_argv(spec, rd, state, sys.executable)
                rd.mkdir(parents=True, exist_ok=True)
                out, err = open(rd / LOG_OUT, "ab"), open(rd / LOG_ERR, "ab")
                for fh in (out, err):
                    fh.write(f"\n=== {time.strftime('%F %T')} {shlex.join(argv)}\n".encode())
                    fh.flush()
                proc = subprocess.Popen(argv, stdout=out, stderr=err, stdin=subprocess.DEVNULL,
                                        start_new_session=True, preexec_fn=_pdeathsig)
                self.running[spec.name] = (spec, proc, Tracker(spec, rd), time.time(), (out, err))
                self.index.set(spec.name, status="running", log=f"{spec.name}/{LOG_ERR}",
                               node=socket.gethostname())
                self.start_msg(spec, state, why)
            for name in list(self.running):
                spec, proc, _, t0, files = self.running[name]
                if proc.poll() is None:
                    continue
                for fh in files:
                    fh.close()
                rec = {"start": t0, "end": time.time(), "rc": proc.returncode,
                       "node": socket.gethostname()}
                _append_times(self.sweep.sweep_dir / name, rec)
                del self.running[name]
                self.finish(spec, rec)
            if time.time() - last >= self.interval and self.running:
                self.progress([r[2] for r in self.running.values()])
                last = time.time()
            time.sleep(0.1)

    def stop_all(self, kill: bool = False) -> None:
        procs = [r[1] for r in getattr(self, "running", {}).values() if r[1].poll() is None]
        if procs:
            self.say(f"{self.signame}: {'killing' if kill else 'SIGTERM to'} {len(procs)} "
                     f"running trainer(s)" + ("" if kill else ", waiting for them to checkpoint "
                                              "(a second Ctrl-C kills them)"))
        for p in procs:
            try:
                p.send_signal(signal.SIGKILL if kill else signal.SIGTERM)
            except ProcessLookupError:
                pass


class RayRunner(Runner):
    def __init__(self, *a, address: str, num_cpus: int | None, **k):
        super().__init__(*a, **k)
        self.address, self.num_cpus = address, num_cpus

    def connect(self):
        try:
            import ray
        except ImportError:
            raise UsageError("--backend ray needs Ray, an optional extra: ./etcc setup --with ray "
                             "(requirements-ray.in)") from None
        import ray.cloudpickle
        ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])   # workers need no etcc
        self.owns_ray = not ray.is_initialized()
        if not self.owns_ray:           # a caller (a test, a notebook) connected already
            self.say("using the Ray instance this process is connected to")
        elif self.address == "local":   # a throw-away instance on this machine, loopback only
            ray.init(address="local", num_cpus=self.num_cpus or os.cpu_count(),
                     include_dashboard=False,
                     _node_ip_address="127.0.0.1", log_to_driver=False,
                     configure_logging=False)
        else:
            ray.init(address=self.address, log_to_driver=False, configure_logging=False)
        cpus = int(ray.cluster_resources().get("CPU", 1))
        return ray, cpus

    def run(self) -> None:
        ray, _ = self.ray, self.cluster_cpus
        task = ray.remote(run_task)
        last = time.time()
        pending = self.pending = {}      # ref -> (spec, tracker, t0)
        try:
            while (self.todo and not self.stopping) or pending:
                while self.todo and not self.stopping and len(pending) < self.limit:
                    spec = self.todo.pop(0)
                    rd = (self.sweep.sweep_dir / spec.name).resolve()
                    state, why = run_state(spec, rd)
                    # train/dagger: the node's workspace python; a command: {python} is the
                    # interpreter of the Ray worker that runs it
                    command = spec.trainer == "command"
                    argv = build_argv(spec, rd, state, PY_TOKEN if command else "python")
                    rd.mkdir(parents=True, exist_ok=True)
                    (rd / STOP_FILE).unlink(missing_ok=True)
                    wrap = "" if command else str(self.sweep.etcc_root)
                    ref = task.options(num_cpus=spec.threads, name=spec.name,
                                       max_retries=0).remote(   # a re-run resumes, not Ray
                        argv, str(rd), str(self.sweep.etcc_root), str(self.index.path.resolve()),
                        wrap)
                    pending[ref] = (spec, Tracker(spec, rd), time.time())
                    self.index.set(spec.name, status="running", log=f"{spec.name}/{LOG_ERR}")
                    self.start_msg(spec, state, why)
                if pending:
                    done, _ = ray.wait(list(pending), num_returns=1, timeout=0.5)
                    for ref in done:
                        spec, _, t0 = pending.pop(ref)
                        try:
                            rec = ray.get(ref)
                        except Exception as e:   # a lost node, a worker crash
                            rec = {"rc": 254, "start": t0, "end": time.time(),
                                   "error": f"Ray task failed: {type(e).__name__}: "
                                            f"{' '.join(str(e).split())[:200]}"}
                        self.finish(spec, rec)
                if time.time() - last >= self.interval and pending:
                    self.progress([tr for _, tr, _ in pending.values()])
                    last = time.time()
        finally:
            if self.owns_ray:
                ray.shutdown()

    def stop_all(self, kill: bool = False) -> None:
        names = [spec.name for spec, _, _ in list(getattr(self, "pending", {}).values())]
        if names:
            self.say(f"{self.signame}: {'killing' if kill else 'SIGTERM to'} {len(names)} "
                     f"running trainer(s) (via {STOP_FILE} in their run dirs)")
        for n in names:
            (self.sweep.sweep_dir / n / STOP_FILE).write_text("kill" if kill else "term")


# ---- command line -------------------------------------------------------------------------------
def summary_table(sweep: Sweep, index: Index, results: dict) -> str:
    rows = [("run", "trainer", "status", "episodes", "success", "validation", "note")]
    for spec in sweep.runs:
        r = index.runs[spec.name]
        st, note = results.get(spec.name, (r["status"], ""))
        succ = r.get("success_last100")
        val = (r.get("validation") or {}).get("value")
        rows.append((spec.name, spec.trainer, st,
                     "-" if r.get("episodes") is None else str(r["episodes"]),
                     "-" if succ is None else f"{100 * succ:.0f} %",
                     "-" if val is None else f"{val:.3f}", note if st != "done" else ""))
    w = [max(len(r[i]) for r in rows) for i in range(len(rows[0]) - 1)]
    return "\n".join(("  ".join(c.ljust(w[i]) for i, c in enumerate(r[:-1])) + "  "
                      + r[-1]).rstrip() for r in rows)


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        return _main(argv)
    except UsageError as e:
        print(f"etcc sweep: error: {e}", file=sys.stderr)
        return 2


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="etcc sweep", description=__doc__.split("\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog="The sweep file's format: docs/training.md, 'Sweeps', and "
                                       "this module's docstring.")
    p.add_argument("file", help="sweep YAML (e.g. config/sweeps/paper.yaml)")
    p.add_argument("--max-concurrent", type=int, metavar="N",
                   help="runs at once (default: cores // threads; with Ray: the cluster's CPUs "
                        "// threads)")
    p.add_argument("--backend", choices=["local", "ray"], default="local")
    p.add_argument("--address", help="Ray: HEAD:6379 of a running cluster, or 'local' for a "
                                     "throw-away instance on this machine (127.0.0.1)")
    p.add_argument("--ray-num-cpus", type=int, metavar="N",
                   help="CPUs of the --address local instance (default: this machine's)")
    p.add_argument("--sweep-dir", help="override the file's sweep_dir")
    p.add_argument("--only", action="append", default=[], metavar="GLOB",
                   help="only the runs whose name matches (repeatable), e.g. 'rotation_*_s0'")
    p.add_argument("--interval", type=float, default=60.0,
                   help="seconds between progress lines (default 60)")
    p.add_argument("--dry-run", action="store_true", help="list what would start, resume and "
                                                          "skip, and exit")
    p.add_argument("--export", metavar="DIR",
                   help="run nothing: copy the sweep's finished runs (policy, small logs) and "
                        "an index into DIR, e.g. policies/sweeps/NAME, to commit")
    p.add_argument("--force", action="store_true",
                   help="with --export: replace runs that DIR already holds")
    return p


def _check_args(p: argparse.ArgumentParser, a) -> None:
    if not a.interval > 0:
        p.error("--interval must be > 0")
    if a.force and not a.export:
        p.error("--force is for --export (a sweep itself continues its runs, it never deletes)")
    if a.export and a.dry_run:
        p.error("--export runs nothing: drop --dry-run")
    if a.max_concurrent is not None and a.max_concurrent < 1:
        p.error("--max-concurrent must be >= 1")
    if a.backend == "ray" and not a.address:
        p.error("--backend ray needs --address HEAD:6379 (or --address local)")
    if a.backend == "local" and (a.address or a.ray_num_cpus):
        p.error("--address/--ray-num-cpus are for --backend ray")
    if a.backend == "ray":       # before anything else: the one-line answer when Ray is missing
        try:
            import ray  # noqa: F401
        except ImportError:
            raise UsageError("--backend ray needs Ray, an optional extra: ./etcc setup --with "
                             "ray (requirements-ray.in)") from None


def _print_dry_run(plan, sd: Path) -> int:
    for r, state, why in plan:
        print(f"{r.name}: {'skip' if state == 'done' else state}{' (' + why + ')' if why else ''}")
        if state != "done":
            print("    " + shlex.join(build_argv(r, sd / r.name, state, "python")))
    return 0


def _print_export(sd: Path, dest: Path, only, force: bool) -> int:
    names, notes = export_sweep(sd, dest, only, force)
    for n in notes:
        print(f"etcc sweep: export: {n}")
    print(f"etcc sweep: exported {len(names)} run(s) of {sd} to {dest} (index "
          f"{dest / SWEEP_INDEX}): {', '.join(names)}")
    return 0


def _lock_sweep_dir(sd: Path):
    """An exclusive lock on the sweep dir (the open file: keep it until the sweep ends)."""
    import fcntl
    lock = open(sd / "sweep.lock", "w")
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        raise UsageError(f"{sd}: another etcc sweep is running on this sweep dir") from None
    return lock


def _mark_plan(index: "Index", plan):
    """Index every planned run as done or pending; returns (runs to do, skip lines)."""
    todo, skipped = [], []
    for r, state, why in plan:
        index.refresh(r)
        if state == "done":
            index.runs[r.name]["status"] = "done"
            skipped.append(f"etcc sweep: skip {r.name}: {why}")
        else:
            index.runs[r.name]["status"] = "pending"
            todo.append(r)
    index.write()
    return todo, skipped


def _make_runner(a, sweep: "Sweep", index: "Index", todo):
    """The local or Ray runner, with its limit of runs at once (``--max-concurrent``, the sweep
    file's, or the cores (cluster CPUs) // the runs' threads)."""
    threads = max([r.threads for r in todo] or [1])
    if a.backend == "ray":
        runner = RayRunner(sweep, index, todo, 1, a.interval, address=a.address,
                           num_cpus=a.ray_num_cpus)
        if todo:
            runner.ray, runner.cluster_cpus = runner.connect()
        limit = a.max_concurrent or sweep.max_concurrent or max(
            1, getattr(runner, "cluster_cpus", 1) // threads)
    else:
        limit = a.max_concurrent or sweep.max_concurrent or max(1, (os.cpu_count() or 1) // threads)
        runner = LocalRunner(sweep, index, todo, limit, a.interval)
    runner.limit = limit
    return runner


def _run_forwarding_signals(runner, todo) -> None:
    """Run the runs; SIGINT/SIGTERM go to ``runner.on_signal`` meanwhile."""
    old = {}
    for sig in (signal.SIGINT, signal.SIGTERM):
        old[sig] = signal.signal(sig, runner.on_signal)
    try:
        if todo:
            runner.run()
    finally:
        for sig, h in old.items():
            signal.signal(sig, h)


def _report(sweep: "Sweep", index: "Index", runner, plan) -> int:
    """The summary table and the exit status (130/143 interrupted, 1 a run failed, else 0)."""
    for r, state, _ in plan:
        if r.name not in runner.results and state != "done" and runner.stopping:
            runner.results[r.name] = ("pending", "not started (interrupted)")
            index.runs[r.name]["status"] = "pending"
    index.write()
    print("etcc sweep: summary (" + fmt_s(time.time() - runner.t0) + f"; index {index.path})")
    print(summary_table(sweep, index, runner.results))
    failed = [n for n, (s, _) in runner.results.items() if s == "failed"]
    if failed:
        print(f"etcc sweep: {len(failed)} run(s) failed: {', '.join(failed)}", file=sys.stderr)
    if runner.stopping:
        return 130 if runner.signame == "SIGINT" else 143
    return 1 if failed else 0


def _main(argv) -> int:
    p = _parser()
    a = p.parse_args(argv)
    _check_args(p, a)
    sweep = load_sweep(a.file, a.sweep_dir, a.backend)
    runs = [r for r in sweep.runs if not a.only or any(fnmatch.fnmatch(r.name, g) for g in a.only)]
    if not runs:
        raise UsageError(f"--only {' '.join(a.only)}: matches none of the {len(sweep.runs)} runs")
    sd = sweep.sweep_dir
    if a.export:
        return _print_export(sd, Path(a.export), a.only, a.force)
    plan = [(r, *run_state(r, sd / r.name)) for r in runs]
    if a.dry_run:
        return _print_dry_run(plan, sd)
    sd.mkdir(parents=True, exist_ok=True)
    lock = _lock_sweep_dir(sd)
    try:
        index = Index(sweep, a.backend)
        todo, skipped = _mark_plan(index, plan)
        runner = _make_runner(a, sweep, index, todo)
        print(f"etcc sweep: {len(runs)} runs in {sd} ({len(runs) - len(todo)} finished, "
              f"{len(todo)} to run), at most {runner.limit} at once, backend {a.backend}"
              + (f" at {a.address}" if a.backend == "ray" else ""))
        for line in skipped:
            print(line)
        sys.stdout.flush()
        _run_forwarding_signals(runner, todo)
        return _report(sweep, index, runner, plan)
    finally:
        lock.close()


if __name__ == "__main__":
    sys.exit(main())
