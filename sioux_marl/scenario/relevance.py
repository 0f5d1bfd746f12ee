"""The relevance graph of §4.1 (Table 1) with the distances behind Eqs. 11-12.

* SA-SA: signals at adjacent intersections (an edge joins them, either direction; a light joined
  over several junctions is adjacent to the lights of its junctions' neighbours);
* RA-SA: signals at intersections along the RA's routes from its fork on, at distance
  d = intersections between fork and signal (fork = 0); SA-RA is the mirror, same distance;
* RA-RA: the other RAs of the same OD.
"""

from __future__ import annotations

from collections.abc import Iterable

from sioux_marl.scenario.model import Edge, Relevance, RouteAgent, Signal, signal_agent_id


def relevance_graph(signals: Iterable[Signal], edges: Iterable[Edge], route_agents: Iterable[RouteAgent]) -> Relevance:
    signals = tuple(signals)
    route_agents = tuple(route_agents)
    owner = {n: s.agent_id for s in signals for n in s.junctions}  # junction -> its light's agent
    order = {s.agent_id: i for i, s in enumerate(signals)}
    neighbours: dict[str, set[str]] = {s.agent_id: set() for s in signals}
    for e in edges:
        a, b = owner.get(e.src), owner.get(e.dst)
        if a and b and a != b:
            neighbours[a].add(b)
            neighbours[b].add(a)

    route_signal = {
        ra.agent_id: tuple(sorted(((signal_agent_id(j), d) for j, d in ra.signals), key=lambda kv: order[kv[0]]))
        for ra in route_agents
    }
    signal_route: dict[str, list[tuple[str, int]]] = {s.agent_id: [] for s in signals}
    for ra in route_agents:  # route agents are in k order, so each list comes out sorted
        for sa, d in route_signal[ra.agent_id]:
            signal_route[sa].append((ra.agent_id, d))
    route_route = {ra.agent_id: tuple(o.agent_id for o in route_agents if o.od == ra.od and o.k != ra.k) for ra in route_agents}
    return Relevance(
        signal_signal={sa: tuple(sorted(n, key=order.__getitem__)) for sa, n in neighbours.items()},
        signal_route={sa: tuple(v) for sa, v in signal_route.items()},
        route_route=route_route,
        route_signal=route_signal,
    )
