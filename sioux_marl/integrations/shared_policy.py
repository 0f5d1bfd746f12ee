"""One parameter-sharing model over the padded env (SuperSuit / Stable-Baselines3 style) as a
:class:`~sioux_marl.benchmark.policy.Policy`.

A model trained on :func:`~sioux_marl.integrations.supersuit.vec_env` (or any
:class:`~sioux_marl.integrations.padding.PaddedParallelEnv`) acts for a whole group at once: it takes
the group's padded observations, one row per agent in ``possible_agents`` order (SuperSuit's
sub-env order), and returns one integer action per row or one row of ``max n`` logits. Any of:

* an object with ``predict(obs, deterministic=...)`` (SB3; a returned ``(actions, state)`` pair is
  unpacked, and ``action_masks=`` is passed where ``predict`` takes it, as sb3-contrib's MaskablePPO does);
* a ``torch.nn.Module`` (called on a float32 tensor, without gradients);
* any other callable of a float32 array.

Logits of padded actions are masked out; an integer action ``a >= n`` becomes ``a % n``, as the
padded env it was trained on made it (:mod:`~sioux_marl.integrations.acting`). ``agent_id=True``
appends each agent's one-hot index in its group to its observation (as
``examples/supersuit_parameter_sharing.py`` and SuperSuit's ``agent_indicator`` do). Usage::

    from sioux_marl.integrations.shared_policy import from_model, from_file
    policy = from_model(net, agent_id=True)            # groups="all": one model for every agent
    policy = from_model(sb3_model, greedy=True)        # predict(obs, deterministic=True)
    evaluate(policy, partial(sioux_marl.parallel_env, "sioux_falls"), eval_seeds(10))

As policy specs, ``sioux_marl.integrations.shared_policy:from_file`` loads the ``torch.save``-d
model named by ``$SIOUX_MARL_SHARED_POLICY``, and ``sioux_marl.integrations.shared_policy:from_sb3``
the Stable-Baselines3 ``.zip`` named by ``$SIOUX_MARL_SB3_MODEL`` (its class: ``$SIOUX_MARL_SB3_ALGO``,
default ``PPO``; extra ``sioux-marl[sb3]``).
"""

from __future__ import annotations

import inspect
import os
from collections.abc import Mapping
from typing import Any

import numpy as np
import torch

from sioux_marl.errors import ConfigError
from sioux_marl.integrations import require
from sioux_marl.integrations.acting import PaddedGroups, path_from, seeded_torch
from sioux_marl.integrations.padding import Groups

ENV_VAR = "SIOUX_MARL_SHARED_POLICY"
SB3_VAR, SB3_ALGO_VAR = "SIOUX_MARL_SB3_MODEL", "SIOUX_MARL_SB3_ALGO"


class SharedPolicy:
    """One model acting for every agent of each padded group."""

    def __init__(self, model: Any, *, groups: Groups = "all", agent_id: bool = False, greedy: bool = False, name: str = "shared"):
        if not (callable(model) or callable(getattr(model, "predict", None))):
            raise ConfigError("model", type(model).__name__, "a callable, a torch.nn.Module or an object with predict(obs)")
        self.model, self.groups, self.agent_id, self.greedy, self.name = model, groups, agent_id, greedy, name
        predict = getattr(model, "predict", None)
        self._predict = predict if callable(predict) else None
        self._predict_masks = self._predict is not None and "action_masks" in inspect.signature(predict).parameters

    def reset(self, env, seed: int) -> None:
        self._rng = np.random.default_rng(seed)
        self._padded = PaddedGroups(env, self.groups)
        self._ids = {g: np.eye(len(members), dtype=np.float32) for g, members in self._padded.groups.items()}

    def act(self, observations: Mapping[str, np.ndarray], env) -> dict[str, int]:
        actions: dict[str, int] = {}
        for group in self._padded.groups:
            obs = self._padded.batch(group, observations)
            if self.agent_id:
                obs = np.concatenate([obs, self._ids[group]], axis=1)
            with seeded_torch(self._rng):  # a model that samples with torch does so reproducibly
                out = self._call(obs, self._padded.mask(group))
            if np.issubdtype(out.dtype, np.floating) and out.ndim == 2:
                actions.update(self._padded.choose(group, out, observations, self.greedy, self._rng))
            else:
                actions.update(self._padded.actions(group, out, observations))
        return actions

    def _call(self, obs: np.ndarray, mask: np.ndarray) -> np.ndarray:
        if self._predict is not None:
            extra = {"action_masks": mask} if self._predict_masks else {}
            out = self._predict(obs, deterministic=self.greedy, **extra)
            out = out[0] if isinstance(out, tuple) else out  # SB3: (actions, recurrent state)
        elif isinstance(self.model, torch.nn.Module):
            with torch.no_grad():
                out = self.model(torch.from_numpy(obs))
        else:
            out = self.model(obs)
        return out.detach().cpu().numpy() if isinstance(out, torch.Tensor) else np.asarray(out)


def from_model(
    model: Any, *, groups: Groups = "all", agent_id: bool = False, greedy: bool = False, name: str = "shared"
) -> SharedPolicy:
    """A :class:`SharedPolicy` of ``model`` over the padded ``groups`` (default one group of all agents)."""
    return SharedPolicy(model, groups=groups, agent_id=agent_id, greedy=greedy, name=name)


def from_file(
    path: str | os.PathLike | None = None, *, groups: Groups = "all", agent_id: bool = False, greedy: bool = False
) -> SharedPolicy:
    """The ``torch.save``-d model at ``path`` (default ``$SIOUX_MARL_SHARED_POLICY``) as a :class:`SharedPolicy`."""
    path = path_from(path, ENV_VAR, "a torch.save-d model (a torch.nn.Module or a picklable callable)")
    # weights_only=False: the file holds a pickled model object, so it must be trusted.
    model = torch.load(path, map_location="cpu", weights_only=False)
    return from_model(model, groups=groups, agent_id=agent_id, greedy=greedy, name=os.path.basename(path).split(".")[0])


def from_sb3(
    path: str | os.PathLike | None = None, algo: str | None = None, *, groups: Groups = "all", greedy: bool = False
) -> SharedPolicy:
    """The Stable-Baselines3 model saved at ``path`` (``model.save``; default ``$SIOUX_MARL_SB3_MODEL``)
    as a :class:`SharedPolicy`, loaded by the algorithm class ``algo``: a name in ``stable_baselines3``
    or ``module.Class`` such as ``sb3_contrib.MaskablePPO`` (default ``$SIOUX_MARL_SB3_ALGO``, else ``PPO``)."""
    path = path_from(path, SB3_VAR, "a Stable-Baselines3 model's .zip (model.save)")
    algo = algo or os.environ.get(SB3_ALGO_VAR) or "PPO"
    module, _, name = algo.rpartition(".")
    library = require(module or "stable_baselines3", "sb3", "loading a Stable-Baselines3 model")
    cls = getattr(library, name, None)
    if not callable(getattr(cls, "load", None)):
        allowed = f"an algorithm class of {library.__name__} with load(), e.g. 'PPO' or 'sb3_contrib.MaskablePPO'"
        raise ConfigError("algo", algo, allowed)
    model = cls.load(path, device="cpu")
    return from_model(model, groups=groups, greedy=greedy, name=os.path.basename(path).split(".")[0])
