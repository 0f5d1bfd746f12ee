"""Moved to :mod:`sioux_marl.benchmark.baselines`; this path goes in 0.3.0."""

import warnings

from sioux_marl.benchmark.baselines import *  # noqa: F401,F403
from sioux_marl.benchmark.baselines import __all__  # noqa: F401

warnings.warn(
    "sioux_marl.agents.baselines moved to sioux_marl.benchmark.baselines; the old path goes in 0.3.0",
    DeprecationWarning,
    stacklevel=2,
)
