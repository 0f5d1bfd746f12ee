"""Pad observation and action spaces so that agents can share one network (parameter sharing).

sioux_marl's agents have different observation lengths and action counts. Libraries that stack
agents into one batch (SuperSuit's vector envs, TorchRL groups, an RLlib module shared by several
agents) need identical spaces, at least within a group. :class:`PaddedParallelEnv` gives every
agent of a group the group's largest spaces:

* observations are padded with zeros at the end to the group's longest observation (the original
  values keep their positions, so ``env.observation_layout`` slices still apply);
* actions become ``Discrete(max n)`` of the group. An action ``a >= n`` (a padded, invalid one) is
  **mapped to the valid action ``a % n``**, so learners without masking still work; and an
  ``action_mask`` (int8, 1 = valid) tells maskable learners which actions are real. It is put in
  ``infos[agent]["action_mask"]`` (``action_mask="info"``, default: observations stay flat Boxes,
  which TorchRL and SuperSuit expect), or the observation becomes ``{"observation", "action_mask"}``
  (``action_mask="obs"``, PettingZoo's convention), or left out (``None``).

Usage::

    from sioux_marl.integrations import padded_parallel_env
    env = padded_parallel_env("paper_example", groups="all", horizon_s=300)   # one shape for all
    env = padded_parallel_env("sioux_falls", groups="prefix")                  # per signal/route

Built from a factory (as :func:`padded_parallel_env` does), the wrapper pickles as "build a new
one", so SuperSuit and others can copy it into worker processes (the env itself, holding a live
simulation, cannot be pickled).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from functools import partial
from typing import Any, Literal

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from sioux_marl.errors import ConfigError
from sioux_marl.scenario.model import agent_kind

Groups = Literal["all", "prefix", "agent"] | Mapping[str, Sequence[str]]
MaskMode = Literal["info", "obs"] | None


def prefix_groups(agents: Sequence[str]) -> dict[str, list[str]]:
    """``{"signal": [...], "route": [...]}``: agents grouped by kind (:func:`~sioux_marl.scenario.model.agent_kind`)."""
    groups: dict[str, list[str]] = {}
    for agent in agents:
        groups.setdefault(agent_kind(agent), []).append(agent)
    return groups


def pad_kind(env: ParallelEnv, observations: Mapping[str, np.ndarray], kind: str) -> tuple[list[str], np.ndarray]:
    """One agent kind's observations (``"signal"`` or ``"route"``) as one array, for a hand-written
    policy per kind: ``(agents, array)``, one float32 row per agent of that kind in the env's order,
    zero-padded at the end to the kind's widest observation, as ``PaddedParallelEnv(groups="prefix")``
    pads them; the row of an agent absent from ``observations`` is zeros."""
    members = [a for a in env.possible_agents if agent_kind(a) == kind]
    if not members:
        raise ConfigError("kind", kind, f"an agent kind of this env: {sorted({agent_kind(a) for a in env.possible_agents})}")
    out = np.zeros((len(members), max(int(env.observation_space(a).shape[0]) for a in members)), np.float32)
    for i, a in enumerate(members):
        if a in observations:
            o = np.asarray(observations[a], dtype=np.float32)
            out[i, : o.shape[0]] = o
    return members, out


def resolve_groups(groups: Groups, agents: Sequence[str]) -> dict[str, list[str]]:
    """A group map from ``"all"`` (one group ``"agents"``), ``"prefix"``, ``"agent"`` or a mapping."""
    if groups == "all":
        return {"agents": list(agents)}
    if groups == "prefix":
        return prefix_groups(agents)
    if groups == "agent":
        return {a: [a] for a in agents}
    if isinstance(groups, Mapping):
        out = {str(g): list(members) for g, members in groups.items()}
        listed = [a for members in out.values() for a in members]
        if sorted(listed) != sorted(agents):
            raise ConfigError("groups", groups, f"a mapping listing every agent exactly once: {list(agents)}")
        return out
    raise ConfigError("groups", groups, "'all', 'prefix', 'agent' or a mapping group -> agents")


class PaddedParallelEnv(ParallelEnv):
    """A ParallelEnv whose agents have identical (padded) spaces within each group."""

    def __init__(self, env: ParallelEnv | Callable[[], ParallelEnv], *, groups: Groups = "all", action_mask: MaskMode = "info"):
        if action_mask not in ("info", "obs", None):
            raise ConfigError("action_mask", action_mask, "'info', 'obs' or None")
        # A factory (not an env) is kept so that pickling rebuilds a fresh env (see __reduce__).
        self._factory = None if isinstance(env, ParallelEnv) else env
        self.env = env if isinstance(env, ParallelEnv) else env()
        self._groups_arg, self._mask_mode = groups, action_mask
        self.possible_agents = list(self.env.possible_agents)
        self.groups = resolve_groups(groups, self.possible_agents)
        self.metadata = getattr(self.env, "metadata", {})
        self.render_mode = getattr(self.env, "render_mode", None)
        self._size: dict[str, int] = {a: int(self.env.observation_space(a).shape[0]) for a in self.possible_agents}
        self._n: dict[str, int] = {a: int(self.env.action_space(a).n) for a in self.possible_agents}
        self.observation_spaces: dict[str, spaces.Space] = {}
        self.action_spaces: dict[str, spaces.Discrete] = {}
        self._masks: dict[str, np.ndarray] = {}
        self._width: dict[str, int] = {}
        for members in self.groups.values():
            self._build_group(members)

    def _build_group(self, members: list[str]) -> None:
        width, n_max = max(self._size[a] for a in members), max(self._n[a] for a in members)
        # Elementwise bounds over the members, padded entries bounded by the 0 they hold.
        lows = [np.pad(self.env.observation_space(a).low, (0, width - self._size[a])) for a in members]
        highs = [np.pad(self.env.observation_space(a).high, (0, width - self._size[a])) for a in members]
        box = spaces.Box(np.min(lows, axis=0), np.max(highs, axis=0), (width,), np.float32)
        obs_space: spaces.Space = box
        if self._mask_mode == "obs":
            obs_space = spaces.Dict({"observation": box, "action_mask": spaces.Box(0, 1, (n_max,), np.int8)})
        action_space = spaces.Discrete(n_max)
        for a in members:  # one shared object per group, so equality checks are trivially true
            self.observation_spaces[a], self.action_spaces[a], self._width[a] = obs_space, action_space, width
            self._masks[a] = (np.arange(n_max) < self._n[a]).astype(np.int8)

    # --- spaces and pass-throughs ------------------------------------------------------------
    def observation_space(self, agent: str) -> spaces.Space:
        return self.observation_spaces[agent]

    def action_space(self, agent: str) -> spaces.Discrete:
        return self.action_spaces[agent]

    def action_mask(self, agent: str) -> np.ndarray:
        """int8 mask of the padded action space: 1 for the agent's real actions."""
        return self._masks[agent].copy()

    @property
    def agents(self) -> list[str]:  # type: ignore[override]
        return self.env.agents

    @property
    def unwrapped(self) -> ParallelEnv:
        return self.env.unwrapped

    @property
    def state_space(self) -> spaces.Space:
        return self.env.state_space

    def state(self) -> np.ndarray:
        return self.env.state()

    def render(self) -> Any:
        return self.env.render()

    def close(self) -> None:
        self.env.close()

    def __getattr__(self, name: str) -> Any:
        # Only reached for attributes this wrapper lacks (episode_metrics, scenario, config...).
        if name.startswith("_") or name == "env":
            raise AttributeError(name)
        return getattr(self.env, name)

    def __reduce__(self):
        if self._factory is None:
            raise TypeError(
                "PaddedParallelEnv built from an env instance cannot be copied to another process; "
                "pass a factory instead, e.g. padded_parallel_env(...) or "
                "PaddedParallelEnv(functools.partial(sioux_marl.parallel_env, ...))"
            )
        return (partial(PaddedParallelEnv, groups=self._groups_arg, action_mask=self._mask_mode), (self._factory,))

    # --- data ----------------------------------------------------------------------------------
    def _pad_obs(self, obs: Mapping[str, np.ndarray]) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for a, o in obs.items():
            padded = np.zeros(self._width[a], np.float32)
            padded[: self._size[a]] = o
            out[a] = {"observation": padded, "action_mask": self._masks[a].copy()} if self._mask_mode == "obs" else padded
        return out

    def _add_masks(self, infos: Mapping[str, dict]) -> dict[str, dict]:
        if self._mask_mode != "info":
            return dict(infos)
        return {a: {**info, "action_mask": self._masks[a].copy()} for a, info in infos.items()}

    def reset(self, seed: int | None = None, options: dict | None = None):
        obs, infos = self.env.reset(seed=seed, options=options)
        return self._pad_obs(obs), self._add_masks(infos)

    def step(self, actions: Mapping[str, Any]):
        obs, rewards, terms, truncs, infos = self.env.step({a: self._real_action(a, v) for a, v in actions.items()})
        return self._pad_obs(obs), rewards, terms, truncs, self._add_masks(infos)

    def _real_action(self, agent: str, value: Any) -> Any:
        """A padded (invalid) action ``a >= n`` becomes ``a % n``; anything else is left for the env's checks."""
        if isinstance(value, np.ndarray) and value.ndim == 0:
            value = value.item()
        if agent in self._n and isinstance(value, (int, np.integer)) and not isinstance(value, (bool, np.bool_)) and value >= 0:
            return int(value) % self._n[agent]
        return value

    def set_fingerprints(self, probabilities: Mapping[str, np.ndarray]) -> None:
        """Padded action probabilities folded onto the real actions (the same ``a % n`` map)."""
        folded = {}
        for a, p in probabilities.items():
            p, n = np.asarray(p, dtype=np.float64), self._n[a]
            folded[a] = np.bincount(np.arange(p.shape[0]) % n, weights=p, minlength=n)[:n] if p.ndim == 1 else p
        self.env.set_fingerprints(folded)


def padded_parallel_env(
    scenario: Any = "sioux_falls", mode: str = "joint", *, groups: Groups = "all", action_mask: MaskMode = "info", **config: Any
) -> PaddedParallelEnv:
    """``sioux_marl.parallel_env(scenario, mode, **config)`` with padded spaces (picklable)."""
    from sioux_marl.envs.sioux_env import parallel_env

    return PaddedParallelEnv(partial(parallel_env, scenario, mode, **config), groups=groups, action_mask=action_mask)
