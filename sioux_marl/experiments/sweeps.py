"""Fig. 11 (compliance 0 %…100 %) and Fig. 12 (demand × 0.5…1.5) for trained joint policies, or
for any one policy named by a spec (:mod:`sioux_marl.benchmark.spec`).

    sioux-marl experiment compliance --runs results/runs/joint_s0 results/runs/joint_s1 --out results/fig11
    sioux-marl experiment demand --runs results/runs/joint_s0 --out results/fig12
    sioux-marl experiment demand --policy baseline:max_pressure+travel_time --out results/fig12_mp

Every (run, level, held-out seed) is one episode task run in parallel; the rows go to
``<name>.csv``, mean ± 95 % CI per level to ``<name>.json`` and the figure to ``<name>.png``.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

from sioux_marl.benchmark import spec
from sioux_marl.benchmark.protocol import EVAL_SEED_BASE
from sioux_marl.benchmark.stats import summarise
from sioux_marl.errors import ConfigError
from sioux_marl.experiments import plots
from sioux_marl.experiments.episodes import EpisodeTask, run_episode
from sioux_marl.experiments.parallel import run_tasks

COMPLIANCE_LEVELS = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)
DEMAND_SCALES = (0.5, 0.75, 1.0, 1.25, 1.5)
SWEPT = {"compliance": "compliance", "demand": "demand_scale"}


def sweep(
    kind: str,
    runs: list[str],
    levels: list[float],
    out: Path,
    *,
    scenario: str = "sioux_falls",
    episodes: int = 10,
    greedy: bool = True,
    workers: int = 2,
    ray_address: str | None = None,
    policy: str | None = None,
) -> dict:
    """Sweep either the MAA2C ``runs`` (their episodes pooled per level) or the one ``policy`` spec."""
    if bool(runs) == (policy is not None):
        raise ConfigError("runs", runs, "either trained run directories or a policy spec, not both")
    if policy is not None:
        spec.check(policy)
    field = SWEPT[kind]
    tasks = [
        EpisodeTask(
            f"{kind}={x:g}",
            policy or f"maa2c:{run}",
            scenario,
            EVAL_SEED_BASE + e,
            env={field: x},
            greedy=greedy,
            extra={field: x, "run": run},
        )
        for x in levels
        for run in runs or [policy]
        for e in range(episodes)
    ]
    rows = run_tasks(run_episode, tasks, workers=workers, ray_address=ray_address, desc=f"{kind} sweep")
    out.mkdir(parents=True, exist_ok=True)
    with (out / f"{kind}.csv").open("w", newline="") as fh:
        w = csv.DictWriter(fh, list(rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    summary = {x: summarise([r for r in rows if r[field] == x]) for x in levels}
    (out / f"{kind}.json").write_text(
        json.dumps(
            {
                "runs": runs,
                "policy": policy,
                "episodes": episodes,
                "levels": levels,
                "summary": {str(x): s for x, s in summary.items()},
            },
            indent=2,
        )
    )

    def points(key):
        return [(summary[x][key]["mean"], summary[x][key]["ci95"] or 0.0) for x in levels]

    if kind == "compliance":
        plots.sweep(
            [100 * x for x in levels],
            {k: points(k) for k, _ in plots.METRICS},
            "compliance rate (%)",
            out / "compliance.png",
            "Joint policy under different compliance rates (Fig. 11)",
        )
    else:
        plots.bars_and_line(
            levels,
            points("arrived"),
            [summary[x]["completion_rate"]["mean"] for x in levels],
            out / "demand.png",
            "Joint policy under different demand (Fig. 12)",
        )
    return summary
