"""Local rewards as plug-ins, per agent kind or per agent: the paper's by default (Eq. 3 for the
signal agents, Eq. 6 for the routing agents), the common ones of the traffic-signal literature, or
your own.

    env = sioux_marl.parallel_env("sioux_falls", signal_reward="pressure", route_reward="travel_time")
    env = sioux_marl.parallel_env("sioux_falls", signal_reward={"signal_4": "queue"})  # the others: Eq. 3
    env = sioux_marl.parallel_env("sioux_falls", signal_reward=my_reward)               # a callable
    env = sioux_marl.parallel_env("sioux_falls", signal_reward="my_pkg.rewards:my_reward")  # by name

A reward is a function of a :class:`TrafficView` (what it may read at the end of a control step)
returning one local reward per agent of its kind, in ``view.signal_agents`` or
``view.route_agents`` order. A class with a ``reset()`` method is a stateful reward: it is made
once per env and reset at every episode's start. Whichever local reward is chosen, Eqs. 9-12 share
it with the relevant agents, then it is divided by the receiving agent's factor
(``signal_reward_norm``, ``route_reward_norm``: the paper's 400 and 100 fit Eqs. 3 and 6; other
rewards may want others) and clipped. ``"module:function"`` names survive ``args.json`` and worker
processes; a callable must be picklable for a vector env (a module-level function is).

=================  ===============================================================================
signal agents
=================  ===============================================================================
``paper``          Eq. 3: minus the approach lanes' halting vehicle-seconds over the step plus
                   ``alpha1`` times each lane's first vehicle's waiting time
``queue``          minus the vehicles halting on the approach lanes at the step's end
``diff_waiting``   sumo-rl's diff-waiting-time: the fall, since the last step, of the accumulated
                   waiting time of the vehicles on the approach lanes, in units of 100 s
``pressure``       sumo-rl's pressure: vehicles on the outgoing lanes minus on the approach lanes
``average_speed``  sumo-rl's average speed: the mean over the approach lanes' vehicles of speed /
                   allowed speed (1 where there is none)
=================  ===============================================================================
routing agents
=================  ===============================================================================
``paper``          Eq. 6: ``alpha2`` times the agent's OD's vehicles arrived during the step
``travel_time``    minus the vehicle-seconds its OD's vehicles spent in the network during the
                   step (the step's length times how many are in it at its end)
=================  ===============================================================================
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from sioux_marl.envs.traffic_view import TrafficView
from sioux_marl.errors import ConfigError


def paper_signal(view: TrafficView) -> np.ndarray:
    """Eq. 3."""
    return -view.per_signal(view.halting_seconds + view.config.alpha1 * view.first_wait)


def queue(view: TrafficView) -> np.ndarray:
    return -view.per_signal(view.halting)


def pressure(view: TrafficView) -> np.ndarray:
    return view.out_counts - view.per_signal(view.counts)


def average_speed(view: TrafficView) -> np.ndarray:
    sums, counts = view.speed_ratios
    s, n = view.per_signal(sums), view.per_signal(counts)
    return np.divide(s, n, out=np.ones_like(s), where=n > 0)


class DiffWaiting:
    """sumo-rl's diff-waiting-time: last step's accumulated waiting minus this step's, / 100 s."""

    def __init__(self) -> None:
        self._last: np.ndarray | None = None

    def reset(self) -> None:
        self._last = None

    def __call__(self, view: TrafficView) -> np.ndarray:
        now = view.per_signal(view.accumulated_waiting) / 100.0
        last = np.zeros_like(now) if self._last is None else self._last
        self._last = now
        return last - now


def paper_route(view: TrafficView) -> np.ndarray:
    """Eq. 6."""
    return view.config.alpha2 * view.arrived


def travel_time(view: TrafficView) -> np.ndarray:
    return -float(view.config.control_step_s) * view.od_running


SIGNAL_REWARDS: dict[str, Callable[[], Callable]] = {
    "paper": lambda: paper_signal,
    "queue": lambda: queue,
    "diff_waiting": DiffWaiting,
    "pressure": lambda: pressure,
    "average_speed": lambda: average_speed,
}
ROUTE_REWARDS: dict[str, Callable[[], Callable]] = {"paper": lambda: paper_route, "travel_time": lambda: travel_time}
KINDS = {"signal_reward": SIGNAL_REWARDS, "route_reward": ROUTE_REWARDS}


def check(field_name: str, choice: Any) -> None:
    """Raise ConfigError unless ``choice`` names a reward: a registered name, ``module:function``,
    a callable, or a mapping of agent ids to those."""
    _make(field_name, choice, ())


class Rewards:
    """One kind's local rewards for the env: built once per env (a stateful reward's state is its
    own), reset at every episode, evaluated once per step per distinct reward."""

    def __init__(self, field_name: str, choice: Any, agents: tuple[str, ...]):
        self.agents = agents
        self._fns, self._pick = _make(field_name, choice, agents)

    def reset(self) -> None:
        for fn in self._fns:
            if hasattr(fn, "reset"):
                fn.reset()

    def __call__(self, view: TrafficView) -> np.ndarray:
        if not self.agents:
            return np.zeros(0)
        values = [np.asarray(fn(view), dtype=float).reshape(-1) for fn in self._fns]
        for fn, v in zip(self._fns, values):
            if v.shape != (len(self.agents),):
                raise ValueError(f"reward {_name(fn)} returned {v.shape[0]} values for the {len(self.agents)} agents of its kind")
        if len(values) == 1:
            return values[0]
        return np.array([values[k][i] for i, k in enumerate(self._pick)])


def _make(field_name: str, choice: Any, agents: tuple[str, ...]) -> tuple[list[Callable], list[int]]:
    """The distinct reward functions and, per agent, the index of its own."""
    if isinstance(choice, Mapping):
        unknown = sorted(set(choice) - set(agents)) if agents else []
        if unknown:
            raise ConfigError(
                field_name, dict(choice), f"a mapping of this kind's agents {list(agents)} to rewards; not {unknown}"
            )
        names = ["paper", *dict.fromkeys(choice.values())]
        fns = [_one(field_name, n) for n in names]
        pick = [names.index(choice.get(a, "paper")) for a in agents]
        return fns, pick
    return [_one(field_name, choice)], [0] * len(agents)


def _one(field_name: str, choice: Any) -> Callable:
    registry = KINDS[field_name]
    if isinstance(choice, str) and choice in registry:
        return registry[choice]()
    if isinstance(choice, str) and ":" in choice:
        module, _, attr = choice.partition(":")
        try:
            obj = getattr(importlib.import_module(module), attr)
        except (ImportError, AttributeError) as exc:
            raise ConfigError(field_name, choice, f"an importable 'module:function' ({type(exc).__name__}: {exc})") from None
        return obj() if isinstance(obj, type) else obj
    if isinstance(choice, type):
        return choice()
    if callable(choice):
        return choice
    raise ConfigError(
        field_name, choice, f"one of {sorted(registry)}, 'module:function', a callable, or a mapping of agent ids to these"
    )


def _name(fn: Callable) -> str:
    return getattr(fn, "__qualname__", type(fn).__qualname__)
