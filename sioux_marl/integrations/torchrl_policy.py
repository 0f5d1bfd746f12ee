"""A trained TorchRL or BenchMARL policy as a :class:`~sioux_marl.benchmark.policy.Policy`.

Extra: ``pip install sioux-marl[torchrl]``. The module is what acted in :func:`~sioux_marl.integrations.torchrl.torchrl_env`
during training: a ``TensorDictModule`` / ``ProbabilisticActor`` (or a ``TensorDictSequential`` of one
per group) reading ``(group, "observation")`` and ``(group, "action_mask")`` and writing
``(group, "action")`` (or only ``(group, "logits")``, then the adapter chooses). Its groups are read
from its keys (``signal``/``route``: ``group_by="prefix"``; one per agent; ``agents``), the
observations padded as in training and padded actions kept from the env
(:mod:`~sioux_marl.integrations.acting`). Usage::

    from sioux_marl.integrations.torchrl_policy import from_module, from_benchmarl, from_file
    policy = from_module(actor)                 # greedy=True: the distribution's mode, else a seeded sample
    policy = from_benchmarl(experiment)         # a BenchMARL Experiment, trained or reloaded
    evaluate(policy, partial(sioux_marl.parallel_env, "sioux_falls"), eval_seeds(10))

As a policy spec, ``sioux_marl.integrations.torchrl_policy:from_file`` loads the file named by
``$SIOUX_MARL_TORCHRL_POLICY``: a ``torch.save``-d module, or a BenchMARL checkpoint
(``<run>/checkpoints/checkpoint_<frames>.pt`` beside the run's ``config.pkl``).
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from sioux_marl.errors import ConfigError, InvalidActionError
from sioux_marl.integrations import require
from sioux_marl.integrations.acting import PaddedGroups, infer_groups, path_from, seeded_torch

ENV_VAR = "SIOUX_MARL_TORCHRL_POLICY"


class TorchRLPolicy:
    """A TensorDict policy module over the env's groups, acting in the plain env."""

    def __init__(
        self, module: Any, *, groups: Mapping[str, Sequence[str]] | None = None, greedy: bool = False, name: str = "torchrl"
    ):
        require("torchrl", "torchrl", "TorchRLPolicy")
        self.module, self.greedy, self.name = module, greedy, name
        self._groups = groups
        keys = [k for k in module.in_keys if isinstance(k, tuple) and len(k) == 2]
        self._group_names = {k[0] for k in keys}
        self._wants_state = "state" in module.in_keys

    def reset(self, env, seed: int) -> None:
        self._rng = np.random.default_rng(seed)
        groups = self._groups or infer_groups(self._group_names, env.unwrapped.possible_agents)
        self._padded = PaddedGroups(env, groups)

    def act(self, observations: Mapping[str, np.ndarray], env) -> dict[str, int]:
        import torch
        from tensordict import TensorDict
        from torchrl.envs.utils import ExplorationType, set_exploration_type

        padded = self._padded
        td = TensorDict(
            {
                g: TensorDict(
                    {
                        "observation": torch.from_numpy(padded.batch(g, observations)),
                        "action_mask": torch.from_numpy(padded.mask(g)),
                    },
                    batch_size=[len(members)],
                )
                for g, members in padded.groups.items()
            },
            batch_size=[],
        )
        if self._wants_state:  # a centralised actor reads the env's global state, as in training
            td["state"] = torch.as_tensor(env.state(), dtype=torch.float32)
        mode = ExplorationType.DETERMINISTIC if self.greedy else ExplorationType.RANDOM
        with torch.no_grad(), set_exploration_type(mode), seeded_torch(self._rng):
            out = self.module(td)
        actions: dict[str, int] = {}
        keys = set(out.keys(include_nested=True))
        for g in padded.groups:
            if (g, "action") in keys:
                actions.update(padded.actions(g, out[g, "action"].numpy(), observations))
            elif (g, "logits") in keys:
                actions.update(padded.choose(g, out[g, "logits"].numpy(), observations, self.greedy, self._rng))
            else:
                raise InvalidActionError(f"the policy module wrote neither ({g!r}, 'action') nor ({g!r}, 'logits')")
        return actions


def from_module(
    module: Any, *, groups: Mapping[str, Sequence[str]] | None = None, greedy: bool = False, name: str = "torchrl"
) -> TorchRLPolicy:
    """A :class:`TorchRLPolicy` of a TensorDict policy module (``groups``: default read from its keys)."""
    return TorchRLPolicy(module, groups=groups, greedy=greedy, name=name)


def from_benchmarl(experiment: Any, *, greedy: bool = False, name: str | None = None) -> TorchRLPolicy:
    """The policy of a BenchMARL ``Experiment`` (named after its algorithm, e.g. ``benchmarl_mappo``)."""
    label = name or f"benchmarl_{experiment.algorithm_name}"
    return TorchRLPolicy(experiment.policy, groups=experiment.group_map, greedy=greedy, name=label)


def from_file(path: str | os.PathLike | None = None, *, greedy: bool = False) -> TorchRLPolicy:
    """The policy saved at ``path`` (default ``$SIOUX_MARL_TORCHRL_POLICY``): a module or a BenchMARL checkpoint."""
    torch = require("torch", "torchrl", "torchrl_policy.from_file()")
    path = Path(path_from(path, ENV_VAR, "a torch.save-d TensorDict policy module or a BenchMARL checkpoint .pt"))
    # weights_only=False: the file holds a pickled module (or BenchMARL's state), so it must be trusted.
    saved = torch.load(path, map_location="cpu", weights_only=False)
    from tensordict.nn import TensorDictModuleBase

    if isinstance(saved, TensorDictModuleBase):
        return from_module(saved, greedy=greedy, name=path.stem)
    if isinstance(saved, Mapping) and (path.parent.parent / "config.pkl").is_file():
        from benchmarl.experiment import Experiment

        experiment = Experiment.reload_from_file(str(path))
        experiment.close()  # reloading built its collector's and test envs; only the policy is needed
        return from_benchmarl(experiment, greedy=greedy)
    raise ConfigError(
        "path", str(path), "a torch.save-d TensorDict policy module, or a BenchMARL checkpoint with config.pkl two folders up"
    )
