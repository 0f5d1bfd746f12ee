"""What a reward or an observation may read of the traffic: a read-only view, made at the end of
every control step (and at reset, for observations), so that nobody reaches into ``env.sim``.

Per signal agent (``view.signal_agents`` order) it gives the phase chosen and how long its green has
shown; per approach lane (``view.lanes``: every signal agent's approach lanes, agent after agent,
``view.lane_slices[agent]`` each agent's) the halting vehicle-seconds over the step, the queue, the
count, the first vehicle's waiting time, the accumulated waiting time, the speeds, the length; per
signal agent its outgoing lanes' count; per routing agent (``view.route_agents`` order) its OD's
vehicles arrived during the step, on its upstream edge (the ones it routes), in the network, and
the counts on its downstream edges. The arrays that come with the step are fields; the rest are
read from SUMO when first asked for, once per view, so a function pays only for what it reads.
These names and meanings are stable: a function written against them keeps working.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np


@dataclass(frozen=True)
class ViewSource:
    """The env's parts a view reads from, fixed for the env's life (built once, not per step)."""

    sim: Any  # sioux_marl.sim.Simulation
    watch: Any  # envs.signals.LaneWatch of every signal's approach lanes
    routes: Any  # envs.routing.RouteBank of the routing agents
    out_lanes: tuple[str, ...]  # the controlled signal agents' outgoing lanes ...
    out_owner: np.ndarray  # ... and the index of the agent each belongs to
    lane_lengths: np.ndarray  # per lane of ``watch.lanes`` (m)


@dataclass
class TrafficView:
    """The traffic at the end of a control step, as rewards and observations read it."""

    config: Any  # the env's EnvConfig: coefficients such as alpha1, alpha2, control_step_s
    signal_agents: tuple[str, ...]
    route_agents: tuple[str, ...]
    lanes: tuple[str, ...]
    halting_seconds: np.ndarray  # per lane: vehicle-seconds halting during the step
    halting: np.ndarray  # per lane: vehicles halting at the step's end (its queue)
    arrived: np.ndarray  # per routing agent: its OD's vehicles arrived during the step
    phases: np.ndarray  # per signal agent: the index of its phase (of its phase set) now
    green_s: np.ndarray  # per signal agent: seconds its phase has shown green, up to now
    _src: ViewSource = field(repr=False)

    @property
    def lane_slices(self) -> Mapping[str, slice]:
        """Per signal agent: where its approach lanes sit in the per-lane arrays."""
        return self._src.watch.slices

    @property
    def lane_lengths(self) -> np.ndarray:
        """Per lane: its length (m)."""
        return self._src.lane_lengths

    def per_signal(self, values: np.ndarray) -> np.ndarray:
        """A per-lane array summed over each signal agent's approach lanes."""
        return self._src.watch.per_signal(np.asarray(values, dtype=float))[: len(self.signal_agents)]

    @cached_property
    def first_wait(self) -> np.ndarray:
        """Per lane: the waiting time (s) of its first vehicle; 0 where nothing halts."""
        return self._src.sim.lead_waiting_times(self.lanes, self.halting)

    @cached_property
    def counts(self) -> np.ndarray:
        """Per lane: the vehicles on it now."""
        return self._src.sim.lane_counts(self.lanes)

    @cached_property
    def out_counts(self) -> np.ndarray:
        """Per signal agent: the vehicles on its outgoing lanes now."""
        src = self._src
        return np.bincount(src.out_owner, src.sim.lane_counts(src.out_lanes), minlength=len(self.signal_agents))

    @cached_property
    def accumulated_waiting(self) -> np.ndarray:
        """Per lane: the accumulated waiting time (s) of the vehicles on it now, summed."""
        return self._src.sim.lane_accumulated_waiting(self.lanes)

    @cached_property
    def speed_ratios(self) -> tuple[np.ndarray, np.ndarray]:
        """Per lane: the sum over its vehicles of speed / allowed speed, and their number."""
        return self._src.sim.lane_speed_ratios(self.lanes)

    @cached_property
    def od_running(self) -> np.ndarray:
        """Per routing agent: its OD's vehicles in the network now."""
        return self._src.routes.running(self._src.sim)

    @cached_property
    def od_upstream(self) -> np.ndarray:
        """Per routing agent: its OD's compliant vehicles on its upstream edge now, the ones its
        action routes (the paper's arrival state before normalisation)."""
        return self._src.routes.arrival(self._src.sim)

    @cached_property
    def downstream_counts(self) -> dict[str, np.ndarray]:
        """Per routing agent: the vehicles now on each of its downstream edges (its scenario order)."""
        routes = self._src.routes
        flat = self._src.sim.edge_counts(routes.down_edges)
        bounds = np.cumsum([0, *(len(ra.downstream) for ra in routes.agents)])
        return {ra.agent_id: flat[a:b] for ra, a, b in zip(routes.agents, bounds[:-1], bounds[1:])}
