"""Training runs side by side: the same ``sioux-marl train`` command alone, then ``--runs`` copies at
once, and the wall time of each episode together against alone.

    python -m benchmarks.side_by_side [--episodes 3] [--runs 2] [--torch-threads 1 0] [--scenario sioux_falls]

For each ``--torch-threads`` value, one run (seed 0) trains ``--episodes`` episodes of ``--mode``
control with one env, alone; then ``--runs`` runs (seeds 0, 1, ...) train the same at once, as a
user trains seeds in parallel. Each run's ``progress.csv`` gives its episodes' wall seconds (the
differences of ``wall_s``). Printed and written (``--json``): per episode, the seconds alone, each
parallel run's seconds, and their ratio to alone; the target on a machine with as many cores as
runs is a ratio of at most 1.1. The first episodes of a fresh policy jam the network, so they are
the slowest: the figure of a whole run's start. Seeds differ between the parallel runs, so their
traffic differs a little; seed 0 together against seed 0 alone is the like-for-like pair.

With ``--raw-sumo`` (the default) the same is measured with no learner at all: raw libsumo replays
one episode's actions (:func:`benchmarks.plans.action_plan`, through
:func:`benchmarks.env_step.run_raw`), seed ``e`` for episode ``e``, in one process alone and then in
``--runs`` processes at once, every copy the same traffic, each episode started together. That ratio
is the machine's own cost of running two simulations at once (shared cache, memory bandwidth, the
host's load on a virtual machine), the floor under the training ratio that no thread setting can
lower.
"""

from __future__ import annotations

import argparse
import csv
import json
import multiprocessing
import shlex
import subprocess
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from benchmarks.plans import action_plan
from sioux_marl.envs.config import MODES, EnvConfig


def _episode_steps(args: argparse.Namespace) -> int:
    return EnvConfig(mode=args.mode, horizon_s=args.horizon_s).num_steps


def _train(out: Path, seed: int, args: argparse.Namespace, threads: int) -> subprocess.Popen:
    steps = args.episodes * _episode_steps(args)
    cmd = [sys.executable, "-m", "sioux_marl.cli", "train", "--scenario", args.scenario, "--mode", args.mode]
    cmd += ["--seed", str(seed), "--total-steps", str(steps), "--n-envs", "1", "--torch-threads", str(threads)]
    cmd += ["--horizon-s", str(args.horizon_s), "--no-progress", "--no-tensorboard", "--out", str(out)]
    return subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def _episode_seconds(run: Path) -> list[float]:
    with (run / "progress.csv").open() as fh:
        walls = [float(r["wall_s"]) for r in csv.DictReader(fh)]
    return [b - a for a, b in zip([0.0, *walls], walls)]


def _against_alone(base: list[float], each: list[list[float]]) -> dict:
    return {"alone_s": base, "together_s": each, "ratio": [[t / a for t, a in zip(run, base)] for run in each]}


def _wait(procs: list[subprocess.Popen]) -> None:
    for p in procs:
        _, err = p.communicate()
        if p.returncode:
            raise SystemExit(f"a training run failed (status {p.returncode}):\n{err}")


def measure(args: argparse.Namespace, threads: int, root: Path) -> dict:
    alone = root / f"t{threads}_alone"
    _wait([_train(alone, 0, args, threads)])
    together = [root / f"t{threads}_together_s{s}" for s in range(args.runs)]
    _wait([_train(run, s, args, threads) for s, run in enumerate(together)])
    base = _episode_seconds(alone)
    each = [_episode_seconds(run) for run in together]
    return {"torch_threads": threads, **_against_alone(base, each)}


_barrier = None  # each raw-SUMO worker's, set by its pool's initializer


def _keep_barrier(barrier) -> None:
    global _barrier
    _barrier = barrier


def _raw_episodes(scenario: str, mode: str, steps: int, episodes: int) -> list[float]:
    import sioux_marl
    from benchmarks.env_step import run_raw

    env = sioux_marl.parallel_env(scenario, mode)
    plan = action_plan(env, steps)
    env.close()
    return [run_raw(scenario, plan, seed=e, mode=mode, before_steps=_barrier.wait)[0] for e in range(episodes)]


def _raw_at_once(args: argparse.Namespace, n: int) -> list[list[float]]:
    ctx = multiprocessing.get_context("spawn")  # libsumo: one simulation per process, none inherited
    barrier = ctx.Barrier(n)
    job = (args.scenario, args.mode, _episode_steps(args), args.episodes)
    with ProcessPoolExecutor(n, mp_context=ctx, initializer=_keep_barrier, initargs=(barrier,)) as pool:
        return list(pool.map(_raw_episodes, *([j] * n for j in job)))


def measure_raw(args: argparse.Namespace) -> dict:
    (base,) = _raw_at_once(args, 1)
    each = _raw_at_once(args, args.runs)
    return _against_alone(base, each)


def _print(title: str, r: dict) -> None:
    print(title)
    for e, alone in enumerate(r["alone_s"]):
        together = ", ".join(f"{run[e]:.1f}" for run in r["together_s"])
        ratios = ", ".join(f"{ratio[e]:.2f}" for ratio in r["ratio"])
        print(f"  episode {e}: alone {alone:.1f}; together {together}; ratio {ratios}")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="sioux_falls")
    p.add_argument("--mode", choices=MODES, default="joint")
    p.add_argument("--episodes", type=int, default=3, help="episodes per run [3]")
    p.add_argument("--horizon-s", type=int, default=3600, help="episode length [3600]")
    p.add_argument("--runs", type=int, default=2, help="runs at once [2]")
    p.add_argument("--torch-threads", type=int, nargs="+", default=[1], help="each value is measured [1]; 0: every core")
    p.add_argument(
        "--raw-sumo", action=argparse.BooleanOptionalAction, default=True,
        help="also measure raw libsumo with no learner, the machine's floor [on]",
    )  # fmt: skip
    p.add_argument("--json", type=Path, help="write the figures here")
    args = p.parse_args()
    command = shlex.join(["python", "-m", "benchmarks.side_by_side", *sys.argv[1:]])
    report = {"command": command, "scenario": args.scenario, "mode": args.mode, "runs": args.runs, "results": []}
    with tempfile.TemporaryDirectory(prefix="side_by_side_") as tmp:
        for threads in args.torch_threads:
            r = measure(args, threads, Path(tmp))
            report["results"].append(r)
            _print(f"torch_threads={threads}: {args.runs} runs at once against one alone, seconds per episode", r)
    if args.raw_sumo:
        report["raw_sumo"] = measure_raw(args)
        _print(f"raw libsumo, no learner: {args.runs} at once against one alone, seconds per episode", report["raw_sumo"])
    if args.json:
        args.json.write_text(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
