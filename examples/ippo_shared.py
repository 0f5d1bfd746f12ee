"""Independent PPO with one network per agent kind, in one file to read top to bottom and fork.

    python examples/ippo_shared.py --scenario paper_example --episodes 30 --horizon-s 300
    python examples/ippo_shared.py --scenario sioux_falls --episodes 100 --out runs/ippo_shared.csv

Every signal agent acts with one shared policy-and-value network, every routing agent with
another (parameter sharing per kind); each agent's observation is zero-padded to its kind's widest
and followed by a one-hot of the agent, and actions beyond an agent's own are masked. After each
episode: generalised advantage estimation over the episode, then ``--epochs`` PPO epochs over it.
Only the public API is used: ``sioux_marl.parallel_env``, the env's spaces and ``agent_kinds``,
``sioux_marl.integrations.pad_kind`` and the benchmark protocol for the held-out score at the end.
The printed lines are one per episode: Eq. 17's total reward (the sum of raw local rewards) and
the vehicles that arrived; the CSV (``--out``) holds the same.
"""

from __future__ import annotations

import argparse
import csv
from dataclasses import dataclass
from functools import partial

import numpy as np
import torch
from torch import nn

import sioux_marl
from sioux_marl.benchmark import eval_seeds, evaluate, summarise
from sioux_marl.integrations import pad_kind


@dataclass
class Args:
    scenario: str = "paper_example"
    mode: str = "joint"
    horizon_s: int = 300  # seconds per episode (control steps = horizon / 5)
    episodes: int = 30  # training episodes (seeds 0, 1, ...; the held-out ones are 10**7 + i)
    seed: int = 0  # torch's seed
    lr: float = 3e-4
    gamma: float = 0.99
    gae_lambda: float = 0.95
    clip: float = 0.2  # PPO's ratio clip
    epochs: int = 4  # PPO epochs per episode
    minibatches: int = 4
    entropy: float = 0.01
    value_coef: float = 0.5
    hidden: int = 64
    eval_episodes: int = 2
    out: str | None = None  # a CSV of the training curve


class KindNet(nn.Module):
    """Policy logits and a value for every agent of one kind from its padded observation + one-hot id."""

    def __init__(self, width: int, n_agents: int, n_actions: int, hidden: int):
        super().__init__()
        self.body = nn.Sequential(nn.Linear(width + n_agents, hidden), nn.Tanh(), nn.Linear(hidden, hidden), nn.Tanh())
        self.pi, self.v = nn.Linear(hidden, n_actions), nn.Linear(hidden, 1)
        self.ids = torch.eye(n_agents)

    def forward(self, obs: torch.Tensor, mask: torch.Tensor) -> tuple[torch.distributions.Categorical, torch.Tensor]:
        ids = self.ids.expand(*obs.shape[:-1], -1)  # obs: (..., n_agents, width)
        h = self.body(torch.cat([obs, ids], dim=-1))
        logits = self.pi(h).masked_fill(~mask, -1e9)  # an agent never picks another agent's extra actions
        return torch.distributions.Categorical(logits=logits), self.v(h).squeeze(-1)


class Learner:
    """The two kinds' nets and what their rollouts need: members, masks, the optimiser."""

    def __init__(self, env, args: Args):
        obs, _ = env.reset(seed=0)
        self.kinds = {}
        for kind in sorted(set(env.agent_kinds.values())):
            members, padded = pad_kind(env, obs, kind)
            n = [env.action_space(a).n for a in members]
            mask = torch.tensor([[j < k for j in range(max(n))] for k in n])
            self.kinds[kind] = (members, KindNet(padded.shape[1], len(members), max(n), args.hidden), mask)
        params = [p for _, net, _ in self.kinds.values() for p in net.parameters()]
        self.optimizer = torch.optim.Adam(params, lr=args.lr, eps=1e-5)

    def act(self, env, obs: dict, greedy: bool = False) -> tuple[dict, dict]:
        """Actions for every agent, and per kind (obs, actions, log-probs, values) for the update."""
        actions, record = {}, {}
        with torch.no_grad():
            for kind, (members, net, mask) in self.kinds.items():
                x = torch.from_numpy(pad_kind(env, obs, kind)[1])
                dist, value = net(x, mask)
                a = dist.probs.argmax(-1) if greedy else dist.sample()
                actions.update({m: int(v) for m, v in zip(members, a)})
                record[kind] = (x, a, dist.log_prob(a), value)
        return actions, record


def run_episode(env, learner: Learner, seed: int) -> tuple[dict, float, float]:
    """One episode; per kind the stacked (obs, actions, log-probs, values, rewards), its Eq. 17 total and arrivals."""
    obs, _ = env.reset(seed=seed)
    steps: dict[str, list] = {kind: [] for kind in learner.kinds}
    total = 0.0
    while env.agents:
        actions, record = learner.act(env, obs)
        obs, rewards, _, _, infos = env.step(actions)
        total += sum(info["local_reward"] for info in infos.values())
        for kind, (members, _, _) in learner.kinds.items():
            steps[kind].append((*record[kind], torch.tensor([rewards[m] for m in members], dtype=torch.float32)))
    batch = {kind: [torch.stack(column) for column in zip(*rows)] for kind, rows in steps.items()}
    return batch, total, float(env.episode_metrics()["arrived"])


def advantages(rewards: torch.Tensor, values: torch.Tensor, args: Args) -> tuple[torch.Tensor, torch.Tensor]:
    """GAE over one episode, (T, agents); the time-limit end bootstraps with the last value."""
    adv = torch.zeros_like(rewards)
    last = torch.zeros(rewards.shape[1])
    next_value = values[-1]  # truncated, not terminated: the traffic goes on
    for t in reversed(range(len(rewards))):
        delta = rewards[t] + args.gamma * next_value - values[t]
        last = delta + args.gamma * args.gae_lambda * last
        adv[t], next_value = last, values[t]
    return adv, adv + values


def update(learner: Learner, batch: dict, args: Args) -> None:
    """PPO's clipped objective, value loss and entropy bonus over the episode, in minibatches of steps."""
    prepared = {}
    for kind, (obs, act, logp, value, reward) in batch.items():
        adv, ret = advantages(reward, value, args)
        prepared[kind] = (obs, act, logp, (adv - adv.mean()) / (adv.std() + 1e-8), ret)
    steps = len(next(iter(batch.values()))[0])
    for _ in range(args.epochs):
        for idx in np.array_split(np.random.permutation(steps), args.minibatches):
            loss = torch.zeros(())
            for kind, (obs, act, logp, adv, ret) in prepared.items():
                _, net, mask = learner.kinds[kind]
                dist, value = net(obs[idx], mask)
                ratio = (dist.log_prob(act[idx]) - logp[idx]).exp()
                clipped = torch.clamp(ratio, 1 - args.clip, 1 + args.clip)
                policy_loss = -torch.min(ratio * adv[idx], clipped * adv[idx]).mean()
                value_loss = (value - ret[idx]).pow(2).mean()
                loss = loss + policy_loss + args.value_coef * value_loss - args.entropy * dist.entropy().mean()
            learner.optimizer.zero_grad()
            loss.backward()
            nn.utils.clip_grad_norm_([p for _, net, _ in learner.kinds.values() for p in net.parameters()], 0.5)
            learner.optimizer.step()


class GreedyPolicy:
    """The trained nets as a benchmark Policy (``name``, ``reset``, ``act``)."""

    name = "ippo_shared"

    def __init__(self, learner: Learner):
        self.learner = learner

    def reset(self, env, seed: int) -> None:
        pass

    def act(self, observations: dict, env) -> dict:
        return self.learner.act(env, observations, greedy=True)[0]


def main(args: Args) -> list[dict]:
    torch.manual_seed(args.seed)
    np.random.seed(args.seed)
    torch.set_num_threads(1)
    make_env = partial(sioux_marl.parallel_env, args.scenario, mode=args.mode, horizon_s=args.horizon_s)
    env = make_env()
    learner = Learner(env, args)
    curve = []
    for episode in range(args.episodes):
        batch, total, arrived = run_episode(env, learner, seed=episode)
        update(learner, batch, args)
        curve.append({"episode": episode, "total_reward": total, "arrived": arrived})
        print(f"episode {episode}: total reward {total:.1f}, arrived {arrived:.0f}", flush=True)
    env.close()
    held_out = summarise(evaluate(GreedyPolicy(learner), make_env, eval_seeds(args.eval_episodes)))
    print(f"held-out ({args.eval_episodes} episodes, greedy): arrived {held_out['arrived']['mean']:.1f}")
    if args.out:
        with open(args.out, "w", newline="") as fh:
            writer = csv.DictWriter(fh, ["episode", "total_reward", "arrived"], lineterminator="\n")
            writer.writeheader()
            writer.writerows(curve)
    return curve


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name, default in vars(Args()).items():
        parser.add_argument(f"--{name.replace('_', '-')}", type=type(default) if default is not None else str, default=default)
    main(Args(**vars(parser.parse_args())))
