"""The env's per-step cost at two code versions, in CPU seconds pair by pair, or in instructions.

    python -m benchmarks.env_step_versions --before REV [--after REV] [--pairs 3] [--repeats 3] [--scenario sioux_falls]
    python -m benchmarks.env_step_versions --before REV [--after REV] --instructions [--steps 240]

``--before`` (a commit, a tag) is checked out into a temporary git worktree, and so is ``--after``
(default: this checkout as it is, uncommitted changes included). Then ``--pairs`` times, each
version times the same episode (the actions of :func:`benchmarks.plans.action_plan`, seed 0, the
paper's rewards and observations) through its own env, back to back, each in a fresh process with
its own package first on ``PYTHONPATH``: the fastest of ``--repeats`` episodes, in that process's
CPU seconds (libsumo runs in-process, so SUMO's work counts, and time spent waiting for a core
does not). The ratio after / before is taken pair by pair. Both versions must run the same traffic
(equal arrivals), or the comparison is refused. Printed and written (``--json``): per pair both
versions' CPU seconds and their quotient, and the median.

CPU seconds still move with the machine's load (another process on the same physical core, caches,
clock): on a busy machine, ``--instructions`` counts with valgrind's callgrind instead, the same
count whatever else runs, for the first ``--steps`` control steps (a run with them less a run
without, so that imports and SUMO's start do not count); about ten times slower than running.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]


def time_env(scenario: str, repeats: int, steps: int | None = None) -> dict:
    """The fastest of ``repeats`` episodes (their first ``steps`` control steps) through the env of
    the sioux_marl first on the path."""
    from plans import action_plan  # this file's folder is the script's path entry

    import sioux_marl

    env = sioux_marl.parallel_env(scenario)
    plan = action_plan(env, env.config.num_steps)[:steps]
    best = float("inf")
    for _ in range(repeats):
        env.reset(seed=0)
        t0 = time.process_time()
        for actions in plan:
            env.step(actions)
        best = min(best, time.process_time() - t0)
    arrived = env.episode_metrics()["arrived"]
    env.close()
    return {"cpu_s": best, "arrived": arrived, "package": str(Path(sioux_marl.__file__).parents[1])}


def _run(root: Path, args: argparse.Namespace) -> dict:
    cmd = [sys.executable, str(Path(__file__).resolve()), "--time-env", "--scenario", args.scenario]
    cmd += ["--repeats", str(args.repeats)]
    done = subprocess.run(cmd, cwd=root, env={**os.environ, "PYTHONPATH": str(root)}, capture_output=True, text=True)
    if done.returncode:
        raise SystemExit(f"timing the env of {root} failed (status {done.returncode}):\n{done.stderr}")
    out = json.loads(done.stdout.strip().splitlines()[-1])
    if Path(out["package"]) != root:
        raise SystemExit(f"the run meant for {root} imported sioux_marl from {out['package']}")
    return out


def _instructions(root: Path, args: argparse.Namespace, steps: int) -> tuple[int, float]:
    """Instructions (callgrind's count) of one process that makes the env and runs ``steps`` control
    steps of one episode, and its arrivals."""
    cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", sys.executable, str(Path(__file__).resolve())]
    cmd += ["--time-env", "--scenario", args.scenario, "--repeats", "1", "--steps", str(steps)]
    done = subprocess.run(cmd, cwd=root, env={**os.environ, "PYTHONPATH": str(root)}, capture_output=True, text=True)
    found = re.search(r"Collected : (\d+)", done.stderr)
    if done.returncode or not found:
        raise SystemExit(f"callgrind on the env of {root} failed (status {done.returncode}):\n{done.stderr[-2000:]}")
    return int(found.group(1)), json.loads(done.stdout.strip().splitlines()[-1])["arrived"]


def count_instructions(roots: dict[str, Path], args: argparse.Namespace) -> dict:
    """Per version, the instructions of ``args.steps`` control steps: a run with them less a run
    with none (making the env, importing, starting SUMO), so only the stepping counts."""
    out = {}
    for name, root in roots.items():
        with_steps, arrived = _instructions(root, args, args.steps)
        without, _ = _instructions(root, args, 0)
        out[name] = {"instructions": with_steps - without, "arrived": arrived}
        print(f"{name}: {out[name]['instructions'] / 1e9:.3f} G instructions for {args.steps} steps", flush=True)
    if out["before"]["arrived"] != out["after"]["arrived"]:
        raise SystemExit(f"the versions ran different traffic: {out['before']['arrived']} vs {out['after']['arrived']} arrived")
    return {**out, "steps": args.steps, "ratio": out["after"]["instructions"] / out["before"]["instructions"]}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--before", help="the commit or tag to compare with")
    p.add_argument("--after", help="the commit or tag to compare it with [this checkout as it is]")
    p.add_argument("--pairs", type=int, default=3)
    p.add_argument("--repeats", type=int, default=3, help="episodes each version times per pair (its fastest counts)")
    p.add_argument("--scenario", default="sioux_falls")
    p.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    p.add_argument("--time-env", action="store_true", help=argparse.SUPPRESS)  # one version's timing, in its own process
    p.add_argument(
        "--instructions",
        action="store_true",
        help="count instructions with valgrind's callgrind instead of timing: the same count however loaded the machine",
    )
    p.add_argument("--steps", type=int, default=None, help="control steps per episode [all; with --instructions 240]")
    a = p.parse_args()
    if a.time_env:
        print(json.dumps(time_env(a.scenario, a.repeats, a.steps)))
        return
    if not a.before:
        p.error("--before is required")
    with tempfile.TemporaryDirectory() as tmp:
        trees = {"before": a.before, "after": a.after}
        roots = {name: Path(tmp) / name if rev else HERE for name, rev in trees.items()}
        for name, rev in trees.items():
            if rev:
                subprocess.run(["git", "-C", str(HERE), "worktree", "add", "--detach", "-q", str(roots[name]), rev], check=True)
        try:
            if a.instructions:
                a.steps = a.steps or 240
                counted = count_instructions(roots, a)
            pairs = []
            for k in range(0 if a.instructions else a.pairs):
                old, new = _run(roots["before"], a), _run(roots["after"], a)
                if old["arrived"] != new["arrived"]:
                    raise SystemExit(f"the versions ran different traffic: {old['arrived']} vs {new['arrived']} arrived")
                pairs.append({"before_cpu_s": old["cpu_s"], "after_cpu_s": new["cpu_s"], "ratio": new["cpu_s"] / old["cpu_s"]})
                print(f"pair {k}: env {old['cpu_s']:.2f} -> {new['cpu_s']:.2f} CPU s ({pairs[-1]['ratio']:.3f})", flush=True)
        finally:
            for name, rev in trees.items():
                if rev:
                    subprocess.run(["git", "-C", str(HERE), "worktree", "remove", "--force", str(roots[name])], check=False)
    head = subprocess.run(["git", "-C", str(HERE), "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    result = {
        "command": " ".join(["python -m benchmarks.env_step_versions", *sys.argv[1:]]),
        "before": a.before,
        "after": a.after or f"{head.stdout.strip()} (checkout)",
        "scenario": a.scenario,
    }
    if a.instructions:
        result["instructions"] = counted
        print(f"env instructions after / before {counted['ratio']:.4f} ({a.steps} control steps)")
    else:
        result |= {"arrived": old["arrived"], "pairs": pairs, "median_ratio": statistics.median(p["ratio"] for p in pairs)}
        print(f"median over {a.pairs} pairs: env CPU seconds after / before {result['median_ratio']:.3f}")
    if a.json:
        a.json.parent.mkdir(parents=True, exist_ok=True)
        a.json.write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
