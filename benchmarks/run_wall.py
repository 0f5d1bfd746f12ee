"""How long training runs took, phase by phase, from their ``progress.csv`` (nothing is run).

    python -m benchmarks.run_wall results/v1/runs/*_s0 [--phases 0 150] [--json FILE]

A fresh policy jams the network and SUMO slows with the vehicles it holds, so a run's episodes cost
very different times as it learns: the mean wall seconds per episode in each phase (episodes
``phases[i]`` up to the next) say how a run's time splits, and its last ``wall_s`` the total.
``wall_s`` is wall time: it counts whatever else shared the machine's cores.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from sioux_marl.experiments.curves import read_progress


def phases(run: Path, starts: list[int]) -> dict:
    """Seconds per episode in each phase of ``run`` (episodes ``starts[i]`` to ``starts[i + 1]``)."""
    rows = read_progress(run)
    wall = np.array([0.0] + [r["wall_s"] for r in rows])
    per_episode = np.diff(wall)
    bounds = [s for s in starts if s < len(rows)] + [len(rows)]
    return {
        "run": str(run),
        "episodes": len(rows),
        "steps": int(rows[-1]["global_step"]) if rows else 0,
        "wall_h": float(wall[-1]) / 3600,
        "s_per_episode": {f"{a}-{b - 1}": float(per_episode[a:b].mean()) for a, b in zip(bounds, bounds[1:]) if b > a},
    }


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", nargs="+", type=Path, help="run directories (each holding progress.csv)")
    p.add_argument("--phases", nargs="+", type=int, default=[0, 150], help="first episode of each phase [0 150]")
    p.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    a = p.parse_args()
    starts = sorted(set(a.phases) | {0})
    report = [phases(run, starts) for run in a.runs]
    for r in report:
        split = ", ".join(f"episodes {k}: {v:.1f} s" for k, v in r["s_per_episode"].items())
        print(f"{r['run']}: {r['episodes']} episodes, {r['steps']} control steps, {r['wall_h']:.2f} h ({split} per episode)")
    if a.json:
        a.json.write_text(json.dumps(report, indent=2) + "\n")


if __name__ == "__main__":
    main()
