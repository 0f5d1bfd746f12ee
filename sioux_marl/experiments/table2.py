"""Table 2: MAA2C in joint, signal-only and routing-only control, ≥ 3 training seeds, against the
baselines, on held-out evaluation episodes; mean ± 95 % CI of arrived, delay, speed and queue.

    sioux-marl experiment table2 --total-steps 72000 --seeds 0 1 2 --episodes 10 --out results/table2
    sioux-marl experiment table2 --total-steps 500000 --n-envs 4 --precision bfloat16 --workers 1   # the paper's budget

Trains every (mode, seed) run that ``--runs`` does not already hold complete (a run with a
checkpoint short of ``--total-steps`` is resumed), then evaluates every run and every baseline on
the same held-out seeds, each episode a task for :func:`~sioux_marl.experiments.parallel.run_tasks`.
MAA2C rows pool all seeds' episodes; their CI is also reported across training seeds (the
spread that matters when comparing algorithms). Written to ``--out``: ``episodes.csv``,
``table2.json``, ``table2.md`` (with the paper's numbers beside ours) and ``table2.png``.

Runs that ``sioux-marl evaluate`` already evaluated need not be evaluated again:

    sioux-marl experiment table2 --runs-dir results/full_budget --seeds 0 1 --sampled \
        --from-evaluations evaluation_sampled.json --baselines-from results/table2/episodes.csv

builds the same table from each run's evaluation file and an earlier table's baseline episodes
(:func:`table2_from_evaluations`); it trains and simulates nothing.
"""

from __future__ import annotations

import csv
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sioux_marl.benchmark.protocol import EVAL_SEED_BASE
from sioux_marl.benchmark.registry import BASELINES
from sioux_marl.benchmark.spec import check as check_spec
from sioux_marl.benchmark.stats import markdown_table, summarise, t_quantile_975
from sioux_marl.envs.config import MODES
from sioux_marl.errors import ConfigError
from sioux_marl.experiments import plots
from sioux_marl.experiments.episodes import EpisodeTask, run_episode
from sioux_marl.experiments.parallel import run_tasks
from sioux_marl.scenario.identity import env_identity, require_same_task

PAPER_TABLE_2 = """| paper (their network) | arrived (veh) | delay (s) | speed (m/s) | queue (veh) |
|---|---|---|---|---|
| Joint control | 3646 | 60.3 | 11.2 | 0.26 |
| Signal control | 3412 | 67.7 | 10.5 | 0.43 |
| Vehicle routing | 3157 | 86.6 | 8.6 | 0.73 |
"""


@dataclass(frozen=True)
class TrainTask:
    scenario: str
    mode: str
    seed: int
    total_steps: int
    run_dir: str
    horizon_s: int | None = None
    trainer: tuple[tuple[str, object], ...] = ()  # (Args field, value): how a new run trains (n_envs, precision, device)


def run_dir(runs: Path, mode: str, seed: int) -> Path:
    return runs / f"{mode}_s{seed}"


def trained_steps(path: Path) -> int:
    """Control steps a run's checkpoint holds (0 without one); the checkpoint, not progress.csv,
    because a run stopped between checkpoints logged episodes its checkpoint does not have."""
    if not (path / "checkpoint.pt").is_file():
        return 0
    from sioux_marl.agents.checkpoints import read_checkpoint

    return int(read_checkpoint(path)["global_step"])


def logged_steps(path: Path) -> int:
    """Control steps of a run's last logged episode (0 without ``progress.csv``)."""
    log = path / "progress.csv"
    if not log.is_file():
        return 0
    with log.open() as fh:
        return max((int(row["global_step"]) for row in csv.DictReader(fh)), default=0)


def train_task(task: TrainTask) -> str:
    """Train (or resume) one run to ``task.total_steps``; returns its directory."""
    import dataclasses

    from sioux_marl.agents.maa2c import Args, train

    path = Path(task.run_dir)
    if trained_steps(path) >= task.total_steps:
        return str(path)
    if trained_steps(path) > 0:
        args = dataclasses.replace(Args.load(path), resume=str(path), total_steps=task.total_steps, progress=False)
    else:  # nothing checkpointed: what a run killed before its first checkpoint left is started over
        args = Args(
            scenario=task.scenario,
            mode=task.mode,
            seed=task.seed,
            total_steps=task.total_steps,
            out=str(path),
            horizon_s=task.horizon_s,
            progress=False,
            overwrite=True,
            **dict(task.trainer),
        )
    return str(train(args))


def seed_ci(rows: list[dict], key: str, seeds: list[int]) -> float | None:
    """95 % CI half-width of a metric across training seeds (the mean of each seed's episodes)."""
    means = [np.mean([r[key] for r in rows if r["train_seed"] == s]) for s in seeds]
    if len(means) < 2:
        return None
    return float(t_quantile_975(len(means) - 1) * np.std(means, ddof=1) / np.sqrt(len(means)))


def table2(
    scenario: str,
    runs: Path,
    out: Path,
    *,
    seeds: list[int],
    total_steps: int,
    episodes: int,
    baselines: list[str],
    modes: tuple[str, ...] = MODES,
    policies: dict[str, str] | None = None,
    horizon_s: int | None = None,
    train: bool = True,
    greedy: bool = True,
    workers: int = 2,
    ray_address: str | None = None,
    trainer: dict | None = None,
) -> dict:
    """``policies``: extra rows, label -> policy spec (:mod:`sioux_marl.benchmark.spec`), each in
    the mode it fixes or declares (joint otherwise); checked before any work.
    ``trainer``: Args fields for the runs this call starts, e.g. ``{"n_envs": 4, "precision": "bfloat16"}``
    (runs it resumes keep their own); checked, the device included, before any work."""
    unknown = sorted(set(baselines) - set(BASELINES))
    if unknown:
        raise ConfigError("baselines", unknown, f"names among {sorted(BASELINES)}")
    policies = dict(policies or {})
    taken = sorted(label for label in policies if label in baselines or label.startswith("maa2c "))
    if taken:
        raise ConfigError("policy", taken, "labels that are no baseline's and do not start with 'maa2c ' (MAA2C's rows)")
    for policy_spec in policies.values():
        check_spec(policy_spec)
    if train:
        trainer = dict(trainer or {})
        if trainer:
            from sioux_marl.agents.maa2c import Args, torch_device

            torch_device(Args(**trainer))  # a bad value or an unusable GPU fails here, not in every task
        jobs = [
            TrainTask(scenario, m, s, total_steps, str(run_dir(runs, m, s)), horizon_s, tuple(sorted(trainer.items())))
            for m in modes
            for s in seeds
        ]
        run_tasks(train_task, jobs, workers=workers, ray_address=ray_address, desc="training runs")
    env = {} if horizon_s is None else {"horizon_s": horizon_s}
    eval_seeds = [EVAL_SEED_BASE + i for i in range(episodes)]
    tasks = [
        EpisodeTask(f"maa2c {m}", f"maa2c:{run_dir(runs, m, s)}", scenario, e, greedy=greedy, extra={"train_seed": s})
        for m in modes
        for s in seeds
        for e in eval_seeds
    ]
    tasks += [
        EpisodeTask(b, f"baseline:{b}", scenario, e, env=env, extra={"train_seed": -1}) for b in baselines for e in eval_seeds
    ]
    tasks += [
        EpisodeTask(label, policy_spec, scenario, e, env=env, greedy=greedy, extra={"train_seed": -1})
        for label, policy_spec in policies.items()
        for e in eval_seeds
    ]
    rows = run_tasks(run_episode, tasks, workers=workers, ray_address=ray_address, desc="evaluation episodes")
    write_episodes(rows, out)
    return write_report(rows, out, scenario=scenario, seeds=seeds, total_steps=total_steps, greedy=greedy, modes=modes)


def write_episodes(rows: list[dict], out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    with (out / "episodes.csv").open("w", newline="") as fh:
        w = csv.DictWriter(fh, list(rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def evaluation_rows(
    runs: Path, name: str, *, scenario: str, modes: tuple[str, ...], seeds: list[int], total_steps: int, greedy: bool
) -> list[dict]:
    """Table 2's MAA2C episode rows from the ``name`` file that ``sioux-marl evaluate --out`` wrote
    in each ``runs/<mode>_s<seed>``; each run must be of that mode and scenario and trained to
    ``total_steps``, and its evaluation must have used the actions asked for (where it says)."""
    from sioux_marl.agents.maa2c_args import Args

    rows = []
    for m in modes:
        for s in seeds:
            path = run_dir(runs, m, s)
            file = path / name
            if not file.is_file():
                how = "--sampled" if not greedy else "--greedy"
                raise ConfigError(
                    "from_evaluations",
                    str(file),
                    f"an existing file: write it with 'sioux-marl evaluate {path} {how} --out {file}'",
                )
            args = Args.load(path)
            if (args.mode, args.scenario) != (m, scenario):
                raise ConfigError(
                    "runs_dir", str(path), f"a {m} run on scenario {scenario!r} (it is a {args.mode} run on {args.scenario!r})"
                )
            try:
                report = json.loads(file.read_text())
                episodes = report["episodes"]
            except (json.JSONDecodeError, KeyError, TypeError) as exc:
                raise ConfigError("from_evaluations", str(file), f"a JSON report of 'sioux-marl evaluate' ({exc!r})") from None
            require_same_task(recorded_identity(report), scenario, file)
            # Checkpoints are too big to keep with the results, so the evaluation's own record
            # counts; older reports lack it, and then the run's log does.
            steps = report.get("trained_steps") or logged_steps(path)
            if steps < total_steps:
                raise ConfigError("total_steps", total_steps, f"at most the {steps} control steps that {file} evaluated")
            if report.get("greedy", greedy) != greedy:
                kinds = ("sampled", "argmax") if greedy else ("argmax", "sampled")
                raise ConfigError(
                    "from_evaluations", str(file), f"an evaluation with {kinds[1]} actions (it used {kinds[0]} actions)"
                )
            rows += [{"label": f"maa2c {m}", "policy": f"maa2c:{path}", "mode": m, "train_seed": s, **e} for e in episodes]
    return rows


def recorded_identity(report: dict) -> dict | None:
    """The identity a result file records (None where it records none: made before versioning)."""
    return {k: report.get(k) for k in ("env", "scenario", "scenario_hash")} if "env" in report else None


def baseline_rows(path: Path, baselines: list[str] | None, scenario: str) -> list[dict]:
    """The baseline episodes of an earlier table's ``episodes.csv`` (its ``table2.json`` beside it
    must be of this env and scenario): those named, or all of them."""
    if not path.is_file():
        raise ConfigError("baselines_from", str(path), "an episodes.csv that 'sioux-marl experiment table2' wrote")
    report = path.with_name("table2.json")
    if not report.is_file():
        raise ConfigError(
            "baselines_from", str(path), f"an episodes.csv with the table2.json that recorded its env beside it ({report})"
        )
    require_same_task(recorded_identity(json.loads(report.read_text())), scenario, report)
    rows = [r for r in read_episodes(path) if not str(r["label"]).startswith("maa2c ")]
    found = sorted({r["label"] for r in rows})
    if baselines is None:
        return rows
    missing = sorted(set(baselines) - set(found))
    if missing:
        raise ConfigError("baselines", missing, f"baselines that {path} holds: {found}")
    return [r for r in rows if r["label"] in baselines]


def table2_from_evaluations(
    scenario: str,
    runs: Path,
    out: Path,
    name: str,
    *,
    seeds: list[int],
    total_steps: int,
    greedy: bool,
    modes: tuple[str, ...] = MODES,
    baselines_from: Path | None = None,
    baselines: list[str] | None = None,
) -> dict:
    """Table 2 from evaluations already written, without training or simulating: every run's
    ``name`` file plus, from ``baselines_from``, the baseline episodes (all, or those named). Every
    policy must have been evaluated on the same held-out seeds, so that the rows compare."""
    if baselines and baselines_from is None:
        raise ConfigError("baselines", baselines, "none without --baselines-from (the CSV to take their episodes from)")
    rows = evaluation_rows(runs, name, scenario=scenario, modes=modes, seeds=seeds, total_steps=total_steps, greedy=greedy)
    if baselines_from is not None:
        rows += baseline_rows(baselines_from, baselines, scenario)
    by_policy: dict[tuple, list[int]] = {}
    for r in rows:
        by_policy.setdefault((r["label"], r["train_seed"]), []).append(int(r["seed"]))
    first, want = next(iter(by_policy.items()))
    for key, got in by_policy.items():
        if sorted(got) != sorted(want):
            raise ConfigError(
                "evaluation seeds",
                f"{key[0]} (train seed {int(key[1])}): {sorted(got)}",
                f"the held-out seeds of {first[0]} (train seed {int(first[1])}): {sorted(want)}",
            )
    write_episodes(rows, out)
    return write_report(rows, out, scenario=scenario, seeds=seeds, total_steps=total_steps, greedy=greedy, modes=modes)


def read_episodes(path: Path) -> list[dict]:
    """The rows of an ``episodes.csv``, numbers as floats (to redo a report without rerunning)."""

    def value(text: str):
        try:
            return float(text)
        except ValueError:
            return text

    with path.open() as fh:
        return [{k: value(v) for k, v in row.items()} for row in csv.DictReader(fh)]


def write_report(
    rows: list[dict],
    out: Path,
    *,
    scenario: str,
    seeds: list[int],
    total_steps: int,
    greedy: bool,
    modes: tuple[str, ...] = MODES,
) -> dict:
    """table2.json, table2.md (ours beside the paper's) and table2.png from the episode rows."""
    labels = list(dict.fromkeys(r["label"] for r in rows))
    summary = {lab: summarise([r for r in rows if r["label"] == lab]) for lab in labels}
    for m in modes:
        mine = [r for r in rows if r["label"] == f"maa2c {m}"]
        for key in summary[f"maa2c {m}"]:
            summary[f"maa2c {m}"][key]["ci95_across_seeds"] = seed_ci(mine, key, seeds)
    eval_seeds = sorted({int(r["seed"]) for r in rows})
    episodes = len(eval_seeds)
    # What this package's env is on the scenario today: a simulated table's runs were evaluated
    # on it (load_policy refuses other checkpoints); one from evaluation files trusts those files.
    report = {
        **env_identity(scenario),
        "scenario": scenario,
        "train_seeds": seeds,
        "total_steps": total_steps,
        "episodes_per_policy": episodes,
        "eval_seeds": eval_seeds,
        "greedy": greedy,
        "summary": summary,
    }
    (out / "table2.json").write_text(json.dumps(report, indent=2))
    trained = (
        f"MAA2C trained {total_steps} control steps per run, training seeds {seeds}, evaluated with "
        f"{'argmax' if greedy else 'sampled'} actions; "
        if modes
        else "baselines only; "
    )
    note = (
        f"{scenario} ({report['env']}); {trained}{episodes} held-out evaluation episodes (seeds {eval_seeds[0]}.."
        f"{eval_seeds[-1]}) per run and per baseline; mean ± 95 % CI over episodes (Student t)."
        + (" MAA2C rows pool their seeds' episodes." if modes else "")
        + "\n"
    )
    across = "\n".join(
        f"- maa2c {m}: CI across training seeds — "
        + ", ".join(
            f"{k} ± {v['ci95_across_seeds']:.3g}"
            for k, v in summary[f"maa2c {m}"].items()
            if v.get("ci95_across_seeds") is not None
        )
        for m in modes
    )
    (out / "table2.md").write_text(
        f"## Table 2 (ours)\n\n{note}\n{markdown_table(summary)}\n{across}\n\n## Table 2 (paper)\n\n{PAPER_TABLE_2}"
    )
    plots.bars_with_ci(
        {lab: {k: (v["mean"], v["ci95"] or 0.0) for k, v in s.items()} for lab, s in summary.items()},
        out / "table2.png",
        f"Table 2 on {scenario}: mean ± 95% CI",
    )
    return report


def default_baselines() -> list[str]:
    return sorted(BASELINES)
