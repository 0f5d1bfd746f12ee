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

==========================================  ===========================================================
``horizon_s``                               integer in [1, 86,400] (:data:`~.scenario_json.MAX_HORIZON_S`,
                                            a day)
``period_s``                                integer in [1, horizon_s] that divides horizon_s
``peak_flow_veh_h`` (od.csv)                [0, 100,000] veh/h (:data:`~.sources.MAX_PEAK_FLOW_VEH_H`)
ratios p1..pN (profiles.csv)                [0, 10] (:data:`~.od_table.MAX_PROFILE_RATIO`)
``green_s`` (signals.csv; ``fixed_time``)   [1, 3,600] s (:data:`~.scenario_json.MAX_GREEN_S`)
``fixed_time.yellow_s``                     [0, 60] s (:data:`~.scenario_json.MAX_YELLOW_S`), 5 if absent
``vehicle``                                 length_m (0, 50], accel_m_s2 (0, 20], decel_m_s2 (0, 20],
                                            max_speed_m_s (0, 100]
                                            (:data:`~.scenario_json.VEHICLE_BOUNDS`)
total scheduled demand                      (0, 10**6] vehicles (:data:`~.od_table.MAX_EPISODE_VEHICLES`)
==========================================  ===========================================================

Imported networks (:mod:`.importer`) may add ``vehicle_types`` to ``scenario.json`` with a
``vehicle_types`` column in od.csv (:mod:`.vtypes`), ``uncontrolled_signals``: traffic lights
that keep the network's own program and need no phases in signals.csv, and ``halting_counts``:
how an env counts the approach lanes' halting vehicle-seconds unless told
(:attr:`~sioux_marl.envs.config.EnvConfig.halting_counts`; ``"per_second"`` if absent).

The total scheduled demand is :func:`~.od_table.expected_vehicles` summed over the ODs. A table
with no demand rows, or whose demand sums to zero, is an error too;
:func:`~sioux_marl.envs.demand.departures` applies the same cap after ``demand_scale``.
"""

from __future__ import annotations

from pathlib import Path

from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.digest import files_digest
from sioux_marl.scenario.model import HALTING_COUNTS, STATE_CHARS, Edge, Phase, Scenario, Signal, Vehicle, natural_key
from sioux_marl.scenario.net_file import read_network
from sioux_marl.scenario.od_table import read_ods, read_profiles
from sioux_marl.scenario.relevance import relevance_graph
from sioux_marl.scenario.route_agents import derive_route_agents
from sioux_marl.scenario.scenario_json import MAX_GREEN_S, read_spec, resolve, spec_files
from sioux_marl.scenario.sources import read_number, read_rows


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


def load_scenario(scenario: str | Path = "sioux_falls") -> Scenario:
    """Load a bundled scenario by name (``sioux_falls``, ``paper_example``) or a scenario folder."""
    root = resolve(scenario)
    spec = read_spec(root)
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
    profiles = read_profiles(files["profiles"], spec["horizon_s"] // spec["period_s"])
    ods = read_ods(files["demand"], net, nodes, edge_between, profiles, spec["period_s"], spec["vehicle_types"], spec["format"])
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
