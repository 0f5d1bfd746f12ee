"""The rollout's schedule over the envs (EnvGroups), on a fake vector env that logs its calls (no SUMO)."""

import contextlib

import numpy as np
import pytest

from sioux_marl.agents.pipeline import EnvGroups

AGENTS = ["signal_1", "route_1"]


class LoggedEnvs:
    """Episodes of ``length`` steps; env i's reward at its step t is 10 * t + i. ``short``: envs whose
    episodes end one step early."""

    def __init__(self, n_envs, length, short=()):
        self.n_envs, self.possible_agents, self.length, self.short = n_envs, AGENTS, length, set(short)
        self.calls, self.t = [], [0] * n_envs

    def reset(self, seeds):
        self.calls.append(("reset",))
        self.t = [0] * self.n_envs
        return [{a: np.zeros(1) for a in AGENTS} for _ in range(self.n_envs)], [{}] * self.n_envs

    def step_async(self, actions, fingerprints=None, envs=None):
        self.calls.append(("send", tuple(envs)))

    def step_wait(self, envs=None):
        self.calls.append(("wait", tuple(envs)))
        out = []
        for i in envs:
            r = 10 * self.t[i] + i
            self.t[i] += 1
            over = self.t[i] >= self.length - (i in self.short)
            out.append(
                (
                    {a: np.full(1, r) for a in AGENTS},
                    dict.fromkeys(AGENTS, r),
                    dict.fromkeys(AGENTS, False),
                    dict.fromkeys(AGENTS, over),
                    {a: {"local_reward": 1.0} for a in AGENTS},
                )
            )
        return tuple(list(part) for part in zip(*out))


def run_batch(envs, n_steps):
    for _ in envs.steps(n_steps):
        for k, group in envs.turns():
            n = group.stop - group.start
            envs.send(k, [{}] * n, [{}] * n)


def test_pipelined_groups_are_collected_just_before_their_turn_and_all_after_the_batch():
    vec, parts = LoggedEnvs(n_envs=3, length=3), []
    envs = EnvGroups(vec, pipeline=True, timer=lambda part: parts.append(part) or contextlib.nullcontext())
    envs.reset([0, 1, 2])
    run_batch(envs, n_steps=2)
    first, second = ("send", (0, 1)), ("send", (2,))
    assert vec.calls == [
        ("reset",),
        first,
        second,
        ("wait", (0, 1)),
        first,  # group 0 steps while the nets act for group 1
        ("wait", (2,)),
        second,
        ("wait", (0, 1)),  # the batch's end: every step is back before the update
        ("wait", (2,)),
    ]
    assert parts == ["env"] * len(vec.calls)
    assert envs.rewards[:, :, 0].tolist() == [[0, 1, 2], [10, 11, 12]] and not envs.ended.any()
    run_batch(envs, n_steps=2)  # the episode's third and last step: the batch ends early
    assert envs.rewards[:1, :, 1].tolist() == [[20, 21, 22]] and envs.ended.all() and not envs.terminated.any()
    assert envs.local.tolist() == [[3.0, 3.0]] * 3


def test_one_group_without_pipelining_and_envs_that_end_apart_are_an_error():
    envs = EnvGroups(LoggedEnvs(n_envs=2, length=3), pipeline=False)
    assert envs.groups == [slice(0, 2)]
    envs = EnvGroups(LoggedEnvs(n_envs=3, length=3, short=[2]), pipeline=True)
    envs.reset([0, 1, 2])
    with pytest.raises(RuntimeError, match=r"envs \[2\] ended before the others"):
        run_batch(envs, n_steps=5)
