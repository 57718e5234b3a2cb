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

Every figure in the report names this command and its arguments.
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
            "E_deg_mean": _mean([r["E_deg"] for r in ok]), "E_deg_sd": _sd([r["E_deg"] for r in ok]),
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
              "default deadlines; a probe node on the same machine timestamps what it receives.", "",
              "| figure | samples | min | median | max | result |", "|---|---|---|---|---|---|"]

        def row(name, st, result):
            if not st or not st.get("n"):
                L.append(f"| {name} | 0 | | | | {result} |")
            else:
                L.append(f"| {name} | {st['n']} | {st['min']:.3f} s | {st['median']:.3f} s | {st['max']:.3f} s | {result} |")
        sp = s.get("stale_pose")
        if sp:
            row("last valid pose -> zero cmd_vel (wall)", sp["pose_to_zero_wall_s"],
                "all stopped" if sp["all_stopped"] else "NOT all stopped")
        es = s.get("estop")
        if es:
            row("e-stop -> every robot commanded zero (wall)", es["cmd_zero_all_wall_s"], "")
            row("e-stop -> every robot at rest (sim time)", es["at_rest_all_sim_s"], "")
        cs = s.get("crash_sim_timeout")
        if cs:
            row("agent SIGKILLed -> robot at rest, simulator cmd_timeout 0.5 s (sim time)",
                cs["kill_to_rest_sim_s"], "all stopped" if cs["all_stopped"] else "NOT all stopped")
        cw = s.get("crash_watchdog")
        if cw:
            row("agent SIGKILLed -> watchdog's zero cmd_vel, no timeout on the robot (wall)",
                cw["kill_to_zero_cmd_wall_s"], "")
            row("agent SIGKILLed -> robot at rest, cmd_watchdog 0.5 s, no timeout on the robot (sim time)",
                cw["kill_to_rest_sim_s"], "all stopped" if cw["all_stopped"] else "NOT all stopped")
            L += ["", f"Control (same run, a robot without the watchdog, its agent killed too): "
                  f"last command still in force 3 s after the kill for {cw['control_left_driving'] or 'none'}, "
                  f"still moving: {cw.get('control_moving_3s_after') or 'none (blocked by the payload or a robot)'}"
                  + (": without a watchdog a TurtleBot3 keeps executing it." if cw["control_left_driving"] else ".")]
        for key in ("crash_sim_timeout", "crash_watchdog"):
            if s.get(key) and s[key].get("not_moving_at_kill"):
                L += ["", f"{key}: {s[key]['not_moving_at_kill']} stood still when killed; left out of "
                      "the time-to-rest figure (they ended stopped too)."]
        for key in ("stale_pose", "estop", "crash_sim_timeout", "crash_watchdog"):
            if s.get(key) and s[key].get("error"):
                L += ["", f"**{key}: measurement failed:** {s[key]['error']}"]
        L += ["", "Set-ups: " + "; ".join(f"{k}: {v['setup']}" for k, v in s.items() if v and "setup" in v), ""]
    lt = doc.get("loss_table")
    if lt:
        L += ["## Packet loss vs performance", "",
              f"Every agent on its own host (Linux network namespace, veth link, switch: "
              f"{lt['switch']}); what an agent host sends is dropped with probability *loss* and "
              f"delayed {lt['delay_s'] * 1000:g} ms (netem semantics on its interface); the simulator's "
              "mocap stream is not impaired. Rotation, N = "
              f"{lt['n_agents']}, scripted controller (it does not use the estimates: E and success "
              "show that the robots keep working, C and the used share show what loss does to the "
              "consensus), simulator in lockstep, agent deadlines "
              f"{lt['agent_timeouts']}. E is the final |yaw error|; C the estimates sent (bag); "
              "*used* the share of sent estimates that arrived in their round.", ""]
        for prof, title in (("lossy", "Fast DDS profile config/dds/fastdds_lossy.xml (20 ms heartbeats)"),
                            ("default", "Fast DDS as shipped (3 s heartbeats)")):
            sets = [x for x in lt["settings"] if x["dds"] == prof]
            if not sets:
                continue
            L += [f"### {title}", "",
                  "| loss | trials | success | E [deg] mean (sd) | C mean (sd) | used | R_c | dropped by the switch | wall per trial |",
                  "|---|---|---|---|---|---|---|---|---|"]
            for x in sets:
                m = x["summary"]
                L.append(f"| {x['loss']:.0%} | {m['completed']}/{m['trials']} | {_f(m['success_rate'], '{:.0%}')} | "
                         f"{_f(m['E_deg_mean'])} ({_f(m['E_deg_sd'])}) | {_f(m['C_mean'], '{:.0f}')} "
                         f"({_f(m['C_sd'], '{:.0f}')}) | {_f(m['used_fraction_mean'], '{:.1%}')} | "
                         f"{_f(m['R_c_mean'], '{:.3f}')} | {_f(m['measured_loss_mean'], '{:.1%}')} | "
                         f"{_f(m['wall_s_mean'], '{:.0f}')} s |")
            L.append("")
        if lt.get("notes"):
            L += ["Notes:", ""] + [f"- {n}" for n in lt["notes"]] + [""]
    return "\n".join(L)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="etcc reliability", description=__doc__.split("\n\n")[0])
    ap.add_argument("--trials", type=int, default=3, help="episodes per loss setting (default 3)")
    ap.add_argument("--default-dds-trials", type=int, default=1,
                    help="episodes per loss setting with Fast DDS as shipped (0: skip; default 1)")
    ap.add_argument("--losses", default="0,0.1,0.2,0.3")
    ap.add_argument("--delay", type=float, default=0.02, help="seconds (default 0.02)")
    ap.add_argument("--n-agents", type=int, default=5)
    ap.add_argument("--out", default="benchmarks", help="folder for reliability.md/.json")
    ap.add_argument("--work", default="out/reliability", help="bags and logs")
    ap.add_argument("--skip-safety", action="store_true")
    ap.add_argument("--skip-loss", action="store_true")
    a = ap.parse_args(argv)
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    root = Path(os.environ.get("ETCC_ROOT", Path.cwd()))
    work = (root / a.work / _dt.datetime.now().strftime("%Y%m%d-%H%M%S")).resolve()
    out = (root / a.out).resolve()
    args = " ".join(argv if argv is not None else sys.argv[1:])
    t0 = time.monotonic()
    try:
        load = os.getloadavg()[0]
    except OSError:
        load = float("nan")
    doc = {"command": f"./etcc reliability {args}".strip(),
           "date": _dt.datetime.now().isoformat(timespec="minutes"),
           "machine": f"{platform.machine()}, {os.cpu_count()} cores, load average {load:.1f} at start, "
                      f"Linux {platform.release()}"}

    def say(text):
        print(f"reliability: {text}", flush=True)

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
            say(f"safety: {key}: {json.dumps({k: v for k, v in doc['safety'][key].items() if k != 'samples'})}")
    if not a.skip_loss:
        from etcc_tools import multihost, netns
        ok, why = netns.available()
        if not ok:
            doc["loss_table"] = {"skipped": why}
            say(f"loss table skipped: {why}")
        else:
            netns.cleanup_stale()
            losses = [float(x) for x in a.losses.split(",") if x.strip()]
            settings = []
            switch = None
            for prof, trials in (("lossy", a.trials), ("default", a.default_dds_trials)):
                for loss in losses:
                    rows = []
                    for i in range(trials):
                        say(f"loss {loss:.0%}, dds {prof}, trial {i + 1}/{trials} ...")
                        row = multihost.run_trial(work / "loss" / f"{prof}_{int(loss * 100)}_{i}", loss, a.delay,
                                                  seed=i, n_agents=a.n_agents, dds=prof)
                        switch = row.get("switch", switch)
                        row.pop("switch_stats", None)
                        rows.append(row)
                        say(f"  -> ok={row.get('ok')} success={row.get('success')} E_deg={row.get('E_deg')} "
                            f"C={row.get('C')} used={row.get('used_fraction')} wall={row.get('wall_s')} s")
                    if rows:
                        settings.append({"loss": loss, "dds": prof, "summary": summarize(rows), "rows": rows})
            notes = []
            if switch == "hub":
                notes.append("This kernel has no sch_netem (`tc qdisc add ... netem` fails: 'Specified qdisc "
                             "kind is unknown'), so the switch is etcc_tools.netns' user-space hub, which drops "
                             "and delays frames with netem's semantics; on a kernel with netem the same "
                             "code uses a kernel bridge and `tc netem` on each agent host's interface.")
            notes.append("Reliable topics (link requests, estimates, telemetry, cmd_vel) retransmit what was "
                         "lost; in lockstep the simulator waits for every telemetry, so loss costs wall time "
                         "but the agents' own deadlines decide what arrives in time.")
            doc["loss_table"] = {"switch": switch, "delay_s": a.delay, "n_agents": a.n_agents,
                                 "agent_timeouts": multihost.AGENT_TIMEOUTS, "settings": settings,
                                 "notes": notes}
    doc["took_s"] = round(time.monotonic() - t0, 1)
    out.mkdir(parents=True, exist_ok=True)
    (out / "reliability.json").write_text(json.dumps(doc, indent=1, default=str) + "\n")
    md = markdown(doc) + "\n"
    old = out / "reliability.md"
    if old.exists() and STOPS_MARK in old.read_text():   # measured by another command: kept as is
        md += "\n" + old.read_text()[old.read_text().index(STOPS_MARK):]
    (out / "reliability.md").write_text(md)
    say(f"wrote {out / 'reliability.md'} and {out / 'reliability.json'} (bags and logs in {work})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
