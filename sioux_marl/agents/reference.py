"""The paper's per-agent nets written plainly: what the stacked nets of :mod:`~sioux_marl.agents.networks` compute.

:class:`AgentNet` is one agent's policy or value net as §4.2.2 draws it: a ReLU FC layer per state
block, their outputs concatenated into an LSTM cell, a head. :func:`agent_nets` builds every
agent's net of a tower of :class:`~sioux_marl.agents.networks.ActorCritic` with that tower's
weights, and :func:`unroll` runs them over a sequence, one agent, env and step at a time; the tests
check that the stacked nets give the same outputs and gradients. For reading and testing: far too
slow to train with.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import torch
from torch import Tensor, nn

from sioux_marl.agents.inputs import KindLayout
from sioux_marl.agents.networks import ActorCritic

AgentState = tuple[Tensor, Tensor]  # LSTM (h, c), each (1, lstm_size)


class NoInput(nn.Module):
    """The FC layer of a state block the agent has none of (size 0): its output is its bias."""

    def __init__(self, width: int):
        super().__init__()
        self.bias = nn.Parameter(torch.zeros(width))

    def forward(self, block: Tensor) -> Tensor:
        return self.bias


class AgentNet(nn.Module):
    """One agent's net: FC1-FC4 over its state blocks of ``sizes`` (widths ``widths``), an LSTM cell
    of ``lstm_size``, a head of ``n_out`` (the policy's logits, or 1: the value)."""

    def __init__(self, sizes: Sequence[int], widths: Sequence[int], lstm_size: int, n_out: int):
        super().__init__()
        self.sizes = tuple(sizes)
        self.fc = nn.ModuleList(nn.Linear(s, w) if s else NoInput(w) for s, w in zip(sizes, widths))
        self.cell = nn.LSTMCell(sum(widths), lstm_size)
        self.head = nn.Linear(lstm_size, n_out)

    def zero_state(self) -> AgentState:
        return torch.zeros(1, self.cell.hidden_size), torch.zeros(1, self.cell.hidden_size)

    def forward(self, blocks: Tensor, state: AgentState) -> tuple[Tensor, AgentState]:
        """``blocks``: the agent's state blocks one after the other, (sum(sizes),). Returns the
        head's output (n_out,) and the LSTM state after this step."""
        features = [torch.relu(fc(block)) for fc, block in zip(self.fc, torch.split(blocks, self.sizes))]
        h, c = self.cell(torch.cat(features).unsqueeze(0), state)
        return self.head(h)[0], (h, c)


def agent_nets(model: ActorCritic, tower: str) -> dict[str, AgentNet]:
    """Each agent's net of ``model``'s ``tower`` (``"policy"`` or ``"value"``), with its weights."""
    stacked = getattr(model, tower)
    n_actions = model.action_mask.sum(1).tolist()
    nets = {}
    for lay in model.layouts:
        fcs, ih = stacked.fc[lay.kind], stacked.ih[lay.kind]
        widths = [fc.weight.shape[2] for fc in fcs]
        for i, (agent, g) in enumerate(zip(lay.agents, lay.index)):
            sizes, n_out = lay.sizes[i], n_actions[g] if tower == "policy" else 1
            net = AgentNet(sizes, widths, model.lstm_size, n_out)
            with torch.no_grad():
                for j, fc in enumerate(net.fc):
                    if sizes[j]:  # the stack's rows past the agent's own block size are padding
                        fc.weight.copy_(fcs[j].weight[i, : sizes[j]].T)
                    fc.bias.copy_(fcs[j].bias[i])
                net.cell.weight_ih.copy_(ih.weight[i].T)
                net.cell.bias_ih.copy_(ih.bias[i])
                net.cell.weight_hh.copy_(stacked.hh.weight[g].T)
                net.cell.bias_hh.zero_()  # the stack has one gate bias per net, in bias_ih
                net.head.weight.copy_(stacked.head.weight[g, :, :n_out].T)
                net.head.bias.copy_(stacked.head.bias[g, :n_out])
            nets[agent] = net
    return nets


def unroll(
    nets: Mapping[str, AgentNet], layouts: Sequence[KindLayout], observations: Sequence[Sequence[Mapping[str, np.ndarray]]]
) -> dict[str, Tensor]:
    """Each agent's net over ``observations[t][e]`` (env e's observation dicts at step t) from a
    zero state: ``{agent: (T, n_envs, n_out)}``."""
    out = {}
    for lay in layouts:
        for agent, src in zip(lay.agents, lay.src):  # src: the agent's observation entries, block after block
            net = nets[agent]
            per_env = []
            for e in range(len(observations[0])):
                state, outputs = net.zero_state(), []
                for step in observations:
                    y, state = net(torch.as_tensor(step[e][agent][src]), state)
                    outputs.append(y)
                per_env.append(torch.stack(outputs))
            out[agent] = torch.stack(per_env, dim=1)
    return out
