"""How much the cores give SUMO: k raw libsumo runs at once, against one alone.

    python benchmarks/parallel_sumo.py [--scenario sioux_falls] [--procs 1 2 4] [--repeats 3] [--mode joint]

Each run is ``benchmarks/env_step.py``'s raw libsumo loop (no env, no nets) over the same
episode: the same seed and the same actions (signals cycle their phases every 30 s, routing agents
pick seeded random routes; in ``--mode routing`` the fixed-time programs run the signals, in
``--mode signal`` vehicles keep their routes). For each k in ``--procs``, k processes (one libsumo
each) start SUMO, wait at a barrier, and step the episode at the same time. Printed per k:

* the mean time of one run's steps (alone: the raw SUMO time that the other benchmarks divide by);
* the wall time from the barrier to the last run's end;
* the speed-up, k runs' worth of single-run time over that wall time. On c truly independent cores
  it approaches min(k, c); below that, the runs share more than the cores' counters show (SMT
  siblings, memory bandwidth, a host's other tenants).

The training loop runs its env workers like this, so the speed-up bounds what ``n_envs`` workers
can give: 500 000 control steps of this traffic take at least (one run's time per step) x 500 000
/ speed-up of wall time, before the env's own work and the nets. The fastest of ``--repeats``
rounds is kept per k (this machine is noisy). Every run must end with the same arrivals.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import queue
import sys
import time
from pathlib import Path

from tqdm import tqdm

import sioux_marl
from sioux_marl.envs.config import MODES

sys.path.insert(0, str(Path(__file__).parent))
from env_step import action_plan, run_raw  # noqa: E402  (the raw libsumo loop, beside this file)


def _one(scenario: str, plan, seed: int, mode: str, barrier, results) -> None:
    starts = []

    def start_together() -> None:
        barrier.wait()
        starts.append(time.perf_counter())  # system-wide (CLOCK_MONOTONIC) on Linux: comparable across processes

    dt, arrived = run_raw(scenario, plan, seed, mode=mode, before_steps=start_together)
    results.put((starts[0], time.perf_counter(), dt, arrived))


def round_of(k: int, scenario: str, plan, seed: int, mode: str) -> dict:
    ctx = mp.get_context("spawn")  # a fresh interpreter per run: libsumo allows one simulation per process
    barrier, results = ctx.Barrier(k), ctx.Queue()
    procs = [ctx.Process(target=_one, args=(scenario, plan, seed, mode, barrier, results)) for _ in range(k)]
    for p in procs:
        p.start()
    runs = []
    while len(runs) < k:  # a run that dies never reports, and leaves the others at the barrier
        try:
            runs.append(results.get(timeout=1.0))
        except queue.Empty:
            if failed := [p.exitcode for p in procs if p.exitcode]:
                for p in procs:
                    p.terminate()
                raise SystemExit(f"a raw SUMO run failed (exit code {failed[0]})") from None
    for p in procs:
        p.join()
    arrived = sorted({a for *_, a in runs})
    if len(arrived) != 1:
        raise SystemExit(f"concurrent runs of the same episode ended with different arrivals {arrived}; the comparison is void")
    return {
        "wall_s": max(e for _, e, _, _ in runs) - min(s for s, _, _, _ in runs),
        "run_s": sum(dt for _, _, dt, _ in runs) / k,
        "arrived": arrived[0],
    }


def measure(scenario: str, procs: list[int], repeats: int, seed: int, mode: str) -> dict:
    env = sioux_marl.parallel_env(scenario, mode=mode)
    plan = action_plan(env, env.config.num_steps, seed)
    best: dict[int, dict] = {}
    for _ in tqdm(range(repeats), desc=f"rounds of {procs} concurrent runs"):
        for k in procs:
            r = round_of(k, scenario, plan, seed, mode)
            if k not in best or r["wall_s"] < best[k]["wall_s"]:
                best[k] = r
    alone = best[1]["run_s"] if 1 in best else None
    rows = [
        {
            "procs": k,
            **r,
            "slowdown": None if alone is None else r["run_s"] / alone,
            "speedup": None if alone is None else k * alone / r["wall_s"],
        }
        for k, r in sorted(best.items())
    ]
    return {"scenario": scenario, "mode": mode, "steps": len(plan), "repeats": repeats, "alone_s": alone, "rounds": rows}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="sioux_falls")
    p.add_argument(
        "--procs", type=int, nargs="+", default=[1, 2, 4], help="concurrent runs per round; include 1 for the speed-up"
    )
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--mode", choices=MODES, default="joint")
    p.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    a = p.parse_args()
    if min(a.procs) < 1 or a.repeats < 1:
        p.error(f"--procs and --repeats take integers >= 1, got --procs {a.procs} --repeats {a.repeats}")
    r = measure(a.scenario, sorted(set(a.procs)), a.repeats, a.seed, a.mode)
    print(f"{a.scenario} {a.mode}: {r['steps']} control steps per run, fastest of {a.repeats} rounds")
    for row in r["rounds"]:
        extra = "" if row["speedup"] is None else f"; each run {row['slowdown']:.2f} x alone; speed-up {row['speedup']:.2f}"
        print(f"  {row['procs']} at once: one run's steps {row['run_s']:.2f} s, wall {row['wall_s']:.2f} s{extra}")
    if a.json:
        a.json.write_text(json.dumps(r, indent=2))


if __name__ == "__main__":
    main()
