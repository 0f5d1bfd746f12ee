"""From the env's per-agent observation dicts to the stacked, zero-padded inputs of the nets, and back.

The stacked nets (:mod:`~sioux_marl.agents.networks`) take one input array per agent kind (SAs,
RAs): ``(n_kind, T, n_envs, width)``, each agent's state blocks (the env's
``observation_layout``) at the same offsets, each block zero-padded to its largest size over the
kind. :class:`Inputs` packs observations so, and turns the nets' action indices and probabilities
back into the per-agent dicts of the env's API (actions, fingerprints).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import torch
from torch import Tensor

from sioux_marl.scenario.model import KIND_PREFIXES, agent_kind


@dataclass(frozen=True)
class KindLayout:
    """The agents of one kind and where each of their observation entries goes in the padded input."""

    kind: str
    agents: tuple[str, ...]
    index: tuple[int, ...]  # positions of these agents in the env's agent order
    blocks: tuple[str, ...]
    sizes: tuple[tuple[int, ...], ...]  # per agent, per block: actual block size
    pads: tuple[int, ...]  # per block: largest size over the kind
    src: tuple[np.ndarray, ...]  # per agent: observation indices ...
    dst: np.ndarray  # ... and their flat positions in the (n_agents * width) padded input

    @property
    def width(self) -> int:
        return sum(self.pads)

    def pack(self, observations: Sequence[Mapping[str, np.ndarray]], out: np.ndarray) -> None:
        """Write each env's observations into ``out`` of shape (n_envs, n_agents, width), zero-padded."""
        flat = out.reshape(len(observations), -1)
        for e, obs in enumerate(observations):
            flat[e, self.dst] = np.concatenate([obs[a][s] for a, s in zip(self.agents, self.src)])


def kind_layouts(agents: Sequence[str], layout: Mapping[str, Mapping[str, slice]]) -> list[KindLayout]:
    """One :class:`KindLayout` per agent kind present (:func:`~sioux_marl.scenario.model.agent_kind`), signals first."""
    out = []
    for kind in KIND_PREFIXES:
        members = [a for a in agents if agent_kind(a) == kind]
        if not members:
            continue
        blocks = tuple(layout[members[0]])
        sizes = tuple(tuple(layout[a][b].stop - layout[a][b].start for b in blocks) for a in members)
        pads = tuple(max(s[j] for s in sizes) for j in range(len(blocks)))
        offsets = np.cumsum((0, *pads))
        width = int(offsets[-1])
        src, dst = [], []
        for i, a in enumerate(members):
            src.append(np.concatenate([np.arange(layout[a][b].start, layout[a][b].stop) for b in blocks]).astype(np.intp))
            dst.append(np.concatenate([i * width + offsets[j] + np.arange(sizes[i][j]) for j in range(len(blocks))]))
        index = tuple(agents.index(a) for a in members)
        out.append(KindLayout(kind, tuple(members), index, blocks, sizes, pads, tuple(src), np.concatenate(dst).astype(np.intp)))
    return out


class Inputs:
    """Converts between the env's per-agent dicts and the stacked tensors of :class:`ActorCritic`."""

    def __init__(self, agents: Sequence[str], layout: Mapping[str, Mapping[str, slice]], action_spaces: Mapping | None = None):
        self.agents = list(agents)
        self.layouts = kind_layouts(self.agents, layout)
        self.n_actions = [action_spaces[a].n for a in self.agents] if action_spaces is not None else None

    def pack(self, observations: Sequence[Mapping[str, np.ndarray]], device: torch.device | str = "cpu") -> dict[str, Tensor]:
        """Observations of each env -> padded inputs per kind on ``device``, (n_kind, 1, n_envs, width)."""
        out = {}
        for lay in self.layouts:
            buf = np.zeros((len(observations), len(lay.agents), lay.width), dtype=np.float32)
            lay.pack(observations, buf)
            out[lay.kind] = torch.from_numpy(buf).transpose(0, 1).unsqueeze(1).to(device)
        return out

    def actions(self, actions: np.ndarray) -> list[dict[str, int]]:
        """(n_agents, n_envs) action indices -> one action dict per env."""
        return [dict(zip(self.agents, col.tolist())) for col in actions.T]

    def fingerprints(self, probs: np.ndarray) -> list[dict[str, np.ndarray]]:
        """(n_agents, n_envs, max_actions) probabilities -> per env, each agent's unpadded probabilities."""
        return [{a: probs[i, e, :n] for i, (a, n) in enumerate(zip(self.agents, self.n_actions))} for e in range(probs.shape[1])]
