"""The trainer over stand-in envs that answer at once: the nets' own cost, with no SUMO running.

``python -m benchmarks.train_throughput --stand-in`` runs the real trainer
(:func:`sioux_marl.agents.maa2c.run_episode`) over :class:`StandInEnvs`: per control step one
acting call, or one per half of the envs when pipelined, with the inputs sent to the nets' device
and the action probabilities back for numpy's sampling; per batch the updates (forward, backward,
per-net clipping, Adam). The scenario only gives the nets' input widths.

Nothing else runs meanwhile. On a CPU that is below what training pays, as there the SUMO workers
push the weights out of the caches between two acting calls; on a GPU it is what training pays,
as SUMO runs on the CPU.
"""

from __future__ import annotations

import time

import numpy as np
import torch

import sioux_marl
from benchmarks.clock import Clock
from sioux_marl.agents.maa2c import Args, run_episode
from sioux_marl.agents.maa2c_nets import learner, torch_device


class StandInEnvs:
    """What :func:`~sioux_marl.agents.maa2c.run_episode` needs of a ``VectorEnv``, answered at once
    with zero observations and rewards; an episode ends (truncated) after ``steps`` control steps."""

    def __init__(self, env, n_envs: int, steps: int):
        self.possible_agents, self.n_envs, self.steps = list(env.possible_agents), n_envs, steps
        self._obs = {a: np.zeros(env.observation_space(a).shape, np.float32) for a in self.possible_agents}
        self._zeros = dict.fromkeys(self.possible_agents, 0.0)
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


def measure_nets(args: Args, batches: int) -> dict:
    """The trainer's own time per control step over an episode of ``batches`` batches of stand-in
    envs, after a one-batch warm-up: the acting forwards, the updates, and the rest (packing inputs,
    transfers, sampling)."""
    torch.set_num_threads(args.threads)
    on = torch_device(args)
    env = sioux_marl.parallel_env(args.scenario, mode=args.mode, **args.env_config())  # no reset: no SUMO starts
    agents = env.possible_agents
    inputs, model, optimizer, rng, beta = learner(args, agents, env.observation_layout, env.action_spaces, on)
    seeds = [0] * args.n_envs  # the stand-in envs ignore them
    run_episode(StandInEnvs(env, args.n_envs, args.n_steps), model, optimizer, args, inputs, rng, beta, seeds)
    clock = Clock(torch.cuda.synchronize if on.type == "cuda" else None)
    steps = batches * args.n_steps  # control steps of each env (each one step of every env)
    t0 = time.perf_counter()
    run_episode(StandInEnvs(env, args.n_envs, steps), model, optimizer, args, inputs, rng, beta, seeds, timer=clock)
    wall = time.perf_counter() - t0
    act, learn = clock.total["act"], clock.total["update"]
    return {
        "act_ms_per_step": act / steps * 1e3,
        "update_ms_per_step": learn / steps * 1e3,
        "rest_ms_per_step": (wall - act - learn) / steps * 1e3,
        "nets_ms_per_step": wall / steps * 1e3,
    }


def against_sumo(nets_ms: float, n_envs: int, throughput: list[dict]) -> list[dict]:
    """The nets' time per env step over raw SUMO's, for each run of ``throughput`` (the JSON of
    real runs of ``benchmarks.train_throughput``: their traffic, from fresh or trained nets). Raw
    SUMO replays each env's episode one after another, so its time per env step holds for any number of envs."""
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
