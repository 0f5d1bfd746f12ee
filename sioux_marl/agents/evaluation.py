"""MAA2C behind the benchmark's :class:`~sioux_marl.benchmark.policy.Policy` interface, and what an
evaluation report records about it.

The protocol itself (held-out seeds, episodes, statistics, reports) lives in
:mod:`sioux_marl.benchmark`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch

from sioux_marl.agents.a2c import select_actions
from sioux_marl.agents.inputs import Inputs
from sioux_marl.agents.networks import ActorCritic
from sioux_marl.envs.config import episode_horizon
from sioux_marl.errors import ConfigError


class MAA2CPolicy:
    """Trained MAA2C nets behind the Policy interface (load one with :func:`~sioux_marl.agents.maa2c.load_policy`).

    ``act`` carries the LSTM state through the episode, takes argmax (``greedy``) or sampled
    actions and passes the action probabilities to the env as next step's fingerprints.
    ``trained_steps`` is the control steps the nets were trained for, ``train_seed`` the run's seed
    and ``trained_wall_s`` its training wall time (each None where unknown).
    """

    name = "maa2c"

    def __init__(
        self,
        model: ActorCritic,
        agents: Sequence[str],
        greedy: bool = True,
        *,
        mode: str,
        scenario: str,
        env_config: Mapping[str, Any] | None = None,
        trained_steps: int | None = None,
        train_seed: int | None = None,
        trained_wall_s: float | None = None,
    ):
        self.model, self.agents, self.greedy = model.eval(), list(agents), greedy
        self.mode, self.scenario, self.env_config = mode, scenario, dict(env_config or {})
        self.trained_steps, self.train_seed, self.trained_wall_s = trained_steps, train_seed, trained_wall_s

    def reset(self, env, seed: int) -> None:
        if list(env.possible_agents) != self.agents:
            raise ConfigError("env", list(env.possible_agents), f"an env with the trained agents {self.agents}")
        self._inputs = Inputs(self.agents, env.observation_layout, env.action_spaces)
        self._state = self.model.zero_state(1)  # LSTM memory starts empty each episode
        self._rng = np.random.default_rng(seed)

    def act(self, observations: Mapping[str, np.ndarray], env) -> dict[str, int]:
        with torch.no_grad():
            logits, self._state = self.model.act(self._inputs.pack([observations]), self._state)
        actions, probs = select_actions(logits[:, 0], self._rng, self.greedy)
        env.set_fingerprints(self._inputs.fingerprints(probs)[0])
        return self._inputs.actions(actions)[0]


def policy_about(policy: MAA2CPolicy, run_dir: str | Path) -> dict[str, Any]:
    """What an evaluation report records about the policy it evaluated (see :func:`write_report`)."""
    return {
        "run_dir": str(run_dir),
        "scenario": policy.scenario,
        "mode": policy.mode,
        "greedy": policy.greedy,
        "trained_steps": policy.trained_steps,
        "train_seed": policy.train_seed,
        "trained_wall_s": policy.trained_wall_s,
        "env_config": policy.env_config,
        "horizon_s": episode_horizon(policy.scenario, policy.env_config),
    }
