"""The stacked networks compute exactly what the separate per-agent nets of sioux_marl.agents.reference (the paper's) do."""

import math

import numpy as np
import pytest
import torch
from gymnasium.spaces import Discrete

from sioux_marl.agents.a2c import clip_grad_norm_per_net_
from sioux_marl.agents.evaluation import MAA2CPolicy
from sioux_marl.agents.inputs import Inputs
from sioux_marl.agents.networks import ActorCritic, StackedLSTM
from sioux_marl.agents.reference import agent_nets, unroll

# Block sizes per agent (SA: wave, wait, arrival, fingerprint; RA: arrival, down, wave, fingerprint).
# Agents of a kind differ, some blocks are empty, and the RAs' wave block is empty for all of them.
SIZES = {"signal_1": (3, 2, 0, 2), "signal_2": (5, 1, 2, 0), "route_1": (1, 2, 0, 3), "route_2": (2, 1, 0, 2)}
BLOCKS = {"signal": ("wave", "wait", "arrival", "fingerprint"), "route": ("arrival", "down", "wave", "fingerprint")}
N_ACTIONS = {"signal_1": 2, "signal_2": 4, "route_1": 3, "route_2": 2}
HIDDEN = {"signal": (4, 3, 2, 5), "route": (2, 3, 6, 4)}
LSTM = 6
AGENTS = list(SIZES)


def layout() -> dict[str, dict[str, slice]]:
    out = {}
    for a, sizes in SIZES.items():
        start, out[a] = 0, {}
        for name, n in zip(BLOCKS[a.split("_")[0]], sizes):
            out[a][name] = slice(start, start + n)
            start += n
    return out


class FakeEnv:
    """What the networks and MAA2CPolicy read from an env, and a record of the fingerprints set."""

    possible_agents = AGENTS
    observation_layout = layout()
    action_spaces = {a: Discrete(n) for a, n in N_ACTIONS.items()}

    def __init__(self):
        self.fingerprints = []

    def action_space(self, agent):
        return self.action_spaces[agent]

    def set_fingerprints(self, probs):
        self.fingerprints.append(probs)


def make_model(seed: int = 0) -> tuple[ActorCritic, Inputs]:
    torch.manual_seed(seed)
    inputs = Inputs(AGENTS, layout(), FakeEnv.action_spaces)
    return ActorCritic(inputs.layouts, [N_ACTIONS[a] for a in AGENTS], HIDDEN, LSTM), inputs


def random_obs(rng, steps: int, n_envs: int) -> list[list[dict[str, np.ndarray]]]:
    return [
        [{a: rng.uniform(0, 2, sum(s)).astype(np.float32) for a, s in SIZES.items()} for _ in range(n_envs)] for _ in range(steps)
    ]


def batched(model: ActorCritic, inputs: Inputs, observations):
    packed = [inputs.pack(step) for step in observations]
    xs = {k: torch.cat([p[k] for p in packed], dim=1) for k in packed[0]}
    zero = model.zero_state(len(observations[0]))
    return model(xs, zero, zero)


def test_batched_forward_equals_separate_per_agent_nets():
    model, inputs = make_model()
    obs = random_obs(np.random.default_rng(1), steps=5, n_envs=2)
    with torch.no_grad():
        logits, values, _, _ = batched(model, inputs, obs)
        ref_pi, ref_v = (unroll(agent_nets(model, tower), model.layouts, obs) for tower in ("policy", "value"))
    for g, a in enumerate(AGENTS):
        assert torch.allclose(logits[g, ..., : N_ACTIONS[a]], ref_pi[a], atol=1e-5)
        assert torch.allclose(values[g], ref_v[a][..., 0], atol=1e-5)


def test_batched_gradients_equal_separate_per_agent_nets():
    model, inputs = make_model()
    obs = random_obs(np.random.default_rng(2), steps=4, n_envs=1)
    logits, values, _, _ = batched(model, inputs, obs)
    weights = torch.randn(logits.shape, generator=torch.Generator().manual_seed(3))
    (torch.where(torch.isinf(logits), 0.0, logits * weights).sum() + values.sum()).backward()
    nets = agent_nets(model, "policy")
    outputs = unroll(nets, model.layouts, obs)
    sum((outputs[a] * weights[g, ..., : N_ACTIONS[a]]).sum() for g, a in enumerate(AGENTS)).backward()
    for lay in model.layouts:
        for i, (a, g) in enumerate(zip(lay.agents, lay.index)):
            net = nets[a]
            assert torch.allclose(model.policy.ih[lay.kind].weight.grad[i], net.cell.weight_ih.grad.T, atol=1e-5)
            assert torch.allclose(model.policy.hh.weight.grad[g], net.cell.weight_hh.grad.T, atol=1e-5)
            assert torch.allclose(model.policy.head.weight.grad[g, :, : N_ACTIONS[a]], net.head.weight.grad.T, atol=1e-5)
            for j, layer in enumerate(net.fc):
                if SIZES[a][j]:
                    stacked = model.policy.fc[lay.kind][j].weight.grad[i]
                    assert torch.allclose(stacked[: SIZES[a][j]], layer.weight.grad.T, atol=1e-5)
                    assert not stacked[SIZES[a][j] :].any()  # padded rows get no gradient


def test_padded_logits_are_masked_and_padded_weights_stay_zero():
    model, inputs = make_model()
    opt = torch.optim.Adam(model.parameters(), lr=0.1)
    obs = random_obs(np.random.default_rng(4), steps=3, n_envs=1)
    logits, values, _, _ = batched(model, inputs, obs)
    for g, a in enumerate(AGENTS):
        assert torch.isinf(logits[g, ..., N_ACTIONS[a] :]).all() and torch.isfinite(logits[g, ..., : N_ACTIONS[a]]).all()
    probs = torch.softmax(logits, -1)
    assert torch.allclose(probs.sum(-1), torch.ones_like(probs[..., 0]))
    (torch.log_softmax(logits, -1).nan_to_num(0, neginf=0).sum() + values.sum()).backward()
    opt.step()
    for lay in model.layouts:
        for j in range(4):
            w = model.policy.fc[lay.kind][j].weight
            for i, a in enumerate(lay.agents):
                assert not w[i, SIZES[a][j] :].any()
    for g, a in enumerate(AGENTS):
        assert not model.policy.head.weight[g, :, N_ACTIONS[a] :].any()


def test_empty_blocks_give_finite_outputs_and_route_wave_has_no_input():
    model, inputs = make_model()
    route = next(lay for lay in model.layouts if lay.kind == "route")
    assert route.pads[route.blocks.index("wave")] == 0
    logits, values, _, _ = batched(model, inputs, random_obs(np.random.default_rng(5), steps=2, n_envs=3))
    assert torch.isfinite(values).all() and torch.isfinite(torch.softmax(logits, -1)).all()


def test_state_carries_memory_and_zero_state_resets_it():
    model, inputs = make_model()
    obs = random_obs(np.random.default_rng(6), steps=4, n_envs=1)
    with torch.no_grad():
        full, _, _, _ = batched(model, inputs, obs)
        state = model.zero_state(1)
        for t, step in enumerate(obs):  # step by step with the carried state = one unroll
            logits, state = model.act(inputs.pack(step), state)
            assert torch.allclose(logits[:, 0], full[:, t], atol=1e-5)
        again, _ = model.act(inputs.pack(obs[0]), model.zero_state(1))
        carried, _ = model.act(inputs.pack(obs[0]), state)
    assert torch.allclose(again[:, 0], full[:, 0], atol=1e-6)
    assert not torch.allclose(carried, again)


def test_policy_reset_restarts_memory_and_sets_fingerprints():
    model, _ = make_model()
    policy = MAA2CPolicy(model, AGENTS, greedy=False, mode="joint", scenario="fake")
    env = FakeEnv()
    obs = [step[0] for step in random_obs(np.random.default_rng(7), steps=6, n_envs=1)]
    runs = []
    for _ in range(2):
        policy.reset(env, seed=11)
        runs.append([policy.act(o, env) for o in obs])
    assert runs[0] == runs[1]
    fp = env.fingerprints[-1]
    assert set(fp) == set(AGENTS) and all(
        len(fp[a]) == N_ACTIONS[a] and math.isclose(fp[a].sum(), 1, rel_tol=1e-5) for a in AGENTS
    )
    assert all(0 <= runs[0][0][a] < N_ACTIONS[a] for a in AGENTS)


def test_stacked_lstm_gradcheck():
    torch.manual_seed(0)
    n, steps, n_envs, size = 3, 4, 2, 3
    args = [
        torch.randn(n, steps, n_envs, 4 * size, dtype=torch.float64, requires_grad=True),
        (0.5 * torch.randn(n, size, 4 * size, dtype=torch.float64)).requires_grad_(),
        torch.randn(n, n_envs, size, dtype=torch.float64, requires_grad=True),
        torch.randn(n, n_envs, size, dtype=torch.float64, requires_grad=True),
    ]
    assert torch.autograd.gradcheck(StackedLSTM.apply, args)


@pytest.mark.parametrize("n_envs", [1, 3])
def test_policy_only_and_value_only_runs_match_the_joint_forward(n_envs):
    model, inputs = make_model()
    obs = random_obs(np.random.default_rng(8), steps=3, n_envs=n_envs)
    packed = [inputs.pack(step) for step in obs]
    xs = {k: torch.cat([p[k] for p in packed], dim=1) for k in packed[0]}
    with torch.no_grad():
        logits, values, ps, vs = model(xs, model.zero_state(n_envs), model.zero_state(n_envs))
        lg, ps2 = model.act(xs, model.zero_state(n_envs))
        v, vs2 = model.evaluate(xs, model.zero_state(n_envs))
    assert torch.allclose(lg, logits, atol=1e-6) and torch.allclose(v, values, atol=1e-6)
    assert all(torch.allclose(a, b, atol=1e-6) for a, b in zip((*ps, *vs), (*ps2, *vs2)))


def test_bfloat16_input_projections_stay_close_to_float32_and_train_the_float32_weights():
    model, inputs = make_model()
    obs = random_obs(np.random.default_rng(4), steps=6, n_envs=2)
    packed = [inputs.pack(step) for step in obs]
    xs = {k: torch.cat([p[k] for p in packed], dim=1) for k in packed[0]}
    zero = model.zero_state(2)
    logits32, values32, _, _ = model(xs, zero, zero)
    logits16, values16, (h, c), _ = model(xs, zero, zero, bfloat16=True)
    assert logits16.dtype == values16.dtype == h.dtype == torch.float32  # recurrence and heads in float32
    finite = torch.isfinite(logits32)
    assert torch.allclose(logits16[finite], logits32[finite], atol=2e-2) and torch.allclose(values16, values32, atol=5e-2)
    assert not torch.equal(values16, values32)  # the GEMMs really ran in bfloat16
    (logits16[finite].sum() + values16.sum()).backward()
    grads = [p.grad for p in model.parameters()]
    assert all(g is not None and g.dtype == torch.float32 and torch.isfinite(g).all() for g in grads)


def test_every_tensor_of_forward_backward_and_clipping_stays_on_the_models_device():
    """On the ``meta`` device (shapes only), an op that mixed in a CPU tensor would raise: so this
    checks, without a GPU, that the nets, their states, inputs and per-net clipping follow the model."""
    model, inputs = make_model()
    model.to("meta")
    obs = random_obs(np.random.default_rng(5), steps=3, n_envs=2)
    packed = [inputs.pack(step, "meta") for step in obs]
    xs = {k: torch.cat([p[k] for p in packed], dim=1) for k in packed[0]}
    zero = model.zero_state(2)
    logits, values, (h, c), _ = model(xs, zero, zero)
    act_logits, _ = model.act(xs, zero)
    assert {t.device.type for t in (*zero, *packed[0].values(), logits, values, h, c, act_logits)} == {"meta"}
    (logits.sum() + values.sum()).backward()
    for tower in (model.policy, model.value):
        norms = clip_grad_norm_per_net_(tower.agent_params(), model.n_agents, 1.0)
        assert norms.device.type == "meta" and norms.shape == (model.n_agents,)
    assert all(p.grad is not None and p.grad.device.type == "meta" for p in model.parameters())
    with pytest.raises(ValueError, match="bfloat16"):  # meta has no autocast: refused, not run in float32 unannounced
        model(xs, zero, zero, bfloat16=True)
