"""Eqs. 13-16 and per-net gradient clipping against numbers computed by hand."""

import math

import numpy as np
import pytest
import torch

from sioux_marl.agents import a2c


def test_td_targets_match_eq_13_by_hand():
    # gamma 0.5, r = (1, 2, 3), V(s_tB) = 10:
    # R_2 = 3 + .5*10 = 8;  R_1 = 2 + .5*3 + .25*10 = 6;  R_0 = 1 + .5*2 + .25*3 + .125*10 = 4
    # second column r = (0, 0, 1), V = 0: R = (.25, .5, 1)
    rewards = torch.tensor([[1.0, 0.0], [2.0, 0.0], [3.0, 1.0]])
    got = a2c.td_targets(rewards, torch.tensor([10.0, 0.0]), gamma=0.5)
    assert torch.allclose(got, torch.tensor([[4.0, 0.25], [6.0, 0.5], [8.0, 1.0]]))


def test_td_targets_gamma_099_one_step_and_no_bootstrap():
    got = a2c.td_targets(torch.tensor([[2.0]]), torch.tensor([5.0]), gamma=0.99)
    assert got.item() == pytest.approx(2.0 + 0.99 * 5.0)
    got = a2c.td_targets(torch.tensor([1.0, 1.0, 1.0]), torch.tensor(0.0), gamma=0.99)
    assert got.tolist() == pytest.approx([1 + 0.99 + 0.99**2, 1 + 0.99, 1.0])


def test_advantages_are_detached():
    values = torch.tensor([3.0, 6.0, 10.0], requires_grad=True)
    adv = a2c.advantages(torch.tensor([4.0, 6.0, 8.0]), values)
    assert adv.tolist() == [1.0, 0.0, -2.0] and not adv.requires_grad


def test_value_loss_eq_15_by_hand():
    # R - V = (1, 0, -2): 1/(2*3) * (1 + 0 + 4) = 5/6; gradient dL/dV = -(R - V)/n
    values = torch.tensor([3.0, 6.0, 10.0], requires_grad=True)
    loss = a2c.value_loss(torch.tensor([4.0, 6.0, 8.0]), values)
    assert loss.item() == pytest.approx(5 / 6)
    loss.backward()
    assert values.grad.tolist() == pytest.approx([-1 / 3, 0.0, 2 / 3])


def test_value_loss_keeps_the_agent_axis():
    returns = torch.tensor([[[1.0, 0.0]], [[3.0, 0.0]]])  # (T=2, E=1, agents=2)
    loss = a2c.value_loss(returns, torch.zeros(2, 1, 2), reduce_dims=(0, 1))
    assert loss.tolist() == pytest.approx([(1 + 9) / 4, 0.0])


def test_policy_loss_eq_16_by_hand():
    # step 0: pi = (.5, .5), a = 0, A = 2;  step 1: pi = (.8, .2), a = 1, A = -1;  beta = 0.1
    # log pi: ln .5 = -0.693147, ln .2 = -1.609438;  H: ln 2 = 0.693147, -(.8 ln .8 + .2 ln .2) = 0.500402
    # loss = -1/2 [(-0.693147*2 + .1*0.693147) + (-1.609438*-1 + .1*0.500402)] = -0.171249
    logits = torch.tensor([[0.0, 0.0], [math.log(4.0), 0.0]])
    log_probs = a2c.masked_log_probs(logits)
    loss = a2c.policy_loss(log_probs, torch.tensor([0, 1]), torch.tensor([2.0, -1.0]), beta=0.1)
    assert loss.item() == pytest.approx(-0.171249, abs=1e-6)
    assert a2c.entropy(log_probs).tolist() == pytest.approx([0.693147, 0.500402], abs=1e-6)


def test_policy_loss_per_agent_entropy_coefficients():
    # two agents with uniform 2-action policies, A = 0: loss_i = -beta_i ln 2
    log_probs = a2c.masked_log_probs(torch.zeros(3, 2, 2))  # (T, agents, actions)
    loss = a2c.policy_loss(log_probs, torch.zeros(3, 2, dtype=torch.long), torch.zeros(3, 2), torch.tensor([0.05, 0.01]))
    assert loss.tolist() == pytest.approx([-0.05 * math.log(2), -0.01 * math.log(2)])


def test_masked_actions_add_no_entropy_and_no_nan_gradient():
    logits = torch.tensor([[0.0, 0.0, -math.inf]], requires_grad=True)
    log_probs = a2c.masked_log_probs(logits)
    ent = a2c.entropy(log_probs)
    assert ent.item() == pytest.approx(math.log(2))
    (ent.sum() + a2c.policy_loss(log_probs, torch.tensor([1]), torch.tensor([1.0]), 0.05)).backward()
    assert torch.isfinite(logits.grad).all() and logits.grad[0, 2] == 0


def test_per_net_clipping_by_hand():
    # net 0's slices: (3, 4) and (12,) -> norm 13 > 6.5, scaled by 6.5/13 = 0.5; net 1: norm 0.5, kept
    a = torch.zeros(2, 2, requires_grad=True)
    b = torch.zeros(2, 1, requires_grad=True)
    a.grad = torch.tensor([[3.0, 4.0], [0.3, 0.4]])
    b.grad = torch.tensor([[12.0], [0.0]])
    ids = torch.tensor([0, 1])
    norms = a2c.clip_grad_norm_per_net_([(a, ids), (b, ids)], n_nets=2, max_norm=6.5)
    assert norms.tolist() == pytest.approx([13.0, 0.5])
    assert a.grad.tolist() == [pytest.approx([1.5, 2.0], rel=1e-6), pytest.approx([0.3, 0.4])]
    assert b.grad[:, 0].tolist() == pytest.approx([6.0, 0.0], rel=1e-6)


def test_per_net_clipping_equals_torch_clip_on_each_net_alone():
    torch.manual_seed(0)
    w = torch.zeros(3, 4, 5, requires_grad=True)
    w.grad = torch.randn(3, 4, 5) * torch.tensor([10.0, 0.1, 3.0]).view(3, 1, 1)
    h = torch.zeros(2, 5, requires_grad=True)  # a parameter held by nets 2 and 0 only, in that order
    h.grad = torch.randn(2, 5)
    alone = [[torch.zeros(4, 5, requires_grad=True)] for _ in range(3)]
    for j in range(3):
        alone[j][0].grad = w.grad[j].clone()
    alone[2].append(torch.zeros(5, requires_grad=True))
    alone[2][1].grad = h.grad[0].clone()
    alone[0].append(torch.zeros(5, requires_grad=True))
    alone[0][1].grad = h.grad[1].clone()
    for params in alone:
        torch.nn.utils.clip_grad_norm_(params, 2.0)
    a2c.clip_grad_norm_per_net_([(w, torch.arange(3)), (h, torch.tensor([2, 0]))], n_nets=3, max_norm=2.0)
    for j in range(3):
        assert torch.allclose(w.grad[j], alone[j][0].grad)
    assert torch.allclose(h.grad[0], alone[2][1].grad) and torch.allclose(h.grad[1], alone[0][1].grad)


def test_select_actions_greedy_sampled_and_never_padded():
    logits = torch.tensor([[[2.0, 0.0, -math.inf]], [[0.0, 1.0, 0.5]]])  # (agents, envs, actions)
    rng = np.random.default_rng(0)
    actions, probs = a2c.select_actions(logits, rng, greedy=True)
    assert actions.tolist() == [[0], [1]]
    assert probs[0, 0, 2] == 0 and probs.sum(-1) == pytest.approx(np.ones((2, 1)))
    draws, _ = a2c.select_actions(logits.expand(2, 4000, 3), rng, greedy=False)  # 4000 envs at once
    assert (draws[0] != 2).all()
    assert (draws[0] == 0).mean() == pytest.approx(1 / (1 + math.exp(-2.0)), abs=0.03)


def test_noise_drawn_once_for_all_envs_gives_the_draws_of_one_call_per_group():
    logits = torch.randn(3, 5, 4)  # (agents, envs, actions)
    whole, _ = a2c.select_actions(logits, np.random.default_rng(7), greedy=False)
    noise = np.random.default_rng(7).gumbel(size=(3, 5, 4))
    parts = [a2c.select_actions(logits[:, g], None, greedy=False, noise=noise[:, g])[0] for g in (slice(0, 3), slice(3, 5))]
    assert np.array_equal(np.concatenate(parts, axis=1), whole)
    greedy, _ = a2c.select_actions(logits, None, greedy=True, noise=noise)  # greedy ignores noise
    assert np.array_equal(greedy, logits.argmax(-1).numpy())
