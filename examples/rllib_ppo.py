"""PPO on sioux_marl with RLlib: one RLModule per agent group, several env runners.

Each env runner is its own Ray worker process with its own libsumo simulation. The same script
runs on a laptop (a local Ray is started) or on a cluster (``--address auto`` on a cluster node,
``--address ray://head:10001`` from outside; sioux_marl must be installed on every node).

    pip install "sioux-marl[rllib]"
    python examples/rllib_ppo.py --scenario paper_example --iterations 2 --num-env-runners 2
"""

from __future__ import annotations

import argparse

import ray

from sioux_marl.integrations.rllib import ppo_config


def main(argv: list[str] | None = None) -> list[dict]:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--address", default=None, help="Ray cluster address ('auto', 'ray://host:10001'); default: start a local Ray")
    p.add_argument("--num-cpus", type=int, default=None, help="CPUs of the local Ray (ignored with --address)")
    p.add_argument("--scenario", default="paper_example")
    p.add_argument("--mode", default="joint")
    p.add_argument("--group-by", default="prefix", choices=["prefix", "agent", "all"], help="agents sharing one RLModule")
    p.add_argument("--horizon-s", type=int, default=300)
    p.add_argument("--num-env-runners", type=int, default=2)
    p.add_argument("--iterations", type=int, default=2)
    p.add_argument("--train-batch-size", type=int, default=120, help="env steps per training iteration")
    args = p.parse_args(argv)

    started = not ray.is_initialized()  # e.g. a notebook that already called ray.init()
    if started:
        ray.init(address=args.address, num_cpus=None if args.address else args.num_cpus)
    try:
        config = (
            ppo_config(
                args.scenario, args.mode, group_by=args.group_by, num_env_runners=args.num_env_runners, horizon_s=args.horizon_s
            )
            # Fragments split the batch over the runners, so each iteration samples every runner.
            .env_runners(rollout_fragment_length=max(1, args.train_batch_size // max(1, args.num_env_runners)))
            .training(
                train_batch_size_per_learner=args.train_batch_size,
                minibatch_size=max(1, args.train_batch_size // 2),
                num_epochs=2,
                lr=3e-4,
            )
        )
        algo = config.build_algo()
        results = []
        for i in range(args.iterations):
            r = algo.train()
            runners = r.get("env_runners", {})
            print(
                f"iteration {i}: env steps {runners.get('num_env_steps_sampled_lifetime', 0)}  "
                f"episode return mean {runners.get('episode_return_mean', float('nan')):.3f}",
                flush=True,
            )
            results.append(r)
        algo.stop()
        return results
    finally:
        if started:
            ray.shutdown()  # never leave Ray processes behind


if __name__ == "__main__":
    main()
