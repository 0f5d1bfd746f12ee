"""``sioux-marl experiment table2 | curves | compliance | demand | ablation`` (registered into the CLI)."""

from __future__ import annotations

import argparse
from pathlib import Path

from sioux_marl.agents import PRECISIONS
from sioux_marl.argtypes import integer
from sioux_marl.envs.config import MODES
from sioux_marl.errors import ConfigError
from sioux_marl.experiments.parallel import add_parallel_args, parallel_kwargs


def _table2(ns: argparse.Namespace) -> int:
    from sioux_marl.experiments.table2 import MODES, default_baselines, table2, table2_from_evaluations

    if ns.policy and ns.from_evaluations:
        raise ConfigError("policy", dict(ns.policy), "none with --from-evaluations (it simulates nothing)")
    labels = [label for label, _ in ns.policy or ()]
    if len(set(labels)) < len(labels):
        raise ConfigError("policy", labels, "one spec per label")
    if ns.baselines_from and not ns.from_evaluations:
        raise ConfigError(
            "baselines_from", ns.baselines_from, "only with --from-evaluations (otherwise the baselines are simulated)"
        )
    trainer = {k: getattr(ns, k) for k in ("n_envs", "precision", "device") if getattr(ns, k) is not None}
    if trainer and (ns.from_evaluations or ns.no_train):
        name = next(iter(trainer))
        raise ConfigError(name, trainer[name], "only when table2 trains runs (not with --from-evaluations or --no-train)")
    if ns.from_evaluations:
        report = table2_from_evaluations(
            ns.scenario,
            Path(ns.runs_dir),
            Path(ns.out),
            ns.from_evaluations,
            seeds=ns.seeds,
            total_steps=ns.total_steps,
            greedy=not ns.sampled,
            modes=tuple(MODES if ns.modes is None else ns.modes),
            baselines_from=Path(ns.baselines_from) if ns.baselines_from else None,
            baselines=ns.baselines,
            command=ns.command_line,
        )
    else:
        report = table2(
            ns.scenario,
            Path(ns.runs_dir),
            Path(ns.out),
            seeds=ns.seeds,
            total_steps=ns.total_steps,
            episodes=ns.episodes,
            baselines=default_baselines() if ns.baselines is None else ns.baselines,
            modes=tuple(MODES if ns.modes is None else ns.modes),
            policies=dict(ns.policy or ()),
            horizon_s=ns.horizon_s,
            train=not ns.no_train,
            greedy=not ns.sampled,
            trainer=trainer,
            command=ns.command_line,
            **parallel_kwargs(ns),
        )
    print((Path(ns.out) / "table2.md").read_text())
    return 0 if report else 1


def _curves(ns: argparse.Namespace) -> int:
    from sioux_marl.experiments.curves import curves

    for path in curves(Path(ns.runs_dir), Path(ns.out)):
        print(f"written: {path}")
    return 0


def _sweep(ns: argparse.Namespace) -> int:
    from sioux_marl.experiments.sweeps import sweep

    sweep(
        ns.command_name,
        ns.runs or [],
        ns.levels,
        Path(ns.out),
        scenario=ns.scenario,
        episodes=ns.episodes,
        greedy=not ns.sampled,
        policy=ns.policy,
        **parallel_kwargs(ns),
    )
    print(f"written: {Path(ns.out) / ns.command_name}.csv/.json/.png")
    return 0


def _ablation(ns: argparse.Namespace) -> int:
    from sioux_marl.experiments.ablation import ablation

    ablation(
        ns.mode,
        Path(ns.runs_dir),
        Path(ns.out),
        episodes=ns.episodes,
        seed=ns.seed,
        variants=ns.variants,
        scenario=ns.scenario,
        horizon_s=ns.horizon_s,
        train=not ns.no_train,
        window=ns.window,
        eval_episodes=ns.eval_episodes,
        n_envs=ns.n_envs,
    )
    print((Path(ns.out) / "ablation.md").read_text())
    return 0


def _labelled_spec(text: str) -> tuple[str, str]:
    label, sep, spec = text.partition("=")
    if not sep or not label.strip() or not spec:
        raise argparse.ArgumentTypeError(f"expected LABEL=SPEC, got {text!r}")
    return label.strip(), spec


_SPEC_HELP = "baseline:NAME, maa2c:DIR or MODULE:FACTORY (a callable returning a Policy; see docs/benchmark.md)"


def register(sub: argparse._SubParsersAction) -> None:
    from sioux_marl.experiments.sweeps import COMPLIANCE_LEVELS, DEMAND_SCALES

    exp = sub.add_parser("experiment", help="reproduce the paper's experiments (Table 2, Figs. 8-12)")
    cmds = exp.add_subparsers(dest="experiment", required=True)
    t2 = cmds.add_parser("table2", help="train MAA2C (3 modes x seeds) and evaluate it with the baselines")
    t2.add_argument("--scenario", default="sioux_falls")
    t2.add_argument("--runs-dir", default="results/runs", help="where the training runs live [results/runs]")
    t2.add_argument("--out", default="results/table2")
    t2.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2], help="training seeds [0 1 2]")
    t2.add_argument("--total-steps", type=integer(1), default=500_000, help="control steps per run [500000, the paper's]")
    t2.add_argument("--episodes", type=integer(1), default=10, help="held-out evaluation episodes per run/baseline [10]")
    t2.add_argument(
        "--modes",
        nargs="*",
        choices=MODES,
        default=None,
        help="MAA2C modes [all three]; give the flag alone for none (a table of the baselines)",
    )
    t2.add_argument("--baselines", nargs="*", default=None, help="baseline names [all]; give the flag alone for none")
    t2.add_argument(
        "--policy",
        metavar="LABEL=SPEC",
        action="append",
        type=_labelled_spec,
        help=f"an extra row LABEL beside the baselines and MAA2C, the policy SPEC: {_SPEC_HELP}; "
        "in the mode it declares, joint otherwise; repeatable",
    )
    t2.add_argument("--horizon-s", type=integer(1), default=None, help="episode length (s) [the scenario's]")
    t2.add_argument("--no-train", action="store_true", help="only evaluate the runs already in --runs-dir")
    t2.add_argument(
        "--n-envs", type=integer(1), help="env workers of each new training run [1]; with n > 1 give --workers 1 on 2 cores"
    )
    t2.add_argument("--precision", choices=PRECISIONS, help="training arithmetic of each new run [float32]")
    t2.add_argument("--device", help="torch device of each new run's nets: cpu, cuda or cuda:N [cpu]")
    t2.add_argument("--sampled", action="store_true", help="sample MAA2C actions instead of argmax")
    t2.add_argument(
        "--from-evaluations",
        metavar="NAME",
        help="train and simulate nothing: read each run's evaluation file NAME (what 'sioux-marl evaluate --out' wrote)",
    )
    t2.add_argument(
        "--baselines-from", metavar="CSV", help="with --from-evaluations: baseline episodes from an earlier table's episodes.csv"
    )
    add_parallel_args(t2).set_defaults(func=_table2)

    cv = cmds.add_parser("curves", help="Figs. 8-10 from the runs' progress.csv")
    cv.add_argument("--runs-dir", default="results/runs")
    cv.add_argument("--out", default="results/figures")
    cv.set_defaults(func=_curves)

    ab = cmds.add_parser("ablation", help="which change of sioux_marl_v1 moves learning: one change at a time, same budget")
    ab.add_argument("--mode", choices=MODES, default="signal")
    ab.add_argument("--episodes", type=integer(1), default=100, help="training episodes per variant [100]")
    ab.add_argument("--seed", type=int, default=0, help="run seed [0]")
    ab.add_argument("--variants", nargs="+", default=None, help="variant names [every one that changes anything in --mode]")
    ab.add_argument("--scenario", default="sioux_falls")
    ab.add_argument("--horizon-s", type=integer(1), default=None, help="episode length (s) [the scenario's]")
    ab.add_argument("--n-envs", type=integer(1), default=4, help="envs of v1's run, which every variant changes one thing of [4]")
    ab.add_argument("--window", type=integer(1), default=10, help="last episodes averaged in the table [10]")
    ab.add_argument("--runs-dir", default="runs/ablation", help="where the variants' runs live [runs/ablation]")
    ab.add_argument("--out", default="results/ablation")
    ab.add_argument("--eval-episodes", type=int, default=0, help="held-out episodes each variant's policy plays, sampled [0]")
    ab.add_argument("--no-train", action="store_true", help="only read the runs already in --runs-dir")
    ab.set_defaults(func=_ablation)

    for name, levels, what in (("compliance", COMPLIANCE_LEVELS, "Fig. 11"), ("demand", DEMAND_SCALES, "Fig. 12")):
        sw = cmds.add_parser(name, help=f"{what}: trained joint policies (or one policy spec) under varying {name}")
        who = sw.add_mutually_exclusive_group(required=True)
        who.add_argument("--runs", nargs="+", help="trained joint run directories (their episodes pooled per level)")
        who.add_argument("--policy", metavar="SPEC", help=f"instead of --runs, one policy: {_SPEC_HELP}")
        sw.add_argument("--levels", type=float, nargs="+", default=list(levels))
        sw.add_argument("--scenario", default="sioux_falls")
        sw.add_argument("--episodes", type=integer(1), default=10)
        sw.add_argument("--out", default=f"results/{'fig11' if name == 'compliance' else 'fig12'}")
        sw.add_argument("--sampled", action="store_true")
        add_parallel_args(sw).set_defaults(func=_sweep, command_name=name)

    from sioux_marl.experiments.leaderboard import register as register_leaderboard

    register_leaderboard(cmds)  # experiment leaderboard run | table
