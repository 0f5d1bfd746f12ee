"""The ``sioux-marl`` command line."""

from __future__ import annotations

import argparse
import json
import shlex
import sys

from sioux_marl.agents import commands as agent_commands
from sioux_marl.benchmark import commands as benchmark_commands
from sioux_marl.errors import SiouxMarlError
from sioux_marl.experiments import commands as experiment_commands
from sioux_marl.scenario import commands as scenario_commands


def _simulate(args: argparse.Namespace) -> int:
    from sioux_marl.scenario import load_scenario
    from sioux_marl.simulate import simulate_fixed_time

    scenario = load_scenario(args.scenario)
    result = simulate_fixed_time(
        scenario, seed=args.seed, demand_scale=args.demand_scale, departures=args.departures, progress=not args.no_progress
    )
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(f"scenario {scenario.name}: {scenario.horizon_s} s, fixed-time signals, pre-defined routes, seed {args.seed}")
        for key, value in result.items():
            print(f"  {key:<20} {value:10.3f}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="sioux-marl", description="Joint signal control and routing with MARL over SUMO.")
    sub = parser.add_subparsers(dest="command", required=True)
    sim = sub.add_parser("simulate", help="run one episode on the fixed-time plan and print its metrics")
    sim.add_argument("--scenario", default="sioux_falls", help="bundled name (sioux_falls, paper_example) or a scenario folder")
    sim.add_argument("--seed", type=int, default=0, help="SUMO and demand seed")
    sim.add_argument("--demand-scale", type=float, default=1.0, help="multiplies every OD flow")
    sim.add_argument("--departures", choices=("even", "poisson"), default="even", help="departure process")
    sim.add_argument("--json", action="store_true", help="print the metrics as JSON")
    sim.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    sim.set_defaults(func=_simulate)
    agent_commands.register(sub)  # train
    agent_commands.register_pretrained(sub)  # pretrained list | export
    agent_commands.register_runs(sub)  # runs
    benchmark_commands.register(sub)  # evaluate
    experiment_commands.register(sub)  # experiment table2 | curves | compliance | demand
    scenario_commands.register(sub)  # scenario import
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    args = build_parser().parse_args(argv)
    args.command_line = shlex.join(["sioux-marl", *argv])  # recorded by the commands that write results
    try:
        return args.func(args)
    except SiouxMarlError as exc:
        print(f"sioux-marl: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
