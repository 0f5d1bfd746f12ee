"""The memory-bandwidth floor of acting: reading the policy nets' weights, against one acting forward.

    python benchmarks/acting_floor.py [--scenario sioux_falls] [--n-envs 1 2 4] [--repeats 200] [--evict-mb 512]
                                      [--throughput-json results/benchmarks/train_throughput_budget_trained_n4.json]

An acting forward (the trainer's, and ``MAA2CPolicy``'s) multiplies every policy weight once,
whatever the batch of envs, so it cannot take less time than reading those weights from memory.
On one thread (acting's share while the env workers step) this script measures the fastest read
of the policy tower (one sum over each weight tensor: the same bytes, no arithmetic to speak of)
and the acting forward for each batch of envs, twice:

* warm: call after call, so the weights come from the CPU's caches;
* cold: before each call a buffer of ``--evict-mb`` MB is read, so the weights come from main
  memory. That is the case in training, where the SUMO workers run between two acting calls.

Network sizes are the paper's (the scenario sets the input widths); the values of weights and
inputs do not change the time.

With ``--throughput-json`` (the JSON of ``benchmarks/train_throughput.py``) it relates both floors
to raw SUMO's time per control step of each measured run: one acting call per step in lockstep,
one per half of the envs when pipelined. That share is the least the nets can cost against SUMO
on this CPU before any update is counted (issue target: all the nets <= 0.15). It also prints the
run's own mean time per acting call, to set beside the warm and cold forwards.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import torch

import sioux_marl
from sioux_marl.agents import maa2c
from sioux_marl.agents.inputs import Inputs


def fastest(fn, repeats: int, evict: np.ndarray | None = None) -> float:
    """Seconds of the fastest of ``repeats`` calls, after warm-up calls. With ``evict`` (larger than
    the caches), each timed call comes after a read of it, which leaves ``fn``'s data in main memory only."""
    for _ in range(3):
        fn()
    best = float("inf")
    for _ in range(repeats):
        if evict is not None:
            evict.sum()
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def measure(scenario: str, n_envs: list[int], repeats: int, evict_mb: int) -> dict:
    torch.set_num_threads(1)
    env = sioux_marl.parallel_env(scenario)  # no reset: no SUMO starts
    args = maa2c.Args(scenario=scenario)
    model = maa2c.build_model(args, env.possible_agents, env.observation_layout, env.action_spaces)
    weights = [p.detach() for p in model.policy.parameters()]
    inputs = Inputs(env.possible_agents, env.observation_layout, env.action_spaces)
    obs = {a: np.zeros(env.observation_space(a).shape, np.float32) for a in env.possible_agents}

    def read() -> None:
        for w in weights:
            w.sum()

    evict = np.ones(evict_mb * 2**20 // 8)
    out = {
        "scenario": scenario,
        "policy_bytes": sum(w.numel() * w.element_size() for w in weights),
        "evict_mb": evict_mb,
        "read_ms": fastest(read, repeats) * 1e3,
        "cold_read_ms": fastest(read, repeats, evict) * 1e3,
        "act_ms": {},
        "cold_act_ms": {},
    }
    with torch.no_grad():
        for n in n_envs:
            x, state = inputs.pack([obs] * n), model.zero_state(n)
            out["act_ms"][n] = fastest(lambda: model.act(x, state), repeats) * 1e3
            out["cold_act_ms"][n] = fastest(lambda: model.act(x, state), repeats, evict) * 1e3
    out["read_gb_s"] = out["policy_bytes"] / out["read_ms"] / 1e6
    out["cold_read_gb_s"] = out["policy_bytes"] / out["cold_read_ms"] / 1e6
    return out


def against_sumo(floor_ms: float, cold_floor_ms: float, throughput: list[dict]) -> list[dict]:
    """The warm and cold floors as shares of raw SUMO's time per control step of each
    train_throughput run, and that run's mean time per acting call."""
    rows = []
    for r in throughput:
        steps = r["control_steps"] / r["n_envs"]  # control steps of each env
        sumo_ms = r["raw_sumo_s"] / steps * 1e3  # raw SUMO for one control step of all envs
        calls = 2 if r["pipeline"] else 1
        rows.append(
            {
                "n_envs": r["n_envs"],
                "pipeline": r["pipeline"],
                "from_run": r["from_run"],
                "sumo_ms_per_step": sumo_ms,
                "acting_calls_per_step": calls,
                "floor_over_sumo": calls * floor_ms / sumo_ms,
                "cold_floor_over_sumo": calls * cold_floor_ms / sumo_ms,
                "training_act_ms": r["act_s"] / (calls * steps) * 1e3,
            }
        )
    return rows


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="sioux_falls")
    p.add_argument("--n-envs", type=int, nargs="+", default=[1, 2, 4], help="batches of envs to time the acting forward for")
    p.add_argument("--repeats", type=int, default=200)
    p.add_argument("--evict-mb", type=int, default=512, help="MB read before each cold call (more than the caches hold)")
    p.add_argument("--throughput-json", type=Path, help="a benchmarks/train_throughput.py JSON to relate the floor to")
    p.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    a = p.parse_args()
    if a.evict_mb < 1:
        p.error(f"--evict-mb must be at least 1 (MB), got {a.evict_mb}")
    r = measure(a.scenario, a.n_envs, a.repeats, a.evict_mb)
    print(
        f"{a.scenario}: policy nets {r['policy_bytes'] / 1e6:.1f} MB; fastest read, one thread: warm {r['read_ms']:.3f} ms "
        f"({r['read_gb_s']:.1f} GB/s), cold {r['cold_read_ms']:.3f} ms ({r['cold_read_gb_s']:.1f} GB/s)"
    )
    for n, ms in r["act_ms"].items():
        cold = r["cold_act_ms"][n]
        print(
            f"  acting forward for {n} env(s): warm {ms:.3f} ms = {ms / r['read_ms']:.2f} x the warm read, "
            f"cold {cold:.3f} ms = {cold / r['cold_read_ms']:.2f} x the cold read"
        )
    if a.throughput_json:
        r["against_sumo"] = against_sumo(r["read_ms"], r["cold_read_ms"], json.loads(a.throughput_json.read_text()))
        for row in r["against_sumo"]:
            print(
                f"  {row['n_envs']} envs, {'pipelined' if row['pipeline'] else 'lockstep'}: raw SUMO {row['sumo_ms_per_step']:.1f} ms "
                f"per control step, {row['acting_calls_per_step']} acting call(s) of {row['training_act_ms']:.2f} ms in training: "
                f"floor / SUMO = {row['floor_over_sumo']:.3f} warm, {row['cold_floor_over_sumo']:.3f} cold"
            )
    if a.json:
        a.json.write_text(json.dumps(r, indent=2))


if __name__ == "__main__":
    main()
