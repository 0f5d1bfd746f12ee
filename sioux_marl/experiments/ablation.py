"""Which change of sioux_marl_v1 moves learning: the same training budget, one change at a time.

    sioux-marl experiment ablation --mode signal --episodes 100 --runs-dir runs/ablation --out results/ablation

Each variant is sioux_marl_v1's MAA2C run (``--n-envs`` envs, 4 unless given; one update per env's
batch, the authors' phase programs, shared rewards over the receiver's factor) with one thing put
back as sioux_marl_v0 had it (:data:`VARIANTS`). A variant that changes nothing in a setting is
left out of it: with one agent type (signal or routing mode) every agent has the same reward
factor, so the order of sharing and normalising changes no reward (``source`` only matters in
joint mode); with one env, pooled updates and ``n1`` are v1 itself.

Runs already complete in ``--runs-dir`` are reused (``--no-train``: only those), provided they
were trained with the variant's settings (the fields a resume keeps and the thread count may
differ; a scenario counts by its content,
:func:`~sioux_marl.scenario.identity.same_task`); another run there is a
:class:`~sioux_marl.errors.ConfigError` naming the fields. Written to
``--out``: ``ablation.csv`` (per variant and episode: arrived, delay, entropy over the uniform
policy's, wall time), ``ablation.md`` / ``ablation.json`` (the last ``--window`` episodes' means,
the updates made and the run's wall time, with its ratio to v1's) and ``ablation.png``. With
``--eval-episodes N`` each variant's policy also plays the first N held-out episodes with sampled
actions (as it trained), written as ``evaluations/<variant>_sampled.json`` (reused when there)
and reported with their 95 % CIs.
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

import sioux_marl
from sioux_marl.agents.maa2c_args import RESUMABLE, Args
from sioux_marl.benchmark.stats import markdown_table
from sioux_marl.envs.config import MODES, EnvConfig, episode_horizon
from sioux_marl.errors import ConfigError
from sioux_marl.experiments import plots
from sioux_marl.experiments.curves import read_progress
from sioux_marl.scenario.identity import env_identity, require_same_task, same_task
from sioux_marl.scenario.scenario_json import resolve


@dataclass(frozen=True)
class Variant:
    label: str
    changes: dict[str, Any] = field(default_factory=dict)  # Args fields
    phase_design: str | None = None  # the scenario rebuilt with this design
    modes: tuple[str, ...] = MODES  # where it changes anything
    min_envs: int = 1  # fewer envs in the base run make it v1 itself


VARIANTS = {
    "v1": Variant("sioux_marl_v1"),
    "pooled": Variant("one update over the envs' batches (v0)", {"update_per_env": False}, min_envs=2),
    "n1": Variant("one env (the paper's schedule)", {"n_envs": 1}, min_envs=2),
    "exclusive": Variant("each movement green in one phase (v0 network)", phase_design="exclusive"),
    "source": Variant("shares normalised by the sender's factor (v0)", {"env": {"reward_norm_by": "source"}}, modes=("joint",)),
}
# How a run was made, not what it learned: a reused run may differ from its variant's in these.
HOW_RUN = (*RESUMABLE, "torch_threads")
SERIES = (("arrived", "arrived (veh)"), ("average_delay_s", "average delay (s)"), ("entropy_ratio", "entropy / uniform"))


def run_args(
    name: str, mode: str, episodes: int, seed: int, runs: Path, scenario: str, horizon_s: int | None = None, n_envs: int = 4
) -> Args:
    """The Args of variant ``name``: v1's run of ``episodes`` episodes on ``n_envs`` envs with the variant's change."""
    base = Args(
        scenario=scenario,
        mode=mode,
        seed=seed,
        n_envs=n_envs,
        horizon_s=horizon_s,
        progress=True,
        tensorboard=False,
        out=str(runs / name),
    )
    args = replace(base, **VARIANTS[name].changes)
    return replace(args, total_steps=episodes * steps_per_episode(args))


def steps_per_episode(args: Args) -> int:
    """Control steps of one of the run's episodes (from its settings and scenario.json: no env is built)."""
    config = EnvConfig.from_kwargs(mode=args.mode, **args.env_config())
    return episode_horizon(args.scenario, args.env_config()) // config.control_step_s


def variant_scenario(name: str, scenario: str, runs: Path) -> str:
    """The scenario a variant trains on: the given one, or a rebuild of it with another phase design."""
    design = VARIANTS[name].phase_design
    if design is None:
        return scenario
    from sioux_marl.scenario.build import build

    out = runs / f"scenario_{design}"
    if not (out / "scenario.json").is_file():
        build(resolve(scenario), out, design)
    return str(out)


def uniform_entropy(scenario: str, mode: str) -> float:
    """The entropy a uniform policy has, averaged over agents as progress.csv's ``entropy`` is."""
    env = sioux_marl.parallel_env(scenario, mode=mode)
    return float(np.mean([math.log(env.action_space(a).n) for a in env.possible_agents]))


def ablation(
    mode: str,
    runs: Path,
    out: Path,
    *,
    episodes: int = 100,
    seed: int = 0,
    variants: list[str] | None = None,
    scenario: str = "sioux_falls",
    horizon_s: int | None = None,
    train: bool = True,
    window: int = 10,
    eval_episodes: int = 0,
    n_envs: int = 4,
) -> dict:
    from sioux_marl.agents.maa2c import train as train_run

    unknown = sorted(set(variants or ()) - set(VARIANTS))
    if unknown:
        raise ConfigError("variants", unknown, f"names among {sorted(VARIANTS)}")
    names = [n for n in (variants or VARIANTS) if mode in VARIANTS[n].modes and n_envs >= VARIANTS[n].min_envs]
    if not names:
        raise ConfigError("variants", variants, f"variants that change anything in {mode} mode with {n_envs} env(s)")
    series, summary = {}, {}
    for name in names:
        args = run_args(name, mode, episodes, seed, runs, scenario, horizon_s, n_envs)
        args = replace(args, scenario=variant_scenario(name, scenario, runs))
        run = Path(args.out)
        if (run / "args.json").is_file():
            theirs = Args.load(run)
            other = theirs.differs(args, ignore=(*HOW_RUN, "scenario"))
            if not same_task(theirs.scenario, args.scenario):
                other.append("scenario")
            if other:
                raise ConfigError("runs_dir", str(run), f"the {name} variant's run (it differs in {other})")
        logged = read_progress(run) if (run / "progress.csv").is_file() else []
        if len(logged) < episodes:
            if not train:
                raise ConfigError(
                    "runs_dir", str(run), f"a run of {episodes} episodes (it has {len(logged)}); train it or drop --no-train"
                )
            resume = (run / "checkpoint.pt").is_file()
            # Nothing checkpointed: what a run killed before its first checkpoint left is started over.
            train_run(replace(args, resume=str(run)) if resume else replace(args, overwrite=True))
            logged = read_progress(run)
        uniform = uniform_entropy(args.scenario, mode)
        rows = [{**r, "entropy_ratio": r["entropy"] / uniform} for r in logged[:episodes]]
        series[VARIANTS[name].label] = rows
        last = rows[-window:]
        batches = -(-steps_per_episode(args) // args.n_steps)  # a reused run was checked above to have args' settings
        summary[name] = {
            "label": VARIANTS[name].label,
            "run": str(run),
            **env_identity(args.scenario, args.env_config()),
            "episodes": len(rows),
            "updates": batches * (len(rows) if args.update_per_env or args.n_envs == 1 else len(rows) // args.n_envs),
            **{f"{key}_last{window}": float(np.mean([r[key] for r in last])) for key, _ in SERIES},
            "arrived_sd_last": float(np.std([r["arrived"] for r in last], ddof=1)) if len(last) > 1 else 0.0,
            "wall_s": rows[-1]["wall_s"],
        }
        if eval_episodes:
            summary[name]["held_out"] = held_out(run, out / "evaluations" / f"{name}_sampled.json", eval_episodes)
    if "v1" in summary:
        for s in summary.values():
            s["wall_ratio_to_v1"] = s["wall_s"] / summary["v1"]["wall_s"]
    write_report(series, summary, out, mode=mode, episodes=episodes, seed=seed, window=window, n_envs=n_envs)
    return summary


def held_out(run: Path, path: Path, episodes: int) -> dict:
    """The run's policy on the first ``episodes`` held-out seeds, sampled: read from ``path``, or
    played and written there."""
    from functools import partial

    from sioux_marl.agents.evaluation import policy_about
    from sioux_marl.agents.maa2c import load_policy
    from sioux_marl.benchmark import eval_seeds, evaluate, summarise, write_report
    from sioux_marl.experiments.table2 import recorded_identity

    if path.is_file():
        report = json.loads(path.read_text())
        require_same_task(recorded_identity(report), report.get("scenario", "sioux_falls"), path, report.get("env_config"))
        if len(report["episodes"]) >= episodes and report.get("greedy") is False:
            return summarise(report["episodes"][:episodes])
    policy = load_policy(run, greedy=False)
    results = evaluate(
        policy, partial(sioux_marl.parallel_env, policy.scenario, mode=policy.mode, **policy.env_config), eval_seeds(episodes)
    )
    write_report(
        summarise(results),
        path,
        results,
        title=f"MAA2C (sampled), {policy.mode} control, {run.name}",
        label=run.name,
        about=policy_about(policy, run),
    )
    return summarise(results)


def write_report(
    series: dict, summary: dict, out: Path, *, mode: str, episodes: int, seed: int, window: int, n_envs: int
) -> None:
    out.mkdir(parents=True, exist_ok=True)
    keys = ["episode", *(k for k, _ in SERIES), "wall_s"]
    with (out / "ablation.csv").open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["variant", *keys])
        for name, s in summary.items():
            w.writerows([name, *(f"{r[k]:.6g}" for k in keys)] for r in series[s["label"]])
    (out / "ablation.json").write_text(
        json.dumps(
            {"mode": mode, "episodes": episodes, "seed": seed, "n_envs": n_envs, "window": window, "variants": summary}, indent=2
        )
    )
    head = (
        f"| variant | updates | arrived (last {window}) | delay s (last {window}) | entropy / uniform (last {window}) "
        "| wall (min) | wall / v1 |\n|---|---|---|---|---|---|---|\n"
    )
    lines = [
        f"| {s['label']} | {s['updates']} | {s[f'arrived_last{window}']:.0f} ± {s['arrived_sd_last']:.0f} "
        f"| {s[f'average_delay_s_last{window}']:.1f} | {s[f'entropy_ratio_last{window}']:.3f} | {s['wall_s'] / 60:.1f} "
        f"| {s.get('wall_ratio_to_v1', float('nan')):.2f} |"
        for s in summary.values()
    ]
    note = (
        f"{mode} control, {episodes} training episodes per variant, run seed {seed}, v1's run on {n_envs} env(s); "
        f"means of the last {window} training "
        f"episodes (± their sd), sampled actions as in training.\n\n"
    )
    text = f"## Ablation, {mode} control\n\n{note}{head}" + "\n".join(lines) + "\n"
    evaluated = {s["label"]: s["held_out"] for s in summary.values() if "held_out" in s}
    if evaluated:
        n = next(iter(evaluated.values()))["arrived"]["n"]
        text += (
            f"\nThe same policies on {n} held-out episodes (seeds 10 000 000 + i), sampled actions, mean ± 95 % CI:\n\n"
            + markdown_table(evaluated)
        )
    (out / "ablation.md").write_text(text)
    plots.curves(series, list(SERIES), out / "ablation.png", f"One change at a time, {mode} control", smooth=10)
