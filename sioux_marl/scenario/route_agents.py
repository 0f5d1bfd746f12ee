"""Route agents derived from route sets (§3.3): one RA per fork of an OD's routes.

The routes of an OD form a prefix tree over their edges; every tree node with two or more children
is a fork. Its RA sits on the last shared edge (the *upstream* edge, at an origin fork the entry
stub), chooses among the routes through that tree node, and RAs are numbered over the ODs in index
order and, within an OD, depth first (a fork before the forks beneath it, children in route order).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.model import OD, Route, RouteAgent


def _min_distance(pairs: Iterable[tuple[str, int]]) -> tuple[tuple[str, int], ...]:
    best: dict[str, int] = {}
    for item, d in pairs:
        best[item] = min(d, best.get(item, d))
    return tuple(sorted(best.items(), key=lambda kv: kv[1]))  # stable: first appearance breaks ties


def derive_route_agents(ods: Iterable[OD], signal_of: Mapping[str, str]) -> tuple[RouteAgent, ...]:
    """The RAs of the ODs' route sets; ``signal_of`` maps each signalized junction to its traffic
    light's id (itself, unless the light is joined over several junctions), the id an RA's
    ``signals`` name, each at its nearest junction's distance."""
    agents: list[RouteAgent] = []

    def visit(od: OD, routes: list[Route], depth: int) -> None:
        if len(routes) < 2:
            return
        p = depth
        while len({r.edges[p] if p < len(r.edges) else None for r in routes}) == 1:
            p += 1
        if p == 0:
            raise ScenarioError(
                "demand",
                f"routes of OD {od.index} diverge on their first edge; an RA needs a shared upstream edge",
                field="routes",
            )
        agents.append(
            RouteAgent(
                k=len(agents) + 1,
                od=od.index,
                fork=routes[0].nodes[p],
                upstream=routes[0].edges[p - 1],
                fork_position=p,
                routes=tuple(r.index for r in routes),
                downstream=_min_distance((e, i - p) for r in routes for i, e in enumerate(r.edges) if i >= p),
                signals=_min_distance(
                    (signal_of[n], i - p) for r in routes for i, n in enumerate(r.nodes) if i >= p and n in signal_of
                ),
            )
        )
        groups: dict[str, list[Route]] = {}
        for r in routes:
            groups.setdefault(r.edges[p], []).append(r)
        for group in groups.values():
            visit(od, group, p)

    for od in sorted(ods, key=lambda o: o.index):
        visit(od, list(od.routes), 0)
    return tuple(agents)
