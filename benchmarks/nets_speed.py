"""The nets alone, on a device: their time per control step, acting and learning, against raw SUMO.

    python benchmarks/nets_speed.py [--scenario sioux_falls] [--device cpu] [--n-envs 4] [--precision bfloat16]
                                    [--pipeline on] [--batches 3] [--throughput-json JSON ...]

It builds the paper's nets for the scenario (no SUMO starts: the scenario only gives the input
widths) on ``--device`` and runs the trainer itself (:func:`sioux_marl.agents.maa2c.run_episode`)
over ``--n-envs`` stand-in envs that answer at once with zero observations and rewards: per control
step one acting call, or one per half of the envs with ``--pipeline on``, with the inputs sent to
the device and the action probabilities back for numpy's sampling; per 144-step batch one update
(forward, backward, per-net clipping, Adam). After a one-batch warm-up episode it times an episode
of ``--batches`` batches and prints milliseconds per control step: acting forwards, updates, and
the rest (packing, transfers, sampling).

Nothing else runs meanwhile. On a CPU that is below what training pays, where the SUMO workers push
the weights out of the caches between two acting calls (``acting_floor.py``). On a GPU it is what
training pays, as SUMO runs on the CPU. With ``--throughput-json`` (JSONs of
``train_throughput.py``) it relates that time to raw SUMO's time for the same env steps in each of
their runs (its traffic: fresh or trained nets): the issue's target for the nets is at most 0.15 x SUMO.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch

import sioux_marl
from sioux_marl.agents import PRECISIONS, maa2c
from sioux_marl.agents.inputs import Inputs
from sioux_marl.errors import ConfigError

sys.path.insert(0, str(Path(__file__).parent))
from train_throughput import Clock  # noqa: E402  (beside this file)


class SyntheticEnvs:
    """What :func:`~sioux_marl.agents.maa2c.run_episode` needs of a ``VectorEnv``, answered at once with
    zero observations and rewards, so that only the trainer's own work is timed; an episode ends
    (truncated) after ``steps`` control steps."""

    def __init__(self, env, n_envs: int, steps: int):
        self.possible_agents, self.n_envs, self.steps = list(env.possible_agents), n_envs, steps
        obs = {a: np.zeros(env.observation_space(a).shape, np.float32) for a in self.possible_agents}
        self._obs, self._zeros = obs, dict.fromkeys(self.possible_agents, 0.0)
        self._infos = {a: {"local_reward": 0.0} for a in self.possible_agents}
        self._t = [0] * n_envs

    def reset(self, seeds):
        self._t = [0] * self.n_envs
        return [self._obs] * self.n_envs, [{}] * self.n_envs

    def step_async(self, actions, fingerprints=None, envs=None) -> None:
        for i in range(self.n_envs) if envs is None else envs:
            self._t[i] += 1

    def step_wait(self, envs=None):
        envs = list(range(self.n_envs) if envs is None else envs)
        truncs = [dict.fromkeys(self.possible_agents, self._t[i] >= self.steps) for i in envs]
        no = dict.fromkeys(self.possible_agents, False)
        return [self._obs] * len(envs), [self._zeros] * len(envs), [no] * len(envs), truncs, [self._infos] * len(envs)


def measure(scenario: str, device: str, n_envs: int, precision: str, pipeline: bool, batches: int, n_steps: int) -> dict:
    """The trainer's own time per control step over ``batches`` batches of one episode: the acting
    forwards, the updates, and the rest (packing inputs, transfers, sampling), after a one-batch warm-up."""
    args = maa2c.Args(scenario=scenario, n_envs=n_envs, precision=precision, pipeline=pipeline, n_steps=n_steps, device=device)
    torch.set_num_threads(args.threads)
    on = maa2c.torch_device(args)
    env = sioux_marl.parallel_env(scenario)  # no reset: no SUMO starts
    agents = env.possible_agents
    model = maa2c.build_model(args, agents, env.observation_layout, env.action_spaces, on)
    optimizer, beta = maa2c.build_optimizer(args, model), maa2c.entropy_coefs(args, agents, on)
    inputs = Inputs(agents, env.observation_layout, env.action_spaces)
    rng = np.random.default_rng(0)
    maa2c.run_episode(SyntheticEnvs(env, n_envs, n_steps), model, optimizer, args, inputs, rng, beta, [0] * n_envs)  # warm-up
    clock = Clock(torch.cuda.synchronize if on.type == "cuda" else None)
    model.act = clock.wrap("act", model.act)
    update, maa2c.update = maa2c.update, clock.wrap("update", maa2c.update)
    try:
        t0 = time.perf_counter()
        maa2c.run_episode(SyntheticEnvs(env, n_envs, batches * n_steps), model, optimizer, args, inputs, rng, beta, [0] * n_envs)
        wall = time.perf_counter() - t0
    finally:
        maa2c.update = update
    steps = batches * n_steps  # control steps of each env (each one step of every env)
    act, learn = clock.total["act"], clock.total["update"]
    return {
        "scenario": scenario,
        "device": device,
        "n_envs": n_envs,
        "precision": precision,
        "pipeline": pipeline and n_envs > 1,
        "n_steps": n_steps,
        "batches": batches,
        "act_ms_per_step": act / steps * 1e3,
        "update_ms_per_step": learn / steps * 1e3,
        "rest_ms_per_step": (wall - act - learn) / steps * 1e3,
        "nets_ms_per_step": wall / steps * 1e3,
    }


def against_sumo(nets_ms: float, n_envs: int, throughput: list[dict]) -> list[dict]:
    """The nets' time over raw SUMO's for the same env steps, for each run of ``throughput``. Raw SUMO
    replays each env's episode one after another, so its time per env step holds for any number of envs."""
    rows = []
    for r in throughput:
        sumo_ms = r["raw_sumo_s"] / r["control_steps"] * 1e3  # one env's control step (control_steps counts every env's)
        rows.append(
            {
                "from_run": r["from_run"],
                "n_envs": r["n_envs"],
                "pipeline": r["pipeline"],
                "sumo_ms_per_env_step": sumo_ms,
                "nets_over_sumo": nets_ms / n_envs / sumo_ms,
            }
        )
    return rows


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="sioux_falls")
    p.add_argument("--device", default="cpu", help="torch device of the nets: cpu, cuda or cuda:N")
    p.add_argument("--n-envs", type=int, nargs="+", default=[4], help="envs the nets act for; each is measured")
    p.add_argument("--precision", default="bfloat16", choices=PRECISIONS, help="training arithmetic")
    p.add_argument(
        "--pipeline", default="on", choices=["on", "off"], help="two acting calls per step, one per half of the envs (on)"
    )
    p.add_argument("--batches", type=int, default=3, help="timed batches (the fastest counts)")
    p.add_argument("--n-steps", type=int, default=144, help="control steps per batch [144, the paper's]")
    p.add_argument(
        "--throughput-json",
        type=Path,
        nargs="+",
        default=[],
        help="train_throughput.py JSONs: relate the nets' time to their runs' raw SUMO time",
    )
    p.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    a = p.parse_args()
    if a.batches < 1 or a.n_steps < 1 or min(a.n_envs) < 1:
        p.error(f"--batches, --n-steps and --n-envs must be at least 1, got {a.batches}, {a.n_steps} and {a.n_envs}")
    throughput = [run for path in a.throughput_json for run in json.loads(path.read_text())] if a.throughput_json else None
    results = []
    for n in a.n_envs:
        try:
            r = measure(a.scenario, a.device, n, a.precision, a.pipeline == "on", a.batches, a.n_steps)
        except ConfigError as exc:  # e.g. --device cuda without a GPU
            raise SystemExit(f"nets_speed.py: {exc}") from None
        print(
            f"{a.scenario}, nets on {a.device}, {n} envs, {a.precision}, pipeline {'on' if r['pipeline'] else 'off'}: per control step "
            f"acting {r['act_ms_per_step']:.2f} ms + updates {r['update_ms_per_step']:.2f} ms + the rest {r['rest_ms_per_step']:.2f} ms"
            f" = {r['nets_ms_per_step']:.2f} ms"
        )
        if throughput is not None:
            r["against_sumo"] = against_sumo(r["nets_ms_per_step"], n, throughput)
            for row in r["against_sumo"]:
                print(
                    f"  against raw SUMO {row['sumo_ms_per_env_step']:.2f} ms per env step ({row['from_run'] or 'fresh nets'}, "
                    f"{row['n_envs']} envs, {'pipelined' if row['pipeline'] else 'lockstep'}): nets / SUMO = {row['nets_over_sumo']:.3f}"
                    " (target <= 0.15)"
                )
        results.append(r)
    if a.json:
        a.json.write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
