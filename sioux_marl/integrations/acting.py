"""Acting in the plain env with a model trained on the padded one (shared by the ``*_policy`` adapters).

A model trained through :class:`~sioux_marl.integrations.padding.PaddedParallelEnv` (TorchRL,
BenchMARL, RLlib, SuperSuit) expects each group's observations zero-padded to the group's longest
and scores ``max n`` actions per agent. :func:`sioux_marl.benchmark.evaluate` hands a policy the
plain env's observations and sends its actions to the plain env, so an adapter pads the
observations the same way and sends only real actions: scores of padded actions are masked out
before the choice, and an integer action ``a >= n`` that a model without masking returns becomes
``a % n``, which is what the padded env it was trained on did with it.
"""

from __future__ import annotations

import os
from collections.abc import Collection, Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from sioux_marl.errors import ConfigError, InvalidActionError
from sioux_marl.integrations.padding import Groups, resolve_groups


def infer_groups(ids: Collection[str], agents: Sequence[str]) -> dict[str, list[str]]:
    """The built-in grouping (``"prefix"``, ``"agent"`` or ``"all"``) whose group names are ``ids``.

    A trained model knows its groups (TorchRL) or modules (RLlib) by name only; these names say
    which grouping it was trained with.
    """
    for grouping in ("prefix", "agent", "all"):
        groups = resolve_groups(grouping, agents)
        if set(groups) == set(ids):
            return groups
    raise ConfigError(
        "groups",
        sorted(ids),
        f"the groups of 'prefix', 'agent' or 'all' over {list(agents)}; pass groups= for a custom grouping",
    )


class PaddedGroups:
    """The padded shapes a model trained over ``groups`` saw, read from the env it now acts in."""

    def __init__(self, env, groups: Groups):
        inner = getattr(env, "unwrapped", env)  # the real spaces, also under a PaddedParallelEnv
        agents = list(inner.possible_agents)
        self.groups = resolve_groups(groups, agents)
        self.n = {a: int(inner.action_space(a).n) for a in agents}
        size = {a: int(inner.observation_space(a).shape[0]) for a in agents}
        self.width = {g: max(size[a] for a in members) for g, members in self.groups.items()}
        self.n_max = {g: max(self.n[a] for a in members) for g, members in self.groups.items()}
        # built once: act() needs them at every step of every group
        self._masks = {
            g: np.arange(self.n_max[g])[None, :] < np.array([self.n[a] for a in members])[:, None]
            for g, members in self.groups.items()
        }

    def mask(self, group: str) -> np.ndarray:
        """[agents, max n] bool, True for each member's real actions (read-only: shared by every call)."""
        return self._masks[group]

    def batch(self, group: str, observations: Mapping[str, np.ndarray]) -> np.ndarray:
        """[agents, width] float32 in group order; zeros for a member not in ``observations``."""
        out = np.zeros((len(self.groups[group]), self.width[group]), np.float32)
        for i, agent in enumerate(self.groups[group]):
            if agent in observations:
                obs = np.asarray(observations[agent], np.float32).reshape(-1)
                out[i, : obs.shape[0]] = obs
        return out

    def check_width(self, group: str, width: int, n_actions: int) -> None:
        """Refuse a model whose input or output size is not this env's padded one for ``group``."""
        if (width, n_actions) != (self.width[group], self.n_max[group]):
            raise ConfigError(
                f"model of group {group!r}",
                f"{width} inputs, {n_actions} actions",
                f"{self.width[group]} inputs, {self.n_max[group]} actions (the padded spaces of this env's group)",
            )

    def actions(self, group: str, actions: np.ndarray, observations: Collection[str]) -> dict[str, int]:
        """Integer actions of a group's members (those in ``observations``), padded ones folded to ``a % n``."""
        actions = np.asarray(actions).reshape(-1)
        if actions.shape[0] != len(self.groups[group]) or not np.issubdtype(actions.dtype, np.integer):
            raise InvalidActionError(
                f"group {group!r}: the model returned {actions.dtype} actions of shape {actions.shape}; "
                f"expected {len(self.groups[group])} integers"
            )
        out = {}
        for agent, a in zip(self.groups[group], actions.tolist()):
            if agent in observations:
                if not 0 <= a < self.n_max[group]:
                    raise InvalidActionError(f"{agent}: the model chose action {a}, outside [0, {self.n_max[group]})")
                out[agent] = a % self.n[agent]
        return out

    def choose(
        self, group: str, scores: np.ndarray, observations: Collection[str], greedy: bool, rng: np.random.Generator
    ) -> dict[str, int]:
        """Actions from ``scores`` (logits, [agents, max n]) over real actions only: argmax or a sample."""
        scores = np.asarray(scores, np.float64)
        if scores.shape != (len(self.groups[group]), self.n_max[group]):
            raise InvalidActionError(
                f"group {group!r}: the model returned scores of shape {scores.shape}; "
                f"expected {(len(self.groups[group]), self.n_max[group])}"
            )
        logits = np.where(self.mask(group), scores, -np.inf)
        if greedy:
            chosen = logits.argmax(axis=1)
        else:
            p = np.exp(logits - logits.max(axis=1, keepdims=True))
            p /= p.sum(axis=1, keepdims=True)
            chosen = np.array([rng.choice(len(row), p=row) for row in p])
        return self.actions(group, chosen, observations)


@contextmanager
def seeded_torch(rng: np.random.Generator) -> Iterator[None]:
    """Run a block that samples from torch's global generator reproducibly, leaving that generator as it was."""
    import torch

    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(int(rng.integers(2**63)))
        yield


def path_from(path: str | os.PathLike | None, env_var: str, what: str) -> str:
    """``path``, else the environment variable's value; a typed error naming both when neither is set."""
    value = path if path is not None else os.environ.get(env_var)
    if not value:
        raise ConfigError("path", value, f"{what}, given as an argument or in ${env_var}")
    if not Path(value).exists():
        raise ConfigError("path", str(value), f"an existing file or folder: {what}")
    return str(value)
