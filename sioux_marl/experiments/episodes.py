"""One evaluation episode as a picklable task, so sweeps can run episodes in worker processes.

A task names its policy by a spec string (``baseline:<name>``, ``maa2c:<run dir>`` or
``module:factory``, see :mod:`sioux_marl.benchmark.spec`), which also fixes the env mode and
settings the policy runs in.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from sioux_marl.benchmark.protocol import EVAL_SEED_BASE, play_episode
from sioux_marl.benchmark.spec import resolve


@dataclass(frozen=True)
class EpisodeTask:
    label: str
    policy: str  # a policy spec: "baseline:<name>", "maa2c:<run dir>" or "module:factory"
    scenario: str = "sioux_falls"
    seed: int = EVAL_SEED_BASE
    env: dict = field(default_factory=dict)  # extra env settings (compliance, demand_scale, horizon_s, ...)
    greedy: bool = True
    extra: dict = field(default_factory=dict)  # carried into the result row (e.g. the swept value)


def run_episode(task: EpisodeTask) -> dict:
    """Run one full episode; returns the label, seed, swept values, the episode's horizon, the
    policy's actions and training (``greedy``, ``trained_steps``, ``trained_wall_s``; empty where
    it has none), Eq. 17 total reward and metrics."""
    import torch

    import sioux_marl

    torch.set_num_threads(1)  # episodes run side by side in worker processes: one core each
    resolved = resolve(task.policy, greedy=task.greedy)
    env = sioux_marl.parallel_env(task.scenario, mode=resolved.mode, **(resolved.settings | task.env))
    try:
        row = play_episode(resolved.policy, env, task.seed)
        horizon_s = env.config.horizon_s
    finally:
        env.close()
    policy = resolved.policy
    about = {  # what the row's policy was: its actions and training, where it says (a baseline does not)
        "horizon_s": horizon_s,
        "greedy": getattr(policy, "greedy", ""),
        "trained_steps": getattr(policy, "trained_steps", None) or "",
        "trained_wall_s": getattr(policy, "trained_wall_s", None) or "",
    }
    return {"label": task.label, "policy": task.policy, "mode": resolved.mode, **task.extra, **about, **row}
