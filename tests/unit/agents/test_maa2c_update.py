"""One MAA2C batch's losses and gradients, on the ``meta`` device (shapes only, no SUMO): an op that
mixed in a CPU tensor would raise, so this checks without a GPU that the update follows the nets'
device (``Args.device``). The layout and spaces (fixtures) are conftest.py's."""

import numpy as np
import torch

from sioux_marl.agents import a2c, maa2c
from sioux_marl.agents.batch import Batch
from sioux_marl.agents.inputs import Inputs

ARGS = maa2c.Args(signal_hidden=(3, 2, 2, 3), route_hidden=(2, 3, 1, 2), lstm_size=4)


def test_one_batch_of_losses_and_gradients_stays_on_the_nets_device(layout, spaces):
    agents, steps, n_envs, device = list(layout), 5, 2, torch.device("meta")
    model = maa2c.build_model(ARGS, agents, layout, spaces, device)
    inputs = Inputs(agents, layout, spaces)
    obs = [{a: np.ones(max(s.stop for s in blocks.values()), np.float32) for a, blocks in layout.items()}] * n_envs
    xs = [inputs.pack(obs, device) for _ in range(steps)]
    batch = Batch(
        x={k: torch.cat([x[k] for x in xs], dim=1) for k in xs[0]},
        x_next=inputs.pack(obs, device),
        policy_state=model.zero_state(n_envs),
        value_state=model.zero_state(n_envs),
        terminal=False,
        actions=torch.zeros(steps, len(agents), n_envs, dtype=torch.long, device=device),
        rewards=torch.zeros(steps, len(agents), n_envs, device=device),
    )
    beta = maa2c.entropy_coefs(ARGS, agents, device)
    policy_loss, value_loss, log_probs, (h, c) = maa2c.batch_losses(model, ARGS, batch, beta)
    assert policy_loss.shape == value_loss.shape == (len(agents),) and log_probs.shape == (steps, len(agents), n_envs, 4)
    assert {t.device for t in (beta, policy_loss, value_loss, log_probs, h, c)} == {device}
    (policy_loss.sum() + value_loss.sum()).backward()
    for tower in (model.policy, model.value):
        assert a2c.clip_grad_norm_per_net_(tower.agent_params(), model.n_agents, ARGS.max_grad_norm).device == device
    assert all(p.grad is not None and p.grad.device == device for p in model.parameters())


def cpu_batch(model, inputs, layout, agents, steps, n_envs, seed=0):
    g = torch.Generator().manual_seed(seed)
    xs = []
    for _ in range(steps):
        obs = [
            {a: torch.rand(max(s.stop for s in blocks.values()), generator=g).numpy() for a, blocks in layout.items()}
            for _ in range(n_envs)
        ]
        xs.append(inputs.pack(obs))
    return Batch(
        x={k: torch.cat([x[k] for x in xs], dim=1) for k in xs[0]},
        x_next=xs[-1],
        policy_state=model.zero_state(n_envs),
        value_state=model.zero_state(n_envs),
        terminal=False,
        actions=torch.randint(0, 2, (steps, len(agents), n_envs), generator=g),
        rewards=torch.rand(steps, len(agents), n_envs, generator=g),
    )


def test_a_batchs_envs_cut_every_tensor_along_its_env_dim(layout, spaces):
    agents = list(layout)
    model = maa2c.build_model(ARGS, agents, layout, spaces)
    batch = cpu_batch(model, Inputs(agents, layout, spaces), layout, agents, steps=3, n_envs=3)
    part = batch.envs(slice(1, 2))
    assert all(v.shape[2] == 1 and torch.equal(v, batch.x[k][:, :, 1:2]) for k, v in part.x.items())
    assert part.actions.shape == (3, len(agents), 1) and torch.equal(part.rewards, batch.rewards[:, :, 1:2])
    assert all(s.shape[1] == 1 for s in (*part.policy_state, *part.value_state))


def test_per_env_updates_are_one_adam_step_per_env_batch_in_turn(layout, spaces):
    """The paper's update count at n_envs = 2: two Adam steps, the second on the first's weights."""
    agents, n_envs = list(layout), 2
    inputs = Inputs(agents, layout, spaces)
    beta = maa2c.entropy_coefs(ARGS, agents)
    model = maa2c.build_model(ARGS, agents, layout, spaces)
    batch = cpu_batch(model, inputs, layout, agents, steps=4, n_envs=n_envs)
    optimizer = maa2c.build_optimizer(ARGS, model)
    for e in range(n_envs):
        maa2c.update(model, optimizer, ARGS, batch.envs(slice(e, e + 1)), beta)
    assert all(s["step"].item() == n_envs for s in optimizer.state.values())
    pooled = maa2c.build_model(ARGS, agents, layout, spaces)
    pooled_opt = maa2c.build_optimizer(ARGS, pooled)
    maa2c.update(pooled, pooled_opt, ARGS, batch, beta)
    assert all(s["step"].item() == 1 for s in pooled_opt.state.values())
    assert any(not torch.equal(a, b) for a, b in zip(model.parameters(), pooled.parameters()))
