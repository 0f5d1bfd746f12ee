"""Every baseline runs a short episode through the env and acts sensibly."""

import numpy as np
import pytest

import sioux_marl
from sioux_marl.benchmark import baselines as bl
from sioux_marl.benchmark.registry import BASELINES
from sioux_marl.experiments.episodes import EpisodeTask, run_episode


@pytest.mark.parametrize("name", sorted(BASELINES))
def test_each_baseline_runs_an_episode(name):
    row = run_episode(EpisodeTask(name, f"baseline:{name}", "paper_example", seed=1, env={"horizon_s": 300}))
    assert row["label"] == name and row["sim_time_s"] == 300 and row["departed"] > 0
    assert row["mode"] == BASELINES[name][0]


def test_max_pressure_follows_the_pressure_it_reads():
    env = sioux_marl.parallel_env("paper_example", mode="signal", horizon_s=300)
    obs, _ = env.reset(seed=0)
    policy = bl.MaxPressurePolicy()
    policy.reset(env, 0)
    for _ in range(30):
        obs, *_ = env.step(policy.act(obs, env))
    actions = policy.act(obs, env)
    for sig in env.scenario.signals:
        counts_in = env.sim.lane_counts(sig.link_lanes)
        counts_out = env.sim.lane_counts(sig.link_out_lanes)
        pressure = bl.green_matrix(sig).astype(float) @ (counts_in - counts_out)
        assert pressure[actions[sig.agent_id]] == pressure.max()
    env.close()


def test_travel_time_routing_picks_the_fastest_remaining_route():
    env = sioux_marl.parallel_env("paper_example", mode="routing", horizon_s=300)
    obs, _ = env.reset(seed=0)
    policy = bl.TravelTimePolicy()
    policy.reset(env, 0)
    for _ in range(20):
        obs, *_ = env.step(policy.act(obs, env))
    actions = policy.act(obs, env)
    ra = env.scenario.route_agents[0]
    od = env.scenario.od(ra.od)
    times = [env.sim.edge_travel_times(od.routes[r].edges[ra.fork_position :]).sum() for r in ra.routes]
    assert actions["route_1"] == int(np.argmin(times))
    env.close()


def test_fixed_time_policy_repeats_the_plan():
    env = sioux_marl.parallel_env("paper_example", mode="signal", horizon_s=300)
    obs, _ = env.reset(seed=0)
    policy = bl.FixedTimePolicy()
    policy.reset(env, 0)
    seq = [policy.act(obs, env)["signal_1"] for _ in range(16)]
    assert seq == [0] * 7 + [1] * 7 + [0, 0]  # 30 s green + 5 s transition per phase at 5 s steps
    env.close()
