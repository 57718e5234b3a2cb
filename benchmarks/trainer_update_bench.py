"""Time one MADDPG gradient update (replay sample + ``MADDPG.update``) alone, on CPU.

Uses whatever ``etcc_training`` (and ``etcc_agent``) is importable, so the same script times two
source trees (ones since issue 15, when the trainer left ``etcc_agent.training``):

    PYTHONPATH=<tree>/src/etcc_agent:<tree>/src/etcc_training:$PYTHONPATH \
        python benchmarks/trainer_update_bench.py \
        --preset fast --batches 512 2048 4096 --json out.json

The update is the trainer's own call, ``agent.update(buf.sample(batch, rng))``, on a buffer of
random transitions (transport N = 2 unless ``--n-agents``), one torch thread. Per batch size it
runs ``--warmup`` updates, then ``--chunks`` chunks of updates of about ``--chunk-s`` seconds
each and reports the median chunk's process CPU time per update (min / max chunk; on a shared
machine CPU time is the robust figure, the wall time is printed beside it) and per sample.
``--set key=value`` overrides training keys (e.g. ``--set adam_impl=single``).
"""
from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time

import numpy as np
import torch


def bench(preset: str, batches, n_agents: int, overrides: dict, warmup: int, chunks: int,
          chunk_s: float, buffer: int, seed: int = 0) -> list[dict]:
    from etcc_training.config import make_config
    from etcc_training.maddpg import ACT_DIM, MADDPG, OBS_DIM, ReplayBuffer

    torch.set_num_threads(1)
    rows = []
    for batch in batches:
        cfg = make_config(preset, overrides={**overrides, "batch_size": batch})
        torch.manual_seed(seed)
        rng = np.random.default_rng(seed)
        agent = MADDPG(n_agents, cfg, torch.device("cpu"))
        buf = ReplayBuffer(buffer, n_agents)
        n = buffer
        buf.add(rng.standard_normal((n, n_agents, OBS_DIM)).astype(np.float32),
                rng.uniform(-1, 1, (n, n_agents, ACT_DIM)).astype(np.float32),
                rng.standard_normal((n, n_agents)).astype(np.float32),
                rng.standard_normal((n, n_agents, OBS_DIM)).astype(np.float32),
                (rng.random(n) < 0.25).astype(np.float32))
        agent.norm.update(buf.obs[:n])
        agent.sync_norm()
        for _ in range(warmup):
            agent.update(buf.sample(batch, rng))
        # size a chunk from the warm-up speed
        t0 = time.perf_counter()
        for _ in range(5):
            agent.update(buf.sample(batch, rng))
        per = (time.perf_counter() - t0) / 5
        k = max(4, int(chunk_s / per))
        k += k % 2                      # whole critic+actor pairs (policy_delay 2)
        times, cpus = [], []
        for _ in range(chunks):
            t0, c0 = time.perf_counter(), time.process_time()
            for _ in range(k):
                agent.update(buf.sample(batch, rng))
            times.append((time.perf_counter() - t0) / k)
            cpus.append((time.process_time() - c0) / k)
        med, cpu = statistics.median(times), statistics.median(cpus)
        rows.append({"batch": batch, "cpu_ms_per_update": round(1e3 * cpu, 3),
                     "cpu_ms_min": round(1e3 * min(cpus), 3),
                     "cpu_ms_max": round(1e3 * max(cpus), 3),
                     "wall_ms_per_update": round(1e3 * med, 3),
                     "cpu_us_per_sample": round(1e6 * cpu / batch, 3),
                     "updates_per_chunk": k, "chunks": chunks,
                     "q_loss_finite": bool(np.isfinite(agent.last["q_loss"]))})
        print(f"batch {batch:5d}: {1e3 * cpu:7.2f} CPU-ms/update (chunks {1e3 * min(cpus):.2f}"
              f"..{1e3 * max(cpus):.2f}; wall {1e3 * med:.2f}), {1e6 * cpu / batch:.2f} "
              f"CPU-us/sample", flush=True)
    return rows


def main(argv=None) -> int:
    from etcc_training.config import parse_set
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--preset", default="fast")
    ap.add_argument("--batches", type=int, nargs="+", default=[512, 2048, 4096])
    ap.add_argument("--n-agents", type=int, default=2)
    ap.add_argument("--warmup", type=int, default=20)
    ap.add_argument("--chunks", type=int, default=3)
    ap.add_argument("--chunk-s", type=float, default=2.0)
    ap.add_argument("--buffer", type=int, default=100_000)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--label", default="")
    ap.add_argument("--json", default=None, help="write the rows here")
    a = ap.parse_args(argv)
    import etcc_agent
    rows = bench(a.preset, a.batches, a.n_agents, parse_set(a.set), a.warmup, a.chunks,
                 a.chunk_s, a.buffer)
    out = {"label": a.label, "preset": a.preset, "set": a.set, "n_agents": a.n_agents,
           "etcc_agent": etcc_agent.__file__, "torch": torch.__version__,
           "python": platform.python_version(),
           "command": "python benchmarks/trainer_update_bench.py " + " ".join(sys.argv[1:]),
           "rows": rows}
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(out, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
