"""Moved to :mod:`sioux_marl.envs.vector`; this path goes in 0.4.0."""

import warnings

from sioux_marl.envs.vector import STEP_TIMEOUT_S, VectorEnv  # noqa: F401

__all__ = ["STEP_TIMEOUT_S", "VectorEnv"]

warnings.warn(
    "sioux_marl.agents.vector moved to sioux_marl.envs.vector; the old path goes in 0.4.0",
    DeprecationWarning,
    stacklevel=2,
)
