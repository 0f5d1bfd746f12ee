"""Policies shipped with the package, by the env mode they control, each as a policy spec
(:mod:`sioux_marl.benchmark.spec`), so that anything that names policies can evaluate them.

This version ships none: a shipped policy is MAA2C trained to the paper's budget on the current
env version, and none has been trained on ``sioux_marl_v1`` yet. Shipping one adds its spec to
``SHIPPED``; ``examples/train_maa2c.py`` then shows it beside the demo's policy.
"""

from __future__ import annotations

SHIPPED: dict[str, str] = {}  # mode -> policy spec


def available() -> dict[str, str]:
    """Mode -> policy spec of each policy shipped with this version (empty: none yet)."""
    return dict(SHIPPED)
