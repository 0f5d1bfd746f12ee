"""Load a scenario folder into a frozen :class:`~sioux_marl.scenario.model.Scenario` (no SUMO run).

A scenario folder holds ``scenario.json`` and the files it names: the SUMO network (read with
sumolib), ``signals.csv`` (junction, phase, name, state, green_s), the OD table ``od.csv``
(index, origin, destination, peak_flow_veh_h, profile, routes as ``|``-separated node sequences;
with ``scenario.json``'s ``"format": 2``, an optional ``route_edges`` column gives the same routes
as ``|``-separated edge sequences, which tells parallel edges apart) and ``profiles.csv``
(profile, p1..pN with N = horizon_s / period_s). Each bad value raises a
:class:`~sioux_marl.errors.ScenarioError` naming file, row and field.

Numbers must be finite and within these bounds (inclusive), so that a typo or a unit slip is an
error at load instead of a simulation that tries to allocate memory for billions of vehicles:

=========================================  =================================================
``horizon_s``                              integer in [1, 86,400] (:data:`MAX_HORIZON_S`, a day)
``period_s``                               integer in [1, horizon_s] that divides horizon_s
``peak_flow_veh_h`` (od.csv)               [0, 100,000] veh/h (:data:`MAX_PEAK_FLOW_VEH_H`)
ratios p1..pN (profiles.csv)               [0, 10] (:data:`MAX_PROFILE_RATIO`)
``green_s`` (signals.csv; ``fixed_time``)  [1, 3,600] s (:data:`MAX_GREEN_S`)
``fixed_time.yellow_s``                    [0, 60] s (:data:`MAX_YELLOW_S`), 5 if absent
``vehicle`` (:data:`VEHICLE_BOUNDS`)       length_m (0, 50], accel_m_s2 (0, 20],
                                           decel_m_s2 (0, 20], max_speed_m_s (0, 100]
total scheduled demand                     (0, 10**6] vehicles (:data:`MAX_EPISODE_VEHICLES`)
=========================================  =================================================

Imported networks (:mod:`.importer`) may add ``vehicle_types`` to ``scenario.json`` with a
``vehicle_types`` column in od.csv (:mod:`.vtypes`), ``uncontrolled_signals``: traffic lights
that keep the network's own program and need no phases in signals.csv, and ``halting_counts``:
how an env counts the approach lanes' halting vehicle-seconds unless told
(:attr:`~sioux_marl.envs.config.EnvConfig.halting_counts`; ``"per_second"`` if absent).

The total scheduled demand is the expected number of departures of one episode: the sum over ODs
of peak_flow_veh_h x (sum of the profile's ratios) x period_s / 3600. A table with no demand rows,
or whose demand sums to zero, is an error too; :func:`~sioux_marl.envs.demand.departures` applies
the same cap after ``demand_scale``.
"""

from __future__ import annotations

import json
import math
import numbers
from pathlib import Path

from sioux_marl.errors import ScenarioError, UnknownScenarioError
from sioux_marl.scenario.digest import files_digest
from sioux_marl.scenario.model import HALTING_COUNTS, OD, Edge, Phase, Route, Scenario, Signal, Vehicle, natural_key
from sioux_marl.scenario.net_file import read_network
from sioux_marl.scenario.relevance import relevance_graph
from sioux_marl.scenario.route_agents import derive_route_agents
from sioux_marl.scenario.sources import MAX_PEAK_FLOW_VEH_H, read_number, read_rows
from sioux_marl.scenario.vtypes import BUILTIN, check_vehicle_types, parse_shares

STATE_CHARS = set("rugGyYoOs")
# scenario.json's "format": 1 (absent: the bundled scenarios) names routes by their junctions; 2 may
# give them as edges too (od.csv's route_edges), so that parallel edges can be told apart, and may
# name the source route files that SUMO replays as they are (source_routes, from source_begin_s).
FORMAT = 2
FORMATS = (1, 2)

MAX_HORIZON_S = 86_400
MAX_PROFILE_RATIO = 10.0  # ratios are fractions of the peak flow; 10x the peak is already a slip
MAX_GREEN_S = 3_600.0
MAX_YELLOW_S = 60.0
# Demand, signal and trip bookkeeping is per vehicle: this keeps an episode in the megabytes.
MAX_EPISODE_VEHICLES = 10**6
VEHICLE_BOUNDS = {"length_m": 50.0, "accel_m_s2": 20.0, "decel_m_s2": 20.0, "max_speed_m_s": 100.0}


def assets_root() -> Path:
    """The bundled scenarios: inside the installed package, or the repository's ``assets/``."""
    here = Path(__file__).resolve().parent.parent
    for root in (here / "assets", here.parent / "assets"):
        if root.is_dir():
            return root
    raise UnknownScenarioError(f"bundled assets not found next to {here}")


def available_scenarios() -> tuple[str, ...]:
    return tuple(sorted(p.parent.name for p in assets_root().glob("*/scenario.json")))


def resolve(scenario: str | Path) -> Path:
    path = Path(scenario)
    if (path / "scenario.json").is_file():
        return path
    if isinstance(scenario, str) and "/" not in scenario and (assets_root() / scenario / "scenario.json").is_file():
        return assets_root() / scenario
    raise UnknownScenarioError(
        f"unknown scenario {str(scenario)!r}: not a bundled name {list(available_scenarios())} nor a folder holding scenario.json"
    )


def _spec(path: Path) -> dict:
    file = path / "scenario.json"
    try:
        spec = json.loads(file.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise ScenarioError(file, f"invalid JSON: {exc}") from None
    except (UnicodeDecodeError, RecursionError) as exc:
        raise ScenarioError(file, f"not readable as JSON text: {type(exc).__name__}") from None
    if not isinstance(spec, dict):
        raise ScenarioError(file, f"must hold a JSON object, got {type(spec).__name__}")
    for key in ("name", "horizon_s", "period_s", "files", "fixed_time"):
        if key not in spec:
            raise ScenarioError(file, "missing key", field=key)
    if not isinstance(spec["name"], str):
        raise ScenarioError(file, f"must be a string, got {spec['name']!r}", field="name")
    for key in ("files", "fixed_time", "vehicle"):
        if not isinstance(spec.get(key, {}), dict):
            raise ScenarioError(file, f"must be a JSON object, got {spec[key]!r}", field=key)
    for key in ("network", "signals", "demand", "profiles"):
        if key not in spec["files"]:
            raise ScenarioError(file, "missing key", field=f"files.{key}")
        if not isinstance(spec["files"][key], str):
            raise ScenarioError(file, f"must be a file name, got {spec['files'][key]!r}", field=f"files.{key}")
    spec["format"] = spec.get("format", 1)
    if isinstance(spec["format"], bool) or spec["format"] not in FORMATS:
        raise ScenarioError(file, f"format {spec['format']!r} is not one this version reads: {list(FORMATS)}", field="format")
    h = _json_number(file, "horizon_s", spec["horizon_s"], 1, MAX_HORIZON_S, integer=True)
    _json_number(file, "period_s", spec["period_s"], 1, h, integer=True)
    if h % spec["period_s"]:
        raise ScenarioError(
            file, f"horizon_s={h!r} must be a positive multiple of period_s={spec['period_s']!r}", field="horizon_s"
        )
    for key, lo, hi in (("green_s", 1.0, MAX_GREEN_S), ("yellow_s", 0.0, MAX_YELLOW_S)):
        if key in spec["fixed_time"]:
            _json_number(file, f"fixed_time.{key}", spec["fixed_time"][key], lo, hi)
    for key, value in spec.get("vehicle", {}).items():
        if key not in VEHICLE_BOUNDS:
            raise ScenarioError(file, f"unknown key; known: {sorted(VEHICLE_BOUNDS)}", field=f"vehicle.{key}")
        _json_number(file, f"vehicle.{key}", value, 0.0, VEHICLE_BOUNDS[key], open_lo=True)
    spec["vehicle_types"] = check_vehicle_types(file, spec.get("vehicle_types", {}))
    uncontrolled = spec.get("uncontrolled_signals", [])
    if not isinstance(uncontrolled, list) or not all(isinstance(j, str) for j in uncontrolled):
        raise ScenarioError(file, f"must be a list of traffic-light ids, got {uncontrolled!r}", field="uncontrolled_signals")
    sources = spec.get("source_routes", [])
    if not isinstance(sources, list) or not all(isinstance(f, str) for f in sources):
        raise ScenarioError(file, f"must be a list of route file names, got {sources!r}", field="source_routes")
    if sources and spec["format"] < 2:
        raise ScenarioError(file, f"source_routes needs format {FORMAT}", field="source_routes")
    if sources:
        _json_number(file, "source_begin_s", spec.get("source_begin_s", 0), 0.0, math.inf)
    counts = spec.get("halting_counts", HALTING_COUNTS[0])
    if counts not in HALTING_COUNTS:
        raise ScenarioError(file, f"{counts!r} is not one of {list(HALTING_COUNTS)}", field="halting_counts")
    return spec


def spec_files(spec: dict) -> list[str]:
    """The files a scenario.json names, relative to its folder (``/``-separated): what is loaded
    and hashed."""
    return [*(Path(v).as_posix() for v in spec["files"].values()), *(Path(v).as_posix() for v in spec.get("source_routes", []))]


def _range_text(lo, hi, open_lo: bool = False) -> str:
    return f"{'(' if open_lo else '['}{lo:g}, {hi:g}]"


def _json_number(file, field, value, lo, hi, *, integer=False, open_lo=False):
    # bool is an int to Python but never a meaningful count of seconds or metres
    kinds = numbers.Integral if integer else numbers.Real
    if isinstance(value, bool) or not isinstance(value, kinds):
        raise ScenarioError(file, f"{value!r} is not {'an integer' if integer else 'a number'}", field=field)
    if not (integer or math.isfinite(value)) or not (lo < value if open_lo else lo <= value) or value > hi:
        raise ScenarioError(file, f"{value!r} is outside the allowed range {_range_text(lo, hi, open_lo)}", field=field)
    return value


def _signals(file: Path, net, uncontrolled: list[str], spec_file: Path) -> tuple[Signal, ...]:
    """The phase sets of signals.csv; every traffic light of the network has one, except those
    scenario.json lists as ``uncontrolled_signals`` (they keep the network's own program)."""
    links, out_links, nodes, gaps = {}, {}, {}, {}
    for tls in net.getTrafficLights():
        by_index = {idx: (lane.getID(), out.getID()) for lane, out, idx in tls.getConnections()}
        n = max(by_index, default=-1) + 1
        if len(by_index) < n:  # a light no agent can control (the importer leaves it uncontrolled)
            gaps[tls.getID()] = sorted(set(range(n)) - set(by_index))
        links[tls.getID()] = tuple(by_index.get(i, ("", ""))[0] for i in range(n))
        out_links[tls.getID()] = tuple(by_index.get(i, ("", ""))[1] for i in range(n))
        covered = sorted({lane.getEdge().getToNode().getID() for lane, _, _ in tls.getConnections()}, key=natural_key)
        nodes[tls.getID()] = () if covered == [tls.getID()] else tuple(covered)
    phases: dict[str, dict[int, Phase]] = {}
    for i, r in enumerate(read_rows(file, ("junction", "phase", "name", "state", "green_s")), start=1):
        j = r["junction"]
        if j not in links:
            raise ScenarioError(
                file,
                f"unknown traffic-light junction {j!r}; the network has {sorted(links, key=natural_key)}",
                row=i,
                field="junction",
            )
        if j in gaps:
            raise ScenarioError(
                file,
                f"traffic light {j!r} has no link numbered {gaps[j][:3]}: no agent can control it; "
                "list it in scenario.json's uncontrolled_signals",
                row=i,
                field="junction",
            )
        k = read_number(file, i, "phase", r["phase"], int)
        if k in phases.setdefault(j, {}):
            raise ScenarioError(file, f"duplicate phase {k} of junction {j!r}", row=i, field="phase")
        state = r["state"]
        if len(state) != len(links[j]):
            raise ScenarioError(
                file,
                f"state {state!r} has {len(state)} signals but junction {j!r} controls {len(links[j])} links",
                row=i,
                field="state",
            )
        if set(state) - STATE_CHARS:
            raise ScenarioError(
                file, f"state {state!r} has characters outside {''.join(sorted(STATE_CHARS))}", row=i, field="state"
            )
        phases[j][k] = Phase(r["name"], state, read_number(file, i, "green_s", r["green_s"], minimum=1.0, maximum=MAX_GREEN_S))
    for j in uncontrolled:
        if j not in links or j in phases:
            why = "has phases in signals.csv" if j in phases else "is not a traffic light of the network"
            raise ScenarioError(spec_file, f"{j!r} {why}", field="uncontrolled_signals")
    missing = sorted(set(links) - set(phases) - set(uncontrolled), key=natural_key)
    if missing:
        raise ScenarioError(file, f"traffic lights without phases: {missing}", field="junction")
    signals = []
    for j in sorted(phases, key=natural_key):
        if sorted(phases[j]) != list(range(len(phases[j]))):
            raise ScenarioError(file, f"phases of junction {j!r} must be numbered 0..n-1, got {sorted(phases[j])}", field="phase")
        signals.append(Signal(j, tuple(phases[j][k] for k in range(len(phases[j]))), links[j], out_links[j], nodes[j]))
    return tuple(signals)


def _profiles(file: Path, n_periods: int) -> dict[int, tuple[float, ...]]:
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


def _ods(file: Path, net, nodes, edge_between, profiles, period_s: int, vehicle_types, fmt: int) -> tuple[OD, ...]:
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


def load_scenario(scenario: str | Path = "sioux_falls") -> Scenario:
    """Load a bundled scenario by name (``sioux_falls``, ``paper_example``) or a scenario folder."""
    root = resolve(scenario)
    spec = _spec(root)
    files = {k: root / v for k, v in spec["files"].items()}
    net, edge_between = read_network(files["network"])
    nodes = {n.getID(): n.getCoord()[:2] for n in net.getNodes()}
    edges = {
        e.getID(): Edge(
            e.getID(), e.getFromNode().getID(), e.getToNode().getID(), e.getLength(), tuple(lane.getID() for lane in e.getLanes())
        )
        for e in net.getEdges()
    }
    signals = _signals(files["signals"], net, spec.get("uncontrolled_signals", []), root / "scenario.json")
    profiles = _profiles(files["profiles"], spec["horizon_s"] // spec["period_s"])
    ods = _ods(files["demand"], net, nodes, edge_between, profiles, spec["period_s"], spec["vehicle_types"], spec["format"])
    route_agents = derive_route_agents(ods, {n: s.junction for s in signals for n in s.junctions})
    edges = {k: edges[k] for k in sorted(edges)}
    loaded = {"scenario.json": root / "scenario.json", **{name: root / name for name in spec_files(spec)}}
    source_routes = tuple(root / name for name in spec.get("source_routes", []))
    for path in source_routes:
        if not path.is_file():
            raise ScenarioError(path, "file not found (named in scenario.json's source_routes)")
    return Scenario(
        name=spec["name"],
        root=root,
        description=spec.get("description", ""),
        net_file=files["network"],
        horizon_s=spec["horizon_s"],
        period_s=spec["period_s"],
        fixed_yellow_s=float(spec["fixed_time"].get("yellow_s", 5)),
        vehicle=Vehicle(**spec.get("vehicle", {})),
        nodes=nodes,
        edges=edges,
        signals=signals,
        ods=ods,
        profiles=profiles,
        route_agents=route_agents,
        relevance=relevance_graph(signals, edges.values(), route_agents),
        content_hash=files_digest(loaded),
        edge_between={pair: found[0] for pair, found in edge_between.items() if len(found) == 1},
        vehicle_types=spec["vehicle_types"],
        uncontrolled_signals=tuple(sorted(spec.get("uncontrolled_signals", []), key=natural_key)),
        source_routes=source_routes,
        source_begin_s=float(spec.get("source_begin_s", 0)),
        halting_counts=spec.get("halting_counts", HALTING_COUNTS[0]),
    )
