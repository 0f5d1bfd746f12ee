"""A full episode with uniformly random actions, printing the episode metrics.

    python examples/random_policy.py [--scenario sioux_falls] [--mode joint] [--seed 0]

The smallest complete use of the environment: reset, act for every live agent, step until the
episode is truncated, read the metrics from the infos.
"""

import argparse

import numpy as np
from tqdm import tqdm

import sioux_marl
from sioux_marl.envs.config import MODES


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="sioux_falls")
    parser.add_argument("--mode", default="joint", choices=MODES)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    env = sioux_marl.parallel_env(args.scenario, mode=args.mode)
    rng = np.random.default_rng(args.seed)
    observations, infos = env.reset(seed=args.seed)
    total_reward = 0.0
    with tqdm(total=env.config.num_steps, desc=f"{args.scenario} {args.mode} random", unit="step") as bar:
        while env.agents:
            actions = {agent: int(rng.integers(env.action_space(agent).n)) for agent in env.agents}
            observations, rewards, terminations, truncations, infos = env.step(actions)
            total_reward += sum(info["local_reward"] for info in infos.values())  # Eq. 17
            bar.update(1)
    metrics = env.episode_metrics()
    env.close()
    print(f"total local reward (Eq. 17): {total_reward:.1f}")
    for key, value in metrics.items():
        print(f"  {key:<20} {value:10.3f}")


if __name__ == "__main__":
    main()
