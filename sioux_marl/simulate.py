"""A first live run: one episode with the scenario's fixed-time plan and pre-defined routes.

It is the env in ``routing`` mode with SUMO running the fixed-time plan and every routing agent
keeping the pre-defined route — the ``fixed_time`` baseline — so its numbers are the env's own.
"""

from __future__ import annotations

from sioux_marl.benchmark.baselines import PredefinedRoutePolicy
from sioux_marl.envs.sioux_env import parallel_env
from sioux_marl.scenario.model import Scenario


def simulate_fixed_time(
    scenario: Scenario,
    *,
    seed: int = 0,
    demand_scale: float = 1.0,
    departures: str = "even",
    backend: str = "auto",
    progress: bool = True,
) -> dict[str, float]:
    """Run one episode of ``scenario.horizon_s`` seconds and return the episode metrics;
    ``departures``: how vehicles depart within a period, ``even`` or ``poisson`` (the env's setting)."""
    from tqdm.auto import tqdm

    env = parallel_env(
        scenario,
        mode="routing",
        signal_program="fixed",
        horizon_s=scenario.horizon_s,
        demand_scale=demand_scale,
        departures=departures,
        backend=backend,
    )
    policy = PredefinedRoutePolicy()
    try:
        obs, _ = env.reset(seed=seed)
        policy.reset(env, seed)
        with tqdm(total=scenario.horizon_s, desc=f"{scenario.name} fixed-time", unit="s", disable=not progress) as bar:
            steps = 0
            while env.agents:
                obs, *_ = env.step(policy.act(obs, env))
                bar.update(env.config.control_step_s)
                steps += 1
                if steps % 60 == 0:  # the metrics read every running vehicle: once per 5 simulated minutes
                    bar.set_postfix(arrived=int(env.episode_metrics()["arrived"]), refresh=False)
        return env.episode_metrics()
    finally:
        env.close()
