"""Moved to :mod:`sioux_marl.benchmark.policy`; this path goes in 0.3.0."""

import warnings

from sioux_marl.benchmark.policy import *  # noqa: F401,F403
from sioux_marl.benchmark.policy import __all__  # noqa: F401

warnings.warn(
    "sioux_marl.agents.policies moved to sioux_marl.benchmark.policy; the old path goes in 0.3.0",
    DeprecationWarning,
    stacklevel=2,
)
