"""The leaderboard's rows, read from result files: third-party learners' results
(:func:`third_party_rows`), MAA2C's ``sioux-marl evaluate`` files (:func:`maa2c_rows`) and the
baselines of a ``table2.json`` (:func:`baseline_rows`).

A row carries its env identity (env id, scenario, scenario hash and the settings that are not the
paper's or the scenario's own), so that :mod:`~sioux_marl.experiments.leaderboard_report` never puts
rows of two identities in one table, and each training seed's means beside the pooled summary, for
intervals across seeds.
"""

from __future__ import annotations

import csv
import json
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from sioux_marl.benchmark.stats import METRICS, summarise
from sioux_marl.scenario.identity import task_choices
from sioux_marl.version import SCENARIO_CHOICES, UNVERSIONED_ENV


def read_curve(path: Path) -> list[tuple[int, float]]:
    with Path(path).open(newline="") as fh:
        return [(int(r["control_steps"]), float(r["arrived"])) for r in csv.DictReader(fh)]


def _per_seed(episodes_by_seed: dict[Any, list[dict]]) -> dict[str, dict[str, float]]:
    """Each seed's mean of every metric over its episodes."""
    keys = [k for k, _ in METRICS]
    return {
        str(seed): {k: sum(e[k] for e in eps) / len(eps) for k in keys if all(k in e for e in eps)}
        for seed, eps in episodes_by_seed.items()
        if eps
    }


def _identity(report: dict) -> tuple[str, str, str | None, str]:
    """Env id, scenario, scenario hash, and the rewards and observations that are not the paper's
    and the scenario settings not the scenario's own (``""`` for none): rows of two identities never share a table."""
    demand = {k: report[k] for k in SCENARIO_CHOICES if report.get(k)}
    chosen = ", ".join(f"{k} {v}" for k, v in {**task_choices(report), **demand}.items())
    return report.get("env", UNVERSIONED_ENV), report.get("scenario", "?"), report.get("scenario_hash"), chosen


def _actions(greedy: Any) -> str:
    return "greedy" if greedy else "sampled"


def third_party_rows(paths: Iterable[Path]) -> list[dict]:
    """One row per (learner, budget, env identity): each seed's means, the seeds' episodes pooled,
    and the seeds' learning curves where their files recorded one."""
    pooled: dict[tuple, list[dict]] = {}
    for path in paths:
        report = json.loads(Path(path).read_text())
        if "learner" in report:
            key = (report["learner"], report["budget_steps"], report["mode"], bool(report["greedy"]), _identity(report))
            curve = Path(path).with_name(report["curve"]) if report.get("curve") else None
            report["_curve"] = read_curve(curve) if curve is not None and curve.is_file() else None
            pooled.setdefault(key, []).append(report)
    rows = []
    for (learner, budget, mode, greedy, identity), reports in sorted(pooled.items(), key=lambda kv: str(kv[0])):
        reports = sorted(reports, key=lambda r: r["seed"])
        episodes = [e for r in reports for e in r["episodes"]]
        rows.append(
            {
                "identity": identity,
                "policy": learner,
                "learner": reports[0]["library"],
                "mode": mode,
                "training (control steps)": f"{budget:,}".replace(",", " "),
                "seeds": " ".join(str(r["seed"]) for r in reports),
                "episodes": len(episodes),
                "actions": _actions(greedy),
                "training steps/s": " / ".join(f"{r['throughput_steps_s']:.1f}" for r in reports),  # in seed order
                "summary": summarise(episodes),
                "budget": budget,
                "per_seed": _per_seed({r["seed"]: r["episodes"] for r in reports}),
                "curves": [r["_curve"] for r in reports if r["_curve"]],
                "commands": sorted({r["command"] for r in reports if r.get("command")}),
            }
        )
    return rows


def baseline_rows(path: Path) -> list[dict]:
    """The baselines of a ``sioux-marl experiment table2`` result (``table2.json``), in their modes."""
    from sioux_marl.benchmark.registry import BASELINES

    report = json.loads(Path(path).read_text())
    rows = []
    for name, summary in report["summary"].items():
        if name not in BASELINES:
            continue  # MAA2C rows of a table2 with training: read from evaluation files instead
        rows.append(
            {
                "identity": _identity(report),
                "policy": name,
                "learner": "baseline",
                "mode": BASELINES[name][0],
                "training (control steps)": "—",
                "seeds": "—",
                "episodes": max(s["n"] for s in summary.values()),
                "actions": "its rule",
                "training steps/s": "—",
                "summary": summary,
                "commands": [],
            }
        )
    return rows


def maa2c_rows(paths: Iterable[Path], ablation: Path | None = None) -> list[dict]:
    """MAA2C rows from ``sioux-marl evaluate`` files: the runs of one mode, budget and action choice
    pooled into one row (their episodes, as the third-party learners' seeds are), a file without
    episodes a row of its own; throughput and seed from the file's ``trained_wall_s`` and
    ``train_seed``, else from the ablation run that trained each, if given, else from the run directory."""
    trained = {}  # run -> (wall_s, run seed)
    if ablation is not None and Path(ablation).is_file():
        record = json.loads(Path(ablation).read_text())
        for variant in record["variants"].values():
            trained[variant["run"]] = (variant["wall_s"], record.get("seed", "?"))
    groups: dict[tuple, list[tuple[dict, float | None, Any]]] = {}
    for path in paths:
        report = json.loads(Path(path).read_text())
        if report.get("trained_wall_s") is not None:  # recorded by sioux-marl evaluate since 0.3.2
            wall, seed = report["trained_wall_s"], report.get("train_seed", "?")
        else:
            wall, seed = trained.get(report.get("run_dir")) or _run_wall_and_seed(report.get("run_dir"))
        key = (json.dumps(_identity(report)), report.get("mode"), report.get("trained_steps"), report.get("greedy"))
        if not report.get("episodes"):
            key += (str(path),)
        groups.setdefault(key, []).append((report, wall, seed))
    rows = []
    for members in groups.values():
        members.sort(key=lambda m: str(m[2]))
        first = members[0][0]
        steps = first.get("trained_steps")
        pooled = [e for report, _, _ in members for e in report.get("episodes", [])]
        names = sorted(Path(r.get("run_dir", "?")).name for r, _, _ in members)
        rates = ["—" if not (steps and wall) else f"{steps / wall:.1f}" for _, wall, _ in members]
        rows.append(
            {
                "identity": _identity(first),
                "policy": f"maa2c ({', '.join(names)})",
                "learner": "sioux_marl MAA2C",
                "mode": first.get("mode", "?"),
                "training (control steps)": "?" if steps is None else f"{steps:,}".replace(",", " "),
                "seeds": " ".join(str(seed) for _, _, seed in members),
                "episodes": len(pooled) if pooled else max(s["n"] for s in first["summary"].values()),
                "actions": _actions(first.get("greedy")),
                "training steps/s": " / ".join(rates),
                "summary": summarise(pooled) if pooled else first["summary"],
                "budget": steps,
                "per_seed": _per_seed({seed: report.get("episodes", []) for report, _, seed in members}),
                "commands": [],
            }
        )
    return rows


def _run_wall_and_seed(run_dir: str | None) -> tuple[float | None, Any]:
    """A run's training wall time (its last progress row) and seed, where the run is still on disk."""
    path = Path(run_dir or "")
    if not (path / "progress.csv").is_file() or not (path / "args.json").is_file():
        return None, "?"
    from sioux_marl.experiments.curves import read_progress

    rows = read_progress(path)
    return (rows[-1]["wall_s"] if rows else None), json.loads((path / "args.json").read_text()).get("seed", "?")
