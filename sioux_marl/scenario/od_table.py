"""The demand tables of a scenario folder: ``profiles.csv`` and the OD table ``od.csv``.

``profiles.csv`` gives each profile N ratios of the peak flow (N = horizon_s / period_s, each in
[0, :data:`MAX_PROFILE_RATIO`]). Each row of ``od.csv`` is one OD pair: index, origin, destination,
peak_flow_veh_h, profile and its routes as ``|``-separated junction sequences; with
``scenario.json``'s ``"format": 2`` an optional ``route_edges`` column gives the same routes as
edge sequences, which tells parallel edges apart. A route runs from the OD's origin to its
destination along edges of the network, and uses no edge twice.

The total scheduled demand is the expected number of departures of one episode: the sum over ODs
of peak_flow_veh_h x (sum of the profile's ratios) x period_s / 3600 (:func:`expected_vehicles`).
It must lie in (0, :data:`MAX_EPISODE_VEHICLES`].
"""

from __future__ import annotations

import math
from pathlib import Path

from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.model import OD, Route
from sioux_marl.scenario.scenario_json import FORMAT
from sioux_marl.scenario.sources import MAX_PEAK_FLOW_VEH_H, read_number, read_rows
from sioux_marl.scenario.vtypes import BUILTIN, parse_shares

MAX_PROFILE_RATIO = 10.0  # ratios are fractions of the peak flow; 10x the peak is already a slip
# Demand, signal and trip bookkeeping is per vehicle: this keeps an episode in the megabytes.
MAX_EPISODE_VEHICLES = 10**6


def read_profiles(file: Path, n_periods: int) -> dict[int, tuple[float, ...]]:
    """profiles.csv: each profile's ``n_periods`` ratios of its ODs' peak flow."""
    rows = read_rows(file, ("profile",))
    out: dict[int, tuple[float, ...]] = {}
    for i, r in enumerate(rows, start=1):
        k = read_number(file, i, "profile", r["profile"], int)
        if k in out:
            raise ScenarioError(file, f"duplicate profile {k}", row=i, field="profile")
        values = [v for key, v in r.items() if key != "profile" and v not in (None, "")]
        if len(values) != n_periods:
            raise ScenarioError(
                file, f"profile {k} has {len(values)} ratios, expected {n_periods} (horizon_s / period_s)", row=i, field="profile"
            )
        out[k] = tuple(read_number(file, i, f"p{n + 1}", v, maximum=MAX_PROFILE_RATIO) for n, v in enumerate(values))
    return out


def _route_from_nodes(file: Path, i: int, seq: list[str], edge_between) -> tuple[str, ...]:
    """The edges of a route given as junctions; each hop must be one edge (parallel edges need the
    route's edges: od.csv's ``route_edges``)."""
    hops = []
    for a, b in zip(seq, seq[1:]):
        found = edge_between.get((a, b), ())
        if not found:
            raise ScenarioError(
                file, f"route {' '.join(seq)!r} is not a path on the network: no edge {a!r} -> {b!r}", row=i, field="routes"
            )
        if len(found) > 1:
            raise ScenarioError(
                file,
                f"route {' '.join(seq)!r} goes {a!r} -> {b!r}, which parallel edges {list(found)} join: give the route's "
                f"edges in a route_edges column (scenario.json format {FORMAT})",
                row=i,
                field="routes",
            )
        hops.append(found[0])
    return tuple(hops)


def _route_from_edges(file: Path, i: int, seq: list[str], net) -> tuple[str, ...]:
    """The junctions of a route given as edges, each edge leading into the next."""
    edges = []
    for e in seq:
        if not net.hasEdge(e):
            raise ScenarioError(file, f"unknown edge {e!r} in route {' '.join(seq)!r}", row=i, field="route_edges")
        edges.append(net.getEdge(e))
    for a, b in zip(edges, edges[1:]):
        if b not in a.getOutgoing():
            raise ScenarioError(
                file, f"route {' '.join(seq)!r}: edge {a.getID()!r} does not lead into {b.getID()!r}", row=i, field="route_edges"
            )
    return (edges[0].getFromNode().getID(), *(e.getToNode().getID() for e in edges))


def read_ods(file: Path, net, nodes, edge_between, profiles, period_s: int, vehicle_types, fmt: int) -> tuple[OD, ...]:
    """od.csv's OD pairs in index order, each route checked against the network."""
    cols = ("index", "origin", "destination", "peak_flow_veh_h", "profile", "routes")
    ods: dict[int, OD] = {}
    rows = read_rows(file, cols)
    if not rows:
        raise ScenarioError(file, "no demand rows: the table has a header only")
    if fmt < 2 and "route_edges" in rows[0]:
        raise ScenarioError(file, f"has a route_edges column, which scenario.json format {FORMAT} reads", field="route_edges")
    for i, r in enumerate(rows, start=1):
        idx = read_number(file, i, "index", r["index"], int)
        if idx in ods:
            raise ScenarioError(file, f"duplicate OD index {idx}", row=i, field="index")
        for fld in ("origin", "destination"):
            if r[fld] not in nodes:
                raise ScenarioError(file, f"unknown node {r[fld]!r}", row=i, field=fld)
        profile = read_number(file, i, "profile", r["profile"], int)
        if profile not in profiles:
            raise ScenarioError(file, f"unknown profile {profile}; profiles.csv has {sorted(profiles)}", row=i, field="profile")
        routes = []
        by_nodes = [part.split() for part in r["routes"].split("|") if part.strip()]
        by_edges = [part.split() for part in (r.get("route_edges") or "").split("|") if part.strip()]
        if by_edges and by_nodes and len(by_edges) != len(by_nodes):
            raise ScenarioError(
                file, f"{len(by_nodes)} routes as junctions but {len(by_edges)} as edges", row=i, field="route_edges"
            )
        for k, seq in enumerate(by_edges or by_nodes):
            if by_edges:
                hops, seq = tuple(seq), list(_route_from_edges(file, i, seq, net))
                if by_nodes and by_nodes[k] != seq:
                    said = f"route {k} runs {' '.join(seq)!r} by its edges, not {' '.join(by_nodes[k])!r}"
                    raise ScenarioError(file, said, row=i, field="routes")
            for n in seq:
                if n not in nodes:
                    raise ScenarioError(file, f"unknown node {n!r} in route {' '.join(seq)!r}", row=i, field="routes")
            if seq[0] != r["origin"] or seq[-1] != r["destination"]:
                raise ScenarioError(
                    file, f"route {' '.join(seq)!r} must run from {r['origin']!r} to {r['destination']!r}", row=i, field="routes"
                )
            if not by_edges:
                hops = _route_from_nodes(file, i, seq, edge_between)
            # A node may recur (a trip that turns back), an edge not: a route agent would reroute a
            # vehicle each time it entered its upstream edge, and send it round again.
            if len(set(hops)) != len(hops):
                raise ScenarioError(file, f"route {' '.join(seq)!r} uses an edge twice", row=i, field="routes")
            routes.append(Route(len(routes), tuple(seq), tuple(hops)))
        if not routes:
            raise ScenarioError(file, f"OD {idx} has no route", row=i, field="routes")
        if len({r_.edges for r_ in routes}) != len(routes):
            raise ScenarioError(file, f"OD {idx} lists the same route twice", row=i, field="routes")
        flow = read_number(file, i, "peak_flow_veh_h", r["peak_flow_veh_h"], maximum=MAX_PEAK_FLOW_VEH_H)
        types = parse_shares(file, i, r.get("vehicle_types"), {BUILTIN, *vehicle_types})
        ods[idx] = OD(idx, r["origin"], r["destination"], flow, profile, tuple(routes), types)
    _check_total_demand(file, list(ods.values()), profiles, period_s)
    return tuple(ods[k] for k in sorted(ods))


def expected_vehicles(od: OD, profiles, period_s: float) -> float:
    """Expected departures of ``od`` in one episode at demand_scale 1."""
    return od.peak_flow * math.fsum(profiles[od.profile]) * period_s / 3600.0


def _check_total_demand(file: Path, ods: list[OD], profiles, period_s: int) -> None:
    per_od = [expected_vehicles(od, profiles, period_s) for od in ods]
    total = math.fsum(per_od)
    if total <= 0:
        raise ScenarioError(
            file, "no demand: every OD's peak_flow_veh_h times its profile's ratios is 0", field="peak_flow_veh_h"
        )
    if total > MAX_EPISODE_VEHICLES:
        big = max(range(len(ods)), key=per_od.__getitem__)
        raise ScenarioError(
            file,
            f"the total scheduled demand, {total:.4g} vehicles per episode, is above the cap of "
            f"{MAX_EPISODE_VEHICLES:,} (OD {ods[big].index} alone: {per_od[big]:.4g})",
            row=big + 1,
            field="peak_flow_veh_h",
        )
