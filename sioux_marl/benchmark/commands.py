"""``sioux-marl evaluate`` (registered into :mod:`sioux_marl.cli`): a benchmark tool, not the trainer's.

    sioux-marl evaluate runs/joint --episodes 10 --sampled          # a trained MAA2C run
    sioux-marl evaluate --policy baseline:max_pressure               # a baseline, in its own mode
    sioux-marl evaluate --pretrained joint                           # a policy shipped with the package
    sioux-marl evaluate --policy my_policies:make --mode signal      # any module:factory

Table 2's metrics over held-out episodes, mean ± 95% CI, printed and written as JSON and Markdown.
Policy specs and how a policy's env mode is chosen: :mod:`sioux_marl.benchmark.spec`.
"""

from __future__ import annotations

import argparse
import re
from functools import partial
from pathlib import Path

from sioux_marl.argtypes import integer
from sioux_marl.envs.config import MODES, episode_horizon


def _evaluate(ns: argparse.Namespace) -> int:
    import sioux_marl
    from sioux_marl.benchmark import eval_seeds, evaluate, markdown_table, summarise, write_report
    from sioux_marl.benchmark.spec import installed_kinds, parse, policy_kind, resolve
    from sioux_marl.errors import ConfigError

    given = [x for x in (ns.run_dir, ns.policy, ns.pretrained) if x is not None]
    if len(given) != 1:
        raise ConfigError(
            "policy", given or None, "either a run directory DIR or --policy SPEC or --pretrained NAME (one of them)"
        )
    spec = ns.policy or (f"pretrained:{ns.pretrained}" if ns.pretrained else f"maa2c:{ns.run_dir}")
    kind, target = parse(spec)
    installed = kind in installed_kinds()  # a kind's policies sample or act greedily; baselines and factories do neither
    if ns.sampled and not installed:
        raise ConfigError("sampled", True, f"only for a policy of an installed kind: {', '.join(installed_kinds())}")
    resolved = resolve(spec, mode=ns.mode, greedy=not ns.sampled)
    policy, mode = resolved.policy, resolved.mode
    scenario = ns.scenario or (getattr(policy, "scenario", None) if installed else None) or "sioux_falls"
    settings = resolved.settings | ({} if ns.horizon_s is None else {"horizon_s": ns.horizon_s})
    make_env = partial(sioux_marl.parallel_env, scenario, mode=mode, **settings)
    results = evaluate(policy, make_env, eval_seeds(ns.episodes), workers=ns.workers, progress=not ns.no_progress)
    summary = summarise(results)
    if installed:
        described = policy_kind(kind).describe(policy, target, spec, mode, scenario)
        title, label, about, out = described.title, described.label, dict(described.about), described.out
        print(f"{ns.episodes} held-out episodes ({'sampled' if ns.sampled else 'greedy'} actions), mean ± 95% CI:\n")
    else:
        title, label = f"{policy.name} ({spec}), {mode} control, {scenario}", policy.name
        about = {"policy": spec, "scenario": scenario, "mode": mode, "env_config": settings}
        out = Path("evaluations") / (re.sub(r"[^\w.+-]", "_", policy.name) + ".json")
        print(f"{ns.episodes} held-out episodes, mean ± 95% CI:\n")
    # what the episodes ran on, --horizon-s included, and the command that ran them
    about |= {"env_config": settings, "horizon_s": episode_horizon(scenario, settings), "command": ns.command_line}
    json_path, md_path = write_report(summary, ns.out or out, results, title=title, label=label, about=about)
    print(markdown_table({label: summary}))
    print(f"written: {json_path}, {md_path}")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``evaluate`` subcommand to the ``sioux-marl`` parser."""
    ev = sub.add_parser(
        "evaluate",
        help="evaluate a trained run or any policy spec on held-out seeds (Table 2's metrics)",
        description="Run full episodes of a policy on held-out seeds; print and write mean ± 95% CI. "
        "The policy: a trained MAA2C run directory DIR, --policy SPEC, or --pretrained NAME.",
    )
    ev.add_argument("run_dir", metavar="DIR", nargs="?", help="training run directory (holds checkpoint.pt)")
    ev.add_argument(
        "--policy",
        metavar="SPEC",
        help="instead of DIR: baseline:NAME, maa2c:DIR, pretrained:NAME or MODULE:FACTORY (a callable of an "
        "importable module, or of a .py file in the current directory, returning a Policy)",
    )
    ev.add_argument(
        "--pretrained",
        metavar="NAME",
        help="instead of DIR: a MAA2C policy shipped with the package (sioux-marl pretrained list), in its own env",
    )
    ev.add_argument(
        "--mode", choices=MODES, help="env mode of a MODULE:FACTORY policy that declares none [joint]; others fix their own"
    )
    ev.add_argument("--scenario", help="scenario name or folder [a run's own; otherwise sioux_falls]")
    ev.add_argument("--horizon-s", type=integer(5), help="episode length in s, a multiple of 5 [the scenario's]")
    ev.add_argument("--episodes", type=integer(1), default=10, help="episodes, seeds 10000000 + i [10]")
    how = ev.add_mutually_exclusive_group()
    how.add_argument("--greedy", action="store_true", help="MAA2C: argmax actions (the default)")
    how.add_argument("--sampled", action="store_true", help="MAA2C: sample actions from the policy")
    ev.add_argument("--workers", type=integer(1), default=1, help="episodes in parallel processes [1]")
    ev.add_argument(
        "--out",
        type=Path,
        metavar="FILE",
        help="JSON report (and a .md beside it) [DIR/evaluation.json, evaluations/pretrained_NAME.json, or "
        "evaluations/<policy name>.json]",
    )
    ev.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    ev.set_defaults(func=_evaluate)
