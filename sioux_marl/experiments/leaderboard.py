"""Reference results of third-party learners beside MAA2C and the baselines: ``results/leaderboard.md``.

    python -m sioux_marl.experiments.leaderboard run --learners mappo ippo rllib_ppo --seeds 0 \
        --total-steps 7200 --eval-episodes 3 --runs-dir runs/leaderboard --out results/v1/leaderboard
    python -m sioux_marl.experiments.leaderboard table --results results/v1/leaderboard --md results/leaderboard.md

``run`` trains each (learner, seed) at one control-step budget
(:mod:`~sioux_marl.experiments.third_party`), plays its policy on the held-out seeds
(:func:`~sioux_marl.benchmark.eval_seeds`, sampled actions unless ``--greedy``) through
:func:`~sioux_marl.benchmark.evaluate`, writes ``<out>/<learner>_s<seed>.json`` (+ ``.md``,
``.csv`` of the episodes) and then the table. ``table`` only reads result files: the third-party
runs, the baselines' ``table2.json`` and MAA2C's evaluation files (throughput from the
``ablation.json`` that trained them). Each file's recorded env id and scenario hash pick its
table, so numbers of two env versions never share one.
"""

from __future__ import annotations

import argparse
import csv
import os
import shlex
import sys
from collections.abc import Iterable, Sequence
from functools import partial
from pathlib import Path
from typing import Any

from sioux_marl.argtypes import integer
from sioux_marl.benchmark.stats import summarise, write_report
from sioux_marl.envs.config import MODES
from sioux_marl.envs.worker import allowed_cpus
from sioux_marl.errors import ConfigError, SiouxMarlError
from sioux_marl.experiments.leaderboard_rows import baseline_rows, maa2c_rows, third_party_rows
from sioux_marl.scenario.scenario_json import resolve

DEFAULT_BASELINES = Path("results/v1/baselines/table2.json")
DEFAULT_MAA2C = (
    *(Path(f"results/v1/leaderboard/maa2c_joint_7200_s{s}.json") for s in (0, 1, 2)),
    Path("results/v1/ablation/evaluations/v1_sampled.json"),
    Path("results/v1/ablation/evaluations/v1_greedy.json"),
    # Table 2's full-budget runs: those of them that are trained and evaluated (write_leaderboard skips the rest)
    *(
        Path(f"results/v1/runs/{mode}_s{seed}/eval_{how}.json")
        for mode in ("joint", "signal", "routing")
        for how in ("sampled", "greedy")
        for seed in (0, 1, 2)
    ),
)
DEFAULT_ABLATION = Path("results/v1/ablation/ablation.json")
DEFAULT_BUDGET = 72_000  # the leaderboard's one budget: 100 episodes of 720 control steps


def run_one(
    learner: str, spec: Any, runs_dir: Path, out: Path, eval_episodes: int, greedy: bool = False, command: str = ""
) -> Path:
    """Train, evaluate and record one (learner, seed); returns the result JSON's path."""
    import sioux_marl
    from sioux_marl.benchmark.protocol import eval_seeds, evaluate
    from sioux_marl.experiments.third_party import train

    if isinstance(eval_episodes, bool) or not isinstance(eval_episodes, int) or eval_episodes < 1:
        raise ConfigError("eval_episodes", eval_episodes, "an integer >= 1")
    name = result_path(out, learner, spec.total_steps, spec.seed).stem
    load_before = os.getloadavg()[0]
    trained = train(learner, spec, runs_dir / name)
    load = {"cpus": len(allowed_cpus()), "load_avg_1m": [round(load_before, 2), round(os.getloadavg()[0], 2)]}
    trained.policy.greedy = greedy  # the adapters sample by default; the protocol may ask for argmax
    seeds = eval_seeds(eval_episodes)
    episodes = evaluate(trained.policy, partial(sioux_marl.parallel_env, spec.scenario, spec.mode), seeds)
    about = {
        "learner": learner,
        "scenario": spec.scenario,
        "mode": spec.mode,
        "seed": spec.seed,
        "budget_steps": spec.total_steps,
        "train_horizon_s": spec.horizon_s,
        "horizon_s": sioux_marl.parallel_env(spec.scenario, spec.mode).config.horizon_s,  # the held-out episodes' length
        "eval_seeds": seeds,
        "greedy": greedy,
        "command": command,
        **trained.record(),
        "machine": load,  # training throughput depends on what else ran: load before and after training
    }
    curve = _copy_curve(learner, runs_dir / name, out / f"{name}.curve.csv")
    about["curve"] = curve.name if curve else None
    path, _ = write_report(
        summarise(episodes), out / f"{name}.json", episodes, title=f"{learner}, seed {spec.seed}", label=learner, about=about
    )
    with path.with_suffix(".csv").open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(episodes[0]))
        writer.writeheader()
        writer.writerows(episodes)
    return path


def _copy_curve(learner: str, run_dir: Path, target: Path) -> Path | None:
    """The run's learning curve as ``control_steps,arrived`` rows beside its result (the run
    directory may not be kept): MAA2C's ``progress.csv``, a third-party learner's episode log."""
    source, step_key = (
        (run_dir / "progress.csv", "global_step") if learner == "maa2c" else (run_dir / "episodes.csv", "control_steps")
    )
    if not source.is_file():
        return None
    with source.open(newline="") as fh:
        points = [(int(float(r[step_key])), float(r["arrived"])) for r in csv.DictReader(fh)]
    target.parent.mkdir(parents=True, exist_ok=True)
    with target.open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["control_steps", "arrived"])
        w.writerows(points)
    return target


NOTE = """The held-out protocol of `docs/benchmark.md`: every policy plays the same held-out episodes
(seeds 10 000 000 + i) with sampled actions unless its row says otherwise. A learner's cell is the
mean over its training seeds of each seed's mean, ± 95 % CI across seeds (Student t); a baseline's
(and a single seed's) is over its episodes. Every learner trains with the same batch (one episode)
and epochs (`sioux_marl/experiments/third_party.py`). Training steps/s is control steps over
training wall time, one value per seed in the seeds' order, on the 2-core CPU machine each result
file records (with its load average), so it compares libraries only roughly. Baseline and MAA2C
commands: `results/README.md`; this file: `python -m sioux_marl.experiments.leaderboard table`.
"""


def write_leaderboard(
    md: Path,
    results: Iterable[Path],
    baselines: Path | None = DEFAULT_BASELINES,
    maa2c: Iterable[Path] = DEFAULT_MAA2C,
    ablation: Path | None = DEFAULT_ABLATION,
    budget: int = DEFAULT_BUDGET,
) -> Path:
    """Write ``md`` (and its CSV and curves, :mod:`~sioux_marl.experiments.leaderboard_report`) from
    the learners' result files ``results``, the baselines' ``table2.json`` and MAA2C's evaluations."""
    from sioux_marl.experiments.leaderboard_report import write_report as write_tables

    rows = third_party_rows(results)
    rows += maa2c_rows([p for p in maa2c if Path(p).is_file()], ablation)
    if baselines is not None and Path(baselines).is_file():
        rows += baseline_rows(baselines)
    return write_tables(rows, Path(md), budget, NOTE)


def _result_files(folder: Path) -> list[Path]:
    return sorted(p for p in Path(folder).glob("*.json"))


def result_path(out: Path, learner: str, budget: int, seed: int) -> Path:
    """``<out>/<learner>_<budget>_s<seed>.json``: one file per (learner, budget, seed), so results of
    two budgets share a folder and a sweep stopped part-way knows what it finished."""
    return Path(out) / f"{learner}_{budget}_s{seed}.json"


def add_arguments(p: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The ``run`` and ``table`` subcommands on ``p`` (this module's ``main``, or ``sioux-marl experiment leaderboard``)."""
    from sioux_marl.experiments.third_party import LEARNERS

    sub = p.add_subparsers(dest="leaderboard_command", required=True)
    run = sub.add_parser("run", help="train and evaluate learners, then write the table")
    run.add_argument("--learners", nargs="+", choices=LEARNERS, default=list(LEARNERS))
    run.add_argument("--seeds", type=integer(0), nargs="+", default=[0])
    run.add_argument(
        "--total-steps", type=integer(1), default=DEFAULT_BUDGET, help=f"control steps per run [{DEFAULT_BUDGET} = 100 episodes]"
    )
    run.add_argument("--eval-episodes", type=integer(1), default=10, help="held-out episodes per run [10]")
    run.add_argument("--scenario", default="sioux_falls")
    run.add_argument("--mode", choices=MODES, default="joint")
    run.add_argument("--greedy", action="store_true", help="argmax actions in evaluation (default: sampled, as trained)")
    run.add_argument("--horizon-s", type=integer(1), default=None, help="training episode length (s) [the scenario's]")
    run.add_argument("--batch-steps", type=integer(1), default=720, help="control steps per training iteration [720]")
    run.add_argument("--runs-dir", type=Path, default=Path("runs/leaderboard"), help="training artefacts [runs/leaderboard]")
    run.add_argument("--out", type=Path, default=Path("results/v1/leaderboard"), help="result files [results/v1/leaderboard]")
    run.add_argument("--redo", action="store_true", help="train again the (learner, seed) whose result file --out holds")
    table = sub.add_parser("table", help="only write the table from result files")
    table.add_argument("--results", type=Path, default=Path("results/v1/leaderboard"), help="third-party result files")
    table.add_argument(
        "--budget", type=integer(1), default=DEFAULT_BUDGET, help=f"the budget of the one-budget table [{DEFAULT_BUDGET}]"
    )
    for sp in (run, table):
        sp.add_argument("--md", type=Path, default=Path("results/leaderboard.md"))
        sp.add_argument("--baselines", type=Path, default=DEFAULT_BASELINES, help="a table2.json with the baselines")
        sp.add_argument("--maa2c", type=Path, nargs="*", default=list(DEFAULT_MAA2C), help="MAA2C evaluation files")
        sp.add_argument("--ablation", type=Path, default=DEFAULT_ABLATION, help="the ablation.json that trained them")
    p.set_defaults(func=run_command, command_line=None)
    return p


def run_command(ns: argparse.Namespace) -> int:
    """Run the parsed ``run``/``table`` command; prints the table."""
    from sioux_marl.experiments.third_party import TrainSpec

    if ns.leaderboard_command == "run":
        resolve(ns.scenario)  # an unknown scenario fails here, not inside the first learner's workers
        command = ns.command_line or shlex.join(["sioux-marl", *sys.argv[1:]])
        for seed in ns.seeds:
            for learner in ns.learners:
                done = result_path(ns.out, learner, ns.total_steps, seed)
                if done.is_file() and not ns.redo:  # a sweep stopped part-way goes on where it stopped
                    print(f"kept: {done} (--redo to train it again)", flush=True)
                    continue
                spec = TrainSpec(ns.scenario, ns.mode, seed, ns.total_steps, ns.batch_steps, ns.horizon_s)
                path = run_one(learner, spec, ns.runs_dir, ns.out, ns.eval_episodes, ns.greedy, command)
                print(f"written: {path}", flush=True)
    folder = ns.out if ns.leaderboard_command == "run" else ns.results
    budget = ns.total_steps if ns.leaderboard_command == "run" else ns.budget
    md = write_leaderboard(ns.md, _result_files(folder), ns.baselines, ns.maa2c, ns.ablation, budget)
    print(md.read_text())
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Add ``leaderboard`` to a subcommand set (``sioux-marl experiment``'s)."""
    add_arguments(sub.add_parser("leaderboard", help="train third-party learners and write results/leaderboard.md"))


def main(argv: Sequence[str] | None = None) -> int:
    p = add_arguments(
        argparse.ArgumentParser(prog="python -m sioux_marl.experiments.leaderboard", description=__doc__.splitlines()[0])
    )
    args = list(sys.argv[1:] if argv is None else argv)
    ns = p.parse_args(args)
    ns.command_line = shlex.join(["python", "-m", "sioux_marl.experiments.leaderboard", *args])
    try:
        return run_command(ns)
    except SiouxMarlError as exc:  # as the sioux-marl command reports it
        print(f"{p.prog}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
