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
        self._tails = [ra.remaining_edges(by_index[ra.od]) for ra in self.agents]
        self._prefix = [f"{ra.od}." for ra in self.agents]  # vehicle ids are "<od>.<k>"
        self.down_edges: tuple[str, ...] = tuple(e for ra in self.agents for e, _ in ra.downstream)
        self.down_distance = np.array([d for ra in self.agents for _, d in ra.downstream], dtype=float)
        self.noncompliant: frozenset[str] = frozenset()

    def reset(self, noncompliant: Iterable[str]) -> None:
        self.noncompliant = frozenset(noncompliant)

    def _controlled(self, sim, i: int) -> list[str]:
        prefix, skip = self._prefix[i], self.noncompliant
        return [v for v in sim.edge_vehicles(self.agents[i].upstream) if v.startswith(prefix) and v not in skip]

    def apply(self, sim, actions: Sequence[int]) -> int:
        """Reroute the controlled vehicles; returns how many routes were set."""
        n = 0
        for i, a in enumerate(actions):
            for v in self._controlled(sim, i):
                sim.set_route(v, self._tails[i][a])
                n += 1
        return n

    def arrival(self, sim) -> np.ndarray:
        """Controlled vehicles on each agent's upstream edge, in agent order."""
        return np.array([float(len(self._controlled(sim, i))) for i in range(len(self.agents))])

    def down(self, sim, sigma: float) -> np.ndarray:
        """sigma**d-weighted counts on every agent's downstream edges, concatenated in agent order."""
        return down_state(sim.edge_counts(self.down_edges), self.down_distance, sigma)

    def arrivals(self, arrived_ids: Iterable[str]) -> np.ndarray:
        """Arrived vehicles of each agent's OD, in agent order (Eq. 6)."""
        counts = Counter(od_of(v) for v in arrived_ids)
        return np.array([float(counts.get(ra.od, 0)) for ra in self.agents])
