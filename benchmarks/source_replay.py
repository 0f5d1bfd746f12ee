"""An imported network as SUMO runs it: the env replaying the source route files against SUMO alone
on them, on every network sumo-rl 1.4.5 ships and on generated ones; per network a JSON row and
one Markdown table.

    python -m benchmarks.source_replay [--out results/v1/imported/source_replay] [--networks ...] [--no-maa2c]

Per network, in a fresh process: the import (its default, ``demand_model="source"``) over one hour from the source's
start (the sumocfg's begin, else 0), then one episode of that hour, seed ``EVAL_SEED_BASE``, of

* ``sumo``: SUMO alone on the source network and route files, with the env's SUMO options;
* ``env``: the env in routing mode on the network's own programs (``signal_program="network"``),
  ``compliance=0`` (so no vehicle leaves its own route) and random routing actions: arrivals,
  mean time loss and waiting time of arrived trips, and their relative difference to ``sumo``
  (targets: arrivals within 1 %, time loss and waiting time within 2 %);
* ``signal_plan``, where the import gives no routing agent (so no routing mode) but signal agents:
  the env in signal mode, every signal cycling its green phases 30 s each
  (:func:`benchmarks.plans.action_plan`), against raw libsumo on the same files setting the same
  signal states at the same seconds (:func:`benchmarks.env_step.run_raw`): arrivals must be equal;
* the PettingZoo parallel API test (joint mode where it has both kinds of agent), an episode under
  max-pressure (signal mode) and a short MAA2C run (``--maa2c-steps`` control steps of
  ``--maa2c-horizon`` s episodes, joint mode), to show each runs.

A network the importer refuses is a row with the reason.
"""

from __future__ import annotations

import argparse
import json
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from pettingzoo.test import parallel_api_test

import sioux_marl
from benchmarks.env_step import run_raw
from benchmarks.generated_nets import NAMES as GENERATED
from benchmarks.generated_nets import generate
from benchmarks.imported_networks import maa2c_run, source_run
from benchmarks.plans import action_plan
from benchmarks.sumo_rl_nets import ALL_NETWORKS, nets_dir, network_files
from sioux_marl.benchmark import EVAL_SEED_BASE, RandomPolicy, play_episode
from sioux_marl.benchmark.baselines import MaxPressurePolicy
from sioux_marl.errors import ConfigError, ScenarioError
from sioux_marl.scenario.importer import import_network
from sioux_marl.scenario.sumocfg import read_sumocfg

HOUR_S = 3600
TARGETS = {"arrived": 0.01, "average_delay_s": 0.02, "average_waiting_s": 0.02}


def _files(name: str, nets: Path | None, gen: Path) -> dict:
    return generate(name, gen) if name in GENERATED else network_files(nets, name)


def _rel(env: float, sumo: float) -> float:
    return (env - sumo) / sumo if sumo else float(env != sumo)


def check(name: str, files: dict, work: Path, seed: int, maa2c: tuple[int, int] | None) -> dict:
    begin = (read_sumocfg(files["sumocfg"]).begin or 0.0) if files["sumocfg"] else 0.0
    folder = work / name
    try:
        report = import_network(**files, out=folder, begin=begin, end=begin + HOUR_S)
    except (ScenarioError, ConfigError) as exc:
        return {"network": name, "import": f"refused: {exc}"}
    row = {"network": name, "signals": report["agents"]["signal"], "route_agents": report["agents"]["route"]}
    row["vehicles_in_window"] = report["demand"]["vehicles_imported"]
    horizon = sioux_marl.load_scenario(folder).horizon_s
    # The compared runs are each the first SUMO of its process (libsumo's first start here, TraCI's
    # own sumo): on cologne1 a libsumo started again in one process drifted from the first run in
    # about one start of three, with the same command (docs/scenarios.md).
    row["sumo"] = source_run(report, horizon, seed, backend="traci")
    if row["route_agents"]:
        env = sioux_marl.parallel_env(folder, mode="routing", signal_program="network", compliance=0.0)
        t0 = time.perf_counter()
        m = play_episode(RandomPolicy(), env, seed)
        wall = time.perf_counter() - t0
        env.close()
        keys = ("departed", "arrived", "average_delay_s", "average_waiting_s", "teleports")
        row["env"] = {**{k: m[k] for k in keys}, "steps_per_s": env.config.num_steps / wall}
        row["difference"] = {k: _rel(row["env"][k], row["sumo"][k]) for k in TARGETS}
        row["within_targets"] = all(abs(row["difference"][k]) <= tol for k, tol in TARGETS.items())
    elif row["signals"]:
        row["env"] = "no routing agent (no OD with a second route): no routing mode; see signal_plan"
        env = sioux_marl.parallel_env(folder, mode="signal", backend="traci")
        plan = action_plan(env, env.config.num_steps)
        arrived = play_plan(env, plan, seed)
        row["signal_plan"] = {"env_arrived": arrived, "raw_arrived": run_raw(str(folder), plan, seed, mode="signal")[1]}
    else:
        row["env"] = "no agent: no traffic light to control and no OD with a second route"
        return row
    modes = [m for m, n in (("joint", row["signals"] and row["route_agents"]), ("signal", row["signals"])) if n]
    modes = modes or ["routing"]
    api_env = sioux_marl.parallel_env(folder, mode=modes[0], horizon_s=min(horizon, 600))
    parallel_api_test(api_env, num_cycles=60)
    api_env.close()
    row["api_test"] = f"passed ({modes[0]} mode)"
    if row["signals"]:
        env = sioux_marl.parallel_env(folder, mode="signal")
        m = play_episode(MaxPressurePolicy(), env, seed)
        env.close()
        row["max_pressure"] = {k: m[k] for k in ("arrived", "average_delay_s", "teleports")}
    if maa2c and row["signals"] and row["route_agents"]:
        row["maa2c"] = maa2c_run(folder, maa2c[0], maa2c[1], work / f"{name}_maa2c")
    return row


def play_plan(env, plan, seed: int) -> float:
    env.reset(seed=seed)
    for actions in plan:
        env.step(actions)
    arrived = env.episode_metrics()["arrived"]
    env.close()
    return arrived


def _cell(row: dict, key: str) -> str:
    return f"{row['sumo'][key]:.1f} / {row['env'][key]:.1f} ({100 * row['difference'][key]:+.2f} %)"


def markdown(rows: list[dict], command: str) -> str:
    lines = [
        "# Imported networks replayed: the env against SUMO alone on the source files",
        "",
        f"One hour from the source's start, seed {EVAL_SEED_BASE}; env: routing mode, the network's own programs, "
        "compliance 0; each network in a fresh process.",
        "Cells: SUMO / env (difference). Targets: arrivals within 1 %, time loss and waiting time within 2 %.",
        "",
        "| network | signals | routing agents | arrived | time loss (s) | waiting (s) | within | API test "
        "| max-pressure arrived | MAA2C |",
        "|---|---:|---:|---|---|---|---|---|---:|---|",
    ]
    for r in rows:
        if "import" in r:
            lines.append(f"| {r['network']} | – | – | {r['import']} | | | | | | |")
            continue
        if isinstance(r["env"], dict):
            cells = " | ".join(_cell(r, k) for k in TARGETS) + f" | {'yes' if r['within_targets'] else 'no'}"
        elif "signal_plan" in r:
            sp = r["signal_plan"]
            same = "yes" if sp["env_arrived"] == sp["raw_arrived"] else "no"
            cells = f"no routing agent; signal plan: raw {sp['raw_arrived']:.0f} / env {sp['env_arrived']:.0f} | | | {same}"
        else:
            lines.append(f"| {r['network']} | 0 | 0 | {r['env']} | | | | | | |")
            continue
        mp = f"{r['max_pressure']['arrived']:.0f}" if "max_pressure" in r else "–"
        maa2c = f"{r['maa2c']['episodes']} episodes, {r['maa2c']['control_steps']} steps" if "maa2c" in r else "–"
        lines.append(f"| {r['network']} | {r['signals']} | {r['route_agents']} | {cells} | {r['api_test']} | {mp} | {maa2c} |")
    return "\n".join([*lines, "", f"Command: `{command}`", ""])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", type=Path, default=Path("results/v1/imported/source_replay"))
    p.add_argument("--networks", nargs="+", choices=[*ALL_NETWORKS, *GENERATED], default=[*ALL_NETWORKS, *GENERATED])
    p.add_argument("--maa2c-steps", type=int, default=240)
    p.add_argument("--maa2c-horizon", type=int, default=600)
    p.add_argument("--no-maa2c", action="store_true")
    p.add_argument("--one", metavar="DIR", help=argparse.SUPPRESS)  # check the one network named, in DIR, print its row
    a = p.parse_args()
    maa2c = None if a.no_maa2c else (a.maa2c_steps, a.maa2c_horizon)
    if a.one:
        (name,) = a.networks
        nets = nets_dir() if name in ALL_NETWORKS else None
        print(json.dumps(check(name, _files(name, nets, Path(a.one) / "generated"), Path(a.one), EVAL_SEED_BASE, maa2c)))
        return
    command = " ".join(["python -m benchmarks.source_replay", shlex.join(sys.argv[1:])]).strip()
    rows = []
    with tempfile.TemporaryDirectory(prefix="replay_") as tmp:
        for name in a.networks:
            cmd = [sys.executable, "-m", "benchmarks.source_replay", "--networks", name, "--one", tmp]
            cmd += ["--maa2c-steps", str(a.maa2c_steps), "--maa2c-horizon", str(a.maa2c_horizon)] + (["--no-maa2c"] * a.no_maa2c)
            done = subprocess.run(cmd, capture_output=True, text=True)
            if done.returncode:
                raise SystemExit(f"{name}: the check failed (status {done.returncode}):\n{done.stderr[-3000:]}")
            rows.append(json.loads(done.stdout.strip().splitlines()[-1]))
            print(json.dumps(rows[-1]), flush=True)
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.with_suffix(".json").write_text(json.dumps({"command": command, "seed": EVAL_SEED_BASE, "rows": rows}, indent=2) + "\n")
    a.out.with_suffix(".md").write_text(markdown(rows, command))
    print(markdown(rows, command))


if __name__ == "__main__":
    main()
