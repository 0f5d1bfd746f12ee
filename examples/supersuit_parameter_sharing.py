"""Parameter sharing over a SuperSuit vector env: one actor-critic network for every agent.

The env is padded (sioux_marl.integrations.padding) so that all agents share one observation and
action space; SuperSuit turns ``--num-envs`` env copies, each in its own process, into one vector
env of copies x agents sub-envs. The shared network sees the padded observation plus a one-hot of
the agent (so it can still act differently per agent) and samples only valid actions, using the
``action_mask`` in each sub-env's info. A plain advantage actor-critic update per rollout.

    pip install "sioux-marl[supersuit]"
    python examples/supersuit_parameter_sharing.py --scenario paper_example --iterations 3
"""

from __future__ import annotations

import argparse

import numpy as np
import torch
from torch import nn

from sioux_marl.integrations.supersuit import vec_env


def masks_of(infos: list[dict], n_actions: int) -> torch.Tensor:
    return torch.as_tensor(np.stack([info.get("action_mask", np.ones(n_actions, np.int8)) for info in infos]), dtype=torch.bool)


def main(argv: list[str] | None = None) -> dict[str, float]:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="paper_example")
    p.add_argument("--mode", default="joint")
    p.add_argument("--horizon-s", type=int, default=300)
    p.add_argument("--num-envs", type=int, default=2, help="env copies, each in its own process")
    p.add_argument("--iterations", type=int, default=3)
    p.add_argument("--rollout", type=int, default=20, help="vector steps per update")
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args(argv)
    torch.manual_seed(args.seed)

    venv = vec_env(args.scenario, args.mode, num_envs=args.num_envs, horizon_s=args.horizon_s)
    try:
        n_sub, obs_dim, n_actions = venv.num_envs, venv.observation_space.shape[0], int(venv.action_space.n)
        n_agents = n_sub // args.num_envs
        agent_id = torch.eye(n_agents).repeat(args.num_envs, 1)  # sub-env k * n_agents + j is agent j
        net = nn.Sequential(nn.Linear(obs_dim + n_agents, 64), nn.Tanh(), nn.Linear(64, n_actions + 1))
        optim = torch.optim.Adam(net.parameters(), lr=1e-3)
        obs, infos = venv.reset(seed=args.seed)
        stats: dict[str, float] = {}
        for it in range(args.iterations):
            logps, values, rewards, dones, entropies = [], [], [], [], []
            for _ in range(args.rollout):
                out = net(torch.cat([torch.as_tensor(obs), agent_id], dim=1))
                logits = out[:, :n_actions].masked_fill(~masks_of(infos, n_actions), -1e9)  # valid actions only
                dist = torch.distributions.Categorical(logits=logits)
                action = dist.sample()
                obs, reward, term, trunc, infos = venv.step(action.numpy())
                logps.append(dist.log_prob(action))
                entropies.append(dist.entropy())
                values.append(out[:, n_actions])
                rewards.append(torch.as_tensor(reward, dtype=torch.float32))
                dones.append(torch.as_tensor(term | trunc, dtype=torch.float32))
            with torch.no_grad():  # bootstrap from the last observation (auto-reset after an episode)
                ret = net(torch.cat([torch.as_tensor(obs), agent_id], dim=1))[:, n_actions]
            returns = []
            for r, d in zip(reversed(rewards), reversed(dones)):
                ret = r + 0.99 * ret * (1.0 - d)
                returns.append(ret)
            returns = torch.stack(returns[::-1])
            values_t, logp_t = torch.stack(values), torch.stack(logps)
            advantage = returns - values_t
            loss = -(logp_t * advantage.detach()).mean() + 0.5 * advantage.pow(2).mean() - 0.01 * torch.stack(entropies).mean()
            optim.zero_grad()
            loss.backward()
            optim.step()
            stats = {"mean_reward": torch.stack(rewards).mean().item(), "loss": loss.item()}
            print(f"iteration {it}: mean reward {stats['mean_reward']:.4f}  loss {stats['loss']:.4f}", flush=True)
        return stats
    finally:
        venv.close()  # stops the worker processes


if __name__ == "__main__":
    main()
