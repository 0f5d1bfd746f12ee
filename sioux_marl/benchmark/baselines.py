"""Classical baselines behind the :class:`~sioux_marl.benchmark.policy.Policy` interface.

Signal policies (act for ``signal_*`` agents):

* :class:`FixedTimePolicy` — the scenario's plan (``green_s`` per phase, then the transition),
  expressed as actions, so it runs in any mode; ``signal_program="fixed"`` is the same plan run by
  SUMO itself when signals are not agents;
* :class:`MaxPressurePolicy` — the phase with the largest pressure, Σ over its green links of
  (vehicles on the incoming lane − vehicles on the outgoing lane) (Varaiya's max-pressure);
* :class:`LongestQueuePolicy` — greedy: the phase whose green links serve the most halting vehicles.

SUMO's actuated control is an env setting (``signal_program="actuated"`` in routing mode), not a
policy: SUMO extends greens from its own detectors.

Routing policies (act for ``route_*`` agents): :class:`PredefinedRoutePolicy` (everyone keeps the
first route of Table B.2), :class:`RandomSplitPolicy` (a uniformly random route each step) and
:class:`TravelTimePolicy` (the route with the least current travel time over its remaining edges,
from SUMO's edge travel-time estimates). :class:`CombinedPolicy` joins a signal and a routing policy.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from sioux_marl.scenario.model import Signal

__all__ = [
    "green_matrix",
    "max_pressure_phase",
    "longest_queue_phase",
    "fastest_route",
    "FixedTimePolicy",
    "MaxPressurePolicy",
    "LongestQueuePolicy",
    "PredefinedRoutePolicy",
    "RandomSplitPolicy",
    "TravelTimePolicy",
    "CombinedPolicy",
]


def green_matrix(signal: Signal) -> np.ndarray:
    """(phases x links) True where the phase gives the link green (``G`` or ``g``)."""
    return np.array([[c in "Gg" for c in p.state] for p in signal.phases], dtype=bool)


def max_pressure_phase(green: np.ndarray, in_counts: np.ndarray, out_counts: np.ndarray) -> int:
    """Index of the phase with the largest Σ (in − out) over its green links; ties: lowest index."""
    return int(np.argmax(green.astype(float) @ (in_counts - out_counts)))


def longest_queue_phase(green: np.ndarray, link_lane: np.ndarray, lane_queue: np.ndarray) -> int:
    """Phase serving the most halting vehicles; a lane shared by several green links counts once."""
    served = np.zeros((green.shape[0], len(lane_queue)), dtype=bool)
    for phase in range(green.shape[0]):
        served[phase, link_lane[green[phase]]] = True
    return int(np.argmax(served.astype(float) @ lane_queue))


def fastest_route(tail_edges: list[np.ndarray], travel_time: np.ndarray) -> int:
    """Index of the route whose remaining edges (indices into ``travel_time``) take least time."""
    return int(np.argmin([travel_time[ix].sum() for ix in tail_edges]))


def _signals_of(env) -> list[Signal]:
    by_id = {s.agent_id: s for s in env.scenario.signals}
    return [by_id[a] for a in env.possible_agents if a in by_id]


class FixedTimePolicy:
    name = "fixed_time"

    def reset(self, env, seed: int) -> None:
        cfg = env.config
        # phase k is chosen for ceil((green_k + transition) / step) steps: one shows the transition
        self._cycles = {
            s.agent_id: np.concatenate(
                [[k] * int(np.ceil((p.green_s + cfg.transition_s) / cfg.control_step_s)) for k, p in enumerate(s.phases)]
            )
            for s in _signals_of(env)
        }
        self._t = 0

    def act(self, observations: Mapping[str, np.ndarray], env) -> dict[str, int]:
        t, self._t = self._t, self._t + 1
        return {a: int(c[t % len(c)]) for a, c in self._cycles.items() if a in observations}


class _LanePolicy:
    """Shared set-up of the lane-reading signal policies: one batched read of all lanes per step."""

    def reset(self, env, seed: int) -> None:
        signals = _signals_of(env)
        lanes = sorted({lane for s in signals for lane in (*s.link_lanes, *s.link_out_lanes)})
        index = {lane: i for i, lane in enumerate(lanes)}
        self._lanes = lanes
        self._plans = [
            (
                s.agent_id,
                green_matrix(s),
                np.array([index[x] for x in s.link_lanes]),
                np.array([index[x] for x in s.link_out_lanes]),
            )
            for s in signals
        ]


class MaxPressurePolicy(_LanePolicy):
    name = "max_pressure"

    def act(self, observations: Mapping[str, np.ndarray], env) -> dict[str, int]:
        counts = env.sim.lane_counts(self._lanes)
        return {a: max_pressure_phase(g, counts[i], counts[o]) for a, g, i, o in self._plans if a in observations}


class LongestQueuePolicy(_LanePolicy):
    name = "longest_queue"

    def act(self, observations: Mapping[str, np.ndarray], env) -> dict[str, int]:
        queue = env.sim.lane_halting(self._lanes)
        return {a: longest_queue_phase(g, i, queue) for a, g, i, _ in self._plans if a in observations}


def _route_agents_of(env):
    by_id = {ra.agent_id: ra for ra in env.scenario.route_agents}
    return [by_id[a] for a in env.possible_agents if a in by_id]


class PredefinedRoutePolicy:
    name = "predefined_route"

    def reset(self, env, seed: int) -> None:
        # the action whose route has the lowest index: route 0, the pre-defined one, where present
        self._actions = {ra.agent_id: int(np.argmin(ra.routes)) for ra in _route_agents_of(env)}

    def act(self, observations: Mapping[str, np.ndarray], env) -> dict[str, int]:
        return {a: k for a, k in self._actions.items() if a in observations}


class RandomSplitPolicy:
    name = "random_split"

    def reset(self, env, seed: int) -> None:
        self._rng = np.random.default_rng(seed)
        self._n = {ra.agent_id: len(ra.routes) for ra in _route_agents_of(env)}

    def act(self, observations: Mapping[str, np.ndarray], env) -> dict[str, int]:
        return {a: int(self._rng.integers(n)) for a, n in self._n.items() if a in observations}


class TravelTimePolicy:
    name = "travel_time"

    def reset(self, env, seed: int) -> None:
        ras = _route_agents_of(env)
        ods = {od.index: od for od in env.scenario.ods}
        # the upstream edge is common to every action, so only the edges after the fork decide
        tails = {ra.agent_id: [edges[1:] for edges in ra.remaining_edges(ods[ra.od])] for ra in ras}
        self._edges = sorted({e for t in tails.values() for edges in t for e in edges})
        index = {e: i for i, e in enumerate(self._edges)}
        self._tails = {a: [np.array([index[e] for e in edges]) for edges in t] for a, t in tails.items()}

    def act(self, observations: Mapping[str, np.ndarray], env) -> dict[str, int]:
        times = env.sim.edge_travel_times(self._edges)
        return {a: fastest_route(tails, times) for a, tails in self._tails.items() if a in observations}


class CombinedPolicy:
    """A signal policy for ``signal_*`` agents and a routing policy for ``route_*`` agents."""

    def __init__(self, signals, routes):
        self.signals, self.routes = signals, routes
        self.name = f"{signals.name}+{routes.name}"

    def reset(self, env, seed: int) -> None:
        self.signals.reset(env, seed)
        self.routes.reset(env, seed)

    def act(self, observations: Mapping[str, np.ndarray], env) -> dict[str, int]:
        return self.signals.act(observations, env) | self.routes.act(observations, env)
