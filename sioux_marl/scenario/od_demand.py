"""Route-file demand grouped into OD pairs over a time window (:mod:`.importer`).

An OD is a (first edge, last edge) pair: a vehicle's route, or a trip's ``from`` and ``to``. Within
the window ``[begin, end)`` its vehicles are counted per period (a flow spread evenly over its
interval), by vehicle type (a type distribution by its probabilities) and by route (a route
distribution by its probabilities). Routes are checked against the network: an unknown edge or
two consecutive edges without a connection is a :class:`~sioux_marl.errors.ScenarioError`, as it
is to SUMO; a route that uses an edge twice is skipped.

Route sets (:func:`route_sets`): an OD the file gives two or more routes keeps them, most used
first; otherwise its file route (a trip: its fastest path) comes first and, if it is routed,
the next fastest paths (:func:`~sioux_marl.scenario.paths.k_fastest`) follow, up to ``k``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.paths import fastest_path, k_fastest
from sioux_marl.scenario.route_files import DemandItem, RouteFiles, Skipped

DEFAULT_VCLASS = "passenger"


@dataclass(frozen=True)
class Window:
    begin_s: float
    end_s: float
    period_s: int
    horizon_s: int  # >= end_s - begin_s: whole periods, the tail without demand

    @property
    def n_periods(self) -> int:
        return self.horizon_s // self.period_s


@dataclass
class ODDemand:
    origin: str  # first edge
    destination: str  # last edge
    counts: np.ndarray  # vehicles per period
    vtypes: dict[str, float] = field(default_factory=dict)  # vehicles per type
    file_routes: dict[tuple[str, ...], float] = field(default_factory=dict)  # vehicles per route of the file
    elements: list[str] = field(default_factory=list)

    @property
    def vehicles(self) -> float:
        return float(self.counts.sum())

    def vclass(self, vtypes: dict[str, dict[str, str]]) -> str:
        main = max(sorted(self.vtypes), key=self.vtypes.__getitem__)
        return vtypes.get(main, {}).get("vClass", DEFAULT_VCLASS)


def _shares(rf: RouteFiles, vtype: str) -> tuple[tuple[str, float], ...]:
    return rf.vtype_distributions.get(vtype, ((vtype, 1.0),))


def _check_route(net, item: DemandItem, edges: tuple[str, ...]) -> None:
    for e in edges:
        if not net.hasEdge(e):
            raise ScenarioError(item.file, f"{item.element}: edge {e!r} is not in the network", field="edges")
    for a, b in zip(edges, edges[1:]):
        if net.getEdge(b) not in net.getEdge(a).getOutgoing():
            raise ScenarioError(item.file, f"{item.element}: no connection from edge {a!r} to {b!r}", field="edges")


def _spread(item: DemandItem, window: Window, counts: np.ndarray) -> float:
    """Add the item's vehicles within the window to ``counts``; returns how many that was."""
    p, b0 = window.period_s, window.begin_s
    if item.end == item.begin:  # one vehicle
        if not b0 <= item.begin < window.end_s:
            return 0.0
        counts[int((item.begin - b0) // p)] += item.count
        return item.count
    lo, hi = max(item.begin, b0), min(item.end, window.end_s)
    if hi <= lo:
        return 0.0
    rate = item.count / (item.end - item.begin)
    for k in range(int((lo - b0) // p), min(int(math.ceil((hi - b0) / p)), len(counts))):
        a, b = max(lo, b0 + k * p), min(hi, b0 + (k + 1) * p)
        counts[k] += rate * max(b - a, 0.0)
    return rate * (hi - lo)


def group_demand(rf: RouteFiles, net, window: Window, skipped: Skipped) -> dict[tuple[str, str], ODDemand]:
    ods: dict[tuple[str, str], ODDemand] = {}
    for item in rf.items:
        if item.trip is not None:
            for e in item.trip:
                if not net.hasEdge(e):
                    raise ScenarioError(item.file, f"{item.element}: edge {e!r} is not in the network", field="from/to")
            key = item.trip
        else:
            for edges, _ in item.routes:
                _check_route(net, item, edges)
            if any(len(set(edges)) != len(edges) for edges, _ in item.routes):
                skipped.add("route uses an edge twice", item.element, item.count)
                continue
            ends = {(edges[0], edges[-1]) for edges, _ in item.routes}
            if len(ends) > 1:
                skipped.add("route distribution whose routes start or end on different edges", item.element, item.count)
                continue
            (key,) = ends
        od = ods.get(key) or ODDemand(*key, np.zeros(window.n_periods))
        n = _spread(item, window, od.counts)
        if n <= 0:
            skipped.add(f"departs outside the window [{window.begin_s:g}, {window.end_s:g}) s", item.element, item.count)
            continue
        ods[key] = od
        od.elements.append(item.element)
        for vid, share in _shares(rf, item.vtype):
            od.vtypes[vid] = od.vtypes.get(vid, 0.0) + n * share
        for edges, prob in item.routes:
            od.file_routes[edges] = od.file_routes.get(edges, 0.0) + n * prob
    return ods


def route_sets(
    ods: dict[tuple[str, str], ODDemand], net, vtypes, routed: set[tuple[str, str]], k: int, skipped: Skipped
) -> dict[tuple[str, str], list[tuple[str, ...]]]:
    """Per OD its routes (edge ids), the first the one its vehicles start on; ODs without a path dropped."""
    out = {}
    for key in sorted(ods):
        od = ods[key]
        size = k if key in routed else 1
        ranked = [r for r, _ in sorted(od.file_routes.items(), key=lambda kv: (-kv[1], kv[0]))]
        if len(ranked) >= 2:
            out[key] = ranked[:size]
            continue
        vclass = od.vclass(vtypes)
        if ranked:
            first = tuple(net.getEdge(e) for e in ranked[0])
        else:
            first = fastest_path(net, net.getEdge(od.origin), net.getEdge(od.destination), vclass)
            if first is None:
                skipped.add(f"no path from the trip's 'from' to its 'to' edge for vClass {vclass}", od.elements[0], od.vehicles)
                continue
        paths = k_fastest(net, first, size, vclass)
        out[key] = [tuple(e.getID() for e in p) for p in paths]
    return out


def type_shares(od: ODDemand) -> str:
    """od.csv's vehicle_types cell: ``id:share`` by descending share (ties by id)."""
    total = math.fsum(od.vtypes.values())
    ranked = sorted(od.vtypes.items(), key=lambda kv: (-kv[1], kv[0]))
    return " ".join(f"{vid}:{n / total:.6g}" for vid, n in ranked if n > 0)


def used_types(ods, rf: RouteFiles) -> dict[str, dict[str, str]]:
    """scenario.json's vehicle_types: the file's definitions of the types the ODs use. SUMO's
    default type, unless the file redefines it, has no attributes: SUMO's defaults."""
    return {vid: rf.vtypes.get(vid, {}) for vid in sorted({vid for od in ods for vid in od.vtypes})}
