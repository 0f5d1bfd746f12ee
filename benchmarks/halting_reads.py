"""What the paper's Eq. 1 costs on an imported network: one hour of SUMO steps alone; with the
halting count of every watched approach lane read each second (a call per lane, as the env's
``halting_counts="per_second"`` reads them); with the same counts from one lane subscription per
second; and the env's simulation wrapper stepping the hour in control steps of 5 s both ways
(``Simulation.advance``, ``per_second`` and ``lane_data``: SUMO's laneData sums, read once per
control step). CPU seconds of this process, runs alternated.

    python -m benchmarks.halting_reads [--network grid4x4] [--repeats 2]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import sioux_marl
from benchmarks.sumo_rl_nets import nets_dir, network_files
from sioux_marl.envs.signals import LaneWatch
from sioux_marl.scenario.importer import import_network
from sioux_marl.sim import Simulation, lane_data_xml
from sioux_marl.sumo_bin import sumo_command

HALTING = 0x14  # TraCI's LAST_STEP_VEHICLE_HALTING_NUMBER
STEP_S = 5
WAYS = ("steps alone", "calls", "subscription", "advance, per_second", "advance, lane_data")


def run(scenario, lanes: list[str], how: str, seconds: int, work: Path) -> float:
    if how.startswith("advance"):
        return run_advance(scenario, lanes, how.endswith("lane_data"), seconds, work)
    import libsumo

    libsumo.start(sumo_command(scenario.net_file, scenario.source_routes, seed=0, time_to_teleport=600))
    if how == "subscription":
        for lane in lanes:
            libsumo.lane.subscribe(lane, [HALTING])
    halting, step = libsumo._libsumo.lane_getLastStepHaltingNumber, libsumo._libsumo.simulation_step
    t0 = time.process_time()
    for _ in range(seconds):
        step()
        if how == "calls":
            list(map(halting, lanes))
        elif how == "subscription":
            results = libsumo.lane.getAllSubscriptionResults()
            [results[lane][HALTING] for lane in lanes]
    dt = time.process_time() - t0
    libsumo.close()
    return dt


def run_advance(scenario, lanes: list[str], lane_data: bool, seconds: int, work: Path) -> float:
    """The network's own programs run the signals, so every second's schedule is empty."""
    additional = work / "halting.add.xml"
    additional.write_text(lane_data_xml(lanes))
    sim = Simulation("libsumo")
    sim.start(
        scenario.net_file,
        scenario.source_routes,
        seed=0,
        time_to_teleport=600,
        additional=(str(additional),) if lane_data else (),
        lane_data=lanes if lane_data else None,
    )
    schedule = [[] for _ in range(STEP_S)]
    t0 = time.process_time()
    for _ in range(seconds // STEP_S):
        sim.advance(schedule, lanes)
    dt = time.process_time() - t0
    sim.close()
    return dt


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--network", default="grid4x4")
    p.add_argument("--repeats", type=int, default=2)
    p.add_argument("--seconds", type=int, default=3600)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        import_network(**network_files(nets_dir(), a.network), out=Path(tmp) / a.network)
        scenario = sioux_marl.load_scenario(Path(tmp) / a.network)
        lanes = list(LaneWatch(scenario.signals).lanes)
        print(f"{a.network}: {len(lanes)} watched lanes, {a.seconds} s")
        for _ in range(a.repeats):
            for how in WAYS:
                print(f"  {how:<20} {run(scenario, lanes, how, a.seconds, Path(tmp)):6.2f} CPU s", flush=True)


if __name__ == "__main__":
    main()
