"""Train MAA2C signal and routing agents on Sioux Falls, then compare them on held-out seeds with
the fixed-time plan, max-pressure and the shipped joint policy (full budget, seed 0).

    python examples/train_maa2c.py                          # short demo: 10 episodes, 2 envs
    python examples/train_maa2c.py --total-steps 500000     # the paper's budget (695 episodes)
    python examples/train_maa2c.py --resume runs/maa2c_demo --total-steps 14400   # continue it
    python examples/train_maa2c.py --overwrite              # start the demo over in the same folder

Everything lands in the run directory (``--out``, default ``runs/maa2c_demo``): ``args.json``,
``progress.csv`` (one row per episode: Eq. 17 total reward, each agent's reward, arrived vehicles,
delay, speed, queue), ``checkpoint.pt``, ``tb/`` (if tensorboard is installed), the evaluation
as ``evaluation.json`` and ``evaluation.md``, and the comparison as ``comparison.md`` and
``comparison.png``. The same from the command line: ``sioux-marl train --out DIR``, then
``sioux-marl evaluate DIR`` and ``sioux-marl evaluate --policy baseline:max_pressure``.
The protocol (seeds, metrics, intervals): docs/benchmark.md.
"""

from __future__ import annotations

import argparse
import dataclasses
from functools import partial

import sioux_marl
from sioux_marl.agents.maa2c import Args, load_policy, train
from sioux_marl.benchmark import eval_seeds, evaluate, markdown_table, summarise, write_report
from sioux_marl.benchmark.spec import resolve
from sioux_marl.envs.config import MODES
from sioux_marl.errors import SiouxMarlError
from sioux_marl.experiments import plots

BESIDE = {
    "fixed-time plan": "baseline:fixed_time",
    "max-pressure": "baseline:max_pressure",
    "shipped joint policy": "pretrained:joint",  # load_pretrained("joint"): Table 2's full-budget run, seed 0
}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--mode", default="joint", choices=MODES)
    p.add_argument("--total-steps", type=int, default=10 * 720, help="control steps, summed over envs [7200: 10 episodes]")
    p.add_argument("--n-envs", type=int, default=2, help="envs in parallel worker processes [2]")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--device", default="cpu", help="torch device of the nets: cpu, or cuda with a CUDA build of torch [cpu]")
    p.add_argument("--out", default="runs/maa2c_demo")
    p.add_argument("--resume", metavar="DIR", help="continue this run directory instead of starting a new one")
    p.add_argument("--overwrite", action="store_true", help="replace the run already in --out (otherwise refused)")
    p.add_argument("--eval-episodes", type=int, default=2, help="held-out evaluation episodes [2; the paper: 10]")
    # A demo's policy is still exploring: its argmax locks signals on one phase and jams the network,
    # so the demo samples; after the paper's budget, compare with --greedy.
    p.add_argument("--greedy", action="store_true", help="evaluate with argmax instead of sampled actions")
    a = p.parse_args()

    # 1. Train. Every other setting is the paper's (Table B.3); see `Args` for all of them.
    if a.resume:
        args = dataclasses.replace(Args.load(a.resume), resume=a.resume, total_steps=a.total_steps)
    else:
        args = Args(
            scenario="sioux_falls",
            mode=a.mode,
            total_steps=a.total_steps,
            n_envs=a.n_envs,
            seed=a.seed,
            device=a.device,
            out=a.out,
            checkpoint_every=10,
            overwrite=a.overwrite,
        )
    run_dir = train(args)

    # 2. Evaluate the trained policy on held-out seeds (never used in training), one episode each.
    seeds = eval_seeds(a.eval_episodes)
    workers = min(2, a.eval_episodes)
    policy = load_policy(run_dir, greedy=a.greedy)
    make_env = partial(sioux_marl.parallel_env, args.scenario, mode=args.mode, **args.env_config())
    results = evaluate(policy, make_env, seeds, workers=workers, progress=True)
    how = "greedy" if a.greedy else "sampled"
    label = f"maa2c {args.mode} (this demo, {how})"
    table = {label: summarise(results)}
    write_report(
        table[label],
        run_dir / "evaluation.json",
        results,
        title=f"MAA2C ({how}), {args.mode} control, {args.scenario}",
        label=f"maa2c {args.mode}",
        scenario=args.scenario,
    )

    # 3. The same episodes under other policies, each in the env mode it needs.
    for name, spec in BESIDE.items():
        other = resolve(spec, greedy=a.greedy)
        make_env = partial(sioux_marl.parallel_env, args.scenario, mode=other.mode, **other.settings)
        table[name] = summarise(evaluate(other.policy, make_env, seeds, workers=workers))

    title = f"{args.scenario}, {len(seeds)} held-out episodes (seeds {seeds[0]}..{seeds[-1]}; Table 2 uses 10), mean ± 95% CI"
    (run_dir / "comparison.md").write_text(f"## {title}\n\n{markdown_table(table)}")
    print(f"\n{title}:\n\n{markdown_table(table)}")
    try:
        plots.bars_with_ci(
            {k: {m: (v["mean"], v["ci95"] or 0.0) for m, v in s.items()} for k, s in table.items()},
            run_dir / "comparison.png",
            f"{args.scenario}: {len(seeds)} held-out episodes, mean ± 95% CI",
        )
    except SiouxMarlError as exc:  # matplotlib is an extra: the table above stands without the figure
        print(f"no comparison.png: {exc}")
    print(f"run directory: {run_dir}/ (progress.csv, checkpoint.pt, evaluation.md, comparison.md, comparison.png)")


if __name__ == "__main__":
    main()
