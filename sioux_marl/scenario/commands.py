"""``sioux-marl scenario import`` (registered into the CLI): any SUMO network as a scenario folder."""

from __future__ import annotations

import argparse
from pathlib import Path

from sioux_marl.errors import ConfigError
from sioux_marl.scenario.importer import DEFAULT_K, DEFAULT_PERIOD_S, DEFAULT_ROUTED_ODS, DEMANDS, REPORT


def _routed_ods(text: str) -> int | str:
    if text == "all":
        return text
    try:
        value = int(text)
    except ValueError:
        value = -1
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected an integer >= 0 or 'all', got {text!r}")
    return value


def _import(ns: argparse.Namespace) -> int:
    from sioux_marl.scenario.import_report import report_text
    from sioux_marl.scenario.importer import import_network

    sources = [Path(s) for s in ns.sources]
    if len(sources) == 1 and sources[0].suffix == ".sumocfg":
        net, routes, cfg = None, None, sources[0]
    elif len(sources) >= 2 and ".sumocfg" not in {s.suffix for s in sources}:
        net, routes, cfg = sources[0], sources[1:], None
    else:
        raise ConfigError("sources", ns.sources, "NET.net.xml ROUTES.rou.xml [MORE.rou.xml ...], or one CFG.sumocfg")
    report = import_network(
        net,
        routes,
        ns.out,
        sumocfg=cfg,
        begin=ns.begin,
        end=ns.end,
        period_s=ns.period,
        k=ns.k,
        routed_ods=ns.routed_ods,
        ods=[tuple(od) for od in ns.od or ()],
        exclude_signals=ns.exclude_signal or (),
        name=ns.name,
        demand=ns.demand,
        overwrite=ns.overwrite,
    )
    print(report_text(report))
    print(f"  report   {Path(ns.out) / REPORT}")
    return 0


def register(sub) -> None:
    cmd = sub.add_parser("scenario", help="scenario folders: import a SUMO network")
    cmds = cmd.add_subparsers(dest="scenario_command", required=True)
    imp = cmds.add_parser(
        "import",
        help="write a scenario folder from a SUMO network and its route files (or a .sumocfg)",
        description="Signals from the network's traffic-light programs, demand from the route files grouped into OD pairs, "
        "route sets from the file's alternatives or the k fastest paths; prints and writes a report of what was "
        "imported and skipped.",
    )
    imp.add_argument("sources", nargs="+", metavar="FILE", help="NET.net.xml ROUTES.rou.xml [MORE.rou.xml ...], or CFG.sumocfg")
    imp.add_argument("--out", required=True, help="the scenario folder to write")
    imp.add_argument("--name", default=None, help="scenario name [the folder's name]")
    imp.add_argument("--overwrite", action="store_true", help="replace the scenario folder at --out (only a scenario folder)")
    imp.add_argument("--begin", type=float, default=None, help="first second of demand [the sumocfg's, else the first departure]")
    imp.add_argument("--end", type=float, default=None, help="end of the demand window [the sumocfg's, else after the last]")
    imp.add_argument(
        "--period", type=int, default=DEFAULT_PERIOD_S, help=f"seconds per demand period (profile step) [{DEFAULT_PERIOD_S}]"
    )
    imp.add_argument(
        "--demand",
        choices=DEMANDS,
        default="source",
        help="the env's default demand: the route files replayed as SUMO runs them (source), or drawn per seed from their "
        "OD counts per period (od) [source]",
    )
    imp.add_argument("--k", type=int, default=DEFAULT_K, help=f"routes per routed OD [{DEFAULT_K}]")
    imp.add_argument(
        "--routed-ods",
        type=_routed_ods,
        default=DEFAULT_ROUTED_ODS,
        metavar="N|all",
        help=f"the N busiest ODs get route alternatives (and route agents) [{DEFAULT_ROUTED_ODS}]",
    )
    imp.add_argument(
        "--od",
        nargs=2,
        action="append",
        metavar=("FROM_EDGE", "TO_EDGE"),
        help="give this OD (first edge, last edge) route alternatives; repeatable, replaces --routed-ods",
    )
    imp.add_argument(
        "--exclude-signal", action="append", metavar="TLS", help="leave this traffic light to its own program; repeatable"
    )
    imp.set_defaults(func=_import)
