"""Any SUMO network with its demand as a scenario folder (``sioux-marl scenario import``).

    from sioux_marl.scenario.importer import import_network
    report = import_network("grid4x4.net.xml", ["grid4x4_1.rou.xml"], "grid4x4")
    report = import_network(None, None, "cologne8", sumocfg="cologne8.sumocfg")
    env = sioux_marl.parallel_env("grid4x4", mode="joint")

What it infers, and what overrides it:

* **Signals**: every traffic light with a usable program becomes a signal agent, its green phases
  the phase set and the program the fixed-time plan (:mod:`.tls_programs`); the env's transition
  time is the programs' median yellow + all-red time. ``exclude_signals`` leaves junctions to
  their own program, as are those without a usable one.
* **Window**: the episode starts where the demand does (its first departure, whole seconds) and
  ends after its last, unless ``begin``/``end`` or the sumocfg's ``<time>`` say otherwise. Episode
  second 0 is second ``begin`` of the source. The horizon (``scenario.json``'s ``horizon_s``, the
  episode ``parallel_env(folder)`` runs unless ``horizon_s`` says otherwise) is whole ``period_s``
  periods and at least an hour, the episode of the literature's benchmarks.
* **Demand**: the route files are copied into ``routes/`` and, by default (``demand="source"``),
  the env replays them as SUMO runs them (``demand_model="source"``): every vehicle, trip and flow
  at its own time, lane, speed, type and ``via``, from second ``begin`` of the source. They are
  also grouped into ODs by first and last edge and counted per ``period_s`` (:mod:`.od_demand`):
  the routing agents' ODs, and the OD model that ``demand="od"`` (or the env's
  ``demand_model="od"``) runs instead, drawing departures from each OD's count per period
  (``departures``, ``demand_scale``, a new draw per seed): counts per period are kept, exact
  departure times are not.
* **Routes**: an OD's routes from the file where it gives two or more, otherwise its route (or the
  fastest path) and the next fastest, up to ``k``; ``routed_ods`` busiest ODs (``"all"``: every
  one) get alternatives, or exactly the ``ods`` named as (first edge, last edge). Route agents and
  the relevance graph follow as for every scenario (:mod:`.route_agents`, :mod:`.relevance`).
* **Vehicle types**: the file's vTypes as they are, in each OD's shares (:mod:`.vtypes`).
* **Halting counts**: ``halting_counts="lane_data"``: the env takes the approach lanes' halting
  vehicle-seconds from a SUMO laneData rather than reading each lane every second (the env's
  ``halting_counts`` chooses otherwise; see :class:`~sioux_marl.envs.config.EnvConfig`).

Written: ``network.net.xml`` (the network byte for byte), ``signals.csv``, ``od.csv``,
``profiles.csv``, ``routes/`` (the route files byte for byte, with ``demand="source"``),
``scenario.json``, and ``import_report.json``: what was imported and what was
skipped, and why (not part of the scenario's content hash). Bad input raises a
:class:`~sioux_marl.errors.ScenarioError` naming the file and the element, before anything is
written: the loader's caps (peak flow per OD, vehicles per episode) are checked on the source.
The folder is written aside and moved into place whole, so a failed import leaves nothing behind;
a folder that is not empty is replaced only with ``overwrite``, and only if it holds a scenario.
"""

from __future__ import annotations

import csv
import json
import math
import os
import shutil
import tempfile
from collections.abc import Iterable, Sequence
from pathlib import Path

from sioux_marl.errors import ConfigError, ScenarioError
from sioux_marl.scenario.import_report import build_report, demand_report
from sioux_marl.scenario.loader import load_scenario
from sioux_marl.scenario.model import natural_key
from sioux_marl.scenario.net_file import read_network
from sioux_marl.scenario.od_demand import Window, group_demand, route_sets, type_shares, used_types
from sioux_marl.scenario.od_table import MAX_EPISODE_VEHICLES
from sioux_marl.scenario.route_files import read_route_files
from sioux_marl.scenario.scenario_json import FORMAT, MAX_HORIZON_S
from sioux_marl.scenario.sources import MAX_PEAK_FLOW_VEH_H
from sioux_marl.scenario.sumocfg import read_sumocfg
from sioux_marl.scenario.tls_programs import common_transition_s, signal_plans

DEFAULT_K = 3
DEFAULT_PERIOD_S = 300
DEFAULT_ROUTED_ODS = 20
MIN_HORIZON_S = 3600  # an hour: the episode of the bundled scenarios and of RESCO's benchmarks
REPORT = "import_report.json"
FILES = {"network": "network.net.xml", "signals": "signals.csv", "demand": "od.csv", "profiles": "profiles.csv"}
DEMANDS = ("source", "od")  # the env's default demand model for the scenario: its route files replayed, or the OD table
ROUTES_DIR = "routes"


def _read_net(net_file: Path):
    net, _ = read_network(net_file, with_programs=True)
    for n in net.getNodes():
        if any(c.isspace() or c == "|" for c in n.getID()):
            raise ScenarioError(net_file, f"junction id {n.getID()!r} holds whitespace or '|', which od.csv uses as separators")
    return net


def _window(items, begin, end, period_s: int, cfg, route_paths) -> tuple[Window, str]:
    """The demand's window and how it was chosen: given, from the sumocfg, or the demand's own span."""
    how = []
    if begin is None and cfg is not None and cfg.begin is not None:
        begin = cfg.begin
        how.append("begin from the sumocfg")
    if end is None and cfg is not None and cfg.end is not None:
        end = cfg.end
        how.append("end from the sumocfg")
    if not items and (begin is None or end is None):
        raise ScenarioError(route_paths[0], "no vehicles, trips or flows to import")
    if begin is None:
        begin = math.floor(min(i.begin for i in items))
        how.append("begin at the first departure")
    if end is None:
        end = max(i.end if i.end > i.begin else math.floor(i.begin) + 1 for i in items)
        how.append("end after the last")
    if not end > begin:
        raise ScenarioError(route_paths[0], f"the window [{begin:g}, {end:g}) s is empty")
    horizon = int(math.ceil(max(end - begin, MIN_HORIZON_S) / period_s) * period_s)
    if horizon > MAX_HORIZON_S:
        raise ScenarioError(
            route_paths[0], f"the window [{begin:g}, {end:g}) s is longer than a day ({MAX_HORIZON_S} s); pass begin/end"
        )
    return Window(float(begin), float(end), period_s, horizon), "; ".join(how) or "begin and end as given"


def _routed(demand, ods: Sequence[tuple[str, str]], routed_ods, route_paths) -> set[tuple[str, str]]:
    if ods:
        missing = [od for od in ods if tuple(od) not in demand]
        if missing:
            raise ScenarioError(route_paths[0], f"no demand in the window runs from and to the edges {missing} (option ods)")
        return {tuple(od) for od in ods}
    busiest = sorted(demand, key=lambda key: (-demand[key].vehicles, key))
    return set(busiest if routed_ods == "all" else busiest[:routed_ods])


def _check_out(out: Path, overwrite: bool) -> None:
    if out.exists() and not out.is_dir():
        raise ConfigError("out", str(out), "a folder to write the scenario into; this is a file")
    if not out.exists() or not any(out.iterdir()):
        out.parent.mkdir(parents=True, exist_ok=True)
        return
    if not overwrite:
        raise ConfigError("out", str(out), "a new or empty folder, or overwrite=True (--overwrite) to replace the scenario there")
    if not (out / "scenario.json").is_file():
        raise ConfigError("out", str(out), "a scenario folder (with scenario.json) for overwrite to replace; this one holds none")


def _check_limits(demand, sets, window: Window, route_paths) -> None:
    """The loader's caps (od.csv's peak flow per OD, the episode's total), checked on the source
    before anything is written, naming the source's elements."""
    files = ", ".join(str(p) for p in route_paths)
    for key in sets:
        od = demand[key]
        peak = float(od.counts.max()) * 3600 / window.period_s
        if peak > MAX_PEAK_FLOW_VEH_H:
            raise ScenarioError(
                files,
                f"the demand from edge {key[0]!r} to {key[1]!r} ({od.elements[0]} and {len(od.elements) - 1} more) peaks at "
                f"{peak:.4g} veh/h in a {window.period_s} s period, above the {MAX_PEAK_FLOW_VEH_H:,.0f} veh/h a scenario allows",
            )
    total = math.fsum(float(demand[key].counts.sum()) for key in sets)
    if total > MAX_EPISODE_VEHICLES:
        raise ScenarioError(
            files, f"the demand in the window, {total:.4g} vehicles, is above the {MAX_EPISODE_VEHICLES:,} an episode allows"
        )


def _check_options(k, period_s, routed_ods, demand) -> None:
    if demand not in DEMANDS:
        raise ConfigError("demand", demand, f"one of {DEMANDS}")
    for name, value in (("k", k), ("period_s", period_s)):
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise ConfigError(name, value, "an integer >= 1")
    if routed_ods != "all" and (isinstance(routed_ods, bool) or not isinstance(routed_ods, int) or routed_ods < 0):
        raise ConfigError("routed_ods", routed_ods, "an integer >= 0 or 'all'")


def _write_csv(path: Path, header: Sequence[str], rows: Iterable[Sequence]) -> None:
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)


def _nodes(net, edges: Sequence[str]) -> list[str]:
    return [net.getEdge(edges[0]).getFromNode().getID(), *(net.getEdge(e).getToNode().getID() for e in edges)]


def _write_demand(out: Path, net, demand, sets, window: Window) -> None:
    profiles: dict[tuple[str, ...], int] = {}
    rows = []
    for index, key in enumerate(sorted(sets, key=lambda kv: (natural_key(kv[0]), natural_key(kv[1]))), start=1):
        od = demand[key]
        peak = float(od.counts.max())
        ratios = tuple(f"{c / peak:.9g}" for c in od.counts)
        profile = profiles.setdefault(ratios, len(profiles) + 1)
        nodes = [_nodes(net, r) for r in sets[key]]
        routes = "|".join(" ".join(n) for n in nodes)
        route_edges = "|".join(" ".join(r) for r in sets[key])  # what the env drives: parallel edges told apart
        flow = f"{peak * 3600 / window.period_s:.9g}"
        rows.append([index, nodes[0][0], nodes[0][-1], flow, profile, routes, route_edges, type_shares(od), " ".join(key)])
    _write_csv(
        out / FILES["demand"],
        ["index", "origin", "destination", "peak_flow_veh_h", "profile", "routes", "route_edges", "vehicle_types", "edges"],
        rows,
    )
    header = ["profile", *(f"p{n + 1}" for n in range(window.n_periods))]
    _write_csv(out / FILES["profiles"], header, ([k, *ratios] for ratios, k in profiles.items()))


def _inputs(net, routes, sumocfg):
    """(sumocfg or None, network file, route files): as given, else as the sumocfg names them."""
    cfg = read_sumocfg(sumocfg) if sumocfg is not None else None
    net_file = Path(net) if net is not None else cfg.net if cfg else None
    given = [routes] if isinstance(routes, (str, Path)) else list(routes or ())
    route_paths = [Path(r) for r in given] or list(cfg.routes if cfg else ())
    if net_file is None or not route_paths:
        raise ConfigError("net/routes", (net, routes), "a network and route files, or a sumocfg naming them")
    return cfg, net_file, route_paths


def _copied_routes(route_paths) -> list[str]:
    """Where the source route files go in the scenario folder: their own names under ``routes/``,
    numbered where two share one."""
    names = [p.name for p in route_paths]
    return [f"{ROUTES_DIR}/{n}" if names.count(n) == 1 else f"{ROUTES_DIR}/{i}-{n}" for i, n in enumerate(names)]


def _spec(name: str, net_file: Path, route_paths, window: Window, yellow_s: float, vehicle_types, uncontrolled, options) -> dict:
    sources = ", ".join(p.name for p in (net_file, *route_paths))
    replay = {}
    if options["demand"] == "source":
        replay = {"source_routes": _copied_routes(route_paths), "source_begin_s": window.begin_s}
    return {
        "name": name,
        "format": FORMAT,  # routes as edges too (od.csv's route_edges)
        "description": f"Imported by sioux-marl scenario import from {sources}.",
        "horizon_s": window.horizon_s,
        "period_s": window.period_s,
        "files": FILES,
        "fixed_time": {"yellow_s": yellow_s},
        "vehicle_types": vehicle_types,
        "uncontrolled_signals": sorted(uncontrolled, key=natural_key),
        # a city network watches hundreds of approach lanes: SUMO sums their halting at a fraction of
        # the cost of reading each lane every second (EnvConfig.halting_counts)
        "halting_counts": "lane_data",
        **replay,
        "import": {
            "network": net_file.name,
            "routes": [p.name for p in route_paths],
            "time_origin_s": window.begin_s,
            "window_end_s": window.end_s,
            "options": options,
        },
    }


def import_network(
    net: str | Path | None,
    routes: str | Path | Sequence[str | Path] | None,
    out: str | Path,
    *,
    sumocfg: str | Path | None = None,
    begin: float | None = None,
    end: float | None = None,
    period_s: int = DEFAULT_PERIOD_S,
    k: int = DEFAULT_K,
    routed_ods: int | str = DEFAULT_ROUTED_ODS,
    ods: Sequence[tuple[str, str]] = (),
    exclude_signals: Iterable[str] = (),
    name: str | None = None,
    demand: str = "source",
    overwrite: bool = False,
) -> dict:
    """Write a scenario folder at ``out`` from a network and route files (or a ``sumocfg`` naming
    them); returns the import report, also written as ``out/import_report.json``. ``out`` must be
    new or empty, or, with ``overwrite``, a scenario folder (one holding ``scenario.json``), which
    is then replaced whole once the new one is complete."""
    _check_options(k, period_s, routed_ods, demand)
    out = Path(out)
    _check_out(out, overwrite)
    cfg, net_file, route_paths = _inputs(net, routes, sumocfg)
    network = _read_net(net_file)
    exclude_signals = sorted(set(exclude_signals), key=natural_key)
    plans, uncontrolled = signal_plans(network, net_file, exclude_signals)
    rf = read_route_files(route_paths)
    window, window_from = _window(rf.items, begin, end, period_s, cfg, route_paths)
    grouped = group_demand(rf, network, window, rf.skipped)
    sets = route_sets(grouped, network, rf.vtypes, _routed(grouped, ods, routed_ods, route_paths), k, rf.skipped)
    if not sets:
        raise ScenarioError(route_paths[0], "no demand left to import (see the skipped reasons)")
    _check_limits(grouped, sets, window, route_paths)
    options = {
        "period_s": period_s,
        "k": k,
        "routed_ods": routed_ods,
        "ods": [list(o) for o in ods],
        "exclude_signals": exclude_signals,
        "demand": demand,
    }
    yellow_s = round(common_transition_s(plans), 3)
    types = used_types([grouped[key] for key in sets], rf)
    spec = _spec(name or out.resolve().name, net_file, route_paths, window, yellow_s, types, uncontrolled, options)
    # Written aside and moved in whole: a failed import leaves no half-written folder behind.
    work = Path(tempfile.mkdtemp(prefix=f".{out.name}.importing-", dir=out.parent))
    try:
        shutil.copyfile(net_file, work / FILES["network"])
        signal_rows = [[p.junction, i, n, state, f"{g:g}"] for p in plans for i, (n, state, g) in enumerate(p.phases)]
        _write_csv(work / FILES["signals"], ["junction", "phase", "name", "state", "green_s"], signal_rows)
        _write_demand(work, network, grouped, sets, window)
        for path, name in zip(route_paths, spec.get("source_routes", ())):
            (work / name).parent.mkdir(exist_ok=True)
            shutil.copyfile(path, work / name)
        (work / "scenario.json").write_text(json.dumps(spec, indent=2) + "\n", encoding="utf-8")
        scenario = load_scenario(work)  # the folder must load as it is
        report = build_report(scenario, out, cfg, (net_file, route_paths), (window, window_from), (plans, uncontrolled, yellow_s))
        report.update(demand_report(grouped, sets, rf, k))
        (work / REPORT).write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
        if out.exists():
            shutil.rmtree(out)
        os.replace(work, out)
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    return report
