"""Figures of the imported networks (RESCO grid4x4 and cologne8, Nguyen, from sumo-rl 1.4.5):
arrivals, delay and env steps/s of full episodes, per network a JSON and a Markdown table.

    python -m benchmarks.imported_networks [--out results/v1/imported] [--networks grid4x4 cologne8 nguyen]

Per network: the import (its report and content hash), then one episode of 3600 s each (seed
``EVAL_SEED_BASE``, a held-out seed) of

* ``source (SUMO)``: SUMO on the *source* files (their demand, the network's own programs), with
  the env's SUMO options; the env replays the same files (the import's default demand), so with
  the network's programs it gives these figures exactly (:mod:`benchmarks.source_replay`);
* ``fixed_time``: the imported fixed-time plan run by SUMO, everyone on the pre-defined route;
* ``random``: random actions for every agent (joint mode);
* ``max_pressure``: max-pressure for the signal agents (signal mode);
* ``maa2c``: MAA2C trained for ``--maa2c-steps`` control steps on ``--maa2c-horizon`` s episodes
  (joint mode, default nets, one torch thread); its last training episode, so its figures are of a
  shorter episode and not comparable with the others': they show it runs.

Steps/s are control steps (5 s) per wall second, the policy included; for the SUMO run, simulated
seconds / 5 per wall second. The machine's load shows in them.
"""

from __future__ import annotations

import argparse
import csv
import json
import shlex
import sys
import tempfile
import time
from pathlib import Path

import sioux_marl
from benchmarks.sumo_rl_nets import NETWORKS, nets_dir, network_files
from sioux_marl.agents.maa2c import Args, train
from sioux_marl.benchmark import EVAL_SEED_BASE, RandomPolicy, play_episode
from sioux_marl.benchmark.baselines import MaxPressurePolicy, PredefinedRoutePolicy
from sioux_marl.envs.config import EnvConfig
from sioux_marl.scenario.importer import import_network
from sioux_marl.sim import Simulation

POLICIES = {
    "fixed_time": ("routing", {"signal_program": "fixed"}, PredefinedRoutePolicy),
    "random": ("joint", {}, RandomPolicy),
    "max_pressure": ("signal", {}, MaxPressurePolicy),
}


def source_run(report: dict, horizon_s: int, seed: int, backend: str = "libsumo") -> dict:
    """SUMO alone on the source network and route files over the imported window."""
    begin = report["window"]["begin_s"]
    options = ("--begin", f"{begin:g}", "--end", f"{begin + horizon_s:g}")
    sim = Simulation(backend)
    sim.start(
        report["sources"]["network"],
        ",".join(report["sources"]["routes"]),
        seed=seed,
        time_to_teleport=EnvConfig().time_to_teleport_s,
        options=options,
    )
    t0 = time.perf_counter()
    stretch = sim.advance([()] * horizon_s, [])
    wall = time.perf_counter() - t0
    trips = sim.trip_stats()
    sim.close()
    return {
        "departed": stretch.departed,
        "arrived": trips.count,
        "average_delay_s": trips.time_loss_mean,
        "average_waiting_s": trips.waiting_time_mean,
        "teleports": stretch.teleports,
        "steps_per_s": horizon_s / 5 / wall,
    }


def env_run(folder: Path, policy_name: str, seed: int) -> dict:
    mode, config, factory = POLICIES[policy_name]
    env = sioux_marl.parallel_env(folder, mode=mode, **config)
    t0 = time.perf_counter()
    m = play_episode(factory(), env, seed)
    wall = time.perf_counter() - t0
    env.close()
    keys = ("scheduled", "departed", "arrived", "average_delay_s", "average_delay_all_s", "average_waiting_s", "teleports")
    return {**{k: m[k] for k in keys}, "steps_per_s": env.config.num_steps / wall}


def maa2c_run(folder: Path, steps: int, horizon_s: int, run_dir: Path) -> dict:
    args = Args(
        scenario=str(folder),
        mode="joint",
        horizon_s=horizon_s,
        total_steps=steps,
        torch_threads=1,
        progress=False,
        tensorboard=False,
        checkpoint_every=1000,
        out=str(run_dir),
    )
    t0 = time.perf_counter()
    run = train(args)
    wall = time.perf_counter() - t0
    rows = list(csv.DictReader((run / "progress.csv").open()))
    last = rows[-1]
    keys = ("departed", "arrived", "average_delay_s", "teleports")
    return {
        **{k: float(last[k]) for k in keys},
        "episodes": len(rows),
        "control_steps": int(last["global_step"]),
        "horizon_s": horizon_s,
        "steps_per_s": int(last["global_step"]) / wall,
    }


def markdown(name: str, r: dict) -> str:
    rows = [
        "| run | mode | arrived | average delay (s) | delay, all due trips (s) | teleports | steps/s |",
        "|---|---|---:|---:|---:|---:|---:|",
    ]
    for run, m in r["runs"].items():
        mode = "network's programs" if run.startswith("source") else "joint, training" if run == "maa2c" else POLICIES[run][0]
        all_due = f"{m['average_delay_all_s']:.1f}" if "average_delay_all_s" in m else "–"
        rows.append(
            f"| {run} | {mode} | {m['arrived']:.0f} | {m['average_delay_s']:.1f} | {all_due} | {m['teleports']:.0f} | "
            f"{m['steps_per_s']:.1f} |"
        )
    imp = r["import"]
    m = r["runs"].get("maa2c")
    return "\n".join(
        [
            f"# {name}",
            "",
            f"Imported: {imp['signals']} signal agents, {imp['route_agents']} route agents, {imp['ods']} ODs, "
            f"{imp['vehicles']:g} vehicles in the window [{imp['begin_s']:g}, {imp['end_s']:g}) s of the source "
            f"(scenario hash `{r['scenario_hash'][:12]}`).",
            "",
            f"One episode of {r['horizon_s']} s each, seed {r['seed']}"
            + (
                f"; maa2c: the last of {m['episodes']} training episodes of {m['horizon_s']} s ({m['control_steps']} steps)."
                if m
                else "."
            ),
            "",
            *rows,
            "",
            f"Command: `{r['command']}`",
            "",
        ]
    )


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", type=Path, default=Path("results/v1/imported"))
    p.add_argument("--networks", nargs="+", choices=list(NETWORKS), default=list(NETWORKS))
    p.add_argument("--maa2c-steps", type=int, default=240)
    p.add_argument("--maa2c-horizon", type=int, default=600)
    a = p.parse_args()
    command = " ".join(["python -m benchmarks.imported_networks", shlex.join(sys.argv[1:])]).strip()
    nets = nets_dir()
    a.out.mkdir(parents=True, exist_ok=True)
    seed = EVAL_SEED_BASE
    with tempfile.TemporaryDirectory(prefix="imported_") as tmp:
        for name in a.networks:
            folder = Path(tmp) / name
            report = import_network(**network_files(nets, name), out=folder)
            scenario = sioux_marl.load_scenario(folder)
            horizon_s = scenario.horizon_s  # the env's episode: the scenario's horizon
            runs = {"source (SUMO)": source_run(report, horizon_s, seed)}
            for policy_name in POLICIES:
                runs[policy_name] = env_run(folder, policy_name, seed)
                print(name, policy_name, runs[policy_name], flush=True)
            if a.maa2c_steps > 0:
                runs["maa2c"] = maa2c_run(folder, a.maa2c_steps, a.maa2c_horizon, Path(tmp) / f"{name}_maa2c")
            result = {
                "network": name,
                "command": command,
                "sumo_rl": "1.4.5",
                "horizon_s": horizon_s,
                "seed": seed,
                "scenario_hash": scenario.content_hash,
                "import": {
                    "signals": report["agents"]["signal"],
                    "route_agents": report["agents"]["route"],
                    "ods": report["demand"]["ods"],
                    "vehicles": report["demand"]["vehicles_imported"],
                    "begin_s": report["window"]["begin_s"],
                    "end_s": report["window"]["end_s"],
                },
                "runs": runs,
            }
            (a.out / f"{name}.json").write_text(json.dumps(result, indent=2) + "\n")
            (a.out / f"{name}.md").write_text(markdown(name, result))
            print(markdown(name, result), flush=True)


if __name__ == "__main__":
    main()
