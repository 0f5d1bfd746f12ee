"""Signal and route agents really act in SUMO; metrics match SUMO's tripinfo; modes; fingerprints."""

import xml.etree.ElementTree as ET

import numpy as np
import pytest

import sioux_marl


def tl_state(env, junction):
    return env._sim.api.trafficlight.getRedYellowGreenState(junction)


def test_phase_change_shows_transition_then_green():
    env = sioux_marl.parallel_env("paper_example", mode="signal", horizon_s=100)
    env.reset(seed=0)
    phases = [p.state for p in env.scenario.signals[0].phases]  # junction 1
    hold = {a: 0 for a in env.agents}
    env.step(hold)
    assert tl_state(env, "1") == phases[0]
    env.step(hold | {"signal_1": 1})
    assert tl_state(env, "1") == "".join(
        "y" if o in "Gg" and n not in "Gg" else ("r" if o not in "Gg" else o) for o, n in zip(phases[0], phases[1])
    )
    env.step(hold | {"signal_1": 1})
    assert tl_state(env, "1") == phases[1]
    env.close()


def test_short_transition_leaves_green_within_the_step():
    env = sioux_marl.parallel_env("paper_example", mode="signal", horizon_s=100, transition_s=2)
    env.reset(seed=0)
    env.step({a: 1 for a in env.agents})
    assert tl_state(env, "1") == env.scenario.signals[0].phases[1].state
    env.close()


def drive_and_record(compliance, route_1_action):
    env = sioux_marl.parallel_env("paper_example", horizon_s=600, compliance=compliance)
    env.reset(seed=0)
    api = env._sim.api
    driven: dict[str, list[str]] = {}
    t = 0
    while env.agents:
        # signals cycle through their phases every 30 s so that every approach gets green
        env.step(
            {a: (t // 6) % env.action_space(a).n for a in env.agents if a.startswith("signal_")}
            | {"route_1": route_1_action, "route_2": 0, "route_3": 0}
        )
        t += 1
        for v in api.vehicle.getIDList():
            road = api.vehicle.getRoadID(v)
            if v.startswith("1.") and not road.startswith(":") and (not driven.get(v) or driven[v][-1] != road):
                driven.setdefault(v, []).append(road)
    env.close()
    return driven


def test_route_agent_really_reroutes_vehicles():
    driven = drive_and_record(compliance=1.0, route_1_action=2)  # Route3: O1 1 4 5 6 D1
    finished = [edges for edges in driven.values() if edges[-1] == "6_D1"]
    assert len(finished) > 10
    assert all(edges == ["O1_1", "1_4", "4_5", "5_6", "6_D1"] for edges in finished)


def test_non_compliant_vehicles_keep_the_predefined_route():
    driven = drive_and_record(compliance=0.0, route_1_action=2)
    finished = [edges for edges in driven.values() if edges[-1] == "6_D1"]
    assert finished and all(edges == ["O1_1", "1_2", "2_3", "3_6", "6_D1"] for edges in finished)


def test_metrics_match_sumo_tripinfo(tmp_path):
    out = tmp_path / "trips.xml"
    env = sioux_marl.parallel_env("paper_example", horizon_s=900, sumo_options=("--tripinfo-output", str(out)))
    env.reset(seed=3)
    rng = np.random.default_rng(0)
    while env.agents:
        _, _, _, _, infos = env.step({a: int(rng.integers(env.action_space(a).n)) for a in env.agents})
    env.close()  # flushes the tripinfo file
    trips = ET.parse(out).getroot().findall("tripinfo")
    info = infos["signal_1"]
    assert info["arrived"] == len(trips) > 30
    assert info["average_delay_s"] == pytest.approx(np.mean([float(t.get("timeLoss")) for t in trips]), abs=0.01)
    assert info["departed"] >= info["arrived"] and info["arrived_of_departed"] == pytest.approx(
        info["arrived"] / info["departed"]
    )
    assert info["completion_rate"] == pytest.approx(info["arrived"] / info["scheduled"])
    assert 0 < info["average_speed_m_s"] < 20 and info["average_queue_veh"] > 0 and info["sim_time_s"] == 900


def test_modes_select_agents_and_routing_mode_runs_the_fixed_plan():
    assert len(sioux_marl.parallel_env(mode="signal").possible_agents) == 17
    env = sioux_marl.parallel_env("paper_example", mode="routing", horizon_s=200)
    assert env.possible_agents == ["route_1", "route_2", "route_3"]
    env.reset(seed=0)
    assert env._sim.api.trafficlight.getProgram("1") == "sioux_marl_fixed"
    seen = set()
    while env.agents:
        env.step({a: 0 for a in env.agents})
        seen.add(tl_state(env, "1"))
    assert len(seen) >= 3  # green, transition, next green of the 35 s plan
    # no SA in routing mode: RA observations have no wave block
    lay = env.observation_layout["route_1"]
    assert lay["wave"].stop == lay["wave"].start
    env.close()


def test_fingerprints_default_one_hot_and_trainer_hook():
    env = sioux_marl.parallel_env("paper_example", horizon_s=100)
    obs, _ = env.reset(seed=0)
    fp = env.observation_layout["signal_1"]["fingerprint"]
    # sources of signal_1: signal_2 (4 phases), signal_4 (2 phases), route_1 (3 routes); uniform after reset
    assert np.allclose(obs["signal_1"][fp], [0.25] * 4 + [0.5] * 2 + [1 / 3] * 3)
    actions = {a: 1 for a in env.agents}
    obs, *_ = env.step(actions)
    assert np.allclose(obs["signal_1"][fp], [0, 1, 0, 0, 0, 1, 0, 1, 0])
    env.set_fingerprints({"signal_2": [0.1, 0.2, 0.3, 0.4], "route_1": [0.5, 0.25, 0.25]})
    obs, *_ = env.step(actions)
    assert np.allclose(obs["signal_1"][fp], [0.1, 0.2, 0.3, 0.4, 0, 1, 0.5, 0.25, 0.25])
    obs, *_ = env.step(actions)  # the hook applies to one step only
    assert np.allclose(obs["signal_1"][fp], [0, 1, 0, 0, 0, 1, 0, 1, 0])
    env.close()


def test_rewards_follow_eq_3_and_sharing():
    env = sioux_marl.parallel_env("paper_example", mode="signal", horizon_s=600, demand_scale=1.5)
    env.reset(seed=0)
    for _ in range(60):
        _, rewards, _, _, infos = env.step({a: 0 for a in env.agents})
    local = {a: infos[a]["local_reward"] for a in env.agents}
    assert all(v <= 0 for v in local.values()) and min(local.values()) < 0
    expected = local["signal_1"] / 400 + 0.3 * (local["signal_2"] + local["signal_4"]) / 400
    assert rewards["signal_1"] == pytest.approx(np.clip(expected, -6, 6))
    env.close()


def _episode_digest(horizon_s, seed):
    """Hash of every observation, reward and info of an episode with random actions."""
    import hashlib

    env = sioux_marl.parallel_env("sioux_falls", horizon_s=horizon_s, compliance=0.7)
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    h = hashlib.sha256()
    while env.agents:
        obs, rewards, _, _, infos = env.step({a: int(rng.integers(env.action_space(a).n)) for a in env.agents})
        for a in sorted(obs):
            h.update(obs[a].tobytes() + repr((rewards[a], sorted(infos[a].items()))).encode())
    env.close()
    return h.hexdigest()


def test_rerouting_by_registered_id_once_per_choice_equals_sending_every_edge_list(monkeypatch):
    from sioux_marl.envs.routing import RouteBank

    fast = _episode_digest(900, seed=3)

    def send_every_edge_list(self, sim, actions):
        for i, a in enumerate(actions):
            for v in self._controlled(sim, i):
                sim.api.vehicle.setRoute(v, list(self._tails[i][a]))
        return 0

    monkeypatch.setattr(RouteBank, "apply", send_every_edge_list)
    assert _episode_digest(900, seed=3) == fast


@pytest.mark.parametrize("info_metrics", ["end", "step"])
def test_infos_carry_the_metrics_at_the_last_step_or_at_every_step(info_metrics):
    env = sioux_marl.parallel_env("paper_example", horizon_s=50, info_metrics=info_metrics)
    _, infos = env.reset(seed=0)
    keys = []
    while env.agents:
        _, _, _, _, infos = env.step({a: 0 for a in env.agents})
        keys.append(set(infos["signal_1"]))
    metrics = env.episode_metrics()
    env.close()
    full = {"local_reward", *metrics}
    assert keys[-1] == full and {k: infos["signal_1"][k] for k in metrics} == metrics
    assert keys[:-1] == [full if info_metrics == "step" else {"local_reward"}] * 9
