"""``sioux-marl train`` and ``sioux-marl pretrained`` (registered into :mod:`sioux_marl.cli`;
``evaluate`` is in :mod:`sioux_marl.benchmark.commands`).

    sioux-marl train --scenario sioux_falls --mode joint --total-steps 500000 --seed 0 --out runs/joint
    sioux-marl train --resume runs/joint --total-steps 600000     # continue, here for longer
    sioux-marl pretrained list                                    # the policies shipped with the package
    sioux-marl pretrained export runs/joint --name joint          # ship a run's policy (sioux_marl.agents.pretrained)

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
from pathlib import Path

from sioux_marl.agents import PRECISIONS, maa2c_args
from sioux_marl.agents.field_docs import field_docs
from sioux_marl.argtypes import integer
from sioux_marl.envs.config import MODES

_NO_LIMIT = "none"  # what --step-timeout-s none parses to: None would read as "not given"


def _duration(text: str, or_none: bool = False) -> float:
    allowed = "a finite duration > 0: seconds, or a number with s, m or h" + (", or none" if or_none else "")
    scale = {"s": 1, "m": 60, "h": 3600}.get(text[-1:].lower(), 0) if text else 0
    try:
        value = float(text[:-1] if scale else text) * (scale or 1)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a duration; allowed: {allowed}") from None
    if not 0 < value < float("inf"):
        raise argparse.ArgumentTypeError(f"{text!r} is invalid; allowed: {allowed}")
    return value


def _timeout(text: str) -> float | str:
    return _NO_LIMIT if text.lower() == "none" else _duration(text, or_none=True)


_duration.__name__ = "duration"
_timeout.__name__ = "duration or none"


def _env_setting(text: str) -> tuple[str, object]:
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"expected KEY=VALUE, got {text!r}")
    try:
        return key, json.loads(value)
    except json.JSONDecodeError:
        return key, value


# The Args fields that `train` takes as `--field-name VALUE`, with how each value is parsed. Every
# option's help is its field's doc, so that the help and the API reference cannot drift apart.
_VALUE_OPTIONS = {
    "scenario": {},
    "mode": dict(choices=MODES),
    "total_steps": dict(type=integer(1)),
    "seed": dict(type=integer(0)),
    "out": {},
    "n_envs": dict(type=integer(1)),
    "n_steps": dict(type=integer(1)),
    "checkpoint_every": dict(type=integer(1)),
    "horizon_s": dict(type=integer(5)),
    "eval_episodes": dict(type=integer(0)),
    "precision": dict(choices=PRECISIONS),
    "torch_threads": dict(type=integer(0)),
    "device": {},
    "step_timeout_s": dict(type=_timeout, metavar="SECONDS|none"),
    "worker_retries": dict(type=integer(0)),
    "time_limit_s": dict(type=_duration, metavar="SECONDS|90m|2h"),
}
_FIELDS = dataclasses.fields(maa2c_args.Args)
_DOCS = field_docs(maa2c_args.Args)
_DEFAULTS = {f.name: f.default for f in _FIELDS if f.default is not dataclasses.MISSING}


def _help(name: str) -> str:
    return _DOCS[name].replace("%", "%%")  # argparse formats help with %


def _flag(parser, flag: str, name: str, value: object, default: object = None, doc: bool = True) -> None:
    """``flag`` sets field ``name`` to ``value``; not given, it is ``default`` (None: keep the Args value).
    ``doc``: the help adds the field's doc (the second flag of a pair leaves it to the first)."""
    text = f"{name}={value}" + (f" ({name}: {_help(name)})" if doc else "")
    parser.add_argument(flag, dest=name, action="store_const", const=value, default=default, help=text)


def _train(ns: argparse.Namespace) -> int:
    from sioux_marl.agents.checkpoints import CHECKPOINT, PREVIOUS
    from sioux_marl.agents.maa2c import Args, train
    from sioux_marl.errors import TrainingStopped

    # Every dest is an Args field; None: not given, so the Args value stands.
    given = {f.name: getattr(ns, f.name) for f in _FIELDS if getattr(ns, f.name, None) is not None}
    if given.get("step_timeout_s") is _NO_LIMIT:
        given["step_timeout_s"] = None
    if "env" in given:
        given["env"] = dict(given["env"])
    # A resumed run keeps its own Args but where asked; train() rejects changes to run-shaping fields.
    args = dataclasses.replace(Args.load(ns.resume), **given) if ns.resume else Args(**given)
    try:
        out = train(args)
    except TrainingStopped as stopped:  # a clean stop (preemption): the checkpoint is written
        print(f"sioux-marl: {stopped}", flush=True)
        return 0
    except KeyboardInterrupt:  # a second signal: no traceback, but say what stands
        run = Path(args.resume or args.out)
        if (run / CHECKPOINT).is_file() or (run / PREVIOUS).is_file():
            stands = f"the work since the last checkpoint is lost: resume from it with: sioux-marl train --resume {run}"
        else:
            stands = f"no checkpoint had been written yet, so there is nothing to resume: start anew with --overwrite --out {run}"
        print(f"sioux-marl: stopped at once; {stands}", file=sys.stderr)
        return 130
    print(f"run directory: {out} (progress.csv, checkpoint.pt{', evaluation.md' if args.eval_episodes else ''})")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``train`` subcommand to the ``sioux-marl`` parser."""
    tr = sub.add_parser(
        "train",
        help="train MAA2C agents (the paper's §4.2) and write a run directory",
        description="Train MAA2C; defaults are the paper's (Table B.3, 500 000 steps). Each option sets the Args "
        "field of its name; with --resume, only the options given change the run's own settings.",
    )
    for name, kw in _VALUE_OPTIONS.items():
        tr.add_argument("--" + name.replace("_", "-"), default=None, help=f"{_help(name)} [{_DEFAULTS[name]}]", **kw)
    start = tr.add_mutually_exclusive_group()
    start.add_argument("--resume", metavar="DIR", help=_help("resume"))
    _flag(start, "--overwrite", "overwrite", True)
    tb = tr.add_mutually_exclusive_group()
    _flag(tb, "--tensorboard", "tensorboard", True)
    _flag(tb, "--no-tensorboard", "tensorboard", False, doc=False)
    _flag(tr, "--no-pipeline", "pipeline", False)
    _flag(tr, "--pooled-update", "update_per_env", False)
    _flag(tr, "--pin-cpus", "pin_cpus", True)
    _flag(tr, "--no-progress", "progress", False, default=True)  # a resume shows the bar unless told not to
    tr.add_argument(
        "--env",
        metavar="KEY=VALUE",
        action="append",
        type=_env_setting,
        help="one env setting, repeatable; VALUE is read as JSON where it parses. " + _help("env"),
    )
    tr.set_defaults(func=_train)


def _pretrained_list(ns: argparse.Namespace) -> int:
    from sioux_marl.agents.pretrained import available, default_root, read_about
    from sioux_marl.errors import PretrainedError

    root = ns.root or default_root()
    names = available(root)
    if not names:
        print(f"no pretrained policies in {root}")
    bad = 0
    for name in names:  # one bad folder is reported, and the others still listed
        try:
            about = read_about(Path(root) / name)
            episode = about["figure"]["episode"]
            line = (
                f"{name}: {about['mode']} control of {about['scenario']}, {about['trained_steps']} control steps; held-out "
                f"episode 0: total reward {episode['total_reward']:.1f}, arrived {episode['arrived']:g}"
            )
        except PretrainedError as exc:
            bad += 1
            print(f"{name}: unusable: {exc}", file=sys.stderr)
        except (KeyError, TypeError, ValueError) as exc:
            bad += 1
            print(f"{name}: unusable: {Path(root) / name}/about.json has no usable figure ({exc!r})", file=sys.stderr)
        else:
            print(line)
    return 1 if bad else 0


def _pretrained_export(ns: argparse.Namespace) -> int:
    from sioux_marl.agents.pretrained import export_pretrained, read_about

    print(f"exporting the policy of {ns.run_dir} and playing held-out episode 0 from the exported files ...", flush=True)
    folder = export_pretrained(ns.run_dir, ns.name, root=ns.root, overwrite=ns.overwrite)
    about = read_about(folder)
    print(f"written: {folder}/ ({about['weights']['parameters']} parameters as {about['weights']['dtype']})")
    print(f"figure (held-out episode 0, greedy): {json.dumps(about['figure']['episode'])}")
    return 0


def register_pretrained(sub: argparse._SubParsersAction) -> None:
    """Add the ``pretrained`` subcommand (``list``, ``export``) to the ``sioux-marl`` parser."""
    pre = sub.add_parser("pretrained", help="list the MAA2C policies shipped with the package, or export a run's policy")
    actions = pre.add_subparsers(dest="action", required=True)
    ls = actions.add_parser("list", help="the shipped policies, with what they control and their figure")
    ex = actions.add_parser(
        "export",
        help="write a run's policy nets (float16) and about.json, with its figure: held-out episode 0 played from them",
    )
    ex.add_argument("run_dir", metavar="RUN_DIR", help="training run directory (holds checkpoint.pt)")
    ex.add_argument("--name", required=True, help="the policy's name (sioux-marl evaluate --pretrained NAME)")
    ex.add_argument("--overwrite", action="store_true", help="replace a policy of that name")
    for parser, func in ((ls, _pretrained_list), (ex, _pretrained_export)):
        parser.add_argument("--root", type=Path, help="folder of policies [the package's assets/pretrained/]")
        parser.set_defaults(func=func)


def _runs(ns: argparse.Namespace) -> int:
    from sioux_marl.agents.runs_status import find_runs, run_status, status_lines
    from sioux_marl.errors import ConfigError

    statuses, bad = [], 0
    for run in find_runs(ns.paths):
        try:
            statuses.append(run_status(run, window=ns.window))
        except ConfigError as exc:  # one unreadable run is named, and the others still reported
            bad += 1
            print(f"{run}: unusable: {exc}", file=sys.stderr)
    if ns.json:
        print(json.dumps(statuses, indent=2))
    else:
        print("\n".join(status_lines(statuses, window=ns.window)) if statuses else "no usable run")
    return 1 if bad else 0


def register_runs(sub: argparse._SubParsersAction) -> None:
    """Add the ``runs`` subcommand (where training runs stand) to the ``sioux-marl`` parser."""
    from sioux_marl.agents.runs_status import WINDOW

    runs = sub.add_parser(
        "runs",
        help="where training runs stand: progress, checkpoint, pace, time left, and what to run next",
        description="Report training run directories, read only (nothing is written or locked): whether a "
        "process trains each now, its control steps against total_steps, the episode its checkpoint resumes "
        "from (checked as --resume checks it), the pace and arrivals of its last episodes, its evaluations.",
    )
    runs.add_argument("paths", nargs="+", metavar="PATH", help="a run directory, or a folder of run directories")
    runs.add_argument("--window", type=integer(1), default=WINDOW, help=f"episodes the pace is taken over [{WINDOW}]")
    runs.add_argument("--json", action="store_true", help="print every field as JSON")
    runs.set_defaults(func=_runs)
