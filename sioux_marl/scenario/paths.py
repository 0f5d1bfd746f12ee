"""Alternative routes of an OD where the route file gives none (:mod:`.importer`).

The k fastest routes (free-flow travel time, edge length / speed limit) by deviation, as in Yen's
algorithm: every route found so far is left at each of its nodes by each other outgoing edge its
vehicle class may take, and continued on sumolib's fastest path from there
(:meth:`sumolib.net.Net.getOptimalPath`); the fastest such candidate that uses no edge twice and
revisits no more nodes than the OD's fastest route does is the next route. Each route leaves an
earlier one at a node, so an OD's routes form the prefix tree route agents are derived from
(:mod:`.route_agents`).
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence


def travel_time(edges: Sequence) -> float:
    return sum(e.getLength() / e.getSpeed() for e in edges)


def node_repeats(edges: Sequence) -> int:
    nodes = [edges[0].getFromNode().getID(), *(e.getToNode().getID() for e in edges)]
    return len(nodes) - len(set(nodes))


def fastest_path(net, origin, destination, vclass: str) -> tuple | None:
    path, _ = net.getOptimalPath(origin, destination, fastest=True, vClass=vclass)
    return None if path is None else tuple(path)


def k_fastest(net, first: tuple, k: int, vclass: str) -> list[tuple]:
    """Up to ``k`` routes (tuples of sumolib edges) starting with ``first``, then the fastest
    deviations; all share ``first``'s first and last edge."""
    destination = first[-1]
    found = [tuple(first)]
    allowed_repeats = node_repeats(first)
    queue: list[tuple[float, tuple[str, ...], tuple]] = []
    queued: set[tuple[str, ...]] = set()
    while len(found) < k:
        newest = found[-1]
        for i in range(len(newest) - 1):
            root = newest[: i + 1]
            taken = {p[i + 1] for p in found if p[: i + 1] == root}
            for edge in sorted(root[-1].getAllowedOutgoing(vclass), key=lambda e: e.getID()):
                if edge in taken:
                    continue
                spur = (edge,) if edge == destination else fastest_path(net, edge, destination, vclass)
                if spur is None:
                    continue
                candidate = root + spur
                ids = tuple(e.getID() for e in candidate)
                if ids in queued or len(set(ids)) != len(ids) or node_repeats(candidate) > allowed_repeats:
                    continue
                queued.add(ids)
                heapq.heappush(queue, (travel_time(candidate), ids, candidate))
        if not queue:
            break
        found.append(heapq.heappop(queue)[2])
    return found
