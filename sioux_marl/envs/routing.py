"""Routing agents (§3.3, Eqs. 4-6): who is on the upstream edge, rerouting, arrivals.

Vehicle ids of the OD model are ``<od>.<k>`` (see :mod:`.demand`), so a vehicle's OD is read off
its id. Replaying a network's own route files (``demand_model="source"``), a vehicle's OD is its
route's first and last edge, read when it departs, and whether it complies is drawn then, from a
hash of the episode's seed and its id (the same vehicle complies in every episode of a seed). At each
control step every compliant vehicle of an RA's OD on its upstream edge gets the chosen route's
remaining edges; non-compliant vehicles keep the pre-defined route. The tails are registered with
SUMO once per episode and vehicles switched to them by id (half the cost of sending edge lists),
and a vehicle already given that route by the same agent is not sent it again: a vehicle spends
many control steps on a long upstream edge, and re-sending an unchanged route changes nothing in
SUMO (a test compares whole episodes against sending every edge list every step). *arrival* counts
the compliant vehicles of the OD on the upstream edge (the ones the RA decides for); *down* counts
all vehicles on each downstream edge.
"""

from __future__ import annotations

import zlib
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
        self._tail_ids = [[f"sioux_marl.{ra.agent_id}.{k}" for k in range(len(t))] for ra, t in zip(self.agents, self._tails)]
        self._prefix = [f"{ra.od}." for ra in self.agents]  # vehicle ids are "<od>.<k>"
        self.down_edges: tuple[str, ...] = tuple(e for ra in self.agents for e, _ in ra.downstream)
        self.down_distance = np.array([d for ra in self.agents for _, d in ra.downstream], dtype=float)
        # Agents share downstream edges: each is read from SUMO once and fanned out.
        self._down_unique = tuple(dict.fromkeys(self.down_edges))
        self._down_fan = np.array([self._down_unique.index(e) for e in self.down_edges], dtype=np.intp)
        # the OD of each (first edge, last edge), for vehicles of a replayed route file
        self._od_by_ends = {(od.routes[0].edges[0], od.routes[0].edges[-1]): od.index for od in ods}
        self.noncompliant: frozenset[str] | set[str] = frozenset()
        self._given: list[dict[str, int]] = [{} for _ in self.agents]  # per agent: vehicle -> action it was sent
        self._seen: tuple[float, list[list[str]]] | None = None
        self._source: tuple[int, float] | None = None  # (seed, compliance) when the route files are replayed
        self._od: dict[str, int] = {}  # replayed: running vehicle -> its OD

    def reset(self, sim, noncompliant: Iterable[str] = (), source: tuple[int, float] | None = None) -> None:
        """Start of an episode in a freshly started simulation: register the route tails. OD model:
        ``noncompliant`` vehicles keep their route; replayed route files: ``source`` = (episode seed,
        compliance), vehicles are told apart as they depart (:meth:`note_departed`)."""
        self.noncompliant = set() if source is not None else frozenset(noncompliant)
        self._source, self._od = source, {}
        self._given = [{} for _ in self.agents]
        self._seen = None
        for ids, tails in zip(self._tail_ids, self._tails):
            for route, edges in zip(ids, tails):
                sim.add_route(route, edges)

    @property
    def replaying(self) -> bool:
        """Whether vehicles are told apart by their routes as they depart (:meth:`note_departed`)."""
        return self._source is not None and bool(self.agents)

    def note_departed(self, vehicles: Sequence[str], routes: Sequence[Sequence[str]]) -> None:
        """Replayed route files: the OD and compliance of each vehicle just departed, on ``routes``."""
        if not self.replaying:
            return
        seed, compliance = self._source
        for v, route in zip(vehicles, routes):
            od = self._od_by_ends.get((route[0], route[-1]))
            if od is None:
                continue  # a trip of no OD the scenario models: traffic, no agent's
            self._od[v] = od
            if zlib.crc32(f"{seed}/{v}".encode()) / 2**32 >= compliance:
                self.noncompliant.add(v)

    def od_of(self, vehicle: str) -> int | None:
        """The OD of a vehicle (None: of no OD the scenario models)."""
        return self._od.get(vehicle) if self._source is not None else od_of(vehicle)

    def _controlled(self, sim, i: int) -> list[str]:
        skip, on = self.noncompliant, sim.edge_vehicles(self.agents[i].upstream)
        if self._source is not None:
            od = self.agents[i].od
            return [v for v in on if self._od.get(v) == od and v not in skip]
        prefix = self._prefix[i]
        return [v for v in on if v.startswith(prefix) and v not in skip]

    def _all_controlled(self, sim) -> list[list[str]]:
        """Controlled vehicles of every agent, read once per simulated time: the env observes
        ``arrival`` after a step and applies the next actions before SUMO moves again."""
        now = sim.time
        if self._seen is None or self._seen[0] != now:
            self._seen = (now, [self._controlled(sim, i) for i in range(len(self.agents))])
        return self._seen[1]

    def apply(self, sim, actions: Sequence[int]) -> int:
        """Give the controlled vehicles the chosen routes; returns how many routes were sent to SUMO
        (vehicles that already drive the chosen route of this agent are skipped)."""
        n = 0
        for i, (a, vehicles) in enumerate(zip(actions, self._all_controlled(sim))):
            a = int(a)
            given, now, route = self._given[i], {}, self._tail_ids[i][a]
            for v in vehicles:
                if given.get(v) != a:
                    sim.set_route_id(v, route)
                    n += 1
                now[v] = a
            self._given[i] = now  # vehicles that left the upstream edge are forgotten
        return n

    def arrival(self, sim) -> np.ndarray:
        """Controlled vehicles on each agent's upstream edge, in agent order."""
        return np.array([float(len(v)) for v in self._all_controlled(sim)])

    def down(self, sim, sigma: float) -> np.ndarray:
        """sigma**d-weighted counts on every agent's downstream edges, concatenated in agent order."""
        return down_state(sim.edge_counts(self._down_unique)[self._down_fan], self.down_distance, sigma)

    def arrivals(self, arrived_ids: Iterable[str]) -> np.ndarray:
        """Arrived vehicles of each agent's OD, in agent order (Eq. 6)."""
        if not self.agents:
            return np.zeros(0)
        counts = Counter(map(self.od_of, arrived_ids))
        if self._source is not None:  # arrived: no longer needed
            for v in arrived_ids:
                self._od.pop(v, None)
                self.noncompliant.discard(v)
        return np.array([float(counts.get(ra.od, 0)) for ra in self.agents])

    def running(self, sim) -> np.ndarray:
        """Vehicles of each agent's OD in the network now, in agent order."""
        if not self.agents:
            return np.zeros(0)
        counts = Counter(map(self.od_of, sim.running_vehicles()))
        return np.array([float(counts.get(ra.od, 0)) for ra in self.agents])
