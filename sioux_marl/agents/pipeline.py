"""The rollout's schedule over a VectorEnv's envs: all together, or pipelined in two halves.

The nets act for a *group* of envs at once: all envs, or (``Args.pipeline`` with ``n_envs >= 2``)
two halves, one stepping while the nets act for the other, so that neither the nets nor the slowest
worker leaves a core idle. :class:`EnvGroups` runs that schedule, so the rollout is a plain loop::

    for t in envs.steps(n_steps):       # the control steps of one batch
        for k, group in envs.turns():   # each group once its previous step is back
            ...act on envs.obs[group]...
            envs.send(k, actions, fingerprints)

Each step, for each group in turn: collect the group's previous step, the nets act, its next step
starts (``VectorEnv.step_async``). After a batch's last step every group's step is collected, so
the env workers wait while the nets learn (A2C is synchronous). A batch also ends at the episode's end.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

import numpy as np

from sioux_marl.agents.timing import Timer, no_timer
from sioux_marl.envs.vector import VectorEnv


def env_groups(n_envs: int, pipeline: bool) -> list[slice]:
    """The envs the nets act for together: all, or (pipelining) two contiguous halves."""
    if not pipeline or n_envs == 1:
        return [slice(0, n_envs)]
    half = (n_envs + 1) // 2
    return [slice(0, half), slice(half, n_envs)]


class EnvGroups:
    """The envs of ``vec`` in their groups through an episode: each env's latest observations
    (``obs``), the episode's summed local rewards (``local``, (n_envs, n_agents)), whether it ended
    (``ended``) in a terminal state (``terminated``), and the rewards of the current batch
    (``rewards``, (n_steps, n_envs, n_agents)). Every VectorEnv call runs under ``timer("env")``."""

    def __init__(self, vec: VectorEnv, pipeline: bool, timer: Timer = no_timer):
        self.vec, self.timer = vec, timer
        self.n_envs, self.agents = vec.n_envs, list(vec.possible_agents)
        self.groups = env_groups(vec.n_envs, pipeline)
        self._members = [range(g.start, g.stop) for g in self.groups]  # the groups as env indices, for the VectorEnv

    def reset(self, seeds: Sequence[int]) -> None:
        """Start an episode of every env, env i with ``seeds[i]``."""
        with self.timer("env"):
            self.obs, _ = self.vec.reset(seeds)
        self.local = np.zeros((self.n_envs, len(self.agents)))
        self.ended = np.zeros(self.n_envs, dtype=bool)
        self.terminated = np.zeros(self.n_envs, dtype=bool)
        self._sent: list[int | None] = [None] * len(self.groups)  # per group: the batch step under way, if any

    def steps(self, n_steps: int) -> Iterator[int]:
        """The control steps of one batch, up to ``n_steps``; fewer where the episode ends. Once it
        is over, every step is collected, and ``rewards[:T]`` holds the batch's T steps."""
        self.rewards = np.zeros((n_steps, self.n_envs, len(self.agents)))
        for t in range(n_steps):
            self._collect(0)
            if self.ended.any():
                break
            self._t = t
            yield t
        for k in range(len(self.groups)):
            self._collect(k)

    def turns(self) -> Iterator[tuple[int, slice]]:
        """Within a step: (index, envs) of each group, once its previous step is collected."""
        for k, group in enumerate(self.groups):
            self._collect(k)
            yield k, group

    def send(self, k: int, actions: list[dict[str, int]], fingerprints: list[dict[str, np.ndarray]]) -> None:
        """Start group ``k``'s step with these actions and fingerprints (one dict per env of the group)."""
        with self.timer("env"):
            self.vec.step_async(actions, fingerprints, envs=self._members[k])
        self._sent[k] = self._t

    def _collect(self, k: int) -> None:
        t, self._sent[k] = self._sent[k], None
        if t is None:
            return
        group = self.groups[k]
        with self.timer("env"):
            self.obs[group], rewards, terms, truncs, infos = self.vec.step_wait(self._members[k])
        self.rewards[t, group] = [[r[a] for a in self.agents] for r in rewards]
        self.local[group] += [[info[a]["local_reward"] for a in self.agents] for info in infos]
        self.ended[group] = [all(te.values()) or all(tr.values()) for te, tr in zip(terms, truncs)]
        self.terminated[group] = [all(te.values()) for te in terms]
        so_far = self.ended[: group.stop]  # the groups before this one were collected at this step too
        if so_far.any() and not so_far.all():
            raise RuntimeError(
                f"envs {np.flatnonzero(so_far).tolist()} ended before the others: the envs of a "
                "VectorEnv must run episodes of one length"
            )
