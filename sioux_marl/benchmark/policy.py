"""The policy interface every controller implements: MAA2C's, the baselines', your own.

A policy drives one env episode by episode::

    policy.reset(env, seed)                    # new episode: clear memory, seed any randomness
    while env.agents:
        obs, *_ = env.step(policy.act(obs, env))

``act`` returns an action for every agent in ``observations`` (the env's live agents) and may read
the env (its scenario, ``env.sim``) and call ``env.set_fingerprints`` with its action
probabilities, which the next observation then shows as fingerprints (§4.1); a policy that does not
leaves the env's default, the one-hot of its last action.

A policy named by a spec (``module:factory``, see :mod:`sioux_marl.benchmark.spec`) may declare the
env it needs with two optional attributes, outside the Protocol so that a policy without them
still is one: ``mode`` (``"joint"``, ``"signal"`` or ``"routing"``; without it, the mode asked
for, joint by default) and ``env_config`` (a dict of ``parallel_env`` settings).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Protocol, runtime_checkable

import numpy as np

__all__ = ["Policy", "RandomPolicy"]


@runtime_checkable
class Policy(Protocol):
    name: str

    def reset(self, env, seed: int) -> None:
        """Start an episode on ``env`` (called once per episode, around ``env.reset``)."""

    def act(self, observations: Mapping[str, np.ndarray], env) -> dict[str, int]:
        """One action per agent of ``observations``."""


class RandomPolicy:
    """Uniformly random actions; its fingerprints are its (uniform) action probabilities."""

    name = "random"

    def reset(self, env, seed: int) -> None:
        self._rng = np.random.default_rng(seed)

    def act(self, observations: Mapping[str, np.ndarray], env) -> dict[str, int]:
        n = {a: env.action_space(a).n for a in observations}
        env.set_fingerprints({a: np.full(k, 1.0 / k) for a, k in n.items()})
        return {a: int(self._rng.integers(k)) for a, k in n.items()}
