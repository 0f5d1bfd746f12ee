"""Env overhead: one episode of the same actions through the env and through raw libsumo.

    python -m benchmarks.env_step [--scenario sioux_falls] [--repeats 7]

(a) ``parallel_env`` (observations, rewards, metrics, fingerprints); (b) libsumo directly with
no observations: SUMO started with the env's own command line (:func:`sioux_marl.sumo_bin.sumo_command`,
so SUMO does the same work), the same signal states (same phase machine) and the same reroutes,
then ``simulationStep``. Actions: signals cycle their phases every 30 s, routing agents pick seeded
random routes. Both runs must end with the same arrivals (same traffic). Prints both times and the
ratio env / raw. Runs alternate; the ratio of the fastest runs and the median
ratio of back-to-back pairs are printed (this 2-core machine is noisy). A third run, "bare SUMO",
drops the one option that is the env's measurement rather than traffic (SUMO's trip statistics,
which give the tripinfo-exact delay), to show SUMO's own share of the overhead.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from functools import partial
from pathlib import Path
from types import SimpleNamespace

import numpy as np
from tqdm import tqdm

import sioux_marl
from benchmarks.plans import action_plan
from sioux_marl.envs.config import EnvConfig
from sioux_marl.envs.demand import episode_demand
from sioux_marl.envs.signals import SignalBank, install_programs
from sioux_marl.sim import install_program
from sioux_marl.sumo_bin import sumo_command


def run_env(scenario: str, plan, seed: int) -> tuple[float, float]:
    env = sioux_marl.parallel_env(scenario)
    env.reset(seed=seed)
    t0 = time.perf_counter()
    for actions in plan:
        _, _, _, _, infos = env.step(actions)
    dt = time.perf_counter() - t0
    arrived = next(iter(infos.values()))["arrived"]
    env.close()
    return dt, arrived


STATISTICS_OPTION = "--duration-log.statistics"  # followed by its value on the command line


def run_raw(
    scenario: str,
    plan,
    seed: int,
    bare: bool = False,
    mode: str = "joint",
    before_steps=None,
    transition_s: int = 5,
    timer=time.perf_counter,
) -> tuple[float, float]:
    """Seconds (of ``timer``) and arrivals of ``plan`` (one action dict per control step, the agents
    of ``mode``) driven through raw libsumo: in routing mode the signals run the env's default
    fixed-time programs, in signal mode vehicles keep their pre-defined routes, as in the env (with
    its ``transition_s``); the env's demand (the OD model's departures, or a replayed scenario's
    route files). ``before_steps`` is called once SUMO is ready, just before the timed steps (e.g. a
    barrier of concurrent runs)."""
    import libsumo

    sc = sioux_marl.load_scenario(scenario)
    cfg = EnvConfig(mode=mode, transition_s=transition_s).for_scenario(sc)
    sets_signals, reroutes = mode != "routing", mode != "signal"
    with tempfile.TemporaryDirectory(prefix="bench_") as tmp:
        demand = episode_demand(sc, cfg, seed, Path(tmp))
        cmd = sumo_command(sc.net_file, demand.routes, seed=seed, time_to_teleport=cfg.time_to_teleport_s, options=demand.options)
        if bare:
            at = cmd.index(STATISTICS_OPTION)
            del cmd[at : at + 2]
        libsumo.start(cmd)  # SUMO has read the routes once started
    bank = SignalBank(sc.signals, 5, transition_s)
    if sets_signals:
        for j, state in bank.reset():
            libsumo.trafficlight.setRedYellowGreenState(j, state)
    else:
        install_programs(SimpleNamespace(install_program=partial(install_program, libsumo)), sc, "fixed")
    ras = sc.route_agents if reroutes else []
    tails = [ra.remaining_edges(sc.od(ra.od)) for ra in ras]
    replayed = demand.source is not None
    ends = {(od.routes[0].edges[0], od.routes[0].edges[-1]): od.index for od in sc.ods}
    od_of: dict[str, int | None] = {}  # replayed: a vehicle's OD, read from its route as it departs
    arrived = 0
    if before_steps is not None:
        before_steps()
    t0 = timer()
    for actions in plan:
        schedule = bank.plan([actions[s] for s in sc.signal_ids]) if sets_signals else [()] * bank.control_step_s
        for i, ra in enumerate(ras):
            for v in libsumo.edge.getLastStepVehicleIDs(ra.upstream):
                if (od_of.get(v) if replayed else int(v.split(".")[0])) == ra.od:
                    libsumo.vehicle.setRoute(v, tails[i][actions[ra.agent_id]])
        for second in schedule:
            for j, state in second:
                libsumo.trafficlight.setRedYellowGreenState(j, state)
            libsumo.simulationStep()
            arrived += libsumo.simulation.getArrivedNumber()
            if replayed and ras:
                for v in libsumo.simulation.getDepartedIDList():
                    route = libsumo.vehicle.getRoute(v)
                    od_of[v] = ends.get((route[0], route[-1]))
    dt = timer() - t0
    libsumo.close()
    return dt, arrived


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="sioux_falls")
    p.add_argument("--repeats", type=int, default=7)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    a = p.parse_args()
    env = sioux_marl.parallel_env(a.scenario)
    plan = action_plan(env, env.config.num_steps, a.seed)
    env_times, raw_times, bare_times = [], [], []
    for _ in tqdm(range(a.repeats), desc="raw / bare / env runs"):
        dt, raw_arrived = run_raw(a.scenario, plan, a.seed)
        raw_times.append(dt)
        bare_times.append(run_raw(a.scenario, plan, a.seed, bare=True)[0])
        dt, env_arrived = run_env(a.scenario, plan, a.seed)
        env_times.append(dt)
    if env_arrived != raw_arrived:
        raise SystemExit(f"traffic differs: env arrived {env_arrived}, raw {raw_arrived}; the comparison is void")
    pair_ratios = sorted(e / r for e, r in zip(env_times, raw_times))
    result = {
        "scenario": a.scenario,
        "steps": len(plan),
        "arrived": env_arrived,
        "raw_s": min(raw_times),
        "env_s": min(env_times),
        "ratio": min(env_times) / min(raw_times),
        "median_pair_ratio": float(np.median(pair_ratios)),
        "pair_ratios": pair_ratios,
        "bare_sumo_s": min(bare_times),
        "ratio_vs_bare_sumo": min(env_times) / min(bare_times),
        "median_pair_ratio_vs_bare_sumo": float(np.median([e / b for e, b in zip(env_times, bare_times)])),
    }
    print(f"{a.scenario}: {len(plan)} control steps, {env_arrived:.0f} arrived, {a.repeats} runs each")
    print(f"  raw libsumo  {result['raw_s']:.2f} s  (the env's SUMO command line)")
    print(f"  env          {result['env_s']:.2f} s")
    print(f"  ratio        {result['ratio']:.3f}  (fastest env / fastest raw)")
    print(f"  median ratio {result['median_pair_ratio']:.3f}  (of {len(pair_ratios)} back-to-back raw/env pairs)")
    print(
        f"  bare SUMO    {result['bare_sumo_s']:.2f} s  (without SUMO's trip statistics): "
        f"ratio {result['ratio_vs_bare_sumo']:.3f}, median {result['median_pair_ratio_vs_bare_sumo']:.3f}"
    )
    if a.json:
        a.json.write_text(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
