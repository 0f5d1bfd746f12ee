"""What the paper's Eq. 1 costs on an imported network: one hour of SUMO steps alone; with the
halting count of every watched approach lane read each second (a call per lane, as the env's
``halting_counts="per_second"`` reads them); with the same counts from one lane subscription per
second; and the env's simulation wrapper stepping the hour in control steps of 5 s both ways
(``Simulation.advance``, ``per_second`` and ``lane_data``: SUMO's laneData sums, read once per
control step). CPU seconds of this process, runs alternated. Then how far the two counts agree:
the env in signal mode for the same seconds, both ways, under one sequence of random phases (so the
traffic is the same): the lane-steps whose halting vehicle-seconds differ, and the differences
summed over lanes, over each signal's lanes and over the network, against the per-second total.

    python -m benchmarks.halting_reads [--network grid4x4] [--repeats 2] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import sioux_marl
from benchmarks.sumo_rl_nets import nets_dir, network_files
from sioux_marl.envs.signals import LaneWatch
from sioux_marl.lane_data import lane_data_xml
from sioux_marl.scenario.importer import import_network
from sioux_marl.sim import Simulation
from sioux_marl.sumo_bin import sumo_command

HALTING = 0x14  # TraCI's LAST_STEP_VEHICLE_HALTING_NUMBER
STEP_S = 5
WAYS = ("steps alone", "calls", "subscription", "advance, per_second", "advance, lane_data")


def run(scenario, lanes: list[str], how: str, seconds: int, work: Path) -> float:
    if how.startswith("advance"):
        return run_advance(scenario, lanes, how.endswith("lane_data"), seconds, work)
    import libsumo

    libsumo.start(sumo_command(scenario.net_file, scenario.source_routes, seed=0, time_to_teleport=600, options=_begin(scenario)))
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


def _begin(scenario) -> list[str]:
    """From the source's first second, as the env replays it (cologne8's trips start at 7:00)."""
    return ["--begin", f"{scenario.source_begin_s:g}"]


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
        options=_begin(scenario),
    )
    schedule = [[] for _ in range(STEP_S)]
    t0 = time.process_time()
    for _ in range(seconds // STEP_S):
        sim.advance(schedule, lanes)
    dt = time.process_time() - t0
    sim.close()
    return dt


def halting_record(folder, halting_counts: str, seconds: int, seed: int = 4, backend: str = "auto"):
    """Per control step and approach lane, the halting vehicle-seconds and the queue at its end, as
    a reward reads them (``view.halting_seconds``, ``view.halting``), and the arrivals, under random
    phases drawn from a fixed generator (so both counts see the same traffic)."""
    seen, queues = [], []

    def recorder(view):
        seen.append(np.array(view.halting_seconds))
        queues.append(np.array(view.halting))
        return -view.per_signal(view.halting)

    env = sioux_marl.parallel_env(
        folder, mode="signal", horizon_s=seconds, halting_counts=halting_counts, backend=backend, signal_reward=recorder
    )
    env.reset(seed=seed)
    rng = np.random.default_rng(1)
    while env.agents:
        env.step({a: int(rng.integers(env.action_space(a).n)) for a in env.agents})
    arrived = env.episode_metrics()["arrived"]
    env.close()
    return np.array(seen), np.array(queues), arrived


def agreement(folder, seconds: int) -> dict:
    """The laneData's sums against the per-second reads, on the same traffic."""
    (reads, _, arrived), (summed, _, summed_arrived) = (halting_record(folder, h, seconds) for h in ("per_second", "lane_data"))
    owners = np.array([i for i, s in enumerate(sioux_marl.load_scenario(folder).signals) for _ in s.approach_lanes])
    per_signal = [np.stack([np.bincount(owners, row, minlength=owners.max() + 1) for row in x]) for x in (reads, summed)]
    total = float(reads.sum())
    return {
        "seconds": seconds,
        "arrived": [arrived, summed_arrived],
        "vehicle_seconds": total,
        "lane_steps_differing": float((np.abs(summed - reads) > 1e-9).mean()),
        "lanes_abs_diff_share": float(np.abs(summed - reads).sum() / total),
        "signals_abs_diff_share": float(np.abs(per_signal[1] - per_signal[0]).sum() / total),
        "network_diff_share": float((summed.sum() - total) / total),
    }


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--network", default="grid4x4")
    p.add_argument("--repeats", type=int, default=2)
    p.add_argument("--seconds", type=int, default=3600)
    p.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    a = p.parse_args()
    times: dict[str, list[float]] = {how: [] for how in WAYS}
    with tempfile.TemporaryDirectory() as tmp:
        import_network(**network_files(nets_dir(), a.network), out=Path(tmp) / a.network)
        scenario = sioux_marl.load_scenario(Path(tmp) / a.network)
        lanes = list(LaneWatch(scenario.signals).lanes)
        print(f"{a.network}: {len(lanes)} watched lanes, {a.seconds} s")
        for _ in range(a.repeats):
            for how in WAYS:
                times[how].append(run(scenario, lanes, how, a.seconds, Path(tmp)))
                print(f"  {how:<20} {times[how][-1]:6.2f} CPU s", flush=True)
        agreed = agreement(Path(tmp) / a.network, a.seconds)
    print(
        f"  lane_data against per_second, random phases: {agreed['lane_steps_differing']:.2%} of lane-steps differ; "
        f"|difference| {agreed['lanes_abs_diff_share']:.2%} of the {agreed['vehicle_seconds']:.0f} vehicle-seconds over lanes, "
        f"{agreed['signals_abs_diff_share']:.2%} over signals, {agreed['network_diff_share']:+.4%} over the network"
    )
    if a.json:
        command = shlex.join(["python", "-m", "benchmarks.halting_reads", *sys.argv[1:]])
        out = {"command": command, "network": a.network, "watched_lanes": len(lanes), "seconds": a.seconds}
        a.json.write_text(json.dumps({**out, "cpu_s": times, "agreement": agreed}, indent=2) + "\n")


if __name__ == "__main__":
    main()
