"""Table 2: MAA2C in joint, signal-only and routing-only control, ≥ 3 training seeds, against the
baselines, on held-out evaluation episodes; mean ± 95 % CI of arrived, delay, speed and queue.

    sioux-marl experiment table2 --total-steps 72000 --seeds 0 1 2 --episodes 10 --out results/table2
    sioux-marl experiment table2 --total-steps 500000 --n-envs 4 --precision bfloat16 --workers 1   # the paper's budget

Trains every (mode, seed) run that ``--runs`` does not already hold complete (a run with a
checkpoint short of ``--total-steps`` is resumed), then evaluates every run and every baseline on
the same held-out seeds, each episode a task for :func:`~sioux_marl.experiments.parallel.run_tasks`.
MAA2C rows are the mean over training seeds, with their CI across seeds (the spread that matters
when comparing algorithms), and each seed's mean; the paper's targets are tested on the table
(:mod:`~sioux_marl.experiments.table2_report`). Written to ``--out``: ``episodes.csv``,
``table2.json``, ``table2.md`` and ``table2.png``.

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

from sioux_marl.benchmark.protocol import EVAL_SEED_BASE
from sioux_marl.benchmark.registry import BASELINES
from sioux_marl.benchmark.spec import check as check_spec
from sioux_marl.benchmark.spec import resolve as resolve_spec
from sioux_marl.envs.config import MODES, episode_horizon
from sioux_marl.errors import ConfigError
from sioux_marl.experiments.episodes import EpisodeTask, run_episode
from sioux_marl.experiments.parallel import run_tasks
from sioux_marl.experiments.table2_report import write_report
from sioux_marl.scenario.identity import require_same_task
from sioux_marl.version import SCENARIO_CHOICES, TASK_CHOICES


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
    return int(_last_logged(path, "global_step"))


def logged_wall_s(path: Path) -> float:
    """Training wall seconds of a run's last logged episode (0 without ``progress.csv``)."""
    return _last_logged(path, "wall_s")


def _last_logged(path: Path, column: str) -> float:
    log = path / "progress.csv"
    if not log.is_file():
        return 0.0
    with log.open() as fh:
        return max((float(row[column]) for row in csv.DictReader(fh)), default=0.0)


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
    command: str | None = None,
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
    for label, policy_spec in policies.items():
        check_spec(policy_spec)
        declared = resolve_spec(policy_spec).settings.get("horizon_s") if not policy_spec.startswith("maa2c:") else None
        if horizon_s is not None and declared is not None and declared != horizon_s:
            raise ConfigError("horizon_s", horizon_s, f"the {declared} s that policy {label!r} ({policy_spec}) declares, or none")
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
    return write_report(rows, out, scenario=scenario, seeds=seeds, modes=modes, command=command)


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
            about = {
                "horizon_s": episode_horizon(scenario, report.get("env_config") or args.env_config()),
                "greedy": report.get("greedy", greedy),
                "trained_steps": steps,
                "trained_wall_s": report.get("trained_wall_s") or logged_wall_s(path) or "",
            }
            rows += [
                {"label": f"maa2c {m}", "policy": f"maa2c:{path}", "mode": m, "train_seed": s, **about, **e} for e in episodes
            ]
    return rows


def recorded_identity(report: dict) -> dict | None:
    """The identity a result file records (None where it records none: made before versioning)."""
    if "env" not in report:
        return None
    chosen = {k: report[k] for k in (*TASK_CHOICES, *SCENARIO_CHOICES) if k in report}
    return {k: report.get(k) for k in ("env", "scenario", "scenario_hash")} | chosen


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
    command: str | None = None,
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
    return write_report(rows, out, scenario=scenario, seeds=seeds, modes=modes, command=command)


def read_episodes(path: Path) -> list[dict]:
    """The rows of an ``episodes.csv``, numbers as floats (to redo a report without rerunning)."""

    def value(text: str):
        try:
            return float(text)
        except ValueError:
            return text

    with path.open() as fh:
        return [{k: value(v) for k, v in row.items()} for row in csv.DictReader(fh)]


def default_baselines() -> list[str]:
    return sorted(BASELINES)
