"""A trained RLlib policy (new API stack RLModules) as a :class:`~sioux_marl.benchmark.policy.Policy`.

Extra: ``pip install sioux-marl[rllib]``. The modules are those :func:`~sioux_marl.integrations.rllib.ppo_config`
trains: one per agent group, named ``signal``/``route`` (``group_by="prefix"``), after each agent
(``"agent"``) or ``agents`` (``"all"``); the names give the grouping. Each module's
``forward_inference`` gives the action logits of a group's padded observations; the adapter
masks the padded actions and takes the argmax (``greedy=True``) or a seeded sample
(:mod:`~sioux_marl.integrations.acting`). Usage::

    from sioux_marl.integrations.rllib_policy import from_algorithm, from_checkpoint
    policy = from_checkpoint("runs/ppo/checkpoint")      # algo.save_to_path(...) or an rl_module folder
    policy = from_algorithm(algo)                        # a live Algorithm's current modules
    evaluate(policy, partial(sioux_marl.parallel_env, "sioux_falls"), eval_seeds(10))

As a policy spec, ``sioux_marl.integrations.rllib_policy:from_checkpoint`` loads the checkpoint
named by ``$SIOUX_MARL_RLLIB_CHECKPOINT``. Loading needs no running Ray.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from sioux_marl.errors import ConfigError
from sioux_marl.integrations import require
from sioux_marl.integrations.acting import PaddedGroups, infer_groups, path_from

ENV_VAR = "SIOUX_MARL_RLLIB_CHECKPOINT"
# Where Algorithm.save_to_path puts the learner's MultiRLModule inside a checkpoint.
MODULES_IN_CHECKPOINT = Path("learner_group", "learner", "rl_module")


class RLlibPolicy:
    """RLModules by module id (one per agent group), acting in the plain env."""

    def __init__(self, modules: Mapping[str, Any], *, greedy: bool = False, name: str = "rllib"):
        require("ray.rllib", "rllib", "RLlibPolicy")
        self.modules, self.greedy, self.name = dict(modules), greedy, name

    def reset(self, env, seed: int) -> None:
        self._rng = np.random.default_rng(seed)
        self._padded = PaddedGroups(env, infer_groups(self.modules, env.unwrapped.possible_agents))
        for group, module in self.modules.items():
            self._padded.check_width(group, int(module.observation_space.shape[0]), int(module.action_space.n))

    def act(self, observations: Mapping[str, np.ndarray], env) -> dict[str, int]:
        import torch
        from ray.rllib.core.columns import Columns

        actions: dict[str, int] = {}
        for group in self._padded.groups:  # the env's group order, not the modules': it orders the draws
            module = self.modules[group]
            batch = {Columns.OBS: torch.from_numpy(self._padded.batch(group, observations))}
            with torch.no_grad():
                logits = module.forward_inference(batch)[Columns.ACTION_DIST_INPUTS]
            actions.update(self._padded.choose(group, logits.numpy(), observations, self.greedy, self._rng))
        return actions


def from_modules(modules: Any, *, greedy: bool = False, name: str = "rllib") -> RLlibPolicy:
    """A policy of a ``MultiRLModule`` or a ``{module_id: RLModule}`` mapping; a single RLModule acts for all."""
    require("ray.rllib", "rllib", "rllib_policy.from_modules()")
    from ray.rllib.core.rl_module.multi_rl_module import MultiRLModule
    from ray.rllib.core.rl_module.rl_module import RLModule

    if isinstance(modules, MultiRLModule):
        modules = {mid: modules[mid] for mid in modules.keys()}
    elif isinstance(modules, RLModule):
        modules = {"agents": modules}  # group_by="all"'s module id
    if not isinstance(modules, Mapping) or not modules:
        raise ConfigError("modules", type(modules).__name__, "a MultiRLModule, an RLModule or a non-empty {module_id: RLModule}")
    for module in modules.values():
        module.eval()
    return RLlibPolicy(modules, greedy=greedy, name=name)


def from_algorithm(algo: Any, *, greedy: bool = False, name: str = "rllib_ppo") -> RLlibPolicy:
    """The current modules of a built (trained) RLlib ``Algorithm``."""
    module_ids = sorted(algo.config.policies)
    return from_modules({mid: algo.get_module(mid) for mid in module_ids}, greedy=greedy, name=name)


def from_checkpoint(path: str | os.PathLike | None = None, *, greedy: bool = False, name: str = "rllib_ppo") -> RLlibPolicy:
    """The modules of an ``Algorithm`` checkpoint (or of an RLModule checkpoint folder) at ``path``,
    default ``$SIOUX_MARL_RLLIB_CHECKPOINT``."""
    require("ray.rllib", "rllib", "rllib_policy.from_checkpoint()")
    from ray.rllib.core.rl_module.rl_module import RLModule

    root = Path(path_from(path, ENV_VAR, "an RLlib Algorithm checkpoint folder or an RLModule checkpoint folder"))
    folder = root / MODULES_IN_CHECKPOINT if (root / MODULES_IN_CHECKPOINT).is_dir() else root
    try:
        modules = RLModule.from_checkpoint(folder.resolve())
    except FileNotFoundError as exc:
        raise ConfigError(
            "path", str(root), "an RLlib Algorithm checkpoint folder (algo.save_to_path) or an RLModule folder"
        ) from exc
    return from_modules(modules, greedy=greedy, name=name)
