"""One evaluation episode as a picklable task, so sweeps can run episodes in worker processes.

A policy is named by a string: ``baseline:<name>`` (see :data:`~sioux_marl.benchmark.registry.BASELINES`) or ``maa2c:<run dir>``
(a trained checkpoint). Each baseline fixes the env mode and settings it needs: e.g. the fixed-time
plan and SUMO's actuated control run the signals inside SUMO (routing mode, everyone on the
pre-defined route), max-pressure acts for the signal agents.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from sioux_marl.benchmark.protocol import EVAL_SEED_BASE, play_episode
from sioux_marl.benchmark.registry import BASELINES


@dataclass(frozen=True)
class EpisodeTask:
    label: str
    policy: str  # "baseline:<name>" or "maa2c:<run dir>"
    scenario: str = "sioux_falls"
    seed: int = EVAL_SEED_BASE
    env: dict = field(default_factory=dict)  # extra env settings (compliance, demand_scale, horizon_s, ...)
    greedy: bool = True
    extra: dict = field(default_factory=dict)  # carried into the result row (e.g. the swept value)


def make_policy(spec: str, greedy: bool = True):
    """(policy, env mode, env settings) for a policy spec string."""
    kind, _, name = spec.partition(":")
    if kind == "baseline" and name in BASELINES:
        mode, settings, factory = BASELINES[name]
        return factory(), mode, dict(settings)
    if kind == "maa2c" and name:
        import torch

        from sioux_marl.agents.maa2c import load_policy

        torch.set_num_threads(1)  # episodes run side by side in worker processes: one core each

        policy = load_policy(name, greedy=greedy)
        return policy, policy.mode, dict(policy.env_config)
    raise ValueError(f"unknown policy {spec!r}: use 'maa2c:<run dir>' or 'baseline:<name>' with name in {sorted(BASELINES)}")


def run_episode(task: EpisodeTask) -> dict:
    """Run one full episode; returns the label, seed, swept values, Eq. 17 total reward and metrics."""
    import sioux_marl

    policy, mode, settings = make_policy(task.policy, task.greedy)
    env = sioux_marl.parallel_env(task.scenario, mode=mode, **(settings | task.env))
    try:
        row = play_episode(policy, env, task.seed)
    finally:
        env.close()
    return {"label": task.label, "policy": task.policy, "mode": mode, **task.extra, **row}
