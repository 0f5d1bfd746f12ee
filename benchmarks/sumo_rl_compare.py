"""Side by side with sumo-rl on RESCO networks: one signal timing through this env, through
sumo-rl's ``SumoEnvironment`` (libsumo) and through raw libsumo, printed as ratios.

    python -m benchmarks.sumo_rl_compare [--networks grid4x4 arterial4x4 cologne8 ingolstadt7] [--repeats 3]
        [--kinds raw_env env env_per_second raw_sumo_rl sumo_rl] [--instructions]
        [--json results/v1/imported/sumo_rl_compare.json]

The timing: every signal shows its green phases in program order, 30 s each, with a 3 s
transition (sumo-rl's ``yellow_time``), control steps of 5 s, one hour from the source's start.
Both envs must find the same green phases in the network's programs (checked; a network where
they do not is skipped, saying so). Both run the *same* demand: the source route file, which this
env replays (the import's default, ``demand_model="source"``) and sumo-rl reads. Each env is
measured against raw libsumo driving the same simulation with no observations or rewards: SUMO
started with that env's own command line and demand, the same signal states set at the same
seconds, then ``simulationStep``; arrivals must match, so the traffic is the same. This env runs
in signal mode (no route agents, as sumo-rl has none); sumo-rl with its defaults (observation,
``diff-waiting-time`` reward, system and per-agent infos) and this env's teleport time.
Reported: each env's overhead over its raw run, (env - raw) / raw, and their ratio (target: this
env's at most half of sumo-rl's). This env runs as imported (its halting counts summed by SUMO,
``halting_counts="lane_data"``) and, as ``env_per_second``, reading every approach lane each second;
its raw run has no laneData, so that SUMO's work for the sums counts as the env's. Only the
control steps are timed, not SUMO's start, in CPU seconds of this process (every run drives
libsumo in-process, so SUMO's work counts and time spent waiting for a core does not; a busy
machine still slows the work itself through shared cores and caches), or with ``--instructions``
counted by callgrind. Runs alternate, ``--repeats`` times; the fastest of each kind and the median of
back-to-back pairs are given.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import sioux_marl
from benchmarks.env_step import run_raw
from benchmarks.sumo_rl_nets import ALL_NETWORKS, nets_dir, network_files
from sioux_marl.envs.config import EnvConfig
from sioux_marl.scenario.importer import import_network
from sioux_marl.scenario.sumocfg import read_sumocfg
from sioux_marl.sumo_bin import find_binary, sumo_home

HOLD_STEPS, STEP_S, YELLOW_S = 6, 5, 3
TELEPORT_S = EnvConfig().time_to_teleport_s
# CPU seconds of this process: both envs and both raw runs drive libsumo in-process, so this counts
# all their work and none of what else the machine runs (wall time would count that too).
TIMER = time.process_time
DEFAULT_NETWORKS = ("grid4x4", "arterial4x4", "cologne8", "ingolstadt7")
RAW_OF = {"env": "raw_env", "env_per_second": "raw_env", "sumo_rl": "raw_sumo_rl"}  # each env's raw run
LABELS = {"env": "this env", "env_per_second": "this env, per second", "sumo_rl": "sumo-rl"}


def plan(n_phases: dict[str, int], steps: int) -> list[dict[str, int]]:
    return [{tl: (t // HOLD_STEPS) % n for tl, n in n_phases.items()} for t in range(steps)]


def run_env(folder: Path, actions, seed: int, halting_counts: str | None = None) -> tuple[float, float]:
    env = sioux_marl.parallel_env(
        folder, mode="signal", transition_s=YELLOW_S, control_step_s=STEP_S, halting_counts=halting_counts
    )
    env.reset(seed=seed)
    ids = {s.junction: s.agent_id for s in env.scenario.signals}
    t0 = TIMER()
    for a in actions:
        env.step({ids[tl]: k for tl, k in a.items()})
    dt = TIMER() - t0
    arrived = env.episode_metrics()["arrived"]
    env.close()
    return dt, arrived


def run_raw_env(folder: Path, actions, seed: int) -> tuple[float, float]:
    """The env's simulation without the env: its command line, its demand, its phase machine."""
    ids = {s.junction: s.agent_id for s in sioux_marl.load_scenario(folder).signals}
    steps = [{ids[tl]: k for tl, k in a.items()} for a in actions]
    return run_raw(str(folder), steps, seed, mode="signal", transition_s=YELLOW_S, timer=TIMER)


def _raw_loop(libsumo, schedule_of, actions) -> tuple[float, float]:
    arrived = 0
    t0 = TIMER()
    for a in actions:
        for second in schedule_of(a):
            for j, state in second:
                libsumo.trafficlight.setRedYellowGreenState(j, state)
            libsumo.simulationStep()
            arrived += libsumo.simulation.getArrivedNumber()
    dt = TIMER() - t0
    libsumo.close()
    return dt, arrived


def _sumo_rl():
    os.environ.setdefault("SUMO_HOME", str(sumo_home()))  # sumo-rl refuses to import without it
    os.environ["LIBSUMO_AS_TRACI"] = "1"
    from sumo_rl import SumoEnvironment

    return SumoEnvironment


def sumo_rl_env(net: Path, routes: Path, seed: int, seconds: int, begin: float = 0.0):
    return _sumo_rl()(
        net_file=str(net),
        route_file=str(routes),
        begin_time=int(begin),
        num_seconds=seconds,
        delta_time=STEP_S,
        yellow_time=YELLOW_S,
        min_green=STEP_S,
        time_to_teleport=int(TELEPORT_S),
        sumo_seed=seed,
        sumo_warnings=False,
    )


def run_sumo_rl(net: Path, routes: Path, actions, seed: int, begin: float) -> tuple[float, float]:
    env = sumo_rl_env(net, routes, seed, len(actions) * STEP_S, begin)
    env.reset()
    arrived, step = [0], env._sumo_step

    def counted_step():  # arrivals per second, the one call the raw loops make too
        step()
        arrived[0] += env.sumo.simulation.getArrivedNumber()

    env._sumo_step = counted_step
    t0 = TIMER()
    for a in actions:
        env.step(a)
    dt = TIMER() - t0
    env.close()
    return dt, float(arrived[0])


def sumo_rl_yellow(p1: str, p2: str) -> str:
    """sumo-rl's transition state between two greens (TrafficSignal._build_phases)."""
    return "".join("y" if a in "Gg" and b in "rs" else a for a, b in zip(p1, p2))


def run_raw_sumo_rl(
    net: Path, routes: Path, greens: dict[str, list[str]], actions, seed: int, begin: float
) -> tuple[float, float]:
    """sumo-rl's simulation without sumo-rl: its command line, the source demand, its signal states."""
    import libsumo

    cmd = [find_binary("sumo"), "-n", str(net), "-r", str(routes), "-b", f"{int(begin)}", "--max-depart-delay", "-1"]
    cmd += ["--waiting-time-memory", "1000", "--time-to-teleport", f"{int(TELEPORT_S)}", "--seed", str(seed), "--no-warnings"]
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


KINDS = ("raw_env", "env", "env_per_second", "raw_sumo_rl", "sumo_rl")


def _sources(files: dict) -> tuple[Path, Path, float]:
    """The source network, route file and first second (the sumocfg's begin, else 0)."""
    cfg = read_sumocfg(files["sumocfg"]) if files["sumocfg"] else None
    net, routes = (cfg.net, cfg.routes[0]) if cfg else (files["net"], files["routes"][0])
    return net, routes, (cfg.begin or 0.0) if cfg else 0.0


def _plan_of(folder: Path, seconds: int):
    sc = sioux_marl.load_scenario(folder)
    greens = {s.junction: [ph.state for ph in s.phases] for s in sc.signals}
    return greens, plan({tl: len(g) for tl, g in greens.items()}, seconds // STEP_S)


def run_kind(kind: str, files: dict, folder: Path, actions, greens, seed: int) -> tuple[float, float]:
    net, routes, begin = _sources(files)
    if kind == "raw_env":
        return run_raw_env(folder, actions, seed)
    if kind == "env":
        return run_env(folder, actions, seed)
    if kind == "env_per_second":
        return run_env(folder, actions, seed, "per_second")
    if kind == "raw_sumo_rl":
        return run_raw_sumo_rl(net, routes, greens, actions, seed, begin)
    return run_sumo_rl(net, routes, actions, seed, begin)


def prepare(name: str, files: dict, seconds: int, seed: int, work: Path) -> tuple[Path | None, str | None]:
    """Import the network into ``work``; the folder, or why the comparison cannot run on it."""
    net, routes, begin = _sources(files)
    folder = work / name
    import_network(**files, out=folder, begin=begin, end=begin + seconds)
    greens, _ = _plan_of(folder, seconds)
    probe = sumo_rl_env(net, routes, seed, STEP_S, begin)
    theirs = {tl: [ph.state for ph in ts.green_phases] for tl, ts in probe.traffic_signals.items()}
    probe.close()
    if theirs != greens:
        return None, "sumo-rl and the import found different green phases: the timing would differ"
    return folder, None


def _valgrind(kind: str, name: str, folder: Path, seconds: int, seed: int, steps: int) -> tuple[int, float]:
    """Instructions of one process that runs ``steps`` control steps of ``kind``, and its arrivals."""
    cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", sys.executable, "-m", "benchmarks.sumo_rl_compare"]
    cmd += ["--count-one", kind, "--networks", name, "--folder", str(folder), "--seconds", str(seconds)]
    cmd += ["--seed", str(seed), "--steps", str(steps)]
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=Path(__file__).resolve().parents[1])
    found = re.search(r"Collected : (\d+)", done.stderr)
    if done.returncode or not found:
        raise SystemExit(f"callgrind on {kind} ({name}) failed (status {done.returncode}):\n{done.stderr[-2000:]}")
    return int(found.group(1)), json.loads(done.stdout.strip().splitlines()[-1])["arrived"]


def count(name: str, files: dict, seconds: int, seed: int, work: Path, kinds=KINDS) -> dict:
    """One network, in instructions: each kind's steps (a run with them less one without)."""
    folder, skipped = prepare(name, files, seconds, seed, work)
    if skipped:
        return {"network": name, "skipped": skipped}
    steps = seconds // STEP_S
    instructions, arrived = {}, {}
    for kind in kinds:
        with_steps, arrived[kind] = _valgrind(kind, name, folder, seconds, seed, steps)
        instructions[kind] = with_steps - _valgrind(kind, name, folder, seconds, seed, 0)[0]
        print(f"  {name:<12} {kind:<12} {instructions[kind] / 1e9:7.3f} G instructions  arrived {arrived[kind]:.0f}", flush=True)
    return {"network": name, "control_steps": steps, "instructions": instructions, "arrived": arrived, **_ratios(instructions)}


def _ratios(cost: dict) -> dict:
    """Each env's cost over its raw run, their overheads and the overheads' ratio, from one cost per
    kind (of the kinds measured)."""
    over = {env: cost[env] / cost[raw] for env, raw in RAW_OF.items() if env in cost and raw in cost}
    out: dict = {f"{env}_over_raw": r for env, r in over.items()}
    out["overhead"] = {env: r - 1 for env, r in over.items()}
    if "env" in over and "sumo_rl" in over:
        out["overhead_ratio"] = out["overhead"]["env"] / out["overhead"]["sumo_rl"]
    if "raw_env" in cost and "raw_sumo_rl" in cost:
        out["raw_env_over_raw_sumo_rl"] = cost["raw_env"] / cost["raw_sumo_rl"]
    return out


def compare(name: str, files: dict, seconds: int, repeats: int, seed: int, work: Path, kinds=KINDS) -> dict:
    """One network: the four runs alternated ``repeats`` times, and the overheads."""
    folder, skipped = prepare(name, files, seconds, seed, work)
    if skipped:
        return {"network": name, "skipped": skipped}
    greens, actions = _plan_of(folder, seconds)
    times: dict[str, list[float]] = {k: [] for k in kinds}
    arrived = {}
    for _ in range(repeats):
        for key in kinds:
            dt, arrived[key] = run_kind(key, files, folder, actions, greens, seed)
            times[key].append(dt)
            print(f"  {name:<12} {key:<12} {dt:6.2f} s  arrived {arrived[key]:.0f}", flush=True)
    best = {k: min(v) for k, v in times.items()}
    pairs = {}
    if {"env", "raw_env", "sumo_rl", "raw_sumo_rl"} <= set(kinds):
        runs = zip(*(times[k] for k in ("env", "raw_env", "sumo_rl", "raw_sumo_rl")))
        ratios = [(e / r - 1) / (s / q - 1) for e, r, s, q in runs]
        pairs = {"median_pair_overhead_ratio": float(np.median(ratios))}
    return {
        "network": name,
        "signals": len(greens),
        "control_steps": len(actions),
        "cpu_s": times,
        "fastest_cpu_s": best,
        "arrived": arrived,
        **_ratios(best),
        **pairs,
    }


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--networks", nargs="+", default=list(DEFAULT_NETWORKS), choices=list(ALL_NETWORKS))
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--seconds", type=int, default=3600, help="simulated seconds per run [3600]")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    p.add_argument(
        "--instructions",
        action="store_true",
        help="count instructions with valgrind's callgrind instead of timing (one run of each; the same count however "
        "loaded the machine, about ten times slower)",
    )
    p.add_argument("--kinds", nargs="+", default=list(KINDS), choices=KINDS, help="the runs to make [all]")
    p.add_argument("--count-one", choices=KINDS, help=argparse.SUPPRESS)  # one run, in its own process, under callgrind
    p.add_argument("--folder", type=Path, help=argparse.SUPPRESS)
    p.add_argument("--steps", type=int, help=argparse.SUPPRESS)
    a = p.parse_args()
    nets = nets_dir()
    if a.count_one:
        files = network_files(nets, a.networks[0])
        greens, actions = _plan_of(a.folder, a.seconds)
        print(json.dumps({"arrived": run_kind(a.count_one, files, a.folder, actions[: a.steps], greens, a.seed)[1]}))
        return
    unit = "instructions" if a.instructions else f"fastest of {a.repeats} runs each (CPU seconds)"
    results = []
    with tempfile.TemporaryDirectory(prefix="compare_") as tmp:
        for name in a.networks:
            files = network_files(nets, name)
            if a.instructions:
                r = count(name, files, a.seconds, a.seed, Path(tmp), a.kinds)
            else:
                r = compare(name, files, a.seconds, a.repeats, a.seed, Path(tmp), a.kinds)
            results.append(r)
            if "skipped" in r:
                print(f"{name}: skipped, {r['skipped']}")
                continue
            print(f"{name}, {r['control_steps']} control steps of {STEP_S} s, {unit}")
            for env, label in LABELS.items():
                if env in r["overhead"]:
                    print(f"  {label:<23}/ raw libsumo  {r[f'{env}_over_raw']:.3f}  (overhead {r['overhead'][env]:+.1%})")
            if "overhead_ratio" in r:
                pairs = f"; median of pairs {r['median_pair_overhead_ratio']:.3f}" if "median_pair_overhead_ratio" in r else ""
                print(f"  overhead ratio           {r['overhead_ratio']:.3f}  (this env's / sumo-rl's; target <= 0.5){pairs}")
            if "raw_env_over_raw_sumo_rl" in r:
                print(f"  raw runs: this env's simulation / sumo-rl's {r['raw_env_over_raw_sumo_rl']:.3f}")
            print(f"  arrivals {r['arrived']}")
    if a.json:
        command = " ".join(["python -m benchmarks.sumo_rl_compare", shlex.join(sys.argv[1:])]).strip()
        measure = "instructions (callgrind)" if a.instructions else "CPU seconds"
        out = {"command": command, "sumo_rl": "1.4.5", "measure": measure, "repeats": a.repeats, "seed": a.seed}
        out["networks"] = results
        a.json.write_text(json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()
