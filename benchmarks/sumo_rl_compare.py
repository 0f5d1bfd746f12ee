"""Side by side with sumo-rl on RESCO grid4x4: one signal timing through this env, through sumo-rl's
``SumoEnvironment`` (libsumo) and through raw libsumo, printed as ratios.

    python -m benchmarks.sumo_rl_compare [--repeats 3] [--json results/v1/imported/sumo_rl_compare.json]

The timing: every signal shows its green phases in program order, 30 s each, with a 3 s
transition (sumo-rl's ``yellow_time``; the programs' own), control steps of 5 s, one hour. Both
envs find the same green phases in the network's programs (checked). Each env is measured against
raw libsumo driving the *same* simulation with no observations or rewards: SUMO started with that
env's own command line and demand, the same signal states set at the same seconds, then
``simulationStep``; arrivals must match, so the traffic is the same. This env runs the imported
scenario (its demand regenerated per OD and period, :mod:`sioux_marl.scenario.importer`), in
signal mode (no route agents, as sumo-rl has none); sumo-rl runs the source route file with its
defaults (observation, ``diff-waiting-time`` reward, system and per-agent infos) and this env's
teleport time. Reported: each env's overhead over its raw run, (env - raw) / raw, and their ratio
(target: this env's at most half of sumo-rl's). Only the control steps are timed, not SUMO's
start. Runs alternate, ``--repeats`` times; the fastest of each kind and the median of
back-to-back pairs are given (the machine is shared and noisy).
"""

from __future__ import annotations

import argparse
import json
import os
import shlex
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import sioux_marl
from benchmarks.env_step import run_raw
from benchmarks.sumo_rl_nets import nets_dir, network_files
from sioux_marl.envs.config import EnvConfig
from sioux_marl.scenario.importer import import_network
from sioux_marl.sumo_bin import find_binary, sumo_home

HOLD_STEPS, STEP_S, YELLOW_S = 6, 5, 3
TELEPORT_S = EnvConfig().time_to_teleport_s


def plan(n_phases: dict[str, int], steps: int) -> list[dict[str, int]]:
    return [{tl: (t // HOLD_STEPS) % n for tl, n in n_phases.items()} for t in range(steps)]


def run_env(folder: Path, actions, seed: int) -> tuple[float, float]:
    env = sioux_marl.parallel_env(folder, mode="signal", transition_s=YELLOW_S, control_step_s=STEP_S)
    env.reset(seed=seed)
    t0 = time.perf_counter()
    for a in actions:
        env.step({f"signal_{tl}": k for tl, k in a.items()})
    dt = time.perf_counter() - t0
    arrived = env.episode_metrics()["arrived"]
    env.close()
    return dt, arrived


def run_raw_env(folder: Path, actions, seed: int) -> tuple[float, float]:
    """The env's simulation without the env: its command line, its demand, its phase machine."""
    return run_raw(
        str(folder), [{f"signal_{tl}": k for tl, k in a.items()} for a in actions], seed, mode="signal", transition_s=YELLOW_S
    )


def _raw_loop(libsumo, schedule_of, actions) -> tuple[float, float]:
    arrived = 0
    t0 = time.perf_counter()
    for a in actions:
        for second in schedule_of(a):
            for j, state in second:
                libsumo.trafficlight.setRedYellowGreenState(j, state)
            libsumo.simulationStep()
            arrived += libsumo.simulation.getArrivedNumber()
    dt = time.perf_counter() - t0
    libsumo.close()
    return dt, arrived


def _sumo_rl():
    os.environ.setdefault("SUMO_HOME", str(sumo_home()))  # sumo-rl refuses to import without it
    os.environ["LIBSUMO_AS_TRACI"] = "1"
    from sumo_rl import SumoEnvironment

    return SumoEnvironment


def sumo_rl_env(net: Path, routes: Path, seed: int, seconds: int):
    return _sumo_rl()(
        net_file=str(net),
        route_file=str(routes),
        num_seconds=seconds,
        delta_time=STEP_S,
        yellow_time=YELLOW_S,
        min_green=STEP_S,
        time_to_teleport=int(TELEPORT_S),
        sumo_seed=seed,
        sumo_warnings=False,
    )


def run_sumo_rl(net: Path, routes: Path, actions, seed: int) -> tuple[float, float]:
    env = sumo_rl_env(net, routes, seed, len(actions) * STEP_S)
    env.reset()
    arrived, step = [0], env._sumo_step

    def counted_step():  # arrivals per second, the one call the raw loops make too
        step()
        arrived[0] += env.sumo.simulation.getArrivedNumber()

    env._sumo_step = counted_step
    t0 = time.perf_counter()
    for a in actions:
        env.step(a)
    dt = time.perf_counter() - t0
    env.close()
    return dt, float(arrived[0])


def sumo_rl_yellow(p1: str, p2: str) -> str:
    """sumo-rl's transition state between two greens (TrafficSignal._build_phases)."""
    return "".join("y" if a in "Gg" and b in "rs" else a for a, b in zip(p1, p2))


def run_raw_sumo_rl(net: Path, routes: Path, greens: dict[str, list[str]], actions, seed: int) -> tuple[float, float]:
    """sumo-rl's simulation without sumo-rl: its command line, the source demand, its signal states."""
    import libsumo

    cmd = [find_binary("sumo"), "-n", str(net), "-r", str(routes), "--max-depart-delay", "-1", "--waiting-time-memory"]
    cmd += ["1000", "--time-to-teleport", f"{int(TELEPORT_S)}", "--seed", str(seed), "--no-warnings"]
    libsumo.start(cmd)
    shown = {tl: 0 for tl in greens}
    for tl, states in greens.items():
        libsumo.trafficlight.setRedYellowGreenState(tl, states[0])

    def schedule(a):
        out = [[] for _ in range(STEP_S)]
        for tl, k in a.items():
            if k != shown[tl]:
                out[0].append((tl, sumo_rl_yellow(greens[tl][shown[tl]], greens[tl][k])))
                out[YELLOW_S].append((tl, greens[tl][k]))
                shown[tl] = k
        return out

    return _raw_loop(libsumo, schedule, actions)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--seconds", type=int, default=3600, help="simulated seconds per run [3600]")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    a = p.parse_args()
    files = network_files(nets_dir(), "grid4x4")
    net, routes = files["net"], files["routes"][0]
    with tempfile.TemporaryDirectory(prefix="compare_") as tmp:
        folder = Path(tmp) / "grid4x4"
        import_network(**files, out=folder)
        sc = sioux_marl.load_scenario(folder)
        greens = {s.junction: [ph.state for ph in s.phases] for s in sc.signals}
        probe = sumo_rl_env(net, routes, a.seed, STEP_S)
        theirs = {tl: [ph.state for ph in ts.green_phases] for tl, ts in probe.traffic_signals.items()}
        if theirs != greens:
            raise SystemExit("sumo-rl and the import found different green phases; the timing would differ")
        actions = plan({tl: len(g) for tl, g in greens.items()}, a.seconds // STEP_S)
        times: dict[str, list[float]] = {k: [] for k in ("raw_env", "env", "raw_sumo_rl", "sumo_rl")}
        arrived = {}
        for _ in range(a.repeats):
            for key, run in (
                ("raw_env", lambda: run_raw_env(folder, actions, a.seed)),
                ("env", lambda: run_env(folder, actions, a.seed)),
                ("raw_sumo_rl", lambda: run_raw_sumo_rl(net, routes, greens, actions, a.seed)),
                ("sumo_rl", lambda: run_sumo_rl(net, routes, actions, a.seed)),
            ):
                dt, arrived[key] = run()
                times[key].append(dt)
                print(f"  {key:<12} {dt:6.2f} s  arrived {arrived[key]:.0f}", flush=True)
    best = {k: min(v) for k, v in times.items()}
    overhead = {
        "env": best["env"] / best["raw_env"] - 1,
        "sumo_rl": best["sumo_rl"] / best["raw_sumo_rl"] - 1,
    }
    pairs = [
        (e / r - 1) / (s / q - 1) for e, r, s, q in zip(times["env"], times["raw_env"], times["sumo_rl"], times["raw_sumo_rl"])
    ]
    result = {
        "network": "RESCO grid4x4 (sumo-rl 1.4.5)",
        "command": " ".join(["python -m benchmarks.sumo_rl_compare", shlex.join(sys.argv[1:])]).strip(),
        "control_steps": len(actions),
        "repeats": a.repeats,
        "times_s": times,
        "fastest_s": best,
        "arrived": arrived,
        "env_over_raw": best["env"] / best["raw_env"],
        "sumo_rl_over_raw": best["sumo_rl"] / best["raw_sumo_rl"],
        "overhead": overhead,
        "overhead_ratio": overhead["env"] / overhead["sumo_rl"],
        "median_pair_overhead_ratio": float(np.median(pairs)),
        "raw_env_over_raw_sumo_rl": best["raw_env"] / best["raw_sumo_rl"],
    }
    print(f"grid4x4, {len(actions)} control steps of {STEP_S} s, fastest of {a.repeats} runs each")
    print(f"  this env  / raw libsumo  {result['env_over_raw']:.3f}  (overhead {overhead['env']:+.1%})")
    print(f"  sumo-rl   / raw libsumo  {result['sumo_rl_over_raw']:.3f}  (overhead {overhead['sumo_rl']:+.1%})")
    print(
        f"  overhead ratio           {result['overhead_ratio']:.3f}  (this env's / sumo-rl's; target <= 0.5); "
        f"median of pairs {result['median_pair_overhead_ratio']:.3f}"
    )
    print(f"  raw runs: this env's simulation / sumo-rl's {result['raw_env_over_raw_sumo_rl']:.3f} (demand and options differ)")
    if a.json:
        a.json.write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
