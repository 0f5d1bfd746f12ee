"""Bridges to third-party multi-agent RL libraries, each behind an optional extra.

==========================  ============================  ==========================================
module                      extra                         gives
==========================  ============================  ==========================================
:mod:`.padding`             (core)                        :class:`PaddedParallelEnv`: equal spaces
:mod:`.torchrl`             ``sioux-marl[torchrl]``       TorchRL ``PettingZooWrapper``, BenchMARL task
:mod:`.rllib`               ``sioux-marl[rllib]``         RLlib ``MultiAgentEnv``, policy mapping
:mod:`.supersuit`           ``sioux-marl[supersuit]``     SuperSuit parameter-sharing vector envs
:mod:`.torchrl_policy`      ``sioux-marl[torchrl]``       trained TorchRL/BenchMARL policy: ``Policy``
:mod:`.rllib_policy`        ``sioux-marl[rllib]``         trained RLlib checkpoint: ``Policy``
:mod:`.shared_policy`       (core; ``[sb3]`` for SB3)     one shared model (SuperSuit, SB3): ``Policy``
==========================  ============================  ==========================================

Importing this package (or any of those modules) never imports ray, torchrl, tensordict,
benchmarl, supersuit or stable_baselines3: each helper imports its library when called, and a missing one raises
:class:`MissingExtraError` (a :class:`~sioux_marl.errors.SiouxMarlError`) naming the extra to install.
"""

from __future__ import annotations

import importlib
from types import ModuleType

from sioux_marl.errors import SiouxMarlError
from sioux_marl.integrations.padding import PaddedParallelEnv, pad_kind, padded_parallel_env, prefix_groups, resolve_groups


class MissingExtraError(SiouxMarlError, ImportError):
    """An optional third-party library is not installed; the message names the extra."""

    def __init__(self, module: str, extra: str, feature: str):
        self.module, self.extra = module, extra
        super().__init__(
            f"{feature} needs the optional package '{module}', which is not installed; "
            f"install it with `pip install sioux-marl[{extra}]`"
        )


def require(module: str, extra: str, feature: str | None = None) -> ModuleType:
    """Import ``module`` or raise :class:`MissingExtraError` saying ``pip install sioux-marl[extra]``."""
    try:
        return importlib.import_module(module)
    except ImportError as exc:  # also the ``sys.modules[name] = None`` block used by tests
        raise MissingExtraError(module, extra, feature or f"sioux_marl's {extra} integration") from exc


__all__ = [
    "MissingExtraError",
    "PaddedParallelEnv",
    "pad_kind",
    "padded_parallel_env",
    "prefix_groups",
    "require",
    "resolve_groups",
]
