"""What TorchRL's PettingZoo wrapper costs on this env, and what our infos add to it: the same
random-action stretch of traffic stepped raw, through ``torchrl_env`` with the metrics in every
step's infos (``info_metrics="step"``), and with none (``"none"``, ``torchrl_env``'s default).

    python -m benchmarks.torchrl_overhead [--scenario sioux_falls] [--steps 360] [--repeats 2] [--json out.json]

Each variant runs ``--repeats`` times, in turn, so that the machine's load shifts alike; printed
and written: the seconds of each, and each variant's median over raw stepping.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

import numpy as np


def raw(scenario: str, steps: int) -> float:
    import sioux_marl

    env = sioux_marl.parallel_env(scenario, "joint", horizon_s=max(steps * 5, 60))
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    started = time.perf_counter()
    for _ in range(steps):
        env.step({a: int(rng.integers(env.action_space(a).n)) for a in env.agents})
    wall = time.perf_counter() - started
    env.close()
    return wall


def through_torchrl(scenario: str, steps: int, info_metrics: str) -> float:
    import torch

    from sioux_marl.integrations.torchrl import torchrl_env

    torch.manual_seed(0)
    env = torchrl_env(scenario, "joint", seed=0, info_metrics=info_metrics, horizon_s=max(steps * 5, 60))
    env.reset()
    started = time.perf_counter()
    env.rollout(steps, break_when_any_done=False)  # random actions within the specs' masks
    wall = time.perf_counter() - started
    env.close()
    return wall


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="sioux_falls")
    p.add_argument("--steps", type=int, default=360)
    p.add_argument("--repeats", type=int, default=2)
    p.add_argument("--json", type=Path)
    a = p.parse_args()
    import torch

    torch.set_num_threads(1)
    walls: dict[str, list[float]] = {"raw": [], "torchrl, metrics every step": [], "torchrl, no metrics": []}
    for _ in range(a.repeats):
        walls["raw"].append(raw(a.scenario, a.steps))
        walls["torchrl, metrics every step"].append(through_torchrl(a.scenario, a.steps, "step"))
        walls["torchrl, no metrics"].append(through_torchrl(a.scenario, a.steps, "none"))
    base = statistics.median(walls["raw"])
    for name, w in walls.items():
        print(f"{name}: {', '.join(f'{x:.2f}' for x in w)} s; median / raw {statistics.median(w) / base:.2f}")
    if a.json:
        a.json.write_text(json.dumps({"scenario": a.scenario, "steps": a.steps, "walls_s": walls}, indent=2))


if __name__ == "__main__":
    main()
