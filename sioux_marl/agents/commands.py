"""``sioux-marl train`` and ``sioux-marl evaluate`` (registered into :mod:`sioux_marl.cli`).

    sioux-marl train --scenario sioux_falls --mode joint --total-steps 500000 --seed 0 --out runs/joint
    sioux-marl train --resume runs/joint --total-steps 600000     # continue, here for longer
    sioux-marl evaluate runs/joint --episodes 10 --greedy         # Table 2's metrics, 95% CIs

Bad values exit with status 2: argparse's own errors, or the package's ConfigError (printed by
:func:`sioux_marl.cli.main`), e.g. ``train --out`` onto a directory that holds a run, without
``--resume`` or ``--overwrite``, or a run file that is unreadable. SIGTERM or SIGINT stop ``train``
at the end of its current round of episodes with a checkpoint: it prints how to resume and exits 0
(a second signal stops it at once, status 130, losing the work since the last checkpoint).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from functools import partial
from pathlib import Path

from sioux_marl.agents import PRECISIONS
from sioux_marl.envs.config import MODES


def _integer(lo: int):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if value < lo:
            raise argparse.ArgumentTypeError(f"{value} is invalid; allowed: an integer >= {lo}")
        return value

    parse.__name__ = f"integer >= {lo}"
    return parse


_NO_LIMIT = "none"  # what --step-timeout-s none parses to: None would read as "not given"


def _timeout(text: str) -> float | str:
    if text.lower() == "none":
        return _NO_LIMIT
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not 0 < value < float("inf"):
        raise argparse.ArgumentTypeError(f"{value} is invalid; allowed: a finite number > 0 (s), or none")
    return value


_timeout.__name__ = "seconds > 0 or none"


def _env_setting(text: str) -> tuple[str, object]:
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"expected KEY=VALUE, got {text!r}")
    try:
        return key, json.loads(value)
    except json.JSONDecodeError:
        return key, value


# Options of `train` that map one to one onto Args fields (None: not given, keep the Args value).
_TRAIN_OPTIONS = {
    "scenario": dict(help="bundled scenario (sioux_falls, paper_example) or a scenario folder [sioux_falls]"),
    "mode": dict(choices=MODES, help="agents to train [joint]"),
    "total_steps": dict(type=_integer(1), help="control steps to train, summed over envs [500000, the paper's]"),
    "seed": dict(type=_integer(0), help="run seed, 0-999 (initialisation, sampling, training episodes) [0]"),
    "out": dict(help="run directory [runs/maa2c]"),
    "n_envs": dict(type=_integer(1), help="envs in parallel worker processes [1]"),
    "n_steps": dict(type=_integer(1), help="control steps per batch [144]"),
    "checkpoint_every": dict(type=_integer(1), help="episodes between checkpoints [10]"),
    "horizon_s": dict(type=_integer(5), help="episode length in s, a multiple of 5 [the scenario's, 3600]"),
    "eval_episodes": dict(type=_integer(0), help="after training, evaluate on this many held-out seeds [0]"),
    "precision": dict(choices=PRECISIONS, help="training forward/backward arithmetic; bfloat16: mixed precision GEMMs [float32]"),
    "torch_threads": dict(type=_integer(0), help="the nets' intra-op threads, 0: every core [0]"),
    "device": dict(help="torch device of the nets: cpu, cuda or cuda:N (needs a CUDA build of torch) [cpu]"),
    "step_timeout_s": dict(
        type=_timeout,
        help="seconds an env worker may take per step or reset before it is taken as hung "
        "(killed, and the run restarts from its checkpoint); none: no limit [300]",
    ),
    "worker_retries": dict(type=_integer(0), help="restarts from the last checkpoint after a dead or hung env worker [3]"),
}


def _train(ns: argparse.Namespace) -> int:
    from sioux_marl.agents.maa2c import Args, train
    from sioux_marl.errors import TrainingStopped

    given = {k: None if getattr(ns, k) is _NO_LIMIT else getattr(ns, k) for k in _TRAIN_OPTIONS if getattr(ns, k) is not None}
    given.update(
        {k: getattr(ns, k) for k in ("tensorboard", "pipeline", "pin_cpus", "update_per_env") if getattr(ns, k) is not None}
    )
    if ns.env:
        given["env"] = dict(ns.env)
    if ns.resume:
        # The run's own Args, changed only where asked; train() rejects changes to run-shaping fields.
        args = dataclasses.replace(Args.load(ns.resume), resume=ns.resume, progress=not ns.no_progress, **given)
    else:
        args = Args(progress=not ns.no_progress, overwrite=ns.overwrite, **given)
    try:
        out = train(args)
    except TrainingStopped as stopped:  # a clean stop (preemption): the checkpoint is written
        print(f"sioux-marl: {stopped}", flush=True)
        return 0
    except KeyboardInterrupt:  # a second signal: no traceback, but say what stands
        print(
            f"sioux-marl: stopped at once; the work since the last checkpoint is lost: resume from it with: "
            f"sioux-marl train --resume {args.resume or args.out}",
            file=sys.stderr,
        )
        return 130
    print(f"run directory: {out} (progress.csv, checkpoint.pt{', evaluation.md' if args.eval_episodes else ''})")
    return 0


def _evaluate(ns: argparse.Namespace) -> int:
    import sioux_marl
    from sioux_marl.agents.evaluation import policy_about
    from sioux_marl.agents.maa2c import load_policy
    from sioux_marl.benchmark import eval_seeds, evaluate, markdown_table, summarise, write_report

    policy = load_policy(ns.run_dir, greedy=not ns.sampled)
    make_env = partial(sioux_marl.parallel_env, policy.scenario, mode=policy.mode, **policy.env_config)
    results = evaluate(policy, make_env, eval_seeds(ns.episodes), workers=ns.workers, progress=not ns.no_progress)
    summary = summarise(results)
    how = "sampled" if ns.sampled else "greedy"
    json_path, md_path = write_report(
        summary,
        ns.out or Path(ns.run_dir) / "evaluation.json",
        results,
        title=f"MAA2C ({how}), {policy.mode} control, {policy.scenario}",
        label=f"maa2c {policy.mode}",
        about=policy_about(policy, ns.run_dir),
    )
    print(f"{ns.episodes} held-out episodes ({how} actions), mean ± 95% CI:\n")
    print(markdown_table({f"maa2c {policy.mode}": summary}))
    print(f"written: {json_path}, {md_path}")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``train`` and ``evaluate`` subcommands to the ``sioux-marl`` parser."""
    tr = sub.add_parser(
        "train",
        help="train MAA2C agents (the paper's §4.2) and write a run directory",
        description="Train MAA2C; defaults are the paper's (Table B.3, 500 000 steps).",
    )
    for name, kw in _TRAIN_OPTIONS.items():
        tr.add_argument("--" + name.replace("_", "-"), default=None, **kw)
    start = tr.add_mutually_exclusive_group()
    start.add_argument(
        "--resume", metavar="DIR", help="continue the run in DIR from its checkpoint (other options: only those given change)"
    )
    start.add_argument(
        "--overwrite",
        action="store_true",
        help="replace the run that --out holds (its files are removed first); without it such a directory is refused",
    )
    tb = tr.add_mutually_exclusive_group()
    tb.add_argument(
        "--tensorboard", dest="tensorboard", action="store_true", default=None, help="log to OUT/tb (needs tensorboard)"
    )
    tb.add_argument("--no-tensorboard", dest="tensorboard", action="store_false", help="do not log to TensorBoard")
    tr.add_argument(
        "--no-pipeline",
        dest="pipeline",
        action="store_false",
        default=None,
        help="with --n-envs >= 2, step all envs together instead of acting for one half while the other steps",
    )
    tr.add_argument(
        "--pooled-update",
        dest="update_per_env",
        action="store_false",
        default=None,
        help="with --n-envs >= 2, one update over all envs' batches together instead of one per env's batch",
    )
    tr.add_argument(
        "--env",
        metavar="KEY=VALUE",
        action="append",
        type=_env_setting,
        help="an env setting (a parallel_env keyword; the value read as JSON where it parses), repeatable",
    )
    tr.add_argument(
        "--pin-cpus",
        dest="pin_cpus",
        action="store_true",
        default=None,
        help="pin env worker i to the i-th allowed CPU instead of letting the OS place the workers",
    )
    tr.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    tr.set_defaults(func=_train)

    ev = sub.add_parser(
        "evaluate",
        help="evaluate a trained run on held-out seeds (Table 2's metrics)",
        description="Run full episodes of a trained MAA2C policy on held-out seeds; print and write mean ± 95% CI.",
    )
    ev.add_argument("run_dir", metavar="DIR", help="training run directory (holds checkpoint.pt)")
    ev.add_argument("--episodes", type=_integer(1), default=10, help="episodes, seeds 10000000 + i [10]")
    how = ev.add_mutually_exclusive_group()
    how.add_argument("--greedy", action="store_true", help="argmax actions (the default)")
    how.add_argument("--sampled", action="store_true", help="sample actions from the policy")
    ev.add_argument("--workers", type=_integer(1), default=1, help="episodes in parallel processes [1]")
    ev.add_argument("--out", type=Path, metavar="FILE", help="JSON report (and a .md beside it) [DIR/evaluation.json]")
    ev.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    ev.set_defaults(func=_evaluate)
