"""PettingZoo conformance, spaces, state, rendering."""

import shutil
import subprocess
import sys

import numpy as np
import pytest
from pettingzoo.test import api_test, parallel_api_test, render_test

import sioux_marl


@pytest.mark.parametrize("scenario", ["paper_example", "sioux_falls"])
def test_parallel_api(scenario):
    env = sioux_marl.parallel_env(scenario, horizon_s=60)
    parallel_api_test(env, num_cycles=100)
    env.close()


@pytest.mark.parametrize("scenario", ["paper_example", "sioux_falls"])
def test_aec_api(scenario):
    env = sioux_marl.env(scenario, horizon_s=60)
    api_test(env, num_cycles=100)
    env.close()


def test_render_test_passes_headless(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    with pytest.warns(UserWarning, match="no display"):
        render_test(lambda render_mode=None: sioux_marl.env("paper_example", horizon_s=50, render_mode=render_mode))


def test_metadata_agents_and_spaces():
    env = sioux_marl.parallel_env()
    assert env.metadata["name"] == "sioux_marl_v1" == sioux_marl.envs.sioux_env.ENV_ID
    assert set(env.metadata["render_modes"]) == {"human", "rgb_array"}
    assert len(env.possible_agents) == 29
    assert env.possible_agents[:17] == list(env.scenario.signal_ids) and env.possible_agents[17:] == [
        f"route_{k}" for k in range(1, 13)
    ]
    assert env.action_space("signal_10").n == 5 and env.action_space("signal_8").n == 4 and env.action_space("signal_4").n == 2
    assert env.action_space("route_3").n == 3 and env.action_space("route_1").n == 2
    assert env.observation_space("signal_4") is env.observation_space("signal_4")
    assert env.config.num_steps == 720


def test_observation_layout_tiles_each_vector_and_names_the_paper_types():
    env = sioux_marl.parallel_env("paper_example")
    lay = env.observation_layout
    assert list(lay["signal_2"]) == ["wave", "wait", "arrival", "fingerprint"]
    assert list(lay["route_2"]) == ["arrival", "down", "wave", "fingerprint"]
    for agent, blocks in lay.items():
        stops = [0] + [s.stop for s in blocks.values()]
        assert [s.start for s in blocks.values()] == stops[:-1]
        assert stops[-1] == env.observation_space(agent).shape[0]
    # route_2: own + route_1 arrival, 5 downstream edges
    assert lay["route_2"]["arrival"].stop - lay["route_2"]["arrival"].start == 2
    assert lay["route_2"]["down"].stop - lay["route_2"]["down"].start == 5


def test_state_is_inside_state_space_and_changes():
    env = sioux_marl.parallel_env("paper_example", horizon_s=300)
    env.reset(seed=0)
    s0 = env.state()
    assert env.state_space.contains(s0)
    for _ in range(30):
        env.step({a: 0 for a in env.agents})
    s1 = env.state()
    assert env.state_space.contains(s1) and not np.array_equal(s0, s1)
    env.close()


def test_rgb_array_frame():
    env = sioux_marl.parallel_env("paper_example", render_mode="rgb_array", horizon_s=100)
    env.reset(seed=0)
    first = env.render()
    for _ in range(10):
        env.step({a: 0 for a in env.agents})
    frame = env.render()
    assert frame.shape[2] == 3 and frame.dtype == np.uint8 and frame.shape == first.shape
    assert not np.array_equal(first, frame)
    env.close()


@pytest.mark.skipif(shutil.which("xvfb-run") is None, reason="needs xvfb-run (Debian package xvfb) for a virtual display")
def test_human_mode_opens_sumo_gui_on_a_display():
    code = (
        "import sioux_marl\n"
        "env = sioux_marl.parallel_env('paper_example', render_mode='human', horizon_s=30)\n"
        "env.reset(seed=0)\n"
        "assert env.sim.backend == 'traci'  # sumo-gui runs behind TraCI; libsumo has no GUI\n"
        "assert env.sim.api.gui.getIDList(), 'no sumo-gui view'\n"
        "while env.agents:\n"
        "    env.step({a: 0 for a in env.agents})\n"
        "assert env.render() is None\n"
        "env.close()\n"
        "print('OK')\n"
    )
    out = subprocess.run(["xvfb-run", "-a", sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0 and "OK" in out.stdout, out.stderr[-2000:]
