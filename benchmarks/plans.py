"""Action plans the benchmarks replay: no import of sioux_marl, so that a benchmark can run them
through any version of the package (:mod:`benchmarks.env_step_versions`)."""

from __future__ import annotations

import numpy as np


def action_plan(env, steps: int, seed: int = 0) -> list[dict[str, int]]:
    """Signals cycle their phases every 30 s (6 control steps); routing agents pick seeded random routes."""
    rng = np.random.default_rng(seed)
    plan = []
    for t in range(steps):
        plan.append(
            {
                a: (t // 6) % env.action_space(a).n if a.startswith("signal_") else int(rng.integers(env.action_space(a).n))
                for a in env.possible_agents
            }
        )
    return plan
