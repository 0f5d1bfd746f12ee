"""MAPPO (or IPPO) on sioux_marl with TorchRL's own modules, collector, GAE and PPO loss.

One policy network per agent group (``signal``, ``route``; parameters shared within a group),
masked categorical actions (the groups are padded, see sioux_marl.integrations.torchrl), and a
critic per group that is centralised over the group's observations (MAPPO) or not (``--ippo``).

    pip install "sioux-marl[torchrl]"
    python examples/torchrl_mappo.py --scenario paper_example --iterations 3
"""

from __future__ import annotations

import argparse

import torch
from tensordict.nn import TensorDictModule, TensorDictSequential
from torch import nn

try:  # torchrl >= 0.11 renamed SyncDataCollector
    from torchrl.collectors import Collector
except ImportError:  # pragma: no cover - older torchrl
    from torchrl.collectors import SyncDataCollector as Collector
from torchrl.modules import MaskedCategorical, MultiAgentMLP, ProbabilisticActor
from torchrl.objectives import ClipPPOLoss, ValueEstimators

from sioux_marl.integrations.torchrl import torchrl_env


def build(env, group: str, centralised_critic: bool):
    """Masked-categorical actor and value critic of one group, and their PPO loss."""
    n_agents = len(env.group_map[group])
    obs_dim = env.observation_spec[group, "observation"].shape[-1]
    n_actions = env.full_action_spec[group, "action"].space.n
    actor_net = MultiAgentMLP(
        obs_dim,
        n_actions,
        n_agents=n_agents,
        centralized=False,
        share_params=True,
        depth=2,
        num_cells=64,
        activation_class=nn.Tanh,
    )
    actor = ProbabilisticActor(
        TensorDictModule(actor_net, in_keys=[(group, "observation")], out_keys=[(group, "logits")]),
        in_keys={"logits": (group, "logits"), "mask": (group, "action_mask")},  # padded actions never sampled
        out_keys=[(group, "action")],
        distribution_class=MaskedCategorical,
        return_log_prob=True,
        spec=env.full_action_spec[group, "action"],
    )
    critic_net = MultiAgentMLP(
        obs_dim,
        1,
        n_agents=n_agents,
        centralized=centralised_critic,
        share_params=True,
        depth=2,
        num_cells=64,
        activation_class=nn.Tanh,
    )
    critic = TensorDictModule(critic_net, in_keys=[(group, "observation")], out_keys=[(group, "state_value")])
    loss = ClipPPOLoss(
        actor_network=actor, critic_network=critic, clip_epsilon=0.2, entropy_coeff=0.01, normalize_advantage=False
    )
    loss.set_keys(
        reward=(group, "reward"),
        action=(group, "action"),
        value=(group, "state_value"),
        done=(group, "done"),
        terminated=(group, "terminated"),
        sample_log_prob=(group, "action_log_prob"),
    )
    loss.make_value_estimator(ValueEstimators.GAE, gamma=0.99, lmbda=0.95)
    return actor, loss


def main(argv: list[str] | None = None) -> dict[str, float]:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="paper_example")
    p.add_argument("--mode", default="joint")
    p.add_argument("--horizon-s", type=int, default=300)
    p.add_argument("--iterations", type=int, default=3)
    p.add_argument("--frames-per-batch", type=int, default=60)
    p.add_argument("--epochs", type=int, default=2)
    p.add_argument("--ippo", action="store_true", help="decentralised critics (IPPO) instead of MAPPO")
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args(argv)
    torch.manual_seed(args.seed)

    env = torchrl_env(args.scenario, args.mode, horizon_s=args.horizon_s, seed=args.seed)
    built = {g: build(env, g, centralised_critic=not args.ippo) for g in env.group_map}
    policy = TensorDictSequential(*(actor for actor, _ in built.values()))
    params = [q for _, loss in built.values() for q in loss.parameters()]
    optim = torch.optim.Adam(params, lr=3e-4)
    collector = Collector(
        env, policy, frames_per_batch=args.frames_per_batch, total_frames=args.frames_per_batch * args.iterations
    )
    stats: dict[str, float] = {}
    for i, data in enumerate(collector):
        for _ in range(args.epochs):
            total = 0.0
            for _group, (_, loss) in built.items():
                with torch.no_grad():  # advantages with the current critic
                    loss.value_estimator(data, params=loss.critic_network_params, target_params=loss.target_critic_network_params)
                out = loss(data)
                total = total + out["loss_objective"] + out["loss_critic"] + out["loss_entropy"]
            optim.zero_grad()
            total.backward()
            torch.nn.utils.clip_grad_norm_(params, 1.0)
            optim.step()
        collector.update_policy_weights_()
        stats = {f"reward_{g}": data["next", g, "reward"].mean().item() for g in built}
        stats["loss"] = float(total.detach())
        print(f"iteration {i}: " + "  ".join(f"{k} {v:.4f}" for k, v in stats.items()), flush=True)
    collector.shutdown()
    env.close()
    return stats


if __name__ == "__main__":
    main()
