"""Figs. 8-10: training curves from the runs' ``progress.csv`` (one row per episode).

    sioux-marl experiment curves --runs-dir results/runs --out results/figures

* Fig. 8: total reward (Eq. 17) per episode of the joint runs;
* Fig. 9: each agent's cumulative local reward per episode (joint, first seed);
* Fig. 10: arrived vehicles and average delay per episode, joint vs signal vs routing.
With several seeds of a mode, each curve is the mean over its seeds with a band from the least to
the greatest seed. The data behind each figure is written next to it as CSV (per episode: the mean
over seeds, and the band's edges).
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from sioux_marl.experiments import plots


def read_progress(path: Path) -> list[dict[str, float]]:
    with (path / "progress.csv").open() as fh:
        return [{k: float(v) for k, v in row.items() if v not in ("", None)} for row in csv.DictReader(fh)]


def mean_over_seeds(runs: list[list[dict[str, float]]], keys: list[str]) -> list[dict[str, float]]:
    """Per episode (as far as every run went): each key's mean over the runs, and with two or more
    runs its least and greatest value (``<key>_min``, ``<key>_max``), the band the figures draw."""
    n = min(len(r) for r in runs)
    rows = []
    for i in range(n):
        row = {"episode": i + 1, "seeds": len(runs)}
        for k in keys:
            values = [r[i][k] for r in runs]
            row[k] = float(np.mean(values))
            if len(runs) > 1:
                row[f"{k}_min"], row[f"{k}_max"] = float(min(values)), float(max(values))
        rows.append(row)
    return rows


def _write(rows: list[dict[str, float]], path: Path) -> None:
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, list(rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def curves(runs_dir: Path, out: Path) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    by_mode: dict[str, list[list[dict[str, float]]]] = {}
    for run in sorted(p for p in runs_dir.iterdir() if (p / "progress.csv").is_file()):
        by_mode.setdefault(run.name.rsplit("_s", 1)[0], []).append(read_progress(run))
    written = []
    if "joint" in by_mode:
        total = mean_over_seeds(by_mode["joint"], ["total_reward"])
        _write(total, out / "fig8_total_reward.csv")
        written.append(
            plots.curves(
                {"joint": total},
                [("total_reward", "total reward (Eq. 17)")],
                out / "fig8_total_reward.png",
                "Training curve, joint control (Fig. 8)",
            )
        )
        written.append(
            plots.per_agent_curves(by_mode["joint"][0], out / "fig9_agent_rewards.png", "Training curves per agent (Fig. 9)")
        )
    keys = ["arrived", "average_delay_s"]
    series = {mode: mean_over_seeds(runs, keys) for mode, runs in sorted(by_mode.items())}
    for mode, rows in series.items():
        _write(rows, out / f"fig10_{mode}.csv")
    if series:
        written.append(
            plots.curves(
                series,
                [("arrived", "total arrived (veh)"), ("average_delay_s", "average delay (s)")],
                out / "fig10_modes.png",
                "Training curves of the three scenarios (Fig. 10)",
            )
        )
    return written
