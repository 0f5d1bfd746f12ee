"""Routing agents (Eqs. 4-6, SPEC "Agents"): who is on the upstream edge, rerouting, arrivals.

Vehicle ids are ``<od>.<k>`` (see :mod:`.demand`), so a vehicle's OD is read off its id. At each
control step every compliant vehicle of an RA's OD on its upstream edge gets the chosen route's
remaining edges; non-compliant vehicles keep the pre-defined route. *arrival* counts the compliant
vehicles of the OD on the upstream edge (the ones the RA decides for); *down* counts all vehicles on
each downstream edge.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Sequence

import numpy as np

from sioux_marl.envs.cooperation import down_state
from sioux_marl.scenario.model import OD, RouteAgent


def od_of(vehicle: str) -> int:
    return int(vehicle.split(".", 1)[0])


class RouteBank:
    def __init__(self, route_agents: Sequence[RouteAgent], ods: Iterable[OD]):
        self.agents = tuple(route_agents)
        by_index = {od.index: od for od in ods}
        # remaining edges from the upstream edge on, per agent and action
        self._tails = [
            [by_index[ra.od].routes[r].edges[ra.fork_position - 1:] for r in ra.routes] for ra in self.agents
        ]
        self.down_edges: tuple[str, ...] = tuple(e for ra in self.agents for e, _ in ra.downstream)
        self.down_distance = np.array([d for ra in self.agents for _, d in ra.downstream], dtype=float)
        bounds = np.cumsum([0, *(len(ra.downstream) for ra in self.agents)])
        self.down_slices = {ra.agent_id: slice(int(a), int(b)) for ra, a, b in zip(self.agents, bounds[:-1], bounds[1:])}
        self.noncompliant: frozenset[str] = frozenset()

    def reset(self, noncompliant: Iterable[str]) -> None:
        self.noncompliant = frozenset(noncompliant)

    def _controlled(self, sim, ra: RouteAgent) -> list[str]:
        return [v for v in sim.edge_vehicles(ra.upstream) if od_of(v) == ra.od and v not in self.noncompliant]

    def apply(self, sim, actions: Sequence[int]) -> int:
        """Reroute the controlled vehicles; returns how many routes were set."""
        n = 0
        for i, (ra, a) in enumerate(zip(self.agents, actions)):
            for v in self._controlled(sim, ra):
                sim.set_route(v, self._tails[i][a])
                n += 1
        return n

    def arrival(self, sim) -> dict[str, np.ndarray]:
        return {ra.agent_id: np.array([float(len(self._controlled(sim, ra)))]) for ra in self.agents}

    def down(self, sim, sigma: float) -> dict[str, np.ndarray]:
        weighted = down_state(sim.edge_counts(self.down_edges), self.down_distance, sigma)
        return {agent: weighted[sl] for agent, sl in self.down_slices.items()}

    def arrivals_by_agent(self, arrived_ids: Iterable[str]) -> dict[str, int]:
        counts = Counter(od_of(v) for v in arrived_ids)
        return {ra.agent_id: counts.get(ra.od, 0) for ra in self.agents}
