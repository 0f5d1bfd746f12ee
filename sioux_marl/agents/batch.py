"""One batch of the rollout, as an update reads it (:class:`Batch`)."""

from __future__ import annotations

from dataclasses import dataclass

from torch import Tensor

from sioux_marl.agents.networks import State


@dataclass(frozen=True)
class Batch:
    """``T`` control steps of some envs: the nets' inputs, the actions taken, the rewards, and the
    LSTM states of both towers at the batch's start (an update re-runs the batch from them).

    Envs are dim 2 of the inputs, actions and rewards and dim 1 of the LSTM states.
    """

    x: dict[str, Tensor]
    """Per agent kind, the padded inputs of each step, (n_kind, T, n_envs, width)."""
    x_next: dict[str, Tensor]
    """Per agent kind, the inputs after the last step, (n_kind, 1, n_envs, width): they bootstrap."""
    policy_state: State
    """Policy LSTM (h, c) at the batch's start, each (n_agents, n_envs, lstm_size)."""
    value_state: State
    """Value LSTM (h, c) at the batch's start, each (n_agents, n_envs, lstm_size)."""
    actions: Tensor
    """Actions taken, (T, n_agents, n_envs)."""
    rewards: Tensor
    """Rewards received, (T, n_agents, n_envs)."""
    terminal: bool
    """The episode ended in a terminal state after the last step (bootstrap with zero); False: it
    goes on or was truncated (bootstrap with the value of ``x_next``)."""

    def envs(self, envs: slice) -> Batch:
        """The part of the batch that belongs to ``envs``."""
        return Batch(
            x={k: v[:, :, envs] for k, v in self.x.items()},
            x_next={k: v[:, :, envs] for k, v in self.x_next.items()},
            policy_state=tuple(s[:, envs] for s in self.policy_state),
            value_state=tuple(s[:, envs] for s in self.value_state),
            actions=self.actions[:, :, envs],
            rewards=self.rewards[:, :, envs],
            terminal=self.terminal,
        )
