"""Observations as plug-ins, per agent kind: the paper's (Eqs. 7-8, :mod:`~sioux_marl.envs.cooperation`)
by default, sumo-rl's default observation for the signal agents, or your own class with its own space.

    env = sioux_marl.parallel_env("sioux_falls", signal_observation="sumo_rl")
    env = sioux_marl.parallel_env("sioux_falls", signal_observation=MyObservation)
    env = sioux_marl.parallel_env("sioux_falls", signal_observation="my_pkg.obs:MyObservation")

An observation is a class. The env makes it once, ``cls(setup)`` with an :class:`ObservationSetup`
(the agents of its kind, the scenario, the env's config); it then gives

* ``space(agent)``: the agent's ``gymnasium`` space, asked once per agent (the env's
  ``observation_spaces``);
* ``__call__(view)``: per agent of its kind, its observation, from the
  :class:`~sioux_marl.envs.traffic_view.TrafficView` of the step just run (at reset: of the
  simulation's start, nothing halted or arrived yet);
* optionally ``layout(agent)``: block name -> slice of a flat Box observation (the env's
  ``observation_layout``; MAA2C feeds each block to its own layer). Without it: one block ``"obs"``;
* optionally ``reset()``: called at every episode's start, for an observation with memory.

The other kind keeps its own choice; with the paper's for the routing agents, they still see the
signal agents' waves and fingerprints (Eq. 8), and ``env.state()`` stays the paper's state
whatever the observations. A named class (``"module:Class"``) survives ``args.json`` and worker
processes. An observation's values are checked against its space at reset.

=============  ====================================================================================
signal agents
=============  ====================================================================================
``paper``      Eq. 7: waves of its own and the relevant signal agents' lanes, waits, the relevant
               routing agents' arrivals, fingerprints
``sumo_rl``    sumo-rl's default: the phase one-hot, a min-green flag (the phase has shown green
               ``min_green_s``, by default one control step), then per approach lane its density
               and its queue, each vehicles / (length / 7.5 m) clipped to 1
=============  ====================================================================================
routing agents
=============  ====================================================================================
``paper``      Eq. 8: arrivals of its own and the relevant routing agents' ODs, its downstream
               counts, the relevant signal agents' waves, fingerprints
=============  ====================================================================================
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from gymnasium import spaces

from sioux_marl.envs.traffic_view import TrafficView
from sioux_marl.errors import ConfigError

PAPER = "paper"
# Vehicle length plus minimum gap (SUMO's default passenger car, 5 m + 2.5 m): sumo-rl's unit of
# lane capacity.
VEHICLE_SPACE_M = 7.5


@dataclass(frozen=True)
class ObservationSetup:
    """What an observation class is made with: its kind's agents (env order), the scenario
    (:class:`~sioux_marl.scenario.Scenario`: signals with their phases and lanes, routing agents with
    their routes and downstream edges) and the env's config."""

    kind: str  # "signal" or "route"
    agents: tuple[str, ...]
    scenario: Any
    config: Any

    def signal(self, agent: str):
        """The scenario's :class:`~sioux_marl.scenario.model.Signal` of a signal agent."""
        return next(s for s in self.scenario.signals if s.agent_id == agent)

    def route_agent(self, agent: str):
        """The scenario's :class:`~sioux_marl.scenario.model.RouteAgent` of a routing agent."""
        return next(r for r in self.scenario.route_agents if r.agent_id == agent)


class SumoRLObservation:
    """sumo-rl's default traffic-signal observation (its ``DefaultObservationFunction``), read off
    a :class:`TrafficView`: ``[phase one-hot, min_green, density per lane, queue per lane]``."""

    def __init__(self, setup: ObservationSetup, min_green_s: float | None = None):
        self.min_green_s = float(setup.config.control_step_s if min_green_s is None else min_green_s)
        self._phases = {a: len(setup.signal(a).phases) for a in setup.agents}
        self._lanes = {a: len(setup.signal(a).approach_lanes) for a in setup.agents}
        self.agents = setup.agents

    def layout(self, agent: str) -> dict[str, slice]:
        p, n = self._phases[agent], self._lanes[agent]
        ends = np.cumsum([0, p, 1, n, n]).tolist()
        return {name: slice(a, b) for name, a, b in zip(("phase", "min_green", "density", "queue"), ends[:-1], ends[1:])}

    def space(self, agent: str) -> spaces.Box:
        return spaces.Box(0.0, 1.0, (self._phases[agent] + 1 + 2 * self._lanes[agent],), np.float32)

    def __call__(self, view: TrafficView) -> dict[str, np.ndarray]:
        capacity = view.lane_lengths / VEHICLE_SPACE_M
        density = np.minimum(1.0, view.counts / capacity)
        queue = np.minimum(1.0, view.halting / capacity)
        out = {}
        for i, agent in enumerate(self.agents):
            lanes = view.lane_slices[agent]
            one_hot = np.zeros(self._phases[agent])
            one_hot[int(view.phases[i])] = 1.0
            flag = [1.0 if view.green_s[i] >= self.min_green_s else 0.0]
            out[agent] = np.concatenate([one_hot, flag, density[lanes], queue[lanes]]).astype(np.float32)
        return out


SIGNAL_OBSERVATIONS: dict[str, Callable[..., Any] | None] = {PAPER: None, "sumo_rl": SumoRLObservation}
ROUTE_OBSERVATIONS: dict[str, Callable[..., Any] | None] = {PAPER: None}
KINDS = {"signal_observation": ("signal", SIGNAL_OBSERVATIONS), "route_observation": ("route", ROUTE_OBSERVATIONS)}


def resolve(field_name: str, choice: Any) -> type | Callable | None:
    """The class ``choice`` names for its kind, or None for the paper's; a ConfigError for anything else."""
    registry = KINDS[field_name][1]
    if isinstance(choice, str) and choice in registry:
        return registry[choice]
    if isinstance(choice, str) and ":" in choice:
        module, _, attr = choice.partition(":")
        try:
            obj = getattr(importlib.import_module(module), attr)
        except (ImportError, AttributeError) as exc:
            raise ConfigError(field_name, choice, f"an importable 'module:Class' ({type(exc).__name__}: {exc})") from None
        choice = obj
    if callable(choice) and not isinstance(choice, str):
        return choice
    raise ConfigError(field_name, choice, f"one of {sorted(registry)}, 'module:Class', or a class made with an ObservationSetup")


class Observations:
    """One kind's plug-in observation in the env: its spaces and layouts, made once; its values,
    checked at the episode's first call against those spaces."""

    def __init__(self, field_name: str, choice: Any, agents: tuple[str, ...], scenario: Any, config: Any):
        self.field_name = field_name
        self.agents = agents
        cls = resolve(field_name, choice)
        self._fn = cls(ObservationSetup(KINDS[field_name][0], agents, scenario, config))
        name = getattr(cls, "__qualname__", repr(cls))
        for method in ("space", "__call__"):
            if not callable(getattr(self._fn, method, None)):
                need = "a class whose instances have space(agent) and __call__(view)"
                raise ConfigError(field_name, name, f"{need}; it has no {method}")
        self.spaces = {a: self._fn.space(a) for a in agents}
        for a, space in self.spaces.items():
            if not isinstance(space, spaces.Space):
                raise ConfigError(field_name, name, f"space({a!r}) returning a gymnasium Space, not {type(space).__name__}")
        make_layout = getattr(self._fn, "layout", None)
        whole = {a: {"obs": slice(0, spaces.flatdim(self.spaces[a]))} for a in agents}
        self.layouts = {a: make_layout(a) for a in agents} if callable(make_layout) else whole
        self._name = name
        self._checked = False

    def reset(self) -> None:
        if callable(getattr(self._fn, "reset", None)):
            self._fn.reset()
        self._checked = False

    def __call__(self, view: TrafficView) -> Mapping[str, Any]:
        out = self._fn(view)
        if not self._checked:
            missing = [a for a in self.agents if a not in out]
            if missing:
                raise ValueError(f"observation {self._name} gave none for agent(s) {missing}")
            for a in self.agents:
                if not self.spaces[a].contains(_as_space_value(self.spaces[a], out[a])):
                    raise ValueError(f"observation {self._name} of {a!r} is outside its space {self.spaces[a]}: {out[a]!r}")
            self._checked = True
        return out


def _as_space_value(space: spaces.Space, value: Any) -> Any:
    return np.asarray(value, dtype=space.dtype) if isinstance(space, spaces.Box) else value


def check(field_name: str, choice: Any) -> None:
    """Raise ConfigError unless ``choice`` names an observation of its kind."""
    resolve(field_name, choice)


def is_paper(choice: Any) -> bool:
    return isinstance(choice, str) and choice == PAPER
