"""Networks no one here wrote, imported and run: RESCO's grid4x4 and cologne8 and Nguyen, as sumo-rl
1.4.5 ships them. Short horizons keep each test to seconds; results/v1/imported/ has full episodes."""

import json

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

import sioux_marl
from sioux_marl.agents.maa2c import Args, train
from sioux_marl.benchmark import RandomPolicy, play_episode
from sioux_marl.benchmark.baselines import MaxPressurePolicy, PredefinedRoutePolicy

NETWORKS = ("grid4x4", "cologne8", "nguyen")
# signals, vehicles in the window, first second of the source's demand
EXPECTED = {"grid4x4": (16, 1473, 0.0), "cologne8": (8, 2046, 25_200.0), "nguyen": (8, 4600, 0.0)}
HORIZON_S = 300


@pytest.mark.parametrize("name", NETWORKS)
def test_import_keeps_every_signal_and_vehicle(imported_network, name):
    folder, report = imported_network(name)
    signals, vehicles, begin = EXPECTED[name]
    assert len(report["signals"]["controlled"]) == signals and report["signals"]["uncontrolled"] == {}
    assert report["signals"]["transition_s"] == 3.0  # their programs' yellow (+ all-red)
    assert report["demand"]["vehicles_imported"] == vehicles and report["demand"]["skipped"] == {}
    assert report["window"]["begin_s"] == begin  # cologne8 starts at 7:00, and so does its episode
    assert json.loads((folder / "import_report.json").read_text()) == report
    s = sioux_marl.load_scenario(folder)
    assert len(s.signal_ids) == signals and report["agents"]["route"] == len(s.route_ids) > 0


@pytest.mark.parametrize("name", NETWORKS)
def test_pettingzoo_parallel_api(imported_network, name):
    env = sioux_marl.parallel_env(imported_network(name)[0], mode="joint", horizon_s=100)
    parallel_api_test(env, num_cycles=25)
    env.close()


@pytest.mark.parametrize("name", NETWORKS)
def test_random_fixed_time_and_max_pressure_episodes(imported_network, name):
    folder = imported_network(name)[0]
    runs = {
        "random": ("joint", {}, RandomPolicy()),
        "fixed_time": ("routing", {"signal_program": "fixed"}, PredefinedRoutePolicy()),
        "max_pressure": ("signal", {}, MaxPressurePolicy()),
    }
    for policy_name, (mode, config, policy) in runs.items():
        env = sioux_marl.parallel_env(folder, mode=mode, horizon_s=HORIZON_S, **config)
        m = play_episode(policy, env, seed=0)
        env.close()
        assert m["departed"] > 0 and m["sim_time_s"] == HORIZON_S, policy_name
        assert np.isfinite(m["average_delay_all_s"]) and m["scheduled"] >= m["departed"], policy_name


@pytest.mark.parametrize("name", NETWORKS)
def test_maa2c_trains_a_few_steps(imported_network, name, tmp_path):
    tiny = (8, 8, 8, 8)
    args = Args(
        scenario=str(imported_network(name)[0]),
        horizon_s=50,
        total_steps=20,
        n_steps=5,
        lstm_size=8,
        signal_hidden=tiny,
        route_hidden=tiny,
        torch_threads=1,
        progress=False,
        tensorboard=False,
        out=str(tmp_path / "run"),
    )
    run = train(args)
    rows = (run / "progress.csv").read_text().splitlines()
    assert len(rows) == 1 + 2 and (run / "checkpoint.pt").is_file()  # two 10-step episodes


def test_an_excluded_signal_keeps_its_own_program(imported_network):
    folder, report = imported_network("cologne8", exclude_signals=["32319828"])
    assert report["signals"]["uncontrolled"] == {"32319828": "excluded by the user"}
    env = sioux_marl.parallel_env(folder, mode="joint", horizon_s=100)
    assert "signal_32319828" not in env.possible_agents
    env.reset(seed=0)
    states = []
    while env.agents:  # every agent holds its first phase; the program of 32319828 runs on
        env.step({a: 0 for a in env.agents})
        states.append(env.sim.signal_states(["32319828"])["32319828"])
    env.close()
    # its 90 s cycle: 78 s GGggGGgg, 3 s yellow, 6 s rrGGrrGG, 3 s yellow
    assert states[0] == "GGggGGgg" and "rrGGrrGG" in states
