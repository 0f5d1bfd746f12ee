"""The advantage actor-critic math of §4.2.1 (Eqs. 13-16) as pure functions over tensors.

Shapes: time first, ``(T, ...)``, any trailing axes (envs, agents). Losses are per net: they reduce
over the leading ``reduce_dims`` (time, and envs when there are several) and keep the agent axis, so
the trainer can sum them — the agents' parameters are disjoint, so the sum's gradient with respect to
agent i's parameters is exactly the gradient of agent i's own loss.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
import torch
from torch import Tensor


def td_targets(rewards: Tensor, bootstrap: Tensor, gamma: float) -> Tensor:
    """Eq. 13: ``R_t = sum_{tau=t}^{t_B-1} gamma^(tau-t) r_tau + gamma^(t_B-t) V(s_{t_B})``.

    ``rewards`` (T, ...) of one batch, ``bootstrap`` (...) the value of the state after its last
    step (zero for a terminal state). Computed backwards: ``R_t = r_t + gamma * R_{t+1}``.
    """
    out = torch.empty_like(rewards)
    ret = bootstrap
    for t in reversed(range(rewards.shape[0])):
        ret = rewards[t] + gamma * ret
        out[t] = ret
    return out


def advantages(returns: Tensor, values: Tensor) -> Tensor:
    """Eq. 14: ``A_t = R_t - V(s_t)``, detached (the policy gradient must not move the critic)."""
    return (returns - values).detach()


def value_loss(returns: Tensor, values: Tensor, reduce_dims: tuple[int, ...] = (0,)) -> Tensor:
    """Eq. 15: ``1/(2n) sum_t (R_t - V(s_t))^2`` per net (the targets are constants)."""
    return 0.5 * (returns.detach() - values).pow(2).mean(dim=reduce_dims)


def masked_log_probs(logits: Tensor) -> Tensor:
    """Log-softmax over the last axis; padded actions (logit ``-inf``) get log-probability ``-inf``."""
    return torch.log_softmax(logits, dim=-1)


def entropy(log_probs: Tensor) -> Tensor:
    """``H = -sum_a pi(a) log pi(a)`` over the last axis; padded actions (pi = 0) add nothing."""
    return -(log_probs.exp() * log_probs.masked_fill(torch.isinf(log_probs), 0.0)).sum(dim=-1)


def policy_loss(
    log_probs: Tensor, actions: Tensor, adv: Tensor, beta: Tensor | float, reduce_dims: tuple[int, ...] = (0,)
) -> Tensor:
    """Minus Eq. 16's objective per net: ``-(1/n) sum_t (log pi(a_t|s_t) A_t + beta_en H(pi(s_t)))``.

    ``log_probs`` (..., n_actions), ``actions`` and ``adv`` (...), ``beta`` broadcast against the kept
    (agent) axes: 0.05 for SAs, 0.01 for RAs in Table B.3.
    """
    taken = log_probs.gather(-1, actions.unsqueeze(-1)).squeeze(-1)
    return -(taken * adv).mean(dim=reduce_dims) - beta * entropy(log_probs).mean(dim=reduce_dims)


def clip_grad_norm_per_net_(params: Iterable[tuple[Tensor, Tensor]], n_nets: int, max_norm: float) -> Tensor:
    """Clip the gradient norm of each net separately, on stacked parameters.

    ``params`` pairs a stacked parameter (first axis: net) with the net id of each slice along that
    axis. Net j's norm is taken over its slices of every parameter; if it exceeds ``max_norm`` its
    slices are scaled by ``max_norm / (norm + 1e-6)`` (as ``torch.nn.utils.clip_grad_norm_`` does
    for one net). Returns the norms before clipping, shape (n_nets,).
    """
    params = [(p, ids) for p, ids in params if p.grad is not None]
    sq = torch.zeros(n_nets, dtype=torch.float64, device=params[0][0].device if params else None)
    for p, ids in params:
        # float32 norms (one fast reduction each), summed over parameters in float64
        sq.index_add_(0, ids, torch.linalg.vector_norm(p.grad.detach().flatten(1), dim=1).double().square())
    norms = sq.sqrt()
    coef = (max_norm / (norms + 1e-6)).clamp(max=1.0)
    for p, ids in params:
        p.grad.mul_(coef[ids].to(p.grad.dtype).view(-1, *([1] * (p.grad.dim() - 1))))
    return norms


def select_actions(
    logits: Tensor, rng: np.random.Generator | None, greedy: bool, noise: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Actions (...) and probabilities (..., n_actions) from masked logits (..., n_actions).

    Sampling is Gumbel-max, ``argmax(log pi + Gumbel noise)``, with numpy's generator (a checkpoint
    can save its state); padded actions (logit ``-inf``) are never chosen. Greedy: ``argmax pi``.
    ``noise``: Gumbel noise of the logits' shape drawn beforehand (a trainer acting for groups of
    envs draws it once for all, so the grouping does not change the draws); None: drawn from ``rng``.
    """
    logp = torch.log_softmax(logits, dim=-1).cpu().numpy()  # the sampling is numpy's, on the CPU
    if greedy:
        scores = logp
    else:
        scores = logp + (rng.gumbel(size=logp.shape) if noise is None else noise)
    return scores.argmax(-1), np.exp(logp)
