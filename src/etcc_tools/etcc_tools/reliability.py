"""`etcc reliability`: the reliability report, benchmarks/reliability.md and .json.

1. Safety figures (etcc_tools.safety, simulator in real time): last valid pose -> zero command;
   e-stop -> every robot stopped; an agent killed with SIGKILL -> its robot stopped, by the
   simulator's command timeout and by the cmd_watchdog on a robot without one.
2. Loss vs performance (etcc_tools.multihost): every agent on its own emulated host (network
   namespaces), what the agents send dropped with probability p and delayed 20 ms; per setting
   `--trials` rotation episodes (N = 5, scripted controller, seeds 0..trials-1): success, E, C
   (estimates sent, from the bag), the share of sent estimates used in their round, with the
   Fast DDS profile config/dds/fastdds_lossy.xml, and (`--default-dds-trials`) with Fast DDS as
   shipped.

Every figure in the report names this command and its arguments. The full run (default sizes)
writes benchmarks/, and replacing the committed report there needs ``--force``; any other run
writes its report next to its bags in ``out/reliability/<time>/``. A progress line after each
measurement and trial gives an ETA from the work done so far (``WorkProgress``).
"""
from __future__ import annotations

import argparse
import datetime as _dt
import json
import os
import platform
import statistics
import sys
import time
from pathlib import Path

STOPS_MARK = "## Stops on every way out"   # section written from tests/test_safety_stops.py runs

DEFAULTS = {"trials": 3, "default_dds_trials": 1, "losses": (0.0, 0.1, 0.2, 0.3), "delay": 0.02,
            "n_agents": 5}
#: Relative cost of one item, in seconds of the committed run (benchmarks/reliability.json,
#: 2 cores: 1690 s = 4 safety measurements of about 23 s + loss trials of 70-96 s with the lossy
#: profile and 65-257 s, mean 132 s, with Fast DDS as shipped). Only the ratios matter: the ETA
#: scales them by the time the finished items took on this machine.
WORK_SAFETY, WORK_TRIAL = 23.0, {"lossy": 90.0, "default": 132.0}


def _fmt_s(s: float) -> str:
    return f"{s / 60:.1f} min" if s >= 90 else f"{s:.0f} s"


class WorkProgress:
    """One progress line per finished item of a known list: its time, the elapsed time, the share
    of the work done and an ETA = elapsed / work done x work left (an item's work is its expected
    relative cost, so a slow machine or a loaded one scales every estimate alike)."""

    def __init__(self, prog: str, works, clock=time.monotonic, out=None):
        self.prog, self.works, self.clock = prog, [float(w) for w in works], clock
        self.out = out
        self.total = sum(self.works) or 1.0
        self.k, self.done_work = 0, 0.0
        self.t0 = self.t_last = clock()

    def eta_s(self) -> float | None:
        """Seconds left, from the work done so far (None before the first item ends)."""
        if not self.done_work:
            return None
        return (self.clock() - self.t0) / self.done_work * (self.total - self.done_work)

    def finished(self, label: str) -> str:
        """The next item (in order) has finished: print and return its progress line."""
        now = self.clock()
        self.done_work += self.works[self.k]
        self.k += 1
        secs, self.t_last = now - self.t_last, now
        left = self.eta_s()
        eta = "done" if self.k == len(self.works) else f"ETA {_fmt_s(left)}"
        line = (f"{self.prog}: [{self.k}/{len(self.works)}] {label}: {secs:.0f} s; "
                f"{_fmt_s(now - self.t0)} elapsed, {100 * self.done_work / self.total:.0f} % of "
                f"the work, {eta}")
        print(line, file=self.out or sys.stdout, flush=True)
        return line


def _mean(xs):
    xs = [x for x in xs if x is not None]
    return None if not xs else statistics.fmean(xs)


def _sd(xs):
    xs = [x for x in xs if x is not None]
    return None if len(xs) < 2 else statistics.stdev(xs)


def summarize(rows: list[dict]) -> dict:
    ok = [r for r in rows if r.get("ok")]
    return {"trials": len(rows), "completed": len(ok),
            "success_rate": None if not ok else sum(r["success"] for r in ok) / len(ok),
            "E_deg_mean": _mean([r["E_deg"] for r in ok]),
            "E_deg_sd": _sd([r["E_deg"] for r in ok]),
            "C_mean": _mean([r["C"] for r in ok]), "C_sd": _sd([r["C"] for r in ok]),
            "used_fraction_mean": _mean([r["used_fraction"] for r in ok]),
            "R_c_mean": _mean([r["R_c"] for r in ok]),
            "measured_loss_mean": _mean([r.get("measured_loss") for r in ok]),
            "wall_s_mean": _mean([r["wall_s"] for r in rows])}


def _f(x, fmt="{:.2f}", none="n/a"):
    return none if x is None else fmt.format(x)


def markdown(doc: dict) -> str:
    cmd = doc["command"]
    L = ["# Reliability report", "",
         f"Regenerate: `{cmd}` (took {doc['took_s'] / 60:.0f} min). Machine: {doc['machine']}. "
         f"Date: {doc['date']}.", "",
         "Every number below was produced by that command on that machine; the JSON next to this "
         "file holds every sample.", ""]
    s = doc.get("safety")
    if s:
        L += ["## Safety figures", "",
              "Simulator in real time (x1), rotation task, scripted controller, agents with their "
              "default deadlines; a probe node on the same machine timestamps what it "
              "receives.", "",
              "| figure | samples | min | median | max | result |", "|---|---|---|---|---|---|"]

        def row(name, st, result):
            if not st or not st.get("n"):
                L.append(f"| {name} | 0 | | | | {result} |")
            else:
                L.append(f"| {name} | {st['n']} | {st['min']:.3f} s | {st['median']:.3f} s | "
                         f"{st['max']:.3f} s | {result} |")
        sp = s.get("stale_pose")
        if sp and "error" not in sp:   # a failed one: its error below
            row("last valid pose -> zero cmd_vel (wall)", sp["pose_to_zero_wall_s"],
                "all stopped" if sp["all_stopped"] else "NOT all stopped")
        es = s.get("estop")
        if es and "error" not in es:   # a failed one: its error below
            row("e-stop -> every robot commanded zero (wall)", es["cmd_zero_all_wall_s"], "")
            row("e-stop -> every robot at rest (sim time)", es["at_rest_all_sim_s"], "")
        cs = s.get("crash_sim_timeout")
        if cs and "error" not in cs:   # a failed one: its error below
            row("agent SIGKILLed -> robot at rest, simulator cmd_timeout 0.5 s (sim time)",
                cs["kill_to_rest_sim_s"], "all stopped" if cs["all_stopped"] else "NOT all stopped")
        cw = s.get("crash_watchdog")
        if cw and "error" not in cw:   # a failed one: its error below
            row("agent SIGKILLed -> watchdog's zero cmd_vel, no timeout on the robot (wall)",
                cw["kill_to_zero_cmd_wall_s"], "")
            row("agent SIGKILLed -> robot at rest, cmd_watchdog 0.5 s, no timeout on the robot "
                "(sim time)",
                cw["kill_to_rest_sim_s"], "all stopped" if cw["all_stopped"] else "NOT all stopped")
            still = (cw.get('control_moving_3s_after')
                     or 'none (blocked by the payload or a robot)')
            L += ["", f"Control (same run, a robot without the watchdog, its agent killed too): "
                  f"last command still in force 3 s after the kill for "
                  f"{cw['control_left_driving'] or 'none'}, "
                  f"still moving: {still}"
                  + (": without a watchdog a TurtleBot3 keeps executing it."
                     if cw["control_left_driving"] else ".")]
        for key in ("crash_sim_timeout", "crash_watchdog"):
            if s.get(key) and s[key].get("not_moving_at_kill"):
                L += ["", f"{key}: {s[key]['not_moving_at_kill']} stood still when killed; "
                      "left out of the time-to-rest figure (they ended stopped too)."]
        if cw and cw.get("pushed_after_zero"):
            L += ["", "crash_watchdog: pushed after their zero command (by what): "
                  f"{cw['pushed_after_zero']}; counted as stopped with zero in force."]
        for key in ("stale_pose", "estop", "crash_sim_timeout", "crash_watchdog"):
            if s.get(key) and s[key].get("error"):
                L += ["", f"**{key}: measurement failed:** {s[key]['error']}"]
        L += ["", "Set-ups: " + "; ".join(f"{k}: {v['setup']}" for k, v in s.items()
                                          if v and "setup" in v), ""]
    lt = doc.get("loss_table")
    if lt:
        L += ["## Packet loss vs performance", "",
              f"Every agent on its own host (Linux network namespace, veth link, switch: "
              f"{lt['switch']}); what an agent host sends is dropped with probability *loss* and "
              f"delayed {lt['delay_s'] * 1000:g} ms (netem semantics on its interface); the "
              "simulator's mocap stream is not impaired. Rotation, N = "
              f"{lt['n_agents']}, scripted controller (it does not use the estimates: E and "
              "success show that the robots keep working, C and the used share show what loss "
              "does to the consensus), simulator in lockstep, agent deadlines "
              f"{lt['agent_timeouts']}. E is the final |yaw error|; C the estimates sent (bag); "
              "*used* the share of sent estimates that arrived in their round.", ""]
        for prof, title in (("lossy",
                             "Fast DDS profile config/dds/fastdds_lossy.xml (20 ms heartbeats)"),
                            ("default", "Fast DDS as shipped (3 s heartbeats)")):
            sets = [x for x in lt["settings"] if x["dds"] == prof]
            if not sets:
                continue
            L += [f"### {title}", "",
                  "| loss | trials | success | E [deg] mean (sd) | C mean (sd) | used | R_c "
                  "| dropped by the switch | wall per trial |",
                  "|---|---|---|---|---|---|---|---|---|"]
            for x in sets:
                m = x["summary"]
                L.append(f"| {x['loss']:.0%} | {m['completed']}/{m['trials']} | "
                         f"{_f(m['success_rate'], '{:.0%}')} | "
                         f"{_f(m['E_deg_mean'])} ({_f(m['E_deg_sd'])}) | "
                         f"{_f(m['C_mean'], '{:.0f}')} "
                         f"({_f(m['C_sd'], '{:.0f}')}) | {_f(m['used_fraction_mean'], '{:.1%}')} | "
                         f"{_f(m['R_c_mean'], '{:.3f}')} | "
                         f"{_f(m['measured_loss_mean'], '{:.1%}')} | "
                         f"{_f(m['wall_s_mean'], '{:.0f}')} s |")
            L.append("")
        if lt.get("notes"):
            L += ["Notes:", ""] + [f"- {n}" for n in lt["notes"]] + [""]
    return "\n".join(L)


def _parse(argv):
    """The options, checked: a wrong one is one line (ap.error: exit 2) before anything runs."""
    import math

    ap = argparse.ArgumentParser(prog="etcc reliability", description=__doc__.split("\n\n")[0])
    ap.add_argument("--trials", type=int, default=DEFAULTS["trials"],
                    help="episodes per loss setting (default 3)")
    ap.add_argument("--default-dds-trials", type=int, default=DEFAULTS["default_dds_trials"],
                    help="episodes per loss setting with Fast DDS as shipped (0: skip; default 1)")
    ap.add_argument("--losses", default=",".join(f"{x:g}" for x in DEFAULTS["losses"]),
                    help="comma-separated drop probabilities in [0, 1) (default 0,0.1,0.2,0.3)")
    ap.add_argument("--delay", type=float, default=DEFAULTS["delay"], help="seconds (default 0.02)")
    ap.add_argument("--n-agents", type=int, default=DEFAULTS["n_agents"],
                    help="rotation team size of the loss trials (default 5)")
    ap.add_argument("--out", default=None,
                    help="folder for reliability.md/.json (default: benchmarks/ for the full run "
                         "with default sizes, the run's --work folder for any other); a report "
                         "already there needs --force")
    ap.add_argument("--force", action="store_true",
                    help="replace the reliability.md/.json already in --out")
    ap.add_argument("--work", default="out/reliability", help="bags and logs (in <work>/<time>/)")
    ap.add_argument("--skip-safety", action="store_true")
    ap.add_argument("--skip-loss", action="store_true")
    a = ap.parse_args(argv)
    if a.skip_safety and a.skip_loss:
        ap.error("--skip-safety and --skip-loss together: nothing to measure")
    if a.trials < 1:
        ap.error(f"--trials {a.trials}: must be at least 1 (--skip-loss skips the loss table)")
    if a.default_dds_trials < 0:
        ap.error(f"--default-dds-trials {a.default_dds_trials}: must be 0 (skip) or more")
    losses = []
    for x in a.losses.split(","):
        try:
            p = float(x)
        except ValueError:
            ap.error(f"--losses {a.losses}: {x.strip()!r} is not a number")
        if not 0.0 <= p < 1.0:
            ap.error(f"--losses {a.losses}: {x.strip()} is outside [0, 1)")
        losses.append(p)
    a.losses = losses
    if not (math.isfinite(a.delay) and 0.0 <= a.delay <= 1.0):
        ap.error(f"--delay {a.delay:g}: must be between 0 and 1 s")
    from etcc_agent.core.task import load_task
    team = load_task("rotation").team
    if not team.n_min <= a.n_agents <= team.n_max:
        ap.error(f"--n-agents {a.n_agents}: outside rotation's {team.n_min}..{team.n_max}")
    a.full = (a.trials == DEFAULTS["trials"]
              and a.default_dds_trials == DEFAULTS["default_dds_trials"]
              and tuple(a.losses) == DEFAULTS["losses"] and a.delay == DEFAULTS["delay"]
              and a.n_agents == DEFAULTS["n_agents"] and not a.skip_safety and not a.skip_loss)
    return ap, a


def default_out(a, root: Path, work: Path) -> Path:
    """benchmarks/ for the full run (default sizes: what benchmarks/reliability.md holds); any other
    run writes into its own work folder, so a small trial never lands on the committed report."""
    return root / "benchmarks" if a.full else work


SAFETY_KEYS = ("stale_pose", "estop", "crash_sim_timeout", "crash_watchdog")


def plan(a, with_loss: bool = True) -> list[tuple[str, float]]:
    """The items this run measures, in order, with their relative work (WORK_*)."""
    items = [] if a.skip_safety else [(f"safety: {k}", WORK_SAFETY) for k in SAFETY_KEYS]
    if not a.skip_loss and with_loss:
        for prof, trials in (("lossy", a.trials), ("default", a.default_dds_trials)):
            items += [(f"loss {loss:.0%}, dds {prof}, trial {i + 1}/{trials}",
                       WORK_TRIAL[prof] * a.n_agents / DEFAULTS["n_agents"])
                      for loss in a.losses for i in range(trials)]
    return items


def loss_table(a, work: Path, say, prog: WorkProgress) -> dict:
    """The loss-vs-performance trials (every agent on its own network namespace)."""
    from etcc_tools import multihost, netns
    netns.cleanup_stale()
    settings = []
    switch = None
    for prof, trials in (("lossy", a.trials), ("default", a.default_dds_trials)):
        for loss in a.losses:
            rows = []
            for i in range(trials):
                label = f"loss {loss:.0%}, dds {prof}, trial {i + 1}/{trials}"
                say(f"{label} ...")
                row = multihost.run_trial(work / "loss" / f"{prof}_{int(loss * 100)}_{i}", loss,
                                          a.delay, seed=i, n_agents=a.n_agents, dds=prof)
                switch = row.get("switch", switch)
                row.pop("switch_stats", None)
                rows.append(row)
                say(f"  -> ok={row.get('ok')} success={row.get('success')} "
                    f"E_deg={row.get('E_deg')} "
                    f"C={row.get('C')} used={row.get('used_fraction')} wall={row.get('wall_s')} s")
                prog.finished(label)
            if rows:
                settings.append({"loss": loss, "dds": prof, "summary": summarize(rows),
                                 "rows": rows})
    notes = []
    if switch == "hub":
        notes.append("This kernel has no sch_netem (`tc qdisc add ... netem` fails: 'Specified "
                     "qdisc kind is unknown'), so the switch is etcc_tools.netns' user-space hub, "
                     "which drops and delays frames with netem's semantics; on a kernel with "
                     "netem the same code uses a kernel bridge and `tc netem` on each agent "
                     "host's interface.")
    notes.append("Reliable topics (link requests, estimates, telemetry, cmd_vel) retransmit what "
                 "was lost; in lockstep the simulator waits for every telemetry, so loss costs "
                 "wall time but the agents' own deadlines decide what arrives in time.")
    return {"switch": switch, "delay_s": a.delay, "n_agents": a.n_agents,
            "agent_timeouts": multihost.AGENT_TIMEOUTS, "settings": settings, "notes": notes}


def main(argv=None) -> int:
    ap, a = _parse(argv)
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    root = Path(os.environ.get("ETCC_ROOT", Path.cwd()))
    work = (root / a.work / _dt.datetime.now().strftime("%Y%m%d-%H%M%S")).resolve()
    out = (root / a.out).resolve() if a.out else default_out(a, root, work).resolve()
    have = [f for f in ("reliability.md", "reliability.json") if (out / f).exists()]
    if have and not a.force:
        ap.error(f"{out} already holds {', '.join(have)}: add --force to replace them, or give "
                 "another --out")
    args = " ".join(argv if argv is not None else sys.argv[1:])
    t0 = time.monotonic()
    try:
        load = os.getloadavg()[0]
    except OSError:
        load = float("nan")
    doc = {"command": f"./etcc reliability {args}".strip(),
           "date": _dt.datetime.now().isoformat(timespec="minutes"),
           "machine": f"{platform.machine()}, {os.cpu_count()} cores, "
                      f"load average {load:.1f} at start, Linux {platform.release()}"}

    def say(text):
        print(f"etcc reliability: {text}", flush=True)

    loss_ok, why = True, ""
    if not a.skip_loss:
        from etcc_tools import netns
        loss_ok, why = netns.available()
        if not loss_ok:   # said now, so that the plan and its ETA leave the trials out
            say(f"loss table skipped: {why}")
    items = plan(a, with_loss=loss_ok)
    prog = WorkProgress("etcc reliability", [w for _, w in items])
    say(f"{len(items)} measurements and trials (about {_fmt_s(sum(w for _, w in items))} on the "
        f"2-core machine of the committed report); a progress line after each, the ETA from the "
        f"work done so far; report -> {out}")
    if not a.skip_safety:
        from etcc_tools import safety
        doc["safety"] = {}
        for key, fn in (("stale_pose", lambda d: safety.measure_stale_pose(d)),
                        ("estop", lambda d: safety.measure_estop(d)),
                        ("crash_sim_timeout", lambda d: safety.measure_crash(d, watchdog=False)),
                        ("crash_watchdog", lambda d: safety.measure_crash(d, watchdog=True))):
            say(f"safety: {key} ...")
            try:
                doc["safety"][key] = fn(work / "safety" / key)
            except Exception as e:   # a failed measurement is written down, not hidden
                doc["safety"][key] = {"error": f"{type(e).__name__}: {e}"}
            shown = {k: v for k, v in doc['safety'][key].items() if k != 'samples'}
            say(f"safety: {key}: {json.dumps(shown)}")
            prog.finished(f"safety: {key}")
    if not a.skip_loss:
        doc["loss_table"] = loss_table(a, work, say, prog) if loss_ok else {"skipped": why}
    doc["took_s"] = round(time.monotonic() - t0, 1)
    out.mkdir(parents=True, exist_ok=True)
    md = markdown(doc) + "\n"
    old = out / "reliability.md"
    if old.exists() and STOPS_MARK in old.read_text():   # measured by another command: kept as is
        md += "\n" + old.read_text()[old.read_text().index(STOPS_MARK):]
    (out / "reliability.json").write_text(json.dumps(doc, indent=1, default=str) + "\n")
    (out / "reliability.md").write_text(md)
    say(f"wrote {out / 'reliability.md'} and {out / 'reliability.json'} (bags and logs in {work})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
